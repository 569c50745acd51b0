"""Python's long calls (docs/SPEC.md §9 "Python's long calls", §6 rule 7): array arguments
are shape-checked from their shapes before anything is copied and every copy or output is
reserved fallibly (a broadcast view of 10^12 targets is a ValueError, never an abort);
`threads` is None or 1..256; solve, solve_batch and the Model batches notice Ctrl-C.

Each case that used to abort the interpreter (or to hang) runs in a subprocess with a
timeout, so that the suite survives a regression and names the case.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))

PRELUDE = textwrap.dedent("""
    import os, signal, sys, time
    # A process started with SIGINT ignored (a background job of a non-interactive shell,
    # e.g. `make test &` from a script) inherits the ignored disposition, and Python then
    # installs no KeyboardInterrupt handler: take Python's own, as an interactive one has.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    import numpy as np
    import modern_robotics_rs as mr
    sys.path.insert(0, {here!r})
    from common import robot
    ur5 = robot("ur5")
    M, S, Mlist, Glist, g = (ur5[k] for k in ("M", "Slist", "Mlist", "Glist", "g"))
    n = S.shape[1]
    model = mr.Model(M, S, Mlist, Glist)
    ik = mr.IkSolver(S, M, -np.pi * np.ones(n), np.pi * np.ones(n), max_time=None,
                     max_iterations=10)

    def report(f):
        try:
            f()
        except Exception as e:  # the class and the message, for the parent
            print("RAISED", type(e).__name__, "|", e, flush=True)
        else:
            print("RETURNED", flush=True)
""").format(here=HERE)


def run(code: str, timeout: float = 120) -> str:
    p = subprocess.run([sys.executable, "-c", PRELUDE + textwrap.dedent(code)],
                       capture_output=True, text=True, timeout=timeout)
    assert p.returncode == 0, f"exit {p.returncode}\nstdout: {p.stdout}\nstderr: {p.stderr[-3000:]}"
    return p.stdout.strip().splitlines()[-1]


HUGE = 10**12
# Calls on broadcast views (no memory of their own) whose copy or output would need
# terabytes: (expected exception, code of the call).
SIZE_CASES = {
    "solve_batch": ("InvalidArgument", "ik.solve_batch(np.broadcast_to(M, (HUGE, 4, 4)))"),
    "solve_batch one guess": ("InvalidArgument",
                              "ik.solve_batch(np.broadcast_to(M, (HUGE, 4, 4)), np.zeros(n))"),
    "solve_batch guesses": ("InvalidArgument",
                            "ik.solve_batch(np.broadcast_to(M, (HUGE, 4, 4)), "
                            "np.broadcast_to(np.zeros(n), (HUGE, n)))"),
    "solve_batch out": ("DimensionMismatch",
                        "ik.solve_batch(np.broadcast_to(M, (HUGE, 4, 4)), out=np.zeros((3, n)))"),
    "solve_batch guesses mismatch": ("DimensionMismatch",
                                     "ik.solve_batch(np.broadcast_to(M, (HUGE, 4, 4)), "
                                     "np.broadcast_to(np.zeros(n), (HUGE - 1, n)))"),
    "fkin_space_batch": ("InvalidArgument",
                         "model.fkin_space_batch(np.broadcast_to(np.zeros(n), (HUGE, n)))"),
    "fkin_space_batch int": ("InvalidArgument",
                             "model.fkin_space_batch(np.broadcast_to(np.zeros(n, dtype=np.int64), "
                             "(HUGE, n)))"),
    "fkin_space_batch out": ("DimensionMismatch",
                             "model.fkin_space_batch(np.broadcast_to(np.zeros(n), (HUGE, n)), "
                             "out=np.zeros((2, 4, 4)))"),
    "jacobian_space_batch": ("InvalidArgument",
                             "model.jacobian_space_batch(np.broadcast_to(np.zeros(n), (HUGE, n)))"),
    "mass_matrix_batch": ("InvalidArgument",
                          "model.mass_matrix_batch(np.broadcast_to(np.zeros(n), (HUGE, n)))"),
    "inverse_dynamics_batch": ("InvalidArgument",
                               "model.inverse_dynamics_batch(Z, Z, Z, g, np.zeros(6))"),
    "forward_dynamics_batch": ("InvalidArgument",
                               "model.forward_dynamics_batch(Z, Z, Z, g, "
                               "np.broadcast_to(np.zeros(6), (HUGE, 6)))"),
    "dynamics rows mismatch": ("DimensionMismatch",
                               "model.inverse_dynamics_batch(Z, Z[:5], Z, g, np.zeros(6))"),
    "FKinSpace": ("DimensionMismatch",
                  "mr.FKinSpace(M, np.broadcast_to(S[:, :1], (6, 6 * 10**9)), np.zeros(6))"),
    "FKinSpace rows": ("DimensionMismatch",
                       "mr.FKinSpace(M, np.broadcast_to(np.zeros((7, 1)), (7, 6 * 10**9)), "
                       "np.zeros(6))"),
    "FKinSpace both huge": ("InvalidArgument",
                            "mr.FKinSpace(M, np.broadcast_to(np.zeros((6, 1)), (6, 6 * 10**9)), "
                            "np.broadcast_to(0.0, (6 * 10**9,)))"),
    "JacobianBody": ("DimensionMismatch",
                     "mr.JacobianBody(np.broadcast_to(S[:, :1], (6, 6 * 10**9)), np.zeros(6))"),
    "IkSolver": ("DimensionMismatch",
                 "mr.IkSolver(np.broadcast_to(S[:, :1], (6, 6 * 10**9)), M, np.zeros(6), np.zeros(6))"),
    "IKinSpaceLimited": ("DimensionMismatch",
                         "mr.IKinSpaceLimited(np.broadcast_to(S[:, :1], (6, 6 * 10**9)), M, M, "
                         "np.zeros(6), np.zeros(6))"),
    "IkSolver both huge": ("InvalidArgument",
                           "mr.IkSolver(np.broadcast_to(S[:, :1], (6, 6 * 10**9)), M)"),
    "MassMatrix": ("DimensionMismatch",
                   "mr.MassMatrix(np.zeros(n), np.broadcast_to(Mlist[0], (10**9, 4, 4)), Glist, S)"),
    "InverseDynamics Glist": ("DimensionMismatch",
                              "mr.InverseDynamics(np.zeros(n), np.zeros(n), np.zeros(n), g, "
                              "np.zeros(6), Mlist, np.broadcast_to(Glist[0], (10**9, 6, 6)), S)"),
}


@pytest.mark.parametrize("case", sorted(SIZE_CASES))
def test_sizes_are_checked_before_anything_is_copied(case):
    want, call = SIZE_CASES[case]
    line = run(f"HUGE = {HUGE}\nZ = np.broadcast_to(np.zeros(n), (HUGE, n))\n"
               f"report(lambda: {call})")
    assert line.startswith(f"RAISED {want} |"), line
    if want == "InvalidArgument":
        assert "too large to allocate" in line, line


THREADS_CALLS = {
    "IkSolver.solve_batch": "ik.solve_batch(np.array([M]), threads={t})",
    "Model.fkin_space_batch": "model.fkin_space_batch(np.zeros((2, n)), threads={t})",
    "Model.jacobian_space_batch": "model.jacobian_space_batch(np.zeros((2, n)), threads={t})",
    "Model.mass_matrix_batch": "model.mass_matrix_batch(np.zeros((2, n)), threads={t})",
    "Model.inverse_dynamics_batch":
        "model.inverse_dynamics_batch(np.zeros((2, n)), np.zeros((2, n)), np.zeros((2, n)), g, "
        "np.zeros(6), threads={t})",
    "Model.forward_dynamics_batch":
        "model.forward_dynamics_batch(np.zeros((2, n)), np.zeros((2, n)), np.zeros((2, n)), g, "
        "np.zeros(6), threads={t})",
}


@pytest.mark.parametrize("function", sorted(THREADS_CALLS))
def test_threads_is_none_or_one_to_256(function):
    code = "\n".join(f"report(lambda: {THREADS_CALLS[function].format(t=t)})"
                     for t in (0, 257, 2**40, 2**70, None, 1, 2))
    p = subprocess.run([sys.executable, "-c", PRELUDE + code], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr[-3000:]
    lines = p.stdout.strip().splitlines()
    for t, line in zip((0, 257, 2**40, 2**70), lines):
        assert line == (f"RAISED InvalidArgument | {function}: threads = {t} must be an integer "
                        "in 1..256, or None for one thread per CPU"), line
    assert lines[4:] == ["RETURNED"] * 3, lines


def interrupted_after(code: str, wait: float = 0.5, bound: float = 3.0):
    """Runs `code` (which prints "ready" just before its long call, then "interrupted" with
    the state of its out= array on KeyboardInterrupt) in a subprocess, sends SIGINT `wait`
    seconds after "ready", and returns the child's last line and the seconds from the
    signal to the child's exit."""
    p = subprocess.Popen([sys.executable, "-u", "-c", PRELUDE + textwrap.dedent(code)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "ready"
        time.sleep(wait)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        took = time.monotonic() - sent
    finally:
        p.kill()
        p.wait()
    assert p.returncode == 0, err[-3000:]
    return out.strip().splitlines()[-1], took


LONG_SOLVE = """
    far = np.eye(4); far[0, 3] = 5.0  # out of reach: the solve runs its whole budget
    slow = mr.IkSolver(S, M, -np.pi * np.ones(n), np.pi * np.ones(n), max_time=8)
    print("ready", flush=True)
    t0 = time.monotonic()
    try:
        {call}
        print("finished", time.monotonic() - t0)
    except KeyboardInterrupt:
        print("interrupted", {state})
"""


def test_ctrl_c_interrupts_a_long_solve():
    line, took = interrupted_after(LONG_SOLVE.format(call="slow.solve(far)", state="''"))
    assert line.startswith("interrupted"), line
    assert took < 3.0, took


def test_ctrl_c_interrupts_a_long_solve_batch_and_writes_nothing():
    code = LONG_SOLVE.format(
        call="slow.set_options(max_time=0.01)\n"
             "        out = np.full((3000, n), 7.0)\n"
             "        slow.solve_batch(np.broadcast_to(far, (3000, 4, 4)), out=out, threads=2)",
        state="bool((out == 7.0).all())")
    line, took = interrupted_after(code)
    assert line == "interrupted True", line
    assert took < 3.0, took


def test_ctrl_c_interrupts_a_long_model_batch():
    # A 1000-joint chain, one thread, 400 000 states: about ten seconds uninterrupted (30 µs
    # a state here).
    code = """
        k = 1000
        Sk = np.tile(S[:, :1], (1, k))
        big = mr.Model(M, Sk, np.broadcast_to(np.eye(4), (k + 1, 4, 4)),
                       np.broadcast_to(np.eye(6), (k, 6, 6)))
        th = np.zeros((400_000, k))  # untouched zero pages: no memory of their own
        print("ready", flush=True)
        t0 = time.monotonic()
        try:
            big.fkin_space_batch(th, threads=1)
            print("finished", time.monotonic() - t0)
        except KeyboardInterrupt:
            print("interrupted")
    """
    line, took = interrupted_after(code)
    assert line == "interrupted", line
    assert took < 3.0, took
