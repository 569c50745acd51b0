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
use crate::spatial::log6_parts;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{adjoint, fkin_space, jacobian_space, matrix_log6, se3_to_vec, trans_inv};

    fn frame(r: [[f64; 3]; 3], p: [f64; 3]) -> Matrix4<f64> {
        Matrix4::new(
            r[0][0], r[0][1], r[0][2], p[0], r[1][0], r[1][1], r[1][2], p[1], r[2][0], r[2][1],
            r[2][2], p[2], 0.0, 0.0, 0.0, 1.0,
        )
    }

    fn translation(p: [f64; 3]) -> Matrix4<f64> {
        frame([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], p)
    }

    fn assert_close(theta: &DVector<f64>, expected: &[f64], tol: f64, what: &str) {
        let e = DVector::from_column_slice(expected);
        let err = (theta - &e).amax();
        assert!(err <= tol, "{what}: {theta} vs {e}: error {err:e}");
    }

    /// IKinSpace and IKinBody on the same list (the two forms coincide for M = I), labelled.
    fn both_forms(
        list: &DMatrix<f64>,
        m: &Matrix4<f64>,
        t: &Matrix4<f64>,
        theta0: &DVector<f64>,
        eomg: f64,
        ev: f64,
    ) -> [(&'static str, (DVector<f64>, bool)); 2] {
        [
            ("space", ikin_space(list, m, t, theta0, eomg, ev).unwrap()),
            ("body", ikin_body(list, m, t, theta0, eomg, ev).unwrap()),
        ]
    }

    /// Three prismatic joints whose screws are 1e-160 long: the Jacobian is well conditioned
    /// but tiny, so the QR step must scale it (unscaled, its squared column norms were
    /// subnormal and the step wrong in the fifth digit; the Newton loop then needs more
    /// steps and stops elsewhere).
    #[test]
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    fn ik_with_tiny_screws_matches_reference() {
        // Columns (0, 0, 0, v) for v = (1, 0, 0), (0.6, 0.8, 0), (0, 0.28, 0.96), times 1e-160.
        let unit = [
            0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.28,
            0.96,
        ];
        let list = DMatrix::from_column_slice(6, 3, &unit) * 1e-160;
        let t = translation([0.3, -0.2, 0.5]);
        let theta0 = DVector::zeros(3);
        // modern_robotics 1.1.1: IKinSpace / IKinBody(list, I, T, zeros(3), 1e-6, 1e-6).
        let expected = [
            5.5937500000000005e159,
            -4.3229166666666655e159,
            5.2083333333333333e159,
        ];
        let m = Matrix4::identity();
        for (what, (theta, ok)) in both_forms(&list, &m, &t, &theta0, 1e-6, 1e-6) {
            assert!(ok, "{what}");
            assert_close(&(theta / 1e159), &expected.map(|e| e / 1e159), 1e-14, what);
        }
    }

    /// Two joints on one screw (a duplicated prismatic axis): the Jacobian has rank 3 of 4
    /// at every iterate, the QR step declines and the pseudo-inverse splits the motion
    /// between the two joints as the reference does.
    #[test]
    fn ik_with_duplicate_axes_matches_reference() {
        let list = DMatrix::from_column_slice(
            6,
            4,
            &[
                0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            ],
        );
        let (c, s) = (0.5f64.cos(), 0.5f64.sin());
        let t = frame(
            [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
            [1.3 * c, 1.3 * s, 0.2],
        );
        let theta0 = DVector::zeros(4);
        let m = Matrix4::identity();
        let mut jac = DMatrix::zeros(6, 4);
        let (mut work, mut step) = (vec![0.0; 24], vec![0.0; 4]);
        jac.copy_from(&jacobian_space(&list, &theta0).unwrap());
        assert!(!pinv_solve_qr(
            jac.as_slice(),
            &Vector6::repeat(1.0),
            &mut work,
            &mut step
        ));
        // modern_robotics 1.1.1: IKinSpace / IKinBody(list, I, T, zeros(4), 1e-9, 1e-9), both
        // [0.5, 0.6500000000000001, 0.6500000000000001, 0.2] after 2 steps.
        let expected = [0.5, 0.6500000000000001, 0.6500000000000001, 0.2];
        for (what, (theta, ok)) in both_forms(&list, &m, &t, &theta0, 1e-9, 1e-9) {
            assert!(ok, "{what}");
            assert_close(&theta, &expected, 1e-12, what);
        }
    }

    /// Two revolute joints on one line with opposite directions (parallel screws): rank 3
    /// of 4; the reference moves them by ±0.1 each to gain the missing 0.2 rad.
    #[test]
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    fn ik_with_parallel_axes_matches_reference() {
        let list = DMatrix::from_column_slice(
            6,
            4,
            &[
                0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -0.4,
                0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
            ],
        );
        let m = translation([0.5, 0.0, 0.4]);
        // modern_robotics 1.1.1: FKinSpace(M, list, [0.7, 0.2, 0.3, 0.1]).
        let t = frame(
            [
                [
                    0.8383866435942036,
                    -0.47942553860420295,
                    0.25934338005223073,
                ],
                [0.45801271084729195, 0.8775825618903728, 0.1416799342470381],
                [-0.29552020666133955, 0.0, 0.955336489125606],
            ],
            [0.5030319861565221, 0.27480762650837515, 0.2226878760031963],
        );
        let theta0 = DVector::from_vec(vec![0.4, 0.1, 0.35, 0.05]);
        // modern_robotics 1.1.1: IKinSpace(list, M, T, [0.4, 0.1, 0.35, 0.05], 1e-9, 1e-9),
        // 2 steps (σ_min / σ_max of each Jacobian: 0).
        let expected = [
            4.9999999999999989e-01,
            1.0587911840678754e-16,
            2.9999999992456283e-01,
            9.9999999971142645e-02,
        ];
        let (theta, ok) = ikin_space(&list, &m, &t, &theta0, 1e-9, 1e-9).unwrap();
        assert!(ok);
        assert_close(&theta, &expected, 1e-12, "parallel");
    }

    /// A fuzz_diff finding (IKinSpace, AMD EPYC): four joints on one screw (2.5625, …, 2.5625)
    /// and one whose screw is subnormal/tiny ((4.29e-312, 0, 0, 0, 0, −2.56e-69)), M = T,
    /// θ₀ = 2.5625 × 6. Its Jacobian has numerical rank 2, so the QR step declines, and the
    /// SVD step at θ₀ is the reference's first step. Later iterates are not pinned: there
    /// the four equal columns leave singular values of rounding size (≈1e-15 σ_max, in the
    /// reference's Jacobians too) on either side of numpy's cut-off depending on the last
    /// bits of J, so the reference's own answer is an accident of its rounding.
    #[test]
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    fn fuzz_duplicate_and_subnormal_axes_first_step_is_the_references() {
        let mut list = DMatrix::from_element(6, 6, 2.5625);
        let c0 = [0.0, 0.0, 1.0, 0.0, -0.089159, 0.0];
        let c1 = [
            f64::from_bits(0x0000_00ca_0000_0000),
            0.0,
            0.0,
            0.0,
            0.0,
            -2.563716009921789e-69,
        ];
        for i in 0..6 {
            list[(i, 0)] = c0[i];
            list[(i, 1)] = c1[i];
        }
        let m = translation([2.5625; 3]);
        let theta0 = DVector::from_element(6, 2.5625);
        let jac = jacobian_space(&list, &theta0).unwrap();
        let tsb = fkin_space(&m, &list, &theta0).unwrap();
        let v = adjoint(&tsb) * se3_to_vec(&matrix_log6(&(trans_inv(&tsb) * m)));
        let (mut work, mut step) = (vec![0.0; 36], vec![0.0; 6]);
        assert!(!pinv_solve_qr(jac.as_slice(), &v, &mut work, &mut step));
        // modern_robotics 1.1.1: thetalist0 + pinv(JacobianSpace(list, thetalist0)) @ Vs, the
        // first iterate of IKinSpace.
        let expected = [
            10.14764210695435,
            2.5625,
            1.8677947989925767,
            1.8677947989925767,
            1.8677947989925767,
            1.8677947989925767,
        ];
        assert_close(&(&theta0 + pinv(&jac) * v), &expected, 1e-12, "first step");
    }
}
