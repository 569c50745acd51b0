// The Rust backend's bodies of <modern_robotics/ik_robust.hpp> (the declarations and their
// documentation are there): mr::IkSolver over an `mr_ik_solver` handle of the C ABI, so
// the Rust crate's solver answers. Included by that header when MR_BACKEND_RUST is 1; not
// to be included directly.
//
// The layer checks the arguments itself, in the C++ library's order and with its messages
// (the C++ API spells "no limit" std::nullopt, which the C struct cannot, so the option
// checks must be done here anyway), then calls the C ABI, which checks them again: both
// backends throw the same exception with the same message for every bad input.
#ifndef MODERN_ROBOTICS_RUST_IK_ROBUST_HXX
#define MODERN_ROBOTICS_RUST_IK_ROBUST_HXX

#include <armadillo>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "modern_robotics/detail/capi_bridge.hpp"
#include "modern_robotics/detail/ik_checks.hpp"
#include "modern_robotics/errors.hpp"

namespace mr {
namespace detail {

inline IkHandle::IkHandle(const IkHandle& other) {
  if (other.p_ != nullptr) check(mr_ik_solver_clone(other.p_, &p_));
}

inline IkHandle& IkHandle::operator=(const IkHandle& other) {
  if (this != &other) {
    IkHandle copy(other);
    std::swap(p_, copy.p_);
  }
  return *this;
}

inline IkHandle& IkHandle::operator=(IkHandle&& other) noexcept {
  if (this != &other) {
    mr_ik_solver_free(p_);
    p_ = other.p_;
    other.p_ = nullptr;
  }
  return *this;
}

inline IkHandle::~IkHandle() { mr_ik_solver_free(p_); }

}  // namespace detail

inline double IkReport::max_error() const {
  double m = 0.0;
  for (double e : error) m = std::max(m, std::abs(e));
  return m;
}

inline IkSolver::IkSolver(IkForm form, const arma::mat& M, const arma::mat& screws,
                          const arma::vec& lower, const arma::vec& upper,
                          const IkOptions& options)
    : n_(screws.n_cols), options_(options) {
  namespace ik = detail::ik;
  const char* F = "IkSolver";
  const char* list = form == IkForm::Space ? "Slist" : "Blist";
  // The shape messages of every surface (the crate's checks): actual shape first, then what
  // it must be.
  const auto shape = [](const arma::mat& m) {
    return std::to_string(m.n_rows) + "x" + std::to_string(m.n_cols);
  };
  if (M.n_rows != 4 || M.n_cols != 4)
    throw dimension_mismatch(std::string(F) + ": M is " + shape(M) + " but must be 4x4");
  if (screws.n_rows != 6)
    throw dimension_mismatch(std::string(F) + ": " + list + " has " +
                             std::to_string(screws.n_rows) +
                             " rows but must have 6 (one screw axis per column), it is " +
                             shape(screws));
  for (const auto& [name, v] : {std::pair<const char*, const arma::vec*>{"lower", &lower},
                                {"upper", &upper}})
    if (v->n_elem != n_)
      throw dimension_mismatch(std::string(F) + ": " + name + " has " +
                               std::to_string(v->n_elem) + " entries but " + list + " has " +
                               std::to_string(n_) + " columns");
  ik::check_finite(F, "M", M.memptr(), 16);
  ik::check_finite(F, list, screws.memptr(), screws.n_elem);
  ik::check_limits(F, lower, upper, n_);
  ik::check_options(F, options);

  mr_ik_options o;
  detail::check(mr_ik_options_default(&o));
  o.tolerance_kind = options.tolerance.kind == IkTolerance::Kind::Components
                         ? MR_IK_TOLERANCE_COMPONENTS
                         : MR_IK_TOLERANCE_NORMS;
  o.tolerance = options.tolerance.components;
  o.eomg = options.tolerance.eomg;
  o.ev = options.tolerance.ev;
  // The C struct spells "none" as 0; every value that reaches here is a checked limit.
  o.max_time_s = options.max_time_s ? *options.max_time_s : 0.0;
  o.max_iterations = options.max_iterations ? *options.max_iterations : 0;
  o.seed = options.seed;
  o.analytic_seeds = options.analytic_seeds;
  mr_ik_solver* h = nullptr;
  detail::check(mr_ik_solver_new(form == IkForm::Space ? MR_IK_FORM_SPACE : MR_IK_FORM_BODY,
                                 M.memptr(), screws.memptr(), screws.n_rows, screws.n_cols,
                                 lower.memptr(), lower.n_elem, upper.memptr(), upper.n_elem, &o,
                                 &h));
  handle_ = detail::IkHandle(h);
  lower_.assign(lower.begin(), lower.end());
  upper_.assign(upper.begin(), upper.end());
}

inline IkReport IkSolver::solve(const arma::mat& T, const arma::vec& guess, arma::vec& theta) {
  namespace ik = detail::ik;
  const char* F = "IkSolver::solve";
  // A moved-from solver has no handle (and no limits): it may only be destroyed or
  // assigned to.
  if (handle_.get() == nullptr)
    throw std::logic_error("IkSolver::solve: the solver was moved from");
  if (T.n_rows != 4 || T.n_cols != 4)
    throw dimension_mismatch(std::string(F) + ": T is " + std::to_string(T.n_rows) + "x" +
                             std::to_string(T.n_cols) + " but must be 4x4");
  if (guess.n_elem != n_)
    throw dimension_mismatch(std::string(F) + ": guess has " + std::to_string(guess.n_elem) +
                             " entries but the chain has " + std::to_string(n_) + " joints");
  ik::check_finite(F, "T", T.memptr(), 16);
  ik::check_finite(F, "guess", guess.memptr(), n_);
  ik::check_target_and_guess(F, T, guess, lower_.data(), upper_.data(), n_);
  mr_ik_result r;
  // The C ABI writes θ only on success: straight into the caller's vector when it has n
  // entries (no allocation), else into a new one that then replaces it.
  if (theta.n_elem == n_) {
    detail::check(mr_ik_solve(handle_.get(), T.memptr(), guess.memptr(), guess.n_elem,
                              theta.memptr(), theta.n_elem, &r));
  } else {
    arma::vec out(n_);
    detail::check(mr_ik_solve(handle_.get(), T.memptr(), guess.memptr(), guess.n_elem,
                              out.memptr(), out.n_elem, &r));
    theta = std::move(out);
  }
  IkReport rep;
  rep.success = r.success;
  rep.iterations = static_cast<std::size_t>(r.iterations);
  rep.restarts = static_cast<std::size_t>(r.restarts);
  std::copy(r.error, r.error + 6, rep.error.begin());
  return rep;
}

inline std::pair<arma::vec, IkReport> IkSolver::solve(const arma::mat& T,
                                                      const arma::vec& guess) {
  arma::vec theta(n_);
  IkReport r = solve(T, guess, theta);
  return {theta, r};
}

inline std::pair<arma::vec, IkReport> IKinSpaceLimited(const arma::mat& Slist, const arma::mat& M,
                                                       const arma::mat& T,
                                                       const arma::vec& thetalist0,
                                                       const arma::vec& lower,
                                                       const arma::vec& upper,
                                                       const IkOptions& options) {
  IkSolver s(IkForm::Space, M, Slist, lower, upper, options);
  return s.solve(T, thetalist0);
}

inline std::pair<arma::vec, IkReport> IKinBodyLimited(const arma::mat& Blist, const arma::mat& M,
                                                      const arma::mat& T,
                                                      const arma::vec& thetalist0,
                                                      const arma::vec& lower,
                                                      const arma::vec& upper,
                                                      const IkOptions& options) {
  IkSolver s(IkForm::Body, M, Blist, lower, upper, options);
  return s.solve(T, thetalist0);
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_IK_ROBUST_HXX
