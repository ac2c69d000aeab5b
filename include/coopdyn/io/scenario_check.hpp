// One check entry point for every kind of scenario file, as runScenario is for runs: `coopdyn
// check` and Python's `check` call it and neither dispatches on kinds. A cooperative task is
// checked along its motion (reach, joint limits, singularities) and its controller built; a lift
// is carried out (its static and dynamic shares are the check); a general-contact cell was closed
// on its contacts and its controller checked by the loader's task-layer calls. Then every kind that
// integrates (a simulation, a closed loop, a cell) runs its first steps (the dry start), so that a
// setting the run cannot hold from its start (a force the integration cannot carry, a contact lost
// at once) is refused here as the run would refuse it.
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

  /// start_failure: why the run's first steps failed, or empty.
  ScenarioCheck(ScenarioFile scenario, Result result, std::string start_failure = {});

  const ScenarioFile& scenario() const { return scenario_; }
  const Result& result() const { return result_; }
  /// Why the dry start failed ("at t = … s: …"), or empty when it ran or was not made.
  const std::string& startFailure() const { return start_failure_; }
  /// False when the check found problems.
  bool ok() const;
  /// One line per problem, each located in the file ("file:line:col: field: …").
  std::vector<std::string> problems() const;
  /// What `coopdyn check --json` prints; with `start_failure` (null, or why the dry start failed)
  /// and `ok` false when it failed.
  std::string summaryJson() const;

 private:
  ScenarioFile scenario_;
  Result result_;
  std::string start_failure_;
};

/// How far the dry start runs: this many plant steps or two control periods, the longer, and no
/// further than the run.
inline constexpr int kDryStartSteps = 20;

/// Checks the task `scenario` describes. InputError as the task layer throws it (a controller the
/// task cannot run, a lift without a feasible share); `progress` may stop a cooperative task's
/// check along its motion (a lift's check is not interrupted).
ScenarioCheck checkScenario(ScenarioFile scenario, const ProgressCallback& progress = {});

}  // namespace coopdyn::io
