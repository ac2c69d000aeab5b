#include "support/ipopt_qp.hpp"

#include <vector>

#include <IpStdCInterface.h>

namespace coopdyn::test {

namespace {

struct Problem {
  const Eigen::MatrixXd* H;
  const Eigen::VectorXd* g;
  Eigen::MatrixXd G;  // [E; C]
};

Bool objective(Index n, Number* x, Bool, Number* value, UserDataPtr data) {
  const auto* p = static_cast<Problem*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  *value = 0.5 * xv.dot(*p->H * xv) + p->g->dot(xv);
  return TRUE;
}

Bool gradient(Index n, Number* x, Bool, Number* grad, UserDataPtr data) {
  const auto* p = static_cast<Problem*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::Map<Eigen::VectorXd>(grad, n) = *p->H * xv + *p->g;
  return TRUE;
}

Bool constraints(Index n, Number* x, Bool, Index m, Number* values, UserDataPtr data) {
  const auto* p = static_cast<Problem*>(data);
  Eigen::Map<Eigen::VectorXd>(values, m) = p->G * Eigen::Map<const Eigen::VectorXd>(x, n);
  return TRUE;
}

Bool jacobian(Index n, Number*, Bool, Index m, Index, Index* row, Index* col, Number* values, UserDataPtr data) {
  const auto* p = static_cast<Problem*>(data);
  Index k = 0;
  for (Index i = 0; i < m; ++i) {
    for (Index j = 0; j < n; ++j, ++k) {
      if (values) {
        values[k] = p->G(i, j);
      } else {
        row[k] = i;
        col[k] = j;
      }
    }
  }
  return TRUE;
}

Bool hessian(Index n, Number*, Bool, Number factor, Index, Number*, Bool, Index, Index* row, Index* col,
             Number* values, UserDataPtr data) {
  const auto* p = static_cast<Problem*>(data);
  Index k = 0;
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j <= i; ++j, ++k) {
      if (values) {
        values[k] = factor * (*p->H)(i, j);
      } else {
        row[k] = i;
        col[k] = j;
      }
    }
  }
  return TRUE;
}

}  // namespace

IpoptQpResult solveQpWithIpopt(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& E,
                               const Eigen::VectorXd& e, const Eigen::MatrixXd& C, const Eigen::VectorXd& c) {
  const Index n = static_cast<Index>(H.rows());
  const Index m = static_cast<Index>(E.rows() + C.rows());
  Problem problem{&H, &g, Eigen::MatrixXd(m, n)};
  problem.G << E, C;
  std::vector<Number> x_lower(static_cast<std::size_t>(n), -2e19), x_upper(static_cast<std::size_t>(n), 2e19);
  std::vector<Number> g_lower(static_cast<std::size_t>(m)), g_upper(static_cast<std::size_t>(m));
  for (Index i = 0; i < E.rows(); ++i) g_lower[static_cast<std::size_t>(i)] = g_upper[static_cast<std::size_t>(i)] = e[i];
  for (Index i = 0; i < C.rows(); ++i) {
    g_lower[static_cast<std::size_t>(E.rows() + i)] = c[i];
    g_upper[static_cast<std::size_t>(E.rows() + i)] = 2e19;
  }
  IpoptProblem ipopt = CreateIpoptProblem(n, x_lower.data(), x_upper.data(), m, g_lower.data(), g_upper.data(), m * n,
                                          n * (n + 1) / 2, 0, objective, constraints, gradient, jacobian, hessian);
  AddIpoptIntOption(ipopt, const_cast<char*>("print_level"), 0);
  AddIpoptStrOption(ipopt, const_cast<char*>("sb"), const_cast<char*>("yes"));
  AddIpoptNumOption(ipopt, const_cast<char*>("tol"), 1e-12);
  AddIpoptStrOption(ipopt, const_cast<char*>("mehrotra_algorithm"), const_cast<char*>("yes"));
  IpoptQpResult result;
  result.x = Eigen::VectorXd::Zero(n);
  Number objective_value = 0;
  const ApplicationReturnStatus status =
      IpoptSolve(ipopt, result.x.data(), nullptr, &objective_value, nullptr, nullptr, nullptr, &problem);
  FreeIpoptProblem(ipopt);
  result.solved = status == Solve_Succeeded || status == Solved_To_Acceptable_Level;
  result.infeasible = status == Infeasible_Problem_Detected;
  return result;
}

}  // namespace coopdyn::test
