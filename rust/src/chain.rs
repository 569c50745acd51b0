//! The chain algorithms (crate-private), written once over a chain description and a
//! workspace: forward kinematics (Eq. 4.14 / 4.16), the Jacobians (Eqs. 5.11 / 5.18), the
//! RNEA (Eqs. 8.50–8.56), the composite-rigid-body algorithm and the articulated-body
//! algorithm.
//!
//! * Kinematics run over [`Axes`]: the screw axes of a chain, either read from the caller's
//!   `Slist`/`Blist` on each call ([`Columns`]) or prepared once ([`Axis`] slices, what
//!   [`crate::model::Model`] stores).
//! * Dynamics run over a [`Chain`] of [`Joint`]s (the joint's axis `Aᵢ` in its link frame,
//!   `M_{i−1,i}`, the symmetric part of `𝒢ᵢ`) with a per-link [`Work`] slice. The
//!   reference-shaped functions build the joints per call ([`with_chain`], on the stack
//!   for up to [`STACK_LINKS`] links) with [`build_joints`]; `Model` builds them once with
//!   the same function.

use core::mem::MaybeUninit;

use nalgebra::{Cholesky, DMatrix, DMatrixViewMut, Matrix4, Matrix6, Vector3, Vector6};

use crate::error::{Error, Result};
use crate::spatial::{ad_mul, ad_tr_mul, amax_lanes, join, Inertia, Rp, Screw};

// ---------------------------------------------------------------------------------------
// Screw axes and the kinematics.
// ---------------------------------------------------------------------------------------

/// A screw axis with its exponential prepared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Axis {
    /// The axis `S = (ω, v)` as given.
    pub(crate) s: Vector6<f64>,
    /// `S` prepared for `e^{[S]θ}`.
    pub(crate) e: Screw,
}

impl Axis {
    /// Prepares `s`.
    #[inline(always)]
    pub(crate) fn of(s: Vector6<f64>) -> Axis {
        Axis {
            s,
            e: Screw::of(s.as_slice()),
        }
    }
}

/// The screw axes of a chain, one per joint, given as axes with their exponentials.
pub(crate) trait ExpAxes {
    /// Axis `i` as given.
    fn raw(&self, i: usize) -> Vector6<f64>;
    /// `e^{[Sᵢ]θ}`.
    fn exp(&self, i: usize, theta: f64) -> Rp;
}

/// A 6×n screw list read in place (column-major, 6n numbers).
pub(crate) struct Columns<'a>(pub(crate) &'a [f64]);

impl ExpAxes for Columns<'_> {
    #[inline(always)]
    fn raw(&self, i: usize) -> Vector6<f64> {
        Vector6::from_column_slice(&self.0[6 * i..6 * i + 6])
    }
    #[inline(always)]
    fn exp(&self, i: usize, theta: f64) -> Rp {
        Screw::of(&self.0[6 * i..6 * i + 6]).exp(theta)
    }
}

impl ExpAxes for [Axis] {
    #[inline(always)]
    fn raw(&self, i: usize) -> Vector6<f64> {
        self[i].s
    }
    #[inline(always)]
    fn exp(&self, i: usize, theta: f64) -> Rp {
        self[i].e.exp(theta)
    }
}

/// A chain description for the space-frame kinematics: how the running product
/// `e^{[S₁]θ₁} ⋯ e^{[Sᵢ]θᵢ}` advances joint by joint (in whatever form the description keeps
/// it) and what the space Jacobian's column i is given the running product before joint i.
pub(crate) trait Axes {
    /// The running product before joint 1.
    fn start(&self) -> Rp;
    /// The running product after joint i from the one before it.
    fn step(&self, i: usize, t: &Rp, theta: f64) -> Rp;
    /// `[Ad_{e^{[S₁]θ₁} ⋯ e^{[S_{i−1}]θ_{i−1}}}] Sᵢ` from the running product before joint i.
    fn space_column(&self, i: usize, t: &Rp) -> Vector6<f64>;
}

impl<A: ExpAxes + ?Sized> Axes for A {
    #[inline(always)]
    fn start(&self) -> Rp {
        Rp::IDENTITY
    }
    #[inline(always)]
    fn step(&self, i: usize, t: &Rp, theta: f64) -> Rp {
        let e = self.exp(i, theta);
        if i == 0 {
            e
        } else {
            t.mul(&e)
        }
    }
    #[inline(always)]
    fn space_column(&self, i: usize, t: &Rp) -> Vector6<f64> {
        let s = self.raw(i);
        if i == 0 {
            s
        } else {
            t.ad(&s)
        }
    }
}

/// One joint of [`LocalAxes`]: the joint moves about (revolute, with pitch `h`) or along
/// (prismatic) the z axis of its own frame `Xᵢ`, at `w` units per unit of θ, and `c` is the
/// constant transform to the next joint's frame, `Cᵢ = Xᵢ⁻¹ Xᵢ₊₁`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LocalJoint {
    c: Rp,
    w: f64,
    h: f64,
    revolute: bool,
    /// The axis has no finite point (its `v/‖ω‖` overflows): `Xᵢ = I` and the joint moves
    /// by the exponential of [`LocalAxes::general`]'s entry.
    general: bool,
}

/// A screw list in the local-axis form: `e^{[Sᵢ]θ} = Xᵢ Z(wᵢθ) Xᵢ⁻¹` with a frame `Xᵢ` whose
/// z axis is the joint's axis (its origin on the axis) and `Z(φ)` the rotation about z by φ
/// with the translation `hφ` along it (or the translation φ along z), so that
/// `e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} T = X₁ Z₁ C₁ Z₂ C₂ ⋯ Zₙ Cₙ` with the constants `Cᵢ = Xᵢ⁻¹Xᵢ₊₁`,
/// `Cₙ = Xₙ⁻¹ T`: each joint costs one `sin_cos`, a rotation of two columns and one constant
/// product. Built once (by `Model`) from any screw list. An axis whose `v/‖ω‖` overflows has
/// no finite point to put `Xᵢ` on: such a joint keeps its own exponential (`Xᵢ = I`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LocalAxes {
    first: Rp,
    joints: Vec<LocalJoint>,
    /// Per joint, the axis and its prepared exponential; empty unless some joint is
    /// `general`.
    general: Vec<Axis>,
}

/// A frame whose z axis is the unit vector `u` (the other two axes any right-handed
/// orthonormal completion) and whose origin is `p`.
fn frame_about(u: &Vector3<f64>, p: Vector3<f64>) -> Rp {
    let a = if u[0].abs() < 0.9 {
        Vector3::new(1.0, 0.0, 0.0)
    } else {
        Vector3::new(0.0, 1.0, 0.0)
    };
    let e1 = a - u * a.dot(u);
    let e1 = e1 / crate::spatial::norm(e1.as_slice());
    let e2 = u.cross(&e1);
    Rp {
        r: nalgebra::Matrix3::from_columns(&[e1, e2, *u]),
        p,
    }
}

impl LocalAxes {
    /// The local form of the 6×n screw list `slist` (column-major), `tail` multiplied in
    /// after the last joint.
    pub(crate) fn build(slist: &[f64], tail: &Rp) -> LocalAxes {
        let n = slist.len() / 6;
        // (Xᵢ, w, h, revolute, general) per joint.
        let parts: Vec<(Rp, f64, f64, bool, bool)> = (0..n)
            .map(|i| {
                let e = Screw::of(&slist[6 * i..6 * i + 6]);
                if e.near_prismatic {
                    // No finite point on the axis: the joint's own exponential, Xᵢ = I.
                    (Rp::IDENTITY, e.w, 0.0, false, true)
                } else if e.n2 == 0.0 {
                    // Prismatic: z along v/‖v‖ at speed ‖v‖ (a zero axis does not move).
                    let speed = crate::spatial::norm(e.v.as_slice());
                    let u = if speed > 0.0 {
                        e.v / speed
                    } else {
                        Vector3::new(0.0, 0.0, 1.0)
                    };
                    (frame_about(&u, Vector3::zeros()), speed, 0.0, false, false)
                } else {
                    // Revolute (S = w(ω̂, v̂)): pitch ω̂·v̂, and ω̂ × v̂ is a point of the axis.
                    let x = frame_about(&e.om, e.om.cross(&e.v));
                    (x, e.w, e.om.dot(&e.v), true, false)
                }
            })
            .collect();
        let joints = (0..n)
            .map(|i| {
                let next = if i + 1 < n { parts[i + 1].0 } else { *tail };
                let (x, w, h, revolute, general) = parts[i];
                LocalJoint {
                    c: x.inv().mul(&next),
                    w,
                    h,
                    revolute,
                    general,
                }
            })
            .collect();
        let general = if parts.iter().any(|p| p.4) {
            (0..n)
                .map(|i| Axis::of(Vector6::from_column_slice(&slist[6 * i..6 * i + 6])))
                .collect()
        } else {
            Vec::new()
        };
        LocalAxes {
            first: parts.first().map_or(*tail, |p| p.0),
            joints,
            general,
        }
    }
}

impl Axes for LocalAxes {
    #[inline(always)]
    fn start(&self) -> Rp {
        self.first
    }
    #[inline(always)]
    fn step(&self, i: usize, t: &Rp, theta: f64) -> Rp {
        let j = &self.joints[i];
        if j.general {
            return t.mul(&self.general[i].e.exp(theta)).mul(&j.c);
        }
        let phi = j.w * theta;
        let (r0, r1, r2) = (t.r.column(0), t.r.column(1), t.r.column(2));
        let moved = if j.revolute {
            let (s, c) = phi.sin_cos();
            Rp {
                r: nalgebra::Matrix3::from_columns(&[r0 * c + r1 * s, r1 * c - r0 * s, r2.into()]),
                p: t.p + r2 * (j.h * phi),
            }
        } else {
            Rp {
                r: t.r,
                p: t.p + r2 * phi,
            }
        };
        moved.mul(&j.c)
    }
    #[inline(always)]
    fn space_column(&self, i: usize, t: &Rp) -> Vector6<f64> {
        let j = &self.joints[i];
        if j.general {
            return t.ad(&self.general[i].s);
        }
        let z: Vector3<f64> = t.r.column(2).into();
        if j.revolute {
            join(&(z * j.w), &((t.p.cross(&z) + z * j.h) * j.w))
        } else {
            join(&Vector3::zeros(), &(z * j.w))
        }
    }
}

/// `e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ}` (the product of exponentials of Eqs. 4.14 and 4.16), times
/// whatever the description multiplies in after the last joint.
#[inline(always)]
pub(crate) fn product<A: Axes + ?Sized>(axes: &A, theta: &[f64]) -> Rp {
    let mut t = axes.start();
    for (i, &th) in theta.iter().enumerate() {
        t = axes.step(i, &t, th);
    }
    t
}

/// `C · M` for a transform `C = (R, p)` and a 4×4 `M`, as the 4×4 product would give it
/// (`M`'s bottom row kept as given).
#[inline(always)]
pub(crate) fn rp_mul_matrix(c: &Rp, m: &Matrix4<f64>) -> Matrix4<f64> {
    if m[(3, 0)] == 0.0 && m[(3, 1)] == 0.0 && m[(3, 2)] == 0.0 && m[(3, 3)] == 1.0 {
        return c.mul(&Rp::of(m)).matrix();
    }
    let mut out = *m;
    for j in 0..4 {
        let col = Vector3::new(m[(0, j)], m[(1, j)], m[(2, j)]);
        let top = c.r * col + c.p * m[(3, j)];
        out[(0, j)] = top[0];
        out[(1, j)] = top[1];
        out[(2, j)] = top[2];
    }
    out
}

/// `M · C` for a 4×4 `M` and a transform `C = (R, p)`, as the 4×4 product would give it.
#[inline(always)]
pub(crate) fn matrix_mul_rp(m: &Matrix4<f64>, c: &Rp) -> Matrix4<f64> {
    let mut out = Matrix4::zeros();
    let mr = m.fixed_view::<4, 3>(0, 0);
    out.fixed_view_mut::<4, 3>(0, 0).copy_from(&(mr * c.r));
    out.fixed_view_mut::<4, 1>(0, 3)
        .copy_from(&(mr * c.p + m.fixed_view::<4, 1>(0, 3)));
    out
}

/// The space Jacobian (Eq. 5.11) into `out` (6n numbers, column-major): column i is
/// `[Ad_{e^{[S₁]θ₁} ⋯ e^{[S_{i−1}]θ_{i−1}}}] Sᵢ`. Returns the product of all n
/// exponentials when `full` (the inverse kinematics needs it), else of the first n − 1.
#[inline(always)]
pub(crate) fn jacobian_space<A: Axes + ?Sized>(
    axes: &A,
    theta: &[f64],
    out: &mut [f64],
    full: bool,
) -> Rp {
    let n = theta.len();
    let mut t = axes.start();
    for (i, &th) in theta.iter().enumerate() {
        let col = axes.space_column(i, &t);
        out[6 * i..6 * i + 6].copy_from_slice(col.as_slice());
        if full || i + 1 < n {
            t = axes.step(i, &t, th);
        }
    }
    t
}

/// The body Jacobian (Eq. 5.18) into `out`: column i is
/// `[Ad_{e^{−[Bₙ]θₙ} ⋯ e^{−[B_{i+1}]θ_{i+1}}}] Bᵢ`. Returns `e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ}`
/// when `full`.
#[inline(always)]
pub(crate) fn jacobian_body<A: ExpAxes + ?Sized>(
    axes: &A,
    theta: &[f64],
    out: &mut [f64],
    full: bool,
) -> Rp {
    let n = theta.len();
    let mut u = Rp::IDENTITY;
    for i in (0..n).rev() {
        let b = axes.raw(i);
        let col = if i + 1 == n { b } else { u.inv_ad(&b) };
        out[6 * i..6 * i + 6].copy_from_slice(col.as_slice());
        if full || i > 0 {
            let e = axes.exp(i, theta[i]);
            u = if i + 1 == n { e } else { e.mul(&u) };
        }
    }
    u
}

/// Turns the space Jacobian in `js` (6n numbers, from [`jacobian_space`]) into its time
/// derivative in place: `J̇ᵢ = [ad_{Vᵢ₋₁}] Jᵢ`, `Vᵢ₋₁ = Σ_{k<i} Jₖθ̇ₖ` (`docs/SPEC.md` §10).
pub(crate) fn space_jacobian_dot(js: &mut [f64], dtheta: &[f64]) {
    let mut v = Vector6::zeros();
    for (i, &qd) in dtheta.iter().enumerate() {
        let col = &mut js[6 * i..6 * i + 6];
        let j = Vector6::from_column_slice(col);
        col.copy_from_slice(ad_mul(&v, &j).as_slice());
        v += j * qd;
    }
}

/// Turns the body Jacobian in `jb` (from [`jacobian_body`]) into its time derivative in
/// place: `J̇_{b,i} = −[ad_{Uᵢ}] J_{b,i}`, `Uᵢ = Σ_{k>i} J_{b,k}θ̇ₖ` (`docs/SPEC.md` §10).
pub(crate) fn body_jacobian_dot(jb: &mut [f64], dtheta: &[f64]) {
    let mut u = Vector6::zeros();
    for (i, &qd) in dtheta.iter().enumerate().rev() {
        let col = &mut jb[6 * i..6 * i + 6];
        let j = Vector6::from_column_slice(col);
        col.copy_from_slice((-ad_mul(&u, &j)).as_slice());
        u += j * qd;
    }
}

// ---------------------------------------------------------------------------------------
// The chain of the dynamics.
// ---------------------------------------------------------------------------------------

/// The constants of one joint of the dynamics (§8.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Joint {
    /// `Aᵢ = [Ad_{M_{0,i}⁻¹}] Sᵢ`, the screw axis of joint i in link frame {i}.
    pub(crate) a: Axis,
    /// `M_{i−1,i}`.
    pub(crate) m: Rp,
    /// The symmetric part of `𝒢ᵢ`.
    pub(crate) g: Inertia,
}

/// The joints of already-checked lists, handed to `put` in order (n of them): one pass
/// accumulating `M_{0,i} = M_{0,i−1} M_{i−1,i}` and `Aᵢ = [Ad_{M_{0,i}⁻¹}] Sᵢ`.
#[inline(always)]
pub(crate) fn build_joints(
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &[f64],
    mut put: impl FnMut(usize, Joint),
) {
    let mut m0 = Rp::IDENTITY;
    for (i, g) in glist.iter().enumerate() {
        let mi = Rp::of(&mlist[i]);
        m0 = if i == 0 { mi } else { m0.mul(&mi) };
        let s = Vector6::from_column_slice(&slist[6 * i..6 * i + 6]);
        put(
            i,
            Joint {
                a: Axis::of(m0.inv_ad(&s)),
                m: mi,
                g: Inertia::of(g),
            },
        );
    }
}

/// The per-link workspace of one pass.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Work {
    /// `T_{i−1,i} = M_{i−1,i} e^{[Aᵢ]θᵢ}` (the passes use its inverse `T_{i,i−1}`).
    t: Rp,
    /// `cᵢ = [ad_{Vᵢ}] Aᵢ θ̇ᵢ`.
    c: Vector6<f64>,
    /// The RNEA: `𝒢ᵢV̇ᵢ − [ad_{Vᵢ}]ᵀ𝒢ᵢVᵢ`; the ABA: the bias wrench `−[ad_{Vᵢ}]ᵀ𝒢ᵢVᵢ`.
    pa: Vector6<f64>,
    /// ABA: `Uᵢ = Iᴬᵢ Aᵢ`.
    uu: Vector6<f64>,
    /// ABA: `Dᵢ = Aᵢᵀ Iᴬᵢ Aᵢ`.
    d: f64,
    /// ABA: `uᵢ = τᵢ − Aᵢᵀ pᴬᵢ`.
    u: f64,
}

const ZERO6: Vector6<f64> = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);

impl Work {
    /// The initial value of a workspace entry.
    pub(crate) const ZERO: Work = Work {
        t: Rp::IDENTITY,
        c: ZERO6,
        pa: ZERO6,
        uu: ZERO6,
        d: 0.0,
        u: 0.0,
    };
}

/// Number of links kept on the stack by the per-call workspaces (heap beyond).
pub(crate) const STACK_LINKS: usize = 8;

/// Relative threshold of the ABA's singularity test (`docs/SPEC.md` §2 and §6 rule 1):
/// `Dᵢ ≤ 64ε · max|Iᴬᵢ| · ‖Aᵢ‖₁²` means `Dᵢ` is zero (or negative) up to the rounding of
/// the inertias: the mass matrix is not positive definite.
pub(crate) const SINGULAR_RTOL: f64 = 64.0 * f64::EPSILON;

/// A chain for the dynamics: its joints and `M_{n,n+1}` (whose inverse maps `F_tip` into
/// frame {n}).
#[derive(Clone, Debug)]
pub(crate) struct Chain<J> {
    /// The joints (a `Vec` or a borrowed slice).
    pub(crate) joints: J,
    /// `M_{n,n+1}`.
    pub(crate) tip: Rp,
}

impl Chain<Vec<Joint>> {
    /// The chain of already-checked lists, kept (for `Model` and the trajectory functions).
    pub(crate) fn build(mlist: &[Matrix4<f64>], glist: &[Matrix6<f64>], slist: &[f64]) -> Self {
        let n = glist.len();
        let mut joints = Vec::with_capacity(n);
        build_joints(mlist, glist, slist, |_, j| joints.push(j));
        Chain {
            joints,
            tip: Rp::of(&mlist[n]),
        }
    }
}

/// Runs `f` on the chain of already-checked lists and a workspace, both on the stack for
/// up to [`STACK_LINKS`] links (one heap allocation each beyond).
#[inline(always)]
pub(crate) fn with_chain<R>(
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &[f64],
    f: impl FnOnce(&Chain<&[Joint]>, &mut [Work]) -> R,
) -> R {
    let n = glist.len();
    // The joints are written once each before use, so the stack buffer is not zeroed first.
    let mut js = [const { MaybeUninit::<Joint>::uninit() }; STACK_LINKS];
    let mut ws = [Work::ZERO; STACK_LINKS];
    let (mut jh, mut wh) = (Vec::new(), Vec::new());
    let (joints, work): (&[Joint], &mut [Work]) = if n <= STACK_LINKS {
        build_joints(mlist, glist, slist, |i, j| {
            js[i].write(j);
        });
        // SAFETY: `build_joints` wrote entries 0..n (one per inertia of the checked Glist,
        // n = glist.len() ≤ STACK_LINKS); `MaybeUninit<Joint>` has the layout of `Joint`, and
        // `Joint` is `Copy` (nothing to drop).
        let init = unsafe { &*(std::ptr::from_ref(&js[..n]) as *const [Joint]) };
        (init, &mut ws[..n])
    } else {
        jh.reserve_exact(n);
        build_joints(mlist, glist, slist, |_, j| jh.push(j));
        wh.resize(n, Work::ZERO);
        (&jh, &mut wh)
    };
    f(
        &Chain {
            joints,
            tip: Rp::of(&mlist[n]),
        },
        work,
    )
}

impl<J: AsRef<[Joint]>> Chain<J> {
    /// `T_{i−1,i} = M_{i−1,i} e^{[Aᵢ]θᵢ}`, the inverse of Eq. 8.50's `T_{i,i−1}`.
    #[inline(always)]
    fn joint_transform(j: &Joint, th: f64) -> Rp {
        j.m.mul(&j.a.e.exp(th))
    }

    /// Forward pass, transforms only (Eq. 8.50).
    #[inline]
    fn transforms(&self, work: &mut [Work], theta: &[f64]) {
        for ((j, w), &th) in self.joints.as_ref().iter().zip(work.iter_mut()).zip(theta) {
            w.t = Self::joint_transform(j, th);
        }
    }

    /// Forward pass with velocities: Eqs. 8.50–8.51 and the velocity-product term of 8.52.
    /// Stores `Vᵢ`'s contributions `cᵢ = [ad_{Vᵢ}]Aᵢθ̇ᵢ` and `−[ad_{Vᵢ}]ᵀ𝒢ᵢVᵢ` (in `pa`).
    #[inline]
    fn velocities(&self, work: &mut [Work], theta: &[f64], dtheta: &[f64]) {
        let mut v = Vector6::zeros();
        for (i, (j, w)) in self.joints.as_ref().iter().zip(work.iter_mut()).enumerate() {
            w.t = Self::joint_transform(j, theta[i]);
            let dq = dtheta[i];
            v = w.t.inv_ad(&v) + j.a.s * dq;
            w.c = ad_mul(&v, &j.a.s) * dq;
            w.pa = -ad_tr_mul(&v, &j.g.mul(&v));
        }
    }

    /// The RNEA (Eqs. 8.50–8.54): joint forces for the given motion, gravity and tip
    /// wrench, `None` standing for a zero vector. Writes n torques into `out`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn rnea(
        &self,
        work: &mut [Work],
        theta: &[f64],
        dtheta: Option<&[f64]>,
        ddtheta: Option<&[f64]>,
        g: &Vector3<f64>,
        ftip: Option<&Vector6<f64>>,
        out: &mut [f64],
    ) {
        let joints = self.joints.as_ref();
        let n = joints.len();
        // Forward pass (Eqs. 8.50–8.52), V₀ = 0, V̇₀ = (0, −g).
        let mut v = Vector6::zeros();
        let mut vd = join(&Vector3::zeros(), &(-g));
        for (i, (j, w)) in joints.iter().zip(work.iter_mut()).enumerate() {
            w.t = Self::joint_transform(j, theta[i]);
            vd = w.t.inv_ad(&vd);
            if let Some(dth) = dtheta {
                let dq = dth[i];
                v = w.t.inv_ad(&v) + j.a.s * dq;
                vd += ad_mul(&v, &j.a.s) * dq;
            }
            if let Some(dd) = ddtheta {
                vd += j.a.s * dd[i];
            }
            let mut f = j.g.mul(&vd);
            if dtheta.is_some() {
                f -= ad_tr_mul(&v, &j.g.mul(&v));
            }
            w.pa = f;
        }
        // Backward wrenches (Eqs. 8.53–8.54), F_{n+1} = F_tip.
        let mut f = match ftip {
            Some(ft) => self.tip.inv_ad_tr(ft),
            None => Vector6::zeros(),
        };
        for i in (0..n).rev() {
            if i + 1 < n {
                f = work[i + 1].t.inv_ad_tr(&f);
            }
            f += work[i].pa;
            out[i] = f.dot(&joints[i].a.s);
        }
    }

    /// The composite-rigid-body algorithm: `M(θ)` (n×n, exactly symmetric) into `out`
    /// (n² numbers, column-major):
    /// `Iᶜᵢ = 𝒢ᵢ + [Ad_{T_{i+1,i}}]ᵀ Iᶜᵢ₊₁ [Ad_{T_{i+1,i}}]`, `M_{ji} = Aⱼᵀ [Ad_{T_{i,j}}]ᵀ Iᶜᵢ Aᵢ`.
    pub(crate) fn crba(&self, work: &mut [Work], theta: &[f64], out: &mut [f64]) {
        self.transforms(work, theta);
        self.crba_at(work, out);
    }

    /// [`Chain::crba`] on the transforms already in `work` (a pass at the same θ wrote them).
    fn crba_at(&self, work: &[Work], out: &mut [f64]) {
        let joints = self.joints.as_ref();
        let n = joints.len();
        if n == 0 {
            return;
        }
        let mut ic = joints[n - 1].g;
        for i in (0..n).rev() {
            let mut f = ic.mul(&joints[i].a.s);
            out[i + n * i] = joints[i].a.s.dot(&f);
            for j in (0..i).rev() {
                f = work[j + 1].t.inv_ad_tr(&f);
                let mji = joints[j].a.s.dot(&f);
                out[j + n * i] = mji;
                out[i + n * j] = mji;
            }
            if i > 0 {
                ic = ic.inward(&work[i].t, &joints[i - 1].g);
            }
        }
    }

    /// The articulated-body algorithm: θ̈ for the given torques into `out`. Fails with
    /// [`Error::Singular`] (naming `function`) when an articulated inertia
    /// `Dᵢ = Aᵢᵀ Iᴬᵢ Aᵢ` is not positive ([`SINGULAR_RTOL`]).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn aba(
        &self,
        function: &'static str,
        work: &mut [Work],
        theta: &[f64],
        dtheta: &[f64],
        tau: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        out: &mut [f64],
    ) -> Result<()> {
        self.velocities(work, theta, dtheta);
        let joints = self.joints.as_ref();
        let n = joints.len();
        if n == 0 {
            return Ok(());
        }
        // Inward pass from Iᴬₙ = 𝒢ₙ, pᴬₙ = −[ad_{Vₙ}]ᵀ𝒢ₙVₙ + [Ad_{T_{n+1,n}}]ᵀF_tip.
        let mut ia = joints[n - 1].g.matrix();
        let mut pa = work[n - 1].pa + self.tip.inv_ad_tr(ftip);
        for i in (0..n).rev() {
            let a = joints[i].a.s;
            let uu = ia * a;
            let d = a.dot(&uu);
            let l1: f64 = a.iter().map(|x| x.abs()).sum();
            let scale = amax_lanes(&ia) * l1 * l1;
            if scale.is_finite() && d <= SINGULAR_RTOL * scale {
                return Err(Error::singular(
                    function,
                    format!(
                        "the mass matrix is not positive definite: the articulated inertia of \
                         joint {} is {} (Aᵢᵀ Iᴬᵢ Aᵢ must be > 0)",
                        i + 1,
                        crate::checks::fmt_g(d)
                    ),
                ));
            }
            let u = tau[i] - a.dot(&pa);
            let w = &mut work[i];
            w.uu = uu;
            w.d = d;
            w.u = u;
            if i > 0 {
                let (t, c) = (w.t, w.c);
                let inv_d = 1.0 / d;
                let iam = ia - uu * (uu.transpose() * inv_d);
                let pam = pa + iam * c + uu * (u * inv_d);
                ia = joints[i - 1].g.matrix() + t.inv_congruence(&iam);
                pa = work[i - 1].pa + t.inv_ad_tr(&pam);
            }
        }
        // Outward pass: accelerations.
        let mut vd = join(&Vector3::zeros(), &(-g));
        for ((j, w), q) in joints.iter().zip(work.iter()).zip(out.iter_mut()) {
            vd = w.t.inv_ad(&vd) + w.c;
            let qdd = (w.u - w.uu.dot(&vd)) / w.d;
            *q = qdd;
            vd += j.a.s * qdd;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// The derivatives of the dynamics (docs/SPEC.md §10).
// ---------------------------------------------------------------------------------------

/// The scratch of [`Chain::rnea_derivatives`] for n joints: four 6-vectors per pair
/// (link i, joint k ≤ i) — `∂Vᵢ/∂θₖ`, `∂Vᵢ/∂θ̇ₖ`, `∂V̇ᵢ/∂θₖ`, `∂V̇ᵢ/∂θ̇ₖ` — then per link `Vᵢ`
/// and `𝒢ᵢVᵢ`, then the 2n running wrench derivatives. `None` when the count overflows.
pub(crate) fn derivative_scratch_len(n: usize) -> Option<usize> {
    let pairs = n.checked_mul(n.checked_add(1)?)? / 2;
    pairs.checked_mul(4)?.checked_add(n.checked_mul(4)?)
}

/// A zeroed vector of `len` 6-vectors, reserved fallibly ([`Error::InvalidArgument`] naming
/// `function` when it cannot be allocated).
pub(crate) fn alloc_vectors(function: &'static str, n: usize) -> Result<Vec<Vector6<f64>>> {
    let mut v = Vec::new();
    match derivative_scratch_len(n) {
        Some(len) if v.try_reserve_exact(len).is_ok() => {
            v.resize(len, ZERO6);
            Ok(v)
        }
        _ => Err(Error::invalid(
            function,
            format!("the derivatives' workspace for {n} joints is too large to allocate"),
        )),
    }
}

/// With `m` = M (n², column-major, positive definite): `dq ← −M⁻¹dq`, `dqd ← −M⁻¹dqd`,
/// `minv ← M⁻¹` (made exactly symmetric), by one Cholesky factorisation (nalgebra's, on a
/// fixed-size N×N for the chains of up to [`STACK_LINKS`] joints), its inverse and two
/// fixed-size products. `false` when M is not
/// positive definite to working precision.
fn spd_solve_fixed<const N: usize>(
    m: &[f64],
    dq: &mut [f64],
    dqd: &mut [f64],
    minv: &mut [f64],
) -> bool {
    let Some(ch) = nalgebra::SMatrix::<f64, N, N>::from_column_slice(m).cholesky() else {
        return false;
    };
    let mut inv = ch.inverse();
    // Exactly symmetric: the mean of each pair.
    for i in 0..N {
        for k in 0..i {
            let s = 0.5 * (inv[(i, k)] + inv[(k, i)]);
            inv[(i, k)] = s;
            inv[(k, i)] = s;
        }
    }
    for out in [dq, dqd] {
        let x = -(inv * nalgebra::SMatrix::<f64, N, N>::from_column_slice(out));
        out.copy_from_slice(x.as_slice());
    }
    minv.copy_from_slice(inv.as_slice());
    true
}

/// [`spd_solve_fixed`] for any n, factorising `m`'s own storage in place (it holds the
/// Cholesky factor afterwards): no allocation.
fn spd_solve_dyn(
    n: usize,
    m: &mut Vec<f64>,
    dq: &mut [f64],
    dqd: &mut [f64],
    minv: &mut [f64],
) -> bool {
    let Some(ch) = Cholesky::new(DMatrix::from_vec(n, n, core::mem::take(m))) else {
        return false;
    };
    for out in [dq, dqd] {
        let mut x = DMatrixViewMut::from_slice(out, n, n);
        ch.solve_mut(&mut x);
        x.neg_mut();
    }
    minv.fill(0.0);
    for i in 0..n {
        minv[i + n * i] = 1.0;
    }
    ch.solve_mut(&mut DMatrixViewMut::from_slice(minv, n, n));
    for i in 0..n {
        for k in 0..i {
            let s = 0.5 * (minv[i + n * k] + minv[k + n * i]);
            minv[i + n * k] = s;
            minv[k + n * i] = s;
        }
    }
    *m = ch.unpack().data.into();
    true
}

impl<J: AsRef<[Joint]>> Chain<J> {
    /// The partial derivatives of the RNEA's τ (Eqs. 8.50–8.54) with respect to θ and θ̇,
    /// into `dq` and `dqd` (n² numbers each, column-major, entry (i, k) = `∂τᵢ/∂θₖ`,
    /// `∂τᵢ/∂θ̇ₖ`); `scratch` holds [`derivative_scratch_len`]`(n)` vectors. With
    /// `transforms_ready`, `work` already holds the transforms at `theta` (the ABA wrote them).
    ///
    /// Forward, for k ≤ i (zero for k > i), differentiating Eqs. 8.50–8.51 term by term with
    /// `∂([Ad_{T_{i,i−1}}]X)/∂θᵢ = [ad_{[Ad_{T_{i,i−1}}]X}]Aᵢ`:
    /// `∂Vᵢ/∂θₖ = Ad ∂V_{i−1}/∂θₖ` (k < i), `[ad_{Wᵢ}]Aᵢ` (k = i, `Wᵢ = Ad V_{i−1}`);
    /// `∂Vᵢ/∂θ̇ₖ = Ad ∂V_{i−1}/∂θ̇ₖ` (k < i), `Aᵢ` (k = i);
    /// `∂V̇ᵢ/∂x = Ad ∂V̇_{i−1}/∂x + [ad_{∂Vᵢ/∂x}]Aᵢθ̇ᵢ`, plus `[ad_{Ad V̇_{i−1}}]Aᵢ` for
    /// x = θᵢ and `[ad_{Vᵢ}]Aᵢ` for x = θ̇ᵢ.
    /// Backward, from `∂F_{n+1} = 0`: `∂Fᵢ/∂x = Adᵀ ∂F_{i+1}/∂x + 𝒢ᵢ∂V̇ᵢ/∂x
    /// − [ad_{∂Vᵢ/∂x}]ᵀ𝒢ᵢVᵢ − [ad_{Vᵢ}]ᵀ𝒢ᵢ∂Vᵢ/∂x`, plus `−Adᵀ[ad_{A_{i+1}}]ᵀF_{i+1}` for
    /// x = θ_{i+1}; `∂τᵢ/∂x = Aᵢᵀ ∂Fᵢ/∂x`. O(n²).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn rnea_derivatives(
        &self,
        work: &mut [Work],
        scratch: &mut [Vector6<f64>],
        transforms_ready: bool,
        theta: &[f64],
        dtheta: &[f64],
        ddtheta: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dq: &mut [f64],
        dqd: &mut [f64],
    ) {
        let joints = self.joints.as_ref();
        let n = joints.len();
        if n == 0 {
            return;
        }
        let npairs = n * (n + 1) / 2;
        let (pairs, rest) = scratch.split_at_mut(4 * npairs);
        let (lv, rest) = rest.split_at_mut(n);
        let (lh, rest) = rest.split_at_mut(n);
        let (dfq, rest) = rest.split_at_mut(n);
        let dfd = &mut rest[..n];
        // Forward pass: the RNEA's twists and accelerations with their derivatives.
        let mut v = ZERO6;
        let mut vd = join(&Vector3::zeros(), &(-g));
        for (i, (j, w)) in joints.iter().zip(work.iter_mut()).enumerate() {
            let t = if transforms_ready {
                w.t
            } else {
                let t = Self::joint_transform(j, theta[i]);
                w.t = t;
                t
            };
            let a = j.a.s;
            let qd = dtheta[i];
            let wv = t.inv_ad(&v);
            let wa = t.inv_ad(&vd);
            v = wv + a * qd;
            let adva = ad_mul(&v, &a);
            vd = wa + adva * qd + a * ddtheta[i];
            let h = j.g.mul(&v);
            lv[i] = v;
            lh[i] = h;
            w.pa = j.g.mul(&vd) - ad_tr_mul(&v, &h);
            let row = 4 * (i * (i + 1) / 2);
            if i > 0 {
                let prev = 4 * ((i - 1) * i / 2);
                for k in 0..i {
                    let (p, q) = (prev + 4 * k, row + 4 * k);
                    let dvq = t.inv_ad(&pairs[p]);
                    let dvd = t.inv_ad(&pairs[p + 1]);
                    pairs[q + 2] = t.inv_ad(&pairs[p + 2]) + ad_mul(&dvq, &a) * qd;
                    pairs[q + 3] = t.inv_ad(&pairs[p + 3]) + ad_mul(&dvd, &a) * qd;
                    pairs[q] = dvq;
                    pairs[q + 1] = dvd;
                }
            }
            let q = row + 4 * i;
            let dvq = ad_mul(&wv, &a);
            pairs[q] = dvq;
            pairs[q + 1] = a;
            pairs[q + 2] = ad_mul(&wa, &a) + ad_mul(&dvq, &a) * qd;
            pairs[q + 3] = adva;
        }
        // Backward pass: the wrenches and their derivatives, F_{n+1} = F_tip.
        dfq.fill(ZERO6);
        dfd.fill(ZERO6);
        let mut f = self.tip.inv_ad_tr(ftip);
        for i in (0..n).rev() {
            if i + 1 < n {
                let t1 = work[i + 1].t;
                for x in dfq.iter_mut().chain(dfd.iter_mut()) {
                    *x = t1.inv_ad_tr(x);
                }
                dfq[i + 1] -= t1.inv_ad_tr(&ad_tr_mul(&joints[i + 1].a.s, &f));
                f = t1.inv_ad_tr(&f);
            }
            f += work[i].pa;
            let (gi, vi, hi) = (&joints[i].g, lv[i], lh[i]);
            let row = 4 * (i * (i + 1) / 2);
            for k in 0..=i {
                let p = &pairs[row + 4 * k..row + 4 * k + 4];
                dfq[k] += gi.mul(&p[2]) - ad_tr_mul(&p[0], &hi) - ad_tr_mul(&vi, &gi.mul(&p[0]));
                dfd[k] += gi.mul(&p[3]) - ad_tr_mul(&p[1], &hi) - ad_tr_mul(&vi, &gi.mul(&p[1]));
            }
            let a = &joints[i].a.s;
            for k in 0..n {
                dq[i + n * k] = a.dot(&dfq[k]);
                dqd[i + n * k] = a.dot(&dfd[k]);
            }
        }
    }

    /// The partial derivatives of the ABA's θ̈ = FD(θ, θ̇, τ) into `dq`, `dqd` (n² each,
    /// entry (i, k) = `∂θ̈ᵢ/∂θₖ`, `∂θ̈ᵢ/∂θ̇ₖ`) and `minv` (`∂θ̈/∂τ = M(θ)⁻¹`, exactly
    /// symmetric), differentiating `M(θ)θ̈ + h(θ, θ̇) = τ`: `∂θ̈/∂x = −M⁻¹ ∂τ/∂x` with `∂τ/∂x`
    /// the RNEA's derivatives at θ̈ = FD(θ, θ̇, τ) ([`Chain::rnea_derivatives`]), `M` by the
    /// CRBA and its Cholesky factor. The ABA runs first, so a mass matrix that is not
    /// positive definite fails with ForwardDynamics's [`Error::Singular`] (naming
    /// `function`). `qdd` receives θ̈ (n numbers); `m` is n² numbers of scratch.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn aba_derivatives(
        &self,
        function: &'static str,
        work: &mut [Work],
        scratch: &mut [Vector6<f64>],
        m: &mut Vec<f64>,
        qdd: &mut [f64],
        theta: &[f64],
        dtheta: &[f64],
        tau: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dq: &mut [f64],
        dqd: &mut [f64],
        minv: &mut [f64],
    ) -> Result<()> {
        let n = self.joints.as_ref().len();
        self.aba(function, work, theta, dtheta, tau, g, ftip, qdd)?;
        if n == 0 {
            return Ok(());
        }
        self.rnea_derivatives(work, scratch, true, theta, dtheta, qdd, g, ftip, dq, dqd);
        m.resize(n * n, 0.0);
        self.crba_at(work, m);
        if !crate::spatial::all_finite(m) {
            // A non-finite θ propagates (docs/SPEC.md §3 rule 11) instead of failing.
            for x in dq.iter_mut().chain(dqd.iter_mut()).chain(minv.iter_mut()) {
                *x = f64::NAN;
            }
            return Ok(());
        }
        let solved = match n {
            1 => spd_solve_fixed::<1>(m, dq, dqd, minv),
            2 => spd_solve_fixed::<2>(m, dq, dqd, minv),
            3 => spd_solve_fixed::<3>(m, dq, dqd, minv),
            4 => spd_solve_fixed::<4>(m, dq, dqd, minv),
            5 => spd_solve_fixed::<5>(m, dq, dqd, minv),
            6 => spd_solve_fixed::<6>(m, dq, dqd, minv),
            7 => spd_solve_fixed::<7>(m, dq, dqd, minv),
            8 => spd_solve_fixed::<8>(m, dq, dqd, minv),
            _ => spd_solve_dyn(n, &mut *m, dq, dqd, minv),
        };
        if !solved {
            return Err(Error::singular(
                function,
                "the mass matrix is not positive definite (its Cholesky factorisation fails)",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rigid_body::{adjoint, matrix_exp6, vec_to_se3};

    /// The local-axis form gives the product of the matrix exponentials and the space
    /// Jacobian's columns `[Ad_{T_{i−1}}]Sᵢ`, for axes along and off the coordinate axes,
    /// with pitch, of non-unit ω, prismatic and zero, one whose v/‖ω‖ overflows, and a tail.
    #[test]
    fn local_axes_are_the_product_of_exponentials() {
        let cols: [[f64; 6]; 8] = [
            [0.0, 0.0, 1.0, 0.0, -0.3, 0.0],
            [1.0, 0.0, 0.0, 0.0, 0.2, 0.1],
            [0.6, 0.0, 0.8, 0.3, 2.0, -0.5],
            [0.0, 0.0, 0.0, 0.3, -0.4, 1.2],
            [0.0, 3.0, 0.0, 1.0, 0.0, 0.4],
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.95, -0.1, 0.3, 0.2, 0.2, 0.2],
            [0.0, 0.0, 1e-310, 1.0, 0.0, 0.0],
        ];
        let slist: Vec<f64> = cols.iter().flatten().copied().collect();
        let tail = Rp::of(&matrix_exp6(&vec_to_se3(&Vector6::new(
            0.2, -0.1, 0.4, 1.0, 0.5, -2.0,
        ))));
        let local = LocalAxes::build(&slist, &tail);
        for k in 0..5 {
            let theta: Vec<f64> = (0..8)
                .map(|i| 0.7 * i as f64 - 2.0 + 0.9 * k as f64)
                .collect();
            let mut t = Matrix4::identity();
            let mut want = vec![0.0; 48];
            for (i, c) in cols.iter().enumerate() {
                let s = Vector6::from_column_slice(c);
                want[6 * i..6 * i + 6].copy_from_slice((adjoint(&t) * s).as_slice());
                t *= matrix_exp6(&vec_to_se3(&(s * theta[i])));
            }
            let t = t * tail.matrix();
            let got = product(&local, &theta).matrix();
            assert!((got - t).amax() < 1e-13, "{got} vs {t}");
            let mut js = vec![0.0; 48];
            jacobian_space(&local, &theta, &mut js, false);
            for (a, b) in js.iter().zip(&want) {
                assert!((a - b).abs() < 1e-13, "{a} vs {b}");
            }
        }
        assert_eq!(product(&LocalAxes::build(&[], &tail), &[]), tail);
    }
}
