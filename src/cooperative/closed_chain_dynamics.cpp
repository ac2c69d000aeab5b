#include "coopdyn/cooperative/closed_chain_dynamics.hpp"

#include <Eigen/LU>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "grasp_kinematics.hpp"
#include "robot_energy.hpp"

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
  demandDataFor(model, data);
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

// The robot whose contact Jacobian A_i is the worst conditioned, and σ_min/σ_max of it.
std::pair<int, double> leastWellConditionedRobot(const CooperativeModel& model, const CooperativeData& data) {
  std::pair<int, double> worst{-1, 1.0};
  for (int i = 0; i < model.numRobots(); ++i) {
    const double ratio = contactJacobianConditioning(model, data, i);
    if (ratio < worst.second) worst = {i, ratio};
  }
  return worst;
}

[[noreturn]] void throwStarFailure(const CooperativeModel& model, const CooperativeData& data,
                                   const StarElimination::Outcome& outcome) {
  switch (outcome.failure) {
    case StarElimination::Failure::kMetricNotPositiveDefinite:
      throw NumericalError("robot '" + model.robot(outcome.robot).name + "': its mass matrix is not positive definite");
    case StarElimination::Failure::kTermsNotFinite:
      throw NumericalError("robot '" + model.robot(outcome.robot).name +
                           "': its mass matrix, contact Jacobian, velocity terms or joint torques are not finite at this "
                           "state (torques not finite, or joint or object positions or velocities too large to evaluate)");
    case StarElimination::Failure::kContactDegenerate:
      throw NumericalError("robot '" + model.robot(outcome.robot).name +
                           "' cannot move its end-effector in every direction its grasp constrains (singular "
                           "configuration or too few joints); the closed chain's dynamics are not defined there");
    default: {
      // Near a singular arm Λ_i = (A_i M_i⁻¹ A_iᵀ)⁻¹ is ill-conditioned and the sum loses its
      // definiteness to rounding: name that robot rather than blame the object.
      const auto [robot, ratio] = leastWellConditionedRobot(model, data);
      if (robot >= 0 && ratio < 1e-4) {
        throw NumericalError("robot '" + model.robot(robot).name + "' is at a singular configuration (σ_min/σ_max of its "
                             "contact Jacobian " + formatNumber(ratio) + "): the closed chain's dynamics are not defined there");
      }
      throw NumericalError("the object's effective inertia M_o + Σ W_i Λ_i W_iᵀ is not positive definite (an object "
                           "without mass or inertia in a direction no grasp constrains)");
    }
  }
}

}  // namespace

// The star solve (star_elimination.hpp) with Q_i = M_i, r = τ − h, b = γ + 2α ė + β² e:
// (M_o + Σ W_i Λ_i W_iᵀ) V̇ = Σ W_i Λ_i ā_i − h_o with Λ_i⁻¹ = A_i M_i⁻¹ A_iᵀ and the free contact
// acceleration ā_i = A_i M_i⁻¹ (τ_i − h_i) + b_i; then F_i = Λ_i (ā_i − W_iᵀ V̇) and
// q̈_i = M_i⁻¹ (τ_i − h_i − A_iᵀ F_i).
void solveClosedChainForwardDynamics(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                                     const ConstraintStabilization& stabilization) {
  COOPDYN_DEMAND(tau.size() == model.nv(), expectedGot("joint torques of the cooperative system (size)", model.nv(), tau.size()));
  data.contact_bias.noalias() = stabilizedClosureBias(data, stabilization);
  data.free_joint_force = tau - data.h;
  if (!data.M_o.allFinite() || !data.h_o.allFinite()) {
    throw NumericalError("the object's inertia or velocity terms are not finite at this state (its pose or twist too large to evaluate)");
  }
  ObjectMatrix system = model.objectBlock(data.M_o);
  ObjectVector dV = -model.objectComponents(data.h_o);
  const StarElimination::Outcome outcome =
      data.star.solve(model, data, data.M, data.free_joint_force, &data.contact_bias, system, dV);
  if (!outcome.ok()) throwStarFailure(model, data, outcome);
  data.dV_WC = model.fromObjectComponents(dV);
  data.star.recover(model, data, dV, data.F, &data.ddq);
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
  SystemEnergy energy = detail::robotEnergies(model, data.robot, state.q, state.v);
  const SystemEnergy object = objectEnergy(model.object(), model.gravity(), state.X_WO, state.V_WC);
  energy.kinetic += object.kinetic;
  energy.potential += object.potential;
  return energy;
}

SystemEnergy objectEnergy(const RigidObject& object, const Eigen::Vector3d& gravity_W, const Transform& X_WO, const Motion& V_WC) {
  const Eigen::Matrix3d& R = X_WO.rotation();
  const Eigen::Vector3d& omega = V_WC.angular();
  SystemEnergy energy;
  energy.kinetic = 0.5 * object.mass * V_WC.linear().squaredNorm() + 0.5 * omega.dot(R * object.inertia_C * R.transpose() * omega);
  energy.potential = -object.mass * gravity_W.dot(X_WO.transformPoint(object.com_O));
  return energy;
}

Force contactWrench(const CooperativeModel& model, const CooperativeData& data, const Eigen::VectorXd& F, int grasp) {
  const auto& B = model.wrenchBasis(grasp);
  const Eigen::Matrix<double, 6, 1> w_G = B * F.segment(model.contactOffset(grasp), B.cols());
  const Eigen::Matrix3d& R = data.X_WG[static_cast<std::size_t>(grasp)].rotation();
  return Force(R * w_G.head<3>(), R * w_G.tail<3>());
}

}  // namespace coopdyn
