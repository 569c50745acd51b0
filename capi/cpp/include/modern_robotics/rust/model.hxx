// The Rust backend's bodies of <modern_robotics/model.hpp> (the declaration and its
// documentation are there): mr::Model over an `mr_model` handle of the C ABI. The layer
// holds the handle and the robot's description (to open a new handle on copy) and no
// scratch of its own: every method passes the caller's outputs straight to the C ABI,
// whose model functions keep their scratch per thread. Included by that header when
// MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_MODEL_HXX
#define MODERN_ROBOTICS_RUST_MODEL_HXX

#include <armadillo>
#include <cstddef>
#include <memory>
#include <vector>

#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

/// The Rust backend's state of a Model: an open handle and what it was built from.
struct Model::Impl {
  arma::mat M, Slist;
  std::vector<arma::mat> Mlist, Glist;
  mr_model* handle = nullptr;
  std::size_t n = 0;

  Impl(const arma::mat& M_, const arma::mat& Slist_, const std::vector<arma::mat>& Mlist_,
       const std::vector<arma::mat>& Glist_)
      : M(M_), Slist(Slist_), Mlist(Mlist_), Glist(Glist_) {
    detail::expect_shape("Model", "M", M, 4, 4);
    const std::vector<double> m = detail::pack("Model", "Mlist", Mlist, 4, 4);
    const std::vector<double> gl = detail::pack("Model", "Glist", Glist, 6, 6);
    detail::check(mr_model_new(M.memptr(), Slist.memptr(), Slist.n_rows, Slist.n_cols,
                               m.data(), Mlist.size(), gl.data(), Glist.size(), &handle));
    const mr_status st = mr_model_dof(handle, &n);
    if (st != MR_STATUS_OK) {
      mr_model_free(handle);
      detail::throw_status(st);
    }
  }
  Impl(const Impl& o) : Impl(o.M, o.Slist, o.Mlist, o.Glist) {}
  Impl& operator=(const Impl&) = delete;
  ~Impl() { mr_model_free(handle); }
};

inline Model::Model(const arma::mat& M, const arma::mat& Slist,
                    const std::vector<arma::mat>& Mlist, const std::vector<arma::mat>& Glist)
    : impl_(std::make_unique<Impl>(M, Slist, Mlist, Glist)) {}
inline Model::~Model() = default;
inline Model::Model(const Model& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
inline Model& Model::operator=(const Model& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
inline Model::Model(Model&&) noexcept = default;
inline Model& Model::operator=(Model&&) noexcept = default;

inline std::size_t Model::dof() const { return impl_->n; }

inline void Model::FKinSpace(const arma::vec& thetalist, arma::mat& T) const {
  if (T.n_rows != 4 || T.n_cols != 4) T.set_size(4, 4);
  detail::check(mr_model_fkin_space(impl_->handle, thetalist.memptr(), thetalist.n_elem,
                                    T.memptr()));
}

inline void Model::JacobianSpace(const arma::vec& thetalist, arma::mat& Js) const {
  const std::size_t n = impl_->n;
  if (Js.n_rows != 6 || Js.n_cols != n) Js.set_size(6, n);
  detail::check(mr_model_jacobian_space(impl_->handle, thetalist.memptr(), thetalist.n_elem,
                                        Js.memptr(), Js.n_elem));
}

inline void Model::InverseDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                                   const arma::vec& ddthetalist, const arma::vec& g,
                                   const arma::vec& Ftip, arma::vec& taulist) const {
  detail::expect_len("Model::InverseDynamics", "g", g, 3);
  detail::expect_len("Model::InverseDynamics", "Ftip", Ftip, 6);
  const std::size_t n = impl_->n;
  if (taulist.n_elem != n) taulist.set_size(n);
  detail::check(mr_model_inverse_dynamics(
      impl_->handle, thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
      dthetalist.n_elem, ddthetalist.memptr(), ddthetalist.n_elem, g.memptr(), Ftip.memptr(),
      taulist.memptr(), taulist.n_elem));
}

inline void Model::MassMatrix(const arma::vec& thetalist, arma::mat& Mmat) const {
  const std::size_t n = impl_->n;
  if (Mmat.n_rows != n || Mmat.n_cols != n) Mmat.set_size(n, n);
  detail::check(mr_model_mass_matrix(impl_->handle, thetalist.memptr(), thetalist.n_elem,
                                     Mmat.memptr(), Mmat.n_elem));
}

inline void Model::ForwardDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                                   const arma::vec& taulist, const arma::vec& g,
                                   const arma::vec& Ftip, arma::vec& ddthetalist) const {
  detail::expect_len("Model::ForwardDynamics", "g", g, 3);
  detail::expect_len("Model::ForwardDynamics", "Ftip", Ftip, 6);
  const std::size_t n = impl_->n;
  if (ddthetalist.n_elem != n) ddthetalist.set_size(n);
  detail::check(mr_model_forward_dynamics(
      impl_->handle, thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
      dthetalist.n_elem, taulist.memptr(), taulist.n_elem, g.memptr(), Ftip.memptr(),
      ddthetalist.memptr(), ddthetalist.n_elem));
}

inline void Model::InverseDynamicsDerivatives(const arma::vec& thetalist,
                                              const arma::vec& dthetalist,
                                              const arma::vec& ddthetalist, const arma::vec& g,
                                              const arma::vec& Ftip, arma::mat& dtau_dtheta,
                                              arma::mat& dtau_ddtheta) const {
  detail::expect_len("Model::InverseDynamicsDerivatives", "g", g, 3);
  detail::expect_len("Model::InverseDynamicsDerivatives", "Ftip", Ftip, 6);
  const std::size_t n = impl_->n;
  if (dtau_dtheta.n_rows != n || dtau_dtheta.n_cols != n) dtau_dtheta.set_size(n, n);
  if (dtau_ddtheta.n_rows != n || dtau_ddtheta.n_cols != n) dtau_ddtheta.set_size(n, n);
  detail::check(mr_model_inverse_dynamics_derivatives(
      impl_->handle, thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
      dthetalist.n_elem, ddthetalist.memptr(), ddthetalist.n_elem, g.memptr(), Ftip.memptr(),
      dtau_dtheta.memptr(), dtau_dtheta.n_elem, dtau_ddtheta.memptr(), dtau_ddtheta.n_elem));
}

inline void Model::ForwardDynamicsDerivatives(const arma::vec& thetalist,
                                              const arma::vec& dthetalist,
                                              const arma::vec& taulist, const arma::vec& g,
                                              const arma::vec& Ftip, arma::mat& dddtheta_dtheta,
                                              arma::mat& dddtheta_ddtheta,
                                              arma::mat& dddtheta_dtau) const {
  detail::expect_len("Model::ForwardDynamicsDerivatives", "g", g, 3);
  detail::expect_len("Model::ForwardDynamicsDerivatives", "Ftip", Ftip, 6);
  const std::size_t n = impl_->n;
  for (arma::mat* m : {&dddtheta_dtheta, &dddtheta_ddtheta, &dddtheta_dtau}) {
    if (m->n_rows != n || m->n_cols != n) m->set_size(n, n);
  }
  detail::check(mr_model_forward_dynamics_derivatives(
      impl_->handle, thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
      dthetalist.n_elem, taulist.memptr(), taulist.n_elem, g.memptr(), Ftip.memptr(),
      dddtheta_dtheta.memptr(), dddtheta_dtheta.n_elem, dddtheta_ddtheta.memptr(),
      dddtheta_ddtheta.n_elem, dddtheta_dtau.memptr(), dddtheta_dtau.n_elem));
}

inline void Model::EulerStepDerivatives(const arma::vec& thetalist, const arma::vec& dthetalist,
                                        const arma::vec& taulist, const arma::vec& g,
                                        const arma::vec& Ftip, double dt, arma::mat& A,
                                        arma::mat& B) const {
  detail::expect_len("Model::EulerStepDerivatives", "g", g, 3);
  detail::expect_len("Model::EulerStepDerivatives", "Ftip", Ftip, 6);
  const std::size_t n = impl_->n;
  if (A.n_rows != 2 * n || A.n_cols != 2 * n) A.set_size(2 * n, 2 * n);
  if (B.n_rows != 2 * n || B.n_cols != n) B.set_size(2 * n, n);
  detail::check(mr_model_euler_step_derivatives(
      impl_->handle, thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
      dthetalist.n_elem, taulist.memptr(), taulist.n_elem, g.memptr(), Ftip.memptr(), dt,
      A.memptr(), A.n_elem, B.memptr(), B.n_elem));
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_MODEL_HXX
