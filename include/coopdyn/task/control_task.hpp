// A closed-loop control run of a cooperative task: which controller, its gains and references,
// its model of the cell (which may be wrong), the sensors' noise and the sampling; and the run's
// tracking and internal-force errors against the references.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "coopdyn/control/closed_loop.hpp"
#include "coopdyn/control/decoupled_controller.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/task/cooperative_task.hpp"

namespace coopdyn {

enum class ControllerType {
  kDecoupled,             ///< Unseren's decoupled position / internal-force controller
  kObjectComputedTorque,  ///< object-level computed torque, minimum-torque distribution, open-loop squeeze
  kPassiveJoint           ///< Tinós & Terra's motion and squeeze control with passive (or failed) joints
};
/// "decoupled", "object_computed_torque", "passive_joint".
const char* controllerTypeName(ControllerType type);
/// InputError naming the known types otherwise.
ControllerType controllerTypeFromName(const std::string& name);

struct ControlTask {
  ControllerType type = ControllerType::kDecoupled;
  /// Gains (every controller); the internal-force integral (decoupled: K_I on e; passive joint:
  /// K_i on the squeeze at C) and parametrization (decoupled).
  DecoupledControllerSettings settings;
  SqueezeProfile squeeze;                ///< the squeeze the grasps must hold (N)
  double object_mass_scale = 1;          ///< the controller's object: the plant's mass and inertia times this
  ClosedLoopOptions loop;                ///< sampling, noise, the plant's integration and its joint faults
  InputLocation where;                   ///< where the user wrote the controller, for messages
};

/// The controller a control task asks for, built on its own model of the cell (the task's, with
/// the object's mass scaled). The object follows the task's object trajectory, or holds its
/// initial pose without one. What the controller's constructor refuses (a passive-joint controller
/// whose faults leave too few actuated joints, a grasp it cannot hold) is an InputError at
/// control.where; `coopdyn check` makes it too, so that it refuses what a run would.
std::unique_ptr<Controller> makeController(const CooperativeTask& task, const ControlTask& control);

/// The errors at one plant sample, against the references at its time.
struct ControlSample {
  ObjectMotion reference;                                ///< the object's reference
  double position_error = 0;                             ///< m: |p_C,d − p_C|, the true state
  double orientation_error = 0;                          ///< rad: |log(R_d Rᵀ)|
  std::vector<Eigen::Vector3d> internal_force_reference; ///< L: the squeeze reference's internal force at each grasp (N, world)
  double internal_force_error = 0;                       ///< N: largest |f_internal − f_internal,ref| over the grasps
  Eigen::VectorXd squeeze;            ///< m·d: each arm's wrench at C minus their mean (squeezeAtCentre), true forces
  Eigen::VectorXd squeeze_reference;  ///< m·d: the same of the squeeze reference
  /// N (or N m): largest |squeeze − reference| over the components the controller controls
  /// (all of arms 1 … m−1's but those its passive joints leave uncontrolled at this time).
  double squeeze_error = 0;         ///< the largest over the controlled components (N or N m, as the table's column)
  double squeeze_force_error = 0;   ///< N: the largest over the controlled force components
  double squeeze_moment_error = 0;  ///< N m: the largest over the controlled moment components
};

struct ControlMetrics {
  double max_object_position_error = 0;       ///< m
  double rms_object_position_error = 0;       ///< m
  double max_object_orientation_error = 0;    ///< rad
  double final_object_position_error = 0;     ///< m
  double final_object_orientation_error = 0;  ///< rad
  double max_internal_force_error = 0;        ///< N
  double rms_internal_force_error = 0;        ///< N
  double max_squeeze_force_error = 0;         ///< N: controlled squeeze force components only
  double rms_squeeze_force_error = 0;         ///< N
  double max_squeeze_moment_error = 0;        ///< N m: controlled squeeze moment components only
  double rms_squeeze_moment_error = 0;        ///< N m
  /// At the run's end: the squeeze components passive joints leave uncontrolled ("robot 'left' n_z").
  std::vector<std::string> uncontrolled_squeeze;
  double max_passive_joint_torque = 0;        ///< N m (or N): what reached a passive or failed joint
  std::vector<Eigen::VectorXd> peak_torque;   ///< per robot, per joint: max |τ| applied (N m or N)
  double saturated_fraction = 0;              ///< control updates an effort limit clipped
  double max_closure_error = 0;               ///< m
};

struct ControlRun {
  ClosedChainMobility mobility;        ///< at the initial state
  ClosedLoopResult loop;               ///< the recorded plant samples (record_every), the readings at them
  std::vector<ControlSample> samples;  ///< one per recorded plant sample
  /// Taken at every plant step, recorded or not.
  ControlMetrics metrics;
};

/// Runs the task under its controller. InputError, naming the time and the robot, when the
/// object's reference leaves a robot's workspace (checkTask); the errors of runSimulation and of
/// the controllers otherwise.
ControlRun runControl(const CooperativeTask& task, const ControlTask& control, const ProgressCallback& progress = {});
/// The same run with a controller of the caller's (one written in Python, a user's own law)
/// in place of `control.type`'s; the loop's sampling, noise and plant are still `control.loop`'s,
/// the metrics measured against the squeeze and the object reference of `task` and `control`.
ControlRun runControl(const CooperativeTask& task, const ControlTask& control, Controller& controller,
                      const ProgressCallback& progress = {});

}  // namespace coopdyn
