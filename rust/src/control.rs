//! Chapter 11: robot control.
//!
//! The computed-torque (feedback-linearising) controller of §11.4.1 and a simulation of it
//! on a possibly mis-modelled robot. Dynamics use the formulation of
//! [`crate::dynamics`] (space-frame `Slist`, relative link frames `Mlist`, link inertias
//! `Glist`).

use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};

use crate::chain::{Chain, Work};
use crate::checks::{
    alloc_matrix, check_dt, check_lists, check_mat, check_screw_list, check_vec, SLIST_COLUMNS,
};
use crate::dynamics::{at_row, copy_row, row6};
use crate::{Error, Result};

/// The computed-torque control law (`ComputedTorque`, Eq. 11.35):
/// `τ = M(θ)(θ̈_d + K_p θ_e + K_i ∫θ_e + K_d θ̇_e) + h(θ, θ̇)`, with `θ_e = θ_d − θ`,
/// `θ̇_e = θ̇_d − θ̇`, `∫θ_e ≈ eint + θ_e` (as the reference), and `h = c + g` the
/// velocity-product and gravity terms of the model (`g`, `mlist`, `glist`, `slist`), no tip
/// wrench. `kp`, `ki`, `kd` are the same for every joint.
///
/// Because `τ(θ̈) = M(θ)θ̈ + h(θ, θ̇)` is what the RNEA computes, the law is evaluated with
/// one RNEA pass (Eqs. 8.50–8.56) at the commanded acceleration
/// `θ̈_d + K_p θ_e + K_i(eint + θ_e) + K_d θ̇_e` — O(n), without forming `M(θ)`. The result
/// equals the reference's `MassMatrix·(…) + InverseDynamics(θ̈_d)` up to rounding.
///
/// # Errors
/// [`Error::DimensionMismatch`] when `slist` is not 6×n, a joint vector (`thetalist`,
/// `dthetalist`, `eint`, `thetalistd`, `dthetalistd`, `ddthetalistd`) does not have n
/// entries, `mlist` does not have n+1 frames or `glist` does not have n matrices.
///
/// # Example (the reference's docstring example)
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::control::computed_torque;
/// use nalgebra::{DVector, Vector3};
///
/// // mlist, glist, slist: the reference's three-link arm (its docstrings' M01…M34,
/// // G1…G3 and Slist).
/// # let (mlist, glist, slist) = modern_robotics::doc_robot::three_link();
/// let v = |x: &[f64]| DVector::from_column_slice(x);
/// let tau = computed_torque(
///     &v(&[0.1, 0.1, 0.1]),
///     &v(&[0.1, 0.2, 0.3]),
///     &v(&[0.2, 0.2, 0.2]),
///     &Vector3::new(0.0, 0.0, -9.8),
///     &mlist,
///     &glist,
///     &slist,
///     &v(&[1.0, 1.0, 1.0]),
///     &v(&[2.0, 1.2, 2.0]),
///     &v(&[0.1, 0.1, 0.1]),
///     1.3,
///     1.2,
///     1.1,
/// )
/// .unwrap();
/// assert_relative_eq!(tau, v(&[133.00525246, -29.94223324, -3.03276856]), epsilon = 1e-7);
/// ```
#[doc(alias = "ComputedTorque")]
#[allow(clippy::too_many_arguments)]
pub fn computed_torque(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    eint: &DVector<f64>,
    g: &Vector3<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
    thetalistd: &DVector<f64>,
    dthetalistd: &DVector<f64>,
    ddthetalistd: &DVector<f64>,
    kp: f64,
    ki: f64,
    kd: f64,
) -> Result<DVector<f64>> {
    const F: &str = "ComputedTorque";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "eint", eint, n, SLIST_COLUMNS)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    check_vec(F, "thetalistd", thetalistd, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalistd", dthetalistd, n, SLIST_COLUMNS)?;
    check_vec(F, "ddthetalistd", ddthetalistd, n, SLIST_COLUMNS)?;
    let chain = Chain::build(mlist, glist, slist.as_slice());
    let mut work = vec![Work::ZERO; n];
    let mut buf = vec![0.0; n];
    let mut tau = DVector::zeros(n);
    commanded_acceleration(
        thetalist.as_slice(),
        dthetalist.as_slice(),
        eint.as_slice(),
        thetalistd.as_slice(),
        dthetalistd.as_slice(),
        ddthetalistd.as_slice(),
        kp,
        ki,
        kd,
        &mut buf,
    );
    chain.rnea(
        &mut work,
        thetalist.as_slice(),
        Some(dthetalist.as_slice()),
        Some(&buf),
        g,
        None,
        tau.as_mut_slice(),
    );
    Ok(tau)
}

/// `θ̈_d + K_p e + K_i(eint + e) + K_d ė` into `out`.
#[allow(clippy::too_many_arguments)]
#[inline]
fn commanded_acceleration(
    theta: &[f64],
    dtheta: &[f64],
    eint: &[f64],
    thetad: &[f64],
    dthetad: &[f64],
    ddthetad: &[f64],
    kp: f64,
    ki: f64,
    kd: f64,
    out: &mut [f64],
) {
    for j in 0..out.len() {
        let e = thetad[j] - theta[j];
        out[j] = ddthetad[j] + (kp * e + ki * (eint[j] + e) + kd * (dthetad[j] - dtheta[j]));
    }
}

/// Simulates the computed-torque controller (`SimulateControl`, Eq. 11.35 on the model,
/// Eq. 8.1 on the robot) along a desired trajectory.
///
/// For each row k of the desired trajectory (`thetamatd`, `dthetamatd`, `ddthetamatd`,
/// each N×n): the controller computes τ_k by [`computed_torque`] from the current state,
/// the integral error and the *model* (`gtilde`, `mtildelist`, `gtildelist`, with the
/// robot's `slist`); the *actual* robot (`g`, `mlist`, `glist`, tip wrench row k of
/// `ftipmat`, N×6) is then integrated over `dt` by `int_res` Euler steps of `dt/int_res`
/// with the accelerations of the ABA ([`crate::dynamics::forward_dynamics`]); the
/// integral error then grows by `dt·(θ_d,k − θ)`. Row k of the returned
/// `(taumat, thetamat)` (each N×n) is τ_k and the joint angles at the end of step k, as
/// in the reference (which also plots them; this function does not).
///
/// # Errors
/// * [`Error::DimensionMismatch`] when `slist` is not 6×n, `thetalist`/`dthetalist` do not
///   have n entries, `ftipmat` is not N×6, `thetamatd` does not have n columns,
///   `dthetamatd`/`ddthetamatd` are not N×n (N = rows of `thetamatd`), `mlist` or
///   `mtildelist` do not have n+1 frames, `glist` or `gtildelist` do not have n matrices.
/// * [`Error::InvalidArgument`] when the trajectory has no rows, `dt` is not > 0 or
///   `int_res` is not in `[1, 1 000 000]` (bounded work), or an output is too large to
///   allocate.
/// * [`Error::Singular`] when the actual robot's mass matrix is not positive definite
///   along the way (see [`crate::dynamics::forward_dynamics`]).
///
/// # Example
/// ```
/// use approx::assert_relative_eq;
/// use modern_robotics::control::simulate_control;
/// use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};
///
/// // A unit point mass on a prismatic joint along x, perfectly modelled, asked to stay at
/// // x = 0 from x = 0 at rest: the controller commands no force and nothing moves.
/// let g1 = Matrix6::from_diagonal(&Vector6::new(0.0, 0.0, 0.0, 1.0, 1.0, 1.0));
/// let slist = DMatrix::from_column_slice(6, 1, &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
/// let ml = [Matrix4::identity(); 2];
/// let zeros = DMatrix::zeros(3, 1);
/// let (taumat, thetamat) = simulate_control(
///     &DVector::zeros(1), &DVector::zeros(1), &Vector3::zeros(), &DMatrix::zeros(3, 6),
///     &ml, &[g1], &slist, &zeros, &zeros, &zeros, &Vector3::zeros(), &ml, &[g1],
///     20.0, 10.0, 18.0, 0.01, 8,
/// )
/// .unwrap();
/// assert_eq!(taumat.shape(), (3, 1));
/// assert_relative_eq!(thetamat, DMatrix::zeros(3, 1), epsilon = 1e-15);
/// ```
#[doc(alias = "SimulateControl")]
#[allow(clippy::too_many_arguments)]
pub fn simulate_control(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    g: &Vector3<f64>,
    ftipmat: &DMatrix<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &DMatrix<f64>,
    thetamatd: &DMatrix<f64>,
    dthetamatd: &DMatrix<f64>,
    ddthetamatd: &DMatrix<f64>,
    gtilde: &Vector3<f64>,
    mtildelist: &[Matrix4<f64>],
    gtildelist: &[Matrix6<f64>],
    kp: f64,
    ki: f64,
    kd: f64,
    dt: f64,
    int_res: usize,
) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    const F: &str = "SimulateControl";
    let n = check_screw_list(F, "Slist", slist)?;
    check_vec(F, "thetalist", thetalist, n, SLIST_COLUMNS)?;
    check_vec(F, "dthetalist", dthetalist, n, SLIST_COLUMNS)?;
    let rows = crate::checks::trajectory_columns(F, "thetamatd", thetamatd.shape(), n)?;
    let why = format!("thetamatd is {rows}×{n}");
    check_mat(F, "Ftipmat", ftipmat, rows, 6, &why)?;
    check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
    check_mat(F, "dthetamatd", dthetamatd, rows, n, &why)?;
    check_mat(F, "ddthetamatd", ddthetamatd, rows, n, &why)?;
    check_lists(F, "Mtildelist", mtildelist, "Gtildelist", gtildelist, n)?;
    if rows < 1 {
        return Err(Error::invalid(
            F,
            "thetamatd must have at least 1 row (got 0)",
        ));
    }
    check_dt(F, dt)?;
    crate::checks::int_res(F, int_res)?;

    let mut taumat = alloc_matrix(F, "taumat", rows, n)?;
    let mut thetamat = alloc_matrix(F, "thetamat", rows, n)?;
    let robot = Chain::build(mlist, glist, slist.as_slice());
    let model = Chain::build(mtildelist, gtildelist, slist.as_slice());
    let mut work = vec![Work::ZERO; n];
    let h = dt / int_res as f64;
    // Workspace: current state, integral error, desired row, command, accelerations.
    let mut buf = vec![0.0; 9 * n];
    let (theta, rest) = buf.split_at_mut(n);
    let (dtheta, rest) = rest.split_at_mut(n);
    let (eint, rest) = rest.split_at_mut(n);
    let (thd, rest) = rest.split_at_mut(n);
    let (dthd, rest) = rest.split_at_mut(n);
    let (ddthd, rest) = rest.split_at_mut(n);
    let (acc, rest) = rest.split_at_mut(n);
    let (tau, ddtheta) = rest.split_at_mut(n);
    theta.copy_from_slice(thetalist.as_slice());
    dtheta.copy_from_slice(dthetalist.as_slice());
    for k in 0..rows {
        copy_row(thetamatd, k, thd);
        copy_row(dthetamatd, k, dthd);
        copy_row(ddthetamatd, k, ddthd);
        commanded_acceleration(theta, dtheta, eint, thd, dthd, ddthd, kp, ki, kd, acc);
        model.rnea(&mut work, theta, Some(dtheta), Some(acc), gtilde, None, tau);
        let ftip: Vector6<f64> = row6(ftipmat, k);
        for _ in 0..int_res {
            robot
                .aba(F, &mut work, theta, dtheta, tau, g, &ftip, ddtheta)
                .map_err(|e| at_row(e, k))?;
            for j in 0..n {
                theta[j] += h * dtheta[j];
                dtheta[j] += h * ddtheta[j];
            }
        }
        for j in 0..n {
            taumat[(k, j)] = tau[j];
            thetamat[(k, j)] = theta[j];
            eint[j] += dt * (thd[j] - theta[j]);
        }
    }
    Ok((taumat, thetamat))
}

/// The textbook (PascalCase) names of this module's functions, re-exported at the crate root.
#[allow(non_snake_case)]
pub mod textbook {
    pub use super::computed_torque as ComputedTorque;
    pub use super::simulate_control as SimulateControl;
}
