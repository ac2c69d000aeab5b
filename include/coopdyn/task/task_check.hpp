// The checks of a cooperative task before it runs: the closed chain's mobility and grasp rank at
// the initial state, and along the task every robot's reach, joint limits and singularities.
#pragma once

#include <string>
#include <vector>

#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/task/cooperative_task.hpp"

namespace coopdyn {

/// A problem found along the task, in the user's terms.
struct TaskIssue {
  double time = 0;      ///< s
  std::string robot;
  std::string message;
  InputLocation where;  ///< the trajectory's place in the file (or the scenario file)

  /// "file:line:col: field: at t = 1.230 s, robot 'left': message".
  std::string describe() const;
};

struct TaskCheck {
  ClosedChainMobility mobility;   ///< at the initial state
  std::string unresisted_motion;  ///< describeUnresistedMotion at the initial state; empty at full grasp rank
  std::vector<TaskIssue> issues;  ///< at most one per robot, the first found

  bool ok() const { return issues.empty(); }
};

/// Solves every robot's inverse kinematics along the task (sampled at 100 Hz, or at the initial
/// state without a trajectory) and reports out-of-reach grasps, joint limits and singular
/// configurations (smallest singular value of a grasp Jacobian below 1e-4 of its largest).
TaskCheck checkTask(const CooperativeTask& task);

}  // namespace coopdyn
