#include "ratio_reporter.hpp"

#include <iomanip>
#include <iostream>

namespace coopdyn::bench {

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& run : runs) {
    if (run.error_occurred || run.aggregate_name == "stddev" || run.aggregate_name == "cv") continue;
    if (!run.aggregate_name.empty() && run.aggregate_name != "median") continue;
    const std::string name = run.run_name.str();
    const auto slash = name.find('/');
    if (slash == std::string::npos) continue;
    const double ns = run.GetAdjustedRealTime() * (run.time_unit == benchmark::kMicrosecond ? 1e3 : 1.0);
    ns_by_operation_[name.substr(slash + 1)][name.substr(0, slash)] = ns;
  }
}

int RatioReporter::PrintRatios(std::ostream& out) const {
  int pairs = 0;
  out << "\nratio = peer time / coopdyn time (same run; > 1 means coopdyn is faster)\n";
  for (const auto& [operation, libraries] : ns_by_operation_) {
    const auto ours = libraries.find("coopdyn");
    if (ours == libraries.end()) continue;
    for (const auto& [library, ns] : libraries) {
      if (library == "coopdyn") continue;
      out << std::left << std::setw(44) << operation << " " << std::setw(18) << library << std::right << std::fixed
          << std::setprecision(1) << std::setw(10) << ns << " ns  coopdyn " << std::setw(9) << ours->second
          << " ns  ratio " << std::setprecision(2) << ns / ours->second << "x\n";
      ++pairs;
    }
  }
  return pairs;
}

int runWithRatios(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios(std::cout);
  benchmark::Shutdown();
  return 0;
}

}  // namespace coopdyn::bench
