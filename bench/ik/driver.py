#!/usr/bin/env python3
"""make bench-ik's driver: every IK contestant timed on the same chunk of queries, round after round.

The contestants live in persistent worker processes, one per family, all pinned to one CPU,
each started on one robot's query file (bench/ik/make_targets.py) and answering, on stdin and
stdout, the line protocol of bench/ik/rust/src/main.rs:

  rust  target/release/mr_bench_ik --worker QUERIES        rust, ikin_space
  cpp   build/bench/ik/bench_ik --worker QUERIES           cpp, capi, kdl
  rtb   build/bench/ik/venv/bin/python bench_rtb.py --worker QUERIES   rtb_lm

make bench-aik runs it too (--robots UR5 PUMA560, --targets-dir build/bench/aik), with the
workers of bench/aik (rust_aik, rust_ik, rust_ikgeo; cpp_aik; capi_aik; py_aik, py_ikgeo):
the same protocol, SOLVED then counting the solutions returned.

Method. Per robot, the N queries are cut into R contiguous chunks, one per round. After one
untimed warm-up chunk per contestant (the first --warmup queries), in every round each
contestant solves that round's chunk (--passes times back to back, its time their mean),
in an order shuffled per round (random.Random(seed),
recorded), so the contestants' times of one round are taken within a second or so of each
other and a drift of the machine's speed hits them alike. Per round and contestant the
worker reports the thread CPU time of the chunk and the wall time of each query. The union
of the rounds is the full query set, so every contestant's per-query results (and so its
success rate, decided by bench/ik/report.py) are those of a one-pass run. A run is cut into
--segments segments; before each segment after the first, every worker is restarted and
warmed up again (a process's memory placement is fixed at its start and can favour one
contestant for as long as it lives), so a run averages over that many process starts.

Refuses to time (exit 3) when the 1-minute load average is above --max-load
($MR_BENCH_MAX_LOAD, default 0.5) and does not fall under it within --settle seconds
($MR_BENCH_SETTLE, default 300). A worker that fails, dies, or stays silent for longer than
the timeouts below stops the run (exit 1).

Writes, into --out-dir: <robot>.<contestant>.txt (one "time_us success θ…" line per query, in
query order, what report.py reads) and rounds.json (the machine, the method, and per robot and
round the chunk, the order, and every contestant's CPU and wall time and reported successes).
"""
import argparse
import json
import os
import platform
import random
import shlex
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from benchlib import (LineWorker, WorkerError, cpu_times, first_line,  # noqa: E402
                      machine as machine_base, others_busy, wait_for_quiet)

READY_TIMEOUT_S = 300
REPLY_TIMEOUT_S = 900


class Worker(LineWorker):
    """One persistent worker process on one query file, pinned to `cpu`."""

    def __init__(self, family, cmd, cpu, env):
        super().__init__(family, cmd, cpu, env)
        line = self.line(READY_TIMEOUT_S, "to read its queries").strip()
        if line != "ready":
            rc = self.proc.wait()
            raise WorkerError(f"{family} worker ({shlex.join(cmd)}) did not start "
                              f"(status {rc}): {line or 'no output'}")
        self.info = dict(kv.split("=", 1) for kv in self.ask("info").split()[1:] if "=" in kv)
        self.contestants = self.ask("list").split()[1:]

    def ask(self, line):
        reply = self.request(line, REPLY_TIMEOUT_S)
        if not reply.startswith(("ok", "info", "contestants")):
            raise WorkerError(f"{self.family} worker: {reply} (on '{line}')")
        return reply

    def run(self, contestant, first, count, out):
        """(cpu_ns, wall_ns, solved) of one chunk."""
        _, cpu, wall, solved = self.ask(f"run {contestant} {first} {count} {out}").split()
        return int(cpu), float(wall), int(solved)


def machine(cpu):
    """The CPU model and reported frequency of the pinned CPU, the load, compiler versions."""
    info = machine_base(cpu)
    info["kdl"] = first_line(["dpkg-query", "-W", "-f", "${Version}", "liborocos-kdl-dev"])
    info["python_driver"] = platform.python_version()
    return info


def query_count(path):
    with open(path) as f:
        n, count = (int(x) for x in f.readline().split())
    return n, count


def chunks(count, rounds):
    """`rounds` contiguous (first, count) chunks covering 0..count, sizes differing by ≤ 1."""
    base, extra = divmod(count, rounds)
    out, first = [], 0
    for r in range(rounds):
        size = base + (r < extra)
        out.append((first, size))
        first += size
    return out


def default_rounds(count):
    """About 100 queries a round, at least 10 rounds and at most 200 (never more than queries)."""
    return max(1, min(count, max(10, min(200, count // 100))))


def bench_robot(robot, args, cpu, env, rng):
    """Every round of one robot; returns its record for rounds.json."""
    path = os.path.join(args.targets_dir, f"targets_{robot}.txt")
    n, count = query_count(path)
    if count < 1:
        raise WorkerError(f"{path}: no queries")
    rounds = args.rounds or default_rounds(count)
    rounds = max(1, min(rounds, count))
    segments = args.segments or (3 if rounds >= 30 else 1)
    segments = max(1, min(segments, rounds))
    per_segment = -(-rounds // segments)
    warm = min(args.warmup, count)
    plan = chunks(count, rounds)
    workers, owner = [], {}

    def start():
        for w in workers:
            w.close()
        workers.clear()
        owner.clear()
        for spec in args.worker:
            family, _, cmd = spec.partition("=")
            argv = [a.replace("{queries}", path) for a in shlex.split(cmd)]
            w = Worker(family, argv, cpu, env)
            workers.append(w)
            for c in w.contestants:
                if c in owner:
                    raise WorkerError(f"contestant {c} offered by {owner[c].family} and {family}")
                owner[c] = w
        for c, w in owner.items():  # warm-up: one untimed chunk each
            w.run(c, 0, warm, "-")

    outs = {}
    record = {"queries": count, "n": n, "targets": os.path.abspath(path), "rounds": [],
              "segments": segments, "warmup_queries": warm,
              "load_1min_start": os.getloadavg()[0]}
    t0 = time.monotonic()
    busy0 = None
    try:
        start()
        busy0 = cpu_times()  # after the workers' start-up: the other CPUs while timing
        record["contestants"] = list(owner)
        record["workers"] = {w.family: w.info for w in workers}
        for c in owner:
            outs[c] = os.path.join(args.out_dir, f"{robot}.{c}.txt")
            if os.path.exists(outs[c]):
                os.remove(outs[c])
        print(f"=== {robot}: {count} queries (n = {n}) in {rounds} rounds of about "
              f"{count // rounds} ({segments} worker segment(s)), contestants "
              f"{', '.join(owner)}, pinned to CPU {cpu}", flush=True)
        for r, (first, size) in enumerate(plan):
            if r and r % per_segment == 0:
                print(f"  restarting the workers for segment {r // per_segment + 1} of "
                      f"{segments}", flush=True)
                start()
            order = list(owner)
            rng.shuffle(order)
            entry = {"first": first, "count": size, "order": order, "cpu_ns": {}, "wall_ns": {},
                     "solved": {}, "t_s": round(time.monotonic() - t0, 3)}
            for c in order:
                # --passes P: the chunk P times back to back (the last one's results kept),
                # the times their mean: a chunk of fast calls then outlasts the clock's and the
                # process switch's noise.
                cpu_ns = wall_ns = 0
                for p in range(args.passes):
                    pass_cpu, pass_wall, solved = owner[c].run(
                        c, first, size, outs[c] if p == args.passes - 1 else "-")
                    cpu_ns += pass_cpu  # (not `cpu`: start() pins the workers to that)
                    wall_ns += pass_wall
                entry["cpu_ns"][c] = cpu_ns if args.passes == 1 else cpu_ns / args.passes
                entry["wall_ns"][c] = wall_ns if args.passes == 1 else wall_ns / args.passes
                entry["solved"][c] = solved
            record["rounds"].append(entry)
            if (r + 1) % max(1, rounds // 10) == 0 or r + 1 == rounds:
                print(f"  round {r + 1}/{rounds} ({time.monotonic() - t0:.0f} s)", flush=True)
    finally:
        for w in workers:
            w.close()
    record["timed_seconds"] = time.monotonic() - t0
    record["load_1min_end"] = os.getloadavg()[0]
    # How busy the CPUs other than the pinned one were (they share its caches and memory
    # bandwidth; the load average does not show it).
    record["other_cpus_busy_pct"] = others_busy(busy0, cpu_times(), cpu)
    for c, p in outs.items():
        with open(p) as f:
            lines = sum(1 for _ in f)
        if lines != count:
            raise WorkerError(f"{p}: {lines} result lines for {count} queries")
    return record


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets-dir", default=os.path.join(root, "build", "bench", "ik"),
                    help="where targets_<robot>.txt are")
    ap.add_argument("--out-dir", default=None, help="where to write (default: --targets-dir)")
    ap.add_argument("--robots", nargs="+", default=["UR5", "Panda"],
                    help="the robots, each with its targets_<robot>.txt (make bench-aik: UR5 PUMA560)")
    ap.add_argument("--worker", action="append", default=[], metavar="FAMILY=COMMAND",
                    help="a worker family and its command line, {queries} standing for the "
                         "query file (repeatable)")
    ap.add_argument("--rounds", type=int, default=None,
                    help="rounds per robot (default: about 100 queries a round, 10 to 200)")
    ap.add_argument("--segments", type=int, default=None,
                    help="worker restarts per robot, evenly spread (default 3; 1 under 30 rounds)")
    ap.add_argument("--warmup", type=int, default=20, help="queries of the untimed warm-up")
    ap.add_argument("--passes", type=int, default=1,
                    help="times each contestant solves a round's chunk, back to back; its time "
                         "is their mean (default 1; make bench-aik: calls of a microsecond)")
    ap.add_argument("--seed", type=int, default=None,
                    help="seed of the per-round shuffles (default: drawn from the clock; recorded)")
    ap.add_argument("--cpu", type=int, default=int(os.environ.get("IK_CPU", "1")),
                    help="the CPU every worker is pinned to ($IK_CPU, default 1)")
    ap.add_argument("--max-load", type=float,
                    default=float(os.environ.get("MR_BENCH_MAX_LOAD", "0.5")),
                    help="refuse to time above this 1-minute load average ($MR_BENCH_MAX_LOAD)")
    ap.add_argument("--settle", type=float,
                    default=float(os.environ.get("MR_BENCH_SETTLE", "300")),
                    help="seconds to wait for the load to fall under --max-load ($MR_BENCH_SETTLE)")
    args = ap.parse_args()
    args.out_dir = args.out_dir or args.targets_dir
    if not args.worker:
        ap.error("no --worker given")
    if args.passes < 1:
        ap.error("--passes must be at least 1")
    if args.rounds is not None and args.rounds < 1:
        ap.error("--rounds must be at least 1")
    if args.cpu not in os.sched_getaffinity(0):
        ap.error(f"CPU {args.cpu} is not available to this process "
                 f"(available: {sorted(os.sched_getaffinity(0))})")
    seed = args.seed if args.seed is not None else time.time_ns() % (1 << 31)
    os.makedirs(args.out_dir, exist_ok=True)

    if not wait_for_quiet("ik/driver.py", args.max_load, args.settle):
        return 3
    mach = machine(args.cpu)
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    rng = random.Random(seed)
    doc = {"format": 1, "machine": mach,
           "method": {"schedule": "interleaved", "seed": seed, "max_load": args.max_load,
                      "warmup_queries": args.warmup, "rounds_requested": args.rounds,
                      "passes": args.passes,
                      "clock": "per round: the worker thread's CPU time over the chunk "
                               "(CLOCK_THREAD_CPUTIME_ID, Python time.thread_time_ns); per "
                               "query: wall time (steady clock)",
                      "judged_on": "the median over rounds of the per-round ratio of the "
                                   "two contestants' CPU time on the same chunk",
                      "workers": args.worker},
           "robots": {}}
    try:
        for robot in args.robots:
            doc["robots"][robot] = bench_robot(robot, args, args.cpu, env, rng)
    except (WorkerError, OSError, ValueError) as e:
        print(f"ik/driver.py: {e}", file=sys.stderr)
        return 1
    mach["load_1min_end"] = os.getloadavg()[0]
    out = os.path.join(args.out_dir, "rounds.json")
    with open(out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    total = sum(r["timed_seconds"] for r in doc["robots"].values())
    print(f"timed {', '.join(doc['robots'])} in {total:.0f} s (seed {seed}); wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
