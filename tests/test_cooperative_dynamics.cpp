// The closed chain's dynamics four ways — star-structured, dense KKT, joint-space KKT (Unseren
// 4.48) and the reduced-order model (4.64) — and the physics they must respect.
#include <random>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "support/cooperative_fixtures.hpp"
#include "support/test_robots.hpp"

namespace coopdyn {
namespace {

using test::CooperativeFixture;

class ClosedChain : public ::testing::TestWithParam<std::string> {
 protected:
  CooperativeFixture make(bool gravity = true) const {
    return GetParam() == "planar" ? test::twoPlanarArmsHoldingBar(gravity) : test::twoPuma560HoldingBox(gravity);
  }
};

// The object's static load Y = W F = h_o (object rows) carried by the orthogonal choice
// F = Φ Y, Φ = W⁺, at the terms in data.
Eigen::VectorXd minimumNormStaticWrenches(const CooperativeModel& model, const CooperativeData& data) {
  const auto p = internalForceParametrization(data.W, InternalForceChoice::kOrthogonal);
  return p.Phi * model.objectComponents(data.h_o);
}

double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

TEST_P(ClosedChain, InitialConfigurationIsClosed) {
  CooperativeFixture f = make();
  CooperativeData data(f.model);
  updateClosedChainKinematics(f.model, data, f.state);
  const auto [position, angle] = maxClosureError(f.model, data);
  EXPECT_LT(position, 1e-9);
  EXPECT_LT(angle, 1e-9);
}

TEST_P(ClosedChain, MobilityAndGraspRank) {
  CooperativeFixture f = make();
  CooperativeData data(f.model);
  updateClosedChainKinematics(f.model, data, f.state);
  const ClosedChainMobility m = closedChainMobility(f.model, data);
  // N + d − K for non-redundant rigid grasps: 6 + 3 − 6 = 3 in the plane, 12 + 6 − 12 = 6 in space.
  EXPECT_EQ(m.mobility, GetParam() == "planar" ? 3 : 6);
  EXPECT_EQ(m.grasp_rank, f.model.objectDof());
  EXPECT_EQ(m.internal_force_dimension, f.model.numContactComponents() - f.model.objectDof());
}

TEST_P(ClosedChain, FourFormulationsAgree) {
  CooperativeFixture f = make();
  CooperativeData data(f.model);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    test::setRandomClosedChainVelocity(f.model, data, f.state, rng, 1.0);
    const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(f.model.nv(), [&] { return 5 * normal(rng); });
    closedChainForwardDynamics(f.model, data, f.state, tau);
    const Eigen::VectorXd ddq_star = data.ddq, F_star = data.F;
    const Eigen::Matrix<double, 6, 1> dV_star = data.dV_WC;
    kktForwardDynamics(f.model, data, f.state, tau);
    EXPECT_LT(relativeError(data.ddq, ddq_star), 1e-9);
    EXPECT_LT(relativeError(data.F, F_star), 1e-9);
    EXPECT_LT(relativeError(data.dV_WC, dV_star), 1e-9);
    for (auto choice : {InternalForceChoice::kOrthogonal, InternalForceChoice::kMasterSlave}) {
      const JointSpaceClosedChain chain = jointSpaceClosedChain(f.model, data, f.state, choice);
      const JointSpaceSolution kkt = jointSpaceKktForwardDynamics(f.model, chain, tau);
      const JointSpaceSolution reduced = reducedOrderForwardDynamics(f.model, chain, tau);
      EXPECT_LT(relativeError(kkt.ddq, ddq_star), 1e-9) << internalForceChoiceName(choice);
      EXPECT_LT(relativeError(reduced.ddq, kkt.ddq), 1e-9) << internalForceChoiceName(choice);
      EXPECT_LT(relativeError(reduced.e, kkt.e), 1e-9) << internalForceChoiceName(choice);
      EXPECT_LT(relativeError(kkt.F, F_star), 1e-9) << internalForceChoiceName(choice);
      EXPECT_LT(relativeError(kkt.dV_WC, dV_star), 1e-9);
      // e = M_e F.
      EXPECT_LT(relativeError(chain.parametrization.M_e * F_star, kkt.e), 1e-9);
    }
  }
}

TEST_P(ClosedChain, ContactWrenchesReproduceTheObjectMotion) {
  CooperativeFixture f = make();
  CooperativeData data(f.model);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  test::setRandomClosedChainVelocity(f.model, data, f.state, rng, 1.5);
  const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(f.model.nv(), [&] { return 3 * normal(rng); });
  closedChainForwardDynamics(f.model, data, f.state, tau);
  // Newton–Euler at C from the contact wrenches at the grasps, each moved to C.
  const auto& object = f.model.object();
  const Eigen::Vector3d p_WC = f.state.X_WO.transformPoint(object.com_O);
  Eigen::Vector3d force = object.mass * f.model.gravity(), moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < f.model.numRobots(); ++i) {
    const Force w = contactWrench(f.model, data, data.F, i);
    force += w.linear();
    moment += w.angular() + (data.X_WG[static_cast<std::size_t>(i)].translation() - p_WC).cross(w.linear());
  }
  const Eigen::Matrix3d I_W = f.state.X_WO.rotation() * object.inertia_C * f.state.X_WO.rotation().transpose();
  const Eigen::Vector3d& omega = f.state.V_WC.angular();
  EXPECT_LT((force - object.mass * data.dV_WC.head<3>()).norm(), 1e-9 * (1 + force.norm()));
  EXPECT_LT((moment - I_W * data.dV_WC.tail<3>() - omega.cross(I_W * omega)).norm(), 1e-9 * (1 + moment.norm()));
  // Each robot: τ = M q̈ + h + Aᵀ F, checked with RNEA and the end-effector Jacobian.
  const Eigen::VectorXd residual = data.M * data.ddq + data.h + data.A.transpose() * data.F - tau;
  EXPECT_LT(residual.norm(), 1e-9 * (1 + tau.norm()));
}

TEST_P(ClosedChain, ProjectorIsIdempotentWithRankNMinusM) {
  CooperativeFixture f = make();
  CooperativeData data(f.model);
  const JointSpaceClosedChain chain = jointSpaceClosedChain(f.model, data, f.state, InternalForceChoice::kOrthogonal);
  const Eigen::MatrixXd P = chain.projector();
  EXPECT_LT((P * P - P).norm(), 1e-9 * P.norm());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P);
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()[i] > 1e-9 ? 1 : 0;
  EXPECT_EQ(rank, f.model.nv() - static_cast<int>(chain.A_e.rows()));
}

TEST_P(ClosedChain, StaticHoldWithOrthogonalChoiceHasNoInternalForce) {
  CooperativeFixture f = make();
  CooperativeData data(f.model);
  updateClosedChainTerms(f.model, data, f.state);
  // The torques that hold the object still: τ = g + Aᵀ F (at rest h = g).
  const Eigen::VectorXd F = minimumNormStaticWrenches(f.model, data);
  const Eigen::VectorXd tau = data.h + data.A.transpose() * F;
  closedChainForwardDynamics(f.model, data, f.state, tau);
  EXPECT_LT(data.ddq.norm(), 1e-9);
  EXPECT_LT(data.dV_WC.norm(), 1e-9);
  EXPECT_LT(relativeError(data.F, F), 1e-9);
  const InternalForceReport report = internalForceReport(f.model, data, data.F);
  EXPECT_LT(report.max_internal_force, 1e-9);
  // By hand: the object is symmetric about its centre between the grasps, so each grasp
  // carries half its weight and no moment.
  const double weight = f.model.object().mass * f.model.gravity().norm();
  for (int i = 0; i < 2; ++i) {
    const Force w = contactWrench(f.model, data, data.F, i);
    EXPECT_NEAR((-w.linear().dot(f.model.gravity().normalized())), weight / 2, 1e-9);
    EXPECT_LT((w.linear() + f.model.gravity().normalized() * weight / 2).norm(), 1e-9);
    EXPECT_LT(w.angular().norm(), 1e-9);
  }
}

TEST_P(ClosedChain, SqueezeShowsAsTension) {
  // Add a squeeze to the static hold: robot 1 pushes along the line towards robot 2 and robot 2
  // back, 10 N each; the report must read a tension of −10 N (compression).
  CooperativeFixture f = make();
  CooperativeData data(f.model);
  updateClosedChainTerms(f.model, data, f.state);
  const Eigen::Vector3d e = (data.X_WG[1].translation() - data.X_WG[0].translation()).normalized();
  Eigen::VectorXd squeeze = Eigen::VectorXd::Zero(f.model.numContactComponents());
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d f_i = (i == 0 ? 10.0 : -10.0) * e;
    const Eigen::Matrix3d R_GW = data.X_WG[static_cast<std::size_t>(i)].rotation().transpose();
    const auto& B = f.model.wrenchBasis(i);
    squeeze.segment(f.model.contactOffset(i), B.cols()) = B.topRows<3>().transpose() * (R_GW * f_i);
  }
  const Eigen::VectorXd tau = data.h + data.A.transpose() * (minimumNormStaticWrenches(f.model, data) + squeeze);
  closedChainForwardDynamics(f.model, data, f.state, tau);
  EXPECT_LT(data.ddq.norm(), 1e-8);
  const InternalForceReport report = internalForceReport(f.model, data, data.F);
  ASSERT_EQ(report.pairs.size(), 1u);
  EXPECT_NEAR(report.pairs[0].tension, -10.0, 1e-8);
  EXPECT_LT(report.tension_residual, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Systems, ClosedChain, ::testing::Values("planar", "puma560"));

// Two random 7-joint arms (mixed axes, a prismatic joint) welded to a box, closed by
// construction: each grasp frame is where the arm's tool is at a random q. The star solve takes
// its compile-time 7-joint path here; the dense KKT solve checks it.
TEST(ClosedChain, SevenJointArmsTakeTheFixedSizePathAndAgreeWithKkt) {
  const RobotModel arm_a = robotFromUrdfString(test::randomSerialUrdf(7, 11));
  const RobotModel arm_b = robotFromUrdfString(test::randomSerialUrdf(7, 12));
  ASSERT_EQ(arm_a.nv(), 7);
  std::vector<CooperatingRobot> robots = {{"a", arm_a, Transform::Translation({0, -0.4, 0}), arm_a.toolFrame()},
                                          {"b", arm_b, Transform::Translation({0, 0.4, 0}), arm_b.toolFrame()}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Eigen::VectorXd q_a = Eigen::VectorXd::NullaryExpr(7, [&] { return unit(rng); });
  const Eigen::VectorXd q_b = Eigen::VectorXd::NullaryExpr(7, [&] { return unit(rng); });
  const Transform X_WO = Transform::Translation({0.1, 0, 0.3});
  std::vector<Grasp> grasps;
  for (const auto& [robot, q] : {std::pair{&robots[0], &q_a}, std::pair{&robots[1], &q_b}}) {
    const Transform X_WE = robot->X_WB * framePlacement(robot->model, *q, robot->end_effector);
    grasps.push_back({X_WO.inverse() * X_WE, ContactType::kRigid, 0.5});
  }
  RigidObject box = solidBox(Eigen::Vector3d(0.3, 0.2, 0.1), 500.0);
  const CooperativeModel model(robots, box, grasps, Eigen::Vector3d(0, 0, -9.81), false);
  CooperativeState state;
  state.q.resize(14);
  state.q << q_a, q_b;
  state.v = Eigen::VectorXd::Zero(14);
  state.X_WO = X_WO;
  state.V_WC = Motion::Zero();
  CooperativeData data(model);
  test::setRandomClosedChainVelocity(model, data, state, rng, 1.0);
  const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(14, [&] { return 3 * unit(rng); });
  closedChainForwardDynamics(model, data, state, tau);
  const Eigen::VectorXd ddq_star = data.ddq, F_star = data.F;
  kktForwardDynamics(model, data, state, tau);
  EXPECT_LT(relativeError(data.ddq, ddq_star), 1e-9);
  EXPECT_LT(relativeError(data.F, F_star), 1e-9);

  // The load distribution's 7-joint path against its general solver, on the motion just found.
  ClosedChainMotion motion(model);
  motion.state = state;
  motion.ddq = data.ddq;
  motion.dV_WC = data.dV_WC;
  LoadDistributionData loads(model);
  updateDynamicLoads(model, data, loads, motion);
  const Eigen::VectorXd weights = Eigen::VectorXd::LinSpaced(14, 0.5, 2.0);
  distributeLoad(model, data, loads, weights);
  const Eigen::VectorXd tau_star = loads.tau;
  distributeLoadLexicographic(model, data, loads, weights);
  EXPECT_LT(relativeError(loads.tau, tau_star), 1e-9);
}

// A Panda near its shoulder alignment: with joint 2 at 0 joints 1 and 3 share their axis, so its
// first six grasp columns lose rank while its seven keep it (a route that inverted those six, tried
// and measured in docs/performance.md, lost 3e-7 of accuracy here). The 7-joint route needs only
// the whole Jacobian's rank: at and near the alignment, and in the load distribution, it agrees
// with the dense KKT solve.
TEST(ClosedChain, APandaAtItsShoulderAlignmentAgreesWithKkt) {
  test::CooperativeFixture f = test::twoPandasHoldingBox();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const double shoulder : {0.0, 1e-7, 1e-4, 0.05, 0.4}) {
    CooperativeState state = f.state;
    state.q[1] = shoulder;
    CooperativeData data(f.model);
    test::setRandomClosedChainVelocity(f.model, data, state, rng, 1.0);
    const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(14, [&] { return 3 * unit(rng); });
    closedChainForwardDynamics(f.model, data, state, tau);
    const Eigen::VectorXd ddq_star = data.ddq, F_star = data.F;
    kktForwardDynamics(f.model, data, state, tau);
    EXPECT_LT(relativeError(data.ddq, ddq_star), 1e-9) << "q_2 = " << shoulder;
    EXPECT_LT(relativeError(data.F, F_star), 1e-9) << "q_2 = " << shoulder;
    ClosedChainMotion motion(f.model);
    motion.state = state;
    motion.ddq = data.ddq;
    motion.dV_WC = data.dV_WC;
    LoadDistributionData loads(f.model);
    updateDynamicLoads(f.model, data, loads, motion);
    const Eigen::VectorXd weights = Eigen::VectorXd::LinSpaced(14, 0.5, 2.0);
    distributeLoad(f.model, data, loads, weights);
    const Eigen::VectorXd tau_star = loads.tau;
    distributeLoadLexicographic(f.model, data, loads, weights);
    EXPECT_LT(relativeError(loads.tau, tau_star), 1e-9) << "q_2 = " << shoulder;
  }
}

TEST(ClosedChainInput, GraspMatrixThatLosesRankIsReported) {
  // Two point contacts cannot resist a moment about the line through them.
  CooperativeFixture f = test::twoPuma560HoldingBox();
  std::vector<CooperatingRobot> robots = {f.model.robot(0), f.model.robot(1)};
  std::vector<Grasp> grasps = {f.model.grasp(0), f.model.grasp(1)};
  for (auto& g : grasps) g.contact = ContactType::kPointWithFriction;
  const CooperativeModel model(robots, f.model.object(), grasps, f.model.gravity(), false);
  CooperativeData data(model);
  updateClosedChainKinematics(model, data, f.state);
  EXPECT_EQ(closedChainMobility(model, data).grasp_rank, 5);
  // The free motion is the rotation about the line through both grasp points (world y, through C).
  const std::string description = describeUnresistedMotion(model, data, f.state);
  EXPECT_NE(description.find("free to rotate about the axis through (0.450, 0.000, 0.200) m along (0.000, 1.000, 0.000)"),
            std::string::npos) << description;
  try {
    internalForceParametrization(data.W, InternalForceChoice::kOrthogonal);
    FAIL();
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("rank below 6"), std::string::npos) << error.what();
  }
}

// A planar system takes robots whose joints move in its plane at every configuration, whatever
// their bases' turn about z or flip over; a spatial arm, or a planar arm stood on its side, is
// refused by name.
TEST(ClosedChainInput, APlanarSystemRefusesRobotsThatLeaveItsPlane) {
  const CooperativeFixture f = test::twoPlanarArmsHoldingBar();
  const CooperatingRobot arm = f.model.robot(0);
  auto violation = [&](const Transform& X_WB) { return planarMotionViolation({"arm", arm.model, X_WB, arm.end_effector}); };
  EXPECT_EQ(violation(arm.X_WB), "");
  EXPECT_EQ(violation(Transform(rotationZ(0.7), Eigen::Vector3d(1, 2, 3))), "");
  EXPECT_EQ(violation(Transform(rotationX(M_PI), Eigen::Vector3d::Zero())), "");
  EXPECT_NE(violation(Transform(rotationX(M_PI / 2), Eigen::Vector3d::Zero())).find("robot 'arm' joint 0"), std::string::npos);
  const RobotModel puma = puma560();
  const std::string spatial = planarMotionViolation({"puma", puma, Transform::Identity(), puma.toolFrame()});
  EXPECT_NE(spatial.find("robot 'puma' joint 1"), std::string::npos) << spatial;
  EXPECT_NE(spatial.find("not the plane's normal z"), std::string::npos) << spatial;
  std::vector<CooperatingRobot> robots = {f.model.robot(0), {"puma", puma, Transform::Identity(), puma.toolFrame()}};
  EXPECT_THROW(CooperativeModel(robots, f.model.object(), {f.model.grasp(0), f.model.grasp(1)}, f.model.gravity(), true),
               InputError);
  EXPECT_NO_THROW(CooperativeModel(robots, f.model.object(), {f.model.grasp(0), f.model.grasp(1)}, f.model.gravity(), false));
}

// A data object is made for one model: the algorithms refuse another's at entry (ContractError),
// and accept it for a copy or a with… variant, which share the kinematic tree.
TEST(ClosedChainInput, DataMadeForAnotherModelIsRefused) {
  const RobotModel arm = planar3r();
  RobotData data(arm);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  EXPECT_NO_THROW(rnea(arm.withName("renamed").withPassiveJoints({0}), data, q, q, q));
  EXPECT_THROW(rnea(planar3r(), data, q, q, q), ContractError);  // the same arm, built again
  EXPECT_THROW(crba(puma560(), data, Eigen::VectorXd::Zero(6)), ContractError);
  RobotData puma_data(puma560());
  EXPECT_THROW(computeFrameJacobian(arm, puma_data, q, arm.toolFrame(), ReferenceFrame::kBase), ContractError);

  const CooperativeFixture two = test::twoPuma560HoldingBox();
  const CooperativeFixture ring = test::ringOfPuma560(3);
  CooperativeData two_data(two.model);
  try {
    updateClosedChainKinematics(ring.model, two_data, ring.state);
    FAIL() << "a CooperativeData for two robots was taken for three";
  } catch (const ContractError& error) {
    EXPECT_NE(std::string(error.what()).find("made for another cooperative model"), std::string::npos) << error.what();
  }
}

TEST(ClosedChainKinematics, ObjectPoseAndTwistFromEachRobot) {
  CooperativeFixture f = test::twoPuma560HoldingBox();
  CooperativeData data(f.model);
  std::mt19937 rng(9);
  test::setRandomClosedChainVelocity(f.model, data, f.state, rng, 1.0);
  updateClosedChainKinematics(f.model, data, f.state);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(objectPoseFromRobot(f.model, data, i).isApprox(f.state.X_WO, 1e-9));
    EXPECT_LT((objectTwistFromRobot(f.model, data, i).toVector() - f.state.V_WC.toVector()).norm(), 1e-9);
  }
  EXPECT_LT(data.constraint_velocity.norm(), 1e-9);
}

TEST(InternalForces, WeightedChoiceIsAValidParametrization) {
  CooperativeFixture f = test::twoPuma560HoldingBox();
  CooperativeData data(f.model);
  updateClosedChainKinematics(f.model, data, f.state);
  const int K = f.model.numContactComponents(), d = f.model.objectDof();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(K, K);
  Q.diagonal().head(6) *= 4.0;  // make the first grasp's wrench four times as costly
  const auto p = internalForceParametrization(data.W, InternalForceChoice::kWeighted, Q);
  EXPECT_LT((data.W * p.Phi - Eigen::MatrixXd::Identity(d, d)).norm(), 1e-9);
  EXPECT_LT((data.W * p.Psi).norm(), 1e-9);
  EXPECT_LT((p.M_e * p.Psi - Eigen::MatrixXd::Identity(K - d, K - d)).norm(), 1e-9);
  EXPECT_LT((p.M_e * p.Phi).norm(), 1e-9);
  // Φ is the Q-weighted minimum-norm solution: the costly first grasp carries less of a load.
  Eigen::VectorXd Y = Eigen::VectorXd::Zero(d);
  Y[2] = 19.62;
  const auto orthogonal = internalForceParametrization(data.W, InternalForceChoice::kOrthogonal);
  EXPECT_LT((p.Phi * Y).head(6).norm(), (orthogonal.Phi * Y).head(6).norm());
}

TEST(ClosedChainInput, SingularArmIsReportedNotNaN) {
  // A planar arm stretched straight cannot move its tip along its own line.
  CooperativeFixture f = test::twoPlanarArmsHoldingBar();
  f.state.q.segment(0, 3).setZero();
  CooperativeData data(f.model);
  EXPECT_THROW(closedChainForwardDynamics(f.model, data, f.state, Eigen::VectorXd::Zero(6)), NumericalError);
}

TEST(ClosedChainInput, SingularSpatialArmIsReportedNotNaN) {
  // A PUMA 560 with q5 = 0 has joints 4 and 6 on one line: its square A_i (the route a 6-joint arm
  // with a rigid grasp takes) is singular, and the solve names the arm instead of dividing by zero.
  CooperativeFixture f = test::twoPuma560HoldingBox();
  f.state.q[4] = 0.0;
  CooperativeData data(f.model);
  try {
    closedChainForwardDynamics(f.model, data, f.state, Eigen::VectorXd::Zero(12));
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("robot 'left'"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(data.ddq.allFinite());
}

// A state can be finite and still too large to evaluate: the squares of 1e200 rad/s overflow in
// the velocity terms. Every route (a 6-joint arm's square one, a planar arm's general one) says
// which robot and why, instead of failing an internal assertion or returning NaN (a fuzzer found
// this through an integration stage of an initial twist of 7e20 rad/s).
TEST(ClosedChainInput, AStateTooLargeToEvaluateIsReportedNotNaN) {
  for (CooperativeFixture f : {test::twoPuma560HoldingBox(), test::twoPlanarArmsHoldingBar()}) {
    f.state.v.setConstant(1e200);
    CooperativeData data(f.model);
    try {
      closedChainForwardDynamics(f.model, data, f.state, Eigen::VectorXd::Zero(f.model.nv()));
      FAIL() << "expected a NumericalError";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("not finite at this state"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("robot '"), std::string::npos) << e.what();
    }
    // The object's own terms: ω × I ω of a twist of 1e200 rad/s.
    f.state.v.setZero();
    f.state.V_WC = Motion(Eigen::Vector3d::Zero(), Eigen::Vector3d(1e200, 2e200, 0));
    EXPECT_THROW(
        {
          try {
            closedChainForwardDynamics(f.model, data, f.state, Eigen::VectorXd::Zero(f.model.nv()));
          } catch (const NumericalError& e) {
            EXPECT_NE(std::string(e.what()).find("not finite at this state"), std::string::npos) << e.what();
            throw;
          }
        },
        NumericalError);
  }
}

}  // namespace
}  // namespace coopdyn
