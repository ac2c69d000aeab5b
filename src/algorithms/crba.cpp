#include "common/scalar_eigen.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "algorithms/joint_placements.hpp"

namespace coopdyn {

// Featherstone's table 6.2: composite inertias from the leaves, then the force F = I^c_i S_i
// carried up to every ancestor j gives M_ji = S_jᵀ F.
template <typename Scalar>
COOPDYN_MULTIVERSIONED const typename RobotDataTpl<Scalar>::MatrixX& crba(const RobotModelTpl<Scalar>& model,
                                                                          RobotDataTpl<Scalar>& data,
                                                                          const ConstVectorRef<Scalar>& q) {
  demandJointVector(model, q, "q");
  placeJoints(model, data, q);
  for (int i = 0; i < model.nv(); ++i) data.Ic[static_cast<std::size_t>(i)] = model.link(i).inertia;
  for (int i = model.nv() - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.joint(i).parent;
    if (p >= 0) data.Ic[static_cast<std::size_t>(p)] += data.X_PL[k].act(data.Ic[k]);
    ForceTpl<Scalar> F = data.Ic[k] * data.S[k];
    data.M(i, i) = F.dot(data.S[k]);
    for (int j = i; model.joint(j).parent >= 0;) {
      F = data.X_PL[static_cast<std::size_t>(j)].act(F);
      j = model.joint(j).parent;
      data.M(j, i) = data.M(i, j) = F.dot(data.S[static_cast<std::size_t>(j)]);
    }
  }
  return data.M;
}

template const Eigen::MatrixXd& crba<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&);

}  // namespace coopdyn
