//! Chapter 6 of *Modern Robotics*: numerical inverse kinematics (Newton–Raphson, §6.2).
//!
//! Not converging is not an error: the call succeeds and writes `false` to `*success_out`,
//! as the reference returns `(thetalist, False)`.

use modern_robotics as mr;

use crate::boundary::{call, mr_status};
use crate::buffers::{dmat, dvec, mat4, Out, Scalar};
use crate::checks;

/// IKinBody: Newton–Raphson inverse kinematics in the body frame (Algorithm of §6.2.2): at
/// most 20 iterations of `θ ← θ + J_b⁺(θ) V_b` from `thetalist0` until `‖ω_b‖ ≤ eomg` and
/// `‖v_b‖ ≤ ev`.
///
/// - `blist`, `blist_rows`, `blist_cols`: Blist (column-major), must be 6×n.
/// - `m`: 16 doubles, the home configuration M. `t`: 16 doubles, the target T_sd.
/// - `thetalist0`, `thetalist0_len`: the n-entry initial guess (not modified).
/// - `eomg`, `ev`: the orientation and position tolerances, both `>= 0`.
/// - `thetalist_out`, `thetalist_cap`: receives the n joint values (`thetalist_cap >= n`).
/// - `success_out`: receives whether the tolerances were met.
///
/// Returns `MR_STATUS_OK` (whether or not it converged); `MR_STATUS_NULL_POINTER`;
/// `MR_STATUS_DIMENSION_MISMATCH` if Blist is not 6×n or `thetalist0_len != n`;
/// `MR_STATUS_INVALID_ARGUMENT` if `eomg` or `ev` is negative or NaN;
/// `MR_STATUS_BUFFER_TOO_SMALL`;
/// `MR_STATUS_INVALID_ARGUMENT` if the two outputs overlap (nothing is written).
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); the outputs must be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_ikin_body(
    blist: *const f64,
    blist_rows: usize,
    blist_cols: usize,
    m: *const f64,
    t: *const f64,
    thetalist0: *const f64,
    thetalist0_len: usize,
    eomg: f64,
    ev: f64,
    thetalist_out: *mut f64,
    thetalist_cap: usize,
    success_out: *mut bool,
) -> mr_status {
    call("IKinBody", || {
        const F: &str = "IKinBody";
        let out = Out::sized(thetalist_out, thetalist_cap, "thetalist_out")?;
        let ok_out = Scalar::new(success_out, "success_out")?;
        let n = checks::screw_list(F, "Blist", blist_rows, blist_cols)?;
        checks::len(F, "thetalist0", thetalist0_len, n, "Blist", "columns")?;
        out.fits(n)?;
        checks::disjoint(out.region(n), ok_out.region("success_out"))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (b, m, t, th0) = unsafe {
            (
                dmat(blist, blist_rows, blist_cols, "Blist")?,
                mat4(m, "M")?,
                mat4(t, "T")?,
                dvec(thetalist0, thetalist0_len, "thetalist0")?,
            )
        };
        let (th, ok) = mr::ikin_body(&b, &m, &t, &th0, eomg, ev)?;
        out.fits(th.len())?;
        // SAFETY: the result fits in `out` (checked); `ok_out` is non-null and writable.
        unsafe {
            out.write(th.as_slice());
            ok_out.write(ok);
        }
        Ok(())
    })
}

/// IKinSpace: Newton–Raphson inverse kinematics in the space frame (§6.2.2 with the space
/// Jacobian): at most 20 iterations of `θ ← θ + J_s⁺(θ) V_s` from `thetalist0` until
/// `‖ω_s‖ ≤ eomg` and `‖v_s‖ ≤ ev`.
///
/// - `slist`, `slist_rows`, `slist_cols`: Slist (column-major), must be 6×n.
/// - `m`: 16 doubles, the home configuration M. `t`: 16 doubles, the target T_sd.
/// - `thetalist0`, `thetalist0_len`: the n-entry initial guess (not modified).
/// - `eomg`, `ev`: the orientation and position tolerances, both `>= 0`.
/// - `thetalist_out`, `thetalist_cap`: receives the n joint values (`thetalist_cap >= n`).
/// - `success_out`: receives whether the tolerances were met.
///
/// Returns `MR_STATUS_OK` (whether or not it converged); `MR_STATUS_NULL_POINTER`;
/// `MR_STATUS_DIMENSION_MISMATCH` if Slist is not 6×n or `thetalist0_len != n`;
/// `MR_STATUS_INVALID_ARGUMENT` if `eomg` or `ev` is negative or NaN;
/// `MR_STATUS_BUFFER_TOO_SMALL`;
/// `MR_STATUS_INVALID_ARGUMENT` if the two outputs overlap (nothing is written).
///
/// # Safety
///
/// Every pointer must point to the number of doubles given above (NULL allowed only for a
/// count of 0); the outputs must be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_ikin_space(
    slist: *const f64,
    slist_rows: usize,
    slist_cols: usize,
    m: *const f64,
    t: *const f64,
    thetalist0: *const f64,
    thetalist0_len: usize,
    eomg: f64,
    ev: f64,
    thetalist_out: *mut f64,
    thetalist_cap: usize,
    success_out: *mut bool,
) -> mr_status {
    call("IKinSpace", || {
        const F: &str = "IKinSpace";
        let out = Out::sized(thetalist_out, thetalist_cap, "thetalist_out")?;
        let ok_out = Scalar::new(success_out, "success_out")?;
        let n = checks::screw_list(F, "Slist", slist_rows, slist_cols)?;
        checks::len(F, "thetalist0", thetalist0_len, n, "Slist", "columns")?;
        out.fits(n)?;
        checks::disjoint(out.region(n), ok_out.region("success_out"))?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (s, m, t, th0) = unsafe {
            (
                dmat(slist, slist_rows, slist_cols, "Slist")?,
                mat4(m, "M")?,
                mat4(t, "T")?,
                dvec(thetalist0, thetalist0_len, "thetalist0")?,
            )
        };
        let (th, ok) = mr::ikin_space(&s, &m, &t, &th0, eomg, ev)?;
        out.fits(th.len())?;
        // SAFETY: the result fits in `out` (checked); `ok_out` is non-null and writable.
        unsafe {
            out.write(th.as_slice());
            ok_out.write(ok);
        }
        Ok(())
    })
}
