// The baseline users expect: object-level computed torque. The object's commanded acceleration
// (the same PD law on its pose as the decoupled controller's) gives the joints' accelerations on
// the closed chain and, through the inverse dynamics of arms and object, the load; the existing
// minimum-torque load distribution (Zhao eq. 8) shares it among the robots, and the squeeze is
// added open-loop along the internal-force directions:
//   τ = argmin ‖τ‖ {τ = M q̈* + h + Aᵀ F, W F = M_o V̇* + h_o} + Aᵀ (1 − W⁺ W) F_squeeze.
#pragma once

#include "coopdyn/control/controller.hpp"
#include "coopdyn/control/squeeze_reference.hpp"
#include "coopdyn/distribution/load_distribution.hpp"

namespace coopdyn {

class ObjectComputedTorqueController final : public Controller {
 public:
  /// As DecoupledController: `model` is the controller's model of the cell, and a redundant arm's
  /// self-motion follows `posture`.
  ObjectComputedTorqueController(const CooperativeModel& model, const ObjectTrajectory& reference,
                                 const SqueezeProfile& squeeze, const ObjectGains& gains, const PostureTask& posture = {});

  /// Allocation-free.
  void update(const Measurement& measurement, Eigen::VectorXd& tau) override;

 private:
  CooperativeModel model_;
  CooperativeData cdata_;
  LoadDistributionData ddata_;
  ObjectTrajectory reference_;
  SqueezeProfile squeeze_;
  ObjectGains gains_;
  int pose_robot_;
  ClosedChainAccelerations accelerations_;

  ClosedChainMotion motion_;       ///< the commanded motion at the measured state
  Eigen::VectorXd weights_;        ///< N: ones (the minimum torque norm)
  Eigen::MatrixXd W_pinv_;         ///< K × d: W⁺
  Eigen::VectorXd squeeze_force_;  ///< K: (1 − W⁺ W) F_squeeze
  Eigen::VectorXd unit_squeeze_;   ///< K
  CooperativeModel::ObjectVector scratch_;  ///< d
};

}  // namespace coopdyn
