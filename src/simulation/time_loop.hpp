// The one time loop of every simulation (simulate for fixed contacts, simulateGeneralContacts for
// general ones), written once over any plant: the step grid and its last, shorter step; the torque
// law's sampling instants; the sample at the start of every step, watched and observed at every
// step and kept every record_every-th; actuator faults that fall between two grid times; progress
// and interrupts; a failure's time, wording and partial results. Internal to the simulation layer.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopdyn/common/error.hpp"
#include "coopdyn/simulation/simulate.hpp"
#include "integration_support.hpp"

namespace coopdyn::detail {

/// How a run's loop ended; its samples are the caller's.
struct LoopOutcome {
  bool completed = true;  ///< false: the progress callback stopped it
  std::string failure;    ///< with keep_partial, why it stopped part-way ("at t = … s: …")
  double failure_time = 0;
};

/// Progress is reported after every recorded sample and at least this often (steps), so that an
/// interrupt is seen whatever record_every is.
constexpr long kProgressEvery = 64;

/// The error being handled, at time t of the loop: its message with "at t = … s: " before it, and
/// its time (a lost contact names its own, at the stage where it was found).
struct Failure {
  std::string message;
  double time = 0;
};
Failure currentFailure(double t);
/// Rethrows the error being handled as its own kind, with currentFailure's message.
[[noreturn]] void rethrowAt(double t);

/// Runs `plant` from `state` over options' grid, appending the recorded samples to `recorded`
/// and calling observe(sample, recorded?) at every step. A Plant has
///   State, Sample (with a `time`),
///   sampleTorques(t, state)     a sampling instant of a sampled law: it reads the plant, its torques are held;
///   begin(t, state, steps_on)   the dynamics at a step's start under the torques of that step: the
///                               sample there, and the step's first RK4 stage (steps_on: a step follows);
///   step(t, state, h, from_begin)  one RK4 step of h (from_begin: its first stage is begin()'s);
///   watch(sample)               the run's limits, right after begin (NumericalError past one);
///   finite(state), nextFault(t) the first actuator fault strictly after t.
/// Inside a handler: with keep_partial and more than the initial state computed, the failure is
/// kept in `outcome` with everything up to it (the last sample, recorded or not); else rethrown.
template <typename Sample>
void keepPartial(const SimulationOptions& options, std::vector<Sample>& recorded, Sample& unrecorded, bool latest_unrecorded,
                 double t, LoopOutcome& outcome) {
  if (!options.keep_partial || recorded.size() + (latest_unrecorded ? 1 : 0) < 2) rethrowAt(t);
  if (latest_unrecorded) recorded.push_back(std::move(unrecorded));
  const Failure failure = currentFailure(t);
  outcome.failure = failure.message;
  outcome.failure_time = failure.time;
}

template <typename Plant, typename Observer>
LoopOutcome runTimeLoop(Plant& plant, typename Plant::State state, const SimulationOptions& options,
                        const ProgressCallback& progress, std::vector<typename Plant::Sample>& recorded,
                        const Observer& observe) {
  const long steps = stepCount(options);
  const long per_sample = stepsPerTorqueSample(options);
  const bool sampled = options.torque_period > 0;
  const auto gridTime = [&](long n) { return n == steps ? options.duration : static_cast<double>(n) * options.time_step; };
  recorded.reserve(static_cast<std::size_t>(steps / options.record_every + 2));
  typename Plant::Sample unrecorded;  // the latest sample when it is not kept: a failure keeps it
  bool latest_unrecorded = false;
  LoopOutcome outcome;
  double t = 0;
  try {
    for (long n = 0;; ++n) {
      t = gridTime(n);
      // A run of no steps still samples once, so that its one sample is the law's.
      if (sampled && n % per_sample == 0 && (n < steps || n == 0)) plant.sampleTorques(t, state);
      const bool keep = n == 0 || n % options.record_every == 0 || n == steps;
      typename Plant::Sample& sample = keep ? recorded.emplace_back(plant.begin(t, state, n < steps))
                                            : (unrecorded = plant.begin(t, state, n < steps));
      latest_unrecorded = !keep;
      observe(static_cast<const typename Plant::Sample&>(sample), keep);
      plant.watch(sample);
      if (n > 0 && progress && (keep || n % kProgressEvery == 0) &&
          !progress(static_cast<double>(n) / static_cast<double>(steps))) {
        outcome.completed = false;
        break;
      }
      if (n == steps) break;
      // A fault between two grid times ends a step there: no stage straddles it.
      // Every (part-)step's end is checked: the next step's dynamics are never asked for a
      // non-finite state (rungeKutta4 checks the stages in between).
      const double end = gridTime(n + 1);
      bool from_begin = true;
      const auto stepTo = [&](double until) {
        state = plant.step(t, state, until - t, from_begin);
        from_begin = false;
        t = until;
        if (!plant.finite(state)) throw NumericalError("the simulation diverged (non-finite state)");
      };
      for (double fault = plant.nextFault(t); fault < end; fault = plant.nextFault(t)) stepTo(fault);
      stepTo(end);
    }
  } catch (const InputError&) {
    keepPartial(options, recorded, unrecorded, latest_unrecorded, t, outcome);
  } catch (const NumericalError&) {
    keepPartial(options, recorded, unrecorded, latest_unrecorded, t, outcome);
  }
  return outcome;
}

}  // namespace coopdyn::detail
