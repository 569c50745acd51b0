//! Chapter 6: numerical inverse kinematics by Newton–Raphson (§6.2).
//!
//! Exactly the reference's iteration: the error twist is checked before the first step, at
//! most [`IK_MAX_ITERATIONS`] Newton steps `θ ← θ + J⁺(θ) V` are taken with numpy's
//! pseudo-inverse (singular values below `1e-15 σ_max` dropped), and `success` says whether
//! the last error is within the tolerances. Not converging is not an error: the result is
//! `(θ, false)`.
//!
//! How it is computed: each iterate's forward kinematics and Jacobian come from one pass
//! over the joints on (R, p) pairs, the error twist from the logarithm without 4×4
//! packing, and the step `J⁺V` from a pivoted Householder QR when the Jacobian is well
//! conditioned (there the pseudo-inverse drops nothing and equals the least-squares /
//! minimum-norm solve to rounding), from the SVD pseudo-inverse otherwise; the buffers are
//! allocated once per call, not per step.
//!
//! One deliberate difference from the reference, for non-finite input only: an error twist
//! containing NaN counts as "not within tolerance" (the reference's `norm > eomg` test is
//! false for NaN, so it reports success); here NaN propagates into θ and `success` is `false`.

use crate::chain::{jacobian_body, jacobian_space, matrix_mul_rp, rp_mul_matrix, Columns};
use crate::checks::{check_len, check_nonnegative, check_screw_list};
use crate::error::Result;
use crate::linalg::{pinv, pinv_solve_qr};
use crate::rigid_body::log6_parts;
use crate::spatial::Rp;
use nalgebra::{DMatrix, DVector, Matrix4, Vector6};

/// The maximum number of Newton–Raphson steps of [`ikin_body`] and [`ikin_space`] (the
/// reference's `maxiterations`).
pub const IK_MAX_ITERATIONS: usize = 20;

/// Is the error twist outside the tolerances? `‖ω‖ > eomg or ‖v‖ > ev` (NaN counts as
/// outside).
fn outside(v: &Vector6<f64>, eomg: f64, ev: f64) -> bool {
    !(v.fixed_rows::<3>(0).norm() <= eomg && v.fixed_rows::<3>(3).norm() <= ev)
}

/// The error twist `(ω, v)` of `Tsb⁻¹ T` = `log(Tsb⁻¹ T)` (Eq. 3.91–3.92), as the
/// reference's `se3ToVec(MatrixLog6(TransInv(Tsb) T))` (the 4×4 product with `T`).
#[inline(always)]
fn body_error(tsb: &Rp, t: &Matrix4<f64>) -> Vector6<f64> {
    let tbd = Rp::of(&rp_mul_matrix(&tsb.inv(), t));
    let (w, v) = log6_parts(&tbd.r, &tbd.p);
    Vector6::new(w[0], w[1], w[2], v[0], v[1], v[2])
}

/// Newton–Raphson loop shared by both frames. `eval(θ, J)` returns the error twist at θ and
/// writes the matching Jacobian (column-major, 6n numbers) into `J`, from one pass over the
/// joints. The buffers are allocated once per call; each step solves `J Δθ = V` by the QR
/// path of [`pinv_solve_qr`] (equal to `J⁺V` to rounding for a well-conditioned `J`) or,
/// when that declines, by numpy's SVD pseudo-inverse [`pinv`].
fn newton_raphson(
    thetalist0: &DVector<f64>,
    eomg: f64,
    ev: f64,
    mut eval: impl FnMut(&[f64], &mut [f64]) -> Vector6<f64>,
) -> (DVector<f64>, bool) {
    let n = thetalist0.len();
    let mut thetalist = thetalist0.clone();
    let mut jac = DMatrix::zeros(6, n);
    let mut work = vec![0.0; 6 * n];
    let mut step = vec![0.0; n];
    let mut v = eval(thetalist.as_slice(), jac.as_mut_slice());
    let mut err = outside(&v, eomg, ev);
    let mut i = 0;
    while err && i < IK_MAX_ITERATIONS {
        if pinv_solve_qr(jac.as_slice(), &v, &mut work, &mut step) {
            for (t, s) in thetalist.iter_mut().zip(&step) {
                *t += s;
            }
        } else {
            thetalist += pinv(&jac) * v;
        }
        i += 1;
        v = eval(thetalist.as_slice(), jac.as_mut_slice());
        err = outside(&v, eomg, ev);
    }
    (thetalist, !err)
}

/// Shape and domain checks shared by both functions.
fn check_ik(
    function: &'static str,
    list_name: &str,
    list: &DMatrix<f64>,
    thetalist0: &DVector<f64>,
    eomg: f64,
    ev: f64,
) -> Result<()> {
    let n = check_screw_list(function, list_name, list)?;
    check_len(function, "thetalist0", thetalist0, n, list_name, "columns")?;
    check_nonnegative(function, "eomg", eomg)?;
    check_nonnegative(function, "ev", ev)?;
    Ok(())
}

/// Inverse kinematics in the body frame by Newton–Raphson (§6.2.2): from `thetalist0`,
/// repeat `θ ← θ + J_b⁺(θ) V_b` with `[V_b] = log(T_sb(θ)⁻¹ T)` until
/// `‖ω_b‖ ≤ eomg` and `‖v_b‖ ≤ ev`, at most 20 times.
///
/// Returns `(θ, success)`; `thetalist0` is not modified.
///
/// # Errors
///
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `blist` does not have 6
/// rows or `thetalist0` does not have one entry per column;
/// [`Error::InvalidArgument`](crate::Error::InvalidArgument) if `eomg` or `ev` is negative
/// or NaN.
///
/// # Example (the reference's docstring example)
///
/// ```
/// use modern_robotics::IKinBody;
/// use nalgebra::{DMatrix, DVector, Matrix4};
/// let blist = DMatrix::from_column_slice(6, 3, &[
///     0.0, 0.0, -1.0, 2.0, 0.0, 0.0,
///     0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
///     0.0, 0.0, 1.0, 0.0, 0.0, 0.1,
/// ]);
/// let m = Matrix4::new(
///     -1.0, 0.0, 0.0, 0.0,
///     0.0, 1.0, 0.0, 6.0,
///     0.0, 0.0, -1.0, 2.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let t = Matrix4::new(
///     0.0, 1.0, 0.0, -5.0,
///     1.0, 0.0, 0.0, 4.0,
///     0.0, 0.0, -1.0, 1.6858,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let theta0 = DVector::from_vec(vec![1.5, 2.5, 3.0]);
/// let (theta, success) = IKinBody(&blist, &m, &t, &theta0, 0.01, 0.001)?;
/// assert!(success);
/// let expected = DVector::from_vec(vec![1.57073819, 2.999667, 3.14153913]);
/// assert!((theta - expected).amax() < 1e-7);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "IKinBody")]
pub fn ikin_body(
    blist: &DMatrix<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
    thetalist0: &DVector<f64>,
    eomg: f64,
    ev: f64,
) -> Result<(DVector<f64>, bool)> {
    check_ik("IKinBody", "Blist", blist, thetalist0, eomg, ev)?;
    let list = Columns(blist.as_slice());
    Ok(newton_raphson(thetalist0, eomg, ev, |th, jac| {
        // T_sb = M e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ}, from the Jacobian's pass.
        let chain = jacobian_body(&list, th, jac, true);
        body_error(&Rp::of(&matrix_mul_rp(m, &chain)), t)
    }))
}

/// Inverse kinematics in the space frame by Newton–Raphson (§6.2.2): from `thetalist0`,
/// repeat `θ ← θ + J_s⁺(θ) V_s` with `V_s = [Ad_{T_sb}] V_b`,
/// `[V_b] = log(T_sb(θ)⁻¹ T)`, until `‖ω_s‖ ≤ eomg` and `‖v_s‖ ≤ ev`, at most 20 times.
///
/// Returns `(θ, success)`; `thetalist0` is not modified.
///
/// # Errors
///
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `slist` does not have 6
/// rows or `thetalist0` does not have one entry per column;
/// [`Error::InvalidArgument`](crate::Error::InvalidArgument) if `eomg` or `ev` is negative
/// or NaN.
///
/// # Example (the reference's docstring example)
///
/// ```
/// use modern_robotics::IKinSpace;
/// use nalgebra::{DMatrix, DVector, Matrix4};
/// let slist = DMatrix::from_column_slice(6, 3, &[
///     0.0, 0.0, 1.0, 4.0, 0.0, 0.0,
///     0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
///     0.0, 0.0, -1.0, -6.0, 0.0, -0.1,
/// ]);
/// let m = Matrix4::new(
///     -1.0, 0.0, 0.0, 0.0,
///     0.0, 1.0, 0.0, 6.0,
///     0.0, 0.0, -1.0, 2.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let t = Matrix4::new(
///     0.0, 1.0, 0.0, -5.0,
///     1.0, 0.0, 0.0, 4.0,
///     0.0, 0.0, -1.0, 1.6858,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let theta0 = DVector::from_vec(vec![1.5, 2.5, 3.0]);
/// let (theta, success) = IKinSpace(&slist, &m, &t, &theta0, 0.01, 0.001)?;
/// assert!(success);
/// let expected = DVector::from_vec(vec![1.57073783, 2.99966384, 3.1415342]);
/// assert!((theta - expected).amax() < 1e-7);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "IKinSpace")]
pub fn ikin_space(
    slist: &DMatrix<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
    thetalist0: &DVector<f64>,
    eomg: f64,
    ev: f64,
) -> Result<(DVector<f64>, bool)> {
    check_ik("IKinSpace", "Slist", slist, thetalist0, eomg, ev)?;
    let list = Columns(slist.as_slice());
    Ok(newton_raphson(thetalist0, eomg, ev, |th, jac| {
        // T_sb = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M, from the Jacobian's pass; V_s = [Ad_Tsb] V_b.
        let tsb = Rp::of(&rp_mul_matrix(&jacobian_space(&list, th, jac, true), m));
        tsb.ad(&body_error(&tsb, t))
    }))
}

/// The textbook (PascalCase) names of this module's functions, re-exported at the crate root.
#[allow(non_snake_case)]
pub mod textbook {
    pub use super::ikin_body as IKinBody;
    pub use super::ikin_space as IKinSpace;
}
