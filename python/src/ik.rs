//! The robust inverse kinematics of the crate (`modern_robotics::IkSolver`, docs/SPEC.md
//! §9) as the Python class `IkSolver`, its report `IkReport`, and the one-shot functions
//! `IKinSpaceLimited` / `IKinBodyLimited`.
//!
//! A solver owns the crate's solver and its workspace and reuses them for every call: a
//! solve copies the guess into a buffer the solver owns, runs without the GIL and writes θ
//! straight into the returned array. `solve_batch` runs N targets across rayon's threads,
//! each thread on its own copy of the solver, with the same code as `solve`, so row k is
//! bit-identical to `solve(Ts[k], thetalist0s[k])` whenever an iteration cap rather than
//! the clock ends the search.
//!
//! Options are keywords with the crate's `IkOptions` names: `tolerance` (every component
//! of the target-frame error twist within it, default 1e-5) or `eomg` and `ev` together
//! (the reference's norm test), `max_time` (seconds in (0, 86400], default 0.005; `None`:
//! no time limit; 0, NaN, infinities, negative values and more than a day are
//! `InvalidArgument`), `max_iterations` (default `None`: no cap; 0 is `InvalidArgument`),
//! `seed` (default 0x5EED).

#![allow(non_snake_case)]

use modern_robotics::ik_robust::ik_max_time_from_secs;
use modern_robotics::{IkForm, IkOptions, IkReport, IkSolver, IkTolerance, Robot};
use nalgebra::{DMatrix, Matrix4};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use crate::convert::{array, count, dmat, mat4, peek, peek_len, scalar, try_buffer};
use crate::errors::{dimension_mismatch, fmt_g, invalid_argument, to_py};
use crate::model::{batch_error, pending_signal, pool, run_rows, threads_arg, SIGNAL_POLL};

/// The report fields of a batch row after θ: success, iterations, restarts and the six
/// error components.
const REPORT_FIELDS: usize = 9;

type Any<'py> = Bound<'py, PyAny>;

/// The option keywords, in the order of the signatures.
const OPTION_NAMES: [&str; 7] = [
    "tolerance",
    "eomg",
    "ev",
    "max_time",
    "max_iterations",
    "seed",
    "analytic_seeds",
];

/// `form="space"` or `"body"` (`None`: `"space"`).
pub(crate) fn parse_form(obj: Option<&Any<'_>>, function: &str) -> PyResult<IkForm> {
    let obj = match obj {
        None => return Ok(IkForm::Space),
        Some(o) if o.is_none() => return Ok(IkForm::Space),
        Some(o) => o,
    };
    let s = obj.downcast::<PyString>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{function}: form must be \"space\" or \"body\" (got {})",
            obj.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    match &*s.to_cow()? {
        "space" => Ok(IkForm::Space),
        "body" => Ok(IkForm::Body),
        other => Err(invalid_argument(format!(
            "{function}: form = {other:?} (must be \"space\" or \"body\")"
        ))),
    }
}

pub(crate) fn form_name(form: IkForm) -> &'static str {
    match form {
        IkForm::Space => "space",
        IkForm::Body => "body",
    }
}

/// The keyword `name` of `kw`, if given.
fn item<'py>(kw: &Bound<'py, PyDict>, name: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
    kw.get_item(name)
}

/// A real-valued option; `None` when absent or given as `None`.
fn real(kw: &Bound<'_, PyDict>, function: &str, name: &str) -> PyResult<Option<f64>> {
    match item(kw, name)? {
        Some(v) if !v.is_none() => Ok(Some(scalar(&v, function, name)?)),
        _ => Ok(None),
    }
}

/// The options given as keywords (`None` for an absent dict), on top of `base`.
///
/// A keyword set to `None` means "none" for `max_time` and `max_iterations`, and "the
/// default" for `tolerance`, `eomg`, `ev` and `seed`.
fn parse_options(
    function: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
    base: IkOptions,
) -> PyResult<IkOptions> {
    let mut o = base;
    let Some(kw) = kwargs else {
        return Ok(o);
    };
    for k in kw.keys() {
        let name: String = k.extract()?;
        if !OPTION_NAMES.contains(&name.as_str()) {
            return Err(PyTypeError::new_err(format!(
                "{function}: unexpected keyword argument '{name}' (options: {})",
                OPTION_NAMES.join(", ")
            )));
        }
    }
    let tolerance = real(kw, function, "tolerance")?;
    let eomg = real(kw, function, "eomg")?;
    let ev = real(kw, function, "ev")?;
    let norms_only = || {
        invalid_argument(format!(
            "{function}: eomg and ev go together (the norm test needs both)"
        ))
    };
    o.tolerance = match (tolerance, eomg, ev, o.tolerance) {
        (Some(_), Some(_), _, _) | (Some(_), _, Some(_), _) => {
            return Err(invalid_argument(format!(
                "{function}: give tolerance, or eomg and ev, not both"
            )))
        }
        (Some(t), None, None, _) => IkTolerance::Components(t),
        (None, Some(eomg), Some(ev), _) => IkTolerance::Norms { eomg, ev },
        // One of the two changed on a solver that already uses the norm test.
        (None, Some(eomg), None, IkTolerance::Norms { ev, .. }) => IkTolerance::Norms { eomg, ev },
        (None, None, Some(ev), IkTolerance::Norms { eomg, .. }) => IkTolerance::Norms { eomg, ev },
        (None, Some(_), None, _) | (None, None, Some(_), _) => return Err(norms_only()),
        (None, None, None, current) => {
            if kw.contains("tolerance")? {
                IkOptions::default().tolerance
            } else {
                current
            }
        }
    };
    if let Some(v) = item(kw, "max_time")? {
        o.max_time = if v.is_none() {
            None
        } else {
            let s = max_time_arg(&v, function)?;
            // Checked on the double before any conversion: in (0, one day], so the
            // Duration and the solver's deadline are representable (nothing panics).
            match ik_max_time_from_secs(s) {
                Some(d) => Some(d),
                None => {
                    return Err(invalid_argument(format!(
                        "{function}: max_time = {} must be a number of seconds in (0, 86400] \
                         (use None for no limit)",
                        fmt_g(s)
                    )))
                }
            }
        };
    }
    if let Some(v) = item(kw, "max_iterations")? {
        o.max_iterations = if v.is_none() {
            None
        } else {
            let k = count(&v, function, "max_iterations")?;
            if k == 0 {
                return Err(invalid_argument(format!(
                    "{function}: max_iterations = 0 (use None for no cap)"
                )));
            }
            Some(usize::try_from(k).unwrap_or(usize::MAX))
        };
    }
    if let Some(v) = item(kw, "seed")? {
        o.seed = if v.is_none() {
            IkOptions::default().seed
        } else {
            count(&v, function, "seed")?
        };
    }
    if let Some(v) = item(kw, "analytic_seeds")? {
        o.analytic_seeds = if v.is_none() {
            IkOptions::default().analytic_seeds
        } else {
            flag(&v, function, "analytic_seeds")?
        };
    }
    Ok(o)
}

/// A boolean option: a Python or NumPy bool (an integer or anything else is a TypeError, so
/// a misplaced positional number is not taken for a flag).
fn flag(v: &Any<'_>, function: &str, name: &str) -> PyResult<bool> {
    if let Ok(b) = v.downcast::<pyo3::types::PyBool>() {
        return Ok(b.is_true());
    }
    let numpy_bool = v
        .get_type()
        .name()
        .is_ok_and(|n| n.to_cow().is_ok_and(|n| n == "bool"));
    if numpy_bool {
        return v.is_truthy();
    }
    Err(PyTypeError::new_err(format!(
        "{function}: {name} must be a bool (got {})",
        v.get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_default()
    )))
}

/// `max_time=` as a double: a real number, or an integer too large for a double (then
/// +inf, so that it is reported as out of range rather than as not fitting).
fn max_time_arg(v: &Any<'_>, function: &str) -> PyResult<f64> {
    if v.is_instance_of::<pyo3::types::PyInt>() && !v.is_instance_of::<pyo3::types::PyBool>() {
        if let Ok(x) = v.extract::<f64>() {
            return Ok(x);
        }
        let negative = v.lt(0)?;
        return Ok(if negative {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        });
    }
    scalar(v, function, "max_time")
}

/// The crate's shape checks of a chain and its limits (`IkSolver::new`, with its messages),
/// from the arrays' shapes before the screws are copied: a broadcast view of billions of
/// columns is a DimensionMismatch, not a copy. Arguments that are not arrays are left to
/// the conversion and the crate.
pub(crate) fn check_chain_shapes(
    function: &'static str,
    screws: &Any<'_>,
    list: &str,
    lower: Option<&Any<'_>>,
    upper: Option<&Any<'_>>,
) -> PyResult<()> {
    let Some((2, [r, c, _])) = peek(screws) else {
        return Ok(());
    };
    use modern_robotics::checks;
    let F = function;
    checks::screw_list(F, list, r, c).map_err(to_py)?;
    for (name, l) in [("lower", lower), ("upper", upper)] {
        if let Some(len) = l.filter(|o| !o.is_none()).and_then(|o| peek_len(o)) {
            checks::entries(F, name, len, c, list, "columns").map_err(to_py)?;
        }
    }
    Ok(())
}

/// Lower or upper limits: `None` for every joint unbounded (`bound`), else an n-vector.
pub(crate) fn limit_arg(
    obj: Option<&Any<'_>>,
    function: &str,
    name: &str,
    n: usize,
    bound: f64,
) -> PyResult<Vec<f64>> {
    match obj.filter(|o| !o.is_none()) {
        None => {
            let mut v = try_buffer(n, function, name, &[n])?;
            v.resize(n, bound);
            Ok(v)
        }
        Some(o) => Ok(crate::convert::dvec(o, function, name)?.data.into()),
    }
}

/// Copies a guess (a vector of n entries) into `buf`.
fn read_guess(obj: &Any<'_>, function: &str, buf: &mut [f64]) -> PyResult<()> {
    let a = array(obj, function, "thetalist0")?;
    let v = a.as_array();
    let is_vec = v.ndim() == 1 || (v.ndim() == 2 && (v.shape()[0] == 1 || v.shape()[1] == 1));
    if !is_vec {
        return Err(dimension_mismatch(format!(
            "{function}: thetalist0 must be a vector (got shape {:?})",
            v.shape()
        )));
    }
    if v.len() != buf.len() {
        return Err(dimension_mismatch(format!(
            "{function}: thetalist0 has {} entries but the chain has {} joints",
            v.len(),
            buf.len()
        )));
    }
    for (d, s) in buf.iter_mut().zip(v.iter()) {
        *d = *s;
    }
    Ok(())
}

/// The default guess: 0 for every joint, clamped into its limits.
fn default_guess(lower: &[f64], upper: &[f64], buf: &mut [f64]) {
    for ((d, &lo), &hi) in buf.iter_mut().zip(lower).zip(upper) {
        *d = 0.0f64.max(lo).min(hi);
    }
}

/// What one solve found: success, iterations, restarts and the error of the returned θ.
#[pyclass(name = "IkReport", module = "modern_robotics_rs", frozen)]
pub struct PyIkReport {
    report: IkReport,
}

#[pymethods]
impl PyIkReport {
    /// The returned thetalist meets the tolerance (bool).
    #[getter]
    fn success(&self) -> bool {
        self.report.success
    }

    /// Steps taken over all attempts, including rejected and polishing steps (int).
    #[getter]
    fn iterations(&self) -> usize {
        self.report.iterations
    }

    /// Random restarts taken; 0 means the answer comes from the caller's guess (int).
    #[getter]
    fn restarts(&self) -> usize {
        self.report.restarts
    }

    /// The error of the returned thetalist in the target frame, (6,): the rotation
    /// vector of R_d^T R (radians), then R_d^T (p - p_d) (metres), as KDL's diffRelative.
    #[getter]
    fn error<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.report.error)
    }

    /// The largest absolute component of error (float).
    #[getter]
    fn max_error(&self) -> f64 {
        self.report.max_error()
    }

    fn __repr__(&self) -> String {
        let r = &self.report;
        format!(
            "IkReport(success={}, iterations={}, restarts={}, max_error={:e})",
            if r.success { "True" } else { "False" },
            r.iterations,
            r.restarts,
            r.max_error()
        )
    }
}

/// Inverse kinematics with joint limits, random restarts and a time budget, for one chain
/// (docs/SPEC.md §9): damped least squares with error-dependent damping, limits by
/// projection, seeded restarts, a Gauss-Newton polish.
///
/// IkSolver(screws, M, lower=None, upper=None, form="space", **options): screws is Slist
/// (form="space", Eq. 4.14) or Blist (form="body", Eq. 4.16), 6xn; M the 4x4 home
/// configuration; lower/upper the n joint limits (-inf/+inf or None for an unbounded
/// side). Options (keywords): tolerance=1e-5 (every component of the target-frame error
/// twist, metres and radians), or eomg and ev (the reference's norm test); max_time=0.005
/// seconds (None: no time limit; otherwise in (0, 86400]); max_iterations=None (a cap on
/// the steps of one solve, at least 1); seed=0x5EED (the restart generator, re-seeded at
/// every solve); analytic_seeds=False (True: the chain's AnalyticIkSolver is built too, so
/// the chain must be a covered 6R arm, and every solve, after the attempt from the guess
/// and before any random restart, starts an attempt from each analytic solution within the
/// limits, nearest the guess first: docs/SPEC.md §11).
///
/// solve uses the solver's own workspace, so one solver serves one thread at a time (a
/// second thread's call meanwhile raises RuntimeError; build one solver per thread);
/// solve_batch works on copies and spreads many targets across cores.
#[pyclass(name = "IkSolver", module = "modern_robotics_rs")]
pub struct PyIkSolver {
    solver: IkSolver,
    form: IkForm,
    guess: Vec<f64>,
}

impl PyIkSolver {
    fn build(
        function: &str,
        form: IkForm,
        m: &Matrix4<f64>,
        screws: &DMatrix<f64>,
        lower: &[f64],
        upper: &[f64],
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let opts = parse_options(function, options, IkOptions::default())?;
        let solver = IkSolver::new(form, m, screws, lower, upper, opts).map_err(to_py)?;
        let n = solver.dof();
        Ok(PyIkSolver {
            solver,
            form,
            guess: vec![0.0; n],
        })
    }

    /// The solver of `Robot.ik_solver` / `IkSolver.from_robot`.
    pub(crate) fn for_robot(
        robot: &Robot,
        form: Option<&Any<'_>>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        const F: &str = "IkSolver.from_robot";
        let form = parse_form(form, F)?;
        let lower: Vec<f64> = robot
            .lower()
            .iter()
            .map(|x| x.unwrap_or(f64::NEG_INFINITY))
            .collect();
        let upper: Vec<f64> = robot
            .upper()
            .iter()
            .map(|x| x.unwrap_or(f64::INFINITY))
            .collect();
        let screws = match form {
            IkForm::Space => robot.slist(),
            IkForm::Body => robot.blist(),
        };
        Self::build(F, form, robot.m(), screws, &lower, &upper, options)
    }

    /// Solves into `theta` without the GIL, with `seed` for this call only.
    fn run(
        &mut self,
        py: Python<'_>,
        target: &Matrix4<f64>,
        seed: Option<u64>,
        theta: &mut [f64],
    ) -> PyResult<IkReport> {
        let saved = *self.solver.options();
        if let Some(s) = seed {
            self.solver
                .set_options(IkOptions { seed: s, ..saved })
                .map_err(to_py)?;
        }
        let (solver, guess) = (&mut self.solver, &self.guess);
        // Without the GIL, looking for a pending signal (Ctrl-C) at most every SIGNAL_POLL:
        // the solver asks every few steps, the clock decides whether to look.
        // The first look after SIGNAL_POLL: a short solve never takes the GIL back.
        let started = Instant::now();
        let next = AtomicU64::new(SIGNAL_POLL.as_nanos() as u64);
        let signal: Mutex<Option<PyErr>> = Mutex::new(None);
        let stop = || {
            let now = u64::try_from(started.elapsed().as_nanos()).unwrap_or(u64::MAX);
            if now < next.load(Ordering::Relaxed) {
                return false;
            }
            next.store(
                now.saturating_add(SIGNAL_POLL.as_nanos() as u64),
                Ordering::Relaxed,
            );
            match pending_signal() {
                None => false,
                Some(e) => {
                    *signal.lock().unwrap_or_else(|e| e.into_inner()) = Some(e);
                    true
                }
            }
        };
        let r = py.allow_threads(|| solver.solve_interruptible(target, guess, theta, &stop));
        if seed.is_some() {
            self.solver.set_options(saved).map_err(to_py)?;
        }
        match r.map_err(to_py)? {
            Some(report) => Ok(report),
            None => Err(signal
                .into_inner()
                .unwrap_or_else(|e| e.into_inner())
                .unwrap_or_else(|| PyRuntimeError::new_err("the solve was stopped"))),
        }
    }

    fn options_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let o = self.solver.options();
        let d = PyDict::new(py);
        match o.tolerance {
            IkTolerance::Components(t) => {
                d.set_item("tolerance", t)?;
                d.set_item("eomg", py.None())?;
                d.set_item("ev", py.None())?;
            }
            IkTolerance::Norms { eomg, ev } => {
                d.set_item("tolerance", py.None())?;
                d.set_item("eomg", eomg)?;
                d.set_item("ev", ev)?;
            }
        }
        d.set_item("max_time", o.max_time.map(|t| t.as_secs_f64()))?;
        d.set_item("max_iterations", o.max_iterations)?;
        d.set_item("seed", o.seed)?;
        d.set_item("analytic_seeds", o.analytic_seeds)?;
        Ok(d)
    }
}

/// `seed=` of one call: `None` keeps the solver's.
fn seed_arg(obj: Option<&Any<'_>>, function: &str) -> PyResult<Option<u64>> {
    match obj {
        Some(s) if !s.is_none() => Ok(Some(count(s, function, "seed")?)),
        _ => Ok(None),
    }
}

/// The result of one solve as the Python tuple.
fn solve_result<'py>(
    py: Python<'py>,
    theta: Bound<'py, PyArray1<f64>>,
    report: IkReport,
    with_report: bool,
) -> PyResult<Bound<'py, PyTuple>> {
    let success = report.success.into_pyobject(py)?.to_owned().into_any();
    if with_report {
        let r = Bound::new(py, PyIkReport { report })?.into_any();
        PyTuple::new(py, [theta.into_any(), success, r])
    } else {
        PyTuple::new(py, [theta.into_any(), success])
    }
}

#[pymethods]
impl PyIkSolver {
    #[new]
    #[pyo3(signature = (screws, M, lower=None, upper=None, form=None, **options))]
    #[pyo3(
        text_signature = "(screws, M, lower=None, upper=None, form='space', *, tolerance=1e-05, eomg=None, ev=None, max_time=0.005, max_iterations=None, seed=24301, analytic_seeds=False)"
    )]
    fn new(
        screws: &Any<'_>,
        M: &Any<'_>,
        lower: Option<&Any<'_>>,
        upper: Option<&Any<'_>>,
        form: Option<&Any<'_>>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        const F: &str = "IkSolver";
        let form = parse_form(form, F)?;
        let list = match form {
            IkForm::Space => "Slist",
            IkForm::Body => "Blist",
        };
        check_chain_shapes("IkSolver::new", screws, list, lower, upper)?;
        let s = dmat(screws, F, list)?;
        let m = mat4(M, F, "M")?;
        let n = s.ncols();
        let lo = limit_arg(lower, F, "lower", n, f64::NEG_INFINITY)?;
        let hi = limit_arg(upper, F, "upper", n, f64::INFINITY)?;
        Self::build(F, form, &m, &s, &lo, &hi, options)
    }

    /// from_robot(robot, form="space", **options) -> IkSolver
    ///
    /// The solver for robot's chain (M with Slist or Blist) with its URDF position limits;
    /// continuous joints are unbounded.
    #[staticmethod]
    #[pyo3(signature = (robot, form=None, **options))]
    #[pyo3(
        text_signature = "(robot, form='space', *, tolerance=1e-05, eomg=None, ev=None, max_time=0.005, max_iterations=None, seed=24301, analytic_seeds=False)"
    )]
    fn from_robot(
        robot: &Bound<'_, crate::robot::PyRobot>,
        form: Option<&Any<'_>>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        Self::for_robot(&robot.get().robot, form, options)
    }

    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        self.solver.dof()
    }

    /// "space" or "body": the form of the screw axes the solver was built from.
    #[getter]
    fn form(&self) -> &'static str {
        form_name(self.form)
    }

    /// The lower joint limits, (n,) (-inf where unbounded).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.solver.lower())
    }

    /// The upper joint limits, (n,) (+inf where unbounded).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.solver.upper())
    }

    /// The options in force, as a dict of the option keywords (tolerance, eomg, ev,
    /// max_time, max_iterations, seed, analytic_seeds): IkSolver(..., **solver.options)
    /// rebuilds them.
    #[getter]
    fn options<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.options_dict(py)
    }

    /// set_options(**options) -> None
    ///
    /// Changes the options given (the others stay); the same keywords and checks as the
    /// constructor (analytic_seeds=True builds the chain's analytic solver: an uncovered
    /// chain raises InvalidArgument and leaves the solver as it was).
    #[pyo3(signature = (**options))]
    #[pyo3(
        text_signature = "($self, *, tolerance=None, eomg=None, ev=None, max_time=None, max_iterations=None, seed=None, analytic_seeds=None)"
    )]
    fn set_options(&mut self, options: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        const F: &str = "IkSolver.set_options";
        let o = parse_options(F, options, *self.solver.options())?;
        self.solver.set_options(o).map_err(to_py)
    }

    /// solve(T, thetalist0=None, *, seed=None, report=False)
    ///     -> (thetalist, success) or (thetalist, success, IkReport)
    ///
    /// Solves T(thetalist) = T (4x4 in SE(3)) from the guess thetalist0 (n entries within
    /// the limits; default: 0 for every joint, clamped into its limits), like the
    /// reference's IKinSpace/IKinBody but within the limits, with restarts and a budget.
    /// thetalist (n,) always lies within the limits; when success is False it is the best
    /// joint vector found. seed overrides the solver's seed for this call. The GIL is
    /// released while solving; a pending signal is looked for every 50 ms, so Ctrl-C raises
    /// KeyboardInterrupt within ~100 ms.
    ///
    /// Raises DimensionMismatch (T not 4x4, thetalist0 not n entries), InvalidArgument (a
    /// NaN or infinity in T or thetalist0, T not a rigid transform, thetalist0 outside the
    /// limits: rejected, not clamped).
    #[pyo3(signature = (T, thetalist0=None, *, seed=None, report=false))]
    fn solve<'py>(
        &mut self,
        py: Python<'py>,
        T: &Any<'py>,
        thetalist0: Option<&Any<'py>>,
        seed: Option<&Any<'py>>,
        report: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        const F: &str = "IkSolver.solve";
        let t = mat4(T, F, "T")?;
        match thetalist0 {
            Some(g) if !g.is_none() => read_guess(g, F, &mut self.guess)?,
            _ => default_guess(self.solver.lower(), self.solver.upper(), &mut self.guess),
        }
        let seed = seed_arg(seed, F)?;
        let n = self.solver.dof();
        // SAFETY: the new array is contiguous and not yet shared; every entry is written
        // by the solve (or the array is dropped on an error).
        let theta = unsafe { PyArray1::<f64>::new(py, [n], false) };
        let out = unsafe { theta.as_slice_mut() }.expect("a new array is contiguous");
        let r = self.run(py, &t, seed, out)?;
        solve_result(py, theta, r, report)
    }

    /// solve_batch(Ts, thetalist0s=None, *, seed=None, out=None, threads=None,
    ///             report=False) -> (thetamat, success) or (thetamat, success, report)
    ///
    /// solve of each target Ts[k] (Ts: N x 4 x 4) from thetalist0s[k] (N x n, one guess
    /// (n,) for every target, or None for the default guess), across rayon's threads
    /// (threads=k for k threads), the GIL released. thetamat is N x n (written into out,
    /// a C-contiguous float64 N x n array, when given), success a bool array (N,); with
    /// report=True also a dict of arrays: iterations (N,), restarts (N,), error (N, 6).
    /// Row k is bit-identical to solve(Ts[k], thetalist0s[k], seed=seed) when the search
    /// is ended by max_iterations rather than max_time (the clock differs between calls).
    /// threads is None or 1..256. An error names the first failing target; out is then
    /// untouched (θ is copied into it once every target is done). Ctrl-C stops the workers
    /// at their next check (every few steps) and raises KeyboardInterrupt within ~100 ms.
    #[pyo3(signature = (Ts, thetalist0s=None, *, seed=None, out=None, threads=None, report=false))]
    #[allow(clippy::too_many_arguments)]
    fn solve_batch<'py>(
        &self,
        py: Python<'py>,
        Ts: &Any<'py>,
        thetalist0s: Option<&Any<'py>>,
        seed: Option<&Any<'py>>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
        report: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        const F: &str = "IkSolver.solve_batch";
        let n = self.solver.dof();
        // Shapes first, from the arrays' shapes, before anything is copied.
        let ts_shape = |shape: &[usize]| -> PyResult<usize> {
            if shape.len() != 3 || shape[1] != 4 || shape[2] != 4 {
                return Err(dimension_mismatch(format!(
                    "{F}: Ts must be an N x 4 x 4 array (got shape {shape:?})"
                )));
            }
            Ok(shape[0])
        };
        let guess_shape = |shape: &[usize], count_n: usize| -> PyResult<bool> {
            if shape == [count_n, n] {
                Ok(true)
            } else if shape == [n] {
                Ok(false)
            } else {
                Err(dimension_mismatch(format!(
                    "{F}: thetalist0s must be N x n = {count_n} x {n}, or one guess of {n} \
                     entries (got shape {shape:?})"
                )))
            }
        };
        let given = thetalist0s.filter(|g| !g.is_none());
        if let Some((ndim, shape)) = peek(Ts) {
            let count_n = ts_shape(&shape[..ndim])?;
            if let Some((gd, gs)) = given.and_then(peek) {
                guess_shape(&gs[..gd], count_n)?;
            }
        }
        let threads = threads_arg(threads, F)?;
        let seed = seed_arg(seed, F)?;
        let ts_arr = array(Ts, F, "Ts")?;
        let ts_view = ts_arr.as_array();
        let count_n = ts_shape(ts_view.shape())?;
        let guess_arr = given.map(|g| array(g, F, "thetalist0s")).transpose()?;
        let per_row = match &guess_arr {
            Some(a) => guess_shape(a.as_array().shape(), count_n)?,
            None => false,
        };
        let res = crate::model::output(py, out, &[count_n, n], F)?;
        // The copies, each reserved fallibly: a broadcast view of 10^12 targets is an
        // InvalidArgument, not an abort.
        let mut targets: Vec<Matrix4<f64>> = try_buffer(count_n, F, "Ts", ts_view.shape())?;
        targets.extend((0..count_n).map(|k| Matrix4::from_fn(|i, j| ts_view[[k, i, j]])));
        // Guesses: one row per target (row-major N x n, per_row), or one for all.
        let guesses: Vec<f64> = match &guess_arr {
            Some(a) => {
                let v = a.as_array();
                let mut g = try_buffer(v.len(), F, "thetalist0s", v.shape())?;
                g.extend(v.iter().copied());
                g
            }
            None => {
                let mut one = vec![0.0; n];
                default_guess(self.solver.lower(), self.solver.upper(), &mut one);
                one
            }
        };
        let pool = pool(threads, F)?;
        // Each target's row of the batch: θ (n entries), then the report (success,
        // iterations, restarts, the six error components). θ goes to a buffer of its own and
        // is copied into the result only when every target is done: an interrupted or
        // failing call writes nothing into out=.
        let stride = n + REPORT_FIELDS;
        let len = count_n
            .checked_mul(stride)
            .ok_or_else(|| invalid_argument(format!("{F}: {count_n} targets: too many")))?;
        let mut rows: Vec<f64> = try_buffer(len, F, "the result", &[count_n, n])?;
        rows.resize(len, 0.0);
        let mut proto = self.solver.clone();
        if let Some(s) = seed {
            let opts = *proto.options();
            proto
                .set_options(IkOptions { seed: s, ..opts })
                .map_err(to_py)?;
        }
        {
            let (targets, guesses) = (&targets[..], &guesses[..]);
            let o = &mut rows[..];
            py.allow_threads(|| {
                run_rows(
                    &proto,
                    pool.as_deref(),
                    o,
                    stride,
                    || (),
                    |s, _, k, row, stopped| {
                        let g = if per_row {
                            &guesses[k * n..(k + 1) * n]
                        } else {
                            guesses
                        };
                        let (theta, rep) = row.split_at_mut(n);
                        if let Some(r) = s.solve_interruptible(&targets[k], g, theta, stopped)? {
                            rep[0] = f64::from(u8::from(r.success));
                            rep[1] = r.iterations as f64;
                            rep[2] = r.restarts as f64;
                            rep[3..].copy_from_slice(&r.error);
                        }
                        Ok(())
                    },
                )
            })
            .map_err(|e| batch_error(F, "target", e))?;
        }
        {
            let mut w = res
                .try_readwrite()
                .map_err(|e| invalid_argument(format!("{F}: out: {e}")))?;
            let dst = w.as_slice_mut().expect("C-contiguous");
            for (d, r) in dst
                .chunks_exact_mut(n.max(1))
                .zip(rows.chunks_exact(stride))
            {
                d.copy_from_slice(&r[..n]);
            }
        }
        let report_of = |k: usize| &rows[k * stride + n..(k + 1) * stride];
        let success = PyArray1::from_iter(py, (0..count_n).map(|k| report_of(k)[0] != 0.0));
        let theta = res.into_any();
        if report {
            let d = PyDict::new(py);
            d.set_item(
                "iterations",
                PyArray1::from_iter(py, (0..count_n).map(|k| report_of(k)[1] as i64)),
            )?;
            d.set_item(
                "restarts",
                PyArray1::from_iter(py, (0..count_n).map(|k| report_of(k)[2] as i64)),
            )?;
            let err = Array2::from_shape_fn((count_n, 6), |(k, i)| report_of(k)[3 + i]);
            d.set_item("error", err.into_pyarray(py))?;
            PyTuple::new(py, [theta, success.into_any(), d.into_any()])
        } else {
            PyTuple::new(py, [theta, success.into_any()])
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "IkSolver(dof={}, form={:?})",
            self.solver.dof(),
            form_name(self.form)
        )
    }
}

/// The shared body of IKinSpaceLimited / IKinBodyLimited.
#[allow(clippy::too_many_arguments)]
fn limited<'py>(
    py: Python<'py>,
    function: &str,
    form: IkForm,
    screws: &Any<'py>,
    M: &Any<'py>,
    T: &Any<'py>,
    thetalist0: &Any<'py>,
    lower: Option<&Any<'py>>,
    upper: Option<&Any<'py>>,
    report: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let list = match form {
        IkForm::Space => "Slist",
        IkForm::Body => "Blist",
    };
    check_chain_shapes("IkSolver::new", screws, list, lower, upper)?;
    let s = dmat(screws, function, list)?;
    let m = mat4(M, function, "M")?;
    let t = mat4(T, function, "T")?;
    let n = s.ncols();
    let lo = limit_arg(lower, function, "lower", n, f64::NEG_INFINITY)?;
    let hi = limit_arg(upper, function, "upper", n, f64::INFINITY)?;
    let mut solver = PyIkSolver::build(function, form, &m, &s, &lo, &hi, options)?;
    read_guess(thetalist0, function, &mut solver.guess)?;
    let theta = unsafe { PyArray1::<f64>::new(py, [n], false) };
    let out = unsafe { theta.as_slice_mut() }.expect("a new array is contiguous");
    let r = solver.run(py, &t, None, out)?;
    solve_result(py, theta, r, report)
}

/// IKinSpaceLimited(Slist, M, T, thetalist0, lower=None, upper=None, *, report=False,
///                  **options) -> (thetalist, success) or (thetalist, success, IkReport)
///
/// One-shot robust IK in the space form (an IkSolver built for one call): the joint
/// vector within [lower, upper] with T(thetalist) = T, from the guess thetalist0 (within
/// the limits). Options as IkSolver's. Raises as IkSolver and IkSolver.solve do.
#[pyfunction]
#[pyo3(signature = (Slist, M, T, thetalist0, lower=None, upper=None, *, report=false, **options))]
#[pyo3(
    text_signature = "(Slist, M, T, thetalist0, lower=None, upper=None, *, report=False, tolerance=1e-05, eomg=None, ev=None, max_time=0.005, max_iterations=None, seed=24301, analytic_seeds=False)"
)]
#[allow(clippy::too_many_arguments)]
pub fn IKinSpaceLimited<'py>(
    py: Python<'py>,
    Slist: &Any<'py>,
    M: &Any<'py>,
    T: &Any<'py>,
    thetalist0: &Any<'py>,
    lower: Option<&Any<'py>>,
    upper: Option<&Any<'py>>,
    report: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyTuple>> {
    limited(
        py,
        "IKinSpaceLimited",
        IkForm::Space,
        Slist,
        M,
        T,
        thetalist0,
        lower,
        upper,
        report,
        options,
    )
}

/// IKinBodyLimited(Blist, M, T, thetalist0, lower=None, upper=None, *, report=False,
///                 **options) -> (thetalist, success) or (thetalist, success, IkReport)
///
/// One-shot robust IK in the body form; see IKinSpaceLimited.
#[pyfunction]
#[pyo3(signature = (Blist, M, T, thetalist0, lower=None, upper=None, *, report=false, **options))]
#[pyo3(
    text_signature = "(Blist, M, T, thetalist0, lower=None, upper=None, *, report=False, tolerance=1e-05, eomg=None, ev=None, max_time=0.005, max_iterations=None, seed=24301, analytic_seeds=False)"
)]
#[allow(clippy::too_many_arguments)]
pub fn IKinBodyLimited<'py>(
    py: Python<'py>,
    Blist: &Any<'py>,
    M: &Any<'py>,
    T: &Any<'py>,
    thetalist0: &Any<'py>,
    lower: Option<&Any<'py>>,
    upper: Option<&Any<'py>>,
    report: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyTuple>> {
    limited(
        py,
        "IKinBodyLimited",
        IkForm::Body,
        Blist,
        M,
        T,
        thetalist0,
        lower,
        upper,
        report,
        options,
    )
}

/// Registers the classes and functions of this module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyIkSolver>()?;
    m.add_class::<PyIkReport>()?;
    m.add_function(wrap_pyfunction!(IKinSpaceLimited, m)?)?;
    m.add_function(wrap_pyfunction!(IKinBodyLimited, m)?)?;
    Ok(())
}
