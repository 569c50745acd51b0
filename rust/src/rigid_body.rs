//! Chapter 3: rigid-body motions — rotations SO(3), rigid transforms SE(3), their Lie algebras
//! so(3) and se(3), exponentials, logarithms and adjoints (plus `ad` from Chapter 8, which
//! is pure Lie-algebra bookkeeping).
//!
//! Every function here takes and returns fixed-size nalgebra types and cannot fail. Where the
//! Python reference (`modern_robotics` 1.1.1) loses accuracy or returns NaN, these functions
//! return the exact answer instead; see `docs/SPEC.md` §3 and the crate documentation.

use nalgebra::{
    allocator::Allocator, DefaultAllocator, Dim, Matrix3, Matrix4, Matrix6, OVector, Vector3,
    Vector6,
};

use crate::spatial::{all_finite, exp_twist, log3_parts, log6_parts, norm, unit};

/// The threshold of [`near_zero`]: `|z| < 1e-6` counts as zero (the reference's value).
pub const NEAR_ZERO_TOL: f64 = 1e-6;

/// The threshold of [`test_if_so3`] and [`test_if_se3`]: a distance below `1e-3` counts as
/// "on the manifold" (the reference's value).
pub const MANIFOLD_TOL: f64 = 1e-3;

/// Is `z` small enough to be treated as zero? `|z| < 1e-6` ([`NEAR_ZERO_TOL`]).
///
/// NaN is not near zero.
///
/// ```
/// use modern_robotics::near_zero;
/// assert!(near_zero(-1e-7));
/// assert!(!near_zero(1e-6));
/// ```
#[doc(alias = "NearZero")]
pub fn near_zero(z: f64) -> bool {
    near_zero_with(z, NEAR_ZERO_TOL)
}

/// [`near_zero`] with another threshold: `|z| < tol`.
///
/// ```
/// use modern_robotics::near_zero_with;
/// assert!(near_zero_with(1e-9, 1e-8));
/// assert!(!near_zero_with(1e-7, 1e-8));
/// ```
#[doc(alias = "NearZero")]
pub fn near_zero_with(z: f64, tol: f64) -> bool {
    z.abs() < tol
}

/// Scales `v` to unit length.
///
/// A vector whose norm is exactly zero is returned unchanged (the reference returns NaN
/// there); every other vector is divided by its Euclidean norm, computed without overflow
/// or underflow (`docs/SPEC.md` §6 rule 3: `[1e308, 1e308]` gives `[1/√2, 1/√2]`,
/// `[3e-320, 4e-320]` gives `[0.6, 0.8]`). Works for `Vector3`, `Vector6` and `DVector`.
///
/// ```
/// use modern_robotics::normalize;
/// use nalgebra::Vector3;
/// let u = normalize(&Vector3::new(1.0, 2.0, 3.0));
/// assert!((u - Vector3::new(0.26726124, 0.53452248, 0.80178373)).norm() < 1e-8);
/// assert_eq!(normalize(&Vector3::zeros()), Vector3::zeros());
/// ```
#[doc(alias = "Normalize")]
pub fn normalize<D: Dim>(v: &OVector<f64, D>) -> OVector<f64, D>
where
    DefaultAllocator: Allocator<D>,
{
    let mut out = v.clone();
    unit(v.as_slice(), out.as_mut_slice());
    out
}

/// Inverse of a rotation matrix: its transpose (`R⁻¹ = Rᵀ`, Eq. 3.17 of the textbook).
///
/// ```
/// use modern_robotics::rot_inv;
/// use nalgebra::Matrix3;
/// let r = Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
/// assert_eq!(rot_inv(&r), Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0));
/// ```
#[doc(alias = "RotInv")]
pub fn rot_inv(r: &Matrix3<f64>) -> Matrix3<f64> {
    r.transpose()
}

/// The skew-symmetric matrix `[ω]` of a 3-vector (Eq. 3.30), so that `[ω] x = ω × x`.
///
/// ```
/// use modern_robotics::vec_to_so3;
/// use nalgebra::{Matrix3, Vector3};
/// assert_eq!(
///     vec_to_so3(&Vector3::new(1.0, 2.0, 3.0)),
///     Matrix3::new(0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0)
/// );
/// ```
#[doc(alias = "VecToso3")]
pub fn vec_to_so3(omg: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        0.0, -omg[2], omg[1], //
        omg[2], 0.0, -omg[0], //
        -omg[1], omg[0], 0.0,
    )
}

/// The 3-vector of a skew-symmetric matrix (inverse of [`vec_to_so3`]): `(m₃₂, m₁₃, m₂₁)`.
///
/// Only those three entries are read, as in the reference.
///
/// ```
/// use modern_robotics::so3_to_vec;
/// use nalgebra::{Matrix3, Vector3};
/// let m = Matrix3::new(0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0);
/// assert_eq!(so3_to_vec(&m), Vector3::new(1.0, 2.0, 3.0));
/// ```
#[doc(alias = "so3ToVec")]
pub fn so3_to_vec(so3mat: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(so3mat[(2, 1)], so3mat[(0, 2)], so3mat[(1, 0)])
}

/// Splits exponential coordinates `ω̂θ` into the unit axis `ω̂` and the angle `θ = ‖ω̂θ‖`
/// (§3.2.3).
///
/// The zero vector gives `(0, 0)` (zero axis, zero angle; the reference returns a NaN axis).
/// The norm is scale-safe: `[1e-170, 0, 0]` gives `([1, 0, 0], 1e-170)` and `[1e200, 0, 0]`
/// gives `([1, 0, 0], 1e200)`.
///
/// ```
/// use modern_robotics::axis_ang3;
/// use nalgebra::Vector3;
/// let (axis, theta) = axis_ang3(&Vector3::new(1.0, 2.0, 3.0));
/// assert!((axis - Vector3::new(0.26726124, 0.53452248, 0.80178373)).norm() < 1e-8);
/// assert!((theta - 3.7416573867739413).abs() < 1e-15);
/// assert_eq!(axis_ang3(&Vector3::zeros()), (Vector3::zeros(), 0.0));
/// ```
#[doc(alias = "AxisAng3")]
pub fn axis_ang3(expc3: &Vector3<f64>) -> (Vector3<f64>, f64) {
    (normalize(expc3), norm(expc3.as_slice()))
}

/// The matrix exponential of `[ω̂]θ ∈ so(3)`: Rodrigues' formula (Eq. 3.51),
/// `R = I + sin θ [ω̂] + (1 − cos θ)[ω̂]²`.
///
/// Evaluated on the unit axis `ω̂ = ω/θ` with the scale-safe `θ = ‖ω‖` and
/// `1 − cos θ = 2 sin²(θ/2)`, so small rotations (below the reference's `1e-6` cut-off,
/// where it returns `I`) keep full accuracy and every finite input gives a finite rotation
/// (`[1e160, 0, 0]^` is the rotation about x by the double 1e160, `docs/SPEC.md` §6
/// rule 4). Only the three entries read by [`so3_to_vec`] are used; a NaN or infinite one
/// gives an all-NaN matrix.
///
/// ```
/// use modern_robotics::matrix_exp3;
/// use nalgebra::Matrix3;
/// let so3mat = Matrix3::new(0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0);
/// let r = matrix_exp3(&so3mat);
/// let expected = Matrix3::new(
///     -0.69492056, 0.71352099, 0.08929286,
///     -0.19200697, -0.30378504, 0.93319235,
///     0.69297817, 0.6313497, 0.34810748,
/// );
/// assert!((r - expected).amax() < 1e-8);
/// ```
#[doc(alias = "MatrixExp3")]
pub fn matrix_exp3(so3mat: &Matrix3<f64>) -> Matrix3<f64> {
    exp_twist(&so3_to_vec(so3mat), &Vector3::zeros()).r
}

/// The matrix logarithm `[ω̂]θ ∈ so(3)` of a rotation `R`, with `θ ∈ [0, π]` (§3.2.3.3,
/// Eqs. 3.53–3.54), made exact where the reference's formula is not.
///
/// * `c = (tr R − 1)/2` clamped to `[−1, 1]`, `w = vee(R − Rᵀ)/2` (`= sin θ ω̂`), `s = ‖w‖`,
///   `θ = atan2(s, c)`.
/// * `s ≤ 1e-12`, `c < 0`: θ is exactly π. The axis comes from a column of `R + I`, in the
///   reference's order: column 3 if `1 + r₃₃` is not near zero, else column 2, else column 1,
///   scaled to unit length (for an exact π rotation that is the reference's
///   `1/√(2(1 + rₖₖ))`, without its loss of digits when `1 + rₖₖ` is small); the result is
///   `π[ω̂]`.
/// * `s ≤ 1e-12`, `c ≥ 0`: `(R − Rᵀ)/2` (θ/sin θ → 1; exactly zero for `R = I`).
/// * `c < 0` (θ > π/2): the axis from the symmetric part,
///   `(R + Rᵀ)/2 − cI = (1 − c) ω̂ω̂ᵀ`, its largest diagonal entry's column, with the sign of
///   `w`; this keeps full accuracy just below π, where `R − Rᵀ` has lost its digits.
/// * otherwise `θ/s · [w]`, which keeps tiny rotations (the reference returns 0 below
///   θ ≈ 1.5e-8).
///
/// A matrix with a NaN or infinite entry gives an all-NaN result (`docs/SPEC.md` §6 rule 6:
/// the clamp above never turns a non-finite input into a finite answer).
///
/// ```
/// use modern_robotics::matrix_log3;
/// use nalgebra::Matrix3;
/// let r = Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
/// let a = 1.20919958;
/// let expected = Matrix3::new(0.0, -a, a, a, 0.0, -a, -a, a, 0.0);
/// assert!((matrix_log3(&r) - expected).amax() < 1e-8);
/// ```
#[doc(alias = "MatrixLog3")]
pub fn matrix_log3(r: &Matrix3<f64>) -> Matrix3<f64> {
    if !all_finite(r.as_slice()) {
        return Matrix3::from_element(f64::NAN);
    }
    vec_to_so3(&log3_parts(r).wt)
}

/// The homogeneous transform `T = [R p; 0 1]` of a rotation and a position (Eq. 3.62).
///
/// ```
/// use modern_robotics::rp_to_trans;
/// use nalgebra::{Matrix3, Matrix4, Vector3};
/// let r = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0);
/// let t = rp_to_trans(&r, &Vector3::new(1.0, 2.0, 5.0));
/// assert_eq!(t, Matrix4::new(
///     1.0, 0.0, 0.0, 1.0,
///     0.0, 0.0, -1.0, 2.0,
///     0.0, 1.0, 0.0, 5.0,
///     0.0, 0.0, 0.0, 1.0,
/// ));
/// ```
#[doc(alias = "RpToTrans")]
pub fn rp_to_trans(r: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    t.fixed_view_mut::<3, 1>(0, 3).copy_from(p);
    t
}

/// Splits a homogeneous transform into its rotation block and position column (Eq. 3.62).
///
/// The bottom row is not read.
///
/// ```
/// use modern_robotics::trans_to_rp;
/// use nalgebra::{Matrix3, Matrix4, Vector3};
/// let t = Matrix4::new(
///     1.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.0, 0.0,
///     0.0, 1.0, 0.0, 3.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let (r, p) = trans_to_rp(&t);
/// assert_eq!(r, Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0));
/// assert_eq!(p, Vector3::new(0.0, 0.0, 3.0));
/// ```
#[doc(alias = "TransToRp")]
pub fn trans_to_rp(t: &Matrix4<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (
        t.fixed_view::<3, 3>(0, 0).into_owned(),
        t.fixed_view::<3, 1>(0, 3).into_owned(),
    )
}

/// Inverse of a homogeneous transform using its structure, `[Rᵀ −Rᵀp; 0 1]` (Eq. 3.64).
///
/// ```
/// use modern_robotics::trans_inv;
/// use nalgebra::Matrix4;
/// let t = Matrix4::new(
///     1.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.0, 0.0,
///     0.0, 1.0, 0.0, 3.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// assert_eq!(trans_inv(&t), Matrix4::new(
///     1.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, 1.0, -3.0,
///     0.0, -1.0, 0.0, 0.0,
///     0.0, 0.0, 0.0, 1.0,
/// ));
/// ```
#[doc(alias = "TransInv")]
pub fn trans_inv(t: &Matrix4<f64>) -> Matrix4<f64> {
    let (r, p) = trans_to_rp(t);
    let rt = r.transpose();
    rp_to_trans(&rt, &(-(rt * p)))
}

/// The 4×4 matrix `[V] = [[ω] v; 0 0] ∈ se(3)` of a twist `V = (ω, v)` (Eq. 3.71).
///
/// ```
/// use modern_robotics::vec_to_se3;
/// use nalgebra::{Matrix4, Vector6};
/// let v = Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
/// assert_eq!(vec_to_se3(&v), Matrix4::new(
///     0.0, -3.0, 2.0, 4.0,
///     3.0, 0.0, -1.0, 5.0,
///     -2.0, 1.0, 0.0, 6.0,
///     0.0, 0.0, 0.0, 0.0,
/// ));
/// ```
#[doc(alias = "VecTose3")]
pub fn vec_to_se3(v: &Vector6<f64>) -> Matrix4<f64> {
    let mut m = Matrix4::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&vec_to_so3(&v.fixed_rows::<3>(0).into_owned()));
    m.fixed_view_mut::<3, 1>(0, 3)
        .copy_from(&v.fixed_rows::<3>(3));
    m
}

/// The twist `(ω, v)` of a 4×4 matrix in se(3) (inverse of [`vec_to_se3`]).
///
/// Reads `m₃₂, m₁₃, m₂₁` and the top three entries of column 4, as the reference.
///
/// ```
/// use modern_robotics::se3_to_vec;
/// use nalgebra::{Matrix4, Vector6};
/// let m = Matrix4::new(
///     0.0, -3.0, 2.0, 4.0,
///     3.0, 0.0, -1.0, 5.0,
///     -2.0, 1.0, 0.0, 6.0,
///     0.0, 0.0, 0.0, 0.0,
/// );
/// assert_eq!(se3_to_vec(&m), Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0));
/// ```
#[doc(alias = "se3ToVec")]
pub fn se3_to_vec(se3mat: &Matrix4<f64>) -> Vector6<f64> {
    Vector6::new(
        se3mat[(2, 1)],
        se3mat[(0, 2)],
        se3mat[(1, 0)],
        se3mat[(0, 3)],
        se3mat[(1, 3)],
        se3mat[(2, 3)],
    )
}

/// The 6×6 adjoint representation `[Ad_T] = [[R 0]; [[p]R R]]` of a transform
/// (Definition 3.20), so that `V_a = [Ad_T_ab] V_b`.
///
/// ```
/// use modern_robotics::adjoint;
/// use nalgebra::{Matrix4, Matrix6};
/// let t = Matrix4::new(
///     1.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.0, 0.0,
///     0.0, 1.0, 0.0, 3.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let expected = Matrix6::from_row_slice(&[
///     1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.0, 0.0, 0.0, 0.0,
///     0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, 3.0, 1.0, 0.0, 0.0,
///     3.0, 0.0, 0.0, 0.0, 0.0, -1.0,
///     0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
/// ]);
/// assert_eq!(adjoint(&t), expected);
/// ```
#[doc(alias = "Adjoint")]
pub fn adjoint(t: &Matrix4<f64>) -> Matrix6<f64> {
    let (r, p) = trans_to_rp(t);
    let mut a = Matrix6::zeros();
    a.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    a.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    a.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(vec_to_so3(&p) * r));
    a
}

/// The normalised screw axis `S = (ŝ, −ŝ × q + hŝ) = (ŝ, q × ŝ + hŝ)` of a screw through `q`
/// with unit direction `ŝ` and pitch `h` (§3.3.2.2).
///
/// ```
/// use modern_robotics::screw_to_axis;
/// use nalgebra::{Vector3, Vector6};
/// let s = screw_to_axis(&Vector3::new(3.0, 0.0, 0.0), &Vector3::new(0.0, 0.0, 1.0), 2.0);
/// assert_eq!(s, Vector6::new(0.0, 0.0, 1.0, 0.0, -3.0, 2.0));
/// ```
#[doc(alias = "ScrewToAxis")]
pub fn screw_to_axis(q: &Vector3<f64>, s: &Vector3<f64>, h: f64) -> Vector6<f64> {
    let v = q.cross(s) + s * h;
    Vector6::new(s[0], s[1], s[2], v[0], v[1], v[2])
}

/// Splits exponential coordinates `Sθ` of a rigid motion into the screw axis `S` and the
/// distance `θ` (§3.3.3): `θ = ‖ω‖` unless `ω` is near zero ([`near_zero`]), then `θ = ‖v‖`.
///
/// When θ is zero (the zero vector) the result is `(0₆, 0)` (the reference returns NaN).
/// The norms are scale-safe, as in [`axis_ang3`].
///
/// ```
/// use modern_robotics::axis_ang6;
/// use nalgebra::Vector6;
/// let (s, theta) = axis_ang6(&Vector6::new(1.0, 0.0, 0.0, 1.0, 2.0, 3.0));
/// assert_eq!(s, Vector6::new(1.0, 0.0, 0.0, 1.0, 2.0, 3.0));
/// assert_eq!(theta, 1.0);
/// assert_eq!(axis_ang6(&Vector6::zeros()), (Vector6::zeros(), 0.0));
/// ```
#[doc(alias = "AxisAng6")]
pub fn axis_ang6(expc6: &Vector6<f64>) -> (Vector6<f64>, f64) {
    let s = expc6.as_slice();
    let mut part = &s[..3];
    let mut theta = norm(part);
    if near_zero(theta) {
        part = &s[3..];
        theta = norm(part);
    }
    if theta == 0.0 {
        return (Vector6::zeros(), 0.0);
    }
    let n2: f64 = part.iter().map(|x| x * x).sum();
    if crate::spatial::norm_sq_is_safe(n2) || !theta.is_finite() {
        return (expc6 / theta, theta);
    }
    // θ itself over- or underflows when squared: divide by max|x| first, then by θ/max|x|.
    let a = crate::spatial::amax(part);
    (expc6.map(|x| (x / a) / (theta / a)), theta)
}

/// The matrix exponential of `[S]θ ∈ se(3)` (Proposition 3.25, Eq. 3.88):
/// `[e^{[ω̂]θ}  (Iθ + (1 − cos θ)[ω̂] + (θ − sin θ)[ω̂]²) v; 0 1]`.
///
/// Evaluated on the unit axis `ω̂ = ωθ/θ` with the scale-safe `θ = ‖ωθ‖` (the crate's one
/// screw exponential, shared with forward kinematics and the dynamics), so small rotations
/// are kept (the reference returns `[I vθ; 0 1]` below `‖ωθ‖ = 1e-6`) and every finite
/// input gives a finite transform; a pure translation (`ω = 0`) gives `[I vθ; 0 1]`. The
/// bottom row of `se3mat` is not read.
///
/// ```
/// use modern_robotics::matrix_exp6;
/// use nalgebra::Matrix4;
/// let se3mat = Matrix4::new(
///     0.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.57079632, 2.35619449,
///     0.0, 1.57079632, 0.0, 2.35619449,
///     0.0, 0.0, 0.0, 0.0,
/// );
/// let expected = Matrix4::new(
///     1.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.0, 0.0,
///     0.0, 1.0, 0.0, 3.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// assert!((matrix_exp6(&se3mat) - expected).amax() < 1e-7);
/// ```
#[doc(alias = "MatrixExp6")]
pub fn matrix_exp6(se3mat: &Matrix4<f64>) -> Matrix4<f64> {
    let w = Vector3::new(se3mat[(2, 1)], se3mat[(0, 2)], se3mat[(1, 0)]);
    let v = Vector3::new(se3mat[(0, 3)], se3mat[(1, 3)], se3mat[(2, 3)]);
    exp_twist(&w, &v).matrix()
}

/// The matrix logarithm `[S]θ ∈ se(3)` of a rigid transform (§3.3.3.2, Eqs. 3.91–3.92).
///
/// `[ω̂]θ = `[`matrix_log3`]`(R)`; if it is zero the result is `[0 p; 0 0]`; otherwise
/// `vθ = G⁻¹(θ) p · θ = (I − [ω̂θ]/2 + (1/θ² − cot(θ/2)/(2θ)) [ω̂θ]²) p`, the coefficient by
/// its series `1/12 + θ²/720 + θ⁴/30240` for θ < 1e-3. Never NaN for a finite rigid
/// transform, including θ = π (where the reference can return NaN), and exact for tiny
/// rotations (which the reference drops). The bottom row of `t` is not read; a NaN or
/// infinite entry in its top three rows gives NaN in all of the result's top three rows
/// (its bottom row stays zero).
///
/// ```
/// use modern_robotics::matrix_log6;
/// use nalgebra::Matrix4;
/// let t = Matrix4::new(
///     1.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.0, 0.0,
///     0.0, 1.0, 0.0, 3.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let expected = Matrix4::new(
///     0.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, -1.57079633, 2.35619449,
///     0.0, 1.57079633, 0.0, 2.35619449,
///     0.0, 0.0, 0.0, 0.0,
/// );
/// assert!((matrix_log6(&t) - expected).amax() < 1e-8);
/// ```
#[doc(alias = "MatrixLog6")]
pub fn matrix_log6(t: &Matrix4<f64>) -> Matrix4<f64> {
    let c = t.as_slice();
    if !(all_finite(&c[0..3])
        && all_finite(&c[4..7])
        && all_finite(&c[8..11])
        && all_finite(&c[12..15]))
    {
        let mut out = Matrix4::from_element(f64::NAN);
        out.fixed_view_mut::<1, 4>(3, 0).fill(0.0);
        return out;
    }
    let r = t.fixed_view::<3, 3>(0, 0).into_owned();
    let p = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
    let (w, v) = log6_parts(&r, &p);
    Matrix4::new(
        0.0, -w[2], w[1], v[0], //
        w[2], 0.0, -w[0], v[1], //
        -w[1], w[0], 0.0, v[2], //
        0.0, 0.0, 0.0, 0.0,
    )
}

/// The nearest rotation matrix (in the Frobenius norm) to `mat`, from its SVD `U Σ Vᵀ`.
///
/// `R = U Vᵀ` when `det(U Vᵀ) > 0` (the reference's answer). When `det(U Vᵀ) < 0` the
/// reference negates the third column of `U Vᵀ`, a rotation that is not the nearest one;
/// this returns the nearest rotation `U diag(1, 1, −1) Vᵀ` (singular values descending), a
/// recorded reference defect (`docs/SPEC.md` §3.6). A matrix with a non-finite entry gives
/// a matrix of NaN.
///
/// ```
/// use modern_robotics::project_to_so3;
/// use nalgebra::Matrix3;
/// let mat = Matrix3::new(0.675, 0.150, 0.720, 0.370, 0.771, -0.511, -0.630, 0.619, 0.472);
/// let expected = Matrix3::new(
///     0.67901136, 0.14894516, 0.71885945,
///     0.37320708, 0.77319584, -0.51272279,
///     -0.63218672, 0.61642804, 0.46942137,
/// );
/// assert!((project_to_so3(&mat) - expected).amax() < 1e-8);
/// ```
#[doc(alias = "ProjectToSO3")]
pub fn project_to_so3(mat: &Matrix3<f64>) -> Matrix3<f64> {
    let nan = Matrix3::from_element(f64::NAN);
    if !mat.iter().all(|x| x.is_finite()) {
        return nan;
    }
    // U Vᵀ does not change when mat is scaled by a positive number: scale to unit max-norm so
    // MᵀM cannot overflow.
    let c = mat.amax();
    let scaled = if c > 0.0 { mat / c } else { *mat };
    // nalgebra's 3×3 SVD (eigenvectors of MᵀM, then a QR of M V) reconstructs M to a few
    // ulps; its singular values come in descending order.
    let Some(svd) = scaled.try_svd(true, true, f64::EPSILON * 5.0, 10_000) else {
        return nan;
    };
    let (Some(u), Some(vt)) = (svd.u, svd.v_t) else {
        return nan;
    };
    let r = u * vt;
    if r.determinant() < 0.0 {
        // U diag(1, 1, −1) Vᵀ = U Vᵀ − 2 u₃ v₃ᵀ.
        r - (u.column(2) * vt.row(2)) * 2.0
    } else {
        r
    }
}

/// The projection of a 4×4 matrix onto SE(3): [`project_to_so3`] of the top-left 3×3
/// block, the top three entries of column 4 as the position, bottom row `(0, 0, 0, 1)`.
///
/// ```
/// use modern_robotics::project_to_se3;
/// use nalgebra::Matrix4;
/// let mat = Matrix4::new(
///     0.675, 0.150, 0.720, 1.2,
///     0.370, 0.771, -0.511, 5.4,
///     -0.630, 0.619, 0.472, 3.6,
///     0.003, 0.002, 0.010, 0.9,
/// );
/// let expected = Matrix4::new(
///     0.67901136, 0.14894516, 0.71885945, 1.2,
///     0.37320708, 0.77319584, -0.51272279, 5.4,
///     -0.63218672, 0.61642804, 0.46942137, 3.6,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// assert!((project_to_se3(&mat) - expected).amax() < 1e-8);
/// ```
#[doc(alias = "ProjectToSE3")]
pub fn project_to_se3(mat: &Matrix4<f64>) -> Matrix4<f64> {
    let (r, p) = trans_to_rp(mat);
    rp_to_trans(&project_to_so3(&r), &p)
}

/// How far `mat` is from SO(3): `‖matᵀ mat − I‖_F` if `det(mat) > 0`, else `1e9`
/// (exactly the reference's measure). NaN if an entry is NaN or infinite.
///
/// ```
/// use modern_robotics::distance_to_so3;
/// use nalgebra::Matrix3;
/// let mat = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.1, -0.95, 0.0, 1.0, 0.1);
/// assert!((distance_to_so3(&mat) - 0.08835).abs() < 1e-5);
/// ```
#[doc(alias = "DistanceToSO3")]
pub fn distance_to_so3(mat: &Matrix3<f64>) -> f64 {
    if !mat.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    if mat.determinant() > 0.0 {
        (mat.transpose() * mat - Matrix3::identity()).norm()
    } else {
        1e9
    }
}

/// How far `mat` is from SE(3), as the reference measures it: if the top-left block `R`
/// has `det(R) > 0`, the Frobenius norm of `[RᵀR 0; mat's bottom row] − I`, else `1e9`.
/// NaN if an entry is NaN or infinite.
///
/// ```
/// use modern_robotics::distance_to_se3;
/// use nalgebra::Matrix4;
/// let mat = Matrix4::new(
///     1.0, 0.0, 0.0, 1.2,
///     0.0, 0.1, -0.95, 1.5,
///     0.0, 1.0, 0.1, -0.9,
///     0.0, 0.0, 0.1, 0.98,
/// );
/// assert!((distance_to_se3(&mat) - 0.134931).abs() < 1e-6);
/// ```
#[doc(alias = "DistanceToSE3")]
pub fn distance_to_se3(mat: &Matrix4<f64>) -> f64 {
    if !mat.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    let r = mat.fixed_view::<3, 3>(0, 0).into_owned();
    if r.determinant() > 0.0 {
        let mut m = Matrix4::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(r.transpose() * r));
        m.fixed_view_mut::<1, 4>(3, 0)
            .copy_from(&mat.fixed_view::<1, 4>(3, 0));
        (m - Matrix4::identity()).norm()
    } else {
        1e9
    }
}

/// Is `mat` (close to) a rotation? [`distance_to_so3`] below `1e-3` ([`MANIFOLD_TOL`]).
///
/// ```
/// use modern_robotics::test_if_so3;
/// use nalgebra::Matrix3;
/// let mat = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.1, -0.95, 0.0, 1.0, 0.1);
/// assert!(!test_if_so3(&mat));
/// assert!(test_if_so3(&Matrix3::identity()));
/// ```
#[doc(alias = "TestIfSO3")]
pub fn test_if_so3(mat: &Matrix3<f64>) -> bool {
    test_if_so3_with(mat, MANIFOLD_TOL)
}

/// [`test_if_so3`] with another threshold: `|distance_to_so3(mat)| < tol`.
#[doc(alias = "TestIfSO3")]
pub fn test_if_so3_with(mat: &Matrix3<f64>, tol: f64) -> bool {
    distance_to_so3(mat).abs() < tol
}

/// Is `mat` (close to) a rigid transform? [`distance_to_se3`] below `1e-3`
/// ([`MANIFOLD_TOL`]).
///
/// ```
/// use modern_robotics::test_if_se3;
/// use nalgebra::Matrix4;
/// let mat = Matrix4::new(
///     1.0, 0.0, 0.0, 1.2,
///     0.0, 0.1, -0.95, 1.5,
///     0.0, 1.0, 0.1, -0.9,
///     0.0, 0.0, 0.1, 0.98,
/// );
/// assert!(!test_if_se3(&mat));
/// assert!(test_if_se3(&Matrix4::identity()));
/// ```
#[doc(alias = "TestIfSE3")]
pub fn test_if_se3(mat: &Matrix4<f64>) -> bool {
    test_if_se3_with(mat, MANIFOLD_TOL)
}

/// [`test_if_se3`] with another threshold: `|distance_to_se3(mat)| < tol`.
#[doc(alias = "TestIfSE3")]
pub fn test_if_se3_with(mat: &Matrix4<f64>, tol: f64) -> bool {
    distance_to_se3(mat).abs() < tol
}

/// The 6×6 matrix `[ad_V] = [[ω] 0; [v] [ω]]` of a twist (Definition 8.1, Eq. 8.38), so that
/// the Lie bracket is `[V₁, V₂] = [ad_V₁] V₂`.
///
/// ```
/// use modern_robotics::ad;
/// use nalgebra::{Matrix6, Vector6};
/// let expected = Matrix6::from_row_slice(&[
///     0.0, -3.0, 2.0, 0.0, 0.0, 0.0,
///     3.0, 0.0, -1.0, 0.0, 0.0, 0.0,
///     -2.0, 1.0, 0.0, 0.0, 0.0, 0.0,
///     0.0, -6.0, 5.0, 0.0, -3.0, 2.0,
///     6.0, 0.0, -4.0, 3.0, 0.0, -1.0,
///     -5.0, 4.0, 0.0, -2.0, 1.0, 0.0,
/// ]);
/// assert_eq!(ad(&Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)), expected);
/// ```
pub fn ad(v: &Vector6<f64>) -> Matrix6<f64> {
    let w = vec_to_so3(&v.fixed_rows::<3>(0).into_owned());
    let vv = vec_to_so3(&v.fixed_rows::<3>(3).into_owned());
    let mut a = Matrix6::zeros();
    a.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    a.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    a.fixed_view_mut::<3, 3>(3, 0).copy_from(&vv);
    a
}

/// The textbook (PascalCase) names of this module's functions, re-exported at the crate root.
#[allow(non_snake_case)]
pub mod textbook {
    pub use super::ad;
    pub use super::adjoint as Adjoint;
    pub use super::axis_ang3 as AxisAng3;
    pub use super::axis_ang6 as AxisAng6;
    pub use super::distance_to_se3 as DistanceToSE3;
    pub use super::distance_to_so3 as DistanceToSO3;
    pub use super::matrix_exp3 as MatrixExp3;
    pub use super::matrix_exp6 as MatrixExp6;
    pub use super::matrix_log3 as MatrixLog3;
    pub use super::matrix_log6 as MatrixLog6;
    pub use super::near_zero as NearZero;
    pub use super::normalize as Normalize;
    pub use super::project_to_se3 as ProjectToSE3;
    pub use super::project_to_so3 as ProjectToSO3;
    pub use super::rot_inv as RotInv;
    pub use super::rp_to_trans as RpToTrans;
    pub use super::screw_to_axis as ScrewToAxis;
    pub use super::se3_to_vec as se3ToVec;
    pub use super::so3_to_vec as so3ToVec;
    pub use super::test_if_se3 as TestIfSE3;
    pub use super::test_if_so3 as TestIfSO3;
    pub use super::trans_inv as TransInv;
    pub use super::trans_to_rp as TransToRp;
    pub use super::vec_to_se3 as VecTose3;
    pub use super::vec_to_so3 as VecToso3;
}
