// Private helper: one visitor from several lambdas, for std::visit over a run's kinds.
#pragma once

namespace coopdyn::detail {

template <typename... Kinds>
struct Overloaded : Kinds... {
  using Kinds::operator()...;
};

}  // namespace coopdyn::detail
