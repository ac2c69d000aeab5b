#include "coopdyn/common/numerics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

bool pivotsRegular(const Eigen::Ref<const Eigen::VectorXd, 0, Eigen::InnerStride<>>& pivots, double relative) {
  double smallest = std::numeric_limits<double>::infinity(), largest = 0;
  for (Eigen::Index i = 0; i < pivots.size(); ++i) {
    const double magnitude = std::abs(pivots[i]);
    if (!std::isfinite(magnitude)) return false;
    smallest = std::min(smallest, magnitude);
    largest = std::max(largest, magnitude);
  }
  return pivots.size() == 0 || smallest > relative * largest;
}

int numericalRank(const Eigen::VectorXd& singular_values, double relative) {
  if (singular_values.size() == 0 || !(singular_values[0] > 0)) return 0;
  int rank = 0;
  for (Eigen::Index i = 0; i < singular_values.size(); ++i) rank += singular_values[i] > relative * singular_values[0];
  return rank;
}

int numericalRank(const Eigen::MatrixXd& X, double relative) {
  if (X.size() == 0) return 0;
  return numericalRank(Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues(), relative);
}

bool AffineFamily::solvesExactly(const Eigen::VectorXd& b, double relative_residual) const {
  return residual <= relative_residual * std::max(1.0, b.norm());
}

AffineFamily affineFamily(const Eigen::MatrixXd& B, const Eigen::VectorXd& b, double relative) {
  COOPDYN_DEMAND(B.rows() == b.size(), expectedGot("right-hand side (size)", B.rows(), b.size()));
  AffineFamily family;
  if (B.cols() == 0) {
    family.particular.resize(0);
    family.null_space.resize(0, 0);
    family.residual = b.norm();
    return family;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  family.rank = numericalRank(svd.singularValues(), relative);
  // Eigen's threshold compares σ_i with threshold · σ_max, as numericalRank does.
  svd.setThreshold(relative);
  family.particular = svd.solve(b);
  family.null_space = svd.matrixV().rightCols(B.cols() - family.rank);
  family.residual = (B * family.particular - b).norm();
  return family;
}

}  // namespace coopdyn
