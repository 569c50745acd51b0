#!/usr/bin/env python3
"""Generate the benchmark states: one file that every harness reads.

Every contestant (our Rust crate, our C++ library, our C ABI, the Python reference and
Pinocchio) times the same functions on the same random states, drawn here once with a
fixed seed and written to build/bench/states.json. The file also carries, for each robot,
the Modern Robotics parameters (copied from fixtures/robots/*.json) and the Python
reference's outputs on every state, so each harness can check that it computes the same
thing (to 1e-9) before it starts timing.

Layout (matrices row-major nested lists, as in the fixtures):

    {"format": 1, "seed": S, "count": N, "eomg": .., "ev": ..,
     "robots": [{"name": "UR5" | "Panda", "description": .., "n": 6, "g": [..], "M": 4x4, "Slist": 6xn,
                 "Mlist": [n+1 4x4], "Glist": [n 6x6],
                 "states": {"thetalist": [N][n], "dthetalist": .., "ddthetalist": ..,
                            "taulist": .., "se3mat": [N] 4x4, "T": [N] 4x4,
                            "Tsd": [N] 4x4, "thetalist0": [N][n]},
                 "expected": {"MatrixExp6": [N] 4x4, "MatrixLog6": [N] 4x4,
                              "FKinSpace": [N] 4x4, "JacobianSpace": [N] 6xn,
                              "IKinSpace": {"thetalist": [N][n], "success": [N]},  # all true
                              "InverseDynamics": [N][n], "MassMatrix": [N] nxn,
                              "ForwardDynamics": [N][n],
                              "InverseDynamicsDerivatives": {"dtau_dtheta": [N] nxn,
                                                             "dtau_ddtheta": [N] nxn},
                              "ForwardDynamicsDerivatives": {"dddtheta_dtheta": [N] nxn,
                                                             "dddtheta_ddtheta": [N] nxn,
                                                             "dddtheta_dtau": [N] nxn}}}]}

The derivative rows' expected values (entry (i, k) = d output_i / d input_k, at the states'
theta, dtheta, ddtheta for InverseDynamics and theta, dtheta, tau for ForwardDynamics) are not
the reference's (it has no derivatives): bench/python/derivative_oracle.py computes them at 34
digits with mpmath, independently of every contestant, on the CPUs this process may use.

Ftip is zero everywhere (Pinocchio's rnea/aba take no tip wrench; zero keeps the
comparison like with like).
"""
import argparse
import json
import multiprocessing
import os
import sys

import modern_robotics as mr
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import derivative_oracle  # noqa: E402

SEED = 20261213
ROBOTS = (("ur5", "UR5"), ("panda", "Panda"))
EOMG = 1e-6
EV = 1e-6


def random_twist(rng):
    """A twist [w; v] with |w| in [0.1, 3.0] (clear of 0 and of the log's pi branch)."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    angle = rng.uniform(0.1, 3.0)
    v = rng.uniform(-1.0, 1.0, size=3)
    return np.concatenate([axis * angle, v])


_CHAIN = {}


def _derivatives(job):
    """One state's expected derivatives (a worker process's job): floats, row-major lists."""
    key, params, g, th, dth, ddth, tau = job
    from mpmath import mp, mpf
    mp.dps = derivative_oracle.DPS
    if key not in _CHAIN:
        _CHAIN[key] = derivative_oracle.Chain(*params)
    chain = _CHAIN[key]
    f = lambda m: [[float(x) for x in row] for row in m]  # noqa: E731
    v = lambda x: [mpf(float(c)) for c in x]  # noqa: E731
    dq, dv = chain.id_derivatives(v(th), v(dth), v(ddth), g)
    aq, av, minv, _ = chain.fd_derivatives(v(th), v(dth), v(tau), g)
    return f(dq), f(dv), f(aq), f(av), f(minv)


def derivative_expectations(key, robot, st, pool):
    """The expected values of the derivative rows on every state (derivative_oracle.py)."""
    params = (robot["Mlist"], robot["Glist"], robot["Slist"])
    jobs = [(key, params, robot["g"], st["thetalist"][i], st["dthetalist"][i],
             st["ddthetalist"][i], st["taulist"][i]) for i in range(len(st["thetalist"]))]
    out = pool.map(_derivatives, jobs, chunksize=4)
    return ({"dtau_dtheta": [o[0] for o in out], "dtau_ddtheta": [o[1] for o in out]},
            {"dddtheta_dtheta": [o[2] for o in out], "dddtheta_ddtheta": [o[3] for o in out],
             "dddtheta_dtau": [o[4] for o in out]})


def make_robot(path, key, count, rng, pool):
    with open(path) as f:
        robot = json.load(f)
    n = robot["n"]
    g = np.array(robot["g"], dtype=float)
    M = np.array(robot["M"], dtype=float)
    Slist = np.array(robot["Slist"], dtype=float)
    Mlist = [np.array(m, dtype=float) for m in robot["Mlist"]]
    Glist = [np.array(m, dtype=float) for m in robot["Glist"]]
    Ftip = np.zeros(6)

    st = {k: [] for k in ("thetalist", "dthetalist", "ddthetalist", "taulist",
                          "se3mat", "T", "Tsd", "thetalist0")}
    ex = {k: [] for k in ("MatrixExp6", "MatrixLog6", "FKinSpace", "JacobianSpace",
                          "InverseDynamics", "MassMatrix", "ForwardDynamics")}
    ik = {"thetalist": [], "success": []}
    for _ in range(count):
        th = rng.uniform(-np.pi, np.pi, size=n)
        dth = rng.uniform(-2.0, 2.0, size=n)
        ddth = rng.uniform(-5.0, 5.0, size=n)
        tau = rng.uniform(-20.0, 20.0, size=n)
        se3mat = mr.VecTose3(random_twist(rng))
        T = mr.MatrixExp6(mr.VecTose3(random_twist(rng)))
        # IK: a reachable target near the initial guess, so Newton converges in a few steps.
        # Targets on which the reference does not converge are drawn again: a run of 20
        # wandering Newton steps is sensitive to rounding and would not be like with like.
        while True:
            th_goal = rng.uniform(-np.pi, np.pi, size=n)
            th0 = th_goal + rng.uniform(-0.2, 0.2, size=n)
            Tsd = mr.FKinSpace(M, Slist, th_goal)
            sol, ok = mr.IKinSpace(Slist, M, Tsd, th0, EOMG, EV)
            if ok:
                break

        st["thetalist"].append(th.tolist())
        st["dthetalist"].append(dth.tolist())
        st["ddthetalist"].append(ddth.tolist())
        st["taulist"].append(tau.tolist())
        st["se3mat"].append(se3mat.tolist())
        st["T"].append(T.tolist())
        st["Tsd"].append(Tsd.tolist())
        st["thetalist0"].append(th0.tolist())

        ex["MatrixExp6"].append(mr.MatrixExp6(se3mat).tolist())
        ex["MatrixLog6"].append(mr.MatrixLog6(T).tolist())
        ex["FKinSpace"].append(mr.FKinSpace(M, Slist, th).tolist())
        ex["JacobianSpace"].append(mr.JacobianSpace(Slist, th).tolist())
        ex["InverseDynamics"].append(
            mr.InverseDynamics(th, dth, ddth, g, Ftip, Mlist, Glist, Slist).tolist())
        ex["MassMatrix"].append(mr.MassMatrix(th, Mlist, Glist, Slist).tolist())
        ex["ForwardDynamics"].append(
            mr.ForwardDynamics(th, dth, tau, g, Ftip, Mlist, Glist, Slist).tolist())
        ik["thetalist"].append(np.asarray(sol, dtype=float).tolist())
        ik["success"].append(bool(ok))
    ex["IKinSpace"] = ik
    ex["InverseDynamicsDerivatives"], ex["ForwardDynamicsDerivatives"] = \
        derivative_expectations(key, robot, st, pool)
    return {"name": key, "description": robot["name"], "n": n, "g": robot["g"], "M": robot["M"],
            "Slist": robot["Slist"], "Mlist": robot["Mlist"], "Glist": robot["Glist"],
            "states": st, "expected": ex}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=256, help="states per robot")
    ap.add_argument("--out", default=os.path.join(root, "build", "bench", "states.json"))
    args = ap.parse_args()
    rng = np.random.default_rng(SEED)
    with multiprocessing.Pool(len(os.sched_getaffinity(0))) as pool:
        robots = [make_robot(os.path.join(root, "fixtures", "robots", f + ".json"), key,
                             args.count, rng, pool)
                  for f, key in ROBOTS]
    doc = {"format": 1, "seed": SEED, "count": args.count, "eomg": EOMG, "ev": EV,
           "generator": "bench/python/make_states.py",
           "reference": {"modern_robotics": mr.__version__ if hasattr(mr, "__version__") else "1.1.1",
                         "numpy": np.__version__},
           "derivatives": f"bench/python/derivative_oracle.py: mpmath, {derivative_oracle.DPS} digits",
           "robots": robots}
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f)
    os.replace(tmp, args.out)
    for r in robots:
        ok = sum(r["expected"]["IKinSpace"]["success"])
        print(f"{r['name']}: {args.count} states, IKinSpace converged on {ok}/{args.count}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
