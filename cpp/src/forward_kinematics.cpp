// Chapter 4: forward kinematics (product of exponentials), over the chain kernels.
#include "modern_robotics/forward_kinematics.hpp"

#include "detail/chain.hpp"
#include "detail/checks.hpp"

namespace mr {

namespace {

void check_fk(const char* fn, const arma::mat& M, const char* list_name,
              const arma::mat& list, const arma::vec& thetalist) {
  detail::require_shape(fn, "M", M, 4, 4);
  detail::require_screw_list(fn, list_name, list);
  detail::require_joint_vector(fn, "thetalist", thetalist, list_name, list.n_cols);
}

arma::mat to_mat(const detail::Rp& T) {
  arma::mat out(4, 4, arma::fill::none);
  detail::store44(T, out.memptr());
  return out;
}

}  // namespace

arma::mat FKinBody(const arma::mat& M, const arma::mat& Blist, const arma::vec& thetalist) {
  check_fk("FKinBody", M, "Blist", Blist, thetalist);
  return to_mat(detail::fk_body(detail::rp_of44(M.memptr()), Blist.n_cols,
                                detail::ListAxis{Blist.memptr()}, detail::view(thetalist)));
}

arma::mat FKinSpace(const arma::mat& M, const arma::mat& Slist, const arma::vec& thetalist) {
  check_fk("FKinSpace", M, "Slist", Slist, thetalist);
  return to_mat(detail::poe_space(Slist.n_cols, detail::ListAxis{Slist.memptr()},
                                  detail::view(thetalist)) *
                detail::rp_of44(M.memptr()));
}

}  // namespace mr
