#include "coopdyn/io/control_results.hpp"

#include <nlohmann/json.hpp>

#include "coopdyn/control/passive_joint_controller.hpp"
#include "coopdyn/io/results.hpp"
#include "table_builder.hpp"

namespace coopdyn::io {

namespace {

using detail::TableBuilder;

const char* kAxes[] = {"x", "y", "z"};

void addPoseColumns(TableBuilder& table, const std::string& prefix) {
  for (const char* a : kAxes) table.column(prefix + "_p" + a + "_m");
  for (const char* c : {"qw", "qx", "qy", "qz"}) table.column(prefix + "_" + c);
}

void addPose(TableBuilder& table, const Transform& X_WO, const Eigen::Vector3d& com_O) {
  const Eigen::Vector3d p = X_WO.transformPoint(com_O);
  const Eigen::Quaterniond quaternion(X_WO.rotation());
  for (int a = 0; a < 3; ++a) table.value(p[a]);
  for (double c : {quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z()}) table.value(c);
}

}  // namespace

std::vector<ResultTable> controlTables(const Scenario& scenario, const ControlRun& run) {
  const CooperativeModel& model = scenario.model();
  std::vector<ResultTable> tables = simulationTables(scenario, run.loop.plant);

  TableBuilder object("control_object.csv"), joints("control_joints.csv");
  object.column("time_s");
  joints.column("time_s");
  addPoseColumns(object, "reference");
  addPoseColumns(object, "measured");
  addPoseColumns(object, "true");
  object.column("position_error_m");
  object.column("orientation_error_rad");
  for (int i = 0; i < model.numRobots(); ++i) {
    for (const char* a : kAxes) object.column(model.robot(i).name + ".internal_force_reference_f" + a + "_N");
    for (const char* a : kAxes) object.column(model.robot(i).name + ".internal_force_f" + a + "_N");
  }
  object.column("internal_force_error_N");
  // The squeeze at C (Tinós & Terra's h_os): each arm's component, true and reference.
  const int md = model.numRobots() * model.objectDof();
  for (int c = 0; c < md; ++c) {
    std::string symbol = squeezeComponentSymbol(model, c);
    symbol.erase(1, 1);
    const std::string unit = symbol[0] == 'f' ? "_N" : "_Nm";
    const std::string& robot = model.robot(c / model.objectDof()).name;
    object.column(robot + ".squeeze_" + symbol + unit);
    object.column(robot + ".squeeze_reference_" + symbol + unit);
  }
  object.column("squeeze_error");
  for (int i = 0; i < model.numRobots(); ++i) {
    for (int j = 0; j < model.robot(i).model.nv(); ++j) {
      const std::string p = model.robot(i).name + ".j" + std::to_string(j);
      joints.column(p + ".q_measured");
      joints.column(p + ".qd_measured");
      joints.column(p + ".tau_commanded");
      joints.column(p + ".tau_applied");
    }
  }
  const Eigen::Vector3d& com = model.object().com_O;
  // The estimated pose: the controller's view, through its pose-reference robot.
  CooperativeData data(model);
  CooperativeState estimate = run.loop.plant.samples.front().state;
  const int pose_robot = poseReferenceRobot(model);
  for (std::size_t k = 0; k < run.loop.plant.samples.size(); ++k) {
    const SimulationSample& s = run.loop.plant.samples[k];
    const ControlSample& c = run.samples[k];
    const Measurement& reading = run.loop.measurements[k];
    estimateState(model, data, pose_robot, reading, estimate);
    object.beginRow();
    object.value(s.time);
    addPose(object, c.reference.X_WO, com);
    addPose(object, estimate.X_WO, com);
    addPose(object, s.state.X_WO, com);
    object.value(c.position_error);
    object.value(c.orientation_error);
    for (std::size_t i = 0; i < c.internal_force_reference.size(); ++i) {
      for (int a = 0; a < 3; ++a) object.value(c.internal_force_reference[i][a]);
      for (int a = 0; a < 3; ++a) object.value(s.internal.internal_force[i][a]);
    }
    object.value(c.internal_force_error);
    for (int component = 0; component < md; ++component) {
      object.value(c.squeeze[component]);
      object.value(c.squeeze_reference[component]);
    }
    object.value(c.squeeze_error);
    object.endRow();
    joints.beginRow();
    joints.value(s.time);
    for (int j = 0; j < model.nv(); ++j) {
      joints.value(reading.q[j]);
      joints.value(reading.v[j]);
      joints.value(s.tau_commanded[j]);
      joints.value(s.tau[j]);
    }
    joints.endRow();
  }
  tables.push_back(std::move(object).table());
  tables.push_back(std::move(joints).table());
  return tables;
}

std::string controlSummaryJson(const Scenario& scenario, const ControlRun& run, const std::vector<std::string>& files) {
  const CooperativeModel& model = scenario.model();
  const ControlTask& control = *scenario.control;
  const ControlMetrics& m = run.metrics;
  nlohmann::json summary = nlohmann::json::parse(simulationSummaryJson(scenario, SimulationRun{run.mobility, run.loop.plant}, files));
  summary["analysis"] = "control";
  nlohmann::json peak = nlohmann::json::object();
  for (int i = 0; i < model.numRobots(); ++i) {
    const Eigen::VectorXd& p = m.peak_torque[static_cast<std::size_t>(i)];
    peak[model.robot(i).name] = std::vector<double>(p.data(), p.data() + p.size());
  }
  summary["controller"] = controllerTypeName(control.type);
  // The baseline has no internal-force parametrization of its own.
  summary["internal_forces"] = control.type == ControllerType::kObjectComputedTorque
                                   ? nlohmann::json(nullptr)
                                   : nlohmann::json(internalForceChoiceName(control.settings.internal_forces));
  summary["object_mass_scale"] = control.object_mass_scale;
  summary["control_period_s"] = control.loop.control_period;
  summary["max_object_position_error_m"] = m.max_object_position_error;
  summary["rms_object_position_error_m"] = m.rms_object_position_error;
  summary["max_object_orientation_error_rad"] = m.max_object_orientation_error;
  summary["final_object_position_error_m"] = m.final_object_position_error;
  summary["final_object_orientation_error_rad"] = m.final_object_orientation_error;
  summary["max_internal_force_error_N"] = m.max_internal_force_error;
  summary["rms_internal_force_error_N"] = m.rms_internal_force_error;
  summary["max_squeeze_force_error_N"] = m.max_squeeze_force_error;
  summary["rms_squeeze_force_error_N"] = m.rms_squeeze_force_error;
  summary["max_squeeze_moment_error_Nm"] = m.max_squeeze_moment_error;
  summary["rms_squeeze_moment_error_Nm"] = m.rms_squeeze_moment_error;
  // "robot 'left' n_z" (several joined by ", "), null when every component is controlled.
  std::string uncontrolled;
  for (const std::string& name : m.uncontrolled_squeeze) uncontrolled += (uncontrolled.empty() ? "" : ", ") + name;
  summary["uncontrolled_squeeze_component"] = uncontrolled.empty() ? nlohmann::json(nullptr) : nlohmann::json(uncontrolled);
  summary["max_passive_joint_torque_Nm"] = m.max_passive_joint_torque;
  summary["peak_torque_Nm"] = peak;
  summary["saturated_fraction"] = m.saturated_fraction;
  summary["max_closure_error_m"] = m.max_closure_error;
  summary["control_updates"] = run.loop.plant.torque_updates;
  return summary.dump(2);
}

}  // namespace coopdyn::io
