// libFuzzer target: any bytes as a scenario file, of each kind the tool reads — a cooperative
// scenario, a mobile lift (a top-level `mobile_lift`), general contacts (a top-level `contacts`),
// as `coopdyn run` chooses among them. A well-formed run of a loader ends in a scenario or in one
// of coopdyn's own errors; anything else (another exception, a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "coopdyn/common/error.hpp"
#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (text.find("mobile_lift") != std::string::npos) {
      coopdyn::io::loadMobileLiftScenarioFromString(text, "<fuzz>");
    } else if (text.find("contacts") != std::string::npos) {
      coopdyn::io::loadGeneralContactScenarioFromString(text, "<fuzz>", ".");
    } else {
      coopdyn::io::loadScenarioFromString(text, "<fuzz>", ".");
    }
  } catch (const coopdyn::InputError&) {
  } catch (const coopdyn::NumericalError&) {
  }
  return 0;
}
