#include "coopdyn/io/load_distribution_results.hpp"

#include <nlohmann/json.hpp>

#include "table_builder.hpp"

namespace coopdyn::io {

std::vector<ResultTable> loadDistributionTables(const Scenario& scenario,
                                                const LoadDistributionRun& run) {
  const CooperativeModel& model = scenario.model();
  detail::TableBuilder torques("distribution.csv"), power("power.csv");
  torques.column("time_s");
  power.column("time_s");
  power.column("object_power_W");
  for (int i = 0; i < model.numRobots(); ++i) {
    for (int j = 0; j < model.robot(i).model.nv(); ++j) {
      const std::string p = model.robot(i).name + ".j" + std::to_string(j);  // counted from 0, as everywhere
      torques.column(p + ".q_rad");
      torques.column(p + ".qd_rad_per_s");
      for (const auto& series : run.series) torques.column(p + ".tau_" + criterionName(series.criterion) + "_Nm");
    }
  }
  for (const auto& series : run.series) {
    power.column(std::string(criterionName(series.criterion)) + ".net_input_power_W");
    power.column(std::string(criterionName(series.criterion)) + ".joint_power_norm_W");
    power.column(std::string(criterionName(series.criterion)) + ".absolute_joint_power_W");
  }
  for (std::size_t s = 0; s < run.time.size(); ++s) {
    torques.beginRow();
    torques.value(run.time[s]);
    for (int j = 0; j < model.nv(); ++j) {
      torques.value(run.q[s][j]);
      torques.value(run.v[s][j]);
      for (const auto& series : run.series) torques.value(series.tau[s][j]);
    }
    torques.endRow();
    power.beginRow();
    power.value(run.time[s]);
    power.value(run.object_power[s]);
    for (const auto& series : run.series) {
      const Eigen::VectorXd p = run.v[s].cwiseProduct(series.tau[s]);
      power.value(p.sum());
      power.value(p.norm());
      power.value(p.cwiseAbs().sum());
    }
    power.endRow();
  }
  return {std::move(torques).table(), std::move(power).table()};
}

std::string loadDistributionSummaryJson(const Scenario& scenario, const LoadDistributionRun& run,
                                        const std::vector<std::string>& files) {
  const CooperativeModel& model = scenario.model();
  nlohmann::json summary = {{"scenario", scenario.name},
                            {"analysis", "load_distribution"},
                            {"samples", run.time.size()},
                            {"duration_s", run.time.empty() ? 0.0 : run.time.back()}};
  nlohmann::json robots = nlohmann::json::array();
  for (int i = 0; i < model.numRobots(); ++i) robots.push_back(model.robot(i).name);
  summary["robots"] = robots;
  summary["object_energy_J"] = run.object_energy;
  nlohmann::json net = nlohmann::json::object(), norm = nlohmann::json::object(), absolute = nlohmann::json::object();
  for (const auto& series : run.series) {
    nlohmann::json peaks = nlohmann::json::array();
    for (int i = 0; i < model.numRobots(); ++i) {
      const auto peak = series.peak_torque.segment(model.jointOffset(i), model.robot(i).model.nv());
      peaks.push_back(std::vector<double>(peak.data(), peak.data() + peak.size()));
    }
    const char* name = criterionName(series.criterion);
    summary[std::string("peak_torque_") + name + "_Nm"] = peaks;
    const DistributionEnergies& e = series.energies;
    net[name] = e.net_input;
    norm[name] = e.joint_power_norm;
    absolute[name] = e.absolute_joint;
  }
  summary["net_input_energy_J"] = net;
  summary["joint_power_norm_integral_J"] = norm;
  summary["absolute_joint_energy_J"] = absolute;
  summary["files"] = files;
  return summary.dump(2);
}

}  // namespace coopdyn::io
