//! Chapter 9 of *Modern Robotics*: trajectory generation.
//!
//! Output sizes are computable from the inputs, so there is no size query: a joint
//! trajectory needs `N * n` doubles (N×n, column-major, one time step per row), a screw or
//! Cartesian trajectory `N * 16` doubles (N column-major 4×4 frames one after the other).
//! Step i (0-based) is at time `t = i · Tf / (N − 1)`.

use modern_robotics as mr;

use nalgebra::Matrix4;

use crate::boundary::{call, mr_status, Fail};
use crate::buffers::{count, dvec, mat4, Out, Scalar};

/// CubicTimeScaling: `s(t) = 3(t/Tf)² − 2(t/Tf)³` (Eq. 9.4 with zero end velocities); `t`
/// outside `[0, Tf]` is evaluated as is.
///
/// - `tf`: the total time Tf, `> 0`. `t`: the current time.
/// - `s_out`: receives s(t).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` if `tf`
/// is not `> 0` (NaN included).
///
/// # Safety
///
/// `s_out` must be NULL or point to a writable double.
#[no_mangle]
pub unsafe extern "C" fn mr_cubic_time_scaling(tf: f64, t: f64, s_out: *mut f64) -> mr_status {
    call("CubicTimeScaling", || {
        let out = Scalar::new(s_out, "s_out")?;
        let s = mr::CubicTimeScaling(tf, t)?;
        // SAFETY: `out` is non-null and writable.
        unsafe { out.write(s) };
        Ok(())
    })
}

/// QuinticTimeScaling: `s(t) = 10(t/Tf)³ − 15(t/Tf)⁴ + 6(t/Tf)⁵` (§9.2.2.1, zero end
/// velocities and accelerations); `t` outside `[0, Tf]` is evaluated as is.
///
/// - `tf`: the total time Tf, `> 0`. `t`: the current time.
/// - `s_out`: receives s(t).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` if `tf`
/// is not `> 0` (NaN included).
///
/// # Safety
///
/// `s_out` must be NULL or point to a writable double.
#[no_mangle]
pub unsafe extern "C" fn mr_quintic_time_scaling(tf: f64, t: f64, s_out: *mut f64) -> mr_status {
    call("QuinticTimeScaling", || {
        let out = Scalar::new(s_out, "s_out")?;
        let s = mr::QuinticTimeScaling(tf, t)?;
        // SAFETY: `out` is non-null and writable.
        unsafe { out.write(s) };
        Ok(())
    })
}

/// JointTrajectory: a straight-line joint-space trajectory `θ(t) = θ_start + s(t)(θ_end −
/// θ_start)` sampled at N evenly spaced times (§9.2.1).
///
/// - `thetastart`, `thetastart_len`, `thetaend`, `thetaend_len`: n entries each.
/// - `tf`: total time, `> 0`. `n_steps`: N, `>= 2`. `method`: 3 (cubic) or 5 (quintic), an `unsigned int`.
/// - `traj_out`, `traj_cap`: receives the N×n trajectory, column-major (row i = step i):
///   `traj_cap >= N * n`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if the
/// lengths differ; `MR_STATUS_INVALID_ARGUMENT` if `tf <= 0`, `N < 2` or `method` is not 3
/// or 5; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); the output must be writable for its capacity.
#[no_mangle]
pub unsafe extern "C" fn mr_joint_trajectory(
    thetastart: *const f64,
    thetastart_len: usize,
    thetaend: *const f64,
    thetaend_len: usize,
    tf: f64,
    n_steps: usize,
    method: std::ffi::c_uint,
    traj_out: *mut f64,
    traj_cap: usize,
) -> mr_status {
    call("JointTrajectory", || {
        const F: &str = "JointTrajectory";
        let out = Out::sized(traj_out, traj_cap, "traj_out")?;
        if thetaend_len != thetastart_len {
            return Err(Fail::Core(mr::Error::dimension(
                F,
                format!("thetaend has {thetaend_len} entries but thetastart has {thetastart_len}"),
            )));
        }
        out.fits(count(n_steps, thetastart_len, "traj_out")?)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (a, b) = unsafe {
            (
                dvec(thetastart, thetastart_len, "thetastart")?,
                dvec(thetaend, thetaend_len, "thetaend")?,
            )
        };
        let traj = mr::JointTrajectory(&a, &b, tf, n_steps, method)?;
        out.fits(traj.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(traj.as_slice()) };
        Ok(())
    })
}

/// Copies a list of frames into `out` as consecutive column-major 4×4 blocks (no
/// intermediate copy: the list may be large).
fn write_frames(out: &Out, frames: &[Matrix4<f64>]) -> Result<(), Fail> {
    let needed = count(frames.len(), 16, "traj_out")?;
    out.fits(needed)?;
    for (i, f) in frames.iter().enumerate() {
        // SAFETY: all `16 * frames.len()` doubles fit in `out` (checked just above).
        unsafe { out.write_at(16 * i, f.as_slice()) };
    }
    Ok(())
}

/// ScrewTrajectory: N frames along the constant screw motion from X_start to X_end,
/// `X(t) = X_start e^{log(X_start⁻¹ X_end) s(t)}` (Eq. 9.7).
///
/// - `xstart`, `xend`: 16 doubles each (4×4, column-major).
/// - `tf`: total time, `> 0`. `n_steps`: N, `>= 2`. `method`: 3 or 5.
/// - `traj_out`, `traj_cap`: receives N column-major 4×4 frames one after the other:
///   `traj_cap >= N * 16`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` if
/// `tf <= 0`, `N < 2` or `method` is not 3 or 5; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// `xstart` and `xend` must point to 16 readable doubles each; the output must be NULL with
/// `traj_cap == 0` or writable for `traj_cap` doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_screw_trajectory(
    xstart: *const f64,
    xend: *const f64,
    tf: f64,
    n_steps: usize,
    method: std::ffi::c_uint,
    traj_out: *mut f64,
    traj_cap: usize,
) -> mr_status {
    call("ScrewTrajectory", || {
        let out = Out::sized(traj_out, traj_cap, "traj_out")?;
        out.fits(count(n_steps, 16, "traj_out")?)?;
        // SAFETY: `xstart` and `xend` point to 16 doubles each (caller's contract).
        let (a, b) = unsafe { (mat4(xstart, "Xstart")?, mat4(xend, "Xend")?) };
        let traj = mr::ScrewTrajectory(&a, &b, tf, n_steps, method)?;
        write_frames(&out, &traj)
    })
}

/// CartesianTrajectory: N frames whose origin moves on the straight line from p_start to
/// p_end while the rotation follows `R_start e^{log(R_startᵀ R_end) s(t)}` (Eqs. 9.8–9.9).
///
/// - `xstart`, `xend`: 16 doubles each (4×4, column-major).
/// - `tf`: total time, `> 0`. `n_steps`: N, `>= 2`. `method`: 3 or 5.
/// - `traj_out`, `traj_cap`: receives N column-major 4×4 frames one after the other:
///   `traj_cap >= N * 16`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` if
/// `tf <= 0`, `N < 2` or `method` is not 3 or 5; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// `xstart` and `xend` must point to 16 readable doubles each; the output must be NULL with
/// `traj_cap == 0` or writable for `traj_cap` doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_cartesian_trajectory(
    xstart: *const f64,
    xend: *const f64,
    tf: f64,
    n_steps: usize,
    method: std::ffi::c_uint,
    traj_out: *mut f64,
    traj_cap: usize,
) -> mr_status {
    call("CartesianTrajectory", || {
        let out = Out::sized(traj_out, traj_cap, "traj_out")?;
        out.fits(count(n_steps, 16, "traj_out")?)?;
        // SAFETY: `xstart` and `xend` point to 16 doubles each (caller's contract).
        let (a, b) = unsafe { (mat4(xstart, "Xstart")?, mat4(xend, "Xend")?) };
        let traj = mr::CartesianTrajectory(&a, &b, tf, n_steps, method)?;
        write_frames(&out, &traj)
    })
}
