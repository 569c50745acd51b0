//! The "capi" column as a criterion bench (`cargo bench -p mr_bench --bench capi`): the C
//! ABI (`modern_robotics_capi`'s `extern "C"` functions, column-major buffers plus sizes, a
//! status code) on the shared benchmark states, through the calls of [`mr_bench::capi`].
//! Every state is first checked against the Python reference's outputs. The comparison of
//! `make bench` runs through the interleaved driver instead (`bench/driver.py`).

use criterion::black_box;
use modern_robotics_capi::mr_status;
use mr_bench::capi::{self as c, check, Bufs};
use mr_bench::{Cycle, Robot};

type Call = fn(&Robot, usize, &mut Bufs) -> mr_status;

fn main() {
    let robots = mr_bench::load(&mr_bench::states_path());
    let good = robots
        .iter()
        .map(check)
        .collect::<Vec<_>>()
        .into_iter()
        .all(|v| v);
    assert!(
        good,
        "the C ABI and the Python reference disagree; not timing"
    );
    if std::env::var_os("MR_BENCH_CHECK_ONLY").is_some() {
        return;
    }
    let calls: [(&str, Call); 8] = [
        ("MatrixExp6", c::exp6),
        ("MatrixLog6", c::log6),
        ("FKinSpace", c::fk),
        ("JacobianSpace", c::jac),
        ("IKinSpace", c::ik),
        ("InverseDynamics", c::id),
        ("MassMatrix", c::mass),
        ("ForwardDynamics", c::fd),
    ];
    let mut cr = mr_bench::criterion();
    for r in &robots {
        let mut g = cr.benchmark_group(format!("capi/{}", r.name));
        for (name, f) in calls {
            g.bench_function(name, |bch| {
                let mut cy = Cycle::new(r.count());
                let mut b = Bufs::new(r.n);
                bch.iter(|| {
                    let st = f(r, black_box(cy.next()), &mut b);
                    black_box(&b);
                    st
                })
            });
        }
        g.finish();
    }
    cr.final_summary();
}
