#include "common/scalar_eigen.hpp"  // every source of this library, first (scalar_eigen.hpp says why)
#include "coopdyn/algorithms/inverse_kinematics.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Cholesky>

#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"

namespace coopdyn {

namespace {

template <typename Scalar>
typename RobotDataTpl<Scalar>::Vector6 poseError(const TransformTpl<Scalar>& X_desired,
                                                 const TransformTpl<Scalar>& X_actual, bool orientation) {
  typename RobotDataTpl<Scalar>::Vector6 e;
  e.template head<3>() = X_desired.translation() - X_actual.translation();
  if (orientation) {
    e.template tail<3>() = orientationError<Scalar>(X_desired.rotation(), X_actual.rotation());
  } else {
    e.template tail<3>().setZero();
  }
  return e;
}

}  // namespace

// Levenberg–Marquardt on the pose error e: Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, clamped to the joint
// limits; λ grows when a step does not reduce ‖e‖ and shrinks when it does.
template <typename Scalar>
InverseKinematicsResult<Scalar> inverseKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                  int frame, const TransformTpl<Scalar>& X_0F_desired,
                                                  const ConstVectorRef<Scalar>& q_initial,
                                                  const InverseKinematicsOptions& options) {
  using Vector6 = typename RobotDataTpl<Scalar>::Vector6;
  using Matrix6 = typename RobotDataTpl<Scalar>::Matrix6;
  using VectorX = typename RobotModelTpl<Scalar>::VectorX;
  demandJointVector(model, q_initial, "initial q");
  const VectorX lower = model.positionLowerLimits();
  const VectorX upper = model.positionUpperLimits();
  InverseKinematicsResult<Scalar> result;
  result.q = options.respect_limits ? VectorX(q_initial.cwiseMax(lower).cwiseMin(upper)) : VectorX(q_initial);

  auto errorAt = [&](const VectorX& q) {
    forwardKinematics(model, data, q);
    return poseError<Scalar>(X_0F_desired, updateFramePlacement(model, data, frame), options.orientation);
  };
  Vector6 e = errorAt(result.q);
  Scalar lambda = options.damping;
  VectorX candidate(model.nv());
  for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations) {
    if (e.template head<3>().norm() <= options.position_tolerance &&
        e.template tail<3>().norm() <= options.orientation_tolerance) {
      break;
    }
    frameJacobian(model, data, frame, ReferenceFrame::kBase, data.J);
    if (!options.orientation) data.J.template bottomRows<3>().setZero();
    const Matrix6 JJt = data.J * data.J.transpose() + lambda * lambda * Matrix6::Identity();
    VectorX step = data.J.transpose() * JJt.ldlt().solve(e);
    const Scalar largest = step.cwiseAbs().maxCoeff();
    if (largest > options.max_step) step *= options.max_step / largest;
    candidate = result.q + step;
    if (options.respect_limits) candidate = candidate.cwiseMax(lower).cwiseMin(upper);
    const Vector6 e_candidate = errorAt(candidate);
    if (e_candidate.norm() < e.norm()) {
      result.q = candidate;
      e = e_candidate;
      lambda = std::max(lambda * Scalar(0.5), options.damping);
    } else {
      lambda = lambda * Scalar(10) + Scalar(1e-6);
      forwardKinematics(model, data, result.q);  // the Jacobian must stay at result.q
      if (lambda > Scalar(1e6)) break;
    }
  }
  result.position_error = e.template head<3>().norm();
  result.orientation_error = e.template tail<3>().norm();
  result.converged = result.position_error <= options.position_tolerance &&
                     result.orientation_error <= options.orientation_tolerance;
  if (!result.converged) {
    std::ostringstream out;
    out << "inverse kinematics of robot '" << model.name() << "' for frame '" << model.frame(frame).name
        << "' did not converge after " << result.iterations << " iterations: the pose is "
        << result.position_error * 1e3 << " mm and " << result.orientation_error * 180 / std::numbers::pi
        << " deg away (out of reach or blocked by joint limits)";
    result.message = out.str();
  }
  updateFramePlacement(model, data, frame);
  return result;
}

template InverseKinematicsResult<double> inverseKinematics<double>(const RobotModel&, RobotData&, int,
                                                                   const Transform&, const ConstVectorRef<double>&,
                                                                   const InverseKinematicsOptions&);

}  // namespace coopdyn
