/// \file dynamics.hpp
/// \brief Chapter 8 of Modern Robotics: dynamics of open chains.
///
/// Conventions (those of the reference `modern_robotics` 1.1.1):
/// - `Slist` is 6×n, the joints' screw axes in the space frame at the home position, one
///   axis `[ω; v]` per column. n = 0 (an empty chain) is allowed.
/// - `Mlist` holds n+1 4×4 frames: `Mlist[i]` is M_{i,i+1}, the home-position frame of link
///   i+1 (at its centre of mass) relative to link i (`Mlist[0]` relative to the space
///   frame); `Mlist[n]` is the end-effector frame {n+1} relative to link n.
/// - `Glist` holds n 6×6 spatial inertias G_i, expressed in the link frames (rotational
///   block first, §8.2.1). Every function uses the symmetric part ½(G_i + G_iᵀ) of each
///   (the reference's answer for a symmetric G_i; for a non-symmetric one the mass matrix is
///   still symmetric and ForwardDynamics inverts InverseDynamics).
/// - `g` is the 3-vector of gravitational acceleration (e.g. `{0, 0, -9.8}`); `Ftip` the
///   6-vector wrench `[m; f]` the end-effector applies to the environment, in frame {n+1}.
///
/// All shapes are checked before anything is read (mr::dimension_mismatch, whose message
/// names the function, the argument and the shapes), then the domains (mr::invalid_value).
/// Non-finite values propagate through the arithmetic.
///
/// Equation of motion (Eq. 8.1 with the tip wrench): τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip.
#ifndef MODERN_ROBOTICS_DYNAMICS_HPP
#define MODERN_ROBOTICS_DYNAMICS_HPP

#include <modern_robotics/backend.hpp>

#include <armadillo>
#include <tuple>
#include <utility>
#include <vector>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief Inverse dynamics of an open chain by the recursive Newton–Euler algorithm
/// (§8.3.2, Eqs. 8.50–8.56): the joint forces/torques τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip.
/// \param[in] thetalist   n-vector of joint variables θ
/// \param[in] dthetalist  n-vector of joint rates θ̇
/// \param[in] ddthetalist n-vector of joint accelerations θ̈
/// \param[in] g           3-vector, gravitational acceleration in the space frame
/// \param[in] Ftip        6-vector, wrench applied by the end-effector, in frame {n+1}
/// \param[in] Mlist       n+1 matrices, each 4×4: M_{i,i+1} at the home position
/// \param[in] Glist       n matrices, each 6×6: spatial inertias G_i of the links
/// \param[in] Slist       6×n screw axes in the space frame, one per column
/// \return the n-vector of joint forces/torques τ
/// \throws mr::dimension_mismatch if Slist is not 6×n, a joint vector does not have n
///         entries, g does not have 3 or Ftip 6 entries, Mlist does not hold n+1 4×4
///         matrices or Glist n 6×6 matrices
arma::vec InverseDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                          const arma::vec& ddthetalist, const arma::vec& g,
                          const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
                          const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief The joint-space mass matrix M(θ) of Eq. 8.1, by the composite-rigid-body
/// algorithm (O(n²); column i equals InverseDynamics with θ̈ = e_i and θ̇, g, F_tip zero,
/// which is how the reference computes it).
/// \param[in] thetalist n-vector of joint variables θ
/// \param[in] Mlist     n+1 matrices, each 4×4: M_{i,i+1} at the home position
/// \param[in] Glist     n matrices, each 6×6: spatial inertias G_i
/// \param[in] Slist     6×n screw axes in the space frame
/// \return the n×n mass matrix M(θ) (symmetric positive definite for a physical robot)
/// \throws mr::dimension_mismatch on any shape mismatch (as InverseDynamics)
arma::mat MassMatrix(const arma::vec& thetalist, const std::vector<arma::mat>& Mlist,
                     const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief The Coriolis and centripetal terms c(θ, θ̇) of Eq. 8.1: the RNEA with θ̈, g and
/// F_tip zero.
/// \param[in] thetalist  n-vector of joint variables θ
/// \param[in] dthetalist n-vector of joint rates θ̇
/// \param[in] Mlist      n+1 matrices, each 4×4
/// \param[in] Glist      n matrices, each 6×6
/// \param[in] Slist      6×n screw axes in the space frame
/// \return the n-vector c(θ, θ̇)
/// \throws mr::dimension_mismatch on any shape mismatch
arma::vec VelQuadraticForces(const arma::vec& thetalist, const arma::vec& dthetalist,
                             const std::vector<arma::mat>& Mlist,
                             const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief The gravity torques g(θ) of Eq. 8.1: the RNEA with θ̇, θ̈ and F_tip zero.
/// \param[in] thetalist n-vector of joint variables θ
/// \param[in] g         3-vector, gravitational acceleration
/// \param[in] Mlist     n+1 matrices, each 4×4
/// \param[in] Glist     n matrices, each 6×6
/// \param[in] Slist     6×n screw axes in the space frame
/// \return the n-vector of joint forces/torques needed to hold the chain against gravity
/// \throws mr::dimension_mismatch on any shape mismatch
arma::vec GravityForces(const arma::vec& thetalist, const arma::vec& g,
                        const std::vector<arma::mat>& Mlist,
                        const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief The joint forces/torques Jᵀ(θ)F_tip needed only to create the tip wrench
/// (Eq. 8.1's last term): the RNEA with θ̇, θ̈ and g zero.
/// \param[in] thetalist n-vector of joint variables θ
/// \param[in] Ftip      6-vector, wrench applied by the end-effector, in frame {n+1}
/// \param[in] Mlist     n+1 matrices, each 4×4
/// \param[in] Glist     n matrices, each 6×6
/// \param[in] Slist     6×n screw axes in the space frame
/// \return the n-vector Jᵀ(θ)F_tip
/// \throws mr::dimension_mismatch on any shape mismatch
arma::vec EndEffectorForces(const arma::vec& thetalist, const arma::vec& Ftip,
                            const std::vector<arma::mat>& Mlist,
                            const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief Forward dynamics θ̈ = M(θ)⁻¹(τ − c(θ, θ̇) − g(θ) − Jᵀ(θ)F_tip) (Eq. 8.1 solved for θ̈,
/// §8.5) by the O(n) articulated-body algorithm; agrees with the reference's explicit
/// inverse to rounding.
/// \param[in] thetalist  n-vector of joint variables θ
/// \param[in] dthetalist n-vector of joint rates θ̇
/// \param[in] taulist    n-vector of joint forces/torques τ
/// \param[in] g          3-vector, gravitational acceleration
/// \param[in] Ftip       6-vector, wrench applied by the end-effector, in frame {n+1}
/// \param[in] Mlist      n+1 matrices, each 4×4
/// \param[in] Glist      n matrices, each 6×6
/// \param[in] Slist      6×n screw axes in the space frame
/// \return the n-vector of joint accelerations θ̈
/// \throws mr::dimension_mismatch on any shape mismatch
/// \throws mr::singular_error if the mass matrix is not positive definite to working
///         precision: an articulated inertia Dᵢ = A_iᵀ I^A_i A_i ≤ 64ε·max|I^A_i|·‖A_i‖₁²
///         (all-zero or near-zero inertias, a zero screw axis); the same test in every
///         ForwardDynamics path and in mr::Model
arma::vec ForwardDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                          const arma::vec& taulist, const arma::vec& g, const arma::vec& Ftip,
                          const std::vector<arma::mat>& Mlist,
                          const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief One first-order Euler step (§8.5): θ ← θ + Δt θ̇, θ̇ ← θ̇ + Δt θ̈.
/// \param[in] thetalist   n-vector of joint variables
/// \param[in] dthetalist  n-vector of joint rates
/// \param[in] ddthetalist n-vector of joint accelerations
/// \param[in] dt          the time step Δt, > 0
/// \return (thetalistNext, dthetalistNext), both n-vectors
/// \throws mr::dimension_mismatch if the three vectors differ in length
/// \throws mr::invalid_value if dt is not > 0 (NaN included)
std::pair<arma::vec, arma::vec> EulerStep(const arma::vec& thetalist,
                                          const arma::vec& dthetalist,
                                          const arma::vec& ddthetalist, double dt);

/// \brief Inverse dynamics along a trajectory (the RNEA of §8.3.2 at every row): row k of the result is
/// InverseDynamics of row k of the inputs.
/// \param[in] thetamat   N×n joint variables, one time step per row
/// \param[in] dthetamat  N×n joint rates
/// \param[in] ddthetamat N×n joint accelerations
/// \param[in] g          3-vector, gravitational acceleration
/// \param[in] Ftipmat    N×6 tip wrenches, one per row (a zero matrix for none)
/// \param[in] Mlist      n+1 matrices, each 4×4
/// \param[in] Glist      n matrices, each 6×6
/// \param[in] Slist      6×n screw axes in the space frame
/// \return the N×n joint forces/torques (N = 0 gives a 0×n matrix)
/// \throws mr::dimension_mismatch on any shape mismatch (all matrices must share N)
arma::mat InverseDynamicsTrajectory(const arma::mat& thetamat, const arma::mat& dthetamat,
                                    const arma::mat& ddthetamat, const arma::vec& g,
                                    const arma::mat& Ftipmat,
                                    const std::vector<arma::mat>& Mlist,
                                    const std::vector<arma::mat>& Glist,
                                    const arma::mat& Slist);

/// \brief Simulates the chain under an open-loop torque history (§8.5): row 0 of the
/// result is the initial state; row k+1 is reached from row k by `intRes` Euler steps of
/// dt/intRes, each with θ̈ = ForwardDynamics(θ, θ̇, row k of taumat, g, row k of Ftipmat).
/// The last row of taumat and Ftipmat is not used, as in the reference.
/// \param[in] thetalist  n-vector, initial joint variables
/// \param[in] dthetalist n-vector, initial joint rates
/// \param[in] taumat     N×n joint forces/torques, N ≥ 1
/// \param[in] g          3-vector, gravitational acceleration
/// \param[in] Ftipmat    N×6 tip wrenches
/// \param[in] Mlist      n+1 matrices, each 4×4
/// \param[in] Glist      n matrices, each 6×6
/// \param[in] Slist      6×n screw axes in the space frame
/// \param[in] dt         time between rows of taumat, > 0
/// \param[in] intRes     number of Euler steps per row, 1 ≤ intRes ≤ 1 000 000
/// \return (thetamat, dthetamat), both N×n
/// \throws mr::dimension_mismatch on any shape mismatch
/// \throws mr::invalid_value if N < 1, dt is not > 0, intRes is outside [1, 1 000 000] or
///         the N×n outputs are too large to allocate
/// \throws mr::singular_error if the mass matrix is singular along the way
std::pair<arma::mat, arma::mat> ForwardDynamicsTrajectory(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::mat& taumat,
    const arma::vec& g, const arma::mat& Ftipmat, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, double dt, int intRes);

// --- Derivatives of the dynamics (beyond the reference; docs/SPEC.md §10) ---------------

/// \brief The partial derivatives of the inverse dynamics τ(θ, θ̇, θ̈) with respect to θ and
/// θ̇, analytically, by differentiating the recursive Newton–Euler algorithm (Eqs. 8.50–8.54:
/// V_i = [Ad_{T_{i,i−1}}]V_{i−1} + A_iθ̇_i, V̇_i = [Ad_{T_{i,i−1}}]V̇_{i−1} + [ad_{V_i}]A_iθ̇_i +
/// A_iθ̈_i, F_i = [Ad_{T_{i+1,i}}]ᵀF_{i+1} + G_iV̇_i − [ad_{V_i}]ᵀG_iV_i, τ_i = A_iᵀF_i) with
/// ∂[Ad_{T_{i,i−1}}]X/∂θ_i = [ad_{[Ad_{T_{i,i−1}}]X}]A_i, in O(n²); see docs/SPEC.md §10 (the
/// derivatives). ∂τ/∂θ̈ is the mass matrix (MassMatrix).
/// \param[in] thetalist   n-vector of joint variables θ
/// \param[in] dthetalist  n-vector of joint rates θ̇
/// \param[in] ddthetalist n-vector of joint accelerations θ̈
/// \param[in] g           3-vector, gravitational acceleration in the space frame
/// \param[in] Ftip        6-vector, wrench applied by the end-effector, in frame {n+1}
///                        (constant: it does not depend on θ)
/// \param[in] Mlist       n+1 matrices, each 4×4: M_{i,i+1} at the home position
/// \param[in] Glist       n matrices, each 6×6: spatial inertias G_i of the links
/// \param[in] Slist       6×n screw axes in the space frame, one per column
/// \return (dtau_dtheta, dtau_ddtheta), each n×n: entry (i, k) is ∂τ_i/∂θ_k, respectively
///         ∂τ_i/∂θ̇_k, at (θ, θ̇, θ̈); n = 0 gives two 0×0 matrices
/// \throws mr::dimension_mismatch on any shape mismatch, with InverseDynamics's checks in
///         its order
/// \throws mr::invalid_value if the n×n outputs or the O(n²) workspace are too large to
///         allocate
std::pair<arma::mat, arma::mat> InverseDynamicsDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& ddthetalist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief The partial derivatives of the forward dynamics θ̈ = M(θ)⁻¹(τ − c(θ, θ̇) − g(θ) −
/// Jᵀ(θ)F_tip) (Eq. 8.1 solved for θ̈, §8.5): θ̈ by the articulated-body algorithm (as
/// ForwardDynamics), then, differentiating M(θ)θ̈ + h(θ, θ̇) = τ,
/// ∂θ̈/∂θ = −M⁻¹ ∂τ/∂θ and ∂θ̈/∂θ̇ = −M⁻¹ ∂τ/∂θ̇ (InverseDynamicsDerivatives at that θ̈, the
/// RNEA of Eqs. 8.50–8.54 differentiated) and ∂θ̈/∂τ = M⁻¹, with M(θ) by the
/// composite-rigid-body algorithm and a Cholesky factorisation; see docs/SPEC.md §10 (the
/// derivatives).
/// \param[in] thetalist  n-vector of joint variables θ
/// \param[in] dthetalist n-vector of joint rates θ̇
/// \param[in] taulist    n-vector of joint forces/torques τ
/// \param[in] g          3-vector, gravitational acceleration
/// \param[in] Ftip       6-vector, wrench applied by the end-effector, in frame {n+1}
/// \param[in] Mlist      n+1 matrices, each 4×4
/// \param[in] Glist      n matrices, each 6×6
/// \param[in] Slist      6×n screw axes in the space frame
/// \return (dddtheta_dtheta, dddtheta_ddtheta, dddtheta_dtau), each n×n: entry (i, k) is
///         ∂θ̈_i/∂θ_k, ∂θ̈_i/∂θ̇_k, ∂θ̈_i/∂τ_k; the last is M(θ)⁻¹, exactly symmetric; n = 0
///         gives three 0×0 matrices
/// \throws mr::dimension_mismatch on any shape mismatch, with ForwardDynamics's checks in
///         its order
/// \throws mr::invalid_value if the outputs or the O(n²) workspace are too large to allocate
/// \throws mr::singular_error if the mass matrix is not positive definite to working
///         precision: ForwardDynamics's test (docs/SPEC.md §2, §6 rule 1), in the same
///         articulated-body pass and with its message
std::tuple<arma::mat, arma::mat, arma::mat> ForwardDynamicsDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& taulist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist);

/// \brief The derivatives of one Euler step of the forward dynamics (§8.5), x⁺ = (θ + Δt θ̇,
/// θ̇ + Δt ForwardDynamics(θ, θ̇, τ, …)) — EulerStep of ForwardDynamics, one step of
/// ForwardDynamicsTrajectory with intRes = 1 — with respect to the state x = (θ, θ̇) and to
/// τ: A = ∂x⁺/∂x = [[I, Δt I], [Δt ∂θ̈/∂θ, I + Δt ∂θ̈/∂θ̇]], B = ∂x⁺/∂τ = [[0], [Δt M⁻¹]]
/// (ForwardDynamicsDerivatives' blocks; the linearisation of the discrete dynamics used by
/// LQR and iLQR); see docs/SPEC.md §10 (the derivatives).
/// \param[in] thetalist  n-vector of joint variables θ
/// \param[in] dthetalist n-vector of joint rates θ̇
/// \param[in] taulist    n-vector of joint forces/torques τ
/// \param[in] g          3-vector, gravitational acceleration
/// \param[in] Ftip       6-vector, wrench applied by the end-effector, in frame {n+1}
/// \param[in] Mlist      n+1 matrices, each 4×4
/// \param[in] Glist      n matrices, each 6×6
/// \param[in] Slist      6×n screw axes in the space frame
/// \param[in] dt         the time step Δt, > 0
/// \return (A, B): A is 2n×2n, B is 2n×n; n = 0 gives two 0×0 matrices
/// \throws mr::dimension_mismatch on any shape mismatch (ForwardDynamics's checks)
/// \throws mr::invalid_value if dt is not > 0 (NaN included; EulerStep's check, after the
///         shapes), or if the outputs or the workspace are too large to allocate
/// \throws mr::singular_error if the mass matrix is not positive definite to working
///         precision (ForwardDynamics's test and message)
std::pair<arma::mat, arma::mat> EulerStepDerivatives(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& taulist,
    const arma::vec& g, const arma::vec& Ftip, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, double dt);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/dynamics.hxx"
#endif

#endif  // MODERN_ROBOTICS_DYNAMICS_HPP
