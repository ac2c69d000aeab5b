// The forward step of the recursions kept in frame 0 (Featherstone's "ground frame": every
// spatial vector in the base's axes about its origin), inlined into each: aba, computeAllTerms
// and groundFrameKinematics.
#pragma once

#include "common/multiversioning.hpp"
#include "coopdyn/algorithms/common.hpp"

namespace coopdyn {

/// Link i from its parent: X_0L = X_0P X_PL, S_i in frame 0, v_i = v_p + S_i q̇_i. Returns the
/// velocity-product acceleration c_i = v_i × S_i q̇_i (Ṡ_i q̇_i, S_i being fixed in link i).
template <typename Scalar>
COOPDYN_ALWAYS_INLINE MotionTpl<Scalar> propagateGroundFrameVelocity(const RobotModelTpl<Scalar>& model,
                                                                     RobotDataTpl<Scalar>& data, int i, Scalar qd) {
  const auto k = static_cast<std::size_t>(i);
  const int p = model.joint(i).parent;
  const auto pk = static_cast<std::size_t>(p);
  data.X_0L[k] = p < 0 ? data.X_PL[k] : data.X_0L[pk] * data.X_PL[k];
  data.S_0[k] = model.joint(i).motionSubspaceIn(data.X_0L[k]);
  const MotionTpl<Scalar> v_joint = data.S_0[k] * qd;
  data.v_0[k] = p < 0 ? v_joint : data.v_0[pk] + v_joint;
  return data.v_0[k].cross(v_joint);
}

}  // namespace coopdyn
