// Chapter 9 (trajectory generation): the reference's docstring examples, full-precision
// values computed by the reference, properties, errors.
//
// "Computed by the reference": the pinned modern_robotics 1.1.1 (numpy 2.4.6) run from
// `.venv/bin/python` (after `make deps-venv`) on the docstring's inputs, printing
// `repr(np.array(result).tolist())`.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "modern_robotics/modern_robotics.hpp"
#include "mr_test_helpers.hpp"

namespace {

const arma::mat kXstart{{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 1}, {0, 0, 0, 1}};
const arma::mat kXend{{0, 0, 1, 0.1}, {1, 0, 0, 0}, {0, 1, 0, 4.1}, {0, 0, 0, 1}};

bool mentions(const std::string& what, std::initializer_list<const char*> words) {
  for (const char* w : words) {
    if (what.find(w) == std::string::npos) return false;
  }
  return true;
}

template <typename E, typename F>
void require_throws(F&& f, std::initializer_list<const char*> words) {
  bool thrown = false;
  try {
    f();
  } catch (const E& e) {
    thrown = true;
    INFO("message: " << e.what());
    CHECK(mentions(e.what(), words));
  }
  REQUIRE(thrown);
}

}  // namespace

// --- docstring examples -----------------------------------------------------------------

TEST_CASE("CubicTimeScaling: docstring example", "[trajectory][CubicTimeScaling]") {
  CHECK(mr::CubicTimeScaling(2, 0.6) == Approx(0.216).margin(1e-12));
  CHECK(mr::CubicTimeScaling(2, 0) == 0.0);
  CHECK(mr::CubicTimeScaling(2, 2) == Approx(1.0).margin(1e-15));
  CHECK(mr::CubicTimeScaling(2, 1) == Approx(0.5).margin(1e-15));
}

TEST_CASE("QuinticTimeScaling: docstring example", "[trajectory][QuinticTimeScaling]") {
  CHECK(mr::QuinticTimeScaling(2, 0.6) == Approx(0.16308).margin(1e-12));
  CHECK(mr::QuinticTimeScaling(2, 0) == 0.0);
  CHECK(mr::QuinticTimeScaling(2, 2) == Approx(1.0).margin(1e-15));
  CHECK(mr::QuinticTimeScaling(2, 1) == Approx(0.5).margin(1e-15));
}

TEST_CASE("Time scalings: t outside 0..Tf is evaluated, not rejected",
          "[trajectory][CubicTimeScaling][QuinticTimeScaling]") {
  // s(2T) = 3·4 − 2·8 = −4 (cubic); 10·8 − 15·16 + 6·32 = 32 (quintic).
  CHECK(mr::CubicTimeScaling(1, 2) == Approx(-4.0).margin(1e-12));
  CHECK(mr::QuinticTimeScaling(1, 2) == Approx(32.0).margin(1e-12));
  CHECK(mr::CubicTimeScaling(1, -1) == Approx(5.0).margin(1e-12));
}

TEST_CASE("Time scalings: rest-to-rest derivatives", "[trajectory][properties]") {
  // Central differences: ṡ(0) = ṡ(T) = 0 for both; s̈(0) = s̈(T) = 0 for the quintic.
  const double Tf = 1.7, h = 1e-4;
  for (double t : {0.0, Tf}) {
    const double dc = (mr::CubicTimeScaling(Tf, t + h) - mr::CubicTimeScaling(Tf, t - h)) / (2 * h);
    const double dq =
        (mr::QuinticTimeScaling(Tf, t + h) - mr::QuinticTimeScaling(Tf, t - h)) / (2 * h);
    const double ddq = (mr::QuinticTimeScaling(Tf, t + h) - 2 * mr::QuinticTimeScaling(Tf, t) +
                        mr::QuinticTimeScaling(Tf, t - h)) /
                       (h * h);
    CHECK(std::fabs(dc) < 1e-7);
    CHECK(std::fabs(dq) < 1e-7);
    CHECK(std::fabs(ddq) < 1e-6);
  }
}

TEST_CASE("JointTrajectory: docstring example", "[trajectory][JointTrajectory]") {
  const arma::vec thetastart{1, 0, 0, 1, 1, 0.2, 0, 1};
  const arma::vec thetaend{1.2, 0.5, 0.6, 1.1, 2, 2, 0.9, 1};
  const arma::mat traj = mr::JointTrajectory(thetastart, thetaend, 4, 6, 3);
  const arma::mat expected{{1, 0, 0, 1, 1, 0.2, 0, 1},
                           {1.0208, 0.052, 0.0624, 1.0104, 1.104, 0.3872, 0.0936, 1},
                           {1.0704, 0.176, 0.2112, 1.0352, 1.352, 0.8336, 0.3168, 1},
                           {1.1296, 0.324, 0.3888, 1.0648, 1.648, 1.3664, 0.5832, 1},
                           {1.1792, 0.448, 0.5376, 1.0896, 1.896, 1.8128, 0.8064, 1},
                           {1.2, 0.5, 0.6, 1.1, 2, 2, 0.9, 1}};
  REQUIRE(traj.n_rows == 6);
  REQUIRE(traj.n_cols == 8);
  MR_REQUIRE_APPROX(traj, expected, 1e-12);
}

TEST_CASE("JointTrajectory: quintic, N = 2, endpoints", "[trajectory][JointTrajectory]") {
  const arma::vec a{0.3, -1.2, 2.0};
  const arma::vec b{-0.7, 0.4, 2.5};
  const arma::mat two = mr::JointTrajectory(a, b, 2.5, 2, 5);
  MR_REQUIRE_APPROX(two.row(0).t(), a, 0.0);
  MR_REQUIRE_APPROX(two.row(1).t(), b, 1e-15);
  const arma::mat q = mr::JointTrajectory(a, b, 2.0, 5, 5);
  // Sample 1 at t = 0.5 of Tf = 2: s = QuinticTimeScaling(2, 0.5).
  const double s = mr::QuinticTimeScaling(2.0, 0.5);
  MR_REQUIRE_APPROX(q.row(1).t(), s * b + (1 - s) * a, 1e-15);
  // Sample 2 is the midpoint.
  MR_REQUIRE_APPROX(q.row(2).t(), 0.5 * (a + b), 1e-15);
  // An empty joint vector gives N×0.
  const arma::mat e = mr::JointTrajectory(arma::vec(), arma::vec(), 1.0, 3, 3);
  CHECK(e.n_rows == 3);
  CHECK(e.n_cols == 0);
}

TEST_CASE("ScrewTrajectory: docstring example", "[trajectory][ScrewTrajectory]") {
  const std::vector<arma::mat> traj = mr::ScrewTrajectory(kXstart, kXend, 5, 4, 3);
  REQUIRE(traj.size() == 4);
  // The docstring prints three decimals.
  const std::vector<arma::mat> printed{
      kXstart,
      {{0.904, -0.25, 0.346, 0.441}, {0.346, 0.904, -0.25, 0.529}, {-0.25, 0.346, 0.904, 1.601},
       {0, 0, 0, 1}},
      {{0.346, -0.25, 0.904, -0.117}, {0.904, 0.346, -0.25, 0.473}, {-0.25, 0.904, 0.346, 3.274},
       {0, 0, 0, 1}},
      kXend};
  // Full precision, computed by the reference (see the file comment).
  const std::vector<arma::mat> full{
      kXstart,
      {{0.9041112663535109, -0.25037215420139397, 0.34626088784788306, 0.4409577602242257},
       {0.34626088784788306, 0.9041112663535109, -0.25037215420139397, 0.5287462373116416},
       {-0.25037215420139397, 0.34626088784788306, 0.9041112663535109, 1.600666372834503},
       {0, 0, 0, 1}},
      {{0.34626088784788267, -0.25037215420139375, 0.9041112663535111, -0.1171114382485472},
       {0.9041112663535111, 0.34626088784788267, -0.25037215420139375, 0.4727423794939345},
       {-0.25037215420139375, 0.9041112663535111, 0.34626088784788267, 3.273998688384242},
       {0, 0, 0, 1}},
      kXend};
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("frame " << i);
    MR_REQUIRE_APPROX(traj[i], printed[i], 1e-3);
    MR_REQUIRE_APPROX(traj[i], full[i], 1e-9);
  }
}

TEST_CASE("CartesianTrajectory: docstring example", "[trajectory][CartesianTrajectory]") {
  const std::vector<arma::mat> traj = mr::CartesianTrajectory(kXstart, kXend, 5, 4, 5);
  REQUIRE(traj.size() == 4);
  const std::vector<arma::mat> printed{
      kXstart,
      {{0.937, -0.214, 0.277, 0.811}, {0.277, 0.937, -0.214, 0}, {-0.214, 0.277, 0.937, 1.651},
       {0, 0, 0, 1}},
      {{0.277, -0.214, 0.937, 0.289}, {0.937, 0.277, -0.214, 0}, {-0.214, 0.937, 0.277, 3.449},
       {0, 0, 0, 1}},
      kXend};
  // Full precision, computed by the reference (see the file comment).
  const std::vector<arma::mat> full{
      kXstart,
      {{0.9366247432120836, -0.2140010758808124, 0.27737633266872885, 0.8111111111111111},
       {0.27737633266872885, 0.9366247432120836, -0.2140010758808124, 0.0},
       {-0.2140010758808124, 0.27737633266872885, 0.9366247432120836, 1.6506172839506172},
       {0, 0, 0, 1}},
      {{0.2773763326687292, -0.21400107588081257, 0.9366247432120833, 0.2888888888888893},
       {0.9366247432120833, 0.2773763326687292, -0.21400107588081257, 0.0},
       {-0.21400107588081257, 0.9366247432120833, 0.2773763326687292, 3.449382716049381},
       {0, 0, 0, 1}},
      kXend};
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("frame " << i);
    MR_REQUIRE_APPROX(traj[i], printed[i], 1e-3);
    MR_REQUIRE_APPROX(traj[i], full[i], 1e-9);
  }
}

TEST_CASE("Screw and Cartesian trajectories: properties", "[trajectory][properties]") {
  const int method = GENERATE(3, 5);
  // A rotation of 2.5 rad about a skew axis plus a translation.
  const arma::vec w = arma::normalise(arma::vec{1, -2, 0.5});
  arma::mat se3(4, 4, arma::fill::zeros);
  se3.submat(0, 0, 2, 2) = mr::VecToso3(2.5 * w);
  se3.submat(0, 3, 2, 3) = arma::vec{0.3, -0.1, 0.8};
  const arma::mat Xs = kXstart;
  const arma::mat Xe = Xs * mr::MatrixExp6(se3);
  const auto screw = mr::ScrewTrajectory(Xs, Xe, 2.0, 7, method);
  const auto cart = mr::CartesianTrajectory(Xs, Xe, 2.0, 7, method);
  REQUIRE(screw.size() == 7);
  REQUIRE(cart.size() == 7);
  MR_REQUIRE_APPROX(screw.front(), Xs, 1e-12);
  MR_REQUIRE_APPROX(screw.back(), Xe, 1e-12);
  MR_REQUIRE_APPROX(cart.front(), Xs, 1e-12);
  MR_REQUIRE_APPROX(cart.back(), Xe, 1e-12);
  const arma::vec ps = Xs.submat(0, 3, 2, 3), pe = Xe.submat(0, 3, 2, 3);
  for (int i = 0; i < 7; ++i) {
    const double s = method == 3 ? mr::CubicTimeScaling(2.0, i * 2.0 / 6)
                                 : mr::QuinticTimeScaling(2.0, i * 2.0 / 6);
    INFO("sample " << i << ", s = " << s);
    // Every sample is in SE(3).
    CHECK(mr::TestIfSE3(screw[i]));
    CHECK(mr::TestIfSE3(cart[i]));
    // Screw: X_s exp([S]θ s) — the body-frame screw scales with s.
    MR_REQUIRE_APPROX(mr::MatrixLog6(mr::TransInv(Xs) * screw[i]), se3 * s, 1e-9);
    // Cartesian: the origin moves on the straight line, the rotation about a fixed axis.
    MR_REQUIRE_APPROX(cart[i].submat(0, 3, 2, 3), s * pe + (1 - s) * ps, 1e-12);
    MR_REQUIRE_APPROX(mr::MatrixLog3(Xs.submat(0, 0, 2, 2).t() * cart[i].submat(0, 0, 2, 2)),
                      mr::VecToso3(2.5 * w) * s, 1e-9);
    // Cartesian and screw share the rotation.
    MR_REQUIRE_APPROX(cart[i].submat(0, 0, 2, 2), screw[i].submat(0, 0, 2, 2), 1e-9);
  }
}

TEST_CASE("ScrewTrajectory: a half turn (θ = π) and no motion", "[trajectory][edge]") {
  arma::mat Xe(4, 4, arma::fill::eye);
  Xe(1, 1) = -1;
  Xe(2, 2) = -1;  // rotation by π about x
  Xe(0, 3) = 1.0;
  const auto traj = mr::ScrewTrajectory(arma::eye(4, 4), Xe, 1.0, 3, 3);
  MR_REQUIRE_APPROX(traj.back(), Xe, 1e-12);
  CHECK_FALSE(traj[1].has_nan());
  CHECK(mr::TestIfSE3(traj[1]));
  const auto same = mr::ScrewTrajectory(kXend, kXend, 1.0, 4, 5);
  for (const auto& X : same) MR_REQUIRE_APPROX(X, kXend, 1e-12);
  const auto cs = mr::CartesianTrajectory(kXend, kXend, 1.0, 4, 5);
  for (const auto& X : cs) MR_REQUIRE_APPROX(X, kXend, 1e-12);
}

TEST_CASE("ScrewTrajectory and CartesianTrajectory: a small motion agrees with the reference",
          "[trajectory][edge]") {
  // Xend = MatrixExp6 of the twist (0.004, -0.006, 0.005, 0.1, 0.2, -0.3), rotation angle
  // 8.8e-3 rad: the exponential's coefficients come from their Taylor series. Xend and the
  // samples were computed by the reference (see the file comment).
  const arma::mat Xe{{0.9999695001957078, -0.0050119357565805815, -0.005989923064462943,
                      0.10039718077751772},
                     {0.0049879359105801675, 0.9999795001315414, -0.004014948570614558,
                      0.20084972788020802},
                     {0.006009922936129956, 0.003984948763114041, 0.9999740001668329,
                      -0.29929807116576457},
                     {0, 0, 0, 1}};
  const auto screw = mr::ScrewTrajectory(arma::eye(4, 4), Xe, 1, 3, 5);
  const auto cart = mr::CartesianTrajectory(arma::eye(4, 4), Xe, 1, 3, 3);
  const arma::mat screw_mid{{0.9999923750122317, -0.002502991974361894, -0.002997490379019675,
                             0.05009964775658929},
                            {0.002496991983986879, 0.9999948750082214, -0.0020037435773238937,
                             0.10021246632581422},
                            {0.0030024903709988536, 0.001996243589355125, 0.9999935000104271,
                             -0.1498247586142944},
                            {0, 0, 0, 1}};
  const arma::mat cart_mid{{0.9999923750122317, -0.002502991974361894, -0.002997490379019675,
                            0.05019859038875886},
                           {0.002496991983986879, 0.9999948750082214, -0.0020037435773238937,
                            0.10042486394010401},
                           {0.0030024903709988536, 0.001996243589355125, 0.9999935000104271,
                            -0.14964903558288228},
                           {0, 0, 0, 1}};
  REQUIRE(screw.size() == 3);
  REQUIRE(cart.size() == 3);
  MR_REQUIRE_APPROX(screw[1], screw_mid, 1e-13);
  MR_REQUIRE_APPROX(cart[1], cart_mid, 1e-13);
  MR_REQUIRE_APPROX(screw[2], Xe, 1e-13);
  MR_REQUIRE_APPROX(cart[2], Xe, 1e-13);
}

// --- errors -----------------------------------------------------------------------------

TEST_CASE("Chapter 9 functions reject bad shapes and values", "[trajectory][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using DM = mr::dimension_mismatch;
  using IV = mr::invalid_value;
  const arma::vec a{1, 2, 3}, b{4, 5, 6}, b2{4, 5};
  SECTION("time scalings: Tf > 0") {
    for (double Tf : {0.0, -1.0, nan}) {
      require_throws<IV>([&] { mr::CubicTimeScaling(Tf, 0.5); }, {"CubicTimeScaling", "Tf"});
      require_throws<IV>([&] { mr::QuinticTimeScaling(Tf, 0.5); },
                         {"QuinticTimeScaling", "Tf"});
    }
    CHECK_THROWS_AS(mr::CubicTimeScaling(0.0, 0.5), std::invalid_argument);
  }
  SECTION("JointTrajectory") {
    require_throws<DM>([&] { mr::JointTrajectory(a, b2, 1.0, 5, 3); },
                       {"JointTrajectory", "thetaend", "2", "3"});
    for (double Tf : {0.0, -2.0, nan}) {
      require_throws<IV>([&] { mr::JointTrajectory(a, b, Tf, 5, 3); }, {"JointTrajectory", "Tf"});
    }
    for (int N : {1, 0, -4}) {
      require_throws<IV>([&] { mr::JointTrajectory(a, b, 1.0, N, 3); }, {"JointTrajectory", "N"});
    }
    for (int method : {0, 1, 4, 7}) {
      require_throws<IV>([&] { mr::JointTrajectory(a, b, 1.0, 5, method); },
                         {"JointTrajectory", "method"});
    }
    // Shapes are checked first.
    CHECK_THROWS_AS(mr::JointTrajectory(a, b2, -1.0, 1, 4), DM);
  }
  SECTION("ScrewTrajectory and CartesianTrajectory") {
    const arma::mat X3(3, 3, arma::fill::eye), X45(4, 5, arma::fill::zeros);
    for (int which = 0; which < 2; ++which) {
      const char* fn = which == 0 ? "ScrewTrajectory" : "CartesianTrajectory";
      auto call = [which](const arma::mat& A, const arma::mat& B, double Tf, int N, int m) {
        return which == 0 ? mr::ScrewTrajectory(A, B, Tf, N, m)
                          : mr::CartesianTrajectory(A, B, Tf, N, m);
      };
      INFO(fn);
      require_throws<DM>([&] { call(X3, kXend, 1.0, 4, 3); }, {fn, "Xstart", "3x3"});
      require_throws<DM>([&] { call(kXstart, X45, 1.0, 4, 3); }, {fn, "Xend", "4x5"});
      require_throws<IV>([&] { call(kXstart, kXend, 0.0, 4, 3); }, {fn, "Tf"});
      require_throws<IV>([&] { call(kXstart, kXend, nan, 4, 3); }, {fn, "Tf"});
      require_throws<IV>([&] { call(kXstart, kXend, 1.0, 1, 3); }, {fn, "N"});
      require_throws<IV>([&] { call(kXstart, kXend, 1.0, 0, 3); }, {fn, "N"});
      require_throws<IV>([&] { call(kXstart, kXend, 1.0, 4, 2); }, {fn, "method"});
      CHECK_THROWS_AS(call(X3, kXend, -1.0, 0, 2), DM);
    }
  }
}

TEST_CASE("ScrewTrajectory: to a rotation by a subnormal angle plus a translation",
          "[trajectory][ScrewTrajectory][edge]") {
  // SPEC §6 rule 4: the log's ω is 1e-310 next to v = (1, 2, 3), so v/‖ω‖ overflows; every
  // sample is finite, the reference's [I, s·p] (computed by the reference, see the file
  // comment).
  const arma::mat Xe{{1, -1e-310, 0, 1}, {1e-310, 1, 0, 2}, {0, 0, 1, 3}, {0, 0, 0, 1}};
  const auto traj = mr::ScrewTrajectory(arma::eye(4, 4), Xe, 2.0, 3, 3);
  REQUIRE(traj.size() == 3);
  const double s[3] = {0.0, 0.5, 1.0};
  for (int i = 0; i < 3; ++i) {
    arma::mat want(4, 4, arma::fill::eye);
    want(0, 3) = s[i];
    want(1, 3) = 2.0 * s[i];
    want(2, 3) = 3.0 * s[i];
    MR_REQUIRE_APPROX(traj[i], want, 1e-12);
  }
}
