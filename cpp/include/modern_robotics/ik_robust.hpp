/// \file ik_robust.hpp
/// \brief Inverse kinematics for real arms: joint limits, seeded random restarts, a time
/// budget and/or an iteration cap.
///
/// IKinSpace/IKinBody are the textbook's Newton–Raphson (§6.2), exactly as the reference
/// runs it. mr::IkSolver is the solver for a real arm, the same algorithm as the Rust
/// crate's `IkSolver` (docs/SPEC.md, "Robust inverse kinematics"):
///  - damped least squares with error-dependent damping (Sugihara 2011):
///    Δθ = Jᵀ (J Jᵀ + λI)⁻¹ e, λ = μ(½‖e‖² + 1e-6), e = (rotation vector of R_d Rᵀ,
///    p_d − p) and J the space Jacobian (Eq. 5.11) with its linear part taken at the tip;
///    a step that does not reduce the error is rejected and μ grows tenfold;
///  - joint limits by projection: joints at a limit whose step points outward are held
///    (an active set), every iterate is wrapped by turns where that lands inside the limits,
///    then clamped;
///  - random restarts within the limits (SplitMix64 seeded with IkOptions::seed at every
///    call) when an attempt stalls (8 steps without a 0.1 % reduction, or 100 steps);
///  - up to three Gauss–Newton polishing steps once the tolerance is met.
/// The tolerance is measured as KDL's diffRelative: every component of (rotation vector of
/// R_dᵀR, R_dᵀ(p − p_d)) within 1e-5 by default.
#ifndef MODERN_ROBOTICS_IK_ROBUST_HPP
#define MODERN_ROBOTICS_IK_ROBUST_HPP

#include <armadillo>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <modern_robotics/backend.hpp>

#include "modern_robotics/errors.hpp"

#if MR_BACKEND_RUST
/// The C ABI's opaque solver (`<modern_robotics.h>`), held by the Rust backend's IkSolver.
struct mr_ik_solver;
#endif

namespace mr {

class AnalyticIkSolver;

/// \brief Whether the screw axes are Slist (space frame, Eq. 4.14) or Blist (end-effector
/// frame, Eq. 4.16).
enum class IkForm { Space, Body };

/// \brief When the pose error counts as solved.
struct IkTolerance {
  /// \brief Which test applies.
  enum class Kind {
    Components,  ///< every component of the target-frame error within `components`
    Norms        ///< the reference's test: ‖ω‖ ≤ eomg and ‖v‖ ≤ ev on the same error
  };
  Kind kind = Kind::Components;  ///< the test (default Components)
  double components = 1e-5;      ///< bound on every component (metres and radians)
  double eomg = 1e-5;            ///< bound on ‖ω‖ (radians) for Kind::Norms
  double ev = 1e-5;              ///< bound on ‖v‖ (metres) for Kind::Norms
};

/// \brief Options of mr::IkSolver; the defaults are the Rust crate's (docs/SPEC.md §9).
///
/// The time budget and the iteration cap spell "no limit" with `std::nullopt`, as Rust
/// spells it `None`; a value is always a limit, so 0 is never "no limit" here (only the
/// C ABI's `mr_ik_options`, which has no null for a number, uses 0 for it). At least one
/// of the two must be set, so every search ends.
struct IkOptions {
  IkTolerance tolerance;  ///< default: components within 1e-5
  /// \brief Wall-clock budget per call in seconds (default 5 ms): std::nullopt for no time
  /// limit, otherwise a number of seconds in (0, 86400] (one day; a positive budget below
  /// 1 ns is 1 ns). 0, NaN, ±∞, a negative value or more than a day is mr::invalid_value
  /// from the IkSolver constructor, on both backends.
  std::optional<double> max_time_s = 0.005;
  /// \brief Step cap per call (default std::nullopt: no cap); 0 is mr::invalid_value.
  /// With a cap and no time limit the answer is deterministic.
  std::optional<std::size_t> max_iterations;
  std::uint64_t seed = 0x5EED;  ///< seed of the restart generator (re-seeded every call)
  /// \brief Seed the search with every analytic solution (docs/SPEC.md §11, "With the
  /// numerical solver"; default false): the solver builds the chain's mr::AnalyticIkSolver
  /// at construction (a chain in no covered family is then mr::invalid_value) and, in every
  /// solve, after the attempt from the guess and before any random restart, starts one
  /// attempt from each analytic solution within the limits, nearest the guess first. A
  /// covered robot thus needs no random restart for a reachable target.
  bool analytic_seeds = false;
};

/// \brief What one call found (θ goes to the caller's vector).
struct IkReport {
  bool success = false;         ///< the returned θ meets the tolerance
  std::size_t iterations = 0;   ///< steps over all attempts
  std::size_t restarts = 0;     ///< random restarts taken
  std::array<double, 6> error{};  ///< target-frame error of θ: rotvec(R_dᵀR), R_dᵀ(p − p_d)
  /// \brief The largest absolute component of `error`.
  double max_error() const;
};

#if MR_BACKEND_RUST
namespace detail {
/// \brief The Rust backend's owner of an `mr_ik_solver` handle: copying clones the
/// handle (`mr_ik_solver_clone`), moving transfers it. Bodies in rust/ik_robust.hxx.
class IkHandle {
 public:
  /// \brief No handle.
  IkHandle() noexcept = default;
  /// \brief Takes ownership of `p`.
  explicit IkHandle(mr_ik_solver* p) noexcept : p_(p) {}
  /// \brief A new handle for the same chain, limits and options (a workspace of its own).
  IkHandle(const IkHandle& other);
  /// \brief Replaces the handle by a clone of `other`'s (strong guarantee).
  IkHandle& operator=(const IkHandle& other);
  /// \brief Takes `other`'s handle (`other` is left without one).
  IkHandle(IkHandle&& other) noexcept : p_(other.p_) { other.p_ = nullptr; }
  /// \brief Releases this handle and takes `other`'s.
  IkHandle& operator=(IkHandle&& other) noexcept;
  /// \brief Releases the handle.
  ~IkHandle();
  /// \brief The handle (null when moved from).
  mr_ik_solver* get() const noexcept { return p_; }

 private:
  mr_ik_solver* p_ = nullptr;
};
}  // namespace detail
#endif

/// \brief An inverse-kinematics solver for one chain with joint limits. Build once, call
/// solve() many times: a call allocates nothing (when `theta` already has n entries).
///
/// A value type on both backends: copyable (the copy has the same chain, limits and
/// options and a workspace of its own, so it answers every call exactly as the original)
/// and nothrow-movable (a moved-from solver may only be destroyed or assigned to).
/// Not thread-safe: one solver per thread (copy it for each thread).
///
/// The C++ library solves with its own implementation of the algorithm; the Rust backend
/// (modern_robotics::rust) with the Rust crate's, through the C ABI. Both check the same
/// things in the same order and throw the same exceptions with the same messages.
class IkSolver {
 public:
  /// \brief Prepares the chain.
  /// \param[in] form IkForm::Space (screws = Slist) or IkForm::Body (screws = Blist)
  /// \param[in] M home configuration, 4×4
  /// \param[in] screws 6×n screw axes
  /// \param[in] lower n lower limits (-∞ allowed)
  /// \param[in] upper n upper limits (+∞ allowed)
  /// \param[in] options solver options
  /// \throws mr::dimension_mismatch (checked first, in this order) M not 4×4, screws not 6
  ///         rows, lower or upper not n entries
  /// \throws mr::invalid_value a non-finite entry of M or the screws, a NaN limit,
  ///         lower > upper, lower = +∞ or upper = −∞, then bad options (a tolerance that is
  ///         not a positive finite number, max_time_s outside (0, 86400], max_iterations = 0,
  ///         neither a time budget nor an iteration cap)
  IkSolver(IkForm form, const arma::mat& M, const arma::mat& screws, const arma::vec& lower,
           const arma::vec& upper, const IkOptions& options = IkOptions());

  /// \brief Solves T(θ) = T from `guess` into `theta` (resized to n if it has another
  /// size). θ lies within the limits; when no attempt met the tolerance within the budget it
  /// is the best joint vector found and `success` is false.
  /// \param[in] T target, 4×4 rigid transform
  /// \param[in] guess n joint values within the limits (outside: rejected, not clamped)
  /// \param[out] theta the answer (written only when no exception is thrown)
  /// \return the report
  /// \throws mr::dimension_mismatch T not 4×4 or guess not n entries
  /// \throws mr::invalid_value non-finite T or guess, T not rigid (‖RᵀR − I‖_F > 1e-6,
  ///         det R ≤ 0 or a bottom row off [0 0 0 1] by more than 1e-6), guess outside the
  ///         limits
  IkReport solve(const arma::mat& T, const arma::vec& guess, arma::vec& theta);

  /// \brief solve() returning θ in a new vector.
  /// \param[in] T target
  /// \param[in] guess initial guess
  /// \return θ and the report
  /// \throws mr::dimension_mismatch, mr::invalid_value as the other overload
  std::pair<arma::vec, IkReport> solve(const arma::mat& T, const arma::vec& guess);

  /// \brief The number of joints.
  std::size_t dof() const { return n_; }
  /// \brief The options in force.
  const IkOptions& options() const { return options_; }

 private:
#if MR_BACKEND_RUST
  // The Rust backend: the C ABI handle, and what the layer checks before calling it.
  detail::IkHandle handle_;
  std::size_t n_ = 0;
  std::vector<double> lower_, upper_;
  IkOptions options_;
#else
  // One joint's screw: as given (for the Jacobian) and prepared, once, for the library's one
  // exponential (the fields of the screw that detail::screw_of makes of it).
  struct Axis {
    double s[6];        // S = (ω, v) as given
    double w_hat[3];    // ω̂
    double v_hat[3];    // v̂ (or v where v/‖ω‖ overflows)
    double w;           // ‖ω‖ (1 for a prismatic axis)
    bool near_prismatic;
    bool revolute;
    double period;  // 0: no wrapping
  };
  struct Eval {
    double r[9];  // row-major
    double p[3];
    double e[6];
    double cost;
  };
  void eval(const std::vector<double>& theta, const double rd[9], const double pd[3],
            std::vector<std::array<double, 6>>* jac, Eval& out);
  bool step(const double e[6], double lambda);
  double project(std::size_t i, double t) const;
  void random_start(std::uint64_t& state);
  IkReport run(const double rd[9], const double pd[3]);
  void polish(const double rd[9], const double pd[3], Eval& cur, std::size_t& iterations,
              std::size_t max_iter);

  std::size_t n_;
  std::vector<Axis> axes_;
  double mr_[9];
  double mp_[3];
  std::vector<double> lower_, upper_;
  IkOptions options_;
  std::vector<std::array<double, 6>> jac_, jac_trial_;
  std::vector<double> theta_, trial_, best_;
  std::vector<char> held_;
  // IkOptions::analytic_seeds: the chain's analytic solver (immutable, so shared by copies)
  // and the seeds of one solve (up to 8 joint vectors), sized once.
  std::shared_ptr<const AnalyticIkSolver> analytic_;
  std::vector<double> seeds_;
  std::size_t n_seeds_ = 0;
#endif
};

/// \brief One-shot solve in the space form (builds an IkSolver, so it allocates).
/// \param[in] Slist 6×n screw axes in the space frame
/// \param[in] M home configuration
/// \param[in] T target
/// \param[in] thetalist0 initial guess within the limits
/// \param[in] lower lower limits
/// \param[in] upper upper limits
/// \param[in] options solver options
/// \return θ and the report
/// \throws mr::dimension_mismatch, mr::invalid_value as IkSolver's constructor and solve()
std::pair<arma::vec, IkReport> IKinSpaceLimited(const arma::mat& Slist, const arma::mat& M,
                                                const arma::mat& T, const arma::vec& thetalist0,
                                                const arma::vec& lower, const arma::vec& upper,
                                                const IkOptions& options = IkOptions());

/// \brief One-shot solve in the body form; see IKinSpaceLimited.
/// \param[in] Blist 6×n screw axes in the end-effector frame
/// \param[in] M home configuration
/// \param[in] T target
/// \param[in] thetalist0 initial guess within the limits
/// \param[in] lower lower limits
/// \param[in] upper upper limits
/// \param[in] options solver options
/// \return θ and the report
/// \throws mr::dimension_mismatch, mr::invalid_value as IkSolver's constructor and solve()
std::pair<arma::vec, IkReport> IKinBodyLimited(const arma::mat& Blist, const arma::mat& M,
                                               const arma::mat& T, const arma::vec& thetalist0,
                                               const arma::vec& lower, const arma::vec& upper,
                                               const IkOptions& options = IkOptions());

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/ik_robust.hxx"
#endif

#endif  // MODERN_ROBOTICS_IK_ROBUST_HPP
