#include "integration_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "coopdyn/common/error.hpp"

namespace coopdyn::detail {

Eigen::Vector3d dexpInverse(const Eigen::Vector3d& theta, const Eigen::Vector3d& omega) {
  return omega - 0.5 * theta.cross(omega) + theta.cross(theta.cross(omega)) / 12.0;
}

long stepCount(const SimulationOptions& options) {
  if (!(options.time_step > 0) || !(options.duration >= 0) || !std::isfinite(options.duration) || options.record_every < 1) {
    throw InputError("simulation needs a positive time step, a finite duration ≥ 0 and record_every ≥ 1");
  }
  if (options.duration > 0 && options.time_step > options.duration) {
    throw InputError("the time step (" + formatNumber(options.time_step) + " s) exceeds the duration (" +
                     formatNumber(options.duration) + " s)");
  }
  const double steps = std::ceil(options.duration / options.time_step - 1e-9);
  if (steps > kMaxSteps) {
    throw InputError("the run would take " + formatNumber(steps) + " steps of " + formatNumber(options.time_step) + " s for " +
                     formatNumber(options.duration) + " s, more than 10^7 (hours of computing): raise task.time_step to " +
                     formatNumber(options.duration / kMaxSteps) + " s or more, or shorten task.duration");
  }
  if (steps / options.record_every > kMaxRecorded) {
    throw InputError("the run would record " + formatNumber(std::ceil(steps / options.record_every)) +
                     " samples, more than 2 x 10^6 (gigabytes): set output.record_every to " +
                     formatNumber(std::ceil(steps / kMaxRecorded)) + " or more");
  }
  return static_cast<long>(steps);
}

long stepsPerTorqueSample(const SimulationOptions& options) {
  if (options.torque_period == 0) return 1;
  const double ratio = options.torque_period / options.time_step;
  const long steps = std::lround(ratio);
  if (!(options.torque_period > 0) || steps < 1 || std::abs(ratio - static_cast<double>(steps)) > 1e-9 * ratio) {
    std::ostringstream out;
    out << "the control period (" << options.torque_period << " s) must be a whole number of time steps ("
        << options.time_step << " s)";
    throw InputError(out.str());
  }
  return steps;
}

Actuators::Actuators(int nv, std::vector<int> passive, Eigen::VectorXd limits, const std::vector<JointFault>& faults)
    : passive_(std::move(passive)), faults_(faults), limit_(std::move(limits)) {
  for (const JointFault& fault : faults_) {
    if (fault.joint < 0 || fault.joint >= nv || !std::isfinite(fault.time)) {
      throw InputError("a joint fault names joint " + std::to_string(fault.joint) + " of " + std::to_string(nv) +
                       " (or a non-finite time)");
    }
  }
}

bool Actuators::apply(double t, Eigen::VectorXd& tau) const {
  for (const JointFault& fault : faults_) {
    if (t >= fault.time) tau[fault.joint] = 0;
  }
  for (const int p : passive_) tau[p] = 0;
  bool clipped = false;
  for (Eigen::Index j = 0; j < tau.size(); ++j) {
    if (std::abs(tau[j]) > limit_[j]) {
      tau[j] = std::copysign(limit_[j], tau[j]);
      clipped = true;
    }
  }
  return clipped;
}

double Actuators::nextFault(double t) const {
  double next = std::numeric_limits<double>::infinity();
  for (const JointFault& fault : faults_) {
    if (fault.time > t) next = std::min(next, fault.time);
  }
  return next;
}

void EnergyWatch::check(double kinetic, double potential, double work, double dissipated) {
  if (!started_) {
    first_total_ = kinetic + potential;
    first_potential_ = potential;
    started_ = true;
  }
  kinetic_ = std::max(kinetic_, kinetic);
  potential_ = std::max(potential_, std::abs(potential - first_potential_));
  work_ = std::max(work_, std::abs(work) + dissipated);
  const double drift = std::abs(kinetic + potential - first_total_ + dissipated - work);
  drift_ = std::max(drift_, drift);
  if (limit_ > 0 && drift / scale() > limit_) {
    throw NumericalError("the energy balance drifted by " + formatNumber(drift / scale()) +
                         " of the run's energy scale, past the limit of " + formatNumber(limit_) +
                         " (task.limits.energy_drift): the run has gone bad");
  }
}

JointLimitWatch::JointLimitWatch(const CooperativeSystem& model, bool on)
    : model_(model), on_(on), margins_(static_cast<std::size_t>(model.numRobots())) {}

void JointLimitWatch::check(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  constexpr double kSlack = 1e-9;
  for (int i = 0; i < model_.numRobots(); ++i) {
    const RobotModel& robot = model_.robot(i).model;
    JointLimitMargin& margin = margins_[static_cast<std::size_t>(i)];
    for (int j = 0; j < robot.nv(); ++j) {
      const int stacked = model_.jointOffset(i) + j;
      const auto& joint = robot.joint(j);
      const bool revolute = joint.type == JointType::kRevolute;
      if (!std::isfinite(q[stacked]) || !std::isfinite(v[stacked])) {
        throw NumericalError(model_.jointName(stacked) + " has a non-finite position or velocity: the simulation diverged");
      }
      const double distance = std::min(q[stacked] - joint.position_lower, joint.position_upper - q[stacked]);
      double& least = revolute ? margin.revolute : margin.prismatic;
      if (std::isfinite(distance)) least = std::min(least, distance);
      if (!on_) continue;
      // Degrees for a revolute joint, as a user writes its limits; metres for a prismatic one.
      const double unit = revolute ? 180 / M_PI : 1.0;
      const char* unit_name = revolute ? " deg" : " m";
      const int decimals = revolute ? 3 : 5;
      if (distance < -kSlack) {
        throw NumericalError(model_.jointName(stacked) + " is at " + formatNumber(q[stacked] * unit, decimals) + unit_name +
                             ", outside its range [" + formatNumber(joint.position_lower * unit, decimals) + ", " +
                             formatNumber(joint.position_upper * unit, decimals) + "]" + unit_name + " (past its " +
                             (q[stacked] < joint.position_lower ? "lower" : "upper") +
                             " limit): the motion takes it past its end stop (task.limits.joint_limits)");
      }
      if (std::abs(v[stacked]) > joint.velocity_limit * (1 + kSlack)) {
        throw NumericalError(model_.jointName(stacked) + " moves at " + formatNumber(v[stacked] * unit, decimals) + unit_name +
                             "/s, past its velocity limit of " + formatNumber(joint.velocity_limit * unit, decimals) + unit_name +
                             "/s (task.limits.joint_limits)");
      }
    }
  }
}

}  // namespace coopdyn::detail

namespace coopdyn {

void demandRunnable(const SimulationOptions& options) { detail::stepCount(options); }

}  // namespace coopdyn
