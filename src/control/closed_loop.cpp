#include "coopdyn/control/closed_loop.hpp"

#include "coopdyn/common/error.hpp"

namespace coopdyn {

ClosedLoopResult runClosedLoop(const CooperativeModel& model, const CooperativeState& initial, Controller& controller,
                               const ClosedLoopOptions& options, const ProgressCallback& progress,
                               const SampleObserver<SimulationSample>& observe) {
  if (!(options.control_period >= 0)) throw InputError("the control period must be positive (or 0: continuous)");
  SimulationOptions plant = options.plant;
  plant.torque_period = options.control_period;
  Sensors sensors(model, options.noise);
  ClosedLoopResult result;
  Measurement reading(model);
  const TorqueLaw law = [&](double t, const CooperativeState& state, CooperativeData& data, Eigen::VectorXd& tau) {
    sensors.read(t, state, data, reading);
    controller.update(reading, tau);
  };
  // The reading in force at each recorded sample; the latest one also when it is not recorded,
  // for a failure keeps the last sample computed.
  Measurement latest = reading;
  result.plant = simulate(model, initial, law, plant, progress, [&](const SimulationSample& sample, bool recorded) {
    if (recorded) {
      result.measurements.push_back(reading);
    } else {
      latest = reading;
    }
    if (observe) observe(sample, recorded);
  });
  if (result.measurements.size() < result.plant.samples.size()) result.measurements.push_back(latest);
  return result;
}

}  // namespace coopdyn
