// Every IK solution of a 6R arm, analytically (see analytic_ik.hpp and docs/SPEC.md §11):
// the Paden–Kahan subproblems on fixed-size vectors, the family detection and the
// decomposition of each family into them. The subproblems carry (cos θ, sin θ) where it is
// algebraic and the rotations are built from the pair (Rodrigues); atan2 (by series, no libm
// call) gives the returned angles. On a chain that fits its family exactly a branch whose
// subproblems were all exact and well separated is exact by construction; every other one
// is checked by FK (the chain kernel, detail/chain.hpp) and, when within 1e-6·s, refined by
// the damped Gauss–Newton step (the fixed-size Cholesky, detail/spd.hpp). A solve allocates
// nothing: the candidates live in a fixed array on the stack.
#include "modern_robotics/analytic_ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <charconv>
#include <string>
#include <vector>

#include "detail/chain.hpp"
#include "detail/checks.hpp"
#include "detail/format.hpp"
#include "detail/spatial.hpp"
#include "detail/spd.hpp"
#include "modern_robotics/errors.hpp"

namespace mr {

namespace {

using detail::cross;
using detail::dot;
using detail::M3;
using detail::norm3;
using detail::num;
using detail::Rp;
using detail::V3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kExactTol = 1e-9;      // the exact flag, relative to s
constexpr double kAxisTol = 1e-9;       // p or target on the axis, relative to s
constexpr double kTwoRootTol = 1e-12;   // |c| < 1 − this: two roots
constexpr double kParallelSp2 = 1e-12;  // ‖ω₁ × ω₂‖ at or below: parallel (Subproblem2)
constexpr double kRefineTol = 1e-12;    // refinement threshold, relative to s
constexpr double kReachTol = 1e-6;      // above: an unreachable branch, unrefined
constexpr double kFitTol = 1e-11;       // the family fits exactly: every deviation at most
constexpr double kDedupeTol = 1e-9;
constexpr double kRigidTol = 1e-6;
constexpr int kRefineSteps = 3;

#define MR_AIK_INLINE inline __attribute__((always_inline))

// An integer-valued floor and ceil with libm's semantics (exact: every double at or beyond
// 2^52 in magnitude is already an integer; NaN and ±∞ pass through), without the libm call.
double floor_exact(double v) {
  if (!(std::fabs(v) < 4503599627370496.0)) return v;
  const double t = static_cast<double>(static_cast<long long>(v));
  return t > v ? t - 1.0 : t;
}
double ceil_exact(double v) {
  if (!(std::fabs(v) < 4503599627370496.0)) return v;
  const double t = static_cast<double>(static_cast<long long>(v));
  return t < v ? t + 1.0 : t;
}

// An angle in (−π, π].
double wrap_pi(double t) {
  if (t > -kPi && t <= kPi) return t;
  if (!std::isfinite(t)) return t;
  if (std::fabs(t) < 64.0) {
    while (t > kPi) t -= kTwoPi;
    while (t <= -kPi) t += kTwoPi;
    return t;
  }
  t = std::remainder(t, kTwoPi);
  if (t <= -kPi) t += kTwoPi;
  return t;
}

// An angle with its cosine and sine: the subproblems carry the pair where it is algebraic,
// the rotations are built from it, and atan2 gives the returned angle.
struct Ang {
  double t = 0.0, c = 1.0, s = 0.0;
};
MR_AIK_INLINE Ang ang_cs(double c, double s) {
  Ang a;
  a.c = c;
  a.s = s;
  a.t = std::atan2(s, c);
  if (a.t == -kPi) a.t = kPi;
  return a;
}
// A free angle (a continuum's): the pair by sin/cos, off the hot path.
Ang ang_free(double t) {
  Ang a;
  a.t = wrap_pi(t);
  a.c = std::cos(a.t);
  a.s = std::sin(a.t);
  return a;
}

// e^{[ω̂]θ} (Rodrigues, Eq. 3.51) from the unit ω̂ and (cos θ, sin θ).
MR_AIK_INLINE M3 rot_cs(const V3& w, double c, double s) {
  const double k = 1.0 - c;
  M3 r;
  r.a[0][0] = c + k * w.x * w.x;
  r.a[0][1] = k * w.x * w.y - s * w.z;
  r.a[0][2] = k * w.x * w.z + s * w.y;
  r.a[1][0] = k * w.x * w.y + s * w.z;
  r.a[1][1] = c + k * w.y * w.y;
  r.a[1][2] = k * w.y * w.z - s * w.x;
  r.a[2][0] = k * w.x * w.z - s * w.y;
  r.a[2][1] = k * w.y * w.z + s * w.x;
  r.a[2][2] = c + k * w.z * w.z;
  return r;
}
MR_AIK_INLINE M3 rot_cs(const V3& w, const Ang& a) { return rot_cs(w, a.c, a.s); }
// e^{[ω̂]θ} v without the matrix: c v + s ω̂ × v + (1 − c)(ω̂ᵀv) ω̂.
MR_AIK_INLINE V3 rotv(const V3& w, double c, double s, const V3& v) {
  return v * c + cross(w, v) * s + w * ((1.0 - c) * dot(w, v));
}
// Rot(ω̂, q, ±θ) p = q + e^{±[ω̂]θ}(p − q).
MR_AIK_INLINE V3 rotp(const V3& w, const V3& q, const Ang& a, const V3& p) { return q + rotv(w, a.c, a.s, p - q); }
MR_AIK_INLINE V3 rotp_inv(const V3& w, const V3& q, const Ang& a, const V3& p) {
  return q + rotv(w, a.c, -a.s, p - q);
}
MR_AIK_INLINE V3 apply(const Rp& t, const V3& p) { return detail::mul(t.r, p) + t.p; }
V3 unit(const V3& v) { return v * (1.0 / norm3(v)); }
// A unit vector perpendicular to the unit w.
V3 perpendicular(const V3& w) {
  const V3 a = std::fabs(w.x) <= std::fabs(w.y) && std::fabs(w.x) <= std::fabs(w.z)
                   ? V3{1, 0, 0}
                   : (std::fabs(w.y) <= std::fabs(w.z) ? V3{0, 1, 0} : V3{0, 0, 1});
  return unit(cross(w, a));
}

// --- the subproblems on checked, unit-direction inputs -----------------------------------
// `sc` is the scale of their tests (the chain's s for points, 1 for unit directions;
// the public functions' own), `free_angle` the angle returned for a continuum. `clean`:
// the answer is exact and well separated (docs/SPEC.md §11.3, "Each solution", step 1).

struct Sp {
  Ang a[2];
  std::size_t count = 0;
  bool continuum = false;
  bool clean = false;
};

constexpr double kSepRoot = 1e-6;   // SP3/SP4: |c| ≤ 1 − this
constexpr double kSepGap = 1e-10;   // SP1/SP2: length and axial mismatch, relative to s
constexpr double kSepLen = 1e-6;    // SP1: ‖u⊥‖, ‖v⊥‖ at least, relative to s; SP2: γ²/‖u‖²

// Rot(ω̂, ·, θ) u = v about an axis through the origin of u and v; `pair`: the (cos, sin)
// pair is wanted too (else only the angle).
MR_AIK_INLINE Sp sp1c(const V3& w, const V3& u, const V3& v, double sc, double free_angle,
                      bool pair = true) {
  const double wu = dot(w, u), wv = dot(w, v);
  const V3 up = u - w * wu, vp = v - w * wv;
  const double nu = std::sqrt(dot(up, up)), nv = std::sqrt(dot(vp, vp));
  Sp out;
  out.count = 1;
  if (nu <= kAxisTol * sc || nv <= kAxisTol * sc) {
    out.continuum = true;
    out.a[0] = ang_free(free_angle);
    return out;
  }
  const double x = dot(up, vp), y = dot(w, cross(up, vp));
  if (pair) {
    const double r = 1.0 / std::sqrt(x * x + y * y);
    out.a[0] = ang_cs(x * r, y * r);
  } else {
    out.a[0].t = std::atan2(y, x);
    if (out.a[0].t == -kPi) out.a[0].t = kPi;
  }
  out.clean = nu >= kSepLen * sc && nv >= kSepLen * sc && std::fabs(nu - nv) <= kSepGap * sc &&
              std::fabs(wu - wv) <= kSepGap * sc;
  return out;
}

// hᵀ Rot(ω̂, q, θ) p = d: A cos θ + B sin θ = d − hᵀq − hᵀu∥, θ = φ ± acos(c) with
// (cos φ, sin φ) = (A, B)/ρ; the pairs cos(φ ± α), sin(φ ± α) algebraically.
Sp sp4c(const V3& w, const V3& q, const V3& h, const V3& p, double d, double sc,
        double free_angle) {
  const V3 u = p - q;
  const double wu = dot(w, u);
  const V3 upar = w * wu;
  const V3 uperp = u - upar;
  const double A = dot(h, uperp), B = dot(h, cross(w, u)), C = dot(h, upar);
  const double rho = std::sqrt(A * A + B * B);
  const double rest = d - dot(h, q) - C;
  Sp out;
  if (rho <= kAxisTol * sc) {
    out.count = 1;
    out.continuum = true;
    out.a[0] = ang_free(free_angle);
    return out;
  }
  const double ca = A / rho, sa = B / rho;
  const double c = rest / rho;
  if (std::fabs(c) < 1.0 - kTwoRootTol) {
    const double r = std::sqrt((1.0 - c) * (1.0 + c));
    out.count = 2;
    out.a[0] = ang_cs(ca * c - sa * r, sa * c + ca * r);  // φ + α
    out.a[1] = ang_cs(ca * c + sa * r, sa * c - ca * r);  // φ − α
    out.clean = std::fabs(c) <= 1.0 - kSepRoot;
  } else {
    out.count = 1;
    out.a[0] = c > 0.0 ? ang_cs(ca, sa) : ang_cs(-ca, -sa);
  }
  return out;
}

// ‖Rot(ω̂, q, θ) p − target‖ = δ, through sp4c.
Sp sp3c(const V3& w, const V3& q, const V3& p, const V3& target, double delta, double sc,
        double free_angle) {
  const V3 v = target - q;
  const double nv = norm3(v);
  if (nv <= kAxisTol * sc) {
    Sp out;
    out.count = 1;
    out.continuum = true;
    out.a[0] = ang_free(free_angle);
    return out;
  }
  const V3 h = v * (1.0 / nv);
  const V3 u = p - q;
  const double d = dot(h, q) + (dot(u, u) + nv * nv - delta * delta) / (2.0 * nv);
  return sp4c(w, q, h, p, d, sc, free_angle);
}

struct Sp2 {
  Ang a[2][2];  // (θ₁, θ₂) per pair
  bool continuum[2] = {false, false};
  std::size_t count = 0;
  bool clean = false;
};

// R(ω̂₁,θ₁)R(ω̂₂,θ₂)u = v on unit, non-parallel axes through the origin.
Sp2 sp2c(const V3& w1, const V3& w2, const V3& u, const V3& v, double sc, double free1,
         double free2) {
  const double k = dot(w1, w2);
  const V3 n = cross(w1, w2);
  const double nn = dot(n, n);
  const double a1 = dot(w1, v), a2 = dot(w2, u);
  // 1 − k² computed as ‖ω̂₁ × ω̂₂‖²: the difference loses every digit for nearly parallel
  // axes (‖ω̂₁ × ω̂₂‖ ≈ 1e-9 gives 1 − k² = 0 or noise, and α, β = ∞ or NaN).
  const double den = nn;
  const double alpha = (a1 - k * a2) / den, beta = (a2 - k * a1) / den;
  const double uu = dot(u, u);
  const double g2 = (uu - alpha * alpha - beta * beta - 2.0 * alpha * beta * k) / nn;
  Sp2 out;
  double gammas[2] = {0.0, 0.0};
  if (g2 > 1e-12 * uu) {
    out.count = 2;
    gammas[0] = std::sqrt(g2);
    gammas[1] = -gammas[0];
  } else {
    out.count = 1;
  }
  bool cont = false;
  // Separated: two well-apart pairs, equal lengths, and each of the four angles a
  // separated SP1 (an intermediate point near an axis makes its angle ill-conditioned).
  bool sep = out.count == 2 && g2 >= kSepLen * uu &&
             std::fabs(std::sqrt(uu) - norm3(v)) <= kSepGap * sc;
  const V3 base = w1 * alpha + w2 * beta;
  for (std::size_t i = 0; i < out.count; ++i) {
    const V3 c = base + n * gammas[i];
    const Sp t2 = sp1c(w2, u, c, sc, free2);
    const Sp t1 = sp1c(w1, c, v, sc, free1);
    out.a[i][0] = t1.a[0];
    out.a[i][1] = t2.a[0];
    out.continuum[i] = t1.continuum || t2.continuum;
    cont = cont || out.continuum[i];
    sep = sep && t1.clean && t2.clean;
  }
  out.clean = sep && !cont;
  return out;
}

// The public subproblems: their own scale, and `exact` checked on the answer.
Sp sp1_public(const V3& w, const V3& q, const V3& p, const V3& target, bool& exact) {
  const V3 u = p - q, v = target - q;
  const double s = std::max({1.0, norm3(u), norm3(v)});
  const Sp out = sp1c(w, u, v, s, 0.0);
  exact = norm3(rotp(w, q, out.a[0], p) - target) <= kExactTol * s;
  return out;
}
Sp sp4_public(const V3& w, const V3& q, const V3& h, const V3& p, double d, bool& exact) {
  const double s = std::max({1.0, norm3(p - q), std::fabs(d)});
  const Sp out = sp4c(w, q, h, p, d, s, 0.0);
  exact = true;
  for (std::size_t k = 0; k < out.count; ++k)
    if (!(std::fabs(dot(h, rotp(w, q, out.a[k], p)) - d) <= kExactTol * s)) exact = false;
  return out;
}
Sp sp3_public(const V3& w, const V3& q, const V3& p, const V3& target, double delta,
              bool& exact) {
  const double s = std::max({1.0, norm3(p - q), norm3(target - q), delta});
  const Sp out = sp3c(w, q, p, target, delta, s, 0.0);
  exact = true;
  for (std::size_t k = 0; k < out.count; ++k)
    if (!(std::fabs(norm3(rotp(w, q, out.a[k], p) - target) - delta) <= kExactTol * s))
      exact = false;
  return out;
}
Sp2 sp2_public(const V3& w1, const V3& w2, const V3& q, const V3& p, const V3& target,
               bool& exact) {
  const V3 u = p - q, v = target - q;
  const double s = std::max({1.0, norm3(u), norm3(v)});
  const Sp2 out = sp2c(w1, w2, u, v, s, 0.0, 0.0);
  exact = true;
  for (std::size_t i = 0; i < out.count; ++i) {
    const V3 x = rotp(w1, q, out.a[i][0], rotp(w2, q, out.a[i][1], p));
    if (!(norm3(x - target) <= kExactTol * s)) exact = false;
  }
  return out;
}

// --- the public subproblems' checks ------------------------------------------------------

// The crate's messages (rust/src/analytic_ik.rs), word for word, so that both backends give
// the same ones: a number as Rust's `{}` (the shortest digits that read back, never an
// exponent; "NaN", "inf", "-inf").
std::string disp(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed);
  return std::string(buf, r.ptr);
}
void check_finite(const char* fn, const char* name, const double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]))
      throw invalid_value(std::string(fn) + ": " + name + "[" + std::to_string(i) + "] = " +
                          disp(x[i]) + " is not finite");
}
V3 vec3(const char* fn, const char* name, const arma::vec& v) {
  check_finite(fn, name, v.memptr(), 3);
  return {v(0), v(1), v(2)};
}
V3 direction(const char* fn, const char* name, const V3& x) {
  const double nx = norm3(x);
  if (nx == 0.0 || !std::isfinite(nx))
    throw invalid_value(std::string(fn) + ": " + name + " = [" + disp(x.x) + ", " + disp(x.y) +
                        ", " + disp(x.z) + "] is not a nonzero direction");
  // Divided, not multiplied by 1/‖x‖: that overflows for a subnormal x (∞·0 = NaN).
  return V3{x.x / nx, x.y / nx, x.z / nx};
}
void check_finite_scalar(const char* fn, const char* name, double x) {
  check_finite(fn, name, &x, 1);
}

SubproblemSolutions to_public(const Sp& s, bool exact) {
  SubproblemSolutions out;
  out.theta = {s.a[0].t, s.count > 1 ? s.a[1].t : 0.0};
  out.count = s.count;
  out.exact = exact;
  out.continuum = s.continuum;
  return out;
}

// --- the solver --------------------------------------------------------------------------

MR_AIK_INLINE V3 v3_at(const double* a, int i) { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }
void put3(double* a, int i, const V3& v) {
  a[3 * i] = v.x, a[3 * i + 1] = v.y, a[3 * i + 2] = v.z;
}

// The closest points of two non-parallel lines (q1, w1), (q2, w2) (unit directions).
struct Closest {
  V3 mid;
  double dist;
};
Closest closest(const V3& q1, const V3& w1, const V3& q2, const V3& w2) {
  const V3 r = q1 - q2;
  const double b = dot(w1, w2), d = dot(w1, r), e = dot(w2, r);
  const V3 n = cross(w1, w2);
  const double den = dot(n, n);  // 1 − b², without its cancellation for nearly parallel axes
  const double t1 = (b * e - d) / den, t2 = (e - b * d) / den;
  const V3 p1 = q1 + w1 * t1, p2 = q2 + w2 * t2;
  return {(p1 + p2) * 0.5, norm3(p1 - p2)};
}

// The solver's joints as the chain kernel reads them (the space screws, prepared).
struct SAxis {
  const double* s;
  detail::Screw operator()(std::size_t i) const {
    return detail::screw_of(detail::v6_of(s + 6 * i));
  }
};

std::string rename(const std::string& what, const char* from, const char* to) {
  const std::string f(from);
  if (what.compare(0, f.size(), f) == 0) return std::string(to) + what.substr(f.size());
  return what;
}
// The solver's messages under IKinAnalytic's name.
std::string renamed(const char* what) {
  std::string m = what;
  for (const char* from : {"AnalyticIkSolver::solve", "AnalyticIkSolver::new", "AnalyticIkSolver"})
    m = rename(m, from, "IKinAnalytic");
  return m;
}

}  // namespace

SubproblemSolutions Subproblem1(const arma::vec& omega, const arma::vec& q, const arma::vec& p,
                                const arma::vec& target) {
  const char* F = "Subproblem1";
  detail::check_len(F, "omega", omega, 3);
  detail::check_len(F, "q", q, 3);
  detail::check_len(F, "p", p, 3);
  detail::check_len(F, "target", target, 3);
  const V3 w0 = vec3(F, "omega", omega), qq = vec3(F, "q", q), pp = vec3(F, "p", p);
  const V3 tt = vec3(F, "target", target);
  const V3 w = direction(F, "omega", w0);
  bool exact = false;
  const Sp r = sp1_public(w, qq, pp, tt, exact);
  return to_public(r, exact);
}

Subproblem2Solutions Subproblem2(const arma::vec& omega1, const arma::vec& omega2,
                                 const arma::vec& q, const arma::vec& p,
                                 const arma::vec& target) {
  const char* F = "Subproblem2";
  detail::check_len(F, "omega1", omega1, 3);
  detail::check_len(F, "omega2", omega2, 3);
  detail::check_len(F, "q", q, 3);
  detail::check_len(F, "p", p, 3);
  detail::check_len(F, "target", target, 3);
  const V3 a1 = vec3(F, "omega1", omega1), a2 = vec3(F, "omega2", omega2);
  const V3 qq = vec3(F, "q", q), pp = vec3(F, "p", p), tt = vec3(F, "target", target);
  const V3 w1 = direction(F, "omega1", a1), w2 = direction(F, "omega2", a2);
  const double nc = norm3(cross(w1, w2));
  if (nc <= kParallelSp2)
    throw invalid_value(std::string(F) + ": omega1 and omega2 are parallel (‖ω̂₁ × ω̂₂‖ = " +
                        detail::fmt_e(nc) + " ≤ 1e-12)");
  bool exact = false;
  const Sp2 r = sp2_public(w1, w2, qq, pp, tt, exact);
  Subproblem2Solutions out;
  out.count = r.count;
  out.exact = exact;
  for (std::size_t i = 0; i < r.count; ++i) {
    out.theta[i] = {r.a[i][0].t, r.a[i][1].t};
    out.continuum = out.continuum || r.continuum[i];
  }
  return out;
}

SubproblemSolutions Subproblem3(const arma::vec& omega, const arma::vec& q, const arma::vec& p,
                                const arma::vec& target, double delta) {
  const char* F = "Subproblem3";
  detail::check_len(F, "omega", omega, 3);
  detail::check_len(F, "q", q, 3);
  detail::check_len(F, "p", p, 3);
  detail::check_len(F, "target", target, 3);
  const V3 w0 = vec3(F, "omega", omega);
  const V3 qq = vec3(F, "q", q), pp = vec3(F, "p", p), tt = vec3(F, "target", target);
  check_finite_scalar(F, "delta", delta);
  if (delta < 0.0)
    throw invalid_value(std::string(F) + ": delta = " + disp(delta) + " must be ≥ 0");
  const V3 w = direction(F, "omega", w0);
  bool exact = false;
  const Sp r = sp3_public(w, qq, pp, tt, delta, exact);
  return to_public(r, exact);
}

SubproblemSolutions Subproblem4(const arma::vec& omega, const arma::vec& q, const arma::vec& h,
                                const arma::vec& p, double d) {
  const char* F = "Subproblem4";
  detail::check_len(F, "omega", omega, 3);
  detail::check_len(F, "q", q, 3);
  detail::check_len(F, "h", h, 3);
  detail::check_len(F, "p", p, 3);
  const V3 w0 = vec3(F, "omega", omega), qq = vec3(F, "q", q), h0 = vec3(F, "h", h);
  const V3 pp = vec3(F, "p", p);
  check_finite_scalar(F, "d", d);
  const V3 w = direction(F, "omega", w0), hh = direction(F, "h", h0);
  bool exact = false;
  const Sp r = sp4_public(w, qq, hh, pp, d, exact);
  return to_public(r, exact);
}

const char* IkFamilyName(IkFamily family) noexcept {
  switch (family) {
    case IkFamily::SphericalWristTwoParallel:
      return "spherical_wrist_two_parallel";
    case IkFamily::SphericalWristTwoIntersecting:
      return "spherical_wrist_two_intersecting";
    case IkFamily::ThreeParallelTwoIntersecting:
      return "three_parallel_two_intersecting";
  }
  return "unknown";
}

AnalyticIkSolver::AnalyticIkSolver(IkForm form, const arma::mat& M, const arma::mat& screws,
                                   const arma::vec& lower, const arma::vec& upper,
                                   const AnalyticIkOptions& options)
    : options_(options) {
  const char* F = "AnalyticIkSolver";
  const char* list = form == IkForm::Space ? "Slist" : "Blist";
  detail::check_shape(F, "M", M, 4, 4);
  const std::size_t n = detail::check_screw_list(F, list, screws);
  detail::check_count(F, "lower", lower.n_elem, n, list, "columns");
  detail::check_count(F, "upper", upper.n_elem, n, list, "columns");
  // The domain checks, in the crate's order and with its messages (function
  // "AnalyticIkSolver::new").
  const char* FN = "AnalyticIkSolver::new";
  check_finite(FN, "M", M.memptr(), 16);
  check_finite(FN, list, screws.memptr(), screws.n_elem);
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = lower(i), hi = upper(i);
    const std::string j = std::string(FN) + ": joint " + std::to_string(i) + ": ";
    if (std::isnan(lo) || std::isnan(hi)) throw invalid_value(j + "a limit is NaN");
    if (lo > hi) throw invalid_value(j + "lower = " + disp(lo) + " > upper = " + disp(hi));
    if (lo == std::numeric_limits<double>::infinity() ||
        hi == -std::numeric_limits<double>::infinity())
      throw invalid_value(j + "limits [" + disp(lo) + ", " + disp(hi) + "] admit no value");
  }
  const double tau = options.detection_tolerance;
  if (!(tau > 0.0 && tau <= 1e-2))
    throw invalid_value(std::string(FN) + ": detection_tolerance = " + num(tau) +
                        " must be in (0, 1e-2]");
  if (n != 6)
    throw invalid_value(std::string(FN) + ": the chain has " + std::to_string(n) +
                        " joints; the analytic solver covers 6R arms only");

  // The space screws, their unit directions and points.
  const Rp home = detail::rp_of44(M.memptr());
  double S[36], W[6], What[18], Q[18], V[18];
  for (std::size_t c = 0; c < 6; ++c) {
    const detail::V6 b = detail::v6_of(screws.colptr(c));
    const detail::V6 sc = form == IkForm::Body ? home.ad(b) : b;
    detail::store6(sc, &S[6 * c]);
    const double nw = norm3(sc.w);
    if (!(nw > 0.0) || !std::isfinite(nw))
      throw invalid_value(std::string(FN) + ": joint " + std::to_string(c + 1) +
                          " is not revolute (ω = 0): the analytic solver needs revolute joints "
                          "of zero pitch");
    // Divided, not multiplied by 1/‖ω‖: for a subnormal ‖ω‖ the reciprocal overflows and a
    // zero entry of v would become 0·∞ = NaN (the crate divides too).
    const V3 wh{sc.w.x / nw, sc.w.y / nw, sc.w.z / nw};
    const V3 v{sc.v.x / nw, sc.v.y / nw, sc.v.z / nw};
    W[c] = nw;
    put3(What, static_cast<int>(c), wh);
    put3(V, static_cast<int>(c), v);
    put3(Q, static_cast<int>(c), cross(wh, v));
  }
  double s = std::max(1.0, norm3(home.p));
  for (int c = 0; c < 6; ++c) s = std::max(s, norm3(v3_at(Q, c)));
  double max_pitch = 0.0;  // for the exact fit below
  for (int c = 0; c < 6; ++c) {
    const double pitch = dot(v3_at(What, c), v3_at(V, c));
    max_pitch = std::max(max_pitch, std::fabs(pitch));
    if (std::isnan(pitch) || std::fabs(pitch) > tau * s)
      throw invalid_value(std::string(FN) + ": joint " + std::to_string(c + 1) + " has pitch " +
                          num(pitch) + " (|ω̂ᵀv| > τ·s = " + num(tau * s) +
                          "): the analytic solver needs revolute joints of zero pitch");
  }

  // Family detection (joints numbered 1–6 in the messages, as in docs/SPEC.md §11.3), the
  // crate's tests in its order.
  const auto wv = [&](int i) { return v3_at(What, i - 1); };
  const auto qv = [&](int i) { return v3_at(Q, i - 1); };
  const auto cross_norm = [&](int i, int j) { return norm3(cross(wv(i), wv(j))); };
  const auto parallel = [&](int i, int j) { return cross_norm(i, j) <= tau; };
  const auto meet = [&](int i, int j) { return closest(qv(i), wv(i), qv(j), wv(j)); };
  const auto intersect = [&](int i, int j) { return !parallel(i, j) && meet(i, j).dist <= tau * s; };
  const auto describe = [&](int i, int j) -> std::string {
    if (parallel(i, j)) return "are parallel";
    const double d = meet(i, j).dist;
    if (d <= tau * s) return "meet";
    return "are " + num(d) + " apart";
  };
  std::string wrist_why;
  if (intersect(4, 5) && intersect(5, 6)) {
    const double gap = norm3(meet(4, 5).mid - meet(5, 6).mid);
    if (!(gap <= tau * s))
      wrist_why = "joints 4–6 do not meet in a point (the 4–5 and 5–6 meeting points are " +
                  num(gap) + " apart)";
  } else if (intersect(4, 5)) {
    wrist_why = "joints 4–6 do not meet in a point (5–6 " + describe(5, 6) + ")";
  } else {
    wrist_why = "joints 4–6 do not meet in a point (4–5 " + describe(4, 5) + ")";
  }
  const bool wrist = wrist_why.empty();
  std::vector<std::string> why[3];
  if (!wrist) {
    why[0].push_back(wrist_why);
    why[1].push_back(wrist_why);
  }
  if (!parallel(2, 3)) why[0].push_back("joints 2–3 are not parallel (they " + describe(2, 3) + ")");
  if (parallel(1, 2)) why[0].push_back("joints 1–2 are parallel");
  bool found = false;
  if (wrist && why[0].empty()) {
    family_ = IkFamily::SphericalWristTwoParallel;
    found = true;
  } else if (wrist && intersect(1, 2)) {
    family_ = IkFamily::SphericalWristTwoIntersecting;
    put3(p12_, 0, meet(1, 2).mid);
    found = true;
  }
  if (!found) {
    if (!intersect(1, 2))
      why[1].push_back("joints 1–2 do not intersect (they " + describe(1, 2) + ")");
    if (!(parallel(2, 3) && parallel(3, 4) && parallel(2, 4)))
      why[2].push_back("joints 2–4 are not parallel");
    if (!intersect(5, 6))
      why[2].push_back("joints 5–6 do not intersect (they " + describe(5, 6) + ")");
    if (parallel(1, 2)) why[2].push_back("joints 1–2 are parallel");
    if (parallel(2, 5)) why[2].push_back("joints 2 and 5 are parallel");
    if (why[2].empty()) {
      family_ = IkFamily::ThreeParallelTwoIntersecting;
    } else {
      std::string msg = std::string(FN) + ": no analytic family covers the chain (";
      const IkFamily fams[3] = {IkFamily::SphericalWristTwoParallel,
                                IkFamily::SphericalWristTwoIntersecting,
                                IkFamily::ThreeParallelTwoIntersecting};
      for (int f = 0; f < 3; ++f) {
        msg += std::string(f ? "; " : "") + "not " + IkFamilyName(fams[f]) + ": ";
        for (std::size_t k = 0; k < why[f].size(); ++k) msg += (k ? " and " : "") + why[f][k];
      }
      throw invalid_value(msg + ")");
    }
  }
  double pw[3] = {0, 0, 0};
  put3(pw, 0, family_ == IkFamily::ThreeParallelTwoIntersecting ? meet(5, 6).mid : meet(4, 5).mid);

  // Does the chain fit its family exactly (every deviation the detection measured, over s,
  // at most 1e-11)? Then a clean branch is exact by construction (docs/SPEC.md §11.3).
  // Every pitch counts too: the subproblems model each joint as a pure rotation, so a pitch
  // the detection let through within τ would be an unmeasured error of its size.
  double dev = max_pitch / s;
  if (family_ == IkFamily::ThreeParallelTwoIntersecting) {
    dev = std::max({dev, cross_norm(2, 3), cross_norm(3, 4), cross_norm(2, 4), meet(5, 6).dist / s});
  } else {
    dev = std::max({dev, meet(4, 5).dist / s, meet(5, 6).dist / s,
                    norm3(meet(4, 5).mid - meet(5, 6).mid) / s});
    dev = std::max(dev, family_ == IkFamily::SphericalWristTwoParallel ? cross_norm(2, 3)
                                                                        : meet(1, 2).dist / s);
  }
  exact_fit_ = dev <= kFitTol;
  // The family's constants.
  const Rp minv = home.inv();
  detail::store(minv, minv_, minv_ + 9);
  put3(x6_, 0, perpendicular(wv(6)));
  put3(xh_, 0, perpendicular(wv(2)));
  hpw_ = dot(wv(2), v3_at(pw, 0));
  sg_[0] = dot(wv(3), wv(2)) >= 0.0 ? 1.0 : -1.0;
  sg_[1] = dot(wv(4), wv(2)) >= 0.0 ? 1.0 : -1.0;

  scale_ = s;
  std::copy(M.memptr(), M.memptr() + 16, m_);
  std::copy(S, S + 36, s_);
  std::copy(W, W + 6, w_);
  std::copy(What, What + 18, what_);
  std::copy(Q, Q + 18, q_);
  std::copy(pw, pw + 3, pw_);
  for (std::size_t i = 0; i < 6; ++i) lower_[i] = lower(i), upper_[i] = upper(i);
}

AnalyticIkSolver::AnalyticIkSolver(const Robot& robot, const AnalyticIkOptions& options)
    : AnalyticIkSolver(IkForm::Space, robot.M, robot.Slist, robot.lower, robot.upper, options) {}

IkFamily AnalyticIkSolver::family() const { return family_; }
std::size_t AnalyticIkSolver::dof() const { return 6; }
const AnalyticIkOptions& AnalyticIkSolver::options() const { return options_; }

std::size_t AnalyticIkSolver::solve_raw(const Rp& target, const double* ref,
                                        std::array<AnalyticIkSolution, 8>& buf) const {
  const auto wv = [this](int i) { return v3_at(what_, i - 1); };
  const auto qv = [this](int i) { return v3_at(q_, i - 1); };
  const double S = scale_;
  // Free angles (unit-axis angles) of a singular branch: the reference's, else 0.
  double fr[7] = {0, 0, 0, 0, 0, 0, 0};
  if (ref)
    for (int i = 0; i < 6; ++i) fr[i + 1] = wrap_pi(ref[i] * w_[i]);

  const Rp tm = target * detail::rp_of(minv_, minv_ + 9);  // T M⁻¹
  const M3& Rq = tm.r;

  struct Raw {
    double t[7];
    bool cont;
    bool clean;
  };
  Raw raw[8];
  std::size_t nraw = 0;
  const auto push = [&](const double* t, bool cont, bool clean) {
    Raw& x = raw[nraw++];
    for (int i = 1; i <= 6; ++i) x.t[i] = t[i];  // each in (−π, π] already
    x.cont = cont;
    x.clean = clean && !cont;
  };
  // The spherical wrist's (θ₄, θ₅, θ₆) for R₁R₂R₃ = r123.
  const V3 x6 = v3_at(x6_, 0);
  const auto wrist = [&](double* t, const M3& r123, bool cont, bool clean) {
    const M3 rw = detail::mul(detail::transpose(r123), Rq);
    const V3 w4 = wv(4), w5 = wv(5), w6 = wv(6);
    const Sp2 a = sp2c(w4, w5, w6, detail::mul(rw, w6), 1.0, fr[4], fr[5]);
    const V3 rwx = detail::mul(rw, x6);
    for (std::size_t k = 0; k < a.count; ++k) {
      const Ang& a4 = a.a[k][0];
      const Ang& a5 = a.a[k][1];
      t[4] = a4.t;
      t[5] = a5.t;
      const V3 y = rotv(w5, a5.c, -a5.s, rotv(w4, a4.c, -a4.s, rwx));
      const Sp b = sp1c(w6, x6, y, 1.0, fr[6], false);
      t[6] = b.a[0].t;
      push(t, cont || a.continuum[k] || b.continuum, clean && a.clean && b.clean);
    }
  };

  const V3 pw = v3_at(pw_, 0);
  double t[7] = {0, 0, 0, 0, 0, 0, 0};
  if (family_ == IkFamily::SphericalWristTwoParallel) {
    const V3 pbar = apply(tm, pw);
    const V3 h = wv(2), w1 = wv(1), w2 = wv(2), w3 = wv(3), q1 = qv(1), q2 = qv(2), q3 = qv(3);
    const Sp s1 = sp4c(-w1, q1, h, pbar, hpw_, S, fr[1]);
    for (std::size_t i1 = 0; i1 < s1.count; ++i1) {
      const Ang& a1 = s1.a[i1];
      t[1] = a1.t;
      const V3 x = rotp_inv(w1, q1, a1, pbar);
      const Sp s3 = sp3c(w3, q3, pw, q2, norm3(x - q2), S, fr[3]);
      const M3 r1 = rot_cs(w1, a1);
      for (std::size_t i3 = 0; i3 < s3.count; ++i3) {
        const Ang& a3 = s3.a[i3];
        t[3] = a3.t;
        const Sp s2 = sp1c(w2, rotp(w3, q3, a3, pw) - q2, x - q2, S, fr[2]);
        t[2] = s2.a[0].t;
        const M3 r123 = detail::mul(detail::mul(r1, rot_cs(w2, s2.a[0])), rot_cs(w3, a3));
        wrist(t, r123, s1.continuum || s3.continuum || s2.continuum,
              s1.clean && s3.clean && s2.clean);
      }
    }
  } else if (family_ == IkFamily::SphericalWristTwoIntersecting) {
    const V3 pbar = apply(tm, pw);
    const V3 p12 = v3_at(p12_, 0);
    const V3 w1 = wv(1), w2 = wv(2), w3 = wv(3), q3 = qv(3);
    const Sp s3 = sp3c(w3, q3, pw, p12, norm3(pbar - p12), S, fr[3]);
    for (std::size_t i3 = 0; i3 < s3.count; ++i3) {
      const Ang& a3 = s3.a[i3];
      t[3] = a3.t;
      const Sp2 s12 = sp2c(w1, w2, rotp(w3, q3, a3, pw) - p12, pbar - p12, S, fr[1], fr[2]);
      const M3 r3 = rot_cs(w3, a3);
      for (std::size_t k = 0; k < s12.count; ++k) {
        t[1] = s12.a[k][0].t;
        t[2] = s12.a[k][1].t;
        const M3 r123 =
            detail::mul(detail::mul(rot_cs(w1, s12.a[k][0]), rot_cs(w2, s12.a[k][1])), r3);
        wrist(t, r123, s3.continuum || s12.continuum[k], s3.clean && s12.clean);
      }
    }
  } else {
    const V3 h = wv(2), w1 = wv(1), w2 = wv(2), w3 = wv(3), w5 = wv(5), w6 = wv(6);
    const V3 q1 = qv(1), q2 = qv(2), q3 = qv(3), q5 = qv(5), q6 = qv(6), c4 = qv(4);
    const double sg3 = sg_[0], sg4 = sg_[1];
    const V3 xh = v3_at(xh_, 0);
    const V3 zero{};
    const Sp s1 = sp4c(-w1, q1, h, apply(tm, pw), hpw_, S, fr[1]);
    const V3 rw6 = detail::mul(Rq, w6);
    for (std::size_t i1 = 0; i1 < s1.count; ++i1) {
      const Ang& a1 = s1.a[i1];
      t[1] = a1.t;
      const M3 r1 = rot_cs(w1, a1);
      const M3 r1tr = detail::mul(detail::transpose(r1), Rq);  // R₁ᵀR'
      const Sp s5 = sp4c(w5, zero, h, w6, dot(h, detail::tmul(r1, rw6)), 1.0, fr[5]);
      const V3 u6 = detail::tmul(r1tr, h);
      for (std::size_t i5 = 0; i5 < s5.count; ++i5) {
        const Ang& a5 = s5.a[i5];
        t[5] = a5.t;
        const Sp s6 = sp1c(w6, u6, rotv(w5, a5.c, -a5.s, h), 1.0, fr[6]);
        const Ang& a6 = s6.a[0];
        t[6] = a6.t;
        // R(h, ψ) = R₁ᵀR'R₆ᵀR₅ᵀ, applied to xh.
        const V3 y = detail::mul(r1tr, rotv(w6, a6.c, -a6.s, rotv(w5, a5.c, -a5.s, xh)));
        const Sp sp = sp1c(h, xh, y, 1.0, 0.0, false);
        const double psi = sp.a[0].t;
        // G c₄ = e₁⁻¹ T M⁻¹ e₆⁻¹ e₅⁻¹ c₄.
        const V3 gc4 =
            rotp_inv(w1, q1, a1, apply(tm, rotp_inv(w6, q6, a6, rotp_inv(w5, q5, a5, c4))));
        const Sp s3 = sp3c(w3, q3, c4, q2, norm3(gc4 - q2), S, fr[3]);
        const bool clean = s1.clean && s5.clean && s6.clean && sp.clean && s3.clean;
        const bool cont = s1.continuum || s5.continuum || s6.continuum;
        for (std::size_t i3 = 0; i3 < s3.count; ++i3) {
          const Ang& a3 = s3.a[i3];
          t[3] = a3.t;
          const Sp s2 = sp1c(w2, rotp(w3, q3, a3, c4) - q2, gc4 - q2, S, fr[2], false);
          t[2] = s2.a[0].t;
          t[4] = wrap_pi(sg4 * (psi - t[2] - sg3 * t[3]));
          push(t, cont || s3.continuum || s2.continuum, clean && s2.clean);
        }
      }
    }
  }

  // Check (where needed), refine, flag, wrap and dedupe each candidate.
  const Rp home = detail::rp_of44(m_);
  const SAxis axis{s_};
  const auto max_local = [&](const Rp& pose) {
    double out[6];
    detail::store6(detail::error_in_target(target, pose), out);
    double m = 0.0;
    for (double x : out) m = std::max(m, std::fabs(x));
    return std::isnan(out[0] + out[1] + out[2] + out[3] + out[4] + out[5])
               ? std::numeric_limits<double>::infinity()
               : m;
  };
  // The subproblems treat R' as a rotation: a target whose R is off SO(3) by more than
  // rounding (the rigidity test admits 1e-6) is met by no θ, so no branch of it is exact by
  // construction; each is evaluated.
  const bool trusted = exact_fit_ && detail::orthonormality_error(target.r) <= kFitTol;
  std::size_t count = 0;
  for (std::size_t c = 0; c < nraw; ++c) {
    double th[6];
    for (int i = 0; i < 6; ++i) th[i] = raw[c].t[i + 1] / w_[i];
    bool exact = true;
    if (!(trusted && raw[c].clean)) {
      const detail::VecView qview{th, 1};
      double err = max_local(detail::poe_space(6, axis, qview) * home);
      if (err > kRefineTol * S && err <= kReachTol * S) {
        std::array<std::array<double, 6>, 6> jac{};
        const auto col = [&jac](std::size_t i) { return jac[i].data(); };
        Rp fk = detail::jacobian_space_at_tip(home, 6, axis, qview, col);
        detail::V6 es = detail::error_in_space(fk, target);
        double cost = 0.5 * dot(es, es);
        for (int step = 0; step < kRefineSteps && err > kRefineTol * S; ++step) {
          double fro = 0.0;
          for (const auto& cc : jac)
            for (double x : cc) fro += x * x;
          const double lambda = 1e-12 * (fro + 1.0);
          double a[36] = {};
          for (int k = 0; k < 6; ++k) a[7 * k] = lambda;
          for (const auto& cc : jac)
            for (int cl = 0; cl < 6; ++cl)
              for (int rw = cl; rw < 6; ++rw) a[rw + 6 * cl] += cc[rw] * cc[cl];
          detail::Cholesky<6> chol;
          if (!chol.factor(a)) break;
          double y[6];
          detail::store6(es, y);
          chol.solve(y);
          double trial[6];
          for (int i = 0; i < 6; ++i) {
            double d = 0.0;
            for (int k = 0; k < 6; ++k) d += jac[i][k] * y[k];
            trial[i] = th[i] + d;
          }
          std::array<std::array<double, 6>, 6> jt{};
          const auto colt = [&jt](std::size_t i) { return jt[i].data(); };
          const Rp fkt =
              detail::jacobian_space_at_tip(home, 6, axis, detail::VecView{trial, 1}, colt);
          const detail::V6 et = detail::error_in_space(fkt, target);
          const double ct = 0.5 * dot(et, et);
          if (!(ct < cost)) break;
          std::copy(trial, trial + 6, th);
          jac = jt;
          fk = fkt;
          es = et;
          cost = ct;
          err = max_local(fk);
        }
      }
      exact = err <= kExactTol * S;
    }
    AnalyticIkSolution sol;
    sol.exact = exact;
    sol.continuum = raw[c].cont;
    sol.within_limits = true;
    // How far the whole turns of wrapping move the tip: a turn of a joint of pitch h is a
    // translation by 2π·h along its axis (zero for a joint of zero pitch).
    double shift = 0.0;
    for (int i = 0; i < 6; ++i) {
      double x = th[i];
      if (w_[i] != 1.0 || !(x > -kPi && x <= kPi)) x = wrap_pi(th[i] * w_[i]) / w_[i];
      const double lo = lower_[i], hi = upper_[i];
      // Without a reference an x within the limits stays (no turn is nearer itself).
      if (ref || !(x >= lo && x <= hi)) {
        const double turn = kTwoPi / w_[i];
        // Whole turns k with x + k·turn in [lo, hi].
        const double kmin = ceil_exact((lo - x) / turn), kmax = floor_exact((hi - x) / turn);
        if (kmin <= kmax) {
          const double goal = ref ? ref[i] : x;
          const double kr = (goal - x) / turn;
          double k = floor_exact(kr);
          if (kr - k > 0.5) k += 1.0;
          k = std::clamp(k, kmin, kmax);
          if (k != 0.0) x += k * turn;
        }
        if (!(x >= lo && x <= hi)) sol.within_limits = false;
      }
      sol.theta[i] = x;
      // Into (−π, π] or into the limits alike: any turn counts.
      if (x != th[i]) {
        // The constructor's pitch, ω̂ᵀv/‖ω‖, of the space screw.
        const detail::V6 si = detail::v6_of(s_ + 6 * i);
        const double wi = w_[i];
        const double pitch = dot(V3{si.w.x / wi, si.w.y / wi, si.w.z / wi},
                                 V3{si.v.x / wi, si.v.y / wi, si.v.z / wi});
        shift += std::fabs((x - th[i]) * w_[i] * pitch);
      }
    }
    // A branch whose arithmetic overflowed (lengths whose squares leave the double range, a
    // target or a chain beyond ~1e154) is dropped: every θ returned is finite (docs/SPEC.md
    // §11.3 step 3).
    bool finite = true;
    for (double x : sol.theta) finite = finite && std::isfinite(x);
    if (!finite) continue;
    // The flags are the returned θ's: a wrap that moved a joint of nonzero pitch moved the
    // tip, so the solution is evaluated again where it now is.
    if (shift != 0.0) {
      const detail::VecView qview{sol.theta.data(), 1};
      sol.exact = max_local(detail::poe_space(6, axis, qview) * home) <= kExactTol * S;
    }
    // Dedupe against the solutions kept so far (angles modulo a turn).
    bool dup = false;
    for (std::size_t k = 0; k < count && !dup; ++k) {
      bool same = true;
      for (int i = 0; i < 6 && same; ++i) {
        const double d0 = sol.theta[i] - buf[k].theta[i];
        if (std::fabs(d0) <= kDedupeTol) continue;
        const double turn = kTwoPi / w_[i];
        // Within half a turn of 0 and not within the tolerance: different.
        if (std::fabs(d0) < 0.5 * turn) {
          same = false;
          continue;
        }
        const double d = d0 - floor_exact(d0 / turn + 0.5) * turn;
        if (!(std::fabs(d) <= kDedupeTol)) same = false;
      }
      if (same) {
        dup = true;
        buf[k].exact = buf[k].exact || sol.exact;
      }
    }
    if (!dup) buf[count++] = sol;
  }
  if (ref) {
    double dist[8];
    for (std::size_t k = 0; k < count; ++k) {
      double acc = 0.0;
      for (int i = 0; i < 6; ++i) acc += (buf[k].theta[i] - ref[i]) * (buf[k].theta[i] - ref[i]);
      dist[k] = acc;
    }
    // Stable insertion sort by distance.
    for (std::size_t a = 1; a < count; ++a) {
      const AnalyticIkSolution x = buf[a];
      const double dx = dist[a];
      std::size_t b = a;
      while (b > 0 && dist[b - 1] > dx) {
        buf[b] = buf[b - 1];
        dist[b] = dist[b - 1];
        --b;
      }
      buf[b] = x;
      dist[b] = dx;
    }
  }
  return count;
}

void AnalyticIkSolver::solve(const arma::mat& T, std::vector<AnalyticIkSolution>& out,
                             const AnalyticIkQuery& query) const {
  const char* F = "AnalyticIkSolver::solve";
  detail::check_shape(F, "T", T, 4, 4);
  if (query.reference) detail::check_count(F, "reference", query.reference->n_elem, 6, "the chain", "joints");
  check_finite(F, "T", T.memptr(), 16);
  const double* ref = nullptr;
  if (query.reference) {
    ref = query.reference->memptr();
    check_finite(F, "reference", ref, 6);
  }
  const Rp target = detail::rp_of44(T.memptr());
  const double off = detail::orthonormality_error(target.r);
  const double bottom =
      std::abs(T(3, 0)) + std::abs(T(3, 1)) + std::abs(T(3, 2)) + std::abs(T(3, 3) - 1.0);
  const double det = detail::det(target.r);
  if (!(off <= kRigidTol && bottom <= kRigidTol && det > 0.0))
    throw invalid_value(std::string(F) + ": T is not a rigid transform (‖RᵀR − I‖ = " +
                        detail::fmt_e(off) + ", det R = " + disp(det) + ", bottom row off by " +
                        detail::fmt_e(bottom) + ")");
  std::array<AnalyticIkSolution, 8> buf;
  const std::size_t count = solve_raw(target, ref, buf);
  out.clear();
  for (std::size_t k = 0; k < count; ++k)
    if (!query.within_limits_only || buf[k].within_limits) out.push_back(buf[k]);
}

std::vector<AnalyticIkSolution> AnalyticIkSolver::solve(const arma::mat& T,
                                                        const AnalyticIkQuery& query) const {
  std::vector<AnalyticIkSolution> out;
  out.reserve(8);
  solve(T, out, query);
  return out;
}

std::vector<AnalyticIkSolution> IKinAnalytic(const arma::mat& Slist, const arma::mat& M,
                                             const arma::mat& T) {
  try {
    const std::size_t n = Slist.n_rows == 6 ? Slist.n_cols : 0;
    const double inf = std::numeric_limits<double>::infinity();
    arma::vec lo(n), hi(n);
    lo.fill(-inf);
    hi.fill(inf);
    const AnalyticIkSolver solver(IkForm::Space, M, Slist, lo, hi);
    return solver.solve(T);
  } catch (const dimension_mismatch& e) {
    throw dimension_mismatch(renamed(e.what()));
  } catch (const invalid_value& e) {
    throw invalid_value(renamed(e.what()));
  }
}

}  // namespace mr
