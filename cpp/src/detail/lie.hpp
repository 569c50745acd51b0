// Armadillo-facing helpers of Chapter 3 (private header, not installed): the so(3)
// matrix of a vector, the 6×6 adjoint matrix, determinants and norms on fixed-size
// Armadillo types. The algorithms themselves (exponentials, logarithms, the adjoint
// applied to a twist) live once in spatial.hpp.
#ifndef MODERN_ROBOTICS_DETAIL_LIE_HPP
#define MODERN_ROBOTICS_DETAIL_LIE_HPP

#include <armadillo>
#include <cmath>

#include "detail/spatial.hpp"

namespace mr::detail {

using arma::mat33;
using arma::mat44;
using arma::mat66;
using arma::vec3;
using arma::vec6;

/// [ω] of a 3-vector (textbook Eq. 3.30).
inline mat33 skew(double x, double y, double z) {
  mat33 m;
  m(0, 0) = 0.0; m(0, 1) = -z;  m(0, 2) = y;
  m(1, 0) = z;   m(1, 1) = 0.0; m(1, 2) = -x;
  m(2, 0) = -y;  m(2, 1) = x;   m(2, 2) = 0.0;
  return m;
}
inline mat33 skew(const vec3& w) { return skew(w[0], w[1], w[2]); }

/// The Euclidean norm of any vector, scaled by its largest magnitude so it neither
/// overflows nor underflows (SPEC §6 rule 3); NaN propagates (arma::norm returns 0 for
/// (NaN, 0, 0)).
inline double norm2(const arma::vec& v) {
  double scale = 0.0;
  for (arma::uword i = 0; i < v.n_elem; ++i) {
    const double a = std::fabs(v[i]);
    if (std::isnan(a)) return a;
    if (a > scale) scale = a;
  }
  if (scale == 0.0 || std::isinf(scale)) return scale;
  double acc = 0.0;
  for (arma::uword i = 0; i < v.n_elem; ++i) {
    const double r = v[i] / scale;
    acc += r * r;
  }
  return scale * std::sqrt(acc);
}

/// [Ad_T] = [[R, 0], [[p]R, R]] (textbook Eq. 3.83).
inline mat66 adjoint(const mat44& T) {
  mat66 A;
  A.zeros();
  const mat33 P = skew(T(0, 3), T(1, 3), T(2, 3));
  for (arma::uword c = 0; c < 3; ++c) {
    for (arma::uword r = 0; r < 3; ++r) {
      const double rc = T(r, c);
      A(r, c) = rc;
      A(r + 3, c + 3) = rc;
      A(r + 3, c) = P(r, 0) * T(0, c) + P(r, 1) * T(1, c) + P(r, 2) * T(2, c);
    }
  }
  return A;
}

/// The fixed-size 3×3 of spatial.hpp holding m.
inline M3 m3_of(const mat33& m) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = m(i, j);
  return r;
}

/// det of a 3×3 by cofactors, spatial.hpp's det (NaN propagates; arma::det does not always
/// propagate it).
inline double det3(const mat33& m) { return det(m3_of(m)); }

/// Frobenius norm √(Σ m_ij²) of a small fixed-size matrix (NaN propagates; Armadillo's
/// norm(·, "fro") returns 0 for some matrices containing NaN).
template <typename M>
inline double fro_norm(const M& m) {
  double acc = 0.0;
  for (arma::uword i = 0; i < m.n_elem; ++i) acc += m[i] * m[i];
  return std::sqrt(acc);
}

/// Copies an already shape-checked arma::mat / arma::vec into a fixed-size object.
inline mat33 to33(const arma::mat& m) {
  mat33 out;
  for (arma::uword i = 0; i < 9; ++i) out[i] = m[i];
  return out;
}
}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_LIE_HPP
