// Chapter 11: computed-torque control and its simulation.
#include "modern_robotics/control.hpp"

#include <string>

#include "detail/chain.hpp"
#include "detail/checks.hpp"

namespace mr {

namespace dd = detail;
using arma::uword;

arma::vec ComputedTorque(const arma::vec& thetalist, const arma::vec& dthetalist,
                         const arma::vec& eint, const arma::vec& g,
                         const std::vector<arma::mat>& Mlist,
                         const std::vector<arma::mat>& Glist, const arma::mat& Slist,
                         const arma::vec& thetalistd, const arma::vec& dthetalistd,
                         const arma::vec& ddthetalistd, double Kp, double Ki, double Kd) {
  const char* fn = "ComputedTorque";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  dd::check_joint_vec(fn, "eint", eint, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_mlist(fn, Mlist, n);
  dd::check_glist(fn, Glist, n);
  dd::check_joint_vec(fn, "thetalistd", thetalistd, n);
  dd::check_joint_vec(fn, "dthetalistd", dthetalistd, n);
  dd::check_joint_vec(fn, "ddthetalistd", ddthetalistd, n);

  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  // θ̈_cmd = θ̈_d + Kp e + Ki (eint + e) + Kd ė; τ = M θ̈_cmd + h = RNEA(θ, θ̇, θ̈_cmd, g, 0).
  arma::vec acc(n);
  for (uword i = 0; i < n; ++i) {
    const double e = thetalistd[i] - thetalist[i];
    acc[i] = ddthetalistd[i] + (Kp * e + Ki * (eint[i] + e) +
                                Kd * (dthetalistd[i] - dthetalist[i]));
  }
  arma::vec tau(n);
  dd::rnea(chain, work, dd::view(thetalist), dd::view(dthetalist), dd::view(acc), dd::view(g),
           dd::zeros_view(), tau.memptr(), 1);
  return tau;
}

std::pair<arma::mat, arma::mat> SimulateControl(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& g,
    const arma::mat& Ftipmat, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, const arma::mat& thetamatd,
    const arma::mat& dthetamatd, const arma::mat& ddthetamatd, const arma::vec& gtilde,
    const std::vector<arma::mat>& Mtildelist, const std::vector<arma::mat>& Gtildelist,
    double Kp, double Ki, double Kd, double dt, int intRes) {
  const char* fn = "SimulateControl";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  const uword N = dd::check_first_traj(fn, "thetamatd", thetamatd, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_traj(fn, "Ftipmat", Ftipmat, N, 6, "thetamatd", n);
  dd::check_mlist(fn, Mlist, n);
  dd::check_glist(fn, Glist, n);
  dd::check_traj(fn, "dthetamatd", dthetamatd, N, n, "thetamatd", n);
  dd::check_traj(fn, "ddthetamatd", ddthetamatd, N, n, "thetamatd", n);
  dd::check_len(fn, "gtilde", gtilde, 3);
  dd::check_mlist(fn, Mtildelist, n, "Mtildelist");
  dd::check_glist(fn, Gtildelist, n, "Gtildelist");
  if (N < 1) {
    dd::fail_value(fn, "thetamatd must have at least 1 row (got 0)");
  }
  dd::check_dt(fn, dt);
  dd::check_intres(fn, intRes);

  dd::Chain& actual = dd::scratch_chain(0);
  dd::build_chain(actual, Mlist, Glist, Slist);
  dd::Chain& model = dd::scratch_chain(1);
  dd::build_chain(model, Mtildelist, Gtildelist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::mat taumat = dd::allocate_matrix(fn, "taumat", N, n);
  arma::mat thetamat = dd::allocate_matrix(fn, "thetamat", N, n);
  arma::vec theta = thetalist;
  arma::vec dtheta = dthetalist;
  arma::vec eint(n, arma::fill::zeros);
  arma::vec acc(n);
  arma::vec tau(n);
  arma::vec ddtheta(n);
  const double h = 1.0 * dt / intRes;
  for (uword k = 0; k < N; ++k) {
    // The controller, on the model (ComputedTorque).
    for (uword i = 0; i < n; ++i) {
      const double e = thetamatd.at(k, i) - theta[i];
      acc[i] = ddthetamatd.at(k, i) + (Kp * e + Ki * (eint[i] + e) +
                                       Kd * (dthetamatd.at(k, i) - dtheta[i]));
    }
    dd::rnea(model, work, dd::view(theta), dd::view(dtheta), dd::view(acc), dd::view(gtilde),
             dd::zeros_view(), tau.memptr(), 1);
    // The plant, on the actual robot.
    for (int j = 0; j < intRes; ++j) {
      dd::aba(actual, work, dd::view(theta), dd::view(dtheta), dd::view(tau), dd::view(g),
              dd::row_view(Ftipmat, k), ddtheta.memptr(), 1, fn);
      for (uword i = 0; i < n; ++i) {
        theta[i] += h * dtheta[i];
        dtheta[i] += h * ddtheta[i];
      }
    }
    for (uword i = 0; i < n; ++i) {
      taumat.at(k, i) = tau[i];
      thetamat.at(k, i) = theta[i];
      eint[i] += dt * (thetamatd.at(k, i) - theta[i]);
    }
  }
  return {taumat, thetamat};
}

}  // namespace mr
