// Kinematics of the closed chain: end-effector and grasp frames, the grasp matrix W, the contact
// Jacobian A and its bias, closure errors, the object's twist seen from each robot, mobility.
#pragma once

#include <string>

#include "coopdyn/common/numerics.hpp"
#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn {

/// Fills data's kinematics for `state`: X_WE, X_WG, r_CG, closure_error, V_E, W_full, W, A,
/// gamma, constraint_velocity, constraint_position. Allocation-free.
///
/// Constraint of grasp i (B_i^W = blockdiag(R_WG, R_WG) B_i):
///   B_i^Wᵀ (J_i q̇_i − G_iᵀ V) = 0,  G_iᵀ V = [v_C + ω × r_i; ω]          (Unseren eq. 4.38)
/// and at acceleration level (4.47)  A q̈ − Wᵀ V̇ + γ = 0 with
///   γ_i = B_i^Wᵀ (J̇_i q̇_i − [ω × (ω × r_i); 0]) + (Ḃ_i^W)ᵀ (J_i q̇_i − G_iᵀ V),  Ḃ^W = (ω ×) B^W.
void updateClosedChainKinematics(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state);

/// Only X_WE, X_WG, r_CG, W and A, from robot data whose link placements are already computed
/// (forwardKinematics, or rnea then updateLinkPlacements): what the inverse-dynamics analyses
/// need. Allocation-free.
void updateGraspMatrices(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state);

/// P = W F: the d × K grasp matrix of the last update.
const Eigen::MatrixXd& graspMatrix(const CooperativeData& data);

struct ClosedChainMobility {
  int mobility = 0;       ///< dim of {(q̇, V) : A q̇ = Wᵀ V}: (N + d) − rank [A, −Wᵀ]
  int grasp_rank = 0;     ///< rank W (d for a grasp that can resist any wrench)
  int constraint_rank = 0;
  int internal_force_dimension = 0;  ///< K − rank W
};
/// From the last update; ranks by numericalRank (singular values above tolerance × the largest).
ClosedChainMobility closedChainMobility(const CooperativeModel& model, const CooperativeData& data,
                                        double tolerance = kRankTolerance);

/// How near robot i is to a singular configuration of its grasp: σ_min/σ_max of its contact
/// Jacobian A_i from the last update (0 when A_i vanishes, 1 at best).
double contactJacobianConditioning(const CooperativeModel& model, const CooperativeData& data, int robot);

/// When the grasps cannot resist every wrench (rank W < d), the object motions no contact wrench
/// opposes (the left null space of W), in words: "free to rotate about the axis through … along …"
/// or "free to translate along …". Empty when the grasp has full rank.
std::string describeUnresistedMotion(const CooperativeModel& model, const CooperativeData& data,
                                     const CooperativeState& state, double tolerance = kRankTolerance);

/// The object's twist implied by robot i's joints, when its contact is rigid (throws otherwise).
Motion objectTwistFromRobot(const CooperativeModel& model, const CooperativeData& data, int robot);
/// The object's pose implied by robot i's end-effector, for a rigid grasp: X_WE X_OGᵀ.
Transform objectPoseFromRobot(const CooperativeModel& model, const CooperativeData& data, int robot);

/// Largest closure error over the grasps along the constrained directions: position (m), angle (rad).
std::pair<double, double> maxClosureError(const CooperativeModel& model, const CooperativeData& data);

}  // namespace coopdyn
