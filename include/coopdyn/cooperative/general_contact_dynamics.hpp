// Dynamics of robots meeting one object through general contacts (Mattone & De Luca, 002_*):
// rigid grasps and contacts that slide on the object's surface with friction, leaving some of
// the end-effector's rotations free. Robot i meets the object at contacts[i].
//
// Two independent formulations of the same system (docs/general_contacts.md):
//
// Full coordinates — unknowns q̈ (N), V̇ (6), s̈_F (f), and the contact multipliers μ (a wrench per
// rigid contact, the normal force λ_RP per sliding one), a dense LU:
//   M q̈ + h + J_cᵀ E μ = τ               robots: the contacts push back on them
//   M_o V̇ + h_o = T_cDᵀ E μ             object Newton–Euler at C, world axes
//   J_c q̈ + J̇_c q̇ = T_cD V̇ + T_cF s̈_F + (Ṫṡ)_c − 2α ė − β² e
// with J_c the end-effector's rows the contact constrains (all six for a rigid grasp, the three
// of the tool point for a sliding one) and E the force directions: identity for a rigid grasp,
// R_sur [φ(u); 1] for a sliding one (the friction law of the contact eliminating λ_RF).
//
// Task coordinates (eqs. 6–9) — the robots' accelerations eliminated through their dynamics and the
// constraint J q̈ + J̇ q̇ = T s̈ + Ṫ ṡ on all g end-effector components, F = Y_A λ_A + Y_R λ_R:
//   Q [λ_A; λ_RP; λ_I; s̈_F; s̈_K] = m + J M⁻¹ τ            (8)
//   Q̂ [s̈_LD; λ_RP; λ_I; s̈_F; s̈_K] = m̂ + J M⁻¹ τ          (9)
//   Q = [J M⁻¹ Jᵀ Y_A + T_D M_o⁻¹ T_Dᵀ Y_A | J M⁻¹ Jᵀ Ỹ_RP | J M⁻¹ Jᵀ Y_I | T_F | T_K]
//   Q̂ = [J M⁻¹ Jᵀ Y_A (T_DᵀY_A)⁻¹ M_o + T_D | J M⁻¹ Jᵀ Ỹ_RP | J M⁻¹ Jᵀ Y_I | T_F | T_K]
//   m = −J M⁻¹ h − Ṫṡ + J̇q̇ + T_D M_o⁻¹ h_o,   m̂ = −J M⁻¹ h − Ṫṡ + J̇q̇ − J M⁻¹ Jᵀ Y_A (T_DᵀY_A)⁻¹ h_o
// where Ỹ_RP = Y_RP + Y_RF Φ(u) folds the friction law into the normal-force columns.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "coopdyn/cooperative/closed_chain_dynamics.hpp"
#include "coopdyn/cooperative/cooperative_model.hpp"
#include "coopdyn/cooperative/task_kinematics.hpp"

namespace coopdyn {

/// Robots, object and one task contact per robot.
class GeneralContactModel {
 public:
  /// Throws InputError for inconsistent input: a contact per robot, at least one rigid.
  GeneralContactModel(std::vector<CooperatingRobot> robots, RigidObject object, std::vector<TaskContact> contacts,
                      const Eigen::Vector3d& gravity_W);

  int numRobots() const { return static_cast<int>(robots_.size()); }
  const CooperatingRobot& robot(int i) const { return robots_[static_cast<std::size_t>(i)]; }
  const TaskContact& contact(int i) const { return contacts_[static_cast<std::size_t>(i)]; }
  const std::vector<TaskContact>& contacts() const { return contacts_; }
  const RigidObject& object() const { return object_; }
  const Eigen::Vector3d& gravity() const { return gravity_W_; }

  int nv() const { return nv_; }                                    ///< N = Σ n_i
  int jointOffset(int i) const { return joint_offset_[static_cast<std::size_t>(i)]; }
  int numComponents() const { return num_components_; }             ///< g = Σ g_i
  int componentOffset(int i) const { return component_offset_[static_cast<std::size_t>(i)]; }
  int numFriction() const { return num_friction_; }                 ///< f = 2 × sliding contacts
  int numKinematic() const { return num_kinematic_; }               ///< k = Σ k_i
  int numSliding() const { return num_friction_ / 2; }
  int numRigid() const { return numRobots() - numSliding(); }
  int numInternal() const { return 6 * numRigid() - 6; }            ///< internal modes among the rigid contacts
  /// The first of contact i's surface coordinates in s_F (sliding contacts only).
  int frictionOffset(int i) const { return friction_offset_[static_cast<std::size_t>(i)]; }
  /// Multipliers of the full-coordinate solve: 6 per rigid contact, 1 per sliding one.
  int numMultipliers() const { return 6 * numRigid() + numSliding(); }
  int numActuated() const;
  std::vector<int> passiveJoints() const;
  /// "robot 'scara' joint 2" (counted from 0, as everywhere), for messages.
  std::string jointName(int joint) const;

 private:
  std::vector<CooperatingRobot> robots_;
  RigidObject object_;
  std::vector<TaskContact> contacts_;
  Eigen::Vector3d gravity_W_;
  int nv_ = 0, num_components_ = 0, num_friction_ = 0, num_kinematic_ = 0;
  std::vector<int> joint_offset_, component_offset_, friction_offset_;
};

/// Joints, and the task variables' pose and rates (X_WO, V_WC, s_F, ṡ_F).
struct GeneralContactState {
  Eigen::VectorXd q;  ///< N
  Eigen::VectorXd v;  ///< N
  TaskState task;
};

/// Work space and results of the general-contact algorithms for one model.
/// Shapes: N joints, g components, n_s = 6 + f + k task rates, c multipliers.
struct GeneralContactData {
  explicit GeneralContactData(const GeneralContactModel& model);

  // Kinematics and dynamics terms (updateGeneralContactTerms).
  std::vector<RobotData> robot;          ///< L
  std::vector<Transform> X_WE;           ///< L: end-effector poses
  std::vector<Transform> X_WS;           ///< L: contact frames on the object (grasp frame or surface task frame)
  Eigen::MatrixXd J;                     ///< g × N: end-effector components, block diagonal, world axes
  Eigen::VectorXd J_dot_q_dot;           ///< g
  Eigen::VectorXd component_velocity;    ///< g: J q̇
  Eigen::VectorXd contact_position_error;  ///< g: where each end-effector is minus where its contact is
                                           ///< (position, rotation vector; zero on free rotation rows)
  Eigen::VectorXd contact_velocity_error;  ///< g: J q̇ − T ṡ on the constrained rows, zero on free rotations
  Eigen::MatrixXd M;                     ///< N × N
  Eigen::VectorXd h;                     ///< N: C q̇ + g
  Eigen::Matrix<double, 6, 6> M_o;       ///< object at C, world axes
  Eigen::Matrix<double, 6, 1> h_o;       ///< [−m g; ω × I ω]
  TaskJacobian task;                     ///< T (g × n_s) and Ṫṡ
  TaskForceBasis forces;                 ///< Y_A, Y_R
  Eigen::VectorXd slip;                  ///< f: each sliding contact's slip u (task-frame tangent axes, m/s)
  Eigen::MatrixXd friction_map;          ///< f × n_s: Φ(u), block diagonal φ(u_i) (λ_RF = Φ λ_RP)

  // Results (generalContactForwardDynamics, reducedTaskDynamics).
  Eigen::VectorXd ddq;                   ///< N
  Eigen::Matrix<double, 6, 1> dV_WC;     ///< [a_C; α], world axes
  Eigen::VectorXd s_F_ddot;              ///< f
  Eigen::VectorXd s_K_ddot;              ///< k
  Eigen::VectorXd F;                     ///< g: each end-effector's force on the object, in its components
  Eigen::VectorXd lambda_A;              ///< 6: the object's net wrench at C
  Eigen::VectorXd lambda_RF;             ///< f: friction, tangential, on the object
  Eigen::VectorXd lambda_RP;             ///< n_s: normal forces, > 0 pushing into the object
  Eigen::VectorXd lambda_I;              ///< 6 n_rigid − 6: internal forces among the rigid contacts

  Eigen::MatrixXd full_matrix;           ///< the full-coordinate system's matrix
  Eigen::VectorXd full_rhs;
  Eigen::PartialPivLU<Eigen::MatrixXd> full_lu;
};

/// Robots' kinematics and dynamics, the object's terms, T, Ṫṡ, Y_A, Y_R and the slips at `state`.
/// InputError naming the contact when a sliding contact has left its patch.
void updateGeneralContactTerms(const GeneralContactModel& model, GeneralContactData& data, const GeneralContactState& state);

/// The full-coordinate forward dynamics (header comment) from the terms of the last update: fills
/// ddq, dV_WC, s_F_ddot, s_K_ddot, F and the λ's. NumericalError when the system is singular.
void solveGeneralContactForwardDynamics(const GeneralContactModel& model, GeneralContactData& data, const Eigen::VectorXd& tau,
                                        const ConstraintStabilization& stabilization = {});
/// updateGeneralContactTerms, then solveGeneralContactForwardDynamics.
void generalContactForwardDynamics(const GeneralContactModel& model, GeneralContactData& data,
                                   const GeneralContactState& state, const Eigen::VectorXd& tau,
                                   const ConstraintStabilization& stabilization = {});

/// Eqs. 8–9 from the terms of the last update, as matrices: x = Q⁻¹ (m + J M⁻¹ τ),
/// x̂ = Q̂⁻¹ (m̂ + J M⁻¹ τ), with the unknowns' layout [λ_A or s̈_LD (6) | λ_RP | λ_I | s̈_F | s̈_K].
struct ReducedTaskDynamics {
  Eigen::MatrixXd Q, Q_hat;      ///< g × g
  Eigen::VectorXd m, m_hat;      ///< g
  Eigen::MatrixXd J_M_inverse;   ///< g × N: J M⁻¹, the input map
  int normal_offset = 6, internal_offset = 6, friction_offset = 6, kinematic_offset = 6;
};
/// InputError naming the robot that has fewer joints than its contact's components; NumericalError
/// naming Q or Q̂ — and the robot, when one is at a singular configuration — when either is singular.
ReducedTaskDynamics reducedTaskDynamics(const GeneralContactModel& model, GeneralContactData& data);

/// Solves eq. 9 for the motion under τ and fills data's results from it (q̈ from the robots'
/// dynamics): the task-coordinate counterpart of solveGeneralContactForwardDynamics.
void solveReducedTaskDynamics(const GeneralContactModel& model, GeneralContactData& data, const ReducedTaskDynamics& reduced,
                              const Eigen::VectorXd& tau);

/// Kinetic and potential energy (potential zero at each robot's base and at the world origin).
SystemEnergy generalContactEnergy(const GeneralContactModel& model, GeneralContactData& data, const GeneralContactState& state);

/// Power the friction dissipates, Σ λ_RF,i · u_i (W, ≥ 0 for compressive normal forces).
double frictionPower(const GeneralContactData& data);

/// The sliding contact with the least normal force and that force (N), from the last solve; −1
/// and +∞ without sliding contacts. A negative force means the tool would have to pull.
std::pair<int, double> weakestNormalForce(const GeneralContactModel& model, const GeneralContactData& data);

}  // namespace coopdyn
