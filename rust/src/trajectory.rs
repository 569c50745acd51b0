//! Chapter 9: trajectory generation.
//!
//! Point-to-point trajectories from rest to rest (§9.2): a straight-line path (in joint
//! space, along a constant screw, or with the origin on a straight line and the rotation
//! about a constant axis) timed by a third- or fifth-order polynomial time scaling `s(t)`.
//!
//! The trajectories sample N ≥ 2 instants `tᵢ = i·Tf/(N − 1)`, i = 0..N−1, so the first
//! sample is the start and the last one the end. `method` selects the time scaling:
//! 3 for [`cubic_time_scaling`], 5 for [`quintic_time_scaling`].

use nalgebra::{DMatrix, DVector, Matrix4};

use crate::rigid_body::{matrix_exp3, matrix_exp6, matrix_log3, matrix_log6, trans_inv};
use crate::{Error, Result};

/// `Tf > 0` (NaN rejected).
fn check_tf(function: &'static str, tf: f64) -> Result<()> {
    crate::checks::check_positive(function, "Tf", tf)
}

/// The domain checks shared by the three trajectories: `Tf > 0`, `N ≥ 2`, method 3 or 5.
/// Returns the time scaling to use.
fn check_trajectory(
    function: &'static str,
    tf: f64,
    n: usize,
    method: u32,
) -> Result<fn(f64, f64) -> f64> {
    check_tf(function, tf)?;
    if n < 2 {
        return Err(Error::invalid(
            function,
            format!("N must be ≥ 2 (got {n}): the samples are Tf/(N − 1) apart"),
        ));
    }
    match method {
        3 => Ok(cubic),
        5 => Ok(quintic),
        _ => Err(Error::invalid(
            function,
            format!("method must be 3 (cubic) or 5 (quintic) (got {method})"),
        )),
    }
}

/// An empty `Vec` with room for `len` elements (`None`: the size overflowed), allocated
/// fallibly so that an N too large for memory is an `InvalidArgument`, not an abort.
fn alloc<T>(function: &'static str, len: Option<usize>, n: usize) -> Result<Vec<T>> {
    let mut v = Vec::new();
    match len {
        Some(len) if v.try_reserve_exact(len).is_ok() => Ok(v),
        _ => Err(Error::invalid(
            function,
            format!("N = {n} is too large: the trajectory does not fit in memory"),
        )),
    }
}

#[inline]
fn cubic(tf: f64, t: f64) -> f64 {
    let r = t / tf;
    3.0 * r * r - 2.0 * r * r * r
}

#[inline]
fn quintic(tf: f64, t: f64) -> f64 {
    let r = t / tf;
    let r3 = r * r * r;
    10.0 * r3 - 15.0 * r3 * r + 6.0 * r3 * r * r
}

/// The third-order polynomial time scaling (`CubicTimeScaling`, §9.2.2.1):
/// `s(t) = 3(t/Tf)² − 2(t/Tf)³`, the cubic with `s(0) = 0`, `s(Tf) = 1` and zero velocity
/// at both ends.
///
/// `t` outside `[0, Tf]` is allowed: the polynomial is evaluated there, as the reference
/// does.
///
/// # Errors
/// [`Error::InvalidArgument`] when `tf` is not > 0 (NaN included).
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::trajectory::cubic_time_scaling;
///
/// assert_relative_eq!(cubic_time_scaling(2.0, 0.6).unwrap(), 0.216, epsilon = 1e-12);
/// ```
#[doc(alias = "CubicTimeScaling")]
pub fn cubic_time_scaling(tf: f64, t: f64) -> Result<f64> {
    check_tf("CubicTimeScaling", tf)?;
    Ok(cubic(tf, t))
}

/// The fifth-order polynomial time scaling (`QuinticTimeScaling`, §9.2.2.1):
/// `s(t) = 10(t/Tf)³ − 15(t/Tf)⁴ + 6(t/Tf)⁵`, the quintic with `s(0) = 0`, `s(Tf) = 1` and
/// zero velocity and acceleration at both ends.
///
/// `t` outside `[0, Tf]` is allowed (the polynomial is evaluated).
///
/// # Errors
/// [`Error::InvalidArgument`] when `tf` is not > 0 (NaN included).
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::trajectory::quintic_time_scaling;
///
/// assert_relative_eq!(quintic_time_scaling(2.0, 0.6).unwrap(), 0.16308, epsilon = 1e-12);
/// ```
#[doc(alias = "QuinticTimeScaling")]
pub fn quintic_time_scaling(tf: f64, t: f64) -> Result<f64> {
    check_tf("QuinticTimeScaling", tf)?;
    Ok(quintic(tf, t))
}

/// A straight-line trajectory in joint space (`JointTrajectory`, Eq. 9.1 with the time
/// scaling of §9.2.2.1): row i of the N×n result is
/// `θ(tᵢ) = θ_start + s(tᵢ)(θ_end − θ_start)` (computed as `s·θ_end + (1 − s)·θ_start`, as
/// the reference does), `tᵢ = i·Tf/(N − 1)`.
///
/// # Errors
/// * [`Error::DimensionMismatch`] when `thetastart` and `thetaend` differ in length.
/// * [`Error::InvalidArgument`] when `tf` is not > 0, `n` < 2 (the reference divides by
///   zero for N = 1), `method` is not 3 or 5, or the N×n result cannot be allocated.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::trajectory::joint_trajectory;
/// use nalgebra::{DMatrix, DVector};
///
/// let start = DVector::from_vec(vec![1.0, 0.0, 0.0, 1.0, 1.0, 0.2, 0.0, 1.0]);
/// let end = DVector::from_vec(vec![1.2, 0.5, 0.6, 1.1, 2.0, 2.0, 0.9, 1.0]);
/// let traj = joint_trajectory(&start, &end, 4.0, 6, 3).unwrap();
/// let expected = DMatrix::from_row_slice(6, 8, &[
///     1.0, 0.0, 0.0, 1.0, 1.0, 0.2, 0.0, 1.0,
///     1.0208, 0.052, 0.0624, 1.0104, 1.104, 0.3872, 0.0936, 1.0,
///     1.0704, 0.176, 0.2112, 1.0352, 1.352, 0.8336, 0.3168, 1.0,
///     1.1296, 0.324, 0.3888, 1.0648, 1.648, 1.3664, 0.5832, 1.0,
///     1.1792, 0.448, 0.5376, 1.0896, 1.896, 1.8128, 0.8064, 1.0,
///     1.2, 0.5, 0.6, 1.1, 2.0, 2.0, 0.9, 1.0,
/// ]);
/// assert_relative_eq!(traj, expected, epsilon = 1e-12);
/// ```
#[doc(alias = "JointTrajectory")]
pub fn joint_trajectory(
    thetastart: &DVector<f64>,
    thetaend: &DVector<f64>,
    tf: f64,
    n: usize,
    method: u32,
) -> Result<DMatrix<f64>> {
    const F: &str = "JointTrajectory";
    if thetaend.len() != thetastart.len() {
        return Err(Error::dimension(
            F,
            format!(
                "thetaend has {} entries but thetastart has {}",
                thetaend.len(),
                thetastart.len()
            ),
        ));
    }
    let scaling = check_trajectory(F, tf, n, method)?;
    let timegap = tf / (n as f64 - 1.0);
    let joints = thetastart.len();
    if joints == 0 {
        return Ok(DMatrix::zeros(n, 0));
    }
    // Column-major N×n storage, allocated fallibly: an N too large for memory is an
    // invalid argument, not an abort.
    let mut data = alloc(F, n.checked_mul(joints), n)?;
    for j in 0..joints {
        let (a, b) = (thetastart[j], thetaend[j]);
        data.extend((0..n).map(|i| {
            let s = scaling(tf, timegap * i as f64);
            s * b + (1.0 - s) * a
        }));
    }
    Ok(DMatrix::from_vec(n, joints, data))
}

/// A trajectory along a constant screw (`ScrewTrajectory`, §9.2.1):
/// `X(tᵢ) = X_start · exp(log(X_start⁻¹ X_end) · s(tᵢ))`, N frames, `tᵢ = i·Tf/(N − 1)`.
///
/// The logarithm is the crate's [`matrix_log6`], exact where the reference's is not
/// (rotations by π, tiny rotations; see `docs/SPEC.md` §3).
///
/// # Errors
/// [`Error::InvalidArgument`] when `tf` is not > 0, `n` < 2, `method` is not 3 or 5, or the
/// N frames cannot be allocated.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::trajectory::screw_trajectory;
/// use nalgebra::Matrix4;
///
/// let xstart = Matrix4::new(1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0);
/// let xend = Matrix4::new(0.0, 0.0, 1.0, 0.1, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 4.1, 0.0, 0.0, 0.0, 1.0);
/// let traj = screw_trajectory(&xstart, &xend, 5.0, 4, 3).unwrap();
/// let x1 = Matrix4::new(
///     0.904, -0.25, 0.346, 0.441,
///     0.346, 0.904, -0.25, 0.529,
///     -0.25, 0.346, 0.904, 1.601,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// assert_eq!(traj.len(), 4);
/// assert_relative_eq!(traj[0], xstart, epsilon = 1e-12);
/// assert_relative_eq!(traj[1], x1, epsilon = 1e-3);
/// assert_relative_eq!(traj[3], xend, epsilon = 1e-12);
/// ```
#[doc(alias = "ScrewTrajectory")]
pub fn screw_trajectory(
    xstart: &Matrix4<f64>,
    xend: &Matrix4<f64>,
    tf: f64,
    n: usize,
    method: u32,
) -> Result<Vec<Matrix4<f64>>> {
    let scaling = check_trajectory("ScrewTrajectory", tf, n, method)?;
    let timegap = tf / (n as f64 - 1.0);
    let log = matrix_log6(&(trans_inv(xstart) * xend));
    let mut traj = alloc("ScrewTrajectory", Some(n), n)?;
    traj.extend((0..n).map(|i| xstart * matrix_exp6(&(log * scaling(tf, timegap * i as f64)))));
    Ok(traj)
}

/// A trajectory whose frame origin moves on a straight line while the rotation turns about
/// a constant axis (`CartesianTrajectory`, §9.2.1, decoupled rotation and translation):
/// `R(tᵢ) = R_start · exp(log(R_startᵀ R_end) · s)`,
/// `p(tᵢ) = s·p_end + (1 − s)·p_start`, N frames, `tᵢ = i·Tf/(N − 1)`.
///
/// The logarithm is the crate's [`matrix_log3`], exact where the reference's is not.
///
/// # Errors
/// [`Error::InvalidArgument`] when `tf` is not > 0, `n` < 2, `method` is not 3 or 5, or the
/// N frames cannot be allocated.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::trajectory::cartesian_trajectory;
/// use nalgebra::Matrix4;
///
/// let xstart = Matrix4::new(1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0);
/// let xend = Matrix4::new(0.0, 0.0, 1.0, 0.1, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 4.1, 0.0, 0.0, 0.0, 1.0);
/// let traj = cartesian_trajectory(&xstart, &xend, 5.0, 4, 5).unwrap();
/// let x1 = Matrix4::new(
///     0.937, -0.214, 0.277, 0.811,
///     0.277, 0.937, -0.214, 0.0,
///     -0.214, 0.277, 0.937, 1.651,
///     0.0, 0.0, 0.0, 1.0,
/// );
/// assert_eq!(traj.len(), 4);
/// assert_relative_eq!(traj[1], x1, epsilon = 1e-3);
/// assert_relative_eq!(traj[3], xend, epsilon = 1e-12);
/// ```
#[doc(alias = "CartesianTrajectory")]
pub fn cartesian_trajectory(
    xstart: &Matrix4<f64>,
    xend: &Matrix4<f64>,
    tf: f64,
    n: usize,
    method: u32,
) -> Result<Vec<Matrix4<f64>>> {
    let scaling = check_trajectory("CartesianTrajectory", tf, n, method)?;
    let timegap = tf / (n as f64 - 1.0);
    let rstart = xstart.fixed_view::<3, 3>(0, 0).into_owned();
    let rend = xend.fixed_view::<3, 3>(0, 0).into_owned();
    let pstart = xstart.fixed_view::<3, 1>(0, 3).into_owned();
    let pend = xend.fixed_view::<3, 1>(0, 3).into_owned();
    let log = matrix_log3(&(rstart.transpose() * rend));
    let mut traj = alloc("CartesianTrajectory", Some(n), n)?;
    traj.extend((0..n).map(|i| {
        let s = scaling(tf, timegap * i as f64);
        let r = rstart * matrix_exp3(&(log * s));
        let p = pend * s + pstart * (1.0 - s);
        let mut x = Matrix4::identity();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        x.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
        x
    }));
    Ok(traj)
}

/// The textbook (PascalCase) names of this module's functions, re-exported at the crate root.
#[allow(non_snake_case)]
pub mod textbook {
    pub use super::cartesian_trajectory as CartesianTrajectory;
    pub use super::cubic_time_scaling as CubicTimeScaling;
    pub use super::joint_trajectory as JointTrajectory;
    pub use super::quintic_time_scaling as QuinticTimeScaling;
    pub use super::screw_trajectory as ScrewTrajectory;
}
