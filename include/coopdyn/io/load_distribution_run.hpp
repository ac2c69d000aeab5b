// A load-distribution task run along its trajectory: at each sample the closed chain's motion,
// the dynamic loads D and P, and the joint torques under each criterion the task names; then
// the paper's comparisons (peak torques, input power and energies) as CSV and JSON.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopdyn/io/scenario.hpp"

namespace coopdyn::io {

/// Joint torques (N × samples) under one criterion.
struct DistributionSeries {
  std::string criterion;  ///< "single", "min_torque", "min_power", "limited"
  std::vector<Eigen::VectorXd> tau;
};

struct LoadDistributionRun {
  std::vector<double> time;           ///< s
  std::vector<Eigen::VectorXd> q, v;  ///< N each: joints and their velocities
  std::vector<double> object_power;   ///< W: V · P, the power the contacts deliver to the object
  std::vector<DistributionSeries> series;
  bool completed = true;              ///< false when the progress callback stopped it

  const DistributionSeries* find(const std::string& criterion) const;
};

/// Runs the task (its analysis must be load_distribution). Throws InputError (a grasp leaves the
/// workspace), NumericalError (a singular arm; a limit that cannot be met, named, at a time).
LoadDistributionRun runLoadDistribution(const Scenario& scenario, const ProgressCallback& progress = {});

/// Energies of a series, by the trapezoidal rule over the samples (J):
struct DistributionEnergies {
  double net_input = 0;         ///< ∫ |Σ_j q̇_j τ_j| dt
  double joint_power_norm = 0;  ///< ∫ ‖q̇ ∘ τ‖₂ dt, what the power criterion minimises
  double absolute_joint = 0;    ///< ∫ Σ_j |q̇_j τ_j| dt, what motors that cannot regenerate supply
};
DistributionEnergies distributionEnergies(const LoadDistributionRun& run, const DistributionSeries& series);

/// distribution.csv (torques of every criterion, input power) and power.csv.
std::vector<std::pair<std::string, std::string>> loadDistributionCsv(const Scenario& scenario,
                                                                     const LoadDistributionRun& run);
/// peak_torque_<criterion>_Nm per robot and joint, energies per criterion, ∫|V·P| dt.
std::string loadDistributionSummaryJson(const Scenario& scenario, const LoadDistributionRun& run,
                                        const std::vector<std::string>& files);

}  // namespace coopdyn::io
