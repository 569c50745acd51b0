//! The Rust worker of the interleaved benchmark (`bench/driver.py`): the Rust crate's
//! reference-shaped functions (`rust`), its reusable `Model` (`rust_model`), the C ABI's
//! `mr_*` functions (`capi`) and its `mr_model` handle (`capi_model`), all called in this
//! one process on the shared benchmark states.
//!
//! Every contestant is first checked against the Python reference's outputs on every
//! state; on any disagreement the worker prints `fail …` and exits 1 without timing. Then it
//! serves the line protocol of [`mr_bench::worker`] on stdin/stdout.

use std::cell::RefCell;

use modern_robotics as mr;
use mr_bench::capi::{self as c, Bufs, ModelHandle};
use mr_bench::native::{self, model_of, DerivBufs, OwnFd};
use mr_bench::worker::{looped, serve, Contestant};
use mr_bench::Robot;
use nalgebra::DMatrix;
use std::hint::black_box;

/// The reference-shaped Rust functions: each call returns a fresh result, as a caller sees.
fn rust_rows<'a>(r: &'a Robot, out: &mut Vec<Contestant<'a>>) {
    let n = r.count();
    let row = |f: &str| format!("{}/{f}", r.name);
    out.push(looped(&row("MatrixExp6"), "rust", n, move |s| {
        black_box(mr::matrix_exp6(black_box(&r.se3mat[s])));
    }));
    out.push(looped(&row("MatrixLog6"), "rust", n, move |s| {
        black_box(mr::matrix_log6(black_box(&r.t[s])));
    }));
    out.push(looped(&row("FKinSpace"), "rust", n, move |s| {
        black_box(mr::fkin_space(&r.m, &r.slist, black_box(&r.thetalist[s])).unwrap());
    }));
    out.push(looped(&row("JacobianSpace"), "rust", n, move |s| {
        black_box(mr::jacobian_space(&r.slist, black_box(&r.thetalist[s])).unwrap());
    }));
    out.push(looped(&row("IKinSpace"), "rust", n, move |s| {
        black_box(
            mr::ikin_space(
                &r.slist,
                &r.m,
                black_box(&r.tsd[s]),
                &r.thetalist0[s],
                r.eomg,
                r.ev,
            )
            .unwrap(),
        );
    }));
    out.push(looped(&row("InverseDynamics"), "rust", n, move |s| {
        black_box(
            mr::inverse_dynamics(
                &r.thetalist[s],
                &r.dthetalist[s],
                &r.ddthetalist[s],
                &r.g,
                &r.ftip,
                &r.mlist,
                &r.glist,
                &r.slist,
            )
            .unwrap(),
        );
    }));
    out.push(looped(&row("MassMatrix"), "rust", n, move |s| {
        black_box(
            mr::mass_matrix(black_box(&r.thetalist[s]), &r.mlist, &r.glist, &r.slist).unwrap(),
        );
    }));
    out.push(looped(&row("ForwardDynamics"), "rust", n, move |s| {
        black_box(
            mr::forward_dynamics(
                &r.thetalist[s],
                &r.dthetalist[s],
                &r.taulist[s],
                &r.g,
                &r.ftip,
                &r.mlist,
                &r.glist,
                &r.slist,
            )
            .unwrap(),
        );
    }));
}

/// The reusable Rust `Model`: built once, outputs preallocated, nothing allocated per call.
/// The five rows share one model and one set of output buffers (only one row runs at a
/// time).
fn rust_model_rows<'a>(r: &'a Robot, out: &mut Vec<Contestant<'a>>) {
    let n = r.count();
    let row = |f: &str| format!("{}/{f}", r.name);
    let model: &'a RefCell<_> = Box::leak(Box::new(RefCell::new(model_of(r))));
    let js: &'a RefCell<_> = Box::leak(Box::new(RefCell::new(DMatrix::zeros(6, r.n))));
    let mm: &'a RefCell<_> = Box::leak(Box::new(RefCell::new(DMatrix::zeros(r.n, r.n))));
    let v: &'a RefCell<_> = Box::leak(Box::new(RefCell::new(vec![0.0; r.n])));
    out.push(looped(&row("FKinSpace"), "rust_model", n, move |s| {
        black_box(
            model
                .borrow()
                .fkin_space(black_box(r.thetalist[s].as_slice()))
                .unwrap(),
        );
    }));
    out.push(looped(&row("JacobianSpace"), "rust_model", n, move |s| {
        let mut js = js.borrow_mut();
        model
            .borrow()
            .jacobian_space_into(black_box(r.thetalist[s].as_slice()), &mut js)
            .unwrap();
        black_box(&*js);
    }));
    out.push(looped(&row("InverseDynamics"), "rust_model", n, move |s| {
        let mut v = v.borrow_mut();
        model
            .borrow_mut()
            .inverse_dynamics_into(
                r.thetalist[s].as_slice(),
                r.dthetalist[s].as_slice(),
                r.ddthetalist[s].as_slice(),
                &r.g,
                &r.ftip,
                &mut v,
            )
            .unwrap();
        black_box(&*v);
    }));
    out.push(looped(&row("MassMatrix"), "rust_model", n, move |s| {
        let mut mm = mm.borrow_mut();
        model
            .borrow_mut()
            .mass_matrix_into(black_box(r.thetalist[s].as_slice()), &mut mm)
            .unwrap();
        black_box(&*mm);
    }));
    out.push(looped(&row("ForwardDynamics"), "rust_model", n, move |s| {
        let mut v = v.borrow_mut();
        model
            .borrow_mut()
            .forward_dynamics_into(
                r.thetalist[s].as_slice(),
                r.dthetalist[s].as_slice(),
                r.taulist[s].as_slice(),
                &r.g,
                &r.ftip,
                &mut v,
            )
            .unwrap();
        black_box(&*v);
    }));
}

/// The derivative rows (`<Robot>/InverseDynamicsDerivatives`, `…/ForwardDynamicsDerivatives`):
/// the free functions (`rust`, fresh matrices per call), the Model with preallocated
/// outputs (`rust_model`), and our own central differences over the Model
/// (`rust_model_fd`, [`OwnFd`]: 4n Model calls per row, the ratio
/// `rust_model_fd/rust_model` says what the analytic derivatives gain).
fn derivative_rows<'a>(r: &'a Robot, out: &mut Vec<Contestant<'a>>) {
    let n = r.count();
    let row = |f: &str| format!("{}/{f}", r.name);
    out.push(looped(
        &row("InverseDynamicsDerivatives"),
        "rust",
        n,
        move |s| {
            black_box(
                mr::inverse_dynamics_derivatives(
                    &r.thetalist[s],
                    &r.dthetalist[s],
                    &r.ddthetalist[s],
                    &r.g,
                    &r.ftip,
                    &r.mlist,
                    &r.glist,
                    &r.slist,
                )
                .unwrap(),
            );
        },
    ));
    out.push(looped(
        &row("ForwardDynamicsDerivatives"),
        "rust",
        n,
        move |s| {
            black_box(
                mr::forward_dynamics_derivatives(
                    &r.thetalist[s],
                    &r.dthetalist[s],
                    &r.taulist[s],
                    &r.g,
                    &r.ftip,
                    &r.mlist,
                    &r.glist,
                    &r.slist,
                )
                .unwrap(),
            );
        },
    ));
    let model: &'a RefCell<_> = Box::leak(Box::new(RefCell::new(model_of(r))));
    let bufs: &'a RefCell<_> = Box::leak(Box::new(RefCell::new(DerivBufs::new(r.n))));
    out.push(looped(
        &row("InverseDynamicsDerivatives"),
        "rust_model",
        n,
        move |s| {
            let b = &mut *bufs.borrow_mut();
            model
                .borrow_mut()
                .inverse_dynamics_derivatives_into(
                    r.thetalist[s].as_slice(),
                    r.dthetalist[s].as_slice(),
                    r.ddthetalist[s].as_slice(),
                    &r.g,
                    &r.ftip,
                    &mut b.a,
                    &mut b.b,
                )
                .unwrap();
            black_box(&*b);
        },
    ));
    out.push(looped(
        &row("ForwardDynamicsDerivatives"),
        "rust_model",
        n,
        move |s| {
            let b = &mut *bufs.borrow_mut();
            model
                .borrow_mut()
                .forward_dynamics_derivatives_into(
                    r.thetalist[s].as_slice(),
                    r.dthetalist[s].as_slice(),
                    r.taulist[s].as_slice(),
                    &r.g,
                    &r.ftip,
                    &mut b.a,
                    &mut b.b,
                    &mut b.c,
                )
                .unwrap();
            black_box(&*b);
        },
    ));
    let own: &'a RefCell<_> = Box::leak(Box::new(RefCell::new(OwnFd::new(r))));
    out.push(looped(
        &row("InverseDynamicsDerivatives"),
        "rust_model_fd",
        n,
        move |s| {
            let b = &mut *bufs.borrow_mut();
            own.borrow_mut().id_derivatives(r, black_box(s), b);
            black_box(&*b);
        },
    ));
    out.push(looped(
        &row("ForwardDynamicsDerivatives"),
        "rust_model_fd",
        n,
        move |s| {
            let b = &mut *bufs.borrow_mut();
            own.borrow_mut().fd_derivatives(r, black_box(s), b);
            black_box(&*b);
        },
    ));
}

type Call = fn(&Robot, usize, &mut Bufs) -> modern_robotics_capi::mr_status;
type ModelCall = fn(&ModelHandle, &Robot, usize, &mut Bufs) -> modern_robotics_capi::mr_status;

/// The C ABI: inputs as column-major buffers prepared once, outputs into caller buffers.
fn capi_rows<'a>(r: &'a Robot, out: &mut Vec<Contestant<'a>>) {
    let n = r.count();
    let calls: [(&str, Call); 10] = [
        ("MatrixExp6", c::exp6),
        ("MatrixLog6", c::log6),
        ("FKinSpace", c::fk),
        ("JacobianSpace", c::jac),
        ("IKinSpace", c::ik),
        ("InverseDynamics", c::id),
        ("MassMatrix", c::mass),
        ("ForwardDynamics", c::fd),
        ("InverseDynamicsDerivatives", c::idd),
        ("ForwardDynamicsDerivatives", c::fdd),
    ];
    for (f, call) in calls {
        let mut b = Bufs::new(r.n);
        out.push(looped(&format!("{}/{f}", r.name), "capi", n, move |s| {
            black_box(call(r, s, &mut b));
            black_box(&b);
        }));
    }
    let handle: &'a ModelHandle = Box::leak(Box::new(ModelHandle::new(r)));
    let calls: [(&str, ModelCall); 7] = [
        ("FKinSpace", c::model_fk),
        ("JacobianSpace", c::model_jac),
        ("InverseDynamics", c::model_id),
        ("MassMatrix", c::model_mass),
        ("ForwardDynamics", c::model_fd),
        ("InverseDynamicsDerivatives", c::model_idd),
        ("ForwardDynamicsDerivatives", c::model_fdd),
    ];
    for (f, call) in calls {
        let mut b = Bufs::new(r.n);
        out.push(looped(
            &format!("{}/{f}", r.name),
            "capi_model",
            n,
            move |s| {
                black_box(call(handle, r, s, &mut b));
                black_box(&b);
            },
        ));
    }
}

fn main() {
    let robots: &'static [Robot] =
        Box::leak(mr_bench::load(&mr_bench::states_path()).into_boxed_slice());
    let mut ok = true;
    for r in robots {
        ok &= native::check(r);
        ok &= native::check_model(r);
        ok &= c::check(r);
        ok &= c::check_model(r);
        ok &= native::check_derivatives(r);
        ok &= c::check_derivatives(r);
    }
    if !ok {
        println!(
            "fail the Rust crate or the C ABI disagrees with the Python reference; not timing"
        );
        std::process::exit(1);
    }
    if std::env::args().any(|a| a == "--check-only") {
        return;
    }
    let mut contestants = Vec::new();
    for r in robots {
        rust_rows(r, &mut contestants);
        rust_model_rows(r, &mut contestants);
        capi_rows(r, &mut contestants);
        derivative_rows(r, &mut contestants);
    }
    serve(contestants, "worker=rust");
}
