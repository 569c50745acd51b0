// The derivatives of the kinematics and dynamics (docs/SPEC.md §10): JacobianSpaceDot,
// JacobianBodyDot, InverseDynamicsDerivatives, ForwardDynamicsDerivatives and
// EulerStepDerivatives, against central finite differences of the functions they
// differentiate on random 6- and 7-joint chains (non-diagonal rigid inertias, one general
// symmetric inertia, a prismatic joint, nonzero θ̇ and F_tip), against the identities that
// tie them together, the mr::Model methods against the free functions, the empty chain and
// every error with its exact message.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <atomic>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "modern_robotics/modern_robotics.hpp"
#include "mr_test_helpers.hpp"
#include "test_dynamics_robots.hpp"

namespace {

/// A random open chain in the reference's description.
struct Chain {
  arma::mat M;                   ///< home end-effector frame
  arma::mat Slist;               ///< 6×n
  arma::mat Blist;               ///< Ad_{M⁻¹} Slist
  std::vector<arma::mat> Mlist;  ///< n+1
  std::vector<arma::mat> Glist;  ///< n
  arma::vec g{0.3, -0.2, -9.81};
  arma::uword n() const { return Slist.n_cols; }
};

arma::vec uniform(std::mt19937& rng, arma::uword n, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  arma::vec v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

arma::mat random_rotation(std::mt19937& rng) {
  return mr::MatrixExp3(mr::VecToso3(uniform(rng, 3, -2.0, 2.0)));
}

/// n joints: joint `prismatic` slides, the others turn; every rotational inertia is a
/// rotated diagonal (non-diagonal in the link frame, rigid-body form), except link
/// `general`'s, a general symmetric positive definite 6×6 matrix.
Chain random_chain(unsigned seed, arma::uword n, arma::uword prismatic, arma::uword general) {
  std::mt19937 rng(seed);
  Chain c;
  arma::mat T(4, 4, arma::fill::eye);  // M_{0,i}
  c.Slist.set_size(6, n);
  for (arma::uword i = 0; i <= n; ++i) {
    const arma::mat Mi = mr::RpToTrans(random_rotation(rng), uniform(rng, 3, -0.4, 0.4));
    c.Mlist.push_back(Mi);
    T = T * Mi;
    if (i == n) break;
    // The joint axis through the origin of link frame {i+1}, in a random direction.
    const arma::vec axis = arma::normalise(uniform(rng, 3, -1.0, 1.0));
    const arma::vec q = T(arma::span(0, 2), 3);
    const arma::vec w = T(arma::span(0, 2), arma::span(0, 2)) * axis;
    if (i == prismatic) {
      c.Slist.col(i) = arma::join_cols(arma::vec(3, arma::fill::zeros), w);
    } else {
      c.Slist.col(i) = arma::join_cols(w, -arma::cross(w, q));
    }
    arma::mat G(6, 6, arma::fill::zeros);
    if (i == general) {
      const arma::mat X = arma::reshape(uniform(rng, 36, -1.0, 1.0), 6, 6);
      G = X * X.t() + 0.5 * arma::eye(6, 6);
    } else {
      const arma::mat R = random_rotation(rng);
      G(arma::span(0, 2), arma::span(0, 2)) = R * arma::diagmat(uniform(rng, 3, 0.02, 0.3)) * R.t();
      G(arma::span(3, 5), arma::span(3, 5)) = uniform(rng, 1, 0.5, 3.0)[0] * arma::eye(3, 3);
    }
    c.Glist.push_back(G);
  }
  c.M = T;
  c.Blist = mr::Adjoint(mr::TransInv(c.M)) * c.Slist;
  return c;
}

/// The two chains of the tests: 6 joints (joint 3 prismatic), 7 joints (joint 5 prismatic,
/// link 2 a general inertia).
const Chain& chain_by_index(int i) {
  static const Chain six = random_chain(11u, 6, 2, 99);
  static const Chain seven = random_chain(23u, 7, 4, 1);
  return i == 0 ? six : seven;
}

/// The central difference (f(x + h e_k) − f(x − h e_k)) / 2h, column k per k.
arma::mat central(const std::function<arma::vec(const arma::vec&)>& f, const arma::vec& x,
                  double h = 1e-6) {
  arma::mat out;
  for (arma::uword k = 0; k < x.n_elem; ++k) {
    arma::vec xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const arma::vec d = (f(xp) - f(xm)) / (2.0 * h);
    if (k == 0) out.set_size(d.n_elem, x.n_elem);
    out.col(k) = d;
  }
  return out;
}

/// REQUIRE |a − e| ≤ rel · max(1, max|e|) element by element.
void require_close(const arma::mat& actual, const arma::mat& expected, double rel) {
  const double scale = std::max(1.0, arma::abs(expected).max());
  INFO("actual:\n" << mr_test::show(actual) << "expected:\n" << mr_test::show(expected));
  REQUIRE(mr_test::approx_equal(actual, expected, rel * scale));
}

/// The message of what f throws as E ("" and a failed check if it throws nothing or else).
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  FAIL("no exception of the expected type");
  return "";
}

struct State {
  arma::vec th, dth, ddth, tau, F;
};

State random_state(std::mt19937& rng, arma::uword n) {
  return {uniform(rng, n, -M_PI, M_PI), uniform(rng, n, -2.0, 2.0), uniform(rng, n, -3.0, 3.0),
          uniform(rng, n, -5.0, 5.0), uniform(rng, 6, -2.0, 2.0)};
}

}  // namespace

// --- finite differences --------------------------------------------------------------------

TEST_CASE("JacobianSpaceDot and JacobianBodyDot are the time derivatives of the Jacobians",
          "[derivatives][JacobianSpaceDot][JacobianBodyDot]") {
  const int which = GENERATE(0, 1);
  const Chain& c = chain_by_index(which);
  std::mt19937 rng(100u + static_cast<unsigned>(which));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = random_state(rng, c.n());
    INFO("chain " << which << ", trial " << trial);
    // d/dt J(θ + t θ̇) at t = 0 by a central difference in t.
    const auto along = [&](auto jac, const arma::mat& list) {
      const double h = 1e-6;
      return arma::mat((jac(list, s.th + h * s.dth) - jac(list, s.th - h * s.dth)) / (2.0 * h));
    };
    require_close(mr::JacobianSpaceDot(c.Slist, s.th, s.dth),
                  along(&mr::JacobianSpace, c.Slist), 1e-6);
    require_close(mr::JacobianBodyDot(c.Blist, s.th, s.dth), along(&mr::JacobianBody, c.Blist),
                  1e-6);
    // The first space column and the last body column do not move.
    REQUIRE(arma::all(mr::JacobianSpaceDot(c.Slist, s.th, s.dth).col(0) == 0.0));
    REQUIRE(arma::all(mr::JacobianBodyDot(c.Blist, s.th, s.dth).col(c.n() - 1) == 0.0));
  }
}

TEST_CASE("InverseDynamicsDerivatives equal central differences of InverseDynamics",
          "[derivatives][InverseDynamicsDerivatives]") {
  const int which = GENERATE(0, 1);
  const Chain& c = chain_by_index(which);
  std::mt19937 rng(200u + static_cast<unsigned>(which));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = random_state(rng, c.n());
    INFO("chain " << which << ", trial " << trial);
    const auto [dq, dqd] = mr::InverseDynamicsDerivatives(s.th, s.dth, s.ddth, c.g, s.F,
                                                          c.Mlist, c.Glist, c.Slist);
    REQUIRE(dq.n_rows == c.n());
    REQUIRE(dq.n_cols == c.n());
    const arma::mat fq = central(
        [&](const arma::vec& x) {
          return mr::InverseDynamics(x, s.dth, s.ddth, c.g, s.F, c.Mlist, c.Glist, c.Slist);
        },
        s.th);
    const arma::mat fqd = central(
        [&](const arma::vec& x) {
          return mr::InverseDynamics(s.th, x, s.ddth, c.g, s.F, c.Mlist, c.Glist, c.Slist);
        },
        s.dth);
    require_close(dq, fq, 1e-6);
    require_close(dqd, fqd, 1e-6);
  }
}

TEST_CASE("ForwardDynamicsDerivatives equal central differences of ForwardDynamics",
          "[derivatives][ForwardDynamicsDerivatives]") {
  const int which = GENERATE(0, 1);
  const Chain& c = chain_by_index(which);
  std::mt19937 rng(300u + static_cast<unsigned>(which));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = random_state(rng, c.n());
    INFO("chain " << which << ", trial " << trial);
    const auto [dq, dqd, dtau] = mr::ForwardDynamicsDerivatives(s.th, s.dth, s.tau, c.g, s.F,
                                                                c.Mlist, c.Glist, c.Slist);
    const auto fd = [&](const arma::vec& th, const arma::vec& dth, const arma::vec& tau) {
      return mr::ForwardDynamics(th, dth, tau, c.g, s.F, c.Mlist, c.Glist, c.Slist);
    };
    require_close(dq, central([&](const arma::vec& x) { return fd(x, s.dth, s.tau); }, s.th),
                  1e-6);
    require_close(dqd, central([&](const arma::vec& x) { return fd(s.th, x, s.tau); }, s.dth),
                  1e-6);
    require_close(dtau, central([&](const arma::vec& x) { return fd(s.th, s.dth, x); }, s.tau),
                  1e-6);
  }
}

TEST_CASE("EulerStepDerivatives equal central differences of one Euler step",
          "[derivatives][EulerStepDerivatives]") {
  const int which = GENERATE(0, 1);
  const Chain& c = chain_by_index(which);
  const arma::uword n = c.n();
  std::mt19937 rng(400u + static_cast<unsigned>(which));
  const double dt = 0.01;
  const State s = random_state(rng, n);
  // x⁺ = EulerStep of ForwardDynamics, as ForwardDynamicsTrajectory with intRes = 1.
  const auto step = [&](const arma::vec& x, const arma::vec& tau) {
    const arma::vec th = x.head(n), dth = x.tail(n);
    const arma::vec dd = mr::ForwardDynamics(th, dth, tau, c.g, s.F, c.Mlist, c.Glist, c.Slist);
    const auto next = mr::EulerStep(th, dth, dd, dt);
    const arma::mat traj =
        mr::ForwardDynamicsTrajectory(th, dth, arma::join_rows(tau, tau).t(), c.g,
                                      arma::join_rows(s.F, s.F).t(), c.Mlist, c.Glist, c.Slist,
                                      dt, 1).first;
    REQUIRE(arma::approx_equal(traj.row(1).t(), next.first, "absdiff", 0.0));
    return arma::vec(arma::join_cols(next.first, next.second));
  };
  const arma::vec x = arma::join_cols(s.th, s.dth);
  const auto [A, B] = mr::EulerStepDerivatives(s.th, s.dth, s.tau, c.g, s.F, c.Mlist, c.Glist,
                                               c.Slist, dt);
  REQUIRE(A.n_rows == 2 * n);
  REQUIRE(A.n_cols == 2 * n);
  REQUIRE(B.n_rows == 2 * n);
  REQUIRE(B.n_cols == n);
  require_close(A, central([&](const arma::vec& y) { return step(y, s.tau); }, x), 1e-6);
  require_close(B, central([&](const arma::vec& t) { return step(x, t); }, s.tau), 1e-6);
}

// --- identities ------------------------------------------------------------------------------

TEST_CASE("ForwardDynamicsDerivatives: dddtheta_dtau is the inverse of the mass matrix, and "
          "the other two are -M^-1 times InverseDynamicsDerivatives at the forward dynamics",
          "[derivatives][ForwardDynamicsDerivatives][identities]") {
  const int which = GENERATE(0, 1, 2, 3);
  // The two random chains, the UR5 and the Panda.
  const Chain& c = which < 2 ? chain_by_index(which) : chain_by_index(0);
  const mr_test::Robot* robot = which == 2 ? &mr_test::ur5() : which == 3 ? &mr_test::panda() : nullptr;
  const arma::mat& S = robot ? robot->Slist : c.Slist;
  const auto& Ml = robot ? robot->Mlist : c.Mlist;
  const auto& Gl = robot ? robot->Glist : c.Glist;
  const arma::vec& g = robot ? robot->g : c.g;
  const arma::uword n = S.n_cols;
  std::mt19937 rng(500u + static_cast<unsigned>(which));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = random_state(rng, n);
    INFO("case " << which << ", trial " << trial);
    const auto [dq, dqd, minv] =
        mr::ForwardDynamicsDerivatives(s.th, s.dth, s.tau, g, s.F, Ml, Gl, S);
    const arma::mat M = mr::MassMatrix(s.th, Ml, Gl, S);
    // M⁻¹, exactly symmetric, times M is I.
    REQUIRE(arma::approx_equal(minv, minv.t(), "absdiff", 0.0));
    MR_REQUIRE_APPROX(minv * M, arma::eye(n, n), 1e-10);
    MR_REQUIRE_APPROX(M * minv, arma::eye(n, n), 1e-10);
    // −M⁻¹ × InverseDynamicsDerivatives at θ̈ = ForwardDynamics.
    const arma::vec dd = mr::ForwardDynamics(s.th, s.dth, s.tau, g, s.F, Ml, Gl, S);
    const auto [tq, tqd] = mr::InverseDynamicsDerivatives(s.th, s.dth, dd, g, s.F, Ml, Gl, S);
    require_close(dq, arma::mat(-arma::solve(M, tq)), 1e-10);
    require_close(dqd, arma::mat(-arma::solve(M, tqd)), 1e-10);
  }
}

TEST_CASE("InverseDynamicsDerivatives on the UR5 and the Panda equal central differences",
          "[derivatives][InverseDynamicsDerivatives][robots]") {
  const int which = GENERATE(0, 1);
  const mr_test::Robot& r = which == 0 ? mr_test::ur5() : mr_test::panda();
  std::mt19937 rng(600u + static_cast<unsigned>(which));
  const State s = random_state(rng, r.n());
  const auto [dq, dqd] =
      mr::InverseDynamicsDerivatives(s.th, s.dth, s.ddth, r.g, s.F, r.Mlist, r.Glist, r.Slist);
  const auto id = [&](const arma::vec& th, const arma::vec& dth) {
    return mr::InverseDynamics(th, dth, s.ddth, r.g, s.F, r.Mlist, r.Glist, r.Slist);
  };
  require_close(dq, central([&](const arma::vec& x) { return id(x, s.dth); }, s.th), 1e-6);
  require_close(dqd, central([&](const arma::vec& x) { return id(s.th, x); }, s.dth), 1e-6);
}

TEST_CASE("InverseDynamicsDerivatives: dtau_ddtheta is linear in the rates and does not see "
          "gravity, the accelerations or the tip wrench",
          "[derivatives][InverseDynamicsDerivatives][identities]") {
  const Chain& c = chain_by_index(1);
  std::mt19937 rng(650u);
  const State s = random_state(rng, c.n());
  const arma::vec z3(3, arma::fill::zeros), z6(6, arma::fill::zeros), zn(c.n(), arma::fill::zeros);
  const arma::mat a =
      mr::InverseDynamicsDerivatives(s.th, s.dth, s.ddth, c.g, s.F, c.Mlist, c.Glist, c.Slist).second;
  const arma::mat b =
      mr::InverseDynamicsDerivatives(s.th, s.dth, zn, z3, z6, c.Mlist, c.Glist, c.Slist).second;
  require_close(a, b, 1e-12);
  // c(θ, θ̇) is quadratic in θ̇: ∂c/∂θ̇ · θ̇ = 2c.
  const arma::vec cq = mr::VelQuadraticForces(s.th, s.dth, c.Mlist, c.Glist, c.Slist);
  require_close(b * s.dth, 2.0 * cq, 1e-12);
  // At rest the rate derivative vanishes; the θ derivative is that of g(θ) + Jᵀ(θ)F + M(θ)θ̈.
  const arma::mat r =
      mr::InverseDynamicsDerivatives(s.th, zn, s.ddth, c.g, s.F, c.Mlist, c.Glist, c.Slist).second;
  REQUIRE(arma::abs(r).max() == 0.0);
}

TEST_CASE("JacobianBodyDot = [Ad_{T^-1}] (JacobianSpaceDot - [ad_{V_s}] J_s)",
          "[derivatives][JacobianSpaceDot][JacobianBodyDot][identities]") {
  const int which = GENERATE(0, 1);
  const Chain& c = chain_by_index(which);
  std::mt19937 rng(700u + static_cast<unsigned>(which));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = random_state(rng, c.n());
    const arma::mat Js = mr::JacobianSpace(c.Slist, s.th);
    const arma::mat T = mr::FKinSpace(c.M, c.Slist, s.th);
    const arma::vec Vs = Js * s.dth;
    const arma::mat expected =
        mr::Adjoint(mr::TransInv(T)) * (mr::JacobianSpaceDot(c.Slist, s.th, s.dth) - mr::ad(Vs) * Js);
    require_close(mr::JacobianBodyDot(c.Blist, s.th, s.dth), expected, 1e-10);
  }
}

TEST_CASE("EulerStepDerivatives are assembled from ForwardDynamicsDerivatives' blocks",
          "[derivatives][EulerStepDerivatives][identities]") {
  const int which = GENERATE(0, 1);
  const Chain& c = chain_by_index(which);
  const arma::uword n = c.n();
  std::mt19937 rng(800u + static_cast<unsigned>(which));
  const State s = random_state(rng, n);
  const double dt = 0.002;
  const auto [A, B] =
      mr::EulerStepDerivatives(s.th, s.dth, s.tau, c.g, s.F, c.Mlist, c.Glist, c.Slist, dt);
  const auto [dq, dqd, minv] =
      mr::ForwardDynamicsDerivatives(s.th, s.dth, s.tau, c.g, s.F, c.Mlist, c.Glist, c.Slist);
  const arma::mat I = arma::eye(n, n), Z(n, n, arma::fill::zeros);
  const arma::mat Ae = arma::join_cols(arma::join_rows(I, dt * I),
                                       arma::join_rows(dt * dq, I + dt * dqd));
  const arma::mat Be = arma::join_cols(Z, dt * minv);
  // The same arithmetic: equal bit for bit.
  MR_REQUIRE_APPROX(A, Ae, 0.0);
  MR_REQUIRE_APPROX(B, Be, 0.0);
}

// --- mr::Model -------------------------------------------------------------------------------

TEST_CASE("Model's derivatives equal the free functions",
          "[derivatives][Model]") {
  const int which = GENERATE(0, 1);
  const Chain& c = chain_by_index(which);
  const mr::Model model(c.M, c.Slist, c.Mlist, c.Glist);
  std::mt19937 rng(900u + static_cast<unsigned>(which));
  // Outputs of the wrong shape are resized; right-shaped ones are reused.
  arma::mat a(1, 1), b, d1(3, 3), d2, d3, A(2, 5), B;
  for (int trial = 0; trial < 3; ++trial) {
    const State s = random_state(rng, c.n());
    INFO("chain " << which << ", trial " << trial);
    model.InverseDynamicsDerivatives(s.th, s.dth, s.ddth, c.g, s.F, a, b);
    const auto id = mr::InverseDynamicsDerivatives(s.th, s.dth, s.ddth, c.g, s.F, c.Mlist,
                                                   c.Glist, c.Slist);
    MR_REQUIRE_APPROX(a, id.first, 0.0);
    MR_REQUIRE_APPROX(b, id.second, 0.0);
    model.ForwardDynamicsDerivatives(s.th, s.dth, s.tau, c.g, s.F, d1, d2, d3);
    const auto fd = mr::ForwardDynamicsDerivatives(s.th, s.dth, s.tau, c.g, s.F, c.Mlist,
                                                   c.Glist, c.Slist);
    MR_REQUIRE_APPROX(d1, std::get<0>(fd), 0.0);
    MR_REQUIRE_APPROX(d2, std::get<1>(fd), 0.0);
    MR_REQUIRE_APPROX(d3, std::get<2>(fd), 0.0);
    model.EulerStepDerivatives(s.th, s.dth, s.tau, c.g, s.F, 0.05, A, B);
    const auto es = mr::EulerStepDerivatives(s.th, s.dth, s.tau, c.g, s.F, c.Mlist, c.Glist,
                                             c.Slist, 0.05);
    MR_REQUIRE_APPROX(A, es.first, 0.0);
    MR_REQUIRE_APPROX(B, es.second, 0.0);
  }
}

TEST_CASE("Threads sharing one const Model get the single-thread derivatives",
          "[derivatives][Model][threads]") {
  // Each thread's scratch is its own: chains of different sizes on the same threads too.
  const Chain& c6 = chain_by_index(0);
  const Chain& c7 = chain_by_index(1);
  const mr::Model m6(c6.M, c6.Slist, c6.Mlist, c6.Glist);
  const mr::Model m7(c7.M, c7.Slist, c7.Mlist, c7.Glist);
  const int kStates = 16;
  std::mt19937 rng(950u);
  std::vector<State> s6, s7;
  std::vector<arma::mat> a6(kStates), b6(kStates), a7(kStates), b7(kStates);
  for (int k = 0; k < kStates; ++k) {
    s6.push_back(random_state(rng, 6));
    s7.push_back(random_state(rng, 7));
    m6.EulerStepDerivatives(s6[k].th, s6[k].dth, s6[k].tau, c6.g, s6[k].F, 0.01, a6[k], b6[k]);
    m7.EulerStepDerivatives(s7[k].th, s7[k].dth, s7[k].tau, c7.g, s7[k].F, 0.01, a7[k], b7[k]);
  }
  std::atomic<int> wrong{0};
  auto work = [&](int offset) {
    arma::mat A, B, D1, D2;
    for (int it = 0; it < 200; ++it) {
      const int k = (it * 5 + offset) % kStates;
      const bool seven = (it + offset) % 2 == 1;
      const State& s = seven ? s7[k] : s6[k];
      (seven ? m7 : m6).EulerStepDerivatives(s.th, s.dth, s.tau, seven ? c7.g : c6.g, s.F, 0.01,
                                             A, B);
      if (!arma::approx_equal(A, seven ? a7[k] : a6[k], "absdiff", 0.0)) ++wrong;
      if (!arma::approx_equal(B, seven ? b7[k] : b6[k], "absdiff", 0.0)) ++wrong;
      (seven ? m7 : m6).InverseDynamicsDerivatives(s.th, s.dth, s.ddth, seven ? c7.g : c6.g, s.F,
                                                   D1, D2);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t) pool.emplace_back(work, 3 * t);
  for (auto& t : pool) t.join();
  CHECK(wrong.load() == 0);
}

// --- the empty chain ------------------------------------------------------------------------

TEST_CASE("Derivatives of an empty chain (n = 0)", "[derivatives][edge]") {
  const arma::mat S(6, 0);
  const arma::vec e;
  const std::vector<arma::mat> Ml{arma::eye(4, 4)};
  const std::vector<arma::mat> Gl;
  const arma::vec g{0, 0, -9.8}, F{1, 2, 3, 4, 5, 6};
  const auto shape = [](const arma::mat& m, arma::uword r, arma::uword c) {
    return m.n_rows == r && m.n_cols == c;
  };
  CHECK(shape(mr::JacobianSpaceDot(S, e, e), 6, 0));
  CHECK(shape(mr::JacobianBodyDot(S, e, e), 6, 0));
  const auto id = mr::InverseDynamicsDerivatives(e, e, e, g, F, Ml, Gl, S);
  CHECK(shape(id.first, 0, 0));
  CHECK(shape(id.second, 0, 0));
  const auto fd = mr::ForwardDynamicsDerivatives(e, e, e, g, F, Ml, Gl, S);
  CHECK(shape(std::get<0>(fd), 0, 0));
  CHECK(shape(std::get<1>(fd), 0, 0));
  CHECK(shape(std::get<2>(fd), 0, 0));
  const auto es = mr::EulerStepDerivatives(e, e, e, g, F, Ml, Gl, S, 0.1);
  CHECK(shape(es.first, 0, 0));
  CHECK(shape(es.second, 0, 0));
  const mr::Model model(arma::eye(4, 4), S, Ml, Gl);
  arma::mat a(2, 2), b, c3, A(1, 1), B(1, 1);
  model.InverseDynamicsDerivatives(e, e, e, g, F, a, b);
  CHECK(shape(a, 0, 0));
  CHECK(shape(b, 0, 0));
  model.ForwardDynamicsDerivatives(e, e, e, g, F, a, b, c3);
  CHECK(shape(c3, 0, 0));
  model.EulerStepDerivatives(e, e, e, g, F, 0.1, A, B);
  CHECK(shape(A, 0, 0));
  CHECK(shape(B, 0, 0));
}

// --- errors, with their exact messages ------------------------------------------------------

TEST_CASE("JacobianSpaceDot and JacobianBodyDot reject bad shapes",
          "[derivatives][errors]") {
  using DM = mr::dimension_mismatch;
  const arma::mat S(6, 3, arma::fill::zeros), S5(5, 3, arma::fill::zeros);
  const arma::vec v3(3, arma::fill::zeros), v2(2, arma::fill::zeros);
  CHECK(message_of<DM>([&] { mr::JacobianSpaceDot(S5, v3, v3); }) ==
        "JacobianSpaceDot: Slist has 5 rows but must have 6 (one screw axis per column), it is 5x3");
  CHECK(message_of<DM>([&] { mr::JacobianSpaceDot(S, v2, v3); }) ==
        "JacobianSpaceDot: thetalist has 2 entries but Slist has 3 columns");
  CHECK(message_of<DM>([&] { mr::JacobianSpaceDot(S, v3, v2); }) ==
        "JacobianSpaceDot: dthetalist has 2 entries but Slist has 3 columns");
  CHECK(message_of<DM>([&] { mr::JacobianSpaceDot(S, v2, v2); }) ==
        "JacobianSpaceDot: thetalist has 2 entries but Slist has 3 columns");
  CHECK(message_of<DM>([&] { mr::JacobianBodyDot(S5, v3, v3); }) ==
        "JacobianBodyDot: Blist has 5 rows but must have 6 (one screw axis per column), it is 5x3");
  CHECK(message_of<DM>([&] { mr::JacobianBodyDot(S, v2, v3); }) ==
        "JacobianBodyDot: thetalist has 2 entries but Blist has 3 columns");
  CHECK(message_of<DM>([&] { mr::JacobianBodyDot(S, v3, v2); }) ==
        "JacobianBodyDot: dthetalist has 2 entries but Blist has 3 columns");
}

TEST_CASE("The dynamics derivatives reject bad shapes with their functions' checks, in order",
          "[derivatives][errors]") {
  using DM = mr::dimension_mismatch;
  const mr_test::Robot& r = mr_test::example3();
  const arma::vec th{0.1, 0.2, 0.3}, v2{0.1, 0.2}, g2{0, -9.8}, f5(5, arma::fill::zeros);
  const arma::vec F(6, arma::fill::ones);
  const arma::mat S5(5, 3, arma::fill::zeros);
  const std::vector<arma::mat> M3(r.Mlist.begin(), r.Mlist.end() - 1);
  std::vector<arma::mat> Mbad = r.Mlist;
  Mbad[2] = arma::mat(3, 4, arma::fill::zeros);
  const std::vector<arma::mat> G2(r.Glist.begin(), r.Glist.end() - 1);
  std::vector<arma::mat> Gbad = r.Glist;
  Gbad[1] = arma::mat(6, 5, arma::fill::zeros);
  const auto& Ml = r.Mlist;
  const auto& Gl = r.Glist;
  const auto& S = r.Slist;
  const auto& g = r.g;

  SECTION("InverseDynamicsDerivatives: the words of InverseDynamics") {
    using Args = std::tuple<arma::vec, arma::vec, arma::vec, arma::vec, arma::vec,
                            std::vector<arma::mat>, std::vector<arma::mat>, arma::mat>;
    const std::vector<Args> bad = {
        {v2, th, th, g, F, Ml, Gl, S}, {th, v2, th, g, F, Ml, Gl, S},
        {th, th, v2, g, F, Ml, Gl, S}, {th, th, th, g2, F, Ml, Gl, S},
        {th, th, th, g, f5, Ml, Gl, S}, {th, th, th, g, F, M3, Gl, S},
        {th, th, th, g, F, Mbad, Gl, S}, {th, th, th, g, F, Ml, G2, S},
        {th, th, th, g, F, Ml, Gbad, S}, {th, th, th, g, F, Ml, Gl, S5},
        // Several wrong: the first check of InverseDynamics wins.
        {v2, v2, v2, g2, f5, M3, G2, S}, {th, th, th, g2, f5, M3, G2, S}};
    for (const Args& a : bad) {
      const std::string want = message_of<DM>([&] { std::apply(mr::InverseDynamics, a); });
      const std::string got =
          message_of<DM>([&] { std::apply(mr::InverseDynamicsDerivatives, a); });
      CHECK(got == "InverseDynamicsDerivatives" + want.substr(std::string("InverseDynamics").size()));
    }
    CHECK(message_of<DM>([&] { mr::InverseDynamicsDerivatives(v2, th, th, g, F, Ml, Gl, S); }) ==
          "InverseDynamicsDerivatives: thetalist has 2 entries but Slist has 3 columns");
  }
  SECTION("ForwardDynamicsDerivatives and EulerStepDerivatives: the words of ForwardDynamics") {
    using Args = std::tuple<arma::vec, arma::vec, arma::vec, arma::vec, arma::vec,
                            std::vector<arma::mat>, std::vector<arma::mat>, arma::mat>;
    const std::vector<Args> bad = {
        {v2, th, th, g, F, Ml, Gl, S}, {th, v2, th, g, F, Ml, Gl, S},
        {th, th, v2, g, F, Ml, Gl, S}, {th, th, th, g2, F, Ml, Gl, S},
        {th, th, th, g, f5, Ml, Gl, S}, {th, th, th, g, F, M3, Gl, S},
        {th, th, th, g, F, Mbad, Gl, S}, {th, th, th, g, F, Ml, G2, S},
        {th, th, th, g, F, Ml, Gbad, S}, {th, th, th, g, F, Ml, Gl, S5},
        {v2, v2, v2, g2, f5, M3, G2, S}, {th, th, th, g2, f5, M3, G2, S}};
    for (const Args& a : bad) {
      const std::string want =
          message_of<DM>([&] { std::apply(mr::ForwardDynamics, a); }).substr(std::string("ForwardDynamics").size());
      CHECK(message_of<DM>([&] { std::apply(mr::ForwardDynamicsDerivatives, a); }) ==
            "ForwardDynamicsDerivatives" + want);
      for (double dt : {0.1, -1.0}) {  // shapes before the domain of dt
        CHECK(message_of<DM>([&] {
                std::apply([&](auto&&... x) { mr::EulerStepDerivatives(x..., dt); }, a);
              }) == "EulerStepDerivatives" + want);
      }
    }
    CHECK(message_of<DM>([&] { mr::ForwardDynamicsDerivatives(th, th, v2, g, F, Ml, Gl, S); }) ==
          "ForwardDynamicsDerivatives: taulist has 2 entries but Slist has 3 columns");
  }
}

TEST_CASE("EulerStepDerivatives rejects dt <= 0 and NaN with EulerStep's words",
          "[derivatives][errors]") {
  using IV = mr::invalid_value;
  const mr_test::Robot& r = mr_test::example3();
  const arma::vec th{0.1, 0.2, 0.3}, F(6, arma::fill::ones);
  const mr::Model model(r.M, r.Slist, r.Mlist, r.Glist);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double dt : {0.0, -0.5, -1e-300, nan, -std::numeric_limits<double>::infinity()}) {
    const std::string step = message_of<IV>([&] { mr::EulerStep(th, th, th, dt); });
    const std::string tail = step.substr(std::string("EulerStep").size());
    INFO("dt = " << dt);
    CHECK(message_of<IV>([&] {
            mr::EulerStepDerivatives(th, th, th, r.g, F, r.Mlist, r.Glist, r.Slist, dt);
          }) == "EulerStepDerivatives" + tail);
    arma::mat A, B;
    CHECK(message_of<IV>([&] { model.EulerStepDerivatives(th, th, th, r.g, F, dt, A, B); }) ==
          "Model::EulerStepDerivatives" + tail);
    CHECK(A.n_elem == 0);  // nothing written
  }
  CHECK(message_of<IV>([&] {
          mr::EulerStepDerivatives(th, th, th, r.g, F, r.Mlist, r.Glist, r.Slist, 0.0);
        }) == "EulerStepDerivatives: dt must be > 0, got dt = 0");
  // dt = ∞ is > 0: accepted.
  CHECK_NOTHROW(mr::EulerStepDerivatives(th, th, th, r.g, F, r.Mlist, r.Glist, r.Slist,
                                         std::numeric_limits<double>::infinity()));
}

TEST_CASE("ForwardDynamicsDerivatives and EulerStepDerivatives: a singular mass matrix is "
          "ForwardDynamics's mr::singular_error, with its message",
          "[derivatives][errors][singular]") {
  using SE = mr::singular_error;
  const mr_test::Robot& r = mr_test::example3();
  const arma::vec th{0.1, 0.2, 0.3}, F(6, arma::fill::ones);
  std::vector<std::vector<arma::mat>> glists;
  glists.emplace_back(3, arma::mat(6, 6, arma::fill::zeros));  // all zero
  glists.push_back(r.Glist);
  glists.back()[2].zeros();  // the last link massless
  glists.push_back(r.Glist);
  for (auto& G : glists.back()) G = -G;  // negative
  // SPEC §6 rule 1: one joint about z with Glist = {diag(1, 1, Izz, 1, 1, 1)}.
  const arma::mat S1 = arma::vec{0, 0, 1, 0, 0, 0};
  const std::vector<arma::mat> M1{arma::eye(4, 4), arma::eye(4, 4)};
  for (const auto& G : glists) {
    const std::string want =
        message_of<SE>([&] { mr::ForwardDynamics(th, th, th, r.g, F, r.Mlist, G, r.Slist); })
            .substr(std::string("ForwardDynamics").size());
    INFO(want);
    CHECK(message_of<SE>([&] {
            mr::ForwardDynamicsDerivatives(th, th, th, r.g, F, r.Mlist, G, r.Slist);
          }) == "ForwardDynamicsDerivatives" + want);
    CHECK(message_of<SE>([&] {
            mr::EulerStepDerivatives(th, th, th, r.g, F, r.Mlist, G, r.Slist, 0.1);
          }) == "EulerStepDerivatives" + want);
    const mr::Model model(r.M, r.Slist, r.Mlist, G);
    arma::mat a, b, c, A, B;
    CHECK(message_of<SE>([&] { model.ForwardDynamicsDerivatives(th, th, th, r.g, F, a, b, c); }) ==
          "Model::ForwardDynamicsDerivatives" + want);
    CHECK(message_of<SE>([&] { model.EulerStepDerivatives(th, th, th, r.g, F, 0.1, A, B); }) ==
          "Model::EulerStepDerivatives" + want);
  }
  for (double izz : {0.0, 1e-14, 1.4e-14}) {
    const std::vector<arma::mat> G1{arma::diagmat(arma::vec{1, 1, izz, 1, 1, 1})};
    const arma::vec one{0.3};
    CHECK_THROWS_AS(mr::ForwardDynamicsDerivatives(one, one, one, r.g, F, M1, G1, S1), SE);
  }
  // Just above the threshold 64ε ≈ 1.42e-14 the articulated-body pass accepts the chain, and
  // so does the Cholesky of the mass matrix: M⁻¹ = 1/Izz.
  for (double izz : {1.5e-14, 1e-12, 1.0}) {
    const std::vector<arma::mat> G1{arma::diagmat(arma::vec{1, 1, izz, 1, 1, 1})};
    const arma::vec one{0.3};
    const auto fd = mr::ForwardDynamicsDerivatives(one, one, one, r.g, F, M1, G1, S1);
    CHECK(std::get<2>(fd)(0, 0) == Approx(1.0 / izz));
  }
}

TEST_CASE("Model's derivatives reject bad shapes naming Model::<method>",
          "[derivatives][errors][Model]") {
  using DM = mr::dimension_mismatch;
  const mr_test::Robot& r = mr_test::example3();
  const mr::Model model(r.M, r.Slist, r.Mlist, r.Glist);
  const arma::vec th{0.1, 0.2, 0.3}, v2{0.1, 0.2}, g2{0, -9.8}, f5(5, arma::fill::zeros);
  const arma::vec F(6, arma::fill::ones);
  arma::mat a, b, c, A, B;
  CHECK(message_of<DM>([&] { model.InverseDynamicsDerivatives(th, v2, th, r.g, F, a, b); }) ==
        "Model::InverseDynamicsDerivatives: dthetalist has 2 entries but the model has 3 joints");
  CHECK(message_of<DM>([&] { model.InverseDynamicsDerivatives(th, th, v2, r.g, F, a, b); }) ==
        "Model::InverseDynamicsDerivatives: ddthetalist has 2 entries but the model has 3 joints");
  CHECK(message_of<DM>([&] { model.InverseDynamicsDerivatives(th, th, th, g2, F, a, b); }) ==
        "Model::InverseDynamicsDerivatives: g has 2 entries but must have 3");
  CHECK(message_of<DM>([&] { model.ForwardDynamicsDerivatives(v2, th, th, r.g, F, a, b, c); }) ==
        "Model::ForwardDynamicsDerivatives: thetalist has 2 entries but the model has 3 joints");
  CHECK(message_of<DM>([&] { model.ForwardDynamicsDerivatives(th, th, v2, r.g, F, a, b, c); }) ==
        "Model::ForwardDynamicsDerivatives: taulist has 2 entries but the model has 3 joints");
  CHECK(message_of<DM>([&] { model.ForwardDynamicsDerivatives(th, th, th, r.g, f5, a, b, c); }) ==
        "Model::ForwardDynamicsDerivatives: Ftip has 5 entries but must have 6");
  // Shapes before dt.
  CHECK(message_of<DM>([&] { model.EulerStepDerivatives(th, th, v2, r.g, F, -1.0, A, B); }) ==
        "Model::EulerStepDerivatives: taulist has 2 entries but the model has 3 joints");
  CHECK(message_of<DM>([&] { model.EulerStepDerivatives(th, th, th, r.g, f5, 0.1, A, B); }) ==
        "Model::EulerStepDerivatives: Ftip has 5 entries but must have 6");
  CHECK(a.n_elem == 0);
  CHECK(A.n_elem == 0);
}

TEST_CASE("Derivatives: NaN inputs propagate without throwing", "[derivatives][edge]") {
  const mr_test::Robot& r = mr_test::example3();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const arma::vec th{0.1, nan, 0.3}, ok{0.1, 0.2, 0.3}, F(6, arma::fill::ones);
  std::pair<arma::mat, arma::mat> id;
  REQUIRE_NOTHROW(id = mr::InverseDynamicsDerivatives(th, ok, ok, r.g, F, r.Mlist, r.Glist, r.Slist));
  CHECK(id.first.has_nan());
  std::tuple<arma::mat, arma::mat, arma::mat> fd;
  REQUIRE_NOTHROW(fd = mr::ForwardDynamicsDerivatives(ok, ok, arma::vec{0.5, nan, 0.7}, r.g, F,
                                                      r.Mlist, r.Glist, r.Slist));
  CHECK(std::get<0>(fd).has_nan());
  CHECK_FALSE(std::get<2>(fd).has_nan());  // M⁻¹ does not depend on τ
  // A NaN joint value makes the mass matrix NaN: propagated, never mr::singular_error.
  REQUIRE_NOTHROW(fd = mr::ForwardDynamicsDerivatives(th, ok, ok, r.g, F, r.Mlist, r.Glist,
                                                      r.Slist));
  CHECK(std::get<0>(fd).has_nan());
  CHECK(std::get<2>(fd).has_nan());
  std::pair<arma::mat, arma::mat> es;
  REQUIRE_NOTHROW(es = mr::EulerStepDerivatives(th, ok, ok, r.g, F, r.Mlist, r.Glist, r.Slist,
                                                0.1));
  CHECK(es.second.has_nan());
  const mr::Model model(r.M, r.Slist, r.Mlist, r.Glist);
  arma::mat a, b, c;
  REQUIRE_NOTHROW(model.ForwardDynamicsDerivatives(th, ok, ok, r.g, F, a, b, c));
  CHECK(c.has_nan());
  // ∞ in a joint rate: no error either.
  const double inf = std::numeric_limits<double>::infinity();
  REQUIRE_NOTHROW(mr::ForwardDynamicsDerivatives(ok, arma::vec{0.1, inf, 0.3}, ok, r.g, F,
                                                 r.Mlist, r.Glist, r.Slist));
  REQUIRE_NOTHROW(mr::InverseDynamicsDerivatives(ok, arma::vec{0.1, inf, 0.3}, ok, r.g, F,
                                                 r.Mlist, r.Glist, r.Slist));
  CHECK(mr::JacobianSpaceDot(r.Slist, ok, arma::vec{nan, 0, 0}).has_nan());
}
