#include "coopdyn/control/closed_loop.hpp"

#include <cmath>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

ClosedLoopResult runClosedLoop(const CooperativeModel& model, const CooperativeState& initial, Controller& controller,
                               const ClosedLoopOptions& options, const ProgressCallback& progress) {
  if (!(options.control_period >= 0)) throw InputError("the control period must be positive (or 0: continuous)");
  SimulationOptions plant = options.plant;
  plant.torque_period = options.control_period;
  Sensors sensors(model, options.noise);
  ClosedLoopResult result;
  const double updates = std::ceil(plant.duration / (options.control_period > 0 ? options.control_period : plant.time_step / 4)) + 1;
  result.measurements.reserve(static_cast<std::size_t>(std::max(1.0, updates)));
  Measurement reading(model);
  const TorqueLaw law = [&](double t, const CooperativeState& state, CooperativeData& data, Eigen::VectorXd& tau) {
    sensors.read(t, state, data, reading);
    controller.update(reading, tau);
    result.measurements.push_back(reading);
  };
  result.plant = simulate(model, initial, law, plant, progress);
  return result;
}

}  // namespace coopdyn
