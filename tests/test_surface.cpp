// Surface patches for sliding contacts: each patch's Jacobians and second-order terms against
// finite differences of its own point and frame, the task frame orthonormal with Z into the
// object, and the same check passing for a surface a user writes.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"

namespace coopdyn {
namespace {

Eigen::Vector3d angularRate(const Eigen::Matrix3d& R_dot, const Eigen::Matrix3d& R) {
  const Eigen::Matrix3d W = R_dot * R.transpose();  // [ω]×
  return Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

// frameAt's Jacobians and biasAt against central differences along s(t) = s + ṡ t.
void expectConsistent(const Surface& surface, const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) {
  SCOPED_TRACE(surface.describe());
  const SurfaceFrame f = surface.frameAt(s);
  EXPECT_LT((f.R.transpose() * f.R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(f.R.determinant(), 1.0, 1e-14);
  EXPECT_LT((f.R.col(2).transpose() * f.J_r).norm(), 1e-14);  // J_r tangent
  const double h = 1e-6;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d e = h * Eigen::Vector2d::Unit(k);
    const SurfaceFrame plus = surface.frameAt(s + e), minus = surface.frameAt(s - e);
    EXPECT_LT(((plus.r - minus.r) / (2 * h) - f.J_r.col(k)).norm(), 1e-8) << "J_r column " << k;
    EXPECT_LT((angularRate((plus.R - minus.R) / (2 * h), f.R) - f.J_w.col(k)).norm(), 1e-8) << "J_w column " << k;
  }
  // s̈ = 0: r̈ = a_r, ω̇ = a_ω.
  const double dt = 1e-4;
  const SurfaceFrame ahead = surface.frameAt(s + dt * s_dot), behind = surface.frameAt(s - dt * s_dot);
  const SurfaceBias b = surface.biasAt(s, s_dot);
  const Eigen::Vector3d r_ddot = (ahead.r - 2 * f.r + behind.r) / (dt * dt);
  const Eigen::Vector3d w_dot = (ahead.J_w - behind.J_w) * s_dot / (2 * dt);
  EXPECT_LT((r_ddot - b.r).norm(), 1e-5 * (1 + b.r.norm())) << r_ddot.transpose() << " vs " << b.r.transpose();
  EXPECT_LT((w_dot - b.w).norm(), 1e-6 * (1 + b.w.norm())) << w_dot.transpose() << " vs " << b.w.transpose();
}

const Transform kPose(rotationFromVector<double>(Eigen::Vector3d(0.3, -0.5, 0.8)), Eigen::Vector3d(0.1, -0.2, 0.05));

TEST(Surface, EachPatchAgreesWithItsFiniteDifferences) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const PlaneSurface plane(kPose, {0.2, 0.1});
  const CylinderSurface cylinder(kPose, 0.08, {-0.1, 0.1}, {-M_PI, M_PI});
  const SphereSurface sphere(kPose, 0.15, 1.2);
  for (int trial = 0; trial < 8; ++trial) {
    const Eigen::Vector2d s(0.1 * u(rng), 0.1 * u(rng)), s_dot(0.5 * u(rng), 0.5 * u(rng));
    expectConsistent(plane, s, s_dot);
    expectConsistent(cylinder, s, s_dot);
    expectConsistent(sphere, s, s_dot);
  }
}

// Z points into the object: towards the axis of a cylinder, the centre of a sphere.
TEST(Surface, TheNormalPointsIntoTheObject) {
  const CylinderSurface cylinder(kPose, 0.08, {-0.1, 0.1}, {-M_PI, M_PI});
  const SphereSurface sphere(kPose, 0.15, 1.2);
  const Eigen::Vector2d s(0.03, 0.05);
  const SurfaceFrame c = cylinder.frameAt(s), p = sphere.frameAt(s);
  const Eigen::Vector3d axis = kPose.rotation().col(2);
  const Eigen::Vector3d to_axis = kPose.translation() + axis * axis.dot(c.r - kPose.translation()) - c.r;
  EXPECT_NEAR(to_axis.norm(), 0.08, 1e-14);
  EXPECT_NEAR(c.R.col(2).dot(to_axis / to_axis.norm()), 1.0, 1e-14);
  EXPECT_NEAR((kPose.translation() - p.r).norm(), 0.15, 1e-14);
  EXPECT_NEAR(p.R.col(2).dot((kPose.translation() - p.r) / 0.15), 1.0, 1e-14);
  // Arc length: moving ṡ along s_2 of the cylinder goes |ṡ| m/s.
  EXPECT_NEAR(c.J_r.col(1).norm(), 1.0, 1e-14);
  EXPECT_NEAR(p.J_r.col(0).norm(), 1.0, 1e-14);
}

TEST(Surface, ThePatchKnowsItsEdges) {
  const PlaneSurface plane(Transform::Identity(), {0.2, 0.1});
  EXPECT_TRUE(plane.contains({0.19, -0.09}));
  EXPECT_FALSE(plane.contains({0.21, 0}));
  const SphereSurface sphere(Transform::Identity(), 0.1, 1.0);
  EXPECT_TRUE(sphere.contains({0.099, 3.0}));
  EXPECT_FALSE(sphere.contains({0.101, 0}));  // latitude 1.01 rad
  const CylinderSurface cylinder(Transform::Identity(), 0.1, {0, 0.2}, {0, M_PI / 2});
  EXPECT_TRUE(cylinder.contains({0.1, 0.1}));
  EXPECT_FALSE(cylinder.contains({0.1, -0.01}));
  EXPECT_THROW(PlaneSurface(Transform::Identity(), {0, 1}), ContractError);
  EXPECT_THROW(SphereSurface(Transform::Identity(), 0.1, M_PI / 2), ContractError);
}

// A surface of one's own: the paraboloid z = −(x² + y²) / (2 c), touched from above, its frame
// the normalised gradient construction; the generic check applies to it unchanged.
class Paraboloid final : public Surface {
 public:
  explicit Paraboloid(double c) : c_(c) {}
  SurfaceFrame frameAt(const Eigen::Vector2d& s) const override {
    SurfaceFrame f;
    f.r << s[0], s[1], height(s);
    f.J_r << 1, 0, 0, 1, -s[0] / c_, -s[1] / c_;
    const Eigen::Vector3d x = f.J_r.col(0).normalized();
    const Eigen::Vector3d z = -f.J_r.col(0).cross(f.J_r.col(1)).normalized();  // down, into the body
    f.R << x, z.cross(x), z;
    // ω per ṡ_k by differencing the frame: a user may compute it any way that is exact enough.
    const double h = 1e-5;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d e = h * Eigen::Vector2d::Unit(k);
      f.J_w.col(k) = angularRate((rotation(s + e) - rotation(s - e)) / (2 * h), f.R);
    }
    return f;
  }
  SurfaceBias biasAt(const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) const override {
    SurfaceBias b;
    b.r << 0, 0, -s_dot.squaredNorm() / c_;
    const double dt = 1e-4;
    b.w = (frameAt(s + dt * s_dot).J_w - frameAt(s - dt * s_dot).J_w) * s_dot / (2 * dt);
    return b;
  }
  bool contains(const Eigen::Vector2d& s) const override { return s.norm() < c_; }
  std::string describe() const override { return "paraboloid"; }

 private:
  double height(const Eigen::Vector2d& s) const { return -s.squaredNorm() / (2 * c_); }
  Eigen::Matrix3d rotation(const Eigen::Vector2d& s) const {
    Eigen::Matrix<double, 3, 2> J;
    J << 1, 0, 0, 1, -s[0] / c_, -s[1] / c_;
    const Eigen::Vector3d x = J.col(0).normalized(), z = -J.col(0).cross(J.col(1)).normalized();
    Eigen::Matrix3d R;
    R << x, z.cross(x), z;
    return R;
  }
  double c_;
};

TEST(Surface, ASurfaceOfOnesOwnPassesTheSameCheck) {
  const Paraboloid paraboloid(0.5);
  expectConsistent(paraboloid, {0.05, -0.08}, {0.2, 0.3});
}

}  // namespace
}  // namespace coopdyn
