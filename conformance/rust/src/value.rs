//! Outputs of a library call in a backend-neutral form, and the JSON → nalgebra input
//! conversions (row-major nested lists → column-major matrices).

use modern_robotics as mr;
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, SMatrix, Vector3, Vector6};
use serde_json::{Map, Value};

/// One output of a library call, flattened to what a fixture can express.
#[derive(Debug, Clone, PartialEq)]
pub enum Out {
    /// A number (`theta`, `DistanceToSO3`, the time scalings).
    Scalar(f64),
    /// A boolean (`NearZero`, `TestIfSO3`, IK `success`).
    Bool(bool),
    /// A vector, compared with a flat JSON list.
    Vector(Vec<f64>),
    /// A matrix, `data` row-major, compared with a nested JSON list.
    Matrix {
        /// Number of rows.
        rows: usize,
        /// Number of columns.
        cols: usize,
        /// The elements, row by row.
        data: Vec<f64>,
    },
    /// A list of matrices (the frames of ScrewTrajectory / CartesianTrajectory).
    Frames(Vec<Out>),
}

impl Out {
    /// Any nalgebra matrix (fixed or dynamic) as an [`Out::Matrix`].
    pub fn matrix<R, C, S>(m: &nalgebra::Matrix<f64, R, C, S>) -> Out
    where
        R: nalgebra::Dim,
        C: nalgebra::Dim,
        S: nalgebra::RawStorage<f64, R, C>,
    {
        let (rows, cols) = m.shape();
        let mut data = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for j in 0..cols {
                data.push(m[(i, j)]);
            }
        }
        Out::Matrix { rows, cols, data }
    }

    /// Any nalgebra column vector as an [`Out::Vector`].
    pub fn vector<R, S>(v: &nalgebra::Matrix<f64, R, nalgebra::U1, S>) -> Out
    where
        R: nalgebra::Dim,
        S: nalgebra::RawStorage<f64, R, nalgebra::U1>,
    {
        Out::Vector(v.iter().copied().collect())
    }

    /// A list of 4×4 frames as an [`Out::Frames`].
    pub fn frames(list: &[Matrix4<f64>]) -> Out {
        Out::Frames(list.iter().map(Out::matrix).collect())
    }
}

/// Why a call produced no outputs.
#[derive(Debug, Clone, PartialEq)]
pub enum CallErr {
    /// The library (or, for fixed-size Rust types, the input conversion) rejected the input
    /// with one of the shared categories.
    Category {
        /// `dimension_mismatch`, `invalid_argument` or `singular`.
        category: &'static str,
        /// The message.
        message: String,
    },
    /// The fixture itself is unusable (a missing input, a string where a number belongs).
    Fixture(String),
}

impl From<mr::Error> for CallErr {
    fn from(e: mr::Error) -> Self {
        CallErr::Category {
            category: e.category(),
            message: e.to_string(),
        }
    }
}

fn dim(message: String) -> CallErr {
    CallErr::Category {
        category: "dimension_mismatch",
        message,
    }
}

/// Reads a JSON number; the strings `"NaN"`, `"Infinity"`, `"-Infinity"` (and `inf`, `nan`,
/// any case) stand for the non-finite values JSON cannot spell.
pub fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Number(n) => n.as_f64(),
        Value::String(s) => match s.to_ascii_lowercase().as_str() {
            "nan" | "+nan" | "-nan" => Some(f64::NAN),
            "infinity" | "+infinity" | "inf" | "+inf" => Some(f64::INFINITY),
            "-infinity" | "-inf" => Some(f64::NEG_INFINITY),
            _ => None,
        },
        _ => None,
    }
}

/// A list of numbers (each read by [`number`]); `what` names it in the messages.
pub fn nums(v: Option<&Value>, what: &str) -> Result<Vec<f64>, String> {
    let a = v
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what} missing or not a list"))?;
    a.iter()
        .map(|x| number(x).ok_or_else(|| format!("{what}: {x} is not a number")))
        .collect()
}

/// A row-major nested list of numbers as a matrix (0 columns for an empty list); `what`
/// names it in the messages.
pub fn matrix(v: Option<&Value>, what: &str) -> Result<DMatrix<f64>, String> {
    let rows = v
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{what} missing or not a list"))?;
    let r: Vec<Vec<f64>> = rows
        .iter()
        .map(|row| nums(Some(row), what))
        .collect::<Result<_, _>>()?;
    let ncols = r.first().map_or(0, Vec::len);
    if r.iter().any(|x| x.len() != ncols) {
        return Err(format!("{what}: ragged rows"));
    }
    Ok(DMatrix::from_fn(r.len(), ncols, |i, j| r[i][j]))
}

/// An IK case's `form` (`"space"` or `"body"`) and the key of its screw list (`"Slist"` or
/// `"Blist"`).
pub fn ik_form(form: Option<&Value>) -> Result<(mr::IkForm, &'static str), String> {
    match form.and_then(Value::as_str) {
        Some("space") => Ok((mr::IkForm::Space, "Slist")),
        Some("body") => Ok((mr::IkForm::Body, "Blist")),
        _ => Err("form must be \"space\" or \"body\"".into()),
    }
}

/// A short description of a JSON value's shape, for messages ("2x2", "list of 4", "number").
pub fn shape_of(v: &Value) -> String {
    match v {
        Value::Array(a) => match a.first() {
            Some(Value::Array(r)) => format!("{}x{}", a.len(), r.len()),
            _ => format!("list of {}", a.len()),
        },
        Value::Number(_) => "number".into(),
        Value::Bool(_) => "boolean".into(),
        Value::String(_) => "string".into(),
        Value::Null => "null".into(),
        Value::Object(_) => "object".into(),
    }
}

/// The inputs of one case, with typed accessors named after the reference's parameters.
pub struct Inputs<'a> {
    map: &'a Map<String, Value>,
}

impl<'a> Inputs<'a> {
    /// Wraps a case's `input` object.
    pub fn new(map: &'a Map<String, Value>) -> Self {
        Inputs { map }
    }

    /// The raw JSON value of input `name` (for inputs that are not numbers: the URDF text,
    /// link names).
    pub fn value(&self, name: &str) -> Option<&'a Value> {
        self.map.get(name)
    }

    fn get(&self, name: &str) -> Result<&'a Value, CallErr> {
        self.map
            .get(name)
            .ok_or_else(|| CallErr::Fixture(format!("input '{name}' is missing")))
    }

    fn leaf(name: &str, v: &Value) -> Result<f64, CallErr> {
        match v {
            Value::Array(_) => Err(dim(format!("input {name}: a list where a number belongs"))),
            _ => number(v).ok_or_else(|| {
                CallErr::Fixture(format!("input {name}: {} is not a number", shape_of(v)))
            }),
        }
    }

    /// A scalar (`Tf`, `dt`, `eomg`, `Kp`, …). A list in its place is a dimension mismatch.
    pub fn f64(&self, name: &str) -> Result<f64, CallErr> {
        let v = self.get(name)?;
        Self::leaf(name, v)
    }

    /// A non-negative integer (`N`, `method`, `intRes`). A negative or fractional value does
    /// not fit the Rust parameter type (`usize`/`u32`); it is outside every function's
    /// domain, so it counts as `invalid_argument`.
    pub fn uint(&self, name: &str) -> Result<u64, CallErr> {
        let x = self.f64(name)?;
        if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x <= u32::MAX as f64 {
            Ok(x as u64)
        } else {
            Err(CallErr::Category {
                category: "invalid_argument",
                message: format!("input {name} = {x} is not a non-negative integer"),
            })
        }
    }

    /// A flat list of numbers.
    pub fn list(&self, name: &str) -> Result<Vec<f64>, CallErr> {
        let v = self.get(name)?;
        Self::flat(name, v)
    }

    fn flat(name: &str, v: &Value) -> Result<Vec<f64>, CallErr> {
        match v {
            Value::Array(a) => a.iter().map(|x| Self::leaf(name, x)).collect(),
            Value::Number(_) | Value::String(_) => {
                Err(dim(format!("input {name}: a number where a list belongs")))
            }
            _ => Err(CallErr::Fixture(format!(
                "input {name}: {} is not a list",
                shape_of(v)
            ))),
        }
    }

    /// A row-major nested list → (rows, cols, row-major data). `[]` is 0 rows with
    /// `empty_cols` columns.
    fn nested(
        name: &str,
        v: &Value,
        empty_cols: usize,
    ) -> Result<(usize, usize, Vec<f64>), CallErr> {
        let rows = match v {
            Value::Array(a) => a,
            Value::Number(_) | Value::String(_) => {
                return Err(dim(format!(
                    "input {name}: a number where a matrix belongs"
                )))
            }
            _ => {
                return Err(CallErr::Fixture(format!(
                    "input {name}: {} is not a matrix",
                    shape_of(v)
                )))
            }
        };
        if rows.is_empty() {
            return Ok((0, empty_cols, Vec::new()));
        }
        let mut cols = None;
        let mut data = Vec::new();
        for (i, r) in rows.iter().enumerate() {
            let r = match r {
                Value::Array(r) => r,
                _ => return Err(dim(format!("input {name}: row {i} is not a list"))),
            };
            match cols {
                None => cols = Some(r.len()),
                Some(c) if c != r.len() => {
                    return Err(dim(format!(
                        "input {name}: ragged matrix (row 0 has {c} entries, row {i} has {})",
                        r.len()
                    )))
                }
                _ => {}
            }
            for x in r {
                data.push(Self::leaf(name, x)?);
            }
        }
        Ok((rows.len(), cols.unwrap_or(0), data))
    }

    fn fixed<const R: usize, const C: usize>(
        name: &str,
        v: &Value,
    ) -> Result<SMatrix<f64, R, C>, CallErr> {
        let (r, c, data) = Self::nested(name, v, 0)?;
        if r != R || c != C {
            return Err(dim(format!(
                "input {name} is {r}x{c} but the Rust parameter type is {R}x{C}"
            )));
        }
        Ok(SMatrix::<f64, R, C>::from_row_slice(&data))
    }

    fn fixed_vec<const R: usize>(name: &str, v: &Value) -> Result<SMatrix<f64, R, 1>, CallErr> {
        let data = Self::flat(name, v)?;
        if data.len() != R {
            return Err(dim(format!(
                "input {name} has {} entries but the Rust parameter type has {R}",
                data.len()
            )));
        }
        Ok(SMatrix::<f64, R, 1>::from_column_slice(&data))
    }

    /// A 3×3 matrix (fixed-size: a wrong shape is `dimension_mismatch`).
    pub fn mat3(&self, name: &str) -> Result<Matrix3<f64>, CallErr> {
        Self::fixed::<3, 3>(name, self.get(name)?)
    }
    /// A 4×4 matrix.
    pub fn mat4(&self, name: &str) -> Result<Matrix4<f64>, CallErr> {
        Self::fixed::<4, 4>(name, self.get(name)?)
    }
    /// A 3-vector.
    pub fn vec3(&self, name: &str) -> Result<Vector3<f64>, CallErr> {
        Self::fixed_vec::<3>(name, self.get(name)?)
    }
    /// A 6-vector.
    pub fn vec6(&self, name: &str) -> Result<Vector6<f64>, CallErr> {
        Self::fixed_vec::<6>(name, self.get(name)?)
    }
    /// A vector of any length.
    pub fn dvec(&self, name: &str) -> Result<DVector<f64>, CallErr> {
        Ok(DVector::from_vec(self.list(name)?))
    }
    /// A matrix of any shape; `[]` is read as 0×`empty_cols` (an N×n matrix with N = 0).
    pub fn dmat(&self, name: &str, empty_cols: usize) -> Result<DMatrix<f64>, CallErr> {
        let (r, c, data) = Self::nested(name, self.get(name)?, empty_cols)?;
        Ok(DMatrix::from_row_slice(r, c, &data))
    }
    /// A list of 4×4 matrices (`Mlist`, `Mtildelist`).
    pub fn mlist(&self, name: &str) -> Result<Vec<Matrix4<f64>>, CallErr> {
        self.mats::<4>(name)
    }
    /// A list of 6×6 matrices (`Glist`, `Gtildelist`).
    pub fn glist(&self, name: &str) -> Result<Vec<Matrix6<f64>>, CallErr> {
        self.mats::<6>(name)
    }
    fn mats<const D: usize>(&self, name: &str) -> Result<Vec<SMatrix<f64, D, D>>, CallErr> {
        match self.get(name)? {
            Value::Array(a) => a
                .iter()
                .enumerate()
                .map(|(k, m)| Self::fixed::<D, D>(&format!("{name}[{k}]"), m))
                .collect(),
            Value::Number(_) | Value::String(_) => Err(dim(format!(
                "input {name}: a number where a list of matrices belongs"
            ))),
            v => Err(CallErr::Fixture(format!(
                "input {name}: {} is not a list of matrices",
                shape_of(v)
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn inputs(v: Value) -> Map<String, Value> {
        v.as_object().expect("an object").clone()
    }

    #[test]
    fn nested_lists_are_row_major() {
        let m =
            inputs(json!({"R": [[1, 2, 3], [4, 5, 6], [7, 8, 9]], "S": [[1, 2], [3, 4], [5, 6]]}));
        let i = Inputs::new(&m);
        let r = i.mat3("R").unwrap();
        assert_eq!(r[(0, 1)], 2.0);
        assert_eq!(r[(1, 0)], 4.0);
        let s = i.dmat("S", 0).unwrap();
        assert_eq!(s.shape(), (3, 2));
        assert_eq!(s[(2, 1)], 6.0);
        let out = Out::matrix(&s);
        assert_eq!(
            out,
            Out::Matrix {
                rows: 3,
                cols: 2,
                data: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
            }
        );
    }

    #[test]
    fn fixed_size_shape_errors_are_dimension_mismatch() {
        let m = inputs(
            json!({"R": [[1, 0], [0, 1]], "g": [0, 0, 0, -9.8], "Mlist": [[[1]]],
                              "bad": [[1, 2], [3]], "z": [1, 2]}),
        );
        let i = Inputs::new(&m);
        let cat = |r: Result<(), CallErr>| match r {
            Err(CallErr::Category { category, .. }) => category,
            other => panic!("expected a category, got {other:?}"),
        };
        assert_eq!(cat(i.mat3("R").map(|_| ())), "dimension_mismatch");
        assert_eq!(cat(i.vec3("g").map(|_| ())), "dimension_mismatch");
        assert_eq!(cat(i.mlist("Mlist").map(|_| ())), "dimension_mismatch");
        assert_eq!(cat(i.dmat("bad", 0).map(|_| ())), "dimension_mismatch");
        assert_eq!(cat(i.f64("z").map(|_| ())), "dimension_mismatch");
        assert!(matches!(i.mat3("missing"), Err(CallErr::Fixture(_))));
    }

    #[test]
    fn empty_matrices_integers_and_non_finite_numbers() {
        let m = inputs(json!({"thetamat": [], "N": -1, "method": 2.5, "intRes": 8,
                              "V": ["NaN", "-Infinity", 1]}));
        let i = Inputs::new(&m);
        assert_eq!(i.dmat("thetamat", 3).unwrap().shape(), (0, 3));
        for k in ["N", "method"] {
            assert!(matches!(
                i.uint(k),
                Err(CallErr::Category {
                    category: "invalid_argument",
                    ..
                })
            ));
        }
        assert_eq!(i.uint("intRes").unwrap(), 8);
        let v = i.dvec("V").unwrap();
        assert!(v[0].is_nan());
        assert_eq!(v[1], f64::NEG_INFINITY);
    }
}
