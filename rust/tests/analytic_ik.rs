//! The Paden–Kahan subproblems and the analytic IK solver (docs/SPEC.md §11): exact,
//! multiple, continuum and least-squares subproblem cases, every solution on named arms
//! (UR5, a PUMA-type and a KUKA-type arm) and on random chains built in each family (space
//! and body form), singular and unreachable targets, limits, ordering, every error, and the
//! numerical solver's analytic seeds.

use modern_robotics::{
    fkin_body, fkin_space, ikin_analytic, matrix_exp3, subproblem1, subproblem2, subproblem3,
    subproblem4, vec_to_so3, AnalyticIkOptions, AnalyticIkQuery, AnalyticIkSolution,
    AnalyticIkSolver, IkFamily, IkForm, IkOptions, IkSolver,
};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Vector3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::f64::consts::PI;

mod common;
use common::ur5::{ur5, UR5_LENGTHS};

type V3 = Vector3<f64>;

fn v(x: f64, y: f64, z: f64) -> V3 {
    V3::new(x, y, z)
}

/// SplitMix64, so the tests need no extra crate.
struct Rng(u64);
impl Rng {
    fn u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * ((self.u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn vec(&mut self, r: f64) -> V3 {
        v(
            self.uniform(-r, r),
            self.uniform(-r, r),
            self.uniform(-r, r),
        )
    }
    fn unit(&mut self) -> V3 {
        loop {
            let x = self.vec(1.0);
            if x.norm() > 0.2 && x.norm() < 1.0 {
                return x.normalize();
            }
        }
    }
    fn rotation(&mut self) -> Matrix3<f64> {
        let w = self.vec(PI);
        matrix_exp3(&vec_to_so3(&w))
    }
    fn theta(&mut self) -> [f64; 6] {
        let mut t = [0.0; 6];
        for x in &mut t {
            *x = self.uniform(-PI, PI);
        }
        t
    }
}

/// A chain from its axes `(ω, q)` at home: `Sᵢ = (ω, −ω × q)` (Eq. 3.71 with h = 0).
fn slist(axes: &[(V3, V3)]) -> DMatrix<f64> {
    let mut s = DMatrix::zeros(6, axes.len());
    for (i, (w, q)) in axes.iter().enumerate() {
        let vv = -w.cross(q);
        for k in 0..3 {
            s[(k, i)] = w[k];
            s[(k + 3, i)] = vv[k];
        }
    }
    s
}

fn pose(r: &Matrix3<f64>, p: &V3) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    t.fixed_view_mut::<3, 1>(0, 3).copy_from(p);
    t
}

/// The UR5 built from its axes: the same chain (a check of the construction helper).
fn ur5_axes() -> (Matrix4<f64>, DMatrix<f64>) {
    let (w1, _, l1, l2, h1, h2) = UR5_LENGTHS;
    let y = v(0.0, 1.0, 0.0);
    let axes = [
        (v(0.0, 0.0, 1.0), v(0.0, 0.0, 0.0)),
        (y, v(0.0, 0.0, h1)),
        (y, v(l1, 0.0, h1)),
        (y, v(l1 + l2, 0.0, h1)),
        (v(0.0, 0.0, -1.0), v(l1 + l2, w1, 0.0)),
        (y, v(l1 + l2, 0.0, h1 - h2)),
    ];
    (ur5().0, slist(&axes))
}

/// A PUMA-type arm: joints 1–2 (z, y) meet at the origin, joint 3 is `elbow` (ω, q), a
/// spherical wrist (x, y, x) at `pw`, the tool `tool` further along x.
fn puma_type(elbow: (V3, V3), pw: V3, tool: f64) -> (Matrix4<f64>, DMatrix<f64>) {
    let (x, y, z) = (v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0));
    let o = V3::zeros();
    let axes = [(z, o), (y, o), elbow, (x, pw), (y, pw), (x, pw)];
    let m = pose(&Matrix3::identity(), &(pw + v(tool, 0.0, 0.0)));
    (m, slist(&axes))
}

/// A PUMA-type arm: axes 1–2 intersect at the shoulder, 2 ∥ 3, a spherical wrist.
fn puma() -> (Matrix4<f64>, DMatrix<f64>) {
    let (a2, d3, a3, d4) = (0.4318, 0.15, 0.0203, 0.4318);
    let elbow = (v(0.0, 1.0, 0.0), v(a2, 0.0, 0.0));
    puma_type(elbow, v(a2 + d4, d3, -a3), 0.0563)
}

/// A PUMA-type arm whose elbow is twisted (axis 3 not parallel to 2): only the
/// two-intersecting family covers it.
fn twisted_puma() -> (Matrix4<f64>, DMatrix<f64>) {
    let elbow = (v(0.0, 0.5f64.sqrt(), 0.5f64.sqrt()), v(0.43, 0.0, 0.0));
    puma_type(elbow, v(0.8, 0.15, 0.1), 0.1)
}

/// A KUKA-type arm: an offset shoulder (1 and 2 skew), 2 ∥ 3, a spherical wrist.
fn kuka() -> (Matrix4<f64>, DMatrix<f64>) {
    let (a1, d1, a2, a3, d4) = (0.35, 0.675, 1.15, 0.041, 1.2);
    let (z, y, x) = (v(0.0, 0.0, 1.0), v(0.0, 1.0, 0.0), v(1.0, 0.0, 0.0));
    let pw = v(a1 + d4, 0.0, d1 + a2 - a3);
    let axes = [
        (-z, v(0.0, 0.0, 0.0)),
        (y, v(a1, 0.0, d1)),
        (y, v(a1, 0.0, d1 + a2)),
        (-x, pw),
        (y, pw),
        (-x, pw),
    ];
    let r = matrix_exp3(&vec_to_so3(&v(0.0, PI / 2.0, 0.0)));
    let m = pose(&r, &(pw + v(0.215, 0.0, 0.0)));
    (m, slist(&axes))
}

/// A random chain of a family, by construction (random directions, points and M).
fn random_chain(rng: &mut Rng, family: IkFamily) -> (Matrix4<f64>, DMatrix<f64>) {
    let sign = |rng: &mut Rng| if rng.u64() & 1 == 0 { 1.0 } else { -1.0 };
    let axes: Vec<(V3, V3)> = match family {
        IkFamily::SphericalWristTwoParallel => {
            let h = rng.unit();
            let pw = rng.vec(1.0);
            vec![
                (rng.unit(), rng.vec(0.5)),
                (h, rng.vec(0.5)),
                (h * sign(rng), rng.vec(1.0)),
                (rng.unit(), pw),
                (rng.unit(), pw),
                (rng.unit(), pw),
            ]
        }
        IkFamily::SphericalWristTwoIntersecting => {
            let p12 = rng.vec(0.3);
            let pw = rng.vec(1.0);
            vec![
                (rng.unit(), p12),
                (rng.unit(), p12),
                (rng.unit(), rng.vec(0.8)),
                (rng.unit(), pw),
                (rng.unit(), pw),
                (rng.unit(), pw),
            ]
        }
        IkFamily::ThreeParallelTwoIntersecting => {
            let h = rng.unit();
            let p56 = rng.vec(1.0);
            vec![
                (rng.unit(), rng.vec(0.3)),
                (h, rng.vec(0.5)),
                (h * sign(rng), rng.vec(0.8)),
                (h * sign(rng), rng.vec(1.0)),
                (rng.unit(), p56),
                (rng.unit(), p56),
            ]
        }
    };
    // Scale one screw's ω (joint value = angle/‖ω‖ must still hold).
    let mut s = slist(&axes);
    let k = (rng.u64() % 6) as usize;
    let f = rng.uniform(0.5, 2.0);
    for r in 0..6 {
        s[(r, k)] *= f;
    }
    let m = pose(&rng.rotation(), &rng.vec(1.0));
    (m, s)
}

fn fk(form: IkForm, m: &Matrix4<f64>, s: &DMatrix<f64>, theta: &[f64]) -> Matrix4<f64> {
    let t = DVector::from_row_slice(theta);
    match form {
        IkForm::Space => fkin_space(m, s, &t).unwrap(),
        IkForm::Body => fkin_body(m, s, &t).unwrap(),
    }
}

fn unbounded() -> ([f64; 6], [f64; 6]) {
    ([f64::NEG_INFINITY; 6], [f64::INFINITY; 6])
}

fn solver(form: IkForm, m: &Matrix4<f64>, s: &DMatrix<f64>) -> AnalyticIkSolver {
    let (lo, hi) = unbounded();
    solver_within(form, m, s, &lo, &hi)
}

/// The solver of `(m, s)` with the limits `lo ≤ θ ≤ hi` and the default options.
fn solver_within(
    form: IkForm,
    m: &Matrix4<f64>,
    s: &DMatrix<f64>,
    lo: &[f64],
    hi: &[f64],
) -> AnalyticIkSolver {
    AnalyticIkSolver::new(form, m, s, lo, hi, AnalyticIkOptions::default()).unwrap()
}

/// Joint `i`'s turn, `2π/‖ωᵢ‖`.
fn turns(form: IkForm, m: &Matrix4<f64>, s: &DMatrix<f64>) -> [f64; 6] {
    let _ = (form, m);
    let mut t = [0.0; 6];
    for (i, x) in t.iter_mut().enumerate() {
        *x = 2.0 * PI / s.fixed_view::<3, 1>(0, i).norm();
    }
    t
}

fn same_mod(a: &[f64; 6], b: &[f64; 6], turn: &[f64; 6], tol: f64) -> bool {
    (0..6).all(|i| {
        let d = a[i] - b[i];
        (d - turn[i] * (d / turn[i]).round()).abs() <= tol
    })
}

/// The checks of every solve: exact solutions satisfy FK within 1e-9, no two solutions
/// agree modulo turns, at most 8. Returns how many are exact and whether `theta` is among
/// them.
#[track_caller]
fn check(
    form: IkForm,
    m: &Matrix4<f64>,
    s: &DMatrix<f64>,
    t: &Matrix4<f64>,
    sols: &[AnalyticIkSolution],
    theta: &[f64; 6],
) -> (usize, bool) {
    assert!(
        !sols.is_empty() && sols.len() <= 8,
        "{} solutions",
        sols.len()
    );
    let turn = turns(form, m, s);
    let mut exact = 0;
    let mut found = false;
    for (k, sol) in sols.iter().enumerate() {
        let back = fk(form, m, s, &sol.theta);
        let d = (back - t).amax();
        if sol.exact {
            assert!(
                d <= 1e-9,
                "exact solution {k} {:?} is off by {d:e}",
                sol.theta
            );
            exact += 1;
            found |= same_mod(&sol.theta, theta, &turn, 1e-6);
        }
        for other in &sols[..k] {
            assert!(
                !same_mod(&sol.theta, &other.theta, &turn, 1e-9),
                "duplicate"
            );
        }
    }
    (exact, found)
}

// ---------------------------------------------------------------------------------------
// Subproblems

fn rot_about(w: &V3, q: &V3, t: f64, p: &V3) -> V3 {
    let w = w.normalize();
    q + matrix_exp3(&vec_to_so3(&(w * t))) * (p - q)
}

#[test]
fn subproblem1_exact_and_least_squares() {
    let mut rng = Rng(1);
    for _ in 0..50 {
        let (w, q, p) = (rng.vec(1.0), rng.vec(1.0), rng.vec(1.0));
        let t = rng.uniform(-PI, PI);
        let target = rot_about(&w, &q, t, &p);
        let sol = subproblem1(&w, &q, &p, &target).unwrap();
        assert_eq!(sol.len(), 1);
        assert!(sol.is_exact() && !sol.is_continuum() && !sol.is_empty());
        assert!(
            (sol.angles()[0] - t).abs() < 1e-9,
            "{} vs {t}",
            sol.angles()[0]
        );
    }
    // Least squares: a target off the circle; the answer minimises the distance.
    let (w, q, p, target) = (
        v(0.0, 0.0, 1.0),
        v(0.1, 0.0, 0.0),
        v(1.0, 0.0, 0.3),
        v(-0.5, 0.7, 1.0),
    );
    let sol = subproblem1(&w, &q, &p, &target).unwrap();
    assert!(!sol.is_exact());
    let best = (rot_about(&w, &q, sol.angles()[0], &p) - target).norm();
    for k in 0..3600 {
        let th = -PI + k as f64 * 2.0 * PI / 3600.0;
        assert!(best <= (rot_about(&w, &q, th, &p) - target).norm() + 1e-12);
    }
    // π, not −π.
    let sol = subproblem1(&w, &V3::zeros(), &v(1.0, 0.0, 0.0), &v(-1.0, 0.0, 0.0)).unwrap();
    assert_eq!(sol.angles()[0], PI);
}

#[test]
fn subproblem1_continuum() {
    let w = v(0.0, 0.0, 2.0);
    // p on the axis.
    let sol = subproblem1(&w, &V3::zeros(), &v(0.0, 0.0, 1.0), &v(0.0, 0.0, 1.0)).unwrap();
    assert!(sol.is_continuum() && sol.is_exact());
    assert_eq!(sol.angles(), &[0.0]);
    // The target on the axis but p not: a continuum of least-squares answers.
    let sol = subproblem1(&w, &V3::zeros(), &v(1.0, 0.0, 0.0), &v(0.0, 0.0, 1.0)).unwrap();
    assert!(sol.is_continuum() && !sol.is_exact());
}

#[test]
fn subproblem2_cases() {
    let mut rng = Rng(2);
    for _ in 0..50 {
        let (w1, w2, q, p) = (rng.unit(), rng.unit(), rng.vec(1.0), rng.vec(1.0));
        let (t1, t2) = (rng.uniform(-PI, PI), rng.uniform(-PI, PI));
        let target = rot_about(&w1, &q, t1, &rot_about(&w2, &q, t2, &p));
        let sol = subproblem2(&w1, &w2, &q, &p, &target).unwrap();
        assert!(sol.is_exact() && !sol.is_continuum());
        assert!(!sol.is_empty() && sol.len() <= 2);
        let mut found = false;
        for &[a, b] in sol.pairs() {
            let got = rot_about(&w1, &q, a, &rot_about(&w2, &q, b, &p));
            assert!((got - target).norm() < 1e-9);
            found |= (a - t1).abs() < 1e-7 && (b - t2).abs() < 1e-7;
        }
        assert!(found);
    }
    let (z, y, o) = (v(0.0, 0.0, 1.0), v(0.0, 1.0, 0.0), V3::zeros());
    // Two pairs: x onto y through the intermediate points ±x.
    let sol = subproblem2(&z, &y, &o, &v(1.0, 0.0, 0.0), &v(0.0, 1.0, 0.0)).unwrap();
    assert_eq!(sol.len(), 2);
    // One pair (a double root): x onto z needs θ₂ = −π/2, and then z is on axis 1: a
    // continuum in θ₁.
    let sol = subproblem2(&z, &y, &o, &v(1.0, 0.0, 0.0), &v(0.0, 0.0, 1.0)).unwrap();
    assert_eq!(sol.len(), 1);
    assert!(sol.is_continuum() && sol.is_exact());
    assert!((sol.pairs()[0][1] + PI / 2.0).abs() < 1e-12);
    // No exact pair: the target farther from q than p is (least squares, one pair).
    let sol = subproblem2(&z, &y, &o, &v(1.0, 0.0, 0.0), &v(0.0, 2.0, 0.0)).unwrap();
    assert!(!sol.is_exact() && !sol.is_empty());
    // Unreachable at the right distance: p = x can only reach points with |y|... rotations
    // about z then y keep ‖·‖; a target at the same distance is always reachable for
    // orthogonal axes, so use 45°-apart axes and a target near axis 1's pole.
    let w2 = v(0.0, 1.0, 1.0);
    let sol = subproblem2(&z, &w2, &o, &v(0.0, 0.0, 1.0), &v(0.0, 0.0, -1.0)).unwrap();
    assert!(!sol.is_exact());
    assert_eq!(sol.len(), 1);
}

#[test]
fn subproblem3_cases() {
    let (z, o) = (v(0.0, 0.0, 1.0), V3::zeros());
    let p = v(1.0, 0.0, 0.0);
    // Two: the unit circle and a sphere of radius 1 around (1, 0, 0).
    let sol = subproblem3(&z, &o, &p, &p, 1.0).unwrap();
    assert_eq!(sol.len(), 2);
    assert!(sol.is_exact());
    let mut a = sol.angles().to_vec();
    a.sort_by(f64::total_cmp);
    assert!((a[0] + PI / 3.0).abs() < 1e-12 && (a[1] - PI / 3.0).abs() < 1e-12);
    // One (tangent): δ = 2 reaches only θ = π.
    let sol = subproblem3(&z, &o, &p, &p, 2.0).unwrap();
    assert_eq!(sol.len(), 1);
    assert!(sol.is_exact());
    assert!((sol.angles()[0] - PI).abs() < 1e-6);
    // None: δ = 3 (least squares: the farthest point, θ = π); δ = 0 on the circle's
    // other point is exact; a target off the plane with too small a δ.
    let sol = subproblem3(&z, &o, &p, &p, 3.0).unwrap();
    assert!(!sol.is_exact());
    assert_eq!(sol.len(), 1);
    assert!((sol.angles()[0] - PI).abs() < 1e-12);
    let target = v(0.3, -0.4, 0.5);
    let delta = 0.1;
    let sol = subproblem3(&z, &o, &p, &target, delta).unwrap();
    assert!(!sol.is_exact());
    let best = ((rot_about(&z, &o, sol.angles()[0], &p) - target).norm() - delta).abs();
    for k in 0..3600 {
        let th = -PI + k as f64 * 2.0 * PI / 3600.0;
        let r = ((rot_about(&z, &o, th, &p) - target).norm() - delta).abs();
        assert!(best <= r + 1e-12);
    }
    // Random exact cases.
    let mut rng = Rng(3);
    for _ in 0..50 {
        let (w, q, p, target) = (rng.vec(1.0), rng.vec(1.0), rng.vec(1.0), rng.vec(1.0));
        let t = rng.uniform(-PI, PI);
        let delta = (rot_about(&w, &q, t, &p) - target).norm();
        let sol = subproblem3(&w, &q, &p, &target, delta).unwrap();
        assert!(sol.is_exact());
        assert!(sol.angles().iter().any(|a| (a - t).abs() < 1e-6));
    }
    // Continuum: the target at q, δ = ‖p − q‖.
    let sol = subproblem3(&z, &o, &p, &o, 1.0).unwrap();
    assert!(sol.is_continuum() && sol.is_exact());
    let sol = subproblem3(&z, &o, &p, &o, 0.5).unwrap();
    assert!(sol.is_continuum() && !sol.is_exact());
}

#[test]
fn subproblem4_cases() {
    let (z, o) = (v(0.0, 0.0, 1.0), V3::zeros());
    let (x, y) = (v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0));
    // Two: x about z on the plane y = 0.5.
    let sol = subproblem4(&z, &o, &y, &x, 0.5).unwrap();
    assert_eq!(sol.len(), 2);
    assert!(sol.is_exact());
    // φ + acos c first, then φ − acos c (φ = π/2, acos c = π/3).
    assert!((sol.angles()[0] - 5.0 * PI / 6.0).abs() < 1e-12);
    assert!((sol.angles()[1] - PI / 6.0).abs() < 1e-12);
    // One (tangent) and the two least-squares sides.
    let sol = subproblem4(&z, &o, &(y * 3.0), &x, 1.0).unwrap();
    assert_eq!(sol.len(), 1);
    assert!(sol.is_exact());
    let sol = subproblem4(&z, &o, &y, &x, 2.0).unwrap();
    assert!(!sol.is_exact());
    assert!((sol.angles()[0] - PI / 2.0).abs() < 1e-12);
    let sol = subproblem4(&z, &o, &y, &x, -2.0).unwrap();
    assert!(!sol.is_exact());
    assert!((sol.angles()[0] + PI / 2.0).abs() < 1e-12);
    // A least-squares answer minimises |hᵀRot p − d| against a fine scan.
    let (w, q, h, p, d) = (
        v(0.2, 0.3, 1.0),
        v(0.1, 0.2, 0.0),
        v(1.0, 1.0, 0.2),
        v(1.0, 0.5, 0.3),
        3.0,
    );
    let sol = subproblem4(&w, &q, &h, &p, d).unwrap();
    assert!(!sol.is_exact());
    let hn = h.normalize();
    let best = (hn.dot(&rot_about(&w, &q, sol.angles()[0], &p)) - d).abs();
    for k in 0..3600 {
        let th = -PI + k as f64 * 2.0 * PI / 3600.0;
        assert!(best <= (hn.dot(&rot_about(&w, &q, th, &p)) - d).abs() + 1e-12);
    }
    // Continuum: h along the axis (hᵀ Rot p does not depend on θ).
    let sol = subproblem4(&z, &o, &z, &x, 0.0).unwrap();
    assert!(sol.is_continuum() && sol.is_exact());
    let sol = subproblem4(&z, &o, &z, &x, 1.0).unwrap();
    assert!(sol.is_continuum() && !sol.is_exact());
}

#[test]
fn subproblem_errors() {
    let (z, o, x) = (v(0.0, 0.0, 1.0), V3::zeros(), v(1.0, 0.0, 0.0));
    let nan = v(f64::NAN, 0.0, 0.0);
    let inf = v(0.0, f64::INFINITY, 0.0);
    let cat = |e: modern_robotics::Error, f: &str| {
        assert_eq!(e.category(), "invalid_argument");
        assert_eq!(e.function(), f);
    };
    cat(subproblem1(&o, &o, &x, &x).unwrap_err(), "Subproblem1");
    cat(subproblem1(&z, &nan, &x, &x).unwrap_err(), "Subproblem1");
    cat(subproblem1(&z, &o, &inf, &x).unwrap_err(), "Subproblem1");
    cat(subproblem2(&z, &z, &o, &x, &x).unwrap_err(), "Subproblem2");
    cat(
        subproblem2(&z, &(-z * 2.0), &o, &x, &x).unwrap_err(),
        "Subproblem2",
    );
    cat(subproblem2(&o, &z, &o, &x, &x).unwrap_err(), "Subproblem2");
    cat(
        subproblem2(&x, &z, &o, &x, &nan).unwrap_err(),
        "Subproblem2",
    );
    cat(
        subproblem3(&z, &o, &x, &x, -1.0).unwrap_err(),
        "Subproblem3",
    );
    cat(
        subproblem3(&z, &o, &x, &x, f64::NAN).unwrap_err(),
        "Subproblem3",
    );
    cat(subproblem3(&o, &o, &x, &x, 1.0).unwrap_err(), "Subproblem3");
    cat(subproblem4(&z, &o, &o, &x, 1.0).unwrap_err(), "Subproblem4");
    cat(
        subproblem4(&z, &o, &x, &x, f64::INFINITY).unwrap_err(),
        "Subproblem4",
    );
    cat(
        subproblem4(&inf, &o, &x, &x, 1.0).unwrap_err(),
        "Subproblem4",
    );
}

// ---------------------------------------------------------------------------------------
// The solver on named arms

/// Random poses of an arm: every exact solution satisfies FK, the original is among them;
/// returns the counts of exact solutions.
fn sweep(form: IkForm, m: &Matrix4<f64>, s: &DMatrix<f64>, seed: u64, n: usize) -> Vec<usize> {
    let ik = solver(form, m, s);
    let mut rng = Rng(seed);
    let mut counts = Vec::new();
    for _ in 0..n {
        let theta = rng.theta();
        let t = fk(form, m, s, &theta);
        let sols = ik.solve(&t, &AnalyticIkQuery::default()).unwrap();
        let (exact, found) = check(form, m, s, &t, &sols, &theta);
        assert!(found, "θ = {theta:?} not among {sols:?}");
        assert!(sols.iter().all(|s| s.within_limits));
        counts.push(exact);
    }
    counts
}

#[test]
fn ur5_every_solution() {
    let (m, s) = ur5();
    let (m2, s2) = ur5_axes();
    assert!((m - m2).amax() < 1e-15 && (&s - &s2).amax() < 1e-15);
    let ik = solver(IkForm::Space, &m, &s);
    assert_eq!(ik.family(), IkFamily::ThreeParallelTwoIntersecting);
    assert_eq!(ik.family().name(), "three_parallel_two_intersecting");
    assert_eq!(ik.dof(), 6);
    let counts = sweep(IkForm::Space, &m, &s, 10, 200);
    // Generic poses of the UR5 have 8 solutions.
    let eight = counts.iter().filter(|&&c| c == 8).count();
    assert!(eight >= 150, "{eight} of 200 poses with 8 solutions");
    // A hand-picked generic pose: exactly 8, all exact, none continuum.
    let theta = [0.3, -1.1, 1.4, -0.5, 0.9, 0.2];
    let t = fk(IkForm::Space, &m, &s, &theta);
    let sols = ik.solve(&t, &AnalyticIkQuery::default()).unwrap();
    assert_eq!(sols.len(), 8);
    assert!(sols.iter().all(|s| s.exact && !s.continuum));
    // Body form: the same arm given by Blist.
    let blist = body_of(&m, &s);
    let ikb = solver(IkForm::Body, &m, &blist);
    assert_eq!(ikb.family(), IkFamily::ThreeParallelTwoIntersecting);
    sweep(IkForm::Body, &m, &blist, 11, 50);
    // One-shot.
    let sols = ikin_analytic(&s, &m, &t).unwrap();
    assert_eq!(sols.len(), 8);
}

/// `Blist = [Ad_{M⁻¹}] Slist`.
fn body_of(m: &Matrix4<f64>, s: &DMatrix<f64>) -> DMatrix<f64> {
    let ad = modern_robotics::adjoint(&modern_robotics::trans_inv(m));
    let mut b = DMatrix::zeros(6, s.ncols());
    for i in 0..s.ncols() {
        let col = ad * s.fixed_view::<6, 1>(0, i);
        b.set_column(i, &col);
    }
    b
}

#[test]
fn puma_kuka_and_twisted_elbow() {
    for (arm, family, seed) in [
        (puma(), IkFamily::SphericalWristTwoParallel, 20),
        (kuka(), IkFamily::SphericalWristTwoParallel, 21),
        (twisted_puma(), IkFamily::SphericalWristTwoIntersecting, 22),
    ] {
        let (m, s) = arm;
        let ik = solver(IkForm::Space, &m, &s);
        assert_eq!(ik.family(), family);
        let counts = sweep(IkForm::Space, &m, &s, seed, 100);
        let eight = counts.iter().filter(|&&c| c == 8).count();
        if family == IkFamily::SphericalWristTwoParallel {
            assert!(
                eight >= 40,
                "{family:?}: {eight} of 100 poses with 8 solutions"
            );
        }
        let blist = body_of(&m, &s);
        sweep(IkForm::Body, &m, &blist, seed + 100, 30);
    }
    // A generic KUKA pose: 8 exact solutions.
    let (m, s) = kuka();
    let theta = [0.4, -0.2, 1.0, 0.8, 0.7, -1.2];
    let t = fk(IkForm::Space, &m, &s, &theta);
    let sols = solver(IkForm::Space, &m, &s)
        .solve(&t, &AnalyticIkQuery::default())
        .unwrap();
    assert_eq!(sols.len(), 8);
    assert!(sols.iter().all(|s| s.exact));
}

#[test]
fn random_chains_in_each_family() {
    let mut rng = Rng(30);
    for family in [
        IkFamily::SphericalWristTwoParallel,
        IkFamily::SphericalWristTwoIntersecting,
        IkFamily::ThreeParallelTwoIntersecting,
    ] {
        for c in 0..20 {
            let (m, s) = random_chain(&mut rng, family);
            let form = if c % 2 == 0 {
                IkForm::Space
            } else {
                IkForm::Body
            };
            let s = if form == IkForm::Body {
                body_of(&m, &s)
            } else {
                s
            };
            let ik = solver(form, &m, &s);
            assert_eq!(ik.family(), family);
            sweep(form, &m, &s, rng.u64(), 10);
        }
    }
}

#[test]
fn singular_poses_are_continua() {
    // UR5, θ₅ = 0: axes 6 and 2–4 parallel, θ₆ free.
    let (m, s) = ur5();
    let ik = solver(IkForm::Space, &m, &s);
    let theta = [0.3, -1.1, 1.4, -0.5, 0.0, 0.2];
    let (t, sols, exact, _) = solve_at(&ik, &m, &s, &theta, &AnalyticIkQuery::default());
    assert!(exact >= 1);
    assert!(sols.iter().any(|s| s.continuum && s.exact));
    // With a reference, the free angle is the reference's: the original comes back first.
    let sols = ik.solve(&t, &q_ref(&theta)).unwrap();
    assert_first_is_continuum_at(&sols, &theta);
    // A spherical wrist at θ₅ = 0 (axes 4 and 6 aligned).
    let (m, s) = kuka();
    let ik = solver(IkForm::Space, &m, &s);
    let theta = [0.4, 0.3, -0.6, 0.8, 0.0, -1.2];
    let (_, sols, _, _) = solve_at(&ik, &m, &s, &theta, &q_ref(&theta));
    assert_first_is_continuum_at(&sols, &theta);
}

#[test]
fn near_singular_poses() {
    // θ₅ within 1.4e-6 of 0 or π is where subproblem 4's double-root rule (|c| ≥ 1 − 1e-12)
    // returns the singular angle itself; the refinement then recovers the pose. The exact
    // flag is the KDL criterion (every component within 1e-9·s); the joint values of an
    // ill-conditioned pose may be off the original by far more (here up to ~1e-5).
    let mut rng = Rng(60);
    for (m, s) in [ur5(), kuka()] {
        let ik = solver(IkForm::Space, &m, &s);
        let turn = turns(IkForm::Space, &m, &s);
        for k in 0..120 {
            let mut theta = rng.theta();
            let tiny = [0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4][k % 6];
            theta[4] = if k % 2 == 0 { tiny } else { PI - tiny };
            let t = fk(IkForm::Space, &m, &s, &theta);
            let sols = ik.solve(&t, &q_ref(&theta)).unwrap();
            for sol in sols.iter().filter(|s| s.exact) {
                let e = modern_robotics::ik_error_twist(&t, &fk(IkForm::Space, &m, &s, &sol.theta));
                assert!(e.iter().all(|x| x.abs() <= 1e-9), "{e:?}");
            }
            assert!(sols[0].exact, "{theta:?}: {sols:?}");
            assert!(
                same_mod(&sols[0].theta, &theta, &turn, 1e-4),
                "{theta:?}: {:?}",
                sols[0]
            );
        }
    }
}

fn q_ref(theta: &[f64]) -> AnalyticIkQuery<'_> {
    AnalyticIkQuery {
        reference: Some(theta),
        within_limits_only: false,
    }
}

/// No reference, only the solutions within the limits.
const LIMITS_ONLY: AnalyticIkQuery<'static> = AnalyticIkQuery {
    reference: None,
    within_limits_only: true,
};

/// `ik`'s solutions at FK(`theta`) of the space chain `(m, s)` for `query`, with the checks
/// of [`check`]: (the target, the solutions, how many are exact, whether `theta` is among
/// them).
#[track_caller]
fn solve_at(
    ik: &AnalyticIkSolver,
    m: &Matrix4<f64>,
    s: &DMatrix<f64>,
    theta: &[f64; 6],
    query: &AnalyticIkQuery,
) -> (Matrix4<f64>, Vec<AnalyticIkSolution>, usize, bool) {
    let t = fk(IkForm::Space, m, s, theta);
    let sols = ik.solve(&t, query).unwrap();
    let (exact, found) = check(IkForm::Space, m, s, &t, &sols, theta);
    (t, sols, exact, found)
}

/// The first solution is an exact continuum's representative at `theta` (the reference's
/// free angle).
#[track_caller]
fn assert_first_is_continuum_at(sols: &[AnalyticIkSolution], theta: &[f64; 6]) {
    assert!(sols[0].continuum && sols[0].exact);
    let d: f64 = sols[0]
        .theta
        .iter()
        .zip(theta)
        .map(|(a, b)| (a - b).abs())
        .sum();
    assert!(d < 1e-6, "{:?}", sols[0].theta);
}

#[test]
fn unreachable_targets_give_least_squares_answers() {
    for (m, s) in [ur5(), kuka(), twisted_puma()] {
        let ik = solver(IkForm::Space, &m, &s);
        let mut far = Matrix4::identity();
        far[(0, 3)] = 5.0;
        let sols = ik.solve(&far, &AnalyticIkQuery::default()).unwrap();
        assert!(!sols.is_empty());
        assert!(sols.iter().all(|s| !s.exact), "{sols:?}");
    }
}

#[test]
fn limits_wrapping_filter_and_order() {
    let (m, s) = ur5();
    let theta = [0.3, -1.1, 1.4, -0.5, 0.9, 0.2];
    let t = fk(IkForm::Space, &m, &s, &theta);
    // Joint 1 in [0, 2π]: negative solutions move up a turn; joint 2 in [−π, 0] only.
    let mut lo = [-10.0; 6];
    let mut hi = [10.0; 6];
    lo[0] = 0.0;
    hi[0] = 2.0 * PI;
    lo[1] = -PI;
    hi[1] = 0.0;
    let ik = solver_within(IkForm::Space, &m, &s, &lo, &hi);
    assert_eq!(ik.lower(), &lo);
    assert_eq!(ik.upper(), &hi);
    let all = ik.solve(&t, &AnalyticIkQuery::default()).unwrap();
    assert_eq!(all.len(), 8);
    for sol in &all {
        assert!(sol.theta[0] >= 0.0 && sol.theta[0] <= 2.0 * PI);
        let inside = sol.theta[1] >= -PI && sol.theta[1] <= 0.0;
        assert_eq!(sol.within_limits, inside);
        // Without a reference each joint stays in (−π, π] where the limits allow it.
        for i in 2..6 {
            assert!(sol.theta[i] > -PI && sol.theta[i] <= PI);
        }
    }
    assert!(all.iter().any(|s| !s.within_limits));
    let kept = ik.solve(&t, &LIMITS_ONLY).unwrap();
    assert_eq!(kept.len(), all.iter().filter(|s| s.within_limits).count());
    assert!(kept.iter().all(|s| s.within_limits));
    // Wrapping by turns towards the reference: joint 3 can be θ or θ ± 2π.
    let mut reference = theta;
    reference[2] += 2.0 * PI;
    let sols = ik.solve(&t, &q_ref(&reference)).unwrap();
    assert!((sols[0].theta[2] - reference[2]).abs() < 1e-9);
    // Sorted by distance to the reference (stable).
    let dist = |x: &[f64; 6]| -> f64 {
        x.iter()
            .zip(&reference)
            .map(|(a, b)| (a - b) * (a - b))
            .sum()
    };
    for w in sols.windows(2) {
        assert!(dist(&w[0].theta) <= dist(&w[1].theta));
    }
    // A joint whose limits no turn reaches: within_limits false, the value unwrapped.
    let mut lo2 = [-10.0; 6];
    let mut hi2 = [10.0; 6];
    lo2[5] = 0.25;
    hi2[5] = 0.26;
    let ik2 = solver_within(IkForm::Space, &m, &s, &lo2, &hi2);
    let sols = ik2.solve(&t, &AnalyticIkQuery::default()).unwrap();
    assert!(sols.iter().all(|s| !s.within_limits));
    let none = ik2.solve(&t, &LIMITS_ONLY).unwrap();
    assert!(none.is_empty());
}

#[test]
fn solve_into_reuses_and_keeps_out_on_error() {
    let (m, s) = ur5();
    let ik = solver(IkForm::Space, &m, &s);
    let t = fk(IkForm::Space, &m, &s, &[0.3, -1.1, 1.4, -0.5, 0.9, 0.2]);
    let mut out = Vec::with_capacity(8);
    ik.solve_into(&t, &AnalyticIkQuery::default(), &mut out)
        .unwrap();
    assert_eq!(out.len(), 8);
    let saved = out.clone();
    let mut bad = t;
    bad[(0, 0)] = f64::NAN;
    assert!(ik
        .solve_into(&bad, &AnalyticIkQuery::default(), &mut out)
        .is_err());
    assert_eq!(out, saved);
}

#[test]
fn dedupe_at_a_stretched_elbow() {
    // θ₃ = 0 on the UR5: the elbow's two branches coincide.
    let (m, s) = ur5();
    let ik = solver(IkForm::Space, &m, &s);
    let theta = [0.3, -1.1, 0.0, -0.5, 0.9, 0.2];
    let (_, sols, _, found) = solve_at(&ik, &m, &s, &theta, &AnalyticIkQuery::default());
    assert!(found);
    assert!(sols.len() < 8, "{} solutions", sols.len());
}

#[test]
fn solver_errors() {
    let (m, s) = ur5();
    let (lo, hi) = unbounded();
    let o = AnalyticIkOptions::default();
    let new = |m: &Matrix4<f64>, s: &DMatrix<f64>, lo: &[f64], hi: &[f64], o| {
        AnalyticIkSolver::new(IkForm::Space, m, s, lo, hi, o).unwrap_err()
    };
    let is = |e: modern_robotics::Error, cat: &str| {
        assert_eq!(e.category(), cat, "{e}");
        assert_eq!(e.function(), "AnalyticIkSolver::new");
        e
    };
    is(
        new(&m, &DMatrix::zeros(5, 6), &lo, &hi, o),
        "dimension_mismatch",
    );
    is(new(&m, &s, &lo[..5], &hi, o), "dimension_mismatch");
    is(new(&m, &s, &lo, &hi[..5], o), "dimension_mismatch");
    let mut mn = m;
    mn[(0, 3)] = f64::NAN;
    is(new(&mn, &s, &lo, &hi, o), "invalid_argument");
    let mut sn = s.clone();
    sn[(4, 2)] = f64::INFINITY;
    is(new(&m, &sn, &lo, &hi, o), "invalid_argument");
    let mut l2 = lo;
    l2[3] = f64::NAN;
    is(new(&m, &s, &l2, &hi, o), "invalid_argument");
    is(new(&m, &s, &[1.0; 6], &[0.0; 6], o), "invalid_argument");
    is(new(&m, &s, &[f64::INFINITY; 6], &hi, o), "invalid_argument");
    is(
        new(&m, &s, &lo, &[f64::NEG_INFINITY; 6], o),
        "invalid_argument",
    );
    for tau in [0.0, -1e-6, 0.02, f64::NAN, f64::INFINITY] {
        let bad = AnalyticIkOptions {
            detection_tolerance: tau,
        };
        let e = is(new(&m, &s, &lo, &hi, bad), "invalid_argument");
        assert!(e.message().contains("detection_tolerance"));
    }
    // n ≠ 6.
    let s5 = s.columns(0, 5).into_owned();
    let e = is(new(&m, &s5, &lo[..5], &hi[..5], o), "invalid_argument");
    assert!(e.message().contains("5 joints"));
    // A prismatic joint and a joint with pitch.
    let mut sp = s.clone();
    for r in 0..3 {
        sp[(r, 2)] = 0.0;
    }
    let e = is(new(&m, &sp, &lo, &hi, o), "invalid_argument");
    assert!(e.message().contains("joint 3"), "{e}");
    let mut sh = s.clone();
    sh[(4, 0)] += 0.0;
    sh[(5, 0)] = 0.1; // ω₁ = z, v gains a z part: pitch 0.1
    let e = is(new(&m, &sh, &lo, &hi, o), "invalid_argument");
    assert!(
        e.message().contains("joint 1") && e.message().contains("pitch"),
        "{e}"
    );
    // A generic random 6R: uncovered, the message names the failed tests.
    let mut rng = Rng(40);
    let axes: Vec<(V3, V3)> = (0..6).map(|_| (rng.unit(), rng.vec(1.0))).collect();
    let e = is(new(&m, &slist(&axes), &lo, &hi, o), "invalid_argument");
    for needle in [
        "joints 4–6 do not meet in a point",
        "joints 2–3 are not parallel",
        "joints 2–4 are not parallel",
        "joints 5–6 do not intersect",
        "spherical_wrist_two_parallel",
        "three_parallel_two_intersecting",
    ] {
        assert!(e.message().contains(needle), "{needle} not in {e}");
    }
    // The UR5 with joint 6's axis moved 0.1 off joint 5's: 5–6 no longer meet.
    let (z, y) = (v(0.0, 0.0, 1.0), v(0.0, 1.0, 0.0));
    let _ = z;
    let mut moved = s.clone();
    let q6 = v(0.817 + 0.1, 0.0, -0.006);
    let v6 = -y.cross(&q6);
    for k in 0..3 {
        moved[(k + 3, 5)] = v6[k];
    }
    let e = is(new(&m, &moved, &lo, &hi, o), "invalid_argument");
    assert!(e.message().contains("5–6 are 0.1 apart"), "{e}");
    // The same chain passes with a coarse enough tolerance? No: 0.1 > 1e-2·s.

    // Solve errors.
    let ik = solver(IkForm::Space, &m, &s);
    let t = fk(IkForm::Space, &m, &s, &[0.1; 6]);
    let solve = |t: &Matrix4<f64>, r: Option<&[f64]>| {
        let e = ik
            .solve(
                t,
                &AnalyticIkQuery {
                    reference: r,
                    within_limits_only: false,
                },
            )
            .unwrap_err();
        assert_eq!(e.function(), "AnalyticIkSolver::solve");
        e.category()
    };
    assert_eq!(solve(&t, Some(&[0.0; 5])), "dimension_mismatch");
    assert_eq!(
        solve(&t, Some(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0])),
        "invalid_argument"
    );
    let mut tn = t;
    tn[(1, 3)] = f64::INFINITY;
    assert_eq!(solve(&tn, None), "invalid_argument");
    let mut ts = t;
    ts[(0, 0)] *= 1.01;
    assert_eq!(solve(&ts, None), "invalid_argument");
    let mut tb = t;
    tb[(3, 1)] = 0.1;
    assert_eq!(solve(&tb, None), "invalid_argument");
    let mirror = Matrix4::from_diagonal(&nalgebra::Vector4::new(1.0, 1.0, -1.0, 1.0));
    assert_eq!(solve(&mirror, None), "invalid_argument");
    // One-shot errors carry its name.
    let e = ikin_analytic(&s5, &m, &t).unwrap_err();
    assert_eq!(
        (e.function(), e.category()),
        ("IKinAnalytic", "invalid_argument")
    );
    let e = ikin_analytic(&DMatrix::zeros(5, 6), &m, &t).unwrap_err();
    assert_eq!(
        (e.function(), e.category()),
        ("IKinAnalytic", "dimension_mismatch")
    );
    let e = ikin_analytic(&s, &m, &tn).unwrap_err();
    assert_eq!(
        (e.function(), e.category()),
        ("IKinAnalytic", "invalid_argument")
    );
}

/// The UR5 with joint 6's axis moved `off` along x (off joint 5).
fn ur5_moved(off: f64) -> (Matrix4<f64>, DMatrix<f64>) {
    let (m, s) = ur5();
    let y = v(0.0, 1.0, 0.0);
    let mut moved = s.clone();
    let q6 = v(0.817 + off, 0.0, -0.006);
    let v6 = -y.cross(&q6);
    for k in 0..3 {
        moved[(k + 3, 5)] = v6[k];
    }
    (m, moved)
}

#[test]
fn family_detection_tolerance() {
    // The UR5 with joint 6 moved 1e-4 off joint 5: covered with τ = 1e-3, not with the
    // default. Its branches miss the target by ~1e-4 > 1e-6·s: unreachable branches of the
    // model, returned unrefined as the subproblems gave them, none exact (docs/SPEC.md
    // §11.3 "Each solution", step 1).
    let (m, moved) = ur5_moved(1e-4);
    let (lo, hi) = unbounded();
    assert!(AnalyticIkSolver::new(
        IkForm::Space,
        &m,
        &moved,
        &lo,
        &hi,
        AnalyticIkOptions::default()
    )
    .is_err());
    let coarse = AnalyticIkOptions {
        detection_tolerance: 1e-3,
    };
    let ik = AnalyticIkSolver::new(IkForm::Space, &m, &moved, &lo, &hi, coarse).unwrap();
    assert_eq!(ik.options(), &coarse);
    let theta = [0.3, -1.1, 1.4, -0.5, 0.9, 0.2];
    let t = fk(IkForm::Space, &m, &moved, &theta);
    let sols = ik.solve(&t, &q_ref(&theta)).unwrap();
    let (exact, _) = check(IkForm::Space, &m, &moved, &t, &sols, &theta);
    assert_eq!(exact, 0);
    assert_eq!(sols.len(), 8);
}

#[test]
fn exact_fit_skips_the_evaluation() {
    // docs/SPEC.md §11.3 "Each solution", step 1. An exactly fitting chain (the UR5, the
    // KUKA-like arm): every branch with well-separated subproblem answers is exact by
    // construction — and it is, within 1e-9 of the target.
    let mut rng = Rng(77);
    for (m, s) in [ur5(), kuka()] {
        let ik = solver(IkForm::Space, &m, &s);
        for _ in 0..50 {
            let theta = rng.theta();
            let (_, sols, exact, found) = solve_at(&ik, &m, &s, &theta, &q_ref(&theta));
            assert!(found && exact >= 1, "{theta:?}: {sols:?}");
        }
    }
    // A chain perturbed by 1e-8 in one axis fits within τ, not exactly: every branch is
    // evaluated and refined (its error ~1e-8 is within (1e-12·s, 1e-6·s]), still exact.
    let (m, moved) = ur5_moved(1e-8);
    let ik = solver(IkForm::Space, &m, &moved);
    let mut rng = Rng(78);
    for _ in 0..50 {
        let theta = rng.theta();
        let t = fk(IkForm::Space, &m, &moved, &theta);
        let sols = ik.solve(&t, &q_ref(&theta)).unwrap();
        let (exact, found) = check(IkForm::Space, &m, &moved, &t, &sols, &theta);
        assert!(found && exact >= 1, "{theta:?}: {sols:?}");
        // Unrefined, the model's answers would miss by ~1e-8 > 1e-9: the refinement ran.
        let back = fk(IkForm::Space, &m, &moved, &sols[0].theta);
        assert!((back - t).amax() <= 1e-9);
    }
    // An unreachable branch: unrefined (the subproblems' least-squares answer), not exact.
    let (m, s) = ur5();
    let ik = solver(IkForm::Space, &m, &s);
    let mut far = Matrix4::identity();
    far[(0, 3)] = 5.0;
    let sols = ik.solve(&far, &AnalyticIkQuery::default()).unwrap();
    assert!(!sols.is_empty() && sols.iter().all(|s| !s.exact));
    // (That they are returned unrefined is checked in the module's own tests.)
}

#[test]
fn from_robot_uses_its_chain_and_limits() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let _ = dir;
    // A robot from URDF text: the UR5-like chain is not needed; a 6R chain with limits
    // whose family is spherical-wrist.
    let urdf = r#"<robot name="arm">
      <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>
      <link name="l4"/><link name="l5"/><link name="l6"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
        <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
        <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
      <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
        <origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
      <joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/>
        <origin xyz="0.4 0 0.05"/><axis xyz="1 0 0"/></joint>
      <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/>
        <origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
      <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/>
        <origin xyz="0 0 0"/><axis xyz="1 0 0"/></joint>
    </robot>"#;
    let robot = modern_robotics::Robot::from_urdf(urdf, None, None).unwrap();
    let ik = AnalyticIkSolver::from_robot(&robot, AnalyticIkOptions::default()).unwrap();
    assert_eq!(ik.family(), IkFamily::SphericalWristTwoParallel);
    assert_eq!(
        ik.lower(),
        &[-3.0, -2.0, -2.0, f64::NEG_INFINITY, -2.0, f64::NEG_INFINITY]
    );
    assert_eq!(ik.upper()[3], f64::INFINITY);
    let theta = [0.5, 0.4, -0.3, 1.0, 0.6, -2.0];
    let t = fk(IkForm::Space, robot.m(), robot.slist(), &theta);
    let sols = ik.solve(&t, &q_ref(&theta)).unwrap();
    let (_, found) = check(IkForm::Space, robot.m(), robot.slist(), &t, &sols, &theta);
    assert!(found);
}

// ---------------------------------------------------------------------------------------
// The numerical solver's analytic seeds

#[test]
fn analytic_seeds_need_no_restart() {
    let (m, s) = ur5();
    let lo = [-2.0 * PI; 6];
    let hi = [2.0 * PI; 6];
    let capped = IkOptions {
        max_time: None,
        max_iterations: Some(20_000),
        ..IkOptions::default()
    };
    let seeded = IkOptions {
        analytic_seeds: true,
        ..capped
    };
    let mut plain = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, capped).unwrap();
    let mut with = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, seeded).unwrap();
    let mut rng = Rng(50);
    let mut plain_restarts = 0;
    let guess = [0.0; 6];
    let mut out = [0.0; 6];
    for _ in 0..40 {
        let theta = rng.theta();
        let t = fk(IkForm::Space, &m, &s, &theta);
        let a = plain.solve(&t, &guess, &mut out).unwrap();
        plain_restarts += a.restarts;
        let b = with.solve(&t, &guess, &mut out).unwrap();
        assert!(b.success && b.restarts == 0, "{b:?}");
        let back = fk(IkForm::Space, &m, &s, &out);
        assert!((back - t).amax() < 1e-4);
    }
    assert!(
        plain_restarts > 0,
        "the default needed no restart: a weak test"
    );
    // An uncovered chain is rejected at construction.
    let mut rng = Rng(51);
    let axes: Vec<(V3, V3)> = (0..6).map(|_| (rng.unit(), rng.vec(1.0))).collect();
    let e = IkSolver::new(IkForm::Space, &m, &slist(&axes), &lo, &hi, seeded).unwrap_err();
    assert_eq!(e.category(), "invalid_argument");
    assert_eq!(e.function(), "IkSolver::new");
    assert!(e.message().contains("no analytic family"), "{e}");
    // Turned on later, by set_options: the same seeds; an uncovered chain is rejected and
    // keeps its options.
    let mut later = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, capped).unwrap();
    later.set_options(seeded).unwrap();
    let t = fk(IkForm::Space, &m, &s, &[2.5, -2.0, 2.2, 1.0, -2.4, 3.0]);
    let r = later.solve(&t, &guess, &mut out).unwrap();
    assert!(r.success && r.restarts == 0, "{r:?}");
    let mut other = IkSolver::new(IkForm::Space, &m, &slist(&axes), &lo, &hi, capped).unwrap();
    let e = other.set_options(seeded).unwrap_err();
    assert_eq!(
        (e.function(), e.category()),
        ("IkSolver::set_options", "invalid_argument")
    );
    assert!(!other.options().analytic_seeds);
}

// ---------------------------------------------------------------------------------------
// Property: random family chains and random poses

#[test]
fn property_random_family_chains() {
    let config = Config {
        cases: 96,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner =
        TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha));
    runner
        .run(
            &(0u64..u64::MAX, 0usize..3, any::<bool>()),
            |(seed, f, body)| {
                let family = [
                    IkFamily::SphericalWristTwoParallel,
                    IkFamily::SphericalWristTwoIntersecting,
                    IkFamily::ThreeParallelTwoIntersecting,
                ][f];
                let mut rng = Rng(seed);
                let (m, s) = random_chain(&mut rng, family);
                let form = if body { IkForm::Body } else { IkForm::Space };
                let s = if body { body_of(&m, &s) } else { s };
                let ik = solver(form, &m, &s);
                prop_assert_eq!(ik.family(), family);
                for _ in 0..4 {
                    let theta = rng.theta();
                    let t = fk(form, &m, &s, &theta);
                    let sols = ik.solve(&t, &q_ref(&theta)).unwrap();
                    let (_, found) = check(form, &m, &s, &t, &sols, &theta);
                    prop_assert!(found);
                    // Sorted by distance to the reference: the original is first.
                    let turn = turns(form, &m, &s);
                    prop_assert!(same_mod(&sols[0].theta, &theta, &turn, 1e-6));
                }
                Ok(())
            },
        )
        .unwrap();
}

/// Nearly parallel axes (‖ω̂₁ × ω̂₂‖ ≈ 1e-9, above the 1e-12 rejection) and p on their common
/// point: 1 − (ω̂₁ᵀω̂₂)² cancels to nothing in double, ‖ω̂₁ × ω̂₂‖² does not — every angle is
/// finite and in (−π, π] (a fuzzing find: NaN from the cancelled denominator).
#[test]
fn subproblem2_nearly_parallel_axes_give_finite_angles() {
    let zero = Vector3::zeros();
    // At 2.5e255 the normalised directions differ from the unit ones in their last bits,
    // enough for 1 − k² to round to exactly 0.
    for (w1, w2) in [1.0, 2.5e255].map(|scale| {
        (
            Vector3::new(1.0 + 2.7e-9, 1.0, 1.0) * scale,
            Vector3::new(1.0, 1.0, 1.0) * scale,
        )
    }) {
        for target in [Vector3::new(0.0, 1.0, 0.0), Vector3::new(0.3, -0.2, 0.9)] {
            for p in [zero, Vector3::new(0.5, 0.1, -0.4)] {
                let sol = modern_robotics::subproblem2(&w1, &w2, &zero, &p, &target).unwrap();
                assert!(!sol.is_empty());
                for pair in sol.pairs() {
                    for &t in pair {
                        assert!(
                            t.is_finite() && t > -std::f64::consts::PI - 1e-15,
                            "{pair:?}"
                        );
                        assert!(t <= std::f64::consts::PI, "{pair:?}");
                    }
                }
            }
        }
    }
}
