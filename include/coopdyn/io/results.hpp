// Results on disk and on standard output: CSV time series (one file per kind of quantity,
// columns named with units), a JSON summary, and an output directory that appears whole or not
// at all (files are staged, then renamed into place).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "coopdyn/io/result_table.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/task/simulation_task.hpp"
#include "coopdyn/task/task_check.hpp"

namespace coopdyn::io {

/// Files written into a hidden staging folder inside `directory`, moved into `directory` by
/// commit(). Destroyed uncommitted (an error, an interruption), it leaves nothing behind.
class OutputDirectory {
 public:
  explicit OutputDirectory(const std::filesystem::path& directory);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  void write(const std::string& file_name, const std::string& content);
  /// Renames every staged file into the directory; returns their final paths.
  std::vector<std::filesystem::path> commit();

 private:
  std::filesystem::path directory_;
  std::filesystem::path staging_;
  std::vector<std::string> files_;
  bool created_directory_ = false;
  bool committed_ = false;
};

/// Every time series of a simulation: joints.csv, object.csv, contact_wrenches.csv,
/// internal_forces.csv, energy.csv. Throws NumericalError on a non-finite value.
std::vector<ResultTable> simulationTables(const Scenario& scenario, const SimulationResult& result);

/// The run's key results as JSON text.
std::string simulationSummaryJson(const Scenario& scenario, const SimulationRun& run,
                                  const std::vector<std::string>& files);

/// What `coopdyn check` reports, as JSON text.
std::string checkSummaryJson(const Scenario& scenario, const TaskCheck& check);

}  // namespace coopdyn::io
