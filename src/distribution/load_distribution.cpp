#include "coopdyn/distribution/load_distribution.hpp"

#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"

namespace coopdyn {

// The weighted contact matrices A_i W_τ² A_iᵀ of the distribution count as singular a little
// sooner than forward dynamics' mass matrices: below kPivotTolerance of their largest pivot.
LoadDistributionData::LoadDistributionData(const CooperativeModel& model) : star(model, kPivotTolerance) {
  const int N = model.nv(), K = model.numContactComponents(), d = model.objectDof();
  D = Eigen::VectorXd::Zero(N);
  P = ObjectVector::Zero(d);
  tau = Eigen::VectorXd::Zero(N);
  F = Eigen::VectorXd::Zero(K);
  joint_metric = Eigen::MatrixXd::Zero(N, N);
}

void updateDynamicLoads(const CooperativeModel& model, CooperativeData& cdata, LoadDistributionData& ddata,
                        const ClosedChainMotion& motion) {
  const CooperativeState& state = motion.state;
  demandDataFor(model, cdata);
  COOPDYN_DEMAND(ddata.star.madeFor(model) && ddata.D.size() == model.nv(),
                 "a LoadDistributionData made for another cooperative model was passed");
  COOPDYN_DEMAND(state.q.size() == model.nv() && state.v.size() == model.nv() && motion.ddq.size() == model.nv(),
                 expectedGot("joint motion of the cooperative system (size)", model.nv(), state.q.size()));
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    RobotData& rd = cdata.robot[static_cast<std::size_t>(i)];
    const int n = robot.model.nv(), offset = model.jointOffset(i);
    const auto q = state.q.segment(offset, n), v = state.v.segment(offset, n);
    // D_i = M_i q̈_i + C_i q̇_i + g_i  (Zhao eq. 2 with F_i = 0); RNEA leaves X_PL and v.
    ddata.D.segment(offset, n) = rnea(robot.model, rd, q, v, motion.ddq.segment(offset, n));
    updateLinkPlacements(robot.model, rd);
  }
  updateGraspMatrices(model, cdata, state);
  // P = M_o V̇ + h_o at C, world axes: [m (a_C − g); I α + ω × I ω]
  const auto& object = model.object();
  const Eigen::Matrix3d& R = state.X_WO.rotation();
  const Eigen::Matrix3d I_W = R * object.inertia_C * R.transpose();
  const Eigen::Vector3d& omega = state.V_WC.angular();
  Eigen::Matrix<double, 6, 1> P;
  P << object.mass * (motion.dV_WC.head<3>() - model.gravity()),
      I_W * motion.dV_WC.tail<3>() + omega.cross(I_W * omega);
  ddata.P = model.objectComponents(P);
}

Eigen::VectorXd minimumPowerWeights(const Eigen::VectorXd& v, double rest) {
  const double largest = v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
  if (!(largest > rest)) return Eigen::VectorXd::Zero(v.size());
  return v.cwiseAbs() / largest;
}

namespace {

void demandWeights(const CooperativeModel& model, const Eigen::VectorXd& weights) {
  COOPDYN_DEMAND(weights.size() == model.nv(), expectedGot("joint weights (size)", model.nv(), weights.size()));
  COOPDYN_DEMAND(weights.allFinite() && (weights.array() >= 0).all(), "joint weights must be finite and ≥ 0");
}

// τ = D + Aᵀ F.
void torquesFromContactWrenches(const CooperativeData& cdata, LoadDistributionData& ddata) {
  ddata.tau = ddata.D;
  ddata.tau.noalias() += cdata.A.transpose() * ddata.F;
}

using ObjectMatrix = CooperativeModel::ObjectMatrix;
using ObjectVector = CooperativeModel::ObjectVector;

[[noreturn]] void throwStarFailure(const CooperativeModel& model, const StarElimination::Outcome& outcome) {
  if (outcome.failure == StarElimination::Failure::kObjectSystemSingular) {
    throw NumericalError("the grasps cannot exert every wrench the object needs (the grasp matrix loses rank)");
  }
  if (outcome.failure == StarElimination::Failure::kTermsNotFinite) {
    throw NumericalError("robot '" + model.robot(outcome.robot).name +
                         "': its weights, contact Jacobian or required torques are not finite at this state");
  }
  throw NumericalError("robot '" + model.robot(outcome.robot).name +
                       "': its joint torques do not determine its contact wrench (singular configuration or "
                       "too few joints for its grasp)");
}

}  // namespace

void distributeLoad(const CooperativeModel& model, const CooperativeData& cdata, LoadDistributionData& ddata,
                    const Eigen::VectorXd& weights) {
  demandWeights(model, weights);
  COOPDYN_DEMAND((weights.array() > 0).all(), "the star-structured solve needs positive weights "
                                              "(distributeLoadLexicographic takes any ≥ 0)");
  COOPDYN_DEMAND(model.numActuated() == model.nv(), "the star-structured solve has no passive joints "
                                          "(distributeLoadLexicographic handles them)");
  // The star solve (star_elimination.hpp) with Q_i = W_τ,i⁻², r = D, b = 0: G_i = H_i, g_i = a_i,
  // x = λ and F_i = −G_i⁻¹ (g_i − W_iᵀ λ).
  ddata.joint_metric.diagonal() = weights.cwiseAbs2().cwiseInverse();
  const int d = model.objectDof();
  ObjectMatrix system = ObjectMatrix::Zero(d, d);
  ObjectVector lambda = ddata.P;
  const StarElimination::Outcome outcome =
      ddata.star.solve(model, cdata, ddata.joint_metric, ddata.D, nullptr, system, lambda);
  if (!outcome.ok()) throwStarFailure(model, outcome);
  ddata.star.recover(model, cdata, lambda, ddata.F, nullptr);
  ddata.F = -ddata.F;
  torquesFromContactWrenches(cdata, ddata);
}

LexicographicInfo distributeLoadLexicographic(const CooperativeModel& model, const CooperativeData& cdata,
                                              LoadDistributionData& ddata, const Eigen::VectorXd& weights,
                                              double criterion_tolerance) {
  COOPDYN_DEMAND(criterion_tolerance > 0 && criterion_tolerance < 1, "criterion tolerance must be in (0, 1)");
  demandWeights(model, weights);
  const int K = model.numContactComponents(), d = model.objectDof();
  const std::vector<int> passive = model.passiveJoints();
  const int np = static_cast<int>(passive.size());
  // Equalities on F: W F = P and (D + Aᵀ F)_p = 0.
  Eigen::MatrixXd C(d + np, K);
  Eigen::VectorXd c(d + np);
  C.topRows(d) = cdata.W;
  c.head(d) = ddata.P;
  for (int p = 0; p < np; ++p) {
    C.row(d + p) = cdata.A.col(passive[static_cast<std::size_t>(p)]).transpose();
    c[d + p] = -ddata.D[passive[static_cast<std::size_t>(p)]];
  }
  // F = F₀ + Z y with C F₀ = c in the least-squares sense.
  const AffineFamily equalities = affineFamily(C, c);
  const Eigen::VectorXd& F0 = equalities.particular;
  const Eigen::MatrixXd& Z = equalities.null_space;
  const Eigen::VectorXd residual = C * F0 - c;
  const double scale = std::max({1.0, c.cwiseAbs().maxCoeff(), ddata.D.cwiseAbs().maxCoeff()});
  LexicographicInfo info;
  info.family_dimension = static_cast<int>(Z.cols());
  if (residual.norm() > 1e-8 * scale) {
    std::ostringstream message;
    message << "no joint torques realise this motion: ";
    if (residual.head(d).norm() > 1e-8 * scale) {
      message << "the grasps cannot exert the object's load (residual " << residual.head(d).norm() << ")";
    } else {
      int worst = 0;
      residual.tail(np).cwiseAbs().maxCoeff(&worst);
      message << model.jointName(passive[static_cast<std::size_t>(worst)])
              << " is passive but would need a torque of " << residual[d + worst];
    }
    throw NumericalError(message.str());
  }
  // τ(y) = τ₀ + T y over the family F = F₀ + Z y.
  ddata.F = F0;
  torquesFromContactWrenches(cdata, ddata);
  const Eigen::VectorXd tau0 = ddata.tau;
  const Eigen::MatrixXd T = cdata.A.transpose() * Z;
  // Level 1: min ‖diag(w) (τ₀ + T y)‖²  →  y = y₁ + Z₁ u, the family of diag(w) T y = −diag(w) τ₀
  // with the criterion's near-degenerate directions (below δ) in Z₁.
  const AffineFamily level_one = affineFamily(weights.asDiagonal() * T, -(weights.asDiagonal() * tau0), criterion_tolerance);
  const Eigen::MatrixXd& Z1 = level_one.null_space;
  info.left_to_level_two = static_cast<int>(Z1.cols());
  Eigen::VectorXd y = level_one.particular;
  if (Z1.cols() > 0) {
    // Level 2: min ‖τ₁ + T Z₁ u‖² with τ₁ = τ₀ + T y₁, then the least ‖u‖.
    y += Z1 * affineFamily(T * Z1, -(tau0 + T * y)).particular;
  }
  if (Z.cols() > 0) ddata.F = F0 + Z * y;
  torquesFromContactWrenches(cdata, ddata);
  for (const int p : passive) ddata.tau[p] = 0;
  Eigen::VectorXd check(d + np);
  check.head(d) = cdata.W * ddata.F - ddata.P;
  for (int p = 0; p < np; ++p) check[d + p] = (ddata.D + cdata.A.transpose() * ddata.F)[passive[static_cast<std::size_t>(p)]];
  info.equality_residual = check.norm();
  return info;
}

void distributeLoadClosedForm(const CooperativeModel& model, const CooperativeData& cdata,
                              LoadDistributionData& ddata, const Eigen::VectorXd& weights, int lead) {
  demandWeights(model, weights);
  const int L = model.numRobots(), h = model.objectDof();
  COOPDYN_DEMAND(lead >= 0 && lead < L, "lead robot index out of range");
  for (int i = 0; i < L; ++i) {
    if (model.grasp(i).contact != ContactType::kRigid || model.robot(i).model.nv() != h ||
        model.robot(i).model.numActuated() != h) {
      throw ContractError("the paper's closed form needs rigid grasps and arms of exactly " + std::to_string(h) +
                          " actuated joints; robot '" + model.robot(i).name + "' is not one");
    }
  }
  using Matrix = Eigen::MatrixXd;
  auto A_of = [&](int i) { return Matrix(cdata.A.block(model.contactOffset(i), model.jointOffset(i), h, h)); };
  auto W_of = [&](int i) { return Matrix(cdata.W.middleCols(model.contactOffset(i), h)); };
  // J^u_q = W_lead⁻ᵀ A_lead (eq. 6 with q = θ_lead);  J^θi_q = A_i⁻¹ W_iᵀ J^u_q (eqs. 5–6).
  const Matrix J_u_q = W_of(lead).transpose().fullPivLu().solve(A_of(lead));
  std::vector<Matrix> J_theta_q(static_cast<std::size_t>(L));
  for (int i = 0; i < L; ++i) {
    const Eigen::FullPivLU<Matrix> lu(A_of(i));
    if (!lu.isInvertible()) {
      throw NumericalError("robot '" + model.robot(i).name + "' is at a singular configuration (eq. 5 needs J⁻¹)");
    }
    J_theta_q[static_cast<std::size_t>(i)] = lu.solve(W_of(i).transpose() * J_u_q);
  }
  // b = J^θ_qᵀ D + J^u_qᵀ P: the generalized force in q (eq. 7 with τ_K = 0).
  Eigen::VectorXd b = J_u_q.transpose() * ddata.P;
  for (int i = 0; i < L; ++i) {
    b += J_theta_q[static_cast<std::size_t>(i)].transpose() * ddata.D.segment(model.jointOffset(i), h);
  }
  // J_K: the non-generalized joints from q, (L − 1) h × h.
  Matrix J_K((L - 1) * h, h);
  Eigen::VectorXd w_K((L - 1) * h);
  for (int i = 0, row = 0; i < L; ++i) {
    if (i == lead) continue;
    J_K.middleRows(row, h) = J_theta_q[static_cast<std::size_t>(i)];
    w_K.segment(row, h) = weights.segment(model.jointOffset(i), h);
    row += h;
  }
  const Eigen::VectorXd w_q2 = weights.segment(model.jointOffset(lead), h).cwiseAbs2();
  // (J_K W_q² J_Kᵀ + W_K²) τ_K = J_K W_q² b   (eq. 13; eq. 10 with unit weights)
  Matrix normal = J_K * w_q2.asDiagonal() * J_K.transpose();
  normal.diagonal() += w_K.cwiseAbs2();
  const Eigen::LDLT<Matrix> ldlt(normal);
  const Eigen::VectorXd rhs = J_K * w_q2.asDiagonal() * b;
  const Eigen::VectorXd tau_K = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0) || !pivotsRegular(ldlt.vectorD()) ||
      !tau_K.allFinite()) {
    throw NumericalError("the closed form's weighted matrix J_K W_q² J_Kᵀ + W_K² is singular (weights zero where "
                         "the criterion leaves torques free); use the lexicographic solver");
  }
  // τ_q = b − J_Kᵀ τ_K  (eq. 7)
  ddata.tau.segment(model.jointOffset(lead), h) = b - J_K.transpose() * tau_K;
  for (int i = 0, row = 0; i < L; ++i) {
    if (i == lead) continue;
    ddata.tau.segment(model.jointOffset(i), h) = tau_K.segment(row, h);
    row += h;
  }
  // The contact wrenches these torques exert: A_iᵀ F_i = τ_i − D_i.
  for (int i = 0; i < L; ++i) {
    ddata.F.segment(model.contactOffset(i), h) =
        A_of(i).transpose().fullPivLu().solve(ddata.tau.segment(model.jointOffset(i), h) -
                                              ddata.D.segment(model.jointOffset(i), h));
  }
}

void carryAlone(const CooperativeModel& model, const CooperativeData& cdata, LoadDistributionData& ddata, int robot) {
  COOPDYN_DEMAND(robot >= 0 && robot < model.numRobots(), "robot index out of range");
  const int d = model.objectDof(), c = model.contactOffset(robot);
  if (model.grasp(robot).contact != ContactType::kRigid) {
    throw ContractError("robot '" + model.robot(robot).name + "' can carry the object alone only with a rigid grasp");
  }
  ddata.F.setZero();
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(cdata.W.middleCols(c, d));
  ddata.F.segment(c, d) = lu.solve(Eigen::VectorXd(ddata.P));
  torquesFromContactWrenches(cdata, ddata);
}

}  // namespace coopdyn
