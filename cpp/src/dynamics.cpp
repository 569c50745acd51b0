// Chapter 8: dynamics of open chains. Each function checks shapes and domains, describes
// its inputs as a chain (detail/chain.hpp) and calls the one RNEA, CRBA or ABA there (or
// their derivatives, docs/SPEC.md §10).
#include "modern_robotics/dynamics.hpp"

#include <string>
#include <tuple>
#include <utility>

#include "detail/chain.hpp"
#include "detail/checks.hpp"

namespace mr {

namespace dd = detail;
using arma::uword;

namespace {

/// Shapes common to every chain function: Slist 6×n, Mlist n+1 4×4, Glist n 6×6.
uword check_chain(const char* fn, const std::vector<arma::mat>& Mlist,
                  const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_mlist(fn, Mlist, n);
  dd::check_glist(fn, Glist, n);
  return n;
}

/// The scratch of one derivatives call, `doubles` (as a double, computed without overflow)
/// doubles for n joints: one allocation, or mr::invalid_value when it is too large to
/// allocate (SPEC §6 rule 7).
std::vector<double> derivatives_scratch(const char* fn, uword n, double doubles) {
  return dd::allocate_output(
      fn, 8.0 * doubles,
      [&] {
        return "the workspace of " + std::to_string(n) +
               " joints is too large to allocate";
      },
      [&] { return std::vector<double>(static_cast<std::size_t>(doubles)); });
}

}  // namespace

arma::vec InverseDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                          const arma::vec& ddthetalist, const arma::vec& g,
                          const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
                          const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "InverseDynamics";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  dd::check_joint_vec(fn, "ddthetalist", ddthetalist, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_len(fn, "Ftip", Ftip, 6);
  dd::check_mlist(fn, Mlist, n);
  dd::check_glist(fn, Glist, n);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::vec tau(n);
  dd::rnea(chain, work, dd::view(thetalist), dd::view(dthetalist), dd::view(ddthetalist),
           dd::view(g), dd::view(Ftip), tau.memptr(), 1);
  return tau;
}

arma::mat MassMatrix(const arma::vec& thetalist, const std::vector<arma::mat>& Mlist,
                     const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "MassMatrix";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  check_chain(fn, Mlist, Glist, Slist);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::mat M(n, n);
  dd::crba(chain, work, dd::view(thetalist), M.memptr());
  return M;
}

arma::vec VelQuadraticForces(const arma::vec& thetalist, const arma::vec& dthetalist,
                             const std::vector<arma::mat>& Mlist,
                             const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "VelQuadraticForces";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  check_chain(fn, Mlist, Glist, Slist);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::vec tau(n);
  dd::rnea(chain, work, dd::view(thetalist), dd::view(dthetalist), dd::zeros_view(),
           dd::zeros_view(), dd::zeros_view(), tau.memptr(), 1);
  return tau;
}

arma::vec GravityForces(const arma::vec& thetalist, const arma::vec& g,
                        const std::vector<arma::mat>& Mlist,
                        const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "GravityForces";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_len(fn, "g", g, 3);
  check_chain(fn, Mlist, Glist, Slist);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::vec tau(n);
  dd::rnea(chain, work, dd::view(thetalist), dd::zeros_view(), dd::zeros_view(), dd::view(g),
           dd::zeros_view(), tau.memptr(), 1);
  return tau;
}

arma::vec EndEffectorForces(const arma::vec& thetalist, const arma::vec& Ftip,
                            const std::vector<arma::mat>& Mlist,
                            const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "EndEffectorForces";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_len(fn, "Ftip", Ftip, 6);
  check_chain(fn, Mlist, Glist, Slist);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::vec tau(n);
  dd::rnea(chain, work, dd::view(thetalist), dd::zeros_view(), dd::zeros_view(),
           dd::zeros_view(), dd::view(Ftip), tau.memptr(), 1);
  return tau;
}

arma::vec ForwardDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                          const arma::vec& taulist, const arma::vec& g, const arma::vec& Ftip,
                          const std::vector<arma::mat>& Mlist,
                          const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "ForwardDynamics";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  dd::check_joint_vec(fn, "taulist", taulist, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_len(fn, "Ftip", Ftip, 6);
  check_chain(fn, Mlist, Glist, Slist);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::vec ddtheta(n);
  dd::aba(chain, work, dd::view(thetalist), dd::view(dthetalist), dd::view(taulist),
          dd::view(g), dd::view(Ftip), ddtheta.memptr(), 1, fn);
  return ddtheta;
}

std::pair<arma::vec, arma::vec> EulerStep(const arma::vec& thetalist,
                                          const arma::vec& dthetalist,
                                          const arma::vec& ddthetalist, double dt) {
  const char* fn = "EulerStep";
  const uword n = thetalist.n_elem;
  dd::check_count(fn, "dthetalist", dthetalist.n_elem, n, "thetalist", "entries");
  dd::check_count(fn, "ddthetalist", ddthetalist.n_elem, n, "thetalist", "entries");
  dd::check_dt(fn, dt);
  return {thetalist + dt * dthetalist, dthetalist + dt * ddthetalist};
}

std::pair<arma::mat, arma::mat> InverseDynamicsDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& ddthetalist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "InverseDynamicsDerivatives";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  dd::check_joint_vec(fn, "ddthetalist", ddthetalist, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_len(fn, "Ftip", Ftip, 6);
  dd::check_mlist(fn, Mlist, n);
  dd::check_glist(fn, Glist, n);
  std::vector<double> scratch =
      derivatives_scratch(fn, n, dd::rnea_derivatives_scratch_doubles(static_cast<double>(n)));
  arma::mat dtau_dtheta = dd::allocate_matrix(fn, "dtau_dtheta", n, n);
  arma::mat dtau_ddtheta = dd::allocate_matrix(fn, "dtau_ddtheta", n, n);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  dd::rnea_derivatives(chain, work, dd::view(thetalist), dd::view(dthetalist),
                       dd::view(ddthetalist), dd::view(g), dd::view(Ftip), scratch.data(),
                       dtau_dtheta.memptr(), n, dtau_ddtheta.memptr(), n);
  return {std::move(dtau_dtheta), std::move(dtau_ddtheta)};
}

std::tuple<arma::mat, arma::mat, arma::mat> ForwardDynamicsDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& taulist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist) {
  const char* fn = "ForwardDynamicsDerivatives";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  dd::check_joint_vec(fn, "taulist", taulist, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_len(fn, "Ftip", Ftip, 6);
  check_chain(fn, Mlist, Glist, Slist);
  std::vector<double> scratch =
      derivatives_scratch(fn, n, dd::aba_derivatives_scratch_doubles(static_cast<double>(n)));
  arma::mat dq = dd::allocate_matrix(fn, "dddtheta_dtheta", n, n);
  arma::mat dqd = dd::allocate_matrix(fn, "dddtheta_ddtheta", n, n);
  arma::mat minv = dd::allocate_matrix(fn, "dddtheta_dtau", n, n);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  dd::aba_derivatives(chain, work, dd::view(thetalist), dd::view(dthetalist),
                      dd::view(taulist), dd::view(g), dd::view(Ftip), scratch.data(),
                      dq.memptr(), n, dqd.memptr(), n, minv.memptr(), n, fn);
  return {std::move(dq), std::move(dqd), std::move(minv)};
}

std::pair<arma::mat, arma::mat> EulerStepDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& taulist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, double dt) {
  const char* fn = "EulerStepDerivatives";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  dd::check_joint_vec(fn, "taulist", taulist, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_len(fn, "Ftip", Ftip, 6);
  check_chain(fn, Mlist, Glist, Slist);
  dd::check_dt(fn, dt);
  std::vector<double> scratch =
      derivatives_scratch(fn, n, dd::aba_derivatives_scratch_doubles(static_cast<double>(n)));
  arma::mat A = dd::allocate_matrix(fn, "A", 2 * n, 2 * n);
  arma::mat B = dd::allocate_matrix(fn, "B", 2 * n, n);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  dd::euler_step_derivatives(chain, work, dd::view(thetalist), dd::view(dthetalist),
                             dd::view(taulist), dd::view(g), dd::view(Ftip), dt,
                             scratch.data(), A.memptr(), B.memptr(), fn);
  return {std::move(A), std::move(B)};
}

arma::mat InverseDynamicsTrajectory(const arma::mat& thetamat, const arma::mat& dthetamat,
                                    const arma::mat& ddthetamat, const arma::vec& g,
                                    const arma::mat& Ftipmat,
                                    const std::vector<arma::mat>& Mlist,
                                    const std::vector<arma::mat>& Glist,
                                    const arma::mat& Slist) {
  const char* fn = "InverseDynamicsTrajectory";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  const uword N = dd::check_first_traj(fn, "thetamat", thetamat, n);
  dd::check_traj(fn, "dthetamat", dthetamat, N, n, "thetamat", n);
  dd::check_traj(fn, "ddthetamat", ddthetamat, N, n, "thetamat", n);
  dd::check_len(fn, "g", g, 3);
  dd::check_traj(fn, "Ftipmat", Ftipmat, N, 6, "thetamat", n);
  check_chain(fn, Mlist, Glist, Slist);
  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::mat taumat(N, n);
  if (taumat.n_elem == 0) return taumat;  // no joints or no rows: nothing to write (and no storage)
  for (uword k = 0; k < N; ++k) {
    dd::rnea(chain, work, dd::row_view(thetamat, k), dd::row_view(dthetamat, k),
             dd::row_view(ddthetamat, k), dd::view(g), dd::row_view(Ftipmat, k),
             taumat.memptr() + k, N);
  }
  return taumat;
}

std::pair<arma::mat, arma::mat> ForwardDynamicsTrajectory(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::mat& taumat,
    const arma::vec& g, const arma::mat& Ftipmat, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, double dt, int intRes) {
  const char* fn = "ForwardDynamicsTrajectory";
  const uword n = dd::check_screw_list(fn, "Slist", Slist);
  dd::check_joint_vec(fn, "thetalist", thetalist, n);
  dd::check_joint_vec(fn, "dthetalist", dthetalist, n);
  const uword N = dd::check_first_traj(fn, "taumat", taumat, n);
  dd::check_len(fn, "g", g, 3);
  dd::check_traj(fn, "Ftipmat", Ftipmat, N, 6, "taumat", n);
  check_chain(fn, Mlist, Glist, Slist);
  if (N < 1) {
    dd::fail_value(fn, "taumat must have at least 1 row (got 0)");
  }
  dd::check_dt(fn, dt);
  dd::check_intres(fn, intRes);

  dd::Chain& chain = dd::scratch_chain();
  dd::build_chain(chain, Mlist, Glist, Slist);
  dd::LinkState* work = dd::workspace(n).data();
  arma::mat thetamat = dd::allocate_matrix(fn, "thetamat", N, n);
  arma::mat dthetamat = dd::allocate_matrix(fn, "dthetamat", N, n);
  arma::vec theta = thetalist;
  arma::vec dtheta = dthetalist;
  arma::vec ddtheta(n);
  // Rows are copied element by element: for n = 0 Armadillo's row view of an empty matrix
  // would bind a reference to its null storage (undefined behaviour, found by fuzz_diff).
  const auto store = [n](arma::mat& out, uword row, const arma::vec& v) {
    for (uword i = 0; i < n; ++i) out(row, i) = v[i];
  };
  store(thetamat, 0, theta);
  store(dthetamat, 0, dtheta);
  const double h = 1.0 * dt / intRes;
  for (uword k = 0; k + 1 < N; ++k) {
    for (int j = 0; j < intRes; ++j) {
      dd::aba(chain, work, dd::view(theta), dd::view(dtheta), dd::row_view(taumat, k),
              dd::view(g), dd::row_view(Ftipmat, k), ddtheta.memptr(), 1, fn);
      // EulerStep: θ ← θ + h θ̇ (with the old θ̇), θ̇ ← θ̇ + h θ̈.
      for (uword i = 0; i < n; ++i) {
        theta[i] += h * dtheta[i];
        dtheta[i] += h * ddtheta[i];
      }
    }
    store(thetamat, k + 1, theta);
    store(dthetamat, k + 1, dtheta);
  }
  return {thetamat, dthetamat};
}

}  // namespace mr
