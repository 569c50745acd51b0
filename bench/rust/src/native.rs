//! The Rust crate's side of the benchmark: the pre-timing checks of the reference-shaped
//! functions and of the reusable [`Model`] against the Python reference's outputs, shared by
//! the criterion bench (`benches/rust.rs`) and the interleaved worker
//! (`src/bin/mr_bench_worker.rs`).

use crate::{Checker, Robot, FD_STEP, FD_TOL, IK_TOL, TOL};
use modern_robotics as mr;
use modern_robotics::model::Model;
use nalgebra::{DMatrix, Vector3, Vector6};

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

/// The derivative rows' outputs, preallocated: ∂τ/∂θ and ∂τ/∂θ̇ (`a`, `b`), or ∂θ̈/∂θ,
/// ∂θ̈/∂θ̇ and M⁻¹ (`a`, `b`, `c`), n×n each.
#[derive(Debug, Clone)]
pub struct DerivBufs {
    /// ∂τ/∂θ or ∂θ̈/∂θ.
    pub a: DMatrix<f64>,
    /// ∂τ/∂θ̇ or ∂θ̈/∂θ̇.
    pub b: DMatrix<f64>,
    /// M⁻¹ (forward dynamics only).
    pub c: DMatrix<f64>,
}

impl DerivBufs {
    /// Zeroed n×n buffers.
    pub fn new(n: usize) -> Self {
        Self {
            a: DMatrix::zeros(n, n),
            b: DMatrix::zeros(n, n),
            c: DMatrix::zeros(n, n),
        }
    }
}

/// Our own central finite differences over the reusable [`Model`] (the `rust_model_fd`
/// contestant: what a user of the Model without the analytic derivatives would write, step
/// [`FD_STEP`]): ∂τ/∂θ and ∂τ/∂θ̇ from 2n `inverse_dynamics_into` calls each; ∂θ̈/∂θ and
/// ∂θ̈/∂θ̇ from 2n `forward_dynamics_into` calls each, and M⁻¹ from one `mass_matrix_into`
/// and its Cholesky inverse (cheaper than 2n more calls). Nothing allocated per call but
/// the Cholesky factor.
#[derive(Debug)]
pub struct OwnFd {
    model: Model,
    x: Vec<f64>,
    plus: Vec<f64>,
    minus: Vec<f64>,
    mass: DMatrix<f64>,
}

impl OwnFd {
    /// For one robot.
    pub fn new(r: &Robot) -> Self {
        Self {
            model: model_of(r),
            x: vec![0.0; r.n],
            plus: vec![0.0; r.n],
            minus: vec![0.0; r.n],
            mass: DMatrix::zeros(r.n, r.n),
        }
    }

    /// Column k of `out` = (f(x + h e_k) − f(x − h e_k)) / 2h, x the input `which` of the
    /// call `f(model, inputs, out)`, the other two inputs fixed.
    #[allow(clippy::too_many_arguments)]
    fn central(
        &mut self,
        inputs: [&[f64]; 3],
        which: usize,
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        forward: bool,
        out: &mut DMatrix<f64>,
    ) {
        let n = self.x.len();
        self.x.copy_from_slice(inputs[which]);
        for k in 0..n {
            let x0 = self.x[k];
            for (sign, dst) in [(1.0, 0usize), (-1.0, 1usize)] {
                self.x[k] = x0 + sign * FD_STEP;
                let mut ins = inputs;
                ins[which] = &self.x;
                let buf = if dst == 0 {
                    &mut self.plus
                } else {
                    &mut self.minus
                };
                if forward {
                    self.model
                        .forward_dynamics_into(ins[0], ins[1], ins[2], g, ftip, buf)
                        .unwrap();
                } else {
                    self.model
                        .inverse_dynamics_into(ins[0], ins[1], ins[2], g, ftip, buf)
                        .unwrap();
                }
            }
            self.x[k] = x0;
            for i in 0..n {
                out[(i, k)] = (self.plus[i] - self.minus[i]) / (2.0 * FD_STEP);
            }
        }
    }

    /// ∂τ/∂θ into `b.a`, ∂τ/∂θ̇ into `b.b` at state `s`.
    pub fn id_derivatives(&mut self, r: &Robot, s: usize, b: &mut DerivBufs) {
        let ins = [
            r.thetalist[s].as_slice(),
            r.dthetalist[s].as_slice(),
            r.ddthetalist[s].as_slice(),
        ];
        self.central(ins, 0, &r.g, &r.ftip, false, &mut b.a);
        self.central(ins, 1, &r.g, &r.ftip, false, &mut b.b);
    }

    /// ∂θ̈/∂θ into `b.a`, ∂θ̈/∂θ̇ into `b.b`, M⁻¹ into `b.c` at state `s`.
    pub fn fd_derivatives(&mut self, r: &Robot, s: usize, b: &mut DerivBufs) {
        let ins = [
            r.thetalist[s].as_slice(),
            r.dthetalist[s].as_slice(),
            r.taulist[s].as_slice(),
        ];
        self.central(ins, 0, &r.g, &r.ftip, true, &mut b.a);
        self.central(ins, 1, &r.g, &r.ftip, true, &mut b.b);
        self.model.mass_matrix_into(ins[0], &mut self.mass).unwrap();
        let chol = self
            .mass
            .clone()
            .cholesky()
            .expect("a positive definite mass matrix");
        b.c.copy_from(&chol.inverse());
    }
}

fn check_pair(c: &mut Checker, got: &DMatrix<f64>, want: &DMatrix<f64>, at: &str) {
    c.slice(got.as_slice(), want.as_slice(), at);
}

/// Checks the derivative rows of the Rust crate on every state against the 34-digit
/// values of the states file: the free functions and the Model at [`TOL`], our own central
/// differences ([`OwnFd`]) at [`FD_TOL`]; true if all agree.
pub fn check_derivatives(r: &Robot) -> bool {
    let e = &r.expected;
    let mut model = model_of(r);
    let mut own = OwnFd::new(r);
    let mut b = DerivBufs::new(r.n);
    let mut cid = Checker::new("IDDerivatives", TOL);
    let mut cfd = Checker::new("FDDerivatives", TOL);
    let mut mid = Checker::new("Model IDDeriv", TOL);
    let mut mfd = Checker::new("Model FDDeriv", TOL);
    let mut oid = Checker::new("own FD IDDeriv", FD_TOL);
    let mut ofd = Checker::new("own FD FDDeriv", FD_TOL);
    for s in 0..r.count() {
        let at = format!("{} state {s}", r.name);
        let (th, dth) = (&r.thetalist[s], &r.dthetalist[s]);
        match mr::inverse_dynamics_derivatives(
            th,
            dth,
            &r.ddthetalist[s],
            &r.g,
            &r.ftip,
            &r.mlist,
            &r.glist,
            &r.slist,
        ) {
            Ok((a, bb)) => {
                check_pair(&mut cid, &a, &e.idd_dtheta[s], &at);
                check_pair(&mut cid, &bb, &e.idd_ddtheta[s], &at);
            }
            Err(err) => cid.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
        match mr::forward_dynamics_derivatives(
            th,
            dth,
            &r.taulist[s],
            &r.g,
            &r.ftip,
            &r.mlist,
            &r.glist,
            &r.slist,
        ) {
            Ok((a, bb, c)) => {
                check_pair(&mut cfd, &a, &e.fdd_dtheta[s], &at);
                check_pair(&mut cfd, &bb, &e.fdd_ddtheta[s], &at);
                check_pair(&mut cfd, &c, &e.fdd_dtau[s], &at);
            }
            Err(err) => cfd.value(f64::NAN, 0.0, &format!("{at}: {err}")),
        }
        model
            .inverse_dynamics_derivatives_into(
                th.as_slice(),
                dth.as_slice(),
                r.ddthetalist[s].as_slice(),
                &r.g,
                &r.ftip,
                &mut b.a,
                &mut b.b,
            )
            .unwrap();
        check_pair(&mut mid, &b.a, &e.idd_dtheta[s], &at);
        check_pair(&mut mid, &b.b, &e.idd_ddtheta[s], &at);
        model
            .forward_dynamics_derivatives_into(
                th.as_slice(),
                dth.as_slice(),
                r.taulist[s].as_slice(),
                &r.g,
                &r.ftip,
                &mut b.a,
                &mut b.b,
                &mut b.c,
            )
            .unwrap();
        check_pair(&mut mfd, &b.a, &e.fdd_dtheta[s], &at);
        check_pair(&mut mfd, &b.b, &e.fdd_ddtheta[s], &at);
        check_pair(&mut mfd, &b.c, &e.fdd_dtau[s], &at);
        own.id_derivatives(r, s, &mut b);
        check_pair(&mut oid, &b.a, &e.idd_dtheta[s], &at);
        check_pair(&mut oid, &b.b, &e.idd_ddtheta[s], &at);
        own.fd_derivatives(r, s, &mut b);
        check_pair(&mut ofd, &b.a, &e.fdd_dtheta[s], &at);
        check_pair(&mut ofd, &b.b, &e.fdd_ddtheta[s], &at);
        check_pair(&mut ofd, &b.c, &e.fdd_dtau[s], &at);
    }
    [cid, cfd, mid, mfd, oid, ofd]
        .iter()
        .map(|c| c.report("rust", &r.name, r.count()))
        .collect::<Vec<_>>()
        .into_iter()
        .all(|v| v)
}
