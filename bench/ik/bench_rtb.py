"""make bench-ik: the Robotics Toolbox for Python's C++ Levenberg–Marquardt (ETS.ik_LM,
Sugihara damping) on the benchmark's queries (bench/ik/make_targets.py), one thread.

The chain (M, Slist) becomes an ETS: for joint i a constant frame F_i at the point of the
axis closest to the origin with its z-axis along ω_i, so that e^[S_i]θ = F_i Rz(θ) F_i⁻¹ and
FK = F_1 Rz(θ1) F_1⁻¹F_2 Rz(θ2) ⋯ F_n⁻¹ M. Joint limits as qlim, joint_limits=True,
ilimit=30 iterations per search, slimit=100 searches (random restarts), tol = 1e-12 on
E = ½eᵀe (so ‖e‖ ≤ 1.4e-6), k = 1e-4 (the toolbox's recommended gain for Sugihara's
damping; with the default k = 1 it solved none of 200 UR5 queries, with k = 0.01 16 of 20). The time of a query includes the Python call (a few µs).

Two modes:

    bench_rtb.py --worker QUERIES     a persistent worker of bench/ik/driver.py: reads the
                                      queries, builds the ETS, prints "ready", then
                                      answers one line per command on stdin:
        info                            -> info key=value ...
        list                            -> contestants rtb_lm
        run CONTESTANT FIRST COUNT OUT  -> ok CPU_NS WALL_NS SOLVED
        quit
    bench_rtb.py QUERIES OUT_PREFIX   every query once, into OUT_PREFIX.rtb_lm.txt

"run" solves queries FIRST .. FIRST+COUNT-1 and appends "time_us success theta_1 ... theta_n"
per query to OUT ("-": discard, a warm-up), the query's wall time (time.perf_counter); the
answer carries the thread CPU time of the chunk's solves (time.thread_time_ns), the sum of
their wall times (ns) and how many the toolbox reported solved. A bad command gets
"err <why>".

ik_LM's random restarts are drawn in the toolbox's C++ (Eigen's VectorX::Random, that is the C
library's rand()): that generator is re-seeded (srand) before every query with SEED + the
query's index (outside the clock), so a query's answer does not depend on how the queries are
cut into rounds, on the warm-up, or on which process solves them.
"""

import ctypes
import os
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


SEED = 20111215
_LIBC = ctypes.CDLL(None)  # the process's C library, whose rand() the toolbox's C++ draws from
CONTESTANTS = ("rtb_lm",)


def solve(ets, guess, target):
    return ets.ik_LM(target, q0=guess, ilimit=30, slimit=100, tol=1e-12, joint_limits=True,
                     method="sugihara", k=1e-4)


class Bench:
    """The queries of one file and their ETS, ready to be solved in chunks."""

    def __init__(self, path):
        self.n, lo, hi, self.guess, M, S, self.targets = read(path)
        self.ets = ets_of(self.n, lo, hi, M, S)
        if not np.allclose(self.ets.fkine(np.zeros(self.n)).A, M, atol=1e-12):
            raise ValueError("the ETS's home pose is not M")

    def run(self, contestant, first, count):
        """(cpu_ns, wall us per query, success flags, θ per query) of queries first..first+count."""
        if contestant not in CONTESTANTS:
            raise ValueError(f"unknown contestant '{contestant}'")
        if first < 0 or count < 0 or first + count > len(self.targets):
            raise ValueError(f"queries {first}+{count} outside the {len(self.targets)} queries")
        us, ok, qs = [0.0] * count, [False] * count, [None] * count
        cpu = 0
        for k in range(count):
            _LIBC.srand(ctypes.c_uint(SEED + first + k))
            t = self.targets[first + k]
            c0 = time.thread_time_ns()
            t0 = time.perf_counter()
            sol = solve(self.ets, self.guess, t)
            us[k] = (time.perf_counter() - t0) * 1e6
            cpu += time.thread_time_ns() - c0
            ok[k], qs[k] = bool(sol.success), np.ravel(sol.q)
        return cpu, us, ok, qs


def append_chunk(path, us, ok, qs):
    if path == "-":
        return
    with open(path, "a") as f:
        for u, s, q in zip(us, ok, qs):
            f.write(f"{u:.3f} {int(s)} " + " ".join(repr(float(x)) for x in q) + "\n")


def answer(bench, line):
    w = line.split()
    if w == ["info"]:
        import platform
        return (f"info family=rtb contestants={','.join(CONTESTANTS)} clock=thread_time_ns "
                f"python={platform.python_version()} numpy={np.__version__} "
                f"roboticstoolbox={getattr(rtb, '__version__', 'unknown')} "
                f"queries={len(bench.targets)} n={bench.n}")
    if w == ["list"]:
        return "contestants " + " ".join(CONTESTANTS)
    if len(w) == 5 and w[0] == "run":
        try:
            if not (w[2].isdigit() and w[3].isdigit()):
                raise ValueError(f"FIRST and COUNT must be counts, got '{w[2]} {w[3]}'")
            cpu, us, ok, qs = bench.run(w[1], int(w[2]), int(w[3]))
            append_chunk(w[4], us, ok, qs)
            return f"ok {cpu} {sum(us) * 1e3:.0f} {sum(ok)}"
        except (ValueError, OSError) as e:
            return f"err {e}"
    return f"err unknown command '{line.strip()}'"


def worker(path):
    try:
        bench = Bench(path)
    except (OSError, ValueError) as e:
        print(f"fail {e}", flush=True)
        return 1
    print("ready", flush=True)
    for line in sys.stdin:
        if line.strip() == "quit":
            break
        print(answer(bench, line), flush=True)
    return 0


def once(path, prefix):
    bench = Bench(path)
    count = len(bench.targets)
    bench.run("rtb_lm", 0, min(20, count))  # warm-up
    _, us, ok, qs = bench.run("rtb_lm", 0, count)
    out = prefix + ".rtb_lm.txt"
    if os.path.exists(out):
        os.remove(out)
    append_chunk(out, us, ok, qs)
    print(f"rtb_lm: {sum(ok)}/{count} reported solved, mean {sum(us) / max(1, count):.1f} us",
          file=sys.stderr)
    return 0


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--worker":
        return worker(sys.argv[2])
    if len(sys.argv) == 3 and not sys.argv[1].startswith("--"):
        return once(sys.argv[1], sys.argv[2])
    print("usage: bench_rtb.py --worker QUERIES | bench_rtb.py QUERIES OUT_PREFIX", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
