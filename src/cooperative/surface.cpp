#include "coopdyn/cooperative/surface.hpp"

#include <Eigen/Cholesky>

#include <cmath>

#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"

namespace coopdyn {

namespace {

// A patch's frame and bias computed in its own frame X_OP, moved to O.
SurfaceFrame toObject(const Transform& X_OP, SurfaceFrame f) {
  const Eigen::Matrix3d& R_OP = X_OP.rotation();
  f.r = X_OP.transformPoint(f.r);
  f.R = R_OP * f.R;
  f.J_r = R_OP * f.J_r;
  f.J_w = R_OP * f.J_w;
  return f;
}

SurfaceBias toObject(const Transform& X_OP, SurfaceBias b) {
  b.r = X_OP.rotation() * b.r;
  b.w = X_OP.rotation() * b.w;
  return b;
}

void demandRange(const Eigen::Vector2d& range, const char* what) {
  COOPDYN_DEMAND(range.allFinite() && range[0] <= range[1], std::string(what) + ": the range's lower end exceeds its upper end");
}

}  // namespace

PlaneSurface::PlaneSurface(const Transform& X_OP, const Eigen::Vector2d& half_extent)
    : X_OP_(X_OP), half_extent_(half_extent) {
  COOPDYN_DEMAND(half_extent.allFinite() && (half_extent.array() > 0).all(), "a plane patch needs positive half extents");
}

SurfaceFrame PlaneSurface::frameAt(const Eigen::Vector2d& s) const {
  // r = s_1 x + s_2 y; the frame is P's, fixed.
  SurfaceFrame f;
  f.r << s[0], s[1], 0;
  f.J_r.topRows<2>().setIdentity();
  return toObject(X_OP_, f);
}

SurfaceBias PlaneSurface::biasAt(const Eigen::Vector2d&, const Eigen::Vector2d&) const { return {}; }

bool PlaneSurface::contains(const Eigen::Vector2d& s) const { return (s.cwiseAbs().array() <= half_extent_.array()).all(); }

std::string PlaneSurface::describe() const {
  return "plane of " + formatNumber(2 * half_extent_[0], 4) + " m by " + formatNumber(2 * half_extent_[1], 4) + " m";
}

CylinderSurface::CylinderSurface(const Transform& X_OA, double radius, const Eigen::Vector2d& z_range,
                                 const Eigen::Vector2d& angle_range)
    : X_OA_(X_OA), radius_(radius), z_range_(z_range), angle_range_(angle_range) {
  COOPDYN_DEMAND(std::isfinite(radius) && radius > 0, "a cylinder needs a positive radius");
  demandRange(z_range, "cylinder length");
  demandRange(angle_range, "cylinder angle");
}

SurfaceFrame CylinderSurface::frameAt(const Eigen::Vector2d& s) const {
  // φ = s_2 / ρ; n = (cos φ, sin φ, 0) outward, e_φ = ∂n/∂φ; r = ρ n + s_1 z.
  // R_sur = [z, e_φ, −n]; J_r = [z, e_φ]; ω = z ṡ_2 / ρ.
  const double phi = s[1] / radius_;
  const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0), e_phi(-std::sin(phi), std::cos(phi), 0), z = Eigen::Vector3d::UnitZ();
  SurfaceFrame f;
  f.r = radius_ * n + s[0] * z;
  f.R << z, e_phi, -n;
  f.J_r << z, e_phi;
  f.J_w.col(1) = z / radius_;
  return toObject(X_OA_, f);
}

SurfaceBias CylinderSurface::biasAt(const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) const {
  // a_r = ė_φ ṡ_2 = −n ṡ_2² / ρ (centripetal); the axis does not turn: a_ω = 0.
  const double phi = s[1] / radius_;
  SurfaceBias b;
  b.r = -Eigen::Vector3d(std::cos(phi), std::sin(phi), 0) * s_dot[1] * s_dot[1] / radius_;
  return toObject(X_OA_, b);
}

bool CylinderSurface::contains(const Eigen::Vector2d& s) const {
  const double phi = s[1] / radius_;
  return s[0] >= z_range_[0] && s[0] <= z_range_[1] && phi >= angle_range_[0] && phi <= angle_range_[1];
}

std::string CylinderSurface::describe() const { return "cylinder of radius " + formatNumber(radius_, 4) + " m"; }

SphereSurface::SphereSurface(const Transform& X_OC, double radius, double latitude_limit)
    : X_OC_(X_OC), radius_(radius), latitude_limit_(latitude_limit) {
  COOPDYN_DEMAND(std::isfinite(radius) && radius > 0, "a sphere needs a positive radius");
  COOPDYN_DEMAND(latitude_limit > 0 && latitude_limit < M_PI / 2, "a sphere patch's latitude limit must lie in (0, π/2)");
}

namespace {

// The sphere's local axes at latitude θ, longitude φ: outward n, e_θ = ∂n/∂θ, e_φ (unit, east).
struct SphereAxes {
  Eigen::Vector3d n, e_theta, e_phi;
  double cos_theta, sin_theta;
};

SphereAxes sphereAxes(const Eigen::Vector2d& s, double radius) {
  const double theta = s[0] / radius, phi = s[1] / radius;
  const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
  return {{ct * cp, ct * sp, st}, {-st * cp, -st * sp, ct}, {-sp, cp, 0}, ct, st};
}

}  // namespace

SurfaceFrame SphereSurface::frameAt(const Eigen::Vector2d& s) const {
  // r = ρ n; R_sur = [e_θ, e_φ, −n]; ∂r/∂s = [e_θ, cos θ e_φ]; ω = (−e_φ ṡ_1 + z ṡ_2) / ρ.
  const SphereAxes a = sphereAxes(s, radius_);
  SurfaceFrame f;
  f.r = radius_ * a.n;
  f.R << a.e_theta, a.e_phi, -a.n;
  f.J_r << a.e_theta, a.cos_theta * a.e_phi;
  f.J_w << -a.e_phi / radius_, Eigen::Vector3d::UnitZ() / radius_;
  return toObject(X_OC_, f);
}

SurfaceBias SphereSurface::biasAt(const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) const {
  // ė_θ = ω × e_θ, ė_φ = ω × e_φ, (cos θ)˙ = −sin θ ṡ_1 / ρ:
  //   a_r = (ω × e_θ) ṡ_1 + (cos θ ω × e_φ − sin θ (ṡ_1 / ρ) e_φ) ṡ_2,   a_ω = −(ω × e_φ) ṡ_1 / ρ.
  const SphereAxes a = sphereAxes(s, radius_);
  const Eigen::Vector3d omega = (-a.e_phi * s_dot[0] + Eigen::Vector3d::UnitZ() * s_dot[1]) / radius_;
  const Eigen::Vector3d e_phi_dot = omega.cross(a.e_phi);
  SurfaceBias b;
  b.r = omega.cross(a.e_theta) * s_dot[0] + (a.cos_theta * e_phi_dot - a.sin_theta * s_dot[0] / radius_ * a.e_phi) * s_dot[1];
  b.w = -e_phi_dot * s_dot[0] / radius_;
  return toObject(X_OC_, b);
}

bool SphereSurface::contains(const Eigen::Vector2d& s) const { return std::abs(s[0] / radius_) <= latitude_limit_; }

std::string SphereSurface::describe() const { return "sphere of radius " + formatNumber(radius_, 4) + " m"; }

Eigen::Vector2d surfaceCoordinatesOf(const Surface& surface, const Eigen::Vector3d& point_O, const Eigen::Vector2d& guess) {
  Eigen::Vector2d s = guess;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const SurfaceFrame frame = surface.frameAt(s);
    // δs = (J_rᵀ J_r)⁻¹ J_rᵀ (p − r(s)); the residual's normal part does not move s.
    const Eigen::Vector2d step = (frame.J_r.transpose() * frame.J_r).ldlt().solve(frame.J_r.transpose() * (point_O - frame.r));
    s += step;
    if (step.norm() < 1e-13 * (1 + s.norm())) return s;
  }
  throw NumericalError("the nearest point of the " + surface.describe() + " was not found from s_F = (" +
                       formatNumber(guess[0], 4) + ", " + formatNumber(guess[1], 4) + ")");
}

}  // namespace coopdyn
