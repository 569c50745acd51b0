"""Writes the IK benchmark's queries: TRAC-IK's protocol on the UR5 and the Panda.

For each robot, N joint vectors q are drawn uniformly within the URDF joint limits
(conformance/ik/limits.json) by numpy's default_rng(SEED); the target is the reference's
FKinSpace(M, Slist, q). The initial guess of every query is the middle of the limits.

Output, one text file per robot (whitespace-separated numbers, easy to read from Rust, C++
and Python alike):

    n N
    lower (n) / upper (n) / guess (n)
    M (16, row-major)
    Slist (6n, row-major: row 0 of all columns, then row 1, ...)
    then N lines: q (n) followed by T (16, row-major)
"""

import argparse
import json
import os

import modern_robotics as mr
import numpy as np

SEED = 20111215  # the published seed of the benchmark's queries
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--n", type=int, default=10000)
    args = ap.parse_args()
    limits = json.load(open(os.path.join(ROOT, "conformance/ik/limits.json")))
    os.makedirs(args.out_dir, exist_ok=True)
    for name, lim in limits["robots"].items():
        robot = json.load(open(os.path.join(ROOT, "fixtures/robots", lim["file"])))
        M = np.array(robot["M"], dtype=float)
        S = np.array(robot["Slist"], dtype=float)
        lo = np.array(lim["lower"], dtype=float)
        hi = np.array(lim["upper"], dtype=float)
        n = S.shape[1]
        rng = np.random.default_rng(SEED)
        qs = lo + (hi - lo) * rng.random((args.n, n))
        fmt = lambda a: " ".join(repr(float(x)) for x in np.ravel(a))
        path = os.path.join(args.out_dir, f"targets_{name}.txt")
        with open(path, "w") as f:
            f.write(f"{n} {args.n}\n{fmt(lo)}\n{fmt(hi)}\n{fmt((lo + hi) / 2)}\n")
            f.write(f"{fmt(M)}\n{fmt(S)}\n")
            for q in qs:
                f.write(f"{fmt(q)} {fmt(mr.FKinSpace(M, S, q))}\n")
        print(f"{path}: {args.n} queries, n = {n}, seed {SEED}")


if __name__ == "__main__":
    main()
