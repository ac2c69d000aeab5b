// Scenario files: every example loads, and every kind of bad input gets one clear error that
// names the file, the line and the field.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/io/scenario_file.hpp"
#include "coopdyn/io/scenario_run.hpp"
#include "coopdyn/task/task_check.hpp"

namespace coopdyn {
namespace {

namespace fs = std::filesystem;

const std::string kValid = R"(name: bar
planar: true
gravity: [0, -9.8, 0]
robots:
  - name: arm1
    model: planar3r
    ik_seed_deg: [141.4, -82.76, -58.64]
  - name: arm2
    model: planar3r
    base: {position: [0.4, 0, 0]}
    ik_seed_deg: [38.6, 82.76, 58.64]
object:
  mass: 2.5
  inertia: {ixx: 0.0001, iyy: 0.0022, izz: 0.0022}
  pose: {position: [0.2, 0.3, 0]}
grasps:
  - {robot: arm1, frame: {position: [-0.05, 0, 0]}}
  - {robot: arm2, frame: {position: [0.05, 0, 0], rpy_deg: [0, 0, 180]}}
task:
  duration: 0.1
)";

class ScenarioFiles : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("coopdyn_scenario_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  // kValid with `from` replaced by `to` (which must occur).
  std::string variant(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = kValid;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return write(name, text);
  }
  void expectError(const std::string& path, const std::vector<std::string>& fragments) {
    try {
      io::loadScenario(path);
      FAIL() << "expected an InputError for " << path;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
      for (const auto& fragment : fragments) {
        EXPECT_NE(message.find(fragment), std::string::npos) << "'" << message << "' lacks '" << fragment << "'";
      }
    }
  }
};

TEST_F(ScenarioFiles, EveryExampleLoadsAndCloses) {
  int examples = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(COOPDYN_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string kind = io::loadScenarioFile(entry.path().string()).kind();
    if (kind == "mobile_lift") continue;       // test_mobility runs those
    if (kind == "general_contacts") continue;  // GeneralContactFiles below
    ++examples;
    SCOPED_TRACE(entry.path().string());
    const io::Scenario scenario = io::loadScenario(entry.path().string());
    CooperativeData data(scenario.model());
    updateClosedChainKinematics(scenario.model(), data, scenario.task.initial_state);
    EXPECT_LT(maxClosureError(scenario.model(), data).first, 1e-9);
    EXPECT_TRUE(checkTask(scenario.task).ok());
  }
  EXPECT_GE(examples, 3);
}

TEST_F(ScenarioFiles, ValidFileLoads) {
  const io::Scenario scenario = io::loadScenario(write("ok.yaml", kValid));
  EXPECT_EQ(scenario.model().numRobots(), 2);
  EXPECT_TRUE(scenario.model().planar());
  EXPECT_DOUBLE_EQ(scenario.simulation.options.duration, 0.1);
}

TEST_F(ScenarioFiles, YamlSyntaxError) {
  const std::string path = variant("syntax.yaml", "  mass: 2.5\n", "  mass: [2.5\n");
  expectError(path, {path + ":", "YAML syntax error"});
}

TEST_F(ScenarioFiles, UnknownKeySuggestsTheNearest) {
  const std::string path = variant("unknown.yaml", "  pose: {position", "  poes: {position");
  expectError(path, {path + ":15:", "object.poes", "unknown field 'poes'", "did you mean 'pose'"});
}

TEST_F(ScenarioFiles, MissingRequiredField) {
  const std::string path = variant("missing.yaml", "  - name: arm1\n    model: planar3r\n", "  - model: planar3r\n");
  expectError(path, {path + ":", "robots[0]", "missing required field 'name'"});
}

TEST_F(ScenarioFiles, WrongVectorSize) {
  const std::string path = variant("size.yaml", "base: {position: [0.4, 0, 0]}", "base: {position: [0.4, 0]}");
  expectError(path, {path + ":10:", "robots[1].base.position", "expected 3, got 2"});
}

TEST_F(ScenarioFiles, NegativeMass) {
  const std::string path = variant("mass.yaml", "mass: 2.5", "mass: -2.5");
  expectError(path, {path + ":13:", "object.mass", "must be positive", "-2.5"});
}

TEST_F(ScenarioFiles, NonFiniteMass) {
  const std::string path = variant("nan.yaml", "mass: 2.5", "mass: .nan");
  expectError(path, {path + ":13:", "object.mass", "finite"});
}

TEST_F(ScenarioFiles, InertiaNotPositiveDefinite) {
  const std::string path = variant("inertia.yaml", "izz: 0.0022}", "izz: -0.0022}");
  expectError(path, {path + ":14:", "object.inertia", "not positive definite"});
}

TEST_F(ScenarioFiles, UrdfThatDoesNotExist) {
  const std::string path = variant("urdf.yaml", "    model: planar3r\n    ik_seed_deg: [141.4",
                                   "    urdf: nowhere/arm.urdf\n    ik_seed_deg: [141.4");
  expectError(path, {path + ":", "robots[0].urdf", "nowhere/arm.urdf", "not found"});
}

TEST_F(ScenarioFiles, UrdfThatDoesNotParse) {
  write("broken.urdf", "<robot name='x'><link name='a'></robot");
  const std::string path = variant("badurdf.yaml", "    model: planar3r\n    ik_seed_deg: [141.4",
                                   "    urdf: broken.urdf\n    ik_seed_deg: [141.4");
  expectError(path, {path + ":", "robots[0].urdf", "broken.urdf", "not a valid URDF"});
}

TEST_F(ScenarioFiles, PassiveJointOutOfRange) {
  const std::string path = variant("passive.yaml", "    model: planar3r\n    ik_seed_deg: [141.4",
                                   "    model: planar3r\n    passive_joints: [3]\n    ik_seed_deg: [141.4");
  expectError(path, {path + ":7:", "robots[0].passive_joints[0]", "out of range", "0 to 2"});
}

TEST_F(ScenarioFiles, InitialConfigurationThatDoesNotClose) {
  const std::string path = variant("open.yaml", "    ik_seed_deg: [141.4, -82.76, -58.64]",
                                   "    initial_joints_deg: [140, -80, -58]");
  expectError(path, {path + ":5:", "robots[0]", "does not close its grasp", " mm and ", " deg from the grasp frame"});
}

TEST_F(ScenarioFiles, GraspOutOfReach) {
  const std::string path = variant("reach.yaml", "pose: {position: [0.2, 0.3, 0]}", "pose: {position: [0.2, 1.3, 0]}");
  expectError(path, {path + ":", "cannot reach its grasp", " mm and "});
}

TEST_F(ScenarioFiles, UnknownRobotInGrasp) {
  const std::string path = variant("grasp.yaml", "{robot: arm2,", "{robot: arm3,");
  expectError(path, {path + ":18:", "grasps[1].robot", "no robot is named 'arm3'"});
}

TEST_F(ScenarioFiles, TrajectoryThatLeavesTheWorkspaceIsReportedWithTimeAndRobot) {
  std::string text = kValid;
  text += R"(  object_trajectory:
    waypoints:
      - {time: 0, position: [0.2, 0.3, 0]}
      - {time: 2, position: [0.2, 0.9, 0]}
)";
  const io::Scenario scenario = io::loadScenario(write("trajectory.yaml", text));
  const auto issues = checkTask(scenario.task).issues;
  ASSERT_FALSE(issues.empty());
  EXPECT_GT(issues.front().time, 0.5);
  EXPECT_LT(issues.front().time, 2.0);
  EXPECT_TRUE(issues.front().robot == "arm1" || issues.front().robot == "arm2");
  EXPECT_NE(issues.front().message.find("leaves the workspace"), std::string::npos) << issues.front().message;
  const std::string line = issues.front().describe();
  EXPECT_NE(line.find((dir / "trajectory.yaml").string() + ":22:"), std::string::npos) << line;
  EXPECT_NE(line.find("task.object_trajectory: at t = "), std::string::npos) << line;
}

TEST_F(ScenarioFiles, JointTrajectoryLeadsTheObject) {
  std::string text = kValid;
  text += R"(  joint_trajectory:
    robot: arm1
    waypoints:
      - {time: 0, joints_deg: [141.4, -82.76, -58.64]}
      - {time: 2, joints_deg: [135, -75, -60]}
)";
  const io::Scenario scenario = io::loadScenario(write("joints.yaml", text));
  EXPECT_TRUE(checkTask(scenario.task).ok());
  // The object sits where arm1's end-effector holds it, at every instant.
  const auto& arm1 = scenario.model().robot(0);
  const JointTrajectory& lead = *scenario.task.motion.lead_joints;
  for (double t : {0.0, 0.7, 2.0}) {
    const Transform X_WE = arm1.X_WB * framePlacement(arm1.model, lead.motionAt(t).q, arm1.end_effector);
    EXPECT_TRUE((X_WE * scenario.model().grasp(0).X_OG.inverse()).isApprox(objectPoseAlongTask(scenario.task, t), 1e-12));
  }
  EXPECT_TRUE(objectPoseAlongTask(scenario.task, 0).isApprox(scenario.task.initial_state.X_WO, 1e-12));
  EXPECT_NEAR(lead.motionAt(2.0).q[0], 135 * M_PI / 180, 1e-12);
}

TEST_F(ScenarioFiles, JointTrajectoryOfAnUnknownRobot) {
  std::string text = kValid;
  text += "  joint_trajectory:\n    robot: arm7\n    waypoints: [{time: 0, joints: [0, 0, 0]}, {time: 1, joints: [0, 0, 0]}]\n";
  const std::string path = write("joints_bad.yaml", text);
  expectError(path, {path + ":22:", "task.joint_trajectory.robot", "no robot is named 'arm7'"});
}

// A point contact fixes where the fingertip touches, not how it is turned: the grasp frame may be
// turned about the contact point at will, given joints that close its position are accepted, and
// inverse kinematics closes the position alone.
TEST_F(ScenarioFiles, APointContactAsksThePositionOnly) {
  std::ifstream in(fs::path(COOPDYN_SOURCE_DIR) / "examples" / "two-planar-arms-bar.yaml");
  std::string bar(std::istreambuf_iterator<char>(in), {});
  const std::string rigid = "{robot: arm1, frame: {position: [-0.05, 0, 0]}, contact: rigid}";
  bar.replace(bar.find(rigid), rigid.size(),
              "{robot: arm1, frame: {position: [-0.05, 0, 0], rpy_deg: [0, 0, -90]}, contact: point_with_friction, friction: 0.5}");
  const std::string seeded = write("point.yaml", bar);
  bar.replace(bar.find("ik_seed_deg: [141.4, -82.76, -58.64]"), 36, "initial_joints_deg: [141.3974, -82.7571, -58.6403]");
  const std::string given = write("point_given.yaml", bar);
  for (const std::string& path : {seeded, given}) {
    const io::Scenario scenario = io::loadScenario(path);
    CooperativeData data(scenario.model());
    updateClosedChainKinematics(scenario.model(), data, scenario.task.initial_state);
    EXPECT_LT((data.X_WE[0].translation() - data.X_WG[0].translation()).norm(), 1e-9) << path;
    EXPECT_LT(maxClosureError(scenario.model(), data).first, 1e-9) << path;
  }
}

// A setting that would change nothing is refused, naming its field, for every kind of file: the
// default gravity of a planar system (normal to its plane), constant torques or a squeeze that
// the chosen torques do not apply, friction on a rigid grasp, sensor noise a controller never
// reads, a parametrization a controller does not use, a squeeze change after the run.
TEST_F(ScenarioFiles, SettingsThatWouldDoNothingAreRefusedByName) {
  auto refused = [&](const char* example, const std::string& from, const std::string& to, const std::vector<std::string>& fragments) {
    std::ifstream in(fs::path(COOPDYN_SOURCE_DIR) / "examples" / example);
    std::string text(std::istreambuf_iterator<char>(in), {});
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = write("nothing.yaml", text);
    try {
      io::loadScenarioFile(path);
      ADD_FAILURE() << "expected an InputError for " << to;
    } catch (const InputError& error) {
      const std::string message = error.what();
      for (const auto& fragment : fragments) {
        EXPECT_NE(message.find(fragment), std::string::npos) << "'" << message << "' lacks '" << fragment << "'";
      }
    }
  };
  refused("two-planar-arms-bar.yaml", "gravity: [0, -9.8, 0]\n", "", {"nothing.yaml:", "planar", "give gravity"});
  refused("two-planar-arms-bar.yaml", "torques: hold", "torques: hold\n  constant_torques: [1, 2, 3, 4, 5, 6]",
          {"task.constant_torques", "torques: constant only"});
  refused("two-planar-arms-bar.yaml", "torques: hold", "torques: zero", {"task.squeeze_N", "torques: hold only"});
  refused("two-planar-arms-bar.yaml", "contact: rigid}", "contact: rigid, friction: 0.3}", {"grasps[0].friction", "rigid grasp"});
  // The baseline, without the settings it refuses for themselves (an internal-force loop).
  std::ifstream transport_in(fs::path(COOPDYN_SOURCE_DIR) / "examples" / "unseren-two-puma560-transport.yaml");
  std::string transport(std::istreambuf_iterator<char>(transport_in), {});
  transport.replace(transport.find("    internal_force_integral: 20"), transport.find('\n', transport.find("    internal_force_integral: 20")) + 1 -
                                                                        transport.find("    internal_force_integral: 20"), "");
  transport.replace(transport.find("  internal_forces: orthogonal"), transport.find('\n', transport.find("  internal_forces: orthogonal")) + 1 -
                                                                       transport.find("  internal_forces: orthogonal"), "");
  transport.replace(transport.find("type: decoupled"), 15, "type: object_computed_torque");
  expectError(write("baseline_noise.yaml", transport), {"controller.noise.force_N", "reads no wrist force sensor"});
  refused("unseren-two-puma560-transport.yaml", "{time: 1.5, value_N: 20, ramp_s: 0}", "{time: 5.0, value_N: 20, ramp_s: 0}",
          {"controller.squeeze.changes[0].time", "after the run's end"});
  refused("tinos-terra-passive-joint.yaml", "  squeeze:", "  internal_forces: master_slave\n  squeeze:",
          {"controller.internal_forces", "passive_joint"});
  refused("mattone-deluca-finishing-cell.yaml", "  noise:\n", "  noise:\n    moment_Nm: 0.1\n",
          {"controller.noise.moment_Nm", "normal force only"});
}

// A redundant arm's posture settings: a preference the arm cannot take, of the wrong size, a margin
// that covers the whole range; each named where it is.
TEST_F(ScenarioFiles, PostureSettingsAreChecked) {
  std::ifstream in(fs::path(COOPDYN_SOURCE_DIR) / "examples" / "two-panda-transport.yaml");
  const std::string panda(std::istreambuf_iterator<char>(in), {});
  auto expectPandaError = [&](const std::string& from, const std::string& to, const std::vector<std::string>& fragments) {
    std::string text = panda;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    expectError(write("panda.yaml", text), fragments);
  };
  expectPandaError("preferred_joints_deg: [0, 0, 0, -90, 90, 90, 0]", "preferred_joints_deg: [0, 0, 0, 0, 90, 90, 0]",
                   {"robots[0].preferred_joints_deg", "joint 3 is preferred outside its limits"});
  expectPandaError("preferred_joints_deg: [0, 0, 0, -90, 90, 90, 0]", "preferred_joints_deg: [0, 0, 0, -90, 90, 90]",
                   {"robots[0].preferred_joints_deg", "expected 7, got 6"});
  expectPandaError("limit_margin: 0.1", "limit_margin: 0.5", {"controller.posture.limit_margin", "below 0.5"});
  expectPandaError("      - {time: 2.0, robot: left, preferred_joints_deg: [20, 0, -20, -90, 90, 90, 0]}",
                   "      - {time: 2.0, robot: left, preferred_joints_deg: [20, 0, -20, -90, 90, 90, 0]}\n"
                   "      - {time: 2.0, robot: left, preferred_joints_deg: [0, 0, 0, -90, 90, 90, 0]}",
                   {"controller.posture.changes[1]", "robot 'left' has a posture change at 2 s already"});
  expectPandaError("{time: 2.0, robot: left", "{time: 9.0, robot: left", {"controller.posture.changes[0].time", "after the run's end"});
  expectPandaError("{time: 2.0, robot: left", "{time: 2.0, robot: middle", {"controller.posture.changes[0].robot", "no robot is named 'middle'"});
}

// The finishing cell's file (Mattone & De Luca) and its bad variants, each named where it is wrong.
class GeneralContactFiles : public ScenarioFiles {
 protected:
  std::string cell() const {
    std::ifstream in(fs::path(COOPDYN_SOURCE_DIR) / "examples" / "mattone-deluca-finishing-cell.yaml");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string cellVariant(const std::string& from, const std::string& to) {
    std::string text = cell();
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return write("cell.yaml", text);
  }
  void expectCellError(const std::string& from, const std::string& to, const std::vector<std::string>& fragments) {
    const std::string path = cellVariant(from, to);
    try {
      io::loadGeneralContactScenario(path);
      FAIL() << "expected an InputError for " << to;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
      for (const auto& fragment : fragments) {
        EXPECT_NE(message.find(fragment), std::string::npos) << "'" << message << "' lacks '" << fragment << "'";
      }
    }
  }
};

TEST_F(GeneralContactFiles, TheCellLoadsOnItsContacts) {
  const std::string path = write("cell.yaml", cell());
  ASSERT_EQ(io::loadScenarioFile(path).kind(), "general_contacts");
  EXPECT_EQ(io::loadScenarioFile(write("ok.yaml", kValid)).kind(), "simulation");
  const io::GeneralContactScenario scenario = io::loadGeneralContactScenario(path);
  const GeneralContactModel& model = scenario.task.model;
  EXPECT_EQ(model.numRobots(), 7);
  EXPECT_EQ(model.numActuated(), 10);
  EXPECT_EQ(model.numComponents(), 40);
  EXPECT_EQ(scenario.surface_names[6], "crest");
  EXPECT_EQ(scenario.task.sliding.size(), 1u);
  GeneralContactData data(model);
  updateGeneralContactTerms(model, data, scenario.task.initial_state);
  EXPECT_LT(data.contact_position_error.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(checkTaskStructure(data.task, data.forces).ok());
}

TEST_F(GeneralContactFiles, BadCellsAreNamed) {
  expectCellError("start: [0.02, 0.0]", "start: [0.02, 0.3]", {"cell.yaml:", "contacts[0].sliding.start", "off the cylinder"});
  expectCellError("base: {position: [-0.45, 0.1, 0.8]}", "base: {position: [-1.5, 0.1, 0.8]}",
                  {"contacts[0]", "robot 'scara' cannot reach its contact point", "surface 'crest'"});
  expectCellError("pose: {position: [0, 0, 0.42]}", "pose: {position: [0, 0, 0.75]}", {"platform", "leg", "stroke"});
  expectCellError("- {time: 2.0, position: [0, 0, 0.44]", "- {time: 2.0, position: [0, 0, 0.74]",
                  {"task.object_trajectory.waypoints[1]", "stroke"});
  expectCellError("surface: crest", "surface: ridge", {"contacts[0].sliding.surface", "no surface is named 'ridge'"});
  expectCellError("normal_force_N: 10", "normal_force_N: -10", {"normal_force_N", "push on the surface, not pull"});
  expectCellError("{time: 3.4, s_F: [-0.08, 0.0]}", "{time: 3.4, s_F: [-0.2, 0.0]}", {"path[1].s_F", "leaves the cylinder"});
  expectCellError("ik_seed_deg: [-30, -60, 0, 17]", "ik_seed_deg: [-30, -60, 0, 17]\n    passive_joints: [3]",
                  {"controller", "9 actuated joints for 40 end-effector components"});
  expectCellError("friction: {viscous_K_F: [5, 5]}", "friction: {viscous_K_F: [5, 5], coulomb_mu: 0.3}",
                  {"friction", "give one friction law"});
  expectCellError("type: hybrid_motion_force", "type: decoupled", {"controller.type", "expected hybrid_motion_force"});
}

// Inputs the fuzzers found (scripts/fuzz.sh): each loads and runs a few steps, as the fuzzer runs
// it, or is refused with one of coopdyn's own errors (an InputError, a NumericalError such as a
// lift no share makes feasible), never an internal one.
TEST_F(ScenarioFiles, WhatTheFuzzersFoundIsRefusedCleanly) {
  int inputs = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(COOPDYN_SOURCE_DIR) / "tests" / "fuzz" / "regressions")) {
    if (!entry.is_regular_file()) continue;
    ++inputs;
    SCOPED_TRACE(entry.path().string());
    try {
      io::ScenarioFile file = io::loadScenarioFile(entry.path().string());
      if (io::Scenario* s = file.cooperative()) {
        s->simulation.options.duration = std::min(s->simulation.options.duration, 3 * s->simulation.options.time_step);
        if (s->control) s->control->loop.plant.duration = s->simulation.options.duration;
      }
      io::runScenario(std::move(file));
    } catch (const InputError&) {
    } catch (const NumericalError&) {
    }
  }
  EXPECT_GE(inputs, 2);
}

// URDF text the fuzzer found: TinyXML, under urdfdom, reads past the end of a document that ends
// inside a multi-byte UTF-8 sequence; text that is not UTF-8 is refused before it gets there.
TEST_F(ScenarioFiles, WhatTheUrdfFuzzerFoundIsRefusedBeforeUrdfdom) {
  int inputs = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(COOPDYN_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "urdf")) {
    ++inputs;
    SCOPED_TRACE(entry.path().string());
    try {
      robotFromUrdfFile(entry.path().string());
      ADD_FAILURE() << "accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("not valid UTF-8"), std::string::npos) << error.what();
    }
  }
  EXPECT_GE(inputs, 1);
}

TEST(ObjectTrajectory, QuinticBlendStartsAndEndsAtRest) {
  const ObjectTrajectory trajectory({{0.0, Transform::Identity()}, {2.0, Transform(rotationZ(1.0), Eigen::Vector3d(1, 0, 0))}});
  EXPECT_TRUE(trajectory.poseAt(1.0).translation().isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-12));
  const double h = 1e-4;
  EXPECT_LT((trajectory.poseAt(h).translation() - trajectory.poseAt(0).translation()).norm() / h, 1e-6);
  EXPECT_TRUE(trajectory.poseAt(2.0).rotation().isApprox(rotationZ(1.0), 1e-12));
}

// The controller section: each bad value named with its file, line and field.
class ControllerSection : public ScenarioFiles {
 protected:
  std::string withController(const std::string& name, const std::string& controller) {
    return write(name, kValid + "  time_step: 0.001\ncontroller:\n" + controller);
  }
};

TEST_F(ControllerSection, EveryFieldIsRead) {
  const io::Scenario scenario = io::loadScenario(withController("full.yaml", R"(  type: decoupled
  period_s: 0.002
  gains:
    position: {stiffness: 100, damping: 20}
    orientation: {stiffness: 50, damping: 14}
    internal_force_integral: 3
  internal_forces: master_slave
  squeeze: {initial_N: 4, changes: [{time: 0.05, value_N: 8, ramp_s: 0.01}]}
  noise: {seed: 11, joint_position: 1.0e-5, joint_velocity: 1.0e-3, force_N: 0.2, moment_Nm: 0.01}
  model_error: {object_mass_scale: 1.2}
)"));
  ASSERT_TRUE(scenario.control.has_value());
  const ControlTask& c = *scenario.control;
  EXPECT_EQ(c.type, ControllerType::kDecoupled);
  EXPECT_EQ(c.loop.control_period, 0.002);
  EXPECT_EQ(c.settings.gains.position_stiffness, 100);
  EXPECT_EQ(c.settings.gains.orientation_damping, 14);
  EXPECT_EQ(c.settings.internal_force_integral, 3);
  EXPECT_EQ(c.settings.internal_forces, InternalForceChoice::kMasterSlave);
  EXPECT_DOUBLE_EQ(c.squeeze.valueAt(0.055), 6);
  EXPECT_EQ(c.loop.noise.seed, 11u);
  EXPECT_EQ(c.loop.noise.force, 0.2);
  EXPECT_EQ(c.object_mass_scale, 1.2);
  EXPECT_EQ(c.loop.plant.duration, 0.1);
}

// A setting a controller would ignore is refused, naming the field: the baseline has no
// internal-force choice or loop of its own.
TEST_F(ControllerSection, WhatTheBaselineWouldIgnoreIsRefused) {
  const std::string choice = withController("choice.yaml", "  type: object_computed_torque\n  internal_forces: master_slave\n");
  expectError(choice, {choice + ":24:", "controller.internal_forces", "object_computed_torque", "remove it"});
  const std::string integral =
      withController("integral.yaml", "  type: object_computed_torque\n  gains: {internal_force_integral: 3}\n");
  expectError(integral, {integral + ":24:", "controller.gains.internal_force_integral", "no internal-force loop"});
}

TEST_F(ControllerSection, UnknownType) {
  const std::string path = withController("type.yaml", "  type: pid\n");
  expectError(path, {path + ":23:", "controller.type", "unknown controller type 'pid'", "decoupled"});
}

TEST_F(ControllerSection, NegativeGain) {
  const std::string path = withController("gain.yaml", "  gains: {position: {stiffness: -4}}\n");
  expectError(path, {path + ":23:", "controller.gains.position.stiffness", "-4"});
}

TEST_F(ControllerSection, PeriodThatIsNotAWholeNumberOfSteps) {
  const std::string path = withController("period.yaml", "  period_s: 0.0015\n");
  expectError(path, {path + ":23:", "controller.period_s", "whole number of the task's time steps"});
}

TEST_F(ControllerSection, TorquesAndAControllerTogether) {
  expectError(write("both.yaml", kValid + "  torques: hold\ncontroller:\n  type: decoupled\n"),
              {"task.torques", "a controller sets the torques"});
}

TEST_F(ControllerSection, PassiveJointControllerWithAFault) {
  const io::Scenario scenario = io::loadScenario(withController("faults.yaml", R"(  type: passive_joint
  gains: {internal_force_integral: 2}
  faults: [{robot: arm2, joint: 1, time: 0.05}]
)"));
  const ControlTask& c = *scenario.control;
  EXPECT_EQ(c.type, ControllerType::kPassiveJoint);
  ASSERT_EQ(c.loop.plant.faults.size(), 1u);
  EXPECT_EQ(c.loop.plant.faults[0].joint, 4);  // arm2's joint 1, stacked after arm1's three
  EXPECT_EQ(c.loop.plant.faults[0].time, 0.05);
}

TEST_F(ControllerSection, FaultsNamedByTheirField) {
  std::string path = withController("fault_robot.yaml", "  faults: [{robot: arm3, joint: 0, time: 0}]\n");
  expectError(path, {path + ":23:", "controller.faults[0].robot", "no robot is named 'arm3'"});
  path = withController("fault_joint.yaml", "  faults: [{robot: arm1, joint: 3, time: 0}]\n");
  expectError(path, {path + ":23:", "controller.faults[0].joint", "joint 3 is out of range", "joints 0 to 2"});
  path = withController("fault_twice.yaml", "  faults: [{robot: arm1, joint: 1, time: 0}, {robot: arm1, joint: 1, time: 0.05}]\n");
  expectError(path, {"controller.faults[1].joint", "fails twice"});
  path = withController("fault_late.yaml", "  faults: [{robot: arm1, joint: 1, time: 5}]\n");
  expectError(path, {"controller.faults[0].time", "after the run's end"});
  const std::string passive = kValid + "  time_step: 0.001\ncontroller:\n  faults: [{robot: arm1, joint: 0, time: 0}]\n";
  std::string text = passive;
  text.replace(text.find("    model: planar3r\n"), 19, "    model: planar3r\n    passive_joints: [0]\n");
  path = write("fault_passive.yaml", text);
  expectError(path, {"controller.faults[0].joint", "joint 0 of robot 'arm1' is passive already"});
}

// A planar object lives in the xy plane: a waypoint, a pose or a twist that leaves it is refused
// where it is written, not found "out of reach 0.00 mm away" along the path.
TEST_F(ScenarioFiles, APlanarObjectStaysInItsPlane) {
  const std::string trajectory = kValid + R"(  object_trajectory:
    waypoints:
      - {time: 0, position: [0.2, 0.3, 0]}
      - {time: 0.1, WAYPOINT}
)";
  auto variant = [&](const std::string& name, const std::string& waypoint) {
    std::string text = trajectory;
    text.replace(text.find("WAYPOINT"), 8, waypoint);
    return write(name, text);
  };
  std::string path = variant("lifted.yaml", "position: [0.25, 0.3, 0.02]");
  expectError(path, {path + ":24:", "task.object_trajectory.waypoints[1]", "20.00 mm out of the plane"});
  path = variant("tilted.yaml", "position: [0.25, 0.3, 0], rpy_deg: [0, 5, 30]");
  expectError(path, {path + ":24:", "waypoints[1]", "turns about z only", "tilts its z axis by 5.000 deg"});
  EXPECT_NO_THROW(io::loadScenario(variant("turned.yaml", "position: [0.25, 0.3, 0], rpy_deg: [0, 0, 30]")));
  std::string text = kValid;
  const std::string pose = "pose: {position: [0.2, 0.3, 0]}";
  text.replace(text.find(pose), pose.size(), "pose: {position: [0.2, 0.3, 0], rpy_deg: [3, 0, 0]}");
  path = write("pose_tilted.yaml", text);
  expectError(path, {"object.pose", "turns about z only"});
  path = write("twist.yaml", kValid + "  initial_object_twist: [0.02, 0.01, 0, 0.1, 0, 0.1]\n");
  expectError(path, {"task.initial_object_twist", "v_z, ω_x and ω_y zero"});
}

TEST_F(ScenarioFiles, StepWaypoints) {
  std::string text = kValid;
  text += "  object_trajectory:\n    waypoints:\n      - {time: 0, position: [0.2, 0.3, 0]}\n"
          "      - {time: 0.05, position: [0.21, 0.3, 0], step: true}\n";
  const io::Scenario scenario = io::loadScenario(write("step.yaml", text));
  const ObjectTrajectory& trajectory = *scenario.task.motion.object;
  EXPECT_NEAR(trajectory.poseAt(0.04).translation().x(), 0.2, 1e-15);  // held until the step
  EXPECT_NEAR(trajectory.poseAt(0.05).translation().x(), 0.21, 1e-15);
  text.replace(text.find("    waypoints:"), 0, "    interpolation: quintic_spline\n");
  const std::string path = write("step_spline.yaml", text);
  expectError(path, {"waypoints[1].step", "needs interpolation: quintic"});
}

// A number in a message reads at any magnitude: fixed decimals where they mean something, and
// scientific notation where fixed would print every digit (a 1e300 gravity made a 300-digit line).
TEST(Messages, NumbersOfAnyMagnitudeStayShort) {
  EXPECT_EQ(formatNumber(123.456, 2), "123.46");
  EXPECT_EQ(formatNumber(-1e-7, 3), "0.000");
  EXPECT_EQ(formatNumber(1e300, 3), "1.000e+300");
  EXPECT_EQ(formatNumber(-2.5e15, 2), "-2.500e+15");
  EXPECT_EQ(formatNumber(1e300), "1e+300");
}

}  // namespace
}  // namespace coopdyn
