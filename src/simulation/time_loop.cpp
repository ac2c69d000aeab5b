#include "time_loop.hpp"

#include <sstream>

#include "coopdyn/simulation/general_contact_simulate.hpp"

namespace coopdyn::detail {

namespace {

std::string atTime(double t, const std::string& message) {
  std::ostringstream out;
  out << "at t = " << t << " s: " << message;
  return out.str();
}

}  // namespace

Failure currentFailure(double t) {
  try {
    throw;
  } catch (const LostContactError& error) {
    return {error.what(), error.time()};
  } catch (const InputError& error) {
    return {atTime(t, error.what()), t};
  } catch (const NumericalError& error) {
    return {atTime(t, error.what()), t};
  }
}

void rethrowAt(double t) {
  try {
    throw;
  } catch (const LostContactError&) {
    throw;
  } catch (const InputError& error) {
    throw InputError(error.location(), atTime(t, error.message()));
  } catch (const InfeasibleError& error) {
    throw InfeasibleError(atTime(t, error.what()));
  } catch (const NumericalError& error) {
    throw NumericalError(atTime(t, error.what()));
  }
}

}  // namespace coopdyn::detail
