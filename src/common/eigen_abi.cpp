#include "coopdyn/common/eigen_abi.hpp"

namespace coopdyn::abi {

// The library's own configuration: the one symbol every consumer's reference must find.
const int COOPDYN_ABI_SYMBOL = 1;

}  // namespace coopdyn::abi
