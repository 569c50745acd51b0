"""Cases of chapter 8: dynamics, the Euler step and the two trajectory functions."""

import numpy as np

import modern_robotics as mr

from .float64 import fdt_stable
from .inputs import (DOC3, PANDA, UR5, canonical_ref, joint_trajectory, mass_cond, rand_robot,
                     rand_theta, rng_for)
from .jsonio import input_json
from .reference import SIGNATURES, call_ref


def dyn_inputs(fn, robot, rng, zero_vel=False, zero_g=False, th=None):
    n = robot["n"]
    th = rand_theta(rng, n) if th is None else th
    vals = {"thetalist": th,
            "dthetalist": np.zeros(n) if zero_vel else rng.uniform(-2, 2, n),
            "ddthetalist": rng.uniform(-3, 3, n),
            "taulist": rng.uniform(-10, 10, n),
            "g": np.zeros(3) if zero_g else robot["g"],
            "Ftip": rng.uniform(-2, 2, 6),
            "Mlist": robot["Mlist"], "Glist": robot["Glist"], "Slist": robot["Slist"]}
    return {p: vals[p] for p in SIGNATURES[fn]}


def dyn_error_cases(S, fn, base, n):
    """Shape mutations of the dynamics arguments present in base (SPEC §2)."""
    for p in SIGNATURES[fn]:
        v = np.asarray(base[p]) if p not in ("Mlist", "Glist", "Mtildelist", "Gtildelist") \
            else base[p]
        if p in ("thetalist", "dthetalist", "ddthetalist", "taulist", "eint", "thetalistd",
                 "dthetalistd", "ddthetalistd"):
            S.error(fn, f"{p} has {n - 1} entries for {n} joints", "dimension_mismatch",
                    {**base, p: v[:-1]})
            S.error(fn, f"{p} has {n + 1} entries for {n} joints", "dimension_mismatch",
                    {**base, p: np.r_[v, 0.1]})
        elif p in ("g", "gtilde"):
            S.error(fn, f"{p} has 2 entries", "dimension_mismatch", {**base, p: v[:2]})
        elif p == "Ftip":
            S.error(fn, "Ftip has 5 entries", "dimension_mismatch", {**base, p: v[:5]})
        elif p in ("Mlist", "Mtildelist"):
            S.error(fn, f"{p} has {n} frames for {n} joints (needs {n + 1})",
                    "dimension_mismatch", {**base, p: list(v)[:-1]})
            bad = [np.asarray(F) for F in v]
            bad[1] = bad[1][:3]
            S.error(fn, f"{p}[1] is 3x4", "dimension_mismatch", {**base, p: bad})
        elif p in ("Glist", "Gtildelist"):
            S.error(fn, f"{p} has {n - 1} matrices for {n} joints", "dimension_mismatch",
                    {**base, p: list(v)[:-1]})
            bad = [np.asarray(G) for G in v]
            bad[0] = bad[0][:5, :5]
            S.error(fn, f"{p}[0] is 5x5", "dimension_mismatch", {**base, p: bad})
        elif p == "Slist":
            S.error(fn, "Slist has 5 rows", "dimension_mismatch", {**base, p: v[:5]})
            S.error(fn, f"Slist has {n - 1} columns for {n}-entry joint vectors",
                    "dimension_mismatch", {**base, p: v[:, :-1]})


def gen_dynamics(S, fn):
    rng = rng_for(fn)
    doc = {"thetalist": [0.1, 0.1, 0.1], "dthetalist": [0.1, 0.2, 0.3],
           "ddthetalist": [2, 1.5, 1], "taulist": [0.5, 0.6, 0.7], "g": [0, 0, -9.8],
           "Ftip": [1, 1, 1, 1, 1, 1], "Mlist": DOC3["Mlist"], "Glist": DOC3["Glist"],
           "Slist": DOC3["Slist"]}
    S.add(fn, "docstring example (3-link arm)", ["docstring"],
          {p: doc[p] for p in SIGNATURES[fn]})
    forward = fn == "ForwardDynamics"

    def add(comment, flags, robot, **kw):
        inputs = dyn_inputs(fn, robot, rng, **kw)
        if forward and mass_cond(robot, inputs["thetalist"]) > 1e5:
            S.drop(fn)
            return
        S.add(fn, comment, flags, inputs)

    for _ in range(3):
        add("docstring 3-link arm, random state", ["robot"], DOC3)
    for robot in (UR5, PANDA):
        add(f"{robot['name']} at home", ["robot", "edge"], robot, th=np.zeros(robot["n"]))
        for _ in range(5):
            add(f"{robot['name']}, random state", ["robot"], robot)
        add(f"{robot['name']}, at rest", ["robot", "edge"], robot, zero_vel=True)
        add(f"{robot['name']}, zero gravity", ["robot", "edge"], robot, zero_g=True)
    for n in [1, 2, 3, 4, 5, 6, 7, 2, 4, 6, 3, 5, 7, 6, 2]:
        add(f"random {n}-joint chain", ["random"], rand_robot(rng, n))
    add("random 5-joint chain with prismatic joints", ["random"],
        rand_robot(rng, 5, prismatic=0.5))
    if fn == "InverseDynamics":
        # Joint values below 1e-6: the reference's MatrixExp6 returns I there, and the
        # dropped rotation is amplified by the gravity and tip loads.
        for robot in (UR5, PANDA, DOC3):
            for th in (3e-7, 5e-8):
                inputs = dyn_inputs(fn, robot, rng, th=np.full(robot["n"], th))
                S.add(fn, f"{robot['name']}, all joint values {th:g} rad", ["robot", "edge",
                                                                           "tiny_angle"],
                      inputs, mode="auto")
    base = dyn_inputs(fn, DOC3, rng)
    dyn_error_cases(S, fn, base, 3)
    if forward:
        S.error(fn, "all-zero Glist: the mass matrix is singular", "singular",
                {**base, "Glist": np.zeros((3, 6, 6))}, flags=["singular"])
        S.error(fn, "all-zero Glist on the UR5", "singular",
                {**dyn_inputs(fn, UR5, rng), "Glist": np.zeros((6, 6, 6))}, flags=["singular"])


def gen_eulerstep(S):
    fn = "EulerStep"
    S.add(fn, "docstring example", ["docstring"],
          {"thetalist": [0.1, 0.1, 0.1], "dthetalist": [0.1, 0.2, 0.3],
           "ddthetalist": [2, 1.5, 1], "dt": 0.1})
    rng = rng_for(fn)
    for n in [1, 2, 3, 4, 5, 6, 7, 3, 6, 7, 2, 8, 4, 5, 6, 7, 3, 2]:
        S.add(fn, f"random {n}-joint state", ["random"],
              {"thetalist": rand_theta(rng, n), "dthetalist": rng.uniform(-2, 2, n),
               "ddthetalist": rng.uniform(-5, 5, n), "dt": float(rng.uniform(1e-3, 0.2))})
    S.add(fn, "tiny dt", ["edge"], {"thetalist": [1.0, 2.0], "dthetalist": [3.0, -4.0],
                                    "ddthetalist": [5.0, 6.0], "dt": 1e-9})
    S.add(fn, "large dt", ["edge"], {"thetalist": [1.0, 2.0], "dthetalist": [3.0, -4.0],
                                     "ddthetalist": [5.0, 6.0], "dt": 10.0})
    S.add(fn, "zero rates", ["edge"], {"thetalist": [0.5, -0.5, 1.0], "dthetalist": [0.0] * 3,
                                       "ddthetalist": [0.0] * 3, "dt": 0.01})
    S.add(fn, "no joints", ["edge"], {"thetalist": [], "dthetalist": [], "ddthetalist": [],
                                      "dt": 0.01})
    base = {"thetalist": [0.1, 0.2, 0.3], "dthetalist": [0.1, 0.2, 0.3],
            "ddthetalist": [1.0, 1.0, 1.0], "dt": 0.1}
    for p in ("thetalist", "dthetalist", "ddthetalist"):
        S.error(fn, f"{p} has 2 entries, the others 3", "dimension_mismatch",
                {**base, p: base[p][:2]})
    S.error(fn, "dthetalist has 4 entries, the others 3", "dimension_mismatch",
            {**base, "dthetalist": [0.1, 0.2, 0.3, 0.4]})
    S.error(fn, "dt = 0", "invalid_argument", {**base, "dt": 0.0})
    S.error(fn, "dt < 0", "invalid_argument", {**base, "dt": -0.01})


def finite_diff_traj(thetamat, dt):
    N, n = thetamat.shape
    d = np.zeros((N, n))
    dd = np.zeros((N, n))
    for i in range(N - 1):
        d[i + 1] = (thetamat[i + 1] - thetamat[i]) / dt
        dd[i + 1] = (d[i + 1] - d[i]) / dt
    return d, dd


def gen_idtraj(S):
    fn = "InverseDynamicsTrajectory"
    rng = rng_for(fn)
    # The docstring example, N = 1000.
    N, Tf = 1000, 3
    traj = joint_trajectory([0, 0, 0], [np.pi / 2] * 3, Tf, N)
    d, dd = finite_diff_traj(traj, Tf / (N - 1.0))
    S.add(fn, "docstring example (N = 1000); rows 1-3 have joint values below 1e-6, where "
              "the reference's MatrixExp6 drops the rotation (torques off by up to 7e-5)",
          ["docstring", "tiny_angle"], mode="defect", inputs=
          {"thetamat": traj, "dthetamat": d, "ddthetamat": dd, "g": [0, 0, -9.8],
           "Ftipmat": np.ones((N, 6)), "Mlist": DOC3["Mlist"], "Glist": DOC3["Glist"],
           "Slist": DOC3["Slist"]})

    def add(comment, flags, robot, N):
        n = robot["n"]
        S.add(fn, comment, flags,
              {"thetamat": rng.uniform(-2, 2, (N, n)), "dthetamat": rng.uniform(-1, 1, (N, n)),
               "ddthetamat": rng.uniform(-2, 2, (N, n)), "g": robot["g"],
               "Ftipmat": rng.uniform(-1, 1, (N, 6)), "Mlist": robot["Mlist"],
               "Glist": robot["Glist"], "Slist": robot["Slist"]})

    for N in [3, 5]:
        add(f"docstring 3-link arm, N = {N}", ["robot"], DOC3, N)
    for robot in (UR5, PANDA):
        for N in [1, 2, 4, 6]:
            add(f"{robot['name']}, random states, N = {N}", ["robot"], robot, N)
    for n, N in [(1, 3), (2, 4), (3, 2), (4, 5), (5, 3), (6, 4), (7, 2), (3, 6), (2, 1),
                 (4, 3)]:
        add(f"random {n}-joint chain, N = {N}", ["random"], rand_robot(rng, n), N)
    r = UR5
    # SPEC §2 allows N = 0 rows (an empty 0xn result). The reference agrees when it is
    # given what "[]" means here, a 0x6 array (to_ref); only a plain empty Python list
    # makes it raise IndexError (it transposes a 1-D array and reads shape[1]).
    S.add(fn, "N = 0: an empty 0x6 result (the reference returns it for 0x6 arrays; a plain "
              "empty list makes it raise IndexError)", ["edge"],
          {"thetamat": [], "dthetamat": [], "ddthetamat": [], "g": r["g"], "Ftipmat": [],
           "Mlist": r["Mlist"], "Glist": r["Glist"], "Slist": r["Slist"]})
    base = {"thetamat": rng.uniform(-1, 1, (4, 3)), "dthetamat": rng.uniform(-1, 1, (4, 3)),
            "ddthetamat": rng.uniform(-1, 1, (4, 3)), "g": [0, 0, -9.8],
            "Ftipmat": np.ones((4, 6)), "Mlist": DOC3["Mlist"], "Glist": DOC3["Glist"],
            "Slist": DOC3["Slist"]}
    for p in ("thetamat", "dthetamat", "ddthetamat"):
        S.error(fn, f"{p} has 3 rows, the others 4", "dimension_mismatch",
                {**base, p: base[p][:3]})
        S.error(fn, f"{p} has 2 columns for 3 joints", "dimension_mismatch",
                {**base, p: base[p][:, :2]})
    S.error(fn, "Ftipmat has 5 columns", "dimension_mismatch", {**base, "Ftipmat": np.ones((4, 5))})
    S.error(fn, "Ftipmat has 3 rows for N = 4", "dimension_mismatch",
            {**base, "Ftipmat": np.ones((3, 6))})
    S.error(fn, "g has 2 entries", "dimension_mismatch", {**base, "g": [0.0, -9.8]})
    S.error(fn, "Mlist has 3 frames for 3 joints", "dimension_mismatch",
            {**base, "Mlist": DOC3["Mlist"][:3]})
    S.error(fn, "Glist has 2 matrices for 3 joints", "dimension_mismatch",
            {**base, "Glist": DOC3["Glist"][:2]})
    S.error(fn, "Slist has 5 rows", "dimension_mismatch", {**base, "Slist": DOC3["Slist"][:5]})


def gen_fdtraj(S):
    fn = "ForwardDynamicsTrajectory"
    rng = rng_for(fn)
    check_rng = np.random.default_rng(7)

    def add(comment, flags, inputs):
        inputs = {k: input_json(k, v) for k, v in inputs.items()}
        ref = call_ref(fn, inputs)
        if not fdt_stable(fn, inputs, ref, check_rng):
            S.drop(fn)
            return
        S.add(fn, comment, flags, inputs)

    taumat = np.array([[3.63, -6.58, -5.57], [3.74, -5.55, -5.5], [4.31, -0.68, -5.19],
                       [5.18, 5.63, -4.31], [5.85, 8.17, -2.59], [5.78, 2.79, -1.7],
                       [4.99, -5.3, -1.19], [4.08, -9.41, 0.07], [3.56, -10.1, 0.97],
                       [3.49, -9.41, 1.23]])
    doc = {"thetalist": [0.1, 0.1, 0.1], "dthetalist": [0.1, 0.2, 0.3], "taumat": taumat,
           "g": [0, 0, -9.8], "Ftipmat": np.ones((10, 6)), "Mlist": DOC3["Mlist"],
           "Glist": DOC3["Glist"], "Slist": DOC3["Slist"], "dt": 0.1, "intRes": 8}
    add("docstring example", ["docstring"], doc)

    def robot_inputs(robot, N, dt, intRes, tau_scale=2.0):
        n = robot["n"]
        th = rand_theta(rng, n, 1.5)
        grav = canonical_ref("GravityForces", thetalist=th, g=robot["g"], Mlist=robot["Mlist"],
                             Glist=robot["Glist"], Slist=robot["Slist"])
        tau = grav + rng.uniform(-tau_scale, tau_scale, (N, n))
        return {"thetalist": th, "dthetalist": rng.uniform(-0.5, 0.5, n), "taumat": tau,
                "g": robot["g"], "Ftipmat": rng.uniform(-0.5, 0.5, (N, 6)),
                "Mlist": robot["Mlist"], "Glist": robot["Glist"], "Slist": robot["Slist"],
                "dt": dt, "intRes": intRes}

    for N, dt, ir in [(5, 0.05, 4), (10, 0.02, 2), (3, 0.1, 8)]:
        add(f"docstring 3-link arm, N = {N}, dt = {dt}, intRes = {ir}", ["robot"],
            robot_inputs(DOC3, N, dt, ir))
    for robot in (UR5, PANDA):
        for N, dt, ir in [(5, 0.01, 2), (8, 0.005, 3), (12, 0.01, 1), (4, 0.02, 4)]:
            add(f"{robot['name']}, gravity compensation plus noise, N = {N}, dt = {dt}, "
                f"intRes = {ir}", ["robot"], robot_inputs(robot, N, dt, ir))
        add(f"{robot['name']}, N = 1 (only the initial state)", ["robot", "edge"],
            robot_inputs(robot, 1, 0.01, 2))
    for n, N in [(1, 6), (2, 5), (3, 4), (4, 5), (5, 3), (6, 4), (2, 8), (3, 2)]:
        r = rand_robot(rng, n)
        add(f"random {n}-joint chain, N = {N}", ["random"], robot_inputs(r, N, 0.01, 2))
    inp = robot_inputs(UR5, 4, 0.01, 1)
    add("N = 4 with intRes = 1 (plain Euler)", ["edge", "robot"], inp)
    inp = robot_inputs(DOC3, 2, 0.1, 3)
    add("N = 2", ["edge", "robot"], inp)
    inp = robot_inputs(DOC3, 3, 0.05, 2)
    inp["Ftipmat"] = np.zeros((3, 6))
    add("zero tip forces", ["edge", "robot"], inp)
    base = {k: input_json(k, v) for k, v in robot_inputs(DOC3, 3, 0.05, 2).items()}
    for p in ("thetalist", "dthetalist"):
        S.error(fn, f"{p} has 2 entries for 3 joints", "dimension_mismatch",
                {**base, p: base[p][:2]})
    S.error(fn, "taumat has 2 columns for 3 joints", "dimension_mismatch",
            {**base, "taumat": [r[:2] for r in base["taumat"]]})
    S.error(fn, "Ftipmat has 5 columns", "dimension_mismatch",
            {**base, "Ftipmat": [r[:5] for r in base["Ftipmat"]]})
    S.error(fn, "Ftipmat has 2 rows, taumat 3", "dimension_mismatch",
            {**base, "Ftipmat": base["Ftipmat"][:2]})
    S.error(fn, "g has 2 entries", "dimension_mismatch", {**base, "g": [0.0, -9.8]})
    S.error(fn, "Mlist has 3 frames for 3 joints", "dimension_mismatch",
            {**base, "Mlist": base["Mlist"][:3]})
    S.error(fn, "Glist has 2 matrices for 3 joints", "dimension_mismatch",
            {**base, "Glist": base["Glist"][:2]})
    S.error(fn, "Slist has 5 rows", "dimension_mismatch", {**base, "Slist": base["Slist"][:5]})
    S.error(fn, "dt = 0", "invalid_argument", {**base, "dt": 0.0})
    S.error(fn, "dt < 0", "invalid_argument", {**base, "dt": -0.05})
    S.error(fn, "intRes = 0", "invalid_argument", {**base, "intRes": 0})
    S.error(fn, "all-zero Glist: the mass matrix is singular", "singular",
            {**base, "Glist": np.zeros((3, 6, 6))}, flags=["singular"])
