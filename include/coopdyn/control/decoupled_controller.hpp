// Unseren's decoupled position / internal-force controller (001_*, eqs. 4.52–4.69; derivation
// in docs/control.md). In the pseudovelocities ν = B q̇ — here the object's twist V at its
// centre of mass, so B = Φᵀ A and U = [A_e; B] = [Ψ Φ]ᵀ A — the reduced-order model is
//   Γᵀ D Γ ν̇ = Γᵀ [τ − C − H_v − (H_m − D (T Ȧ + Γ Ḃ)) Γ ν]          (4.64)
// and the controller τ = τ_p + τ_s with
//   τ_p = C + H_v + (H_m − D (T Ȧ + Γ Ḃ)) Γ ν,   τ_s = A_eᵀ τ_e* + D Γ τ_ν*  (4.66–4.68)
// gives, with a model equal to the plant, ν̇ = τ_ν* and e = τ_e* (4.69): the object's motion and
// the internal forces are controlled independently. With A square per robot this is computed as
//   q̈* = Γ τ_ν* − (T Ȧ + Γ Ḃ) Γ ν        (A_i q̈*_i = W_iᵀ τ_ν* − γ_i)
//   τ  = M q̈* + h + Aᵀ (Φ (M_o τ_ν* + h_o) + Ψ τ_e*),
// the same torques without forming D, T, Γ (docs/control.md shows the identity; a test checks it
// against the literal formula).
#pragma once

#include "coopdyn/control/controller.hpp"
#include "coopdyn/control/squeeze_reference.hpp"
#include "coopdyn/cooperative/internal_forces.hpp"

namespace coopdyn {

struct DecoupledControllerSettings {
  ObjectGains gains;                   ///< τ_ν*: PD on the object's pose, plus the reference's acceleration
  double internal_force_integral = 0;  ///< K_I (1/s): τ_e* = e_d + K_I ∫ (e_d − e) dt
  InternalForceChoice internal_forces = InternalForceChoice::kOrthogonal;  ///< how e parametrizes null(W)
  Eigen::MatrixXd internal_force_weight;  ///< K × K, positive definite, with kWeighted
  PostureTask posture;                    ///< the self-motion of redundant arms (ignored without one)
};

class DecoupledController final : public Controller {
 public:
  /// `model` is the controller's model of the cell (it may differ from the plant's: a wrong object
  /// mass); the object tracks `reference` and the grasps hold `squeeze` (squeezeTowardsCentre).
  /// InputError unless each robot's joints are all actuated and at least as many as its grasp
  /// constrains, and one grasp is rigid; ContractError for invalid gains, weight or posture. A
  /// redundant arm's self-motion follows settings.posture in the null space of its closure, which
  /// leaves the object's motion and the internal forces as they are (docs/control.md).
  DecoupledController(const CooperativeModel& model, const ObjectTrajectory& reference, const SqueezeProfile& squeeze,
                      const DecoupledControllerSettings& settings);

  /// Allocation-free.
  void update(const Measurement& measurement, Eigen::VectorXd& tau) override;

  const CooperativeModel& model() const { return model_; }
  /// After an update: τ_ν*, the object's commanded acceleration (d object coordinates of [a_C; α]).
  const CooperativeModel::ObjectVector& accelerationCommand() const { return acceleration_command_; }
  /// After an update: Ψ τ_e*, the internal contact wrench commanded (K), parametrization-free.
  const Eigen::VectorXd& internalForceCommand() const { return internal_command_; }
  /// After an update: Φ (K × d), so that 1 − Φ W projects a contact wrench on its internal part.
  const Eigen::MatrixXd& loadCarryingMap() const { return Phi_; }
  /// The state the last update estimated from its reading.
  const CooperativeState& estimatedState() const { return state_; }
  /// After an update: q̈* (N), the joint accelerations commanded.
  const Eigen::VectorXd& jointAccelerationCommand() const { return ddq_; }
  /// After an update: the posture task's y (N), whose null-space part the redundant arms follow.
  const Eigen::VectorXd& postureAcceleration() const { return accelerations_.postureAcceleration(); }

 private:
  // x ← (1 − Φ W) x: the internal part of contact components x (K).
  void projectInternal(Eigen::VectorXd& x);

  CooperativeModel model_;
  CooperativeData data_;
  ObjectTrajectory reference_;
  SqueezeProfile squeeze_;
  DecoupledControllerSettings settings_;
  int pose_robot_;
  ClosedChainAccelerations accelerations_;

  CooperativeState state_;
  Eigen::MatrixXd weight_inverse_;  ///< K × K: Q⁻¹ with kWeighted
  Eigen::MatrixXd Phi_;             ///< K × d
  Eigen::VectorXd unit_squeeze_;    ///< K: the contact components of a 1 N squeeze
  Eigen::VectorXd force_error_;     ///< K: (1 − Φ W)(F_d − F_measured)
  Eigen::VectorXd force_integral_;  ///< K: ∫ force_error dt
  Eigen::VectorXd internal_command_;  ///< K: Ψ τ_e*
  Eigen::VectorXd contact_command_;   ///< K: Φ (M_o τ_ν* + h_o) + Ψ τ_e*
  Eigen::VectorXd ddq_;               ///< N: q̈*
  CooperativeModel::ObjectVector acceleration_command_;  ///< d: τ_ν*
  CooperativeModel::ObjectVector object_wrench_;         ///< d: M_o τ_ν* + h_o (Unseren's Y)
  double last_time_ = 0;
  bool started_ = false;
};

/// The contact components F (K) a reading's wrist wrenches give: F_i = B_iᵀ w_i. Allocation-free.
void measuredContactComponents(const CooperativeModel& model, const Measurement& measurement, Eigen::VectorXd& F);

}  // namespace coopdyn
