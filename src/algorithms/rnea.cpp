#include "common/scalar_eigen.hpp"

#include <vector>

#include "coopdyn/algorithms/dynamics.hpp"
#include "algorithms/joint_placements.hpp"
#include "coopdyn/common/error.hpp"

namespace coopdyn {

namespace {

// Featherstone's table 5.1. Gravity enters as a fictitious base acceleration a_0 = −g; q̇ and q̈
// may be absent (zero), and so may the external wrenches.
template <typename Scalar>
COOPDYN_MULTIVERSIONED void rneaPass(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                     const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>* v,
                                     const ConstVectorRef<Scalar>* a, const std::vector<ForceTpl<Scalar>>* f_ext) {
  using MotionT = MotionTpl<Scalar>;
  const MotionT a_base(-model.gravity(), MotionT::Vector3::Zero());
  placeJoints(model, data, q);
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& joint = model.joint(i);
    const int p = joint.parent;
    const auto& X_PL = data.X_PL[k];
    MotionT& v_i = data.v[k];
    MotionT& a_i = data.a_gravity[k];
    const Scalar qd = v ? (*v)[i] : Scalar(0);
    const Scalar qdd = a ? (*a)[i] : Scalar(0);
    // v_i = X_LP v_p + S q̇_i ;  a_i = X_LP a_p + S q̈_i + v_i × S q̇_i
    visitJointType(joint.type, [&](auto tag) {
      using Axis = JointAxis<Scalar, tag.value>;
      v_i = p >= 0 ? X_PL.actInverse(data.v[static_cast<std::size_t>(p)]) : MotionT::Zero();
      Axis::addTo(v_i, qd);
      a_i = X_PL.actInverse(p < 0 ? a_base : data.a_gravity[static_cast<std::size_t>(p)]);
      Axis::addTo(a_i, qdd);
      a_i += Axis::cross(v_i, qd);
    });
    // f_i = I_i a_i + v_i ×* I_i v_i − f_ext,i
    const auto& I = model.link(i).inertia;
    data.f[k] = I * a_i + crossForce(v_i, I * v_i);
    if (f_ext) data.f[k] -= (*f_ext)[k];
  }
  // τ_i = Sᵀ f_i ;  f_p += X_PL f_i
  for (int i = model.nv() - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& joint = model.joint(i);
    data.tau[i] = joint.project(data.f[k]);
    const int p = joint.parent;
    if (p >= 0) data.f[static_cast<std::size_t>(p)] += data.X_PL[k].act(data.f[k]);
  }
}

}  // namespace

template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& rnea(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                    const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                                                    const ConstVectorRef<Scalar>& a) {
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  demandJointVector(model, a, "a");
  rneaPass<Scalar>(model, data, q, &v, &a, nullptr);
  return data.tau;
}

template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& rnea(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                    const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                                                    const ConstVectorRef<Scalar>& a,
                                                    const std::vector<ForceTpl<Scalar>>& f_ext) {
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  demandJointVector(model, a, "a");
  if (static_cast<int>(f_ext.size()) != model.nv()) {
    throw ContractError(expectedGot("external wrenches of robot '" + model.name() + "' (one per link)", model.nv(),
                                    static_cast<long>(f_ext.size())));
  }
  rneaPass<Scalar>(model, data, q, &v, &a, &f_ext);
  return data.tau;
}

template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& nonLinearEffects(const RobotModelTpl<Scalar>& model,
                                                                RobotDataTpl<Scalar>& data,
                                                                const ConstVectorRef<Scalar>& q,
                                                                const ConstVectorRef<Scalar>& v) {
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  rneaPass<Scalar>(model, data, q, &v, nullptr, nullptr);
  return data.tau;
}

template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& gravityTorques(const RobotModelTpl<Scalar>& model,
                                                              RobotDataTpl<Scalar>& data,
                                                              const ConstVectorRef<Scalar>& q) {
  demandJointVector(model, q, "q");
  rneaPass<Scalar>(model, data, q, nullptr, nullptr, nullptr);
  return data.tau;
}

template const Eigen::VectorXd& rnea<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                             const ConstVectorRef<double>&, const ConstVectorRef<double>&);
template const Eigen::VectorXd& rnea<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                             const ConstVectorRef<double>&, const ConstVectorRef<double>&,
                                             const std::vector<Force>&);
template const Eigen::VectorXd& nonLinearEffects<double>(const RobotModel&, RobotData&,
                                                         const ConstVectorRef<double>&,
                                                         const ConstVectorRef<double>&);
template const Eigen::VectorXd& gravityTorques<double>(const RobotModel&, RobotData&,
                                                       const ConstVectorRef<double>&);

}  // namespace coopdyn
