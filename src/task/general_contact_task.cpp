#include "coopdyn/task/general_contact_task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coopdyn {

Transform objectReferenceAt(const GeneralContactTask& task, double t) {
  return task.object ? task.object->poseAt(t) : task.initial_state.task.X_WO;
}

namespace {

ObjectTrajectory objectReference(const GeneralContactTask& task) {
  if (task.object) return *task.object;
  const Transform& X_WO = task.initial_state.task.X_WO;
  return ObjectTrajectory({{0.0, X_WO}, {std::max(task.options.duration, 1e-9), X_WO}});
}

GeneralContactMetrics measure(const GeneralContactTask& task, const GeneralContactSimulationResult& plant) {
  const GeneralContactModel& model = task.model;
  GeneralContactMetrics metrics;
  metrics.min_normal_force = std::numeric_limits<double>::infinity();
  metrics.min_structural_margin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < model.numRobots(); ++i) metrics.peak_torque.push_back(Eigen::VectorXd::Zero(model.robot(i).model.nv()));
  const std::vector<int> passive = model.passiveJoints();
  double squares = 0;
  long counted = 0;
  const Eigen::Vector3d& com = model.object().com_O;
  for (const GeneralContactSample& s : plant.samples) {
    for (int c = 0; c < model.numSliding(); ++c) {
      const double error = std::abs(s.lambda_RP[c] - task.sliding[static_cast<std::size_t>(c)].normal_force);
      metrics.min_normal_force = std::min(metrics.min_normal_force, s.lambda_RP[c]);
      metrics.peak_friction_force = std::max(metrics.peak_friction_force, s.lambda_RF.segment<2>(2 * c).norm());
      const Eigen::Vector2d desired = task.sliding[static_cast<std::size_t>(c)].path.motionAt(s.time).q;
      metrics.max_surface_path_error = std::max(metrics.max_surface_path_error, (s.state.task.s_F.segment<2>(2 * c) - desired).norm());
      if (s.time + 1e-12 < task.settle_time) continue;
      metrics.max_normal_force_error = std::max(metrics.max_normal_force_error, error);
      squares += error * error;
      ++counted;
    }
    const Transform X_d = objectReferenceAt(task, s.time);
    metrics.final_workpiece_pose_error = (s.state.task.X_WO.transformPoint(com) - X_d.transformPoint(com)).norm();
    metrics.final_workpiece_orientation_error = orientationError<double>(X_d.rotation(), s.state.task.X_WO.rotation()).norm();
    metrics.max_workpiece_pose_error = std::max(metrics.max_workpiece_pose_error, metrics.final_workpiece_pose_error);
    metrics.max_workpiece_orientation_error = std::max(metrics.max_workpiece_orientation_error, metrics.final_workpiece_orientation_error);
    for (int i = 0; i < model.numRobots(); ++i) {
      Eigen::VectorXd& peak = metrics.peak_torque[static_cast<std::size_t>(i)];
      peak = peak.cwiseMax(s.tau.segment(model.jointOffset(i), peak.size()).cwiseAbs());
    }
    for (const int p : passive) metrics.max_passive_joint_torque = std::max(metrics.max_passive_joint_torque, std::abs(s.tau[p]));
    metrics.max_contact_error = std::max(metrics.max_contact_error, s.contact_error);
    // The paper's structure along the run (eqs. 15–16).
    const TaskJacobian jacobian = taskJacobian(model.contacts(), com, s.state.task);
    const TaskStructure structure = checkTaskStructure(jacobian, taskForceBasis(model.contacts(), com, s.state.task, jacobian));
    metrics.structural_check_residual =
        std::max({metrics.structural_check_residual, structure.kinematic_force, structure.reaction_work});
    metrics.min_structural_margin = std::min({metrics.min_structural_margin, structure.active_margin, structure.friction_margin});
  }
  metrics.rms_normal_force_error = counted > 0 ? std::sqrt(squares / static_cast<double>(counted)) : 0.0;
  if (!plant.samples.empty()) metrics.friction_work = plant.samples.back().friction_work;
  if (model.numSliding() == 0) metrics.min_normal_force = 0;
  metrics.energy_drift_relative = plant.energyDriftRelative();
  metrics.saturated_fraction =
      plant.torque_updates > 0 ? static_cast<double>(plant.saturated_updates) / static_cast<double>(plant.torque_updates) : 0.0;
  return metrics;
}

}  // namespace

GeneralContactRun runGeneralContactTask(const GeneralContactTask& task, const ProgressCallback& progress) {
  HybridMotionForceController controller(task.model, objectReference(task), task.sliding, task.gains, task.options.torque_period);
  GeneralContactRun run;
  run.plant = runHybridControl(task.model, task.initial_state, controller, task.noise, task.options, progress);
  run.metrics = measure(task, run.plant);
  return run;
}

}  // namespace coopdyn
