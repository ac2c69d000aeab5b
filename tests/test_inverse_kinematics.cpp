// Inverse kinematics: round trips on random reachable poses, a clear failure on unreachable ones.
#include <random>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "support/test_robots.hpp"

namespace coopdyn {
namespace {

TEST(InverseKinematics, RoundTripsOnRandomReachablePoses) {
  for (const std::string name : {"puma560", "puma262"}) {
    const RobotModel model = builtinRobot(name);
    RobotData data(model);
    std::mt19937 rng(17);
    std::normal_distribution<double> normal;
    int converged = 0;
    constexpr int kTrials = 30;
    for (int trial = 0; trial < kTrials; ++trial) {
      const Eigen::VectorXd q_true = test::randomJointVector(model, rng, 1.5);
      const Transform target = framePlacement(model, q_true, model.toolFrame());
      const Eigen::VectorXd q_start = q_true + Eigen::VectorXd::NullaryExpr(6, [&] { return 0.3 * normal(rng); });
      const auto result = inverseKinematics(model, data, model.toolFrame(), target, q_start);
      if (!result.converged) continue;
      ++converged;
      // The pose reached is the one asked for, whichever of the arm's solutions it found.
      const Transform reached = framePlacement(model, result.q, model.toolFrame());
      EXPECT_LE((reached.translation() - target.translation()).norm(), 1e-9);
      EXPECT_LE(orientationError<double>(target.rotation(), reached.rotation()).norm(), 1e-9);
      EXPECT_TRUE((result.q.array() >= model.positionLowerLimits().array()).all());
      EXPECT_TRUE((result.q.array() <= model.positionUpperLimits().array()).all());
    }
    EXPECT_GE(converged, kTrials * 9 / 10) << name;
  }
}

TEST(InverseKinematics, UnreachablePoseIsReportedNotReturned) {
  const RobotModel model = puma560();
  RobotData data(model);
  const Transform far_away = Transform::Translation(Eigen::Vector3d(3.0, 0, 0.5));
  const auto result = inverseKinematics(model, data, model.toolFrame(), far_away, Eigen::VectorXd::Zero(6));
  EXPECT_FALSE(result.converged);
  EXPECT_GT(result.position_error, 1.0);
  EXPECT_NE(result.message.find("did not converge"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("mm"), std::string::npos) << result.message;
}

TEST(InverseKinematics, PlanarArmPositionAndHeading) {
  const RobotModel model = planar3r();
  RobotData data(model);
  // docs/reference.md (Tinós & Terra): with the base at the origin, the load centre at
  // (0.2, 0.30) and the grasp 0.05 m to its left, arm 1 ≈ [141.40, −82.76, −58.64]° puts its tip
  // at (0.15, 0.30), level.
  const Transform target(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.15, 0.30, 0));
  Eigen::VectorXd q0(3);
  q0 << 2.4, -1.4, -1.0;
  const auto result = inverseKinematics(model, data, model.toolFrame(), target, q0);
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_NEAR(result.q[0] * 180 / M_PI, 141.40, 0.01);
  EXPECT_NEAR(result.q[1] * 180 / M_PI, -82.76, 0.01);
  EXPECT_NEAR(result.q[2] * 180 / M_PI, -58.64, 0.01);
}

}  // namespace
}  // namespace coopdyn
