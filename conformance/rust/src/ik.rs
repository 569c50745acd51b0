//! The property cases of the robust IK solver (`fixtures/ik/*.json`, format in
//! `conformance/ik/README.md`): an iterative solver's answer is not unique, so a case says
//! what must hold of it, and this module checks that against `modern_robotics::IkSolver`.
//!
//! Per case: the error category when `expected_error` is given; otherwise `success` as
//! expected, θ within the limits, and — when `success` is true — the forward kinematics of
//! θ (the crate's `fkin_space`/`fkin_body`, not the solver's own) within the tolerance of
//! the target as KDL's `diffRelative` measures it, and, when `thetalist_near` is given,
//! every |θᵢ − nearᵢ| ≤ `near_tol`.

use crate::check::{CaseCheck, Tol, CATEGORIES};
use crate::value::{ik_form, matrix, number, nums};
use crate::Run;
use modern_robotics as mr;
use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3};
use serde_json::{Map, Value};
use std::path::Path;
use std::time::Duration;

/// The function name of the IK property fixtures.
pub const FUNCTION: &str = "IKSolver";

/// Flags an IK property case may carry.
pub const IK_FLAGS: [&str; 10] = [
    "robot",
    "random",
    "near",
    "body",
    "redundant",
    "continuous",
    "norms",
    "edge",
    "unreachable",
    "error",
];

/// Slack on the tolerance check of the independent FK: the solver's FK and the crate's may
/// differ by rounding.
const FK_SLACK: f64 = 1e-12;

/// Runs every `*.json` of `dir/ik/` when that directory exists.
pub fn run_dir(run: &mut Run, dir: &Path) {
    let sub = dir.join("ik");
    if !sub.is_dir() {
        return;
    }
    let mut files: Vec<_> = match std::fs::read_dir(&sub) {
        Ok(rd) => rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "json"))
            .collect(),
        Err(e) => return run.error(&sub.display().to_string(), format!("cannot read: {e}")),
    };
    files.sort();
    for f in files {
        let file = f.display().to_string();
        run.files += 1;
        let doc: Value = match std::fs::read_to_string(&f)
            .map_err(|e| e.to_string())
            .and_then(|t| serde_json::from_str(&t).map_err(|e| e.to_string()))
        {
            Ok(d) => d,
            Err(e) => {
                run.error(&file, format!("cannot read: {e}"));
                continue;
            }
        };
        run_doc(run, &file, &doc);
    }
}

/// Runs the cases of one IK property document.
pub fn run_doc(run: &mut Run, file: &str, doc: &Value) {
    match doc.get("kind").and_then(Value::as_str) {
        Some("subproblem_solutions") => return crate::analytic::run_subproblems(run, file, doc),
        Some("ik_all_solutions") => return crate::analytic::run_ik(run, file, doc),
        _ => {}
    }
    if doc.get("kind").and_then(Value::as_str) != Some("ik_properties") {
        return run.error(
            file,
            "an IKSolver fixture needs \"kind\": \"ik_properties\"".into(),
        );
    }
    let Some(cases) = run.cases(file, doc) else {
        return;
    };
    for case in cases {
        let mut check = CaseCheck::default();
        run_case(case, &mut check);
        let tol = Tol { abs: 0.0, rel: 0.0 };
        run.record(file, FUNCTION, case, &check, tol);
    }
}

/// A limit list: `null` is ±∞ (`inf` gives the sign).
fn limits(v: Option<&Value>, what: &str, inf: f64) -> Result<Vec<f64>, String> {
    let a = v
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what} missing or not a list"))?;
    a.iter()
        .map(|x| match x {
            Value::Null => Ok(inf),
            x => number(x).ok_or_else(|| format!("{what}: {x} is not a number")),
        })
        .collect()
}

fn mat4(v: Option<&Value>, what: &str) -> Result<Matrix4<f64>, String> {
    let m = matrix(v, what)?;
    if m.shape() != (4, 4) {
        return Err(format!("{what} is not 4x4"));
    }
    Ok(Matrix4::from_fn(|i, j| m[(i, j)]))
}

/// The options object of a case.
fn options(v: Option<&Value>) -> Result<mr::IkOptions, String> {
    let o = v
        .and_then(Value::as_object)
        .ok_or("options missing or not an object")?;
    let tol = o
        .get("tolerance")
        .and_then(Value::as_object)
        .ok_or("options.tolerance missing")?;
    let get = |m: &Map<String, Value>, k: &str| m.get(k).and_then(number);
    let tolerance = match (get(tol, "components"), get(tol, "eomg"), get(tol, "ev")) {
        (Some(t), None, None) => mr::IkTolerance::Components(t),
        (None, Some(eomg), Some(ev)) => mr::IkTolerance::Norms { eomg, ev },
        _ => return Err("options.tolerance: give components, or eomg and ev".into()),
    };
    let max_iterations = match o.get("max_iterations") {
        None => None,
        Some(v) => Some(
            v.as_u64()
                .ok_or("options.max_iterations is not an integer")? as usize,
        ),
    };
    let max_time = match o.get("max_time_s") {
        None => None,
        Some(v) => Some(Duration::from_secs_f64(
            number(v).ok_or("options.max_time_s is not a number")?,
        )),
    };
    let seed = o.get("seed").and_then(Value::as_u64).unwrap_or(0);
    Ok(mr::IkOptions {
        tolerance,
        max_time,
        max_iterations,
        seed,
        analytic_seeds: false,
    })
}

/// The error of `current` against `target` in the target frame (`diffRelative`), from the
/// crate's matrix logarithm.
fn diff_relative(target: &Matrix4<f64>, current: &Matrix4<f64>) -> [f64; 6] {
    let rd: Matrix3<f64> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let r: Matrix3<f64> = current.fixed_view::<3, 3>(0, 0).into_owned();
    let w = mr::so3_to_vec(&mr::matrix_log3(&(rd.transpose() * r)));
    let dp: Vector3<f64> = current.fixed_view::<3, 1>(0, 3) - target.fixed_view::<3, 1>(0, 3);
    let v = rd.transpose() * dp;
    [w[0], w[1], w[2], v[0], v[1], v[2]]
}

fn run_case(case: &Value, check: &mut CaseCheck) {
    if let Some(Value::Array(fl)) = case.get("flags") {
        for f in fl {
            if !f.as_str().is_some_and(|s| IK_FLAGS.contains(&s)) {
                check.fail("flag", None, format!("unknown flag {f}"));
                return;
            }
        }
    }
    let input = case.get("input").and_then(Value::as_object);
    let (Some(input), expected, expected_error) =
        (input, case.get("expected"), case.get("expected_error"))
    else {
        return check.fail("fixture", None, "\"input\" missing".into());
    };
    let parsed = (|| -> Result<_, String> {
        let (form, key) = ik_form(input.get("form"))?;
        let screws = matrix(input.get(key), key)?;
        let screws = if screws.nrows() == 0 {
            DMatrix::zeros(6, 0)
        } else {
            screws
        };
        Ok((
            form,
            mat4(input.get("M"), "M")?,
            screws,
            limits(input.get("lower"), "lower", f64::NEG_INFINITY)?,
            limits(input.get("upper"), "upper", f64::INFINITY)?,
            mat4(input.get("T"), "T")?,
            nums(input.get("thetalist0"), "thetalist0")?,
            options(input.get("options"))?,
        ))
    })();
    let (form, m, screws, lower, upper, t, guess, opts) = match parsed {
        Ok(p) => p,
        Err(e) => return check.fail("fixture", None, e),
    };
    let outcome = mr::IkSolver::new(form, &m, &screws, &lower, &upper, opts).and_then(|mut s| {
        let mut theta = vec![0.0; s.dof()];
        // A guess of the wrong length is the solve's dimension error, not the runner's.
        let r = s.solve(&t, &guess, &mut theta)?;
        Ok((theta, r))
    });
    match (outcome, expected, expected_error) {
        (Err(e), None, Some(cat)) => {
            let c = cat.as_str().unwrap_or("");
            if !CATEGORIES.contains(&c) {
                check.fail("fixture", None, format!("unknown error category {cat}"));
            } else if e.category() != c {
                check.fail(
                    "error",
                    None,
                    format!("expected error {c}, got {}: {e}", e.category()),
                );
            }
        }
        (Ok(_), None, Some(cat)) => check.fail(
            "error",
            None,
            format!("expected error {cat} but the call succeeded"),
        ),
        (Err(e), Some(_), None) => check.fail(
            "error",
            None,
            format!("unexpected error {}: {e}", e.category()),
        ),
        (Ok((theta, report)), Some(exp), None) => check_properties(
            check, exp, &opts, form, &m, &screws, &lower, &upper, &t, &theta, &report,
        ),
        _ => check.fail(
            "fixture",
            None,
            "give exactly one of \"expected\" and \"expected_error\"".into(),
        ),
    }
}

#[allow(clippy::too_many_arguments)]
fn check_properties(
    check: &mut CaseCheck,
    exp: &Value,
    opts: &mr::IkOptions,
    form: mr::IkForm,
    m: &Matrix4<f64>,
    screws: &DMatrix<f64>,
    lower: &[f64],
    upper: &[f64],
    t: &Matrix4<f64>,
    theta: &[f64],
    report: &mr::IkReport,
) {
    let Some(want) = exp.get("success").and_then(Value::as_bool) else {
        return check.fail("fixture", None, "expected.success missing".into());
    };
    if report.success != want {
        check.fail(
            "success",
            Some("success"),
            format!(
                "success {} expected {want} (max error {:e} after {} iterations, {} restarts)",
                report.success,
                report.max_error(),
                report.iterations,
                report.restarts
            ),
        );
    }
    for i in 0..theta.len() {
        if !(theta[i] >= lower[i] && theta[i] <= upper[i]) {
            check.fail(
                "limits",
                Some("thetalist"),
                format!(
                    "theta[{i}] = {} outside [{}, {}]",
                    theta[i], lower[i], upper[i]
                ),
            );
        }
    }
    if want && report.success {
        let th = nalgebra::DVector::from_column_slice(theta);
        let fk = match form {
            mr::IkForm::Space => mr::fkin_space(m, screws, &th),
            mr::IkForm::Body => mr::fkin_body(m, screws, &th),
        };
        match fk {
            Err(e) => check.fail("fk", None, format!("FK of the answer failed: {e}")),
            Ok(fk) => {
                let e = diff_relative(t, &fk);
                let ok = match opts.tolerance {
                    mr::IkTolerance::Components(tol) => e.iter().all(|x| x.abs() <= tol + FK_SLACK),
                    mr::IkTolerance::Norms { eomg, ev } => {
                        let w = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
                        let v = (e[3] * e[3] + e[4] * e[4] + e[5] * e[5]).sqrt();
                        w <= eomg + FK_SLACK && v <= ev + FK_SLACK
                    }
                };
                check.max_abs = check
                    .max_abs
                    .max(e.iter().fold(0.0, |a, &b| a.max(b.abs())));
                if !ok {
                    check.fail(
                        "fk",
                        Some("thetalist"),
                        format!("FK of the answer misses the target by {e:?}"),
                    );
                }
            }
        }
        if let Some(near) = exp.get("thetalist_near") {
            let tol = exp.get("near_tol").and_then(number).unwrap_or(1e-6);
            match nums(Some(near), "thetalist_near") {
                Err(e) => check.fail("fixture", None, e),
                Ok(near) if near.len() != theta.len() => check.fail(
                    "fixture",
                    None,
                    "thetalist_near has the wrong length".into(),
                ),
                Ok(near) => {
                    let tol = Tol { abs: tol, rel: 0.0 };
                    for (i, (a, b)) in theta.iter().zip(&near).enumerate() {
                        if !tol.passes(*a, *b) {
                            check.fail(
                                "near",
                                Some("thetalist"),
                                format!(
                                    "theta[{i}] = {a} is not the nearby solution {b} (tol {:e})",
                                    tol.abs
                                ),
                            );
                        }
                    }
                }
            }
        }
    }
}
