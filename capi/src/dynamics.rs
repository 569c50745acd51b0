//! Chapter 8 of *Modern Robotics*: dynamics of open chains.
//!
//! The robot description shared by these functions (n joints):
//!
//! - `mlist`, `mlist_len`: Mlist, `mlist_len` column-major 4×4 frames stored one after the
//!   other (`16 * mlist_len` doubles); `Mlist[i]` is M_{i,i+1}, the home-position frame of
//!   link i+1 (at its centre of mass) relative to link i; the last one is the end-effector
//!   frame relative to link n. Must hold n+1 frames.
//! - `glist`, `glist_len`: Glist, `glist_len` column-major 6×6 spatial inertias G_i
//!   (Eq. 8.32), contiguous (`36 * glist_len` doubles). Must hold n matrices.
//! - `slist`, `slist_rows`, `slist_cols`: Slist, the screw axes in the space frame, one per
//!   column; must be 6×n (n = `slist_cols`).
//! - `g`: 3 doubles, gravitational acceleration; `ftip`: 6 doubles, the wrench `[m; f]` the
//!   end-effector applies, in frame {n+1}.
//!
//! Trajectory matrices (`thetamat`, `taumat`, `ftipmat`, …) are N×n (N×6 for `ftipmat`)
//! column-major: one time step per row.

use modern_robotics as mr;

use crate::boundary::{call, mr_status, Fail};
use crate::buffers::{count, dmat, dvec, frames4, frames6, vec3, vec6, Out};
use crate::checks;

/// InverseDynamics: the joint forces/torques `τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip` by
/// the recursive Newton–Euler algorithm (Eqs. 8.50–8.56).
///
/// - `thetalist`, `dthetalist`, `ddthetalist` (each with its length): θ, θ̇, θ̈, n entries
///   each.
/// - `g` (3), `ftip` (6), `mlist`/`mlist_len`, `glist`/`glist_len`,
///   `slist`/`slist_rows`/`slist_cols`: the robot (see the chapter's conventions).
/// - `taulist_out`, `taulist_cap`: receives τ, n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` on any
/// shape mismatch; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_inverse_dynamics(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    ddthetalist: *const f64,
    ddthetalist_len: usize,
    g: *const f64,
    ftip: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    taulist_out: *mut f64,
    taulist_cap: usize,
) -> mr_status {
    call("InverseDynamics", || {
        const F: &str = "InverseDynamics";
        let out = Out::sized(taulist_out, taulist_cap, "taulist_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::joints(F, "dthetalist", dthetalist_len, n)?;
        checks::joints(F, "ddthetalist", ddthetalist_len, n)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        out.fits(n)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, ddth, g, ftip, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
                dvec(ddthetalist, ddthetalist_len, "ddthetalist")?,
                vec3(g, "g")?,
                vec6(ftip, "Ftip")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let tau = mr::InverseDynamics(&th, &dth, &ddth, &g, &ftip, ml, gl, &sl)?;
        out.fits(tau.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(tau.as_slice()) };
        Ok(())
    })
}

/// MassMatrix: the n×n joint-space mass matrix M(θ) of Eq. 8.1 (column i is the inverse
/// dynamics with θ̈ = eᵢ and θ̇, g, F_tip zero).
///
/// - `thetalist`, `thetalist_len`: θ, n entries.
/// - `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`: the robot.
/// - `m_out`, `m_cap`: receives M(θ), n×n column-major (`m_cap >= n * n`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_mass_matrix(
    thetalist: *const f64,
    thetalist_len: usize,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    m_out: *mut f64,
    m_cap: usize,
) -> mr_status {
    call("MassMatrix", || {
        const F: &str = "MassMatrix";
        let out = Out::sized(m_out, m_cap, "m_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        out.fits(count(n, n, "m_out")?)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let m = mr::MassMatrix(&th, ml, gl, &sl)?;
        out.fits(m.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(m.as_slice()) };
        Ok(())
    })
}

/// VelQuadraticForces: the Coriolis and centripetal terms c(θ, θ̇) of Eq. 8.1 (inverse
/// dynamics with θ̈, g and F_tip zero).
///
/// - `thetalist`, `dthetalist` (each with its length): θ and θ̇, n entries each.
/// - `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`: the robot.
/// - `c_out`, `c_cap`: receives c, n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_vel_quadratic_forces(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    c_out: *mut f64,
    c_cap: usize,
) -> mr_status {
    call("VelQuadraticForces", || {
        const F: &str = "VelQuadraticForces";
        let out = Out::sized(c_out, c_cap, "c_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::joints(F, "dthetalist", dthetalist_len, n)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        out.fits(n)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let c = mr::VelQuadraticForces(&th, &dth, ml, gl, &sl)?;
        out.fits(c.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(c.as_slice()) };
        Ok(())
    })
}

/// GravityForces: the joint forces/torques g(θ) needed to hold the chain against gravity
/// (inverse dynamics with θ̇, θ̈ and F_tip zero).
///
/// - `thetalist`, `thetalist_len`: θ, n entries.
/// - `g`: 3 doubles, gravitational acceleration.
/// - `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`: the robot.
/// - `grav_out`, `grav_cap`: receives g(θ), n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_gravity_forces(
    thetalist: *const f64,
    thetalist_len: usize,
    g: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    grav_out: *mut f64,
    grav_cap: usize,
) -> mr_status {
    call("GravityForces", || {
        const F: &str = "GravityForces";
        let out = Out::sized(grav_out, grav_cap, "grav_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        out.fits(n)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, g, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                vec3(g, "g")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let r = mr::GravityForces(&th, &g, ml, gl, &sl)?;
        out.fits(r.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(r.as_slice()) };
        Ok(())
    })
}

/// EndEffectorForces: the joint forces/torques `Jᵀ(θ)F_tip` needed only to create the tip
/// wrench (inverse dynamics with θ̇, θ̈ and g zero).
///
/// - `thetalist`, `thetalist_len`: θ, n entries.
/// - `ftip`: 6 doubles, the wrench F_tip in frame {n+1}.
/// - `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`: the robot.
/// - `tau_out`, `tau_cap`: receives `Jᵀ F_tip`, n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_end_effector_forces(
    thetalist: *const f64,
    thetalist_len: usize,
    ftip: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    tau_out: *mut f64,
    tau_cap: usize,
) -> mr_status {
    call("EndEffectorForces", || {
        const F: &str = "EndEffectorForces";
        let out = Out::sized(tau_out, tau_cap, "tau_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        out.fits(n)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, ftip, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                vec6(ftip, "Ftip")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let r = mr::EndEffectorForces(&th, &ftip, ml, gl, &sl)?;
        out.fits(r.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(r.as_slice()) };
        Ok(())
    })
}

/// ForwardDynamics: the joint accelerations `θ̈ = M(θ)⁻¹(τ − c(θ, θ̇) − g(θ) − Jᵀ(θ)F_tip)`
/// (Eq. 8.1 solved for θ̈, §8.5).
///
/// - `thetalist`, `dthetalist`, `taulist` (each with its length): θ, θ̇, τ, n entries each.
/// - `g` (3), `ftip` (6), `mlist`/`mlist_len`, `glist`/`glist_len`,
///   `slist`/`slist_rows`/`slist_cols`: the robot.
/// - `ddthetalist_out`, `ddthetalist_cap`: receives θ̈, n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_SINGULAR` if the mass matrix is not positive definite (e.g. an all-zero
/// Glist); `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_forward_dynamics(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    taulist: *const f64,
    taulist_len: usize,
    g: *const f64,
    ftip: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    ddthetalist_out: *mut f64,
    ddthetalist_cap: usize,
) -> mr_status {
    call("ForwardDynamics", || {
        const F: &str = "ForwardDynamics";
        let out = Out::sized(ddthetalist_out, ddthetalist_cap, "ddthetalist_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::joints(F, "dthetalist", dthetalist_len, n)?;
        checks::joints(F, "taulist", taulist_len, n)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        out.fits(n)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, tau, g, ftip, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
                dvec(taulist, taulist_len, "taulist")?,
                vec3(g, "g")?,
                vec6(ftip, "Ftip")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let dd = mr::ForwardDynamics(&th, &dth, &tau, &g, &ftip, ml, gl, &sl)?;
        out.fits(dd.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(dd.as_slice()) };
        Ok(())
    })
}

/// EulerStep: one first-order Euler step (§8.5): `θ + Δt θ̇` and `θ̇ + Δt θ̈`.
///
/// - `thetalist`, `dthetalist`, `ddthetalist` (each with its length): n entries each.
/// - `dt`: the time step, `> 0`.
/// - `thetalist_out`, `thetalist_cap`: receives the next θ, n doubles.
/// - `dthetalist_out`, `dthetalist_cap`: receives the next θ̇, n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if the
/// lengths differ; `MR_STATUS_INVALID_ARGUMENT` if `dt` is not `> 0` (NaN included);
/// `MR_STATUS_BUFFER_TOO_SMALL`;
/// `MR_STATUS_INVALID_ARGUMENT` if the two outputs overlap (nothing is written).
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the outputs must be writable for their capacities.
#[no_mangle]
pub unsafe extern "C" fn mr_euler_step(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    ddthetalist: *const f64,
    ddthetalist_len: usize,
    dt: f64,
    thetalist_out: *mut f64,
    thetalist_cap: usize,
    dthetalist_out: *mut f64,
    dthetalist_cap: usize,
) -> mr_status {
    call("EulerStep", || {
        const F: &str = "EulerStep";
        let out1 = Out::sized(thetalist_out, thetalist_cap, "thetalist_out")?;
        let out2 = Out::sized(dthetalist_out, dthetalist_cap, "dthetalist_out")?;
        let n = thetalist_len;
        checks::len(F, "dthetalist", dthetalist_len, n, "thetalist", "entries")?;
        checks::len(F, "ddthetalist", ddthetalist_len, n, "thetalist", "entries")?;
        out1.fits(n)?;
        out2.fits(n)?;
        checks::disjoint(out1.region(n), out2.region(n))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, ddth) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
                dvec(ddthetalist, ddthetalist_len, "ddthetalist")?,
            )
        };
        let (a, b) = mr::EulerStep(&th, &dth, &ddth, dt)?;
        out1.fits(a.len())?;
        out2.fits(b.len())?;
        // SAFETY: both results fit (checked).
        unsafe {
            out1.write(a.as_slice());
            out2.write(b.as_slice());
        }
        Ok(())
    })
}

/// InverseDynamicsTrajectory: the joint forces/torques along a trajectory: row k of the
/// result is InverseDynamics of row k of the inputs (§8.5).
///
/// - `thetamat`, `dthetamat`, `ddthetamat` (each with rows, cols): N×n column-major, the
///   same N for all (N = 0 allowed).
/// - `g` (3): gravity. `ftipmat`, `ftipmat_rows`, `ftipmat_cols`: N×6 tip wrenches.
/// - `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`: the robot.
/// - `taumat_out`, `taumat_cap`: receives the N×n torques, column-major
///   (`taumat_cap >= N * n`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_inverse_dynamics_trajectory(
    thetamat: *const f64,
    thetamat_rows: usize,
    thetamat_cols: usize,
    dthetamat: *const f64,
    dthetamat_rows: usize,
    dthetamat_cols: usize,
    ddthetamat: *const f64,
    ddthetamat_rows: usize,
    ddthetamat_cols: usize,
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
    taumat_out: *mut f64,
    taumat_cap: usize,
) -> mr_status {
    call("InverseDynamicsTrajectory", || {
        const F: &str = "InverseDynamicsTrajectory";
        let out = Out::sized(taumat_out, taumat_cap, "taumat_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        let rows = checks::first_mat(F, "thetamat", (thetamat_rows, thetamat_cols), n)?;
        let why = format!("thetamat is {rows}×{n}");
        let dd = (ddthetamat_rows, ddthetamat_cols);
        checks::mat(
            F,
            "dthetamat",
            (dthetamat_rows, dthetamat_cols),
            rows,
            n,
            &why,
        )?;
        checks::mat(F, "ddthetamat", dd, rows, n, &why)?;
        checks::mat(F, "Ftipmat", (ftipmat_rows, ftipmat_cols), rows, 6, &why)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        out.fits(count(rows, n, "taumat_out")?)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, ddth, g, ft, ml, gl, sl) = unsafe {
            (
                dmat(thetamat, thetamat_rows, thetamat_cols, "thetamat")?,
                dmat(dthetamat, dthetamat_rows, dthetamat_cols, "dthetamat")?,
                dmat(ddthetamat, ddthetamat_rows, ddthetamat_cols, "ddthetamat")?,
                vec3(g, "g")?,
                dmat(ftipmat, ftipmat_rows, ftipmat_cols, "Ftipmat")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let tau = mr::InverseDynamicsTrajectory(&th, &dth, &ddth, &g, &ft, ml, gl, &sl)?;
        out.fits(tau.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(tau.as_slice()) };
        Ok(())
    })
}

/// ForwardDynamicsTrajectory: simulates the chain under an open-loop torque history (§8.5):
/// row 0 of the results is the initial state; row k+1 is reached from row k by `int_res`
/// Euler steps of `dt / int_res` with θ̈ = ForwardDynamics(θ, θ̇, row k of taumat, g, row k of
/// ftipmat). The last rows of taumat and ftipmat are not used (as in the reference).
///
/// - `thetalist`, `dthetalist` (each with its length): the initial state, n entries each.
/// - `taumat`, `taumat_rows`, `taumat_cols`: N×n torques (N >= 1).
/// - `g` (3): gravity. `ftipmat`, `ftipmat_rows`, `ftipmat_cols`: N×6 tip wrenches.
/// - `mlist`/`mlist_len`, `glist`/`glist_len`, `slist`/`slist_rows`/`slist_cols`: the robot.
/// - `dt`: the time between rows, `> 0`; `int_res`: Euler steps per row, `1 ..= 1 000 000`.
/// - `thetamat_out`, `thetamat_cap`: receives the N×n joint values, column-major
///   (`>= N * n`). `dthetamat_out`, `dthetamat_cap`: receives the N×n joint rates.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_INVALID_ARGUMENT` if N < 1, `dt` is not `> 0` or `int_res` is 0 or above
/// 1 000 000;
/// `MR_STATUS_SINGULAR` if the mass matrix becomes singular; `MR_STATUS_BUFFER_TOO_SMALL`;
/// `MR_STATUS_INVALID_ARGUMENT` if the two outputs overlap (nothing is written).
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the outputs must be writable for their capacities.
#[no_mangle]
pub unsafe extern "C" fn mr_forward_dynamics_trajectory(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    taumat: *const f64,
    taumat_rows: usize,
    taumat_cols: usize,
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
    dt: f64,
    int_res: usize,
    thetamat_out: *mut f64,
    thetamat_cap: usize,
    dthetamat_out: *mut f64,
    dthetamat_cap: usize,
) -> mr_status {
    call("ForwardDynamicsTrajectory", || {
        const F: &str = "ForwardDynamicsTrajectory";
        let out1 = Out::sized(thetamat_out, thetamat_cap, "thetamat_out")?;
        let out2 = Out::sized(dthetamat_out, dthetamat_cap, "dthetamat_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::joints(F, "thetalist", thetalist_len, n)?;
        checks::joints(F, "dthetalist", dthetalist_len, n)?;
        let rows = checks::first_mat(F, "taumat", (taumat_rows, taumat_cols), n)?;
        let why = format!("taumat is {rows}×{n}");
        checks::mat(F, "Ftipmat", (ftipmat_rows, ftipmat_cols), rows, 6, &why)?;
        checks::lists(F, "Mlist", mlist_len, "Glist", glist_len, n)?;
        checks::int_res(F, int_res)?;
        let needed = count(rows, n, "thetamat_out")?;
        out1.fits(needed)?;
        out2.fits(needed)?;
        checks::disjoint(out1.region(needed), out2.region(needed))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (th, dth, tau, g, ft, ml, gl, sl) = unsafe {
            (
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
                dmat(taumat, taumat_rows, taumat_cols, "taumat")?,
                vec3(g, "g")?,
                dmat(ftipmat, ftipmat_rows, ftipmat_cols, "Ftipmat")?,
                frames4(mlist, mlist_len, "Mlist")?,
                frames6(glist, glist_len, "Glist")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
            )
        };
        let (a, b) =
            mr::ForwardDynamicsTrajectory(&th, &dth, &tau, &g, &ft, ml, gl, &sl, dt, int_res)?;
        out1.fits(a.len())?;
        out2.fits(b.len())?;
        // SAFETY: both results fit (checked).
        unsafe {
            out1.write(a.as_slice());
            out2.write(b.as_slice());
        }
        Ok(())
    })
}

/// The arguments every derivative of the dynamics takes, as the caller states them: three
/// joint vectors (θ, θ̇, and θ̈ or τ), `g`, `Ftip` and the robot.
struct DynArgs {
    vecs: [(*const f64, usize, &'static str); 3],
    g: *const f64,
    ftip: *const f64,
    mlist: (*const f64, usize),
    glist: (*const f64, usize),
    slist: (*const f64, usize, usize),
}

/// The inputs of a derivative call, copied (the robot's lists borrowed).
type DynInputs<'a> = (
    [nalgebra::DVector<f64>; 3],
    nalgebra::Vector3<f64>,
    nalgebra::Vector6<f64>,
    &'a [nalgebra::Matrix4<f64>],
    &'a [nalgebra::Matrix6<f64>],
    nalgebra::DMatrix<f64>,
);

impl DynArgs {
    /// The size-only checks of the function `f` (the order of InverseDynamics and
    /// ForwardDynamics): the screw list, the three joint vectors, the two lists. Returns n.
    fn check(&self, f: &'static str) -> Result<usize, Fail> {
        let n = checks::screw_list(f, "Slist", self.slist.1, self.slist.2)?;
        for (_, len, name) in self.vecs {
            checks::joints(f, name, len, n)?;
        }
        checks::lists(f, "Mlist", self.mlist.1, "Glist", self.glist.1, n)?;
        Ok(n)
    }

    /// The inputs, read after [`DynArgs::check`].
    ///
    /// # Safety
    ///
    /// Every pointer must refer to the number of doubles its stated sizes give.
    unsafe fn read<'a>(&self) -> Result<DynInputs<'a>, Fail> {
        let [a, b, c] = self.vecs;
        // SAFETY: forwarded contract.
        unsafe {
            Ok((
                [
                    dvec(a.0, a.1, a.2)?,
                    dvec(b.0, b.1, b.2)?,
                    dvec(c.0, c.1, c.2)?,
                ],
                vec3(self.g, "g")?,
                vec6(self.ftip, "Ftip")?,
                frames4(self.mlist.0, self.mlist.1, "Mlist")?,
                frames6(self.glist.0, self.glist.1, "Glist")?,
                dmat(self.slist.0, self.slist.1, self.slist.2, "Slist")?,
            ))
        }
    }
}

/// Writes each result into its output (every output already checked to fit its result's
/// size and to overlap no other).
fn write_results(outs: &[&Out], results: &[&nalgebra::DMatrix<f64>]) -> Result<(), Fail> {
    for (o, r) in outs.iter().zip(results) {
        o.fits(r.len())?;
    }
    for (o, r) in outs.iter().zip(results) {
        // SAFETY: the result fits (checked above).
        unsafe { o.write(r.as_slice()) };
    }
    Ok(())
}

/// InverseDynamicsDerivatives: the partial derivatives of InverseDynamics, `∂τ/∂θ` and
/// `∂τ/∂θ̇` (n×n each, column-major, entry (i, k) = `∂τᵢ/∂θₖ`), by the analytic O(n²)
/// recursion of `docs/SPEC.md` §10 (Eqs. 8.50–8.54 differentiated).
///
/// - `thetalist`, `dthetalist`, `ddthetalist` (each with its length): θ, θ̇, θ̈, n entries
///   each; `g` (3), `ftip` (6), `mlist`/`mlist_len`, `glist`/`glist_len`,
///   `slist`/`slist_rows`/`slist_cols`: as for `mr_inverse_dynamics`.
/// - `dtau_dtheta_out`, `dtau_dtheta_cap` and `dtau_ddtheta_out`, `dtau_ddtheta_cap`: receive
///   the two n×n matrices (capacity ≥ n² each).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_INVALID_ARGUMENT` if the outputs overlap
/// (nothing is written) or the workspace cannot be allocated.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the outputs must be writable for their capacities.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_inverse_dynamics_derivatives(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    ddthetalist: *const f64,
    ddthetalist_len: usize,
    g: *const f64,
    ftip: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    dtau_dtheta_out: *mut f64,
    dtau_dtheta_cap: usize,
    dtau_ddtheta_out: *mut f64,
    dtau_ddtheta_cap: usize,
) -> mr_status {
    call("InverseDynamicsDerivatives", || {
        const F: &str = "InverseDynamicsDerivatives";
        let out1 = Out::sized(dtau_dtheta_out, dtau_dtheta_cap, "dtau_dtheta_out")?;
        let out2 = Out::sized(dtau_ddtheta_out, dtau_ddtheta_cap, "dtau_ddtheta_out")?;
        let args = DynArgs {
            vecs: [
                (thetalist, thetalist_len, "thetalist"),
                (dthetalist, dthetalist_len, "dthetalist"),
                (ddthetalist, ddthetalist_len, "ddthetalist"),
            ],
            g,
            ftip,
            mlist: (mlist, mlist_len),
            glist: (glist, glist_len),
            slist: (slist, slist_rows, slist_cols),
        };
        let n = args.check(F)?;
        let nn = count(n, n, "dtau_dtheta_out")?;
        out1.fits(nn)?;
        out2.fits(nn)?;
        checks::disjoint(out1.region(nn), out2.region(nn))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let ([th, dth, ddth], g, ftip, ml, gl, sl) = unsafe { args.read() }?;
        let (a, b) = mr::InverseDynamicsDerivatives(&th, &dth, &ddth, &g, &ftip, ml, gl, &sl)?;
        write_results(&[&out1, &out2], &[&a, &b])
    })
}

/// ForwardDynamicsDerivatives: the partial derivatives of ForwardDynamics, `∂θ̈/∂θ`,
/// `∂θ̈/∂θ̇` and `∂θ̈/∂τ = M(θ)⁻¹` (n×n each, column-major), as `−M⁻¹` times the inverse
/// dynamics' derivatives at θ̈ = ForwardDynamics(θ, θ̇, τ) (`docs/SPEC.md` §10).
///
/// - `thetalist`, `dthetalist`, `taulist` (each with its length): θ, θ̇, τ; the robot as for
///   `mr_forward_dynamics`.
/// - `dddtheta_dtheta_out`, `dddtheta_ddtheta_out`, `dddtheta_dtau_out` with their
///   capacities (≥ n² each): the three results.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_SINGULAR` as `mr_forward_dynamics`;
/// `MR_STATUS_INVALID_ARGUMENT` if two outputs overlap (nothing is written).
///
/// # Safety
///
/// As for `mr_inverse_dynamics_derivatives`.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_forward_dynamics_derivatives(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    taulist: *const f64,
    taulist_len: usize,
    g: *const f64,
    ftip: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    dddtheta_dtheta_out: *mut f64,
    dddtheta_dtheta_cap: usize,
    dddtheta_ddtheta_out: *mut f64,
    dddtheta_ddtheta_cap: usize,
    dddtheta_dtau_out: *mut f64,
    dddtheta_dtau_cap: usize,
) -> mr_status {
    call("ForwardDynamicsDerivatives", || {
        const F: &str = "ForwardDynamicsDerivatives";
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
        let args = DynArgs {
            vecs: [
                (thetalist, thetalist_len, "thetalist"),
                (dthetalist, dthetalist_len, "dthetalist"),
                (taulist, taulist_len, "taulist"),
            ],
            g,
            ftip,
            mlist: (mlist, mlist_len),
            glist: (glist, glist_len),
            slist: (slist, slist_rows, slist_cols),
        };
        let n = args.check(F)?;
        let nn = count(n, n, "dddtheta_dtheta_out")?;
        out1.fits(nn)?;
        out2.fits(nn)?;
        out3.fits(nn)?;
        checks::disjoint(out1.region(nn), out2.region(nn))?;
        checks::disjoint(out1.region(nn), out3.region(nn))?;
        checks::disjoint(out2.region(nn), out3.region(nn))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let ([th, dth, tau], g, ftip, ml, gl, sl) = unsafe { args.read() }?;
        let (a, b, c) = mr::ForwardDynamicsDerivatives(&th, &dth, &tau, &g, &ftip, ml, gl, &sl)?;
        write_results(&[&out1, &out2, &out3], &[&a, &b, &c])
    })
}

/// EulerStepDerivatives: the linearisation of one Euler step of the forward dynamics,
/// `x⁺ = (θ + Δt θ̇, θ̇ + Δt·ForwardDynamics(θ, θ̇, τ))`: `A = ∂x⁺/∂(θ, θ̇)` (2n×2n) and
/// `B = ∂x⁺/∂τ` (2n×n), column-major (`docs/SPEC.md` §10).
///
/// - the inputs of `mr_forward_dynamics`, then `dt` (> 0);
/// - `a_out`, `a_cap` (≥ 4n²) and `b_out`, `b_cap` (≥ 2n²): the results.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`;
/// `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_SINGULAR` as `mr_forward_dynamics`;
/// `MR_STATUS_INVALID_ARGUMENT` if `dt` is not > 0 (NaN included) or the outputs overlap.
///
/// # Safety
///
/// As for `mr_inverse_dynamics_derivatives`.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_euler_step_derivatives(
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    taulist: *const f64,
    taulist_len: usize,
    g: *const f64,
    ftip: *const f64,
    mlist: *const f64,
    mlist_len: usize,
    glist: *const f64,
    glist_len: usize,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    dt: f64,
    a_out: *mut f64,
    a_cap: usize,
    b_out: *mut f64,
    b_cap: usize,
) -> mr_status {
    call("EulerStepDerivatives", || {
        const F: &str = "EulerStepDerivatives";
        let out1 = Out::sized(a_out, a_cap, "a_out")?;
        let out2 = Out::sized(b_out, b_cap, "b_out")?;
        let args = DynArgs {
            vecs: [
                (thetalist, thetalist_len, "thetalist"),
                (dthetalist, dthetalist_len, "dthetalist"),
                (taulist, taulist_len, "taulist"),
            ],
            g,
            ftip,
            mlist: (mlist, mlist_len),
            glist: (glist, glist_len),
            slist: (slist, slist_rows, slist_cols),
        };
        let n = args.check(F)?;
        let two_n = count(2, n, "a_out")?;
        let (na, nb) = (count(two_n, two_n, "a_out")?, count(two_n, n, "b_out")?);
        out1.fits(na)?;
        out2.fits(nb)?;
        checks::disjoint(out1.region(na), out2.region(nb))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let ([th, dth, tau], g, ftip, ml, gl, sl) = unsafe { args.read() }?;
        let (a, b) = mr::EulerStepDerivatives(&th, &dth, &tau, &g, &ftip, ml, gl, &sl, dt)?;
        write_results(&[&out1, &out2], &[&a, &b])
    })
}
