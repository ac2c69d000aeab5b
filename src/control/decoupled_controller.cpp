#include "coopdyn/control/decoupled_controller.hpp"

#include <Eigen/Cholesky>

#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_dynamics.hpp"

namespace coopdyn {

void measuredContactComponents(const CooperativeModel& model, const Measurement& measurement, Eigen::VectorXd& F) {
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& B = model.wrenchBasis(i);
    F.segment(model.contactOffset(i), B.cols()).noalias() =
        B.transpose() * measurement.wrench[static_cast<std::size_t>(i)].toVector();
  }
}

DecoupledController::DecoupledController(const CooperativeModel& model, const ObjectTrajectory& reference,
                                         const SqueezeProfile& squeeze, const DecoupledControllerSettings& settings)
    : model_(model), data_(model_), reference_(reference), squeeze_(squeeze), settings_(settings),
      pose_robot_(poseReferenceRobot(model_)), accelerations_(model_, "decoupled", settings.posture) {
  demandValidGains(settings_.gains);
  COOPDYN_DEMAND(std::isfinite(settings_.internal_force_integral) && settings_.internal_force_integral >= 0,
                 "the internal-force integral gain must be finite and ≥ 0");
  const int N = model_.nv(), K = model_.numContactComponents(), d = model_.objectDof();
  if (settings_.internal_forces == InternalForceChoice::kWeighted) {
    const Eigen::MatrixXd& Q = settings_.internal_force_weight;
    COOPDYN_DEMAND(Q.rows() == K && Q.cols() == K, expectedGot("rows and columns of the internal-force weight", K, Q.rows()));
    const Eigen::LLT<Eigen::MatrixXd> llt(Q);
    COOPDYN_DEMAND(llt.info() == Eigen::Success, "the internal-force weight must be positive definite");
    weight_inverse_ = llt.solve(Eigen::MatrixXd::Identity(K, K));
  }
  state_.q = state_.v = Eigen::VectorXd::Zero(N);
  Phi_ = Eigen::MatrixXd::Zero(K, d);
  unit_squeeze_ = squeezeTowardsCentre(model_, 1.0);
  force_error_ = force_integral_ = internal_command_ = contact_command_ = Eigen::VectorXd::Zero(K);
  ddq_ = Eigen::VectorXd::Zero(N);
  acceleration_command_ = object_wrench_ = CooperativeModel::ObjectVector::Zero(d);
}

void DecoupledController::projectInternal(Eigen::VectorXd& x) {
  object_wrench_.noalias() = data_.W * x;  // scratch: W x
  x.noalias() -= Phi_ * object_wrench_;
}

void DecoupledController::update(const Measurement& measurement, Eigen::VectorXd& tau) {
  COOPDYN_DEMAND(tau.size() == model_.nv(), expectedGot("torques (size)", model_.nv(), tau.size()));
  const double t = measurement.time;
  estimateState(model_, data_, pose_robot_, measurement, state_);
  updateClosedChainTerms(model_, data_, state_);
  updateLoadCarryingMap(data_.W, settings_.internal_forces, weight_inverse_, Phi_);

  // τ_ν* = V̇_d + K_d (V_d − V) + K_p e, on SO(3) (4.69).
  const ObjectMotion desired = reference_.motionAt(model_.object().com_O, t);
  acceleration_command_ = model_.objectComponents(
      objectAccelerationCommand(settings_.gains, desired, state_.X_WO, state_.V_WC, model_.object().com_O));

  // Ψ τ_e* = (1 − Φ W)(F_d + K_I ∫ (1 − Φ W)(F_d − F_measured) dt), F_d the squeeze reference's
  // contact components: the internal force commanded, in contact components rather than in e's
  // coordinates, so that the integral means the same thing at every instant.
  internal_command_ = squeeze_.valueAt(t) * unit_squeeze_;
  measuredContactComponents(model_, measurement, force_error_);
  force_error_ = internal_command_ - force_error_;
  projectInternal(force_error_);
  if (started_) force_integral_ += (t - last_time_) * force_error_;
  internal_command_ += settings_.internal_force_integral * force_integral_;
  projectInternal(internal_command_);
  started_ = true;
  last_time_ = t;

  // q̈* = Γ τ_ν* − (T Ȧ + Γ Ḃ) Γ ν (4.60), robot by robot, a redundant arm's self-motion
  // following its posture task.
  accelerations_.solve(model_, data_, t, state_, acceleration_command_, ddq_);

  // τ = τ_p + τ_s = M q̈* + h + Aᵀ (Φ Y* + Ψ τ_e*), Y* = M_o τ_ν* + h_o (4.66–4.68).
  object_wrench_ = model_.objectComponents(data_.h_o);
  object_wrench_.noalias() += model_.objectBlock(data_.M_o) * acceleration_command_;
  contact_command_ = internal_command_;
  contact_command_.noalias() += Phi_ * object_wrench_;
  tau = data_.h;
  for (int i = 0; i < model_.numRobots(); ++i) {
    const int n = model_.robot(i).model.nv(), offset = model_.jointOffset(i);
    tau.segment(offset, n).noalias() += data_.M.block(offset, offset, n, n) * ddq_.segment(offset, n);
  }
  tau.noalias() += data_.A.transpose() * contact_command_;
}

}  // namespace coopdyn
