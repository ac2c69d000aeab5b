#include "coopdyn/task/load_distribution_task.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace coopdyn {

const char* criterionName(DistributionCriterion criterion) {
  switch (criterion) {
    case DistributionCriterion::kSingleRobot: return "single";
    case DistributionCriterion::kMinimumTorque: return "min_torque";
    case DistributionCriterion::kMinimumPower: return "min_power";
    case DistributionCriterion::kLimited: return "limited";
  }
  return "?";
}

const DistributionSeries* LoadDistributionRun::find(DistributionCriterion criterion) const {
  for (const auto& s : series) {
    if (s.criterion == criterion) return &s;
  }
  return nullptr;
}

namespace {

void demandCriteriaFit(const CooperativeModel& model, const LoadDistributionTask& distribution) {
  COOPDYN_DEMAND(distribution.sample_rate > 0, "the sample rate must be positive");
  for (const DistributionCriterion c : distribution.criteria) {
    if (c != DistributionCriterion::kSingleRobot) continue;
    COOPDYN_DEMAND(distribution.single_robot >= 0 && distribution.single_robot < model.numRobots(),
                   "the single-robot criterion needs the index of the robot that carries the object alone");
    COOPDYN_DEMAND(model.grasp(distribution.single_robot).contact == ContactType::kRigid,
                   "a robot carries the object alone only with a rigid grasp");
  }
}

// Trapezoidal ∫ over the samples of the three input powers of a series.
DistributionEnergies energiesOf(const LoadDistributionRun& run, const DistributionSeries& series) {
  DistributionEnergies e;
  auto powers = [&](std::size_t k) {
    const Eigen::VectorXd p = run.v[k].cwiseProduct(series.tau[k]);
    return std::array<double, 3>{std::abs(p.sum()), p.norm(), p.cwiseAbs().sum()};
  };
  for (std::size_t s = 1; s < run.time.size(); ++s) {
    const double dt = run.time[s] - run.time[s - 1];
    const auto a = powers(s - 1), b = powers(s);
    e.net_input += 0.5 * dt * (a[0] + b[0]);
    e.joint_power_norm += 0.5 * dt * (a[1] + b[1]);
    e.absolute_joint += 0.5 * dt * (a[2] + b[2]);
  }
  return e;
}

void summarise(LoadDistributionRun& run, int N) {
  for (std::size_t s = 1; s < run.time.size(); ++s) {
    run.object_energy +=
        0.5 * (run.time[s] - run.time[s - 1]) * (std::abs(run.object_power[s - 1]) + std::abs(run.object_power[s]));
  }
  for (DistributionSeries& series : run.series) {
    series.peak_torque = Eigen::VectorXd::Zero(N);
    for (const auto& tau : series.tau) series.peak_torque = series.peak_torque.cwiseMax(tau.cwiseAbs());
    series.energies = energiesOf(run, series);
  }
}

}  // namespace

long loadDistributionSampleCount(const TaskMotion& motion, const LoadDistributionTask& distribution) {
  if (!motion.hasTrajectory()) return 1;
  constexpr double kMaxSamples = 2e6;
  const double samples = std::max(2.0, std::ceil(motion.endTime() * distribution.sample_rate) + 1);
  if (!(samples <= kMaxSamples)) {
    throw InputError("the load distribution would take " + formatNumber(samples, 0) + " samples, more than 2 x 10^6 (gigabytes): "
                     "lower load_distribution.sample_rate_hz to " + formatNumber((kMaxSamples - 1) / motion.endTime(), 3) +
                     " Hz or less, or shorten the trajectory");
  }
  return static_cast<long>(samples);
}

LoadDistributionRun runLoadDistribution(const CooperativeTask& task, const LoadDistributionTask& distribution,
                                        const ProgressCallback& progress) {
  const CooperativeModel& model = task.model;
  demandCriteriaFit(model, distribution);
  const double end = task.motion.endTime();
  const long samples = loadDistributionSampleCount(task.motion, distribution);

  LoadDistributionRun run;
  for (const DistributionCriterion c : distribution.criteria) run.series.push_back({c, {}, {}, {}});
  CooperativeData cdata(model);
  LoadDistributionData ddata(model);
  ClosedChainMotion motion(model);
  motion.state = task.initial_state;
  std::optional<LimitedLoadDistribution> limited;
  if (std::count(distribution.criteria.begin(), distribution.criteria.end(), DistributionCriterion::kLimited)) {
    limited.emplace(model, distribution.limits);
  }
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(model.nv());
  for (long s = 0; s < samples; ++s) {
    const double t = samples == 1 ? 0.0 : end * static_cast<double>(s) / static_cast<double>(samples - 1);
    closedChainMotionAt(task, t, cdata, motion);
    updateDynamicLoads(model, cdata, ddata, motion);
    run.time.push_back(t);
    run.q.push_back(motion.state.q);
    run.v.push_back(motion.state.v);
    run.object_power.push_back(motion.state.V_WC.toVector().dot(model.fromObjectComponents(ddata.P)));
    try {
      for (DistributionSeries& series : run.series) {
        switch (series.criterion) {
          case DistributionCriterion::kSingleRobot:
            carryAlone(model, cdata, ddata, distribution.single_robot);
            break;
          case DistributionCriterion::kMinimumTorque:
            distributeLoadLexicographic(model, cdata, ddata, unit);
            break;
          case DistributionCriterion::kMinimumPower:
            distributeLoadLexicographic(model, cdata, ddata, minimumPowerWeights(motion.state.v),
                                        distribution.criterion_tolerance);
            break;
          case DistributionCriterion::kLimited: {
            const LimitedDistributionResult result = limited->distribute(model, cdata, ddata, unit, s > 0);
            if (!result.feasible) throw InfeasibleError(result.infeasibility);
            break;
          }
        }
        series.tau.push_back(ddata.tau);
      }
    } catch (const InfeasibleError& error) {
      throw InfeasibleError("at t = " + formatNumber(t, 3) + " s: " + error.what());
    } catch (const NumericalError& error) {
      throw NumericalError("at t = " + formatNumber(t, 3) + " s: " + error.what());
    }
    if (progress && !progress(static_cast<double>(s + 1) / samples)) {
      run.completed = false;
      break;
    }
  }
  summarise(run, model.nv());
  return run;
}

}  // namespace coopdyn
