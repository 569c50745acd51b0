// Chapter 11 (robot control): the reference's docstring examples (ComputedTorque printed,
// SimulateControl computed by running the reference), properties, errors.
//
// "Computed by the reference": the pinned modern_robotics 1.1.1 (numpy 2.4.6) run from
// `.venv/bin/python` (after `make deps-venv`) on the docstring's script, printing
// `repr(result.tolist())` (full double precision).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "modern_robotics/modern_robotics.hpp"
#include "mr_test_helpers.hpp"
#include "test_dynamics_robots.hpp"

namespace {

using mr_test::example3;
using mr_test::Robot;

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

/// The inputs of the reference's SimulateControl docstring example.
struct SimulateExample {
  arma::vec thetalist{0.1, 0.1, 0.1};
  arma::vec dthetalist{0.1, 0.2, 0.3};
  arma::mat thetamatd, dthetamatd, ddthetamatd, Ftipmat;
  arma::vec gtilde{0.8, 0.2, -8.8};
  std::vector<arma::mat> Mtildelist{
      arma::mat{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0.1}, {0, 0, 0, 1}},
      arma::mat{{0, 0, 1, 0.3}, {0, 1, 0, 0.2}, {-1, 0, 0, 0}, {0, 0, 0, 1}},
      arma::mat{{1, 0, 0, 0}, {0, 1, 0, -0.2}, {0, 0, 1, 0.4}, {0, 0, 0, 1}},
      arma::mat{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0.2}, {0, 0, 0, 1}}};
  std::vector<arma::mat> Gtildelist{arma::diagmat(arma::vec{0.1, 0.1, 0.1, 4, 4, 4}),
                                    arma::diagmat(arma::vec{0.3, 0.3, 0.1, 9, 9, 9}),
                                    arma::diagmat(arma::vec{0.1, 0.1, 0.1, 3, 3, 3})};
  double Kp = 20, Ki = 10, Kd = 18, dt = 0;
  int intRes = 8;
  int N = 0;

  SimulateExample() {
    const double Tf = 1;
    dt = 0.01;
    N = static_cast<int>(1.0 * Tf / dt);
    thetamatd = mr::JointTrajectory(thetalist, arma::vec{M_PI / 2, M_PI, 1.5 * M_PI}, Tf, N, 5);
    dthetamatd.zeros(N, 3);
    ddthetamatd.zeros(N, 3);
    dt = Tf / (N - 1.0);
    for (int i = 0; i + 1 < N; ++i) {
      dthetamatd.row(i + 1) = (thetamatd.row(i + 1) - thetamatd.row(i)) / dt;
      ddthetamatd.row(i + 1) = (dthetamatd.row(i + 1) - dthetamatd.row(i)) / dt;
    }
    Ftipmat.ones(N, 6);
  }
};

}  // namespace

TEST_CASE("ComputedTorque: docstring example", "[control][ComputedTorque]") {
  const Robot& r = example3();
  const arma::vec tau = mr::ComputedTorque(
      arma::vec{0.1, 0.1, 0.1}, arma::vec{0.1, 0.2, 0.3}, arma::vec{0.2, 0.2, 0.2}, r.g,
      r.Mlist, r.Glist, r.Slist, arma::vec{1.0, 1.0, 1.0}, arma::vec{2, 1.2, 2},
      arma::vec{0.1, 0.1, 0.1}, 1.3, 1.2, 1.1);
  MR_REQUIRE_APPROX(tau, arma::vec({133.00525246, -29.94223324, -3.03276856}), 1e-6);
}

TEST_CASE("ComputedTorque equals M(θ)(θ̈d + Kp e + Ki (eint + e) + Kd ė) + h(θ, θ̇)",
          "[control][ComputedTorque][properties]") {
  const Robot& r = mr_test::panda();
  const arma::vec th{0.1, -0.3, 0.2, -1.5, 0.1, 1.2, 0.7};
  const arma::vec dth{0.2, -0.1, 0.3, 0.1, -0.2, 0.4, -0.3};
  const arma::vec eint{0.01, -0.02, 0.03, 0.0, 0.05, -0.01, 0.02};
  const arma::vec thd = th + 0.1;
  const arma::vec dthd = dth - 0.2;
  const arma::vec ddthd{1, 2, 3, -1, -2, -3, 0.5};
  const double Kp = 30, Ki = 4, Kd = 12;
  const arma::vec e = thd - th;
  const arma::vec expected =
      mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist) * (Kp * e + Ki * (eint + e) + Kd * (dthd - dth)) +
      mr::InverseDynamics(th, dth, ddthd, r.g, arma::vec(6, arma::fill::zeros), r.Mlist, r.Glist,
                          r.Slist);
  MR_REQUIRE_APPROX(mr::ComputedTorque(th, dth, eint, r.g, r.Mlist, r.Glist, r.Slist, thd, dthd,
                                       ddthd, Kp, Ki, Kd),
                    expected, 1e-9);
}

TEST_CASE("SimulateControl: docstring example, computed by the reference",
          "[control][SimulateControl]") {
  const Robot& r = example3();
  const SimulateExample ex;
  const auto res = mr::SimulateControl(ex.thetalist, ex.dthetalist, r.g, ex.Ftipmat, r.Mlist,
                                       r.Glist, r.Slist, ex.thetamatd, ex.dthetamatd,
                                       ex.ddthetamatd, ex.gtilde, ex.Mtildelist, ex.Gtildelist,
                                       ex.Kp, ex.Ki, ex.Kd, ex.dt, ex.intRes);
  const arma::mat& taumat = res.first;
  const arma::mat& thetamat = res.second;
  REQUIRE(taumat.n_rows == 100);
  REQUIRE(taumat.n_cols == 3);
  REQUIRE(thetamat.n_rows == 100);
  REQUIRE(thetamat.n_cols == 3);
  // Rows 0, 1, 2, 49, 50, 98, 99 computed by the reference (see the file comment);
  // dt = 1/99 as in the docstring.
  const arma::uvec rows{0, 1, 2, 49, 50, 98, 99};
  const arma::mat tau_ref{{-14.264076502181332, -54.06797428710799, -11.265447999884621},
                          {-0.8648113057545146, -47.94920152071551, -8.67281754433646},
                          {28.025133619741233, -38.46668138945579, -5.1573882195172915},
                          {31.982693673555847, 9.89625811022816, 1.4781016482012443},
                          {24.620872485067927, 14.079877476067391, -0.3757604082858075},
                          {48.37660149929467, 1.3236025902091946, -2.537176339622553},
                          {57.04391383748925, 4.753605858978809, -1.6656152349296534}};
  const arma::mat theta_ref{{0.10092028557640544, 0.10190510635161694, 0.1016066723205018},
                            {0.10166221608248645, 0.10356598561876706, 0.10051973313012781},
                            {0.10231873922658136, 0.10509396757874039, 0.09808539947925847},
                            {0.8579408489742233, 1.5512450250974643, 2.801309781385219},
                            {0.8860031313076573, 1.6061965034619017, 2.8892999051737718},
                            {1.5638202429288053, 3.0813469871403214, 4.527105101152143},
                            {1.5634402303437287, 3.079949058037725, 4.52269970900379}};
  MR_REQUIRE_APPROX(taumat.rows(rows), tau_ref, 1e-6);
  MR_REQUIRE_APPROX(thetamat.rows(rows), theta_ref, 1e-6);
}

TEST_CASE("SimulateControl with a perfect model tracks its own torques",
          "[control][SimulateControl][properties]") {
  // With the true model, row k of taumat is ComputedTorque at the state reached after row
  // k−1, and thetamat follows ForwardDynamics under those torques.
  const Robot& r = example3();
  const SimulateExample ex;
  const int N = 6;
  const arma::mat thd = ex.thetamatd.rows(0, N - 1), dthd = ex.dthetamatd.rows(0, N - 1),
                  ddthd = ex.ddthetamatd.rows(0, N - 1), F = ex.Ftipmat.rows(0, N - 1);
  const auto res = mr::SimulateControl(ex.thetalist, ex.dthetalist, r.g, F, r.Mlist, r.Glist,
                                       r.Slist, thd, dthd, ddthd, r.g, r.Mlist, r.Glist, ex.Kp,
                                       ex.Ki, ex.Kd, ex.dt, 2);
  arma::vec th = ex.thetalist, dth = ex.dthetalist, eint(3, arma::fill::zeros);
  for (int k = 0; k < N; ++k) {
    const arma::vec tau = mr::ComputedTorque(th, dth, eint, r.g, r.Mlist, r.Glist, r.Slist,
                                             thd.row(k).t(), dthd.row(k).t(), ddthd.row(k).t(),
                                             ex.Kp, ex.Ki, ex.Kd);
    MR_REQUIRE_APPROX(res.first.row(k).t(), tau, 1e-9);
    for (int j = 0; j < 2; ++j) {
      const arma::vec dd =
          mr::ForwardDynamics(th, dth, tau, r.g, F.row(k).t(), r.Mlist, r.Glist, r.Slist);
      const auto next = mr::EulerStep(th, dth, dd, ex.dt / 2);
      th = next.first;
      dth = next.second;
    }
    MR_REQUIRE_APPROX(res.second.row(k).t(), th, 1e-9);
    eint += ex.dt * (thd.row(k).t() - th);
  }
}

TEST_CASE("ComputedTorque rejects bad shapes", "[control][ComputedTorque][errors]") {
  const Robot& r = example3();
  const arma::vec v3{0.1, 0.1, 0.1}, v2{0.1, 0.1}, g2{0, 0};
  std::vector<arma::mat> M3(r.Mlist.begin(), r.Mlist.end() - 1);
  std::vector<arma::mat> Mbad = r.Mlist;
  Mbad[0] = arma::mat(4, 3, arma::fill::zeros);
  std::vector<arma::mat> G2(r.Glist.begin(), r.Glist.end() - 1);
  std::vector<arma::mat> Gbad = r.Glist;
  Gbad[2] = arma::mat(5, 6, arma::fill::zeros);
  const arma::mat S5(5, 3, arma::fill::zeros);
  const auto& Ml = r.Mlist;
  const auto& Gl = r.Glist;
  const auto& S = r.Slist;
  const auto& g = r.g;
  using DM = mr::dimension_mismatch;
  const char* fn = "ComputedTorque";
  CHECK_NOTHROW(mr::ComputedTorque(v3, v3, v3, g, Ml, Gl, S, v3, v3, v3, 1, 1, 1));
  require_throws<DM>([&] { mr::ComputedTorque(v2, v3, v3, g, Ml, Gl, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "thetalist"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v2, v3, g, Ml, Gl, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "dthetalist"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v2, g, Ml, Gl, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "eint"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g2, Ml, Gl, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "g "});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, M3, Gl, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "Mlist"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, Mbad, Gl, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "Mlist[0]", "4x3"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, Ml, G2, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "Glist"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, Ml, Gbad, S, v3, v3, v3, 1, 1, 1); },
                     {fn, "Glist[2]", "5x6"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, Ml, Gl, S5, v3, v3, v3, 1, 1, 1); },
                     {fn, "Slist"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, Ml, Gl, S, v2, v3, v3, 1, 1, 1); },
                     {fn, "thetalistd"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, Ml, Gl, S, v3, v2, v3, 1, 1, 1); },
                     {fn, "dthetalistd"});
  require_throws<DM>([&] { mr::ComputedTorque(v3, v3, v3, g, Ml, Gl, S, v3, v3, v2, 1, 1, 1); },
                     {fn, "ddthetalistd"});
}

TEST_CASE("SimulateControl rejects bad shapes and values, and singular robots",
          "[control][SimulateControl][errors]") {
  const Robot& r = example3();
  const arma::vec v3{0.1, 0.1, 0.1}, v2{0.1, 0.1}, g2{0, 0};
  const arma::mat T(4, 3, arma::fill::zeros), T2(4, 2, arma::fill::zeros),
      T5(5, 3, arma::fill::zeros), F(4, 6, arma::fill::zeros), F5(4, 5, arma::fill::zeros),
      F3(3, 6, arma::fill::zeros);
  std::vector<arma::mat> M3(r.Mlist.begin(), r.Mlist.end() - 1);
  std::vector<arma::mat> Mbad = r.Mlist;
  Mbad[3] = arma::mat(4, 3, arma::fill::zeros);
  std::vector<arma::mat> G2(r.Glist.begin(), r.Glist.end() - 1);
  std::vector<arma::mat> Gbad = r.Glist;
  Gbad[0] = arma::mat(6, 7, arma::fill::zeros);
  const arma::mat S5(5, 3, arma::fill::zeros);
  const auto& Ml = r.Mlist;
  const auto& Gl = r.Glist;
  const auto& S = r.Slist;
  const auto& g = r.g;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using DM = mr::dimension_mismatch;
  using IV = mr::invalid_value;
  const char* fn = "SimulateControl";
  // Arguments in order: thetalist, dthetalist, g, Ftipmat, Mlist, Glist, Slist, thetamatd,
  // dthetamatd, ddthetamatd, gtilde, Mtildelist, Gtildelist, Kp, Ki, Kd, dt, intRes.
  CHECK_NOTHROW(mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2));
  require_throws<DM>(
      [&] { mr::SimulateControl(v2, v3, g, F, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "thetalist"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v2, g, F, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "dthetalist"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g2, F, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "g "});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F5, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Ftipmat", "4×5"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F3, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Ftipmat", "3×6"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, M3, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Mlist"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Mbad, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Mlist[3]"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, G2, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Glist"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gbad, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Glist[0]", "6x7"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S5, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Slist"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T2, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "thetamatd", "4×2"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T5, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "dthetamatd", "5×3"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T2, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "ddthetamatd"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g2, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "gtilde"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g, M3, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Mtildelist"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g, Mbad, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "Mtildelist[3]"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g, Ml, G2, 1, 1, 1, 0.1, 2); },
      {fn, "Gtildelist"});
  require_throws<DM>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g, Ml, Gbad, 1, 1, 1, 0.1, 2); },
      {fn, "Gtildelist[0]"});
  // Domains.
  for (double dt : {0.0, -0.5, nan}) {
    require_throws<IV>(
        [&] { mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, dt, 2); },
        {fn, "dt"});
  }
  for (int intRes : {0, -1}) {
    require_throws<IV>(
        [&] {
          mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, intRes);
        },
        {fn, "intRes"});
  }
  const arma::mat E(0, 3), E6(0, 6);
  require_throws<IV>(
      [&] { mr::SimulateControl(v3, v3, g, E6, Ml, Gl, S, E, E, E, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "must have at least 1 row (got 0)"});
  // Shapes before domains.
  CHECK_THROWS_AS(
      mr::SimulateControl(v3, v3, g, F, Ml, Gl, S, T2, T, T, g, Ml, Gl, 1, 1, 1, -1.0, 0), DM);
  // A singular actual robot.
  const std::vector<arma::mat> G0(3, arma::mat(6, 6, arma::fill::zeros));
  require_throws<mr::singular_error>(
      [&] { mr::SimulateControl(v3, v3, g, F, Ml, G0, S, T, T, T, g, Ml, Gl, 1, 1, 1, 0.1, 2); },
      {fn, "singular"});
}
