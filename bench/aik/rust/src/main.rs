//! The Rust side of `make bench-aik`: every IK solution of a 6R arm on the poses of
//! `bench/aik/make_poses.py`, one thread.
//!
//! Contestants:
//!
//! * `rust_aik` — `AnalyticIkSolver::solve_into` (default options and query: every solution,
//!   wrapped into the limits), one preallocated output vector (capacity 8) per pose;
//! * `rust_ik` — the numerical `IkSolver` (default options: 1e-5 per error component, 5 ms
//!   budget) from the query file's guess (0 clamped into the limits): one solution or none;
//! * `rust_ikgeo` — IK-Geo's crate (`ik-geo` 0.1.2), `Robot::ik(R, p)` with the chain of
//!   `ikgeo_<robot>.txt` beside the query file; its inputs (R_T R_Mᵀ, p_T) are prepared
//!   before the clock, as every contestant's are.
//!
//! `mr_bench_aik --worker QUERIES` speaks `bench/ik/driver.py`'s protocol (see
//! `bench/ik/rust/src/main.rs`): `run CONTESTANT FIRST COUNT OUT -> ok CPU_NS WALL_NS SOLUTIONS`.
//! The clock runs around the loop of calls alone (no per-pose clock reads inside it); the
//! results are then appended to OUT, one line per pose: `time_us count θ(1) … θ(count)`,
//! `time_us` the chunk's mean wall time per pose, each θ its n joint values. Which solutions
//! are right, and whether θ* is among them, `bench/aik/aik_report.py` decides from θ alone.
//! `MR_AIK_CONTESTANTS=a,b` offers only those (for a look at one contestant).

use ik_geo::nalgebra as na32;
use ik_geo::robot::IKSolver;
use modern_robotics::{
    AnalyticIkOptions, AnalyticIkQuery, AnalyticIkSolution, AnalyticIkSolver, IkForm, IkOptions,
    IkSolver,
};
use mr_bench_ik::{append, read, serve, thread_cpu_ns, Queries};
use std::fmt::Write as _;
use std::time::Instant;

const CONTESTANTS: [&str; 3] = ["rust_aik", "rust_ik", "rust_ikgeo"];

/// IK-Geo's form of the chain and of every target.
struct IkGeo {
    robot: ik_geo::robot::Robot,
    family: String,
    inputs: Vec<(na32::Matrix3<f64>, na32::Vector3<f64>)>,
}

fn read_ikgeo(queries_path: &str, q: &Queries) -> Result<IkGeo, String> {
    let path = match queries_path.rsplit_once("targets_") {
        Some((dir, name)) => format!("{dir}ikgeo_{name}"),
        None => return Err(format!("{queries_path}: not a targets_<robot>.txt")),
    };
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
    let lines: Vec<&str> = text.lines().collect();
    let nums = |i: usize, count: usize| -> Result<Vec<f64>, String> {
        let v: Vec<f64> = lines
            .get(i)
            .ok_or_else(|| format!("{path}: truncated"))?
            .split_whitespace()
            .map(|x| x.parse().map_err(|_| format!("{path}: '{x}'")))
            .collect::<Result<_, _>>()?;
        if v.len() != count {
            return Err(format!(
                "{path}: line {} has {} numbers, {count} expected",
                i + 1,
                v.len()
            ));
        }
        Ok(v)
    };
    let family = lines
        .first()
        .ok_or_else(|| format!("{path}: empty"))?
        .trim()
        .to_string();
    let h = na32::Matrix3x6::from_row_slice(&nums(1, 18)?);
    let p = ik_geo::inverse_kinematics::auxiliary::Matrix3x7::from_row_slice(&nums(2, 21)?);
    let rm = na32::Matrix3::from_row_slice(&nums(3, 9)?);
    let robot = match family.as_str() {
        "three_parallel_two_intersecting" => ik_geo::robot::three_parallel_two_intersecting(h, p),
        "spherical_two_parallel" => ik_geo::robot::spherical_two_parallel(h, p),
        "spherical_two_intersecting" => ik_geo::robot::spherical_two_intersecting(h, p),
        other => return Err(format!("{path}: family '{other}' not offered")),
    };
    let inputs = q
        .targets
        .iter()
        .map(|t| {
            let r = na32::Matrix3::from_fn(|i, j| t[(i, j)]);
            (
                r * rm.transpose(),
                na32::Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]),
            )
        })
        .collect();
    Ok(IkGeo {
        robot,
        family,
        inputs,
    })
}

struct Bench {
    q: Queries,
    aik: Option<AnalyticIkSolver>,
    ik: IkSolver,
    ikgeo: IkGeo,
    offered: Vec<&'static str>,
}

fn fmt_theta(line: &mut String, theta: &[f64]) {
    for t in theta {
        let _ = write!(line, " {t:?}");
    }
}

impl Bench {
    fn new(path: &str) -> Result<Bench, String> {
        let q = read(path)?;
        let offered: Vec<&'static str> = match std::env::var("MR_AIK_CONTESTANTS") {
            Ok(list) => CONTESTANTS
                .iter()
                .copied()
                .filter(|c| list.split(',').any(|x| x.trim() == *c))
                .collect(),
            Err(_) => CONTESTANTS.to_vec(),
        };
        let aik = if offered.contains(&"rust_aik") {
            Some(
                AnalyticIkSolver::new(
                    IkForm::Space,
                    &q.m,
                    &q.slist,
                    &q.lower,
                    &q.upper,
                    AnalyticIkOptions::default(),
                )
                .map_err(|e| format!("AnalyticIkSolver::new: {e}"))?,
            )
        } else {
            None
        };
        let ik = IkSolver::new(
            IkForm::Space,
            &q.m,
            &q.slist,
            &q.lower,
            &q.upper,
            IkOptions::default(),
        )
        .map_err(|e| format!("IkSolver::new: {e}"))?;
        let ikgeo = read_ikgeo(path, &q)?;
        Ok(Bench {
            q,
            aik,
            ik,
            ikgeo,
            offered,
        })
    }

    fn family(&self) -> String {
        self.aik
            .as_ref()
            .map(|s| s.family().name().to_string())
            .unwrap_or_else(|| "-".into())
    }

    /// Runs poses `first .. first + count` through `contestant`: (cpu_ns, wall_ns, lines,
    /// solutions).
    fn run(
        &mut self,
        contestant: &str,
        first: usize,
        count: usize,
        keep: bool,
    ) -> Result<(u64, u64, String, usize), String> {
        let n = self.q.n;
        let end = first
            .checked_add(count)
            .filter(|&e| e <= self.q.targets.len())
            .ok_or_else(|| {
                format!(
                    "poses {first}..{first}+{count} outside the {} poses",
                    self.q.targets.len()
                )
            })?;
        if !self.offered.contains(&contestant) {
            return Err(format!("unknown contestant '{contestant}'"));
        }
        let targets = &self.q.targets[first..end];
        let mut sols: Vec<Vec<[f64; 6]>> = Vec::new();
        let (cpu_ns, wall_ns) = match contestant {
            "rust_aik" => {
                let solver = self.aik.as_ref().expect("offered");
                let query = AnalyticIkQuery::default();
                let mut outs: Vec<Vec<AnalyticIkSolution>> =
                    (0..count).map(|_| Vec::with_capacity(8)).collect();
                let mut err = None;
                let w0 = Instant::now();
                let c0 = thread_cpu_ns();
                for (t, out) in targets.iter().zip(outs.iter_mut()) {
                    if let Err(e) = solver.solve_into(t, &query, out) {
                        err = Some(e);
                    }
                }
                let c1 = thread_cpu_ns();
                let wall = w0.elapsed().as_nanos() as u64;
                if let Some(e) = err {
                    return Err(format!("AnalyticIkSolver::solve_into: {e}"));
                }
                sols = outs
                    .iter()
                    .map(|o| o.iter().map(|s| s.theta).collect())
                    .collect();
                (c1 - c0, wall)
            }
            "rust_ik" => {
                let mut theta = vec![0.0; count * n];
                let mut ok = vec![false; count];
                let mut err = None;
                let w0 = Instant::now();
                let c0 = thread_cpu_ns();
                for (k, t) in targets.iter().enumerate() {
                    match self
                        .ik
                        .solve(t, &self.q.guess, &mut theta[k * n..(k + 1) * n])
                    {
                        Ok(r) => ok[k] = r.success,
                        Err(e) => err = Some(e),
                    }
                }
                let c1 = thread_cpu_ns();
                let wall = w0.elapsed().as_nanos() as u64;
                if let Some(e) = err {
                    return Err(format!("IkSolver::solve: {e}"));
                }
                for k in 0..count {
                    let mut v = Vec::new();
                    if ok[k] {
                        let mut s = [0.0; 6];
                        s[..n].copy_from_slice(&theta[k * n..(k + 1) * n]);
                        v.push(s);
                    }
                    sols.push(v);
                }
                (c1 - c0, wall)
            }
            "rust_ikgeo" => {
                let robot = &self.ikgeo.robot;
                let inputs = &self.ikgeo.inputs[first..end];
                let mut outs = Vec::with_capacity(count);
                let w0 = Instant::now();
                let c0 = thread_cpu_ns();
                for (r, p) in inputs {
                    outs.push(robot.ik(*r, *p));
                }
                let c1 = thread_cpu_ns();
                let wall = w0.elapsed().as_nanos() as u64;
                for o in &outs {
                    sols.push(
                        o.iter()
                            .map(|(q, _ls)| {
                                let mut s = [0.0; 6];
                                s.copy_from_slice(q.as_slice());
                                s
                            })
                            .collect(),
                    );
                }
                (c1 - c0, wall)
            }
            other => return Err(format!("unknown contestant '{other}'")),
        };
        let mean_us = wall_ns as f64 / 1e3 / count.max(1) as f64;
        let mut lines = String::new();
        let mut total = 0;
        for s in &sols {
            total += s.len();
            if !keep {
                continue; // a warm-up or an earlier pass: nothing to write
            }
            let _ = write!(lines, "{mean_us:.4} {}", s.len());
            for th in s {
                fmt_theta(&mut lines, &th[..n]);
            }
            lines.push('\n');
        }
        Ok((cpu_ns, wall_ns, lines, total))
    }
}

fn answer(bench: &mut Bench, line: &str) -> String {
    let words: Vec<&str> = line.split_whitespace().collect();
    match words.as_slice() {
        ["info"] => format!(
            "info family=rust contestants={} clock=CLOCK_THREAD_CPUTIME_ID queries={} n={} \
             aik_family={} ikgeo_family={} ik_geo_crate=0.1.2",
            bench.offered.join(","),
            bench.q.targets.len(),
            bench.q.n,
            bench.family(),
            bench.ikgeo.family
        ),
        ["list"] => format!("contestants {}", bench.offered.join(" ")),
        ["run", contestant, first, count, out] => {
            let (Ok(first), Ok(count)) = (first.parse::<usize>(), count.parse::<usize>()) else {
                return format!("err run: FIRST and COUNT must be counts, got '{first} {count}'");
            };
            match bench.run(contestant, first, count, *out != "-") {
                Ok((cpu, wall, lines, total)) => match append(out, &lines) {
                    Ok(()) => format!("ok {cpu} {wall} {total}"),
                    Err(e) => format!("err {e}"),
                },
                Err(e) => format!("err {e}"),
            }
        }
        _ => format!("err unknown command '{line}'"),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let result = match args.as_slice() {
        [_, flag, path] if flag == "--worker" => {
            Bench::new(path).and_then(|mut bench| serve(|line| answer(&mut bench, line)))
        }
        _ => {
            eprintln!("usage: mr_bench_aik --worker QUERIES");
            std::process::exit(2);
        }
    };
    if let Err(e) = result {
        println!("fail {e}");
        eprintln!("mr_bench_aik: {e}");
        std::process::exit(1);
    }
}
