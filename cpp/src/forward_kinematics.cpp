// Chapter 4: forward kinematics (product of exponentials), over the chain kernels.
// The home frame M is multiplied in as the 4×4 matrix product does (Eqs. 4.14, 4.16), so a
// caller's M whose bottom row is not (0, 0, 0, 1) gives the reference's value, bottom row
// included; with no joints T = M.
#include "modern_robotics/forward_kinematics.hpp"

#include "detail/chain.hpp"
#include "detail/checks.hpp"

namespace mr {

namespace {

void check_fk(const char* fn, const arma::mat& M, const char* list_name,
              const arma::mat& list, const arma::vec& thetalist) {
  detail::check_shape(fn, "M", M, 4, 4);
  detail::check_screw_list(fn, list_name, list);
  detail::check_joint_vec(fn, "thetalist", thetalist, list.n_cols, list_name);
}

arma::mat to_mat(const detail::Rp& T) {
  arma::mat out(4, 4, arma::fill::none);
  detail::store44(T, out.memptr());
  return out;
}

/// M · C for a 4×4 M and a rigid C = (R, p), as the 4×4 matrix product gives it: M's
/// bottom row is carried through (for a frame in SE(3) it stays (0, 0, 0, 1)), as in the
/// reference's np.dot.
arma::mat matrix_mul_rp(const arma::mat& M, const detail::Rp& c) {
  arma::mat out(4, 4, arma::fill::none);
  const double p[3] = {c.p.x, c.p.y, c.p.z};
  for (arma::uword i = 0; i < 4; ++i) {
    for (arma::uword j = 0; j < 3; ++j)
      out(i, j) = M(i, 0) * c.r.a[0][j] + M(i, 1) * c.r.a[1][j] + M(i, 2) * c.r.a[2][j];
    out(i, 3) = M(i, 0) * p[0] + M(i, 1) * p[1] + M(i, 2) * p[2] + M(i, 3);
  }
  return out;
}

/// C · M for a rigid C = (R, p) and a 4×4 M, as the 4×4 matrix product gives it: the
/// rigid product when M's bottom row is (0, 0, 0, 1), else every column (x; w) of M maps
/// to (R x + p w; w), so M's bottom row is kept.
arma::mat rp_mul_matrix(const detail::Rp& c, const arma::mat& M) {
  if (M(3, 0) == 0.0 && M(3, 1) == 0.0 && M(3, 2) == 0.0 && M(3, 3) == 1.0)
    return to_mat(c * detail::rp_of44(M.memptr()));
  arma::mat out = M;
  for (arma::uword j = 0; j < 4; ++j) {
    const double x[3] = {M(0, j), M(1, j), M(2, j)};
    const double w = M(3, j);
    const double p[3] = {c.p.x, c.p.y, c.p.z};
    for (int i = 0; i < 3; ++i)
      out(i, j) = c.r.a[i][0] * x[0] + c.r.a[i][1] * x[1] + c.r.a[i][2] * x[2] + p[i] * w;
  }
  return out;
}

}  // namespace

arma::mat FKinBody(const arma::mat& M, const arma::mat& Blist, const arma::vec& thetalist) {
  check_fk("FKinBody", M, "Blist", Blist, thetalist);
  if (Blist.n_cols == 0) return M;
  return matrix_mul_rp(M, detail::poe_space(Blist.n_cols, detail::ListAxis{Blist.memptr()},
                                            detail::view(thetalist)));
}

arma::mat FKinSpace(const arma::mat& M, const arma::mat& Slist, const arma::vec& thetalist) {
  check_fk("FKinSpace", M, "Slist", Slist, thetalist);
  if (Slist.n_cols == 0) return M;
  return rp_mul_matrix(detail::poe_space(Slist.n_cols, detail::ListAxis{Slist.memptr()},
                                         detail::view(thetalist)),
                       M);
}

}  // namespace mr
