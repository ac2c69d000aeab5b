// A general-contact scenario (docs/scenario.md, "General contacts"): robots, an optional
// Gough–Stewart platform, the object with its surface patches, one contact per robot (rigid, or
// sliding on a patch with friction), the object's trajectory and the hybrid motion/force
// controller; parsed into a GeneralContactTask. Its results as JSON and CSV.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopdyn/io/result_table.hpp"
#include "coopdyn/task/general_contact_task.hpp"

namespace coopdyn::io {

struct GeneralContactScenario {
  std::string name;
  std::string description;
  std::string source;                      ///< the file it came from
  std::vector<std::string> robot_sources;  ///< per robot: "built-in scara", "hexapod leg", …
  std::vector<std::string> surface_names;  ///< per contact: its patch's name, empty for a rigid contact
  GeneralContactTask task;
};

/// Throws InputError naming file, line and field: unknown surfaces and robots, a contact off its
/// patch, a tool that cannot reach its contact point, a platform leg past its stroke.
GeneralContactScenario loadGeneralContactScenario(const std::string& path);
/// The same from YAML text; relative paths (URDF files) resolve against base_directory.
GeneralContactScenario loadGeneralContactScenarioFromString(const std::string& text, const std::string& source_name,
                                                            const std::string& base_directory);

/// `coopdyn check --json` for such a scenario: the system's counts and the task structure at the start.
std::string generalContactCheckJson(const GeneralContactScenario& scenario);
std::string generalContactSummaryJson(const GeneralContactScenario& scenario, const GeneralContactRun& run,
                                      const std::vector<std::string>& files);
/// general_contact.csv (object, paths, forces, energy) and general_contact_joints.csv (q, τ).
std::vector<ResultTable> generalContactTables(const GeneralContactScenario& scenario, const GeneralContactRun& run);

}  // namespace coopdyn::io
