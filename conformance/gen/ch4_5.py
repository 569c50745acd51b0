"""Cases of chapters 4 and 5: forward kinematics and the Jacobians."""

import math

import numpy as np

from .inputs import DOCJ, DOCK, DOCK_M, PANDA, UR5, rand_robot, rand_theta, rng_for


def gen_fk(S, fn):
    space = fn == "FKinSpace"
    key = "Slist" if space else "Blist"
    rng = rng_for(fn)

    def add(comment, flags, M, screws, th):
        S.add(fn, comment, flags, {"M": M, key: screws, "thetalist": th})

    add("docstring example", ["docstring"], DOCK_M, DOCK["Slist" if space else "Blist"],
        [math.pi / 2.0, 3, math.pi])
    for _ in range(3):
        add("docstring chain, random joints", ["robot"], DOCK_M,
            DOCK["Slist" if space else "Blist"], rand_theta(rng, 3))
    for robot in (UR5, PANDA):
        add(f"{robot['name']} at home", ["robot", "edge"], robot["M"], robot[key],
            np.zeros(robot["n"]))
        for _ in range(5):
            add(f"{robot['name']}, random joints", ["robot"], robot["M"], robot[key],
                rand_theta(rng, robot["n"]))
    for n in [1, 2, 3, 4, 5, 6, 7, 3, 6, 8, 2, 4, 5, 6, 7, 3, 5, 6, 4, 7]:
        r = rand_robot(rng, n)
        add(f"random {n}-joint chain", ["random"], r["M"], r[key], rand_theta(rng, n))
    r = rand_robot(rng, 4)
    scr = r[key].copy()
    scr[:, 1] *= 2.5
    add("non-unit screw axis (scaled by 2.5)", ["edge"], r["M"], scr, rand_theta(rng, 4))
    scr = r[key].copy()
    scr[:, 2] = 0.0
    add("a zero screw axis", ["edge", "zero_vector"], r["M"], scr, rand_theta(rng, 4))
    add("all joints at zero", ["edge"], r["M"], r[key], np.zeros(4))
    add("large joint values (+-20 rad)", ["edge"], r["M"], r[key], rand_theta(rng, 4, 20.0))
    add("tiny joint values (1e-9)", ["edge", "tiny_angle"], r["M"], r[key],
        rng.uniform(-1e-9, 1e-9, 4))
    add("joint values of exactly pi", ["edge", "exact_pi"], r["M"], r[key],
        [math.pi, -math.pi, math.pi, 0.0])
    add("empty chain (n = 0): M", ["edge"], r["M"], np.zeros((6, 0)), np.zeros(0))
    # Errors (shapes, SPEC §2).
    base = {"M": UR5["M"], key: UR5[key], "thetalist": np.full(6, 0.3)}
    S.error(fn, f"{key} has 5 rows", "dimension_mismatch", {**base, key: UR5[key][:5]})
    S.error(fn, f"{key} has 7 rows", "dimension_mismatch",
            {**base, key: np.r_[UR5[key], np.ones((1, 6))]})
    S.error(fn, "thetalist has 5 entries for 6 joints", "dimension_mismatch",
            {**base, "thetalist": np.full(5, 0.3)})
    S.error(fn, "thetalist has 7 entries for 6 joints", "dimension_mismatch",
            {**base, "thetalist": np.full(7, 0.3)})
    S.error(fn, "M is 3x3", "dimension_mismatch", {**base, "M": np.eye(3)})


def gen_jacobian(S, fn):
    space = fn == "JacobianSpace"
    key = "Slist" if space else "Blist"
    rng = rng_for(fn)

    def add(comment, flags, screws, th):
        S.add(fn, comment, flags, {key: screws, "thetalist": th})

    add("docstring example", ["docstring"], DOCJ, [0.2, 1.1, 0.1, 1.2])
    for _ in range(2):
        add("docstring chain, random joints", ["robot"], DOCK[key], rand_theta(rng, 3))
    for robot in (UR5, PANDA):
        add(f"{robot['name']} at home (singular)", ["robot", "edge", "singular"], robot[key],
            np.zeros(robot["n"]))
        for _ in range(5):
            add(f"{robot['name']}, random joints", ["robot"], robot[key],
                rand_theta(rng, robot["n"]))
    th = rand_theta(rng, 6)
    th[2] = 0.0
    add("UR5 with the elbow straight (singular)", ["robot", "edge", "singular"], UR5[key], th)
    th = rand_theta(rng, 6)
    th[4] = 0.0
    add("UR5 with the wrist aligned (singular)", ["robot", "edge", "singular"], UR5[key], th)
    for n in [1, 2, 3, 4, 5, 6, 7, 3, 6, 8, 2, 4, 5, 6, 7, 3, 5, 6, 4, 7]:
        r = rand_robot(rng, n)
        add(f"random {n}-joint chain", ["random"], r[key], rand_theta(rng, n))
    r = rand_robot(rng, 4)
    scr = r[key].copy()
    scr[:, 1] *= 0.4
    add("non-unit screw axis (scaled by 0.4)", ["edge"], scr, rand_theta(rng, 4))
    scr = r[key].copy()
    scr[:, 0] = 0.0
    add("a zero screw axis", ["edge", "zero_vector"], scr, rand_theta(rng, 4))
    add("all joints at zero", ["edge"], r[key], np.zeros(4))
    add("tiny joint values (1e-9)", ["edge", "tiny_angle"], r[key], rng.uniform(-1e-9, 1e-9, 4))
    add("one joint", ["edge"], r[key][:, :1], [0.7])
    add("empty chain (n = 0): a 6x0 Jacobian", ["edge"], np.zeros((6, 0)), np.zeros(0))
    base = {key: UR5[key], "thetalist": np.full(6, 0.3)}
    S.error(fn, f"{key} has 5 rows", "dimension_mismatch", {**base, key: UR5[key][:5]})
    S.error(fn, "thetalist has 5 entries for 6 joints", "dimension_mismatch",
            {**base, "thetalist": np.full(5, 0.3)})
    S.error(fn, "thetalist has 7 entries for 6 joints", "dimension_mismatch",
            {**base, "thetalist": np.full(7, 0.3)})
    S.error(fn, "thetalist empty for 6 joints", "dimension_mismatch",
            {**base, "thetalist": np.zeros(0)})
