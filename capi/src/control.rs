//! Chapter 11 of *Modern Robotics*: robot control (computed torque, §11.4.1).
//!
//! The robot description (`mlist`, `glist`, `slist`, `g`) is laid out as in the dynamics
//! functions; trajectory matrices are N×n (N×6 for `ftipmat`) column-major, one time step
//! per row.

use modern_robotics as mr;

use crate::boundary::{call, mr_status};
use crate::buffers::{count, dmat, dvec, frames4, frames6, vec3, Out};
use crate::checks;

/// ComputedTorque: the computed-torque control law (Eq. 11.35):
/// `τ = M(θ)(θ̈_d + K_p θ_e + K_i ∫θ_e + K_d θ̇_e) + h(θ, θ̇)` with `θ_e = θ_d − θ`.
///
/// - `thetalist`, `dthetalist`, `eint` (each with its length): θ, θ̇ and the integral of the
///   error ∫θ_e, n entries each.
/// - `g` (3), `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`:
///   the robot model.
/// - `thetalistd`, `dthetalistd`, `ddthetalistd` (each with its length): the reference
///   θ_d, θ̇_d, θ̈_d, n entries each.
/// - `kp`, `ki`, `kd`: the scalar gains.
/// - `tau_out`, `tau_cap`: receives τ, n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_computed_torque(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    eint: *const f64,
    eint_len: usize,
    g: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    thetalistd: *const f64,
    thetalistd_len: usize,
    dthetalistd: *const f64,
    dthetalistd_len: usize,
    ddthetalistd: *const f64,
    ddthetalistd_len: usize,
    kp: f64,
    ki: f64,
    kd: f64,
    tau_out: *mut f64,
    tau_cap: usize,
) -> mr_status {
    call("ComputedTorque", || {
        const F: &str = "ComputedTorque";
        let out = Out::sized(tau_out, tau_cap, "tau_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::joints(F, "dthetalist", dthetalist_len, n)?;
        checks::joints(F, "eint", eint_len, n)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        checks::joints(F, "thetalistd", thetalistd_len, n)?;
        checks::joints(F, "dthetalistd", dthetalistd_len, n)?;
        checks::joints(F, "ddthetalistd", ddthetalistd_len, n)?;
        out.fits(n)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, ei, g, ml, gl, sl, thd, dthd, ddthd) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
                dvec(eint, eint_len, "eint")?,
                vec3(g, "g")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
                dvec(thetalistd, thetalistd_len, "thetalistd")?,
                dvec(dthetalistd, dthetalistd_len, "dthetalistd")?,
                dvec(ddthetalistd, ddthetalistd_len, "ddthetalistd")?,
            )
        };
        let tau = mr::ComputedTorque(
            &th, &dth, &ei, &g, ml, gl, &sl, &thd, &dthd, &ddthd, kp, ki, kd,
        )?;
        out.fits(tau.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(tau.as_slice()) };
        Ok(())
    })
}

/// SimulateControl: simulates computed-torque control of the robot (model `gtilde`,
/// `mtildelist`, `gtildelist`) tracking a reference trajectory while the true robot (`g`,
/// `mlist`, `glist`) is driven by the torques (§11.4.1): for each row k, τ_k =
/// ComputedTorque(model, row k of the reference), then `int_res` Euler steps of
/// ForwardDynamics(true robot, τ_k, row k of ftipmat) over `dt`.
///
/// - `thetalist`, `dthetalist` (each with its length): the initial state, n entries each.
/// - `g` (3): true gravity. `ftipmat`, `ftipmat_rows`, `ftipmat_cols`: N×6 tip wrenches.
/// - `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`: the true
///   robot.
/// - `thetamatd`, `dthetamatd`, `ddthetamatd` (each with rows, cols): the N×n reference
///   trajectory (N >= 1).
/// - `gtilde` (3), `mtildelist`/`mtildelist_len`, `gtildelist`/`gtildelist_len`: the
///   controller's model (n+1 frames, n inertias).
/// - `kp`, `ki`, `kd`: gains. `dt`: time step, `> 0`. `int_res`: Euler steps per row, `1 ..= 1 000 000`.
/// - `taumat_out`, `taumat_cap`: receives the N×n commanded torques, column-major
///   (`>= N * n`). `thetamat_out`, `thetamat_cap`: receives the N×n actual joint values.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_INVALID_ARGUMENT` if N < 1, `dt` is not `> 0` or `int_res` is 0 or above
/// 1 000 000;
/// `MR_STATUS_SINGULAR` if the true robot's mass matrix is singular;
/// `MR_STATUS_BUFFER_TOO_SMALL`;
/// `MR_STATUS_INVALID_ARGUMENT` if the two outputs overlap (nothing is written).
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the outputs must be writable for their capacities.
#[no_mangle]
pub unsafe extern "C" fn mr_simulate_control(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    g: *const f64,
    ftipmat: *const f64,
    ftipmat_rows: usize,
    ftipmat_cols: usize,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    thetamatd: *const f64,
    thetamatd_rows: usize,
    thetamatd_cols: usize,
    dthetamatd: *const f64,
    dthetamatd_rows: usize,
    dthetamatd_cols: usize,
    ddthetamatd: *const f64,
    ddthetamatd_rows: usize,
    ddthetamatd_cols: usize,
    gtilde: *const f64,
    mtildelist: *const f64,
    mtildelist_len: usize,
    gtildelist: *const f64,
    gtildelist_len: usize,
    kp: f64,
    ki: f64,
    kd: f64,
    dt: f64,
    int_res: usize,
    taumat_out: *mut f64,
    taumat_cap: usize,
    thetamat_out: *mut f64,
    thetamat_cap: usize,
) -> mr_status {
    call("SimulateControl", || {
        const F: &str = "SimulateControl";
        let out1 = Out::sized(taumat_out, taumat_cap, "taumat_out")?;
        let out2 = Out::sized(thetamat_out, thetamat_cap, "thetamat_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::joints(F, "dthetalist", dthetalist_len, n)?;
        let rows = checks::first_mat(F, "thetamatd", (thetamatd_rows, thetamatd_cols), n)?;
        let why = format!("thetamatd is {rows}×{n}");
        checks::mat(F, "Ftipmat", (ftipmat_rows, ftipmat_cols), rows, 6, &why)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        let (dr, dc) = (dthetamatd_rows, dthetamatd_cols);
        checks::mat(F, "dthetamatd", (dr, dc), rows, n, &why)?;
        let (ddr, ddc) = (ddthetamatd_rows, ddthetamatd_cols);
        checks::mat(F, "ddthetamatd", (ddr, ddc), rows, n, &why)?;
        let (mt, gt) = (mtildelist_len, gtildelist_len);
        checks::lists(F, "Mtildelist", mt, "Gtildelist", gt, n)?;
        checks::int_res(F, int_res)?;
        let needed = count(rows, n, "taumat_out")?;
        out1.fits(needed)?;
        out2.fits(needed)?;
        checks::disjoint(out1.region(needed), out2.region(needed))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, g, ft, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
                vec3(g, "g")?,
                dmat(ftipmat, ftipmat_rows, ftipmat_cols, "Ftipmat")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        // SAFETY: as above.
        let (thd, dthd, ddthd, gt, mtl, gtl) = unsafe {
            (
                dmat(thetamatd, thetamatd_rows, thetamatd_cols, "thetamatd")?,
                dmat(dthetamatd, dthetamatd_rows, dthetamatd_cols, "dthetamatd")?,
                dmat(
                    ddthetamatd,
                    ddthetamatd_rows,
                    ddthetamatd_cols,
                    "ddthetamatd",
                )?,
                vec3(gtilde, "gtilde")?,
                frames4(mtildelist, mtildelist_len, "Mtildelist")?,
                frames6(gtildelist, gtildelist_len, "Gtildelist")?,
            )
        };
        let (tau, theta) = mr::SimulateControl(
            &th, &dth, &g, &ft, ml, gl, &sl, &thd, &dthd, &ddthd, &gt, mtl, gtl, kp, ki, kd, dt,
            int_res,
        )?;
        out1.fits(tau.len())?;
        out2.fits(theta.len())?;
        // SAFETY: both results fit (checked).
        unsafe {
            out1.write(tau.as_slice());
            out2.write(theta.as_slice());
        }
        Ok(())
    })
}
