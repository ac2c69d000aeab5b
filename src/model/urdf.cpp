#include "coopdyn/model/urdf.hpp"

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "coopdyn/common/error.hpp"
#include "common/utf8.hpp"

namespace coopdyn {

namespace {

// urdfdom reports what is wrong through console_bridge and returns null; collect those lines so
// the InputError can say them. console_bridge's handler is global, hence the mutex.
class CollectingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) lines_.push_back(text);
  }
  std::string joined() const {
    std::string all;
    for (const auto& line : lines_) all += (all.empty() ? "" : "; ") + line;
    return all;
  }

 private:
  std::vector<std::string> lines_;
};

urdf::ModelInterfaceSharedPtr parseCollectingErrors(const std::string& xml, std::string& errors) {
  static std::mutex console_mutex;
  const std::lock_guard<std::mutex> lock(console_mutex);
  CollectingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  errors = handler.joined();
  return parsed;
}

Transform transformFromPose(const urdf::Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return Transform(q.normalized().toRotationMatrix(), Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
}

Inertia inertiaOfLink(const urdf::Link& link, const std::string& where) {
  if (!link.inertial) return Inertia::Zero();
  const urdf::Inertial& in = *link.inertial;
  if (!(in.mass > 0)) {
    std::ostringstream out;
    out << where << ": <inertial><mass value> must be positive, got " << in.mass
        << " (leave out <inertial> for a massless link)";
    throw InputError(out.str());
  }
  Eigen::Matrix3d I_inertial;
  I_inertial << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Transform X_LI = transformFromPose(in.origin);
  Inertia inertia(in.mass, X_LI.translation(), X_LI.rotation() * I_inertial * X_LI.rotation().transpose());
  validateInertia(inertia, where + ": <inertial>");
  return inertia;
}

struct UrdfConversion {
  const std::string& source;
  RobotModelBuilder builder;
  std::string deepest_link;
  int deepest_depth = -1;

  // A link's <visual> boxes, cylinders and spheres, on the link that carries it (a fixed link's
  // parent) at X_PC; meshes are not drawn.
  void addVisuals(const urdf::Link& link, int carrier, const Transform& X_PC) {
    std::vector<urdf::VisualSharedPtr> visuals = link.visual_array;
    if (visuals.empty() && link.visual) visuals.push_back(link.visual);
    for (const auto& visual : visuals) {
      if (!visual || !visual->geometry) continue;
      Eigen::Vector3d size;
      VisualShape::Kind kind = VisualShape::Kind::kBox;
      switch (visual->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*visual->geometry);
          kind = VisualShape::Kind::kBox;
          size = {box.dim.x, box.dim.y, box.dim.z};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(*visual->geometry);
          kind = VisualShape::Kind::kCylinder;
          size = {cylinder.radius, cylinder.radius, cylinder.length};
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sphere = static_cast<const urdf::Sphere&>(*visual->geometry);
          kind = VisualShape::Kind::kSphere;
          size = Eigen::Vector3d::Constant(sphere.radius);
          break;
        }
        default:
          continue;
      }
      if (!size.allFinite() || !(size.minCoeff() > 0)) {
        throw InputError(source + ": link '" + link.name + "': a <visual> shape's size must be finite and positive");
      }
      builder.addVisual(carrier, X_PC * transformFromPose(visual->origin), kind, size);
    }
  }

  void addChildren(const urdf::Link& parent_link, int parent_index, const Transform& X_PA, int depth) {
    for (const auto& joint : parent_link.child_joints) {
      const urdf::LinkConstSharedPtr child = [&] {
        for (const auto& link : parent_link.child_links) {
          if (link->name == joint->child_link_name) return urdf::LinkConstSharedPtr(link);
        }
        return urdf::LinkConstSharedPtr();
      }();
      const std::string where = source + ": link '" + joint->child_link_name + "'";
      if (!child) throw InputError(source + ": joint '" + joint->name + "' names a child link that does not exist");
      // X_PA places the frame A the URDF's parent link is expressed in inside the carrying link P.
      const Transform X_PJ = X_PA * transformFromPose(joint->parent_to_joint_origin_transform);
      const Inertia inertia = inertiaOfLink(*child, where);
      int child_index = parent_index;
      Transform X_PC = Transform::Identity();
      if (joint->mimic) {
        throw InputError(source + ": joint '" + joint->name + "' mimics joint '" + joint->mimic->joint_name +
                         "': coupled (mimic) joints are not supported, and treating it as independent would be wrong");
      }
      switch (joint->type) {
        case urdf::Joint::FIXED:
          builder.addFixedBody(child->name, parent_index, X_PJ, inertia);
          X_PC = X_PJ;
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          Joint model_joint;
          model_joint.name = joint->name;
          model_joint.type = joint->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
          model_joint.parent = parent_index;
          model_joint.X_PJ = X_PJ;
          if (joint->limits && joint->type != urdf::Joint::CONTINUOUS) {
            if (!(joint->limits->lower <= joint->limits->upper)) {
              throw InputError(source + ": joint '" + joint->name + "': <limit lower> exceeds <limit upper>");
            }
            model_joint.position_lower = joint->limits->lower;
            model_joint.position_upper = joint->limits->upper;
          }
          if (joint->limits && joint->limits->effort > 0) model_joint.effort_limit = joint->limits->effort;
          if (joint->limits && joint->limits->velocity > 0) model_joint.velocity_limit = joint->limits->velocity;
          const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
          if (!(axis.norm() > 1e-12)) {
            throw InputError(source + ": joint '" + joint->name + "': <axis xyz> must not be zero");
          }
          child_index = builder.addLink(child->name, model_joint, axis, inertia);
          break;
        }
        default:
          throw InputError(source + ": joint '" + joint->name +
                           "': floating and planar joints are not supported; use revolute, continuous, "
                           "prismatic or fixed");
      }
      addVisuals(*child, child_index, X_PC);
      if (depth + 1 > deepest_depth) {
        deepest_depth = depth + 1;
        deepest_link = child->name;
      }
      addChildren(*child, child_index, X_PC, depth + 1);
    }
  }
};

}  // namespace

RobotModel robotFromUrdfString(const std::string& xml, const std::string& source_name, const UrdfOptions& options) {
  if (!detail::isValidUtf8(xml)) throw InputError(source_name + ": not a valid URDF: the text is not valid UTF-8");
  std::string errors;
  const urdf::ModelInterfaceSharedPtr parsed = parseCollectingErrors(xml, errors);
  if (!parsed) {
    throw InputError(source_name + ": not a valid URDF" + (errors.empty() ? std::string() : ": " + errors));
  }
  const urdf::LinkConstSharedPtr root = parsed->getRoot();
  if (!root) throw InputError(source_name + ": URDF has no root link");
  UrdfConversion conversion{source_name, RobotModelBuilder(parsed->getName()), "", -1};
  conversion.builder.setGravity(options.gravity_0);
  conversion.builder.addFixedBody(root->name, -1, Transform::Identity(), Inertia::Zero());
  conversion.addVisuals(*root, -1, Transform::Identity());
  conversion.addChildren(*root, -1, Transform::Identity(), 0);
  const std::string tool = options.tool_link.empty() ? conversion.deepest_link : options.tool_link;
  if (!tool.empty() && tool != "tool") {
    conversion.builder.addFrameAlias("tool", tool, true);
  }
  return std::move(conversion.builder).build();
}

RobotModel robotFromUrdfFile(const std::string& path, const UrdfOptions& options) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw InputError(InputLocation{path}, "URDF file not found");
  if (fs::is_directory(status)) throw InputError(InputLocation{path}, "is a folder, not a URDF file");
  if (!fs::is_regular_file(status)) throw InputError(InputLocation{path}, "is not a regular file (a device or a pipe?)");
  if (fs::file_size(path, error) > (64u << 20) || error) {
    throw InputError(InputLocation{path}, "is larger than 64 MiB; a URDF file is a few hundred kilobytes (refused before reading)");
  }
  std::ifstream in(path);
  if (!in) throw InputError(InputLocation{path}, "cannot read URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return robotFromUrdfString(text.str(), path, options);
}

}  // namespace coopdyn
