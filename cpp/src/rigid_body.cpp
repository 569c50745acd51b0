// Chapter 3: rigid-body motions (and the basic helpers NearZero, Normalize).
#include "modern_robotics/rigid_body.hpp"

#include <algorithm>
#include <cmath>

#include "detail/checks.hpp"
#include "detail/lie.hpp"
#include "detail/spatial.hpp"

namespace mr {

using detail::check_shape;
using detail::check_len;

bool NearZero(double z) noexcept { return std::fabs(z) < kNearZeroTol; }

namespace {

/// V/‖V‖, scale-safe (SPEC §6 rule 3): V/√(ΣVᵢ²) where that sum is in [1e-290, 1e290],
/// else V is first divided by a = max|Vᵢ| and then by ‖V/a‖, so tiny (subnormal) and huge
/// vectors keep every digit. V itself when ‖V‖ = 0; all NaN for a non-finite entry (the
/// norm, and so every entry, depends on it: SPEC §6 rule 6).
arma::vec unit_vector(const arma::vec& V) {
  const double n2 = arma::dot(V, V);
  if (n2 >= 1e-290 && n2 <= 1e290) return V / std::sqrt(n2);
  double a = 0.0;
  for (arma::uword i = 0; i < V.n_elem; ++i) {
    if (std::isnan(V[i])) {
      a = V[i];
      break;
    }
    a = std::max(a, std::fabs(V[i]));
  }
  if (a == 0.0) return V;
  if (!std::isfinite(a)) return arma::vec(V.n_elem, arma::fill::value(arma::datum::nan));
  const arma::vec s = V / a;
  return s / std::sqrt(arma::dot(s, s));
}

}  // namespace

arma::vec Normalize(const arma::vec& V) { return unit_vector(V); }

arma::mat RotInv(const arma::mat& R) {
  check_shape("RotInv", "R", R, 3, 3);
  return R.t();
}

arma::mat VecToso3(const arma::vec& omg) {
  check_len("VecToso3", "omg", omg, 3);
  return detail::skew(omg[0], omg[1], omg[2]);
}

arma::vec so3ToVec(const arma::mat& so3mat) {
  check_shape("so3ToVec", "so3mat", so3mat, 3, 3);
  return arma::vec{so3mat(2, 1), so3mat(0, 2), so3mat(1, 0)};
}

std::pair<arma::vec, double> AxisAng3(const arma::vec& expc3) {
  check_len("AxisAng3", "expc3", expc3, 3);
  const double theta = detail::norm2(expc3);
  if (theta == 0.0) return {arma::vec(3, arma::fill::zeros), 0.0};
  return {unit_vector(expc3), theta};
}

namespace {

detail::M3 m3_of(const arma::mat& R) {
  detail::M3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.a[i][j] = R(i, j);
  return m;
}

arma::mat so3_of(const detail::V3& w) { return detail::skew(w.x, w.y, w.z); }

}  // namespace

arma::mat MatrixExp3(const arma::mat& so3mat) {
  check_shape("MatrixExp3", "so3mat", so3mat, 3, 3);
  const detail::V3 w{so3mat(2, 1), so3mat(0, 2), so3mat(1, 0)};
  const detail::Rp E = detail::screw_exp(detail::screw_of(detail::V6{w, {}}), 1.0);
  arma::mat R(3, 3, arma::fill::none);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = E.r.a[i][j];
  return R;
}

arma::mat MatrixLog3(const arma::mat& R) {
  check_shape("MatrixLog3", "R", R, 3, 3);
  // SPEC §6 rule 6: a non-finite entry anywhere gives an all-NaN result (the diagonal too).
  if (!R.is_finite()) return arma::mat(3, 3, arma::fill::value(arma::datum::nan));
  return so3_of(detail::log3(m3_of(R)).wt);
}

arma::mat RpToTrans(const arma::mat& R, const arma::vec& p) {
  check_shape("RpToTrans", "R", R, 3, 3);
  check_len("RpToTrans", "p", p, 3);
  arma::mat T(4, 4);
  for (arma::uword c = 0; c < 3; ++c) {
    for (arma::uword r = 0; r < 3; ++r) T(r, c) = R(r, c);
    T(3, c) = 0.0;
    T(c, 3) = p[c];
  }
  T(3, 3) = 1.0;
  return T;
}

std::pair<arma::mat, arma::vec> TransToRp(const arma::mat& T) {
  check_shape("TransToRp", "T", T, 4, 4);
  return {arma::mat(T.submat(0, 0, 2, 2)), arma::vec(T.submat(0, 3, 2, 3))};
}

arma::mat TransInv(const arma::mat& T) {
  check_shape("TransInv", "T", T, 4, 4);
  arma::mat out(4, 4, arma::fill::none);
  detail::store44(detail::rp_of44(T.memptr()).inv(), out.memptr());
  return out;
}

arma::mat VecTose3(const arma::vec& V) {
  check_len("VecTose3", "V", V, 6);
  arma::mat m(4, 4, arma::fill::zeros);
  m.submat(0, 0, 2, 2) = detail::skew(V[0], V[1], V[2]);
  m(0, 3) = V[3];
  m(1, 3) = V[4];
  m(2, 3) = V[5];
  return m;
}

arma::vec se3ToVec(const arma::mat& se3mat) {
  check_shape("se3ToVec", "se3mat", se3mat, 4, 4);
  return arma::vec{se3mat(2, 1), se3mat(0, 2), se3mat(1, 0),
                   se3mat(0, 3), se3mat(1, 3), se3mat(2, 3)};
}

arma::mat Adjoint(const arma::mat& T) {
  check_shape("Adjoint", "T", T, 4, 4);
  return detail::adjoint(detail::mat44(T));
}

arma::vec ScrewToAxis(const arma::vec& q, const arma::vec& s, double h) {
  check_len("ScrewToAxis", "q", q, 3);
  check_len("ScrewToAxis", "s", s, 3);
  const detail::V3 sv{s[0], s[1], s[2]};
  const detail::V3 v = detail::cross(detail::V3{q[0], q[1], q[2]}, sv) + sv * h;
  return arma::vec{s[0], s[1], s[2], v.x, v.y, v.z};
}

std::pair<arma::vec, double> AxisAng6(const arma::vec& expc6) {
  check_len("AxisAng6", "expc6", expc6, 6);
  double theta = detail::norm3(expc6[0], expc6[1], expc6[2]);
  if (NearZero(theta)) theta = detail::norm3(expc6[3], expc6[4], expc6[5]);
  if (theta == 0.0) return {arma::vec(6, arma::fill::zeros), 0.0};
  return {expc6 / theta, theta};
}

arma::mat MatrixExp6(const arma::mat& se3mat) {
  check_shape("MatrixExp6", "se3mat", se3mat, 4, 4);
  const double* m = se3mat.memptr();
  const detail::V6 S{{m[6], m[8], m[1]}, {m[12], m[13], m[14]}};  // (ω, v) of [S]
  arma::mat out(4, 4, arma::fill::none);
  detail::store44(detail::exp6(S), out.memptr());
  return out;
}

arma::mat MatrixLog6(const arma::mat& T) {
  check_shape("MatrixLog6", "T", T, 4, 4);
  // SPEC §6 rule 6: a non-finite entry in the top three rows gives NaN in all of them
  // (bottom row zero); the bottom row of T is not read.
  if (!T.rows(0, 2).is_finite()) {
    arma::mat m(4, 4, arma::fill::value(arma::datum::nan));
    m.row(3).zeros();
    return m;
  }
  const detail::V6 S = detail::log6(detail::rp_of44(T.memptr()));
  const double s[6] = {S.w.x, S.w.y, S.w.z, S.v.x, S.v.y, S.v.z};
  arma::mat m(4, 4, arma::fill::none);
  double* o = m.memptr();
  o[0] = 0.0;   o[4] = -s[2]; o[8] = s[1];   o[12] = s[3];
  o[1] = s[2];  o[5] = 0.0;   o[9] = -s[0];  o[13] = s[4];
  o[2] = -s[1]; o[6] = s[0];  o[10] = 0.0;   o[14] = s[5];
  o[3] = 0.0;   o[7] = 0.0;   o[11] = 0.0;   o[15] = 0.0;
  return m;
}

namespace {

// The SO(3) projection of a 3×3 block (SPEC §3.6); NaN if the SVD fails (non-finite input).
detail::mat33 project_so3(const detail::mat33& m) {
  arma::mat U;
  arma::mat V;
  arma::vec s;
  if (!arma::svd(U, s, V, arma::mat(m))) {
    detail::mat33 nan;
    nan.fill(arma::datum::nan);
    return nan;
  }
  detail::mat33 R = U * V.t();
  if (detail::det3(R) < 0.0) {
    // Nearest rotation: flip the direction of the smallest singular value.
    U.col(2) = -U.col(2);
    R = U * V.t();
  }
  return R;
}

}  // namespace

arma::mat ProjectToSO3(const arma::mat& mat) {
  check_shape("ProjectToSO3", "mat", mat, 3, 3);
  return project_so3(detail::to33(mat));
}

arma::mat ProjectToSE3(const arma::mat& mat) {
  check_shape("ProjectToSE3", "mat", mat, 4, 4);
  const detail::mat33 R = project_so3(detail::mat33(mat.submat(0, 0, 2, 2)));
  arma::mat T(4, 4);
  for (arma::uword c = 0; c < 3; ++c) {
    for (arma::uword r = 0; r < 3; ++r) T(r, c) = R(r, c);
    T(3, c) = 0.0;
    T(c, 3) = mat(c, 3);
  }
  T(3, 3) = 1.0;
  return T;
}

double DistanceToSO3(const arma::mat& mat) {
  check_shape("DistanceToSO3", "mat", mat, 3, 3);
  if (!mat.is_finite()) return arma::datum::nan;  // SPEC §6 rule 6
  const detail::M3 m = m3_of(mat);
  if (detail::det(m) > 0.0) return detail::orthonormality_error(m);  // ‖RᵀR − I‖_F
  return 1e9;
}

double DistanceToSE3(const arma::mat& mat) {
  check_shape("DistanceToSE3", "mat", mat, 4, 4);
  if (!mat.is_finite()) return arma::datum::nan;  // SPEC §6 rule 6
  const detail::mat33 R = mat.submat(0, 0, 2, 2);
  if (detail::det3(R) > 0.0) {
    const detail::mat33 RtR = R.t() * R;
    detail::mat44 d;
    for (arma::uword c = 0; c < 3; ++c) {
      for (arma::uword r = 0; r < 3; ++r) d(r, c) = RtR(r, c);
      d(c, 3) = 0.0;
    }
    for (arma::uword c = 0; c < 4; ++c) d(3, c) = mat(3, c);
    d.diag() -= 1.0;
    return detail::fro_norm(d);
  }
  return 1e9;
}

bool TestIfSO3(const arma::mat& mat) {
  check_shape("TestIfSO3", "mat", mat, 3, 3);
  return std::fabs(DistanceToSO3(mat)) < 1e-3;
}

bool TestIfSE3(const arma::mat& mat) {
  check_shape("TestIfSE3", "mat", mat, 4, 4);
  return std::fabs(DistanceToSE3(mat)) < 1e-3;
}

arma::mat ad(const arma::vec& V) {
  check_len("ad", "V", V, 6);
  const detail::mat33 W = detail::skew(V[0], V[1], V[2]);
  const detail::mat33 Vm = detail::skew(V[3], V[4], V[5]);
  arma::mat A(6, 6, arma::fill::zeros);
  A.submat(0, 0, 2, 2) = W;
  A.submat(3, 3, 5, 5) = W;
  A.submat(3, 0, 5, 2) = Vm;
  return A;
}

}  // namespace mr
