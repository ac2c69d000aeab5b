// A closed-loop control run's results (runControl) on disk and on standard output: the
// simulation's own tables, and the control tables — the object's reference, measured and true
// pose, the internal forces and their reference, the measured joints and the commanded torques —
// every `record_every` plant steps; the tracking and squeeze metrics as JSON.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopdyn/io/result_table.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/task/control_task.hpp"

namespace coopdyn::io {

/// joints.csv, object.csv, contact_wrenches.csv, internal_forces.csv, energy.csv (as a simulation)
/// and control_object.csv, control_joints.csv. NumericalError on a non-finite value.
std::vector<ResultTable> controlTables(const Scenario& scenario, const ControlRun& run);

/// The simulation summary's fields and the control metrics: max/rms/final object position
/// error, max orientation error, max/rms internal-force error, max passive-joint torque,
/// peak torque per robot and joint, saturated fraction, max closure error.
std::string controlSummaryJson(const Scenario& scenario, const ControlRun& run, const std::vector<std::string>& files);

}  // namespace coopdyn::io
