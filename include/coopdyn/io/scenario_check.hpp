// One check entry point for every kind of scenario file, as runScenario is for runs: `coopdyn
// check` and Python's `check` call it and neither dispatches on kinds. A cooperative task is
// checked along its motion (reach, joint limits, singularities) and its controller built; a lift
// is carried out (its static and dynamic shares are the check); a general-contact cell was closed
// on its contacts and its controller checked by the loader's task-layer calls, so its check is its
// description.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "coopdyn/io/scenario_file.hpp"
#include "coopdyn/task/mobile_lift_task.hpp"
#include "coopdyn/task/task_check.hpp"

namespace coopdyn::io {

class ScenarioCheck {
 public:
  /// The task layer's check, one alternative per kind of file (none for a general-contact cell).
  using Result = std::variant<TaskCheck, MobileLiftResult, std::monostate>;

  ScenarioCheck(ScenarioFile scenario, Result result);

  const ScenarioFile& scenario() const { return scenario_; }
  const Result& result() const { return result_; }
  /// False when the check found problems.
  bool ok() const;
  /// One line per problem, each located in the file ("file:line:col: field: …").
  std::vector<std::string> problems() const;
  /// What `coopdyn check --json` prints.
  std::string summaryJson() const;

 private:
  ScenarioFile scenario_;
  Result result_;
};

/// Checks the task `scenario` describes. InputError as the task layer throws it (a controller the
/// task cannot run, a lift without a feasible share); `progress` may stop a cooperative task's
/// check along its motion (a lift's check is not interrupted).
ScenarioCheck checkScenario(ScenarioFile scenario, const ProgressCallback& progress = {});

}  // namespace coopdyn::io
