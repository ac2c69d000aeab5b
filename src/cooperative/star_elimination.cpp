#include "coopdyn/cooperative/star_elimination.hpp"

#include "common/small_dense.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"
#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn {

namespace {

// W_i⁻ᵀ x and W_i⁻¹ y for a rigid grasp in space, W_i = [[R, 0], [S(r) R, R]] (R = R_WG, r = r_CG):
// W_i⁻ᵀ = [[1, S(r)], [0, 1]] blockdiag(R, R) and W_i⁻¹ = blockdiag(Rᵀ, Rᵀ) [[1, 0], [−S(r), 1]].
Eigen::Matrix<double, 6, 1> rigidGraspInverseTransposeTimes(const CooperativeData& data, int i,
                                                            const Eigen::Matrix<double, 6, 1>& x) {
  const auto k = static_cast<std::size_t>(i);
  const Eigen::Matrix3d& R = data.X_WG[k].rotation();
  const Eigen::Vector3d R_bottom = R * x.tail<3>();
  Eigen::Matrix<double, 6, 1> out;
  out << R * x.head<3>() + data.r_CG[k].cross(R_bottom), R_bottom;
  return out;
}

Eigen::Matrix<double, 6, 1> rigidGraspInverseTimes(const CooperativeData& data, int i,
                                                   const Eigen::Matrix<double, 6, 1>& y) {
  const auto k = static_cast<std::size_t>(i);
  const Eigen::Matrix3d& R = data.X_WG[k].rotation();
  Eigen::Matrix<double, 6, 1> out;
  out << R.transpose() * y.head<3>(), R.transpose() * (y.tail<3>() - data.r_CG[k].cross(y.head<3>()));
  return out;
}

}  // namespace

StarElimination::StarElimination(const CooperativeModel& model, double pivot_tolerance)
    : object_dof_(model.objectDof()), pivot_tolerance_(pivot_tolerance) {
  for (int i = 0; i < model.numRobots(); ++i) {
    const int n = model.robot(i).model.nv(), k = model.contactDimension(i), d = model.objectDof();
    Robot robot;
    const bool rigid_in_space = d == 6 && k == 6;
    robot.route = rigid_in_space && n == 6   ? Route::kSquareRigidArm
                  : rigid_in_space && n == 7 ? Route::kSevenJointRigidArm
                                             : Route::kGeneral;
    robot.L = Eigen::MatrixXd::Zero(n, n);
    robot.X = Eigen::MatrixXd::Zero(n, k);
    robot.S = SmallMatrix::Zero(k, k);
    robot.Z = SmallMatrix::Zero(k, d);
    robot.z = SmallVector::Zero(k);
    robot.y = Eigen::VectorXd::Zero(n);
    robot.P.setZero();
    robot.u.setZero();
    robot.Q.setZero();
    robots_.push_back(std::move(robot));
  }
}

bool StarElimination::madeFor(const CooperativeModel& model) const {
  if (static_cast<int>(robots_.size()) != model.numRobots() || object_dof_ != model.objectDof()) return false;
  for (int i = 0; i < model.numRobots(); ++i) {
    const Robot& robot = robots_[static_cast<std::size_t>(i)];
    if (robot.y.size() != model.robot(i).model.nv() || robot.S.rows() != model.contactDimension(i)) return false;
  }
  return true;
}

// A state can be finite and still too large to evaluate (an angle of 1e300 rad, a velocity whose
// square overflows): are robot i's blocks finite?
bool StarElimination::termsFinite(const CooperativeModel& model, const CooperativeData& data, const Eigen::MatrixXd& Q,
                                  const Eigen::VectorXd& r, const Eigen::VectorXd* b, int i) {
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
  const int kc = model.contactDimension(i), c = model.contactOffset(i);
  return Q.block(offset, offset, n, n).allFinite() && r.segment(offset, n).allFinite() &&
         data.A.block(c, offset, kc, n).allFinite() && data.W.middleCols(c, kc).allFinite() &&
         (!b || b->segment(c, kc).allFinite());
}

// Any sizes: Q_i = L Lᵀ, X = L⁻¹ A_iᵀ, G_i = Xᵀ X = S Sᵀ, y = L⁻¹ r_i, z = S⁻¹ (Xᵀ y + b_i),
// Z = S⁻¹ W_iᵀ; the robot adds Zᵀ Z and Zᵀ z.
StarElimination::Failure StarElimination::eliminateGeneral(const CooperativeModel& model, const CooperativeData& data,
                                       const Eigen::MatrixXd& Q, const Eigen::VectorXd& r, const Eigen::VectorXd* b,
                                       int i, ObjectMatrix& system, ObjectVector& rhs) {
  Robot& w = robots_[static_cast<std::size_t>(i)];
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
  const int kc = model.contactDimension(i), c = model.contactOffset(i);
  w.L = Q.block(offset, offset, n, n);
  if (!detail::choleskyInPlace(w.L, pivot_tolerance_)) return Failure::kMetricNotPositiveDefinite;
  w.X = data.A.block(c, offset, kc, n).transpose();
  detail::solveLowerInPlace(w.L, w.X);
  w.S.noalias() = w.X.transpose().lazyProduct(w.X);
  if (!detail::choleskyInPlace(w.S, pivot_tolerance_)) return Failure::kContactDegenerate;
  w.y = r.segment(offset, n);
  detail::solveLowerInPlace(w.L, w.y);
  w.z.noalias() = w.X.transpose().lazyProduct(w.y);
  if (b) w.z += b->segment(c, kc);
  detail::solveLowerInPlace(w.S, w.z);
  w.Z = data.W.middleCols(c, kc).transpose();
  detail::solveLowerInPlace(w.S, w.Z);
  system.noalias() += w.Z.transpose().lazyProduct(w.Z);
  rhs.noalias() += w.Z.transpose().lazyProduct(w.z);
  return Failure::kNone;
}

// The same at compile-time sizes (n joints, a rigid grasp in space), where the factorizations
// and products unroll; the symmetric products fill only the lower triangles the factorizations read.
template <int n>
StarElimination::Failure StarElimination::eliminateRigidArm(const CooperativeModel& model, const CooperativeData& data,
                                        const Eigen::MatrixXd& Q, const Eigen::VectorXd& r, const Eigen::VectorXd* b,
                                        int i, ObjectMatrix& system, ObjectVector& rhs) {
  Robot& w = robots_[static_cast<std::size_t>(i)];
  const int offset = model.jointOffset(i), c = model.contactOffset(i);
  Eigen::Matrix<double, n, n> L = Q.template block<n, n>(offset, offset);
  if (!detail::choleskyInPlaceFixed<n>(L, pivot_tolerance_)) return Failure::kMetricNotPositiveDefinite;
  Eigen::Matrix<double, n, 6> X = data.A.template block<6, n>(c, offset).transpose();
  detail::solveLowerInPlaceFixed<n, 6>(L, X);
  Matrix6 S = Matrix6::Zero();
  detail::addLowerProductFixed<n, 6>(X, X, S);
  if (!detail::choleskyInPlaceFixed<6>(S, pivot_tolerance_)) return Failure::kContactDegenerate;
  Eigen::Matrix<double, n, 1> y = r.template segment<n>(offset);
  detail::solveLowerInPlaceFixed<n, 1>(L, y);
  Vector6 z = X.transpose() * y;
  if (b) z += b->template segment<6>(c);
  detail::solveLowerInPlaceFixed<6, 1>(S, z);
  Matrix6 Z = data.W.template middleCols<6>(c).transpose();
  detail::solveLowerInPlaceFixed<6, 6>(S, Z);
  detail::addLowerProductFixed<6, 6>(Z, Z, system);
  rhs.noalias() += Z.transpose() * z;
  w.L = L;
  w.X = X;
  w.S = S;
  w.y = y;
  w.z = z;
  w.Z = Z;
  return Failure::kNone;
}

// A 6-joint arm with a rigid grasp in space: A_i is square, so the closure alone gives
// s_i = A_i⁻¹ (W_iᵀ x − b_i) = P x − u with P = A_i⁻¹ W_iᵀ, u = A_i⁻¹ b_i, and
// G_i⁻¹ = A_i⁻ᵀ Q_i A_i⁻¹ gives W_i G_i⁻¹ W_iᵀ = Pᵀ Q_i P and W_i G_i⁻¹ g_i = Pᵀ (r_i + Q_i u).
// One LU factorization of A_i replaces the Cholesky factorizations of Q_i and G_i: fewer square
// roots and divisions in a chain. Since A_i⁻¹ = P W_i⁻ᵀ, u = P (W_i⁻ᵀ b_i) is a product.
StarElimination::Failure StarElimination::eliminateSquareRigidArm(const CooperativeModel& model, const CooperativeData& data,
                                              const Eigen::MatrixXd& Q, const Eigen::VectorXd& r,
                                              const Eigen::VectorXd* b, int i, ObjectMatrix& system,
                                              ObjectVector& rhs) {
  Robot& w = robots_[static_cast<std::size_t>(i)];
  const int offset = model.jointOffset(i), c = model.contactOffset(i);
  Matrix6 LU = data.A.block<6, 6>(c, offset);
  Eigen::Matrix<int, 6, 1> pivots;
  Vector6 inverse_diagonal;
  if (!detail::luInPlaceFixed<6>(LU, pivots, inverse_diagonal, kPivotTolerance)) return Failure::kContactDegenerate;
  w.P = data.W.middleCols<6>(c).transpose();
  detail::solveLuInPlaceFixed<6, 6>(LU, pivots, inverse_diagonal, w.P);
  if (b) {
    w.u.noalias() = w.P * rigidGraspInverseTransposeTimes(data, i, b->segment<6>(c));
  } else {
    w.u.setZero();
  }
  w.Q = Q.block<6, 6>(offset, offset);
  const Matrix6 QP = w.Q * w.P;
  detail::addLowerProductFixed<6, 6>(w.P, QP, system);
  w.y = r.segment<6>(offset);
  rhs.noalias() += w.P.transpose() * (w.y.head<6>() + w.Q * w.u);
  return Failure::kNone;
}

StarElimination::Outcome StarElimination::solve(const CooperativeModel& model, const CooperativeData& data,
                                                const Eigen::MatrixXd& Q, const Eigen::VectorXd& r,
                                                const Eigen::VectorXd* b, ObjectMatrix& system, ObjectVector& rhs) {
  COOPDYN_DEMAND(madeFor(model), "the star elimination was made for another cooperative model");
  Outcome outcome;
  for (int i = 0; i < model.numRobots() && outcome.ok(); ++i) {
    switch (robots_[static_cast<std::size_t>(i)].route) {
      case Route::kSquareRigidArm: outcome.failure = eliminateSquareRigidArm(model, data, Q, r, b, i, system, rhs); break;
      case Route::kSevenJointRigidArm: outcome.failure = eliminateRigidArm<7>(model, data, Q, r, b, i, system, rhs); break;
      case Route::kGeneral: outcome.failure = eliminateGeneral(model, data, Q, r, b, i, system, rhs); break;
    }
    if (!outcome.ok()) outcome.robot = i;
  }
  // (S₀ + Σ W_i G_i⁻¹ W_iᵀ) x = s₀ + Σ W_i G_i⁻¹ g_i, of which only the lower triangle is
  // certain to be formed (the factorization reads no other).
  if (outcome.ok() && !detail::solvePositiveDefiniteInPlace(system, rhs, pivot_tolerance_)) {
    outcome.failure = Failure::kObjectSystemSingular;
  }
  // Terms that are not finite make a factorization fail or its solution non-finite: only then are
  // they looked for, so that the failure is named for what it is.
  if (!outcome.ok() || !rhs.allFinite()) {
    for (int i = 0; i < model.numRobots(); ++i) {
      if (!termsFinite(model, data, Q, r, b, i)) return {Failure::kTermsNotFinite, i};
    }
  }
  return outcome;
}

// F_i = G_i⁻¹ (g_i − W_iᵀ x) = S⁻ᵀ (z − Z x),  s_i = Q_i⁻¹ (r_i − A_iᵀ F_i) = L⁻ᵀ (y − X F_i).
void StarElimination::recoverGeneral(const CooperativeModel& model, const ObjectVector& x, int i, Eigen::VectorXd& F,
                                     Eigen::VectorXd* s) const {
  const Robot& w = robots_[static_cast<std::size_t>(i)];
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
  auto F_i = F.segment(model.contactOffset(i), model.contactDimension(i));
  F_i = w.z;
  F_i.noalias() -= w.Z.lazyProduct(x);
  detail::solveLowerTransposeInPlace(w.S, F_i);
  if (!s) return;
  auto s_i = s->segment(offset, n);
  s_i = w.y;
  s_i.noalias() -= w.X.lazyProduct(F_i);
  detail::solveLowerTransposeInPlace(w.L, s_i);
}

template <int n>
void StarElimination::recoverRigidArm(const CooperativeModel& model, const ObjectVector& x, int i, Eigen::VectorXd& F,
                                      Eigen::VectorXd* s) const {
  const Robot& w = robots_[static_cast<std::size_t>(i)];
  const Matrix6 S = w.S;
  const Matrix6 Z = w.Z;
  Vector6 F_i = w.z;
  F_i.noalias() -= Z * x.template head<6>();
  detail::solveLowerTransposeInPlaceFixed<6, 1>(S, F_i);
  F.template segment<6>(model.contactOffset(i)) = F_i;
  if (!s) return;
  const Eigen::Matrix<double, n, n> L = w.L;
  const Eigen::Matrix<double, n, 6> X = w.X;
  Eigen::Matrix<double, n, 1> s_i = w.y.template head<n>() - X * F_i;
  detail::solveLowerTransposeInPlaceFixed<n, 1>(L, s_i);
  s->template segment<n>(model.jointOffset(i)) = s_i;
}

// s_i = P x − u, F_i = A_i⁻ᵀ (r_i − Q_i s_i) with A_i⁻ᵀ = W_i⁻¹ Pᵀ.
void StarElimination::recoverSquareRigidArm(const CooperativeModel& model, const CooperativeData& data,
                                            const ObjectVector& x, int i, Eigen::VectorXd& F,
                                            Eigen::VectorXd* s) const {
  const Robot& w = robots_[static_cast<std::size_t>(i)];
  const Vector6 s_i = w.P * x.head<6>() - w.u;
  Vector6 joint_force = w.y.head<6>();
  joint_force.noalias() -= w.Q * s_i;
  if (s) s->segment<6>(model.jointOffset(i)) = s_i;
  F.segment<6>(model.contactOffset(i)) = rigidGraspInverseTimes(data, i, w.P.transpose() * joint_force);
}

void StarElimination::recover(const CooperativeModel& model, const CooperativeData& data, const ObjectVector& x,
                              Eigen::VectorXd& F, Eigen::VectorXd* s) const {
  for (int i = 0; i < model.numRobots(); ++i) {
    switch (robots_[static_cast<std::size_t>(i)].route) {
      case Route::kSquareRigidArm: recoverSquareRigidArm(model, data, x, i, F, s); break;
      case Route::kSevenJointRigidArm: recoverRigidArm<7>(model, x, i, F, s); break;
      case Route::kGeneral: recoverGeneral(model, x, i, F, s); break;
    }
  }
}

}  // namespace coopdyn
