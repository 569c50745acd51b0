// Chapter 8 (dynamics of open chains): the reference's docstring examples, values computed
// by running the reference, properties on the UR5 and the Panda, errors.
//
// Where a comment says "computed by the reference", the numbers were produced with the
// pinned reference (modern_robotics 1.1.1, numpy 2.4.6): `make deps-venv`, then
// `.venv/bin/python` running the docstring's own script (or the inputs shown) and printing
// `repr(result.tolist())` — full double precision.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "modern_robotics/modern_robotics.hpp"
#include "mr_test_helpers.hpp"
#include "test_dynamics_robots.hpp"

namespace {

using mr_test::example3;
using mr_test::Robot;

const arma::vec kTheta{0.1, 0.1, 0.1};
const arma::vec kDtheta{0.1, 0.2, 0.3};
const arma::vec kDdtheta{2, 1.5, 1};
const arma::vec kFtip{1, 1, 1, 1, 1, 1};

/// Whether `what` mentions every one of the given words.
bool mentions(const std::string& what, std::initializer_list<const char*> words) {
  for (const char* w : words) {
    if (what.find(w) == std::string::npos) return false;
  }
  return true;
}

/// REQUIRE that f throws exactly E (or a subclass) with a message naming all `words`.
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

/// Deterministic pseudo-random vectors in [lo, hi].
arma::vec random_vec(std::mt19937& rng, arma::uword n, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  arma::vec v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

const Robot& robot_by_index(int i) { return i == 0 ? mr_test::ur5() : mr_test::panda(); }

}  // namespace

// --- docstring examples (core.py) --------------------------------------------------------

TEST_CASE("InverseDynamics: docstring example", "[dynamics][InverseDynamics]") {
  const Robot& r = example3();
  const arma::vec tau =
      mr::InverseDynamics(kTheta, kDtheta, kDdtheta, r.g, kFtip, r.Mlist, r.Glist, r.Slist);
  MR_REQUIRE_APPROX(tau, arma::vec({74.69616155, -33.06766016, -3.23057314}), 1e-6);
}

TEST_CASE("MassMatrix: docstring example", "[dynamics][MassMatrix]") {
  const Robot& r = example3();
  const arma::mat M = mr::MassMatrix(kTheta, r.Mlist, r.Glist, r.Slist);
  const arma::mat expected{{2.25433380e+01, -3.07146754e-01, -7.18426391e-03},
                           {-3.07146754e-01, 1.96850717e+00, 4.32157368e-01},
                           {-7.18426391e-03, 4.32157368e-01, 1.91630858e-01}};
  MR_REQUIRE_APPROX(M, expected, 1e-6);
}

TEST_CASE("VelQuadraticForces: docstring example", "[dynamics][VelQuadraticForces]") {
  const Robot& r = example3();
  const arma::vec c = mr::VelQuadraticForces(kTheta, kDtheta, r.Mlist, r.Glist, r.Slist);
  MR_REQUIRE_APPROX(c, arma::vec({0.26453118, -0.05505157, -0.00689132}), 1e-6);
}

TEST_CASE("GravityForces: docstring example", "[dynamics][GravityForces]") {
  const Robot& r = example3();
  const arma::vec grav = mr::GravityForces(kTheta, r.g, r.Mlist, r.Glist, r.Slist);
  MR_REQUIRE_APPROX(grav, arma::vec({28.40331262, -37.64094817, -5.4415892}), 1e-6);
}

TEST_CASE("EndEffectorForces: docstring example", "[dynamics][EndEffectorForces]") {
  const Robot& r = example3();
  const arma::vec f = mr::EndEffectorForces(kTheta, kFtip, r.Mlist, r.Glist, r.Slist);
  MR_REQUIRE_APPROX(f, arma::vec({1.40954608, 1.85771497, 1.392409}), 1e-6);
}

TEST_CASE("ForwardDynamics: docstring example", "[dynamics][ForwardDynamics]") {
  const Robot& r = example3();
  const arma::vec taulist{0.5, 0.6, 0.7};
  const arma::vec dd =
      mr::ForwardDynamics(kTheta, kDtheta, taulist, r.g, kFtip, r.Mlist, r.Glist, r.Slist);
  MR_REQUIRE_APPROX(dd, arma::vec({-0.97392907, 25.58466784, -32.91499212}), 1e-6);
}

TEST_CASE("EulerStep: docstring example", "[dynamics][EulerStep]") {
  const auto next = mr::EulerStep(kTheta, kDtheta, kDdtheta, 0.1);
  MR_REQUIRE_APPROX(next.first, arma::vec({0.11, 0.12, 0.13}), 1e-12);
  MR_REQUIRE_APPROX(next.second, arma::vec({0.3, 0.35, 0.4}), 1e-12);
}

TEST_CASE("InverseDynamicsTrajectory: docstring example, computed by the reference",
          "[dynamics][InverseDynamicsTrajectory]") {
  // The docstring's script: a quintic JointTrajectory from 0 to (π/2, π/2, π/2) in Tf = 3 s
  // with N = 1000, finite-difference rates and accelerations, Ftipmat all ones.
  const Robot& r = example3();
  const double Tf = 3;
  const int N = 1000;
  const arma::mat thetamat =
      mr::JointTrajectory(arma::vec{0, 0, 0}, arma::vec(3).fill(M_PI / 2), Tf, N, 5);
  arma::mat dthetamat(N, 3, arma::fill::zeros);
  arma::mat ddthetamat(N, 3, arma::fill::zeros);
  const double dt = Tf / (N - 1.0);
  for (int i = 0; i + 1 < N; ++i) {
    dthetamat.row(i + 1) = (thetamat.row(i + 1) - thetamat.row(i)) / dt;
    ddthetamat.row(i + 1) = (dthetamat.row(i + 1) - dthetamat.row(i)) / dt;
  }
  const arma::mat Ftipmat(N, 6, arma::fill::ones);
  const arma::mat taumat = mr::InverseDynamicsTrajectory(thetamat, dthetamat, ddthetamat, r.g,
                                                         Ftipmat, r.Mlist, r.Glist, r.Slist);
  REQUIRE(taumat.n_rows == 1000);
  REQUIRE(taumat.n_cols == 3);
  // Rows 0, 499, 500, 998, 999 computed by the reference (see the file comment).
  const arma::mat expected{{13.229707940000003, -36.26210800000001, -4.1813410000000015},
                           {115.55863434178616, -22.051292147817186, 1.0091611488225605},
                           {115.53462945249684, -21.99557906285909, 1.0249210406191076},
                           {80.93339072978259, -23.22855883624652, 2.4802485221634782},
                           {81.1270092607355, -23.207539252950863, 2.4843270801855706}};
  MR_REQUIRE_APPROX(taumat.rows(arma::uvec{0, 499, 500, 998, 999}), expected, 1e-6);
  // Rows 1 and 2 have joint angles of 1.6e-8 and 1.3e-7 rad: there the reference's
  // MatrixExp6 drops the rotation (it returns R = I when |ωθ| < 1e-6, a reference defect;
  // SPEC §3.3), and the gravity torque's slope (~130 N·m/rad) turns that into errors of up
  // to 2e-5. The exact values below were computed by the same reference script with
  // modern_robotics.core.MatrixExp6 replaced by an exact exponential (mpmath, 50 digits);
  // the reference's own output is within 3e-5 of them.
  const arma::mat exact12{{13.266279774668611, -36.25851441677227, -4.180266783924095},
                          {13.448704691160396, -36.24058967306903, -4.1749086122302215}};
  const arma::mat reference12{{13.26627721014658, -36.25851442713652, -4.180266783813074},
                              {13.44868420162402, -36.24058975623517, -4.174908611363812}};
  MR_REQUIRE_APPROX(taumat.rows(1, 2), exact12, 1e-9);
  MR_REQUIRE_APPROX(taumat.rows(1, 2), reference12, 3e-5);
  // Every row is InverseDynamics of that row.
  for (arma::uword k : {0u, 333u, 777u}) {
    const arma::vec tau = mr::InverseDynamics(thetamat.row(k).t(), dthetamat.row(k).t(),
                                              ddthetamat.row(k).t(), r.g, Ftipmat.row(k).t(),
                                              r.Mlist, r.Glist, r.Slist);
    MR_REQUIRE_APPROX(taumat.row(k).t(), tau, 1e-12);
  }
}

TEST_CASE("ForwardDynamicsTrajectory: docstring example, computed by the reference",
          "[dynamics][ForwardDynamicsTrajectory]") {
  const Robot& r = example3();
  const arma::mat taumat{{3.63, -6.58, -5.57}, {3.74, -5.55, -5.5},   {4.31, -0.68, -5.19},
                         {5.18, 5.63, -4.31},  {5.85, 8.17, -2.59},   {5.78, 2.79, -1.7},
                         {4.99, -5.3, -1.19},  {4.08, -9.41, 0.07},   {3.56, -10.1, 0.97},
                         {3.49, -9.41, 1.23}};
  const arma::mat Ftipmat(taumat.n_rows, 6, arma::fill::ones);
  const auto res = mr::ForwardDynamicsTrajectory(kTheta, kDtheta, taumat, r.g, Ftipmat,
                                                 r.Mlist, r.Glist, r.Slist, 0.1, 8);
  // Computed by the reference (see the file comment): dt = 0.1, intRes = 8.
  const arma::mat theta{{0.1, 0.1, 0.1},
                        {0.10643138103120944, 0.26259970049449965, -0.22664947486893688},
                        {0.10197953755067946, 0.7158129650690677, -1.2252163193238008},
                        {0.0801044014553371, 1.3393088409346907, -2.28074132466332},
                        {0.028216498037999235, 2.119573759094339, -3.075442971059678},
                        {-0.07123855284354363, 2.87726665799096, -3.8328968434052837},
                        {-0.20136466492256816, 3.397857995756344, -4.838216090042886},
                        {-0.3238009227788771, 3.7333853456898423, -5.986957467853759},
                        {-0.4152326155726254, 3.8588331693817826, -7.01130558500009},
                        {-0.4638099002806409, 3.63178793011594, -7.631900516065256}};
  const arma::mat dtheta{{0.1, 0.2, 0.3},
                         {0.012125021949039276, 3.429757730861908, -7.747926018545915},
                         {-0.13052771293534954, 5.5599747071592605, -11.227227835264431},
                         {-0.3552104065605393, 7.117758786649456, -9.18173034597798},
                         {-0.7735879494274489, 8.17307573420704, -7.057445941589152},
                         {-1.2350230955173365, 6.359074974438984, -8.997847456895588},
                         {-1.3142629943161397, 4.076858747542732, -11.184805088895494},
                         {-1.0679482055552194, 2.4922778577963878, -11.69748582513763},
                         {-0.70264871291765, -0.5592570549109284, -8.160671310803409},
                         {-0.14556689863109307, -4.571499848571964, -3.4313511419267178}};
  MR_REQUIRE_APPROX(res.first, theta, 1e-6);
  MR_REQUIRE_APPROX(res.second, dtheta, 1e-6);
}

TEST_CASE("ForwardDynamicsTrajectory: one row returns the initial state",
          "[dynamics][ForwardDynamicsTrajectory]") {
  const Robot& r = example3();
  const auto res = mr::ForwardDynamicsTrajectory(kTheta, kDtheta, arma::mat(1, 3, arma::fill::ones),
                                                 r.g, arma::mat(1, 6, arma::fill::zeros),
                                                 r.Mlist, r.Glist, r.Slist, 0.1, 3);
  MR_REQUIRE_APPROX(res.first, kTheta.t(), 0.0);
  MR_REQUIRE_APPROX(res.second, kDtheta.t(), 0.0);
}

TEST_CASE("ForwardDynamicsTrajectory: intRes Euler steps of dt/intRes per row",
          "[dynamics][ForwardDynamicsTrajectory]") {
  const Robot& r = example3();
  const arma::mat taumat{{0.5, 0.6, 0.7}, {1, 2, 3}};
  const arma::mat Ftipmat(2, 6, arma::fill::ones);
  const auto res = mr::ForwardDynamicsTrajectory(kTheta, kDtheta, taumat, r.g, Ftipmat,
                                                 r.Mlist, r.Glist, r.Slist, 0.3, 3);
  arma::vec th = kTheta, dth = kDtheta;
  for (int j = 0; j < 3; ++j) {
    const arma::vec dd = mr::ForwardDynamics(th, dth, taumat.row(0).t(), r.g,
                                             Ftipmat.row(0).t(), r.Mlist, r.Glist, r.Slist);
    const auto next = mr::EulerStep(th, dth, dd, 0.1);
    th = next.first;
    dth = next.second;
  }
  MR_REQUIRE_APPROX(res.first.row(1).t(), th, 1e-12);
  MR_REQUIRE_APPROX(res.second.row(1).t(), dth, 1e-12);
}

// --- the UR5 and the Panda: values computed by the reference ------------------------------

TEST_CASE("Dynamics on the UR5 and the Panda agree with the reference",
          "[dynamics][robots]") {
  // Computed by the reference (see the file comment) on fixtures/robots/{ur5,panda}.json,
  // Ftip = (0.5, -0.4, 0.3, 2, -1, 3).
  const arma::vec F{0.5, -0.4, 0.3, 2.0, -1.0, 3.0};
  SECTION("UR5") {
    const Robot& r = mr_test::ur5();
    const arma::vec th{0.1, -0.2, 0.3, -0.4, 0.5, -0.6};
    const arma::vec dth{0.3, 0.2, -0.1, 0.4, -0.5, 0.6};
    const arma::vec ddth{1.0, -0.5, 0.25, 0.3, -0.2, 0.1};
    const arma::vec tau{5.0, -4.0, 3.0, -2.0, 1.0, 0.5};
    MR_REQUIRE_APPROX(mr::InverseDynamics(th, dth, ddth, r.g, F, r.Mlist, r.Glist, r.Slist),
                      arma::vec({6.410804117969324, -58.078581305198824, -15.089198357260644,
                                 0.33213462712247843, 0.21992929781333492,
                                 0.3012661182103819}),
                      1e-9);
    const arma::mat M{{4.247619271297611, -0.06870037273377196, 0.012455891723736255,
                       0.004754480488276107, -0.23483262369859262, 0.002427894388466407},
                      {-0.06870037273377193, 3.913359435297016, 1.4933528488592653,
                       0.24585923465375972, -0.003727908281275417, 0.015038670004705707},
                      {0.012455891723736259, 1.4933528488592653, 0.8434732008315144,
                       0.24510464253859612, -0.003727908281275417, 0.015038670004705707},
                      {0.004754480488276109, 0.24585923465375972, 0.24510464253859612,
                       0.24238803592042793, -0.003727908281275417, 0.015038670004705707},
                      {-0.23483262369859262, -0.0037279082812754177, -0.0037279082812754177,
                       -0.0037279082812754177, 0.24792230159434656, 0.0},
                      {0.002427894388466406, 0.015038670004705707, 0.015038670004705707,
                       0.015038670004705707, 0.0, 0.0171364731454}};
    MR_REQUIRE_APPROX(mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist), M, 1e-9);
    MR_REQUIRE_APPROX(mr::ForwardDynamics(th, dth, tau, r.g, F, r.Mlist, r.Glist, r.Slist),
                      arma::vec({1.0449626412473372, 12.404673927210697, 7.616535993175584,
                                 -31.141847444931535, 2.821052483974669,
                                 21.493914932692768}),
                      1e-9);
  }
  SECTION("Panda") {
    const Robot& r = mr_test::panda();
    const arma::vec th{0.1, -0.3, 0.2, -1.5, 0.1, 1.2, 0.7};
    const arma::vec dth{0.2, -0.1, 0.3, 0.1, -0.2, 0.4, -0.3};
    const arma::vec ddth{0.5, -0.4, 0.3, 0.2, -0.1, 0.6, -0.7};
    const arma::vec tau{1.0, -2.0, 0.5, 3.0, -0.5, 0.2, -0.1};
    MR_REQUIRE_APPROX(mr::InverseDynamics(th, dth, ddth, r.g, F, r.Mlist, r.Glist, r.Slist),
                      arma::vec({0.9716534932315339, -14.66505224197785, -0.7112842508499742,
                                 17.63085728456198, 1.2743470741099892, 1.8016269025900544,
                                 0.28802571597474935}),
                      1e-9);
    const arma::mat M{
        {0.7286107627328172, -0.32432187258297257, 0.8979874894381473, 0.08322065921843058,
         0.10540744888015664, -0.00633218658668159, -0.0068266674202721814},
        {-0.3243218725829725, 2.5956247772434518, -0.25855381485572343, -1.1824186673441395,
         -0.0511668725649491, -0.029915456745817852, 0.00016626107043794005},
        {0.8979874894381473, -0.2585538148557233, 1.266572246992696, 0.0027090660079521107,
         0.12082985587944069, -0.011105145485741479, -0.006627080026699412},
        {0.08322065921843057, -1.1824186673441395, 0.0027090660079521593, 0.8846434072406381,
         0.034255217920704614, 0.0923688751984208, -0.0015372442422365903},
        {0.10540744888015664, -0.05116687256494909, 0.1208298558794407, 0.034255217920704614,
         0.0530117742994219, 0.0014206884823576979, -0.0023772899431005025},
        {-0.006332186586681584, -0.029915456745817873, -0.01110514548574147,
         0.09236887519842082, 0.0014206884823576996, 0.05409447912133623,
         -0.0015821540220826431},
        {-0.006826667420272182, 0.00016626107043794022, -0.006627080026699413,
         -0.0015372442422365905, -0.0023772899431005025, -0.0015821540220826433,
         0.006684151967360946}};
    MR_REQUIRE_APPROX(mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist), M, 1e-9);
    MR_REQUIRE_APPROX(mr::ForwardDynamics(th, dth, tau, r.g, F, r.Mlist, r.Glist, r.Slist),
                      arma::vec({10.328301686550063, -7.585321235925123, -3.9145062942752147,
                                 -26.795558685099955, -36.37808034583658, 12.35376073054244,
                                 -69.04261481061913}),
                      1e-9);
  }
}

TEST_CASE("Dynamics at small joint angles (1e-3 to 1e-2 rad) agree with the reference",
          "[dynamics][robots][edge]") {
  // Angles where the exponential's coefficients come from their Taylor series; the
  // reference's closed forms are still accurate to ~1e-11 here. Computed by the reference
  // (see the file comment) on fixtures/robots/ur5.json, Ftip = (0.5, -0.4, 0.3, 2, -1, 3).
  const Robot& r = mr_test::ur5();
  const arma::vec th{0.008, -0.005, 0.009, -0.003, 0.0065, -0.0095};
  const arma::vec dth{0.3, 0.2, -0.1, 0.4, -0.5, 0.6};
  const arma::vec ddth{1.0, -0.5, 0.25, 0.3, -0.2, 0.1};
  const arma::vec F{0.5, -0.4, 0.3, 2.0, -1.0, 3.0};
  MR_REQUIRE_APPROX(mr::InverseDynamics(th, dth, ddth, r.g, F, r.Mlist, r.Glist, r.Slist),
                    arma::vec({6.878941659483555, -59.38163639927359, -15.263216717987582,
                               0.5078517419590495, -0.06305722730128321,
                               0.30252998861848135}),
                    1e-10);
  const arma::mat M{{4.376501998937328, 0.00020831524558420893, 0.0022508027795696607,
                     0.0019422331259586068, -0.25324052605585917, -1.1138627253181311e-07},
                    {0.00020831524558420763, 3.965785701063729, 1.5162589400391435,
                     0.24114088679214513, -1.030262037994001e-06, 0.017136111138679373},
                    {0.002250802779569661, 1.5162589400391437, 0.8368591174245582,
                     0.24118623759428917, -1.030262037994001e-06, 0.017136111138679373},
                    {0.0019422331259586066, 0.2411408867921451, 0.24118623759428914,
                     0.24116530943877018, -1.030262037994001e-06, 0.017136111138679373},
                    {-0.25324052605585917, -1.0302620379940012e-06, -1.0302620379940012e-06,
                     -1.0302620379940012e-06, 0.2532404941765024, 0.0},
                    {-1.1138627253181313e-07, 0.017136111138679373, 0.017136111138679373,
                     0.017136111138679373, 0.0, 0.0171364731454}};
  MR_REQUIRE_APPROX(mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist), M, 1e-12);
}

// --- properties on the UR5 and the Panda ------------------------------------------------

TEST_CASE("Dynamics properties on the UR5 and the Panda", "[dynamics][robots][properties]") {
  const int which = GENERATE(0, 1);
  const Robot& r = robot_by_index(which);
  const arma::uword n = r.n();
  std::mt19937 rng(20170518u + static_cast<unsigned>(which));
  INFO("robot " << r.name);
  for (int trial = 0; trial < 25; ++trial) {
    const arma::vec th = random_vec(rng, n, -M_PI, M_PI);
    const arma::vec dth = random_vec(rng, n, -2, 2);
    const arma::vec ddth = random_vec(rng, n, -5, 5);
    const arma::vec F = random_vec(rng, 6, -3, 3);
    const arma::vec zero_n(n, arma::fill::zeros);
    const arma::vec zero3(3, arma::fill::zeros);
    const arma::vec zero6(6, arma::fill::zeros);
    INFO("trial " << trial);

    const arma::mat M = mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist);
    const double scale = arma::abs(M).max();

    // M(θ) is symmetric positive definite.
    REQUIRE(mr_test::approx_equal(M, M.t(), 1e-12 * scale));
    const arma::vec eig = arma::eig_sym(arma::symmatu(M));
    REQUIRE(eig.min() > 0.0);

    // Column i of M(θ) is InverseDynamics with θ̈ = e_i and θ̇, g, Ftip zero (the reference's
    // definition).
    for (arma::uword i = 0; i < n; ++i) {
      arma::vec e(n, arma::fill::zeros);
      e[i] = 1.0;
      const arma::vec col =
          mr::InverseDynamics(th, zero_n, e, zero3, zero6, r.Mlist, r.Glist, r.Slist);
      MR_REQUIRE_APPROX(M.col(i), col, 1e-12 * scale);
    }

    // τ = M θ̈ + c + g + Jᵀ F (Eq. 8.1).
    const arma::vec tau = mr::InverseDynamics(th, dth, ddth, r.g, F, r.Mlist, r.Glist, r.Slist);
    const arma::vec c = mr::VelQuadraticForces(th, dth, r.Mlist, r.Glist, r.Slist);
    const arma::vec grav = mr::GravityForces(th, r.g, r.Mlist, r.Glist, r.Slist);
    const arma::vec ee = mr::EndEffectorForces(th, F, r.Mlist, r.Glist, r.Slist);
    MR_REQUIRE_APPROX(tau, M * ddth + c + grav + ee, 1e-9);

    // EndEffectorForces = J_bᵀ(θ) Ftip with the body Jacobian in frame {n+1}
    // (J_b = [Ad_{T_sb⁻¹}] J_s, T_sb = FKinSpace(M_home, Slist, θ)).
    arma::mat Mhome(4, 4, arma::fill::eye);
    for (const auto& Mi : r.Mlist) Mhome = Mhome * Mi;
    const arma::mat Tsb = mr::FKinSpace(Mhome, r.Slist, th);
    const arma::mat Jb = mr::Adjoint(mr::TransInv(Tsb)) * mr::JacobianSpace(r.Slist, th);
    MR_REQUIRE_APPROX(ee, Jb.t() * F, 1e-9);

    // ForwardDynamics ∘ InverseDynamics = identity.
    const arma::vec dd = mr::ForwardDynamics(th, dth, tau, r.g, F, r.Mlist, r.Glist, r.Slist);
    MR_REQUIRE_APPROX(dd, ddth, 1e-9);

    // ForwardDynamics (ABA) = M⁻¹(τ − c − g − JᵀF), the reference's formula.
    const arma::vec tau2 = random_vec(rng, n, -10, 10);
    const arma::vec dd2 = mr::ForwardDynamics(th, dth, tau2, r.g, F, r.Mlist, r.Glist, r.Slist);
    const arma::vec expect = arma::solve(M, tau2 - c - grav - ee);
    MR_REQUIRE_APPROX(dd2, expect, 1e-9 * std::max(1.0, arma::abs(expect).max()));
  }
}

TEST_CASE("MassMatrix and ForwardDynamics with non-symmetric inertias match the reference's "
          "definitions",
          "[dynamics][properties]") {
  // The reference uses Glist as given; the recursions must not assume symmetry.
  Robot r = example3();
  std::mt19937 rng(7u);
  for (auto& G : r.Glist) {
    const arma::vec pert = random_vec(rng, 36, -0.01, 0.01);
    G += arma::reshape(pert, 6, 6);
  }
  const arma::vec th{0.3, -0.7, 1.1};
  const arma::vec dth{0.4, -0.2, 0.9};
  const arma::mat M = mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist);
  for (arma::uword i = 0; i < 3; ++i) {
    arma::vec e(3, arma::fill::zeros);
    e[i] = 1.0;
    MR_REQUIRE_APPROX(M.col(i),
                      mr::InverseDynamics(th, arma::vec(3, arma::fill::zeros), e,
                                          arma::vec(3, arma::fill::zeros),
                                          arma::vec(6, arma::fill::zeros), r.Mlist, r.Glist,
                                          r.Slist),
                      1e-12);
  }
  const arma::vec tau{1.0, -2.0, 0.5};
  const arma::vec h = mr::InverseDynamics(th, dth, arma::vec(3, arma::fill::zeros), r.g, kFtip,
                                          r.Mlist, r.Glist, r.Slist);
  MR_REQUIRE_APPROX(mr::ForwardDynamics(th, dth, tau, r.g, kFtip, r.Mlist, r.Glist, r.Slist),
                    arma::solve(M, tau - h), 1e-9);
}

TEST_CASE("Dynamics of an empty chain (n = 0)", "[dynamics][edge]") {
  const arma::mat S(6, 0);
  const arma::vec e;
  const std::vector<arma::mat> Ml{arma::eye(4, 4)};
  const std::vector<arma::mat> Gl;
  const arma::vec g{0, 0, -9.8};
  CHECK(mr::InverseDynamics(e, e, e, g, kFtip, Ml, Gl, S).n_elem == 0);
  CHECK(mr::MassMatrix(e, Ml, Gl, S).n_elem == 0);
  CHECK(mr::ForwardDynamics(e, e, e, g, kFtip, Ml, Gl, S).n_elem == 0);
  const arma::mat tm = mr::InverseDynamicsTrajectory(arma::mat(4, 0), arma::mat(4, 0),
                                                     arma::mat(4, 0), g, arma::mat(4, 6), Ml,
                                                     Gl, S);
  CHECK(tm.n_rows == 4);
  CHECK(tm.n_cols == 0);
}

TEST_CASE("InverseDynamicsTrajectory with N = 0 rows returns 0 x n",
          "[dynamics][InverseDynamicsTrajectory][edge]") {
  const Robot& r = example3();
  const arma::mat tm = mr::InverseDynamicsTrajectory(arma::mat(0, 3), arma::mat(0, 3),
                                                     arma::mat(0, 3), r.g, arma::mat(0, 6),
                                                     r.Mlist, r.Glist, r.Slist);
  CHECK(tm.n_rows == 0);
  CHECK(tm.n_cols == 3);
}

// --- non-finite values propagate ------------------------------------------------------

TEST_CASE("Dynamics: NaN inputs propagate without throwing", "[dynamics][edge]") {
  const Robot& r = example3();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const arma::vec th_nan{0.1, nan, 0.1};
  arma::vec tau;
  REQUIRE_NOTHROW(tau = mr::InverseDynamics(th_nan, kDtheta, kDdtheta, r.g, kFtip, r.Mlist,
                                            r.Glist, r.Slist));
  CHECK(tau.has_nan());
  arma::vec dd;
  REQUIRE_NOTHROW(dd = mr::ForwardDynamics(kTheta, kDtheta, arma::vec{0.5, nan, 0.7}, r.g,
                                           kFtip, r.Mlist, r.Glist, r.Slist));
  CHECK(dd.has_nan());
  REQUIRE_NOTHROW(dd = mr::ForwardDynamics(th_nan, kDtheta, arma::vec{0.5, 0.6, 0.7}, r.g,
                                           kFtip, r.Mlist, r.Glist, r.Slist));
  CHECK(dd.has_nan());
  std::vector<arma::mat> G = r.Glist;
  G[1](0, 0) = nan;
  REQUIRE_NOTHROW(dd = mr::ForwardDynamics(kTheta, kDtheta, arma::vec{0.5, 0.6, 0.7}, r.g,
                                           kFtip, r.Mlist, G, r.Slist));
  CHECK(dd.has_nan());
  const auto step = mr::EulerStep(kTheta, kDtheta, arma::vec{nan, 0, 0}, 0.1);
  CHECK(std::isnan(step.second[0]));
}

// --- singular mass matrices ---------------------------------------------------------------

TEST_CASE("ForwardDynamics: a singular mass matrix throws mr::singular_error",
          "[dynamics][ForwardDynamics][singular]") {
  const Robot& r = example3();
  const arma::vec tau{0.5, 0.6, 0.7};
  SECTION("all-zero Glist") {
    const std::vector<arma::mat> G(3, arma::mat(6, 6, arma::fill::zeros));
    require_throws<mr::singular_error>(
        [&] { mr::ForwardDynamics(kTheta, kDtheta, tau, r.g, kFtip, r.Mlist, G, r.Slist); },
        {"ForwardDynamics", "singular"});
    require_throws<mr::singular_error>(
        [&] {
          mr::ForwardDynamicsTrajectory(kTheta, kDtheta, arma::mat(3, 3, arma::fill::ones), r.g,
                                        arma::mat(3, 6, arma::fill::zeros), r.Mlist, G,
                                        r.Slist, 0.1, 2);
        },
        {"ForwardDynamicsTrajectory", "singular"});
  }
  SECTION("the last link massless") {
    std::vector<arma::mat> G = r.Glist;
    G[2].zeros();
    require_throws<mr::singular_error>(
        [&] { mr::ForwardDynamics(kTheta, kDtheta, tau, r.g, kFtip, r.Mlist, G, r.Slist); },
        {"ForwardDynamics"});
  }
  SECTION("a zero screw axis") {
    arma::mat S = r.Slist;
    S.col(1).zeros();
    require_throws<mr::singular_error>(
        [&] { mr::ForwardDynamics(kTheta, kDtheta, tau, r.g, kFtip, r.Mlist, r.Glist, S); },
        {"ForwardDynamics"});
  }
  SECTION("a negative inertia") {
    std::vector<arma::mat> G = r.Glist;
    G[0] = -G[0];
    G[1] = -G[1];
    G[2] = -G[2];
    CHECK_THROWS_AS(mr::ForwardDynamics(kTheta, kDtheta, tau, r.g, kFtip, r.Mlist, G, r.Slist),
                    mr::singular_error);
  }
  SECTION("singular_error is a std::runtime_error") {
    const std::vector<arma::mat> G(3, arma::mat(6, 6, arma::fill::zeros));
    CHECK_THROWS_AS(mr::ForwardDynamics(kTheta, kDtheta, tau, r.g, kFtip, r.Mlist, G, r.Slist),
                    std::runtime_error);
  }
}

// --- bad shapes and values ----------------------------------------------------------------

TEST_CASE("Chapter 8 functions reject bad shapes with mr::dimension_mismatch",
          "[dynamics][errors]") {
  const Robot& r = example3();
  const arma::vec& th = kTheta;
  const arma::vec v2{0.1, 0.2};
  const arma::vec g2{0, -9.8};
  const arma::vec f5{1, 1, 1, 1, 1};
  const arma::mat S5(5, 3, arma::fill::zeros);
  std::vector<arma::mat> M3(r.Mlist.begin(), r.Mlist.end() - 1);  // n frames, not n+1
  std::vector<arma::mat> Mbad = r.Mlist;
  Mbad[2] = arma::mat(3, 4, arma::fill::zeros);
  std::vector<arma::mat> G2(r.Glist.begin(), r.Glist.end() - 1);
  std::vector<arma::mat> Gbad = r.Glist;
  Gbad[1] = arma::mat(6, 5, arma::fill::zeros);
  const auto& Ml = r.Mlist;
  const auto& Gl = r.Glist;
  const auto& S = r.Slist;
  const arma::vec& g = r.g;
  using DM = mr::dimension_mismatch;

  SECTION("InverseDynamics") {
    const char* fn = "InverseDynamics";
    require_throws<DM>([&] { mr::InverseDynamics(v2, kDtheta, kDdtheta, g, kFtip, Ml, Gl, S); },
                       {fn, "thetalist", "2", "3"});
    require_throws<DM>([&] { mr::InverseDynamics(th, v2, kDdtheta, g, kFtip, Ml, Gl, S); },
                       {fn, "dthetalist"});
    require_throws<DM>([&] { mr::InverseDynamics(th, kDtheta, v2, g, kFtip, Ml, Gl, S); },
                       {fn, "ddthetalist"});
    require_throws<DM>([&] { mr::InverseDynamics(th, kDtheta, kDdtheta, g2, kFtip, Ml, Gl, S); },
                       {fn, "g "});
    require_throws<DM>([&] { mr::InverseDynamics(th, kDtheta, kDdtheta, g, f5, Ml, Gl, S); },
                       {fn, "Ftip"});
    require_throws<DM>([&] { mr::InverseDynamics(th, kDtheta, kDdtheta, g, kFtip, M3, Gl, S); },
                       {fn, "Mlist has 3 frames but Slist has 3 columns (expected 4 frames)"});
    require_throws<DM>(
        [&] { mr::InverseDynamics(th, kDtheta, kDdtheta, g, kFtip, Mbad, Gl, S); },
        {fn, "Mlist[2]", "3x4"});
    require_throws<DM>([&] { mr::InverseDynamics(th, kDtheta, kDdtheta, g, kFtip, Ml, G2, S); },
                       {fn, "Glist has 2 inertia matrices but Slist has 3 columns (expected 3)"});
    require_throws<DM>(
        [&] { mr::InverseDynamics(th, kDtheta, kDdtheta, g, kFtip, Ml, Gbad, S); },
        {fn, "Glist[1]", "6x5"});
    require_throws<DM>(
        [&] { mr::InverseDynamics(th, kDtheta, kDdtheta, g, kFtip, Ml, Gl, S5); },
        {fn, "Slist", "5x3"});
    // dimension_mismatch is a std::invalid_argument.
    CHECK_THROWS_AS(mr::InverseDynamics(v2, kDtheta, kDdtheta, g, kFtip, Ml, Gl, S),
                    std::invalid_argument);
  }
  SECTION("MassMatrix") {
    require_throws<DM>([&] { mr::MassMatrix(v2, Ml, Gl, S); }, {"MassMatrix", "thetalist"});
    require_throws<DM>([&] { mr::MassMatrix(th, M3, Gl, S); }, {"MassMatrix", "Mlist"});
    require_throws<DM>([&] { mr::MassMatrix(th, Mbad, Gl, S); }, {"MassMatrix", "Mlist[2]"});
    require_throws<DM>([&] { mr::MassMatrix(th, Ml, G2, S); }, {"MassMatrix", "Glist"});
    require_throws<DM>([&] { mr::MassMatrix(th, Ml, Gbad, S); }, {"MassMatrix", "Glist[1]"});
    require_throws<DM>([&] { mr::MassMatrix(th, Ml, Gl, S5); }, {"MassMatrix", "Slist"});
  }
  SECTION("VelQuadraticForces") {
    const char* fn = "VelQuadraticForces";
    require_throws<DM>([&] { mr::VelQuadraticForces(v2, kDtheta, Ml, Gl, S); }, {fn, "thetalist"});
    require_throws<DM>([&] { mr::VelQuadraticForces(th, v2, Ml, Gl, S); }, {fn, "dthetalist"});
    require_throws<DM>([&] { mr::VelQuadraticForces(th, kDtheta, M3, Gl, S); }, {fn, "Mlist"});
    require_throws<DM>([&] { mr::VelQuadraticForces(th, kDtheta, Mbad, Gl, S); }, {fn, "Mlist[2]"});
    require_throws<DM>([&] { mr::VelQuadraticForces(th, kDtheta, Ml, G2, S); }, {fn, "Glist"});
    require_throws<DM>([&] { mr::VelQuadraticForces(th, kDtheta, Ml, Gbad, S); }, {fn, "Glist[1]"});
    require_throws<DM>([&] { mr::VelQuadraticForces(th, kDtheta, Ml, Gl, S5); }, {fn, "Slist"});
  }
  SECTION("GravityForces") {
    const char* fn = "GravityForces";
    require_throws<DM>([&] { mr::GravityForces(v2, g, Ml, Gl, S); }, {fn, "thetalist"});
    require_throws<DM>([&] { mr::GravityForces(th, g2, Ml, Gl, S); }, {fn, "g "});
    require_throws<DM>([&] { mr::GravityForces(th, g, M3, Gl, S); }, {fn, "Mlist"});
    require_throws<DM>([&] { mr::GravityForces(th, g, Mbad, Gl, S); }, {fn, "Mlist[2]"});
    require_throws<DM>([&] { mr::GravityForces(th, g, Ml, G2, S); }, {fn, "Glist"});
    require_throws<DM>([&] { mr::GravityForces(th, g, Ml, Gbad, S); }, {fn, "Glist[1]"});
    require_throws<DM>([&] { mr::GravityForces(th, g, Ml, Gl, S5); }, {fn, "Slist"});
  }
  SECTION("EndEffectorForces") {
    const char* fn = "EndEffectorForces";
    require_throws<DM>([&] { mr::EndEffectorForces(v2, kFtip, Ml, Gl, S); }, {fn, "thetalist"});
    require_throws<DM>([&] { mr::EndEffectorForces(th, f5, Ml, Gl, S); }, {fn, "Ftip"});
    require_throws<DM>([&] { mr::EndEffectorForces(th, kFtip, M3, Gl, S); }, {fn, "Mlist"});
    require_throws<DM>([&] { mr::EndEffectorForces(th, kFtip, Mbad, Gl, S); }, {fn, "Mlist[2]"});
    require_throws<DM>([&] { mr::EndEffectorForces(th, kFtip, Ml, G2, S); }, {fn, "Glist"});
    require_throws<DM>([&] { mr::EndEffectorForces(th, kFtip, Ml, Gbad, S); }, {fn, "Glist[1]"});
    require_throws<DM>([&] { mr::EndEffectorForces(th, kFtip, Ml, Gl, S5); }, {fn, "Slist"});
  }
  SECTION("ForwardDynamics") {
    const char* fn = "ForwardDynamics";
    const arma::vec tau{0.5, 0.6, 0.7};
    require_throws<DM>([&] { mr::ForwardDynamics(v2, kDtheta, tau, g, kFtip, Ml, Gl, S); },
                       {fn, "thetalist"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, v2, tau, g, kFtip, Ml, Gl, S); },
                       {fn, "dthetalist"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, v2, g, kFtip, Ml, Gl, S); },
                       {fn, "taulist"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, tau, g2, kFtip, Ml, Gl, S); },
                       {fn, "g "});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, tau, g, f5, Ml, Gl, S); },
                       {fn, "Ftip"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, tau, g, kFtip, M3, Gl, S); },
                       {fn, "Mlist"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, tau, g, kFtip, Mbad, Gl, S); },
                       {fn, "Mlist[2]"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, tau, g, kFtip, Ml, G2, S); },
                       {fn, "Glist"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, tau, g, kFtip, Ml, Gbad, S); },
                       {fn, "Glist[1]"});
    require_throws<DM>([&] { mr::ForwardDynamics(th, kDtheta, tau, g, kFtip, Ml, Gl, S5); },
                       {fn, "Slist"});
  }
  SECTION("EulerStep") {
    require_throws<DM>([&] { mr::EulerStep(th, v2, kDdtheta, 0.1); }, {"EulerStep", "dthetalist"});
    require_throws<DM>([&] { mr::EulerStep(th, kDtheta, v2, 0.1); },
                       {"EulerStep", "ddthetalist"});
    // Shapes are checked before domains.
    require_throws<DM>([&] { mr::EulerStep(th, v2, kDdtheta, -1.0); }, {"EulerStep"});
  }
  SECTION("InverseDynamicsTrajectory") {
    const char* fn = "InverseDynamicsTrajectory";
    const arma::mat T(5, 3, arma::fill::zeros), T4(4, 3, arma::fill::zeros),
        T2(5, 2, arma::fill::zeros), F(5, 6, arma::fill::zeros), F5(5, 5, arma::fill::zeros),
        F4(4, 6, arma::fill::zeros);
    CHECK_NOTHROW(mr::InverseDynamicsTrajectory(T, T, T, g, F, Ml, Gl, S));
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T2, T, T, g, F, Ml, Gl, S); },
                       {fn, "thetamat", "5×2"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T4, T, g, F, Ml, Gl, S); },
                       {fn, "dthetamat", "4×3"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T2, g, F, Ml, Gl, S); },
                       {fn, "ddthetamat"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g2, F, Ml, Gl, S); },
                       {fn, "g "});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g, F5, Ml, Gl, S); },
                       {fn, "Ftipmat", "5×5"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g, F4, Ml, Gl, S); },
                       {fn, "Ftipmat", "4×6"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g, F, M3, Gl, S); },
                       {fn, "Mlist"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g, F, Mbad, Gl, S); },
                       {fn, "Mlist[2]"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g, F, Ml, G2, S); },
                       {fn, "Glist"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g, F, Ml, Gbad, S); },
                       {fn, "Glist[1]"});
    require_throws<DM>([&] { mr::InverseDynamicsTrajectory(T, T, T, g, F, Ml, Gl, S5); },
                       {fn, "Slist"});
  }
  SECTION("ForwardDynamicsTrajectory") {
    const char* fn = "ForwardDynamicsTrajectory";
    const arma::mat T(5, 3, arma::fill::zeros), T2(5, 2, arma::fill::zeros),
        F(5, 6, arma::fill::zeros), F5(5, 5, arma::fill::zeros), F4(4, 6, arma::fill::zeros);
    CHECK_NOTHROW(mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F, Ml, Gl, S, 0.1, 2));
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(v2, kDtheta, T, g, F, Ml, Gl, S, 0.1, 2); },
        {fn, "thetalist"});
    require_throws<DM>([&] { mr::ForwardDynamicsTrajectory(th, v2, T, g, F, Ml, Gl, S, 0.1, 2); },
                       {fn, "dthetalist"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T2, g, F, Ml, Gl, S, 0.1, 2); },
        {fn, "taumat", "5×2"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g2, F, Ml, Gl, S, 0.1, 2); },
        {fn, "g "});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F5, Ml, Gl, S, 0.1, 2); },
        {fn, "Ftipmat", "5×5"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F4, Ml, Gl, S, 0.1, 2); },
        {fn, "Ftipmat", "4×6"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F, M3, Gl, S, 0.1, 2); },
        {fn, "Mlist"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F, Mbad, Gl, S, 0.1, 2); },
        {fn, "Mlist[2]"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F, Ml, G2, S, 0.1, 2); },
        {fn, "Glist"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F, Ml, Gbad, S, 0.1, 2); },
        {fn, "Glist[1]"});
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T, g, F, Ml, Gl, S5, 0.1, 2); },
        {fn, "Slist"});
    // Shapes before domains.
    require_throws<DM>(
        [&] { mr::ForwardDynamicsTrajectory(th, kDtheta, T2, g, F, Ml, Gl, S, -0.1, 0); },
        {fn, "taumat"});
  }
}

TEST_CASE("Chapter 8 functions reject values outside their domains with mr::invalid_value",
          "[dynamics][errors]") {
  const Robot& r = example3();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using IV = mr::invalid_value;
  SECTION("EulerStep: dt > 0") {
    for (double dt : {0.0, -0.1, nan}) {
      require_throws<IV>([&] { mr::EulerStep(kTheta, kDtheta, kDdtheta, dt); },
                         {"EulerStep", "dt"});
    }
    CHECK_THROWS_AS(mr::EulerStep(kTheta, kDtheta, kDdtheta, 0.0), std::invalid_argument);
  }
  SECTION("ForwardDynamicsTrajectory: dt > 0, intRes >= 1, N >= 1") {
    const char* fn = "ForwardDynamicsTrajectory";
    const arma::mat T(4, 3, arma::fill::zeros), F(4, 6, arma::fill::zeros);
    for (double dt : {0.0, -0.1, nan}) {
      require_throws<IV>(
          [&] {
            mr::ForwardDynamicsTrajectory(kTheta, kDtheta, T, r.g, F, r.Mlist, r.Glist,
                                          r.Slist, dt, 8);
          },
          {fn, "dt"});
    }
    for (int intRes : {0, -3}) {
      require_throws<IV>(
          [&] {
            mr::ForwardDynamicsTrajectory(kTheta, kDtheta, T, r.g, F, r.Mlist, r.Glist,
                                          r.Slist, 0.1, intRes);
          },
          {fn, "intRes"});
    }
    require_throws<IV>(
        [&] {
          mr::ForwardDynamicsTrajectory(kTheta, kDtheta, arma::mat(0, 3), r.g, arma::mat(0, 6),
                                        r.Mlist, r.Glist, r.Slist, 0.1, 8);
        },
        {fn, "taumat", "must have at least 1 row (got 0)"});
  }
}

TEST_CASE("Dynamics: an axis with ‖ω‖ = 1e-310 next to v = (1, 0, 0)", "[dynamics][edge]") {
  // SPEC §6 rule 4: v/‖ω‖ overflows in the joint's exponential; the answers are finite and
  // the reference's (computed by the reference modern_robotics 1.1.1).
  const arma::mat S = arma::mat{{0, 0, 1e-310, 1, 0, 0}, {0, 0, 1, 0, -0.5, 0}}.t();
  auto tr = [](double x, double z) {
    arma::mat t(4, 4, arma::fill::eye);
    t(0, 3) = x;
    t(2, 3) = z;
    return t;
  };
  const std::vector<arma::mat> Mlist{tr(0.1, 0), tr(0.3, 0.1), tr(0.2, 0)};
  const std::vector<arma::mat> Glist{arma::diagmat(arma::vec{0.1, 0.2, 0.3, 2, 2, 2}),
                                     arma::diagmat(arma::vec{0.05, 0.06, 0.07, 1, 1, 1})};
  const arma::vec th{0.7, 1.1}, dth{0.3, -0.4}, ddth{1.0, 0.5}, g{0, -9.8, 0};
  const arma::vec F{0.1, 0.2, 0.3, 1, 2, 3};
  MR_REQUIRE_APPROX(mr::InverseDynamics(th, dth, ddth, g, F, Mlist, Glist, S),
                    (arma::vec{1.7229993072485872, 0.18459653700907785}), 1e-9);
  MR_REQUIRE_APPROX(mr::MassMatrix(th, Mlist, Glist, S),
                    (arma::mat{{3.0, 0.08912073600614352}, {0.08912073600614352, 0.08}}), 1e-9);
  MR_REQUIRE_APPROX(mr::ForwardDynamics(th, dth, arma::vec{1, 2}, g, F, Mlist, Glist, S),
                    (arma::vec{0.05355335364359022, 24.246893558809397}), 1e-9);
}
