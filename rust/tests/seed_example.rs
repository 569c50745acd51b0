//! The seed program of the project brief, compiled unchanged (with `m` defined), checked against the
//! Python reference's FKinSpace / JacobianSpace on the same inputs
//! (`rust/tests/reference/gen_reference_values.py`).

mod common;

use common::reference_values as rv;
use common::{assert_close, dm, m4};

#[test]
#[rustfmt::skip] // keep the seed program exactly as written
fn seed_program_matches_reference() {
    let m = nalgebra::Matrix4::from_row_slice(&rv::SEED_M);
    // --- the seed program, unchanged ---
    use modern_robotics::{FKinSpace, JacobianSpace};
    use nalgebra::{DMatrix, DVector};
    let s_list = DMatrix::from_row_slice(6, 3, &[
        0.0, 0.0, 0.0, // S1
        0.0, 1.0, 1.0, // S2
        1.0, 0.0, 0.0, // S3
        0.0, 0.0, 0.0, // S4
        0.0, 0.0, 1.0, // S5
        0.0, 0.0, 0.0, // S6
    ]);
    let theta = DVector::from_vec(vec![0.1, 0.2, 0.3]);
    let t_end = FKinSpace(&m, &s_list, &theta);
    let jacobian = JacobianSpace(&s_list, &theta);
    // --- end of the program ---
    assert_close(&t_end.unwrap(), &m4(&rv::SEED_T_END), 1e-14);
    assert_close(&jacobian.unwrap(), &dm(6, 3, &rv::SEED_JACOBIAN), 1e-14);
}
