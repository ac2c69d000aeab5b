#include "coopdyn/task/task_check.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "task_detail.hpp"

namespace coopdyn {

using detail::kDegree;

std::string TaskIssue::describe() const {
  return InputError(where, "at t = " + formatNumber(time, 3) + " s, robot '" + robot + "': " + message).what();
}

namespace {

std::string jointOutsideLimits(const RobotModel& model, const Eigen::VectorXd& q) {
  for (int j = 0; j < model.nv(); ++j) {
    if (q[j] < model.joint(j).position_lower - 1e-9 || q[j] > model.joint(j).position_upper + 1e-9) {
      return "joint " + std::to_string(j) + " leaves its limits (" + formatNumber(q[j] / kDegree, 2) + " deg)";
    }
  }
  return {};
}

// Singular when the smallest singular value of the robot's contact Jacobian A_i (the rows of its
// Jacobian its grasp constrains) is below 1e-4 of the largest (or of 1).
std::string singularGrasp(const CooperativeModel& model, const CooperativeData& data, int i) {
  const int n = model.robot(i).model.nv(), k = model.contactDimension(i);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(data.A.block(model.contactOffset(i), model.jointOffset(i), k, n));
  const auto& sigma = svd.singularValues();
  if (sigma.size() == k && sigma[k - 1] >= 1e-4 * std::max(1.0, sigma[0])) return {};
  return "the arm is at a singular configuration (smallest singular value of its grasp Jacobian " +
         formatNumber(sigma.size() ? sigma[sigma.size() - 1] : 0.0, 6) + ")";
}

}  // namespace

TaskCheck checkTask(const CooperativeTask& task) {
  const CooperativeModel& model = task.model;
  TaskCheck check;
  CooperativeData data(model);
  updateClosedChainKinematics(model, data, task.initial_state);
  check.mobility = closedChainMobility(model, data);
  check.unresisted_motion = describeUnresistedMotion(model, data, task.initial_state);
  const double end = task.motion.endTime();
  const int samples = task.motion.hasTrajectory() ? std::max(2, static_cast<int>(std::ceil(end * 100)) + 1) : 1;
  const InputLocation where = task.motion.hasTrajectory() ? task.motion.where : InputLocation();
  CooperativeState state = task.initial_state;
  state.v.setZero();
  state.V_WC = Motion::Zero();
  std::vector<bool> reported(static_cast<std::size_t>(model.numRobots()), false);
  for (int s = 0; s < samples; ++s) {
    const double t = samples == 1 ? 0.0 : end * s / (samples - 1);
    state.X_WO = objectPoseAlongTask(task, t);
    auto report = [&](int i, const std::string& message) {
      check.issues.push_back({t, model.robot(i).name, message, where});
      reported[static_cast<std::size_t>(i)] = true;
    };
    // Each robot's joints: the lead robot's prescribed ones, the others by inverse kinematics
    // from the previous sample's.
    for (int i = 0; i < model.numRobots(); ++i) {
      if (reported[static_cast<std::size_t>(i)]) continue;
      const auto& robot = model.robot(i);
      const int n = robot.model.nv(), offset = model.jointOffset(i);
      if (i == task.motion.lead_robot && task.motion.lead_joints) {
        state.q.segment(offset, n) = task.motion.lead_joints->motionAt(t).q;
        continue;
      }
      const auto result = detail::jointsOnGrasp(model, data, state, i);
      if (!result.converged) {
        report(i, detail::graspOutOfReach(result));
        continue;
      }
      state.q.segment(offset, n) = result.q;
    }
    updateClosedChainKinematics(model, data, state);
    for (int i = 0; i < model.numRobots(); ++i) {
      if (reported[static_cast<std::size_t>(i)]) continue;
      const auto& robot = model.robot(i);
      const std::string outside = jointOutsideLimits(robot.model, state.q.segment(model.jointOffset(i), robot.model.nv()));
      const std::string singular = outside.empty() ? singularGrasp(model, data, i) : std::string();
      if (!outside.empty() || !singular.empty()) report(i, outside.empty() ? singular : outside);
    }
  }
  return check;
}

}  // namespace coopdyn
