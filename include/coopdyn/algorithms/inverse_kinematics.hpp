// Numerical inverse kinematics by damped least squares (Wampler; Nakamura & Hanafusa) with
// joint limits. It reports failure rather than returning a pose it did not reach.
#pragma once

#include <string>

#include "coopdyn/algorithms/common.hpp"

namespace coopdyn {

struct InverseKinematicsOptions {
  int max_iterations = 200;
  double position_tolerance = 1e-10;     ///< m
  double orientation_tolerance = 1e-10;  ///< rad
  double damping = 1e-6;                 ///< λ of (J Jᵀ + λ² I); grows when a step fails
  double max_step = 0.5;                 ///< rad (or m) per joint per iteration
  bool respect_limits = true;            ///< clamp to the joints' position limits
  bool orientation = true;               ///< false: position only
};

template <typename Scalar>
struct InverseKinematicsResult {
  bool converged = false;
  typename RobotModelTpl<Scalar>::VectorX q;  ///< best configuration found
  Scalar position_error = 0;                  ///< m, at q
  Scalar orientation_error = 0;               ///< rad, at q
  int iterations = 0;
  std::string message;  ///< why it failed, in words; empty on success
};

/// Joint angles that put `frame` at X_0F_desired, starting from q_initial.
template <typename Scalar>
InverseKinematicsResult<Scalar> inverseKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                  int frame, const TransformTpl<Scalar>& X_0F_desired,
                                                  const ConstVectorRef<Scalar>& q_initial,
                                                  const InverseKinematicsOptions& options = {});

}  // namespace coopdyn
