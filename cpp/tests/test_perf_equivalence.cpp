// Equivalence of the optimized kernels with the textbook definitions built from
// the library's own building blocks: the product of exponentials (Eq. 4.14/4.16) from
// MatrixExp6, the Jacobian columns (Eq. 5.11/5.18) from Adjoint, and the Newton–Raphson IK
// of §6.2.2 with an SVD pseudo-inverse every iteration (the reference's algorithm). The
// fast IK step (normal equations when J is well conditioned) must give the same iterates;
// singular Jacobians must take the pseudo-inverse path and still agree.
#include <catch2/catch.hpp>

#include <cmath>

#include "modern_robotics/forward_kinematics.hpp"
#include "modern_robotics/inverse_kinematics.hpp"
#include "modern_robotics/rigid_body.hpp"
#include "modern_robotics/velocity_kinematics.hpp"

namespace {

// UR5 (textbook Example 4.5): space screw axes and home configuration.
constexpr double kW1 = 0.109, kW2 = 0.082, kL1 = 0.425, kL2 = 0.392, kH1 = 0.089,
                 kH2 = 0.095;

arma::mat ur5_slist() {
  const arma::mat S = {{0, 0, 1, 0, 0, 0},
                       {0, 1, 0, -kH1, 0, 0},
                       {0, 1, 0, -kH1, 0, kL1},
                       {0, 1, 0, -kH1, 0, kL1 + kL2},
                       {0, 0, -1, -kW1, kL1 + kL2, 0},
                       {0, 1, 0, kH2 - kH1, 0, kL1 + kL2}};
  return S.t();
}
arma::mat ur5_m() {
  return {{-1, 0, 0, kL1 + kL2}, {0, 0, 1, kW1 + kW2}, {0, 1, 0, kH1 - kH2}, {0, 0, 0, 1}};
}
// Seven joints: the UR5 plus a redundant revolute joint about x at the wrist.
arma::mat redundant_slist() {
  arma::mat S = ur5_slist();
  S.insert_cols(6, arma::vec{1, 0, 0, 0, kH1 - kH2, -(kW1 + kW2)});
  return S;
}
// Four joints (n < 6: the least-squares step).
arma::mat short_slist() { return ur5_slist().cols(0, 3); }

// B_i = [Ad_{M⁻¹}] S_i (textbook Eq. 4.16).
arma::mat to_body(const arma::mat& Slist, const arma::mat& M) {
  return mr::Adjoint(mr::TransInv(M)) * Slist;
}

arma::mat exp_axis(const arma::mat& list, arma::uword i, double theta) {
  return mr::MatrixExp6(mr::VecTose3(arma::vec(list.col(i) * theta)));
}

arma::mat fk_space_def(const arma::mat& M, const arma::mat& S, const arma::vec& th) {
  arma::mat T(4, 4, arma::fill::eye);
  for (arma::uword i = 0; i < S.n_cols; ++i) T = T * exp_axis(S, i, th[i]);
  return T * M;
}
arma::mat fk_body_def(const arma::mat& M, const arma::mat& B, const arma::vec& th) {
  arma::mat T = M;
  for (arma::uword i = 0; i < B.n_cols; ++i) T = T * exp_axis(B, i, th[i]);
  return T;
}
arma::mat jac_space_def(const arma::mat& S, const arma::vec& th) {
  arma::mat J(6, S.n_cols);
  arma::mat T(4, 4, arma::fill::eye);
  for (arma::uword i = 0; i < S.n_cols; ++i) {
    J.col(i) = mr::Adjoint(T) * S.col(i);
    T = T * exp_axis(S, i, th[i]);
  }
  return J;
}
arma::mat jac_body_def(const arma::mat& B, const arma::vec& th) {
  const arma::uword n = B.n_cols;
  arma::mat J(6, n);
  arma::mat T(4, 4, arma::fill::eye);
  for (arma::uword i = n; i-- > 0;) {
    J.col(i) = mr::Adjoint(T) * B.col(i);
    T = T * exp_axis(B, i, -th[i]);
  }
  return J;
}

// The pseudo-inverse as numpy computes it (σ > 1e-15 σ_max kept).
arma::mat pinv_np(const arma::mat& A) {
  arma::mat U, V;
  arma::vec s;
  REQUIRE(arma::svd_econ(U, s, V, A));
  const double cutoff = 1e-15 * s.max();
  for (arma::uword i = 0; i < s.n_elem; ++i) s[i] = s[i] > cutoff ? 1.0 / s[i] : 0.0;
  return V * arma::diagmat(s) * U.t();
}

bool too_large(const arma::vec& V, double eomg, double ev) {
  return !(arma::norm(V.head(3)) <= eomg && arma::norm(V.tail(3)) <= ev);
}

// Textbook §6.2.2 (the reference's IKinSpace / IKinBody), 20 iterations at most.
std::pair<arma::vec, bool> ik_def(bool space, const arma::mat& list, const arma::mat& M,
                                  const arma::mat& T, arma::vec th, double eomg, double ev) {
  auto error = [&]() {
    const arma::mat Tsb = space ? fk_space_def(M, list, th) : fk_body_def(M, list, th);
    const arma::vec Vb = mr::se3ToVec(mr::MatrixLog6(mr::TransInv(Tsb) * T));
    return space ? arma::vec(mr::Adjoint(Tsb) * Vb) : Vb;
  };
  arma::vec V = error();
  bool err = too_large(V, eomg, ev);
  for (int i = 0; err && i < 20; ++i) {
    const arma::mat J = space ? jac_space_def(list, th) : jac_body_def(list, th);
    th += pinv_np(J) * V;
    V = error();
    err = too_large(V, eomg, ev);
  }
  return {th, err ? false : true};
}

double max_abs(const arma::mat& a, const arma::mat& b) {
  REQUIRE(a.n_rows == b.n_rows);
  REQUIRE(a.n_cols == b.n_cols);
  return arma::abs(a - b).max();
}

struct Case {
  const char* name;
  arma::mat S;
};

}  // namespace

TEST_CASE("optimized FK and Jacobians equal the product-of-exponentials definitions",
          "[perf]") {
  arma::arma_rng::set_seed(20261213);
  const arma::mat M = ur5_m();
  for (const Case& c : {Case{"ur5", ur5_slist()}, Case{"7-dof", redundant_slist()},
                        Case{"4-dof", short_slist()}}) {
    INFO(c.name);
    const arma::mat B = to_body(c.S, M);
    for (int k = 0; k < 50; ++k) {
      const arma::vec th = (arma::randu<arma::vec>(c.S.n_cols) * 2.0 - 1.0) * 3.5;
      CHECK(max_abs(mr::FKinSpace(M, c.S, th), fk_space_def(M, c.S, th)) < 1e-12);
      CHECK(max_abs(mr::FKinBody(M, B, th), fk_body_def(M, B, th)) < 1e-12);
      CHECK(max_abs(mr::JacobianSpace(c.S, th), jac_space_def(c.S, th)) < 1e-12);
      CHECK(max_abs(mr::JacobianBody(B, th), jac_body_def(B, th)) < 1e-12);
    }
  }
}

TEST_CASE("MatrixExp6 / MatrixLog6 agree with Rodrigues and round-trip", "[perf]") {
  arma::arma_rng::set_seed(7);
  for (int k = 0; k < 200; ++k) {
    arma::vec w = arma::randu<arma::vec>(3) * 2.0 - 1.0;
    const double theta = 0.05 + 3.0 * k / 200.0;  // up to just below π
    w = w / arma::norm(w);
    const arma::vec v = arma::randu<arma::vec>(3) * 2.0 - 1.0;
    arma::vec S(6);
    S.head(3) = w * theta;
    S.tail(3) = v;
    const arma::mat T = mr::MatrixExp6(mr::VecTose3(S));
    // R from Rodrigues with the unit axis (textbook Eq. 3.51).
    const arma::mat W = mr::VecToso3(w);
    const arma::mat R =
        arma::eye(3, 3) + std::sin(theta) * W + (1.0 - std::cos(theta)) * W * W;
    CHECK(max_abs(T.submat(0, 0, 2, 2), R) < 1e-12);
    CHECK(max_abs(mr::se3ToVec(mr::MatrixLog6(T)), S) < 1e-10);
  }
}

TEST_CASE("IK with the fast Newton step follows the pseudo-inverse iterates", "[perf]") {
  arma::arma_rng::set_seed(42);
  const arma::mat M = ur5_m();
  for (const Case& c : {Case{"ur5", ur5_slist()}, Case{"7-dof", redundant_slist()},
                        Case{"4-dof", short_slist()}}) {
    INFO(c.name);
    const arma::mat B = to_body(c.S, M);
    int converged = 0;
    for (int k = 0; k < 40; ++k) {
      const arma::uword n = c.S.n_cols;
      const arma::vec goal = (arma::randu<arma::vec>(n) * 2.0 - 1.0) * 3.0;
      const arma::vec guess = goal + (arma::randu<arma::vec>(n) * 2.0 - 1.0) * 0.2;
      const arma::mat Ts = fk_space_def(M, c.S, goal);
      const auto got_s = mr::IKinSpace(c.S, M, Ts, guess, 1e-6, 1e-6);
      const auto want_s = ik_def(true, c.S, M, Ts, guess, 1e-6, 1e-6);
      const auto got_b = mr::IKinBody(B, M, Ts, guess, 1e-6, 1e-6);
      const auto want_b = ik_def(false, B, M, Ts, guess, 1e-6, 1e-6);
      CHECK(got_s.second == want_s.second);
      CHECK(got_b.second == want_b.second);
      if (want_s.second) {
        ++converged;
        CHECK(max_abs(got_s.first, want_s.first) < 1e-9);
      }
      if (want_b.second) CHECK(max_abs(got_b.first, want_b.first) < 1e-9);
    }
    CHECK(converged > 0);
  }
}

TEST_CASE("IK from a singular configuration takes the pseudo-inverse path", "[perf]") {
  // θ = 0 is a UR5 singularity (joints 2–4 parallel and the arm stretched): J has rank < 6,
  // so the normal equations are refused and the numpy-style pseudo-inverse step is taken.
  const arma::mat S = ur5_slist();
  const arma::mat M = ur5_m();
  const arma::vec zero(6, arma::fill::zeros);
  REQUIRE(arma::rank(mr::JacobianSpace(S, zero)) < 6);
  const arma::vec goal = {0.3, -0.4, 0.6, -0.2, 0.5, 0.1};
  const arma::mat Ts = fk_space_def(M, S, goal);
  const auto got = mr::IKinSpace(S, M, Ts, zero, 1e-6, 1e-6);
  const auto want = ik_def(true, S, M, Ts, zero, 1e-6, 1e-6);
  CHECK(got.second == want.second);
  CHECK(max_abs(got.first, want.first) < 1e-9);
  const arma::mat Bl = to_body(S, M);
  const auto gotb = mr::IKinBody(Bl, M, Ts, zero, 1e-6, 1e-6);
  const auto wantb = ik_def(false, Bl, M, Ts, zero, 1e-6, 1e-6);
  CHECK(gotb.second == wantb.second);
  CHECK(max_abs(gotb.first, wantb.first) < 1e-9);
}
