"""make bench-aik: checks every contestant's solutions and writes build/bench/aik.json,
aik.md and aik.svg.

Per robot and contestant, from the per-pose lines the workers appended
(`<robot>.<contestant>.txt`: `time_us count θ(1) … θ(count)`) and the poses
(`targets_<robot>.txt`, θ* and T(θ*)):

* the solution count distribution (how many poses got 0, 1, …, 8 solutions);
* `verified`: the share of returned solutions whose forward kinematics (computed here, from
  the chain's screws, independently of every contestant) meets the target with every
  component of the error twist (KDL's diffRelative, as make bench-ik's report.py) within
  1e-6; and `within limits`: the share of them inside the joint limits;
* `θ* found`: the share of poses where the joint vector θ* the pose was made from is among
  the solutions (every joint within 1e-6, modulo a turn: IK-Geo returns angles in (−π, π],
  our solvers wrap them into the limits);
* the time per pose: the median over rounds of each round's mean thread CPU time (with
  quartiles), from bench/ik/driver.py's rounds.json.

Ratios: per pair in PAIRS the median of the per-round ratios of CPU time on the same chunk
(bench/ik/report.py's round_stats), judged against TARGETS (✓/✗ in aik.md).
"""

import argparse
import collections
import json
import math
import os
import sys

import numpy as np

import importlib.util  # noqa: E402

# bench/ik/report.py (make bench-ik's report, a module of the same name): its round_stats.
_spec = importlib.util.spec_from_file_location(
    "ik_report", os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "ik",
                              "report.py"))
_ik_report = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_ik_report)
round_stats = _ik_report.round_stats

ROBOTS = ["UR5", "PUMA560"]
SOLVERS = ["rust_aik", "cpp_aik", "capi_aik", "py_aik", "rust_ikgeo", "py_ikgeo", "rust_ik"]
LABELS = {"rust_aik": "Rust AnalyticIkSolver::solve_into",
          "cpp_aik": "C++ mr::AnalyticIkSolver::solve",
          "capi_aik": "C ABI mr_analytic_ik_solve (installed, static)",
          "py_aik": "Python modern_robotics_rs AnalyticIkSolver.solve",
          "rust_ikgeo": "IK-Geo, Rust crate ik-geo 0.1.2",
          "py_ikgeo": "IK-Geo, Python ik_geo 1.0.3 get_ik",
          "rust_ik": "Rust IkSolver (numerical, one solution)"}
# (numerator, denominator, target: the ratio must not exceed it; None: informative).
TARGETS = [("py_aik", "py_ikgeo", 0.5), ("rust_aik", "rust_ik", 0.1),
           ("cpp_aik", "rust_aik", 1.15), ("capi_aik", "rust_aik", 1.1),
           ("rust_aik", "rust_ikgeo", 0.5), ("py_aik", "rust_aik", None),
           ("cpp_aik", "rust_ikgeo", None)]
PAIRS = [(a, b) for a, b, _ in TARGETS]
TOL = 1e-6


def read_poses(path):
    """(lower, upper, M, S, θ* (N×n), T (N×4×4)) of a targets file."""
    with open(path) as f:
        lines = f.read().splitlines()
    n, count = (int(x) for x in lines[0].split())
    lo, hi = (np.array(lines[i].split(), dtype=float) for i in (1, 2))
    M = np.array(lines[4].split(), dtype=float).reshape(4, 4)
    S = np.array(lines[5].split(), dtype=float).reshape(6, n)
    rows = np.array([ln.split() for ln in lines[6:6 + count]], dtype=float).reshape(count, n + 16)
    return lo, hi, M, S, rows[:, :n], rows[:, n:].reshape(count, 4, 4)


def read_results(path, n):
    """Per pose the (k×n) array of its solutions."""
    out = []
    with open(path) as f:
        for ln in f:
            v = ln.split()
            k = int(v[1])
            if len(v) != 2 + k * n:
                raise SystemExit(f"{path}: a line with {len(v) - 2} numbers for {k} solutions")
            out.append(np.array(v[2:], dtype=float).reshape(k, n))
    return out


def skew(w):
    """[w] of an (..., 3) array: (..., 3, 3)."""
    z = np.zeros(w.shape[:-1])
    return np.stack([np.stack([z, -w[..., 2], w[..., 1]], -1),
                     np.stack([w[..., 2], z, -w[..., 0]], -1),
                     np.stack([-w[..., 1], w[..., 0], z], -1)], -2)


def fk(M, S, theta):
    """FKinSpace of every row of theta (K×n), vectorised: (K×4×4)."""
    K = theta.shape[0]
    T = np.broadcast_to(np.eye(4), (K, 4, 4)).copy()
    for i in range(S.shape[1]):
        w, v = S[:3, i], S[3:, i]
        W = skew(w)
        t = theta[:, i][:, None, None]
        R = np.eye(3) + np.sin(t) * W + (1 - np.cos(t)) * (W @ W)
        G = np.eye(3) * t + (1 - np.cos(t)) * W + (t - np.sin(t)) * (W @ W)
        E = np.zeros((K, 4, 4))
        E[:, :3, :3] = R
        E[:, :3, 3] = G @ v
        E[:, 3, 3] = 1
        T = T @ E
    return T @ M


def errors(F, Td):
    """Largest |component| of the KDL error twist between each F and its target Td."""
    Rd = Td[:, :3, :3]
    E = np.swapaxes(Rd, 1, 2) @ F[:, :3, :3]
    tr = np.trace(E, axis1=1, axis2=2)
    vee = 0.5 * np.stack([E[:, 2, 1] - E[:, 1, 2], E[:, 0, 2] - E[:, 2, 0],
                          E[:, 1, 0] - E[:, 0, 1]], -1)
    ang = np.arctan2(np.linalg.norm(vee, axis=1), (tr - 1) / 2)
    s = np.linalg.norm(vee, axis=1)
    rot = np.where(s[:, None] > 1e-300, vee * (ang / np.maximum(s, 1e-300))[:, None], vee)
    rot = np.where((tr < -0.99)[:, None], np.pi, rot)  # near π: certainly wrong
    pos = np.einsum("kji,kj->ki", Rd, F[:, :3, 3] - Td[:, :3, 3])
    return np.maximum(np.abs(rot).max(axis=1), np.abs(pos).max(axis=1))


def wrapped(d):
    """Angle differences into (−π, π]."""
    return -np.remainder(-d + np.pi, 2 * np.pi) + np.pi


def check(sols, lo, hi, M, S, thetas, T):
    """The sanity statistics of one contestant's solutions."""
    counts = collections.Counter(len(s) for s in sols)
    total = sum(len(s) for s in sols)
    found = 0
    for s, q in zip(sols, thetas):
        if len(s) and np.min(np.max(np.abs(wrapped(s - q)), axis=1)) <= TOL:
            found += 1
    if total:
        flat = np.concatenate([s for s in sols if len(s)])
        owner = np.concatenate([np.full(len(s), k) for k, s in enumerate(sols) if len(s)])
        err = errors(fk(M, S, flat), T[owner])
        verified = int(np.sum(err <= TOL))
        inside = int(np.sum(np.all((flat >= lo) & (flat <= hi), axis=1)))
    else:
        verified = inside = 0
    return {"poses": len(sols), "solutions": total,
            "count_distribution": {str(k): counts[k] for k in sorted(counts)},
            "verified": verified, "verified_share": verified / total if total else None,
            "within_limits": inside, "within_limits_share": inside / total if total else None,
            "theta_star_found": found / len(sols) if sols else None}


def judge(ratios, targets=TARGETS):
    """[(name, target, ratio entry or None, met: True/False/None)]."""
    out = []
    for a, b, t in targets:
        r = ratios.get(f"{a}/{b}")
        met = None if r is None or t is None else r["median"] <= t
        out.append((f"{a}/{b}", t, r, met))
    return out


def distribution(d):
    """"8: 9,712 · 4: 288" from {"8": 9712, "4": 288} (most solutions first)."""
    return " · ".join(f"{k}: {v:,}" for k, v in sorted(d.items(), key=lambda kv: -int(kv[0])))


def svg(doc, out):
    """Time per pose per contestant and robot, log scale, quartile whiskers."""
    rows = [(robot, c, st["round_us"]) for robot, per in doc["robots"].items()
            for c, st in per.items() if st.get("round_us")]
    if not rows:
        return
    W, L, R, rowh, top = 760, 160, 40, 18, 30
    H = top + rowh * len(rows) + 50
    lo = min(r["q1"] for _, _, r in rows) / 1.5
    hi = max(r["q3"] for _, _, r in rows) * 1.5
    x = lambda v: L + (math.log10(v) - math.log10(lo)) / (math.log10(hi) - math.log10(lo)) * (W - L - R)  # noqa: E731
    colors = {"UR5": "#1f77b4", "PUMA560": "#ff7f0e"}
    p = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
         'font-family="sans-serif" font-size="11">', f'<rect width="{W}" height="{H}" fill="white"/>',
         f'<text x="{L}" y="18">time per pose, µs (log scale; rounds\' median, q1–q3)</text>']
    dec = 10 ** math.floor(math.log10(lo))
    while dec <= hi:
        for m in (1, 2, 5):
            v = m * dec
            if lo <= v <= hi:
                p.append(f'<line x1="{x(v):.1f}" x2="{x(v):.1f}" y1="{top}" y2="{H - 40}" stroke="#ddd"/>')
                p.append(f'<text x="{x(v):.1f}" y="{H - 25}" text-anchor="middle">{v:g}</text>')
        dec *= 10
    for k, (robot, c, r) in enumerate(rows):
        y = top + rowh * k + rowh / 2
        p.append(f'<text x="{L - 6}" y="{y + 4:.1f}" text-anchor="end">{robot} {c}</text>')
        p.append(f'<rect x="{L}" y="{y - 5:.1f}" width="{x(r["median"]) - L:.1f}" height="10" '
                 f'fill="{colors.get(robot, "#888")}"/>')
        p.append(f'<line x1="{x(r["q1"]):.1f}" x2="{x(r["q3"]):.1f}" y1="{y:.1f}" y2="{y:.1f}" stroke="black"/>')
    p.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(p) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True, help="the results and rounds.json (which names the "
                    "targets files)")
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    with open(os.path.join(args.dir, "rounds.json")) as f:
        rounds_doc = json.load(f)
    records = rounds_doc["robots"]
    doc = {"poses": "FK of joint vectors drawn uniformly within the limits "
                    "(bench/aik/make_poses.py, numpy default_rng(20261225)); the same poses "
                    "for every contestant; each contestant's inputs prepared before the clock",
           "machine": dict(rounds_doc["machine"],
                           workers={r: rec.get("workers", {}) for r, rec in records.items()}),
           "method": dict(rounds_doc["method"], pairs=[f"{a}/{b}" for a, b in PAIRS],
                          targets={f"{a}/{b}": t for a, b, t in TARGETS if t is not None}),
           "robots": {}, "ratios": {}, "targets": {}, "rounds": {}}
    for robot in ROBOTS:
        rec = records.get(robot)
        if rec is None:
            continue
        lo, hi, M, S, thetas, T = read_poses(rec["targets"])  # the file the driver timed
        if rec["queries"] != len(T):
            raise SystemExit(f"{robot}: {rec['queries']} poses timed, {len(T)} in the targets file")
        solvers = [c for c in SOLVERS if c in rec["contestants"]]
        times, ratios = round_stats(rec, solvers, PAIRS)
        doc["ratios"][robot] = ratios
        doc["targets"][robot] = [{"ratio": name, "target": t, "median": r and r["median"],
                                  "met": met} for name, t, r, met in judge(ratios)]
        doc["rounds"][robot] = {"rounds": len(rec["rounds"]), "segments": rec["segments"],
                                "timed_seconds": rec["timed_seconds"],
                                "load_1min_start": rec["load_1min_start"],
                                "load_1min_end": rec["load_1min_end"],
                                "other_cpus_busy_pct": rec.get("other_cpus_busy_pct")}
        doc["robots"][robot] = {}
        for c in solvers:
            sols = read_results(os.path.join(args.dir, f"{robot}.{c}.txt"), S.shape[1])
            if len(sols) != len(T):
                raise SystemExit(f"{robot}.{c}: {len(sols)} result lines for {len(T)} poses")
            st = check(sols, lo, hi, M, S, thetas, T)
            reported = sum(rd["solved"][c] for rd in rec["rounds"])
            if reported != st["solutions"]:
                raise SystemExit(f"{robot}.{c}: the worker reported {reported} solutions, its "
                                 f"lines hold {st['solutions']}")
            st.update(times[c])
            doc["robots"][robot][c] = st
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "aik.json"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    md = render(doc)
    with open(os.path.join(args.out_dir, "aik.md"), "w") as f:
        f.write(md)
    svg(doc, os.path.join(args.out_dir, "aik.svg"))
    if not args.quiet:
        print(md)
    return 0


def render(doc):
    mach, meth = doc["machine"], doc["method"]
    w = next(iter(mach["workers"].values()), {})
    py = w.get("python", {})
    md = ["# Analytic IK benchmark (make bench-aik)", "",
          f"CPU: **{mach.get('cpu_model')}** ({mach.get('cpu_mhz')} MHz reported), every worker "
          f"pinned to CPU {mach.get('pinned_cpu')} of {mach.get('cpus')}; 1-minute load "
          f"{mach['load_1min_start']:.2f} at the start, {mach.get('load_1min_end', 0):.2f} at "
          f"the end (refused above {meth['max_load']:g}); {mach.get('rustc')}; "
          f"{mach.get('cxx')}; Python worker: " +
          ", ".join(f"{k} {py[k]}" for k in ("python", "numpy", "modern_robotics_rs", "ik_geo")
                    if k in py) + ".", "",
          "Interleaved rounds (bench/ik/driver.py): " +
          "; ".join(f"{r} {v['rounds']} rounds in {v['segments']} worker segment(s), "
                    f"{v['timed_seconds']:.0f} s, the other CPUs "
                    f"{'?' if v.get('other_cpus_busy_pct') is None else v['other_cpus_busy_pct']} % busy"
                    for r, v in doc["rounds"].items()) +
          f"; every round, every contestant on the same chunk of poses, in an order shuffled "
          f"per round (seed {meth['seed']}). Each contestant times the call that returns "
          "all solutions of a pose (rust_ik: the numerical solver's one solution), its inputs "
          "prepared before the clock. Time per pose: the median over rounds of each round's "
          "mean thread CPU time (q1–q3). Ratios: the median of the per-round ratios on the "
          "same chunk — the targets are judged on these.", "", doc["poses"] + ".", "",
          "| robot | contestant | µs/pose (q1–q3) | solutions per pose: poses | verified | "
          "within limits | θ* found |", "|---|---|---:|---|---:|---:|---:|"]
    pct = lambda x: "—" if x is None else f"{100 * x:.2f} %"  # noqa: E731
    for robot, per in doc["robots"].items():
        for c, st in per.items():
            ru = st["round_us"]
            md.append(f"| {robot} | `{c}` {LABELS[c]} | {ru['median']:.3f} "
                      f"({ru['q1']:.3f}–{ru['q3']:.3f}) | {distribution(st['count_distribution'])} | "
                      f"{pct(st['verified_share'])} | {pct(st['within_limits_share'])} | "
                      f"{pct(st['theta_star_found'])} |")
    md += ["", "*verified*: returned solutions whose FK (recomputed by the report) meets the "
           f"target within {TOL:g} on every error component; *θ\\** the joint vector the pose was "
           "made from, found among the solutions modulo a turn. IK-Geo does not know the "
           "joint limits (its angles are in (−π, π]); ours wrap each solution into them.", "",
           "| robot | ratio | target | median of per-round ratios | q1–q3 | met |",
           "|---|---|---:|---:|---:|:---:|"]
    for robot, tl in doc["targets"].items():
        for t in tl:
            r = doc["ratios"][robot].get(t["ratio"])
            if r is None:
                md.append(f"| {robot} | {t['ratio']} | {'≤ %g×' % t['target'] if t['target'] else '—'} "
                          "| not run | | |")
                continue
            mark = "—" if t["met"] is None else ("✓" if t["met"] else "✗")
            md.append(f"| {robot} | {t['ratio']} | {'≤ %g×' % t['target'] if t['target'] else '—'} | "
                      f"{r['median']:.3f}× | {r['q1']:.3f}–{r['q3']:.3f} | {mark} |")
    md.append("")
    return "\n".join(md)


if __name__ == "__main__":
    sys.exit(main())
