#include "coopdyn/io/scenario_check.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "common/overloaded.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/results.hpp"
#include "coopdyn/io/scenario_run.hpp"
#include "coopdyn/task/control_task.hpp"

namespace coopdyn::io {

namespace {

// The run's options shortened to its dry start (kDryStartSteps); false for a kind that does not integrate.
bool shortenToDryStart(SimulationOptions& options, double control_period) {
  options.duration = std::min(options.duration, std::max(kDryStartSteps * options.time_step, 2 * control_period));
  return true;
}

bool shortenToDryStart(ScenarioFile& file) {
  return std::visit(coopdyn::detail::Overloaded{
                        [](Scenario& s) {
                          if (s.analysis == TaskAnalysis::kLoadDistribution) return false;
                          if (s.control) return shortenToDryStart(s.control->loop.plant, s.control->loop.control_period);
                          return shortenToDryStart(s.simulation.options, s.simulation.options.torque_period);
                        },
                        [](MobileLiftScenario&) { return false; },
                        [](GeneralContactScenario& s) { return shortenToDryStart(s.task.options, s.task.options.torque_period); }},
                    file.description);
}

// The dry start's failure, or empty: the run's first steps, through the run's one entry point. A
// failure in the first step, which a run throws (it has nothing to keep), is a problem here too.
std::string dryStartFailure(const ScenarioFile& scenario, const ProgressCallback& progress) {
  ScenarioFile start = scenario;
  if (!shortenToDryStart(start)) return {};
  try {
    const ScenarioRun run = runScenario(std::move(start), progress);
    return run.completed() ? run.failure() : std::string();
  } catch (const NumericalError& error) {
    return error.what();
  }
}

}  // namespace

ScenarioCheck::ScenarioCheck(ScenarioFile scenario, Result result, std::string start_failure)
    : scenario_(std::move(scenario)), result_(std::move(result)), start_failure_(std::move(start_failure)) {}

bool ScenarioCheck::ok() const {
  const auto* check = std::get_if<TaskCheck>(&result_);
  return (!check || check->ok()) && start_failure_.empty();
}

std::vector<std::string> ScenarioCheck::problems() const {
  std::vector<std::string> lines;
  if (const auto* check = std::get_if<TaskCheck>(&result_)) {
    for (const auto& issue : check->issues) lines.push_back(issue.describe());
  }
  if (!start_failure_.empty()) lines.push_back("the run fails in its first steps (coopdyn check runs them): " + start_failure_);
  return lines;
}

std::string ScenarioCheck::summaryJson() const {
  nlohmann::json summary = nlohmann::json::parse(std::visit(coopdyn::detail::Overloaded{
                        [&](const TaskCheck& check) { return checkSummaryJson(*scenario_.cooperative(), check); },
                        [&](const MobileLiftResult& lift) {
                          return mobileLiftSummaryJson(std::get<MobileLiftScenario>(scenario_.description), lift, {});
                        },
                        [&](std::monostate) { return generalContactCheckJson(std::get<GeneralContactScenario>(scenario_.description)); }},
                    result_));
  summary["start_failure"] = start_failure_.empty() ? nlohmann::json(nullptr) : nlohmann::json(start_failure_);
  if (!start_failure_.empty()) summary["ok"] = false;
  return summary.dump(2);
}

ScenarioCheck checkScenario(ScenarioFile scenario, const ProgressCallback& progress) {
  ScenarioCheck::Result result = std::visit(
      coopdyn::detail::Overloaded{[&](const Scenario& s) -> ScenarioCheck::Result {
                                    TaskCheck check = checkTask(s.task, progress);
                                    // What the controller's constructor refuses, a run would: made here once the task holds.
                                    if (s.control && check.ok()) makeController(s.task, *s.control);
                                    return check;
                                  },
                                  [&](const MobileLiftScenario& s) -> ScenarioCheck::Result { return runMobileLiftScenario(s, progress); },
                                  [&](const GeneralContactScenario&) -> ScenarioCheck::Result { return std::monostate{}; }},
      scenario.description);
  const auto* check = std::get_if<TaskCheck>(&result);
  std::string start_failure = !check || check->ok() ? dryStartFailure(scenario, progress) : std::string();
  return ScenarioCheck(std::move(scenario), std::move(result), std::move(start_failure));
}

}  // namespace coopdyn::io
