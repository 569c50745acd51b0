// The Rust backend's bodies of <modern_robotics/control.hpp> (declarations and their
// documentation are there): each function checks what the C ABI cannot see (the shapes of
// fixed-size arguments passed as plain pointers), calls the mr_ function of
// <modern_robotics.h> and turns a failed status into the mr:: exception of its category.
// Included by that header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_CONTROL_HXX
#define MODERN_ROBOTICS_RUST_CONTROL_HXX

#include <armadillo>
#include <utility>
#include <vector>
#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

inline arma::vec ComputedTorque(const arma::vec& thetalist, const arma::vec& dthetalist,
                                const arma::vec& eint, const arma::vec& g,
                                const std::vector<arma::mat>& Mlist,
                                const std::vector<arma::mat>& Glist, const arma::mat& Slist,
                                const arma::vec& thetalistd, const arma::vec& dthetalistd,
                                const arma::vec& ddthetalistd, double Kp, double Ki,
                                double Kd) {
  const char* fn = "ComputedTorque";
  detail::expect_len(fn, "g", g, 3);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::vec tau(Slist.n_cols);
  detail::check(mr_computed_torque(
      thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem,
      eint.memptr(), eint.n_elem, g.memptr(), m.data(), Mlist.size(), gl.data(), Glist.size(),
      Slist.memptr(), Slist.n_rows, Slist.n_cols, thetalistd.memptr(), thetalistd.n_elem,
      dthetalistd.memptr(), dthetalistd.n_elem, ddthetalistd.memptr(), ddthetalistd.n_elem, Kp,
      Ki, Kd, tau.memptr(), tau.n_elem));
  return tau;
}

inline std::pair<arma::mat, arma::mat> SimulateControl(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& g,
    const arma::mat& Ftipmat, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, const arma::mat& thetamatd,
    const arma::mat& dthetamatd, const arma::mat& ddthetamatd, const arma::vec& gtilde,
    const std::vector<arma::mat>& Mtildelist, const std::vector<arma::mat>& Gtildelist,
    double Kp, double Ki, double Kd, double dt, int intRes) {
  const char* fn = "SimulateControl";
  detail::expect_len(fn, "g", g, 3);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  detail::expect_len(fn, "gtilde", gtilde, 3);
  const std::vector<double> mt = detail::pack(fn, "Mtildelist", Mtildelist, 4, 4);
  const std::vector<double> gt = detail::pack(fn, "Gtildelist", Gtildelist, 6, 6);
  arma::mat tau(thetamatd.n_rows, Slist.n_cols);
  arma::mat th(thetamatd.n_rows, Slist.n_cols);
  detail::check_counts(mr_simulate_control(
      thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem, g.memptr(),
      Ftipmat.memptr(), Ftipmat.n_rows, Ftipmat.n_cols, m.data(), Mlist.size(), gl.data(),
      Glist.size(), Slist.memptr(), Slist.n_rows, Slist.n_cols, thetamatd.memptr(),
      thetamatd.n_rows, thetamatd.n_cols, dthetamatd.memptr(), dthetamatd.n_rows,
      dthetamatd.n_cols, ddthetamatd.memptr(), ddthetamatd.n_rows, ddthetamatd.n_cols,
      gtilde.memptr(), mt.data(), Mtildelist.size(), gt.data(), Gtildelist.size(), Kp, Ki, Kd,
      dt, detail::intres_arg(intRes), tau.memptr(), tau.n_elem, th.memptr(), th.n_elem),
      {{"intRes", intRes, detail::kMaxIntRes}});
  return {tau, th};
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_CONTROL_HXX
