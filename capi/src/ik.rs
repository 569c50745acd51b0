//! The robust inverse-kinematics solver (`modern_robotics::IkSolver`) through the C ABI:
//! joint limits, seeded random restarts, a time budget and/or an iteration cap (the
//! algorithm is described in docs/SPEC.md, "Robust inverse kinematics").
//!
//! `mr_ik_options_default` fills the options; `mr_ik_solver_new` prepares a chain with its
//! limits once (it allocates the workspace); `mr_ik_solve` solves one target without
//! allocating; `mr_ik_solver_free` releases the handle. A handle owns a workspace: one
//! handle must not be used by two threads at once. Outputs are written only on
//! `MR_STATUS_OK`; a target that is not reached within the budget is not an error (the
//! result's `success` is false and θ is the best joint vector found, within the limits).

use modern_robotics::fmt_g;
use modern_robotics::ik_robust::ik_max_time_from_secs;
use modern_robotics::{Error, IkForm, IkOptions, IkReport, IkSolver, IkTolerance};
use std::os::raw::{c_uint, c_ulonglong};

use nalgebra::{DMatrix, DVector, Matrix4};

use crate::boundary::{call, mr_status, Fail};
use crate::buffers::{dmat, dvec, mat4, Out, Scalar};
use crate::handles;

/// `form` of [`mr_ik_solver_new`]: the screw axes are Slist (space frame, Eq. 4.14).
pub const MR_IK_FORM_SPACE: c_uint = 0;
/// `form` of [`mr_ik_solver_new`]: the screw axes are Blist (end-effector frame, Eq. 4.16).
pub const MR_IK_FORM_BODY: c_uint = 1;

/// The `form` argument of a solver's constructor (`function`): `MR_IK_FORM_SPACE` or
/// `MR_IK_FORM_BODY`, anything else invalid_argument.
pub(crate) fn ik_form(function: &'static str, form: c_uint) -> Result<IkForm, Fail> {
    match form {
        MR_IK_FORM_SPACE => Ok(IkForm::Space),
        MR_IK_FORM_BODY => Ok(IkForm::Body),
        f => Err(Fail::Core(Error::invalid(
            function,
            format!("form = {f} is not MR_IK_FORM_SPACE (0) or MR_IK_FORM_BODY (1)"),
        ))),
    }
}

/// A solver's chain as its constructor reads it: M, the screws, the lower and upper limits.
pub(crate) type Chain = (Matrix4<f64>, DMatrix<f64>, DVector<f64>, DVector<f64>);

/// The chain a solver's constructor reads, in this order: M (16 doubles), the screws
/// (`screws_rows × screws_cols`) and the two limit vectors.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0).
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn chain_inputs(
    m: *const f64,
    screws: *const f64,
    screws_rows: usize,
    screws_cols: usize,
    lower: *const f64,
    lower_len: usize,
    upper: *const f64,
    upper_len: usize,
) -> Result<Chain, Fail> {
    // SAFETY: each pointer refers to the stated number of doubles (the caller's contract).
    unsafe {
        Ok((
            mat4(m, "M")?,
            dmat(screws, screws_rows, screws_cols, "screws")?,
            dvec(lower, lower_len, "lower")?,
            dvec(upper, upper_len, "upper")?,
        ))
    }
}
/// `tolerance_kind`: every component of the error twist (KDL's `diffRelative`: rotation
/// vector of R_dᵀR and R_dᵀ(p − p_d), in the target frame) within `tolerance`.
pub const MR_IK_TOLERANCE_COMPONENTS: c_uint = 0;
/// `tolerance_kind`: the reference's test on the same error, ‖ω‖ ≤ eomg and ‖v‖ ≤ ev.
pub const MR_IK_TOLERANCE_NORMS: c_uint = 1;

/// Options of the solver. Fill with [`mr_ik_options_default`], then change fields;
/// `struct_size` must stay `sizeof(mr_ik_options)` (it lets later versions add fields: the
/// size of an older version is accepted too, its missing fields taking their defaults).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
#[allow(non_camel_case_types)]
pub struct mr_ik_options {
    /// `sizeof(mr_ik_options)`, set by `mr_ik_options_default`.
    pub struct_size: usize,
    /// `MR_IK_TOLERANCE_COMPONENTS` (default) or `MR_IK_TOLERANCE_NORMS`.
    pub tolerance_kind: c_uint,
    /// Bound on every error component (default 1e-5; metres and radians).
    pub tolerance: f64,
    /// Bound on ‖ω‖ for `MR_IK_TOLERANCE_NORMS` (default 1e-5 rad).
    pub eomg: f64,
    /// Bound on ‖v‖ for `MR_IK_TOLERANCE_NORMS` (default 1e-5 m).
    pub ev: f64,
    /// Wall-clock budget of one solve in seconds (default 0.005): 0 means no time limit
    /// (the C spelling of a null budget: the struct has no null for a number), otherwise a
    /// number of seconds in (0, 86400] (one day). NaN, ±INFINITY, a negative value or more
    /// than a day is `MR_STATUS_INVALID_ARGUMENT` from `mr_ik_solver_new`.
    pub max_time_s: f64,
    /// Cap on the steps of one solve (default 0: no cap, the C spelling of a null cap). With
    /// a cap and no time limit the answer is deterministic. `max_time_s` and
    /// `max_iterations` both 0 (no limit at all) is `MR_STATUS_INVALID_ARGUMENT`.
    pub max_iterations: c_ulonglong,
    /// Seed of the restart generator (SplitMix64, re-seeded at every solve; default 0x5EED).
    pub seed: c_ulonglong,
    /// Seed attempts from every analytic solution (docs/SPEC.md §11, "With the numerical
    /// solver"; default false): `mr_ik_solver_new` builds the chain's analytic solver (a
    /// chain no analytic family covers is then `MR_STATUS_INVALID_ARGUMENT`) and every
    /// solve, after the attempt from the guess and before any random restart, starts an
    /// attempt from each analytic solution within the limits, nearest the guess first.
    /// Added after the first release: a caller built against the header without it (its
    /// `struct_size`) is still accepted, with `analytic_seeds` false.
    pub analytic_seeds: bool,
}

/// `sizeof(mr_ik_options)` before `analytic_seeds` was added: a caller built against that
/// header (`struct_size` = this) is still accepted, without analytic seeds.
const IK_OPTIONS_V1_SIZE: usize = std::mem::offset_of!(mr_ik_options, analytic_seeds);

/// What one solve found (θ goes to the caller's buffer).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
#[allow(non_camel_case_types)]
pub struct mr_ik_result {
    /// The returned θ meets the tolerance.
    pub success: bool,
    /// Steps taken over all attempts.
    pub iterations: c_ulonglong,
    /// Random restarts taken (0: the answer comes from the caller's guess).
    pub restarts: c_ulonglong,
    /// The error of the returned θ in the target frame: rotation vector of R_dᵀR, then
    /// R_dᵀ(p − p_d).
    pub error: [f64; 6],
}

/// An opaque prepared chain with its limits and workspace. Created by
/// [`mr_ik_solver_new`] (or copied by [`mr_ik_solver_clone`]), released by
/// [`mr_ik_solver_free`].
#[allow(non_camel_case_types)]
#[derive(Clone)]
pub struct mr_ik_solver {
    solver: IkSolver,
    guess: Vec<f64>,
    theta: Vec<f64>,
}

fn defaults() -> mr_ik_options {
    let d = IkOptions::default();
    mr_ik_options {
        struct_size: std::mem::size_of::<mr_ik_options>(),
        tolerance_kind: MR_IK_TOLERANCE_COMPONENTS,
        tolerance: 1e-5,
        eomg: 1e-5,
        ev: 1e-5,
        max_time_s: d.max_time.map_or(0.0, |t| t.as_secs_f64()),
        max_iterations: 0,
        seed: d.seed,
        analytic_seeds: d.analytic_seeds,
    }
}

/// Reads a caller's `mr_ik_options`, of the current size or of the size before
/// `analytic_seeds` (whose fields it then leaves at their defaults); any other
/// `struct_size` is `MR_STATUS_INVALID_ARGUMENT`. The size is read first, alone, so an older,
/// smaller struct is never read past its end.
///
/// # Safety
///
/// `o` must be non-null and point to a readable `mr_ik_options` of (at least) the size its
/// `struct_size` states.
unsafe fn read_options(
    function: &'static str,
    o: *const mr_ik_options,
) -> Result<mr_ik_options, Fail> {
    // SAFETY: non-null and readable for at least its first field (caller's contract).
    let size = unsafe { std::ptr::addr_of!((*o).struct_size).read_unaligned() };
    if size == std::mem::size_of::<mr_ik_options>() {
        // SAFETY: a whole mr_ik_options (its size says so; caller's contract).
        return Ok(unsafe { o.read_unaligned() });
    }
    if size != IK_OPTIONS_V1_SIZE {
        return Err(Fail::Core(Error::invalid(
            function,
            format!(
                "options.struct_size = {} but sizeof(mr_ik_options) = {} (fill it with mr_ik_options_default)",
                size,
                std::mem::size_of::<mr_ik_options>()
            ),
        )));
    }
    // SAFETY: the caller's struct holds the fields before `analytic_seeds` (its size says
    // so); the later fields keep their defaults.
    unsafe {
        Ok(mr_ik_options {
            struct_size: size,
            tolerance_kind: std::ptr::addr_of!((*o).tolerance_kind).read_unaligned(),
            tolerance: std::ptr::addr_of!((*o).tolerance).read_unaligned(),
            eomg: std::ptr::addr_of!((*o).eomg).read_unaligned(),
            ev: std::ptr::addr_of!((*o).ev).read_unaligned(),
            max_time_s: std::ptr::addr_of!((*o).max_time_s).read_unaligned(),
            max_iterations: std::ptr::addr_of!((*o).max_iterations).read_unaligned(),
            seed: std::ptr::addr_of!((*o).seed).read_unaligned(),
            analytic_seeds: false,
        })
    }
}

fn convert(function: &'static str, o: &mr_ik_options) -> Result<IkOptions, Fail> {
    let bad = |m: String| Fail::Core(Error::invalid(function, m));
    let tolerance = match o.tolerance_kind {
        MR_IK_TOLERANCE_COMPONENTS => IkTolerance::Components(o.tolerance),
        MR_IK_TOLERANCE_NORMS => IkTolerance::Norms {
            eomg: o.eomg,
            ev: o.ev,
        },
        k => return Err(bad(format!("options.tolerance_kind = {k} is not 0 or 1"))),
    };
    // 0 is "no limit" (the C spelling of a null budget); otherwise seconds in (0, 1 day].
    // The bound is checked on the double, before any conversion, so nothing here panics.
    let max_time = if o.max_time_s == 0.0 {
        None
    } else {
        ik_max_time_from_secs(o.max_time_s)
    };
    if o.max_time_s != 0.0 && max_time.is_none() {
        return Err(bad(format!(
            "options.max_time_s = {} must be a number of seconds in (0, 86400], or 0 for no limit",
            fmt_g(o.max_time_s)
        )));
    }
    Ok(IkOptions {
        tolerance,
        max_time,
        max_iterations: (o.max_iterations > 0)
            .then(|| usize::try_from(o.max_iterations).unwrap_or(usize::MAX)),
        seed: o.seed,
        analytic_seeds: o.analytic_seeds,
    })
}

/// Fills `options_out` with the defaults: components within 1e-5, a 5 ms budget, no
/// iteration cap, seed 0x5EED, no analytic seeds.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `options_out` must be null or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_ik_options_default(options_out: *mut mr_ik_options) -> mr_status {
    call("IkSolver", || {
        let out = Scalar::new(options_out, "options_out")?;
        // SAFETY: non-null and writable (caller's contract).
        unsafe { out.write(defaults()) };
        Ok(())
    })
}

/// Prepares the chain `(M, screws)` with joint limits `lower ≤ θ ≤ upper` (±INFINITY for
/// an unbounded side) for many solves.
///
/// - `form`: `MR_IK_FORM_SPACE` (screws = Slist) or `MR_IK_FORM_BODY` (screws = Blist);
///   `m`: M, 16 doubles; `screws`, `screws_rows`, `screws_cols`: 6×n;
///   `lower`/`lower_len`, `upper`/`upper_len`: n limits each; `options`: from
///   `mr_ik_options_default` (NULL: the defaults).
/// - `solver_out`: receives the new handle (release it with `mr_ik_solver_free`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` (screws
/// not 6 rows, limits not n entries); `MR_STATUS_INVALID_ARGUMENT` (form not 0/1, a
/// non-finite M or screw, a NaN limit, lower > upper, bad options: `struct_size` not
/// `sizeof(mr_ik_options)` (nor that of the struct before `analytic_seeds`), a tolerance
/// that is not a positive finite number, `max_time_s` NaN, infinite, negative or more than
/// 86400, neither a time budget nor an iteration cap; with `analytic_seeds`, a chain no
/// analytic family covers).
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0, and for `options`); `solver_out` must be writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_ik_solver_new(
    form: c_uint,
    m: *const f64,
    screws: *const f64,
    screws_rows: usize,
    screws_cols: usize,
    lower: *const f64,
    lower_len: usize,
    upper: *const f64,
    upper_len: usize,
    options: *const mr_ik_options,
    solver_out: *mut *mut mr_ik_solver,
) -> mr_status {
    const F: &str = "IkSolver";
    call(F, || {
        let out = Scalar::new(solver_out, "solver_out")?;
        // SAFETY: each pointer refers to the stated number of doubles (caller's contract).
        let (m, s, lo, hi) = unsafe {
            chain_inputs(
                m,
                screws,
                screws_rows,
                screws_cols,
                lower,
                lower_len,
                upper,
                upper_len,
            )
        }?;
        let opts = if options.is_null() {
            IkOptions::default()
        } else {
            // SAFETY: a readable mr_ik_options of its stated size (caller's contract).
            convert(F, &unsafe { read_options(F, options) }?)?
        };
        let form = ik_form(F, form)?;
        let solver = IkSolver::new(form, &m, &s, lo.as_slice(), hi.as_slice(), opts)?;
        let n = solver.dof();
        let h = mr_ik_solver {
            solver,
            guess: vec![0.0; n],
            theta: vec![0.0; n],
        };
        // SAFETY: non-null and writable (caller's contract).
        unsafe { handles::put(&out, h) };
        Ok(())
    })
}

/// A new handle for the same chain, limits and options as `solver`, with a workspace of its
/// own, into `clone_out`: it answers every `mr_ik_solve` exactly as `solver` would (the
/// restart generator is re-seeded at every solve, so no state carries over), and may be
/// used by another thread while `solver` is in use. Release it with `mr_ik_solver_free`.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER` (`solver` or `clone_out` NULL);
/// `clone_out` is written only on success.
///
/// # Safety
///
/// `solver` must be null or a live handle not being used by `mr_ik_solve` on another
/// thread at the same time; `clone_out` must be null or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_ik_solver_clone(
    solver: *const mr_ik_solver,
    clone_out: *mut *mut mr_ik_solver,
) -> mr_status {
    // SAFETY: null or a live handle, `clone_out` null or writable (caller's contract).
    unsafe { handles::clone_into("IkSolver", solver, "solver", clone_out) }
}

/// Releases a handle from `mr_ik_solver_new` or `mr_ik_solver_clone` (NULL is accepted and
/// ignored).
///
/// # Safety
///
/// `solver` must be null or a live handle, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn mr_ik_solver_free(solver: *mut mr_ik_solver) {
    // SAFETY: null or a live handle from `mr_ik_solver_new` (caller's contract).
    unsafe { handles::free(solver) }
}

/// The number of joints n of `solver`, into `n_out`.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `solver` must be null or a live handle; `n_out` must be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_ik_solver_dof(
    solver: *const mr_ik_solver,
    n_out: *mut usize,
) -> mr_status {
    let dof = |h: &mr_ik_solver| h.solver.dof();
    // SAFETY: null or a live handle, `n_out` null or writable (caller's contract).
    unsafe { handles::query("IkSolver", solver, "solver", n_out, "n_out", dof) }
}

/// Solves `T(θ) = t` from `guess`: θ into `theta_out` (capacity `theta_cap` ≥ n), the
/// report into `result_out`. Allocates nothing.
///
/// - `t`: the target, 16 doubles (column-major 4×4); `guess`/`guess_len`: n joint values
///   within the limits (a guess outside them is rejected, not clamped).
///
/// Returns `MR_STATUS_OK` (also when the target was not reached: see
/// `result_out->success`); `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH` (guess
/// not n entries); `MR_STATUS_BUFFER_TOO_SMALL` (`theta_cap < n`);
/// `MR_STATUS_INVALID_ARGUMENT` (a non-finite target or guess, a target that is not rigid,
/// a guess outside the limits). Nothing is written unless `MR_STATUS_OK`.
///
/// # Safety
///
/// `solver` must be a live handle not used concurrently; `t` 16 readable doubles; `guess`
/// `guess_len` readable doubles; `theta_out` `theta_cap` writable doubles; `result_out`
/// writable.
#[no_mangle]
pub unsafe extern "C" fn mr_ik_solve(
    solver: *mut mr_ik_solver,
    t: *const f64,
    guess: *const f64,
    guess_len: usize,
    theta_out: *mut f64,
    theta_cap: usize,
    result_out: *mut mr_ik_result,
) -> mr_status {
    call("IkSolver", || {
        // SAFETY: null or a live handle (caller's contract).
        let h = unsafe { handles::get_mut(solver, "solver") }?;
        let n = h.solver.dof();
        // SAFETY: 16 readable doubles.
        let target = unsafe { mat4(t, "T") }?;
        if guess_len != n {
            return Err(Fail::Core(Error::dimension(
                "IkSolver",
                format!("guess has {guess_len} entries but the chain has {n} joints"),
            )));
        }
        if n > 0 {
            if guess.is_null() {
                return Err(Fail::Null {
                    arg: "guess",
                    len: n,
                });
            }
            // SAFETY: n readable doubles; the handle's buffer does not overlap them.
            unsafe { std::ptr::copy_nonoverlapping(guess, h.guess.as_mut_ptr(), n) };
        }
        let out = Out::sized(theta_out, theta_cap, "theta_out")?;
        out.fits(n)?;
        let res = Scalar::new(result_out, "result_out")?;
        // Two outputs that overlap are refused (nothing written).
        let (a0, a1) = (theta_out as usize, theta_out as usize + n * 8);
        let (b0, b1) = (
            result_out as usize,
            result_out as usize + std::mem::size_of::<mr_ik_result>(),
        );
        if n > 0 && a0 < b1 && b0 < a1 {
            return Err(Fail::Core(Error::invalid(
                "IkSolver",
                "theta_out and result_out overlap",
            )));
        }
        let report: IkReport = h.solver.solve(&target, &h.guess, &mut h.theta)?;
        // SAFETY: `fits(n)` succeeded; the buffers are writable (caller's contract).
        unsafe {
            out.write(&h.theta);
            res.write(mr_ik_result {
                success: report.success,
                iterations: report.iterations as c_ulonglong,
                restarts: report.restarts as c_ulonglong,
                error: report.error,
            });
        }
        Ok(())
    })
}
