/// \file analytic_ik.hpp
/// \brief Every inverse-kinematics solution of a 6R arm, analytically: the Paden–Kahan
/// subproblems and mr::AnalyticIkSolver (docs/SPEC.md §11, "Every IK solution,
/// analytically").
///
/// The subproblems solve for the angle(s) of one or two revolute axes `(ω, q)` (a direction
/// and a point on the axis) that move a point as asked; the solver decomposes a 6R chain
/// whose axes fall in a covered family (a spherical wrist with 2 ∥ 3 or 1–2 intersecting,
/// or the UR family's three parallel axes) into them and returns up to 8 solutions, each
/// refined on the actual chain and flagged exact, continuum (a singular branch) and within
/// the joint limits. Declared once for both backends: the C++ library solves natively, the
/// Rust backend through the C ABI (the Rust crate's independent implementation).
#ifndef MODERN_ROBOTICS_ANALYTIC_IK_HPP
#define MODERN_ROBOTICS_ANALYTIC_IK_HPP

#include <armadillo>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include <modern_robotics/backend.hpp>

#include "modern_robotics/errors.hpp"
#include "modern_robotics/ik_robust.hpp"
#include "modern_robotics/robot.hpp"

#if MR_BACKEND_RUST
/// The C ABI's opaque analytic solver (`<modern_robotics.h>`), held by the Rust backend's
/// AnalyticIkSolver.
struct mr_analytic_ik_solver;
#else
namespace mr::detail {
struct Rp;
}
#endif

namespace mr {

/// \brief Solutions of a one-angle subproblem (1, 3 or 4).
struct SubproblemSolutions {
  std::array<double, 2> theta{};  ///< the angles, in (−π, π]; the first `count` are set
  std::size_t count = 0;          ///< how many angles (0, 1 or 2)
  bool exact = false;      ///< every returned angle satisfies the equation within 1e-9·s
  bool continuum = false;  ///< every angle is a solution (θ = 0 is returned)
};

/// \brief Solutions of subproblem 2: pairs (θ₁, θ₂).
struct Subproblem2Solutions {
  std::array<std::array<double, 2>, 2> theta{};  ///< the pairs (θ₁, θ₂), in (−π, π]
  std::size_t count = 0;                         ///< how many pairs (1 or 2)
  bool exact = false;      ///< every returned pair satisfies the equation within 1e-9·s
  bool continuum = false;  ///< a pair's angle is free (its Subproblem1 was a continuum)
};

/// \brief Subproblem 1: θ with Rot(ω, q, θ) p = target (the least-squares θ when none
/// exists).
/// \param[in] omega axis direction, 3 entries (normalised; not zero)
/// \param[in] q a point on the axis, 3 entries
/// \param[in] p the point rotated, 3 entries
/// \param[in] target where it must go, 3 entries
/// \return one angle; continuum (θ = 0) when p or the target lies on the axis
/// \throws mr::dimension_mismatch a vector without 3 entries
/// \throws mr::invalid_value a non-finite entry, a zero omega
SubproblemSolutions Subproblem1(const arma::vec& omega, const arma::vec& q, const arma::vec& p,
                                const arma::vec& target);

/// \brief Subproblem 2: (θ₁, θ₂) with Rot(ω₁, q, θ₁) Rot(ω₂, q, θ₂) p = target, both axes
/// through q.
/// \param[in] omega1 first axis direction, 3 entries (normalised; not zero)
/// \param[in] omega2 second axis direction, 3 entries (normalised; not zero, not parallel
///            to omega1)
/// \param[in] q the axes' common point, 3 entries
/// \param[in] p the point rotated, 3 entries
/// \param[in] target where it must go, 3 entries
/// \return one or two pairs (two when the circles meet twice, γ = +√γ² first)
/// \throws mr::dimension_mismatch a vector without 3 entries
/// \throws mr::invalid_value a non-finite entry, a zero direction, parallel axes
Subproblem2Solutions Subproblem2(const arma::vec& omega1, const arma::vec& omega2,
                                 const arma::vec& q, const arma::vec& p,
                                 const arma::vec& target);

/// \brief Subproblem 3: θ with ‖Rot(ω, q, θ) p − target‖ = δ.
/// \param[in] omega axis direction, 3 entries (normalised; not zero)
/// \param[in] q a point on the axis, 3 entries
/// \param[in] p the point rotated, 3 entries
/// \param[in] target the centre of the sphere, 3 entries
/// \param[in] delta the distance, ≥ 0
/// \return one or two angles (one: a double root or the least-squares answer)
/// \throws mr::dimension_mismatch a vector without 3 entries
/// \throws mr::invalid_value a non-finite entry, a zero omega, delta < 0
SubproblemSolutions Subproblem3(const arma::vec& omega, const arma::vec& q, const arma::vec& p,
                                const arma::vec& target, double delta);

/// \brief Subproblem 4: θ with hᵀ Rot(ω, q, θ) p = d.
/// \param[in] omega axis direction, 3 entries (normalised; not zero)
/// \param[in] q a point on the axis, 3 entries
/// \param[in] h the direction measured along, 3 entries (normalised; not zero)
/// \param[in] p the point rotated, 3 entries
/// \param[in] d the height asked for
/// \return one or two angles (one: a double root or the least-squares answer)
/// \throws mr::dimension_mismatch a vector without 3 entries
/// \throws mr::invalid_value a non-finite entry, a zero omega or h
SubproblemSolutions Subproblem4(const arma::vec& omega, const arma::vec& q, const arma::vec& h,
                                const arma::vec& p, double d);

/// \brief The covered families of 6R chains (docs/SPEC.md §11.3).
enum class IkFamily {
  SphericalWristTwoParallel,     ///< joints 4–6 meet in a point, 2 ∥ 3, 1 ∦ 2
  SphericalWristTwoIntersecting,  ///< joints 4–6 meet in a point, 1–2 intersect
  ThreeParallelTwoIntersecting    ///< 2 ∥ 3 ∥ 4, 5–6 intersect, 1 ∦ 2, 5 ∦ 2 (the UR family)
};

/// \brief The family's name: "spherical_wrist_two_parallel",
/// "spherical_wrist_two_intersecting" or "three_parallel_two_intersecting".
/// \param[in] family the family
/// \return its name (a static string)
const char* IkFamilyName(IkFamily family) noexcept;

/// \brief Options of mr::AnalyticIkSolver.
struct AnalyticIkOptions {
  /// \brief τ of the family detection (parallel: ‖ω̂ᵢ × ω̂ⱼ‖ ≤ τ; intersecting, zero pitch:
  /// within τ·s), in (0, 1e-2].
  double detection_tolerance = 1e-6;
};

/// \brief One IK solution.
struct AnalyticIkSolution {
  std::array<double, 6> theta{};  ///< the joint values
  bool exact = false;          ///< FK(θ) = T within 1e-9·s on every error component
  bool continuum = false;      ///< a singular branch: one angle was free (see the query)
  bool within_limits = false;  ///< every joint lies within its limits
};

/// \brief What a solve is asked for beyond the target.
struct AnalyticIkQuery {
  /// \brief n joint values: solutions sorted by distance to it, angles wrapped nearest it,
  /// free angles of a singular branch set to its values (std::nullopt: none).
  std::optional<arma::vec> reference;
  bool within_limits_only = false;  ///< drop the solutions not within the limits
};

#if MR_BACKEND_RUST
namespace detail {
/// \brief The Rust backend's owner of an `mr_analytic_ik_solver` handle: copying clones the
/// handle (`mr_analytic_ik_solver_clone`), moving transfers it. Bodies in
/// rust/analytic_ik.hxx.
class AnalyticIkHandle {
 public:
  /// \brief No handle.
  AnalyticIkHandle() noexcept = default;
  /// \brief Takes ownership of `p`.
  explicit AnalyticIkHandle(mr_analytic_ik_solver* p) noexcept : p_(p) {}
  /// \brief A new handle for the same chain, limits and options.
  AnalyticIkHandle(const AnalyticIkHandle& other);
  /// \brief Replaces the handle by a clone of `other`'s (strong guarantee).
  AnalyticIkHandle& operator=(const AnalyticIkHandle& other);
  /// \brief Takes `other`'s handle (`other` is left without one).
  AnalyticIkHandle(AnalyticIkHandle&& other) noexcept : p_(other.p_) { other.p_ = nullptr; }
  /// \brief Releases this handle and takes `other`'s.
  AnalyticIkHandle& operator=(AnalyticIkHandle&& other) noexcept;
  /// \brief Releases the handle.
  ~AnalyticIkHandle();
  /// \brief The handle (null when moved from).
  mr_analytic_ik_solver* get() const noexcept { return p_; }

 private:
  mr_analytic_ik_solver* p_ = nullptr;
};
}  // namespace detail
#endif

/// \brief Every IK solution of a 6R chain of a covered family (docs/SPEC.md §11.3). Build
/// once (the family is detected then), call solve() many times.
///
/// A value type on both backends (copyable, nothrow-movable). Immutable after construction:
/// solve() is const and thread-safe, and allocates nothing when the output vector already
/// has capacity for 8 solutions.
class AnalyticIkSolver {
 public:
  /// \brief Detects the chain's family.
  /// \param[in] form IkForm::Space (screws = Slist) or IkForm::Body (screws = Blist)
  /// \param[in] M home configuration, 4×4
  /// \param[in] screws 6×n screw axes
  /// \param[in] lower n lower limits (−∞ allowed)
  /// \param[in] upper n upper limits (+∞ allowed)
  /// \param[in] options detection options
  /// \throws mr::dimension_mismatch (in this order) M not 4×4, screws not 6 rows, lower or
  ///         upper not n entries
  /// \throws mr::invalid_value a non-finite entry of M or the screws, the limit rules of
  ///         mr::IkSolver, a detection tolerance outside (0, 1e-2], a joint that is not
  ///         revolute of zero pitch, a chain in no covered family (n ≠ 6 included; the
  ///         message names the tests that failed)
  AnalyticIkSolver(IkForm form, const arma::mat& M, const arma::mat& screws,
                   const arma::vec& lower, const arma::vec& upper,
                   const AnalyticIkOptions& options = AnalyticIkOptions());

  /// \brief The solver of a robot's chain: its M, Slist, lower and upper.
  /// \param[in] robot the robot
  /// \param[in] options detection options
  /// \throws mr::dimension_mismatch, mr::invalid_value as the other constructor
  explicit AnalyticIkSolver(const Robot& robot,
                            const AnalyticIkOptions& options = AnalyticIkOptions());

  /// \brief The detected family.
  /// \return the family
  IkFamily family() const;
  /// \brief The number of joints.
  /// \return 6
  std::size_t dof() const;
  /// \brief The options in force.
  /// \return the options
  const AnalyticIkOptions& options() const;

  /// \brief Every solution of T(θ) = T into `out` (replaced; untouched on error): up to 8,
  /// each refined on the chain, flagged, wrapped into the limits by whole turns where that
  /// works, deduplicated; sorted by distance to the query's reference when it has one.
  /// \param[in] T target, 4×4 rigid transform
  /// \param[out] out the solutions (at least one unless within_limits_only drops them all,
  ///            or every branch's arithmetic overflows: a target beyond ~1e154, whose
  ///            branches are dropped, docs/SPEC.md §11.3 step 3)
  /// \param[in] query reference and filter
  /// \throws mr::dimension_mismatch T not 4×4, a reference not n entries
  /// \throws mr::invalid_value non-finite T or reference, T not rigid (the rule of
  ///         mr::IkSolver::solve)
  void solve(const arma::mat& T, std::vector<AnalyticIkSolution>& out,
             const AnalyticIkQuery& query = AnalyticIkQuery()) const;

  /// \brief solve() into a new vector.
  /// \param[in] T target
  /// \param[in] query reference and filter
  /// \return the solutions
  /// \throws mr::dimension_mismatch, mr::invalid_value as the other overload
  std::vector<AnalyticIkSolution> solve(const arma::mat& T,
                                        const AnalyticIkQuery& query = AnalyticIkQuery()) const;

 private:
#if MR_BACKEND_RUST
  detail::AnalyticIkHandle handle_;
  IkFamily family_ = IkFamily::SphericalWristTwoParallel;
  std::vector<double> lower_, upper_;
  AnalyticIkOptions options_;
#else
  friend class IkSolver;
  // The solutions of a checked target (rd row-major, pd), wrapped nearest `ref` (n values,
  // or null) into `buf`; returns how many. Allocates nothing.
  std::size_t solve_raw(const detail::Rp& target, const double* ref,
                        std::array<AnalyticIkSolution, 8>& buf) const;

  IkFamily family_ = IkFamily::SphericalWristTwoParallel;
  AnalyticIkOptions options_;
  double scale_ = 1.0;          // s of the detection and the flags
  double m_[16] = {};           // M, column-major
  double s_[36] = {};           // the space screws S (as given or [Ad_M]B), column-major
  double w_[6] = {};            // ‖ωᵢ‖
  double what_[18] = {};        // ω̂ᵢ
  double q_[18] = {};           // a point qᵢ on axis i
  double pw_[3] = {};           // the wrist centre (or the 5–6 meeting point)
  double p12_[3] = {};          // the 1–2 meeting point (SphericalWristTwoIntersecting)
  double minv_[12] = {};        // M⁻¹: R row-major, then p
  double x6_[3] = {};           // a unit vector ⊥ ω̂₆ (the wrist's θ₆)
  double xh_[3] = {};           // a unit vector ⊥ ω̂₂ (the three-parallel ψ)
  double hpw_ = 0.0;            // ω̂₂ᵀ p_w
  double sg_[2] = {1.0, 1.0};   // sign(ω̂₃ᵀω̂₂), sign(ω̂₄ᵀω̂₂)
  bool exact_fit_ = false;      // every detection deviation ≤ 1e-11 (docs/SPEC.md §11.3)
  std::array<double, 6> lower_{}, upper_{};
#endif
};

/// \brief Every solution of the space chain (Slist, M) for T, without limits (builds an
/// AnalyticIkSolver, so it allocates).
/// \param[in] Slist 6×6 screw axes in the space frame
/// \param[in] M home configuration
/// \param[in] T target
/// \return the solutions
/// \throws mr::dimension_mismatch, mr::invalid_value as AnalyticIkSolver's constructor and
///         solve(), the message starting "IKinAnalytic: "
std::vector<AnalyticIkSolution> IKinAnalytic(const arma::mat& Slist, const arma::mat& M,
                                             const arma::mat& T);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/analytic_ik.hxx"
#endif

#endif  // MODERN_ROBOTICS_ANALYTIC_IK_HPP
