#include "coopdyn/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "coopdyn/model/catalogue.hpp"
#include "coopdyn/model/dh.hpp"
#include "coopdyn/model/urdf.hpp"
#include "coopdyn/task/initial_state.hpp"
#include "scenario_builders.hpp"
#include "scenario_parts.hpp"
#include "yaml_reader.hpp"

namespace coopdyn::io {

namespace detail {

std::string format(double value, int decimals = 3) { return formatNumber(value, decimals); }

Transform poseFromFields(const YamlNode& node) {
  const Eigen::Vector3d position = node.has("position") ? node["position"].asVector3() : Eigen::Vector3d::Zero();
  const int orientations = static_cast<int>(node.has("rpy_deg")) + static_cast<int>(node.has("rpy")) +
                           static_cast<int>(node.has("quaternion"));
  if (orientations > 1) node.fail("give the orientation once: rpy_deg, rpy or quaternion");
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (node.has("rpy_deg")) R = rotationFromRollPitchYaw<double>(node["rpy_deg"].asVector3() * kDeg);
  if (node.has("rpy")) R = rotationFromRollPitchYaw<double>(node["rpy"].asVector3());
  if (node.has("quaternion")) {
    const Eigen::VectorXd wxyz = node["quaternion"].asVector(4);
    if (!(wxyz.norm() > 1e-12)) node["quaternion"].fail("a quaternion [w, x, y, z] must not be zero");
    R = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
  }
  return Transform(R, position);
}

Transform parsePose(const YamlNode& node) {
  node.allowKeys({"position", "rpy_deg", "rpy", "quaternion"});
  return poseFromFields(node);
}

Eigen::VectorXd anglesOf(const YamlNode& parent, const char* degrees_key, const char* radians_key, int size) {
  if (parent.has(degrees_key) && parent.has(radians_key)) {
    parent.fail(std::string("give either ") + degrees_key + " or " + radians_key + ", not both");
  }
  if (parent.has(degrees_key)) return parent[degrees_key].asVector(size) * kDeg;
  return parent[radians_key].asVector(size);
}

RobotModel parseRobotModel(const YamlNode& node, const std::string& base_directory, std::string& source) {
  const int kinds = static_cast<int>(node.has("model")) + static_cast<int>(node.has("urdf")) +
                    static_cast<int>(node.has("dh"));
  if (kinds != 1) node.fail("give exactly one of 'model' (a built-in robot), 'urdf' (a file) or 'dh' (a table)");
  if (node.has("model")) {
    const YamlNode name = node["model"];
    source = "built-in " + name.asString();
    try {
      return builtinRobot(name.asString());
    } catch (const InputError& error) {
      name.fail(error.message());
    }
  }
  if (node.has("urdf")) {
    const YamlNode file = node["urdf"];
    const std::filesystem::path path = std::filesystem::path(base_directory) / file.asString();
    source = "URDF " + file.asString();
    UrdfOptions options;
    if (node.has("urdf_tool")) options.tool_link = node["urdf_tool"].asString();
    try {
      return robotFromUrdfFile(path.string(), options);
    } catch (const InputError& error) {
      file.fail(error.what());
    }
  }
  const YamlNode dh = node["dh"];
  dh.allowKeys({"convention", "columns", "rows", "name"});
  const DhConvention convention = dhConventionFromName(dh["convention"].asString(), dh["convention"].location());
  std::vector<std::string> columns;
  for (const auto& c : dh["columns"].items()) columns.push_back(c.asString());
  std::vector<std::vector<double>> rows;
  for (const auto& row : dh["rows"].items()) {
    const Eigen::VectorXd values = row.asVector();
    rows.emplace_back(values.data(), values.data() + values.size());
  }
  source = "DH table";
  const std::string name = dh.has("name") ? dh["name"].asName() : "dh_robot";
  return robotFromDh(name, convention, dhRowsFromTable(columns, rows, dh["rows"].location()));
}

Eigen::Vector3d parseGravity(const YamlNode& root) {
  if (!root.has("gravity")) return Eigen::Vector3d(0, 0, -9.81);
  const Eigen::Vector3d gravity = root["gravity"].asVector3();
  root["gravity"].asAtMost(gravity.norm(), 1e3, "m/s²");  // 100 g
  return gravity;
}

void demandPreferredWithinLimits(const YamlNode& field, const RobotModel& robot, const Eigen::VectorXd& q) {
  for (int j = 0; j < robot.nv(); ++j) {
    if (q[j] < robot.joint(j).position_lower || q[j] > robot.joint(j).position_upper) {
      field.fail("joint " + std::to_string(j) + " is preferred outside its limits: a posture must be one the robot can take");
    }
  }
}

ParsedRobot parseRobot(const YamlNode& node, const std::string& base_directory) {
  node.allowKeys({"name", "model", "urdf", "urdf_tool", "dh", "end_effector", "base", "passive_joints",
                  "joint_limits_deg", "joint_limits", "torque_limits", "initial_joints_deg", "initial_joints",
                  "ik_seed_deg", "preferred_joints_deg", "preferred_joints"});
  ParsedRobot parsed;
  parsed.start.where = node.location();
  RobotModel model = parseRobotModel(node, base_directory, parsed.source);
  const std::string name = node["name"].asName();
  model = model.withName(name);
  const int n = model.nv();
  if (node.has("passive_joints")) {
    const YamlNode passive = node["passive_joints"];
    std::vector<int> seen;
    for (const auto& item : passive.items()) {
      const int index = item.asInt();
      if (std::find(seen.begin(), seen.end(), index) != seen.end()) item.fail("passive joint " + std::to_string(index) + " is listed twice");
      seen.push_back(index);
      if (index < 0 || index >= n) {
        item.fail("passive joint index " + std::to_string(index) + " is out of range: robot '" + name + "' has joints 0 to " +
                  std::to_string(n - 1));
      }
    }
    model = model.withPassiveJoints(passive.asIntList());
  }
  for (const char* key : {"joint_limits_deg", "joint_limits"}) {
    if (!node.has(key)) continue;
    const YamlNode limits = node[key];
    limits.allowKeys({"lower", "upper"});
    const double scale = std::string(key) == "joint_limits_deg" ? kDeg : 1.0;
    const Eigen::VectorXd lower = limits["lower"].asVector(n) * scale, upper = limits["upper"].asVector(n) * scale;
    for (int j = 0; j < n; ++j) {
      if (!(lower[j] <= upper[j])) limits.fail("joint " + std::to_string(j) + ": lower limit exceeds upper limit");
    }
    model = model.withPositionLimits(lower, upper);
  }
  if (node.has("torque_limits")) {
    const YamlNode limits = node["torque_limits"];
    const Eigen::VectorXd effort = limits.asVector(n);
    if (!(effort.minCoeff() > 0)) limits.fail("torque limits must be positive");
    model = model.withEffortLimits(effort);
  }
  int end_effector = model.toolFrame();
  if (node.has("end_effector")) {
    const YamlNode frame = node["end_effector"];
    try {
      end_effector = model.frameIndex(frame.asString());
    } catch (const InputError& error) {
      frame.fail(error.message());
    }
  }
  const Transform X_WB = node.has("base") ? parsePose(node["base"]) : Transform::Identity();
  if (node.has("initial_joints_deg") || node.has("initial_joints")) {
    parsed.start.q = anglesOf(node, "initial_joints_deg", "initial_joints", n);
  }
  if (node.has("ik_seed_deg")) parsed.start.ik_seed = node["ik_seed_deg"].asVector(n) * kDeg;
  if (node.has("preferred_joints_deg") || node.has("preferred_joints")) {
    parsed.start.preferred = anglesOf(node, "preferred_joints_deg", "preferred_joints", n);
    demandPreferredWithinLimits(node[node.has("preferred_joints_deg") ? "preferred_joints_deg" : "preferred_joints"], model,
                                *parsed.start.preferred);
  }
  parsed.robot = CooperatingRobot{name, model, X_WB, end_effector};
  return parsed;
}

RigidObject parseObject(const YamlNode& node) {
  node.allowKeys({"name", "mass", "com", "inertia", "shape", "density", "pose"});
  RigidObject object;
  if (node.has("shape")) {
    const YamlNode shape = node["shape"];
    shape.allowKeys({"box", "cylinder", "sphere"});
    if (shape.has("mass") || node.has("inertia")) node.fail("give either a shape with a density, or mass and inertia");
    const double density = node["density"].asPositive();
    if (shape.has("box")) {
      object = solidBox(shape["box"].asVector3(), density);
    } else if (shape.has("cylinder")) {
      const YamlNode c = shape["cylinder"];
      c.allowKeys({"radius", "length"});
      object = solidCylinder(c["radius"].asPositive(), c["length"].asPositive(), density);
    } else if (shape.has("sphere")) {
      const YamlNode s = shape["sphere"];
      s.allowKeys({"radius"});
      object = solidSphere(s["radius"].asPositive(), density);
    } else {
      shape.fail("expected one of box, cylinder or sphere");
    }
  } else {
    const YamlNode mass = node["mass"];
    object.mass = mass.asDouble();
    if (!(object.mass > 0)) mass.fail("object mass must be positive, got " + format(object.mass) + " kg");
    const YamlNode inertia = node["inertia"];
    if (inertia.isMap()) {
      inertia.allowKeys({"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
      // Every value read before the matrix is filled: a bad one throws with nothing half-built.
      auto get = [&](const char* k) { return inertia.has(k) ? inertia[k].asDouble() : 0.0; };
      const double ixx = get("ixx"), iyy = get("iyy"), izz = get("izz"), ixy = get("ixy"), ixz = get("ixz"), iyz = get("iyz");
      object.inertia_C << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    } else {
      object.inertia_C = inertia.asMatrix3();
    }
    if (node.has("com")) object.com_O = node["com"].asVector3();
    try {
      validateObject(object, node.file());
    } catch (const InputError& error) {
      inertia.fail(error.message());
    }
  }
  if (node.has("name")) object.name = node["name"].asName();
  return object;
}

}  // namespace detail

namespace {

using namespace detail;

// The index of the robot a field names; fails at the field when no robot has that name.
int robotNamed(const YamlNode& node, const CooperativeModel& model) {
  for (int i = 0; i < model.numRobots(); ++i) {
    if (model.robot(i).name == node.asString()) return i;
  }
  node.fail("no robot is named '" + node.asString() + "'");
}

LoadDistributionTask parseLoadDistribution(const YamlNode& node, const CooperativeModel& model) {
  node.allowKeys({"sample_rate_hz", "criteria", "single_robot", "limits", "criterion_tolerance"});
  LoadDistributionTask spec;
  if (node.has("sample_rate_hz")) {
    spec.sample_rate = node["sample_rate_hz"].asPositive();
    if (spec.sample_rate > 1e5) node["sample_rate_hz"].fail("a sample rate above 100 kHz: the distribution is computed per sample");
  }
  // The criteria in a fixed order (single, min_torque, min_power, limited), whatever the file's.
  bool min_torque = true, min_power = true, limited = false;
  if (node.has("criteria")) {
    min_torque = min_power = false;
    for (const auto& item : node["criteria"].items()) {
      const std::string name = item.asString();
      if (name == criterionName(DistributionCriterion::kMinimumTorque)) {
        min_torque = true;
      } else if (name == criterionName(DistributionCriterion::kMinimumPower)) {
        min_power = true;
      } else if (name == criterionName(DistributionCriterion::kLimited)) {
        limited = true;
      } else {
        item.fail("unknown criterion '" + name + "': expected min_torque, min_power or limited");
      }
    }
  }
  if (node.has("criterion_tolerance")) {
    spec.criterion_tolerance = node["criterion_tolerance"].asPositive();
    if (!(spec.criterion_tolerance < 1)) node["criterion_tolerance"].fail("expected a number in (0, 1)");
  }
  if (node.has("single_robot")) {
    const YamlNode robot = node["single_robot"];
    spec.single_robot = robotNamed(robot, model);
    if (model.grasp(spec.single_robot).contact != ContactType::kRigid) {
      robot.fail("a robot carries the object alone only with a rigid grasp");
    }
  }
  spec.criteria.clear();
  if (spec.single_robot >= 0) spec.criteria.push_back(DistributionCriterion::kSingleRobot);
  if (min_torque) spec.criteria.push_back(DistributionCriterion::kMinimumTorque);
  if (min_power) spec.criteria.push_back(DistributionCriterion::kMinimumPower);
  if (limited) spec.criteria.push_back(DistributionCriterion::kLimited);
  if (node.has("limits")) {
    const YamlNode limits = node["limits"];
    limits.allowKeys({"torque_limits", "friction_facets", "minimum_normal_force_N"});
    if (limits.has("torque_limits")) spec.limits.torque_limits = limits["torque_limits"].asBool();
    if (limits.has("friction_facets")) {
      const double facets = limits["friction_facets"].asPositive();
      if (facets < 3 || facets != std::floor(facets)) limits["friction_facets"].fail("expected a whole number ≥ 3");
      spec.limits.friction_facets = static_cast<int>(facets);
    }
    if (limits.has("minimum_normal_force_N")) {
      spec.limits.minimum_normal_force = limits["minimum_normal_force_N"].asPositive(true);
    }
  }
  return spec;
}

}  // namespace

namespace detail {

WaypointBlend parseInterpolation(const YamlNode& trajectory) {
  if (!trajectory.has("interpolation")) return WaypointBlend::kRestAtEach;
  const YamlNode node = trajectory["interpolation"];
  for (const auto blend : {WaypointBlend::kRestAtEach, WaypointBlend::kThrough, WaypointBlend::kStep}) {
    if (node.asString() == waypointBlendName(blend)) return blend;
  }
  node.fail("unknown interpolation '" + node.asString() + "': expected quintic, quintic_spline or step");
}

}  // namespace detail

namespace {

void checkJointInterpolation(const YamlNode& trajectory) {
  if (parseInterpolation(trajectory) != WaypointBlend::kRestAtEach) {
    trajectory["interpolation"].fail("a joint trajectory is interpolated by 'quintic' only");
  }
}

}  // namespace

namespace detail {

void parseObjectTrajectory(const YamlNode& trajectory, TaskMotion& motion) {
  motion.where = trajectory.location();
  trajectory.allowKeys({"interpolation", "waypoints"});
  const WaypointBlend blend = parseInterpolation(trajectory);
  std::vector<ObjectWaypoint> waypoints = parseWaypoints<ObjectWaypoint>(
      trajectory["waypoints"], {"time", "position", "rpy_deg", "rpy", "quaternion", "step"},
      [blend](const YamlNode& node, ObjectWaypoint& w) {
        w.X_WO = poseFromFields(node);
        if (!node.has("step")) return;
        w.step = node["step"].asBool();
        if (w.step && blend != WaypointBlend::kRestAtEach) {
          node["step"].fail("a waypoint reached by a step needs interpolation: quintic");
        }
      });
  try {
    motion.object.emplace(std::move(waypoints), blend);
  } catch (const InputError& error) {
    trajectory["waypoints"].fail(error.message());
  }
}

}  // namespace detail

namespace {

void parseJointTrajectory(const YamlNode& trajectory, const CooperativeModel& model, TaskMotion& motion) {
  motion.where = trajectory.location();
  trajectory.allowKeys({"robot", "interpolation", "waypoints"});
  checkJointInterpolation(trajectory);
  const YamlNode robot = trajectory["robot"];
  motion.lead_robot = robotNamed(robot, model);
  if (model.grasp(motion.lead_robot).contact != ContactType::kRigid) {
    robot.fail("the robot that leads a joint trajectory must hold the object rigidly");
  }
  const int n = model.robot(motion.lead_robot).model.nv();
  motion.lead_joints.emplace(parseWaypoints<JointWaypoint>(
      trajectory["waypoints"], {"time", "joints_deg", "joints"},
      [n](const YamlNode& node, JointWaypoint& w) { w.q = anglesOf(node, "joints_deg", "joints", n); }));
}

// What a scenario's `task` holds: the run and the prescribed motion.
struct ParsedTask {
  TaskAnalysis analysis = TaskAnalysis::kSimulate;
  SimulationTask simulation;
  LoadDistributionTask distribution;
  TaskMotion motion;
  Motion initial_object_twist = Motion::Zero();
};

TaskAnalysis parseAnalysis(const YamlNode& node) {
  const std::string analysis = node.asString();
  if (analysis == "simulate") return TaskAnalysis::kSimulate;
  if (analysis == "load_distribution") return TaskAnalysis::kLoadDistribution;
  node.fail("unknown analysis '" + analysis + "': expected simulate or load_distribution");
}

void parseTorques(const YamlNode& node, int nv, SimulationTask& simulation) {
  const YamlNode torques = node["torques"];
  const std::string choice = torques.asString();
  if (choice == "zero") {
    simulation.torques = TorqueChoice::kZero;
  } else if (choice == "hold") {
    simulation.torques = TorqueChoice::kHold;
  } else if (choice == "constant") {
    simulation.torques = TorqueChoice::kConstant;
    simulation.constant_torques = node["constant_torques"].asVector(nv);
  } else {
    torques.fail("unknown torque choice '" + choice + "': expected zero, hold or constant");
  }
}

// A planar object's waypoints stay in the plane of its first: the same height z and turns about z
// only, to the precision a pose is typed to (0.1 mm, 0.06 deg).
void demandWaypointsInPlane(const YamlNode& waypoints, const ObjectTrajectory& trajectory) {
  const Transform& X_first = trajectory.waypoints().front().X_WO;
  for (std::size_t w = 0; w < trajectory.waypoints().size(); ++w) {
    const Transform& X_WO = trajectory.waypoints()[w].X_WO;
    const double height = X_WO.translation().z() - X_first.translation().z();
    const double tilt = std::acos(std::clamp(X_WO.rotation()(2, 2), -1.0, 1.0));
    if (std::abs(height) > 1e-4) {
      waypoints.at(w).fail("a planar object moves in the xy plane: this waypoint is " + formatNumber(height * 1e3, 2) +
                           " mm out of the plane of the first (z = " + formatNumber(X_first.translation().z()) + " m)");
    }
    if (tilt > 1e-3) {
      waypoints.at(w).fail("a planar object turns about z only: this waypoint tilts its z axis by " +
                           formatNumber(tilt * 180 / M_PI, 3) + " deg");
    }
  }
}

ParsedTask parseTask(const YamlNode& node, const CooperativeModel& model) {
  node.allowKeys({"analysis", "load_distribution", "duration", "time_step", "torques", "constant_torques",
                  "squeeze_N", "initial_object_twist", "stabilization", "object_trajectory", "joint_trajectory", "limits"});
  if (node.has("object_trajectory") && node.has("joint_trajectory")) {
    node.fail("give either an object_trajectory or a joint_trajectory, not both");
  }
  ParsedTask task;
  SimulationOptions& options = task.simulation.options;
  if (node.has("analysis")) task.analysis = parseAnalysis(node["analysis"]);
  if (node.has("load_distribution")) {
    if (task.analysis != TaskAnalysis::kLoadDistribution) {
      node["load_distribution"].fail("settings for a load distribution, but the task's analysis is not "
                                     "load_distribution");
    }
    task.distribution = parseLoadDistribution(node["load_distribution"], model);
  }
  if (task.analysis == TaskAnalysis::kLoadDistribution) {
    // A load distribution follows its trajectory at load_distribution.sample_rate_hz and integrates nothing.
    for (const char* key : {"duration", "time_step", "initial_object_twist", "stabilization", "limits", "torques", "squeeze_N"}) {
      if (node.has(key)) {
        node[key].fail(std::string("a load distribution does not integrate the motion, so '") + key +
                       "' would have no effect: remove it (its samples are load_distribution.sample_rate_hz along the trajectory)");
      }
    }
  }
  options.limits =
      parseRunLimits(node, {"closure_error_m", "closure_error_rad", "energy_drift", "singularity", "friction_cone", "joint_limits"});
  if (node.has("duration")) options.duration = node["duration"].asPositive(true);
  if (node.has("time_step")) options.time_step = node["time_step"].asPositive();
  if (node.has("torques")) parseTorques(node, model.nv(), task.simulation);
  if (node.has("constant_torques") && task.simulation.torques != TorqueChoice::kConstant) {
    node["constant_torques"].fail("constant torques are applied under torques: constant only: remove them, or set it");
  }
  if (node.has("squeeze_N")) {
    if (task.simulation.torques != TorqueChoice::kHold) {
      node["squeeze_N"].fail("a squeeze is held by torques: hold only (zero or constant torques hold none): remove it, or "
                             "set torques: hold");
    }
    task.simulation.squeeze = node["squeeze_N"].asDouble();
  }
  if (node.has("initial_object_twist")) {
    task.initial_object_twist = Motion::FromVector(node["initial_object_twist"].asVector(6));
    if (model.planar() && task.initial_object_twist.toVector().segment<3>(2).norm() > 0) {
      node["initial_object_twist"].fail("a planar object moves in the xy plane: its twist [v_x, v_y, v_z, ω_x, ω_y, ω_z] "
                                        "has v_z, ω_x and ω_y zero");
    }
  }
  if (node.has("stabilization")) {
    const YamlNode s = node["stabilization"];
    s.allowKeys({"alpha", "beta"});
    options.stabilization.alpha = s["alpha"].asPositive(true);
    options.stabilization.beta = s["beta"].asPositive(true);
  }
  if (node.has("object_trajectory")) {
    parseObjectTrajectory(node["object_trajectory"], task.motion);
    if (model.planar()) demandWaypointsInPlane(node["object_trajectory"]["waypoints"], *task.motion.object);
  }
  if (node.has("joint_trajectory")) parseJointTrajectory(node["joint_trajectory"], model, task.motion);
  return task;
}

ObjectGains parseGains(const YamlNode& node, DecoupledControllerSettings& settings) {
  node.allowKeys({"position", "orientation", "internal_force_integral"});
  ObjectGains gains = settings.gains;
  for (const char* part : {"position", "orientation"}) {
    if (!node.has(part)) continue;
    const YamlNode pd = node[part];
    pd.allowKeys({"stiffness", "damping"});
    const bool position = std::string(part) == "position";
    double& stiffness = position ? gains.position_stiffness : gains.orientation_stiffness;
    double& damping = position ? gains.position_damping : gains.orientation_damping;
    if (pd.has("stiffness")) stiffness = pd["stiffness"].asPositive(true);
    if (pd.has("damping")) damping = pd["damping"].asPositive(true);
  }
  if (node.has("internal_force_integral")) settings.internal_force_integral = node["internal_force_integral"].asPositive(true);
  return gains;
}

SqueezeProfile parseSqueeze(const YamlNode& node) {
  node.allowKeys({"initial_N", "changes"});
  const double initial = node.has("initial_N") ? node["initial_N"].asDouble() : 0.0;
  std::vector<SqueezeChange> changes;
  if (node.has("changes")) {
    double free_from = 0;
    for (const auto& item : node["changes"].items()) {
      item.allowKeys({"time", "value_N", "ramp_s"});
      SqueezeChange change{item["time"].asPositive(true), item["value_N"].asDouble(),
                           item.has("ramp_s") ? item["ramp_s"].asPositive(true) : 0.0};
      if (change.time < free_from) item["time"].fail("a squeeze change starts before the previous one has finished");
      free_from = change.time + change.ramp;
      changes.push_back(change);
    }
  }
  return SqueezeProfile(initial, std::move(changes));
}

}  // namespace

namespace detail {

RunLimits parseRunLimits(const YamlNode& task, std::initializer_list<const char*> keys) {
  // A run gone bad stops with exit 2 (docs/scenario.md): these defaults unless task.limits says otherwise.
  RunLimits limits{1e-3, 1e-2, 1e-2, 1e-5, RunLimits::FrictionCone::kFail, true};
  if (!task.has("limits")) return limits;
  const YamlNode node = task["limits"];
  node.allowKeys(keys);
  if (node.has("closure_error_m")) limits.closure_position = node["closure_error_m"].asPositive(true);
  if (node.has("closure_error_rad")) limits.closure_angle = node["closure_error_rad"].asPositive(true);
  if (node.has("energy_drift")) limits.energy_drift = node["energy_drift"].asPositive(true);
  if (node.has("singularity")) limits.singularity = node["singularity"].asPositive(true);
  if (node.has("friction_cone")) {
    const std::string mode = node["friction_cone"].asString();
    if (mode == "fail") {
      limits.friction_cone = RunLimits::FrictionCone::kFail;
    } else if (mode == "warn") {
      limits.friction_cone = RunLimits::FrictionCone::kWatch;
    } else if (mode == "off") {
      limits.friction_cone = RunLimits::FrictionCone::kOff;
    } else {
      node["friction_cone"].fail("expected fail, warn or off, got '" + mode + "'");
    }
  }
  if (node.has("joint_limits")) limits.joint_limits = node["joint_limits"].asBool();
  return limits;
}

void demandPoseAgrees(const YamlNode& pose, const Transform& X_given, const Transform& X_start) {
  const double distance = (X_given.translation() - X_start.translation()).norm();
  const double angle = rotationVector<double>(X_start.rotation() * X_given.rotation().transpose()).norm();
  if (distance <= 1e-4 && angle <= 1e-3) return;  // as a pose is typed: 0.1 mm, 0.06 deg
  pose.fail("the object's trajectory starts " + formatNumber(distance * 1e3, 2) + " mm and " + formatNumber(angle * 180 / M_PI, 3) +
            " deg from this pose (at its first waypoint, or where its lead robot holds it): the object starts where its "
            "trajectory does; remove object.pose or make the two agree");
}

double parseControlPeriod(const YamlNode& period, double time_step) {
  const double seconds = period.asPositive();
  const double ratio = seconds / time_step;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1) {
    period.fail("the control period (" + formatNumber(seconds, 6) + " s) must be a whole number of the task's time steps (" +
                formatNumber(time_step, 6) + " s)");
  }
  return seconds;
}

MeasurementNoise parseNoise(const YamlNode& node) {
  node.allowKeys({"seed", "joint_position", "joint_velocity", "force_N", "moment_Nm"});
  MeasurementNoise noise;
  if (node.has("seed")) noise.seed = node["seed"].asUnsigned64();
  if (node.has("joint_position")) noise.joint_position = node["joint_position"].asPositive(true);
  if (node.has("joint_velocity")) noise.joint_velocity = node["joint_velocity"].asPositive(true);
  if (node.has("force_N")) noise.force = node["force_N"].asPositive(true);
  if (node.has("moment_Nm")) noise.moment = node["moment_Nm"].asPositive(true);
  return noise;
}

}  // namespace detail

namespace {

// faults: [{robot, joint, time}], the joint counted from 0 within its robot.
std::vector<JointFault> parseFaults(const YamlNode& node, const CooperativeModel& model, double duration) {
  std::vector<JointFault> faults;
  for (const auto& item : node.items()) {
    item.allowKeys({"robot", "joint", "time"});
    const YamlNode robot = item["robot"];
    const int index = robotNamed(robot, model);
    const int n = model.robot(index).model.nv(), joint = item["joint"].asInt();
    if (joint < 0 || joint >= n) {
      item["joint"].fail("joint " + std::to_string(joint) + " is out of range: robot '" + robot.asString() +
                         "' has joints 0 to " + std::to_string(n - 1));
    }
    const JointFault fault{model.jointOffset(index) + joint, item["time"].asPositive(true)};
    const std::vector<int> passive = model.passiveJoints();
    if (std::find(passive.begin(), passive.end(), fault.joint) != passive.end()) {
      item["joint"].fail("joint " + std::to_string(joint) + " of robot '" + robot.asString() + "' is passive already");
    }
    for (const JointFault& earlier : faults) {
      if (earlier.joint == fault.joint) item["joint"].fail("joint " + std::to_string(joint) + " fails twice");
    }
    if (fault.time > duration) item["time"].fail("the fault comes after the run's end (" + formatNumber(duration, 6) + " s)");
    faults.push_back(fault);
  }
  return faults;
}

PostureTask parsePosture(const YamlNode& node);
void parsePostureChanges(const YamlNode& node, const CooperativeModel& model, double duration, PostureTask& posture);

ControlTask parseController(const YamlNode& node, const CooperativeModel& model, const SimulationOptions& plant) {
  node.allowKeys({"type", "period_s", "gains", "internal_forces", "squeeze", "noise", "model_error", "faults", "posture"});
  ControlTask control;
  control.where = node.location();
  if (node.has("type")) {
    try {
      control.type = controllerTypeFromName(node["type"].asString());
    } catch (const InputError& error) {
      node["type"].fail(error.message());
    }
  }
  control.loop.plant = plant;
  control.loop.control_period = plant.time_step;
  if (node.has("period_s")) control.loop.control_period = parseControlPeriod(node["period_s"], plant.time_step);
  if (node.has("gains")) control.settings.gains = parseGains(node["gains"], control.settings);
  // The baseline shares the load by its minimum-torque distribution and holds the squeeze open
  // loop: an internal-force choice or integral would do nothing there.
  if (control.type == ControllerType::kObjectComputedTorque) {
    for (const char* key : {"internal_forces"}) {
      if (node.has(key)) node[key].fail("the object_computed_torque controller shares the load by minimum torque: remove it");
    }
    if (node.has("gains") && node["gains"].has("internal_force_integral")) {
      node["gains"]["internal_force_integral"].fail("the object_computed_torque controller has no internal-force loop: remove it");
    }
  }
  if (node.has("internal_forces") && control.type == ControllerType::kPassiveJoint) {
    node["internal_forces"].fail("the passive_joint controller controls the squeeze at the centre of mass, not a "
                                 "parametrization of the internal forces: remove it");
  }
  if (node.has("internal_forces")) {
    const YamlNode choice = node["internal_forces"];
    try {
      control.settings.internal_forces = internalForceChoiceFromName(choice.asString());
    } catch (const InputError& error) {
      choice.fail(error.message());
    }
    if (control.settings.internal_forces == InternalForceChoice::kWeighted) {
      choice.fail("the weighted internal-force choice needs a weight: use orthogonal or master_slave here");
    }
  }
  if (node.has("squeeze")) {
    control.squeeze = parseSqueeze(node["squeeze"]);
    const YamlNode squeeze = node["squeeze"];
    if (squeeze.has("changes")) {
      for (const YamlNode& change : squeeze["changes"].items()) {
        if (change["time"].asDouble() > plant.duration) {
          change["time"].fail("the squeeze change comes after the run's end (" + formatNumber(plant.duration, 6) + " s)");
        }
      }
    }
  }
  if (node.has("noise")) {
    control.loop.noise = parseNoise(node["noise"]);
    // The baseline holds its squeeze open loop: it reads no wrist sensor.
    if (control.type == ControllerType::kObjectComputedTorque) {
      for (const char* key : {"force_N", "moment_Nm"}) {
        if (node["noise"].has(key) && node["noise"][key].asDouble() != 0) {
          node["noise"][key].fail("the object_computed_torque controller reads no wrist force sensor (its squeeze is open "
                                  "loop): remove it");
        }
      }
    }
  }
  if (node.has("model_error")) {
    const YamlNode error = node["model_error"];
    error.allowKeys({"object_mass_scale"});
    if (error.has("object_mass_scale")) {
      control.object_mass_scale = error["object_mass_scale"].asPositive();
      // A model error, not another object: the controller's model must stay one the cell can be.
      if (control.object_mass_scale < 1e-2 || control.object_mass_scale > 1e2) {
        error["object_mass_scale"].fail("expected a scale from 0.01 to 100 of the object's mass and inertia, got " +
                                        formatNumber(control.object_mass_scale));
      }
    }
  }
  if (node.has("faults")) control.loop.plant.faults = parseFaults(node["faults"], model, plant.duration);
  if (node.has("posture")) control.settings.posture = parsePosture(node["posture"]);
  return control;
}

// Steps of the posture reference, each one robot's new preferred joints from its time on (two
// at one time make one change); posture.preferred already holds every robot's first.
void parsePostureChanges(const YamlNode& node, const CooperativeModel& model, double duration, PostureTask& posture) {
  Eigen::VectorXd current = posture.preferred;
  std::vector<std::pair<double, int>> seen;  // (time, robot) of each change so far
  for (const YamlNode& item : node.items()) {
    item.allowKeys({"time", "robot", "preferred_joints_deg", "preferred_joints"});
    const double time = item["time"].asPositive(true);
    if (!posture.changes.empty() && time < posture.changes.back().time) item["time"].fail("posture changes must come in time order");
    if (time > duration) item["time"].fail("the posture change comes after the run's end (" + formatNumber(duration, 6) + " s)");
    const int r = robotNamed(item["robot"], model);
    const RobotModel& robot = model.robot(r).model;
    const Eigen::VectorXd q = anglesOf(item, "preferred_joints_deg", "preferred_joints", robot.nv());
    demandPreferredWithinLimits(item, robot, q);
    if (std::find(seen.begin(), seen.end(), std::pair{time, r}) != seen.end()) {
      item.fail("robot '" + model.robot(r).name + "' has a posture change at " + formatNumber(time) + " s already");
    }
    seen.emplace_back(time, r);
    current.segment(model.jointOffset(r), robot.nv()) = q;
    if (!posture.changes.empty() && time == posture.changes.back().time) {
      posture.changes.back().preferred = current;
    } else {
      posture.changes.push_back({time, current});
    }
  }
}

// The self-motion gains of redundant arms; the preferred joints are the robots' own.
PostureTask parsePosture(const YamlNode& node) {
  node.allowKeys({"stiffness", "damping", "limit_margin", "limit_stiffness", "changes"});
  PostureTask posture;
  if (node.has("stiffness")) posture.stiffness = node["stiffness"].asPositive(true);
  if (node.has("damping")) posture.damping = node["damping"].asPositive(true);
  if (node.has("limit_stiffness")) posture.limit_stiffness = node["limit_stiffness"].asPositive(true);
  if (node.has("limit_margin")) {
    posture.limit_margin = node["limit_margin"].asPositive(true);
    if (posture.limit_margin >= 0.5) node["limit_margin"].fail("expected a fraction of each joint's range below 0.5");
  }
  return posture;
}

}  // namespace

Scenario detail::buildScenario(const YamlNode& root, const std::string& source, const std::string& base_directory) {
  root.allowKeys({"name", "description", "gravity", "planar", "robots", "object", "grasps", "task", "controller", "output"});
  const Eigen::Vector3d gravity = parseGravity(root);
  const bool planar = root.has("planar") && root["planar"].asBool();
  // The default gravity is normal to the plane, where it does nothing: a planar system says which it has.
  if (planar && !root.has("gravity")) {
    root["planar"].fail("a planar system moves in the world's x-y plane, where the default gravity (0, 0, -9.81) acts on "
                        "nothing: give gravity, in the plane ([0, -9.81, 0], a vertical plane) or normal to it "
                        "([0, 0, -9.81], an air table)");
  }
  std::vector<ParsedRobot> robots;
  const YamlNode robot_list = root["robots"];
  if (robot_list.size() == 0) robot_list.fail("a scenario needs at least one robot");
  for (const auto& node : robot_list.items()) {
    robots.push_back(parseRobot(node, base_directory));
    if (planar) {
      const std::string violation = planarMotionViolation(robots.back().robot);
      if (!violation.empty()) node.fail(violation);
    }
    for (std::size_t i = 0; i + 1 < robots.size(); ++i) {
      if (robots[i].robot.name == robots.back().robot.name) node["name"].fail("two robots are named '" + robots.back().robot.name + "'");
    }
  }
  const YamlNode object_node = root["object"];
  const RigidObject object = parseObject(object_node);
  const Transform X_WO = object_node.has("pose") ? parsePose(object_node["pose"]) : Transform::Identity();
  if (planar && std::acos(std::clamp(X_WO.rotation()(2, 2), -1.0, 1.0)) > 1e-3) {
    object_node["pose"].fail("a planar object turns about z only: this pose tilts its z axis");
  }

  std::vector<std::optional<Grasp>> grasps(robots.size());
  const YamlNode grasp_list = root["grasps"];
  for (const auto& node : grasp_list.items()) {
    node.allowKeys({"robot", "frame", "contact", "friction"});
    const std::string robot_name = node["robot"].asString();
    std::size_t index = robots.size();
    for (std::size_t i = 0; i < robots.size(); ++i) index = robots[i].robot.name == robot_name ? i : index;
    if (index == robots.size()) node["robot"].fail("no robot is named '" + robot_name + "'");
    if (grasps[index]) node["robot"].fail("robot '" + robot_name + "' has a grasp already (one grasp per robot)");
    Grasp grasp;
    grasp.X_OG = node.has("frame") ? parsePose(node["frame"]) : Transform::Identity();
    if (node.has("contact")) {
      try {
        grasp.contact = contactTypeFromName(node["contact"].asString());
      } catch (const InputError& error) {
        node["contact"].fail(error.message());
      }
    }
    if (node.has("friction")) {
      if (grasp.contact == ContactType::kRigid) {
        node["friction"].fail("a rigid grasp holds by its fixture, not by friction: remove it (a point_with_friction or "
                              "soft_finger contact takes one)");
      }
      grasp.friction = node["friction"].asPositive(true);
    }
    grasps[index] = grasp;
  }
  std::vector<CooperatingRobot> model_robots;
  std::vector<Grasp> model_grasps;
  std::vector<RobotStart> starts;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (!grasps[i]) grasp_list.fail("robot '" + robots[i].robot.name + "' has no grasp");
    model_robots.push_back(robots[i].robot);
    model_grasps.push_back(*grasps[i]);
    starts.push_back(robots[i].start);
  }
  CooperativeModel model(model_robots, object, model_grasps, gravity, planar);
  ParsedTask parsed = root.has("task") ? parseTask(root["task"], model) : ParsedTask{};
  parsed.simulation.options.record_every = 10;
  if (root.has("output")) {
    const YamlNode output = root["output"];
    output.allowKeys({"record_every"});
    if (output.has("record_every") && parsed.analysis == TaskAnalysis::kLoadDistribution) {
      output["record_every"].fail("a load distribution records every sample of load_distribution.sample_rate_hz: remove it");
    }
    if (output.has("record_every")) {
      parsed.simulation.options.record_every = output["record_every"].asInt();
      if (parsed.simulation.options.record_every < 1) output["record_every"].fail("record_every must be at least 1");
    }
  }
  // What no run can take (too many steps or recorded samples) is refused here, so check refuses it too.
  if (parsed.analysis == TaskAnalysis::kLoadDistribution) {
    try {
      loadDistributionSampleCount(parsed.motion, parsed.distribution);
    } catch (const InputError& error) {
      root["task"].fail(error.message());
    }
  } else {
    try {
      demandRunnable(parsed.simulation.options);
    } catch (const InputError& error) {
      (root.has("task") ? root["task"] : root).fail(error.message());
    }
  }
  std::optional<ControlTask> control;
  if (root.has("controller")) {
    for (const char* key : {"torques", "squeeze_N", "constant_torques"}) {
      if (root.has("task") && root["task"].has(key)) {
        root["task"][key].fail(std::string("a controller sets the torques: remove '") + key + "' or the controller section");
      }
    }
    if (parsed.analysis != TaskAnalysis::kSimulate) root["controller"].fail("a controller needs the task's analysis to be simulate");
    control = parseController(root["controller"], model, parsed.simulation.options);
    if (parsed.motion.lead_joints) root["controller"].fail("a controller tracks an object_trajectory, not a joint_trajectory");
  }
  CooperativeState initial = closedInitialState(model, parsed.motion, X_WO, starts, parsed.initial_object_twist);
  if (control) {
    // The posture redundant arms keep: each robot's preferred joints, or where it starts; then its changes.
    control->settings.posture.preferred = initial.q;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (starts[i].preferred) control->settings.posture.preferred.segment(model.jointOffset(int(i)), starts[i].preferred->size()) = *starts[i].preferred;
    }
    const YamlNode controller = root["controller"];
    if (controller.has("posture") && controller["posture"].has("changes")) {
      parsePostureChanges(controller["posture"]["changes"], model, control->loop.plant.duration, control->settings.posture);
    }
  }
  // The object starts where its trajectory does: a pose given beside it must agree, not be replaced.
  if (object_node.has("pose") && parsed.motion.hasTrajectory()) detail::demandPoseAgrees(object_node["pose"], X_WO, initial.X_WO);
  Scenario scenario{root.has("name") ? root["name"].asName() : std::filesystem::path(source).stem().string(),
                    root.has("description") ? root["description"].asString() : "",
                    source,
                    {},
                    CooperativeTask{std::move(model), std::move(initial), std::move(parsed.motion)},
                    parsed.analysis,
                    std::move(parsed.simulation),
                    std::move(parsed.distribution),
                    std::move(control)};
  for (const auto& r : robots) scenario.robot_sources.push_back(r.source);
  return scenario;
}

Scenario loadScenario(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  const std::string base = std::filesystem::absolute(path).parent_path().string();
  return detail::buildScenario(root, path, base);
}

Scenario loadScenarioFromString(const std::string& text, const std::string& source_name,
                                const std::string& base_directory) {
  return detail::buildScenario(YamlNode::loadString(text, source_name), source_name, base_directory);
}

}  // namespace coopdyn::io
