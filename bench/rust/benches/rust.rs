//! The "rust" column as a criterion bench (`cargo bench -p mr_bench --bench rust`):
//! `modern_robotics` called natively on the shared benchmark states. Each benchmark calls
//! the function once per iteration on the next state in turn; every state is first checked
//! against the Python reference's outputs, and nothing is timed if one disagrees. The
//! comparison of `make bench` runs through the interleaved driver (`bench/driver.py` and
//! the `mr_bench_worker` binary) instead; this bench stays for a quick look at one surface.

use criterion::black_box;
use modern_robotics as mr;
use mr_bench::native::{check, check_model, model_of};
use mr_bench::Cycle;
use nalgebra::DMatrix;

fn main() {
    let robots = mr_bench::load(&mr_bench::states_path());
    let ok = robots
        .iter()
        .map(|r| check(r) & check_model(r))
        .collect::<Vec<_>>();
    let ok = ok.into_iter().all(|v| v);
    assert!(
        ok,
        "modern_robotics and the Python reference disagree; not timing"
    );
    if std::env::var_os("MR_BENCH_CHECK_ONLY").is_some() {
        return;
    }
    let mut c = mr_bench::criterion();
    for r in &robots {
        let mut g = c.benchmark_group(format!("rust/{}", r.name));
        let n = r.count();
        g.bench_function("MatrixExp6", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| mr::matrix_exp6(black_box(&r.se3mat[cy.next()])))
        });
        g.bench_function("MatrixLog6", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| mr::matrix_log6(black_box(&r.t[cy.next()])))
        });
        g.bench_function("FKinSpace", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| mr::fkin_space(&r.m, &r.slist, black_box(&r.thetalist[cy.next()])).unwrap())
        });
        g.bench_function("JacobianSpace", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| mr::jacobian_space(&r.slist, black_box(&r.thetalist[cy.next()])).unwrap())
        });
        g.bench_function("IKinSpace", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| {
                let s = cy.next();
                mr::ikin_space(
                    &r.slist,
                    &r.m,
                    black_box(&r.tsd[s]),
                    &r.thetalist0[s],
                    r.eomg,
                    r.ev,
                )
                .unwrap()
            })
        });
        g.bench_function("InverseDynamics", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| {
                let s = black_box(cy.next());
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
                .unwrap()
            })
        });
        g.bench_function("MassMatrix", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| {
                mr::mass_matrix(
                    black_box(&r.thetalist[cy.next()]),
                    &r.mlist,
                    &r.glist,
                    &r.slist,
                )
                .unwrap()
            })
        });
        g.bench_function("ForwardDynamics", |b| {
            let mut cy = Cycle::new(n);
            b.iter(|| {
                let s = black_box(cy.next());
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
                .unwrap()
            })
        });
        g.finish();

        // The reusable model: the same functions, nothing allocated per call.
        let mut g = c.benchmark_group(format!("rust_model/{}", r.name));
        g.bench_function("FKinSpace", |b| {
            let model = model_of(r);
            let mut cy = Cycle::new(n);
            b.iter(|| {
                model
                    .fkin_space(black_box(r.thetalist[cy.next()].as_slice()))
                    .unwrap()
            })
        });
        g.bench_function("JacobianSpace", |b| {
            let model = model_of(r);
            let mut js = DMatrix::zeros(6, r.n);
            let mut cy = Cycle::new(n);
            b.iter(|| {
                model
                    .jacobian_space_into(black_box(r.thetalist[cy.next()].as_slice()), &mut js)
                    .unwrap();
                black_box(&js);
            })
        });
        g.bench_function("InverseDynamics", |b| {
            let mut model = model_of(r);
            let mut out = vec![0.0; r.n];
            let mut cy = Cycle::new(n);
            b.iter(|| {
                let s = black_box(cy.next());
                model
                    .inverse_dynamics_into(
                        r.thetalist[s].as_slice(),
                        r.dthetalist[s].as_slice(),
                        r.ddthetalist[s].as_slice(),
                        &r.g,
                        &r.ftip,
                        &mut out,
                    )
                    .unwrap();
                black_box(&out);
            })
        });
        g.bench_function("MassMatrix", |b| {
            let mut model = model_of(r);
            let mut m = DMatrix::zeros(r.n, r.n);
            let mut cy = Cycle::new(n);
            b.iter(|| {
                model
                    .mass_matrix_into(black_box(r.thetalist[cy.next()].as_slice()), &mut m)
                    .unwrap();
                black_box(&m);
            })
        });
        g.bench_function("ForwardDynamics", |b| {
            let mut model = model_of(r);
            let mut out = vec![0.0; r.n];
            let mut cy = Cycle::new(n);
            b.iter(|| {
                let s = black_box(cy.next());
                model
                    .forward_dynamics_into(
                        r.thetalist[s].as_slice(),
                        r.dthetalist[s].as_slice(),
                        r.taulist[s].as_slice(),
                        &r.g,
                        &r.ftip,
                        &mut out,
                    )
                    .unwrap();
                black_box(&out);
            })
        });
        g.finish();
    }
    c.final_summary();
}
