// The robust IK solver (mr::IkSolver) on a chain whose middle joint is the screw
// (0, 0, 1e-310, 1, 0, 0): ‖ω‖ is subnormal, so v/‖ω‖ overflows and the joint is, far below
// any tolerance, a slide along x. The solver's FK goes through the library's one exponential,
// which handles such screws (docs/SPEC.md §6 rule 4); the target comes from FKinSpace, which
// the fixtures pin to the reference for them. The IK property fixtures cover the rest.
#include <catch2/catch.hpp>

#include <cmath>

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
