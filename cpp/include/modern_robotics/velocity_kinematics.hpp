/// \file velocity_kinematics.hpp
/// \brief Chapter 5 of Lynch & Park, *Modern Robotics* (2017): velocity kinematics, the
/// space and body Jacobians of open chains and their time derivatives.
///
/// Screw lists are 6×n `arma::mat`, joint vectors n-element `arma::vec`; the Jacobians are
/// 6×n `arma::mat` whose columns are twists [ω; v]. n = 0 is allowed (a 6×0 Jacobian).
#ifndef MODERN_ROBOTICS_VELOCITY_KINEMATICS_HPP
#define MODERN_ROBOTICS_VELOCITY_KINEMATICS_HPP

#include <modern_robotics/backend.hpp>

#include <armadillo>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief The body Jacobian (textbook Eq. 5.18):
/// J_{b,n} = Bₙ and J_{b,i} = [Ad_{e^{−[B_n]θ_n} ⋯ e^{−[B_{i+1}]θ_{i+1}}}] Bᵢ.
/// \param[in] Blist the joint screw axes in the end-effector frame at home, 6×n
/// \param[in] thetalist the joint coordinates, n entries
/// \return J_b (6×n), with V_b = J_b θ̇
/// \throws mr::dimension_mismatch if Blist does not have 6 rows or thetalist does not have
///         one entry per column of Blist
arma::mat JacobianBody(const arma::mat& Blist, const arma::vec& thetalist);

/// \brief The space Jacobian (textbook Eq. 5.11):
/// J_{s,1} = S₁ and J_{s,i} = [Ad_{e^{[S₁]θ₁} ⋯ e^{[S_{i−1}]θ_{i−1}}}] Sᵢ.
/// \param[in] Slist the joint screw axes in the space frame at home, 6×n
/// \param[in] thetalist the joint coordinates, n entries
/// \return J_s (6×n), with V_s = J_s θ̇
/// \throws mr::dimension_mismatch if Slist does not have 6 rows or thetalist does not have
///         one entry per column of Slist
arma::mat JacobianSpace(const arma::mat& Slist, const arma::vec& thetalist);

/// \brief The time derivative of the space Jacobian along a joint trajectory θ(t)
/// (beyond the reference; docs/SPEC.md §10 (the derivatives)): d/dt JacobianSpace(Slist, θ(t))
/// at θ̇. Differentiating Eq. 5.11, J̇_{s,1} = 0 and J̇_{s,i} = [ad_{V_{i−1}}] J_{s,i} with
/// V_{i−1} = Σ_{k<i} J_{s,k} θ̇_k (Eq. 8.38's [ad_V]); O(n). With it the spatial
/// acceleration is V̇_s = J_s θ̈ + J̇_s θ̇.
/// \param[in] Slist the joint screw axes in the space frame at home, 6×n
/// \param[in] thetalist the joint coordinates θ, n entries
/// \param[in] dthetalist the joint rates θ̇, n entries
/// \return J̇_s (6×n)
/// \throws mr::dimension_mismatch if Slist does not have 6 rows, or thetalist or dthetalist
///         does not have one entry per column of Slist
arma::mat JacobianSpaceDot(const arma::mat& Slist, const arma::vec& thetalist,
                           const arma::vec& dthetalist);

/// \brief The time derivative of the body Jacobian along a joint trajectory θ(t) (beyond the
/// reference; docs/SPEC.md §10 (the derivatives)): d/dt JacobianBody(Blist, θ(t)) at θ̇.
/// Differentiating Eq. 5.18, J̇_{b,n} = 0 and J̇_{b,i} = −[ad_{U_i}] J_{b,i} with
/// U_i = Σ_{k>i} J_{b,k} θ̇_k; O(n). With it V̇_b = J_b θ̈ + J̇_b θ̇.
/// \param[in] Blist the joint screw axes in the end-effector frame at home, 6×n
/// \param[in] thetalist the joint coordinates θ, n entries
/// \param[in] dthetalist the joint rates θ̇, n entries
/// \return J̇_b (6×n)
/// \throws mr::dimension_mismatch if Blist does not have 6 rows, or thetalist or dthetalist
///         does not have one entry per column of Blist
arma::mat JacobianBodyDot(const arma::mat& Blist, const arma::vec& thetalist,
                          const arma::vec& dthetalist);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/velocity_kinematics.hxx"
#endif

#endif  // MODERN_ROBOTICS_VELOCITY_KINEMATICS_HPP
