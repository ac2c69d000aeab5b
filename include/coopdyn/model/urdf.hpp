// Robots from URDF files, parsed with urdfdom. The URDF root link is the base frame 0;
// revolute and continuous joints become revolute joints, prismatic ones prismatic, fixed ones
// are merged (their child links stay as frames). Floating and planar joints are refused.
#pragma once

#include <string>

#include "coopdyn/model/robot_model.hpp"

namespace coopdyn {

struct UrdfOptions {
  std::string tool_link;  ///< frame used as the tool; empty: the deepest link of the tree
  Eigen::Vector3d gravity_0 = Eigen::Vector3d(0, 0, -9.81);
};

/// Throws InputError naming the file and the element when the file is missing or malformed.
RobotModel robotFromUrdfFile(const std::string& path, const UrdfOptions& options = {});
/// The same from the XML text; `source_name` stands for the file in messages.
RobotModel robotFromUrdfString(const std::string& xml, const std::string& source_name = "<urdf string>",
                               const UrdfOptions& options = {});

}  // namespace coopdyn
