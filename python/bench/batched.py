#!/usr/bin/env python3
"""Batched UR5 forward kinematics through modern_robotics_rs: states per second.

    python python/bench/batched.py [--states 1000000] [--repeat 3] [--out FILE.json]

Measures, on the same random UR5 states (fixtures/robots/ur5.json, seed fixed):

* ``Model.fkin_space_batch`` over all states on one thread, on two threads and on every
  core (rayon's default pool: RAYON_NUM_THREADS or one thread per core), into a
  preallocated ``out=`` array; the speed-up of all cores over one;
* the per-call loops a Python user writes, over fewer states (scaled to states/s):
  ``mr.FKinSpace(M, Slist, theta)`` of modern_robotics_rs, ``Model.fkin_space(theta)``,
  and the reference ``modern_robotics.FKinSpace``;
* the per-call cost of crossing into the extension and converting NumPy arguments: a call
  that converts nothing (``NearZero(0.0)``), one small float64 array in and out
  (``RotInv``), FKinSpace with float64 arrays and with nested lists, set against the
  compute time of one FK (the one-thread batched time per state);
* if ``pytorch_mr`` (PyPI ``pytorch-mr``) is importable, its batched ``FKinSpace`` over
  the same states in float64 on the CPU, as an outside anchor.

Each timing is the best of ``--repeat`` runs. Results go to ``--out`` (JSON) and stdout.
Timings are of this machine at this moment: on a shared, busy machine they are noisy, and
the multi-core figure depends on the cores that are free.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

import numpy as np

import modern_robotics_rs as mr

HERE = os.path.dirname(os.path.abspath(__file__))
UR5 = os.path.join(HERE, "..", "..", "fixtures", "robots", "ur5.json")


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def per_call(fn, args_list, repeat: int) -> float:
    """Seconds per call of fn(*args) over args_list (best of repeat)."""
    def loop():
        for a in args_list:
            fn(*a)
    return best(loop, repeat) / len(args_list)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--states", type=int, default=1_000_000)
    ap.add_argument("--loop-states", type=int, default=20_000,
                    help="states of the modern_robotics_rs per-call loops")
    ap.add_argument("--reference-states", type=int, default=1_000,
                    help="states of the reference's per-call loop")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--robot", default=UR5)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)

    with open(args.robot, encoding="utf-8") as f:
        robot = json.load(f)
    M = np.array(robot["M"], dtype=float)
    Slist = np.array(robot["Slist"], dtype=float)
    model = mr.Model(M, Slist, np.array(robot["Mlist"]), np.array(robot["Glist"]))
    n = model.dof
    rng = np.random.default_rng(12345)
    th = rng.uniform(-np.pi, np.pi, (args.states, n))
    out = np.empty((args.states, 4, 4))
    model.fkin_space_batch(th[:1000], out=out[:1000])  # warm the pool

    res = {"robot": robot.get("name", "ur5"), "n": n, "states": args.states,
           "repeat": args.repeat, "cpu_count": os.cpu_count(),
           "rayon_num_threads": os.environ.get("RAYON_NUM_THREADS"),
           "loadavg_before": list(os.getloadavg()), "python": platform.python_version(),
           "numpy": np.__version__, "batched": {}, "per_call": {}, "overhead_us": {}}

    for label, threads in (("1 thread", 1), ("2 threads", 2), ("all cores", None)):
        t = best(lambda: model.fkin_space_batch(th, out=out, threads=threads), args.repeat)
        res["batched"][label] = {"seconds": t, "states_per_s": args.states / t}
    one = res["batched"]["1 thread"]["states_per_s"]
    res["speedup_all_cores"] = res["batched"]["all cores"]["states_per_s"] / one
    res["speedup_2_threads"] = res["batched"]["2 threads"]["states_per_s"] / one
    # The batched rows are those of the per-state call (bit-identical).
    k = min(1000, args.states)
    assert np.array_equal(out[:k], np.array([model.fkin_space(t) for t in th[:k]]))

    loop = [(M, Slist, t) for t in th[:args.loop_states]]
    s = per_call(mr.FKinSpace, loop, args.repeat)
    res["per_call"]["modern_robotics_rs.FKinSpace"] = {"us": s * 1e6, "states_per_s": 1 / s}
    s = per_call(model.fkin_space, [(t,) for t in th[:args.loop_states]], args.repeat)
    res["per_call"]["Model.fkin_space"] = {"us": s * 1e6, "states_per_s": 1 / s}
    try:
        import modern_robotics as ref
    except ImportError:
        ref = None
    if ref is not None:
        s = per_call(ref.FKinSpace, loop[:args.reference_states], 1)
        res["per_call"]["modern_robotics.FKinSpace (reference)"] = {"us": s * 1e6,
                                                                     "states_per_s": 1 / s}

    R = np.eye(3)
    lists = [(M.tolist(), Slist.tolist(), t.tolist()) for t in th[:2000]]
    calls = {
        "NearZero(0.0): no array": (mr.NearZero, [(0.0,)] * 20000),
        "RotInv(3x3 float64)": (mr.RotInv, [(R,)] * 20000),
        "FKinSpace(float64 arrays)": (mr.FKinSpace, loop[:20000]),
        "FKinSpace(nested lists)": (mr.FKinSpace, lists),
    }
    for label, (fn, a) in calls.items():
        res["overhead_us"][label] = per_call(fn, a, args.repeat) * 1e6
    compute = 1e6 / one
    res["overhead_us"]["FK compute (1-thread batched, per state)"] = compute
    res["overhead_us"]["FKinSpace conversion and call (per call - compute)"] = (
        res["overhead_us"]["FKinSpace(float64 arrays)"] - compute)

    try:
        import torch
        import pytorch_mr
    except ImportError as e:
        res["pytorch_mr"] = {"installed": False, "why": f"not installed ({e})"}
    else:
        torch.set_num_threads(os.cpu_count() or 1)
        Mt = torch.tensor(M, dtype=torch.float64)
        St = torch.tensor(Slist, dtype=torch.float64)
        tt = torch.tensor(th, dtype=torch.float64)
        chunk = 100_000

        def fk(x):
            # pytorch_mr batches M with the states: one (4, 4) M expanded to (len, 4, 4).
            return pytorch_mr.FKinSpace(Mt.expand(len(x), 4, 4), St, x)

        def torch_fk():
            for i in range(0, args.states, chunk):
                fk(tt[i:i + chunk])
        try:
            t = best(torch_fk, args.repeat)
            Tt = fk(tt[:100]).numpy()
        except Exception as e:  # noqa: BLE001 -- an outside package: report, do not fail
            res["pytorch_mr"] = {"installed": True, "why": f"failed: {type(e).__name__}: {e}"}
        else:
            res["pytorch_mr"] = {
                "installed": True, "torch": torch.__version__,
                "torch_threads": torch.get_num_threads(), "seconds": t,
                "states_per_s": args.states / t, "chunk": chunk,
                "max_abs_diff_vs_rs_100_states": float(np.abs(Tt - out[:100]).max())}
    res["loadavg_after"] = list(os.getloadavg())

    print(f"Batched UR5 FKinSpace over {args.states} states (best of {args.repeat}; "
          f"load average {res['loadavg_before'][0]:.1f} on {os.cpu_count()} cores):")
    for label, r in res["batched"].items():
        print(f"  fkin_space_batch, {label:<10} {r['states_per_s']:>14,.0f} states/s  ({r['seconds']:.3f} s)")
    print(f"  speed-up all cores / 1 thread: {res['speedup_all_cores']:.2f}x "
          f"(2 threads: {res['speedup_2_threads']:.2f}x)")
    for label, r in res["per_call"].items():
        print(f"  per-call loop {label:<40} {r['states_per_s']:>12,.0f} states/s  ({r['us']:.2f} us/call)")
    if "states_per_s" in res["pytorch_mr"]:
        p = res["pytorch_mr"]
        print(f"  pytorch_mr.FKinSpace batched (torch {p['torch']}, {p['torch_threads']} threads) "
              f"{p['states_per_s']:,.0f} states/s")
    else:
        print(f"  pytorch_mr: {res['pytorch_mr']['why']}")
    print("Per-call cost (us):")
    for label, us in res["overhead_us"].items():
        print(f"  {label:<55} {us:8.3f}")
    if args.out:
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        with open(args.out, "w", encoding="utf-8") as f:
            json.dump(res, f, indent=1)
            f.write("\n")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
