#!/usr/bin/env python3
"""Time the Python reference (modern_robotics 1.1.1) alone, on the benchmark states.

`make bench` times the Python columns through bench/python/worker.py, interleaved with the
others; this script stays for a look at the reference alone, and provides `calls_for`
(one callable per function and state, for the reference or a drop-in with the same names)
to the worker.

Reads build/bench/states.json (bench/python/make_states.py), calls each benchmarked
function of the reference on the first --states states in turn, once untimed as warm-up,
then --repeats timed passes with timeit, and writes the median per-call time of the passes
to build/bench/python.json. The clock is the thread's CPU time (time.thread_time_ns), as
for the other columns, so that the other processes on a shared machine do not inflate it.
The reference is far slower than the compiled libraries, so it gets far fewer calls: the
counts are written next to each time.
"""
import argparse
import json
import os
import statistics
import time
import timeit

import modern_robotics as mr
import numpy as np

FUNCTIONS = ("MatrixExp6", "MatrixLog6", "FKinSpace", "JacobianSpace", "IKinSpace",
             "InverseDynamics", "MassMatrix", "ForwardDynamics")


# The slowest functions (milliseconds a call) get a quarter of the states.
SLOW = ("IKinSpace", "MassMatrix", "ForwardDynamics")


def call_pairs(robot, doc, lib=mr):
    """Per function, one (function, args) pair per state, built before timing: `lib` is the
    reference `modern_robotics` or a drop-in with the same function names."""
    g = np.array(robot["g"], dtype=float)
    M = np.array(robot["M"], dtype=float)
    S = np.array(robot["Slist"], dtype=float)
    Ml = [np.array(m, dtype=float) for m in robot["Mlist"]]
    Gl = [np.array(m, dtype=float) for m in robot["Glist"]]
    F = np.zeros(6)
    st = {k: [np.array(x, dtype=float) for x in v] for k, v in robot["states"].items()}
    eomg, ev = doc["eomg"], doc["ev"]
    th, dth = st["thetalist"], st["dthetalist"]
    idx = range(len(th))
    return {
        "MatrixExp6": [(lib.MatrixExp6, (st["se3mat"][i],)) for i in idx],
        "MatrixLog6": [(lib.MatrixLog6, (st["T"][i],)) for i in idx],
        "FKinSpace": [(lib.FKinSpace, (M, S, th[i])) for i in idx],
        "JacobianSpace": [(lib.JacobianSpace, (S, th[i])) for i in idx],
        "IKinSpace": [(lib.IKinSpace, (S, M, st["Tsd"][i], st["thetalist0"][i], eomg, ev))
                      for i in idx],
        "InverseDynamics": [(lib.InverseDynamics,
                             (th[i], dth[i], st["ddthetalist"][i], g, F, Ml, Gl, S)) for i in idx],
        "MassMatrix": [(lib.MassMatrix, (th[i], Ml, Gl, S)) for i in idx],
        "ForwardDynamics": [(lib.ForwardDynamics,
                             (th[i], dth[i], st["taulist"][i], g, F, Ml, Gl, S)) for i in idx],
    }


# The derivative rows. The reference has no derivatives: its column is what a reference user
# would write, central differences of its InverseDynamics / ForwardDynamics (2n calls per
# differentiated input, step FD_STEP), and M^-1 as np.linalg.inv(MassMatrix) (cheaper than
# 2n more ForwardDynamics calls). The drop-in's are its analytic functions.
DERIVATIVES = ("InverseDynamicsDerivatives", "ForwardDynamicsDerivatives")
# Their outputs' keys in the states file, in the order the functions return them.
DERIVATIVE_KEYS = {"InverseDynamicsDerivatives": ("dtau_dtheta", "dtau_ddtheta"),
                   "ForwardDynamicsDerivatives": ("dddtheta_dtheta", "dddtheta_ddtheta",
                                                  "dddtheta_dtau")}
FD_STEP = 1e-6


def _central(f, x):
    """(f(x + h e_k) - f(x - h e_k)) / 2h as column k: 2n calls of f."""
    cols = []
    for k in range(len(x)):
        xp = x.copy()
        xm = x.copy()
        xp[k] += FD_STEP
        xm[k] -= FD_STEP
        cols.append((f(xp) - f(xm)) / (2 * FD_STEP))
    return np.column_stack(cols)


def reference_id_derivatives(th, dth, ddth, g, F, Ml, Gl, S):
    """(dtau/dtheta, dtau/ddtheta) by central differences of the reference's InverseDynamics."""
    return (_central(lambda q: mr.InverseDynamics(q, dth, ddth, g, F, Ml, Gl, S), th),
            _central(lambda v: mr.InverseDynamics(th, v, ddth, g, F, Ml, Gl, S), dth))


def reference_fd_derivatives(th, dth, tau, g, F, Ml, Gl, S):
    """(dddtheta/dtheta, dddtheta/ddtheta, M^-1) by central differences of the reference's
    ForwardDynamics and the inverse of its MassMatrix."""
    return (_central(lambda q: mr.ForwardDynamics(q, dth, tau, g, F, Ml, Gl, S), th),
            _central(lambda v: mr.ForwardDynamics(th, v, tau, g, F, Ml, Gl, S), dth),
            np.linalg.inv(mr.MassMatrix(th, Ml, Gl, S)))


def derivative_pairs(robot, lib=mr):
    """Per derivative row, one (function, args) pair per state: the reference's central
    differences for `mr`, the drop-in's functions otherwise (None if it lacks them)."""
    if lib is mr:
        fid, ffd = reference_id_derivatives, reference_fd_derivatives
    else:
        fid = getattr(lib, "InverseDynamicsDerivatives", None)
        ffd = getattr(lib, "ForwardDynamicsDerivatives", None)
        if fid is None or ffd is None:
            return None
    g = np.array(robot["g"], dtype=float)
    S = np.array(robot["Slist"], dtype=float)
    Ml = [np.array(m, dtype=float) for m in robot["Mlist"]]
    Gl = [np.array(m, dtype=float) for m in robot["Glist"]]
    F = np.zeros(6)
    st = {k: [np.array(x, dtype=float) for x in robot["states"][k]]
          for k in ("thetalist", "dthetalist", "ddthetalist", "taulist")}
    th, dth = st["thetalist"], st["dthetalist"]
    idx = range(len(th))
    return {
        "InverseDynamicsDerivatives": [(fid, (th[i], dth[i], st["ddthetalist"][i], g, F, Ml, Gl, S))
                                       for i in idx],
        "ForwardDynamicsDerivatives": [(ffd, (th[i], dth[i], st["taulist"][i], g, F, Ml, Gl, S))
                                       for i in idx],
    }


def calls_for(robot, doc, lib=mr):
    """One zero-argument callable per (function, state): the pairs of call_pairs."""
    return {f: [lambda fn=fn, args=args: fn(*args) for fn, args in pairs]
            for f, pairs in call_pairs(robot, doc, lib).items()}


def time_calls(calls, repeats):
    def run():
        for c in calls:
            c()
    run()  # warm-up
    timer = timeit.Timer(run, timer=time.thread_time)
    passes = timer.repeat(repeat=repeats, number=1)
    return statistics.median(passes) / len(calls) * 1e9


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--states-file", default=os.path.join(root, "build", "bench", "states.json"))
    ap.add_argument("--out", default=os.path.join(root, "build", "bench", "python.json"))
    ap.add_argument("--states", type=int, default=64, help="states per function (the SLOW ones: a quarter)")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    with open(args.states_file) as f:
        doc = json.load(f)
    out = {"tool": "timeit", "clock": "time.thread_time (thread CPU time)",
           "modern_robotics": "1.1.1", "numpy": np.__version__, "robots": {}}
    for robot in doc["robots"]:
        res = {}
        for name, calls in calls_for(robot, doc).items():
            k = max(1, args.states // 4) if name in SLOW else args.states
            k = min(k, len(calls))
            ns = time_calls(calls[:k], args.repeats)
            res[name] = {"ns": ns, "calls": k * args.repeats, "states": k, "repeats": args.repeats}
            print(f"python {robot['name']:6s} {name:16s} {ns / 1e3:10.1f} us/call "
                  f"({k} states x {args.repeats} passes, after 1 warm-up pass)")
        out["robots"][robot["name"]] = res
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(out, f, indent=1)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
