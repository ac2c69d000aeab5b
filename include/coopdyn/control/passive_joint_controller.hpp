// Cooperative arms with passive joints (Tinós & Terra, 003_*; derivation in docs/control.md):
// m arms rigidly holding one object, n_a actuated and n_p passive joints among them.
//
// Kinematics (eqs. 7–15). Each arm alone gives the object's velocity, ẋ_o = D_i q̇_i with
// D_i = W_i⁻ᵀ A_i (its rigid grasp). Summed, m ẋ_o = D_a q̇_a + D_p q̇_p (8); alternated,
//   Σ (−1)^{i+1} D_i q̇_i = R_a q̇_a + R_p q̇_p = 0 (m even, 10)  or  ẋ_o (m odd, 12),
// so q̇_p = P q̇_a with P = −R_p^# R_a (even) or R_p^# (Q − R_a) (odd), and ẋ_o = Q q̇_a with
//   Q = (D_a − D_p R_p^# R_a) / m                         (m even, 14)
//   Q = (m 1 − D_p R_p^#)⁻¹ (D_a − D_p R_p^# R_a)         (m odd, 15),   R_p^# = (R_pᵀ R_p)⁻¹ R_pᵀ.
//
// Control (eqs. 20–31). τ_a = τ_m + τ_g + τ_s on the actuated joints, nothing on the passive ones:
//   τ_m = Qᵀ (K_v Δẋ_o + K_p Δx_o)                           (21)
//   τ_g = g_a + Pᵀ g_p + Qᵀ b_o                               (22, 23; docs/control.md on the sign)
//   τ_s = D_aᵀ γ_s,   γ̄_s = h_os,d + K_i ∫ (h_os,d − h_os) dt   (25, 26)
// with the squeeze h_os the internal part of the arms' wrenches at the object's centre of mass.
// Each passive joint j of arm f forbids one squeeze component: D_fjᵀ γ_sf = 0 (27); that component
// is computed from the others (30), chosen where D_fj is largest — with several passive joints,
// the n_p components a column-pivoted QR of the constraints picks first.
//
// Redundant arms (n_f > k_f, docs/control.md, "Redundant arms"). Torques N̄_fᵀ x, with the
// dynamically consistent projector N̄_fᵀ = 1 − A_fᵀ (A_f M_f⁻¹ A_fᵀ)⁻¹ A_f M_f⁻¹, accelerate arm f's
// self-motion only: they change neither the object's motion nor any contact force. The law adds
// N̄_fᵀ M_f y_f, the posture task, on each redundant arm whose joints are all actuated. An arm with
// a passive (or failed) joint gets none: its only self-motion torque would have to be zero there
// too, and handing the joint's torque to the self-motion instead of to a squeeze component leaves
// zero dynamics that run away in milliseconds under a static load (docs/control.md).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "coopdyn/control/controller.hpp"
#include "coopdyn/control/squeeze_reference.hpp"
#include "coopdyn/simulation/simulate.hpp"

namespace coopdyn {

/// Q, P and the arms' Jacobians for one split of the joints into actuated and passive.
struct PassiveJointKinematics {
  std::vector<int> actuated;  ///< n_a stacked joint indices, increasing
  std::vector<int> passive;   ///< n_p stacked joint indices, increasing
  Eigen::MatrixXd D;          ///< k × N: [D_1 … D_m], D_i = W_i⁻ᵀ A_i
  Eigen::MatrixXd Q;          ///< k × n_a: ẋ_o = Q q̇_a (eqs. 14, 15)
  Eigen::MatrixXd P;          ///< n_p × n_a: q̇_p = P q̇_a

  // Workspace of updatePassiveJointKinematics.
  Eigen::MatrixXd D_a, D_p;     ///< k × n_a, k × n_p: D's actuated and passive columns
  Eigen::MatrixXd R_a, R_p;     ///< k × n_a, k × n_p: R = [D_1, −D_2, D_3, …]'s
  Eigen::MatrixXd R_p_pinv;     ///< n_p × k: R_p^#
  Eigen::MatrixXd R_p_pinv_R_a; ///< n_p × n_a
  Eigen::MatrixXd scratch;      ///< k × n_a
  Eigen::MatrixXd gram;         ///< n_p × n_p: R_pᵀ R_p
  Eigen::LLT<Eigen::MatrixXd> gram_llt;

  /// Sized for the model and this split; InputError naming the passive joints unless n_a ≥ k
  /// (the object's degrees of freedom) and every grasp is rigid.
  PassiveJointKinematics(const CooperativeModel& model, std::vector<int> passive_joints);
};

/// Fills D, Q, P from data's grasp matrices (updateClosedChainKinematics). Throws NumericalError
/// naming the passive joints when R_p loses column rank (they cannot be driven through the object
/// here) or, for an odd number of arms, m 1 − D_p R_p^# is singular. Allocation-free.
void updatePassiveJointKinematics(const CooperativeModel& model, const CooperativeData& data,
                                  PassiveJointKinematics& kinematics);

/// The squeeze: each arm's wrench at the object's centre of mass (robot on object, world axes,
/// object coordinates) minus the mean of them, s_i = W_i F_i − (1/m) Σ_j W_j F_j (Wen &
/// Kreutz-Delgado's orthogonal split at C). Written as s (m·d). Allocation-free.
void squeezeAtCentre(const CooperativeModel& model, const CooperativeData& data, const Eigen::VectorXd& F,
                     Eigen::VectorXd& s);

/// "n_z": the component of squeeze coordinate c (arm c / d, component c % d): f_x, f_y, n_z
/// for a planar object, f_x … n_z for a spatial one.
const char* squeezeComponentSymbol(const CooperativeModel& model, int coordinate);
/// "robot 'left' n_z": the name of squeeze coordinate c.
std::string squeezeComponentName(const CooperativeModel& model, int coordinate);

struct PassiveJointControllerSettings {
  ObjectGains gains;          ///< K_p (stiffness) and K_v (damping), position and orientation
  double squeeze_integral = 0;  ///< K_i (1/s)
  std::vector<JointFault> faults;  ///< actuators that fail during the run (the controller is told at once)
  PostureTask posture;        ///< the self-motion of redundant arms (ignored without one)
};

class PassiveJointController final : public Controller {
 public:
  /// The object tracks `reference`; the controlled squeeze components follow `squeeze`
  /// (squeezeTowardsCentre's internal part). InputError for a system the method cannot drive;
  /// ContractError for invalid gains.
  PassiveJointController(const CooperativeModel& model, const ObjectTrajectory& reference, const SqueezeProfile& squeeze,
                         const PassiveJointControllerSettings& settings);

  /// Allocation-free but at the update a fault first takes effect (the joints split anew).
  void update(const Measurement& measurement, Eigen::VectorXd& tau) override;

  const CooperativeModel& model() const { return model_; }
  const PassiveJointKinematics& kinematics() const { return kinematics_; }
  /// The squeeze coordinates of arms 1 … m−1 (m·d − d; the last arm's is minus their sum) left
  /// uncontrolled by the passive joints, from the last update.
  const std::vector<int>& uncontrolledSqueeze() const { return uncontrolled_; }
  /// When the split changed: (time, uncontrolled squeeze coordinates) from that time on.
  const std::vector<std::pair<double, std::vector<int>>>& splitHistory() const { return history_; }
  /// The squeeze commanded at the last update, γ_s (m·d).
  const Eigen::VectorXd& squeezeCommand() const { return squeeze_command_; }

 private:
  // A redundant arm's posture torque N̄_fᵀ M_f y_f, and its workspace.
  struct SelfMotion {
    int robot = 0;
    Eigen::MatrixXd M;        ///< n × n: M_f
    Eigen::MatrixXd L;        ///< n × n: its Cholesky factor
    Eigen::MatrixXd Minv_At;  ///< n × k: M_f⁻¹ A_fᵀ
    Eigen::MatrixXd G;        ///< k × k: A_f M_f⁻¹ A_fᵀ, then its Cholesky factor
    Eigen::VectorXd x, u;     ///< n, k: the torque and G⁻¹ A_f M_f⁻¹ x
    Eigen::VectorXd y;        ///< n: the posture task's acceleration
  };
  void split(const std::vector<int>& passive, double t);
  void addPostureTorque(SelfMotion& arm, double t, Eigen::VectorXd& tau);
  void chooseUncontrolledSqueeze();
  void squeezeConstraints();

  CooperativeModel model_;
  CooperativeData data_;
  ObjectTrajectory reference_;
  SqueezeProfile squeeze_;
  PassiveJointControllerSettings settings_;
  int pose_robot_;
  std::vector<int> model_passive_;  ///< the model's passive joints (without the faults)
  PassiveJointKinematics kinematics_;
  CooperativeState state_;

  std::vector<SelfMotion> self_motion_;  ///< one per redundant arm
  std::vector<int> uncontrolled_;  ///< n_p squeeze coordinates computed from the others (eq. 30)
  std::vector<int> controlled_;    ///< the rest of the (m−1)·d
  std::vector<std::pair<double, std::vector<int>>> history_;
  Eigen::VectorXd gravity_;          ///< N: every arm's g
  Eigen::VectorXd unit_squeeze_;     ///< K: a 1 N squeeze's contact components
  Eigen::VectorXd contact_;          ///< K: scratch contact components
  Eigen::VectorXd squeeze_desired_;  ///< m·d: h_os,d
  Eigen::VectorXd squeeze_measured_; ///< m·d: h_os from the wrist sensors
  Eigen::VectorXd squeeze_integral_; ///< m·d: ∫ (h_os,d − h_os) dt
  Eigen::VectorXd squeeze_command_;  ///< m·d: γ_s
  Eigen::MatrixXd constraints_;      ///< n_p × (m−1)·d: D_fjᵀ γ_sf = 0 in the free coordinates
  Eigen::MatrixXd constraints_uncontrolled_;  ///< n_p × n_p: C_U, the uncontrolled components' columns
  Eigen::PartialPivLU<Eigen::MatrixXd> uncontrolled_lu_;  ///< of the uncontrolled columns
  Eigen::VectorXd rhs_p_, solution_p_;  ///< n_p
  Eigen::VectorXd tau_a_;            ///< n_a
  double last_time_ = 0;
  bool started_ = false;
};

}  // namespace coopdyn
