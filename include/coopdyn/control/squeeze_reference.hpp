// The squeeze a task asks the grasps to hold: a magnitude in newtons that may step or ramp during
// the task. Its direction is the model's (squeezeTowardsCentre: each grasp pushes towards the
// object's centre of mass).
#pragma once

#include <vector>

namespace coopdyn {

/// From `time` on, the squeeze goes to `value` N, linearly over `ramp` s (0: a step).
struct SqueezeChange {
  double time = 0;   ///< s
  double value = 0;  ///< N
  double ramp = 0;   ///< s
};

/// A piecewise-linear squeeze reference s(t): `initial` N, then each change in turn.
class SqueezeProfile {
 public:
  /// Changes in time order, each ramp finished before the next change starts, values and times
  /// finite (ContractError otherwise).
  explicit SqueezeProfile(double initial = 0, std::vector<SqueezeChange> changes = {});

  double initial() const { return initial_; }
  const std::vector<SqueezeChange>& changes() const { return changes_; }
  /// s(t), N. Allocation-free.
  double valueAt(double t) const;

 private:
  double initial_;
  std::vector<SqueezeChange> changes_;
};

}  // namespace coopdyn
