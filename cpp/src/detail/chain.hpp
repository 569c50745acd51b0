// The chain algorithms of the library (private header, not installed): forward
// kinematics and the Jacobians (Ch. 4–5, also the inner loop of IK), and the recursive
// Newton–Euler (RNEA), composite-rigid-body (CRBA) and articulated-body (ABA) algorithms
// (Ch. 8), over a chain description plus a per-thread workspace; and their derivatives
// (docs/SPEC.md §10): the time derivatives of the Jacobians and the analytic partial
// derivatives of the RNEA, of the forward dynamics and of one Euler step.
//
// The reference-shaped functions check shapes, describe their inputs as a Chain (or pass
// their screw lists column by column) and call these kernels; mr::Model holds a Chain
// built once and calls the same kernels. Nothing here allocates once the workspace of the
// calling thread has grown to the number of joints.
//
// Conventions (those of the reference, core.py): Slist holds the space-frame screw axes,
// Mlist[i] = M_{i,i+1} the home link frames relative to the previous one (Mlist[n] the
// end-effector relative to link n), Glist[i] the spatial inertia of link i+1 in its own
// frame. Joint i's screw axis in link frame {i} is A_i = [Ad_{M_{0,i}⁻¹}] S_i, and
// T_{i,i−1} = e^{−[A_i]θ_i} M_{i,i−1}.
#ifndef MODERN_ROBOTICS_DETAIL_CHAIN_HPP
#define MODERN_ROBOTICS_DETAIL_CHAIN_HPP

#include <armadillo>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "detail/checks.hpp"
#include "detail/spatial.hpp"
#include "detail/spatial_pair.hpp"
#include "detail/spd.hpp"
#include "modern_robotics/errors.hpp"

namespace mr::detail {

/// A strided read-only view of n doubles (an arma::vec, or one row of an N×n matrix); a
/// null pointer reads as all zeros.
struct VecView {
  const double* p = nullptr;
  std::size_t stride = 1;
  double operator[](std::size_t j) const { return p ? p[j * stride] : 0.0; }
};
inline VecView view(const arma::vec& v) { return VecView{v.memptr(), 1}; }
inline VecView row_view(const arma::mat& m, arma::uword row) {
  // An empty matrix may have no storage (memptr() null; offsetting it is undefined): its
  // rows read as zeros, like zeros_view().
  if (m.n_elem == 0) return VecView{nullptr, m.n_rows};
  return VecView{m.memptr() + row, m.n_rows};
}
inline VecView zeros_view() { return VecView{nullptr, 1}; }

// ---------------------------------------------------------------------------------------
// Chapters 4–5: products of exponentials. `axis(i)` returns joint i's prepared Screw (the
// free functions prepare a column of their screw list, mr::Model returns a stored one).

/// e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} (Eq. 4.14 without M).
template <class Axis>
Rp poe_space(std::size_t n, const Axis& axis, VecView theta) {
  Rp t;
  for (std::size_t i = 0; i < n; ++i) t = t * screw_exp(axis(i), theta[i]);
  return t;
}

/// M e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ} (Eq. 4.16).
template <class Axis>
Rp fk_body(const Rp& M, std::size_t n, const Axis& axis, VecView theta) {
  Rp t = M;
  for (std::size_t i = 0; i < n; ++i) t = t * screw_exp(axis(i), theta[i]);
  return t;
}

/// The space Jacobian (Eq. 5.11), column by column: `column(i, J_i)` receives
/// J_i = [Ad_{e^{[S₁]θ₁}⋯e^{[S_{i−1}]θ_{i−1}}}] S_i. Returns the whole product
/// e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} (so T_sb = that · M).
template <class Axis, class Column>
Rp jacobian_space_columns(std::size_t n, const Axis& axis, VecView theta, Column&& column) {
  Rp t;
  for (std::size_t i = 0; i < n; ++i) {
    const Screw a = axis(i);
    column(i, i == 0 ? a.s : t.ad(a.s));
    t = t * screw_exp(a, theta[i]);
  }
  return t;
}

/// The space Jacobian (Eq. 5.11) into J (6×n column-major): J_i = [Ad_{e^{[S₁]θ₁}⋯e^{[S_{i−1}]θ_{i−1}}}] S_i.
/// Returns the whole product e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} (so T_sb = that · M).
template <class Axis>
Rp jacobian_space(std::size_t n, const Axis& axis, VecView theta, double* J) {
  return jacobian_space_columns(n, axis, theta,
                                [J](std::size_t i, const V6& c) { store6(c, J + 6 * i); });
}

/// T = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M (Eq. 4.14) and the space Jacobian with its linear rows
/// taken at the tip point p of T instead of the space origin: column i, written to the 6
/// doubles at `col(i)`, is (ω_i, v_i + ω_i × p) (at_point), so J θ̇ = (ω, ṗ) — the Jacobian
/// of the robust IK's space-frame error (docs/SPEC.md §9). Returns T.
template <class Axis, class Col>
Rp jacobian_space_at_tip(const Rp& M, std::size_t n, const Axis& axis, VecView theta,
                         const Col& col) {
  const Rp t = jacobian_space_columns(n, axis, theta, [&col](std::size_t i, const V6& c) {
                 store6(c, col(i));
               }) * M;
  for (std::size_t i = 0; i < n; ++i) store6(at_point(v6_of(col(i)), t.p), col(i));
  return t;
}

/// The body Jacobian (Eq. 5.18), column by column from the last: `column(i, J_i)` receives
/// J_i = [Ad_{e^{−[Bₙ]θₙ}⋯e^{−[B_{i+1}]θ_{i+1}}}] B_i. Returns the whole product
/// e^{−[Bₙ]θₙ} ⋯ e^{−[B₁]θ₁} = (e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ})⁻¹.
template <class Axis, class Column>
Rp jacobian_body_columns(std::size_t n, const Axis& axis, VecView theta, Column&& column) {
  Rp t;
  for (std::size_t i = n; i-- > 0;) {
    const Screw a = axis(i);
    column(i, i + 1 == n ? a.s : t.ad(a.s));
    t = t * screw_exp(a, -theta[i]);
  }
  return t;
}

/// The body Jacobian (Eq. 5.18) into J (6×n column-major):
/// J_i = [Ad_{e^{−[Bₙ]θₙ}⋯e^{−[B_{i+1}]θ_{i+1}}}] B_i. Returns the whole product
/// e^{−[Bₙ]θₙ} ⋯ e^{−[B₁]θ₁} = (e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ})⁻¹.
template <class Axis>
Rp jacobian_body(std::size_t n, const Axis& axis, VecView theta, double* J) {
  return jacobian_body_columns(n, axis, theta,
                               [J](std::size_t i, const V6& c) { store6(c, J + 6 * i); });
}

/// The time derivative of the space Jacobian (Eq. 5.11 along θ(t)) into Jdot (6×n
/// column-major): J̇_i = [ad_{V_{i−1}}] J_i with V_{i−1} = Σ_{k<i} J_k θ̇_k, the twist the
/// joints before joint i give (d/dt [Ad_P] = [ad_{ṖP⁻¹}] [Ad_P]); J̇_1 = 0. O(n).
template <class Axis>
void jacobian_space_dot(std::size_t n, const Axis& axis, VecView theta, VecView dtheta,
                        double* Jdot) {
  V6 v;  // Σ_{k<i} J_k θ̇_k
  jacobian_space_columns(n, axis, theta, [&](std::size_t i, const V6& c) {
    store6(i == 0 ? V6{} : ad_mul(v, c), Jdot + 6 * i);
    v = v + c * dtheta[i];
  });
}

/// The time derivative of the body Jacobian (Eq. 5.18 along θ(t)) into Jdot (6×n
/// column-major): J̇_{b,i} = −[ad_{U_i}] J_{b,i} with U_i = Σ_{k>i} J_{b,k} θ̇_k (the product
/// e^{−[Bₙ]θₙ}⋯e^{−[B_{i+1}]θ_{i+1}} moves with −U_i); J̇_{b,n} = 0. O(n).
template <class Axis>
void jacobian_body_dot(std::size_t n, const Axis& axis, VecView theta, VecView dtheta,
                       double* Jdot) {
  V6 u;  // Σ_{k>i} J_{b,k} θ̇_k
  jacobian_body_columns(n, axis, theta, [&](std::size_t i, const V6& c) {
    store6(i + 1 == n ? V6{} : -ad_mul(u, c), Jdot + 6 * i);
    u = u + c * dtheta[i];
  });
}

/// The i-th column of a 6×n column-major screw list, prepared (the free functions' axis).
struct ListAxis {
  const double* s;
  Screw operator()(std::size_t i) const { return screw_of(v6_of(s + 6 * i)); }
};

// ---------------------------------------------------------------------------------------
// Chapter 8: the chain and its dynamics.

/// A rigid-body spatial inertia G = [I_o, [h]; −[h], m·1] (mass m, first moment h = m c,
/// rotational inertia I_o about the frame's origin): ten numbers instead of 36.
struct Rigid {
  double m = 0;
  V3 h;
  M3 io;

  /// true (and `out` filled) when the symmetric g has exactly the rigid-body form.
  static bool of(const M6& g, Rigid& out) {
    const double m = g.a[3][3];
    const V3 h{g.a[2][4], g.a[0][5], g.a[1][3]};
    const M3 hx = skew(h);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (g.a[i][j + 3] != hx.a[i][j] || g.a[i + 3][j] != -hx.a[i][j] ||
            g.a[i + 3][j + 3] != (i == j ? m : 0.0))
          return false;
        out.io.a[i][j] = g.a[i][j];
      }
    out.m = m;
    out.h = h;
    return true;
  }
  /// G V = (I_o ω + h × v, m v − h × ω).
  MR_SPATIAL_INLINE V6 mul(const V6& x) const {
    return {detail::mul(io, x.w) + cross(h, x.v), x.v * m - cross(h, x.w)};
  }
  /// G X for a pair of twists, lane by lane.
  MR_SPATIAL_INLINE P6 mul(const P6& x) const {
    return {detail::mul(io, x.w) + cross(h, x.v), x.v * m - cross(h, x.w)};
  }
  /// [Ad_t]ᵀ G [Ad_t]: with (R′, p′) = t⁻¹ and h′ = R′h + m p′,
  /// I_o′ = R′ I_o R′ᵀ − ([R′h][p′] + [p′][R′h]) − m [p′]².
  Rigid moved(const Rp& t) const {
    const M3 r = transpose(t.r);
    const V3 p = -detail::mul(r, t.p);
    const V3 hr = detail::mul(r, h);
    const M3 rot = detail::mul(detail::mul(r, io), t.r);
    const double pv[3] = {p.x, p.y, p.z}, hv[3] = {hr.x, hr.y, hr.z};
    const double hp = 2.0 * dot(hr, p), p2 = dot(p, p);
    Rigid out;
    out.m = m;
    out.h = hr + p * m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.io.a[i][j] = rot.a[i][j] -
                         (pv[i] * hv[j] + pv[j] * hv[i] - (i == j ? hp : 0.0)) -
                         m * (pv[i] * pv[j] - (i == j ? p2 : 0.0));
    return out;
  }
  /// This + o (inertias of two bodies in one frame add).
  void add(const Rigid& o) {
    m += o.m;
    h = h + o.h;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) io.a[i][j] += o.io.a[i][j];
  }
};

/// The θ-independent description of joint/link i.
struct Joint {
  Screw a;       ///< A_i in link frame {i}, prepared for its exponential
  Rp m;          ///< M_{i,i−1} = M_{i−1,i}⁻¹
  M6 g;          ///< ½(G_i + G_iᵀ)
  bool rigid;    ///< g has the rigid-body form ...
  Rigid rg;      ///< ... and here it is
  MR_SPATIAL_INLINE V6 g_mul(const V6& x) const { return rigid ? rg.mul(x) : mul(g, x); }
};

/// An open chain for the dynamics: n joints and the tip frame.
struct Chain {
  std::vector<Joint> joints;
  Rp tip;  ///< M_{n+1,n}
  bool all_rigid = true;
  std::size_t n = 0;
};

/// Fills `c` from shape-checked Slist (6×n), Mlist (n+1 4×4) and Glist (n 6×6). Reuses
/// the storage of `c` (no allocation once it has held n joints).
inline void build_chain(Chain& c, const std::vector<arma::mat>& Mlist,
                        const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const std::size_t n = Slist.n_cols;
  c.n = n;
  c.joints.resize(n);
  c.all_rigid = true;
  Rp m0i;
  for (std::size_t i = 0; i < n; ++i) {
    Joint& j = c.joints[i];
    const Rp mi = rp_of44(Mlist[i].memptr());
    m0i = m0i * mi;
    j.a = screw_of(m0i.inv().ad(v6_of(Slist.colptr(i))));
    j.m = mi.inv();
    j.g = sym6_of(Glist[i].memptr());
    j.rigid = Rigid::of(j.g, j.rg);
    c.all_rigid = c.all_rigid && j.rigid;
  }
  c.tip = rp_of44(Mlist[n].memptr()).inv();
}

/// The per-link state of one evaluation.
struct LinkState {
  Rp t;        ///< T_{i,i−1}
  V6 v;        ///< twist V_i
  V6 vd;       ///< acceleration V̇_i
  V6 c;        ///< [ad_{V_i}] A_i θ̇_i
  V6 f;        ///< wrench F_i (RNEA) / −[ad_{V_i}]ᵀ G_i V_i (the ABA reads it inward)
  M6 ia;       ///< composite inertia (CRBA on links not of the rigid-body form)
  Rigid ic;    ///< composite inertia in rigid-body form (CRBA on rigid links)
  V6 uu;       ///< I^A_i A_i (ABA)
  double d = 0, u = 0;
};

/// The calling thread's workspace, grown to n links (so a shared const chain or
/// mr::Model may be used from many threads). `slot` selects one of two independent
/// workspaces (SimulateControl runs a model and the plant side by side).
inline std::vector<LinkState>& workspace(std::size_t n, int slot = 0) {
  thread_local std::vector<LinkState> ws[2];
  std::vector<LinkState>& w = ws[slot];
  if (w.size() < n) w.resize(n);
  return w;
}

/// The calling thread's scratch chains for the reference-shaped functions.
inline Chain& scratch_chain(int slot = 0) {
  thread_local Chain chains[2];
  return chains[slot];
}

/// T_{i,i−1} = e^{−[A_i]θ_i} M_{i,i−1}.
inline Rp link_transform(const Joint& l, double theta) { return screw_exp(l.a, -theta) * l.m; }

/// Outward pass: T_{i,i−1}, V_i, c_i = [ad_{V_i}] A_i θ̇_i and f_i = −[ad_{V_i}]ᵀ G_i V_i.
inline void outward(const Chain& ch, LinkState* w, VecView theta, VecView dtheta) {
  V6 vprev;
  for (std::size_t i = 0; i < ch.n; ++i) {
    const Joint& l = ch.joints[i];
    LinkState& s = w[i];
    s.t = link_transform(l, theta[i]);
    const V6 adq = l.a.s * dtheta[i];
    const V6 v = s.t.ad(vprev) + adq;
    s.v = v;
    s.c = ad_mul(v, adq);
    s.f = -ad_tr_mul(v, l.g_mul(v));
    vprev = v;
  }
}

/// RNEA (Eqs. 8.50–8.56): τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ) F_tip; τ_i → tau[i·stride].
inline void rnea(const Chain& ch, LinkState* w, VecView theta, VecView dtheta,
                 VecView ddtheta, VecView g, VecView ftip, double* tau, std::size_t stride) {
  outward(ch, w, theta, dtheta);
  V6 vdprev{{0, 0, 0}, {-g[0], -g[1], -g[2]}};
  for (std::size_t i = 0; i < ch.n; ++i) {
    LinkState& s = w[i];
    const Joint& l = ch.joints[i];
    const V6 vd = s.t.ad(vdprev) + s.c + l.a.s * ddtheta[i];
    s.vd = vd;
    s.f = s.f + l.g_mul(vd);
    vdprev = vd;
  }
  V6 fnext{{ftip[0], ftip[1], ftip[2]}, {ftip[3], ftip[4], ftip[5]}};
  const Rp* tnext = &ch.tip;
  for (std::size_t k = ch.n; k-- > 0;) {
    const V6 fi = tnext->ad_tr(fnext) + w[k].f;
    tau[k * stride] = dot(fi, ch.joints[k].a.s);
    fnext = fi;
    tnext = &w[k].t;
  }
}

/// CRBA: the mass matrix M(θ) (Eq. 8.1) into the n×n column-major Mout, from composite
/// inertias I^C_i = G_i + [Ad_{T_{i+1,i}}]ᵀ I^C_{i+1} [Ad_{T_{i+1,i}}]; M_{ij} = M_{ji} =
/// A_jᵀ X_{i,j}ᵀ I^C_i A_i (j ≤ i). Symmetric by construction.
/// crba_at works on the transforms T_{i,i−1} already in `w` (the ABA's, in aba_derivatives).
inline void crba_at(const Chain& ch, LinkState* w, double* Mout) {
  const std::size_t n = ch.n;
  for (std::size_t i = n; i-- > 0;) {
    const V6& a = ch.joints[i].a.s;
    V6 f;
    if (ch.all_rigid) {
      Rigid ic = ch.joints[i].rg;
      if (i + 1 < n) ic.add(w[i + 1].ic.moved(w[i + 1].t));
      w[i].ic = ic;
      f = ic.mul(a);
    } else {
      M6 ic = ch.joints[i].g;
      if (i + 1 < n) {
        const M6 child = congruence(w[i + 1].t, w[i + 1].ia);
        for (int r = 0; r < 6; ++r)
          for (int c = 0; c < 6; ++c) ic.a[r][c] += child.a[r][c];
      }
      w[i].ia = ic;
      f = mul(ic, a);
    }
    Mout[i + n * i] = dot(f, a);
    for (std::size_t j = i; j-- > 0;) {
      f = w[j + 1].t.ad_tr(f);
      const double mij = dot(f, ch.joints[j].a.s);
      Mout[i + n * j] = mij;
      Mout[j + n * i] = mij;
    }
  }
}

inline void crba(const Chain& ch, LinkState* w, VecView theta, double* Mout) {
  for (std::size_t i = 0; i < ch.n; ++i) w[i].t = link_transform(ch.joints[i], theta[i]);
  crba_at(ch, w, Mout);
}

/// Relative threshold of the singularity test: D_i ≤ kSingularRtol · max|I^A_i| · ‖A_i‖₁²
/// (SPEC §2 and §6 rule 1).
constexpr double kSingularRtol = 64.0 * std::numeric_limits<double>::epsilon();

/// ABA (Featherstone's articulated-body algorithm in the link frames of §8.3): θ̈ with
/// M(θ)θ̈ = τ − c(θ, θ̇) − g(θ) − Jᵀ(θ)F_tip in O(n); θ̈_i → ddtheta[i·stride].
/// Throws mr::singular_error naming `fn` when an articulated inertia D_i = A_iᵀ I^A_i A_i is
/// at or below kSingularRtol · max|I^A_i| · ‖A_i‖₁² (the mass matrix is then not positive
/// definite to working precision); non-finite inputs propagate instead.
inline void aba(const Chain& ch, LinkState* w, VecView theta, VecView dtheta, VecView tau,
                VecView g, VecView ftip, double* ddtheta, std::size_t stride, const char* fn) {
  const std::size_t n = ch.n;
  if (n == 0) return;
  outward(ch, w, theta, dtheta);
  const V6 ft{{ftip[0], ftip[1], ftip[2]}, {ftip[3], ftip[4], ftip[5]}};
  // The inward pass carries I^A_i and p^A_i as locals, from I^A_n = G_n and
  // p^A_n = f_n + [Ad_{T_{n+1,n}}]ᵀ F_tip; nothing but U_i, D_i, u_i is stored per link.
  M6 ia = ch.joints[n - 1].g;
  V6 pa = w[n - 1].f + ch.tip.ad_tr(ft);
  for (std::size_t i = n; i-- > 0;) {
    const V6 a = ch.joints[i].a.s;
    LinkState& s = w[i];
    const V6 uu = mul_sym(ia, a);  // I^A_i stays exactly symmetric (every update below)
    const double dd = dot(a, uu);
    double amax = 0.0;  // max |I^A_i| (a NaN entry is skipped, as std::fmax would)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        const double x = std::fabs(ia.a[r][c]);
        amax = x > amax ? x : amax;
      }
    const double l1 = std::fabs(a.w.x) + std::fabs(a.w.y) + std::fabs(a.w.z) +
                      std::fabs(a.v.x) + std::fabs(a.v.y) + std::fabs(a.v.z);
    const double scale = amax * l1 * l1;
    if (std::isfinite(scale) && dd <= kSingularRtol * scale) {
      throw singular_error(std::string(fn) +
                           ": the mass matrix is singular (not positive definite): the "
                           "articulated inertia of joint " +
                           std::to_string(i + 1) + " is " + num(dd) +
                           ", at or below 64 eps max|IA| |A|_1^2 = " +
                           num(kSingularRtol * scale));
    }
    const double u = tau[i] - dot(a, pa);
    s.uu = uu;
    s.d = dd;
    s.u = u;
    if (i > 0) {
      const double inv_d = 1.0 / dd;
      const double uv[6] = {uu.w.x, uu.w.y, uu.w.z, uu.v.x, uu.v.y, uu.v.z};
      // I^A_i − U_i U_iᵀ / D_i, row by row, its upper triangle mirrored (exactly symmetric).
      const Row6 urow = row6(uu * inv_d);
      M6 ia2;
      for (int r = 0; r < 6; ++r) {
        Row6 row = row_of(ia, r);
        row.c[0] = row.c[0] - urow.c[0] * uv[r];
        row.c[1] = row.c[1] - urow.c[1] * uv[r];
        row.c[2] = row.c[2] - urow.c[2] * uv[r];
        store_row(row, ia2, r);
      }
      for (int r = 0; r < 6; ++r)
        for (int c = r + 1; c < 6; ++c) ia2.a[c][r] = ia2.a[r][c];
      const V6 pa2 = pa + mul_sym(ia2, s.c) + uu * (u * inv_d);
      const M6 moved = congruence(s.t, ia2);
      const M6& gp = ch.joints[i - 1].g;
      for (int r = 0; r < 6; ++r) store_row(row_of(gp, r) + row_of(moved, r), ia, r);
      pa = w[i - 1].f + s.t.ad_tr(pa2);
    }
  }
  V6 vdprev{{0, 0, 0}, {-g[0], -g[1], -g[2]}};
  for (std::size_t i = 0; i < n; ++i) {
    LinkState& s = w[i];
    const V6 vd = s.t.ad(vdprev) + s.c;
    const double qdd = (s.u - dot(s.uu, vd)) / s.d;
    ddtheta[i * stride] = qdd;
    s.vd = vd + ch.joints[i].a.s * qdd;
    vdprev = s.vd;
  }
}

// ---------------------------------------------------------------------------------------
// Derivatives of the dynamics (docs/SPEC.md §10). The 6-vectors of the scratch live in a
// caller's buffer of doubles (one allocation per call for the free functions, the calling
// thread's reused buffer for mr::Model), read with v6_of and written with store6.

/// Doubles of scratch rnea_derivatives needs for n joints: the derivatives of link i's twist
/// and acceleration with respect to every θ_k and θ̇_k (4n 6-vectors, overwritten link by
/// link), the derivatives of each link's own wrench term for every pair k ≤ i
/// (n(n+1) 6-vectors) and the running derivatives of the inward pass's wrench (2n
/// 6-vectors).
/// (In doubles, for the size check before anything is allocated, which must not overflow.)
inline double rnea_derivatives_scratch_doubles(double n) {
  return 6.0 * (6.0 * n + n * (n + 1.0));
}
inline std::size_t rnea_derivatives_scratch(std::size_t n) { return 6 * (6 * n + n * (n + 1)); }

/// Doubles of scratch aba_derivatives (and euler_step_derivatives) needs for n joints:
/// rnea_derivatives' plus θ̈, the mass matrix and its Cholesky pivots (n² + 2n).
inline double aba_derivatives_scratch_doubles(double n) {
  return rnea_derivatives_scratch_doubles(n) + n * n + 2.0 * n;
}
inline std::size_t aba_derivatives_scratch(std::size_t n) {
  return rnea_derivatives_scratch(n) + n * n + 2 * n;
}

/// The calling thread's scratch buffer of the derivatives (mr::Model), grown to `doubles`.
inline double* derivatives_workspace(std::size_t doubles) {
  thread_local std::vector<double> w;
  if (w.size() < doubles) w.resize(doubles);
  return w.data();
}

/// The partial derivatives of the RNEA (Eqs. 8.50–8.54 differentiated): ∂τ_i/∂θ_k into
/// dq[i + ldq·k] and ∂τ_i/∂θ̇_k into dqd[i + ldqd·k] (column-major n×n with leading
/// dimensions ldq, ldqd), at the state (θ, θ̇, θ̈) with gravity g and tip wrench F_tip.
/// `scratch` holds rnea_derivatives_scratch(n) doubles.
///
/// With Ad_i X = [Ad_{T_{i,i−1}}] X and T_{i,i−1} = e^{−[A_i]θ_i} M_{i,i−1}, ∂(Ad_i X)/∂θ_i =
/// [ad_{Ad_i X}] A_i, and ∂([Ad_{T_{i+1,i}}]ᵀ F)/∂θ_{i+1} = −[Ad_{T_{i+1,i}}]ᵀ [ad_{A_{i+1}}]ᵀ F.
/// Outward, for k ≤ i (zero for k > i): ∂V_i/∂θ_k = Ad_i ∂V_{i−1}/∂θ_k (k < i),
/// [ad_{Ad_i V_{i−1}}] A_i (k = i); ∂V_i/∂θ̇_k = Ad_i ∂V_{i−1}/∂θ̇_k, A_i;
/// ∂V̇_i/∂θ_k = Ad_i ∂V̇_{i−1}/∂θ_k + [ad_{∂V_i/∂θ_k}] A_i θ̇_i (k < i), [ad_{Ad_i V̇_{i−1}}] A_i +
/// [ad_{∂V_i/∂θ_i}] A_i θ̇_i (k = i); ∂V̇_i/∂θ̇_k = Ad_i ∂V̇_{i−1}/∂θ̇_k + [ad_{∂V_i/∂θ̇_k}] A_i θ̇_i,
/// [ad_{V_i}] A_i. Each link's own wrench term G_i V̇_i − [ad_{V_i}]ᵀ G_i V_i then has the
/// derivative G_i ∂V̇_i − [ad_{∂V_i}]ᵀ G_i V_i − [ad_{V_i}]ᵀ G_i ∂V_i. Inward (F_n, the tip
/// wrench in frame {n}, does not depend on θ): ∂F_i = [Ad_{T_{i+1,i}}]ᵀ ∂F_{i+1} (plus
/// −[Ad_{T_{i+1,i}}]ᵀ [ad_{A_{i+1}}]ᵀ F_{i+1} for θ_{i+1}) + link i's own term, and
/// ∂τ_i = A_iᵀ ∂F_i. O(n²) time and scratch; nothing is allocated. With `ready`, `w`
/// already holds T_{i,i−1}, V_i and c_i at (θ, θ̇) (the ABA's outward pass wrote them).
inline void rnea_derivatives(const Chain& ch, LinkState* w, VecView theta, VecView dtheta,
                             VecView ddtheta, VecView g, VecView ftip, double* scratch,
                             double* dq, std::size_t ldq, double* dqd, std::size_t ldqd,
                             bool ready = false) {
  const std::size_t n = ch.n;
  if (n == 0) return;
  // Each quantity is carried as a pair (P6, spatial_pair.hpp): its θ_k derivative in lane 0,
  // its θ̇_k derivative in lane 1; 12 doubles per pair in the scratch.
  double* const dv = scratch;              // (∂V_i/∂θ_k, ∂V_i/∂θ̇_k), k ≤ i (link i, outward)
  double* const da = dv + 12 * n;          // (∂V̇_i/∂θ_k, ∂V̇_i/∂θ̇_k)
  double* const co = da + 12 * n;          // ∂ of link i's own wrench term, pair (i, k ≤ i)
  double* const df = co + 6 * n * (n + 1);  // (∂F_i/∂θ_k, ∂F_i/∂θ̇_k), k = 0 … n−1 (inward)
  const auto pair = [](std::size_t i, std::size_t k) { return 12 * (i * (i + 1) / 2 + k); };

  // Every loop invariant is a local copy (the transform, the axis, the inertia, V_i, G_i V_i):
  // the scratch and the outputs are plain doubles, so a store into them could otherwise
  // alias a field of the chain or the workspace and force a reload after every 6-vector.
  V6 vprev;
  V6 vdprev{{0, 0, 0}, {-g[0], -g[1], -g[2]}};
  for (std::size_t i = 0; i < n; ++i) {
    LinkState& s = w[i];
    const Joint& l = ch.joints[i];
    const V6 a = l.a.s;
    const V6 adq = a * dtheta[i];
    const Rp t = ready ? s.t : link_transform(l, theta[i]);
    const V6 wv = t.ad(vprev);  // Ad_i V_{i−1}
    const V6 v = ready ? s.v : wv + adq;
    const V6 c = ready ? s.c : ad_mul(v, adq);
    if (!ready) {
      s.t = t;
      s.v = v;
      s.c = c;
    }
    const V6 wa = t.ad(vdprev);  // Ad_i V̇_{i−1}
    const V6 vd = wa + c + a * ddtheta[i];
    const bool rigid = l.rigid;
    const Rigid rg = l.rg;
    const M6* const gm = &l.g;
    const V6 gv = rigid ? rg.mul(v) : mul(*gm, v);
    s.vd = vd;
    s.f = (rigid ? rg.mul(vd) : mul(*gm, vd)) - ad_tr_mul(v, gv);  // F_i's own term, as rnea
    // The derivative of link i's own wrench term from those of V_i (x) and V̇_i (y).
    const auto own = [&](const P6& x, const P6& y) MR_SPATIAL_LAMBDA_INLINE {
      const P6 gx = rigid ? rg.mul(x) : mul(*gm, x);
      const P6 gy = rigid ? rg.mul(y) : mul(*gm, y);
      return gy - ad_tr_mul(x, gv) - ad_tr_mul(v, gx);
    };
    double* const coi = co + pair(i, 0);
    for (std::size_t k = 0; k < i; ++k) {
      const P6 x = ad(t, p6_of(dv + 12 * k));
      const P6 y = ad(t, p6_of(da + 12 * k)) + ad_mul(x, adq);
      store12(x, dv + 12 * k);
      store12(y, da + 12 * k);
      store12(own(x, y), coi + 12 * k);
    }
    const V6 xq = ad_mul(wv, a);
    const P6 x = pair_of(xq, a);
    const P6 y = pair_of(ad_mul(wa, a) + ad_mul(xq, adq), ad_mul(v, a));
    store12(x, dv + 12 * i);
    store12(y, da + 12 * i);
    store12(own(x, y), coi + 12 * i);
    vprev = v;
    vdprev = vd;
  }

  std::fill(df, df + 12 * n, 0.0);
  V6 fnext{{ftip[0], ftip[1], ftip[2]}, {ftip[3], ftip[4], ftip[5]}};
  Rp tnext = ch.tip;
  for (std::size_t i = n; i-- > 0;) {
    const V6 a = ch.joints[i].a.s;
    const V6 fi = tnext.ad_tr(fnext) + w[i].f;  // F_i, as rnea
    if (i + 1 < n) {
      for (std::size_t k = 0; k < n; ++k) store12(ad_tr(tnext, p6_of(df + 12 * k)), df + 12 * k);
      // θ_{i+1} moves the transform F_{i+1} is carried by (lane 0 only).
      const V6 dtr = tnext.ad_tr(ad_tr_mul(ch.joints[i + 1].a.s, fnext));
      store12(p6_of(df + 12 * (i + 1)) - pair_of(dtr, V6{}), df + 12 * (i + 1));
    }
    const double* const coi = co + pair(i, 0);
    for (std::size_t k = 0; k <= i; ++k)
      store12(p6_of(df + 12 * k) + p6_of(coi + 12 * k), df + 12 * k);
    for (std::size_t k = 0; k < n; ++k) {
      const D2 tau_k = dot(a, p6_of(df + 12 * k));
      dq[i + ldq * k] = tau_k[0];
      dqd[i + ldqd * k] = tau_k[1];
    }
    fnext = fi;
    tnext = w[i].t;
  }
}

/// The last step of aba_derivatives: with the mass matrix M in `mm` (n×n column-major,
/// from the CRBA), dq ← −M⁻¹ dq, dqd ← −M⁻¹ dqd and minv ← M⁻¹ (made exactly symmetric),
/// each n×n column-major with its leading dimension. M is factored in place by Cholesky from
/// the last joint to the first — P M P = L Lᵀ with P the reversal of the joints, the order
/// in which the ABA eliminates, so the pivots are its articulated inertias D_i up to
/// rounding. `N` is n when it is known at compile time (the chains of up to 8 joints): then
/// M⁻¹ = P L⁻ᵀ L⁻¹ P is formed (exactly symmetric) and multiplies dq and dqd, products the
/// compiler unrolls; otherwise (`N` = 0) each column is solved by the two triangular
/// substitutions with the reversal in the indexing. A finite pivot that is not > 0 throws mr::singular_error
/// naming `fn`; false (nothing written) when a pivot is not finite.
template <std::size_t N>
inline bool mass_solve(std::size_t n_rt, double* mm, double* inv_diag, double* dq,
                       std::size_t ldq, double* dqd, std::size_t ldqd, double* minv,
                       std::size_t ldm, const char* fn) {
  const std::size_t n = N ? N : n_rt;
  // P M P: element (i, j) ↔ (n−1−i, n−1−j), the reversal of the column-major buffer.
  std::reverse(mm, mm + n * n);
  std::size_t bad = 0;
  double pivot = 0.0;
  if (!cholesky_factor_in_place(n, mm, n, inv_diag, &bad, &pivot)) {
    if (std::isfinite(pivot)) {
      throw singular_error(std::string(fn) +
                           ": the mass matrix is singular (not positive definite): its "
                           "Cholesky pivot of joint " +
                           std::to_string(n - bad) + " is " + num(pivot));
    }
    return false;
  }
  if constexpr (N > 0) {
    // A small chain: M⁻¹ = P L⁻ᵀ L⁻¹ P, then dq ← −M⁻¹ dq and dqd ← −M⁻¹ dqd as products.
    // Every step is independent across the columns (no chain of dependent substitutions
    // per right-hand side), so it runs at the machine's throughput.
    double li[N][N] = {};  // L⁻¹, li[row][col], lower triangular
    for (std::size_t r = 0; r < N; ++r) {
      for (std::size_t c = 0; c < r; ++c) {
        double a = 0.0;
        for (std::size_t k = c; k < r; ++k) a -= mm[r + N * k] * li[k][c];
        li[r][c] = a * inv_diag[r];
      }
      li[r][r] = inv_diag[r];
    }
    for (std::size_t c = 0; c < N; ++c)  // (L⁻ᵀ L⁻¹)_{rc}, mirrored into M⁻¹ reversed
      for (std::size_t r = c; r < N; ++r) {
        double a = 0.0;
        for (std::size_t k = r; k < N; ++k) a += li[k][r] * li[k][c];
        minv[(N - 1 - r) + ldm * (N - 1 - c)] = a;
        minv[(N - 1 - c) + ldm * (N - 1 - r)] = a;
      }
    for (std::size_t k = 0; k < N; ++k) {
      for (double* col : {dq + ldq * k, dqd + ldqd * k}) {
        double x[N];
        for (std::size_t i = 0; i < N; ++i) x[i] = col[i];
        double out[N] = {};
        for (std::size_t j = 0; j < N; ++j)
          for (std::size_t i = 0; i < N; ++i) out[i] -= minv[i + ldm * j] * x[j];
        for (std::size_t i = 0; i < N; ++i) col[i] = out[i];
      }
    }
    return true;
  }
  // x ← M⁻¹ x for a contiguous column x, reading x[n−1−i] as the i-th entry of P x.
  const auto solve = [&](double* x) {
    const auto px = [&](std::size_t i) -> double& { return x[n - 1 - i]; };
    for (std::size_t i = 0; i < n; ++i) {
      double a = px(i);
      for (std::size_t k = 0; k < i; ++k) a -= mm[i + n * k] * px(k);
      px(i) = a * inv_diag[i];
    }
    for (std::size_t i = n; i-- > 0;) {
      double a = px(i);
      for (std::size_t k = i + 1; k < n; ++k) a -= mm[k + n * i] * px(k);
      px(i) = a * inv_diag[i];
    }
  };

  for (std::size_t j = 0; j < n; ++j) {
    double* col = minv + ldm * j;
    std::fill(col, col + n, 0.0);
    col[j] = 1.0;
    solve(col);
  }
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = j + 1; i < n; ++i) {
      const double v = 0.5 * (minv[i + ldm * j] + minv[j + ldm * i]);
      minv[i + ldm * j] = v;
      minv[j + ldm * i] = v;
    }
  for (std::size_t k = 0; k < n; ++k) {
    for (double* col : {dq + ldq * k, dqd + ldqd * k}) {
      solve(col);
      for (std::size_t i = 0; i < n; ++i) col[i] = -col[i];
    }
  }
  return true;
}

/// The partial derivatives of the forward dynamics θ̈ = FD(θ, θ̇, τ): θ̈ by the ABA (whose
/// singularity test, SPEC §2 and §6 rule 1, throws mr::singular_error naming `fn`), then the
/// RNEA's derivatives at (θ, θ̇, θ̈) and, with M(θ) by the CRBA, ∂θ̈/∂θ = −M⁻¹ ∂τ/∂θ into dq,
/// ∂θ̈/∂θ̇ = −M⁻¹ ∂τ/∂θ̇ into dqd and ∂θ̈/∂τ = M⁻¹ (exactly symmetric) into minv, each
/// column-major n×n with its leading dimension. M is factored by Cholesky from the last
/// joint to the first (the order in which the ABA eliminates, so its pivots are the ABA's
/// articulated inertias D_i up to rounding); a finite pivot that is not > 0 after the ABA
/// accepted the chain (rounding at the edge of its test) is mr::singular_error too, and a
/// non-finite one (NaN or ±∞ in θ or the chain) makes all three outputs NaN. `scratch`
/// holds aba_derivatives_scratch(n) doubles.
inline void aba_derivatives(const Chain& ch, LinkState* w, VecView theta, VecView dtheta,
                            VecView tau, VecView g, VecView ftip, double* scratch, double* dq,
                            std::size_t ldq, double* dqd, std::size_t ldqd, double* minv,
                            std::size_t ldm, const char* fn) {
  const std::size_t n = ch.n;
  if (n == 0) return;
  double* const qdd = scratch;
  double* const mm = qdd + n;
  double* const inv_diag = mm + n * n;
  double* const rest = inv_diag + n;
  aba(ch, w, theta, dtheta, tau, g, ftip, qdd, 1, fn);
  rnea_derivatives(ch, w, theta, dtheta, VecView{qdd, 1}, g, ftip, rest, dq, ldq, dqd, ldqd,
                   true);
  crba_at(ch, w, mm);
  const bool ok = [&] {
    switch (n) {
      case 1: return mass_solve<1>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      case 2: return mass_solve<2>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      case 3: return mass_solve<3>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      case 4: return mass_solve<4>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      case 5: return mass_solve<5>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      case 6: return mass_solve<6>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      case 7: return mass_solve<7>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      case 8: return mass_solve<8>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
      default: return mass_solve<0>(n, mm, inv_diag, dq, ldq, dqd, ldqd, minv, ldm, fn);
    }
  }();
  if (!ok) {
    // A non-finite mass matrix (a NaN or ±∞ in θ or in the chain): NaN propagates (SPEC §2),
    // into every entry, as M⁻¹ spreads it.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < n; ++k) {
      std::fill(dq + ldq * k, dq + ldq * k + n, nan);
      std::fill(dqd + ldqd * k, dqd + ldqd * k + n, nan);
      std::fill(minv + ldm * k, minv + ldm * k + n, nan);
    }
  }
}

/// The derivatives of one Euler step of the forward dynamics, x⁺ = (θ + Δt θ̇,
/// θ̇ + Δt FD(θ, θ̇, τ)) with x = (θ, θ̇): A = ∂x⁺/∂x = [[I, Δt I], [Δt ∂θ̈/∂θ, I + Δt ∂θ̈/∂θ̇]]
/// into the column-major 2n×2n A and B = ∂x⁺/∂τ = [[0], [Δt M⁻¹]] into the column-major
/// 2n×n B (aba_derivatives writes its three blocks in place). `scratch` holds
/// aba_derivatives_scratch(n) doubles.
inline void euler_step_derivatives(const Chain& ch, LinkState* w, VecView theta, VecView dtheta,
                                   VecView tau, VecView g, VecView ftip, double dt,
                                   double* scratch, double* A, double* B, const char* fn) {
  const std::size_t n = ch.n;
  if (n == 0) return;
  const std::size_t m = 2 * n;
  aba_derivatives(ch, w, theta, dtheta, tau, g, ftip, scratch, A + n, m, A + n + m * n, m,
                  B + n, m, fn);
  for (std::size_t k = 0; k < n; ++k) {
    double* a0 = A + m * k;        // column k of A: (e_k, Δt ∂θ̈/∂θ_k)
    double* a1 = A + m * (n + k);  // column n + k: (Δt e_k, e_k + Δt ∂θ̈/∂θ̇_k)
    double* b = B + m * k;         // column k of B: (0, Δt M⁻¹ e_k)
    for (std::size_t i = 0; i < n; ++i) {
      a0[i] = (i == k) ? 1.0 : 0.0;
      a0[n + i] *= dt;
      a1[i] = (i == k) ? dt : 0.0;
      a1[n + i] = dt * a1[n + i] + ((i == k) ? 1.0 : 0.0);
      b[i] = 0.0;
      b[n + i] *= dt;
    }
  }
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_CHAIN_HPP
