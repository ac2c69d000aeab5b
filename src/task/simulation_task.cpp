#include "coopdyn/task/simulation_task.hpp"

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
  // The squeeze's contact components: at grasp i, |s| along the unit vector from G towards C in
  // G's axes, projected on the grasp's wrench basis (only its internal part is kept).
  Eigen::VectorXd squeeze;
  if (task.squeeze != 0) {
    squeeze = Eigen::VectorXd::Zero(model.numContactComponents());
    for (int i = 0; i < model.numRobots(); ++i) {
      const Transform& X_OG = model.grasp(i).X_OG;
      const Eigen::Vector3d towards_C = X_OG.rotation().transpose() * (model.object().com_O - X_OG.translation());
      const auto& B = model.wrenchBasis(i);
      squeeze.segment(model.contactOffset(i), B.cols()) = B.topRows<3>().transpose() * towards_C.normalized() * task.squeeze;
    }
  }
  return [&model, squeeze](double, const CooperativeState& state, CooperativeData& data, Eigen::VectorXd& tau) {
    staticHoldingTorques(model, data, state, tau, squeeze);
  };
}

SimulationRun runSimulation(const CooperativeTask& task, const SimulationTask& simulation,
                            const ProgressCallback& progress) {
  SimulationRun run;
  {
    CooperativeData data(task.model);
    updateClosedChainKinematics(task.model, data, task.initial_state);
    run.mobility = closedChainMobility(task.model, data);
    if (run.mobility.grasp_rank < task.model.objectDof()) {
      throw NumericalError("grasp rank " + std::to_string(run.mobility.grasp_rank) + " of " +
                           std::to_string(task.model.objectDof()) + ": " +
                           describeUnresistedMotion(task.model, data, task.initial_state));
    }
  }
  run.result = simulate(task.model, task.initial_state, torqueLawFor(task.model, simulation), simulation.options, progress);
  return run;
}

}  // namespace coopdyn
