// A load-distribution run of a cooperative task (Zhao, Ren & Huang): at each sample along the
// task the closed chain's motion, the dynamic loads D and P, and the joint torques under each
// criterion asked for; then the paper's comparisons — peak torques, input power and energies.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "coopdyn/distribution/load_limits.hpp"
#include "coopdyn/simulation/simulate.hpp"
#include "coopdyn/task/cooperative_task.hpp"

namespace coopdyn {

enum class DistributionCriterion {
  kSingleRobot,    ///< one robot carries the object alone (carryAlone), for comparison
  kMinimumTorque,  ///< minimum Σ τ² (Zhao eqs. 8–10)
  kMinimumPower,   ///< minimum Σ (q̇ τ)² (eq. 13 with velocity weights), lexicographic
  kLimited         ///< minimum Σ τ² within torque limits and friction cones (QP)
};

/// "single", "min_torque", "min_power", "limited": the names in files, columns and JSON.
const char* criterionName(DistributionCriterion criterion);

struct LoadDistributionTask {
  double sample_rate = 100;  ///< Hz along the trajectory
  /// The criteria, in the order of the results (kSingleRobot needs single_robot).
  std::vector<DistributionCriterion> criteria{DistributionCriterion::kMinimumTorque,
                                              DistributionCriterion::kMinimumPower};
  int single_robot = -1;              ///< the robot of kSingleRobot; its grasp must be rigid
  double criterion_tolerance = 1e-2;  ///< δ of distributeLoadLexicographic for kMinimumPower
  LoadLimitOptions limits;            ///< of kLimited
};

/// The samples a load distribution takes along `motion`: one per 1/sample_rate to its end, both
/// ends included (one without a trajectory). InputError naming the settings to change beyond
/// 2 × 10⁶ samples (gigabytes).
long loadDistributionSampleCount(const TaskMotion& motion, const LoadDistributionTask& distribution);

/// Energies of a series, by the trapezoidal rule over the samples (J):
struct DistributionEnergies {
  double net_input = 0;         ///< ∫ |Σ_j q̇_j τ_j| dt
  double joint_power_norm = 0;  ///< ∫ ‖q̇ ∘ τ‖₂ dt, what the power criterion minimises
  double absolute_joint = 0;    ///< ∫ Σ_j |q̇_j τ_j| dt, what motors that cannot regenerate supply
};

/// Joint torques (N per sample) under one criterion, and what the paper compares of them.
struct DistributionSeries {
  DistributionCriterion criterion;
  std::vector<Eigen::VectorXd> tau;  ///< N m (or N), one N-vector per sample
  Eigen::VectorXd peak_torque;       ///< N: max over the samples of |τ_j|
  DistributionEnergies energies;
};

struct LoadDistributionRun {
  std::vector<double> time;           ///< s
  std::vector<Eigen::VectorXd> q, v;  ///< N each: joints and their velocities
  std::vector<double> object_power;   ///< W: V · P, the power the contacts deliver to the object
  double object_energy = 0;           ///< J: ∫ |V · P| dt
  std::vector<DistributionSeries> series;
  bool completed = true;              ///< false when the progress callback stopped it

  /// The series of a criterion, or null.
  const DistributionSeries* find(DistributionCriterion criterion) const;
};

/// Runs the distribution along the task. ContractError when a criterion needs what the task
/// lacks (kSingleRobot without a rigid single_robot); InputError when a grasp leaves a robot's
/// workspace; NumericalError at a singular arm; InfeasibleError, at a time, when no torques
/// within the limits carry the load.
LoadDistributionRun runLoadDistribution(const CooperativeTask& task, const LoadDistributionTask& distribution,
                                        const ProgressCallback& progress = {});

}  // namespace coopdyn
