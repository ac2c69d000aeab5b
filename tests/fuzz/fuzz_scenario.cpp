// libFuzzer target: any bytes as a scenario file. A well-formed run of the loader ends in a
// scenario or in one of coopdyn's own errors; anything else (another exception, a crash, a
// sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "coopdyn/common/error.hpp"
#include "coopdyn/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    coopdyn::io::loadScenarioFromString(text, "<fuzz>", ".");
  } catch (const coopdyn::InputError&) {
  } catch (const coopdyn::NumericalError&) {
  }
  return 0;
}
