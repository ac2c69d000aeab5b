// A cooperative task: the closed chain (robots, object, grasps) at its initial state and the
// motion the task prescribes — the object's trajectory, or one robot's joint trajectory that the
// object and the other robots follow — and the closed chain's whole motion along it.
#pragma once

#include <optional>

#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_motion.hpp"
#include "coopdyn/cooperative/cooperative_model.hpp"
#include "coopdyn/control/trajectory.hpp"

namespace coopdyn {

/// What the task prescribes of the motion: nothing (the object rests at the initial pose), the
/// object's trajectory, or the joints of one lead robot whose grasp is rigid.
struct TaskMotion {
  std::optional<ObjectTrajectory> object;
  int lead_robot = -1;                       ///< the robot that follows `lead_joints`, or −1
  std::optional<JointTrajectory> lead_joints;
  InputLocation where;                       ///< where the user wrote the trajectory, for messages

  bool hasTrajectory() const { return object.has_value() || lead_joints.has_value(); }
  /// The last waypoint's time (s); 0 without a trajectory.
  double endTime() const;
};

struct CooperativeTask {
  CooperativeModel model;
  CooperativeState initial_state;  ///< closed: every grasp holds (closedInitialState)
  TaskMotion motion;
};

/// ContractError unless the motion fits the model: a lead robot that exists, holds the object
/// rigidly and has as many joints as the trajectory; not both an object and a joint trajectory.
void demandTaskMotionFits(const CooperativeModel& model, const TaskMotion& motion);

/// The object's pose at time t along the task (the initial pose without a trajectory).
Transform objectPoseAlongTask(const CooperativeTask& task, double t);

/// The whole closed chain's motion at time t along the task: the lead robot's or the object's
/// prescribed motion (at rest without a trajectory), every other robot by inverse kinematics
/// from its joints in `motion` (the previous sample's), then the velocities and accelerations by
/// completeMotionFromRobot / completeMotionFromObject. Throws InputError, at motion.where, when
/// a grasp leaves a robot's workspace.
void closedChainMotionAt(const CooperativeTask& task, double t, CooperativeData& data, ClosedChainMotion& motion);

}  // namespace coopdyn
