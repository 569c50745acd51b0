"""Cases of chapter 9: time scalings and the three trajectories."""

import math

import numpy as np

import modern_robotics as mr

from .inputs import UR5, canonical_ref, mm, norm, pi_rot, rand_T, rand_theta, rng_for, rot, unit


def gen_timescaling(S, fn):
    rng = rng_for(fn)
    S.add(fn, "docstring example", ["docstring"], {"Tf": 2, "t": 0.6})
    for _ in range(24):
        Tf = float(rng.uniform(0.1, 10))
        S.add(fn, "random time in [0, Tf]", ["random"], {"Tf": Tf, "t": float(rng.uniform(0, Tf))})
    for Tf in [1.0, 3.7]:
        S.add(fn, "t = 0", ["edge"], {"Tf": Tf, "t": 0.0})
        S.add(fn, "t = Tf", ["edge"], {"Tf": Tf, "t": Tf})
        S.add(fn, "t = Tf/2", ["edge"], {"Tf": Tf, "t": Tf / 2})
    S.add(fn, "t > Tf (the polynomial is evaluated)", ["edge"], {"Tf": 2.0, "t": 2.5})
    S.add(fn, "t < 0 (the polynomial is evaluated)", ["edge"], {"Tf": 2.0, "t": -0.5})
    S.add(fn, "tiny Tf", ["edge"], {"Tf": 1e-6, "t": 4e-7})
    S.add(fn, "large Tf", ["edge"], {"Tf": 1e6, "t": 3e5})
    S.error(fn, "Tf = 0", "invalid_argument", {"Tf": 0.0, "t": 0.0})
    S.error(fn, "Tf < 0", "invalid_argument", {"Tf": -1.0, "t": 0.5})


def gen_jointtraj(S):
    fn = "JointTrajectory"
    rng = rng_for(fn)
    S.add(fn, "docstring example", ["docstring"],
          {"thetastart": [1, 0, 0, 1, 1, 0.2, 0, 1], "thetaend": [1.2, 0.5, 0.6, 1.1, 2, 2, 0.9, 1],
           "Tf": 4, "N": 6, "method": 3})
    for n, N, m in [(1, 5, 3), (2, 7, 5), (3, 4, 3), (4, 10, 5), (5, 3, 3), (6, 8, 5),
                    (7, 6, 3), (3, 12, 5), (6, 5, 3), (7, 9, 5), (2, 20, 3), (8, 4, 5),
                    (1, 2, 5), (4, 3, 3), (5, 15, 5), (6, 6, 3), (3, 3, 5)]:
        S.add(fn, f"random {n} joints, N = {N}, method {m}", ["random"],
              {"thetastart": rand_theta(rng, n), "thetaend": rand_theta(rng, n),
               "Tf": float(rng.uniform(0.5, 5)), "N": N, "method": m})
    for m in (3, 5):
        S.add(fn, f"N = 2 (start and end only), method {m}", ["edge"],
              {"thetastart": [0.1, 0.2], "thetaend": [1.0, -1.0], "Tf": 1.0, "N": 2, "method": m})
        S.add(fn, f"start equals end, method {m}", ["edge"],
              {"thetastart": [0.5, 0.5, 0.5], "thetaend": [0.5, 0.5, 0.5], "Tf": 2.0, "N": 5,
               "method": m})
    S.add(fn, "UR5 home to a random pose", ["robot"],
          {"thetastart": np.zeros(6), "thetaend": rand_theta(rng, 6), "Tf": 2.0, "N": 8,
           "method": 5})
    S.add(fn, "Panda random to random", ["robot"],
          {"thetastart": rand_theta(rng, 7), "thetaend": rand_theta(rng, 7), "Tf": 1.5, "N": 6,
           "method": 3})
    S.add(fn, "tiny Tf", ["edge"], {"thetastart": [0.0], "thetaend": [1.0], "Tf": 1e-6, "N": 3,
                                    "method": 5})
    S.add(fn, "zero joints", ["edge"], {"thetastart": [], "thetaend": [], "Tf": 1.0, "N": 3,
                                        "method": 3})
    base = {"thetastart": [0.0, 0.0, 0.0], "thetaend": [1.0, 2.0, 3.0], "Tf": 2.0, "N": 5,
            "method": 3}
    S.error(fn, "N = 1: the reference divides by zero (SPEC §3.10)", "invalid_argument",
            {**base, "N": 1}, defect=True)
    S.error(fn, "N = 1, method 5", "invalid_argument", {**base, "N": 1, "method": 5}, defect=True)
    S.error(fn, "N = 0", "invalid_argument", {**base, "N": 0})
    S.error(fn, "Tf = 0", "invalid_argument", {**base, "Tf": 0.0})
    S.error(fn, "Tf < 0", "invalid_argument", {**base, "Tf": -1.0})
    S.error(fn, "method 4", "invalid_argument", {**base, "method": 4})
    S.error(fn, "method 0", "invalid_argument", {**base, "method": 0})
    S.error(fn, "thetaend has 2 entries, thetastart 3", "dimension_mismatch",
            {**base, "thetaend": [1.0, 2.0]})
    S.error(fn, "thetastart has 4 entries, thetaend 3", "dimension_mismatch",
            {**base, "thetastart": [0.0, 0.0, 0.0, 0.0]})


def gen_se3traj(S, fn):
    rng = rng_for(fn)
    xs = [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]]
    xe = [[0, 0, 1, 0.1], [1, 0, 0, 0], [0, 1, 0, 4.1], [0, 0, 0, 1]]
    S.add(fn, "docstring example", ["docstring"],
          {"Xstart": xs, "Xend": xe, "Tf": 5, "N": 4,
           "method": 3 if fn == "ScrewTrajectory" else 5})
    for N, m in [(3, 3), (5, 5), (4, 3), (6, 5), (2, 3), (8, 5), (5, 3), (3, 5), (7, 3),
                 (4, 5), (10, 3), (6, 3), (2, 5), (4, 3), (5, 5), (3, 3)]:
        Xs = rand_T(rng)
        Xe = mm(Xs, rand_T(rng, lo=0.1, hi=2.8))  # relative rotation well below pi
        S.add(fn, f"random start and end, N = {N}, method {m}", ["random"],
              {"Xstart": Xs, "Xend": Xe, "Tf": float(rng.uniform(0.5, 5)), "N": N, "method": m})
    for m in (3, 5):
        Xs = rand_T(rng)
        S.add(fn, f"N = 2, method {m}", ["edge"],
              {"Xstart": Xs, "Xend": mm(Xs, rand_T(rng, hi=2.0)), "Tf": 1.0, "N": 2, "method": m})
        S.add(fn, f"start equals end, method {m}", ["edge"],
              {"Xstart": Xs, "Xend": Xs, "Tf": 2.0, "N": 4, "method": m})
    S.add(fn, "pure translation", ["edge"],
          {"Xstart": np.eye(4), "Xend": mr.RpToTrans(np.eye(3), [1, 2, 3]), "Tf": 1.0, "N": 5,
           "method": 5})
    S.add(fn, "pure rotation about z by pi/2", ["edge"],
          {"Xstart": np.eye(4), "Xend": mr.RpToTrans(rot([0, 0, 1], math.pi / 2), np.zeros(3)),
           "Tf": 1.0, "N": 5, "method": 3})
    Xs = rand_T(rng)
    S.add(fn, "tiny relative rotation (1e-9 rad)", ["edge", "tiny_angle"],
          {"Xstart": Xs, "Xend": mm(Xs, mr.RpToTrans(rot(unit(rng), 1e-9), [0.5, 0, 0])),
           "Tf": 1.0, "N": 3, "method": 5})
    # Start and end an exact pi rotation apart: the reference's logarithm fails there (its
    # trace test), the exact trajectory turns about the SPEC's branch axis.
    for w, start in [([0, 0, 1], None), ([1, 1, 1], None), ([1, -2, 0.5], None),
                     ([0.6, 0.8, 0], None), ([2, 1, 2], "random"), ([1, 2, 3], "random")]:
        Xs = np.eye(4) if start is None else rand_T(rng)
        P = mr.RpToTrans(pi_rot(w), rng.uniform(-1, 1, 3))
        axis = np.round(np.array(w) / norm(w), 4).tolist()
        S.add(fn, f"end = start rotated by exactly pi about {axis}"
                  + (" (random start)" if start else " (start I)"),
              ["edge", "exact_pi"], {"Xstart": Xs, "Xend": mm(Xs, P), "Tf": 2.0, "N": 5,
                                     "method": 3 if len(S.cases[fn]) % 2 else 5}, mode="auto")
    S.add(fn, "UR5 home to a random pose", ["robot"],
          {"Xstart": UR5["M"], "Xend": canonical_ref("FKinSpace", M=UR5["M"], Slist=UR5["Slist"],
                                                      thetalist=rand_theta(rng, 6, 1.0)),
           "Tf": 2.0, "N": 6, "method": 5})
    base = {"Xstart": np.eye(4), "Xend": mr.RpToTrans(rot([0, 0, 1], 1.0), [1, 2, 3]),
            "Tf": 2.0, "N": 5, "method": 3}
    S.error(fn, "N = 1: the reference divides by zero (SPEC §3.10)", "invalid_argument",
            {**base, "N": 1}, defect=True)
    S.error(fn, "N = 1, method 5", "invalid_argument", {**base, "N": 1, "method": 5}, defect=True)
    S.error(fn, "N = 0", "invalid_argument", {**base, "N": 0})
    S.error(fn, "Tf = 0", "invalid_argument", {**base, "Tf": 0.0})
    S.error(fn, "Tf < 0", "invalid_argument", {**base, "Tf": -2.0})
    S.error(fn, "method 4", "invalid_argument", {**base, "method": 4})
    S.error(fn, "Xstart is 3x3", "dimension_mismatch", {**base, "Xstart": np.eye(3)})
    S.error(fn, "Xend is 3x4", "dimension_mismatch", {**base, "Xend": np.eye(4)[:3]})
