// Articulated-body inertia (Featherstone, Rigid Body Dynamics Algorithms, §7.2): the symmetric
// positive semi-definite operator from a body's spatial acceleration to the force it takes, once
// the joints beyond it are free to move. Unlike a rigid body's inertia it has no 10-parameter form,
// so it is kept as the 21 independent entries of its 6 × 6 matrix [[A, B], [Bᵀ, C]] on [linear;
// angular] coordinates: A and C symmetric (6 entries each), B general (9). The articulated-body
// algorithm only adds these, downdates them by rank one and multiplies them by motions; doing that
// on 21 entries instead of 36 is most of its saving.
#pragma once

#include <Eigen/Core>

#include "coopdyn/spatial/inertia.hpp"

namespace coopdyn {

template <typename Scalar>
class ArticulatedInertiaTpl {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

  /// Zero.
  ArticulatedInertiaTpl() : linear_(), coupling_(Matrix3::Zero()), angular_() {}
  /// A rigid body's inertia [[m 1, −S(h)], [S(h), I_o]] as an articulated one (a body alone).
  explicit ArticulatedInertiaTpl(const InertiaTpl<Scalar>& I)
      : linear_(I.mass()), coupling_(-skew(I.lever())), angular_(I.inertiaAboutOrigin()) {}

  /// From its blocks A (symmetric: the lower triangle is read), B and C (symmetric, likewise).
  static ArticulatedInertiaTpl FromBlocks(const Matrix3& A, const Matrix3& B, const Matrix3& C) {
    ArticulatedInertiaTpl I;
    I.linear_ = Symmetric3(A);
    I.coupling_ = B;
    I.angular_ = Symmetric3(C);
    return I;
  }

  Matrix3 linearBlock() const { return linear_.matrix(); }
  const Matrix3& couplingBlock() const { return coupling_; }
  Matrix3 angularBlock() const { return angular_.matrix(); }

  /// The force I a for the motion a: [A v + B ω; Bᵀ v + C ω].
  ForceTpl<Scalar> operator*(const MotionTpl<Scalar>& a) const {
    return {linear_ * a.linear() + coupling_ * a.angular(),
            coupling_.transpose() * a.linear() + angular_ * a.angular()};
  }

  ArticulatedInertiaTpl& operator+=(const ArticulatedInertiaTpl& other) {
    linear_ += other.linear_;
    coupling_ += other.coupling_;
    angular_ += other.angular_;
    return *this;
  }

  /// I −= U Uᵀ / D, given U (a force: I times a joint's motion subspace) and 1 / D (eq. 7.40's Ia).
  void subtractOuterProduct(const ForceTpl<Scalar>& U, Scalar inverse_D) {
    const Vector3 w_linear = U.linear() * inverse_D;
    linear_.subtractOuterProduct(w_linear, U.linear());
    coupling_.noalias() -= w_linear * U.angular().transpose();
    angular_.subtractOuterProduct(U.angular() * inverse_D, U.angular());
  }

  Matrix6 matrix() const {
    Matrix6 I;
    I << linear_.matrix(), coupling_, coupling_.transpose(), angular_.matrix();
    return I;
  }

 private:
  /// A symmetric 3 × 3 matrix by its lower triangle.
  class Symmetric3 {
   public:
    Symmetric3() : xx_(0), yx_(0), zx_(0), yy_(0), zy_(0), zz_(0) {}
    /// s 1.
    explicit Symmetric3(Scalar s) : xx_(s), yx_(0), zx_(0), yy_(s), zy_(0), zz_(s) {}
    /// The lower triangle of m (which must be symmetric).
    explicit Symmetric3(const Matrix3& m)
        : xx_(m(0, 0)), yx_(m(1, 0)), zx_(m(2, 0)), yy_(m(1, 1)), zy_(m(2, 1)), zz_(m(2, 2)) {}

    Vector3 operator*(const Vector3& x) const {
      return {xx_ * x.x() + yx_ * x.y() + zx_ * x.z(), yx_ * x.x() + yy_ * x.y() + zy_ * x.z(),
              zx_ * x.x() + zy_ * x.y() + zz_ * x.z()};
    }
    Symmetric3& operator+=(const Symmetric3& o) {
      xx_ += o.xx_, yx_ += o.yx_, zx_ += o.zx_, yy_ += o.yy_, zy_ += o.zy_, zz_ += o.zz_;
      return *this;
    }
    /// this −= w uᵀ, where w uᵀ is symmetric (w parallel to u).
    void subtractOuterProduct(const Vector3& w, const Vector3& u) {
      xx_ -= w.x() * u.x(), yx_ -= w.y() * u.x(), zx_ -= w.z() * u.x();
      yy_ -= w.y() * u.y(), zy_ -= w.z() * u.y(), zz_ -= w.z() * u.z();
    }
    Matrix3 matrix() const {
      Matrix3 m;
      m << xx_, yx_, zx_, yx_, yy_, zy_, zx_, zy_, zz_;
      return m;
    }

   private:
    Scalar xx_, yx_, zx_, yy_, zy_, zz_;
  };

  Symmetric3 linear_;  ///< A: the block acting on the linear velocity, giving force
  Matrix3 coupling_;   ///< B: the block acting on the angular velocity, giving force
  Symmetric3 angular_; ///< C: the block acting on the angular velocity, giving moment
};

using ArticulatedInertia = ArticulatedInertiaTpl<double>;
extern template class ArticulatedInertiaTpl<double>;

}  // namespace coopdyn
