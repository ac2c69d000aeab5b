// Robots from Denavit–Hartenberg tables, in the standard convention
//   T_{i-1,i} = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i)
// and Craig's modified convention (columns a_{i-1}, α_{i-1}, d_i, θ_i)
//   T_{i-1,i} = Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(d_i).
// θ (revolute) or d (prismatic) is the joint variable plus the row's constant offset.
// Dynamic parameters are given in DH frame i. The model names link i "link<i>", DH frame i
// "dh<i>" (frame 0 is the base) and the tool frame "tool" (dh<n> · X_tool).
#pragma once

#include <string>
#include <vector>

#include "coopdyn/common/error.hpp"
#include "coopdyn/model/robot_model.hpp"

namespace coopdyn {

enum class DhConvention { kStandard, kModified };

struct DhRow {
  JointType type = JointType::kRevolute;
  double a = 0;      ///< m (a_i standard, a_{i-1} modified)
  double alpha = 0;  ///< rad (α_i standard, α_{i-1} modified)
  double d = 0;      ///< m; constant part for a prismatic joint
  double theta = 0;  ///< rad; constant part (offset) for a revolute joint
  bool actuated = true;
  double position_lower = -Joint::kUnlimited;
  double position_upper = Joint::kUnlimited;
  double effort_limit = Joint::kUnlimited;
  Inertia inertia;   ///< in DH frame i; zero for a massless link
};

RobotModel robotFromDh(const std::string& name, DhConvention convention, const std::vector<DhRow>& rows,
                       const Transform& X_NT = Transform::Identity(),
                       const Eigen::Vector3d& gravity_0 = Eigen::Vector3d(0, 0, -9.81));

/// A DH table as text arrives from a file: named columns, rows of numbers. Required columns:
/// a, alpha, d, theta (angles in rad, or alpha_deg/theta_deg in degrees). Optional: type
/// (0 revolute, 1 prismatic), mass, com_x, com_y, com_z, ixx, iyy, izz, ixy, ixz, iyz,
/// lower, upper (or lower_deg, upper_deg), effort. Throws InputError at `where` (with the row).
std::vector<DhRow> dhRowsFromTable(const std::vector<std::string>& columns,
                                   const std::vector<std::vector<double>>& rows, const InputLocation& where);

/// Reads a DH table from a whitespace- or comma-separated text file: a header line of column
/// names, then one row per joint; '#' starts a comment.
std::vector<DhRow> readDhTableFile(const std::string& path);

DhConvention dhConventionFromName(const std::string& name, const InputLocation& where);

}  // namespace coopdyn
