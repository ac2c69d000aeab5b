// Spatial force vector (wrench, momentum). Ordered [linear; angular] = [f; n]: the force and the
// moment about the frame's origin. A contact wrench is the one the robot exerts on the object.
#pragma once

#include "coopdyn/spatial/motion.hpp"

namespace coopdyn {

template <typename Scalar>
class ForceTpl {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;

  ForceTpl() : linear_(Vector3::Zero()), angular_(Vector3::Zero()) {}
  /// From its halves, any 3-vector expressions (evaluated straight into the halves).
  template <typename Linear, typename Angular>
  ForceTpl(const Eigen::MatrixBase<Linear>& force, const Eigen::MatrixBase<Angular>& moment)
      : linear_(force), angular_(moment) {}
  static ForceTpl Zero() { return ForceTpl(); }
  /// From a 6-vector [f; n]; for I/O boundaries only.
  static ForceTpl FromVector(const Vector6& v) { return ForceTpl(v.template head<3>(), v.template tail<3>()); }

  const Vector3& linear() const { return linear_; }
  const Vector3& angular() const { return angular_; }
  Vector3& linear() { return linear_; }
  Vector3& angular() { return angular_; }
  Vector6 toVector() const {
    Vector6 v;
    v << linear_, angular_;
    return v;
  }

  ForceTpl operator+(const ForceTpl& other) const { return {linear_ + other.linear_, angular_ + other.angular_}; }
  ForceTpl operator-(const ForceTpl& other) const { return {linear_ - other.linear_, angular_ - other.angular_}; }
  ForceTpl operator-() const { return {-linear_, -angular_}; }
  ForceTpl operator*(Scalar s) const { return {linear_ * s, angular_ * s}; }
  ForceTpl& operator+=(const ForceTpl& other) {
    linear_ += other.linear_;
    angular_ += other.angular_;
    return *this;
  }
  ForceTpl& operator-=(const ForceTpl& other) {
    linear_ -= other.linear_;
    angular_ -= other.angular_;
    return *this;
  }

  /// Power (or virtual work rate) of this force on a motion: fᵀv + nᵀω.
  Scalar dot(const MotionTpl<Scalar>& m) const { return linear_.dot(m.linear()) + angular_.dot(m.angular()); }

  bool isApprox(const ForceTpl& other, Scalar precision) const {
    return toVector().isApprox(other.toVector(), precision);
  }

 private:
  Vector3 linear_;
  Vector3 angular_;
};

/// Force cross product v ×* f (Featherstone's crf): [ω×f; ω×n + v×f].
template <typename Scalar>
ForceTpl<Scalar> crossForce(const MotionTpl<Scalar>& v, const ForceTpl<Scalar>& f) {
  return {v.angular().cross(f.linear()), v.angular().cross(f.angular()) + v.linear().cross(f.linear())};
}

using Force = ForceTpl<double>;
extern template class ForceTpl<double>;

}  // namespace coopdyn
