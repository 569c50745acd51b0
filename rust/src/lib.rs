//! # modern_robotics
//!
//! The code library of *Modern Robotics: Mechanics, Planning, and Control* (Kevin M. Lynch
//! and Frank C. Park, Cambridge University Press, 2017) on [nalgebra]: all 47 public
//! functions of the official Python reference `modern_robotics` 1.1.1 (`core.py`), with the
//! reference's argument order and meaning, its results to 1e-6 (checked by the project's
//! JSON fixture suite), and exact answers where the reference's formulas are wrong.
//!
//! ## Quick start
//!
//! ```
//! use modern_robotics::{FKinSpace, JacobianSpace};
//! use nalgebra::{DMatrix, DVector, Matrix4};
//!
//! // Home configuration of the end-effector.
//! let m = Matrix4::new(
//!     1.0, 0.0, 0.0, 2.0,
//!     0.0, 0.0, -1.0, 1.0,
//!     0.0, 1.0, 0.0, 0.5,
//!     0.0, 0.0, 0.0, 1.0,
//! );
//! // Screw axes: a 6×n matrix, one axis [ω; v] per column (here read row by row).
//! let s_list = DMatrix::from_row_slice(6, 3, &[
//!     0.0, 0.0, 0.0, // ωx of joints 1..3
//!     0.0, 1.0, 1.0, // ωy
//!     1.0, 0.0, 0.0, // ωz
//!     0.0, 0.0, 0.0, // vx
//!     0.0, 0.0, 1.0, // vy
//!     0.0, 0.0, 0.0, // vz
//! ]);
//! let theta = DVector::from_vec(vec![0.1, 0.2, 0.3]);
//! let t_end = FKinSpace(&m, &s_list, &theta)?;
//! let jacobian = JacobianSpace(&s_list, &theta)?;
//!
//! // The Python reference prints the same values.
//! assert!((t_end[(0, 3)] - 1.855128371197608).abs() < 1e-12);
//! assert!((jacobian[(1, 2)] - 0.9950041652780258).abs() < 1e-12);
//!
//! // Shapes are checked: a wrong input is an error, never a panic.
//! let err = FKinSpace(&m, &s_list, &DVector::from_vec(vec![0.1, 0.2])).unwrap_err();
//! assert_eq!(err.to_string(), "FKinSpace: thetalist has 2 entries but Slist has 3 columns");
//! assert_eq!(err.category(), "dimension_mismatch");
//! # Ok::<(), modern_robotics::Error>(())
//! ```
//!
//! ## Names
//!
//! Every function has a snake_case Rust name carrying `#[doc(alias = "<TextbookName>")]`
//! (search the docs for either spelling), and is re-exported at the crate root under both
//! names, so `use modern_robotics::{FKinSpace, fkin_space};` both work. The modules follow
//! the textbook's chapters:
//!
//! | chapter | module | functions |
//! |---|---|---|
//! | 3 rigid-body motions (+ `ad`) | [`rigid_body`] | the 24 functions `NearZero` … `TestIfSE3`, and `ad` |
//! | 4 forward kinematics | [`forward_kinematics`] | `FKinBody`, `FKinSpace` |
//! | 5 velocity kinematics | [`velocity_kinematics`] | `JacobianBody`, `JacobianSpace` |
//! | 6 inverse kinematics | [`inverse_kinematics`] | `IKinBody`, `IKinSpace` |
//! | 6.1 analytic IK (beyond the reference) | [`analytic_ik`] | `IKinAnalytic`, `Subproblem1` … `Subproblem4`, [`AnalyticIkSolver`] |
//! | 8 dynamics | [`dynamics`] | `InverseDynamics` … `ForwardDynamicsTrajectory` |
//! | 9 trajectory generation | [`trajectory`] | `CubicTimeScaling` … `CartesianTrajectory` |
//! | 11 control | [`control`] | `ComputedTorque`, `SimulateControl` |
//!
//! ### API map (textbook / Python / C++ ↔ Rust)
//!
//! | textbook | Rust | | textbook | Rust |
//! |---|---|---|---|---|
//! | `NearZero` | [`near_zero`] (+ [`near_zero_with`]) | | `FKinBody` | [`fkin_body`] |
//! | `Normalize` | [`normalize`] | | `FKinSpace` | [`fkin_space`] |
//! | `RotInv` | [`rot_inv`] | | `JacobianBody` | [`jacobian_body`] |
//! | `VecToso3` | [`vec_to_so3`] | | `JacobianSpace` | [`jacobian_space`] |
//! | `so3ToVec` | [`so3_to_vec`] | | `IKinBody` | [`ikin_body`] |
//! | `AxisAng3` | [`axis_ang3`] | | `IKinSpace` | [`ikin_space`] |
//! | `MatrixExp3` | [`matrix_exp3`] | | `ad` | [`ad`] |
//! | `MatrixLog3` | [`matrix_log3`] | | `InverseDynamics` | [`inverse_dynamics`] |
//! | `RpToTrans` | [`rp_to_trans`] | | `MassMatrix` | [`mass_matrix`] |
//! | `TransToRp` | [`trans_to_rp`] | | `VelQuadraticForces` | [`vel_quadratic_forces`] |
//! | `TransInv` | [`trans_inv`] | | `GravityForces` | [`gravity_forces`] |
//! | `VecTose3` | [`vec_to_se3`] | | `EndEffectorForces` | [`end_effector_forces`] |
//! | `se3ToVec` | [`se3_to_vec`] | | `ForwardDynamics` | [`forward_dynamics`] |
//! | `Adjoint` | [`adjoint`] | | `EulerStep` | [`euler_step`] |
//! | `ScrewToAxis` | [`screw_to_axis`] | | `InverseDynamicsTrajectory` | [`inverse_dynamics_trajectory`] |
//! | `AxisAng6` | [`axis_ang6`] | | `ForwardDynamicsTrajectory` | [`forward_dynamics_trajectory`] |
//! | `MatrixExp6` | [`matrix_exp6`] | | `CubicTimeScaling` | [`cubic_time_scaling`] |
//! | `MatrixLog6` | [`matrix_log6`] | | `QuinticTimeScaling` | [`quintic_time_scaling`] |
//! | `ProjectToSO3` | [`project_to_so3`] | | `JointTrajectory` | [`joint_trajectory`] |
//! | `ProjectToSE3` | [`project_to_se3`] | | `ScrewTrajectory` | [`screw_trajectory`] |
//! | `DistanceToSO3` | [`distance_to_so3`] | | `CartesianTrajectory` | [`cartesian_trajectory`] |
//! | `DistanceToSE3` | [`distance_to_se3`] | | `ComputedTorque` | [`computed_torque`] |
//! | `TestIfSO3` | [`test_if_so3`] (+ [`test_if_so3_with`]) | | `SimulateControl` | [`simulate_control`] |
//! | `TestIfSE3` | [`test_if_se3`] (+ [`test_if_se3_with`]) | | | |
//!
//! The C ABI (crate `modern_robotics_capi`) prefixes the snake_case name with `mr_`.
//!
//! ## Types and conventions
//!
//! * Twists and screw axes are `[ω; v]` (angular first). Screw lists (`Slist`, `Blist`) are
//!   6×n `DMatrix`, one axis per column; joint vectors are `DVector`; `Mlist` is a slice of
//!   n+1 `Matrix4`, `Glist` a slice of n `Matrix6`; trajectories are N×n `DMatrix` (one row
//!   per time step) or `Vec<Matrix4>`.
//! * The Lie-group objects are fixed-size (`Matrix3`, `Matrix4`, `Matrix6`, `Vector3`,
//!   `Vector6`), and the per-joint loops do no heap allocation. Underneath the chapters is
//!   one spatial layer (a rigid transform kept as `(R, p)`, one screw exponential, the `ad`
//!   products, spatial inertias) and one chain kernel (FK, Jacobians, RNEA, CRBA, ABA over a
//!   chain description and a workspace): the reference-shaped functions check shapes, view
//!   their inputs as a chain (on the stack up to eight joints) and call the kernel;
//!   [`model::Model`] / [`model::SharedModel`] store the same chain description, built once.
//!   A Jacobian allocates only its output.
//!
//! ## Errors
//!
//! Fixed-size functions cannot fail. Functions whose inputs are sized at run time return
//! [`Result`]; the [`Error`] says which function, which argument and which shapes or values
//! (`"FKinSpace: thetalist has 2 entries but Slist has 3 columns"`), in one of three
//! categories ([`Error::category`]): `dimension_mismatch` (shapes disagree — checked first),
//! `invalid_argument` (a value outside its domain: `Tf ≤ 0`, `N < 2`, `method ∉ {3, 5}`,
//! `dt ≤ 0`, `intRes ∉ [1, 1 000 000]`, `eomg < 0`, `ev < 0`, NaN in any of these, an output
//! too large to allocate) and `singular` (a mass matrix that is not positive definite in
//! forward dynamics). Numbers in messages print as C's `%g` does (`eomg = -1e-300`). Inverse kinematics that does
//! not converge is not an error: it returns `(θ, false)`, as the reference. No input of the
//! right Rust types makes the crate panic, including empty chains (n = 0) and NaN; NaN and
//! infinity propagate through the arithmetic.
//!
//! ## Numeric policy: the reference where it is right, exact where it is wrong
//!
//! * [`NEAR_ZERO_TOL`] = 1e-6 is the reference's `NearZero` threshold; [`near_zero_with`],
//!   [`test_if_so3_with`] and [`test_if_se3_with`] take another tolerance.
//! * Norms are scale-safe (no overflow or underflow: `normalize([1e308, 1e308])` is
//!   `[1/√2, 1/√2]`). [`normalize`] returns a zero vector unchanged; [`axis_ang3`] and
//!   [`axis_ang6`] of zero are `(0, 0)` (the reference returns NaN).
//! * [`matrix_exp3`] / [`matrix_exp6`] evaluate Rodrigues' formula on the unit axis with
//!   half-angle forms: exact for small angles (the reference returns the identity below
//!   1e-6) and finite for every finite input.
//! * Non-finite input propagates: [`matrix_log3`] of a matrix with a NaN or ∞ entry is all
//!   NaN, [`distance_to_so3`] NaN, [`test_if_so3`] false (no clamp swallows it).
//! * The dynamics use the symmetric part `½(𝒢 + 𝒢ᵀ)` of each spatial inertia, so the mass
//!   matrix is symmetric and forward dynamics inverts inverse dynamics for any `Glist`.
//! * [`matrix_log3`] is exact at θ = π for every axis, keeping the reference's choice of
//!   the two logarithms `±π[ω̂]` (column 3 of `R + I` unless `1 + r₃₃` is near zero, then
//!   column 2, then column 1); exact just below π (axis from the symmetric part of R; the
//!   reference is off by up to 1.9 at π − 1e-8); and exact for tiny rotations (the
//!   reference returns 0 below ~1.5e-8). [`matrix_log6`] is therefore never NaN for a
//!   rigid transform (the reference is, at θ = π) and keeps tiny rotations.
//! * [`project_to_so3`] returns the nearest rotation also when `det(UVᵀ) < 0`, where the
//!   reference's column flip is not the nearest.
//! * [`ikin_body`] / [`ikin_space`] are the reference's Newton–Raphson exactly (error checked
//!   before the first step, at most [`IK_MAX_ITERATIONS`] = 20 steps, numpy's pseudo-inverse
//!   with cut-off `1e-15·σ_max`); a NaN error twist counts as "not converged".
//! * The details, per function, are in `docs/SPEC.md` §3 of the repository and in each
//!   function's documentation.
//!
//! [nalgebra]: https://nalgebra.rs
#![deny(missing_docs)]

pub mod error;
pub use error::{Error, Result};

pub(crate) mod chain;
pub mod checks;
pub(crate) mod linalg;
pub(crate) mod spatial;

pub mod analytic_ik;
pub mod forward_kinematics;
pub mod ik_robust;
pub mod inverse_kinematics;
pub mod rigid_body;
pub mod velocity_kinematics;

pub mod model;
pub mod robot;

pub mod control;
#[doc(hidden)]
pub mod doc_robot;
pub mod dynamics;
pub mod trajectory;

pub use rigid_body::textbook::*;
pub use rigid_body::{
    ad, adjoint, axis_ang3, axis_ang6, distance_to_se3, distance_to_so3, matrix_exp3, matrix_exp6,
    matrix_log3, matrix_log6, near_zero, near_zero_with, normalize, project_to_se3, project_to_so3,
    rot_inv, rp_to_trans, screw_to_axis, se3_to_vec, so3_to_vec, test_if_se3, test_if_se3_with,
    test_if_so3, test_if_so3_with, trans_inv, trans_to_rp, vec_to_se3, vec_to_so3, MANIFOLD_TOL,
    NEAR_ZERO_TOL,
};

pub use analytic_ik::textbook::*;
pub use analytic_ik::{
    ikin_analytic, subproblem1, subproblem2, subproblem3, subproblem4, AnalyticIkOptions,
    AnalyticIkQuery, AnalyticIkSolution, AnalyticIkSolver, IkFamily, Subproblem2Solutions,
    SubproblemSolutions, ANALYTIC_IK_MAX_SOLUTIONS,
};
pub use forward_kinematics::textbook::*;
pub use forward_kinematics::{fkin_body, fkin_space};
pub use ik_robust::textbook::*;
pub use ik_robust::{
    ik_error_twist, ikin_body_limited, ikin_space_limited, IkForm, IkOptions, IkReport, IkSolver,
    IkTolerance,
};
pub use inverse_kinematics::textbook::*;
pub use inverse_kinematics::{ikin_body, ikin_space, IK_MAX_ITERATIONS};
pub use velocity_kinematics::textbook::*;
pub use velocity_kinematics::{
    jacobian_body, jacobian_body_dot, jacobian_space, jacobian_space_dot,
};

pub use control::textbook::*;
pub use dynamics::textbook::*;
pub use trajectory::textbook::*;

/// Numbers in messages, as C's `%g` prints them (docs/SPEC.md §6 rule 8): one formatter
/// for the crate, the C ABI and the Python package.
pub use checks::fmt_g;
pub use robot::{
    read_urdf_file, InertiaCheck, JointType, Robot, UrdfOptions, URDF_MAX_DEPTH,
    URDF_MAX_FILE_BYTES,
};

pub use control::{computed_torque, simulate_control};
pub use dynamics::{
    end_effector_forces, euler_step, euler_step_derivatives, forward_dynamics,
    forward_dynamics_derivatives, forward_dynamics_trajectory, gravity_forces, inverse_dynamics,
    inverse_dynamics_derivatives, inverse_dynamics_trajectory, mass_matrix, vel_quadratic_forces,
};
pub use trajectory::{
    cartesian_trajectory, cubic_time_scaling, joint_trajectory, quintic_time_scaling,
    screw_trajectory,
};
