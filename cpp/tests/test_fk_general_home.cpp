// Forward kinematics with a home frame M whose bottom row is not (0, 0, 0, 1): M is
// multiplied in as the reference's 4×4 product does (np.dot in FKinSpace / FKinBody), so
// the bottom row is kept rather than reset. Expected values: modern_robotics 1.1.1 on the
// inputs below (the textbook's Example 4.5 chain with M's bottom row replaced).
#include <catch2/catch.hpp>

#include "modern_robotics/forward_kinematics.hpp"
#include "mr_test_helpers.hpp"

namespace {
constexpr double kTol = 1e-9;
const double kPi = arma::datum::pi;

// The Example 4.5 home frame with bottom row (4, 0, 0, −6).
const arma::mat kMGeneral = {{-1, 0, 0, 0}, {0, 1, 0, 6}, {0, 0, -1, 2}, {4, 0, 0, -6}};
const arma::vec kTheta = {kPi / 2, 3, kPi};

arma::mat slist3() {
  const arma::mat S = {{0, 0, 1, 4, 0, 0}, {0, 0, 0, 0, 1, 0}, {0, 0, -1, -6, 0, -0.1}};
  return S.t();
}
arma::mat blist3() {
  const arma::mat B = {{0, 0, -1, 2, 0, 0}, {0, 0, 0, 0, 1, 0}, {0, 0, 1, 0, 0, 0.1}};
  return B.t();
}
}  // namespace

TEST_CASE("FKinSpace keeps the bottom row of a home frame that is not in SE(3)",
          "[fk][edges]") {
  // mr.FKinSpace(M, Slist, thetalist) in modern_robotics 1.1.1.
  const arma::mat expected = {{-44.0, 1.0, 0.0, 72.0},
                              {17.000000000000004, 1.1442377452219667e-17, 0.0, -24.000000000000007},
                              {-1.2566370614359172, 0.0, -1.0, 3.884955592153876},
                              {4.0, 0.0, 0.0, -6.0}};
  MR_REQUIRE_APPROX(mr::FKinSpace(kMGeneral, slist3(), kTheta), expected, kTol);
}

TEST_CASE("FKinBody keeps the bottom row of a home frame that is not in SE(3)", "[fk][edges]") {
  // mr.FKinBody(M, Blist, thetalist) in modern_robotics 1.1.1.
  const arma::mat expected = {{-1.1442377452219667e-17, 1.0, 0.0, -5.0},
                              {1.0, 1.1442377452219667e-17, 0.0, 4.0},
                              {0.0, 0.0, -1.0, 1.6858407346410207},
                              {4.5769509808878667e-17, -4.0, 0.0, 14.0}};
  MR_REQUIRE_APPROX(mr::FKinBody(kMGeneral, blist3(), kTheta), expected, kTol);
}

TEST_CASE("FKin with no joints returns the home frame unchanged", "[fk][edges]") {
  const arma::mat none(6, arma::uword(0));
  const arma::vec theta0(arma::uword(0));
  REQUIRE(arma::approx_equal(mr::FKinSpace(kMGeneral, none, theta0), kMGeneral, "absdiff", 0.0));
  REQUIRE(arma::approx_equal(mr::FKinBody(kMGeneral, none, theta0), kMGeneral, "absdiff", 0.0));
}
