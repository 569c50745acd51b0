"""make bench-ik: decides which queries each solver solved and writes build/bench/ik.json,
ik.md and ik.svg.

A query counts as solved when the solver's θ (i) lies within the joint limits and (ii) its
forward kinematics, computed here by the pinned Python reference (FKinSpace), meets the
target with every component of the error twist ≤ 1e-5 as KDL's diffRelative measures it
(rotation vector of R_dᵀR, R_dᵀ(p − p_d)). The solver's own success flag is not used.
Time statistics are over all queries (mean, p50, p99) and over solved ones (mean).
"""

import argparse
import json
import math
import os
import platform

import modern_robotics as mr
import numpy as np

SOLVERS = ["rust", "cpp", "capi", "ikin_space", "kdl", "rtb_lm"]
LABELS = {"rust": "Rust IkSolver", "cpp": "C++ mr::IkSolver", "capi": "C ABI mr_ik_solve",
          "ikin_space": "IKinSpace (reference algorithm)", "kdl": "KDL ChainIkSolverPos_NR_JL",
          "rtb_lm": "RTB ik_LM (Sugihara)"}
TOL = 1e-5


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
    ap.add_argument("--out-dir", required=True)
    args = ap.parse_args()
    budgets = list(np.logspace(math.log10(0.05), math.log10(5.0), 41))
    doc = {"protocol": "TRAC-IK: q uniform within the URDF limits (numpy default_rng(20111215)), "
                       "target = FK(q), guess = middle of the limits, solved = every error-twist "
                       "component <= 1e-5 and theta within the limits (checked here by the "
                       "reference FKinSpace), 5 ms budget, one thread",
           "cpu": cpu_model(), "load_average": os.getloadavg(), "robots": {}}
    curves = {}
    rows = []
    for robot in ["UR5", "Panda"]:
        n, lo, hi, M, S, T = read_targets(os.path.join(args.dir, f"targets_{robot}.txt"))
        doc["robots"][robot] = {}
        for solver in SOLVERS:
            path = os.path.join(args.dir, f"{robot}.{solver}.txt")
            if not os.path.exists(path):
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
            doc["robots"][robot][solver] = st
            curves[(robot, solver)] = [float(np.mean(ok & (us <= b * 1000))) for b in budgets]
            rows.append((robot, solver, st))
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "ik.json"), "w") as f:
        json.dump(doc, f, indent=1)
    fmt = lambda x: "—" if x is None else f"{x:.1f}"
    md = ["# IK benchmark (make bench-ik)", "",
          f"CPU: {doc['cpu']}; load average at the end of the run: "
          f"{', '.join(f'{x:.1f}' for x in doc['load_average'])} (the machine is shared).", "",
          doc["protocol"] + ".", "",
          "| robot | solver | solve rate | mean µs (all) | mean µs (solved) | p50 µs | p99 µs |",
          "|---|---|---|---|---|---|---|"]
    for robot, solver, st in rows:
        md.append(f"| {robot} | {LABELS[solver]} | {100 * st['solve_rate']:.2f} % | "
                  f"{fmt(st['mean_us'])} | {fmt(st['mean_success_us'])} | {fmt(st['p50_us'])} | "
                  f"{fmt(st['p99_us'])} |")
    md.append("")
    with open(os.path.join(args.out_dir, "ik.md"), "w") as f:
        f.write("\n".join(md))
    svg(curves, budgets, os.path.join(args.out_dir, "ik.svg"))
    print("\n".join(md))


if __name__ == "__main__":
    main()
