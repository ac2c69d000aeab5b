#include "coopdyn/io/load_distribution_run.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "coopdyn/common/error.hpp"
#include "coopdyn/distribution/load_limits.hpp"
#include "csv_table.hpp"

namespace coopdyn::io {

const DistributionSeries* LoadDistributionRun::find(const std::string& criterion) const {
  for (const auto& s : series) {
    if (s.criterion == criterion) return &s;
  }
  return nullptr;
}

LoadDistributionRun runLoadDistribution(const Scenario& scenario, const ProgressCallback& progress) {
  const CooperativeModel& model = scenario.model;
  const TaskSpec& task = scenario.task;
  const LoadDistributionTask& spec = task.distribution;
  COOPDYN_DEMAND(task.analysis == TaskAnalysis::kLoadDistribution, "the task is not a load distribution");
  const double end = task.trajectoryEnd();
  const int samples = task.hasTrajectory() ? std::max(2, static_cast<int>(std::ceil(end * spec.sample_rate)) + 1) : 1;

  LoadDistributionRun run;
  if (spec.single_robot >= 0) run.series.push_back({"single", {}});
  if (spec.min_torque) run.series.push_back({"min_torque", {}});
  if (spec.min_power) run.series.push_back({"min_power", {}});
  if (spec.limited) run.series.push_back({"limited", {}});

  CooperativeData cdata(model);
  LoadDistributionData ddata(model);
  ClosedChainMotion motion(model);
  motion.state = scenario.initial_state;
  std::optional<LimitedLoadDistribution> limited;
  if (spec.limited) limited.emplace(model, spec.limits);
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(model.nv());
  for (int s = 0; s < samples; ++s) {
    const double t = samples == 1 ? 0.0 : end * s / (samples - 1);
    closedChainMotionAt(scenario, t, cdata, motion);
    updateDynamicLoads(model, cdata, ddata, motion);
    run.time.push_back(t);
    run.q.push_back(motion.state.q);
    run.v.push_back(motion.state.v);
    const Eigen::Matrix<double, 6, 1> P = model.fromObjectComponents(ddata.P);
    run.object_power.push_back(motion.state.V_WC.toVector().dot(P));
    try {
      for (DistributionSeries& series : run.series) {
        if (series.criterion == "single") {
          carryAlone(model, cdata, ddata, spec.single_robot);
        } else if (series.criterion == "min_torque") {
          distributeLoadLexicographic(model, cdata, ddata, unit);
        } else if (series.criterion == "min_power") {
          distributeLoadLexicographic(model, cdata, ddata, minimumPowerWeights(motion.state.v),
                                      spec.criterion_tolerance);
        } else {
          const LimitedDistributionResult result = limited->distribute(model, cdata, ddata, unit, s > 0);
          if (!result.feasible) throw NumericalError(result.infeasibility);
        }
        series.tau.push_back(ddata.tau);
      }
    } catch (const NumericalError& error) {
      throw NumericalError("at t = " + formatNumber(t, 3) + " s: " + error.what());
    }
    if (progress && !progress(static_cast<double>(s + 1) / samples)) {
      run.completed = false;
      break;
    }
  }
  return run;
}

DistributionEnergies distributionEnergies(const LoadDistributionRun& run, const DistributionSeries& series) {
  DistributionEnergies e;
  for (std::size_t s = 1; s < run.time.size(); ++s) {
    const double dt = run.time[s] - run.time[s - 1];
    auto at = [&](std::size_t k) {
      const Eigen::VectorXd p = run.v[k].cwiseProduct(series.tau[k]);
      return std::array<double, 3>{std::abs(p.sum()), p.norm(), p.cwiseAbs().sum()};
    };
    const auto a = at(s - 1), b = at(s);
    e.net_input += 0.5 * dt * (a[0] + b[0]);
    e.joint_power_norm += 0.5 * dt * (a[1] + b[1]);
    e.absolute_joint += 0.5 * dt * (a[2] + b[2]);
  }
  return e;
}

std::vector<std::pair<std::string, std::string>> loadDistributionCsv(const Scenario& scenario,
                                                                     const LoadDistributionRun& run) {
  const CooperativeModel& model = scenario.model;
  detail::CsvTable torques("distribution.csv"), power("power.csv");
  torques.column("time_s");
  power.column("time_s");
  power.column("object_power_W");
  for (int i = 0; i < model.numRobots(); ++i) {
    for (int j = 0; j < model.robot(i).model.nv(); ++j) {
      const std::string p = model.robot(i).name + ".j" + std::to_string(j + 1);
      torques.column(p + ".q_rad");
      torques.column(p + ".qd_rad_per_s");
      for (const auto& series : run.series) torques.column(p + ".tau_" + series.criterion + "_Nm");
    }
  }
  for (const auto& series : run.series) {
    power.column(series.criterion + ".net_input_power_W");
    power.column(series.criterion + ".joint_power_norm_W");
    power.column(series.criterion + ".absolute_joint_power_W");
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
  return {torques.text(), power.text()};
}

std::string loadDistributionSummaryJson(const Scenario& scenario, const LoadDistributionRun& run,
                                        const std::vector<std::string>& files) {
  const CooperativeModel& model = scenario.model;
  nlohmann::json summary = {{"scenario", scenario.name},
                            {"analysis", "load_distribution"},
                            {"samples", run.time.size()},
                            {"duration_s", run.time.empty() ? 0.0 : run.time.back()}};
  nlohmann::json robots = nlohmann::json::array();
  for (int i = 0; i < model.numRobots(); ++i) robots.push_back(model.robot(i).name);
  summary["robots"] = robots;
  double object_energy = 0;
  for (std::size_t s = 1; s < run.time.size(); ++s) {
    object_energy += 0.5 * (run.time[s] - run.time[s - 1]) *
                     (std::abs(run.object_power[s - 1]) + std::abs(run.object_power[s]));
  }
  summary["object_energy_J"] = object_energy;
  nlohmann::json net = nlohmann::json::object(), norm = nlohmann::json::object(), absolute = nlohmann::json::object();
  for (const auto& series : run.series) {
    // Peak |τ| per robot and joint.
    nlohmann::json peaks = nlohmann::json::array();
    for (int i = 0; i < model.numRobots(); ++i) {
      std::vector<double> peak(static_cast<std::size_t>(model.robot(i).model.nv()), 0.0);
      for (const auto& tau : series.tau) {
        for (std::size_t j = 0; j < peak.size(); ++j) {
          peak[j] = std::max(peak[j], std::abs(tau[model.jointOffset(i) + static_cast<int>(j)]));
        }
      }
      peaks.push_back(peak);
    }
    summary["peak_torque_" + series.criterion + "_Nm"] = peaks;
    const DistributionEnergies e = distributionEnergies(run, series);
    net[series.criterion] = e.net_input;
    norm[series.criterion] = e.joint_power_norm;
    absolute[series.criterion] = e.absolute_joint;
  }
  summary["net_input_energy_J"] = net;
  summary["joint_power_norm_integral_J"] = norm;
  summary["absolute_joint_energy_J"] = absolute;
  summary["files"] = files;
  return summary.dump(2);
}

}  // namespace coopdyn::io
