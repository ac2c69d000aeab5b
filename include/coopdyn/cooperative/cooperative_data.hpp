// Work space of the cooperative algorithms for one CooperativeModel, allocated once.
// Shapes: N = model.nv() joints, K = model.numContactComponents(), d = model.objectDof(), L robots.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/cooperative_model.hpp"
#include "coopdyn/cooperative/star_elimination.hpp"
#include "coopdyn/model/robot_data.hpp"

namespace coopdyn {

struct CooperativeData {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  explicit CooperativeData(const CooperativeModel& model);

  // Kinematics (updateClosedChainKinematics).
  std::vector<RobotData> robot;        ///< L: each robot's single-robot work space
  std::vector<Transform> X_WE;         ///< L: end-effector poses
  std::vector<Transform> X_WG;         ///< L: grasp frames, from the object's pose
  std::vector<Eigen::Vector3d> r_CG;   ///< L: grasp origin minus C, world (m)
  std::vector<Vector6> closure_error;  ///< L: [p_E − p_G; rotation vector of R_WE R_WGᵀ], world
  std::vector<Vector6> V_E;            ///< L: end-effector twists [v_E; ω_E], world
  Eigen::MatrixXd W_full;              ///< 6 × K: wrench at C, world axes, from contact components
  Eigen::MatrixXd W;                   ///< d × K: the grasp matrix, P = W F (Zhao eq. 1)
  Eigen::MatrixXd A;                   ///< K × N: contact Jacobian, rows B_iᵀ J_i (block diagonal)
  Eigen::VectorXd gamma;               ///< K: velocity-product terms of d/dt (A q̇ − Wᵀ V)
  Eigen::VectorXd constraint_velocity; ///< K: A q̇ − Wᵀ V (zero on a closed chain in motion)
  Eigen::VectorXd constraint_position; ///< K: the closure error along the contact basis

  // Dynamics terms (updateClosedChainTerms).
  Eigen::MatrixXd M;  ///< N × N: block-diagonal joint-space mass matrix
  Eigen::VectorXd h;  ///< N: C q̇ + g of every robot
  Matrix6 M_o;        ///< object inertia at C, world axes: blockdiag(m 1, R I_C Rᵀ)
  Vector6 h_o;        ///< object bias: [−m g; ω × I ω]

  // Forward-dynamics results (solveClosedChainForwardDynamics, kktForwardDynamics).
  Eigen::VectorXd ddq;  ///< N: joint accelerations
  Vector6 dV_WC;        ///< object acceleration [a_C; α], world axes
  Eigen::VectorXd F;    ///< K: contact wrench components (robot on object)

  Eigen::VectorXd free_joint_force;  ///< N: τ − h, the joint force left to accelerate the joints and
                                     ///< push on the object (solveClosedChainForwardDynamics)
  Eigen::VectorXd contact_bias;      ///< K: γ + 2α ė + β² e, the stabilized closure bias
                                     ///< (solveClosedChainForwardDynamics)
  Eigen::VectorXd holding_contact_force;  ///< K: the contact components F of the last staticHoldingTorques
  StarElimination star;              ///< the star solve's engine, with its own workspace
};

/// ContractError unless data was made for the model: as many robots, each robot's data for its
/// kinematic tree, and the system's sizes. A few comparisons, at the entry of every cooperative
/// algorithm.
void demandDataFor(const CooperativeModel& model, const CooperativeData& data);

}  // namespace coopdyn
