// coopdyn: the command-line tool. Thin by design: parse, call the library, print.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/io/load_distribution_run.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/results.hpp"
#include "coopdyn/io/scenario.hpp"

namespace {

using namespace coopdyn;

constexpr int kExitInputError = 1;
constexpr int kExitNumericalError = 2;
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_interrupted{false};
void onInterrupt(int) { g_interrupted = true; }

struct RunOptions {
  std::string file;
  std::string out;
  bool json = false;
  bool quiet = false;
};

// The torque law the scenario's task asks for.
TorqueLaw torqueLaw(const io::Scenario& scenario) {
  const CooperativeModel& model = scenario.model;
  const io::TaskSpec& task = scenario.task;
  switch (task.torques) {
    case io::TorqueChoice::kZero:
      return [](double, const CooperativeState&, CooperativeData&, Eigen::VectorXd& tau) { tau.setZero(); };
    case io::TorqueChoice::kConstant:
      return [&task](double, const CooperativeState&, CooperativeData&, Eigen::VectorXd& tau) { tau = task.constant_torques; };
    case io::TorqueChoice::kHold:
      break;
  }
  // Each grasp pushes towards the centre of mass with the squeeze force (its internal part is
  // kept). That direction is fixed in the grasp frame, so the contact components are constant.
  Eigen::VectorXd squeeze;
  if (task.squeeze != 0) {
    squeeze = Eigen::VectorXd::Zero(model.numContactComponents());
    for (int i = 0; i < model.numRobots(); ++i) {
      const Transform& X_OG = model.grasp(i).X_OG;
      const Eigen::Vector3d towards_G = X_OG.rotation().transpose() * (model.object().com_O - X_OG.translation());
      const auto& B = model.wrenchBasis(i);
      squeeze.segment(model.contactOffset(i), B.cols()) = B.topRows<3>().transpose() * towards_G.normalized() * task.squeeze;
    }
  }
  return [&model, squeeze](double, const CooperativeState& state, CooperativeData& data, Eigen::VectorXd& tau) {
    staticHoldingTorques(model, data, state, tau, squeeze);
  };
}

ProgressCallback progressBar(bool show) {
  return [show](double fraction) {
    if (show) {
      const int width = 40, filled = static_cast<int>(fraction * width);
      std::fprintf(stderr, "\r[%s%s] %3d%%", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), static_cast<int>(fraction * 100));
      if (fraction >= 1) std::fprintf(stderr, "\n");
    }
    return !g_interrupted.load();
  };
}

std::string vector3(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "[" << std::setw(8) << v.x() << ", " << std::setw(8) << v.y() << ", "
      << std::setw(8) << v.z() << "]";
  return out.str();
}

void printSystem(const io::Scenario& scenario, const ClosedChainMobility& mobility) {
  const CooperativeModel& model = scenario.model;
  std::cout << "scenario " << scenario.name << (model.planar() ? " (planar)" : "") << "\n";
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    std::cout << "  robot " << robot.name << ": " << scenario.robot_sources[static_cast<std::size_t>(i)] << ", "
              << robot.model.nv() << " joints (" << robot.model.numActuated() << " actuated), grasp "
              << contactTypeName(model.grasp(i).contact) << "\n";
  }
  std::cout << "  object " << model.object().name << ": " << model.object().mass << " kg\n"
            << "  degrees of freedom: " << model.nv() << " joints, " << model.numActuated() << " actuated\n"
            << "  closed-chain mobility: " << mobility.mobility << "\n"
            << "  grasp rank: " << mobility.grasp_rank << " of " << model.objectDof() << ", internal-force dimension "
            << mobility.internal_force_dimension << "\n";
}

ClosedChainMobility mobilityAtStart(const io::Scenario& scenario) {
  CooperativeData data(scenario.model);
  updateClosedChainKinematics(scenario.model, data, scenario.initial_state);
  return closedChainMobility(scenario.model, data);
}

int check(const std::string& file, bool json) {
  const io::Scenario scenario = io::loadScenario(file);
  const ClosedChainMobility mobility = mobilityAtStart(scenario);
  const std::vector<io::TaskIssue> issues = io::checkTask(scenario);
  if (json) {
    std::cout << io::checkSummaryJson(scenario, mobility, issues) << "\n";
  } else {
    printSystem(scenario, mobility);
    if (mobility.grasp_rank < scenario.model.objectDof()) {
      CooperativeData data(scenario.model);
      updateClosedChainKinematics(scenario.model, data, scenario.initial_state);
      std::cout << "  warning: " << describeUnresistedMotion(scenario.model, data, scenario.initial_state) << "\n";
    }
    std::cout << (issues.empty() ? "ok\n" : "problems found\n");
    for (const auto& issue : issues) std::cerr << "coopdyn: " << issue.describe() << "\n";
  }
  return issues.empty() ? 0 : kExitInputError;
}

int simulateScenario(const io::Scenario& scenario, const RunOptions& options) {
  const ClosedChainMobility mobility = mobilityAtStart(scenario);
  if (mobility.grasp_rank < scenario.model.objectDof()) {
    CooperativeData data(scenario.model);
    updateClosedChainKinematics(scenario.model, data, scenario.initial_state);
    throw NumericalError("grasp rank " + std::to_string(mobility.grasp_rank) + " of " +
                         std::to_string(scenario.model.objectDof()) + ": " +
                         describeUnresistedMotion(scenario.model, data, scenario.initial_state));
  }
  SimulationOptions sim;
  sim.duration = scenario.task.duration;
  sim.time_step = scenario.task.time_step;
  sim.record_every = scenario.record_every;
  sim.stabilization = scenario.task.stabilization;
  const bool show_progress = !options.quiet && !options.json && ::isatty(STDERR_FILENO);
  std::optional<io::OutputDirectory> output;
  if (!options.out.empty()) output.emplace(options.out);
  const SimulationResult result = simulate(scenario.model, scenario.initial_state, torqueLaw(scenario), sim,
                                           progressBar(show_progress));
  if (!result.completed) {
    std::cerr << "coopdyn: interrupted; nothing was written\n";
    return kExitInterrupted;
  }
  std::vector<std::string> files;
  if (output) {
    for (const auto& [name, text] : io::simulationCsv(scenario, result)) output->write(name, text);
    for (const auto& path : output->commit()) files.push_back(path.string());
  }
  if (options.json) {
    std::cout << io::simulationSummaryJson(scenario, result, mobility, files) << "\n";
    return 0;
  }
  if (options.quiet) return 0;
  printSystem(scenario, mobility);
  const SimulationSample& last = result.samples.back();
  std::cout << "simulated " << last.time << " s in steps of " << sim.time_step << " s\n";
  std::cout << "contact wrenches at t = " << last.time << " s (robot on object, world axes, at the grasp):\n";
  for (int i = 0; i < scenario.model.numRobots(); ++i) {
    const Force& w = last.contact_wrench[static_cast<std::size_t>(i)];
    std::cout << "  " << std::left << std::setw(10) << scenario.model.robot(i).name << std::right << " force "
              << vector3(w.linear()) << " N   moment " << vector3(w.angular()) << " N m\n";
  }
  std::cout << "internal forces (squeeze) at t = " << last.time << " s:\n";
  for (const auto& pair : last.internal.pairs) {
    std::cout << "  " << scenario.model.robot(pair.first).name << " - " << scenario.model.robot(pair.second).name
              << ": tension " << std::fixed << std::setprecision(4) << pair.tension << " N"
              << (pair.tension < 0 ? " (compression)" : "") << ", twist " << pair.twist << " N m\n";
  }
  std::cout << std::scientific << std::setprecision(3) << "largest closure error: " << result.maxClosurePosition()
            << " m, " << result.maxClosureAngle() << " rad\n"
            << "energy balance error (relative): " << result.energyDriftRelative() << "\n";
  for (const auto& f : files) std::cout << "wrote " << f << "\n";
  return 0;
}

int distributeScenario(const io::Scenario& scenario, const RunOptions& options) {
  const bool show_progress = !options.quiet && !options.json && ::isatty(STDERR_FILENO);
  std::optional<io::OutputDirectory> output;
  if (!options.out.empty()) output.emplace(options.out);
  const io::LoadDistributionRun run = io::runLoadDistribution(scenario, progressBar(show_progress));
  if (!run.completed) {
    std::cerr << "coopdyn: interrupted; nothing was written\n";
    return kExitInterrupted;
  }
  std::vector<std::string> files;
  if (output) {
    for (const auto& [name, text] : io::loadDistributionCsv(scenario, run)) output->write(name, text);
    for (const auto& path : output->commit()) files.push_back(path.string());
  }
  if (options.json) {
    std::cout << io::loadDistributionSummaryJson(scenario, run, files) << "\n";
    return 0;
  }
  if (options.quiet) return 0;
  const CooperativeModel& model = scenario.model;
  std::cout << "load distribution along " << run.time.back() << " s, " << run.time.size() << " samples\n";
  std::cout << "peak |torque| per joint (N m):\n";
  for (const auto& series : run.series) {
    for (int i = 0; i < model.numRobots(); ++i) {
      const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
      Eigen::VectorXd peak = Eigen::VectorXd::Zero(n);
      for (const auto& tau : series.tau) peak = peak.cwiseMax(tau.segment(offset, n).cwiseAbs());
      std::cout << "  " << std::left << std::setw(11) << series.criterion << std::setw(10) << model.robot(i).name
                << std::right << std::fixed << std::setprecision(4);
      for (int j = 0; j < n; ++j) std::cout << std::setw(9) << peak[j];
      std::cout << "\n";
    }
  }
  std::cout << "energies (J):          net input   ||qd*tau|| integral   sum |qd*tau| integral\n";
  for (const auto& series : run.series) {
    const io::DistributionEnergies e = io::distributionEnergies(run, series);
    std::cout << "  " << std::left << std::setw(20) << series.criterion << std::right << std::scientific
              << std::setprecision(4) << std::setw(12) << e.net_input << std::setw(20) << e.joint_power_norm
              << std::setw(22) << e.absolute_joint << "\n";
  }
  for (const auto& f : files) std::cout << "wrote " << f << "\n";
  return 0;
}

int liftScenario(const std::string& file, const RunOptions& options, bool check_only) {
  const io::MobileLiftScenario scenario = io::loadMobileLiftScenario(file);
  const io::MobileLiftResult result = io::runMobileLift(scenario);
  std::vector<std::string> files;
  if (!check_only && !options.out.empty()) {
    const auto tables = io::mobileLiftCsv(scenario, result);
    if (!tables.empty()) {
      io::OutputDirectory output(options.out);
      for (const auto& [name, text] : tables) output.write(name, text);
      for (const auto& path : output.commit()) files.push_back(path.string());
    }
  }
  if (options.json) {
    std::cout << io::mobileLiftSummaryJson(scenario, result, files) << "\n";
    return 0;
  }
  if (options.quiet) return 0;
  const LinkedRobotChain& chain = scenario.chain;
  std::cout << "mobile lift " << scenario.name << ": " << chain.numRobots() << " linked robots, "
            << (result.redundancy ? std::to_string(result.redundancy) + " free traction parameter(s)" : "no redundancy")
            << "\n  robot      traction (N)  normal (N)  friction needed  tipping fraction\n";
  for (int i = 0; i < chain.numRobots(); ++i) {
    const RobotContactDemand& d = result.demands[static_cast<std::size_t>(i)];
    std::cout << "  " << std::left << std::setw(10) << chain.robot(i).name << std::right << std::fixed
              << std::setprecision(3) << std::setw(13) << std::abs(d.traction) << std::setw(12) << d.normal
              << std::setw(17) << d.friction_required << std::setw(18);
    if (d.tipping_fraction) {
      std::cout << *d.tipping_fraction << "\n";
    } else {
      std::cout << "-" << "\n";
    }
  }
  if (result.equal_friction_share) {
    std::cout << "  equal friction at share " << *result.equal_friction_share << ": mu = " << *result.equal_friction_mu
              << "\n";
    for (const auto& [robot, share] : result.tipping_limits) {
      std::cout << "  robot " << chain.robot(robot).name << " reaches its tipping limit at share " << share << "\n";
    }
  }
  if (result.redundancy > 0) {
    std::cout << "  optimum (min largest friction within the tipping cones): mu = " << result.optimum.max_friction
              << " at shares " << tractionShares(chain, result.forces).transpose() << "\n";
  }
  if (result.dynamic_acceleration) {
    std::cout << "  dynamic lift at a = " << *result.dynamic_acceleration << " m/s^2: friction needed";
    for (const RobotContactDemand& d : result.dynamic_demands) std::cout << " " << d.friction_required;
    std::cout << "\n";
  }
  for (const auto& f : files) std::cout << "wrote " << f << "\n";
  return 0;
}

int info(const std::string& robot_name, const std::vector<double>& q_deg) {
  const RobotModel model = std::filesystem::exists(robot_name) ? robotFromUrdfFile(robot_name) : builtinRobot(robot_name);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  if (!q_deg.empty()) {
    if (static_cast<int>(q_deg.size()) != model.nq()) {
      throw InputError(expectedGot("--q-deg values for robot '" + model.name() + "'", model.nq(), static_cast<long>(q_deg.size())));
    }
    for (int i = 0; i < model.nq(); ++i) q[i] = q_deg[static_cast<std::size_t>(i)] * M_PI / 180;
  }
  std::cout << "robot " << model.name() << ": " << model.nq() << " joints, " << model.numActuated() << " actuated\n";
  std::cout << "  joint        type       lower (deg)  upper (deg)  torque limit  link mass (kg)\n";
  for (int i = 0; i < model.nq(); ++i) {
    const auto& j = model.joint(i);
    std::cout << "  " << std::left << std::setw(12) << j.name << " " << std::setw(10)
              << (j.type == JointType::kRevolute ? "revolute" : "prismatic") << std::right << std::fixed
              << std::setprecision(1) << std::setw(12) << j.position_lower * 180 / M_PI << std::setw(13)
              << j.position_upper * 180 / M_PI << std::setw(14) << j.effort_limit << std::setprecision(3)
              << std::setw(16) << model.link(i).inertia.mass() << (j.actuated ? "" : "  passive") << "\n";
  }
  RobotData data(model);
  forwardKinematics(model, data, q);
  const Transform X = updateFramePlacement(model, data, model.toolFrame());
  const Eigen::IOFormat fmt(6, 0, "  ", "\n", "    [", "]");
  std::cout << "state q (deg): " << (q * 180 / M_PI).transpose().format(Eigen::IOFormat(3)) << "\n";
  std::cout << "tool frame '" << model.frame(model.toolFrame()).name << "' position (m): " << vector3(X.translation())
            << "  rpy (deg): " << vector3(rollPitchYawFromRotation<double>(X.rotation()) * 180 / M_PI) << "\n";
  std::cout << "gravity torques (N m):\n" << gravityTorques(model, data, q).transpose().format(fmt) << "\n";
  if (!model.isMassless()) std::cout << "mass matrix (kg m^2):\n" << crba(model, data, q).format(fmt) << "\n";
  std::cout << "tool Jacobian (world axes):\n"
            << computeFrameJacobian(model, data, q, model.toolFrame(), ReferenceFrame::kWorld).format(fmt) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopdyn: several robots handling one object together — model, load sharing, simulation"};
  app.require_subcommand(1);
  std::string file;
  bool json = false;
  auto* check_cmd = app.add_subcommand("check", "Load and validate a scenario; summarise the system and the task");
  check_cmd->add_option("file", file, "Scenario YAML file")->required();
  check_cmd->add_flag("--json", json, "Print a machine-readable summary");

  RunOptions run_options;
  auto* run_cmd = app.add_subcommand("run", "Run the task a scenario describes and write its time series");
  run_cmd->add_option("file", run_options.file, "Scenario YAML file")->required();
  run_cmd->add_option("--out", run_options.out, "Folder for the CSV time series (default: results/<scenario name>)");
  run_cmd->add_flag("--json", run_options.json, "Print a machine-readable summary on standard output");
  run_cmd->add_flag("--quiet", run_options.quiet, "Print nothing but errors");

  RunOptions demo_options;
  auto* demo_cmd = app.add_subcommand("demo", "Run the built-in scenario: two PUMA 560 holding a box");
  demo_cmd->add_option("--out", demo_options.out, "Folder for the CSV time series (default: none)");
  demo_cmd->add_flag("--json", demo_options.json, "Print a machine-readable summary on standard output");
  bool print_scenario = false;
  demo_cmd->add_flag("--print-scenario", print_scenario, "Print the built-in scenario's YAML and exit");

  std::string robot;
  std::vector<double> q_deg;
  auto* info_cmd = app.add_subcommand("info", "Describe a robot (built-in name or URDF file) and its dynamics at a state");
  info_cmd->add_option("robot", robot, "Built-in robot (puma560, puma262, planar3r) or URDF file")->required();
  info_cmd->add_option("--q-deg", q_deg, "Joint angles in degrees (default: zero)")->delimiter(',');

  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  try {
    if (*check_cmd) {
      if (io::isMobileLiftFile(file)) return liftScenario(file, RunOptions{file, "", json, false}, true);
      return check(file, json);
    }
    if (*run_cmd && io::isMobileLiftFile(run_options.file)) return liftScenario(run_options.file, run_options, false);
    if (*run_cmd) {
      const io::Scenario scenario = io::loadScenario(run_options.file);
      if (run_options.out.empty()) run_options.out = "results/" + scenario.name;
      if (scenario.task.analysis == io::TaskAnalysis::kLoadDistribution) return distributeScenario(scenario, run_options);
      return simulateScenario(scenario, run_options);
    }
    if (*demo_cmd) {
      if (print_scenario) {
        std::cout << io::demoScenarioText();
        return 0;
      }
      const io::Scenario scenario = io::loadScenarioFromString(io::demoScenarioText(), "<built-in demo>", ".");
      return simulateScenario(scenario, demo_options);
    }
    if (*info_cmd) return info(robot, q_deg);
  } catch (const InputError& error) {
    std::cerr << "coopdyn: " << error.what() << "\n";
    return kExitInputError;
  } catch (const NumericalError& error) {
    std::cerr << "coopdyn: " << error.what() << "\n";
    return kExitNumericalError;
  } catch (const ContractError& error) {
    std::cerr << "coopdyn: " << error.what() << "\n";
    return kExitInputError;
  }
  return 0;
}
