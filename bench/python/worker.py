#!/usr/bin/env python3
"""The Python worker of the interleaved benchmark (bench/driver.py).

Contestants, on the shared benchmark states (build/bench/states.json, $MR_BENCH_STATES):
  python     the reference modern_robotics 1.1.1 on numpy
  python_rs  modern_robotics_rs, the drop-in package over the Rust crate (same function
             names), when it is importable; the column is left out quietly when it is not

The timed calls are (function, arguments) pairs, the arguments built once before timing
(float64 arrays, the lists Mlist and Glist of arrays, as the reference's users pass them),
run in turn as `f(*args)` from an itertools.cycle: the loop costs about 20 ns a call, the
same for both contestants, instead of the ~100 ns of a Python lambda with lookups, which
would sit in both columns and hide the drop-in's own time. They are
bench_reference.call_pairs, of which bench_reference.calls_for makes its lambdas.

Each contestant is first checked, through the very pairs that are timed, against the
reference's outputs stored in the states file (1e-9 relative above 1; IKinSpace's angles
1e-6 and its success flag exactly; the derivative rows against the file's 34-digit values,
1e-9 for the drop-in's analytic functions, 1e-5 for the reference's central differences): the reference itself on the first states (a
determinism check of the file), the drop-in on every state. On any disagreement the worker
prints "fail ..." and exits 1.

Then it serves the line protocol of bench/common/worker.hpp on stdin/stdout: "list",
"info", "time ROW CONTESTANT K" -> "ok NS null null" (the thread's CPU time per call,
garbage collection off inside the block; hardware counters are not read from Python),
"quit".
"""
import gc
import importlib
import itertools
import json
import os
import sys
import time

import modern_robotics as mr
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_reference import (DERIVATIVE_KEYS, DERIVATIVES, FUNCTIONS, call_pairs,  # noqa: E402
                             derivative_pairs)

TOL = 1e-9
IK_TOL = 1e-6
# The reference's central differences (the python column of the derivative rows) against
# the 34-digit values: a float central difference agrees to ~1e-8 (ID), ~2e-6 (FD) here
# (bench/rust's FD_TOL).
FD_TOL = 1e-5
# States the reference re-checks itself on (it produced the expected values).
REFERENCE_CHECK_STATES = 16


def deviation(actual, expected):
    a = np.asarray(actual, dtype=float)
    e = np.asarray(expected, dtype=float)
    if a.shape != e.shape:
        return float("inf")
    if a.size == 0:
        return 0.0
    d = np.abs(a - e) / np.maximum(1.0, np.abs(e))
    return float("nan") if np.isnan(d).any() else float(d.max())


def check(name, robot, calls, states):
    """Worst deviation per function over the first `states` states; True if all agree."""
    ok = True
    ex = robot["expected"]
    for f in FUNCTIONS:
        worst, tol = 0.0, (IK_TOL if f == "IKinSpace" else TOL)
        for i in range(states):
            try:
                fn, args = calls[f][i]
                got = fn(*args)
            except Exception as e:  # a drop-in that raises on valid input fails the check
                print(f"check {name} {robot['name']} {f} state {i}: raised {e!r}")
                worst = float("nan")
                break
            if f == "IKinSpace":
                dev = deviation(got[0], ex[f]["thetalist"][i])
                if bool(got[1]) != bool(ex[f]["success"][i]):
                    dev = float("inf")
            else:
                dev = deviation(got, ex[f][i])
            worst = dev if not (dev <= worst) else worst
        good = worst <= tol
        ok = ok and good
        print(f"check {name} {robot['name']:6} {f:16} worst {worst:.2e} over {states} states: "
              f"{'ok' if good else 'FAIL'}")
    return ok


def check_derivatives(name, robot, pairs, states):
    """The derivative rows: worst deviation from the states file's 34-digit values (1e-9 for
    an analytic drop-in, FD_TOL for the reference's central differences)."""
    ok = True
    ex = robot["expected"]
    tol = FD_TOL if name == "python" else TOL
    for f in DERIVATIVES:
        worst = 0.0
        for i in range(states):
            fn, args = pairs[f][i]
            try:
                got = fn(*args)
            except Exception as e:
                print(f"check {name} {robot['name']} {f} state {i}: raised {e!r}")
                worst = float("nan")
                break
            if len(got) != len(DERIVATIVE_KEYS[f]):
                worst = float("inf")
                break
            for g, key in zip(got, DERIVATIVE_KEYS[f]):
                dev = deviation(g, ex[f][key][i])
                worst = dev if not (dev <= worst) else worst
        good = worst <= tol
        ok = ok and good
        print(f"check {name} {robot['name']:6} {f:26} worst {worst:.2e} (tolerance {tol:g}) over "
              f"{states} states: {'ok' if good else 'FAIL'}")
    return ok


def looped(pairs):
    """A block runner: k calls on the next states in turn, keeping its place (the cycle)."""
    it = itertools.cycle(pairs)
    islice = itertools.islice

    def run(k):
        for fn, args in islice(it, k):
            fn(*args)
    return run


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    path = os.environ.get("MR_BENCH_STATES") or os.path.join(root, "build", "bench", "states.json")
    with open(path) as f:
        doc = json.load(f)
    libs = {"python": mr}
    info = [f"worker=python", f"python={sys.version.split()[0]}", f"numpy={np.__version__}",
            "modern_robotics=1.1.1", "harness=cycle_of_function_args_pairs"]
    try:
        rs = importlib.import_module("modern_robotics_rs")
        libs["python_rs"] = rs
        info.append(f"modern_robotics_rs={getattr(rs, '__version__', 'unknown')}")
    except ImportError:
        info.append("modern_robotics_rs=absent")
    contestants = {}
    ok = True
    for robot in doc["robots"]:
        for name, lib in libs.items():
            calls = call_pairs(robot, doc, lib)
            n = len(calls["FKinSpace"])
            ok = check(name, robot, calls, min(n, REFERENCE_CHECK_STATES) if name == "python" else n) and ok
            for f in FUNCTIONS:
                contestants[(f"{robot['name']}/{f}", name)] = looped(calls[f])
            dpairs = derivative_pairs(robot, lib)
            if dpairs is None:
                print(f"check {name} {robot['name']:6} derivatives: not in this package; rows left out")
                continue
            ok = check_derivatives(name, robot, dpairs,
                                   min(n, REFERENCE_CHECK_STATES) if name == "python" else n) and ok
            for f in DERIVATIVES:
                contestants[(f"{robot['name']}/{f}", name)] = looped(dpairs[f])
    if not ok:
        print("fail the Python contestants disagree with the reference's outputs; not timing", flush=True)
        return 1
    if "--check-only" in sys.argv:
        return 0
    print("ready", flush=True)
    for line in sys.stdin:
        words = line.split()
        if words == ["quit"]:
            break
        if words == ["list"]:
            reply = "rows " + " ".join(f"{r}:{c}" for r, c in contestants)
        elif words == ["info"]:
            reply = "info " + " ".join(info) + " counters=none counters_why=not_read_from_Python"
        elif len(words) == 4 and words[0] == "time":
            run = contestants.get((words[1], words[2]))
            try:
                k = int(words[3])
            except ValueError:
                k = 0
            if run is None:
                reply = f"err no contestant {words[2]} on row {words[1]}"
            elif k <= 0:
                reply = "err bad call count"
            else:
                # No garbage collection inside a block (as timeit does): a collection
                # would land in whichever contestant happened to be running.
                gc.disable()
                t0 = time.thread_time_ns()
                run(k)
                t1 = time.thread_time_ns()
                gc.enable()
                reply = f"ok {(t1 - t0) / k:.3f} null null"
        else:
            reply = f"err unknown command: {line.strip()}"
        print(reply, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
