//! `modern_robotics_rs._core`: the Python extension module over the Rust crate
//! `modern_robotics` (pyo3 + numpy).
//!
//! * the 47 functions of the reference `modern_robotics` 1.1.1 under its names, argument
//!   names and order, returning what it returns (`functions`), and beyond it
//!   JacobianSpaceDot, JacobianBodyDot and the dynamics derivatives
//!   InverseDynamicsDerivatives, ForwardDynamicsDerivatives, EulerStepDerivatives;
//! * `Model` with per-state and batched, multi-core methods (`model`);
//! * `Robot`, an open chain imported from URDF or read from the robot JSON (`robot`);
//! * `IkSolver`, `IkReport`, `IKinSpaceLimited`, `IKinBodyLimited`: the robust inverse
//!   kinematics with joint limits (`ik`);
//! * `Subproblem1` … `Subproblem4`, `AnalyticIkSolver`, `IKinAnalytic`: every IK solution
//!   of a covered 6R arm, analytically (`analytic_ik`);
//! * the exceptions `ModernRoboticsError` (a `ValueError`) and its subclasses
//!   `DimensionMismatch`, `InvalidArgument`, `Singular` (`errors`).
//!
//! The Python package `modern_robotics_rs` re-exports everything from here.

mod analytic_ik;
mod convert;
mod errors;
mod functions;
mod ik;
mod model;
mod robot;

use pyo3::prelude::*;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add(
        "ModernRoboticsError",
        py.get_type::<errors::ModernRoboticsError>(),
    )?;
    m.add(
        "DimensionMismatch",
        py.get_type::<errors::DimensionMismatch>(),
    )?;
    m.add("InvalidArgument", py.get_type::<errors::InvalidArgument>())?;
    m.add("Singular", py.get_type::<errors::Singular>())?;
    m.add_class::<model::PyModel>()?;
    m.add_class::<robot::PyRobot>()?;
    ik::register(m)?;
    analytic_ik::register(m)?;
    functions::register(m)?;
    Ok(())
}
