// A motion of the whole closed chain — every robot's joint positions, velocities and accelerations
// and the object's pose, twist and acceleration — completed from the part a task prescribes: the
// object's motion, or one robot's joint motion. The inverse-dynamics analyses (load distribution)
// start from it.
#pragma once

#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn {

struct ClosedChainMotion {
  CooperativeState state;                                          ///< q (N), q̇ (N), X_WO, V_WC
  Eigen::VectorXd ddq;                                             ///< N: joint accelerations
  Eigen::Matrix<double, 6, 1> dV_WC = Eigen::Matrix<double, 6, 1>::Zero();  ///< [a_C; α], world axes

  explicit ClosedChainMotion(const CooperativeModel& model);
};

/// From the object's motion (state.X_WO, state.V_WC, dV_WC) and joint positions that close every
/// grasp, each robot's q̇_i and q̈_i: the least-norm solutions of the closure (Unseren 4.38, 4.47)
///   A_i q̇_i = W_iᵀ V,   A_i q̈_i = W_iᵀ V̇ − γ_i.
/// A robot other than `skip_robot` whose contact Jacobian loses rank gets a NumericalError naming it.
/// Leaves data's kinematics at the completed motion.
void completeMotionFromObject(const CooperativeModel& model, CooperativeData& data, ClosedChainMotion& motion,
                              int skip_robot = -1);

/// From the lead robot's joint motion (its q, q̇, q̈; its grasp rigid) and joint positions that close
/// every grasp: the object's twist and acceleration, W_lᵀ V = A_l q̇_l and W_lᵀ V̇ = A_l q̈_l + γ_l,
/// then the other robots as in completeMotionFromObject.
void completeMotionFromRobot(const CooperativeModel& model, CooperativeData& data, int lead, ClosedChainMotion& motion);

}  // namespace coopdyn
