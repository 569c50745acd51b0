//! The seed program of the project brief: forward kinematics and the space Jacobian of a 3-joint arm.
//!
//! Run with `cargo run -p modern_robotics --example seed`. The printed values equal the
//! Python reference's `FKinSpace(M, Slist, thetalist)` and `JacobianSpace(Slist, thetalist)`
//! on the same inputs (checked by `tests/seed_example.rs`).

use modern_robotics::{FKinSpace, JacobianSpace};
use nalgebra::{DMatrix, DVector, Matrix4};

fn main() -> Result<(), modern_robotics::Error> {
    // Home configuration of the end-effector.
    #[rustfmt::skip]
    let m = Matrix4::new(
        1.0, 0.0, 0.0, 2.0,
        0.0, 0.0, -1.0, 1.0,
        0.0, 1.0, 0.0, 0.5,
        0.0, 0.0, 0.0, 1.0,
    );
    #[rustfmt::skip]
    let s_list = DMatrix::from_row_slice(6, 3, &[
        0.0, 0.0, 0.0, // S1
        0.0, 1.0, 1.0, // S2
        1.0, 0.0, 0.0, // S3
        0.0, 0.0, 0.0, // S4
        0.0, 0.0, 1.0, // S5
        0.0, 0.0, 0.0, // S6
    ]);
    let theta = DVector::from_vec(vec![0.1, 0.2, 0.3]);
    let t_end = FKinSpace(&m, &s_list, &theta)?;
    let jacobian = JacobianSpace(&s_list, &theta)?;
    println!("T_end ={t_end}");
    println!("Jacobian ={jacobian}");
    Ok(())
}
