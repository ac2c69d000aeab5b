#include "coopdyn/control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"
#include "common/small_dense.hpp"

namespace coopdyn {

void demandValidGains(const ObjectGains& gains) {
  const std::pair<const char*, double> named[] = {{"position stiffness", gains.position_stiffness},
                                                  {"position damping", gains.position_damping},
                                                  {"orientation stiffness", gains.orientation_stiffness},
                                                  {"orientation damping", gains.orientation_damping}};
  for (const auto& [name, value] : named) {
    COOPDYN_DEMAND(std::isfinite(value) && value >= 0, std::string("the ") + name + " gain must be finite and ≥ 0");
  }
}

Eigen::Matrix<double, 6, 1> objectAccelerationCommand(const ObjectGains& gains, const ObjectMotion& desired,
                                                      const Transform& X_WO, const Motion& V_WC,
                                                      const Eigen::Vector3d& com_O) {
  const Eigen::Vector3d position_error = desired.X_WO.transformPoint(com_O) - X_WO.transformPoint(com_O);
  const Eigen::Vector3d orientation_error =
      rotationVector<double>(desired.X_WO.rotation() * X_WO.rotation().transpose());
  Eigen::Matrix<double, 6, 1> command = desired.dV_WC;
  command.head<3>() += gains.position_damping * (desired.V_WC.linear() - V_WC.linear()) +
                       gains.position_stiffness * position_error;
  command.tail<3>() += gains.orientation_damping * (desired.V_WC.angular() - V_WC.angular()) +
                       gains.orientation_stiffness * orientation_error;
  return command;
}

void estimateState(const CooperativeModel& model, CooperativeData& data, int robot, const Measurement& measurement,
                   CooperativeState& state) {
  state.q = measurement.q;
  state.v = measurement.v;
  const CooperatingRobot& r = model.robot(robot);
  RobotData& rd = data.robot[static_cast<std::size_t>(robot)];
  const int n = r.model.nv(), offset = model.jointOffset(robot);
  forwardKinematics(r.model, rd, measurement.q.segment(offset, n), measurement.v.segment(offset, n));
  const Transform X_WE = r.X_WB * updateFramePlacement(r.model, rd, r.end_effector);
  const Motion V_E = frameVelocity(r.model, rd, r.end_effector, ReferenceFrame::kBase);
  state.X_WO = X_WE * model.grasp(robot).X_OG.inverse();
  // v_C = v_E + ω × (p_C − p_E), world axes.
  const Eigen::Matrix3d& R_WB = r.X_WB.rotation();
  const Eigen::Vector3d omega = R_WB * V_E.angular();
  const Eigen::Vector3d r_EC = state.X_WO.transformPoint(model.object().com_O) - X_WE.translation();
  state.V_WC = Motion(R_WB * V_E.linear() + omega.cross(r_EC), omega);
}

int poseReferenceRobot(const CooperativeModel& model) {
  for (int i = 0; i < model.numRobots(); ++i) {
    if (model.grasp(i).contact == ContactType::kRigid) return i;
  }
  throw InputError("an object-level controller needs one rigid grasp, through which the joints tell the object's pose");
}


void demandValidPosture(const PostureTask& posture, int nv) {
  const std::pair<const char*, double> named[] = {{"posture stiffness", posture.stiffness},
                                                  {"posture damping", posture.damping},
                                                  {"joint-limit stiffness", posture.limit_stiffness}};
  for (const auto& [name, value] : named) {
    COOPDYN_DEMAND(std::isfinite(value) && value >= 0, std::string("the ") + name + " gain must be finite and ≥ 0");
  }
  COOPDYN_DEMAND(posture.limit_margin >= 0 && posture.limit_margin < 0.5,
                 "the joint-limit margin must be a fraction of the range in [0, 0.5)");
  COOPDYN_DEMAND(posture.preferred.size() == nv, expectedGot("preferred joint positions", nv, posture.preferred.size()));
  COOPDYN_DEMAND(posture.preferred.allFinite(), "the preferred joint positions must be finite");
  for (std::size_t k = 0; k < posture.changes.size(); ++k) {
    const PostureTask::Change& change = posture.changes[k];
    COOPDYN_DEMAND(change.preferred.size() == nv, expectedGot("preferred joint positions of a posture change", nv,
                                                              change.preferred.size()));
    COOPDYN_DEMAND(change.preferred.allFinite() && std::isfinite(change.time), "a posture change must be finite");
    COOPDYN_DEMAND(k == 0 || change.time > posture.changes[k - 1].time, "posture changes must come in increasing time");
  }
}

const Eigen::VectorXd& PostureTask::preferredAt(double t) const {
  const Eigen::VectorXd* current = &preferred;
  for (const Change& change : changes) {
    if (change.time > t) break;
    current = &change.preferred;
  }
  return *current;
}

void postureAcceleration(const PostureTask& posture, double t, const RobotModel& robot, int offset, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& v, Eigen::Ref<Eigen::VectorXd> y) {
  // y = K_p (q_pref − q) − K_d q̇, pushed back within δ of a finite limit.
  const int n = robot.nv();
  y = posture.stiffness * (posture.preferredAt(t).segment(offset, n) - q.segment(offset, n)) -
      posture.damping * v.segment(offset, n);
  for (int j = 0; j < n; ++j) {
    const double lower = robot.joint(j).position_lower, upper = robot.joint(j).position_upper;
    if (!std::isfinite(lower) || !std::isfinite(upper)) continue;
    const double margin = posture.limit_margin * (upper - lower), q_j = q[offset + j];
    y[j] += posture.limit_stiffness * (std::max(0.0, margin - (q_j - lower)) - std::max(0.0, margin - (upper - q_j)));
  }
}

ClosedChainAccelerations::ClosedChainAccelerations(const CooperativeModel& model, const char* controller,
                                                   const PostureTask& posture)
    : posture_(posture), rhs_(Eigen::VectorXd::Zero(model.numContactComponents())),
      posture_acceleration_(Eigen::VectorXd::Zero(model.nv())), gram_(6, 6), correction_(6) {
  bool any_redundant = false;
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    if (robot.model.nv() < model.contactDimension(i)) {
      throw InputError(std::string("the ") + controller + " controller needs each robot to have at least as many joints as "
                       "its grasp constrains: robot '" + robot.name + "' has " + std::to_string(robot.model.nv()) + " for " +
                       std::to_string(model.contactDimension(i)) + " contact components");
    }
    if (robot.model.numActuated() != robot.model.nv()) {
      throw InputError(std::string("the ") + controller + " controller needs every joint actuated: robot '" + robot.name +
                       "' has passive joints");
    }
    any_redundant = any_redundant || robot.model.nv() > model.contactDimension(i);
  }
  if (any_redundant) demandValidPosture(posture_, model.nv());
}

void ClosedChainAccelerations::solve(const CooperativeModel& model, const CooperativeData& data, double t,
                                     const CooperativeState& state, const CooperativeModel::ObjectVector& dV,
                                     Eigen::VectorXd& ddq) {
  rhs_.noalias() = data.W.transpose() * dV;
  rhs_ -= data.gamma;
  for (int i = 0; i < model.numRobots(); ++i) {
    if (model.robot(i).model.nv() == model.contactDimension(i)) {
      solveSquare(model, data, i, ddq);
    } else {
      solveRedundant(model, data, t, state, i, ddq);
    }
  }
}

void ClosedChainAccelerations::solveSquare(const CooperativeModel& model, const CooperativeData& data, int i,
                                           Eigen::VectorXd& ddq) {
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i), c = model.contactOffset(i);
  lu_.compute(data.A.block(c, offset, n, n));
  lu_.setThreshold(kRankTolerance);
  if (!lu_.isInvertible()) {
    throw NumericalError("robot '" + model.robot(i).name + "' is at a singular configuration: its grasp Jacobian has lost rank");
  }
  robot_rhs_ = rhs_.segment(c, n);
  robot_ddq_.noalias() = lu_.solve(robot_rhs_);
  ddq.segment(offset, n) = robot_ddq_;
}

void ClosedChainAccelerations::solveRedundant(const CooperativeModel& model, const CooperativeData& data, double t,
                                              const CooperativeState& state, int i, Eigen::VectorXd& ddq) {
  const RobotModel& robot = model.robot(i).model;
  const int n = robot.nv(), k = model.contactDimension(i), offset = model.jointOffset(i), c = model.contactOffset(i);
  const auto A = data.A.block(c, offset, k, n);
  auto y = posture_acceleration_.segment(offset, n);
  coopdyn::postureAcceleration(posture_, t, robot, offset, state.q, state.v, y);

  // q̈_i = y + A_iᵀ (A_i A_iᵀ)⁻¹ (W_iᵀ V̇ − γ_i − A_i y).
  auto G = gram_.topLeftCorner(k, k);
  G.noalias() = A * A.transpose();
  if (!detail::choleskyInPlace(G, kPositiveDefiniteTolerance)) {
    throw NumericalError("robot '" + model.robot(i).name + "' is at a singular configuration: its grasp Jacobian has lost rank");
  }
  auto r = correction_.head(k);
  r = rhs_.segment(c, k);
  r.noalias() -= A * y;
  detail::solveLowerInPlace(G, r);
  detail::solveLowerTransposeInPlace(G, r);
  ddq.segment(offset, n) = y;
  ddq.segment(offset, n).noalias() += A.transpose() * r;
}

}  // namespace coopdyn
