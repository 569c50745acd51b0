//! Every inverse-kinematics solution of the UR5, loaded from its URDF (docs/SPEC.md §11).
//!
//! The target is the pose at θ* = (0.3, −1, 1.2, −0.5, 0.6, 0.3); the solutions are sorted
//! by their distance to θ*, so θ* itself comes first. The C, C++ and Python versions in
//! examples/all-ik/ print the same text (examples/all-ik/expected.txt).
//!
//! ```text
//! cargo run --release -p modern_robotics --example all_ik_ur5 [path/to/ur5_robot.urdf]
//! ```
use modern_robotics::{AnalyticIkOptions, AnalyticIkQuery, AnalyticIkSolver, FKinSpace, Robot};
use nalgebra::DVector;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fixtures/robots/urdf/ur5_robot.urdf"
        )
        .into()
    });
    let robot = Robot::from_urdf_file(&path, None, Some("tool0"))?;
    let solver = AnalyticIkSolver::from_robot(&robot, AnalyticIkOptions::default())?;
    let goal = [0.3, -1.0, 1.2, -0.5, 0.6, 0.3];
    let t = FKinSpace(robot.m(), robot.slist(), &DVector::from_row_slice(&goal))?;
    let query = AnalyticIkQuery {
        reference: Some(&goal),
        within_limits_only: false,
    };
    let solutions = solver.solve(&t, &query)?;
    println!("{}: {} solutions", solver.family().name(), solutions.len());
    for s in &solutions {
        let theta: Vec<String> = s.theta.iter().map(|x| format!("{x:.6}")).collect();
        let kind = if s.exact { "exact" } else { "least-squares" };
        println!("{} {kind}", theta.join(" "));
    }
    Ok(())
}
