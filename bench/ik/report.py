"""make bench-ik: decides which queries each solver solved and writes build/bench/ik.json,
ik.md and ik.svg.

A query counts as solved when the solver's θ (i) lies within the joint limits and (ii) its
forward kinematics, computed here by the pinned Python reference (FKinSpace), meets the
target with every component of the error twist ≤ 1e-5 as KDL's diffRelative measures it
(rotation vector of R_dᵀR, R_dᵀ(p − p_d)). The solver's own success flag is not used.
Time statistics are over all queries (mean, p50, p99, wall time) and over solved ones (mean).

When the run was timed in interleaved rounds (bench/ik/driver.py, which leaves rounds.json
beside the results), the report adds, per robot and contestant, the time per query as the
median over rounds of each round's mean (thread CPU time, with quartiles; wall time too), and
per pair of contestants (PAIRS) the median of the per-round ratios of their CPU times on the
same chunk, with quartiles: the contestants of a round were timed within seconds of each
other, so a drift of the machine's speed cancels in the ratio. Those ratios are what the IK
speed comparisons are judged on. The machine (CPU model, reported MHz, load at start and end,
compilers), the rounds and the seed of the shuffles are recorded too.
"""

import argparse
import json
import math
import os
import platform
import statistics

import modern_robotics as mr
import numpy as np

SOLVERS = ["rust", "cpp", "capi", "ikin_space", "kdl", "rtb_lm"]
LABELS = {"rust": "Rust IkSolver", "cpp": "C++ mr::IkSolver", "capi": "C ABI mr_ik_solve",
          "ikin_space": "IKinSpace (reference algorithm)", "kdl": "KDL ChainIkSolverPos_NR_JL",
          "rtb_lm": "RTB ik_LM (Sugihara)"}
TOL = 1e-5
# Ratios of time per query reported per robot (numerator, denominator), where both exist.
PAIRS = [("rust", "kdl"), ("rust", "rtb_lm"), ("cpp", "rust"), ("capi", "rust"),
         ("rust", "ikin_space"), ("cpp", "kdl")]
# Relative standard error of a median ratio that makes three runs agree within ±10 %.
TARGET_SE = 0.03


def read_targets(path):
    with open(path) as f:
        lines = f.read().splitlines()
    n, count = (int(x) for x in lines[0].split())
    lo, hi = (np.array(lines[i].split(), dtype=float) for i in (1, 2))
    M = np.array(lines[4].split(), dtype=float).reshape(4, 4)
    S = np.array(lines[5].split(), dtype=float).reshape(6, n)
    T = [np.array(l.split(), dtype=float)[n:].reshape(4, 4) for l in lines[6:6 + count]]
    return n, lo, hi, M, S, T


def rotvec(R):
    return mr.so3ToVec(mr.MatrixLog3(R))


def solved(n, lo, hi, M, S, T, theta):
    if not (np.all(np.isfinite(theta)) and np.all(theta >= lo) and np.all(theta <= hi)):
        return False
    F = mr.FKinSpace(M, S, theta)
    Rd = T[:3, :3]
    e = np.concatenate([rotvec(Rd.T @ F[:3, :3]), Rd.T @ (F[:3, 3] - T[:3, 3])])
    return bool(np.all(np.abs(e) <= TOL))


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def quartiles(xs):
    """(q1, median, q3) of a non-empty list."""
    if len(xs) == 1:
        return xs[0], xs[0], xs[0]
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return q[0], statistics.median(xs), q[2]


def spread(xs):
    """The median of xs with its quartiles, relative IQR, standard error and rounds for ±10 %."""
    q1, med, q3 = quartiles(xs)
    iqr_rel = (q3 - q1) / med if med else None
    # Standard error of a median ≈ 1.2533·σ/√n, with σ ≈ IQR/1.349 for a normal spread.
    sigma = iqr_rel / 1.349 if iqr_rel is not None else None
    return {"median": med, "q1": q1, "q3": q3, "iqr_rel": iqr_rel,
            "se_rel": 1.2533 * sigma / math.sqrt(len(xs)) if sigma is not None else None,
            "rounds": len(xs),
            "rounds_for_10pct": math.ceil((1.2533 * sigma / TARGET_SE) ** 2)
            if sigma is not None else None}


def round_stats(record, solvers, pairs=None):
    """Per solver the time per query over rounds; per pair ((numerator, denominator), PAIRS
    by default) the per-round CPU-time ratios."""
    per_query = {c: [] for c in solvers}
    per_query_wall = {c: [] for c in solvers}
    for rd in record["rounds"]:
        for c in solvers:
            per_query[c].append(rd["cpu_ns"][c] / rd["count"] / 1e3)
            per_query_wall[c].append(rd["wall_ns"][c] / rd["count"] / 1e3)
    times = {}
    for c in solvers:
        st = spread(per_query[c])
        wall = spread(per_query_wall[c])
        total_us = sum(rd["cpu_ns"][c] for rd in record["rounds"]) / 1e3
        queries = sum(rd["count"] for rd in record["rounds"])
        times[c] = {"round_us": dict({k: st[k] for k in ("median", "q1", "q3")},
                                     mean=total_us / queries),
                    "round_wall_us": {k: wall[k] for k in ("median", "q1", "q3")}}
    ratios = {}
    for a, b in PAIRS if pairs is None else pairs:
        if a in per_query and b in per_query:
            ratios[f"{a}/{b}"] = spread([x / y for x, y in zip(per_query[a], per_query[b])
                                         if y > 0])
    return times, ratios


def _sizes(r):
    """"100" or "99–100": the queries per round."""
    lo, hi = r["queries_per_round"]["min"], r["queries_per_round"]["max"]
    return f"{lo}" if lo == hi else f"{lo}–{hi}"


def _rtb_versions(doc):
    """The RTB worker's Python, numpy and toolbox versions, from the first robot that has them."""
    info = doc["machine"].get("workers", {}).get("rtb")
    if not info:
        return {"not run": ""}
    return {k: info[k] for k in ("python", "numpy", "roboticstoolbox") if k in info}


def svg(curves, budgets, out):
    W, H, L, B, R, Tm = 760, 420, 60, 50, 250, 20
    pw, ph = W - L - R, H - B - Tm
    lx = lambda b: L + (math.log10(b) - math.log10(budgets[0])) / (
        math.log10(budgets[-1]) - math.log10(budgets[0])) * pw
    ly = lambda r: Tm + (1 - r) * ph
    colors = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"]
    dashes = {"UR5": "", "Panda": "6,3"}
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
             f'font-family="sans-serif" font-size="11">',
             f'<rect width="{W}" height="{H}" fill="white"/>',
             f'<rect x="{L}" y="{Tm}" width="{pw}" height="{ph}" fill="none" stroke="black"/>']
    for r in [0, 0.2, 0.4, 0.6, 0.8, 1.0]:
        parts.append(f'<line x1="{L}" x2="{L + pw}" y1="{ly(r):.1f}" y2="{ly(r):.1f}" stroke="#ddd"/>')
        parts.append(f'<text x="{L - 6}" y="{ly(r) + 4:.1f}" text-anchor="end">{int(r * 100)}%</text>')
    for b in [0.05, 0.1, 0.2, 0.5, 1, 2, 5]:
        parts.append(f'<line y1="{Tm}" y2="{Tm + ph}" x1="{lx(b):.1f}" x2="{lx(b):.1f}" stroke="#ddd"/>')
        parts.append(f'<text x="{lx(b):.1f}" y="{Tm + ph + 15}" text-anchor="middle">{b:g}</text>')
    parts.append(f'<text x="{L + pw / 2}" y="{H - 12}" text-anchor="middle">time budget (ms, log scale)</text>')
    parts.append(f'<text x="15" y="{Tm + ph / 2}" transform="rotate(-90 15 {Tm + ph / 2})" '
                 f'text-anchor="middle">solve rate</text>')
    k = 0
    for (robot, solver), rates in curves.items():
        c = colors[SOLVERS.index(solver) % len(colors)]
        pts = " ".join(f"{lx(b):.1f},{ly(r):.1f}" for b, r in zip(budgets, rates))
        parts.append(f'<polyline fill="none" stroke="{c}" stroke-width="1.6" '
                     f'stroke-dasharray="{dashes[robot]}" points="{pts}"/>')
        y = Tm + 10 + 14 * k
        parts.append(f'<line x1="{L + pw + 10}" x2="{L + pw + 35}" y1="{y}" y2="{y}" stroke="{c}" '
                     f'stroke-width="1.6" stroke-dasharray="{dashes[robot]}"/>')
        parts.append(f'<text x="{L + pw + 40}" y="{y + 4}">{robot} {LABELS[solver]}</text>')
        k += 1
    parts.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(parts) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True, help="directory with targets_*.txt and results")
    ap.add_argument("--targets-dir", default=None,
                    help="where targets_<robot>.txt are (default: --dir)")
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--quiet", action="store_true", help="do not print ik.md")
    args = ap.parse_args()
    targets_dir = args.targets_dir or args.dir
    rounds_doc = None
    rounds_path = os.path.join(args.dir, "rounds.json")
    if os.path.exists(rounds_path):
        with open(rounds_path) as f:
            rounds_doc = json.load(f)
    budgets = list(np.logspace(math.log10(0.05), math.log10(5.0), 41))
    doc = {"protocol": "TRAC-IK: q uniform within the URDF limits (numpy default_rng(20111215)), "
                       "target = FK(q), guess = middle of the limits, solved = every error-twist "
                       "component <= 1e-5 and theta within the limits (checked here by the "
                       "reference FKinSpace), 5 ms budget, one thread",
           "cpu": cpu_model(), "load_average": os.getloadavg(), "robots": {}}
    if rounds_doc is not None:
        records = list(rounds_doc["robots"].values())
        doc["machine"] = dict(rounds_doc["machine"],
                              workers=records[0].get("workers", {}) if records else {})
        doc["method"] = dict(rounds_doc["method"], pairs=[f"{a}/{b}" for a, b in PAIRS])
        doc["ratios"] = {}
        doc["rounds"] = {}
    curves = {}
    rows = []
    for robot in ["UR5", "Panda"]:
        n, lo, hi, M, S, T = read_targets(os.path.join(targets_dir, f"targets_{robot}.txt"))
        doc["robots"][robot] = {}
        record = (rounds_doc or {}).get("robots", {}).get(robot)
        times = {}
        if record is not None:
            if record["queries"] != len(T):
                raise SystemExit(f"{rounds_path}: {record['queries']} {robot} queries timed, "
                                 f"{len(T)} in the targets file")
            solvers = [c for c in SOLVERS if c in record["contestants"]]
            times, doc["ratios"][robot] = round_stats(record, solvers)
            doc["rounds"][robot] = {
                "rounds": len(record["rounds"]), "segments": record["segments"],
                "queries_per_round": {"min": min(rd["count"] for rd in record["rounds"]),
                                      "max": max(rd["count"] for rd in record["rounds"])},
                "orders": [rd["order"] for rd in record["rounds"]],
                "timed_seconds": record["timed_seconds"],
                "load_1min_start": record["load_1min_start"],
                "load_1min_end": record["load_1min_end"]}
        for solver in SOLVERS:
            path = os.path.join(args.dir, f"{robot}.{solver}.txt")
            if not os.path.exists(path) or (record is not None and solver not in times):
                continue
            d = np.loadtxt(path, ndmin=2)
            if len(d) != len(T):
                raise SystemExit(f"{path}: {len(d)} results for {len(T)} queries")
            us = d[:, 0]
            ok = np.array([solved(n, lo, hi, M, S, t, th) for t, th in zip(T, d[:, 2:])])
            st = {"solve_rate": float(ok.mean()), "mean_us": float(us.mean()),
                  "mean_success_us": float(us[ok].mean()) if ok.any() else None,
                  "p50_us": float(np.percentile(us, 50)), "p99_us": float(np.percentile(us, 99)),
                  "queries": int(len(T)), "reported_success": int(d[:, 1].sum())}
            st.update(times.get(solver, {}))
            doc["robots"][robot][solver] = st
            curves[(robot, solver)] = [float(np.mean(ok & (us <= b * 1000))) for b in budgets]
            rows.append((robot, solver, st))
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "ik.json"), "w") as f:
        json.dump(doc, f, indent=1)
    fmt = lambda x: "—" if x is None else f"{x:.1f}"  # noqa: E731
    md = ["# IK benchmark (make bench-ik)", ""]
    mach = doc.get("machine")
    if mach is not None:
        meth = doc["method"]
        rd = doc["rounds"]
        md += [f"CPU: {mach.get('cpu_model')} ({mach.get('cpu_mhz')} MHz reported), every worker "
               f"pinned to CPU {mach.get('pinned_cpu')} of {mach.get('cpus')}; 1-minute load "
               f"{mach['load_1min_start']:.2f} at the start, {mach.get('load_1min_end', 0):.2f} "
               f"at the end (refused above {meth['max_load']:g}); {mach.get('rustc')}; "
               f"{mach.get('cxx')}; KDL {mach.get('kdl')}; RTB worker: " +
               ", ".join(f"{k} {v}" for k, v in _rtb_versions(doc).items()) + ".", "",
               "Interleaved rounds (bench/ik/driver.py): " +
               "; ".join(f"{robot} {r['rounds']} rounds of {_sizes(r)} queries in "
                         f"{r['segments']} worker segment(s), {r['timed_seconds']:.0f} s"
                         for robot, r in rd.items()) +
               f"; every round, every contestant on the same chunk, in an order shuffled per "
               f"round (seed {meth['seed']}). Time per query: the median over rounds of each "
               "round's mean (thread CPU time; quartiles in brackets; ik.json's "
               "`round_us.mean` is the mean CPU time over all queries). Ratios: the median of "
               "the per-round ratios of CPU time on the same chunk, with quartiles — **the "
               "speed comparisons are judged on these**. Per-query statistics (mean, p50, p99) "
               "are wall times over all queries.", ""]
    else:
        md += [f"CPU: {doc['cpu']}; load average at the end of the run: "
               f"{', '.join(f'{x:.1f}' for x in doc['load_average'])} (the machine is shared; "
               "not timed in interleaved rounds: no rounds.json).", ""]
    md += [doc["protocol"] + ".", "",
           "| robot | solver | solve rate | µs/query (rounds' median, q1–q3) | mean µs (all) | "
           "mean µs (solved) | p50 µs | p99 µs |",
           "|---|---|---|---|---|---|---|---|"]
    for robot, solver, st in rows:
        ru = st.get("round_us")
        rcol = f"{ru['median']:.1f} ({ru['q1']:.1f}–{ru['q3']:.1f})" if ru else "—"
        md.append(f"| {robot} | {LABELS[solver]} | {100 * st['solve_rate']:.2f} % | {rcol} | "
                  f"{fmt(st['mean_us'])} | {fmt(st['mean_success_us'])} | {fmt(st['p50_us'])} | "
                  f"{fmt(st['p99_us'])} |")
    md.append("")
    if doc.get("ratios"):
        md += ["| robot | ratio of time per query | median of per-round ratios | q1–q3 | "
               "rounds | rounds for ±10 % |", "|---|---|---:|---:|---:|---:|"]
        for robot, ratios in doc["ratios"].items():
            for name, r in ratios.items():
                md.append(f"| {robot} | {name} | {r['median']:.3f}× | {r['q1']:.3f}–{r['q3']:.3f} | "
                          f"{r['rounds']} | {r['rounds_for_10pct']} |")
        md += ["", "\"Rounds for ±10 %\": the rounds that would bring the median's standard "
               "error (estimated from the quartiles) to 3 %, so that three runs agree within "
               "±10 %. The round-to-round spread is mostly the chunks' own difficulty, which "
               "is the same in every run (the queries are fixed), so this estimate is "
               "pessimistic; `make bench-ik-stability` measures the repeatability.", ""]
    with open(os.path.join(args.out_dir, "ik.md"), "w") as f:
        f.write("\n".join(md))
    svg(curves, budgets, os.path.join(args.out_dir, "ik.svg"))
    if not args.quiet:
        print("\n".join(md))


if __name__ == "__main__":
    main()
