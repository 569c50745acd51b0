#!/usr/bin/env python3
"""Batched UR5 forward kinematics through modern_robotics_rs: states per second.

    python python/bench/batched.py [--states 1000000] [--rounds 25] [--threads K] [--out FILE.json]
    (--repeat is another name of --rounds)

On the same random UR5 states (fixtures/robots/ur5.json, seed fixed), the contestants are

* ``loop``        the per-call loop a Python user writes, ``mr.FKinSpace(M, Slist, theta)``
                  over ``--loop-states`` of the states (scaled to states/s);
* ``loop_model``  the same loop over ``Model.fkin_space(theta)``;
* ``reference``   the loop over the reference ``modern_robotics.FKinSpace`` on
                  ``--reference-states`` states, when the reference is installed;
* ``batch_1``     ``Model.fkin_space_batch`` over all states on a pool of one thread;
* ``batch_2``     the same on a pool of two threads;
* ``batch_all``   the same on a pool of ``--threads`` threads (default: every core this
                  process may run on), each batch into a preallocated ``out=`` array;
* ``torch``       if ``pytorch_mr`` (PyPI ``pytorch-mr``) is importable, its batched
                  ``FKinSpace`` over the same states, float64 on the CPU, as an outside anchor
                  (``MR_PY_TORCH=1`` makes its absence an error instead of a note).

Method: one untimed warm-up round, then ``--rounds`` rounds; in each round every contestant
runs once, in a shuffled order, timed by the wall clock (the batched calls run on several
threads). A drift of the machine's speed so hits every contestant alike. Per contestant the
median states/s over the rounds with its quartiles; per round the ratio batch_all/batch_1
(the speed-up of all cores over one) and batch_1/loop, reported as the median of the
per-round ratios with its quartiles. The pools are built once, by the warm-up (the package
keeps the pool of each ``threads=k``).

Checks before any timing: the one-, two- and all-thread batches are equal bit for bit, the
first 1000 rows equal the per-state ``Model.fkin_space`` bit for bit and ``mr.FKinSpace``
(the same product, evaluated in another order) within 1e-12.

Also measured (best of --rounds passes): the per-call cost of crossing into the extension
and converting NumPy arguments: a call that converts nothing (``NearZero(0.0)``), a 3-vector
in and out (``Normalize``), a 3-vector in and a 3x3 out (``VecToso3``), one 3x3 in and out (``RotInv``), FKinSpace with float64
arrays and with nested lists, set against the compute time of one FK (the one-thread
batched time per state in its fastest round).

Prints the CPU model, the cores, the affinity and the load average; writes ``--out`` (JSON).
The speed-up of all cores needs those cores idle: on a busy machine it measures the others'
work.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import random
import sys
import time

import numpy as np

import modern_robotics_rs as mr

HERE = os.path.dirname(os.path.abspath(__file__))
UR5 = os.path.join(HERE, "..", "..", "fixtures", "robots", "ur5.json")


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def affinity() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def quartiles(xs):
    q1, med, q3 = np.percentile(np.asarray(xs, dtype=float), [25, 50, 75])
    return {"median": float(med), "q1": float(q1), "q3": float(q3)}


def per_call_us(fn, args_list, passes: int) -> float:
    """Microseconds per call of fn(*a) over args_list, best of `passes` passes."""
    best = float("inf")
    for _ in range(passes):
        t0 = time.perf_counter()
        for a in args_list:
            fn(*a)
        best = min(best, time.perf_counter() - t0)
    return best / len(args_list) * 1e6


def torch_contestant(M, Slist, th, required: bool):
    """(run, check) for pytorch_mr's batched FKinSpace, or (None, why)."""
    try:
        import torch
        import pytorch_mr
    except ImportError as e:
        if required:
            raise SystemExit(f"MR_PY_TORCH=1 but pytorch_mr does not import: {e}")
        return None, f"not installed ({e})"
    torch.set_num_threads(affinity())
    Mt = torch.tensor(M, dtype=torch.float64)
    St = torch.tensor(Slist, dtype=torch.float64)
    tt = torch.tensor(th, dtype=torch.float64)
    chunk = 100_000

    def fk(x):
        # pytorch_mr batches M with the states: one (4, 4) M expanded to (len, 4, 4).
        return pytorch_mr.FKinSpace(Mt.expand(len(x), 4, 4), St, x)

    def run():
        for i in range(0, len(tt), chunk):
            fk(tt[i:i + chunk])
        return len(tt)

    try:
        sample = fk(tt[:100]).numpy()
    except Exception as e:  # noqa: BLE001 -- an outside package: report, do not fail
        if required:
            raise SystemExit(f"pytorch_mr.FKinSpace failed: {type(e).__name__}: {e}")
        return None, f"failed: {type(e).__name__}: {e}"
    info = {"torch": torch.__version__, "torch_threads": torch.get_num_threads(),
            "chunk": chunk, "sample": sample}
    return run, info


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--states", type=int, default=1_000_000)
    ap.add_argument("--loop-states", type=int, default=20_000,
                    help="states of the per-call loops in each round")
    ap.add_argument("--reference-states", type=int, default=100,
                    help="states of the reference's per-call loop in each round")
    ap.add_argument("--rounds", "--repeat", type=int, default=25)
    ap.add_argument("--threads", type=int, default=affinity(),
                    help="threads of the all-core batch (default: the CPUs this process may use)")
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--robot", default=UR5)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    if args.states < 1 or args.rounds < 1 or args.threads < 1 or args.loop_states < 1:
        ap.error("--states, --rounds, --threads and --loop-states must be positive")

    with open(args.robot, encoding="utf-8") as f:
        robot = json.load(f)
    M = np.array(robot["M"], dtype=float)
    Slist = np.array(robot["Slist"], dtype=float)
    model = mr.Model(M, Slist, np.array(robot["Mlist"]), np.array(robot["Glist"]))
    n = model.dof
    rng = np.random.default_rng(args.seed)
    th = rng.uniform(-np.pi, np.pi, (args.states, n))
    out1 = np.empty((args.states, 4, 4))
    out2 = np.empty((args.states, 4, 4))
    outk = np.empty((args.states, 4, 4))
    loop_th = th[:min(args.loop_states, args.states)]

    # Correctness before any timing.
    model.fkin_space_batch(th, out=out1, threads=1)
    model.fkin_space_batch(th, out=out2, threads=2)
    model.fkin_space_batch(th, out=outk, threads=args.threads)
    if not (np.array_equal(out1, out2) and np.array_equal(out1, outk)):
        raise SystemExit("fail: the one-thread and the multi-thread batches differ")
    k = min(1000, args.states)
    per_state = np.array([model.fkin_space(t) for t in th[:k]])
    free = np.array([mr.FKinSpace(M, Slist, t) for t in th[:k]])
    if not np.array_equal(out1[:k], per_state):
        raise SystemExit("fail: batched rows differ from the per-state Model.fkin_space")
    if not np.allclose(out1[:k], free, rtol=0, atol=1e-12):
        raise SystemExit("fail: batched rows differ from mr.FKinSpace by more than 1e-12")

    def loop():
        f = mr.FKinSpace
        for t in loop_th:
            f(M, Slist, t)
        return len(loop_th)

    def loop_model():
        f = model.fkin_space
        for t in loop_th:
            f(t)
        return len(loop_th)

    def batch(out, threads):
        def run():
            model.fkin_space_batch(th, out=out, threads=threads)
            return args.states
        return run

    contestants = {
        "loop": loop,
        "loop_model": loop_model,
        "batch_1": batch(out1, 1),
        "batch_2": batch(out2, 2),
        "batch_all": batch(outk, args.threads),
    }
    try:
        import modern_robotics as reference
    except ImportError:
        reference = None
    if reference is not None:
        ref_th = th[:min(args.reference_states, args.states)]

        def reference_loop():
            f = reference.FKinSpace
            for t in ref_th:
                f(M, Slist, t)
            return len(ref_th)
        contestants["reference"] = reference_loop
    torch_run, torch_info = torch_contestant(M, Slist, th, os.environ.get("MR_PY_TORCH") == "1")
    if torch_run is not None:
        contestants["torch"] = torch_run
        torch_info["max_abs_diff_vs_rs_100_states"] = float(
            np.abs(torch_info.pop("sample") - out1[:100]).max())

    res = {"robot": robot.get("name", "ur5"), "n": n, "states": args.states,
           "loop_states": len(loop_th), "rounds": args.rounds, "threads_all": args.threads,
           "cpu_model": cpu_model(), "cpu_count": os.cpu_count(), "affinity": affinity(),
           "rayon_num_threads": os.environ.get("RAYON_NUM_THREADS"),
           "loadavg_before": list(os.getloadavg()), "python": platform.python_version(),
           "numpy": np.__version__, "modern_robotics_rs": getattr(mr, "__version__", "?"),
           "clock": "time.perf_counter (wall)", "checks": "batch_1 == batch_all bit for bit; "
           f"first {k} rows == Model.fkin_space bit for bit, within 1e-12 of mr.FKinSpace"}

    order = list(contestants)
    shuffle = random.Random(args.seed)
    rates = {c: [] for c in contestants}
    for r in range(args.rounds + 1):  # round 0: warm-up, not counted
        shuffle.shuffle(order)
        for c in order:
            t0 = time.perf_counter()
            done = contestants[c]()
            dt = time.perf_counter() - t0
            if r > 0:
                rates[c].append(done / dt)
    res["states_per_s"] = {c: quartiles(v) for c, v in rates.items()}
    res["rates_per_round"] = rates
    ratio = lambda a, b: quartiles([x / y for x, y in zip(rates[a], rates[b])])  # noqa: E731
    res["speedup_all_over_1"] = ratio("batch_all", "batch_1")
    res["speedup_2_over_1"] = ratio("batch_2", "batch_1")
    res["speedup_batch_1_over_loop"] = ratio("batch_1", "loop")
    # The summary under the names of the earlier version of this script.
    med = {c: q["median"] for c, q in res["states_per_s"].items()}
    res["batched"] = {label: {"states_per_s": med[c], "seconds": args.states / med[c]}
                      for label, c in (("1 thread", "batch_1"), ("2 threads", "batch_2"),
                                       ("all cores", "batch_all"))}
    res["speedup_all_cores"] = res["speedup_all_over_1"]["median"]
    res["speedup_2_threads"] = res["speedup_2_over_1"]["median"]
    res["per_call"] = {label: {"us": 1e6 / med[c], "states_per_s": med[c]}
                       for label, c in (("modern_robotics_rs.FKinSpace", "loop"),
                                        ("Model.fkin_space", "loop_model"),
                                        ("modern_robotics.FKinSpace (reference)", "reference"))
                       if c in med}
    if "torch" in rates:
        res["batch_all_over_torch"] = ratio("batch_all", "torch")
        res["pytorch_mr"] = {"installed": True, **torch_info}
    else:
        res["pytorch_mr"] = {"installed": False, "why": torch_info}

    R = np.eye(3)
    w = np.array([0.1, 0.2, 0.3])
    lists = [(M.tolist(), Slist.tolist(), t.tolist()) for t in th[:2000]]
    calls = {
        "NearZero(0.0): no array": (mr.NearZero, [(0.0,)] * 20000),
        "Normalize(3-vector float64) -> 3-vector": (mr.Normalize, [(w,)] * 20000),
        "VecToso3(3-vector float64) -> 3x3": (mr.VecToso3, [(w,)] * 20000),
        "RotInv(3x3 float64) -> 3x3": (mr.RotInv, [(R,)] * 20000),
        "FKinSpace(float64 arrays)": (mr.FKinSpace, [(M, Slist, t) for t in loop_th]),
        "FKinSpace(nested lists)": (mr.FKinSpace, lists),
    }
    over = {label: per_call_us(fn, a, args.rounds) for label, (fn, a) in calls.items()}
    # The fastest round: on a machine shared with other work the per-call figures are the
    # best of their passes too, so that the difference below compares like with like.
    compute = 1e6 / max(rates["batch_1"])
    over["FK compute (1-thread batched, per state, fastest round)"] = compute
    over["FKinSpace conversion and call (per call - compute)"] = (
        over["FKinSpace(float64 arrays)"] - compute)
    res["overhead_us"] = over
    res["loadavg_after"] = list(os.getloadavg())

    print(f"Batched UR5 FKinSpace, {args.states:,} states, {args.rounds} interleaved rounds "
          f"(median [quartiles]); {res['cpu_model']}, {os.cpu_count()} CPUs "
          f"({affinity()} usable), load average {res['loadavg_before'][0]:.2f} before, "
          f"{res['loadavg_after'][0]:.2f} after")
    labels = {"loop": "per-call loop mr.FKinSpace", "loop_model": "per-call loop Model.fkin_space",
              "reference": "per-call loop, the reference",
              "batch_1": "fkin_space_batch, 1 thread", "batch_2": "fkin_space_batch, 2 threads",
              "batch_all": f"fkin_space_batch, all ({args.threads} threads)",
              "torch": "pytorch_mr.FKinSpace batched"}
    for c, q in res["states_per_s"].items():
        print(f"  {labels[c]:<36} {q['median']:>14,.0f} states/s  "
              f"[{q['q1']:,.0f} .. {q['q3']:,.0f}]")
    s = res["speedup_all_over_1"]
    print(f"  speed-up all ({args.threads} threads) / 1 thread: {s['median']:.2f}x "
          f"[{s['q1']:.2f} .. {s['q3']:.2f}]")
    s = res["speedup_2_over_1"]
    print(f"  speed-up 2 threads / 1 thread: {s['median']:.2f}x [{s['q1']:.2f} .. {s['q3']:.2f}]")
    s = res["speedup_batch_1_over_loop"]
    print(f"  batch on 1 thread / per-call loop:   {s['median']:.1f}x "
          f"[{s['q1']:.1f} .. {s['q3']:.1f}]")
    if res["pytorch_mr"]["installed"]:
        p = res["pytorch_mr"]
        print(f"  pytorch_mr: torch {p['torch']}, {p['torch_threads']} threads, max |diff| vs "
              f"modern_robotics_rs {p['max_abs_diff_vs_rs_100_states']:.1e}")
    else:
        print(f"  pytorch_mr: {res['pytorch_mr']['why']}")
    print("Per-call cost (us, best of passes):")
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
