//! Chapter 3 of *Modern Robotics*: rigid-body motions (plus `ad` of Chapter 8). Every input
//! and output has a fixed size; the only failure is `MR_STATUS_NULL_POINTER` (and
//! `MR_STATUS_PANIC`, which no input is known to reach).
//!
//! Layouts: a 3×3 matrix is 9 doubles, a 4×4 matrix 16 doubles, a 6×6 matrix 36 doubles,
//! all column-major; vectors are contiguous. Outputs may alias inputs.

use modern_robotics as mr;

use crate::boundary::{call, mr_status};
use crate::buffers::{dvec, mat3, mat4, vec3, vec6, Out, Scalar};
use crate::checks;

/// NearZero: writes `|z| < 1e-6` (the reference's threshold) to `*out`. NaN is not near
/// zero.
///
/// - `z`: the number to test.
/// - `out`: receives the answer.
///
/// Returns `MR_STATUS_OK`, or `MR_STATUS_NULL_POINTER` if `out` is NULL.
///
/// # Safety
///
/// `out` must be NULL or point to a writable `bool`.
#[no_mangle]
pub unsafe extern "C" fn mr_near_zero(z: f64, out: *mut bool) -> mr_status {
    call("NearZero", || {
        let out = Scalar::new(out, "out")?;
        // SAFETY: `out` is non-null and writable (caller's contract).
        unsafe { out.write(mr::near_zero(z)) };
        Ok(())
    })
}

/// Normalize: the unit vector `V / ‖V‖`; a vector whose norm is exactly 0 is copied
/// unchanged (the reference returns NaN there).
///
/// - `v`, `v_len`: the vector V, `v_len` doubles (`v` may be NULL if `v_len` is 0).
/// - `out`, `out_cap`: receives `v_len` doubles.
///
/// Returns `MR_STATUS_OK`, `MR_STATUS_NULL_POINTER`, or `MR_STATUS_BUFFER_TOO_SMALL` if
/// `out_cap < v_len`.
///
/// # Safety
///
/// `v` must point to `v_len` readable doubles and `out` to `out_cap` writable doubles
/// (either may be NULL when its count is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_normalize(
    v: *const f64,
    v_len: usize,
    out: *mut f64,
    out_cap: usize,
) -> mr_status {
    call("Normalize", || {
        let out = Out::sized(out, out_cap, "out")?;
        out.fits(v_len)?;
        // SAFETY: `v` points to `v_len` doubles (caller's contract).
        let v = unsafe { dvec(v, v_len, "V") }?;
        let r = mr::normalize(&v);
        out.fits(r.len())?;
        // SAFETY: the result fits in `out` (checked).
        unsafe { out.write(r.as_slice()) };
        Ok(())
    })
}

/// RotInv: the inverse `Rᵀ` of a rotation matrix (Eq. 3.17).
///
/// - `r`: 9 doubles, R (3×3, column-major).
/// - `out`: 9 doubles, receives Rᵀ.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `r` must point to 9 readable doubles and `out` to 9 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_rot_inv(r: *const f64, out: *mut f64) -> mr_status {
    call("RotInv", || {
        let out = Out::fixed(out, 9, "out")?;
        // SAFETY: `r` points to 9 doubles (caller's contract).
        let r = unsafe { mat3(r, "R") }?;
        // SAFETY: `out` holds 9 writable doubles.
        unsafe { out.write(mr::rot_inv(&r).as_slice()) };
        Ok(())
    })
}

/// VecToso3: the 3×3 skew-symmetric matrix `[ω]` of a 3-vector (Eq. 3.30).
///
/// - `omg`: 3 doubles, ω.
/// - `out`: 9 doubles, receives `[ω]` (column-major).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `omg` must point to 3 readable doubles and `out` to 9 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_vec_to_so3(omg: *const f64, out: *mut f64) -> mr_status {
    call("VecToso3", || {
        let out = Out::fixed(out, 9, "out")?;
        // SAFETY: `omg` points to 3 doubles (caller's contract).
        let omg = unsafe { vec3(omg, "omg") }?;
        // SAFETY: `out` holds 9 writable doubles.
        unsafe { out.write(mr::vec_to_so3(&omg).as_slice()) };
        Ok(())
    })
}

/// so3ToVec: the 3-vector ω of a 3×3 skew-symmetric matrix `[ω]` (inverse of Eq. 3.30;
/// only the entries (3,2), (1,3), (2,1) are read).
///
/// - `so3mat`: 9 doubles, `[ω]` (column-major).
/// - `out`: 3 doubles, receives ω.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `so3mat` must point to 9 readable doubles and `out` to 3 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_so3_to_vec(so3mat: *const f64, out: *mut f64) -> mr_status {
    call("so3ToVec", || {
        let out = Out::fixed(out, 3, "out")?;
        // SAFETY: `so3mat` points to 9 doubles (caller's contract).
        let m = unsafe { mat3(so3mat, "so3mat") }?;
        // SAFETY: `out` holds 3 writable doubles.
        unsafe { out.write(mr::so3_to_vec(&m).as_slice()) };
        Ok(())
    })
}

/// AxisAng3: splits exponential coordinates `ω̂θ` into the unit axis ω̂ and the angle
/// `θ = ‖ω̂θ‖` (§3.2.3). The zero vector gives the zero axis and θ = 0.
///
/// - `expc3`: 3 doubles, ω̂θ.
/// - `omghat_out`: 3 doubles, receives ω̂.
/// - `theta_out`: receives θ.
///
/// Returns `MR_STATUS_OK`, `MR_STATUS_NULL_POINTER`, or `MR_STATUS_INVALID_ARGUMENT` if the
/// two outputs overlap (nothing is written). The input may alias either output.
///
/// # Safety
///
/// `expc3` must point to 3 readable doubles, `omghat_out` to 3 writable doubles and
/// `theta_out` to a writable double.
#[no_mangle]
pub unsafe extern "C" fn mr_axis_ang3(
    expc3: *const f64,
    omghat_out: *mut f64,
    theta_out: *mut f64,
) -> mr_status {
    call("AxisAng3", || {
        let omghat_out = Out::fixed(omghat_out, 3, "omghat_out")?;
        let theta_out = Scalar::new(theta_out, "theta_out")?;
        checks::disjoint(omghat_out.region(3), theta_out.region("theta_out"))?;
        // SAFETY: `expc3` points to 3 doubles (caller's contract).
        let e = unsafe { vec3(expc3, "expc3") }?;
        let (w, theta) = mr::axis_ang3(&e);
        // SAFETY: both outputs are non-null and writable for their sizes.
        unsafe {
            omghat_out.write(w.as_slice());
            theta_out.write(theta);
        }
        Ok(())
    })
}

/// MatrixExp3: the rotation matrix `e^{[ω̂]θ}` of an so(3) matrix, by Rodrigues' formula
/// (Eq. 3.51), exact also for tiny angles.
///
/// - `so3mat`: 9 doubles, `[ω̂]θ` (column-major).
/// - `out`: 9 doubles, receives R ∈ SO(3).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `so3mat` must point to 9 readable doubles and `out` to 9 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_matrix_exp3(so3mat: *const f64, out: *mut f64) -> mr_status {
    call("MatrixExp3", || {
        let out = Out::fixed(out, 9, "out")?;
        // SAFETY: `so3mat` points to 9 doubles (caller's contract).
        let m = unsafe { mat3(so3mat, "so3mat") }?;
        // SAFETY: `out` holds 9 writable doubles.
        unsafe { out.write(mr::matrix_exp3(&m).as_slice()) };
        Ok(())
    })
}

/// MatrixLog3: the matrix logarithm `[ω̂]θ ∈ so(3)` of a rotation matrix (§3.2.3.3, made
/// robust at and near θ = π; docs/SPEC.md §3.4).
///
/// - `r`: 9 doubles, R (column-major).
/// - `out`: 9 doubles, receives `[ω̂]θ`.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `r` must point to 9 readable doubles and `out` to 9 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_matrix_log3(r: *const f64, out: *mut f64) -> mr_status {
    call("MatrixLog3", || {
        let out = Out::fixed(out, 9, "out")?;
        // SAFETY: `r` points to 9 doubles (caller's contract).
        let r = unsafe { mat3(r, "R") }?;
        // SAFETY: `out` holds 9 writable doubles.
        unsafe { out.write(mr::matrix_log3(&r).as_slice()) };
        Ok(())
    })
}

/// RpToTrans: the homogeneous transform `T = [R p; 0 1]` (Eq. 3.62).
///
/// - `r`: 9 doubles, R (column-major).
/// - `p`: 3 doubles, p.
/// - `out`: 16 doubles, receives T (4×4, column-major).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `r` must point to 9 and `p` to 3 readable doubles, `out` to 16 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_rp_to_trans(r: *const f64, p: *const f64, out: *mut f64) -> mr_status {
    call("RpToTrans", || {
        let out = Out::fixed(out, 16, "out")?;
        // SAFETY: `r` points to 9 doubles and `p` to 3 (caller's contract).
        let (r, p) = unsafe { (mat3(r, "R")?, vec3(p, "p")?) };
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(mr::rp_to_trans(&r, &p).as_slice()) };
        Ok(())
    })
}

/// TransToRp: splits a transform `T = [R p; 0 1]` into R and p (Eq. 3.62).
///
/// - `t`: 16 doubles, T (4×4, column-major).
/// - `r_out`: 9 doubles, receives R (column-major).
/// - `p_out`: 3 doubles, receives p.
///
/// Returns `MR_STATUS_OK`, `MR_STATUS_NULL_POINTER`, or `MR_STATUS_INVALID_ARGUMENT` if the
/// two outputs overlap (nothing is written). The input may alias either output.
///
/// # Safety
///
/// `t` must point to 16 readable doubles, `r_out` to 9 and `p_out` to 3 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_trans_to_rp(
    t: *const f64,
    r_out: *mut f64,
    p_out: *mut f64,
) -> mr_status {
    call("TransToRp", || {
        let r_out = Out::fixed(r_out, 9, "r_out")?;
        let p_out = Out::fixed(p_out, 3, "p_out")?;
        checks::disjoint(r_out.region(9), p_out.region(3))?;
        // SAFETY: `t` points to 16 doubles (caller's contract).
        let t = unsafe { mat4(t, "T") }?;
        let (r, p) = mr::trans_to_rp(&t);
        // SAFETY: both outputs are non-null and writable for their sizes.
        unsafe {
            r_out.write(r.as_slice());
            p_out.write(p.as_slice());
        }
        Ok(())
    })
}

/// TransInv: the inverse `[Rᵀ −Rᵀp; 0 1]` of a homogeneous transform (Prop. 3.15).
///
/// - `t`: 16 doubles, T (column-major).
/// - `out`: 16 doubles, receives T⁻¹.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `t` must point to 16 readable doubles and `out` to 16 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_trans_inv(t: *const f64, out: *mut f64) -> mr_status {
    call("TransInv", || {
        let out = Out::fixed(out, 16, "out")?;
        // SAFETY: `t` points to 16 doubles (caller's contract).
        let t = unsafe { mat4(t, "T") }?;
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(mr::trans_inv(&t).as_slice()) };
        Ok(())
    })
}

/// VecTose3: the 4×4 se(3) matrix `[V] = [[ω] v; 0 0]` of a twist `V = [ω; v]` (Eq. 3.71).
///
/// - `v`: 6 doubles, V = `[ω; v]`.
/// - `out`: 16 doubles, receives `[V]` (column-major).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `v` must point to 6 readable doubles and `out` to 16 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_vec_to_se3(v: *const f64, out: *mut f64) -> mr_status {
    call("VecTose3", || {
        let out = Out::fixed(out, 16, "out")?;
        // SAFETY: `v` points to 6 doubles (caller's contract).
        let v = unsafe { vec6(v, "V") }?;
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(mr::vec_to_se3(&v).as_slice()) };
        Ok(())
    })
}

/// se3ToVec: the twist `V = [ω; v]` of a 4×4 se(3) matrix (inverse of Eq. 3.71).
///
/// - `se3mat`: 16 doubles, `[V]` (column-major).
/// - `out`: 6 doubles, receives V.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `se3mat` must point to 16 readable doubles and `out` to 6 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_se3_to_vec(se3mat: *const f64, out: *mut f64) -> mr_status {
    call("se3ToVec", || {
        let out = Out::fixed(out, 6, "out")?;
        // SAFETY: `se3mat` points to 16 doubles (caller's contract).
        let m = unsafe { mat4(se3mat, "se3mat") }?;
        // SAFETY: `out` holds 6 writable doubles.
        unsafe { out.write(mr::se3_to_vec(&m).as_slice()) };
        Ok(())
    })
}

/// Adjoint: the 6×6 adjoint representation `[Ad_T] = [R 0; [p]R R]` of a transform
/// (Definition 3.20).
///
/// - `t`: 16 doubles, T (column-major).
/// - `out`: 36 doubles, receives `[Ad_T]` (6×6, column-major).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `t` must point to 16 readable doubles and `out` to 36 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_adjoint(t: *const f64, out: *mut f64) -> mr_status {
    call("Adjoint", || {
        let out = Out::fixed(out, 36, "out")?;
        // SAFETY: `t` points to 16 doubles (caller's contract).
        let t = unsafe { mat4(t, "T") }?;
        // SAFETY: `out` holds 36 writable doubles.
        unsafe { out.write(mr::adjoint(&t).as_slice()) };
        Ok(())
    })
}

/// ScrewToAxis: the normalized screw axis `S = [ŝ; −ŝ × q + hŝ]` of a screw through point
/// q with unit direction ŝ and pitch h (§3.3.2.2).
///
/// - `q`: 3 doubles, a point on the axis.
/// - `s`: 3 doubles, the unit direction ŝ.
/// - `h`: the pitch.
/// - `out`: 6 doubles, receives S.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `q` and `s` must point to 3 readable doubles each and `out` to 6 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_screw_to_axis(
    q: *const f64,
    s: *const f64,
    h: f64,
    out: *mut f64,
) -> mr_status {
    call("ScrewToAxis", || {
        let out = Out::fixed(out, 6, "out")?;
        // SAFETY: `q` and `s` point to 3 doubles each (caller's contract).
        let (q, s) = unsafe { (vec3(q, "q")?, vec3(s, "s")?) };
        // SAFETY: `out` holds 6 writable doubles.
        unsafe { out.write(mr::screw_to_axis(&q, &s, h).as_slice()) };
        Ok(())
    })
}

/// AxisAng6: splits six-dimensional exponential coordinates `Sθ` into the screw axis S and
/// the distance θ (θ = ‖ω‖ if ω is not near zero, else ‖v‖; the zero vector gives S = 0,
/// θ = 0).
///
/// - `expc6`: 6 doubles, Sθ.
/// - `s_out`: 6 doubles, receives S.
/// - `theta_out`: receives θ.
///
/// Returns `MR_STATUS_OK`, `MR_STATUS_NULL_POINTER`, or `MR_STATUS_INVALID_ARGUMENT` if the
/// two outputs overlap (nothing is written). The input may alias either output.
///
/// # Safety
///
/// `expc6` must point to 6 readable doubles, `s_out` to 6 writable doubles and `theta_out`
/// to a writable double.
#[no_mangle]
pub unsafe extern "C" fn mr_axis_ang6(
    expc6: *const f64,
    s_out: *mut f64,
    theta_out: *mut f64,
) -> mr_status {
    call("AxisAng6", || {
        let s_out = Out::fixed(s_out, 6, "s_out")?;
        let theta_out = Scalar::new(theta_out, "theta_out")?;
        checks::disjoint(s_out.region(6), theta_out.region("theta_out"))?;
        // SAFETY: `expc6` points to 6 doubles (caller's contract).
        let e = unsafe { vec6(expc6, "expc6") }?;
        let (s, theta) = mr::axis_ang6(&e);
        // SAFETY: both outputs are non-null and writable for their sizes.
        unsafe {
            s_out.write(s.as_slice());
            theta_out.write(theta);
        }
        Ok(())
    })
}

/// MatrixExp6: the transform `e^{[S]θ} ∈ SE(3)` of an se(3) matrix (Eq. 3.88), exact also
/// for tiny rotations.
///
/// - `se3mat`: 16 doubles, `[S]θ` (column-major).
/// - `out`: 16 doubles, receives T.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `se3mat` must point to 16 readable doubles and `out` to 16 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_matrix_exp6(se3mat: *const f64, out: *mut f64) -> mr_status {
    call("MatrixExp6", || {
        let out = Out::fixed(out, 16, "out")?;
        // SAFETY: `se3mat` points to 16 doubles (caller's contract).
        let m = unsafe { mat4(se3mat, "se3mat") }?;
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(mr::matrix_exp6(&m).as_slice()) };
        Ok(())
    })
}

/// MatrixLog6: the matrix logarithm `[S]θ ∈ se(3)` of a transform (§3.3.3.2, Eq. 3.92;
/// finite for every finite rigid transform, including θ = π).
///
/// - `t`: 16 doubles, T (column-major).
/// - `out`: 16 doubles, receives `[S]θ`.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `t` must point to 16 readable doubles and `out` to 16 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_matrix_log6(t: *const f64, out: *mut f64) -> mr_status {
    call("MatrixLog6", || {
        let out = Out::fixed(out, 16, "out")?;
        // SAFETY: `t` points to 16 doubles (caller's contract).
        let t = unsafe { mat4(t, "T") }?;
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(mr::matrix_log6(&t).as_slice()) };
        Ok(())
    })
}

/// ProjectToSO3: the rotation matrix nearest (in the Frobenius norm) to a 3×3 matrix, by
/// the SVD (`U Vᵀ`, or `U diag(1, 1, −1) Vᵀ` when `det(U Vᵀ) < 0`; docs/SPEC.md §3.6).
///
/// - `mat`: 9 doubles (column-major).
/// - `out`: 9 doubles, receives R ∈ SO(3).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `mat` must point to 9 readable doubles and `out` to 9 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_project_to_so3(mat: *const f64, out: *mut f64) -> mr_status {
    call("ProjectToSO3", || {
        let out = Out::fixed(out, 9, "out")?;
        // SAFETY: `mat` points to 9 doubles (caller's contract).
        let m = unsafe { mat3(mat, "mat") }?;
        // SAFETY: `out` holds 9 writable doubles.
        unsafe { out.write(mr::project_to_so3(&m).as_slice()) };
        Ok(())
    })
}

/// ProjectToSE3: the transform `[ProjectToSO3(R) p; 0 1]` nearest to a 4×4 matrix whose
/// top-left 3×3 block is R and top-right column p.
///
/// - `mat`: 16 doubles (column-major).
/// - `out`: 16 doubles, receives T ∈ SE(3).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `mat` must point to 16 readable doubles and `out` to 16 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_project_to_se3(mat: *const f64, out: *mut f64) -> mr_status {
    call("ProjectToSE3", || {
        let out = Out::fixed(out, 16, "out")?;
        // SAFETY: `mat` points to 16 doubles (caller's contract).
        let m = unsafe { mat4(mat, "mat") }?;
        // SAFETY: `out` holds 16 writable doubles.
        unsafe { out.write(mr::project_to_se3(&m).as_slice()) };
        Ok(())
    })
}

/// DistanceToSO3: `‖matᵀ mat − I‖_F` if `det(mat) > 0`, else 1e9 (the reference's measure
/// of distance from SO(3)).
///
/// - `mat`: 9 doubles (column-major).
/// - `out`: receives the distance.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `mat` must point to 9 readable doubles and `out` to a writable double.
#[no_mangle]
pub unsafe extern "C" fn mr_distance_to_so3(mat: *const f64, out: *mut f64) -> mr_status {
    call("DistanceToSO3", || {
        let out = Scalar::new(out, "out")?;
        // SAFETY: `mat` points to 9 doubles (caller's contract).
        let m = unsafe { mat3(mat, "mat") }?;
        // SAFETY: `out` is non-null and writable.
        unsafe { out.write(mr::distance_to_so3(&m)) };
        Ok(())
    })
}

/// DistanceToSE3: the reference's distance of a 4×4 matrix from SE(3): the Frobenius norm
/// of `[RᵀR 0; mat's bottom row] − I` if `det(R) > 0`, else 1e9.
///
/// - `mat`: 16 doubles (column-major).
/// - `out`: receives the distance.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `mat` must point to 16 readable doubles and `out` to a writable double.
#[no_mangle]
pub unsafe extern "C" fn mr_distance_to_se3(mat: *const f64, out: *mut f64) -> mr_status {
    call("DistanceToSE3", || {
        let out = Scalar::new(out, "out")?;
        // SAFETY: `mat` points to 16 doubles (caller's contract).
        let m = unsafe { mat4(mat, "mat") }?;
        // SAFETY: `out` is non-null and writable.
        unsafe { out.write(mr::distance_to_se3(&m)) };
        Ok(())
    })
}

/// TestIfSO3: writes `DistanceToSO3(mat) < 1e-3` to `*out`.
///
/// - `mat`: 9 doubles (column-major).
/// - `out`: receives the answer.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `mat` must point to 9 readable doubles and `out` to a writable `bool`.
#[no_mangle]
pub unsafe extern "C" fn mr_test_if_so3(mat: *const f64, out: *mut bool) -> mr_status {
    call("TestIfSO3", || {
        let out = Scalar::new(out, "out")?;
        // SAFETY: `mat` points to 9 doubles (caller's contract).
        let m = unsafe { mat3(mat, "mat") }?;
        // SAFETY: `out` is non-null and writable.
        unsafe { out.write(mr::test_if_so3(&m)) };
        Ok(())
    })
}

/// TestIfSE3: writes `DistanceToSE3(mat) < 1e-3` to `*out`.
///
/// - `mat`: 16 doubles (column-major).
/// - `out`: receives the answer.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `mat` must point to 16 readable doubles and `out` to a writable `bool`.
#[no_mangle]
pub unsafe extern "C" fn mr_test_if_se3(mat: *const f64, out: *mut bool) -> mr_status {
    call("TestIfSE3", || {
        let out = Scalar::new(out, "out")?;
        // SAFETY: `mat` points to 16 doubles (caller's contract).
        let m = unsafe { mat4(mat, "mat") }?;
        // SAFETY: `out` is non-null and writable.
        unsafe { out.write(mr::test_if_se3(&m)) };
        Ok(())
    })
}

/// ad: the 6×6 matrix `[ad_V] = [[ω] 0; [v] [ω]]` of a twist `V = [ω; v]` (Eq. 8.38), the
/// Lie bracket `[ad_V₁] V₂`.
///
/// - `v`: 6 doubles, V.
/// - `out`: 36 doubles, receives `[ad_V]` (column-major).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `v` must point to 6 readable doubles and `out` to 36 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_ad(v: *const f64, out: *mut f64) -> mr_status {
    call("ad", || {
        let out = Out::fixed(out, 36, "out")?;
        // SAFETY: `v` points to 6 doubles (caller's contract).
        let v = unsafe { vec6(v, "V") }?;
        // SAFETY: `out` holds 36 writable doubles.
        unsafe { out.write(mr::ad(&v).as_slice()) };
        Ok(())
    })
}
