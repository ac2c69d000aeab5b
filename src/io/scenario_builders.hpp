// Inside the io layer: each kind of scenario built from its parsed YAML, so that a file is read
// and parsed once (scenario_file.cpp) whatever its kind.
#pragma once

#include <string>

#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/scenario.hpp"
#include "yaml_reader.hpp"

namespace coopdyn::io::detail {

Scenario buildScenario(const YamlNode& root, const std::string& source, const std::string& base_directory);
MobileLiftScenario buildMobileLiftScenario(const YamlNode& root, const std::string& path);
GeneralContactScenario buildGeneralContactScenario(const YamlNode& root, const std::string& path,
                                                   const std::string& base_directory);

}  // namespace coopdyn::io::detail
