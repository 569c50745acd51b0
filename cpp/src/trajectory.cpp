// Chapter 9: trajectory generation.
#include "modern_robotics/trajectory.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "detail/checks.hpp"
#include "detail/spatial.hpp"
#include "modern_robotics/rigid_body.hpp"

namespace mr {

namespace dd = detail;
using arma::uword;

namespace {

void check_tf(const char* fn, double Tf) { dd::check_positive(fn, "Tf", Tf); }

/// The domains shared by the three trajectories: Tf > 0, N ≥ 2, method ∈ {3, 5}.
void check_traj_domain(const char* fn, double Tf, int N, int method) {
  check_tf(fn, Tf);
  if (N < 2) {
    dd::fail_value(fn, "N must be ≥ 2 (got " + std::to_string(N) +
                           "): the samples are Tf/(N − 1) apart");
  }
  if (method != 3 && method != 5) {
    dd::fail_value(fn, "method must be 3 (cubic) or 5 (quintic) (got " +
                           std::to_string(method) + ")");
  }
}

void check_frame(const char* fn, const char* name, const arma::mat& X) {
  dd::check_shape(fn, name, X, 4, 4);
}

// The powers are taken with std::pow, as the reference's `(t / Tf) ** k` does: the
// polynomials cancel near s = 1, and trajectories differentiated numerically (the
// reference's InverseDynamicsTrajectory example divides by dt²) magnify the last bits.
double cubic(double Tf, double t) {
  const double r = 1.0 * t / Tf;
  return 3.0 * std::pow(r, 2.0) - 2.0 * std::pow(r, 3.0);
}

double quintic(double Tf, double t) {
  const double r = 1.0 * t / Tf;
  return 10.0 * std::pow(r, 3.0) - 15.0 * std::pow(r, 4.0) + 6.0 * std::pow(r, 5.0);
}

/// s at sample i: t_i = i·Tf/(N − 1).
double scaling(double Tf, int N, int method, int i) {
  const double timegap = Tf / (N - 1.0);
  const double t = timegap * i;
  return method == 3 ? cubic(Tf, t) : quintic(Tf, t);
}

/// N 4×4 frames, frame i written by fill(i, memptr); an N too large to allocate is
/// mr::invalid_value.
template <class Fill>
std::vector<arma::mat> frames(const char* fn, int N, const Fill& fill) {
  return dd::allocate_trajectory(fn, N, 1.0 * N * sizeof(arma::mat), [&] {
    std::vector<arma::mat> traj(static_cast<std::size_t>(N), arma::mat(4, 4, arma::fill::none));
    for (int i = 0; i < N; ++i) fill(i, traj[static_cast<std::size_t>(i)].memptr());
    return traj;
  });
}

}  // namespace

double CubicTimeScaling(double Tf, double t) {
  check_tf("CubicTimeScaling", Tf);
  return cubic(Tf, t);
}

double QuinticTimeScaling(double Tf, double t) {
  check_tf("QuinticTimeScaling", Tf);
  return quintic(Tf, t);
}

arma::mat JointTrajectory(const arma::vec& thetastart, const arma::vec& thetaend, double Tf,
                          int N, int method) {
  const char* fn = "JointTrajectory";
  if (thetaend.n_elem != thetastart.n_elem) {
    dd::fail_dim(fn, "thetaend has " + std::to_string(thetaend.n_elem) +
                         " entries but thetastart has " + std::to_string(thetastart.n_elem));
  }
  check_traj_domain(fn, Tf, N, method);
  const uword n = thetastart.n_elem;
  arma::mat traj = dd::allocate_trajectory(fn, N, 8.0 * N * n,
                                           [&] { return arma::mat(static_cast<uword>(N), n); });
  for (int i = 0; n > 0 && i < N; ++i) {  // n = 0: nothing to compute
    const double s = scaling(Tf, N, method, i);
    for (uword j = 0; j < n; ++j) {
      traj.at(static_cast<uword>(i), j) = s * thetaend[j] + (1.0 - s) * thetastart[j];
    }
  }
  return traj;
}

std::vector<arma::mat> ScrewTrajectory(const arma::mat& Xstart, const arma::mat& Xend,
                                       double Tf, int N, int method) {
  const char* fn = "ScrewTrajectory";
  check_frame(fn, "Xstart", Xstart);
  check_frame(fn, "Xend", Xend);
  check_traj_domain(fn, Tf, N, method);
  // The screw motion [S]θ = log(Xstart⁻¹ Xend), computed once (the reference recomputes
  // the same value at every sample). Each sample is e^{[S]θ s} of the scaled twist, as the
  // reference's MatrixExp6(log · s): at s = 0 it is Xstart exactly, even where ‖ω‖ is so
  // small (subnormal) that the unit screw's v/‖ω‖ overflows.
  const dd::Rp X0 = dd::rp_of44(Xstart.memptr());
  const dd::V6 S = dd::log6(X0.inv() * dd::rp_of44(Xend.memptr()));
  return frames(fn, N, [&](int i, double* out) {
    const double s = scaling(Tf, N, method, i);
    dd::store44(X0 * dd::exp6(dd::V6{S.w * s, S.v * s}), out);
  });
}

std::vector<arma::mat> CartesianTrajectory(const arma::mat& Xstart, const arma::mat& Xend,
                                           double Tf, int N, int method) {
  const char* fn = "CartesianTrajectory";
  check_frame(fn, "Xstart", Xstart);
  check_frame(fn, "Xend", Xend);
  check_traj_domain(fn, Tf, N, method);
  const dd::Rp Xs = dd::rp_of44(Xstart.memptr());
  const dd::Rp Xe = dd::rp_of44(Xend.memptr());
  dd::Rp Rs;  // the rotations alone
  Rs.r = Xs.r;
  const dd::Screw W = dd::screw_of(dd::V6{dd::log3(dd::mul(dd::transpose(Xs.r), Xe.r)).wt, {}});
  return frames(fn, N, [&](int i, double* out) {
    const double s = scaling(Tf, N, method, i);
    dd::Rp X = Rs * dd::screw_exp(W, s);
    X.p = Xe.p * s + Xs.p * (1.0 - s);
    dd::store44(X, out);
  });
}

}  // namespace mr
