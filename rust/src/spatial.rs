//! The spatial layer shared by every chapter (crate-private): one rigid-transform type,
//! one screw exponential, one logarithm, the `ad` products, spatial inertias, and scale-safe norms.
//!
//! * [`Rp`]: a rigid transform `T = [R p; 0 1]` kept as `(R, p)` (Eq. 3.62), with its
//!   product, inverse, and its action on twists (`[Ad_T]`, `[Ad_{T⁻¹}]`, Definition 3.20),
//!   wrenches (`[Ad_T]ᵀ`, `[Ad_{T⁻¹}]ᵀ`) and inertias (the congruence `[Ad]ᵀ 𝒢 [Ad]`),
//!   never forming a 4×4 or 6×6 matrix.
//! * [`exp_unit`]: the exponential `e^{[S]φ}` of a screw with a unit (or zero) angular part
//!   (Eqs. 3.51 and 3.88). Every exponential of the crate (`MatrixExp3`, `MatrixExp6`, the
//!   joints of FK, the Jacobians, the dynamics and `Model`) is this one, through [`Screw`]
//!   or [`exp_twist`].
//! * [`log3_parts`], [`log6_parts`]: the one SO(3) logarithm (Eqs. 3.58–3.61) and its
//!   SE(3) form (Algorithm of §3.3.3.2): `MatrixLog3`, `MatrixLog6`, the inverse
//!   kinematics' error twists (the reference-shaped `IKinBody`/`IKinSpace` and the robust
//!   `IkSolver`), `DistanceTo*` and the trajectories all take their logarithms here.
//! * [`ad_mul`], [`ad_tr_mul`]: `[ad_V] X` and `[ad_V]ᵀ F` (Eq. 8.38).
//! * [`Inertia`]: a spatial inertia, as the ten numbers of a rigid body when it has that
//!   form, a symmetric 6×6 otherwise (always the symmetric part of what the caller gave).
//! * [`norm`], [`norm_sq_is_safe`]: Euclidean norms that neither overflow nor underflow.

use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};

// ---------------------------------------------------------------------------------------
// Scale-safe norms.
// ---------------------------------------------------------------------------------------

/// Sums of squares in this range are computed without harmful overflow or underflow: the
/// plain `√(Σxᵢ²)` is then accurate (a component whose square underflows contributes less
/// than 1e-18 of the sum).
const SAFE_SQ: core::ops::RangeInclusive<f64> = 1e-290..=1e290;

/// Are all of `x` finite? Branch-free: `Σ 0·xᵢ` is 0 for finite entries and NaN as soon as
/// one is NaN or infinite.
#[inline(always)]
pub(crate) fn all_finite(x: &[f64]) -> bool {
    x.iter().fold(0.0, |a, &e| a + 0.0 * e) == 0.0
}

/// `max |xᵢ|`, NaN if any entry is NaN.
#[inline]
pub(crate) fn amax(x: &[f64]) -> f64 {
    let mut a = 0.0f64;
    for &e in x {
        if e.is_nan() {
            return f64::NAN;
        }
        a = a.max(e.abs());
    }
    a
}

/// `max |xᵢ|` for the singularity test of the ABA, four lanes at a time (the compiler
/// vectorises it). A NaN entry may or may not be seen: the test does not depend on it, since
/// the pivot is then NaN and never counts as singular.
#[inline(always)]
pub(crate) fn amax_lanes(g: &Matrix6<f64>) -> f64 {
    let mut m = [0.0f64; 4];
    for c in g.as_slice().chunks_exact(4) {
        for k in 0..4 {
            let x = c[k].abs();
            m[k] = if x > m[k] { x } else { m[k] };
        }
    }
    let a = if m[0] > m[1] { m[0] } else { m[1] };
    let b = if m[2] > m[3] { m[2] } else { m[3] };
    if a > b {
        a
    } else {
        b
    }
}

/// Is the plain sum of squares `n2` safe to take the square root of (see [`SAFE_SQ`])?
#[inline(always)]
pub(crate) fn norm_sq_is_safe(n2: f64) -> bool {
    SAFE_SQ.contains(&n2)
}

/// The Euclidean norm `‖x‖` without overflow or underflow: `√(Σxᵢ²)` when that is safe,
/// else `a·√(Σ(xᵢ/a)²)` with `a = max|xᵢ|` (`docs/SPEC.md` §6 rule 3). NaN if an entry is
/// NaN, ∞ if one is infinite and none is NaN.
#[inline]
pub(crate) fn norm(x: &[f64]) -> f64 {
    let n2: f64 = x.iter().map(|e| e * e).sum();
    if norm_sq_is_safe(n2) {
        return n2.sqrt();
    }
    let a = amax(x);
    if a == 0.0 || !a.is_finite() {
        return a;
    }
    let s: f64 = x.iter().map(|e| (e / a) * (e / a)).sum();
    a * s.sqrt()
}

/// `x / ‖x‖` into `out` (same length), scale-safe; returns `false` (leaving `out` alone)
/// when `‖x‖ = 0`. Where the plain sum of squares is safe this is `x / √(Σxᵢ²)` exactly;
/// otherwise `x` is first divided by `max|xᵢ|`, so `[1e308, 1e308]` and `[3e-320, 4e-320]`
/// normalise like `[1, 1]` and `[3, 4]`. A non-finite entry gives NaN/∞ arithmetic.
#[inline]
pub(crate) fn unit(x: &[f64], out: &mut [f64]) -> bool {
    let n2: f64 = x.iter().map(|e| e * e).sum();
    if norm_sq_is_safe(n2) {
        let n = n2.sqrt();
        for (o, e) in out.iter_mut().zip(x) {
            *o = e / n;
        }
        return true;
    }
    let a = amax(x);
    if a == 0.0 {
        return false;
    }
    if !a.is_finite() {
        // An infinity (or a NaN): the norm, and so every entry of the unit vector, depends
        // on it, and every entry is NaN (docs/SPEC.md §6 rule 6).
        out.iter_mut().for_each(|o| *o = f64::NAN);
        return true;
    }
    let s: f64 = x.iter().map(|e| (e / a) * (e / a)).sum();
    let n = s.sqrt();
    for (o, e) in out.iter_mut().zip(x) {
        *o = (e / a) / n;
    }
    true
}

// ---------------------------------------------------------------------------------------
// Small fixed-size helpers.
// ---------------------------------------------------------------------------------------

/// The angular part `(x₀, x₁, x₂)` of a twist or the moment of a wrench.
#[inline(always)]
pub(crate) fn top(v: &Vector6<f64>) -> Vector3<f64> {
    Vector3::new(v[0], v[1], v[2])
}

/// The linear part `(x₃, x₄, x₅)`.
#[inline(always)]
pub(crate) fn bot(v: &Vector6<f64>) -> Vector3<f64> {
    Vector3::new(v[3], v[4], v[5])
}

/// `(a, b)` as one 6-vector.
#[inline(always)]
pub(crate) fn join(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a[0], a[1], a[2], b[0], b[1], b[2])
}

/// `[w]`, the skew-symmetric matrix of `w` (Eq. 3.30).
#[inline(always)]
pub(crate) fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0)
}

/// `[ad_V] X` (Eq. 8.38) without forming the 6×6 matrix.
#[inline(always)]
pub(crate) fn ad_mul(v: &Vector6<f64>, x: &Vector6<f64>) -> Vector6<f64> {
    let (w, u, xw, xv) = (top(v), bot(v), top(x), bot(x));
    join(&w.cross(&xw), &(u.cross(&xw) + w.cross(&xv)))
}

/// `[ad_V]ᵀ F` without forming the 6×6 matrix.
#[inline(always)]
pub(crate) fn ad_tr_mul(v: &Vector6<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let (w, u, m, fl) = (top(v), bot(v), top(f), bot(f));
    join(&(-(w.cross(&m) + u.cross(&fl))), &(-w.cross(&fl)))
}

/// `[p] M`, column by column as cross products.
#[inline(always)]
fn cross_mat(p: &Vector3<f64>, m: &Matrix3<f64>) -> Matrix3<f64> {
    let (x, y, z) = (p[0], p[1], p[2]);
    Matrix3::new(
        y * m[(2, 0)] - z * m[(1, 0)],
        y * m[(2, 1)] - z * m[(1, 1)],
        y * m[(2, 2)] - z * m[(1, 2)],
        z * m[(0, 0)] - x * m[(2, 0)],
        z * m[(0, 1)] - x * m[(2, 1)],
        z * m[(0, 2)] - x * m[(2, 2)],
        x * m[(1, 0)] - y * m[(0, 0)],
        x * m[(1, 1)] - y * m[(0, 1)],
        x * m[(1, 2)] - y * m[(0, 2)],
    )
}

/// `A B`, written out (the generic product costs twice the instructions).
#[inline(always)]
fn mul3(a: &Matrix3<f64>, b: &Matrix3<f64>) -> Matrix3<f64> {
    let (a, b) = (a.as_slice(), b.as_slice());
    let mut c = [0.0; 9];
    for j in 0..3 {
        for i in 0..3 {
            c[i + 3 * j] = a[i] * b[3 * j] + a[i + 3] * b[1 + 3 * j] + a[i + 6] * b[2 + 3 * j];
        }
    }
    Matrix3::from_column_slice(&c)
}

/// `A Bᵀ`, written out.
#[inline(always)]
fn mul3_tr(a: &Matrix3<f64>, b: &Matrix3<f64>) -> Matrix3<f64> {
    let (a, b) = (a.as_slice(), b.as_slice());
    let mut c = [0.0; 9];
    for j in 0..3 {
        for i in 0..3 {
            c[i + 3 * j] = a[i] * b[j] + a[i + 3] * b[j + 3] + a[i + 6] * b[j + 6];
        }
    }
    Matrix3::from_column_slice(&c)
}

/// `R S Rᵀ` for a symmetric `S`, computing only the upper triangle of the product.
#[inline(always)]
fn rot_sym(r: &Matrix3<f64>, s: &Matrix3<f64>) -> Matrix3<f64> {
    let x = mul3(r, s);
    let e =
        |i: usize, j: usize| x[(i, 0)] * r[(j, 0)] + x[(i, 1)] * r[(j, 1)] + x[(i, 2)] * r[(j, 2)];
    let (m00, m01, m02, m11, m12, m22) = (e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2));
    Matrix3::new(m00, m01, m02, m01, m11, m12, m02, m12, m22)
}

// ---------------------------------------------------------------------------------------
// The rigid transform.
// ---------------------------------------------------------------------------------------

/// A rigid transform `T = [R p; 0 1]` kept as its rotation and position (Eq. 3.62), so
/// products and adjoints cost 3×3 work instead of 4×4 or 6×6 work.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rp {
    /// The rotation block `R`.
    pub(crate) r: Matrix3<f64>,
    /// The position column `p`.
    pub(crate) p: Vector3<f64>,
}

impl Rp {
    /// The identity transform.
    pub(crate) const IDENTITY: Rp = Rp {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vector3::new(0.0, 0.0, 0.0),
    };

    /// The rotation and position of a 4×4 transform, as `TransToRp` reads them (its bottom
    /// row is not read).
    #[inline(always)]
    pub(crate) fn of(t: &Matrix4<f64>) -> Rp {
        Rp {
            r: t.fixed_view::<3, 3>(0, 0).into_owned(),
            p: Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]),
        }
    }

    /// The 4×4 homogeneous matrix `[R p; 0 1]`.
    #[inline(always)]
    pub(crate) fn matrix(&self) -> Matrix4<f64> {
        let mut out = Matrix4::identity();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.r);
        out.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.p);
        out
    }

    /// The product `self · o = (R Rₒ, R pₒ + p)`.
    #[inline(always)]
    pub(crate) fn mul(&self, o: &Rp) -> Rp {
        Rp {
            r: mul3(&self.r, &o.r),
            p: self.r * o.p + self.p,
        }
    }

    /// The inverse `(Rᵀ, −Rᵀp)` (Eq. 3.64).
    #[inline(always)]
    pub(crate) fn inv(&self) -> Rp {
        let rt = self.r.transpose();
        Rp {
            r: rt,
            p: -(rt * self.p),
        }
    }

    /// `[Ad_T] V = (Rω, p × Rω + Rv)` for a twist `V = (ω, v)` (Definition 3.20).
    #[inline(always)]
    pub(crate) fn ad(&self, v: &Vector6<f64>) -> Vector6<f64> {
        let w = self.r * top(v);
        join(&w, &(self.p.cross(&w) + self.r * bot(v)))
    }

    /// `[Ad_{T⁻¹}] V = (Rᵀω, Rᵀ(v − p × ω))`.
    #[inline(always)]
    pub(crate) fn inv_ad(&self, v: &Vector6<f64>) -> Vector6<f64> {
        let w = top(v);
        join(
            &self.r.tr_mul(&w),
            &self.r.tr_mul(&(bot(v) - self.p.cross(&w))),
        )
    }

    /// `[Ad_{T⁻¹}]ᵀ F = (Rm + p × Rf, Rf)`.
    #[inline(always)]
    pub(crate) fn inv_ad_tr(&self, f: &Vector6<f64>) -> Vector6<f64> {
        let rf = self.r * bot(f);
        join(&(self.r * top(f) + self.p.cross(&rf)), &rf)
    }

    /// `[Ad_{T⁻¹}]ᵀ 𝒢 [Ad_{T⁻¹}]` for a symmetric 6×6 `𝒢 = [A B; Bᵀ C]` (an inertia moved
    /// from the child frame to the parent frame, `T` the parent-from-child transform), by
    /// 3×3 blocks: `[Ad_{T⁻¹}] = diag(Rᵀ, Rᵀ)·[I 0; −P I]` with `P = [p]`, so the rotation
    /// gives `A₁ = RARᵀ`, `B₁ = RBRᵀ`, `C₁ = RCRᵀ`, and the translation
    /// `A′ = A₁ + PB₁ᵀ + (PB₁ᵀ)ᵀ − PC₁P`, `B′ = B₁ + PC₁`, `C′ = C₁`. The result is exactly
    /// symmetric.
    #[inline(always)]
    pub(crate) fn inv_congruence(&self, g: &Matrix6<f64>) -> Matrix6<f64> {
        let a: Matrix3<f64> = g.fixed_view::<3, 3>(0, 0).into_owned();
        let b: Matrix3<f64> = g.fixed_view::<3, 3>(0, 3).into_owned();
        let c: Matrix3<f64> = g.fixed_view::<3, 3>(3, 3).into_owned();
        let r = &self.r;
        let a1 = rot_sym(r, &a);
        let b1 = mul3_tr(&mul3(r, &b), r);
        let c1 = rot_sym(r, &c);
        let d = cross_mat(&self.p, &c1);
        let e = cross_mat(&self.p, &b1.transpose());
        let pcp = cross_mat(&self.p, &d.transpose());
        let mut a2 = a1 + e + e.transpose() + pcp;
        a2[(1, 0)] = a2[(0, 1)];
        a2[(2, 0)] = a2[(0, 2)];
        a2[(2, 1)] = a2[(1, 2)];
        let b2 = b1 + d;
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a2);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&b2);
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&b2.transpose());
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&c1);
        out
    }
}

// ---------------------------------------------------------------------------------------
// The screw exponential.
// ---------------------------------------------------------------------------------------

/// `I + sin φ [ω̂] + (1 − cos φ)[ω̂]²` (Rodrigues, Eq. 3.51) from `s = sin φ` and
/// `omc = 1 − cos φ`, with `[ω̂]² = ω̂ω̂ᵀ − n2·I`.
#[inline(always)]
fn rodrigues(om: &Vector3<f64>, n2: f64, s: f64, omc: f64) -> Matrix3<f64> {
    let (x, y, z) = (om[0], om[1], om[2]);
    let (oxy, oxz, oyz) = (omc * x * y, omc * x * z, omc * y * z);
    let (sx, sy, sz) = (s * x, s * y, s * z);
    Matrix3::new(
        1.0 + omc * (x * x - n2),
        oxy - sz,
        oxz + sy,
        oxy + sz,
        1.0 + omc * (y * y - n2),
        oyz - sx,
        oxz - sy,
        oyz + sx,
        1.0 + omc * (z * z - n2),
    )
}

/// `e^{[S]φ}` for a screw `S = (ω̂, v)` whose angular part is a unit vector or zero
/// (Eqs. 3.51 and 3.88): `R = I + sin φ [ω̂] + (1 − cos φ)[ω̂]²`,
/// `p = φ v + (1 − cos φ)[ω̂]v + (φ − sin φ)[ω̂]²v` (evaluated without cancellation, below). `n2` is `‖ω̂‖²` (1, or 0 for a
/// prismatic screw, where the formula gives `(I, φv)`), so that `[ω̂]² = ω̂ω̂ᵀ − n2·I`.
///
/// `sin φ` and `1 − cos φ = 2 sin²(φ/2)` come from one `sin_cos(φ/2)` (no cancellation),
/// so small angles keep full relative accuracy; and since the axis has unit length, every
/// finite φ (1e160 included) gives a finite rotation.
#[inline(always)]
pub(crate) fn exp_unit(om: &Vector3<f64>, n2: f64, v: &Vector3<f64>, phi: f64) -> Rp {
    let (sh, ch) = (0.5 * phi).sin_cos();
    let s = 2.0 * sh * ch;
    let omc = 2.0 * sh * sh;
    let r = rodrigues(om, n2, s, omc);
    // Eq. 3.88 with `[ω̂]²v = ω̂(ω̂·v) − n2·v`: `p = (φ(1 − n2) + n2 sin φ) v + (1 − cos φ)[ω̂]v
    // + (φ − sin φ)(ω̂·v) ω̂`. The two φ-sized terms `φv` and `−(φ − sin φ)v` of the textbook
    // form cancel for a revolute joint (ω̂·v = 0) and left an error of φ·ε (2e-10 at
    // φ = 1e6); here they never meet: for n2 = 1 the coefficient of v is sin φ exactly.
    let kv = om.cross(v);
    Rp {
        r,
        p: v * (phi * (1.0 - n2) + n2 * s) + kv * omc + om * (om.dot(v) * (phi - s)),
    }
}

/// `e^{[S]θ}` for a screw `S = (w ω̂, v)` (unit `ω̂`, `w > 0`) whose `v/w` overflows: a
/// rotation part so small next to `v` that [`exp_unit`]'s `v̂ = v/w` is infinite and
/// `v̂ φ` would be `∞ · small` (NaN). With `φ = wθ`, Eq. 3.88 divided through by `w`
/// (`1/w = θ/φ`) is
/// `p = θ (v + ((1 − cos φ)/φ) [ω̂]v + ((φ − sin φ)/φ) [ω̂]²v)`, the rotation Rodrigues'
/// formula on `ω̂` as in [`exp_unit`]. `(1 − cos φ)/φ = sin(φ/2) · sin(φ/2)/(φ/2)` (no
/// cancellation, no underflow of φ²) and `(φ − sin φ)/φ` by its Taylor series below
/// φ = 1e-2; both are 0 at φ = 0 (the identity with `p = θv = 0`). Here `φ < 1` wherever
/// `p` is representable, and every term is a bounded multiple of `v`, so a finite θ gives a
/// finite answer unless `p` itself overflows (then ±∞, never NaN).
#[inline(never)]
#[cold]
fn exp_near_prismatic(om: &Vector3<f64>, n2: f64, v: &Vector3<f64>, phi: f64, theta: f64) -> Rp {
    let h = 0.5 * phi;
    let (sh, ch) = h.sin_cos();
    let s = 2.0 * sh * ch;
    let omc = 2.0 * sh * sh;
    let r = rodrigues(om, n2, s, omc);
    // (1 − cos φ)/φ and (φ − sin φ)/φ.
    let b = if h == 0.0 { 0.0 } else { sh * (sh / h) };
    let c = if phi.abs() < 1e-2 {
        let p2 = phi * phi;
        p2 * (1.0 / 6.0 - p2 * (1.0 / 120.0 - p2 * (1.0 / 5040.0 - p2 / 362880.0)))
    } else {
        1.0 - s / phi
    };
    let kv = om.cross(v);
    let k2v = om.cross(&kv);
    Rp {
        r,
        p: (v + kv * b + k2v * c) * theta,
    }
}

/// Are all three entries finite?
#[inline(always)]
fn finite3(x: &Vector3<f64>) -> bool {
    x[0].is_finite() && x[1].is_finite() && x[2].is_finite()
}

/// A screw axis `S = (ω, v)` prepared for its exponential: `S = w·(ω̂, v̂)` with
/// `w = ‖ω‖` (scale-safe) and `‖ω̂‖ = 1`, or, for a prismatic axis (`ω = 0`), `w = 1`,
/// `ω̂ = 0`, `v̂ = v`. Then `e^{[S]θ} = e^{[(ω̂, v̂)] wθ}` ([`exp_unit`]). When `v/w`
/// overflows for a finite `S` (`‖ω‖` tiny next to `‖v‖`, e.g. `(0, 0, 1e-310, 1, 0, 0)`),
/// `v` is kept as given and the exponential is [`exp_near_prismatic`] (`docs/SPEC.md` §6
/// rule 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Screw {
    /// `ω̂`.
    pub(crate) om: Vector3<f64>,
    /// `‖ω̂‖²` (1 up to rounding, or 0).
    pub(crate) n2: f64,
    /// `v̂`, or `v` itself when `near_prismatic`.
    pub(crate) v: Vector3<f64>,
    /// `w`.
    pub(crate) w: f64,
    /// `v/w` overflows: `v` holds `v`, and the exponential is [`exp_near_prismatic`].
    pub(crate) near_prismatic: bool,
}

impl Screw {
    /// Prepares the axis `s` (6 numbers `[ω; v]`).
    #[inline(always)]
    pub(crate) fn of(s: &[f64]) -> Screw {
        let om = Vector3::new(s[0], s[1], s[2]);
        let v = Vector3::new(s[3], s[4], s[5]);
        let n2 = om.norm_squared();
        if n2 == 1.0 {
            return Screw {
                om,
                n2,
                v,
                w: 1.0,
                near_prismatic: false,
            };
        }
        let w = norm(om.as_slice());
        if w == 0.0 {
            return Screw {
                om,
                n2: 0.0,
                v,
                w: 1.0,
                near_prismatic: false,
            };
        }
        // As in `exp_twist`: 1/w overflows for a subnormal w, so divide there instead (the
        // axis stays of unit length and v/w finite).
        let (om, vh) = if w >= f64::MIN_POSITIVE || !w.is_finite() {
            let inv = 1.0 / w;
            (om * inv, v * inv)
        } else {
            (om / w, v / w)
        };
        let near_prismatic = beyond_near_prismatic(&vh) && w.is_finite() && finite3(&v);
        Screw {
            om,
            n2: om.norm_squared(),
            v: if near_prismatic { v } else { vh },
            w,
            near_prismatic,
        }
    }

    /// `e^{[S]θ}`.
    #[inline(always)]
    pub(crate) fn exp(&self, theta: f64) -> Rp {
        if self.near_prismatic {
            return exp_near_prismatic(&self.om, self.n2, &self.v, self.w * theta, theta);
        }
        exp_unit(&self.om, self.n2, &self.v, self.w * theta)
    }
}

/// Beyond this `|v/‖ω‖|` a screw is exponentiated in its near-prismatic form (`v` kept, Eq.
/// 3.88 divided by `‖ω‖`); below it `ω̂ × v̂` and `ω̂ × (ω̂ × v̂)` stay under 8e306, far from
/// overflow (`docs/SPEC.md` §6 rule 4).
const NEAR_PRISMATIC_VHAT: f64 = 1e306;

/// Is `v̂ = v/‖ω‖` beyond [`NEAR_PRISMATIC_VHAT`] (or NaN)?
#[inline(always)]
fn beyond_near_prismatic(vh: &Vector3<f64>) -> bool {
    let m = amax(vh.as_slice());
    m.is_nan() || m > NEAR_PRISMATIC_VHAT
}

/// `e^{[ξ]}` of a twist `ξ = (w, v)` of any magnitude (the angle folded in): with
/// `θ = ‖w‖` (scale-safe), `e^{[(w/θ, v/θ)] θ}`; `(I, v)` when `θ = 0`; and
/// [`exp_near_prismatic`] at angle 1 when `v/θ` overflows for a finite `ξ`. NaN or ∞ in `w`
/// gives NaN everywhere.
#[inline(always)]
pub(crate) fn exp_twist(w: &Vector3<f64>, v: &Vector3<f64>) -> Rp {
    let n2 = w.norm_squared();
    let theta = if norm_sq_is_safe(n2) {
        n2.sqrt()
    } else {
        norm(w.as_slice())
    };
    if theta == 0.0 {
        return Rp {
            r: Matrix3::identity(),
            p: *v,
        };
    }
    // One reciprocal instead of six divisions; 1/θ is finite for every θ > 0 that is not
    // subnormal, and for a subnormal θ the divisions keep the axis of unit length.
    let (om, vh) = if theta >= f64::MIN_POSITIVE {
        let inv = 1.0 / theta;
        (w * inv, v * inv)
    } else {
        (w / theta, v / theta)
    };
    if beyond_near_prismatic(&vh) && theta.is_finite() && finite3(v) {
        return exp_near_prismatic(&om, om.norm_squared(), v, theta, 1.0);
    }
    exp_unit(&om, om.norm_squared(), &vh, theta)
}

// ---------------------------------------------------------------------------------------
// Spatial inertias.
// ---------------------------------------------------------------------------------------

/// A rigid-body spatial inertia `𝒢 = [Ī [h]; [h]ᵀ m·1]` (Eq. 8.32 moved off the centre of
/// mass: `h = m r_c`, `Ī` the rotational inertia about the frame's origin) stored as its
/// ten numbers — the form of every `𝒢ᵢ` of a physical link and of every composite of
/// them, so products and moves cost a third of a general symmetric 6×6's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rigid {
    /// `Ī` (symmetric).
    pub(crate) a: Matrix3<f64>,
    /// `h` (the upper-right block is `[h]`).
    pub(crate) h: Vector3<f64>,
    /// `m` (the lower-right block is `m·1`).
    pub(crate) m: f64,
}

impl Rigid {
    /// The ten numbers of `g` when `g` has exactly that structure (`Ī` symmetric, the
    /// upper-right block skew-symmetric and the transpose of the lower-left one, the
    /// lower-right block `m·1`, all exactly, ±0 alike); `None` otherwise (a NaN in one of
    /// those entries included).
    #[inline(always)]
    pub(crate) fn of(g: &Matrix6<f64>) -> Option<Rigid> {
        // Column-major: entry (i, j) is s[i + 6j].
        let s = g.as_slice();
        let m = s[21];
        // Equality on the bits of x + 0 (which turns −0 into +0), OR-reduced without
        // branches. A NaN is unequal to everything but a NaN of the same payload.
        let z = |x: f64| (x + 0.0).to_bits();
        let eq = |x: f64, y: f64| z(x) ^ z(y);
        let diff = eq(s[28], m)
            | eq(s[35], m)
            | z(s[27])
            | z(s[33])
            | z(s[34])
            | z(s[22])
            | z(s[23])
            | z(s[29])
            | z(s[18])
            | z(s[25])
            | z(s[32])
            | eq(s[24], -s[19])
            | eq(s[30], -s[20])
            | eq(s[31], -s[26])
            | eq(s[3], s[18])
            | eq(s[4], s[24])
            | eq(s[5], s[30])
            | eq(s[9], s[19])
            | eq(s[10], s[25])
            | eq(s[11], s[31])
            | eq(s[15], s[20])
            | eq(s[16], s[26])
            | eq(s[17], s[32])
            | eq(s[6], s[1])
            | eq(s[12], s[2])
            | eq(s[13], s[8]);
        (diff == 0).then(|| Rigid {
            a: g.fixed_view::<3, 3>(0, 0).into_owned(),
            h: Vector3::new(s[26], s[30], s[19]),
            m,
        })
    }

    /// The 6×6 matrix.
    #[inline(always)]
    pub(crate) fn matrix(&self) -> Matrix6<f64> {
        let hx = skew(&self.h);
        let mut g = Matrix6::zeros();
        g.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.a);
        g.fixed_view_mut::<3, 3>(0, 3).copy_from(&hx);
        g.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx.transpose());
        g.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::from_diagonal_element(self.m));
        g
    }

    /// `𝒢 V = (Īω + h × v, m v − h × ω)` for `V = (ω, v)`.
    #[inline(always)]
    pub(crate) fn mul(&self, v: &Vector6<f64>) -> Vector6<f64> {
        let w = top(v);
        let u = bot(v);
        join(
            &(self.a * w + self.h.cross(&u)),
            &(u * self.m - self.h.cross(&w)),
        )
    }

    /// [`Rp::inv_congruence`] in the ten numbers: with `h₁ = Rh`, `P = [p]`, the blocks
    /// `A₁ = RĪRᵀ`, `B₁ = [h₁]`, `C₁ = m·1` give `h′ = h₁ + m p` and
    /// `Ī′ = A₁ − (h₁pᵀ + ph₁ᵀ) − m ppᵀ + (2 p·h₁ + m‖p‖²)·1`.
    #[inline(always)]
    pub(crate) fn inv_congruence(&self, t: &Rp) -> Rigid {
        let a1 = rot_sym(&t.r, &self.a);
        let h1 = t.r * self.h;
        let p = &t.p;
        let mp = p * self.m;
        let d = 2.0 * p.dot(&h1) + mp.dot(p);
        let e = |i: usize, j: usize| a1[(i, j)] - (h1[i] * p[j] + p[i] * h1[j]) - mp[i] * p[j];
        let (a00, a11, a22) = (e(0, 0) + d, e(1, 1) + d, e(2, 2) + d);
        let (a01, a02, a12) = (e(0, 1), e(0, 2), e(1, 2));
        Rigid {
            a: Matrix3::new(a00, a01, a02, a01, a11, a12, a02, a12, a22),
            h: h1 + mp,
            m: self.m,
        }
    }

    /// The sum of two rigid-body inertias (a composite body).
    #[inline(always)]
    pub(crate) fn add(&self, o: &Rigid) -> Rigid {
        Rigid {
            a: self.a + o.a,
            h: self.h + o.h,
            m: self.m + o.m,
        }
    }
}

/// A spatial inertia as the algorithms use it: always the symmetric part `½(𝒢 + 𝒢ᵀ)` of
/// the caller's `𝒢` (`docs/SPEC.md` §6 rule 2; for a symmetric `𝒢` that is `𝒢` exactly),
/// in rigid-body form when it has that structure, as a symmetric 6×6 otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Inertia {
    /// The ten numbers of a rigid body.
    Rigid(Rigid),
    /// A general symmetric 6×6.
    General(Matrix6<f64>),
}

impl Inertia {
    /// The symmetric part of `g`, in rigid-body form when it has it.
    #[inline(always)]
    pub(crate) fn of(g: &Matrix6<f64>) -> Inertia {
        if let Some(r) = Rigid::of(g) {
            return Inertia::Rigid(r);
        }
        let sym = (g + g.transpose()) * 0.5;
        match Rigid::of(&sym) {
            Some(r) => Inertia::Rigid(r),
            None => Inertia::General(sym),
        }
    }

    /// The 6×6 matrix.
    #[inline(always)]
    pub(crate) fn matrix(&self) -> Matrix6<f64> {
        match self {
            Inertia::Rigid(r) => r.matrix(),
            Inertia::General(g) => *g,
        }
    }

    /// `𝒢 V`.
    #[inline(always)]
    pub(crate) fn mul(&self, v: &Vector6<f64>) -> Vector6<f64> {
        match self {
            Inertia::Rigid(r) => r.mul(v),
            Inertia::General(g) => g * v,
        }
    }

    /// `g + [Ad_{T⁻¹}]ᵀ self [Ad_{T⁻¹}]`: the composite inertia of a child (`self`, in the
    /// child's frame, `t` the parent-from-child transform) and the parent's own `g`.
    #[inline(always)]
    pub(crate) fn inward(&self, t: &Rp, g: &Inertia) -> Inertia {
        match (self, g) {
            (Inertia::Rigid(r), Inertia::Rigid(gr)) => Inertia::Rigid(gr.add(&r.inv_congruence(t))),
            (Inertia::Rigid(r), Inertia::General(gm)) => {
                Inertia::General(gm + t.inv_congruence(&r.matrix()))
            }
            (Inertia::General(m), _) => Inertia::General(g.matrix() + t.inv_congruence(m)),
        }
    }
}

// ---------------------------------------------------------------------------------------
// The logarithms: the one SO(3) logarithm of the crate (MatrixLog3, MatrixLog6, the
// inverse kinematics' error twists, the trajectories' interpolation) and its SE(3) form.
// ---------------------------------------------------------------------------------------

/// Below this `‖ω‖θ`, the logarithm treats `sin θ` as zero (exactly π or exactly 0).
const LOG_SIN_TOL: f64 = 1e-12;
/// The rotation vector `ω̂θ` of [`crate::matrix_log3`] together with the quantities
/// [`crate::matrix_log6`] needs: `θ` (the angle of the branch taken) and `cot(θ/2)`.
pub(crate) struct Log3 {
    /// `ω̂θ`, the vector of `matrix_log3(R)`.
    pub(crate) wt: Vector3<f64>,
    /// `θ ∈ [0, π]`.
    pub(crate) theta: f64,
    /// `cot(θ/2)`, from the half-angle identities `cot(θ/2) = (1 + cos θ)/sin θ =
    /// sin θ/(1 − cos θ)`, whichever does not cancel (no `tan`); only meaningful for
    /// `θ ≥ 1e-3`, where [`crate::matrix_log6`] uses it.
    pub(crate) cot_half: f64,
}

/// `atan2(y, x)` for `y > 0`, by fdlibm's `atan` kernel (Sun Microsystems' freely
/// distributable `s_atan.c`: a reduction to `|t| < 0.4375` around `atan(½), atan(1),
/// atan(3/2), atan(∞)` with a single division, and an odd polynomial of degree 23), within
/// about 1 ulp of the correctly rounded angle and cheaper than the C library's `atan2`.
/// Non-finite arguments go to [`f64::atan2`].
#[inline(always)]
// fdlibm's constants are kept digit for digit as published (atan(1) and atan(∞) included).
#[allow(clippy::excessive_precision, clippy::approx_constant)]
fn atan2_upper(y: f64, x: f64) -> f64 {
    const ATANHI: [f64; 4] = [
        4.636_476_090_008_060_935_15e-1,
        7.853_981_633_974_482_789_99e-1,
        9.827_937_232_473_290_540_82e-1,
        1.570_796_326_794_896_558_00,
    ];
    const ATANLO: [f64; 4] = [
        2.269_877_745_296_168_709_24e-17,
        3.061_616_997_868_383_017_93e-17,
        1.390_331_103_123_099_845_16e-17,
        6.123_233_995_736_766_035_87e-17,
    ];
    const AT: [f64; 11] = [
        3.333_333_333_333_293_180_27e-1,
        -1.999_999_999_987_648_324_76e-1,
        1.428_571_427_250_346_637_11e-1,
        -1.111_111_040_546_235_578_80e-1,
        9.090_887_133_436_506_561_96e-2,
        -7.691_876_205_044_829_994_95e-2,
        6.661_073_137_387_531_206_69e-2,
        -5.833_570_133_790_573_486_45e-2,
        4.976_877_994_615_932_360_17e-2,
        -3.653_157_274_421_691_552_70e-2,
        1.628_582_011_536_578_236_23e-2,
    ];
    const PI_LO: f64 = 1.224_646_799_147_353_177_2e-16;
    if !(y.is_finite() && x.is_finite()) {
        return y.atan2(x);
    }
    // a = atan(q), q = |y/x| ∈ (0, ∞]: the interval of q is found by comparing y with
    // multiples of |x|, and the reduced argument t is one division of exact-ish linear
    // combinations (fdlibm's (2q − 1)/(2 + q), (q − 1)/(q + 1), (q − 1.5)/(1 + 1.5q), −1/q
    // with the numerator and denominator multiplied by |x|).
    let ax = x.abs();
    let a = if y >= 1.8e19 * ax {
        ATANHI[3] + ATANLO[3]
    } else {
        let (id, t) = if y < 0.4375 * ax {
            (usize::MAX, y / ax)
        } else if y < 0.6875 * ax {
            (0, (2.0 * y - ax) / (2.0 * ax + y))
        } else if y < 1.1875 * ax {
            (1, (y - ax) / (y + ax))
        } else if y < 2.4375 * ax {
            (2, (y - 1.5 * ax) / (ax + 1.5 * y))
        } else {
            (3, -ax / y)
        };
        let z = t * t;
        let w = z * z;
        let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
        let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
        if id == usize::MAX {
            t - t * (s1 + s2)
        } else {
            ATANHI[id] - ((t * (s1 + s2) - ATANLO[id]) - t)
        }
    };
    if x < 0.0 {
        core::f64::consts::PI - (a - PI_LO)
    } else {
        a
    }
}

/// [`crate::matrix_log3`]'s branches (see its documentation), returning the rotation vector, θ and
/// `cot(θ/2)` with one `atan2` and one `sqrt` (two just below π) and no 3×3 products.
#[inline(always)]
pub(crate) fn log3_parts(r: &Matrix3<f64>) -> Log3 {
    if !all_finite(r.as_slice()) {
        // No branch below may turn a non-finite input into a finite answer (the clamp
        // would): NaN in, NaN out.
        return Log3 {
            wt: Vector3::from_element(f64::NAN),
            theta: f64::NAN,
            cot_half: f64::NAN,
        };
    }
    let c = ((r.trace() - 1.0) / 2.0).clamp(-1.0, 1.0);
    let w = Vector3::new(
        (r[(2, 1)] - r[(1, 2)]) / 2.0,
        (r[(0, 2)] - r[(2, 0)]) / 2.0,
        (r[(1, 0)] - r[(0, 1)]) / 2.0,
    );
    let s2 = w.norm_squared();
    let s = if norm_sq_is_safe(s2) {
        s2.sqrt()
    } else {
        norm(w.as_slice())
    };
    if s <= LOG_SIN_TOL && c < 0.0 {
        // Exactly π: R + I = 2ω̂ω̂ᵀ, the reference's branch order picks the column. The
        // column is scaled by its own norm, which equals the reference's √(2(1 + rₖₖ)) for
        // an exact π rotation but does not amplify the rounding error of 1 + rₖₖ when that
        // is small (an axis close to a coordinate plane).
        let col = if !crate::rigid_body::near_zero(1.0 + r[(2, 2)]) {
            Vector3::new(r[(0, 2)], r[(1, 2)], 1.0 + r[(2, 2)])
        } else if !crate::rigid_body::near_zero(1.0 + r[(1, 1)]) {
            Vector3::new(r[(0, 1)], 1.0 + r[(1, 1)], r[(2, 1)])
        } else {
            Vector3::new(1.0 + r[(0, 0)], r[(1, 0)], r[(2, 0)])
        };
        let omg = col / norm(col.as_slice());
        Log3 {
            wt: omg * core::f64::consts::PI,
            theta: core::f64::consts::PI,
            cot_half: 0.0,
        }
    } else if s <= LOG_SIN_TOL {
        // θ/sin θ → 1: the rotation vector is w itself.
        Log3 {
            wt: w,
            theta: s,
            cot_half: 0.0,
        }
    } else {
        let theta = atan2_upper(s, c);
        if c < 0.0 {
            // B = (R + Rᵀ)/2 − cI = (1 − c) ω̂ω̂ᵀ: only the diagonal and one column.
            let d = [r[(0, 0)] - c, r[(1, 1)] - c, r[(2, 2)] - c];
            let mut k = 0;
            if d[1] > d[k] {
                k = 1;
            }
            if d[2] > d[k] {
                k = 2;
            }
            let sym = |i: usize, j: usize| (r[(i, j)] + r[(j, i)]) / 2.0;
            let col = match k {
                0 => Vector3::new(d[0], sym(1, 0), sym(2, 0)),
                1 => Vector3::new(sym(0, 1), d[1], sym(2, 1)),
                _ => Vector3::new(sym(0, 2), sym(1, 2), d[2]),
            };
            let mut omg = col / (d[k] * (1.0 - c)).sqrt();
            if omg.dot(&w) < 0.0 {
                omg = -omg;
            }
            Log3 {
                wt: omg * theta,
                theta,
                cot_half: s / (1.0 - c),
            }
        } else {
            let inv_s = 1.0 / s;
            Log3 {
                wt: w * (theta * inv_s),
                theta,
                cot_half: (1.0 + c) * inv_s,
            }
        }
    }
}

/// The exponential coordinates `(ω̂θ, vθ)` of `[R p; 0 1]`, [`crate::matrix_log6`] without the
/// 4×4 packing: `vθ = p − (ω̂θ × p)/2 + k (ω̂θ × (ω̂θ × p))` with
/// `k = 1/θ² − cot(θ/2)/(2θ)` (Eq. 3.92 scaled by θ; series below θ = 1e-3).
#[inline(always)]
pub(crate) fn log6_parts(r: &Matrix3<f64>, p: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let l = log3_parts(r);
    let (w, theta) = (l.wt, l.theta);
    if theta == 0.0 {
        return (w, *p);
    }
    let coeff = if theta < 1e-3 {
        let t2 = theta * theta;
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
    } else {
        (1.0 - 0.5 * theta * l.cot_half) / (theta * theta)
    };
    let wp = w.cross(p);
    let v = p - wp * 0.5 + w.cross(&wp) * coeff;
    (w, v)
}

#[cfg(test)]
mod tests {
    //! The helpers against the crate's Chapter 3 functions (which are built on them only
    //! through the exponential: the adjoints and `ad` below are independent matrices).
    use super::*;
    use crate::rigid_body::{ad, adjoint, matrix_exp6, trans_inv, vec_to_se3};

    fn twists() -> Vec<Vector6<f64>> {
        let mut out = vec![
            Vector6::new(0.3, -1.2, 0.5, 1.0, 2.0, -0.7),
            Vector6::new(0.0, 0.0, 0.0, 1.0, -2.0, 3.0),
            Vector6::new(0.0, 0.0, 3.0, 0.1, 0.0, 0.0),
            Vector6::zeros(),
        ];
        for t in [1e-9, 1e-6, 1e-4, 9.999e-3, 1e-2, 1.0001e-2, 0.5] {
            out.push(Vector6::new(0.6 * t, -0.8 * t, 0.0, 0.3, -0.2, 0.9));
        }
        out
    }

    /// A symmetric positive definite 6×6 matrix with no structure.
    fn spd() -> Matrix6<f64> {
        let l = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 / 5.0 - 1.0);
        l * l.transpose() + Matrix6::identity()
    }

    /// `[Ad_T]` for `T = (R, p)` (Eq. 3.83), written independently of [`Rp`].
    fn adjoint_rp(t: &Rp) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&t.r);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&t.r);
        m.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(skew(&t.p) * t.r));
        m
    }

    /// The exponential against the series `Σ Aᵏ/k!` of the 4×4 matrix `[ξ]` (summed to
    /// convergence, scaled and squared for larger angles): an independent computation.
    #[test]
    fn exponential_is_the_matrix_series() {
        for x in twists() {
            let a = vec_to_se3(&x);
            let mut s = 0u32;
            while a.amax() / f64::from(1u32 << s) > 0.1 {
                s += 1;
            }
            let b = a / f64::from(1u32 << s);
            let (mut term, mut sum) = (Matrix4::identity(), Matrix4::identity());
            for k in 1..30 {
                term = term * b / f64::from(k);
                sum += term;
            }
            for _ in 0..s {
                sum = sum * sum;
            }
            let e = exp_twist(&top(&x), &bot(&x)).matrix();
            assert!((e - sum).amax() < 1e-14, "{x}: {e} vs {sum}");
            let scr = Screw::of(x.as_slice()).exp(1.0).matrix();
            assert!((scr - sum).amax() < 1e-14, "{x}: {scr} vs {sum}");
        }
    }

    #[test]
    fn screw_of_non_unit_axes() {
        // ω of norm 3, of norm 1e-170 (its square underflows) and a prismatic axis.
        for (s, theta) in [
            ([0.0, 0.0, 3.0, 1.0, 0.5, -0.2], 0.7),
            ([1e-170, 0.0, 0.0, 0.0, 0.0, 1.0], 2.0),
            ([0.0, 0.0, 0.0, 0.3, -0.4, 1.2], -1.5),
        ] {
            let x = Vector6::from_column_slice(&s) * theta;
            let want = exp_twist(&top(&x), &bot(&x));
            let got = Screw::of(&s).exp(theta);
            assert!((got.r - want.r).amax() < 1e-15 && (got.p - want.p).amax() < 1e-15);
        }
        assert_eq!(Screw::of(&[1e-170, 0.0, 0.0, 0.0, 0.0, 0.0]).w, 1e-170);
    }

    /// `|got − want| ≤ 1e-12 · max(1, |want|)` entry by entry.
    fn close4(got: &Matrix4<f64>, want: &Matrix4<f64>) -> bool {
        got.iter()
            .zip(want.iter())
            .all(|(g, w)| (g - w).abs() <= 1e-12 * w.abs().max(1.0))
    }

    /// Axes whose ω is so small next to v that `v/‖ω‖` overflows: the exponential is still
    /// the reference's `MatrixExp6(VecTose3(S θ))` (the values below are its output).
    #[test]
    fn near_prismatic_axes_match_the_reference() {
        #[rustfmt::skip]
        let cases: [([f64; 6], f64, Matrix4<f64>); 4] = [
            ([0.0, 0.0, 1e-310, 1.0, 0.0, 0.0], 1.0, Matrix4::new(
                1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)),
            ([0.0, 0.0, 1e-310, 1.0, 0.0, 0.0], -2.5, Matrix4::new(
                1.0, 0.0, 0.0, -2.5, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)),
            ([0.0, 0.0, 1e-300, 1e9, 2e8, -3e8], 1e299, Matrix4::new(
                0.9950041652780258, -0.09983341664682815, 0.0, 9.883424970243331e307,
                0.09983341664682815, 0.9950041652780258, 0.0, 2.496251805133981e307,
                0.0, 0.0, 1.0, -3e307,
                0.0, 0.0, 0.0, 1.0)),
            ([6e-306, 0.0, 8e-306, 0.0, 1e4, 0.0], 1e303, Matrix4::new(
                0.9999680002666658, -0.007999866667333332, 2.3999800000673588e-05, -3.999966666778931e304,
                0.007999866667333332, 0.9999500004166653, -0.005999900000499998, 9.999833334166665e306,
                2.3999800000673588e-05, 0.005999900000499998, 0.9999820001499995, 2.9999750000841985e304,
                0.0, 0.0, 0.0, 1.0)),
        ];
        for (s, theta, want) in cases {
            let screw = Screw::of(&s);
            assert!(screw.near_prismatic, "{s:?}");
            let got = screw.exp(theta).matrix();
            assert!(close4(&got, &want), "{s:?} θ = {theta}: {got} vs {want}");
            let x = Vector6::from_column_slice(&s) * theta;
            let twist = exp_twist(&top(&x), &bot(&x)).matrix();
            assert!(
                close4(&twist, &want),
                "{s:?} θ = {theta}: {twist} vs {want}"
            );
            // θ = 0 is the identity, and a NaN angle is NaN everywhere.
            assert_eq!(screw.exp(0.0), Rp::IDENTITY);
            let nan = screw.exp(f64::NAN);
            assert!(nan.r.iter().chain(nan.p.iter()).all(|e| e.is_nan()));
        }
        // MatrixExp6 of the subnormal rotation itself (the reference: [I, (1, 0, 0)]).
        let e = exp_twist(
            &Vector3::new(0.0, 0.0, 1e-310),
            &Vector3::new(1.0, 0.0, 0.0),
        );
        let mut want = Matrix4::identity();
        want[(0, 3)] = 1.0;
        assert!(close4(&e.matrix(), &want), "{}", e.matrix());
        // Ordinary axes do not take this path.
        assert!(!Screw::of(&[0.0, 0.0, 1e-170, 0.0, 0.0, 1.0]).near_prismatic);
        assert!(!Screw::of(&[0.0, 0.0, 1e-310, f64::INFINITY, 0.0, 0.0]).near_prismatic);
    }

    #[test]
    fn norms_are_scale_safe() {
        assert_eq!(norm(&[3.0, 4.0]), 5.0);
        let near = |x: f64, y: f64| (x - y).abs() <= 2.0 * f64::EPSILON * y;
        assert!(near(norm(&[3e200, 4e200]), 5e200));
        assert!(near(norm(&[3e-200, 4e-200]), 5e-200));
        assert!(near(
            norm(&[1e308, 1e308]),
            1e308 * core::f64::consts::SQRT_2
        ));
        assert_eq!(norm(&[0.0, 0.0]), 0.0);
        assert!(norm(&[1.0, f64::NAN]).is_nan());
        assert_eq!(norm(&[f64::INFINITY, 1.0]), f64::INFINITY);
        let mut u = [0.0; 2];
        assert!(unit(&[3e-320, 4e-320], &mut u));
        assert_eq!(u, [0.6, 0.8]);
        assert!(!unit(&[0.0, 0.0], &mut u));
    }

    #[test]
    fn ad_helpers_are_ad() {
        for v in twists() {
            for x in twists() {
                assert!((ad_mul(&v, &x) - ad(&v) * x).amax() < 1e-15);
                assert!((ad_tr_mul(&v, &x) - ad(&v).transpose() * x).amax() < 1e-15);
            }
        }
    }

    #[test]
    fn rp_operations_are_the_adjoints() {
        let g = spd();
        for x in twists() {
            for y in twists() {
                let tx = matrix_exp6(&vec_to_se3(&x));
                let ty = matrix_exp6(&vec_to_se3(&y));
                let t = tx * ty;
                let rp = Rp::of(&tx).mul(&Rp::of(&ty));
                let c = Rp::of(&t);
                assert!((rp.r - c.r).amax() < 1e-14 && (rp.p - c.p).amax() < 1e-13);
                assert!((rp.inv().matrix() - trans_inv(&t)).amax() < 1e-13);
                let ad_t = adjoint_rp(&rp);
                assert!((ad_t - adjoint(&t)).amax() < 1e-13);
                let ad_inv = adjoint(&trans_inv(&t));
                for v in twists() {
                    assert!((rp.ad(&v) - ad_t * v).amax() < 1e-13);
                    assert!((rp.inv_ad(&v) - ad_inv * v).amax() < 1e-13);
                    assert!((rp.inv_ad_tr(&v) - ad_inv.transpose() * v).amax() < 1e-13);
                }
                let expected = ad_inv.transpose() * g * ad_inv;
                let got = rp.inv_congruence(&g);
                assert!((got - expected).amax() < 1e-13 * expected.amax());
                assert_eq!(got, got.transpose());
            }
        }
    }

    /// A rigid-body inertia with no zero entry, rebuilt from its ten numbers so that its
    /// structure is exact.
    fn rigid_inertia(x: &Vector6<f64>) -> Rigid {
        let t = matrix_exp6(&vec_to_se3(x));
        let mut g = Matrix6::zeros();
        let ic = Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.1);
        g.fixed_view_mut::<3, 3>(0, 0).copy_from(&ic);
        g.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::from_diagonal_element(2.5));
        let ad_t = adjoint(&t);
        let g = ad_t.transpose() * g * ad_t;
        let g = (g + g.transpose()) * 0.5;
        let b = g.fixed_view::<3, 3>(0, 3);
        Rigid {
            a: g.fixed_view::<3, 3>(0, 0).into_owned(),
            h: Vector3::new(
                b[(2, 1)] - b[(1, 2)],
                b[(0, 2)] - b[(2, 0)],
                b[(1, 0)] - b[(0, 1)],
            ) * 0.5,
            m: g[(3, 3)],
        }
    }

    #[test]
    fn rigid_inertias_are_recognised_and_moved_like_general_ones() {
        for x in twists() {
            let r0 = rigid_inertia(&(x + Vector6::new(0.1, 0.2, 0.3, 0.4, 0.5, 0.6)));
            let exact = r0.matrix();
            let r = Rigid::of(&exact).expect("a rigid-body inertia");
            assert_eq!(r, r0);
            for v in twists() {
                assert!((r.mul(&v) - exact * v).amax() < 1e-13);
            }
            for y in twists() {
                let t = Rp::of(&matrix_exp6(&vec_to_se3(&y)));
                let expected = t.inv_congruence(&exact);
                let got = r.inv_congruence(&t).matrix();
                assert!((got - expected).amax() < 1e-13 * expected.amax());
                let general = Inertia::General(exact).inward(&t, &Inertia::General(exact));
                let rigid = Inertia::Rigid(r).inward(&t, &Inertia::Rigid(r));
                assert!(matches!(rigid, Inertia::Rigid(_)));
                assert!((rigid.matrix() - general.matrix()).amax() < 1e-13 * exact.amax());
            }
            for (i, j) in [(3, 4), (4, 4), (0, 3), (3, 0), (0, 1), (1, 5)] {
                let mut broken = exact;
                broken[(i, j)] += 1e-3;
                assert!(Rigid::of(&broken).is_none(), "({i}, {j})");
            }
            let mut negz = exact;
            negz[(3, 4)] = -0.0;
            negz[(4, 3)] = -0.0;
            assert!(Rigid::of(&negz).is_some());
            let mut nan = exact;
            nan[(3, 4)] = f64::NAN;
            assert!(Rigid::of(&nan).is_none());
        }
    }

    #[test]
    fn inertia_is_the_symmetric_part() {
        let g = spd();
        let mut skewed = g;
        skewed[(0, 4)] += 0.25;
        skewed[(4, 0)] -= 0.25;
        assert!((Inertia::of(&skewed).matrix() - g).amax() < 1e-15);
        assert_eq!(Inertia::of(&g), Inertia::General(g));
        // A rigid-body inertia with an antisymmetric perturbation of Ī is the rigid body.
        let r = rigid_inertia(&Vector6::new(0.1, 0.2, 0.3, 0.4, 0.5, 0.6));
        let mut m = r.matrix();
        m[(0, 1)] += 0.5;
        m[(1, 0)] -= 0.5;
        match Inertia::of(&m) {
            Inertia::Rigid(x) => assert!((x.matrix() - r.matrix()).amax() < 1e-15),
            Inertia::General(_) => panic!("the symmetric part has the rigid-body form"),
        }
    }

    /// The fdlibm kernel agrees with the C library's `atan2` to a few ulp over the upper
    /// half-plane, from angles near 0 to angles near π, and at the reduction boundaries.
    #[test]
    fn atan2_upper_matches_atan2() {
        let mut worst = 0.0f64;
        let mut check = |y: f64, x: f64| {
            let (got, want) = (atan2_upper(y, x), y.atan2(x));
            let ulps = (got - want).abs() / (want * f64::EPSILON);
            worst = worst.max(ulps);
            assert!(
                ulps <= 3.0,
                "atan2({y}, {x}) = {want}, got {got} ({ulps} ulp)"
            );
        };
        for i in 1..200_000 {
            let theta = core::f64::consts::PI * f64::from(i) / 200_000.0;
            let (s, c) = theta.sin_cos();
            check(s, c);
            check(s * 3.7, c * 3.7);
        }
        for k in 1..=15 {
            let d = 10f64.powi(-k);
            check(d, 1.0);
            check(d, -1.0);
            check(1.0, d);
            check(1.0, -d);
        }
        for q in [0.4375, 0.6875, 1.1875, 2.4375, 1.8e19, 1e300] {
            for v in [q, q * (1.0 + f64::EPSILON), q * (1.0 - f64::EPSILON)] {
                check(v, 1.0);
                check(v, -1.0);
            }
        }
        check(1.0, 0.0);
        check(1.0, -0.0);
        assert!(worst <= 3.0);
        assert!(atan2_upper(f64::NAN, 1.0).is_nan());
        assert!(atan2_upper(1.0, f64::NAN).is_nan());
        assert_eq!(atan2_upper(f64::INFINITY, -1.0), f64::INFINITY.atan2(-1.0));
    }
}
