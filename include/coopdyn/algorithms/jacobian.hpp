// Frame Jacobians and the acceleration bias J̇q̇.
#pragma once

#include "coopdyn/algorithms/common.hpp"

namespace coopdyn {

/// J (6 × nv) of a frame, [linear; angular] rows, from data.X_0L (call forwardKinematics
/// first): twist [v_F; ω] = J q̇ in the axes `reference` names. Columns of joints that do not
/// move the frame are zero.
template <typename Scalar>
void frameJacobian(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data, int frame,
                   ReferenceFrame reference, Matrix6XRef<Scalar> J);
/// Forward kinematics at q, then frameJacobian into data.J, which it returns.
template <typename Scalar>
const typename RobotDataTpl<Scalar>::Matrix6X& computeFrameJacobian(const RobotModelTpl<Scalar>& model,
                                                                    RobotDataTpl<Scalar>& data,
                                                                    const ConstVectorRef<Scalar>& q, int frame,
                                                                    ReferenceFrame reference);
/// J̇q̇ of the base-frame Jacobian of a frame: its classical acceleration at q̈ = 0, without gravity.
/// With kLocal the same vector in the frame's axes.
template <typename Scalar>
MotionTpl<Scalar> frameAccelerationBias(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                        const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v, int frame,
                                        ReferenceFrame reference);

}  // namespace coopdyn
