//! Every IK solution of a 6R arm, analytically (`modern_robotics::AnalyticIkSolver`,
//! docs/SPEC.md §11; *Modern Robotics* §6.1), and the Paden–Kahan subproblems it is built
//! from, through the C ABI.
//!
//! - `mr_subproblem1` … `mr_subproblem4` solve one subproblem into a small struct
//!   (`mr_subproblem_solutions`, `mr_subproblem2_solutions`): at most two solutions.
//! - `mr_analytic_ik_solver_new` (or `mr_robot_analytic_ik_solver`) detects the chain's
//!   family once; `mr_analytic_ik_solve` returns every solution (at most 8, so a capacity
//!   of 8 always suffices) with its flags; `mr_analytic_ik_solver_clone` /
//!   `mr_analytic_ik_solver_free` copy and release the handle.
//!
//! A handle is immutable after construction: `mr_analytic_ik_solve` takes it `const` and
//! may be called by many threads on one handle at once (each thread solves into a
//! workspace of its own, reserved once per thread for 8 solutions, so a solve allocates
//! nothing after a thread's first). Outputs are written only on `MR_STATUS_OK`.

use std::cell::RefCell;
use std::os::raw::c_uint;

use modern_robotics::{
    subproblem1, subproblem2, subproblem3, subproblem4, AnalyticIkOptions, AnalyticIkQuery,
    AnalyticIkSolution, AnalyticIkSolver, Error, IkFamily, Subproblem2Solutions,
    SubproblemSolutions,
};

use nalgebra::Vector3;

use crate::boundary::{call, mr_status, Fail};
use crate::buffers::{mat4, vec3, Scalar};
use crate::checks::{disjoint, Region};
use crate::handles;
use crate::ik::{chain_inputs, ik_form};
use crate::robot::mr_robot;

/// The most solutions one solve returns (docs/SPEC.md §11.3: 2 × 2 × 2 branches): a
/// capacity of this many always suffices.
pub const MR_AIK_MAX_SOLUTIONS: usize = 8;

/// Family of [`mr_analytic_ik_solver_family`]: a spherical wrist (joints 4–6 meet in a
/// point) and joints 2 ∥ 3 (KUKA, ABB, Fanuc); Rust `IkFamily::SphericalWristTwoParallel`,
/// name `"spherical_wrist_two_parallel"`.
pub const MR_IK_FAMILY_SPHERICAL_WRIST_TWO_PARALLEL: c_uint = 0;
/// Family: a spherical wrist and joints 1–2 intersecting (PUMA type); name
/// `"spherical_wrist_two_intersecting"`.
pub const MR_IK_FAMILY_SPHERICAL_WRIST_TWO_INTERSECTING: c_uint = 1;
/// Family: joints 2 ∥ 3 ∥ 4 and 5–6 intersecting (the UR family); name
/// `"three_parallel_two_intersecting"`.
pub const MR_IK_FAMILY_THREE_PARALLEL_TWO_INTERSECTING: c_uint = 2;

/// Flag of a solution (`flags_out` of [`mr_analytic_ik_solve`]): FK(θ) meets the target
/// within `1e-9·s` (every component of the error twist, docs/SPEC.md §11.3 step 2); without
/// it the solution is a least-squares answer (an unreachable target).
pub const MR_AIK_EXACT: c_uint = 1;
/// Flag: a free angle (a wrist singularity): a continuum of solutions, this one its
/// representative (the reference's value of the free joint, else 0).
pub const MR_AIK_CONTINUUM: c_uint = 2;
/// Flag: every joint lies within its limits (after wrapping by whole turns).
pub const MR_AIK_WITHIN_LIMITS: c_uint = 4;

/// The solutions of a one-angle subproblem (1, 3 or 4): `count` (0, 1 or 2) angles in
/// `theta[0..count]`, each in (−π, π] (the unused entries are 0).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
#[allow(non_camel_case_types)]
pub struct mr_subproblem_solutions {
    /// The angles, `theta[0..count]`.
    pub theta: [f64; 2],
    /// How many angles (0, 1 or 2).
    pub count: usize,
    /// Every returned angle satisfies the equation within `1e-9·s` (else the one angle is
    /// the least-squares answer).
    pub exact: bool,
    /// Every θ solves the equation (p or the target on the axis, …); `theta[0]` = 0 stands
    /// for them.
    pub continuum: bool,
}

/// The solutions of subproblem 2: `count` (0, 1 or 2) pairs `(theta1[k], theta2[k])`, each
/// angle in (−π, π] (the unused entries are 0).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
#[allow(non_camel_case_types)]
pub struct mr_subproblem2_solutions {
    /// θ₁ of each pair (the rotation about `omega1`, applied second).
    pub theta1: [f64; 2],
    /// θ₂ of each pair (the rotation about `omega2`, applied first).
    pub theta2: [f64; 2],
    /// How many pairs (0, 1 or 2).
    pub count: usize,
    /// Every returned pair satisfies the equation within `1e-9·s`.
    pub exact: bool,
    /// One of the two angles is free (a continuum of solutions); 0 stands for it.
    pub continuum: bool,
}

impl From<SubproblemSolutions> for mr_subproblem_solutions {
    fn from(s: SubproblemSolutions) -> Self {
        let mut theta = [0.0; 2];
        let a = s.angles();
        theta[..a.len()].copy_from_slice(a);
        mr_subproblem_solutions {
            theta,
            count: a.len(),
            exact: s.is_exact(),
            continuum: s.is_continuum(),
        }
    }
}

impl From<Subproblem2Solutions> for mr_subproblem2_solutions {
    fn from(s: Subproblem2Solutions) -> Self {
        let (mut theta1, mut theta2) = ([0.0; 2], [0.0; 2]);
        for (k, pair) in s.pairs().iter().enumerate() {
            theta1[k] = pair[0];
            theta2[k] = pair[1];
        }
        mr_subproblem2_solutions {
            theta1,
            theta2,
            count: s.len(),
            exact: s.is_exact(),
            continuum: s.is_continuum(),
        }
    }
}

/// The body of `mr_subproblem1` … `mr_subproblem4` (`function`): reads the 3-vectors
/// `inputs` in order (NULL is `MR_STATUS_NULL_POINTER` naming it), checks `out`, solves and
/// writes `*out` only on success.
///
/// # Safety
///
/// Each input must be NULL or point to 3 readable doubles; `out` NULL or writable.
unsafe fn subproblem<const N: usize, S, C: Copy + From<S>>(
    function: &'static str,
    inputs: [(*const f64, &'static str); N],
    out: *mut C,
    solve: impl FnOnce([Vector3<f64>; N]) -> modern_robotics::Result<S>,
) -> mr_status {
    call(function, || {
        let mut v = [Vector3::zeros(); N];
        for (x, &(p, arg)) in v.iter_mut().zip(&inputs) {
            // SAFETY: 3 readable doubles (the caller's contract, forwarded).
            *x = unsafe { vec3(p, arg) }?;
        }
        let out = Scalar::new(out, "out")?;
        let s = solve(v)?;
        // SAFETY: non-null and writable (the caller's contract, forwarded).
        unsafe { out.write(s.into()) };
        Ok(())
    })
}

/// Subproblem 1 (docs/SPEC.md §11.2; *Modern Robotics* §6.1): θ with
/// `Rot(ω,q,θ)p = target`, the rotation of `p` by θ about the axis through `q` along
/// `omega` (normalised; need not be unit). One angle: the exact one when it exists, else
/// the least-squares one (`exact` false); `continuum` when `p` or `target` lies on the axis
/// (θ = 0 returned).
///
/// - `omega`, `q`, `p`, `target`: 3 doubles each; `out`: the solutions.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` (a
/// non-finite input, a zero `omega`). `*out` is written only on success.
///
/// # Safety
///
/// `omega`, `q`, `p`, `target` must each be NULL or point to 3 readable doubles; `out`
/// must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_subproblem1(
    omega: *const f64,
    q: *const f64,
    p: *const f64,
    target: *const f64,
    out: *mut mr_subproblem_solutions,
) -> mr_status {
    let inputs = [(omega, "omega"), (q, "q"), (p, "p"), (target, "target")];
    // SAFETY: 3 readable doubles each, `out` writable (caller's contract).
    unsafe {
        subproblem("Subproblem1", inputs, out, |[w, q, p, t]| {
            subproblem1(&w, &q, &p, &t)
        })
    }
}

/// Subproblem 2 (docs/SPEC.md §11.2): `(θ₁, θ₂)` with
/// `Rot(ω₁,q,θ₁)Rot(ω₂,q,θ₂)p = target`, both axes through `q` (not parallel): 0 (the
/// least-squares pair is then returned as one pair, `exact` false), 1 or 2 pairs.
///
/// - `omega1`, `omega2`, `q`, `p`, `target`: 3 doubles each; `out`: the pairs.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` (a
/// non-finite input, a zero axis, parallel axes). `*out` is written only on success.
///
/// # Safety
///
/// Each input must be NULL or point to 3 readable doubles; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_subproblem2(
    omega1: *const f64,
    omega2: *const f64,
    q: *const f64,
    p: *const f64,
    target: *const f64,
    out: *mut mr_subproblem2_solutions,
) -> mr_status {
    let inputs = [
        (omega1, "omega1"),
        (omega2, "omega2"),
        (q, "q"),
        (p, "p"),
        (target, "target"),
    ];
    // SAFETY: 3 readable doubles each, `out` writable (caller's contract).
    unsafe {
        subproblem("Subproblem2", inputs, out, |[w1, w2, q, p, t]| {
            subproblem2(&w1, &w2, &q, &p, &t)
        })
    }
}

/// Subproblem 3 (docs/SPEC.md §11.2): θ with `‖Rot(ω,q,θ)p − target‖ = δ`: 0–2 angles (the
/// least-squares one, minimising `|‖Rot p − target‖ − δ|`, when none is exact).
///
/// - `omega`, `q`, `p`, `target`: 3 doubles each; `delta` ≥ 0; `out`: the solutions.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` (a
/// non-finite input, a zero `omega`, `delta` < 0). `*out` is written only on success.
///
/// # Safety
///
/// Each vector must be NULL or point to 3 readable doubles; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_subproblem3(
    omega: *const f64,
    q: *const f64,
    p: *const f64,
    target: *const f64,
    delta: f64,
    out: *mut mr_subproblem_solutions,
) -> mr_status {
    let inputs = [(omega, "omega"), (q, "q"), (p, "p"), (target, "target")];
    // SAFETY: 3 readable doubles each, `out` writable (caller's contract).
    unsafe {
        subproblem("Subproblem3", inputs, out, |[w, q, p, t]| {
            subproblem3(&w, &q, &p, &t, delta)
        })
    }
}

/// Subproblem 4 (docs/SPEC.md §11.2): θ with `hᵀ Rot(ω,q,θ)p = d` (`h` normalised): 0–2
/// angles (the least-squares one when none is exact); `continuum` when the left side does
/// not depend on θ.
///
/// - `omega`, `q`, `h`, `p`: 3 doubles each; `d`: the target value; `out`: the solutions.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` (a
/// non-finite input, a zero `omega` or `h`). `*out` is written only on success.
///
/// # Safety
///
/// Each vector must be NULL or point to 3 readable doubles; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_subproblem4(
    omega: *const f64,
    q: *const f64,
    h: *const f64,
    p: *const f64,
    d: f64,
    out: *mut mr_subproblem_solutions,
) -> mr_status {
    let inputs = [(omega, "omega"), (q, "q"), (h, "h"), (p, "p")];
    // SAFETY: 3 readable doubles each, `out` writable (caller's contract).
    unsafe {
        subproblem("Subproblem4", inputs, out, |[w, q, h, p]| {
            subproblem4(&w, &q, &h, &p, d)
        })
    }
}

/// An opaque analytic IK solver: a 6R chain of a covered family with its joint limits.
/// Created by [`mr_analytic_ik_solver_new`] or [`mr_robot_analytic_ik_solver`] (or copied
/// by [`mr_analytic_ik_solver_clone`]), released by [`mr_analytic_ik_solver_free`].
/// Immutable: it may be used by many threads at once.
#[allow(non_camel_case_types)]
#[derive(Clone)]
pub struct mr_analytic_ik_solver {
    solver: AnalyticIkSolver,
}

thread_local! {
    /// Each thread's solve workspace (at most 8 solutions; reserved on a thread's first
    /// solve, reused afterwards): the handle stays immutable and shareable.
    static WORKSPACE: RefCell<Vec<AnalyticIkSolution>> = const { RefCell::new(Vec::new()) };
}

#[cfg(test)]
thread_local! {
    /// Test hook: a panic inside `mr_analytic_ik_solve` after the solve and before any
    /// output is written (the panic boundary's test; no input makes the crate panic).
    static INJECT_PANIC: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// `detection_tolerance` of the C ABI: 0 means the default (1e-6); any other value goes to
/// the crate, which checks it (`(0, 1e-2]`).
fn options(detection_tolerance: f64) -> AnalyticIkOptions {
    if detection_tolerance == 0.0 {
        AnalyticIkOptions::default()
    } else {
        AnalyticIkOptions {
            detection_tolerance,
        }
    }
}

/// Detects the family of the 6R chain `(M, screws)` (docs/SPEC.md §11.3) and prepares it,
/// with joint limits `lower ≤ θ ≤ upper` (±INFINITY for an unbounded side), for many solves.
///
/// - `form`: `MR_IK_FORM_SPACE` (screws = Slist) or `MR_IK_FORM_BODY` (screws = Blist,
///   solved as the space chain `[Ad_M]Bᵢ`); `m`: M, 16 doubles (column-major);
///   `screws`, `screws_rows`, `screws_cols`: 6×6, column-major; `lower`/`lower_len`,
///   `upper`/`upper_len`: 6 limits each (as `mr_ik_solver_new`: a pointer may be NULL only
///   with a length of 0, which is then a dimension mismatch for a 6-joint chain);
///   `detection_tolerance`: τ of the family tests, in (0, 1e-2], or 0 for the default 1e-6.
/// - `solver_out`: receives the new handle (release it with `mr_analytic_ik_solver_free`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`
/// (screws not 6 rows, limits not n entries); `MR_STATUS_INVALID_ARGUMENT` (form not 0/1,
/// a non-finite M or screw, the limit rules of `mr_ik_solver_new`, a tolerance outside
/// (0, 1e-2], a joint that is not revolute of zero pitch, n ≠ 6 or a chain of no covered
/// family — the message names the tests that failed). `*solver_out` is written only on
/// success.
///
/// # Safety
///
/// Every pointer must point to the number of doubles its sizes give (NULL allowed only for
/// a count of 0); `solver_out` must be NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_analytic_ik_solver_new(
    form: c_uint,
    m: *const f64,
    screws: *const f64,
    screws_rows: usize,
    screws_cols: usize,
    lower: *const f64,
    lower_len: usize,
    upper: *const f64,
    upper_len: usize,
    detection_tolerance: f64,
    solver_out: *mut *mut mr_analytic_ik_solver,
) -> mr_status {
    const F: &str = "AnalyticIkSolver";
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
        let form = ik_form(F, form)?;
        let solver = AnalyticIkSolver::new(
            form,
            &m,
            &s,
            lo.as_slice(),
            hi.as_slice(),
            options(detection_tolerance),
        )?;
        // SAFETY: `solver_out` is non-null and writable (caller's contract).
        unsafe { handles::put(&out, mr_analytic_ik_solver { solver }) };
        Ok(())
    })
}

/// The analytic solver of `robot`'s chain (`AnalyticIkSolver::from_robot`: its M, Slist
/// and URDF position limits, continuous joints unbounded), into `solver_out`.
///
/// - `detection_tolerance`: as for `mr_analytic_ik_solver_new` (0: the default 1e-6).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` (a bad
/// tolerance, a prismatic joint, a robot that is not a 6R chain of a covered family).
/// `*solver_out` is written only on success.
///
/// # Safety
///
/// `robot` must be NULL or a live `mr_robot`; `solver_out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_analytic_ik_solver(
    robot: *const mr_robot,
    detection_tolerance: f64,
    solver_out: *mut *mut mr_analytic_ik_solver,
) -> mr_status {
    call("AnalyticIkSolver", || {
        let out = Scalar::new(solver_out, "solver_out")?;
        // SAFETY: null or a live robot (caller's contract).
        let r = unsafe { handles::get(robot, "robot") }?;
        let solver = AnalyticIkSolver::from_robot(r.robot(), options(detection_tolerance))?;
        // SAFETY: `solver_out` is non-null and writable (caller's contract).
        unsafe { handles::put(&out, mr_analytic_ik_solver { solver }) };
        Ok(())
    })
}

/// A new handle for the same chain, family, limits and options as `solver`, into
/// `clone_out` (release it with `mr_analytic_ik_solver_free`).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`; `*clone_out` is written only on
/// success.
///
/// # Safety
///
/// `solver` must be NULL or a live handle; `clone_out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_analytic_ik_solver_clone(
    solver: *const mr_analytic_ik_solver,
    clone_out: *mut *mut mr_analytic_ik_solver,
) -> mr_status {
    // SAFETY: null or a live handle, `clone_out` null or writable (caller's contract).
    unsafe { handles::clone_into("AnalyticIkSolver", solver, "solver", clone_out) }
}

/// Releases a handle from `mr_analytic_ik_solver_new`, `mr_robot_analytic_ik_solver` or
/// `mr_analytic_ik_solver_clone` (NULL is accepted and ignored).
///
/// # Safety
///
/// `solver` must be NULL or a live handle, not used afterwards (nor concurrently).
#[no_mangle]
pub unsafe extern "C" fn mr_analytic_ik_solver_free(solver: *mut mr_analytic_ik_solver) {
    // SAFETY: null or a live handle, not used afterwards (caller's contract).
    unsafe { handles::free(solver) }
}

/// The family `solver` detected, into `family_out`: `MR_IK_FAMILY_SPHERICAL_WRIST_TWO_PARALLEL`,
/// `MR_IK_FAMILY_SPHERICAL_WRIST_TWO_INTERSECTING` or
/// `MR_IK_FAMILY_THREE_PARALLEL_TWO_INTERSECTING` (docs/SPEC.md §11.3).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `solver` must be NULL or a live handle; `family_out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_analytic_ik_solver_family(
    solver: *const mr_analytic_ik_solver,
    family_out: *mut c_uint,
) -> mr_status {
    let family = |h: &mr_analytic_ik_solver| family_code(h.solver.family());
    // SAFETY: null or a live handle, `family_out` null or writable (caller's contract).
    unsafe {
        handles::query(
            "AnalyticIkSolver",
            solver,
            "solver",
            family_out,
            "family_out",
            family,
        )
    }
}

/// The C number of a family.
fn family_code(f: IkFamily) -> c_uint {
    match f {
        IkFamily::SphericalWristTwoParallel => MR_IK_FAMILY_SPHERICAL_WRIST_TWO_PARALLEL,
        IkFamily::SphericalWristTwoIntersecting => MR_IK_FAMILY_SPHERICAL_WRIST_TWO_INTERSECTING,
        IkFamily::ThreeParallelTwoIntersecting => MR_IK_FAMILY_THREE_PARALLEL_TWO_INTERSECTING,
    }
}

/// The flags of one solution.
fn flags(s: &AnalyticIkSolution) -> c_uint {
    (if s.exact { MR_AIK_EXACT } else { 0 })
        | (if s.continuum { MR_AIK_CONTINUUM } else { 0 })
        | (if s.within_limits {
            MR_AIK_WITHIN_LIMITS
        } else {
            0
        })
}

/// Every solution of `T(θ) = t` (docs/SPEC.md §11.3: at most 8, so `capacity` = 8 always
/// suffices): solution k's θ into elements 6k to 6k + 5 of `theta_out`, its flags (`MR_AIK_EXACT`,
/// `MR_AIK_CONTINUUM`, `MR_AIK_WITHIN_LIMITS`, or-ed) into `flags_out[k]`, the number of
/// solutions into `*count_out`. Thread-safe on one handle; allocates nothing after the
/// calling thread's first solve.
///
/// - `t`: the target, 16 doubles (column-major 4×4, rigid).
/// - `reference`/`reference_len`: NULL with 0 (no reference), or 6 joint values: the
///   solutions are sorted by their distance to it (stable) and a free angle takes its value.
/// - `within_limits_only`: drop the solutions not within the limits.
/// - `theta_out` (`6 × capacity` doubles), `flags_out` (`capacity` entries): NULL only with
///   `capacity` 0. A size query: `theta_out` and `flags_out` NULL with `capacity` 0 stores
///   only the number of solutions (as the string getters of `mr_robot` store only the
///   length); a positive capacity below that number is `MR_STATUS_BUFFER_TOO_SMALL`, with
///   nothing written (the message gives the room needed) — outputs are written only on
///   success.
/// - Zero solutions (only with `within_limits_only`, when none is within the limits) is a
///   success with `*count_out` = 0.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_DIMENSION_MISMATCH`
/// (reference not 6 entries); `MR_STATUS_BUFFER_TOO_SMALL`; `MR_STATUS_INVALID_ARGUMENT`
/// (a non-finite target or reference, a target that is not rigid, outputs that overlap).
///
/// # Safety
///
/// `solver` must be NULL or a live handle; `t` NULL or 16 readable doubles; `reference`
/// `reference_len` readable doubles; `theta_out` `6 × capacity` and `flags_out` `capacity`
/// writable entries (NULL allowed with `capacity` 0); `count_out` NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn mr_analytic_ik_solve(
    solver: *const mr_analytic_ik_solver,
    t: *const f64,
    reference: *const f64,
    reference_len: usize,
    within_limits_only: bool,
    theta_out: *mut f64,
    flags_out: *mut c_uint,
    capacity: usize,
    count_out: *mut usize,
) -> mr_status {
    const F: &str = "AnalyticIkSolver::solve";
    call(F, || {
        // SAFETY: null or a live handle (caller's contract).
        let h = unsafe { handles::get(solver, "solver") }?;
        let dof = h.solver.dof();
        // Sizes before work: the reference's stated length, with the crate's message.
        if reference_len != 0 {
            reference_length(F, reference_len, dof)?;
        }
        // Outputs: NULL only with capacity 0; at most 8 solutions are ever written, so the
        // regions compared are those of min(capacity, 8) solutions.
        if capacity > 0 {
            if theta_out.is_null() {
                return Err(Fail::Null {
                    arg: "theta_out",
                    len: capacity.saturating_mul(dof),
                });
            }
            if flags_out.is_null() {
                return Err(Fail::Null {
                    arg: "flags_out",
                    len: capacity,
                });
            }
        }
        let count = Scalar::new(count_out, "count_out")?;
        let room = capacity.min(MR_AIK_MAX_SOLUTIONS);
        let theta_region = Region {
            arg: "theta_out",
            start: theta_out as usize,
            bytes: room * dof * std::mem::size_of::<f64>(),
        };
        let flags_region = Region {
            arg: "flags_out",
            start: flags_out as usize,
            bytes: room * std::mem::size_of::<c_uint>(),
        };
        let count_region = count.region("count_out");
        disjoint(theta_region, flags_region)?;
        disjoint(theta_region, count_region)?;
        disjoint(flags_region, count_region)?;
        // SAFETY: 16 readable doubles (caller's contract).
        let target = unsafe { mat4(t, "T") }?;
        let reference: Option<&[f64]> = if reference_len == 0 {
            None
        } else if reference.is_null() {
            return Err(Fail::Null {
                arg: "reference",
                len: reference_len,
            });
        } else {
            // SAFETY: non-null, `reference_len` (= dof, checked above) readable doubles
            // (caller's contract); the borrow ends with the solve, before any output is
            // written, so an output aliasing it is fine.
            Some(unsafe { std::slice::from_raw_parts(reference, reference_len) })
        };
        let query = AnalyticIkQuery {
            reference,
            within_limits_only,
        };
        WORKSPACE.with(|ws| -> Result<(), Fail> {
            let mut sols = ws.try_borrow_mut().map_err(|_| {
                Fail::Core(Error::invalid(F, "re-entered on the same thread (a bug)"))
            })?;
            if sols.capacity() < MR_AIK_MAX_SOLUTIONS {
                sols.reserve(MR_AIK_MAX_SOLUTIONS);
            }
            h.solver.solve_into(&target, &query, &mut sols)?;
            let k = sols.len();
            if capacity > 0 && k > capacity {
                return Err(Fail::TooSmall {
                    arg: "theta_out",
                    needed: k * dof,
                    cap: capacity.saturating_mul(dof),
                });
            }
            #[cfg(test)]
            if INJECT_PANIC.with(|p| p.get()) {
                panic!("injected after the solve");
            }
            if capacity > 0 {
                for (i, s) in sols.iter().enumerate() {
                    // SAFETY: i < k ≤ capacity: `theta_out` has room for 6·capacity
                    // doubles and `flags_out` for capacity entries (caller's contract);
                    // the solutions live in Rust memory, so nothing overlaps.
                    unsafe {
                        std::ptr::copy_nonoverlapping(
                            s.theta.as_ptr(),
                            theta_out.add(i * dof),
                            dof,
                        );
                        flags_out.add(i).write(flags(s));
                    }
                }
            }
            // SAFETY: non-null and writable (caller's contract).
            unsafe { count.write(k) };
            Ok(())
        })
    })
}

/// The reference must have one entry per joint: the crate's check and message.
fn reference_length(function: &'static str, len: usize, dof: usize) -> Result<(), Fail> {
    modern_robotics::checks::entries(function, "reference", len, dof, "the chain", "joints")
        .map_err(Fail::Core)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ik::MR_IK_FORM_SPACE;

    /// The UR5 of Example 4.5, column-major M and Slist (the crate's tests share theirs in
    /// rust/tests/common/ur5.rs, outside this package).
    fn ur5() -> ([f64; 16], [f64; 36]) {
        let (w1, w2, l1, l2, h1, h2) = (0.109, 0.082, 0.425, 0.392, 0.089, 0.095);
        #[rustfmt::skip]
        let m = [
            -1.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 1.0, 0.0,
            0.0, 1.0, 0.0, 0.0,
            l1 + l2, w1 + w2, h1 - h2, 1.0,
        ];
        #[rustfmt::skip]
        let s = [
            0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
            0.0, 1.0, 0.0, -h1, 0.0, 0.0,
            0.0, 1.0, 0.0, -h1, 0.0, l1,
            0.0, 1.0, 0.0, -h1, 0.0, l1 + l2,
            0.0, 0.0, -1.0, -w1, l1 + l2, 0.0,
            0.0, 1.0, 0.0, h2 - h1, 0.0, l1 + l2,
        ];
        (m, s)
    }

    #[test]
    fn a_panic_inside_the_solve_writes_nothing_and_the_workspace_survives() {
        let (m, s) = ur5();
        let mut h: *mut mr_analytic_ik_solver = std::ptr::null_mut();
        // SAFETY: valid buffers of the stated sizes.
        let st = unsafe {
            mr_analytic_ik_solver_new(
                MR_IK_FORM_SPACE,
                m.as_ptr(),
                s.as_ptr(),
                6,
                6,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                0.0,
                &mut h,
            )
        };
        // Limits of 0 entries for a 6-joint chain: a dimension mismatch, no handle.
        assert_eq!(st, mr_status::MR_STATUS_DIMENSION_MISMATCH);
        assert!(h.is_null());
        let (lo, hi) = ([f64::NEG_INFINITY; 6], [f64::INFINITY; 6]);
        // SAFETY: as above.
        let st = unsafe {
            mr_analytic_ik_solver_new(
                MR_IK_FORM_SPACE,
                m.as_ptr(),
                s.as_ptr(),
                6,
                6,
                lo.as_ptr(),
                6,
                hi.as_ptr(),
                6,
                0.0,
                &mut h,
            )
        };
        assert_eq!(st, mr_status::MR_STATUS_OK);
        let mut t = [0.0; 16];
        t.copy_from_slice(&m);
        let mut theta = [-7.0; 48];
        let mut fl = [99 as c_uint; 8];
        let mut count = 1234usize;
        let solve = |theta: &mut [f64; 48], fl: &mut [c_uint; 8], count: &mut usize| {
            // SAFETY: a live handle and buffers of the stated sizes.
            unsafe {
                mr_analytic_ik_solve(
                    h,
                    t.as_ptr(),
                    std::ptr::null(),
                    0,
                    false,
                    theta.as_mut_ptr(),
                    fl.as_mut_ptr(),
                    8,
                    count,
                )
            }
        };
        INJECT_PANIC.with(|p| p.set(true));
        let st = solve(&mut theta, &mut fl, &mut count);
        INJECT_PANIC.with(|p| p.set(false));
        assert_eq!(st, mr_status::MR_STATUS_PANIC);
        // SAFETY: a NUL-terminated string from the library.
        let msg = unsafe { std::ffi::CStr::from_ptr(crate::mr_last_error()) }
            .to_str()
            .unwrap()
            .to_owned();
        assert_eq!(
            msg,
            "AnalyticIkSolver::solve: panic caught at the C boundary: injected after the solve"
        );
        assert!(theta.iter().all(|&x| x == -7.0));
        assert!(fl.iter().all(|&x| x == 99));
        assert_eq!(count, 1234);
        // The thread's workspace was released by the unwind: the next solve works.
        let st = solve(&mut theta, &mut fl, &mut count);
        assert_eq!(st, mr_status::MR_STATUS_OK);
        // The home pose (a wrist singularity): θ = 0 among the solutions, exact.
        assert!((1..=8).contains(&count));
        assert!(
            (0..count).any(|k| theta[6 * k..6 * k + 6].iter().all(|x| x.abs() < 1e-12)
                && fl[k] & MR_AIK_EXACT != 0)
        );
        // SAFETY: a live handle, freed once.
        unsafe { mr_analytic_ik_solver_free(h) };
    }
}
