//! The 47 functions of the reference `modern_robotics` 1.1.1 with its names, argument
//! names and order, and return shapes. Each converts its arguments (see `convert`), calls
//! the crate's function of the same name and converts the result; the numbers are the
//! crate's (docs/SPEC.md §3: the reference where it is right, exact where it is wrong).

#![allow(non_snake_case)]

use modern_robotics as mr;
use numpy::{
    PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::prelude::*;

use crate::convert::{
    check_chain, count, dmat, dvec, glist, mat3, mat4, mlist, out_mat, out_vec, rows_mat, scalar,
    vec3, vec6,
};
use crate::errors::{invalid_argument, to_py};

type Any<'py> = Bound<'py, PyAny>;
type Mat<'py> = Bound<'py, PyArray2<f64>>;
type Vec1<'py> = Bound<'py, PyArray1<f64>>;

fn method_u32(obj: &Any<'_>, function: &str) -> PyResult<u32> {
    let m = count(obj, function, "method")?;
    u32::try_from(m)
        .map_err(|_| invalid_argument(format!("{function}: method = {m} must be 3 or 5")))
}

fn usize_of(obj: &Any<'_>, function: &str, name: &str) -> PyResult<usize> {
    let v = count(obj, function, name)?;
    usize::try_from(v)
        .map_err(|_| invalid_argument(format!("{function}: {name} = {v} is too large")))
}

// ---------------------------------------------------------------- basic helpers, Ch3

/// NearZero(z) -> bool
///
/// True if |z| < 1e-6 (the library's zero threshold).
#[pyfunction]
#[pyo3(signature = (z))]
pub fn NearZero(z: &Any<'_>) -> PyResult<bool> {
    Ok(mr::near_zero(scalar(z, "NearZero", "z")?))
}

/// Normalize(V) -> ndarray (same shape as V)
///
/// V / ‖V‖ for a vector V (1-D, or a column or row), the Euclidean norm computed by the
/// crate. The zero vector is returned unchanged (the reference returns NaN).
#[pyfunction]
#[pyo3(signature = (V))]
pub fn Normalize<'py>(py: Python<'py>, V: &Any<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let d = dvec(V, "Normalize", "V")?;
    // The shape of V (1-D, or a 2-D row or column: what dvec accepts), read off an array,
    // or off the array numpy.asarray makes of it.
    let dims = |s: &[usize]| (s.len(), s.first().copied(), s.get(1).copied());
    let (nd, r, c) = match V.downcast::<PyUntypedArray>() {
        Ok(a) => dims(a.shape()),
        Err(_) => dims(crate::convert::float_array(V, "Normalize", "V")?.shape()),
    };
    let n = mr::normalize(&d);
    let out = match (nd, r, c) {
        (2, Some(r), Some(c)) => {
            // SAFETY: a new C-ordered r×c array of d.len() entries, every one written below.
            let a = unsafe { PyArray2::<f64>::new(py, [r, c], false) };
            a.to_dyn().clone()
        }
        _ => out_vec(py, &n).to_dyn().clone(),
    };
    if nd == 2 {
        let p = out.data();
        for (k, x) in n.iter().enumerate() {
            // SAFETY: k < d.len(), the new array's size.
            unsafe { p.add(k).write(*x) };
        }
    }
    Ok(out)
}

/// RotInv(R) -> ndarray 3x3
///
/// The inverse Rᵀ of a rotation matrix R ∈ SO(3) (Prop. 3.1).
#[pyfunction]
#[pyo3(signature = (R))]
pub fn RotInv<'py>(py: Python<'py>, R: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::rot_inv(&mat3(R, "RotInv", "R")?)))
}

/// VecToso3(omg) -> ndarray 3x3
///
/// The skew-symmetric matrix [ω] ∈ so(3) of a 3-vector ω (Eq. 3.30).
#[pyfunction]
#[pyo3(signature = (omg))]
pub fn VecToso3<'py>(py: Python<'py>, omg: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::vec_to_so3(&vec3(omg, "VecToso3", "omg")?)))
}

/// so3ToVec(so3mat) -> ndarray (3,)
///
/// The 3-vector ω of a skew-symmetric matrix [ω] ∈ so(3).
#[pyfunction]
#[pyo3(signature = (so3mat))]
pub fn so3ToVec<'py>(py: Python<'py>, so3mat: &Any<'py>) -> PyResult<Vec1<'py>> {
    Ok(out_vec(
        py,
        &mr::so3_to_vec(&mat3(so3mat, "so3ToVec", "so3mat")?),
    ))
}

/// AxisAng3(expc3) -> (omghat ndarray (3,), theta float)
///
/// The exponential coordinates ω̂θ split into the unit axis ω̂ and the angle θ (§3.2.3).
/// AxisAng3(0) is (0, 0).
#[pyfunction]
#[pyo3(signature = (expc3))]
pub fn AxisAng3<'py>(py: Python<'py>, expc3: &Any<'py>) -> PyResult<(Vec1<'py>, f64)> {
    let (w, th) = mr::axis_ang3(&vec3(expc3, "AxisAng3", "expc3")?);
    Ok((out_vec(py, &w), th))
}

/// MatrixExp3(so3mat) -> ndarray 3x3
///
/// The matrix exponential e^{[ω̂]θ} ∈ SO(3) of [ω̂]θ ∈ so(3), Rodrigues' formula (Eq. 3.51).
#[pyfunction]
#[pyo3(signature = (so3mat))]
pub fn MatrixExp3<'py>(py: Python<'py>, so3mat: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(
        py,
        &mr::matrix_exp3(&mat3(so3mat, "MatrixExp3", "so3mat")?),
    ))
}

/// MatrixLog3(R) -> ndarray 3x3
///
/// The matrix logarithm [ω̂]θ ∈ so(3) of R ∈ SO(3) (§3.2.3.3), exact near and at θ = π.
#[pyfunction]
#[pyo3(signature = (R))]
pub fn MatrixLog3<'py>(py: Python<'py>, R: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::matrix_log3(&mat3(R, "MatrixLog3", "R")?)))
}

/// RpToTrans(R, p) -> ndarray 4x4
///
/// The homogeneous transformation T = [[R, p], [0, 1]] ∈ SE(3) (Eq. 3.62).
#[pyfunction]
#[pyo3(signature = (R, p))]
pub fn RpToTrans<'py>(py: Python<'py>, R: &Any<'py>, p: &Any<'py>) -> PyResult<Mat<'py>> {
    let r = mat3(R, "RpToTrans", "R")?;
    let p = vec3(p, "RpToTrans", "p")?;
    Ok(out_mat(py, &mr::rp_to_trans(&r, &p)))
}

/// TransToRp(T) -> (R ndarray 3x3, p ndarray (3,))
///
/// The rotation R and position p of T ∈ SE(3).
#[pyfunction]
#[pyo3(signature = (T))]
pub fn TransToRp<'py>(py: Python<'py>, T: &Any<'py>) -> PyResult<(Mat<'py>, Vec1<'py>)> {
    let (r, p) = mr::trans_to_rp(&mat4(T, "TransToRp", "T")?);
    Ok((out_mat(py, &r), out_vec(py, &p)))
}

/// TransInv(T) -> ndarray 4x4
///
/// The inverse T⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]] of T ∈ SE(3) (Prop. 3.15).
#[pyfunction]
#[pyo3(signature = (T))]
pub fn TransInv<'py>(py: Python<'py>, T: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::trans_inv(&mat4(T, "TransInv", "T")?)))
}

/// VecTose3(V) -> ndarray 4x4
///
/// The se(3) matrix [V] = [[[ω], v], [0, 0]] of a twist V = (ω, v) (Eq. 3.70).
#[pyfunction]
#[pyo3(signature = (V))]
pub fn VecTose3<'py>(py: Python<'py>, V: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::vec_to_se3(&vec6(V, "VecTose3", "V")?)))
}

/// se3ToVec(se3mat) -> ndarray (6,)
///
/// The twist V = (ω, v) of an se(3) matrix [V].
#[pyfunction]
#[pyo3(signature = (se3mat))]
pub fn se3ToVec<'py>(py: Python<'py>, se3mat: &Any<'py>) -> PyResult<Vec1<'py>> {
    Ok(out_vec(
        py,
        &mr::se3_to_vec(&mat4(se3mat, "se3ToVec", "se3mat")?),
    ))
}

/// Adjoint(T) -> ndarray 6x6
///
/// The adjoint representation [Ad_T] = [[R, 0], [[p]R, R]] of T ∈ SE(3) (Def. 3.20).
#[pyfunction]
#[pyo3(signature = (T))]
pub fn Adjoint<'py>(py: Python<'py>, T: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::adjoint(&mat4(T, "Adjoint", "T")?)))
}

/// ScrewToAxis(q, s, h) -> ndarray (6,)
///
/// The normalized screw axis S = (ŝ, −ŝ × q + hŝ) of a screw through q with unit direction
/// ŝ and pitch h (§3.3.2.2).
#[pyfunction]
#[pyo3(signature = (q, s, h))]
pub fn ScrewToAxis<'py>(
    py: Python<'py>,
    q: &Any<'py>,
    s: &Any<'py>,
    h: &Any<'py>,
) -> PyResult<Vec1<'py>> {
    let q = vec3(q, "ScrewToAxis", "q")?;
    let s = vec3(s, "ScrewToAxis", "s")?;
    let h = scalar(h, "ScrewToAxis", "h")?;
    Ok(out_vec(py, &mr::screw_to_axis(&q, &s, h)))
}

/// AxisAng6(expc6) -> (S ndarray (6,), theta float)
///
/// The exponential coordinates Sθ split into the normalized screw axis S and the distance
/// θ (θ = ‖ω‖, or ‖v‖ when ω is zero). AxisAng6(0) is (0, 0).
#[pyfunction]
#[pyo3(signature = (expc6))]
pub fn AxisAng6<'py>(py: Python<'py>, expc6: &Any<'py>) -> PyResult<(Vec1<'py>, f64)> {
    let (s, th) = mr::axis_ang6(&vec6(expc6, "AxisAng6", "expc6")?);
    Ok((out_vec(py, &s), th))
}

/// MatrixExp6(se3mat) -> ndarray 4x4
///
/// The matrix exponential e^{[S]θ} ∈ SE(3) of [S]θ ∈ se(3) (Eq. 3.88).
#[pyfunction]
#[pyo3(signature = (se3mat))]
pub fn MatrixExp6<'py>(py: Python<'py>, se3mat: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(
        py,
        &mr::matrix_exp6(&mat4(se3mat, "MatrixExp6", "se3mat")?),
    ))
}

/// MatrixLog6(T) -> ndarray 4x4
///
/// The matrix logarithm [S]θ ∈ se(3) of T ∈ SE(3) (§3.3.3.2, Eq. 3.92), never NaN for a
/// finite rigid transform.
#[pyfunction]
#[pyo3(signature = (T))]
pub fn MatrixLog6<'py>(py: Python<'py>, T: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::matrix_log6(&mat4(T, "MatrixLog6", "T")?)))
}

/// ProjectToSO3(mat) -> ndarray 3x3
///
/// The rotation nearest to mat (Frobenius norm), from its SVD.
#[pyfunction]
#[pyo3(signature = (mat))]
pub fn ProjectToSO3<'py>(py: Python<'py>, mat: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(
        py,
        &mr::project_to_so3(&mat3(mat, "ProjectToSO3", "mat")?),
    ))
}

/// ProjectToSE3(mat) -> ndarray 4x4
///
/// The rigid transform nearest to mat: its top-left 3x3 projected to SO(3), its p kept.
#[pyfunction]
#[pyo3(signature = (mat))]
pub fn ProjectToSE3<'py>(py: Python<'py>, mat: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(
        py,
        &mr::project_to_se3(&mat4(mat, "ProjectToSE3", "mat")?),
    ))
}

/// DistanceToSO3(mat) -> float
///
/// ‖matᵀmat − I‖_F if det(mat) > 0, else 1e9.
#[pyfunction]
#[pyo3(signature = (mat))]
pub fn DistanceToSO3(mat: &Any<'_>) -> PyResult<f64> {
    Ok(mr::distance_to_so3(&mat3(mat, "DistanceToSO3", "mat")?))
}

/// DistanceToSE3(mat) -> float
///
/// ‖[[RᵀR, 0], [mat's bottom row]] − I‖_F if det(R) > 0, else 1e9.
#[pyfunction]
#[pyo3(signature = (mat))]
pub fn DistanceToSE3(mat: &Any<'_>) -> PyResult<f64> {
    Ok(mr::distance_to_se3(&mat4(mat, "DistanceToSE3", "mat")?))
}

/// TestIfSO3(mat) -> bool
///
/// True if DistanceToSO3(mat) < 1e-3.
#[pyfunction]
#[pyo3(signature = (mat))]
pub fn TestIfSO3(mat: &Any<'_>) -> PyResult<bool> {
    Ok(mr::test_if_so3(&mat3(mat, "TestIfSO3", "mat")?))
}

/// TestIfSE3(mat) -> bool
///
/// True if DistanceToSE3(mat) < 1e-3.
#[pyfunction]
#[pyo3(signature = (mat))]
pub fn TestIfSE3(mat: &Any<'_>) -> PyResult<bool> {
    Ok(mr::test_if_se3(&mat4(mat, "TestIfSE3", "mat")?))
}

// ---------------------------------------------------------------- Ch4, Ch5, Ch6

/// FKinBody(M, Blist, thetalist) -> ndarray 4x4
///
/// Forward kinematics in the body frame, T = M e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ} (Eq. 4.16).
/// M: 4x4 home configuration; Blist: 6xn body screw axes (columns); thetalist: n.
#[pyfunction]
#[pyo3(signature = (M, Blist, thetalist))]
pub fn FKinBody<'py>(
    py: Python<'py>,
    M: &Any<'py>,
    Blist: &Any<'py>,
    thetalist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "FKinBody";
    check_chain(F, (Blist, "Blist"), &[(thetalist, "thetalist")], None)?;
    let m = mat4(M, F, "M")?;
    let b = dmat(Blist, F, "Blist")?;
    let th = dvec(thetalist, F, "thetalist")?;
    Ok(out_mat(py, &mr::fkin_body(&m, &b, &th).map_err(to_py)?))
}

/// FKinSpace(M, Slist, thetalist) -> ndarray 4x4
///
/// Forward kinematics in the space frame, T = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M (Eq. 4.14).
/// M: 4x4 home configuration; Slist: 6xn space screw axes (columns); thetalist: n.
#[pyfunction]
#[pyo3(signature = (M, Slist, thetalist))]
pub fn FKinSpace<'py>(
    py: Python<'py>,
    M: &Any<'py>,
    Slist: &Any<'py>,
    thetalist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "FKinSpace";
    check_chain(F, (Slist, "Slist"), &[(thetalist, "thetalist")], None)?;
    let m = mat4(M, F, "M")?;
    let s = dmat(Slist, F, "Slist")?;
    let th = dvec(thetalist, F, "thetalist")?;
    Ok(out_mat(py, &mr::fkin_space(&m, &s, &th).map_err(to_py)?))
}

/// JacobianBody(Blist, thetalist) -> ndarray 6xn
///
/// The body Jacobian J_b(θ) (Eq. 5.18). Blist: 6xn; thetalist: n.
#[pyfunction]
#[pyo3(signature = (Blist, thetalist))]
pub fn JacobianBody<'py>(
    py: Python<'py>,
    Blist: &Any<'py>,
    thetalist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "JacobianBody";
    check_chain(F, (Blist, "Blist"), &[(thetalist, "thetalist")], None)?;
    let b = dmat(Blist, F, "Blist")?;
    let th = dvec(thetalist, F, "thetalist")?;
    Ok(out_mat(py, &mr::jacobian_body(&b, &th).map_err(to_py)?))
}

/// JacobianSpace(Slist, thetalist) -> ndarray 6xn
///
/// The space Jacobian J_s(θ) (Eq. 5.11). Slist: 6xn; thetalist: n.
#[pyfunction]
#[pyo3(signature = (Slist, thetalist))]
pub fn JacobianSpace<'py>(
    py: Python<'py>,
    Slist: &Any<'py>,
    thetalist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "JacobianSpace";
    check_chain(F, (Slist, "Slist"), &[(thetalist, "thetalist")], None)?;
    let s = dmat(Slist, F, "Slist")?;
    let th = dvec(thetalist, F, "thetalist")?;
    Ok(out_mat(py, &mr::jacobian_space(&s, &th).map_err(to_py)?))
}

/// JacobianSpaceDot(Slist, thetalist, dthetalist) -> ndarray 6xn
///
/// The time derivative J̇_s = d/dt J_s(θ(t)) of the space Jacobian (Eq. 5.11) at θ moving
/// at θ̇, for V̇_s = J_s θ̈ + J̇_s θ̇: column i is [ad_V] J_si (Eq. 8.38) with
/// V = J_s1 θ̇_1 + ⋯ + J_s,i−1 θ̇_i−1 (column 1 zero). Beyond the reference.
/// Slist: 6xn; thetalist, dthetalist: n.
#[pyfunction]
#[pyo3(signature = (Slist, thetalist, dthetalist))]
pub fn JacobianSpaceDot<'py>(
    py: Python<'py>,
    Slist: &Any<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "JacobianSpaceDot";
    check_chain(
        F,
        (Slist, "Slist"),
        &[(thetalist, "thetalist"), (dthetalist, "dthetalist")],
        None,
    )?;
    let s = dmat(Slist, F, "Slist")?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    Ok(out_mat(
        py,
        &mr::jacobian_space_dot(&s, &th, &dth).map_err(to_py)?,
    ))
}

/// JacobianBodyDot(Blist, thetalist, dthetalist) -> ndarray 6xn
///
/// The time derivative J̇_b = d/dt J_b(θ(t)) of the body Jacobian (Eq. 5.18) at θ moving
/// at θ̇, for V̇_b = J_b θ̈ + J̇_b θ̇: column i is −[ad_U] J_bi (Eq. 8.38) with
/// U = J_b,i+1 θ̇_i+1 + ⋯ + J_bn θ̇_n (column n zero). Beyond the reference.
/// Blist: 6xn; thetalist, dthetalist: n.
#[pyfunction]
#[pyo3(signature = (Blist, thetalist, dthetalist))]
pub fn JacobianBodyDot<'py>(
    py: Python<'py>,
    Blist: &Any<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "JacobianBodyDot";
    check_chain(
        F,
        (Blist, "Blist"),
        &[(thetalist, "thetalist"), (dthetalist, "dthetalist")],
        None,
    )?;
    let b = dmat(Blist, F, "Blist")?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    Ok(out_mat(
        py,
        &mr::jacobian_body_dot(&b, &th, &dth).map_err(to_py)?,
    ))
}

/// IKinBody(Blist, M, T, thetalist0, eomg, ev) -> (thetalist ndarray (n,), success bool)
///
/// Numerical inverse kinematics in the body frame: Newton–Raphson (Algorithm of §6.2) from
/// thetalist0 until ‖ω_b‖ ≤ eomg and ‖v_b‖ ≤ ev, at most 20 steps. Not converging is not an
/// error: success is False.
#[pyfunction]
#[pyo3(signature = (Blist, M, T, thetalist0, eomg, ev))]
pub fn IKinBody<'py>(
    py: Python<'py>,
    Blist: &Any<'py>,
    M: &Any<'py>,
    T: &Any<'py>,
    thetalist0: &Any<'py>,
    eomg: &Any<'py>,
    ev: &Any<'py>,
) -> PyResult<(Vec1<'py>, bool)> {
    const F: &str = "IKinBody";
    check_chain(F, (Blist, "Blist"), &[(thetalist0, "thetalist0")], None)?;
    let b = dmat(Blist, F, "Blist")?;
    let m = mat4(M, F, "M")?;
    let t = mat4(T, F, "T")?;
    let th0 = dvec(thetalist0, F, "thetalist0")?;
    let eomg = scalar(eomg, F, "eomg")?;
    let ev = scalar(ev, F, "ev")?;
    let (th, ok) = mr::ikin_body(&b, &m, &t, &th0, eomg, ev).map_err(to_py)?;
    Ok((out_vec(py, &th), ok))
}

/// IKinSpace(Slist, M, T, thetalist0, eomg, ev) -> (thetalist ndarray (n,), success bool)
///
/// Numerical inverse kinematics in the space frame (§6.2): as IKinBody with the space
/// twist ‖ω_s‖ ≤ eomg, ‖v_s‖ ≤ ev.
#[pyfunction]
#[pyo3(signature = (Slist, M, T, thetalist0, eomg, ev))]
pub fn IKinSpace<'py>(
    py: Python<'py>,
    Slist: &Any<'py>,
    M: &Any<'py>,
    T: &Any<'py>,
    thetalist0: &Any<'py>,
    eomg: &Any<'py>,
    ev: &Any<'py>,
) -> PyResult<(Vec1<'py>, bool)> {
    const F: &str = "IKinSpace";
    check_chain(F, (Slist, "Slist"), &[(thetalist0, "thetalist0")], None)?;
    let s = dmat(Slist, F, "Slist")?;
    let m = mat4(M, F, "M")?;
    let t = mat4(T, F, "T")?;
    let th0 = dvec(thetalist0, F, "thetalist0")?;
    let eomg = scalar(eomg, F, "eomg")?;
    let ev = scalar(ev, F, "ev")?;
    let (th, ok) = mr::ikin_space(&s, &m, &t, &th0, eomg, ev).map_err(to_py)?;
    Ok((out_vec(py, &th), ok))
}

// ---------------------------------------------------------------- Ch8 dynamics

/// ad(V) -> ndarray 6x6
///
/// The Lie bracket matrix [ad_V] = [[[ω], 0], [[v], [ω]]] of a twist V = (ω, v) (Eq. 8.38).
#[pyfunction]
#[pyo3(signature = (V))]
pub fn ad<'py>(py: Python<'py>, V: &Any<'py>) -> PyResult<Mat<'py>> {
    Ok(out_mat(py, &mr::ad(&vec6(V, "ad", "V")?)))
}

/// InverseDynamics(thetalist, dthetalist, ddthetalist, g, Ftip, Mlist, Glist, Slist)
/// -> ndarray (n,)
///
/// τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip by the recursive Newton–Euler algorithm
/// (Eqs. 8.50–8.56). thetalist, dthetalist, ddthetalist: n; g: 3; Ftip: 6 (wrench at the
/// end-effector, in its frame); Mlist: n+1 4x4 frames M_{i-1,i}; Glist: n 6x6 spatial
/// inertias; Slist: 6xn.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, ddthetalist, g, Ftip, Mlist, Glist, Slist))]
#[allow(clippy::too_many_arguments)]
pub fn InverseDynamics<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    ddthetalist: &Any<'py>,
    g: &Any<'py>,
    Ftip: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<Vec1<'py>> {
    const F: &str = "InverseDynamics";
    check_chain(
        F,
        (Slist, "Slist"),
        &[
            (thetalist, "thetalist"),
            (dthetalist, "dthetalist"),
            (ddthetalist, "ddthetalist"),
        ],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let ddth = dvec(ddthetalist, F, "ddthetalist")?;
    let g = vec3(g, F, "g")?;
    let ftip = vec6(Ftip, F, "Ftip")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    let tau = mr::inverse_dynamics(&th, &dth, &ddth, &g, &ftip, &ml, &gl, &s).map_err(to_py)?;
    Ok(out_vec(py, &tau))
}

/// MassMatrix(thetalist, Mlist, Glist, Slist) -> ndarray nxn
///
/// The joint-space mass matrix M(θ) of Eq. 8.1 (symmetric positive definite).
#[pyfunction]
#[pyo3(signature = (thetalist, Mlist, Glist, Slist))]
pub fn MassMatrix<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "MassMatrix";
    check_chain(
        F,
        (Slist, "Slist"),
        &[(thetalist, "thetalist")],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    Ok(out_mat(
        py,
        &mr::mass_matrix(&th, &ml, &gl, &s).map_err(to_py)?,
    ))
}

/// VelQuadraticForces(thetalist, dthetalist, Mlist, Glist, Slist) -> ndarray (n,)
///
/// The Coriolis and centripetal terms c(θ, θ̇) of Eq. 8.1.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, Mlist, Glist, Slist))]
pub fn VelQuadraticForces<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<Vec1<'py>> {
    const F: &str = "VelQuadraticForces";
    check_chain(
        F,
        (Slist, "Slist"),
        &[(thetalist, "thetalist"), (dthetalist, "dthetalist")],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    Ok(out_vec(
        py,
        &mr::vel_quadratic_forces(&th, &dth, &ml, &gl, &s).map_err(to_py)?,
    ))
}

/// GravityForces(thetalist, g, Mlist, Glist, Slist) -> ndarray (n,)
///
/// The gravity torques g(θ) of Eq. 8.1 for the gravity vector g (3).
#[pyfunction]
#[pyo3(signature = (thetalist, g, Mlist, Glist, Slist))]
pub fn GravityForces<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    g: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<Vec1<'py>> {
    const F: &str = "GravityForces";
    check_chain(
        F,
        (Slist, "Slist"),
        &[(thetalist, "thetalist")],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let g = vec3(g, F, "g")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    Ok(out_vec(
        py,
        &mr::gravity_forces(&th, &g, &ml, &gl, &s).map_err(to_py)?,
    ))
}

/// EndEffectorForces(thetalist, Ftip, Mlist, Glist, Slist) -> ndarray (n,)
///
/// The joint torques Jᵀ(θ)F_tip that create the end-effector wrench Ftip (6).
#[pyfunction]
#[pyo3(signature = (thetalist, Ftip, Mlist, Glist, Slist))]
pub fn EndEffectorForces<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    Ftip: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<Vec1<'py>> {
    const F: &str = "EndEffectorForces";
    check_chain(
        F,
        (Slist, "Slist"),
        &[(thetalist, "thetalist")],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let ftip = vec6(Ftip, F, "Ftip")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    Ok(out_vec(
        py,
        &mr::end_effector_forces(&th, &ftip, &ml, &gl, &s).map_err(to_py)?,
    ))
}

/// ForwardDynamics(thetalist, dthetalist, taulist, g, Ftip, Mlist, Glist, Slist)
/// -> ndarray (n,)
///
/// The joint accelerations θ̈ = M(θ)⁻¹(τ − c(θ, θ̇) − g(θ) − Jᵀ(θ)F_tip) (Eq. 8.1 solved for
/// θ̈), by the articulated-body algorithm. Raises Singular if M(θ) is not positive definite.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, taulist, g, Ftip, Mlist, Glist, Slist))]
#[allow(clippy::too_many_arguments)]
pub fn ForwardDynamics<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    taulist: &Any<'py>,
    g: &Any<'py>,
    Ftip: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<Vec1<'py>> {
    const F: &str = "ForwardDynamics";
    check_chain(
        F,
        (Slist, "Slist"),
        &[
            (thetalist, "thetalist"),
            (dthetalist, "dthetalist"),
            (taulist, "taulist"),
        ],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let tau = dvec(taulist, F, "taulist")?;
    let g = vec3(g, F, "g")?;
    let ftip = vec6(Ftip, F, "Ftip")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    let dd = mr::forward_dynamics(&th, &dth, &tau, &g, &ftip, &ml, &gl, &s).map_err(to_py)?;
    Ok(out_vec(py, &dd))
}

/// EulerStep(thetalist, dthetalist, ddthetalist, dt)
/// -> (thetalistNext ndarray (n,), dthetalistNext ndarray (n,))
///
/// One first-order Euler step: θ + dt·θ̇, θ̇ + dt·θ̈.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, ddthetalist, dt))]
pub fn EulerStep<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    ddthetalist: &Any<'py>,
    dt: &Any<'py>,
) -> PyResult<(Vec1<'py>, Vec1<'py>)> {
    const F: &str = "EulerStep";
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let ddth = dvec(ddthetalist, F, "ddthetalist")?;
    let dt = scalar(dt, F, "dt")?;
    let (a, b) = mr::euler_step(&th, &dth, &ddth, dt).map_err(to_py)?;
    Ok((out_vec(py, &a), out_vec(py, &b)))
}

/// InverseDynamicsDerivatives(thetalist, dthetalist, ddthetalist, g, Ftip, Mlist, Glist,
/// Slist) -> (dtau_dtheta ndarray nxn, dtau_ddtheta ndarray nxn)
///
/// The partial derivatives of InverseDynamics (τ of Eq. 8.1 by the RNEA, Eqs. 8.50–8.56):
/// entry (i, k) of dtau_dtheta is ∂τ_i/∂θ_k, of dtau_ddtheta ∂τ_i/∂θ̇_k (∂τ/∂θ̈ is the mass
/// matrix, MassMatrix). Analytic, O(n²), no finite differences. Beyond the reference;
/// the arguments are InverseDynamics's.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, ddthetalist, g, Ftip, Mlist, Glist, Slist))]
#[allow(clippy::too_many_arguments)]
pub fn InverseDynamicsDerivatives<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    ddthetalist: &Any<'py>,
    g: &Any<'py>,
    Ftip: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<(Mat<'py>, Mat<'py>)> {
    const F: &str = "InverseDynamicsDerivatives";
    check_chain(
        F,
        (Slist, "Slist"),
        &[
            (thetalist, "thetalist"),
            (dthetalist, "dthetalist"),
            (ddthetalist, "ddthetalist"),
        ],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let ddth = dvec(ddthetalist, F, "ddthetalist")?;
    let g = vec3(g, F, "g")?;
    let ftip = vec6(Ftip, F, "Ftip")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    let (dq, dqd) = mr::inverse_dynamics_derivatives(&th, &dth, &ddth, &g, &ftip, &ml, &gl, &s)
        .map_err(to_py)?;
    Ok((out_mat(py, &dq), out_mat(py, &dqd)))
}

/// ForwardDynamicsDerivatives(thetalist, dthetalist, taulist, g, Ftip, Mlist, Glist, Slist)
/// -> (dddtheta_dtheta ndarray nxn, dddtheta_ddtheta ndarray nxn, dddtheta_dtau ndarray nxn)
///
/// The partial derivatives of ForwardDynamics, θ̈ = M(θ)⁻¹(τ − h(θ, θ̇) − Jᵀ(θ)F_tip)
/// (Eq. 8.1 solved for θ̈): entry (i, k) of each is ∂θ̈_i/∂θ_k, ∂θ̈_i/∂θ̇_k and ∂θ̈_i/∂τ_k.
/// Differentiating Eq. 8.1 at θ̈ = ForwardDynamics(...): dddtheta_dtheta = −M⁻¹ ∂τ/∂θ,
/// dddtheta_ddtheta = −M⁻¹ ∂τ/∂θ̇ (InverseDynamicsDerivatives at that θ̈) and
/// dddtheta_dtau = M(θ)⁻¹ (symmetric). Raises Singular where ForwardDynamics does.
/// Beyond the reference; the arguments are ForwardDynamics's.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, taulist, g, Ftip, Mlist, Glist, Slist))]
#[allow(clippy::too_many_arguments)]
pub fn ForwardDynamicsDerivatives<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    taulist: &Any<'py>,
    g: &Any<'py>,
    Ftip: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<(Mat<'py>, Mat<'py>, Mat<'py>)> {
    const F: &str = "ForwardDynamicsDerivatives";
    check_chain(
        F,
        (Slist, "Slist"),
        &[
            (thetalist, "thetalist"),
            (dthetalist, "dthetalist"),
            (taulist, "taulist"),
        ],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let tau = dvec(taulist, F, "taulist")?;
    let g = vec3(g, F, "g")?;
    let ftip = vec6(Ftip, F, "Ftip")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    let (dq, dqd, minv) =
        mr::forward_dynamics_derivatives(&th, &dth, &tau, &g, &ftip, &ml, &gl, &s)
            .map_err(to_py)?;
    Ok((out_mat(py, &dq), out_mat(py, &dqd), out_mat(py, &minv)))
}

/// EulerStepDerivatives(thetalist, dthetalist, taulist, g, Ftip, Mlist, Glist, Slist, dt)
/// -> (A ndarray 2nx2n, B ndarray 2nxn)
///
/// The linearisation of one explicit Euler step of the forward dynamics, what iLQR/DDP and
/// linear MPC take: for the state x = (θ, θ̇) and x⁺ = (θ + dt·θ̇, θ̇ + dt·θ̈) with
/// θ̈ = ForwardDynamics(θ, θ̇, τ, ...) (EulerStep of ForwardDynamics, Eq. 8.1),
/// A = ∂x⁺/∂x = [[I, dt·I], [dt·∂θ̈/∂θ, I + dt·∂θ̈/∂θ̇]] and B = ∂x⁺/∂τ = [[0], [dt·M⁻¹]],
/// from ForwardDynamicsDerivatives. Raises Singular where ForwardDynamics does, then
/// InvalidArgument unless dt > 0. Beyond the reference.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, taulist, g, Ftip, Mlist, Glist, Slist, dt))]
#[allow(clippy::too_many_arguments)]
pub fn EulerStepDerivatives<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    taulist: &Any<'py>,
    g: &Any<'py>,
    Ftip: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
    dt: &Any<'py>,
) -> PyResult<(Mat<'py>, Mat<'py>)> {
    const F: &str = "EulerStepDerivatives";
    check_chain(
        F,
        (Slist, "Slist"),
        &[
            (thetalist, "thetalist"),
            (dthetalist, "dthetalist"),
            (taulist, "taulist"),
        ],
        Some((Mlist, Glist)),
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let tau = dvec(taulist, F, "taulist")?;
    let g = vec3(g, F, "g")?;
    let ftip = vec6(Ftip, F, "Ftip")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    let dt = scalar(dt, F, "dt")?;
    let (a, b) =
        mr::euler_step_derivatives(&th, &dth, &tau, &g, &ftip, &ml, &gl, &s, dt).map_err(to_py)?;
    Ok((out_mat(py, &a), out_mat(py, &b)))
}

/// InverseDynamicsTrajectory(thetamat, dthetamat, ddthetamat, g, Ftipmat, Mlist, Glist, Slist)
/// -> ndarray Nxn
///
/// InverseDynamics at each of the N rows of thetamat, dthetamat, ddthetamat (Nxn) and
/// Ftipmat (Nx6): the N x n matrix of joint torques.
#[pyfunction]
#[pyo3(signature = (thetamat, dthetamat, ddthetamat, g, Ftipmat, Mlist, Glist, Slist))]
#[allow(clippy::too_many_arguments)]
pub fn InverseDynamicsTrajectory<'py>(
    py: Python<'py>,
    thetamat: &Any<'py>,
    dthetamat: &Any<'py>,
    ddthetamat: &Any<'py>,
    g: &Any<'py>,
    Ftipmat: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "InverseDynamicsTrajectory";
    let s = dmat(Slist, F, "Slist")?;
    let n = s.ncols();
    let th = rows_mat(thetamat, F, "thetamat", n)?;
    let dth = rows_mat(dthetamat, F, "dthetamat", n)?;
    let ddth = rows_mat(ddthetamat, F, "ddthetamat", n)?;
    let g = vec3(g, F, "g")?;
    let ftip = rows_mat(Ftipmat, F, "Ftipmat", 6)?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let tau = mr::inverse_dynamics_trajectory(&th, &dth, &ddth, &g, &ftip, &ml, &gl, &s)
        .map_err(to_py)?;
    Ok(out_mat(py, &tau))
}

/// ForwardDynamicsTrajectory(thetalist, dthetalist, taumat, g, Ftipmat, Mlist, Glist, Slist,
/// dt, intRes) -> (thetamat ndarray Nxn, dthetamat ndarray Nxn)
///
/// Simulates the chain under the open-loop torques taumat (Nxn) and tip wrenches Ftipmat
/// (Nx6): intRes Euler steps of ForwardDynamics per interval dt. Row i is the state after
/// step i (row 0 the initial state).
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, taumat, g, Ftipmat, Mlist, Glist, Slist, dt, intRes))]
#[allow(clippy::too_many_arguments)]
pub fn ForwardDynamicsTrajectory<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    taumat: &Any<'py>,
    g: &Any<'py>,
    Ftipmat: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
    dt: &Any<'py>,
    intRes: &Any<'py>,
) -> PyResult<(Mat<'py>, Mat<'py>)> {
    const F: &str = "ForwardDynamicsTrajectory";
    let s = dmat(Slist, F, "Slist")?;
    let n = s.ncols();
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let tau = rows_mat(taumat, F, "taumat", n)?;
    let g = vec3(g, F, "g")?;
    let ftip = rows_mat(Ftipmat, F, "Ftipmat", 6)?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let dt = scalar(dt, F, "dt")?;
    let int_res = usize_of(intRes, F, "intRes")?;
    let (a, b) =
        mr::forward_dynamics_trajectory(&th, &dth, &tau, &g, &ftip, &ml, &gl, &s, dt, int_res)
            .map_err(to_py)?;
    Ok((out_mat(py, &a), out_mat(py, &b)))
}

// ---------------------------------------------------------------- Ch9 trajectories

/// CubicTimeScaling(Tf, t) -> float
///
/// s(t) = 3(t/Tf)² − 2(t/Tf)³ (Eq. 9.5 at rest-to-rest).
#[pyfunction]
#[pyo3(signature = (Tf, t))]
pub fn CubicTimeScaling(Tf: &Any<'_>, t: &Any<'_>) -> PyResult<f64> {
    const F: &str = "CubicTimeScaling";
    mr::cubic_time_scaling(scalar(Tf, F, "Tf")?, scalar(t, F, "t")?).map_err(to_py)
}

/// QuinticTimeScaling(Tf, t) -> float
///
/// s(t) = 10(t/Tf)³ − 15(t/Tf)⁴ + 6(t/Tf)⁵ (rest-to-rest with zero accelerations).
#[pyfunction]
#[pyo3(signature = (Tf, t))]
pub fn QuinticTimeScaling(Tf: &Any<'_>, t: &Any<'_>) -> PyResult<f64> {
    const F: &str = "QuinticTimeScaling";
    mr::quintic_time_scaling(scalar(Tf, F, "Tf")?, scalar(t, F, "t")?).map_err(to_py)
}

/// JointTrajectory(thetastart, thetaend, Tf, N, method) -> ndarray Nxn
///
/// A straight line in joint space, θ(s) = θ_start + s(θ_end − θ_start) (Eq. 9.1), at N
/// points Tf/(N−1) apart; method 3 (cubic) or 5 (quintic) time scaling.
#[pyfunction]
#[pyo3(signature = (thetastart, thetaend, Tf, N, method))]
pub fn JointTrajectory<'py>(
    py: Python<'py>,
    thetastart: &Any<'py>,
    thetaend: &Any<'py>,
    Tf: &Any<'py>,
    N: &Any<'py>,
    method: &Any<'py>,
) -> PyResult<Mat<'py>> {
    const F: &str = "JointTrajectory";
    let a = dvec(thetastart, F, "thetastart")?;
    let b = dvec(thetaend, F, "thetaend")?;
    let tf = scalar(Tf, F, "Tf")?;
    let n = usize_of(N, F, "N")?;
    let m = method_u32(method, F)?;
    Ok(out_mat(
        py,
        &mr::joint_trajectory(&a, &b, tf, n, m).map_err(to_py)?,
    ))
}

/// ScrewTrajectory(Xstart, Xend, Tf, N, method) -> list of N ndarray 4x4
///
/// X(s) = X_start exp(log(X_start⁻¹ X_end) s) (Eq. 9.2): a constant screw motion.
#[pyfunction]
#[pyo3(signature = (Xstart, Xend, Tf, N, method))]
pub fn ScrewTrajectory<'py>(
    py: Python<'py>,
    Xstart: &Any<'py>,
    Xend: &Any<'py>,
    Tf: &Any<'py>,
    N: &Any<'py>,
    method: &Any<'py>,
) -> PyResult<Vec<Mat<'py>>> {
    const F: &str = "ScrewTrajectory";
    let a = mat4(Xstart, F, "Xstart")?;
    let b = mat4(Xend, F, "Xend")?;
    let tf = scalar(Tf, F, "Tf")?;
    let n = usize_of(N, F, "N")?;
    let m = method_u32(method, F)?;
    let traj = mr::screw_trajectory(&a, &b, tf, n, m).map_err(to_py)?;
    Ok(traj.iter().map(|x| out_mat(py, x)).collect())
}

/// CartesianTrajectory(Xstart, Xend, Tf, N, method) -> list of N ndarray 4x4
///
/// The origin on a straight line and the rotation about a fixed axis, decoupled (Eqs. 9.3,
/// 9.4).
#[pyfunction]
#[pyo3(signature = (Xstart, Xend, Tf, N, method))]
pub fn CartesianTrajectory<'py>(
    py: Python<'py>,
    Xstart: &Any<'py>,
    Xend: &Any<'py>,
    Tf: &Any<'py>,
    N: &Any<'py>,
    method: &Any<'py>,
) -> PyResult<Vec<Mat<'py>>> {
    const F: &str = "CartesianTrajectory";
    let a = mat4(Xstart, F, "Xstart")?;
    let b = mat4(Xend, F, "Xend")?;
    let tf = scalar(Tf, F, "Tf")?;
    let n = usize_of(N, F, "N")?;
    let m = method_u32(method, F)?;
    let traj = mr::cartesian_trajectory(&a, &b, tf, n, m).map_err(to_py)?;
    Ok(traj.iter().map(|x| out_mat(py, x)).collect())
}

// ---------------------------------------------------------------- Ch11 control

/// ComputedTorque(thetalist, dthetalist, eint, g, Mlist, Glist, Slist, thetalistd,
/// dthetalistd, ddthetalistd, Kp, Ki, Kd) -> ndarray (n,)
///
/// The computed-torque controller (Eq. 11.35): τ = M̃(θ)(θ̈_d + K_p θ_e + K_i ∫θ_e + K_d θ̇_e)
/// + h̃(θ, θ̇), with θ_e = θ_d − θ and eint the integral of the error so far.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, eint, g, Mlist, Glist, Slist, thetalistd,
                    dthetalistd, ddthetalistd, Kp, Ki, Kd))]
#[allow(clippy::too_many_arguments)]
pub fn ComputedTorque<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    eint: &Any<'py>,
    g: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
    thetalistd: &Any<'py>,
    dthetalistd: &Any<'py>,
    ddthetalistd: &Any<'py>,
    Kp: &Any<'py>,
    Ki: &Any<'py>,
    Kd: &Any<'py>,
) -> PyResult<Vec1<'py>> {
    const F: &str = "ComputedTorque";
    check_chain(
        F,
        (Slist, "Slist"),
        &[
            (thetalist, "thetalist"),
            (dthetalist, "dthetalist"),
            (eint, "eint"),
        ],
        Some((Mlist, Glist)),
    )?;
    check_chain(
        F,
        (Slist, "Slist"),
        &[
            (thetalistd, "thetalistd"),
            (dthetalistd, "dthetalistd"),
            (ddthetalistd, "ddthetalistd"),
        ],
        None,
    )?;
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let e = dvec(eint, F, "eint")?;
    let g = vec3(g, F, "g")?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let s = dmat(Slist, F, "Slist")?;
    let thd = dvec(thetalistd, F, "thetalistd")?;
    let dthd = dvec(dthetalistd, F, "dthetalistd")?;
    let ddthd = dvec(ddthetalistd, F, "ddthetalistd")?;
    let kp = scalar(Kp, F, "Kp")?;
    let ki = scalar(Ki, F, "Ki")?;
    let kd = scalar(Kd, F, "Kd")?;
    let tau = mr::computed_torque(
        &th, &dth, &e, &g, &ml, &gl, &s, &thd, &dthd, &ddthd, kp, ki, kd,
    )
    .map_err(to_py)?;
    Ok(out_vec(py, &tau))
}

/// SimulateControl(thetalist, dthetalist, g, Ftipmat, Mlist, Glist, Slist, thetamatd,
/// dthetamatd, ddthetamatd, gtilde, Mtildelist, Gtildelist, Kp, Ki, Kd, dt, intRes)
/// -> (taumat ndarray Nxn, thetamat ndarray Nxn)
///
/// Simulates ComputedTorque (with the model gtilde, Mtildelist, Gtildelist) driving the
/// actual robot (g, Mlist, Glist) along the desired trajectory (N x n matrices), intRes
/// Euler steps per interval dt. Unlike the reference, it does not plot: plot the returned
/// matrices with matplotlib yourself.
#[pyfunction]
#[pyo3(signature = (thetalist, dthetalist, g, Ftipmat, Mlist, Glist, Slist, thetamatd,
                    dthetamatd, ddthetamatd, gtilde, Mtildelist, Gtildelist, Kp, Ki, Kd,
                    dt, intRes))]
#[allow(clippy::too_many_arguments)]
pub fn SimulateControl<'py>(
    py: Python<'py>,
    thetalist: &Any<'py>,
    dthetalist: &Any<'py>,
    g: &Any<'py>,
    Ftipmat: &Any<'py>,
    Mlist: &Any<'py>,
    Glist: &Any<'py>,
    Slist: &Any<'py>,
    thetamatd: &Any<'py>,
    dthetamatd: &Any<'py>,
    ddthetamatd: &Any<'py>,
    gtilde: &Any<'py>,
    Mtildelist: &Any<'py>,
    Gtildelist: &Any<'py>,
    Kp: &Any<'py>,
    Ki: &Any<'py>,
    Kd: &Any<'py>,
    dt: &Any<'py>,
    intRes: &Any<'py>,
) -> PyResult<(Mat<'py>, Mat<'py>)> {
    const F: &str = "SimulateControl";
    let s = dmat(Slist, F, "Slist")?;
    let n = s.ncols();
    let th = dvec(thetalist, F, "thetalist")?;
    let dth = dvec(dthetalist, F, "dthetalist")?;
    let g = vec3(g, F, "g")?;
    let ftip = rows_mat(Ftipmat, F, "Ftipmat", 6)?;
    let ml = mlist(Mlist, F, "Mlist")?;
    let gl = glist(Glist, F, "Glist")?;
    let thd = rows_mat(thetamatd, F, "thetamatd", n)?;
    let dthd = rows_mat(dthetamatd, F, "dthetamatd", n)?;
    let ddthd = rows_mat(ddthetamatd, F, "ddthetamatd", n)?;
    let gt = vec3(gtilde, F, "gtilde")?;
    let mt = mlist(Mtildelist, F, "Mtildelist")?;
    let gtl = glist(Gtildelist, F, "Gtildelist")?;
    let kp = scalar(Kp, F, "Kp")?;
    let ki = scalar(Ki, F, "Ki")?;
    let kd = scalar(Kd, F, "Kd")?;
    let dt = scalar(dt, F, "dt")?;
    let int_res = usize_of(intRes, F, "intRes")?;
    let (tau, theta) = mr::simulate_control(
        &th, &dth, &g, &ftip, &ml, &gl, &s, &thd, &dthd, &ddthd, &gt, &mt, &gtl, kp, ki, kd, dt,
        int_res,
    )
    .map_err(to_py)?;
    Ok((out_mat(py, &tau), out_mat(py, &theta)))
}

/// Adds the 47 functions, and the five derivatives beyond the reference, to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    macro_rules! add {
        ($($f:ident),* $(,)?) => { $( m.add_function(wrap_pyfunction!($f, m)?)?; )* };
    }
    add!(
        NearZero,
        Normalize,
        RotInv,
        VecToso3,
        so3ToVec,
        AxisAng3,
        MatrixExp3,
        MatrixLog3,
        RpToTrans,
        TransToRp,
        TransInv,
        VecTose3,
        se3ToVec,
        Adjoint,
        ScrewToAxis,
        AxisAng6,
        MatrixExp6,
        MatrixLog6,
        ProjectToSO3,
        ProjectToSE3,
        DistanceToSO3,
        DistanceToSE3,
        TestIfSO3,
        TestIfSE3,
        FKinBody,
        FKinSpace,
        JacobianBody,
        JacobianSpace,
        IKinBody,
        IKinSpace,
        ad,
        InverseDynamics,
        MassMatrix,
        VelQuadraticForces,
        GravityForces,
        EndEffectorForces,
        ForwardDynamics,
        EulerStep,
        InverseDynamicsTrajectory,
        ForwardDynamicsTrajectory,
        CubicTimeScaling,
        QuinticTimeScaling,
        JointTrajectory,
        ScrewTrajectory,
        CartesianTrajectory,
        ComputedTorque,
        SimulateControl,
        // beyond the reference: the derivatives
        JacobianSpaceDot,
        JacobianBodyDot,
        InverseDynamicsDerivatives,
        ForwardDynamicsDerivatives,
        EulerStepDerivatives,
    );
    Ok(())
}
