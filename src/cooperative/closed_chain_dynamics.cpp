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

}  // namespace

Eigen::VectorXd constraintAccelerationTarget(const CooperativeData& data, const ConstraintStabilization& s) {
  return -data.gamma - 2 * s.alpha * data.constraint_velocity - s.beta * s.beta * data.constraint_position;
}

void updateClosedChainTerms(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state) {
  COOPDYN_DEMAND(state.q.size() == model.nv() && state.v.size() == model.nv(),
                 expectedGot("joint state of the cooperative system (size)", model.nv(), state.q.size()));
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    RobotData& rd = data.robot[static_cast<std::size_t>(i)];
    const int n = robot.model.nv(), offset = model.jointOffset(i);
    computeAllTerms(robot.model, rd, state.q.segment(offset, n), state.v.segment(offset, n));
    data.M.block(offset, offset, n, n) = rd.M;
    data.h.segment(offset, n) = rd.tau;
  }
  detail::graspKinematicsFromRobotData(model, data, state, true);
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

[[noreturn]] void throwContactUnreachable(const CooperativeModel& model, int i) {
  throw NumericalError("robot '" + model.robot(i).name +
                       "' cannot move its end-effector in every direction its grasp constrains (singular "
                       "configuration or too few joints); the closed chain's dynamics are not defined there");
}

// Robot i's part of the star solve (any sizes). With M_i = L Lᵀ and X = L⁻¹ A_iᵀ:
// Λ_i⁻¹ = A_i M_i⁻¹ A_iᵀ = Xᵀ X = S Sᵀ, and the free contact acceleration
// ā_i = A_i M_i⁻¹ (τ_i − h_i) + γ_i + s_i = Xᵀ y + γ_i + s_i with y = L⁻¹ (τ_i − h_i).
// Adds W_i Λ_i W_iᵀ and W_i Λ_i ā_i to the object system.
void eliminateRobot(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                    const Eigen::VectorXd& stabilization_target, int i, ObjectMatrix& system, ObjectVector& rhs) {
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
  auto& a_free = data.free_acceleration[k];
  a_free.noalias() = X.transpose().lazyProduct(y);
  a_free += stabilization_target.segment(c, kc);
  auto& Lambda_Wt = data.Lambda_Wt[k];
  Lambda_Wt = data.W.middleCols(c, kc).transpose();
  detail::solveLowerInPlace(S, Lambda_Wt);
  detail::solveLowerTransposeInPlace(S, Lambda_Wt);
  system.noalias() += data.W.middleCols(c, kc).lazyProduct(Lambda_Wt);
  rhs.noalias() += Lambda_Wt.transpose().lazyProduct(a_free);
}

// The same at compile-time sizes (n joints, a rigid grasp in space), where the factorizations
// and products unroll.
template <int n>
void eliminateRigidArm(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                       const Eigen::VectorXd& stabilization_target, int i, ObjectMatrix& system, ObjectVector& rhs) {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  const auto k = static_cast<std::size_t>(i);
  const int offset = model.jointOffset(i), c = model.contactOffset(i);
  Eigen::Matrix<double, n, n> L = data.M.template block<n, n>(offset, offset);
  COOPDYN_ASSERT(L.allFinite());
  if (!detail::choleskyInPlaceFixed<n>(L, 1e-14)) throwNotPositiveDefinite(model, i);
  Eigen::Matrix<double, n, 6> X = data.A.template block<6, n>(c, offset).transpose();
  detail::solveLowerInPlaceFixed<n, 6>(L, X);
  Matrix6 S = X.transpose() * X;
  if (!detail::choleskyInPlaceFixed<6>(S, 1e-14)) throwContactUnreachable(model, i);
  Eigen::Matrix<double, n, 1> y = tau.template segment<n>(offset) - data.h.template segment<n>(offset);
  detail::solveLowerInPlaceFixed<n, 1>(L, y);
  const Vector6 a_free = X.transpose() * y + stabilization_target.template segment<6>(c);
  const Matrix6 W_i = data.W.template middleCols<6>(c);
  Matrix6 Lambda_Wt = W_i.transpose();
  detail::solveCholeskyInPlaceFixed<6, 6>(S, Lambda_Wt);
  system.noalias() += W_i * Lambda_Wt;
  rhs.noalias() += Lambda_Wt.transpose() * a_free;
  data.mass_factor[k] = L;
  data.Minv_At[k] = X;
  data.contact_factor[k] = S;
  data.joint_scratch.template segment<n>(offset) = y;
  data.free_acceleration[k] = a_free;
  data.Lambda_Wt[k] = Lambda_Wt;
}

}  // namespace

void solveClosedChainForwardDynamics(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                                     const ConstraintStabilization& stabilization) {
  COOPDYN_DEMAND(tau.size() == model.nv(), expectedGot("joint torques of the cooperative system (size)", model.nv(), tau.size()));
  ObjectMatrix system = model.objectBlock(data.M_o);
  ObjectVector rhs = -model.objectComponents(data.h_o);
  // s = γ + 2α ė + β² e: the contact acceleration the stabilized constraint asks for, negated.
  auto& target = data.contact_bias;
  target.noalias() = data.gamma + 2 * stabilization.alpha * data.constraint_velocity +
           stabilization.beta * stabilization.beta * data.constraint_position;
  const bool spatial = model.objectDof() == 6;
  for (int i = 0; i < model.numRobots(); ++i) {
    const int n = model.robot(i).model.nv();
    const bool rigid_in_space = spatial && model.contactDimension(i) == 6;
    if (rigid_in_space && n == 6) {
      eliminateRigidArm<6>(model, data, tau, target, i, system, rhs);
    } else if (rigid_in_space && n == 7) {
      eliminateRigidArm<7>(model, data, tau, target, i, system, rhs);
    } else {
      eliminateRobot(model, data, tau, target, i, system, rhs);
    }
  }
  // (M_o + Σ W_i Λ_i W_iᵀ) V̇ = Σ W_i Λ_i ā_i − h_o
  const Eigen::LLT<ObjectMatrix> object_factor(system);
  const ObjectVector dV = object_factor.solve(rhs);
  data.dV_WC = model.fromObjectComponents(dV);
  // F_i = Λ_i (ā_i − W_iᵀ V̇),  q̈_i = M_i⁻¹ (τ_i − h_i − A_iᵀ F_i) = L⁻ᵀ (y − X F_i)
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
    const int kc = model.contactDimension(i), c = model.contactOffset(i);
    auto F_i = data.F.segment(c, kc);
    F_i = data.free_acceleration[k];
    F_i.noalias() -= data.W.middleCols(c, kc).transpose().lazyProduct(dV);
    detail::solveLowerInPlace(data.contact_factor[k], F_i);
    detail::solveLowerTransposeInPlace(data.contact_factor[k], F_i);
    auto ddq_i = data.ddq.segment(offset, n);
    ddq_i = data.joint_scratch.segment(offset, n);
    ddq_i.noalias() -= data.Minv_At[k].lazyProduct(F_i);
    detail::solveLowerTransposeInPlace(data.mass_factor[k], ddq_i);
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
