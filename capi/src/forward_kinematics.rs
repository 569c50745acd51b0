//! Chapter 4 of *Modern Robotics*: forward kinematics by the product of exponentials.

use modern_robotics as mr;

use crate::boundary::{call, mr_status};
use crate::buffers::{dmat, dvec, mat4, Out};
use crate::checks;

/// FKinBody: the end-effector frame `T = M e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ}` from the body-frame
/// screw axes (Eq. 4.16).
///
/// - `m`: 16 doubles, the home configuration M (4×4, column-major).
/// - `blist`, `blist_rows`, `blist_cols`: Blist, `blist_rows × blist_cols` column-major
///   doubles, one screw axis `[ω; v]` per column; must be 6×n (n = `blist_cols`, 0 allowed).
/// - `thetalist`, `thetalist_len`: the n joint values.
/// - `t_out`: 16 doubles, receives T (column-major).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// `blist_rows != 6` or `thetalist_len != blist_cols`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); `t_out` must be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_fkin_body(
    m: *const f64,
    blist: *const f64,
    blist_rows: usize,
    blist_cols: usize,
    thetalist: *const f64,
    thetalist_len: usize,
    t_out: *mut f64,
) -> mr_status {
    call("FKinBody", || {
        const F: &str = "FKinBody";
        let out = Out::fixed(t_out, 16, "t_out")?;
        let n = checks::screw_list(F, "Blist", blist_rows, blist_cols)?;
        checks::len(F, "thetalist", thetalist_len, n, "Blist", "columns")?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (m, b, th) = unsafe {
            (
                mat4(m, "M")?,
                dmat(blist, blist_rows, blist_cols, "Blist")?,
                dvec(thetalist, thetalist_len, "thetalist")?,
            )
        };
        let t = mr::fkin_body(&m, &b, &th)?;
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(t.as_slice()) };
        Ok(())
    })
}

/// FKinSpace: the end-effector frame `T = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M` from the space-frame
/// screw axes (Eq. 4.14).
///
/// - `m`: 16 doubles, the home configuration M (4×4, column-major).
/// - `slist`, `slist_rows`, `slist_cols`: Slist, `slist_rows × slist_cols` column-major
///   doubles, one screw axis `[ω; v]` per column; must be 6×n (n = `slist_cols`, 0 allowed).
/// - `thetalist`, `thetalist_len`: the n joint values.
/// - `t_out`: 16 doubles, receives T (column-major).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` if
/// `slist_rows != 6` or `thetalist_len != slist_cols`.
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); `t_out` must be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_fkin_space(
    m: *const f64,
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    thetalist: *const f64,
    thetalist_len: usize,
    t_out: *mut f64,
) -> mr_status {
    call("FKinSpace", || {
        const F: &str = "FKinSpace";
        let out = Out::fixed(t_out, 16, "t_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::len(F, "thetalist", thetalist_len, n, "Slist", "columns")?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (m, s, th) = unsafe {
            (
                mat4(m, "M")?,
                dmat(slist, slist_rows, slist_cols, "Slist")?,
                dvec(thetalist, thetalist_len, "thetalist")?,
            )
        };
        let t = mr::fkin_space(&m, &s, &th)?;
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(t.as_slice()) };
        Ok(())
    })
}
