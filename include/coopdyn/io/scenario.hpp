// A cooperative scenario as a user writes it in YAML (docs/scenario.md): robots, object, grasps,
// the task and the output settings, loaded, checked and turned into a CooperativeModel with a
// closed initial state.
#pragma once

#include <string>
#include <vector>

#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_motion.hpp"
#include "coopdyn/cooperative/cooperative_model.hpp"
#include "coopdyn/distribution/load_limits.hpp"
#include "coopdyn/simulation/simulate.hpp"

namespace coopdyn::io {

enum class TorqueChoice { kZero, kHold, kConstant };

/// One pose along the object's trajectory.
struct ObjectWaypoint {
  double time = 0;  ///< s
  Transform X_WO;
};

/// One configuration along a robot's joint trajectory.
struct JointWaypoint {
  double time = 0;    ///< s
  Eigen::VectorXd q;  ///< rad (or m)
};

enum class TaskAnalysis {
  kSimulate,         ///< forward dynamics under the torque law
  kLoadDistribution  ///< inverse dynamics along the trajectory, distributed by criteria
};

/// What a load-distribution task computes (docs/scenario.md, "load_distribution").
struct LoadDistributionTask {
  double sample_rate = 100;  ///< Hz along the trajectory
  bool min_torque = true;    ///< minimum Σ τ² (Zhao eq. 8–10)
  bool min_power = true;     ///< minimum Σ (q̇ τ)² (eq. 13 with velocity weights), lexicographic
  bool limited = false;      ///< minimum Σ τ² within torque limits and friction cones (QP)
  int single_robot = -1;     ///< a robot that also carries the object alone, for comparison
  double criterion_tolerance = 1e-2;  ///< δ of distributeLoadLexicographic for min_power
  LoadLimitOptions limits;
};

struct TaskSpec {
  TaskAnalysis analysis = TaskAnalysis::kSimulate;
  LoadDistributionTask distribution;
  double duration = 1.0;
  double time_step = 1e-3;
  TorqueChoice torques = TorqueChoice::kHold;
  Eigen::VectorXd constant_torques;  ///< N, with kConstant
  double squeeze = 0;                ///< N, with kHold: compression between two grasps
  Eigen::Matrix<double, 6, 1> initial_object_twist = Eigen::Matrix<double, 6, 1>::Zero();
  ConstraintStabilization stabilization{20.0, 20.0};
  /// Optional trajectory of the object (interpolated with a quintic between waypoints), for the
  /// checks along the task and for the analyses that follow a motion.
  std::vector<ObjectWaypoint> object_trajectory;
  /// Or: one robot's joints along a trajectory (quintic between waypoints); the object follows
  /// that robot's end-effector (its grasp must be rigid) and the other robots follow the object.
  int joint_trajectory_robot = -1;
  std::vector<JointWaypoint> joint_trajectory;
  InputLocation trajectory_location;  ///< where the trajectory is written, for messages

  bool hasTrajectory() const { return !object_trajectory.empty() || !joint_trajectory.empty(); }
  double trajectoryEnd() const;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  ///< the file it came from
  CooperativeModel model;
  CooperativeState initial_state;
  TaskSpec task;
  int record_every = 10;
  std::vector<std::string> robot_sources;  ///< per robot: "built-in puma560", "URDF arm.urdf", "DH table"
};

/// Loads and validates a scenario; every problem is an InputError naming file, line and field.
Scenario loadScenario(const std::string& path);
/// The same from YAML text; relative paths resolve against base_directory.
Scenario loadScenarioFromString(const std::string& text, const std::string& source_name,
                                const std::string& base_directory);

/// The object's pose along the task's object trajectory at time t (quintic blend between
/// waypoints, zero velocity and acceleration at each waypoint).
Transform objectPoseAt(const TaskSpec& task, double t);
/// The same with its twist and acceleration at the centre of mass C (com_O: C in O).
struct ObjectMotion {
  Transform X_WO;
  Motion V_WC;                           ///< [v_C; ω], world axes
  Eigen::Matrix<double, 6, 1> dV_WC;     ///< [a_C; α], world axes
};
ObjectMotion objectMotionAt(const TaskSpec& task, const Eigen::Vector3d& com_O, double t);
/// The lead robot's joints along the task's joint trajectory at time t (quintic blend).
Eigen::VectorXd leadJointsAt(const TaskSpec& task, double t);
struct JointMotion {
  Eigen::VectorXd q, v, a;  ///< rad, rad/s, rad/s²
};
JointMotion leadJointMotionAt(const TaskSpec& task, double t);
/// The object's pose at time t along whichever trajectory the task has (the initial pose when none).
Transform objectPoseAlongTask(const Scenario& scenario, double t);

/// The whole closed chain's motion at time t along the task: the lead robot's or the object's
/// prescribed motion (at rest when the task has no trajectory), every other robot by inverse
/// kinematics from its joints in `motion` (the previous sample's), then velocities and
/// accelerations by completeMotionFromRobot / completeMotionFromObject. Throws InputError,
/// at the trajectory, when a grasp leaves a robot's workspace.
void closedChainMotionAt(const Scenario& scenario, double t, CooperativeData& data, ClosedChainMotion& motion);

/// A problem found along the task, in the user's terms.
struct TaskIssue {
  double time = 0;
  std::string robot;
  std::string message;
  InputLocation where;  ///< the trajectory's place in the file (or the scenario file)

  /// "file:line:col: field: at t = 1.230 s, robot 'left': message".
  std::string describe() const;
};
/// Solves every robot's inverse kinematics along the object trajectory (sampled at 100 Hz, or
/// at the initial state when there is none) and reports out-of-reach grasps, joint limits and
/// singular configurations.
std::vector<TaskIssue> checkTask(const Scenario& scenario);

/// The built-in demo scenario: examples/two-puma560-box.yaml, embedded at build time.
const std::string& demoScenarioText();

}  // namespace coopdyn::io
