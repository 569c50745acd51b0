//! `Robot`: an open chain imported from URDF (or read from the project's robot JSON), in the
//! textbook's form, as a Python class over the crate's `modern_robotics::Robot`.
//!
//! Every matrix property returns a new float64 array (the robot itself never changes), so
//! the properties go straight into the reference-shaped functions:
//! `mr.InverseDynamics(θ, θ̇, θ̈, robot.g, Ftip, robot.Mlist, robot.Glist, robot.Slist)`.
//! Position limits that a joint does not have (continuous joints) are `-inf`/`+inf`, and so
//! are velocity and effort limits the URDF does not give, as the C++ and C surfaces report
//! them: `np.clip(θ, robot.lower, robot.upper)` and `θ <= robot.upper` work as written.

#![allow(non_snake_case)]

use modern_robotics::{read_urdf_file, InertiaCheck, Robot, UrdfOptions};
use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::exceptions::{PyOSError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes, PyDict, PyString, PyTuple};

use crate::convert::{out_mat, out_vec, scalar};
use crate::errors::{invalid_argument, to_py};
use crate::model::PyModel;

/// The function name of import errors raised here (the crate's own carry the same).
const URDF: &str = "RobotFromURDF";

/// An open chain in Modern Robotics form: M, Slist, Blist, Mlist, Glist, g and the names,
/// types and limits of its joints.
///
/// Build it with Robot.from_urdf(text, base=None, tip=None, lock=None),
/// Robot.from_urdf_file(path, ...) or Robot.from_json(text). Every matrix is in the base
/// link's frame {0} (the space frame); gravity is g = [0, 0, -9.81] in that frame.
#[pyclass(name = "Robot", module = "modern_robotics_rs", frozen)]
pub struct PyRobot {
    pub(crate) robot: Robot,
}

/// A `str` argument, or `None` for Python `None`; anything else is a `TypeError`.
fn opt_str(obj: Option<&Bound<'_, PyAny>>, function: &str, name: &str) -> PyResult<Option<String>> {
    match obj {
        None => Ok(None),
        Some(o) if o.is_none() => Ok(None),
        Some(o) => match o.downcast::<PyString>() {
            Ok(s) => Ok(Some(s.to_cow()?.into_owned())),
            Err(_) => Err(PyTypeError::new_err(format!(
                "{function}: {name} must be a str or None (got {})",
                o.get_type().name()?
            ))),
        },
    }
}

/// The document argument of `from_urdf`/`from_json`: a `str`.
fn text_arg<'a>(obj: &'a Bound<'_, PyAny>, function: &str) -> PyResult<std::borrow::Cow<'a, str>> {
    if let Ok(s) = obj.downcast::<PyString>() {
        return s.to_cow();
    }
    let hint = if obj.is_instance_of::<PyBytes>() || obj.is_instance_of::<PyByteArray>() {
        " (decode the bytes first, e.g. data.decode(\"utf-8\"); for a file use from_urdf_file)"
    } else {
        ""
    };
    Err(PyTypeError::new_err(format!(
        "{function}: text must be a str (got {}){hint}",
        obj.get_type().name()?
    )))
}

/// The `inertia=` keyword: `"strict"` (default, also for `None`) or `"as_is"`.
fn inertia_check(obj: Option<&Bound<'_, PyAny>>) -> PyResult<InertiaCheck> {
    match opt_str(obj, URDF, "inertia")?.as_deref() {
        None | Some("strict") => Ok(InertiaCheck::Strict),
        Some("as_is") => Ok(InertiaCheck::AsIs),
        Some(other) => Err(invalid_argument(format!(
            "{URDF}: inertia = {:?} is not \"strict\" or \"as_is\"",
            other.chars().take(64).collect::<String>()
        ))),
    }
}

/// Base, tip, locked joints and the inertia check as the crate's options.
fn urdf_options(
    base: Option<&Bound<'_, PyAny>>,
    tip: Option<&Bound<'_, PyAny>>,
    lock: Option<&Bound<'_, PyAny>>,
    inertia: Option<&Bound<'_, PyAny>>,
) -> PyResult<UrdfOptions> {
    let mut opts = UrdfOptions::new().inertia(inertia_check(inertia)?);
    if let Some(b) = opt_str(base, URDF, "base")? {
        opts = opts.base(b);
    }
    if let Some(t) = opt_str(tip, URDF, "tip")? {
        opts = opts.tip(t);
    }
    match lock {
        None => {}
        Some(l) if l.is_none() => {}
        Some(l) => {
            let d = l.downcast::<PyDict>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{URDF}: lock must be a dict of joint name -> value (got {})",
                    l.get_type()
                        .name()
                        .map(|n| n.to_string())
                        .unwrap_or_default()
                ))
            })?;
            for (k, v) in d.iter() {
                let name = match k.downcast::<PyString>() {
                    Ok(s) => s.to_cow()?.into_owned(),
                    Err(_) => {
                        return Err(PyTypeError::new_err(format!(
                            "{URDF}: lock keys must be joint names (str), got {}",
                            k.get_type().name()?
                        )))
                    }
                };
                let value = scalar(&v, URDF, &format!("lock[{name:?}]"))?;
                opts = opts.lock(name, value);
            }
        }
    }
    Ok(opts)
}

/// An `OSError` as Python's `open` raises it: the subclass of the errno
/// (`FileNotFoundError`, `PermissionError`, `IsADirectoryError`, ...) with `filename` set.
fn os_error(py: Python<'_>, e: std::io::Error, path: &std::path::Path) -> PyErr {
    let shown = path.display().to_string();
    match e.raw_os_error() {
        Some(code) => {
            let strerror = py
                .import("os")
                .and_then(|os| os.getattr("strerror")?.call1((code,))?.extract::<String>())
                .unwrap_or_else(|_| e.to_string());
            PyOSError::new_err((code, strerror, shown))
        }
        None => PyOSError::new_err(format!("{shown}: {e}")),
    }
}

/// Limits with `None` (unbounded) as `bound`.
fn limits<'py>(py: Python<'py>, list: &[Option<f64>], bound: f64) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_iter(py, list.iter().map(|x| x.unwrap_or(bound)))
}

/// A list of D×D matrices as a new k×D×D array.
pub(crate) fn frames<'py, const D: usize>(
    py: Python<'py>,
    list: &[nalgebra::SMatrix<f64, D, D>],
) -> Bound<'py, PyArray3<f64>> {
    let a = Array3::from_shape_fn((list.len(), D, D), |(k, i, j)| list[k][(i, j)]);
    a.into_pyarray(py)
}

#[pymethods]
impl PyRobot {
    /// from_urdf(text, base=None, tip=None, lock=None, inertia="strict") -> Robot
    ///
    /// Imports the chain from link `base` (default: the root link) to link `tip` (default:
    /// the single leaf below the base) of the URDF document `text` (a str). `lock` maps
    /// joints off the chain (fingers, a second arm) to the values they are held at
    /// (default 0; finite and within the joint's limits). `inertia="strict"` makes a
    /// non-physical inertia on a link that carries dynamics an error naming the link;
    /// `inertia="as_is"` loads it as written (any other value: InvalidArgument). Raises
    /// InvalidArgument naming the element and its line for a
    /// malformed document (not XML, an unknown link, a cycle, a floating joint on the
    /// chain, a revolute joint without <limit>, elements nested more than 64 deep, ...),
    /// TypeError if text is not a str.
    #[staticmethod]
    #[pyo3(signature = (text, base=None, tip=None, lock=None, inertia=None))]
    fn from_urdf(
        text: &Bound<'_, PyAny>,
        base: Option<&Bound<'_, PyAny>>,
        tip: Option<&Bound<'_, PyAny>>,
        lock: Option<&Bound<'_, PyAny>>,
        inertia: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let text = text_arg(text, URDF)?;
        let opts = urdf_options(base, tip, lock, inertia)?;
        let robot = Robot::from_urdf_with(&text, &opts).map_err(to_py)?;
        Ok(PyRobot { robot })
    }

    /// from_urdf_file(path, base=None, tip=None, lock=None, inertia="strict") -> Robot
    ///
    /// Reads the URDF file at `path` (a str or os.PathLike) and imports it as from_urdf
    /// does. A path that does not exist or cannot be opened raises OSError as open() does
    /// (FileNotFoundError, PermissionError, ...); a path that is not a regular file (a
    /// directory, a FIFO, a device: refused without blocking), a file larger than 64 MiB
    /// and a file that is not UTF-8 text raise InvalidArgument.
    #[staticmethod]
    #[pyo3(signature = (path, base=None, tip=None, lock=None, inertia=None))]
    fn from_urdf_file(
        py: Python<'_>,
        path: &Bound<'_, PyAny>,
        base: Option<&Bound<'_, PyAny>>,
        tip: Option<&Bound<'_, PyAny>>,
        lock: Option<&Bound<'_, PyAny>>,
        inertia: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let p: std::path::PathBuf = path.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "{URDF}: path must be a str or os.PathLike (got {})",
                path.get_type()
                    .name()
                    .map(|n| n.to_string())
                    .unwrap_or_default()
            ))
        })?;
        let opts = urdf_options(base, tip, lock, inertia)?;
        // The crate's reader: the operating system's errors stay OSError; its own refusals
        // (not a regular file, too large, not UTF-8) are InvalidArgument.
        let text = read_urdf_file(&p).map_err(|e| {
            if e.raw_os_error().is_some() {
                os_error(py, e, &p)
            } else {
                invalid_argument(format!("{URDF}: {e}"))
            }
        })?;
        let robot = Robot::from_urdf_with(&text, &opts).map_err(to_py)?;
        Ok(PyRobot { robot })
    }

    /// from_json(text) -> Robot
    ///
    /// Reads the robot JSON that to_json() and the mr-urdf tool write (keys name, base,
    /// tip, n, joints, types, M, Slist, Blist, Mlist, Glist, lower, upper, velocity,
    /// effort, g). Raises InvalidArgument for text that is not such JSON,
    /// DimensionMismatch when the shapes disagree with n.
    #[staticmethod]
    #[pyo3(signature = (text))]
    fn from_json(text: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = text_arg(text, "Robot.from_json")?;
        Ok(PyRobot {
            robot: Robot::from_json(&text).map_err(to_py)?,
        })
    }

    /// to_json() -> str
    ///
    /// The robot as JSON (docs/SPEC.md §8.9): matrices as row-major nested lists, null
    /// for an unbounded limit, numbers in shortest round-trip form, so
    /// Robot.from_json(robot.to_json()) == robot.
    fn to_json(&self) -> String {
        self.robot.to_json()
    }

    /// The robot's name (the name attribute of <robot>).
    #[getter]
    fn name(&self) -> &str {
        self.robot.name()
    }

    /// The base link: the space frame {0} of every matrix.
    #[getter]
    fn base(&self) -> &str {
        self.robot.base()
    }

    /// The tip link: the end-effector frame of M.
    #[getter]
    fn tip(&self) -> &str {
        self.robot.tip()
    }

    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// Names of the n joints, from the base to the tip (list of str).
    #[getter]
    fn joints(&self) -> Vec<String> {
        self.robot.joints().to_vec()
    }

    /// Types of the n joints: "revolute", "continuous" or "prismatic" (list of str).
    #[getter]
    fn types(&self) -> Vec<&'static str> {
        self.robot.types().iter().map(|t| t.as_str()).collect()
    }

    /// M: the home configuration of the tip frame in {0}, 4x4 (Eq. 4.13's M).
    #[getter]
    fn M<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        out_mat(py, self.robot.m())
    }

    /// Slist: the space-frame screw axes, 6xn, one [omega; v] per column (Eq. 4.14).
    #[getter]
    fn Slist<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        out_mat(py, self.robot.slist())
    }

    /// Blist: the body-frame screw axes [Ad_{M^-1}] Slist, 6xn (Eq. 4.16).
    #[getter]
    fn Blist<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        out_mat(py, self.robot.blist())
    }

    /// Mlist: the n+1 frames M_{i-1,i} between consecutive link frames (at the centres of
    /// mass), the last one the tip frame relative to {n}; an (n+1)x4x4 array, as
    /// InverseDynamics, MassMatrix, ForwardDynamics, ... take it.
    #[getter]
    fn Mlist<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        frames(py, self.robot.mlist())
    }

    /// Glist: the n spatial inertias diag(I_com, m I3) in frame {i+1}, an nx6x6 array
    /// (Eq. 8.32).
    #[getter]
    fn Glist<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        frames(py, self.robot.glist())
    }

    /// g: gravity in {0}, (3,): [0, 0, -9.81] for an imported robot.
    #[getter]
    fn g<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out_vec(py, self.robot.g())
    }

    /// Lower position limits, (n,); -inf where the joint has none (continuous joints).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        limits(py, self.robot.lower(), f64::NEG_INFINITY)
    }

    /// Upper position limits, (n,); +inf where the joint has none (continuous joints).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        limits(py, self.robot.upper(), f64::INFINITY)
    }

    /// Velocity limits, (n,); +inf where the URDF gives none.
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        limits(py, self.robot.velocity(), f64::INFINITY)
    }

    /// Effort limits, (n,); +inf where the URDF gives none.
    #[getter]
    fn effort<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        limits(py, self.robot.effort(), f64::INFINITY)
    }

    /// model() -> Model
    ///
    /// The chain as a Model(M, Slist, Mlist, Glist), for repeated and batched kinematics
    /// and dynamics.
    fn model<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyModel>> {
        let r = &self.robot;
        let args = (
            out_mat(py, r.m()),
            out_mat(py, r.slist()),
            frames(py, r.mlist()),
            frames(py, r.glist()),
        );
        Ok(py.get_type::<PyModel>().call1(args)?.downcast_into()?)
    }

    /// ik_solver(form="space", **options) -> IkSolver
    ///
    /// An IkSolver for this chain with the URDF's position limits (continuous joints
    /// unbounded): IkSolver.from_robot(robot, form, **options).
    #[pyo3(signature = (form=None, **options))]
    #[pyo3(
        text_signature = "($self, form='space', *, tolerance=1e-05, eomg=None, ev=None, max_time=0.005, max_iterations=None, seed=24301, analytic_seeds=False)"
    )]
    fn ik_solver(
        &self,
        form: Option<&Bound<'_, PyAny>>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<crate::ik::PyIkSolver> {
        crate::ik::PyIkSolver::for_robot(&self.robot, form, options)
    }

    /// analytic_ik_solver(tolerance=1e-6) -> AnalyticIkSolver
    ///
    /// The AnalyticIkSolver of this chain (M, Slist and the URDF's position limits,
    /// continuous joints unbounded): AnalyticIkSolver.from_robot(robot, tolerance). Raises
    /// InvalidArgument unless the chain is a 6R arm of a covered family.
    #[pyo3(signature = (tolerance=None))]
    #[pyo3(text_signature = "($self, tolerance=1e-06)")]
    fn analytic_ik_solver(
        &self,
        tolerance: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<crate::analytic_ik::PyAnalyticIkSolver> {
        crate::analytic_ik::PyAnalyticIkSolver::for_robot(&self.robot, tolerance)
    }

    fn __repr__(&self) -> String {
        let r = &self.robot;
        format!(
            "Robot(name={:?}, base={:?}, tip={:?}, dof={})",
            r.name(),
            r.base(),
            r.tip(),
            r.dof()
        )
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.robot == other.robot
    }

    /// Pickling (and copy.copy/deepcopy) through the JSON form, which keeps every double.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let from_json = slf.get_type().getattr("from_json")?;
        let args = PyTuple::new(py, [slf.get().robot.to_json()])?;
        PyTuple::new(py, [from_json, args.into_any()])
    }
}
