// A load-distribution run's results (runLoadDistribution) on disk and on standard output:
// the torques and powers as CSV, the paper's comparisons (peak torques, energies) as JSON.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopdyn/io/result_table.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/task/load_distribution_task.hpp"

namespace coopdyn::io {

/// distribution.csv (joints, velocities and the torques of every criterion) and power.csv.
std::vector<ResultTable> loadDistributionTables(const Scenario& scenario, const LoadDistributionRun& run);
/// peak_torque_<criterion>_Nm per robot and joint, energies per criterion, ∫|V·P| dt.
std::string loadDistributionSummaryJson(const Scenario& scenario, const LoadDistributionRun& run,
                                        const std::vector<std::string>& files);

}  // namespace coopdyn::io
