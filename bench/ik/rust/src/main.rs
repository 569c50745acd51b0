//! The Rust side of `make bench-ik`: the Rust `IkSolver` (contestant `rust`, default options:
//! 1e-5 per error component, 5 ms budget) and the reference algorithm `ikin_space`
//! (contestant `ikin_space`, eomg = ev = 1e-5) on the queries of `bench/ik/make_targets.py`,
//! one thread.
//!
//! Two modes:
//!
//! * `mr_bench_ik --worker QUERIES` — a persistent worker of `bench/ik/driver.py`, which
//!   times the contestants in interleaved rounds. It reads the queries once, prints `ready`,
//!   then answers one line per command on stdin:
//!
//!   ```text
//!   info                              -> info key=value …
//!   list                              -> contestants rust ikin_space
//!   run CONTESTANT FIRST COUNT OUT    -> ok CPU_NS WALL_NS SOLVED
//!   quit
//!   ```
//!
//!   `run` solves queries FIRST .. FIRST+COUNT and appends one line per query to the file OUT
//!   (`-`: discard them, a warm-up): `time_us success θ₁ … θₙ`, the query's wall time. The
//!   answer carries the thread CPU time of the whole chunk (`CLOCK_THREAD_CPUTIME_ID`), the
//!   sum of the queries' wall times (both in ns) and how many the solver reported solved.
//!   A bad command gets `err <why>`.
//! * `mr_bench_ik QUERIES OUT_PREFIX` — every query once through each contestant, one after
//!   the other, into `OUT_PREFIX.rust.txt` and `OUT_PREFIX.ikin_space.txt` (the same lines).
//!
//! Whether a query counts as solved is decided afterwards, by `bench/ik/report.py`, from θ
//! alone. `MR_BENCH_IK_MAX_ITER=k` replaces the 5 ms budget by an iteration cap
//! (deterministic, for comparing variants of the solver on a busy machine).

use modern_robotics::{ikin_space, IkForm, IkOptions, IkSolver};
use mr_bench_ik::{read, serve, thread_cpu_ns, Queries};
use nalgebra::DVector;
use std::io::Write;
use std::time::Instant;

/// The contestants of this worker, in the order `list` gives them.
const CONTESTANTS: [&str; 2] = ["rust", "ikin_space"];

/// What one chunk of queries gave: per query the wall time (µs), the solver's flag and θ.
struct Chunk {
    cpu_ns: u64,
    us: Vec<f64>,
    ok: Vec<bool>,
    theta: Vec<f64>,
}

struct Bench {
    q: Queries,
    solver: IkSolver,
    guess: DVector<f64>,
}

impl Bench {
    fn new(q: Queries) -> Result<Bench, String> {
        let mut options = IkOptions::default();
        if let Some(k) = std::env::var("MR_BENCH_IK_MAX_ITER")
            .ok()
            .and_then(|v| v.parse().ok())
        {
            options.max_time = None;
            options.max_iterations = Some(k);
        }
        let solver = IkSolver::new(IkForm::Space, &q.m, &q.slist, &q.lower, &q.upper, options)
            .map_err(|e| format!("IkSolver::new: {e}"))?;
        let guess = DVector::from_column_slice(&q.guess);
        Ok(Bench { q, solver, guess })
    }

    /// Runs queries `first .. first + count` through `contestant`; the outputs are allocated
    /// before the clock starts.
    fn run(&mut self, contestant: &str, first: usize, count: usize) -> Result<Chunk, String> {
        let n = self.q.n;
        let end = first
            .checked_add(count)
            .filter(|&e| e <= self.q.targets.len())
            .ok_or_else(|| {
                format!(
                    "queries {first}..{first}+{count} outside the {} queries",
                    self.q.targets.len()
                )
            })?;
        let mut chunk = Chunk {
            cpu_ns: 0,
            us: vec![0.0; count],
            ok: vec![false; count],
            theta: vec![0.0; count * n],
        };
        let targets = &self.q.targets[first..end];
        match contestant {
            "rust" => {
                let t0 = thread_cpu_ns();
                for (k, t) in targets.iter().enumerate() {
                    let start = Instant::now();
                    let r = self
                        .solver
                        .solve(t, &self.q.guess, &mut chunk.theta[k * n..(k + 1) * n])
                        .map_err(|e| format!("IkSolver::solve: {e}"))?;
                    chunk.us[k] = start.elapsed().as_secs_f64() * 1e6;
                    chunk.ok[k] = r.success;
                }
                chunk.cpu_ns = thread_cpu_ns() - t0;
            }
            "ikin_space" => {
                let t0 = thread_cpu_ns();
                for (k, t) in targets.iter().enumerate() {
                    let start = Instant::now();
                    let (th, ok) = ikin_space(&self.q.slist, &self.q.m, t, &self.guess, 1e-5, 1e-5)
                        .map_err(|e| format!("ikin_space: {e}"))?;
                    chunk.us[k] = start.elapsed().as_secs_f64() * 1e6;
                    chunk.ok[k] = ok;
                    chunk.theta[k * n..(k + 1) * n].copy_from_slice(th.as_slice());
                }
                chunk.cpu_ns = thread_cpu_ns() - t0;
            }
            other => return Err(format!("unknown contestant '{other}'")),
        }
        Ok(chunk)
    }
}

/// Writes one `time_us success θ…` line per query of `chunk`.
fn write_chunk(out: &mut impl Write, chunk: &Chunk, n: usize) -> std::io::Result<()> {
    for (k, (us, ok)) in chunk.us.iter().zip(&chunk.ok).enumerate() {
        write!(out, "{us:.3} {}", u8::from(*ok))?;
        for t in &chunk.theta[k * n..(k + 1) * n] {
            write!(out, " {t:?}")?;
        }
        writeln!(out)?;
    }
    Ok(())
}

fn append_chunk(path: &str, chunk: &Chunk, n: usize) -> Result<(), String> {
    if path == "-" {
        return Ok(());
    }
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| format!("{path}: {e}"))?;
    let mut out = std::io::BufWriter::new(file);
    write_chunk(&mut out, chunk, n)
        .and_then(|_| out.flush())
        .map_err(|e| format!("{path}: {e}"))
}

/// One command of the worker protocol; the answer line, or `err …`.
fn answer(bench: &mut Bench, line: &str) -> String {
    let words: Vec<&str> = line.split_whitespace().collect();
    match words.as_slice() {
        ["info"] => format!(
            "info family=rust contestants={} clock=CLOCK_THREAD_CPUTIME_ID queries={} n={} \
             budget={}",
            CONTESTANTS.join(","),
            bench.q.targets.len(),
            bench.q.n,
            if std::env::var_os("MR_BENCH_IK_MAX_ITER").is_some() {
                "iterations"
            } else {
                "5ms"
            }
        ),
        ["list"] => format!("contestants {}", CONTESTANTS.join(" ")),
        ["run", contestant, first, count, out] => {
            let (Ok(first), Ok(count)) = (first.parse::<usize>(), count.parse::<usize>()) else {
                return format!("err run: FIRST and COUNT must be counts, got '{first} {count}'");
            };
            let result = bench.run(contestant, first, count).and_then(|chunk| {
                append_chunk(out, &chunk, bench.q.n)?;
                let wall_ns: f64 = chunk.us.iter().sum::<f64>() * 1e3;
                let solved = chunk.ok.iter().filter(|&&ok| ok).count();
                Ok(format!("ok {} {wall_ns:.0} {solved}", chunk.cpu_ns))
            });
            result.unwrap_or_else(|e| format!("err {e}"))
        }
        _ => format!("err unknown command '{line}'"),
    }
}

fn worker(path: &str) -> Result<(), String> {
    let mut bench = Bench::new(read(path)?)?;
    serve(|line| answer(&mut bench, line))
}

/// The one-shot mode: every query through each contestant in turn.
fn once(path: &str, prefix: &str) -> Result<(), String> {
    let mut bench = Bench::new(read(path)?)?;
    let count = bench.q.targets.len();
    let warm = count.min(50);
    // MR_BENCH_IK_ONLY_RUST: the Rust solver alone (for comparing variants of it quickly).
    let only_rust = std::env::var_os("MR_BENCH_IK_ONLY_RUST").is_some();
    for c in CONTESTANTS {
        if only_rust && c != "rust" {
            continue;
        }
        bench.run(c, 0, warm)?;
        let chunk = bench.run(c, 0, count)?;
        let file = format!("{prefix}.{c}.txt");
        std::fs::remove_file(&file).ok();
        append_chunk(&file, &chunk, bench.q.n)?;
        eprintln!(
            "{c}: {}/{count} reported solved, mean {:.1} us",
            chunk.ok.iter().filter(|&&ok| ok).count(),
            chunk.us.iter().sum::<f64>() / count.max(1) as f64
        );
    }
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let result = match args.as_slice() {
        [_, flag, path] if flag == "--worker" => worker(path),
        [_, path, prefix] if !path.starts_with("--") => once(path, prefix),
        _ => {
            eprintln!("usage: mr_bench_ik --worker QUERIES | mr_bench_ik QUERIES OUT_PREFIX");
            std::process::exit(2);
        }
    };
    if let Err(e) = result {
        // In worker mode the driver reads stdout: say why there before exiting.
        println!("fail {e}");
        eprintln!("mr_bench_ik: {e}");
        std::process::exit(1);
    }
}
