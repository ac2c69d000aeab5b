#include "coopdyn/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <Eigen/QR>

#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/model/catalogue.hpp"
#include "coopdyn/model/dh.hpp"
#include "coopdyn/model/urdf.hpp"
#include "yaml_reader.hpp"

namespace coopdyn::io {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string format(double value, int decimals = 3) { return formatNumber(value, decimals); }

// position and one of rpy_deg, rpy (rad, R = Rz(y) Ry(p) Rx(r)) or quaternion [w, x, y, z].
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
  const std::string name = dh.has("name") ? dh["name"].asString() : "dh_robot";
  return robotFromDh(name, convention, dhRowsFromTable(columns, rows, dh["rows"].location()));
}

struct ParsedRobot {
  CooperatingRobot robot;
  std::optional<Eigen::VectorXd> initial_q;
  std::optional<Eigen::VectorXd> ik_seed;
  InputLocation where;
  std::string source;
};

ParsedRobot parseRobot(const YamlNode& node, const std::string& base_directory) {
  node.allowKeys({"name", "model", "urdf", "urdf_tool", "dh", "end_effector", "base", "passive_joints",
                  "joint_limits_deg", "joint_limits", "torque_limits", "initial_joints_deg", "initial_joints",
                  "ik_seed_deg"});
  ParsedRobot parsed;
  parsed.where = node.location();
  RobotModel model = parseRobotModel(node, base_directory, parsed.source);
  const std::string name = node["name"].asString();
  model = model.withName(name);
  const int n = model.nv();
  if (node.has("passive_joints")) {
    const YamlNode passive = node["passive_joints"];
    for (const auto& item : passive.items()) {
      const int index = item.asInt();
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
    parsed.initial_q = anglesOf(node, "initial_joints_deg", "initial_joints", n);
  }
  if (node.has("ik_seed_deg")) parsed.ik_seed = node["ik_seed_deg"].asVector(n) * kDeg;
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
      auto get = [&](const char* k) { return inertia.has(k) ? inertia[k].asDouble() : 0.0; };
      object.inertia_C << get("ixx"), get("ixy"), get("ixz"), get("ixy"), get("iyy"), get("iyz"), get("ixz"), get("iyz"),
          get("izz");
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
  if (node.has("name")) object.name = node["name"].asString();
  return object;
}

LoadDistributionTask parseLoadDistribution(const YamlNode& node, const CooperativeModel& model) {
  node.allowKeys({"sample_rate_hz", "criteria", "single_robot", "limits", "criterion_tolerance"});
  LoadDistributionTask spec;
  if (node.has("sample_rate_hz")) spec.sample_rate = node["sample_rate_hz"].asPositive();
  if (node.has("criteria")) {
    spec.min_torque = spec.min_power = false;
    for (const auto& item : node["criteria"].items()) {
      const std::string name = item.asString();
      if (name == "min_torque") {
        spec.min_torque = true;
      } else if (name == "min_power") {
        spec.min_power = true;
      } else if (name == "limited") {
        spec.limited = true;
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
    for (int i = 0; i < model.numRobots(); ++i) {
      if (model.robot(i).name == robot.asString()) spec.single_robot = i;
    }
    if (spec.single_robot < 0) robot.fail("no robot is named '" + robot.asString() + "'");
    if (model.grasp(spec.single_robot).contact != ContactType::kRigid) {
      robot.fail("a robot carries the object alone only with a rigid grasp");
    }
  }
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

TaskSpec parseTask(const YamlNode& node, const CooperativeModel& model) {
  const int nv = model.nv();
  node.allowKeys({"analysis", "load_distribution", "duration", "time_step", "torques", "constant_torques",
                  "squeeze_N", "initial_object_twist", "stabilization", "object_trajectory", "joint_trajectory"});
  if (node.has("object_trajectory") && node.has("joint_trajectory")) {
    node.fail("give either an object_trajectory or a joint_trajectory, not both");
  }
  TaskSpec task;
  if (node.has("analysis")) {
    const std::string analysis = node["analysis"].asString();
    if (analysis == "simulate") {
      task.analysis = TaskAnalysis::kSimulate;
    } else if (analysis == "load_distribution") {
      task.analysis = TaskAnalysis::kLoadDistribution;
    } else {
      node["analysis"].fail("unknown analysis '" + analysis + "': expected simulate or load_distribution");
    }
  }
  if (node.has("load_distribution")) {
    if (task.analysis != TaskAnalysis::kLoadDistribution) {
      node["load_distribution"].fail("settings for a load distribution, but the task's analysis is not "
                                     "load_distribution");
    }
    task.distribution = parseLoadDistribution(node["load_distribution"], model);
  }
  if (node.has("duration")) task.duration = node["duration"].asPositive(true);
  if (node.has("time_step")) task.time_step = node["time_step"].asPositive();
  if (node.has("torques")) {
    const YamlNode torques = node["torques"];
    const std::string choice = torques.asString();
    if (choice == "zero") {
      task.torques = TorqueChoice::kZero;
    } else if (choice == "hold") {
      task.torques = TorqueChoice::kHold;
    } else if (choice == "constant") {
      task.torques = TorqueChoice::kConstant;
      task.constant_torques = node["constant_torques"].asVector(nv);
    } else {
      torques.fail("unknown torque choice '" + choice + "': expected zero, hold or constant");
    }
  }
  if (node.has("squeeze_N")) task.squeeze = node["squeeze_N"].asDouble();
  if (node.has("initial_object_twist")) task.initial_object_twist = node["initial_object_twist"].asVector(6);
  if (node.has("stabilization")) {
    const YamlNode s = node["stabilization"];
    s.allowKeys({"alpha", "beta"});
    task.stabilization.alpha = s["alpha"].asPositive(true);
    task.stabilization.beta = s["beta"].asPositive(true);
  }
  if (node.has("object_trajectory")) {
    const YamlNode trajectory = node["object_trajectory"];
    task.trajectory_location = trajectory.location();
    trajectory.allowKeys({"interpolation", "waypoints"});
    if (trajectory.has("interpolation") && trajectory["interpolation"].asString() != "quintic") {
      trajectory["interpolation"].fail("only 'quintic' interpolation is available");
    }
    double last_time = -1;
    for (const auto& waypoint : trajectory["waypoints"].items()) {
      waypoint.allowKeys({"time", "position", "rpy_deg", "rpy", "quaternion"});
      ObjectWaypoint w;
      w.time = waypoint["time"].asPositive(true);
      if (!(w.time > last_time)) waypoint["time"].fail("waypoint times must increase");
      last_time = w.time;
      w.X_WO = poseFromFields(waypoint);
      task.object_trajectory.push_back(w);
    }
    if (task.object_trajectory.size() < 2) trajectory["waypoints"].fail("a trajectory needs at least two waypoints");
  }
  if (node.has("joint_trajectory")) {
    const YamlNode trajectory = node["joint_trajectory"];
    task.trajectory_location = trajectory.location();
    trajectory.allowKeys({"robot", "interpolation", "waypoints"});
    if (trajectory.has("interpolation") && trajectory["interpolation"].asString() != "quintic") {
      trajectory["interpolation"].fail("only 'quintic' interpolation is available");
    }
    const YamlNode robot = trajectory["robot"];
    for (int i = 0; i < model.numRobots(); ++i) {
      if (model.robot(i).name == robot.asString()) task.joint_trajectory_robot = i;
    }
    if (task.joint_trajectory_robot < 0) robot.fail("no robot is named '" + robot.asString() + "'");
    if (model.grasp(task.joint_trajectory_robot).contact != ContactType::kRigid) {
      robot.fail("the robot that leads a joint trajectory must hold the object rigidly");
    }
    const int n = model.robot(task.joint_trajectory_robot).model.nv();
    double last_time = -1;
    for (const auto& waypoint : trajectory["waypoints"].items()) {
      waypoint.allowKeys({"time", "joints_deg", "joints"});
      JointWaypoint w;
      w.time = waypoint["time"].asPositive(true);
      if (!(w.time > last_time)) waypoint["time"].fail("waypoint times must increase");
      last_time = w.time;
      w.q = anglesOf(waypoint, "joints_deg", "joints", n);
      task.joint_trajectory.push_back(w);
    }
    if (task.joint_trajectory.size() < 2) trajectory["waypoints"].fail("a trajectory needs at least two waypoints");
  }
  return task;
}

// Joint angles of a robot that put E on its grasp: the given ones (refined by IK when within
// 1 mm and 0.5°), or IK from the seed. Throws InputError at the robot with the mismatch.
Eigen::VectorXd closeGrasp(const ParsedRobot& parsed, const Transform& X_WG) {
  const CooperatingRobot& robot = parsed.robot;
  RobotData data(robot.model);
  const Transform X_BG = robot.X_WB.inverse() * X_WG;
  InverseKinematicsOptions options;
  options.max_iterations = 500;
  if (parsed.initial_q) {
    forwardKinematics(robot.model, data, *parsed.initial_q);
    const Transform X_BE = updateFramePlacement(robot.model, data, robot.end_effector);
    const double position = (X_BE.translation() - X_BG.translation()).norm();
    const double angle = orientationError<double>(X_BG.rotation(), X_BE.rotation()).norm();
    if (position > 1e-3 || angle > 0.5 * kDeg) {
      throw InputError(parsed.where, "the initial configuration of robot '" + robot.name +
                                         "' does not close its grasp: the end-effector is " + format(position * 1e3, 2) +
                                         " mm and " + format(angle / kDeg, 2) + " deg from the grasp frame");
    }
    const auto refined = inverseKinematics(robot.model, data, robot.end_effector, X_BG, *parsed.initial_q, options);
    if (refined.converged) return refined.q;
    return *parsed.initial_q;
  }
  std::vector<Eigen::VectorXd> seeds;
  if (parsed.ik_seed) seeds.push_back(*parsed.ik_seed);
  const Eigen::VectorXd lower = robot.model.positionLowerLimits(), upper = robot.model.positionUpperLimits();
  Eigen::VectorXd middle = Eigen::VectorXd::Zero(robot.model.nv());
  for (int j = 0; j < middle.size(); ++j) {
    if (std::isfinite(lower[j]) && std::isfinite(upper[j])) middle[j] = 0.5 * (lower[j] + upper[j]);
  }
  seeds.push_back(Eigen::VectorXd::Zero(robot.model.nv()));
  seeds.push_back(middle);
  InverseKinematicsResult<double> best;
  best.position_error = std::numeric_limits<double>::infinity();
  for (const auto& seed : seeds) {
    const auto result = inverseKinematics(robot.model, data, robot.end_effector, X_BG, seed, options);
    if (result.converged) return result.q;
    if (result.position_error < best.position_error) best = result;
  }
  throw InputError(parsed.where, "robot '" + robot.name + "' cannot reach its grasp from its base: the closest pose found is " +
                                     format(best.position_error * 1e3, 2) + " mm and " +
                                     format(best.orientation_error / kDeg, 2) +
                                     " deg away (give initial_joints_deg or ik_seed_deg, or move the base)");
}

void checkLimits(const ParsedRobot& parsed, const Eigen::VectorXd& q) {
  const auto& model = parsed.robot.model;
  for (int j = 0; j < model.nv(); ++j) {
    if (q[j] < model.joint(j).position_lower - 1e-9 || q[j] > model.joint(j).position_upper + 1e-9) {
      throw InputError(parsed.where, "robot '" + parsed.robot.name + "', joint " + std::to_string(j) + " starts at " +
                                         format(q[j] / kDeg, 2) + " deg, outside its limits [" +
                                         format(model.joint(j).position_lower / kDeg, 2) + ", " +
                                         format(model.joint(j).position_upper / kDeg, 2) + "] deg");
    }
  }
}

Scenario buildScenario(const YamlNode& root, const std::string& source, const std::string& base_directory) {
  root.allowKeys({"name", "description", "gravity", "planar", "robots", "object", "grasps", "task", "output"});
  const Eigen::Vector3d gravity = root.has("gravity") ? root["gravity"].asVector3() : Eigen::Vector3d(0, 0, -9.81);
  const bool planar = root.has("planar") && root["planar"].asBool();
  std::vector<ParsedRobot> robots;
  const YamlNode robot_list = root["robots"];
  if (robot_list.size() == 0) robot_list.fail("a scenario needs at least one robot");
  for (const auto& node : robot_list.items()) {
    robots.push_back(parseRobot(node, base_directory));
    for (std::size_t i = 0; i + 1 < robots.size(); ++i) {
      if (robots[i].robot.name == robots.back().robot.name) node["name"].fail("two robots are named '" + robots.back().robot.name + "'");
    }
  }
  const YamlNode object_node = root["object"];
  const RigidObject object = parseObject(object_node);
  const Transform X_WO = object_node.has("pose") ? parsePose(object_node["pose"]) : Transform::Identity();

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
    if (node.has("friction")) grasp.friction = node["friction"].asPositive(true);
    grasps[index] = grasp;
  }
  std::vector<CooperatingRobot> model_robots;
  std::vector<Grasp> model_grasps;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (!grasps[i]) grasp_list.fail("robot '" + robots[i].robot.name + "' has no grasp");
    model_robots.push_back(robots[i].robot);
    model_grasps.push_back(*grasps[i]);
  }
  Scenario scenario{root.has("name") ? root["name"].asString() : std::filesystem::path(source).stem().string(),
                    root.has("description") ? root["description"].asString() : "",
                    source,
                    CooperativeModel(model_robots, object, model_grasps, gravity, planar),
                    {},
                    {},
                    10,
                    {}};
  for (const auto& r : robots) scenario.robot_sources.push_back(r.source);
  if (root.has("task")) scenario.task = parseTask(root["task"], scenario.model);
  if (root.has("output")) {
    const YamlNode output = root["output"];
    output.allowKeys({"record_every"});
    if (output.has("record_every")) {
      scenario.record_every = output["record_every"].asInt();
      if (scenario.record_every < 1) output["record_every"].fail("record_every must be at least 1");
    }
  }

  // The closed initial state, at rest or with the object's initial twist.
  CooperativeState& state = scenario.initial_state;
  state.q = Eigen::VectorXd::Zero(scenario.model.nv());
  state.v = Eigen::VectorXd::Zero(scenario.model.nv());
  state.X_WO = scenario.task.object_trajectory.empty() ? X_WO : scenario.task.object_trajectory.front().X_WO;
  state.V_WC = Motion::Zero();
  const int lead = scenario.task.joint_trajectory_robot;
  if (lead >= 0) {
    // The lead robot starts at its first waypoint, and the object where it holds it.
    ParsedRobot& parsed = robots[static_cast<std::size_t>(lead)];
    parsed.initial_q = scenario.task.joint_trajectory.front().q;
    const Transform X_WE = parsed.robot.X_WB * framePlacement(parsed.robot.model, *parsed.initial_q, parsed.robot.end_effector);
    state.X_WO = X_WE * model_grasps[static_cast<std::size_t>(lead)].X_OG.inverse();
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int offset = scenario.model.jointOffset(static_cast<int>(i));
    const Eigen::VectorXd q = closeGrasp(robots[i], state.X_WO * model_grasps[i].X_OG);
    checkLimits(robots[i], q);
    state.q.segment(offset, q.size()) = q;
  }
  if (!scenario.task.initial_object_twist.isZero()) {
    state.V_WC = Motion::FromVector(scenario.task.initial_object_twist);
    CooperativeData data(scenario.model);
    updateClosedChainKinematics(scenario.model, data, state);
    for (int i = 0; i < scenario.model.numRobots(); ++i) {
      const int n = scenario.model.robot(i).model.nv(), offset = scenario.model.jointOffset(i);
      const int k = scenario.model.contactDimension(i), c = scenario.model.contactOffset(i);
      const Eigen::MatrixXd A_i = data.A.block(c, offset, k, n);
      const Eigen::VectorXd target =
          data.W.middleCols(c, k).transpose() * scenario.model.objectComponents(state.V_WC.toVector());
      const Eigen::VectorXd v_i = A_i.completeOrthogonalDecomposition().solve(target);
      if ((A_i * v_i - target).norm() > 1e-9 * std::max(1.0, target.norm())) {
        throw InputError(robots[static_cast<std::size_t>(i)].where,
                         "robot '" + scenario.model.robot(i).name + "' cannot follow the object's initial twist");
      }
      state.v.segment(offset, n) = v_i;
    }
  }
  return scenario;
}

}  // namespace

Scenario loadScenario(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  const std::string base = std::filesystem::absolute(path).parent_path().string();
  return buildScenario(root, path, base);
}

Scenario loadScenarioFromString(const std::string& text, const std::string& source_name,
                                const std::string& base_directory) {
  return buildScenario(YamlNode::loadString(text, source_name), source_name, base_directory);
}

std::string TaskIssue::describe() const {
  return InputError(where, "at t = " + format(time, 3) + " s, robot '" + robot + "': " + message).what();
}

double TaskSpec::trajectoryEnd() const {
  if (!object_trajectory.empty()) return object_trajectory.back().time;
  if (!joint_trajectory.empty()) return joint_trajectory.back().time;
  return 0;
}

namespace {
Eigen::Matrix3d expRotation(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  return angle > 0 ? Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

// Quintic blend σ(s) = 10 s³ − 15 s⁴ + 6 s⁵, s = (t − t_k−1)/T, between the waypoints around t,
// with its time derivatives (zero at both waypoints).
struct Blend {
  std::size_t k = 1;
  double value = 0, rate = 0, acceleration = 0;  ///< σ, dσ/dt (1/s), d²σ/dt² (1/s²)
};
template <typename Waypoints>
Blend blendBetween(const Waypoints& w, double t) {
  Blend b;
  while (b.k + 1 < w.size() && w[b.k].time < t) ++b.k;
  const double T = w[b.k].time - w[b.k - 1].time;
  const double s = std::clamp((t - w[b.k - 1].time) / T, 0.0, 1.0);
  b.value = s * s * s * (10 - 15 * s + 6 * s * s);
  b.rate = 30 * s * s * (1 - s) * (1 - s) / T;
  b.acceleration = 60 * s * (1 - s) * (1 - 2 * s) / (T * T);
  return b;
}
}  // namespace

ObjectMotion objectMotionAt(const TaskSpec& task, const Eigen::Vector3d& com_O, double t) {
  const auto& w = task.object_trajectory;
  COOPDYN_DEMAND(w.size() >= 2, "the task has no object trajectory");
  const Blend b = blendBetween(w, t);
  const Transform& A = w[b.k - 1].X_WO;
  const Transform& B = w[b.k].X_WO;
  const Eigen::Vector3d theta = rotationVector<double>(B.rotation() * A.rotation().transpose());
  const Eigen::Vector3d dp = B.translation() - A.translation();
  ObjectMotion motion;
  motion.X_WO = Transform(expRotation(b.value * theta) * A.rotation(), A.translation() + b.value * dp);
  // R = exp(σ θ̂) R_A about a fixed axis: ω = σ̇ θ, α = σ̈ θ; the point C at r = R c from O.
  const Eigen::Vector3d omega = b.rate * theta, alpha = b.acceleration * theta;
  const Eigen::Vector3d r = motion.X_WO.rotation() * com_O;
  motion.V_WC = Motion(b.rate * dp + omega.cross(r), omega);
  motion.dV_WC << b.acceleration * dp + alpha.cross(r) + omega.cross(omega.cross(r)), alpha;
  return motion;
}

Transform objectPoseAt(const TaskSpec& task, double t) {
  const auto& w = task.object_trajectory;
  if (w.empty()) return Transform::Identity();
  if (w.size() == 1) return w.front().X_WO;
  return objectMotionAt(task, Eigen::Vector3d::Zero(), t).X_WO;
}

JointMotion leadJointMotionAt(const TaskSpec& task, double t) {
  const auto& w = task.joint_trajectory;
  COOPDYN_DEMAND(w.size() >= 2, "the task has no joint trajectory");
  const Blend b = blendBetween(w, t);
  const Eigen::VectorXd dq = w[b.k].q - w[b.k - 1].q;
  return {w[b.k - 1].q + b.value * dq, b.rate * dq, b.acceleration * dq};
}

Eigen::VectorXd leadJointsAt(const TaskSpec& task, double t) { return leadJointMotionAt(task, t).q; }

Transform objectPoseAlongTask(const Scenario& scenario, double t) {
  const TaskSpec& task = scenario.task;
  if (!task.object_trajectory.empty()) return objectPoseAt(task, t);
  if (task.joint_trajectory.empty()) return scenario.initial_state.X_WO;
  const CooperatingRobot& lead = scenario.model.robot(task.joint_trajectory_robot);
  const Transform X_WE = lead.X_WB * framePlacement(lead.model, leadJointsAt(task, t), lead.end_effector);
  return X_WE * scenario.model.grasp(task.joint_trajectory_robot).X_OG.inverse();
}

void closedChainMotionAt(const Scenario& scenario, double t, CooperativeData& data, ClosedChainMotion& motion) {
  const CooperativeModel& model = scenario.model;
  const TaskSpec& task = scenario.task;
  CooperativeState& state = motion.state;
  const int lead = task.joint_trajectory.empty() ? -1 : task.joint_trajectory_robot;
  Eigen::Matrix<double, 6, 1> dV = Eigen::Matrix<double, 6, 1>::Zero();
  state.v.setZero();
  motion.ddq.setZero();
  if (lead >= 0) {
    const JointMotion joints = leadJointMotionAt(task, t);
    const int n = model.robot(lead).model.nv(), offset = model.jointOffset(lead);
    state.q.segment(offset, n) = joints.q;
    state.v.segment(offset, n) = joints.v;
    motion.ddq.segment(offset, n) = joints.a;
    state.X_WO = objectPoseAlongTask(scenario, t);
  } else if (!task.object_trajectory.empty()) {
    const ObjectMotion object = objectMotionAt(task, model.object().com_O, t);
    state.X_WO = object.X_WO;
    state.V_WC = object.V_WC;
    dV = object.dV_WC;
  } else {
    state.X_WO = scenario.initial_state.X_WO;
    state.V_WC = Motion::Zero();
  }
  // Every other robot's joints by inverse kinematics from its previous configuration.
  for (int i = 0; i < model.numRobots(); ++i) {
    if (i == lead) continue;
    const auto& robot = model.robot(i);
    const int n = robot.model.nv(), offset = model.jointOffset(i);
    const Transform X_BG = robot.X_WB.inverse() * state.X_WO * model.grasp(i).X_OG;
    InverseKinematicsOptions options;
    options.respect_limits = false;
    const auto result = inverseKinematics(robot.model, data.robot[static_cast<std::size_t>(i)], robot.end_effector,
                                          X_BG, state.q.segment(offset, n), options);
    if (!result.converged) {
      throw InputError(task.trajectory_location, "at t = " + format(t, 3) + " s, robot '" + robot.name +
                                                     "': the grasp leaves the workspace: the closest pose is " +
                                                     format(result.position_error * 1e3, 2) + " mm and " +
                                                     format(result.orientation_error / kDeg, 2) + " deg away");
    }
    state.q.segment(offset, n) = result.q;
  }
  if (lead >= 0) {
    completeMotionFromRobot(model, data, lead, motion);
  } else {
    motion.dV_WC = dV;
    completeMotionFromObject(model, data, motion);
  }
}

std::vector<TaskIssue> checkTask(const Scenario& scenario) {
  std::vector<TaskIssue> issues;
  const CooperativeModel& model = scenario.model;
  const double end = scenario.task.trajectoryEnd();
  const int samples = scenario.task.hasTrajectory() ? std::max(2, static_cast<int>(std::ceil(end * 100)) + 1) : 1;
  std::vector<RobotData> data;
  for (int i = 0; i < model.numRobots(); ++i) data.emplace_back(model.robot(i).model);
  Eigen::VectorXd q = scenario.initial_state.q;
  std::vector<bool> reported(static_cast<std::size_t>(model.numRobots()), false);
  for (int s = 0; s < samples; ++s) {
    const double t = samples == 1 ? 0.0 : end * s / (samples - 1);
    const Transform X_WO = objectPoseAlongTask(scenario, t);
    for (int i = 0; i < model.numRobots(); ++i) {
      if (reported[static_cast<std::size_t>(i)]) continue;
      const auto& robot = model.robot(i);
      const int n = robot.model.nv(), offset = model.jointOffset(i);
      RobotData& rd = data[static_cast<std::size_t>(i)];
      const Transform X_BG = robot.X_WB.inverse() * X_WO * model.grasp(i).X_OG;
      InverseKinematicsOptions options;
      options.respect_limits = false;
      InverseKinematicsResult<double> result;
      if (i == scenario.task.joint_trajectory_robot) {
        result.q = leadJointsAt(scenario.task, t);  // prescribed: nothing to solve
        result.converged = true;
      } else {
        result = inverseKinematics(robot.model, rd, robot.end_effector, X_BG, q.segment(offset, n), options);
      }
      auto report = [&](const std::string& message) {
        const InputLocation where = scenario.task.hasTrajectory() ? scenario.task.trajectory_location
                                                                  : InputLocation(scenario.source);
        issues.push_back({t, robot.name, message, where});
        reported[static_cast<std::size_t>(i)] = true;
      };
      if (!result.converged) {
        report("the grasp leaves the workspace: the closest pose is " + format(result.position_error * 1e3, 2) +
               " mm and " + format(result.orientation_error / kDeg, 2) + " deg away");
        continue;
      }
      q.segment(offset, n) = result.q;
      for (int j = 0; j < n; ++j) {
        if (result.q[j] < robot.model.joint(j).position_lower - 1e-9 ||
            result.q[j] > robot.model.joint(j).position_upper + 1e-9) {
          report("joint " + std::to_string(j) + " leaves its limits (" + format(result.q[j] / kDeg, 2) + " deg)");
          break;
        }
      }
      if (reported[static_cast<std::size_t>(i)]) continue;
      // Singular when the smallest singular value of the constrained rows of J is tiny.
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J =
          computeFrameJacobian(robot.model, rd, result.q, robot.end_effector, ReferenceFrame::kWorld);
      const Eigen::MatrixXd A = model.wrenchBasis(i).transpose() *
                                [&] {
                                  const Eigen::Matrix3d R = (robot.X_WB.rotation().transpose() * X_WO.rotation() *
                                                             model.grasp(i).X_OG.rotation()).transpose();
                                  Eigen::Matrix<double, 6, Eigen::Dynamic> Jg(6, n);
                                  Jg.topRows<3>() = R * J.topRows<3>();
                                  Jg.bottomRows<3>() = R * J.bottomRows<3>();
                                  return Jg;
                                }();
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
      const auto& sigma = svd.singularValues();
      if (sigma.size() < A.rows() || sigma[sigma.size() - 1] < 1e-4 * std::max(1.0, sigma[0])) {
        report("the arm is at a singular configuration (smallest singular value of its grasp Jacobian " +
               format(sigma.size() ? sigma[sigma.size() - 1] : 0.0, 6) + ")");
      }
    }
  }
  return issues;
}

}  // namespace coopdyn::io
