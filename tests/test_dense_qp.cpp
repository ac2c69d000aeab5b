// DenseQpSolver against Ipopt on randomised problems, its KKT conditions, warm starts and the
// infeasible case.
#include <random>

#include <gtest/gtest.h>

#include "coopdyn/distribution/dense_qp.hpp"
#include "support/ipopt_qp.hpp"

namespace coopdyn {
namespace {

struct RandomQp {
  Eigen::MatrixXd H, E, C;
  Eigen::VectorXd g, e, c;
};

// A feasible problem: constraints built around a known point x₀, some of them tight there.
RandomQp randomQp(std::mt19937& rng, int n, int m_eq, int m_in) {
  std::normal_distribution<double> normal;
  auto random = [&](int r, int c) { return Eigen::MatrixXd(Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); })); };
  RandomQp qp;
  const Eigen::MatrixXd B = random(n, n);
  qp.H = B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.g = 5 * random(n, 1);
  const Eigen::VectorXd x0 = random(n, 1);
  qp.E = random(m_eq, n);
  qp.e = qp.E * x0;
  qp.C = random(m_in, n);
  std::uniform_real_distribution<double> slack(0, 1);
  qp.c = qp.C * x0 - Eigen::VectorXd::NullaryExpr(m_in, [&] { return slack(rng) < 0.3 ? 0.0 : slack(rng); });
  return qp;
}

// ‖H x + g − Eᵀy − Cᵀz‖, min z, max |z_i s_i|, max violation.
void expectKkt(const RandomQp& qp, const DenseQpSolver& solver, double tolerance) {
  const Eigen::VectorXd& x = solver.x();
  const Eigen::VectorXd y = solver.equalityMultipliers().head(qp.E.rows());
  const Eigen::VectorXd z = solver.inequalityMultipliers().head(qp.C.rows());
  const Eigen::VectorXd stationarity = qp.H * x + qp.g - qp.E.transpose() * y - qp.C.transpose() * z;
  const double scale = 1 + qp.g.norm() + (qp.H * x).norm();
  EXPECT_LT(stationarity.norm(), tolerance * scale);
  EXPECT_GE(z.minCoeff(), -tolerance * scale);
  const Eigen::VectorXd s = qp.C * x - qp.c;
  EXPECT_GE(s.minCoeff(), -tolerance * scale);
  if (qp.E.rows() > 0) {
    EXPECT_LT((qp.E * x - qp.e).cwiseAbs().maxCoeff(), tolerance * scale);
  }
  EXPECT_LT(z.cwiseProduct(s).cwiseAbs().maxCoeff(), tolerance * scale * scale);
}

TEST(DenseQp, MatchesIpoptOnRandomProblems) {
  std::mt19937 rng(7);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + trial % 10, m_eq = trial % 3, m_in = 2 * n + trial % 7;
    const RandomQp qp = randomQp(rng, n, m_eq, m_in);
    DenseQpSolver solver(n, m_eq, m_in);
    const auto result = solver.solve(qp.H, qp.g, qp.E, qp.e, qp.C, qp.c);
    ASSERT_EQ(result.status, DenseQpSolver::Status::kOptimal) << "trial " << trial;
    expectKkt(qp, solver, 1e-9);
    const test::IpoptQpResult oracle = test::solveQpWithIpopt(qp.H, qp.g, qp.E, qp.e, qp.C, qp.c);
    ASSERT_TRUE(oracle.solved) << "trial " << trial;
    EXPECT_LT((solver.x() - oracle.x).norm(), 1e-6 * (1 + oracle.x.norm())) << "trial " << trial;
    ++compared;
  }
  EXPECT_EQ(compared, 40);
}

TEST(DenseQp, WarmStartFindsTheSameOptimumWithFewerSteps) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  const int n = 12, m_in = 40;
  RandomQp qp = randomQp(rng, n, 6, m_in);
  DenseQpSolver cold(n, 6, m_in), warm(n, 6, m_in);
  ASSERT_EQ(warm.solve(qp.H, qp.g, qp.E, qp.e, qp.C, qp.c).status, DenseQpSolver::Status::kOptimal);
  int cold_steps = 0, warm_steps = 0;
  for (int k = 0; k < 20; ++k) {
    qp.g += 0.01 * Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const auto a = cold.solve(qp.H, qp.g, qp.E, qp.e, qp.C, qp.c, false);
    const auto b = warm.solve(qp.H, qp.g, qp.E, qp.e, qp.C, qp.c, true);
    ASSERT_EQ(a.status, DenseQpSolver::Status::kOptimal);
    ASSERT_EQ(b.status, DenseQpSolver::Status::kOptimal);
    EXPECT_LT((cold.x() - warm.x()).norm(), 1e-9 * (1 + cold.x().norm()));
    expectKkt(qp, warm, 1e-9);
    cold_steps += a.iterations;
    warm_steps += b.iterations;
  }
  EXPECT_LT(warm_steps, cold_steps);
}

TEST(DenseQp, ReportsTheConstraintThatCannotBeMet) {
  // min ½‖x‖²  s.t.  x₀ + x₁ = 1,  x₀ ≥ 2,  x₁ ≥ 0: infeasible by 1.
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(2);
  Eigen::MatrixXd E(1, 2), C(2, 2);
  E << 1, 1;
  C << 1, 0, 0, 1;
  const Eigen::VectorXd e = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd c(2);
  c << 2, 0;
  DenseQpSolver solver(2, 1, 2);
  const auto result = solver.solve(H, g, E, e, C, c);
  EXPECT_EQ(result.status, DenseQpSolver::Status::kInfeasible);
  EXPECT_FALSE(result.blocking_is_equality);
  EXPECT_GT(result.violation, 0);
  EXPECT_FALSE(test::solveQpWithIpopt(H, g, E, e, C, c).solved);
}

TEST(DenseQp, RefusesAnIndefiniteHessian) {
  Eigen::MatrixXd H(2, 2);
  H << 1, 0, 0, -1;
  DenseQpSolver solver(2, 0, 0);
  EXPECT_EQ(solver.solve(H, Eigen::VectorXd::Zero(2), Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), Eigen::MatrixXd(0, 2),
                         Eigen::VectorXd(0))
                .status,
            DenseQpSolver::Status::kNotConvex);
}

}  // namespace
}  // namespace coopdyn
