// A linked-mobile-robot lift as a user writes it (docs/scenario.md, "mobile_lift"): the robots
// rear to front, the links between neighbours, and the sweeps to run; its results as JSON and CSV.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coopdyn/mobility/linked_robots.hpp"

namespace coopdyn::io {

struct SweepSpec {
  bool enabled = false;
  double from = 0, to = 1;
  int steps = 101;
};

struct MobileLiftScenario {
  std::string name;
  std::string description;
  std::string source;
  LinkedRobotChain chain;
  std::vector<std::optional<double>> friction_available;  ///< per robot, μ of its ground (optional)
  SweepSpec acceleration_sweep;  ///< a/g values: dynamic lift (Fig. 5)
  /// One dynamic lift: at this a/g, or at the acceleration giving this traction ratio
  /// |F_x,front| / |F_x,rear| (two robots).
  std::optional<double> dynamic_acceleration_over_g, dynamic_traction_ratio;
  SweepSpec share_sweep;         ///< the rear full-contact robot's traction share (Figs. 7, 8)
};

/// True when the YAML file describes a mobile lift (a top-level `mobile_lift`).
bool isMobileLiftFile(const std::string& path);
/// Throws InputError naming file, line and field.
MobileLiftScenario loadMobileLiftScenario(const std::string& path);

/// The static lift, the one-share analyses when the chain has them, the optimiser and the sweeps.
struct MobileLiftResult {
  Eigen::VectorXd forces;                     ///< the lift's contact forces (unique, or the optimum)
  std::vector<RobotContactDemand> demands;    ///< per robot, at `forces`
  int redundancy = 0;                         ///< free parameters of the force family
  FrictionOptimum optimum;
  std::optional<double> equal_friction_share, equal_friction_mu;
  std::vector<std::pair<int, double>> tipping_limits;  ///< (robot, share)
  std::vector<ShareSample> share_sweep;
  std::vector<std::pair<double, Eigen::VectorXd>> acceleration_sweep;  ///< (a/g, forces)
  Eigen::MatrixXd null_force_directions;  ///< K × redundancy (eq. 17), each scaled to a unit
                                          ///< virtual-link tension between the first two standing robots
  std::optional<double> dynamic_acceleration;          ///< m/s², the dynamic lift asked for
  std::vector<RobotContactDemand> dynamic_demands;     ///< per robot, at that acceleration
};
MobileLiftResult runMobileLift(const MobileLiftScenario& scenario);

std::string mobileLiftSummaryJson(const MobileLiftScenario& scenario, const MobileLiftResult& result,
                                  const std::vector<std::string>& files);
std::vector<std::pair<std::string, std::string>> mobileLiftCsv(const MobileLiftScenario& scenario,
                                                               const MobileLiftResult& result);

}  // namespace coopdyn::io
