// Chapter 5: velocity kinematics (space and body Jacobians and their time derivatives),
// over the chain kernels.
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

arma::mat JacobianSpaceDot(const arma::mat& Slist, const arma::vec& thetalist,
                           const arma::vec& dthetalist) {
  const char* fn = "JacobianSpaceDot";
  check_jacobian(fn, "Slist", Slist, thetalist);
  detail::check_joint_vec(fn, "dthetalist", dthetalist, Slist.n_cols, "Slist");
  arma::mat Jdot(6, Slist.n_cols, arma::fill::none);
  detail::jacobian_space_dot(Slist.n_cols, detail::ListAxis{Slist.memptr()},
                             detail::view(thetalist), detail::view(dthetalist), Jdot.memptr());
  return Jdot;
}

arma::mat JacobianBodyDot(const arma::mat& Blist, const arma::vec& thetalist,
                          const arma::vec& dthetalist) {
  const char* fn = "JacobianBodyDot";
  check_jacobian(fn, "Blist", Blist, thetalist);
  detail::check_joint_vec(fn, "dthetalist", dthetalist, Blist.n_cols, "Blist");
  arma::mat Jdot(6, Blist.n_cols, arma::fill::none);
  detail::jacobian_body_dot(Blist.n_cols, detail::ListAxis{Blist.memptr()},
                            detail::view(thetalist), detail::view(dthetalist), Jdot.memptr());
  return Jdot;
}

}  // namespace mr
