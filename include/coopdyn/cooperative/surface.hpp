// Patches of the object's surface on which a contact may slide (Mattone & De Luca, 002_*): a
// point r(s_F) and a task frame R_sur(s_F) — X and Y tangent, Z along the ingoing normal, into
// the object — as functions of two surface coordinates s_F, with their derivatives exact.
//
// Along a motion s_F(t), in the object frame O:
//   ṙ = J_r ṡ_F,             r̈ = J_r s̈_F + a_r(s_F, ṡ_F)
//   ω = J_ω ṡ_F (Ṙ_sur = [ω]× R_sur),   ω̇ = J_ω s̈_F + a_ω(s_F, ṡ_F)
// The analytic patches use arc-length coordinates where the surface has them (plane, cylinder);
// on a sphere s_F = ρ (latitude, longitude), arc length along meridians and at the equator.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "coopdyn/spatial/spatial.hpp"

namespace coopdyn {

/// The surface's first-order geometry at one s_F, in O.
struct SurfaceFrame {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();                ///< the point (m)
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();            ///< R_sur: columns X, Y (tangent), Z (ingoing normal)
  Eigen::Matrix<double, 3, 2> J_r = Eigen::Matrix<double, 3, 2>::Zero();  ///< ∂r/∂s_F (m per unit of s_F)
  Eigen::Matrix<double, 3, 2> J_w = Eigen::Matrix<double, 3, 2>::Zero();  ///< ω per ṡ_F (rad per unit of s_F)
};

/// The velocity-product parts of the second derivatives at (s_F, ṡ_F), in O.
struct SurfaceBias {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  ///< a_r = (d/dt J_r) ṡ_F (m/s²)
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  ///< a_ω = (d/dt J_ω) ṡ_F (rad/s²)
};

/// A patch of the object's surface. Derive from it for a surface of one's own: frameAt and
/// biasAt must agree with each other (the tests' finite-difference check applies to any patch).
class Surface {
 public:
  virtual ~Surface() = default;
  virtual SurfaceFrame frameAt(const Eigen::Vector2d& s) const = 0;
  virtual SurfaceBias biasAt(const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) const = 0;
  /// Whether s lies on the patch (a contact outside it has left the surface).
  virtual bool contains(const Eigen::Vector2d& s) const = 0;
  /// "plane", "cylinder of radius 0.1 m", …: for messages.
  virtual std::string describe() const = 0;
};

/// The surface coordinates of the patch point nearest `point_O` (in O), by Gauss–Newton from
/// `guess` on |r(s) − p|²: how a controller reads s_F from where its tool is. Works on any patch
/// with a regular J_r; NumericalError when it does not converge.
Eigen::Vector2d surfaceCoordinatesOf(const Surface& surface, const Eigen::Vector3d& point_O, const Eigen::Vector2d& guess);

/// The plane through X_OP's origin spanned by its x and y axes, its z axis the ingoing normal;
/// s_F = (x, y) in P, |x| ≤ half_extent.x(), |y| ≤ half_extent.y().
class PlaneSurface final : public Surface {
 public:
  PlaneSurface(const Transform& X_OP, const Eigen::Vector2d& half_extent);
  SurfaceFrame frameAt(const Eigen::Vector2d& s) const override;
  SurfaceBias biasAt(const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) const override;
  bool contains(const Eigen::Vector2d& s) const override;
  std::string describe() const override;

 private:
  Transform X_OP_;
  Eigen::Vector2d half_extent_;
};

/// The outside of the cylinder of radius ρ about X_OA's z axis, touched from outside (the normal
/// points to the axis). s_F = (z, ρ φ): along the axis, and arc length around it from X_OA's x
/// axis; z ∈ [z_min, z_max], φ ∈ [φ_min, φ_max].
class CylinderSurface final : public Surface {
 public:
  CylinderSurface(const Transform& X_OA, double radius, const Eigen::Vector2d& z_range, const Eigen::Vector2d& angle_range);
  SurfaceFrame frameAt(const Eigen::Vector2d& s) const override;
  SurfaceBias biasAt(const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) const override;
  bool contains(const Eigen::Vector2d& s) const override;
  std::string describe() const override;

 private:
  Transform X_OA_;
  double radius_;
  Eigen::Vector2d z_range_, angle_range_;
};

/// The outside of the sphere of radius ρ about X_OC's origin. s_F = ρ (θ, φ): latitude above
/// X_OC's x–y plane and longitude from its x axis; |θ| ≤ latitude_limit < π/2 (the poles, where
/// longitude is undefined, are off the patch).
class SphereSurface final : public Surface {
 public:
  SphereSurface(const Transform& X_OC, double radius, double latitude_limit);
  SurfaceFrame frameAt(const Eigen::Vector2d& s) const override;
  SurfaceBias biasAt(const Eigen::Vector2d& s, const Eigen::Vector2d& s_dot) const override;
  bool contains(const Eigen::Vector2d& s) const override;
  std::string describe() const override;

 private:
  Transform X_OC_;
  double radius_, latitude_limit_;
};

}  // namespace coopdyn
