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

/// "the grasp leaves the workspace: the closest pose is 1.23 mm and 0.45 deg away"; when that
/// pose is closer than the message's precision, what stopped the inverse kinematics instead.
inline std::string graspOutOfReach(const InverseKinematicsResult<double>& result) {
  const double millimetres = result.position_error * 1e3, degrees = result.orientation_error / kDegree;
  if (millimetres >= 0.005 || degrees >= 0.005) {
    return "the grasp leaves the workspace: the closest pose is " + formatNumber(millimetres, 2) + " mm and " +
           formatNumber(degrees, 2) + " deg away";
  }
  return "the inverse kinematics stopped " + formatNumber(millimetres) + " mm and " + formatNumber(degrees) +
         " deg from the grasp, short of its tolerance" + (result.message.empty() ? std::string() : ": " + result.message);
}

/// Robot i's joints that put its end-effector on its grasp with the object at state.X_WO, by
/// inverse kinematics (limits not enforced: checkTask reports them) from its joints in state.q.
InverseKinematicsResult<double> jointsOnGrasp(const CooperativeModel& model, CooperativeData& data,
                                              const CooperativeState& state, int i);

/// The closed chain's mobility at the task's initial state; NumericalError, saying which motion is
/// free, when the grasps cannot resist every wrench on the object.
ClosedChainMobility demandResistingGrasps(const CooperativeTask& task);

}  // namespace coopdyn::detail
