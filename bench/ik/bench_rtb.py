"""make bench-ik: the Robotics Toolbox for Python's C++ Levenberg–Marquardt (ETS.ik_LM,
Sugihara damping) on the benchmark's queries (bench/ik/make_targets.py), one thread.

The chain (M, Slist) becomes an ETS: for joint i a constant frame F_i at the point of the
axis closest to the origin with its z-axis along ω_i, so that e^[S_i]θ = F_i Rz(θ) F_i⁻¹ and
FK = F_1 Rz(θ1) F_1⁻¹F_2 Rz(θ2) ⋯ F_n⁻¹ M. Joint limits as qlim, joint_limits=True,
ilimit=30 iterations per search, slimit=100 searches (random restarts), tol = 1e-12 on
E = ½eᵀe (so ‖e‖ ≤ 1.4e-6), k = 1e-4 (the toolbox's recommended gain for Sugihara's
damping; with the default k = 1 it solved none of 200 UR5 queries, with k = 0.01 16 of 20). The time of a query includes the Python call (a few µs).

Writes OUT_PREFIX.rtb_lm.txt: "time_us success theta_1 ... theta_n" per query.
"""

import sys
import time

import numpy as np
import roboticstoolbox as rtb
from roboticstoolbox import ET


def read(path):
    with open(path) as f:
        lines = f.read().splitlines()
    n, count = (int(x) for x in lines[0].split())
    lo, hi, guess = (np.array(lines[i].split(), dtype=float) for i in (1, 2, 3))
    M = np.array(lines[4].split(), dtype=float).reshape(4, 4)
    S = np.array(lines[5].split(), dtype=float).reshape(6, n)
    T = [np.array(l.split(), dtype=float)[n:].reshape(4, 4) for l in lines[6:6 + count]]
    return n, lo, hi, guess, M, S, T


def frame_on_axis(w, v):
    q = np.cross(w, v)
    z = w / np.linalg.norm(w)
    a = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(a, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    F = np.eye(4)
    F[:3, :3] = np.column_stack([x, y, z])
    F[:3, 3] = q
    return F


def ets_of(n, lo, hi, M, S):
    frames = [frame_on_axis(S[:3, i], S[3:, i]) for i in range(n)]
    e = ET.SE3(frames[0]) * ET.Rz(qlim=[lo[0], hi[0]])
    for i in range(1, n):
        e = e * ET.SE3(np.linalg.inv(frames[i - 1]) @ frames[i]) * ET.Rz(qlim=[lo[i], hi[i]])
    return e * ET.SE3(np.linalg.inv(frames[-1]) @ M)


def main():
    path, prefix = sys.argv[1], sys.argv[2]
    n, lo, hi, guess, M, S, targets = read(path)
    ets = ets_of(n, lo, hi, M, S)
    q = np.zeros(n)
    assert np.allclose(ets.fkine(q).A, M, atol=1e-12)
    np.random.seed(20111215)  # ik_LM's restarts draw from numpy's global generator
    for t in targets[:20]:
        ets.ik_LM(t, q0=guess, ilimit=30, slimit=100, tol=1e-12, joint_limits=True,
                  method="sugihara", k=1e-4)
    total, solved = 0.0, 0
    with open(prefix + ".rtb_lm.txt", "w") as f:
        for t in targets:
            t0 = time.perf_counter()
            sol = ets.ik_LM(t, q0=guess, ilimit=30, slimit=100, tol=1e-12, joint_limits=True,
                            method="sugihara", k=1e-4)
            us = (time.perf_counter() - t0) * 1e6
            qs, ok = np.ravel(sol.q), bool(sol.success)
            total += us
            solved += ok
            f.write(f"{us:.3f} {int(ok)} " + " ".join(repr(float(x)) for x in qs) + "\n")
    print(f"rtb_lm: {solved}/{len(targets)} reported solved, mean {total / len(targets):.1f} us",
          file=sys.stderr)


if __name__ == "__main__":
    main()
