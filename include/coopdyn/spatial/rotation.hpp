// Orientation helpers: elementary rotations, roll-pitch-yaw, quaternions, axis-angle and the
// rotation error used by inverse kinematics and closure checks; the exponential and logarithm
// of SO(3) (rotationFromVector, rotationVector).
// Roll-pitch-yaw (r, p, y) means R = Rz(y) Ry(p) Rx(r) (rotations about the fixed x, y, z axes,
// in that order). Quaternions are written [w, x, y, z] in files and docs.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "coopdyn/common/eigen_abi.hpp"

namespace coopdyn {

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotationX(Scalar angle) {
  return Eigen::AngleAxis<Scalar>(angle, Eigen::Matrix<Scalar, 3, 1>::UnitX()).toRotationMatrix();
}
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotationY(Scalar angle) {
  return Eigen::AngleAxis<Scalar>(angle, Eigen::Matrix<Scalar, 3, 1>::UnitY()).toRotationMatrix();
}
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotationZ(Scalar angle) {
  return Eigen::AngleAxis<Scalar>(angle, Eigen::Matrix<Scalar, 3, 1>::UnitZ()).toRotationMatrix();
}

/// R = Rz(yaw) Ry(pitch) Rx(roll).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotationFromRollPitchYaw(const Eigen::Matrix<Scalar, 3, 1>& rpy) {
  return rotationZ(rpy.z()) * rotationY(rpy.y()) * rotationX(rpy.x());
}

/// Inverse of rotationFromRollPitchYaw, with pitch in [-π/2, π/2].
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> rollPitchYawFromRotation(const Eigen::Matrix<Scalar, 3, 3>& R) {
  using std::atan2;
  using std::sqrt;
  const Scalar pitch = atan2(-R(2, 0), sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0)));
  const Scalar roll = atan2(R(2, 1), R(2, 2));
  const Scalar yaw = atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

/// Rotation vector (axis × angle, angle in [0, π]) of R: the matrix logarithm. With
/// w = vee(R − Rᵀ) / 2 = sin θ · axis and cos θ = (tr R − 1) / 2, it is w θ / sin θ below θ = π/2:
/// w (1 + sin²θ / 6) for sin θ < 1e-4, where the series of θ / sin θ is exact to rounding (the
/// next term, 3 sin⁴θ / 40, is below 1e-17), else with θ = atan2(sin θ, cos θ). From π/2 on, where
/// w loses its accuracy, through Eigen's quaternion.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> rotationVector(const Eigen::Matrix<Scalar, 3, 3>& R) {
  using std::atan2;
  using std::sqrt;
  const Scalar cos_angle = (R.trace() - Scalar(1)) / Scalar(2);
  if (cos_angle > Scalar(0)) {
    const Eigen::Matrix<Scalar, 3, 1> w =
        Scalar(0.5) * Eigen::Matrix<Scalar, 3, 1>(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
    const Scalar sin_squared = w.squaredNorm();
    if (sin_squared < Scalar(1e-8)) return w * (Scalar(1) + sin_squared / Scalar(6));
    const Scalar sin_angle = sqrt(sin_squared);
    return w * (atan2(sin_angle, cos_angle) / sin_angle);
  }
  const Eigen::AngleAxis<Scalar> aa(R);
  return aa.axis() * aa.angle();
}

/// Rotation about a unit axis by an angle (Rodrigues), cheap for the joint transforms.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotationAboutAxis(const Eigen::Matrix<Scalar, 3, 1>& axis, Scalar sin_angle,
                                              Scalar cos_angle) {
  const Scalar one_minus_cos = Scalar(1) - cos_angle;
  const Scalar x = axis.x(), y = axis.y(), z = axis.z();
  Eigen::Matrix<Scalar, 3, 3> R;
  R << cos_angle + x * x * one_minus_cos, x * y * one_minus_cos - z * sin_angle, x * z * one_minus_cos + y * sin_angle,
      y * x * one_minus_cos + z * sin_angle, cos_angle + y * y * one_minus_cos, y * z * one_minus_cos - x * sin_angle,
      z * x * one_minus_cos - y * sin_angle, z * y * one_minus_cos + x * sin_angle, cos_angle + z * z * one_minus_cos;
  return R;
}

/// Rotation of a rotation vector θ (axis × angle): the exponential map exp(S(θ)), the inverse of
/// rotationVector (Rodrigues: R = 1 + sin θ S(a) + (1 − cos θ) S(a)², a = θ / |θ|).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotationFromVector(const Eigen::Matrix<Scalar, 3, 1>& theta) {
  using std::cos;
  using std::sin;
  const Scalar angle = theta.norm();
  if (!(angle > Scalar(0))) return Eigen::Matrix<Scalar, 3, 3>::Identity();
  return rotationAboutAxis<Scalar>(theta / angle, sin(angle), cos(angle));
}

/// Orientation error e with R_desired ≈ exp(S(e)) R_actual, expressed in the common frame.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> orientationError(const Eigen::Matrix<Scalar, 3, 3>& R_desired,
                                             const Eigen::Matrix<Scalar, 3, 3>& R_actual) {
  return rotationVector<Scalar>(R_desired * R_actual.transpose());
}


}  // namespace coopdyn
