// The closed chain in joint space (Unseren §4.5), for any number of robots and contact types:
// with the object eliminated through V̇ = Φᵀ (A q̈ + γ) and F = Φ Y + Ψ e,
//   τ = D q̈ + b + A_eᵀ e                             (4.42)
//   D = M + Aᵀ Φ M_o Φᵀ A,  b = h + Aᵀ Φ (M_o Φᵀ γ + h_o),  A_e = Ψᵀ A
//   A_e q̈ = −Ψᵀ γ                                    (4.47)
// KKT forward dynamics (4.48–4.51) and the reduced-order model in pseudovelocities (4.52–4.65)
// solve it two independent ways (docs/derivations.md).
#pragma once

#include "coopdyn/cooperative/closed_chain_dynamics.hpp"
#include "coopdyn/cooperative/internal_forces.hpp"

namespace coopdyn {

struct JointSpaceClosedChain {
  InternalForceParametrization parametrization;
  Eigen::MatrixXd closed_chain_inertia;  ///< N × N: Unseren's D = M + Aᵀ Φ M_o Φᵀ A (4.42)
  Eigen::VectorXd b;     ///< N
  Eigen::MatrixXd A_e;   ///< m × N: the constraint Jacobian of e (4.38)
  Eigen::VectorXd c;     ///< m: Ψᵀ γ (with stabilization terms), so that A_e q̈ = −c
  Eigen::VectorXd gamma; ///< K: γ with stabilization terms
  Eigen::MatrixXd A;     ///< K × N: contact Jacobian
  Eigen::MatrixXd M_o;   ///< d × d: object inertia (object rows)
  Eigen::VectorXd h_o;   ///< d: object bias (object rows)

  /// Λ_A = 1 − A_eᵀ (A_e D⁻¹ A_eᵀ)⁻¹ A_e D⁻¹ (4.51): idempotent, rank N − m.
  Eigen::MatrixXd projector() const;
};

/// Builds the joint-space model at `state` (updates data's kinematics and dynamics terms).
JointSpaceClosedChain jointSpaceClosedChain(const CooperativeModel& model, CooperativeData& data,
                                            const CooperativeState& state, InternalForceChoice choice,
                                            const ConstraintStabilization& stabilization = {});

struct JointSpaceSolution {
  Eigen::VectorXd ddq;   ///< N
  Eigen::VectorXd e;     ///< m: internal-force vector
  Eigen::VectorXd F;     ///< K: contact wrenches Φ Y + Ψ e
  Eigen::Matrix<double, 6, 1> dV_WC;  ///< object acceleration
};

/// KKT (4.48): [[D, A_eᵀ], [A_e, 0]] [q̈; e] = [τ − b; −c].
JointSpaceSolution jointSpaceKktForwardDynamics(const CooperativeModel& model, const JointSpaceClosedChain& chain,
                                                const Eigen::VectorXd& tau);
/// Reduced order (4.52–4.65): q̈ = Γ w − T c with Γ an orthonormal basis of null(A_e), T = A_e⁺,
/// (Γᵀ D Γ) w = Γᵀ (τ − b + D T c), then e from A_eᵀ e = τ − b − D q̈ (4.65).
JointSpaceSolution reducedOrderForwardDynamics(const CooperativeModel& model, const JointSpaceClosedChain& chain,
                                               const Eigen::VectorXd& tau);

}  // namespace coopdyn
