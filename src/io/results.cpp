#include "coopdyn/io/results.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "coopdyn/common/error.hpp"
#include "summary_parts.hpp"
#include "table_builder.hpp"

namespace coopdyn::io {

namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(const fs::path& directory) : directory_(directory) {
  std::error_code error;
  if (!fs::exists(directory_)) {
    fs::create_directories(directory_, error);
    if (error) throw InputError(InputLocation(directory_.string()), "cannot create the output folder: " + error.message());
    created_directory_ = true;
  } else if (!fs::is_directory(directory_)) {
    throw InputError(InputLocation(directory_.string()), "the output path exists and is not a folder");
  }
  staging_ = directory_ / (".coopdyn-staging-" + std::to_string(::getpid()));
  fs::create_directories(staging_, error);
  if (error) throw InputError(InputLocation(directory_.string()), "cannot write into the output folder: " + error.message());
}

OutputDirectory::~OutputDirectory() {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  if (!committed_ && created_directory_) fs::remove(directory_, ignored);  // only if still empty
}

void OutputDirectory::write(const std::string& file_name, const std::string& content) {
  const fs::path path = staging_ / file_name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  out.close();
  if (!out) throw InputError(InputLocation(path.string()), "cannot write the file");
  files_.push_back(file_name);
}

// The folder's manifest names the files the last run wrote there: a new run removes those it does
// not write again, so that no file of an earlier run (another analysis) is left among the new ones.
// It removes one only while it is still the file that run wrote (its size and last-write time as
// the manifest has them): a file of one's own, or one edited since, is never touched, whatever a
// hand-edited manifest says.
std::vector<fs::path> OutputDirectory::commit() {
  for (const ManifestEntry& previous : readManifest(directory_)) {
    if (std::find(files_.begin(), files_.end(), previous.name) == files_.end() && previous.unchanged(directory_)) {
      std::error_code ignored;
      fs::remove(directory_ / previous.name, ignored);
    }
  }
  std::vector<fs::path> written;
  std::ofstream listing(directory_ / ".coopdyn-files", std::ios::trunc);
  for (const auto& name : files_) {
    fs::rename(staging_ / name, directory_ / name);
    written.push_back(directory_ / name);
    const ManifestEntry entry = ManifestEntry::of(directory_, name);
    listing << entry.name;
    if (entry.recorded) listing << '\t' << entry.size << '\t' << entry.written;  // else never removed by a rerun
    listing << '\n';
  }
  committed_ = true;
  return written;
}

namespace {

using detail::TableBuilder;

const char* kAxes[] = {"x", "y", "z"};

}  // namespace

std::vector<ResultTable> simulationTables(const Scenario& scenario, const SimulationResult& result) {
  const CooperativeModel& model = scenario.model();
  TableBuilder joints("joints.csv"), object("object.csv"), wrenches("contact_wrenches.csv"), internal("internal_forces.csv"),
      energy("energy.csv");
  for (TableBuilder* t : {&joints, &object, &wrenches, &internal, &energy}) t->column("time_s");
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    for (int j = 0; j < robot.model.nv(); ++j) {
      const bool prismatic = robot.model.joint(j).type == JointType::kPrismatic;
      const std::string p = robot.name + ".j" + std::to_string(j);
      joints.column(p + ".q_" + (prismatic ? "m" : "rad"));
      joints.column(p + ".qd_" + (prismatic ? "m_per_s" : "rad_per_s"));
      joints.column(p + ".tau_" + (prismatic ? "N" : "Nm"));
    }
    for (const char* a : kAxes) wrenches.column(robot.name + ".f" + a + "_N");
    for (const char* a : kAxes) wrenches.column(robot.name + ".n" + a + "_Nm");
    for (const char* a : kAxes) internal.column(robot.name + ".squeeze_f" + a + "_N");
  }
  for (const char* a : kAxes) object.column(std::string("p") + a + "_m");
  for (const char* c : {"qw", "qx", "qy", "qz"}) object.column(c);
  for (const char* a : kAxes) object.column(std::string("v") + a + "_m_per_s");
  for (const char* a : kAxes) object.column(std::string("w") + a + "_rad_per_s");
  for (int i = 0; i < model.numRobots(); ++i) {
    for (int j = i + 1; j < model.numRobots(); ++j) {
      const std::string pair = model.robot(i).name + "-" + model.robot(j).name;
      internal.column(pair + ".tension_N");
      internal.column(pair + ".twist_Nm");
    }
  }
  for (const char* c : {"kinetic_J", "potential_J", "work_J", "closure_position_m", "closure_angle_rad"}) energy.column(c);

  for (const SimulationSample& s : result.samples) {
    for (TableBuilder* t : {&joints, &object, &wrenches, &internal, &energy}) {
      t->beginRow();
      t->value(s.time);
    }
    for (int j = 0; j < model.nv(); ++j) {
      joints.value(s.state.q[j]);
      joints.value(s.state.v[j]);
      joints.value(s.tau[j]);
    }
    joints.endRow();
    const Eigen::Vector3d p_WC = s.state.X_WO.transformPoint(model.object().com_O);
    const Eigen::Quaterniond quaternion(s.state.X_WO.rotation());
    for (int a = 0; a < 3; ++a) object.value(p_WC[a]);
    for (double c : {quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z()}) object.value(c);
    for (int a = 0; a < 3; ++a) object.value(s.state.V_WC.linear()[a]);
    for (int a = 0; a < 3; ++a) object.value(s.state.V_WC.angular()[a]);
    object.endRow();
    for (int i = 0; i < model.numRobots(); ++i) {
      const Force& w = s.contact_wrench[static_cast<std::size_t>(i)];
      for (int a = 0; a < 3; ++a) wrenches.value(w.linear()[a]);
      for (int a = 0; a < 3; ++a) wrenches.value(w.angular()[a]);
      for (int a = 0; a < 3; ++a) internal.value(s.internal.internal_force[static_cast<std::size_t>(i)][a]);
    }
    wrenches.endRow();
    for (const auto& pair : s.internal.pairs) {
      internal.value(pair.tension);
      internal.value(pair.twist);
    }
    internal.endRow();
    for (double x : {s.energy.kinetic, s.energy.potential, s.work, s.closure_position, s.closure_angle}) energy.value(x);
    energy.endRow();
  }
  return {std::move(joints).table(), std::move(object).table(), std::move(wrenches).table(),
          std::move(internal).table(), std::move(energy).table()};
}

namespace {

nlohmann::json robotsJson(const Scenario& scenario) {
  nlohmann::json robots = nlohmann::json::array();
  const CooperativeModel& model = scenario.model();
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    robots.push_back({{"name", robot.name},
                      {"source", scenario.robot_sources[static_cast<std::size_t>(i)]},
                      {"joints", robot.model.nv()},
                      {"actuated", robot.model.numActuated()},
                      {"contact", contactTypeName(model.grasp(i).contact)}});
  }
  return robots;
}

// Per robot: the least σ_min/σ_max of its contact Jacobian along the run, when, and its joints then.
nlohmann::json nearestSingularityJson(const Scenario& scenario, const SimulationResult& result) {
  nlohmann::json nearest = nlohmann::json::array();
  for (std::size_t i = 0; i < result.nearest_singularity.size(); ++i) {
    const NearestSingularity& n = result.nearest_singularity[i];
    nearest.push_back({{"robot", scenario.model().robot(static_cast<int>(i)).name},
                       {"ratio", n.ratio},
                       {"time_s", n.time},
                       {"q", std::vector<double>(n.q.data(), n.q.data() + n.q.size())}});
  }
  return nearest;
}

}  // namespace

std::string simulationSummaryJson(const Scenario& scenario, const SimulationRun& run,
                                  const std::vector<std::string>& files) {
  const SimulationResult& result = run.result;
  const ClosedChainMobility& mobility = run.mobility;
  const SimulationSample& last = result.samples.back();
  nlohmann::json contact = nlohmann::json::array();
  for (int i = 0; i < scenario.model().numRobots(); ++i) {
    const Force& w = last.contact_wrench[static_cast<std::size_t>(i)];
    contact.push_back({{"robot", scenario.model().robot(i).name},
                       {"force_N", {w.linear().x(), w.linear().y(), w.linear().z()}},
                       {"moment_Nm", {w.angular().x(), w.angular().y(), w.angular().z()}}});
  }
  nlohmann::json tensions = nlohmann::json::array();
  for (const auto& pair : last.internal.pairs) {
    tensions.push_back({{"pair", {scenario.model().robot(pair.first).name, scenario.model().robot(pair.second).name}},
                        {"tension_N", pair.tension},
                        {"twist_Nm", pair.twist}});
  }
  nlohmann::json summary = {
      {"scenario", scenario.name},
      {"analysis", "simulation"},
      {"robots", robotsJson(scenario)},
      {"dof_total", scenario.model().nv()},
      {"dof_actuated", scenario.model().numActuated()},
      {"mobility", mobility.mobility},
      {"grasp_rank", mobility.grasp_rank},
      {"internal_force_dimension", mobility.internal_force_dimension},
      {"duration_s", last.time},
      {"samples", result.samples.size()},
      {"max_closure_error_m", result.maxClosurePosition()},
      {"max_closure_error_rad", result.maxClosureAngle()},
      {"max_internal_force_N", result.maxInternalForce()},
      {"energy_drift_relative", result.energyDriftRelative()},
      {"saturated_fraction", result.saturatedFraction()},
      {"status", result.failed() ? "failed" : "completed"},
      {"failed_at_s", result.failed() ? nlohmann::json(result.failure_time) : nlohmann::json(nullptr)},
      {"error", result.failed() ? nlohmann::json(result.failure) : nlohmann::json(nullptr)},
      {"nearest_singularity", nearestSingularityJson(scenario, result)},
      {"final_contact_wrenches", contact},
      {"final_internal_forces", tensions},
      {"files", files}};
  detail::writeJointLimitMargins(summary, scenario.model(), result.joint_limit_margin);
  // The watched point contacts and soft fingers (task.limits.friction_cone): the largest
  // |f_t| / (μ f_n) along the run, and when it first left the cone or pulled (null: never).
  const auto time = [](double t) { return t >= 0 ? nlohmann::json(t) : nlohmann::json(nullptr); };
  for (const FrictionConeRecord& cone : result.friction_cones) {
    summary["friction_cones"].push_back({{"robot", scenario.model().robot(cone.robot).name},
                                         {"friction", cone.friction},
                                         {"max_friction_ratio", cone.max_ratio},
                                         {"max_friction_ratio_at_s", cone.max_ratio_time},
                                         {"past_cone_at_s", time(cone.first_past)},
                                         {"pulled_at_s", time(cone.first_pull)}});
  }
  return summary.dump(2);
}

std::string checkSummaryJson(const Scenario& scenario, const TaskCheck& check) {
  const ClosedChainMobility& mobility = check.mobility;
  const std::vector<TaskIssue>& issues = check.issues;
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& issue : issues) {
    problems.push_back({{"time_s", issue.time}, {"robot", issue.robot}, {"message", issue.message}});
  }
  const nlohmann::json summary = {{"scenario", scenario.name},
                                  {"robots", robotsJson(scenario)},
                                  {"dof_total", scenario.model().nv()},
                                  {"dof_actuated", scenario.model().numActuated()},
                                  {"mobility", mobility.mobility},
                                  {"grasp_rank", mobility.grasp_rank},
                                  {"object_dof", scenario.model().objectDof()},
                                  {"internal_force_dimension", mobility.internal_force_dimension},
                                  {"issues", problems},
                                  {"ok", issues.empty()}};
  return summary.dump(2);
}

}  // namespace coopdyn::io
