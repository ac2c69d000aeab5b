#include "coopdyn/io/scenario_run.hpp"

#include <algorithm>

#include "common/overloaded.hpp"
#include "coopdyn/io/control_results.hpp"
#include "coopdyn/io/load_distribution_results.hpp"
#include "coopdyn/io/results.hpp"

namespace coopdyn::io {

namespace {

ScenarioRun::Result runCooperative(Scenario& scenario, const ProgressCallback& progress) {
  if (scenario.analysis == TaskAnalysis::kLoadDistribution) return runLoadDistribution(scenario.task, scenario.distribution, progress);
  if (scenario.control) {
    scenario.control->loop.plant.keep_partial = true;
    return runControl(scenario.task, *scenario.control, progress);
  }
  scenario.simulation.options.keep_partial = true;
  return runSimulation(scenario.task, scenario.simulation, progress);
}

ScenarioRun::Result runAny(ScenarioFile& file, const ProgressCallback& progress) {
  return std::visit(coopdyn::detail::Overloaded{[&](Scenario& s) { return runCooperative(s, progress); },
                               [&](MobileLiftScenario& s) -> ScenarioRun::Result { return runMobileLiftScenario(s, progress); },
                               [&](GeneralContactScenario& s) -> ScenarioRun::Result {
                                 s.task.options.keep_partial = true;
                                 return runGeneralContactTask(s.task, progress);
                               }},
                    file.description);
}

}  // namespace

ScenarioRun::ScenarioRun(ScenarioFile scenario, Result result) : scenario_(std::move(scenario)), result_(std::move(result)) {
  if (!completed()) return;  // interrupted (perhaps before its first sample): nothing to tabulate
  const Scenario* cooperative = scenario_.cooperative();
  std::visit(coopdyn::detail::Overloaded{[&](const SimulationRun& run) {
                          tables_ = simulationTables(*cooperative, run.result);
                          if (cooperative->task.motion.hasTrajectory()) {
                            // A plain simulation integrates the torque law; a trajectory is for check, a controller or a load distribution.
                            warnings_.push_back(std::string(InputError(cooperative->task.motion.where, "").what()) +
                                                "the trajectory is not followed by a simulation without a controller (its "
                                                "torques come from task.torques); add a controller section to track it");
                          }
                          warnFrictionCones(*cooperative, run.result);
                          if (!run.result.failed() && run.result.saturatedFraction() > 0) {
                            warnings_.push_back("the robots' effort limits clipped " +
                                                formatNumber(100 * run.result.saturatedFraction(), 1) + " % of the torque updates");
                          }
                        },
                        [&](const ControlRun& run) {
                          tables_ = controlTables(*cooperative, run);
                          warnFrictionCones(*cooperative, run.loop.plant);
                        },
                        [&](const LoadDistributionRun& run) { tables_ = loadDistributionTables(*cooperative, run); },
                        [&](const MobileLiftResult& run) {
                          tables_ = mobileLiftTables(std::get<MobileLiftScenario>(scenario_.description), run);
                          warnLiftOff(std::get<MobileLiftScenario>(scenario_.description), run);
                        },
                        [&](const GeneralContactRun& run) {
                          tables_ = generalContactTables(std::get<GeneralContactScenario>(scenario_.description), run);
                        }},
             result_);
}

void ScenarioRun::warnLiftOff(const MobileLiftScenario& scenario, const MobileLiftResult& result) {
  const LinkedRobotChain& chain = scenario.task.chain;
  auto leaving = [&](const LiftOff& lift_off) {
    return (lift_off.robot >= 0 ? "robot '" + chain.robot(lift_off.robot).name + "' leaves the ground"
                                : std::string("no share of the forces keeps every robot on the ground")) +
           " at a/g = " + formatNumber(lift_off.acceleration / chain.gravity()) + " (a = " +
           formatNumber(lift_off.acceleration) + " m/s²)";
  };
  if (result.dynamic_lift_off) {
    const DynamicLift& lift = *result.dynamic_lift;
    warnings_.push_back("dynamic_lift: not possible at a/g = " + formatNumber(lift.acceleration / chain.gravity()) + ": " +
                        lift.infeasibility + "; " + leaving(*result.dynamic_lift_off));
  }
  const auto off = std::count_if(result.acceleration_sweep.begin(), result.acceleration_sweep.end(),
                                 [](const AccelerationSample& a) { return !a.lift.on_ground; });
  if (off == 0) return;
  std::string message = "acceleration_sweep: " + std::to_string(off) + " of its " + std::to_string(result.acceleration_sweep.size()) +
                        " samples do not keep every robot on the ground (on_ground = 0 in acceleration_sweep.csv)";
  if (result.sweep_lift_off) {
    message += "; first " + leaving(*result.sweep_lift_off);
  } else {
    // Off the ground from the sweep's first sample: no crossing to locate, but the robot that leaves.
    const auto first_off = std::find_if(result.acceleration_sweep.begin(), result.acceleration_sweep.end(),
                                        [](const AccelerationSample& a) { return !a.lift.on_ground; });
    const int robot = first_off->lift.leaving_robot;
    message += "; at a/g = " + formatNumber(first_off->acceleration_over_g) + ", the first such sample, " +
               (robot >= 0 ? "robot '" + chain.robot(robot).name + "' leaves the ground"
                           : std::string("no share of the forces keeps every robot on the ground"));
  }
  warnings_.push_back(message);
}

void ScenarioRun::warnFrictionCones(const Scenario& scenario, const SimulationResult& result) {
  for (const FrictionConeRecord& cone : result.friction_cones) {
    if (!cone.left()) continue;
    const std::string who = "robot '" + scenario.model().robot(cone.robot).name + "'";
    if (cone.first_pull >= 0) {
      warnings_.push_back(who + " pulled on the object from t = " + formatNumber(cone.first_pull, 3) +
                          " s: a point contact only pushes (task.limits.friction_cone: warn)");
    }
    if (cone.first_past >= 0) {
      warnings_.push_back("the contact force of " + who + " left its friction cone at t = " + formatNumber(cone.first_past, 3) +
                          " s, at most " + formatNumber(cone.max_ratio, 3) + " times what μ = " + formatNumber(cone.friction) +
                          " allows (t = " + formatNumber(cone.max_ratio_time, 3) + " s; task.limits.friction_cone: warn)");
    }
  }
}

bool ScenarioRun::completed() const {
  return std::visit(coopdyn::detail::Overloaded{[](const SimulationRun& run) { return run.result.completed; },
                               [](const ControlRun& run) { return run.loop.plant.completed; },
                               [](const LoadDistributionRun& run) { return run.completed; },
                               [](const MobileLiftResult& run) { return run.completed; },
                               [](const GeneralContactRun& run) { return run.plant.completed; }},
                    result_);
}

const std::string& ScenarioRun::failure() const {
  static const std::string none;
  return std::visit(coopdyn::detail::Overloaded{[](const SimulationRun& run) -> const std::string& { return run.result.failure; },
                               [](const ControlRun& run) -> const std::string& { return run.loop.plant.failure; },
                               [](const LoadDistributionRun&) -> const std::string& { return none; },
                               [](const MobileLiftResult&) -> const std::string& { return none; },
                               [](const GeneralContactRun& run) -> const std::string& { return run.plant.failure; }},
                    result_);
}

std::string ScenarioRun::summaryJson(const std::vector<std::string>& files) const {
  const Scenario* cooperative = scenario_.cooperative();
  return std::visit(
      coopdyn::detail::Overloaded{[&](const SimulationRun& run) { return simulationSummaryJson(*cooperative, run, files); },
                 [&](const ControlRun& run) { return controlSummaryJson(*cooperative, run, files); },
                 [&](const LoadDistributionRun& run) { return loadDistributionSummaryJson(*cooperative, run, files); },
                 [&](const MobileLiftResult& run) {
                   return mobileLiftSummaryJson(std::get<MobileLiftScenario>(scenario_.description), run, files);
                 },
                 [&](const GeneralContactRun& run) {
                   return generalContactSummaryJson(std::get<GeneralContactScenario>(scenario_.description), run, files);
                 }},
      result_);
}

ScenarioRun runScenario(ScenarioFile scenario, const ProgressCallback& progress) {
  ScenarioRun::Result result = runAny(scenario, progress);
  return ScenarioRun(std::move(scenario), std::move(result));
}

}  // namespace coopdyn::io
