//! The Rust crate's side of the benchmark: the pre-timing checks of the reference-shaped
//! functions and of the reusable [`Model`] against the Python reference's outputs, shared by
//! the criterion bench (`benches/rust.rs`) and the interleaved worker
//! (`src/bin/mr_bench_worker.rs`).

use crate::{Checker, Robot, IK_TOL, TOL};
use modern_robotics as mr;
use modern_robotics::model::Model;
use nalgebra::DMatrix;

/// The reusable model of one robot of the states file.
///
/// # Panics
///
/// If the robot is not a valid `Model` (the states file's robots always are).
pub fn model_of(r: &Robot) -> Model {
    Model::new(&r.m, &r.slist, &r.mlist, &r.glist).expect("a valid robot")
}

/// Checks the reusable model on every state against the reference's outputs; true if all
/// agree (each function's verdict is printed).
pub fn check_model(r: &Robot) -> bool {
    let e = &r.expected;
    let mut model = model_of(r);
    let mut fk = Checker::new("Model FKinSpace", TOL);
    let mut jac = Checker::new("Model Jacobian", TOL);
    let mut id = Checker::new("Model InvDyn", TOL);
    let mut mm = Checker::new("Model MassMatrix", TOL);
    let mut fd = Checker::new("Model FwdDyn", TOL);
    let mut js = DMatrix::zeros(6, r.n);
    let mut mass = DMatrix::zeros(r.n, r.n);
    let mut out = vec![0.0; r.n];
    for s in 0..r.count() {
        let at = format!("{} state {s}", r.name);
        let (th, dth) = (r.thetalist[s].as_slice(), r.dthetalist[s].as_slice());
        fk.slice(
            model.fkin_space(th).unwrap().as_slice(),
            e.fk[s].as_slice(),
            &at,
        );
        model.jacobian_space_into(th, &mut js).unwrap();
        jac.slice(js.as_slice(), e.jac[s].as_slice(), &at);
        model
            .inverse_dynamics_into(
                th,
                dth,
                r.ddthetalist[s].as_slice(),
                &r.g,
                &r.ftip,
                &mut out,
            )
            .unwrap();
        id.slice(&out, e.id[s].as_slice(), &at);
        model.mass_matrix_into(th, &mut mass).unwrap();
        mm.slice(mass.as_slice(), e.mass[s].as_slice(), &at);
        model
            .forward_dynamics_into(th, dth, r.taulist[s].as_slice(), &r.g, &r.ftip, &mut out)
            .unwrap();
        fd.slice(&out, e.fd[s].as_slice(), &at);
    }
    [fk, jac, id, mm, fd]
        .iter()
        .map(|c| c.report("rust", &r.name, r.count()))
        .collect::<Vec<_>>()
        .into_iter()
        .all(|v| v)
}

/// Checks the reference-shaped functions on every state against the reference's outputs;
/// true if all agree (each function's verdict is printed).
pub fn check(r: &Robot) -> bool {
    let e = &r.expected;
    let mut ex = Checker::new("MatrixExp6", TOL);
    let mut lg = Checker::new("MatrixLog6", TOL);
    let mut fk = Checker::new("FKinSpace", TOL);
    let mut jac = Checker::new("JacobianSpace", TOL);
    let mut ik = Checker::new("IKinSpace", IK_TOL);
    let mut id = Checker::new("InverseDynamics", TOL);
    let mut mm = Checker::new("MassMatrix", TOL);
    let mut fd = Checker::new("ForwardDynamics", TOL);
    for s in 0..r.count() {
        let at = format!("{} state {s}", r.name);
        ex.slice(
            mr::matrix_exp6(&r.se3mat[s]).as_slice(),
            e.exp6[s].as_slice(),
            &at,
        );
        lg.slice(
            mr::matrix_log6(&r.t[s]).as_slice(),
            e.log6[s].as_slice(),
            &at,
        );
        match mr::fkin_space(&r.m, &r.slist, &r.thetalist[s]) {
            Ok(t) => fk.slice(t.as_slice(), e.fk[s].as_slice(), &at),
            Err(err) => fk.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
        match mr::jacobian_space(&r.slist, &r.thetalist[s]) {
            Ok(j) => jac.slice(j.as_slice(), e.jac[s].as_slice(), &at),
            Err(err) => jac.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
        match mr::ikin_space(&r.slist, &r.m, &r.tsd[s], &r.thetalist0[s], r.eomg, r.ev) {
            Ok((th, ok)) => {
                ik.slice(th.as_slice(), e.ik[s].as_slice(), &at);
                ik.value(
                    f64::from(u8::from(ok)),
                    f64::from(u8::from(e.ik_success[s])),
                    &at,
                );
            }
            Err(err) => ik.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
        let (th, dth) = (&r.thetalist[s], &r.dthetalist[s]);
        match mr::inverse_dynamics(
            th,
            dth,
            &r.ddthetalist[s],
            &r.g,
            &r.ftip,
            &r.mlist,
            &r.glist,
            &r.slist,
        ) {
            Ok(t) => id.slice(t.as_slice(), e.id[s].as_slice(), &at),
            Err(err) => id.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
        match mr::mass_matrix(th, &r.mlist, &r.glist, &r.slist) {
            Ok(m) => mm.slice(m.as_slice(), e.mass[s].as_slice(), &at),
            Err(err) => mm.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
        match mr::forward_dynamics(
            th,
            dth,
            &r.taulist[s],
            &r.g,
            &r.ftip,
            &r.mlist,
            &r.glist,
            &r.slist,
        ) {
            Ok(a) => fd.slice(a.as_slice(), e.fd[s].as_slice(), &at),
            Err(err) => fd.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
    }
    [ex, lg, fk, jac, ik, id, mm, fd]
        .iter()
        .map(|c| c.report("rust", &r.name, r.count()))
        .collect::<Vec<_>>()
        .into_iter()
        .all(|v| v)
}
