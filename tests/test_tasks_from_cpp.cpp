// Every example's task built in C++ — no YAML — and run through the task layer gives the numbers
// the command-line tool prints for the example file (`coopdyn run <file> --json`).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coopdyn/coopdyn.hpp"

namespace coopdyn {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The CLI's number, to rounding: 1e-12 of it (or absolute, below 1). The task built in C++ and the
// one read from the file agree bit for bit in the release builds; the sanitized build instruments
// and inlines the two routes differently and they part in the last bits (≤ 3e-14 relative).
#define EXPECT_SAME_NUMBER(ours, cli) EXPECT_NEAR(ours, cli, 1e-12 * std::max(1.0, std::abs(cli)))

nlohmann::json cliSummary(const std::string& example) {
  const std::string command = std::string(COOPDYN_BINARY) + " run " + COOPDYN_SOURCE_DIR + "/examples/" + example +
                              ".yaml --json --out " + ::testing::TempDir() + "/cli_" + example;
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  EXPECT_EQ(::pclose(pipe), 0) << command;
  return nlohmann::json::parse(out);
}

Transform pose(const Eigen::Vector3d& position, const Eigen::Vector3d& rpy_deg) {
  return Transform(rotationFromRollPitchYaw<double>(rpy_deg * kDeg), position);
}

CooperatingRobot arm(const std::string& name, const RobotModel& model, const Transform& X_WB, const char* tool = nullptr) {
  const RobotModel named = model.withName(name);
  return {name, named, X_WB, tool ? named.frameIndex(tool) : named.toolFrame()};
}

RobotStart seed(const Eigen::VectorXd& degrees) { return {std::nullopt, degrees * kDeg, {}, std::nullopt}; }

Eigen::VectorXd deg(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double x : values) v[k++] = x;
  return v;
}

// A simulation run compared with the CLI's JSON: closure, energy, the final wrenches and tensions.
void expectSimulationMatches(const CooperativeTask& task, const SimulationTask& simulation, const nlohmann::json& cli) {
  const SimulationRun run = runSimulation(task, simulation);
  const SimulationResult& result = run.result;
  EXPECT_EQ(run.mobility.mobility, cli["mobility"].get<int>());
  EXPECT_EQ(result.samples.size(), cli["samples"].get<std::size_t>());
  EXPECT_SAME_NUMBER(result.maxClosurePosition(), cli["max_closure_error_m"].get<double>());
  EXPECT_SAME_NUMBER(result.energyDriftRelative(), cli["energy_drift_relative"].get<double>());
  const SimulationSample& last = result.samples.back();
  for (int i = 0; i < task.model.numRobots(); ++i) {
    const auto& force = cli["final_contact_wrenches"][static_cast<std::size_t>(i)]["force_N"];
    for (int a = 0; a < 3; ++a) {
      EXPECT_SAME_NUMBER(last.contact_wrench[static_cast<std::size_t>(i)].linear()[a], force[static_cast<std::size_t>(a)].get<double>());
    }
  }
  EXPECT_SAME_NUMBER(last.internal.pairs.front().tension, cli["final_internal_forces"][0]["tension_N"].get<double>());
}

// Two PUMA 560 facing each other across the 2 kg box, holding its ±y faces (two-puma560-box.yaml).
CooperativeModel twoPuma560AndTheBox() {
  const std::vector<CooperatingRobot> robots{arm("left", puma560(), pose({0, -0.5, 0}, {0, 0, 90}), "dh6"),
                                             arm("right", puma560(), pose({0, 0.5, 0}, {0, 0, -90}), "dh6")};
  RigidObject box = solidBox(Eigen::Vector3d(0.4, 0.2, 0.1), 250);
  box.name = "box";
  const std::vector<Grasp> grasps{{pose({0, -0.1, 0}, {-90, 0, 0}), ContactType::kRigid, 0},
                                  {pose({0, 0.1, 0}, {90, 0, 0}), ContactType::kRigid, 0}};
  return CooperativeModel(robots, box, grasps, Eigen::Vector3d(0, 0, -9.81), false);
}

// Unseren's transport under the decoupled controller, with noise: the same seed, the same run.
TEST(TasksFromCpp, TwoPuma560TransportUnderTheDecoupledController) {
  CooperativeModel model = twoPuma560AndTheBox();
  TaskMotion motion;
  motion.object.emplace(std::vector<ObjectWaypoint>{{0.0, pose({0.45, 0.00, 0.20}, {0, 0, 0})},
                                                    {1.0, pose({0.52, 0.04, 0.27}, {0, 0, 8})},
                                                    {2.0, pose({0.55, 0.09, 0.36}, {0, 0, 20})},
                                                    {3.0, pose({0.50, 0.10, 0.45}, {0, 0, 30})}},
                        WaypointBlend::kThrough);
  const Eigen::VectorXd start = deg({0, 30, -150, 0, -60, 0});
  CooperativeState initial = closedInitialState(model, motion, pose({0.45, 0, 0.2}, {0, 0, 0}), {seed(start), seed(start)});
  const CooperativeTask task{std::move(model), std::move(initial), std::move(motion)};
  ControlTask control;
  control.settings.internal_force_integral = 20;
  control.squeeze = SqueezeProfile(10, {{1.5, 20, 0}});
  control.loop.control_period = 1e-3;
  control.loop.plant.duration = 3.5;
  control.loop.noise = {2e-5, 2e-3, 0.3, 0.02, 7};
  const ControlRun run = runControl(task, control);
  const nlohmann::json cli = cliSummary("unseren-two-puma560-transport");
  EXPECT_SAME_NUMBER(run.metrics.max_object_position_error, cli["max_object_position_error_m"].get<double>());
  EXPECT_SAME_NUMBER(run.metrics.rms_internal_force_error, cli["rms_internal_force_error_N"].get<double>());
  EXPECT_SAME_NUMBER(run.metrics.peak_torque[1][1], cli["peak_torque_Nm"]["right"][1].get<double>());
  EXPECT_EQ(run.loop.plant.torque_updates, cli["control_updates"].get<long>());
}

TEST(TasksFromCpp, TwoPuma560CarryABox) {
  CooperativeModel model = twoPuma560AndTheBox();
  Eigen::Matrix<double, 6, 1> twist;
  twist << 0.02, 0, 0.01, 0, 0, 0.05;
  const Eigen::VectorXd start = deg({0, 30, -150, 0, -60, 0});
  CooperativeState initial = closedInitialState(model, {}, pose({0.45, 0, 0.2}, {0, 0, 0}), {seed(start), seed(start)},
                                                Motion::FromVector(twist));
  const CooperativeTask task{std::move(model), std::move(initial), {}};
  SimulationTask simulation;
  simulation.squeeze = 5;
  simulation.options.duration = 2;
  simulation.options.time_step = 1e-3;
  simulation.options.record_every = 20;
  expectSimulationMatches(task, simulation, cliSummary("two-puma560-box"));
}

TEST(TasksFromCpp, TwoPlanarArmsHoldABar) {
  const std::vector<CooperatingRobot> robots{arm("arm1", planar3r(), Transform::Identity()),
                                             arm("arm2", planar3r(), Transform(Eigen::Matrix3d::Identity(), {0.4, 0, 0}))};
  RigidObject bar;
  bar.name = "bar";
  bar.mass = 2.5;
  bar.inertia_C = Eigen::Vector3d(0.0001, 0.0022, 0.0022).asDiagonal();
  const std::vector<Grasp> grasps{{pose({-0.05, 0, 0}, {0, 0, 0}), ContactType::kRigid, 0},
                                  {pose({0.05, 0, 0}, {0, 0, 180}), ContactType::kRigid, 0}};
  CooperativeModel model(robots, bar, grasps, Eigen::Vector3d(0, -9.8, 0), true);
  Eigen::Matrix<double, 6, 1> twist;
  twist << 0.02, 0.01, 0, 0, 0, 0.1;
  CooperativeState initial =
      closedInitialState(model, {}, pose({0.2, 0.3, 0}, {0, 0, 0}),
                         {seed(deg({141.4, -82.76, -58.64})), seed(deg({38.6, 82.76, 58.64}))}, Motion::FromVector(twist));
  const CooperativeTask task{std::move(model), std::move(initial), {}};
  SimulationTask simulation;
  simulation.squeeze = 2;
  simulation.options.duration = 2;
  simulation.options.record_every = 20;
  expectSimulationMatches(task, simulation, cliSummary("two-planar-arms-bar"));
}

TEST(TasksFromCpp, ZhaoTwoPuma262CarryADisk) {
  const std::vector<CooperatingRobot> robots{arm("arm1", puma262(), pose({-0.293, -0.124, 0.330}, {0, 0, 0}), "dh6"),
                                             arm("arm2", puma262(), pose({0.293, 0.124, 0.330}, {0, 0, 180}), "dh6")};
  RigidObject disk = solidCylinder(0.09, 0.01, 1000);
  disk.name = "disk";
  const std::vector<Grasp> grasps{{pose({-0.09, 0, 0}, {180, 0, 0}), ContactType::kRigid, 0},
                                  {pose({0.09, 0, 0}, {0, 180, 0}), ContactType::kRigid, 0}};
  CooperativeModel model(robots, disk, grasps, Eigen::Vector3d(0, 0, -9.81), false);
  TaskMotion motion;
  motion.lead_robot = 0;
  motion.lead_joints.emplace(std::vector<JointWaypoint>{
      {0, deg({0, -90, 0, 0, 90, 0}) * kDeg},
      {10, deg({-19.54812391, -51.19302474, 7.793193319, 0, 43.39983143, -19.54812391}) * kDeg}});
  const RobotStart given{deg({0, -90, 0, 0, 90, 0}) * kDeg, std::nullopt, {}, std::nullopt};
  CooperativeState initial = closedInitialState(model, motion, pose({0, 0, 0.5472}, {0, 0, 0}), {given, given});
  const CooperativeTask task{std::move(model), std::move(initial), std::move(motion)};
  LoadDistributionTask distribution;
  distribution.single_robot = 0;
  distribution.criteria = {DistributionCriterion::kSingleRobot, DistributionCriterion::kMinimumTorque,
                           DistributionCriterion::kMinimumPower};
  const LoadDistributionRun run = runLoadDistribution(task, distribution);
  const nlohmann::json cli = cliSummary("zhao2000-two-puma262-disk");
  EXPECT_EQ(run.time.size(), cli["samples"].get<std::size_t>());
  EXPECT_SAME_NUMBER(run.object_energy, cli["object_energy_J"].get<double>());
  for (const DistributionSeries& series : run.series) {
    const std::string name = criterionName(series.criterion);
    const auto& peaks = cli["peak_torque_" + name + "_Nm"];
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 6; ++j) {
        EXPECT_SAME_NUMBER(series.peak_torque[6 * i + j], peaks[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>())
            << name << " robot " << i << " joint " << j;
      }
    }
    EXPECT_SAME_NUMBER(series.energies.net_input, cli["net_input_energy_J"][name].get<double>()) << name;
    EXPECT_SAME_NUMBER(series.energies.joint_power_norm, cli["joint_power_norm_integral_J"][name].get<double>()) << name;
  }
}

MobileRobotBody body(const std::string& name, GroundContact contact) { return {name, 4, 0.1, 0.03477, contact}; }
const RobotLink kLink{Eigen::Vector2d(0.1, 0), Eigen::Vector2d(-0.1, 0.090023), 0.2000521};

void expectDemandsMatch(const std::vector<RobotContactDemand>& demands, const nlohmann::json& cli) {
  for (std::size_t i = 0; i < demands.size(); ++i) {
    EXPECT_SAME_NUMBER(std::abs(demands[i].traction), cli["traction_force_N"][i].get<double>()) << "robot " << i;
    EXPECT_SAME_NUMBER(demands[i].normal, cli["normal_force_N"][i].get<double>()) << "robot " << i;
    EXPECT_SAME_NUMBER(demands[i].friction_required, cli["friction_required"][i].get<double>()) << "robot " << i;
  }
}

TEST(TasksFromCpp, DeshpandeLuntzTwoRobotLift) {
  MobileLiftTask task{LinkedRobotChain({body("A", GroundContact::kFull), body("B", GroundContact::kRearCorner)}, {kLink}, 9.81),
                      {std::nullopt, std::nullopt},
                      SweepRange{0, 0.3, 31},
                      std::nullopt,
                      2.0,
                      std::nullopt};
  const MobileLiftResult result = runMobileLift(task);
  const nlohmann::json cli = cliSummary("deshpande-luntz-two-robot-lift");
  expectDemandsMatch(result.demands, cli);
  ASSERT_TRUE(result.dynamic_lift.has_value());
  EXPECT_SAME_NUMBER(result.dynamic_lift->acceleration, cli["dynamic_lift"]["acceleration_m_per_s2"].get<double>());
  EXPECT_EQ(result.acceleration_sweep.size(), 31u);
}

TEST(TasksFromCpp, DeshpandeLuntzThreeRobotLift) {
  MobileLiftTask task{LinkedRobotChain({body("A", GroundContact::kFull), body("B", GroundContact::kFull),
                                        body("C", GroundContact::kRearCorner)},
                                       {kLink, kLink}, 9.81),
                      {std::nullopt, std::nullopt, std::nullopt},
                      std::nullopt,
                      std::nullopt,
                      std::nullopt,
                      SweepRange{0, 1, 101}};
  const MobileLiftResult result = runMobileLift(task);
  const nlohmann::json cli = cliSummary("deshpande-luntz-three-robot-lift");
  expectDemandsMatch(result.demands, cli);
  EXPECT_SAME_NUMBER(*result.equal_friction_share, cli["equal_friction_share"].get<double>());
  EXPECT_SAME_NUMBER(result.optimum.max_friction, cli["best_friction"].get<double>());
  EXPECT_EQ(result.share_sweep.size(), 101u);
}

// Inverse kinematics with a posture preference: of the grasp's solutions a redundant arm takes one
// where the preferred joints lie square to its self-motion (the distance to them stationary along
// the solutions), nearer them than the solution its seed alone falls into.
TEST(TasksFromCpp, ARedundantArmClosesItsGraspNearestItsPreferredJoints) {
  const RobotModel arm = panda();
  const CooperatingRobot robot{"left", arm, Transform::Translation({0, -0.3, 0}), arm.toolFrame()};
  const Transform X_WG = pose({0.5, -0.1, 0.55}, {-90, 0, 0});
  const Eigen::VectorXd preferred = deg({20, 10, -20, -90, 70, 100, 30}) * kDeg;
  const RobotStart plain = seed(deg({-30, -20, 40, -120, 100, 60, -40}));
  RobotStart preferring = plain;
  preferring.preferred = preferred;
  const Eigen::VectorXd q_plain = closeGrasp(robot, X_WG, plain), q = closeGrasp(robot, X_WG, preferring);
  RobotData data(arm);
  for (const Eigen::VectorXd& solution : {q_plain, q}) {
    const Transform X_WE = robot.X_WB * framePlacement(arm, solution, robot.end_effector);
    EXPECT_LT((X_WE.translation() - X_WG.translation()).norm(), 1e-9);
    EXPECT_LT(orientationError<double>(X_WG.rotation(), X_WE.rotation()).norm(), 1e-9);
    for (int j = 0; j < arm.nv(); ++j) {
      EXPECT_GE(solution[j], arm.joint(j).position_lower);
      EXPECT_LE(solution[j], arm.joint(j).position_upper);
    }
  }
  forwardKinematics(arm, data, q);
  frameJacobian(arm, data, robot.end_effector, ReferenceFrame::kBase, data.J);
  const Eigen::MatrixXd J = data.J;
  const Eigen::VectorXd towards = preferred - q;
  const Eigen::VectorXd self_motion = towards - J.completeOrthogonalDecomposition().solve(J * towards);
  EXPECT_LT(self_motion.norm(), 1e-6);
  EXPECT_LT(towards.norm(), (preferred - q_plain).norm());
}

}  // namespace
}  // namespace coopdyn
