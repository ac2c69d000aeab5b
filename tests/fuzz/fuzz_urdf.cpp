// libFuzzer target: any bytes as a URDF document; it becomes a robot model or an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "coopdyn/common/error.hpp"
#include "coopdyn/model/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    coopdyn::robotFromUrdfString(text, "<fuzz>");
  } catch (const coopdyn::InputError&) {
  }
  return 0;
}
