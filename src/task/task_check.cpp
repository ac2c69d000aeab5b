#include "coopdyn/task/task_check.hpp"

#include <algorithm>
#include <functional>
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

// How far the object may move between two instants the check visits, and how many it visits.
constexpr double kCheckDistance = 5e-3;            // m
constexpr double kCheckAngle = 2 * kDegree;        // rad
constexpr int kCheckGrid = 10000;                  // grid instants at most (100 Hz when shorter)
constexpr std::size_t kMaxCheckInstants = 1000000;
constexpr int kMaxBisections = 30;                 // a 10⁶ s motion halved to below 1 ms

bool apart(const Transform& a, const Transform& b) {
  return (a.translation() - b.translation()).norm() > kCheckDistance ||
         rotationVector<double>(b.rotation() * a.rotation().transpose()).norm() > kCheckAngle;
}

// Appends the instants strictly after `from` up to and including `to`, bisecting while the
// object moves too far across an interval; a jump left at the finest bisection is crossed by
// poses along the shortest screw between its two sides.
void appendInstants(const CooperativeTask& task, const CheckInstant& from, const CheckInstant& to, int depth,
                    std::size_t before, std::vector<CheckInstant>& instants) {
  if (before + instants.size() + (apart(from.X_WO, to.X_WO) ? 1 : 0) > kMaxCheckInstants) {
    throw InputError(task.motion.where, "the object's motion is too long to check (more than 10^6 poses 5 mm or 2 deg apart)");
  }
  if (!apart(from.X_WO, to.X_WO)) {
    instants.push_back(to);
    return;
  }
  if (depth < kMaxBisections) {
    const double t = 0.5 * (from.time + to.time);
    const CheckInstant middle{t, objectPoseAlongTask(task, t), true};
    appendInstants(task, from, middle, depth + 1, before, instants);
    appendInstants(task, middle, to, depth + 1, before, instants);
    return;
  }
  // A jump: the poses between its sides, as the object would have to pass through them.
  const Eigen::Vector3d dp = to.X_WO.translation() - from.X_WO.translation();
  const Eigen::Vector3d dtheta = rotationVector<double>(to.X_WO.rotation() * from.X_WO.rotation().transpose());
  const double needed = std::ceil(std::max(dp.norm() / kCheckDistance, dtheta.norm() / kCheckAngle));
  if (!(needed + static_cast<double>(before + instants.size()) <= static_cast<double>(kMaxCheckInstants))) {
    throw InputError(task.motion.where, "the object's reference jumps by " + formatNumber(dp.norm()) + " m at t = " +
                                            formatNumber(to.time, 3) + " s: too far to check (more than 10^6 poses 5 mm apart)");
  }
  const int pieces = static_cast<int>(needed);
  for (int k = 1; k < pieces; ++k) {
    const double s = static_cast<double>(k) / pieces;
    instants.push_back({to.time, Transform(rotationFromVector<double>(s * dtheta) * from.X_WO.rotation(),
                                           from.X_WO.translation() + s * dp), false});
  }
  instants.push_back(to);
}

}  // namespace

// checkInstants' poses, one interval between grid instants at a time, until `visit` returns
// false: a check that stops early (an interrupt, every robot with its issue) builds no more.
void visitCheckInstants(const CooperativeTask& task, const std::function<bool(const CheckInstant&)>& visit) {
  CheckInstant from{0.0, objectPoseAlongTask(task, 0.0), true};
  if (!visit(from) || !task.motion.hasTrajectory()) return;
  // The grid, and every waypoint's time: a step set-point's excursion between two grid instants
  // is then seen, whatever the grid's spacing.
  const double end = task.motion.endTime();
  const int grid = static_cast<int>(std::clamp(std::ceil(end * 100), 1.0, static_cast<double>(kCheckGrid)));
  std::vector<double> times;
  for (int s = 1; s <= grid; ++s) times.push_back(end * s / grid);
  const auto addWaypoints = [&](const auto& waypoints) {
    for (const auto& waypoint : waypoints) {
      if (waypoint.time > 0 && waypoint.time < end) times.push_back(waypoint.time);
    }
  };
  if (task.motion.object) addWaypoints(task.motion.object->waypoints());
  if (task.motion.lead_joints) addWaypoints(task.motion.lead_joints->waypoints());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<CheckInstant> interval;
  std::size_t visited = 1;
  for (const double t : times) {
    interval.clear();
    appendInstants(task, from, {t, objectPoseAlongTask(task, t), true}, 0, visited, interval);
    for (const CheckInstant& instant : interval) {
      if (!visit(instant)) return;
    }
    visited += interval.size();
    from = interval.back();
  }
}

std::vector<CheckInstant> checkInstants(const CooperativeTask& task) {
  std::vector<CheckInstant> instants;
  visitCheckInstants(task, [&](const CheckInstant& instant) {
    instants.push_back(instant);
    return true;
  });
  return instants;
}

TaskCheck checkTask(const CooperativeTask& task, const ProgressCallback& progress) {
  const CooperativeModel& model = task.model;
  TaskCheck check;
  CooperativeData data(model);
  updateClosedChainKinematics(model, data, task.initial_state);
  check.mobility = closedChainMobility(model, data);
  check.unresisted_motion = describeUnresistedMotion(model, data, task.initial_state);
  const InputLocation where = task.motion.hasTrajectory() ? task.motion.where : InputLocation();
  const double end = task.motion.hasTrajectory() ? task.motion.endTime() : 0.0;
  CooperativeState state = task.initial_state;
  state.v.setZero();
  state.V_WC = Motion::Zero();
  std::vector<bool> reported(static_cast<std::size_t>(model.numRobots()), false);
  std::size_t k = 0;
  visitCheckInstants(task, [&](const CheckInstant& instant) {
    if (progress && k++ % 64 == 63 && !progress(end > 0 ? std::min(1.0, instant.time / end) : 1.0)) {
      check.completed = false;
      return false;
    }
    const double t = instant.time;
    state.X_WO = instant.X_WO;
    auto report = [&](int i, const std::string& message) {
      const char* between = instant.on_reference ? "" : " (on its way across a jump in the reference)";
      check.issues.push_back({t, model.robot(i).name, message + between, where});
      reported[static_cast<std::size_t>(i)] = true;
    };
    // Each robot's joints: the lead robot's prescribed ones, the others by inverse kinematics
    // from the previous instant's.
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
    // Every robot has its issue already: the rest of the path can tell nothing more.
    if (std::all_of(reported.begin(), reported.end(), [](bool r) { return r; })) return false;
    updateClosedChainKinematics(model, data, state);
    for (int i = 0; i < model.numRobots(); ++i) {
      if (reported[static_cast<std::size_t>(i)]) continue;
      const auto& robot = model.robot(i);
      const std::string outside = jointOutsideLimits(robot.model, state.q.segment(model.jointOffset(i), robot.model.nv()));
      const std::string singular = outside.empty() ? singularGrasp(model, data, i) : std::string();
      if (!outside.empty() || !singular.empty()) report(i, outside.empty() ? singular : outside);
    }
    return true;
  });
  return check;
}

}  // namespace coopdyn
