//! The pass rule and the bookkeeping: comparing one output with its expected JSON value,
//! per-function statistics and the failure records.

use crate::value::{number, shape_of, Out};
use serde_json::{json, Value};

/// The flags a case may carry (SPEC §4); any other flag fails the run.
pub const FLAGS: [&str; 14] = [
    "docstring",
    "random",
    "edge",
    "robot",
    "reference_defect",
    "error",
    "near_pi",
    "exact_pi",
    "tiny_angle",
    "zero_vector",
    "singular",
    "unreachable",
    "beyond_reference",
    "non_finite",
];

/// The error categories an `expected_error` may name.
pub const CATEGORIES: [&str; 3] = ["dimension_mismatch", "invalid_argument", "singular"];

/// Relative errors are collected only where `|expected| ≥ REL_FLOOR`; smaller elements are
/// judged by the absolute error (the statistic would otherwise be dominated by noise
/// around zero).
pub const REL_FLOOR: f64 = 1e-3;

/// At most this many element failures of one case are recorded and printed.
pub const MAX_ELEMENT_FAILURES: usize = 10;

/// A tolerance `|a − e| ≤ abs + rel·|e|`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tol {
    /// Absolute part.
    pub abs: f64,
    /// Relative part.
    pub rel: f64,
}

impl Tol {
    /// Reads `{"abs": …, "rel": …}`; a missing part keeps `base`'s value.
    pub fn parse(v: &Value, base: Tol) -> Result<Tol, String> {
        let obj = v.as_object().ok_or("tolerance is not an object")?;
        let part = |k: &str, d: f64| -> Result<f64, String> {
            match obj.get(k) {
                None => Ok(d),
                Some(x) => match x.as_f64() {
                    Some(t) if t >= 0.0 => Ok(t),
                    _ => Err(format!("tolerance.{k} is not a non-negative number")),
                },
            }
        };
        Ok(Tol {
            abs: part("abs", base.abs)?,
            rel: part("rel", base.rel)?,
        })
    }

    /// The pass rule for one element. A NaN expected value is matched only by NaN, an
    /// infinite one only by the same infinity.
    pub fn passes(&self, a: f64, e: f64) -> bool {
        if e.is_nan() {
            return a.is_nan();
        }
        if e.is_infinite() {
            return a == e;
        }
        (a - e).abs() <= self.abs + self.rel * e.abs()
    }
}

/// JSON for a number that may be non-finite (JSON has no NaN: it is written as a string).
pub fn num_json(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else if x.is_nan() {
        json!("NaN")
    } else if x > 0.0 {
        json!("Infinity")
    } else {
        json!("-Infinity")
    }
}

/// One failing check.
#[derive(Debug, Clone)]
pub struct Failure {
    /// What went wrong: `value`, `shape`, `error`, `flag`, `fixture`, `panic`.
    pub kind: &'static str,
    /// The output name (`result`, `thetalist`, …) when the failure is about one output.
    pub output: Option<String>,
    /// Element index: `[]` scalar, `[i]` vector, `[row, col]` matrix, `[k, row, col]` frames.
    pub index: Vec<usize>,
    /// The actual value (number, bool, string) or null.
    pub actual: Value,
    /// The expected value or null.
    pub expected: Value,
    /// A human-readable explanation.
    pub message: String,
}

/// What one case's comparison found.
#[derive(Debug, Default)]
pub struct CaseCheck {
    /// Recorded failures (element failures capped at [`MAX_ELEMENT_FAILURES`]).
    pub failures: Vec<Failure>,
    /// Element failures not recorded because of the cap.
    pub suppressed: usize,
    /// Largest |a − e| over compared finite elements.
    pub max_abs: f64,
    /// Largest |a − e|/|e| over compared finite elements with |e| ≥ [`REL_FLOOR`].
    pub max_rel: f64,
    element_failures: usize,
}

impl CaseCheck {
    /// Adds a non-element failure.
    pub fn fail(&mut self, kind: &'static str, output: Option<&str>, message: String) {
        self.failures.push(Failure {
            kind,
            output: output.map(str::to_owned),
            index: Vec::new(),
            actual: Value::Null,
            expected: Value::Null,
            message,
        });
    }

    /// True when nothing failed.
    pub fn passed(&self) -> bool {
        self.failures.is_empty() && self.suppressed == 0
    }

    fn element(&mut self, output: &str, index: &[usize], a: f64, e: f64, tol: Tol) {
        let diff = (a - e).abs();
        if diff.is_finite() {
            self.max_abs = self.max_abs.max(diff);
            if e.abs() >= REL_FLOOR {
                self.max_rel = self.max_rel.max(diff / e.abs());
            }
        }
        if !tol.passes(a, e) {
            self.element_failures += 1;
            if self.element_failures > MAX_ELEMENT_FAILURES {
                self.suppressed += 1;
                return;
            }
            self.failures.push(Failure {
                kind: "value",
                output: Some(output.to_owned()),
                index: index.to_vec(),
                actual: num_json(a),
                expected: num_json(e),
                message: format!(
                    "|diff| = {diff:e} > {:e} (abs {:e} + rel {:e} * |expected|)",
                    tol.abs + tol.rel * e.abs(),
                    tol.abs,
                    tol.rel
                ),
            });
        }
    }

    fn shape(&mut self, output: &str, index: &[usize], actual: String, expected: &Value) {
        self.failures.push(Failure {
            kind: "shape",
            output: Some(output.to_owned()),
            index: index.to_vec(),
            actual: json!(actual),
            expected: json!(shape_of(expected)),
            message: format!(
                "shape mismatch: actual {actual}, expected {}",
                shape_of(expected)
            ),
        });
    }

    /// Compares one output with its expected JSON value.
    pub fn compare(&mut self, output: &str, actual: &Out, expected: &Value, tol: Tol) {
        self.compare_at(output, &[], actual, expected, tol)
    }

    fn compare_at(&mut self, output: &str, at: &[usize], actual: &Out, expected: &Value, tol: Tol) {
        match actual {
            Out::Bool(a) => match expected {
                Value::Bool(e) if a == e => {}
                Value::Bool(e) => self.failures.push(Failure {
                    kind: "value",
                    output: Some(output.to_owned()),
                    index: at.to_vec(),
                    actual: json!(a),
                    expected: json!(e),
                    message: "booleans differ".into(),
                }),
                _ => self.shape(output, at, "boolean".into(), expected),
            },
            Out::Scalar(a) => match (expected, number(expected)) {
                (Value::Array(_), _) | (_, None) => {
                    self.shape(output, at, "number".into(), expected)
                }
                (_, Some(e)) => self.element(output, at, *a, e, tol),
            },
            Out::Vector(v) => {
                let ok = matches!(expected, Value::Array(l) if l.len() == v.len()
                    && l.iter().all(|x| !x.is_array() && number(x).is_some()));
                if !ok {
                    return self.shape(output, at, format!("list of {}", v.len()), expected);
                }
                let l = expected.as_array().expect("checked above");
                for (i, (a, e)) in v.iter().zip(l).enumerate() {
                    let idx = [at, &[i]].concat();
                    self.element(output, &idx, *a, number(e).expect("checked above"), tol);
                }
            }
            Out::Matrix { rows, cols, data } => {
                let rows_v = match expected {
                    Value::Array(l) => l,
                    _ => return self.shape(output, at, format!("{rows}x{cols}"), expected),
                };
                // An N×n matrix with N = 0 is written `[]` (SPEC §4).
                let ok = rows_v.len() == *rows
                    && rows_v.iter().all(|r| {
                        matches!(r, Value::Array(c) if c.len() == *cols
                            && c.iter().all(|x| !x.is_array() && number(x).is_some()))
                    });
                if !ok {
                    return self.shape(output, at, format!("{rows}x{cols}"), expected);
                }
                for (i, r) in rows_v.iter().enumerate() {
                    let r = r.as_array().expect("checked above");
                    for (j, e) in r.iter().enumerate() {
                        let idx = [at, &[i, j]].concat();
                        let e = number(e).expect("checked above");
                        self.element(output, &idx, data[i * cols + j], e, tol);
                    }
                }
            }
            Out::Frames(list) => {
                let l = match expected {
                    Value::Array(l) if l.len() == list.len() => l,
                    _ => {
                        return self.shape(
                            output,
                            at,
                            format!("list of {} matrices", list.len()),
                            expected,
                        )
                    }
                };
                for (k, (a, e)) in list.iter().zip(l).enumerate() {
                    let idx = [at, &[k]].concat();
                    self.compare_at(output, &idx, a, e, tol);
                }
            }
        }
    }
}

/// Per-function statistics.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    /// Cases run.
    pub cases: usize,
    /// Cases passed.
    pub passed: usize,
    /// Cases failed.
    pub failed: usize,
    /// Largest absolute error over every compared element.
    pub max_abs_err: f64,
    /// Largest relative error (elements with |e| ≥ [`REL_FLOOR`]).
    pub max_rel_err: f64,
}

impl Stats {
    /// JSON object for the report.
    pub fn to_json(&self) -> Value {
        json!({
            "cases": self.cases,
            "passed": self.passed,
            "failed": self.failed,
            "max_abs_err": self.max_abs_err,
            "max_rel_err": self.max_rel_err,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: Tol = Tol {
        abs: 1e-6,
        rel: 1e-6,
    };

    #[test]
    fn pass_rule_edges() {
        assert!(T.passes(1.0 + 1.9e-6, 1.0));
        assert!(!T.passes(1.0 + 2.1e-6, 1.0));
        assert!(T.passes(f64::NAN, f64::NAN));
        assert!(!T.passes(0.0, f64::NAN));
        assert!(!T.passes(f64::NAN, 0.0));
        assert!(T.passes(f64::INFINITY, f64::INFINITY));
        assert!(!T.passes(f64::NEG_INFINITY, f64::INFINITY));
    }

    #[test]
    fn matrix_element_index_and_shape() {
        let a = Out::Matrix {
            rows: 2,
            cols: 2,
            data: vec![1.0, 2.0, 3.0, 4.0],
        };
        let mut c = CaseCheck::default();
        c.compare("result", &a, &json!([[1.0, 2.0], [3.0, 4.001]]), T);
        assert_eq!(c.failures.len(), 1);
        assert_eq!(c.failures[0].index, vec![1, 1]);
        assert_eq!(c.failures[0].kind, "value");

        let mut c = CaseCheck::default();
        c.compare("result", &a, &json!([[1.0, 2.0, 0.0], [3.0, 4.0, 0.0]]), T);
        assert_eq!(c.failures[0].kind, "shape");

        let mut c = CaseCheck::default();
        c.compare("result", &a, &json!([1.0, 2.0, 3.0, 4.0]), T);
        assert_eq!(c.failures[0].kind, "shape");
    }

    #[test]
    fn empty_matrix_and_booleans() {
        let a = Out::Matrix {
            rows: 0,
            cols: 3,
            data: vec![],
        };
        let mut c = CaseCheck::default();
        c.compare("result", &a, &json!([]), T);
        assert!(c.passed());

        let mut c = CaseCheck::default();
        c.compare("success", &Out::Bool(true), &json!(false), T);
        assert!(!c.passed());
        let mut c = CaseCheck::default();
        c.compare("success", &Out::Bool(true), &json!(1), T);
        assert_eq!(c.failures[0].kind, "shape");
    }

    #[test]
    fn statistics_and_cap() {
        let a = Out::Vector(vec![0.0; 20]);
        let mut c = CaseCheck::default();
        c.compare("result", &a, &json!(vec![1.0; 20]), T);
        assert_eq!(c.failures.len(), MAX_ELEMENT_FAILURES);
        assert_eq!(c.suppressed, 20 - MAX_ELEMENT_FAILURES);
        assert_eq!(c.max_abs, 1.0);
        assert_eq!(c.max_rel, 1.0);
    }
}
