// What the task layer's sources share: the wording of their messages and the inverse kinematics
// that keeps a robot on its grasp along a task.
#pragma once

#include <numbers>
#include <string>

#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/task/cooperative_task.hpp"

namespace coopdyn::detail {

constexpr double kDegree = std::numbers::pi / 180.0;

/// "the grasp leaves the workspace: the closest pose is 1.23 mm and 0.45 deg away".
inline std::string graspOutOfReach(const InverseKinematicsResult<double>& result) {
  return "the grasp leaves the workspace: the closest pose is " + formatNumber(result.position_error * 1e3, 2) +
         " mm and " + formatNumber(result.orientation_error / kDegree, 2) + " deg away";
}

/// Robot i's joints that put its end-effector on its grasp with the object at state.X_WO, by
/// inverse kinematics (limits not enforced: checkTask reports them) from its joints in state.q.
InverseKinematicsResult<double> jointsOnGrasp(const CooperativeModel& model, CooperativeData& data,
                                              const CooperativeState& state, int i);

/// The closed chain's mobility at the task's initial state; NumericalError, saying which motion is
/// free, when the grasps cannot resist every wrench on the object.
ClosedChainMobility demandResistingGrasps(const CooperativeTask& task);

}  // namespace coopdyn::detail
