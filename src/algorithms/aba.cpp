#include "common/scalar_eigen.hpp"

#include "algorithms/ground_frame.hpp"
#include "algorithms/joint_placements.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"

namespace coopdyn {

// Featherstone's table 7.1 in the coordinates of frame 0 (spatial vectors about its origin): each
// link's inertia is moved to frame 0 once, and then neither the articulated inertias nor the
// bias forces need a transform on their way to the root.
template <typename Scalar>
COOPDYN_MULTIVERSIONED const typename RobotModelTpl<Scalar>::VectorX& aba(const RobotModelTpl<Scalar>& model,
                                                                          RobotDataTpl<Scalar>& data,
                                                                          const ConstVectorRef<Scalar>& q,
                                                                          const ConstVectorRef<Scalar>& v,
                                                                          const ConstVectorRef<Scalar>& tau) {
  using MotionT = MotionTpl<Scalar>;
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  demandJointVector(model, tau, "tau");
  if (model.isMassless()) {
    throw ContractError("robot '" + model.name() +
                        "' is massless (its link inertias are neglected): forward dynamics is undefined; "
                        "use kinematics or inverse dynamics, or give the links mass");
  }
  // Pass 1: X_0L, S in frame 0, v_i = v_p + S q̇_i, c_i = v_i × S q̇_i, IA_i = I_i, pA_i = v_i ×* I_i v_i.
  placeJoints(model, data, q);
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    data.c_0[k] = propagateGroundFrameVelocity(model, data, i, v[i]);
    const InertiaTpl<Scalar> I_0 = data.X_0L[k].act(model.link(i).inertia);
    data.IA[k] = ArticulatedInertiaTpl<Scalar>(I_0);
    data.pA[k] = crossForce(data.v_0[k], I_0 * data.v_0[k]);
  }
  // Pass 2, from the leaves: U = IA S, D = Sᵀ U, u = τ − Sᵀ pA;
  // Ia = IA − U Uᵀ / D ;  IA_p += Ia ;  pA_p += pA + Ia c + U u / D.
  for (int i = model.nv() - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    data.U[k] = data.IA[k] * data.S_0[k];
    data.joint_inertia[i] = data.U[k].dot(data.S_0[k]);
    data.u[i] = tau[i] - data.pA[k].dot(data.S_0[k]);
    if (!(data.joint_inertia[i] > Scalar(0))) {
      throw NumericalError("robot '" + model.name() + "': joint '" + model.joint(i).name +
                           "' moves no inertia, so its acceleration is undefined");
    }
    const int p = model.joint(i).parent;
    if (p < 0) continue;
    const auto pk = static_cast<std::size_t>(p);
    const Scalar D_inverse = Scalar(1) / data.joint_inertia[i];
    data.IA[k].subtractOuterProduct(data.U[k], D_inverse);
    data.IA[pk] += data.IA[k];
    data.pA[pk] += data.pA[k] + data.IA[k] * data.c_0[k] + data.U[k] * (data.u[i] * D_inverse);
  }
  // Pass 3, from the root: a_i = a_p + c_i (a_0 = −g), q̈_i = (u_i − U_iᵀ a_i) / D_i, a_i += S q̈_i.
  const MotionT a_base(-model.gravity(), MotionT::Vector3::Zero());
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.joint(i).parent;
    data.a_0[k] = (p < 0 ? a_base : data.a_0[static_cast<std::size_t>(p)]) + data.c_0[k];
    data.ddq[i] = (data.u[i] - data.U[k].dot(data.a_0[k])) / data.joint_inertia[i];
    data.a_0[k] += data.S_0[k] * data.ddq[i];
  }
  return data.ddq;
}

template const Eigen::VectorXd& aba<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                            const ConstVectorRef<double>&, const ConstVectorRef<double>&);

}  // namespace coopdyn
