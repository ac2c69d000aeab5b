#include "coopdyn/cooperative/cooperative_data.hpp"

#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"

namespace coopdyn {

// The star solve of forward dynamics factorizes mass matrices and contact inertias: positive
// definite under the pivot policy's kPositiveDefiniteTolerance (common/numerics.hpp).
CooperativeData::CooperativeData(const CooperativeModel& model) : star(model, kPositiveDefiniteTolerance) {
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
  free_joint_force = Eigen::VectorXd::Zero(N);
  contact_bias = Eigen::VectorXd::Zero(K);
  holding_contact_force = Eigen::VectorXd::Zero(K);
}

void demandDataFor(const CooperativeModel& model, const CooperativeData& data) {
  bool made_for = data.robot.size() == static_cast<std::size_t>(model.numRobots()) && data.A.rows() == model.numContactComponents() &&
                  data.A.cols() == model.nv() && data.W.rows() == model.objectDof();
  for (int i = 0; made_for && i < model.numRobots(); ++i) {
    made_for = data.robot[static_cast<std::size_t>(i)].model_tree_id == model.robot(i).model.kinematicTreeId();
  }
  if (!made_for) {
    throw ContractError("a CooperativeData made for another cooperative model was passed (make one with "
                        "CooperativeData(model))");
  }
}

}  // namespace coopdyn
