// The Paden–Kahan subproblems and mr::AnalyticIkSolver (docs/SPEC.md §11): exact, zero-,
// one- and two-solution, continuum and least-squares cases of each subproblem; every
// solution of a UR5, a PUMA-type, a KUKA-type arm and random chains of each family built by
// construction satisfies FK, the θ the target came from is among them, singular and
// unreachable targets, limits, ordering, dedupe and every error.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "modern_robotics/analytic_ik.hpp"
#include "modern_robotics/modern_robotics.hpp"

namespace {

const double kPi = 3.14159265358979323846;
const double kInf = std::numeric_limits<double>::infinity();

arma::vec v3(double x, double y, double z) { return arma::vec{x, y, z}; }

// Rot(ω, q, θ) p by Rodrigues (Eq. 3.51), independent of the library.
arma::vec rot(const arma::vec& w0, const arma::vec& q, double t, const arma::vec& p) {
  const arma::vec w = arma::normalise(w0);
  const arma::vec u = p - q;
  return q + u * std::cos(t) + arma::cross(w, u) * std::sin(t) +
         w * arma::dot(w, u) * (1.0 - std::cos(t));
}

double ang_diff(double a, double b) { return std::fabs(std::remainder(a - b, 2.0 * kPi)); }

// A revolute screw (ω, −ω × q).
arma::vec screw(const arma::vec& w0, const arma::vec& q) {
  const arma::vec w = arma::normalise(w0);
  return arma::join_cols(w, -arma::cross(w, q));
}

struct Arm {
  arma::mat M, S;
};

Arm ur5() {
  const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
  Arm a;
  a.M = {{-1, 0, 0, L1 + L2}, {0, 0, 1, W1 + W2}, {0, 1, 0, H1 - H2}, {0, 0, 0, 1}};
  a.S = arma::mat{{0, 0, 1, 0, 0, 0},
                  {0, 1, 0, -H1, 0, 0},
                  {0, 1, 0, -H1, 0, L1},
                  {0, 1, 0, -H1, 0, L1 + L2},
                  {0, 0, -1, -W1, L1 + L2, 0},
                  {0, 1, 0, H2 - H1, 0, L1 + L2}}
            .t();
  return a;
}

// PUMA-type: axis 1 vertical, axis 2 horizontal meeting it, 2 ∥ 3, a spherical wrist.
Arm puma() {
  Arm a;
  const double h = 0.67, a2 = 0.43, a3 = 0.02, d4 = 0.43;
  a.S = arma::join_rows(
      arma::join_rows(screw(v3(0, 0, 1), v3(0, 0, 0)), screw(v3(0, 1, 0), v3(0, 0, h)),
                      screw(v3(0, 1, 0), v3(a2, 0, h))),
      arma::join_rows(screw(v3(0, 0, 1), v3(a2 + a3, 0, 0)),
                      screw(v3(0, 1, 0), v3(a2 + a3, 0, h - d4)),
                      screw(v3(0, 0, 1), v3(a2 + a3, 0, 0))));
  a.M = {{1, 0, 0, a2 + a3}, {0, 1, 0, 0}, {0, 0, 1, h - d4 - 0.06}, {0, 0, 0, 1}};
  return a;
}

// KUKA-type: offset shoulder (axis 2 does not meet axis 1), 2 ∥ 3, spherical wrist.
Arm kuka() {
  Arm a;
  const double d1 = 0.4, a1 = 0.025, a2 = 0.455, a3 = 0.035, d4 = 0.42, d6 = 0.08;
  const double z3 = d1 + a2;
  a.S = arma::join_rows(
      arma::join_rows(screw(v3(0, 0, -1), v3(0, 0, 0)), screw(v3(0, 1, 0), v3(a1, 0, d1)),
                      screw(v3(0, 1, 0), v3(a1, 0, z3))),
      arma::join_rows(screw(v3(-1, 0, 0), v3(0, 0, z3 + a3)),
                      screw(v3(0, 1, 0), v3(a1 + d4, 0, z3 + a3)),
                      screw(v3(-1, 0, 0), v3(0, 0, z3 + a3))));
  a.M = {{0, 0, -1, a1 + d4 + d6}, {0, 1, 0, 0}, {1, 0, 0, z3 + a3}, {0, 0, 0, 1}};
  return a;
}

arma::vec rand_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  return arma::normalise(v3(n(g), n(g), n(g)));
}
arma::vec rand_point(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  return v3(u(g), u(g), u(g));
}
arma::mat rand_pose(std::mt19937_64& g) {
  const arma::vec w = rand_unit(g);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  const arma::vec s = arma::join_cols(w * u(g), rand_point(g));
  return mr::MatrixExp6(mr::VecTose3(s));
}
arma::vec rand_theta(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  arma::vec t(6);
  for (auto& x : t) x = u(g);
  return t;
}

// A random chain of a family, by construction.
Arm random_arm(std::mt19937_64& g, mr::IkFamily f) {
  arma::mat S(6, 6);
  if (f == mr::IkFamily::ThreeParallelTwoIntersecting) {
    const arma::vec h = rand_unit(g);
    const arma::vec p56 = rand_point(g);
    S.col(0) = screw(rand_unit(g), rand_point(g));
    S.col(1) = screw(h, rand_point(g));
    S.col(2) = screw(-h, rand_point(g));
    S.col(3) = screw(h, rand_point(g));
    S.col(4) = screw(rand_unit(g), p56);
    S.col(5) = screw(rand_unit(g), p56);
  } else {
    const arma::vec pw = rand_point(g);
    if (f == mr::IkFamily::SphericalWristTwoParallel) {
      const arma::vec h = rand_unit(g);
      S.col(0) = screw(rand_unit(g), rand_point(g));
      S.col(1) = screw(h, rand_point(g));
      S.col(2) = screw(-h, rand_point(g));
    } else {
      const arma::vec p12 = rand_point(g);
      S.col(0) = screw(rand_unit(g), p12);
      S.col(1) = screw(rand_unit(g), p12);
      S.col(2) = screw(rand_unit(g), rand_point(g));
    }
    for (int i = 3; i < 6; ++i) S.col(i) = screw(rand_unit(g), pw);
  }
  return {rand_pose(g), S};
}

double fk_err(const Arm& a, const std::array<double, 6>& t, const arma::mat& T) {
  const arma::vec th(const_cast<double*>(t.data()), 6, false, true);
  return arma::abs(mr::FKinSpace(a.M, a.S, th) - T).max();
}

bool contains(const std::vector<mr::AnalyticIkSolution>& sols, const arma::vec& theta,
              double tol) {
  for (const auto& s : sols) {
    bool same = true;
    for (int i = 0; i < 6; ++i) same = same && ang_diff(s.theta[i], theta(i)) <= tol;
    if (same) return true;
  }
  return false;
}

// Every exact solution satisfies FK and θ is among them; with `all_exact` (a pose every
// branch of which is reachable) so is every solution.
// Returns whether every solution was exact (every branch reachable); `expect_eight`: then
// there are 8 (a generic pose).
bool check_all(const Arm& a, const mr::AnalyticIkSolver& solver, const arma::vec& theta,
               bool expect_eight, bool all_exact = true) {
  const arma::mat T = mr::FKinSpace(a.M, a.S, theta);
  const auto sols = solver.solve(T);
  INFO("theta = " << theta.t() << "family " << mr::IkFamilyName(solver.family()));
  REQUIRE(!sols.empty());
  REQUIRE(sols.size() <= 8);
  std::vector<mr::AnalyticIkSolution> exact;
  for (const auto& s : sols) {
    if (all_exact) CHECK(s.exact);
    if (s.exact) {
      CHECK(fk_err(a, s.theta, T) <= 1e-9);
      exact.push_back(s);
    } else {
      CHECK(fk_err(a, s.theta, T) > 1e-9);
    }
  }
  CHECK(contains(exact, theta, 1e-7));
  if (expect_eight && exact.size() == sols.size()) CHECK(sols.size() == 8);
  // Deduplicated: no two agree within 1e-9 (modulo a turn).
  for (std::size_t i = 0; i < sols.size(); ++i)
    for (std::size_t j = i + 1; j < sols.size(); ++j) {
      double m = 0.0;
      for (int k = 0; k < 6; ++k) m = std::max(m, ang_diff(sols[i].theta[k], sols[j].theta[k]));
      CHECK(m > 1e-9);
    }
  return exact.size() == sols.size();
}

arma::vec infs(double s) { return arma::vec(6, arma::fill::value(s * kInf)); }

}  // namespace

// --- the subproblems ---------------------------------------------------------------------

TEST_CASE("Subproblem1: exact, least squares, continuum", "[analytic_ik][subproblem]") {
  const arma::vec w = v3(0, 0, 2), q = v3(1, 1, 0), p = v3(2, 1, 0.3);
  for (double t : {0.0, 0.7, -2.5, kPi, 3.0}) {
    const auto r = mr::Subproblem1(w, q, p, rot(w, q, t, p));
    REQUIRE(r.count == 1);
    CHECK(r.exact);
    CHECK_FALSE(r.continuum);
    CHECK(ang_diff(r.theta[0], t) < 1e-12);
    CHECK(r.theta[0] > -kPi);
    CHECK(r.theta[0] <= kPi);
  }
  // Least squares: the target off the circle; the answer minimises the residual.
  const arma::vec target = v3(1, 3, 1.0);
  const auto r = mr::Subproblem1(w, q, p, target);
  CHECK_FALSE(r.exact);
  const double best = arma::norm(rot(w, q, r.theta[0], p) - target);
  for (int k = 0; k < 3600; ++k)
    CHECK(best <= arma::norm(rot(w, q, -kPi + k * kPi / 1800, p) - target) + 1e-12);
  CHECK(ang_diff(r.theta[0], kPi / 2) < 1e-12);
  // p on the axis: continuum, θ = 0.
  const auto c = mr::Subproblem1(w, q, v3(1, 1, 5), v3(1, 1, 5));
  CHECK(c.continuum);
  CHECK(c.exact);
  CHECK(c.theta[0] == 0.0);
}

TEST_CASE("Subproblem2: two, one (double root), least squares, continuum",
          "[analytic_ik][subproblem]") {
  const arma::vec w1 = v3(0, 0, 1), w2 = v3(0, 1, 0), q = v3(0.5, -1, 2);
  const arma::vec p = q + v3(1, 0.2, 0.3);
  const double t1 = 0.8, t2 = -1.3;
  const arma::vec target = rot(w1, q, t1, rot(w2, q, t2, p));
  const auto r = mr::Subproblem2(w1, w2, q, p, target);
  REQUIRE(r.count == 2);
  CHECK(r.exact);
  bool found = false;
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(arma::norm(rot(w1, q, r.theta[k][0], rot(w2, q, r.theta[k][1], p)) - target) < 1e-12);
    found = found || (ang_diff(r.theta[k][0], t1) < 1e-12 && ang_diff(r.theta[k][1], t2) < 1e-12);
  }
  CHECK(found);
  // One: p on axis 1's plane so the circles touch (p ⊥ ... ): p along w1 rotated onto w2's
  // circle tangentially; a target reached only with γ = 0.
  {
    const arma::vec pp = q + v3(1, 0, 0);  // u ⊥ w2, u ⊥ w1
    const arma::vec tt = q + v3(0, 0, 1);  // reached by θ2 = −π/2, θ1 anything: γ = 0
    const auto r1 = mr::Subproblem2(w1, w2, q, pp, tt);
    CHECK(r1.count == 1);
    CHECK(r1.exact);
    CHECK(r1.continuum);  // c lies on axis 1
  }
  // None exactly: ‖target − q‖ ≠ ‖p − q‖: least squares, not exact.
  const auto ls = mr::Subproblem2(w1, w2, q, p, q + 3.0 * (target - q));
  CHECK(ls.count >= 1);
  CHECK_FALSE(ls.exact);
  // Far off the reachable sphere cap: γ² < 0, one pair.
  // γ² < 0 (α² + β² > ‖u‖²): one pair, the least-squares answer.
  const auto none = mr::Subproblem2(w1, w2, q, q + v3(0.6, 0.8, 0), q + v3(0.6, 0, 0.8));
  CHECK(none.count == 1);
  CHECK_FALSE(none.exact);
}

TEST_CASE("Subproblem3: two, one, none (least squares), continuum", "[analytic_ik][subproblem]") {
  const arma::vec w = v3(1, 1, 0), q = v3(0, 0, 1), p = v3(1, -1, 1.5), target = v3(2, 0, 0);
  const double t = 1.1;
  const double delta = arma::norm(rot(w, q, t, p) - target);
  const auto r = mr::Subproblem3(w, q, p, target, delta);
  REQUIRE(r.count == 2);
  CHECK(r.exact);
  CHECK((ang_diff(r.theta[0], t) < 1e-10 || ang_diff(r.theta[1], t) < 1e-10));
  for (std::size_t k = 0; k < 2; ++k)
    CHECK(std::fabs(arma::norm(rot(w, q, r.theta[k], p) - target) - delta) < 1e-12);
  // The largest distance: one (a double root).
  double dmax = 0.0, dmin = 1e9;
  for (int k = 0; k < 20000; ++k) {
    const double d = arma::norm(rot(w, q, -kPi + k * kPi / 10000, p) - target);
    dmax = std::max(dmax, d);
    dmin = std::min(dmin, d);
  }
  // None: δ beyond the farthest point → least squares (the farthest point).
  const auto ls = mr::Subproblem3(w, q, p, target, dmax + 1.0);
  REQUIRE(ls.count == 1);
  CHECK_FALSE(ls.exact);
  const double got = std::fabs(arma::norm(rot(w, q, ls.theta[0], p) - target) - (dmax + 1.0));
  CHECK(got <= 1.0 + 1e-6);
  // The least-squares answer minimises |‖Rot p − target‖ − δ| against a fine scan.
  for (double dl : {dmax + 1.0, 0.5 * dmin}) {
    const auto r2 = mr::Subproblem3(w, q, p, target, dl);
    const double res = std::fabs(arma::norm(rot(w, q, r2.theta[0], p) - target) - dl);
    for (int k = 0; k < 3600; ++k)
      CHECK(res <= std::fabs(arma::norm(rot(w, q, -kPi + k * kPi / 1800, p) - target) - dl) + 1e-12);
  }
  const auto ls2 = mr::Subproblem3(w, q, p, target, 0.5 * dmin);
  REQUIRE(ls2.count == 1);
  CHECK_FALSE(ls2.exact);
  CHECK(std::fabs(arma::norm(rot(w, q, ls2.theta[0], p) - target) - 0.5 * dmin) <=
        0.5 * dmin + 1e-6);
  // Target on q: continuum.
  const auto c = mr::Subproblem3(w, q, p, q, arma::norm(p - q));
  CHECK(c.continuum);
  CHECK(c.exact);
  CHECK(mr::Subproblem3(w, q, p, target, 0.0).count >= 1);
}

TEST_CASE("Subproblem4: two, one (double root), none (least squares), continuum",
          "[analytic_ik][subproblem]") {
  const arma::vec w = v3(0, 0, 1), q = v3(1, 0, 0), h = v3(0, 2, 0), p = v3(2, 0, 0.5);
  // hᵀRot p = sin θ (unit h): d = 0.5 → θ = π/6, 5π/6.
  const auto r = mr::Subproblem4(w, q, h, p, 0.5);
  REQUIRE(r.count == 2);
  CHECK(r.exact);
  CHECK(ang_diff(std::min(r.theta[0], r.theta[1]), kPi / 6) < 1e-12);
  CHECK(ang_diff(std::max(r.theta[0], r.theta[1]), 5 * kPi / 6) < 1e-12);
  const auto one = mr::Subproblem4(w, q, h, p, 1.0);
  REQUIRE(one.count == 1);
  CHECK(one.exact);
  CHECK(ang_diff(one.theta[0], kPi / 2) < 1e-7);
  const auto ls = mr::Subproblem4(w, q, h, p, -3.0);
  REQUIRE(ls.count == 1);
  CHECK_FALSE(ls.exact);
  CHECK(ang_diff(ls.theta[0], -kPi / 2) < 1e-12);  // the minimiser of |sin θ + 3|
  const arma::vec hu = arma::normalise(h);
  const double res = std::fabs(arma::dot(hu, rot(w, q, ls.theta[0], p)) + 3.0);
  for (int k = 0; k < 3600; ++k)
    CHECK(res <= std::fabs(arma::dot(hu, rot(w, q, -kPi + k * kPi / 1800, p)) + 3.0) + 1e-12);
  // A general axis and direction: two exact roots.
  const arma::vec w2 = v3(0.3, -0.4, 0.8), q2 = v3(0.1, 0.2, -0.3), h2 = v3(-0.5, 0.6, 0.2);
  const arma::vec p2 = v3(1.0, -0.7, 0.4);
  const double d2 = arma::dot(arma::normalise(h2), rot(w2, q2, 2.2, p2));
  const auto g2 = mr::Subproblem4(w2, q2, h2, p2, d2);
  REQUIRE(g2.count == 2);
  CHECK(g2.exact);
  CHECK((ang_diff(g2.theta[0], 2.2) < 1e-10 || ang_diff(g2.theta[1], 2.2) < 1e-10));
  // h ∥ ω: the height does not depend on θ.
  const auto c = mr::Subproblem4(w, q, v3(0, 0, 1), p, 0.5);
  CHECK(c.continuum);
  CHECK(c.exact);
  CHECK_FALSE(mr::Subproblem4(w, q, v3(0, 0, 1), p, 0.7).exact);
}

TEST_CASE("Subproblems: errors", "[analytic_ik][subproblem][errors]") {
  const arma::vec a = v3(0, 0, 1), b = v3(1, 0, 0), z = v3(0, 0, 0);
  const arma::vec two{1.0, 2.0}, nan = v3(0, std::nan(""), 1);
  CHECK_THROWS_AS(mr::Subproblem1(two, a, a, a), mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::Subproblem1(a, a, a, two), mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::Subproblem1(z, a, a, a), mr::invalid_value);
  CHECK_THROWS_AS(mr::Subproblem1(a, nan, a, a), mr::invalid_value);
  CHECK_THROWS_WITH(mr::Subproblem1(z, a, a, a), Catch::StartsWith("Subproblem1: "));
  CHECK_THROWS_AS(mr::Subproblem2(a, b, a, a, two), mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::Subproblem2(a, 2.0 * a, a, b, b), mr::invalid_value);
  CHECK_THROWS_AS(mr::Subproblem2(a, z, a, b, b), mr::invalid_value);
  CHECK_THROWS_AS(mr::Subproblem2(a, b, a, nan, b), mr::invalid_value);
  CHECK_THROWS_WITH(mr::Subproblem2(a, -a, a, b, b), Catch::StartsWith("Subproblem2: "));
  CHECK_THROWS_AS(mr::Subproblem3(a, a, a, two, 1.0), mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::Subproblem3(a, a, b, a, -1.0), mr::invalid_value);
  CHECK_THROWS_AS(mr::Subproblem3(a, a, b, a, std::nan("")), mr::invalid_value);
  CHECK_THROWS_AS(mr::Subproblem3(z, a, b, a, 1.0), mr::invalid_value);
  CHECK_THROWS_WITH(mr::Subproblem3(a, a, b, a, -1.0), Catch::StartsWith("Subproblem3: "));
  CHECK_THROWS_AS(mr::Subproblem4(a, a, two, b, 1.0), mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::Subproblem4(a, a, z, b, 1.0), mr::invalid_value);
  CHECK_THROWS_AS(mr::Subproblem4(a, a, b, b, kInf), mr::invalid_value);
  CHECK_THROWS_AS(mr::Subproblem4(a, nan, b, b, 1.0), mr::invalid_value);
  CHECK_THROWS_WITH(mr::Subproblem4(a, a, z, b, 1.0), Catch::StartsWith("Subproblem4: "));
}

// --- the solver --------------------------------------------------------------------------

TEST_CASE("AnalyticIkSolver: UR5, every solution of random poses", "[analytic_ik][solver]") {
  const Arm a = ur5();
  const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
  CHECK(solver.family() == mr::IkFamily::ThreeParallelTwoIntersecting);
  CHECK(std::string(mr::IkFamilyName(solver.family())) == "three_parallel_two_intersecting");
  CHECK(solver.dof() == 6);
  CHECK(solver.options().detection_tolerance == 1e-6);
  std::mt19937_64 g(1);
  // Some random poses put the elbow out of reach on some branches (least squares there);
  // when every branch is reachable there are 8 solutions, and most poses are such.
  int all = 0;
  for (int k = 0; k < 200; ++k) all += check_all(a, solver, rand_theta(g), true, false);
  CHECK(all >= 100);
}

TEST_CASE("AnalyticIkSolver: PUMA- and KUKA-type arms", "[analytic_ik][solver]") {
  std::mt19937_64 g(2);
  // A PUMA without shoulder offset reaches every branch; the KUKA's offset shoulder puts the
  // wrist centre out of reach of the flipped shoulder for some poses (least squares there).
  const Arm p = puma(), k = kuka();
  const mr::AnalyticIkSolver sp(mr::IkForm::Space, p.M, p.S, infs(-1), infs(1));
  const mr::AnalyticIkSolver sk(mr::IkForm::Space, k.M, k.S, infs(-1), infs(1));
  CHECK(sp.family() == mr::IkFamily::SphericalWristTwoParallel);
  CHECK(sk.family() == mr::IkFamily::SphericalWristTwoParallel);
  for (int i = 0; i < 200; ++i) check_all(p, sp, rand_theta(g), true);
  int all = 0;
  for (int i = 0; i < 200; ++i) all += check_all(k, sk, rand_theta(g), true, false);
  CHECK(all >= 50);
}

TEST_CASE("AnalyticIkSolver: random chains of each family, space and body form",
          "[analytic_ik][solver]") {
  std::mt19937_64 g(3);
  for (mr::IkFamily f :
       {mr::IkFamily::SphericalWristTwoParallel, mr::IkFamily::SphericalWristTwoIntersecting,
        mr::IkFamily::ThreeParallelTwoIntersecting}) {
    for (int c = 0; c < 20; ++c) {
      const Arm a = random_arm(g, f);
      const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
      REQUIRE(solver.family() == f);
      const arma::mat B = mr::Adjoint(mr::TransInv(a.M)) * a.S;
      const mr::AnalyticIkSolver body(mr::IkForm::Body, a.M, B, infs(-1), infs(1));
      REQUIRE(body.family() == f);
      for (int k = 0; k < 10; ++k) {
        const arma::vec theta = rand_theta(g);
        check_all(a, solver, theta, false, false);
        const arma::mat T = mr::FKinSpace(a.M, a.S, theta);
        const auto sb = body.solve(T);
        const auto ss = solver.solve(T);
        for (const auto& x : sb) {
          if (!x.exact) continue;
          CHECK(fk_err(a, x.theta, T) <= 1e-9);
          CHECK(contains(ss, arma::vec(std::vector<double>(x.theta.begin(), x.theta.end())), 1e-7));
        }
      }
    }
  }
}

TEST_CASE("AnalyticIkSolver: singular poses give continuum-flagged solutions",
          "[analytic_ik][solver]") {
  std::mt19937_64 g(4);
  for (const Arm& a : {ur5(), puma()}) {
    const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
    for (int k = 0; k < 20; ++k) {
      arma::vec theta = rand_theta(g);
      theta(4) = 0.0;
      const arma::mat T = mr::FKinSpace(a.M, a.S, theta);
      const auto sols = solver.solve(T);
      INFO("theta = " << theta.t());
      REQUIRE(!sols.empty());
      bool any_cont = false;
      // On a spherical wrist the free θ₄ = 0 is always on the continuum; on the UR the
      // free θ₆ = 0 may lie off the elbow's reachable arc (least squares there), while the
      // reference's θ₆ (below) is on it.
      const bool wrist = solver.family() != mr::IkFamily::ThreeParallelTwoIntersecting;
      for (const auto& s : sols) {
        any_cont = any_cont || (s.continuum && (s.exact || !wrist));
        if (s.exact) CHECK(fk_err(a, s.theta, T) <= 1e-9);
      }
      CHECK(any_cont);
      // With the reference the free angle is the reference's: θ itself comes back first.
      mr::AnalyticIkQuery query;
      query.reference = theta;
      const auto near = solver.solve(T, query);
      REQUIRE(!near.empty());
      double m = 0.0;
      for (int i = 0; i < 6; ++i) m = std::max(m, std::fabs(near[0].theta[i] - theta(i)));
      CHECK(m < 1e-7);
      CHECK(near[0].exact);
      CHECK(near[0].continuum);
    }
  }
}

TEST_CASE("AnalyticIkSolver: unreachable targets give least-squares answers",
          "[analytic_ik][solver]") {
  const Arm a = ur5();
  const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
  arma::mat T = a.M;
  T(0, 3) = 5.0;
  const auto sols = solver.solve(T);
  REQUIRE(!sols.empty());
  for (const auto& s : sols) CHECK_FALSE(s.exact);
  const auto one = mr::IKinAnalytic(a.S, a.M, T);
  CHECK(one.size() == sols.size());
}

TEST_CASE("AnalyticIkSolver: limits, wrapping by turns, reference order, filter",
          "[analytic_ik][solver]") {
  const Arm a = ur5();
  std::mt19937_64 g(5);
  arma::vec lo = infs(-1), hi = infs(1);
  lo(0) = 0.0;
  hi(0) = 2 * kPi;  // joint 1 in [0, 2π]: negative angles wrap by a turn
  lo(1) = -1.0;
  hi(1) = 1.0;  // joint 2 in [−1, 1]: some solutions are outside
  const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, lo, hi);
  const mr::AnalyticIkSolver free(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
  for (int k = 0; k < 50; ++k) {
    arma::vec theta = rand_theta(g);
    theta(1) = 0.5;
    const arma::mat T = mr::FKinSpace(a.M, a.S, theta);
    const auto sols = solver.solve(T);
    REQUIRE(sols.size() == free.solve(T).size());
    for (const auto& s : sols) {
      CHECK(s.theta[0] >= 0.0);
      CHECK(s.theta[0] <= 2 * kPi);
      CHECK(s.within_limits == (s.theta[1] >= -1.0 && s.theta[1] <= 1.0));
      if (s.exact) CHECK(fk_err(a, s.theta, T) <= 1e-9);
    }
    mr::AnalyticIkQuery query;
    arma::vec ref(6);
    for (arma::uword i = 0; i < 6; ++i) ref(i) = theta(i);
    if (ref(0) < 0) ref(0) += 2 * kPi;
    query.reference = ref;
    const auto sorted = solver.solve(T, query);
    REQUIRE(sorted.size() == sols.size());
    for (int i = 0; i < 6; ++i) CHECK(std::fabs(sorted[0].theta[i] - ref(i)) < 1e-7);
    double prev = -1.0;
    for (const auto& s : sorted) {
      double d = 0.0;
      for (int i = 0; i < 6; ++i) d += (s.theta[i] - ref(i)) * (s.theta[i] - ref(i));
      CHECK(d >= prev);
      prev = d;
    }
    query.within_limits_only = true;
    const auto inside = solver.solve(T, query);
    std::size_t expected = 0;
    for (const auto& s : sols) expected += s.within_limits ? 1 : 0;
    CHECK(inside.size() == expected);
    CHECK(inside.size() >= 1);
    for (const auto& s : inside) CHECK(s.within_limits);
  }
  // Wide limits: the admissible value nearest the reference (two turns away).
  arma::vec wl = infs(-1), wh = infs(1);
  wl(2) = -5 * kPi;
  wh(2) = 5 * kPi;
  const mr::AnalyticIkSolver wide(mr::IkForm::Space, a.M, a.S, wl, wh);
  const arma::vec theta{0.1, -0.4, 0.7, 0.2, 1.0, -0.3};
  mr::AnalyticIkQuery query;
  arma::vec ref = theta;
  ref(2) += 4 * kPi;
  query.reference = ref;
  const auto sols = wide.solve(mr::FKinSpace(a.M, a.S, theta), query);
  REQUIRE(!sols.empty());
  CHECK(std::fabs(sols[0].theta[2] - ref(2)) < 1e-7);
  for (const auto& s : sols) CHECK(s.within_limits);
  // Output vector replaced, no allocation needed once it holds 8.
  std::vector<mr::AnalyticIkSolution> out(3);
  out.reserve(8);
  wide.solve(mr::FKinSpace(a.M, a.S, theta), out);
  CHECK(out.size() == 8);
}

TEST_CASE("AnalyticIkSolver: the joint value is θ̂/‖ω‖ for a non-unit axis",
          "[analytic_ik][solver]") {
  Arm a = ur5();
  a.S.col(2) *= 2.0;  // joint 3 turns twice as fast; its turn is π
  const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
  const arma::vec theta{0.3, -0.5, 0.6, 0.1, 0.8, -1.2};
  const arma::mat T = mr::FKinSpace(a.M, a.S, theta);
  const auto sols = solver.solve(T);
  CHECK(sols.size() == 8);
  for (const auto& s : sols) {
    CHECK(fk_err(a, s.theta, T) <= 1e-9);
    CHECK(std::fabs(s.theta[2]) <= kPi / 2 + 1e-12);
  }
  CHECK(contains(sols, theta, 1e-7));
}

TEST_CASE("AnalyticIkSolver: from a Robot, copy and move", "[analytic_ik][solver]") {
  const Arm a = ur5();
  mr::Robot robot;
  robot.M = a.M;
  robot.Slist = a.S;
  robot.lower = infs(-1);
  robot.upper = infs(1);
  const mr::AnalyticIkSolver s1(robot);
  mr::AnalyticIkSolver s2 = s1;
  mr::AnalyticIkSolver s3 = std::move(s2);
  const arma::mat T = mr::FKinSpace(a.M, a.S, arma::vec{0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  CHECK(s3.solve(T).size() == s1.solve(T).size());
  static_assert(std::is_nothrow_move_constructible_v<mr::AnalyticIkSolver>);
}

TEST_CASE("AnalyticIkSolver: errors", "[analytic_ik][solver][errors]") {
  const Arm a = ur5();
  const arma::vec lo = infs(-1), hi = infs(1);
  using mr::IkForm;
  CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, arma::eye(3, 3), a.S, lo, hi),
                  mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, a.M, a.S.rows(0, 4), lo, hi),
                  mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, a.M, a.S, arma::vec(5), hi),
                  mr::dimension_mismatch);
  CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, a.M, a.S, lo, arma::vec(7)),
                  mr::dimension_mismatch);
  arma::mat Mn = a.M;
  Mn(0, 0) = std::nan("");
  CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, Mn, a.S, lo, hi), mr::invalid_value);
  arma::mat Sn = a.S;
  Sn(3, 2) = kInf;
  CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, a.M, Sn, lo, hi), mr::invalid_value);
  arma::vec bad = lo;
  bad(1) = std::nan("");
  CHECK_THROWS_WITH(mr::AnalyticIkSolver(IkForm::Space, a.M, a.S, bad, hi),
                    "AnalyticIkSolver::new: joint 1: a limit is NaN");
  arma::vec l2(6, arma::fill::value(1.0)), h2(6, arma::fill::zeros);
  CHECK_THROWS_WITH(mr::AnalyticIkSolver(IkForm::Space, a.M, a.S, l2, h2),
                    "AnalyticIkSolver::new: joint 0: lower = 1 > upper = 0");
  CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, a.M, a.S, infs(1), infs(1)),
                  mr::invalid_value);
  for (double tau : {0.0, -1.0, 0.02, std::nan("")}) {
    mr::AnalyticIkOptions o;
    o.detection_tolerance = tau;
    CHECK_THROWS_AS(mr::AnalyticIkSolver(IkForm::Space, a.M, a.S, lo, hi, o), mr::invalid_value);
  }
  arma::mat Sp = a.S;
  Sp(5, 0) = 0.1;  // pitch
  CHECK_THROWS_WITH(mr::AnalyticIkSolver(IkForm::Space, a.M, Sp, lo, hi),
                    Catch::StartsWith("AnalyticIkSolver::new: joint 1 has pitch"));
  arma::mat Spr = a.S;
  Spr.col(0) = arma::vec{0, 0, 0, 1, 0, 0};
  CHECK_THROWS_WITH(mr::AnalyticIkSolver(IkForm::Space, a.M, Spr, lo, hi),
                    Catch::Contains("is not revolute"));
  CHECK_THROWS_WITH(
      mr::AnalyticIkSolver(IkForm::Space, a.M, a.S.cols(0, 4), lo.head(5), hi.head(5)),
      Catch::Contains("has 5 joints"));
  // An uncovered chain: random axes.
  std::mt19937_64 g(6);
  arma::mat Sr(6, 6);
  for (int i = 0; i < 6; ++i) Sr.col(i) = screw(rand_unit(g), rand_point(g));
  try {
    mr::AnalyticIkSolver(IkForm::Space, a.M, Sr, lo, hi);
    FAIL("no exception");
  } catch (const mr::invalid_value& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("AnalyticIkSolver::new: no analytic family covers the chain (") == 0);
    CHECK(m.find("joints 4–6 do not meet in a point") != std::string::npos);
    CHECK(m.find("joints 2–4 are not parallel") != std::string::npos);
  }
  // solve
  const mr::AnalyticIkSolver s(IkForm::Space, a.M, a.S, lo, hi);
  std::vector<mr::AnalyticIkSolution> out(2);
  CHECK_THROWS_AS(s.solve(arma::eye(3, 3), out), mr::dimension_mismatch);
  mr::AnalyticIkQuery q5;
  q5.reference = arma::vec(5, arma::fill::zeros);
  CHECK_THROWS_AS(s.solve(a.M, out, q5), mr::dimension_mismatch);
  arma::mat Tn = a.M;
  Tn(1, 3) = std::nan("");
  CHECK_THROWS_AS(s.solve(Tn, out), mr::invalid_value);
  mr::AnalyticIkQuery qn;
  qn.reference = arma::vec(6, arma::fill::value(kInf));
  CHECK_THROWS_AS(s.solve(a.M, out, qn), mr::invalid_value);
  arma::mat Tr = a.M;
  Tr(0, 0) = 2.0;
  CHECK_THROWS_WITH(s.solve(Tr, out),
                    Catch::StartsWith("AnalyticIkSolver::solve: T is not a rigid transform"));
  CHECK(out.size() == 2);  // untouched on error
  CHECK_THROWS_WITH(mr::IKinAnalytic(Sr, a.M, a.M), Catch::StartsWith("IKinAnalytic: no analytic family covers the chain"));
  CHECK_THROWS_WITH(mr::IKinAnalytic(a.S, a.M, Tr), Catch::StartsWith("IKinAnalytic: T is not"));
  CHECK_THROWS_AS(mr::IKinAnalytic(a.S.rows(0, 2), a.M, a.M), mr::dimension_mismatch);
}

TEST_CASE("IkSolver: analytic_seeds solves a UR5 without random restarts",
          "[analytic_ik][ik]") {
  const Arm a = ur5();
  arma::vec lo(6, arma::fill::value(-2 * kPi)), hi(6, arma::fill::value(2 * kPi));
  mr::IkOptions o;
  o.analytic_seeds = true;
  o.max_time_s = std::nullopt;
  o.max_iterations = 2000;
  mr::IkSolver solver(mr::IkForm::Space, a.M, a.S, lo, hi, o);
  std::mt19937_64 g(7);
  arma::vec theta(6);
  for (int k = 0; k < 50; ++k) {
    const arma::mat T = mr::FKinSpace(a.M, a.S, rand_theta(g));
    const arma::vec guess = rand_theta(g);
    const mr::IkReport r = solver.solve(T, guess, theta);
    CHECK(r.success);
    CHECK(r.restarts == 0);
  }
  arma::mat Sr(6, 6);
  for (int i = 0; i < 6; ++i) Sr.col(i) = screw(rand_unit(g), rand_point(g));
  CHECK_THROWS_WITH(mr::IkSolver(mr::IkForm::Space, a.M, Sr, lo, hi, o),
                    Catch::Contains(": analytic_seeds: no analytic family covers the chain ("));
}

TEST_CASE("AnalyticIkSolver: a chain off its family within the tolerance is refined to exact",
          "[analytic_ik][solver]") {
  std::mt19937_64 g(8);
  std::uniform_real_distribution<double> u(-1e-8, 1e-8);
  for (const Arm& base : {ur5(), puma()}) {
    Arm a = base;
    for (auto& x : a.S) x += u(g);
    for (arma::uword c = 0; c < 6; ++c) {  // keep ω unit (the joint value stays θ)
      const double n = arma::norm(a.S.col(c).head(3));
      a.S.col(c) /= n;
    }
    const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
    int all = 0;
    for (int k = 0; k < 50; ++k) all += check_all(a, solver, rand_theta(g), true, false);
    CHECK(all >= 25);
  }
  // Joint 4 tilted by 1e-7 rad: parallel to 2 within the default τ, not within 1e-9.
  Arm a = ur5();
  a.S.col(3) = screw(v3(0, 1, 1e-7), v3(0.425 + 0.392, 0, 0.089));
  CHECK(mr::AnalyticIkSolver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1)).family() ==
        mr::IkFamily::ThreeParallelTwoIntersecting);
  mr::AnalyticIkOptions tight;
  tight.detection_tolerance = 1e-9;
  CHECK_THROWS_WITH(mr::AnalyticIkSolver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1), tight),
                    Catch::Contains("joints 2–4 are not parallel"));
}

TEST_CASE("AnalyticIkSolver: exact by construction, refined, or an unreachable branch unrefined",
          "[analytic_ik][solver]") {
  std::mt19937_64 g(21);
  // A chain that fits its family exactly: every branch of a generic reachable pose is exact
  // by construction, and FK agrees.
  {
    const Arm a = ur5();
    const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
    // (a random pose of a UR has unreachable branches: flagged not exact, FK disagrees)
    int all = 0;
    for (int k = 0; k < 20; ++k) all += check_all(a, solver, rand_theta(g), true, false);
    CHECK(all >= 5);
    for (const auto f : {mr::IkFamily::SphericalWristTwoParallel,
                         mr::IkFamily::SphericalWristTwoIntersecting,
                         mr::IkFamily::ThreeParallelTwoIntersecting}) {
      const Arm r = random_arm(g, f);
      const mr::AnalyticIkSolver s(mr::IkForm::Space, r.M, r.S, infs(-1), infs(1));
      for (int k = 0; k < 10; ++k) check_all(r, s, rand_theta(g), false, false);
    }
  }
  // One axis tilted by 1e-8 (within τ, not an exact fit): every solution evaluated and
  // refined to exact.
  {
    Arm a = ur5();
    a.S.col(2) = screw(v3(1e-8, 1, 0), v3(0.425, 0, 0.089));
    const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
    CHECK(solver.family() == mr::IkFamily::ThreeParallelTwoIntersecting);
    int all = 0;
    for (int k = 0; k < 20; ++k) all += check_all(a, solver, rand_theta(g), true, false);
    CHECK(all >= 15);
  }
  // An unreachable target: the branches are least-squares answers, returned as the
  // subproblems gave them (the elbow straight, θ₃ = 0 or π to rounding) and not exact.
  {
    const Arm a = ur5();
    const mr::AnalyticIkSolver solver(mr::IkForm::Space, a.M, a.S, infs(-1), infs(1));
    arma::mat T = a.M;
    T(0, 3) = 1.2;
    const auto sols = solver.solve(T);
    REQUIRE(!sols.empty());
    for (const auto& s : sols) {
      CHECK_FALSE(s.exact);
      CHECK(fk_err(a, s.theta, T) > 1e-6);
      // Unrefined: the elbow stays stretched (θ₃ = 0 or π), as the subproblems left it.
      CHECK(std::fabs(std::sin(s.theta[2])) <= 1e-12);
    }
  }
}

// Nearly parallel axes (‖ω̂₁ × ω̂₂‖ ≈ 1e-9, above the 1e-12 rejection) and p on their common
// point: 1 − (ω̂₁ᵀω̂₂)² cancels to nothing in double, ‖ω̂₁ × ω̂₂‖² does not — every angle is
// finite and in (−π, π] (a fuzzing find: NaN from the cancelled denominator). And a
// subnormal axis is a direction like any other (normalised by division).
TEST_CASE("Subproblem2: nearly parallel axes; Subproblem1: a subnormal axis",
          "[analytic_ik][subproblem]") {
  const arma::vec zero = {0.0, 0.0, 0.0};
  // At 2.5e255 the normalised directions differ from the unit ones in their last bits,
  // enough for 1 − k² to round to exactly 0.
  for (double scale : {1.0, 2.5e255}) {
  const arma::vec w1 = scale * arma::vec{1.0 + 2.7e-9, 1.0, 1.0}, w2 = scale * arma::vec{1.0, 1.0, 1.0};
  for (const arma::vec& target : {arma::vec{0.0, 1.0, 0.0}, arma::vec{0.3, -0.2, 0.9}}) {
    for (const arma::vec& p : {zero, arma::vec{0.5, 0.1, -0.4}}) {
      const auto r = mr::Subproblem2(w1, w2, zero, p, target);
      REQUIRE(r.count >= 1);
      for (std::size_t k = 0; k < r.count; ++k)
        for (double t : r.theta[k]) {
          CHECK(std::isfinite(t));
          CHECK(t > -M_PI - 1e-15);
          CHECK(t <= M_PI);
        }
    }
  }
  }
  const arma::vec tiny = {3.4e-309, 0.0, 0.0};
  const auto r = mr::Subproblem1(tiny, zero, arma::vec{0.0, 1.0, 0.0}, arma::vec{0.0, 0.0, 1.0});
  REQUIRE(r.count == 1);
  CHECK(std::fabs(r.theta[0] - M_PI / 2) <= 1e-12);
  CHECK_FALSE(r.continuum);
}
