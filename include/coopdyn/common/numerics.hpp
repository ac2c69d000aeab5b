// The numerical toolkit every layer shares: one rank policy, one pivot policy and one affine
// solution family. Every rank and pivot decision of the library goes through these constants.
//
// Rank policy: a singular value σ_i of a matrix counts as zero when σ_i ≤ kRankTolerance · σ_max
// (relative to the largest; a zero matrix has rank 0). Relative, because the matrices mix units
// (a grasp matrix has rows in N and N m) and their scale says nothing of their rank; 1e-10 lies
// far above the rounding of the SVD (~1e-16 · σ_max) and far below any physical near-degeneracy
// the analyses must see (a grasp at 1e-10 of full rank is singular for every purpose here).
//
// Pivot policy: a factorization counts as singular when a pivot falls to a tolerance of its
// scale — for LU and LDLᵀ a pivot's magnitude against the largest (kPivotTolerance, 1e-12: a
// well-posed solve keeps its pivots within 1e-8 or so of each other, rounding leaves a singular one
// near 1e-16); for Cholesky a pivot, before its square root, against the largest diagonal entry
// (kPositiveDefiniteTolerance, 1e-14: mass matrices and contact inertias legitimately span many
// decades, a light wrist beside a heavy shoulder, and a tighter test would refuse real arms).
#pragma once

#include <Eigen/Core>

#include "coopdyn/common/eigen_abi.hpp"

namespace coopdyn {

inline constexpr double kRankTolerance = 1e-10;
inline constexpr double kPivotTolerance = 1e-12;
inline constexpr double kPositiveDefiniteTolerance = 1e-14;

/// True when every pivot's magnitude exceeds relative × the largest: an LU's (the diagonal of U)
/// or an LDLᵀ's (D) factorization is regular under the pivot policy. False for NaN pivots.
/// Takes a strided view (an LU's diagonal) without copying it.
bool pivotsRegular(const Eigen::Ref<const Eigen::VectorXd, 0, Eigen::InnerStride<>>& pivots, double relative = kPivotTolerance);

/// The number of singular values above relative × the largest (sorted decreasingly, as Eigen's SVDs give them).
int numericalRank(const Eigen::VectorXd& singular_values, double relative = kRankTolerance);
/// The rank of X by its singular values.
int numericalRank(const Eigen::MatrixXd& X, double relative = kRankTolerance);

/// Every least-squares solution of B x = b: x = particular + null_space · y for any y
/// (the contact-force family f = f₀ + N y of the load distribution, the internal forces and the
/// linked robots). Shapes for B m × n: particular n, null_space n × (n − rank).
struct AffineFamily {
  Eigen::VectorXd particular;  ///< B⁺ b, the least-norm least-squares solution
  Eigen::MatrixXd null_space;  ///< orthonormal basis of null(B)
  int rank = 0;                ///< numericalRank(B, relative)
  double residual = 0;         ///< ‖B · particular − b‖

  /// True when B x = b holds: residual ≤ relative_residual · max(1, ‖b‖).
  bool solvesExactly(const Eigen::VectorXd& b, double relative_residual = 1e-9) const;
};

/// The family of B x = b by one SVD, singular values below relative × the largest taken as zero.
AffineFamily affineFamily(const Eigen::MatrixXd& B, const Eigen::VectorXd& b, double relative = kRankTolerance);

}  // namespace coopdyn
