// MuJoCo as a test and benchmark oracle: the same cooperative system written as MJCF, every
// grasp a stiff weld equality (MuJoCo's welds are soft and leave J̇q̇ out), contacts disabled.
#pragma once

#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "coopdyn/coopdyn.hpp"

namespace coopdyn::test {

/// MJCF text for `model` with the object at `state`'s pose (robots' bodies in joint order,
/// the object's free joint last).
std::string mjcfWeldedSystem(const CooperativeModel& model, const CooperativeState& state);

class MujocoSystem {
 public:
  MujocoSystem(const CooperativeModel& model, const CooperativeState& state);
  ~MujocoSystem();
  MujocoSystem(const MujocoSystem&) = delete;
  MujocoSystem& operator=(const MujocoSystem&) = delete;

  /// Copies the state (joints, object pose and twist) and the torques into mjData.
  void setState(const CooperativeState& state, const Eigen::VectorXd& tau);
  /// mj_forward, then the robots' joint accelerations.
  Eigen::VectorXd forwardJointAccelerations();
  /// A rigid KKT solve from MuJoCo's own mass matrix, bias forces and constraint Jacobian, at
  /// rest (no J̇q̇ term): the robots' joint accelerations. Call after forwardJointAccelerations().
  Eigen::VectorXd rigidKktJointAccelerations() const;

  mjModel* model() const { return m_; }
  mjData* data() const { return d_; }

 private:
  const CooperativeModel& coop_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

}  // namespace coopdyn::test
