// Rigid transform X_AB: the pose of frame B in frame A, as rotation R_AB and the position p_AB
// of B's origin in A. act() maps a quantity expressed in B (about B's origin) to A;
// actInverse() maps from A to B.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "coopdyn/spatial/articulated_inertia.hpp"
#include "coopdyn/spatial/inertia.hpp"

namespace coopdyn {

template <typename Scalar>
class TransformTpl {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

  TransformTpl() : rotation_(Matrix3::Identity()), translation_(Vector3::Zero()) {}
  TransformTpl(const Matrix3& rotation, const Vector3& translation)
      : rotation_(rotation), translation_(translation) {}
  static TransformTpl Identity() { return TransformTpl(); }
  static TransformTpl Translation(const Vector3& p) { return TransformTpl(Matrix3::Identity(), p); }
  static TransformTpl Rotation(const Matrix3& R) { return TransformTpl(R, Vector3::Zero()); }

  const Matrix3& rotation() const { return rotation_; }
  const Vector3& translation() const { return translation_; }
  Matrix3& rotation() { return rotation_; }
  Vector3& translation() { return translation_; }

  /// X_AC = X_AB * X_BC.
  TransformTpl operator*(const TransformTpl& X_BC) const {
    return {rotation_ * X_BC.rotation_, translation_ + rotation_ * X_BC.translation_};
  }
  /// X_BA from X_AB.
  TransformTpl inverse() const {
    return {rotation_.transpose(), -(rotation_.transpose() * translation_)};
  }

  /// p_A = R_AB p_B + p_AB.
  Vector3 transformPoint(const Vector3& p_B) const { return rotation_ * p_B + translation_; }
  Vector3 inverseTransformPoint(const Vector3& p_A) const { return rotation_.transpose() * (p_A - translation_); }

  /// Motion: ω_A = R ω_B, v_A = R v_B + p × ω_A.
  MotionTpl<Scalar> act(const MotionTpl<Scalar>& m_B) const {
    const Vector3 angular = rotation_ * m_B.angular();
    return {rotation_ * m_B.linear() + translation_.cross(angular), angular};
  }
  /// Motion: ω_B = Rᵀ ω_A, v_B = Rᵀ (v_A − p × ω_A).
  MotionTpl<Scalar> actInverse(const MotionTpl<Scalar>& m_A) const {
    return {rotation_.transpose() * (m_A.linear() - translation_.cross(m_A.angular())),
            rotation_.transpose() * m_A.angular()};
  }
  /// Force: f_A = R f_B, n_A = R n_B + p × f_A.
  ForceTpl<Scalar> act(const ForceTpl<Scalar>& f_B) const {
    const Vector3 linear = rotation_ * f_B.linear();
    return {linear, rotation_ * f_B.angular() + translation_.cross(linear)};
  }
  /// Force: f_B = Rᵀ f_A, n_B = Rᵀ (n_A − p × f_A).
  ForceTpl<Scalar> actInverse(const ForceTpl<Scalar>& f_A) const {
    return {rotation_.transpose() * f_A.linear(),
            rotation_.transpose() * (f_A.angular() - translation_.cross(f_A.linear()))};
  }
  /// Inertia: m unchanged, h_A = R h + m p,
  /// I_o,A = R I_o Rᵀ + 2 (R h · p) 1 − (R h pᵀ + p (R h)ᵀ) + m (|p|² 1 − p pᵀ)
  ///       = R I_o Rᵀ + ((h_A + R h) · p) 1 − h_A pᵀ − p (R h)ᵀ   (symmetric: one triangle computed).
  InertiaTpl<Scalar> act(const InertiaTpl<Scalar>& I_B) const {
    const Matrix3& R = rotation_;
    const Vector3& p = translation_;
    const Vector3 Rh = R * I_B.lever();
    const Vector3 h_A = Rh + I_B.mass() * p;
    const Matrix3 RI = R * I_B.inertiaAboutOrigin();
    const Scalar diagonal = (h_A + Rh).dot(p);
    Matrix3 I_A;
    for (int j = 0; j < 3; ++j) {
      for (int i = j; i < 3; ++i) {
        I_A(i, j) = RI.row(i).dot(R.row(j)) - h_A[i] * p[j] - p[i] * Rh[j];
      }
      I_A(j, j) += diagonal;
    }
    I_A(0, 1) = I_A(1, 0);
    I_A(0, 2) = I_A(2, 0);
    I_A(1, 2) = I_A(2, 1);
    return InertiaTpl<Scalar>::FromMoments(I_B.mass(), h_A, I_A);
  }
  InertiaTpl<Scalar> actInverse(const InertiaTpl<Scalar>& I_A) const { return inverse().act(I_A); }

  /// An articulated-body inertia I_B in A: X* I_B X*ᵀ with X* = forceMatrix(). In 3 × 3 blocks,
  /// with A', B', C' the blocks of I_B turned by R and S = S(p):
  /// [[A', B' − A' S], [·, C' + S B' + (S B')ᵀ − S A' S]] — about 40 % of the dense cost.
  ArticulatedInertiaTpl<Scalar> act(const ArticulatedInertiaTpl<Scalar>& I_B) const;

  /// 6×6 matrix of act() on motions [v; ω]: [[R, S(p) R], [0, R]]. Its inverse transpose acts on forces.
  Matrix6 motionMatrix() const;
  /// 6×6 matrix of act() on forces [f; n]: [[R, 0], [S(p) R, R]].
  Matrix6 forceMatrix() const;
  /// Homogeneous 4×4 matrix.
  Matrix4 homogeneous() const {
    Matrix4 T = Matrix4::Identity();
    T.template topLeftCorner<3, 3>() = rotation_;
    T.template topRightCorner<3, 1>() = translation_;
    return T;
  }

  bool isApprox(const TransformTpl& other, Scalar precision) const {
    return rotation_.isApprox(other.rotation_, precision) &&
           (translation_ - other.translation_).norm() <= precision * (Scalar(1) + translation_.norm());
  }

 private:
  Matrix3 rotation_;
  Vector3 translation_;
};

template <typename Scalar>
typename TransformTpl<Scalar>::Matrix6 TransformTpl<Scalar>::motionMatrix() const {
  Matrix6 X = Matrix6::Zero();
  X.template topLeftCorner<3, 3>() = rotation_;
  X.template topRightCorner<3, 3>() = skew(translation_) * rotation_;
  X.template bottomRightCorner<3, 3>() = rotation_;
  return X;
}

template <typename Scalar>
ArticulatedInertiaTpl<Scalar> TransformTpl<Scalar>::act(const ArticulatedInertiaTpl<Scalar>& I_B) const {
  const Matrix3& R = rotation_;
  const Matrix3 A = R * I_B.linearBlock() * R.transpose();
  const Matrix3 B = R * I_B.couplingBlock() * R.transpose();
  const Matrix3 C = R * I_B.angularBlock() * R.transpose();
  const Matrix3 S = skew(translation_);
  const Matrix3 AS = A * S;
  const Matrix3 SB = S * B;
  return ArticulatedInertiaTpl<Scalar>::FromBlocks(A, B - AS, C + SB + SB.transpose() - S * AS);
}

template <typename Scalar>
typename TransformTpl<Scalar>::Matrix6 TransformTpl<Scalar>::forceMatrix() const {
  Matrix6 X = Matrix6::Zero();
  X.template topLeftCorner<3, 3>() = rotation_;
  X.template bottomLeftCorner<3, 3>() = skew(translation_) * rotation_;
  X.template bottomRightCorner<3, 3>() = rotation_;
  return X;
}

using Transform = TransformTpl<double>;
extern template class TransformTpl<double>;

}  // namespace coopdyn
