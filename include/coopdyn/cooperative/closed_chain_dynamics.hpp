// Forward dynamics of the closed chain in maximal coordinates (robots' joints and the object):
//   M q̈ + h + Aᵀ F = τ                 (each robot, Zhao eq. 2 with the contact load)
//   M_o V̇ + h_o = W F                  (object Newton–Euler at C, world axes)
//   A q̈ − Wᵀ V̇ = −γ − 2α ė − β² e      (closure, Unseren 4.47, with Baumgarte terms)
// Two solvers: a star-structured one whose cost grows linearly with the number of robots (each
// robot reduces to its contact inertia Λ_i = (A_i M_i⁻¹ A_iᵀ)⁻¹, then one d × d object solve),
// and the dense KKT system for comparison. Both fill data.ddq, data.dV_WC and data.F.
#pragma once

#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn {

/// Baumgarte stabilization of the closure constraint: the constraint acceleration is driven to
/// −2α ė − β² e (α in 1/s, β in 1/s; zero: none).
struct ConstraintStabilization {
  double alpha = 0;
  double beta = 0;
};

/// Everything updateClosedChainKinematics fills, and data.M, data.h (each robot's mass matrix
/// and C q̇ + g, from one pass per robot), data.M_o, data.h_o. Allocation-free.
void updateClosedChainTerms(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state);

/// updateClosedChainTerms, then solveClosedChainForwardDynamics.
void closedChainForwardDynamics(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                                const Eigen::VectorXd& tau, const ConstraintStabilization& stabilization = {});
/// The star-structured solve from the terms of the last updateClosedChainTerms. Throws
/// NumericalError naming the robot when its contact Jacobian loses rank (a singular arm, or too
/// few joints for its grasp). Allocation-free.
void solveClosedChainForwardDynamics(const CooperativeModel& model, CooperativeData& data, const Eigen::VectorXd& tau,
                                     const ConstraintStabilization& stabilization = {});

/// The same solution from the dense KKT matrix [[M, 0, Aᵀ], [0, M_o, −W], [A, −Wᵀ, 0]].
void kktForwardDynamics(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                        const Eigen::VectorXd& tau, const ConstraintStabilization& stabilization = {});

/// The right-hand side of the closure at acceleration level, −γ − 2α ė − β² e (K).
Eigen::VectorXd constraintAccelerationTarget(const CooperativeData& data, const ConstraintStabilization& stabilization);

/// Kinetic and potential energy of robots and object (potential zero at the world origin, up to
/// a constant per robot base).
struct SystemEnergy {
  double kinetic = 0;
  double potential = 0;
  double total() const { return kinetic + potential; }
};
SystemEnergy systemEnergy(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state);
/// The object's share: ½ m |v_C|² + ½ ωᵀ R I_C Rᵀ ω and −m gᵀ p_C.
SystemEnergy objectEnergy(const RigidObject& object, const Eigen::Vector3d& gravity_W, const Transform& X_WO, const Motion& V_WC);

/// Contact wrench of grasp i as a spatial force at G_i's origin, world axes (robot on object).
Force contactWrench(const CooperativeModel& model, const CooperativeData& data, const Eigen::VectorXd& F, int grasp);

}  // namespace coopdyn
