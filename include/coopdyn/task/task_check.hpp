// The checks of a cooperative task before it runs: the closed chain's mobility and grasp rank at
// the initial state, and along the task every robot's reach, joint limits and singularities.
#pragma once

#include <string>
#include <vector>

#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/simulation/simulate.hpp"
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
  bool completed = true;          ///< false: the progress callback stopped it (the issues are those found so far)

  bool ok() const { return issues.empty(); }
};

/// Solves every robot's inverse kinematics along the task (or at the initial state without a
/// trajectory) and reports out-of-reach grasps, joint limits and singular configurations
/// (smallest singular value of a grasp Jacobian below 1e-4 of its largest). The instants visited
/// (checkInstants) leave no pose of the object between two of them more than 5 mm or 2° from
/// both, a jump in the reference included; at most 10⁴ on a grid, however long the motion, plus
/// those the object's moves need. `progress` (fraction done; false stops it) is polled every
/// 64 instants.
TaskCheck checkTask(const CooperativeTask& task, const ProgressCallback& progress = {});

/// The object's poses checkTask visits, in time order: a grid of at most 10⁴ instants over the
/// motion (100 Hz when the motion is shorter than 100 s) and every waypoint's time, an interval between two of them bisected
/// while the object moves more than 5 mm or 2° across it, and a jump no bisection resolves (a step
/// in the reference) crossed by poses interpolated along the shortest screw between its sides.
/// InputError when the motion needs more than 10⁶ of them.
struct CheckInstant {
  double time = 0;  ///< s (an interpolated pose across a jump carries the jump's time)
  Transform X_WO;
  bool on_reference = true;  ///< false: a pose interpolated across a jump
};
std::vector<CheckInstant> checkInstants(const CooperativeTask& task);

}  // namespace coopdyn
