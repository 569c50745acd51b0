//! One arm per function of the reference: read the inputs by the reference's parameter
//! names (SPEC §4), call `modern_robotics`, name the outputs as the fixtures do.

use crate::value::{CallErr, Inputs, Out};
use modern_robotics as mr;

/// The function names (textbook spelling) this runner knows: the reference's 47, then the
/// five derivatives the reference lacks (`docs/SPEC.md` §10).
pub const FUNCTIONS: [&str; 52] = [
    "NearZero",
    "Normalize",
    "RotInv",
    "VecToso3",
    "so3ToVec",
    "AxisAng3",
    "MatrixExp3",
    "MatrixLog3",
    "RpToTrans",
    "TransToRp",
    "TransInv",
    "VecTose3",
    "se3ToVec",
    "Adjoint",
    "ScrewToAxis",
    "AxisAng6",
    "MatrixExp6",
    "MatrixLog6",
    "ProjectToSO3",
    "ProjectToSE3",
    "DistanceToSO3",
    "DistanceToSE3",
    "TestIfSO3",
    "TestIfSE3",
    "FKinBody",
    "FKinSpace",
    "JacobianBody",
    "JacobianSpace",
    "IKinBody",
    "IKinSpace",
    "ad",
    "InverseDynamics",
    "MassMatrix",
    "VelQuadraticForces",
    "GravityForces",
    "EndEffectorForces",
    "ForwardDynamics",
    "EulerStep",
    "InverseDynamicsTrajectory",
    "ForwardDynamicsTrajectory",
    "CubicTimeScaling",
    "QuinticTimeScaling",
    "JointTrajectory",
    "ScrewTrajectory",
    "CartesianTrajectory",
    "ComputedTorque",
    "SimulateControl",
    "InverseDynamicsDerivatives",
    "ForwardDynamicsDerivatives",
    "EulerStepDerivatives",
    "JacobianSpaceDot",
    "JacobianBodyDot",
];

/// Named outputs of one call.
pub type Outputs = Vec<(&'static str, Out)>;

fn one(o: Out) -> Result<Outputs, CallErr> {
    Ok(vec![("result", o)])
}

/// Calls `function` on `input`. `None` when the function is not one of [`FUNCTIONS`].
pub fn call(function: &str, input: &Inputs<'_>) -> Option<Result<Outputs, CallErr>> {
    if crate::urdf::FUNCTIONS.contains(&function) {
        return crate::urdf::call(function, input);
    }
    Some(match function {
        // --- Chapter 3: rigid-body motions (fixed size) ---
        "NearZero" => input.f64("z").and_then(|z| one(Out::Bool(mr::NearZero(z)))),
        "Normalize" => input
            .dvec("V")
            .and_then(|v| one(Out::vector(&mr::Normalize(&v)))),
        "RotInv" => input
            .mat3("R")
            .and_then(|r| one(Out::matrix(&mr::RotInv(&r)))),
        "VecToso3" => input
            .vec3("omg")
            .and_then(|w| one(Out::matrix(&mr::VecToso3(&w)))),
        "so3ToVec" => input
            .mat3("so3mat")
            .and_then(|m| one(Out::vector(&mr::so3ToVec(&m)))),
        "AxisAng3" => input.vec3("expc3").map(|e| {
            let (w, th) = mr::AxisAng3(&e);
            vec![("omghat", Out::vector(&w)), ("theta", Out::Scalar(th))]
        }),
        "MatrixExp3" => input
            .mat3("so3mat")
            .and_then(|m| one(Out::matrix(&mr::MatrixExp3(&m)))),
        "MatrixLog3" => input
            .mat3("R")
            .and_then(|r| one(Out::matrix(&mr::MatrixLog3(&r)))),
        "RpToTrans" => (|| {
            let r = input.mat3("R")?;
            let p = input.vec3("p")?;
            one(Out::matrix(&mr::RpToTrans(&r, &p)))
        })(),
        "TransToRp" => input.mat4("T").map(|t| {
            let (r, p) = mr::TransToRp(&t);
            vec![("R", Out::matrix(&r)), ("p", Out::vector(&p))]
        }),
        "TransInv" => input
            .mat4("T")
            .and_then(|t| one(Out::matrix(&mr::TransInv(&t)))),
        "VecTose3" => input
            .vec6("V")
            .and_then(|v| one(Out::matrix(&mr::VecTose3(&v)))),
        "se3ToVec" => input
            .mat4("se3mat")
            .and_then(|m| one(Out::vector(&mr::se3ToVec(&m)))),
        "Adjoint" => input
            .mat4("T")
            .and_then(|t| one(Out::matrix(&mr::Adjoint(&t)))),
        "ScrewToAxis" => (|| {
            let q = input.vec3("q")?;
            let s = input.vec3("s")?;
            let h = input.f64("h")?;
            one(Out::vector(&mr::ScrewToAxis(&q, &s, h)))
        })(),
        "AxisAng6" => input.vec6("expc6").map(|e| {
            let (s, th) = mr::AxisAng6(&e);
            vec![("S", Out::vector(&s)), ("theta", Out::Scalar(th))]
        }),
        "MatrixExp6" => input
            .mat4("se3mat")
            .and_then(|m| one(Out::matrix(&mr::MatrixExp6(&m)))),
        "MatrixLog6" => input
            .mat4("T")
            .and_then(|t| one(Out::matrix(&mr::MatrixLog6(&t)))),
        "ProjectToSO3" => input
            .mat3("mat")
            .and_then(|m| one(Out::matrix(&mr::ProjectToSO3(&m)))),
        "ProjectToSE3" => input
            .mat4("mat")
            .and_then(|m| one(Out::matrix(&mr::ProjectToSE3(&m)))),
        "DistanceToSO3" => input
            .mat3("mat")
            .and_then(|m| one(Out::Scalar(mr::DistanceToSO3(&m)))),
        "DistanceToSE3" => input
            .mat4("mat")
            .and_then(|m| one(Out::Scalar(mr::DistanceToSE3(&m)))),
        "TestIfSO3" => input
            .mat3("mat")
            .and_then(|m| one(Out::Bool(mr::TestIfSO3(&m)))),
        "TestIfSE3" => input
            .mat4("mat")
            .and_then(|m| one(Out::Bool(mr::TestIfSE3(&m)))),
        "ad" => input.vec6("V").and_then(|v| one(Out::matrix(&mr::ad(&v)))),

        // --- Chapter 4: forward kinematics ---
        "FKinBody" => (|| {
            let m = input.mat4("M")?;
            let b = input.dmat("Blist", 0)?;
            let th = input.dvec("thetalist")?;
            one(Out::matrix(&mr::FKinBody(&m, &b, &th)?))
        })(),
        "FKinSpace" => (|| {
            let m = input.mat4("M")?;
            let s = input.dmat("Slist", 0)?;
            let th = input.dvec("thetalist")?;
            one(Out::matrix(&mr::FKinSpace(&m, &s, &th)?))
        })(),

        // --- Chapter 5: velocity kinematics ---
        "JacobianBody" => (|| {
            let b = input.dmat("Blist", 0)?;
            let th = input.dvec("thetalist")?;
            one(Out::matrix(&mr::JacobianBody(&b, &th)?))
        })(),
        "JacobianSpace" => (|| {
            let s = input.dmat("Slist", 0)?;
            let th = input.dvec("thetalist")?;
            one(Out::matrix(&mr::JacobianSpace(&s, &th)?))
        })(),

        // --- Chapter 6: inverse kinematics ---
        "IKinBody" => (|| {
            let b = input.dmat("Blist", 0)?;
            let m = input.mat4("M")?;
            let t = input.mat4("T")?;
            let th0 = input.dvec("thetalist0")?;
            let eomg = input.f64("eomg")?;
            let ev = input.f64("ev")?;
            let (th, ok) = mr::IKinBody(&b, &m, &t, &th0, eomg, ev)?;
            Ok(vec![
                ("thetalist", Out::vector(&th)),
                ("success", Out::Bool(ok)),
            ])
        })(),
        "IKinSpace" => (|| {
            let s = input.dmat("Slist", 0)?;
            let m = input.mat4("M")?;
            let t = input.mat4("T")?;
            let th0 = input.dvec("thetalist0")?;
            let eomg = input.f64("eomg")?;
            let ev = input.f64("ev")?;
            let (th, ok) = mr::IKinSpace(&s, &m, &t, &th0, eomg, ev)?;
            Ok(vec![
                ("thetalist", Out::vector(&th)),
                ("success", Out::Bool(ok)),
            ])
        })(),

        // --- Chapter 8: dynamics ---
        "InverseDynamics" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let ddth = input.dvec("ddthetalist")?;
            let g = input.vec3("g")?;
            let ftip = input.vec6("Ftip")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            one(Out::vector(&mr::InverseDynamics(
                &th, &dth, &ddth, &g, &ftip, &ml, &gl, &s,
            )?))
        })(),
        "MassMatrix" => (|| {
            let th = input.dvec("thetalist")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            one(Out::matrix(&mr::MassMatrix(&th, &ml, &gl, &s)?))
        })(),
        "VelQuadraticForces" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            one(Out::vector(&mr::VelQuadraticForces(
                &th, &dth, &ml, &gl, &s,
            )?))
        })(),
        "GravityForces" => (|| {
            let th = input.dvec("thetalist")?;
            let g = input.vec3("g")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            one(Out::vector(&mr::GravityForces(&th, &g, &ml, &gl, &s)?))
        })(),
        "EndEffectorForces" => (|| {
            let th = input.dvec("thetalist")?;
            let ftip = input.vec6("Ftip")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            one(Out::vector(&mr::EndEffectorForces(
                &th, &ftip, &ml, &gl, &s,
            )?))
        })(),
        "ForwardDynamics" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let tau = input.dvec("taulist")?;
            let g = input.vec3("g")?;
            let ftip = input.vec6("Ftip")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            one(Out::vector(&mr::ForwardDynamics(
                &th, &dth, &tau, &g, &ftip, &ml, &gl, &s,
            )?))
        })(),
        "EulerStep" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let ddth = input.dvec("ddthetalist")?;
            let dt = input.f64("dt")?;
            let (a, b) = mr::EulerStep(&th, &dth, &ddth, dt)?;
            Ok(vec![
                ("thetalist", Out::vector(&a)),
                ("dthetalist", Out::vector(&b)),
            ])
        })(),
        "InverseDynamicsTrajectory" => (|| {
            let s = input.dmat("Slist", 0)?;
            let n = s.ncols();
            let th = input.dmat("thetamat", n)?;
            let dth = input.dmat("dthetamat", n)?;
            let ddth = input.dmat("ddthetamat", n)?;
            let g = input.vec3("g")?;
            let ftip = input.dmat("Ftipmat", 6)?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            one(Out::matrix(&mr::InverseDynamicsTrajectory(
                &th, &dth, &ddth, &g, &ftip, &ml, &gl, &s,
            )?))
        })(),
        "ForwardDynamicsTrajectory" => (|| {
            let s = input.dmat("Slist", 0)?;
            let n = s.ncols();
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let tau = input.dmat("taumat", n)?;
            let g = input.vec3("g")?;
            let ftip = input.dmat("Ftipmat", 6)?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let dt = input.f64("dt")?;
            let int_res = input.uint("intRes")? as usize;
            let (a, b) = mr::ForwardDynamicsTrajectory(
                &th, &dth, &tau, &g, &ftip, &ml, &gl, &s, dt, int_res,
            )?;
            Ok(vec![
                ("thetamat", Out::matrix(&a)),
                ("dthetamat", Out::matrix(&b)),
            ])
        })(),

        // --- Chapter 9: trajectory generation ---
        "CubicTimeScaling" => (|| {
            let tf = input.f64("Tf")?;
            let t = input.f64("t")?;
            one(Out::Scalar(mr::CubicTimeScaling(tf, t)?))
        })(),
        "QuinticTimeScaling" => (|| {
            let tf = input.f64("Tf")?;
            let t = input.f64("t")?;
            one(Out::Scalar(mr::QuinticTimeScaling(tf, t)?))
        })(),
        "JointTrajectory" => (|| {
            let a = input.dvec("thetastart")?;
            let b = input.dvec("thetaend")?;
            let tf = input.f64("Tf")?;
            let n = input.uint("N")? as usize;
            let method = input.uint("method")? as u32;
            one(Out::matrix(&mr::JointTrajectory(&a, &b, tf, n, method)?))
        })(),
        "ScrewTrajectory" => (|| {
            let a = input.mat4("Xstart")?;
            let b = input.mat4("Xend")?;
            let tf = input.f64("Tf")?;
            let n = input.uint("N")? as usize;
            let method = input.uint("method")? as u32;
            one(Out::frames(&mr::ScrewTrajectory(&a, &b, tf, n, method)?))
        })(),
        "CartesianTrajectory" => (|| {
            let a = input.mat4("Xstart")?;
            let b = input.mat4("Xend")?;
            let tf = input.f64("Tf")?;
            let n = input.uint("N")? as usize;
            let method = input.uint("method")? as u32;
            one(Out::frames(&mr::CartesianTrajectory(
                &a, &b, tf, n, method,
            )?))
        })(),

        // --- Chapter 11: control ---
        "ComputedTorque" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let eint = input.dvec("eint")?;
            let g = input.vec3("g")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            let thd = input.dvec("thetalistd")?;
            let dthd = input.dvec("dthetalistd")?;
            let ddthd = input.dvec("ddthetalistd")?;
            let kp = input.f64("Kp")?;
            let ki = input.f64("Ki")?;
            let kd = input.f64("Kd")?;
            one(Out::vector(&mr::ComputedTorque(
                &th, &dth, &eint, &g, &ml, &gl, &s, &thd, &dthd, &ddthd, kp, ki, kd,
            )?))
        })(),
        "SimulateControl" => (|| {
            let s = input.dmat("Slist", 0)?;
            let n = s.ncols();
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let g = input.vec3("g")?;
            let ftip = input.dmat("Ftipmat", 6)?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let thd = input.dmat("thetamatd", n)?;
            let dthd = input.dmat("dthetamatd", n)?;
            let ddthd = input.dmat("ddthetamatd", n)?;
            let gt = input.vec3("gtilde")?;
            let mtl = input.mlist("Mtildelist")?;
            let gtl = input.glist("Gtildelist")?;
            let kp = input.f64("Kp")?;
            let ki = input.f64("Ki")?;
            let kd = input.f64("Kd")?;
            let dt = input.f64("dt")?;
            let int_res = input.uint("intRes")? as usize;
            let (tau, theta) = mr::SimulateControl(
                &th, &dth, &g, &ftip, &ml, &gl, &s, &thd, &dthd, &ddthd, &gt, &mtl, &gtl, kp, ki,
                kd, dt, int_res,
            )?;
            Ok(vec![
                ("taumat", Out::matrix(&tau)),
                ("thetamat", Out::matrix(&theta)),
            ])
        })(),
        // --- Beyond the reference: the derivatives (docs/SPEC.md §10) ---
        "InverseDynamicsDerivatives" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let ddth = input.dvec("ddthetalist")?;
            let g = input.vec3("g")?;
            let ftip = input.vec6("Ftip")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            let (a, b) = mr::InverseDynamicsDerivatives(&th, &dth, &ddth, &g, &ftip, &ml, &gl, &s)?;
            Ok(vec![
                ("dtau_dtheta", Out::matrix(&a)),
                ("dtau_ddtheta", Out::matrix(&b)),
            ])
        })(),
        "ForwardDynamicsDerivatives" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let tau = input.dvec("taulist")?;
            let g = input.vec3("g")?;
            let ftip = input.vec6("Ftip")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            let (a, b, c) =
                mr::ForwardDynamicsDerivatives(&th, &dth, &tau, &g, &ftip, &ml, &gl, &s)?;
            Ok(vec![
                ("dddtheta_dtheta", Out::matrix(&a)),
                ("dddtheta_ddtheta", Out::matrix(&b)),
                ("dddtheta_dtau", Out::matrix(&c)),
            ])
        })(),
        "EulerStepDerivatives" => (|| {
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            let tau = input.dvec("taulist")?;
            let g = input.vec3("g")?;
            let ftip = input.vec6("Ftip")?;
            let ml = input.mlist("Mlist")?;
            let gl = input.glist("Glist")?;
            let s = input.dmat("Slist", 0)?;
            let dt = input.f64("dt")?;
            let (a, b) = mr::EulerStepDerivatives(&th, &dth, &tau, &g, &ftip, &ml, &gl, &s, dt)?;
            Ok(vec![("A", Out::matrix(&a)), ("B", Out::matrix(&b))])
        })(),
        "JacobianSpaceDot" => (|| {
            let s = input.dmat("Slist", 0)?;
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            one(Out::matrix(&mr::JacobianSpaceDot(&s, &th, &dth)?))
        })(),
        "JacobianBodyDot" => (|| {
            let b = input.dmat("Blist", 0)?;
            let th = input.dvec("thetalist")?;
            let dth = input.dvec("dthetalist")?;
            one(Out::matrix(&mr::JacobianBodyDot(&b, &th, &dth)?))
        })(),
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::{json, Map, Value};

    #[test]
    fn every_function_is_dispatched() {
        let empty = Map::new();
        for f in FUNCTIONS {
            // With no inputs every arm asks for its first input: a fixture error, never `None`.
            assert!(
                matches!(
                    call(f, &Inputs::new(&empty)),
                    Some(Err(CallErr::Fixture(_)))
                ),
                "{f}"
            );
        }
        assert!(call("NoSuchFunction", &Inputs::new(&empty)).is_none());
    }

    #[test]
    fn named_outputs() {
        let m: Map<String, Value> =
            json!({"T": [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]})
                .as_object()
                .unwrap()
                .clone();
        let out = call("TransToRp", &Inputs::new(&m)).unwrap().unwrap();
        let names: Vec<_> = out.iter().map(|(k, _)| *k).collect();
        assert_eq!(names, ["R", "p"]);
        assert_eq!(out[1].1, Out::Vector(vec![1.0, 2.0, 3.0]));
    }
}
