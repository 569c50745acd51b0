// The UR5 of *Modern Robotics* Example 4.5, the arm the analytic and robust IK tests share.
// The integration tests reach it as `common::ur5`; the crate's own unit tests `include!` this
// file (so it holds items only, no inner attributes), and the chain is written down once.

use nalgebra::{DMatrix, Matrix4};

/// The UR5's lengths of Example 4.5 in metres: `(W1, W2, L1, L2, H1, H2)`.
pub const UR5_LENGTHS: (f64, f64, f64, f64, f64, f64) = (0.109, 0.082, 0.425, 0.392, 0.089, 0.095);

/// The UR5 of Example 4.5: its home pose M and its space screw axes Slist (6×6, one axis
/// per column).
pub fn ur5() -> (Matrix4<f64>, DMatrix<f64>) {
    let (w1, w2, l1, l2, h1, h2) = UR5_LENGTHS;
    #[rustfmt::skip]
    let m = Matrix4::new(
        -1.0, 0.0, 0.0, l1 + l2,
        0.0, 0.0, 1.0, w1 + w2,
        0.0, 1.0, 0.0, h1 - h2,
        0.0, 0.0, 0.0, 1.0,
    );
    #[rustfmt::skip]
    let s = DMatrix::from_column_slice(6, 6, &[
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, -h1, 0.0, 0.0,
        0.0, 1.0, 0.0, -h1, 0.0, l1,
        0.0, 1.0, 0.0, -h1, 0.0, l1 + l2,
        0.0, 0.0, -1.0, -w1, l1 + l2, 0.0,
        0.0, 1.0, 0.0, h2 - h1, 0.0, l1 + l2,
    ]);
    (m, s)
}
