// Small symmetric positive definite solves (private header, not installed): the one
// Cholesky factorisation of the library. The factorisation and the two triangular solves
// are written once, for a column-major m×m matrix with a leading dimension, in place (no
// allocation): Cholesky<m> runs them for a compile-time size m ≤ 6 on the stack — the
// reference IK's normal equations (inverse_kinematics.cpp, which adds a condition check)
// and the robust IK's damped step Jᵀ(JJᵀ + λI)⁻¹e (ik_robust.cpp) — and the dynamics
// derivatives run them on the n×n mass matrix (detail/chain.hpp, aba_derivatives).
#ifndef MODERN_ROBOTICS_DETAIL_SPD_HPP
#define MODERN_ROBOTICS_DETAIL_SPD_HPP

#include <cmath>
#include <cstddef>

namespace mr::detail {

/// Factors the symmetric m×m matrix `a` (column-major, leading dimension lda) in place as
/// L Lᵀ: only its lower triangle and diagonal are read, and they are overwritten by L
/// (the strict upper triangle is left as it was); inv_diag[j] receives 1 / L_jj. False
/// when a pivot is not > 0 (NaN included): the matrix is not positive definite to working
/// precision; then `*bad` (if given) is the 0-based index of that pivot and `*pivot` its
/// value, and `a` is partly overwritten.
inline bool cholesky_factor_in_place(std::size_t m, double* a, std::size_t lda, double* inv_diag,
                                     std::size_t* bad = nullptr, double* pivot = nullptr) {
  for (std::size_t j = 0; j < m; ++j) {
    double d = a[j + lda * j];
    for (std::size_t k = 0; k < j; ++k) d -= a[j + lda * k] * a[j + lda * k];
    if (!(d > 0.0)) {
      if (bad) *bad = j;
      if (pivot) *pivot = d;
      return false;
    }
    const double ljj = std::sqrt(d);
    const double inv = 1.0 / ljj;
    a[j + lda * j] = ljj;
    inv_diag[j] = inv;
    for (std::size_t i = j + 1; i < m; ++i) {
      double s = a[i + lda * j];
      for (std::size_t k = 0; k < j; ++k) s -= a[i + lda * k] * a[j + lda * k];
      a[i + lda * j] = s * inv;
    }
  }
  return true;
}

/// x ← (L Lᵀ)⁻¹ x for the factor of cholesky_factor_in_place (L in the lower triangle of
/// the column-major `l`, leading dimension ldl): L y = x by forward substitution, then
/// Lᵀ x = y by back substitution.
inline void cholesky_solve_in_place(std::size_t m, const double* l, std::size_t ldl,
                                    const double* inv_diag, double* x) {
  for (std::size_t i = 0; i < m; ++i) {
    double a = x[i];
    for (std::size_t k = 0; k < i; ++k) a -= l[i + ldl * k] * x[k];
    x[i] = a * inv_diag[i];
  }
  for (std::size_t i = m; i-- > 0;) {
    double a = x[i];
    for (std::size_t k = i + 1; k < m; ++k) a -= l[k + ldl * i] * x[k];
    x[i] = a * inv_diag[i];
  }
}

/// The Cholesky factor G = L Lᵀ of a symmetric m×m matrix.
template <int m>
struct Cholesky {
  double L[m * m];     ///< column-major; only the lower triangle L[i + m·j], i ≥ j, is set
  double inv_diag[m];  ///< 1 / L_jj

  /// Factors the symmetric G (column-major m×m; only its lower triangle and diagonal are
  /// read, so a row-major symmetric G works as well). False when a pivot is not > 0 (NaN
  /// included): G is not positive definite to working precision. L is then garbage.
  bool factor(const double* G) {
    for (int j = 0; j < m; ++j)
      for (int i = j; i < m; ++i) L[i + m * j] = G[i + m * j];
    return cholesky_factor_in_place(m, L, m, inv_diag);
  }

  /// x ← G⁻¹x: L y = x by forward substitution, then Lᵀ x = y by back substitution.
  void solve(double* x) const { cholesky_solve_in_place(m, L, m, inv_diag, x); }

  /// ‖L⁻¹‖_F², an upper bound of ‖G⁻¹‖₂ = ‖L⁻¹‖₂², with L⁻¹ by forward substitution on I
  /// (its columns are independent, so this has little latency).
  double inv_frobenius2() const {
    double X[m * m];  // L⁻¹, row-major lower triangle: X[i·m + j], j ≤ i
    double acc = 0.0;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j <= i; ++j) {
        double a = (i == j) ? 1.0 : 0.0;
        for (int k = j; k < i; ++k) a -= L[i + m * k] * X[k * m + j];
        X[i * m + j] = a * inv_diag[i];
        acc += X[i * m + j] * X[i * m + j];
      }
    }
    return acc;
  }
};

/// Solves G x = b in place (b ← x) for the symmetric positive definite m×m G (see
/// Cholesky::factor); false (b untouched) when G is not positive definite.
template <int m>
bool spd_solve(const double* G, double* b) {
  Cholesky<m> ch;
  if (!ch.factor(G)) return false;
  ch.solve(b);
  return true;
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_SPD_HPP
