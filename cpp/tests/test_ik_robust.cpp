// The robust IK solver (mr::IkSolver) on a chain whose middle joint is the screw
// (0, 0, 1e-310, 1, 0, 0): ‖ω‖ is subnormal, so v/‖ω‖ overflows and the joint is, far below
// any tolerance, a slide along x. The solver's FK goes through the library's one exponential,
// which handles such screws (docs/SPEC.md §6 rule 4); the target comes from FKinSpace, which
// the fixtures pin to the reference for them. The IK property fixtures cover the rest.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "modern_robotics/ik_robust.hpp"
#include "modern_robotics/modern_robotics.hpp"

TEST_CASE("IkSolver: a screw whose v/|omega| overflows is solved like a prismatic joint",
          "[ik][edge]") {
  const double pi = 3.14159265358979323846;
  const arma::mat M{{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 0.5}, {0, 0, 0, 1}};
  const arma::mat S{{0, 0, 0}, {0, 0, 0}, {1, 1e-310, 1}, {0, 1, 0}, {0, 0, -1}, {0, 0, 0}};
  const arma::vec lower{-pi, -1, -pi}, upper{pi, 1, pi};
  const arma::vec q{0.4, 0.25, -0.3};
  const arma::mat T = mr::FKinSpace(M, S, q);
  REQUIRE(T.is_finite());
  mr::IkOptions opt;
  opt.max_time_s = std::nullopt;
  opt.max_iterations = 20000;
  mr::IkSolver solver(mr::IkForm::Space, M, S, lower, upper, opt);
  const auto [theta, report] = solver.solve(T, arma::vec(3, arma::fill::zeros));
  INFO("theta = " << theta.t());
  REQUIRE(report.success);
  const arma::mat back = mr::FKinSpace(M, S, theta);
  CHECK(arma::abs(back - T).max() < 1e-5);
}

namespace {

// A planar 3R arm: an easy target for the budget tests.
struct Planar3R {
  arma::mat M{{1, 0, 0, 3}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  arma::mat S{{0, 0, 0}, {0, 0, 0}, {1, 1, 1}, {0, 0, 0}, {0, -1, -2}, {0, 0, 0}};
  arma::vec lower{-3, -3, -3}, upper{3, 3, 3};
};

std::string what_of(const mr::IkOptions& o) {
  const Planar3R c;
  try {
    mr::IkSolver s(mr::IkForm::Space, c.M, c.S, c.lower, c.upper, o);
  } catch (const mr::invalid_value& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("IkSolver: a time budget is nullopt or more than 0 and at most 86400 seconds", "[ik][options]") {
  const double inf = std::numeric_limits<double>::infinity();
  for (double t : {0.0, -0.0, std::nan(""), inf, -inf, -1.0, -1e-300, 86400.000001, 9.3e9,
                   1e10, 1e19, 1e300}) {
    mr::IkOptions o;
    o.max_time_s = t;
    o.max_iterations = 100;
    const std::string what = what_of(o);
    INFO("max_time_s = " << t << ": " << what);
    CHECK(what.rfind("IkSolver: max_time_s = ", 0) == 0);
    CHECK(what.find("must be a number of seconds in (0, 86400] (use std::nullopt for no limit)") !=
          std::string::npos);
  }
  mr::IkOptions zero_cap;
  zero_cap.max_iterations = 0;
  CHECK(what_of(zero_cap) == "IkSolver: max_iterations = 0 (leave it empty for no cap)");
  mr::IkOptions none;
  none.max_time_s = std::nullopt;
  CHECK(what_of(none) ==
        "IkSolver: neither a time budget nor an iteration cap: the search would not end");
  // A shape error comes before a bad option.
  {
    const Planar3R c;
    mr::IkOptions o;
    o.max_time_s = -1.0;
    CHECK_THROWS_AS(mr::IkSolver(mr::IkForm::Space, c.M, c.S, arma::vec{0, 0}, c.upper, o),
                    mr::dimension_mismatch);
  }
}

TEST_CASE("IkSolver: a budget of one day with an iteration cap iterates", "[ik][options]") {
  const Planar3R c;
  for (double t : {86400.0, 1e4}) {
    mr::IkOptions o;
    o.max_time_s = t;
    o.max_iterations = 20000;
    mr::IkSolver solver(mr::IkForm::Space, c.M, c.S, c.lower, c.upper, o);
    const arma::mat T = mr::FKinSpace(c.M, c.S, arma::vec{0.3, -0.6, 0.9});
    const auto [theta, report] = solver.solve(T, arma::vec(3, arma::fill::zeros));
    INFO("max_time_s = " << t << ", iterations = " << report.iterations);
    CHECK(report.success);
    CHECK(report.iterations > 0);
    CHECK(arma::abs(mr::FKinSpace(c.M, c.S, theta) - T).max() < 1e-5);
  }
}

TEST_CASE("IkSolver: a target whose error overflows returns the guess within the limits",
          "[ik]") {
  // Found by fuzz_robot: M and the target 2e308 apart (both finite), so every pose's error
  // overflows and its cost is +inf. The first pose must still be the answer, and the
  // iteration cap must end the search (restarts from such poses used to go on for ever).
  arma::mat M(4, 4, arma::fill::eye), T(4, 4, arma::fill::eye);
  M(0, 3) = 1e308;
  T(0, 3) = -1e308;
  arma::mat S(6, 1, arma::fill::zeros);
  S(2, 0) = 1.0;
  mr::IkOptions o;
  o.max_time_s.reset();
  o.max_iterations = 50;
  mr::IkSolver solver(mr::IkForm::Space, M, S, arma::vec{0.9375}, arma::vec{0.9375}, o);
  arma::vec theta = {5.0};
  const mr::IkReport r = solver.solve(T, arma::vec{0.9375}, theta);
  CHECK_FALSE(r.success);
  CHECK(r.iterations <= 50);
  CHECK(theta(0) == 0.9375);
}

TEST_CASE("IkSolver: a target a half-turn away and one a tiny rotation away", "[ik][edge]") {
  // A spherical wrist (z, y, x through the origin) behind an offset: the rotation error of
  // the first target is exactly pi (the logarithm's half-turn branch), that of the second
  // 1e-9 rad (its small-angle branch), and both must be solved, the second to the exact
  // nearby solution.
  const double pi = 3.14159265358979323846;
  const arma::mat M{{1, 0, 0, 0.5}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const arma::mat S{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const arma::vec lower{-pi, -pi, -pi}, upper{pi, pi, pi};
  mr::IkOptions opt;
  opt.max_time_s = std::nullopt;
  opt.max_iterations = 5000;
  mr::IkSolver solver(mr::IkForm::Space, M, S, lower, upper, opt);
  const arma::vec zero(3, arma::fill::zeros);
  const arma::mat half = mr::FKinSpace(M, S, arma::vec{0, 0, pi});
  const auto [th1, r1] = solver.solve(half, zero);
  INFO("half turn: theta = " << th1.t() << "iterations " << r1.iterations);
  CHECK(r1.success);
  CHECK(arma::abs(mr::FKinSpace(M, S, th1) - half).max() < 1e-5);
  const arma::mat tiny = mr::FKinSpace(M, S, arma::vec{1e-9, 0, 0});
  const auto [th2, r2] = solver.solve(tiny, zero);
  INFO("tiny: theta = " << th2.t());
  CHECK(r2.success);
  CHECK(std::abs(th2(0) - 1e-9) < 1e-15);
  CHECK(std::abs(th2(1)) < 1e-15);
  CHECK(std::abs(th2(2)) < 1e-15);
}
