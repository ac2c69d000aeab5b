// Cholesky factorization and triangular solves for the star solve's small matrices (n ≈ 6–7,
// k ≤ 6), written out: Eigen's dynamic-size LLT and matrix triangular solves take a blocked path
// that packs panels for a matrix product, which at these sizes costs several times the arithmetic
// (README, "Hand-written where a library exists"). Tested through every closed-chain test.
#pragma once

#include <cmath>

#include <Eigen/Core>

// Fully unrolls the fixed-size loops below (N ≤ 7): GCC leaves nested loops with
// triangular bounds rolled otherwise.
#if defined(__GNUC__) && !defined(__clang__)
#define COOPDYN_UNROLL _Pragma("GCC unroll 8")
#else
#define COOPDYN_UNROLL
#endif

namespace coopdyn::detail {

/// A = L Lᵀ in place (lower triangle); false when A is not positive definite to `tolerance`
/// (a pivot below tolerance × the largest diagonal entry).
inline bool choleskyInPlace(Eigen::Ref<Eigen::MatrixXd> A, double tolerance) {
  const Eigen::Index n = A.rows();
  const double scale = n > 0 ? A.diagonal().cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    double pivot = A(j, j);
    for (Eigen::Index p = 0; p < j; ++p) pivot -= A(j, p) * A(j, p);
    if (!(pivot > tolerance * scale)) return false;
    const double l = std::sqrt(pivot), inverse = 1.0 / l;
    A(j, j) = l;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double x = A(i, j);
      for (Eigen::Index p = 0; p < j; ++p) x -= A(i, p) * A(j, p);
      A(i, j) = x * inverse;
    }
  }
  return true;
}

/// B ← L⁻¹ B for the lower triangle L of a factor from choleskyInPlace. Row by row, so that each
/// pivot's reciprocal is taken once for all columns.
inline void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> B) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double inverse = 1.0 / L(i, i);
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      double x = B(i, c);
      for (Eigen::Index p = 0; p < i; ++p) x -= L(i, p) * B(p, c);
      B(i, c) = x * inverse;
    }
  }
}

/// B ← L⁻ᵀ B.
inline void solveLowerTransposeInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> B) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    const double inverse = 1.0 / L(i, i);
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      double x = B(i, c);
      for (Eigen::Index p = i + 1; p < n; ++p) x -= L(p, i) * B(p, c);
      B(i, c) = x * inverse;
    }
  }
}

/// Fixed-size versions (N known at compile time, so the loops unroll): A = L Lᵀ in place.
template <int N>
bool choleskyInPlaceFixed(Eigen::Matrix<double, N, N>& A, double tolerance) {
  static_assert(N > 0, "fixed sizes only");
  const double scale = A.diagonal().cwiseAbs().maxCoeff();
  COOPDYN_UNROLL
  for (int j = 0; j < N; ++j) {
    double pivot = A(j, j);
    COOPDYN_UNROLL
    for (int p = 0; p < j; ++p) pivot -= A(j, p) * A(j, p);
    if (!(pivot > tolerance * scale)) return false;
    const double l = std::sqrt(pivot), inverse = 1.0 / l;
    A(j, j) = l;
    COOPDYN_UNROLL
    for (int i = j + 1; i < N; ++i) {
      double x = A(i, j);
      COOPDYN_UNROLL
      for (int p = 0; p < j; ++p) x -= A(i, p) * A(j, p);
      A(i, j) = x * inverse;
    }
  }
  return true;
}

/// B ← L⁻¹ B, B with N rows.
template <int N, int C>
void solveLowerInPlaceFixed(const Eigen::Matrix<double, N, N>& L, Eigen::Matrix<double, N, C>& B) {
  static_assert(N > 0 && C > 0, "fixed sizes only");
  const Eigen::Matrix<double, N, 1> inverse_diagonal = L.diagonal().cwiseInverse();
  COOPDYN_UNROLL
  for (int c = 0; c < C; ++c) {
    COOPDYN_UNROLL
    for (int i = 0; i < N; ++i) {
      double x = B(i, c);
      COOPDYN_UNROLL
      for (int p = 0; p < i; ++p) x -= L(i, p) * B(p, c);
      B(i, c) = x * inverse_diagonal[i];
    }
  }
}

/// B ← L⁻ᵀ B, B with N rows.
template <int N, int C>
void solveLowerTransposeInPlaceFixed(const Eigen::Matrix<double, N, N>& L, Eigen::Matrix<double, N, C>& B) {
  static_assert(N > 0 && C > 0, "fixed sizes only");
  const Eigen::Matrix<double, N, 1> inverse_diagonal = L.diagonal().cwiseInverse();
  COOPDYN_UNROLL
  for (int c = 0; c < C; ++c) {
    COOPDYN_UNROLL
    for (int i = N - 1; i >= 0; --i) {
      double x = B(i, c);
      COOPDYN_UNROLL
      for (int p = i + 1; p < N; ++p) x -= L(p, i) * B(p, c);
      B(i, c) = x * inverse_diagonal[i];
    }
  }
}

/// B ← L⁻ᵀ L⁻¹ B (a solve with A = L Lᵀ), B with N rows.
template <int N, int C>
void solveCholeskyInPlaceFixed(const Eigen::Matrix<double, N, N>& L, Eigen::Matrix<double, N, C>& B) {
  solveLowerInPlaceFixed<N, C>(L, B);
  solveLowerTransposeInPlaceFixed<N, C>(L, B);
}

/// P A = L U in place with partial pivoting (L unit lower below the diagonal, U on and above it;
/// row k swapped with row pivot[k] at step k), and the reciprocals of U's diagonal. False when a
/// pivot falls below tolerance × the largest entry of A: A is singular to that tolerance.
template <int N>
bool luInPlaceFixed(Eigen::Matrix<double, N, N>& A, Eigen::Matrix<int, N, 1>& pivot,
                    Eigen::Matrix<double, N, 1>& inverse_diagonal, double tolerance) {
  static_assert(N > 0, "fixed sizes only");
  const double scale = A.cwiseAbs().maxCoeff();
  COOPDYN_UNROLL
  for (int k = 0; k < N; ++k) {
    int p = k;
    COOPDYN_UNROLL
    for (int i = k + 1; i < N; ++i) {
      if (std::abs(A(i, k)) > std::abs(A(p, k))) p = i;
    }
    if (!(std::abs(A(p, k)) > tolerance * scale)) return false;
    pivot[k] = p;
    if (p != k) A.row(k).swap(A.row(p));
    const double inverse = 1.0 / A(k, k);
    inverse_diagonal[k] = inverse;
    COOPDYN_UNROLL
    for (int i = k + 1; i < N; ++i) A(i, k) *= inverse;
    COOPDYN_UNROLL
    for (int j = k + 1; j < N; ++j) {
      COOPDYN_UNROLL
      for (int i = k + 1; i < N; ++i) A(i, j) -= A(i, k) * A(k, j);
    }
  }
  return true;
}

/// B ← A⁻¹ B = U⁻¹ L⁻¹ P B from luInPlaceFixed.
template <int N, int C>
void solveLuInPlaceFixed(const Eigen::Matrix<double, N, N>& LU, const Eigen::Matrix<int, N, 1>& pivot,
                         const Eigen::Matrix<double, N, 1>& inverse_diagonal, Eigen::Matrix<double, N, C>& B) {
  COOPDYN_UNROLL
  for (int k = 0; k < N; ++k) {
    if (pivot[k] != k) B.row(k).swap(B.row(pivot[k]));
  }
  COOPDYN_UNROLL
  for (int c = 0; c < C; ++c) {
    COOPDYN_UNROLL
    for (int i = 1; i < N; ++i) {
      double x = B(i, c);
      COOPDYN_UNROLL
      for (int p = 0; p < i; ++p) x -= LU(i, p) * B(p, c);
      B(i, c) = x;
    }
    COOPDYN_UNROLL
    for (int i = N - 1; i >= 0; --i) {
      double x = B(i, c);
      COOPDYN_UNROLL
      for (int p = i + 1; p < N; ++p) x -= LU(i, p) * B(p, c);
      B(i, c) = x * inverse_diagonal[i];
    }
  }
}

/// G += Pᵀ Q on the lower triangle only (what the Cholesky factorizations read), for a product
/// known to be symmetric: Pᵀ M P with Q = M P, or Bᵀ B with P = Q = B. P and Q are R × N.
template <int R, int N, typename Gram>
void addLowerProductFixed(const Eigen::Matrix<double, R, N>& P, const Eigen::Matrix<double, R, N>& Q, Gram& G) {
  COOPDYN_UNROLL
  for (int j = 0; j < N; ++j) {
    COOPDYN_UNROLL
    for (int i = j; i < N; ++i) G(i, j) += P.col(i).dot(Q.col(j));
  }
}

/// A x = b in place (b ← x, A ← its factor) for a symmetric positive definite A of size ≤ 6, the
/// object's system: at compile-time size when A is 6 × 6. False when A is not positive definite
/// to `tolerance`.
inline bool solvePositiveDefiniteInPlace(Eigen::Ref<Eigen::MatrixXd> A, Eigen::Ref<Eigen::VectorXd> b,
                                         double tolerance) {
  if (A.rows() == 6) {
    Eigen::Matrix<double, 6, 6> L = A;
    Eigen::Matrix<double, 6, 1> x = b;
    if (!choleskyInPlaceFixed<6>(L, tolerance)) return false;
    solveCholeskyInPlaceFixed<6, 1>(L, x);
    b = x;
    return true;
  }
  if (!choleskyInPlace(A, tolerance)) return false;
  solveLowerInPlace(A, b);
  solveLowerTransposeInPlace(A, b);
  return true;
}

}  // namespace coopdyn::detail
