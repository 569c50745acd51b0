//! The `Model` derivative methods allocate nothing once their workspace has grown (the
//! first call), for chains within the fixed-size factorisation (n ≤ 8) and beyond it: a
//! global allocator that counts the allocations of the calling thread.

#[path = "dynamics_robots.rs"]
mod robots;

use modern_robotics::model::Model;
use nalgebra::{DMatrix, Vector6};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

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

/// A chain of `copies` UR5s end to end (6·copies joints).
fn chain(copies: usize) -> robots::Robot {
    let r = robots::ur5();
    let n = r.n * copies;
    let mut slist = DMatrix::zeros(6, n);
    let (mut mlist, mut glist) = (Vec::new(), Vec::new());
    for c in 0..copies {
        for j in 0..r.n {
            slist.set_column(c * r.n + j, &r.slist.column(j));
            glist.push(r.glist[j]);
            mlist.push(r.mlist[j]);
        }
    }
    mlist.push(r.mlist[r.n]);
    robots::Robot {
        n,
        g: r.g,
        m: r.m,
        slist,
        mlist,
        glist,
    }
}

#[test]
fn derivative_methods_do_not_allocate_after_the_first_call() {
    for copies in [1, 2] {
        let r = chain(copies);
        let n = r.n;
        let mut model = Model::new(&r.m, &r.slist, &r.mlist, &r.glist).unwrap();
        let th: Vec<f64> = (0..n).map(|i| 0.1 * i as f64).collect();
        let f = Vector6::zeros();
        let (mut a, mut b, mut c) = (
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
        );
        let (mut ea, mut eb) = (DMatrix::zeros(2 * n, 2 * n), DMatrix::zeros(2 * n, n));
        let mut calls = |model: &mut Model| {
            model
                .inverse_dynamics_derivatives_into(&th, &th, &th, &r.g, &f, &mut a, &mut b)
                .unwrap();
            model
                .forward_dynamics_derivatives_into(&th, &th, &th, &r.g, &f, &mut a, &mut b, &mut c)
                .unwrap();
            model
                .euler_step_derivatives_into(&th, &th, &th, &r.g, &f, 0.01, &mut ea, &mut eb)
                .unwrap();
        };
        calls(&mut model); // grows the workspace
        COUNT_HERE.with(|c| c.set(true));
        ALLOCATIONS.store(0, Ordering::SeqCst);
        for _ in 0..3 {
            calls(&mut model);
        }
        COUNT_HERE.with(|c| c.set(false));
        assert_eq!(ALLOCATIONS.load(Ordering::SeqCst), 0, "{n} joints");
    }
}
