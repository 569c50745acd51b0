//! Every IK solution of a 6R arm, analytically (`modern_robotics::AnalyticIkSolver`,
//! docs/SPEC.md §11; *Modern Robotics* §6.1): the Paden–Kahan subproblems `Subproblem1` …
//! `Subproblem4`, the class `AnalyticIkSolver` and the one-shot `IKinAnalytic`.
//!
//! Each subproblem returns `(angles, exact, continuum)`: a list of floats (Subproblem2: of
//! `(θ₁, θ₂)` tuples) and the two flags. A solve returns `(theta, exact, continuum)`: a
//! (k, 6) float64 array (one solution per row, k ≤ 8) and two (k,) bool arrays. The solver
//! is immutable: many threads may solve on one solver at once (the GIL is released while
//! solving; each thread solves into a workspace of its own).

#![allow(non_snake_case)]

use std::cell::RefCell;

use modern_robotics::{
    ikin_analytic, subproblem1, subproblem2, subproblem3, subproblem4, AnalyticIkOptions,
    AnalyticIkQuery, AnalyticIkSolution, AnalyticIkSolver, IkForm, SubproblemSolutions,
};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};

use crate::convert::{dmat, dvec, mat4, scalar, vec3};
use crate::errors::to_py;
use crate::ik::{check_chain_shapes, form_name, limit_arg, parse_form};

type Any<'py> = Bound<'py, PyAny>;

/// The most solutions of one solve (docs/SPEC.md §11.3).
const ANALYTIC_IK_MAX_SOLUTIONS: usize = 8;

thread_local! {
    /// Each thread's solve workspace (8 solutions, reserved on the thread's first solve).
    static WORKSPACE: RefCell<Vec<AnalyticIkSolution>> = const { RefCell::new(Vec::new()) };
}

/// `(angles, exact, continuum)` of a one-angle subproblem.
fn one_angle<'py>(py: Python<'py>, s: SubproblemSolutions) -> PyResult<Bound<'py, PyTuple>> {
    let angles = PyList::new(py, s.angles())?.into_any();
    let exact = s.is_exact().into_pyobject(py)?.to_owned().into_any();
    let continuum = s.is_continuum().into_pyobject(py)?.to_owned().into_any();
    PyTuple::new(py, [angles, exact, continuum])
}

/// Subproblem1(omega, q, p, target) -> (angles, exact, continuum)
///
/// Paden–Kahan subproblem 1 (docs/SPEC.md §11.2; Modern Robotics §6.1): the angle theta with
/// Rot(omega, q, theta) p = target, the rotation of the point p by theta about the axis
/// through q along omega (normalised). angles holds one float in (-pi, pi]: the exact
/// answer when there is one, else the least-squares one (exact False); continuum is True
/// when p or target lies on the axis (every angle solves it; 0.0 is returned).
///
/// Raises DimensionMismatch (an argument that is not a 3-vector), InvalidArgument (a NaN or
/// infinity, a zero omega).
///
/// >>> import numpy as np
/// >>> angles, exact, continuum = Subproblem1([0, 0, 1], [0, 0, 0], [1, 0, 0], [0, 1, 0])
/// >>> np.round(angles, 6).tolist(), exact, continuum
/// ([1.570796], True, False)
#[pyfunction]
#[pyo3(signature = (omega, q, p, target))]
pub fn Subproblem1<'py>(
    py: Python<'py>,
    omega: &Any<'py>,
    q: &Any<'py>,
    p: &Any<'py>,
    target: &Any<'py>,
) -> PyResult<Bound<'py, PyTuple>> {
    const F: &str = "Subproblem1";
    let (w, q, p, t) = (
        vec3(omega, F, "omega")?,
        vec3(q, F, "q")?,
        vec3(p, F, "p")?,
        vec3(target, F, "target")?,
    );
    one_angle(py, subproblem1(&w, &q, &p, &t).map_err(to_py)?)
}

/// Subproblem2(omega1, omega2, q, p, target) -> (pairs, exact, continuum)
///
/// Paden–Kahan subproblem 2 (docs/SPEC.md §11.2): the angle pairs (theta1, theta2) with
/// Rot(omega1, q, theta1) Rot(omega2, q, theta2) p = target, both axes through q and not
/// parallel. pairs is a list of 0-2 tuples (theta1, theta2), each angle in (-pi, pi]; with
/// no exact pair it holds the least-squares pair and exact is False. continuum: one of the
/// two angles is free (0.0 stands for it).
///
/// Raises DimensionMismatch (an argument that is not a 3-vector), InvalidArgument (a NaN or
/// infinity, a zero axis, parallel axes).
///
/// >>> pairs, exact, continuum = Subproblem2([0, 0, 1], [0, 1, 0], [0, 0, 0], [0, 0, 1], [1, 0, 0])
/// >>> [tuple(round(a, 6) for a in pair) for pair in pairs], exact
/// ([(3.141593, -1.570796), (0.0, 1.570796)], True)
#[pyfunction]
#[pyo3(signature = (omega1, omega2, q, p, target))]
pub fn Subproblem2<'py>(
    py: Python<'py>,
    omega1: &Any<'py>,
    omega2: &Any<'py>,
    q: &Any<'py>,
    p: &Any<'py>,
    target: &Any<'py>,
) -> PyResult<Bound<'py, PyTuple>> {
    const F: &str = "Subproblem2";
    let (w1, w2, q, p, t) = (
        vec3(omega1, F, "omega1")?,
        vec3(omega2, F, "omega2")?,
        vec3(q, F, "q")?,
        vec3(p, F, "p")?,
        vec3(target, F, "target")?,
    );
    let s = subproblem2(&w1, &w2, &q, &p, &t).map_err(to_py)?;
    let pairs = PyList::empty(py);
    for pair in s.pairs() {
        pairs.append(PyTuple::new(py, pair)?)?;
    }
    let exact = s.is_exact().into_pyobject(py)?.to_owned().into_any();
    let continuum = s.is_continuum().into_pyobject(py)?.to_owned().into_any();
    PyTuple::new(py, [pairs.into_any(), exact, continuum])
}

/// Subproblem3(omega, q, p, target, delta) -> (angles, exact, continuum)
///
/// Paden–Kahan subproblem 3 (docs/SPEC.md §11.2): the angles theta with
/// ||Rot(omega, q, theta) p - target|| = delta (delta >= 0): 0-2 floats in (-pi, pi]; when
/// none is exact, the one minimising | ||Rot p - target|| - delta | (exact False).
///
/// Raises DimensionMismatch (an argument that is not a 3-vector), InvalidArgument (a NaN or
/// infinity, a zero omega, delta < 0).
///
/// >>> import numpy as np
/// >>> angles, exact, _ = Subproblem3([0, 0, 1], [0, 0, 0], [1, 0, 0], [0, 0, 0], 1.0)
/// >>> len(angles) >= 1, exact
/// (True, True)
/// >>> angles, exact, _ = Subproblem3([0, 0, 1], [0, 0, 0], [1, 0, 0], [-1, 0, 0], 0.0)
/// >>> np.round(np.abs(angles), 6).tolist(), exact
/// ([3.141593], True)
#[pyfunction]
#[pyo3(signature = (omega, q, p, target, delta))]
pub fn Subproblem3<'py>(
    py: Python<'py>,
    omega: &Any<'py>,
    q: &Any<'py>,
    p: &Any<'py>,
    target: &Any<'py>,
    delta: &Any<'py>,
) -> PyResult<Bound<'py, PyTuple>> {
    const F: &str = "Subproblem3";
    let (w, q, p, t) = (
        vec3(omega, F, "omega")?,
        vec3(q, F, "q")?,
        vec3(p, F, "p")?,
        vec3(target, F, "target")?,
    );
    let delta = scalar(delta, F, "delta")?;
    one_angle(py, subproblem3(&w, &q, &p, &t, delta).map_err(to_py)?)
}

/// Subproblem4(omega, q, h, p, d) -> (angles, exact, continuum)
///
/// Paden–Kahan subproblem 4 (docs/SPEC.md §11.2): the angles theta with
/// h^T Rot(omega, q, theta) p = d (h normalised): 0-2 floats in (-pi, pi] (the least-squares
/// one, exact False, when none is exact); continuum when the left side does not depend on
/// theta (0.0 returned).
///
/// Raises DimensionMismatch (an argument that is not a 3-vector), InvalidArgument (a NaN or
/// infinity, a zero omega or h).
///
/// >>> import numpy as np
/// >>> angles, exact, _ = Subproblem4([0, 0, 1], [0, 0, 0], [0, 1, 0], [1, 0, 0], 1.0)
/// >>> np.round(angles, 6).tolist(), exact
/// ([1.570796], True)
#[pyfunction]
#[pyo3(signature = (omega, q, h, p, d))]
pub fn Subproblem4<'py>(
    py: Python<'py>,
    omega: &Any<'py>,
    q: &Any<'py>,
    h: &Any<'py>,
    p: &Any<'py>,
    d: &Any<'py>,
) -> PyResult<Bound<'py, PyTuple>> {
    const F: &str = "Subproblem4";
    let (w, q, h, p) = (
        vec3(omega, F, "omega")?,
        vec3(q, F, "q")?,
        vec3(h, F, "h")?,
        vec3(p, F, "p")?,
    );
    let d = scalar(d, F, "d")?;
    one_angle(py, subproblem4(&w, &q, &h, &p, d).map_err(to_py)?)
}

/// `tolerance=`: the detection tolerance τ (`None`: the default 1e-6); the crate checks it.
fn options(obj: Option<&Any<'_>>, function: &str) -> PyResult<AnalyticIkOptions> {
    match obj.filter(|o| !o.is_none()) {
        None => Ok(AnalyticIkOptions::default()),
        Some(o) => Ok(AnalyticIkOptions {
            detection_tolerance: scalar(o, function, "tolerance")?,
        }),
    }
}

/// The solutions as `(theta, exact, continuum)`: (k, 6) float64 and two (k,) bool arrays.
fn result<'py>(py: Python<'py>, sols: &[AnalyticIkSolution]) -> PyResult<Bound<'py, PyTuple>> {
    // SAFETY: the new array is C-contiguous and not yet shared; every entry is written next.
    let theta = unsafe { PyArray2::<f64>::new(py, [sols.len(), 6], false) };
    let out = unsafe { theta.as_slice_mut() }.expect("a new array is contiguous");
    for (row, s) in out.chunks_exact_mut(6).zip(sols) {
        row.copy_from_slice(&s.theta);
    }
    let exact = PyArray1::from_iter(py, sols.iter().map(|s| s.exact));
    let continuum = PyArray1::from_iter(py, sols.iter().map(|s| s.continuum));
    PyTuple::new(
        py,
        [theta.into_any(), exact.into_any(), continuum.into_any()],
    )
}

/// Every inverse-kinematics solution of a 6R arm whose axes fall in a covered family
/// (docs/SPEC.md §11; Modern Robotics §6.1), by chaining the Paden–Kahan subproblems:
/// at most 8 solutions, each refined on the actual chain and flagged.
///
/// AnalyticIkSolver(screws, M, lower=None, upper=None, form="space", tolerance=1e-6):
/// screws is Slist (form="space", Eq. 4.14) or Blist (form="body", Eq. 4.16), 6x6 (every
/// joint revolute of zero pitch); M the 4x4 home configuration; lower/upper the 6 joint
/// limits (None or -inf/+inf for an unbounded side; solutions are wrapped by whole turns
/// into them where a turn does it); tolerance the detection tolerance of the family tests,
/// in (0, 1e-2]. The family is detected once, here: family is one of
/// "spherical_wrist_two_parallel", "spherical_wrist_two_intersecting" (PUMA-type, most
/// industrial arms) and "three_parallel_two_intersecting" (the UR family).
///
/// Raises DimensionMismatch (screws not 6 rows, limits not n entries, M not 4x4),
/// InvalidArgument (a NaN or infinity in M or the screws, a NaN limit, lower > upper, a
/// tolerance outside (0, 1e-2], a joint that is not revolute of zero pitch, n != 6 or a
/// chain of no covered family: the message names the tests that failed).
///
/// The solver is immutable; solve releases the GIL, and several threads may solve on one
/// solver at once.
///
/// >>> import numpy as np
/// >>> import modern_robotics_rs as mr
/// >>> W1, W2, L1, L2, H1, H2 = 0.109, 0.082, 0.425, 0.392, 0.089, 0.095
/// >>> M = np.array([[-1, 0, 0, L1 + L2], [0, 0, 1, W1 + W2], [0, 1, 0, H1 - H2], [0, 0, 0, 1]])
/// >>> Slist = np.array([[0, 0, 1, 0, 0, 0], [0, 1, 0, -H1, 0, 0], [0, 1, 0, -H1, 0, L1],
/// ...                   [0, 1, 0, -H1, 0, L1 + L2], [0, 0, -1, -W1, L1 + L2, 0],
/// ...                   [0, 1, 0, H2 - H1, 0, L1 + L2]]).T
/// >>> solver = mr.AnalyticIkSolver(Slist, M)
/// >>> solver.family
/// 'three_parallel_two_intersecting'
/// >>> T = mr.FKinSpace(M, Slist, [0.4, -1.1, 1.3, -0.9, 1.2, 0.3])
/// >>> theta, exact, continuum = solver.solve(T)
/// >>> theta.shape, bool(exact.all()), bool(continuum.any())
/// ((8, 6), True, False)
/// >>> all(np.allclose(mr.FKinSpace(M, Slist, th), T, atol=1e-9) for th in theta)
/// True
#[pyclass(name = "AnalyticIkSolver", module = "modern_robotics_rs", frozen)]
pub struct PyAnalyticIkSolver {
    solver: AnalyticIkSolver,
    form: IkForm,
}

impl PyAnalyticIkSolver {
    /// The solver of `Robot.analytic_ik_solver` / `AnalyticIkSolver.from_robot`.
    pub(crate) fn for_robot(
        robot: &modern_robotics::Robot,
        tolerance: Option<&Any<'_>>,
    ) -> PyResult<Self> {
        const F: &str = "AnalyticIkSolver.from_robot";
        let opts = options(tolerance, F)?;
        Ok(PyAnalyticIkSolver {
            solver: AnalyticIkSolver::from_robot(robot, opts).map_err(to_py)?,
            form: IkForm::Space,
        })
    }
}

#[pymethods]
impl PyAnalyticIkSolver {
    #[new]
    #[pyo3(signature = (screws, M, lower=None, upper=None, form=None, tolerance=None))]
    #[pyo3(text_signature = "(screws, M, lower=None, upper=None, form='space', tolerance=1e-06)")]
    fn new(
        screws: &Any<'_>,
        M: &Any<'_>,
        lower: Option<&Any<'_>>,
        upper: Option<&Any<'_>>,
        form: Option<&Any<'_>>,
        tolerance: Option<&Any<'_>>,
    ) -> PyResult<Self> {
        const F: &str = "AnalyticIkSolver";
        let form = parse_form(form, F)?;
        let list = match form {
            IkForm::Space => "Slist",
            IkForm::Body => "Blist",
        };
        // Shapes first, from the arrays' shapes, with the crate's messages.
        check_chain_shapes("AnalyticIkSolver::new", screws, list, lower, upper)?;
        let s = dmat(screws, F, list)?;
        let m = mat4(M, F, "M")?;
        let n = s.ncols();
        let lo = limit_arg(lower, F, "lower", n, f64::NEG_INFINITY)?;
        let hi = limit_arg(upper, F, "upper", n, f64::INFINITY)?;
        let opts = options(tolerance, F)?;
        let solver = AnalyticIkSolver::new(form, &m, &s, &lo, &hi, opts).map_err(to_py)?;
        Ok(PyAnalyticIkSolver { solver, form })
    }

    /// from_robot(robot, tolerance=1e-6) -> AnalyticIkSolver
    ///
    /// The analytic solver of robot's chain (its M, Slist and URDF position limits;
    /// continuous joints unbounded). Raises InvalidArgument when the robot is not a 6R
    /// chain of a covered family.
    #[staticmethod]
    #[pyo3(signature = (robot, tolerance=None))]
    #[pyo3(text_signature = "(robot, tolerance=1e-06)")]
    fn from_robot(
        robot: &Bound<'_, crate::robot::PyRobot>,
        tolerance: Option<&Any<'_>>,
    ) -> PyResult<Self> {
        Self::for_robot(&robot.get().robot, tolerance)
    }

    /// The detected family's name (str): "spherical_wrist_two_parallel",
    /// "spherical_wrist_two_intersecting" or "three_parallel_two_intersecting".
    #[getter]
    fn family(&self) -> &'static str {
        self.solver.family().name()
    }

    /// Number of joints, 6 (int).
    #[getter]
    fn dof(&self) -> usize {
        self.solver.dof()
    }

    /// "space" or "body": the form of the screw axes the solver was built from.
    #[getter]
    fn form(&self) -> &'static str {
        form_name(self.form)
    }

    /// The detection tolerance in force (float).
    #[getter]
    fn tolerance(&self) -> f64 {
        self.solver.options().detection_tolerance
    }

    /// The lower joint limits, (6,) (-inf where unbounded).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.solver.lower())
    }

    /// The upper joint limits, (6,) (+inf where unbounded).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.solver.upper())
    }

    /// solve(T, *, reference=None, within_limits=False) -> (theta, exact, continuum)
    ///
    /// Every solution of T(theta) = T (4x4 in SE(3)): theta is (k, 6), one solution per row
    /// (k <= 8), exact and continuum (k,) bool arrays. exact: FK(theta) meets T within
    /// 1e-9 s (otherwise a least-squares answer: T out of reach); continuum: a free angle
    /// (a wrist singularity), this row being one representative. reference (6 joint values)
    /// sorts the rows by their distance to it (stable) and gives a free angle its value;
    /// within_limits=True keeps only the rows within the limits (possibly none: k = 0).
    /// The GIL is released while solving.
    ///
    /// Raises DimensionMismatch (T not 4x4, reference not 6 entries), InvalidArgument (a NaN
    /// or infinity in T or reference, T not a rigid transform).
    #[pyo3(signature = (T, *, reference=None, within_limits=false))]
    fn solve<'py>(
        &self,
        py: Python<'py>,
        T: &Any<'py>,
        reference: Option<&Any<'py>>,
        within_limits: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        const F: &str = "AnalyticIkSolver.solve";
        let t = mat4(T, F, "T")?;
        let reference = reference
            .filter(|r| !r.is_none())
            .map(|r| -> PyResult<Vec<f64>> {
                // A vector of another length is the crate's DimensionMismatch; a huge one
                // is refused from its shape before it is copied.
                if let Some(len) = crate::convert::peek_len(r) {
                    modern_robotics::checks::entries(
                        "AnalyticIkSolver::solve",
                        "reference",
                        len,
                        self.solver.dof(),
                        "the chain",
                        "joints",
                    )
                    .map_err(to_py)?;
                }
                Ok(dvec(r, F, "reference")?.data.into())
            })
            .transpose()?;
        let solver = &self.solver;
        let mut sols = [AnalyticIkSolution {
            theta: [0.0; 6],
            exact: false,
            continuum: false,
            within_limits: false,
        }; ANALYTIC_IK_MAX_SOLUTIONS];
        let k = py
            .allow_threads(|| {
                WORKSPACE.with(|ws| {
                    let mut ws = ws.borrow_mut();
                    if ws.capacity() < ANALYTIC_IK_MAX_SOLUTIONS {
                        ws.reserve(ANALYTIC_IK_MAX_SOLUTIONS);
                    }
                    let query = AnalyticIkQuery {
                        reference: reference.as_deref(),
                        within_limits_only: within_limits,
                    };
                    solver.solve_into(&t, &query, &mut ws)?;
                    let k = ws.len().min(ANALYTIC_IK_MAX_SOLUTIONS);
                    sols[..k].copy_from_slice(&ws[..k]);
                    Ok::<usize, modern_robotics::Error>(k)
                })
            })
            .map_err(to_py)?;
        result(py, &sols[..k])
    }

    fn __repr__(&self) -> String {
        format!(
            "AnalyticIkSolver(family={:?}, form={:?})",
            self.solver.family().name(),
            form_name(self.form)
        )
    }
}

/// IKinAnalytic(Slist, M, T) -> (theta, exact, continuum)
///
/// One-shot analytic IK in the space form without limits (an AnalyticIkSolver built for
/// one call): every solution of T(theta) = T, as AnalyticIkSolver.solve returns them.
/// Raises as AnalyticIkSolver and its solve do.
///
/// >>> import numpy as np
/// >>> import modern_robotics_rs as mr
/// >>> W1, W2, L1, L2, H1, H2 = 0.109, 0.082, 0.425, 0.392, 0.089, 0.095
/// >>> M = np.array([[-1, 0, 0, L1 + L2], [0, 0, 1, W1 + W2], [0, 1, 0, H1 - H2], [0, 0, 0, 1]])
/// >>> Slist = np.array([[0, 0, 1, 0, 0, 0], [0, 1, 0, -H1, 0, 0], [0, 1, 0, -H1, 0, L1],
/// ...                   [0, 1, 0, -H1, 0, L1 + L2], [0, 0, -1, -W1, L1 + L2, 0],
/// ...                   [0, 1, 0, H2 - H1, 0, L1 + L2]]).T
/// >>> theta0 = np.array([0.4, -1.1, 1.3, -0.9, 1.2, 0.3])
/// >>> theta, exact, _ = mr.IKinAnalytic(Slist, M, mr.FKinSpace(M, Slist, theta0))
/// >>> len(theta), bool(np.abs(theta - theta0).max(axis=1).min() < 1e-9)
/// (8, True)
#[pyfunction]
#[pyo3(signature = (Slist, M, T))]
pub fn IKinAnalytic<'py>(
    py: Python<'py>,
    Slist: &Any<'py>,
    M: &Any<'py>,
    T: &Any<'py>,
) -> PyResult<Bound<'py, PyTuple>> {
    const F: &str = "IKinAnalytic";
    check_chain_shapes(F, Slist, "Slist", None, None)?;
    let s = dmat(Slist, F, "Slist")?;
    let m = mat4(M, F, "M")?;
    let t = mat4(T, F, "T")?;
    let sols = py
        .allow_threads(|| ikin_analytic(&s, &m, &t))
        .map_err(to_py)?;
    result(py, &sols)
}

/// Registers the classes and functions of this module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyAnalyticIkSolver>()?;
    m.add_function(wrap_pyfunction!(Subproblem1, m)?)?;
    m.add_function(wrap_pyfunction!(Subproblem2, m)?)?;
    m.add_function(wrap_pyfunction!(Subproblem3, m)?)?;
    m.add_function(wrap_pyfunction!(Subproblem4, m)?)?;
    m.add_function(wrap_pyfunction!(IKinAnalytic, m)?)?;
    Ok(())
}
