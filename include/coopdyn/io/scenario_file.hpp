// A scenario file of any kind — a cooperative task (a simulation, a closed loop or a load
// distribution), a linked-robot lift, a general-contact cell — read and parsed once into the task
// layer's description of it. What `coopdyn run` and Python's `load_scenario` take.
#pragma once

#include <string>
#include <variant>

#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/scenario.hpp"

namespace coopdyn::io {

struct ScenarioFile {
  std::variant<Scenario, MobileLiftScenario, GeneralContactScenario> description;

  /// What a run of it is, as its summary's "analysis" names it: "simulation", "control",
  /// "load_distribution", "mobile_lift" or "general_contacts".
  std::string kind() const;
  const std::string& name() const;
  const std::string& source() const;  ///< the file it came from
  const Scenario* cooperative() const { return std::get_if<Scenario>(&description); }
  Scenario* cooperative() { return std::get_if<Scenario>(&description); }
};

/// Reads and parses `path` once; its top-level keys tell the kind (`mobile_lift`: a linked-robot
/// lift; `contacts`: a general-contact cell; else a cooperative scenario). InputError as each
/// kind's loader.
ScenarioFile loadScenarioFile(const std::string& path);
/// The same from YAML text; relative paths resolve against base_directory.
ScenarioFile loadScenarioFileFromString(const std::string& text, const std::string& source_name,
                                        const std::string& base_directory);

}  // namespace coopdyn::io
