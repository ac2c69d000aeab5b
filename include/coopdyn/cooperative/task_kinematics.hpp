// Mattone & De Luca's task variables (002_*, eqs. 2–4, 11–14): the object's pose s_LD, the
// surface coordinates s_F of each sliding contact (friction variables) and the end-effector
// rotations a sliding contact leaves free (kinematic variables s_K), and the map T = [T_D T_F T_K]
// from their rates to the end-effectors' velocity components, v = T ṡ, with Ṫ ṡ exact.
//
// Rates: ṡ = [V_WC (6: velocity of C, angular velocity; world axes); ṡ_F (Σ f_i); ṡ_K (Σ k_i)].
// A rigid contact i: v_i = [v_C + ω × r_G; ω], r_G = p_G − p_C:
//   T_D,i = [1, −[r_G]×; 0, 1],   Ṫ_i ṡ = [ω × (ω × r_G); 0].
// A sliding contact i (the end-effector's origin on a surface patch at s_F,i; rotations free):
//   v_p = v_C + ω × ρ + R_WO J_r ṡ_F,i,   ρ = p − p_C,   the free rotation rates ṡ_K,i = S_ω,i ω_E,
//   Ṫ_i ṡ = [ω × (ω × ρ) + 2 ω × (R_WO J_r ṡ_F,i) + R_WO a_r; 0].
// (The paper's kinematic variables are absolute: the SCARA's heading about the fixed z axis.)
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/surface.hpp"
#include "coopdyn/spatial/spatial.hpp"

namespace coopdyn {

/// Friction where a contact slides (eq. 17 and Coulomb's law): the tangential force on the object
/// per newton of normal force, λ_RF = λ_RP φ(u), as a function of the slip u — the tool's velocity
/// relative to the surface in the task frame's tangent axes (m/s; ṡ_F on arc-length patches).
/// On the object it points along the slip (the tool drags the surface along); on the tool against it.
struct SlidingFriction {
  enum class Law {
    kViscous,  ///< φ(u) = K_F u (eq. 17)
    kCoulomb   ///< φ(u) = μ u / √(|u|² + ε²): |λ_RF| < μ λ_RP, against the slip, smoothed below ε
  };
  Law law = Law::kViscous;
  Eigen::Matrix2d K_F = Eigen::Matrix2d::Zero();  ///< s/m (viscous)
  double mu = 0;                                  ///< Coulomb coefficient
  double slip_tolerance = 1e-4;                   ///< ε (m/s): below it Coulomb friction grows linearly with the slip

  static SlidingFriction viscous(const Eigen::Matrix2d& K_F);
  static SlidingFriction coulomb(double mu, double slip_tolerance = 1e-4);
  Eigen::Vector2d perNormalForce(const Eigen::Vector2d& slip) const;  ///< φ(u)
};

/// How one end-effector meets the object, in task terms.
struct TaskContact {
  enum class Kind {
    kRigid,   ///< fixed to the object at X_OG: six components, no variables of its own
    kSliding  ///< its origin stays on `surface` (f = 2 friction variables); its rotations are free
  };
  Kind kind = Kind::kRigid;
  Transform X_OG;                          ///< rigid: the grasp frame in O
  std::shared_ptr<const Surface> surface;  ///< sliding: the patch, in O
  /// Sliding: the world axes about which the end-effector can turn (k_i × 3, orthonormal rows),
  /// each a kinematic variable: a SCARA's [0 0 1], a six-axis arm's identity; none for a pointer
  /// that cannot turn. The end-effector's components are then [v (3); S_ω ω_E (k_i)].
  Eigen::Matrix<double, Eigen::Dynamic, 3> free_rotations;
  SlidingFriction friction;  ///< sliding: the friction law (none by default)
  /// ‖S Sᵀ − 1‖ below which free-rotation rows count as orthonormal: the loader and the model both.
  static constexpr double kOrthonormalTolerance = 1e-9;

  static TaskContact rigid(const Transform& X_OG);
  static TaskContact sliding(std::shared_ptr<const Surface> surface, Eigen::Matrix<double, Eigen::Dynamic, 3> free_rotations,
                             const SlidingFriction& friction = {});

  int components() const;         ///< g_i: 6 (rigid) or 3 + k_i (sliding)
  int frictionVariables() const;  ///< f_i: 0 or 2
  int kinematicVariables() const; ///< k_i
};

/// Where the task variables stand: the object's pose and twist, each sliding contact's surface
/// coordinates and their rates (2 per sliding contact, in contact order).
struct TaskState {
  Transform X_WO;
  Motion V_WC = Motion::Zero();
  Eigen::VectorXd s_F;
  Eigen::VectorXd s_F_dot;
};

/// T (g × n_s, n_s = 6 + f + k, columns [s_LD | s_F | s_K]) and Ṫ ṡ (g), rows contact by contact.
/// InputError naming the contact when a sliding contact has left its patch.
struct TaskJacobian {
  Eigen::MatrixXd T;
  Eigen::VectorXd T_dot_s_dot;
  int friction_offset = 6;   ///< first column of T_F
  int kinematic_offset = 6;  ///< first column of T_K
};
TaskJacobian taskJacobian(const std::vector<TaskContact>& contacts, const Eigen::Vector3d& com_O, const TaskState& state);
/// The same into J, allocation-free once J has its sizes.
void taskJacobian(const std::vector<TaskContact>& contacts, const Eigen::Vector3d& com_O, const TaskState& state,
                  TaskJacobian& J);

/// Where each contact is in the world: a rigid grasp's frame, a sliding contact's point with
/// the surface's task frame (X, Y tangent, Z into the object).
std::vector<Transform> taskContactFrames(const std::vector<TaskContact>& contacts, const TaskState& state);
/// The same into frames, allocation-free once it has one per contact.
void taskContactFrames(const std::vector<TaskContact>& contacts, const TaskState& state, std::vector<Transform>& frames);

/// The contact forces F (g: each end-effector's force on the object, in T's components, world
/// axes) split as F = Y_A λ_A + Y_R λ_R (eqs. 15–16):
/// - λ_A (6) = [f; n], the object's net wrench at C, carried by the rigid contacts alone (the
///   paper's platform);
/// - λ_R = [λ_RF (2 per sliding contact) | λ_RP (1 per sliding contact) | λ_I]: each sliding
///   contact's force in its surface's task frame — tangential (friction) and normal, positive
///   pushing into the object — balanced through the rigid contacts, then the internal forces
///   among the rigid contacts (6 n_rigid − 6 of them).
/// Where the split is not unique (several rigid contacts) λ_A goes the way of least
/// Σ |f|² + |n|²/L², L the rigid contacts' RMS distance from C, and each internal mode is a unit
/// force (1 N) or moment (L N m) at a rigid contact j ≥ 2 balanced through the first: L scales
/// with the cell, so λ does not depend on the unit of length (a Euclidean pseudo-inverse on
/// [f; n] would mix N and N m).
struct TaskForceBasis {
  Eigen::MatrixXd Y_A;   ///< g × 6
  Eigen::MatrixXd Y_R;   ///< g × (3 n_sliding + 6 n_rigid − 6)
  int friction_columns = 0, normal_columns = 0, internal_columns = 0;
  double characteristic_length = 1;  ///< L (m)
};
/// InputError unless at least one contact is rigid.
TaskForceBasis taskForceBasis(const std::vector<TaskContact>& contacts, const Eigen::Vector3d& com_O, const TaskState& state,
                              const TaskJacobian& jacobian);
/// The same into basis, allocation-free once it has its sizes.
void taskForceBasis(const std::vector<TaskContact>& contacts, const Eigen::Vector3d& com_O, const TaskState& state,
                    const TaskJacobian& jacobian, TaskForceBasis& basis);
/// λ_I of an internal force F_I = Y_I λ_I (g components): Y_I's columns for the rigid contact j ≥ 2
/// are a unit force (1 N) or moment (L N m) at j, balanced at the first rigid contact, so λ_I is
/// read off each such contact's components, its moments over L.
void internalForceCoordinates(const std::vector<TaskContact>& contacts, const TaskForceBasis& basis,
                              const Eigen::Ref<const Eigen::VectorXd>& F_internal, Eigen::Ref<Eigen::VectorXd> lambda_I);

/// The structure eqs. 15–16 require, as numbers: ‖T_Kᵀ Y‖ and ‖[T_D T_K]ᵀ Y_R‖ (zero: no force on
/// the free rotations, the reactions do no work on the object or on them) and the smallest
/// singular values of T_Dᵀ Y_A and T_Fᵀ Y_RF (nonzero: λ_A moves the object, friction works on s_F).
struct TaskStructure {
  double kinematic_force = 0;
  double reaction_work = 0;
  double active_margin = 0;
  double friction_margin = 0;
  /// The residuals below `tolerance` and both margins above it.
  bool ok(double tolerance = 1e-9) const;
};
TaskStructure checkTaskStructure(const TaskJacobian& jacobian, const TaskForceBasis& basis);

}  // namespace coopdyn
