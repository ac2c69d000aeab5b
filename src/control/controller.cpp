#include "coopdyn/control/controller.hpp"

#include <cmath>
#include <string>

#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"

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


ClosedChainAccelerations::ClosedChainAccelerations(const CooperativeModel& model, const char* controller)
    : rhs_(Eigen::VectorXd::Zero(model.numContactComponents())) {
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    if (robot.model.nv() != model.contactDimension(i)) {
      throw InputError(std::string("the ") + controller + " controller needs each robot to have as many joints as its grasp "
                       "constrains: robot '" + robot.name + "' has " + std::to_string(robot.model.nv()) + " for " +
                       std::to_string(model.contactDimension(i)) + " contact components (a redundant arm needs "
                       "self-motion coordinates, docs/control.md)");
    }
    if (robot.model.numActuated() != robot.model.nv()) {
      throw InputError(std::string("the ") + controller + " controller needs every joint actuated: robot '" + robot.name +
                       "' has passive joints");
    }
  }
}

void ClosedChainAccelerations::solve(const CooperativeModel& model, const CooperativeData& data,
                                     const CooperativeModel::ObjectVector& dV, Eigen::VectorXd& ddq) {
  rhs_.noalias() = data.W.transpose() * dV;
  rhs_ -= data.gamma;
  for (int i = 0; i < model.numRobots(); ++i) {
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
}

}  // namespace coopdyn
