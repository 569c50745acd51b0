// The Rust backend's bodies of <modern_robotics/dynamics.hpp> (declarations and their
// documentation are there): each function checks what the C ABI cannot see (the shapes of
// fixed-size arguments passed as plain pointers), calls the mr_ function of
// <modern_robotics.h> and turns a failed status into the mr:: exception of its category.
// Included by that header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_DYNAMICS_HXX
#define MODERN_ROBOTICS_RUST_DYNAMICS_HXX

#include <armadillo>
#include <tuple>
#include <utility>
#include <vector>
#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

inline arma::vec InverseDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                                 const arma::vec& ddthetalist, const arma::vec& g,
                                 const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
                                 const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "InverseDynamics";
  detail::expect_len(fn, "g", g, 3);
  detail::expect_len(fn, "Ftip", Ftip, 6);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::vec tau(Slist.n_cols);
  detail::check(mr_inverse_dynamics(
      thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem,
      ddthetalist.memptr(), ddthetalist.n_elem, g.memptr(), Ftip.memptr(), m.data(),
      Mlist.size(), gl.data(), Glist.size(), Slist.memptr(), Slist.n_rows, Slist.n_cols,
      tau.memptr(), tau.n_elem));
  return tau;
}

inline arma::mat MassMatrix(const arma::vec& thetalist, const std::vector<arma::mat>& Mlist,
                            const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "MassMatrix";
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::mat M(Slist.n_cols, Slist.n_cols);
  detail::check(mr_mass_matrix(thetalist.memptr(), thetalist.n_elem, m.data(), Mlist.size(),
                               gl.data(), Glist.size(), Slist.memptr(), Slist.n_rows,
                               Slist.n_cols, M.memptr(), M.n_elem));
  return M;
}

inline arma::vec VelQuadraticForces(const arma::vec& thetalist, const arma::vec& dthetalist,
                                    const std::vector<arma::mat>& Mlist,
                                    const std::vector<arma::mat>& Glist,
                                    const arma::mat& Slist) {
  const char* fn = "VelQuadraticForces";
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::vec c(Slist.n_cols);
  detail::check(mr_vel_quadratic_forces(thetalist.memptr(), thetalist.n_elem,
                                        dthetalist.memptr(), dthetalist.n_elem, m.data(),
                                        Mlist.size(), gl.data(), Glist.size(), Slist.memptr(),
                                        Slist.n_rows, Slist.n_cols, c.memptr(), c.n_elem));
  return c;
}

inline arma::vec GravityForces(const arma::vec& thetalist, const arma::vec& g,
                               const std::vector<arma::mat>& Mlist,
                               const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "GravityForces";
  detail::expect_len(fn, "g", g, 3);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::vec out(Slist.n_cols);
  detail::check(mr_gravity_forces(thetalist.memptr(), thetalist.n_elem, g.memptr(), m.data(),
                                  Mlist.size(), gl.data(), Glist.size(), Slist.memptr(),
                                  Slist.n_rows, Slist.n_cols, out.memptr(), out.n_elem));
  return out;
}

inline arma::vec EndEffectorForces(const arma::vec& thetalist, const arma::vec& Ftip,
                                   const std::vector<arma::mat>& Mlist,
                                   const std::vector<arma::mat>& Glist,
                                   const arma::mat& Slist) {
  const char* fn = "EndEffectorForces";
  detail::expect_len(fn, "Ftip", Ftip, 6);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::vec out(Slist.n_cols);
  detail::check(mr_end_effector_forces(thetalist.memptr(), thetalist.n_elem, Ftip.memptr(),
                                       m.data(), Mlist.size(), gl.data(), Glist.size(),
                                       Slist.memptr(), Slist.n_rows, Slist.n_cols,
                                       out.memptr(), out.n_elem));
  return out;
}

inline arma::vec ForwardDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                                 const arma::vec& taulist, const arma::vec& g,
                                 const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
                                 const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "ForwardDynamics";
  detail::expect_len(fn, "g", g, 3);
  detail::expect_len(fn, "Ftip", Ftip, 6);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::vec dd(Slist.n_cols);
  detail::check(mr_forward_dynamics(
      thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem,
      taulist.memptr(), taulist.n_elem, g.memptr(), Ftip.memptr(), m.data(), Mlist.size(),
      gl.data(), Glist.size(), Slist.memptr(), Slist.n_rows, Slist.n_cols, dd.memptr(),
      dd.n_elem));
  return dd;
}

inline std::pair<arma::vec, arma::vec> EulerStep(const arma::vec& thetalist,
                                                 const arma::vec& dthetalist,
                                                 const arma::vec& ddthetalist, double dt) {
  arma::vec a(thetalist.n_elem);
  arma::vec b(thetalist.n_elem);
  detail::check(mr_euler_step(thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
                              dthetalist.n_elem, ddthetalist.memptr(), ddthetalist.n_elem, dt,
                              a.memptr(), a.n_elem, b.memptr(), b.n_elem));
  return {a, b};
}

inline std::pair<arma::mat, arma::mat> InverseDynamicsDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& ddthetalist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "InverseDynamicsDerivatives";
  detail::expect_len(fn, "g", g, 3);
  detail::expect_len(fn, "Ftip", Ftip, 6);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  auto call = [&](double* a, std::size_t na, double* b, std::size_t nb) {
    return mr_inverse_dynamics_derivatives(
        thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem,
        ddthetalist.memptr(), ddthetalist.n_elem, g.memptr(), Ftip.memptr(), m.data(),
        Mlist.size(), gl.data(), Glist.size(), Slist.memptr(), Slist.n_rows, Slist.n_cols, a,
        na, b, nb);
  };
  detail::check_sizes(call(nullptr, 0, nullptr, 0));
  const arma::uword n = Slist.n_cols;
  arma::mat dq(n, n), dqd(n, n);
  detail::check(call(dq.memptr(), dq.n_elem, dqd.memptr(), dqd.n_elem));
  return {dq, dqd};
}

inline std::tuple<arma::mat, arma::mat, arma::mat> ForwardDynamicsDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& taulist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "ForwardDynamicsDerivatives";
  detail::expect_len(fn, "g", g, 3);
  detail::expect_len(fn, "Ftip", Ftip, 6);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  auto call = [&](double* a, double* b, double* c, std::size_t cap) {
    return mr_forward_dynamics_derivatives(
        thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem,
        taulist.memptr(), taulist.n_elem, g.memptr(), Ftip.memptr(), m.data(), Mlist.size(),
        gl.data(), Glist.size(), Slist.memptr(), Slist.n_rows, Slist.n_cols, a, cap, b, cap, c,
        cap);
  };
  detail::check_sizes(call(nullptr, nullptr, nullptr, 0));
  const arma::uword n = Slist.n_cols;
  arma::mat dq(n, n), dqd(n, n), minv(n, n);
  detail::check(call(dq.memptr(), dqd.memptr(), minv.memptr(), dq.n_elem));
  return {dq, dqd, minv};
}

inline std::pair<arma::mat, arma::mat> EulerStepDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& taulist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, double dt) {
  const char* fn = "EulerStepDerivatives";
  detail::expect_len(fn, "g", g, 3);
  detail::expect_len(fn, "Ftip", Ftip, 6);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  auto call = [&](double* a, std::size_t na, double* b, std::size_t nb) {
    return mr_euler_step_derivatives(
        thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem,
        taulist.memptr(), taulist.n_elem, g.memptr(), Ftip.memptr(), m.data(), Mlist.size(),
        gl.data(), Glist.size(), Slist.memptr(), Slist.n_rows, Slist.n_cols, dt, a, na, b, nb);
  };
  detail::check_sizes(call(nullptr, 0, nullptr, 0));
  const arma::uword n = Slist.n_cols;
  arma::mat A(2 * n, 2 * n), B(2 * n, n);
  detail::check(call(A.memptr(), A.n_elem, B.memptr(), B.n_elem));
  return {A, B};
}

inline arma::mat InverseDynamicsTrajectory(const arma::mat& thetamat, const arma::mat& dthetamat,
                                           const arma::mat& ddthetamat, const arma::vec& g,
                                           const arma::mat& Ftipmat,
                                           const std::vector<arma::mat>& Mlist,
                                           const std::vector<arma::mat>& Glist,
                                           const arma::mat& Slist) {
  const char* fn = "InverseDynamicsTrajectory";
  detail::expect_len(fn, "g", g, 3);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::mat tau(thetamat.n_rows, Slist.n_cols);
  detail::check(mr_inverse_dynamics_trajectory(
      thetamat.memptr(), thetamat.n_rows, thetamat.n_cols, dthetamat.memptr(),
      dthetamat.n_rows, dthetamat.n_cols, ddthetamat.memptr(), ddthetamat.n_rows,
      ddthetamat.n_cols, g.memptr(), Ftipmat.memptr(), Ftipmat.n_rows, Ftipmat.n_cols,
      m.data(), Mlist.size(), gl.data(), Glist.size(), Slist.memptr(), Slist.n_rows,
      Slist.n_cols, tau.memptr(), tau.n_elem));
  return tau;
}

inline std::pair<arma::mat, arma::mat> ForwardDynamicsTrajectory(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::mat& taumat,
    const arma::vec& g, const arma::mat& Ftipmat, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, double dt, int intRes) {
  const char* fn = "ForwardDynamicsTrajectory";
  detail::expect_len(fn, "g", g, 3);
  const std::vector<double> m = detail::pack(fn, "Mlist", Mlist, 4, 4);
  const std::vector<double> gl = detail::pack(fn, "Glist", Glist, 6, 6);
  arma::mat th(taumat.n_rows, Slist.n_cols);
  arma::mat dth(taumat.n_rows, Slist.n_cols);
  detail::check_counts(mr_forward_dynamics_trajectory(
      thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(), dthetalist.n_elem,
      taumat.memptr(), taumat.n_rows, taumat.n_cols, g.memptr(), Ftipmat.memptr(),
      Ftipmat.n_rows, Ftipmat.n_cols, m.data(), Mlist.size(), gl.data(), Glist.size(),
      Slist.memptr(), Slist.n_rows, Slist.n_cols, dt, detail::intres_arg(intRes), th.memptr(),
      th.n_elem, dth.memptr(), dth.n_elem),
      {{"intRes", intRes, detail::kMaxIntRes}});
  return {th, dth};
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_DYNAMICS_HXX
