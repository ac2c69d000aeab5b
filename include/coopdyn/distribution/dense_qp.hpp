// A small dense convex quadratic program,
//   minimise ½ xᵀ H x + gᵀ x   subject to   E x = e,   C x ≥ c,      H positive definite,
// by the dual active-set method of Goldfarb & Idnani (Math. Programming 27, 1983): start from the
// unconstrained minimum and add the most violated constraint, dropping any whose multiplier would
// turn negative, so that every iterate is the optimum of the constraints active so far. With
// H = L Lᵀ and the active normals N, the method works on Ñ = L⁻¹ N = Q R (kept orthonormal by
// modified Gram–Schmidt, recomputed when a constraint leaves).
//
// Warm start: the solve begins from the previous solve's active set (its equality-constrained
// optimum, dropping constraints with negative multipliers), so a sequence of nearby problems — a
// control loop — typically needs no iteration at all.
//
// Why written here: Debian packages no QP solver of this kind (no qpOASES, OSQP, eiquadprog,
// ProxQP); the tests check it against Ipopt (README, "Hand-written where a library exists").
// Sizes are fixed at construction; solve() does not allocate.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace coopdyn {

class DenseQpSolver {
 public:
  enum class Status {
    kOptimal,
    kInfeasible,     ///< no x meets every constraint; blocking() names the one that could not be added
    kNotConvex,      ///< H is not positive definite
    kIterationLimit  ///< cycling (degenerate constraints); the last iterate is returned
  };

  struct Result {
    Status status = Status::kOptimal;
    int iterations = 0;      ///< constraints added or dropped after the (warm) start
    int blocking = -1;       ///< kInfeasible: the constraint that could not be added
    bool blocking_is_equality = false;
    double violation = 0;    ///< kInfeasible: how far the blocking constraint is from being met, at x
  };

  /// Space for n variables, up to max_equalities rows of E and max_inequalities rows of C.
  DenseQpSolver(int num_variables, int max_equalities, int max_inequalities);

  /// Solves the problem; E is m_e × n, C is m_i × n (m_e, m_i within the sizes given).
  /// warm_start: begin from the active set of the previous solve (same constraint numbering).
  Result solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& e,
               const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& c,
               bool warm_start = false);

  const Eigen::VectorXd& x() const { return x_; }
  /// m_e: multipliers y of E x = e, with H x + g = Eᵀ y + Cᵀ z at the optimum.
  const Eigen::VectorXd& equalityMultipliers() const { return y_eq_; }
  /// m_i: multipliers z ≥ 0 of C x ≥ c (zero for inactive rows).
  const Eigen::VectorXd& inequalityMultipliers() const { return z_ineq_; }
  /// Rows of C active at the solution.
  const std::vector<int>& activeInequalities() const { return active_inequalities_; }

  static const char* statusName(Status status);

 private:
  struct ActiveConstraint {
    int index;     ///< row of E (equality) or of C
    bool equality;
    double sign;   ///< +1, or −1 for an equality entered as −eᵢᵀ x ≥ −eᵢ (so its step is positive)
  };

  void normalOf(const ActiveConstraint& a, Eigen::Ref<Eigen::VectorXd> n) const;
  double rhsOf(const ActiveConstraint& a) const;
  /// Appends L⁻¹ n to Ñ = Q R; false (nothing appended) when it depends on the active normals.
  bool appendColumn(const Eigen::Ref<const Eigen::VectorXd>& n_tilde);
  void refactorize();
  void removeActive(int position);
  /// x and the multipliers of the equality-constrained optimum on the active set.
  void solveOnActiveSet();
  /// Adds constraint `a` (violated by s < 0) by the primal-dual steps of Goldfarb–Idnani.
  Result addConstraint(const ActiveConstraint& a);
  void writeMultipliers();

  int n_, max_eq_, max_ineq_;
  // Problem references for the current solve.
  const Eigen::Ref<const Eigen::MatrixXd>* E_ = nullptr;
  const Eigen::Ref<const Eigen::VectorXd>* e_ = nullptr;
  const Eigen::Ref<const Eigen::MatrixXd>* C_ = nullptr;
  const Eigen::Ref<const Eigen::VectorXd>* c_ = nullptr;

  Eigen::MatrixXd L_;      ///< n × n: H = L Lᵀ (lower triangle)
  Eigen::MatrixXd Nt_;     ///< n × n: columns L⁻¹ n_j of the active normals, in active order
  Eigen::MatrixXd Q_;      ///< n × n: orthonormal columns spanning Nt_'s first m columns
  Eigen::MatrixXd R_;      ///< n × n: Nt_ = Q R, upper triangular m × m block
  Eigen::VectorXd u_;      ///< n: multipliers of the active constraints (sign-adjusted)
  Eigen::VectorXd x_;      ///< n: the current iterate
  Eigen::VectorXd g_tilde_;///< n: L⁻¹ g
  Eigen::VectorXd normal_, n_tilde_, z_, r_, d_, work_;  ///< n: step scratch
  Eigen::VectorXd y_eq_;   ///< max_eq
  Eigen::VectorXd z_ineq_; ///< max_ineq
  std::vector<ActiveConstraint> active_;       ///< capacity n
  std::vector<int> active_inequalities_;       ///< capacity n
  std::vector<int> warm_set_;                  ///< capacity n: the previous solve's active rows
  std::vector<char> is_active_;                ///< max_ineq
  int m_ = 0;  ///< number of active constraints
};

}  // namespace coopdyn
