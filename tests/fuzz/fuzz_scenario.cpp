// libFuzzer target: any bytes as a scenario file of any kind, loaded as `coopdyn run` loads it
// (io::loadScenarioFileFromString: a cooperative scenario, a mobile lift, general contacts) and,
// when it loads, run for a few steps through the one run entry point (io::runScenario), so that
// what only a run reaches — the controllers, the time loop, the watches — is fuzzed too. A
// well-formed input ends in a run or in one of coopdyn's own errors; anything else (another
// exception, a crash, a sanitizer report) is a bug. Load distributions are loaded, not run: their
// length is the trajectory's, not a number of steps.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "coopdyn/common/error.hpp"
#include "coopdyn/io/scenario_file.hpp"
#include "coopdyn/io/scenario_run.hpp"

namespace {

// At most three time steps of the run, so that one input stays well under the fuzzer's timeout.
void shorten(coopdyn::SimulationOptions& options) {
  options.duration = std::min(options.duration, 3 * options.time_step);
}

// False for what is not run (a load distribution).
bool shortenRun(coopdyn::io::ScenarioFile& file) {
  if (auto* cell = std::get_if<coopdyn::io::GeneralContactScenario>(&file.description)) {
    shorten(cell->task.options);
    return true;
  }
  auto* scenario = file.cooperative();
  if (!scenario) return true;  // a mobile lift: a static analysis and its sweeps
  if (scenario->analysis == coopdyn::io::TaskAnalysis::kLoadDistribution) return false;
  shorten(scenario->simulation.options);
  if (scenario->control) shorten(scenario->control->loop.plant);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    coopdyn::io::ScenarioFile file = coopdyn::io::loadScenarioFileFromString(text, "<fuzz>", ".");
    if (!shortenRun(file)) return 0;
    const coopdyn::io::ScenarioRun run = coopdyn::io::runScenario(std::move(file));
    (void)run.summaryJson({});
  } catch (const coopdyn::InputError&) {
  } catch (const coopdyn::NumericalError&) {
  }
  return 0;
}
