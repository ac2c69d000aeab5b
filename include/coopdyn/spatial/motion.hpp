// Spatial motion vector (twist, spatial acceleration, joint motion subspace column).
// Ordered [linear; angular] as in the papers' F = [f; n]: v = [v_o; ω], where v_o is the
// velocity of the point at the frame's origin (Featherstone's spatial velocity).
#pragma once

#include <Eigen/Core>

#include "coopdyn/common/eigen_abi.hpp"

namespace coopdyn {

template <typename Scalar>
class MotionTpl {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;

  MotionTpl() : linear_(Vector3::Zero()), angular_(Vector3::Zero()) {}
  /// From its halves, any 3-vector expressions (evaluated straight into the halves).
  template <typename Linear, typename Angular>
  MotionTpl(const Eigen::MatrixBase<Linear>& linear, const Eigen::MatrixBase<Angular>& angular)
      : linear_(linear), angular_(angular) {}
  static MotionTpl Zero() { return MotionTpl(); }
  /// From a 6-vector [linear; angular]; for I/O boundaries only.
  static MotionTpl FromVector(const Vector6& v) { return MotionTpl(v.template head<3>(), v.template tail<3>()); }

  const Vector3& linear() const { return linear_; }
  const Vector3& angular() const { return angular_; }
  Vector3& linear() { return linear_; }
  Vector3& angular() { return angular_; }
  Vector6 toVector() const {
    Vector6 v;
    v << linear_, angular_;
    return v;
  }

  MotionTpl operator+(const MotionTpl& other) const { return {linear_ + other.linear_, angular_ + other.angular_}; }
  MotionTpl operator-(const MotionTpl& other) const { return {linear_ - other.linear_, angular_ - other.angular_}; }
  MotionTpl operator-() const { return {-linear_, -angular_}; }
  MotionTpl operator*(Scalar s) const { return {linear_ * s, angular_ * s}; }
  MotionTpl& operator+=(const MotionTpl& other) {
    linear_ += other.linear_;
    angular_ += other.angular_;
    return *this;
  }
  MotionTpl& operator-=(const MotionTpl& other) {
    linear_ -= other.linear_;
    angular_ -= other.angular_;
    return *this;
  }

  /// Velocity of the body point at p (in this vector's frame): v_o + ω × p.
  Vector3 pointVelocity(const Vector3& p) const { return linear_ + angular_.cross(p); }
  /// Classical acceleration of the body point at p, this being the body's spatial acceleration
  /// and v its velocity (all in one frame): a_o + α × p + ω × (v_o + ω × p).
  Vector3 pointAcceleration(const MotionTpl& v, const Vector3& p) const {
    return linear_ + angular_.cross(p) + v.angular_.cross(v.pointVelocity(p));
  }

  /// Motion cross product v × m (Featherstone's crm): [ω×m_v + v×m_ω; ω×m_ω].
  MotionTpl cross(const MotionTpl& m) const {
    return {angular_.cross(m.linear_) + linear_.cross(m.angular_), angular_.cross(m.angular_)};
  }

  bool isApprox(const MotionTpl& other, Scalar precision) const {
    return toVector().isApprox(other.toVector(), precision);
  }

 private:
  Vector3 linear_;
  Vector3 angular_;
};

template <typename Scalar>
MotionTpl<Scalar> operator*(Scalar s, const MotionTpl<Scalar>& m) {
  return m * s;
}

using Motion = MotionTpl<double>;
extern template class MotionTpl<double>;

}  // namespace coopdyn
