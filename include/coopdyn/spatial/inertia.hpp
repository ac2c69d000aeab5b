// Spatial inertia of a rigid body about a frame's origin, stored as Featherstone does:
// mass m, first moment h = m c (c the centre of mass in the frame) and the rotational inertia
// I_o about the frame's origin (in the frame's axes). Sums of inertias are then plain sums.
#pragma once

#include <Eigen/Core>

#include "coopdyn/spatial/force.hpp"

namespace coopdyn {

/// Skew-symmetric matrix S(a) with S(a) b = a × b.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> skew(const Eigen::Matrix<Scalar, 3, 1>& a) {
  Eigen::Matrix<Scalar, 3, 3> s;
  s << Scalar(0), -a.z(), a.y(), a.z(), Scalar(0), -a.x(), -a.y(), a.x(), Scalar(0);
  return s;
}

template <typename Scalar>
class InertiaTpl {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

  InertiaTpl() : mass_(0), lever_(Vector3::Zero()), inertia_origin_(Matrix3::Zero()) {}
  /// From mass m, centre of mass c and rotational inertia I_c about the centre of mass.
  InertiaTpl(Scalar mass, const Vector3& com, const Matrix3& inertia_com)
      : mass_(mass), lever_(mass * com), inertia_origin_(inertia_com + mass * pointInertia(com)) {}
  static InertiaTpl Zero() { return InertiaTpl(); }
  /// From m, h = m c and I_o directly.
  static InertiaTpl FromMoments(Scalar mass, const Vector3& lever, const Matrix3& inertia_origin) {
    InertiaTpl I;
    I.mass_ = mass;
    I.lever_ = lever;
    I.inertia_origin_ = inertia_origin;
    return I;
  }

  Scalar mass() const { return mass_; }
  /// h = m c.
  const Vector3& lever() const { return lever_; }
  /// c; the origin for a massless body.
  Vector3 com() const { return mass_ > Scalar(0) ? Vector3(lever_ / mass_) : Vector3::Zero(); }
  /// I_o, about the frame's origin.
  const Matrix3& inertiaAboutOrigin() const { return inertia_origin_; }
  /// I_c = I_o − m S(c)ᵀS(c) (parallel axis).
  Matrix3 inertiaAboutCom() const { return inertia_origin_ - mass_ * pointInertia(com()); }

  /// Momentum of the body at twist [v; ω]: [m v + ω × h; I_o ω + h × v].
  ForceTpl<Scalar> operator*(const MotionTpl<Scalar>& v) const {
    return {mass_ * v.linear() + v.angular().cross(lever_), inertia_origin_ * v.angular() + lever_.cross(v.linear())};
  }

  /// The inertia of two bodies welded together, both in this frame.
  InertiaTpl operator+(const InertiaTpl& other) const {
    return FromMoments(mass_ + other.mass_, lever_ + other.lever_, inertia_origin_ + other.inertia_origin_);
  }
  InertiaTpl& operator+=(const InertiaTpl& other) {
    mass_ += other.mass_;
    lever_ += other.lever_;
    inertia_origin_ += other.inertia_origin_;
    return *this;
  }

  /// The 6×6 matrix acting on [v; ω]: [[m 1, −S(h)], [S(h), I_o]].
  Matrix6 matrix() const {
    Matrix6 I;
    const Matrix3 Sh = skew(lever_);
    I.template topLeftCorner<3, 3>() = mass_ * Matrix3::Identity();
    I.template topRightCorner<3, 3>() = -Sh;
    I.template bottomLeftCorner<3, 3>() = Sh;
    I.template bottomRightCorner<3, 3>() = inertia_origin_;
    return I;
  }

  /// Kinetic energy ½ vᵀ I v.
  Scalar kineticEnergy(const MotionTpl<Scalar>& v) const { return Scalar(0.5) * (*this * v).dot(v); }

  /// S(x)ᵀ S(x) = |x|² 1 − x xᵀ: the rotational inertia of a unit point mass at x.
  static Matrix3 pointInertia(const Vector3& x) { return x.squaredNorm() * Matrix3::Identity() - x * x.transpose(); }

 private:
  Scalar mass_;
  Vector3 lever_;
  Matrix3 inertia_origin_;
};

using Inertia = InertiaTpl<double>;
extern template class InertiaTpl<double>;

}  // namespace coopdyn
