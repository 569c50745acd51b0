// The Rust backend's bodies of <modern_robotics/rigid_body.hpp> (declarations and their
// documentation are there): each function checks what the C ABI cannot see (the shapes of
// fixed-size arguments passed as plain pointers), calls the mr_ function of
// <modern_robotics.h> and turns a failed status into the mr:: exception of its category.
// Included by that header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_RIGID_BODY_HXX
#define MODERN_ROBOTICS_RUST_RIGID_BODY_HXX

#include <armadillo>
#include <utility>
#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

inline bool NearZero(double z) noexcept {
  bool out = false;
  return mr_near_zero(z, &out) == MR_STATUS_OK ? out : (z < kNearZeroTol && z > -kNearZeroTol);
}

inline arma::vec Normalize(const arma::vec& V) {
  arma::vec out(V.n_elem);
  detail::check(mr_normalize(V.memptr(), V.n_elem, out.memptr(), out.n_elem));
  return out;
}

inline arma::mat RotInv(const arma::mat& R) {
  detail::expect_shape("RotInv", "R", R, 3, 3);
  arma::mat out(3, 3);
  detail::check(mr_rot_inv(R.memptr(), out.memptr()));
  return out;
}

inline arma::mat VecToso3(const arma::vec& omg) {
  detail::expect_len("VecToso3", "omg", omg, 3);
  arma::mat out(3, 3);
  detail::check(mr_vec_to_so3(omg.memptr(), out.memptr()));
  return out;
}

inline arma::vec so3ToVec(const arma::mat& so3mat) {
  detail::expect_shape("so3ToVec", "so3mat", so3mat, 3, 3);
  arma::vec out(3);
  detail::check(mr_so3_to_vec(so3mat.memptr(), out.memptr()));
  return out;
}

inline std::pair<arma::vec, double> AxisAng3(const arma::vec& expc3) {
  detail::expect_len("AxisAng3", "expc3", expc3, 3);
  arma::vec axis(3);
  double theta = 0.0;
  detail::check(mr_axis_ang3(expc3.memptr(), axis.memptr(), &theta));
  return {axis, theta};
}

inline arma::mat MatrixExp3(const arma::mat& so3mat) {
  detail::expect_shape("MatrixExp3", "so3mat", so3mat, 3, 3);
  arma::mat out(3, 3);
  detail::check(mr_matrix_exp3(so3mat.memptr(), out.memptr()));
  return out;
}

inline arma::mat MatrixLog3(const arma::mat& R) {
  detail::expect_shape("MatrixLog3", "R", R, 3, 3);
  arma::mat out(3, 3);
  detail::check(mr_matrix_log3(R.memptr(), out.memptr()));
  return out;
}

inline arma::mat RpToTrans(const arma::mat& R, const arma::vec& p) {
  detail::expect_shape("RpToTrans", "R", R, 3, 3);
  detail::expect_len("RpToTrans", "p", p, 3);
  arma::mat out(4, 4);
  detail::check(mr_rp_to_trans(R.memptr(), p.memptr(), out.memptr()));
  return out;
}

inline std::pair<arma::mat, arma::vec> TransToRp(const arma::mat& T) {
  detail::expect_shape("TransToRp", "T", T, 4, 4);
  arma::mat R(3, 3);
  arma::vec p(3);
  detail::check(mr_trans_to_rp(T.memptr(), R.memptr(), p.memptr()));
  return {R, p};
}

inline arma::mat TransInv(const arma::mat& T) {
  detail::expect_shape("TransInv", "T", T, 4, 4);
  arma::mat out(4, 4);
  detail::check(mr_trans_inv(T.memptr(), out.memptr()));
  return out;
}

inline arma::mat VecTose3(const arma::vec& V) {
  detail::expect_len("VecTose3", "V", V, 6);
  arma::mat out(4, 4);
  detail::check(mr_vec_to_se3(V.memptr(), out.memptr()));
  return out;
}

inline arma::vec se3ToVec(const arma::mat& se3mat) {
  detail::expect_shape("se3ToVec", "se3mat", se3mat, 4, 4);
  arma::vec out(6);
  detail::check(mr_se3_to_vec(se3mat.memptr(), out.memptr()));
  return out;
}

inline arma::mat Adjoint(const arma::mat& T) {
  detail::expect_shape("Adjoint", "T", T, 4, 4);
  arma::mat out(6, 6);
  detail::check(mr_adjoint(T.memptr(), out.memptr()));
  return out;
}

inline arma::vec ScrewToAxis(const arma::vec& q, const arma::vec& s, double h) {
  detail::expect_len("ScrewToAxis", "q", q, 3);
  detail::expect_len("ScrewToAxis", "s", s, 3);
  arma::vec out(6);
  detail::check(mr_screw_to_axis(q.memptr(), s.memptr(), h, out.memptr()));
  return out;
}

inline std::pair<arma::vec, double> AxisAng6(const arma::vec& expc6) {
  detail::expect_len("AxisAng6", "expc6", expc6, 6);
  arma::vec S(6);
  double theta = 0.0;
  detail::check(mr_axis_ang6(expc6.memptr(), S.memptr(), &theta));
  return {S, theta};
}

inline arma::mat MatrixExp6(const arma::mat& se3mat) {
  detail::expect_shape("MatrixExp6", "se3mat", se3mat, 4, 4);
  arma::mat out(4, 4);
  detail::check(mr_matrix_exp6(se3mat.memptr(), out.memptr()));
  return out;
}

inline arma::mat MatrixLog6(const arma::mat& T) {
  detail::expect_shape("MatrixLog6", "T", T, 4, 4);
  arma::mat out(4, 4);
  detail::check(mr_matrix_log6(T.memptr(), out.memptr()));
  return out;
}

inline arma::mat ProjectToSO3(const arma::mat& mat) {
  detail::expect_shape("ProjectToSO3", "mat", mat, 3, 3);
  arma::mat out(3, 3);
  detail::check(mr_project_to_so3(mat.memptr(), out.memptr()));
  return out;
}

inline arma::mat ProjectToSE3(const arma::mat& mat) {
  detail::expect_shape("ProjectToSE3", "mat", mat, 4, 4);
  arma::mat out(4, 4);
  detail::check(mr_project_to_se3(mat.memptr(), out.memptr()));
  return out;
}

inline double DistanceToSO3(const arma::mat& mat) {
  detail::expect_shape("DistanceToSO3", "mat", mat, 3, 3);
  double out = 0.0;
  detail::check(mr_distance_to_so3(mat.memptr(), &out));
  return out;
}

inline double DistanceToSE3(const arma::mat& mat) {
  detail::expect_shape("DistanceToSE3", "mat", mat, 4, 4);
  double out = 0.0;
  detail::check(mr_distance_to_se3(mat.memptr(), &out));
  return out;
}

inline bool TestIfSO3(const arma::mat& mat) {
  detail::expect_shape("TestIfSO3", "mat", mat, 3, 3);
  bool out = false;
  detail::check(mr_test_if_so3(mat.memptr(), &out));
  return out;
}

inline bool TestIfSE3(const arma::mat& mat) {
  detail::expect_shape("TestIfSE3", "mat", mat, 4, 4);
  bool out = false;
  detail::check(mr_test_if_se3(mat.memptr(), &out));
  return out;
}

inline arma::mat ad(const arma::vec& V) {
  detail::expect_len("ad", "V", V, 6);
  arma::mat out(6, 6);
  detail::check(mr_ad(V.memptr(), out.memptr()));
  return out;
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_RIGID_BODY_HXX
