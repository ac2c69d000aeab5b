// Inside the cooperative layer: the grasp kinematics from robot data that is already filled
// (X_0L, v, a of every robot), shared by the kinematics-only and the full update.
#pragma once

#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn::detail {

/// with_bias: also γ (needs each robot's data.a at q̈ = 0).
void graspKinematicsFromRobotData(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                                  bool with_bias);

}  // namespace coopdyn::detail
