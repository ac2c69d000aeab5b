// Forward kinematics: link poses (and velocities, accelerations) for a joint state.
#pragma once

#include "coopdyn/algorithms/common.hpp"

namespace coopdyn {

/// data.X_PL (and data.cos_q, data.sin_q) for q: the joint placements every algorithm starts from.
/// No checks on q (the algorithms check it first).
template <typename Scalar>
void updateJointPlacements(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                           const ConstVectorRef<Scalar>& q);
/// data.X_PL, data.X_0L for q.
template <typename Scalar>
void forwardKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q);
/// Also data.v (link velocities, in link frames).
template <typename Scalar>
void forwardKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v);
/// Also data.a (link spatial accelerations without gravity, in link frames).
template <typename Scalar>
void forwardKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                       const ConstVectorRef<Scalar>& a);

/// The same motion in frame 0 (the ground frame), as computeAllTerms leaves it: data.X_PL,
/// data.X_0L, and in frame 0's axes about its origin data.S_0, data.v_0 and data.a_0 (the bias
/// accelerations at q̈ = 0, without gravity). Frame F's twist in frame 0 is then
/// v_0.pointVelocity(p_0F), its J̇q̇ a_0.pointAcceleration(v_0, p_0F).
template <typename Scalar>
void groundFrameKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                           const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v);

/// data.X_0L from data.X_PL, as left by rnea (which computes X_PL and v but not X_0L): after
/// rnea(q, v, a), the link poses without a second kinematic pass.
template <typename Scalar>
void updateLinkPlacements(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data);

/// data.X_0F of every frame from data.X_0L (call forwardKinematics first).
template <typename Scalar>
void updateFramePlacements(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data);
/// data.X_0F[frame] from data.X_0L, returned.
template <typename Scalar>
const TransformTpl<Scalar>& updateFramePlacement(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                 int frame);

/// Twist of a frame [v_F; ω] (velocity of its origin, angular velocity) from data.X_0L, data.v.
template <typename Scalar>
MotionTpl<Scalar> frameVelocity(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data, int frame,
                                ReferenceFrame reference);
/// Classical acceleration of a frame [a_F; α] (acceleration of its origin, angular
/// acceleration) from data.X_0L, data.v, data.a. With q̈ = 0 this is J̇q̇ of the base-frame Jacobian.
template <typename Scalar>
MotionTpl<Scalar> frameClassicalAcceleration(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data,
                                             int frame, ReferenceFrame reference);

/// Value-returning convenience: the pose of `frame` in frame 0 at q (allocates a data object).
template <typename Scalar>
TransformTpl<Scalar> framePlacement(const RobotModelTpl<Scalar>& model, const ConstVectorRef<Scalar>& q, int frame);

}  // namespace coopdyn
