// The controller interface, and what the object-level controllers share: the object's state as
// the joints measure it, and the PD law on the object's pose that gives its commanded
// acceleration.
#pragma once

#include <vector>

#include <Eigen/LU>

#include "coopdyn/control/measurement.hpp"
#include "coopdyn/control/trajectory.hpp"

namespace coopdyn {

/// A discrete-time controller: updated at each sampling instant with that instant's reading, in
/// time order; its torques are held until the next one (runClosedLoop). A controller keeps its
/// own state (integrators, its own model and work space); update must not allocate (the hybrid
/// controller's task-model route, for robots with more joints than their contact's components,
/// still does).
class Controller {
 public:
  virtual ~Controller() = default;
  /// Writes the joint torques (N), for the reading at measurement.time.
  virtual void update(const Measurement& measurement, Eigen::VectorXd& tau) = 0;
};

/// PD gains on the object's pose error at its centre of mass: ė = V_d − V, e = [p_d − p; log(R_d Rᵀ)].
struct ObjectGains {
  double position_stiffness = 400;     ///< K_p (1/s²)
  double position_damping = 40;        ///< K_d (1/s)
  double orientation_stiffness = 400;  ///< (1/s²)
  double orientation_damping = 40;     ///< (1/s)
};
/// ContractError for a negative or non-finite gain, naming it.
void demandValidGains(const ObjectGains& gains);

/// The object's commanded acceleration at C, world axes (τ_ν* of Unseren eq. 4.69):
///   [a; α]* = V̇_d + K_d (V_d − V) + K_p [p_d − p; log(R_d Rᵀ)],
/// the orientation error on SO(3) (the rotation vector of R_d Rᵀ), not on Euler angles.
Eigen::Matrix<double, 6, 1> objectAccelerationCommand(const ObjectGains& gains, const ObjectMotion& desired,
                                                      const Transform& X_WO, const Motion& V_WC,
                                                      const Eigen::Vector3d& com_O);

/// The closed chain's state as the sensors give it: the measured q and q̇, and the object's pose
/// and twist through robot `robot`'s rigid grasp (its forward kinematics, X_WO = X_WE X_OGᵀ).
/// Allocation-free.
void estimateState(const CooperativeModel& model, CooperativeData& data, int robot, const Measurement& measurement,
                   CooperativeState& state);

/// The first robot whose grasp is rigid, whose joints tell the object's pose; InputError if none.
int poseReferenceRobot(const CooperativeModel& model);


/// The self-motion of a redundant arm (more joints n_i than its grasp's components k_i), steered
/// in the null space of its closure towards a preferred configuration and away from its joint
/// limits (docs/control.md, "Redundant arms"):
///   y = K_p (q_pref − q) − K_d q̇ + K_l [(δ − (q − q_lo))₊ − (δ − (q_hi − q))₊],   δ = margin (q_hi − q_lo),
/// the limit term acting only within the margin δ of a finite limit.
struct PostureTask {
  /// A new preferred configuration from `time` on (a step of the posture reference).
  struct Change {
    double time = 0;            ///< s
    Eigen::VectorXd preferred;  ///< N
  };
  Eigen::VectorXd preferred;   ///< N: q_pref, every robot's joints stacked (rad or m)
  std::vector<Change> changes; ///< in increasing time
  double stiffness = 25;       ///< K_p (1/s²)
  double damping = 10;         ///< K_d (1/s)
  double limit_margin = 0.1;   ///< δ as a fraction of each joint's range, in [0, 0.5)
  double limit_stiffness = 100;  ///< K_l (1/s²)

  /// q_pref at time t: the last change by then, or `preferred`.
  const Eigen::VectorXd& preferredAt(double t) const;
};
/// ContractError for a negative or non-finite gain, a margin outside [0, 0.5), a preferred
/// configuration of the wrong size (N expected) or not finite, changes out of time order.
void demandValidPosture(const PostureTask& posture, int nv);
/// y_i (n_i) at time t of robot `robot`, whose joints start at `offset` in the stacked q, q̇ and
/// q_pref. Allocation-free.
void postureAcceleration(const PostureTask& posture, double t, const RobotModel& robot, int offset, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& v, Eigen::Ref<Eigen::VectorXd> y);

/// The joint accelerations that give the object a commanded acceleration V̇ on the closed chain,
/// robot by robot from the closure at acceleration level (Unseren 4.47):
///   A_i q̈_i = W_iᵀ V̇ − γ_i.
/// A robot whose A_i is square (as many joints as contact components) has one solution,
/// q̈ = Γ V̇ − (T Ȧ + Γ Ḃ) Γ ν with ν the object's twist (eq. 4.60; docs/control.md). A redundant
/// robot (n_i > k_i) takes the one nearest the posture task's y_i, its self-motion:
///   q̈_i = y_i + A_iᵀ (A_i A_iᵀ)⁻¹ (W_iᵀ V̇ − γ_i − A_i y_i),
/// so that A_i q̈_i is the closure's and (1 − A_i⁺ A_i) q̈_i = (1 − A_i⁺ A_i) y_i.
class ClosedChainAccelerations {
 public:
  /// InputError naming `controller` and the robot unless every robot has at least as many joints
  /// as its grasp's components and every joint is actuated; ContractError for an invalid posture
  /// (its preferred configuration may be empty only when no robot is redundant).
  ClosedChainAccelerations(const CooperativeModel& model, const char* controller, const PostureTask& posture = {});

  /// q̈ (N) from data's kinematics (W, A, γ) at `state` and time t, and V̇ (d, object
  /// coordinates). Throws NumericalError naming the robot whose A_i has lost rank. Allocation-free.
  void solve(const CooperativeModel& model, const CooperativeData& data, double t, const CooperativeState& state,
             const CooperativeModel::ObjectVector& dV, Eigen::VectorXd& ddq);

  /// After a solve: the posture task's y (N; zero on robots that are not redundant).
  const Eigen::VectorXd& postureAcceleration() const { return posture_acceleration_; }

 private:
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  void solveSquare(const CooperativeModel& model, const CooperativeData& data, int i, Eigen::VectorXd& ddq);
  void solveRedundant(const CooperativeModel& model, const CooperativeData& data, double t, const CooperativeState& state,
                      int i, Eigen::VectorXd& ddq);

  PostureTask posture_;
  Eigen::VectorXd rhs_;                   ///< K: W_iᵀ V̇ − γ_i, stacked
  Eigen::VectorXd posture_acceleration_;  ///< N: y
  Eigen::FullPivLU<SmallMatrix> lu_;
  SmallVector robot_rhs_, robot_ddq_;     ///< one robot's right-hand side and solution (k_i)
  Eigen::MatrixXd gram_;                  ///< k_i × k_i: A_i A_iᵀ, then its Cholesky factor
  Eigen::VectorXd correction_;            ///< k_i
};

}  // namespace coopdyn
