#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn {

CooperativeData::CooperativeData(const CooperativeModel& model) {
  const int N = model.nv(), K = model.numContactComponents(), d = model.objectDof();
  const auto L = static_cast<std::size_t>(model.numRobots());
  robot.reserve(L);
  for (std::size_t i = 0; i < L; ++i) robot.emplace_back(model.robot(static_cast<int>(i)).model);
  X_WE.resize(L);
  X_WG.resize(L);
  r_CG.assign(L, Eigen::Vector3d::Zero());
  closure_error.assign(L, Vector6::Zero());
  V_E.assign(L, Vector6::Zero());
  W_full = Eigen::MatrixXd::Zero(6, K);
  W = Eigen::MatrixXd::Zero(d, K);
  A = Eigen::MatrixXd::Zero(K, N);
  gamma = Eigen::VectorXd::Zero(K);
  constraint_velocity = Eigen::VectorXd::Zero(K);
  constraint_position = Eigen::VectorXd::Zero(K);
  M = Eigen::MatrixXd::Zero(N, N);
  h = Eigen::VectorXd::Zero(N);
  M_o.setZero();
  h_o.setZero();
  ddq = Eigen::VectorXd::Zero(N);
  dV_WC.setZero();
  F = Eigen::VectorXd::Zero(K);
  for (std::size_t i = 0; i < L; ++i) {
    const int n = model.robot(static_cast<int>(i)).model.nv();
    const int k = model.contactDimension(static_cast<int>(i));
    mass_factor.push_back(Eigen::MatrixXd::Zero(n, n));
    Minv_At.push_back(Eigen::MatrixXd::Zero(n, k));
    contact_factor.push_back(SmallMatrix::Zero(k, k));
    Sinv_free_acceleration.push_back(SmallVector::Zero(k));
    Sinv_Wt.push_back(SmallMatrix::Zero(k, d));
    Ainv_Wt.push_back(Matrix6::Zero());
    Ainv_bias.push_back(Vector6::Zero());
  }
  contact_bias = Eigen::VectorXd::Zero(K);
  joint_scratch = Eigen::VectorXd::Zero(N);
  contact_scratch = Eigen::VectorXd::Zero(K);
}

}  // namespace coopdyn
