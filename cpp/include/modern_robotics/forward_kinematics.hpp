/// \file forward_kinematics.hpp
/// \brief Chapter 4 of Lynch & Park, *Modern Robotics* (2017): forward kinematics of open
/// chains by the product of exponentials.
///
/// Screw lists are 6×n `arma::mat` (one screw axis [ω; v] per column), joint vectors
/// n-element `arma::vec`, frames 4×4 `arma::mat`. n = 0 (an empty chain) is allowed.
#ifndef MODERN_ROBOTICS_FORWARD_KINEMATICS_HPP
#define MODERN_ROBOTICS_FORWARD_KINEMATICS_HPP

#include <modern_robotics/backend.hpp>

#include <armadillo>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief Forward kinematics in the end-effector (body) frame, the body form of the
/// product of exponentials (textbook Eq. 4.16): T = M e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ}.
/// \param[in] M the home configuration of the end-effector (4×4)
/// \param[in] Blist the joint screw axes in the end-effector frame at home, 6×n (one per column)
/// \param[in] thetalist the joint coordinates, n entries
/// \return the end-effector configuration T (4×4)
/// \throws mr::dimension_mismatch if M is not 4×4, Blist does not have 6 rows, or
///         thetalist does not have one entry per column of Blist
arma::mat FKinBody(const arma::mat& M, const arma::mat& Blist, const arma::vec& thetalist);

/// \brief Forward kinematics in the space frame, the space form of the product of
/// exponentials (textbook Eq. 4.14): T = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M.
/// \param[in] M the home configuration of the end-effector (4×4)
/// \param[in] Slist the joint screw axes in the space frame at home, 6×n (one per column)
/// \param[in] thetalist the joint coordinates, n entries
/// \return the end-effector configuration T (4×4)
/// \throws mr::dimension_mismatch if M is not 4×4, Slist does not have 6 rows, or
///         thetalist does not have one entry per column of Slist
///         ("FKinSpace: thetalist has 2 entries but Slist has 3 columns")
arma::mat FKinSpace(const arma::mat& M, const arma::mat& Slist, const arma::vec& thetalist);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/forward_kinematics.hxx"
#endif

#endif  // MODERN_ROBOTICS_FORWARD_KINEMATICS_HPP
