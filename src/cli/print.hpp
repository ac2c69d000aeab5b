// The command-line tool's text reports: what `coopdyn check`, `run`, `demo` and `info` print
// for a person at a terminal (the machine-readable forms are io's JSON).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/io/scenario_check.hpp"
#include "coopdyn/io/scenario_run.hpp"
#include "coopdyn/model/robot_model.hpp"
#include "coopdyn/task/control_task.hpp"
#include "coopdyn/task/load_distribution_task.hpp"
#include "coopdyn/task/simulation_task.hpp"
#include "coopdyn/task/task_check.hpp"

namespace coopdyn::cli {

/// The robots, degrees of freedom, mobility and grasp rank.
void printSystem(std::ostream& out, const io::Scenario& scenario, const ClosedChainMobility& mobility);
/// printSystem, a warning when the grasp leaves a motion free, and "ok" or "problems found".
void printCheck(std::ostream& out, const io::Scenario& scenario, const TaskCheck& check);
/// The final contact wrenches and internal forces, the closure and energy errors.
void printSimulation(std::ostream& out, const io::Scenario& scenario, const SimulationRun& run);
/// The controller, its tracking and squeeze errors, saturation and peak torques.
void printControl(std::ostream& out, const io::Scenario& scenario, const ControlRun& run);
/// Peak torques per criterion, robot and joint; the energies per criterion.
void printLoadDistribution(std::ostream& out, const io::Scenario& scenario, const LoadDistributionRun& run);
/// Each robot's ground forces, friction needed and tipping fraction; the share analyses.
/// A general-contact scenario: its system, its task structure, and a run's figures.
void printGeneralContactSystem(std::ostream& out, const io::GeneralContactScenario& scenario);
void printGeneralContactRun(std::ostream& out, const io::GeneralContactScenario& scenario, const GeneralContactRun& run);

void printMobileLift(std::ostream& out, const io::MobileLiftScenario& scenario, const MobileLiftResult& result);
/// The summary of a finished run of any kind (one of the above).
void printRun(std::ostream& out, const io::ScenarioRun& run);
/// What a check of any kind found (printCheck, printMobileLift or printGeneralContactSystem).
void printCheck(std::ostream& out, const io::ScenarioCheck& check);
/// A robot's joints, its tool pose, gravity torques, mass matrix and Jacobian at q.
void printRobotInfo(std::ostream& out, const RobotModel& model, const Eigen::VectorXd& q);
/// "wrote <file>" for each file.
/// One line per joint of q outside its position limits (in degrees or metres).
std::vector<std::string> jointLimitWarnings(const RobotModel& model, const Eigen::VectorXd& q);

void printFiles(std::ostream& out, const std::vector<std::string>& files);

}  // namespace coopdyn::cli
