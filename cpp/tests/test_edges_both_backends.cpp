// Inputs at the edges (docs/SPEC.md §6) and a shared const mr::Model used by threads.
// Only the public mr:: API is used, so this file is compiled twice: into mr_cpp_tests
// (the Armadillo library) and into mr_cpp_layer_tests (the same API over the C ABI of
// the Rust crate). Every expected value below is worked out by hand from the formula
// the comment names, not taken from either backend's output.
#include <catch2/catch.hpp>

#include <atomic>
#include <climits>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "modern_robotics/modern_robotics.hpp"
#include "mr_test_helpers.hpp"
#include "test_dynamics_robots.hpp"

namespace {

const double kPi = 3.14159265358979323846;
const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One revolute joint about z at the origin; link inertia diag(1, 1, Izz, 1, 1, 1).
struct OneJoint {
  arma::mat S = arma::mat({0.0, 0.0, 1.0, 0.0, 0.0, 0.0}).t();
  std::vector<arma::mat> Mlist{arma::eye(4, 4), arma::eye(4, 4)};
  std::vector<arma::mat> Glist;
  arma::vec g{0, 0, -9.8};
  arma::vec Ftip = arma::zeros(6);
  explicit OneJoint(double izz) {
    arma::vec d{1, 1, izz, 1, 1, 1};
    Glist.push_back(arma::diagmat(d));
  }
};

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

arma::mat rz(double a) {
  return {{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}};
}

bool all_nan(const arma::mat& m) {
  for (arma::uword i = 0; i < m.n_elem; ++i)
    if (!std::isnan(m[i])) return false;
  return true;
}

}  // namespace

// --- rule 1: one singularity test for every ForwardDynamics path ------------------------

TEST_CASE("edges: a near-singular inertia is singular in every ForwardDynamics path",
          "[edges][ForwardDynamics]") {
  // D = Izz, max|Iᴬ| = 1, ‖A‖₁ = 1: singular for Izz ≤ 64ε ≈ 1.42e-14.
  for (double izz : {0.0, 5e-324, 1e-300, 1e-100, 1e-20, 1e-14, 1.4e-14}) {
    INFO("Izz = " << izz);
    const OneJoint r(izz);
    const arma::vec th{0.3}, dth{0.2}, tau{1.0};
    CHECK_THROWS_AS(mr::ForwardDynamics(th, dth, tau, r.g, r.Ftip, r.Mlist, r.Glist, r.S),
                    mr::singular_error);
    const arma::mat taumat(3, 1, arma::fill::ones);
    const arma::mat Ftipmat(3, 6, arma::fill::zeros);
    CHECK_THROWS_AS(mr::ForwardDynamicsTrajectory(th, dth, taumat, r.g, Ftipmat, r.Mlist,
                                                  r.Glist, r.S, 0.01, 2),
                    mr::singular_error);
    const arma::mat thd(3, 1, arma::fill::zeros);
    CHECK_THROWS_AS(mr::SimulateControl(th, dth, r.g, Ftipmat, r.Mlist, r.Glist, r.S, thd, thd,
                                        thd, r.g, r.Mlist, r.Glist, 1.0, 0.1, 0.5, 0.01, 2),
                    mr::singular_error);
    const mr::Model model(arma::eye(4, 4), r.S, r.Mlist, r.Glist);
    arma::vec dd;
    CHECK_THROWS_AS(model.ForwardDynamics(th, dth, tau, r.g, r.Ftip, dd), mr::singular_error);
  }
}

TEST_CASE("edges: just above the singularity threshold the answer is tau / Izz",
          "[edges][ForwardDynamics]") {
  // About z with the centre of mass on the axis, gravity along z and θ̇ = 0: θ̈ = τ/Izz.
  for (double izz : {1.5e-14, 1e-9, 0.25}) {
    const OneJoint r(izz);
    const arma::vec dd = mr::ForwardDynamics(arma::vec{0.3}, arma::vec{0.0}, arma::vec{2.0},
                                             r.g, r.Ftip, r.Mlist, r.Glist, r.S);
    REQUIRE(dd.n_elem == 1);
    CHECK(dd[0] == Approx(2.0 / izz).epsilon(1e-12));
  }
}

TEST_CASE("edges: the singular message prints the value %g-style", "[edges][messages]") {
  const OneJoint r(0.0);
  const mr::Model model(arma::eye(4, 4), r.S, r.Mlist, r.Glist);
  arma::vec dd;
  const std::string what = message_of([&] {
    model.ForwardDynamics(arma::vec{0.0}, arma::vec{0.0}, arma::vec{1.0}, r.g, r.Ftip, dd);
  });
  INFO(what);
  CHECK(!what.empty());
  CHECK(what.find("0.000000") == std::string::npos);
}

// --- rule 2: the symmetric part of each spatial inertia ----------------------------------

TEST_CASE("edges: a non-symmetric Glist is read as its symmetric part", "[edges][Glist]") {
  const mr_test::Robot& r = mr_test::example3();
  // G + K with K antisymmetric has symmetric part G, so the reference's own numbers for
  // the docstring example (test_dynamics.cpp) are the expected values.
  std::vector<arma::mat> skewed = r.Glist;
  for (auto& G : skewed) {
    arma::mat K(6, 6, arma::fill::zeros);
    K(0, 4) = 0.3;
    K(4, 0) = -0.3;
    K(2, 5) = -0.7;
    K(5, 2) = 0.7;
    K(1, 3) = 0.05;
    K(3, 1) = -0.05;
    G += K;
  }
  const arma::vec th{0.1, 0.1, 0.1}, dth{0.1, 0.2, 0.3}, ddth{2, 1.5, 1};
  const arma::vec Ftip{1, 1, 1, 1, 1, 1};
  const arma::mat M = mr::MassMatrix(th, r.Mlist, skewed, r.Slist);
  const arma::mat expected{{2.25433380e+01, -3.07146754e-01, -7.18426391e-03},
                           {-3.07146754e-01, 1.96850717e+00, 4.32157368e-01},
                           {-7.18426391e-03, 4.32157368e-01, 1.91630858e-01}};
  MR_REQUIRE_APPROX(M, expected, 1e-6);
  const arma::vec tau = mr::InverseDynamics(th, dth, ddth, r.g, Ftip, r.Mlist, skewed, r.Slist);
  MR_REQUIRE_APPROX(tau, arma::vec({74.69616155, -33.06766016, -3.23057314}), 1e-6);
  // Forward dynamics inverts inverse dynamics.
  const arma::vec back =
      mr::ForwardDynamics(th, dth, tau, r.g, Ftip, r.Mlist, skewed, r.Slist);
  MR_REQUIRE_APPROX(back, ddth, 1e-9);
  // The Model agrees.
  const mr::Model model(arma::eye(4, 4), r.Slist, r.Mlist, skewed);
  arma::mat Mm;
  model.MassMatrix(th, Mm);
  MR_REQUIRE_APPROX(Mm, expected, 1e-6);
  arma::vec back_m;
  model.ForwardDynamics(th, dth, tau, r.g, Ftip, back_m);
  MR_REQUIRE_APPROX(back_m, ddth, 1e-9);
}

// --- rule 4: Rodrigues on the unit axis ----------------------------------------------------

TEST_CASE("edges: MatrixExp3 of a huge finite angle is a finite rotation", "[edges][Ch3]") {
  const arma::mat R = mr::MatrixExp3(mr::VecToso3(arma::vec{1e160, 0, 0}));
  const double c = std::cos(1e160), s = std::sin(1e160);
  MR_REQUIRE_APPROX(R, arma::mat({{1, 0, 0}, {0, c, -s}, {0, s, c}}), 1e-12);
  const arma::mat T = mr::MatrixExp6(mr::VecTose3(arma::vec{0, 0, 1e160, 0, 0, 0}));
  MR_REQUIRE_APPROX(T.submat(0, 0, 2, 2), arma::mat({{c, -s, 0}, {s, c, 0}, {0, 0, 1}}), 1e-12);
}

// --- rule 5: MatrixLog3 at θ = π divides the column by its own norm -----------------------

TEST_CASE("edges: MatrixLog3 at pi and on matrices that are not rotations", "[edges][Ch3]") {
  // 0₃, diag(−1, −1, 0.5) and 2·Rz(π): sin θ = 0, cos θ < 0, column 3 of R + I is
  // (0, 0, 1 + r₃₃) and its own norm makes it (0, 0, 1): ω̂θ = (0, 0, π).
  const arma::mat expected = mr::VecToso3(arma::vec{0, 0, kPi});
  MR_REQUIRE_APPROX(mr::MatrixLog3(arma::zeros(3, 3)), expected, 1e-12);
  MR_REQUIRE_APPROX(mr::MatrixLog3(arma::diagmat(arma::vec{-1, -1, 0.5})), expected, 1e-12);
  MR_REQUIRE_APPROX(mr::MatrixLog3(arma::diagmat(arma::vec{-2, -2, 2})), expected, 1e-12);
  // Rx(π) (column 3 is near zero, column 2 too, column 1 of R + I is (2, 0, 0)).
  MR_REQUIRE_APPROX(mr::MatrixLog3(arma::diagmat(arma::vec{1, -1, -1})),
                    mr::VecToso3(arma::vec{kPi, 0, 0}), 1e-12);
}

// --- rule 6: non-finite input propagates -------------------------------------------------

TEST_CASE("edges: MatrixLog3 and MatrixLog6 of non-finite input are NaN", "[edges][Ch3]") {
  for (double bad : {kInf, -kInf, kNaN}) {
    INFO("R00 = " << bad);
    arma::mat R = rz(kPi / 2);
    R(0, 0) = bad;
    CHECK(all_nan(mr::so3ToVec(mr::MatrixLog3(R))));
    arma::mat T = arma::eye(4, 4);
    T.submat(0, 0, 2, 2) = R;
    const arma::mat L = mr::MatrixLog6(T);
    CHECK(all_nan(mr::se3ToVec(L)));
    CHECK(arma::all(L.row(3) == 0.0));
  }
  arma::mat R = rz(kPi / 2);
  R(0, 1) = kNaN;
  const arma::mat L = mr::MatrixLog3(R);
  for (arma::uword i = 0; i < 3; ++i)
    for (arma::uword j = 0; j < 3; ++j)
      if (i != j) CHECK(std::isnan(L(i, j)));  // every off-diagonal entry
  arma::mat T = arma::eye(4, 4);
  T(1, 3) = kInf;
  CHECK(all_nan(mr::se3ToVec(mr::MatrixLog6(T))));
}

// --- rule 7: bounded work ----------------------------------------------------------------

TEST_CASE("edges: JointTrajectory with no joints has nothing to compute", "[edges][Ch9]") {
  const arma::mat traj = mr::JointTrajectory(arma::vec(), arma::vec(), 1.0, INT_MAX, 3);
  CHECK(traj.n_rows == static_cast<arma::uword>(INT_MAX));
  CHECK(traj.n_cols == 0);
}

TEST_CASE("edges: an output too large to allocate is invalid_value", "[edges][Ch9]") {
  const arma::vec a(6, arma::fill::zeros), b(6, arma::fill::ones);
  CHECK_THROWS_AS(mr::JointTrajectory(a, b, 1.0, INT_MAX, 3), mr::invalid_value);
  const arma::mat X = arma::eye(4, 4);
  CHECK_THROWS_AS(mr::ScrewTrajectory(X, X, 1.0, INT_MAX, 3), mr::invalid_value);
  CHECK_THROWS_AS(mr::CartesianTrajectory(X, X, 1.0, INT_MAX, 5), mr::invalid_value);
}

TEST_CASE("edges: intRes above 1000000 is invalid_value", "[edges][Ch8][Ch11]") {
  const OneJoint r(1.0);
  const arma::vec th{0.0}, dth{0.0};
  const arma::mat taumat(2, 1, arma::fill::zeros);
  const arma::mat Ftipmat(2, 6, arma::fill::zeros);
  CHECK_THROWS_AS(mr::ForwardDynamicsTrajectory(th, dth, taumat, r.g, Ftipmat, r.Mlist, r.Glist,
                                                r.S, 0.01, 1000001),
                  mr::invalid_value);
  CHECK_THROWS_AS(mr::ForwardDynamicsTrajectory(th, dth, taumat, r.g, Ftipmat, r.Mlist, r.Glist,
                                                r.S, 0.01, INT_MAX),
                  mr::invalid_value);
  const arma::mat thd(2, 1, arma::fill::zeros);
  CHECK_THROWS_AS(mr::SimulateControl(th, dth, r.g, Ftipmat, r.Mlist, r.Glist, r.S, thd, thd,
                                      thd, r.g, r.Mlist, r.Glist, 1.0, 0.1, 0.5, 0.01, INT_MAX),
                  mr::invalid_value);
  // One row: no step is taken, so the bound itself is accepted at no cost.
  const arma::mat tau1(1, 1, arma::fill::zeros);
  const arma::mat F1(1, 6, arma::fill::zeros);
  CHECK_NOTHROW(mr::ForwardDynamicsTrajectory(th, dth, tau1, r.g, F1, r.Mlist, r.Glist, r.S,
                                              0.01, 1000000));
}

// --- rule 8: messages report the value passed, %g-style ----------------------------------

TEST_CASE("edges: messages report the value the caller passed", "[edges][messages]") {
  const OneJoint r(1.0);
  const arma::vec th{0.0};
  const arma::mat taumat(2, 1, arma::fill::zeros);
  const arma::mat Ftipmat(2, 6, arma::fill::zeros);
  std::string what = message_of([&] {
    mr::ForwardDynamicsTrajectory(th, th, taumat, r.g, Ftipmat, r.Mlist, r.Glist, r.S, 0.01, -5);
  });
  INFO(what);
  CHECK(what.find("-5") != std::string::npos);
  const arma::mat thd(2, 1, arma::fill::zeros);
  what = message_of([&] {
    mr::SimulateControl(th, th, r.g, Ftipmat, r.Mlist, r.Glist, r.S, thd, thd, thd, r.g,
                        r.Mlist, r.Glist, 1.0, 0.1, 0.5, 0.01, -5);
  });
  INFO(what);
  CHECK(what.find("-5") != std::string::npos);
  what = message_of([&] { mr::JointTrajectory(th, th, 1.0, -1, 3); });
  INFO(what);
  CHECK(what.find("-1") != std::string::npos);
  what = message_of([&] { mr::ScrewTrajectory(arma::eye(4, 4), arma::eye(4, 4), 1.0, 5, -3); });
  INFO(what);
  CHECK(what.find("-3") != std::string::npos);
  what = message_of([&] {
    mr::IKinBody(r.S, arma::eye(4, 4), arma::eye(4, 4), th, -1e-300, 0.1);
  });
  INFO(what);
  CHECK(what.find("-1e-300") != std::string::npos);
}

// --- one wording: the crate's (rust/src/checks.rs), in both backends ------------------------

TEST_CASE("edges: shape and domain messages are worded as the crate words them",
          "[edges][messages]") {
  const OneJoint r(1.0);
  const arma::vec th{0.0}, th2(2, arma::fill::zeros);
  const arma::mat S5(5, 1, arma::fill::zeros);
  const arma::mat M = arma::eye(4, 4);
  CHECK(message_of([&] { mr::FKinSpace(M, r.S, th2); }) ==
        "FKinSpace: thetalist has 2 entries but Slist has 1 columns");
  CHECK(message_of([&] { mr::JacobianBody(S5, th); }) ==
        "JacobianBody: Blist has 5 rows but must have 6 (one screw axis per column), it is 5x1");
  CHECK(message_of([&] { mr::IKinBody(r.S, M, M, th, -1.0, 0.1); }) ==
        "IKinBody: eomg must be >= 0, got eomg = -1");
  CHECK(message_of([&] { mr::EulerStep(th, th, th, 0.0); }) ==
        "EulerStep: dt must be > 0, got dt = 0");
  CHECK(message_of([&] { mr::CubicTimeScaling(-2.5, 0.5); }) ==
        "CubicTimeScaling: Tf must be > 0, got Tf = -2.5");
  const std::vector<arma::mat> M3{M, M, M};
  CHECK(message_of([&] { mr::MassMatrix(th, M3, r.Glist, r.S); }) ==
        "MassMatrix: Mlist has 3 frames but Slist has 1 columns (expected 2 frames)");
  const std::vector<arma::mat> G0;
  CHECK(message_of([&] { mr::MassMatrix(th, r.Mlist, G0, r.S); }) ==
        "MassMatrix: Glist has 0 inertia matrices but Slist has 1 columns (expected 1)");
  const arma::mat T2(3, 2, arma::fill::zeros), T1(3, 1, arma::fill::zeros);
  const arma::mat F4(4, 6, arma::fill::zeros), F3(3, 6, arma::fill::zeros);
  CHECK(message_of([&] {
          mr::InverseDynamicsTrajectory(T2, T2, T2, r.g, F3, r.Mlist, r.Glist, r.S);
        }) ==
        "InverseDynamicsTrajectory: thetamat is 3×2 but Slist has 1 columns (expected N×1)");
  CHECK(message_of([&] {
          mr::InverseDynamicsTrajectory(T1, T1, T1, r.g, F4, r.Mlist, r.Glist, r.S);
        }) ==
        "InverseDynamicsTrajectory: Ftipmat is 4×6 but thetamat is 3×1 (expected 3×6)");
}

// --- a shared const Model used by several threads ------------------------------------------

TEST_CASE("edges: threads sharing one const Model get the single-thread answers",
          "[edges][Model][threads]") {
  const mr_test::Robot& r = mr_test::ur5();
  const mr::Model model(r.M, r.Slist, r.Mlist, r.Glist);
  const arma::uword n = r.n();
  const int kStates = 64;
  std::vector<arma::vec> th(kStates), dth(kStates), ddth(kStates);
  std::vector<arma::mat> T0(kStates);
  std::vector<arma::vec> tau0(kStates);
  const arma::vec Ftip = arma::zeros(6);
  for (int k = 0; k < kStates; ++k) {
    th[k] = arma::linspace(-1.0, 1.0, n) * (0.05 * k);
    dth[k] = arma::linspace(0.5, -0.5, n) * (0.03 * k);
    ddth[k] = arma::linspace(-0.2, 0.4, n) * (0.02 * k);
    model.FKinSpace(th[k], T0[k]);
    model.InverseDynamics(th[k], dth[k], ddth[k], r.g, Ftip, tau0[k]);
    // The single-thread answers are those of the reference-shaped functions.
    REQUIRE(arma::approx_equal(T0[k], mr::FKinSpace(r.M, r.Slist, th[k]), "absdiff", 1e-12));
  }
  std::atomic<int> wrong{0};
  auto work = [&](int offset) {
    arma::mat T;
    arma::vec tau;
    for (int it = 0; it < 3000; ++it) {
      const int k = (it * 7 + offset) % kStates;
      model.FKinSpace(th[k], T);
      if (!arma::approx_equal(T, T0[k], "absdiff", 0.0)) ++wrong;
      model.InverseDynamics(th[k], dth[k], ddth[k], r.g, Ftip, tau);
      if (!arma::approx_equal(tau, tau0[k], "absdiff", 0.0)) ++wrong;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t) pool.emplace_back(work, 13 * t);
  for (auto& t : pool) t.join();
  CHECK(wrong.load() == 0);
}

// --- Model's kinematics are the free functions' ---------------------------------------------

// mr::Model computes FK and the space Jacobian in its own form of the chain (each joint's
// motion about the z axis of a frame on its axis): on chains of every kind of joint — unit
// and non-unit revolute axes, a pitched screw, prismatic joints of any speed, a screw whose
// axis point overflows (v/‖ω‖ ~ 1e307), a joint that does not move — and at angles small,
// ordinary, beyond a turn and huge, the Model answers as FKinSpace and JacobianSpace do, to
// rounding (1e-12 relative to the entries' size).
TEST_CASE("edges: Model's FKinSpace and JacobianSpace equal the reference-shaped functions",
          "[edges][Model]") {
  const mr_test::Robot& ur5 = mr_test::ur5();
  // A chain of mixed joints (columns: ω; v). The Mlist and Glist only make it a Model.
  const arma::mat mixed = arma::mat({
                                        {0, 0, 1, 0, 0, 0},          // revolute at the origin
                                        {0, 2.5, 0, -0.3, 0, 1.2},   // ‖ω‖ = 2.5, off the origin
                                        {0, 0, 0, 0.6, 0, 0.8},      // prismatic, unit speed
                                        {1, 0, 0, 0.25, 0.4, -0.1},  // pitch 0.25
                                        {0, 0, 0, 3, 4, 0},          // prismatic, speed 5
                                        {0.6, 0, 0.8, 0, 0, 0},      // revolute, tilted
                                        {0, 0, 0, 0, 0, 0},          // a joint that does not move
                                        {1e-300, 0, 0, 0, 1e7, 0},   // v/‖ω‖ = 1e307: near-prismatic
                                    })
                              .t();
  arma::mat Mmixed = arma::eye(4, 4);
  Mmixed.submat(0, 0, 2, 2) = rz(0.4);
  Mmixed(0, 3) = 0.3;
  Mmixed(1, 3) = -0.2;
  Mmixed(2, 3) = 1.1;
  struct Case {
    const char* name;
    arma::mat M, S;
  };
  const std::vector<Case> cases = {{"UR5", ur5.M, ur5.Slist}, {"mixed", Mmixed, mixed}};
  for (const Case& c : cases) {
    const arma::uword n = c.S.n_cols;
    std::vector<arma::mat> Ml(n + 1, arma::eye(4, 4)), Gl(n, arma::eye(6, 6));
    const mr::Model model(c.M, c.S, Ml, Gl);
    for (double scale : {0.0, 1e-9, 0.7, 2.9, 7.5, 1e6}) {
      const arma::vec th = arma::linspace(-1.0, 1.0, n) * scale + 0.01 * scale;
      INFO(c.name << " at θ = " << th.t());
      arma::mat T, J;
      model.FKinSpace(th, T);
      model.JacobianSpace(th, J);
      const arma::mat Tf = mr::FKinSpace(c.M, c.S, th), Jf = mr::JacobianSpace(c.S, th);
      CHECK(arma::abs(T - Tf).max() <= 1e-12 * std::max(1.0, arma::abs(Tf).max()));
      CHECK(arma::abs(J - Jf).max() <= 1e-12 * std::max(1.0, arma::abs(Jf).max()));
    }
  }
}
