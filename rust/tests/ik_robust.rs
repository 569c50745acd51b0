//! Properties of the robust IK solver (`IkSolver`) on the UR5 and the Panda with their URDF
//! joint limits: a short fixed-seed smoke of what the conformance cases check at scale.

use modern_robotics::{
    fkin_body, fkin_space, ikin_space_limited, matrix_log3, so3_to_vec, IkForm, IkOptions,
    IkSolver, IkTolerance,
};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Vector3};
use std::f64::consts::PI;
use std::time::Duration;

fn robot(file: &str) -> (Matrix4<f64>, DMatrix<f64>) {
    let path = format!("{}/../fixtures/robots/{file}", env!("CARGO_MANIFEST_DIR"));
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let rows = |v: &serde_json::Value| -> Vec<Vec<f64>> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            })
            .collect()
    };
    let m = rows(&doc["M"]);
    let s = rows(&doc["Slist"]);
    (
        Matrix4::from_fn(|i, j| m[i][j]),
        DMatrix::from_fn(6, s[0].len(), |i, j| s[i][j]),
    )
}

/// The limits of the example-robot-data URDFs (conformance/ik/limits.json), written as the
/// URDF writes them (2π and π rounded to 11 decimals).
#[allow(clippy::approx_constant)]
fn ur5() -> (Matrix4<f64>, DMatrix<f64>, Vec<f64>, Vec<f64>) {
    let (m, s) = robot("ur5.json");
    let t = 6.28318530718;
    let lo = vec![-t, -t, -3.14159265359, -t, -t, -t];
    let hi: Vec<f64> = lo.iter().map(|x| -x).collect();
    (m, s, lo, hi)
}

fn panda() -> (Matrix4<f64>, DMatrix<f64>, Vec<f64>, Vec<f64>) {
    let (m, s) = robot("panda.json");
    let lo = vec![
        -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973,
    ];
    let hi = vec![2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973];
    (m, s, lo, hi)
}

/// A small linear congruential generator for the test's joint vectors (independent of the
/// solver's restart generator).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The target-frame error (rotation vector of R_dᵀR, R_dᵀ(p − p_d)) from the crate's
/// matrix logarithm, not the solver's.
fn error(target: &Matrix4<f64>, fk: &Matrix4<f64>) -> [f64; 6] {
    let rd: Matrix3<f64> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let r: Matrix3<f64> = fk.fixed_view::<3, 3>(0, 0).into_owned();
    let w = so3_to_vec(&matrix_log3(&(rd.transpose() * r)));
    let dp: Vector3<f64> = fk.fixed_view::<3, 1>(0, 3) - target.fixed_view::<3, 1>(0, 3);
    let v = rd.transpose() * dp;
    [w[0], w[1], w[2], v[0], v[1], v[2]]
}

fn capped(iterations: usize) -> IkOptions {
    IkOptions {
        max_time: None,
        max_iterations: Some(iterations),
        ..IkOptions::default()
    }
}

fn smoke(chain: (Matrix4<f64>, DMatrix<f64>, Vec<f64>, Vec<f64>), queries: usize) {
    let (m, s, lo, hi) = chain;
    let n = lo.len();
    let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, capped(20_000)).unwrap();
    let guess: Vec<f64> = lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect();
    let mut rng = Lcg(7);
    let mut theta = vec![0.0; n];
    for _ in 0..queries {
        let q = DVector::from_iterator(n, (0..n).map(|i| lo[i] + (hi[i] - lo[i]) * rng.next()));
        let t = fkin_space(&m, &s, &q).unwrap();
        let r = solver.solve(&t, &guess, &mut theta).unwrap();
        assert!(r.success, "not solved: {r:?}");
        for i in 0..n {
            assert!(
                theta[i] >= lo[i] && theta[i] <= hi[i],
                "theta[{i}] = {} outside",
                theta[i]
            );
        }
        let fk = fkin_space(&m, &s, &DVector::from_column_slice(&theta)).unwrap();
        let e = error(&t, &fk);
        assert!(
            e.iter().all(|x| x.abs() <= 1e-5),
            "FK misses the target by {e:?}"
        );
    }
}

#[test]
fn ur5_random_targets_from_the_middle_of_the_limits() {
    smoke(ur5(), 200);
}

#[test]
fn panda_random_targets_from_the_middle_of_the_limits() {
    smoke(panda(), 200);
}

#[test]
fn same_seed_same_answer() {
    let (m, s, lo, hi) = panda();
    let q = DVector::from_vec(vec![2.0, -1.5, 2.5, -0.2, -2.5, 3.5, 1.0]);
    let t = fkin_space(&m, &s, &q).unwrap();
    let guess = vec![0.0, 0.0, 0.0, -1.5, 0.0, 1.8, 0.0];
    let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, capped(20_000)).unwrap();
    let (mut a, mut b) = (vec![0.0; 7], vec![0.0; 7]);
    let ra = solver.solve(&t, &guess, &mut a).unwrap();
    let rb = solver.solve(&t, &guess, &mut b).unwrap();
    assert!(ra.success);
    assert_eq!(ra, rb);
    assert_eq!(a, b);
}

#[test]
fn a_nearby_guess_gives_the_nearby_solution() {
    let (m, s, lo, hi) = ur5();
    let q = vec![0.4, -1.1, 1.3, -0.9, 1.2, 0.3];
    let t = fkin_space(&m, &s, &DVector::from_column_slice(&q)).unwrap();
    let guess: Vec<f64> = q
        .iter()
        .enumerate()
        .map(|(i, x)| x + 0.08 * if i % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, IkOptions::default()).unwrap();
    let mut theta = vec![0.0; 6];
    let r = solver.solve(&t, &guess, &mut theta).unwrap();
    assert!(r.success && r.restarts == 0, "{r:?}");
    for i in 0..6 {
        assert!(
            (theta[i] - q[i]).abs() < 1e-9,
            "theta = {theta:?}, q = {q:?}"
        );
    }
}

#[test]
fn body_form_solves_the_body_chain() {
    let (m, s, lo, hi) = ur5();
    // Blist = [Ad_{M⁻¹}] Slist (Eq. 4.16), from the crate's adjoint.
    let b6 = modern_robotics::adjoint(&modern_robotics::trans_inv(&m)) * &s;
    let blist = DMatrix::from_column_slice(6, 6, b6.as_slice());
    let q = DVector::from_vec(vec![1.0, -0.5, 2.0, 0.7, -1.2, 2.5]);
    let t = fkin_body(&m, &blist, &q).unwrap();
    let (theta, r) = modern_robotics::ikin_body_limited(
        &blist,
        &m,
        &t,
        &DVector::zeros(6),
        &lo,
        &hi,
        capped(20_000),
    )
    .unwrap();
    assert!(r.success);
    let e = error(&t, &fkin_body(&m, &blist, &theta).unwrap());
    assert!(e.iter().all(|x| x.abs() <= 1e-5), "{e:?}");
}

#[test]
fn a_turn_brings_the_answer_into_the_limits() {
    // One revolute joint about z carrying a point at x = 1; limits [0, 2π]. The target is
    // the rotation by −170°: the answer must be 190° (= −170° + 360°), not 0 or −170°. From
    // 0.1 rad the shorter way to the target crosses 0, so the iterate leaves the limits and
    // must be wrapped by a turn (not clamped at 0, which would need a restart).
    let m = Matrix4::new(
        1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    );
    let s = DMatrix::from_column_slice(6, 1, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    let want = -170.0f64.to_radians();
    let t = fkin_space(&m, &s, &DVector::from_vec(vec![want])).unwrap();
    let (theta, r) = ikin_space_limited(
        &s,
        &m,
        &t,
        &DVector::from_vec(vec![0.1]),
        &[0.0],
        &[2.0 * PI],
        capped(1000),
    )
    .unwrap();
    assert!(r.success && r.restarts == 0, "{r:?}");
    assert!(
        (theta[0] - (want + 2.0 * PI)).abs() < 1e-9,
        "theta = {}",
        theta[0]
    );
}

#[test]
fn unreachable_target_reports_failure_with_theta_in_the_limits() {
    let (m, s, lo, hi) = ur5();
    let mut t = Matrix4::identity();
    t[(0, 3)] = 3.0; // the UR5 reaches about 0.95 m
                     // With an iteration cap the search is deterministic; with a (short) time budget only
                     // the outcome is checked, not how far the search got (that depends on the machine).
    for (options, capped_run) in [
        (capped(3000), true),
        (
            IkOptions {
                max_time: Some(Duration::from_micros(200)),
                ..IkOptions::default()
            },
            false,
        ),
    ] {
        let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, options).unwrap();
        let mut theta = vec![f64::NAN; 6];
        let r = solver.solve(&t, &[0.0; 6], &mut theta).unwrap();
        assert!(!r.success);
        for i in 0..6 {
            assert!(theta[i] >= lo[i] && theta[i] <= hi[i]);
        }
        if !capped_run {
            continue;
        }
        assert!(r.restarts > 0 && r.iterations == 3000, "{r:?}");
        // The best θ found points the arm at the target: it is stretched along +x.
        let fk = fkin_space(&m, &s, &DVector::from_column_slice(&theta)).unwrap();
        assert!(fk[(0, 3)] > 0.8, "best reach {}", fk[(0, 3)]);
    }
}

#[test]
fn norm_tolerance_is_the_references_test() {
    let (m, s, lo, hi) = ur5();
    let q = DVector::from_vec(vec![0.3, -0.8, 1.0, 0.2, 0.9, -0.4]);
    let t = fkin_space(&m, &s, &q).unwrap();
    let opts = IkOptions {
        tolerance: IkTolerance::Norms {
            eomg: 1e-3,
            ev: 1e-4,
        },
        ..capped(20_000)
    };
    let (theta, r) = ikin_space_limited(&s, &m, &t, &DVector::zeros(6), &lo, &hi, opts).unwrap();
    assert!(r.success);
    let e = error(&t, &fkin_space(&m, &s, &theta).unwrap());
    assert!((e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt() <= 1e-3);
    assert!((e[3] * e[3] + e[4] * e[4] + e[5] * e[5]).sqrt() <= 1e-4);
}

#[test]
fn bad_input_is_an_error_and_writes_nothing() {
    let (m, s, lo, hi) = ur5();
    let ok = IkOptions::default();
    let cat = |r: modern_robotics::Result<IkSolver>| r.unwrap_err().category();
    let mut bad_lo = lo.clone();
    bad_lo[2] = 4.0;
    assert_eq!(
        cat(IkSolver::new(IkForm::Space, &m, &s, &bad_lo, &hi, ok)),
        "invalid_argument"
    );
    assert_eq!(
        cat(IkSolver::new(IkForm::Space, &m, &s, &lo[..5], &hi, ok)),
        "dimension_mismatch"
    );
    assert_eq!(
        cat(IkSolver::new(
            IkForm::Space,
            &m,
            &DMatrix::zeros(5, 6),
            &lo,
            &hi,
            ok
        )),
        "dimension_mismatch"
    );
    let none = IkOptions {
        max_time: None,
        max_iterations: None,
        ..ok
    };
    assert_eq!(
        cat(IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, none)),
        "invalid_argument"
    );
    let zero = IkOptions {
        tolerance: IkTolerance::Components(0.0),
        ..ok
    };
    assert_eq!(
        cat(IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, zero)),
        "invalid_argument"
    );

    let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, ok).unwrap();
    let t = fkin_space(&m, &s, &DVector::zeros(6)).unwrap();
    let mut theta = vec![7.0; 6];
    let mut nan_t = t;
    nan_t[(0, 3)] = f64::NAN;
    let mut scaled = t;
    scaled[(0, 0)] *= 1.01;
    let mut outside = vec![0.0; 6];
    outside[2] = 3.5;
    let mut nan_g = vec![0.0; 6];
    nan_g[0] = f64::NAN;
    for (target, guess, want) in [
        (nan_t, vec![0.0; 6], "invalid_argument"),
        (scaled, vec![0.0; 6], "invalid_argument"),
        (t, outside, "invalid_argument"),
        (t, nan_g, "invalid_argument"),
        (t, vec![0.0; 5], "dimension_mismatch"),
    ] {
        let e = solver.solve(&target, &guess, &mut theta).unwrap_err();
        assert_eq!(e.category(), want, "{e}");
        assert_eq!(theta, vec![7.0; 6], "an error wrote to theta");
    }
    assert_eq!(
        solver
            .solve(&t, &[0.0; 6], &mut theta[..5])
            .unwrap_err()
            .category(),
        "dimension_mismatch"
    );
}

#[test]
fn a_budget_in_seconds_is_a_duration_of_at_least_a_nanosecond() {
    use modern_robotics::ik_robust::ik_max_time_from_secs as budget;
    // Found by fuzz_robot_diff: 5e-324 s was "0 s" (an error) through the C ABI and a
    // budget in the C++ backend.
    assert_eq!(budget(5e-324), Some(Duration::from_nanos(1)));
    assert_eq!(budget(1e-10), Some(Duration::from_nanos(1)));
    assert_eq!(budget(0.005), Some(Duration::from_millis(5)));
    assert_eq!(budget(86_400.0), Some(Duration::from_secs(86_400)));
    for bad in [
        0.0,
        -0.0,
        -1.0,
        86_400.000_001,
        f64::NAN,
        f64::INFINITY,
        1e19,
        1e300,
    ] {
        assert_eq!(budget(bad), None, "{bad}");
    }
}

#[test]
fn a_target_whose_error_overflows_returns_the_guess_within_the_limits() {
    // Found by fuzz_robot: M and the target 2e308 apart (both finite), so every pose's error
    // overflows and its cost is +∞. No pose beats the first, which must still be the answer:
    // θ stays within the limits (here pinned at 0.9375) instead of the solver's stale buffer.
    let mut m = Matrix4::identity();
    m[(0, 3)] = 1e308;
    let mut t = Matrix4::identity();
    t[(0, 3)] = -1e308;
    let s = DMatrix::from_column_slice(6, 1, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    let mut solver =
        IkSolver::new(IkForm::Space, &m, &s, &[0.9375], &[0.9375], capped(50)).unwrap();
    let mut theta = vec![5.0];
    let r = solver.solve(&t, &[0.9375], &mut theta).unwrap();
    assert!(!r.success);
    assert_eq!(theta, vec![0.9375], "{r:?}");
}

#[test]
fn an_axis_whose_v_over_omega_overflows_is_solved_like_a_prismatic_one() {
    // Joint 2 is (0, 0, 1e-310, 1, 0, 0): ‖ω‖ is subnormal, so v/‖ω‖ overflows, and its
    // exponential is (far below the tolerance) a slide along x. The target comes from the
    // crate's FKinSpace, which the fixtures pin to the reference for such axes.
    let m = Matrix4::new(
        1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0, 1.0,
    );
    let s = DMatrix::from_column_slice(
        6,
        3,
        &[
            0.0, 0.0, 1.0, 0.0, 0.0, 0.0, // revolute about z through the origin
            0.0, 0.0, 1e-310, 1.0, 0.0, 0.0, // v/‖ω‖ overflows: a slide along x
            0.0, 0.0, 1.0, 0.0, -1.0, 0.0, // revolute about z through (1, 0, 0)
        ],
    );
    let (lo, hi) = ([-PI, -1.0, -PI], [PI, 1.0, PI]);
    let q = DVector::from_vec(vec![0.4, 0.25, -0.3]);
    let t = fkin_space(&m, &s, &q).unwrap();
    assert!(t.iter().all(|x| x.is_finite()), "{t}");
    let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, capped(20_000)).unwrap();
    let mut theta = vec![0.0; 3];
    let r = solver.solve(&t, &[0.0, 0.0, 0.0], &mut theta).unwrap();
    assert!(r.success, "not solved: {r:?}");
    let back = fkin_space(&m, &s, &DVector::from_column_slice(&theta)).unwrap();
    assert!((back - t).abs().max() < 1e-5, "{theta:?}");
}

#[test]
fn a_time_budget_is_none_or_seconds_in_zero_to_one_day() {
    let (m, s, lo, hi) = ur5();
    let with = |max_time: Option<Duration>, max_iterations: Option<usize>| IkOptions {
        max_time,
        max_iterations,
        ..IkOptions::default()
    };
    let day = Duration::from_secs(86_400);
    for bad in [
        with(Some(Duration::ZERO), Some(10)),
        with(Some(day + Duration::from_nanos(1)), Some(10)),
        with(Some(Duration::from_secs(u64::MAX)), None),
        with(Some(Duration::MAX), Some(10)),
        with(None, Some(0)),
        with(Some(Duration::from_millis(5)), Some(0)),
    ] {
        let e = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, bad).unwrap_err();
        assert_eq!(e.category(), "invalid_argument", "{bad:?}: {e}");
        let mut ok = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, capped(10)).unwrap();
        let e = ok.set_options(bad).unwrap_err();
        assert_eq!(e.category(), "invalid_argument", "{bad:?}: {e}");
        assert_eq!(
            ok.options(),
            &capped(10),
            "a refused set_options changed the options"
        );
    }
    let e = IkSolver::new(
        IkForm::Space,
        &m,
        &s,
        &lo,
        &hi,
        with(Some(Duration::ZERO), None),
    )
    .unwrap_err();
    assert!(e.to_string().contains("use None for no limit"), "{e}");
    let e = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, with(None, Some(0))).unwrap_err();
    assert!(e.to_string().contains("use None for no cap"), "{e}");
    // One day exactly is a budget; with an iteration cap it iterates and solves an easy
    // target (a deadline computed without overflow, not one already past).
    let mut solver = IkSolver::new(
        IkForm::Space,
        &m,
        &s,
        &lo,
        &hi,
        with(Some(day), Some(20_000)),
    )
    .unwrap();
    let q = DVector::from_vec(vec![0.3, -0.5, 0.7, 0.2, -0.4, 0.1]);
    let t = fkin_space(&m, &s, &q).unwrap();
    let mut theta = vec![0.0; 6];
    let r = solver.solve(&t, &[0.0; 6], &mut theta).unwrap();
    assert!(r.success && r.iterations > 0, "{r:?}");
}

#[test]
fn a_solve_can_be_stopped_from_outside_and_is_unchanged_when_not_stopped() {
    let (m, s, lo, hi) = panda();
    let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, capped(3000)).unwrap();
    let guess: Vec<f64> = lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect();
    let q = DVector::from_vec(vec![0.3, -0.5, 0.7, -1.2, -0.4, 1.1, 0.2]);
    let t = fkin_space(&m, &s, &q).unwrap();
    let mut far = Matrix4::identity();
    far[(0, 3)] = 5.0;
    for target in [t, far] {
        let mut a = vec![0.0; 7];
        let mut b = vec![0.0; 7];
        let plain = solver.solve(&target, &guess, &mut a).unwrap();
        let polls = std::cell::Cell::new(0usize);
        let never = || {
            polls.set(polls.get() + 1);
            false
        };
        let with = solver
            .solve_interruptible(&target, &guess, &mut b, &never)
            .unwrap()
            .expect("not stopped");
        assert_eq!(plain, with);
        assert_eq!(a, b);
        if !plain.success {
            assert!(polls.get() > 10, "polled {} times", polls.get());
        }
    }
    // Stopped: nothing is written and the call ends early.
    let mut theta = vec![7.0; 7];
    let calls = std::cell::Cell::new(0usize);
    let soon = || {
        calls.set(calls.get() + 1);
        calls.get() > 3
    };
    let r = solver
        .solve_interruptible(&far, &guess, &mut theta, &soon)
        .unwrap();
    assert!(r.is_none());
    assert_eq!(theta, vec![7.0; 7]);
    assert_eq!(calls.get(), 4);
    // The checks come first: an invalid call is an error even when stopped.
    let e = solver
        .solve_interruptible(&far, &guess[..3], &mut theta, &|| true)
        .unwrap_err();
    assert_eq!(e.category(), "dimension_mismatch");
}
