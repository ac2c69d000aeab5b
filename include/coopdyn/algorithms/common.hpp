// Argument types shared by the single-robot algorithms. The Eigen::Ref parameters sit in a
// non-deduced context, so the scalar type is taken from the model and any Eigen vector converts.
#pragma once

#include <Eigen/Core>

#include "coopdyn/model/robot_data.hpp"
#include "coopdyn/model/robot_model.hpp"

namespace coopdyn {

template <typename Scalar>
using ConstVectorRef = Eigen::Ref<const typename RobotModelTpl<Scalar>::VectorX>;
template <typename Scalar>
using Matrix6XRef = Eigen::Ref<typename RobotDataTpl<Scalar>::Matrix6X>;

/// Which axes and which point a frame quantity refers to.
enum class ReferenceFrame {
  kWorld,  ///< axes of the base frame 0, about the frame's origin (the geometric Jacobian)
  kLocal,  ///< axes of the frame itself, about its origin
};

/// Checks q (and v, a, τ) against the model: sizes and finiteness. Throws ContractError with
/// "expected N, got M".
template <typename Scalar>
void demandJointVector(const RobotModelTpl<Scalar>& model, const ConstVectorRef<Scalar>& x, const char* what);

}  // namespace coopdyn
