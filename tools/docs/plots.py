"""The pictures of `make docs` (matplotlib, Agg), drawn with modern_robotics_rs.

    python tools/docs/plots.py --out-dir build/docs/img [--bench-dir build/bench]

writes
  simulate_control.png  the computed-torque experiment of the reference's SimulateControl
                        docstring (modern_robotics 1.1.1; its inputs copied below): desired
                        and actual joint angles over time, and the tracking error
  ur5_trajectory.png    the UR5 (fixtures/robots/ur5.json) between two end-effector frames
                        over 4 s, quintic time scaling: JointTrajectory (FK of each row)
                        against CartesianTrajectory (IK of each frame, warm-started): the
                        end-effector path in 3-D and the joint angles
  ik_bench.png          solve rate and time per query per solver, from build/bench/ik.json
                        and the per-query times build/bench/ik/<robot>.<solver>.txt of
                        `make bench-ik`; without them the committed docs/img/ik_bench.png
                        (the last run's, shown by the README), or else an image saying to
                        run make bench-ik
"""

from __future__ import annotations

import argparse
import json
import os
import shutil

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import modern_robotics_rs as mr  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def simulate_control(out):
    # The inputs of the SimulateControl docstring of modern_robotics 1.1.1, unchanged.
    thetalist = np.array([0.1, 0.1, 0.1])
    dthetalist = np.array([0.1, 0.2, 0.3])
    g = np.array([0, 0, -9.8])
    M01 = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.089159], [0, 0, 0, 1]])
    M12 = np.array([[0, 0, 1, 0.28], [0, 1, 0, 0.13585], [-1, 0, 0, 0], [0, 0, 0, 1]])
    M23 = np.array([[1, 0, 0, 0], [0, 1, 0, -0.1197], [0, 0, 1, 0.395], [0, 0, 0, 1]])
    M34 = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.14225], [0, 0, 0, 1]])
    G1 = np.diag([0.010267, 0.010267, 0.00666, 3.7, 3.7, 3.7])
    G2 = np.diag([0.22689, 0.22689, 0.0151074, 8.393, 8.393, 8.393])
    G3 = np.diag([0.0494433, 0.0494433, 0.004095, 2.275, 2.275, 2.275])
    Glist = np.array([G1, G2, G3])
    Mlist = np.array([M01, M12, M23, M34])
    Slist = np.array([[1, 0, 1, 0, 1, 0],
                      [0, 1, 0, -0.089, 0, 0],
                      [0, 1, 0, -0.089, 0, 0.425]]).T
    dt = 0.01
    thetaend = np.array([np.pi / 2, np.pi, 1.5 * np.pi])
    Tf = 1
    N = int(1.0 * Tf / dt)
    method = 5
    traj = mr.JointTrajectory(thetalist, thetaend, Tf, N, method)
    thetamatd = np.array(traj).copy()
    dthetamatd = np.zeros((N, 3))
    ddthetamatd = np.zeros((N, 3))
    dt = Tf / (N - 1.0)
    for i in range(np.array(traj).shape[0] - 1):
        dthetamatd[i + 1, :] = (thetamatd[i + 1, :] - thetamatd[i, :]) / dt
        ddthetamatd[i + 1, :] = (dthetamatd[i + 1, :] - dthetamatd[i, :]) / dt
    gtilde = np.array([0.8, 0.2, -8.8])
    Mhat01 = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]])
    Mhat12 = np.array([[0, 0, 1, 0.3], [0, 1, 0, 0.2], [-1, 0, 0, 0], [0, 0, 0, 1]])
    Mhat23 = np.array([[1, 0, 0, 0], [0, 1, 0, -0.2], [0, 0, 1, 0.4], [0, 0, 0, 1]])
    Mhat34 = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.2], [0, 0, 0, 1]])
    Ghat1 = np.diag([0.1, 0.1, 0.1, 4, 4, 4])
    Ghat2 = np.diag([0.3, 0.3, 0.1, 9, 9, 9])
    Ghat3 = np.diag([0.1, 0.1, 0.1, 3, 3, 3])
    Gtildelist = np.array([Ghat1, Ghat2, Ghat3])
    Mtildelist = np.array([Mhat01, Mhat12, Mhat23, Mhat34])
    Ftipmat = np.ones((np.array(traj).shape[0], 6))
    Kp, Ki, Kd, intRes = 20, 10, 18, 8
    taumat, thetamat = mr.SimulateControl(thetalist, dthetalist, g, Ftipmat, Mlist, Glist,
                                          Slist, thetamatd, dthetamatd, ddthetamatd, gtilde,
                                          Mtildelist, Gtildelist, Kp, Ki, Kd, dt, intRes)
    t = np.linspace(0, Tf, N)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    colors = ["C0", "C1", "C2"]
    for j in range(3):
        ax1.plot(t, thetamat[:, j], color=colors[j], label=f"θ{j + 1} actual")
        ax1.plot(t, thetamatd[:, j], color=colors[j], ls="--", label=f"θ{j + 1} desired")
        ax2.plot(t, thetamatd[:, j] - thetamat[:, j], color=colors[j], label=f"joint {j + 1}")
    ax1.set(xlabel="time (s)", ylabel="joint angle (rad)", title="Joint angles: desired vs actual")
    ax1.legend(fontsize=8, ncol=2)
    ax1.grid(alpha=0.3)
    ax2.axhline(0, color="k", lw=0.6)
    ax2.set(xlabel="time (s)", ylabel="θd − θ (rad)", title="Tracking error")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.suptitle("SimulateControl (reference docstring experiment): computed torque with a "
                 "wrong model, Kp=20 Ki=10 Kd=18", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def ur5_trajectory(out):
    with open(os.path.join(ROOT, "fixtures", "robots", "ur5.json")) as f:
        robot = json.load(f)
    M = np.array(robot["M"])
    Slist = np.array(robot["Slist"])
    theta_start = np.array([0.0, -1.2, 1.4, -1.8, -1.57, 0.0])
    theta_end = np.array([1.2, -0.6, 0.8, -1.6, -1.57, 0.6])
    X_start = mr.FKinSpace(M, Slist, theta_start)
    X_end = mr.FKinSpace(M, Slist, theta_end)
    Tf, N, method = 4.0, 81, 5
    t = np.linspace(0, Tf, N)
    joint = np.array(mr.JointTrajectory(theta_start, theta_end, Tf, N, method))
    p_joint = np.array([mr.FKinSpace(M, Slist, th)[:3, 3] for th in joint])
    frames = mr.CartesianTrajectory(X_start, X_end, Tf, N, method)
    p_cart = np.array([X[:3, 3] for X in frames])
    theta_cart = [theta_start]
    for X in frames[1:]:
        th, ok = mr.IKinSpace(Slist, M, X, theta_cart[-1], 1e-6, 1e-6)
        theta_cart.append(th if ok else np.full(6, np.nan))
    theta_cart = np.array(theta_cart)

    fig = plt.figure(figsize=(13.5, 4.8))
    grid = fig.add_gridspec(1, 3, width_ratios=[1.3, 1, 1], wspace=0.35)
    ax = fig.add_subplot(grid[0, 0], projection="3d")
    ax.plot(*p_joint.T, label="JointTrajectory (FK of each row)")
    ax.plot(*p_cart.T, ls="--", label="CartesianTrajectory")
    ax.scatter(*p_joint[0], color="k", s=15)
    ax.scatter(*p_joint[-1], color="k", marker="x", s=25)
    ax.set(xlabel="x (m)", ylabel="y (m)", zlabel="z (m)", title="End-effector path")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_box_aspect(None, zoom=0.85)
    for k, (th, name) in enumerate([(joint, "JointTrajectory"),
                                    (theta_cart, "CartesianTrajectory + IKinSpace")]):
        a = fig.add_subplot(grid[0, 1 + k])
        for j in range(6):
            a.plot(t, th[:, j], label=f"θ{j + 1}")
        a.set(xlabel="time (s)", ylabel="joint angle (rad)", title=name)
        a.grid(alpha=0.3)
        a.legend(fontsize=7, ncol=2)
    fig.suptitle("UR5 between two end-effector frames, quintic time scaling, 4 s, 81 points",
                 fontsize=10)
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.12, top=0.86)
    fig.savefig(out, dpi=110)
    plt.close(fig)


def ik_bench(out, bench_dir):
    path = os.path.join(bench_dir, "ik.json")
    committed = os.path.join(ROOT, "docs", "img", "ik_bench.png")
    if not os.path.exists(path) and os.path.exists(committed):
        # No run on this machine: the picture of the last run committed with the README.
        shutil.copyfile(committed, out)
        return "committed"
    if not os.path.exists(path):
        fig, ax = plt.subplots(figsize=(8, 2.4))
        ax.axis("off")
        ax.text(0.5, 0.55, "No IK benchmark results yet", ha="center", fontsize=16)
        ax.text(0.5, 0.25, "run  make bench-ik  (or make bench-ik-quick), then make docs",
                ha="center", fontsize=11, family="monospace")
        fig.savefig(out, dpi=100)
        plt.close(fig)
        return False
    with open(path) as f:
        doc = json.load(f)
    robots = [r for r in ["UR5", "Panda"] if doc["robots"].get(r)]
    fig, axes = plt.subplots(2, len(robots), figsize=(5.5 * len(robots), 7), squeeze=False)
    for c, robot in enumerate(robots):
        stats = doc["robots"][robot]
        solvers = list(stats)
        rates = [100 * stats[s]["solve_rate"] for s in solvers]
        ax = axes[0][c]
        ax.barh(solvers, rates, color="C0")
        for y, r in enumerate(rates):
            ax.text(r, y, f" {r:.1f} %", va="center", fontsize=8)
        ax.set(xlim=(0, 115), xlabel="solve rate (%)", title=f"{robot}: solve rate")
        ax = axes[1][c]
        data, labels = [], []
        for s in solvers:
            txt = os.path.join(bench_dir, "ik", f"{robot}.{s}.txt")
            if os.path.exists(txt):
                data.append(np.loadtxt(txt, ndmin=2)[:, 0])
                labels.append(s)
        if data:
            ax.boxplot(data, vert=False, whis=(1, 99), showfliers=False)
            ax.set_yticks(range(1, len(labels) + 1), labels)
        else:
            for y, s in enumerate(solvers):
                ax.plot([stats[s]["p50_us"], stats[s]["p99_us"]], [y, y], "o-", color="C1")
            ax.set_yticks(range(len(solvers)), solvers)
        ax.set_xscale("log")
        ax.set(xlabel="time per query (µs, log; box q1–q3, whiskers p1–p99)",
               title=f"{robot}: time per query")
    fig.suptitle(f"make bench-ik: {doc.get('protocol', '')[:110]}", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--bench-dir", default=os.path.join(ROOT, "build", "bench"))
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    simulate_control(os.path.join(args.out_dir, "simulate_control.png"))
    ur5_trajectory(os.path.join(args.out_dir, "ur5_trajectory.png"))
    have = ik_bench(os.path.join(args.out_dir, "ik_bench.png"), args.bench_dir)
    note = {True: "", "committed": " (docs/img/ik_bench.png: no build/bench/ik.json here)",
            False: " (placeholder: no build/bench/ik.json)"}[have]
    print(f"plots: {args.out_dir}/simulate_control.png, ur5_trajectory.png, ik_bench.png"
          + note)


if __name__ == "__main__":
    main()
