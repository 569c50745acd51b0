#!/usr/bin/env python3
"""Interleaved benchmark driver: every contestant of a row timed in alternation, round after round.

The contestants live in persistent worker processes, one per family, each pinned to the
same CPU, each speaking the line protocol of bench/common/worker.hpp on stdin/stdout:

  rust       target/release/mr_bench_worker              rust, rust_model, capi, capi_model
                                                          (rust_model_fd on the derivative rows)
  cpp        build/bench/cmake/bench/mr_cpp_bench --worker   cpp, cpp_model
  pinocchio  build/bench/pinocchio/pinocchio_bench --worker  pinocchio (.local/.world variants)
  python     bench/python/worker.py                      python, python_rs (when importable)

A worker checks all of its contestants against the Python reference's outputs before it
says "ready"; one that fails stops the run (exit 1): nothing wrong is ever timed.

Method. After a warm-up, each (row, contestant) gets a call count K so that one block takes
about --block-ms. Then, per round, the rows come in a shuffled order and, within a row, its
contestants in a shuffled order, each timing one block of K calls (the thread's CPU time;
cycles and instructions where the machine exposes hardware counters). Every contestant of
a row is so timed within a few tens of milliseconds of the others, in every round, and a
drift of the machine's speed hits all of them alike. Per row, a ratio a/b is computed in
every round and the median of those per-round ratios is reported, with its quartiles; a
column's time is the median of its blocks. A contestant with variants ("pinocchio.local",
"pinocchio.world") counts, in each round, as its fastest variant.

--schedule sequential times instead each contestant's blocks back to back, one contestant
after the other (the shape of the older one-harness-at-a-time method, kept to measure what
interleaving gains); its ratios are then ratios of medians from different time windows.

Refuses to time (exit 3) when the 1-minute load average is above --max-load
($MR_BENCH_MAX_LOAD, default 0.5) and does not fall under it within --settle seconds
($MR_BENCH_SETTLE, default 300: a build or a previous run just before lifts the average for
a minute or two): on a busy machine the numbers measure the other work.

Writes --out (JSON): the machine (CPU model, reported frequency, load, kernel, compiler and
library versions), the method, every block's time, and per row the column medians and the
ratio statistics. bench/compare.py turns it into compare.json / compare.md / compare.svg.
"""
import argparse
import json
import math
import os
import platform
import random
import shlex
import statistics
import sys
import time

from benchlib import LineWorker, WorkerError, cpu_times, machine, others_busy, wait_for_quiet

# Ratios reported per row (numerator, denominator), where both columns exist on the row.
RATIOS = (
    ("rust", "pinocchio"),
    ("cpp", "rust"),
    ("capi", "rust"),
    ("python", "rust"),
    ("python_rs", "rust"),
    ("python", "python_rs"),
    ("rust_model", "pinocchio"),
    ("cpp_model", "pinocchio"),
    ("cpp_model", "rust_model"),
    ("capi_model", "rust_model"),
    # The derivative rows: our own central differences over the Model against the analytic
    # derivatives (what the analytic derivatives gain).
    ("rust_model_fd", "rust_model"),
)

# The full run and the quick one: rounds, block length in ms, worker-process segments.
FULL = (300, 10.0, 3)
QUICK = (24, 4.0, 1)
# Relative standard error of a median ratio that makes three runs agree within ±10 %
# (3 % per run: the largest of three deviations stays below ±10 % with high probability).
TARGET_SE = 0.03


# How long a worker may take to check its contestants and say "ready", and to answer one
# request: a worker silent for longer is stuck, and the run stops instead of hanging.
READY_TIMEOUT_S = 600
REPLY_TIMEOUT_S = 120


class Worker(LineWorker):
    """One persistent worker process, pinned to `cpu`: it checks its contestants, then says
    "ready", and answers "time" requests (bench/common/worker.hpp)."""

    def __init__(self, family, cmd, cpu, env, log):
        super().__init__(family, cmd, cpu, env)
        self.checks = []
        while True:
            line = self.line(READY_TIMEOUT_S, "to finish its checks")
            if not line:
                rc = self.proc.wait()
                raise WorkerError(f"{family} worker ({shlex.join(cmd)}) exited with status {rc} "
                                  "before it was ready; not timing")
            line = line.rstrip("\n")
            if line == "ready":
                break
            if line.startswith("fail"):
                self.proc.wait()
                raise WorkerError(f"{family} worker: {line[5:]}")
            self.checks.append(line)
            print(f"  [{family}] {line}", file=log)
        self.info = dict(kv.split("=", 1) for kv in self.ask("info").split()[1:] if "=" in kv)
        self.rows = [tuple(x.rsplit(":", 1)) for x in self.ask("list").split()[1:]]

    def ask(self, line):
        reply = self.request(line, REPLY_TIMEOUT_S)
        if reply.startswith("err"):
            raise WorkerError(f"{self.family} worker: {reply} (on '{line}')")
        return reply

    def time(self, row, contestant, k):
        """(ns, cycles, instructions) per call over k calls."""
        _, ns, cy, ins = self.ask(f"time {row} {contestant} {k}").split()
        val = lambda s: None if s == "null" else float(s)  # noqa: E731
        return float(ns), val(cy), val(ins)


def quantiles(xs):
    """(q1, median, q3) of a non-empty list."""
    if len(xs) == 1:
        return xs[0], xs[0], xs[0]
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return q[0], statistics.median(xs), q[2]


def ratio_stats(per_round):
    q1, med, q3 = quantiles(per_round)
    iqr_rel = (q3 - q1) / med if med else None
    # Standard error of a median ≈ 1.2533·σ/√n, with σ ≈ IQR/1.349 for a normal spread.
    se_rel = 1.2533 * (iqr_rel / 1.349) / math.sqrt(len(per_round)) if iqr_rel is not None else None
    need = math.ceil((1.2533 * iqr_rel / 1.349 / TARGET_SE) ** 2) if iqr_rel is not None else None
    return {"median": med, "q1": q1, "q3": q3, "iqr_rel": iqr_rel, "se_rel": se_rel,
            "rounds": len(per_round), "rounds_for_10pct": need}


def column_of(contestant):
    return contestant.split(".", 1)[0]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--states", default=os.path.join(root, "build", "bench", "states.json"))
    ap.add_argument("--out", default=os.path.join(root, "build", "bench", "results.json"))
    ap.add_argument("--worker", action="append", default=[], metavar="FAMILY=COMMAND",
                    help="a worker family and its command line (repeatable)")
    ap.add_argument("--quick", action="store_true",
                    default=os.environ.get("MR_BENCH_QUICK") == "1",
                    help=f"{QUICK[0]} rounds of {QUICK[1]:g} ms blocks (default with MR_BENCH_QUICK=1)")
    ap.add_argument("--rounds", type=int, help=f"rounds (default {FULL[0]}, quick {QUICK[0]})")
    ap.add_argument("--block-ms", type=float, help=f"block length (default {FULL[1]:g}, quick {QUICK[1]:g})")
    ap.add_argument("--max-load", type=float,
                    default=float(os.environ.get("MR_BENCH_MAX_LOAD", "0.5")),
                    help="refuse to time above this 1-minute load average ($MR_BENCH_MAX_LOAD)")
    ap.add_argument("--settle", type=float,
                    default=float(os.environ.get("MR_BENCH_SETTLE", "300")),
                    help="seconds to wait for the load to fall under --max-load before "
                         "refusing ($MR_BENCH_SETTLE, default 300)")
    ap.add_argument("--cpu", type=int, default=None,
                    help="the CPU every worker is pinned to ($MR_BENCH_CPU; default the last one)")
    ap.add_argument("--schedule", choices=("interleaved", "sequential"), default="interleaved")
    ap.add_argument("--segments", type=int, default=None,
                    help=f"restart the workers this many times per run, evenly spread "
                         f"(default {FULL[2]}, quick {QUICK[2]})")
    ap.add_argument("--rows", default=None, help="only rows containing this text (e.g. UR5/)")
    ap.add_argument("--seed", type=int, default=None, help="seed of the shuffles (default: time)")
    ap.add_argument("--check-only", action="store_true",
                    help="start the workers (they run their checks) and stop")
    args = ap.parse_args()

    rounds, block_ms, segments_default = QUICK if args.quick else FULL
    args.segments = args.segments or segments_default
    rounds = args.rounds or rounds
    block_ms = args.block_ms or block_ms
    cpus = sorted(os.sched_getaffinity(0))
    cpu = args.cpu if args.cpu is not None else int(os.environ.get("MR_BENCH_CPU", cpus[-1]))

    # A build or a previous run just before lifts the 1-minute average for a minute or two:
    # wait for it to settle, then refuse if it has not.
    if not args.check_only and not wait_for_quiet("driver.py", args.max_load, args.settle):
        return 3

    # A fixed hash seed: the Python workers' dict and set layouts (and so their speed) are
    # then the same in every worker process, run after run.
    env = dict(os.environ, MR_BENCH_STATES=os.path.abspath(args.states), PYTHONHASHSEED="0")
    log = sys.stdout
    mach = machine(cpu)
    mach["python"] = platform.python_version()
    try:
        import numpy
        mach["numpy"] = numpy.__version__
    except ImportError:
        mach["numpy"] = None
    workers, owner = [], {}

    def start_workers():
        """Starts every worker (each checks its contestants first); fills workers, owner."""
        workers.clear()
        owner.clear()
        for spec in args.worker:
            family, _, cmd = spec.partition("=")
            print(f"starting the {family} worker (checks first): {cmd}", file=log)
            w = Worker(family, shlex.split(cmd), cpu, env, log)
            workers.append(w)
            for row, c in w.rows:
                if args.rows is None or args.rows in row:
                    owner[(row, c)] = w
            print(f"  {family}: {len(w.checks)} check lines, all ok; "
                  f"{len(w.rows)} contestants; {w.info}", file=log)

    try:
        start_workers()
        if args.check_only:
            return 0
        mach["workers"] = {w.family: w.info for w in workers}
        rows = {}
        for row, c in owner:
            rows.setdefault(row, []).append(c)

        # Warm-up and calibration: K calls make one block of about block_ms.
        block_ns = block_ms * 1e6
        k_of = {}
        t_start = time.monotonic()
        for (row, c), w in owner.items():
            k = 1
            while True:
                ns, _, _ = w.time(row, c, k)
                if ns * k >= block_ns / 2 or k >= 1 << 24:
                    break
                k = max(2 * k, min(1 << 24, math.ceil(block_ns / 2 / max(ns, 0.1))))
            k_of[(row, c)] = max(1, round(block_ns / max(ns, 0.1)))
            w.time(row, c, k_of[(row, c)])  # one full block, untimed: warm caches
        per_round = block_ms * len(owner) / 1e3
        print(f"calibrated {len(owner)} contestants on {len(rows)} rows in "
              f"{time.monotonic() - t_start:.1f} s; {rounds} rounds of about {per_round:.1f} s "
              f"({args.schedule}, blocks of {block_ms:g} ms, pinned to CPU {cpu})", file=log)

        segments = max(1, min(args.segments, rounds)) if args.schedule == "interleaved" else 1
        per_segment = math.ceil(rounds / segments)
        rng = random.Random(args.seed)
        blocks = {key: [] for key in owner}
        t0 = time.monotonic()
        stat0 = cpu_times()
        if args.schedule == "interleaved":
            for r in range(rounds):
                if r and r % per_segment == 0:
                    # A new segment: fresh worker processes (a process's memory placement
                    # and code alignment are fixed at its start and can favour one
                    # contestant for as long as it lives), warmed up again.
                    for w in workers:
                        w.close()
                    print(f"  restarting the workers for segment {r // per_segment + 1} of "
                          f"{segments}", file=log)
                    start_workers()
                    for (row, c), w in owner.items():
                        w.time(row, c, k_of[(row, c)])
                order = list(rows)
                rng.shuffle(order)
                for row in order:
                    cs = list(rows[row])
                    rng.shuffle(cs)
                    for c in cs:
                        blocks[(row, c)].append(owner[(row, c)].time(row, c, k_of[(row, c)]))
                if (r + 1) % max(1, rounds // 10) == 0:
                    print(f"  round {r + 1}/{rounds} ({time.monotonic() - t0:.0f} s)", file=log)
        else:
            for w in workers:
                for (row, c), ow in owner.items():
                    if ow is w:
                        for _ in range(rounds):
                            blocks[(row, c)].append(w.time(row, c, k_of[(row, c)]))
                print(f"  {w.family} done ({time.monotonic() - t0:.0f} s)", file=log)
        elapsed = time.monotonic() - t0
    except WorkerError as e:
        print(f"driver.py: {e}", file=sys.stderr)
        return 1
    finally:
        for w in workers:
            w.close()

    mach["load_1min_end"] = os.getloadavg()[0]
    mach["other_cpus_busy_pct"] = others_busy(stat0, cpu_times(), cpu)
    out_rows = {}
    for row, cs in rows.items():
        cols, winners = {}, {}
        for c in cs:
            col = column_of(c)
            cols.setdefault(col, []).append(c)
        series, entry = {}, {"columns": {}, "ratios": {}}
        cyc_series = {}
        for col, variants in cols.items():
            picked = []
            for i in range(rounds):
                best = min(variants, key=lambda v: blocks[(row, v)][i][0])
                picked.append(blocks[(row, best)][i])
                if len(variants) > 1:
                    winners[best] = winners.get(best, 0) + 1
            ns = [b[0] for b in picked]
            series[col] = ns
            q1, med, q3 = quantiles(ns)
            cyc = [b[1] for b in picked if b[1] is not None]
            ins = [b[2] for b in picked if b[2] is not None]
            if len(cyc) == rounds:
                cyc_series[col] = cyc
            entry["columns"][col] = {
                "ns": med, "q1_ns": q1, "q3_ns": q3,
                "cycles": statistics.median(cyc) if cyc else None,
                "instructions": statistics.median(ins) if ins else None,
                "calls_per_block": {v: k_of[(row, v)] for v in variants},
                "blocks_ns": ns,
            }
        if winners:
            entry["variant_wins"] = winners
        for a, b in RATIOS:
            if a in series and b in series:
                if args.schedule == "interleaved":
                    st = ratio_stats([x / y for x, y in zip(series[a], series[b])])
                else:
                    # Different time windows: only a ratio of medians is meaningful.
                    st = {"median": statistics.median(series[a]) / statistics.median(series[b]),
                          "q1": None, "q3": None, "iqr_rel": None, "se_rel": None,
                          "rounds": rounds, "rounds_for_10pct": None}
                entry["ratios"][f"{a}/{b}"] = st
                if a in cyc_series and b in cyc_series:
                    entry.setdefault("cycle_ratios", {})[f"{a}/{b}"] = ratio_stats(
                        [x / y for x, y in zip(cyc_series[a], cyc_series[b]) if y])
        out_rows[row] = entry

    counters = any(w.info.get("counters") == "perf_event_open" for w in workers)
    doc = {
        "format": 1,
        "machine": mach,
        "method": {
            "schedule": args.schedule, "rounds": rounds, "block_ms": block_ms,
            "segments": segments,
            "quick": bool(args.quick), "seed": args.seed, "max_load": args.max_load,
            "timed_seconds": elapsed, "clock": "thread CPU time (CLOCK_THREAD_CPUTIME_ID)",
            "counters": "perf_event_open (user-space cycles, instructions)" if counters else
                        "none: " + "; ".join(f"{w.family}: {w.info.get('counters_why', '?')}"
                                             for w in workers),
            "judged_on": "the median of the per-round time ratios (interleaved); cycle ratios, "
                         "where counted, are reported beside them",
        },
        "states": os.path.abspath(args.states),
        "checks": {w.family: w.checks for w in workers},
        "rows": out_rows,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print(f"timed {rounds} rounds in {elapsed:.0f} s; wrote {args.out}", file=log)
    return 0


if __name__ == "__main__":
    sys.exit(main())
