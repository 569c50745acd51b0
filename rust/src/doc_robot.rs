//! The robot of the reference's dynamics docstrings, for the crate's documentation examples
//! (hidden from the rendered docs: each example says what it is in one comment line).

use nalgebra::{DMatrix, Matrix4, Matrix6, Vector6};

/// The reference's three-link arm (the first three links of a UR5, as in the docstrings of
/// `InverseDynamics`, `MassMatrix`, `ForwardDynamics` and the rest of Chapter 8): the link
/// frames `M01, M12, M23, M34`, the spatial inertias `G1, G2, G3` and the space-frame screw
/// axes (6×3).
pub fn three_link() -> (Vec<Matrix4<f64>>, Vec<Matrix6<f64>>, DMatrix<f64>) {
    #[rustfmt::skip]
    let mlist = vec![
        Matrix4::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.089159, 0.0, 0.0, 0.0, 1.0),
        Matrix4::new(0.0, 0.0, 1.0, 0.28, 0.0, 1.0, 0.0, 0.13585, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0),
        Matrix4::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -0.1197, 0.0, 0.0, 1.0, 0.395, 0.0, 0.0, 0.0, 1.0),
        Matrix4::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.14225, 0.0, 0.0, 0.0, 1.0),
    ];
    let glist = vec![
        Matrix6::from_diagonal(&Vector6::new(0.010267, 0.010267, 0.00666, 3.7, 3.7, 3.7)),
        Matrix6::from_diagonal(&Vector6::new(
            0.22689, 0.22689, 0.0151074, 8.393, 8.393, 8.393,
        )),
        Matrix6::from_diagonal(&Vector6::new(
            0.0494433, 0.0494433, 0.004095, 2.275, 2.275, 2.275,
        )),
    ];
    #[rustfmt::skip]
    let slist = DMatrix::from_row_slice(6, 3, &[
        1.0, 0.0, 0.0,
        0.0, 1.0, 1.0,
        1.0, 0.0, 0.0,
        0.0, -0.089, -0.089,
        1.0, 0.0, 0.0,
        0.0, 0.0, 0.425,
    ]);
    (mlist, glist, slist)
}
