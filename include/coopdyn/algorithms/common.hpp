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
  kBase,   ///< axes of the robot's base frame 0, about the frame's origin (the geometric Jacobian); a
           ///< cooperative system's world frame W is another frame, X_WB away
  kLocal,  ///< axes of the frame itself, about its origin
};

namespace detail {
/// The error demandJointVector throws: ContractError, "expected N, got M" or "is not finite".
template <typename Scalar>
[[noreturn]] void throwInvalidJointVector(const RobotModelTpl<Scalar>& model, const ConstVectorRef<Scalar>& x,
                                          const char* what);
/// The error demandDataFor throws: ContractError naming the model.
template <typename Scalar>
[[noreturn]] void throwDataForAnotherModel(const RobotModelTpl<Scalar>& model);
}  // namespace detail

/// Checks that data was made for the model (its kinematic tree): one comparison.
template <typename Scalar>
inline void demandDataFor(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data) {
  if (data.model_tree_id != model.kinematicTreeId()) detail::throwDataForAnotherModel(model);
}

/// Checks q (and v, a, τ) against the model: sizes and finiteness (x − x is zero for a finite
/// entry, NaN otherwise: one subtraction and one addition per entry on the hot path).
template <typename Scalar>
inline void demandJointVector(const RobotModelTpl<Scalar>& model, const ConstVectorRef<Scalar>& x, const char* what) {
  if (x.size() != model.nv() || !((x - x).sum() == Scalar(0))) detail::throwInvalidJointVector(model, x, what);
}

}  // namespace coopdyn
