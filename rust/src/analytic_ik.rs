//! Every inverse-kinematics solution of a 6R arm, analytically (docs/SPEC.md §11).
//!
//! The textbook solves the PUMA and the Stanford arm in closed form (*Modern Robotics*
//! §6.1) by reducing `T(θ) = e^{[S₁]θ₁} ⋯ e^{[S₆]θ₆} M = T_d` (Eq. 4.14) to geometric
//! one-angle problems. This module has those building blocks and a solver built on them:
//!
//! * The Paden–Kahan subproblems, on a revolute axis `(ω, q)` whose motion is
//!   `Rot(ω,q,θ)p = q + e^{[ω̂]θ}(p − q)` (Eq. 3.51; the screw `(ω̂, −ω̂ × q)` of Eq. 3.71):
//!   [`subproblem1`] (rotate a point onto a point), [`subproblem2`] (two intersecting
//!   axes), [`subproblem3`] (rotate a point to a distance from a point) and [`subproblem4`]
//!   (rotate a point onto a plane). Each returns its 0–2 solutions with two flags: exact
//!   (else least squares) and continuum (every angle solves it).
//! * [`AnalyticIkSolver`]: detects the chain's [`IkFamily`] once (a spherical wrist with
//!   2 ∥ 3 or with 1–2 intersecting; or 2 ∥ 3 ∥ 4 with 5–6 intersecting, the UR family),
//!   then returns every solution (at most 8) of a target, checked on the actual chain,
//!   flagged, wrapped into the joint limits and deduplicated; [`ikin_analytic`]
//!   (`IKinAnalytic`) is the one-shot form.
//!
//! **Checking** (docs/SPEC.md §11.3 "Each solution", step 1). On a chain that *fits its
//! family exactly* (every deviation the detection measured — parallel pairs' `‖ω̂ᵢ × ω̂ⱼ‖`,
//! intersecting pairs' and the wrist's meeting distances over s — and every pitch over s at
//! most 1e-11), a branch whose subproblems all had exact, well-separated answers (SP3/SP4: two
//! roots, `|c| ≤ 1 − 1e-6`; SP2: two pairs, `γ² ≥ 1e-6‖u‖²`, `|‖u‖ − ‖v‖| ≤ 1e-10·s`; SP1:
//! both points ≥ 1e-6·s off the axis, at radii and heights equal within 1e-10·s; no continuum)
//! is exact by construction and is neither evaluated nor refined. Every other solution is
//! evaluated (FK and the KDL error) and, when its largest error component is in
//! `(1e-12·s, 1e-6·s]`, refined by up to three Gauss–Newton steps on the actual chain (the
//! Jacobian is computed only then); above `1e-6·s` it is an unreachable branch, returned as
//! the subproblems gave it (a least-squares answer, not exact).
//!
//! A solve allocates nothing and calls no libm rounding function: the subproblems carry the
//! cosine and sine of each angle from their own algebra (a rotation is built from them,
//! `atan2` gives the returned angle), and the whole-turn arithmetic of wrapping and
//! deduplication truncates by conversion.
//!
//! [`IkSolver`](crate::IkSolver) can start from these solutions
//! ([`IkOptions::analytic_seeds`](crate::IkOptions::analytic_seeds)).
//!
//! ```
//! use modern_robotics::subproblem3;
//! use nalgebra::Vector3;
//! // Where does x, rotated about z, come within 1 of (1, 0, 0)? At ±π/3.
//! let sol = subproblem3(&Vector3::z(), &Vector3::zeros(), &Vector3::x(), &Vector3::x(), 1.0)?;
//! assert_eq!(sol.len(), 2);
//! # Ok::<(), modern_robotics::Error>(())
//! ```

use crate::chain::Axis;
use crate::error::{Error, Result};
use crate::ik_robust::{
    check_finite, check_limits, check_rigid, damped_dual, eval_tip, local_error, polish_damping,
    IkForm,
};
use crate::spatial::{bot, exp_unit, norm, top, Rp};
use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3, Vector6};
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;
/// The most solutions a solve returns (a 6R arm of a covered family has at most 8).
pub const ANALYTIC_IK_MAX_SOLUTIONS: usize = 8;

/// Solutions of a one-angle subproblem (at most 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubproblemSolutions {
    theta: [f64; 2],
    len: usize,
    exact: bool,
    continuum: bool,
}

impl SubproblemSolutions {
    /// A subproblem's angles with its exact flag: each angle's `residual` within `SP_TOL·s`.
    fn checked(
        theta: [f64; 2],
        len: usize,
        continuum: bool,
        scale: f64,
        residual: impl Fn(f64) -> f64,
    ) -> Self {
        let exact = all_within(&theta[..len], scale, residual);
        Self {
            theta,
            len,
            exact,
            continuum,
        }
    }
    /// The 0, 1 or 2 angles, each in `(−π, π]`.
    pub fn angles(&self) -> &[f64] {
        &self.theta[..self.len]
    }
    /// How many angles.
    pub fn len(&self) -> usize {
        self.len
    }
    /// No angle.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// Every returned angle satisfies the equation within `1e-9·s`.
    pub fn is_exact(&self) -> bool {
        self.exact
    }
    /// Every θ solves the equation; [`angles`](Self::angles) holds the representative 0.
    pub fn is_continuum(&self) -> bool {
        self.continuum
    }
}

/// Solutions of subproblem 2 (at most 2 pairs `(θ₁, θ₂)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Subproblem2Solutions {
    theta: [[f64; 2]; 2],
    len: usize,
    exact: bool,
    continuum: bool,
}

impl Subproblem2Solutions {
    /// Subproblem 2's pairs with its exact flag: each pair's `residual` within `SP_TOL·s`.
    fn checked(
        theta: [[f64; 2]; 2],
        len: usize,
        continuum: bool,
        scale: f64,
        residual: impl Fn([f64; 2]) -> f64,
    ) -> Self {
        let exact = all_within(&theta[..len], scale, residual);
        Self {
            theta,
            len,
            exact,
            continuum,
        }
    }
    /// The 0, 1 or 2 pairs `[θ₁, θ₂]`, each angle in `(−π, π]`.
    pub fn pairs(&self) -> &[[f64; 2]] {
        &self.theta[..self.len]
    }
    /// How many pairs.
    pub fn len(&self) -> usize {
        self.len
    }
    /// No pair.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// Every returned pair satisfies the equation within `1e-9·s`.
    pub fn is_exact(&self) -> bool {
        self.exact
    }
    /// One of the two angles is free (a continuum of solutions); 0 stands for it.
    pub fn is_continuum(&self) -> bool {
        self.continuum
    }
}

/// Relative tolerance of the subproblems' tests (continuum, exactness), times their scale.
const SP_TOL: f64 = 1e-9;

/// Below this magnitude a double converts to `i64` exactly; at or above it every double is
/// an integer already.
const INT_EXACT: f64 = 4_503_599_627_370_496.0; // 2^52

/// `x.trunc()` by a truncating conversion (inline code, no libm call); NaN and values
/// that are integers already (|x| ≥ 2^52, ±∞) go through unchanged.
#[inline(always)]
fn trunc_fast(x: f64) -> f64 {
    if x.abs() < INT_EXACT {
        // Keep the sign of a negative zero (−0.3 truncates to −0).
        (x as i64 as f64).copysign(x)
    } else {
        x
    }
}

/// `x.floor()` without a libm call (same value for every input, NaN and ±∞ included).
#[inline(always)]
fn floor_fast(x: f64) -> f64 {
    let t = trunc_fast(x);
    if t > x {
        t - 1.0
    } else {
        t
    }
}

/// `x.ceil()` without a libm call (same value for every input, NaN and ±∞ included).
#[inline(always)]
fn ceil_fast(x: f64) -> f64 {
    let t = trunc_fast(x);
    if t < x {
        t + 1.0
    } else {
        t
    }
}

/// `x.round()` (half away from zero) without a libm call.
#[inline(always)]
fn round_fast(x: f64) -> f64 {
    let t = trunc_fast(x);
    let f = x - t; // exact: |x| < 2^52 here or t = x
    if f >= 0.5 {
        t + 1.0
    } else if f <= -0.5 {
        t - 1.0
    } else {
        t
    }
}

/// `θ` wrapped into `(−π, π]`.
#[inline]
fn wrap_pi(theta: f64) -> f64 {
    if theta > -PI && theta <= PI {
        return theta;
    }
    let mut t = theta - TWO_PI * round_fast(theta / TWO_PI);
    if t <= -PI {
        t += TWO_PI;
    } else if t > PI {
        t -= TWO_PI;
    }
    t
}

/// `R(ω̂, θ) = e^{[ω̂]θ}` (Eq. 3.51) for a unit `ω̂`: the crate's exponential with no
/// translation.
#[inline]
fn rot(w: &Vector3<f64>, theta: f64) -> Matrix3<f64> {
    exp_unit(w, 1.0, &Vector3::zeros(), theta).r
}

/// `Rot(ω̂, q, θ) x = q + R(ω̂, θ)(x − q)`.
#[inline]
fn rot_about(w: &Vector3<f64>, q: &Vector3<f64>, theta: f64, x: &Vector3<f64>) -> Vector3<f64> {
    q + rot(w, theta) * (x - q)
}

/// A checked unit direction: non-finite or zero is invalid_argument.
fn unit_dir(function: &'static str, name: &str, w: &Vector3<f64>) -> Result<Vector3<f64>> {
    let n = norm(w.as_slice());
    if n == 0.0 || !n.is_finite() {
        return Err(Error::invalid(
            function,
            format!(
                "{name} = [{}, {}, {}] is not a nonzero direction",
                w[0], w[1], w[2]
            ),
        ));
    }
    Ok(w / n)
}

fn finite3(function: &'static str, name: &str, x: &Vector3<f64>) -> Result<()> {
    check_finite(function, name, x.as_slice())
}

fn finite1(function: &'static str, name: &str, x: f64) -> Result<()> {
    check_finite(function, name, &[x])
}

/// Margins of an exact, well-separated subproblem answer (docs/SPEC.md §11.3 "Each
/// solution", step 1): a double-root test `|c| ≤ 1 − SEP_ROOT` (SP3/SP4), `γ² ≥
/// SEP_ROOT·‖u‖²` (SP2), a distance from the axis `≥ SEP_ROOT·s` (SP1).
const SEP_ROOT: f64 = 1e-6;
/// Exactness margin of a well-separated answer, times the scale: the equation's two sides
/// agree to this before any angle is computed (SP1's radii and heights, SP2's norms).
const SEP_EXACT: f64 = 1e-10;
/// A chain fits its family exactly when every deviation the detection measured is at most
/// this (relative).
const FIT_EXACT: f64 = 1e-11;

/// An angle of a subproblem with its cosine and sine, carried from the subproblem's own
/// algebra (no `sin_cos` to rebuild a rotation from it).
#[derive(Debug, Clone, Copy)]
struct Ang {
    /// θ in `(−π, π]`.
    t: f64,
    c: f64,
    s: f64,
}

impl Ang {
    const ZERO: Ang = Ang {
        t: 0.0,
        c: 1.0,
        s: 0.0,
    };

    /// θ wrapped into `(−π, π]`, its cosine and sine by `sin_cos`.
    #[inline]
    fn of(theta: f64) -> Ang {
        let t = wrap_pi(theta);
        let (s, c) = t.sin_cos();
        Ang { t, c, s }
    }

    /// The angle of the direction `(c, s)` (not necessarily unit, not zero).
    #[inline]
    fn of_cs(c: f64, s: f64) -> Ang {
        let r = (c * c + s * s).sqrt();
        Ang {
            t: wrap_pi(s.atan2(c)),
            c: c / r,
            s: s / r,
        }
    }
}

/// `R(ω̂, θ)` for a unit `ω̂` from `cos θ` and `sin θ` (Rodrigues' formula, Eq. 3.51).
#[inline(always)]
fn rot_cs(w: &Vector3<f64>, a: &Ang) -> Matrix3<f64> {
    let (x, y, z) = (w[0], w[1], w[2]);
    let (s, omc) = (a.s, 1.0 - a.c);
    let (oxy, oxz, oyz) = (omc * x * y, omc * x * z, omc * y * z);
    let (sx, sy, sz) = (s * x, s * y, s * z);
    Matrix3::new(
        1.0 + omc * (x * x - 1.0),
        oxy - sz,
        oxz + sy,
        oxy + sz,
        1.0 + omc * (y * y - 1.0),
        oyz - sx,
        oxz - sy,
        oyz + sx,
        1.0 + omc * (z * z - 1.0),
    )
}

/// `R(ω̂, θ)x` for a unit `ω̂` from `cos θ` and `sin θ` without building the matrix
/// (Rodrigues' formula applied to a vector: `x cos θ + (ω̂ × x) sin θ + ω̂(ω̂ᵀx)(1 − cos θ)`);
/// `sign` −1 applies the transpose `R(ω̂, −θ)`.
#[inline(always)]
fn rot_apply(w: &Vector3<f64>, a: &Ang, sign: f64, x: &Vector3<f64>) -> Vector3<f64> {
    x * a.c + w.cross(x) * (sign * a.s) + w * (w.dot(x) * (1.0 - a.c))
}

/// `Rot(ω̂, q, θ)x = q + R(ω̂, θ)(x − q)` from `cos θ` and `sin θ`.
#[inline(always)]
fn rot_about_cs(w: &Vector3<f64>, q: &Vector3<f64>, a: &Ang, x: &Vector3<f64>) -> Vector3<f64> {
    q + rot_apply(w, a, 1.0, &(x - q))
}

/// Subproblem 1 on a unit axis through the origin: θ with `R(ω̂,θ)u = v`, least squares
/// when none; `free` stands for every θ in the continuum. Returns (θ with its cosine and
/// sine, continuum, well separated: exact with margins, docs/SPEC.md §11.3).
#[inline(always)]
fn sp1_cs(
    w: &Vector3<f64>,
    u: &Vector3<f64>,
    v: &Vector3<f64>,
    scale: f64,
    free: f64,
) -> (Ang, bool, bool) {
    let (wu, wv) = (w.dot(u), w.dot(v));
    let up = u - w * wu;
    let vp = v - w * wv;
    let (nu2, nv2) = (up.norm_squared(), vp.norm_squared());
    let tol = SP_TOL * scale;
    if nu2 <= tol * tol || nv2 <= tol * tol {
        return (Ang::of(free), true, false);
    }
    let (nu, nv) = (nu2.sqrt(), nv2.sqrt());
    let sep = nu >= SEP_ROOT * scale
        && nv >= SEP_ROOT * scale
        && (nu - nv).abs() <= SEP_EXACT * scale
        && (wu - wv).abs() <= SEP_EXACT * scale;
    (Ang::of_cs(up.dot(&vp), w.dot(&up.cross(&vp))), false, sep)
}

/// [`sp1_cs`]'s angle only: (θ, continuum, well separated).
#[inline]
fn sp1_raw(
    w: &Vector3<f64>,
    u: &Vector3<f64>,
    v: &Vector3<f64>,
    scale: f64,
    free: f64,
) -> (f64, bool, bool) {
    let (a, c, s) = sp1_cs(w, u, v, scale, free);
    (a.t, c, s)
}

/// Subproblem 4 on a unit axis `(ω̂, q)` and a unit `h`: θ with `hᵀRot(ω̂,q,θ)p = d`.
/// Returns (angles with their cosines and sines, count, continuum, well separated).
#[inline]
#[allow(clippy::too_many_arguments)]
fn sp4_cs(
    w: &Vector3<f64>,
    q: &Vector3<f64>,
    h: &Vector3<f64>,
    p: &Vector3<f64>,
    d: f64,
    scale: f64,
    free: f64,
) -> ([Ang; 2], usize, bool, bool) {
    let u = p - q;
    let wu = w.dot(&u);
    let uperp = u - w * wu;
    let a = h.dot(&uperp);
    let b = h.dot(&w.cross(&u));
    let c0 = h.dot(w) * wu;
    let rho = (a * a + b * b).sqrt();
    if rho <= SP_TOL * scale {
        return ([Ang::of(free), Ang::ZERO], 1, true, false);
    }
    let (ca, sa) = (a / rho, b / rho);
    let c = (d - h.dot(q) - c0) / rho;
    if c.abs() < 1.0 - 1e-12 {
        // φ ± acos c with cos φ = A/ρ, sin φ = B/ρ and sin(acos c) = √(1 − c²).
        let sq = ((1.0 - c) * (1.0 + c)).sqrt();
        let (cc, ss) = (ca * c, sa * c);
        (
            [
                Ang::of_cs(cc - sa * sq, ss + ca * sq),
                Ang::of_cs(cc + sa * sq, ss - ca * sq),
            ],
            2,
            false,
            c.abs() <= 1.0 - SEP_ROOT,
        )
    } else if c > 0.0 {
        (
            [
                Ang {
                    t: wrap_pi(b.atan2(a)),
                    c: ca,
                    s: sa,
                },
                Ang::ZERO,
            ],
            1,
            false,
            false,
        )
    } else {
        (
            [
                Ang {
                    t: wrap_pi(b.atan2(a) + PI),
                    c: -ca,
                    s: -sa,
                },
                Ang::ZERO,
            ],
            1,
            false,
            false,
        )
    }
}

/// [`sp4_cs`]'s angles only: (angles, count, continuum, well separated).
#[inline]
fn sp4_raw(
    w: &Vector3<f64>,
    q: &Vector3<f64>,
    h: &Vector3<f64>,
    p: &Vector3<f64>,
    d: f64,
    scale: f64,
    free: f64,
) -> ([f64; 2], usize, bool, bool) {
    let (a, n, c, s) = sp4_cs(w, q, h, p, d, scale, free);
    ([a[0].t, a[1].t], n, c, s)
}

/// Subproblem 3 on a unit axis: θ with `‖Rot(ω̂,q,θ)p − target‖ = δ` (through
/// [`sp4_cs`]). Returns (angles with their cosines and sines, count, continuum, well
/// separated).
#[inline]
fn sp3_cs(
    w: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
    delta: f64,
    scale: f64,
    free: f64,
) -> ([Ang; 2], usize, bool, bool) {
    let v = target - q;
    let nv = v.norm();
    if nv <= SP_TOL * scale {
        return ([Ang::of(free), Ang::ZERO], 1, true, false);
    }
    let h = v / nv;
    let u = p - q;
    let d = h.dot(q) + (u.norm_squared() + nv * nv - delta * delta) / (2.0 * nv);
    sp4_cs(w, q, &h, p, d, scale, free)
}

/// [`sp3_cs`]'s angles only.
#[inline]
fn sp3_raw(
    w: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
    delta: f64,
    scale: f64,
    free: f64,
) -> ([f64; 2], usize, bool, bool) {
    let (a, n, c, s) = sp3_cs(w, q, p, target, delta, scale, free);
    ([a[0].t, a[1].t], n, c, s)
}

/// Subproblem 2 on unit, non-parallel axes through the origin: `(θ₁, θ₂)` with
/// `R(ω̂₁,θ₁)R(ω̂₂,θ₂)u = v`. Returns (pairs with their cosines and sines, count,
/// continuum, well separated).
#[inline]
#[allow(clippy::too_many_arguments)]
fn sp2_cs(
    w1: &Vector3<f64>,
    w2: &Vector3<f64>,
    u: &Vector3<f64>,
    v: &Vector3<f64>,
    scale: f64,
    free1: f64,
    free2: f64,
) -> ([[Ang; 2]; 2], usize, bool, bool) {
    let k = w1.dot(w2);
    let x = w1.cross(w2);
    let nx2 = x.norm_squared();
    // 1 − k² computed as ‖ω̂₁ × ω̂₂‖²: the difference loses every digit for nearly parallel
    // axes (‖ω̂₁ × ω̂₂‖ ≈ 1e-9 gives 1 − k² = 0 or noise, and α, β = ∞ or NaN).
    let den = nx2;
    let (a1, a2) = (w1.dot(v), w2.dot(u));
    let alpha = (a1 - k * a2) / den;
    let beta = (a2 - k * a1) / den;
    let nu2 = u.norm_squared();
    let g2 = (nu2 - alpha * alpha - beta * beta - 2.0 * alpha * beta * k) / nx2;
    let base = w1 * alpha + w2 * beta;
    let mut out = [[Ang::ZERO; 2]; 2];
    let mut continuum = false;
    let count = if g2 > 1e-12 * nu2 { 2 } else { 1 };
    let mut sep =
        count == 2 && g2 >= SEP_ROOT * nu2 && (nu2.sqrt() - v.norm()).abs() <= SEP_EXACT * scale;
    let g = if count == 2 { g2.sqrt() } else { 0.0 };
    for (j, sign) in [1.0, -1.0].iter().take(count).enumerate() {
        let c = base + x * (sign * g);
        let (t2, c2, s2) = sp1_cs(w2, u, &c, scale, free2);
        let (t1, c1, s1) = sp1_cs(w1, &c, v, scale, free1);
        continuum |= c1 || c2;
        sep &= s1 && s2;
        out[j] = [t1, t2];
    }
    (out, count, continuum, sep && !continuum)
}

/// [`sp2_cs`]'s angles only.
#[inline]
#[allow(clippy::too_many_arguments)]
fn sp2_raw(
    w1: &Vector3<f64>,
    w2: &Vector3<f64>,
    u: &Vector3<f64>,
    v: &Vector3<f64>,
    scale: f64,
    free1: f64,
    free2: f64,
) -> ([[f64; 2]; 2], usize, bool, bool) {
    let (a, n, c, s) = sp2_cs(w1, w2, u, v, scale, free1, free2);
    ([[a[0][0].t, a[0][1].t], [a[1][0].t, a[1][1].t]], n, c, s)
}

/// Whether every solution satisfies its equation within `SP_TOL·s`: the subproblems' exact
/// flag, from each solution's residual.
fn all_within<T: Copy>(solutions: &[T], scale: f64, residual: impl Fn(T) -> f64) -> bool {
    solutions.iter().all(|&x| residual(x) <= SP_TOL * scale)
}

/// The check every subproblem starts with: each vector, then each number, finite (the error
/// names the first that is not).
fn check_inputs(
    function: &'static str,
    vectors: &[(&str, &Vector3<f64>)],
    numbers: &[(&str, f64)],
) -> Result<()> {
    for &(name, x) in vectors {
        finite3(function, name, x)?;
    }
    for &(name, x) in numbers {
        finite1(function, name, x)?;
    }
    Ok(())
}

/// A subproblem's scale `s = max(1, …)` over the given lengths (docs/SPEC.md §11.2).
fn scale_of(lengths: &[f64]) -> f64 {
    lengths.iter().fold(1.0, |s: f64, &x| s.max(x))
}

/// Subproblem 1 (Paden–Kahan; *Modern Robotics* §6.1.1): the angle θ that rotates the
/// point `p` about the axis through `q` along `omega` onto `target`,
/// `Rot(ω̂,q,θ)p = q + e^{[ω̂]θ}(p − q) = target` (Eq. 3.51; `omega` is normalised).
///
/// With `u = p − q`, `v = target − q` and `⊥` their parts normal to the axis,
/// `θ = atan2(ω̂ᵀ(u⊥ × v⊥), u⊥ᵀv⊥)`: the exact answer when one exists, else the one that
/// minimises `‖Rot p − target‖` ([`is_exact`](SubproblemSolutions::is_exact) false). When
/// `p` or `target` lies on the axis every θ does as well as any other:
/// [`is_continuum`](SubproblemSolutions::is_continuum), and θ = 0 is returned.
///
/// Errors (function `"Subproblem1"`): a non-finite input or a zero `omega` →
/// invalid_argument.
///
/// ```
/// use modern_robotics::subproblem1;
/// use nalgebra::Vector3;
/// let z = Vector3::z();
/// let sol = subproblem1(&z, &Vector3::zeros(), &Vector3::x(), &Vector3::y()).unwrap();
/// assert!((sol.angles()[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// assert!(sol.is_exact() && !sol.is_continuum());
/// ```
#[doc(alias = "Subproblem1")]
#[doc(alias = "paden_kahan")]
pub fn subproblem1(
    omega: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
) -> Result<SubproblemSolutions> {
    const F: &str = "Subproblem1";
    let vectors = [("omega", omega), ("q", q), ("p", p), ("target", target)];
    check_inputs(F, &vectors, &[])?;
    let w = unit_dir(F, "omega", omega)?;
    let (u, v) = (p - q, target - q);
    let scale = scale_of(&[u.norm(), v.norm()]);
    let (t, continuum, _) = sp1_raw(&w, &u, &v, scale, 0.0);
    let residual = |t| (rot_about(&w, q, t, p) - target).norm();
    Ok(SubproblemSolutions::checked(
        [t, 0.0],
        1,
        continuum,
        scale,
        residual,
    ))
}

/// Subproblem 2 (Paden–Kahan; *Modern Robotics* §6.1.1): the angles `(θ₁, θ₂)` with
/// `Rot(ω̂₁,q,θ₁) Rot(ω̂₂,q,θ₂) p = target`, two axes through the same point `q` (the
/// directions are normalised and must not be parallel).
///
/// The intermediate point `c = R(ω̂₂,θ₂)u = R(ω̂₁,−θ₁)v` (`u = p − q`, `v = target − q`)
/// is `αω̂₁ + βω̂₂ + γ(ω̂₁ × ω̂₂)`, `α, β` from `ω̂₁ᵀc = ω̂₁ᵀv` and `ω̂₂ᵀc = ω̂₂ᵀu`, `γ²` from
/// `‖c‖ = ‖u‖`: two pairs when `γ² > 1e-12·‖u‖²` (`γ = +√γ²` first), else one (`γ = 0`, a
/// double root or the least-squares answer); each angle then by [`subproblem1`].
///
/// Errors (function `"Subproblem2"`): a non-finite input, a zero direction or parallel
/// directions (`‖ω̂₁ × ω̂₂‖ ≤ 1e-12`) → invalid_argument.
///
/// ```
/// use modern_robotics::subproblem2;
/// use nalgebra::Vector3;
/// let (z, y) = (Vector3::z(), Vector3::y());
/// // x about y, then about z, onto y: through the intermediate points ±x.
/// let sol = subproblem2(&z, &y, &Vector3::zeros(), &Vector3::x(), &Vector3::y()).unwrap();
/// assert_eq!(sol.len(), 2);
/// assert!(sol.is_exact());
/// for &[t1, t2] in sol.pairs() {
///     let r = nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), t1)
///         * nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::y_axis(), t2);
///     assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-12);
/// }
/// ```
#[doc(alias = "Subproblem2")]
pub fn subproblem2(
    omega1: &Vector3<f64>,
    omega2: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
) -> Result<Subproblem2Solutions> {
    const F: &str = "Subproblem2";
    let vectors = [
        ("omega1", omega1),
        ("omega2", omega2),
        ("q", q),
        ("p", p),
        ("target", target),
    ];
    check_inputs(F, &vectors, &[])?;
    let w1 = unit_dir(F, "omega1", omega1)?;
    let w2 = unit_dir(F, "omega2", omega2)?;
    let cross = w1.cross(&w2).norm();
    if cross <= 1e-12 {
        return Err(Error::invalid(
            F,
            format!("omega1 and omega2 are parallel (‖ω̂₁ × ω̂₂‖ = {cross:e} ≤ 1e-12)"),
        ));
    }
    let (u, v) = (p - q, target - q);
    let scale = scale_of(&[u.norm(), v.norm()]);
    let (theta, len, continuum, _) = sp2_raw(&w1, &w2, &u, &v, scale, 0.0, 0.0);
    let residual = |[t1, t2]: [f64; 2]| (rot(&w1, t1) * (rot(&w2, t2) * u) - v).norm();
    Ok(Subproblem2Solutions::checked(
        theta, len, continuum, scale, residual,
    ))
}

/// Subproblem 3 (Paden–Kahan; *Modern Robotics* §6.1.1): the angles θ that put
/// `Rot(ω̂,q,θ)p` at distance `delta` from `target`, `‖Rot(ω̂,q,θ)p − target‖ = δ` (0, 1 or
/// 2 of them; when none, the one minimising `|‖Rot p − target‖ − δ|`, not exact).
///
/// It is [`subproblem4`] with `h = (target − q)/‖target − q‖` and
/// `d = hᵀq + (‖p − q‖² + ‖target − q‖² − δ²)/(2‖target − q‖)`; a target on `q` is the
/// continuum (θ = 0).
///
/// Errors (function `"Subproblem3"`): a non-finite input, a zero `omega`, `delta < 0` →
/// invalid_argument.
///
/// ```
/// use modern_robotics::subproblem3;
/// use nalgebra::Vector3;
/// // The unit circle about z meets the sphere of radius 1 around (1, 0, 0) twice.
/// let sol = subproblem3(&Vector3::z(), &Vector3::zeros(), &Vector3::x(), &Vector3::x(), 1.0)
///     .unwrap();
/// assert_eq!(sol.len(), 2);
/// assert!(sol.is_exact());
/// assert!((sol.angles()[0].abs() - std::f64::consts::FRAC_PI_3).abs() < 1e-12);
/// ```
#[doc(alias = "Subproblem3")]
pub fn subproblem3(
    omega: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
    delta: f64,
) -> Result<SubproblemSolutions> {
    const F: &str = "Subproblem3";
    let vectors = [("omega", omega), ("q", q), ("p", p), ("target", target)];
    check_inputs(F, &vectors, &[("delta", delta)])?;
    if delta < 0.0 {
        return Err(Error::invalid(F, format!("delta = {delta} must be ≥ 0")));
    }
    let w = unit_dir(F, "omega", omega)?;
    let scale = scale_of(&[(p - q).norm(), (target - q).norm(), delta]);
    let (theta, len, continuum, _) = sp3_raw(&w, q, p, target, delta, scale, 0.0);
    let residual = |t| ((rot_about(&w, q, t, p) - target).norm() - delta).abs();
    Ok(SubproblemSolutions::checked(
        theta, len, continuum, scale, residual,
    ))
}

/// Subproblem 4 (*Modern Robotics* §6.1.1; Elias & Wen's numbering): the angles θ with
/// `hᵀ Rot(ω̂,q,θ)p = d` (`h` normalised): the rotated point on the plane `hᵀx = d`.
///
/// `hᵀRot p = hᵀq + C + A cos θ + B sin θ` with `A = hᵀu⊥`, `B = hᵀ(ω̂ × u)`, `C = hᵀu∥`
/// (`u = p − q`); with `ρ = √(A² + B²)`, `φ = atan2(B, A)`, `c = (d − hᵀq − C)/ρ`: two
/// angles `φ ± acos c` when `|c| < 1 − 1e-12`, else one (a double root, or the
/// least-squares answer `φ` for `c > 0`, `φ + π` for `c < 0`); `ρ ≈ 0` is the continuum.
///
/// Errors (function `"Subproblem4"`): a non-finite input, a zero `omega` or `h` →
/// invalid_argument.
///
/// ```
/// use modern_robotics::subproblem4;
/// use nalgebra::Vector3;
/// // x rotated about z reaches the plane y = 1 at θ = π/2 only (a double root).
/// let sol = subproblem4(&Vector3::z(), &Vector3::zeros(), &Vector3::y(), &Vector3::x(), 1.0)
///     .unwrap();
/// assert_eq!(sol.len(), 1);
/// assert!((sol.angles()[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
#[doc(alias = "Subproblem4")]
pub fn subproblem4(
    omega: &Vector3<f64>,
    q: &Vector3<f64>,
    h: &Vector3<f64>,
    p: &Vector3<f64>,
    d: f64,
) -> Result<SubproblemSolutions> {
    const F: &str = "Subproblem4";
    let vectors = [("omega", omega), ("q", q), ("h", h), ("p", p)];
    check_inputs(F, &vectors, &[("d", d)])?;
    let w = unit_dir(F, "omega", omega)?;
    let h = unit_dir(F, "h", h)?;
    let scale = scale_of(&[(p - q).norm(), d.abs()]);
    let (theta, len, continuum, _) = sp4_raw(&w, q, &h, p, d, scale, 0.0);
    let residual = |t| (h.dot(&rot_about(&w, q, t, p)) - d).abs();
    Ok(SubproblemSolutions::checked(
        theta, len, continuum, scale, residual,
    ))
}

/// The kinematic family the solver detected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum IkFamily {
    /// Spherical wrist, joints 2 and 3 parallel (KUKA, ABB, Fanuc).
    SphericalWristTwoParallel,
    /// Spherical wrist, joints 1 and 2 intersecting (PUMA type).
    SphericalWristTwoIntersecting,
    /// Joints 2, 3, 4 parallel, 5 and 6 intersecting (the UR family).
    ThreeParallelTwoIntersecting,
}

impl IkFamily {
    /// The family's name.
    pub fn name(&self) -> &'static str {
        match self {
            IkFamily::SphericalWristTwoParallel => "spherical_wrist_two_parallel",
            IkFamily::SphericalWristTwoIntersecting => "spherical_wrist_two_intersecting",
            IkFamily::ThreeParallelTwoIntersecting => "three_parallel_two_intersecting",
        }
    }
}

/// Options of [`AnalyticIkSolver`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalyticIkOptions {
    /// τ of the family detection (default `1e-6`, valid in `(0, 1e-2]`): two axes are
    /// parallel when `‖ω̂ᵢ × ω̂ⱼ‖ ≤ τ` and intersect when their closest points are within
    /// `τ·s` (`s` the chain's length scale, `max(1, maxᵢ‖qᵢ‖, ‖p_M‖)`); a joint is of zero
    /// pitch when `|ω̂ᵀv̂| ≤ τ·s`.
    pub detection_tolerance: f64,
}

impl Default for AnalyticIkOptions {
    fn default() -> Self {
        AnalyticIkOptions {
            detection_tolerance: 1e-6,
        }
    }
}

/// One solution of [`AnalyticIkSolver::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalyticIkSolution {
    /// The joint values (wrapped by whole turns into the limits where a turn does it).
    pub theta: [f64; 6],
    /// `FK(θ)` meets the target: every component of the error (KDL's, docs/SPEC.md §9)
    /// within `1e-9·s` — measured, or guaranteed by construction (an exactly fitting chain and
    /// well-separated subproblem answers; see the [module documentation](self)). False for
    /// the least-squares answers to an unreachable target.
    pub exact: bool,
    /// A subproblem on this solution's branch had every angle as a solution (a wrist
    /// singularity, `θ₅ = 0` on a UR): this θ is one representative of a continuum, its free
    /// angle the reference's value for that joint, or 0.
    pub continuum: bool,
    /// Every joint lies within its limits.
    pub within_limits: bool,
}

/// How a solve reports its solutions.
#[derive(Debug, Clone, Copy, Default)]
pub struct AnalyticIkQuery<'a> {
    /// A joint vector (6 values): the solutions come sorted by Euclidean distance to it
    /// (stable), wrapping picks the turn nearest it, and a continuum's free angle is its value
    /// for that joint. `None`: the order of enumeration, free angles 0.
    pub reference: Option<&'a [f64]>,
    /// Drop the solutions that are not within the limits.
    pub within_limits_only: bool,
}

/// One joint's axis: unit direction, the point of the axis nearest the origin, the screw's
/// linear part for the unit direction, and `‖ω‖` (joint value = angle/‖ω‖).
#[derive(Debug, Clone, Copy)]
struct Line {
    w: Vector3<f64>,
    q: Vector3<f64>,
    v: Vector3<f64>,
    wn: f64,
}

impl Line {
    /// `e^{[Ŝ]θ}` for the unit screw `Ŝ = (ω̂, −ω̂ × q)` (Eq. 3.88, the crate's exponential).
    #[inline]
    #[allow(dead_code)]
    fn exp(&self, theta: f64) -> Rp {
        exp_unit(&self.w, 1.0, &self.v, theta)
    }

    /// `e^{[Ŝ]θ}` from θ's cosine and sine (Eq. 3.88 as the crate's exponential has it:
    /// `p = sin θ v + (1 − cos θ)[ω̂]v + (θ − sin θ)(ω̂ᵀv)ω̂`).
    #[inline(always)]
    fn exp_cs(&self, a: &Ang) -> Rp {
        let w = &self.w;
        let v = &self.v;
        let omc = 1.0 - a.c;
        Rp {
            r: rot_cs(w, a),
            p: v * a.s + w.cross(v) * omc + w * (w.dot(v) * (a.t - a.s)),
        }
    }
}

/// How two axes lie.
#[derive(Debug, Clone, Copy)]
enum Rel {
    Parallel,
    /// They intersect; the midpoint of their closest points.
    Meet(Vector3<f64>),
    /// Skew, this far apart.
    Apart(f64),
}

fn relation(a: &Line, b: &Line, tau: f64, scale: f64) -> Rel {
    let cross = a.w.cross(&b.w).norm();
    if cross <= tau {
        return Rel::Parallel;
    }
    let w0 = a.q - b.q;
    let k = a.w.dot(&b.w);
    let (d, e) = (a.w.dot(&w0), b.w.dot(&w0));
    let den = cross * cross; // 1 − k², without its cancellation for nearly parallel axes
    let pa = a.q + a.w * ((k * e - d) / den);
    let pb = b.q + b.w * ((e - k * d) / den);
    // Scale-safe (§6 rule 3): the squares of lengths near 1e±154 overflow or underflow.
    let dist = norm((pa - pb).as_slice());
    if dist <= tau * scale {
        Rel::Meet(0.5 * (pa + pb))
    } else {
        Rel::Apart(dist)
    }
}

/// How far two axes are from parallel and from meeting: `(‖ω̂_a × ω̂_b‖, the distance of
/// their closest points / scale, the midpoint of those points)` (the distance 0 and the
/// midpoint of the axis points when they are parallel).
fn deviation(a: &Line, b: &Line, scale: f64) -> (f64, f64, Vector3<f64>) {
    let cross = a.w.cross(&b.w).norm();
    if cross == 0.0 {
        return (0.0, 0.0, 0.5 * (a.q + b.q));
    }
    let w0 = a.q - b.q;
    let k = a.w.dot(&b.w);
    let (d, e) = (a.w.dot(&w0), b.w.dot(&w0));
    let den = cross * cross; // 1 − k², without its cancellation for nearly parallel axes
    let pa = a.q + a.w * ((k * e - d) / den);
    let pb = b.q + b.w * ((e - k * d) / den);
    (cross, norm((pa - pb).as_slice()) / scale, 0.5 * (pa + pb))
}

/// `Rot p`: a transform applied to a point.
#[inline]
fn apply(t: &Rp, x: &Vector3<f64>) -> Vector3<f64> {
    t.r * x + t.p
}

/// A unit vector normal to the unit `w`.
#[inline]
fn normal_to(w: &Vector3<f64>) -> Vector3<f64> {
    let e = if w.x.abs() <= w.y.abs() && w.x.abs() <= w.z.abs() {
        Vector3::x()
    } else if w.y.abs() <= w.z.abs() {
        Vector3::y()
    } else {
        Vector3::z()
    };
    w.cross(&e).normalize()
}

/// A solution before its refinement: angles about the unit axes, the continuum flag, and
/// whether every subproblem on its branch had an exact, well-separated answer.
type Branch = ([f64; 6], bool, bool);

/// Every solution of a 6R arm's inverse kinematics, analytically (*Modern Robotics* §6.1;
/// docs/SPEC.md §11): the chain's kinematic family is detected once, at construction, and
/// each solve chains the Paden–Kahan subproblems ([`subproblem1`] … [`subproblem4`]) into
/// all (at most 8) solutions, each checked (and where needed refined) on the actual chain
/// as the [module documentation](self) describes, flagged exact or
/// least-squares, continuum or isolated, and within the limits or not.
///
/// Covered ([`IkFamily`]): a spherical wrist (joints 4–6 through one point) with joints 2 ∥ 3
/// (KUKA, ABB, Fanuc) or with joints 1–2 intersecting (PUMA), and joints 2 ∥ 3 ∥ 4 with 5–6
/// intersecting (the UR family). The solver is immutable once built and a solve allocates
/// nothing when its output already has room for 8 solutions.
///
/// ```
/// use modern_robotics::{fkin_space, AnalyticIkOptions, AnalyticIkQuery, AnalyticIkSolver,
///     IkFamily, IkForm};
/// use nalgebra::{DMatrix, DVector, Matrix4};
/// // The UR5 of Modern Robotics Example 4.5.
/// let (w1, w2, l1, l2, h1, h2) = (0.109, 0.082, 0.425, 0.392, 0.089, 0.095);
/// let m = Matrix4::new(-1.0, 0.0, 0.0, l1 + l2, 0.0, 0.0, 1.0, w1 + w2,
///                      0.0, 1.0, 0.0, h1 - h2, 0.0, 0.0, 0.0, 1.0);
/// #[rustfmt::skip]
/// let s = DMatrix::from_column_slice(6, 6, &[
///     0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
///     0.0, 1.0, 0.0, -h1, 0.0, 0.0,
///     0.0, 1.0, 0.0, -h1, 0.0, l1,
///     0.0, 1.0, 0.0, -h1, 0.0, l1 + l2,
///     0.0, 0.0, -1.0, -w1, l1 + l2, 0.0,
///     0.0, 1.0, 0.0, h2 - h1, 0.0, l1 + l2,
/// ]);
/// let (lo, hi) = ([-6.3; 6], [6.3; 6]);
/// let ik = AnalyticIkSolver::new(IkForm::Space, &m, &s, &lo, &hi, AnalyticIkOptions::default())
///     .unwrap();
/// assert_eq!(ik.family(), IkFamily::ThreeParallelTwoIntersecting);
/// let theta = [0.3, -1.1, 1.4, -0.5, 0.9, 0.2];
/// let t = fkin_space(&m, &s, &DVector::from_row_slice(&theta)).unwrap();
/// let query = AnalyticIkQuery { reference: Some(&theta), within_limits_only: false };
/// let sols = ik.solve(&t, &query).unwrap();
/// assert_eq!(sols.len(), 8);
/// assert!(sols.iter().all(|s| s.exact));
/// // Sorted by distance to the reference: the original first.
/// assert!(sols[0].theta.iter().zip(&theta).all(|(a, b)| (a - b).abs() < 1e-9));
/// ```
#[derive(Debug, Clone)]
#[doc(alias = "IKinAnalytic")]
pub struct AnalyticIkSolver {
    family: IkFamily,
    /// The space-frame screws, prepared for the chain kernel (FK and Jacobian).
    axes: Vec<Axis>,
    lines: [Line; 6],
    m: Rp,
    m_inv: Rp,
    /// `s = max(1, maxᵢ‖qᵢ‖, ‖p_M‖)`.
    scale: f64,
    /// The wrist centre (spherical wrist) or the 5–6 meeting point (three parallel).
    point: Vector3<f64>,
    /// The 1–2 meeting point (spherical wrist, two intersecting).
    p12: Vector3<f64>,
    /// `σᵢ = sign(ω̂ᵢᵀω̂₂)` for joints 2, 3, 4 (three parallel).
    sigma: [f64; 3],
    /// Each joint's turn, `2π/‖ωᵢ‖`.
    turn: [f64; 6],
    /// Each joint's pitch `ω̂ᵢᵀvᵢ/‖ωᵢ‖` (zero within τ·s): a whole turn of the joint moves
    /// the points of its axis by `2π·pitch` along it, so wrapping changes FK by that much.
    pitch: [f64; 6],
    /// A unit vector normal to ω̂₂ (three parallel: ψ's subproblem 1).
    normal_h: Vector3<f64>,
    /// `ω̂₂ᵀ point`: θ₁'s subproblem 4's right-hand side (spherical wrist with 2 ∥ 3, three
    /// parallel).
    h_pw: f64,
    /// A unit vector normal to ω̂₆ (spherical wrist: θ₆'s subproblem 1).
    normal_6: Vector3<f64>,
    /// The chain fits its family exactly (every deviation the detection measured, and
    /// every pitch, at most 1e-11 relative): a branch of well-separated subproblem answers
    /// is then exact by construction (docs/SPEC.md §11.3 "Each solution", step 1).
    fits_exactly: bool,
    lower: [f64; 6],
    upper: [f64; 6],
    options: AnalyticIkOptions,
}

impl AnalyticIkSolver {
    /// A solver for the chain `(M, screws)` (`screws` = `Slist` for [`IkForm::Space`],
    /// `Blist` for [`IkForm::Body`], solved as `Sᵢ = [Ad_M]Bᵢ`, Eq. 4.16) with joint limits
    /// `lower ≤ θ ≤ upper` (±∞ for an unbounded side). Detects the family (docs/SPEC.md
    /// §11.3): tested in the order of [`IkFamily`]'s variants, the first that holds.
    ///
    /// Errors (function `"AnalyticIkSolver::new"`): `screws` not 6 rows, limits not n
    /// entries → dimension_mismatch; a non-finite entry of `M` or the screws, the limit rules
    /// of [`IkSolver`](crate::IkSolver) (NaN, `lower > upper`, `lower = +∞`, `upper = −∞`), a
    /// tolerance outside `(0, 1e-2]`, n ≠ 6, a joint that is not revolute of zero pitch, a
    /// chain no family covers (the message names the tests that failed) → invalid_argument.
    ///
    /// ```
    /// use modern_robotics::{AnalyticIkOptions, AnalyticIkSolver, IkForm};
    /// use nalgebra::{DMatrix, Matrix4};
    /// // Six parallel axes: no family covers it.
    /// let s = DMatrix::from_fn(6, 6, |r, c| match r { 2 => 1.0, 4 => c as f64, _ => 0.0 });
    /// let e = AnalyticIkSolver::new(IkForm::Space, &Matrix4::identity(), &s, &[-1.0; 6],
    ///     &[1.0; 6], AnalyticIkOptions::default()).unwrap_err();
    /// assert_eq!(e.category(), "invalid_argument");
    /// ```
    pub fn new(
        form: IkForm,
        m: &Matrix4<f64>,
        screws: &DMatrix<f64>,
        lower: &[f64],
        upper: &[f64],
        options: AnalyticIkOptions,
    ) -> Result<AnalyticIkSolver> {
        const F: &str = "AnalyticIkSolver::new";
        let list = if form == IkForm::Space {
            "Slist"
        } else {
            "Blist"
        };
        let n = crate::checks::check_screw_list(F, list, screws)?;
        for (name, l) in [("lower", lower), ("upper", upper)] {
            crate::checks::entries(F, name, l.len(), n, list, "columns")?;
        }
        check_finite(F, "M", m.as_slice())?;
        check_finite(F, list, screws.as_slice())?;
        check_limits(F, lower, upper)?;
        let tau = options.detection_tolerance;
        if !(tau > 0.0 && tau <= 1e-2) {
            return Err(Error::invalid(
                F,
                format!(
                    "detection_tolerance = {} must be in (0, 1e-2]",
                    crate::checks::fmt_g(tau)
                ),
            ));
        }
        if n != 6 {
            return Err(Error::invalid(
                F,
                format!("the chain has {n} joints; the analytic solver covers 6R arms only"),
            ));
        }
        let home = Rp::of(m);
        let mut axes = Vec::with_capacity(6);
        let mut lines = [Line {
            w: Vector3::zeros(),
            q: Vector3::zeros(),
            v: Vector3::zeros(),
            wn: 1.0,
        }; 6];
        let mut pitch = [0.0; 6];
        for (i, line) in lines.iter_mut().enumerate() {
            let b = screws.fixed_view::<6, 1>(0, i).into_owned();
            let s: Vector6<f64> = if form == IkForm::Body { home.ad(&b) } else { b };
            axes.push(Axis::of(s));
            let (w, v) = (top(&s), bot(&s));
            let wn = norm(w.as_slice());
            if !wn.is_finite() || wn <= 0.0 {
                return Err(Error::invalid(
                    F,
                    format!(
                        "joint {} is not revolute (ω = 0): the analytic solver needs revolute joints of zero pitch",
                        i + 1
                    ),
                ));
            }
            let (wh, vh) = (w / wn, v / wn);
            let q = wh.cross(&vh);
            pitch[i] = wh.dot(&vh);
            *line = Line {
                w: wh,
                q,
                v: -wh.cross(&q),
                wn,
            };
        }
        // Every length of the detection scale-safe (§6 rule 3, as C++'s norm3): a plain
        // `√Σx²` overflows to ∞ for entries ~1e155 (then τ·s = ∞ passes any pitch) and
        // underflows to 0 below ~1e-154 (then distinct axes "meet").
        let scale = lines
            .iter()
            .fold(1f64.max(norm(home.p.as_slice())), |a, l| {
                a.max(norm(l.q.as_slice()))
            });
        for (i, &h) in pitch.iter().enumerate() {
            if h.is_nan() || h.abs() > tau * scale {
                return Err(Error::invalid(
                    F,
                    format!(
                        "joint {} has pitch {} (|ω̂ᵀv| > τ·s = {}): the analytic solver needs revolute joints of zero pitch",
                        i + 1,
                        crate::checks::fmt_g(h),
                        crate::checks::fmt_g(tau * scale)
                    ),
                ));
            }
        }
        let fg = crate::checks::fmt_g;
        let rel = |i: usize, j: usize| relation(&lines[i - 1], &lines[j - 1], tau, scale);
        let describe = |r: Rel| match r {
            Rel::Parallel => "are parallel".to_string(),
            Rel::Apart(d) => format!("are {} apart", fg(d)),
            Rel::Meet(_) => "meet".to_string(),
        };
        // The spherical wrist.
        let (r45, r56) = (rel(4, 5), rel(5, 6));
        let wrist: std::result::Result<Vector3<f64>, String> = match (r45, r56) {
            (Rel::Meet(a), Rel::Meet(b)) => {
                let d = norm((a - b).as_slice());
                if d <= tau * scale {
                    Ok(a)
                } else {
                    Err(format!(
                        "joints 4–6 do not meet in a point (the 4–5 and 5–6 meeting points are {} apart)",
                        fg(d)
                    ))
                }
            }
            (Rel::Meet(_), r) => Err(format!(
                "joints 4–6 do not meet in a point (5–6 {})",
                describe(r)
            )),
            (r, _) => Err(format!(
                "joints 4–6 do not meet in a point (4–5 {})",
                describe(r)
            )),
        };
        let par = |r: Rel| matches!(r, Rel::Parallel);
        let (r12, r23, r34, r24, r25) = (rel(1, 2), rel(2, 3), rel(3, 4), rel(2, 4), rel(2, 5));
        let mut solver = AnalyticIkSolver {
            family: IkFamily::SphericalWristTwoParallel,
            axes,
            lines,
            m: home,
            m_inv: home.inv(),
            scale,
            point: Vector3::zeros(),
            p12: Vector3::zeros(),
            sigma: [1.0; 3],
            turn: lines.map(|l| TWO_PI / l.wn),
            pitch,
            normal_h: normal_to(&lines[1].w),
            h_pw: 0.0,
            normal_6: normal_to(&lines[5].w),
            fits_exactly: false,
            lower: [0.0; 6],
            upper: [0.0; 6],
            options,
        };
        solver.lower.copy_from_slice(lower);
        solver.upper.copy_from_slice(upper);
        // Tested in order; the first that holds is the family.
        let mut why: [Vec<String>; 3] = Default::default();
        if let Err(e) = &wrist {
            why[0].push(e.clone());
            why[1].push(e.clone());
        }
        if !par(r23) {
            why[0].push(format!(
                "joints 2–3 are not parallel (they {})",
                describe(r23)
            ));
        }
        if par(r12) {
            why[0].push("joints 1–2 are parallel".to_string());
        }
        // The deviations the detection measured, relative (docs/SPEC.md §11.3 step 1).
        let dev = |i: usize, j: usize| deviation(&lines[i - 1], &lines[j - 1], scale);
        let pitch_fit = pitch.iter().all(|h| h.abs() <= FIT_EXACT * scale);
        let wrist_fit = || {
            let (_, d45, m45) = dev(4, 5);
            let (_, d56, m56) = dev(5, 6);
            d45 <= FIT_EXACT
                && d56 <= FIT_EXACT
                && norm((m45 - m56).as_slice()) <= FIT_EXACT * scale
        };
        if let Ok(pw) = wrist {
            if why[0].is_empty() {
                solver.family = IkFamily::SphericalWristTwoParallel;
                solver.point = pw;
                solver.h_pw = solver.lines[1].w.dot(&pw);
                solver.fits_exactly = pitch_fit && wrist_fit() && dev(2, 3).0 <= FIT_EXACT;
                return Ok(solver);
            }
            if let Rel::Meet(p12) = r12 {
                solver.family = IkFamily::SphericalWristTwoIntersecting;
                solver.point = pw;
                solver.p12 = p12;
                solver.fits_exactly = pitch_fit && wrist_fit() && dev(1, 2).1 <= FIT_EXACT;
                return Ok(solver);
            }
        }
        if !matches!(r12, Rel::Meet(_)) {
            why[1].push(format!(
                "joints 1–2 do not intersect (they {})",
                describe(r12)
            ));
        }
        if !(par(r23) && par(r34) && par(r24)) {
            why[2].push("joints 2–4 are not parallel".to_string());
        }
        let p56 = match r56 {
            Rel::Meet(p) => Some(p),
            r => {
                why[2].push(format!(
                    "joints 5–6 do not intersect (they {})",
                    describe(r)
                ));
                None
            }
        };
        if par(r12) {
            why[2].push("joints 1–2 are parallel".to_string());
        }
        if par(r25) {
            why[2].push("joints 2 and 5 are parallel".to_string());
        }
        if let (true, Some(p)) = (why[2].is_empty(), p56) {
            solver.family = IkFamily::ThreeParallelTwoIntersecting;
            solver.point = p;
            solver.h_pw = solver.lines[1].w.dot(&p);
            solver.fits_exactly = pitch_fit
                && dev(2, 3).0 <= FIT_EXACT
                && dev(3, 4).0 <= FIT_EXACT
                && dev(2, 4).0 <= FIT_EXACT
                && dev(5, 6).1 <= FIT_EXACT;
            let h = solver.lines[1].w;
            for (k, s) in solver.sigma.iter_mut().enumerate() {
                *s = if solver.lines[k + 1].w.dot(&h) >= 0.0 {
                    1.0
                } else {
                    -1.0
                };
            }
            return Ok(solver);
        }
        let fams = [
            IkFamily::SphericalWristTwoParallel,
            IkFamily::SphericalWristTwoIntersecting,
            IkFamily::ThreeParallelTwoIntersecting,
        ];
        let parts: Vec<String> = fams
            .iter()
            .zip(&why)
            .map(|(f, w)| format!("not {}: {}", f.name(), w.join(" and ")))
            .collect();
        Err(Error::invalid(
            F,
            format!("no analytic family covers the chain ({})", parts.join("; ")),
        ))
    }

    /// A solver for a robot's chain: its `M`, `Slist` and limits (an unbounded side ±∞).
    /// Errors: as [`AnalyticIkSolver::new`].
    pub fn from_robot(
        robot: &crate::Robot,
        options: AnalyticIkOptions,
    ) -> Result<AnalyticIkSolver> {
        let lo: Vec<f64> = robot
            .lower()
            .iter()
            .map(|l| l.unwrap_or(f64::NEG_INFINITY))
            .collect();
        let hi: Vec<f64> = robot
            .upper()
            .iter()
            .map(|u| u.unwrap_or(f64::INFINITY))
            .collect();
        AnalyticIkSolver::new(IkForm::Space, robot.m(), robot.slist(), &lo, &hi, options)
    }

    /// The detected family.
    pub fn family(&self) -> IkFamily {
        self.family
    }

    /// The number of joints, 6.
    pub fn dof(&self) -> usize {
        6
    }

    /// The lower joint limits.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// The upper joint limits.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// The options in force.
    pub fn options(&self) -> &AnalyticIkOptions {
        &self.options
    }

    /// Clears `out` and writes every solution of `T(θ) = t` (at most 8; at least one unless
    /// `query.within_limits_only` drops them, or every branch's arithmetic overflows for a
    /// target beyond ~1e154 (such a branch is dropped, docs/SPEC.md §11.3 step 3): an
    /// unreachable target gives least-squares answers flagged not exact), in the order of
    /// docs/SPEC.md §11.3 or sorted by distance to `query.reference`. Allocates nothing when
    /// `out.capacity() ≥ 8`. On an error `out` is left untouched.
    ///
    /// Errors (function `"AnalyticIkSolver::solve"`): a reference not 6 entries →
    /// dimension_mismatch; a non-finite entry of `t` or the reference, a `t` that is not
    /// rigid (`‖RᵀR − I‖_F > 1e-6`, `det R ≤ 0`, a bottom row off `[0 0 0 1]` by more than
    /// 1e-6) → invalid_argument.
    pub fn solve_into(
        &self,
        t: &Matrix4<f64>,
        query: &AnalyticIkQuery<'_>,
        out: &mut Vec<AnalyticIkSolution>,
    ) -> Result<()> {
        const F: &str = "AnalyticIkSolver::solve";
        if let Some(r) = query.reference {
            if r.len() != 6 {
                return Err(Error::dimension(
                    F,
                    format!(
                        "reference has {} entries but the chain has 6 joints",
                        r.len()
                    ),
                ));
            }
        }
        check_finite(F, "T", t.as_slice())?;
        if let Some(r) = query.reference {
            check_finite(F, "reference", r)?;
        }
        check_rigid(F, t)?;

        let mut free = [0.0; 6];
        if let Some(r) = query.reference {
            for i in 0..6 {
                free[i] = wrap_pi(r[i] * self.lines[i].wn);
            }
        }
        let target = Rp::of(t);
        // The subproblems treat R' as a rotation: a target whose R is off SO(3) by more than
        // rounding (the rigidity test admits 1e-6) is met by no θ, so no branch of it is
        // exact by construction; each is evaluated.
        let trusted = self.fits_exactly
            && (target.r.transpose() * target.r - Matrix3::identity()).norm() <= FIT_EXACT;
        let tm = target.mul(&self.m_inv);
        let mut raw = [([0.0; 6], false, false); ANALYTIC_IK_MAX_SOLUTIONS];
        let mut n_raw = 0usize;
        self.branches(&tm, &free, &mut |b: Branch| {
            if n_raw < ANALYTIC_IK_MAX_SOLUTIONS {
                raw[n_raw] = b;
                n_raw += 1;
            }
        });

        let empty = AnalyticIkSolution {
            theta: [0.0; 6],
            exact: false,
            continuum: false,
            within_limits: false,
        };
        let mut sols = [empty; ANALYTIC_IK_MAX_SOLUTIONS];
        let mut count = 0usize;
        for &(angles, continuum, separated) in &raw[..n_raw] {
            let mut theta = [0.0; 6];
            for i in 0..6 {
                theta[i] = angles[i] / self.lines[i].wn;
            }
            let mut exact = if trusted && separated && !continuum {
                // Exact by construction (docs/SPEC.md §11.3 "Each solution", step 1).
                true
            } else {
                let err = self.check_and_refine(&mut theta, &target);
                self.meets(&err)
            };
            let mut within = true;
            // How far the whole turns of wrapping move the tip: a turn of a joint of pitch h
            // is a translation by 2π·h along its axis (zero for a joint of zero pitch).
            let mut shift = 0.0;
            for i in 0..6 {
                let wn = self.lines[i].wn;
                let base = wrap_pi(theta[i] * wn) / wn;
                let near = query.reference.map_or(base, |r| r[i]);
                let wrapped = wrap_into(base, self.turn[i], self.lower[i], self.upper[i], near);
                shift += ((wrapped - theta[i]) * wn * self.pitch[i]).abs();
                theta[i] = wrapped;
                within &= theta[i] >= self.lower[i] && theta[i] <= self.upper[i];
            }
            // A branch whose arithmetic overflowed (lengths whose squares leave the double
            // range, a target or a chain beyond ~1e154) is dropped: every θ returned is
            // finite (docs/SPEC.md §11.3 step 3).
            if !theta.iter().all(|t| t.is_finite()) {
                continue;
            }
            // The flags are the returned θ's: a wrap that moved a joint of nonzero pitch
            // moved the tip, so the solution is evaluated again where it now is.
            if shift != 0.0 {
                exact = self.meets(&self.error_at(&theta, &target));
            }
            let sol = AnalyticIkSolution {
                theta,
                exact,
                continuum,
                within_limits: within,
            };
            if let Some(k) = sols[..count]
                .iter()
                .position(|s| self.same(&s.theta, &theta))
            {
                sols[k].exact |= exact;
            } else {
                sols[count] = sol;
                count += 1;
            }
        }
        if query.within_limits_only {
            let mut kept = 0;
            for k in 0..count {
                if sols[k].within_limits {
                    sols[kept] = sols[k];
                    kept += 1;
                }
            }
            count = kept;
        }
        if let Some(r) = query.reference {
            let dist = |s: &AnalyticIkSolution| {
                s.theta
                    .iter()
                    .zip(r)
                    .map(|(a, b)| (a - b) * (a - b))
                    .sum::<f64>()
            };
            // A stable insertion sort (no allocation).
            for k in 1..count {
                let mut j = k;
                while j > 0 && dist(&sols[j]) < dist(&sols[j - 1]) {
                    sols.swap(j, j - 1);
                    j -= 1;
                }
            }
        }
        out.clear();
        out.extend_from_slice(&sols[..count]);
        Ok(())
    }

    /// Every solution of `T(θ) = t`, as a new vector; see [`AnalyticIkSolver::solve_into`].
    pub fn solve(
        &self,
        t: &Matrix4<f64>,
        query: &AnalyticIkQuery<'_>,
    ) -> Result<Vec<AnalyticIkSolution>> {
        let mut out = Vec::with_capacity(ANALYTIC_IK_MAX_SOLUTIONS);
        self.solve_into(t, query, &mut out)?;
        Ok(out)
    }

    /// Do two joint vectors agree within 1e-9 modulo a turn in every joint?
    fn same(&self, a: &[f64; 6], b: &[f64; 6]) -> bool {
        (0..6).all(|i| {
            let turn = self.turn[i];
            let d = a[i] - b[i];
            let ad = d.abs();
            // Within half a turn the nearest whole turn is 0: no division needed.
            ad <= 1e-9 || (ad > 0.5 * turn && (d - turn * round_fast(d / turn)).abs() <= 1e-9)
        })
    }

    /// Step 1 of docs/SPEC.md §11.3 "Each solution" for a solution that is not exact by
    /// construction: FK and the KDL error; when its largest component is in
    /// `(1e-12·s, 1e-6·s]`, up to three Gauss–Newton steps on the actual chain (§9's polish),
    /// each kept only if it lowers `½‖e‖²`. Above `1e-6·s` (an unreachable branch) θ is left
    /// as the subproblems gave it. Returns the final KDL error.
    fn check_and_refine(&self, theta: &mut [f64; 6], target: &Rp) -> [f64; 6] {
        let err = self.error_at(theta, target);
        let worst = err.iter().fold(0.0f64, |a, e| a.max(e.abs()));
        if !(worst > 1e-12 * self.scale && worst <= 1e-6 * self.scale) {
            return err;
        }
        self.refine(theta, target)
    }

    /// The KDL error (docs/SPEC.md §9) of `FK(θ)` against the target.
    fn error_at(&self, theta: &[f64; 6], target: &Rp) -> [f64; 6] {
        let tip = crate::chain::product(&self.axes[..], theta).mul(&self.m);
        local_error(&target.r, &target.p, &tip.r, &tip.p)
    }

    /// Every component of an error within `1e-9·s` (the exact flag; NaN never is).
    fn meets(&self, err: &[f64; 6]) -> bool {
        err.iter().all(|e| e.abs() <= 1e-9 * self.scale)
    }

    /// Up to three Gauss–Newton steps on the actual chain (§9's polish) while some error
    /// component exceeds `1e-12·s`, each kept only if it lowers `½‖e‖²`. Returns the final
    /// KDL error.
    fn refine(&self, theta: &mut [f64; 6], target: &Rp) -> [f64; 6] {
        let (rd, pd) = (target.r, target.p);
        let mut jac = [0.0; 36];
        let mut jac_trial = [0.0; 36];
        let mut cur = eval_tip(&self.axes, &self.m, theta, &mut jac, &rd, &pd);
        let mut err = local_error(&rd, &pd, &cur.r, &cur.p);
        for _ in 0..3 {
            if err.iter().all(|e| e.abs() <= 1e-12 * self.scale) {
                break;
            }
            let Some(y) = damped_dual(&jac, &[false; 6], &cur.e, polish_damping(&jac)) else {
                break;
            };
            let mut trial = *theta;
            for (i, t) in trial.iter_mut().enumerate() {
                *t += Vector6::from_column_slice(&jac[6 * i..6 * i + 6]).dot(&y);
            }
            let next = eval_tip(&self.axes, &self.m, &trial, &mut jac_trial, &rd, &pd);
            if next.cost >= cur.cost || next.cost.is_nan() {
                break;
            }
            *theta = trial;
            jac = jac_trial;
            cur = next;
            err = local_error(&rd, &pd, &cur.r, &cur.p);
        }
        err
    }

    /// The branches of the family's equations (docs/SPEC.md §11.3), in the order of the
    /// table, for `T M⁻¹ = tm`; `free` holds the free angles of continua.
    fn branches(&self, tm: &Rp, free: &[f64; 6], emit: &mut dyn FnMut(Branch)) {
        let l = &self.lines;
        let sc = self.scale;
        match self.family {
            IkFamily::SphericalWristTwoParallel => {
                let pw = self.point;
                let pbar = apply(tm, &pw);
                let h = l[1].w;
                let (t1s, n1, c1, s1) =
                    sp4_cs(&-l[0].w, &l[0].q, &h, &pbar, self.h_pw, sc, free[0]);
                for a1 in &t1s[..n1] {
                    // x = e₁⁻¹ p̄ (θ₁'s subproblem ran on −ω̂₁, whose rotation by θ₁ is e₁⁻¹).
                    let e1 = l[0].exp_cs(a1);
                    let x = e1.r.transpose() * (pbar - e1.p);
                    let delta = (x - l[1].q).norm();
                    let (t3s, n3, c3, s3) =
                        sp3_cs(&l[2].w, &l[2].q, &pw, &l[1].q, delta, sc, free[2]);
                    for a3 in &t3s[..n3] {
                        let p3 = rot_about_cs(&l[2].w, &l[2].q, a3, &pw);
                        let (a2, c2, s2) =
                            sp1_cs(&l[1].w, &(p3 - l[1].q), &(x - l[1].q), sc, free[1]);
                        let r123 = e1.r * rot_cs(&l[1].w, &a2) * rot_cs(&l[2].w, a3);
                        self.wrist(
                            tm,
                            &r123,
                            [a1.t, a2.t, a3.t],
                            c1 || c2 || c3,
                            s1 && s2 && s3,
                            free,
                            emit,
                        );
                    }
                }
            }
            IkFamily::SphericalWristTwoIntersecting => {
                let pw = self.point;
                let pbar = apply(tm, &pw);
                let p12 = self.p12;
                let delta = (pbar - p12).norm();
                let (t3s, n3, c3, s3) = sp3_cs(&l[2].w, &l[2].q, &pw, &p12, delta, sc, free[2]);
                for a3 in &t3s[..n3] {
                    let e3 = l[2].exp_cs(a3);
                    let p3 = apply(&e3, &pw);
                    let (pairs, n12, c12, s12) = sp2_cs(
                        &l[0].w,
                        &l[1].w,
                        &(p3 - p12),
                        &(pbar - p12),
                        sc,
                        free[0],
                        free[1],
                    );
                    for [a1, a2] in &pairs[..n12] {
                        let r123 = rot_cs(&l[0].w, a1) * rot_cs(&l[1].w, a2) * e3.r;
                        self.wrist(
                            tm,
                            &r123,
                            [a1.t, a2.t, a3.t],
                            c3 || c12,
                            s3 && s12,
                            free,
                            emit,
                        );
                    }
                }
            }
            IkFamily::ThreeParallelTwoIntersecting => {
                let h = l[1].w;
                let p56 = self.point;
                let (rp, [s2, s3, s4]) = (tm.r, self.sigma);
                let zero = Vector3::zeros();
                let (t1s, n1, c1, q1) = sp4_cs(
                    &-l[0].w,
                    &l[0].q,
                    &h,
                    &apply(tm, &p56),
                    self.h_pw,
                    sc,
                    free[0],
                );
                let rpw6 = rp * l[5].w;
                let rpt = rp.transpose();
                let x = self.normal_h;
                let c4 = l[3].q;
                for a1 in &t1s[..n1] {
                    let e1 = l[0].exp_cs(a1);
                    let r1 = e1.r;
                    let r1t = r1.transpose();
                    let d5 = h.dot(&(r1t * rpw6));
                    let (t5s, n5, c5, q5) = sp4_cs(&l[4].w, &zero, &h, &l[5].w, d5, 1.0, free[4]);
                    let u6 = rpt * (r1 * h);
                    // e₁⁻¹ T M⁻¹ applied to a point y is R₁ᵀ(R'y + p' − p₁).
                    let p1d = tm.p - e1.p;
                    let r1rp = r1t * rp;
                    for a5 in &t5s[..n5] {
                        let e5 = l[4].exp_cs(a5);
                        let r5t = e5.r.transpose();
                        let (a6, c6, q6) = sp1_cs(&l[5].w, &u6, &(r5t * h), 1.0, free[5]);
                        let e6 = l[5].exp_cs(&a6);
                        let r6t = e6.r.transpose();
                        // R_ψ x = R₁ᵀR'R₆ᵀR₅ᵀ x.
                        let (psi, _, qpsi) = sp1_raw(&h, &x, &(r1rp * (r6t * (r5t * x))), 1.0, 0.0);
                        // G c₄ = e₁⁻¹ T M⁻¹ e₆⁻¹ e₅⁻¹ c₄.
                        let y5 = r5t * (c4 - e5.p);
                        let gc4 = r1t * (rp * (r6t * (y5 - e6.p)) + p1d);
                        let delta = (gc4 - l[1].q).norm();
                        let (t3s, n3, c3, q3) =
                            sp3_cs(&l[2].w, &l[2].q, &c4, &l[1].q, delta, sc, free[2]);
                        let sep = q1 && q5 && q6 && qpsi && q3;
                        for a3 in &t3s[..n3] {
                            let p3 = rot_about_cs(&l[2].w, &l[2].q, a3, &c4);
                            let (t2, c2, q2) =
                                sp1_raw(&l[1].w, &(p3 - l[1].q), &(gc4 - l[1].q), sc, free[1]);
                            let t4 = wrap_pi(s4 * (psi - s2 * t2 - s3 * a3.t));
                            emit((
                                [a1.t, t2, a3.t, t4, a5.t, a6.t],
                                c1 || c5 || c6 || c3 || c2,
                                sep && q2,
                            ));
                        }
                    }
                }
            }
        }
    }

    /// The spherical wrist: `R_w = (R₁R₂R₃)ᵀR'`, `(θ₄, θ₅)` by subproblem 2 on
    /// `R₄R₅ω̂₆ = R_w ω̂₆`, θ₆ by subproblem 1.
    #[allow(clippy::too_many_arguments)]
    fn wrist(
        &self,
        tm: &Rp,
        r123: &Matrix3<f64>,
        t123: [f64; 3],
        continuum: bool,
        sep: bool,
        free: &[f64; 6],
        emit: &mut dyn FnMut(Branch),
    ) {
        let l = &self.lines;
        let rw = r123.transpose() * tm.r;
        let w6 = l[5].w;
        let (pairs, n45, c45, s45) =
            sp2_cs(&l[3].w, &l[4].w, &w6, &(rw * w6), 1.0, free[3], free[4]);
        let x = self.normal_6;
        let rwx = rw * x;
        for [a4, a5] in &pairs[..n45] {
            // R₅ᵀR₄ᵀ R_w x.
            let v = rot_apply(&l[4].w, a5, -1.0, &rot_apply(&l[3].w, a4, -1.0, &rwx));
            let (t6, c6, s6) = sp1_raw(&w6, &x, &v, 1.0, free[5]);
            emit((
                [t123[0], t123[1], t123[2], a4.t, a5.t, t6],
                continuum || c45 || c6,
                sep && s45 && s6,
            ));
        }
    }
}

/// `theta` moved by whole turns into `[lo, hi]` when a turn does it: the admissible value
/// nearest `near` (ties: the smaller); `theta` itself when no turn lands inside.
fn wrap_into(theta: f64, turn: f64, lo: f64, hi: f64, near: f64) -> f64 {
    if near == theta && theta >= lo && theta <= hi {
        // Already admissible and nearest itself (what the search below would return).
        return theta;
    }
    let kmin = ceil_fast((lo - theta) / turn);
    let kmax = floor_fast((hi - theta) / turn);
    if kmin.is_nan() || kmax.is_nan() || kmin > kmax {
        return theta;
    }
    let k = (near - theta) / turn;
    let (a, b) = (
        floor_fast(k).clamp(kmin, kmax),
        ceil_fast(k).clamp(kmin, kmax),
    );
    let (va, vb) = (theta + a * turn, theta + b * turn);
    let (da, db) = ((va - near).abs(), (vb - near).abs());
    let v = if db < da || (db == da && vb < va) {
        vb
    } else {
        va
    };
    // Rounding can put `theta + k·turn` a hair outside a bound it should meet.
    if v < lo || v > hi {
        if theta >= lo && theta <= hi {
            theta
        } else {
            v.clamp(lo, hi)
        }
    } else {
        v
    }
}

/// One-shot analytic IK in the space form, no limits: every solution of `T(θ) = t` for the
/// chain `(M, Slist)` (builds an [`AnalyticIkSolver`], so it allocates). The textbook-style
/// name is `IKinAnalytic`.
///
/// Errors (function `"IKinAnalytic"`): as [`AnalyticIkSolver::new`] and
/// [`AnalyticIkSolver::solve_into`].
///
/// ```
/// use modern_robotics::{fkin_space, IKinAnalytic};
/// use nalgebra::{DMatrix, DVector, Matrix4};
/// let (w1, w2, l1, l2, h1, h2) = (0.109, 0.082, 0.425, 0.392, 0.089, 0.095);
/// let m = Matrix4::new(-1.0, 0.0, 0.0, l1 + l2, 0.0, 0.0, 1.0, w1 + w2,
///                      0.0, 1.0, 0.0, h1 - h2, 0.0, 0.0, 0.0, 1.0);
/// #[rustfmt::skip]
/// let s = DMatrix::from_column_slice(6, 6, &[
///     0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
///     0.0, 1.0, 0.0, -h1, 0.0, 0.0,
///     0.0, 1.0, 0.0, -h1, 0.0, l1,
///     0.0, 1.0, 0.0, -h1, 0.0, l1 + l2,
///     0.0, 0.0, -1.0, -w1, l1 + l2, 0.0,
///     0.0, 1.0, 0.0, h2 - h1, 0.0, l1 + l2,
/// ]);
/// let t = fkin_space(&m, &s, &DVector::from_row_slice(&[0.1, -0.7, 1.2, 0.4, -0.8, 1.5]))
///     .unwrap();
/// let sols = IKinAnalytic(&s, &m, &t).unwrap();
/// for sol in &sols {
///     let back = fkin_space(&m, &s, &DVector::from_row_slice(&sol.theta)).unwrap();
///     assert!((back - t).amax() < 1e-9);
/// }
/// ```
#[doc(alias = "IKinAnalytic")]
pub fn ikin_analytic(
    slist: &DMatrix<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
) -> Result<Vec<AnalyticIkSolution>> {
    const F: &str = "IKinAnalytic";
    let rename = |e: Error| match e.category() {
        "dimension_mismatch" => Error::dimension(F, e.message()),
        _ => Error::invalid(F, e.message()),
    };
    let n = slist.ncols();
    let lo = vec![f64::NEG_INFINITY; n];
    let hi = vec![f64::INFINITY; n];
    AnalyticIkSolver::new(
        IkForm::Space,
        m,
        slist,
        &lo,
        &hi,
        AnalyticIkOptions::default(),
    )
    .map_err(rename)?
    .solve(t, &AnalyticIkQuery::default())
    .map_err(rename)
}

/// Textbook-style name of the analytic solver.
pub mod textbook {
    pub use super::ikin_analytic as IKinAnalytic;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_pi_is_half_open() {
        assert_eq!(wrap_pi(PI), PI);
        assert_eq!(wrap_pi(-PI), PI);
        assert!((wrap_pi(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_pi(-3.5 * PI) - 0.5 * PI).abs() < 1e-12);
        assert_eq!(wrap_pi(0.25), 0.25);
        for k in -50..50 {
            let x = k as f64 * 0.37;
            let w = wrap_pi(x);
            assert!(w > -PI && w <= PI);
            assert!(((x - w) / TWO_PI - ((x - w) / TWO_PI).round()).abs() < 1e-9);
        }
    }

    #[test]
    fn wrap_into_picks_the_nearest_admissible_turn() {
        let t = TWO_PI;
        // Inside already, no reference: unchanged.
        assert_eq!(wrap_into(0.5, t, -10.0, 10.0, 0.5), 0.5);
        // Towards a reference two turns up.
        assert!((wrap_into(0.5, t, -20.0, 20.0, 0.5 + 2.0 * t) - (0.5 + 2.0 * t)).abs() < 1e-12);
        // Outside: moved in.
        assert!((wrap_into(-1.0, t, 0.0, t, -1.0) - (t - 1.0)).abs() < 1e-12);
        // No turn lands inside: unchanged.
        assert_eq!(wrap_into(1.0, t, 2.0, 2.5, 1.0), 1.0);
        // Unbounded.
        assert_eq!(
            wrap_into(1.0, t, f64::NEG_INFINITY, f64::INFINITY, 1.0),
            1.0
        );
        // A tie: the smaller.
        assert!((wrap_into(0.0, t, -10.0, 10.0, PI) - 0.0).abs() < 1e-12);
        // A non-unit screw: a turn of π.
        assert_eq!(wrap_into(1.0, PI, -0.5, 2.0, 1.0), 1.0);
        assert!((wrap_into(-2.0, PI, -0.5, 2.0, -2.0) - (PI - 2.0)).abs() < 1e-12);
    }

    #[test]
    fn relations_of_axes() {
        let line = |w: Vector3<f64>, q: Vector3<f64>| Line {
            w,
            q,
            v: -w.cross(&q),
            wn: 1.0,
        };
        let a = line(Vector3::z(), Vector3::zeros());
        assert!(matches!(
            relation(&a, &line(Vector3::z(), Vector3::x()), 1e-6, 1.0),
            Rel::Parallel
        ));
        match relation(
            &a,
            &line(Vector3::x(), Vector3::new(0.0, 0.0, 2.0)),
            1e-6,
            1.0,
        ) {
            Rel::Meet(p) => assert!((p - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-12),
            r => panic!("{r:?}"),
        }
        match relation(
            &a,
            &line(Vector3::x(), Vector3::new(0.0, 0.3, 2.0)),
            1e-6,
            1.0,
        ) {
            Rel::Apart(d) => assert!((d - 0.3).abs() < 1e-12),
            r => panic!("{r:?}"),
        }
    }

    #[test]
    fn continua_take_the_free_angle() {
        let z = Vector3::z();
        let (t, c, _) = sp1_raw(&z, &z, &z, 1.0, 0.7);
        assert!(c && t == 0.7);
        let (t, n, c, _) = sp4_raw(&z, &Vector3::zeros(), &z, &Vector3::x(), 0.0, 1.0, -0.4);
        assert!(c && n == 1 && t[0] == -0.4);
        let (t, n, c, _) = sp3_raw(
            &z,
            &Vector3::zeros(),
            &Vector3::x(),
            &Vector3::zeros(),
            1.0,
            1.0,
            4.0,
        );
        assert!(c && n == 1 && (t[0] - wrap_pi(4.0)).abs() < 1e-15);
        let (p, n, c, _) = sp2_raw(&z, &Vector3::y(), &Vector3::x(), &z, 1.0, 0.3, 0.0);
        assert!(c && n == 1 && p[0][0] == 0.3);
    }

    /// The UR5 of the integration tests (Modern Robotics Example 4.5), written down once.
    #[allow(dead_code)]
    mod ur5 {
        include!("../tests/common/ur5.rs");
    }

    /// The UR5 with joint 2's screw scaled by 2 (a turn of π).
    fn ur5_scaled() -> AnalyticIkSolver {
        let (m, mut s) = ur5::ur5();
        for r in 0..6 {
            s[(r, 1)] *= 2.0;
        }
        let (lo, hi) = ([f64::NEG_INFINITY; 6], [f64::INFINITY; 6]);
        AnalyticIkSolver::new(
            IkForm::Space,
            &m,
            &s,
            &lo,
            &hi,
            AnalyticIkOptions::default(),
        )
        .unwrap()
    }

    #[test]
    fn duplicates_agree_modulo_each_joints_turn() {
        let ik = ur5_scaled();
        let a = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
        let mut b = a;
        b[0] += TWO_PI;
        b[1] += PI; // joint 2's turn is π
        b[5] -= 2.0 * TWO_PI;
        b[3] += 5e-10;
        assert!(ik.same(&a, &b));
        b[3] += 2e-9;
        assert!(!ik.same(&a, &b));
        let mut c = a;
        c[2] += PI; // a half turn of a unit joint is another solution
        assert!(!ik.same(&a, &c));
        assert_eq!(ik.lines[1].wn, 2.0);
    }

    #[test]
    fn unreachable_branches_are_returned_unrefined() {
        // docs/SPEC.md §11.3 "Each solution", step 1: an error component above 1e-6·s is an
        // unreachable branch, returned as the subproblems gave it.
        let ik = ur5_scaled();
        assert!(ik.fits_exactly);
        let mut far = Matrix4::identity();
        far[(0, 3)] = 5.0;
        let sols = ik.solve(&far, &AnalyticIkQuery::default()).unwrap();
        let tm = Rp::of(&far).mul(&ik.m_inv);
        let mut raw = Vec::new();
        ik.branches(&tm, &[0.0; 6], &mut |b: Branch| raw.push(b));
        assert!(!sols.is_empty() && sols.len() <= raw.len());
        for sol in &sols {
            assert!(!sol.exact);
            let hit = raw.iter().any(|(angles, _, sep)| {
                let mut theta = [0.0; 6];
                for i in 0..6 {
                    theta[i] = angles[i] / ik.lines[i].wn;
                }
                !sep && ik.same(&sol.theta, &theta)
            });
            assert!(hit, "{sol:?} is not a branch as the subproblems gave it");
        }
    }

    #[test]
    fn fast_rounding_matches_libm() {
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            0.49999999999999994,
            -0.49999999999999994,
            1e15 + 0.5,
            -1e15 - 0.5,
            4503599627370495.5,
            4503599627370496.0,
            9.1e18,
            -9.3e18,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
        ];
        for k in -2000..2000 {
            xs.push(k as f64 * 0.37);
            xs.push(k as f64 * 0.25);
        }
        for &x in &xs {
            assert_eq!(floor_fast(x).to_bits(), x.floor().to_bits(), "floor {x}");
            assert_eq!(ceil_fast(x).to_bits(), x.ceil().to_bits(), "ceil {x}");
            assert_eq!(round_fast(x).to_bits(), x.round().to_bits(), "round {x}");
        }
        assert!(floor_fast(f64::NAN).is_nan() && ceil_fast(f64::NAN).is_nan());
        assert!(round_fast(f64::NAN).is_nan());
    }

    #[test]
    fn solver_is_send_and_sync() {
        fn check<T: Send + Sync + Clone>() {}
        check::<AnalyticIkSolver>();
    }

    #[test]
    fn normals_are_unit_and_normal() {
        for w in [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            Vector3::new(0.3, -0.5, 0.8),
        ] {
            let w = w.normalize();
            let n = normal_to(&w);
            assert!((n.norm() - 1.0).abs() < 1e-15 && n.dot(&w).abs() < 1e-15);
        }
    }
}
