// A console reporter that, after the run, prints for every operation measured both by
// coopdyn and by a peer library the ratio peer time / coopdyn time (higher: coopdyn faster).
#pragma once

#include <map>
#include <string>

#include <benchmark/benchmark.h>

namespace coopdyn::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  /// Prints the table of ratios; returns the number of pairs.
  int PrintRatios(std::ostream& out) const;
  /// For operations measured at several sizes ("name/N"), prints per library the growth
  /// T(N_max) / T(N_min) and the least-squares slope of time against N, coopdyn's also as a
  /// fraction of each peer's time at N_min (a figure the machine's speed cancels from).
  void PrintGrowth(std::ostream& out) const;

 private:
  std::map<std::string, std::map<std::string, double>> ns_by_operation_;  // operation → library → ns
};

/// Runs the registered benchmarks with a RatioReporter and prints the ratios.
int runWithRatios(int argc, char** argv);

}  // namespace coopdyn::bench
