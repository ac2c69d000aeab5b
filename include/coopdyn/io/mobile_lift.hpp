// A linked-mobile-robot lift as a user writes it (docs/scenario.md, "mobile_lift"): the robots
// rear to front, the links between neighbours, and the sweeps to run, parsed into a
// MobileLiftTask; its results (runMobileLift) as JSON and CSV.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopdyn/task/mobile_lift_task.hpp"

namespace coopdyn::io {

struct MobileLiftScenario {
  std::string name;
  std::string description;
  std::string source;  ///< the file it came from
  MobileLiftTask task;
};

/// True when the YAML file describes a mobile lift (a top-level `mobile_lift`).
bool isMobileLiftFile(const std::string& path);
/// Throws InputError naming file, line and field.
MobileLiftScenario loadMobileLiftScenario(const std::string& path);

std::string mobileLiftSummaryJson(const MobileLiftScenario& scenario, const MobileLiftResult& result,
                                  const std::vector<std::string>& files);
std::vector<std::pair<std::string, std::string>> mobileLiftCsv(const MobileLiftScenario& scenario,
                                                               const MobileLiftResult& result);

}  // namespace coopdyn::io
