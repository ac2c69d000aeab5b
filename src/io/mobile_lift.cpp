#include "coopdyn/io/mobile_lift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "scenario_builders.hpp"
#include "table_builder.hpp"
#include "yaml_reader.hpp"

namespace coopdyn::io {

namespace {

SweepRange parseSweep(const YamlNode& node, double from, double to) {
  node.allowKeys({"from", "to", "steps"});
  SweepRange sweep;
  sweep.from = node.has("from") ? node["from"].asDouble() : from;
  sweep.to = node.has("to") ? node["to"].asDouble() : to;
  if (node.has("steps")) {
    sweep.steps = node["steps"].asInt();
    if (sweep.steps < 2) node["steps"].fail("a sweep needs at least 2 steps");
    if (sweep.steps > 100000) node["steps"].fail("a sweep of more than 100000 steps (each is a full analysis)");
  }
  if (!(sweep.to > sweep.from)) node.fail("expected from < to");
  return sweep;
}

Eigen::Vector2d point(const YamlNode& node) {
  const Eigen::VectorXd p = node.asVector(2);
  node.asAtMost(p.cwiseAbs().maxCoeff(), 1e3, "m");
  return {p[0], p[1]};
}

}  // namespace

MobileLiftScenario detail::buildMobileLiftScenario(const YamlNode& root, const std::string& path) {
  root.allowKeys({"name", "description", "mobile_lift"});
  const YamlNode lift = root["mobile_lift"];
  lift.allowKeys({"gravity", "robots", "links", "acceleration_sweep", "share_sweep", "dynamic_lift"});
  const double gravity = lift.has("gravity") ? lift["gravity"].asAtMost(lift["gravity"].asPositive(), 1e3, "m/s²") : 9.81;
  std::vector<MobileRobotBody> robots;
  std::vector<std::optional<double>> friction;
  for (const YamlNode& r : lift["robots"].items()) {
    r.allowKeys({"name", "mass", "half_length", "half_height", "ground", "friction"});
    MobileRobotBody body;
    body.name = r["name"].asName();
    body.mass = r["mass"].asPositive();
    r["mass"].asAtMost(body.mass, 1e6, "kg");  // as an object's: beyond it lie unit slips
    body.half_length = r["half_length"].asAtMost(r["half_length"].asPositive(), 1e3, "m");
    body.half_height = r["half_height"].asAtMost(r["half_height"].asPositive(), 1e3, "m");
    if (r.has("ground")) {
      try {
        body.contact = groundContactFromName(r["ground"].asString());
      } catch (const InputError& error) {
        r["ground"].fail(error.message());
      }
    }
    friction.push_back(r.has("friction") ? std::optional<double>(r["friction"].asPositive()) : std::nullopt);
    robots.push_back(body);
  }
  std::vector<RobotLink> links;
  const YamlNode links_node = lift["links"];
  for (const YamlNode& l : links_node.items()) {
    l.allowKeys({"rear_hinge", "front_hinge", "length"});
    links.push_back({point(l["rear_hinge"]), point(l["front_hinge"]), l["length"].asAtMost(l["length"].asPositive(), 1e3, "m")});
  }
  MobileLiftScenario scenario{root.has("name") ? root["name"].asName() : "mobile-lift",
                              root.has("description") ? root["description"].asString() : "",
                              path,
                              MobileLiftTask{[&] {
                                               try {
                                                 return LinkedRobotChain(robots, links, gravity);
                                               } catch (const InputError& error) {
                                                 links_node.fail(error.message());
                                               }
                                             }(),
                                             friction,
                                             std::nullopt,
                                             std::nullopt,
                                             std::nullopt,
                                             std::nullopt}};
  MobileLiftTask& task = scenario.task;
  if (lift.has("acceleration_sweep")) task.acceleration_sweep = parseSweep(lift["acceleration_sweep"], 0, 0.3);
  if (lift.has("share_sweep")) task.share_sweep = parseSweep(lift["share_sweep"], 0, 1);
  if (lift.has("dynamic_lift")) {
    const YamlNode dynamic = lift["dynamic_lift"];
    dynamic.allowKeys({"acceleration_over_g", "traction_ratio"});
    if (dynamic.has("acceleration_over_g") == dynamic.has("traction_ratio")) {
      dynamic.fail("give either acceleration_over_g or traction_ratio");
    }
    if (dynamic.has("acceleration_over_g")) task.dynamic_acceleration_over_g = dynamic["acceleration_over_g"].asDouble();
    if (dynamic.has("traction_ratio")) {
      if (task.chain.numRobots() != 2) dynamic["traction_ratio"].fail("a traction ratio is defined for two robots");
      task.dynamic_traction_ratio = dynamic["traction_ratio"].asPositive();
    }
  }
  return scenario;
}


MobileLiftScenario loadMobileLiftScenario(const std::string& path) {
  return detail::buildMobileLiftScenario(YamlNode::loadFile(path), path);
}

MobileLiftScenario loadMobileLiftScenarioFromString(const std::string& text, const std::string& source_name) {
  return detail::buildMobileLiftScenario(YamlNode::loadString(text, source_name), source_name);
}

namespace {

nlohmann::json orNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// Where a dynamic lift stops keeping every robot on the ground: the robot that leaves it (null
// when the chain is redundant and no single robot is to blame) and the acceleration.
nlohmann::json liftOffJson(const LinkedRobotChain& chain, const LiftOff& lift_off) {
  return {{"robot", lift_off.robot >= 0 ? nlohmann::json(chain.robot(lift_off.robot).name) : nlohmann::json(nullptr)},
          {"acceleration_m_per_s2", lift_off.acceleration},
          {"acceleration_over_g", lift_off.acceleration / chain.gravity()}};
}

}  // namespace

MobileLiftResult runMobileLiftScenario(const MobileLiftScenario& scenario, const ProgressCallback& progress) {
  try {
    return runMobileLift(scenario.task, progress);
  } catch (const InputError& error) {
    throw InputError(InputLocation(scenario.source), error.message());
  }
}

std::string mobileLiftSummaryJson(const MobileLiftScenario& scenario, const MobileLiftResult& result,
                                  const std::vector<std::string>& files) {
  const LinkedRobotChain& chain = scenario.task.chain;
  nlohmann::json names = nlohmann::json::array(), traction = nlohmann::json::array(), normal = nlohmann::json::array(),
                 mu = nlohmann::json::array(), tp = nlohmann::json::array(), holds = nlohmann::json::array(),
                 share = nlohmann::json::array(), friction_available = nlohmann::json::array();
  const Eigen::VectorXd& shares = result.traction_shares;
  for (int i = 0, full = 0; i < chain.numRobots(); ++i) {
    const RobotContactDemand& d = result.demands[static_cast<std::size_t>(i)];
    names.push_back(chain.robot(i).name);
    traction.push_back(std::abs(d.traction));
    normal.push_back(d.normal);
    mu.push_back(orNull(d.friction_required));
    tp.push_back(d.tipping_fraction ? orNull(*d.tipping_fraction) : nlohmann::json(nullptr));
    const auto& available = scenario.task.friction_available[static_cast<std::size_t>(i)];
    friction_available.push_back(available ? nlohmann::json(*available) : nlohmann::json(nullptr));
    holds.push_back(d.tipping_holds() && (!available || d.friction_required <= *available));
    share.push_back(chain.robot(i).contact == GroundContact::kFull ? nlohmann::json(shares[full++])
                                                                    : nlohmann::json(nullptr));
  }
  nlohmann::json summary = {{"scenario", scenario.name},
                            {"analysis", "mobile_lift"},
                            {"robots", names},
                            {"redundancy", result.redundancy},
                            {"traction_force_N", traction},
                            {"normal_force_N", normal},
                            {"friction_required", mu},
                            {"friction_available", friction_available},
                            {"tipping_fraction", tp},
                            {"traction_share", share},
                            {"combined_cone_holds", holds}};
  for (int k = 0; k + 1 < chain.numRobots(); ++k) summary["link_slope"].push_back(chain.linkSlope(k));
  if (result.optimum.feasible) {
    summary["best_friction"] = result.optimum.max_friction;
    if (result.redundancy > 0) {
      summary["best_share"] = shares[0];  // `forces` is the optimum when the family has a free share
      summary["best_shares"] = std::vector<double>(shares.data(), shares.data() + shares.size());
    }
  }
  if (result.equal_friction_share) {
    summary["equal_friction_share"] = *result.equal_friction_share;
    summary["equal_friction_mu"] = *result.equal_friction_mu;
    nlohmann::json limits = nlohmann::json::array();
    double nearest = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [robot, s] : result.tipping_limits) {
      limits.push_back({{"robot", chain.robot(robot).name}, {"share", s}});
      if (std::isnan(nearest) || std::abs(s - *result.equal_friction_share) < std::abs(nearest - *result.equal_friction_share)) {
        nearest = s;
      }
    }
    summary["tipping_limits"] = limits;
    summary["tipping_limit_share"] = orNull(nearest);
  }
  if (result.null_force_directions.cols() > 0) {
    nlohmann::json directions = nlohmann::json::array();
    for (Eigen::Index k = 0; k < result.null_force_directions.cols(); ++k) {
      nlohmann::json per_robot = nlohmann::json::array();
      for (int i = 0; i < chain.numRobots(); ++i) {
        const auto part = result.null_force_directions.col(k).segment(chain.contactOffset(i), chain.contactDimension(i));
        per_robot.push_back(std::vector<double>(part.data(), part.data() + part.size()));
      }
      directions.push_back(per_robot);
    }
    summary["null_force_directions"] = directions;
  }
  if (result.dynamic_lift) {
    const DynamicLift& lift = *result.dynamic_lift;
    nlohmann::json dyn_mu = nlohmann::json::array(), dyn_tp = nlohmann::json::array(), dyn_traction = nlohmann::json::array(),
                   dyn_normal = nlohmann::json::array();
    for (const RobotContactDemand& d : lift.demands) {
      dyn_traction.push_back(std::abs(d.traction));
      dyn_normal.push_back(d.normal);
      dyn_mu.push_back(lift.on_ground ? orNull(d.friction_required) : nlohmann::json(nullptr));
      dyn_tp.push_back(lift.on_ground && d.tipping_fraction ? orNull(*d.tipping_fraction) : nlohmann::json(nullptr));
    }
    summary["dynamic_lift"] = {{"acceleration_m_per_s2", lift.acceleration},
                               {"acceleration_over_g", lift.acceleration / chain.gravity()},
                               {"on_ground", lift.on_ground},
                               {"traction_force_N", dyn_traction},
                               {"normal_force_N", dyn_normal},
                               {"friction_required", dyn_mu},
                               {"tipping_fraction", dyn_tp},
                               {"lift_off", nullptr}};
    if (result.dynamic_lift_off) {
      summary["dynamic_lift"]["lift_off"] = liftOffJson(chain, *result.dynamic_lift_off);
      summary["dynamic_lift"]["infeasibility"] = lift.infeasibility;
    }
  }
  if (!result.acceleration_sweep.empty()) {
    const auto on_ground = std::count_if(result.acceleration_sweep.begin(), result.acceleration_sweep.end(),
                                         [](const AccelerationSample& a) { return a.lift.on_ground; });
    summary["acceleration_sweep"] = {
        {"samples", result.acceleration_sweep.size()},
        {"samples_on_ground", on_ground},
        {"lift_off", result.sweep_lift_off ? liftOffJson(chain, *result.sweep_lift_off) : nlohmann::json(nullptr)}};
  }
  summary["files"] = files;
  return summary.dump(2);
}

std::vector<ResultTable> mobileLiftTables(const MobileLiftScenario& scenario, const MobileLiftResult& result) {
  const LinkedRobotChain& chain = scenario.task.chain;
  std::vector<ResultTable> tables;
  auto robotColumns = [&](detail::TableBuilder& table) {
    for (int i = 0; i < chain.numRobots(); ++i) {
      const std::string p = chain.robot(i).name + ".";
      for (const char* c : {"traction_N", "normal_N", "friction_required"}) table.column(p + c);
      if (chain.contactDimension(i) == 3) {
        table.column(p + "moment_Nm");
        table.column(p + "tipping_fraction");
      }
    }
  };
  // A robot that would leave the ground (normal force ≤ 0, only in a sweep sample past lift-off,
  // on_ground 0) needs no friction and has no tipping fraction: 0 in their columns.
  auto robotValues = [&](detail::TableBuilder& table, const std::vector<RobotContactDemand>& demands) {
    for (int i = 0; i < chain.numRobots(); ++i) {
      const RobotContactDemand& d = demands[static_cast<std::size_t>(i)];
      table.value(d.traction);
      table.value(d.normal);
      table.value(d.normal_positive() ? d.friction_required : 0.0);
      if (d.tipping_fraction) {
        table.value(d.moment);
        table.value(d.normal_positive() ? *d.tipping_fraction : 0.0);
      }
    }
  };
  if (!result.share_sweep.empty()) {
    detail::TableBuilder table("share_sweep.csv");
    table.column("share");
    robotColumns(table);
    for (const ShareSample& s : result.share_sweep) {
      table.beginRow();
      table.value(s.share);
      robotValues(table, s.demands);
      table.endRow();
    }
    tables.push_back(std::move(table).table());
  }
  if (!result.acceleration_sweep.empty()) {
    detail::TableBuilder table("acceleration_sweep.csv");
    table.column("a_over_g");
    table.column("on_ground");
    if (chain.numRobots() == 2) table.column("traction_ratio");
    robotColumns(table);
    for (const AccelerationSample& sample : result.acceleration_sweep) {
      const std::vector<RobotContactDemand>& demands = sample.lift.demands;
      table.beginRow();
      table.value(sample.acceleration_over_g);
      table.value(sample.lift.on_ground ? 1.0 : 0.0);
      if (chain.numRobots() == 2) table.value(std::abs(demands[1].traction) / std::abs(demands[0].traction));
      robotValues(table, demands);
      table.endRow();
    }
    tables.push_back(std::move(table).table());
  }
  return tables;
}

}  // namespace coopdyn::io
