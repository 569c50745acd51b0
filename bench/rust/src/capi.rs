//! The C ABI's side of the benchmark: one function per benchmarked call of
//! `modern_robotics_capi` (the reference-shaped `mr_*` functions on column-major buffers,
//! and the `mr_model` handle), the output buffers they write into, and the pre-timing
//! check against the Python reference's outputs. Shared by the criterion bench
//! (`benches/capi.rs`) and the interleaved worker (`src/bin/mr_bench_worker.rs`).

use crate::{Checker, Robot, IK_TOL, TOL};
use modern_robotics_capi as c;
use modern_robotics_capi::mr_status;

/// Output buffers, allocated once, before timing.
#[derive(Debug, Clone)]
pub struct Bufs {
    /// A 4×4 result.
    pub m4: [f64; 16],
    /// A 6×n Jacobian.
    pub jac: Vec<f64>,
    /// An n-vector result.
    pub th: Vec<f64>,
    /// An n×n result.
    pub nn: Vec<f64>,
    /// IKinSpace's success flag.
    pub ok: bool,
    /// The derivative rows' n×n results: ∂τ/∂θ or ∂θ̈/∂θ, ∂τ/∂θ̇ or ∂θ̈/∂θ̇, M⁻¹.
    pub d: [Vec<f64>; 3],
}

impl Bufs {
    /// Buffers for a robot of `n` joints.
    pub fn new(n: usize) -> Self {
        Self {
            m4: [0.0; 16],
            jac: vec![0.0; 6 * n],
            th: vec![0.0; n],
            nn: vec![0.0; n * n],
            ok: false,
            d: [vec![0.0; n * n], vec![0.0; n * n], vec![0.0; n * n]],
        }
    }
}

/// Panics unless the status is `MR_STATUS_OK` (a check-time helper; timed calls return the status).
pub fn ok(st: mr_status) {
    assert_eq!(st, mr_status::MR_STATUS_OK, "C ABI call failed");
}

/// `mr_matrix_exp6` on state `s` (Eq. 3.88).
#[inline(always)]
pub fn exp6(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    // SAFETY: 16 doubles in, 16 out.
    unsafe { c::mr_matrix_exp6(r.flat.se3mat[s].as_ptr(), b.m4.as_mut_ptr()) }
}

/// `mr_matrix_log6` on state `s` (Algorithm of §3.3.3.2).
#[inline(always)]
pub fn log6(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    // SAFETY: 16 doubles in, 16 out.
    unsafe { c::mr_matrix_log6(r.flat.t[s].as_ptr(), b.m4.as_mut_ptr()) }
}

/// `mr_fkin_space` on state `s` (the product of exponentials, Eq. 4.14).
#[inline(always)]
pub fn fk(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let th = &r.thetalist[s];
    // SAFETY: every buffer holds the number of doubles its size says.
    unsafe {
        c::mr_fkin_space(
            r.flat.m.as_ptr(),
            r.flat.slist.as_ptr(),
            6,
            r.n,
            th.as_ptr(),
            th.len(),
            b.m4.as_mut_ptr(),
        )
    }
}

/// `mr_jacobian_space` on state `s` (Eq. 5.11).
#[inline(always)]
pub fn jac(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let th = &r.thetalist[s];
    // SAFETY: as above.
    unsafe {
        c::mr_jacobian_space(
            r.flat.slist.as_ptr(),
            6,
            r.n,
            th.as_ptr(),
            th.len(),
            b.jac.as_mut_ptr(),
            b.jac.len(),
        )
    }
}

/// `mr_ikin_space` on state `s` (Newton–Raphson, §6.2).
#[inline(always)]
pub fn ik(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let th0 = &r.thetalist0[s];
    // SAFETY: as above.
    unsafe {
        c::mr_ikin_space(
            r.flat.slist.as_ptr(),
            6,
            r.n,
            r.flat.m.as_ptr(),
            r.flat.tsd[s].as_ptr(),
            th0.as_ptr(),
            th0.len(),
            r.eomg,
            r.ev,
            b.th.as_mut_ptr(),
            b.th.len(),
            &mut b.ok,
        )
    }
}

/// `mr_inverse_dynamics` on state `s` (recursive Newton–Euler, §8.3.2).
#[inline(always)]
pub fn id(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, ddth) = (&r.thetalist[s], &r.dthetalist[s], &r.ddthetalist[s]);
    // SAFETY: as above.
    unsafe {
        c::mr_inverse_dynamics(
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            ddth.as_ptr(),
            ddth.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            r.flat.mlist.as_ptr(),
            r.n + 1,
            r.flat.glist.as_ptr(),
            r.n,
            r.flat.slist.as_ptr(),
            6,
            r.n,
            b.th.as_mut_ptr(),
            b.th.len(),
        )
    }
}

/// `mr_mass_matrix` on state `s` (M(θ) of Eq. 8.1, column by column, §8.4).
#[inline(always)]
pub fn mass(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let th = &r.thetalist[s];
    // SAFETY: as above.
    unsafe {
        c::mr_mass_matrix(
            th.as_ptr(),
            th.len(),
            r.flat.mlist.as_ptr(),
            r.n + 1,
            r.flat.glist.as_ptr(),
            r.n,
            r.flat.slist.as_ptr(),
            6,
            r.n,
            b.nn.as_mut_ptr(),
            b.nn.len(),
        )
    }
}

/// `mr_forward_dynamics` on state `s` (θ̈ from Eq. 8.1, §8.5).
#[inline(always)]
pub fn fd(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, tau) = (&r.thetalist[s], &r.dthetalist[s], &r.taulist[s]);
    // SAFETY: as above.
    unsafe {
        c::mr_forward_dynamics(
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            tau.as_ptr(),
            tau.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            r.flat.mlist.as_ptr(),
            r.n + 1,
            r.flat.glist.as_ptr(),
            r.n,
            r.flat.slist.as_ptr(),
            6,
            r.n,
            b.th.as_mut_ptr(),
            b.th.len(),
        )
    }
}

/// Checks every reference-shaped C ABI call on every state against the reference's
/// outputs; true if all agree (each function's verdict is printed).
pub fn check(r: &Robot) -> bool {
    let e = &r.expected;
    let mut b = Bufs::new(r.n);
    let mut cx = Checker::new("MatrixExp6", TOL);
    let mut cl = Checker::new("MatrixLog6", TOL);
    let mut cf = Checker::new("FKinSpace", TOL);
    let mut cj = Checker::new("JacobianSpace", TOL);
    let mut ci = Checker::new("IKinSpace", IK_TOL);
    let mut cd = Checker::new("InverseDynamics", TOL);
    let mut cm = Checker::new("MassMatrix", TOL);
    let mut ca = Checker::new("ForwardDynamics", TOL);
    for s in 0..r.count() {
        let at = format!("{} state {s}", r.name);
        ok(exp6(r, s, &mut b));
        cx.slice(&b.m4, e.exp6[s].as_slice(), &at);
        ok(log6(r, s, &mut b));
        cl.slice(&b.m4, e.log6[s].as_slice(), &at);
        ok(fk(r, s, &mut b));
        cf.slice(&b.m4, e.fk[s].as_slice(), &at);
        ok(jac(r, s, &mut b));
        cj.slice(&b.jac, e.jac[s].as_slice(), &at);
        ok(ik(r, s, &mut b));
        ci.slice(&b.th, e.ik[s].as_slice(), &at);
        ci.value(
            f64::from(u8::from(b.ok)),
            f64::from(u8::from(e.ik_success[s])),
            &at,
        );
        ok(id(r, s, &mut b));
        cd.slice(&b.th, e.id[s].as_slice(), &at);
        ok(mass(r, s, &mut b));
        cm.slice(&b.nn, e.mass[s].as_slice(), &at);
        ok(fd(r, s, &mut b));
        ca.slice(&b.th, e.fd[s].as_slice(), &at);
    }
    [cx, cl, cf, cj, ci, cd, cm, ca]
        .iter()
        .map(|c| c.report("capi", &r.name, r.count()))
        .collect::<Vec<_>>()
        .into_iter()
        .all(|v| v)
}

/// The C ABI's reusable model handle (`mr_model_new` … `mr_model_free`), built once per
/// robot; every call reads the inputs through the handle's own buffers and writes the
/// caller's output buffer.
#[derive(Debug)]
pub struct ModelHandle {
    h: *mut c::mr_model,
}

impl ModelHandle {
    /// `mr_model_new` on the robot's M, Slist, Mlist and Glist.
    ///
    /// # Panics
    ///
    /// If the C ABI refuses the robot (the states file's robots are always valid).
    pub fn new(r: &Robot) -> Self {
        let mut h = std::ptr::null_mut();
        // SAFETY: every buffer holds the number of doubles its size says; `h` is writable.
        let st = unsafe {
            c::mr_model_new(
                r.flat.m.as_ptr(),
                r.flat.slist.as_ptr(),
                6,
                r.n,
                r.flat.mlist.as_ptr(),
                r.n + 1,
                r.flat.glist.as_ptr(),
                r.n,
                &mut h,
            )
        };
        ok(st);
        Self { h }
    }
}

impl Drop for ModelHandle {
    fn drop(&mut self) {
        // SAFETY: the handle came from `mr_model_new` and is released once.
        unsafe { c::mr_model_free(self.h) }
    }
}

/// `mr_model_fkin_space` on state `s`.
#[inline(always)]
pub fn model_fk(m: &ModelHandle, r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let th = &r.thetalist[s];
    // SAFETY: a live handle; the buffers hold the doubles their sizes say.
    unsafe { c::mr_model_fkin_space(m.h, th.as_ptr(), th.len(), b.m4.as_mut_ptr()) }
}

/// `mr_model_jacobian_space` on state `s`.
#[inline(always)]
pub fn model_jac(m: &ModelHandle, r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let th = &r.thetalist[s];
    // SAFETY: as above.
    unsafe {
        c::mr_model_jacobian_space(m.h, th.as_ptr(), th.len(), b.jac.as_mut_ptr(), b.jac.len())
    }
}

/// `mr_model_inverse_dynamics` on state `s`.
#[inline(always)]
pub fn model_id(m: &ModelHandle, r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, ddth) = (&r.thetalist[s], &r.dthetalist[s], &r.ddthetalist[s]);
    // SAFETY: as above.
    unsafe {
        c::mr_model_inverse_dynamics(
            m.h,
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            ddth.as_ptr(),
            ddth.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            b.th.as_mut_ptr(),
            b.th.len(),
        )
    }
}

/// `mr_model_mass_matrix` on state `s`.
#[inline(always)]
pub fn model_mass(m: &ModelHandle, r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let th = &r.thetalist[s];
    // SAFETY: as above.
    unsafe { c::mr_model_mass_matrix(m.h, th.as_ptr(), th.len(), b.nn.as_mut_ptr(), b.nn.len()) }
}

/// `mr_model_forward_dynamics` on state `s`.
#[inline(always)]
pub fn model_fd(m: &ModelHandle, r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, tau) = (&r.thetalist[s], &r.dthetalist[s], &r.taulist[s]);
    // SAFETY: as above.
    unsafe {
        c::mr_model_forward_dynamics(
            m.h,
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            tau.as_ptr(),
            tau.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            b.th.as_mut_ptr(),
            b.th.len(),
        )
    }
}

/// Checks the C ABI's model handle on every state against the reference's outputs; true if
/// all agree (each function's verdict is printed).
pub fn check_model(r: &Robot) -> bool {
    let e = &r.expected;
    let m = ModelHandle::new(r);
    let mut b = Bufs::new(r.n);
    let mut cf = Checker::new("Model FKinSpace", TOL);
    let mut cj = Checker::new("Model Jacobian", TOL);
    let mut cd = Checker::new("Model InvDyn", TOL);
    let mut cm = Checker::new("Model MassMatrix", TOL);
    let mut ca = Checker::new("Model FwdDyn", TOL);
    for s in 0..r.count() {
        let at = format!("{} state {s}", r.name);
        ok(model_fk(&m, r, s, &mut b));
        cf.slice(&b.m4, e.fk[s].as_slice(), &at);
        ok(model_jac(&m, r, s, &mut b));
        cj.slice(&b.jac, e.jac[s].as_slice(), &at);
        ok(model_id(&m, r, s, &mut b));
        cd.slice(&b.th, e.id[s].as_slice(), &at);
        ok(model_mass(&m, r, s, &mut b));
        cm.slice(&b.nn, e.mass[s].as_slice(), &at);
        ok(model_fd(&m, r, s, &mut b));
        ca.slice(&b.th, e.fd[s].as_slice(), &at);
    }
    [cf, cj, cd, cm, ca]
        .iter()
        .map(|c| c.report("capi", &r.name, r.count()))
        .collect::<Vec<_>>()
        .into_iter()
        .all(|v| v)
}

/// `mr_inverse_dynamics_derivatives` on state `s` (∂τ/∂θ into `d[0]`, ∂τ/∂θ̇ into `d[1]`).
#[inline(always)]
pub fn idd(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, ddth) = (&r.thetalist[s], &r.dthetalist[s], &r.ddthetalist[s]);
    let [d0, d1, _] = &mut b.d;
    // SAFETY: every buffer holds the number of doubles its size says.
    unsafe {
        c::mr_inverse_dynamics_derivatives(
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            ddth.as_ptr(),
            ddth.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            r.flat.mlist.as_ptr(),
            r.n + 1,
            r.flat.glist.as_ptr(),
            r.n,
            r.flat.slist.as_ptr(),
            6,
            r.n,
            d0.as_mut_ptr(),
            d0.len(),
            d1.as_mut_ptr(),
            d1.len(),
        )
    }
}

/// `mr_forward_dynamics_derivatives` on state `s` (∂θ̈/∂θ, ∂θ̈/∂θ̇, M⁻¹ into `d`).
#[inline(always)]
pub fn fdd(r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, tau) = (&r.thetalist[s], &r.dthetalist[s], &r.taulist[s]);
    let [d0, d1, d2] = &mut b.d;
    // SAFETY: as above.
    unsafe {
        c::mr_forward_dynamics_derivatives(
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            tau.as_ptr(),
            tau.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            r.flat.mlist.as_ptr(),
            r.n + 1,
            r.flat.glist.as_ptr(),
            r.n,
            r.flat.slist.as_ptr(),
            6,
            r.n,
            d0.as_mut_ptr(),
            d0.len(),
            d1.as_mut_ptr(),
            d1.len(),
            d2.as_mut_ptr(),
            d2.len(),
        )
    }
}

/// `mr_model_inverse_dynamics_derivatives` on state `s`.
#[inline(always)]
pub fn model_idd(m: &ModelHandle, r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, ddth) = (&r.thetalist[s], &r.dthetalist[s], &r.ddthetalist[s]);
    let [d0, d1, _] = &mut b.d;
    // SAFETY: a live handle; the buffers hold the doubles their sizes say.
    unsafe {
        c::mr_model_inverse_dynamics_derivatives(
            m.h,
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            ddth.as_ptr(),
            ddth.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            d0.as_mut_ptr(),
            d0.len(),
            d1.as_mut_ptr(),
            d1.len(),
        )
    }
}

/// `mr_model_forward_dynamics_derivatives` on state `s`.
#[inline(always)]
pub fn model_fdd(m: &ModelHandle, r: &Robot, s: usize, b: &mut Bufs) -> mr_status {
    let (th, dth, tau) = (&r.thetalist[s], &r.dthetalist[s], &r.taulist[s]);
    let [d0, d1, d2] = &mut b.d;
    // SAFETY: as above.
    unsafe {
        c::mr_model_forward_dynamics_derivatives(
            m.h,
            th.as_ptr(),
            th.len(),
            dth.as_ptr(),
            dth.len(),
            tau.as_ptr(),
            tau.len(),
            r.g.as_ptr(),
            r.ftip.as_ptr(),
            d0.as_mut_ptr(),
            d0.len(),
            d1.as_mut_ptr(),
            d1.len(),
            d2.as_mut_ptr(),
            d2.len(),
        )
    }
}

/// Checks the C ABI's derivative calls (free and through the handle) on every state against
/// the 34-digit values of the states file; true if all agree.
pub fn check_derivatives(r: &Robot) -> bool {
    let e = &r.expected;
    let m = ModelHandle::new(r);
    let mut b = Bufs::new(r.n);
    let mut cid = Checker::new("IDDerivatives", TOL);
    let mut cfd = Checker::new("FDDerivatives", TOL);
    let mut mid = Checker::new("Model IDDeriv", TOL);
    let mut mfd = Checker::new("Model FDDeriv", TOL);
    for s in 0..r.count() {
        let at = format!("{} state {s}", r.name);
        ok(idd(r, s, &mut b));
        cid.slice(&b.d[0], e.idd_dtheta[s].as_slice(), &at);
        cid.slice(&b.d[1], e.idd_ddtheta[s].as_slice(), &at);
        ok(fdd(r, s, &mut b));
        cfd.slice(&b.d[0], e.fdd_dtheta[s].as_slice(), &at);
        cfd.slice(&b.d[1], e.fdd_ddtheta[s].as_slice(), &at);
        cfd.slice(&b.d[2], e.fdd_dtau[s].as_slice(), &at);
        ok(model_idd(&m, r, s, &mut b));
        mid.slice(&b.d[0], e.idd_dtheta[s].as_slice(), &at);
        mid.slice(&b.d[1], e.idd_ddtheta[s].as_slice(), &at);
        ok(model_fdd(&m, r, s, &mut b));
        mfd.slice(&b.d[0], e.fdd_dtheta[s].as_slice(), &at);
        mfd.slice(&b.d[1], e.fdd_ddtheta[s].as_slice(), &at);
        mfd.slice(&b.d[2], e.fdd_dtau[s].as_slice(), &at);
    }
    [cid, cfd, mid, mfd]
        .iter()
        .map(|c| c.report("capi", &r.name, r.count()))
        .collect::<Vec<_>>()
        .into_iter()
        .all(|v| v)
}
