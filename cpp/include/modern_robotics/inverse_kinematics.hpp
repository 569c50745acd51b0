/// \file inverse_kinematics.hpp
/// \brief Chapter 6 of Lynch & Park, *Modern Robotics* (2017): numerical inverse
/// kinematics by Newton–Raphson iteration (textbook §6.2.2).
///
/// The iteration is the reference's exactly: the error twist is checked before the first
/// step, at most 20 steps θ ← θ + J†V are taken with numpy's pseudo-inverse (singular
/// values below 1e-15·σ_max dropped), and the result is (θ, converged). Not converging is
/// not an error: the pair's second member is false.
#ifndef MODERN_ROBOTICS_INVERSE_KINEMATICS_HPP
#define MODERN_ROBOTICS_INVERSE_KINEMATICS_HPP

#include <modern_robotics/backend.hpp>

#include <armadillo>
#include <utility>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief Inverse kinematics in the body frame (textbook §6.2.2, Newton–Raphson with the
/// body Jacobian and its pseudo-inverse J_b†): V_b = log(T_sb⁻¹(θⁱ) T_sd),
/// θⁱ⁺¹ = θⁱ + J_b†(θⁱ) V_b, until ‖ω_b‖ ≤ eomg and ‖v_b‖ ≤ ev or 20 steps.
/// \param[in] Blist the joint screw axes in the end-effector frame at home, 6×n
/// \param[in] M the home configuration of the end-effector (4×4)
/// \param[in] T the desired end-effector configuration T_sd (4×4)
/// \param[in] thetalist0 the initial guess, n entries (not modified)
/// \param[in] eomg the tolerance on the orientation error ‖ω_b‖ (≥ 0)
/// \param[in] ev the tolerance on the position error ‖v_b‖ (≥ 0)
/// \return (θ, success): the last iterate (n entries) and whether it meets both tolerances
///         (a NaN error counts as not met)
/// \throws mr::dimension_mismatch if Blist does not have 6 rows, M or T is not 4×4, or
///         thetalist0 does not have one entry per column of Blist
/// \throws mr::invalid_value if eomg or ev is negative or NaN
std::pair<arma::vec, bool> IKinBody(const arma::mat& Blist, const arma::mat& M,
                                    const arma::mat& T, const arma::vec& thetalist0,
                                    double eomg, double ev);

/// \brief Inverse kinematics in the space frame (textbook §6.2.2, the space-frame form):
/// V_s = [Ad_{T_sb}] log(T_sb⁻¹(θⁱ) T_sd), θⁱ⁺¹ = θⁱ + J_s†(θⁱ) V_s, until ‖ω_s‖ ≤ eomg
/// and ‖v_s‖ ≤ ev or 20 steps.
/// \param[in] Slist the joint screw axes in the space frame at home, 6×n
/// \param[in] M the home configuration of the end-effector (4×4)
/// \param[in] T the desired end-effector configuration T_sd (4×4)
/// \param[in] thetalist0 the initial guess, n entries (not modified)
/// \param[in] eomg the tolerance on the orientation error ‖ω_s‖ (≥ 0)
/// \param[in] ev the tolerance on the position error ‖v_s‖ (≥ 0)
/// \return (θ, success): the last iterate (n entries) and whether it meets both tolerances
///         (a NaN error counts as not met)
/// \throws mr::dimension_mismatch if Slist does not have 6 rows, M or T is not 4×4, or
///         thetalist0 does not have one entry per column of Slist
/// \throws mr::invalid_value if eomg or ev is negative or NaN
std::pair<arma::vec, bool> IKinSpace(const arma::mat& Slist, const arma::mat& M,
                                     const arma::mat& T, const arma::vec& thetalist0,
                                     double eomg, double ev);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/inverse_kinematics.hxx"
#endif

#endif  // MODERN_ROBOTICS_INVERSE_KINEMATICS_HPP
