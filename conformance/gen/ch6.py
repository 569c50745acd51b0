"""Cases of chapter 6: inverse kinematics, kept only where the Newton iteration does not
hinge on the reference's rounding (the stability filter of float64.ik_stable)."""

import zlib

import numpy as np

import modern_robotics as mr

from .common import GenerationError
from .float64 import ik_stable
from .inputs import (DOCK, DOCK_M, PANDA, UR5, canonical_ref, mm, rand_robot, rand_theta,
                     rng_for, rot, unit)
from .jsonio import input_json
from .reference import call_ref


def gen_ik(S, fn):
    space = fn == "IKinSpace"
    key = "Slist" if space else "Blist"
    fk_fn = "FKinSpace" if space else "FKinBody"

    def fk(M, screws, th):
        return canonical_ref(fk_fn, M=M, **{key: screws}, thetalist=th)
    rng = rng_for(fn)
    check_rng = np.random.default_rng(zlib.crc32(fn.encode()))

    def add(comment, flags, screws, M, T, th0, eomg=1e-3, ev=1e-4, want=None):
        inputs = {k: input_json(k, v) for k, v in
                  {key: screws, "M": M, "T": T, "thetalist0": th0, "eomg": eomg,
                   "ev": ev}.items()}
        ref = call_ref(fn, inputs)
        if want is not None and ref["success"] != want:
            S.drop(fn)
            return False
        if not ik_stable(fn, inputs, ref, check_rng):
            S.drop(fn)
            return False
        S.add(fn, comment, flags, inputs)
        return True

    doc_T = np.array([[0, 1, 0, -5], [1, 0, 0, 4], [0, 0, -1, 1.6858], [0, 0, 0, 1]], float)
    if not add("docstring example", ["docstring"], DOCK[key], DOCK_M, doc_T, [1.5, 2.5, 3],
               0.01, 0.001):
        raise GenerationError(f"{fn}: the docstring example is not stable")
    targets = []
    for robot, count in ((DOCK, 4), (UR5, 12), (PANDA, 10)):
        for _ in range(count):
            th = rand_theta(rng, robot["n"], 2.5)
            targets.append((robot, th))
    for robot, th in targets:
        T = fk(robot["M"], robot[key], th)
        th0 = th + rng.uniform(-0.15, 0.15, robot["n"])
        add(f"{robot['name']}: reachable target, guess within 0.15 rad", ["robot"],
            robot[key], robot["M"], T, th0, want=True)
    # Unreachable targets the Newton iteration settles on (a small residual): a pose off
    # the set a chain with fewer than 6 joints can reach, and a far-away one for the UR5.
    chains = [(DOCK, DOCK[key], 3, "docstring 3-joint chain")]
    chains.append((UR5, UR5[key][:, :5], 6, "UR5 with joint 6 locked at 0"))
    chains.append((PANDA, PANDA[key][:, :5], 6, "Panda with joints 6 and 7 locked at 0"))
    for n in (3, 4):
        r = rand_robot(rng, n, prismatic=0.0)
        chains.append((r, r[key], 2, f"random {n}-joint chain"))
    for robot, screws, count, name in chains:
        kept = 0
        for _ in range(4 * count):
            if kept == count:
                break
            k = screws.shape[1]
            th = rand_theta(rng, k, 2.0)
            off = mr.RpToTrans(rot(unit(rng), rng.uniform(0.03, 0.1)),
                               rng.uniform(-0.02, 0.02, 3))
            T = mm(fk(robot["M"], screws, th), off)
            th0 = th + rng.uniform(-0.1, 0.1, k)
            kept += add(f"{name}: unreachable target (success false)",
                        ["robot" if robot is not chains[-1][0] else "random", "unreachable"],
                        screws, robot["M"], T, th0, want=False)
    kept = 0
    for _ in range(6):
        th = rand_theta(rng, 6, 2.0)
        T = fk(UR5["M"], UR5[key], th)
        T[:3, 3] *= 3.0
        kept += add("UR5: target three times beyond reach (success false)",
                    ["robot", "unreachable"], UR5[key], UR5["M"], T, th, want=False)
        if kept == 2:
            break
    for n in [2, 3, 4, 5, 6, 6, 7]:
        r = rand_robot(rng, n, prismatic=0.0)
        th = rand_theta(rng, n, 2.0)
        T = fk(r["M"], r[key], th)
        add(f"random {n}-joint chain, reachable", ["random"], r[key], r["M"], T,
            th + rng.uniform(-0.1, 0.1, n))
    th = rand_theta(rng, 6, 2.0)
    add("target equals the initial guess (no iteration)", ["edge", "robot"], UR5[key],
        UR5["M"], fk(UR5["M"], UR5[key], th), th)
    add("UR5 home target from the singular home guess", ["edge", "robot", "singular"],
        UR5[key], UR5["M"], UR5["M"], np.zeros(6))
    th = np.array([0.3, -0.5, 0.0, 0.4, 0.2, -0.1])
    add("UR5 from an elbow-singular guess", ["edge", "robot", "singular"], UR5[key], UR5["M"],
        fk(UR5["M"], UR5[key], th + 0.1), th)
    th = rand_theta(rng, 6, 2.0)
    add("loose tolerances (0.5), target equals the guess", ["edge", "robot"], UR5[key], UR5["M"],
        fk(UR5["M"], UR5[key], th), th, eomg=0.5, ev=0.5)
    # Errors.
    base = {key: UR5[key], "M": UR5["M"], "T": UR5["M"], "thetalist0": np.zeros(6),
            "eomg": 0.01, "ev": 0.001}
    S.error(fn, f"{key} has 5 rows", "dimension_mismatch", {**base, key: UR5[key][:5]})
    S.error(fn, "thetalist0 has 5 entries for 6 joints", "dimension_mismatch",
            {**base, "thetalist0": np.zeros(5)})
    S.error(fn, "thetalist0 has 7 entries for 6 joints", "dimension_mismatch",
            {**base, "thetalist0": np.zeros(7)})
    S.error(fn, "T is 3x3", "dimension_mismatch", {**base, "T": np.eye(3)})
    S.error(fn, "M is 3x4", "dimension_mismatch", {**base, "M": UR5["M"][:3]})
    S.error(fn, "eomg < 0", "invalid_argument", {**base, "eomg": -0.01})
    S.error(fn, "ev < 0", "invalid_argument", {**base, "ev": -0.001})
