// The Gough–Stewart platform built from six legs: inverse and forward kinematics round-trip, the
// closed-form leg joints close the chain, six actuated slides drive its six freedoms, the inverse
// Jacobian against finite differences, the leg forces that hold the plate against statics in
// closed form, and a leg past its stroke refused by name. (Its dynamics in motion against
// Simbody: test_cooperative_vs_simbody.)
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "support/cooperative_fixtures.hpp"

namespace coopdyn {
namespace {

const HexapodGeometry kGeometry = symmetricHexapod(0.3, 0.2, 10 * M_PI / 180, 10 * M_PI / 180, 0.35, 0.6);

Transform randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return Transform(rotationFromVector<double>(Eigen::Vector3d(0.15 * u(rng), 0.15 * u(rng), 0.3 * u(rng))),
                   Eigen::Vector3d(0.04 * u(rng), 0.04 * u(rng), 0.42 + 0.04 * u(rng)));
}

// X moved by δx = [δp; δθ] (world axes, at P's origin), as the inverse Jacobian counts it.
Transform moved(const Transform& X, const Eigen::Matrix<double, 6, 1>& dx) {
  return Transform(rotationFromVector<double>(Eigen::Vector3d(dx.tail<3>())) * X.rotation(), X.translation() + dx.head<3>());
}

// ∂f/∂x at X by central differences, one column per component of δx.
template <typename Function>
Eigen::Matrix<double, Eigen::Dynamic, 6> centralDifferences(const Function& f, const Transform& X, double h) {
  Eigen::Matrix<double, Eigen::Dynamic, 6> J(f(X).size(), 6);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Matrix<double, 6, 1> d = h * Eigen::Matrix<double, 6, 1>::Unit(k);
    J.col(k) = (f(moved(X, d)) - f(moved(X, -d))) / (2 * h);
  }
  return J;
}

TEST(Hexapod, ForwardKinematicsInvertsTheInverse) {
  std::mt19937 rng(3);
  const Transform home = Transform::Translation({0, 0, 0.42});
  for (int trial = 0; trial < 20; ++trial) {
    const Transform X_WP = randomPose(rng);
    const Transform found = hexapodPlatePose(kGeometry, hexapodLegLengths(kGeometry, X_WP), home);
    EXPECT_LT((found.translation() - X_WP.translation()).norm(), 1e-12);
    EXPECT_LT(rotationVector<double>(found.rotation() * X_WP.rotation().transpose()).norm(), 1e-12);
  }
}

TEST(Hexapod, TheLegJointsCloseTheChainAndTheSlidesDriveIt) {
  std::mt19937 rng(5);
  test::CooperativeFixture f = test::hexapodHoldingPlate();
  CooperativeData data(f.model);
  for (int trial = 0; trial < 10; ++trial) {
    CooperativeState state = f.state;
    state.X_WO = randomPose(rng);
    state.q = hexapodLegJoints(kGeometry, state.X_WO);
    updateClosedChainKinematics(f.model, data, state);
    const auto [position, orientation] = maxClosureError(f.model, data);
    EXPECT_LT(position, 1e-14);
    EXPECT_LT(orientation, 1e-14);
  }
  const ClosedChainMobility mobility = closedChainMobility(f.model, data);
  EXPECT_EQ(mobility.mobility, 6);
  EXPECT_EQ(f.model.passiveJoints().size(), 30u);  // U and S joints: only the six slides act
}

TEST(Hexapod, InverseJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  const Transform X = randomPose(rng);
  const Eigen::Matrix<double, 6, 6> J = hexapodInverseJacobian(kGeometry, X);
  const auto lengths = [](const Transform& pose) { return Eigen::VectorXd(hexapodLegLengths(kGeometry, pose)); };
  EXPECT_LT((centralDifferences(lengths, X, 1e-6) - J).norm(), 1e-8);
}

// Statics by virtual work: the slides' forces that hold the platform still are f = J⁻ᵀ ∇V, V the
// potential energy of plate and legs as a function of the plate's pose (the legs following it,
// by hexapodLegJoints; ∇V by central differences). With those forces on the slides and nothing
// on the universal and spherical joints, the chain's forward dynamics finds it at rest.
TEST(Hexapod, TheSlideForcesOfVirtualWorkHoldItStill) {
  test::CooperativeFixture f = test::hexapodHoldingPlate();
  const Transform X_WP(rotationFromVector<double>(Eigen::Vector3d(0.05, -0.08, 0.2)), Eigen::Vector3d(0.01, 0.02, 0.43));
  const CooperativeModel& model = f.model;
  std::vector<RobotData> legs;
  for (int i = 0; i < 6; ++i) legs.emplace_back(model.robot(i).model);
  auto potential = [&](const Transform& X) {
    const Eigen::VectorXd q = hexapodLegJoints(kGeometry, X);
    double V = -model.object().mass * model.gravity().dot(X.transformPoint(model.object().com_O));
    for (int i = 0; i < 6; ++i) V += potentialEnergy(model.robot(i).model, legs[std::size_t(i)], Eigen::VectorXd(q.segment<6>(6 * i)));
    return V;
  };
  const auto energy = [&](const Transform& pose) { return Eigen::VectorXd::Constant(1, potential(pose)); };
  const Eigen::Matrix<double, 6, 1> gradient = centralDifferences(energy, X_WP, 1e-6).transpose();
  const Eigen::Matrix<double, 6, 1> slide_forces = hexapodInverseJacobian(kGeometry, X_WP).transpose().lu().solve(gradient);
  const CooperativeState state{hexapodLegJoints(kGeometry, X_WP), Eigen::VectorXd::Zero(36), X_WP, Motion::Zero()};
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(36);
  for (int i = 0; i < 6; ++i) tau[6 * i + 2] = slide_forces[i];
  CooperativeData data(model);
  closedChainForwardDynamics(model, data, state, tau);
  EXPECT_LT(data.ddq.norm(), 1e-6) << data.ddq.transpose();
  EXPECT_LT(data.dV_WC.norm(), 1e-6) << data.dV_WC.transpose();
  // And a wrong force on one slide does move it.
  tau[2] += 1.0;
  closedChainForwardDynamics(model, data, state, tau);
  EXPECT_GT(data.dV_WC.norm(), 1e-2);
}

TEST(Hexapod, ALegPastItsStrokeIsRefusedByName) {
  try {
    hexapodLegLengths(kGeometry, Transform::Translation({0, 0, 0.7}));
    FAIL() << "a plate 0.7 m up was reached";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("hexapod leg 1 would be"), std::string::npos) << message;
    EXPECT_NE(message.find("outside its stroke [0.35, 0.6] m"), std::string::npos) << message;
  }
  const Eigen::Matrix<double, 6, 1> home_lengths = hexapodLegLengths(kGeometry, Transform::Translation({0, 0, 0.42}));
  EXPECT_THROW(hexapodPlatePose(kGeometry, Eigen::Matrix<double, 6, 1>::Constant(2.0), Transform::Identity()), InputError);
  // From a guess in the base's plane every leg lies flat: no vertical motion, a singular platform.
  try {
    hexapodPlatePose(kGeometry, home_lengths, Transform::Identity());
    FAIL() << "Newton went on from a singular guess";
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("singular platform"), std::string::npos) << error.what();
  }
}

// Legs whose lines span fewer than six directions hold nothing, wherever the plate is: legs that
// coincide in pairs (the base pairs 60° apart meet, the plate pairs 0° apart too) leave three
// lines; a regular hexapod is refused at no pose of its workspace.
TEST(Hexapod, LegsThatDoNotHoldThePlateAreRefused) {
  const HexapodGeometry pairs = symmetricHexapod(0.3, 0.2, 60 * M_PI / 180, 0, 0.35, 0.6);
  std::mt19937 rng(3);
  for (int k = 0; k < 5; ++k) {
    try {
      hexapodLegLengths(pairs, randomPose(rng));
      FAIL() << "three distinct legs held the plate";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("span only 3 of the plate's 6 directions"), std::string::npos) << message;
      EXPECT_NE(message.find("legs 1 and 2 coincide, legs 3 and 4 coincide, legs 5 and 6 coincide"), std::string::npos) << message;
    }
  }
  for (int k = 0; k < 50; ++k) EXPECT_NO_THROW(hexapodLegLengths(kGeometry, randomPose(rng)));
}

}  // namespace
}  // namespace coopdyn
