//! The shape and domain checks of `docs/SPEC.md` §2 and §6, with the one wording every
//! surface prints (`"FKinSpace: thetalist has 2 entries but Slist has 3 columns"`), numbers
//! printed as C's `%g` prints them ([`fmt_g`]), and fallible allocation of outputs sized by
//! the caller.
//!
//! The public functions take sizes, not matrices: the C ABI and the Python package call
//! them with the sizes their callers state (or their arrays' shapes) before anything is
//! read or copied, so each message is written once, here. The crate's own functions call
//! the same checks on their nalgebra arguments.
//!
//! ```
//! use modern_robotics::checks;
//! let e = checks::screw_list("FKinSpace", "Slist", 5, 3).unwrap_err();
//! assert_eq!(
//!     e.to_string(),
//!     "FKinSpace: Slist has 5 rows but must have 6 (one screw axis per column), it is 5x3"
//! );
//! assert_eq!(checks::screw_list("FKinSpace", "Slist", 6, 3), Ok(3));
//! ```

use crate::error::{Error, Result};
use nalgebra::{DMatrix, DVector, Matrix4, Matrix6};

/// The largest `intRes` accepted (ForwardDynamicsTrajectory, SimulateControl): bounded
/// work per trajectory row (`docs/SPEC.md` §6 rule 7).
pub const MAX_INT_RES: usize = 1_000_000;

/// `x` as C's `printf("%g", x)` prints it: 6 significant digits, trailing zeros dropped,
/// the exponent form `1e-300` / `1e+06` when the decimal exponent is below −4 or at least 6;
/// `nan`, `inf`, `-inf`.
pub fn fmt_g(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    if x == 0.0 {
        return if x.is_sign_negative() { "-0" } else { "0" }.into();
    }
    // Round to 6 significant digits first: the exponent is the rounded value's.
    let e = format!("{x:.5e}");
    let (mant, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let strip = |s: &str| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if !(-4..6).contains(&exp) {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", strip(mant), exp.abs())
    } else {
        let decimals = (5 - exp).max(0) as usize;
        strip(&format!("{x:.decimals$}"))
    }
}

/// A screw list (`Slist`, `Blist`) of `rows × cols` must have 6 rows; returns n = `cols`,
/// the number of joints (n = 0 is allowed). [`Error::DimensionMismatch`] otherwise.
pub fn screw_list(function: &'static str, name: &str, rows: usize, cols: usize) -> Result<usize> {
    if rows != 6 {
        return Err(Error::dimension(
            function,
            format!(
                "{name} has {rows} rows but must have 6 (one screw axis per column), it is \
                 {rows}x{cols}"
            ),
        ));
    }
    Ok(cols)
}

/// [`screw_list`] of a matrix.
pub(crate) fn check_screw_list(
    function: &'static str,
    name: &str,
    list: &DMatrix<f64>,
) -> Result<usize> {
    screw_list(function, name, list.nrows(), list.ncols())
}

/// A vector argument `name` of length `len` must have `n` entries, `n` being the number of
/// `unit` of `other` (e.g. `"thetalist"`, 2, 3, `"Slist"`, `"columns"` →
/// `"thetalist has 2 entries but Slist has 3 columns"`); [`Error::DimensionMismatch`]
/// otherwise.
pub fn entries(
    function: &'static str,
    name: &str,
    len: usize,
    n: usize,
    other: &str,
    unit: &str,
) -> Result<()> {
    if len != n {
        return Err(Error::dimension(
            function,
            format!("{name} has {len} entries but {other} has {n} {unit}"),
        ));
    }
    Ok(())
}

/// [`entries`] for a `DVector`.
pub(crate) fn check_len(
    function: &'static str,
    name: &str,
    v: &DVector<f64>,
    n: usize,
    other: &str,
    unit: &str,
) -> Result<()> {
    entries(function, name, v.len(), n, other, unit)
}

/// What a joint vector's length is compared with: `"Slist has n columns"`.
pub(crate) const SLIST_COLUMNS: (&str, &str) = ("Slist", "columns");

/// A joint vector must have n entries, n being the number of `against.1` of `against.0`.
pub(crate) fn check_vec(
    function: &'static str,
    name: &str,
    v: &DVector<f64>,
    n: usize,
    against: (&str, &str),
) -> Result<()> {
    check_len(function, name, v, n, against.0, against.1)
}

/// A frame list (`Mlist`) of `mlen` frames must hold n+1 and an inertia list (`Glist`) of
/// `glen` matrices n, for a chain of n joints; [`Error::DimensionMismatch`] otherwise. Any
/// sizes may be stated (they are compared without overflow).
pub fn frame_lists(
    function: &'static str,
    mname: &str,
    mlen: usize,
    gname: &str,
    glen: usize,
    n: usize,
) -> Result<()> {
    if mlen == 0 || mlen - 1 != n {
        return Err(Error::dimension(
            function,
            format!(
                "{mname} has {mlen} frames but Slist has {n} columns (expected {} frames)",
                n as u128 + 1
            ),
        ));
    }
    if glen != n {
        return Err(Error::dimension(
            function,
            format!("{gname} has {glen} inertia matrices but Slist has {n} columns (expected {n})"),
        ));
    }
    Ok(())
}

/// [`frame_lists`] of the lists themselves.
pub(crate) fn check_lists(
    function: &'static str,
    mname: &str,
    mlist: &[Matrix4<f64>],
    gname: &str,
    glist: &[Matrix6<f64>],
    n: usize,
) -> Result<()> {
    frame_lists(function, mname, mlist.len(), gname, glist.len(), n)
}

/// The first N×n matrix of a trajectory function (`thetamat`, `taumat`, `thetamatd`), of
/// `r × c`, must have n columns; returns N = `r`, which fixes the rows of the others.
/// [`Error::DimensionMismatch`] otherwise.
pub fn trajectory_columns(
    function: &'static str,
    name: &str,
    (r, c): (usize, usize),
    n: usize,
) -> Result<usize> {
    if c != n {
        return Err(Error::dimension(
            function,
            format!("{name} is {r}×{c} but Slist has {n} columns (expected N×{n})"),
        ));
    }
    Ok(r)
}

/// A trajectory matrix `name` of `r × c` must be `rows × cols`; `why` says where the
/// expected shape comes from (`"thetamat is 5×3"`). [`Error::DimensionMismatch`] otherwise.
pub fn matrix(
    function: &'static str,
    name: &str,
    (r, c): (usize, usize),
    rows: usize,
    cols: usize,
    why: &str,
) -> Result<()> {
    if r != rows || c != cols {
        return Err(Error::dimension(
            function,
            format!("{name} is {r}×{c} but {why} (expected {rows}×{cols})"),
        ));
    }
    Ok(())
}

/// An N×k trajectory matrix must have the expected shape.
pub(crate) fn check_mat(
    function: &'static str,
    name: &str,
    m: &DMatrix<f64>,
    rows: usize,
    cols: usize,
    why: &str,
) -> Result<()> {
    matrix(function, name, m.shape(), rows, cols, why)
}

/// An output matrix's shape, written into by a `Model` method.
pub(crate) fn check_out_shape(
    function: &'static str,
    name: &str,
    m: &DMatrix<f64>,
    rows: usize,
    cols: usize,
) -> Result<()> {
    if m.shape() != (rows, cols) {
        return Err(Error::dimension(
            function,
            format!(
                "{name} is {}x{} but must be {rows}x{cols}",
                m.nrows(),
                m.ncols()
            ),
        ));
    }
    Ok(())
}

/// Checks a tolerance-like argument: `x ≥ 0` (NaN is rejected).
pub(crate) fn check_nonnegative(function: &'static str, name: &str, x: f64) -> Result<()> {
    if x >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(
            function,
            format!("{name} must be >= 0, got {name} = {}", fmt_g(x)),
        ))
    }
}

/// Checks a strictly positive argument: `x > 0` (NaN is rejected).
pub(crate) fn check_positive(function: &'static str, name: &str, x: f64) -> Result<()> {
    if x > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(
            function,
            format!("{name} must be > 0, got {name} = {}", fmt_g(x)),
        ))
    }
}

/// `dt > 0` (a NaN is rejected too), with the crate's wording
/// (`dt must be > 0, got dt = 0`); public so that the Python package checks a batch's `dt`
/// before anything is copied, in the same words.
pub fn dt(function: &'static str, dt: f64) -> Result<()> {
    check_positive(function, "dt", dt)
}

/// [`dt`] under the name the crate's functions use.
pub(crate) fn check_dt(function: &'static str, value: f64) -> Result<()> {
    dt(function, value)
}

/// `1 ≤ intRes ≤ 1 000 000` ([`MAX_INT_RES`]): bounded work per trajectory row;
/// [`Error::InvalidArgument`] otherwise.
pub fn int_res(function: &'static str, int_res: usize) -> Result<()> {
    if !(1..=MAX_INT_RES).contains(&int_res) {
        return Err(Error::invalid(
            function,
            format!("intRes must be in [1, {MAX_INT_RES}], got intRes = {int_res}"),
        ));
    }
    Ok(())
}

/// A zero `rows×cols` matrix, allocated fallibly: a size that overflows or does not fit
/// in memory is [`Error::InvalidArgument`] naming `what`, never an abort.
pub(crate) fn alloc_matrix(
    function: &'static str,
    what: &str,
    rows: usize,
    cols: usize,
) -> Result<DMatrix<f64>> {
    let mut data: Vec<f64> = Vec::new();
    match rows.checked_mul(cols) {
        Some(len) if data.try_reserve_exact(len).is_ok() => {
            data.resize(len, 0.0);
            Ok(DMatrix::from_vec(rows, cols, data))
        }
        _ => Err(Error::invalid(
            function,
            format!("{what} is {rows}×{cols}: too large to allocate"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_like_percent_g() {
        // The strings C's printf("%g", x) gives for these values.
        for (x, want) in [
            (-1e-300, "-1e-300"),
            (0.0, "0"),
            (1e-3, "0.001"),
            (1e-5, "1e-05"),
            (123456.0, "123456"),
            (1234567.0, "1.23457e+06"),
            (0.5, "0.5"),
            (-2.25, "-2.25"),
            (999999.5, "1e+06"),
            (1e300, "1e+300"),
            (f64::NAN, "nan"),
            (f64::NEG_INFINITY, "-inf"),
            (3.0, "3"),
            (0.0001234567, "0.000123457"),
        ] {
            assert_eq!(fmt_g(x), want, "{x:e}");
        }
    }

    #[test]
    fn checks() {
        assert_eq!(check_screw_list("F", "Slist", &DMatrix::zeros(6, 3)), Ok(3));
        let e = check_screw_list("FKinSpace", "Slist", &DMatrix::zeros(5, 3)).unwrap_err();
        assert_eq!(e.category(), "dimension_mismatch");
        assert!(e.to_string().starts_with("FKinSpace: Slist has 5 rows"));
        let e = check_len(
            "FKinSpace",
            "thetalist",
            &DVector::zeros(2),
            3,
            "Slist",
            "columns",
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "FKinSpace: thetalist has 2 entries but Slist has 3 columns"
        );
        assert!(check_nonnegative("IKinBody", "eomg", 0.0).is_ok());
        assert!(check_nonnegative("IKinBody", "eomg", f64::NAN).is_err());
        assert_eq!(
            check_nonnegative("IKinBody", "eomg", -1e-300)
                .unwrap_err()
                .to_string(),
            "IKinBody: eomg must be >= 0, got eomg = -1e-300"
        );
        assert!(check_positive("EulerStep", "dt", 0.0).is_err());
        assert!(check_positive("EulerStep", "dt", 1e-3).is_ok());
        assert!(int_res("F", 1).is_ok());
        assert!(int_res("F", MAX_INT_RES).is_ok());
        for bad in [0, MAX_INT_RES + 1, usize::MAX] {
            assert_eq!(
                int_res("F", bad).unwrap_err().category(),
                "invalid_argument"
            );
        }
        assert_eq!(alloc_matrix("F", "x", 2, 3).unwrap(), DMatrix::zeros(2, 3));
        for (r, c) in [(usize::MAX, 2), (1 << 40, 1 << 20)] {
            assert_eq!(
                alloc_matrix("F", "x", r, c).unwrap_err().category(),
                "invalid_argument"
            );
        }
    }
}
