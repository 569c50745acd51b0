// The Rust backend's bodies of <modern_robotics/analytic_ik.hpp> (the declarations and their
// documentation are there): the Paden–Kahan subproblems and mr::AnalyticIkSolver over the
// C ABI (`mr_subproblem1` … `mr_subproblem4`, an `mr_analytic_ik_solver` handle), so the
// Rust crate's implementation answers (docs/SPEC.md §11). Included by that header when
// MR_BACKEND_RUST is 1; not to be included directly.
//
// The layer checks the shapes itself, in the C++ library's order and with its messages
// (the C ABI takes fixed-size arguments as plain pointers, so a vector of another length
// must be refused before its pointer is passed); the domain errors (non-finite values, a
// zero axis, the limit rules, the family detection, a target that is not rigid) are the
// Rust crate's, with its messages, thrown as the same exception types as the C++ library's.
#ifndef MODERN_ROBOTICS_RUST_ANALYTIC_IK_HXX
#define MODERN_ROBOTICS_RUST_ANALYTIC_IK_HXX

#include <armadillo>
#include <array>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "modern_robotics/detail/capi_bridge.hpp"
#include "modern_robotics/errors.hpp"

namespace mr {
namespace detail {

inline AnalyticIkHandle::AnalyticIkHandle(const AnalyticIkHandle& other) {
  if (other.p_ != nullptr) check(mr_analytic_ik_solver_clone(other.p_, &p_));
}

inline AnalyticIkHandle& AnalyticIkHandle::operator=(const AnalyticIkHandle& other) {
  if (this != &other) {
    AnalyticIkHandle copy(other);
    std::swap(p_, copy.p_);
  }
  return *this;
}

inline AnalyticIkHandle& AnalyticIkHandle::operator=(AnalyticIkHandle&& other) noexcept {
  if (this != &other) {
    mr_analytic_ik_solver_free(p_);
    p_ = other.p_;
    other.p_ = nullptr;
  }
  return *this;
}

inline AnalyticIkHandle::~AnalyticIkHandle() { mr_analytic_ik_solver_free(p_); }

/// The layer's part of the analytic IK: the C++ library's shape checks and the conversions.
namespace aik {

/// A subproblem's vector argument must have 3 entries (the C++ library's check_len message:
/// "Subproblem1: omega has 2 entries but must have 3").
inline void len3(const char* fn, const char* arg, const arma::vec& v) {
  if (v.n_elem != 3)
    throw dimension_mismatch(std::string(fn) + ": " + arg + " has " + std::to_string(v.n_elem) +
                             " entries but must have 3");
}

inline SubproblemSolutions one_angle(const mr_subproblem_solutions& s) {
  SubproblemSolutions out;
  out.theta = {s.theta[0], s.theta[1]};
  out.count = s.count;
  out.exact = s.exact;
  out.continuum = s.continuum;
  return out;
}

/// `text` with a leading `from` replaced by `to` (IKinAnalytic's messages, as the C++
/// library renames them).
inline std::string rename(const std::string& text, const std::string& from, const char* to) {
  if (text.compare(0, from.size(), from) == 0 && text.size() > from.size() &&
      text[from.size()] == ':')
    return std::string(to) + text.substr(from.size());
  return text;
}

}  // namespace aik
}  // namespace detail

inline SubproblemSolutions Subproblem1(const arma::vec& omega, const arma::vec& q,
                                       const arma::vec& p, const arma::vec& target) {
  const char* F = "Subproblem1";
  detail::aik::len3(F, "omega", omega);
  detail::aik::len3(F, "q", q);
  detail::aik::len3(F, "p", p);
  detail::aik::len3(F, "target", target);
  mr_subproblem_solutions s;
  detail::check(mr_subproblem1(omega.memptr(), q.memptr(), p.memptr(), target.memptr(), &s));
  return detail::aik::one_angle(s);
}

inline Subproblem2Solutions Subproblem2(const arma::vec& omega1, const arma::vec& omega2,
                                        const arma::vec& q, const arma::vec& p,
                                        const arma::vec& target) {
  const char* F = "Subproblem2";
  detail::aik::len3(F, "omega1", omega1);
  detail::aik::len3(F, "omega2", omega2);
  detail::aik::len3(F, "q", q);
  detail::aik::len3(F, "p", p);
  detail::aik::len3(F, "target", target);
  mr_subproblem2_solutions s;
  detail::check(mr_subproblem2(omega1.memptr(), omega2.memptr(), q.memptr(), p.memptr(),
                               target.memptr(), &s));
  Subproblem2Solutions out;
  out.count = s.count;
  out.exact = s.exact;
  out.continuum = s.continuum;
  for (std::size_t k = 0; k < 2; ++k) out.theta[k] = {s.theta1[k], s.theta2[k]};
  return out;
}

inline SubproblemSolutions Subproblem3(const arma::vec& omega, const arma::vec& q,
                                       const arma::vec& p, const arma::vec& target,
                                       double delta) {
  const char* F = "Subproblem3";
  detail::aik::len3(F, "omega", omega);
  detail::aik::len3(F, "q", q);
  detail::aik::len3(F, "p", p);
  detail::aik::len3(F, "target", target);
  mr_subproblem_solutions s;
  detail::check(
      mr_subproblem3(omega.memptr(), q.memptr(), p.memptr(), target.memptr(), delta, &s));
  return detail::aik::one_angle(s);
}

inline SubproblemSolutions Subproblem4(const arma::vec& omega, const arma::vec& q,
                                       const arma::vec& h, const arma::vec& p, double d) {
  const char* F = "Subproblem4";
  detail::aik::len3(F, "omega", omega);
  detail::aik::len3(F, "q", q);
  detail::aik::len3(F, "h", h);
  detail::aik::len3(F, "p", p);
  mr_subproblem_solutions s;
  detail::check(mr_subproblem4(omega.memptr(), q.memptr(), h.memptr(), p.memptr(), d, &s));
  return detail::aik::one_angle(s);
}

inline const char* IkFamilyName(IkFamily family) noexcept {
  switch (family) {
    case IkFamily::SphericalWristTwoParallel:
      return "spherical_wrist_two_parallel";
    case IkFamily::SphericalWristTwoIntersecting:
      return "spherical_wrist_two_intersecting";
    case IkFamily::ThreeParallelTwoIntersecting:
      return "three_parallel_two_intersecting";
  }
  return "unknown";
}

inline AnalyticIkSolver::AnalyticIkSolver(IkForm form, const arma::mat& M,
                                          const arma::mat& screws, const arma::vec& lower,
                                          const arma::vec& upper,
                                          const AnalyticIkOptions& options)
    : options_(options) {
  const char* F = "AnalyticIkSolver";
  const char* list = form == IkForm::Space ? "Slist" : "Blist";
  // The C++ library's shape checks, in its order and with its messages.
  if (M.n_rows != 4 || M.n_cols != 4)
    throw dimension_mismatch(std::string(F) + ": M is " + detail::shape(M) +
                             " but must be 4x4");
  if (screws.n_rows != 6)
    throw dimension_mismatch(std::string(F) + ": " + list + " has " +
                             std::to_string(screws.n_rows) +
                             " rows but must have 6 (one screw axis per column), it is " +
                             detail::shape(screws));
  const std::size_t n = screws.n_cols;
  for (const auto& [name, v] : {std::pair<const char*, const arma::vec*>{"lower", &lower},
                                {"upper", &upper}})
    if (v->n_elem != n)
      throw dimension_mismatch(std::string(F) + ": " + name + " has " +
                               std::to_string(v->n_elem) + " entries but " + list + " has " +
                               std::to_string(n) + " columns");
  // The C ABI spells "the default tolerance" 0; a C++ caller's 0 is out of range, so it
  // goes to the crate as +inf (refused at the same point of the checks) and the message
  // names the 0 the caller passed.
  const double tau = options.detection_tolerance;
  const bool zero = tau == 0.0;
  mr_analytic_ik_solver* h = nullptr;
  const mr_status st = mr_analytic_ik_solver_new(
      form == IkForm::Space ? MR_IK_FORM_SPACE : MR_IK_FORM_BODY, M.memptr(), screws.memptr(),
      screws.n_rows, screws.n_cols, lower.memptr(), lower.n_elem, upper.memptr(), upper.n_elem,
      zero ? std::numeric_limits<double>::infinity() : tau, &h);
  if (st != MR_STATUS_OK) {
    if (zero && st == MR_STATUS_INVALID_ARGUMENT) {
      std::string msg = mr_last_error();
      const std::string inf = "detection_tolerance = inf";
      const std::size_t at = msg.find(inf);
      if (at != std::string::npos) {
        msg.replace(at, inf.size(), "detection_tolerance = 0");
        throw invalid_value(msg);
      }
    }
    detail::throw_status(st);
  }
  handle_ = detail::AnalyticIkHandle(h);
  unsigned family = 0;
  detail::check(mr_analytic_ik_solver_family(handle_.get(), &family));
  family_ = family == MR_IK_FAMILY_SPHERICAL_WRIST_TWO_PARALLEL
                ? IkFamily::SphericalWristTwoParallel
                : family == MR_IK_FAMILY_SPHERICAL_WRIST_TWO_INTERSECTING
                      ? IkFamily::SphericalWristTwoIntersecting
                      : IkFamily::ThreeParallelTwoIntersecting;
  lower_.assign(lower.begin(), lower.end());
  upper_.assign(upper.begin(), upper.end());
}

inline AnalyticIkSolver::AnalyticIkSolver(const Robot& robot, const AnalyticIkOptions& options)
    : AnalyticIkSolver(IkForm::Space, robot.M, robot.Slist, robot.lower, robot.upper, options) {}

inline IkFamily AnalyticIkSolver::family() const { return family_; }
inline std::size_t AnalyticIkSolver::dof() const { return 6; }
inline const AnalyticIkOptions& AnalyticIkSolver::options() const { return options_; }

inline void AnalyticIkSolver::solve(const arma::mat& T, std::vector<AnalyticIkSolution>& out,
                                    const AnalyticIkQuery& query) const {
  const char* F = "AnalyticIkSolver::solve";
  // A moved-from solver has no handle: it may only be destroyed or assigned to.
  if (handle_.get() == nullptr)
    throw std::logic_error("AnalyticIkSolver::solve: the solver was moved from");
  if (T.n_rows != 4 || T.n_cols != 4)
    throw dimension_mismatch(std::string(F) + ": T is " + detail::shape(T) +
                             " but must be 4x4");
  const double* ref = nullptr;
  std::size_t ref_len = 0;
  if (query.reference) {
    if (query.reference->n_elem != 6)
      throw dimension_mismatch(std::string(F) + ": reference has " +
                               std::to_string(query.reference->n_elem) +
                               " entries but the chain has 6 joints");
    ref = query.reference->memptr();
    ref_len = 6;
  }
  // At most 8 solutions: on the stack, then into `out` (no allocation when it already has
  // the capacity). `out` is untouched on error.
  double theta[6 * MR_AIK_MAX_SOLUTIONS];
  unsigned flags[MR_AIK_MAX_SOLUTIONS];
  std::size_t count = 0;
  detail::check(mr_analytic_ik_solve(handle_.get(), T.memptr(), ref, ref_len,
                                     query.within_limits_only, theta, flags,
                                     MR_AIK_MAX_SOLUTIONS, &count));
  out.clear();
  for (std::size_t k = 0; k < count; ++k) {
    AnalyticIkSolution s;
    for (std::size_t i = 0; i < 6; ++i) s.theta[i] = theta[6 * k + i];
    s.exact = (flags[k] & MR_AIK_EXACT) != 0;
    s.continuum = (flags[k] & MR_AIK_CONTINUUM) != 0;
    s.within_limits = (flags[k] & MR_AIK_WITHIN_LIMITS) != 0;
    out.push_back(s);
  }
}

inline std::vector<AnalyticIkSolution> AnalyticIkSolver::solve(
    const arma::mat& T, const AnalyticIkQuery& query) const {
  std::vector<AnalyticIkSolution> out;
  out.reserve(MR_AIK_MAX_SOLUTIONS);
  solve(T, out, query);
  return out;
}

inline std::vector<AnalyticIkSolution> IKinAnalytic(const arma::mat& Slist, const arma::mat& M,
                                                    const arma::mat& T) {
  const char* F = "IKinAnalytic";
  // The solver's messages under this function's name, as the C++ library (and the crate's
  // ikin_analytic) gives them.
  const auto renamed = [F](const char* what) {
    std::string m = what;
    for (const char* from :
         {"AnalyticIkSolver::solve", "AnalyticIkSolver::new", "AnalyticIkSolver"})
      m = detail::aik::rename(m, from, F);
    return m;
  };
  try {
    const std::size_t n = Slist.n_rows == 6 ? Slist.n_cols : 0;
    const double inf = std::numeric_limits<double>::infinity();
    arma::vec lo(n), hi(n);
    lo.fill(-inf);
    hi.fill(inf);
    const AnalyticIkSolver solver(IkForm::Space, M, Slist, lo, hi);
    return solver.solve(T);
  } catch (const dimension_mismatch& e) {
    throw dimension_mismatch(renamed(e.what()));
  } catch (const invalid_value& e) {
    throw invalid_value(renamed(e.what()));
  }
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_ANALYTIC_IK_HXX
