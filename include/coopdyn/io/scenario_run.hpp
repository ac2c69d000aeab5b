// One run entry point for every kind of scenario file: a run of a ScenarioFile gives its tables,
// its JSON summary, its failure part-way and its warnings, whatever its kind. The command-line
// tool and Python both call it and neither dispatches on kinds (the report layer's sceneOf draws
// its 3D view). Runs keep their partial results when they fail part-way.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "coopdyn/io/result_table.hpp"
#include "coopdyn/io/scenario_file.hpp"
#include "coopdyn/task/control_task.hpp"
#include "coopdyn/task/general_contact_task.hpp"
#include "coopdyn/task/load_distribution_task.hpp"
#include "coopdyn/task/mobile_lift_task.hpp"
#include "coopdyn/task/simulation_task.hpp"

namespace coopdyn::io {

class ScenarioRun {
 public:
  /// The task layer's result, one alternative per kind of run.
  using Result = std::variant<SimulationRun, ControlRun, LoadDistributionRun, MobileLiftResult, GeneralContactRun>;

  ScenarioRun(ScenarioFile scenario, Result result);

  const ScenarioFile& scenario() const { return scenario_; }
  const Result& result() const { return result_; }
  /// False when the progress callback stopped it (an interrupt): nothing of it should be kept.
  bool completed() const;
  /// Why it stopped part-way ("at t = … s: …"); empty when it did not. Its tables hold what it
  /// computed up to then.
  const std::string& failure() const;
  bool failed() const { return !failure().empty(); }
  /// What a user should know of a completed run: its trajectory unused, its torques clipped.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Its time series, one table per CSV file (none for a run that did not complete).
  const std::vector<ResultTable>& tables() const { return tables_; }
  /// The summary `coopdyn run --json` prints, naming `files` (the CSV files written).
  std::string summaryJson(const std::vector<std::string>& files) const;

 private:
  void warnFrictionCones(const Scenario& scenario, const SimulationResult& result);
  void warnLiftOff(const MobileLiftScenario& scenario, const MobileLiftResult& result);

  ScenarioFile scenario_;
  Result result_;
  std::vector<ResultTable> tables_;
  std::vector<std::string> warnings_;
};

/// Runs the task `scenario` describes — its simulation, closed loop, load distribution, lift or
/// general-contact cell — keeping the partial results of a run that fails part-way. InputError,
/// NumericalError and InfeasibleError as the task layer throws them (before anything was computed).
ScenarioRun runScenario(ScenarioFile scenario, const ProgressCallback& progress = {});

}  // namespace coopdyn::io
