//! Chapter 3 (and `ad`): the reference's docstring examples, generic values computed by the
//! Python reference, and the cases where the reference is wrong (exact π, near π, tiny
//! angles, zero vectors, ProjectToSO3 with det(UVᵀ) < 0), whose expected values come from
//! the construction of the input or from high-precision arithmetic.

// The docstrings print π/2 to 8 digits; those printed values are the inputs and outputs.
#![allow(clippy::approx_constant)]

mod common;

use common::reference_values as rv;
use common::{assert_close, dv, m3, m4, m6};
use modern_robotics::*;
use nalgebra::{DVector, Matrix3, Matrix4, Vector3, Vector6};
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------
// Docstring examples (the reference prints 8 significant digits: compared at 1e-8 or as
// tight as the printed digits allow).
// ---------------------------------------------------------------------------------------

#[test]
fn docstring_near_zero() {
    assert!(NearZero(-1e-7));
    assert!(!NearZero(1e-6));
    assert!(!NearZero(f64::NAN));
    assert!(near_zero_with(5e-9, 1e-8));
    assert!(!near_zero_with(5e-8, 1e-8));
    assert_eq!(NEAR_ZERO_TOL, 1e-6);
}

#[test]
fn docstring_normalize() {
    let u = Normalize(&Vector3::new(1.0, 2.0, 3.0));
    assert_close(&u, &Vector3::new(0.26726124, 0.53452248, 0.80178373), 1e-8);
    let d = Normalize(&dv(&[1.0, 2.0, 3.0]));
    assert_close(&d, &dv(&[0.26726124, 0.53452248, 0.80178373]), 1e-8);
}

#[test]
fn docstring_rot_inv() {
    let r = m3(&[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    assert_eq!(
        RotInv(&r),
        m3(&[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0])
    );
}

#[test]
fn docstring_vec_to_so3_and_back() {
    let m = m3(&[0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0]);
    assert_eq!(VecToso3(&Vector3::new(1.0, 2.0, 3.0)), m);
    assert_eq!(so3ToVec(&m), Vector3::new(1.0, 2.0, 3.0));
}

#[test]
fn docstring_axis_ang3() {
    let (axis, theta) = AxisAng3(&Vector3::new(1.0, 2.0, 3.0));
    assert_close(
        &axis,
        &Vector3::new(0.26726124, 0.53452248, 0.80178373),
        1e-8,
    );
    assert!((theta - 3.7416573867739413).abs() < 1e-15);
}

#[test]
fn docstring_matrix_exp3() {
    let so3 = m3(&[0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0]);
    let expected = m3(&[
        -0.69492056,
        0.71352099,
        0.08929286,
        -0.19200697,
        -0.30378504,
        0.93319235,
        0.69297817,
        0.6313497,
        0.34810748,
    ]);
    assert_close(&MatrixExp3(&so3), &expected, 1e-8);
}

#[test]
fn docstring_matrix_log3() {
    let r = m3(&[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    let a = 1.20919958;
    let expected = m3(&[0.0, -a, a, a, 0.0, -a, -a, a, 0.0]);
    assert_close(&MatrixLog3(&r), &expected, 1e-8);
}

#[test]
fn docstring_rp_to_trans_trans_to_rp_trans_inv() {
    let r = m3(&[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]);
    let t = RpToTrans(&r, &Vector3::new(1.0, 2.0, 5.0));
    assert_eq!(
        t,
        m4(&[1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 2.0, 0.0, 1.0, 0.0, 5.0, 0.0, 0.0, 0.0, 1.0])
    );
    let t = m4(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0,
    ]);
    let (r2, p2) = TransToRp(&t);
    assert_eq!(r2, r);
    assert_eq!(p2, Vector3::new(0.0, 0.0, 3.0));
    assert_eq!(
        TransInv(&t),
        m4(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -3.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
    );
}

#[test]
fn docstring_vec_to_se3_and_back() {
    let v = Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    let m = m4(&[
        0.0, -3.0, 2.0, 4.0, 3.0, 0.0, -1.0, 5.0, -2.0, 1.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0,
    ]);
    assert_eq!(VecTose3(&v), m);
    assert_eq!(se3ToVec(&m), v);
}

#[test]
fn docstring_adjoint() {
    let t = m4(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0,
    ]);
    #[rustfmt::skip]
    let expected = m6(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, -1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 3.0, 1.0, 0.0, 0.0,
        3.0, 0.0, 0.0, 0.0, 0.0, -1.0,
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
    ]);
    assert_eq!(Adjoint(&t), expected);
}

#[test]
fn docstring_screw_to_axis() {
    let s = ScrewToAxis(
        &Vector3::new(3.0, 0.0, 0.0),
        &Vector3::new(0.0, 0.0, 1.0),
        2.0,
    );
    assert_eq!(s, Vector6::new(0.0, 0.0, 1.0, 0.0, -3.0, 2.0));
}

#[test]
fn docstring_axis_ang6() {
    let (s, theta) = AxisAng6(&Vector6::new(1.0, 0.0, 0.0, 1.0, 2.0, 3.0));
    assert_eq!(s, Vector6::new(1.0, 0.0, 0.0, 1.0, 2.0, 3.0));
    assert_eq!(theta, 1.0);
}

#[test]
fn docstring_matrix_exp6() {
    let se3 = m4(&[
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        -1.57079632,
        2.35619449,
        0.0,
        1.57079632,
        0.0,
        2.35619449,
        0.0,
        0.0,
        0.0,
        0.0,
    ]);
    let expected = m4(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0,
    ]);
    // The input is printed to 8 decimals, so the output is exact only to ~1e-8.
    assert_close(&MatrixExp6(&se3), &expected, 2e-8);
}

#[test]
fn docstring_matrix_log6() {
    let t = m4(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0,
    ]);
    let expected = m4(&[
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        -1.57079633,
        2.35619449,
        0.0,
        1.57079633,
        0.0,
        2.35619449,
        0.0,
        0.0,
        0.0,
        0.0,
    ]);
    assert_close(&MatrixLog6(&t), &expected, 1e-8);
}

#[test]
fn docstring_project_to_so3_and_se3() {
    let mat = m3(&[
        0.675, 0.150, 0.720, 0.370, 0.771, -0.511, -0.630, 0.619, 0.472,
    ]);
    let expected = m3(&[
        0.67901136,
        0.14894516,
        0.71885945,
        0.37320708,
        0.77319584,
        -0.51272279,
        -0.63218672,
        0.61642804,
        0.46942137,
    ]);
    assert_close(&ProjectToSO3(&mat), &expected, 1e-8);
    #[rustfmt::skip]
    let mat4 = m4(&[
        0.675, 0.150, 0.720, 1.2,
        0.370, 0.771, -0.511, 5.4,
        -0.630, 0.619, 0.472, 3.6,
        0.003, 0.002, 0.010, 0.9,
    ]);
    let expected4 = RpToTrans(&expected, &Vector3::new(1.2, 5.4, 3.6));
    assert_close(&ProjectToSE3(&mat4), &expected4, 1e-8);
}

#[test]
fn docstring_distance_and_test_if() {
    let mat = m3(&[1.0, 0.0, 0.0, 0.0, 0.1, -0.95, 0.0, 1.0, 0.1]);
    assert!((DistanceToSO3(&mat) - 0.08835).abs() < 5e-6);
    assert!(!TestIfSO3(&mat));
    #[rustfmt::skip]
    let mat4 = m4(&[
        1.0, 0.0, 0.0, 1.2,
        0.0, 0.1, -0.95, 1.5,
        0.0, 1.0, 0.1, -0.9,
        0.0, 0.0, 0.1, 0.98,
    ]);
    assert!((DistanceToSE3(&mat4) - 0.134931).abs() < 5e-7);
    assert!(!TestIfSE3(&mat4));
}

#[test]
fn docstring_ad() {
    #[rustfmt::skip]
    let expected = m6(&[
        0.0, -3.0, 2.0, 0.0, 0.0, 0.0,
        3.0, 0.0, -1.0, 0.0, 0.0, 0.0,
        -2.0, 1.0, 0.0, 0.0, 0.0, 0.0,
        0.0, -6.0, 5.0, 0.0, -3.0, 2.0,
        6.0, 0.0, -4.0, 3.0, 0.0, -1.0,
        -5.0, 4.0, 0.0, -2.0, 1.0, 0.0,
    ]);
    assert_eq!(ad(&Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)), expected);
}

// ---------------------------------------------------------------------------------------
// Generic values computed by the Python reference (seeded random inputs).
// ---------------------------------------------------------------------------------------

#[test]
fn reference_values_generic_exp_log_adjoint() {
    let cases = [
        (
            rv::RAND0_SO3,
            rv::RAND0_EXP3,
            rv::RAND0_LOG3,
            rv::RAND0_SE3,
            rv::RAND0_EXP6,
            rv::RAND0_LOG6,
            rv::RAND0_ADJ,
            rv::RAND0_AD,
        ),
        (
            rv::RAND1_SO3,
            rv::RAND1_EXP3,
            rv::RAND1_LOG3,
            rv::RAND1_SE3,
            rv::RAND1_EXP6,
            rv::RAND1_LOG6,
            rv::RAND1_ADJ,
            rv::RAND1_AD,
        ),
        (
            rv::RAND2_SO3,
            rv::RAND2_EXP3,
            rv::RAND2_LOG3,
            rv::RAND2_SE3,
            rv::RAND2_EXP6,
            rv::RAND2_LOG6,
            rv::RAND2_ADJ,
            rv::RAND2_AD,
        ),
        (
            rv::RAND3_SO3,
            rv::RAND3_EXP3,
            rv::RAND3_LOG3,
            rv::RAND3_SE3,
            rv::RAND3_EXP6,
            rv::RAND3_LOG6,
            rv::RAND3_ADJ,
            rv::RAND3_AD,
        ),
    ];
    for (so3, exp3, log3, se3, exp6, log6, adj, ad_v) in cases {
        let so3 = m3(&so3);
        assert_close(&MatrixExp3(&so3), &m3(&exp3), 1e-12);
        assert_close(&MatrixLog3(&MatrixExp3(&so3)), &m3(&log3), 1e-10);
        let se3 = m4(&se3);
        assert_close(&MatrixExp6(&se3), &m4(&exp6), 1e-12);
        assert_close(&MatrixLog6(&MatrixExp6(&se3)), &m4(&log6), 1e-10);
        assert_close(&Adjoint(&MatrixExp6(&se3)), &m6(&adj), 1e-12);
        assert_close(&ad(&se3ToVec(&se3)), &m6(&ad_v), 0.0);
    }
}

// ---------------------------------------------------------------------------------------
// Zero vectors (the reference returns NaN; we return zero — SPEC §3.1–3.2).
// ---------------------------------------------------------------------------------------

#[test]
fn zero_vectors_give_zero_not_nan() {
    assert_eq!(Normalize(&Vector3::zeros()), Vector3::zeros());
    assert_eq!(Normalize(&Vector6::zeros()), Vector6::zeros());
    assert_eq!(Normalize(&DVector::zeros(4)), DVector::zeros(4));
    assert_eq!(Normalize(&DVector::<f64>::zeros(0)), DVector::zeros(0));
    assert_eq!(AxisAng3(&Vector3::zeros()), (Vector3::zeros(), 0.0));
    assert_eq!(AxisAng6(&Vector6::zeros()), (Vector6::zeros(), 0.0));
}

#[test]
fn axis_ang6_pure_translation_uses_linear_norm() {
    let (s, theta) = AxisAng6(&Vector6::new(0.0, 0.0, 0.0, 3.0, 0.0, 4.0));
    assert_eq!(theta, 5.0);
    assert_close(&s, &Vector6::new(0.0, 0.0, 0.0, 0.6, 0.0, 0.8), 1e-16);
    // ω below the NearZero threshold: θ = ‖v‖, as the reference.
    let (s, theta) = AxisAng6(&Vector6::new(1e-8, 0.0, 0.0, 0.0, 2.0, 0.0));
    assert_eq!(theta, 2.0);
    assert_close(&s, &Vector6::new(5e-9, 0.0, 0.0, 0.0, 1.0, 0.0), 1e-24);
}

// ---------------------------------------------------------------------------------------
// MatrixLog3 at exactly π: every axis, the reference's branch order.
// ---------------------------------------------------------------------------------------

/// A rotation by exactly π about the unit axis `w`: `2wwᵀ − I`.
fn rot_pi(w: &Vector3<f64>) -> Matrix3<f64> {
    w * w.transpose() * 2.0 - Matrix3::identity()
}

/// The axis the reference's branch order picks at exactly π for the unit axis `w`: the
/// column of R + I = 2wwᵀ used is 3 if 1 + r33 = 2w_z² is not near zero, else 2, else 1;
/// that column is 2 w_k w, scaled by 1/(2|w_k|), i.e. sign(w_k) w. (The near-zero tests
/// read 1 + r_kk from R itself, so a value at the 1e-6 boundary picks the same branch.)
fn expected_pi_axis(w: &Vector3<f64>) -> Vector3<f64> {
    let r = rot_pi(w);
    let k = if !near_zero(1.0 + r[(2, 2)]) {
        2
    } else if !near_zero(1.0 + r[(1, 1)]) {
        1
    } else {
        0
    };
    w * w[k].signum()
}

/// A small deterministic generator (xorshift64*), so the tests need no extra crate.
struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit3(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                2.0 * self.next_f64() - 1.0,
                2.0 * self.next_f64() - 1.0,
                2.0 * self.next_f64() - 1.0,
            );
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
}

fn check_exact_pi(w: &Vector3<f64>, tol: f64) {
    let r = rot_pi(w);
    let log = MatrixLog3(&r);
    let got = so3ToVec(&log);
    assert!(got.iter().all(|x| x.is_finite()), "axis {w:?}: {log:?}");
    let expected = expected_pi_axis(w) * PI;
    assert!(
        (got - expected).amax() < tol,
        "axis {w:?}: MatrixLog3 gave {got:?}, expected (branch order) {expected:?}"
    );
    assert!(
        (got.norm() - PI).abs() < tol,
        "axis {w:?}: |log| = {}",
        got.norm()
    );
    let back = MatrixExp3(&log);
    assert!(
        (back - r).amax() < tol,
        "axis {w:?}: exp(log(R)) = {back:?}, R = {r:?}"
    );
}

/// The published Rust ports get this branch wrong; any mistake in the column, the
/// normalisation or the sign fails here.
#[test]
fn matrix_log3_exact_pi_named_axes() {
    let s2 = std::f64::consts::FRAC_1_SQRT_2;
    let axes = [
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(-1.0, 0.0, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, -1.0, 0.0),
        Vector3::new(0.0, 0.0, 1.0),
        Vector3::new(0.0, 0.0, -1.0),
        Vector3::new(s2, s2, 0.0),
        Vector3::new(s2, -s2, 0.0),
        Vector3::new(-s2, -s2, 0.0),
        Vector3::new(-s2, s2, 0.0),
        Vector3::new(0.0, s2, -s2),
        Vector3::new(-s2, 0.0, -s2),
        Vector3::new(1.0, 1.0, 1.0).normalize(),
        Vector3::new(-1.0, 2.0, -3.0).normalize(),
        Vector3::new(0.6, -0.8, 0.0),
        Vector3::new(0.6, -0.8, 5e-4).normalize(), // 1 + r33 = 5e-7: near zero → column 2
        Vector3::new(0.6, -0.8, 1e-3).normalize(), // 1 + r33 = 2e-6: column 3
        Vector3::new(-1.0, 4e-4, 3e-4).normalize(), // columns 3 and 2 near zero → column 1
    ];
    for w in &axes {
        check_exact_pi(w, 1e-12);
    }
}

#[test]
fn matrix_log3_exact_pi_branch_values() {
    // R = diag(1, −1, −1) (x axis): 1 + r33 = 0 and 1 + r22 = 0, so column 1: +π x̂.
    let r = m3(&[1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0]);
    assert_eq!(so3ToVec(&MatrixLog3(&r)), Vector3::new(PI, 0.0, 0.0));
    // R = diag(−1, −1, 1) (z axis): column 3, +π ẑ.
    let r = m3(&[-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0]);
    assert_eq!(so3ToVec(&MatrixLog3(&r)), Vector3::new(0.0, 0.0, PI));
    // Axis (1, −1, 0)/√2 in the xy-plane: 1 + r33 = 0, so column 2 = (r12, 1 + r22, r32)
    // = (−1, 1, 0), scaled by 1/√2: the logarithm is π(−1, 1, 0)/√2 (column 1 would give
    // the opposite sign — also a logarithm, but not the reference's choice).
    let r = m3(&[0.0, -1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, -1.0]);
    let s2 = std::f64::consts::FRAC_1_SQRT_2;
    assert_close(
        &so3ToVec(&MatrixLog3(&r)),
        &Vector3::new(-PI * s2, PI * s2, 0.0),
        1e-15,
    );
}

#[test]
fn matrix_log3_exact_pi_many_random_axes() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for _ in 0..2000 {
        let w = rng.unit3();
        check_exact_pi(&w, 1e-12);
    }
    // Axes close to the xy-plane, where 1 + r33 is tiny or near-zero.
    for _ in 0..500 {
        let mut w = rng.unit3();
        w[2] *= 1e-3 * rng.next_f64();
        check_exact_pi(&w.normalize(), 1e-12);
    }
}

#[test]
fn matrix_log6_exact_pi_is_finite_and_inverts() {
    let mut rng = Rng(12345);
    for _ in 0..500 {
        let w = rng.unit3();
        let p = Vector3::new(rng.next_f64() - 0.5, 2.0 * rng.next_f64(), -rng.next_f64());
        let t = RpToTrans(&rot_pi(&w), &p);
        let log = MatrixLog6(&t);
        assert!(
            log.iter().all(|x| x.is_finite()),
            "NaN for axis {w:?}: {log:?}"
        );
        let back = MatrixExp6(&log);
        assert!((back - t).amax() < 1e-9, "exp(log(T)) != T for axis {w:?}");
        // The rotation part is MatrixLog3's answer.
        let expected = expected_pi_axis(&w) * PI;
        assert!((so3ToVec(&log.fixed_view::<3, 3>(0, 0).into_owned()) - expected).amax() < 1e-9);
    }
}

// ---------------------------------------------------------------------------------------
// Near π and tiny angles (Rodrigues' formula written out here, with sin(π−δ) = sin δ and
// 1 − cos(π−δ) = 1 + cos δ, so R is exact to rounding).
// ---------------------------------------------------------------------------------------

fn rodrigues(w: &Vector3<f64>, sin_t: f64, one_minus_cos: f64) -> Matrix3<f64> {
    let k = VecToso3(w);
    Matrix3::identity() + k * sin_t + k * k * one_minus_cos
}

#[test]
fn matrix_log3_just_below_pi() {
    let axes = [
        Vector3::new(0.0, 0.0, 1.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.6, -0.8, 0.0),
        Vector3::new(-1.0, 2.0, -3.0).normalize(),
        Vector3::new(0.3, 0.5, -0.2).normalize(),
    ];
    for w in &axes {
        for k in 6..=9 {
            let delta = 10f64.powi(-k);
            let theta = PI - delta;
            let r = rodrigues(w, delta.sin(), 1.0 + delta.cos());
            let got = so3ToVec(&MatrixLog3(&r));
            let expected = w * theta;
            assert!(
                (got - expected).amax() < 1e-12,
                "axis {w:?}, θ = π − 1e-{k}: got {got:?}, expected {expected:?}"
            );
            let got6 = se3ToVec(&MatrixLog6(&RpToTrans(&r, &Vector3::zeros())));
            assert!((got6.fixed_rows::<3>(0) - expected).amax() < 1e-12);
        }
    }
}

#[test]
fn matrix_log3_and_log6_keep_tiny_rotations() {
    let w = Vector3::new(0.3, 0.5, -0.2).normalize();
    for k in 7..=10 {
        let theta = 10f64.powi(-k);
        let r = rodrigues(&w, theta.sin(), 2.0 * (theta / 2.0).sin().powi(2));
        let expected = w * theta;
        let got = so3ToVec(&MatrixLog3(&r));
        for i in 0..3 {
            assert!(
                (got[i] - expected[i]).abs() <= 1e-14 + 1e-9 * expected[i].abs(),
                "θ = 1e-{k}: got {got:?}, expected {expected:?}"
            );
        }
        let p = Vector3::new(0.7, -0.2, 0.4);
        let log6 = se3ToVec(&MatrixLog6(&RpToTrans(&r, &p)));
        for i in 0..3 {
            assert!((log6[i] - expected[i]).abs() <= 1e-14 + 1e-9 * expected[i].abs());
        }
    }
    // exp∘log on the same tiny rotation.
    let r = rodrigues(&w, 1e-9, 5e-19);
    assert_close(&MatrixExp3(&MatrixLog3(&r)), &r, 1e-16);
    // The identity has the zero logarithm exactly.
    assert_eq!(MatrixLog3(&Matrix3::identity()), Matrix3::zeros());
    assert_eq!(MatrixLog6(&Matrix4::identity()), Matrix4::zeros());
}

#[test]
fn matrix_log3_across_half_pi_and_generic_angles() {
    let w = Vector3::new(-0.2, 0.9, 0.4).normalize();
    for theta in [
        0.3,
        1.0,
        PI / 2.0 - 1e-9,
        PI / 2.0,
        PI / 2.0 + 1e-9,
        2.0,
        3.0,
        3.14,
    ] {
        let r = rodrigues(&w, theta.sin(), 1.0 - theta.cos());
        assert_close(&so3ToVec(&MatrixLog3(&r)), &(w * theta), 1e-14);
    }
}

// ---------------------------------------------------------------------------------------
// Small angles in the exponentials (exact values from 50-digit mpmath expm).
// ---------------------------------------------------------------------------------------

#[test]
fn matrix_exp6_small_angles_match_high_precision() {
    let cases = [
        (rv::SMALL0_SE3, rv::SMALL0_EXP6_EXACT),
        (rv::SMALL1_SE3, rv::SMALL1_EXP6_EXACT),
        (rv::SMALL2_SE3, rv::SMALL2_EXP6_EXACT),
        (rv::SMALL3_SE3, rv::SMALL3_EXP6_EXACT),
        (rv::SMALL4_SE3, rv::SMALL4_EXP6_EXACT),
        (rv::SMALL5_SE3, rv::SMALL5_EXP6_EXACT),
        (rv::SMALL6_SE3, rv::SMALL6_EXP6_EXACT),
        (rv::SMALL7_SE3, rv::SMALL7_EXP6_EXACT),
    ];
    for (i, (se3, exact)) in cases.iter().enumerate() {
        let se3 = m4(se3);
        let exact = m4(exact);
        let got = MatrixExp6(&se3);
        assert!(
            (got - exact).amax() < 2e-16 * 4.0,
            "θ = {}: {got:?} vs {exact:?}",
            rv::SMALL_THETAS[i]
        );
        let r = MatrixExp3(&se3.fixed_view::<3, 3>(0, 0).into_owned());
        assert!((r - exact.fixed_view::<3, 3>(0, 0)).amax() < 4e-16);
        // And the logarithm gives the input back.
        let log = MatrixLog6(&got);
        for (a, e) in log.iter().zip(se3.iter()) {
            assert!((a - e).abs() <= 1e-14 + 1e-9 * e.abs(), "log: {a} vs {e}");
        }
    }
}

#[test]
fn matrix_exp_zero_and_pure_translation() {
    assert_eq!(MatrixExp3(&Matrix3::zeros()), Matrix3::identity());
    let v = Vector6::new(0.0, 0.0, 0.0, 1.0, -2.0, 3.0);
    assert_eq!(
        MatrixExp6(&VecTose3(&v)),
        RpToTrans(&Matrix3::identity(), &Vector3::new(1.0, -2.0, 3.0))
    );
    assert_eq!(
        MatrixLog6(&RpToTrans(
            &Matrix3::identity(),
            &Vector3::new(1.0, -2.0, 3.0)
        )),
        VecTose3(&v)
    );
}

// ---------------------------------------------------------------------------------------
// ProjectToSO3 / SE3, distances.
// ---------------------------------------------------------------------------------------

#[test]
fn project_to_so3_negative_determinant_gives_nearest_rotation() {
    let mat = m3(&rv::PROJ_NEG_INPUT);
    let got = ProjectToSO3(&mat);
    assert_close(&got, &m3(&rv::PROJ_NEG_NEAREST), 1e-14);
    assert!((got.determinant() - 1.0).abs() < 1e-12);
    assert!(TestIfSO3(&got));
    // The reference's answer is a rotation too, but farther from mat.
    let reference = m3(&rv::PROJ_NEG_REFERENCE);
    assert!((got - mat).norm() < (reference - mat).norm() - 1e-3);
}

/// The polar factor by Newton's iteration `X ← (X + X⁻ᵀ)/2` (quadratically convergent for a
/// nonsingular matrix; an SVD-free way to get the nearest orthogonal matrix).
fn polar_by_newton(m: &Matrix3<f64>) -> Matrix3<f64> {
    let mut x = *m;
    for _ in 0..60 {
        x = (x + x.try_inverse().unwrap().transpose()) * 0.5;
    }
    x
}

#[test]
fn project_to_so3_is_accurate_for_nearly_orthogonal_input() {
    // Singular values within 1e-12 … 1e-3 of each other: the hard case for SVD-based
    // projections (a loose SVD leaves errors of 1e-11 here).
    let mut rng = Rng(777);
    for scale in [1e-12, 1e-9, 1e-6, 1e-3, 1e-1] {
        for _ in 0..200 {
            let w = rng.unit3() * (3.0 * rng.next_f64());
            let noise = Matrix3::from_fn(|_, _| scale * (rng.next_f64() - 0.5));
            let mat = MatrixExp3(&VecToso3(&w)) + noise;
            let expected = polar_by_newton(&mat);
            let got = ProjectToSO3(&mat);
            assert!(
                (got - expected).amax() < 1e-14,
                "scale {scale}: {got} vs {expected}"
            );
        }
    }
    // Scaling does not change the projection, even near overflow.
    let mat = MatrixExp3(&VecToso3(&Vector3::new(0.3, 0.2, -0.1)));
    assert_close(&ProjectToSO3(&(mat * 1e300)), &mat, 1e-15);
}

#[test]
fn project_to_so3_is_identity_on_rotations_and_survives_degenerate_input() {
    let r = MatrixExp3(&VecToso3(&Vector3::new(0.4, -1.1, 2.0)));
    assert_close(&ProjectToSO3(&r), &r, 1e-14);
    let z = ProjectToSO3(&Matrix3::zeros());
    assert!(TestIfSO3(&z), "{z:?}");
    assert!(ProjectToSO3(&Matrix3::from_element(f64::NAN))
        .iter()
        .all(|x| x.is_nan()));
    let mut inf = Matrix3::identity();
    inf[(0, 1)] = f64::INFINITY;
    assert!(ProjectToSO3(&inf).iter().all(|x| x.is_nan()));
    let t = ProjectToSE3(&Matrix4::from_element(f64::NAN));
    assert_eq!(
        t.fixed_view::<1, 4>(3, 0).into_owned(),
        Matrix4::identity().fixed_view::<1, 4>(3, 0)
    );
}

#[test]
fn distances_and_tests_on_and_off_the_manifold() {
    let r = MatrixExp3(&VecToso3(&Vector3::new(0.4, -1.1, 2.0)));
    assert!(DistanceToSO3(&r) < 1e-14);
    assert!(TestIfSO3(&r));
    assert_eq!(DistanceToSO3(&-r), 1e9); // det = −1
    assert_eq!(DistanceToSO3(&Matrix3::zeros()), 1e9);
    assert!(!TestIfSO3(&-r));
    let t = RpToTrans(&r, &Vector3::new(1.0, 2.0, 3.0));
    assert!(DistanceToSE3(&t) < 1e-14);
    assert!(TestIfSE3(&t));
    assert_eq!(DistanceToSE3(&RpToTrans(&-r, &Vector3::zeros())), 1e9);
    // The bottom row counts, as in the reference.
    let mut t2 = t;
    t2[(3, 3)] = 1.1;
    assert!((DistanceToSE3(&t2) - 0.1).abs() < 1e-12);
    assert!(!TestIfSE3(&t2));
    assert!(test_if_se3_with(&t2, 0.2));
    let scaled = r * 1.0001;
    assert!(TestIfSO3(&scaled)); // distance ≈ 3.5e-4 < 1e-3
    assert!(!test_if_so3_with(&scaled, 1e-4));
    assert_eq!(MANIFOLD_TOL, 1e-3);
}

// ---------------------------------------------------------------------------------------
// Non-finite input propagates, never panics.
// ---------------------------------------------------------------------------------------

#[test]
fn non_finite_input_propagates() {
    let nan3 = Matrix3::from_element(f64::NAN);
    assert!(MatrixLog3(&nan3).iter().any(|x| x.is_nan()));
    assert!(MatrixExp3(&nan3).iter().any(|x| x.is_nan()));
    let nan4 = Matrix4::from_element(f64::NAN);
    assert!(MatrixLog6(&nan4).iter().any(|x| x.is_nan()));
    assert!(MatrixExp6(&nan4).iter().any(|x| x.is_nan()));
    let inf = Vector6::from_element(f64::INFINITY);
    assert!(MatrixExp6(&VecTose3(&inf)).iter().any(|x| !x.is_finite()));
    let _ = AxisAng6(&Vector6::from_element(f64::NAN));
    let _ = Normalize(&Vector3::from_element(f64::INFINITY));
    assert!(DistanceToSO3(&nan3).is_nan());
    assert!(!TestIfSE3(&nan4));
}

/// A screw whose `v/‖ω‖` is finite but so large that `ω̂ × v̂` overflows (‖ω‖ subnormal;
/// found by fuzz_diff in ScrewTrajectory) is exponentiated in the near-prismatic form: a
/// finite transform, `p = v` to rounding, never `∞·0`.
#[test]
fn matrix_exp6_of_a_subnormal_rotation_with_a_large_v_over_omega_is_finite() {
    let (wx, wz) = (1.151649555672673e-309, 1.03515625e-311);
    let v = [-0.0517578125, 0.02587890625, 0.20703125];
    let se3 = Matrix4::new(
        0.0, -wz, 0.0, v[0], //
        wz, 0.0, -wx, v[1], //
        0.0, wx, 0.0, v[2], //
        0.0, 0.0, 0.0, 0.0,
    );
    let t = matrix_exp6(&se3);
    assert!(t.iter().all(|x| x.is_finite()), "{t}");
    for i in 0..3 {
        assert!((t[(i, 3)] - v[i]).abs() < 1e-15, "{t}");
    }
    // And the trajectory the fuzzer found it in: every frame finite.
    let mut a = Matrix4::identity();
    a[(1, 2)] = f64::MIN_POSITIVE;
    a[(0, 3)] = 1.0;
    a[(2, 3)] = 1.0;
    let mut b = Matrix4::identity();
    b[(1, 0)] = 1e-310;
    b[(0, 1)] = -1e-310;
    b[(0, 3)] = 0.5;
    b[(1, 3)] = 0.25;
    b[(2, 3)] = 3.0;
    for x in screw_trajectory(&a, &b, 1.0, 5, 5).unwrap() {
        assert!(x.iter().all(|e| e.is_finite()), "{x}");
    }
}
