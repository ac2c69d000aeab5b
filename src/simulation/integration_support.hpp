// What the two integrators (simulate.cpp for fixed contacts, general_contact_simulate.cpp for
// general ones) share: the plant's actuators, the orientation increment's kinematics and the
// torque sampling's bookkeeping. Internal to the simulation layer.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "coopdyn/simulation/simulate.hpp"

namespace coopdyn::detail {

/// dexp⁻¹_θ(ω) to third order: ω − ½ θ × ω + (1/12) θ × (θ × ω) (Munthe-Kaas RK4 needs no more).
Eigen::Vector3d dexpInverse(const Eigen::Vector3d& theta, const Eigen::Vector3d& omega);

/// The number of time steps a run takes, refusing what cannot be run: a time step that is not
/// positive or exceeds the duration, more than kMaxSteps steps (hours of computing), or more than
/// kMaxRecorded recorded samples (gigabytes). InputError with the numbers.
constexpr double kMaxSteps = 1e7;
constexpr double kMaxRecorded = 2e6;
long stepCount(const SimulationOptions& options);

/// Time steps per torque sample (1 for a continuous law); InputError unless whole.
long stepsPerTorqueSample(const SimulationOptions& options);

/// Each joint's effort limit (N), stacked robot by robot, for either kind of model.
template <typename SystemModel>
Eigen::VectorXd effortLimits(const SystemModel& model) {
  Eigen::VectorXd limit(model.nv());
  for (int i = 0; i < model.numRobots(); ++i) {
    limit.segment(model.jointOffset(i), model.robot(i).model.nv()) = model.robot(i).model.effortLimits();
  }
  return limit;
}

/// max |E(t) − E(0) + D(t) − W(t)| over the energy scale max T + max |U − U(0)| + max (|W| + D)
/// (at least 1 µJ), with W the joints' work and D what the contacts dissipated (zero for fixed
/// contacts): `dissipated(sample)`.
template <typename Sample, typename Dissipated>
double energyDriftRelative(const std::vector<Sample>& samples, Dissipated dissipated) {
  if (samples.empty()) return 0;
  const Sample& first = samples.front();
  double drift = 0, kinetic = 0, potential = 0, work = 0;
  for (const Sample& s : samples) {
    drift = std::max(drift, std::abs(s.energy.total() - first.energy.total() + dissipated(s) - s.work));
    kinetic = std::max(kinetic, s.energy.kinetic);
    potential = std::max(potential, std::abs(s.energy.potential - first.energy.potential));
    work = std::max(work, std::abs(s.work) + dissipated(s));
  }
  // A run that barely moves has no energy scale of its own: floor it at 1 µJ.
  return drift / std::max(kinetic + potential + work, 1e-6);
}

/// The same balance watched sample by sample, for a run's limit: NumericalError once the drift
/// so far passes `limit` (relative; 0: not watched), naming task.limits.energy_drift.
class EnergyWatch {
 public:
  explicit EnergyWatch(double limit) : limit_(limit) {}
  /// T, U of the system, W the joints' work and D the heat of friction, all since the start.
  void check(double kinetic, double potential, double work, double dissipated);

 private:
  double limit_;
  bool started_ = false;
  double first_total_ = 0, first_potential_ = 0;
  double kinetic_ = 0, potential_ = 0, work_ = 0;
};

/// The plant's actuators: the torque law's torques within each joint's effort limit at the
/// actuated joints, none at a passive joint or one whose actuator has failed, whatever the law asks.
class Actuators {
 public:
  /// limits: N effort limits (+inf when unlimited); InputError for a fault naming no joint.
  Actuators(int nv, std::vector<int> passive, Eigen::VectorXd limits, const std::vector<JointFault>& faults);

  /// τ ← clamp(τ, −τ_max, τ_max), 0 at the passive joints and those failed by t; true when a
  /// limit clipped it.
  bool apply(double t, Eigen::VectorXd& tau) const;

 private:
  std::vector<int> passive_;  ///< passive joints (stacked indices)
  std::vector<JointFault> faults_;
  Eigen::VectorXd limit_;     ///< N: effort limits (N m or N)
};

}  // namespace coopdyn::detail
