//! Chapter 5 of *Modern Robotics*: velocity kinematics (Jacobians).

use modern_robotics as mr;

use crate::boundary::{call, mr_status};
use crate::buffers::{count, dmat, dvec, Out};
use crate::checks;

/// JacobianBody: the 6×n body Jacobian `J_b(θ)` (Eq. 5.18), column i being
/// `Ad_{e^{−[Bₙ]θₙ} ⋯ e^{−[B_{i+1}]θ_{i+1}}}(Bᵢ)`.
///
/// - `blist`, `blist_rows`, `blist_cols`: Blist (column-major), must be 6×n.
/// - `thetalist`, `thetalist_len`: the n joint values.
/// - `jb_out`, `jb_cap`: receives J_b, 6×n column-major: needs `jb_cap >= 6 * n`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// Blist is not 6×n or `thetalist_len != n`; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); `jb_out` must be writable for `jb_cap` doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_jacobian_body(
    blist: *const f64,
    blist_rows: usize,
    blist_cols: usize,
    thetalist: *const f64,
    thetalist_len: usize,
    jb_out: *mut f64,
    jb_cap: usize,
) -> mr_status {
    call("JacobianBody", || {
        const F: &str = "JacobianBody";
        let out = Out::sized(jb_out, jb_cap, "jb_out")?;
        let n = checks::screw_list(F, "Blist", blist_rows, blist_cols)?;
        checks::len(F, "thetalist", thetalist_len, n, "Blist", "columns")?;
        out.fits(count(6, n, "jb_out")?)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (b, th) = unsafe {
            (
                dmat(blist, blist_rows, blist_cols, "Blist")?,
                dvec(thetalist, thetalist_len, "thetalist")?,
            )
        };
        let j = mr::jacobian_body(&b, &th)?;
        out.fits(j.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(j.as_slice()) };
        Ok(())
    })
}

/// JacobianSpace: the 6×n space Jacobian `J_s(θ)` (Eq. 5.11), column i being
/// `Ad_{e^{[S₁]θ₁} ⋯ e^{[S_{i−1}]θ_{i−1}}}(Sᵢ)`.
///
/// - `slist`, `slist_rows`, `slist_cols`: Slist (column-major), must be 6×n.
/// - `thetalist`, `thetalist_len`: the n joint values.
/// - `js_out`, `js_cap`: receives J_s, 6×n column-major: needs `js_cap >= 6 * n`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// Slist is not 6×n or `thetalist_len != n`; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); `js_out` must be writable for `js_cap` doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_jacobian_space(
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    thetalist: *const f64,
    thetalist_len: usize,
    js_out: *mut f64,
    js_cap: usize,
) -> mr_status {
    call("JacobianSpace", || {
        const F: &str = "JacobianSpace";
        let out = Out::sized(js_out, js_cap, "js_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::len(F, "thetalist", thetalist_len, n, "Slist", "columns")?;
        out.fits(count(6, n, "js_out")?)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (s, th) = unsafe {
            (
                dmat(slist, slist_rows, slist_cols, "Slist")?,
                dvec(thetalist, thetalist_len, "thetalist")?,
            )
        };
        let j = mr::jacobian_space(&s, &th)?;
        out.fits(j.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(j.as_slice()) };
        Ok(())
    })
}

/// JacobianSpaceDot: the time derivative of the space Jacobian, `d/dt J(θ(t))` at θ moving at θ̇
/// (6×n, column-major; `docs/SPEC.md` §10), for the `J̇θ̇` term of task-space control.
///
/// - `slist`, `slist_rows`, `slist_cols`: Slist (column-major), must be 6×n.
/// - `thetalist`, `thetalist_len` and `dthetalist`, `dthetalist_len`: θ and θ̇, n each.
/// - `jdot_out`, `jdot_cap`: receives J̇, 6×n column-major: needs `jdot_cap >= 6 * n`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// Slist is not 6×n or a joint vector does not have n entries; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); `jdot_out` must be writable for `jdot_cap` doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_jacobian_space_dot(
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    jdot_out: *mut f64,
    jdot_cap: usize,
) -> mr_status {
    call("JacobianSpaceDot", || {
        const F: &str = "JacobianSpaceDot";
        let out = Out::sized(jdot_out, jdot_cap, "jdot_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::len(F, "thetalist", thetalist_len, n, "Slist", "columns")?;
        checks::len(F, "dthetalist", dthetalist_len, n, "Slist", "columns")?;
        out.fits(count(6, n, "jdot_out")?)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (s, th, dth) = unsafe {
            (
                dmat(slist, slist_rows, slist_cols, "Slist")?,
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
            )
        };
        let j = mr::jacobian_space_dot(&s, &th, &dth)?;
        out.fits(j.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(j.as_slice()) };
        Ok(())
    })
}

/// JacobianBodyDot: the time derivative of the body Jacobian, `d/dt J(θ(t))` at θ moving at θ̇
/// (6×n, column-major; `docs/SPEC.md` §10), for the `J̇θ̇` term of task-space control.
///
/// - `blist`, `blist_rows`, `blist_cols`: Blist (column-major), must be 6×n.
/// - `thetalist`, `thetalist_len` and `dthetalist`, `dthetalist_len`: θ and θ̇, n each.
/// - `jdot_out`, `jdot_cap`: receives J̇, 6×n column-major: needs `jdot_cap >= 6 * n`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// Blist is not 6×n or a joint vector does not have n entries; `MR_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); `jdot_out` must be writable for `jdot_cap` doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_jacobian_body_dot(
    blist: *const f64,
    blist_rows: usize,
    blist_cols: usize,
    thetalist: *const f64,
    thetalist_len: usize,
    dthetalist: *const f64,
    dthetalist_len: usize,
    jdot_out: *mut f64,
    jdot_cap: usize,
) -> mr_status {
    call("JacobianBodyDot", || {
        const F: &str = "JacobianBodyDot";
        let out = Out::sized(jdot_out, jdot_cap, "jdot_out")?;
        let n = checks::screw_list(F, "Blist", blist_rows, blist_cols)?;
        checks::len(F, "thetalist", thetalist_len, n, "Blist", "columns")?;
        checks::len(F, "dthetalist", dthetalist_len, n, "Blist", "columns")?;
        out.fits(count(6, n, "jdot_out")?)?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (s, th, dth) = unsafe {
            (
                dmat(blist, blist_rows, blist_cols, "Blist")?,
                dvec(thetalist, thetalist_len, "thetalist")?,
                dvec(dthetalist, dthetalist_len, "dthetalist")?,
            )
        };
        let j = mr::jacobian_body_dot(&s, &th, &dth)?;
        out.fits(j.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(j.as_slice()) };
        Ok(())
    })
}
