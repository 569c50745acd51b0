//! Chapter 5: velocity kinematics — the space and body Jacobians of an open chain.
//!
//! Both functions return a 6×n matrix (one column per joint, `[ω; v]` twists) and fail only
//! when the shapes disagree. The output is the only heap allocation; the per-joint work is
//! fixed-size.

use crate::chain::{self, Columns};
use crate::checks::{check_len, check_screw_list};
use crate::error::Result;
use nalgebra::{DMatrix, DVector};

/// The body Jacobian `J_b(θ)` (Eq. 5.18): column i is
/// `[Ad_{e^{−[Bₙ]θₙ} ⋯ e^{−[B_{i+1}]θ_{i+1}}}] Bᵢ`, the last column is `Bₙ`.
///
/// `blist` is 6×n, `thetalist` has n entries; the result is 6×n (6×0 for n = 0).
///
/// # Errors
///
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `blist` does not have 6
/// rows or `thetalist` does not have n entries.
///
/// # Example (the reference's docstring example)
///
/// ```
/// use modern_robotics::JacobianBody;
/// use nalgebra::{DMatrix, DVector};
/// let blist = DMatrix::from_column_slice(6, 4, &[
///     0.0, 0.0, 1.0, 0.0, 0.2, 0.2,
///     1.0, 0.0, 0.0, 2.0, 0.0, 3.0,
///     0.0, 1.0, 0.0, 0.0, 2.0, 1.0,
///     1.0, 0.0, 0.0, 0.2, 0.3, 0.4,
/// ]);
/// let theta = DVector::from_vec(vec![0.2, 1.1, 0.1, 1.2]);
/// let jb = JacobianBody(&blist, &theta)?;
/// let expected = DMatrix::from_row_slice(6, 4, &[
///     -0.04528405, 0.99500417, 0.0, 1.0,
///     0.74359313, 0.09304865, 0.36235775, 0.0,
///     -0.66709716, 0.03617541, -0.93203909, 0.0,
///     2.32586047, 1.66809, 0.56410831, 0.2,
///     -1.44321167, 2.94561275, 1.43306521, 0.3,
///     -2.06639565, 1.82881722, -1.58868628, 0.4,
/// ]);
/// assert!((jb - expected).amax() < 1e-8);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "JacobianBody")]
pub fn jacobian_body(blist: &DMatrix<f64>, thetalist: &DVector<f64>) -> Result<DMatrix<f64>> {
    const F: &str = "JacobianBody";
    let n = check_screw_list(F, "Blist", blist)?;
    check_len(F, "thetalist", thetalist, n, "Blist", "columns")?;
    let mut jb = DMatrix::zeros(6, n);
    chain::jacobian_body(
        &Columns(blist.as_slice()),
        thetalist.as_slice(),
        jb.as_mut_slice(),
        false,
    );
    Ok(jb)
}

/// The space Jacobian `J_s(θ)` (Eq. 5.11): column 1 is `S₁`, column i is
/// `[Ad_{e^{[S₁]θ₁} ⋯ e^{[S_{i−1}]θ_{i−1}}}] Sᵢ`.
///
/// `slist` is 6×n, `thetalist` has n entries; the result is 6×n (6×0 for n = 0).
///
/// # Errors
///
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `slist` does not have 6
/// rows or `thetalist` does not have n entries.
///
/// # Example (the reference's docstring example)
///
/// ```
/// use modern_robotics::JacobianSpace;
/// use nalgebra::{DMatrix, DVector};
/// let slist = DMatrix::from_column_slice(6, 4, &[
///     0.0, 0.0, 1.0, 0.0, 0.2, 0.2,
///     1.0, 0.0, 0.0, 2.0, 0.0, 3.0,
///     0.0, 1.0, 0.0, 0.0, 2.0, 1.0,
///     1.0, 0.0, 0.0, 0.2, 0.3, 0.4,
/// ]);
/// let theta = DVector::from_vec(vec![0.2, 1.1, 0.1, 1.2]);
/// let js = JacobianSpace(&slist, &theta)?;
/// let expected = DMatrix::from_row_slice(6, 4, &[
///     0.0, 0.98006658, -0.09011564, 0.95749426,
///     0.0, 0.19866933, 0.4445544, 0.28487557,
///     1.0, 0.0, 0.89120736, -0.04528405,
///     0.0, 1.95218638, -2.21635216, -0.51161537,
///     0.2, 0.43654132, -2.43712573, 2.77535713,
///     0.2, 2.96026613, 3.23573065, 2.22512443,
/// ]);
/// assert!((js - expected).amax() < 1e-8);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "JacobianSpace")]
pub fn jacobian_space(slist: &DMatrix<f64>, thetalist: &DVector<f64>) -> Result<DMatrix<f64>> {
    const F: &str = "JacobianSpace";
    let n = check_screw_list(F, "Slist", slist)?;
    check_len(F, "thetalist", thetalist, n, "Slist", "columns")?;
    let mut js = DMatrix::zeros(6, n);
    chain::jacobian_space(
        &Columns(slist.as_slice()),
        thetalist.as_slice(),
        js.as_mut_slice(),
        false,
    );
    Ok(js)
}

/// The time derivative of the space Jacobian (`JacobianSpaceDot`): `J̇ₛ = d/dt Jₛ(θ(t))` at
/// the joint values `thetalist` moving at `dthetalist` (6×n), for task-space control's
/// `J̇θ̇` term (`V̇ₛ = Jₛθ̈ + J̇ₛθ̇`).
///
/// With Jₛ's columns `Jᵢ = [Ad_{e^{[S₁]θ₁} ⋯ e^{[S_{i−1}]θ_{i−1}}}] Sᵢ` (Eq. 5.11),
/// `∂Jᵢ/∂θₖ = [ad_{Jₖ}] Jᵢ` for k < i (and 0 for k ≥ i), so
/// `J̇ᵢ = [ad_{Vᵢ₋₁}] Jᵢ` with `Vᵢ₋₁ = J₁θ̇₁ + ⋯ + Jᵢ₋₁θ̇ᵢ₋₁` the spatial twist of the link
/// before joint i (`docs/SPEC.md` §10). O(n).
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) when `slist` does not have
/// 6 rows or `thetalist`/`dthetalist` does not have one entry per column.
///
/// # Example
/// ```
/// use modern_robotics::{jacobian_space, jacobian_space_dot};
/// use nalgebra::{DMatrix, DVector};
///
/// let slist = DMatrix::from_column_slice(6, 2, &[0., 0., 1., 0., 0., 0., 0., 0., 1., 0., -1., 0.]);
/// let (th, dth) = (DVector::from_vec(vec![0.3, -0.2]), DVector::from_vec(vec![1.0, 0.5]));
/// let jdot = jacobian_space_dot(&slist, &th, &dth)?;
/// // Against a central difference along θ̇.
/// let h = 1e-6;
/// let fd = (jacobian_space(&slist, &(&th + &dth * h))? - jacobian_space(&slist, &(&th - &dth * h))?)
///     / (2.0 * h);
/// assert!((jdot - fd).amax() < 1e-8);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "JacobianSpaceDot")]
pub fn jacobian_space_dot(
    slist: &DMatrix<f64>,
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
) -> Result<DMatrix<f64>> {
    const F: &str = "JacobianSpaceDot";
    let n = check_screw_list(F, "Slist", slist)?;
    check_len(F, "thetalist", thetalist, n, "Slist", "columns")?;
    check_len(F, "dthetalist", dthetalist, n, "Slist", "columns")?;
    let mut js = DMatrix::zeros(6, n);
    chain::jacobian_space(
        &Columns(slist.as_slice()),
        thetalist.as_slice(),
        js.as_mut_slice(),
        false,
    );
    chain::space_jacobian_dot(js.as_mut_slice(), dthetalist.as_slice());
    Ok(js)
}

/// The time derivative of the body Jacobian (`JacobianBodyDot`): `J̇_b = d/dt J_b(θ(t))`
/// (6×n), for `V̇_b = J_bθ̈ + J̇_bθ̇`.
///
/// With J_b's columns `J_{b,i} = [Ad_{e^{−[Bₙ]θₙ} ⋯ e^{−[B_{i+1}]θ_{i+1}}}] Bᵢ` (Eq. 5.18),
/// `∂J_{b,i}/∂θₖ = −[ad_{J_{b,k}}] J_{b,i}` for k > i (and 0 for k ≤ i), so
/// `J̇_{b,i} = −[ad_{Uᵢ}] J_{b,i}` with `Uᵢ = J_{b,i+1}θ̇_{i+1} + ⋯ + J_{b,n}θ̇ₙ`
/// (`docs/SPEC.md` §10). O(n).
///
/// # Errors
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) when `blist` does not have
/// 6 rows or `thetalist`/`dthetalist` does not have one entry per column.
///
/// # Example
/// ```
/// use modern_robotics::{jacobian_body, jacobian_body_dot};
/// use nalgebra::{DMatrix, DVector};
///
/// let blist = DMatrix::from_column_slice(6, 2, &[0., 0., 1., 0., 2., 0., 0., 0., 1., 0., 1., 0.]);
/// let (th, dth) = (DVector::from_vec(vec![0.3, -0.2]), DVector::from_vec(vec![1.0, 0.5]));
/// let jdot = jacobian_body_dot(&blist, &th, &dth)?;
/// let h = 1e-6;
/// let fd = (jacobian_body(&blist, &(&th + &dth * h))? - jacobian_body(&blist, &(&th - &dth * h))?)
///     / (2.0 * h);
/// assert!((jdot - fd).amax() < 1e-8);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "JacobianBodyDot")]
pub fn jacobian_body_dot(
    blist: &DMatrix<f64>,
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
) -> Result<DMatrix<f64>> {
    const F: &str = "JacobianBodyDot";
    let n = check_screw_list(F, "Blist", blist)?;
    check_len(F, "thetalist", thetalist, n, "Blist", "columns")?;
    check_len(F, "dthetalist", dthetalist, n, "Blist", "columns")?;
    let mut jb = DMatrix::zeros(6, n);
    chain::jacobian_body(
        &Columns(blist.as_slice()),
        thetalist.as_slice(),
        jb.as_mut_slice(),
        false,
    );
    chain::body_jacobian_dot(jb.as_mut_slice(), dthetalist.as_slice());
    Ok(jb)
}

/// The textbook (PascalCase) names of this module's functions, re-exported at the crate root.
#[allow(non_snake_case)]
pub mod textbook {
    pub use super::jacobian_body as JacobianBody;
    pub use super::jacobian_body_dot as JacobianBodyDot;
    pub use super::jacobian_space as JacobianSpace;
    pub use super::jacobian_space_dot as JacobianSpaceDot;
}
