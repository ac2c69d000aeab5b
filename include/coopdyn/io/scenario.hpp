// A cooperative scenario as a user writes it in YAML (docs/scenario.md): robots, object, grasps,
// the task and the output settings, parsed into the task layer's descriptions — the
// CooperativeTask (model, closed initial state, prescribed motion) and the run it asks for.
#pragma once

#include <string>
#include <vector>

#include <optional>

#include "coopdyn/task/control_task.hpp"
#include "coopdyn/task/cooperative_task.hpp"
#include "coopdyn/task/load_distribution_task.hpp"
#include "coopdyn/task/simulation_task.hpp"

namespace coopdyn::io {

enum class TaskAnalysis {
  kSimulate,         ///< forward dynamics under the torque law (runSimulation)
  kLoadDistribution  ///< inverse dynamics along the trajectory, distributed by criteria (runLoadDistribution)
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;                      ///< the file it came from
  std::vector<std::string> robot_sources;  ///< per robot: "built-in puma560", "URDF arm.urdf", "DH table"
  CooperativeTask task;
  TaskAnalysis analysis = TaskAnalysis::kSimulate;
  SimulationTask simulation;         ///< what a kSimulate run integrates
  LoadDistributionTask distribution; ///< what a kLoadDistribution run computes
  std::optional<ControlTask> control;  ///< with a `controller:` section, the closed loop a kSimulate run runs

  const CooperativeModel& model() const { return task.model; }
};

/// Loads and validates a scenario; every problem is an InputError naming file, line and field.
Scenario loadScenario(const std::string& path);
/// The same from YAML text; relative paths resolve against base_directory.
Scenario loadScenarioFromString(const std::string& text, const std::string& source_name,
                                const std::string& base_directory);

/// The built-in demo scenario: examples/two-puma560-box.yaml, embedded at build time.
const std::string& demoScenarioText();

}  // namespace coopdyn::io
