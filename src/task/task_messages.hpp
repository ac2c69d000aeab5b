// Wording shared by the task layer's messages.
#pragma once

#include <numbers>
#include <string>

#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "coopdyn/common/error.hpp"

namespace coopdyn::detail {

constexpr double kDegree = std::numbers::pi / 180.0;

/// "the grasp leaves the workspace: the closest pose is 1.23 mm and 0.45 deg away".
inline std::string graspOutOfReach(const InverseKinematicsResult<double>& result) {
  return "the grasp leaves the workspace: the closest pose is " + formatNumber(result.position_error * 1e3, 2) +
         " mm and " + formatNumber(result.orientation_error / kDegree, 2) + " deg away";
}

}  // namespace coopdyn::detail
