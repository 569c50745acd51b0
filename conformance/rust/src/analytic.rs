//! The analytic IK fixtures (`fixtures/ik/Subproblems.json`, kind `subproblem_solutions`,
//! and `fixtures/ik/IKinAnalytic.json`, kind `ik_all_solutions`; format in
//! `conformance/ik/README.md`, "Analytic IK"), checked against the crate's
//! `subproblem1`…`subproblem4` and `AnalyticIkSolver`.
//!
//! Subproblems: the error category, or the same number of angles (pairs), each expected one
//! matched by a distinct returned one modulo 2π within 1e-9, and equal `exact`/`continuum`.
//! IKinAnalytic: the error category, or the family, the same number of solutions, each
//! expected one matched by a distinct returned one (modulo 2π within 1e-6) with equal flags;
//! every returned exact solution meets T within 1e-9 by the crate's own FK; every
//! `within_limits` one lies within the limits; with a reference, non-decreasing distance;
//! an unreachable case: at least one solution, none exact.

use crate::check::{CaseCheck, Tol, CATEGORIES};
use crate::value::{ik_form, matrix, number, nums};
use crate::Run;
use modern_robotics as mr;
use nalgebra::{DMatrix, DVector, Matrix4, Vector3};
use serde_json::Value;
use std::f64::consts::PI;

/// Flags of the analytic fixtures.
const FLAGS: [&str; 9] = [
    "random",
    "edge",
    "error",
    "non_finite",
    "robot",
    "body",
    "limits",
    "singular",
    "unreachable",
];

const SP_TOL: f64 = 1e-9;
const IK_TOL: f64 = 1e-6;
const FK_TOL: f64 = 1e-9;

fn limits(v: Option<&Value>, n: usize, inf: f64) -> Result<Vec<f64>, String> {
    match v {
        None => Ok(vec![inf; n]),
        Some(Value::Array(a)) => a
            .iter()
            .map(|x| match x {
                Value::Null => Ok(inf),
                x => number(x).ok_or_else(|| format!("limit {x} is not a number")),
            })
            .collect(),
        Some(_) => Err("limits not a list".into()),
    }
}

/// Angle difference modulo 2π.
fn adiff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

/// A matching of every expected vector to a distinct actual one (backtracking; ≤ 8 each).
fn matching(
    exp: &[Vec<f64>],
    act: &[Vec<f64>],
    ok: &dyn Fn(usize, usize) -> bool,
) -> Option<Vec<usize>> {
    fn go(
        i: usize,
        n: usize,
        used: &mut Vec<bool>,
        out: &mut Vec<usize>,
        ok: &dyn Fn(usize, usize) -> bool,
        m: usize,
    ) -> bool {
        if i == n {
            return true;
        }
        for j in 0..m {
            if !used[j] && ok(i, j) {
                used[j] = true;
                out.push(j);
                if go(i + 1, n, used, out, ok, m) {
                    return true;
                }
                out.pop();
                used[j] = false;
            }
        }
        false
    }
    let mut used = vec![false; act.len()];
    let mut out = Vec::new();
    go(0, exp.len(), &mut used, &mut out, ok, act.len()).then_some(out)
}

/// How far `w` is from the nearest of `got`: the largest angle difference modulo 2π of the
/// closest one (`None` when `got` is empty).
fn nearest(w: &[f64], got: &[Vec<f64>]) -> Option<f64> {
    got.iter()
        .map(|g| {
            w.iter()
                .zip(g)
                .map(|(x, y)| adiff(*x, *y))
                .fold(0.0, f64::max)
        })
        .reduce(f64::min)
}

fn close_mod(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| adiff(*x, *y) <= tol)
}

fn flags_ok(case: &Value, check: &mut CaseCheck) -> bool {
    if let Some(Value::Array(fl)) = case.get("flags") {
        for f in fl {
            if !f.as_str().is_some_and(|s| FLAGS.contains(&s)) {
                check.fail("flag", None, format!("unknown flag {f}"));
                return false;
            }
        }
    }
    true
}

fn error_check(check: &mut CaseCheck, got: Result<(), (String, String)>, cat: &Value) {
    let c = cat.as_str().unwrap_or("");
    if !CATEGORIES.contains(&c) {
        return check.fail("fixture", None, format!("unknown error category {cat}"));
    }
    match got {
        Ok(()) => check.fail(
            "error",
            None,
            format!("expected error {c} but the call succeeded"),
        ),
        Err((got, msg)) if got != c => check.fail(
            "error",
            None,
            format!("expected error {c}, got {got}: {msg}"),
        ),
        Err(_) => {}
    }
}

/// Records a case against the subproblems' tolerance.
fn record(run: &mut Run, file: &str, function: &str, case: &Value, check: CaseCheck) {
    let tol = Tol {
        abs: SP_TOL,
        rel: 0.0,
    };
    run.record(file, function, case, &check, tol);
}

// ---------------------------------------------------------------------------------------
// Subproblems

/// A three-vector input; another length is the runner's dimension_mismatch (§4: the type
/// is the check).
fn v3(input: &Value, key: &str) -> Result<Result<Vector3<f64>, (String, String)>, String> {
    let v = nums(input.get(key), key)?;
    if v.len() != 3 {
        return Ok(Err((
            "dimension_mismatch".into(),
            format!("{key} has {} entries", v.len()),
        )));
    }
    Ok(Ok(Vector3::new(v[0], v[1], v[2])))
}

fn scalar(input: &Value, key: &str) -> Result<f64, String> {
    input
        .get(key)
        .and_then(number)
        .ok_or_else(|| format!("{key} missing"))
}

type SpOut = (Vec<Vec<f64>>, bool, bool);

fn run_sp(function: &str, input: &Value) -> Result<Result<SpOut, (String, String)>, String> {
    macro_rules! get {
        ($k:expr) => {
            match v3(input, $k)? {
                Ok(v) => v,
                Err(e) => return Ok(Err(e)),
            }
        };
    }
    let err = |e: mr::Error| (e.category().to_owned(), e.to_string());
    let one = |r: mr::Result<mr::SubproblemSolutions>| {
        r.map(|s| {
            (
                s.angles().iter().map(|a| vec![*a]).collect::<Vec<_>>(),
                s.is_exact(),
                s.is_continuum(),
            )
        })
        .map_err(err)
    };
    Ok(match function {
        "Subproblem1" => one(mr::subproblem1(
            &get!("omega"),
            &get!("q"),
            &get!("p"),
            &get!("target"),
        )),
        "Subproblem3" => {
            let (w, q, p, t) = (get!("omega"), get!("q"), get!("p"), get!("target"));
            one(mr::subproblem3(&w, &q, &p, &t, scalar(input, "delta")?))
        }
        "Subproblem4" => {
            let (w, q, h, p) = (get!("omega"), get!("q"), get!("h"), get!("p"));
            one(mr::subproblem4(&w, &q, &h, &p, scalar(input, "d")?))
        }
        "Subproblem2" => {
            let (w1, w2, q, p, t) = (
                get!("omega1"),
                get!("omega2"),
                get!("q"),
                get!("p"),
                get!("target"),
            );
            mr::subproblem2(&w1, &w2, &q, &p, &t)
                .map(|s| {
                    (
                        s.pairs().iter().map(|a| a.to_vec()).collect::<Vec<_>>(),
                        s.is_exact(),
                        s.is_continuum(),
                    )
                })
                .map_err(err)
        }
        f => return Err(format!("unknown subproblem {f}")),
    })
}

fn sp_case(case: &Value, function: &str, check: &mut CaseCheck) {
    if !flags_ok(case, check) {
        return;
    }
    let Some(input) = case.get("input") else {
        return check.fail("fixture", None, "\"input\" missing".into());
    };
    let out = match run_sp(function, input) {
        Ok(o) => o,
        Err(e) => return check.fail("fixture", None, e),
    };
    if let Some(cat) = case.get("expected_error") {
        return error_check(check, out.map(|_| ()), cat);
    }
    let Some(exp) = case.get("expected") else {
        return check.fail("fixture", None, "expected missing".into());
    };
    let (angles, exact, cont) = match out {
        Err((c, m)) => return check.fail("error", None, format!("unexpected error {c}: {m}")),
        Ok(o) => o,
    };
    let want: Vec<Vec<f64>> = if let Some(p) = exp.get("pairs") {
        match p.as_array().map(|a| {
            a.iter()
                .map(|x| nums(Some(x), "pair"))
                .collect::<Result<Vec<_>, _>>()
        }) {
            Some(Ok(v)) => v,
            _ => return check.fail("fixture", None, "bad pairs".into()),
        }
    } else {
        match nums(exp.get("angles"), "angles") {
            Ok(v) => v.into_iter().map(|a| vec![a]).collect(),
            Err(e) => return check.fail("fixture", None, e),
        }
    };
    if angles.len() != want.len() {
        check.fail(
            "count",
            Some("angles"),
            format!(
                "{} solutions, expected {}: got {angles:?}, expected {want:?}",
                angles.len(),
                want.len()
            ),
        );
    } else if matching(&want, &angles, &|i, j| {
        close_mod(&want[i], &angles[j], SP_TOL)
    })
    .is_none()
    {
        check.fail(
            "value",
            Some("angles"),
            format!("got {angles:?}, expected {want:?} (modulo 2π, 1e-9)"),
        );
    }
    for (i, w) in want.iter().enumerate() {
        let best = nearest(w, &angles).unwrap_or(f64::INFINITY);
        if best.is_finite() && i < angles.len() {
            check.max_abs = check.max_abs.max(best);
        }
    }
    for (k, got) in [("exact", exact), ("continuum", cont)] {
        if exp.get(k).and_then(Value::as_bool) != Some(got) {
            check.fail(
                "flag",
                Some(k),
                format!(
                    "{k} = {got}, expected {}",
                    exp.get(k).unwrap_or(&Value::Null)
                ),
            );
        }
    }
}

/// Runs a `subproblem_solutions` document: each case is reported under its own function.
pub fn run_subproblems(run: &mut Run, file: &str, doc: &Value) {
    let Some(cases) = run.cases(file, doc) else {
        return;
    };
    for case in cases {
        let mut check = CaseCheck::default();
        let function = case
            .get("function")
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_owned();
        if !["Subproblem1", "Subproblem2", "Subproblem3", "Subproblem4"]
            .contains(&function.as_str())
        {
            check.fail("fixture", None, format!("unknown function {function:?}"));
        } else {
            sp_case(case, &function, &mut check);
        }
        record(
            run,
            file,
            if function.is_empty() {
                "Subproblems"
            } else {
                &function
            },
            case,
            check,
        );
    }
}

// ---------------------------------------------------------------------------------------
// IKinAnalytic

/// The function name of the all-solutions fixtures.
pub const IK_FUNCTION: &str = "IKinAnalytic";

fn ik_case(case: &Value, check: &mut CaseCheck) {
    if !flags_ok(case, check) {
        return;
    }
    let Some(input) = case.get("input") else {
        return check.fail("fixture", None, "\"input\" missing".into());
    };
    let parsed = (|| -> Result<_, String> {
        let (form, key) = ik_form(input.get("form"))?;
        let screws = matrix(input.get(key), key)?;
        let n = screws.ncols();
        let reference = match input.get("reference") {
            None => None,
            v => Some(nums(v, "reference")?),
        };
        let tol = match input.get("tolerance") {
            None => 1e-6,
            Some(v) => number(v).ok_or("tolerance is not a number")?,
        };
        Ok((
            form,
            matrix(input.get("M"), "M")?,
            screws,
            limits(input.get("lower"), n, f64::NEG_INFINITY)?,
            limits(input.get("upper"), n, f64::INFINITY)?,
            matrix(input.get("T"), "T")?,
            reference,
            input
                .get("within_limits_only")
                .and_then(Value::as_bool)
                .unwrap_or(false),
            tol,
        ))
    })();
    let (form, m, screws, lower, upper, t, reference, wlo, tol) = match parsed {
        Ok(p) => p,
        Err(e) => return check.fail("fixture", None, e),
    };
    // Fixed-size inputs: the conversion is the shape check (§4).
    let result = (|| -> Result<_, (String, String)> {
        let to4 = |a: &DMatrix<f64>, w: &str| {
            if a.shape() != (4, 4) {
                Err((
                    "dimension_mismatch".to_owned(),
                    format!("{w} is {}x{}", a.nrows(), a.ncols()),
                ))
            } else {
                Ok(Matrix4::from_fn(|i, j| a[(i, j)]))
            }
        };
        let (m4, t4) = (to4(&m, "M")?, to4(&t, "T")?);
        let err = |e: mr::Error| (e.category().to_owned(), e.to_string());
        let s = mr::AnalyticIkSolver::new(
            form,
            &m4,
            &screws,
            &lower,
            &upper,
            mr::AnalyticIkOptions {
                detection_tolerance: tol,
            },
        )
        .map_err(err)?;
        let q = mr::AnalyticIkQuery {
            reference: reference.as_deref(),
            within_limits_only: wlo,
        };
        let sols = s.solve(&t4, &q).map_err(err)?;
        Ok((s.family().name().to_owned(), sols, m4, t4))
    })();
    if let Some(cat) = case.get("expected_error") {
        return error_check(check, result.map(|_| ()), cat);
    }
    let Some(exp) = case.get("expected") else {
        return check.fail("fixture", None, "expected missing".into());
    };
    let (family, sols, m4, t4) = match result {
        Err((c, msg)) => return check.fail("error", None, format!("unexpected error {c}: {msg}")),
        Ok(r) => r,
    };
    if let Some(f) = exp.get("family").and_then(Value::as_str) {
        if f != family {
            check.fail(
                "family",
                Some("family"),
                format!("family {family}, expected {f}"),
            );
        }
    }
    // FK of every exact solution by the crate's own FKinSpace / FKinBody.
    for (k, s) in sols.iter().enumerate() {
        if s.exact {
            let th = DVector::from_column_slice(&s.theta);
            let fk = match form {
                mr::IkForm::Space => mr::fkin_space(&m4, &screws, &th),
                mr::IkForm::Body => mr::fkin_body(&m4, &screws, &th),
            };
            match fk {
                Err(e) => check.fail("fk", None, format!("FK of solution {k} failed: {e}")),
                Ok(fk) => {
                    let e = (fk - t4).abs().max();
                    check.max_abs = check.max_abs.max(e);
                    if e.is_nan() || e > FK_TOL {
                        check.fail(
                            "fk",
                            Some("theta"),
                            format!("solution {k} is flagged exact but FK misses T by {e:e}"),
                        );
                    }
                }
            }
        }
        if s.within_limits
            && !s
                .theta
                .iter()
                .enumerate()
                .all(|(i, x)| *x >= lower[i] && *x <= upper[i])
        {
            check.fail(
                "limits",
                Some("theta"),
                format!(
                    "solution {k} flagged within_limits lies outside: {:?}",
                    s.theta
                ),
            );
        }
        if wlo && !s.within_limits {
            check.fail(
                "limits",
                Some("within_limits"),
                format!("solution {k} not within the limits in a within_limits_only query"),
            );
        }
    }
    if let Some(r) = &reference {
        let d: Vec<f64> = sols
            .iter()
            .map(|s| {
                s.theta
                    .iter()
                    .zip(r)
                    .map(|(a, b)| (a - b) * (a - b))
                    .sum::<f64>()
                    .sqrt()
            })
            .collect();
        if d.windows(2).any(|w| w[1] < w[0] - 1e-12) {
            check.fail(
                "order",
                None,
                format!("not sorted by distance to the reference: {d:?}"),
            );
        }
    }
    if exp.get("unreachable").and_then(Value::as_bool) == Some(true) {
        if sols.is_empty() {
            check.fail(
                "count",
                None,
                "an unreachable target gave no solution".into(),
            );
        }
        if sols.iter().any(|s| s.exact) {
            check.fail(
                "flag",
                Some("exact"),
                "an unreachable target gave an exact solution".into(),
            );
        }
        return;
    }
    let Some(want) = exp.get("solutions").and_then(Value::as_array) else {
        return check.fail("fixture", None, "expected.solutions missing".into());
    };
    let mut wt = Vec::new();
    let mut wf = Vec::new();
    for w in want {
        match nums(w.get("theta"), "theta") {
            Ok(v) => wt.push(v),
            Err(e) => return check.fail("fixture", None, e),
        }
        let b = |k: &str| w.get(k).and_then(Value::as_bool).unwrap_or(false);
        wf.push((b("exact"), b("continuum"), b("within_limits")));
    }
    // The expected set is every exact solution (the oracle's roots); the solver may add a
    // least-squares answer per branch that does not reach, which must not be flagged exact.
    let exact_idx: Vec<usize> = (0..sols.len()).filter(|&j| sols[j].exact).collect();
    let got: Vec<Vec<f64>> = exact_idx.iter().map(|&j| sols[j].theta.to_vec()).collect();
    if sols.len() > 8 {
        check.fail(
            "count",
            Some("solutions"),
            format!("{} solutions (at most 8)", sols.len()),
        );
    }
    let flags_of = |j: usize| {
        let s = &sols[exact_idx[j]];
        (s.exact, s.continuum, s.within_limits)
    };
    let ok = |i: usize, j: usize| close_mod(&wt[i], &got[j], IK_TOL) && flags_of(j) == wf[i];
    if got.len() != wt.len() {
        check.fail(
            "count",
            Some("solutions"),
            format!(
                "{} exact solutions, expected {}: got {got:?}, expected {wt:?}",
                got.len(),
                wt.len()
            ),
        );
    } else if matching(&wt, &got, &ok).is_none() {
        for (i, w) in wt.iter().enumerate() {
            if !(0..got.len()).any(|j| ok(i, j)) {
                let near = (0..got.len()).find(|&j| close_mod(w, &got[j], IK_TOL));
                let why = match near {
                    Some(j) => format!(
                        "matched by angle to {j} but flags (exact, continuum, within_limits) = {:?}, expected {:?}",
                        flags_of(j),
                        wf[i]
                    ),
                    None => format!("no returned exact solution within 1e-6 (mod 2π): got {got:?}"),
                };
                check.fail(
                    "value",
                    Some("solutions"),
                    format!("expected solution {i} {w:?}: {why}"),
                );
            }
        }
        if check.passed() {
            check.fail(
                "value",
                Some("solutions"),
                "no one-to-one matching of the solutions".into(),
            );
        }
    }
    for (i, w) in wt.iter().enumerate() {
        if let Some(best) = nearest(w, &got) {
            let _ = i;
            check.max_abs = check.max_abs.max(best.min(1.0));
        }
    }
}

/// Runs an `ik_all_solutions` document.
pub fn run_ik(run: &mut Run, file: &str, doc: &Value) {
    let Some(cases) = run.cases(file, doc) else {
        return;
    };
    for case in cases {
        let mut check = CaseCheck::default();
        ik_case(case, &mut check);
        record(run, file, IK_FUNCTION, case, check);
    }
}
