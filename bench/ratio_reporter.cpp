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

namespace {

// Least-squares slope of y against x.
double slope(const std::map<int, double>& y_by_x) {
  double mean_x = 0, mean_y = 0;
  for (const auto& [x, y] : y_by_x) {
    mean_x += x;
    mean_y += y;
  }
  mean_x /= static_cast<double>(y_by_x.size());
  mean_y /= static_cast<double>(y_by_x.size());
  double sxy = 0, sxx = 0;
  for (const auto& [x, y] : y_by_x) {
    sxy += (x - mean_x) * (y - mean_y);
    sxx += (x - mean_x) * (x - mean_x);
  }
  return sxy / sxx;
}

}  // namespace

void RatioReporter::PrintGrowth(std::ostream& out) const {
  // operation → library → size → ns
  std::map<std::string, std::map<std::string, std::map<int, double>>> sized;
  for (const auto& [operation, libraries] : ns_by_operation_) {
    const auto slash = operation.rfind('/');
    if (slash == std::string::npos) continue;
    const std::string size = operation.substr(slash + 1);
    if (size.empty() || size.find_first_not_of("0123456789") != std::string::npos) continue;
    for (const auto& [library, ns] : libraries) sized[operation.substr(0, slash)][library][std::stoi(size)] = ns;
  }
  if (sized.empty()) return;
  out << "\ngrowth with the size N (same run): T(N_max) / T(N_min), and the least-squares slope of the time\n"
         "against N, coopdyn's also as a fraction of each peer's time at N_min\n";
  for (const auto& [operation, libraries] : sized) {
    for (const auto& [library, times] : libraries) {
      if (times.size() < 2) continue;
      const double per_unit = slope(times);
      out << std::left << std::setw(36) << operation << " " << std::setw(18) << library << std::right << std::fixed
          << " T(" << times.rbegin()->first << ")/T(" << times.begin()->first << ") " << std::setprecision(2)
          << std::setw(6) << times.rbegin()->second / times.begin()->second << "  slope " << std::setprecision(1)
          << std::setw(9) << per_unit << " ns per unit";
      for (const auto& [peer, peer_times] : libraries) {
        if (library != "coopdyn" || peer == library || peer_times.empty()) continue;
        out << "  = " << std::setprecision(3) << per_unit / peer_times.begin()->second << " x " << peer << " at "
            << peer_times.begin()->first;
      }
      out << "\n";
    }
  }
}

int runWithRatios(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios(std::cout);
  reporter.PrintGrowth(std::cout);
  benchmark::Shutdown();
  return 0;
}

}  // namespace coopdyn::bench
