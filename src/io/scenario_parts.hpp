// Inside the io layer: the pieces of a scenario file that both kinds of cooperative scenario
// (fixed grasps, scenario.cpp; general contacts, general_contact_scenario.cpp) read the same way.
#pragma once

#include <initializer_list>
#include <numbers>
#include <string>
#include <vector>

#include "coopdyn/control/measurement.hpp"
#include "coopdyn/cooperative/cooperative_model.hpp"
#include "coopdyn/task/cooperative_task.hpp"
#include "coopdyn/task/initial_state.hpp"
#include "yaml_reader.hpp"

namespace coopdyn::io::detail {

constexpr double kDeg = std::numbers::pi / 180.0;

/// position and one of rpy_deg, rpy (rad, R = Rz(y) Ry(p) Rx(r)) or quaternion [w, x, y, z].
Transform poseFromFields(const YamlNode& node);
/// The same, with no other key allowed.
Transform parsePose(const YamlNode& node);

struct ParsedRobot {
  CooperatingRobot robot;
  RobotStart start;
  std::string source;  ///< "built-in puma560", "URDF arm.urdf", "DH table"
};
/// InputError at `field` unless every joint of `q` lies within `robot`'s limits (a posture the
/// robot can take: `preferred_joints_deg` and its changes).
void demandPreferredWithinLimits(const YamlNode& field, const RobotModel& robot, const Eigen::VectorXd& q);
/// One entry of `robots:`.
ParsedRobot parseRobot(const YamlNode& node, const std::string& base_directory);
/// The root's `gravity` (m/s², world axes; −9.81 ẑ by default), refused past 1000 m/s² as a slip of units.
Eigen::Vector3d parseGravity(const YamlNode& root);
/// `object:` (its pose is read by the caller).
RigidObject parseObject(const YamlNode& node);
/// `task.object_trajectory` into motion.object.
void parseObjectTrajectory(const YamlNode& trajectory, TaskMotion& motion);
/// InputError at `pose` (object.pose) unless X_given is X_start, where the object's trajectory
/// starts (to 0.1 mm and 10⁻³ rad, as a pose is typed): the object starts where its trajectory does.
void demandPoseAgrees(const YamlNode& pose, const Transform& X_given, const Transform& X_start);

/// `controller.period_s`: seconds, a whole number of the task's time steps.
double parseControlPeriod(const YamlNode& period, double time_step);
/// `controller.noise`.
MeasurementNoise parseNoise(const YamlNode& node);
/// The limits that turn a run gone bad into a failure: the scenario files' defaults (closure
/// 1 mm and 0.01 rad, energy drift 1 %, singularity 1e-5), each overridden by `task.limits`, whose
/// keys may be any of `keys` (of closure_error_m, closure_error_rad, energy_drift, singularity).
RunLimits parseRunLimits(const YamlNode& task, std::initializer_list<const char*> keys);

/// Waypoint times from 0 on, increasing, at most 10⁶ s; at least two waypoints.
template <typename Waypoint, typename ParseRest>
std::vector<Waypoint> parseWaypoints(const YamlNode& waypoints, std::initializer_list<const char*> keys,
                                     const ParseRest& parse_rest) {
  std::vector<Waypoint> result;
  double last_time = -1;
  for (const auto& node : waypoints.items()) {
    node.allowKeys(keys);
    Waypoint w;
    w.time = node["time"].asPositive(true);
    if (!(w.time > last_time)) node["time"].fail("waypoint times must increase");
    if (w.time > 1e6) node["time"].fail("a waypoint more than 10⁶ s (eleven days) into the task: check the units");
    last_time = w.time;
    parse_rest(node, w);
    result.push_back(w);
  }
  if (result.size() < 2) waypoints.fail("a trajectory needs at least two waypoints");
  return result;
}

}  // namespace coopdyn::io::detail
