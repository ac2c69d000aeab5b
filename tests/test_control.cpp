// The control layer: references, sensors and the sampled loop, Unseren's decoupled controller
// (its decoupling, its identity with the paper's formula, its convergence) and the object-level
// computed-torque baseline, and the plant's actuators (saturation, passive joints).
#include <cmath>
#include <memory>

#include <Eigen/SVD>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "support/cooperative_fixtures.hpp"

namespace coopdyn {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

ObjectWaypoint waypoint(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& rotation_vector,
                        const Eigen::Matrix3d& R0 = Eigen::Matrix3d::Identity()) {
  return {t, Transform(rotationFromVector<double>(rotation_vector) * R0, p)};
}

// A curved path with a turn about an axis that changes: the hardest case for the spline's ω, α.
ObjectTrajectory curvedPath(const Transform& X0, WaypointBlend blend) {
  const Eigen::Vector3d p0 = X0.translation();
  const Eigen::Matrix3d& R0 = X0.rotation();
  return ObjectTrajectory({waypoint(0.0, p0, Eigen::Vector3d::Zero(), R0),
                           waypoint(0.4, p0 + Eigen::Vector3d(0.04, 0.03, 0.02), Eigen::Vector3d(0.1, 0, 0.2), R0),
                           waypoint(0.8, p0 + Eigen::Vector3d(0.06, 0.07, 0.0), Eigen::Vector3d(0, 0.15, 0.4), R0),
                           waypoint(1.2, p0 + Eigen::Vector3d(0.02, 0.1, 0.03), Eigen::Vector3d(0, 0, 0.5), R0)},
                          blend);
}

TEST(ObjectReference, TheSplineThroughWaypointsIsTheDerivativeOfItsPoseAndDoesNotStop) {
  const ObjectTrajectory path = curvedPath(Transform::Translation({0.4, 0, 0.2}), WaypointBlend::kThrough);
  const Eigen::Vector3d com(0.01, -0.02, 0.03);
  for (std::size_t k = 0; k < path.waypoints().size(); ++k) {
    const Transform X = path.poseAt(path.waypoints()[k].time);
    EXPECT_LT((X.translation() - path.waypoints()[k].X_WO.translation()).norm(), 1e-14);
    EXPECT_LT((X.rotation() - path.waypoints()[k].X_WO.rotation()).norm(), 1e-14);
  }
  // Twist and acceleration against central differences of the pose and the twist.
  const double h = 1e-5;
  for (double t = 0.05; t < 1.2; t += 0.0937) {
    const ObjectMotion m = path.motionAt(com, t), before = path.motionAt(com, t - h), after = path.motionAt(com, t + h);
    const Eigen::Vector3d v_fd = (after.X_WO.transformPoint(com) - before.X_WO.transformPoint(com)) / (2 * h);
    const Eigen::Vector3d w_fd =
        rotationVector<double>(after.X_WO.rotation() * before.X_WO.rotation().transpose()) / (2 * h);
    const Vector6 a_fd = (after.V_WC.toVector() - before.V_WC.toVector()) / (2 * h);
    EXPECT_LT((m.V_WC.linear() - v_fd).norm(), 1e-8) << "t = " << t;
    EXPECT_LT((m.V_WC.angular() - w_fd).norm(), 1e-8) << "t = " << t;
    EXPECT_LT((m.dV_WC - a_fd).norm(), 1e-5) << "t = " << t;
  }
  // It passes the inner waypoints moving, with velocity and acceleration continuous there.
  for (std::size_t k = 1; k + 1 < path.waypoints().size(); ++k) {
    const double t = path.waypoints()[k].time, e = 1e-9;
    const ObjectMotion left = path.motionAt(com, t - e), right = path.motionAt(com, t + e);
    EXPECT_GT(left.V_WC.linear().norm(), 0.05);
    EXPECT_LT((left.V_WC.toVector() - right.V_WC.toVector()).norm(), 1e-7);
    EXPECT_LT((left.dV_WC - right.dV_WC).norm(), 1e-6);
  }
  // At rest at both ends.
  for (const double t : {0.0, 1.2}) {
    EXPECT_LT(path.motionAt(com, t).V_WC.toVector().norm(), 1e-14);
    EXPECT_LT(path.motionAt(com, t).dV_WC.norm(), 1e-12);
  }
}

TEST(ObjectReference, StepSetPointsHoldEachPoseFromItsTime) {
  const ObjectTrajectory steps({waypoint(0, {0, 0, 0}, {0, 0, 0}), waypoint(0.5, {0.1, 0, 0}, {0, 0, 0.2})},
                               WaypointBlend::kStep);
  EXPECT_EQ(steps.poseAt(0.4999).translation().x(), 0.0);
  EXPECT_EQ(steps.poseAt(0.5).translation().x(), 0.1);
  EXPECT_EQ(steps.motionAt(Eigen::Vector3d::Zero(), 0.7).V_WC.toVector().norm(), 0.0);
}

TEST(SqueezeReference, StepsAndRampsInTurn) {
  const SqueezeProfile squeeze(10, {{1.0, 20, 0}, {2.0, 0, 0.5}});
  EXPECT_EQ(squeeze.valueAt(0.99), 10);
  EXPECT_EQ(squeeze.valueAt(1.0), 20);
  EXPECT_DOUBLE_EQ(squeeze.valueAt(2.25), 10);
  EXPECT_EQ(squeeze.valueAt(3), 0);
  EXPECT_THROW(SqueezeProfile(0, {{1.0, 5, 2.0}, {2.0, 0, 0}}), ContractError);
}

// Forwards to a decoupled controller and keeps its commands at every update.
class RecordingController final : public Controller {
 public:
  explicit RecordingController(DecoupledController& inner) : inner_(inner) {}
  void update(const Measurement& m, Eigen::VectorXd& tau) override {
    inner_.update(m, tau);
    acceleration.push_back(inner_.accelerationCommand());
    internal.push_back(inner_.internalForceCommand());
  }
  std::vector<CooperativeModel::ObjectVector> acceleration;
  std::vector<Eigen::VectorXd> internal;

 private:
  DecoupledController& inner_;
};

ClosedLoopOptions exactLoop(double duration) {
  ClosedLoopOptions options;
  options.control_period = 1e-3;
  options.plant.time_step = 1e-3;
  options.plant.duration = duration;
  return options;
}

TEST(DecoupledController, ClosesTheLoopToObjectAccelerationAndInternalForceCommandsExactly) {
  const auto fixture = test::twoPuma560HoldingBox();
  for (const auto choice : {InternalForceChoice::kOrthogonal, InternalForceChoice::kMasterSlave}) {
    DecoupledControllerSettings settings;
    settings.internal_forces = choice;
    settings.internal_force_integral = 5;
    DecoupledController controller(fixture.model, curvedPath(fixture.state.X_WO, WaypointBlend::kThrough),
                                   SqueezeProfile(10, {{0.6, 20, 0.2}}), settings);
    RecordingController recorder(controller);
    const ClosedLoopResult run = runClosedLoop(fixture.model, fixture.state, recorder, exactLoop(1.2));
    ASSERT_EQ(run.plant.samples.size(), recorder.acceleration.size() + 1);  // the last sample has no update
    CooperativeData data(fixture.model);
    Eigen::MatrixXd Phi(fixture.model.numContactComponents(), 6);
    double worst_motion = 0, worst_force = 0;
    for (std::size_t k = 0; k < recorder.acceleration.size(); ++k) {
      const SimulationSample& s = run.plant.samples[k];
      worst_motion = std::max(worst_motion, (s.dV_WC - recorder.acceleration[k]).norm() /
                                                (1 + recorder.acceleration[k].norm()));
      updateClosedChainKinematics(fixture.model, data, s.state);
      updateLoadCarryingMap(data.W, choice, Eigen::MatrixXd(), Phi);
      const Eigen::VectorXd internal = s.F - Phi * (data.W * s.F);
      worst_force = std::max(worst_force, (internal - recorder.internal[k]).norm() / (1 + recorder.internal[k].norm()));
    }
    EXPECT_LT(worst_motion, 1e-9) << internalForceChoiceName(choice);
    EXPECT_LT(worst_force, 1e-9) << internalForceChoiceName(choice);
  }
}

// In continuous time the squeeze cannot move the object: evaluated at every integrator stage, a
// squeeze step leaves the motion unchanged to rounding. Sampled, the held squeeze torques act
// through a configuration that moves during the period: a coupling of the order of the period,
// which halves with it.
TEST(DecoupledController, ASqueezeStepLeavesTheObjectsMotionUnchanged) {
  const auto fixture = test::twoPuma560HoldingBox();
  const ObjectTrajectory path = curvedPath(fixture.state.X_WO, WaypointBlend::kThrough);
  auto motionChange = [&](double period, double& squeeze_change) {
    auto run = [&](const SqueezeProfile& squeeze) {
      DecoupledController controller(fixture.model, path, squeeze, DecoupledControllerSettings{});
      ClosedLoopOptions options = exactLoop(1.2);
      options.control_period = period;
      options.plant.time_step = period > 0 ? period : 1e-3;
      return runClosedLoop(fixture.model, fixture.state, controller, options);
    };
    const ClosedLoopResult steady = run(SqueezeProfile(10)), stepped = run(SqueezeProfile(10, {{0.5, 20, 0}}));
    double motion = 0;
    squeeze_change = 0;
    for (std::size_t k = 0; k < steady.plant.samples.size(); ++k) {
      const auto& a = steady.plant.samples[k].state;
      const auto& b = stepped.plant.samples[k].state;
      motion = std::max(motion, (a.X_WO.translation() - b.X_WO.translation()).norm());
      motion = std::max(motion, rotationVector<double>(a.X_WO.rotation() * b.X_WO.rotation().transpose()).norm());
      squeeze_change = std::max(squeeze_change, std::abs(steady.plant.samples[k].internal.pairs[0].tension -
                                                         stepped.plant.samples[k].internal.pairs[0].tension));
    }
    return motion;
  };
  double squeeze_change = 0;
  EXPECT_LT(motionChange(0.0, squeeze_change), 1e-11);
  EXPECT_NEAR(squeeze_change, 10, 1e-6);  // the squeeze did change, by the step
  const double at_1ms = motionChange(1e-3, squeeze_change), at_half_ms = motionChange(5e-4, squeeze_change);
  EXPECT_LT(at_1ms, 1e-4);
  EXPECT_NEAR(at_half_ms / at_1ms, 0.5, 0.1);
}

// Unseren's eqs. 4.66–4.68 term by term: D, b, A_e from the joint-space model, U = [A_e; B] with
// B = Φᵀ A (ν the object's twist), Ȧ_e q̇ and Ḃ q̇ by central differences along the motion —
// the controller's torques, computed without any of them, must be the same.
TEST(DecoupledController, IsUnserensFormulaTermByTerm) {
  const auto fixture = test::twoPuma560HoldingBox();
  const CooperativeModel& model = fixture.model;
  CooperativeData data(model);
  std::mt19937 rng(3);
  CooperativeState state = fixture.state;
  test::setRandomClosedChainVelocity(model, data, state, rng, 0.5);
  const auto choice = InternalForceChoice::kMasterSlave;  // a constant M_e: Ψ is smooth along the motion

  DecoupledControllerSettings settings;
  settings.internal_forces = choice;
  DecoupledController controller(model, curvedPath(state.X_WO, WaypointBlend::kThrough), SqueezeProfile(15), settings);
  Measurement reading(model);
  reading.time = 0.3;
  reading.q = state.q;
  reading.v = state.v;
  Eigen::VectorXd tau(model.nv());
  controller.update(reading, tau);

  // The A_e and B of a configuration moved by s along the motion (joints and object).
  auto constraintRows = [&](double s, Eigen::MatrixXd& A_e, Eigen::MatrixXd& B) {
    CooperativeState moved = state;
    moved.q += s * state.v;
    const Eigen::Vector3d p_C = state.X_WO.transformPoint(model.object().com_O) + s * state.V_WC.linear();
    const Eigen::Matrix3d R = rotationFromVector<double>(s * state.V_WC.angular()) * state.X_WO.rotation();
    moved.X_WO = Transform(R, p_C - R * model.object().com_O);
    updateClosedChainKinematics(model, data, moved);
    const InternalForceParametrization p = internalForceParametrization(data.W, choice);
    A_e = p.Psi.transpose() * data.A;
    B = p.Phi.transpose() * data.A;
  };
  const double h = 1e-6;
  Eigen::MatrixXd A_e_plus, B_plus, A_e_minus, B_minus;
  constraintRows(h, A_e_plus, B_plus);
  constraintRows(-h, A_e_minus, B_minus);
  const Eigen::VectorXd dA_e_qd = (A_e_plus - A_e_minus) / (2 * h) * state.v;
  const Eigen::VectorXd dB_qd = (B_plus - B_minus) / (2 * h) * state.v;

  const JointSpaceClosedChain chain = jointSpaceClosedChain(model, data, state, choice);
  const Eigen::MatrixXd& D = chain.closed_chain_inertia;
  const Eigen::MatrixXd B = chain.parametrization.Phi.transpose() * chain.A;
  Eigen::MatrixXd U(model.nv(), model.nv());
  U << chain.A_e, B;
  const Eigen::MatrixXd U_inverse = U.inverse();
  const Eigen::MatrixXd T = U_inverse.leftCols(6), Gamma = U_inverse.rightCols(6);
  const Eigen::VectorXd tau_e = chain.parametrization.M_e * controller.internalForceCommand();
  const Eigen::VectorXd tau_nu = controller.accelerationCommand();
  // τ_p = C + H_v + H_m q̇ − D (T Ȧ + Γ Ḃ) Γ ν, with b = C + H_m q̇ + H_v and Γ ν = q̇.
  const Eigen::VectorXd tau_p = chain.b - D * (T * dA_e_qd + Gamma * dB_qd);
  const Eigen::VectorXd tau_s = chain.A_e.transpose() * tau_e + D * Gamma * tau_nu;
  EXPECT_LT((tau - (tau_p + tau_s)).norm(), 1e-6 * tau.norm());
  // And the identities (4.55).
  EXPECT_LT((chain.A_e * T - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-9);
  EXPECT_LT((chain.A_e * Gamma).norm(), 1e-9);
  EXPECT_LT((Gamma * (B * state.v) - state.v).norm(), 1e-9 * state.v.norm());
}

TEST(DecoupledController, APoseOffsetDecaysAtTheRateTheGainsGive) {
  const auto fixture = test::twoPuma560HoldingBox();
  const double omega = 10;  // K_p = ω², K_d = 2ω: e(t) = e₀ (1 + ω t) e^{−ω t}
  DecoupledControllerSettings settings;
  settings.gains = {omega * omega, 2 * omega, omega * omega, 2 * omega};
  const Eigen::Vector3d offset(0.02, -0.01, 0.015);
  const Transform target(fixture.state.X_WO.rotation(), fixture.state.X_WO.translation() + offset);
  DecoupledController controller(fixture.model, ObjectTrajectory({{0, target}, {1, target}}, WaypointBlend::kStep),
                                 SqueezeProfile(5), settings);
  const ClosedLoopResult run = runClosedLoop(fixture.model, fixture.state, controller, exactLoop(0.6));
  for (const auto& s : run.plant.samples) {
    const double expected = offset.norm() * (1 + omega * s.time) * std::exp(-omega * s.time);
    const double actual = (target.translation() - s.state.X_WO.translation()).norm();
    EXPECT_NEAR(actual, expected, 0.01 * offset.norm()) << "t = " << s.time;
  }
}

// The rows of A_i's null space projected out: (1 − A_i⁺ A_i) x_i, robot by robot, at data's kinematics.
Eigen::VectorXd selfMotionPart(const CooperativeModel& model, const CooperativeData& data, const Eigen::VectorXd& x) {
  Eigen::VectorXd part = Eigen::VectorXd::Zero(x.size());
  for (int i = 0; i < model.numRobots(); ++i) {
    const int n = model.robot(i).model.nv(), k = model.contactDimension(i);
    const Eigen::MatrixXd A = data.A.block(model.contactOffset(i), model.jointOffset(i), k, n);
    const Eigen::VectorXd x_i = x.segment(model.jointOffset(i), n);
    part.segment(model.jointOffset(i), n) = x_i - A.completeOrthogonalDecomposition().solve(A * x_i);
  }
  return part;
}

// Unseren's controller on redundant arms: the object's acceleration, the internal forces and each
// arm's self-motion are commanded independently. With the controller's model the plant's, at every
// update the plant's q̈ is the commanded q̈*: its closure part gives the object its commanded
// acceleration, and its self-motion part is the posture task's, (1 − A⁺A) q̈* = (1 − A⁺A) y.
TEST(DecoupledController, RedundantArmsDecoupleObjectInternalForcesAndSelfMotion) {
  const auto fixture = test::twoPandasHoldingBox();
  const CooperativeModel& model = fixture.model;
  DecoupledControllerSettings settings;
  settings.internal_force_integral = 5;
  settings.posture.preferred = fixture.state.q + Eigen::VectorXd::Constant(model.nv(), 0.3);  // the posture task acts
  DecoupledController controller(model, curvedPath(fixture.state.X_WO, WaypointBlend::kThrough),
                                 SqueezeProfile(10, {{0.6, 20, 0.2}}), settings);
  struct Recorder final : Controller {
    explicit Recorder(DecoupledController& c) : inner(c) {}
    void update(const Measurement& m, Eigen::VectorXd& tau) override {
      inner.update(m, tau);
      acceleration.push_back(inner.accelerationCommand());
      internal.push_back(inner.internalForceCommand());
      ddq.push_back(inner.jointAccelerationCommand());
      posture.push_back(inner.postureAcceleration());
    }
    DecoupledController& inner;
    std::vector<CooperativeModel::ObjectVector> acceleration;
    std::vector<Eigen::VectorXd> internal, ddq, posture;
  } recorder(controller);
  // The plant without Baumgarte stabilization, whose β² e (closure errors near 1e-10 m) the
  // controller does not command: its q̈ is then the commanded one to rounding.
  ClosedLoopOptions loop = exactLoop(1.2);
  loop.plant.stabilization = {0, 0};
  const ClosedLoopResult run = runClosedLoop(model, fixture.state, recorder, loop);
  ASSERT_TRUE(run.plant.completed) << run.plant.failure;
  ASSERT_EQ(run.plant.samples.size(), recorder.acceleration.size() + 1);
  CooperativeData data(model);
  Eigen::MatrixXd Phi(model.numContactComponents(), 6);
  double worst_motion = 0, worst_force = 0, worst_joints = 0, worst_self_motion = 0, largest_self_motion = 0;
  for (std::size_t k = 0; k < recorder.acceleration.size(); ++k) {
    const SimulationSample& s = run.plant.samples[k];
    worst_motion = std::max(worst_motion, (s.dV_WC - recorder.acceleration[k]).norm() / (1 + recorder.acceleration[k].norm()));
    worst_joints = std::max(worst_joints, (s.ddq - recorder.ddq[k]).norm() / (1 + recorder.ddq[k].norm()));
    updateClosedChainKinematics(model, data, s.state);
    updateLoadCarryingMap(data.W, InternalForceChoice::kOrthogonal, Eigen::MatrixXd(), Phi);
    const Eigen::VectorXd internal = s.F - Phi * (data.W * s.F);
    worst_force = std::max(worst_force, (internal - recorder.internal[k]).norm() / (1 + recorder.internal[k].norm()));
    const Eigen::VectorXd self_motion = selfMotionPart(model, data, recorder.posture[k]);
    worst_self_motion = std::max(worst_self_motion, (selfMotionPart(model, data, recorder.ddq[k]) - self_motion).norm() /
                                                        (1 + self_motion.norm()));
    largest_self_motion = std::max(largest_self_motion, self_motion.norm());
  }
  EXPECT_LT(worst_motion, 1e-9);
  EXPECT_LT(worst_force, 1e-9);
  EXPECT_LT(worst_joints, 1e-9);
  EXPECT_LT(worst_self_motion, 1e-9);
  EXPECT_GT(largest_self_motion, 0.5);  // rad/s²: the posture task did command a self-motion
}

// The posture task: the object held still, each arm's self-motion takes it to its preferred
// configuration as far as the grasp allows (the null-space part of q_pref − q decays), under the
// decoupled controller, the baseline and the passive-joint law alike; without it the arms stay
// where they are. The object does not move either way (the passive-joint law: within its PD's error).
TEST(DecoupledController, ARedundantArmSettlesOnItsPreferredPostureWithoutMovingTheObject) {
  const auto fixture = test::twoPandasHoldingBox();
  const CooperativeModel& model = fixture.model;
  CooperativeData data(model);
  updateClosedChainKinematics(model, data, fixture.state);
  // A preferred configuration 0.3 rad along each arm's self-motion from where it starts.
  Eigen::VectorXd preferred = fixture.state.q;
  for (int i = 0; i < model.numRobots(); ++i) {
    const Eigen::MatrixXd A = data.A.block(model.contactOffset(i), model.jointOffset(i), 6, 7);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    preferred.segment(model.jointOffset(i), 7) += 0.3 * svd.matrixV().col(6);
  }
  const ObjectTrajectory hold({{0, fixture.state.X_WO}, {1, fixture.state.X_WO}}, WaypointBlend::kStep);
  auto selfMotionError = [&](const CooperativeState& state) {
    updateClosedChainKinematics(model, data, state);
    return selfMotionPart(model, data, preferred - state.q).norm();
  };
  for (const char* law : {"decoupled", "baseline", "passive_joint"}) {
    for (const bool posture : {true, false}) {
      PostureTask task;
      task.preferred = preferred;
      if (!posture) task.stiffness = task.damping = task.limit_stiffness = 0;
      DecoupledControllerSettings settings;
      settings.posture = task;
      std::unique_ptr<Controller> controller;
      const std::string name = law;
      if (name == "baseline") {
        controller = std::make_unique<ObjectComputedTorqueController>(model, hold, SqueezeProfile(10), settings.gains, task);
      } else if (name == "passive_joint") {
        PassiveJointControllerSettings passive;
        passive.gains = {2000, 200, 200, 20};  // force-level (N/m, N s/m; N m/rad, N m s/rad)
        passive.posture = task;
        controller = std::make_unique<PassiveJointController>(model, hold, SqueezeProfile(10), passive);
      } else {
        controller = std::make_unique<DecoupledController>(model, hold, SqueezeProfile(10), settings);
      }
      const ClosedLoopResult run = runClosedLoop(model, fixture.state, *controller, exactLoop(2.0));
      ASSERT_TRUE(run.plant.completed) << run.plant.failure;
      const double start = selfMotionError(run.plant.samples.front().state), end = selfMotionError(run.plant.samples.back().state);
      EXPECT_NEAR(start, 0.3 * std::sqrt(2.0), 1e-6);
      if (posture) {
        EXPECT_LT(end, 0.02 * start) << law;
      } else {
        EXPECT_GT(end, 0.9 * start) << law;
      }
      // The computed-torque laws hold the box to rounding; the passive-joint law's PD (no model of
      // the arms' inertia) within its steady error.
      const double still = name == "passive_joint" ? 2e-3 : 1e-6;
      for (const auto& s : run.plant.samples) {
        ASSERT_LT((s.state.X_WO.translation() - fixture.state.X_WO.translation()).norm(), still) << law << " t = " << s.time;
      }
    }
  }
}

// The three commands stay apart in continuous time (the law evaluated at every integrator stage):
// a step of the posture reference leaves the object's motion and the internal forces as they
// were, and a squeeze step leaves the object's motion and the arms' self-motion as they were.
TEST(DecoupledController, PostureAndSqueezeStepsLeaveTheOtherCommandsAlone) {
  const auto fixture = test::twoPandasHoldingBox();
  const CooperativeModel& model = fixture.model;
  const ObjectTrajectory path = curvedPath(fixture.state.X_WO, WaypointBlend::kThrough);
  auto run = [&](const SqueezeProfile& squeeze, bool posture_step) {
    DecoupledControllerSettings settings;
    settings.posture.preferred = fixture.state.q;
    if (posture_step) settings.posture.changes = {{0.4, fixture.state.q + Eigen::VectorXd::Constant(model.nv(), 0.3)}};
    DecoupledController controller(model, path, squeeze, settings);
    ClosedLoopOptions options = exactLoop(1.2);
    options.control_period = 0;
    return runClosedLoop(model, fixture.state, controller, options);
  };
  const ClosedLoopResult base = run(SqueezeProfile(10), false), posture = run(SqueezeProfile(10), true),
                         squeeze = run(SqueezeProfile(10, {{0.5, 20, 0}}), false);
  CooperativeData data(model);
  Eigen::MatrixXd Phi(model.numContactComponents(), 6);
  const auto internal = [&](const SimulationSample& s) {
    updateClosedChainKinematics(model, data, s.state);
    updateLoadCarryingMap(data.W, InternalForceChoice::kOrthogonal, Eigen::MatrixXd(), Phi);
    return Eigen::VectorXd(s.F - Phi * (data.W * s.F));
  };
  const auto selfMotion = [&](const SimulationSample& s) {
    updateClosedChainKinematics(model, data, s.state);
    return selfMotionPart(model, data, s.state.v);
  };
  double object_by_posture = 0, internal_by_posture = 0, posture_moved = 0, object_by_squeeze = 0, self_motion_by_squeeze = 0;
  for (std::size_t k = 0; k < base.plant.samples.size(); ++k) {
    const SimulationSample &a = base.plant.samples[k], &b = posture.plant.samples[k], &c = squeeze.plant.samples[k];
    const auto objectChange = [&](const SimulationSample& x) {
      return std::max((a.state.X_WO.translation() - x.state.X_WO.translation()).norm(),
                      rotationVector<double>(a.state.X_WO.rotation() * x.state.X_WO.rotation().transpose()).norm());
    };
    object_by_posture = std::max(object_by_posture, objectChange(b));
    object_by_squeeze = std::max(object_by_squeeze, objectChange(c));
    internal_by_posture = std::max(internal_by_posture, (internal(a) - internal(b)).norm() / (1 + internal(a).norm()));
    posture_moved = std::max(posture_moved, (a.state.q - b.state.q).norm());
    self_motion_by_squeeze = std::max(self_motion_by_squeeze, (selfMotion(a) - selfMotion(c)).norm());
  }
  EXPECT_LT(object_by_posture, 1e-9);
  EXPECT_LT(internal_by_posture, 1e-9);
  EXPECT_GT(posture_moved, 0.05);  // rad: the step did move the arms
  EXPECT_LT(object_by_squeeze, 1e-9);
  EXPECT_LT(self_motion_by_squeeze, 1e-9);
}

// Six-joint arms have no self-motion: a posture task, however strong, changes no torque.
TEST(DecoupledController, APostureTaskChangesNothingOnSixJointArms) {
  const auto fixture = test::twoPuma560HoldingBox();
  const ObjectTrajectory path = curvedPath(fixture.state.X_WO, WaypointBlend::kThrough);
  DecoupledControllerSettings plain, with_posture;
  with_posture.posture.preferred = fixture.state.q + Eigen::VectorXd::Constant(fixture.model.nv(), 0.5);
  with_posture.posture.stiffness = 1e4;
  DecoupledController a(fixture.model, path, SqueezeProfile(10), plain), b(fixture.model, path, SqueezeProfile(10), with_posture);
  ObjectComputedTorqueController c(fixture.model, path, SqueezeProfile(10), ObjectGains{}),
      d(fixture.model, path, SqueezeProfile(10), ObjectGains{}, with_posture.posture);
  Measurement reading(fixture.model);
  reading.q = fixture.state.q;
  reading.v = Eigen::VectorXd::Constant(fixture.model.nv(), 0.1);
  Eigen::VectorXd tau_a(fixture.model.nv()), tau_b(fixture.model.nv()), tau_c(fixture.model.nv()), tau_d(fixture.model.nv());
  for (const double t : {0.0, 0.3, 0.7}) {
    reading.time = t;
    a.update(reading, tau_a);
    b.update(reading, tau_b);
    c.update(reading, tau_c);
    d.update(reading, tau_d);
    EXPECT_EQ(tau_a, tau_b) << "t = " << t;
    EXPECT_EQ(tau_c, tau_d) << "t = " << t;
  }
}

TEST(ClosedLoop, NoiseIsSeededAndReproducibleBitForBit) {
  const auto fixture = test::twoPuma560HoldingBox();
  auto run = [&](std::uint64_t seed) {
    DecoupledController controller(fixture.model, curvedPath(fixture.state.X_WO, WaypointBlend::kThrough),
                                   SqueezeProfile(10), DecoupledControllerSettings{});
    ClosedLoopOptions options = exactLoop(0.2);
    options.noise = {1e-5, 1e-3, 0.5, 0.05, seed};
    return runClosedLoop(fixture.model, fixture.state, controller, options);
  };
  const ClosedLoopResult a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.plant.samples.size(), b.plant.samples.size());
  bool differs = false;
  for (std::size_t k = 0; k < a.plant.samples.size(); ++k) {
    EXPECT_EQ(a.plant.samples[k].state.q, b.plant.samples[k].state.q);
    EXPECT_EQ(a.plant.samples[k].tau, b.plant.samples[k].tau);
    differs = differs || a.plant.samples[k].tau != c.plant.samples[k].tau;
  }
  EXPECT_EQ(a.measurements.back().wrench[0].toVector(), b.measurements.back().wrench[0].toVector());
  EXPECT_TRUE(differs);
  // The reading is the true state plus noise of the deviation asked for.
  double squares = 0;
  for (std::size_t k = 0; k < a.measurements.size(); ++k) {
    squares += (a.measurements[k].v - a.plant.samples[k].state.v).squaredNorm();
  }
  const double deviation = std::sqrt(squares / static_cast<double>(a.measurements.size() * 12));
  EXPECT_NEAR(deviation, 1e-3, 1e-4);
}

TEST(ClosedLoop, EffortLimitsSaturateAndTheRunSaysHowOften) {
  auto fixture = test::twoPuma560HoldingBox();
  std::vector<CooperatingRobot> robots = {fixture.model.robot(0), fixture.model.robot(1)};
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(6, 8.0);  // N m: below gravity at the shoulder
  robots[0].model = robots[0].model.withEffortLimits(limits);
  const CooperativeModel limited(robots, fixture.model.object(), {fixture.model.grasp(0), fixture.model.grasp(1)},
                                 fixture.model.gravity(), false);
  DecoupledController controller(limited, curvedPath(fixture.state.X_WO, WaypointBlend::kThrough), SqueezeProfile(10),
                                 DecoupledControllerSettings{});
  const ClosedLoopResult run = runClosedLoop(limited, fixture.state, controller, exactLoop(0.3));
  EXPECT_GT(run.plant.saturatedFraction(), 0.5);
  EXPECT_LE(run.plant.saturatedFraction(), 1.0);
  for (const auto& s : run.plant.samples) {
    EXPECT_LE(s.tau.head(6).cwiseAbs().maxCoeff(), 8.0);
    EXPECT_GT(s.tau_commanded.head(6).cwiseAbs().maxCoeff(), 8.0);
  }
}

// Writes 5 N m on every joint: a law that ignores the model's passive joints.
class EverywhereController final : public Controller {
 public:
  void update(const Measurement&, Eigen::VectorXd& tau) override { tau.setConstant(5); }
};

TEST(ClosedLoop, APassiveJointReceivesNoTorqueUnderEveryLaw) {
  const auto fixture = test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {1});
  const CooperativeTask task{fixture.model, fixture.state, {}};
  std::vector<SimulationResult> results;
  for (const auto choice : {TorqueChoice::kZero, TorqueChoice::kHold, TorqueChoice::kConstant}) {
    SimulationTask simulation;
    simulation.torques = choice;
    simulation.squeeze = 3;
    simulation.constant_torques = Eigen::VectorXd::Constant(6, 2.0);
    simulation.options.duration = 0.05;
    results.push_back(runSimulation(task, simulation).result);
  }
  EverywhereController everywhere;
  ClosedLoopOptions options = exactLoop(0.05);
  options.noise.joint_velocity = 1e-3;
  results.push_back(runClosedLoop(fixture.model, fixture.state, everywhere, options).plant);
  for (const auto& result : results) {
    for (const auto& s : result.samples) EXPECT_EQ(s.tau[1], 0.0);
  }
  EXPECT_EQ(results.back().samples[1].tau_commanded[1], 5.0);
  EXPECT_THROW(DecoupledController(fixture.model, ObjectTrajectory({{0, fixture.state.X_WO}, {1, fixture.state.X_WO}}),
                                   SqueezeProfile(), DecoupledControllerSettings{}),
               InputError);
}

TEST(ClosedLoop, RefusesAPeriodThatIsNotAWholeNumberOfSteps) {
  const auto fixture = test::twoPuma560HoldingBox();
  EverywhereController everywhere;
  ClosedLoopOptions options = exactLoop(0.01);
  options.control_period = 1.5e-3;
  try {
    runClosedLoop(fixture.model, fixture.state, everywhere, options);
    FAIL() << "a 1.5 ms period on a 1 ms step ran";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("whole number of time steps"), std::string::npos) << error.what();
  }
}

TEST(ClosedLoop, NegativeGainsAreRefused) {
  const auto fixture = test::twoPuma560HoldingBox();
  DecoupledControllerSettings settings;
  settings.gains.position_damping = -1;
  const ObjectTrajectory hold({{0, fixture.state.X_WO}, {1, fixture.state.X_WO}});
  EXPECT_THROW(DecoupledController(fixture.model, hold, SqueezeProfile(), settings), ContractError);
  EXPECT_THROW(ObjectComputedTorqueController(fixture.model, hold, SqueezeProfile(), settings.gains), ContractError);
  EXPECT_THROW(controllerTypeFromName("pid"), InputError);
}

// The task layer's run: both controllers on the same task; with the object 20 % heavier than the
// controllers think, the decoupled controller's integral keeps the squeeze, the baseline's does not.
TEST(ControlTask, BothControllersTrackAndOnlyTheDecoupledOneHoldsTheSqueezeUnderAMassError) {
  const auto fixture = test::twoPuma560HoldingBox();
  CooperativeTask task{fixture.model, fixture.state, {}};
  task.motion.object = curvedPath(fixture.state.X_WO, WaypointBlend::kThrough);
  ControlTask control;
  control.squeeze = SqueezeProfile(10, {{0.6, 20, 0}});
  control.settings.internal_force_integral = 20;
  control.loop = exactLoop(1.2);
  control.object_mass_scale = 1 / 1.2;
  const ControlRun decoupled = runControl(task, control);

  control.type = ControllerType::kObjectComputedTorque;
  const ControlRun baseline = runControl(task, control);
  EXPECT_LT(decoupled.metrics.max_object_position_error, 2e-3);
  EXPECT_LT(baseline.metrics.max_object_position_error, 2e-3);
  EXPECT_LT(decoupled.metrics.rms_internal_force_error, 0.5 * baseline.metrics.rms_internal_force_error);
  EXPECT_EQ(decoupled.metrics.max_passive_joint_torque, 0.0);
  EXPECT_EQ(decoupled.samples.size(), decoupled.loop.plant.samples.size());
}

TEST(ControlTask, AReferenceOutOfReachIsNamedWithItsTime) {
  const auto fixture = test::twoPuma560HoldingBox();
  CooperativeTask task{fixture.model, fixture.state, {}};
  const Transform far(fixture.state.X_WO.rotation(), fixture.state.X_WO.translation() + Eigen::Vector3d(2.0, 0, 0));
  task.motion.object = ObjectTrajectory({{0, fixture.state.X_WO}, {1, far}});
  ControlTask control;
  control.loop = exactLoop(1.0);
  try {
    runControl(task, control);
    FAIL() << "a reference 2 m away ran";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("out of reach at t = "), std::string::npos) << message;
    EXPECT_NE(message.find("robot '"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace coopdyn

namespace coopdyn {
namespace {

// One rotation rule for every interpolation: the shortest turn between neighbouring waypoints.
// Through 0°, −60° and −200° about z both blends turn the object −200° in all (the spline once
// went +220° the other way, anchored at the first waypoint); its angular velocity integrates to it.
TEST(ObjectTrajectoryRotation, EveryBlendTurnsTheShortestWayBetweenNeighbours) {
  const auto yaw = [](double degrees) {
    return Transform(Eigen::AngleAxisd(degrees * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero());
  };
  for (const WaypointBlend blend : {WaypointBlend::kRestAtEach, WaypointBlend::kThrough}) {
    const ObjectTrajectory trajectory({{0.0, yaw(0)}, {1.0, yaw(-60)}, {2.0, yaw(-200)}}, blend);
    double turned = 0;
    const int steps = 20000;
    for (int k = 0; k < steps; ++k) {  // the midpoint rule on ω_z
      const double t = 2.0 * (k + 0.5) / steps;
      turned += trajectory.motionAt(Eigen::Vector3d::Zero(), t).V_WC.angular().z() * 2.0 / steps;
      const Eigen::Vector3d axis_turn = rotationVector<double>(trajectory.poseAt(t).rotation());
      EXPECT_LT(std::abs(axis_turn.x()) + std::abs(axis_turn.y()), 1e-12);
    }
    EXPECT_NEAR(turned * 180 / M_PI, -200.0, 1e-3) << waypointBlendName(blend);
    EXPECT_LT((trajectory.poseAt(2.0).rotation() - yaw(-200).rotation()).norm(), 1e-12);
  }
  // A spline past a whole turn from its first waypoint is refused, naming the waypoint.
  EXPECT_THROW(ObjectTrajectory({{0.0, yaw(0)}, {1.0, yaw(-120)}, {2.0, yaw(-240)}, {3.0, yaw(-360)}}, WaypointBlend::kThrough),
               InputError);
}

}  // namespace
}  // namespace coopdyn
