// mr::Model: a chain built once (detail/chain.hpp) and the same kernels the
// reference-shaped functions call. The scratch of every call is the calling thread's
// workspace, so a const Model may be shared by threads, and nothing is allocated after
// the first call on a thread when the outputs already have their sizes.
#include "modern_robotics/model.hpp"

#include <string>
#include <vector>

#include "detail/chain.hpp"
#include "detail/checks.hpp"
#include "detail/local_axes.hpp"

namespace mr {

struct Model::Impl {
  detail::Chain chain;               ///< the dynamics description
  detail::LocalAxes axes;            ///< the kinematics: Slist in the local-axis form, M folded in

  void check(const char* fn, const char* arg, const arma::vec& x) const {
    if (x.n_elem != chain.n) {
      throw dimension_mismatch(std::string("Model::") + fn + ": " + arg + " has " +
                               std::to_string(x.n_elem) + " entries but the model has " +
                               std::to_string(chain.n) + " joints");
    }
  }
  // The message is built only when a check fails (no allocation on the way through).
  void check_g_ftip(const char* fn, const arma::vec& g, const arma::vec& Ftip) const {
    if (g.n_elem != 3 || Ftip.n_elem != 6) {
      const std::string f = std::string("Model::") + fn;
      detail::check_len(f.c_str(), "g", g, 3);
      detail::check_len(f.c_str(), "Ftip", Ftip, 6);
    }
  }
};

Model::Model(const arma::mat& M, const arma::mat& Slist, const std::vector<arma::mat>& Mlist,
             const std::vector<arma::mat>& Glist)
    : impl_(std::make_unique<Impl>()) {
  const char* fn = "Model";
  detail::check_shape(fn, "M", M, 4, 4);
  const arma::uword n = detail::check_screw_list(fn, "Slist", Slist);
  detail::check_mlist(fn, Mlist, n);
  detail::check_glist(fn, Glist, n);
  Impl& d = *impl_;
  detail::build_chain(d.chain, Mlist, Glist, Slist);
  d.axes = detail::local_axes(Slist.memptr(), n, detail::rp_of44(M.memptr()));
}

Model::~Model() = default;
Model::Model(const Model& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Model& Model::operator=(const Model& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

std::size_t Model::dof() const { return impl_->chain.n; }

void Model::FKinSpace(const arma::vec& thetalist, arma::mat& T) const {
  const Impl& d = *impl_;
  d.check("FKinSpace", "thetalist", thetalist);
  if (T.n_rows != 4 || T.n_cols != 4) T.set_size(4, 4);
  detail::store44(detail::local_product(d.axes, detail::view(thetalist)), T.memptr());
}

void Model::JacobianSpace(const arma::vec& thetalist, arma::mat& Js) const {
  const Impl& d = *impl_;
  d.check("JacobianSpace", "thetalist", thetalist);
  if (Js.n_rows != 6 || Js.n_cols != d.chain.n) Js.set_size(6, d.chain.n);
  detail::local_jacobian_space(d.axes, detail::view(thetalist), Js.memptr());
}

void Model::InverseDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                            const arma::vec& ddthetalist, const arma::vec& g,
                            const arma::vec& Ftip, arma::vec& taulist) const {
  const Impl& d = *impl_;
  d.check("InverseDynamics", "thetalist", thetalist);
  d.check("InverseDynamics", "dthetalist", dthetalist);
  d.check("InverseDynamics", "ddthetalist", ddthetalist);
  d.check_g_ftip("InverseDynamics", g, Ftip);
  if (taulist.n_elem != d.chain.n) taulist.set_size(d.chain.n);
  detail::rnea(d.chain, detail::workspace(d.chain.n).data(), detail::view(thetalist),
               detail::view(dthetalist), detail::view(ddthetalist), detail::view(g),
               detail::view(Ftip), taulist.memptr(), 1);
}

void Model::MassMatrix(const arma::vec& thetalist, arma::mat& Mmat) const {
  const Impl& d = *impl_;
  d.check("MassMatrix", "thetalist", thetalist);
  if (Mmat.n_rows != d.chain.n || Mmat.n_cols != d.chain.n) Mmat.set_size(d.chain.n, d.chain.n);
  detail::crba(d.chain, detail::workspace(d.chain.n).data(), detail::view(thetalist),
               Mmat.memptr());
}

void Model::ForwardDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                            const arma::vec& taulist, const arma::vec& g, const arma::vec& Ftip,
                            arma::vec& ddthetalist) const {
  const Impl& d = *impl_;
  d.check("ForwardDynamics", "thetalist", thetalist);
  d.check("ForwardDynamics", "dthetalist", dthetalist);
  d.check("ForwardDynamics", "taulist", taulist);
  d.check_g_ftip("ForwardDynamics", g, Ftip);
  if (ddthetalist.n_elem != d.chain.n) ddthetalist.set_size(d.chain.n);
  detail::aba(d.chain, detail::workspace(d.chain.n).data(), detail::view(thetalist),
              detail::view(dthetalist), detail::view(taulist), detail::view(g),
              detail::view(Ftip), ddthetalist.memptr(), 1, "Model::ForwardDynamics");
}

namespace {

/// Resizes `m` to rows×cols only if it has another shape.
void shape_output(arma::mat& m, arma::uword rows, arma::uword cols) {
  if (m.n_rows != rows || m.n_cols != cols) m.set_size(rows, cols);
}

}  // namespace

void Model::InverseDynamicsDerivatives(const arma::vec& thetalist, const arma::vec& dthetalist,
                                       const arma::vec& ddthetalist, const arma::vec& g,
                                       const arma::vec& Ftip, arma::mat& dtau_dtheta,
                                       arma::mat& dtau_ddtheta) const {
  const Impl& d = *impl_;
  const char* fn = "InverseDynamicsDerivatives";
  d.check(fn, "thetalist", thetalist);
  d.check(fn, "dthetalist", dthetalist);
  d.check(fn, "ddthetalist", ddthetalist);
  d.check_g_ftip(fn, g, Ftip);
  const std::size_t n = d.chain.n;
  shape_output(dtau_dtheta, n, n);
  shape_output(dtau_ddtheta, n, n);
  detail::rnea_derivatives(
      d.chain, detail::workspace(n).data(), detail::view(thetalist), detail::view(dthetalist),
      detail::view(ddthetalist), detail::view(g), detail::view(Ftip),
      detail::derivatives_workspace(detail::rnea_derivatives_scratch(n)), dtau_dtheta.memptr(),
      n, dtau_ddtheta.memptr(), n);
}

void Model::ForwardDynamicsDerivatives(const arma::vec& thetalist, const arma::vec& dthetalist,
                                       const arma::vec& taulist, const arma::vec& g,
                                       const arma::vec& Ftip, arma::mat& dddtheta_dtheta,
                                       arma::mat& dddtheta_ddtheta,
                                       arma::mat& dddtheta_dtau) const {
  const Impl& d = *impl_;
  const char* fn = "ForwardDynamicsDerivatives";
  d.check(fn, "thetalist", thetalist);
  d.check(fn, "dthetalist", dthetalist);
  d.check(fn, "taulist", taulist);
  d.check_g_ftip(fn, g, Ftip);
  const std::size_t n = d.chain.n;
  shape_output(dddtheta_dtheta, n, n);
  shape_output(dddtheta_ddtheta, n, n);
  shape_output(dddtheta_dtau, n, n);
  detail::aba_derivatives(
      d.chain, detail::workspace(n).data(), detail::view(thetalist), detail::view(dthetalist),
      detail::view(taulist), detail::view(g), detail::view(Ftip),
      detail::derivatives_workspace(detail::aba_derivatives_scratch(n)),
      dddtheta_dtheta.memptr(), n, dddtheta_ddtheta.memptr(), n, dddtheta_dtau.memptr(), n,
      "Model::ForwardDynamicsDerivatives");
}

void Model::EulerStepDerivatives(const arma::vec& thetalist, const arma::vec& dthetalist,
                                 const arma::vec& taulist, const arma::vec& g,
                                 const arma::vec& Ftip, double dt, arma::mat& A,
                                 arma::mat& B) const {
  const Impl& d = *impl_;
  const char* fn = "EulerStepDerivatives";
  d.check(fn, "thetalist", thetalist);
  d.check(fn, "dthetalist", dthetalist);
  d.check(fn, "taulist", taulist);
  d.check_g_ftip(fn, g, Ftip);
  if (!(dt > 0.0)) detail::check_dt("Model::EulerStepDerivatives", dt);
  const std::size_t n = d.chain.n;
  shape_output(A, 2 * n, 2 * n);
  shape_output(B, 2 * n, n);
  detail::euler_step_derivatives(
      d.chain, detail::workspace(n).data(), detail::view(thetalist), detail::view(dthetalist),
      detail::view(taulist), detail::view(g), detail::view(Ftip), dt,
      detail::derivatives_workspace(detail::aba_derivatives_scratch(n)), A.memptr(), B.memptr(),
      "Model::EulerStepDerivatives");
}

}  // namespace mr
