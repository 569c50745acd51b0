//! Helpers shared by the integration tests of chapters 3–6 and of the analytic and robust IK.
#![allow(dead_code)]

#[rustfmt::skip]
pub mod reference_values;
pub mod ur5;

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6};

/// A 3×3 matrix from 9 row-major values.
pub fn m3(v: &[f64]) -> Matrix3<f64> {
    Matrix3::from_row_slice(v)
}

/// A 4×4 matrix from 16 row-major values.
pub fn m4(v: &[f64]) -> Matrix4<f64> {
    Matrix4::from_row_slice(v)
}

/// A 6×6 matrix from 36 row-major values.
pub fn m6(v: &[f64]) -> Matrix6<f64> {
    Matrix6::from_row_slice(v)
}

/// An r×c matrix from row-major values.
pub fn dm(r: usize, c: usize, v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_row_slice(r, c, v)
}

/// A vector.
pub fn dv(v: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(v)
}

/// The fixture pass rule, element by element: `|a − e| ≤ abs + rel·|e|`.
#[track_caller]
pub fn assert_close_slice(actual: &[f64], expected: &[f64], abs: f64, rel: f64) {
    assert_eq!(actual.len(), expected.len(), "length differs");
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!(
            (a - e).abs() <= abs + rel * e.abs(),
            "element {i} (column-major): actual {a:e}, expected {e:e}, tol abs {abs:e} rel {rel:e}\nactual   {actual:?}\nexpected {expected:?}"
        );
    }
}

/// `assert_close_slice` for two nalgebra matrices (any shape, compared column-major).
#[track_caller]
pub fn assert_close<R: nalgebra::Dim, C: nalgebra::Dim, S1, S2>(
    actual: &nalgebra::Matrix<f64, R, C, S1>,
    expected: &nalgebra::Matrix<f64, R, C, S2>,
    abs: f64,
) where
    S1: nalgebra::RawStorage<f64, R, C>,
    S2: nalgebra::RawStorage<f64, R, C>,
{
    assert_eq!(actual.shape(), expected.shape(), "shape differs");
    let a: Vec<f64> = actual.iter().copied().collect();
    let e: Vec<f64> = expected.iter().copied().collect();
    assert_close_slice(&a, &e, abs, 0.0);
}
