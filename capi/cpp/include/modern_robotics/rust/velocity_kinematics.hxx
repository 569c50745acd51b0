// The Rust backend's bodies of <modern_robotics/velocity_kinematics.hpp> (declarations and their
// documentation are there): each function checks what the C ABI cannot see (the shapes of
// fixed-size arguments passed as plain pointers), calls the mr_ function of
// <modern_robotics.h> and turns a failed status into the mr:: exception of its category.
// Included by that header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_VELOCITY_KINEMATICS_HXX
#define MODERN_ROBOTICS_RUST_VELOCITY_KINEMATICS_HXX

#include <armadillo>
#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

inline arma::mat JacobianBody(const arma::mat& Blist, const arma::vec& thetalist) {
  arma::mat J(6, Blist.n_cols);
  detail::check(mr_jacobian_body(Blist.memptr(), Blist.n_rows, Blist.n_cols,
                                 thetalist.memptr(), thetalist.n_elem, J.memptr(), J.n_elem));
  return J;
}

inline arma::mat JacobianSpace(const arma::mat& Slist, const arma::vec& thetalist) {
  arma::mat J(6, Slist.n_cols);
  detail::check(mr_jacobian_space(Slist.memptr(), Slist.n_rows, Slist.n_cols,
                                  thetalist.memptr(), thetalist.n_elem, J.memptr(), J.n_elem));
  return J;
}

inline arma::mat JacobianSpaceDot(const arma::mat& Slist, const arma::vec& thetalist,
                                  const arma::vec& dthetalist) {
  arma::mat J(6, Slist.n_cols);
  detail::check(mr_jacobian_space_dot(Slist.memptr(), Slist.n_rows, Slist.n_cols,
                                      thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
                                      dthetalist.n_elem, J.memptr(), J.n_elem));
  return J;
}

inline arma::mat JacobianBodyDot(const arma::mat& Blist, const arma::vec& thetalist,
                                 const arma::vec& dthetalist) {
  arma::mat J(6, Blist.n_cols);
  detail::check(mr_jacobian_body_dot(Blist.memptr(), Blist.n_rows, Blist.n_cols,
                                     thetalist.memptr(), thetalist.n_elem, dthetalist.memptr(),
                                     dthetalist.n_elem, J.memptr(), J.n_elem));
  return J;
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_VELOCITY_KINEMATICS_HXX
