#include "common/scalar_eigen.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "algorithms/joint_placements.hpp"

namespace coopdyn {

// One forward pass for kinematics, velocities, bias accelerations and the RNEA link forces
// (gravity as a base acceleration −g), one backward pass for τ = C q̇ + g and, with the
// composite inertias, the columns of M (Featherstone tables 5.1 and 6.2 fused). The composite
// inertias are kept in frame 0, where X_0L is known anyway: then M_ji = S_jᵀ I^c_i S_i is a dot
// product with each ancestor's axis, with no force carried link by link to the root.
template <typename Scalar>
COOPDYN_MULTIVERSIONED void computeAllTerms(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                            const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v) {
  using MotionT = MotionTpl<Scalar>;
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  const typename MotionT::Vector3 minus_g = -model.gravity();
  placeJoints(model, data, q);
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& joint = model.joint(i);
    const int p = joint.parent;
    const auto& X_PL = data.X_PL[k];
    data.X_0L[k] = p < 0 ? X_PL : data.X_0L[static_cast<std::size_t>(p)] * X_PL;
    // v_i = X_LP v_p + S q̇_i ;  a_i = X_LP a_p + v_i × S q̇_i  (q̈ = 0, no gravity)
    MotionT& v_i = data.v[k];
    MotionT& a_i = data.a[k];
    v_i = joint.jointVelocity(v[i]);
    if (p >= 0) v_i += X_PL.actInverse(data.v[static_cast<std::size_t>(p)]);
    a_i = joint.crossJointVelocity(v_i, v[i]);
    if (p >= 0) a_i += X_PL.actInverse(data.a[static_cast<std::size_t>(p)]);
    // With gravity: a_i − g, where −g in link i is [R_0Lᵀ (−g); 0].
    MotionT& a_g = data.a_gravity[k];
    a_g = a_i;
    a_g.linear().noalias() += data.X_0L[k].rotation().transpose() * minus_g;
    const auto& I = model.link(i).inertia;
    data.f[k] = I * a_g + crossForce(v_i, I * v_i);
    data.S_0[k] = joint.motionSubspaceIn(data.X_0L[k]);
    data.Ic_0[k] = data.X_0L[k].act(I);
  }
  for (int i = model.nv() - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& joint = model.joint(i);
    const int p = joint.parent;
    data.tau[i] = joint.project(data.f[k]);
    if (p >= 0) {
      data.f[static_cast<std::size_t>(p)] += data.X_PL[k].act(data.f[k]);
      data.Ic_0[static_cast<std::size_t>(p)] += data.Ic_0[k];
    }
    // F = I^c_i S_i in frame 0; M_ji = S_jᵀ F for i and each ancestor j.
    const ForceTpl<Scalar> F = data.Ic_0[k] * data.S_0[k];
    data.M(i, i) = F.dot(data.S_0[k]);
    for (int j = model.joint(i).parent; j >= 0; j = model.joint(j).parent) {
      data.M(j, i) = data.M(i, j) = F.dot(data.S_0[static_cast<std::size_t>(j)]);
    }
  }
}

template void computeAllTerms<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                      const ConstVectorRef<double>&);

}  // namespace coopdyn
