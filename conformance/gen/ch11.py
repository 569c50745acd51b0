"""Cases of chapter 11: ComputedTorque and SimulateControl."""

import numpy as np


from .ch8 import dyn_error_cases, finite_diff_traj
from .float64 import fdt_stable
from .inputs import DOC3, PANDA, UR5, joint_trajectory, rand_robot, rand_theta, rng_for
from .jsonio import input_json
from .reference import call_ref


def model_error(robot, rng, amount=0.05):
    """A slightly wrong model of the robot (for the controller's Mtilde/Gtilde/gtilde)."""
    Ml = np.array(robot["Mlist"]).copy()
    Ml[:, :3, 3] *= 1 + rng.uniform(-amount, amount, (len(Ml), 3))
    Gl = np.array(robot["Glist"]) * (1 + amount * rng.uniform(-1, 1, (len(robot["Glist"]), 1, 1)))
    return Ml, Gl, np.array(robot["g"]) + rng.uniform(-0.3, 0.3, 3)


def gen_computedtorque(S):
    fn = "ComputedTorque"
    rng = rng_for(fn)
    S.add(fn, "docstring example", ["docstring"],
          {"thetalist": [0.1, 0.1, 0.1], "dthetalist": [0.1, 0.2, 0.3], "eint": [0.2, 0.2, 0.2],
           "g": [0, 0, -9.8], "Mlist": DOC3["Mlist"], "Glist": DOC3["Glist"],
           "Slist": DOC3["Slist"], "thetalistd": [1.0, 1.0, 1.0], "dthetalistd": [2, 1.2, 2],
           "ddthetalistd": [0.1, 0.1, 0.1], "Kp": 1.3, "Ki": 1.2, "Kd": 1.1})

    def inputs(robot, zero_err=False):
        n = robot["n"]
        th = rand_theta(rng, n)
        dth = rng.uniform(-1, 1, n)
        return {"thetalist": th, "dthetalist": dth, "eint": rng.uniform(-0.3, 0.3, n),
                "g": robot["g"], "Mlist": robot["Mlist"], "Glist": robot["Glist"],
                "Slist": robot["Slist"],
                "thetalistd": th if zero_err else th + rng.uniform(-0.3, 0.3, n),
                "dthetalistd": dth if zero_err else rng.uniform(-1, 1, n),
                "ddthetalistd": rng.uniform(-1, 1, n), "Kp": float(rng.uniform(5, 50)),
                "Ki": float(rng.uniform(0, 10)), "Kd": float(rng.uniform(1, 20))}

    for _ in range(3):
        S.add(fn, "docstring 3-link arm, random state", ["robot"], inputs(DOC3))
    for robot in (UR5, PANDA):
        for _ in range(4):
            S.add(fn, f"{robot['name']}, random state and reference", ["robot"], inputs(robot))
        S.add(fn, f"{robot['name']}, zero tracking error", ["robot", "edge"],
              inputs(robot, zero_err=True))
    for n in [1, 2, 3, 4, 5, 6, 7, 3, 5, 2, 4, 6, 7]:
        S.add(fn, f"random {n}-joint chain", ["random"], inputs(rand_robot(rng, n)))
    inp = inputs(DOC3)
    inp.update(Kp=0.0, Ki=0.0, Kd=0.0)
    S.add(fn, "zero gains (pure inverse dynamics)", ["edge", "robot"], inp)
    base = inputs(DOC3)
    dyn_error_cases(S, fn, base, 3)


def desired_traj(robot, rng, N, Tf):
    n = robot["n"]
    th0 = rand_theta(rng, n, 1.0)
    th1 = th0 + rng.uniform(-0.5, 0.5, n)
    traj = joint_trajectory(th0, th1, Tf, N)
    dt = Tf / (N - 1.0)
    d, dd = finite_diff_traj(traj, dt)
    return th0, traj, d, dd, dt


def gen_simulatecontrol(S):
    fn = "SimulateControl"
    rng = rng_for(fn)
    check_rng = np.random.default_rng(11)

    def add(comment, flags, inputs):
        inputs = {k: input_json(k, v) for k, v in inputs.items()}
        ref = call_ref(fn, inputs)
        if not fdt_stable(fn, inputs, ref, check_rng):
            S.drop(fn)
            return
        S.add(fn, comment, flags, inputs)

    # The docstring example, N = 100.
    thetalist = np.array([0.1, 0.1, 0.1])
    thetaend = np.array([np.pi / 2, np.pi, 1.5 * np.pi])
    Tf, N = 1, 100
    traj = joint_trajectory(thetalist, thetaend, Tf, N)
    dt = Tf / (N - 1.0)
    d, dd = finite_diff_traj(traj, dt)
    Mhat = np.array([[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]],
                     [[0, 0, 1, 0.3], [0, 1, 0, 0.2], [-1, 0, 0, 0], [0, 0, 0, 1]],
                     [[1, 0, 0, 0], [0, 1, 0, -0.2], [0, 0, 1, 0.4], [0, 0, 0, 1]],
                     [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.2], [0, 0, 0, 1]]], float)
    Ghat = np.array([np.diag([0.1, 0.1, 0.1, 4, 4, 4]), np.diag([0.3, 0.3, 0.1, 9, 9, 9]),
                     np.diag([0.1, 0.1, 0.1, 3, 3, 3])], float)
    doc = {"thetalist": thetalist, "dthetalist": [0.1, 0.2, 0.3], "g": [0, 0, -9.8],
           "Ftipmat": np.ones((N, 6)), "Mlist": DOC3["Mlist"], "Glist": DOC3["Glist"],
           "Slist": DOC3["Slist"], "thetamatd": traj, "dthetamatd": d, "ddthetamatd": dd,
           "gtilde": [0.8, 0.2, -8.8], "Mtildelist": Mhat, "Gtildelist": Ghat, "Kp": 20,
           "Ki": 10, "Kd": 18, "dt": dt, "intRes": 8}
    add("docstring example (N = 100)", ["docstring"], doc)

    def inputs(robot, N, Tf, intRes, exact_model=False):
        th0, traj, d, dd, dt = desired_traj(robot, rng, N, Tf)
        if exact_model:
            Ml, Gl, gt = robot["Mlist"], robot["Glist"], robot["g"]
        else:
            Ml, Gl, gt = model_error(robot, rng)
        n = robot["n"]
        return {"thetalist": th0 + rng.uniform(-0.05, 0.05, n),
                "dthetalist": rng.uniform(-0.1, 0.1, n), "g": robot["g"],
                "Ftipmat": rng.uniform(-0.5, 0.5, (N, 6)), "Mlist": robot["Mlist"],
                "Glist": robot["Glist"], "Slist": robot["Slist"], "thetamatd": traj,
                "dthetamatd": d, "ddthetamatd": dd, "gtilde": gt, "Mtildelist": Ml,
                "Gtildelist": Gl, "Kp": float(rng.uniform(10, 40)), "Ki": float(rng.uniform(0, 10)),
                "Kd": float(rng.uniform(5, 20)), "dt": dt, "intRes": intRes}

    for N, Tf, ir in [(10, 0.5, 4), (20, 1.0, 2), (5, 0.2, 8)]:
        add(f"docstring 3-link arm, N = {N}, intRes = {ir}", ["robot"], inputs(DOC3, N, Tf, ir))
    for robot in (UR5, PANDA):
        for N, Tf, ir in [(10, 0.2, 2), (15, 0.3, 1), (8, 0.1, 3), (12, 0.25, 2)]:
            add(f"{robot['name']}, wrong model, N = {N}, intRes = {ir}", ["robot"],
                inputs(robot, N, Tf, ir))
        add(f"{robot['name']}, exact model", ["robot", "edge"],
            inputs(robot, 6, 0.1, 2, exact_model=True))
    for n, N in [(1, 10), (2, 8), (3, 6), (4, 6), (5, 5), (6, 5), (2, 12), (3, 4)]:
        add(f"random {n}-joint chain, N = {N}", ["random"],
            inputs(rand_robot(rng, n), N, 0.2, 2))
    inp = inputs(DOC3, 2, 0.1, 1)
    add("N = 2, intRes = 1", ["edge", "robot"], inp)
    inp = inputs(DOC3, 4, 0.1, 2)
    inp["Ftipmat"] = np.zeros((4, 6))
    add("zero tip forces", ["edge", "robot"], inp)
    base = {k: input_json(k, v) for k, v in inputs(DOC3, 4, 0.1, 2).items()}
    n = 3
    for p in ("thetalist", "dthetalist"):
        S.error(fn, f"{p} has 2 entries for 3 joints", "dimension_mismatch",
                {**base, p: base[p][:2]})
    for p in ("g", "gtilde"):
        S.error(fn, f"{p} has 2 entries", "dimension_mismatch", {**base, p: base[p][:2]})
    S.error(fn, "Ftipmat has 5 columns", "dimension_mismatch",
            {**base, "Ftipmat": [r[:5] for r in base["Ftipmat"]]})
    S.error(fn, "Ftipmat has 3 rows, thetamatd 4", "dimension_mismatch",
            {**base, "Ftipmat": base["Ftipmat"][:3]})
    for p in ("thetamatd", "dthetamatd", "ddthetamatd"):
        S.error(fn, f"{p} has 3 rows, the others 4", "dimension_mismatch",
                {**base, p: base[p][:3]})
        S.error(fn, f"{p} has 2 columns for 3 joints", "dimension_mismatch",
                {**base, p: [r[:2] for r in base[p]]})
    for p in ("Mlist", "Mtildelist"):
        S.error(fn, f"{p} has {n} frames for {n} joints", "dimension_mismatch",
                {**base, p: base[p][:n]})
    for p in ("Glist", "Gtildelist"):
        S.error(fn, f"{p} has {n - 1} matrices for {n} joints", "dimension_mismatch",
                {**base, p: base[p][:n - 1]})
    S.error(fn, "Slist has 5 rows", "dimension_mismatch", {**base, "Slist": base["Slist"][:5]})
    S.error(fn, "dt = 0", "invalid_argument", {**base, "dt": 0.0})
    S.error(fn, "dt < 0", "invalid_argument", {**base, "dt": -0.01})
    S.error(fn, "intRes = 0", "invalid_argument", {**base, "intRes": 0})
    S.error(fn, "all-zero Glist (the actual robot): singular mass matrix", "singular",
            {**base, "Glist": np.zeros((3, 6, 6))}, flags=["singular"])
