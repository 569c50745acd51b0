//! `Model`: the crate's reusable robot model as a Python class, with per-state methods and
//! batched forms over arrays of states.
//!
//! The batched methods take N states as N x n arrays (one state per row), release the GIL,
//! split the rows across rayon's worker threads (each worker has its own copy of the
//! model's workspace) and write every row with the same code as the per-state method, so
//! row k of a batched result is bit-identical to the per-state call on row k. They write
//! into `out=` (a C-contiguous, writeable float64 array of exactly the result's shape) when
//! given, and return it; otherwise into a new array. A batch with several results (the
//! dynamics derivatives) returns a tuple of arrays and takes `out=` as a tuple of as many
//! such arrays; one run of the batch runner writes them all. `threads=k` runs on a pool of k
//! threads (built on first use and kept for the next calls); by default rayon's global
//! pool (one thread per core, or `RAYON_NUM_THREADS`). The rows are dealt out in blocks of
//! consecutive rows, about four per thread (at least 32 rows each): each block clones the
//! model once and runs its rows in a plain loop, so the cost of scheduling is a few tasks
//! per call, not one per row.
//!
//! `threads` is None or an integer in 1..=256 (InvalidArgument otherwise, before any
//! thread starts). Every input is shape-checked from its array shape before it is copied,
//! and every copy and new output is reserved fallibly (InvalidArgument "too large to
//! allocate"), so a broadcast view of 10^12 states is an error, not an abort. While the
//! workers run, the calling thread looks for a pending signal every 50 ms: Ctrl-C stops the
//! workers at their next row and raises KeyboardInterrupt (an `out=` array is then partly
//! written, as on any other error).

#![allow(non_snake_case)]

use modern_robotics::model::Model;
use modern_robotics::Error;
use nalgebra::{DMatrix, Vector3, Vector6};
use numpy::ndarray::Ix2;
use numpy::{PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyRuntimeError;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyInt, PyList, PyTuple};
use rayon::prelude::*;
use rayon::ThreadPool;
use std::borrow::Cow;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::convert::{
    array, count, dmat, dvec, glist, mat4, mlist, new_array, out_mat, out_vec, peek, scalar,
    try_buffer, vec3,
};
use crate::errors::{dimension_mismatch, invalid_argument, to_py};

type Any<'py> = Bound<'py, PyAny>;
type Mat<'py> = Bound<'py, PyArray2<f64>>;

/// An open chain prepared once for many kinematics and dynamics evaluations.
///
/// Model(M, Slist, Mlist, Glist): M the 4x4 home configuration of the end-effector, Slist
/// the 6xn space screw axes (columns), Mlist the n+1 4x4 link frames M_{i-1,i} (at the
/// centres of mass, the last one the end-effector), Glist the n 6x6 spatial inertias.
/// The per-state methods compute what FKinSpace, JacobianSpace, InverseDynamics,
/// MassMatrix, ForwardDynamics, InverseDynamicsDerivatives, ForwardDynamicsDerivatives and
/// EulerStepDerivatives compute (to rounding); the *_batch methods do the same over N
/// states at once, on every core, bit-identical to the per-state methods (the derivatives'
/// batches return a tuple of arrays, and take out= as a tuple of arrays).
#[pyclass(name = "Model", module = "modern_robotics_rs")]
pub struct PyModel {
    model: Model,
}

/// A batched input: N x `cols` rows, as a row-major slice (borrowed when the array is
/// already C-contiguous float64, copied otherwise).
struct Rows<'a> {
    data: Cow<'a, [f64]>,
}

/// The number of rows N of a batched input that must be N x `cols`, from its shape (no
/// copy); DimensionMismatch for another shape.
fn batch_rows(shape: &[usize], function: &str, name: &str, cols: usize) -> PyResult<usize> {
    if shape.len() != 2 || shape[1] != cols {
        return Err(dimension_mismatch(format!(
            "{function}: {name} must be an N x {cols} array (got shape {shape:?})"
        )));
    }
    Ok(shape[0])
}

/// [`batch_rows`] of an argument, from its array shape when it is an array (before it is
/// converted or copied); None when it is not an array yet (a list: converted first).
fn peek_rows(obj: &Any<'_>, function: &str, name: &str, cols: usize) -> PyResult<Option<usize>> {
    match peek(obj) {
        Some((ndim, shape)) => batch_rows(&shape[..ndim], function, name, cols).map(Some),
        None => Ok(None),
    }
}

fn rows_of<'a>(
    a: &'a numpy::PyReadonlyArrayDyn<'_, f64>,
    function: &str,
    name: &str,
    cols: usize,
) -> PyResult<Rows<'a>> {
    let v = a.as_array();
    let n = batch_rows(v.shape(), function, name, cols)?;
    // Borrowed only when C-ordered (as_slice also accepts Fortran order, in the wrong order).
    let data = match a.as_slice() {
        Ok(s) if a.is_c_contiguous() => Cow::Borrowed(s),
        _ => {
            // A copy (a broadcast view of 10^12 rows, say), reserved fallibly.
            let mut d = try_buffer(n.saturating_mul(cols), function, name, v.shape())?;
            d.extend(v.into_dimensionality::<Ix2>().expect("2-D").iter().copied());
            Cow::Owned(d)
        }
    };
    Ok(Rows { data })
}

/// `Ftip` of a batched dynamics call: one 6-vector for every state, or N x 6.
enum Wrenches<'a> {
    One(Vector6<f64>),
    Each(Rows<'a>),
}

impl Wrenches<'_> {
    fn at(&self, k: usize) -> Vector6<f64> {
        match self {
            Wrenches::One(f) => *f,
            Wrenches::Each(r) => Vector6::from_column_slice(&r.data[6 * k..6 * k + 6]),
        }
    }
}

fn check_rows(function: &str, name: &str, got: usize, want: usize) -> PyResult<()> {
    if got != want {
        return Err(dimension_mismatch(format!(
            "{function}: {name} has {got} rows but thetamat has {want}"
        )));
    }
    Ok(())
}

/// The output array of a batch (`Model`'s and `IkSolver.solve_batch`): `out` checked, or a
/// new C-ordered array of `shape`.
pub(crate) fn output<'py>(
    py: Python<'py>,
    out: Option<Bound<'py, PyAny>>,
    shape: &[usize],
    function: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    match out {
        None => new_array(py, shape, function, "the result"),
        Some(o) => {
            let a = o.downcast_into::<PyArrayDyn<f64>>().map_err(|_| {
                PyTypeError::new_err(format!("{function}: out must be a float64 numpy array"))
            })?;
            if a.shape() != shape {
                return Err(dimension_mismatch(format!(
                    "{function}: out has shape {:?} but the result has shape {shape:?}",
                    a.shape()
                )));
            }
            if !a.is_c_contiguous() {
                return Err(invalid_argument(format!(
                    "{function}: out must be C-contiguous"
                )));
            }
            Ok(a)
        }
    }
}

/// The fewest rows of a block, so that a block's set-up (a copy of the model and its
/// workspace) stays small beside its work.
const MIN_BLOCK_ROWS: usize = 32;

/// Blocks per thread: a few, so that the work stays balanced when one thread is slowed
/// (another process on its core) while the others take the remaining blocks.
const BLOCKS_PER_THREAD: usize = 4;

/// The pools of `threads=k` built so far, kept for the next calls (a pool's threads start
/// once, not on every call). At most `POOL_CACHE` sizes are kept; beyond that a pool is
/// built for the call and dropped after it.
static POOLS: Mutex<Vec<(usize, Arc<ThreadPool>)>> = Mutex::new(Vec::new());
const POOL_CACHE: usize = 16;

/// The most threads a batch may ask for.
pub(crate) const MAX_THREADS: u64 = 256;

/// `threads=` of a batch: None (rayon's global pool, one thread per CPU) or an integer in
/// 1..=256; anything else is InvalidArgument (TypeError for a non-integer), checked before
/// any thread starts.
pub(crate) fn threads_arg(obj: Option<&Any<'_>>, function: &str) -> PyResult<Option<usize>> {
    let Some(o) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    let outside = |shown: String| {
        invalid_argument(format!(
            "{function}: threads = {shown} must be an integer in 1..{MAX_THREADS}, or None for \
             one thread per CPU"
        ))
    };
    // Python integers of any size (2**70, -1) are reported as they are; other numbers go
    // through `count` (integral floats, NumPy integers).
    let t = if o.is_instance_of::<PyInt>() && !o.is_instance_of::<PyBool>() {
        match o.extract::<i128>() {
            Ok(t) if (1..=MAX_THREADS as i128).contains(&t) => t as u64,
            _ => return Err(outside(o.str()?.to_string())),
        }
    } else {
        count(o, function, "threads")?
    };
    if t == 0 || t > MAX_THREADS {
        return Err(outside(t.to_string()));
    }
    Ok(Some(t as usize))
}

/// The pool of `threads` (from [`threads_arg`]): None for rayon's global pool; a pool of
/// that many threads otherwise, built on first use and kept for the next calls.
pub(crate) fn pool(threads: Option<usize>, function: &str) -> PyResult<Option<Arc<ThreadPool>>> {
    let t = match threads {
        None => return Ok(None),
        Some(t) => t,
    };
    let mut pools = POOLS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, p)) = pools.iter().find(|(k, _)| *k == t) {
        return Ok(Some(Arc::clone(p)));
    }
    let p = rayon::ThreadPoolBuilder::new()
        .num_threads(t)
        .thread_name(|i| format!("modern_robotics_rs-{i}"))
        .build()
        .map(Arc::new)
        .map_err(|e| {
            invalid_argument(format!(
                "{function}: threads = {t}: cannot start the threads ({e})"
            ))
        })?;
    if pools.len() < POOL_CACHE {
        pools.push((t, Arc::clone(&p)));
    }
    Ok(Some(p))
}

/// How often a long call (a batch, an IK solve) looks for a pending signal such as Ctrl-C:
/// well within the 100 ms docs/SPEC.md §9 allows.
pub(crate) const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// The exception of a pending signal (KeyboardInterrupt for Ctrl-C, or whatever its Python
/// handler raises), from a thread that released the GIL; None when there is none. Python
/// runs signal handlers in the main thread only: elsewhere this is always None.
pub(crate) fn pending_signal() -> Option<PyErr> {
    Python::with_gil(|py| py.check_signals().err())
}

/// Runs `work` on `pool` (rayon's global pool if None) while this thread, which has released
/// the GIL, looks for a pending signal every [`SIGNAL_POLL`]. On a signal it sets `stop`
/// (which the workers read between rows or targets, and then end early) and, once `work`
/// has returned, returns the signal's exception instead of the result.
pub(crate) fn run_polled<'a, R: Send + 'a>(
    pool: Option<&ThreadPool>,
    stop: &AtomicBool,
    work: impl FnOnce() -> R + Send + 'a,
) -> PyResult<R> {
    let (tx, rx) = mpsc::sync_channel(1);
    let wait = |s: &rayon::Scope<'a>| {
        s.spawn(move |_| {
            // The receiver waits for this one message.
            let _ = tx.send(work());
        });
        let mut signal: Option<PyErr> = None;
        loop {
            match rx.recv_timeout(SIGNAL_POLL) {
                Ok(r) => return signal.map_or(Ok(r), Err),
                Err(RecvTimeoutError::Timeout) => {
                    if signal.is_none() {
                        signal = pending_signal();
                        if signal.is_some() {
                            stop.store(true, Ordering::Relaxed);
                        }
                    }
                }
                // The work panicked: the scope re-raises its panic when it ends.
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(signal.unwrap_or_else(|| {
                        PyRuntimeError::new_err("a worker thread of the batch failed")
                    }))
                }
            }
        }
    };
    match pool {
        None => rayon::in_place_scope(wait),
        Some(p) => p.in_place_scope(wait),
    }
}

/// Why a batch ended early: the lowest failing row and its error, or a signal.
pub(crate) enum BatchError {
    /// Row k failed with this error.
    Row(usize, Error),
    /// A signal arrived (its exception).
    Signal(PyErr),
}

/// The one batch runner of the package (every `Model.*_batch` and `IkSolver.solve_batch`):
/// runs `body(state, scratch, k, chunk, stopped)` for every row k with its output chunk of
/// `stride` entries, on `pool` (rayon's global pool if None), in blocks of consecutive rows,
/// each block with its own copy of `proto` (a `Model`, an `IkSolver`) and of `scratch()`,
/// looking for a signal meanwhile ([`run_polled`]; the workers stop at the next row, and a
/// body that runs long, an IK solve, polls `stopped`). Returns the error of the lowest
/// failing row, if any (a block stops at its first failing row), or the signal's.
pub(crate) fn run_rows<T, S, F>(
    proto: &T,
    pool: Option<&ThreadPool>,
    out: &mut [f64],
    stride: usize,
    scratch: impl Fn() -> S + Sync + Send,
    body: F,
) -> Result<(), BatchError>
where
    T: Clone + Sync,
    F: Fn(&mut T, &mut S, usize, &mut [f64], &dyn Fn() -> bool) -> modern_robotics::Result<()>
        + Sync
        + Send,
{
    if stride == 0 || out.is_empty() {
        return Ok(());
    }
    let rows = out.len() / stride;
    let threads = pool.map_or_else(rayon::current_num_threads, |p| p.current_num_threads());
    let block = rows
        .div_ceil(BLOCKS_PER_THREAD * threads.max(1))
        .max(MIN_BLOCK_ROWS);
    let stop = AtomicBool::new(false);
    let stop_ref = &stop;
    let stopped = move || stop_ref.load(Ordering::Relaxed);
    let work = move || {
        out.par_chunks_mut(stride * block)
            .enumerate()
            .filter_map(|(b, rows_out)| {
                let mut m = proto.clone();
                let mut s = scratch();
                for (r, chunk) in rows_out.chunks_mut(stride).enumerate() {
                    if stopped() {
                        return None;
                    }
                    let k = b * block + r;
                    if let Err(e) = body(&mut m, &mut s, k, chunk, &stopped) {
                        return Some((k, e));
                    }
                }
                None
            })
            .min_by_key(|(k, _)| *k)
    };
    match run_polled(pool, &stop, work) {
        Err(signal) => Err(BatchError::Signal(signal)),
        Ok(Some((k, e))) => Err(BatchError::Row(k, e)),
        Ok(None) => Ok(()),
    }
}

/// A batch's error as an exception of the row's category, naming the row
/// (`"{function}: {row} {k}: ..."`, `row` being "state" or "target"); a signal's exception as
/// it is.
pub(crate) fn batch_error(function: &str, row: &str, e: BatchError) -> PyErr {
    let (k, e) = match e {
        BatchError::Signal(signal) => return signal,
        BatchError::Row(k, e) => (k, e),
    };
    let py_err = to_py(e);
    Python::with_gil(|py| {
        let msg = py_err.value(py).to_string();
        let cls = py_err.get_type(py);
        PyErr::from_type(cls, format!("{function}: {row} {k}: {msg}"))
    })
}

fn copy_row_major(m: &DMatrix<f64>, chunk: &mut [f64]) {
    let c = m.ncols();
    for i in 0..m.nrows() {
        for j in 0..c {
            chunk[i * c + j] = m[(i, j)];
        }
    }
}

#[pymethods]
impl PyModel {
    #[new]
    #[pyo3(signature = (M, Slist, Mlist, Glist))]
    fn new(M: &Any<'_>, Slist: &Any<'_>, Mlist: &Any<'_>, Glist: &Any<'_>) -> PyResult<Self> {
        const F: &str = "Model";
        let m = mat4(M, F, "M")?;
        let s = dmat(Slist, F, "Slist")?;
        let ml = mlist(Mlist, F, "Mlist")?;
        let gl = glist(Glist, F, "Glist")?;
        Ok(PyModel {
            model: Model::new(&m, &s, &ml, &gl).map_err(to_py)?,
        })
    }

    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    fn __repr__(&self) -> String {
        format!("Model(dof={})", self.model.dof())
    }

    /// fkin_space(thetalist) -> ndarray 4x4
    ///
    /// Forward kinematics in the space frame, T = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M (Eq. 4.14).
    #[pyo3(signature = (thetalist))]
    fn fkin_space<'py>(
        &self,
        py: Python<'py>,
        thetalist: &Any<'py>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let th = dvec(thetalist, "Model.fkin_space", "thetalist")?;
        Ok(out_mat(
            py,
            &self.model.fkin_space(th.as_slice()).map_err(to_py)?,
        ))
    }

    /// jacobian_space(thetalist) -> ndarray 6xn
    ///
    /// The space Jacobian J_s(θ) (Eq. 5.11).
    #[pyo3(signature = (thetalist))]
    fn jacobian_space<'py>(
        &self,
        py: Python<'py>,
        thetalist: &Any<'py>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let th = dvec(thetalist, "Model.jacobian_space", "thetalist")?;
        let mut js = DMatrix::zeros(6, self.model.dof());
        self.model
            .jacobian_space_into(th.as_slice(), &mut js)
            .map_err(to_py)?;
        Ok(out_mat(py, &js))
    }

    /// inverse_dynamics(thetalist, dthetalist, ddthetalist, g, Ftip) -> ndarray (n,)
    ///
    /// τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip by the RNEA (Eqs. 8.50–8.56).
    #[pyo3(signature = (thetalist, dthetalist, ddthetalist, g, Ftip))]
    fn inverse_dynamics<'py>(
        &mut self,
        py: Python<'py>,
        thetalist: &Any<'py>,
        dthetalist: &Any<'py>,
        ddthetalist: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        const F: &str = "Model.inverse_dynamics";
        let th = dvec(thetalist, F, "thetalist")?;
        let dth = dvec(dthetalist, F, "dthetalist")?;
        let ddth = dvec(ddthetalist, F, "ddthetalist")?;
        let g = vec3(g, F, "g")?;
        let ftip = crate::convert::vec6(Ftip, F, "Ftip")?;
        let mut tau = nalgebra::DVector::zeros(self.model.dof());
        self.model
            .inverse_dynamics_into(
                th.as_slice(),
                dth.as_slice(),
                ddth.as_slice(),
                &g,
                &ftip,
                tau.as_mut_slice(),
            )
            .map_err(to_py)?;
        Ok(out_vec(py, &tau))
    }

    /// mass_matrix(thetalist) -> ndarray nxn
    ///
    /// The joint-space mass matrix M(θ) (Eq. 8.1), by the composite-rigid-body algorithm.
    #[pyo3(signature = (thetalist))]
    fn mass_matrix<'py>(
        &mut self,
        py: Python<'py>,
        thetalist: &Any<'py>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let th = dvec(thetalist, "Model.mass_matrix", "thetalist")?;
        let n = self.model.dof();
        let mut m = DMatrix::zeros(n, n);
        self.model
            .mass_matrix_into(th.as_slice(), &mut m)
            .map_err(to_py)?;
        Ok(out_mat(py, &m))
    }

    /// forward_dynamics(thetalist, dthetalist, taulist, g, Ftip) -> ndarray (n,)
    ///
    /// θ̈ from Eq. 8.1 by the articulated-body algorithm. Raises Singular if M(θ) is not
    /// positive definite.
    #[pyo3(signature = (thetalist, dthetalist, taulist, g, Ftip))]
    fn forward_dynamics<'py>(
        &mut self,
        py: Python<'py>,
        thetalist: &Any<'py>,
        dthetalist: &Any<'py>,
        taulist: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        const F: &str = "Model.forward_dynamics";
        let th = dvec(thetalist, F, "thetalist")?;
        let dth = dvec(dthetalist, F, "dthetalist")?;
        let tau = dvec(taulist, F, "taulist")?;
        let g = vec3(g, F, "g")?;
        let ftip = crate::convert::vec6(Ftip, F, "Ftip")?;
        let mut dd = nalgebra::DVector::zeros(self.model.dof());
        self.model
            .forward_dynamics_into(
                th.as_slice(),
                dth.as_slice(),
                tau.as_slice(),
                &g,
                &ftip,
                dd.as_mut_slice(),
            )
            .map_err(to_py)?;
        Ok(out_vec(py, &dd))
    }

    /// inverse_dynamics_derivatives(thetalist, dthetalist, ddthetalist, g, Ftip)
    /// -> (dtau_dtheta ndarray nxn, dtau_ddtheta ndarray nxn)
    ///
    /// What InverseDynamicsDerivatives computes: the partial derivatives of the RNEA's τ
    /// (Eqs. 8.50–8.56), entry (i, k) = ∂τ_i/∂θ_k and ∂τ_i/∂θ̇_k. Allocation-free after the
    /// first call.
    #[pyo3(signature = (thetalist, dthetalist, ddthetalist, g, Ftip))]
    fn inverse_dynamics_derivatives<'py>(
        &mut self,
        py: Python<'py>,
        thetalist: &Any<'py>,
        dthetalist: &Any<'py>,
        ddthetalist: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
    ) -> PyResult<(Mat<'py>, Mat<'py>)> {
        const F: &str = "Model.inverse_dynamics_derivatives";
        let th = dvec(thetalist, F, "thetalist")?;
        let dth = dvec(dthetalist, F, "dthetalist")?;
        let ddth = dvec(ddthetalist, F, "ddthetalist")?;
        let g = vec3(g, F, "g")?;
        let ftip = crate::convert::vec6(Ftip, F, "Ftip")?;
        let n = self.model.dof();
        let (mut dq, mut dqd) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        self.model
            .inverse_dynamics_derivatives_into(
                th.as_slice(),
                dth.as_slice(),
                ddth.as_slice(),
                &g,
                &ftip,
                &mut dq,
                &mut dqd,
            )
            .map_err(to_py)?;
        Ok((out_mat(py, &dq), out_mat(py, &dqd)))
    }

    /// forward_dynamics_derivatives(thetalist, dthetalist, taulist, g, Ftip)
    /// -> (dddtheta_dtheta ndarray nxn, dddtheta_ddtheta ndarray nxn,
    ///     dddtheta_dtau ndarray nxn)
    ///
    /// What ForwardDynamicsDerivatives computes: ∂θ̈/∂θ, ∂θ̈/∂θ̇ and ∂θ̈/∂τ = M(θ)⁻¹ of θ̈ from
    /// Eq. 8.1. Raises Singular where forward_dynamics does.
    #[pyo3(signature = (thetalist, dthetalist, taulist, g, Ftip))]
    fn forward_dynamics_derivatives<'py>(
        &mut self,
        py: Python<'py>,
        thetalist: &Any<'py>,
        dthetalist: &Any<'py>,
        taulist: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
    ) -> PyResult<(Mat<'py>, Mat<'py>, Mat<'py>)> {
        const F: &str = "Model.forward_dynamics_derivatives";
        let th = dvec(thetalist, F, "thetalist")?;
        let dth = dvec(dthetalist, F, "dthetalist")?;
        let tau = dvec(taulist, F, "taulist")?;
        let g = vec3(g, F, "g")?;
        let ftip = crate::convert::vec6(Ftip, F, "Ftip")?;
        let n = self.model.dof();
        let mut dq = DMatrix::zeros(n, n);
        let mut dqd = DMatrix::zeros(n, n);
        let mut minv = DMatrix::zeros(n, n);
        self.model
            .forward_dynamics_derivatives_into(
                th.as_slice(),
                dth.as_slice(),
                tau.as_slice(),
                &g,
                &ftip,
                &mut dq,
                &mut dqd,
                &mut minv,
            )
            .map_err(to_py)?;
        Ok((out_mat(py, &dq), out_mat(py, &dqd), out_mat(py, &minv)))
    }

    /// euler_step_derivatives(thetalist, dthetalist, taulist, g, Ftip, dt)
    /// -> (A ndarray 2nx2n, B ndarray 2nxn)
    ///
    /// What EulerStepDerivatives computes: A = ∂x⁺/∂x and B = ∂x⁺/∂τ of one Euler step
    /// x⁺ = (θ + dt·θ̇, θ̇ + dt·θ̈) of the forward dynamics, x = (θ, θ̇). Raises Singular
    /// where forward_dynamics does, InvalidArgument unless dt > 0.
    #[pyo3(signature = (thetalist, dthetalist, taulist, g, Ftip, dt))]
    #[allow(clippy::too_many_arguments)]
    fn euler_step_derivatives<'py>(
        &mut self,
        py: Python<'py>,
        thetalist: &Any<'py>,
        dthetalist: &Any<'py>,
        taulist: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
        dt: &Any<'py>,
    ) -> PyResult<(Mat<'py>, Mat<'py>)> {
        const F: &str = "Model.euler_step_derivatives";
        let th = dvec(thetalist, F, "thetalist")?;
        let dth = dvec(dthetalist, F, "dthetalist")?;
        let tau = dvec(taulist, F, "taulist")?;
        let g = vec3(g, F, "g")?;
        let ftip = crate::convert::vec6(Ftip, F, "Ftip")?;
        let dt = scalar(dt, F, "dt")?;
        let n = self.model.dof();
        let (mut a, mut b) = (DMatrix::zeros(2 * n, 2 * n), DMatrix::zeros(2 * n, n));
        self.model
            .euler_step_derivatives_into(
                th.as_slice(),
                dth.as_slice(),
                tau.as_slice(),
                &g,
                &ftip,
                dt,
                &mut a,
                &mut b,
            )
            .map_err(to_py)?;
        Ok((out_mat(py, &a), out_mat(py, &b)))
    }

    /// fkin_space_batch(thetamat, out=None, threads=None) -> ndarray Nx4x4
    ///
    /// fkin_space of each row of thetamat (N x n), on every core.
    #[pyo3(signature = (thetamat, out=None, threads=None))]
    fn fkin_space_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        const F: &str = "Model.fkin_space_batch";
        let n = self.model.dof();
        peek_rows(thetamat, F, "thetamat", n)?;
        let threads = threads_arg(threads, F)?;
        let a = array(thetamat, F, "thetamat")?;
        let rows = batch_rows(a.as_array().shape(), F, "thetamat", n)?;
        let res = output(py, out, &[rows, 4, 4], F)?;
        let th = rows_of(&a, F, "thetamat", n)?;
        let pool = pool(threads, F)?;
        {
            let mut w = res
                .try_readwrite()
                .map_err(|e| invalid_argument(format!("{F}: out: {e}")))?;
            let o = w.as_slice_mut().expect("C-contiguous");
            let model = &self.model;
            let data: &[f64] = &th.data;
            py.allow_threads(|| {
                run_rows(
                    model,
                    pool.as_deref(),
                    o,
                    16,
                    || (),
                    |m, _, k, chunk, _| {
                        let t = m.fkin_space(&data[k * n..(k + 1) * n])?;
                        for i in 0..4 {
                            for j in 0..4 {
                                chunk[4 * i + j] = t[(i, j)];
                            }
                        }
                        Ok(())
                    },
                )
            })
            .map_err(|e| batch_error(F, "state", e))?;
        }
        Ok(res)
    }

    /// jacobian_space_batch(thetamat, out=None, threads=None) -> ndarray Nx6xn
    ///
    /// jacobian_space of each row of thetamat (N x n), on every core.
    #[pyo3(signature = (thetamat, out=None, threads=None))]
    fn jacobian_space_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        const F: &str = "Model.jacobian_space_batch";
        let n = self.model.dof();
        peek_rows(thetamat, F, "thetamat", n)?;
        let threads = threads_arg(threads, F)?;
        let a = array(thetamat, F, "thetamat")?;
        let rows = batch_rows(a.as_array().shape(), F, "thetamat", n)?;
        let res = output(py, out, &[rows, 6, n], F)?;
        let th = rows_of(&a, F, "thetamat", n)?;
        let pool = pool(threads, F)?;
        {
            let mut w = res
                .try_readwrite()
                .map_err(|e| invalid_argument(format!("{F}: out: {e}")))?;
            let o = w.as_slice_mut().expect("C-contiguous");
            let model = &self.model;
            let data: &[f64] = &th.data;
            py.allow_threads(|| {
                run_rows(
                    model,
                    pool.as_deref(),
                    o,
                    6 * n,
                    || DMatrix::zeros(6, n),
                    |m, js, k, chunk, _| {
                        m.jacobian_space_into(&data[k * n..(k + 1) * n], js)?;
                        copy_row_major(js, chunk);
                        Ok(())
                    },
                )
            })
            .map_err(|e| batch_error(F, "state", e))?;
        }
        Ok(res)
    }

    /// mass_matrix_batch(thetamat, out=None, threads=None) -> ndarray Nxnxn
    ///
    /// mass_matrix of each row of thetamat (N x n), on every core.
    #[pyo3(signature = (thetamat, out=None, threads=None))]
    fn mass_matrix_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        const F: &str = "Model.mass_matrix_batch";
        let n = self.model.dof();
        peek_rows(thetamat, F, "thetamat", n)?;
        let threads = threads_arg(threads, F)?;
        let a = array(thetamat, F, "thetamat")?;
        let rows = batch_rows(a.as_array().shape(), F, "thetamat", n)?;
        let res = output(py, out, &[rows, n, n], F)?;
        let th = rows_of(&a, F, "thetamat", n)?;
        let pool = pool(threads, F)?;
        {
            let mut w = res
                .try_readwrite()
                .map_err(|e| invalid_argument(format!("{F}: out: {e}")))?;
            let o = w.as_slice_mut().expect("C-contiguous");
            let model = &self.model;
            let data: &[f64] = &th.data;
            py.allow_threads(|| {
                run_rows(
                    model,
                    pool.as_deref(),
                    o,
                    n * n,
                    || DMatrix::zeros(n, n),
                    |m, mm, k, chunk, _| {
                        m.mass_matrix_into(&data[k * n..(k + 1) * n], mm)?;
                        copy_row_major(mm, chunk);
                        Ok(())
                    },
                )
            })
            .map_err(|e| batch_error(F, "state", e))?;
        }
        Ok(res)
    }

    /// inverse_dynamics_batch(thetamat, dthetamat, ddthetamat, g, Ftip, out=None,
    /// threads=None) -> ndarray Nxn
    ///
    /// inverse_dynamics of each row of thetamat, dthetamat, ddthetamat (N x n); g a
    /// 3-vector, Ftip a 6-vector for every state or an N x 6 array. On every core.
    #[pyo3(signature = (thetamat, dthetamat, ddthetamat, g, Ftip, out=None, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn inverse_dynamics_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        dthetamat: &Any<'py>,
        ddthetamat: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        const F: &str = "Model.inverse_dynamics_batch";
        self.dynamics_batch(
            py,
            F,
            thetamat,
            dthetamat,
            ddthetamat,
            "dthetamat",
            "ddthetamat",
            g,
            Ftip,
            out,
            threads,
            Dyn::Inverse,
        )
        .map(|mut r| r.remove(0))
    }

    /// forward_dynamics_batch(thetamat, dthetamat, taumat, g, Ftip, out=None,
    /// threads=None) -> ndarray Nxn
    ///
    /// forward_dynamics of each row of thetamat, dthetamat, taumat (N x n); g a 3-vector,
    /// Ftip a 6-vector for every state or an N x 6 array. On every core. Raises Singular
    /// (naming the first singular state) if a mass matrix is not positive definite.
    #[pyo3(signature = (thetamat, dthetamat, taumat, g, Ftip, out=None, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn forward_dynamics_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        dthetamat: &Any<'py>,
        taumat: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        const F: &str = "Model.forward_dynamics_batch";
        self.dynamics_batch(
            py,
            F,
            thetamat,
            dthetamat,
            taumat,
            "dthetamat",
            "taumat",
            g,
            Ftip,
            out,
            threads,
            Dyn::Forward,
        )
        .map(|mut r| r.remove(0))
    }

    /// inverse_dynamics_derivatives_batch(thetamat, dthetamat, ddthetamat, g, Ftip, out=None,
    /// threads=None) -> (ndarray Nxnxn, ndarray Nxnxn)
    ///
    /// inverse_dynamics_derivatives of each row of thetamat, dthetamat, ddthetamat (N x n);
    /// g a 3-vector, Ftip a 6-vector for every state or an N x 6 array; out a tuple of two
    /// arrays. On every core.
    #[pyo3(signature = (thetamat, dthetamat, ddthetamat, g, Ftip, out=None, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn inverse_dynamics_derivatives_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        dthetamat: &Any<'py>,
        ddthetamat: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        const F: &str = "Model.inverse_dynamics_derivatives_batch";
        let r = self.dynamics_batch(
            py,
            F,
            thetamat,
            dthetamat,
            ddthetamat,
            "dthetamat",
            "ddthetamat",
            g,
            Ftip,
            out,
            threads,
            Dyn::InverseDerivatives,
        )?;
        PyTuple::new(py, r)
    }

    /// forward_dynamics_derivatives_batch(thetamat, dthetamat, taumat, g, Ftip, out=None,
    /// threads=None) -> (ndarray Nxnxn, ndarray Nxnxn, ndarray Nxnxn)
    ///
    /// forward_dynamics_derivatives of each row of thetamat, dthetamat, taumat (N x n); g a
    /// 3-vector, Ftip a 6-vector for every state or an N x 6 array; out a tuple of three
    /// arrays. On every core. Raises Singular naming the first singular state.
    #[pyo3(signature = (thetamat, dthetamat, taumat, g, Ftip, out=None, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn forward_dynamics_derivatives_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        dthetamat: &Any<'py>,
        taumat: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        const F: &str = "Model.forward_dynamics_derivatives_batch";
        let r = self.dynamics_batch(
            py,
            F,
            thetamat,
            dthetamat,
            taumat,
            "dthetamat",
            "taumat",
            g,
            Ftip,
            out,
            threads,
            Dyn::ForwardDerivatives,
        )?;
        PyTuple::new(py, r)
    }

    /// euler_step_derivatives_batch(thetamat, dthetamat, taumat, g, Ftip, dt, out=None,
    /// threads=None) -> (ndarray Nx2nx2n, ndarray Nx2nxn)
    ///
    /// euler_step_derivatives of each row of thetamat, dthetamat, taumat (N x n) with one
    /// dt; g a 3-vector, Ftip a 6-vector for every state or an N x 6 array; out a tuple of
    /// two arrays. On every core. InvalidArgument unless dt > 0 (before any work); Singular
    /// naming the first singular state.
    #[pyo3(signature = (thetamat, dthetamat, taumat, g, Ftip, dt, out=None, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn euler_step_derivatives_batch<'py>(
        &self,
        py: Python<'py>,
        thetamat: &Any<'py>,
        dthetamat: &Any<'py>,
        taumat: &Any<'py>,
        g: &Any<'py>,
        Ftip: &Any<'py>,
        dt: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        const F: &str = "Model.euler_step_derivatives_batch";
        let dt = scalar(dt, F, "dt")?;
        let r = self.dynamics_batch(
            py,
            F,
            thetamat,
            dthetamat,
            taumat,
            "dthetamat",
            "taumat",
            g,
            Ftip,
            out,
            threads,
            Dyn::EulerStepDerivatives(dt),
        )?;
        PyTuple::new(py, r)
    }
}

/// What a batched dynamics call computes per row (θ, θ̇, x): x = θ̈ (inverse) or τ (the
/// others).
#[derive(Clone, Copy)]
enum Dyn {
    Inverse,
    Forward,
    InverseDerivatives,
    ForwardDerivatives,
    EulerStepDerivatives(f64),
}

impl Dyn {
    /// The shape of each output's row (the result of one state), for n joints.
    fn row_shapes(self, n: usize) -> Vec<[usize; 2]> {
        match self {
            Dyn::Inverse | Dyn::Forward => vec![[n, 1]],
            Dyn::InverseDerivatives => vec![[n, n]; 2],
            Dyn::ForwardDerivatives => vec![[n, n]; 3],
            Dyn::EulerStepDerivatives(_) => vec![[2 * n, 2 * n], [2 * n, n]],
        }
    }
}

/// The outputs of a batch with several results (a tuple of arrays): `out` a tuple or list
/// of as many arrays, each checked by [`output`]; new arrays otherwise.
fn outputs<'py>(
    py: Python<'py>,
    out: Option<Bound<'py, PyAny>>,
    shapes: &[Vec<usize>],
    function: &str,
) -> PyResult<Vec<Bound<'py, PyArrayDyn<f64>>>> {
    if shapes.len() == 1 {
        return Ok(vec![output(py, out, &shapes[0], function)?]);
    }
    let Some(o) = out.filter(|o| !o.is_none()) else {
        return shapes
            .iter()
            .map(|s| output(py, None, s, function))
            .collect();
    };
    let k = shapes.len();
    let wrong = || {
        PyTypeError::new_err(format!(
            "{function}: out must be a tuple of {k} float64 numpy arrays"
        ))
    };
    let items: Vec<Bound<'py, PyAny>> = if let Ok(t) = o.downcast::<PyTuple>() {
        t.iter().collect()
    } else if let Ok(l) = o.downcast::<PyList>() {
        l.iter().collect()
    } else {
        return Err(wrong());
    };
    if items.len() != k {
        return Err(wrong());
    }
    items
        .into_iter()
        .zip(shapes)
        .map(|(a, s)| output(py, Some(a), s, function))
        .collect()
}

/// A further output of a batch beside the one [`run_rows`] deals out: `rows` rows of
/// `stride` numbers, row k written only by the body that runs row k.
struct RowsOut {
    ptr: *mut f64,
    stride: usize,
    rows: usize,
}

// SAFETY: the rows are disjoint and each is written by one body call only (see `with_row`).
unsafe impl Send for RowsOut {}
unsafe impl Sync for RowsOut {}

impl RowsOut {
    fn new(data: &mut [f64], stride: usize) -> RowsOut {
        RowsOut {
            ptr: data.as_mut_ptr(),
            stride,
            rows: data.len().checked_div(stride).unwrap_or(0),
        }
    }

    /// Runs `f` on row k.
    ///
    /// # Safety
    /// The buffer given to [`RowsOut::new`] outlives every call, is not otherwise accessed
    /// meanwhile, and no two calls with the same k overlap (the body of [`run_rows`] runs
    /// each row once).
    unsafe fn with_row(&self, k: usize, f: impl FnOnce(&mut [f64])) {
        assert!(k < self.rows, "row {k} of {}", self.rows);
        // SAFETY: row k lies inside the buffer (k < rows), and, by the contract above, no
        // other reference to it is live.
        f(unsafe { std::slice::from_raw_parts_mut(self.ptr.add(k * self.stride), self.stride) })
    }
}

impl PyModel {
    /// The shared body of the batched dynamics calls: rows (θ, θ̇, x) with x = θ̈ (inverse
    /// dynamics and its derivatives) or τ (the others); one output array per result of
    /// `kind`, all written by one [`run_rows`] (the first as its output, the others row by
    /// row beside it).
    #[allow(clippy::too_many_arguments)]
    fn dynamics_batch<'py>(
        &self,
        py: Python<'py>,
        function: &'static str,
        thetamat: &Any<'py>,
        dthetamat: &Any<'py>,
        xmat: &Any<'py>,
        dname: &str,
        xname: &str,
        g: &Any<'py>,
        ftip: &Any<'py>,
        out: Option<Bound<'py, PyAny>>,
        threads: Option<&Any<'py>>,
        kind: Dyn,
    ) -> PyResult<Vec<Bound<'py, PyArrayDyn<f64>>>> {
        let f = function;
        let n = self.model.dof();
        // The shapes of the arrays first, from their shapes: nothing is copied before they
        // agree.
        let rows = peek_rows(thetamat, f, "thetamat", n)?;
        for (obj, name) in [(dthetamat, dname), (xmat, xname)] {
            if let (Some(want), Some(got)) = (rows, peek_rows(obj, f, name, n)?) {
                check_rows(f, name, got, want)?;
            }
        }
        if let (Some(want), Some((2, shape))) = (rows, peek(ftip)) {
            check_rows(f, "Ftip", batch_rows(&shape[..2], f, "Ftip", 6)?, want)?;
        }
        let threads = threads_arg(threads, f)?;
        let a0 = array(thetamat, f, "thetamat")?;
        let rows = batch_rows(a0.as_array().shape(), f, "thetamat", n)?;
        let a1 = array(dthetamat, f, dname)?;
        check_rows(
            f,
            dname,
            batch_rows(a1.as_array().shape(), f, dname, n)?,
            rows,
        )?;
        let a2 = array(xmat, f, xname)?;
        check_rows(
            f,
            xname,
            batch_rows(a2.as_array().shape(), f, xname, n)?,
            rows,
        )?;
        let g: Vector3<f64> = vec3(g, f, "g")?;
        let a3 = array(ftip, f, "Ftip")?;
        let one_wrench = a3.as_array().ndim() == 1;
        if !one_wrench {
            check_rows(
                f,
                "Ftip",
                batch_rows(a3.as_array().shape(), f, "Ftip", 6)?,
                rows,
            )?;
        }
        let row_shapes = kind.row_shapes(n);
        let shapes: Vec<Vec<usize>> = row_shapes
            .iter()
            .map(|&[r, c]| match kind {
                Dyn::Inverse | Dyn::Forward => vec![rows, r],
                _ => vec![rows, r, c],
            })
            .collect();
        let res = outputs(py, out, &shapes, f)?;
        // The domain (dt > 0) after every shape, before any copy or work.
        if let Dyn::EulerStepDerivatives(dt) = kind {
            modern_robotics::checks::dt(f, dt).map_err(crate::errors::to_py)?;
        }
        // The copies (of inputs that are not C-ordered float64), after every shape agrees.
        let th = rows_of(&a0, f, "thetamat", n)?;
        let dth = rows_of(&a1, f, dname, n)?;
        let x = rows_of(&a2, f, xname, n)?;
        let wrenches = if one_wrench {
            Wrenches::One(crate::convert::vec6(ftip, f, "Ftip")?)
        } else {
            Wrenches::Each(rows_of(&a3, f, "Ftip", 6)?)
        };
        let pool = pool(threads, f)?;
        {
            let mut guards = res
                .iter()
                .map(|r| {
                    r.try_readwrite()
                        .map_err(|e| invalid_argument(format!("{f}: out: {e}")))
                })
                .collect::<PyResult<Vec<_>>>()?;
            let (first, others) = guards.split_first_mut().expect("one output at least");
            let o = first.as_slice_mut().expect("C-contiguous");
            let extra: Vec<RowsOut> = others
                .iter_mut()
                .zip(&row_shapes[1..])
                .map(|(w, &[r, c])| RowsOut::new(w.as_slice_mut().expect("C-contiguous"), r * c))
                .collect();
            let [r0, c0] = row_shapes[0];
            let model = &self.model;
            let (th, dth, x, wrenches) = (&th.data[..], &dth.data[..], &x.data[..], &wrenches);
            let (extra, row_shapes) = (&extra[..], &row_shapes[..]);
            py.allow_threads(|| {
                run_rows(
                    model,
                    pool.as_deref(),
                    o,
                    r0 * c0,
                    || match kind {
                        Dyn::Inverse | Dyn::Forward => Vec::new(),
                        _ => row_shapes
                            .iter()
                            .map(|&[r, c]| DMatrix::zeros(r, c))
                            .collect(),
                    },
                    |m, s: &mut Vec<DMatrix<f64>>, k, chunk, _| {
                        let r = k * n..(k + 1) * n;
                        let (t, d, xr) = (&th[r.clone()], &dth[r.clone()], &x[r]);
                        let ft = wrenches.at(k);
                        match (kind, &mut s[..]) {
                            (Dyn::Inverse, _) => {
                                return m.inverse_dynamics_into(t, d, xr, &g, &ft, chunk)
                            }
                            (Dyn::Forward, _) => {
                                return m.forward_dynamics_into(t, d, xr, &g, &ft, chunk)
                            }
                            (Dyn::InverseDerivatives, [a, b]) => {
                                m.inverse_dynamics_derivatives_into(t, d, xr, &g, &ft, a, b)?
                            }
                            (Dyn::ForwardDerivatives, [a, b, c]) => {
                                m.forward_dynamics_derivatives_into(t, d, xr, &g, &ft, a, b, c)?
                            }
                            (Dyn::EulerStepDerivatives(dt), [a, b]) => {
                                m.euler_step_derivatives_into(t, d, xr, &g, &ft, dt, a, b)?
                            }
                            _ => unreachable!("one scratch matrix per output"),
                        }
                        copy_row_major(&s[0], chunk);
                        for (e, mat) in extra.iter().zip(&s[1..]) {
                            // SAFETY: `extra` borrows the outputs' buffers for the whole
                            // run, and run_rows runs the body of row k once.
                            unsafe { e.with_row(k, |row| copy_row_major(mat, row)) };
                        }
                        Ok(())
                    },
                )
            })
            .map_err(|e| batch_error(f, "state", e))?;
        }
        Ok(res)
    }
}
