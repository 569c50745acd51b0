//! Shared pieces of the benchmarks of `modern_robotics` (the "rust" and "rust_model"
//! columns of `make bench`) and of its C ABI `modern_robotics_capi` (the "capi" and
//! "capi_model" columns): the states file, the pre-timing checks ([`native`], [`capi`]),
//! the interleaved driver's worker protocol ([`worker`], binary `mr_bench_worker`) and the
//! criterion configuration of the `cargo bench` targets.
//!
//! Every harness reads the one states file, `build/bench/states.json`, written by
//! `bench/python/make_states.py` (the same random states for every contestant), checks each
//! state against the Python reference's outputs stored in that file, and only then times.
//! The clock is the thread's CPU time ([`ThreadCpuTime`]), like the Google Benchmark
//! harnesses' `cpu_time` and the Python harness's `time.thread_time`, so that the other
//! processes of a shared machine do not inflate the numbers.

#![deny(missing_docs)]

use std::path::PathBuf;

pub mod capi;
pub mod native;
pub mod worker;

/// The reusable model, `modern_robotics::model` (re-exported for the benches).
pub use modern_robotics::model;

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::Throughput;
use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};
use serde_json::Value;

/// Tolerance of the pre-timing check: `|actual − expected| ≤ TOL · max(1, |expected|)`.
pub const TOL: f64 = 1e-9;
/// IKinSpace's angles are checked to the fixtures' 1e-6 (the Newton iterates stop at the
/// tolerance, not at a unique value).
pub const IK_TOL: f64 = 1e-6;
/// The central-difference contestants of the derivative rows (`rust_model_fd` here, the
/// reference's own `python` column) are checked to 1e-5 relative above 1: a float central
/// difference of step [`FD_STEP`] agrees with the 34-digit values only to ~1e-8 (ID) and
/// ~2e-6 (FD) on these states (truncation ~h², rounding ~ε/h, and `∂θ̈/∂θ` of the Panda
/// reaches 10³).
pub const FD_TOL: f64 = 1e-5;
/// The step of those central differences (about ε^⅓, the usual choice).
pub const FD_STEP: f64 = 1e-6;

/// The Python reference's outputs on every state.
#[derive(Debug, Clone)]
pub struct Expected {
    /// MatrixExp6(se3mat).
    pub exp6: Vec<Matrix4<f64>>,
    /// MatrixLog6(T).
    pub log6: Vec<Matrix4<f64>>,
    /// FKinSpace(M, Slist, thetalist).
    pub fk: Vec<Matrix4<f64>>,
    /// JacobianSpace(Slist, thetalist).
    pub jac: Vec<DMatrix<f64>>,
    /// IKinSpace(Slist, M, Tsd, thetalist0, eomg, ev): the angles.
    pub ik: Vec<DVector<f64>>,
    /// IKinSpace: success (true on every state: make_states.py redraws the others).
    pub ik_success: Vec<bool>,
    /// InverseDynamics(thetalist, dthetalist, ddthetalist, g, 0, Mlist, Glist, Slist).
    pub id: Vec<DVector<f64>>,
    /// MassMatrix(thetalist, Mlist, Glist, Slist).
    pub mass: Vec<DMatrix<f64>>,
    /// ForwardDynamics(thetalist, dthetalist, taulist, g, 0, Mlist, Glist, Slist).
    pub fd: Vec<DVector<f64>>,
    /// InverseDynamicsDerivatives at (thetalist, dthetalist, ddthetalist): ∂τ/∂θ
    /// (34-digit values of `bench/python/derivative_oracle.py`, not the reference's).
    pub idd_dtheta: Vec<DMatrix<f64>>,
    /// ∂τ/∂θ̇.
    pub idd_ddtheta: Vec<DMatrix<f64>>,
    /// ForwardDynamicsDerivatives at (thetalist, dthetalist, taulist): ∂θ̈/∂θ.
    pub fdd_dtheta: Vec<DMatrix<f64>>,
    /// ∂θ̈/∂θ̇.
    pub fdd_ddtheta: Vec<DMatrix<f64>>,
    /// ∂θ̈/∂τ = M⁻¹.
    pub fdd_dtau: Vec<DMatrix<f64>>,
}

/// The robot's parameters as the C ABI takes them: column-major buffers.
#[derive(Debug, Clone)]
pub struct Flat {
    /// M, 16 doubles.
    pub m: [f64; 16],
    /// Slist, 6·n doubles.
    pub slist: Vec<f64>,
    /// Mlist, (n+1)·16 doubles.
    pub mlist: Vec<f64>,
    /// Glist, n·36 doubles.
    pub glist: Vec<f64>,
    /// The MatrixExp6 inputs, 16 doubles each.
    pub se3mat: Vec<[f64; 16]>,
    /// The MatrixLog6 inputs.
    pub t: Vec<[f64; 16]>,
    /// The IKinSpace targets.
    pub tsd: Vec<[f64; 16]>,
}

/// One robot of the states file.
#[derive(Debug, Clone)]
pub struct Robot {
    /// "UR5" or "Panda".
    pub name: String,
    /// Number of joints.
    pub n: usize,
    /// Gravity.
    pub g: Vector3<f64>,
    /// The tip wrench: zero (Pinocchio's rnea/aba take none; like with like).
    pub ftip: Vector6<f64>,
    /// Home end-effector frame.
    pub m: Matrix4<f64>,
    /// Space screw axes, 6×n.
    pub slist: DMatrix<f64>,
    /// Link frames M_{i-1,i}, n+1 of them.
    pub mlist: Vec<Matrix4<f64>>,
    /// Spatial inertias, n of them.
    pub glist: Vec<Matrix6<f64>>,
    /// IK orientation tolerance.
    pub eomg: f64,
    /// IK position tolerance.
    pub ev: f64,
    /// Joint angles, one vector per state.
    pub thetalist: Vec<DVector<f64>>,
    /// Joint rates.
    pub dthetalist: Vec<DVector<f64>>,
    /// Joint accelerations.
    pub ddthetalist: Vec<DVector<f64>>,
    /// Joint torques (ForwardDynamics inputs).
    pub taulist: Vec<DVector<f64>>,
    /// IK initial guesses.
    pub thetalist0: Vec<DVector<f64>>,
    /// MatrixExp6 inputs.
    pub se3mat: Vec<Matrix4<f64>>,
    /// MatrixLog6 inputs.
    pub t: Vec<Matrix4<f64>>,
    /// IK targets.
    pub tsd: Vec<Matrix4<f64>>,
    /// The reference's outputs.
    pub expected: Expected,
    /// The same robot and states as column-major buffers for the C ABI.
    pub flat: Flat,
}

impl Robot {
    /// Number of states.
    pub fn count(&self) -> usize {
        self.thetalist.len()
    }
}

fn num(v: &Value) -> f64 {
    v.as_f64().expect("states.json: a number")
}

fn arr(v: &Value) -> &Vec<Value> {
    v.as_array().expect("states.json: an array")
}

fn dmat(v: &Value) -> DMatrix<f64> {
    let rows = arr(v);
    let r = rows.len();
    let c = if r == 0 { 0 } else { arr(&rows[0]).len() };
    DMatrix::from_fn(r, c, |i, j| num(&arr(&rows[i])[j]))
}

fn mat4(v: &Value) -> Matrix4<f64> {
    let d = dmat(v);
    assert_eq!(d.shape(), (4, 4), "states.json: a 4x4 matrix");
    Matrix4::from_fn(|i, j| d[(i, j)])
}

fn mat6(v: &Value) -> Matrix6<f64> {
    let d = dmat(v);
    assert_eq!(d.shape(), (6, 6), "states.json: a 6x6 matrix");
    Matrix6::from_fn(|i, j| d[(i, j)])
}

fn dvec(v: &Value) -> DVector<f64> {
    DVector::from_vec(arr(v).iter().map(num).collect())
}

fn col4(m: &Matrix4<f64>) -> [f64; 16] {
    let mut out = [0.0; 16];
    out.copy_from_slice(m.as_slice());
    out
}

/// The states file: `$MR_BENCH_STATES`, else `build/bench/states.json` at the workspace root.
pub fn states_path() -> PathBuf {
    match std::env::var_os("MR_BENCH_STATES") {
        Some(p) if !p.is_empty() => PathBuf::from(p),
        _ => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../build/bench/states.json"),
    }
}

/// Reads every robot of the states file.
///
/// # Panics
///
/// If the file is missing or not in the layout `make_states.py` writes (a benchmark has
/// nothing to do without it).
pub fn load(path: &std::path::Path) -> Vec<Robot> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        panic!(
            "cannot read {} ({e}); run `make bench` or set MR_BENCH_STATES",
            path.display()
        )
    });
    let doc: Value = serde_json::from_str(&text).expect("states.json: valid JSON");
    let eomg = num(&doc["eomg"]);
    let ev = num(&doc["ev"]);
    arr(&doc["robots"])
        .iter()
        .map(|r| {
            let s = &r["states"];
            let e = &r["expected"];
            let vecs = |v: &Value| arr(v).iter().map(dvec).collect::<Vec<_>>();
            let m4s = |v: &Value| arr(v).iter().map(mat4).collect::<Vec<_>>();
            let dms = |v: &Value| arr(v).iter().map(dmat).collect::<Vec<_>>();
            let m = mat4(&r["M"]);
            let slist = dmat(&r["Slist"]);
            let mlist = m4s(&r["Mlist"]);
            let glist: Vec<Matrix6<f64>> = arr(&r["Glist"]).iter().map(mat6).collect();
            let se3mat = m4s(&s["se3mat"]);
            let t = m4s(&s["T"]);
            let tsd = m4s(&s["Tsd"]);
            let flat = Flat {
                m: col4(&m),
                slist: slist.as_slice().to_vec(),
                mlist: mlist.iter().flat_map(|x| x.as_slice().to_vec()).collect(),
                glist: glist.iter().flat_map(|x| x.as_slice().to_vec()).collect(),
                se3mat: se3mat.iter().map(col4).collect(),
                t: t.iter().map(col4).collect(),
                tsd: tsd.iter().map(col4).collect(),
            };
            let g = dvec(&r["g"]);
            Robot {
                name: r["name"].as_str().expect("states.json: name").to_string(),
                n: r["n"].as_u64().expect("states.json: n") as usize,
                g: Vector3::new(g[0], g[1], g[2]),
                ftip: Vector6::zeros(),
                m,
                slist,
                mlist,
                glist,
                eomg,
                ev,
                thetalist: vecs(&s["thetalist"]),
                dthetalist: vecs(&s["dthetalist"]),
                ddthetalist: vecs(&s["ddthetalist"]),
                taulist: vecs(&s["taulist"]),
                thetalist0: vecs(&s["thetalist0"]),
                se3mat,
                t,
                tsd,
                expected: Expected {
                    exp6: m4s(&e["MatrixExp6"]),
                    log6: m4s(&e["MatrixLog6"]),
                    fk: m4s(&e["FKinSpace"]),
                    jac: dms(&e["JacobianSpace"]),
                    ik: vecs(&e["IKinSpace"]["thetalist"]),
                    ik_success: arr(&e["IKinSpace"]["success"])
                        .iter()
                        .map(|b| b.as_bool().expect("states.json: bool"))
                        .collect(),
                    id: vecs(&e["InverseDynamics"]),
                    mass: dms(&e["MassMatrix"]),
                    fd: vecs(&e["ForwardDynamics"]),
                    idd_dtheta: dms(&e["InverseDynamicsDerivatives"]["dtau_dtheta"]),
                    idd_ddtheta: dms(&e["InverseDynamicsDerivatives"]["dtau_ddtheta"]),
                    fdd_dtheta: dms(&e["ForwardDynamicsDerivatives"]["dddtheta_dtheta"]),
                    fdd_ddtheta: dms(&e["ForwardDynamicsDerivatives"]["dddtheta_ddtheta"]),
                    fdd_dtau: dms(&e["ForwardDynamicsDerivatives"]["dddtheta_dtau"]),
                },
                flat,
            }
        })
        .collect()
}

/// The worst deviation of one function over all states, and its failures.
#[derive(Debug, Clone)]
pub struct Checker {
    /// What is checked (the function's name).
    pub what: &'static str,
    /// The tolerance.
    pub tol: f64,
    /// Worst relative (above 1) deviation seen.
    pub worst: f64,
    /// Number of values out of tolerance (NaN included).
    pub failures: usize,
    /// The first failure, described.
    pub first_failure: String,
}

impl Checker {
    /// A checker for `what` at tolerance `tol`.
    pub fn new(what: &'static str, tol: f64) -> Self {
        Self {
            what,
            tol,
            worst: 0.0,
            failures: 0,
            first_failure: String::new(),
        }
    }

    /// Compares one value.
    pub fn value(&mut self, actual: f64, expected: f64, at: &str) {
        let dev = (actual - expected).abs() / expected.abs().max(1.0);
        if dev.is_nan() || dev > self.tol {
            if self.failures == 0 {
                self.first_failure = format!("{at}: got {actual:e}, expected {expected:e}");
            }
            self.failures += 1;
        }
        if dev > self.worst || dev.is_nan() {
            self.worst = dev;
        }
    }

    /// Compares element by element (a shape mismatch is one failure).
    pub fn slice(&mut self, actual: &[f64], expected: &[f64], at: &str) {
        if actual.len() != expected.len() {
            self.value(
                f64::NAN,
                0.0,
                &format!("{at} (size {} vs {})", actual.len(), expected.len()),
            );
            return;
        }
        for (a, e) in actual.iter().zip(expected) {
            self.value(*a, *e, at);
        }
    }

    /// Prints the verdict; true if every value was in tolerance.
    pub fn report(&self, surface: &str, robot: &str, states: usize) -> bool {
        println!(
            "check {surface} {robot:6} {:16} worst {:.2e} over {states} states: {}",
            self.what,
            self.worst,
            if self.failures == 0 { "ok" } else { "FAIL" }
        );
        if self.failures > 0 {
            println!(
                "  {} values off by more than {:e}; first: {}",
                self.failures, self.tol, self.first_failure
            );
        }
        self.failures == 0
    }
}

/// Walks through the states, one per call.
#[derive(Debug, Clone)]
pub struct Cycle {
    i: usize,
    count: usize,
}

impl Cycle {
    /// A cycle over `count` states (at least one).
    pub fn new(count: usize) -> Self {
        assert!(count > 0, "no states");
        Self { i: 0, count }
    }

    /// The next state's index.
    #[inline(always)]
    #[allow(clippy::should_implement_trait)]
    pub fn next(&mut self) -> usize {
        let s = self.i;
        self.i += 1;
        if self.i == self.count {
            self.i = 0;
        }
        s
    }
}

/// Criterion measurement: the calling thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`), in
/// nanoseconds.
#[derive(Debug, Clone, Copy, Default)]
pub struct ThreadCpuTime;

/// The calling thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`) in ns: the clock of every
/// column (other processes' time never counts).
///
/// # Panics
///
/// If the clock cannot be read (Linux always provides it).
pub fn thread_cpu_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant Linux supports.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

impl Measurement for ThreadCpuTime {
    type Intermediate = u64;
    type Value = u64;

    fn start(&self) -> u64 {
        thread_cpu_ns()
    }
    fn end(&self, i: u64) -> u64 {
        thread_cpu_ns().saturating_sub(i)
    }
    fn add(&self, v1: &u64, v2: &u64) -> u64 {
        v1 + v2
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, value: &u64) -> f64 {
        *value as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &NsFormatter
    }
}

/// Formats nanoseconds of CPU time with an SI prefix.
struct NsFormatter;

impl ValueFormatter for NsFormatter {
    fn scale_values(&self, ns: f64, values: &mut [f64]) -> &'static str {
        let (factor, unit) = if ns < 1e3 {
            (1.0, "ns")
        } else if ns < 1e6 {
            (1e-3, "µs")
        } else if ns < 1e9 {
            (1e-6, "ms")
        } else {
            (1e-9, "s")
        };
        for v in values {
            *v *= factor;
        }
        unit
    }

    fn scale_throughputs(
        &self,
        _typical: f64,
        throughput: &Throughput,
        values: &mut [f64],
    ) -> &'static str {
        let per = match *throughput {
            Throughput::Bytes(n) | Throughput::BytesDecimal(n) | Throughput::Elements(n) => {
                n as f64
            }
        };
        for v in values {
            *v = per * 1e9 / *v;
        }
        "per CPU second"
    }

    fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
        "ns"
    }
}

/// The criterion configuration both benches use: CPU-time clock, 0.3 s warm-up, 0.8 s of
/// measurement in 50 samples per function (`MR_BENCH_QUICK=1`: 0.1 s + 0.3 s, for smoke
/// runs). Command-line flags (`cargo bench -- …`) still apply on top.
pub fn criterion() -> criterion::Criterion<ThreadCpuTime> {
    use std::time::Duration;
    let quick = std::env::var_os("MR_BENCH_QUICK").is_some_and(|v| v == "1");
    let (warm, meas) = if quick { (100, 300) } else { (300, 800) };
    criterion::Criterion::default()
        .with_measurement(ThreadCpuTime)
        .warm_up_time(Duration::from_millis(warm))
        .measurement_time(Duration::from_millis(meas))
        .sample_size(50)
        .without_plots()
        .configure_from_args()
}
