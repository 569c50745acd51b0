// Chapter 5: velocity kinematics (space and body Jacobians), over the chain kernels.
#include "modern_robotics/velocity_kinematics.hpp"

#include "detail/chain.hpp"
#include "detail/checks.hpp"

namespace mr {

namespace {

void check_jacobian(const char* fn, const char* list_name, const arma::mat& list,
                    const arma::vec& thetalist) {
  detail::check_screw_list(fn, list_name, list);
  detail::check_joint_vec(fn, "thetalist", thetalist, list.n_cols, list_name);
}

}  // namespace

arma::mat JacobianBody(const arma::mat& Blist, const arma::vec& thetalist) {
  check_jacobian("JacobianBody", "Blist", Blist, thetalist);
  arma::mat Jb(6, Blist.n_cols, arma::fill::none);
  detail::jacobian_body(Blist.n_cols, detail::ListAxis{Blist.memptr()},
                        detail::view(thetalist), Jb.memptr());
  return Jb;
}

arma::mat JacobianSpace(const arma::mat& Slist, const arma::vec& thetalist) {
  check_jacobian("JacobianSpace", "Slist", Slist, thetalist);
  arma::mat Js(6, Slist.n_cols, arma::fill::none);
  detail::jacobian_space(Slist.n_cols, detail::ListAxis{Slist.memptr()},
                         detail::view(thetalist), Js.memptr());
  return Js;
}

}  // namespace mr
