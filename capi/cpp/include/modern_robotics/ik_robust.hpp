/// \file ik_robust.hpp
/// \brief `mr::IkSolver` over the C ABI's `mr_ik_solver` handle: the same types, class and
/// functions as the C++ library's `<modern_robotics/ik_robust.hpp>`, so a program using it
/// builds against `modern_robotics::cpp` and `modern_robotics::rust` alike (here the Rust
/// solver answers; docs/SPEC.md, "Robust inverse kinematics", describes the algorithm).
#ifndef MODERN_ROBOTICS_RUST_IK_ROBUST_HPP
#define MODERN_ROBOTICS_RUST_IK_ROBUST_HPP

#include <armadillo>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "modern_robotics/detail/capi_bridge.hpp"
#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief Whether the screw axes are Slist (space frame) or Blist (end-effector frame).
enum class IkForm { Space, Body };

/// \brief When the pose error counts as solved.
struct IkTolerance {
  /// \brief Which test applies.
  enum class Kind {
    Components,  ///< every component of the target-frame error within `components`
    Norms        ///< ‖ω‖ ≤ eomg and ‖v‖ ≤ ev on the same error
  };
  Kind kind = Kind::Components;  ///< the test (default Components)
  double components = 1e-5;      ///< bound on every component (metres and radians)
  double eomg = 1e-5;            ///< bound on ‖ω‖ for Kind::Norms
  double ev = 1e-5;              ///< bound on ‖v‖ for Kind::Norms
};

/// \brief Options of mr::IkSolver (the Rust crate's defaults).
struct IkOptions {
  IkTolerance tolerance;                      ///< default: components within 1e-5
  /// \brief Wall-clock budget per call in seconds (default 5 ms): std::nullopt for no time
  /// limit, otherwise in (0, 86400] (one day); 0, NaN, ±∞, negative or more than a day is
  /// mr::invalid_value.
  std::optional<double> max_time_s = 0.005;
  /// \brief Step cap per call (default std::nullopt: no cap); 0 is mr::invalid_value.
  /// With a cap and no time limit the answer is deterministic.
  std::optional<std::size_t> max_iterations;
  std::uint64_t seed = 0x5EED;                ///< seed of the restart generator
};

/// \brief What one call found.
struct IkReport {
  bool success = false;           ///< the returned θ meets the tolerance
  std::size_t iterations = 0;     ///< steps over all attempts
  std::size_t restarts = 0;       ///< random restarts taken
  std::array<double, 6> error{};  ///< target-frame error of θ
  /// \brief The largest absolute component of `error`.
  double max_error() const {
    double m = 0.0;
    for (double e : error) m = std::max(m, std::abs(e));
    return m;
  }
};

/// \brief The robust IK solver behind an `mr_ik_solver` handle. Not thread-safe: one
/// solver per thread. Movable, not copyable.
class IkSolver {
 public:
  /// \brief Prepares the chain (see the C++ library's IkSolver for the arguments).
  /// \param[in] form IkForm::Space or IkForm::Body
  /// \param[in] M home configuration, 4×4
  /// \param[in] screws 6×n screw axes
  /// \param[in] lower n lower limits
  /// \param[in] upper n upper limits
  /// \param[in] options solver options
  /// \throws mr::dimension_mismatch screws not 6 rows, M not 4×4, limits not n entries
  /// \throws mr::invalid_value non-finite M or screws, NaN limit, lower > upper, bad options
  /// (a tolerance that is not a positive finite number, max_time_s outside (0, 86400],
  /// max_iterations = 0, neither a time budget nor an iteration cap), with the C++
  /// library's messages
  IkSolver(IkForm form, const arma::mat& M, const arma::mat& screws, const arma::vec& lower,
           const arma::vec& upper, const IkOptions& options = IkOptions()) {
    detail::expect_shape("IkSolver", "M", M, 4, 4);
    mr_ik_options o;
    detail::check(mr_ik_options_default(&o));
    o.tolerance_kind = options.tolerance.kind == IkTolerance::Kind::Components
                           ? MR_IK_TOLERANCE_COMPONENTS
                           : MR_IK_TOLERANCE_NORMS;
    o.tolerance = options.tolerance.components;
    o.eomg = options.tolerance.eomg;
    o.ev = options.tolerance.ev;
    // The C struct spells "none" as 0, so a budget or cap the C++ API refuses (0 among
    // them) is refused here, with the C++ library's message. The chain is checked first
    // (with the default budget), so its errors come before those of the options, in the
    // C++ library's order.
    const std::string bad = option_error(options);
    if (bad.empty()) {
      o.max_time_s = options.max_time_s ? *options.max_time_s : 0.0;
      o.max_iterations = options.max_iterations ? *options.max_iterations : 0;
    }
    o.seed = options.seed;
    detail::check(mr_ik_solver_new(form == IkForm::Space ? MR_IK_FORM_SPACE : MR_IK_FORM_BODY,
                                   M.memptr(), screws.memptr(), screws.n_rows, screws.n_cols,
                                   lower.memptr(), lower.n_elem, upper.memptr(), upper.n_elem, &o,
                                   &handle_));
    if (!bad.empty()) {
      mr_ik_solver_free(std::exchange(handle_, nullptr));
      throw invalid_value(bad);
    }
    n_ = screws.n_cols;
    options_ = options;
  }
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;
  /// \brief Moves the handle.
  IkSolver(IkSolver&& other) noexcept
      : handle_(std::exchange(other.handle_, nullptr)), n_(other.n_), options_(other.options_) {}
  /// \brief Moves the handle.
  IkSolver& operator=(IkSolver&& other) noexcept {
    if (this != &other) {
      mr_ik_solver_free(handle_);
      handle_ = std::exchange(other.handle_, nullptr);
      n_ = other.n_;
      options_ = other.options_;
    }
    return *this;
  }
  ~IkSolver() { mr_ik_solver_free(handle_); }

  /// \brief Solves T(θ) = T from `guess` into `theta` (resized to n if needed).
  /// \param[in] T target, 4×4
  /// \param[in] guess n joint values within the limits
  /// \param[out] theta the answer
  /// \return the report
  IkReport solve(const arma::mat& T, const arma::vec& guess, arma::vec& theta) {
    detail::expect_shape("IkSolver", "T", T, 4, 4);
    arma::vec out(n_);
    mr_ik_result r;
    detail::check(mr_ik_solve(handle_, T.memptr(), guess.memptr(), guess.n_elem, out.memptr(),
                              out.n_elem, &r));
    theta = out;
    IkReport rep;
    rep.success = r.success;
    rep.iterations = static_cast<std::size_t>(r.iterations);
    rep.restarts = static_cast<std::size_t>(r.restarts);
    std::copy(r.error, r.error + 6, rep.error.begin());
    return rep;
  }

  /// \brief solve() returning θ in a new vector.
  /// \param[in] T target
  /// \param[in] guess initial guess
  /// \return θ and the report
  std::pair<arma::vec, IkReport> solve(const arma::mat& T, const arma::vec& guess) {
    arma::vec theta(n_);
    IkReport r = solve(T, guess, theta);
    return {theta, r};
  }

  /// \brief The number of joints.
  std::size_t dof() const { return n_; }
  /// \brief The options in force.
  const IkOptions& options() const { return options_; }

 private:
  /// \brief The message of a budget or cap the C++ API refuses ("" when they are fine).
  static std::string option_error(const IkOptions& options) {
    if (options.max_time_s && !(*options.max_time_s > 0.0 && *options.max_time_s <= 86400.0)) {
      std::ostringstream m;
      m << "IkSolver: max_time_s = " << *options.max_time_s
        << " must be a number of seconds in (0, 86400] (use std::nullopt for no limit)";
      return m.str();
    }
    if (options.max_iterations && *options.max_iterations == 0)
      return "IkSolver: max_iterations = 0 (leave it empty for no cap)";
    if (!options.max_time_s && !options.max_iterations)
      return "IkSolver: neither a time budget nor an iteration cap: the search would not end";
    return "";
  }

  mr_ik_solver* handle_ = nullptr;
  std::size_t n_ = 0;
  IkOptions options_;
};

/// \brief One-shot solve in the space form.
/// \param[in] Slist 6×n screw axes  \param[in] M home  \param[in] T target
/// \param[in] thetalist0 guess  \param[in] lower limits  \param[in] upper limits
/// \param[in] options options
/// \return θ and the report
inline std::pair<arma::vec, IkReport> IKinSpaceLimited(const arma::mat& Slist, const arma::mat& M,
                                                       const arma::mat& T,
                                                       const arma::vec& thetalist0,
                                                       const arma::vec& lower,
                                                       const arma::vec& upper,
                                                       const IkOptions& options = IkOptions()) {
  IkSolver s(IkForm::Space, M, Slist, lower, upper, options);
  return s.solve(T, thetalist0);
}

/// \brief One-shot solve in the body form.
/// \param[in] Blist 6×n screw axes  \param[in] M home  \param[in] T target
/// \param[in] thetalist0 guess  \param[in] lower limits  \param[in] upper limits
/// \param[in] options options
/// \return θ and the report
inline std::pair<arma::vec, IkReport> IKinBodyLimited(const arma::mat& Blist, const arma::mat& M,
                                                      const arma::mat& T,
                                                      const arma::vec& thetalist0,
                                                      const arma::vec& lower,
                                                      const arma::vec& upper,
                                                      const IkOptions& options = IkOptions()) {
  IkSolver s(IkForm::Body, M, Blist, lower, upper, options);
  return s.solve(T, thetalist0);
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_IK_ROBUST_HPP
