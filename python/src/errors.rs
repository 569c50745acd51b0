//! The package's exceptions: the crate's three error categories as `ValueError` subclasses.
//!
//! ```text
//! ValueError
//! └── ModernRoboticsError          every error the crate reports
//!     ├── DimensionMismatch        shapes disagree            (dimension_mismatch)
//!     ├── InvalidArgument          a value outside its domain (invalid_argument)
//!     └── Singular                 a matrix that must be inverted is singular (singular)
//! ```
//!
//! The message is the crate's: `"<function>: <what is wrong, with the shapes or values>"`.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

create_exception!(
    modern_robotics_rs,
    ModernRoboticsError,
    PyValueError,
    "Base class of the errors the Modern Robotics functions raise (a ValueError)."
);
create_exception!(
    modern_robotics_rs,
    DimensionMismatch,
    ModernRoboticsError,
    "Shapes disagree: Slist not 6xn, thetalist not n entries, Mlist not n+1 frames, ..."
);
create_exception!(
    modern_robotics_rs,
    InvalidArgument,
    ModernRoboticsError,
    "A value outside its domain: N < 2, Tf <= 0, method not 3 or 5, dt <= 0, intRes < 1, ..."
);
create_exception!(
    modern_robotics_rs,
    Singular,
    ModernRoboticsError,
    "A matrix that must be inverted is singular (the mass matrix in ForwardDynamics)."
);

/// A `DimensionMismatch` with this message.
pub fn dimension_mismatch(message: String) -> PyErr {
    DimensionMismatch::new_err(message)
}

/// An `InvalidArgument` with this message.
pub fn invalid_argument(message: String) -> PyErr {
    InvalidArgument::new_err(message)
}

/// The crate's error as the exception of its category.
pub fn to_py(e: modern_robotics::Error) -> PyErr {
    let message = e.to_string();
    match e.category() {
        "dimension_mismatch" => DimensionMismatch::new_err(message),
        "singular" => Singular::new_err(message),
        _ => InvalidArgument::new_err(message),
    }
}

/// A number as C's `%g` prints it (six significant digits), for messages: the crate's.
pub use modern_robotics::fmt_g;

#[cfg(test)]
mod tests {
    use super::fmt_g;

    #[test]
    fn fmt_g_matches_c() {
        assert_eq!(fmt_g(0.0), "0");
        assert_eq!(fmt_g(-1e-300), "-1e-300");
        assert_eq!(fmt_g(2.5), "2.5");
        assert_eq!(fmt_g(1234567.0), "1.23457e+06");
        assert_eq!(fmt_g(0.0001), "0.0001");
        assert_eq!(fmt_g(0.00001), "1e-05");
        assert_eq!(fmt_g(9.9999999), "10");
        assert_eq!(fmt_g(f64::NAN), "nan");
    }
}
