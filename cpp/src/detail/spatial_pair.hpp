// Two 6-vectors at once (private header, not installed): the maps of spatial.hpp applied to
// a pair of twists or wrenches lane by lane. The derivatives of the dynamics (chain.hpp)
// carry every quantity twice — its derivative with respect to θ_k and to θ̇_k — through
// the same transforms and cross products; holding the two as the lanes of one value makes
// each formula one set of two-lane operations, which the compiler turns into packed
// (SIMD) arithmetic without shuffles. The formulas are those of spatial.hpp, written once
// more only in the lane type.
#ifndef MODERN_ROBOTICS_DETAIL_SPATIAL_PAIR_HPP
#define MODERN_ROBOTICS_DETAIL_SPATIAL_PAIR_HPP

#include <cstring>

#include "detail/spatial.hpp"

namespace mr::detail {

/// One number in two lanes: [0] the θ_k derivative, [1] the θ̇_k derivative. With GCC and
/// Clang a vector of two doubles (the compiler's own packed type, so that the arithmetic is
/// packed whatever its vectoriser makes of the surrounding loop), elsewhere a plain pair.
#if defined(__GNUC__) || defined(__clang__)
typedef double D2 __attribute__((vector_size(16)));
#else
struct D2 {
  double lane[2] = {0, 0};
  double& operator[](int i) { return lane[i]; }
  double operator[](int i) const { return lane[i]; }
};
inline D2 operator+(D2 a, D2 b) { return {{a[0] + b[0], a[1] + b[1]}}; }
inline D2 operator-(D2 a, D2 b) { return {{a[0] - b[0], a[1] - b[1]}}; }
inline D2 operator-(D2 a) { return {{-a[0], -a[1]}}; }
inline D2 operator*(D2 a, double s) { return {{a[0] * s, a[1] * s}}; }
inline D2 operator*(double s, D2 a) { return {{s * a[0], s * a[1]}}; }
inline D2 operator*(D2 a, D2 b) { return {{a[0] * b[0], a[1] * b[1]}}; }
#endif
/// The pair (a, b) as a D2.
MR_SPATIAL_INLINE D2 d2(double a, double b) {
  D2 r{};
  r[0] = a;
  r[1] = b;
  return r;
}

/// Two 3-vectors, lane by lane.
struct P3 {
  D2 x{}, y{}, z{};
};
/// Two 6-vectors (twists [ω; v] or wrenches [m; f]), lane by lane.
struct P6 {
  P3 w, v;
};

MR_SPATIAL_INLINE P3 operator+(const P3& a, const P3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
MR_SPATIAL_INLINE P3 operator-(const P3& a, const P3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
MR_SPATIAL_INLINE P3 operator-(const P3& a) { return {-a.x, -a.y, -a.z}; }
MR_SPATIAL_INLINE P3 operator*(const P3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
MR_SPATIAL_INLINE P6 operator+(const P6& a, const P6& b) { return {a.w + b.w, a.v + b.v}; }
MR_SPATIAL_INLINE P6 operator-(const P6& a, const P6& b) { return {a.w - b.w, a.v - b.v}; }
MR_SPATIAL_INLINE P6 operator*(const P6& a, double s) { return {a.w * s, a.v * s}; }

/// The pair (a in lane 0, b in lane 1).
MR_SPATIAL_INLINE P6 pair_of(const V6& a, const V6& b) {
  return {{d2(a.w.x, b.w.x), d2(a.w.y, b.w.y), d2(a.w.z, b.w.z)},
          {d2(a.v.x, b.v.x), d2(a.v.y, b.v.y), d2(a.v.z, b.v.z)}};
}
/// p × q in each lane; the forms with one plain vector use it in both lanes.
MR_SPATIAL_INLINE P3 cross(const P3& p, const P3& q) {
  return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
}
MR_SPATIAL_INLINE P3 cross(const V3& p, const P3& q) {
  return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
}
MR_SPATIAL_INLINE P3 cross(const P3& p, const V3& q) {
  return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
}
/// m p and mᵀ p in each lane.
MR_SPATIAL_INLINE P3 mul(const M3& m, const P3& p) {
  return {m.a[0][0] * p.x + m.a[0][1] * p.y + m.a[0][2] * p.z,
          m.a[1][0] * p.x + m.a[1][1] * p.y + m.a[1][2] * p.z,
          m.a[2][0] * p.x + m.a[2][1] * p.y + m.a[2][2] * p.z};
}
MR_SPATIAL_INLINE P3 tmul(const M3& m, const P3& p) {
  return {m.a[0][0] * p.x + m.a[1][0] * p.y + m.a[2][0] * p.z,
          m.a[0][1] * p.x + m.a[1][1] * p.y + m.a[2][1] * p.z,
          m.a[0][2] * p.x + m.a[1][2] * p.y + m.a[2][2] * p.z};
}
/// aᵀ x in each lane.
MR_SPATIAL_INLINE D2 dot(const V6& a, const P6& x) {
  return a.w.x * x.w.x + a.w.y * x.w.y + a.w.z * x.w.z + a.v.x * x.v.x + a.v.y * x.v.y +
         a.v.z * x.v.z;
}

/// [Ad_T] X (Eq. 3.83) and [Ad_T]ᵀ F in each lane.
MR_SPATIAL_INLINE P6 ad(const Rp& t, const P6& x) {
  const P3 w = mul(t.r, x.w);
  return {w, cross(t.p, w) + mul(t.r, x.v)};
}
MR_SPATIAL_INLINE P6 ad_tr(const Rp& t, const P6& f) {
  return {tmul(t.r, f.w - cross(t.p, f.v)), tmul(t.r, f.v)};
}
/// [ad_X] a (Eq. 8.38) with X the pair and a plain; [ad_v] X with v plain.
MR_SPATIAL_INLINE P6 ad_mul(const P6& x, const V6& a) {
  return {cross(x.w, a.w), cross(x.v, a.w) + cross(x.w, a.v)};
}
MR_SPATIAL_INLINE P6 ad_mul(const V6& v, const P6& x) {
  return {cross(v.w, x.w), cross(v.v, x.w) + cross(v.w, x.v)};
}
/// [ad_X]ᵀ f with X the pair and f plain; [ad_v]ᵀ F with v plain.
MR_SPATIAL_INLINE P6 ad_tr_mul(const P6& x, const V6& f) {
  return {-(cross(x.w, f.w) + cross(x.v, f.v)), -cross(x.w, f.v)};
}
MR_SPATIAL_INLINE P6 ad_tr_mul(const V6& v, const P6& f) {
  return {-(cross(v.w, f.w) + cross(v.v, f.v)), -cross(v.w, f.v)};
}
/// m x for a 6×6 m, in each lane.
MR_SPATIAL_INLINE P6 mul(const M6& m, const P6& x) {
  const D2 xv[6] = {x.w.x, x.w.y, x.w.z, x.v.x, x.v.y, x.v.z};
  D2 r[6];
  for (int i = 0; i < 6; ++i) {
    D2 s{};
    for (int j = 0; j < 6; ++j) s = s + m.a[i][j] * xv[j];
    r[i] = s;
  }
  return {{r[0], r[1], r[2]}, {r[3], r[4], r[5]}};
}

// ---------------------------------------------------------------------------------------
// 6×6 matrices by rows of three pairs (columns 0–1, 2–3, 4–5): the articulated and composite
// inertias of the ABA and the CRBA.

/// One row of an M6 as three pairs.
struct Row6 {
  D2 c[3];
};
MR_SPATIAL_INLINE Row6 operator+(const Row6& a, const Row6& b) {
  return {{a.c[0] + b.c[0], a.c[1] + b.c[1], a.c[2] + b.c[2]}};
}
MR_SPATIAL_INLINE Row6 operator*(const Row6& a, double s) {
  return {{a.c[0] * s, a.c[1] * s, a.c[2] * s}};
}
MR_SPATIAL_INLINE Row6 row_of(const M6& m, int i) {
  Row6 r;
  std::memcpy(static_cast<void*>(&r), &m.a[i][0], sizeof r);
  return r;
}
MR_SPATIAL_INLINE void store_row(const Row6& r, M6& m, int i) {
  std::memcpy(&m.a[i][0], &r, sizeof r);
}
static_assert(sizeof(Row6) == 6 * sizeof(double), "a row is 6 doubles");
MR_SPATIAL_INLINE Row6 row6(const V6& x) {
  return {{d2(x.w.x, x.w.y), d2(x.w.z, x.v.x), d2(x.v.y, x.v.z)}};
}
MR_SPATIAL_INLINE V6 v6_of(const Row6& r) {
  return {{r.c[0][0], r.c[0][1], r.c[1][0]}, {r.c[1][1], r.c[2][0], r.c[2][1]}};
}

/// m x for a symmetric 6×6 m, as the combination of its rows (= its columns).
MR_SPATIAL_INLINE V6 mul_sym(const M6& m, const V6& x) {
  const double xv[6] = {x.w.x, x.w.y, x.w.z, x.v.x, x.v.y, x.v.z};
  Row6 acc = row_of(m, 0) * xv[0];
  for (int j = 1; j < 6; ++j) acc = acc + row_of(m, j) * xv[j];
  return v6_of(acc);
}

/// [Ad_T]ᵀ G [Ad_T] for a symmetric 6×6 G, as Xᵀ (G X) with X = [Ad_T] = [R 0; [p]R R]
/// (Eq. 3.83) by rows of pairs, skipping X's zero block; the result is made exactly
/// symmetric (its upper triangle mirrored).
MR_SPATIAL_INLINE M6 congruence(const Rp& t, const M6& g) {
  const M3& r = t.r;
  const M3 pr = mul(skew(t.p), r);
  Row6 x[6];  // the rows of X
  for (int k = 0; k < 3; ++k) {
    x[k] = {{d2(r.a[k][0], r.a[k][1]), d2(r.a[k][2], 0.0), d2(0.0, 0.0)}};
    x[k + 3] = {{d2(pr.a[k][0], pr.a[k][1]), d2(pr.a[k][2], r.a[k][0]),
                 d2(r.a[k][1], r.a[k][2])}};
  }
  Row6 y[6];  // the rows of G X
  for (int i = 0; i < 6; ++i) {
    D2 c0 = x[0].c[0] * g.a[i][0], c1 = x[0].c[1] * g.a[i][0];
    for (int k = 1; k < 3; ++k) {
      c0 = c0 + x[k].c[0] * g.a[i][k];
      c1 = c1 + x[k].c[1] * g.a[i][k];
    }
    D2 c2 = x[3].c[2] * g.a[i][3];
    for (int k = 3; k < 6; ++k) {
      c0 = c0 + x[k].c[0] * g.a[i][k];
      c1 = c1 + x[k].c[1] * g.a[i][k];
      if (k > 3) c2 = c2 + x[k].c[2] * g.a[i][k];
    }
    y[i] = {{c0, c1, c2}};
  }
  M6 out;
  for (int i = 0; i < 3; ++i) {  // rows 0–2 of Xᵀ Y: X's column i is (R_{·i}, ([p]R)_{·i})
    Row6 acc = y[0] * r.a[0][i];
    for (int k = 1; k < 3; ++k) acc = acc + y[k] * r.a[k][i];
    for (int k = 0; k < 3; ++k) acc = acc + y[k + 3] * pr.a[k][i];
    store_row(acc, out, i);
  }
  for (int i = 0; i < 3; ++i) {  // rows 3–5: X's column 3 + i is (0, R_{·i})
    Row6 acc = y[3] * r.a[0][i];
    for (int k = 1; k < 3; ++k) acc = acc + y[k + 3] * r.a[k][i];
    store_row(acc, out, i + 3);
  }
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) out.a[j][i] = out.a[i][j];
  return out;
}

/// A pair as 12 consecutive doubles (lane 0 then lane 1 of each component, the layout of
/// P6 itself) and back.
MR_SPATIAL_INLINE P6 p6_of(const double* s) {
  P6 a;
  std::memcpy(static_cast<void*>(&a), s, sizeof a);
  return a;
}
MR_SPATIAL_INLINE void store12(const P6& a, double* out) { std::memcpy(out, &a, sizeof a); }
static_assert(sizeof(P6) == 12 * sizeof(double), "a pair is 12 doubles");

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_SPATIAL_PAIR_HPP
