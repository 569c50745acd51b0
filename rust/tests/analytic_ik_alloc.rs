//! `AnalyticIkSolver::solve_into` allocates nothing once `out` has room for 8 solutions, and
//! `IkSolver::solve` with `analytic_seeds` allocates nothing either: a global allocator that
//! counts the allocations of the thread that calls it (the test harness's own threads
//! allocate too).

use modern_robotics::{
    fkin_space, AnalyticIkOptions, AnalyticIkQuery, AnalyticIkSolver, IkForm, IkOptions, IkSolver,
};
use nalgebra::{DVector, Matrix4};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

mod common;
use common::ur5::ur5;

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
thread_local! {
    static COUNT_HERE: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNT_HERE.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn solve_into_and_seeded_solve_do_not_allocate() {
    let (m, s) = ur5();
    let lo = vec![-6.0; 6];
    let hi = vec![6.0; 6];
    let ik = AnalyticIkSolver::new(
        IkForm::Space,
        &m,
        &s,
        &lo,
        &hi,
        AnalyticIkOptions::default(),
    )
    .unwrap();
    let options = IkOptions {
        max_time: None,
        max_iterations: Some(5000),
        analytic_seeds: true,
        ..IkOptions::default()
    };
    let mut seeded = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, options).unwrap();
    let mut targets: Vec<Matrix4<f64>> = (0..20)
        .map(|k| {
            let q = DVector::from_fn(6, |i, _| ((k * 6 + i) as f64 * 0.77).sin() * 2.5);
            fkin_space(&m, &s, &q).unwrap()
        })
        .collect();
    // A singular pose (θ₅ = 0) and an unreachable one.
    let q = DVector::from_row_slice(&[0.3, -1.1, 1.4, -0.5, 0.0, 0.2]);
    targets.push(fkin_space(&m, &s, &q).unwrap());
    let mut far = Matrix4::identity();
    far[(0, 3)] = 5.0;
    targets.push(far);
    let reference = [0.1; 6];
    let queries = [
        AnalyticIkQuery::default(),
        AnalyticIkQuery {
            reference: Some(&reference),
            within_limits_only: true,
        },
    ];
    let mut out = Vec::with_capacity(8);
    let guess = [0.0; 6];
    let mut theta = [0.0; 6];
    COUNT_HERE.with(|c| c.set(true));
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let mut found = 0;
    let mut solved = 0;
    for t in &targets {
        for q in &queries {
            ik.solve_into(t, q, &mut out).unwrap();
            found += out.len();
        }
        solved += usize::from(seeded.solve(t, &guess, &mut theta).unwrap().success);
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    COUNT_HERE.with(|c| c.set(false));
    assert_eq!(
        after - before,
        0,
        "solve_into or the seeded solve allocated"
    );
    assert!(found > 20);
    assert_eq!(
        solved, 21,
        "the reachable targets are solved, the far one is not"
    );
}
