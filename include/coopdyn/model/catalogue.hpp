// Built-in robots that the examples and tests use. Each function documents its source.
#pragma once

#include <string>
#include <vector>

#include "coopdyn/model/robot_model.hpp"

namespace coopdyn {

/// Unimation PUMA 560 with Corke's standard-DH kinematic and dynamic parameters (mdl_puma560:
/// masses, centres of mass, link inertias; no motor inertia or friction), joint limits from
/// the same model. Gravity (0, 0, -9.81). Link 3's inertia breaks the triangle inequality as
/// published; coopdyn keeps it (see docs/conventions.md).
RobotModel puma560();

/// PUMA 262 from Table 1 of Zhao, Ren & Huang 2000 (modified DH, mm and degrees there), link
/// inertia neglected as in the paper: a massless model. Joint limits: the table's spans,
/// centred on zero (assumed; see shared/reference). Tool frame: the wrist centre (frame 6).
RobotModel puma262();

/// The planar 3R arm of the appendix of Tinós & Terra: links of 0.203 m and 0.85, 0.85,
/// 0.625 kg, modelled as uniform rods (assumed). Moves in the x–y plane, gravity (0, -9.8, 0).
/// Tool frame at the tip of link 3.
RobotModel planar3r();

/// A built-in model by name ("puma560", "puma262", "planar3r"); throws InputError listing them.
RobotModel builtinRobot(const std::string& name);
std::vector<std::string> builtinRobotNames();

}  // namespace coopdyn
