#include "common/scalar_eigen.hpp"

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/kinematics.hpp"

namespace coopdyn {

// T = Σ ½ v_iᵀ I_i v_i, each in its link frame.
template <typename Scalar>
Scalar kineticEnergy(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                     const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v) {
  forwardKinematics(model, data, q, v);
  Scalar energy = 0;
  for (int i = 0; i < model.nv(); ++i) energy += model.link(i).inertia.kineticEnergy(data.v[static_cast<std::size_t>(i)]);
  return energy;
}

// U = −Σ m_i gᵀ c_i, c_i the centre of mass of link i in frame 0.
template <typename Scalar>
Scalar potentialEnergy(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q) {
  forwardKinematics(model, data, q);
  Scalar energy = 0;
  for (int i = 0; i < model.nv(); ++i) {
    const auto& inertia = model.link(i).inertia;
    energy -= inertia.mass() * model.gravity().dot(data.X_0L[static_cast<std::size_t>(i)].transformPoint(inertia.com()));
  }
  return energy;
}

template double kineticEnergy<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                      const ConstVectorRef<double>&);
template double potentialEnergy<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&);

}  // namespace coopdyn
