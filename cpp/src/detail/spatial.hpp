// The rigid-body algebra every algorithm of the library is written in (private header, not
// installed): one set of small fixed-size types (V3, M3, V6, M6, the rigid transform Rp),
// the adjoint maps, the spatial cross products, the one screw exponential and the one
// SO(3)/SE(3) logarithm. Everything is plain doubles on the stack: no Armadillo object and
// no heap allocation, so the per-joint loops of the chain algorithms (chain.hpp) allocate
// nothing.
//
// Conventions: twists are V6{ω, v} (angular first), wrenches V6{m, f}; M3 is row-major
// (a[row][col]); loaders and stores take Armadillo's column-major buffers.
#ifndef MODERN_ROBOTICS_DETAIL_SPATIAL_HPP
#define MODERN_ROBOTICS_DETAIL_SPATIAL_HPP

#include <cmath>
#include <cstddef>
#include <limits>

// The small maps the per-joint loops call many times per link (the adjoints, the spatial
// cross products): always inlined, so that the optimiser sees a loop body whole instead of
// a call per 6-vector.
#if defined(__GNUC__) || defined(__clang__)
#define MR_SPATIAL_INLINE inline __attribute__((always_inline))
#define MR_SPATIAL_LAMBDA_INLINE __attribute__((always_inline))
#else
#define MR_SPATIAL_INLINE inline
#define MR_SPATIAL_LAMBDA_INLINE
#endif

namespace mr::detail {

/// A 3-vector.
struct V3 {
  double x = 0, y = 0, z = 0;
};
/// A 3×3 matrix, row-major.
struct M3 {
  double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};
/// A twist [ω; v] or a wrench [m; f].
struct V6 {
  V3 w, v;
};
/// A 6×6 matrix (spatial inertias), row-major.
struct M6 {
  double a[6][6] = {};
};

inline V3 operator+(const V3& p, const V3& q) { return {p.x + q.x, p.y + q.y, p.z + q.z}; }
inline V3 operator-(const V3& p, const V3& q) { return {p.x - q.x, p.y - q.y, p.z - q.z}; }
inline V3 operator-(const V3& p) { return {-p.x, -p.y, -p.z}; }
inline V3 operator*(const V3& p, double s) { return {p.x * s, p.y * s, p.z * s}; }
inline double dot(const V3& p, const V3& q) { return p.x * q.x + p.y * q.y + p.z * q.z; }
/// p × q.
inline V3 cross(const V3& p, const V3& q) {
  return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
}
inline V6 operator+(const V6& p, const V6& q) { return {p.w + q.w, p.v + q.v}; }
inline V6 operator-(const V6& p) { return {-p.w, -p.v}; }
inline V6 operator-(const V6& p, const V6& q) { return {p.w - q.w, p.v - q.v}; }
inline V6 operator*(const V6& p, double s) { return {p.w * s, p.v * s}; }
inline double dot(const V6& p, const V6& q) { return dot(p.w, q.w) + dot(p.v, q.v); }

/// m p.
inline V3 mul(const M3& m, const V3& p) {
  return {m.a[0][0] * p.x + m.a[0][1] * p.y + m.a[0][2] * p.z,
          m.a[1][0] * p.x + m.a[1][1] * p.y + m.a[1][2] * p.z,
          m.a[2][0] * p.x + m.a[2][1] * p.y + m.a[2][2] * p.z};
}
/// mᵀ p.
inline V3 tmul(const M3& m, const V3& p) {
  return {m.a[0][0] * p.x + m.a[1][0] * p.y + m.a[2][0] * p.z,
          m.a[0][1] * p.x + m.a[1][1] * p.y + m.a[2][1] * p.z,
          m.a[0][2] * p.x + m.a[1][2] * p.y + m.a[2][2] * p.z};
}
/// p q.
inline M3 mul(const M3& p, const M3& q) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.a[i][j] = p.a[i][0] * q.a[0][j] + p.a[i][1] * q.a[1][j] + p.a[i][2] * q.a[2][j];
  return r;
}
/// mᵀ.
inline M3 transpose(const M3& m) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = m.a[j][i];
  return r;
}
/// [w], the so(3) matrix of w (Eq. 3.30).
inline M3 skew(const V3& w) {
  M3 r;
  r.a[0][1] = -w.z;
  r.a[0][2] = w.y;
  r.a[1][0] = w.z;
  r.a[1][2] = -w.x;
  r.a[2][0] = -w.y;
  r.a[2][1] = w.x;
  return r;
}
/// The 3×3 identity.
inline M3 identity3() {
  M3 r;
  r.a[0][0] = r.a[1][1] = r.a[2][2] = 1.0;
  return r;
}
/// det m by cofactors along the first row (NaN propagates).
inline double det(const M3& m) {
  return m.a[0][0] * (m.a[1][1] * m.a[2][2] - m.a[1][2] * m.a[2][1]) -
         m.a[0][1] * (m.a[1][0] * m.a[2][2] - m.a[1][2] * m.a[2][0]) +
         m.a[0][2] * (m.a[1][0] * m.a[2][1] - m.a[1][1] * m.a[2][0]);
}
/// ‖mᵀm − I‖_F, how far m is from orthonormal (0 for a rotation, up to rounding).
inline double orthonormality_error(const M3& m) {
  const M3 g = mul(transpose(m), m);
  double acc = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double d = g.a[i][j] - (i == j ? 1.0 : 0.0);
      acc += d * d;
    }
  return std::sqrt(acc);
}

/// m x for a 6×6 m.
MR_SPATIAL_INLINE V6 mul(const M6& m, const V6& x) {
  const double xv[6] = {x.w.x, x.w.y, x.w.z, x.v.x, x.v.y, x.v.z};
  double r[6];
  for (int i = 0; i < 6; ++i) {
    double s = 0;
    for (int j = 0; j < 6; ++j) s += m.a[i][j] * xv[j];
    r[i] = s;
  }
  return {{r[0], r[1], r[2]}, {r[3], r[4], r[5]}};
}

/// [ad_V] X = [ω × x_ω; v × x_ω + ω × x_v] (Eq. 8.38).
MR_SPATIAL_INLINE V6 ad_mul(const V6& v, const V6& x) {
  return {cross(v.w, x.w), cross(v.v, x.w) + cross(v.w, x.v)};
}
/// [ad_V]ᵀ F = [−(ω × m + v × f); −ω × f].
MR_SPATIAL_INLINE V6 ad_tr_mul(const V6& v, const V6& f) {
  return {-(cross(v.w, f.w) + cross(v.v, f.v)), -cross(v.w, f.v)};
}

/// ‖(x, y, z)‖ without overflow or underflow (SPEC §6 rule 3): the plain √(x² + y² + z²)
/// where that is exact to rounding, std::hypot otherwise. NaN propagates (the plain sum is
/// NaN exactly when an entry is; libstdc++'s three-argument hypot would drop it).
inline double norm3(double x, double y, double z) {
  const double r = std::sqrt(x * x + y * y + z * z);
  if ((r > 1e-150 && r < 1e150) || std::isnan(r)) return r;
  // libstdc++'s three-argument hypot gives NaN for an infinite entry (∞/∞): ∞ it is.
  if (std::isinf(x) || std::isinf(y) || std::isinf(z)) return HUGE_VAL;
  return std::hypot(x, y, z);
}
inline double norm3(const V3& p) { return norm3(p.x, p.y, p.z); }

/// A rigid transformation T = (R, p) (Eq. 3.62).
struct Rp {
  M3 r = identity3();
  V3 p;

  /// T⁻¹ = (Rᵀ, −Rᵀp) (Eq. 3.64).
  Rp inv() const {
    Rp t;
    t.r = transpose(r);
    t.p = -mul(t.r, p);
    return t;
  }
  /// T T' = (R R', R p' + p).
  Rp operator*(const Rp& o) const {
    Rp t;
    t.r = mul(r, o.r);
    t.p = mul(r, o.p) + p;
    return t;
  }
  /// [Ad_T] V = [Rω; p × Rω + Rv] (Eq. 3.83).
  MR_SPATIAL_INLINE V6 ad(const V6& v) const {
    const V3 w = mul(r, v.w);
    return {w, cross(p, w) + mul(r, v.v)};
  }
  /// [Ad_T]ᵀ F = [Rᵀ(m − p × f); Rᵀ f] (the wrench map of Eq. 3.98).
  MR_SPATIAL_INLINE V6 ad_tr(const V6& f) const { return {tmul(r, f.w - cross(p, f.v)), tmul(r, f.v)}; }
};

/// (R, p) of a column-major 4×4 buffer (the bottom row is not read).
inline Rp rp_of44(const double* m) {
  Rp t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.r.a[i][j] = m[i + 4 * j];
  t.p = {m[12], m[13], m[14]};
  return t;
}
/// Writes T as a column-major 4×4 buffer with bottom row (0, 0, 0, 1).
inline void store44(const Rp& t, double* m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i + 4 * j] = t.r.a[i][j];
  m[3] = m[7] = m[11] = 0.0;
  m[12] = t.p.x;
  m[13] = t.p.y;
  m[14] = t.p.z;
  m[15] = 1.0;
}
/// (R, p) of a row-major 3×3 buffer r and a 3-vector p.
inline Rp rp_of(const double* r, const double* p) {
  Rp t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.r.a[i][j] = r[3 * i + j];
  t.p = {p[0], p[1], p[2]};
  return t;
}
/// Writes T's rotation as a row-major 3×3 buffer r and its translation into p.
inline void store(const Rp& t, double* r, double* p) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = t.r.a[i][j];
  p[0] = t.p.x, p[1] = t.p.y, p[2] = t.p.z;
}
/// A V6 from 6 consecutive doubles (ω first).
inline V6 v6_of(const double* s) { return {{s[0], s[1], s[2]}, {s[3], s[4], s[5]}}; }
/// Writes a V6 as 6 consecutive doubles.
inline void store6(const V6& s, double* out) {
  out[0] = s.w.x, out[1] = s.w.y, out[2] = s.w.z;
  out[3] = s.v.x, out[4] = s.v.y, out[5] = s.v.z;
}
/// The symmetric part ½(G + Gᵀ) of a column-major 6×6 buffer (SPEC §6 rule 2: every
/// algorithm uses the symmetric part of each spatial inertia).
inline M6 sym6_of(const double* g) {
  M6 out;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out.a[i][j] = 0.5 * (g[i + 6 * j] + g[j + 6 * i]);
  return out;
}

/// A screw axis S = (ω, v) prepared for its exponential: S = w (ω̂, v̂) with w = ‖ω‖ and
/// ω̂ a unit vector, or, for ω = 0 (a pure translation), w = 1, ω̂ = 0, v̂ = v. When v/w
/// overflows for a finite S (‖ω‖ tiny next to ‖v‖, e.g. (0, 0, 1e-310, 1, 0, 0)), v̂ holds v
/// itself and near_prismatic is set (SPEC §6 rule 4; screw_exp).
struct Screw {
  V6 s;                         ///< the axis S itself
  V3 w_hat;                     ///< ω̂
  V3 v_hat;                     ///< v̂, or v when near_prismatic
  double w;                     ///< the scale w
  bool near_prismatic = false;  ///< v/w overflows: v_hat is v
};

/// Are all three entries finite?
inline bool finite3(const V3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// Prepares S for screw_exp (‖ω‖ scale-safe, SPEC §6 rules 3 and 4).
/// Beyond this |v/‖ω‖| a screw is exponentiated in its near-prismatic form (v kept, Eq. 3.88
/// divided by ‖ω‖); below it ω̂ × v̂ and ω̂ × (ω̂ × v̂) stay under 8e306, far from overflow
/// (SPEC §6 rule 4).
constexpr double kNearPrismaticVHat = 1e306;

inline Screw screw_of(const V6& s) {
  Screw a{s, {}, s.v, 1.0, false};
  const double w = norm3(s.w);
  if (w != 0.0) {
    const double inv = 1.0 / w;
    a.w = w;
    if (std::isfinite(inv) || !std::isfinite(w)) {
      a.w_hat = s.w * inv;
      a.v_hat = s.v * inv;
    } else {
      // ‖ω‖ so small (subnormal) that 1/‖ω‖ overflows: divide instead, so ω̂ stays a unit
      // vector and v̂ finite, as for any other finite screw.
      a.w_hat = {s.w.x / w, s.w.y / w, s.w.z / w};
      a.v_hat = {s.v.x / w, s.v.y / w, s.v.z / w};
    }
    // v/w so large (beyond kNearPrismaticVHat) that it, or the products ω̂ × v̂ of Eq. 3.88,
    // could overflow although S is finite: keep v (screw_exp divides Eq. 3.88 by w).
    const auto small = [](double x) { return std::fabs(x) <= kNearPrismaticVHat; };
    if (!(small(a.v_hat.x) && small(a.v_hat.y) && small(a.v_hat.z)) && std::isfinite(w) &&
        finite3(s.v)) {
      a.v_hat = s.v;
      a.near_prismatic = true;
    }
  }
  return a;
}

/// sin x and cos x from one call (glibc's sincos where there is one).
inline void sin_cos(double x, double& s, double& c) {
#ifdef __GLIBC__
  ::sincos(x, &s, &c);
#else
  s = std::sin(x);
  c = std::cos(x);
#endif
}

/// e^{[S]θ}: Rodrigues' formula (Eq. 3.51) and Eq. 3.88 on the unit axis, with φ = wθ:
/// R = I + sin φ [ω̂] + (1 − cos φ) [ω̂]², p = (Iφ + (1 − cos φ)[ω̂] + (φ − sin φ)[ω̂]²) v̂.
/// One sincos of φ/2 gives sin φ = 2 sin(φ/2) cos(φ/2) and 1 − cos φ = 2 sin²(φ/2) without
/// cancellation; φ − sin φ by its series for small φ. For a near_prismatic screw (v/w
/// overflows) p is that formula divided through by w, as θ times bounded multiples of v. A
/// finite input gives a finite result for every φ (unless p itself overflows); NaN and ±∞
/// propagate. The only exponential of the library: MatrixExp3,
/// MatrixExp6, FK, the Jacobians, the dynamics, the trajectories and IK all call it.
inline Rp screw_exp(const Screw& a, double theta) {
  const double phi = a.w * theta;
  const double h = 0.5 * phi;
  double sh, ch;
  sin_cos(h, sh, ch);
  const double s = 2.0 * sh * ch;
  const double omc = 2.0 * sh * sh;
  double pms;  // φ − sin φ
  if (std::fabs(phi) < 1e-2) {
    const double p2 = phi * phi;
    pms = phi * p2 * (1.0 / 6.0 - p2 * (1.0 / 120.0 - p2 * (1.0 / 5040.0 - p2 / 362880.0)));
  } else {
    pms = phi - s;
  }
  const double x = a.w_hat.x, y = a.w_hat.y, z = a.w_hat.z;
  // [ω̂]² = ω̂ω̂ᵀ − ‖ω̂‖² I, written so that it is exactly the square of [ω̂].
  const double xx = -(y * y + z * z), yy = -(x * x + z * z), zz = -(x * x + y * y);
  const double xy = x * y, xz = x * z, yz = y * z;
  Rp t;
  t.r.a[0][0] = 1.0 + omc * xx;
  t.r.a[0][1] = omc * xy - s * z;
  t.r.a[0][2] = omc * xz + s * y;
  t.r.a[1][0] = omc * xy + s * z;
  t.r.a[1][1] = 1.0 + omc * yy;
  t.r.a[1][2] = omc * yz - s * x;
  t.r.a[2][0] = omc * xz - s * y;
  t.r.a[2][1] = omc * yz + s * x;
  t.r.a[2][2] = 1.0 + omc * zz;
  const V3& v = a.v_hat;
  const V3 kv = cross(a.w_hat, v);
  if (a.near_prismatic) {
    const V3 k2v = cross(a.w_hat, kv);
    // v̂ = v/w overflows: Eq. 3.88 divided through by w (1/w = θ/φ),
    // p = θ (v + ((1 − cos φ)/φ)[ω̂]v + ((φ − sin φ)/φ)[ω̂]²v), each coefficient 0 at φ = 0
    // and (1 − cos φ)/φ = sin(φ/2) · sin(φ/2)/(φ/2). Here φ < 1 wherever p is representable
    // and every term is a bounded multiple of v: never ∞ · 0.
    const double b = (h == 0.0) ? 0.0 : sh * (sh / h);
    const double c = (phi == 0.0) ? 0.0 : pms / phi;
    t.p = (v + kv * b + k2v * c) * theta;
    return t;
  }
  // Eq. 3.88 with [ω̂]²v = ω̂(ω̂·v) − ‖ω̂‖²v: p = (φ(1 − ‖ω̂‖²) + ‖ω̂‖² sin φ) v + (1 − cos φ)[ω̂]v
  // + (φ − sin φ)(ω̂·v) ω̂. The φ-sized terms φv and −(φ − sin φ)v of the textbook form
  // cancel for a revolute joint (ω̂·v = 0), leaving an error of φ·ε (2e-10 at φ = 1e6); here
  // they never meet (for a unit ω̂ the coefficient of v is sin φ exactly).
  const double n2 = x * x + y * y + z * z;
  t.p = v * (phi * (1.0 - n2) + n2 * s) + kv * omc + a.w_hat * (dot(a.w_hat, v) * pms);
  return t;
}

/// e^{[S]} of a twist S = (ω, v) that carries its own scale, as MatrixExp6 (Eq. 3.88) takes
/// it: ω = 0 exactly is a pure translation (I, v), each p entry from its own v entry (a NaN in
/// one v entry stays there, SPEC §6 rule 6; the screw product would spread it by 0·NaN);
/// otherwise the unit screw of S by screw_of, at θ = 1. A twist scaled to zero (s = 0 in a
/// trajectory) is so always the identity, however small its ω was before scaling.
inline Rp exp6(const V6& s) {
  Rp t;
  if (s.w.x == 0.0 && s.w.y == 0.0 && s.w.z == 0.0) {
    t.p = s.v;
    return t;
  }
  return screw_exp(screw_of(s), 1.0);
}

/// The threshold of NearZero (the reference's 1e-6).
constexpr double kNearZero = 1e-6;
/// sin θ below which the rotation vector is read off the skew part directly.
constexpr double kLogSinTol = 1e-12;

/// The rotation vector ω̂θ of R with θ ∈ [0, π] (SPEC §3.4; textbook §3.2.3.3), with the
/// angle θ_a of the branch taken and cot(θ_a/2) where 0 < θ_a < π (else cot_half = 0).
/// At θ = π (sin θ below kLogSinTol, cos θ < 0) the reference's branch order picks a column
/// of R + I (column 3 unless 1 + r₃₃ is near zero, else column 2, else column 1) and divides
/// it by its own norm. Any non-finite entry gives an all-NaN answer (SPEC §6 rule 6).
struct Log3 {
  V3 wt;
  double theta = 0.0;
  double cot_half = 0.0;
};
inline Log3 log3(const M3& R) {
  Log3 out;
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sum += R.a[i][j] * 0.0;
  if (sum != 0.0) {  // NaN: some entry is NaN or ±∞
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.wt = {nan, nan, nan};
    out.theta = out.cot_half = nan;
    return out;
  }
  double c = 0.5 * (R.a[0][0] + R.a[1][1] + R.a[2][2] - 1.0);
  if (c > 1.0) c = 1.0;
  if (c < -1.0) c = -1.0;
  const V3 w{0.5 * (R.a[2][1] - R.a[1][2]), 0.5 * (R.a[0][2] - R.a[2][0]),
             0.5 * (R.a[1][0] - R.a[0][1])};
  const double s = norm3(w);
  if (s <= kLogSinTol && c < 0.0) {
    V3 col;
    if (!(std::fabs(1.0 + R.a[2][2]) < kNearZero)) {
      col = {R.a[0][2], R.a[1][2], 1.0 + R.a[2][2]};
    } else if (!(std::fabs(1.0 + R.a[1][1]) < kNearZero)) {
      col = {R.a[0][1], 1.0 + R.a[1][1], R.a[2][1]};
    } else {
      col = {1.0 + R.a[0][0], R.a[1][0], R.a[2][0]};
    }
    const double pi = 3.14159265358979323846;
    out.wt = col * (pi / norm3(col));
    out.theta = pi;
    return out;
  }
  if (s <= kLogSinTol) {  // θ/sin θ → 1: exactly zero for R = I
    out.wt = w;
    out.theta = s;
    return out;
  }
  const double theta = std::atan2(s, c);
  const double r = std::sqrt(s * s + c * c);
  out.theta = theta;
  out.cot_half = (c >= 0.0) ? (r + c) / s : s / (r - c);
  if (c < 0.0) {
    // θ > π/2: the axis from the symmetric part B = (R + Rᵀ)/2 − cI = (1 − c) ω̂ω̂ᵀ.
    int k = 0;
    double bkk = R.a[0][0] - c;
    for (int i = 1; i < 3; ++i) {
      if (R.a[i][i] - c > bkk) {
        bkk = R.a[i][i] - c;
        k = i;
      }
    }
    const double f = 1.0 / std::sqrt(bkk * (1.0 - c));
    double o[3];
    for (int i = 0; i < 3; ++i) o[i] = (i == k) ? f * bkk : f * 0.5 * (R.a[i][k] + R.a[k][i]);
    V3 omg{o[0], o[1], o[2]};
    if (dot(omg, w) < 0.0) omg = -omg;
    out.wt = omg * theta;
    return out;
  }
  out.wt = w * (theta / s);
  return out;
}

/// The rotation vector ω̂θ of R, θ ∈ [0, π]: log3's, for callers that need only the vector.
/// Its branches cover every angle: θ/sin θ → 1 for sin θ ≤ kLogSinTol with cos θ ≥ 0 (so a
/// tiny rotation keeps its vector, and R = I gives exactly 0), the symmetric part's axis
/// oriented by the skew part for θ > π/2, and within kLogSinTol of a half-turn the
/// reference's column of R + I with θ = π: there ±πω̂ are both logarithms, and the column
/// (of norm ≥ about 1.4e-3 by the branch order) carries R's distance from an exact half-turn,
/// so the vector is within about 1e-9 of R's own logarithm (the robust IK's error is then
/// ≈ π, far from any tolerance: it only orients the step).
inline V3 rotvec(const M3& R) { return log3(R).wt; }

/// The twist V = (ω, v) with its linear part taken at the point q instead of at the
/// frame's origin: (ω, v + ω × q), the velocity of the body point at q ([Ad] of the pure
/// translation by −q).
inline V6 at_point(const V6& V, const V3& q) { return {V.w, V.v + cross(V.w, q)}; }

/// The error of the pose T against the target Td in the target frame, as KDL's
/// diffRelative(Td, T): (rotvec(R_dᵀR), R_dᵀ(p − p_d)), radians and metres (the robust IK's
/// tolerance is measured on it, docs/SPEC.md §9).
inline V6 error_in_target(const Rp& Td, const Rp& T) {
  return {rotvec(mul(transpose(Td.r), T.r)), tmul(Td.r, T.p - Td.p)};
}

/// The error of the pose T against the target Td in the space frame, as KDL's diff(T, Td):
/// (rotvec(R_d Rᵀ), p_d − p) (the robust IK's step error, docs/SPEC.md §9).
inline V6 error_in_space(const Rp& T, const Rp& Td) {
  return {rotvec(mul(Td.r, transpose(T.r))), Td.p - T.p};
}

/// Sθ = (ω̂θ, vθ) of T (SPEC §3.5; textbook Eqs. 3.91–3.92):
/// vθ = G⁻¹(θ)θ p = (I − [ω̂θ]/2 + (1/θ² − cot(θ/2)/(2θ)) [ω̂θ]²) p.
/// A non-finite entry of R or p gives all NaN (SPEC §6 rule 6).
inline V6 log6(const Rp& T) {
  const Log3 l = log3(T.r);
  const V3& w = l.wt;
  const V3& p = T.p;
  if (std::isnan(l.theta) || p.x * 0.0 + p.y * 0.0 + p.z * 0.0 != 0.0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {{nan, nan, nan}, {nan, nan, nan}};
  }
  const double theta = norm3(w);
  if (theta == 0.0) return {w, p};
  double k;
  if (theta < 1e-3) {
    const double t2 = theta * theta;
    k = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  } else {
    // cot(θ/2) from log3's atan2 arguments when θ = ‖ω̂θ‖ is that angle (to rounding, for
    // an orthonormal R), else from tan.
    const double cot = (std::fabs(theta - l.theta) <= 1e-15 * theta && l.cot_half != 0.0)
                           ? l.cot_half
                           : 1.0 / std::tan(0.5 * theta);
    k = 1.0 / (theta * theta) - 0.5 * cot / theta;
  }
  const V3 a = cross(w, p);
  const V3 b = cross(w, a);
  return {w, p - a * 0.5 + b * k};
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_SPATIAL_HPP
