#include "coopdyn/io/scenario_file.hpp"

#include <filesystem>

#include "scenario_builders.hpp"
#include "yaml_reader.hpp"

namespace coopdyn::io {

namespace {

ScenarioFile build(const YamlNode& root, const std::string& source, const std::string& base_directory) {
  if (root.has("mobile_lift")) return {detail::buildMobileLiftScenario(root, source)};
  if (root.has("contacts")) return {detail::buildGeneralContactScenario(root, source, base_directory)};
  return {detail::buildScenario(root, source, base_directory)};
}

}  // namespace

std::string ScenarioFile::kind() const {
  if (std::holds_alternative<MobileLiftScenario>(description)) return "mobile_lift";
  if (std::holds_alternative<GeneralContactScenario>(description)) return "general_contacts";
  const Scenario& scenario = std::get<Scenario>(description);
  if (scenario.analysis == TaskAnalysis::kLoadDistribution) return "load_distribution";
  return scenario.control ? "control" : "simulation";
}

const std::string& ScenarioFile::name() const {
  return std::visit([](const auto& scenario) -> const std::string& { return scenario.name; }, description);
}

const std::string& ScenarioFile::source() const {
  return std::visit([](const auto& scenario) -> const std::string& { return scenario.source; }, description);
}

ScenarioFile loadScenarioFile(const std::string& path) {
  return build(YamlNode::loadFile(path), path, std::filesystem::absolute(path).parent_path().string());
}

ScenarioFile loadScenarioFileFromString(const std::string& text, const std::string& source_name,
                                        const std::string& base_directory) {
  return build(YamlNode::loadString(text, source_name), source_name, base_directory);
}

}  // namespace coopdyn::io
