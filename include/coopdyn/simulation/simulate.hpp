// Time integration of the closed chain: classical Runge–Kutta (RK4) on the joints and the
// object's centre of mass, Munthe-Kaas RK4 on the object's orientation, Baumgarte
// stabilization of the closure (docs/simulation.md). Records every quantity a user reads.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "coopdyn/cooperative/closed_chain_dynamics.hpp"
#include "coopdyn/cooperative/internal_forces.hpp"

namespace coopdyn {

/// A joint whose actuator fails during the run: from `time` on it swings free (zero torque).
struct JointFault {
  int joint = 0;    ///< stacked joint index (CooperativeModel::jointOffset + the robot's joint)
  double time = 0;  ///< s
};

/// What turns a run gone bad into a failure, checked at every step: the largest closure error,
/// the energy balance |E − E(0) − W| over the run's energy scale (as
/// SimulationResult::energyDriftRelative), and how near a robot comes to a singular configuration
/// (σ_min/σ_max of its contact Jacobian A_i). Zero: not watched (the library's default; scenario
/// files watch all four unless told otherwise, docs/scenario.md).
struct RunLimits {
  double closure_position = 0;  ///< m
  double closure_angle = 0;     ///< rad
  double energy_drift = 0;      ///< relative
  double singularity = 0;       ///< σ_min/σ_max below which a robot is called singular
  /// Each point contact's or soft finger's force against its friction cone (a grasp with μ > 0),
  /// |f_t| ≤ μ f_n with f_n > 0: not watched, watched (SimulationResult::friction_cones says
  /// when it left the cone and by how much), or a failure when it leaves it or pulls.
  enum class FrictionCone { kOff, kWatch, kFail };
  FrictionCone friction_cone = FrictionCone::kOff;
  /// Every joint within its position and velocity limits (RobotModel's): a joint past one stops
  /// the run, as a real joint would at its end stop. On by default, here and in scenario files.
  bool joint_limits = true;
};

/// A robot's least margin to its joints' position limits along a run: the smallest distance of a
/// joint to the nearer of its limits, revolute and prismatic joints apart (+∞ where the robot has
/// no such joint with a finite limit).
struct JointLimitMargin {
  double revolute = std::numeric_limits<double>::infinity();   ///< rad
  double prismatic = std::numeric_limits<double>::infinity();  ///< m
};

struct SimulationOptions {
  double duration = 1.0;    ///< s
  double time_step = 1e-3;  ///< s
  /// Keep every n-th step's sample (the first and last are always kept). It thins what is kept
  /// and nothing else: limits, watches and a run's extremes are taken at every step.
  int record_every = 1;
  /// Baumgarte gains: ë + 2α ė + β² e = 0 on the closure error; critically damped at α = β.
  ConstraintStabilization stabilization{20.0, 20.0};
  /// s. 0: the torque law is continuous, τ(t, x) at every integrator stage. > 0: it is sampled
  /// every torque_period (a whole number of time steps, else InputError) and its torques are held
  /// until the next sample (zero-order hold), as a digital controller's are.
  double torque_period = 0;
  /// Actuators that fail during the run (the model's passive joints never had one): from its
  /// time on, sampled or not, the joint receives no torque (a step is ended at a fault's time).
  std::vector<JointFault> faults;
  RunLimits limits;
  /// false: a numerical failure or a limit throws NumericalError (naming the time). true: the run
  /// stops there and returns what it computed, with SimulationResult::failure saying why and when.
  bool keep_partial = false;
};

/// τ(t, state), written into tau (size N). data holds the kinematics and dynamics terms of
/// `state` (updateClosedChainTerms), so a law need not compute them again. With a torque period
/// the law is called at each sampling instant only, and data.F then holds the contact wrenches
/// the torques held until that instant produce (what a wrist force sensor reads; at t = 0, the
/// static holding torques': the robots held the system still before the run).
/// The plant's actuators apply it: a passive joint receives zero torque whatever the law writes,
/// and an actuated joint at most its effort limit (RobotModel's, ±).
using TorqueLaw = std::function<void(double t, const CooperativeState& state, CooperativeData& data, Eigen::VectorXd& tau)>;
/// Called after each recorded sample, and at least every 64 steps, with the fraction done;
/// return false to stop.
using ProgressCallback = std::function<bool(double fraction)>;

struct SimulationSample {
  double time = 0;
  CooperativeState state;
  Eigen::VectorXd tau;                ///< N: the torques applied (zero at every passive joint, within the limits)
  Eigen::VectorXd tau_commanded;      ///< N: the torques the law asked for
  Eigen::VectorXd ddq;                ///< N: joint accelerations
  Eigen::Matrix<double, 6, 1> dV_WC;  ///< the object's acceleration [a_C; α], world axes
  Eigen::VectorXd F;                  ///< K: contact wrench components (robot on object)
  std::vector<Force> contact_wrench;  ///< per grasp: robot on object, at G, world axes
  InternalForceReport internal;
  SystemEnergy energy;
  double work = 0;                 ///< ∫ τ · q̇ dt since the start (J)
  double closure_position = 0;     ///< largest closure error, m
  double closure_angle = 0;        ///< largest closure error, rad
};

/// A non-rigid contact's force against its friction cone along a run, every step.
struct FrictionConeRecord {
  int robot = 0;
  double friction = 0;        ///< μ
  double max_ratio = 0;       ///< max |f_t| / (μ f_n) while it pushed (1: on the cone)
  double max_ratio_time = 0;  ///< s
  double first_past = -1;     ///< s: the first step past the cone (ratio > 1); −1: never
  double first_pull = -1;     ///< s: the first step where it pulled (f_n ≤ 0); −1: never
  bool left() const { return first_past >= 0 || first_pull >= 0; }
};

/// A robot's nearest approach to a singular configuration along a run.
struct NearestSingularity {
  double ratio = 1;   ///< the least σ_min/σ_max of its contact Jacobian
  double time = 0;    ///< s, when
  Eigen::VectorXd q;  ///< its joints then
};

struct SimulationResult {
  std::vector<SimulationSample> samples;  ///< the recorded ones: every record_every-th step, the first and the last
  bool completed = true;  ///< false when the progress callback stopped it
  /// With keep_partial: why the run stopped early ("at t = … s: …"), and when; empty otherwise.
  /// The samples then end with the last one computed, recorded or not.
  std::string failure;
  double failure_time = 0;
  bool failed() const { return !failure.empty(); }
  /// Over every step of the run, recorded or not:
  std::vector<NearestSingularity> nearest_singularity;  ///< per robot
  std::vector<JointLimitMargin> joint_limit_margin;     ///< per robot
  double max_closure_position = 0;  ///< m
  double max_closure_angle = 0;     ///< rad
  double max_internal_force = 0;    ///< N
  std::vector<FrictionConeRecord> friction_cones;  ///< the watched contacts (RunLimits::friction_cone)
  /// max |E(t) − E(0) − W(t)| over the energy scale max T + max |U − U(0)| + max |W|, floored at
  /// a thousandth of M |g| ℓ (docs/simulation.md).
  double energy_drift_relative = 0;
  long torque_updates = 0;     ///< torque law evaluations at the start of a step (every sample with a period)
  long saturated_updates = 0;  ///< of those, how many an effort limit clipped
  /// saturated_updates / torque_updates (0 without updates).
  double saturatedFraction() const;
  double energyDriftRelative() const { return energy_drift_relative; }
  double maxClosurePosition() const { return max_closure_position; }
  double maxClosureAngle() const { return max_closure_angle; }
  double maxInternalForce() const { return max_internal_force; }
};

/// Called at every step with the sample at its start (the state, and what the torques of the step
/// produce), whether it is recorded or not: where a run's metrics are taken, so that they do not
/// depend on how often it is recorded.
template <typename Sample>
using SampleObserver = std::function<void(const Sample& sample, bool recorded)>;

/// InputError, with the numbers and the setting to change, for options no run can take: a time
/// step that is not positive or exceeds the duration, more than 10⁷ steps (hours of computing) or
/// more than 2 × 10⁶ recorded samples (gigabytes). Every run demands it; the scenario loaders call
/// it too, so that `coopdyn check` refuses what a run would.
void demandRunnable(const SimulationOptions& options);

/// Integrates from `initial` (which must be closed) under the torque law. Throws NumericalError
/// when the closed chain reaches a singular configuration or a limit is passed, naming the time and
/// the robot (or, with keep_partial, returns the samples so far with `failure` set).
SimulationResult simulate(const CooperativeModel& model, const CooperativeState& initial, const TorqueLaw& torques,
                          const SimulationOptions& options, const ProgressCallback& progress = {},
                          const SampleObserver<SimulationSample>& observe = {});

/// Torques that hold the system still at its configuration against gravity: each robot's
/// gravity torques plus Aᵀ F with the orthogonal (minimum-norm) static contact wrenches, and an
/// optional squeeze F_s added along null(W) (K). From the terms of the last updateClosedChainTerms.
void staticHoldingTorques(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                          Eigen::VectorXd& tau, const Eigen::VectorXd& squeeze = Eigen::VectorXd());

}  // namespace coopdyn
