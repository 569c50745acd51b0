"""The Python side of make bench-aik: every IK solution per call, one thread.

Contestants (each offered when its package imports):

  py_aik     modern_robotics_rs.AnalyticIkSolver(Slist, M, lower, upper).solve(T), T a 4×4
             float64 numpy array: every solution, wrapped into the limits
  py_ikgeo   ik_geo 1.0.3 (PyPI), Robot.<family>(H, P).get_ik(R, p) with the chain of
             ikgeo_<robot>.txt beside the query file; R = R_T R_Mᵀ given as its columns
             (ik_geo reads a nested list column by column) and p = p_T, as plain lists (its
             fastest input: numpy arrays cost it ~15 % more)

Every contestant's inputs are made before the clock. `bench_py.py --worker QUERIES` speaks
bench/ik/driver.py's protocol like bench/aik/rust: `run CONTESTANT FIRST COUNT OUT` times the
loop of calls alone with time.thread_time_ns (and perf_counter_ns for the wall time) and then
appends one `time_us count θ(1) … θ(count)` line per pose to OUT (time_us: the chunk's mean).
"""
import os
import platform
import sys
import time

import numpy as np

try:
    import modern_robotics_rs as mrs
    HAVE_AIK = hasattr(mrs, "AnalyticIkSolver")
except ImportError:
    mrs, HAVE_AIK = None, False
try:
    import ik_geo
except ImportError:
    ik_geo = None


def read(path):
    with open(path) as f:
        lines = f.read().splitlines()
    n, count = (int(x) for x in lines[0].split())
    lo, hi = (np.array(lines[i].split(), dtype=float) for i in (1, 2))
    M = np.array(lines[4].split(), dtype=float).reshape(4, 4)
    S = np.array(lines[5].split(), dtype=float).reshape(6, n)
    T = [np.array(ln.split(), dtype=float)[n:].reshape(4, 4) for ln in lines[6:6 + count]]
    return n, lo, hi, M, S, T


def read_ikgeo(path):
    d, name = os.path.split(path)
    with open(os.path.join(d, name.replace("targets_", "ikgeo_", 1))) as f:
        lines = f.read().splitlines()
    H = np.array(lines[1].split(), dtype=float).reshape(3, 6)
    P = np.array(lines[2].split(), dtype=float).reshape(3, 7)
    RM = np.array(lines[3].split(), dtype=float).reshape(3, 3)
    return lines[0].strip(), H, P, RM


class Bench:
    def __init__(self, path):
        self.n, lo, hi, M, S, self.T = read(path)
        self.contestants = []
        only = os.environ.get("MR_AIK_CONTESTANTS")
        want = (lambda c: c in only.split(",")) if only else (lambda c: True)
        if HAVE_AIK and want("py_aik"):
            self.aik = mrs.AnalyticIkSolver(S, M, lo, hi)
            self.contestants.append("py_aik")
        if ik_geo is not None and want("py_ikgeo"):
            self.family, H, P, RM = read_ikgeo(path)
            self.geo = getattr(ik_geo.Robot, self.family)(H.T.tolist(), P.T.tolist())
            self.geo_in = [((t[:3, :3] @ RM.T).T.tolist(), t[:3, 3].tolist()) for t in self.T]
            self.contestants.append("py_ikgeo")

    def run(self, contestant, first, count):
        end = first + count
        if count < 0 or end > len(self.T):
            raise ValueError(f"poses {first}..{end} outside the {len(self.T)} poses")
        if contestant == "py_aik":
            solve, inputs = self.aik.solve, self.T[first:end]
            w0, c0 = time.perf_counter_ns(), time.thread_time_ns()
            outs = [solve(t) for t in inputs]
            c1, w1 = time.thread_time_ns(), time.perf_counter_ns()
            sols = [np.asarray(o[0], dtype=float).reshape(-1, self.n) for o in outs]
        elif contestant == "py_ikgeo":
            get_ik, inputs = self.geo.get_ik, self.geo_in[first:end]
            w0, c0 = time.perf_counter_ns(), time.thread_time_ns()
            outs = [get_ik(R, p) for R, p in inputs]
            c1, w1 = time.thread_time_ns(), time.perf_counter_ns()
            sols = [np.array([q for q, _ls in o], dtype=float).reshape(-1, self.n) for o in outs]
        else:
            raise ValueError(f"unknown contestant '{contestant}'")
        return c1 - c0, w1 - w0, sols


def answer(bench, line):
    words = line.split()
    if words == ["info"]:
        vers = {"python": platform.python_version(), "numpy": np.__version__}
        if mrs is not None:
            vers["modern_robotics_rs"] = getattr(mrs, "__version__", "?")
        if ik_geo is not None:
            from importlib.metadata import version
            vers["ik_geo"] = version("ik_geo")
        return "info family=python clock=thread_time_ns " + " ".join(
            f"{k}={v}" for k, v in vers.items())
    if words == ["list"]:
        return "contestants " + " ".join(bench.contestants)
    if len(words) == 5 and words[0] == "run":
        try:
            cpu, wall, sols = bench.run(words[1], int(words[2]), int(words[3]))
        except (ValueError, RuntimeError) as e:
            return f"err {e}"
        if words[4] != "-":
            mean_us = wall / 1e3 / max(1, len(sols))
            with open(words[4], "a") as f:
                for s in sols:
                    f.write(f"{mean_us:.4f} {len(s)}" + "".join(f" {x!r}" for x in s.ravel().tolist()) + "\n")
        return f"ok {cpu} {wall} {sum(len(s) for s in sols)}"
    return f"err unknown command '{line.strip()}'"


def main():
    if len(sys.argv) != 3 or sys.argv[1] != "--worker":
        print("usage: bench_py.py --worker QUERIES", file=sys.stderr)
        return 2
    try:
        bench = Bench(sys.argv[2])
    except (OSError, ValueError, RuntimeError) as e:
        print(f"fail {e}", flush=True)
        return 1
    print("ready", flush=True)
    for line in sys.stdin:
        if line.strip() == "quit":
            break
        print(answer(bench, line), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
