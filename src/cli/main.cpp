// coopdyn: the command-line tool. Thin by design: parse the arguments, call the task layer,
// print (print.hpp) or write (io, report).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "coopdyn/io/control_results.hpp"
#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/load_distribution_results.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/results.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/io/scenario_file.hpp"
#include "coopdyn/io/scenario_check.hpp"
#include "coopdyn/io/scenario_run.hpp"
#include "coopdyn/model/catalogue.hpp"
#include "coopdyn/model/urdf.hpp"
#include "coopdyn/report/html_report.hpp"
#include "coopdyn/report/scene.hpp"
#include "print.hpp"

namespace {

using namespace coopdyn;

// Exit codes (docs/scenario.md): the run's outcome for scripts.
constexpr int kExitInputError = 1;
constexpr int kExitNumericalError = 2;
constexpr int kExitInfeasible = 3;
constexpr int kExitInternalError = 70;  // EX_SOFTWARE
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_interrupted{false};
void onInterrupt(int) { g_interrupted = true; }

struct RunOptions {
  std::string file;
  std::string out;     ///< folder for the CSV files; empty: none
  std::string report;  ///< the HTML report's file; empty: none
  bool json = false;
  bool quiet = false;
};

// A progress bar on standard error when it is a terminal, redrawn at most five times a second;
// stops the run on an interrupt. g_bar_open: a bar is drawn and its line not ended.
bool g_bar_open = false;
ProgressCallback progressBar(const RunOptions& options) {
  const bool show = !options.quiet && !options.json && ::isatty(STDERR_FILENO);
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [show, last](double fraction) {
    const auto now = std::chrono::steady_clock::now();
    if (show && (fraction >= 1 || now - *last >= std::chrono::milliseconds(200))) {
      *last = now;
      const int width = 40, filled = static_cast<int>(fraction * width);
      std::fprintf(stderr, "\r[%s%s] %3d%%", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), static_cast<int>(fraction * 100));
      g_bar_open = fraction < 1;
      if (fraction >= 1) std::fprintf(stderr, "\n");
    }
    return !g_interrupted.load();
  };
}

// A message on standard error, on a line of its own even after a progress bar.
std::ostream& errorLine() {
  if (g_bar_open) std::cerr << "\n";
  g_bar_open = false;
  return std::cerr;
}

// The report's file can be written, and writing it destroys nothing of the run's: checked
// before a run, so that a run is not made for nothing. Not the scenario file, not a file of the
// output folder (but its report.html), nothing that is not an earlier report.
void demandWritableReport(const RunOptions& options) {
  namespace fs = std::filesystem;
  const std::string& report = options.report;
  std::error_code error;
  const fs::path target = fs::weakly_canonical(fs::absolute(report, error), error);
  if (!options.file.empty() && fs::exists(options.file, error) && fs::equivalent(options.file, report, error)) {
    throw InputError(InputLocation(report), "is the run's scenario file: --report would overwrite it");
  }
  if (!options.out.empty()) {
    fs::path out = fs::weakly_canonical(fs::absolute(options.out, error), error);
    if (out.filename().empty()) out = out.parent_path();  // "res/x/" names the folder res/x
    const bool inside = target.parent_path() == out || target == out;
    if (inside && target.filename() != "report.html") {
      throw InputError(InputLocation(report), "is in the run's output folder (--out), which the run writes whole: name it "
                                              "report.html there, or put it beside the folder");
    }
  }
  report::demandReplaceableByReport(report);
  const fs::path folder = fs::absolute(report, error).parent_path();
  if (!fs::is_directory(folder, error)) throw InputError(InputLocation(report), "cannot write the report: its folder does not exist");
  if (::access(folder.c_str(), W_OK) != 0) throw InputError(InputLocation(report), "cannot write the report: its folder is not writable");
}

// The output folder and the report, opened before a run so that a folder that cannot be written
// fails at once.
class Output {
 public:
  // From here on a run has work to lose or files to leave behind: an interrupt is caught, and the
  // run stops at its next progress report and writes nothing. Until then — while a file is read —
  // an interrupt ends the process at once, which loses nothing.
  explicit Output(const RunOptions& options) : report_(options.report) {
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    if (!report_.empty()) demandWritableReport(options);
    if (!options.out.empty()) {
      out_ = options.out;
      folder_.emplace(options.out);
    }
  }
  // Writes the tables as CSV files with summary.json and scene.json, as one whole, then the report
  // (none for a failed run); returns the summary, which names the CSV files written.
  std::string write(const io::ScenarioRun& run) {
    std::vector<std::string> files;
    if (folder_) {
      for (const io::ResultTable& table : run.tables()) files.push_back((std::filesystem::path(out_) / table.file).string());
    }
    const std::string summary = run.summaryJson(files);
    const bool with_report = !report_.empty() && !run.failed();
    if (!folder_ && !with_report) return summary;
    const std::string scene = report::sceneJson(report::sceneOf(run));
    const std::string html = with_report ? report::reportHtml({summary, scene, run.tables()}) : std::string();
    if (folder_) {
      for (const io::ResultTable& table : run.tables()) folder_->write(table.file, io::csvText(table));
      folder_->write("summary.json", summary + "\n");
      folder_->write("scene.json", scene + "\n");
      folder_->commit();
      written_ = files;
    }
    if (with_report) {
      try {
        report::writeReport(report_, html);
      } catch (const InputError& error) {
        if (!folder_) throw;
        throw InputError(error.location(), error.message() + " (the run's results are written in " + out_ + ")");
      }
      written_.push_back(report_);
    }
    return summary;
  }
  /// The files written, for the terminal: the CSV tables and the report.
  const std::vector<std::string>& written() const { return written_; }
  bool reportSkipped(const io::ScenarioRun& run) const { return !report_.empty() && run.failed(); }

 private:
  std::string out_;
  std::string report_;
  std::optional<io::OutputDirectory> folder_;
  std::vector<std::string> written_;
};

int interrupted() {
  errorLine() << "coopdyn: interrupted; nothing was written\n";
  return kExitInterrupted;
}

// Loads a scenario of any kind and checks it (io::checkScenario): its summary, and each problem on
// stderr; exit 1 when there are problems.
int check(const std::string& path, bool json) {
  const io::ScenarioCheck result = io::checkScenario(io::loadScenarioFile(path));
  if (json) {
    std::cout << result.summaryJson() << "\n";
  } else {
    cli::printCheck(std::cout, result);
    for (const std::string& problem : result.problems()) std::cerr << "coopdyn: " << problem << "\n";
  }
  return result.ok() ? 0 : kExitInputError;
}

// A run that failed numerically part-way: its results up to then are written, marked failed in
// the JSON, and the error closes the run with exit 2.
int failedPartWay(const std::string& failure, const Output& output) {
  errorLine() << "coopdyn: " << failure
              << (output.written().empty() ? std::string() : "; the results up to then are written (status: failed)")
              << "\n";
  return kExitNumericalError;
}

// A run of any kind, through the one entry point: its files written (a run that failed part-way
// keeps what it computed), its summary printed; the exit code.
int runScenarioFile(io::ScenarioFile file, const RunOptions& options) {
  Output output(options);
  const io::ScenarioRun run = io::runScenario(std::move(file), progressBar(options));
  if (!run.completed()) return interrupted();
  for (const std::string& warning : run.warnings()) errorLine() << "coopdyn: warning: " << warning << "\n";
  const std::string summary = output.write(run);
  if (options.json) std::cout << summary << "\n";
  if (output.reportSkipped(run)) errorLine() << "coopdyn: no report: a failed run gets none\n";
  if (run.failed()) return failedPartWay(run.failure(), output);
  if (options.json || options.quiet) return 0;
  cli::printRun(std::cout, run);
  cli::printFiles(std::cout, output.written());
  return 0;
}

int run(RunOptions options) {
  io::ScenarioFile file = io::loadScenarioFile(options.file);
  if (options.out.empty()) options.out = "results/" + file.name();
  return runScenarioFile(std::move(file), options);
}

// The report of a finished run's output folder.
int reportOnFolder(const std::string& folder, const std::string& html_file) {
  const std::string written = report::writeReportOfFolder(folder, html_file);
  std::cout << "wrote " << written << "\n";  // only once it is written
  return 0;
}

// A built-in robot's name, or a URDF file: a name that looks like a path is a file that must exist.
RobotModel robotNamedOnTheCommandLine(const std::string& robot_name) {
  if (std::filesystem::exists(robot_name)) return robotFromUrdfFile(robot_name);
  const bool looks_like_a_path = robot_name.find('/') != std::string::npos || robot_name.find('.') != std::string::npos;
  if (looks_like_a_path) throw InputError(InputLocation(robot_name), "file not found");
  return builtinRobot(robot_name);
}

int info(const std::string& robot_name, const std::vector<double>& q_deg) {
  const RobotModel model = robotNamedOnTheCommandLine(robot_name);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  if (!q_deg.empty()) {
    if (static_cast<int>(q_deg.size()) != model.nq()) {
      throw InputError(expectedGot("--q-deg values for robot '" + model.name() + "'", model.nq(), static_cast<long>(q_deg.size())));
    }
    for (int i = 0; i < model.nq(); ++i) {
      const bool revolute = model.joint(i).type == JointType::kRevolute;
      q[i] = q_deg[static_cast<std::size_t>(i)] * (revolute ? M_PI / 180 : 1.0);
    }
  }
  for (const std::string& warning : cli::jointLimitWarnings(model, q)) errorLine() << "coopdyn: warning: " << warning << "\n";
  cli::printRobotInfo(std::cout, model, q);
  return 0;
}

// Runs a command, turning the library's errors into a message and an exit code.
int reportingErrors(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& error) {
    errorLine() << "coopdyn: " << error.what() << "\n";
    return kExitInputError;
  } catch (const InfeasibleError& error) {
    errorLine() << "coopdyn: infeasible: " << error.what() << "\n";
    return kExitInfeasible;
  } catch (const NumericalError& error) {
    errorLine() << "coopdyn: " << error.what() << "\n";
    return kExitNumericalError;
  } catch (const ContractError& error) {
    // A demand of the library a user's input reached past the loader's checks: its message, not
    // where in the sources it was made.
    errorLine() << "coopdyn: " << error.message() << "\n";
    return kExitInputError;
  } catch (const std::exception& error) {
    errorLine() << "coopdyn: internal error (please report it with the input that caused it): " << error.what() << "\n";
    return kExitInternalError;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopdyn: several robots handling one object together — model, load sharing, simulation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("coopdyn ") + COOPDYN_VERSION_STRING);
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
  run_cmd->add_option("--report", run_options.report, "Also write the run's HTML report (plots and a 3D view) to this file");

  RunOptions demo_options;
  auto* demo_cmd = app.add_subcommand("demo", "Run the built-in scenario: two PUMA 560 holding a box");
  demo_cmd->add_option("--out", demo_options.out, "Folder for the CSV time series (default: none)");
  demo_cmd->add_flag("--json", demo_options.json, "Print a machine-readable summary on standard output");
  demo_cmd->add_option("--report", demo_options.report, "Also write the run's HTML report to this file");
  bool print_scenario = false;
  demo_cmd->add_flag("--print-scenario", print_scenario, "Print the built-in scenario's YAML and exit");

  std::string report_folder, report_file;
  auto* report_cmd = app.add_subcommand("report", "Write the HTML report of a finished run from its --out folder");
  report_cmd->add_option("folder", report_folder, "The run's output folder (coopdyn run FILE --out FOLDER)")->required();
  report_cmd->add_option("--output,-o", report_file, "The report's file (default: FOLDER/report.html)");

  std::string robot;
  std::vector<double> q_deg;
  auto* info_cmd = app.add_subcommand("info", "Describe a robot (built-in name or URDF file) and its dynamics at a state");
  info_cmd->add_option("robot", robot, "Built-in robot (puma560, puma262, planar3r, scara) or URDF file")->required();
  info_cmd->add_option("--q-deg", q_deg, "Joint values: degrees for revolute joints, metres for prismatic ones (default: zero)")->delimiter(',');

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line and exit 1 for every usage error (CLI11's own codes are 100 and up).
    const std::string first = argc > 1 ? argv[1] : "";
    const bool unknown_command = argc > 1 && !first.empty() && first[0] != '-' && app.get_subcommands().empty();
    if (unknown_command) {
      std::cerr << "coopdyn: unknown command '" << first << "'; commands: check, run, report, demo, info (coopdyn --help)\n";
    } else {
      std::cerr << "coopdyn: " << e.what() << " (coopdyn --help)\n";
    }
    return kExitInputError;
  }
  return reportingErrors([&] {
    if (*check_cmd) return check(file, json);
    if (*run_cmd) return run(run_options);
    if (*report_cmd) return reportOnFolder(report_folder, report_file);
    if (*demo_cmd && print_scenario) {
      std::cout << io::demoScenarioText();
      return 0;
    }
    if (*demo_cmd) return runScenarioFile(io::loadScenarioFileFromString(io::demoScenarioText(), "<built-in demo>", "."), demo_options);
    return info(robot, q_deg);
  });
}
