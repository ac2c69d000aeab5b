// Work space of the cooperative algorithms for one CooperativeModel, allocated once.
// Shapes: N = model.nv() joints, K = model.numContactComponents(), d = model.objectDof(), L robots.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/cooperative_model.hpp"
#include "coopdyn/model/robot_data.hpp"

namespace coopdyn {

struct CooperativeData {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  /// At most 6 × 6 (contact and object dimensions), stored in place.
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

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

  // Forward-dynamics results.
  Eigen::VectorXd ddq;  ///< N: joint accelerations
  Vector6 dV_WC;        ///< object acceleration [a_C; α], world axes
  Eigen::VectorXd F;    ///< K: contact wrench components (robot on object)

  // Scratch of the star-structured solve, per robot.
  std::vector<Eigen::MatrixXd> mass_factor;              ///< L: n_i × n_i, L_i with M_i = L_i L_iᵀ (lower triangle)
  std::vector<Eigen::MatrixXd> Minv_At;                  ///< L: n_i × k_i, L_i⁻¹ A_iᵀ
  std::vector<SmallMatrix> contact_factor;               ///< L: k_i × k_i, lower Cholesky factor of Λ_i⁻¹ = A_i M_i⁻¹ A_iᵀ
  std::vector<SmallVector> Sinv_free_acceleration;       ///< L: k_i, S_i⁻¹ ā_i with ā_i = A_i M_i⁻¹ (τ_i − h_i) + γ_i + s_i
  std::vector<SmallMatrix> Sinv_Wt;                      ///< L: k_i × d, S_i⁻¹ W_iᵀ (S_i the contact factor)
  // The square route, for a 6-joint arm with a rigid grasp in space (A_i is 6 × 6).
  std::vector<Matrix6> Ainv_Wt;                          ///< L: A_i⁻¹ W_iᵀ
  std::vector<Vector6> Ainv_bias;                        ///< L: A_i⁻¹ b_i (b_i the robot's part of contact_bias)
  Eigen::VectorXd contact_bias;                          ///< K: γ + 2α ė + β² e, the stabilized closure bias
  Eigen::VectorXd joint_scratch;                         ///< N
  Eigen::VectorXd contact_scratch;                       ///< K: for torque laws (staticHoldingTorques)
};

}  // namespace coopdyn
