// Spatial inertia of a rigid body, stored as mass m, centre of mass c (in the frame) and the
// rotational inertia I_c about the centre of mass (in the frame's axes).
#pragma once

#include <Eigen/Core>

#include "coopdyn/spatial/force.hpp"

namespace coopdyn {

template <typename Scalar>
class InertiaTpl {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

  InertiaTpl() : mass_(0), com_(Vector3::Zero()), inertia_com_(Matrix3::Zero()) {}
  InertiaTpl(Scalar mass, const Vector3& com, const Matrix3& inertia_com)
      : mass_(mass), com_(com), inertia_com_(inertia_com) {}
  static InertiaTpl Zero() { return InertiaTpl(); }

  Scalar mass() const { return mass_; }
  const Vector3& com() const { return com_; }
  const Matrix3& inertiaAboutCom() const { return inertia_com_; }

  /// Rotational inertia about the frame's origin: I_o = I_c + m S(c)ᵀS(c) (parallel axis).
  Matrix3 inertiaAboutOrigin() const {
    return inertia_com_ + mass_ * (com_.squaredNorm() * Matrix3::Identity() - com_ * com_.transpose());
  }

  /// Momentum h = I v: [m (v_o + ω × c); I_c ω + c × m (v_o + ω × c)].
  ForceTpl<Scalar> operator*(const MotionTpl<Scalar>& v) const {
    const Vector3 linear_momentum = mass_ * (v.linear() + v.angular().cross(com_));
    return {linear_momentum, inertia_com_ * v.angular() + com_.cross(linear_momentum)};
  }

  /// Sum of two inertias in the same frame (a composite body).
  InertiaTpl operator+(const InertiaTpl& other) const {
    const Scalar m = mass_ + other.mass_;
    if (m == Scalar(0)) return InertiaTpl(Scalar(0), Vector3::Zero(), inertia_com_ + other.inertia_com_);
    const Vector3 c = (mass_ * com_ + other.mass_ * other.com_) / m;
    const Vector3 d1 = com_ - c;
    const Vector3 d2 = other.com_ - c;
    auto shift = [](Scalar mi, const Vector3& d) {
      return (mi * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose())).eval();
    };
    return InertiaTpl(m, c, inertia_com_ + shift(mass_, d1) + other.inertia_com_ + shift(other.mass_, d2));
  }
  InertiaTpl& operator+=(const InertiaTpl& other) { return *this = *this + other; }

  /// The 6×6 matrix acting on [v_o; ω]: [[m I, -m S(c)], [m S(c), I_o]].
  Matrix6 matrix() const;

  /// Kinetic energy ½ vᵀ I v.
  Scalar kineticEnergy(const MotionTpl<Scalar>& v) const { return Scalar(0.5) * (*this * v).dot(v); }

 private:
  Scalar mass_;
  Vector3 com_;
  Matrix3 inertia_com_;
};

/// Skew-symmetric matrix S(a) with S(a) b = a × b.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> skew(const Eigen::Matrix<Scalar, 3, 1>& a) {
  Eigen::Matrix<Scalar, 3, 3> s;
  s << Scalar(0), -a.z(), a.y(), a.z(), Scalar(0), -a.x(), -a.y(), a.x(), Scalar(0);
  return s;
}

template <typename Scalar>
typename InertiaTpl<Scalar>::Matrix6 InertiaTpl<Scalar>::matrix() const {
  Matrix6 I;
  const Matrix3 mS = mass_ * skew(com_);
  I.template topLeftCorner<3, 3>() = mass_ * Matrix3::Identity();
  I.template topRightCorner<3, 3>() = -mS;
  I.template bottomLeftCorner<3, 3>() = mS;
  I.template bottomRightCorner<3, 3>() = inertiaAboutOrigin();
  return I;
}

using Inertia = InertiaTpl<double>;
extern template class InertiaTpl<double>;

}  // namespace coopdyn
