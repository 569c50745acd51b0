// Chapter 3 properties and the exact answers where the reference is wrong (SPEC §3):
// exact-π / near-π / tiny-angle logarithms compared to the known axis-angle,
// exp∘log = id and log∘exp = id over many random samples (fixed seed), including
// near π and near 0, and Adjoint(T1 T2) = Adjoint(T1) Adjoint(T2).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "modern_robotics/rigid_body.hpp"
#include "mr_test_helpers.hpp"

namespace {

const double kPi = arma::datum::pi;

// A rotation of exactly π about the unit axis w, written exactly: R = 2wwᵀ − I.
arma::mat rot_pi(const arma::vec& w) { return 2.0 * w * w.t() - arma::eye(3, 3); }

struct Rng {
  std::mt19937_64 gen{20240611u};
  std::normal_distribution<double> normal{0.0, 1.0};
  std::uniform_real_distribution<double> uniform{0.0, 1.0};
  arma::vec axis() {
    arma::vec w = {normal(gen), normal(gen), normal(gen)};
    return w / arma::norm(w);
  }
  arma::vec vec3(double scale) {
    return arma::vec{scale * normal(gen), scale * normal(gen), scale * normal(gen)};
  }
  double angle() { return kPi * uniform(gen); }
};

// Angles covering the interesting regions: near 0, generic, near π.
std::vector<double> test_angles(Rng& rng) {
  std::vector<double> a;
  for (int k = 1; k <= 15; ++k) a.push_back(std::pow(10.0, -k));  // tiny
  a.push_back(1e-300);
  for (int k = 1; k <= 15; ++k) a.push_back(kPi - std::pow(10.0, -k));  // near π
  a.push_back(kPi);
  a.push_back(kPi / 2.0);
  for (int i = 0; i < 200; ++i) a.push_back(rng.angle());
  return a;
}

}  // namespace

TEST_CASE("MatrixLog3 at exactly pi: the reference's branch order", "[properties][MatrixLog3][exact_pi]") {
  // Column 3 of R + I when 1 + r33 is not near zero: the axis with w3 > 0.
  const arma::vec w = arma::vec{1, 2, 3} / std::sqrt(14.0);
  MR_REQUIRE_APPROX(mr::MatrixLog3(rot_pi(w)), mr::VecToso3(kPi * w), 1e-12);
  // The same rotation about -w: the branch still picks w3 > 0.
  MR_REQUIRE_APPROX(mr::MatrixLog3(rot_pi(-w)), mr::VecToso3(kPi * w), 1e-12);
  // w3 < 0 in the input axis: the result is the +w3 representative π·(−w).
  const arma::vec w2 = arma::vec{1, 2, -3} / std::sqrt(14.0);
  MR_REQUIRE_APPROX(mr::MatrixLog3(rot_pi(w2)), mr::VecToso3(-kPi * w2), 1e-12);
  // 1 + r33 = 0: column 2. R = diag(-1, 1, -1) → ω = (0, 1, 0).
  MR_REQUIRE_APPROX(mr::MatrixLog3(arma::diagmat(arma::vec{-1, 1, -1})),
                    mr::VecToso3(arma::vec{0, kPi, 0}), 1e-15);
  // Axis (1, 1, 0)/√2: 1 + r33 = 0, column 2 with 1 + r22 = 1.
  const arma::vec w3 = arma::vec{1, 1, 0} / std::sqrt(2.0);
  MR_REQUIRE_APPROX(mr::MatrixLog3(rot_pi(w3)), mr::VecToso3(kPi * w3), 1e-15);
  // 1 + r33 = 1 + r22 = 0: column 1. R = diag(1, -1, -1) → ω = (1, 0, 0).
  MR_REQUIRE_APPROX(mr::MatrixLog3(arma::diagmat(arma::vec{1, -1, -1})),
                    mr::VecToso3(arma::vec{kPi, 0, 0}), 1e-15);
  // A rotation by π computed in floating point (not exactly symmetric).
  const arma::mat R = mr::MatrixExp3(mr::VecToso3(kPi * w));
  MR_REQUIRE_APPROX(mr::MatrixLog3(R), mr::VecToso3(kPi * w), 1e-9);
}

TEST_CASE("MatrixLog3 just below pi recovers the angle and axis", "[properties][MatrixLog3][near_pi]") {
  // The reference returns θ ≈ 3.0753 for θ = π − 1e-7 (its arccos loses the angle).
  const arma::vec w = arma::vec{1, 2, 3} / std::sqrt(14.0);
  for (int k = 1; k <= 11; ++k) {
    const double theta = kPi - std::pow(10.0, -k);
    const arma::mat R = mr::MatrixExp3(mr::VecToso3(theta * w));
    INFO("theta = pi - 1e-" << k);
    MR_REQUIRE_APPROX(mr::so3ToVec(mr::MatrixLog3(R)), theta * w, 1e-9);
  }
}

TEST_CASE("MatrixLog3 of tiny rotations keeps the rotation", "[properties][MatrixLog3][tiny_angle]") {
  // The reference returns 0 below θ ≈ 1.5e-8.
  const arma::vec w = arma::vec{2, -1, 2} / 3.0;
  for (double theta : {1e-6, 1e-8, 1e-9, 1e-12, 1e-15, 1e-200}) {
    const arma::mat R = mr::MatrixExp3(mr::VecToso3(theta * w));
    INFO("theta = " << theta);
    const arma::vec got = mr::so3ToVec(mr::MatrixLog3(R));
    REQUIRE(mr_test::approx_equal(got, theta * w, 1e-9 * theta));
  }
}

TEST_CASE("MatrixLog6 at pi, near pi, tiny, identity: known screw", "[properties][MatrixLog6]") {
  // Rotation by π about the z axis through (1, 0, 0): the origin goes to (2, 0, 0).
  // S = (0, 0, 1, −ω×q) = (0, 0, 1, 0, −1, 0), θ = π.
  const arma::mat T = {{-1, 0, 0, 2}, {0, -1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const arma::mat L = mr::MatrixLog6(T);
  REQUIRE(L.is_finite());
  MR_REQUIRE_APPROX(mr::se3ToVec(L), (arma::vec{0, 0, kPi, 0, -kPi, 0}), 1e-12);
  // A screw with pitch: rotation by π about x through (0, 1, 0), pitch 0.5.
  const arma::vec S = mr::ScrewToAxis(arma::vec{0, 1, 0}, arma::vec{1, 0, 0}, 0.5);
  const arma::mat Tp = mr::MatrixExp6(mr::VecTose3(kPi * S));
  // Exactly: R = diag(1, -1, -1), p = (0.5π, 2, 0).
  MR_REQUIRE_APPROX(Tp, (arma::mat{{1, 0, 0, 0.5 * kPi}, {0, -1, 0, 2}, {0, 0, -1, 0}, {0, 0, 0, 1}}),
                    1e-12);
  MR_REQUIRE_APPROX(mr::se3ToVec(mr::MatrixLog6(Tp)), kPi * S, 1e-9);
  // Near π and tiny, generic screw.
  const arma::vec S2 = mr::ScrewToAxis(arma::vec{0.3, -0.2, 1.0},
                                       arma::vec{2, -1, 2} / 3.0, 0.7);
  for (double theta : {kPi - 1e-3, kPi - 1e-7, kPi - 1e-10, 1e-3, 1e-7, 1e-10, 1e-14}) {
    INFO("theta = " << theta);
    const arma::mat Tt = mr::MatrixExp6(mr::VecTose3(theta * S2));
    const arma::vec got = mr::se3ToVec(mr::MatrixLog6(Tt));
    REQUIRE(mr_test::approx_equal(got, theta * S2, 1e-9 * std::max(theta, 1e-3)));
  }
  // Identity and pure translations: exact zeros / p, never NaN.
  MR_REQUIRE_APPROX(mr::MatrixLog6(arma::eye(4, 4)), arma::zeros(4, 4), 0.0);
}

TEST_CASE("exp(log(R)) = R on SO(3), random samples incl. near 0 and pi",
          "[properties][MatrixExp3][MatrixLog3]") {
  Rng rng;
  for (double theta : test_angles(rng)) {
    const arma::vec w = rng.axis();
    const arma::mat R = mr::MatrixExp3(mr::VecToso3(theta * w));
    INFO("theta = " << theta << ", axis = " << w.t());
    REQUIRE(mr::TestIfSO3(R));
    MR_REQUIRE_APPROX(mr::MatrixExp3(mr::MatrixLog3(R)), R, 1e-12);
    // log(exp(ωθ)) = ωθ where the logarithm is unique (θ < π, away from the cut).
    if (theta < kPi - 1e-9) {
      const arma::vec got = mr::so3ToVec(mr::MatrixLog3(R));
      REQUIRE(mr_test::approx_equal(got, theta * w, 1e-9, 1e-9));
    }
  }
}

TEST_CASE("exp(log(T)) = T on SE(3), random samples incl. near 0 and pi",
          "[properties][MatrixExp6][MatrixLog6]") {
  Rng rng;
  for (double theta : test_angles(rng)) {
    const arma::vec S = mr::ScrewToAxis(rng.vec3(2.0), rng.axis(), rng.normal(rng.gen));
    const arma::mat T = mr::MatrixExp6(mr::VecTose3(theta * S));
    INFO("theta = " << theta << ", S = " << S.t());
    REQUIRE(mr::TestIfSE3(T));
    const arma::mat L = mr::MatrixLog6(T);
    REQUIRE(L.is_finite());
    MR_REQUIRE_APPROX(mr::MatrixExp6(L), T, 1e-10);
    if (theta < kPi - 1e-9) {
      REQUIRE(mr_test::approx_equal(mr::se3ToVec(L), theta * S, 1e-8, 1e-8));
    }
  }
  // Pure translations (ω = 0).
  for (int i = 0; i < 50; ++i) {
    const arma::vec p = rng.vec3(3.0);
    const arma::mat T = mr::RpToTrans(arma::eye(3, 3), p);
    const arma::vec V = mr::se3ToVec(mr::MatrixLog6(T));
    MR_REQUIRE_APPROX(V, arma::join_cols(arma::zeros(3), p), 0.0);
  }
}

TEST_CASE("MatrixExp3/MatrixExp6: small-angle series agree with the closed form",
          "[properties][MatrixExp3][MatrixExp6][tiny_angle]") {
  // On both sides of the series thresholds the results are continuous to rounding, and
  // agree with the second-order expansion I + [ωθ] + [ωθ]²/2.
  const arma::vec w = arma::vec{1, 2, 3} / std::sqrt(14.0);
  for (double theta : {0.9e-5, 1.1e-5, 0.9e-2, 1.1e-2, 1e-4}) {
    const arma::mat W = mr::VecToso3(theta * w);
    const arma::mat R = mr::MatrixExp3(W);
    MR_REQUIRE_APPROX(R, arma::eye(3, 3) + W + 0.5 * W * W + W * W * W / 6.0,
                      std::pow(theta, 4));
    const arma::vec v = {0.3, -0.4, 1.2};
    const arma::mat T = mr::MatrixExp6(mr::VecTose3(arma::join_cols(theta * w, v)));
    const arma::vec p = (arma::eye(3, 3) + W / 2.0 + W * W / 6.0) * v;
    MR_REQUIRE_APPROX(T.submat(0, 3, 2, 3), p, 2.0 * std::pow(theta, 3));
  }
}

TEST_CASE("Adjoint(T1 T2) = Adjoint(T1) Adjoint(T2), and Adjoint(T^-1) = Adjoint(T)^-1",
          "[properties][Adjoint][TransInv]") {
  Rng rng;
  for (int i = 0; i < 200; ++i) {
    const arma::mat T1 = mr::RpToTrans(mr::MatrixExp3(mr::VecToso3(rng.angle() * rng.axis())),
                                       rng.vec3(2.0));
    const arma::mat T2 = mr::RpToTrans(mr::MatrixExp3(mr::VecToso3(rng.angle() * rng.axis())),
                                       rng.vec3(2.0));
    MR_REQUIRE_APPROX(mr::Adjoint(T1 * T2), mr::Adjoint(T1) * mr::Adjoint(T2), 1e-12);
    MR_REQUIRE_APPROX(mr::Adjoint(mr::TransInv(T1)) * mr::Adjoint(T1), arma::eye(6, 6), 1e-12);
    MR_REQUIRE_APPROX(mr::TransInv(T1) * T1, arma::eye(4, 4), 1e-12);
    // [Ad_T] V = se3ToVec(T [V] T⁻¹) (textbook Eq. 3.83).
    const arma::vec V = arma::join_cols(rng.vec3(1.0), rng.vec3(1.0));
    MR_REQUIRE_APPROX(mr::Adjoint(T1) * V,
                      mr::se3ToVec(T1 * mr::VecTose3(V) * mr::TransInv(T1)), 1e-12);
    // ad_V W = [V, W] = se3ToVec([V][W] − [W][V]).
    const arma::vec W = arma::join_cols(rng.vec3(1.0), rng.vec3(1.0));
    MR_REQUIRE_APPROX(mr::ad(V) * W,
                      mr::se3ToVec(mr::VecTose3(V) * mr::VecTose3(W) -
                                   mr::VecTose3(W) * mr::VecTose3(V)),
                      1e-12);
  }
}

TEST_CASE("ProjectToSO3/SE3 of perturbed rotations, and projections are fixed points",
          "[properties][ProjectToSO3][ProjectToSE3][DistanceToSO3]") {
  Rng rng;
  std::uniform_real_distribution<double> small(-1e-3, 1e-3);
  for (int i = 0; i < 100; ++i) {
    const arma::mat R = mr::MatrixExp3(mr::VecToso3(rng.angle() * rng.axis()));
    MR_REQUIRE_APPROX(mr::ProjectToSO3(R), R, 1e-12);
    arma::mat noisy = R;
    noisy.for_each([&](double& x) { x += small(rng.gen); });
    const arma::mat P = mr::ProjectToSO3(noisy);
    REQUIRE(mr::DistanceToSO3(P) < 1e-12);
    REQUIRE(arma::det(P) == Approx(1.0).margin(1e-12));
    REQUIRE(arma::norm(P - R, "fro") < 1e-2);
    arma::mat T4 = mr::RpToTrans(noisy, rng.vec3(1.0));
    T4(3, 0) = small(rng.gen);
    const arma::mat PT = mr::ProjectToSE3(T4);
    REQUIRE(mr::DistanceToSE3(PT) < 1e-12);
    MR_REQUIRE_APPROX(PT.submat(0, 3, 2, 3), T4.submat(0, 3, 2, 3), 0.0);
  }
}
