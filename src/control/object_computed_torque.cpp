#include "coopdyn/control/object_computed_torque.hpp"

#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/cooperative/internal_forces.hpp"

namespace coopdyn {

ObjectComputedTorqueController::ObjectComputedTorqueController(const CooperativeModel& model,
                                                               const ObjectTrajectory& reference,
                                                               const SqueezeProfile& squeeze, const ObjectGains& gains,
                                                               const PostureTask& posture)
    : model_(model), cdata_(model_), ddata_(model_), reference_(reference), squeeze_(squeeze), gains_(gains),
      pose_robot_(poseReferenceRobot(model_)), accelerations_(model_, "object computed-torque", posture), motion_(model_) {
  demandValidGains(gains_);
  const int N = model_.nv(), K = model_.numContactComponents(), d = model_.objectDof();
  weights_ = Eigen::VectorXd::Ones(N);
  W_pinv_ = Eigen::MatrixXd::Zero(K, d);
  unit_squeeze_ = squeezeTowardsCentre(model_, 1.0);
  squeeze_force_ = Eigen::VectorXd::Zero(K);
  scratch_ = CooperativeModel::ObjectVector::Zero(d);
}

void ObjectComputedTorqueController::update(const Measurement& measurement, Eigen::VectorXd& tau) {
  COOPDYN_DEMAND(tau.size() == model_.nv(), expectedGot("torques (size)", model_.nv(), tau.size()));
  const double t = measurement.time;
  estimateState(model_, cdata_, pose_robot_, measurement, motion_.state);
  updateClosedChainKinematics(model_, cdata_, motion_.state);

  // V̇* from the PD law; q̈* on the closed chain.
  const ObjectMotion desired = reference_.motionAt(model_.object().com_O, t);
  motion_.dV_WC = objectAccelerationCommand(gains_, desired, motion_.state.X_WO, motion_.state.V_WC,
                                            model_.object().com_O);
  scratch_ = model_.objectComponents(motion_.dV_WC);
  motion_.dV_WC = model_.fromObjectComponents(scratch_);
  accelerations_.solve(model_, cdata_, t, motion_.state, scratch_, motion_.ddq);

  // The load, shared by minimum torque norm; the squeeze along (1 − W⁺ W).
  updateDynamicLoads(model_, cdata_, ddata_, motion_);
  distributeLoad(model_, cdata_, ddata_, weights_);
  updateLoadCarryingMap(cdata_.W, InternalForceChoice::kOrthogonal, Eigen::MatrixXd(), W_pinv_);
  squeeze_force_ = squeeze_.valueAt(t) * unit_squeeze_;
  scratch_.noalias() = cdata_.W * squeeze_force_;
  squeeze_force_.noalias() -= W_pinv_ * scratch_;
  tau = ddata_.tau;
  tau.noalias() += cdata_.A.transpose() * squeeze_force_;
}

}  // namespace coopdyn
