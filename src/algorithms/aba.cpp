#include <cmath>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"

namespace coopdyn {

// Featherstone's table 7.1, in link coordinates. data.a holds the bias c_i = v_i × S q̇_i
// between passes 1 and 3, then the link accelerations (gravity included as a_0 = −g).
template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& aba(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                   const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                                                   const ConstVectorRef<Scalar>& tau) {
  using MotionT = MotionTpl<Scalar>;
  using Matrix6 = typename RobotDataTpl<Scalar>::Matrix6;
  using Vector6 = typename RobotDataTpl<Scalar>::Vector6;
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  demandJointVector(model, tau, "tau");
  if (model.isMassless()) {
    throw ContractError("robot '" + model.name() +
                        "' is massless (its link inertias are neglected): forward dynamics is undefined; "
                        "use kinematics or inverse dynamics, or give the links mass");
  }
  // Pass 1: velocities, bias accelerations c_i, and IA_i = I_i, pA_i = v_i ×* I_i v_i.
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& joint = model.joint(i);
    const int p = joint.parent;
    data.X_PL[k] = joint.placement(q[i]);
    const MotionT v_joint = data.S[k] * v[i];
    data.v[k] = p < 0 ? v_joint : data.X_PL[k].actInverse(data.v[static_cast<std::size_t>(p)]) + v_joint;
    data.a[k] = data.v[k].cross(v_joint);
    const auto& I = model.link(i).inertia;
    data.IA[k] = I.matrix();
    data.pA[k] = crossForce(data.v[k], I * data.v[k]);
  }
  // Pass 2: articulated inertias from the leaves.
  for (int i = model.nv() - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector6 S = data.S[k].toVector();
    data.U[k] = data.IA[k] * S;
    data.D[i] = S.dot(data.U[k]);
    data.u[i] = tau[i] - data.pA[k].dot(data.S[k]);
    if (!(data.D[i] > Scalar(0))) {
      throw NumericalError("robot '" + model.name() + "': joint '" + model.joint(i).name +
                           "' moves no inertia, so its acceleration is undefined");
    }
    const int p = model.joint(i).parent;
    if (p < 0) continue;
    // Ia = IA − U Uᵀ / D ;  pa = pA + Ia c + U u / D ;  IA_p += X* Ia X⁻¹, pA_p += X* pa
    const Matrix6 Ia = data.IA[k] - data.U[k] * data.U[k].transpose() / data.D[i];
    const Vector6 pa = data.pA[k].toVector() + Ia * data.a[k].toVector() + data.U[k] * (data.u[i] / data.D[i]);
    data.IA[static_cast<std::size_t>(p)] += data.X_PL[k].actOnInertiaMatrix(Ia);
    data.pA[static_cast<std::size_t>(p)] += data.X_PL[k].act(ForceTpl<Scalar>::FromVector(pa));
  }
  // Pass 3: accelerations from the root: a_i = X_LP a_p + c_i, q̈_i = (u_i − U_iᵀ a_i)/D_i.
  const MotionT a_base(-model.gravity(), MotionT::Vector3::Zero());
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.joint(i).parent;
    data.a[k] += data.X_PL[k].actInverse(p < 0 ? a_base : data.a[static_cast<std::size_t>(p)]);
    data.ddq[i] = (data.u[i] - data.U[k].dot(data.a[k].toVector())) / data.D[i];
    data.a[k] += data.S[k] * data.ddq[i];
  }
  return data.ddq;
}

template const Eigen::VectorXd& aba<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                            const ConstVectorRef<double>&, const ConstVectorRef<double>&);

}  // namespace coopdyn
