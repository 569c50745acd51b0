//! The reusable robot model (`modern_robotics::model::SharedModel`) through the C ABI, as
//! an opaque handle: `mr_model_new` prepares a robot once (M, Slist, Mlist, Glist, in the
//! same buffers as the reference-shaped functions take them), the `mr_model_*` calls
//! compute FKinSpace, JacobianSpace, InverseDynamics, MassMatrix and ForwardDynamics for it,
//! and `mr_model_free` releases it.
//!
//! The handle is immutable after `mr_model_new`: every call takes `const mr_model*`, and the
//! scratch memory of a call (copies of the inputs, the workspace of the dynamics, the
//! result before it is copied out) is per thread, grown on demand the first time a thread
//! meets a larger model and then reused, so a call allocates nothing after the first. Any
//! number of threads may therefore call one shared handle at once (`docs/SPEC.md` §6
//! rule 9); only `mr_model_free` must not race with other calls on the same handle.
//!
//! Every size-only check (lengths, capacities) comes before any work. Inputs are copied
//! into the scratch before anything is computed, so outputs may alias inputs, as everywhere
//! else in this interface; outputs are written only on `MR_STATUS_OK`.

use std::cell::RefCell;

use modern_robotics::model::{SharedModel, Workspace};
use modern_robotics::Error;

use crate::boundary::{call, mr_status, Fail};
use crate::buffers::{dmat, frames4, frames6, mat4, vec3, vec6, Out, Scalar};

/// An opaque prepared robot (see the module docs). Created by [`mr_model_new`], released
/// by [`mr_model_free`]; shareable between threads (its functions take `const mr_model*`).
#[allow(non_camel_case_types)]
pub struct mr_model {
    model: SharedModel,
}

/// The per-thread scratch of the `mr_model_*` calls.
#[derive(Default)]
struct Scratch {
    /// Copies of up to three joint-vector inputs (n each).
    a: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    /// The result (n, 6n or n² numbers).
    out: Vec<f64>,
    /// The workspace of the dynamics.
    ws: Workspace,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// `v` with at least `len` entries (grown, never shrunk), as its first `len`.
fn sized(v: &mut Vec<f64>, len: usize) -> &mut [f64] {
    if v.len() < len {
        v.resize(len, 0.0);
    }
    &mut v[..len]
}

/// Runs `f` on this thread's scratch. A call re-entered on the same thread (impossible
/// through this interface) would get a fresh scratch instead of a panic.
fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut s) => f(&mut s),
        Err(_) => f(&mut Scratch::default()),
    })
}

/// A joint-vector argument `arg` of length `len` must have n entries.
fn expect(function: &'static str, arg: &'static str, len: usize, n: usize) -> Result<(), Fail> {
    if len != n {
        return Err(Fail::Core(Error::dimension(
            function,
            format!("{arg} has {len} entries but the model has {n} joints"),
        )));
    }
    Ok(())
}

/// Copies the n doubles at `p` (argument `arg`, length already checked) into `dst`.
///
/// # Safety
///
/// If `dst` is not empty, `p` must be null or point to `dst.len()` readable doubles.
unsafe fn read(p: *const f64, arg: &'static str, dst: &mut [f64]) -> Result<(), Fail> {
    if dst.is_empty() {
        return Ok(());
    }
    if p.is_null() {
        return Err(Fail::Null {
            arg,
            len: dst.len(),
        });
    }
    // SAFETY: non-null, `dst.len()` readable doubles by the caller's contract; `dst` is
    // this thread's scratch, so the two do not overlap.
    unsafe { std::ptr::copy_nonoverlapping(p, dst.as_mut_ptr(), dst.len()) };
    Ok(())
}

/// The model behind `model`, or `Fail::Null`.
///
/// # Safety
///
/// `model` must be null or a live handle from [`mr_model_new`].
unsafe fn handle<'a>(model: *const mr_model) -> Result<&'a SharedModel, Fail> {
    // SAFETY: forwarded contract; the handle is only read.
    unsafe { model.as_ref() }
        .map(|h| &h.model)
        .ok_or(Fail::Null {
            arg: "model",
            len: 1,
        })
}

/// Prepares the robot `(M, Slist, Mlist, Glist)` once for many calls.
///
/// - `m`: M, 16 doubles; `slist`, `slist_rows`, `slist_cols`: Slist, 6×n;
///   `mlist`/`mlist_len`: n+1 4×4 frames; `glist`/`glist_len`: n 6×6 inertias (the
///   layout of `mr_inverse_dynamics`).
/// - `model_out`: receives the new handle (release it with `mr_model_free`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// Slist is not 6×n, Mlist does not hold n+1 frames or Glist n matrices.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); `model_out` must be writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_model_new(
    m: *const f64,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    model_out: *mut *mut mr_model,
) -> mr_status {
    call("Model", || {
        let out = Scalar::new(model_out, "model_out")?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (m, s, ml, gl) = unsafe {
            (
                mat4(m, "M")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
            )
        };
        let model = SharedModel::new(&m, &s, ml, gl)?;
        let h = Box::new(mr_model { model });
        // SAFETY: `model_out` is non-null and writable (caller's contract).
        unsafe { out.write(Box::into_raw(h)) };
        Ok(())
    })
}

/// Releases a handle from `mr_model_new` (NULL is accepted and ignored).
///
/// # Safety
///
/// `model` must be null or a live handle from `mr_model_new`, not used afterwards (and not
/// in use by another thread).
#[no_mangle]
pub unsafe extern "C" fn mr_model_free(model: *mut mr_model) {
    if !model.is_null() {
        // SAFETY: a live handle from `Box::into_raw` in `mr_model_new` (caller's contract).
        drop(unsafe { Box::from_raw(model) });
    }
}

/// The number of joints n of `model`, into `n_out`.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `model` must be null or a live handle; `n_out` must be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_model_dof(model: *const mr_model, n_out: *mut usize) -> mr_status {
    call("Model::dof", || {
        let out = Scalar::new(n_out, "n_out")?;
        // SAFETY: null or a live handle (caller's contract).
        let h = unsafe { handle(model) }?;
        // SAFETY: non-null, writable.
        unsafe { out.write(h.dof()) };
        Ok(())
    })
}

/// FKinSpace for the prepared robot: `T(θ) = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M` (Eq. 4.14), into
/// `t_out` (16 doubles, column-major).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// `thetalist_len != n`.
///
/// # Safety
///
/// `model` a live handle (it may be used by other threads at the same time); `thetalist`
/// `thetalist_len` doubles; `t_out` 16 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_model_fkin_space(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    t_out: *mut f64,
) -> mr_status {
    const F: &str = "Model::fkin_space";
    call(F, || {
        let out = Out::fixed(t_out, 16, "t_out")?;
        // SAFETY: caller's contract (see above).
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        let t = with_scratch(|s| -> Result<_, Fail> {
            let a = sized(&mut s.a, n);
            // SAFETY: `thetalist` holds n doubles (checked length, caller's contract).
            unsafe { read(thetalist, "thetalist", a) }?;
            Ok(h.fkin_space(a)?)
        })?;
        // SAFETY: 16 writable doubles.
        unsafe { out.write(t.as_slice()) };
        Ok(())
    })
}

/// JacobianSpace for the prepared robot (Eq. 5.11), into `js_out` (6×n column-major,
/// `js_cap >= 6n`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// As for `mr_model_fkin_space`; `js_out` writable for `js_cap` doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_model_jacobian_space(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    js_out: *mut f64,
    js_cap: usize,
) -> mr_status {
    const F: &str = "Model::jacobian_space";
    call(F, || {
        let out = Out::sized(js_out, js_cap, "js_out")?;
        // SAFETY: caller's contract.
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        out.fits(6 * n)?;
        with_scratch(|s| {
            let a = sized(&mut s.a, n);
            // SAFETY: `thetalist` holds n doubles (checked length, caller's contract).
            unsafe { read(thetalist, "thetalist", a) }?;
            let js = sized(&mut s.out, 6 * n);
            h.jacobian_space_into_slice(a, js)?;
            // SAFETY: checked to fit.
            unsafe { out.write(js) };
            Ok(())
        })
    })
}

/// InverseDynamics for the prepared robot (the RNEA, Eqs. 8.50–8.56), into `taulist_out`
/// (n doubles).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// As for `mr_model_fkin_space`; `g` 3 and `ftip` 6 doubles; `taulist_out` writable for
/// `taulist_cap` doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_model_inverse_dynamics(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    ddthetalist: *const f64,
    ddthetalist_len: usize,
    g: *const f64,
    ftip: *const f64,
    taulist_out: *mut f64,
    taulist_cap: usize,
) -> mr_status {
    const F: &str = "Model::inverse_dynamics";
    call(F, || {
        let out = Out::sized(taulist_out, taulist_cap, "taulist_out")?;
        // SAFETY: caller's contract.
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        expect(F, "dthetalist", dthetalist_len, n)?;
        expect(F, "ddthetalist", ddthetalist_len, n)?;
        out.fits(n)?;
        with_scratch(|s| {
            let Scratch {
                a,
                b,
                c,
                out: o,
                ws,
            } = s;
            let (a, b, c) = (sized(a, n), sized(b, n), sized(c, n));
            // SAFETY: each joint vector holds n doubles (checked, caller's contract); 3
            // and 6 readable doubles for g and Ftip.
            let (g, ftip) = unsafe {
                read(thetalist, "thetalist", a)?;
                read(dthetalist, "dthetalist", b)?;
                read(ddthetalist, "ddthetalist", c)?;
                (vec3(g, "g")?, vec6(ftip, "Ftip")?)
            };
            let tau = sized(o, n);
            h.inverse_dynamics_into(ws, a, b, c, &g, &ftip, tau)?;
            // SAFETY: checked to fit.
            unsafe { out.write(tau) };
            Ok(())
        })
    })
}

/// MassMatrix for the prepared robot (the composite-rigid-body algorithm), into `m_out`
/// (n×n column-major, `m_cap >= n²`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// As for `mr_model_fkin_space`; `m_out` writable for `m_cap` doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_model_mass_matrix(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    m_out: *mut f64,
    m_cap: usize,
) -> mr_status {
    const F: &str = "Model::mass_matrix";
    call(F, || {
        let out = Out::sized(m_out, m_cap, "m_out")?;
        // SAFETY: caller's contract.
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        out.fits(n * n)?;
        with_scratch(|s| {
            let Scratch { a, out: o, ws, .. } = s;
            let a = sized(a, n);
            // SAFETY: `thetalist` holds n doubles (checked length, caller's contract).
            unsafe { read(thetalist, "thetalist", a) }?;
            let mm = sized(o, n * n);
            h.mass_matrix_into_slice(ws, a, mm)?;
            // SAFETY: checked to fit.
            unsafe { out.write(mm) };
            Ok(())
        })
    })
}

/// ForwardDynamics for the prepared robot (the articulated-body algorithm), into
/// `ddthetalist_out` (n doubles).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_SINGULAR` if the mass matrix is not positive
/// definite.
///
/// # Safety
///
/// As for `mr_model_inverse_dynamics`.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_model_forward_dynamics(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    taulist: *const f64,
    taulist_len: usize,
    g: *const f64,
    ftip: *const f64,
    ddthetalist_out: *mut f64,
    ddthetalist_cap: usize,
) -> mr_status {
    const F: &str = "Model::forward_dynamics";
    call(F, || {
        let out = Out::sized(ddthetalist_out, ddthetalist_cap, "ddthetalist_out")?;
        // SAFETY: caller's contract.
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        expect(F, "dthetalist", dthetalist_len, n)?;
        expect(F, "taulist", taulist_len, n)?;
        out.fits(n)?;
        with_scratch(|s| {
            let Scratch {
                a,
                b,
                c,
                out: o,
                ws,
            } = s;
            let (a, b, c) = (sized(a, n), sized(b, n), sized(c, n));
            // SAFETY: each joint vector holds n doubles (checked, caller's contract); 3
            // and 6 readable doubles for g and Ftip.
            let (g, ftip) = unsafe {
                read(thetalist, "thetalist", a)?;
                read(dthetalist, "dthetalist", b)?;
                read(taulist, "taulist", c)?;
                (vec3(g, "g")?, vec6(ftip, "Ftip")?)
            };
            let dd = sized(o, n);
            h.forward_dynamics_into(ws, a, b, c, &g, &ftip, dd)?;
            // SAFETY: checked to fit.
            unsafe { out.write(dd) };
            Ok(())
        })
    })
}

/// The three joint vectors, `g` and `Ftip` of a dynamics call, copied into this thread's
/// scratch (lengths already checked) and handed to `f` with the scratch's result buffer
/// (`out_len` doubles) and workspace.
///
/// # Safety
///
/// Each joint vector pointer must hold n readable doubles (or be null for n = 0), `g` 3
/// and `ftip` 6.
#[allow(clippy::too_many_arguments)]
unsafe fn with_state<R>(
    n: usize,
    out_len: usize,
    (p1, n1): (*const f64, &'static str),
    (p2, n2): (*const f64, &'static str),
    (p3, n3): (*const f64, &'static str),
    g: *const f64,
    ftip: *const f64,
    f: impl FnOnce(
        (&[f64], &[f64], &[f64]),
        &nalgebra::Vector3<f64>,
        &nalgebra::Vector6<f64>,
        &mut [f64],
        &mut Workspace,
    ) -> Result<R, Fail>,
) -> Result<R, Fail> {
    with_scratch(|s| {
        let Scratch {
            a,
            b,
            c,
            out: o,
            ws,
        } = s;
        let (a, b, c) = (sized(a, n), sized(b, n), sized(c, n));
        // SAFETY: forwarded contract.
        let (g, ftip) = unsafe {
            read(p1, n1, a)?;
            read(p2, n2, b)?;
            read(p3, n3, c)?;
            (vec3(g, "g")?, vec6(ftip, "Ftip")?)
        };
        f((a, b, c), &g, &ftip, sized(o, out_len), ws)
    })
}

/// InverseDynamicsDerivatives for the prepared robot (`docs/SPEC.md` §10): `∂τ/∂θ` into
/// `dtau_dtheta_out` and `∂τ/∂θ̇` into `dtau_ddtheta_out` (n×n column-major each, capacity
/// ≥ n²). Allocation-free after a thread's first call on a model of this size.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_INVALID_ARGUMENT` if the outputs overlap.
///
/// # Safety
///
/// As for `mr_model_inverse_dynamics`; the outputs writable for their capacities.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_model_inverse_dynamics_derivatives(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    ddthetalist: *const f64,
    ddthetalist_len: usize,
    g: *const f64,
    ftip: *const f64,
    dtau_dtheta_out: *mut f64,
    dtau_dtheta_cap: usize,
    dtau_ddtheta_out: *mut f64,
    dtau_ddtheta_cap: usize,
) -> mr_status {
    const F: &str = "Model::inverse_dynamics_derivatives";
    call(F, || {
        let out1 = Out::sized(dtau_dtheta_out, dtau_dtheta_cap, "dtau_dtheta_out")?;
        let out2 = Out::sized(dtau_ddtheta_out, dtau_ddtheta_cap, "dtau_ddtheta_out")?;
        // SAFETY: caller's contract.
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        expect(F, "dthetalist", dthetalist_len, n)?;
        expect(F, "ddthetalist", ddthetalist_len, n)?;
        let nn = n * n;
        out1.fits(nn)?;
        out2.fits(nn)?;
        crate::checks::disjoint(out1.region(nn), out2.region(nn))?;
        let body = |(a, b, c): (&[f64], &[f64], &[f64]),
                    g: &nalgebra::Vector3<f64>,
                    ftip: &nalgebra::Vector6<f64>,
                    o: &mut [f64],
                    ws: &mut Workspace| {
            let (r1, r2) = o.split_at_mut(nn);
            h.inverse_dynamics_derivatives_into_slice(ws, a, b, c, g, ftip, r1, r2)?;
            // SAFETY: checked to fit.
            unsafe {
                out1.write(r1);
                out2.write(r2);
            }
            Ok(())
        };
        // SAFETY: checked lengths, caller's contract.
        unsafe {
            with_state(
                n,
                2 * nn,
                (thetalist, "thetalist"),
                (dthetalist, "dthetalist"),
                (ddthetalist, "ddthetalist"),
                g,
                ftip,
                body,
            )
        }
    })
}

/// ForwardDynamicsDerivatives for the prepared robot (`docs/SPEC.md` §10): `∂θ̈/∂θ`,
/// `∂θ̈/∂θ̇` and `∂θ̈/∂τ = M(θ)⁻¹` (n×n column-major each, capacity ≥ n²).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_SINGULAR` if the mass matrix is not positive
/// definite; `MR_STATUS_INVALID_ARGUMENT` if two outputs overlap.
///
/// # Safety
///
/// As for `mr_model_inverse_dynamics`; the outputs writable for their capacities.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_model_forward_dynamics_derivatives(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    taulist: *const f64,
    taulist_len: usize,
    g: *const f64,
    ftip: *const f64,
    dddtheta_dtheta_out: *mut f64,
    dddtheta_dtheta_cap: usize,
    dddtheta_ddtheta_out: *mut f64,
    dddtheta_ddtheta_cap: usize,
    dddtheta_dtau_out: *mut f64,
    dddtheta_dtau_cap: usize,
) -> mr_status {
    const F: &str = "Model::forward_dynamics_derivatives";
    call(F, || {
        let out1 = Out::sized(
            dddtheta_dtheta_out,
            dddtheta_dtheta_cap,
            "dddtheta_dtheta_out",
        )?;
        let out2 = Out::sized(
            dddtheta_ddtheta_out,
            dddtheta_ddtheta_cap,
            "dddtheta_ddtheta_out",
        )?;
        let out3 = Out::sized(dddtheta_dtau_out, dddtheta_dtau_cap, "dddtheta_dtau_out")?;
        // SAFETY: caller's contract.
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        expect(F, "dthetalist", dthetalist_len, n)?;
        expect(F, "taulist", taulist_len, n)?;
        let nn = n * n;
        out1.fits(nn)?;
        out2.fits(nn)?;
        out3.fits(nn)?;
        crate::checks::disjoint(out1.region(nn), out2.region(nn))?;
        crate::checks::disjoint(out1.region(nn), out3.region(nn))?;
        crate::checks::disjoint(out2.region(nn), out3.region(nn))?;
        let body = |(a, b, c): (&[f64], &[f64], &[f64]),
                    g: &nalgebra::Vector3<f64>,
                    ftip: &nalgebra::Vector6<f64>,
                    o: &mut [f64],
                    ws: &mut Workspace| {
            let (r1, rest) = o.split_at_mut(nn);
            let (r2, r3) = rest.split_at_mut(nn);
            h.forward_dynamics_derivatives_into_slice(ws, a, b, c, g, ftip, r1, r2, r3)?;
            // SAFETY: checked to fit.
            unsafe {
                out1.write(r1);
                out2.write(r2);
                out3.write(r3);
            }
            Ok(())
        };
        // SAFETY: checked lengths, caller's contract.
        unsafe {
            with_state(
                n,
                3 * nn,
                (thetalist, "thetalist"),
                (dthetalist, "dthetalist"),
                (taulist, "taulist"),
                g,
                ftip,
                body,
            )
        }
    })
}

/// EulerStepDerivatives for the prepared robot (`docs/SPEC.md` §10): `A` (2n×2n, capacity
/// ≥ 4n²) and `B` (2n×n, capacity ≥ 2n²), column-major, of one Euler step of the forward
/// dynamics with time step `dt` (> 0).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_SINGULAR` if the mass matrix is not positive
/// definite; `MR_STATUS_INVALID_ARGUMENT` if `dt` is not > 0 or the outputs overlap.
///
/// # Safety
///
/// As for `mr_model_inverse_dynamics`; the outputs writable for their capacities.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_model_euler_step_derivatives(
    model: *const mr_model,
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    taulist: *const f64,
    taulist_len: usize,
    g: *const f64,
    ftip: *const f64,
    dt: f64,
    a_out: *mut f64,
    a_cap: usize,
    b_out: *mut f64,
    b_cap: usize,
) -> mr_status {
    const F: &str = "Model::euler_step_derivatives";
    call(F, || {
        let out1 = Out::sized(a_out, a_cap, "a_out")?;
        let out2 = Out::sized(b_out, b_cap, "b_out")?;
        // SAFETY: caller's contract.
        let h = unsafe { handle(model) }?;
        let n = h.dof();
        expect(F, "thetalist", thetalist_len, n)?;
        expect(F, "dthetalist", dthetalist_len, n)?;
        expect(F, "taulist", taulist_len, n)?;
        let (na, nb) = (4 * n * n, 2 * n * n);
        out1.fits(na)?;
        out2.fits(nb)?;
        crate::checks::disjoint(out1.region(na), out2.region(nb))?;
        let body = |(a, b, c): (&[f64], &[f64], &[f64]),
                    g: &nalgebra::Vector3<f64>,
                    ftip: &nalgebra::Vector6<f64>,
                    o: &mut [f64],
                    ws: &mut Workspace| {
            let (ra, rb) = o.split_at_mut(na);
            h.euler_step_derivatives_into_slice(ws, a, b, c, g, ftip, dt, ra, rb)?;
            // SAFETY: checked to fit.
            unsafe {
                out1.write(ra);
                out2.write(rb);
            }
            Ok(())
        };
        // SAFETY: checked lengths, caller's contract.
        unsafe {
            with_state(
                n,
                na + nb,
                (thetalist, "thetalist"),
                (dthetalist, "dthetalist"),
                (taulist, "taulist"),
                g,
                ftip,
                body,
            )
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::*;

    /// The reference's InverseDynamics docstring robot (3 joints), as C buffers:
    /// (M, Slist 6×3, Mlist 4 frames, Glist 3 inertias), column-major.
    fn robot3() -> ([f64; 16], [f64; 18], Vec<f64>, Vec<f64>) {
        let m01 = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.089159, 1.0,
        ];
        let m12 = [
            0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.28, 0.13585, 0.0, 1.0,
        ];
        let m23 = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -0.1197, 0.395, 1.0,
        ];
        let m34 = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.14225, 1.0,
        ];
        let diag = |d: [f64; 6]| {
            let mut g = [0.0; 36];
            for k in 0..6 {
                g[k * 7] = d[k];
            }
            g
        };
        let glist: Vec<f64> = [
            diag([0.010267, 0.010267, 0.00666, 3.7, 3.7, 3.7]),
            diag([0.22689, 0.22689, 0.0151074, 8.393, 8.393, 8.393]),
            diag([0.0494433, 0.0494433, 0.004095, 2.275, 2.275, 2.275]),
        ]
        .concat();
        let slist = [
            1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, -0.089, 0.0, 0.0, 0.0, 1.0, 0.0, -0.089,
            0.0, 0.425,
        ];
        let mut m = [0.0; 16];
        for k in [0, 5, 10, 15] {
            m[k] = 1.0;
        }
        m[12] = 0.1;
        m[14] = 0.5;
        (m, slist, [m01, m12, m23, m34].concat(), glist)
    }

    /// Everything one handle computes at state k, through the C functions, as one vector
    /// (FK 16, Jacobian 18, ID 3, MassMatrix 9, FD 3).
    ///
    /// # Safety
    ///
    /// `h` is a live 3-joint handle.
    unsafe fn everything(h: *const mr_model, k: usize) -> Vec<f64> {
        let x = k as f64 * 0.013;
        let th = [0.1 + x, -0.4 + 2.0 * x, 0.9 - x];
        let dth = [0.3 - x, 0.2, x];
        let acc = [1.0, -x, 0.5];
        let (g, ftip) = ([0.0, 0.0, -9.8], [0.1, -0.2, x, 1.0, 0.0, -1.0]);
        let mut out = vec![0.0; 49];
        let (fk, rest) = out.split_at_mut(16);
        let (js, rest) = rest.split_at_mut(18);
        let (id, rest) = rest.split_at_mut(3);
        let (mm, fd) = rest.split_at_mut(9);
        // SAFETY: every buffer holds the stated number of doubles; `h` is live.
        unsafe {
            assert_eq!(
                mr_model_fkin_space(h, th.as_ptr(), 3, fk.as_mut_ptr()),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_model_jacobian_space(h, th.as_ptr(), 3, js.as_mut_ptr(), 18),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_model_inverse_dynamics(
                    h,
                    th.as_ptr(),
                    3,
                    dth.as_ptr(),
                    3,
                    acc.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    id.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_model_mass_matrix(h, th.as_ptr(), 3, mm.as_mut_ptr(), 9),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_model_forward_dynamics(
                    h,
                    th.as_ptr(),
                    3,
                    dth.as_ptr(),
                    3,
                    acc.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    fd.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_OK
            );
        }
        out
    }

    /// A `const mr_model*` shared by several threads gives every thread the single-thread
    /// answers (the scratch is per thread), also while each thread alternates with a second
    /// handle of another size (the scratch grows and is reused).
    #[test]
    fn one_handle_hammered_by_threads_gives_the_single_thread_answers() {
        struct Shared(*const mr_model);
        // SAFETY: the handle is immutable and only read by the calls below.
        unsafe impl Sync for Shared {}
        let (m, slist, mlist, glist) = robot3();
        let mut h: *mut mr_model = std::ptr::null_mut();
        let mut one: *mut mr_model = std::ptr::null_mut();
        let s1 = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
        let g1 = {
            let mut g = [0.0; 36];
            for k in 0..6 {
                g[k * 7] = 1.0;
            }
            g
        };
        let m1 = [mlist[..16].to_vec(), mlist[..16].to_vec()].concat();
        // SAFETY: every buffer holds the number of doubles its size says.
        unsafe {
            assert_eq!(
                mr_model_new(
                    m.as_ptr(),
                    slist.as_ptr(),
                    6,
                    3,
                    mlist.as_ptr(),
                    4,
                    glist.as_ptr(),
                    3,
                    &mut h
                ),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_model_new(
                    m.as_ptr(),
                    s1.as_ptr(),
                    6,
                    1,
                    m1.as_ptr(),
                    2,
                    g1.as_ptr(),
                    1,
                    &mut one
                ),
                mr_status::MR_STATUS_OK
            );
        }
        const STATES: usize = 64;
        // SAFETY: `h` is live until the end of this test.
        let want: Vec<Vec<f64>> = (0..STATES).map(|k| unsafe { everything(h, k) }).collect();
        let (shared, small) = (Shared(h), Shared(one));
        std::thread::scope(|sc| {
            for t in 0..4 {
                let (shared, small, want) = (&shared, &small, &want);
                sc.spawn(move || {
                    for round in 0..100 {
                        for k in 0..STATES {
                            let k = (k + 7 * t + round) % STATES;
                            // SAFETY: both handles are live while the scope runs.
                            let got = unsafe { everything(shared.0, k) };
                            assert_eq!(got, want[k], "thread {t}, state {k}");
                            if k.is_multiple_of(8) {
                                let (th, mut tau) = ([0.3], [0.0]);
                                // SAFETY: as above; one joint, 1-double buffers.
                                let st = unsafe {
                                    mr_model_inverse_dynamics(
                                        small.0,
                                        th.as_ptr(),
                                        1,
                                        th.as_ptr(),
                                        1,
                                        th.as_ptr(),
                                        1,
                                        [0.0; 3].as_ptr(),
                                        [0.0; 6].as_ptr(),
                                        tau.as_mut_ptr(),
                                        1,
                                    )
                                };
                                assert_eq!(st, mr_status::MR_STATUS_OK);
                                assert!((tau[0] - 0.3).abs() < 1e-15);
                            }
                        }
                    }
                });
            }
        });
        // SAFETY: live handles, released once, no thread uses them any more.
        unsafe {
            mr_model_free(h);
            mr_model_free(one);
        }
    }
    #[test]
    fn handle_matches_the_reference_shaped_functions() {
        // The reference's InverseDynamics docstring robot (3 joints).
        let m01 = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.089159, 1.0,
        ];
        let m12 = [
            0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.28, 0.13585, 0.0, 1.0,
        ];
        let m23 = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -0.1197, 0.395, 1.0,
        ];
        let m34 = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.14225, 1.0,
        ];
        let mlist: Vec<f64> = [m01, m12, m23, m34].concat();
        let diag = |d: [f64; 6]| {
            let mut g = [0.0; 36];
            for k in 0..6 {
                g[k * 7] = d[k];
            }
            g
        };
        let glist: Vec<f64> = [
            diag([0.010267, 0.010267, 0.00666, 3.7, 3.7, 3.7]),
            diag([0.22689, 0.22689, 0.0151074, 8.393, 8.393, 8.393]),
            diag([0.0494433, 0.0494433, 0.004095, 2.275, 2.275, 2.275]),
        ]
        .concat();
        let slist = [
            1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, -0.089, 0.0, 0.0, 0.0, 1.0, 0.0, -0.089,
            0.0, 0.425,
        ];
        let m = {
            let mut t = [0.0; 16];
            t[0] = 1.0;
            t[5] = 1.0;
            t[10] = 1.0;
            t[15] = 1.0;
            t[12] = 0.1;
            t[14] = 0.5;
            t
        };
        let th = [0.1, 0.1, 0.1];
        let dth = [0.1, 0.2, 0.3];
        let ddth = [2.0, 1.5, 1.0];
        let g = [0.0, 0.0, -9.8];
        let ftip = [1.0; 6];
        // SAFETY: every buffer below holds the number of doubles its size says, and the
        // handle is used on this thread only, then released once.
        unsafe {
            let mut h: *mut mr_model = std::ptr::null_mut();
            assert_eq!(
                mr_model_new(
                    m.as_ptr(),
                    slist.as_ptr(),
                    6,
                    3,
                    mlist.as_ptr(),
                    4,
                    glist.as_ptr(),
                    3,
                    &mut h
                ),
                mr_status::MR_STATUS_OK
            );
            let mut n = 0usize;
            assert_eq!(mr_model_dof(h, &mut n), mr_status::MR_STATUS_OK);
            assert_eq!(n, 3);
            let (mut a, mut b) = ([0.0; 16], [0.0; 16]);
            assert_eq!(
                mr_model_fkin_space(h, th.as_ptr(), 3, a.as_mut_ptr()),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_fkin_space(
                    m.as_ptr(),
                    slist.as_ptr(),
                    6,
                    3,
                    th.as_ptr(),
                    3,
                    b.as_mut_ptr()
                ),
                mr_status::MR_STATUS_OK
            );
            for k in 0..16 {
                assert!((a[k] - b[k]).abs() < 1e-12);
            }
            let (mut ja, mut jb) = ([0.0; 18], [0.0; 18]);
            assert_eq!(
                mr_model_jacobian_space(h, th.as_ptr(), 3, ja.as_mut_ptr(), 18),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_jacobian_space(slist.as_ptr(), 6, 3, th.as_ptr(), 3, jb.as_mut_ptr(), 18),
                mr_status::MR_STATUS_OK
            );
            for k in 0..18 {
                assert!((ja[k] - jb[k]).abs() < 1e-12);
            }
            let (mut ta, mut tb) = ([0.0; 3], [0.0; 3]);
            assert_eq!(
                mr_model_inverse_dynamics(
                    h,
                    th.as_ptr(),
                    3,
                    dth.as_ptr(),
                    3,
                    ddth.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    ta.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_inverse_dynamics(
                    th.as_ptr(),
                    3,
                    dth.as_ptr(),
                    3,
                    ddth.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    mlist.as_ptr(),
                    4,
                    glist.as_ptr(),
                    3,
                    slist.as_ptr(),
                    6,
                    3,
                    tb.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_OK
            );
            // The reference docstring's torques.
            let want = [74.69616155, -33.06766016, -3.23057314];
            for k in 0..3 {
                assert!((ta[k] - tb[k]).abs() < 1e-12 && (ta[k] - want[k]).abs() < 1e-6);
            }
            let (mut ma, mut mb) = ([0.0; 9], [0.0; 9]);
            assert_eq!(
                mr_model_mass_matrix(h, th.as_ptr(), 3, ma.as_mut_ptr(), 9),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_mass_matrix(
                    th.as_ptr(),
                    3,
                    mlist.as_ptr(),
                    4,
                    glist.as_ptr(),
                    3,
                    slist.as_ptr(),
                    6,
                    3,
                    mb.as_mut_ptr(),
                    9
                ),
                mr_status::MR_STATUS_OK
            );
            for k in 0..9 {
                assert!((ma[k] - mb[k]).abs() < 1e-12);
            }
            let tau = [0.5, 0.6, 0.7];
            let (mut fa, mut fb) = ([0.0; 3], [0.0; 3]);
            assert_eq!(
                mr_model_forward_dynamics(
                    h,
                    th.as_ptr(),
                    3,
                    dth.as_ptr(),
                    3,
                    tau.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    fa.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_OK
            );
            assert_eq!(
                mr_forward_dynamics(
                    th.as_ptr(),
                    3,
                    dth.as_ptr(),
                    3,
                    tau.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    mlist.as_ptr(),
                    4,
                    glist.as_ptr(),
                    3,
                    slist.as_ptr(),
                    6,
                    3,
                    fb.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_OK
            );
            for k in 0..3 {
                assert!((fa[k] - fb[k]).abs() < 1e-10);
            }
            // Errors: wrong length, small buffer, null handle; nothing written on failure.
            let mut keep = [7.0; 3];
            assert_eq!(
                mr_model_inverse_dynamics(
                    h,
                    th.as_ptr(),
                    2,
                    dth.as_ptr(),
                    3,
                    ddth.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    keep.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_DIMENSION_MISMATCH
            );
            assert_eq!(keep, [7.0; 3]);
            assert_eq!(
                mr_model_mass_matrix(h, th.as_ptr(), 3, ma.as_mut_ptr(), 8),
                mr_status::MR_STATUS_BUFFER_TOO_SMALL
            );
            assert_eq!(
                mr_model_fkin_space(std::ptr::null_mut(), th.as_ptr(), 3, a.as_mut_ptr()),
                mr_status::MR_STATUS_NULL_POINTER
            );
            // Outputs may alias inputs.
            let mut io = th;
            assert_eq!(
                mr_model_inverse_dynamics(
                    h,
                    io.as_ptr(),
                    3,
                    dth.as_ptr(),
                    3,
                    ddth.as_ptr(),
                    3,
                    g.as_ptr(),
                    ftip.as_ptr(),
                    io.as_mut_ptr(),
                    3
                ),
                mr_status::MR_STATUS_OK
            );
            for k in 0..3 {
                assert!((io[k] - tb[k]).abs() < 1e-12);
            }
            let mut bad: *mut mr_model = std::ptr::null_mut();
            assert_eq!(
                mr_model_new(
                    m.as_ptr(),
                    slist.as_ptr(),
                    6,
                    3,
                    mlist.as_ptr(),
                    3,
                    glist.as_ptr(),
                    3,
                    &mut bad
                ),
                mr_status::MR_STATUS_DIMENSION_MISMATCH
            );
            assert!(bad.is_null());
            mr_model_free(h);
            mr_model_free(std::ptr::null_mut());
        }
    }
}
