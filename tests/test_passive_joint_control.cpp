// Tinós & Terra's control of cooperative arms with passive joints (003_*): the Jacobian Q and the
// passive joints' velocities against the closed chain's own motion, the Lyapunov function along a
// step response, the controlled squeeze components while the object moves, even and odd numbers
// of arms, a joint that fails during the run, and the systems the method cannot drive.
#include <cmath>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "support/cooperative_fixtures.hpp"

namespace coopdyn {
namespace {

constexpr double kDeg = M_PI / 180;

Eigen::VectorXd deg(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double x : values) v[k++] = x * kDeg;
  return v;
}

// The bar of the two-arm fixture with a third planar 3R arm above it, holding its centre from
// (0.2, 0.75) m with its tool pointing down.
test::CooperativeFixture threePlanarArmsHoldingBar(std::vector<int> passive_of_left = {}) {
  const RobotModel arm = planar3r();
  std::vector<CooperatingRobot> robots = {
      {"left", arm.withPassiveJoints(passive_of_left), Transform::Identity(), arm.toolFrame()},
      {"right", arm, Transform::Translation({0.4, 0, 0}), arm.toolFrame()},
      {"top", arm, Transform::Translation({0.2, 0.75, 0}), arm.toolFrame()}};
  const test::CooperativeFixture two = test::twoPlanarArmsHoldingBar();
  std::vector<Grasp> grasps = {two.model.grasp(0), two.model.grasp(1), {Transform(rotationZ(-M_PI / 2), {0, 0, 0})}};
  CooperativeModel model(robots, two.model.object(), grasps, Eigen::Vector3d(0, -9.8, 0), true);
  const std::vector<RobotStart> starts = {{std::nullopt, deg({141.4, -82.76, -58.64}), {}, std::nullopt},
                                          {std::nullopt, deg({38.6, 82.76, 58.64}), {}, std::nullopt},
                                          {std::nullopt, deg({-142.6, 105, -52.4}), {}, std::nullopt}};
  CooperativeState state = closedInitialState(model, {}, two.state.X_WO, starts);
  return {model, state};
}

// ẋ_o = Q q̇_a and q̇_p = P q̇_a on every velocity the closed chain allows.
void expectKinematicsOfTheClosedChain(const test::CooperativeFixture& f, const std::vector<int>& passive) {
  CooperativeData data(f.model);
  std::mt19937 rng(5);
  PassiveJointKinematics kin(f.model, passive);
  for (int trial = 0; trial < 5; ++trial) {
    CooperativeState state = f.state;
    test::setRandomClosedChainVelocity(f.model, data, state, rng, 0.8);
    updateClosedChainKinematics(f.model, data, state);
    updatePassiveJointKinematics(f.model, data, kin);
    Eigen::VectorXd v_a(static_cast<Eigen::Index>(kin.actuated.size())), v_p(static_cast<Eigen::Index>(kin.passive.size()));
    for (std::size_t c = 0; c < kin.actuated.size(); ++c) v_a[Eigen::Index(c)] = state.v[kin.actuated[c]];
    for (std::size_t c = 0; c < kin.passive.size(); ++c) v_p[Eigen::Index(c)] = state.v[kin.passive[c]];
    const Eigen::VectorXd x_dot = f.model.objectComponents(state.V_WC.toVector());
    EXPECT_LT((kin.Q * v_a - x_dot).norm(), 1e-10 * (1 + x_dot.norm()));
    EXPECT_LT((kin.P * v_a - v_p).norm(), 1e-10 * (1 + v_p.norm()));
    // The passive velocities P q̇_a close the chain: A q̇ = Wᵀ V to rounding.
    Eigen::VectorXd v = state.v;
    for (std::size_t c = 0; c < kin.passive.size(); ++c) v[kin.passive[c]] = (kin.P * v_a)[Eigen::Index(c)];
    EXPECT_LT((data.A * v - data.W.transpose() * x_dot).norm(), 1e-10 * (1 + v.norm()));
  }
}

TEST(PassiveJointKinematics, QAndPFollowTheClosedChainForEvenAndOddNumbersOfArms) {
  expectKinematicsOfTheClosedChain(test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {0}), {0});
  expectKinematicsOfTheClosedChain(test::twoPlanarArmsHoldingBar(), {0, 4});
  expectKinematicsOfTheClosedChain(threePlanarArmsHoldingBar({0}), {0});
  expectKinematicsOfTheClosedChain(threePlanarArmsHoldingBar(), {0, 7});
  expectKinematicsOfTheClosedChain(test::twoPuma560HoldingBox(), {4});
}

// Q q̇_a against central differences of the object's pose along a free motion of the chain.
TEST(PassiveJointKinematics, QMatchesFiniteDifferencesOfTheMotion) {
  const auto f = test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {0});
  CooperativeData data(f.model);
  std::mt19937 rng(8);
  CooperativeState start = f.state;
  test::setRandomClosedChainVelocity(f.model, data, start, rng, 0.5);
  SimulationOptions options;
  options.duration = 0.02;
  options.time_step = 1e-4;
  const SimulationResult run = simulate(f.model, start, [](double, const CooperativeState&, CooperativeData&,
                                                          Eigen::VectorXd& tau) { tau.setZero(); }, options);
  PassiveJointKinematics kin(f.model, {0});
  const double h = options.time_step;
  for (std::size_t k = 1; k + 1 < run.samples.size(); k += 37) {
    const auto& s = run.samples[k];
    updateClosedChainKinematics(f.model, data, s.state);
    updatePassiveJointKinematics(f.model, data, kin);
    Eigen::VectorXd v_a(5);
    for (int c = 0; c < 5; ++c) v_a[c] = s.state.v[kin.actuated[static_cast<std::size_t>(c)]];
    const auto& before = run.samples[k - 1].state.X_WO;
    const auto& after = run.samples[k + 1].state.X_WO;
    const Eigen::Vector3d com = f.model.object().com_O;
    const Eigen::Vector3d v_fd = (after.transformPoint(com) - before.transformPoint(com)) / (2 * h);
    const double w_fd = rotationVector<double>(after.rotation() * before.rotation().transpose()).z() / (2 * h);
    const Eigen::Vector3d x_dot = kin.Q * v_a;
    EXPECT_NEAR(x_dot[0], v_fd.x(), 1e-5);
    EXPECT_NEAR(x_dot[1], v_fd.y(), 1e-5);
    EXPECT_NEAR(x_dot[2], w_fd, 1e-5);
  }
}

TEST(PassiveJointKinematics, RefusesWhatCannotBeDrivenThroughTheObject) {
  const auto f = test::twoPlanarArmsHoldingBar();
  try {
    PassiveJointKinematics(f.model, {0, 1, 3, 4});
    FAIL() << "two actuated joints drove a 3-DOF object";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("robot 'left' joint 0"), std::string::npos) << message;
    EXPECT_NE(message.find("2 actuated joints for the object's 3"), std::string::npos) << message;
  }
  // Both arms from one base point below the bar, both base joints passive: turning either moves
  // the whole chain about that point, so R_p's two columns are parallel.
  const RobotModel arm = planar3r();
  const Transform base = Transform::Translation({0.2, 0, 0});
  const std::vector<CooperatingRobot> robots = {{"left", arm, base, arm.toolFrame()},
                                                {"right", arm, base, arm.toolFrame()}};
  const CooperativeModel same_base(robots, f.model.object(), {f.model.grasp(0), f.model.grasp(1)}, f.model.gravity(), true);
  const CooperativeState state = closedInitialState(
      same_base, {}, f.state.X_WO, {{std::nullopt, deg({145.2, -30.1, -115.1}), {}, std::nullopt}, {std::nullopt, deg({34.9, 30.1, 115}), {}, std::nullopt}});
  CooperativeData data(same_base);
  updateClosedChainKinematics(same_base, data, state);
  PassiveJointKinematics kin(same_base, {0, 3});
  try {
    updatePassiveJointKinematics(same_base, data, kin);
    FAIL() << "two passive joints on one axis were driven";
  } catch (const NumericalError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("robot 'left' joint 0, robot 'right' joint 0"), std::string::npos) << message;
    EXPECT_NE(message.find("cannot be driven through the object"), std::string::npos) << message;
  }
}

struct StepRun {
  ClosedLoopResult loop;
  Eigen::Vector3d offset;  ///< the step: x, y (m), angle (rad)
  Eigen::Vector3d stiffness;
};

// A step of the object's set-point by (3 cm, −2 cm, 8°), the controller evaluated continuously.
StepRun stepResponse(const test::CooperativeFixture& f, double period, double duration) {
  PassiveJointControllerSettings settings;
  settings.gains = {60, 12, 4, 0.8};
  const Transform& X0 = f.state.X_WO;
  const Transform target(rotationZ(8 * kDeg) * X0.rotation(), X0.translation() + Eigen::Vector3d(0.03, -0.02, 0));
  PassiveJointController controller(f.model, ObjectTrajectory({{0, target}, {1, target}}, WaypointBlend::kStep),
                                    SqueezeProfile(), settings);
  ClosedLoopOptions options;
  options.control_period = period;
  options.plant.time_step = 1e-3;
  options.plant.duration = duration;
  StepRun run{runClosedLoop(f.model, f.state, controller, options), {0.03, -0.02, 8 * kDeg}, {60, 60, 4}};
  return run;
}

// V = kinetic energy + ½ Δxᵀ K_p Δx (eq. 17) never increases along a step response (eq. 24).
void expectLyapunovDecreases(const test::CooperativeFixture& f) {
  const StepRun run = stepResponse(f, 0.0, 2.0);
  const Transform& X0 = f.state.X_WO;
  const Eigen::Vector3d target = X0.translation() + Eigen::Vector3d(run.offset.x(), run.offset.y(), 0);
  double previous = INFINITY, first = 0;
  double worst_rise = 0;
  for (const auto& s : run.loop.plant.samples) {
    const Eigen::Vector3d dp = target - s.state.X_WO.translation();
    const double dtheta = run.offset.z() - rotationVector<double>(s.state.X_WO.rotation() * X0.rotation().transpose()).z();
    const double V = s.energy.kinetic + 0.5 * (run.stiffness.x() * dp.x() * dp.x() + run.stiffness.y() * dp.y() * dp.y() +
                                               run.stiffness.z() * dtheta * dtheta);
    if (first == 0) first = V;
    worst_rise = std::max(worst_rise, V - previous);
    previous = V;
  }
  EXPECT_LT(worst_rise, 1e-7 * first);
  EXPECT_LT(previous, 0.05 * first);  // and it converges
}

TEST(PassiveJointController, TheLyapunovFunctionNeverIncreasesAlongAStepResponse) {
  expectLyapunovDecreases(test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {0}));
  expectLyapunovDecreases(threePlanarArmsHoldingBar({0}));
}

// The paper's simulation: joint 1 of arm 1 passive, the bar moving, a 2 N squeeze; the moment
// component is the uncontrolled one, the two forces reach their reference and stay there.
TEST(PassiveJointController, HoldsTheControlledSqueezeWhileTheObjectMovesAndNoTorqueAtThePassiveJoint) {
  const auto f = test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {0});
  PassiveJointControllerSettings settings;
  settings.gains = {400, 40, 100, 20};
  settings.squeeze_integral = 30;
  const Transform& X0 = f.state.X_WO;
  const Transform goal(rotationZ(10 * kDeg) * X0.rotation(), X0.translation() + Eigen::Vector3d(0.04, 0.03, 0));
  PassiveJointController controller(f.model, ObjectTrajectory({{0, X0}, {1.5, goal}, {3, X0}}, WaypointBlend::kThrough),
                                    SqueezeProfile(2), settings);
  ClosedLoopOptions options;
  options.control_period = 1e-3;
  options.plant.duration = 3;
  const ClosedLoopResult run = runClosedLoop(f.model, f.state, controller, options);
  ASSERT_EQ(controller.uncontrolledSqueeze().size(), 1u);
  EXPECT_EQ(squeezeComponentName(f.model, controller.uncontrolledSqueeze()[0]), "robot 'left' n_z");
  CooperativeData data(f.model);
  Eigen::VectorXd s_true(6), s_wanted(6);
  const Eigen::VectorXd squeeze = 2 * squeezeTowardsCentre(f.model, 1);
  double worst = 0, moving = 0;
  for (const auto& sample : run.plant.samples) {
    EXPECT_EQ(sample.tau[0], 0.0);
    if (sample.time < 0.5) continue;
    updateClosedChainKinematics(f.model, data, sample.state);
    squeezeAtCentre(f.model, data, sample.F, s_true);
    squeezeAtCentre(f.model, data, squeeze, s_wanted);
    for (const int c : {0, 1}) worst = std::max(worst, std::abs(s_true[c] - s_wanted[c]));
    moving = std::max(moving, sample.state.V_WC.linear().norm());
  }
  EXPECT_GT(moving, 0.02);
  EXPECT_LT(worst, 0.05);
  // The bar lies along x: the left arm's squeeze is +2 N along it, nothing else.
  updateClosedChainKinematics(f.model, data, f.state);
  squeezeAtCentre(f.model, data, squeeze, s_wanted);
  EXPECT_LT((s_wanted.head(3) - Eigen::Vector3d(2, 0, 0)).norm(), 1e-9);
}

// One passive joint: the uncontrolled component is the largest entry of D_fj (eq. 30). Two
// passive joints (three arms, left joint 1 and top joint 2): the column-pivoted choice leaves two
// components uncontrolled, both passive joints receive nothing, and the four controlled
// components reach their reference while the object moves.
TEST(PassiveJointController, TheUncontrolledSqueezeIsTheLargestEntryOfDfjAndGeneralisesToSeveralJoints) {
  {
    const auto f = test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {0});
    PassiveJointController controller(f.model, ObjectTrajectory({{0, f.state.X_WO}, {1, f.state.X_WO}}, WaypointBlend::kStep),
                                      SqueezeProfile(2), PassiveJointControllerSettings{});
    Measurement reading(f.model);
    reading.q = f.state.q;
    reading.v.setZero();
    Eigen::VectorXd tau(f.model.nv());
    controller.update(reading, tau);
    Eigen::Index largest = 0;
    controller.kinematics().D.col(0).cwiseAbs().maxCoeff(&largest);
    ASSERT_EQ(controller.uncontrolledSqueeze().size(), 1u);
    EXPECT_EQ(controller.uncontrolledSqueeze()[0], largest);
  }
  const std::vector<int> passive = {0, 7};
  test::CooperativeFixture f = threePlanarArmsHoldingBar({0});
  std::vector<CooperatingRobot> robots;
  std::vector<Grasp> grasps;
  for (int i = 0; i < 3; ++i) {
    robots.push_back(f.model.robot(i));
    grasps.push_back(f.model.grasp(i));
  }
  robots[2].model = robots[2].model.withPassiveJoints({1});
  const CooperativeModel model(robots, f.model.object(), grasps, f.model.gravity(), true);
  ASSERT_EQ(model.passiveJoints(), passive);
  PassiveJointControllerSettings settings;
  settings.gains = {400, 40, 100, 20};
  settings.squeeze_integral = 30;
  const Transform& X0 = f.state.X_WO;
  const Transform goal(rotationZ(5 * kDeg) * X0.rotation(), X0.translation() + Eigen::Vector3d(0.02, 0.02, 0));
  PassiveJointController controller(model, ObjectTrajectory({{0, X0}, {1.5, goal}, {3, X0}}, WaypointBlend::kThrough),
                                    SqueezeProfile(2), settings);
  ClosedLoopOptions options;
  options.control_period = 1e-3;
  options.plant.duration = 3;
  const ClosedLoopResult run = runClosedLoop(model, f.state, controller, options);
  const std::vector<int>& uncontrolled = controller.uncontrolledSqueeze();
  ASSERT_EQ(uncontrolled.size(), 2u);
  CooperativeData data(model);
  Eigen::VectorXd s_true(9), s_wanted(9);
  const Eigen::VectorXd squeeze = 2 * squeezeTowardsCentre(model, 1);
  double worst = 0;
  for (const auto& sample : run.plant.samples) {
    EXPECT_EQ(sample.tau[0], 0.0);
    EXPECT_EQ(sample.tau[7], 0.0);
    if (sample.time < 0.5) continue;
    updateClosedChainKinematics(model, data, sample.state);
    squeezeAtCentre(model, data, sample.F, s_true);
    squeezeAtCentre(model, data, squeeze, s_wanted);
    for (int c = 0; c < 6; ++c) {
      if (c != uncontrolled[0] && c != uncontrolled[1]) worst = std::max(worst, std::abs(s_true[c] - s_wanted[c]));
    }
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_LT((run.plant.samples.back().state.X_WO.translation() - X0.translation()).norm(), 2e-3);
}

// A fault: left joint 2 swings free from 0.4 s; the controller switches to the passive-joint law
// and the object still reaches its set-point.
TEST(PassiveJointController, AJointThatFailsDuringTheRunIsTakenOverByThePassiveJointLaw) {
  const auto f = test::twoPlanarArmsHoldingBar();
  PassiveJointControllerSettings settings;
  settings.gains = {100, 20, 25, 5};
  settings.faults = {{1, 0.4}};
  const Transform& X0 = f.state.X_WO;
  const Transform target(X0.rotation(), X0.translation() + Eigen::Vector3d(0.02, 0.02, 0));
  PassiveJointController controller(f.model, ObjectTrajectory({{0, target}, {1, target}}, WaypointBlend::kStep),
                                    SqueezeProfile(1), settings);
  ClosedLoopOptions options;
  options.plant.duration = 3;
  options.plant.faults = settings.faults;
  const ClosedLoopResult run = runClosedLoop(f.model, f.state, controller, options);
  bool torque_before = false;
  for (const auto& s : run.plant.samples) {
    if (s.time < 0.4) torque_before = torque_before || s.tau[1] != 0;
    if (s.time >= 0.4) {
      EXPECT_EQ(s.tau[1], 0.0) << "t = " << s.time;
    }
  }
  EXPECT_TRUE(torque_before);
  ASSERT_EQ(controller.splitHistory().size(), 2u);
  EXPECT_EQ(controller.splitHistory()[1].first, 0.4);
  EXPECT_LT((run.plant.samples.back().state.X_WO.translation() - target.translation()).norm(), 2e-3);
}

}  // namespace
}  // namespace coopdyn
