#include "print.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "common/overloaded.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"

namespace coopdyn::cli {

namespace {

// x, or zero when it prints as zero at `decimals` (no "-0.000").
double unsignedZero(double x, int decimals) { return std::abs(x) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : x; }

std::string vector3(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "[" << std::setw(8) << unsignedZero(v.x(), 3) << ", " << std::setw(8)
      << unsignedZero(v.y(), 3) << ", " << std::setw(8) << unsignedZero(v.z(), 3) << "]";
  return out.str();
}

// A joint value in the user's unit: degrees for a revolute joint, metres for a prismatic one.
std::string jointValue(const Joint& joint, double value) {
  if (std::isinf(value)) return value < 0 ? "-inf" : "inf";
  const bool revolute = joint.type == JointType::kRevolute;
  return formatNumber(unsignedZero(revolute ? value * 180 / M_PI : value, revolute ? 1 : 3), revolute ? 1 : 3) +
         (revolute ? " deg" : " m");
}

// A matrix with exact zeros unsigned (Eigen prints −0.0 as "-0").
Eigen::MatrixXd withoutNegativeZeros(const Eigen::MatrixXd& M) {
  return M.unaryExpr([](double x) { return x == 0 ? 0.0 : x; });
}

constexpr double kDegreesPerRadian = 180 / M_PI;

}  // namespace

void printSystem(std::ostream& out, const io::Scenario& scenario, const ClosedChainMobility& mobility) {
  const CooperativeModel& model = scenario.model();
  out << "scenario " << scenario.name << (model.planar() ? " (planar)" : "") << "\n";
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    out << "  robot " << robot.name << ": " << scenario.robot_sources[static_cast<std::size_t>(i)] << ", "
        << robot.model.nv() << " joints (" << robot.model.numActuated() << " actuated), grasp "
        << contactTypeName(model.grasp(i).contact) << "\n";
  }
  out << "  object " << model.object().name << ": " << model.object().mass << " kg\n"
      << "  degrees of freedom: " << model.nv() << " joints, " << model.numActuated() << " actuated\n"
      << "  closed-chain mobility: " << mobility.mobility << "\n"
      << "  grasp rank: " << mobility.grasp_rank << " of " << model.objectDof() << ", internal-force dimension "
      << mobility.internal_force_dimension << "\n";
}

void printCheck(std::ostream& out, const io::Scenario& scenario, const TaskCheck& check) {
  printSystem(out, scenario, check.mobility);
  if (scenario.control) {
    const ControlTask& control = *scenario.control;
    const CooperativeModel& model = scenario.model();
    out << "  controller: " << controllerTypeName(control.type) << " every " << control.loop.control_period << " s\n";
    for (const JointFault& fault : control.loop.plant.faults) {
      out << "  fault: " << model.jointName(fault.joint) << " swings free from " << fault.time << " s\n";
    }
  }
  if (!check.unresisted_motion.empty()) out << "  warning: " << check.unresisted_motion << "\n";
  // What the check followed: the reach, limits and singularities are checked along it at 100 Hz.
  const TaskMotion& motion = scenario.task.motion;
  if (motion.object) {
    out << "  checked along the object trajectory: " << motion.object->waypoints().size() << " waypoints, "
        << motion.endTime() << " s, at 100 Hz\n";
  } else if (motion.lead_joints) {
    out << "  checked along robot '" << scenario.model().robot(motion.lead_robot).name << "''s joint trajectory: "
        << motion.lead_joints->waypoints().size() << " waypoints, " << motion.endTime() << " s, at 100 Hz\n";
  } else {
    out << "  checked at the initial state (no trajectory)\n";
  }
}

void printSimulation(std::ostream& out, const io::Scenario& scenario, const SimulationRun& run) {
  const CooperativeModel& model = scenario.model();
  const SimulationResult& result = run.result;
  printSystem(out, scenario, run.mobility);
  const SimulationSample& last = result.samples.back();
  out << "simulated " << last.time << " s in steps of " << scenario.simulation.options.time_step << " s\n";
  out << "contact wrenches at t = " << last.time << " s (robot on object, world axes, at the grasp):\n";
  for (int i = 0; i < model.numRobots(); ++i) {
    const Force& w = last.contact_wrench[static_cast<std::size_t>(i)];
    out << "  " << std::left << std::setw(10) << model.robot(i).name << std::right << " force "
        << vector3(w.linear()) << " N   moment " << vector3(w.angular()) << " N m\n";
  }
  out << "internal forces (squeeze) at t = " << last.time << " s:\n";
  for (const auto& pair : last.internal.pairs) {
    out << "  " << model.robot(pair.first).name << " - " << model.robot(pair.second).name << ": tension "
        << std::fixed << std::setprecision(4) << pair.tension << " N" << (pair.tension < 0 ? " (compression)" : "")
        << ", twist " << pair.twist << " N m\n";
  }
  out << std::scientific << std::setprecision(3) << "largest closure error: " << result.maxClosurePosition() << " m, "
      << result.maxClosureAngle() << " rad\n"
      << "energy balance error (relative): " << result.energyDriftRelative() << "\n";
}

void printControl(std::ostream& out, const io::Scenario& scenario, const ControlRun& run) {
  const CooperativeModel& model = scenario.model();
  const ControlTask& control = *scenario.control;
  const ControlMetrics& m = run.metrics;
  printSystem(out, scenario, run.mobility);
  out << "controller " << controllerTypeName(control.type) << " at " << 1 / control.loop.control_period << " Hz ("
      << internalForceChoiceName(control.settings.internal_forces) << " internal forces), object mass in its model x"
      << control.object_mass_scale << "; " << run.loop.plant.samples.back().time << " s\n";
  out << std::scientific << std::setprecision(3) << "object position error: max " << m.max_object_position_error
      << " m, rms " << m.rms_object_position_error << " m, final " << m.final_object_position_error << " m\n"
      << "object orientation error: max " << m.max_object_orientation_error << " rad, final "
      << m.final_object_orientation_error << " rad\n"
      << "internal force error: max " << m.max_internal_force_error << " N, rms " << m.rms_internal_force_error << " N\n"
      << "squeeze error at the centre of mass: forces max " << m.max_squeeze_force_error << " N, rms "
      << m.rms_squeeze_force_error << " N; moments max " << m.max_squeeze_moment_error << " N m, rms " << m.rms_squeeze_moment_error << " N m"
      << " (controlled components)\n"
      << "saturated updates: " << std::fixed << std::setprecision(1) << 100 * m.saturated_fraction << " %"
      << std::scientific << std::setprecision(3) << "; largest passive-joint torque " << m.max_passive_joint_torque
      << " N m; largest closure error " << m.max_closure_error << " m\n";
  if (!m.uncontrolled_squeeze.empty()) {
    out << "uncontrolled squeeze (passive joints):";
    for (const std::string& name : m.uncontrolled_squeeze) out << " " << name;
    out << "\n";
  }
  out << "peak |torque| per joint (N m):\n" << std::fixed << std::setprecision(2);
  for (int i = 0; i < model.numRobots(); ++i) {
    out << "  " << std::left << std::setw(10) << model.robot(i).name << std::right;
    for (int j = 0; j < m.peak_torque[static_cast<std::size_t>(i)].size(); ++j) {
      out << " " << std::setw(8) << m.peak_torque[static_cast<std::size_t>(i)][j];
    }
    out << "\n";
  }
}

void printGeneralContactSystem(std::ostream& out, const io::GeneralContactScenario& scenario) {
  const GeneralContactModel& model = scenario.task.model;
  out << "scenario " << scenario.name << ": " << model.numRobots() << " robots, " << model.nv() << " joints ("
      << model.numActuated() << " actuated), " << model.numRigid() << " rigid and " << model.numSliding()
      << " sliding contacts on the " << model.object().name << " (" << model.object().mass << " kg)\n";
  for (int i = 0; i < model.numRobots(); ++i) {
    const TaskContact& contact = model.contact(i);
    if (contact.kind != TaskContact::Kind::kSliding) continue;
    out << "  " << model.robot(i).name << " (" << scenario.robot_sources[static_cast<std::size_t>(i)] << ") slides on '"
        << scenario.surface_names[static_cast<std::size_t>(i)] << "', a " << contact.surface->describe() << ", with "
        << (contact.friction.law == SlidingFriction::Law::kViscous ? "viscous" : "Coulomb") << " friction and "
        << contact.kinematicVariables() << " free rotation(s)\n";
  }
  out << "task variables: 6 (object) + " << model.numFriction() << " (surface) + " << model.numKinematic()
      << " (free rotations); " << model.numComponents() << " end-effector components, " << model.numInternal()
      << " internal forces among the rigid contacts\n";
}

void printGeneralContactRun(std::ostream& out, const io::GeneralContactScenario& scenario, const GeneralContactRun& run) {
  const GeneralContactMetrics& m = run.metrics;
  printGeneralContactSystem(out, scenario);
  out << "controller hybrid_motion_force at " << 1 / scenario.task.options.torque_period << " Hz; "
      << run.plant.samples.back().time << " s\n";
  out << std::scientific << std::setprecision(3) << "normal force error: max " << m.max_normal_force_error << " N, rms "
      << m.rms_normal_force_error << " N (from " << scenario.task.settle_time << " s on); least normal force "
      << m.min_normal_force << " N\n"
      << "surface path error: max " << m.max_surface_path_error << " m\n"
      << "workpiece error: max " << m.max_workpiece_pose_error << " m, " << m.max_workpiece_orientation_error << " rad\n"
      << "friction: peak " << m.peak_friction_force << " N, work " << m.friction_work << " J\n"
      << "structure (eqs. 15-16): residual " << m.structural_check_residual << ", least margin " << m.min_structural_margin
      << "; energy drift " << m.energy_drift_relative << "; largest contact error " << m.max_contact_error << " m\n";
}

void printLoadDistribution(std::ostream& out, const io::Scenario& scenario, const LoadDistributionRun& run) {
  const CooperativeModel& model = scenario.model();
  out << "load distribution along " << run.time.back() << " s, " << run.time.size() << " samples\n";
  out << "peak |torque| per joint (N m):\n";
  for (const auto& series : run.series) {
    for (int i = 0; i < model.numRobots(); ++i) {
      const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
      out << "  " << std::left << std::setw(11) << criterionName(series.criterion) << std::setw(10)
          << model.robot(i).name << std::right << std::fixed << std::setprecision(4);
      for (int j = 0; j < n; ++j) out << std::setw(9) << series.peak_torque[offset + j];
      out << "\n";
    }
  }
  out << "energies (J):          net input   ||qd*tau|| integral   sum |qd*tau| integral\n";
  for (const auto& series : run.series) {
    const DistributionEnergies& e = series.energies;
    out << "  " << std::left << std::setw(20) << criterionName(series.criterion) << std::right << std::scientific
        << std::setprecision(4) << std::setw(12) << e.net_input << std::setw(20) << e.joint_power_norm << std::setw(22)
        << e.absolute_joint << "\n";
  }
}

void printMobileLift(std::ostream& out, const io::MobileLiftScenario& scenario, const MobileLiftResult& result) {
  const LinkedRobotChain& chain = scenario.task.chain;
  out << "mobile lift " << scenario.name << ": " << chain.numRobots() << " linked robots, "
      << (result.redundancy ? std::to_string(result.redundancy) + " free traction parameter(s)" : "no redundancy")
      << "\n  robot      traction (N)  normal (N)  friction needed  tipping fraction\n";
  for (int i = 0; i < chain.numRobots(); ++i) {
    const RobotContactDemand& d = result.demands[static_cast<std::size_t>(i)];
    out << "  " << std::left << std::setw(10) << chain.robot(i).name << std::right << std::fixed << std::setprecision(3)
        << std::setw(13) << std::abs(d.traction) << std::setw(12) << d.normal << std::setw(17) << d.friction_required
        << std::setw(18);
    if (d.tipping_fraction) {
      out << *d.tipping_fraction << "\n";
    } else {
      out << "-" << "\n";
    }
  }
  if (result.equal_friction_share) {
    out << "  equal friction at share " << *result.equal_friction_share << ": mu = " << *result.equal_friction_mu << "\n";
    for (const auto& [robot, share] : result.tipping_limits) {
      out << "  robot " << chain.robot(robot).name << " reaches its tipping limit at share " << share << "\n";
    }
  }
  if (result.redundancy > 0) {
    out << "  optimum (min largest friction within the tipping cones): mu = " << result.optimum.max_friction
        << " at shares " << result.traction_shares.transpose() << "\n";
  }
  if (result.dynamic_lift) {
    const DynamicLift& lift = *result.dynamic_lift;
    out << "  dynamic lift at a = " << lift.acceleration << " m/s^2: ";
    if (lift.on_ground) {
      out << "friction needed";
      for (const RobotContactDemand& d : lift.demands) out << " " << d.friction_required;
    } else {
      out << "not possible, the chain lifts off at a = " << result.dynamic_lift_off->acceleration << " m/s^2";
    }
    out << "\n";
  }
}

void printRobotInfo(std::ostream& out, const RobotModel& model, const Eigen::VectorXd& q) {
  out << "robot " << model.name() << ": " << model.nq() << " joints, " << model.numActuated() << " actuated\n";
  out << "  joint        type           lower        upper  torque limit  link mass (kg)\n";
  for (int i = 0; i < model.nq(); ++i) {
    const auto& j = model.joint(i);
    out << "  " << std::left << std::setw(12) << j.name << " " << std::setw(10)
        << (j.type == JointType::kRevolute ? "revolute" : "prismatic") << std::right << std::setw(13)
        << jointValue(j, j.position_lower) << std::setw(13) << jointValue(j, j.position_upper) << std::fixed
        << std::setprecision(1) << std::setw(14) << j.effort_limit << std::setprecision(3) << std::setw(16)
        << model.link(i).inertia.mass() << (j.actuated ? "" : "  passive") << "\n";
  }
  RobotData data(model);
  forwardKinematics(model, data, q);
  const Transform X = updateFramePlacement(model, data, model.toolFrame());
  const Eigen::IOFormat fmt(6, 0, "  ", "\n", "    [", "]");
  out << "state q:";
  for (int i = 0; i < model.nq(); ++i) out << (i ? ", " : " ") << jointValue(model.joint(i), q[i]);
  out << "\n";
  out << "tool frame '" << model.frame(model.toolFrame()).name << "' position (m): " << vector3(X.translation())
      << "  rpy (deg): " << vector3(rollPitchYawFromRotation<double>(X.rotation()) * kDegreesPerRadian) << "\n";
  out << "gravity torques (N m or N):\n" << withoutNegativeZeros(gravityTorques(model, data, q).transpose()).format(fmt) << "\n";
  if (!model.isMassless()) out << "mass matrix:\n" << withoutNegativeZeros(crba(model, data, q)).format(fmt) << "\n";
  out << "tool Jacobian (base axes):\n"
      << withoutNegativeZeros(computeFrameJacobian(model, data, q, model.toolFrame(), ReferenceFrame::kBase)).format(fmt)
      << "\n";
}

std::vector<std::string> jointLimitWarnings(const RobotModel& model, const Eigen::VectorXd& q) {
  std::vector<std::string> warnings;
  for (int i = 0; i < model.nq(); ++i) {
    const Joint& j = model.joint(i);
    if (q[i] >= j.position_lower && q[i] <= j.position_upper) continue;
    warnings.push_back("joint " + std::to_string(i) + " ('" + j.name + "') at " + jointValue(j, q[i]) +
                       " is outside its limits [" + jointValue(j, j.position_lower) + ", " + jointValue(j, j.position_upper) + "]");
  }
  return warnings;
}

void printFiles(std::ostream& out, const std::vector<std::string>& files) {
  for (const auto& f : files) out << "wrote " << f << "\n";
}

void printRun(std::ostream& out, const io::ScenarioRun& run) {
  const io::ScenarioFile& file = run.scenario();
  std::visit(coopdyn::detail::Overloaded{[&](const SimulationRun& r) { printSimulation(out, *file.cooperative(), r); },
                                [&](const ControlRun& r) { printControl(out, *file.cooperative(), r); },
                                [&](const LoadDistributionRun& r) { printLoadDistribution(out, *file.cooperative(), r); },
                                [&](const MobileLiftResult& r) {
                                  printMobileLift(out, std::get<io::MobileLiftScenario>(file.description), r);
                                },
                                [&](const GeneralContactRun& r) {
                                  printGeneralContactRun(out, std::get<io::GeneralContactScenario>(file.description), r);
                                }},
             run.result());
}

void printCheck(std::ostream& out, const io::ScenarioCheck& check) {
  const io::ScenarioFile& file = check.scenario();
  std::visit(coopdyn::detail::Overloaded{[&](const TaskCheck& c) { printCheck(out, *file.cooperative(), c); },
                                [&](const MobileLiftResult& r) {
                                  printMobileLift(out, std::get<io::MobileLiftScenario>(file.description), r);
                                },
                                [&](std::monostate) {
                                  printGeneralContactSystem(out, std::get<io::GeneralContactScenario>(file.description));
                                }},
             check.result());
  // One verdict for every kind: the task's check and the run's first steps.
  out << (check.ok() ? "ok\n" : "problems found\n");
}

}  // namespace coopdyn::cli
