/// \file control.hpp
/// \brief Chapter 11 of Modern Robotics: robot control (computed-torque control).
///
/// Conventions as in dynamics.hpp (Slist 6×n, Mlist n+1 4×4 frames, Glist n 6×6
/// inertias, g a 3-vector); trajectories are N×n matrices with one time step per row.
/// Gains are scalars, the same for every joint, as in the reference.
#ifndef MODERN_ROBOTICS_CONTROL_HPP
#define MODERN_ROBOTICS_CONTROL_HPP

#include <modern_robotics/backend.hpp>

#include <armadillo>
#include <utility>
#include <vector>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief The computed-torque (feedback-linearizing PID) controller of §11.4.1 (Eq. 11.35):
/// τ = M(θ)(θ̈_d + K_p θ_e + K_i ∫θ_e + K_d θ̇_e) + h(θ, θ̇), with θ_e = θ_d − θ,
/// ∫θ_e = eint + θ_e (as the reference) and θ̇_e = θ̇_d − θ̇.
/// Computed as one inverse-dynamics pass, InverseDynamics(θ, θ̇, θ̈_d + K_p θ_e + …, g, 0),
/// which equals the reference's MassMatrix product plus InverseDynamics (the RNEA is
/// affine in θ̈).
/// \param[in] thetalist    n-vector of joint variables θ
/// \param[in] dthetalist   n-vector of joint rates θ̇
/// \param[in] eint         n-vector, the time integral of the joint errors so far
/// \param[in] g            3-vector, the gravity vector of the model
/// \param[in] Mlist        n+1 matrices, each 4×4 (the model's link frames)
/// \param[in] Glist        n matrices, each 6×6 (the model's inertias)
/// \param[in] Slist        6×n screw axes in the space frame
/// \param[in] thetalistd   n-vector of reference joint variables θ_d
/// \param[in] dthetalistd  n-vector of reference joint rates θ̇_d
/// \param[in] ddthetalistd n-vector of reference joint accelerations θ̈_d
/// \param[in] Kp           proportional gain
/// \param[in] Ki           integral gain
/// \param[in] Kd           derivative gain
/// \return the n-vector of joint forces/torques τ
/// \throws mr::dimension_mismatch on any shape mismatch
arma::vec ComputedTorque(const arma::vec& thetalist, const arma::vec& dthetalist,
                         const arma::vec& eint, const arma::vec& g,
                         const std::vector<arma::mat>& Mlist,
                         const std::vector<arma::mat>& Glist, const arma::mat& Slist,
                         const arma::vec& thetalistd, const arma::vec& dthetalistd,
                         const arma::vec& ddthetalistd, double Kp, double Ki, double Kd);

/// \brief Simulates computed-torque control (§11.4.1) of the actual robot (g, Mlist,
/// Glist) with a possibly wrong model (gtilde, Mtildelist, Gtildelist) along a reference
/// trajectory (§11.4.1). At row k: τ_k = ComputedTorque(θ, θ̇, eint, gtilde, model, row k of
/// the references); then intRes Euler steps of dt/intRes with θ̈ = ForwardDynamics of the
/// actual robot under τ_k and row k of Ftipmat; θ is recorded, and
/// eint ← eint + dt (θ_d,k − θ). eint starts at zero.
/// \param[in] thetalist   n-vector, initial joint variables
/// \param[in] dthetalist  n-vector, initial joint rates
/// \param[in] g           3-vector, the actual gravity
/// \param[in] Ftipmat     N×6 tip wrenches, one per row
/// \param[in] Mlist       n+1 matrices, each 4×4: the actual link frames
/// \param[in] Glist       n matrices, each 6×6: the actual inertias
/// \param[in] Slist       6×n screw axes in the space frame
/// \param[in] thetamatd   N×n reference joint variables, N ≥ 1
/// \param[in] dthetamatd  N×n reference joint rates
/// \param[in] ddthetamatd N×n reference joint accelerations
/// \param[in] gtilde      3-vector, the model's gravity
/// \param[in] Mtildelist  n+1 matrices, each 4×4: the model's link frames
/// \param[in] Gtildelist  n matrices, each 6×6: the model's inertias
/// \param[in] Kp          proportional gain
/// \param[in] Ki          integral gain
/// \param[in] Kd          derivative gain
/// \param[in] dt          time between rows of the reference, > 0
/// \param[in] intRes      Euler steps per row, 1 ≤ intRes ≤ 1 000 000
/// \return (taumat, thetamat): the commanded torques and the actual joint variables, both
///         N×n (row k of thetamat is the state after applying τ_k)
/// \throws mr::dimension_mismatch on any shape mismatch
/// \throws mr::invalid_value if N < 1, dt is not > 0, intRes is outside [1, 1 000 000] or
///         the N×n outputs are too large to allocate
/// \throws mr::singular_error if the actual robot's mass matrix is singular
std::pair<arma::mat, arma::mat> SimulateControl(
    const arma::vec& thetalist, const arma::vec& dthetalist, const arma::vec& g,
    const arma::mat& Ftipmat, const std::vector<arma::mat>& Mlist,
    const std::vector<arma::mat>& Glist, const arma::mat& Slist, const arma::mat& thetamatd,
    const arma::mat& dthetamatd, const arma::mat& ddthetamatd, const arma::vec& gtilde,
    const std::vector<arma::mat>& Mtildelist, const std::vector<arma::mat>& Gtildelist,
    double Kp, double Ki, double Kd, double dt, int intRes);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/control.hxx"
#endif

#endif  // MODERN_ROBOTICS_CONTROL_HPP
