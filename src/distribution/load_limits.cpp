#include "coopdyn/distribution/load_limits.hpp"

#include <cmath>
#include <sstream>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double frictionPyramidShortfall(int facets) { return 1.0 - std::cos(kPi / facets); }

LimitedLoadDistribution::LimitedLoadDistribution(const CooperativeModel& model, const LoadLimitOptions& options)
    : qp_(model.numContactComponents(), 0, 0) {  // sized once the rows are known, below
  const int N = model.nv(), K = model.numContactComponents();
  if (options.friction_facets < 3) {
    throw InputError("friction_facets: a friction pyramid needs at least 3 facets, got " +
                     std::to_string(options.friction_facets));
  }
  // Contact rows: the pyramid facets and the minimum normal force of each non-rigid grasp.
  std::vector<Eigen::RowVectorXd> contact;
  std::vector<double> rhs;
  for (int i = 0; i < model.numRobots(); ++i) {
    const Grasp& grasp = model.grasp(i);
    if (grasp.contact == ContactType::kRigid) continue;
    if (!(grasp.friction > 0) || !std::isfinite(grasp.friction)) {
      throw InputError("grasp of robot '" + model.robot(i).name + "': a " + contactTypeName(grasp.contact) +
                       " contact needs a friction coefficient > 0, got " + formatNumber(grasp.friction));
    }
    const int c = model.contactOffset(i);
    // Components: spatial [f_x, f_y, f_z, (n_z)] normal f_z; planar [f_x, f_y] normal f_y.
    const int normal = model.planar() ? c + 1 : c + 2;
    const int facets = model.planar() ? 2 : options.friction_facets;
    const double mu = model.planar() ? grasp.friction : grasp.friction * std::cos(kPi / facets);
    for (int k = 0; k < facets; ++k) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(K);
      if (model.planar()) {
        row[c] = k == 0 ? -1.0 : 1.0;
      } else {
        const double theta = 2 * kPi * k / facets;
        row[c] = -std::cos(theta);
        row[c + 1] = -std::sin(theta);
      }
      row[normal] = mu;
      contact.push_back(row);
      rhs.push_back(0);
      rows_.push_back({RowKind::kFrictionFacet, i, k, grasp.friction});
    }
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(K);
    row[normal] = 1;
    contact.push_back(row);
    rhs.push_back(options.minimum_normal_force);
    rows_.push_back({RowKind::kNormalForce, i, 0, options.minimum_normal_force});
  }
  contact_rows_.resize(static_cast<Eigen::Index>(contact.size()), K);
  contact_rhs_.resize(static_cast<Eigen::Index>(contact.size()));
  for (std::size_t r = 0; r < contact.size(); ++r) {
    contact_rows_.row(static_cast<Eigen::Index>(r)) = contact[r];
    contact_rhs_[static_cast<Eigen::Index>(r)] = rhs[r];
  }
  // Torque rows: τ_j ≤ τ_max and τ_j ≥ −τ_max at every limited actuated joint.
  passive_ = model.passiveJoints();
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i).model;
    for (int j = 0; j < robot.nv(); ++j) {
      const int global = model.jointOffset(i) + j;
      if (!robot.joint(j).actuated) continue;
      const double limit = robot.joint(j).effort_limit;
      if (!options.torque_limits || std::isinf(limit)) continue;
      if (!(limit > 0)) {
        throw InputError(model.jointName(global) + ": a torque limit must be > 0, got " + formatNumber(limit));
      }
      rows_.push_back({RowKind::kTorqueUpper, i, global, limit});
      rows_.push_back({RowKind::kTorqueLower, i, global, limit});
    }
  }
  const int m_eq = model.objectDof() + static_cast<int>(passive_.size());
  const int m_in = static_cast<int>(rows_.size());
  qp_ = DenseQpSolver(K, m_eq, m_in);
  AQ_ = Eigen::MatrixXd::Zero(K, N);
  H_ = Eigen::MatrixXd::Zero(K, K);
  g_ = Eigen::VectorXd::Zero(K);
  E_ = Eigen::MatrixXd::Zero(m_eq, K);
  e_ = Eigen::VectorXd::Zero(m_eq);
  C_ = Eigen::MatrixXd::Zero(m_in, K);
  c_ = Eigen::VectorXd::Zero(m_in);
  C_.topRows(contact_rows_.rows()) = contact_rows_;
  c_.head(contact_rhs_.size()) = contact_rhs_;
}

LimitedDistributionResult LimitedLoadDistribution::distribute(const CooperativeModel& model,
                                                              const CooperativeData& cdata,
                                                              LoadDistributionData& ddata,
                                                              const Eigen::VectorXd& weights, bool warm_start) {
  COOPDYN_DEMAND(weights.size() == model.nv(), expectedGot("joint weights (size)", model.nv(), weights.size()));
  COOPDYN_DEMAND((weights.array() > 0).all() && weights.allFinite(), "the limited distribution needs weights > 0");
  const int d = model.objectDof();
  // Objective ½ Fᵀ (A W² Aᵀ) F + (A W² D)ᵀ F.
  AQ_.noalias() = cdata.A * weights.cwiseAbs2().asDiagonal();
  H_.noalias() = AQ_.lazyProduct(cdata.A.transpose());
  g_.noalias() = AQ_.lazyProduct(ddata.D);
  // Equalities: W F = P, passive torques zero.
  E_.topRows(d) = cdata.W;
  e_.head(d) = ddata.P;
  for (std::size_t p = 0; p < passive_.size(); ++p) {
    const auto row = static_cast<Eigen::Index>(d + p);
    E_.row(row) = cdata.A.col(passive_[p]).transpose();
    e_[row] = -ddata.D[passive_[p]];
  }
  // Torque rows: −(Aᵀ F)_j ≥ −(τ_max − D_j) and (Aᵀ F)_j ≥ −τ_max − D_j.
  for (std::size_t r = static_cast<std::size_t>(contact_rows_.rows()); r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const auto k = static_cast<Eigen::Index>(r);
    const double D_j = ddata.D[row.index];
    if (row.kind == RowKind::kTorqueUpper) {
      C_.row(k) = -cdata.A.col(row.index).transpose();
      c_[k] = -(row.limit - D_j);
    } else {
      C_.row(k) = cdata.A.col(row.index).transpose();
      c_[k] = -row.limit - D_j;
    }
  }
  const DenseQpSolver::Result qp = qp_.solve(H_, g_, E_, e_, C_, c_, warm_start);
  LimitedDistributionResult result;
  result.iterations = qp.iterations;
  switch (qp.status) {
    case DenseQpSolver::Status::kOptimal:
      ddata.F = qp_.x();
      ddata.tau = ddata.D;
      ddata.tau.noalias() += cdata.A.transpose() * ddata.F;
      for (const int p : passive_) ddata.tau[p] = 0;
      return result;
    case DenseQpSolver::Status::kNotConvex:
      throw NumericalError("the joint torques do not determine every contact wrench (a robot is singular or has "
                           "fewer joints than its grasp constrains): the limited distribution is not defined");
    case DenseQpSolver::Status::kIterationLimit:
      throw NumericalError("the limited distribution's QP did not converge (degenerate limits)");
    case DenseQpSolver::Status::kInfeasible:
      break;
  }
  result.feasible = false;
  result.violation = qp.violation;
  if (qp.blocking_is_equality) {
    result.infeasibility = qp.blocking < d ? "the grasps cannot exert the object's load"
                                           : model.jointName(passive_[static_cast<std::size_t>(qp.blocking - d)]) +
                                                 " is passive but would need a torque";
  } else {
    result.infeasibility = describeInequality(model, qp.blocking) + " cannot be met together with the others: "
                           "short by " + formatNumber(qp.violation) +
                           (rows_[static_cast<std::size_t>(qp.blocking)].kind == RowKind::kTorqueUpper ||
                                    rows_[static_cast<std::size_t>(qp.blocking)].kind == RowKind::kTorqueLower
                                ? " N m"
                                : " N");
  }
  return result;
}

std::string LimitedLoadDistribution::describeInequality(const CooperativeModel& model, int row) const {
  COOPDYN_DEMAND(row >= 0 && row < numInequalities(), "inequality row out of range");
  const Row& r = rows_[static_cast<std::size_t>(row)];
  switch (r.kind) {
    case RowKind::kTorqueUpper:
      return model.jointName(r.index) + " torque limit +" + formatNumber(r.limit) + " N m";
    case RowKind::kTorqueLower:
      return model.jointName(r.index) + " torque limit -" + formatNumber(r.limit) + " N m";
    case RowKind::kFrictionFacet:
      return "friction cone (mu = " + formatNumber(r.limit) + ") at the grasp of robot '" + model.robot(r.robot).name +
             "'";
    case RowKind::kNormalForce:
      return "minimum normal force " + formatNumber(r.limit) + " N at the grasp of robot '" + model.robot(r.robot).name +
             "'";
  }
  return "?";
}

}  // namespace coopdyn
