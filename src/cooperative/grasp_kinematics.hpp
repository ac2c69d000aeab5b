// Inside the cooperative layer: the grasp kinematics from robot data that is already filled
// (X_0L, v, a of every robot), shared by the kinematics-only and the full update.
#pragma once

#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn::detail {

void graspKinematicsFromRobotData(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state);

}  // namespace coopdyn::detail
