// Joint-space load distribution (Zhao, Ren & Huang 2000; derivation in docs/load_distribution.md).
// A motion of the closed chain fixes every arm's dynamic load and the object's:
//   D_i = M_i q̈_i + C_i q̇_i + g_i           (arm i, Zhao eq. 2 without the contact term)
//   P   = M_o V̇ + h_o                       (the wrench at C the contacts must exert, eq. 1)
// and the joint torques that realise it form the affine family
//   τ = D + Aᵀ F,   W F = P,   τ_p = 0 at every passive joint p,
// of dimension K − rank [W; A_pᵀ]. A criterion picks one member:
//   minimum weighted torque   min ‖W_τ τ‖²   (eq. 11; W_τ = 1 is eq. 8, the minimum torque norm)
//   minimum input power       W_τ = diag|q̇| (eq. 13 with the joint velocities as weights)
// Three solvers of the same problem: the paper's closed form (eqs. 5–13: rigid grasps,
// non-redundant arms), a star-structured weighted least squares for positive weights (the 1 kHz
// path, allocation-free), and the general lexicographic solver for any weights ≥ 0, passive
// joints and any contacts: level 1 the criterion, level 2 the smallest ‖τ‖ among its minimisers,
// so a criterion that leaves torques free (a joint at rest under the power criterion) never
// reaches a singular solve.
#pragma once

#include <vector>

#include "coopdyn/cooperative/closed_chain_motion.hpp"

namespace coopdyn {

struct LoadDistributionData {
  using ObjectVector = CooperativeModel::ObjectVector;

  explicit LoadDistributionData(const CooperativeModel& model);

  Eigen::VectorXd D;    ///< N: arms' dynamic loads M q̈ + C q̇ + g (N m, N) (updateDynamicLoads)
  ObjectVector P;       ///< d: object's dynamic load, wrench at C in world axes [f; n] (N, N m) (updateDynamicLoads)
  Eigen::VectorXd tau;  ///< N: distributed joint torques (every distribution function)
  Eigen::VectorXd F;    ///< K: contact wrench components, robot on object (every distribution function)

  Eigen::MatrixXd joint_metric;  ///< N × N: W_τ⁻² = diag(1 / w²) of the last distributeLoad (zero off the diagonal)
  StarElimination star;          ///< distributeLoad's engine, with its own workspace
};

/// D and P of a completed closed-chain motion: one RNEA per robot, the grasp matrices (W, A) and
/// the object's Newton–Euler equation. Leaves cdata's W, A, X_WE, X_WG at the motion; γ, the
/// twists and the closure errors are not updated. Allocation-free.
void updateDynamicLoads(const CooperativeModel& model, CooperativeData& cdata, LoadDistributionData& ddata,
                        const ClosedChainMotion& motion);

/// Weights of the minimum-input-power criterion: |q̇_j| scaled so that the largest is 1 (the
/// criterion does not depend on their scale), all zero when the system is at rest — every
/// |q̇_j| ≤ rest (rad/s or m/s), where scaling would blow rounding noise up to weights.
Eigen::VectorXd minimumPowerWeights(const Eigen::VectorXd& v, double rest = 1e-9);

/// Star-structured weighted least squares, weights > 0 and no passive joint:
///   F_i = H_i⁻¹ (W_iᵀ λ − A_i W_i² D_i),  (Σ W_i H_i⁻¹ W_iᵀ) λ = P + Σ W_i H_i⁻¹ A_i W_i² D_i,
/// with H_i = A_i W_i² A_iᵀ. Fills ddata.F and ddata.tau from the last updateDynamicLoads.
/// Throws NumericalError naming a robot whose contact Jacobian loses rank, or when the grasps
/// cannot exert the object's load. Allocation-free.
void distributeLoad(const CooperativeModel& model, const CooperativeData& cdata, LoadDistributionData& ddata,
                    const Eigen::VectorXd& weights);

/// What the general solver found.
struct LexicographicInfo {
  int family_dimension = 0;  ///< free parameters of the torque family (K − rank of the equalities)
  int left_to_level_two = 0; ///< of those, how many the criterion leaves undetermined
  double equality_residual = 0;  ///< ‖W F − P‖ and the passive torques, at the solution
};
/// The general solver: level 1 min ‖diag(w) τ‖², level 2 min ‖τ‖² among the level-1 minimisers,
/// then the least change of F. Any weights ≥ 0, passive joints, any contacts.
/// criterion_tolerance δ: a direction of the torque family along which the criterion grows less
/// than δ × its most sensitive direction (singular values of diag(w) T below δ σ_max) counts as
/// free and is left to level 2 — the criterion's near-degeneracies (a joint at rest, an internal
/// twist only resting joints resist) would otherwise buy a vanishing gain with unbounded torques.
/// Throws NumericalError when no torques realise the motion (the grasps cannot exert P, or a
/// passive joint would need a torque), saying which. Allocates.
LexicographicInfo distributeLoadLexicographic(const CooperativeModel& model, const CooperativeData& cdata,
                                              LoadDistributionData& ddata, const Eigen::VectorXd& weights,
                                              double criterion_tolerance = 1e-2);

/// The paper's closed form (eqs. 5–13) with the lead robot's joints as the generalized
/// coordinates q: J^u_θi = W_i⁻ᵀ A_i, J^θi_q = (J^u_θi)⁻¹ J^u_θlead, and
///   τ_K = (J_K W_q² J_Kᵀ + W_K²)⁻¹ J_K W_q² (J^θ_qᵀ D + J^u_qᵀ P),  τ_q = J^θ_qᵀ D + J^u_qᵀ P − J_Kᵀ τ_K.
/// Needs rigid grasps and arms with exactly d joints, none passive (ContractError otherwise);
/// NumericalError when the weighted matrix is singular (the power criterion at rest).
void distributeLoadClosedForm(const CooperativeModel& model, const CooperativeData& cdata,
                              LoadDistributionData& ddata, const Eigen::VectorXd& weights, int lead = 0);

/// One robot carries the object alone (rigid grasp, the others exert nothing):
/// F_r = W_r⁻¹ P, τ_r = D_r + A_rᵀ F_r, τ_i = D_i for the others.
void carryAlone(const CooperativeModel& model, const CooperativeData& cdata, LoadDistributionData& ddata, int robot);

}  // namespace coopdyn
