// The Rust backend's bodies of <modern_robotics/forward_kinematics.hpp> (declarations and their
// documentation are there): each function checks what the C ABI cannot see (the shapes of
// fixed-size arguments passed as plain pointers), calls the mr_ function of
// <modern_robotics.h> and turns a failed status into the mr:: exception of its category.
// Included by that header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_FORWARD_KINEMATICS_HXX
#define MODERN_ROBOTICS_RUST_FORWARD_KINEMATICS_HXX

#include <armadillo>
#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

inline arma::mat FKinBody(const arma::mat& M, const arma::mat& Blist,
                          const arma::vec& thetalist) {
  detail::expect_shape("FKinBody", "M", M, 4, 4);
  arma::mat T(4, 4);
  detail::check(mr_fkin_body(M.memptr(), Blist.memptr(), Blist.n_rows, Blist.n_cols,
                             thetalist.memptr(), thetalist.n_elem, T.memptr()));
  return T;
}

inline arma::mat FKinSpace(const arma::mat& M, const arma::mat& Slist,
                           const arma::vec& thetalist) {
  detail::expect_shape("FKinSpace", "M", M, 4, 4);
  arma::mat T(4, 4);
  detail::check(mr_fkin_space(M.memptr(), Slist.memptr(), Slist.n_rows, Slist.n_cols,
                              thetalist.memptr(), thetalist.n_elem, T.memptr()));
  return T;
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_FORWARD_KINEMATICS_HXX
