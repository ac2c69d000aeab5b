#include "coopdyn/control/squeeze_reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

SqueezeProfile::SqueezeProfile(double initial, std::vector<SqueezeChange> changes)
    : initial_(initial), changes_(std::move(changes)) {
  COOPDYN_DEMAND(std::isfinite(initial_), "the initial squeeze must be finite");
  for (std::size_t k = 0; k < changes_.size(); ++k) {
    const SqueezeChange& c = changes_[k];
    const std::string which = "squeeze change " + std::to_string(k + 1);
    COOPDYN_DEMAND(std::isfinite(c.time) && c.time >= 0, which + ": its time must be finite and ≥ 0");
    COOPDYN_DEMAND(std::isfinite(c.value), which + ": its value must be finite");
    COOPDYN_DEMAND(std::isfinite(c.ramp) && c.ramp >= 0, which + ": its ramp must be finite and ≥ 0");
    COOPDYN_DEMAND(k == 0 || c.time >= changes_[k - 1].time + changes_[k - 1].ramp,
                   which + " starts before the previous one has finished its ramp");
  }
}

double SqueezeProfile::valueAt(double t) const {
  double value = initial_;
  for (const SqueezeChange& c : changes_) {
    if (t < c.time) break;
    const double progress = c.ramp > 0 ? std::min(1.0, (t - c.time) / c.ramp) : 1.0;
    value += progress * (c.value - value);
  }
  return value;
}

}  // namespace coopdyn
