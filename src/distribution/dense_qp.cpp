#include "coopdyn/distribution/dense_qp.hpp"

#include <cmath>
#include <limits>

#include "common/small_dense.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"

namespace coopdyn {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Relative size below which a step direction counts as zero (a dependent constraint).
constexpr double kDependence = 1e-10;

}  // namespace

DenseQpSolver::DenseQpSolver(int num_variables, int max_equalities, int max_inequalities)
    : n_(num_variables), max_eq_(max_equalities), max_ineq_(max_inequalities) {
  COOPDYN_DEMAND(n_ > 0 && max_eq_ >= 0 && max_ineq_ >= 0, "a QP needs at least one variable");
  L_ = Eigen::MatrixXd::Zero(n_, n_);
  Nt_ = Eigen::MatrixXd::Zero(n_, n_);
  Q_ = Eigen::MatrixXd::Zero(n_, n_);
  R_ = Eigen::MatrixXd::Zero(n_, n_);
  for (Eigen::VectorXd* v : {&u_, &x_, &g_tilde_, &normal_, &n_tilde_, &z_, &r_, &d_, &work_}) {
    *v = Eigen::VectorXd::Zero(n_);
  }
  y_eq_ = Eigen::VectorXd::Zero(max_eq_);
  z_ineq_ = Eigen::VectorXd::Zero(max_ineq_);
  active_.reserve(static_cast<std::size_t>(n_));
  active_inequalities_.reserve(static_cast<std::size_t>(n_));
  warm_set_.reserve(static_cast<std::size_t>(n_));
  is_active_.assign(static_cast<std::size_t>(max_ineq_), 0);
}

const char* DenseQpSolver::statusName(Status status) {
  switch (status) {
    case Status::kOptimal:
      return "optimal";
    case Status::kInfeasible:
      return "infeasible";
    case Status::kNotConvex:
      return "not convex";
    case Status::kIterationLimit:
      return "iteration limit";
  }
  return "?";
}

void DenseQpSolver::normalOf(const ActiveConstraint& a, Eigen::Ref<Eigen::VectorXd> n) const {
  n = a.sign * (a.equality ? E_->row(a.index).transpose() : C_->row(a.index).transpose());
}

double DenseQpSolver::rhsOf(const ActiveConstraint& a) const {
  return a.sign * (a.equality ? (*e_)[a.index] : (*c_)[a.index]);
}

bool DenseQpSolver::appendColumn(const Eigen::Ref<const Eigen::VectorXd>& n_tilde) {
  if (m_ >= n_) return false;
  // Modified Gram–Schmidt, twice (Kahan's "twice is enough").
  auto v = Q_.col(m_);
  v = n_tilde;
  auto r = R_.col(m_);
  r.head(m_).setZero();
  for (int pass = 0; pass < 2; ++pass) {
    for (int p = 0; p < m_; ++p) {
      const double projection = Q_.col(p).dot(v);
      r[p] += projection;
      v -= projection * Q_.col(p);
    }
  }
  const double norm = v.norm();
  if (!(norm > kDependence * n_tilde.norm())) return false;
  r[m_] = norm;
  v /= norm;
  Nt_.col(m_) = n_tilde;
  ++m_;
  return true;
}

void DenseQpSolver::refactorize() {
  const int m = m_;
  m_ = 0;
  for (int j = 0; j < m; ++j) {
    work_ = Nt_.col(j);
    const bool independent = appendColumn(work_);
    COOPDYN_ASSERT(independent);
    (void)independent;
  }
}

void DenseQpSolver::removeActive(int position) {
  for (int j = position; j + 1 < m_; ++j) {
    Nt_.col(j) = Nt_.col(j + 1);
    u_[j] = u_[j + 1];
    active_[static_cast<std::size_t>(j)] = active_[static_cast<std::size_t>(j + 1)];
  }
  active_.pop_back();
  --m_;
  refactorize();
}

void DenseQpSolver::solveOnActiveSet() {
  // Ñᵀ(Ñ u − g̃) = b  ⇒  R u = R⁻ᵀ b + Q₁ᵀ g̃,  x = L⁻ᵀ (Q₁ R u − g̃).
  auto u = u_.head(m_);
  for (int j = 0; j < m_; ++j) u[j] = rhsOf(active_[static_cast<std::size_t>(j)]);
  const auto R = R_.topLeftCorner(m_, m_);
  R.transpose().triangularView<Eigen::Lower>().solveInPlace(u);
  u.noalias() += Q_.leftCols(m_).transpose() * g_tilde_;
  R.triangularView<Eigen::Upper>().solveInPlace(u);
  work_.noalias() = Nt_.leftCols(m_) * u;
  x_ = work_ - g_tilde_;
  detail::solveLowerTransposeInPlace(L_, x_);
}

DenseQpSolver::Result DenseQpSolver::addConstraint(const ActiveConstraint& a) {
  Result result;
  normalOf(a, normal_);
  const double b = rhsOf(a);
  n_tilde_ = normal_;
  detail::solveLowerInPlace(L_, n_tilde_);
  double u_new = 0;
  for (int guard = 0; guard <= 2 * n_ + 2; ++guard) {
    // Step directions: primal z = L⁻ᵀ (1 − Q₁Q₁ᵀ) ñ, dual r = R⁻¹ Q₁ᵀ ñ.
    auto d = d_.head(m_);
    d.noalias() = Q_.leftCols(m_).transpose() * n_tilde_;
    work_ = n_tilde_;
    work_.noalias() -= Q_.leftCols(m_) * d;
    const double zz = work_.squaredNorm();
    auto r = r_.head(m_);
    r = d;
    R_.topLeftCorner(m_, m_).triangularView<Eigen::Upper>().solveInPlace(r);
    // Partial step: the largest t keeping the active inequalities' multipliers ≥ 0.
    double t1 = kInfinity;
    int drop = -1;
    for (int j = 0; j < m_; ++j) {
      if (active_[static_cast<std::size_t>(j)].equality || !(r[j] > 0)) continue;
      if (u_[j] / r[j] < t1) {
        t1 = u_[j] / r[j];
        drop = j;
      }
    }
    const double slack = normal_.dot(x_) - b;
    const bool dependent = !(zz > kDependence * kDependence * n_tilde_.squaredNorm());
    // A redundant equality already met; an inequality is only added when violated.
    if (dependent && a.equality && std::abs(slack) <= 1e-9 * (1.0 + std::abs(b))) return result;
    if (dependent && drop < 0) {
      result.status = Status::kInfeasible;
      result.blocking = a.index;
      result.blocking_is_equality = a.equality;
      result.violation = -slack;
      return result;
    }
    // Full step: the t that meets the constraint, t2 = −s / (zᵀ n).
    const double t2 = dependent ? kInfinity : -slack / zz;
    const double t = std::min(t1, t2);
    if (!dependent) {
      z_ = work_;
      detail::solveLowerTransposeInPlace(L_, z_);
      x_ += t * z_;
    }
    u_.head(m_) -= t * r;
    u_new += t;
    ++result.iterations;
    if (t2 <= t1) {
      if (appendColumn(n_tilde_)) {
        active_.push_back(a);
        u_[m_ - 1] = u_new;
      }
      return result;
    }
    removeActive(drop);
  }
  result.status = Status::kIterationLimit;
  return result;
}

void DenseQpSolver::writeMultipliers() {
  y_eq_.setZero();
  z_ineq_.setZero();
  active_inequalities_.clear();
  std::fill(is_active_.begin(), is_active_.end(), 0);
  for (int j = 0; j < m_; ++j) {
    const ActiveConstraint& a = active_[static_cast<std::size_t>(j)];
    if (a.equality) {
      y_eq_[a.index] = a.sign * u_[j];
    } else {
      z_ineq_[a.index] = u_[j];
      active_inequalities_.push_back(a.index);
      is_active_[static_cast<std::size_t>(a.index)] = 1;
    }
  }
}

DenseQpSolver::Result DenseQpSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                           const Eigen::Ref<const Eigen::VectorXd>& g,
                                           const Eigen::Ref<const Eigen::MatrixXd>& E,
                                           const Eigen::Ref<const Eigen::VectorXd>& e,
                                           const Eigen::Ref<const Eigen::MatrixXd>& C,
                                           const Eigen::Ref<const Eigen::VectorXd>& c, bool warm_start) {
  COOPDYN_DEMAND(H.rows() == n_ && H.cols() == n_, expectedGot("QP Hessian (rows)", n_, H.rows()));
  COOPDYN_DEMAND(g.size() == n_, expectedGot("QP gradient (size)", n_, g.size()));
  COOPDYN_DEMAND(E.cols() == n_ && E.rows() == e.size() && E.rows() <= max_eq_,
                 "QP equalities: E must be m_e × n with m_e rows of e, within the solver's size");
  COOPDYN_DEMAND(C.cols() == n_ && C.rows() == c.size() && C.rows() <= max_ineq_,
                 "QP inequalities: C must be m_i × n with m_i rows of c, within the solver's size");
  E_ = &E;
  e_ = &e;
  C_ = &C;
  c_ = &c;
  Result result;
  L_ = H;
  if (!detail::choleskyInPlace(L_, kPositiveDefiniteTolerance)) {
    result.status = Status::kNotConvex;
    return result;
  }
  g_tilde_ = g;
  detail::solveLowerInPlace(L_, g_tilde_);

  // The previous active inequalities, kept aside for the warm start.
  warm_set_ = active_inequalities_;
  active_.clear();
  m_ = 0;
  x_ = -g_tilde_;
  detail::solveLowerTransposeInPlace(L_, x_);

  // Equalities, always active.
  for (int i = 0; i < E.rows(); ++i) {
    const double slack = E.row(i).dot(x_) - e[i];
    const ActiveConstraint a{i, true, slack > 0 ? -1.0 : 1.0};
    const Result step = addConstraint(a);
    result.iterations += step.iterations;
    if (step.status != Status::kOptimal) {
      writeMultipliers();
      return step;
    }
  }
  // Warm start: the previous active set as equalities, then drop negative multipliers one by one.
  if (warm_start && !warm_set_.empty()) {
    for (const int index : warm_set_) {
      if (index >= C.rows()) continue;
      const ActiveConstraint a{index, false, 1.0};
      normalOf(a, normal_);
      n_tilde_ = normal_;
      detail::solveLowerInPlace(L_, n_tilde_);
      if (appendColumn(n_tilde_)) active_.push_back(a);
    }
    for (;;) {
      solveOnActiveSet();
      int most_negative = -1;
      double lowest = 0;
      for (int j = 0; j < m_; ++j) {
        if (!active_[static_cast<std::size_t>(j)].equality && u_[j] < lowest) {
          lowest = u_[j];
          most_negative = j;
        }
      }
      if (most_negative < 0) break;
      removeActive(most_negative);
    }
  }
  writeMultipliers();

  // Main loop: add the most violated inequality (slack scaled by its row's norm).
  const int limit = 10 * static_cast<int>(E.rows() + C.rows()) + 100;
  while (result.iterations < limit) {
    int worst = -1;
    double worst_slack = 0;
    for (int i = 0; i < C.rows(); ++i) {
      if (is_active_[static_cast<std::size_t>(i)]) continue;
      const double row_norm = C.row(i).norm();
      const double slack = (C.row(i).dot(x_) - c[i]) / (row_norm > 0 ? row_norm : 1.0);
      const double tolerance = 1e-9 * (1.0 + std::abs(c[i]) / (row_norm > 0 ? row_norm : 1.0));
      if (slack < -tolerance && slack < worst_slack) {
        worst_slack = slack;
        worst = i;
      }
    }
    if (worst < 0) {
      result.status = Status::kOptimal;
      writeMultipliers();
      return result;
    }
    const Result step = addConstraint({worst, false, 1.0});
    result.iterations += std::max(step.iterations, 1);
    writeMultipliers();
    if (step.status != Status::kOptimal) {
      Result failed = step;
      failed.iterations = result.iterations;
      return failed;
    }
  }
  result.status = Status::kIterationLimit;
  return result;
}

}  // namespace coopdyn
