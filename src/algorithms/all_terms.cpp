#include "common/scalar_eigen.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "algorithms/ground_frame.hpp"
#include "algorithms/joint_placements.hpp"

namespace coopdyn {

// One forward pass for kinematics, velocities, bias accelerations and the RNEA link forces
// (gravity as a base acceleration −g), one backward pass for τ = C q̇ + g and, with the
// composite inertias, the columns of M (Featherstone tables 5.1 and 6.2 fused). Everything is
// kept in frame 0 (the ground frame), where X_0L is known anyway: velocities and forces pass to
// and from the parent without a transform, each link's inertia is moved to frame 0 once and serves
// both the link force and the composite inertia, and M_ji = S_jᵀ I^c_i S_i is a dot product with
// each ancestor's axis.
template <typename Scalar>
COOPDYN_MULTIVERSIONED void computeAllTerms(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                            const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v) {
  using MotionT = MotionTpl<Scalar>;
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  const MotionT minus_g(-model.gravity(), MotionT::Vector3::Zero());
  placeJoints(model, data, q);
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.joint(i).parent;
    // v_i = v_p + S_i q̇_i ;  a_i = a_p + v_i × S_i q̇_i  (q̈ = 0, no gravity)
    const MotionT c = propagateGroundFrameVelocity(model, data, i, v[i]);
    data.a_0[k] = p < 0 ? c : data.a_0[static_cast<std::size_t>(p)] + c;
    // f_i = I_i (a_i − g) + v_i ×* I_i v_i, with I_i in frame 0 (the first term of I^c_i).
    data.Ic_0[k] = data.X_0L[k].act(model.link(i).inertia);
    const InertiaTpl<Scalar>& I = data.Ic_0[k];
    data.f_0[k] = I * (data.a_0[k] + minus_g) + crossForce(data.v_0[k], I * data.v_0[k]);
  }
  for (int i = model.nv() - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.joint(i).parent;
    // τ_i = S_iᵀ f_i ;  f_p += f_i ;  I^c_p += I^c_i
    data.tau[i] = data.f_0[k].dot(data.S_0[k]);
    if (p >= 0) {
      data.f_0[static_cast<std::size_t>(p)] += data.f_0[k];
      data.Ic_0[static_cast<std::size_t>(p)] += data.Ic_0[k];
    }
    // F = I^c_i S_i ;  M_ji = S_jᵀ F for i and each ancestor j.
    const ForceTpl<Scalar> F = data.Ic_0[k] * data.S_0[k];
    data.M(i, i) = F.dot(data.S_0[k]);
    for (int j = p; j >= 0; j = model.joint(j).parent) {
      data.M(j, i) = data.M(i, j) = F.dot(data.S_0[static_cast<std::size_t>(j)]);
    }
  }
}

template void computeAllTerms<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                      const ConstVectorRef<double>&);

}  // namespace coopdyn
