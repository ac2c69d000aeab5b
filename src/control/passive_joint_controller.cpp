#include "coopdyn/control/passive_joint_controller.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "common/small_dense.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"
#include "coopdyn/control/decoupled_controller.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"

namespace coopdyn {

namespace {

std::string jointList(const CooperativeModel& model, const std::vector<int>& joints) {
  std::string list;
  for (std::size_t k = 0; k < joints.size(); ++k) list += (k ? ", " : "") + model.jointName(joints[k]);
  return list;
}

void copyColumns(const Eigen::MatrixXd& from, const std::vector<int>& columns, Eigen::MatrixXd& to) {
  for (std::size_t c = 0; c < columns.size(); ++c) to.col(static_cast<Eigen::Index>(c)) = from.col(columns[c]);
}

}  // namespace

PassiveJointKinematics::PassiveJointKinematics(const CooperativeModel& model, std::vector<int> passive_joints)
    : passive(std::move(passive_joints)) {
  std::sort(passive.begin(), passive.end());
  passive.erase(std::unique(passive.begin(), passive.end()), passive.end());
  for (int j = 0; j < model.nv(); ++j) {
    if (!std::binary_search(passive.begin(), passive.end(), j)) actuated.push_back(j);
  }
  const int k = model.objectDof(), n_a = static_cast<int>(actuated.size()), n_p = static_cast<int>(passive.size());
  for (int i = 0; i < model.numRobots(); ++i) {
    if (model.grasp(i).contact != ContactType::kRigid) {
      throw InputError("the passive-joint controller needs every grasp rigid: robot '" + model.robot(i).name + "' holds by " +
                       contactTypeName(model.grasp(i).contact));
    }
  }
  if (n_a < k) {
    throw InputError("the passive joints (" + jointList(model, passive) + ") leave " + std::to_string(n_a) +
                     " actuated joints for the object's " + std::to_string(k) + " degrees of freedom: they cannot be "
                     "driven through the object");
  }
  D = Eigen::MatrixXd::Zero(k, model.nv());
  Q = Eigen::MatrixXd::Zero(k, n_a);
  P = Eigen::MatrixXd::Zero(n_p, n_a);
  D_a = R_a = scratch = Eigen::MatrixXd::Zero(k, n_a);
  D_p = R_p = Eigen::MatrixXd::Zero(k, n_p);
  R_p_pinv = Eigen::MatrixXd::Zero(n_p, k);
  R_p_pinv_R_a = Eigen::MatrixXd::Zero(n_p, n_a);
  gram = Eigen::MatrixXd::Zero(n_p, n_p);
  gram_llt = Eigen::LLT<Eigen::MatrixXd>(n_p);
}

void updatePassiveJointKinematics(const CooperativeModel& model, const CooperativeData& data,
                                  PassiveJointKinematics& kin) {
  using ObjectMatrix = CooperativeModel::ObjectMatrix;
  const int m = model.numRobots(), k = model.objectDof();
  const bool even = m % 2 == 0;
  // D_i = W_i⁻ᵀ A_i: arm i's joints to the object's twist at C, through its rigid grasp.
  for (int i = 0; i < m; ++i) {
    const int n = model.robot(i).model.nv(), offset = model.jointOffset(i), c = model.contactOffset(i);
    const ObjectMatrix W_inverse = Eigen::PartialPivLU<ObjectMatrix>(data.W.block(0, c, k, k)).inverse();
    kin.D.block(0, offset, k, n).noalias() = W_inverse.transpose() * data.A.block(c, offset, k, n);
  }
  copyColumns(kin.D, kin.actuated, kin.D_a);
  copyColumns(kin.D, kin.passive, kin.D_p);
  // R = [D_1, −D_2, D_3, …] (eqs. 9, 11), split like D.
  for (std::size_t c = 0; c < kin.actuated.size(); ++c) {
    const double sign = model.robotOfJoint(kin.actuated[c]) % 2 == 0 ? 1.0 : -1.0;
    kin.R_a.col(static_cast<Eigen::Index>(c)) = sign * kin.D_a.col(static_cast<Eigen::Index>(c));
  }
  for (std::size_t c = 0; c < kin.passive.size(); ++c) {
    const double sign = model.robotOfJoint(kin.passive[c]) % 2 == 0 ? 1.0 : -1.0;
    kin.R_p.col(static_cast<Eigen::Index>(c)) = sign * kin.D_p.col(static_cast<Eigen::Index>(c));
  }
  if (kin.passive.empty()) {
    kin.Q = kin.D_a / m;  // both parities: m ẋ_o = D_a q̇_a
    return;
  }
  // R_p^# = (R_pᵀ R_p)⁻¹ R_pᵀ, refused when R_p loses column rank (its Gram matrix's pivots).
  kin.gram.noalias() = kin.R_p.transpose() * kin.R_p;
  kin.gram_llt.compute(kin.gram);
  const auto pivots = kin.gram_llt.matrixLLT().diagonal();
  if (kin.gram_llt.info() != Eigen::Success || pivots.minCoeff() <= std::sqrt(kRankTolerance) * pivots.maxCoeff()) {
    throw NumericalError("the passive joints (" + jointList(model, kin.passive) + ") cannot be driven through the object "
                         "here: R_p has lost column rank");
  }
  kin.R_p_pinv = kin.R_p.transpose();
  kin.gram_llt.solveInPlace(kin.R_p_pinv);
  kin.R_p_pinv_R_a.noalias() = kin.R_p_pinv * kin.R_a;
  // D_a − D_p R_p^# R_a, then Q by eq. 14 (even) or 15 (odd), and P.
  kin.scratch = kin.D_a;
  kin.scratch.noalias() -= kin.D_p * kin.R_p_pinv_R_a;
  if (even) {
    kin.Q = kin.scratch / m;
    kin.P = -kin.R_p_pinv_R_a;
    return;
  }
  ObjectMatrix lhs = m * ObjectMatrix::Identity(k, k);
  lhs.noalias() -= kin.D_p * kin.R_p_pinv;
  Eigen::FullPivLU<ObjectMatrix> lu(lhs);
  lu.setThreshold(kRankTolerance);
  if (!lu.isInvertible()) {
    throw NumericalError("the passive joints (" + jointList(model, kin.passive) + ") cannot be driven through the object "
                         "here: m 1 − D_p R_p^# is singular");
  }
  kin.Q = lu.solve(kin.scratch);
  kin.scratch = kin.Q - kin.R_a;
  kin.P.noalias() = kin.R_p_pinv * kin.scratch;  // q̇_p = R_p^# (ẋ_o − R_a q̇_a)
}

void squeezeAtCentre(const CooperativeModel& model, const CooperativeData& data, const Eigen::VectorXd& F,
                     Eigen::VectorXd& s) {
  const int m = model.numRobots(), d = model.objectDof();
  CooperativeModel::ObjectVector mean = CooperativeModel::ObjectVector::Zero(d);
  for (int i = 0; i < m; ++i) {
    const int c = model.contactOffset(i), kc = model.contactDimension(i);
    s.segment(i * d, d).noalias() = data.W.block(0, c, d, kc) * F.segment(c, kc);
    mean += s.segment(i * d, d);
  }
  mean /= m;
  for (int i = 0; i < m; ++i) s.segment(i * d, d) -= mean;
}

const char* squeezeComponentSymbol(const CooperativeModel& model, int coordinate) {
  static const char* planar[] = {"f_x", "f_y", "n_z"};
  static const char* spatial[] = {"f_x", "f_y", "f_z", "n_x", "n_y", "n_z"};
  const int d = model.objectDof();
  return d == 3 ? planar[coordinate % d] : spatial[coordinate % d];
}

std::string squeezeComponentName(const CooperativeModel& model, int coordinate) {
  return "robot '" + model.robot(coordinate / model.objectDof()).name + "' " + squeezeComponentSymbol(model, coordinate);
}

PassiveJointController::PassiveJointController(const CooperativeModel& model, const ObjectTrajectory& reference,
                                               const SqueezeProfile& squeeze, const PassiveJointControllerSettings& settings)
    : model_(model), data_(model_), reference_(reference), squeeze_(squeeze), settings_(settings),
      pose_robot_(poseReferenceRobot(model_)), model_passive_(model_.passiveJoints()), kinematics_(model_, model_passive_) {
  demandValidGains(settings_.gains);
  COOPDYN_DEMAND(std::isfinite(settings_.squeeze_integral) && settings_.squeeze_integral >= 0,
                 "the squeeze integral gain must be finite and ≥ 0");
  // Every fault's split must be drivable too: refuse now rather than at the fault.
  std::vector<int> all_passive = model_passive_;
  for (const JointFault& fault : settings_.faults) {
    COOPDYN_DEMAND(fault.joint >= 0 && fault.joint < model_.nv(), expectedGot("a fault's joint below", model_.nv(), fault.joint));
    all_passive.push_back(fault.joint);
  }
  static_cast<void>(PassiveJointKinematics(model_, all_passive));
  const int N = model_.nv(), K = model_.numContactComponents(), md = model_.numRobots() * model_.objectDof();
  for (int i = 0; i < model_.numRobots(); ++i) {
    const int n = model_.robot(i).model.nv(), k = model_.contactDimension(i);
    if (n <= k) continue;
    SelfMotion arm;
    arm.robot = i;
    arm.M = arm.L = Eigen::MatrixXd::Zero(n, n);
    arm.Minv_At = Eigen::MatrixXd::Zero(n, k);
    arm.G = Eigen::MatrixXd::Zero(k, k);
    arm.x = arm.y = Eigen::VectorXd::Zero(n);
    arm.u = Eigen::VectorXd::Zero(k);
    self_motion_.push_back(std::move(arm));
  }
  if (!self_motion_.empty()) demandValidPosture(settings_.posture, N);
  state_.q = state_.v = Eigen::VectorXd::Zero(N);
  gravity_ = Eigen::VectorXd::Zero(N);
  unit_squeeze_ = squeezeTowardsCentre(model_, 1.0);
  contact_ = Eigen::VectorXd::Zero(K);
  squeeze_desired_ = squeeze_measured_ = squeeze_integral_ = squeeze_command_ = Eigen::VectorXd::Zero(md);
  split(model_passive_, 0.0);
}

void PassiveJointController::split(const std::vector<int>& passive, double t) {
  kinematics_ = PassiveJointKinematics(model_, passive);
  const int n_p = static_cast<int>(kinematics_.passive.size()), free = (model_.numRobots() - 1) * model_.objectDof();
  constraints_ = Eigen::MatrixXd::Zero(n_p, free);
  constraints_uncontrolled_ = Eigen::MatrixXd::Zero(n_p, n_p);
  uncontrolled_.clear();
  controlled_.clear();
  uncontrolled_lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_p);
  rhs_p_ = solution_p_ = Eigen::VectorXd::Zero(n_p);
  tau_a_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(kinematics_.actuated.size()));
  history_.push_back({t, {}});
}

void PassiveJointController::squeezeConstraints() {
  // Passive joint j of arm f: D_fjᵀ γ_sf = 0 (27), in the free coordinates γ_1 … γ_{m−1}
  // (γ_m = −Σ of them).
  const int m = model_.numRobots(), d = model_.objectDof();
  constraints_.setZero();
  for (std::size_t r = 0; r < kinematics_.passive.size(); ++r) {
    const int joint = kinematics_.passive[r], f = model_.robotOfJoint(joint);
    const auto column = kinematics_.D.col(joint);
    if (f < m - 1) {
      constraints_.block(static_cast<Eigen::Index>(r), f * d, 1, d) = column.transpose();
    } else {
      for (int b = 0; b < m - 1; ++b) constraints_.block(static_cast<Eigen::Index>(r), b * d, 1, d) = -column.transpose();
    }
  }
}

void PassiveJointController::chooseUncontrolledSqueeze() {
  // The components the constraints weigh most (eq. 30's largest |D_fj[l]|, by column pivoting).
  squeezeConstraints();
  const int n_p = static_cast<int>(constraints_.rows()), free = static_cast<int>(constraints_.cols());
  uncontrolled_.clear();
  controlled_.clear();
  if (n_p > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(constraints_);
    qr.setThreshold(kRankTolerance);
    if (qr.rank() < n_p) {
      throw NumericalError("the passive joints (" + jointList(model_, kinematics_.passive) + ") constrain the same squeeze "
                           "components: their squeeze constraints are dependent");
    }
    for (int c = 0; c < n_p; ++c) uncontrolled_.push_back(qr.colsPermutation().indices()[c]);
    std::sort(uncontrolled_.begin(), uncontrolled_.end());
  }
  for (int c = 0; c < free; ++c) {
    if (!std::binary_search(uncontrolled_.begin(), uncontrolled_.end(), c)) controlled_.push_back(c);
  }
  history_.back().second = uncontrolled_;
}

void PassiveJointController::update(const Measurement& measurement, Eigen::VectorXd& tau) {
  COOPDYN_DEMAND(tau.size() == model_.nv(), expectedGot("torques (size)", model_.nv(), tau.size()));
  const double t = measurement.time;
  const int m = model_.numRobots(), d = model_.objectDof(), free = (m - 1) * d;
  // The split in force at t: the model's passive joints and the faults by then.
  std::size_t failed = 0;
  for (const JointFault& fault : settings_.faults) failed += t >= fault.time ? 1 : 0;
  if (kinematics_.passive.size() != model_passive_.size() + failed) {
    std::vector<int> passive = model_passive_;
    for (const JointFault& fault : settings_.faults) {
      if (t >= fault.time) passive.push_back(fault.joint);
    }
    split(passive, t);
  }
  estimateState(model_, data_, pose_robot_, measurement, state_);
  updateClosedChainKinematics(model_, data_, state_);
  updatePassiveJointKinematics(model_, data_, kinematics_);
  if (controlled_.size() + uncontrolled_.size() != static_cast<std::size_t>(free)) chooseUncontrolledSqueeze();
  for (int i = 0; i < m; ++i) {
    const auto& robot = model_.robot(i);
    const int n = robot.model.nv(), offset = model_.jointOffset(i);
    gravity_.segment(offset, n) = gravityTorques(robot.model, data_.robot[static_cast<std::size_t>(i)], state_.q.segment(offset, n));
  }

  // τ_m = Qᵀ (K_v Δẋ_o + K_p Δx_o) (21), the pose error on SO(3).
  const RigidObject& object = model_.object();
  const ObjectMotion desired = reference_.motionAt(object.com_O, t);
  ObjectMotion no_acceleration = desired;
  no_acceleration.dV_WC.setZero();
  const CooperativeModel::ObjectVector command = model_.objectComponents(
      objectAccelerationCommand(settings_.gains, no_acceleration, state_.X_WO, state_.V_WC, object.com_O));
  // τ_g = g_a + Pᵀ g_p + Qᵀ b_o (22, 23), b_o = [−m g; ω × I ω] at C.
  const Eigen::Matrix3d I_W = state_.X_WO.rotation() * object.inertia_C * state_.X_WO.rotation().transpose();
  Eigen::Matrix<double, 6, 1> bias;
  bias << -object.mass * model_.gravity(), state_.V_WC.angular().cross(I_W * state_.V_WC.angular());
  const CooperativeModel::ObjectVector b_o = model_.objectComponents(bias);
  tau_a_.noalias() = kinematics_.Q.transpose() * (command + b_o);
  for (std::size_t c = 0; c < kinematics_.actuated.size(); ++c) tau_a_[Eigen::Index(c)] += gravity_[kinematics_.actuated[c]];
  for (std::size_t r = 0; r < kinematics_.passive.size(); ++r) {
    tau_a_.noalias() += kinematics_.P.row(Eigen::Index(r)).transpose() * gravity_[kinematics_.passive[r]];
  }

  // γ̄_s = h_os,d + K_i ∫ (h_os,d − h_os) dt (26), from the wrist sensors.
  contact_ = squeeze_.valueAt(t) * unit_squeeze_;
  squeezeAtCentre(model_, data_, contact_, squeeze_desired_);
  measuredContactComponents(model_, measurement, contact_);
  squeezeAtCentre(model_, data_, contact_, squeeze_measured_);
  if (started_) squeeze_integral_ += (t - last_time_) * (squeeze_desired_ - squeeze_measured_);
  started_ = true;
  last_time_ = t;
  squeeze_command_ = squeeze_desired_ + settings_.squeeze_integral * squeeze_integral_;
  // The uncontrolled components from the controlled ones: C_U γ_U = −C_c γ_c (30).
  if (!uncontrolled_.empty()) {
    squeezeConstraints();
    rhs_p_.setZero();
    for (const int c : controlled_) rhs_p_.noalias() -= constraints_.col(c) * squeeze_command_[c];
    for (std::size_t u = 0; u < uncontrolled_.size(); ++u) {
      constraints_uncontrolled_.col(Eigen::Index(u)) = constraints_.col(uncontrolled_[u]);
    }
    uncontrolled_lu_.compute(constraints_uncontrolled_);
    solution_p_.noalias() = uncontrolled_lu_.solve(rhs_p_);
    if (!solution_p_.allFinite()) throw NumericalError("the uncontrolled squeeze components cannot be solved for");
    for (std::size_t u = 0; u < uncontrolled_.size(); ++u) squeeze_command_[uncontrolled_[u]] = solution_p_[Eigen::Index(u)];
  }
  squeeze_command_.segment(free, d) = -squeeze_command_.head(free).reshaped(d, m - 1).rowwise().sum();

  // τ_s = Dᵀ γ_s arm by arm (25), then the actuated joints' τ_a = τ_m + τ_g + τ_s (31).
  tau.setZero();
  for (int i = 0; i < m; ++i) {
    const int n = model_.robot(i).model.nv(), offset = model_.jointOffset(i);
    tau.segment(offset, n).noalias() = kinematics_.D.block(0, offset, d, n).transpose() * squeeze_command_.segment(i * d, d);
  }
  for (std::size_t c = 0; c < kinematics_.actuated.size(); ++c) tau[kinematics_.actuated[c]] += tau_a_[Eigen::Index(c)];
  for (SelfMotion& arm : self_motion_) addPostureTorque(arm, t, tau);
  for (const int p : kinematics_.passive) tau[p] = 0;
}

void PassiveJointController::addPostureTorque(SelfMotion& arm, double t, Eigen::VectorXd& tau) {
  const CooperatingRobot& robot = model_.robot(arm.robot);
  const int n = robot.model.nv(), k = model_.contactDimension(arm.robot), offset = model_.jointOffset(arm.robot);
  for (const int p : kinematics_.passive) {
    if (p >= offset && p < offset + n) return;  // no self-motion torque is zero at a passive joint
  }
  const auto A = data_.A.block(model_.contactOffset(arm.robot), offset, k, n);
  // M, its factor L, M⁻¹ Aᵀ and G = A M⁻¹ Aᵀ with its factor.
  arm.M = crba(robot.model, data_.robot[static_cast<std::size_t>(arm.robot)], state_.q.segment(offset, n));
  arm.L = arm.M;
  if (!detail::choleskyInPlace(arm.L, kPositiveDefiniteTolerance)) {
    throw NumericalError("robot '" + robot.name + "': its mass matrix is not positive definite");
  }
  arm.Minv_At = A.transpose();
  detail::solveLowerInPlace(arm.L, arm.Minv_At);
  detail::solveLowerTransposeInPlace(arm.L, arm.Minv_At);
  arm.G.noalias() = A * arm.Minv_At;
  if (!detail::choleskyInPlace(arm.G, kPositiveDefiniteTolerance)) {
    throw NumericalError("robot '" + robot.name + "' is at a singular configuration: its grasp Jacobian has lost rank");
  }
  // x = N̄ᵀ M y = M y − Aᵀ G⁻¹ (A M⁻¹ M y) = M y − Aᵀ G⁻¹ A y.
  postureAcceleration(settings_.posture, t, robot.model, offset, state_.q, state_.v, arm.y);
  arm.x.noalias() = arm.M * arm.y;
  arm.u.noalias() = A * arm.y;
  detail::solveLowerInPlace(arm.G, arm.u);
  detail::solveLowerTransposeInPlace(arm.G, arm.u);
  arm.x.noalias() -= A.transpose() * arm.u;
  tau.segment(offset, n) += arm.x;
}

}  // namespace coopdyn
