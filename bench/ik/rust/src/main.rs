//! `mr_bench_ik QUERIES OUT_PREFIX`: runs every query of a `bench/ik/make_targets.py` file
//! through the Rust `IkSolver` (default options: 1e-5 per error component, 5 ms budget)
//! and the reference algorithm `ikin_space` (eomg = ev = 1e-5), one thread, and writes one
//! line per query to `OUT_PREFIX.rust.txt` and `OUT_PREFIX.ikin_space.txt`:
//! `time_us success θ₁ … θₙ`. Whether a query counts as solved is decided afterwards, by
//! `bench/ik/report.py`, from θ alone.

use modern_robotics::{ikin_space, IkForm, IkOptions, IkSolver};
use nalgebra::{DMatrix, DVector, Matrix4};
use std::io::Write;
use std::time::Instant;

struct Queries {
    n: usize,
    lower: Vec<f64>,
    upper: Vec<f64>,
    guess: Vec<f64>,
    m: Matrix4<f64>,
    slist: DMatrix<f64>,
    targets: Vec<Matrix4<f64>>,
}

fn read(path: &str) -> Queries {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut lines = text.lines();
    let mut nums = |count: Option<usize>| -> Vec<f64> {
        let v: Vec<f64> = lines
            .next()
            .expect("truncated query file")
            .split_whitespace()
            .map(|x| x.parse().expect("not a number"))
            .collect();
        if let Some(c) = count {
            assert_eq!(v.len(), c, "{path}: a line has the wrong length");
        }
        v
    };
    let head = nums(Some(2));
    let (n, count) = (head[0] as usize, head[1] as usize);
    let lower = nums(Some(n));
    let upper = nums(Some(n));
    let guess = nums(Some(n));
    let m = Matrix4::from_row_slice(&nums(Some(16)));
    let slist = DMatrix::from_row_slice(6, n, &nums(Some(6 * n)));
    let targets = (0..count)
        .map(|_| Matrix4::from_row_slice(&nums(Some(n + 16))[n..]))
        .collect();
    Queries {
        n,
        lower,
        upper,
        guess,
        m,
        slist,
        targets,
    }
}

fn line(out: &mut impl Write, us: f64, ok: bool, theta: &[f64]) {
    write!(out, "{us:.3} {}", u8::from(ok)).unwrap();
    for t in theta {
        write!(out, " {t:?}").unwrap();
    }
    writeln!(out).unwrap();
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: mr_bench_ik QUERIES OUT_PREFIX");
        std::process::exit(2);
    }
    let q = read(&args[1]);
    // MR_BENCH_IK_MAX_ITER=k: an iteration cap instead of the 5 ms budget (deterministic,
    // for comparing variants of the solver on a busy machine).
    let mut options = IkOptions::default();
    if let Some(k) = std::env::var("MR_BENCH_IK_MAX_ITER")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        options.max_time = None;
        options.max_iterations = Some(k);
    }
    let mut solver = IkSolver::new(IkForm::Space, &q.m, &q.slist, &q.lower, &q.upper, options)
        .expect("a valid chain");
    let mut theta = vec![0.0; q.n];
    let mut out = std::io::BufWriter::new(
        std::fs::File::create(format!("{}.rust.txt", args[2])).expect("cannot write"),
    );
    // Warm the caches and the branch predictors on a few queries first.
    for t in q.targets.iter().take(50) {
        solver.solve(t, &q.guess, &mut theta).expect("valid query");
    }
    let (mut solved, mut total, mut iters) = (0usize, 0.0f64, 0usize);
    for t in &q.targets {
        let start = Instant::now();
        let r = solver.solve(t, &q.guess, &mut theta).expect("valid query");
        let us = start.elapsed().as_secs_f64() * 1e6;
        total += us;
        solved += usize::from(r.success);
        iters += r.iterations;
        line(&mut out, us, r.success, &theta);
    }
    eprintln!(
        "rust: {solved}/{} reported solved, mean {:.1} us, mean {:.1} iterations",
        q.targets.len(),
        total / q.targets.len() as f64,
        iters as f64 / q.targets.len() as f64
    );
    if std::env::var_os("MR_BENCH_IK_ONLY_RUST").is_some() {
        return;
    }

    let mut out = std::io::BufWriter::new(
        std::fs::File::create(format!("{}.ikin_space.txt", args[2])).expect("cannot write"),
    );
    let guess = DVector::from_column_slice(&q.guess);
    let (mut solved, mut total) = (0usize, 0.0f64);
    for t in &q.targets {
        let start = Instant::now();
        let (th, ok) = ikin_space(&q.slist, &q.m, t, &guess, 1e-5, 1e-5).expect("valid query");
        let us = start.elapsed().as_secs_f64() * 1e6;
        total += us;
        solved += usize::from(ok);
        line(&mut out, us, ok, th.as_slice());
    }
    eprintln!(
        "ikin_space: {solved}/{} reported converged, mean {:.1} us",
        q.targets.len(),
        total / q.targets.len() as f64
    );
}
