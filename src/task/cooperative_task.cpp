#include "coopdyn/task/cooperative_task.hpp"

#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "task_detail.hpp"

namespace coopdyn {

InverseKinematicsResult<double> detail::jointsOnGrasp(const CooperativeModel& model, CooperativeData& data,
                                                      const CooperativeState& state, int i) {
  const auto& robot = model.robot(i);
  const Transform X_BG = robot.X_WB.inverse() * state.X_WO * model.grasp(i).X_OG;
  InverseKinematicsOptions options;
  options.respect_limits = false;
  options.orientation = model.grasp(i).contact != ContactType::kPointWithFriction;  // a point contact leaves it free
  return inverseKinematics(robot.model, data.robot[static_cast<std::size_t>(i)], robot.end_effector, X_BG,
                           state.q.segment(model.jointOffset(i), robot.model.nv()), options);
}

double TaskMotion::endTime() const {
  if (object) return object->endTime();
  if (lead_joints) return lead_joints->endTime();
  return 0;
}

void demandTaskMotionFits(const CooperativeModel& model, const TaskMotion& motion) {
  COOPDYN_DEMAND(!(motion.object && motion.lead_joints), "a task prescribes the object's motion or a lead robot's "
                                                         "joints, not both");
  COOPDYN_DEMAND(motion.lead_joints.has_value() == (motion.lead_robot >= 0),
                 "a joint trajectory needs its lead robot, and a lead robot its joint trajectory");
  if (!motion.lead_joints) return;
  COOPDYN_DEMAND(motion.lead_robot < model.numRobots(),
                 expectedGot("lead robot index below", model.numRobots(), motion.lead_robot));
  COOPDYN_DEMAND(model.grasp(motion.lead_robot).contact == ContactType::kRigid,
                 "the robot that leads a joint trajectory must hold the object rigidly");
  COOPDYN_DEMAND(motion.lead_joints->size() == model.robot(motion.lead_robot).model.nv(),
                 expectedGot("joints in the lead robot's trajectory", model.robot(motion.lead_robot).model.nv(),
                             motion.lead_joints->size()));
}

Transform objectPoseAlongTask(const CooperativeTask& task, double t) {
  const TaskMotion& motion = task.motion;
  if (motion.object) return motion.object->poseAt(t);
  if (!motion.lead_joints) return task.initial_state.X_WO;
  // X_WO = X_WE X_OGᵀ with the lead robot's end-effector at its prescribed joints.
  const CooperatingRobot& lead = task.model.robot(motion.lead_robot);
  const Transform X_WE = lead.X_WB * framePlacement(lead.model, motion.lead_joints->motionAt(t).q, lead.end_effector);
  return X_WE * task.model.grasp(motion.lead_robot).X_OG.inverse();
}

void closedChainMotionAt(const CooperativeTask& task, double t, CooperativeData& data, ClosedChainMotion& motion) {
  const CooperativeModel& model = task.model;
  const TaskMotion& prescribed = task.motion;
  CooperativeState& state = motion.state;
  const int lead = prescribed.lead_joints ? prescribed.lead_robot : -1;
  Eigen::Matrix<double, 6, 1> dV = Eigen::Matrix<double, 6, 1>::Zero();
  state.v.setZero();
  motion.ddq.setZero();
  if (lead >= 0) {
    const JointMotion joints = prescribed.lead_joints->motionAt(t);
    const int n = model.robot(lead).model.nv(), offset = model.jointOffset(lead);
    state.q.segment(offset, n) = joints.q;
    state.v.segment(offset, n) = joints.v;
    motion.ddq.segment(offset, n) = joints.a;
    state.X_WO = objectPoseAlongTask(task, t);
  } else if (prescribed.object) {
    const ObjectMotion object = prescribed.object->motionAt(model.object().com_O, t);
    state.X_WO = object.X_WO;
    state.V_WC = object.V_WC;
    dV = object.dV_WC;
  } else {
    state.X_WO = task.initial_state.X_WO;
    state.V_WC = Motion::Zero();
  }
  // Every other robot's joints by inverse kinematics from its previous configuration.
  for (int i = 0; i < model.numRobots(); ++i) {
    if (i == lead) continue;
    const auto result = detail::jointsOnGrasp(model, data, state, i);
    if (!result.converged) {
      throw InputError(prescribed.where, "at t = " + formatNumber(t, 3) + " s, robot '" + model.robot(i).name +
                                             "': " + detail::graspOutOfReach(result));
    }
    state.q.segment(model.jointOffset(i), result.q.size()) = result.q;
  }
  if (lead >= 0) {
    completeMotionFromRobot(model, data, lead, motion);
  } else {
    motion.dV_WC = dV;
    completeMotionFromObject(model, data, motion);
  }
}

}  // namespace coopdyn
