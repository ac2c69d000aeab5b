// The closed initial state of a cooperative task: each robot's joints put its end-effector on
// its grasp frame (given joints checked and refined, or inverse kinematics from seeds), and
// joint velocities that follow the object's initial twist.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/cooperative_model.hpp"
#include "coopdyn/task/cooperative_task.hpp"

namespace coopdyn {

/// What is known of a robot's initial joints.
struct RobotStart {
  std::optional<Eigen::VectorXd> q;        ///< joints that close the grasp (within 1 mm and 0.5°)
  std::optional<Eigen::VectorXd> ik_seed;  ///< or a seed for inverse kinematics
  InputLocation where;                     ///< where the robot is written, for messages
  /// The joints inverse kinematics prefers: of the solutions it finds, the one nearest these
  /// (a redundant arm slid along its self-motion towards them, within its limits).
  std::optional<Eigen::VectorXd> preferred;
};

/// Joints of `robot` that put its end-effector on X_WG: the given ones refined by inverse
/// kinematics, or inverse kinematics from the seed, zero and the middle of the limits — with a
/// preferred configuration, from it first, every solution slid along the robot's self-motion
/// towards it and the nearest kept. A point contact (`contact`) asks the position only: its
/// rotations are free. Throws InputError at start.where when the given joints do not close the
/// grasp or none is reached.
Eigen::VectorXd closeGrasp(const CooperatingRobot& robot, const Transform& X_WG, const RobotStart& start,
                           ContactType contact = ContactType::kRigid);

/// Joints of `robot` that put its end-effector's origin on p_W, a point of surface `surface`, its
/// orientation left free (a tool that slides): inverse kinematics of the position alone from the
/// given joints, the seed, zero and the middle of the limits. Throws InputError at `where` (the
/// contact) when none reaches the point within the joint limits.
Eigen::VectorXd reachSurfacePoint(const CooperatingRobot& robot, const Eigen::Vector3d& p_W, const std::string& surface,
                                  const RobotStart& start, const InputLocation& where);

/// The closed state with the object at X_WO — or, when the motion has a lead robot, where that
/// robot's first waypoint holds it — and its centre of mass moving with V_WC: every robot's
/// joints by closeGrasp, within their limits, and the least-norm joint velocities with
/// A_i q̇_i = W_iᵀ V. One RobotStart per robot (or none). Throws InputError naming the robot.
CooperativeState closedInitialState(const CooperativeModel& model, const TaskMotion& motion, const Transform& X_WO,
                                    const std::vector<RobotStart>& starts, const Motion& V_WC = Motion::Zero());

}  // namespace coopdyn
