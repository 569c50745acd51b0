//! The robot JSON of `mr-urdf` (`docs/SPEC.md`, "Robots from URDF"): writing and reading.

use super::{JointType, Robot};
use crate::checks::fmt_g;
use crate::error::{Error, Result};
use crate::rigid_body::{adjoint, trans_inv};
use nalgebra::{DMatrix, Matrix3, Matrix4, Matrix6, Vector3};
use serde_json::Value;
use std::fmt::Write;

/// The function name of every `from_json` error (docs/SPEC.md §8 rule 9).
const FUNCTION: &str = "RobotFromJSON";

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

/// The keys of the robot JSON, in the order `write` prints them.
const KEYS: [&str; 16] = [
    "name", "base", "tip", "n", "joints", "types", "M", "Slist", "Blist", "Mlist", "Glist",
    "lower", "upper", "velocity", "effort", "g",
];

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

/// A row-major nested list of `rows` × `cols` numbers; returns the column-major matrix.
fn read_matrix(v: &Value, what: &str, rows: usize, cols: usize) -> Result<DMatrix<f64>> {
    let list = v
        .as_array()
        .ok_or_else(|| bad(format!("{what} is not a list of rows")))?;
    if list.len() != rows {
        return Err(bad(format!("{what} has {} rows (need {rows})", list.len())));
    }
    let mut m = DMatrix::zeros(rows, cols);
    for (i, row) in list.iter().enumerate() {
        let row = row
            .as_array()
            .ok_or_else(|| bad(format!("{what} row {i} is not a list")))?;
        if row.len() != cols {
            return Err(bad(format!(
                "{what} row {i} has {} entries (need {cols})",
                row.len()
            )));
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
        return Err(bad(format!(
            "\"{key}\" has {} matrices (need {count})",
            list.len()
        )));
    }
    list.iter()
        .enumerate()
        .map(|(k, v)| {
            let m = read_matrix(v, &format!("{key}[{k}]"), N, N)?;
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
        return Err(bad(format!(
            "\"{key}\" has {} entries (need n = {n})",
            list.len()
        )));
    }
    list.iter()
        .enumerate()
        .map(|(k, v)| match v {
            Value::Null => Ok(None),
            v => finite(v, &format!("{key}[{k}]")).map(Some),
        })
        .collect()
}

/// The largest magnitude of the entries.
fn largest<'a>(entries: impl IntoIterator<Item = &'a f64>) -> f64 {
    entries.into_iter().fold(0.0_f64, |a, x| a.max(x.abs()))
}

/// `what` is a rigid transform: `‖RᵀR − I‖_F ≤ 1e-6`, `det R > 0`, bottom row `[0 0 0 1]`
/// (the test of the robust IK solver, docs/SPEC.md §9).
fn rigid(t: &Matrix4<f64>, what: &str) -> Result<()> {
    let r = t.fixed_view::<3, 3>(0, 0).into_owned();
    let orth = (r.transpose() * r - Matrix3::identity()).norm();
    let bottom = [t[(3, 0)], t[(3, 1)], t[(3, 2)], t[(3, 3)]];
    // Written so that a NaN (huge finite entries can give ∞ − ∞) fails the test.
    let is_rigid = orth <= 1e-6 && r.determinant() > 0.0 && bottom == [0.0, 0.0, 0.0, 1.0];
    if !is_rigid {
        return Err(bad(format!(
            "{what} is not a rigid transform (‖RᵀR − I‖ = {}, det R = {}, bottom row {}, {}, {}, {})",
            fmt_g(orth),
            fmt_g(r.determinant()),
            fmt_g(bottom[0]),
            fmt_g(bottom[1]),
            fmt_g(bottom[2]),
            fmt_g(bottom[3])
        )));
    }
    Ok(())
}

/// What `from_urdf` guarantees of a robot (docs/SPEC.md §8 rule 9), checked on one read
/// from JSON: rigid frames, unit screws of the joints' types, `Blist = [Ad_{M⁻¹}] Slist`,
/// symmetric spatial inertias with one non-negative mass, limits in order.
fn check(r: &Robot) -> Result<()> {
    const TOL: f64 = 1e-9;
    for (k, (lo, hi)) in r.lower.iter().zip(&r.upper).enumerate() {
        if let (Some(lo), Some(hi)) = (lo, hi) {
            if lo > hi {
                return Err(bad(format!(
                    "lower[{k}] = {} is above upper[{k}] = {}",
                    fmt_g(*lo),
                    fmt_g(*hi)
                )));
            }
        }
    }
    for (key, list) in [("velocity", &r.velocity), ("effort", &r.effort)] {
        if let Some((k, v)) = list
            .iter()
            .enumerate()
            .find_map(|(k, v)| v.filter(|v| *v < 0.0).map(|v| (k, v)))
        {
            return Err(bad(format!("{key}[{k}] = {} is negative", fmt_g(v))));
        }
    }
    rigid(&r.m, "\"M\"")?;
    for (k, f) in r.mlist.iter().enumerate() {
        rigid(f, &format!("Mlist[{k}]"))?;
    }
    for (i, ty) in r.types.iter().enumerate() {
        let s = r.slist.column(i);
        let w = Vector3::new(s[0], s[1], s[2]).norm();
        let v = Vector3::new(s[3], s[4], s[5]).norm();
        let unit = match ty {
            JointType::Revolute | JointType::Continuous => (w - 1.0).abs() <= TOL,
            JointType::Prismatic => w <= TOL && (v - 1.0).abs() <= TOL,
        };
        if !unit {
            return Err(bad(format!(
                "Slist column {i} is not a unit screw of a {ty} joint (‖ω‖ = {}, ‖v‖ = {})",
                fmt_g(w),
                fmt_g(v)
            )));
        }
    }
    let want = adjoint(&trans_inv(&r.m)) * &r.slist;
    let scale = largest(r.blist.iter()).max(1.0);
    let diff =
        (&r.blist - &want).iter().fold(
            0.0_f64,
            |a, x| if x.is_nan() { f64::NAN } else { a.max(x.abs()) },
        );
    let matches = diff <= TOL * scale;
    if !matches {
        return Err(bad(format!(
            "Blist is not [Ad_(M^-1)] Slist (they differ by {})",
            fmt_g(diff)
        )));
    }
    for (k, g) in r.glist.iter().enumerate() {
        let scale = largest(g.iter());
        let symmetric = largest((g - g.transpose()).iter()) <= TOL * scale;
        if !symmetric {
            return Err(bad(format!("Glist[{k}] is not symmetric")));
        }
        let m = [g[(3, 3)], g[(4, 4)], g[(5, 5)]];
        if m.iter().any(|x| *x < 0.0) {
            return Err(bad(format!(
                "Glist[{k}] has a negative mass ({}, {}, {})",
                fmt_g(m[0]),
                fmt_g(m[1]),
                fmt_g(m[2])
            )));
        }
        let top = largest(m.iter());
        if m.iter().any(|x| (x - m[0]).abs() > TOL * top) {
            return Err(bad(format!(
                "Glist[{k}] has unequal masses ({}, {}, {}) on its lower diagonal",
                fmt_g(m[0]),
                fmt_g(m[1]),
                fmt_g(m[2])
            )));
        }
    }
    Ok(())
}

pub(super) fn read(input: &str) -> Result<Robot> {
    let value: Value = serde_json::from_str(input).map_err(|e| bad(format!("not JSON: {e}")))?;
    let doc = value
        .as_object()
        .ok_or_else(|| bad("the document is not a JSON object".into()))?;
    if let Some(extra) = doc.keys().find(|k| !KEYS.contains(&k.as_str())) {
        return Err(bad(format!(
            "unknown key \"{}\"",
            super::urdf::quote(extra)
        )));
    }
    if let Some(missing) = KEYS.iter().find(|k| !doc.contains_key(**k)) {
        return Err(bad(format!("key \"{missing}\" missing")));
    }
    let n = get(doc, "n")?
        .as_u64()
        .ok_or_else(|| bad("\"n\" is not a non-negative integer".into()))?;
    let n = usize::try_from(n).map_err(|_| bad(format!("\"n\" = {n} is too large")))?;
    let names = |key: &str| -> Result<Vec<String>> {
        let list = get(doc, key)?
            .as_array()
            .ok_or_else(|| bad(format!("\"{key}\" is not a list")))?;
        if list.len() != n {
            return Err(bad(format!(
                "\"{key}\" has {} entries (need n = {n})",
                list.len()
            )));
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
                    "types[{k}] = \"{}\" is not revolute, continuous or prismatic",
                    super::urdf::quote(t)
                ))
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let m4 = read_matrix(get(doc, "M")?, "\"M\"", 4, 4)?;
    let slist = read_matrix(get(doc, "Slist")?, "\"Slist\"", 6, n)?;
    let blist = read_matrix(get(doc, "Blist")?, "\"Blist\"", 6, n)?;
    let mlist = frames::<4>(doc, "Mlist", n + 1)?;
    let glist: Vec<Matrix6<f64>> = frames::<6>(doc, "Glist", n)?;
    let g = get(doc, "g")?
        .as_array()
        .ok_or_else(|| bad("\"g\" is not a list".into()))?;
    if g.len() != 3 {
        return Err(bad(format!("\"g\" has {} entries (need 3)", g.len())));
    }
    let g = Vector3::new(
        finite(&g[0], "g[0]")?,
        finite(&g[1], "g[1]")?,
        finite(&g[2], "g[2]")?,
    );
    let robot = Robot {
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
    };
    check(&robot)?;
    Ok(robot)
}
