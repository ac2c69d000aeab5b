// A simulation run of a cooperative task: the torque law, the integrator's settings, and the
// result with the closed chain's mobility at the start.
#pragma once

#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/simulation/simulate.hpp"
#include "coopdyn/task/cooperative_task.hpp"

namespace coopdyn {

enum class TorqueChoice {
  kZero,      ///< every joint free
  kHold,      ///< staticHoldingTorques at each state, with the squeeze
  kConstant   ///< the given torques throughout
};

struct SimulationTask {
  TorqueChoice torques = TorqueChoice::kHold;
  Eigen::VectorXd constant_torques;  ///< N (N m or N), with kConstant
  double squeeze = 0;                ///< N, with kHold: each grasp pushes towards the centre of mass
  SimulationOptions options;
};

/// The torque law a SimulationTask asks for; it refers to `model` and `task`, which must outlive it.
/// With kHold and a squeeze s, each grasp pushes towards the object's centre of mass with |s| N:
/// a direction fixed in the grasp frame, so its contact components are constant.
TorqueLaw torqueLawFor(const CooperativeModel& model, const SimulationTask& task);

struct SimulationRun {
  ClosedChainMobility mobility;  ///< at the initial state
  SimulationResult result;
};

/// Simulates the task from its initial state. Throws NumericalError when the grasps cannot
/// resist every wrench on the object (saying which motion is free) or the chain reaches a
/// singular configuration; ContractError on constant torques of the wrong size.
SimulationRun runSimulation(const CooperativeTask& task, const SimulationTask& simulation,
                            const ProgressCallback& progress = {});
/// The same run under a torque law of the caller's (one written in Python, a user's own) in place
/// of `simulation`'s choice, with `simulation.options`.
SimulationRun runSimulation(const CooperativeTask& task, const SimulationTask& simulation, const TorqueLaw& torques,
                            const ProgressCallback& progress = {});

}  // namespace coopdyn
