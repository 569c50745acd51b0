// Small symmetric positive definite solves (private header, not installed): the one
// Cholesky factorisation of the library, for a compile-time size m ≤ 6, on the stack (no
// allocation). Used by the reference IK's normal equations (inverse_kinematics.cpp, which
// adds a condition check) and by the robust IK's damped step Jᵀ(JJᵀ + λI)⁻¹e (ik_robust.cpp).
#ifndef MODERN_ROBOTICS_DETAIL_SPD_HPP
#define MODERN_ROBOTICS_DETAIL_SPD_HPP

#include <cmath>

namespace mr::detail {

/// The Cholesky factor G = L Lᵀ of a symmetric m×m matrix.
template <int m>
struct Cholesky {
  double L[m * m];     ///< column-major; only the lower triangle L[i + m·j], i ≥ j, is set
  double inv_diag[m];  ///< 1 / L_jj

  /// Factors the symmetric G (column-major m×m; only its lower triangle and diagonal are
  /// read, so a row-major symmetric G works as well). False when a pivot is not > 0 (NaN
  /// included): G is not positive definite to working precision. L is then garbage.
  bool factor(const double* G) {
    for (int j = 0; j < m; ++j) {
      double d = G[j + m * j];
      for (int k = 0; k < j; ++k) d -= L[j + m * k] * L[j + m * k];
      if (!(d > 0.0)) return false;
      const double ljj = std::sqrt(d);
      const double inv = 1.0 / ljj;
      L[j + m * j] = ljj;
      inv_diag[j] = inv;
      for (int i = j + 1; i < m; ++i) {
        double a = G[i + m * j];
        for (int k = 0; k < j; ++k) a -= L[i + m * k] * L[j + m * k];
        L[i + m * j] = a * inv;
      }
    }
    return true;
  }

  /// x ← G⁻¹x: L y = x by forward substitution, then Lᵀ x = y by back substitution.
  void solve(double* x) const {
    for (int i = 0; i < m; ++i) {
      double a = x[i];
      for (int k = 0; k < i; ++k) a -= L[i + m * k] * x[k];
      x[i] = a * inv_diag[i];
    }
    for (int i = m; i-- > 0;) {
      double a = x[i];
      for (int k = i + 1; k < m; ++k) a -= L[k + m * i] * x[k];
      x[i] = a * inv_diag[i];
    }
  }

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
