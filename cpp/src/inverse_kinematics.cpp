// Chapter 6: numerical inverse kinematics (Newton–Raphson, textbook §6.2.2).
#include "modern_robotics/inverse_kinematics.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "detail/chain.hpp"
#include "detail/checks.hpp"
#include "detail/pinv.hpp"
#include "detail/spd.hpp"

namespace mr {

namespace {

constexpr int kMaxIterations = 20;  // the reference's maxiterations

void check_ik(const char* fn, const char* list_name, const arma::mat& list,
              const arma::mat& M, const arma::mat& T, const arma::vec& thetalist0,
              double eomg, double ev) {
  detail::check_screw_list(fn, list_name, list);
  detail::check_shape(fn, "M", M, 4, 4);
  detail::check_shape(fn, "T", T, 4, 4);
  detail::check_joint_vec(fn, "thetalist0", thetalist0, list.n_cols, list_name);
  detail::check_nonnegative(fn, "eomg", eomg);
  detail::check_nonnegative(fn, "ev", ev);
}

// Reciprocal condition number below which the Gram matrix JᵀJ (or JJᵀ) is deemed too
// ill-conditioned for the normal equations: 1e-6 on the Gram matrix is 1e-3 on J.
constexpr double kMinGramRcond = 1e-6;

// Cholesky solve (detail/spd.hpp) and condition check of spd_solve for a compile-time
// size m. The condition check is on an upper bound of κ₂(G) = ‖G‖₂‖G⁻¹‖₂: ‖G‖₂ ≤ ‖G‖_F and
// ‖G⁻¹‖₂ = ‖L⁻¹‖₂² ≤ ‖L⁻¹‖_F².
template <int m>
bool spd_solve_fixed(const double* G, double* b) {
  detail::Cholesky<m> ch;
  if (!ch.factor(G)) return false;
  double gnorm = 0.0;
  for (int i = 0; i < m * m; ++i) gnorm += G[i] * G[i];
  const double kappa_bound = std::sqrt(gnorm) * ch.inv_frobenius2();
  if (!(kappa_bound * kMinGramRcond <= 1.0)) return false;  // also false for NaN
  ch.solve(b);
  for (int i = 0; i < m; ++i) {
    if (!std::isfinite(b[i])) return false;
  }
  return true;
}

// Solves G x = b in place (b ← x) for the m×m (1 ≤ m ≤ 6) symmetric positive definite G
// (column-major) by Cholesky, after checking an upper bound of G's condition number
// (‖G‖_F ‖L⁻¹‖_F² ≥ κ₂(G)). Returns false (b garbage) when G is not safely positive definite or
// anything is non-finite; the caller then falls back to the pseudo-inverse.
bool spd_solve(const double* G, int m, double* b) {
  switch (m) {
    case 1: return spd_solve_fixed<1>(G, b);
    case 2: return spd_solve_fixed<2>(G, b);
    case 3: return spd_solve_fixed<3>(G, b);
    case 4: return spd_solve_fixed<4>(G, b);
    case 5: return spd_solve_fixed<5>(G, b);
    case 6: return spd_solve_fixed<6>(G, b);
    default: return false;
  }
}

// The Newton step Δθ = J⁺V for the 6×n Jacobian J (column-major, n ≥ 1). For a
// well-conditioned J it is computed as the least-squares solution (JᵀJ)⁻¹JᵀV (n ≤ 6) or the
// minimum-norm solution Jᵀ(JJᵀ)⁻¹V (n > 6), both equal to J⁺V for full-rank J; otherwise
// (or if anything is non-finite) by the numpy-compatible pseudo-inverse (SPEC §3.8).
void newton_step(const double* J, arma::uword n, const double* V, double* dtheta) {
  if (n >= 1) {
    double G[36];
    double b[6];
    if (n <= 6) {
      const int m = static_cast<int>(n);
      for (int c = 0; c < m; ++c) {
        for (int r = c; r < m; ++r) {
          double a = 0.0;
          for (int k = 0; k < 6; ++k) a += J[6 * r + k] * J[6 * c + k];
          G[r + m * c] = a;
          G[c + m * r] = a;
        }
        double a = 0.0;
        for (int k = 0; k < 6; ++k) a += J[6 * c + k] * V[k];
        b[c] = a;
      }
      if (spd_solve(G, m, b)) {
        for (int i = 0; i < m; ++i) dtheta[i] = b[i];
        return;
      }
    } else {
      for (int c = 0; c < 6; ++c) {
        for (int r = c; r < 6; ++r) {
          double a = 0.0;
          for (arma::uword k = 0; k < n; ++k) a += J[6 * k + r] * J[6 * k + c];
          G[r + 6 * c] = a;
          G[c + 6 * r] = a;
        }
        b[c] = V[c];
      }
      if (spd_solve(G, 6, b)) {
        for (arma::uword i = 0; i < n; ++i) {
          const double* Ji = J + 6 * i;
          dtheta[i] = Ji[0] * b[0] + Ji[1] * b[1] + Ji[2] * b[2] + Ji[3] * b[3] +
                      Ji[4] * b[4] + Ji[5] * b[5];
        }
        return;
      }
    }
  }
  const arma::mat Jm(J, 6, n);
  const arma::vec step = detail::pinv_numpy(Jm) * arma::vec(V, 6);
  for (arma::uword i = 0; i < n; ++i) dtheta[i] = step[i];
}

// The body error twist V_b with [V_b] = log(T_sb⁻¹ T_sd) (textbook §6.2.2).
detail::V6 body_error(const detail::Rp& Tsb, const detail::Rp& Tsd) {
  return detail::log6(Tsb.inv() * Tsd);
}

// The reference's `norm(ω) > eomg or norm(v) > ev`, written so that a NaN error counts as
// "not converged" (the reference would report success on NaN).
bool error_too_large(const detail::V6& V, double eomg, double ev) {
  return !(detail::norm3(V.w) <= eomg && detail::norm3(V.v) <= ev);
}

// The reference's Newton–Raphson iteration: `evaluate(θ, J, V)` writes the Jacobian J
// (6×n) and the error twist V at θ, in the frame of the Jacobian; the error is checked
// before the first step, and at most kMaxIterations steps θ ← θ + J⁺V are taken. One
// workspace (J and Δθ) is allocated per solve, none per step (the pseudo-inverse fallback
// of a rank-deficient step excepted: the SVD allocates).
template <class Evaluate>
std::pair<arma::vec, bool> newton(arma::vec thetalist, double eomg, double ev,
                                  const Evaluate& evaluate) {
  const arma::uword n = thetalist.n_elem;
  std::vector<double> work(7 * n);
  double* J = work.data();
  double* dtheta = J + 6 * n;
  detail::V6 V = evaluate(thetalist, J);
  bool err = error_too_large(V, eomg, ev);
  for (int it = 0; err && it < kMaxIterations; ++it) {
    double v[6];
    detail::store6(V, v);
    newton_step(J, n, v, dtheta);
    for (arma::uword i = 0; i < n; ++i) thetalist[i] += dtheta[i];
    V = evaluate(thetalist, J);
    err = error_too_large(V, eomg, ev);
  }
  return {std::move(thetalist), !err};
}

}  // namespace

std::pair<arma::vec, bool> IKinBody(const arma::mat& Blist, const arma::mat& M,
                                    const arma::mat& T, const arma::vec& thetalist0,
                                    double eomg, double ev) {
  check_ik("IKinBody", "Blist", Blist, M, T, thetalist0, eomg, ev);
  const detail::Rp Tsd = detail::rp_of44(T.memptr());
  const detail::Rp Mp = detail::rp_of44(M.memptr());
  const detail::ListAxis axis{Blist.memptr()};
  // One backward pass gives J_b (textbook Eq. 5.18) and T_sb = M (e^{−[Bₙ]θₙ} ⋯ e^{−[B₁]θ₁})⁻¹.
  return newton(thetalist0, eomg, ev, [&](const arma::vec& theta, double* J) {
    const detail::Rp Tinv = detail::jacobian_body(Blist.n_cols, axis, detail::view(theta), J);
    return body_error(Mp * Tinv.inv(), Tsd);
  });
}

std::pair<arma::vec, bool> IKinSpace(const arma::mat& Slist, const arma::mat& M,
                                     const arma::mat& T, const arma::vec& thetalist0,
                                     double eomg, double ev) {
  check_ik("IKinSpace", "Slist", Slist, M, T, thetalist0, eomg, ev);
  const detail::Rp Tsd = detail::rp_of44(T.memptr());
  const detail::Rp Mp = detail::rp_of44(M.memptr());
  const detail::ListAxis axis{Slist.memptr()};
  // One forward pass gives J_s (textbook Eq. 5.11) and T_sb = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M
  // (Eq. 4.14); V_s = [Ad_{T_sb}] V_b.
  return newton(thetalist0, eomg, ev, [&](const arma::vec& theta, double* J) {
    const detail::Rp Tsb =
        detail::jacobian_space(Slist.n_cols, axis, detail::view(theta), J) * Mp;
    return Tsb.ad(body_error(Tsb, Tsd));
  });
}

}  // namespace mr
