//! Chapter 4: forward kinematics of open chains by the product of exponentials.
//!
//! Both functions take the home configuration `M`, a 6×n screw list (one axis `[ω; v]` per
//! column) and n joint values, and fail only when the shapes disagree
//! ([`Error::DimensionMismatch`](crate::Error::DimensionMismatch)). An empty chain (n = 0)
//! returns `M`.
//!
//! The product is accumulated on (R, p) pairs by the crate's one chain kernel (3×3 work per
//! joint, one `sin_cos` per joint exponential, the shared screw exponential), and `M` is
//! multiplied in as the 4×4 product would (its bottom row kept).

use crate::chain::{matrix_mul_rp, product, rp_mul_matrix, Columns};
use crate::checks::{check_len, check_screw_list};
use crate::error::Result;
use nalgebra::{DMatrix, DVector, Matrix4};

/// Forward kinematics in the end-effector (body) frame, the body form of the product of
/// exponentials (Eq. 4.16): `T(θ) = M e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ}`.
///
/// `blist` is 6×n with the joint screw axes in the end-effector frame at the home
/// configuration `m`; `thetalist` has n entries.
///
/// # Errors
///
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `blist` does not have 6
/// rows or `thetalist` does not have one entry per column of `blist`.
///
/// # Example (the reference's docstring example)
///
/// ```
/// use modern_robotics::FKinBody;
/// use nalgebra::{DMatrix, DVector, Matrix4};
/// let m = Matrix4::new(
///     -1.0, 0.0, 0.0, 0.0,
///     0.0, 1.0, 0.0, 6.0,
///     0.0, 0.0, -1.0, 2.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let blist = DMatrix::from_column_slice(6, 3, &[
///     0.0, 0.0, -1.0, 2.0, 0.0, 0.0,
///     0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
///     0.0, 0.0, 1.0, 0.0, 0.0, 0.1,
/// ]);
/// let theta = DVector::from_vec(vec![std::f64::consts::FRAC_PI_2, 3.0, std::f64::consts::PI]);
/// let t = FKinBody(&m, &blist, &theta)?;
/// let expected = Matrix4::new(
///     0.0, 1.0, 0.0, -5.0,
///     1.0, 0.0, 0.0, 4.0,
///     0.0, 0.0, -1.0, 1.68584073,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// assert!((t - expected).amax() < 1e-8);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "FKinBody")]
pub fn fkin_body(
    m: &Matrix4<f64>,
    blist: &DMatrix<f64>,
    thetalist: &DVector<f64>,
) -> Result<Matrix4<f64>> {
    const F: &str = "FKinBody";
    let n = check_screw_list(F, "Blist", blist)?;
    check_len(F, "thetalist", thetalist, n, "Blist", "columns")?;
    if n == 0 {
        return Ok(*m);
    }
    let t = product(&Columns(blist.as_slice()), thetalist.as_slice());
    Ok(matrix_mul_rp(m, &t))
}

/// Forward kinematics in the space frame, the space form of the product of exponentials
/// (Eq. 4.14): `T(θ) = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M`.
///
/// `slist` is 6×n with the joint screw axes in the space frame at the home configuration
/// `m`; `thetalist` has n entries.
///
/// # Errors
///
/// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) if `slist` does not have 6
/// rows or `thetalist` does not have one entry per column of `slist`
/// (`"FKinSpace: thetalist has 2 entries but Slist has 3 columns"`).
///
/// # Example (the reference's docstring example)
///
/// ```
/// use modern_robotics::FKinSpace;
/// use nalgebra::{DMatrix, DVector, Matrix4};
/// let m = Matrix4::new(
///     -1.0, 0.0, 0.0, 0.0,
///     0.0, 1.0, 0.0, 6.0,
///     0.0, 0.0, -1.0, 2.0,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// let slist = DMatrix::from_column_slice(6, 3, &[
///     0.0, 0.0, 1.0, 4.0, 0.0, 0.0,
///     0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
///     0.0, 0.0, -1.0, -6.0, 0.0, -0.1,
/// ]);
/// let theta = DVector::from_vec(vec![std::f64::consts::FRAC_PI_2, 3.0, std::f64::consts::PI]);
/// let t = FKinSpace(&m, &slist, &theta)?;
/// let expected = Matrix4::new(
///     0.0, 1.0, 0.0, -5.0,
///     1.0, 0.0, 0.0, 4.0,
///     0.0, 0.0, -1.0, 1.68584073,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// assert!((t - expected).amax() < 1e-8);
/// # Ok::<(), modern_robotics::Error>(())
/// ```
#[doc(alias = "FKinSpace")]
pub fn fkin_space(
    m: &Matrix4<f64>,
    slist: &DMatrix<f64>,
    thetalist: &DVector<f64>,
) -> Result<Matrix4<f64>> {
    const F: &str = "FKinSpace";
    let n = check_screw_list(F, "Slist", slist)?;
    check_len(F, "thetalist", thetalist, n, "Slist", "columns")?;
    if n == 0 {
        return Ok(*m);
    }
    let t = product(&Columns(slist.as_slice()), thetalist.as_slice());
    Ok(rp_mul_matrix(&t, m))
}

/// The textbook (PascalCase) names of this module's functions, re-exported at the crate root.
#[allow(non_snake_case)]
pub mod textbook {
    pub use super::fkin_body as FKinBody;
    pub use super::fkin_space as FKinSpace;
}
