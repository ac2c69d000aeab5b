// The HTML report's content (its browser side is tested by report/tests/report.test.mjs): the
// scene against the mechanics it draws (the chains close on the grasp frames, the object box has
// the object's size, the ground forces hold the chain), the page's data against the run's
// summary and tables, its size for a 10 s run at 1 kHz, and the one-line errors of `coopdyn
// report` on what is not a finished run.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/command_line.hpp"

#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/results.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/report/html_report.hpp"
#include "coopdyn/report/scene.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coopdyn;

std::string example(const std::string& name) { return (fs::path(COOPDYN_SOURCE_DIR) / "examples" / name).string(); }

using coopdyn::testing::Outcome;
using coopdyn::testing::readText;

// The page's data block, parsed.
nlohmann::json pageData(const std::string& html) {
  const std::string open = "<script id=\"coopdyn-data\" type=\"application/json\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

Eigen::Vector3d pointAt(const std::vector<double>& values, std::size_t at) {
  return {values[at], values[at + 1], values[at + 2]};
}

TEST(ReportScene, EveryChainEndsOnItsGraspFrameAndTheObjectBoxHasTheObjectsSize) {
  const io::Scenario scenario = io::loadScenario(example("two-puma560-box.yaml"));
  const SimulationRun run = runSimulation(scenario.task, scenario.simulation);
  const report::Scene scene = report::simulationScene(scenario, run.result);
  ASSERT_LE(scene.times.size(), static_cast<std::size_t>(report::kMaxSceneFrames));
  EXPECT_EQ(scene.times.front(), run.result.samples.front().time);
  EXPECT_EQ(scene.times.back(), run.result.samples.back().time);
  ASSERT_EQ(scene.chains.size(), 2u);
  ASSERT_EQ(scene.triads.size(), 2u);
  // The end-effector by forward kinematics of each arm, the grasp frame from the object's pose:
  // the same point on a closed chain (its closure error is ~1e-14 m).
  for (std::size_t i = 0; i < 2; ++i) {
    const report::SceneChain& chain = scene.chains[i];
    const std::size_t points = chain.parent.size();
    for (std::size_t f = 0; f < scene.times.size(); f += 17) {
      const Eigen::Vector3d end_effector = pointAt(chain.points, 3 * (f * points + points - 1));
      const Eigen::Vector3d grasp = pointAt(scene.triads[i].poses, 7 * f);
      EXPECT_LT((end_effector - grasp).norm(), 1e-9) << chain.name << " at frame " << f;
    }
  }
  // The box of the scenario's shape (0.4 × 0.2 × 0.1 m, examples/two-puma560-box.yaml), found again
  // from the mass and the inertia the scenario computed from it.
  EXPECT_NEAR(scene.bodies[0].size.x(), 0.4, 1e-12);
  EXPECT_NEAR(scene.bodies[0].size.y(), 0.2, 1e-12);
  EXPECT_NEAR(scene.bodies[0].size.z(), 0.1, 1e-12);
  EXPECT_GT(scene.metres_per_newton, 0);
}

// Two planar 3R arms from a URDF with visual shapes (tests/data/planar3r_visuals.urdf): each
// link's cylinder sits midway along the rod the forward kinematics draws and lies along it, the
// base's box on the base, the flange's sphere (on a fixed link merged into the last) on the
// end-effector; the flange's mesh is not drawn.
TEST(ReportScene, AUrdfRobotsVisualShapesFollowItsLinks) {
  std::string yaml = readText(example("two-planar-arms-bar.yaml"));
  const std::string urdf = (fs::path(COOPDYN_SOURCE_DIR) / "tests/data/planar3r_visuals.urdf").string();
  for (std::size_t at; (at = yaml.find("model: planar3r")) != std::string::npos;) yaml.replace(at, 15, "urdf: " + urdf);
  const io::Scenario scenario = io::loadScenarioFromString(yaml, "urdf-arms.yaml", ".");
  ASSERT_EQ(scenario.model().robot(0).model.visuals().size(), 5u);
  const SimulationRun run = runSimulation(scenario.task, scenario.simulation);
  const report::Scene scene = report::simulationScene(scenario, run.result);
  ASSERT_EQ(scene.bodies.size(), 11u);  // the bar, then each arm's five shapes
  for (std::size_t i = 0; i < 2; ++i) {
    const report::SceneChain& chain = scene.chains[i];
    ASSERT_EQ(chain.parent.size(), 5u);  // base, three link origins, end-effector
    for (std::size_t f = 0; f < scene.times.size(); f += 11) {
      const auto point = [&](std::size_t k) { return pointAt(chain.points, 3 * (5 * f + k)); };
      const auto body = [&](std::size_t k) -> const report::SceneBody& { return scene.bodies[1 + 5 * i + k]; };
      EXPECT_EQ(body(0).shape, "box");
      EXPECT_EQ(body(0).group, chain.name);
      EXPECT_LT((pointAt(body(0).poses, 7 * f) - point(0)).norm(), 1e-12);
      for (std::size_t k = 0; k < 3; ++k) {
        const report::SceneBody& cylinder = body(1 + k);
        EXPECT_EQ(cylinder.shape, "cylinder");
        EXPECT_NEAR(cylinder.size.z(), 0.203, 1e-15);
        const Eigen::Vector3d rod = point(k + 2) - point(k + 1);
        EXPECT_LT((pointAt(cylinder.poses, 7 * f) - (point(k + 1) + point(k + 2)) / 2).norm(), 1e-12) << "link " << k;
        const double* q = &cylinder.poses[7 * f + 3];
        const Eigen::Vector3d axis = Eigen::Quaterniond(q[3], q[0], q[1], q[2]) * Eigen::Vector3d::UnitZ();
        EXPECT_LT(axis.cross(rod.normalized()).norm(), 1e-12) << "link " << k;
      }
      EXPECT_EQ(body(4).shape, "sphere");
      EXPECT_LT((pointAt(body(4).poses, 7 * f) - point(4)).norm(), 1e-12);
    }
  }
}

TEST(ReportScene, TheGroundForcesOfAStaticLiftBalanceTheChainsWeight) {
  const io::MobileLiftScenario scenario = io::loadMobileLiftScenario(example("deshpande-luntz-three-robot-lift.yaml"));
  const MobileLiftResult result = io::runMobileLiftScenario(scenario);
  const report::Scene scene = report::mobileLiftScene(scenario, result);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double weight = 0;
  for (int i = 0; i < scenario.task.chain.numRobots(); ++i) weight += scenario.task.chain.robot(i).mass * scenario.task.chain.gravity();
  ASSERT_EQ(scene.arrows.size(), 3u);
  for (const report::SceneArrow& arrow : scene.arrows) {
    total += pointAt(arrow.data, 3);
    EXPECT_NEAR(arrow.data[2], 0, 1e-15) << arrow.name << " acts on the ground";
  }
  EXPECT_NEAR(total.x(), 0, 1e-9 * weight);
  EXPECT_NEAR(total.z(), weight, 1e-9 * weight);
  ASSERT_EQ(scene.cones.size(), 3u);
  // Each ground force inside its friction cone (drawn at the friction it requires, so on its edge
  // for the robots whose μ the optimum sets).
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d f = pointAt(scene.arrows[i].data, 3);
    EXPECT_LE(std::atan2(std::abs(f.x()), f.z()), scene.cones[i].half_angle + 1e-12);
  }
}

TEST(Report, ThePageHoldsTheSummaryAndEveryTableDecimatedToItsLastRow) {
  const io::Scenario scenario = io::loadScenario(example("two-puma560-box.yaml"));
  const SimulationRun run = runSimulation(scenario.task, scenario.simulation);
  const std::vector<io::ResultTable> tables = io::simulationTables(scenario, run.result);
  const std::string summary = io::simulationSummaryJson(scenario, run, {});
  const std::string html = report::reportHtml({summary, report::sceneJson(report::simulationScene(scenario, run.result)), tables});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "a report loads nothing from the network";
  const nlohmann::json data = pageData(html);
  EXPECT_EQ(data["analysis"], "simulation");
  EXPECT_EQ(data["summary"], nlohmann::json::parse(summary));
  EXPECT_EQ(data["scene"]["times"].size(), std::min<std::size_t>(run.result.samples.size(), report::kMaxSceneFrames));
  for (const io::ResultTable& table : tables) {
    const nlohmann::json& page_table = data["tables"][table.file];
    ASSERT_EQ(page_table["columns"].size(), table.columns.size()) << table.file;
    const int rows = page_table["rows"].get<int>();
    EXPECT_LE(rows, report::kMaxReportRows);
    EXPECT_EQ(page_table["recorded_rows"].get<int>(), table.numRows());
    for (int c = 0; c < table.numColumns(); ++c) {
      const double last = table.values[static_cast<std::size_t>((table.numRows() - 1) * table.numColumns() + c)];
      const double shown = page_table["values"][static_cast<std::size_t>((rows - 1) * table.numColumns() + c)].get<double>();
      EXPECT_NEAR(shown, last, 5e-6 * std::abs(last) + 1e-300) << table.file << " " << table.columns[static_cast<std::size_t>(c)];
    }
  }
}

TEST(Report, AFailedRunAndARecordOfUnknownKindGetNoReport) {
  nlohmann::json summary = {{"scenario", "s"}, {"analysis", "simulation"}, {"status", "failed"}, {"failed_at_s", 1.25}};
  try {
    report::reportHtml({summary.dump(), "{}", {}});
    FAIL() << "a failed run got a report";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("the run failed at t = 1.25 s; a failed run gets no report"), std::string::npos)
        << error.what();
  }
  summary["status"] = "completed";
  summary["analysis"] = "juggling";
  try {
    report::reportHtml({summary.dump(), "{}", {}});
    FAIL() << "a run of an unknown kind got a report";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("a run of an unknown kind 'juggling'"), std::string::npos) << error.what();
  }
}

class ReportCommand : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("coopdyn_report_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  Outcome tool(const std::string& arguments) { return coopdyn::testing::runTool(COOPDYN_BINARY, arguments, dir); }
  std::string variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& replacements) {
    std::string text = readText(example(name));
    for (const auto& [from, to] : replacements) {
      const std::size_t at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    }
    const fs::path path = dir / name;
    std::ofstream(path) << text;
    return path.string();
  }
};

// Unseren's transport for 10 s, every 1 ms sample recorded: 10 001 rows in each table.
TEST_F(ReportCommand, ATenSecondRunAtOneKilohertzGivesAReportUnderFiveMegabytes) {
  const std::string scenario = variant("unseren-two-puma560-transport.yaml",
                                       {{"duration: 3.5", "duration: 10.0"}, {"record_every: 10", "record_every: 1"}});
  const fs::path out = dir / "long", page = dir / "long.html";
  const Outcome run = tool("run " + scenario + " --quiet --out " + out.string() + " --report " + page.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string html = readText(page);
  EXPECT_LT(html.size(), 5u << 20) << "bytes";
  const nlohmann::json data = pageData(html);
  EXPECT_EQ(data["tables"]["joints.csv"]["recorded_rows"].get<int>(), 10001);
  EXPECT_EQ(data["analysis"], "control");
  // The same page from the folder, through its CSV files (12 digits) instead of the run in memory.
  const Outcome again = tool("report " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, "wrote " + (out / "report.html").string() + "\n");
  const nlohmann::json folder_data = pageData(readText(out / "report.html"));
  EXPECT_EQ(folder_data["summary"], data["summary"]);
  EXPECT_EQ(folder_data["scene"], data["scene"]);
  EXPECT_EQ(folder_data["tables"]["control_object.csv"]["columns"], data["tables"]["control_object.csv"]["columns"]);
}

TEST_F(ReportCommand, WhatIsNotAFinishedRunGetsAOneLineErrorAndNoFile) {
  const auto expectRefused = [&](const std::string& arguments, const std::string& message) {
    const Outcome outcome = tool(arguments);
    EXPECT_EQ(outcome.exit_code, 1) << arguments;
    EXPECT_NE(outcome.err.find(message), std::string::npos) << outcome.err;
    EXPECT_EQ(std::count(outcome.err.begin(), outcome.err.end(), '\n'), 1) << outcome.err;
  };
  expectRefused("report " + (dir / "missing").string(), "not a folder (expected the --out folder of a finished run)");
  fs::create_directories(dir / "empty");
  expectRefused("report " + (dir / "empty").string(), "not the folder of a finished coopdyn run: it has no summary.json");
  EXPECT_FALSE(fs::exists(dir / "empty" / "report.html"));

  const fs::path out = dir / "bar";
  ASSERT_EQ(tool("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + out.string()).exit_code, 0);
  const std::string summary = readText(out / "summary.json");
  std::string juggling = summary;
  std::ofstream(out / "summary.json") << juggling.replace(juggling.find("\"simulation\""), 12, "\"juggling\"");
  expectRefused("report " + out.string(), "a run of an unknown kind 'juggling'");
  std::ofstream(out / "summary.json") << "{ not json";
  expectRefused("report " + out.string(), "summary.json: not valid JSON");
  for (const auto& [field, typed] : {std::pair<std::string, std::string>{"\"scenario\": \"two-planar-arms-bar\"", "\"scenario\": 5"},
                                     {"\"status\": \"completed\"", "\"status\": [1]"}}) {
    std::string edited = summary;
    ASSERT_NE(edited.find(field), std::string::npos) << field;
    std::ofstream(out / "summary.json") << edited.replace(edited.find(field), field.size(), typed);
    expectRefused("report " + out.string(), "summary.json: " + typed.substr(1, typed.find('"', 1) - 1) + ": expected a text, got ");
  }
  std::ofstream(out / "summary.json") << summary;
  std::ofstream(out / "scene.json") << "{\"times\": 3}";
  expectRefused("report " + out.string(), "scene.json: times: expected an array");
  expectRefused("report " + out.string(), (out / "scene.json").string() + ": times:");  // named by its place

  std::ofstream(out / "joints.csv") << "time_s,arm1.j0.q_rad\n0,nan\n";
  expectRefused("report " + out.string(), "joints.csv:2: arm1.j0.q_rad: expected a finite number, got 'nan'");
  EXPECT_FALSE(fs::exists(out / "report.html"));
  // A table the manifest lists and the folder lost is named as missing.
  ASSERT_EQ(tool("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + out.string()).exit_code, 0);
  fs::remove(out / "energy.csv");
  expectRefused("report " + out.string(), "energy.csv: does not exist (the run folder's manifest lists it)");

  // A report that fails to be written after the run says why, and where the run's results are
  // (/proc passes the folder's write check for root and refuses the file).
  if (::geteuid() == 0) {
    const Outcome unwritable = tool("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + (dir / "kept").string() +
                                    " --report /proc/coopdyn-report.html");
    EXPECT_EQ(unwritable.exit_code, 1);
    EXPECT_NE(unwritable.err.find("cannot write the report: "), std::string::npos) << unwritable.err;
    EXPECT_NE(unwritable.err.find("the run's results are written in " + (dir / "kept").string()), std::string::npos) << unwritable.err;
    EXPECT_TRUE(fs::exists(dir / "kept" / "joints.csv"));
  }

  // A report that cannot be written is refused before the run, which then writes nothing.
  const fs::path unrun = dir / "unrun";
  expectRefused("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + unrun.string() + " --report " +
                    (dir / "no-such-folder" / "r.html").string(),
                "cannot write the report: its folder does not exist");
  EXPECT_FALSE(fs::exists(unrun));
  expectRefused("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + unrun.string() + " --report " + dir.string(),
                "is a folder; --report takes the report's file name");
  EXPECT_FALSE(fs::exists(unrun));
  // A pipe is refused too, without opening it (a read would wait for a writer forever).
  const fs::path pipe = dir / "pipe.html";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  expectRefused("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + unrun.string() + " --report " + pipe.string(),
                "exists and is not a regular file");
  EXPECT_FALSE(fs::exists(unrun));

  // A run that fails part-way keeps its tables (marked failed) and writes no report.
  const std::string failing = variant("two-planar-arms-bar.yaml", {{"  torques: hold", "  torques: hold\n  limits: {energy_drift: 1.0e-15}"}});
  const fs::path partial = dir / "partial", page = dir / "partial.html";
  const Outcome failed = tool("run " + failing + " --quiet --out " + partial.string() + " --report " + page.string());
  EXPECT_EQ(failed.exit_code, 2);
  EXPECT_NE(failed.err.find("coopdyn: no report: a failed run gets none"), std::string::npos) << failed.err;
  EXPECT_FALSE(fs::exists(page));
  EXPECT_TRUE(fs::exists(partial / "joints.csv"));
  expectRefused("report " + partial.string(), "a failed run gets no report");
  EXPECT_FALSE(fs::exists(partial / "report.html"));
}

}  // namespace

namespace {

// A report never overwrites what a run reads or writes: not the scenario, not a file of the
// output folder, nothing that is not an earlier report; refused before the run, which then
// writes nothing, and `coopdyn report` says "wrote" only of what it wrote.
TEST_F(ReportCommand, AReportOverwritesNoInputAndNoFileOfTheRun) {
  const auto expectRefused = [&](const std::string& arguments, const std::string& message) {
    const Outcome outcome = tool(arguments);
    EXPECT_EQ(outcome.exit_code, 1) << arguments;
    EXPECT_NE(outcome.err.find(message), std::string::npos) << outcome.err;
    EXPECT_EQ(outcome.out, "") << arguments;
  };
  const std::string scenario = variant("two-planar-arms-bar.yaml", {});
  const std::string original = readText(scenario);
  const fs::path unrun = dir / "unrun";
  expectRefused("run " + scenario + " --quiet --out " + unrun.string() + " --report " + scenario,
                "is the run's scenario file: --report would overwrite it");
  EXPECT_EQ(readText(scenario), original);
  EXPECT_FALSE(fs::exists(unrun));

  const fs::path out = dir / "bar";
  ASSERT_EQ(tool("run " + scenario + " --quiet --out " + out.string()).exit_code, 0);
  const std::string summary = readText(out / "summary.json");
  expectRefused("run " + scenario + " --quiet --out " + out.string() + " --report " + (out / "summary.json").string(),
                "is in the run's output folder (--out)");
  expectRefused("report " + out.string() + " --output " + (out / "summary.json").string(),
                "exists and is not an HTML report: not overwritten");
  expectRefused("report " + out.string() + " --output " + scenario, "exists and is not an HTML report");
  EXPECT_EQ(readText(out / "summary.json"), summary);
  EXPECT_EQ(readText(scenario), original);
  // An earlier report is replaced, in the folder too.
  ASSERT_EQ(tool("run " + scenario + " --quiet --out " + out.string() + " --report " + (out / "report.html").string()).exit_code, 0);
  EXPECT_EQ(tool("report " + out.string()).exit_code, 0);
}

// Text a user may have edited into a run's folder is data on the page, never markup: a name
// that closes the data block and opens a script stays inside the JSON.
TEST_F(ReportCommand, AHandEditedSceneCannotInjectMarkupIntoThePage) {
  const fs::path out = dir / "bar";
  ASSERT_EQ(tool("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + out.string()).exit_code, 0);
  nlohmann::json scene = nlohmann::json::parse(readText(out / "scene.json"));
  const std::string payload = "</script><script>document.title='owned'</script><!--";
  scene["chains"][0]["name"] = payload;
  std::ofstream(out / "scene.json") << scene.dump();
  std::string joints = readText(out / "joints.csv");
  std::ofstream(out / "joints.csv") << joints.replace(0, joints.find(','), "time_s</script><b>");
  ASSERT_EQ(tool("report " + out.string()).exit_code, 0);
  const std::string html = readText(out / "report.html");
  EXPECT_EQ(html.find(payload), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  std::size_t scripts = 0;
  for (std::size_t at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1)) ++scripts;
  EXPECT_EQ(scripts, 2u);  // the data block and the page's code, nothing else
  const nlohmann::json data = pageData(html);
  EXPECT_EQ(data["scene"]["chains"][0]["name"], payload);
  EXPECT_EQ(data["tables"]["joints.csv"]["columns"][0], "time_s</script><b>");
}

}  // namespace
