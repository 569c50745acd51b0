#!/usr/bin/env python3
"""make bench-ik-stability: the interleaved IK benchmark several times, every ratio side by side.

    stability.py --runs 3 --targets-dir build/bench/ik --out-dir build/bench/ik-stability \\
        -- <bench/ik/driver.py command ...>

Runs the driver command --runs times, one after the other, each with --out-dir
<out-dir>/run-<i> (the results, rounds.json, and ik.json/md/svg from bench/ik/report.py), then
prints, per robot and ratio, the median of the per-round ratios of every run side by side, their
largest deviation from the runs' median, and whether they repeat within ±10 %. For a ratio that
does not, it says why, from the runs' own spreads: either each run's median is too uncertain
for its number of rounds, or the runs differ beyond that uncertainty (the machine changed
between runs; it names the contestant whose own time moved). Writes the table to
<out-dir>/stability.md too. --report-only prints it again from the runs already there.

Each run's driver waits for the load that the previous run left to settle under its threshold.
Exit status: 0 when every run completed (whatever the verdicts), non-zero when one failed or
was refused.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

TOLERANCE = 0.10


def own_moves(runs, robot, name):
    """How far each of the ratio's two contestants' own time per query moved across the runs."""
    parts = []
    for c in name.split("/"):
        ts = [r["robots"][robot][c]["round_us"]["median"] for r in runs
              if "round_us" in r["robots"].get(robot, {}).get(c, {})]
        if len(ts) == len(runs):
            m = statistics.median(ts)
            parts.append((max(abs(t / m - 1) for t in ts), c))
    parts.sort(reverse=True)
    return ", ".join(f"{c}'s own time moved by up to {100 * d:.0f} %" for d, c in parts)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--targets-dir", required=True, help="where targets_<robot>.txt are")
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--report-only", action="store_true",
                    help="time nothing: print the table of the runs already in --out-dir")
    ap.add_argument("driver", nargs=argparse.REMAINDER, help="-- and the driver command line")
    args = ap.parse_args()
    cmd = args.driver[1:] if args.driver[:1] == ["--"] else args.driver
    if not cmd and not args.report_only:
        ap.error("no driver command given (after --)")
    if args.runs < 2:
        ap.error("--runs must be at least 2")
    runs = []
    for i in range(1, args.runs + 1):
        d = os.path.join(args.out_dir, f"run-{i}")
        if not args.report_only:
            os.makedirs(d, exist_ok=True)
            print(f"=== run {i} of {args.runs} ===", flush=True)
            rc = subprocess.call(cmd + ["--targets-dir", args.targets_dir, "--out-dir", d])
            if rc != 0:
                print(f"ik/stability.py: run {i} failed (status {rc}); stopping", file=sys.stderr)
                return rc
            rc = subprocess.call([sys.executable, os.path.join(here, "report.py"), "--dir", d,
                                  "--targets-dir", args.targets_dir, "--out-dir", d, "--quiet"])
            if rc != 0:
                return rc
        try:
            with open(os.path.join(d, "ik.json")) as f:
                runs.append(json.load(f))
        except OSError as e:
            print(f"ik/stability.py: {e}", file=sys.stderr)
            return 1
        if "ratios" not in runs[-1]:
            print(f"ik/stability.py: {d}/ik.json has no interleaved ratios", file=sys.stderr)
            return 1

    m = runs[0]["machine"]
    rd = runs[0]["rounds"]
    lines = [f"# IK benchmark repeatability: {len(runs)} runs", "",
             f"CPU: {m.get('cpu_model')} ({m.get('cpu_mhz')} MHz reported), pinned to CPU "
             f"{m.get('pinned_cpu')}; " +
             "; ".join(f"{robot} {r['rounds']} rounds of about "
                       f"{r['queries_per_round']['max']} queries" for robot, r in rd.items()) +
             "; load at the runs' starts: " +
             ", ".join(f"{r['machine']['load_1min_start']:.2f}" for r in runs) +
             "; seeds: " + ", ".join(str(r["method"]["seed"]) for r in runs) + ".", "",
             "| robot | ratio | " + " | ".join(f"run {i + 1}" for i in range(len(runs))) +
             " | max deviation | verdict |",
             "|---|---|" + "---:|" * len(runs) + "---:|---|"]
    total = good = 0
    notes = []
    for robot, ratios in runs[0]["ratios"].items():
        for name in ratios:
            sts = [r["ratios"].get(robot, {}).get(name) for r in runs]
            if any(s is None for s in sts):
                continue
            meds = [s["median"] for s in sts]
            centre = statistics.median(meds)
            dev = max(abs(x / centre - 1) for x in meds) if centre else float("inf")
            ok = dev <= TOLERANCE
            total += 1
            good += ok
            lines.append(f"| {robot} | {name} | " + " | ".join(f"{x:.3f}" for x in meds) +
                         f" | {100 * dev:.1f} % | {'repeats' if ok else '**does not repeat**'} |")
            if not ok:
                ses = [s["se_rel"] for s in sts if s.get("se_rel") is not None]
                if ses and 3 * max(ses) < dev:
                    notes.append(f"{robot} {name}: the runs differ by up to {100 * dev:.0f} % "
                                 f"while each run's median is known to ±{100 * max(ses):.1f} %; "
                                 f"{own_moves(runs, robot, name)}: the machine (or a worker "
                                 "process's placement) changed between runs; more rounds will "
                                 "not fix it, a quiet machine will")
                else:
                    need = max((s.get("rounds_for_10pct") or 0) for s in sts)
                    notes.append(f"{robot} {name}: the per-round ratios spread too widely for "
                                 f"{sts[0]['rounds']} rounds; about {need} rounds would make the "
                                 "median's standard error 3 % (more queries, IK_QUERIES, "
                                 "give more rounds of the same size)")
    lines += ["", f"{good} of {total} ratios repeat within ±{100 * TOLERANCE:.0f} %."]
    if notes:
        lines += ["", "Why not:", ""] + [f"- {n}" for n in notes]
    text = "\n".join(lines) + "\n"
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "stability.md"), "w") as f:
        f.write(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
