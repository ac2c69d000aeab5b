#include "coopdyn/task/simulation_task.hpp"

#include "task_detail.hpp"

namespace coopdyn {

TorqueLaw torqueLawFor(const CooperativeModel& model, const SimulationTask& task) {
  switch (task.torques) {
    case TorqueChoice::kZero:
      return [](double, const CooperativeState&, CooperativeData&, Eigen::VectorXd& tau) { tau.setZero(); };
    case TorqueChoice::kConstant:
      COOPDYN_DEMAND(task.constant_torques.size() == model.nv(),
                     expectedGot("constant torques (size)", model.nv(), task.constant_torques.size()));
      return [&task](double, const CooperativeState&, CooperativeData&, Eigen::VectorXd& tau) {
        tau = task.constant_torques;
      };
    case TorqueChoice::kHold:
      break;
  }
  // Only the squeeze's internal part is kept (staticHoldingTorques).
  const Eigen::VectorXd squeeze = task.squeeze != 0 ? squeezeTowardsCentre(model, task.squeeze) : Eigen::VectorXd();
  return [&model, squeeze](double, const CooperativeState& state, CooperativeData& data, Eigen::VectorXd& tau) {
    staticHoldingTorques(model, data, state, tau, squeeze);
  };
}

namespace detail {

ClosedChainMobility demandResistingGrasps(const CooperativeTask& task) {
  CooperativeData data(task.model);
  updateClosedChainKinematics(task.model, data, task.initial_state);
  const ClosedChainMobility mobility = closedChainMobility(task.model, data);
  if (mobility.grasp_rank < task.model.objectDof()) {
    throw NumericalError("grasp rank " + std::to_string(mobility.grasp_rank) + " of " +
                         std::to_string(task.model.objectDof()) + ": " +
                         describeUnresistedMotion(task.model, data, task.initial_state));
  }
  return mobility;
}

}  // namespace detail

SimulationRun runSimulation(const CooperativeTask& task, const SimulationTask& simulation,
                            const ProgressCallback& progress) {
  return runSimulation(task, simulation, torqueLawFor(task.model, simulation), progress);
}

SimulationRun runSimulation(const CooperativeTask& task, const SimulationTask& simulation, const TorqueLaw& torques,
                            const ProgressCallback& progress) {
  SimulationRun run;
  run.mobility = detail::demandResistingGrasps(task);
  run.result = simulate(task.model, task.initial_state, torques, simulation.options, progress);
  return run;
}

}  // namespace coopdyn
