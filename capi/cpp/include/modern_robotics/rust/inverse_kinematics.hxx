// The Rust backend's bodies of <modern_robotics/inverse_kinematics.hpp> (declarations and their
// documentation are there): each function checks what the C ABI cannot see (the shapes of
// fixed-size arguments passed as plain pointers), calls the mr_ function of
// <modern_robotics.h> and turns a failed status into the mr:: exception of its category.
// Included by that header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_INVERSE_KINEMATICS_HXX
#define MODERN_ROBOTICS_RUST_INVERSE_KINEMATICS_HXX

#include <armadillo>
#include <utility>
#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

inline std::pair<arma::vec, bool> IKinBody(const arma::mat& Blist, const arma::mat& M,
                                           const arma::mat& T, const arma::vec& thetalist0,
                                           double eomg, double ev) {
  detail::expect_shape("IKinBody", "M", M, 4, 4);
  detail::expect_shape("IKinBody", "T", T, 4, 4);
  arma::vec theta(Blist.n_cols);
  bool ok = false;
  detail::check(mr_ikin_body(Blist.memptr(), Blist.n_rows, Blist.n_cols, M.memptr(),
                             T.memptr(), thetalist0.memptr(), thetalist0.n_elem, eomg, ev,
                             theta.memptr(), theta.n_elem, &ok));
  return {theta, ok};
}

inline std::pair<arma::vec, bool> IKinSpace(const arma::mat& Slist, const arma::mat& M,
                                            const arma::mat& T, const arma::vec& thetalist0,
                                            double eomg, double ev) {
  detail::expect_shape("IKinSpace", "M", M, 4, 4);
  detail::expect_shape("IKinSpace", "T", T, 4, 4);
  arma::vec theta(Slist.n_cols);
  bool ok = false;
  detail::check(mr_ikin_space(Slist.memptr(), Slist.n_rows, Slist.n_cols, M.memptr(),
                              T.memptr(), thetalist0.memptr(), thetalist0.n_elem, eomg, ev,
                              theta.memptr(), theta.n_elem, &ok));
  return {theta, ok};
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_INVERSE_KINEMATICS_HXX
