//! Screw axes whose rotation part is so small next to the linear part that `v/‖ω‖`
//! overflows (`docs/SPEC.md` §6 rule 4): the exponential, the kinematics, the dynamics, the
//! screw trajectory and `Model` give the reference's finite answer. Every expected value is
//! the output of the reference `modern_robotics` 1.1.1 on the same input.

use modern_robotics::model::Model;
use modern_robotics::{
    FKinBody, FKinSpace, ForwardDynamics, InverseDynamics, JacobianBody, JacobianSpace, MassMatrix,
    MatrixExp6, ScrewTrajectory,
};
use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Vector3, Vector6};

/// `|got − want| ≤ 1e-9 · max(1, |want|)` entry by entry (same shapes).
fn assert_close<'a>(
    got: impl IntoIterator<Item = &'a f64>,
    want: impl IntoIterator<Item = &'a f64>,
    what: &str,
) {
    let (got, want): (Vec<f64>, Vec<f64>) = (
        got.into_iter().copied().collect(),
        want.into_iter().copied().collect(),
    );
    assert_eq!(got.len(), want.len(), "{what}");
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        assert!(
            (g - w).abs() <= 1e-9 * w.abs().max(1.0),
            "{what}: entry {k} is {g}, the reference {w}\n got {got:?}"
        );
    }
}

/// A 4×4 from its rows.
#[rustfmt::skip]
fn m4(r: [[f64; 4]; 4]) -> Matrix4<f64> {
    Matrix4::new(
        r[0][0], r[0][1], r[0][2], r[0][3],
        r[1][0], r[1][1], r[1][2], r[1][3],
        r[2][0], r[2][1], r[2][2], r[2][3],
        r[3][0], r[3][1], r[3][2], r[3][3],
    )
}

/// Two joints: a revolute one about z by ‖ω‖ = 1e-310 (in effect a prismatic joint along
/// x), then a revolute one about z through (0.5, 0, 0).
fn slist() -> DMatrix<f64> {
    DMatrix::from_column_slice(
        6,
        2,
        &[
            0.0, 0.0, 1e-310, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -0.5, 0.0,
        ],
    )
}

#[test]
fn matrix_exp6_of_a_subnormal_rotation_with_a_translation() {
    let se3 = m4([
        [0.0, -1e-310, 0.0, 1.0],
        [1e-310, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
    ]);
    let want = m4([
        [1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    assert_close(MatrixExp6(&se3).iter(), want.iter(), "MatrixExp6");
    // A normal but small rotation (0.1 rad) with v/θ beyond the largest double.
    let se3 = m4([
        [0.0, -0.1, 0.0, 1e308],
        [0.1, 0.0, 0.0, 2e307],
        [0.0, 0.0, 0.0, -3e307],
        [0.0, 0.0, 0.0, 0.0],
    ]);
    let want = m4([
        [
            0.9950041652780258,
            -0.09983341664682815,
            0.0,
            9.883424970243331e307,
        ],
        [
            0.09983341664682815,
            0.9950041652780258,
            0.0,
            2.4962518051339807e307,
        ],
        [0.0, 0.0, 1.0, -3e307],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    assert_close(MatrixExp6(&se3).iter(), want.iter(), "MatrixExp6");
}

#[test]
fn kinematics_with_a_near_prismatic_axis() {
    let m = m4([
        [1.0, 0.0, 0.0, 0.5],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.2],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    let th = DVector::from_vec(vec![0.7, 1.1]);
    let (c, s) = (0.45359612142557726, 0.8912073600614354);
    let fks = m4([
        [c, -s, 0.0, 1.2],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.2],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    let fkb = m4([
        [c, -s, 0.0, 1.4732019392872113],
        [s, c, 0.0, -0.4456036800307177],
        [0.0, 0.0, 1.0, 0.2],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    let sl = slist();
    assert_close(
        FKinSpace(&m, &sl, &th).unwrap().iter(),
        fks.iter(),
        "FKinSpace",
    );
    assert_close(
        FKinBody(&m, &sl, &th).unwrap().iter(),
        fkb.iter(),
        "FKinBody",
    );
    let js = DMatrix::from_row_slice(
        6,
        2,
        &[
            0.0, 0.0, 0.0, 0.0, 1e-310, 1.0, 1.0, 0.0, 0.0, -1.2, 0.0, 0.0,
        ],
    );
    let jb = DMatrix::from_row_slice(
        6,
        2,
        &[0.0, 0.0, 0.0, 0.0, 1e-310, 1.0, c, 0.0, -s, -0.5, 0.0, 0.0],
    );
    assert_close(
        JacobianSpace(&sl, &th).unwrap().iter(),
        js.iter(),
        "JacobianSpace",
    );
    assert_close(
        JacobianBody(&sl, &th).unwrap().iter(),
        jb.iter(),
        "JacobianBody",
    );
}

#[test]
fn dynamics_with_a_near_prismatic_axis() {
    let tr = |x: f64, z: f64| {
        let mut t = Matrix4::identity();
        t[(0, 3)] = x;
        t[(2, 3)] = z;
        t
    };
    let mlist = vec![tr(0.1, 0.0), tr(0.3, 0.1), tr(0.2, 0.0)];
    let glist = vec![
        Matrix6::from_diagonal(&Vector6::new(0.1, 0.2, 0.3, 2.0, 2.0, 2.0)),
        Matrix6::from_diagonal(&Vector6::new(0.05, 0.06, 0.07, 1.0, 1.0, 1.0)),
    ];
    let sl = slist();
    let th = DVector::from_vec(vec![0.7, 1.1]);
    let dth = DVector::from_vec(vec![0.3, -0.4]);
    let ddth = DVector::from_vec(vec![1.0, 0.5]);
    let g = Vector3::new(0.0, -9.8, 0.0);
    let f = Vector6::new(0.1, 0.2, 0.3, 1.0, 2.0, 3.0);
    let tau = InverseDynamics(&th, &dth, &ddth, &g, &f, &mlist, &glist, &sl).unwrap();
    assert_close(
        tau.iter(),
        [1.7229993072485872, 0.18459653700907785].iter(),
        "InverseDynamics",
    );
    let mm = MassMatrix(&th, &mlist, &glist, &sl).unwrap();
    assert_close(
        mm.iter(),
        [3.0, 0.08912073600614352, 0.08912073600614352, 0.08].iter(),
        "MassMatrix",
    );
    let tau = DVector::from_vec(vec![1.0, 2.0]);
    let acc = ForwardDynamics(&th, &dth, &tau, &g, &f, &mlist, &glist, &sl).unwrap();
    assert_close(
        acc.iter(),
        [0.05355335364359022, 24.246893558809397].iter(),
        "ForwardDynamics",
    );
}

#[test]
fn screw_trajectory_to_a_subnormal_rotation() {
    let xend = m4([
        [1.0, -1e-310, 0.0, 1.0],
        [1e-310, 1.0, 0.0, 2.0],
        [0.0, 0.0, 1.0, 3.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    let traj = ScrewTrajectory(&Matrix4::identity(), &xend, 2.0, 3, 3).unwrap();
    assert_eq!(traj.len(), 3);
    for (x, s) in traj.iter().zip([0.0, 0.5, 1.0]) {
        let mut want = Matrix4::identity();
        want[(0, 3)] = s;
        want[(1, 3)] = 2.0 * s;
        want[(2, 3)] = 3.0 * s;
        assert_close(x.iter(), want.iter(), "ScrewTrajectory");
    }
}

#[test]
fn model_with_a_near_prismatic_axis() {
    let m = m4([
        [1.0, 0.0, 0.0, 0.5],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.2],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    let tr = |x: f64, z: f64| {
        let mut t = Matrix4::identity();
        t[(0, 3)] = x;
        t[(2, 3)] = z;
        t
    };
    let mlist = vec![tr(0.1, 0.0), tr(0.3, 0.1), tr(0.2, 0.0)];
    let glist = vec![
        Matrix6::from_diagonal(&Vector6::new(0.1, 0.2, 0.3, 2.0, 2.0, 2.0)),
        Matrix6::from_diagonal(&Vector6::new(0.05, 0.06, 0.07, 1.0, 1.0, 1.0)),
    ];
    let mut model = Model::new(&m, &slist(), &mlist, &glist).unwrap();
    let th = [0.7, 1.1];
    let (c, s) = (0.45359612142557726, 0.8912073600614354);
    let fks = m4([
        [c, -s, 0.0, 1.2],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.2],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    assert_close(
        model.fkin_space(&th).unwrap().iter(),
        fks.iter(),
        "Model FK",
    );
    let mut js = DMatrix::zeros(6, 2);
    model.jacobian_space_into(&th, &mut js).unwrap();
    let want = DMatrix::from_row_slice(
        6,
        2,
        &[
            0.0, 0.0, 0.0, 0.0, 1e-310, 1.0, 1.0, 0.0, 0.0, -1.2, 0.0, 0.0,
        ],
    );
    assert_close(js.iter(), want.iter(), "Model Jacobian");
    let mut tau = [0.0; 2];
    let f = Vector6::new(0.1, 0.2, 0.3, 1.0, 2.0, 3.0);
    let g = Vector3::new(0.0, -9.8, 0.0);
    model
        .inverse_dynamics_into(&th, &[0.3, -0.4], &[1.0, 0.5], &g, &f, &mut tau)
        .unwrap();
    assert_close(
        tau.iter(),
        [1.7229993072485872, 0.18459653700907785].iter(),
        "Model InverseDynamics",
    );
}
