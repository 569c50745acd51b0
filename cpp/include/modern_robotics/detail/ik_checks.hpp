// The argument checks of mr::IkSolver (private to the library: included by both backends'
// bodies, the C++ library's ik_robust.cpp and the Rust backend's rust/ik_robust.hxx, so that
// the two throw the same exception with the same message for every bad input; the Rust
// backend checks here because the C++ API spells "no limit" std::nullopt, which the C ABI's
// options struct cannot). The shape checks stay with each backend's own shape helpers;
// their messages are the crate's.
#ifndef MODERN_ROBOTICS_DETAIL_IK_CHECKS_HPP
#define MODERN_ROBOTICS_DETAIL_IK_CHECKS_HPP

#include <armadillo>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "modern_robotics/detail/format.hpp"
#include "modern_robotics/errors.hpp"
#include "modern_robotics/ik_robust.hpp"

namespace mr::detail::ik {

/// How far from rigid a target may be (‖RᵀR − I‖_F, the bottom row's deviation).
inline constexpr double kRigidTol = 1e-6;
/// The longest time budget, one day: it keeps the deadline representable on the
/// nanosecond clock (which overflows past about 9.2e9 s).
inline constexpr double kMaxTimeS = 86400.0;

/// invalid_value naming `what[i]` when an entry of x (len doubles) is not finite.
inline void check_finite(const char* f, const char* what, const double* x, std::size_t len) {
  for (std::size_t i = 0; i < len; ++i)
    if (!std::isfinite(x[i]))
      throw invalid_value(std::string(f) + ": " + what + "[" + std::to_string(i) + "] = " +
                          fmt_g(x[i]) + " is not finite");
}

/// invalid_value for joint limits that are NaN, crossed or admit no value (n joints).
inline void check_limits(const char* f, const arma::vec& lower, const arma::vec& upper,
                         std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = lower(i), hi = upper(i);
    if (std::isnan(lo) || std::isnan(hi))
      throw invalid_value(std::string(f) + ": joint " + std::to_string(i) + ": a limit is NaN");
    if (lo > hi)
      throw invalid_value(std::string(f) + ": joint " + std::to_string(i) + ": lower = " +
                          fmt_g(lo) + " > upper = " + fmt_g(hi));
    if (lo == std::numeric_limits<double>::infinity() ||
        hi == -std::numeric_limits<double>::infinity())
      throw invalid_value(std::string(f) + ": joint " + std::to_string(i) + ": limits [" +
                          fmt_g(lo) + ", " + fmt_g(hi) + "] admit no value");
  }
}

/// invalid_value for options no search can run with: a tolerance not positive and finite,
/// a time budget outside (0, kMaxTimeS], an iteration cap of 0, or neither budget nor cap.
inline void check_options(const char* f, const IkOptions& o) {
  auto ok = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (o.tolerance.kind == IkTolerance::Kind::Components) {
    if (!ok(o.tolerance.components))
      throw invalid_value(std::string(f) + ": tolerance = " + fmt_g(o.tolerance.components) +
                          " must be a positive finite number");
  } else if (!(ok(o.tolerance.eomg) && ok(o.tolerance.ev))) {
    throw invalid_value(std::string(f) + ": eomg = " + fmt_g(o.tolerance.eomg) +
                        ", ev = " + fmt_g(o.tolerance.ev) + " must be positive finite numbers");
  }
  if (o.max_time_s && !(*o.max_time_s > 0.0 && *o.max_time_s <= kMaxTimeS))
    throw invalid_value(std::string(f) + ": max_time_s = " + fmt_g(*o.max_time_s) +
                        " must be a number of seconds in (0, 86400] (use std::nullopt for no "
                        "limit)");
  if (o.max_iterations && *o.max_iterations == 0)
    throw invalid_value(std::string(f) + ": max_iterations = 0 (leave it empty for no cap)");
  if (!o.max_time_s && !o.max_iterations)
    throw invalid_value(std::string(f) +
                        ": neither a time budget nor an iteration cap: the search would not end");
}

/// invalid_value unless the 4×4 T is rigid to kRigidTol (‖RᵀR − I‖_F, det R > 0, bottom
/// row (0, 0, 0, 1)); then every guess[i] must lie within [lower[i], upper[i]].
inline void check_target_and_guess(const char* f, const arma::mat& T, const arma::vec& guess,
                                   const double* lower, const double* upper, std::size_t n) {
  double rd[9];  // R row-major
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rd[3 * i + j] = T(i, j);
  double off = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double rtr = rd[i] * rd[j] + rd[3 + i] * rd[3 + j] + rd[6 + i] * rd[6 + j];
      const double d = rtr - (i == j ? 1.0 : 0.0);
      off += d * d;
    }
  off = std::sqrt(off);
  const double bottom =
      std::abs(T(3, 0)) + std::abs(T(3, 1)) + std::abs(T(3, 2)) + std::abs(T(3, 3) - 1.0);
  const double det = rd[0] * (rd[4] * rd[8] - rd[5] * rd[7]) -
                     rd[1] * (rd[3] * rd[8] - rd[5] * rd[6]) +
                     rd[2] * (rd[3] * rd[7] - rd[4] * rd[6]);
  if (!(off <= kRigidTol && bottom <= kRigidTol && det > 0.0))
    throw invalid_value(std::string(f) + ": T is not a rigid transform (|RtR - I| = " +
                        fmt_g(off) + ", det R = " + fmt_g(det) + ", bottom row off by " +
                        fmt_g(bottom) + ")");
  for (std::size_t i = 0; i < n; ++i)
    if (!(guess(i) >= lower[i] && guess(i) <= upper[i]))
      throw invalid_value(std::string(f) + ": guess[" + std::to_string(i) + "] = " +
                          fmt_g(guess(i)) + " is outside the limits [" + fmt_g(lower[i]) +
                          ", " + fmt_g(upper[i]) + "]");
}

}  // namespace mr::detail::ik

#endif  // MODERN_ROBOTICS_DETAIL_IK_CHECKS_HPP
