/// \file model.hpp
/// \brief mr::Model, a robot prepared once for repeated kinematics and dynamics (the C++
/// twin of the Rust crate's modern_robotics::model::Model). Both backends implement this
/// one declaration: the C++ library from a chain description built once, the Rust
/// backend (modern_robotics::rust) over an `mr_model` handle of the C ABI.
#ifndef MODERN_ROBOTICS_MODEL_HPP
#define MODERN_ROBOTICS_MODEL_HPP

#include <armadillo>
#include <cstddef>
#include <memory>
#include <vector>

#include <modern_robotics/backend.hpp>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief An open chain prepared once for many kinematics and dynamics calls.
///
/// Built from the reference's description of the robot — the home end-effector frame `M`
/// (4×4), the space-frame screw axes `Slist` (6×n), the n+1 link frames `Mlist`
/// (M_{i−1,i}, at the centres of mass, the last one the end-effector) and the n spatial
/// inertias `Glist` (6×6) — it precomputes, per joint, a frame Xᵢ on the joint's axis (its
/// z axis the axis) so that e^{[Sᵢ]θ} = Xᵢ Z(wᵢθ) Xᵢ⁻¹ with Z a rotation about (or a
/// translation along) z, and the constants Cᵢ = Xᵢ⁻¹Xᵢ₊₁ (Cₙ = Xₙ⁻¹M): FK and the space
/// Jacobian then cost one sincos, two rotated columns and one constant product per joint
/// (e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ}M = X₁Z₁C₁ ⋯ ZₙCₙ, Eq. 4.14); for the dynamics the link-frame axes
/// A_i = [Ad_{M_{0,i}⁻¹}] S_i, M_{i,i−1} = M_{i−1,i}⁻¹ and the inertias (in ten-number
/// rigid-body form where they have it).
///
/// The methods compute what FKinSpace, JacobianSpace, InverseDynamics, MassMatrix,
/// ForwardDynamics and the three dynamics derivatives compute (same formulas, equal to
/// rounding) and write into the caller's output. They allocate nothing when the output
/// already has its size (6×n, n×n, n, 2n×2n, 2n×n) and the calling thread's scratch has
/// grown to the model; otherwise it is resized once. Joint vectors must have n entries. Every spatial inertia
/// is used through its symmetric part ½(G + Gᵀ).
///
/// Threads: every method is const and keeps its scratch per calling thread, so one Model
/// may be shared (by const reference) by any number of threads without a lock; distinct
/// output objects per thread, as for any function.
///
/// \throws mr::dimension_mismatch (constructor) if Slist is not 6×n, M is not 4×4, Mlist
///         does not hold n+1 4×4 frames or Glist n 6×6 matrices; (methods) if a joint vector
///         does not have n entries, g does not have 3 or Ftip 6.
class Model {
 public:
  /// \brief Prepares the robot.
  /// \param[in] M home end-effector frame, 4×4
  /// \param[in] Slist space-frame screw axes, 6×n
  /// \param[in] Mlist n+1 link frames M_{i−1,i}, each 4×4
  /// \param[in] Glist n spatial inertias, each 6×6
  Model(const arma::mat& M, const arma::mat& Slist, const std::vector<arma::mat>& Mlist,
        const std::vector<arma::mat>& Glist);
  /// \brief Releases the model.
  ~Model();
  /// \brief A Model for the same robot.
  Model(const Model& other);
  /// \brief This Model now describes `other`'s robot.
  Model& operator=(const Model& other);
  /// \brief Takes over `other`'s state (`other` may then only be destroyed or assigned).
  Model(Model&&) noexcept;
  /// \brief Move-assignment (`other` may then only be destroyed or assigned).
  Model& operator=(Model&&) noexcept;

  /// Number of joints n.
  std::size_t dof() const;

  /// Forward kinematics in the space frame (FKinSpace, Eq. 4.14):
  /// T(θ) = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M, into T (4×4).
  void FKinSpace(const arma::vec& thetalist, arma::mat& T) const;

  /// The space Jacobian (JacobianSpace, Eq. 5.11) into Js (6×n).
  void JacobianSpace(const arma::vec& thetalist, arma::mat& Js) const;

  /// Inverse dynamics (InverseDynamics, the RNEA of Eqs. 8.50–8.56) into taulist (n):
  /// τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip.
  void InverseDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                       const arma::vec& ddthetalist, const arma::vec& g, const arma::vec& Ftip,
                       arma::vec& taulist) const;

  /// The joint-space mass matrix (MassMatrix, Eq. 8.1) into Mmat (n×n), by the
  /// composite-rigid-body algorithm.
  void MassMatrix(const arma::vec& thetalist, arma::mat& Mmat) const;

  /// Forward dynamics (ForwardDynamics, Eq. 8.1 solved for θ̈) into ddthetalist (n), by the
  /// articulated-body algorithm.
  /// \throws mr::singular_error if the mass matrix is not positive definite to working
  ///         precision (an articulated inertia Dᵢ = Aᵢᵀ Iᴬᵢ Aᵢ ≤ 64ε·max|Iᴬᵢ|·‖Aᵢ‖₁², as
  ///         the free ForwardDynamics); non-finite inputs propagate instead.
  void ForwardDynamics(const arma::vec& thetalist, const arma::vec& dthetalist,
                       const arma::vec& taulist, const arma::vec& g, const arma::vec& Ftip,
                       arma::vec& ddthetalist) const;

  /// \brief The partial derivatives of the inverse dynamics (InverseDynamicsDerivatives: the
  /// RNEA of Eqs. 8.50–8.51 and their recursions differentiated, O(n²); docs/SPEC.md §10
  /// (the derivatives)) into dtau_dtheta and dtau_ddtheta (each n×n, entry (i, k) = ∂τ_i/∂θ_k,
  /// respectively ∂τ_i/∂θ̇_k).
  /// \param[in] thetalist n-vector θ
  /// \param[in] dthetalist n-vector θ̇
  /// \param[in] ddthetalist n-vector θ̈
  /// \param[in] g 3-vector, gravitational acceleration
  /// \param[in] Ftip 6-vector, tip wrench in frame {n+1}
  /// \param[out] dtau_dtheta ∂τ/∂θ, n×n (resized only if it has another shape)
  /// \param[out] dtau_ddtheta ∂τ/∂θ̇, n×n (resized only if it has another shape)
  /// \throws mr::dimension_mismatch if a joint vector does not have n entries, g 3 or Ftip 6
  void InverseDynamicsDerivatives(const arma::vec& thetalist, const arma::vec& dthetalist,
                                  const arma::vec& ddthetalist, const arma::vec& g,
                                  const arma::vec& Ftip, arma::mat& dtau_dtheta,
                                  arma::mat& dtau_ddtheta) const;

  /// \brief The partial derivatives of the forward dynamics (ForwardDynamicsDerivatives:
  /// θ̈ by the articulated-body algorithm, then ∂θ̈/∂θ = −M⁻¹∂τ/∂θ, ∂θ̈/∂θ̇ = −M⁻¹∂τ/∂θ̇ from
  /// the RNEA of Eqs. 8.50–8.51 differentiated, ∂θ̈/∂τ = M⁻¹; docs/SPEC.md §10 (the
  /// derivatives)), each n×n.
  /// \param[in] thetalist n-vector θ
  /// \param[in] dthetalist n-vector θ̇
  /// \param[in] taulist n-vector τ
  /// \param[in] g 3-vector, gravitational acceleration
  /// \param[in] Ftip 6-vector, tip wrench in frame {n+1}
  /// \param[out] dddtheta_dtheta ∂θ̈/∂θ, n×n (resized only if it has another shape)
  /// \param[out] dddtheta_ddtheta ∂θ̈/∂θ̇, n×n (resized only if it has another shape)
  /// \param[out] dddtheta_dtau ∂θ̈/∂τ = M(θ)⁻¹, n×n, exactly symmetric (resized only if it
  ///             has another shape)
  /// \throws mr::dimension_mismatch if a joint vector does not have n entries, g 3 or Ftip 6
  /// \throws mr::singular_error if the mass matrix is not positive definite to working
  ///         precision (ForwardDynamics's test and message, docs/SPEC.md §6 rule 1)
  void ForwardDynamicsDerivatives(const arma::vec& thetalist, const arma::vec& dthetalist,
                                  const arma::vec& taulist, const arma::vec& g,
                                  const arma::vec& Ftip, arma::mat& dddtheta_dtheta,
                                  arma::mat& dddtheta_ddtheta, arma::mat& dddtheta_dtau) const;

  /// \brief The derivatives of one Euler step of the forward dynamics (EulerStepDerivatives;
  /// docs/SPEC.md §10 (the derivatives)): with x = (θ, θ̇) and x⁺ = (θ + Δt θ̇,
  /// θ̇ + Δt θ̈(θ, θ̇, τ)), A = ∂x⁺/∂x = [[I, Δt I], [Δt ∂θ̈/∂θ, I + Δt ∂θ̈/∂θ̇]] and
  /// B = ∂x⁺/∂τ = [[0], [Δt M⁻¹]], from the RNEA of Eqs. 8.50–8.51 differentiated.
  /// \param[in] thetalist n-vector θ
  /// \param[in] dthetalist n-vector θ̇
  /// \param[in] taulist n-vector τ
  /// \param[in] g 3-vector, gravitational acceleration
  /// \param[in] Ftip 6-vector, tip wrench in frame {n+1}
  /// \param[in] dt the time step Δt, > 0
  /// \param[out] A 2n×2n (resized only if it has another shape)
  /// \param[out] B 2n×n (resized only if it has another shape)
  /// \throws mr::dimension_mismatch if a joint vector does not have n entries, g 3 or Ftip 6
  /// \throws mr::invalid_value if dt is not > 0 (NaN included), after the shapes
  /// \throws mr::singular_error if the mass matrix is not positive definite to working
  ///         precision (ForwardDynamics's test and message)
  void EulerStepDerivatives(const arma::vec& thetalist, const arma::vec& dthetalist,
                            const arma::vec& taulist, const arma::vec& g, const arma::vec& Ftip,
                            double dt, arma::mat& A, arma::mat& B) const;

 private:
  struct Impl;  ///< the backend's state: a prepared chain, or a C ABI handle
  std::unique_ptr<Impl> impl_;
};

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/model.hxx"
#endif

#endif  // MODERN_ROBOTICS_MODEL_HPP
