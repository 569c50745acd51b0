//! `docs/SPEC.md` §6, "inputs at the edges", in the Rust crate: near-singular inertias in
//! every ForwardDynamics path (rule 1), non-symmetric `Glist` (rule 2), scale-safe norms
//! (rule 3), large finite angles (rule 4), non-finite input (rule 6), bounded work
//! (rule 7) and `%g`-style numbers in messages (rule 8).
//!
//! Expected values are exact (stated in the SPEC) or computed independently here (a
//! rotation about x written out from `sin`/`cos`, the symmetrised `Glist` passed explicitly).

use modern_robotics::model::Model;
use modern_robotics::{
    AxisAng3, AxisAng6, DistanceToSE3, DistanceToSO3, ForwardDynamics, ForwardDynamicsTrajectory,
    IKinBody, InverseDynamics, JointTrajectory, MassMatrix, MatrixExp3, MatrixExp6, MatrixLog3,
    MatrixLog6, Normalize, SimulateControl, TestIfSE3, TestIfSO3, VecTose3, VecToso3,
};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, Vector2, Vector3, Vector6};

/// One joint about z through the origin, `Mlist = {I, I}`, `Glist = {diag(1, 1, izz, 1, 1, 1)}`.
fn one_joint(izz: f64) -> (DMatrix<f64>, Vec<Matrix4<f64>>, Vec<Matrix6<f64>>) {
    let slist = DMatrix::from_column_slice(6, 1, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    let g = Matrix6::from_diagonal(&Vector6::new(1.0, 1.0, izz, 1.0, 1.0, 1.0));
    (slist, vec![Matrix4::identity(); 2], vec![g])
}

/// Rule 1: the one singularity test in every ForwardDynamics path.
#[test]
fn near_singular_inertias_are_singular_in_every_forward_dynamics_path() {
    let z1 = DVector::zeros(1);
    let tau = DVector::from_element(1, 1.0);
    let (g, f) = (Vector3::zeros(), Vector6::zeros());
    for izz in [0.0, 5e-324, 1e-300, 1e-20, 1e-14, 1.4e-14] {
        let (slist, mlist, glist) = one_joint(izz);
        let e = ForwardDynamics(&z1, &z1, &tau, &g, &f, &mlist, &glist, &slist).unwrap_err();
        assert_eq!(e.category(), "singular", "Izz = {izz:e}");
        let mut model = Model::new(&Matrix4::identity(), &slist, &mlist, &glist).unwrap();
        let mut out = [0.0];
        let e = model
            .forward_dynamics_into(&[0.0], &[0.0], &[1.0], &g, &f, &mut out)
            .unwrap_err();
        assert_eq!(e.category(), "singular", "Model, Izz = {izz:e}");
        assert_eq!(out, [0.0]);
        let taumat = DMatrix::from_element(3, 1, 1.0);
        let ftipmat = DMatrix::zeros(3, 6);
        let e = ForwardDynamicsTrajectory(
            &z1, &z1, &taumat, &g, &ftipmat, &mlist, &glist, &slist, 0.1, 4,
        )
        .unwrap_err();
        assert_eq!(e.category(), "singular", "FDTrajectory, Izz = {izz:e}");
        let d = DMatrix::zeros(3, 1);
        let ok = one_joint(1.0);
        let e = SimulateControl(
            &z1, &z1, &g, &ftipmat, &mlist, &glist, &slist, &d, &d, &d, &g, &ok.1, &ok.2, 1.0, 0.0,
            1.0, 0.1, 4,
        )
        .unwrap_err();
        assert_eq!(e.category(), "singular", "SimulateControl, Izz = {izz:e}");
    }
    // Above the threshold the joint accelerates as τ / Izz.
    let (slist, mlist, glist) = one_joint(1e-12);
    let dd = ForwardDynamics(&z1, &z1, &tau, &g, &f, &mlist, &glist, &slist).unwrap();
    assert!((dd[0] - 1e12).abs() < 1e-3);
}

/// A 2-joint planar arm with off-diagonal, non-symmetric inertias.
fn arm() -> (DMatrix<f64>, Vec<Matrix4<f64>>, Vec<Matrix6<f64>>) {
    let slist = DMatrix::from_column_slice(
        6,
        2,
        &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -0.3, 0.0, 0.5],
    );
    let mut t1 = Matrix4::identity();
    t1[(0, 3)] = 0.5;
    let mut t2 = Matrix4::identity();
    t2[(2, 3)] = 0.3;
    let mlist = vec![Matrix4::identity(), t1, t2];
    let mut g1 = Matrix6::from_diagonal(&Vector6::new(0.1, 0.2, 0.3, 2.0, 2.0, 2.0));
    g1[(0, 1)] = 0.05;
    g1[(1, 0)] = -0.01;
    g1[(2, 4)] = 0.07;
    let mut g2 = Matrix6::from_diagonal(&Vector6::new(0.05, 0.04, 0.03, 1.0, 1.0, 1.5));
    g2[(5, 0)] = 0.02;
    (slist, mlist, vec![g1, g2])
}

/// Rule 2: every algorithm uses ½(𝒢 + 𝒢ᵀ).
#[test]
fn non_symmetric_glist_uses_the_symmetric_part() {
    let (slist, mlist, glist) = arm();
    let sym: Vec<Matrix6<f64>> = glist.iter().map(|g| (g + g.transpose()) * 0.5).collect();
    let th = DVector::from_vec(vec![0.4, -1.1]);
    let dth = DVector::from_vec(vec![0.3, 0.9]);
    let ddth = DVector::from_vec(vec![-1.2, 0.4]);
    let g = Vector3::new(0.0, 0.0, -9.8);
    let ftip = Vector6::new(0.1, 0.0, -0.2, 1.0, 2.0, 0.5);
    let m = MassMatrix(&th, &mlist, &glist, &slist).unwrap();
    assert_eq!(m, m.transpose(), "MassMatrix is symmetric");
    let m_sym = MassMatrix(&th, &mlist, &sym, &slist).unwrap();
    assert!((&m - &m_sym).amax() < 1e-14);
    let tau = InverseDynamics(&th, &dth, &ddth, &g, &ftip, &mlist, &glist, &slist).unwrap();
    let tau_sym = InverseDynamics(&th, &dth, &ddth, &g, &ftip, &mlist, &sym, &slist).unwrap();
    assert!((&tau - &tau_sym).amax() < 1e-13);
    let back = ForwardDynamics(&th, &dth, &tau, &g, &ftip, &mlist, &glist, &slist).unwrap();
    assert!(
        (&back - &ddth).amax() < 1e-12,
        "FD∘ID = id: {back} vs {ddth}"
    );
    // The mass matrix is what τ(θ̈) − τ(0) says it is: M(θ)θ̈ = ID(θ̈) − ID(0).
    let z = DVector::zeros(2);
    let t0 = InverseDynamics(&th, &dth, &z, &g, &ftip, &mlist, &glist, &slist).unwrap();
    assert!((&m * &ddth - (&tau - &t0)).amax() < 1e-12);
}

/// Rule 3: scale-safe norms.
#[test]
fn norms_neither_overflow_nor_underflow() {
    let u = Normalize(&Vector2::new(1e308, 1e308));
    let h = core::f64::consts::FRAC_1_SQRT_2;
    assert!((u - Vector2::new(h, h)).amax() < 1e-15, "{u}");
    let u = Normalize(&Vector2::new(3e-320, 4e-320));
    assert!((u - Vector2::new(0.6, 0.8)).amax() < 1e-15, "{u}");
    let u = Normalize(&DVector::from_vec(vec![0.0, -1e-310, 0.0]));
    assert_eq!(u, DVector::from_vec(vec![0.0, -1.0, 0.0]));
    assert_eq!(
        AxisAng3(&Vector3::new(1e-170, 0.0, 0.0)),
        (Vector3::new(1.0, 0.0, 0.0), 1e-170)
    );
    assert_eq!(
        AxisAng3(&Vector3::new(1e200, 0.0, 0.0)),
        (Vector3::new(1.0, 0.0, 0.0), 1e200)
    );
    let (axis, theta) = AxisAng3(&Vector3::new(3e200, 0.0, -4e200));
    assert!((axis - Vector3::new(0.6, 0.0, -0.8)).amax() < 1e-15);
    assert!((theta / 5e200 - 1.0).abs() < 1e-15);
    assert_eq!(
        AxisAng6(&Vector6::new(1e200, 0.0, 0.0, 1e200, 0.0, 0.0)),
        (Vector6::new(1.0, 0.0, 0.0, 1.0, 0.0, 0.0), 1e200)
    );
    assert_eq!(
        AxisAng6(&Vector6::new(0.0, 0.0, 0.0, 0.0, 1e-170, 0.0)),
        (Vector6::new(0.0, 0.0, 0.0, 0.0, 1.0, 0.0), 1e-170)
    );
    let (s, theta) = AxisAng6(&Vector6::new(0.0, 0.0, 0.0, 3e-320, 4e-320, 0.0));
    assert!((s - Vector6::new(0.0, 0.0, 0.0, 0.6, 0.8, 0.0)).amax() < 1e-15);
    assert_eq!(theta, 5e-320);
}

/// Rule 4: a finite angle gives a finite rotation.
#[test]
fn large_finite_angles_give_rotations() {
    let x = 1e160_f64;
    let (s, c) = (x.sin(), x.cos());
    let want = Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c);
    let r = MatrixExp3(&VecToso3(&Vector3::new(x, 0.0, 0.0)));
    assert!((r - want).amax() < 1e-12, "{r} vs {want}");
    let t = MatrixExp6(&VecTose3(&Vector6::new(0.0, x, 0.0, 0.0, 0.0, 0.0)));
    assert!(t.iter().all(|e| e.is_finite()));
    assert!(DistanceToSE3(&t) < 1e-12);
    // A large twist with a translation: the rotation about y, and p along the axis too.
    let t = MatrixExp6(&VecTose3(&Vector6::new(0.0, 1e20, 0.0, 0.0, 3e20, 0.0)));
    assert!(t.iter().all(|e| e.is_finite()));
    assert!((t[(1, 3)] - 3e20).abs() < 1e5);
}

/// Rule 6: non-finite input propagates.
#[test]
fn non_finite_input_is_never_swallowed() {
    let rz = Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    for (i, j, v) in [
        (0, 0, f64::INFINITY),
        (0, 0, f64::NEG_INFINITY),
        (0, 1, f64::NAN),
        (2, 2, f64::INFINITY),
    ] {
        let mut r = rz;
        r[(i, j)] = v;
        let log = MatrixLog3(&r);
        assert!(log.iter().all(|x| x.is_nan()), "R[{i},{j}] = {v}: {log}");
        assert!(DistanceToSO3(&r).is_nan());
        assert!(!TestIfSO3(&r));
        let mut t = Matrix4::identity();
        t.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        let log = MatrixLog6(&t);
        assert!(log.fixed_view::<3, 4>(0, 0).iter().all(|x| x.is_nan()));
        assert_eq!(
            log.fixed_view::<1, 4>(3, 0).into_owned(),
            nalgebra::RowVector4::zeros()
        );
        assert!(DistanceToSE3(&t).is_nan());
        assert!(!TestIfSE3(&t));
    }
    // A non-finite translation makes the top three rows NaN too.
    let mut t = Matrix4::identity();
    t[(1, 3)] = f64::INFINITY;
    let log = MatrixLog6(&t);
    assert!(log.fixed_view::<3, 4>(0, 0).iter().all(|x| x.is_nan()));
    assert!(log.fixed_view::<1, 4>(3, 0).iter().all(|&x| x == 0.0));
    let mut t = Matrix4::identity();
    t[(3, 0)] = f64::NAN;
    assert!(DistanceToSE3(&t).is_nan());
    assert!(!TestIfSE3(&t));
    assert!(
        MatrixExp3(&VecToso3(&Vector3::new(f64::INFINITY, 0.0, 0.0)))
            .iter()
            .all(|x| x.is_nan())
    );
}

/// Rule 7: bounded work.
#[test]
fn int_res_is_bounded() {
    let (slist, mlist, glist) = one_joint(1.0);
    let z1 = DVector::zeros(1);
    let (g, taumat, ftipmat) = (Vector3::zeros(), DMatrix::zeros(2, 1), DMatrix::zeros(2, 6));
    for (int_res, ok) in [(1_000_000, true), (1_000_001, false), (usize::MAX, false)] {
        // One row: no integration step is taken, so the accepted bound costs nothing.
        let one = DMatrix::zeros(1, 1);
        let r = ForwardDynamicsTrajectory(
            &z1,
            &z1,
            &one,
            &g,
            &DMatrix::zeros(1, 6),
            &mlist,
            &glist,
            &slist,
            0.1,
            int_res,
        );
        assert_eq!(r.is_ok(), ok, "intRes = {int_res}");
        if !ok {
            let e = r.unwrap_err();
            assert_eq!(e.category(), "invalid_argument");
            assert!(e.message().contains(&format!("intRes = {int_res}")), "{e}");
            let e = ForwardDynamicsTrajectory(
                &z1, &z1, &taumat, &g, &ftipmat, &mlist, &glist, &slist, 0.1, int_res,
            )
            .unwrap_err();
            assert_eq!(e.category(), "invalid_argument");
            let d = DMatrix::zeros(2, 1);
            let e = SimulateControl(
                &z1, &z1, &g, &ftipmat, &mlist, &glist, &slist, &d, &d, &d, &g, &mlist, &glist,
                1.0, 0.0, 1.0, 0.1, int_res,
            )
            .unwrap_err();
            assert_eq!(e.category(), "invalid_argument");
        }
    }
    // An output too large to allocate is an invalid argument, not an abort.
    let e = JointTrajectory(
        &DVector::zeros(6),
        &DVector::zeros(6),
        1.0,
        usize::MAX / 4,
        3,
    )
    .unwrap_err();
    assert_eq!(e.category(), "invalid_argument");
}

/// Rule 8: numbers in messages as `%g` prints them.
#[test]
fn messages_print_numbers_like_percent_g() {
    let blist = DMatrix::from_column_slice(6, 1, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    let m = Matrix4::identity();
    let e = IKinBody(&blist, &m, &m, &DVector::zeros(1), -1e-300, 0.1).unwrap_err();
    assert_eq!(
        e.to_string(),
        "IKinBody: eomg must be >= 0, got eomg = -1e-300"
    );
    let e = JointTrajectory(&DVector::zeros(1), &DVector::zeros(1), 0.0, 5, 3).unwrap_err();
    assert!(e.message().contains("Tf = 0"), "{e}");
    let e = JointTrajectory(&DVector::zeros(1), &DVector::zeros(1), -2.5e-7, 5, 3).unwrap_err();
    assert!(e.message().contains("Tf = -2.5e-07"), "{e}");
    let (slist, mlist, glist) = one_joint(1e-300);
    let z1 = DVector::zeros(1);
    let e = ForwardDynamics(
        &z1,
        &z1,
        &z1,
        &Vector3::zeros(),
        &Vector6::zeros(),
        &mlist,
        &glist,
        &slist,
    )
    .unwrap_err();
    assert!(e.message().contains("is 1e-300 "), "{e}");
}

/// The bottom row of `T` is not read by MatrixLog6, non-finite or not.
#[test]
fn matrix_log6_ignores_the_bottom_row() {
    let mut t = Matrix4::identity();
    t[(1, 3)] = 2.0;
    let want = MatrixLog6(&t);
    t[(3, 0)] = f64::NAN;
    t[(3, 3)] = f64::INFINITY;
    assert_eq!(MatrixLog6(&t), want);
}
