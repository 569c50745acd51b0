//! The derivatives of the dynamics and of the Jacobians (`docs/SPEC.md` §10) against
//! central finite differences of the functions they differentiate, and the identities that
//! tie them together: `∂θ̈/∂τ · M = I`, `∂θ̈/∂x = −M⁻¹ ∂τ/∂x` at θ̈ = FD(θ, θ̇, τ), the blocks
//! of the Euler-step linearisation, `J̇_b = [Ad_{T⁻¹}](J̇ₛ − [ad_{Vₛ}]Jₛ)`; `Model` equal to
//! the free functions; the errors with their messages. Robots: the UR5, the Panda, the
//! reference's three-link arm and random 7- and 11-joint chains (the second beyond the
//! fixed-size factorisation) with prismatic joints, general
//! (non rigid-body) symmetric positive-definite inertias and a non-zero tip wrench.

#[path = "dynamics_robots.rs"]
mod robots;

use modern_robotics::model::Model;
use modern_robotics::{
    ad, adjoint, euler_step_derivatives, fkin_space, forward_dynamics,
    forward_dynamics_derivatives, inverse_dynamics, inverse_dynamics_derivatives, jacobian_body,
    jacobian_body_dot, jacobian_space, jacobian_space_dot, mass_matrix, trans_inv, Error,
};
use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};
use proptest::prelude::*;
use robots::{panda, three_link, ur5, Robot};
use std::f64::consts::PI;

/// A deterministic pseudo-random stream (xorshift), so the chain is the same on every run.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn unit(&mut self) -> Vector3<f64> {
        Vector3::new(self.next(), self.next(), self.next()).normalize()
    }
}

/// An n-joint chain no URDF gives: arbitrary revolute and prismatic axes, link frames with
/// rotations, general symmetric positive-definite 6×6 inertias (joint 3 rigid-body
/// structured, with an offset centre of mass).
fn random_chain(n: usize) -> Robot {
    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let mut slist = DMatrix::zeros(6, n);
    let mut mlist = Vec::new();
    let mut glist = Vec::new();
    let mut m0 = Matrix4::identity();
    for i in 0..=n {
        let axis = r.unit();
        let angle = r.next() * PI;
        let rot = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle);
        let mut mi = Matrix4::identity();
        mi.fixed_view_mut::<3, 3>(0, 0).copy_from(rot.matrix());
        mi.fixed_view_mut::<3, 1>(0, 3)
            .copy_from(&Vector3::new(r.next(), r.next(), r.next()));
        m0 *= mi;
        mlist.push(mi);
        if i == n {
            break;
        }
        let w = r.unit();
        let q = m0.fixed_view::<3, 1>(0, 3).into_owned();
        let s = if i == 2 || i == 5 {
            Vector6::new(0.0, 0.0, 0.0, w[0], w[1], w[2])
        } else {
            let v = -w.cross(&q);
            Vector6::new(w[0], w[1], w[2], v[0], v[1], v[2])
        };
        slist.set_column(i, &s);
        let g = if i == 3 {
            let (m, c) = (2.5, Vector3::new(0.1, -0.2, 0.05));
            let ib = Matrix3x::from_diagonal(&Vector3::new(0.3, 0.2, 0.25));
            let cx = skew(&c);
            let mut g = Matrix6::zeros();
            g.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&(ib - cx * cx * m));
            g.fixed_view_mut::<3, 3>(0, 3).copy_from(&(cx * m));
            g.fixed_view_mut::<3, 3>(3, 0)
                .copy_from(&(cx.transpose() * m));
            g.fixed_view_mut::<3, 3>(3, 3)
                .copy_from(&(nalgebra::Matrix3::identity() * m));
            g
        } else {
            let a = Matrix6::from_fn(|_, _| r.next());
            a * a.transpose() + Matrix6::identity() * 0.5
        };
        glist.push(g);
    }
    Robot {
        n,
        g: Vector3::new(0.3, -1.2, -9.81),
        m: m0,
        slist,
        mlist,
        glist,
    }
}

type Matrix3x = nalgebra::Matrix3<f64>;

fn skew(w: &Vector3<f64>) -> Matrix3x {
    Matrix3x::new(0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0)
}

fn dv(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}

/// `|a − b| ≤ tol · (1 + max|b|)` entrywise.
#[track_caller]
fn close(a: &DMatrix<f64>, b: &DMatrix<f64>, tol: f64, what: &str) {
    assert_eq!(a.shape(), b.shape(), "{what}: shape");
    let err = (a - b).amax();
    assert!(
        err <= tol * (1.0 + b.amax()),
        "{what}: max error {err:e}\n{a}\n{b}"
    );
}

/// The central difference of `f` along coordinate k of `x` (h = 1e-6 relative).
fn central(x: &DVector<f64>, k: usize, f: impl Fn(&DVector<f64>) -> DVector<f64>) -> DVector<f64> {
    let h = 1e-6 * (1.0 + x[k].abs());
    let (mut xp, mut xm) = (x.clone(), x.clone());
    xp[k] += h;
    xm[k] -= h;
    (f(&xp) - f(&xm)) / (2.0 * h)
}

fn columns(n: usize, x: &DVector<f64>, f: impl Fn(&DVector<f64>) -> DVector<f64>) -> DMatrix<f64> {
    let cols: Vec<DVector<f64>> = (0..n).map(|k| central(x, k, &f)).collect();
    DMatrix::from_columns(&cols)
}

struct State {
    th: DVector<f64>,
    dth: DVector<f64>,
    u: DVector<f64>,
    ftip: Vector6<f64>,
}

/// Everything the derivatives must satisfy at one state (u = θ̈ for ID, τ for FD).
fn check_all(r: &Robot, s: &State) {
    let n = r.n;
    let (th, dth, u, ftip) = (&s.th, &s.dth, &s.u, &s.ftip);
    let id = |t: &DVector<f64>, d: &DVector<f64>, a: &DVector<f64>| {
        inverse_dynamics(t, d, a, &r.g, ftip, &r.mlist, &r.glist, &r.slist).unwrap()
    };
    let fd = |t: &DVector<f64>, d: &DVector<f64>, tau: &DVector<f64>| {
        forward_dynamics(t, d, tau, &r.g, ftip, &r.mlist, &r.glist, &r.slist).unwrap()
    };
    // Inverse dynamics at θ̈ = u.
    let (dq, dqd) =
        inverse_dynamics_derivatives(th, dth, u, &r.g, ftip, &r.mlist, &r.glist, &r.slist).unwrap();
    close(&dq, &columns(n, th, |t| id(t, dth, u)), 1e-6, "dtau/dtheta");
    close(
        &dqd,
        &columns(n, dth, |d| id(th, d, u)),
        1e-6,
        "dtau/ddtheta",
    );
    // Forward dynamics at τ = u.
    let (fq, fqd, minv) =
        forward_dynamics_derivatives(th, dth, u, &r.g, ftip, &r.mlist, &r.glist, &r.slist).unwrap();
    close(
        &fq,
        &columns(n, th, |t| fd(t, dth, u)),
        1e-5,
        "dddtheta/dtheta",
    );
    close(
        &fqd,
        &columns(n, dth, |d| fd(th, d, u)),
        1e-5,
        "dddtheta/ddtheta",
    );
    close(
        &minv,
        &columns(n, u, |tau| fd(th, dth, tau)),
        1e-6,
        "dddtheta/dtau",
    );
    let m = mass_matrix(th, &r.mlist, &r.glist, &r.slist).unwrap();
    close(&(&minv * &m), &DMatrix::identity(n, n), 1e-10, "Minv M");
    assert_eq!(minv, minv.transpose(), "M⁻¹ exactly symmetric");
    let qdd = fd(th, dth, u);
    let (iq, iqd) =
        inverse_dynamics_derivatives(th, dth, &qdd, &r.g, ftip, &r.mlist, &r.glist, &r.slist)
            .unwrap();
    close(&fq, &(-(&minv * iq)), 1e-10, "FD = -Minv ID (theta)");
    close(&fqd, &(-(&minv * iqd)), 1e-10, "FD = -Minv ID (dtheta)");
    // The Euler step.
    let dt = 0.01;
    let (a, b) =
        euler_step_derivatives(th, dth, u, &r.g, ftip, &r.mlist, &r.glist, &r.slist, dt).unwrap();
    let mut ea = DMatrix::identity(2 * n, 2 * n);
    ea.view_mut((0, n), (n, n)).fill_with_identity();
    ea.view_mut((0, n), (n, n)).scale_mut(dt);
    ea.view_mut((n, 0), (n, n)).copy_from(&(&fq * dt));
    ea.view_mut((n, n), (n, n))
        .copy_from(&(DMatrix::identity(n, n) + &fqd * dt));
    let mut eb = DMatrix::zeros(2 * n, n);
    eb.view_mut((n, 0), (n, n)).copy_from(&(&minv * dt));
    assert_eq!(a, ea, "A blocks");
    assert_eq!(b, eb, "B blocks");
    // The Model's methods compute the same numbers.
    let mut model = Model::new(&r.m, &r.slist, &r.mlist, &r.glist).unwrap();
    let (mut m1, mut m2, mut m3) = (
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
    );
    model
        .inverse_dynamics_derivatives_into(
            th.as_slice(),
            dth.as_slice(),
            u.as_slice(),
            &r.g,
            ftip,
            &mut m1,
            &mut m2,
        )
        .unwrap();
    close(&m1, &dq, 1e-12, "Model dtau/dtheta");
    close(&m2, &dqd, 1e-12, "Model dtau/ddtheta");
    model
        .forward_dynamics_derivatives_into(
            th.as_slice(),
            dth.as_slice(),
            u.as_slice(),
            &r.g,
            ftip,
            &mut m1,
            &mut m2,
            &mut m3,
        )
        .unwrap();
    close(&m1, &fq, 1e-12, "Model dddtheta/dtheta");
    close(&m2, &fqd, 1e-12, "Model dddtheta/ddtheta");
    close(&m3, &minv, 1e-12, "Model Minv");
    let (mut ma, mut mb) = (DMatrix::zeros(2 * n, 2 * n), DMatrix::zeros(2 * n, n));
    model
        .euler_step_derivatives_into(
            th.as_slice(),
            dth.as_slice(),
            u.as_slice(),
            &r.g,
            ftip,
            dt,
            &mut ma,
            &mut mb,
        )
        .unwrap();
    close(&ma, &a, 1e-12, "Model A");
    close(&mb, &b, 1e-12, "Model B");
    // The Jacobians' time derivatives.
    let js = |t: &DVector<f64>| jacobian_space(&r.slist, t).unwrap();
    let step = 1e-6;
    let jsd = jacobian_space_dot(&r.slist, th, dth).unwrap();
    let fd_js = (js(&(th + dth * step)) - js(&(th - dth * step))) / (2.0 * step);
    close(&jsd, &fd_js, 1e-6, "JacobianSpaceDot");
    let minv_home = trans_inv(&r.m);
    let blist = DMatrix::from_fn(6, n, |i, j| {
        (adjoint(&minv_home) * r.slist.fixed_view::<6, 1>(0, j))[i]
    });
    let jb = |t: &DVector<f64>| jacobian_body(&blist, t).unwrap();
    let jbd = jacobian_body_dot(&blist, th, dth).unwrap();
    let fd_jb = (jb(&(th + dth * step)) - jb(&(th - dth * step))) / (2.0 * step);
    close(&jbd, &fd_jb, 1e-6, "JacobianBodyDot");
    let t = fkin_space(&r.m, &r.slist, th).unwrap();
    let vs: Vector6<f64> = (js(th) * dth).fixed_rows::<6>(0).into_owned();
    let rel = adjoint(&trans_inv(&t)) * (&jsd - ad(&vs) * js(th));
    close(
        &jbd,
        &DMatrix::from_iterator(6, n, rel.iter().copied()),
        1e-9,
        "Jb dot from Js dot",
    );
}

fn robots() -> Vec<Robot> {
    vec![
        ur5(),
        panda(),
        three_link(),
        random_chain(7),
        random_chain(11),
    ]
}

fn state_for(r: &Robot, seed: u64) -> State {
    let mut g = Rng(seed.wrapping_mul(0x2545_f491_4f6c_dd1d) | 1);
    let mut v = |s: f64| dv(&(0..r.n).map(|_| s * g.next()).collect::<Vec<_>>());
    let (th, dth, u) = (v(PI), v(2.0), v(3.0));
    let ftip = Vector6::from_fn(|i, _| (i as f64 - 2.5) * 0.7);
    State { th, dth, u, ftip }
}

#[test]
fn derivatives_match_finite_differences_and_identities() {
    for r in robots() {
        for seed in 1..6 {
            check_all(&r, &state_for(&r, seed));
        }
        // θ̇ = 0 and no tip wrench.
        let mut s = state_for(&r, 99);
        s.dth.fill(0.0);
        s.ftip = Vector6::zeros();
        check_all(&r, &s);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]
    #[test]
    fn derivatives_on_random_states(which in 0usize..5, seed in 1u64..1_000_000) {
        let r = &robots()[which];
        check_all(r, &state_for(r, seed));
    }
}

#[test]
fn empty_chain() {
    let (e, m) = (DVector::zeros(0), vec![Matrix4::identity()]);
    let s = DMatrix::zeros(6, 0);
    let (g, f) = (Vector3::new(0.0, 0.0, -9.8), Vector6::zeros());
    let (a, b) = inverse_dynamics_derivatives(&e, &e, &e, &g, &f, &m, &[], &s).unwrap();
    assert_eq!((a.shape(), b.shape()), ((0, 0), (0, 0)));
    let (a, b, c) = forward_dynamics_derivatives(&e, &e, &e, &g, &f, &m, &[], &s).unwrap();
    assert_eq!((a.shape(), b.shape(), c.shape()), ((0, 0), (0, 0), (0, 0)));
    let (a, b) = euler_step_derivatives(&e, &e, &e, &g, &f, &m, &[], &s, 0.1).unwrap();
    assert_eq!((a.shape(), b.shape()), ((0, 0), (0, 0)));
    assert_eq!(jacobian_space_dot(&s, &e, &e).unwrap().shape(), (6, 0));
    assert_eq!(jacobian_body_dot(&s, &e, &e).unwrap().shape(), (6, 0));
}

fn message(e: Error) -> (String, &'static str) {
    (e.to_string(), e.category())
}

#[test]
fn errors_name_the_function_and_the_argument() {
    let r = three_link();
    let (th, g, f) = (dv(&[0.1, 0.2, 0.3]), r.g, Vector6::zeros());
    let short = dv(&[0.1, 0.2]);
    let e = inverse_dynamics_derivatives(&th, &short, &th, &g, &f, &r.mlist, &r.glist, &r.slist)
        .unwrap_err();
    assert_eq!(
        message(e),
        (
            "InverseDynamicsDerivatives: dthetalist has 2 entries but Slist has 3 columns".into(),
            "dimension_mismatch"
        )
    );
    let e = forward_dynamics_derivatives(&th, &th, &short, &g, &f, &r.mlist, &r.glist, &r.slist)
        .unwrap_err();
    assert_eq!(
        message(e),
        (
            "ForwardDynamicsDerivatives: taulist has 2 entries but Slist has 3 columns".into(),
            "dimension_mismatch"
        )
    );
    for dt in [0.0, -1.0, f64::NAN] {
        let e = euler_step_derivatives(&th, &th, &th, &g, &f, &r.mlist, &r.glist, &r.slist, dt)
            .unwrap_err();
        assert_eq!(e.category(), "invalid_argument");
        assert!(e.to_string().starts_with("EulerStepDerivatives: dt"), "{e}");
    }
    let e = jacobian_space_dot(&r.slist, &th, &short).unwrap_err();
    assert_eq!(
        message(e),
        (
            "JacobianSpaceDot: dthetalist has 2 entries but Slist has 3 columns".into(),
            "dimension_mismatch"
        )
    );
    let e = jacobian_body_dot(&r.slist, &short, &th).unwrap_err();
    assert_eq!(
        message(e),
        (
            "JacobianBodyDot: thetalist has 2 entries but Blist has 3 columns".into(),
            "dimension_mismatch"
        )
    );
    // A singular inertia is ForwardDynamics's error, under the new name.
    let mut gl = r.glist.clone();
    gl[2] = Matrix6::zeros();
    let fd = forward_dynamics(&th, &th, &th, &g, &f, &r.mlist, &gl, &r.slist).unwrap_err();
    let fdd =
        forward_dynamics_derivatives(&th, &th, &th, &g, &f, &r.mlist, &gl, &r.slist).unwrap_err();
    assert_eq!(fdd.category(), "singular");
    assert_eq!(
        fdd.to_string()
            .replace("ForwardDynamicsDerivatives", "ForwardDynamics"),
        fd.to_string()
    );
    let e =
        euler_step_derivatives(&th, &th, &th, &g, &f, &r.mlist, &gl, &r.slist, 0.1).unwrap_err();
    assert_eq!(e.category(), "singular");
}

#[test]
fn non_finite_input_propagates() {
    let r = three_link();
    let f = Vector6::zeros();
    let th = dv(&[0.1, f64::NAN, 0.3]);
    let (a, b, c) =
        forward_dynamics_derivatives(&th, &th, &th, &r.g, &f, &r.mlist, &r.glist, &r.slist)
            .unwrap();
    assert!(a.iter().chain(b.iter()).chain(c.iter()).all(|x| x.is_nan()));
}
