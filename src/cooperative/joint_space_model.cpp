#include "coopdyn/cooperative/joint_space_model.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"

namespace coopdyn {

namespace {

// Y = M_o V̇ + h_o with V̇ = Φᵀ (A q̈ + γ); F = Φ Y + Ψ e.
void completeSolution(const CooperativeModel& model, const JointSpaceClosedChain& chain, JointSpaceSolution& s) {
  const Eigen::VectorXd dV = chain.parametrization.Phi.transpose() * (chain.A * s.ddq + chain.gamma);
  const Eigen::VectorXd Y = chain.M_o * dV + chain.h_o;
  s.F = chain.parametrization.Phi * Y + chain.parametrization.Psi * s.e;
  s.dV_WC = model.fromObjectComponents(dV);
}

}  // namespace

JointSpaceClosedChain jointSpaceClosedChain(const CooperativeModel& model, CooperativeData& data,
                                            const CooperativeState& state, InternalForceChoice choice,
                                            const ConstraintStabilization& stabilization) {
  updateClosedChainTerms(model, data, state);
  JointSpaceClosedChain chain;
  chain.parametrization = internalForceParametrization(data.W, choice);
  const auto& Phi = chain.parametrization.Phi;
  const auto& Psi = chain.parametrization.Psi;
  chain.M_o = model.objectBlock(data.M_o);
  chain.h_o = model.objectComponents(data.h_o);
  chain.A = data.A;
  chain.gamma = -constraintAccelerationTarget(data, stabilization);
  const Eigen::MatrixXd PhiT_A = Phi.transpose() * data.A;  // d × N: V = Φᵀ A q̇
  chain.closed_chain_inertia = data.M + PhiT_A.transpose() * chain.M_o * PhiT_A;
  chain.b = data.h + PhiT_A.transpose() * (chain.M_o * (Phi.transpose() * chain.gamma) + chain.h_o);
  chain.A_e = Psi.transpose() * data.A;
  chain.c = Psi.transpose() * chain.gamma;
  return chain;
}

Eigen::MatrixXd JointSpaceClosedChain::projector() const {
  // Λ_A = 1 − A_eᵀ (A_e D⁻¹ A_eᵀ)⁻¹ A_e D⁻¹ with D the closed chain's inertia.
  const auto D = closed_chain_inertia.ldlt();
  const Eigen::MatrixXd S = A_e * D.solve(A_e.transpose());
  const Eigen::MatrixXd Dinv = D.solve(Eigen::MatrixXd::Identity(closed_chain_inertia.rows(), closed_chain_inertia.cols()));
  return Eigen::MatrixXd::Identity(closed_chain_inertia.rows(), closed_chain_inertia.cols()) -
         A_e.transpose() * S.ldlt().solve(A_e * Dinv);
}

JointSpaceSolution jointSpaceKktForwardDynamics(const CooperativeModel& model, const JointSpaceClosedChain& chain,
                                                const Eigen::VectorXd& tau) {
  const int N = static_cast<int>(chain.closed_chain_inertia.rows()), m = static_cast<int>(chain.A_e.rows());
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(N + m, N + m);
  kkt.topLeftCorner(N, N) = chain.closed_chain_inertia;
  kkt.topRightCorner(N, m) = chain.A_e.transpose();
  kkt.bottomLeftCorner(m, N) = chain.A_e;
  Eigen::VectorXd rhs(N + m);
  rhs << tau - chain.b, -chain.c;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
  if (!lu.isInvertible()) {
    throw NumericalError("the joint-space KKT matrix (4.48) is singular: a robot is at a singular configuration");
  }
  const Eigen::VectorXd x = lu.solve(rhs);
  JointSpaceSolution s;
  s.ddq = x.head(N);
  s.e = x.tail(m);
  completeSolution(model, chain, s);
  return s;
}

JointSpaceSolution reducedOrderForwardDynamics(const CooperativeModel& model, const JointSpaceClosedChain& chain,
                                               const Eigen::VectorXd& tau) {
  const int N = static_cast<int>(chain.closed_chain_inertia.rows()), m = static_cast<int>(chain.A_e.rows());
  // U = [A_e; Γᵀ] with Γ an orthonormal basis of null(A_e): U⁻¹ = [T, Γ], T = A_e⁺ (4.52–4.55).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(chain.A_e, Eigen::ComputeFullV | Eigen::ComputeThinU);
  const auto& sigma = svd.singularValues();
  if (m > 0 && sigma[m - 1] <= 1e-10 * std::max(1.0, sigma[0])) {
    throw NumericalError("the closure constraints lose rank: a robot is at a singular configuration");
  }
  const Eigen::MatrixXd Gamma = svd.matrixV().rightCols(N - m);
  const Eigen::MatrixXd T = svd.matrixV().leftCols(m) * sigma.head(m).cwiseInverse().asDiagonal() *
                            svd.matrixU().leftCols(m).transpose();
  // Pseudo-accelerations w: (Γᵀ D Γ) w = Γᵀ (τ − b + D T c)  (4.64)
  const Eigen::VectorXd particular = -T * chain.c;
  const Eigen::MatrixXd reduced_inertia = Gamma.transpose() * chain.closed_chain_inertia * Gamma;
  const Eigen::VectorXd w =
      reduced_inertia.llt().solve(Gamma.transpose() * (tau - chain.b - chain.closed_chain_inertia * particular));
  JointSpaceSolution s;
  s.ddq = Gamma * w + particular;
  // Internal forces from the joint-space balance A_eᵀ e = τ − b − D q̈  (4.65)
  s.e = T.transpose() * (tau - chain.b - chain.closed_chain_inertia * s.ddq);
  completeSolution(model, chain, s);
  return s;
}

}  // namespace coopdyn
