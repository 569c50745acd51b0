//! Inverse kinematics for real arms: joint limits, random restarts and a time budget.
//!
//! [`ikin_space`](crate::ikin_space) and [`ikin_body`](crate::ikin_body) are the textbook's
//! Newton–Raphson iteration (§6.2) exactly as the reference runs it: twenty steps from one
//! guess, no joint limits. From the middle of the joint limits they miss a large share of
//! reachable targets and often answer outside the limits. [`IkSolver`] is what to use on a
//! real arm:
//!
//! * **Damped least squares (Levenberg–Marquardt)** with error-dependent damping
//!   (Sugihara 2011): with the error `e = (ω, p_d − p)` — `ω` the rotation vector of
//!   `R_d Rᵀ` (the rotation that takes the current orientation to the target, Eq. 3.58) and
//!   `p_d − p` the position error, both in the space frame — and the geometric Jacobian
//!   `J` of the tip (the space Jacobian of Eq. 5.11 with each column's linear part moved to
//!   the tip point, `vᵢ + ωᵢ × p`), each step is
//!   `Δθ = Jᵀ (J Jᵀ + λ I)⁻¹ e` with `λ = μ (½‖e‖² + λ₀)`, the 6×6 form of
//!   `(JᵀJ + λI)⁻¹ Jᵀ e`. The damping shrinks with the error, so far from the target the
//!   step is a short gradient-like move and near it a Gauss–Newton step with quadratic
//!   convergence; `λ₀` keeps `J Jᵀ + λI` positive definite at singularities. A step that
//!   does not reduce the error is rejected and `μ` grows tenfold (it shrinks again on
//!   success).
//! * **Joint limits by projection.** After each step every joint is brought into its limits:
//!   a revolute joint whose range spans a full turn is first wrapped by multiples of a turn,
//!   then every joint is clamped into `[lower, upper]`. Iterates, and so the answer, always
//!   lie within the limits.
//! * **Random restarts.** When an attempt stalls (eight steps in a row without a 0.1 %
//!   error reduction, or 100 steps without converging), the next attempt starts from a
//!   joint vector drawn uniformly within the limits (a continuous joint draws from one turn
//!   around zero, a half-bounded one from one turn next to its bound) by a SplitMix64
//!   generator seeded with [`IkOptions::seed`] at the start of every call: the same
//!   inputs, options and seed give the same answer in the same build whenever the iteration
//!   cap, not the clock, ends the search.
//! * **Analytic seeds** ([`IkOptions::analytic_seeds`], off by default). For a 6R arm of a
//!   family [`AnalyticIkSolver`](crate::AnalyticIkSolver) covers, every call starts one
//!   attempt from each analytic solution within the limits (nearest the guess first) after
//!   the attempt from the guess and before any random restart; these attempts are not
//!   counted in [`IkReport::restarts`]. A reachable target then needs no random restart.
//! * **Polish.** Once the tolerance is met, up to three more Gauss–Newton steps (with a
//!   vanishing damping) are taken while they reduce the error, so a converged answer is the
//!   nearby exact solution to far below the tolerance, not merely within it.
//!
//! The tolerance is measured as KDL's `diffRelative` does (and TRAC-IK after it): the
//! position error `R_dᵀ (p − p_d)` and the rotation vector of `R_dᵀ R`, both in the target
//! frame, every one of the six components within [`IkTolerance::Components`] (default
//! `1e-5`, metres and radians). [`IkTolerance::Norms`] is the reference's alternative,
//! `‖ω‖ ≤ eomg` and `‖p − p_d‖ ≤ ev`, on the same error.
//!
//! A body-form chain (`M`, `Blist`) is solved as the space-form chain with
//! `Sᵢ = [Ad_M] Bᵢ` (Eq. 4.16 and `M e^{[B]θ} = e^{[Ad_M B]θ} M`): the same forward
//! kinematics, so the same answers.
//!
//! The solver owns its workspace: [`IkSolver::new`] allocates, [`IkSolver::solve`] does not.

use crate::chain::{self, Axis};
use crate::error::{Error, Result};
use crate::spatial::{bot, log3_parts, norm, top, Rp};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, Vector3, Vector6};
use std::f64::consts::PI;
use std::time::{Duration, Instant};

const TWO_PI: f64 = 2.0 * PI;
/// The bias `λ₀` of the error-dependent damping.
const DAMPING_BIAS: f64 = 1e-6;
/// Steps without a 0.1 % error reduction after which an attempt is abandoned.
const STALL_STEPS: usize = 8;
/// Steps after which an attempt that has not converged is abandoned.
const ATTEMPT_STEPS: usize = 100;
/// Gauss–Newton steps taken after the tolerance is met.
const POLISH_STEPS: usize = 3;
/// How far a target's rotation may be from orthonormal (`‖RᵀR − I‖_F`), and its bottom row
/// from `[0 0 0 1]`, before the target is rejected.
pub const IK_RIGID_TOL: f64 = 1e-6;
/// How often [`IkSolver::solve_interruptible`] calls its `stop` (every this many steps,
/// and at every restart); a power of two.
pub const IK_STOP_POLL_STEPS: usize = 16;
const _: () = assert!(IK_STOP_POLL_STEPS.is_power_of_two());
/// The longest time budget, one day: [`IkOptions::max_time`] is `None` or in
/// `(0, IK_MAX_TIME]`. The bound keeps every deadline representable on every clock (C++'s
/// nanosecond clock overflows past about 9.2e9 s), so no budget ends a solve at once.
pub const IK_MAX_TIME: Duration = Duration::from_secs(86_400);

/// A time budget given in seconds as a double (the C ABI's `max_time_s`, Python's
/// `max_time`) as the solver's `Duration`: `Some` for a number in `(0, 86 400]`, `None` for
/// anything else (NaN, ±∞, ≤ 0, more than [`IK_MAX_TIME`]). A positive budget below one
/// nanosecond, which a `Duration` rounds to zero, is one nanosecond: every positive budget
/// stays a (tiny) budget, as it is in the C++ backend, never an error in one surface only.
pub fn ik_max_time_from_secs(seconds: f64) -> Option<Duration> {
    if seconds > 0.0 && seconds <= IK_MAX_TIME.as_secs_f64() {
        Some(Duration::from_secs_f64(seconds).max(Duration::from_nanos(1)))
    } else {
        None
    }
}

/// Whether the screw axes are given in the space frame (`Slist`, Eq. 4.14) or the
/// end-effector frame (`Blist`, Eq. 4.16).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IkForm {
    /// `T(θ) = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M`.
    Space,
    /// `T(θ) = M e^{[B₁]θ₁} ⋯ e^{[Bₙ]θₙ}`.
    Body,
}

/// When the pose error counts as solved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum IkTolerance {
    /// Every component of the error twist in the target frame (KDL's `diffRelative`:
    /// position error `R_dᵀ(p − p_d)` in metres, rotation vector of `R_dᵀ R` in radians)
    /// within this bound. The default, `1e-5`, is TRAC-IK's.
    Components(f64),
    /// The reference's test on the same error: `‖ω‖ ≤ eomg` and `‖p − p_d‖ ≤ ev`.
    Norms {
        /// Bound on the norm of the rotation error (radians).
        eomg: f64,
        /// Bound on the norm of the position error (metres).
        ev: f64,
    },
}

/// Options of [`IkSolver`]. `IkOptions::default()`: components within `1e-5`, a 5 ms
/// budget, no iteration cap, seed `0x5EED`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkOptions {
    /// When a pose is solved (default `Components(1e-5)`).
    pub tolerance: IkTolerance,
    /// Wall-clock budget of one call (default 5 ms): `None` (no time limit; then
    /// `max_iterations` must be set) or more than zero and at most one day
    /// ([`IK_MAX_TIME`]); `Some(Duration::ZERO)` and more than a day are invalid_argument.
    pub max_time: Option<Duration>,
    /// Cap on the number of steps over all attempts of one call (default `None`: no cap;
    /// `Some(0)` is invalid_argument). With a cap and no time limit the answer is fully
    /// deterministic.
    pub max_iterations: Option<usize>,
    /// Seed of the restart generator (SplitMix64), re-seeded at every call.
    pub seed: u64,
    /// Seed attempts from every analytic solution (docs/SPEC.md §11, "With the numerical
    /// solver"; default false): [`IkSolver::new`] builds the chain's
    /// [`AnalyticIkSolver`](crate::AnalyticIkSolver) (a chain no analytic family covers is
    /// then invalid_argument) and every solve, after the attempt from the guess and before
    /// any random restart, starts one attempt from each analytic solution within the limits,
    /// nearest the guess first.
    pub analytic_seeds: bool,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            tolerance: IkTolerance::Components(1e-5),
            max_time: Some(Duration::from_millis(5)),
            max_iterations: None,
            seed: 0x5EED,
            analytic_seeds: false,
        }
    }
}

/// What one call found. The joint vector itself goes to the caller's buffer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkReport {
    /// The returned θ meets the tolerance.
    pub success: bool,
    /// Steps taken over all attempts (including rejected and polishing steps).
    pub iterations: usize,
    /// Random restarts taken (0: the answer comes from the caller's guess or, with
    /// [`IkOptions::analytic_seeds`], from an analytic seed).
    pub restarts: usize,
    /// The error of the returned θ in the target frame, `[ω; v]` as KDL's `diffRelative`
    /// (rotation vector of `R_dᵀ R`, then `R_dᵀ (p − p_d)`).
    pub error: [f64; 6],
}

impl IkReport {
    /// The largest absolute component of [`IkReport::error`].
    pub fn max_error(&self) -> f64 {
        self.error.iter().fold(0.0, |a, &b| a.max(b.abs()))
    }
}

/// What the limit handling needs of one joint's screw `S = (ω, v)`.
#[derive(Debug, Clone, Copy)]
struct Turn {
    /// `ω ≠ 0`.
    revolute: bool,
    /// A pure rotation by a turn (`2π/‖ω‖`) is the identity: θ may be wrapped by it.
    period: Option<f64>,
}

impl Turn {
    fn of(s: &Vector6<f64>) -> Turn {
        let w = top(s);
        let v = bot(s);
        let nw = norm(w.as_slice());
        let revolute = nw > 0.0;
        let pitch_free = revolute && w.dot(&v).abs() <= 1e-12 * nw * (nw + v.norm());
        Turn {
            revolute,
            period: pitch_free.then_some(TWO_PI / nw),
        }
    }
}

/// The error of pose (R, p) against the target (R_d, p_d) in the target frame, as KDL's
/// `diffRelative(target, current)`: `[rotvec(R_dᵀ R); R_dᵀ (p − p_d)]`, the rotation
/// vector being the crate's one SO(3) logarithm (that of [`crate::matrix_log3`], Eq. 3.58–3.61).
pub fn ik_error_twist(target: &Matrix4<f64>, current: &Matrix4<f64>) -> [f64; 6] {
    let rd = target.fixed_view::<3, 3>(0, 0).into_owned();
    let pd = target.fixed_view::<3, 1>(0, 3).into_owned();
    let r = current.fixed_view::<3, 3>(0, 0).into_owned();
    let p = current.fixed_view::<3, 1>(0, 3).into_owned();
    local_error(&rd, &pd, &r, &p)
}

pub(crate) fn local_error(
    rd: &Matrix3<f64>,
    pd: &Vector3<f64>,
    r: &Matrix3<f64>,
    p: &Vector3<f64>,
) -> [f64; 6] {
    let w = log3_parts(&(rd.transpose() * r)).wt;
    let v = rd.transpose() * (p - pd);
    [w[0], w[1], w[2], v[0], v[1], v[2]]
}

/// Does the error meet the tolerance? NaN never does.
fn within(tol: &IkTolerance, e: &[f64; 6]) -> bool {
    match *tol {
        IkTolerance::Components(t) => e.iter().all(|x| x.abs() <= t),
        IkTolerance::Norms { eomg, ev } => {
            let w = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
            let v = (e[3] * e[3] + e[4] * e[4] + e[5] * e[5]).sqrt();
            w <= eomg && v <= ev
        }
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014): the restart generator.
#[derive(Debug, Clone)]
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1): the top 53 bits.
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// An inverse-kinematics solver for one chain with joint limits; see the
/// [module documentation](self) for the algorithm. Build once, call
/// [`solve`](IkSolver::solve) many times: a call allocates nothing.
#[derive(Debug, Clone)]
#[doc(alias = "IKSolver")]
pub struct IkSolver {
    /// The space-frame screws (a body-form chain's as `[Ad_M] Bᵢ`), prepared for the
    /// chain kernel.
    axes: Vec<Axis>,
    turns: Vec<Turn>,
    /// The home configuration `M`.
    m: Rp,
    lower: Vec<f64>,
    upper: Vec<f64>,
    options: IkOptions,
    // Workspace, one entry per joint.
    /// The tip Jacobian at `theta`, 6×n column-major.
    jac: Vec<f64>,
    /// The Jacobian at `trial` (swapped with `jac` when a step is accepted).
    jac_trial: Vec<f64>,
    theta: Vec<f64>,
    trial: Vec<f64>,
    best: Vec<f64>,
    held: Vec<bool>,
    /// The chain's analytic solver when [`IkOptions::analytic_seeds`] is set.
    analytic: Option<crate::analytic_ik::AnalyticIkSolver>,
    /// Its solutions for the current target (capacity for all of them, so a solve does not
    /// allocate).
    seeds: Vec<crate::analytic_ik::AnalyticIkSolution>,
}

/// The pose and the space-frame error of one joint vector.
pub(crate) struct Eval {
    pub(crate) r: Matrix3<f64>,
    pub(crate) p: Vector3<f64>,
    /// `[rotvec(R_d Rᵀ); p_d − p]`, space frame.
    pub(crate) e: Vector6<f64>,
    /// `½‖e‖²`.
    pub(crate) cost: f64,
}

/// FK and the tip Jacobian of the chain `(axes, m)` at `theta` (into `jacobian`, 6n
/// column-major) and the error against the target `(rd, pd)`. The chain kernel gives the
/// pose and the space Jacobian (Eq. 5.11) in one pass; each column's linear part is then
/// taken at the tip point (`v + ω × p`), the velocity of the point the position error is
/// measured at.
pub(crate) fn eval_tip(
    axes: &[Axis],
    m: &Rp,
    theta: &[f64],
    jacobian: &mut [f64],
    rd: &Matrix3<f64>,
    pd: &Vector3<f64>,
) -> Eval {
    let tip = chain::jacobian_space(axes, theta, jacobian, true).mul(m);
    for c in jacobian.chunks_exact_mut(6) {
        let w = Vector3::new(c[0], c[1], c[2]);
        let v = Vector3::new(c[3], c[4], c[5]) + w.cross(&tip.p);
        c[3..6].copy_from_slice(v.as_slice());
    }
    let w = log3_parts(&(rd * tip.r.transpose())).wt;
    let dp = pd - tip.p;
    let e = Vector6::new(w[0], w[1], w[2], dp[0], dp[1], dp[2]);
    let cost = 0.5 * e.norm_squared();
    Eval {
        r: tip.r,
        p: tip.p,
        e,
        cost,
    }
}

/// `y = (J Jᵀ + λI)⁻¹ e` over the columns of `jacobian` (6n, column-major) not `held`
/// (a fixed-size 6×6 Cholesky for any n); the step is then `Δθᵢ = Jᵢᵀ y`. `None` when the
/// factorisation fails.
pub(crate) fn damped_dual(
    jacobian: &[f64],
    held: &[bool],
    e: &Vector6<f64>,
    lambda: f64,
) -> Option<Vector6<f64>> {
    let mut a = Matrix6::identity() * lambda;
    for (c, &h) in jacobian.chunks_exact(6).zip(held) {
        if !h {
            let c = Vector6::from_column_slice(c);
            a += c * c.transpose();
        }
    }
    a.cholesky().map(|ch| ch.solve(e))
}

/// The damping of a polishing Gauss–Newton step: far below the Jacobian's scale,
/// `1e-12·(‖J‖²_F + 1)`, but large enough for the Cholesky factorisation of `J Jᵀ + λI`
/// when J has fewer than six columns.
pub(crate) fn polish_damping(jacobian: &[f64]) -> f64 {
    1e-12 * (jacobian.iter().map(|x| x * x).sum::<f64>() + 1.0)
}

/// The limit rules of docs/SPEC.md §9: no NaN limit, `lower ≤ upper`, no `lower = +∞` or
/// `upper = −∞` (joints numbered from 0 in the messages).
pub(crate) fn check_limits(function: &'static str, lower: &[f64], upper: &[f64]) -> Result<()> {
    for (i, (&lo, &hi)) in lower.iter().zip(upper).enumerate() {
        if lo.is_nan() || hi.is_nan() {
            return Err(Error::invalid(
                function,
                format!("joint {i}: a limit is NaN"),
            ));
        }
        if lo > hi {
            return Err(Error::invalid(
                function,
                format!("joint {i}: lower = {lo} > upper = {hi}"),
            ));
        }
        if lo == f64::INFINITY || hi == f64::NEG_INFINITY {
            return Err(Error::invalid(
                function,
                format!("joint {i}: limits [{lo}, {hi}] admit no value"),
            ));
        }
    }
    Ok(())
}

pub(crate) fn check_finite(function: &'static str, what: &str, x: &[f64]) -> Result<()> {
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(Error::invalid(
            function,
            format!("{what}[{i}] = {} is not finite", x[i]),
        ));
    }
    Ok(())
}

impl IkSolver {
    /// A solver for the chain `(M, screws)` (`screws` = `Slist` for [`IkForm::Space`],
    /// `Blist` for [`IkForm::Body`], 6×n) with joint limits `lower ≤ θ ≤ upper`
    /// (`-∞`/`+∞` for an unbounded side).
    ///
    /// Errors: `screws` not 6 rows, or `lower`/`upper` not n entries → dimension_mismatch;
    /// a non-finite entry in `M` or the screws, a NaN limit, `lower > upper`, a lower
    /// bound of `+∞` or upper of `-∞`, or bad options (a tolerance that is not a positive
    /// finite number, a time budget of zero or of more than a day, an iteration cap of 0,
    /// neither a time budget nor an iteration cap; with [`IkOptions::analytic_seeds`], a
    /// chain no analytic family covers) → invalid_argument.
    pub fn new(
        form: IkForm,
        m: &Matrix4<f64>,
        screws: &DMatrix<f64>,
        lower: &[f64],
        upper: &[f64],
        options: IkOptions,
    ) -> Result<IkSolver> {
        const F: &str = "IkSolver::new";
        let list = if form == IkForm::Space {
            "Slist"
        } else {
            "Blist"
        };
        let n = crate::checks::check_screw_list(F, list, screws)?;
        for (name, l) in [("lower", lower), ("upper", upper)] {
            crate::checks::entries(F, name, l.len(), n, list, "columns")?;
        }
        check_finite(F, "M", m.as_slice())?;
        check_finite(F, list, screws.as_slice())?;
        check_limits(F, lower, upper)?;
        check_options(F, &options)?;
        let analytic = if options.analytic_seeds {
            Some(analytic_for(F, form, m, screws, lower, upper)?)
        } else {
            None
        };
        let home = Rp::of(m);
        let axes: Vec<Axis> = (0..n)
            .map(|i| {
                let b = screws.fixed_view::<6, 1>(0, i).into_owned();
                Axis::of(if form == IkForm::Body { home.ad(&b) } else { b })
            })
            .collect();
        Ok(IkSolver {
            turns: axes.iter().map(|a| Turn::of(&a.s)).collect(),
            axes,
            m: home,
            lower: lower.to_vec(),
            upper: upper.to_vec(),
            options,
            jac: vec![0.0; 6 * n],
            jac_trial: vec![0.0; 6 * n],
            theta: vec![0.0; n],
            trial: vec![0.0; n],
            best: vec![0.0; n],
            held: vec![false; n],
            analytic,
            seeds: Vec::with_capacity(crate::analytic_ik::ANALYTIC_IK_MAX_SOLUTIONS),
        })
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.axes.len()
    }

    /// The options in force.
    pub fn options(&self) -> &IkOptions {
        &self.options
    }

    /// Replaces the options (same checks as [`IkSolver::new`]; turning
    /// [`IkOptions::analytic_seeds`] on builds the chain's analytic solver, so an uncovered
    /// chain is then invalid_argument and the solver is left unchanged).
    pub fn set_options(&mut self, options: IkOptions) -> Result<()> {
        const F: &str = "IkSolver::set_options";
        check_options(F, &options)?;
        if options.analytic_seeds && self.analytic.is_none() {
            let n = self.axes.len();
            let mut slist = DMatrix::zeros(6, n);
            for (i, a) in self.axes.iter().enumerate() {
                slist.fixed_view_mut::<6, 1>(0, i).copy_from(&a.s);
            }
            self.analytic = Some(analytic_for(
                F,
                IkForm::Space,
                &self.m.matrix(),
                &slist,
                &self.lower,
                &self.upper,
            )?);
        } else if !options.analytic_seeds {
            self.analytic = None;
        }
        self.options = options;
        Ok(())
    }

    /// The lower joint limits.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// The upper joint limits.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Solves `T(θ) = target` from `guess`, writing θ to `theta` (n entries; written on
    /// success and on non-convergence alike, never on an error). θ always lies within the
    /// limits; when no attempt met the tolerance within the budget it is the best joint
    /// vector found (least squared error) and `success` is false.
    ///
    /// Errors: `guess` or `theta` not n entries → dimension_mismatch; a non-finite entry in
    /// `target` or `guess`, a target that is not rigid (`‖RᵀR − I‖_F > 1e-6`, `det R < 0`
    /// or a bottom row other than `[0 0 0 1]` to 1e-6), a guess outside the limits
    /// (rejected, not clamped: the caller decides what a guess outside means) →
    /// invalid_argument.
    pub fn solve(
        &mut self,
        target: &Matrix4<f64>,
        guess: &[f64],
        theta: &mut [f64],
    ) -> Result<IkReport> {
        self.check_solve("IkSolver::solve", target, guess, theta)?;
        let report = self.run(target, guess, &|| false);
        let report = report.expect("never stopped");
        theta.copy_from_slice(&self.best);
        Ok(report)
    }

    /// [`IkSolver::solve`] that can be stopped from outside: `stop` is called every
    /// [`IK_STOP_POLL_STEPS`] steps and at every restart (never during the checks of the
    /// arguments), and when it returns `true` the solve ends at once with `Ok(None)`,
    /// writing nothing to `theta`. While `stop` returns `false` the answer is exactly
    /// [`IkSolver::solve`]'s (the same steps, the same θ and report). Allocates nothing.
    /// This is how a caller ends a long search early (the Python package polls for Ctrl-C
    /// through it); `stop` should be cheap, as it runs inside the search loop.
    ///
    /// Errors: as [`IkSolver::solve`] (checked before the search starts, so an invalid call
    /// is an error even when `stop` would return `true`).
    pub fn solve_interruptible(
        &mut self,
        target: &Matrix4<f64>,
        guess: &[f64],
        theta: &mut [f64],
        stop: &dyn Fn() -> bool,
    ) -> Result<Option<IkReport>> {
        self.check_solve("IkSolver::solve_interruptible", target, guess, theta)?;
        let report = self.run(target, guess, stop);
        if report.is_some() {
            theta.copy_from_slice(&self.best);
        }
        Ok(report)
    }

    /// The shape and domain checks of a solve (see [`IkSolver::solve`]).
    fn check_solve(
        &self,
        function: &'static str,
        target: &Matrix4<f64>,
        guess: &[f64],
        theta: &[f64],
    ) -> Result<()> {
        let n = self.dof();
        if guess.len() != n {
            return Err(Error::dimension(
                function,
                format!(
                    "guess has {} entries but the chain has {n} joints",
                    guess.len()
                ),
            ));
        }
        if theta.len() != n {
            return Err(Error::dimension(
                function,
                format!(
                    "theta has {} entries but the chain has {n} joints",
                    theta.len()
                ),
            ));
        }
        check_finite(function, "T", target.as_slice())?;
        check_finite(function, "guess", guess)?;
        check_rigid(function, target)?;
        for (i, (&g, (&lo, &hi))) in guess
            .iter()
            .zip(self.lower.iter().zip(&self.upper))
            .enumerate()
        {
            if !(g >= lo && g <= hi) {
                return Err(Error::invalid(
                    function,
                    format!("guess[{i}] = {g} is outside the limits [{lo}, {hi}]"),
                ));
            }
        }
        Ok(())
    }

    /// [`IkSolver::solve`] returning θ as a new vector (one allocation).
    pub fn solve_vec(
        &mut self,
        target: &Matrix4<f64>,
        guess: &DVector<f64>,
    ) -> Result<(DVector<f64>, IkReport)> {
        let mut theta = DVector::zeros(self.dof());
        let report = self.solve(target, guess.as_slice(), theta.as_mut_slice())?;
        Ok((theta, report))
    }

    /// FK and the tip Jacobian at `theta` (into `self.jac`) or at `trial` (into
    /// `self.jac_trial`), and the error against the target. The chain kernel gives the
    /// pose and the space Jacobian (Eq. 5.11) in one pass; each column's linear part is
    /// then taken at the tip point (`v + ω × p`), the velocity of the point the position
    /// error is measured at.
    fn eval(&mut self, which: Which, rd: &Matrix3<f64>, pd: &Vector3<f64>) -> Eval {
        let (theta, jacobian) = match which {
            Which::Theta => (&self.theta, &mut self.jac),
            Which::Trial => (&self.trial, &mut self.jac_trial),
        };
        eval_tip(&self.axes, &self.m, theta, jacobian, rd, pd)
    }

    /// One damped step from `self.theta` into `self.trial` (projected into the limits). A
    /// joint that sits at a limit and whose step points outward is held there and its
    /// column left out of the solve (an active set, re-solved at most twice), so the other
    /// joints take up the motion it cannot make.
    fn step(&mut self, e: &Vector6<f64>, lambda: f64) -> bool {
        let n = self.axes.len();
        self.held.iter_mut().for_each(|h| *h = false);
        let mut y = Vector6::zeros();
        for _round in 0..3 {
            y = match damped_dual(&self.jac, &self.held, e, lambda) {
                Some(y) => y,
                None => return false,
            };
            let mut changed = false;
            for i in 0..n {
                if self.held[i] {
                    continue;
                }
                let d = self.column(i).dot(&y);
                let t = self.theta[i];
                if (t >= self.upper[i] && d > 0.0) || (t <= self.lower[i] && d < 0.0) {
                    self.held[i] = true;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        for i in 0..n {
            let d = if self.held[i] {
                0.0
            } else {
                self.column(i).dot(&y)
            };
            self.trial[i] = self.project(i, self.theta[i] + d);
        }
        true
    }

    /// Column `i` of the tip Jacobian at `theta`.
    #[inline]
    fn column(&self, i: usize) -> Vector6<f64> {
        Vector6::from_column_slice(&self.jac[6 * i..6 * i + 6])
    }

    /// Brings θᵢ into the limits: wrap by turns where that lands inside, then clamp.
    #[inline]
    fn project(&self, i: usize, t: f64) -> f64 {
        let (lo, hi) = (self.lower[i], self.upper[i]);
        if !t.is_finite() {
            return t;
        }
        let mut t = t;
        if let Some(turn) = self.turns[i].period {
            if t > hi && lo.is_finite() {
                let k = ((t - lo) / turn).floor();
                let w = t - k * turn;
                if w >= lo && w <= hi {
                    t = w;
                }
            } else if t < lo && hi.is_finite() {
                let k = ((hi - t) / turn).floor();
                let w = t + k * turn;
                if w >= lo && w <= hi {
                    t = w;
                }
            }
        }
        t.clamp(lo, hi)
    }

    fn random_start(&mut self, rng: &mut SplitMix64) {
        for i in 0..self.axes.len() {
            let (lo, hi) = (self.lower[i], self.upper[i]);
            let span = if self.turns[i].revolute {
                self.turns[i].period.unwrap_or(TWO_PI)
            } else {
                2.0
            };
            let (a, b) = match (lo.is_finite(), hi.is_finite()) {
                (true, true) => (lo, hi),
                (true, false) => (lo, lo + span),
                (false, true) => (hi - span, hi),
                (false, false) => (-0.5 * span, 0.5 * span),
            };
            self.theta[i] = (a + (b - a) * rng.uniform()).clamp(lo, hi);
        }
    }

    /// The search; `None` when `stop` ended it.
    fn run(
        &mut self,
        target: &Matrix4<f64>,
        guess: &[f64],
        stop: &dyn Fn() -> bool,
    ) -> Option<IkReport> {
        let start = Instant::now();
        let tol = self.options.tolerance;
        let max_iter = self.options.max_iterations.unwrap_or(usize::MAX);
        // A budget is at most a day (checked with the options), so the deadline is
        // representable; were it not, the search would run without a deadline rather than
        // panic.
        let deadline = self.options.max_time.and_then(|d| start.checked_add(d));
        let rd = target.fixed_view::<3, 3>(0, 0).into_owned();
        let pd = target.fixed_view::<3, 1>(0, 3).into_owned();
        let mut rng = SplitMix64(self.options.seed);

        self.theta.copy_from_slice(guess);
        // The first pose evaluated (the guess) is the best so far whatever its cost: a chain
        // whose every pose overflows (cost +∞) still returns a θ within the limits, never
        // the previous call's.
        let mut best_cost = f64::INFINITY;
        let mut have_best = false;
        let mut best_err = [f64::NAN; 6];
        let mut iterations = 0usize;
        let mut restarts = 0usize;
        // The analytic solutions within the limits, nearest the guess first: one attempt
        // from each after the guess's and before any random restart.
        self.seeds.clear();
        if let Some(a) = &self.analytic {
            let query = crate::analytic_ik::AnalyticIkQuery {
                reference: Some(guess),
                within_limits_only: true,
            };
            if a.solve_into(target, &query, &mut self.seeds).is_err() {
                self.seeds.clear();
            }
        }
        let mut next_seed = 0usize;

        'attempts: loop {
            let mut cur = self.eval(Which::Theta, &rd, &pd);
            let mut mu = 1.0f64;
            let mut stall = 0usize;
            let mut steps = 0usize;
            loop {
                let err = local_error(&rd, &pd, &cur.r, &cur.p);
                if !have_best || cur.cost < best_cost || best_cost.is_nan() {
                    have_best = true;
                    best_cost = cur.cost;
                    best_err = err;
                    self.best.copy_from_slice(&self.theta);
                }
                if within(&tol, &err) {
                    self.polish(&rd, &pd, &mut cur, &mut iterations, max_iter);
                    let err = local_error(&rd, &pd, &cur.r, &cur.p);
                    self.best.copy_from_slice(&self.theta);
                    return Some(IkReport {
                        success: within(&tol, &err),
                        iterations,
                        restarts,
                        error: err,
                    });
                }
                if iterations >= max_iter || deadline.is_some_and(|d| Instant::now() >= d) {
                    break 'attempts;
                }
                if iterations & (IK_STOP_POLL_STEPS - 1) == 0 && stop() {
                    return None;
                }
                if !cur.cost.is_finite() {
                    // No step can start from a pose whose error overflows: the evaluation
                    // counts as a step, so the iteration cap bounds even a chain whose every
                    // pose overflows (without it, restarts would go on for ever).
                    iterations += 1;
                    break;
                }
                if stall >= STALL_STEPS || steps >= ATTEMPT_STEPS {
                    break;
                }
                iterations += 1;
                steps += 1;
                let lambda = mu * (cur.cost + DAMPING_BIAS);
                if !self.step(&cur.e, lambda) {
                    break;
                }
                // The trial's Jacobian is computed with its pose (one pass over the
                // joints); an accepted step then needs no second pass.
                let next = self.eval(Which::Trial, &rd, &pd);
                if next.cost < cur.cost {
                    stall = if next.cost < cur.cost * 0.999 {
                        0
                    } else {
                        stall + 1
                    };
                    std::mem::swap(&mut self.theta, &mut self.trial);
                    std::mem::swap(&mut self.jac, &mut self.jac_trial);
                    cur = next;
                    mu = (mu * 0.1).max(1.0);
                } else {
                    stall += 1;
                    mu *= 10.0;
                }
            }
            if stop() {
                return None;
            }
            if next_seed < self.seeds.len() {
                self.theta.copy_from_slice(&self.seeds[next_seed].theta);
                next_seed += 1;
                continue;
            }
            restarts += 1;
            self.random_start(&mut rng);
        }
        Some(IkReport {
            success: false,
            iterations,
            restarts,
            error: best_err,
        })
    }

    /// Gauss–Newton steps (vanishing damping) while they reduce the error.
    fn polish(
        &mut self,
        rd: &Matrix3<f64>,
        pd: &Vector3<f64>,
        cur: &mut Eval,
        iterations: &mut usize,
        max_iter: usize,
    ) {
        for _ in 0..POLISH_STEPS {
            if *iterations >= max_iter || cur.cost == 0.0 {
                return;
            }
            *iterations += 1;
            if !self.step(&cur.e, polish_damping(&self.jac)) {
                return;
            }
            let next = self.eval(Which::Trial, rd, pd);
            if next.cost >= cur.cost || next.cost.is_nan() {
                return;
            }
            std::mem::swap(&mut self.theta, &mut self.trial);
            std::mem::swap(&mut self.jac, &mut self.jac_trial);
            *cur = next;
        }
    }
}

/// The analytic solver of an [`IkSolver`]'s chain, for [`IkOptions::analytic_seeds`]; its
/// errors (an uncovered chain) as invalid_argument of `function`.
fn analytic_for(
    function: &'static str,
    form: IkForm,
    m: &Matrix4<f64>,
    screws: &DMatrix<f64>,
    lower: &[f64],
    upper: &[f64],
) -> Result<crate::analytic_ik::AnalyticIkSolver> {
    crate::analytic_ik::AnalyticIkSolver::new(
        form,
        m,
        screws,
        lower,
        upper,
        crate::analytic_ik::AnalyticIkOptions::default(),
    )
    .map_err(|e| Error::invalid(function, format!("analytic_seeds: {}", e.message())))
}

#[derive(Clone, Copy)]
enum Which {
    Theta,
    Trial,
}

fn check_options(function: &'static str, o: &IkOptions) -> Result<()> {
    let ok = |x: f64| x.is_finite() && x > 0.0;
    match o.tolerance {
        IkTolerance::Components(t) if !ok(t) => {
            return Err(Error::invalid(
                function,
                format!("tolerance = {t} must be a positive finite number"),
            ))
        }
        IkTolerance::Norms { eomg, ev } if !(ok(eomg) && ok(ev)) => {
            return Err(Error::invalid(
                function,
                format!("eomg = {eomg}, ev = {ev} must be positive finite numbers"),
            ))
        }
        _ => {}
    }
    if let Some(d) = o.max_time {
        if d.is_zero() || d > IK_MAX_TIME {
            return Err(Error::invalid(
                function,
                format!(
                    "max_time = {} s must be a number of seconds in (0, 86400] (use None for no limit)",
                    fmt_secs(d)
                ),
            ));
        }
    }
    if o.max_iterations == Some(0) {
        return Err(Error::invalid(
            function,
            "max_iterations = 0 (use None for no cap)",
        ));
    }
    if o.max_time.is_none() && o.max_iterations.is_none() {
        return Err(Error::invalid(
            function,
            "neither a time budget nor an iteration cap: the search would not end",
        ));
    }
    Ok(())
}

/// A duration in seconds as C's `%g` prints it (six significant digits), for messages.
fn fmt_secs(d: Duration) -> String {
    crate::checks::fmt_g(d.as_secs_f64())
}

pub(crate) fn check_rigid(function: &'static str, t: &Matrix4<f64>) -> Result<()> {
    let r = t.fixed_view::<3, 3>(0, 0).into_owned();
    let off = (r.transpose() * r - Matrix3::identity()).norm();
    let bottom =
        (t[(3, 0)].abs() + t[(3, 1)].abs() + t[(3, 2)].abs() + (t[(3, 3)] - 1.0).abs()).max(0.0);
    if !(off <= IK_RIGID_TOL && bottom <= IK_RIGID_TOL && r.determinant() > 0.0) {
        return Err(Error::invalid(
            function,
            format!(
                "T is not a rigid transform (‖RᵀR − I‖ = {off:e}, det R = {}, bottom row off by {bottom:e})",
                r.determinant()
            ),
        ));
    }
    Ok(())
}

/// One-shot solve in the space form (builds an [`IkSolver`], so it allocates): the joint
/// vector and the report. The textbook-style name is `IKinSpaceLimited`.
#[doc(alias = "IKinSpaceLimited")]
#[allow(clippy::too_many_arguments)]
pub fn ikin_space_limited(
    slist: &DMatrix<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
    thetalist0: &DVector<f64>,
    lower: &[f64],
    upper: &[f64],
    options: IkOptions,
) -> Result<(DVector<f64>, IkReport)> {
    IkSolver::new(IkForm::Space, m, slist, lower, upper, options)?.solve_vec(t, thetalist0)
}

/// One-shot solve in the body form; see [`ikin_space_limited`]. Textbook-style name
/// `IKinBodyLimited`.
#[doc(alias = "IKinBodyLimited")]
#[allow(clippy::too_many_arguments)]
pub fn ikin_body_limited(
    blist: &DMatrix<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
    thetalist0: &DVector<f64>,
    lower: &[f64],
    upper: &[f64],
    options: IkOptions,
) -> Result<(DVector<f64>, IkReport)> {
    IkSolver::new(IkForm::Body, m, blist, lower, upper, options)?.solve_vec(t, thetalist0)
}

/// Textbook-style names of the limited solvers.
pub mod textbook {
    pub use super::ikin_body_limited as IKinBodyLimited;
    pub use super::ikin_space_limited as IKinSpaceLimited;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The error twist of a pose against the identity is the pose's exponential
    /// coordinates, near 0, near π and in between.
    #[test]
    fn error_twist_round_trip() {
        for &(x, y, z) in &[
            (0.3, -0.2, 0.1),
            (0.0, 0.0, 3.1),
            (2.0, -1.5, 1.0),
            (1e-9, 0.0, 0.0),
        ] {
            let w = Vector3::new(x, y, z);
            let t = crate::spatial::Screw::of(&[x, y, z, 0.0, 0.0, 0.0])
                .exp(1.0)
                .matrix();
            let e = ik_error_twist(&Matrix4::identity(), &t);
            let back = Vector3::new(e[0], e[1], e[2]);
            assert!((back - w).norm() < 1e-12, "{w:?} -> {back:?}");
            assert_eq!(&e[3..], &[0.0; 3]);
        }
    }

    #[test]
    fn splitmix_is_the_published_sequence() {
        // SplitMix64 seeded with 0 (Vigna's reference implementation).
        let mut g = SplitMix64(0);
        assert_eq!(g.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(g.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    }
}
