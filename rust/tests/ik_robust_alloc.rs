//! `IkSolver::solve` allocates nothing: a global allocator that counts the allocations of
//! the thread that calls it (the test harness's own threads allocate too).

use modern_robotics::{fkin_space, IkForm, IkOptions, IkSolver};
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
fn solve_does_not_allocate() {
    // A 6R chain (the UR5, Modern Robotics Example 4.5).
    let (m, s) = ur5();
    let lo = vec![-6.0; 6];
    let hi = vec![6.0; 6];
    let options = IkOptions {
        max_time: None,
        max_iterations: Some(5000),
        ..IkOptions::default()
    };
    let mut solver = IkSolver::new(IkForm::Space, &m, &s, &lo, &hi, options).unwrap();
    let targets: Vec<Matrix4<f64>> = (0..20)
        .map(|k| {
            let q = DVector::from_fn(6, |i, _| ((k * 6 + i) as f64 * 0.77).sin() * 2.5);
            fkin_space(&m, &s, &q).unwrap()
        })
        .collect();
    let mut far = Matrix4::identity();
    far[(0, 3)] = 5.0;
    let guess = [0.0; 6];
    let mut theta = [0.0; 6];
    COUNT_HERE.with(|c| c.set(true));
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let mut solved = 0;
    for t in targets.iter().chain(std::iter::once(&far)) {
        solved += usize::from(solver.solve(t, &guess, &mut theta).unwrap().success);
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    COUNT_HERE.with(|c| c.set(false));
    assert_eq!(after - before, 0, "solve allocated");
    assert_eq!(
        solved, 20,
        "the reachable targets are solved, the far one is not"
    );
}
