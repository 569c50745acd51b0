// Chapter 3 (and NearZero / Normalize): the reference's docstring examples (core.py,
// modern_robotics 1.1.1, printed to 8 digits, compared to 1e-6), the exact values where the
// reference is wrong (SPEC §3), and every wrong shape throwing mr::dimension_mismatch.
#include <catch2/catch.hpp>
#include <cmath>

#include "modern_robotics/rigid_body.hpp"
#include "modern_robotics/trajectory.hpp"
#include "mr_test_helpers.hpp"

namespace {
constexpr double kTol = 1e-6;
const double kPi = arma::datum::pi;
}  // namespace

TEST_CASE("NearZero: docstring example and the threshold", "[rigid_body][NearZero]") {
  REQUIRE(mr::NearZero(-1e-7));
  REQUIRE(mr::NearZero(0.0));
  REQUIRE_FALSE(mr::NearZero(1e-6));
  REQUIRE_FALSE(mr::NearZero(-2e-6));
  REQUIRE_FALSE(mr::NearZero(std::nan("")));
  REQUIRE(mr::kNearZeroTol == 1e-6);
}

TEST_CASE("Normalize: docstring example, zero vector", "[rigid_body][Normalize]") {
  MR_REQUIRE_APPROX(mr::Normalize(arma::vec{1, 2, 3}),
                    (arma::vec{0.26726124, 0.53452248, 0.80178373}), kTol);
  // SPEC §3.1: the zero vector is returned unchanged (the reference returns NaN).
  const arma::vec z = mr::Normalize(arma::vec(6, arma::fill::zeros));
  REQUIRE(z.n_elem == 6);
  REQUIRE(arma::all(z == 0.0));
  REQUIRE(mr::Normalize(arma::vec()).n_elem == 0);
}

TEST_CASE("RotInv: docstring example", "[rigid_body][RotInv]") {
  const arma::mat R = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  MR_REQUIRE_APPROX(mr::RotInv(R), (arma::mat{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}), kTol);
}

TEST_CASE("VecToso3 / so3ToVec: docstring examples", "[rigid_body][VecToso3][so3ToVec]") {
  const arma::mat so3 = {{0, -3, 2}, {3, 0, -1}, {-2, 1, 0}};
  MR_REQUIRE_APPROX(mr::VecToso3(arma::vec{1, 2, 3}), so3, kTol);
  MR_REQUIRE_APPROX(mr::so3ToVec(so3), (arma::vec{1, 2, 3}), kTol);
}

TEST_CASE("AxisAng3: docstring example and zero", "[rigid_body][AxisAng3]") {
  const auto [omghat, theta] = mr::AxisAng3(arma::vec{1, 2, 3});
  MR_REQUIRE_APPROX(omghat, (arma::vec{0.26726124, 0.53452248, 0.80178373}), kTol);
  REQUIRE(theta == Approx(3.7416573867739413).margin(kTol));
  const auto [z, t0] = mr::AxisAng3(arma::vec(3, arma::fill::zeros));
  REQUIRE(arma::all(z == 0.0));
  REQUIRE(z.n_elem == 3);
  REQUIRE(t0 == 0.0);
}

TEST_CASE("MatrixExp3: docstring example, zero, tiny angle", "[rigid_body][MatrixExp3]") {
  const arma::mat so3 = {{0, -3, 2}, {3, 0, -1}, {-2, 1, 0}};
  MR_REQUIRE_APPROX(mr::MatrixExp3(so3),
                    (arma::mat{{-0.69492056, 0.71352099, 0.08929286},
                               {-0.19200697, -0.30378504, 0.93319235},
                               {0.69297817, 0.6313497, 0.34810748}}),
                    kTol);
  MR_REQUIRE_APPROX(mr::MatrixExp3(arma::mat(3, 3, arma::fill::zeros)),
                    arma::mat(3, 3, arma::fill::eye), 0.0);
  // A rotation of 1e-8 about z: the reference returns I; the exact value keeps sin θ ≈ θ.
  const arma::mat R = mr::MatrixExp3(mr::VecToso3(arma::vec{0, 0, 1e-8}));
  REQUIRE(R(1, 0) == Approx(1e-8).epsilon(1e-12));
  REQUIRE(R(0, 1) == Approx(-1e-8).epsilon(1e-12));
}

TEST_CASE("MatrixLog3: docstring example", "[rigid_body][MatrixLog3]") {
  const arma::mat R = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  MR_REQUIRE_APPROX(mr::MatrixLog3(R),
                    (arma::mat{{0, -1.20919958, 1.20919958},
                               {1.20919958, 0, -1.20919958},
                               {-1.20919958, 1.20919958, 0}}),
                    kTol);
  MR_REQUIRE_APPROX(mr::MatrixLog3(arma::mat(3, 3, arma::fill::eye)),
                    arma::mat(3, 3, arma::fill::zeros), 0.0);
}

TEST_CASE("RpToTrans / TransToRp / TransInv: docstring examples",
          "[rigid_body][RpToTrans][TransToRp][TransInv]") {
  const arma::mat R = {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
  MR_REQUIRE_APPROX(mr::RpToTrans(R, arma::vec{1, 2, 5}),
                    (arma::mat{{1, 0, 0, 1}, {0, 0, -1, 2}, {0, 1, 0, 5}, {0, 0, 0, 1}}), kTol);
  const arma::mat T = {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 3}, {0, 0, 0, 1}};
  const auto [R2, p2] = mr::TransToRp(T);
  MR_REQUIRE_APPROX(R2, R, kTol);
  MR_REQUIRE_APPROX(p2, (arma::vec{0, 0, 3}), kTol);
  MR_REQUIRE_APPROX(mr::TransInv(T),
                    (arma::mat{{1, 0, 0, 0}, {0, 0, 1, -3}, {0, -1, 0, 0}, {0, 0, 0, 1}}), kTol);
}

TEST_CASE("VecTose3 / se3ToVec: docstring examples", "[rigid_body][VecTose3][se3ToVec]") {
  const arma::mat se3 = {{0, -3, 2, 4}, {3, 0, -1, 5}, {-2, 1, 0, 6}, {0, 0, 0, 0}};
  MR_REQUIRE_APPROX(mr::VecTose3(arma::vec{1, 2, 3, 4, 5, 6}), se3, kTol);
  MR_REQUIRE_APPROX(mr::se3ToVec(se3), (arma::vec{1, 2, 3, 4, 5, 6}), kTol);
}

TEST_CASE("Adjoint: docstring example", "[rigid_body][Adjoint]") {
  const arma::mat T = {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 3}, {0, 0, 0, 1}};
  MR_REQUIRE_APPROX(mr::Adjoint(T),
                    (arma::mat{{1, 0, 0, 0, 0, 0},
                               {0, 0, -1, 0, 0, 0},
                               {0, 1, 0, 0, 0, 0},
                               {0, 0, 3, 1, 0, 0},
                               {3, 0, 0, 0, 0, -1},
                               {0, 0, 0, 0, 1, 0}}),
                    kTol);
}

TEST_CASE("ScrewToAxis: docstring example", "[rigid_body][ScrewToAxis]") {
  MR_REQUIRE_APPROX(mr::ScrewToAxis(arma::vec{3, 0, 0}, arma::vec{0, 0, 1}, 2),
                    (arma::vec{0, 0, 1, 0, -3, 2}), kTol);
}

TEST_CASE("AxisAng6: docstring example, pure translation, zero", "[rigid_body][AxisAng6]") {
  const auto [S, theta] = mr::AxisAng6(arma::vec{1, 0, 0, 1, 2, 3});
  MR_REQUIRE_APPROX(S, (arma::vec{1, 0, 0, 1, 2, 3}), kTol);
  REQUIRE(theta == Approx(1.0).margin(kTol));
  const auto [St, tt] = mr::AxisAng6(arma::vec{0, 0, 0, 0, 3, 4});
  MR_REQUIRE_APPROX(St, (arma::vec{0, 0, 0, 0, 0.6, 0.8}), 1e-15);
  REQUIRE(tt == Approx(5.0).margin(1e-15));
  const auto [S0, t0] = mr::AxisAng6(arma::vec(6, arma::fill::zeros));
  REQUIRE(S0.n_elem == 6);
  REQUIRE(arma::all(S0 == 0.0));
  REQUIRE(t0 == 0.0);
}

TEST_CASE("MatrixExp6: docstring example", "[rigid_body][MatrixExp6]") {
  const arma::mat se3 = {{0, 0, 0, 0},
                         {0, 0, -1.57079632, 2.35619449},
                         {0, 1.57079632, 0, 2.35619449},
                         {0, 0, 0, 0}};
  MR_REQUIRE_APPROX(mr::MatrixExp6(se3),
                    (arma::mat{{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 3}, {0, 0, 0, 1}}), kTol);
  // Pure translation.
  const arma::mat tr = {{0, 0, 0, 1}, {0, 0, 0, 2}, {0, 0, 0, 3}, {0, 0, 0, 0}};
  MR_REQUIRE_APPROX(mr::MatrixExp6(tr),
                    (arma::mat{{1, 0, 0, 1}, {0, 1, 0, 2}, {0, 0, 1, 3}, {0, 0, 0, 1}}), 0.0);
}

TEST_CASE("MatrixLog6: docstring example, identity, pure translation", "[rigid_body][MatrixLog6]") {
  const arma::mat T = {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 3}, {0, 0, 0, 1}};
  MR_REQUIRE_APPROX(mr::MatrixLog6(T),
                    (arma::mat{{0, 0, 0, 0},
                               {0, 0, -1.57079633, 2.35619449},
                               {0, 1.57079633, 0, 2.35619449},
                               {0, 0, 0, 0}}),
                    kTol);
  // Identity: zero, not NaN (the published Armadillo port returns NaN here).
  MR_REQUIRE_APPROX(mr::MatrixLog6(arma::mat(4, 4, arma::fill::eye)),
                    arma::mat(4, 4, arma::fill::zeros), 0.0);
  const arma::mat P = {{1, 0, 0, 1}, {0, 1, 0, 2}, {0, 0, 1, 3}, {0, 0, 0, 1}};
  MR_REQUIRE_APPROX(mr::MatrixLog6(P),
                    (arma::mat{{0, 0, 0, 1}, {0, 0, 0, 2}, {0, 0, 0, 3}, {0, 0, 0, 0}}), 0.0);
}

TEST_CASE("ProjectToSO3 / ProjectToSE3: docstring examples", "[rigid_body][ProjectToSO3][ProjectToSE3]") {
  const arma::mat m3 = {{0.675, 0.150, 0.720}, {0.370, 0.771, -0.511}, {-0.630, 0.619, 0.472}};
  const arma::mat R = {{0.67901136, 0.14894516, 0.71885945},
                       {0.37320708, 0.77319584, -0.51272279},
                       {-0.63218672, 0.61642804, 0.46942137}};
  MR_REQUIRE_APPROX(mr::ProjectToSO3(m3), R, kTol);
  const arma::mat m4 = {{0.675, 0.150, 0.720, 1.2},
                        {0.370, 0.771, -0.511, 5.4},
                        {-0.630, 0.619, 0.472, 3.6},
                        {0.003, 0.002, 0.010, 0.9}};
  arma::mat T(4, 4, arma::fill::zeros);
  T.submat(0, 0, 2, 2) = R;
  T(0, 3) = 1.2;
  T(1, 3) = 5.4;
  T(2, 3) = 3.6;
  T(3, 3) = 1.0;
  MR_REQUIRE_APPROX(mr::ProjectToSE3(m4), T, kTol);
}

TEST_CASE("ProjectToSO3: nearest rotation when det(UV^T) < 0", "[rigid_body][ProjectToSO3]") {
  // mat = diag(2, 1, -0.5): SVD U = [e1, e2, -e3], Σ = diag(2, 1, 0.5), V = I, so
  // UVᵀ = diag(1, 1, -1) (det −1); the nearest rotation U diag(1, 1, −1) Vᵀ is I. Here the
  // reference's "negate column 3 of UVᵀ" happens to give the same.
  MR_REQUIRE_APPROX(mr::ProjectToSO3(arma::diagmat(arma::vec{2, 1, -0.5})),
                    arma::mat(3, 3, arma::fill::eye), 1e-12);
  // mat = diag(-0.5, 1, 2): U = [e3, e2, -e1], Σ = diag(2, 1, 0.5), V = [e3, e2, e1], so
  // UVᵀ = diag(-1, 1, 1). The nearest rotation is I (Frobenius distance √3.25); the
  // reference negates column 3 and returns diag(-1, 1, -1) (distance √9.25) — the
  // recorded reference defect of SPEC §3.6.
  const arma::mat P = mr::ProjectToSO3(arma::diagmat(arma::vec{-0.5, 1, 2}));
  MR_REQUIRE_APPROX(P, arma::mat(3, 3, arma::fill::eye), 1e-12);
  REQUIRE(arma::det(P) == Approx(1.0));
}

TEST_CASE("DistanceToSO3 / DistanceToSE3 / TestIfSO3 / TestIfSE3: docstring examples",
          "[rigid_body][DistanceToSO3][DistanceToSE3][TestIfSO3][TestIfSE3]") {
  const arma::mat m3 = {{1.0, 0.0, 0.0}, {0.0, 0.1, -0.95}, {0.0, 1.0, 0.1}};
  REQUIRE(mr::DistanceToSO3(m3) == Approx(0.08835).margin(1e-5));
  REQUIRE_FALSE(mr::TestIfSO3(m3));
  const arma::mat m4 = {{1.0, 0.0, 0.0, 1.2},
                        {0.0, 0.1, -0.95, 1.5},
                        {0.0, 1.0, 0.1, -0.9},
                        {0.0, 0.0, 0.1, 0.98}};
  REQUIRE(mr::DistanceToSE3(m4) == Approx(0.134931).margin(1e-6));
  REQUIRE_FALSE(mr::TestIfSE3(m4));
  REQUIRE(mr::TestIfSO3(arma::mat(3, 3, arma::fill::eye)));
  REQUIRE(mr::TestIfSE3(arma::mat(4, 4, arma::fill::eye)));
  // det ≤ 0: the reference's large number.
  REQUIRE(mr::DistanceToSO3(-arma::mat(3, 3, arma::fill::eye)) == 1e9);
  arma::mat refl(4, 4, arma::fill::eye);
  refl(2, 2) = -1.0;
  REQUIRE(mr::DistanceToSE3(refl) == 1e9);
}

TEST_CASE("DistanceToSO3 uses the Frobenius norm, not the 2-norm", "[rigid_body][DistanceToSO3]") {
  // mat = diag(2, 2, 1): matᵀmat − I = diag(3, 3, 0), whose Frobenius norm is 3√2 ≈ 4.2426
  // and whose 2-norm (largest singular value) is 3.
  const arma::mat m = arma::diagmat(arma::vec{2, 2, 1});
  REQUIRE(mr::DistanceToSO3(m) == Approx(3.0 * std::sqrt(2.0)).epsilon(1e-12));
  arma::mat T(4, 4, arma::fill::eye);
  T.submat(0, 0, 2, 2) = m;
  REQUIRE(mr::DistanceToSE3(T) == Approx(3.0 * std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("ad: docstring example", "[rigid_body][ad]") {
  MR_REQUIRE_APPROX(mr::ad(arma::vec{1, 2, 3, 4, 5, 6}),
                    (arma::mat{{0, -3, 2, 0, 0, 0},
                               {3, 0, -1, 0, 0, 0},
                               {-2, 1, 0, 0, 0, 0},
                               {0, -6, 5, 0, -3, 2},
                               {6, 0, -4, 3, 0, -1},
                               {-5, 4, 0, -2, 1, 0}}),
                    kTol);
}

TEST_CASE("MatrixExp6: a subnormal rotation whose v/‖ω‖ is finite but too large is finite",
          "[rigid_body][MatrixExp6][edge]") {
  // ‖ω‖ subnormal: v/‖ω‖ ≈ 1e308 is finite, but ω̂ × v̂ overflows; found by fuzz_diff in
  // ScrewTrajectory. The near-prismatic form gives p = v to rounding.
  const double wx = 1.151649555672673e-309, wz = 1.03515625e-311;
  const arma::vec3 v{-0.0517578125, 0.02587890625, 0.20703125};
  const arma::mat se3{{0, -wz, 0, v(0)}, {wz, 0, -wx, v(1)}, {0, wx, 0, v(2)}, {0, 0, 0, 0}};
  const arma::mat got = mr::MatrixExp6(se3);
  INFO("actual:\n" << mr_test::show(got));
  REQUIRE(got.is_finite());
  for (int i = 0; i < 3; ++i) CHECK(std::abs(got(i, 3) - v(i)) < 1e-15);
  arma::mat a(4, 4, arma::fill::eye), b(4, 4, arma::fill::eye);
  a(1, 2) = 2.2250738585072009e-308;
  a(0, 3) = 1;
  a(2, 3) = 1;
  b(1, 0) = 1e-310;
  b(0, 1) = -1e-310;
  b(0, 3) = 0.5;
  b(1, 3) = 0.25;
  b(2, 3) = 3;
  for (const arma::mat& x : mr::ScrewTrajectory(a, b, 1.0, 5, 5)) CHECK(x.is_finite());
}

TEST_CASE("MatrixExp6: ω tiny next to v (v/‖ω‖ overflows) is finite, as the reference",
          "[rigid_body][MatrixExp6][edge]") {
  // SPEC §6 rule 4. Expected values computed by the reference modern_robotics 1.1.1.
  const arma::mat sub{{0, -1e-310, 0, 1}, {1e-310, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  const arma::mat sub_want{{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const arma::mat got = mr::MatrixExp6(sub);
  INFO("actual:\n" << mr_test::show(got));
  REQUIRE(mr_test::approx_equal(got, sub_want, 1e-12, 1e-12));
  // A normal rotation angle (0.1 rad) with v/θ beyond the largest double.
  const arma::mat big{{0, -0.1, 0, 1e308}, {0.1, 0, 0, 2e307}, {0, 0, 0, -3e307}, {0, 0, 0, 0}};
  const arma::mat big_want{
      {0.9950041652780258, -0.09983341664682815, 0.0, 9.883424970243331e307},
      {0.09983341664682815, 0.9950041652780258, 0.0, 2.4962518051339807e307},
      {0, 0, 1, -3e307},
      {0, 0, 0, 1}};
  const arma::mat got_big = mr::MatrixExp6(big);
  INFO("actual:\n" << mr_test::show(got_big));
  REQUIRE(mr_test::approx_equal(got_big, big_want, 1e-12, 1e-12));
  // An axis off the coordinate axes: MatrixExp6(VecTose3(S θ)), S = (6e-306, 0, 8e-306,
  // 0, 1e4, 0), θ = 1e303 (rotation angle 0.01).
  const arma::mat off = mr::VecTose3(arma::vec{6e-306, 0, 8e-306, 0, 1e4, 0} * 1e303);
  const arma::mat off_want{
      {0.9999680002666658, -0.007999866667333332, 2.3999800000673588e-05, -3.999966666778931e304},
      {0.007999866667333332, 0.9999500004166653, -0.005999900000499998, 9.999833334166665e306},
      {2.3999800000673588e-05, 0.005999900000499998, 0.9999820001499995, 2.9999750000841985e304},
      {0, 0, 0, 1}};
  const arma::mat got_off = mr::MatrixExp6(off);
  INFO("actual:\n" << mr_test::show(got_off));
  REQUIRE(mr_test::approx_equal(got_off, off_want, 1e-12, 1e-12));
}
