// The coopdyn tool end to end: exit codes, CSV columns, JSON fields, and no partial output
// after a failed or interrupted run.
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coopdyn/io/result_table.hpp"
#include "support/command_line.hpp"

namespace {

namespace fs = std::filesystem;

using coopdyn::testing::Outcome;
using coopdyn::testing::readText;

Outcome runTool(const std::string& arguments, const fs::path& scratch) {
  return coopdyn::testing::runTool(COOPDYN_BINARY, arguments, scratch);
}

class Cli : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("coopdyn_cli_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string example(const std::string& name) const { return (fs::path(COOPDYN_SOURCE_DIR) / "examples" / name).string(); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  // An example with each `from` replaced by its `to` (each must occur), written as `name`.
  std::string variantOf(const std::string& example_name, const std::vector<std::pair<std::string, std::string>>& edits,
                        const std::string& name) {
    std::string text = readText(example(example_name));
    for (const auto& [from, to] : edits) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return write(name, text);
  }
  std::string planarWith(const std::string& task) {
    std::string yaml = readText(example("two-planar-arms-bar.yaml"));
    yaml = yaml.substr(0, yaml.find("task:")) + task;
    return write("variant.yaml", yaml);
  }
};

TEST_F(Cli, HelpForEverySubcommand) {
  EXPECT_EQ(runTool("--help", dir).exit_code, 0);
  for (const char* sub : {"check", "run", "demo", "info"}) {
    const Outcome o = runTool(std::string(sub) + " --help", dir);
    EXPECT_EQ(o.exit_code, 0) << sub;
    EXPECT_NE(o.out.find("Usage"), std::string::npos) << sub;
  }
  EXPECT_NE(runTool("", dir).exit_code, 0);
}

TEST_F(Cli, CheckSummarisesTheSystem) {
  const Outcome text = runTool("check " + example("two-planar-arms-bar.yaml"), dir);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("closed-chain mobility: 3"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("grasp rank: 3 of 3"), std::string::npos) << text.out;
  const Outcome json = runTool("check --json " + example("two-puma560-box.yaml"), dir);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto summary = nlohmann::json::parse(json.out);
  EXPECT_EQ(summary["mobility"], 6);
  EXPECT_EQ(summary["grasp_rank"], 6);
  EXPECT_EQ(summary["dof_total"], 12);
  EXPECT_EQ(summary["ok"], true);
}

TEST_F(Cli, CheckReportsWhenAndWhichRobotLeavesTheWorkspace) {
  const std::string path = planarWith(
      "task:\n  object_trajectory:\n    waypoints:\n      - {time: 0, position: [0.2, 0.3, 0]}\n"
      "      - {time: 2, position: [0.2, 0.9, 0]}\n");
  const Outcome o = runTool("check " + path, dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.out.find("problems found"), std::string::npos) << o.out;
  EXPECT_NE(o.err.find(path + ":"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("task.object_trajectory: at t = "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("leaves the workspace"), std::string::npos) << o.err;
}

TEST_F(Cli, RunWritesCsvAndJson) {
  const fs::path out = dir / "results";
  const Outcome o = runTool("run " + example("two-planar-arms-bar.yaml") + " --json --out " + out.string(), dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto summary = nlohmann::json::parse(o.out);
  EXPECT_EQ(summary["mobility"], 3);
  for (const char* key : {"max_closure_error_m", "max_internal_force_N", "energy_drift_relative"}) {
    ASSERT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_LT(summary["max_closure_error_m"].get<double>(), 1e-8);
  EXPECT_NEAR(summary["max_internal_force_N"].get<double>(), 2.0, 0.1);  // the 2 N squeeze
  EXPECT_LT(summary["energy_drift_relative"].get<double>(), 1e-6);
  for (const char* file : {"joints.csv", "object.csv", "contact_wrenches.csv", "internal_forces.csv", "energy.csv"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  std::ifstream joints(out / "joints.csv");
  std::string header;
  std::getline(joints, header);
  EXPECT_EQ(header.rfind("time_s,arm1.j0.q_rad,arm1.j0.qd_rad_per_s,arm1.j0.tau_Nm", 0), 0u) << header;
  std::ifstream internal(out / "internal_forces.csv");
  std::getline(internal, header);
  EXPECT_NE(header.find("arm1-arm2.tension_N"), std::string::npos) << header;
  int rows = 0;
  for (std::string line; std::getline(joints, line);) ++rows;
  EXPECT_EQ(rows, 2000 / 20 + 1);
  EXPECT_TRUE(fs::is_empty(dir / "results") == false);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".coopdyn-staging"), std::string::npos);
  }
}

// The closed-loop example: its metrics in the JSON, its time series on disk, every control
// update counted, the squeeze held to within the force sensors' noise.
TEST_F(Cli, ControlRunReportsTrackingAndSqueezeErrors) {
  const fs::path out = dir / "control";
  const Outcome o = runTool("run " + example("unseren-two-puma560-transport.yaml") + " --json --out " + out.string(), dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto s = nlohmann::json::parse(o.out);
  for (const char* key : {"max_object_position_error_m", "rms_object_position_error_m", "max_object_orientation_error_rad",
                          "max_internal_force_error_N", "rms_internal_force_error_N", "final_object_position_error_m",
                          "max_passive_joint_torque_Nm", "peak_torque_Nm", "saturated_fraction", "max_closure_error_m"}) {
    ASSERT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["controller"], "decoupled");
  EXPECT_LT(s["max_object_position_error_m"].get<double>(), 1e-3);
  EXPECT_LT(s["rms_internal_force_error_N"].get<double>(), 0.5);
  EXPECT_EQ(s["max_passive_joint_torque_Nm"].get<double>(), 0.0);
  EXPECT_EQ(s["peak_torque_Nm"]["left"].size(), 6u);
  EXPECT_EQ(s["control_updates"].get<int>(), 3500);
  for (const char* file : {"joints.csv", "control_object.csv", "control_joints.csv"}) EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream object(out / "control_object.csv");
  std::string header;
  std::getline(object, header);
  EXPECT_EQ(header.rfind("time_s,reference_px_m", 0), 0u) << header;
  EXPECT_NE(header.find("measured_px_m"), std::string::npos);
  EXPECT_NE(header.find("left.internal_force_reference_fx_N"), std::string::npos);
  int rows = 0;
  for (std::string line; std::getline(object, line);) ++rows;
  EXPECT_EQ(rows, 3500 / 10 + 1);
}

// A CSV file's columns by name (every value a number).
std::map<std::string, std::vector<double>> readColumns(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (const std::string& name : names) {
      std::getline(row, cell, ',');
      columns[name].push_back(std::stod(cell));
    }
  }
  return columns;
}

// Tinós & Terra's simulation, Figs. 1–3 from the CSV: the passive joint receives no torque and
// swings, the two force components of the squeeze reach their reference after the step and stay
// there while the bar moves, the moment is the uncontrolled one, the bar ends at its set-point.
TEST_F(Cli, PassiveJointRunReproducesTheFiguresSeries) {
  const fs::path out = dir / "tinos";
  const Outcome o = runTool("run " + example("tinos-terra-passive-joint.yaml") + " --json --out " + out.string(), dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto s = nlohmann::json::parse(o.out);
  EXPECT_EQ(s["controller"], "passive_joint");
  EXPECT_EQ(s["uncontrolled_squeeze_component"], "robot 'arm1' n_z");
  EXPECT_EQ(s["max_passive_joint_torque_Nm"].get<double>(), 0.0);
  EXPECT_LT(s["final_object_position_error_m"].get<double>(), 2e-3);
  EXPECT_LT(s["final_object_orientation_error_rad"].get<double>(), 0.01);
  EXPECT_GT(s["max_squeeze_force_error_N"].get<double>(), 0.5);  // the step's transient
  EXPECT_EQ(s["control_updates"].get<int>(), 7000 / 8);  // at 0, 8 ms, …, 6.992 s
  const auto object = readColumns(out / "control_object.csv");
  const auto joints = readColumns(out / "control_joints.csv");
  const auto& t = object.at("time_s");
  double settled = 0, swing_min = INFINITY, swing_max = -INFINITY;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(joints.at("arm1.j0.tau_applied")[k], 0.0);
    swing_min = std::min(swing_min, joints.at("arm1.j0.q_measured")[k]);
    swing_max = std::max(swing_max, joints.at("arm1.j0.q_measured")[k]);
    if (t[k] < 1.5) continue;
    for (const char* c : {"fx_N", "fy_N"}) {
      settled = std::max(settled, std::abs(object.at(std::string("arm1.squeeze_") + c)[k] -
                                           object.at(std::string("arm1.squeeze_reference_") + c)[k]));
    }
  }
  EXPECT_LT(settled, 0.3);  // noise 0.1 N per axis on the end-effector forces
  EXPECT_GT(swing_max - swing_min, 0.1);  // the passive joint moves with the chain
  EXPECT_NEAR(object.at("arm1.squeeze_reference_fx_N").front(), 2.0, 1e-9);
}

// Mattone & De Luca's cell end to end: the keys the issue names, and the heat of sliding against
// its closed form. With the path s(t) = s₀ + D σ(t/T) tracked and λ_RP = 10 N, the viscous heat is
// λ_RP K_F ∫ ṡ² dt = λ_RP K_F (D²/T) ∫₀¹ σ'² = λ_RP K_F (D²/T) (10/7) for the quintic σ.
TEST_F(Cli, FinishingCellRunsAndReportsItsTask) {
  const fs::path out = dir / "cell";
  const Outcome o = runTool("run " + example("mattone-deluca-finishing-cell.yaml") + " --json --out " + out.string(), dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto s = nlohmann::json::parse(o.out);
  EXPECT_EQ(s["controller"], "hybrid_motion_force");
  EXPECT_EQ(s["kind"], "general_contacts");
  EXPECT_EQ(s["status"], "completed");
  EXPECT_LT(s["max_normal_force_error_N"].get<double>(), 0.5);
  EXPECT_LT(s["max_surface_path_error_m"].get<double>(), 1e-4);
  EXPECT_LT(s["max_workpiece_pose_error_m"].get<double>(), 1e-4);
  EXPECT_LT(s["structural_check_residual"].get<double>(), 1e-9);
  EXPECT_EQ(s["max_passive_joint_torque_Nm"].get<double>(), 0.0);
  const double heat = 10 * 5 * (0.1 * 0.1 / 3.4) * (10.0 / 7.0);
  EXPECT_NEAR(s["friction_work_J"].get<double>(), heat, 0.01 * heat);
  EXPECT_NEAR(s["peak_friction_force_N"].get<double>(), 10 * 5 * 1.875 * 0.1 / 3.4, 0.05);
  const auto motion = readColumns(out / "general_contact.csv");
  EXPECT_NEAR(motion.at("scara.s1_m").back(), -0.08, 1e-4);
  EXPECT_NEAR(motion.at("scara.normal_force_reference_N").front(), 10.0, 1e-12);
  const Outcome check = runTool("check " + example("mattone-deluca-finishing-cell.yaml"), dir);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("scara (built-in scara) slides on 'crest'"), std::string::npos) << check.out;
}

// Two seven-joint arms (the catalogue's Panda) under the decoupled controller: the box tracked
// and squeezed as the six-joint arms' is, the arms kept off their limits by the posture task, and
// the initial inverse kinematics nearer the preferred joints than a solution from elsewhere.
TEST_F(Cli, TwoPandasCarryTheBoxWithTheirSelfMotionOnAPosture) {
  const Outcome o = runTool("run " + example("two-panda-transport.yaml") + " --json --out " + (dir / "panda").string(), dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto s = nlohmann::json::parse(o.out);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["dof_total"], 14);
  EXPECT_EQ(s["mobility"], 8);  // 14 joints − 6 closure constraints: the object's 6 and one self-motion per arm
  EXPECT_LT(s["max_object_position_error_m"].get<double>(), 1e-4);
  EXPECT_LT(s["max_internal_force_error_N"].get<double>(), 0.5);  // the force sensors' noise is 0.3 N an axis
  EXPECT_LT(s["max_closure_error_m"].get<double>(), 1e-9);
  for (const char* arm : {"left", "right"}) EXPECT_GT(s["min_joint_limit_margin_rad"][arm].get<double>(), 0.5) << arm;
}

// The hardware case and the spatial fault: zero torque where no actuator is, and the set-point
// reached all the same.
TEST_F(Cli, PassiveJointAirTableAndSpatialFault) {
  const Outcome table = runTool("run " + example("tinos-terra-air-table.yaml") + " --json --out " + (dir / "t").string(), dir);
  ASSERT_EQ(table.exit_code, 0) << table.err;
  const auto a = nlohmann::json::parse(table.out);
  EXPECT_EQ(a["max_passive_joint_torque_Nm"].get<double>(), 0.0);
  EXPECT_EQ(a["peak_torque_Nm"]["arm2"][0].get<double>(), 0.0);
  EXPECT_LT(a["final_object_position_error_m"].get<double>(), 2e-3);
  EXPECT_EQ(a["control_period_s"].get<double>(), 0.06);
  const Outcome check = runTool("check " + example("passive-joint-two-puma560-fault.yaml"), dir);
  EXPECT_NE(check.out.find("fault: robot 'left' joint 3 swings free from 1.2 s"), std::string::npos) << check.out;
  const Outcome fault = runTool("run " + example("passive-joint-two-puma560-fault.yaml") + " --json --out " + (dir / "f").string(), dir);
  ASSERT_EQ(fault.exit_code, 0) << fault.err;
  const auto f = nlohmann::json::parse(fault.out);
  EXPECT_EQ(f["max_passive_joint_torque_Nm"].get<double>(), 0.0);
  EXPECT_EQ(f["uncontrolled_squeeze_component"].get<std::string>().rfind("robot 'left' ", 0), 0u);
  EXPECT_LT(f["max_object_position_error_m"].get<double>(), 2e-3);
  const auto joints = readColumns(dir / "f" / "control_joints.csv");
  bool torque_before = false;
  for (std::size_t k = 0; k < joints.at("time_s").size(); ++k) {
    const double tau = joints.at("left.j3.tau_applied")[k];
    if (joints.at("time_s")[k] < 1.2) torque_before = torque_before || tau != 0;
    if (joints.at("time_s")[k] >= 1.2) {
      EXPECT_EQ(tau, 0.0) << "t = " << joints.at("time_s")[k];
    }
  }
  EXPECT_TRUE(torque_before);
}

// `check` refuses what `run` would, with the same location and message, for what only the run's
// model, its platform along the path or its controller used to find out.
TEST_F(Cli, CheckRefusesWhatARunWouldRefuse) {
  auto bothRefuse = [&](const std::string& file, const std::vector<std::string>& fragments) {
    const Outcome check = runTool("check " + file, dir);
    const Outcome run = runTool("run " + file + " --out " + (dir / "refused").string(), dir);
    EXPECT_EQ(check.exit_code, 1) << check.out << check.err;
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(check.err, run.err);
    for (const std::string& fragment : fragments) EXPECT_NE(check.err.find(fragment), std::string::npos) << fragment << "\n" << check.err;
    EXPECT_EQ(check.err.find(".cpp"), std::string::npos) << check.err;
    EXPECT_FALSE(fs::exists(dir / "refused"));
  };
  // A planar system with a robot whose joints leave the plane (a SCARA's quill slides along z).
  bothRefuse(variantOf("two-planar-arms-bar.yaml",
                       {{"model: planar3r", "model: scara"}, {"ik_seed_deg: [141.4, -82.76, -58.64]", "ik_seed_deg: [140, -80, 0, -60]"}},
                       "planar_scara.yaml"),
             {"planar_scara.yaml:", "robots[0]", "joint 2", "slides out of the plane"});

  // A hexapod whose legs coincide in pairs (each pair shares its base and its plate point).
  bothRefuse(variantOf("mattone-deluca-finishing-cell.yaml",
                       {{"base_half_angle_deg: 10", "base_half_angle_deg: 60"}, {"plate_half_angle_deg: 10", "plate_half_angle_deg: 0"}},
                       "coincident_legs.yaml"),
             {"coincident_legs.yaml:", "platform", "span only 3 of the plate's 6", "legs 1 and 2 coincide"});

  // Faults that leave the passive-joint controller fewer actuated joints than the bar has
  // degrees of freedom.
  bothRefuse(planarWith(R"(task:
  duration: 0.2
  time_step: 0.001
  object_trajectory:
    waypoints:
      - {time: 0, position: [0.2, 0.3, 0]}
      - {time: 0.2, position: [0.2, 0.3, 0]}
controller:
  type: passive_joint
  faults:
    - {robot: arm1, joint: 0, time: 0.05}
    - {robot: arm1, joint: 1, time: 0.05}
    - {robot: arm2, joint: 2, time: 0.1}
    - {robot: arm2, joint: 1, time: 0.1}
)"),
             {"variant.yaml:", "controller", "robot 'arm1' joint 0, robot 'arm1' joint 1, robot 'arm2' joint 1, robot 'arm2' joint 2",
              "leave 2 actuated joints for the object's 3"});

  // Runs no machine can take: too many recorded samples, too many steps, a load distribution of
  // more samples than memory holds (its count would not fit an int: it once ran 2 samples).
  for (const auto& [duration, name, fragment] :
       {std::tuple<const char*, const char*, const char*>{"duration: 2500", "many_samples.yaml", "set output.record_every to 2 or more"},
        {"duration: 20000", "many_steps.yaml", "more than 10^7 (hours of computing): raise task.time_step"}}) {
    bothRefuse(variantOf("two-planar-arms-bar.yaml", {{"duration: 2.0", duration}, {"record_every: 20", "record_every: 1"}}, name),
               {std::string(name) + ":", "task:", fragment});
  }
  bothRefuse(variantOf("zhao2000-two-puma262-disk.yaml",
                       {{"{time: 10, joints_deg", "{time: 30000, joints_deg"}, {"sample_rate_hz: 100", "sample_rate_hz: 100000"}},
                       "many_distributions.yaml"),
             {"many_distributions.yaml:", "task:", "more than 2 x 10^6", "lower load_distribution.sample_rate_hz"});
}

// `check` runs the first steps of every kind of run that integrates (the dry start), so a setting
// the run cannot hold from its start is refused by both, whether the run fails in its very first
// step (it throws: nothing to keep) or a few steps in (it keeps them). A scenario that holds is
// still ok, its JSON saying so.
TEST_F(Cli, CheckRunsTheFirstStepsAndRefusesWhatTheyCannotHold) {
  auto refusedAtStart = [&](const std::string& file, const std::string& fragment) {
    const Outcome check = runTool("check " + file, dir);
    EXPECT_EQ(check.exit_code, 1) << check.out << check.err;
    EXPECT_NE(check.err.find("the run fails in its first steps"), std::string::npos) << check.err;
    EXPECT_NE(check.err.find(fragment), std::string::npos) << fragment << "\n" << check.err;
    EXPECT_NE(check.out.find("problems found"), std::string::npos) << check.out;
    EXPECT_EQ(check.out.find("\nok\n"), std::string::npos) << check.out;
    const Outcome json = runTool("check --json " + file, dir);
    const auto summary = nlohmann::json::parse(json.out);
    EXPECT_EQ(summary["ok"], false);
    EXPECT_NE(summary["start_failure"].get<std::string>().find(fragment), std::string::npos);
    const Outcome run = runTool("run " + file + " --out " + (dir / "started").string(), dir);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find(fragment), std::string::npos) << run.err;
  };
  auto pushing = [&](const std::string& force) {
    return variantOf("mattone-deluca-finishing-cell.yaml", {{"normal_force_N: 10", "normal_force_N: " + force}}, "push_" + force + ".yaml");
  };
  // 10¹² N: the tool loses its contact in the first step.
  refusedAtStart(pushing("1e12"), "robot 'scara' would have to pull on the workpiece");
  // 10⁴ N: the integration of the stiff closed chain goes bad within a few steps.
  refusedAtStart(pushing("1e4"), "the energy balance drifted");
  // A fixed-grasp simulation spun so fast that a joint passes its end stop in the first step.
  refusedAtStart(planarWith("task:\n  duration: 2.0\n  time_step: 0.001\n  torques: hold\n"
                            "  initial_object_twist: [0, 0, 0, 0, 0, 1e4]\n"),
                 "past its upper limit");

  for (const char* name : {"mattone-deluca-finishing-cell.yaml", "unseren-two-puma560-transport.yaml", "two-planar-arms-bar.yaml"}) {
    const Outcome held = runTool("check --json " + example(name), dir);
    ASSERT_EQ(held.exit_code, 0) << name << held.err;
    const auto summary = nlohmann::json::parse(held.out);
    EXPECT_TRUE(summary["start_failure"].is_null()) << name;
    EXPECT_EQ(summary["ok"], true) << name;
  }
}

TEST_F(Cli, BadFileGivesOneLineErrorAndExitCode) {
  const std::string path = write("bad.yaml", "name: x\nrobts: []\n");
  const Outcome o = runTool("check " + path, dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find(path + ":2:1: robts: unknown field 'robts'; did you mean 'robots'?"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
}

TEST_F(Cli, FailedRunLeavesNoPartialOutput) {
  // arm1 starts stretched straight along its grasp's axis: a singular closed chain.
  const std::string path = write("singular.yaml", R"(name: singular
planar: true
gravity: [0, -9.8, 0]
robots:
  - {name: arm1, model: planar3r, initial_joints_deg: [0, 0, 0]}
  - {name: arm2, model: planar3r, base: {position: [1.0, 0, 0]}, ik_seed_deg: [102.5, 155, -77.5]}
object: {mass: 2.5, inertia: {ixx: 0.0001, iyy: 0.0022, izz: 0.0022}, pose: {position: [0.659, 0, 0]}}
grasps:
  - {robot: arm1, frame: {position: [-0.05, 0, 0]}}
  - {robot: arm2, frame: {position: [0.05, 0, 0], rpy_deg: [0, 0, 180]}}
task: {duration: 1}
)");
  const fs::path out = dir / "failed";
  const Outcome o = runTool("run " + path + " --out " + out.string(), dir);
  EXPECT_EQ(o.exit_code, 2) << o.out << o.err;
  EXPECT_NE(o.err.find("at t = 0 s: robot 'arm1' cannot move its end-effector"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(o.out.empty()) << o.out;
}

TEST_F(Cli, InterruptedRunLeavesNoPartialOutput) {
  const std::string path = planarWith("task:\n  duration: 10000\n  torques: hold\n");
  const fs::path out = dir / "interrupted";
  const pid_t child = ::fork();
  if (child == 0) {
    ::execl(COOPDYN_BINARY, COOPDYN_BINARY, "run", path.c_str(), "--quiet", "--out", out.c_str(), nullptr);
    ::_exit(127);
  }
  ::usleep(800 * 1000);
  EXPECT_TRUE(fs::exists(out));  // staging while it runs
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(out));
}

// A file too big to parse in reasonable memory is refused before parsing; one that is allowed but
// slow to parse can be interrupted while it is read, and leaves nothing.
TEST_F(Cli, ParsingIsBoundedAndInterruptible) {
  std::string many = "name: many\nrobots: [";
  for (int k = 0; k < 1100000; ++k) many += "1,";
  const Outcome refused = runTool("check " + write("many.yaml", many + "1]\n"), dir);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("more than the 1000000 a scenario file may (refused before parsing)"), std::string::npos)
      << refused.err;
  std::string slow = "name: slow\nrobots: [";
  for (int k = 0; k < 900000; ++k) slow += "1,";
  const std::string path = write("slow.yaml", slow + "1]\n");
  const fs::path out = dir / "slow";
  const pid_t child = ::fork();
  if (child == 0) {
    ::execl(COOPDYN_BINARY, COOPDYN_BINARY, "run", path.c_str(), "--quiet", "--out", out.c_str(), nullptr);
    ::_exit(127);
  }
  ::usleep(300 * 1000);
  const auto sent = std::chrono::steady_clock::now();
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_LT(std::chrono::steady_clock::now() - sent, std::chrono::seconds(2));
  EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0));
  EXPECT_FALSE(fs::exists(out));
}

// Hardening: each class of bad input (issue 19) gets one line on standard error, exit 1, and leaves
// nothing behind — no output folder, no staging folder.
TEST_F(Cli, EveryClassOfBadInputIsOneLineAndLeavesNothing) {
  const std::string bar = readText(example("two-planar-arms-bar.yaml"));
  int variants = 0;
  const auto variant = [&](const std::string& from, const std::string& to) {
    std::string text = bar;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return write("variant" + std::to_string(++variants) + ".yaml", text);
  };
  const std::string urdf = readText((fs::path(COOPDYN_SOURCE_DIR) / "tests" / "data" / "two_link_arm.urdf").string());
  std::string mimic = urdf;
  mimic.insert(mimic.find("</joint>", mimic.find("name=\"elbow\"")), "<mimic joint=\"shoulder\" multiplier=\"1\"/>");
  const std::string mimic_path = write("mimic.urdf", mimic);
  fs::create_directories(dir / "a_folder.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {write("key.yaml", "{[1]: 2}\n"), "a field name must be a plain word"},
      {variant("  - name: arm1\n", "  - ? {name: C}\n    : 1\n  - name: arm1\n"), "a field name must be a plain word"},
      {variant("name: bar", "name: \"b\xff" "ar\""), "not valid UTF-8"},
      {(dir / "a_folder.yaml").string(), "is a folder, not a scenario file"},
      {variant("  time_step: 0.001", "  time_step: 3.0"), "the time step (3 s) exceeds the duration (2 s)"},
      {variant("  time_step: 0.001", "  time_step: 1e-300"), "steps of 1e-300 s"},
      {variant("  torques: hold", "  torques: hold\n  duration: 3"), "field 'duration' is given twice (first on line"},
      {variant("    base: {position: [0, 0, 0]}", "    base: {position: [0, 0, 0]}\n    passive_joints: [0, 0]"),
       "passive joint 0 is listed twice"},
      {variant("inertia: {ixx: 0.0001, iyy: 0.0022, izz: 0.0022}", "inertia: {ixx: 0.0001, iyy: 0.0002, izz: 0.0022}"),
       "triangle inequality"},
      {variant("  mass: 2.5", "  mass: 2.5e300"), "at most 1e6 kg"},
      {variant("name: bar", "name: \"b,ar\""), "a name must not hold"},
      {variant("name: bar", "name: \"b\\nar\""), "a name must not hold"},
      {variant("name: two-planar-arms-bar", "name: ../../escaped"), "a name must not hold"},
      {variant("    model: planar3r\n    base: {position: [0.4",
               "    urdf: " + mimic_path + "\n    base: {position: [0.4"),
       "mimics joint 'shoulder'"},
  };
  for (const auto& [path, fragment] : cases) {
    const fs::path out = dir / "out";
    const Outcome o = runTool("run " + path + " --json --out " + out.string(), dir);
    EXPECT_EQ(o.exit_code, 1) << path << ": " << o.err;
    EXPECT_NE(o.err.find(fragment), std::string::npos) << "'" << o.err << "' lacks '" << fragment << "'";
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
    EXPECT_FALSE(fs::exists(out)) << fragment;
  }
  // A DH table with an angle in two units, a passive flag of 2.
  const std::string both = write("dh.yaml", R"(name: dh
robots:
  - {name: r, dh: {convention: standard, columns: [a, alpha, d, theta, theta_deg], rows: [[0.3, 0, 0, 0, 0]]}}
object: {mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}, pose: {position: [0.3, 0, 0]}}
grasps: [{robot: r}]
task: {duration: 1}
)");
  EXPECT_NE(runTool("check " + both, dir).err.find("gives both 'theta' and 'theta_deg'"), std::string::npos);
  const std::string two = write("dh2.yaml", R"(name: dh
robots:
  - {name: r, dh: {convention: standard, columns: [a, alpha, d, theta, passive], rows: [[0.3, 0, 0, 0, 2]]}}
object: {mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}, pose: {position: [0.3, 0, 0]}}
grasps: [{robot: r}]
task: {duration: 1}
)");
  EXPECT_NE(runTool("check " + two, dir).err.find("passive must be 0 (actuated) or 1 (passive)"), std::string::npos);
}

TEST_F(Cli, TheNewcomersCommands) {
  const Outcome version = runTool("--version", dir);
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("coopdyn 0.", 0), 0u) << version.out;
  const Outcome unknown = runTool("frobnicate", dir);
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'"), std::string::npos) << unknown.err;
  const Outcome missing = runTool("info some/path.urdf", dir);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("some/path.urdf: file not found"), std::string::npos) << missing.err;
  const Outcome device = runTool("info /dev/zero", dir);
  EXPECT_EQ(device.exit_code, 1);
  EXPECT_NE(device.err.find("not a regular file"), std::string::npos) << device.err;
  // The README's own example is outside the PUMA's limits: said, and still described.
  const Outcome limits = runTool("info puma560 --q-deg 0,45,180,0,45,0", dir);
  EXPECT_EQ(limits.exit_code, 0);
  EXPECT_NE(limits.err.find("warning: joint 2 ('joint3')"), std::string::npos) << limits.err;
  const Outcome scara = runTool("info scara --q-deg 10,20,0.1,30", dir);
  EXPECT_NE(scara.out.find("0.200 m"), std::string::npos) << scara.out;  // the quill's limit in metres
  EXPECT_NE(scara.out.find("0.100 m"), std::string::npos) << scara.out;  // and its value
  EXPECT_EQ(scara.out.find("-0 "), std::string::npos) << scara.out;
  // check says what it followed.
  const Outcome followed = runTool("check " + example("tinos-terra-passive-joint.yaml"), dir);
  EXPECT_NE(followed.out.find("checked along the object trajectory: 5 waypoints, 7 s"), std::string::npos) << followed.out;
}

// Two runs of different analyses into one folder: the second leaves none of the first's files.
TEST_F(Cli, RerunningIntoAFolderReplacesThePreviousRunsFiles) {
  const fs::path out = dir / "same";
  ASSERT_EQ(runTool("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + out.string(), dir).exit_code, 0);
  EXPECT_TRUE(fs::exists(out / "joints.csv"));
  std::ofstream(out / "mine.txt") << "a user's own file\n";
  ASSERT_EQ(runTool("run " + example("zhao2000-two-puma262-disk.yaml") + " --quiet --out " + out.string(), dir).exit_code, 0);
  EXPECT_TRUE(fs::exists(out / "distribution.csv"));
  EXPECT_FALSE(fs::exists(out / "joints.csv"));
  EXPECT_TRUE(fs::exists(out / "mine.txt"));
}

// Every file a run of any kind writes is one a rerun may remove (coopdyn::io::isRunFileName): a
// table added to io without its name there would be left behind by the next run.
TEST_F(Cli, EveryFileARunWritesIsNamedAsARunsFile) {
  for (const auto& entry : fs::directory_iterator(fs::path(COOPDYN_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".yaml") continue;
    const fs::path out = dir / entry.path().stem();
    ASSERT_EQ(runTool("run " + entry.path().string() + " --quiet --out " + out.string(), dir).exit_code, 0) << entry.path();
    for (const auto& file : fs::directory_iterator(out)) {
      const std::string name = file.path().filename().string();
      if (name != ".coopdyn-files") EXPECT_TRUE(coopdyn::io::isRunFileName(name)) << name << " of " << entry.path().filename();
    }
  }
}

// A hand-edited folder: the manifest made to list the scenario itself and files of one's own
// (one named like a table), and a file of the last run edited since. The next run removes none
// of them: only what the last run wrote, unchanged, goes.
TEST_F(Cli, ARerunRemovesOnlyTheUnchangedFilesOfTheLastRun) {
  const fs::path out = dir / "edited";
  fs::create_directories(out);
  fs::copy_file(example("two-planar-arms-bar.yaml"), out / "bar.yaml");
  ASSERT_EQ(runTool("run " + (out / "bar.yaml").string() + " --quiet --out " + out.string(), dir).exit_code, 0);
  std::ofstream(out / "notes.txt") << "mine\n";
  std::ofstream(out / "my_table.csv") << "a,b\n1,2\n";
  std::ofstream(out / "energy.csv", std::ios::app) << "# my remark\n";
  std::ofstream(out / "mine.json") << "{}\n";
  // mine.json listed with its true size and time: a name no run writes is still never removed.
  const coopdyn::io::ManifestEntry mine = coopdyn::io::ManifestEntry::of(out, "mine.json");
  std::ofstream(out / ".coopdyn-files", std::ios::app) << "bar.yaml\t10\t0\nnotes.txt\nmy_table.csv\t10\t0\n../outside.csv\t1\t1\n"
                                                       << "mine.json\t" << mine.size << "\t" << mine.written << "\n";
  ASSERT_EQ(runTool("run " + example("zhao2000-two-puma262-disk.yaml") + " --quiet --out " + out.string(), dir).exit_code, 0);
  for (const char* kept : {"bar.yaml", "notes.txt", "my_table.csv", "energy.csv", "mine.json"}) EXPECT_TRUE(fs::exists(out / kept)) << kept;
  EXPECT_FALSE(fs::exists(out / "joints.csv"));  // the last run's, unchanged
  EXPECT_TRUE(fs::exists(out / "distribution.csv"));
  // The report reads the new manifest's tables.
  const Outcome report = runTool("report " + out.string() + " --output " + (dir / "edited.html").string(), dir);
  EXPECT_EQ(report.exit_code, 0) << report.err;

  // A folder of an older version, whose manifest has bare names: its report still finds the
  // tables, and a rerun, which cannot tell whether they are still its own, removes none of them.
  const fs::path old_folder = dir / "older";
  ASSERT_EQ(runTool("run " + example("two-planar-arms-bar.yaml") + " --quiet --out " + old_folder.string(), dir).exit_code, 0);
  std::string bare;
  for (const coopdyn::io::ManifestEntry& entry : coopdyn::io::readManifest(old_folder)) bare += entry.name + "\n";
  std::ofstream(old_folder / ".coopdyn-files", std::ios::trunc) << bare;
  const Outcome old_report = runTool("report " + old_folder.string() + " --output " + (dir / "older.html").string(), dir);
  ASSERT_EQ(old_report.exit_code, 0) << old_report.err;
  EXPECT_NE(readText(dir / "older.html").find("joints.csv"), std::string::npos);
  ASSERT_EQ(runTool("run " + example("zhao2000-two-puma262-disk.yaml") + " --quiet --out " + old_folder.string(), dir).exit_code, 0);
  EXPECT_TRUE(fs::exists(old_folder / "joints.csv"));
}

// A run gone bad stops at a limit with exit 2 and keeps what it computed, marked failed; a limit
// passed at the first sample writes nothing and names the robot, its joints and the time.
TEST_F(Cli, ARunPastItsLimitsKeepsItsResultsMarkedFailed) {
  const std::string bar = readText(example("two-planar-arms-bar.yaml"));
  const auto with = [&](const std::string& limits) {
    std::string text = bar;
    const std::string hold = "  torques: hold";
    text.replace(text.find(hold), hold.size(), hold + "\n  limits: " + limits);
    return write("limits.yaml", text);
  };
  const fs::path out = dir / "partial";
  // RK4's own error in the energy balance is far above 1e-15 of the energy after a step or two.
  const Outcome drift = runTool("run " + with("{energy_drift: 1.0e-15}") + " --json --out " + out.string(), dir);
  EXPECT_EQ(drift.exit_code, 2) << drift.err;
  EXPECT_NE(drift.err.find("past the limit of 1e-15 (task.limits.energy_drift)"), std::string::npos) << drift.err;
  EXPECT_NE(drift.err.find("the results up to then are written (status: failed)"), std::string::npos) << drift.err;
  const auto s = nlohmann::json::parse(drift.out);
  EXPECT_EQ(s["status"], "failed");
  const double failed_at = s["failed_at_s"].get<double>();
  EXPECT_GT(failed_at, 0);
  EXPECT_LT(failed_at, 2.0);
  const auto object = readColumns(out / "object.csv");
  EXPECT_LE(object.at("time_s").back(), failed_at + 1e-12);
  EXPECT_GT(object.at("time_s").size(), 1u);
  const fs::path none = dir / "none";
  const Outcome singular = runTool("run " + with("{singularity: 0.9}") + " --out " + none.string(), dir);
  EXPECT_EQ(singular.exit_code, 2);
  EXPECT_NE(singular.err.find("at t = 0 s: robot 'arm1' is at a singular configuration (q = ["), std::string::npos)
      << singular.err;
  EXPECT_FALSE(fs::exists(none));
  const Outcome fine = runTool("run " + example("two-planar-arms-bar.yaml") + " --json --out " + (dir / "fine").string(), dir);
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  const auto f = nlohmann::json::parse(fine.out);
  EXPECT_EQ(f["status"], "completed");
  EXPECT_TRUE(f["failed_at_s"].is_null());
  EXPECT_EQ(f["nearest_singularity"].size(), 2u);
  EXPECT_GT(f["nearest_singularity"][0]["ratio"].get<double>(), 1e-3);
}

// A chain left to fall reaches a singular arm inside an integration stage, between the samples the
// singularity watch reads: the failure names the robot, not the object's inertia. (Its joints pass
// their end stops first, so this run is told not to watch them.)
TEST_F(Cli, AChainFallingIntoASingularityNamesTheRobot) {
  std::string box = readText(example("two-puma560-box.yaml"));
  const std::string hold = "torques: hold";
  box.replace(box.find(hold), hold.size(), "torques: zero\n  limits: {joint_limits: false}");
  box.erase(box.find("  squeeze_N:"), box.find('\n', box.find("  squeeze_N:")) + 1 - box.find("  squeeze_N:"));  // zero torques hold none
  const Outcome fall = runTool("run " + write("fall.yaml", box) + " --out " + (dir / "fall").string(), dir);
  EXPECT_EQ(fall.exit_code, 2) << fall.err;
  EXPECT_NE(fall.err.find("is at a singular configuration"), std::string::npos) << fall.err;
  EXPECT_NE(fall.err.find("robot '"), std::string::npos) << fall.err;
  EXPECT_EQ(fall.err.find("effective inertia"), std::string::npos) << fall.err;
}

// The box's arms left to fall pass their joints' end stops before anything else: the run stops
// there, naming the joint, the time and the value, and keeps what it computed; a completed run
// reports each robot's least margin to its limits.
TEST_F(Cli, AJointPastItsEndStopStopsTheRunAndKeepsItsResults) {
  std::string box = readText(example("two-puma560-box.yaml"));
  const std::string hold = "torques: hold";
  box.replace(box.find(hold), hold.size(), "torques: zero");
  box.erase(box.find("  squeeze_N:"), box.find('\n', box.find("  squeeze_N:")) + 1 - box.find("  squeeze_N:"));  // zero torques hold none
  const fs::path out = dir / "end_stop";
  const Outcome fall = runTool("run " + write("fall.yaml", box) + " --json --out " + out.string(), dir);
  EXPECT_EQ(fall.exit_code, 2) << fall.err;
  EXPECT_NE(fall.err.find("at t = 0.48"), std::string::npos) << fall.err;
  EXPECT_NE(fall.err.find("robot 'right' joint 1 is at -45.5"), std::string::npos) << fall.err;
  EXPECT_NE(fall.err.find("outside its range [-45.000, 225.000] deg (past its lower limit)"), std::string::npos) << fall.err;
  const auto summary = nlohmann::json::parse(fall.out);
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_LT(summary["min_joint_limit_margin_rad"]["right"].get<double>(), 0);
  EXPECT_TRUE(summary["min_joint_limit_margin_m"]["right"].is_null());  // a PUMA has no prismatic joint
  EXPECT_TRUE(fs::exists(out / "summary.json"));

  const Outcome held = runTool("run " + example("two-puma560-box.yaml") + " --json", dir);
  ASSERT_EQ(held.exit_code, 0) << held.err;
  const auto margins = nlohmann::json::parse(held.out)["min_joint_limit_margin_rad"];
  for (const char* robot : {"left", "right"}) EXPECT_GT(margins[robot].get<double>(), 0.05) << robot;
}

// The same for general contacts: the contacts' error and the energy balance with the heat of
// friction are watched; a key of the cooperative files' limits that means nothing here is refused.
TEST_F(Cli, AGeneralContactRunPastItsLimitsKeepsItsResultsMarkedFailed) {
  const std::string cell = readText(example("mattone-deluca-finishing-cell.yaml"));
  const auto with = [&](const std::string& limits) {
    std::string text = cell;
    const std::string task = "task:\n";
    text.replace(text.find(task), task.size(), task + "  limits: " + limits + "\n");
    return write("cell.yaml", text);
  };
  const fs::path out = dir / "partial";
  const Outcome drift = runTool("run " + with("{energy_drift: 1.0e-15}") + " --json --out " + out.string(), dir);
  EXPECT_EQ(drift.exit_code, 2) << drift.err;
  EXPECT_NE(drift.err.find("past the limit of 1e-15 (task.limits.energy_drift)"), std::string::npos) << drift.err;
  EXPECT_NE(drift.err.find("the results up to then are written (status: failed)"), std::string::npos) << drift.err;
  const auto s = nlohmann::json::parse(drift.out);
  EXPECT_EQ(s["status"], "failed");
  EXPECT_GT(s["failed_at_s"].get<double>(), 0);
  const auto motion = readColumns(out / "general_contact.csv");
  EXPECT_GT(motion.at("time_s").size(), 1u);
  EXPECT_LE(motion.at("time_s").back(), s["failed_at_s"].get<double>() + 1e-12);
  const Outcome singular = runTool("check " + with("{singularity: 1.0e-5}"), dir);
  EXPECT_EQ(singular.exit_code, 1);
  EXPECT_NE(singular.err.find("singularity"), std::string::npos) << singular.err;
}

TEST_F(Cli, DemoRunsWithNoFile) {
  const Outcome o = runTool("demo --json", dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto summary = nlohmann::json::parse(o.out);
  EXPECT_EQ(summary["mobility"], 6);
  EXPECT_EQ(summary["scenario"], "two-puma560-box");
}

TEST_F(Cli, InfoDescribesARobot) {
  const Outcome o = runTool("info puma560 --q-deg 0,45,180,0,45,0", dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("gravity torques"), std::string::npos);
  EXPECT_NE(o.out.find("31.6"), std::string::npos) << o.out;  // Corke's g(qn)
  const Outcome bad = runTool("info puma560 --q-deg 1,2", dir);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("expected 6, got 2"), std::string::npos) << bad.err;
}

}  // namespace

namespace coopdyn {
namespace {

TEST_F(Cli, ZhaoLoadDistributionGivesThePapersComparisons) {
  const fs::path out = dir / "zhao";
  const Outcome o = runTool("run " + example("zhao2000-two-puma262-disk.yaml") + " --json --out " + out.string(), dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto summary = nlohmann::json::parse(o.out);
  for (const char* key : {"peak_torque_single_Nm", "peak_torque_min_torque_Nm", "peak_torque_min_power_Nm"}) {
    ASSERT_TRUE(summary.contains(key)) << key;
    ASSERT_EQ(summary[key].size(), 2u) << key;
    EXPECT_EQ(summary[key][0].size(), 6u) << key;
  }
  for (const char* key : {"net_input_energy_J", "joint_power_norm_integral_J", "absolute_joint_energy_J"}) {
    ASSERT_TRUE(summary[key].contains("min_torque")) << key;
    ASSERT_TRUE(summary[key].contains("min_power")) << key;
  }
  // Net input energy: the same under both criteria, and the disk's.
  const double object = summary["object_energy_J"].get<double>();
  EXPECT_NEAR(summary["net_input_energy_J"]["min_torque"].get<double>(), object, 1e-9);
  EXPECT_NEAR(summary["net_input_energy_J"]["min_power"].get<double>(), object, 1e-9);
  EXPECT_LT(summary["joint_power_norm_integral_J"]["min_power"].get<double>(),
            summary["joint_power_norm_integral_J"]["min_torque"].get<double>());
  // One arm alone holds 2.496 N at 0.293 m on joint 2.
  EXPECT_GT(summary["peak_torque_single_Nm"][0][1].get<double>(), 0.73);
  EXPECT_TRUE(fs::exists(out / "distribution.csv"));
  EXPECT_TRUE(fs::exists(out / "power.csv"));
}

TEST_F(Cli, LoadDistributionSettingsAreChecked) {
  std::string yaml = readText(example("zhao2000-two-puma262-disk.yaml"));
  const std::string good = "criteria: [min_torque, min_power]";
  yaml.replace(yaml.find(good), good.size(), "criteria: [min_torque, min_energy]");
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << yaml;
  const Outcome o = runTool("check " + file.string(), dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("unknown criterion 'min_energy'"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("bad.yaml:"), std::string::npos) << o.err;
}

TEST_F(Cli, MobileLiftsGiveThePapersNumbers) {
  const Outcome two = runTool("run " + example("deshpande-luntz-two-robot-lift.yaml") + " --json --out " +
                                  (dir / "two").string(), dir);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const auto a = nlohmann::json::parse(two.out);
  EXPECT_NEAR(a["traction_force_N"][0].get<double>(), 31.444, 5e-4);
  EXPECT_NEAR(a["friction_required"][0].get<double>(), 1.344, 5e-4);
  EXPECT_NEAR(a["friction_required"][1].get<double>(), 0.571, 5e-4);
  EXPECT_NEAR(a["tipping_fraction"][0].get<double>(), -0.210, 5e-4);
  EXPECT_TRUE(a["tipping_fraction"][1].is_null());
  EXPECT_TRUE(fs::exists(dir / "two" / "acceleration_sweep.csv"));
  // The dynamic lift at the acceleration where B's traction is twice A's.
  const auto& dynamic = a["dynamic_lift"];
  EXPECT_NEAR(dynamic["traction_force_N"][1].get<double>() / dynamic["traction_force_N"][0].get<double>(), 2.0, 1e-9);
  EXPECT_LT(dynamic["friction_required"][0].get<double>(), 1.344);  // accelerating relaxes A's friction
  const Outcome three = runTool("run " + example("deshpande-luntz-three-robot-lift.yaml") + " --json", dir);
  ASSERT_EQ(three.exit_code, 0) << three.err;
  const auto b = nlohmann::json::parse(three.out);
  EXPECT_NEAR(b["equal_friction_share"].get<double>(), 0.5, 5e-4);
  EXPECT_NEAR(b["equal_friction_mu"].get<double>(), 0.502, 5e-4);
  EXPECT_NEAR(b["tipping_limit_share"].get<double>(), 0.471, 5e-4);
  EXPECT_NEAR(b["best_share"].get<double>(), 0.471, 1e-3);
  EXPECT_NEAR(b["best_friction"].get<double>(), 0.539, 1e-3);
  for (const char* key : {"traction_force_N", "friction_required", "tipping_fraction"}) {
    EXPECT_EQ(b[key].size(), 3u) << key;
  }
  // The null force direction (eq. 17) at unit virtual-link tension: A and B pulled apart.
  EXPECT_NEAR(b["null_force_directions"][0][0][0].get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(b["null_force_directions"][0][1][0].get<double>(), 1.0, 1e-12);
}

TEST_F(Cli, MobileLiftInputErrorsSayWhere) {
  std::string yaml = readText(example("deshpande-luntz-two-robot-lift.yaml"));
  const std::string length = "length: 0.2000521";
  yaml.replace(yaml.find(length), length.size(), "length: 0.05");
  const fs::path file = dir / "short.yaml";
  std::ofstream(file) << yaml;
  const Outcome o = runTool("check " + file.string(), dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("short.yaml:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("do not meet"), std::string::npos) << o.err;
}

// A physically impossible request is neither an input error nor a numerical failure: exit 3, with
// the limit that fails named, and nothing written.
TEST_F(Cli, InfeasibleRequestsAreNamedWithTheirOwnExitCode) {
  std::string yaml = readText(example("deshpande-luntz-two-robot-lift.yaml"));
  // A steep, short link from A's bottom corner lifts A itself off the ground.
  const std::string link = "{rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}";
  yaml.replace(yaml.find(link), link.size(), "{rear_hinge: [0.1, -0.03477], front_hinge: [-0.1, 0], length: 0.05}");
  const fs::path lift = dir / "steep.yaml";
  std::ofstream(lift) << yaml;
  const Outcome o = runTool("run " + lift.string() + " --out " + (dir / "steep").string(), dir);
  EXPECT_EQ(o.exit_code, 3) << o.err;
  EXPECT_NE(o.err.find("infeasible: the chain cannot be lifted: robot 'A' would leave the ground"), std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(dir / "steep"));

  // Two planar arms whose torque limits cannot carry the bar's weight.
  std::string limited = planarWith(R"(task:
  analysis: load_distribution
  load_distribution: {criteria: [limited]}
)");
  std::string weak = readText(limited);
  for (const std::string seed : {"ik_seed_deg: [141.4, -82.76, -58.64]", "ik_seed_deg: [38.6, 82.76, 58.64]"}) {
    weak.replace(weak.find(seed), seed.size(), seed + "\n    torque_limits: [0.5, 0.5, 0.5]");
  }
  const std::string weak_file = write("weak.yaml", weak);
  const Outcome w = runTool("run " + weak_file + " --out " + (dir / "weak").string(), dir);
  EXPECT_EQ(w.exit_code, 3) << w.err;
  EXPECT_NE(w.err.find("infeasible: at t = "), std::string::npos) << w.err;
  EXPECT_NE(w.err.find("torque limit"), std::string::npos) << w.err;
  EXPECT_FALSE(fs::exists(dir / "weak"));
}

}  // namespace
}  // namespace coopdyn
