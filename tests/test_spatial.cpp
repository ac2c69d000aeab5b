// The spatial algebra against its 6×6 matrix forms and the identities that tie them together.
#include <random>

#include <gtest/gtest.h>

#include "coopdyn/spatial/spatial.hpp"

namespace coopdyn {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

class SpatialTest : public ::testing::Test {
 protected:
  std::mt19937 rng{7};
  std::normal_distribution<double> normal;
  Eigen::Vector3d randomVector() { return Eigen::Vector3d::NullaryExpr([&] { return normal(rng); }); }
  Transform randomTransform() {
    const Eigen::Quaterniond q(Eigen::Vector4d::NullaryExpr([&] { return normal(rng); }).normalized());
    return Transform(q.toRotationMatrix(), randomVector());
  }
  Motion randomMotion() { return Motion(randomVector(), randomVector()); }
  Force randomForce() { return Force(randomVector(), randomVector()); }
  Inertia randomInertia() {
    const Eigen::Matrix3d A = Eigen::Matrix3d::NullaryExpr([&] { return normal(rng); });
    return Inertia(2.5, randomVector(), A * A.transpose() + Eigen::Matrix3d::Identity());
  }
};

Matrix6 motionCrossMatrix(const Motion& v) {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = skew(v.angular());
  X.topRightCorner<3, 3>() = skew(v.linear());
  X.bottomRightCorner<3, 3>() = skew(v.angular());
  return X;
}

TEST_F(SpatialTest, TransformsMatchTheirMatrices) {
  const Transform X = randomTransform();
  const Motion m = randomMotion();
  const Force f = randomForce();
  EXPECT_TRUE(X.act(m).toVector().isApprox(X.motionMatrix() * m.toVector(), 1e-14));
  EXPECT_TRUE(X.act(f).toVector().isApprox(X.forceMatrix() * f.toVector(), 1e-14));
  EXPECT_TRUE(X.actInverse(X.act(m)).isApprox(m, 1e-14));
  EXPECT_TRUE(X.actInverse(X.act(f)).isApprox(f, 1e-14));
  // The force transform is the inverse transpose of the motion transform: power is invariant.
  EXPECT_NEAR(X.act(f).dot(X.act(m)), f.dot(m), 1e-12);
  EXPECT_TRUE(X.forceMatrix().isApprox(X.motionMatrix().inverse().transpose(), 1e-13));
}

TEST_F(SpatialTest, CompositionAndInverse) {
  const Transform X_AB = randomTransform(), X_BC = randomTransform();
  const Motion m = randomMotion();
  EXPECT_TRUE((X_AB * X_BC).act(m).isApprox(X_AB.act(X_BC.act(m)), 1e-13));
  EXPECT_TRUE((X_AB * X_AB.inverse()).isApprox(Transform::Identity(), 1e-14));
}

TEST_F(SpatialTest, CrossProductsMatchTheirMatrices) {
  const Motion v = randomMotion(), m = randomMotion();
  const Force f = randomForce();
  EXPECT_TRUE(v.cross(m).toVector().isApprox(motionCrossMatrix(v) * m.toVector(), 1e-14));
  // v ×* = −(v ×)ᵀ
  EXPECT_TRUE(crossForce(v, f).toVector().isApprox(-motionCrossMatrix(v).transpose() * f.toVector(), 1e-14));
}

TEST_F(SpatialTest, InertiaMatrixAndTransforms) {
  const Inertia I = randomInertia();
  const Motion v = randomMotion();
  EXPECT_TRUE((I * v).toVector().isApprox(I.matrix() * v.toVector(), 1e-13));
  EXPECT_NEAR(I.kineticEnergy(v), 0.5 * v.toVector().dot(I.matrix() * v.toVector()), 1e-12);
  const Transform X = randomTransform();
  // I_A = X* I_B X⁻¹
  const Matrix6 expected = X.forceMatrix() * I.matrix() * X.motionMatrix().inverse();
  EXPECT_TRUE(X.act(I).matrix().isApprox(expected, 1e-12));
  EXPECT_TRUE(X.actInverse(X.act(I)).matrix().isApprox(I.matrix(), 1e-12));
  const Inertia J = randomInertia();
  EXPECT_TRUE((I + J).matrix().isApprox(I.matrix() + J.matrix(), 1e-12));
}

TEST_F(SpatialTest, ArticulatedInertiaMatchesItsMatrix) {
  const Inertia I = randomInertia(), J = randomInertia();
  const Motion a = randomMotion();
  const Force U = randomForce();
  ArticulatedInertia IA(I);
  EXPECT_TRUE(IA.matrix().isApprox(I.matrix(), 1e-15));
  EXPECT_TRUE((IA * a).isApprox(I * a, 1e-14));
  // Ia = IA − U Uᵀ / D, then a sum: every step against the dense 6 × 6 matrices.
  const double D = 3.7;
  IA.subtractOuterProduct(U, 1.0 / D);
  Matrix6 expected = I.matrix() - U.toVector() * U.toVector().transpose() / D;
  EXPECT_TRUE(IA.matrix().isApprox(expected, 1e-14));
  IA += ArticulatedInertia(J);
  expected += J.matrix();
  EXPECT_TRUE(IA.matrix().isApprox(expected, 1e-14));
  EXPECT_TRUE((IA * a).toVector().isApprox(expected * a.toVector(), 1e-14));
  // A transform acts on it as X* I X*ᵀ, and on a rigid body's inertia as on that inertia.
  const Transform X = randomTransform();
  EXPECT_TRUE(X.act(IA).matrix().isApprox(X.forceMatrix() * expected * X.forceMatrix().transpose(), 1e-12));
  EXPECT_TRUE(X.act(ArticulatedInertia(I)).matrix().isApprox(X.act(I).matrix(), 1e-12));
}

TEST_F(SpatialTest, RollPitchYawRoundTrip) {
  const Eigen::Vector3d rpy(0.3, -0.7, 2.1);
  const Eigen::Matrix3d R = rotationFromRollPitchYaw(rpy);
  EXPECT_TRUE(rollPitchYawFromRotation(R).isApprox(rpy, 1e-14));
  EXPECT_TRUE(R.isApprox(rotationZ(2.1) * rotationY(-0.7) * rotationX(0.3), 1e-15));
  const Eigen::Vector3d axis = randomVector().normalized();
  EXPECT_TRUE(rotationAboutAxis<double>(axis, std::sin(0.4), std::cos(0.4))
                  .isApprox(Eigen::AngleAxisd(0.4, axis).toRotationMatrix(), 1e-15));
}

TEST_F(SpatialTest, RotationVectorInvertsTheExponentialAtEveryAngle) {
  // Angles across the three branches (series, atan2, quaternion) and at their seams:
  // sin θ = 1e-4, θ = π/2, θ → π.
  const double kPi = 3.14159265358979323846;
  for (const double angle : {0.0, 1e-12, 1e-8, 0.99e-4, 1.01e-4, 1e-3, 0.3, 1.2, kPi / 2 - 1e-9, kPi / 2 + 1e-9,
                             2.5, kPi - 1e-6, kPi}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d axis = randomVector().normalized();
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const Eigen::Vector3d e = rotationVector<double>(R);
      // exp of the result gives R back (at π the sign of the axis is free).
      const Eigen::Matrix3d R_back = rotationFromVector<double>(e);
      EXPECT_LE((R_back - R).norm(), 4e-15) << "angle " << angle;
      // The exponential against Eigen's angle-axis rotation.
      EXPECT_LE((rotationFromVector<double>(Eigen::Vector3d(angle * axis)) - R).norm(), 4e-15) << "angle " << angle;
      EXPECT_NEAR(e.norm(), angle, 2e-15 + 1e-15 * angle) << "angle " << angle;
      if (angle > 0 && angle < 3) {
        EXPECT_LE((e - angle * axis).norm(), 4e-15 * (1 + angle / std::sin(angle))) << "angle " << angle;
      }
    }
  }
}

}  // namespace
}  // namespace coopdyn
