//! Chapter 8: dynamics of open chains.
//!
//! Every function here uses the reference's formulation (`core.py` of `modern_robotics`
//! 1.1.1, and §8.3 of the textbook):
//!
//! * `Slist` (6×n) holds the joint screw axes `Sᵢ` in the space frame at the home position;
//! * `Mlist` holds the n+1 relative link frames `M_{i-1,i}` (link frames at the centres of
//!   mass; the last one is the end-effector frame relative to link n);
//! * `Glist` holds the n spatial inertias `𝒢ᵢ` (6×6, rotational block first), each in its
//!   link frame;
//! * the screw axis of joint i in link frame {i} is `Aᵢ = [Ad_{M_{0,i}⁻¹}] Sᵢ`, with
//!   `M_{0,i} = M_{0,1} ⋯ M_{i-1,i}`;
//! * `g` is the gravity vector in the space frame and `Ftip` the wrench the end-effector
//!   applies to the environment, expressed in frame {n+1}.
//!
//! The algorithms:
//!
//! * [`inverse_dynamics`]: the recursive Newton–Euler algorithm (RNEA, Eqs. 8.50–8.56),
//!   O(n);
//! * [`mass_matrix`]: the composite-rigid-body algorithm, O(n²) (the reference makes n RNEA
//!   passes);
//! * [`forward_dynamics`]: the articulated-body algorithm (ABA), O(n); it returns the same
//!   θ̈ as the reference's `M(θ)⁻¹(τ − c − g − JᵀFtip)` (Eq. 8.1 solved for θ̈) without
//!   forming or inverting `M(θ)`.
//!
//! All the per-joint work is done with fixed-size nalgebra types (`Matrix3`, `Matrix6`,
//! `Vector6`) on rigid transforms kept as `(R, p)` (never a 4×4 product or inversion), in a
//! workspace on the stack for chains of up to eight joints (allocated once per call beyond,
//! once per trajectory for the trajectory functions). The mass matrix propagates composite
//! inertias as the ten numbers of a rigid body (`m`, `m r_c`, `Ī`) whenever `Glist` has
//! that structure exactly, and as symmetric 6×6 matrices by 3×3 blocks otherwise.
//!
//! Every algorithm uses the symmetric part `½(𝒢ᵢ + 𝒢ᵢᵀ)` of each `Glist` entry
//! (`docs/SPEC.md` §6 rule 2): for a symmetric `𝒢ᵢ` that is the reference's answer exactly;
//! for a non-symmetric one the mass matrix is still symmetric and [`forward_dynamics`]
//! inverts [`inverse_dynamics`]. The algorithms themselves live in the crate's one chain
//! kernel, shared with [`crate::model::Model`].

use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};

use crate::chain::{alloc_vectors, with_chain, Chain, Work};
use crate::checks::{
    alloc_matrix, check_dt, check_lists, check_mat, check_screw_list, check_vec, SLIST_COLUMNS,
};
use crate::{Error, Result};

/// Inverse dynamics of an open chain in the space frame (`InverseDynamics`): the joint
/// forces/torques
/// `τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip` (Eq. 8.1 with the tip wrench),
/// by the recursive Newton–Euler algorithm (Eqs. 8.50–8.56) in O(n).
///
/// Forward iterations, i = 1..n, with `V₀ = 0`, `V̇₀ = (0, −g)`:
/// `T_{i,i−1} = e^{−[Aᵢ]θᵢ} M_{i,i−1}`, `Vᵢ = [Ad_{T_{i,i−1}}]V_{i−1} + Aᵢθ̇ᵢ`,
/// `V̇ᵢ = [Ad_{T_{i,i−1}}]V̇_{i−1} + [ad_{Vᵢ}]Aᵢθ̇ᵢ + Aᵢθ̈ᵢ`.
/// Backward iterations, i = n..1, with `F_{n+1} = F_tip`, `T_{n+1,n} = M_{n,n+1}⁻¹`:
/// `Fᵢ = [Ad_{T_{i+1,i}}]ᵀF_{i+1} + 𝒢ᵢV̇ᵢ − [ad_{Vᵢ}]ᵀ𝒢ᵢVᵢ`, `τᵢ = Fᵢᵀ Aᵢ`.
///
/// Arguments: `thetalist`, `dthetalist`, `ddthetalist` (n each), gravity `g` (space frame),
/// `ftip` (wrench applied by the end-effector, in frame {n+1}), `mlist` (n+1 frames
/// `M_{i−1,i}`), `glist` (n spatial inertias), `slist` (6×n space-frame screw axes).
///
/// # Errors
/// [`Error::DimensionMismatch`] when `slist` is not 6×n, a joint vector does not have n
/// entries, `mlist` does not have n+1 frames or `glist` does not have n matrices.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::inverse_dynamics;
/// use nalgebra::{DVector, Vector3, Vector6};
///
/// // mlist, glist, slist: the reference's three-link arm (its docstrings' M01…M34,
/// // G1…G3 and Slist).
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let tau = inverse_dynamics(
///     &DVector::from_vec(vec![0.1, 0.1, 0.1]),
///     &DVector::from_vec(vec![0.1, 0.2, 0.3]),
///     &DVector::from_vec(vec![2.0, 1.5, 1.0]),
///     &Vector3::new(0.0, 0.0, -9.8),
///     &Vector6::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0),
///     &mlist,
///     &glist,
///     &slist,
/// )
/// .unwrap();
/// let expected = DVector::from_vec(vec![74.69616155, -33.06766016, -3.23057314]);
/// assert_relative_eq!(tau, expected, epsilon = 1e-8);
/// ```
#[doc(alias = "InverseDynamics")]
#[allow(clippy::too_many_arguments)]
pub fn inverse_dynamics(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    ddthetalist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<DVector<f64>> {
    const F: &str = "InverseDynamics";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "ddthetalist", ddthetalist, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    let mut tau = DVector::zeros(n);
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.rnea(
            work,
            thetalist.as_slice(),
            Some(dthetalist.as_slice()),
            Some(ddthetalist.as_slice()),
            g,
            Some(ftip),
            tau.as_mut_slice(),
        )
    });
    Ok(tau)
}

/// The joint-space mass matrix `M(θ)` (`MassMatrix`, Eq. 8.1), n×n and symmetric, by the
/// composite-rigid-body algorithm in O(n²).
///
/// Column i of `M(θ)` is the RNEA's τ for `θ̈ = eᵢ` with zero velocity, gravity and tip
/// wrench (the reference computes it that way, with n RNEA passes). Here the composite
/// inertias `Iᶜᵢ = 𝒢ᵢ + [Ad_{T_{i+1,i}}]ᵀ Iᶜ_{i+1} [Ad_{T_{i+1,i}}]` are accumulated from the
/// tip inward, and `M_{ji} = Aⱼᵀ [Ad_{T_{i,j}}]ᵀ Iᶜᵢ Aᵢ` for j ≤ i.
///
/// # Errors
/// * [`Error::DimensionMismatch`] when `slist` is not 6×n, `thetalist` does not have n
///   entries, `mlist` does not have n+1 frames or `glist` does not have n matrices.
/// * [`Error::InvalidArgument`] when the n×n result cannot be allocated.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::mass_matrix;
/// use nalgebra::{DMatrix, DVector};
///
/// // mlist, glist, slist: the reference's three-link arm (its docstrings' M01…M34,
/// // G1…G3 and Slist).
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let m = mass_matrix(&DVector::from_vec(vec![0.1, 0.1, 0.1]), &mlist, &glist, &slist)
///     .unwrap();
/// let expected = DMatrix::from_row_slice(3, 3, &[
///     2.25433380e+01, -3.07146754e-01, -7.18426391e-03,
///     -3.07146754e-01, 1.96850717e+00, 4.32157368e-01,
///     -7.18426391e-03, 4.32157368e-01, 1.91630858e-01,
/// ]);
/// assert_relative_eq!(m, expected, max_relative = 1e-8);
/// ```
#[doc(alias = "MassMatrix")]
pub fn mass_matrix(
    thetalist: &DVector<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<DMatrix<f64>> {
    const F: &str = "MassMatrix";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    // n×n from a 6×n input: allocated fallibly, so an absurd n is an error, not an abort.
    let mut m = alloc_matrix(F, "the mass matrix", n, n)?;
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.crba(work, thetalist.as_slice(), m.as_mut_slice())
    });
    Ok(m)
}

/// The Coriolis and centripetal forces `c(θ, θ̇)` (`VelQuadraticForces`, Eq. 8.1): the
/// RNEA (Eqs. 8.50–8.56) with `θ̈ = 0`, `g = 0` and `F_tip = 0`.
///
/// # Errors
/// [`Error::DimensionMismatch`] when `slist` is not 6×n, `thetalist`/`dthetalist` do not
/// have n entries, `mlist` does not have n+1 frames or `glist` does not have n matrices.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::vel_quadratic_forces;
/// use nalgebra::DVector;
///
/// // mlist, glist, slist: the reference's three-link arm (its docstrings' M01…M34,
/// // G1…G3 and Slist).
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let c = vel_quadratic_forces(
///     &DVector::from_vec(vec![0.1, 0.1, 0.1]),
///     &DVector::from_vec(vec![0.1, 0.2, 0.3]),
///     &mlist,
///     &glist,
///     &slist,
/// )
/// .unwrap();
/// let expected = DVector::from_vec(vec![0.26453118, -0.05505157, -0.00689132]);
/// assert_relative_eq!(c, expected, epsilon = 1e-8);
/// ```
#[doc(alias = "VelQuadraticForces")]
pub fn vel_quadratic_forces(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<DVector<f64>> {
    const F: &str = "VelQuadraticForces";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    let mut c = DVector::zeros(n);
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.rnea(
            work,
            thetalist.as_slice(),
            Some(dthetalist.as_slice()),
            None,
            &Vector3::zeros(),
            None,
            c.as_mut_slice(),
        )
    });
    Ok(c)
}

/// The gravity forces `g(θ)` (`GravityForces`, Eq. 8.1): the RNEA (Eqs. 8.50–8.56) with
/// `θ̇ = 0`, `θ̈ = 0` and `F_tip = 0`.
///
/// # Errors
/// [`Error::DimensionMismatch`] when `slist` is not 6×n, `thetalist` does not have n
/// entries, `mlist` does not have n+1 frames or `glist` does not have n matrices.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::gravity_forces;
/// use nalgebra::{DVector, Vector3};
///
/// // mlist, glist, slist: the reference's three-link arm (its docstrings' M01…M34,
/// // G1…G3 and Slist).
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let grav = gravity_forces(
///     &DVector::from_vec(vec![0.1, 0.1, 0.1]),
///     &Vector3::new(0.0, 0.0, -9.8),
///     &mlist,
///     &glist,
///     &slist,
/// )
/// .unwrap();
/// let expected = DVector::from_vec(vec![28.40331262, -37.64094817, -5.4415892]);
/// assert_relative_eq!(grav, expected, epsilon = 1e-8);
/// ```
#[doc(alias = "GravityForces")]
pub fn gravity_forces(
    thetalist: &DVector<f64>,
    g: &Vector3<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<DVector<f64>> {
    const F: &str = "GravityForces";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    let mut grav = DVector::zeros(n);
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.rnea(
            work,
            thetalist.as_slice(),
            None,
            None,
            g,
            None,
            grav.as_mut_slice(),
        )
    });
    Ok(grav)
}

/// The joint forces that produce the end-effector wrench `F_tip` alone, `Jᵀ(θ)F_tip`
/// (`EndEffectorForces`, Eq. 8.1): the RNEA (Eqs. 8.50–8.56) with `θ̇ = 0`, `θ̈ = 0` and
/// `g = 0`. `ftip` is expressed in the end-effector frame {n+1}.
///
/// # Errors
/// [`Error::DimensionMismatch`] when `slist` is not 6×n, `thetalist` does not have n
/// entries, `mlist` does not have n+1 frames or `glist` does not have n matrices.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::end_effector_forces;
/// use nalgebra::{DVector, Vector6};
///
/// // mlist, glist, slist: the reference's three-link arm (its docstrings' M01…M34,
/// // G1…G3 and Slist).
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let jtf = end_effector_forces(
///     &DVector::from_vec(vec![0.1, 0.1, 0.1]),
///     &Vector6::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0),
///     &mlist,
///     &glist,
///     &slist,
/// )
/// .unwrap();
/// let expected = DVector::from_vec(vec![1.40954608, 1.85771497, 1.392409]);
/// assert_relative_eq!(jtf, expected, epsilon = 1e-8);
/// ```
#[doc(alias = "EndEffectorForces")]
pub fn end_effector_forces(
    thetalist: &DVector<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<DVector<f64>> {
    const F: &str = "EndEffectorForces";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    let mut tau = DVector::zeros(n);
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.rnea(
            work,
            thetalist.as_slice(),
            None,
            None,
            &Vector3::zeros(),
            Some(ftip),
            tau.as_mut_slice(),
        )
    });
    Ok(tau)
}

/// Forward dynamics of an open chain in the space frame (`ForwardDynamics`): the joint
/// accelerations `θ̈ = M(θ)⁻¹(τ − c(θ, θ̇) − g(θ) − Jᵀ(θ)F_tip)` (Eq. 8.1 solved for θ̈), by
/// the articulated-body algorithm in O(n), without forming `M(θ)`.
///
/// The ABA runs on the RNEA's quantities (Eqs. 8.50–8.56): an outward pass for `Vᵢ` and
/// the velocity-product accelerations `cᵢ = [ad_{Vᵢ}]Aᵢθ̇ᵢ`; an inward pass for the
/// articulated inertias `Iᴬᵢ` and bias wrenches `pᴬᵢ` (starting from `𝒢ₙ` and
/// `−[ad_{Vₙ}]ᵀ𝒢ₙVₙ + [Ad_{T_{n+1,n}}]ᵀF_tip`), with `Uᵢ = IᴬᵢAᵢ`, `Dᵢ = AᵢᵀUᵢ`,
/// `uᵢ = τᵢ − Aᵢᵀpᴬᵢ`, `Iᵃ = Iᴬᵢ − UᵢUᵢᵀ/Dᵢ`, `pᵃ = pᴬᵢ + Iᵃcᵢ + Uᵢuᵢ/Dᵢ`,
/// `Iᴬ_{i−1} = 𝒢_{i−1} + [Ad]ᵀIᵃ[Ad]`, `pᴬ_{i−1} = −[ad_{V_{i−1}}]ᵀ𝒢_{i−1}V_{i−1} + [Ad]ᵀpᵃ`;
/// and an outward pass from `V̇₀ = (0, −g)`:
/// `V̇′ = [Ad_{T_{i,i−1}}]V̇_{i−1} + cᵢ`, `θ̈ᵢ = (uᵢ − UᵢᵀV̇′)/Dᵢ`, `V̇ᵢ = V̇′ + Aᵢθ̈ᵢ`.
/// The pivots `Dᵢ` are those of a factorisation of `M(θ)`, so `M(θ)` is positive definite
/// exactly when every `Dᵢ > 0`.
///
/// # Errors
/// * [`Error::DimensionMismatch`] when `slist` is not 6×n, a joint vector does not have n
///   entries, `mlist` does not have n+1 frames or `glist` does not have n matrices.
/// * [`Error::Singular`] when the mass matrix is not positive definite: some articulated
///   inertia `Dᵢ = AᵢᵀIᴬᵢAᵢ` is ≤ 0, or so small that it is zero up to the rounding of the
///   inertias (`Dᵢ ≤ 64ε · max|Iᴬᵢ| · ‖Aᵢ‖₁²`); e.g. a `glist` of zeros. Non-finite inputs
///   are not an error: they propagate into the result.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::forward_dynamics;
/// use nalgebra::{DVector, Vector3, Vector6};
///
/// // mlist, glist, slist: the reference's three-link arm (its docstrings' M01…M34,
/// // G1…G3 and Slist).
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let ddtheta = forward_dynamics(
///     &DVector::from_vec(vec![0.1, 0.1, 0.1]),
///     &DVector::from_vec(vec![0.1, 0.2, 0.3]),
///     &DVector::from_vec(vec![0.5, 0.6, 0.7]),
///     &Vector3::new(0.0, 0.0, -9.8),
///     &Vector6::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0),
///     &mlist,
///     &glist,
///     &slist,
/// )
/// .unwrap();
/// let expected = DVector::from_vec(vec![-0.97392907, 25.58466784, -32.91499212]);
/// assert_relative_eq!(ddtheta, expected, epsilon = 1e-7);
/// ```
#[doc(alias = "ForwardDynamics")]
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    taulist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<DVector<f64>> {
    const F: &str = "ForwardDynamics";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "taulist", taulist, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    let mut ddtheta = DVector::zeros(n);
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.aba(
            F,
            work,
            thetalist.as_slice(),
            dthetalist.as_slice(),
            taulist.as_slice(),
            g,
            ftip,
            ddtheta.as_mut_slice(),
        )
    })?;
    Ok(ddtheta)
}

/// One first-order Euler step (`EulerStep`): returns
/// `(θ + Δt·θ̇, θ̇ + Δt·θ̈)`.
///
/// # Errors
/// * [`Error::DimensionMismatch`] when `dthetalist` or `ddthetalist` does not have as many
///   entries as `thetalist`.
/// * [`Error::InvalidArgument`] when `dt` is not > 0 (NaN included).
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::euler_step;
/// use nalgebra::DVector;
///
/// let (theta, dtheta) = euler_step(
///     &DVector::from_vec(vec![0.1, 0.1, 0.1]),
///     &DVector::from_vec(vec![0.1, 0.2, 0.3]),
///     &DVector::from_vec(vec![2.0, 1.5, 1.0]),
///     0.1,
/// )
/// .unwrap();
/// assert_relative_eq!(theta, DVector::from_vec(vec![0.11, 0.12, 0.13]), epsilon = 1e-12);
/// assert_relative_eq!(dtheta, DVector::from_vec(vec![0.3, 0.35, 0.4]), epsilon = 1e-12);
/// ```
#[doc(alias = "EulerStep")]
pub fn euler_step(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    ddthetalist: &DVector<f64>,
    dt: f64,
) -> Result<(DVector<f64>, DVector<f64>)> {
    const F: &str = "EulerStep";
    let n = thetalist.len();
    check_vec(F, "dthetalist", dthetalist, n, ("thetalist", "entries"))?;
    check_vec(F, "ddthetalist", ddthetalist, n, ("thetalist", "entries"))?;
    check_dt(F, dt)?;
    Ok((thetalist + dthetalist * dt, dthetalist + ddthetalist * dt))
}

/// The partial derivatives of [`inverse_dynamics`] (`InverseDynamicsDerivatives`):
/// `(∂τ/∂θ, ∂τ/∂θ̇)`, each n×n with entry (i, k) = `∂τᵢ/∂θₖ` (resp. `∂τᵢ/∂θ̇ₖ`), at the
/// given state, gravity and tip wrench. (`∂τ/∂θ̈` is [`mass_matrix`]; `∂τ/∂F_tip` is the
/// transpose of the body Jacobian of frame {n+1}.)
///
/// Analytic and recursive, O(n²): the RNEA's forward iterations (Eqs. 8.50–8.51) carry the
/// derivatives of every link twist `Vᵢ` and acceleration `V̇ᵢ` with respect to the joints
/// inboard of it, using `∂T_{i,i−1}/∂θᵢ = −[Aᵢ]T_{i,i−1}`, so that
/// `∂([Ad_{T_{i,i−1}}]X)/∂θᵢ = −[ad_{Aᵢ}][Ad_{T_{i,i−1}}]X`; the backward iterations
/// (Eqs. 8.52–8.54) carry the derivatives of the wrenches `Fᵢ`. The derivation is written
/// out in `docs/SPEC.md` §10. No finite differences.
///
/// # Errors
/// The errors of [`inverse_dynamics`], and [`Error::InvalidArgument`] when the outputs or
/// the O(n²) workspace cannot be allocated.
///
/// # Example
/// ```
/// use modern_robotics::dynamics::{inverse_dynamics, inverse_dynamics_derivatives};
/// use nalgebra::{DVector, Vector3, Vector6};
///
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let th = DVector::from_vec(vec![0.1, 0.1, 0.1]);
/// let dth = DVector::from_vec(vec![0.1, 0.2, 0.3]);
/// let ddth = DVector::from_vec(vec![2.0, 1.5, 1.0]);
/// let (g, ftip) = (Vector3::new(0.0, 0.0, -9.8), Vector6::repeat(1.0));
/// let (dtau_dtheta, _dtau_ddtheta) =
///     inverse_dynamics_derivatives(&th, &dth, &ddth, &g, &ftip, &mlist, &glist, &slist)?;
/// // Column 2 against a central difference of InverseDynamics in θ₂.
/// let h = 1e-6;
/// let tau = |d: f64| {
///     let mut t = th.clone();
///     t[1] += d;
///     inverse_dynamics(&t, &dth, &ddth, &g, &ftip, &mlist, &glist, &slist).unwrap()
/// };
/// let fd = (tau(h) - tau(-h)) / (2.0 * h);
/// assert!((dtau_dtheta.column(1) - fd).amax() < 1e-6);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "InverseDynamicsDerivatives")]
#[allow(clippy::too_many_arguments)]
pub fn inverse_dynamics_derivatives(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    ddthetalist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    const F: &str = "InverseDynamicsDerivatives";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "ddthetalist", ddthetalist, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    let mut dq = alloc_matrix(F, "dtau_dtheta", n, n)?;
    let mut dqd = alloc_matrix(F, "dtau_ddtheta", n, n)?;
    let mut scratch = alloc_vectors(F, n)?;
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.rnea_derivatives(
            work,
            &mut scratch,
            false,
            thetalist.as_slice(),
            dthetalist.as_slice(),
            ddthetalist.as_slice(),
            g,
            ftip,
            dq.as_mut_slice(),
            dqd.as_mut_slice(),
        )
    });
    Ok((dq, dqd))
}

/// The partial derivatives of [`forward_dynamics`] (`ForwardDynamicsDerivatives`):
/// `(∂θ̈/∂θ, ∂θ̈/∂θ̇, ∂θ̈/∂τ)`, each n×n, with `∂θ̈/∂τ = M(θ)⁻¹` (exactly symmetric).
///
/// Differentiating `M(θ)θ̈ + h(θ, θ̇) + Jᵀ(θ)F_tip = τ` (Eq. 8.1) at θ̈ = FD(θ, θ̇, τ):
/// `∂θ̈/∂θ = −M⁻¹ ∂τ/∂θ` and `∂θ̈/∂θ̇ = −M⁻¹ ∂τ/∂θ̇`, with `∂τ/∂·` from
/// [`inverse_dynamics_derivatives`] evaluated at that θ̈, M by the composite-rigid-body
/// algorithm and its Cholesky factor (`docs/SPEC.md` §10). θ̈ comes from the
/// articulated-body algorithm of [`forward_dynamics`], so the singular-inertia rule is its
/// rule (§6 rule 1). Non-finite inputs propagate.
///
/// # Errors
/// The errors of [`forward_dynamics`] ([`Error::Singular`] when the mass matrix is not
/// positive definite), and [`Error::InvalidArgument`] when the outputs or the workspace
/// cannot be allocated.
///
/// # Example
/// ```
/// use modern_robotics::dynamics::{forward_dynamics_derivatives, mass_matrix};
/// use nalgebra::{DMatrix, DVector, Vector3, Vector6};
///
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let th = DVector::from_vec(vec![0.1, 0.1, 0.1]);
/// let dth = DVector::from_vec(vec![0.1, 0.2, 0.3]);
/// let tau = DVector::from_vec(vec![0.5, 0.6, 0.7]);
/// let (g, ftip) = (Vector3::new(0.0, 0.0, -9.8), Vector6::repeat(1.0));
/// let (_dq, _dqd, minv) =
///     forward_dynamics_derivatives(&th, &dth, &tau, &g, &ftip, &mlist, &glist, &slist)?;
/// // ∂θ̈/∂τ is the inverse of the mass matrix.
/// let m = mass_matrix(&th, &mlist, &glist, &slist)?;
/// assert!((minv * m - DMatrix::<f64>::identity(3, 3)).amax() < 1e-12);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "ForwardDynamicsDerivatives")]
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics_derivatives(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    taulist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, DMatrix<f64>, DMatrix<f64>)> {
    const F: &str = "ForwardDynamicsDerivatives";
    let n = check_forward_dynamics(F, thetalist, dthetalist, taulist, mlist, glist, slist)?;
    fd_derivatives(
        F, thetalist, dthetalist, taulist, g, ftip, mlist, glist, slist, n,
    )
}

/// The shape checks of ForwardDynamics under another function's name; returns n.
fn check_forward_dynamics(
    function: &'static str,
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    taulist: &DVector<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<usize> {
    let n = check_screw_list(function, "Slist", slist)?;
    check_vec(function, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(function, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    check_vec(function, "taulist", taulist, n, SLIST_COLUMNS)?;
    check_lists(function, "Mlist", mlist, "Glist", glist, n)?;
    Ok(n)
}

/// [`forward_dynamics_derivatives`] on checked arguments.
#[allow(clippy::too_many_arguments)]
fn fd_derivatives(
    function: &'static str,
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    taulist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
    n: usize,
) -> Result<(DMatrix<f64>, DMatrix<f64>, DMatrix<f64>)> {
    let mut dq = alloc_matrix(function, "dddtheta_dtheta", n, n)?;
    let mut dqd = alloc_matrix(function, "dddtheta_ddtheta", n, n)?;
    let mut minv = alloc_matrix(function, "dddtheta_dtau", n, n)?;
    let mut scratch = alloc_vectors(function, n)?;
    let mut m = Vec::new();
    let mut qdd = vec![0.0; n];
    with_chain(mlist, glist, slist.as_slice(), |chain, work| {
        chain.aba_derivatives(
            function,
            work,
            &mut scratch,
            &mut m,
            &mut qdd,
            thetalist.as_slice(),
            dthetalist.as_slice(),
            taulist.as_slice(),
            g,
            ftip,
            dq.as_mut_slice(),
            dqd.as_mut_slice(),
            minv.as_mut_slice(),
        )
    })?;
    Ok((dq, dqd, minv))
}

/// The linearisation of one explicit Euler step of the forward dynamics
/// (`EulerStepDerivatives`), what iLQR/DDP and linear MPC take: for the state `x = (θ, θ̇)`
/// and the step `x⁺ = (θ + Δt·θ̇, θ̇ + Δt·FD(θ, θ̇, τ))` (`EulerStep` of `ForwardDynamics`, one
/// step of [`forward_dynamics_trajectory`] with `intRes = 1`), returns `(A, B)` with
/// `A = ∂x⁺/∂x` (2n×2n) and `B = ∂x⁺/∂τ` (2n×n):
/// `A = [I, Δt·I; Δt·∂θ̈/∂θ, I + Δt·∂θ̈/∂θ̇]`, `B = [0; Δt·M⁻¹]`, from
/// [`forward_dynamics_derivatives`].
///
/// # Errors
/// The errors of [`forward_dynamics_derivatives`], then [`Error::InvalidArgument`] when
/// `dt` is not > 0 (NaN included), as [`euler_step`].
///
/// # Example
/// ```
/// use modern_robotics::dynamics::euler_step_derivatives;
/// use nalgebra::{DVector, Vector3, Vector6};
///
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let th = DVector::from_vec(vec![0.1, 0.1, 0.1]);
/// let dth = DVector::from_vec(vec![0.1, 0.2, 0.3]);
/// let tau = DVector::from_vec(vec![0.5, 0.6, 0.7]);
/// let (g, ftip) = (Vector3::new(0.0, 0.0, -9.8), Vector6::zeros());
/// let (a, b) = euler_step_derivatives(&th, &dth, &tau, &g, &ftip, &mlist, &glist, &slist, 0.01)?;
/// assert_eq!((a.shape(), b.shape()), ((6, 6), (6, 3)));
/// assert_eq!(a[(0, 3)], 0.01); // ∂θ₁⁺/∂θ̇₁ = Δt
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "EulerStepDerivatives")]
#[allow(clippy::too_many_arguments)]
pub fn euler_step_derivatives(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    taulist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
    dt: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    const F: &str = "EulerStepDerivatives";
    let n = check_forward_dynamics(F, thetalist, dthetalist, taulist, mlist, glist, slist)?;
    check_dt(F, dt)?;
    let two_n = n.saturating_mul(2);
    let mut a = alloc_matrix(F, "A", two_n, two_n)?;
    let mut b = alloc_matrix(F, "B", two_n, n)?;
    let (dq, dqd, minv) = fd_derivatives(
        F, thetalist, dthetalist, taulist, g, ftip, mlist, glist, slist, n,
    )?;
    step_blocks(
        n,
        dt,
        dq.as_slice(),
        dqd.as_slice(),
        minv.as_slice(),
        a.as_mut_slice(),
        b.as_mut_slice(),
    );
    Ok((a, b))
}

/// The blocks of [`euler_step_derivatives`]'s `A` (2n×2n) and `B` (2n×n), column-major,
/// from `∂θ̈/∂θ`, `∂θ̈/∂θ̇` and `M⁻¹` (n² each).
pub(crate) fn step_blocks(
    n: usize,
    dt: f64,
    dq: &[f64],
    dqd: &[f64],
    minv: &[f64],
    a: &mut [f64],
    b: &mut [f64],
) {
    let m = 2 * n;
    a.fill(0.0);
    b.fill(0.0);
    for k in 0..n {
        a[k + m * k] = 1.0;
        a[k + m * (n + k)] = dt;
        a[n + k + m * (n + k)] = 1.0;
        for i in 0..n {
            a[n + i + m * k] = dt * dq[i + n * k];
            a[n + i + m * (n + k)] += dt * dqd[i + n * k];
            b[n + i + m * k] = dt * minv[i + n * k];
        }
    }
}

/// Copies row `i` of `m` into `buf` (an n-vector).
#[inline]
pub(crate) fn copy_row(m: &DMatrix<f64>, i: usize, buf: &mut [f64]) {
    for (j, b) in buf.iter_mut().enumerate() {
        *b = m[(i, j)];
    }
}

/// Row `i` of an N×6 matrix as a `Vector6`.
#[inline]
pub(crate) fn row6(m: &DMatrix<f64>, i: usize) -> Vector6<f64> {
    Vector6::new(
        m[(i, 0)],
        m[(i, 1)],
        m[(i, 2)],
        m[(i, 3)],
        m[(i, 4)],
        m[(i, 5)],
    )
}

/// Inverse dynamics along a trajectory (`InverseDynamicsTrajectory`): row k of the N×n
/// result is [`inverse_dynamics`] (the RNEA, Eqs. 8.50–8.56) of row k of `thetamat`,
/// `dthetamat`, `ddthetamat` and `ftipmat` (N×6, one tip wrench per row).
///
/// N = 0 rows is allowed and gives a 0×n matrix.
///
/// # Errors
/// [`Error::DimensionMismatch`] when `slist` is not 6×n, `thetamat` does not have n
/// columns, `dthetamat`/`ddthetamat` are not N×n or `ftipmat` is not N×6 (N = rows of
/// `thetamat`), `mlist` does not have n+1 frames or `glist` does not have n matrices.
///
/// # Example
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::{inverse_dynamics, inverse_dynamics_trajectory};
/// use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};
///
/// // A one-joint pendulum: a point mass 1 kg at 1 m from a revolute joint about y.
/// let m01 = Matrix4::new(1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
/// let g1 = Matrix6::from_diagonal(&Vector6::new(0.0, 0.0, 0.0, 1.0, 1.0, 1.0));
/// let slist = DMatrix::from_column_slice(6, 1, &[0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
/// let thetamat = DMatrix::from_column_slice(2, 1, &[0.0, 0.5]);
/// let zeros = DMatrix::zeros(2, 1);
/// let g = Vector3::new(0.0, 0.0, -9.81);
/// let taumat = inverse_dynamics_trajectory(
///     &thetamat, &zeros, &zeros, &g, &DMatrix::zeros(2, 6), &[m01, Matrix4::identity()], &[g1], &slist,
/// )
/// .unwrap();
/// // Holding the pendulum horizontal takes m·g·l = 9.81 N·m about −y (gravity pulls the
/// // mass at +x down, a torque of +9.81 N·m about y).
/// assert_relative_eq!(taumat[(0, 0)], -9.81, epsilon = 1e-12);
/// let tau1 = inverse_dynamics(
///     &DVector::from_vec(vec![0.5]), &DVector::zeros(1), &DVector::zeros(1), &g, &Vector6::zeros(),
///     &[m01, Matrix4::identity()], &[g1], &slist,
/// )
/// .unwrap();
/// assert_relative_eq!(taumat[(1, 0)], tau1[0], epsilon = 1e-12);
/// ```
#[doc(alias = "InverseDynamicsTrajectory")]
#[allow(clippy::too_many_arguments)]
pub fn inverse_dynamics_trajectory(
    thetamat: &DMatrix<f64>,
    dthetamat: &DMatrix<f64>,
    ddthetamat: &DMatrix<f64>,
    g: &Vector3<f64>,
    ftipmat: &DMatrix<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
) -> Result<DMatrix<f64>> {
    const F: &str = "InverseDynamicsTrajectory";
    let n = check_screw_list(F, "Slist", slist)?;
    let rows = crate::checks::trajectory_columns(F, "thetamat", thetamat.shape(), n)?;
    let why = format!("thetamat is {rows}×{n}");
    check_mat(F, "dthetamat", dthetamat, rows, n, &why)?;
    check_mat(F, "ddthetamat", ddthetamat, rows, n, &why)?;
    check_mat(F, "Ftipmat", ftipmat, rows, 6, &why)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    let mut taumat = alloc_matrix(F, "taumat", rows, n)?;
    let chain = Chain::build(mlist, glist, slist.as_slice());
    let mut work = vec![Work::ZERO; n];
    let mut buf = vec![0.0; 4 * n];
    let (th, rest) = buf.split_at_mut(n);
    let (dth, rest) = rest.split_at_mut(n);
    let (ddth, tau) = rest.split_at_mut(n);
    for k in 0..rows {
        copy_row(thetamat, k, th);
        copy_row(dthetamat, k, dth);
        copy_row(ddthetamat, k, ddth);
        let ftip = row6(ftipmat, k);
        chain.rnea(&mut work, th, Some(dth), Some(ddth), g, Some(&ftip), tau);
        for (j, &t) in tau.iter().enumerate() {
            taumat[(k, j)] = t;
        }
    }
    Ok(taumat)
}

/// Forward simulation under an open-loop torque history (`ForwardDynamicsTrajectory`).
///
/// Row 0 of the returned `(thetamat, dthetamat)` (each N×n) is the initial state
/// (`thetalist`, `dthetalist`); row k+1 is reached from row k by `int_res` Euler steps
/// ([`euler_step`]) of `dt/int_res`, each with the accelerations of [`forward_dynamics`]
/// (the ABA) under the torques of row k of `taumat` and the tip wrench of row k of
/// `ftipmat`. The last row of `taumat`/`ftipmat` is not used, as in the reference.
///
/// # Errors
/// * [`Error::DimensionMismatch`] when `slist` is not 6×n, `thetalist`/`dthetalist` do not
///   have n entries, `taumat` does not have n columns, `ftipmat` is not N×6, `mlist` does
///   not have n+1 frames or `glist` does not have n matrices.
/// * [`Error::InvalidArgument`] when `taumat` has no rows, `dt` is not > 0 or
///   `int_res` is not in `[1, 1 000 000]` (bounded work), or an output is too large to
///   allocate.
/// * [`Error::Singular`] when the mass matrix is not positive definite along the way
///   (see [`forward_dynamics`]).
///
/// # Example
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::dynamics::forward_dynamics_trajectory;
/// use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};
///
/// // A unit point mass on a prismatic joint along x, pushed by 2 N with no gravity:
/// // one Euler step per row gives x₁ = 0, v₁ = 2·dt.
/// let g1 = Matrix6::from_diagonal(&Vector6::new(0.0, 0.0, 0.0, 1.0, 1.0, 1.0));
/// let slist = DMatrix::from_column_slice(6, 1, &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
/// let (theta, dtheta) = forward_dynamics_trajectory(
///     &DVector::zeros(1), &DVector::zeros(1), &DMatrix::from_element(2, 1, 2.0),
///     &Vector3::zeros(), &DMatrix::zeros(2, 6), &[Matrix4::identity(); 2], &[g1], &slist,
///     0.1, 1,
/// )
/// .unwrap();
/// assert_relative_eq!(theta[(1, 0)], 0.0, epsilon = 1e-12);
/// assert_relative_eq!(dtheta[(1, 0)], 0.2, epsilon = 1e-12);
/// ```
#[doc(alias = "ForwardDynamicsTrajectory")]
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics_trajectory(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    taumat: &DMatrix<f64>,
    g: &Vector3<f64>,
    ftipmat: &DMatrix<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
    dt: f64,
    int_res: usize,
) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    const F: &str = "ForwardDynamicsTrajectory";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    let rows = crate::checks::trajectory_columns(F, "taumat", taumat.shape(), n)?;
    check_mat(
        F,
        "Ftipmat",
        ftipmat,
        rows,
        6,
        &format!("taumat is {rows}×{n}"),
    )?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    if rows < 1 {
        return Err(Error::invalid(F, "taumat must have at least 1 row (got 0)"));
    }
    check_dt(F, dt)?;
    crate::checks::int_res(F, int_res)?;

    let mut thetamat = alloc_matrix(F, "thetamat", rows, n)?;
    let mut dthetamat = alloc_matrix(F, "dthetamat", rows, n)?;
    let chain = Chain::build(mlist, glist, slist.as_slice());
    let mut work = vec![Work::ZERO; n];
    let h = dt / int_res as f64;
    let mut theta = thetalist.clone();
    let mut dtheta = dthetalist.clone();
    let mut buf = vec![0.0; 2 * n];
    let (tau, ddtheta) = buf.split_at_mut(n);
    thetamat.row_mut(0).copy_from(&theta.transpose());
    dthetamat.row_mut(0).copy_from(&dtheta.transpose());
    for k in 0..rows - 1 {
        copy_row(taumat, k, tau);
        let ftip = row6(ftipmat, k);
        for _ in 0..int_res {
            chain
                .aba(
                    F,
                    &mut work,
                    theta.as_slice(),
                    dtheta.as_slice(),
                    tau,
                    g,
                    &ftip,
                    ddtheta,
                )
                .map_err(|e| at_row(e, k))?;
            for j in 0..n {
                theta[j] += h * dtheta[j];
                dtheta[j] += h * ddtheta[j];
            }
        }
        for j in 0..n {
            thetamat[(k + 1, j)] = theta[j];
            dthetamat[(k + 1, j)] = dtheta[j];
        }
    }
    Ok((thetamat, dthetamat))
}

/// Adds the trajectory row to a `Singular` message.
pub(crate) fn at_row(e: Error, row: usize) -> Error {
    match e {
        Error::Singular { function, message } => {
            Error::singular(function, format!("{message}, at trajectory row {row}"))
        }
        other => other,
    }
}

/// The textbook (PascalCase) names of this module's functions, re-exported at the crate root.
#[allow(non_snake_case)]
pub mod textbook {
    pub use super::end_effector_forces as EndEffectorForces;
    pub use super::euler_step as EulerStep;
    pub use super::euler_step_derivatives as EulerStepDerivatives;
    pub use super::forward_dynamics as ForwardDynamics;
    pub use super::forward_dynamics_derivatives as ForwardDynamicsDerivatives;
    pub use super::forward_dynamics_trajectory as ForwardDynamicsTrajectory;
    pub use super::gravity_forces as GravityForces;
    pub use super::inverse_dynamics as InverseDynamics;
    pub use super::inverse_dynamics_derivatives as InverseDynamicsDerivatives;
    pub use super::inverse_dynamics_trajectory as InverseDynamicsTrajectory;
    pub use super::mass_matrix as MassMatrix;
    pub use super::vel_quadratic_forces as VelQuadraticForces;
}
