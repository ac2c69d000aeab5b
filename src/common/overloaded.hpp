// Private helper: one visitor from several lambdas, for std::visit over a run's kinds.
#pragma once

namespace coopdyn::detail {

template <typename... Kinds>
struct Overloaded : Kinds... {
  using Kinds::operator()...;
};
// C++20 deduces it without the guide; clang 14 does not yet (aggregate deduction, P1816).
template <typename... Kinds>
Overloaded(Kinds...) -> Overloaded<Kinds...>;

}  // namespace coopdyn::detail
