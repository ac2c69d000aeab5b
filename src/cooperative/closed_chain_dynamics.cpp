#include "coopdyn/cooperative/closed_chain_dynamics.hpp"

#include <Eigen/LU>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "grasp_kinematics.hpp"
#include "common/small_dense.hpp"

namespace coopdyn {

namespace {

using ObjectMatrix = CooperativeModel::ObjectMatrix;
using ObjectVector = CooperativeModel::ObjectVector;

// γ + 2α ė + β² e: the closure bias of the stabilized constraint A q̈ − Wᵀ V̇ = −(γ + 2α ė + β² e),
// as an expression (evaluated where it is assigned, no temporary).
auto stabilizedClosureBias(const CooperativeData& data, const ConstraintStabilization& s) {
  return data.gamma + (2 * s.alpha) * data.constraint_velocity + (s.beta * s.beta) * data.constraint_position;
}

}  // namespace

Eigen::VectorXd constraintAccelerationTarget(const CooperativeData& data, const ConstraintStabilization& s) {
  return -stabilizedClosureBias(data, s);
}

void updateClosedChainTerms(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state) {
  COOPDYN_DEMAND(state.q.size() == model.nv() && state.v.size() == model.nv(),
                 expectedGot("joint state of the cooperative system (size)", model.nv(), state.q.size()));
  for (int i = 0; i < model.numRobots(); ++i) {
    const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
    computeAllTerms(model.robot(i).model, data.robot[static_cast<std::size_t>(i)], state.q.segment(offset, n),
                    state.v.segment(offset, n));
  }
  detail::graspKinematicsFromRobotData(model, data, state, true);
  // Copied once the stores of computeAllTerms have long retired (packed loads of them would stall).
  for (int i = 0; i < model.numRobots(); ++i) {
    const RobotData& rd = data.robot[static_cast<std::size_t>(i)];
    const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
    data.M.block(offset, offset, n, n) = rd.M;
    data.h.segment(offset, n) = rd.tau;
  }
  // Object at C in world axes: M_o = blockdiag(m 1, R I_C Rᵀ), h_o = [−m g; ω × I ω].
  const auto& object = model.object();
  const Eigen::Matrix3d& R = state.X_WO.rotation();
  const Eigen::Matrix3d I_W = R * object.inertia_C * R.transpose();
  const Eigen::Vector3d& omega = state.V_WC.angular();
  data.M_o.setZero();
  data.M_o.topLeftCorner<3, 3>().diagonal().setConstant(object.mass);
  data.M_o.bottomRightCorner<3, 3>() = I_W;
  data.h_o << -object.mass * model.gravity(), omega.cross(I_W * omega);
}

void closedChainForwardDynamics(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                                const Eigen::VectorXd& tau, const ConstraintStabilization& stabilization) {
  updateClosedChainTerms(model, data, state);
  solveClosedChainForwardDynamics(model, data, tau, stabilization);
}

namespace {

[[noreturn]] void throwNotPositiveDefinite(const CooperativeModel& model, int i) {
  throw NumericalError("robot '" + model.robot(i).name + "': its mass matrix is not positive definite");
}

[[noreturn]] void throwObjectSystemSingular() {
  throw NumericalError("the object's effective inertia M_o + Σ W_i Λ_i W_iᵀ is not positive definite (an object "
                       "without mass or inertia in a direction no grasp constrains)");
}

[[noreturn]] void throwContactUnreachable(const CooperativeModel& model, int i) {
  throw NumericalError("robot '" + model.robot(i).name +
                       "' cannot move its end-effector in every direction its grasp constrains (singular "
                       "configuration or too few joints); the closed chain's dynamics are not defined there");
}

// Robot i's part of the star solve (any sizes). With M_i = L Lᵀ and X = L⁻¹ A_iᵀ:
// Λ_i⁻¹ = A_i M_i⁻¹ A_iᵀ = Xᵀ X = S Sᵀ, and the free contact acceleration
// ā_i = A_i M_i⁻¹ (τ_i − h_i) + b_i = Xᵀ y + b_i with y = L⁻¹ (τ_i − h_i) and b_i the robot's
// part of data.contact_bias (γ + 2α ė + β² e).
// With Z = S⁻¹ W_iᵀ and z = S⁻¹ ā_i, robot i adds W_i Λ_i W_iᵀ = Zᵀ Z and W_i Λ_i ā_i = Zᵀ z to the
// object system.
void eliminateRobot(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                    int i, ObjectMatrix& system, ObjectVector& rhs) {
  const auto k = static_cast<std::size_t>(i);
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
  const int kc = model.contactDimension(i), c = model.contactOffset(i);
  Eigen::MatrixXd& L = data.mass_factor[k];
  Eigen::MatrixXd& X = data.Minv_At[k];
  auto& S = data.contact_factor[k];
  L = data.M.block(offset, offset, n, n);
  COOPDYN_ASSERT(L.allFinite());
  if (!detail::choleskyInPlace(L, 1e-14)) throwNotPositiveDefinite(model, i);
  X = data.A.block(c, offset, kc, n).transpose();
  detail::solveLowerInPlace(L, X);
  S.noalias() = X.transpose().lazyProduct(X);
  if (!detail::choleskyInPlace(S, 1e-14)) throwContactUnreachable(model, i);
  auto y = data.joint_scratch.segment(offset, n);
  y = tau.segment(offset, n) - data.h.segment(offset, n);
  detail::solveLowerInPlace(L, y);
  auto& z = data.Sinv_free_acceleration[k];
  z.noalias() = X.transpose().lazyProduct(y);
  z += data.contact_bias.segment(c, kc);
  detail::solveLowerInPlace(S, z);
  auto& Z = data.Sinv_Wt[k];
  Z = data.W.middleCols(c, kc).transpose();
  detail::solveLowerInPlace(S, Z);
  system.noalias() += Z.transpose().lazyProduct(Z);
  rhs.noalias() += Z.transpose().lazyProduct(z);
}

// The same at compile-time sizes (n joints, a rigid grasp in space), where the factorizations
// and products unroll; the symmetric products fill only the lower triangles the factorizations read.
template <int n>
void eliminateRigidArm(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                       int i, ObjectMatrix& system, ObjectVector& rhs) {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  const auto k = static_cast<std::size_t>(i);
  const int offset = model.jointOffset(i), c = model.contactOffset(i);
  Eigen::Matrix<double, n, n> L = data.M.template block<n, n>(offset, offset);
  COOPDYN_ASSERT(L.allFinite());
  if (!detail::choleskyInPlaceFixed<n>(L, 1e-14)) throwNotPositiveDefinite(model, i);
  Eigen::Matrix<double, n, 6> X = data.A.template block<6, n>(c, offset).transpose();
  detail::solveLowerInPlaceFixed<n, 6>(L, X);
  Matrix6 S = Matrix6::Zero();
  detail::addLowerProductFixed<n, 6>(X, X, S);
  if (!detail::choleskyInPlaceFixed<6>(S, 1e-14)) throwContactUnreachable(model, i);
  Eigen::Matrix<double, n, 1> y = tau.template segment<n>(offset) - data.h.template segment<n>(offset);
  detail::solveLowerInPlaceFixed<n, 1>(L, y);
  Vector6 z = X.transpose() * y + data.contact_bias.template segment<6>(c);
  detail::solveLowerInPlaceFixed<6, 1>(S, z);
  Matrix6 Z = data.W.template middleCols<6>(c).transpose();
  detail::solveLowerInPlaceFixed<6, 6>(S, Z);
  detail::addLowerProductFixed<6, 6>(Z, Z, system);
  rhs.noalias() += Z.transpose() * z;
  data.mass_factor[k] = L;
  data.Minv_At[k] = X;
  data.contact_factor[k] = S;
  data.joint_scratch.template segment<n>(offset) = y;
  data.Sinv_free_acceleration[k] = z;
  data.Sinv_Wt[k] = Z;
}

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

// A 6-joint arm with a rigid grasp in space, by the square route: A_i is square, so the closure
// alone gives q̈_i = A_i⁻¹ (W_iᵀ V̇ − b_i) = P V̇ − u with P = A_i⁻¹ W_iᵀ, u = A_i⁻¹ b_i, and then
// Λ_i = A_i⁻ᵀ M_i A_i⁻¹ gives W_i Λ_i W_iᵀ = Pᵀ M_i P and W_i Λ_i ā_i = Pᵀ (τ_i − h_i + M_i u)
// (docs/derivations.md). One LU factorization of A_i replaces the Cholesky factorizations of M_i
// and Λ_i⁻¹: fewer square roots and divisions in a chain. Since A_i⁻¹ = P W_i⁻ᵀ, u = P (W_i⁻ᵀ b_i)
// is a product, not a second solve.
void eliminateSquareRigidArm(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau, int i,
                             ObjectMatrix& system, ObjectVector& rhs) {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  const auto k = static_cast<std::size_t>(i);
  const int offset = model.jointOffset(i), c = model.contactOffset(i);
  Matrix6 LU = data.A.block<6, 6>(c, offset);
  Eigen::Matrix<int, 6, 1> pivots;
  Vector6 inverse_diagonal;
  COOPDYN_ASSERT(LU.allFinite());
  if (!detail::luInPlaceFixed<6>(LU, pivots, inverse_diagonal, 1e-12)) throwContactUnreachable(model, i);
  Matrix6& P = data.Ainv_Wt[k];
  P = data.W.middleCols<6>(c).transpose();
  detail::solveLuInPlaceFixed<6, 6>(LU, pivots, inverse_diagonal, P);
  Vector6& u = data.Ainv_bias[k];
  u.noalias() = P * rigidGraspInverseTransposeTimes(data, i, data.contact_bias.segment<6>(c));
  const Matrix6 M_i = data.M.block<6, 6>(offset, offset);
  const Matrix6 MP = M_i * P;
  detail::addLowerProductFixed<6, 6>(P, MP, system);
  const Vector6 free_force = tau.segment<6>(offset) - data.h.segment<6>(offset);
  data.joint_scratch.segment<6>(offset) = free_force;
  rhs.noalias() += P.transpose() * (free_force + M_i * u);
}

// Its joint accelerations and contact wrench: q̈_i = P V̇ − u, F_i = A_i⁻ᵀ (τ_i − h_i − M_i q̈_i)
// with A_i⁻ᵀ = W_i⁻¹ Pᵀ.
void recoverSquareRigidArm(const CooperativeModel& model, CooperativeData& data, const ObjectVector& dV, int i) {
  const auto k = static_cast<std::size_t>(i);
  const int offset = model.jointOffset(i), c = model.contactOffset(i);
  const Eigen::Matrix<double, 6, 1> ddq_i = data.Ainv_Wt[k] * dV.head<6>() - data.Ainv_bias[k];
  Eigen::Matrix<double, 6, 1> joint_force = data.joint_scratch.segment<6>(offset);
  joint_force.noalias() -= data.M.block<6, 6>(offset, offset) * ddq_i;
  data.ddq.segment<6>(offset) = ddq_i;
  data.F.segment<6>(c) = rigidGraspInverseTimes(data, i, data.Ainv_Wt[k].transpose() * joint_force);
}

// Robot i's contact wrench and joint accelerations once the object's acceleration is known:
// F_i = Λ_i (ā_i − W_iᵀ V̇) = S⁻ᵀ (z − Z V̇),  q̈_i = M_i⁻¹ (τ_i − h_i − A_iᵀ F_i) = L⁻ᵀ (y − X F_i).
void recoverRobot(const CooperativeModel& model, CooperativeData& data, const ObjectVector& dV, int i) {
  const auto k = static_cast<std::size_t>(i);
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
  const int kc = model.contactDimension(i), c = model.contactOffset(i);
  auto F_i = data.F.segment(c, kc);
  F_i = data.Sinv_free_acceleration[k];
  F_i.noalias() -= data.Sinv_Wt[k].lazyProduct(dV);
  detail::solveLowerTransposeInPlace(data.contact_factor[k], F_i);
  auto ddq_i = data.ddq.segment(offset, n);
  ddq_i = data.joint_scratch.segment(offset, n);
  ddq_i.noalias() -= data.Minv_At[k].lazyProduct(F_i);
  detail::solveLowerTransposeInPlace(data.mass_factor[k], ddq_i);
}

template <int n>
void recoverRigidArm(const CooperativeModel& model, CooperativeData& data, const ObjectVector& dV, int i) {
  const auto k = static_cast<std::size_t>(i);
  const int offset = model.jointOffset(i), c = model.contactOffset(i);
  const Eigen::Matrix<double, 6, 6> S = data.contact_factor[k];
  const Eigen::Matrix<double, n, n> L = data.mass_factor[k];
  const Eigen::Matrix<double, n, 6> X = data.Minv_At[k];
  const Eigen::Matrix<double, 6, 6> Z = data.Sinv_Wt[k];
  Eigen::Matrix<double, 6, 1> F_i = data.Sinv_free_acceleration[k];
  F_i.noalias() -= Z * dV.template head<6>();
  detail::solveLowerTransposeInPlaceFixed<6, 1>(S, F_i);
  Eigen::Matrix<double, n, 1> ddq_i = data.joint_scratch.template segment<n>(offset) - X * F_i;
  detail::solveLowerTransposeInPlaceFixed<n, 1>(L, ddq_i);
  data.F.template segment<6>(c) = F_i;
  data.ddq.template segment<n>(offset) = ddq_i;
}

// How robot i is eliminated and recovered: rigid grasps in space of 6- and 7-joint arms take
// compile-time sizes, the 6-joint ones the square route; everything else the general path.
enum class StarRoute { kSquareRigidArm, kSevenJointRigidArm, kGeneral };

StarRoute starRoute(const CooperativeModel& model, int i) {
  const bool rigid_in_space = model.objectDof() == 6 && model.contactDimension(i) == 6;
  const int n = model.robot(i).model.nv();
  if (rigid_in_space && n == 6) return StarRoute::kSquareRigidArm;
  if (rigid_in_space && n == 7) return StarRoute::kSevenJointRigidArm;
  return StarRoute::kGeneral;
}

}  // namespace

void solveClosedChainForwardDynamics(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                                     const ConstraintStabilization& stabilization) {
  COOPDYN_DEMAND(tau.size() == model.nv(), expectedGot("joint torques of the cooperative system (size)", model.nv(), tau.size()));
  ObjectMatrix system = model.objectBlock(data.M_o);
  ObjectVector rhs = -model.objectComponents(data.h_o);
  data.contact_bias.noalias() = stabilizedClosureBias(data, stabilization);
  for (int i = 0; i < model.numRobots(); ++i) {
    switch (starRoute(model, i)) {
      case StarRoute::kSquareRigidArm: eliminateSquareRigidArm(model, data, tau, i, system, rhs); break;
      case StarRoute::kSevenJointRigidArm: eliminateRigidArm<7>(model, data, tau, i, system, rhs); break;
      case StarRoute::kGeneral: eliminateRobot(model, data, tau, i, system, rhs); break;
    }
  }
  // (M_o + Σ W_i Λ_i W_iᵀ) V̇ = Σ W_i Λ_i ā_i − h_o, of which only the lower triangle is
  // certain to be formed (the factorization reads no other).
  ObjectVector dV = rhs;
  if (!detail::solvePositiveDefiniteInPlace(system, dV, 1e-14)) throwObjectSystemSingular();
  data.dV_WC = model.fromObjectComponents(dV);
  for (int i = 0; i < model.numRobots(); ++i) {
    switch (starRoute(model, i)) {
      case StarRoute::kSquareRigidArm: recoverSquareRigidArm(model, data, dV, i); break;
      case StarRoute::kSevenJointRigidArm: recoverRigidArm<7>(model, data, dV, i); break;
      case StarRoute::kGeneral: recoverRobot(model, data, dV, i); break;
    }
  }
}

void kktForwardDynamics(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                        const Eigen::VectorXd& tau, const ConstraintStabilization& stabilization) {
  COOPDYN_DEMAND(tau.size() == model.nv(), expectedGot("joint torques of the cooperative system (size)", model.nv(), tau.size()));
  updateClosedChainTerms(model, data, state);
  const int N = model.nv(), d = model.objectDof(), K = model.numContactComponents();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(N + d + K, N + d + K);
  Eigen::VectorXd rhs(N + d + K);
  kkt.topLeftCorner(N, N) = data.M;
  kkt.block(N, N, d, d) = model.objectBlock(data.M_o);
  kkt.block(0, N + d, N, K) = data.A.transpose();
  kkt.block(N, N + d, d, K) = -data.W;
  kkt.block(N + d, 0, K, N) = data.A;
  kkt.block(N + d, N, K, d) = -data.W.transpose();
  rhs << tau - data.h, -model.objectComponents(data.h_o), constraintAccelerationTarget(data, stabilization);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
  if (!lu.isInvertible()) {
    throw NumericalError("the closed chain's KKT matrix is singular: a robot is at a singular configuration or the "
                         "grasps do not hold the object in every direction");
  }
  const Eigen::VectorXd x = lu.solve(rhs);
  data.ddq = x.head(N);
  data.dV_WC = model.fromObjectComponents(x.segment(N, d));
  data.F = x.tail(K);
}

SystemEnergy systemEnergy(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state) {
  SystemEnergy energy;
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    RobotData& rd = data.robot[static_cast<std::size_t>(i)];
    const int n = robot.model.nv(), offset = model.jointOffset(i);
    energy.kinetic += kineticEnergy(robot.model, rd, state.q.segment(offset, n), state.v.segment(offset, n));
    energy.potential += potentialEnergy(robot.model, rd, state.q.segment(offset, n));
  }
  const auto& object = model.object();
  const Eigen::Matrix3d& R = state.X_WO.rotation();
  const Eigen::Vector3d& omega = state.V_WC.angular();
  energy.kinetic += 0.5 * object.mass * state.V_WC.linear().squaredNorm() +
                    0.5 * omega.dot(R * object.inertia_C * R.transpose() * omega);
  energy.potential -= object.mass * model.gravity().dot(state.X_WO.transformPoint(object.com_O));
  return energy;
}

Force contactWrench(const CooperativeModel& model, const CooperativeData& data, const Eigen::VectorXd& F, int grasp) {
  const auto& B = model.wrenchBasis(grasp);
  const Eigen::Matrix<double, 6, 1> w_G = B * F.segment(model.contactOffset(grasp), B.cols());
  const Eigen::Matrix3d& R = data.X_WG[static_cast<std::size_t>(grasp)].rotation();
  return Force(R * w_G.head<3>(), R * w_G.tail<3>());
}

}  // namespace coopdyn
