#include "coopdyn/task/control_task.hpp"

#include <algorithm>
#include <cmath>

#include "coopdyn/control/object_computed_torque.hpp"
#include "coopdyn/control/passive_joint_controller.hpp"
#include "coopdyn/task/task_check.hpp"
#include "task_detail.hpp"

namespace coopdyn {

const char* controllerTypeName(ControllerType type) {
  switch (type) {
    case ControllerType::kDecoupled:
      return "decoupled";
    case ControllerType::kObjectComputedTorque:
      return "object_computed_torque";
    case ControllerType::kPassiveJoint:
      return "passive_joint";
  }
  return "?";
}

ControllerType controllerTypeFromName(const std::string& name) {
  for (auto type : {ControllerType::kDecoupled, ControllerType::kObjectComputedTorque, ControllerType::kPassiveJoint}) {
    if (name == controllerTypeName(type)) return type;
  }
  throw InputError("unknown controller type '" + name + "': expected decoupled, object_computed_torque or passive_joint");
}

namespace {

// The cell as the controller knows it: the object's mass and inertia scaled.
CooperativeModel controllerModel(const CooperativeModel& plant, double mass_scale) {
  COOPDYN_DEMAND(std::isfinite(mass_scale) && mass_scale > 0, "the controller's object mass scale must be positive");
  std::vector<CooperatingRobot> robots;
  std::vector<Grasp> grasps;
  for (int i = 0; i < plant.numRobots(); ++i) {
    robots.push_back(plant.robot(i));
    grasps.push_back(plant.grasp(i));
  }
  RigidObject object = plant.object();
  object.mass *= mass_scale;
  object.inertia_C *= mass_scale;
  return CooperativeModel(robots, object, grasps, plant.gravity(), plant.planar());
}

// The object's reference: the task's trajectory, or its initial pose held.
ObjectTrajectory objectReference(const CooperativeTask& task, double duration) {
  if (task.motion.object) return *task.motion.object;
  if (task.motion.lead_joints) {
    throw InputError(task.motion.where, "a controller tracks the object's trajectory: give an object_trajectory, not a "
                                        "joint_trajectory");
  }
  const Transform& X_WO = task.initial_state.X_WO;
  return ObjectTrajectory({{0.0, X_WO}, {std::max(duration, 1.0), X_WO}}, WaypointBlend::kStep);
}

// False when the progress callback stopped the check (an interrupt).
bool demandReferenceInReach(const CooperativeTask& task, const ProgressCallback& progress) {
  const TaskCheck check = checkTask(task, progress);
  if (!check.issues.empty()) {
    const TaskIssue& issue = check.issues.front();
    throw InputError(issue.where, "the object's reference is out of reach at t = " + formatNumber(issue.time, 3) +
                                      " s, robot '" + issue.robot + "': " + issue.message);
  }
  return check.completed;
}

ControlRun interruptedRun(const ClosedChainMobility& mobility) {
  ControlRun run;
  run.mobility = mobility;
  run.loop.plant.completed = false;
  return run;
}

// The squeeze coordinates a controller leaves uncontrolled from each time on (passive joints).
using SplitHistory = std::vector<std::pair<double, std::vector<int>>>;

const std::vector<int>& uncontrolledAt(const SplitHistory& history, double t) {
  static const std::vector<int> none;
  const std::vector<int>* in_force = &none;
  for (const auto& [from, uncontrolled] : history) {
    if (from <= t) in_force = &uncontrolled;
  }
  return *in_force;
}

ControlSample sampleErrors(const CooperativeModel& model, CooperativeData& data, const ObjectTrajectory& reference,
                           const SqueezeProfile& squeeze, const Eigen::VectorXd& unit_squeeze,
                           const std::vector<int>& uncontrolled, const SimulationSample& s) {
  ControlSample sample;
  sample.reference = reference.motionAt(model.object().com_O, s.time);
  const Eigen::Vector3d& c = model.object().com_O;
  sample.position_error = (sample.reference.X_WO.transformPoint(c) - s.state.X_WO.transformPoint(c)).norm();
  sample.orientation_error =
      rotationVector<double>(sample.reference.X_WO.rotation() * s.state.X_WO.rotation().transpose()).norm();
  updateClosedChainKinematics(model, data, s.state);
  const Eigen::VectorXd wanted_F = squeeze.valueAt(s.time) * unit_squeeze;
  const InternalForceReport wanted = internalForceReport(model, data, wanted_F);
  sample.internal_force_reference = wanted.internal_force;
  for (std::size_t i = 0; i < wanted.internal_force.size(); ++i) {
    sample.internal_force_error =
        std::max(sample.internal_force_error, (s.internal.internal_force[i] - wanted.internal_force[i]).norm());
  }
  // The squeeze at C, over arms 1 … m−1's components (the last arm's is minus their sum).
  const int md = model.numRobots() * model.objectDof(), free = md - model.objectDof();
  sample.squeeze = sample.squeeze_reference = Eigen::VectorXd::Zero(md);
  squeezeAtCentre(model, data, s.F, sample.squeeze);
  squeezeAtCentre(model, data, wanted_F, sample.squeeze_reference);
  for (int k = 0; k < free; ++k) {
    if (std::find(uncontrolled.begin(), uncontrolled.end(), k) != uncontrolled.end()) continue;
    const double error = std::abs(sample.squeeze[k] - sample.squeeze_reference[k]);
    sample.squeeze_error = std::max(sample.squeeze_error, error);
    double& kind = squeezeComponentSymbol(model, k)[0] == 'f' ? sample.squeeze_force_error : sample.squeeze_moment_error;
    kind = std::max(kind, error);
  }
  return sample;
}

// The tracking, squeeze and torque metrics, taken at every plant step.
class ControlMetricsAccumulator {
 public:
  ControlMetricsAccumulator(const CooperativeModel& model, const std::vector<JointFault>& faults)
      : model_(model), faults_(faults), passive_(model.passiveJoints()) {
    for (int i = 0; i < model.numRobots(); ++i) m_.peak_torque.push_back(Eigen::VectorXd::Zero(model.robot(i).model.nv()));
  }

  void add(const ControlSample& c, const SimulationSample& s) {
    m_.max_object_position_error = std::max(m_.max_object_position_error, c.position_error);
    m_.max_object_orientation_error = std::max(m_.max_object_orientation_error, c.orientation_error);
    m_.max_internal_force_error = std::max(m_.max_internal_force_error, c.internal_force_error);
    m_.max_squeeze_force_error = std::max(m_.max_squeeze_force_error, c.squeeze_force_error);
    m_.max_squeeze_moment_error = std::max(m_.max_squeeze_moment_error, c.squeeze_moment_error);
    position_squares_ += c.position_error * c.position_error;
    force_squares_ += c.internal_force_error * c.internal_force_error;
    squeeze_force_squares_ += c.squeeze_force_error * c.squeeze_force_error;
    squeeze_moment_squares_ += c.squeeze_moment_error * c.squeeze_moment_error;
    ++count_;
    for (int i = 0; i < model_.numRobots(); ++i) {
      auto& peak = m_.peak_torque[static_cast<std::size_t>(i)];
      peak = peak.cwiseMax(s.tau.segment(model_.jointOffset(i), peak.size()).cwiseAbs());
    }
    for (const int p : passive_) m_.max_passive_joint_torque = std::max(m_.max_passive_joint_torque, std::abs(s.tau[p]));
    for (const JointFault& fault : faults_) {
      if (s.time >= fault.time) m_.max_passive_joint_torque = std::max(m_.max_passive_joint_torque, std::abs(s.tau[fault.joint]));
    }
    m_.final_object_position_error = c.position_error;
    m_.final_object_orientation_error = c.orientation_error;
  }

  ControlMetrics finish(const ClosedLoopResult& loop) const {
    ControlMetrics m = m_;
    const double count = static_cast<double>(std::max<long>(1, count_));
    m.rms_object_position_error = std::sqrt(position_squares_ / count);
    m.rms_internal_force_error = std::sqrt(force_squares_ / count);
    m.rms_squeeze_force_error = std::sqrt(squeeze_force_squares_ / count);
    m.rms_squeeze_moment_error = std::sqrt(squeeze_moment_squares_ / count);
    m.saturated_fraction = loop.plant.saturatedFraction();
    m.max_closure_error = loop.plant.maxClosurePosition();
    return m;
  }

 private:
  const CooperativeModel& model_;
  const std::vector<JointFault>& faults_;
  std::vector<int> passive_;
  ControlMetrics m_;
  double position_squares_ = 0, force_squares_ = 0, squeeze_force_squares_ = 0, squeeze_moment_squares_ = 0;
  long count_ = 0;
};

}  // namespace

namespace {

std::unique_ptr<Controller> constructController(const CooperativeTask& task, const ControlTask& control) {
  const CooperativeModel model = controllerModel(task.model, control.object_mass_scale);
  const ObjectTrajectory reference = objectReference(task, control.loop.plant.duration);
  if (control.type == ControllerType::kObjectComputedTorque) {
    return std::make_unique<ObjectComputedTorqueController>(model, reference, control.squeeze, control.settings.gains,
                                                            control.settings.posture);
  }
  if (control.type == ControllerType::kPassiveJoint) {
    const PassiveJointControllerSettings settings{control.settings.gains, control.settings.internal_force_integral,
                                                  control.loop.plant.faults, control.settings.posture};
    return std::make_unique<PassiveJointController>(model, reference, control.squeeze, settings);
  }
  return std::make_unique<DecoupledController>(model, reference, control.squeeze, control.settings);
}

}  // namespace

std::unique_ptr<Controller> makeController(const CooperativeTask& task, const ControlTask& control) {
  try {
    return constructController(task, control);
  } catch (const InputError& error) {
    if (!error.location().file.empty()) throw;
    throw InputError(control.where, error.message());
  }
}

namespace {

// The closed loop and its metrics (at every plant step), once the task's checks have passed.
ControlRun closeTheLoop(const CooperativeTask& task, const ControlTask& control, Controller& controller,
                        const ClosedChainMobility& mobility, const ProgressCallback& progress) {
  ControlRun run;
  run.mobility = mobility;
  const ObjectTrajectory reference = objectReference(task, control.loop.plant.duration);
  const Eigen::VectorXd unit_squeeze = squeezeTowardsCentre(task.model, 1.0);
  const auto* passive_joint = dynamic_cast<const PassiveJointController*>(&controller);
  CooperativeData data(task.model);
  ControlMetricsAccumulator metrics(task.model, control.loop.plant.faults);
  ControlSample latest;  // the last step's errors when not recorded: a failure keeps that sample
  static const SplitHistory kNoSplit;
  run.loop = runClosedLoop(task.model, task.initial_state, controller, control.loop, progress,
                           [&](const SimulationSample& s, bool recorded) {
                             const SplitHistory& split = passive_joint ? passive_joint->splitHistory() : kNoSplit;
                             ControlSample c = sampleErrors(task.model, data, reference, control.squeeze, unit_squeeze,
                                                            uncontrolledAt(split, s.time), s);
                             metrics.add(c, s);
                             if (recorded) {
                               run.samples.push_back(std::move(c));
                             } else {
                               latest = std::move(c);
                             }
                           });
  if (run.samples.size() < run.loop.plant.samples.size()) run.samples.push_back(std::move(latest));
  run.metrics = metrics.finish(run.loop);
  const SplitHistory& split = passive_joint ? passive_joint->splitHistory() : kNoSplit;
  const double end = run.loop.plant.samples.empty() ? 0.0 : run.loop.plant.samples.back().time;
  for (const int c : uncontrolledAt(split, end)) run.metrics.uncontrolled_squeeze.push_back(squeezeComponentName(task.model, c));
  return run;
}

// A run's progress goes once from 0 to 1: its check along the reference takes the first tenth,
// the closed loop the rest.
constexpr double kCheckShare = 0.1;

ProgressCallback progressPart(const ProgressCallback& progress, double from, double to) {
  if (!progress) return {};
  return [&progress, from, to](double fraction) { return progress(from + (to - from) * fraction); };
}

}  // namespace

ControlRun runControl(const CooperativeTask& task, const ControlTask& control, const ProgressCallback& progress) {
  // The task's checks come before the controller is made: its constructor assumes them.
  const ClosedChainMobility mobility = detail::demandResistingGrasps(task);
  if (!demandReferenceInReach(task, progressPart(progress, 0, kCheckShare))) return interruptedRun(mobility);
  const std::unique_ptr<Controller> controller = makeController(task, control);
  return closeTheLoop(task, control, *controller, mobility, progressPart(progress, kCheckShare, 1));
}

ControlRun runControl(const CooperativeTask& task, const ControlTask& control, Controller& controller,
                      const ProgressCallback& progress) {
  const ClosedChainMobility mobility = detail::demandResistingGrasps(task);
  if (!demandReferenceInReach(task, progressPart(progress, 0, kCheckShare))) return interruptedRun(mobility);
  return closeTheLoop(task, control, controller, mobility, progressPart(progress, kCheckShare, 1));
}

}  // namespace coopdyn
