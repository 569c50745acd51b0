//! What the Rust workers of `make bench-ik` (`src/main.rs`) and `make bench-aik`
//! (`bench/aik/rust`) share: the query file of `bench/ik/make_targets.py` (and
//! `bench/aik/make_poses.py`, the same format), the thread CPU clock and the worker loop of
//! `bench/ik/driver.py`'s line protocol.

use nalgebra::{DMatrix, Matrix4};
use std::io::{BufRead, Write};

/// One robot's query file: the chain, its limits, the guess and per query θ* and T(θ*).
pub struct Queries {
    /// Joints.
    pub n: usize,
    /// Limits.
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    /// The initial guess of the numerical solvers.
    pub guess: Vec<f64>,
    /// Home configuration.
    pub m: Matrix4<f64>,
    /// Space screws, 6×n.
    pub slist: DMatrix<f64>,
    /// The target poses.
    pub targets: Vec<Matrix4<f64>>,
    /// The joint vectors the targets were made from (n per query).
    pub thetas: Vec<f64>,
}

/// Reads a query file.
pub fn read(path: &str) -> Result<Queries, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut lines = text.lines();
    let mut row = 0usize;
    let mut nums = |count: Option<usize>| -> Result<Vec<f64>, String> {
        row += 1;
        let v = lines
            .next()
            .ok_or_else(|| format!("{path}: truncated at line {row}"))?
            .split_whitespace()
            .map(|x| {
                x.parse()
                    .map_err(|_| format!("{path}: line {row}: '{x}' is not a number"))
            })
            .collect::<Result<Vec<f64>, String>>()?;
        match count {
            Some(c) if v.len() != c => Err(format!(
                "{path}: line {row} has {} numbers, {c} expected",
                v.len()
            )),
            _ => Ok(v),
        }
    };
    let head = nums(Some(2))?;
    let (n, count) = (head[0] as usize, head[1] as usize);
    if n == 0 {
        return Err(format!("{path}: a chain of 0 joints"));
    }
    let lower = nums(Some(n))?;
    let upper = nums(Some(n))?;
    let guess = nums(Some(n))?;
    let m = Matrix4::from_row_slice(&nums(Some(16))?);
    let slist = DMatrix::from_row_slice(6, n, &nums(Some(6 * n))?);
    let mut thetas = Vec::with_capacity(count * n);
    let targets = (0..count)
        .map(|_| {
            nums(Some(n + 16)).map(|v| {
                thetas.extend_from_slice(&v[..n]);
                Matrix4::from_row_slice(&v[n..])
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok(Queries {
        n,
        lower,
        upper,
        guess,
        m,
        slist,
        targets,
        thetas,
    })
}

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}

/// Linux's `CLOCK_THREAD_CPUTIME_ID`.
const CLOCK_THREAD_CPUTIME_ID: i32 = 3;

/// The calling thread's CPU time in ns.
pub fn thread_cpu_ns() -> u64 {
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec (x86-64 / aarch64 Linux layout) and the
    // clock id is a constant the kernel knows.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

/// The worker loop: `ready`, then one answer line per command line until `quit` or the end
/// of stdin.
pub fn serve(mut answer: impl FnMut(&str) -> String) -> Result<(), String> {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let io = |e: std::io::Error| e.to_string();
    writeln!(out, "ready").map_err(io)?;
    out.flush().map_err(io)?;
    for line in std::io::stdin().lock().lines() {
        let line = line.map_err(io)?;
        if line.trim() == "quit" {
            break;
        }
        writeln!(out, "{}", answer(&line)).map_err(io)?;
        out.flush().map_err(io)?;
    }
    Ok(())
}

/// Appends `text` to the file `path` (`-`: discards it, a warm-up).
pub fn append(path: &str, text: &str) -> Result<(), String> {
    if path == "-" {
        return Ok(());
    }
    let mut file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| format!("{path}: {e}"))?;
    file.write_all(text.as_bytes())
        .map_err(|e| format!("{path}: {e}"))
}
