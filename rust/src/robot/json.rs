//! The robot JSON of `mr-urdf` (`docs/SPEC.md`, "Robots from URDF"): writing and reading.

use super::{JointType, Robot};
use crate::error::{Error, Result};
use nalgebra::{DMatrix, Matrix4, Matrix6, Vector3};
use serde_json::Value;
use std::fmt::Write;

const FUNCTION: &str = "Robot::from_json";

/// A finite `f64` in the shortest form that reads back to the same value.
fn num(out: &mut String, x: f64) {
    // `{:?}` is the shortest round-trip form ("0.1", "1e-7", "-0.0", "2.0"), valid JSON
    // for every finite value; the importer never produces a non-finite one.
    let _ = write!(out, "{x:?}");
}

fn matrix<R, C, S>(out: &mut String, m: &nalgebra::Matrix<f64, R, C, S>, indent: &str)
where
    R: nalgebra::Dim,
    C: nalgebra::Dim,
    S: nalgebra::RawStorage<f64, R, C>,
{
    out.push('[');
    for i in 0..m.nrows() {
        if i > 0 {
            out.push(',');
        }
        out.push('\n');
        out.push_str(indent);
        out.push_str("  [");
        for j in 0..m.ncols() {
            if j > 0 {
                out.push_str(", ");
            }
            num(out, m[(i, j)]);
        }
        out.push(']');
    }
    out.push('\n');
    out.push_str(indent);
    out.push(']');
}

fn string(out: &mut String, s: &str) {
    out.push_str(&Value::from(s).to_string());
}

fn options(out: &mut String, list: &[Option<f64>]) {
    out.push('[');
    for (k, x) in list.iter().enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        match x {
            Some(x) => num(out, *x),
            None => out.push_str("null"),
        }
    }
    out.push(']');
}

fn strings(out: &mut String, list: impl Iterator<Item = impl AsRef<str>>) {
    out.push('[');
    for (k, s) in list.enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        string(out, s.as_ref());
    }
    out.push(']');
}

fn matrices<const N: usize>(out: &mut String, list: &[nalgebra::SMatrix<f64, N, N>]) {
    out.push('[');
    for (k, m) in list.iter().enumerate() {
        out.push_str(if k > 0 { ",\n    " } else { "\n    " });
        matrix(out, m, "    ");
    }
    out.push_str(if list.is_empty() { "]" } else { "\n  ]" });
}

pub(super) fn write(r: &Robot) -> String {
    let mut o = String::with_capacity(4096 + 2048 * r.dof());
    o.push_str("{\n  \"name\": ");
    string(&mut o, &r.name);
    o.push_str(",\n  \"base\": ");
    string(&mut o, &r.base);
    o.push_str(",\n  \"tip\": ");
    string(&mut o, &r.tip);
    let _ = write!(o, ",\n  \"n\": {}", r.dof());
    o.push_str(",\n  \"joints\": ");
    strings(&mut o, r.joints.iter());
    o.push_str(",\n  \"types\": ");
    strings(&mut o, r.types.iter().map(|t| t.as_str()));
    o.push_str(",\n  \"M\": ");
    matrix(&mut o, &r.m, "  ");
    o.push_str(",\n  \"Slist\": ");
    matrix(&mut o, &r.slist, "  ");
    o.push_str(",\n  \"Blist\": ");
    matrix(&mut o, &r.blist, "  ");
    o.push_str(",\n  \"Mlist\": ");
    matrices(&mut o, &r.mlist);
    o.push_str(",\n  \"Glist\": ");
    matrices(&mut o, &r.glist);
    for (key, list) in [
        ("lower", &r.lower),
        ("upper", &r.upper),
        ("velocity", &r.velocity),
        ("effort", &r.effort),
    ] {
        let _ = write!(o, ",\n  \"{key}\": ");
        options(&mut o, list);
    }
    o.push_str(",\n  \"g\": [");
    for k in 0..3 {
        if k > 0 {
            o.push_str(", ");
        }
        num(&mut o, r.g[k]);
    }
    o.push_str("]\n}\n");
    o
}

fn bad(message: String) -> Error {
    Error::invalid(FUNCTION, message)
}

fn get<'a>(doc: &'a serde_json::Map<String, Value>, key: &str) -> Result<&'a Value> {
    doc.get(key)
        .ok_or_else(|| bad(format!("key \"{key}\" missing")))
}

fn text(doc: &serde_json::Map<String, Value>, key: &str) -> Result<String> {
    get(doc, key)?
        .as_str()
        .map(str::to_owned)
        .ok_or_else(|| bad(format!("\"{key}\" is not a string")))
}

fn finite(v: &Value, what: &str) -> Result<f64> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(bad(format!("{what} is not a finite number"))),
    }
}

/// A row-major nested list of `rows` × `cols` numbers (`cols` = None: any, the same in
/// every row); returns the column-major matrix.
fn read_matrix(v: &Value, what: &str, rows: usize, cols: Option<usize>) -> Result<DMatrix<f64>> {
    let list = v
        .as_array()
        .ok_or_else(|| bad(format!("{what} is not a list of rows")))?;
    if list.len() != rows {
        return Err(Error::dimension(
            FUNCTION,
            format!("{what} has {} rows (need {rows})", list.len()),
        ));
    }
    let ncols = match cols {
        Some(c) => c,
        None => list
            .first()
            .and_then(Value::as_array)
            .map_or(0, |r| r.len()),
    };
    let mut m = DMatrix::zeros(rows, ncols);
    for (i, row) in list.iter().enumerate() {
        let row = row
            .as_array()
            .ok_or_else(|| bad(format!("{what} row {i} is not a list")))?;
        if row.len() != ncols {
            return Err(Error::dimension(
                FUNCTION,
                format!("{what} row {i} has {} entries (need {ncols})", row.len()),
            ));
        }
        for (j, x) in row.iter().enumerate() {
            m[(i, j)] = finite(x, &format!("{what}[{i}][{j}]"))?;
        }
    }
    Ok(m)
}

fn frames<const N: usize>(
    doc: &serde_json::Map<String, Value>,
    key: &str,
    count: usize,
) -> Result<Vec<nalgebra::SMatrix<f64, N, N>>> {
    let list = get(doc, key)?
        .as_array()
        .ok_or_else(|| bad(format!("\"{key}\" is not a list of matrices")))?;
    if list.len() != count {
        return Err(Error::dimension(
            FUNCTION,
            format!("\"{key}\" has {} matrices (need {count})", list.len()),
        ));
    }
    list.iter()
        .enumerate()
        .map(|(k, v)| {
            let m = read_matrix(v, &format!("{key}[{k}]"), N, Some(N))?;
            Ok(nalgebra::SMatrix::<f64, N, N>::from_iterator(
                m.iter().copied(),
            ))
        })
        .collect()
}

fn limits(doc: &serde_json::Map<String, Value>, key: &str, n: usize) -> Result<Vec<Option<f64>>> {
    let list = get(doc, key)?
        .as_array()
        .ok_or_else(|| bad(format!("\"{key}\" is not a list")))?;
    if list.len() != n {
        return Err(Error::dimension(
            FUNCTION,
            format!("\"{key}\" has {} entries (need n = {n})", list.len()),
        ));
    }
    list.iter()
        .enumerate()
        .map(|(k, v)| match v {
            Value::Null => Ok(None),
            v => finite(v, &format!("{key}[{k}]")).map(Some),
        })
        .collect()
}

pub(super) fn read(input: &str) -> Result<Robot> {
    let value: Value = serde_json::from_str(input).map_err(|e| bad(format!("not JSON: {e}")))?;
    let doc = value
        .as_object()
        .ok_or_else(|| bad("the document is not a JSON object".into()))?;
    let n = get(doc, "n")?
        .as_u64()
        .ok_or_else(|| bad("\"n\" is not a non-negative integer".into()))?;
    let n = usize::try_from(n).map_err(|_| bad(format!("\"n\" = {n} is too large")))?;
    let names = |key: &str| -> Result<Vec<String>> {
        let list = get(doc, key)?
            .as_array()
            .ok_or_else(|| bad(format!("\"{key}\" is not a list")))?;
        if list.len() != n {
            return Err(Error::dimension(
                FUNCTION,
                format!("\"{key}\" has {} entries (need n = {n})", list.len()),
            ));
        }
        list.iter()
            .enumerate()
            .map(|(k, v)| {
                v.as_str()
                    .map(str::to_owned)
                    .ok_or_else(|| bad(format!("{key}[{k}] is not a string")))
            })
            .collect()
    };
    let joints = names("joints")?;
    let types = names("types")?
        .iter()
        .enumerate()
        .map(|(k, t)| {
            JointType::from_name(t).ok_or_else(|| {
                bad(format!(
                    "types[{k}] = \"{t}\" is not revolute, continuous or prismatic"
                ))
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let m4 = read_matrix(get(doc, "M")?, "\"M\"", 4, Some(4))?;
    let slist = read_matrix(get(doc, "Slist")?, "\"Slist\"", 6, Some(n))?;
    let blist = read_matrix(get(doc, "Blist")?, "\"Blist\"", 6, Some(n))?;
    let mlist = frames::<4>(doc, "Mlist", n + 1)?;
    let glist: Vec<Matrix6<f64>> = frames::<6>(doc, "Glist", n)?;
    let g = get(doc, "g")?
        .as_array()
        .ok_or_else(|| bad("\"g\" is not a list".into()))?;
    if g.len() != 3 {
        return Err(Error::dimension(
            FUNCTION,
            format!("\"g\" has {} entries (need 3)", g.len()),
        ));
    }
    let g = Vector3::new(
        finite(&g[0], "g[0]")?,
        finite(&g[1], "g[1]")?,
        finite(&g[2], "g[2]")?,
    );
    Ok(Robot {
        name: text(doc, "name")?,
        base: text(doc, "base")?,
        tip: text(doc, "tip")?,
        joints,
        types,
        m: Matrix4::from_iterator(m4.iter().copied()),
        slist,
        blist,
        mlist,
        glist,
        g,
        lower: limits(doc, "lower", n)?,
        upper: limits(doc, "upper", n)?,
        velocity: limits(doc, "velocity", n)?,
        effort: limits(doc, "effort", n)?,
    })
}
