// Chapters 4–6: the reference's docstring examples (core.py, modern_robotics 1.1.1), the
// original design example (expected values from running the reference), IK behaviour.
#include <catch2/catch.hpp>

#include "modern_robotics/forward_kinematics.hpp"
#include "modern_robotics/inverse_kinematics.hpp"
#include "modern_robotics/velocity_kinematics.hpp"
#include "mr_test_helpers.hpp"

namespace {
constexpr double kTol = 1e-6;
const double kPi = arma::datum::pi;

const arma::mat kM = {{-1, 0, 0, 0}, {0, 1, 0, 6}, {0, 0, -1, 2}, {0, 0, 0, 1}};
arma::mat blist3() {
  const arma::mat B = {{0, 0, -1, 2, 0, 0}, {0, 0, 0, 0, 1, 0}, {0, 0, 1, 0, 0, 0.1}};
  return B.t();
}
arma::mat slist3() {
  const arma::mat S = {{0, 0, 1, 4, 0, 0}, {0, 0, 0, 0, 1, 0}, {0, 0, -1, -6, 0, -0.1}};
  return S.t();
}
arma::mat list4() {
  const arma::mat L = {{0, 0, 1, 0, 0.2, 0.2},
                       {1, 0, 0, 2, 0, 3},
                       {0, 1, 0, 0, 2, 1},
                       {1, 0, 0, 0.2, 0.3, 0.4}};
  return L.t();
}
const arma::mat kTfk = {{0, 1, 0, -5}, {1, 0, 0, 4}, {0, 0, -1, 1.68584073}, {0, 0, 0, 1}};
const arma::mat kTik = {{0, 1, 0, -5}, {1, 0, 0, 4}, {0, 0, -1, 1.6858}, {0, 0, 0, 1}};
}  // namespace

TEST_CASE("FKinBody: docstring example", "[kinematics][FKinBody]") {
  MR_REQUIRE_APPROX(mr::FKinBody(kM, blist3(), arma::vec{kPi / 2.0, 3, kPi}), kTfk, kTol);
}

TEST_CASE("FKinSpace: docstring example", "[kinematics][FKinSpace]") {
  MR_REQUIRE_APPROX(mr::FKinSpace(kM, slist3(), arma::vec{kPi / 2.0, 3, kPi}), kTfk, kTol);
}

TEST_CASE("FKinSpace / FKinBody: an empty chain returns M", "[kinematics][FKinSpace][FKinBody]") {
  const arma::mat empty(6, 0);
  MR_REQUIRE_APPROX(mr::FKinSpace(kM, empty, arma::vec()), kM, 0.0);
  MR_REQUIRE_APPROX(mr::FKinBody(kM, empty, arma::vec()), kM, 0.0);
}

TEST_CASE("FKinSpace / JacobianSpace: the original design example",
          "[kinematics][FKinSpace][JacobianSpace]") {
  // Its first screw axis is all zeros. Expected: the reference (modern_robotics 1.1.1),
  // see examples/downstream-cpp/expected.py.
  arma::mat Slist = {{0, 0, 0, 0, 0, 0}, {0, 1, 1, 0, 0, 0}, {1, 0, 0, 0, 0, 1}};
  Slist = Slist.t();
  const arma::vec theta = {0.1, 0.2, 0.3};
  MR_REQUIRE_APPROX(mr::FKinSpace(kM, Slist, theta),
                    (arma::mat{{-0.9602659566, -0.1302107711, -0.2468490384, -0.2204333409},
                               {-0.1973439797, 0.9422279047, 0.2706694095, 5.0741235357},
                               {0.1973439797, 0.3086287911, -0.930485692, 4.0015058998},
                               {0, 0, 0, 1}}),
                    kTol);
  MR_REQUIRE_APPROX(mr::JacobianSpace(Slist, theta),
                    (arma::mat{{0, 0, 0.9602659566},
                               {0, 1, 0.1973439797},
                               {0, 1, -0.1973439797},
                               {0, 0, 0.1973439797},
                               {0, 0, 0.0198670217},
                               {0, 0, 0.9801329783}}),
                    kTol);
}

TEST_CASE("JacobianBody: docstring example", "[kinematics][JacobianBody]") {
  MR_REQUIRE_APPROX(mr::JacobianBody(list4(), arma::vec{0.2, 1.1, 0.1, 1.2}),
                    (arma::mat{{-0.04528405, 0.99500417, 0, 1},
                               {0.74359313, 0.09304865, 0.36235775, 0},
                               {-0.66709716, 0.03617541, -0.93203909, 0},
                               {2.32586047, 1.66809, 0.56410831, 0.2},
                               {-1.44321167, 2.94561275, 1.43306521, 0.3},
                               {-2.06639565, 1.82881722, -1.58868628, 0.4}}),
                    kTol);
}

TEST_CASE("JacobianSpace: docstring example", "[kinematics][JacobianSpace]") {
  MR_REQUIRE_APPROX(mr::JacobianSpace(list4(), arma::vec{0.2, 1.1, 0.1, 1.2}),
                    (arma::mat{{0, 0.98006658, -0.09011564, 0.95749426},
                               {0, 0.19866933, 0.4445544, 0.28487557},
                               {1, 0, 0.89120736, -0.04528405},
                               {0, 1.95218638, -2.21635216, -0.51161537},
                               {0.2, 0.43654132, -2.43712573, 2.77535713},
                               {0.2, 2.96026613, 3.23573065, 2.22512443}}),
                    kTol);
}

TEST_CASE("Jacobians: one joint and no joints", "[kinematics][JacobianBody][JacobianSpace]") {
  const arma::mat S1 = arma::mat{{0, 0, 1, 0, -1, 0}}.t();
  MR_REQUIRE_APPROX(mr::JacobianSpace(S1, arma::vec{0.7}), S1, 0.0);
  MR_REQUIRE_APPROX(mr::JacobianBody(S1, arma::vec{0.7}), S1, 0.0);
  const arma::mat J0 = mr::JacobianSpace(arma::mat(6, 0), arma::vec());
  REQUIRE(J0.n_rows == 6);
  REQUIRE(J0.n_cols == 0);
  REQUIRE(mr::JacobianBody(arma::mat(6, 0), arma::vec()).n_cols == 0);
}

TEST_CASE("IKinBody: docstring example", "[kinematics][IKinBody]") {
  const arma::vec theta0 = {1.5, 2.5, 3};
  const auto [theta, success] = mr::IKinBody(blist3(), kM, kTik, theta0, 0.01, 0.001);
  REQUIRE(success);
  MR_REQUIRE_APPROX(theta, (arma::vec{1.57073819, 2.999667, 3.14153913}), kTol);
  // thetalist0 is not modified.
  REQUIRE(arma::all(theta0 == arma::vec{1.5, 2.5, 3}));
}

TEST_CASE("IKinSpace: docstring example", "[kinematics][IKinSpace]") {
  const arma::vec theta0 = {1.5, 2.5, 3};
  const auto [theta, success] = mr::IKinSpace(slist3(), kM, kTik, theta0, 0.01, 0.001);
  REQUIRE(success);
  MR_REQUIRE_APPROX(theta, (arma::vec{1.57073783, 2.99966384, 3.1415342}), kTol);
}

TEST_CASE("IKinBody / IKinSpace: already at the target takes no step",
          "[kinematics][IKinBody][IKinSpace]") {
  const arma::vec theta0 = {kPi / 2.0, 3, kPi};
  const arma::mat T = mr::FKinSpace(kM, slist3(), theta0);
  const auto [tb, sb] = mr::IKinBody(blist3(), kM, T, theta0, 1e-9, 1e-9);
  REQUIRE(sb);
  MR_REQUIRE_APPROX(tb, theta0, 0.0);
  const auto [ts, ss] = mr::IKinSpace(slist3(), kM, T, theta0, 1e-9, 1e-9);
  REQUIRE(ss);
  MR_REQUIRE_APPROX(ts, theta0, 0.0);
}

TEST_CASE("IKinBody / IKinSpace: an unreachable target is (theta, false), not an error",
          "[kinematics][IKinBody][IKinSpace]") {
  // The docstring robot cannot reach z = 50 (its prismatic joint moves along y).
  arma::mat T = kTik;
  T(2, 3) = 50.0;
  const auto [tb, sb] = mr::IKinBody(blist3(), kM, T, arma::vec{1.5, 2.5, 3}, 0.01, 0.001);
  REQUIRE_FALSE(sb);
  REQUIRE(tb.n_elem == 3);
  REQUIRE(tb.is_finite());
  const auto [ts, ss] = mr::IKinSpace(slist3(), kM, T, arma::vec{1.5, 2.5, 3}, 0.01, 0.001);
  REQUIRE_FALSE(ss);
  REQUIRE(ts.is_finite());
}

TEST_CASE("IKinBody / IKinSpace: NaN never reports success", "[kinematics][IKinBody][IKinSpace]") {
  arma::mat T = kTik;
  T(0, 3) = arma::datum::nan;
  const auto rb = mr::IKinBody(blist3(), kM, T, arma::vec{1.5, 2.5, 3}, 0.01, 0.001);
  REQUIRE_FALSE(rb.second);
  const auto rs = mr::IKinSpace(slist3(), kM, T, arma::vec{1.5, 2.5, 3}, 0.01, 0.001);
  REQUIRE_FALSE(rs.second);
}

TEST_CASE("FK and Jacobians: an axis with ‖ω‖ = 1e-310 next to v = (1, 0, 0)",
          "[kinematics][FKinSpace][FKinBody][JacobianSpace][JacobianBody][edge]") {
  // SPEC §6 rule 4: v/‖ω‖ overflows; the answers are finite and the reference's (computed by
  // the reference modern_robotics 1.1.1).
  const arma::mat S = arma::mat{{0, 0, 1e-310, 1, 0, 0}, {0, 0, 1, 0, -0.5, 0}}.t();
  const arma::mat M{{1, 0, 0, 0.5}, {0, 1, 0, 0}, {0, 0, 1, 0.2}, {0, 0, 0, 1}};
  const arma::vec th{0.7, 1.1};
  const double c = 0.45359612142557726, s = 0.8912073600614354;
  MR_REQUIRE_APPROX(mr::FKinSpace(M, S, th),
                    (arma::mat{{c, -s, 0, 1.2}, {s, c, 0, 0}, {0, 0, 1, 0.2}, {0, 0, 0, 1}}),
                    1e-12);
  MR_REQUIRE_APPROX(
      mr::FKinBody(M, S, th),
      (arma::mat{{c, -s, 0, 1.4732019392872113}, {s, c, 0, -0.4456036800307177}, {0, 0, 1, 0.2},
                 {0, 0, 0, 1}}),
      1e-12);
  MR_REQUIRE_APPROX(mr::JacobianSpace(S, th),
                    (arma::mat{{0, 0}, {0, 0}, {1e-310, 1}, {1, 0}, {0, -1.2}, {0, 0}}), 1e-12);
  MR_REQUIRE_APPROX(mr::JacobianBody(S, th),
                    (arma::mat{{0, 0}, {0, 0}, {1e-310, 1}, {c, 0}, {-s, -0.5}, {0, 0}}), 1e-12);
}
