// Ipopt (COIN-OR's interior-point solver, Debian's coinor-libipopt-dev) as the test oracle of
// DenseQpSolver:  minimise ½ xᵀ H x + gᵀ x  subject to  E x = e,  C x ≥ c.
#pragma once

#include <Eigen/Core>

namespace coopdyn::test {

struct IpoptQpResult {
  bool solved = false;
  bool infeasible = false;
  Eigen::VectorXd x;
};

IpoptQpResult solveQpWithIpopt(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& E,
                               const Eigen::VectorXd& e, const Eigen::MatrixXd& C, const Eigen::VectorXd& c);

}  // namespace coopdyn::test
