// Inside the cooperative layer: the grasp kinematics from robot data that is already filled
// (X_0L, v_0, a_0 of every robot), shared by the kinematics-only and the full update.
#pragma once

#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn::detail {

/// X_WE, X_WG, r_CG, W, A; with_rates: also V_E, γ (needs each robot's data.v_0 and data.a_0 at
/// q̈ = 0), the constraint velocity and the closure errors.
void graspKinematicsFromRobotData(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                                  bool with_rates);

}  // namespace coopdyn::detail
