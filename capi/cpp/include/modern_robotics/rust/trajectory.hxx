// The Rust backend's bodies of <modern_robotics/trajectory.hpp> (declarations and their
// documentation are there): each function checks what the C ABI cannot see (the shapes of
// fixed-size arguments passed as plain pointers), calls the mr_ function of
// <modern_robotics.h> and turns a failed status into the mr:: exception of its category.
// Included by that header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_TRAJECTORY_HXX
#define MODERN_ROBOTICS_RUST_TRAJECTORY_HXX

#include <armadillo>
#include <cstddef>
#include <algorithm>
#include <vector>
#include "modern_robotics/detail/capi_bridge.hpp"

namespace mr {

inline double CubicTimeScaling(double Tf, double t) {
  double s = 0.0;
  detail::check(mr_cubic_time_scaling(Tf, t, &s));
  return s;
}

inline double QuinticTimeScaling(double Tf, double t) {
  double s = 0.0;
  detail::check(mr_quintic_time_scaling(Tf, t, &s));
  return s;
}

inline arma::mat JointTrajectory(const arma::vec& thetastart, const arma::vec& thetaend,
                                 double Tf, int N, int method) {
  const std::size_t rows = detail::count_arg(N);
  arma::mat traj = detail::allocate("JointTrajectory", 8.0 * rows * thetastart.n_elem, [&] {
    return arma::mat(rows, thetastart.n_elem, arma::fill::none);
  });
  detail::check_counts(
      mr_joint_trajectory(thetastart.memptr(), thetastart.n_elem, thetaend.memptr(),
                          thetaend.n_elem, Tf, rows, detail::method_arg(method), traj.memptr(),
                          traj.n_elem),
      {{"N", N}, {"method", method}});
  return traj;
}

inline std::vector<arma::mat> ScrewTrajectory(const arma::mat& Xstart, const arma::mat& Xend,
                                              double Tf, int N, int method) {
  detail::expect_shape("ScrewTrajectory", "Xstart", Xstart, 4, 4);
  detail::expect_shape("ScrewTrajectory", "Xend", Xend, 4, 4);
  const std::size_t n = detail::count_arg(N);
  std::vector<double> buf =
      detail::allocate("ScrewTrajectory", 128.0 * n, [&] { return std::vector<double>(16 * n); });
  std::vector<arma::mat> frames = detail::allocate(
      "ScrewTrajectory", 1.0 * n * sizeof(arma::mat), [&] { return std::vector<arma::mat>(n, arma::mat(4, 4, arma::fill::none)); });
  detail::check_counts(mr_screw_trajectory(Xstart.memptr(), Xend.memptr(), Tf, n,
                                    detail::method_arg(method), buf.data(), buf.size()),
                       {{"N", N}, {"method", method}});
  for (std::size_t i = 0; i < n; ++i) std::copy(buf.data() + 16 * i, buf.data() + 16 * (i + 1), frames[i].memptr());
  return frames;
}

inline std::vector<arma::mat> CartesianTrajectory(const arma::mat& Xstart,
                                                  const arma::mat& Xend, double Tf, int N,
                                                  int method) {
  detail::expect_shape("CartesianTrajectory", "Xstart", Xstart, 4, 4);
  detail::expect_shape("CartesianTrajectory", "Xend", Xend, 4, 4);
  const std::size_t n = detail::count_arg(N);
  std::vector<double> buf =
      detail::allocate("CartesianTrajectory", 128.0 * n, [&] { return std::vector<double>(16 * n); });
  std::vector<arma::mat> frames = detail::allocate(
      "CartesianTrajectory", 1.0 * n * sizeof(arma::mat), [&] { return std::vector<arma::mat>(n, arma::mat(4, 4, arma::fill::none)); });
  detail::check_counts(mr_cartesian_trajectory(Xstart.memptr(), Xend.memptr(), Tf, n,
                                        detail::method_arg(method), buf.data(), buf.size()),
                       {{"N", N}, {"method", method}});
  for (std::size_t i = 0; i < n; ++i) std::copy(buf.data() + 16 * i, buf.data() + 16 * (i + 1), frames[i].memptr());
  return frames;
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_TRAJECTORY_HXX
