#include "coopdyn/task/initial_state.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/common/numerics.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "task_detail.hpp"

namespace coopdyn {

using detail::kDegree;

namespace {

// The given joints must put E within 1 mm and 0.5° of G; inverse kinematics then closes the rest.
Eigen::VectorXd refineGivenJoints(const CooperatingRobot& robot, RobotData& data, const Transform& X_BG,
                                  const RobotStart& start, const InverseKinematicsOptions& options) {
  forwardKinematics(robot.model, data, *start.q);
  const Transform X_BE = updateFramePlacement(robot.model, data, robot.end_effector);
  const double position = (X_BE.translation() - X_BG.translation()).norm();
  const double angle = options.orientation ? orientationError<double>(X_BG.rotation(), X_BE.rotation()).norm() : 0.0;
  if (position > 1e-3 || angle > 0.5 * kDegree) {
    throw InputError(start.where, "the initial configuration of robot '" + robot.name +
                                      "' does not close its grasp: the end-effector is " +
                                      formatNumber(position * 1e3, 2) + " mm and " + formatNumber(angle / kDegree, 2) +
                                      " deg from the grasp frame");
  }
  const auto refined = inverseKinematics(robot.model, data, robot.end_effector, X_BG, *start.q, options);
  return refined.converged ? refined.q : *start.q;
}

void demandWithinLimits(const CooperatingRobot& robot, const RobotStart& start, const Eigen::VectorXd& q) {
  const auto& model = robot.model;
  for (int j = 0; j < model.nv(); ++j) {
    if (q[j] < model.joint(j).position_lower - 1e-9 || q[j] > model.joint(j).position_upper + 1e-9) {
      throw InputError(start.where, "robot '" + robot.name + "', joint " + std::to_string(j) + " starts at " +
                                        formatNumber(q[j] / kDegree, 2) + " deg, outside its limits [" +
                                        formatNumber(model.joint(j).position_lower / kDegree, 2) + ", " +
                                        formatNumber(model.joint(j).position_upper / kDegree, 2) + "] deg");
    }
  }
}

// The inverse kinematics seeds of a robot without given joints: its seed, zero, and the middle of
// its limits (zero for a joint without limits).
std::vector<Eigen::VectorXd> inverseKinematicsSeeds(const CooperatingRobot& robot, const RobotStart& start) {
  const int n = robot.model.nv();
  std::vector<Eigen::VectorXd> seeds;
  if (start.preferred) seeds.push_back(*start.preferred);
  if (start.ik_seed) seeds.push_back(*start.ik_seed);
  const Eigen::VectorXd lower = robot.model.positionLowerLimits(), upper = robot.model.positionUpperLimits();
  Eigen::VectorXd middle = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    if (std::isfinite(lower[j]) && std::isfinite(upper[j])) middle[j] = 0.5 * (lower[j] + upper[j]);
  }
  seeds.push_back(Eigen::VectorXd::Zero(n));
  seeds.push_back(middle);
  return seeds;
}

void demandStartSizes(const CooperatingRobot& robot, const RobotStart& start) {
  const int n = robot.model.nv();
  COOPDYN_DEMAND(!start.q || start.q->size() == n, expectedGot("initial joints of robot '" + robot.name + "'", n,
                                                               start.q ? start.q->size() : 0));
  COOPDYN_DEMAND(!start.ik_seed || start.ik_seed->size() == n,
                 expectedGot("seed joints of robot '" + robot.name + "'", n, start.ik_seed ? start.ik_seed->size() : 0));
  COOPDYN_DEMAND(!start.preferred || start.preferred->size() == n,
                 expectedGot("preferred joints of robot '" + robot.name + "'", n, start.preferred ? start.preferred->size() : 0));
}

// A solution q of the grasp slid along the robot's self-motion towards q_pref: steps
// Δq = ½ (1 − J⁺ J)(q_pref − q), J⁺ = Jᵀ (J Jᵀ)⁻¹, each clamped to the limits and closed onto the
// grasp again by inverse kinematics, until the self-motion part vanishes (1e-9) or a step would
// take it further from q_pref (a limit in the way). A robot without
// self-motion (J of full column rank) stays where it is.
Eigen::VectorXd slideTowardsPreferred(const CooperatingRobot& robot, RobotData& data, const Transform& X_BG, Eigen::VectorXd q,
                                      const Eigen::VectorXd& preferred, const InverseKinematicsOptions& options) {
  const RobotModel& model = robot.model;
  if (model.nv() <= (options.orientation ? 6 : 3)) return q;
  const Eigen::VectorXd lower = model.positionLowerLimits(), upper = model.positionUpperLimits();
  for (int iteration = 0; iteration < 200; ++iteration) {
    forwardKinematics(model, data, q);
    frameJacobian(model, data, robot.end_effector, ReferenceFrame::kBase, data.J);
    const Eigen::MatrixXd J = data.J.topRows(options.orientation ? 6 : 3);
    const Eigen::VectorXd towards = preferred - q;
    const Eigen::MatrixXd JJt = J * J.transpose();
    const Eigen::VectorXd self_motion = towards - J.transpose() * JJt.ldlt().solve(J * towards);
    if (self_motion.norm() < 1e-9) break;
    const Eigen::VectorXd candidate = (q + 0.5 * self_motion).cwiseMax(lower).cwiseMin(upper);
    const auto closed = inverseKinematics(model, data, robot.end_effector, X_BG, candidate, options);
    if (!closed.converged || (preferred - closed.q).norm() > towards.norm() + 1e-12) break;
    q = closed.q;
  }
  return q;
}

}  // namespace

Eigen::VectorXd closeGrasp(const CooperatingRobot& robot, const Transform& X_WG, const RobotStart& start, ContactType contact) {
  demandStartSizes(robot, start);
  RobotData data(robot.model);
  const Transform X_BG = robot.X_WB.inverse() * X_WG;
  InverseKinematicsOptions options;
  options.max_iterations = 500;
  options.orientation = contact != ContactType::kPointWithFriction;
  if (start.q) return refineGivenJoints(robot, data, X_BG, start, options);
  InverseKinematicsResult<double> best;
  best.position_error = std::numeric_limits<double>::infinity();
  std::optional<Eigen::VectorXd> nearest;
  for (const auto& seed : inverseKinematicsSeeds(robot, start)) {
    const auto result = inverseKinematics(robot.model, data, robot.end_effector, X_BG, seed, options);
    if (result.converged && !start.preferred) return result.q;
    if (result.converged) {
      const Eigen::VectorXd q = slideTowardsPreferred(robot, data, X_BG, result.q, *start.preferred, options);
      if (!nearest || (q - *start.preferred).norm() < (*nearest - *start.preferred).norm()) nearest = q;
    }
    if (result.position_error < best.position_error) best = result;
  }
  if (nearest) return *nearest;
  throw InputError(start.where, "robot '" + robot.name + "' cannot reach its grasp from its base: the closest pose found is " +
                                    formatNumber(best.position_error * 1e3, 2) + " mm and " +
                                    formatNumber(best.orientation_error / kDegree, 2) +
                                    " deg away (give initial_joints_deg or ik_seed_deg, or move the base)");
}

Eigen::VectorXd reachSurfacePoint(const CooperatingRobot& robot, const Eigen::Vector3d& p_W, const std::string& surface,
                                  const RobotStart& start, const InputLocation& where) {
  demandStartSizes(robot, start);
  RobotData data(robot.model);
  InverseKinematicsOptions options;
  options.orientation = false;
  const Transform X_BF(Eigen::Matrix3d::Identity(), robot.X_WB.inverse().transformPoint(p_W));
  std::vector<Eigen::VectorXd> seeds = inverseKinematicsSeeds(robot, start);
  if (start.q) seeds.insert(seeds.begin(), *start.q);
  for (const Eigen::VectorXd& seed : seeds) {
    const InverseKinematicsResult<double> result = inverseKinematics(robot.model, data, robot.end_effector, X_BF, seed, options);
    if (result.converged) return result.q;
  }
  throw InputError(where, "robot '" + robot.name + "' cannot reach its contact point (" + formatNumber(p_W.x(), 3) + ", " +
                              formatNumber(p_W.y(), 3) + ", " + formatNumber(p_W.z(), 3) + ") m on surface '" + surface +
                              "' within its joint limits");
}

CooperativeState closedInitialState(const CooperativeModel& model, const TaskMotion& motion, const Transform& X_WO,
                                    const std::vector<RobotStart>& given_starts, const Motion& V_WC) {
  demandTaskMotionFits(model, motion);
  const auto L = static_cast<std::size_t>(model.numRobots());
  COOPDYN_DEMAND(given_starts.empty() || given_starts.size() == L,
                 expectedGot("robot starts", static_cast<long>(L), static_cast<long>(given_starts.size())));
  std::vector<RobotStart> starts = given_starts;
  starts.resize(L);
  CooperativeState state;
  state.q = Eigen::VectorXd::Zero(model.nv());
  state.v = Eigen::VectorXd::Zero(model.nv());
  state.X_WO = X_WO;
  state.V_WC = Motion::Zero();
  if (motion.lead_joints) {
    // The lead robot starts at its first waypoint, and the object where it holds it.
    const auto lead = static_cast<std::size_t>(motion.lead_robot);
    const CooperatingRobot& robot = model.robot(motion.lead_robot);
    starts[lead].q = motion.lead_joints->waypoints().front().q;
    const Transform X_WE = robot.X_WB * framePlacement(robot.model, *starts[lead].q, robot.end_effector);
    state.X_WO = X_WE * model.grasp(motion.lead_robot).X_OG.inverse();
  } else if (motion.object) {
    state.X_WO = motion.object->waypoints().front().X_WO;
  }
  for (std::size_t i = 0; i < L; ++i) {
    const int r = static_cast<int>(i);
    const CooperatingRobot& robot = model.robot(r);
    const Eigen::VectorXd q = closeGrasp(robot, state.X_WO * model.grasp(r).X_OG, starts[i], model.grasp(r).contact);
    demandWithinLimits(robot, starts[i], q);
    state.q.segment(model.jointOffset(r), q.size()) = q;
  }
  if (V_WC.toVector().isZero()) return state;
  // Joint velocities that follow the twist: the least-norm solution of A_i q̇_i = W_iᵀ V.
  state.V_WC = V_WC;
  CooperativeData data(model);
  updateClosedChainKinematics(model, data, state);
  for (int i = 0; i < model.numRobots(); ++i) {
    const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
    const int k = model.contactDimension(i), c = model.contactOffset(i);
    const Eigen::MatrixXd A_i = data.A.block(c, offset, k, n);
    const Eigen::VectorXd target = data.W.middleCols(c, k).transpose() * model.objectComponents(V_WC.toVector());
    const AffineFamily solutions = affineFamily(A_i, target);
    if (!solutions.solvesExactly(target)) {
      throw InputError(starts[static_cast<std::size_t>(i)].where,
                       "robot '" + model.robot(i).name + "' cannot follow the object's initial twist");
    }
    state.v.segment(offset, n) = solutions.particular;
  }
  return state;
}

}  // namespace coopdyn
