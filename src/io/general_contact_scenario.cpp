#include "coopdyn/io/general_contact_scenario.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "coopdyn/task/initial_state.hpp"
#include "scenario_builders.hpp"
#include "table_builder.hpp"
#include "scenario_parts.hpp"
#include "summary_parts.hpp"

namespace coopdyn::io {

namespace {

using detail::kDeg;

Eigen::Vector2d pair(const YamlNode& node) {
  const Eigen::VectorXd v = node.asVector(2);
  return {v[0], v[1]};
}

// A range [a, b] with a < b.
Eigen::Vector2d range(const YamlNode& node, double scale = 1.0) {
  const Eigen::Vector2d r = pair(node) * scale;
  if (!(r[0] < r[1])) node.fail("expected [from, to] with from < to");
  return r;
}

std::shared_ptr<const Surface> parseSurface(const YamlNode& node) {
  node.allowKeys({"name", "plane", "cylinder", "sphere"});
  const int kinds = static_cast<int>(node.has("plane")) + static_cast<int>(node.has("cylinder")) + static_cast<int>(node.has("sphere"));
  if (kinds != 1) node.fail("give exactly one of plane, cylinder or sphere");
  if (node.has("plane")) {
    const YamlNode p = node["plane"];
    p.allowKeys({"frame", "half_extent"});
    const Eigen::Vector2d half = pair(p["half_extent"]);
    if (!(half.minCoeff() > 0)) p["half_extent"].fail("a plane patch's half extents must be > 0 m");
    return std::make_shared<PlaneSurface>(p.has("frame") ? detail::parsePose(p["frame"]) : Transform::Identity(), half);
  }
  if (node.has("cylinder")) {
    const YamlNode c = node["cylinder"];
    c.allowKeys({"frame", "radius", "axial_range", "angle_range_deg"});
    return std::make_shared<CylinderSurface>(c.has("frame") ? detail::parsePose(c["frame"]) : Transform::Identity(),
                                             c["radius"].asPositive(), range(c["axial_range"]),
                                             range(c["angle_range_deg"], kDeg));
  }
  const YamlNode s = node["sphere"];
  s.allowKeys({"frame", "radius", "latitude_limit_deg"});
  const double limit = s["latitude_limit_deg"].asPositive();
  if (!(limit < 90)) s["latitude_limit_deg"].fail("a sphere patch's latitude limit must be below 90° (the poles are off every patch)");
  return std::make_shared<SphereSurface>(s.has("frame") ? detail::parsePose(s["frame"]) : Transform::Identity(), s["radius"].asPositive(),
                                         limit * kDeg);
}

SlidingFriction parseFriction(const YamlNode& node) {
  node.allowKeys({"viscous_K_F", "coulomb_mu", "slip_tolerance"});
  if (node.has("viscous_K_F") == node.has("coulomb_mu")) node.fail("give one friction law: viscous_K_F (s/m) or coulomb_mu");
  if (node.has("viscous_K_F")) {
    const Eigen::Vector2d k = pair(node["viscous_K_F"]);
    if (!(k.minCoeff() >= 0)) node["viscous_K_F"].fail("friction coefficients must be ≥ 0 s/m");
    if (node.has("slip_tolerance")) node["slip_tolerance"].fail("slip_tolerance belongs to Coulomb friction");
    return SlidingFriction::viscous(k.asDiagonal());
  }
  const double mu = node["coulomb_mu"].asPositive(true);
  return SlidingFriction::coulomb(mu, node.has("slip_tolerance") ? node["slip_tolerance"].asPositive() : 1e-4);
}

// `platform: {hexapod: {...}, plate_frame, name_prefix}`: six legs holding the object at X_OP.
HexapodMount parsePlatform(const YamlNode& node, const Transform& X_WO) {
  node.allowKeys({"hexapod", "plate_frame", "name_prefix"});
  const YamlNode h = node["hexapod"];
  h.allowKeys({"base_radius", "plate_radius", "base_half_angle_deg", "plate_half_angle_deg", "stroke"});
  const Eigen::Vector2d stroke = range(h["stroke"]);
  if (!(stroke[0] > 0)) h["stroke"].fail("the legs' stroke must be positive lengths (m)");
  const HexapodGeometry geometry =
      symmetricHexapod(h["base_radius"].asPositive(), h["plate_radius"].asPositive(), h["base_half_angle_deg"].asPositive(true) * kDeg,
                       h["plate_half_angle_deg"].asPositive(true) * kDeg, stroke[0], stroke[1]);
  const Transform X_OP = node.has("plate_frame") ? detail::parsePose(node["plate_frame"]) : Transform::Identity();
  try {
    return mountHexapod(geometry, X_OP, X_WO, node.has("name_prefix") ? node["name_prefix"].asString() : "leg");
  } catch (const InputError& error) {
    node.fail("at the object's initial pose: " + error.message());
  }
}

int robotIndex(const YamlNode& node, const std::vector<CooperatingRobot>& robots) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].name == node.asString()) return static_cast<int>(i);
  }
  node.fail("no robot is named '" + node.asString() + "'");
}

HybridGains parseHybridGains(const YamlNode& node) {
  node.allowKeys({"position", "orientation", "surface", "free_rotation", "normal_force_integral"});
  HybridGains gains;
  const auto pd = [&](const char* key, double& stiffness, double& damping) {
    if (!node.has(key)) return;
    const YamlNode g = node[key];
    g.allowKeys({"stiffness", "damping"});
    if (g.has("stiffness")) stiffness = g["stiffness"].asPositive(true);
    if (g.has("damping")) damping = g["damping"].asPositive(true);
  };
  pd("position", gains.object.position_stiffness, gains.object.position_damping);
  pd("orientation", gains.object.orientation_stiffness, gains.object.orientation_damping);
  pd("surface", gains.surface_stiffness, gains.surface_damping);
  pd("free_rotation", gains.rotation_stiffness, gains.rotation_damping);
  if (node.has("normal_force_integral")) gains.force_integral = node["normal_force_integral"].asPositive(true);
  return gains;
}

}  // namespace

GeneralContactScenario detail::buildGeneralContactScenario(const YamlNode& root, const std::string& path,
                                                   const std::string& base_directory) {
  root.allowKeys({"name", "description", "gravity", "platform", "robots", "object", "surfaces", "contacts", "task",
                  "controller", "output"});
  const Eigen::Vector3d gravity = detail::parseGravity(root);
  const YamlNode object_node = root["object"];
  const RigidObject object = detail::parseObject(object_node);
  const Transform X_WO = detail::parsePose(object_node["pose"]);

  // Surfaces by name.
  std::map<std::string, std::shared_ptr<const Surface>> surfaces;
  if (root.has("surfaces")) {
    for (const YamlNode& node : root["surfaces"].items()) {
      const std::string name = node["name"].asName();
      if (surfaces.count(name)) node["name"].fail("two surfaces are named '" + name + "'");
      surfaces[name] = parseSurface(node);
    }
  }

  // Robots: the platform's legs first, then the listed ones.
  std::vector<CooperatingRobot> robots;
  std::vector<TaskContact> contacts;
  std::vector<std::string> sources, surface_names;
  Eigen::VectorXd leg_joints;
  std::optional<HexapodMount> platform_parts;
  if (root.has("platform")) {
    const HexapodMount& platform = platform_parts.emplace(parsePlatform(root["platform"], X_WO));
    robots = platform.legs;
    contacts = platform.contacts;
    leg_joints = platform.joints;
    sources.assign(robots.size(), "hexapod leg (U-P-S)");
    surface_names.assign(robots.size(), "");
  }
  const std::size_t first_listed = robots.size();
  std::vector<detail::ParsedRobot> parsed;
  if (root.has("robots")) {
    for (const YamlNode& node : root["robots"].items()) {
      parsed.push_back(detail::parseRobot(node, base_directory));
      for (const CooperatingRobot& other : robots) {
        if (other.name == parsed.back().robot.name) node["name"].fail("two robots are named '" + other.name + "'");
      }
      robots.push_back(parsed.back().robot);
      sources.push_back(parsed.back().source);
    }
  }
  if (robots.empty()) root.fail("a general-contact scenario needs robots (or a platform)");

  // One contact per listed robot, and each robot's initial joints on it.
  const YamlNode contact_list = root["contacts"];
  std::vector<std::optional<TaskContact>> listed(robots.size() - first_listed);
  std::vector<Eigen::VectorXd> start(robots.size() - first_listed);
  Eigen::VectorXd s_F;
  std::vector<int> sliding_robots;
  for (const YamlNode& node : contact_list.items()) {
    node.allowKeys({"robot", "rigid", "sliding"});
    const int r = robotIndex(node["robot"], robots);
    if (r < static_cast<int>(first_listed)) node["robot"].fail("the platform's legs hold the object already");
    const auto k = static_cast<std::size_t>(r) - first_listed;
    if (listed[k]) node["robot"].fail("robot '" + robots[std::size_t(r)].name + "' has a contact already");
    if (node.has("rigid") == node.has("sliding")) node.fail("give the contact as rigid: {frame} or sliding: {surface, …}");
    if (node.has("rigid")) {
      const YamlNode rigid = node["rigid"];
      rigid.allowKeys({"frame"});
      const Transform X_OG = rigid.has("frame") ? detail::parsePose(rigid["frame"]) : Transform::Identity();
      listed[k] = TaskContact::rigid(X_OG);
      start[k] = closeGrasp(parsed[k].robot, X_WO * X_OG, parsed[k].start);
      continue;
    }
    const YamlNode sliding = node["sliding"];
    sliding.allowKeys({"surface", "start", "free_rotations", "friction"});
    const YamlNode surface_name = sliding["surface"];
    const auto found = surfaces.find(surface_name.asString());
    if (found == surfaces.end()) surface_name.fail("no surface is named '" + surface_name.asString() + "'");
    const Eigen::Vector2d s0 = pair(sliding["start"]);
    if (!found->second->contains(s0)) {
      sliding["start"].fail("the contact's start (" + formatNumber(s0[0], 4) + ", " + formatNumber(s0[1], 4) + ") is off the " +
                            found->second->describe());
    }
    Eigen::Matrix<double, Eigen::Dynamic, 3> free(0, 3);
    if (sliding.has("free_rotations")) {
      const std::vector<YamlNode> axes = sliding["free_rotations"].items();
      free.resize(static_cast<Eigen::Index>(axes.size()), 3);
      for (std::size_t a = 0; a < axes.size(); ++a) free.row(static_cast<Eigen::Index>(a)) = axes[a].asVector3().transpose();
      if (axes.size() > 3 ||
          !((free * free.transpose() - Eigen::MatrixXd::Identity(free.rows(), free.rows())).norm() <= TaskContact::kOrthonormalTolerance)) {
        sliding["free_rotations"].fail("free rotations must be at most three orthonormal axes (world)");
      }
    }
    const SlidingFriction friction = sliding.has("friction") ? parseFriction(sliding["friction"]) : SlidingFriction{};
    listed[k] = TaskContact::sliding(found->second, free, friction);
    const Eigen::Vector3d p_W = X_WO.transformPoint(found->second->frameAt(s0).r);
    start[k] = reachSurfacePoint(parsed[k].robot, p_W, surface_name.asString(), parsed[k].start, node.location());
    sliding_robots.push_back(r);
    s_F.conservativeResize(s_F.size() + 2);
    s_F.tail<2>() = s0;
  }
  surface_names.resize(first_listed);
  for (std::size_t k = 0; k < listed.size(); ++k) {
    if (!listed[k]) contact_list.fail("robot '" + robots[first_listed + k].name + "' has no contact");
    contacts.push_back(*listed[k]);
    surface_names.push_back("");
  }
  // The contacts in robot order, and s_F in that order too.
  Eigen::VectorXd s_F_ordered(s_F.size());
  {
    int offset = 0;
    for (std::size_t i = first_listed; i < robots.size(); ++i) {
      const auto it = std::find(sliding_robots.begin(), sliding_robots.end(), static_cast<int>(i));
      if (it == sliding_robots.end()) continue;
      s_F_ordered.segment<2>(offset) = s_F.segment<2>(2 * (it - sliding_robots.begin()));
      offset += 2;
    }
  }
  for (std::size_t i = first_listed; i < robots.size(); ++i) {
    if (contacts[i].kind != TaskContact::Kind::kSliding) continue;
    for (const auto& [name, surface] : surfaces) {
      if (surface == contacts[i].surface) surface_names[i] = name;
    }
  }

  GeneralContactModel model = [&] {
    try {
      return GeneralContactModel(robots, object, contacts, gravity);
    } catch (const InputError& error) {
      contact_list.fail(error.message());
    }
  }();
  GeneralContactState initial;
  initial.q = Eigen::VectorXd::Zero(model.nv());
  initial.v = Eigen::VectorXd::Zero(model.nv());
  if (leg_joints.size() > 0) initial.q.head(leg_joints.size()) = leg_joints;
  for (std::size_t k = 0; k < start.size(); ++k) {
    initial.q.segment(model.jointOffset(static_cast<int>(first_listed + k)), start[k].size()) = start[k];
  }
  initial.task.X_WO = X_WO;
  initial.task.V_WC = Motion::Zero();
  initial.task.s_F = s_F_ordered;
  initial.task.s_F_dot = Eigen::VectorXd::Zero(s_F_ordered.size());

  // The task and the controller.
  const YamlNode task_node = root["task"];
  task_node.allowKeys({"duration", "time_step", "object_trajectory", "limits"});
  SimulationOptions options;
  // The contacts' error (m, or rad for a grasp's rotation) and the energy balance with friction's heat.
  options.limits = detail::parseRunLimits(task_node, {"closure_error_m", "energy_drift", "joint_limits"});
  options.duration = task_node["duration"].asPositive();
  if (task_node.has("time_step")) options.time_step = task_node["time_step"].asPositive();
  if (!(options.time_step <= options.duration)) task_node["time_step"].fail("the time step exceeds the duration");
  TaskMotion motion;
  if (task_node.has("object_trajectory")) {
    const YamlNode trajectory = task_node["object_trajectory"];
    detail::parseObjectTrajectory(trajectory, motion);
    detail::demandPoseAgrees(object_node["pose"], X_WO, motion.object->poseAt(0));
    // The platform's legs stay within their stroke at every waypoint, and between them.
    if (platform_parts) {
      if (const auto violation = hexapodStrokeViolation(*platform_parts, *motion.object)) {
        if (violation->waypoint) trajectory["waypoints"].at(*violation->waypoint).fail(violation->message);
        trajectory["waypoints"].fail("between the waypoints, at t = " + formatNumber(violation->time, 3) + " s: " + violation->message);
      }
    }
  }
  if (root.has("output")) {
    const YamlNode output = root["output"];
    output.allowKeys({"record_every"});
    if (output.has("record_every")) {
      options.record_every = output["record_every"].asInt();
      if (options.record_every < 1) output["record_every"].fail("record_every must be ≥ 1");
    }
  }
  // What no run can take (too many steps or recorded samples) is refused here, so check refuses it too.
  try {
    demandRunnable(options);
  } catch (const InputError& error) {
    task_node.fail(error.message());
  }
  const YamlNode controller = root["controller"];
  controller.allowKeys({"type", "period_s", "gains", "sliding", "noise", "settle_s", "active_force"});
  if (controller["type"].asString() != "hybrid_motion_force") {
    controller["type"].fail("unknown controller '" + controller["type"].asString() + "' for general contacts: expected hybrid_motion_force");
  }
  options.torque_period = detail::parseControlPeriod(controller["period_s"], options.time_step);
  std::vector<std::optional<SlidingContactReference>> references(sliding_robots.size());
  if (controller.has("sliding")) {
    for (const YamlNode& node : controller["sliding"].items()) {
      node.allowKeys({"robot", "normal_force_N", "path", "free_rotation_path"});
      const int r = robotIndex(node["robot"], robots);
      int which = 0;
      for (std::size_t i = first_listed; i < static_cast<std::size_t>(r); ++i) which += contacts[i].kind == TaskContact::Kind::kSliding;
      if (contacts[static_cast<std::size_t>(r)].kind != TaskContact::Kind::kSliding) node["robot"].fail("robot '" + robots[std::size_t(r)].name + "' does not slide");
      if (references[static_cast<std::size_t>(which)]) {
        node["robot"].fail("robot '" + robots[std::size_t(r)].name + "' has a sliding reference already: one entry per sliding robot");
      }
      const YamlNode force = node["normal_force_N"];
      if (!(force.asDouble() > 0)) force.fail("the normal force must be > 0 N: a tool can push on the surface, not pull");
      std::vector<JointWaypoint> waypoints = detail::parseWaypoints<JointWaypoint>(
          node["path"], {"time", "s_F"}, [&](const YamlNode& w, JointWaypoint& waypoint) {
            waypoint.q = w["s_F"].asVector(2);
            if (!contacts[static_cast<std::size_t>(r)].surface->contains(waypoint.q)) {
              w["s_F"].fail("the path leaves the " + contacts[static_cast<std::size_t>(r)].surface->describe());
            }
          });
      references[static_cast<std::size_t>(which)] = SlidingContactReference{JointTrajectory(std::move(waypoints)), force.asDouble(), {}};
      if (node.has("free_rotation_path")) {
        const int k_i = contacts[static_cast<std::size_t>(r)].kinematicVariables();
        if (k_i == 0) node["free_rotation_path"].fail("robot '" + robots[std::size_t(r)].name + "' has no free rotations to turn");
        references[static_cast<std::size_t>(which)]->free_rotations = JointTrajectory(detail::parseWaypoints<JointWaypoint>(
            node["free_rotation_path"], {"time", "s_K_deg"},
            [&](const YamlNode& w, JointWaypoint& waypoint) { waypoint.q = w["s_K_deg"].asVector(k_i) * kDeg; }));
      }
    }
  }
  std::vector<SlidingContactReference> sliding;
  for (std::size_t c = 0; c < references.size(); ++c) {
    if (!references[c]) controller.fail("sliding contact of robot '" + robots[std::size_t(sliding_robots[c])].name + "' has no path and normal force");
    sliding.push_back(*references[c]);
  }
  // Eq. 8: the workpiece's net wrench commanded in place of its pose.
  std::optional<JointTrajectory> active_force;
  if (controller.has("active_force")) {
    if (motion.object) {
      controller["active_force"].fail("an active-force reference commands the workpiece's net wrench in place of its pose: "
                                      "remove task.object_trajectory, or this");
    }
    active_force = JointTrajectory(detail::parseWaypoints<JointWaypoint>(
        controller["active_force"], {"time", "force_N", "moment_Nm"}, [](const YamlNode& w, JointWaypoint& waypoint) {
          waypoint.q.resize(6);
          waypoint.q << w["force_N"].asVector3(), w.has("moment_Nm") ? w["moment_Nm"].asVector3() : Eigen::Vector3d::Zero();
        }));
  }
  // The hybrid controller reads each sliding tool's normal force, no wrist moment.
  if (controller.has("noise") && controller["noise"].has("moment_Nm") && controller["noise"]["moment_Nm"].asDouble() != 0) {
    controller["noise"]["moment_Nm"].fail("the hybrid controller reads each sliding tool's normal force only, no wrist "
                                          "moment: remove it");
  }
  GeneralContactTask task{std::move(model), initial, motion.object, std::move(sliding), std::move(active_force),
                          controller.has("gains") ? parseHybridGains(controller["gains"]) : HybridGains{},
                          controller.has("noise") ? detail::parseNoise(controller["noise"]) : MeasurementNoise{}, options,
                          controller.has("settle_s") ? controller["settle_s"].asPositive(true) : 0.05};
  // The controller's own checks (actuation counts), at the controller's field.
  try {
    demandControllable(task);
  } catch (const InputError& error) {
    controller.fail(error.message());
  }
  return GeneralContactScenario{root["name"].asName(), root.has("description") ? root["description"].asString() : "", path,
                                sources, surface_names, std::move(task)};
}


GeneralContactScenario loadGeneralContactScenario(const std::string& path) {
  return detail::buildGeneralContactScenario(YamlNode::loadFile(path), path, std::filesystem::path(path).parent_path().string());
}

GeneralContactScenario loadGeneralContactScenarioFromString(const std::string& text, const std::string& source_name,
                                                            const std::string& base_directory) {
  return detail::buildGeneralContactScenario(YamlNode::loadString(text, source_name), source_name, base_directory);
}

namespace {

nlohmann::json robotsJson(const GeneralContactScenario& scenario) {
  const GeneralContactModel& model = scenario.task.model;
  nlohmann::json robots = nlohmann::json::array();
  for (int i = 0; i < model.numRobots(); ++i) {
    const TaskContact& contact = model.contact(i);
    nlohmann::json entry = {{"name", model.robot(i).name},
                            {"source", scenario.robot_sources[static_cast<std::size_t>(i)]},
                            {"joints", model.robot(i).model.nv()},
                            {"actuated", model.robot(i).model.numActuated()},
                            {"contact", contact.kind == TaskContact::Kind::kRigid ? "rigid" : "sliding"}};
    if (contact.kind == TaskContact::Kind::kSliding) {
      entry["surface"] = scenario.surface_names[static_cast<std::size_t>(i)];
      entry["free_rotations"] = contact.kinematicVariables();
      entry["friction"] = contact.friction.law == SlidingFriction::Law::kViscous ? "viscous" : "coulomb";
    }
    robots.push_back(entry);
  }
  return robots;
}

nlohmann::json countsJson(const GeneralContactScenario& scenario) {
  const GeneralContactModel& model = scenario.task.model;
  return {{"scenario", scenario.name},
          {"kind", "general_contacts"},
          {"robots", robotsJson(scenario)},
          {"dof_total", model.nv()},
          {"dof_actuated", model.numActuated()},
          {"end_effector_components", model.numComponents()},
          {"friction_variables", model.numFriction()},
          {"kinematic_variables", model.numKinematic()},
          {"internal_force_dimension", model.numInternal()}};
}

}  // namespace

std::string generalContactCheckJson(const GeneralContactScenario& scenario) {
  const GeneralContactTask& task = scenario.task;
  const TaskJacobian jacobian = taskJacobian(task.model.contacts(), task.model.object().com_O, task.initial_state.task);
  const TaskStructure structure =
      checkTaskStructure(jacobian, taskForceBasis(task.model.contacts(), task.model.object().com_O, task.initial_state.task, jacobian));
  nlohmann::json summary = countsJson(scenario);
  summary["controller"] = "hybrid_motion_force";
  summary["structural_check_residual"] = std::max(structure.kinematic_force, structure.reaction_work);
  summary["structural_margin_min"] = std::min(structure.active_margin, structure.friction_margin);
  summary["ok"] = structure.ok();
  return summary.dump(2);
}

std::string generalContactSummaryJson(const GeneralContactScenario& scenario, const GeneralContactRun& run,
                                      const std::vector<std::string>& files) {
  const GeneralContactModel& model = scenario.task.model;
  const GeneralContactMetrics& m = run.metrics;
  nlohmann::json summary = countsJson(scenario);
  nlohmann::json peak = nlohmann::json::object();
  for (int i = 0; i < model.numRobots(); ++i) {
    const Eigen::VectorXd& p = m.peak_torque[static_cast<std::size_t>(i)];
    peak[model.robot(i).name] = std::vector<double>(p.data(), p.data() + p.size());
  }
  summary["analysis"] = "general_contacts";
  summary["controller"] = "hybrid_motion_force";
  summary["control_period_s"] = scenario.task.options.torque_period;
  summary["duration_s"] = run.plant.samples.back().time;
  summary["samples"] = run.plant.samples.size();
  summary["control_updates"] = run.plant.torque_updates;
  // No step at or after settle_s: no error was measured (null, not 0).
  const auto measured = [&](double value) { return m.normal_force_measured ? nlohmann::json(value) : nlohmann::json(nullptr); };
  summary["max_normal_force_error_N"] = measured(m.max_normal_force_error);
  summary["rms_normal_force_error_N"] = measured(m.rms_normal_force_error);
  summary["normal_force_error_from_s"] = scenario.task.settle_time;
  summary["min_normal_force_N"] = m.min_normal_force;
  summary["max_surface_path_error_m"] = m.max_surface_path_error;
  summary["max_workpiece_pose_error_m"] = m.max_workpiece_pose_error;
  summary["max_workpiece_orientation_error_rad"] = m.max_workpiece_orientation_error;
  summary["max_object_position_error_m"] = m.max_workpiece_pose_error;
  summary["max_object_orientation_error_rad"] = m.max_workpiece_orientation_error;
  const bool active = scenario.task.active_force.has_value();
  summary["max_active_force_error_N"] = active ? nlohmann::json(m.max_active_force_error) : nlohmann::json(nullptr);
  summary["max_active_moment_error_Nm"] = active ? nlohmann::json(m.max_active_moment_error) : nlohmann::json(nullptr);
  summary["final_object_position_error_m"] = m.final_workpiece_pose_error;
  summary["final_object_orientation_error_rad"] = m.final_workpiece_orientation_error;
  summary["peak_friction_force_N"] = m.peak_friction_force;
  summary["friction_work_J"] = m.friction_work;
  summary["structural_check_residual"] = m.structural_check_residual;
  summary["structural_margin_min"] = m.min_structural_margin;
  summary["max_contact_error_m"] = m.max_contact_error;
  summary["energy_drift_relative"] = m.energy_drift_relative;
  summary["max_passive_joint_torque_Nm"] = m.max_passive_joint_torque;
  summary["peak_torque_Nm"] = peak;
  summary["saturated_fraction"] = m.saturated_fraction;
  detail::writeJointLimitMargins(summary, model, run.plant.joint_limit_margin);
  summary["status"] = run.plant.failed() ? "failed" : "completed";
  summary["failed_at_s"] = run.plant.failed() ? nlohmann::json(run.plant.failure_time) : nlohmann::json(nullptr);
  summary["error"] = run.plant.failed() ? nlohmann::json(run.plant.failure) : nlohmann::json(nullptr);
  summary["files"] = files;
  return summary.dump(2);
}

std::vector<ResultTable> generalContactTables(const GeneralContactScenario& scenario,
                                              const GeneralContactRun& run) {
  using detail::TableBuilder;
  const GeneralContactModel& model = scenario.task.model;
  const Eigen::Vector3d& com = model.object().com_O;
  TableBuilder motion("general_contact.csv"), joints("general_contact_joints.csv");
  motion.column("time_s");
  joints.column("time_s");
  for (const char* who : {"reference", "true"}) {
    for (const char* a : {"x", "y", "z"}) motion.column(std::string(who) + "_p" + a + "_m");
    for (const char* a : {"x", "y", "z"}) motion.column(std::string(who) + "_rotation_" + a + "_rad");
  }
  std::vector<int> sliding;
  for (int i = 0; i < model.numRobots(); ++i) {
    if (model.contact(i).kind != TaskContact::Kind::kSliding) continue;
    sliding.push_back(i);
    const std::string& p = model.robot(i).name;
    for (const char* c : {"s1", "s2"}) {
      motion.column(p + "." + c + "_m");
      motion.column(p + "." + c + "_reference_m");
    }
    motion.column(p + ".normal_force_N");
    motion.column(p + ".normal_force_reference_N");
    motion.column(p + ".friction_1_N");
    motion.column(p + ".friction_2_N");
    motion.column(p + ".slip_1_m_per_s");
    motion.column(p + ".slip_2_m_per_s");
  }
  for (const char* c : {"kinetic_J", "potential_J", "work_J", "friction_work_J", "contact_error_m"}) motion.column(c);
  for (int i = 0; i < model.numRobots(); ++i) {
    for (int j = 0; j < model.robot(i).model.nv(); ++j) {
      joints.column(model.robot(i).name + ".j" + std::to_string(j) + ".q");
      joints.column(model.robot(i).name + ".j" + std::to_string(j) + ".tau");
    }
  }
  for (const GeneralContactSample& s : run.plant.samples) {
    const Transform X_d = objectReferenceAt(scenario.task, s.time);
    motion.beginRow();
    joints.beginRow();
    motion.value(s.time);
    joints.value(s.time);
    for (const Transform* X : {&X_d, &s.state.task.X_WO}) {
      const Eigen::Vector3d p = X->transformPoint(com), r = rotationVector<double>(X->rotation());
      for (int a = 0; a < 3; ++a) motion.value(p[a]);
      for (int a = 0; a < 3; ++a) motion.value(r[a]);
    }
    for (std::size_t c = 0; c < sliding.size(); ++c) {
      const Eigen::Vector2d desired = scenario.task.sliding[c].path.motionAt(s.time).q;
      for (int a = 0; a < 2; ++a) {
        motion.value(s.state.task.s_F[2 * Eigen::Index(c) + a]);
        motion.value(desired[a]);
      }
      motion.value(s.lambda_RP[Eigen::Index(c)]);
      motion.value(scenario.task.sliding[c].normal_force);
      for (int a = 0; a < 2; ++a) motion.value(s.lambda_RF[2 * Eigen::Index(c) + a]);
      for (int a = 0; a < 2; ++a) motion.value(s.slip[2 * Eigen::Index(c) + a]);
    }
    for (double x : {s.energy.kinetic, s.energy.potential, s.work, s.friction_work, s.contact_error}) motion.value(x);
    motion.endRow();
    for (int j = 0; j < model.nv(); ++j) {
      joints.value(s.state.q[j]);
      joints.value(s.tau[j]);
    }
    joints.endRow();
  }
  return {std::move(motion).table(), std::move(joints).table()};
}

}  // namespace coopdyn::io
