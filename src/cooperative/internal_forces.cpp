#include "coopdyn/cooperative/internal_forces.hpp"

#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"
#include "coopdyn/cooperative/closed_chain_dynamics.hpp"

namespace coopdyn {

const char* internalForceChoiceName(InternalForceChoice choice) {
  switch (choice) {
    case InternalForceChoice::kOrthogonal:
      return "orthogonal";
    case InternalForceChoice::kMasterSlave:
      return "master_slave";
    case InternalForceChoice::kWeighted:
      return "weighted";
  }
  return "?";
}

InternalForceChoice internalForceChoiceFromName(const std::string& name) {
  for (auto choice : {InternalForceChoice::kOrthogonal, InternalForceChoice::kMasterSlave, InternalForceChoice::kWeighted}) {
    if (name == internalForceChoiceName(choice)) return choice;
  }
  throw InputError("unknown internal-force parametrization '" + name + "': expected orthogonal, master_slave or weighted");
}

namespace {

// Orthonormal basis of null(W) (K × (K − d)); throws when W loses rank.
Eigen::MatrixXd nullSpaceBasis(const Eigen::MatrixXd& W) {
  const AffineFamily internal = affineFamily(W, Eigen::VectorXd::Zero(W.rows()));
  const int d = static_cast<int>(W.rows());
  if (internal.rank < d) {
    throw NumericalError("the grasp matrix W has rank below " + std::to_string(d) + " (" +
                         std::to_string(internal.rank) + "): the grasps cannot resist every wrench on the object");
  }
  return internal.null_space;
}

}  // namespace

InternalForceParametrization internalForceParametrization(const Eigen::MatrixXd& W, InternalForceChoice choice,
                                                          const Eigen::MatrixXd& weight) {
  const int d = static_cast<int>(W.rows()), K = static_cast<int>(W.cols()), m = K - d;
  const Eigen::MatrixXd N = nullSpaceBasis(W);
  InternalForceParametrization p;
  switch (choice) {
    case InternalForceChoice::kOrthogonal:
      p.M_e = N.transpose();
      break;
    case InternalForceChoice::kMasterSlave:
      p.M_e = Eigen::MatrixXd::Zero(m, K);
      p.M_e.rightCols(m).setIdentity();
      break;
    case InternalForceChoice::kWeighted: {
      if (weight.rows() != K || weight.cols() != K) {
        throw InputError(expectedGot("weight of the weighted internal-force choice (rows = columns)", K, weight.rows()));
      }
      const Eigen::MatrixXd NtQ = N.transpose() * weight;
      p.M_e = (NtQ * N).ldlt().solve(NtQ);
      break;
    }
  }
  Eigen::MatrixXd stacked(K, K);
  stacked << W, p.M_e;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(stacked);
  if (!lu.isInvertible()) {
    throw NumericalError(std::string("[W; M_e] is singular for the ") + internalForceChoiceName(choice) +
                         " choice: the first grasp alone cannot carry the object");
  }
  const Eigen::MatrixXd inverse = lu.inverse();
  p.Phi = inverse.leftCols(d);
  p.Psi = inverse.rightCols(m);
  return p;
}

void updateLoadCarryingMap(const Eigen::MatrixXd& W, InternalForceChoice choice, const Eigen::MatrixXd& weight_inverse,
                           Eigen::MatrixXd& Phi) {
  using ObjectMatrix = CooperativeModel::ObjectMatrix;
  const Eigen::Index d = W.rows();
  COOPDYN_ASSERT(Phi.rows() == W.cols() && Phi.cols() == d);
  if (choice == InternalForceChoice::kMasterSlave) {
    // M_e = [0 1]: Φ = [W₁⁻¹; 0], W₁ the block of the first d components.
    Eigen::FullPivLU<ObjectMatrix> lu(W.leftCols(d));
    lu.setThreshold(kRankTolerance);
    if (!lu.isInvertible()) {
      throw NumericalError("the master/slave internal forces need the first grasp alone to carry the object");
    }
    Phi.setZero();
    Phi.topRows(d) = lu.inverse();
    return;
  }
  // Φ = Q⁻¹ Wᵀ (W Q⁻¹ Wᵀ)⁻¹, Q = 1 for the orthogonal choice.
  if (choice == InternalForceChoice::kWeighted) {
    Phi.noalias() = weight_inverse * W.transpose();
  } else {
    Phi = W.transpose();
  }
  const ObjectMatrix WQWt = W * Phi;
  const Eigen::LLT<ObjectMatrix> llt(WQWt);
  if (llt.info() != Eigen::Success) {
    throw NumericalError("the grasp matrix W has lost rank: the grasps cannot resist every wrench on the object");
  }
  llt.solveInPlace(Phi.transpose());
}

Eigen::VectorXd squeezeTowardsCentre(const CooperativeModel& model, double magnitude) {
  // At grasp i, |s| along the unit vector from G towards C in G's axes, on the grasp's wrench basis.
  Eigen::VectorXd squeeze = Eigen::VectorXd::Zero(model.numContactComponents());
  for (int i = 0; i < model.numRobots(); ++i) {
    const Transform& X_OG = model.grasp(i).X_OG;
    const Eigen::Vector3d towards_C = X_OG.rotation().transpose() * (model.object().com_O - X_OG.translation());
    const auto& B = model.wrenchBasis(i);
    squeeze.segment(model.contactOffset(i), B.cols()) = B.topRows<3>().transpose() * towards_C.normalized() * magnitude;
  }
  return squeeze;
}

InternalForceReport internalForceReport(const CooperativeModel& model, const CooperativeData& data,
                                        const Eigen::VectorXd& F) {
  const Eigen::MatrixXd& W = data.W;
  // Squeeze part: the projection of F onto null(W).
  const Eigen::VectorXd F_motion = W.transpose() * (W * W.transpose()).ldlt().solve(W * F);
  const Eigen::VectorXd F_squeeze = F - F_motion;
  const int L = model.numRobots();
  InternalForceReport report;
  for (int i = 0; i < L; ++i) {
    const Force w = contactWrench(model, data, F_squeeze, i);
    report.internal_force.push_back(w.linear());
    report.internal_moment.push_back(w.angular());
    report.max_internal_force = std::max(report.max_internal_force, w.linear().norm());
  }
  // Least-squares pairwise tensions: f_i = −Σ_j T_ij e_ij (e_ij the unit vector from i to j).
  const int pairs = L * (L - 1) / 2;
  if (pairs == 0) return report;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3 * L, pairs);
  Eigen::VectorXd f(3 * L);
  int column = 0;
  for (int i = 0; i < L; ++i) {
    f.segment<3>(3 * i) = report.internal_force[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < L; ++j, ++column) {
      const Eigen::Vector3d line =
          data.X_WG[static_cast<std::size_t>(j)].translation() - data.X_WG[static_cast<std::size_t>(i)].translation();
      const Eigen::Vector3d e = line.norm() > 0 ? Eigen::Vector3d(line.normalized()) : Eigen::Vector3d::Zero();
      G.block<3, 1>(3 * i, column) = -e;
      G.block<3, 1>(3 * j, column) = e;
      InternalForceReport::Pair pair;
      pair.first = i;
      pair.second = j;
      pair.twist = 0.5 * (report.internal_moment[static_cast<std::size_t>(j)] -
                          report.internal_moment[static_cast<std::size_t>(i)]).dot(e);
      report.pairs.push_back(pair);
    }
  }
  const Eigen::VectorXd tension = G.completeOrthogonalDecomposition().solve(f);
  for (int p = 0; p < pairs; ++p) report.pairs[static_cast<std::size_t>(p)].tension = tension[p];
  report.tension_residual = (G * tension - f).norm();
  return report;
}

}  // namespace coopdyn
