/// \file rigid_body.hpp
/// \brief Chapter 3 of Lynch & Park, *Modern Robotics* (2017): rigid-body motions, plus
/// the two basic helpers NearZero and Normalize.
///
/// Conventions: rotations and so(3) matrices are 3×3 `arma::mat`, homogeneous
/// transformations and se(3) matrices 4×4 `arma::mat`, twists and screw axes 6-element
/// `arma::vec` ordered `[ω; v]` (angular part first). Every function checks the shapes of
/// its arguments before reading them and throws mr::dimension_mismatch on a wrong shape.
/// Numerics follow docs/SPEC.md §3: the reference's formulas where they are right, exact
/// formulas where the reference loses accuracy (θ = π, θ near π, tiny θ, zero vectors).
#ifndef MODERN_ROBOTICS_RIGID_BODY_HPP
#define MODERN_ROBOTICS_RIGID_BODY_HPP

#include <modern_robotics/backend.hpp>

#include <armadillo>
#include <utility>

#include "modern_robotics/errors.hpp"

namespace mr {

/// \brief The library's one global tolerance: a scalar z is "near zero" when |z| < 1e-6,
/// the threshold of the reference's NearZero. Used by NearZero, AxisAng6 and the exact-π
/// branch choice of MatrixLog3.
inline constexpr double kNearZeroTol = 1e-6;

/// \brief Decides whether a scalar is small enough to be treated as zero.
/// \param[in] z a scalar
/// \return true when |z| < kNearZeroTol (1e-6); false otherwise (and for NaN)
/// \throws nothing
bool NearZero(double z) noexcept;

/// \brief Scales a vector to unit Euclidean length: v / ‖v‖.
/// \param[in] V a vector of any length
/// \return V / ‖V‖; a vector of norm exactly 0 (or an empty vector) is returned unchanged,
///         so Normalize(0) = 0 (the reference returns NaN; SPEC §3.1)
/// \throws nothing beyond std::bad_alloc
arma::vec Normalize(const arma::vec& V);

/// \brief Inverts a rotation matrix: R⁻¹ = Rᵀ (textbook §3.2.1, Proposition 3.1: RᵀR = I).
/// \param[in] R a 3×3 rotation matrix
/// \return Rᵀ (3×3)
/// \throws mr::dimension_mismatch if R is not 3×3
arma::mat RotInv(const arma::mat& R);

/// \brief The skew-symmetric matrix [ω] of a 3-vector (textbook Eq. 3.30).
/// \param[in] omg a 3-vector ω
/// \return [ω] = [[0, −ω₃, ω₂], [ω₃, 0, −ω₁], [−ω₂, ω₁, 0]] (3×3)
/// \throws mr::dimension_mismatch if omg does not have 3 entries
arma::mat VecToso3(const arma::vec& omg);

/// \brief The 3-vector of an so(3) matrix, the inverse of VecToso3 (textbook Eq. 3.30).
/// \param[in] so3mat a 3×3 skew-symmetric matrix [ω]
/// \return ω = (so3mat(2,1), so3mat(0,2), so3mat(1,0)) (3-vector)
/// \throws mr::dimension_mismatch if so3mat is not 3×3
arma::vec so3ToVec(const arma::mat& so3mat);

/// \brief Splits exponential coordinates for rotation ω̂θ into axis and angle
/// (textbook §3.2.3.2).
/// \param[in] expc3 a 3-vector ω̂θ
/// \return (ω̂, θ) with θ = ‖expc3‖ and ω̂ = expc3/θ (3-vector, scalar); the zero vector
///         gives ((0, 0, 0), 0) (SPEC §3.2)
/// \throws mr::dimension_mismatch if expc3 does not have 3 entries
std::pair<arma::vec, double> AxisAng3(const arma::vec& expc3);

/// \brief The matrix exponential of an so(3) matrix, Rodrigues' formula (textbook
/// Eq. 3.51): e^{[ω̂]θ} = I + sin θ [ω̂] + (1 − cos θ)[ω̂]².
/// Computed as I + (sin θ/θ)[ω̂θ] + ((1 − cos θ)/θ²)[ω̂θ]², the coefficients by their Taylor
/// series for small θ, so tiny rotations are not dropped (SPEC §3.3).
/// \param[in] so3mat a 3×3 matrix [ω̂θ] in so(3)
/// \return the rotation matrix e^{[ω̂θ]} (3×3)
/// \throws mr::dimension_mismatch if so3mat is not 3×3
arma::mat MatrixExp3(const arma::mat& so3mat);

/// \brief The matrix logarithm of a rotation matrix (textbook §3.2.3.3, Eqs. 3.53–3.54,
/// made robust as in SPEC §3.4).
/// θ = atan2(‖w‖, (tr R − 1)/2) with w = vee(R − Rᵀ)/2. At exactly θ = π the reference's
/// branch order picks the axis (column 3 of R + I if 1 + r₃₃ is not near zero, else
/// column 2, else column 1); for θ > π/2 the axis comes from the symmetric part of R;
/// tiny angles return (R − Rᵀ)/2 instead of 0.
/// \param[in] R a 3×3 rotation matrix
/// \return [ω̂]θ ∈ so(3) with θ ∈ [0, π] (3×3)
/// \throws mr::dimension_mismatch if R is not 3×3
arma::mat MatrixLog3(const arma::mat& R);

/// \brief Builds a homogeneous transformation from a rotation and a position
/// (textbook Eq. 3.62): T = [[R, p], [0, 1]].
/// \param[in] R a 3×3 rotation matrix
/// \param[in] p a 3-vector
/// \return T (4×4)
/// \throws mr::dimension_mismatch if R is not 3×3 or p does not have 3 entries
arma::mat RpToTrans(const arma::mat& R, const arma::vec& p);

/// \brief Splits a homogeneous transformation into rotation and position (textbook Eq. 3.62).
/// \param[in] T a 4×4 homogeneous transformation
/// \return (R, p): the top-left 3×3 block and the first three entries of the last column
/// \throws mr::dimension_mismatch if T is not 4×4
std::pair<arma::mat, arma::vec> TransToRp(const arma::mat& T);

/// \brief Inverts a homogeneous transformation using its structure (textbook Eq. 3.64):
/// T⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]].
/// \param[in] T a 4×4 homogeneous transformation
/// \return T⁻¹ (4×4)
/// \throws mr::dimension_mismatch if T is not 4×4
arma::mat TransInv(const arma::mat& T);

/// \brief The se(3) matrix [V] of a twist V = [ω; v] (textbook Eq. 3.70):
/// [V] = [[[ω], v], [0, 0]].
/// \param[in] V a 6-vector [ω; v]
/// \return [V] (4×4)
/// \throws mr::dimension_mismatch if V does not have 6 entries
arma::mat VecTose3(const arma::vec& V);

/// \brief The twist of an se(3) matrix, the inverse of VecTose3 (textbook Eq. 3.70).
/// \param[in] se3mat a 4×4 matrix [V] in se(3)
/// \return V = [ω; v] (6-vector)
/// \throws mr::dimension_mismatch if se3mat is not 4×4
arma::vec se3ToVec(const arma::mat& se3mat);

/// \brief The adjoint representation of a homogeneous transformation (textbook
/// Definition 3.20, Eq. 3.83): [Ad_T] = [[R, 0], [[p]R, R]].
/// \param[in] T a 4×4 homogeneous transformation (R, p)
/// \return [Ad_T] (6×6)
/// \throws mr::dimension_mismatch if T is not 4×4
arma::mat Adjoint(const arma::mat& T);

/// \brief The normalized screw axis of a parametric screw (textbook §3.3.2.2):
/// S = [ŝ; −ŝ × q + h ŝ] = [ŝ; q × ŝ + h ŝ].
/// \param[in] q a point on the screw axis (3-vector)
/// \param[in] s a unit vector along the screw axis (3-vector)
/// \param[in] h the pitch of the screw
/// \return S (6-vector)
/// \throws mr::dimension_mismatch if q or s does not have 3 entries
arma::vec ScrewToAxis(const arma::vec& q, const arma::vec& s, double h);

/// \brief Splits exponential coordinates Sθ of a rigid-body motion into the normalized
/// screw axis S and the distance θ (textbook §3.3.3.1).
/// θ = ‖ω‖ if ‖ω‖ is not near zero, else θ = ‖v‖; S = expc6/θ.
/// \param[in] expc6 a 6-vector Sθ = [ω; v]θ
/// \return (S, θ) (6-vector, scalar); the zero vector gives (0₆, 0) (SPEC §3.2)
/// \throws mr::dimension_mismatch if expc6 does not have 6 entries
std::pair<arma::vec, double> AxisAng6(const arma::vec& expc6);

/// \brief The matrix exponential of an se(3) matrix (textbook Proposition 3.25, Eq. 3.88):
/// e^{[S]θ} = [[e^{[ω]θ}, (Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v], [0, 1]].
/// Computed with the series-exact coefficients for small θ (SPEC §3.3); a pure
/// translation (ω = 0) gives [[I, v], [0, 1]].
/// \param[in] se3mat a 4×4 matrix [Sθ] in se(3)
/// \return the homogeneous transformation e^{[Sθ]} (4×4)
/// \throws mr::dimension_mismatch if se3mat is not 4×4
arma::mat MatrixExp6(const arma::mat& se3mat);

/// \brief The matrix logarithm of a homogeneous transformation (textbook §3.3.3.2,
/// Eqs. 3.91–3.92): [ω̂θ] = MatrixLog3(R), vθ = G⁻¹(θ) p with
/// G⁻¹θ = I − [ω̂θ]/2 + (1/θ² − cot(θ/2)/(2θ)) [ω̂θ]² (SPEC §3.5). Never NaN for a finite
/// rigid transform, including the identity and θ = π.
/// \param[in] T a 4×4 homogeneous transformation
/// \return [Sθ] ∈ se(3) (4×4, bottom row zero)
/// \throws mr::dimension_mismatch if T is not 4×4
arma::mat MatrixLog6(const arma::mat& T);

/// \brief The rotation nearest to a 3×3 matrix in the Frobenius norm (textbook
/// Appendix / linear-algebra review, SVD mat = U Σ Vᵀ): R = U Vᵀ, or U diag(1, 1, −1) Vᵀ
/// when det(U Vᵀ) < 0 (the nearest rotation; the reference negates column 3 of U Vᵀ
/// instead — a recorded reference defect, SPEC §3.6).
/// \param[in] mat a 3×3 matrix, meant to be close to SO(3)
/// \return the projection onto SO(3) (3×3)
/// \throws mr::dimension_mismatch if mat is not 3×3
arma::mat ProjectToSO3(const arma::mat& mat);

/// \brief Projects a 4×4 matrix onto SE(3): RpToTrans(ProjectToSO3(top-left 3×3), top three
/// entries of the last column).
/// \param[in] mat a 4×4 matrix, meant to be close to SE(3)
/// \return a homogeneous transformation (4×4)
/// \throws mr::dimension_mismatch if mat is not 4×4
arma::mat ProjectToSE3(const arma::mat& mat);

/// \brief The distance of a 3×3 matrix from SO(3): ‖matᵀ mat − I‖_F (FROBENIUS norm, as the
/// reference) if det(mat) > 0, else 1e9.
/// \param[in] mat a 3×3 matrix
/// \return the distance (scalar ≥ 0)
/// \throws mr::dimension_mismatch if mat is not 3×3
double DistanceToSO3(const arma::mat& mat);

/// \brief The distance of a 4×4 matrix from SE(3): with R the top-left 3×3 block,
/// ‖[[RᵀR, 0], [mat's own bottom row]] − I‖_F (Frobenius norm, as the reference) if
/// det(R) > 0, else 1e9.
/// \param[in] mat a 4×4 matrix
/// \return the distance (scalar ≥ 0)
/// \throws mr::dimension_mismatch if mat is not 4×4
double DistanceToSE3(const arma::mat& mat);

/// \brief Whether a 3×3 matrix is on (or very close to) SO(3): DistanceToSO3(mat) < 1e-3.
/// \param[in] mat a 3×3 matrix
/// \return true if |DistanceToSO3(mat)| < 1e-3
/// \throws mr::dimension_mismatch if mat is not 3×3
bool TestIfSO3(const arma::mat& mat);

/// \brief Whether a 4×4 matrix is on (or very close to) SE(3): DistanceToSE3(mat) < 1e-3.
/// \param[in] mat a 4×4 matrix
/// \return true if |DistanceToSE3(mat)| < 1e-3
/// \throws mr::dimension_mismatch if mat is not 4×4
bool TestIfSE3(const arma::mat& mat);

/// \brief The 6×6 matrix [ad_V] of a twist V = [ω; v], giving the Lie bracket
/// [V₁, V₂] = [ad_{V₁}] V₂ (textbook §8.2.2, Eq. 8.38):
/// [ad_V] = [[[ω], 0], [[v], [ω]]]. (The reference lists it in Chapter 8; it is declared
/// here with the other Lie-algebra operators, and used by the dynamics.)
/// \param[in] V a 6-vector [ω; v]
/// \return [ad_V] (6×6)
/// \throws mr::dimension_mismatch if V does not have 6 entries
arma::mat ad(const arma::vec& V);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/rigid_body.hxx"
#endif

#endif  // MODERN_ROBOTICS_RIGID_BODY_HPP
