//! The interleaved benchmark's worker protocol, Rust side.
//!
//! `bench/driver.py` starts one worker process per contestant family, pins it to one CPU,
//! and speaks a line protocol on its stdin/stdout (the C++ workers of `bench/common/worker.hpp`
//! and the Python worker of `bench/python/worker.py` speak the same):
//!
//! - the worker first checks every contestant against the reference (check lines on stdout),
//!   then prints `ready` (or `fail <why>` and exits non-zero: nothing wrong is ever timed);
//! - `list` → `rows ROW:CONTESTANT ROW:CONTESTANT …` (a row is `<Robot>/<Function>`);
//! - `info` → `info key=value …` (what the worker knows about itself: counters, versions);
//! - `time ROW CONTESTANT K` → `ok NS CYCLES INSTRUCTIONS`: K calls, one per state in turn
//!   (each contestant keeps its place in the state cycle between blocks), the thread's CPU
//!   time per call in ns, and the user-space cycles and instructions per call from
//!   `perf_event_open` (`null` where the machine exposes no hardware counters);
//! - `quit` (or end of input) ends the worker.
//!
//! Anything the worker cannot answer gets `err <why>`.

use crate::thread_cpu_ns;
use std::io::{BufRead, Write};

/// One timed thing: a row (`<Robot>/<Function>`), a contestant name, and a block runner
/// that makes `k` calls on the next states in turn.
pub struct Contestant<'a> {
    /// `<Robot>/<Function>`, e.g. `UR5/FKinSpace`.
    pub row: String,
    /// The column, e.g. `rust`, `rust_model`, `capi`, `capi_model`.
    pub name: String,
    /// Makes `k` calls.
    pub run: Box<dyn FnMut(u64) + 'a>,
}

impl std::fmt::Debug for Contestant<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Contestant({}:{})", self.row, self.name)
    }
}

/// A contestant whose block calls `f(state)` on the states `0..count` in turn: the loop is
/// generic over `f`, so the only indirect call is one per block, not one per call.
pub fn looped<'a, F: FnMut(usize) + 'a>(
    row: &str,
    name: &str,
    count: usize,
    mut f: F,
) -> Contestant<'a> {
    assert!(count > 0, "no states");
    let mut i = 0usize;
    Contestant {
        row: row.to_string(),
        name: name.to_string(),
        run: Box::new(move |k| {
            for _ in 0..k {
                f(std::hint::black_box(i));
                i += 1;
                if i == count {
                    i = 0;
                }
            }
        }),
    }
}

/// `struct perf_event_attr` up to `PERF_ATTR_SIZE_VER5` (112 bytes); only the fields set
/// here are named, the rest stays zero.
#[repr(C)]
struct PerfEventAttr {
    type_: u32,
    size: u32,
    config: u64,
    sample_period: u64,
    sample_type: u64,
    read_format: u64,
    flags: u64,
    rest: [u64; 8],
}

const PERF_TYPE_HARDWARE: u32 = 0;
const PERF_COUNT_HW_CPU_CYCLES: u64 = 0;
const PERF_COUNT_HW_INSTRUCTIONS: u64 = 1;
const PERF_FLAG_FD_CLOEXEC: libc::c_ulong = 8;
// attr.flags bits: exclude_kernel (5) and exclude_hv (6): user-space counts only, which
// an unprivileged process may open at perf_event_paranoid ≤ 2.
const EXCLUDE_KERNEL_HV: u64 = (1 << 5) | (1 << 6);

/// The user-space cycle and instruction counters of the calling thread, when the machine
/// exposes them (a VM often does not).
#[derive(Debug)]
pub struct Counters {
    fds: Option<[libc::c_int; 2]>,
    /// Why there are none, when there are none.
    pub why_not: String,
}

fn open_counter(config: u64) -> Result<libc::c_int, String> {
    let attr = PerfEventAttr {
        type_: PERF_TYPE_HARDWARE,
        size: std::mem::size_of::<PerfEventAttr>() as u32,
        config,
        sample_period: 0,
        sample_type: 0,
        read_format: 0,
        flags: EXCLUDE_KERNEL_HV,
        rest: [0; 8],
    };
    // SAFETY: `attr` is a valid perf_event_attr of the size it states; pid 0 = this thread,
    // cpu −1 = any CPU, no group.
    let fd = unsafe {
        libc::syscall(
            libc::SYS_perf_event_open,
            &attr as *const PerfEventAttr,
            0 as libc::pid_t,
            -1 as libc::c_int,
            -1 as libc::c_int,
            PERF_FLAG_FD_CLOEXEC,
        )
    };
    if fd < 0 {
        return Err(format!(
            "perf_event_open: {}",
            std::io::Error::last_os_error()
        ));
    }
    Ok(fd as libc::c_int)
}

fn read_counter(fd: libc::c_int) -> u64 {
    let mut v = 0u64;
    // SAFETY: reads 8 bytes into `v` from a counter fd (read_format 0: the bare count).
    let n = unsafe { libc::read(fd, &mut v as *mut u64 as *mut libc::c_void, 8) };
    if n == 8 {
        v
    } else {
        0
    }
}

impl Counters {
    /// Opens both counters, or records why not.
    pub fn open() -> Self {
        match (
            open_counter(PERF_COUNT_HW_CPU_CYCLES),
            open_counter(PERF_COUNT_HW_INSTRUCTIONS),
        ) {
            (Ok(a), Ok(b)) => Self {
                fds: Some([a, b]),
                why_not: String::new(),
            },
            (a, b) => {
                for fd in [&a, &b].into_iter().flatten() {
                    // SAFETY: an fd this function opened, closed once.
                    unsafe { libc::close(*fd) };
                }
                Self {
                    fds: None,
                    why_not: a.err().or(b.err()).unwrap_or_default(),
                }
            }
        }
    }

    /// (cycles, instructions) so far, if counted.
    pub fn read(&self) -> Option<(u64, u64)> {
        self.fds.map(|[a, b]| (read_counter(a), read_counter(b)))
    }
}

impl Drop for Counters {
    fn drop(&mut self) {
        if let Some(fds) = self.fds {
            for fd in fds {
                // SAFETY: fds opened by `Counters::open`, closed once.
                unsafe { libc::close(fd) };
            }
        }
    }
}

fn per_call(v: Option<f64>) -> String {
    v.map_or_else(|| "null".to_string(), |x| format!("{x:.3}"))
}

/// Runs the protocol on stdin/stdout until `quit` or end of input. `info` is the worker's
/// self-description (space-separated `key=value`, no newlines).
pub fn serve(mut contestants: Vec<Contestant<'_>>, info: &str) {
    let counters = Counters::open();
    let counters_info = if counters.fds.is_some() {
        "counters=perf_event_open".to_string()
    } else {
        format!(
            "counters=none counters_why={}",
            counters.why_not.replace(' ', "_")
        )
    };
    let stdin = std::io::stdin();
    let mut out = std::io::stdout().lock();
    writeln!(out, "ready").ok();
    out.flush().ok();
    for line in stdin.lock().lines() {
        let Ok(line) = line else { break };
        let words: Vec<&str> = line.split_whitespace().collect();
        let reply = match words.as_slice() {
            ["quit"] => break,
            ["list"] => {
                let rows: Vec<String> = contestants
                    .iter()
                    .map(|c| format!("{}:{}", c.row, c.name))
                    .collect();
                format!("rows {}", rows.join(" "))
            }
            ["info"] => format!("info {info} {counters_info}"),
            ["time", row, name, k] => match (
                contestants
                    .iter_mut()
                    .find(|c| c.row == *row && c.name == *name),
                k.parse::<u64>(),
            ) {
                (Some(c), Ok(k)) if k > 0 => {
                    let c0 = counters.read();
                    let t0 = thread_cpu_ns();
                    (c.run)(k);
                    let t1 = thread_cpu_ns();
                    let c1 = counters.read();
                    let kf = k as f64;
                    let (cy, ins) = match (c0, c1) {
                        (Some((a0, b0)), Some((a1, b1))) => (
                            Some(a1.saturating_sub(a0) as f64 / kf),
                            Some(b1.saturating_sub(b0) as f64 / kf),
                        ),
                        _ => (None, None),
                    };
                    format!(
                        "ok {:.3} {} {}",
                        (t1 - t0) as f64 / kf,
                        per_call(cy),
                        per_call(ins)
                    )
                }
                (None, _) => format!("err no contestant {name} on row {row}"),
                _ => format!("err bad call count {k}"),
            },
            _ => format!("err unknown command: {line}"),
        };
        writeln!(out, "{reply}").ok();
        out.flush().ok();
    }
}
