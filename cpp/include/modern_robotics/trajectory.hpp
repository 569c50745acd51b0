/// \file trajectory.hpp
/// \brief Chapter 9 of Modern Robotics: trajectory generation.
///
/// Point-to-point, rest-to-rest motions (§9.2) along a path (§9.2.1) scaled by a cubic
/// (method 3) or quintic (method 5, zero boundary velocities and accelerations)
/// polynomial time scaling s(t) (§9.2.2.1), sampled at N ≥ 2 instants t_i = i·Tf/(N − 1),
/// i = 0 … N−1 (the first sample is the start, the last the end).
///
/// Shapes are checked first (mr::dimension_mismatch), then the domains (mr::invalid_value):
/// Tf > 0 (NaN rejected), N ≥ 2 (the reference divides by zero at N = 1), method ∈ {3, 5}.
#ifndef MODERN_ROBOTICS_TRAJECTORY_HPP
#define MODERN_ROBOTICS_TRAJECTORY_HPP

#include <modern_robotics/backend.hpp>

#include <armadillo>
#include <vector>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief The cubic time scaling s(t) = 3(t/T)² − 2(t/T)³ (§9.2.2.1, third order): s(0) = 0,
/// s(T) = 1, zero velocity at both ends.
/// \param[in] Tf total time of the motion T, > 0
/// \param[in] t  the current time (outside [0, Tf] the polynomial is still evaluated)
/// \return s(t)
/// \throws mr::invalid_value if Tf is not > 0 (NaN included)
double CubicTimeScaling(double Tf, double t);

/// \brief The quintic time scaling s(t) = 10(t/T)³ − 15(t/T)⁴ + 6(t/T)⁵ (§9.2.2.1, fifth
/// order, zero velocity and acceleration at both ends).
/// \param[in] Tf total time of the motion T, > 0
/// \param[in] t  the current time
/// \return s(t)
/// \throws mr::invalid_value if Tf is not > 0 (NaN included)
double QuinticTimeScaling(double Tf, double t);

/// \brief A straight-line trajectory in joint space (§9.2.1): θ(s) = s θ_end + (1 − s) θ_start,
/// sampled at N instants.
/// \param[in] thetastart n-vector, the initial joint variables
/// \param[in] thetaend   n-vector, the final joint variables
/// \param[in] Tf         total time of the motion, > 0
/// \param[in] N          number of samples, ≥ 2
/// \param[in] method     3 (cubic) or 5 (quintic) time scaling
/// \return the N×n trajectory, one sample per row: row 0 is thetastart, row N−1 thetaend
/// \throws mr::dimension_mismatch if thetastart and thetaend differ in length
/// \throws mr::invalid_value if Tf ≤ 0, N < 2, method is not 3 or 5, or the output is
///         too large to allocate (messages report the values passed)
arma::mat JointTrajectory(const arma::vec& thetastart, const arma::vec& thetaend, double Tf,
                          int N, int method);

/// \brief A trajectory along the constant screw motion from Xstart to Xend (§9.2.1):
/// X(s) = X_start exp(log(X_start⁻¹ X_end) s), sampled at N instants.
/// \param[in] Xstart 4×4, the initial end-effector configuration in SE(3)
/// \param[in] Xend   4×4, the final end-effector configuration in SE(3)
/// \param[in] Tf     total time of the motion, > 0
/// \param[in] N      number of samples, ≥ 2
/// \param[in] method 3 (cubic) or 5 (quintic) time scaling
/// \return N 4×4 frames, the first Xstart and the last Xend (to rounding)
/// \throws mr::dimension_mismatch if Xstart or Xend is not 4×4
/// \throws mr::invalid_value if Tf ≤ 0, N < 2, method is not 3 or 5, or the output is
///         too large to allocate (messages report the values passed)
std::vector<arma::mat> ScrewTrajectory(const arma::mat& Xstart, const arma::mat& Xend,
                                       double Tf, int N, int method);

/// \brief A trajectory whose origin follows a straight line while the rotation follows a
/// constant axis (§9.2.1, the decoupled path): p(s) = s p_end + (1 − s) p_start,
/// R(s) = R_start exp(log(R_startᵀ R_end) s), sampled at N instants.
/// \param[in] Xstart 4×4, the initial end-effector configuration in SE(3)
/// \param[in] Xend   4×4, the final end-effector configuration in SE(3)
/// \param[in] Tf     total time of the motion, > 0
/// \param[in] N      number of samples, ≥ 2
/// \param[in] method 3 (cubic) or 5 (quintic) time scaling
/// \return N 4×4 frames, the first Xstart and the last Xend (to rounding)
/// \throws mr::dimension_mismatch if Xstart or Xend is not 4×4
/// \throws mr::invalid_value if Tf ≤ 0, N < 2, method is not 3 or 5, or the output is
///         too large to allocate (messages report the values passed)
std::vector<arma::mat> CartesianTrajectory(const arma::mat& Xstart, const arma::mat& Xend,
                                           double Tf, int N, int method);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/trajectory.hxx"
#endif

#endif  // MODERN_ROBOTICS_TRAJECTORY_HPP
