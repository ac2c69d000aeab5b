// The first step of every single-robot algorithm, inlined into each: the check that the data was
// made for the model, then X_PL of every joint, with the sines and cosines of all joint positions
// computed together.
#pragma once

#include "algorithms/joint_trigonometry.hpp"
#include "common/multiversioning.hpp"
#include "coopdyn/algorithms/common.hpp"

namespace coopdyn {

template <typename Scalar>
COOPDYN_ALWAYS_INLINE void placeJoints(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                        const ConstVectorRef<Scalar>& q) {
  demandDataFor(model, data);
  sinCos(q.data(), data.sin_q.data(), data.cos_q.data(), model.nv());
  for (int i = 0; i < model.nv(); ++i) {
    data.X_PL[static_cast<std::size_t>(i)] = model.joint(i).placement(q[i], data.cos_q[i], data.sin_q[i]);
  }
}

}  // namespace coopdyn
