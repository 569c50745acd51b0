#!/usr/bin/env python3
"""Run the whole interleaved comparison several times and show whether every ratio repeats.

    stability.py --runs 3 --out-dir build/bench/stability -- <driver command ...>

Runs the driver command (bench/driver.py with its workers; MR_BENCH_QUICK=1 in the
environment makes every run a quick one) --runs times, one after the other, each into
<out-dir>/run-<i>/ (results.json, and compare.json/md/svg from bench/compare.py), then
prints, per row and ratio, the median of the per-round ratios of every run side by side
and whether they repeat within ±10 % (every run within 10 % of the runs' median). For a
ratio that does not, it says why, from the runs' own spreads: either the per-round spread
is too wide for the number of rounds (and about how many rounds would do, from the
quartiles), or the runs disagree beyond their own spread (the machine changed between
runs: frequency, another process's cache use, memory placement; more rounds do not help,
a quieter machine does). Writes the same table to <out-dir>/stability.md.

Each run's driver waits for the load that the previous run left (a run keeps one CPU busy)
to settle under its threshold before it times.

Exit status: 0 when every run completed (whatever the verdicts; they are in the table),
non-zero when a run failed or was refused (e.g. the load was above the threshold).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

TOLERANCE = 0.10


def column_moves(runs, row, name):
    """Which of the ratio's two columns moved between the runs, and by how much."""
    parts = []
    for col in name.split("/"):
        ts = [r["rows"][row]["columns"][col]["ns"] for r in runs
              if col in r["rows"].get(row, {}).get("columns", {})]
        if len(ts) == len(runs):
            c = statistics.median(ts)
            parts.append((max(abs(t / c - 1) for t in ts), col))
    parts.sort(reverse=True)
    return ", ".join(f"{col}'s own time moved by up to {100 * d:.0f} %" for d, col in parts)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--report-only", action="store_true",
                    help="time nothing: print the table of the runs already in --out-dir")
    ap.add_argument("driver", nargs=argparse.REMAINDER,
                    help="-- followed by the driver command line")
    args = ap.parse_args()
    cmd = args.driver[1:] if args.driver[:1] == ["--"] else args.driver
    if not cmd and not args.report_only:
        ap.error("no driver command given (after --)")
    runs = []
    for i in range(1, args.runs + 1):
        d = os.path.join(args.out_dir, f"run-{i}")
        if args.report_only:
            with open(os.path.join(d, "results.json")) as f:
                runs.append(json.load(f))
            continue
        os.makedirs(d, exist_ok=True)
        out = os.path.join(d, "results.json")
        print(f"=== run {i} of {args.runs} ===", flush=True)
        rc = subprocess.call(cmd + ["--out", out])
        if rc != 0:
            print(f"stability.py: run {i} failed (status {rc}); stopping", file=sys.stderr)
            return rc
        rc = subprocess.call([sys.executable, os.path.join(here, "compare.py"),
                              "--results", out, "--out-dir", d, "--quiet"])
        if rc != 0:
            return rc
        with open(out) as f:
            runs.append(json.load(f))

    m = runs[0]["machine"]
    meth = runs[0]["method"]
    lines = [f"# Repeatability: {args.runs} runs", "",
             f"CPU: {m.get('cpu_model')} ({m.get('cpu_mhz')} MHz reported), pinned to CPU "
             f"{m.get('pinned_cpu')}; {meth['schedule']}, {meth['rounds']} rounds per run in "
             f"{meth.get('segments', 1)} worker segment(s), "
             f"blocks of {meth['block_ms']:g} ms; load at the runs' starts: " +
             ", ".join(f"{r['machine']['load_1min_start']:.2f}" for r in runs) +
             "; the other CPUs busy while timing: " +
             ", ".join("?" if r["machine"].get("other_cpus_busy_pct") is None
                       else f"{r['machine']['other_cpus_busy_pct']:.1f} %" for r in runs) +
             ".", "",
             "| row | ratio | " + " | ".join(f"run {i + 1}" for i in range(len(runs))) +
             " | max deviation | verdict |",
             "|---|---|" + "---:|" * len(runs) + "---:|---|"]
    total = good = 0
    notes = []
    for row, entry in runs[0]["rows"].items():
        for name in entry["ratios"]:
            sts = [r["rows"].get(row, {}).get("ratios", {}).get(name) for r in runs]
            if any(s is None for s in sts):
                continue
            meds = [s["median"] for s in sts]
            centre = statistics.median(meds)
            dev = max(abs(x / centre - 1) for x in meds) if centre else float("inf")
            ok = dev <= TOLERANCE
            total += 1
            good += ok
            verdict = "repeats" if ok else "**does not repeat**"
            lines.append(f"| {row} | {name} | " + " | ".join(f"{x:.3f}" for x in meds) +
                         f" | {100 * dev:.1f} % | {verdict} |")
            if not ok:
                ses = [s.get("se_rel") for s in sts if s.get("se_rel") is not None]
                need = max((s.get("rounds_for_10pct") or 0) for s in sts)
                if ses and max(ses) * 3 < dev:
                    moved = column_moves(runs, row, name)
                    notes.append(f"{row} {name}: the runs differ by up to {100 * dev:.0f} % while "
                                 f"each run's median is known to ±{100 * max(ses):.1f} %; {moved}: "
                                 "the machine, or that worker process (its memory placement "
                                 "and code alignment differ from one start to the next), "
                                 "changed between runs — more rounds will not fix it, a quiet "
                                 "machine or more runs will")
                else:
                    notes.append(f"{row} {name}: the per-round ratios spread too widely for "
                                 f"{sts[0]['rounds']} rounds (IQR up to "
                                 f"{100 * max(s['iqr_rel'] or 0 for s in sts):.0f} % of the "
                                 f"median); about {need} rounds per run would do")
    lines += ["", f"{good} of {total} ratios repeat within ±{100 * TOLERANCE:.0f} % across "
              f"the {len(runs)} runs.", ""]
    if notes:
        lines += ["Ratios that do not repeat, and why:", ""] + [f"- {n}" for n in notes] + [""]
    text = "\n".join(lines)
    with open(os.path.join(args.out_dir, "stability.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
