"""Writes make bench-aik's poses: FK of random joint vectors within the limits, per robot.

Robots:
  UR5      fixtures/robots/ur5.json (the screws and M of make bench-ik), the URDF limits of
           conformance/ik/limits.json (example-robot-data 6.0.0)
  PUMA560  the standard DH table of the PUMA 560 (Corke, "A simple and systematic approach to
           assigning Denavit–Hartenberg parameters", and the Robotics Toolbox's p560):
           a = (0, 0.4318, 0.0203, 0, 0, 0) m, d = (0, 0, 0.15005, 0.4318, 0, 0) m,
           α = (π/2, 0, −π/2, π/2, −π/2, 0), its joint limits in degrees
           (±160, −45…225, −225…45, −110…170, ±100, ±266); screws and M from the table
           (joint i's screw is the z axis of DH frame i−1 at θ = 0, M = T₀₆(0)).

For each robot, N joint vectors θ* are drawn uniformly within the limits by numpy's
default_rng(SEED); the pose is the reference's FKinSpace(M, Slist, θ*). Every contestant
gets the same poses. The files have bench/ik/make_targets.py's format (so bench/ik/driver.py
and the workers of make bench-ik read them):

    n N
    lower (n) / upper (n) / guess (n)        guess: 0 clamped into the limits (rust_ik's)
    M (16, row-major)
    Slist (6n, row-major)
    then N lines: θ* (n) followed by T (16, row-major)

and beside each, ikgeo_<robot>.txt, the same chain in IK-Geo's form for the ik_geo
contestants (checked here against FKinSpace on random θ):

    family                 IK-Geo's decomposition (three_parallel_two_intersecting, ...)
    H (18, row-major 3×6)  the unit joint axes at θ = 0
    P (21, row-major 3×7)  p₀₁, p₁₂, …, p₅₆, p₆T: differences of points on the axes (the
                           intersections where the family needs them), p₆T to M's origin
    R_M (9, row-major)     M's rotation: IK-Geo's chain ends in the frame of joint 6, so a
                           target T is given to it as (R_T R_Mᵀ, p_T)
"""

import argparse
import json
import os

import modern_robotics as mr
import numpy as np

SEED = 20261225
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

PUMA_DH = {"a": [0.0, 0.4318, 0.0203, 0.0, 0.0, 0.0],
           "d": [0.0, 0.0, 0.15005, 0.4318, 0.0, 0.0],
           "alpha": [np.pi / 2, 0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, 0.0],
           "qlim_deg": [(-160, 160), (-45, 225), (-225, 45), (-110, 170), (-100, 100),
                        (-266, 266)]}


def dh(theta, d, a, alpha):
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                     [0, sa, ca, d], [0, 0, 0, 1.0]])


def puma560():
    """(M, Slist, lower, upper) of the PUMA 560 from its DH table."""
    T = np.eye(4)
    S = []
    for a, d, al in zip(PUMA_DH["a"], PUMA_DH["d"], PUMA_DH["alpha"]):
        w, q = T[:3, 2], T[:3, 3]
        S.append(np.concatenate([w, -np.cross(w, q)]))
        T = T @ dh(0.0, d, a, al)
    lim = np.radians(np.array(PUMA_DH["qlim_deg"], dtype=float))
    S = np.array(S).T
    S[np.abs(S) < 1e-15] = 0.0
    T[np.abs(T) < 1e-15] = 0.0
    return T, S, lim[:, 0], lim[:, 1]


def ur5():
    limits = json.load(open(os.path.join(ROOT, "conformance/ik/limits.json")))["robots"]["UR5"]
    robot = json.load(open(os.path.join(ROOT, "fixtures/robots", limits["file"])))
    return (np.array(robot["M"], dtype=float), np.array(robot["Slist"], dtype=float),
            np.array(limits["lower"], dtype=float), np.array(limits["upper"], dtype=float))


def closest(w1, q1, w2, q2):
    """The midpoint of the closest points of two non-parallel lines."""
    n = np.cross(w1, w2)
    t1 = np.dot(np.cross(q2 - q1, w2), n) / np.dot(n, n)
    t2 = np.dot(np.cross(q2 - q1, w1), n) / np.dot(n, n)
    return (q1 + t1 * w1 + q2 + t2 * w2) / 2


def ikgeo_chain(M, S, family):
    """IK-Geo's H and P of the chain (M, S), with the points its family needs."""
    w = S[:3].T.copy()
    pts = [np.cross(w[i], S[3:, i]) for i in range(6)]  # the point of axis i nearest 0
    if family == "three_parallel_two_intersecting":
        pts[4] = pts[5] = closest(w[4], pts[4], w[5], pts[5])
    else:  # spherical wrist: 4, 5, 6 meet in the wrist centre
        pts[3] = pts[4] = pts[5] = closest(w[3], pts[3], w[4], pts[4])
        if family == "spherical_two_intersecting":
            pts[0] = pts[1] = closest(w[0], pts[0], w[1], pts[1])
    P = [pts[0]] + [pts[i] - pts[i - 1] for i in range(1, 6)] + [M[:3, 3] - pts[5]]
    return w.T, np.array(P).T


def ikgeo_fk(H, P, q):
    R, p = np.eye(3), P[:, 0].copy()
    for i in range(6):
        R = R @ mr.MatrixExp3(mr.VecToso3(H[:, i]) * q[i])
        p = p + R @ P[:, i + 1]
    return R, p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--n", type=int, default=10000)
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    fmt = lambda a: " ".join(repr(float(x)) for x in np.ravel(a))  # noqa: E731
    robots = {"UR5": (ur5(), "three_parallel_two_intersecting"),
              "PUMA560": (puma560(), "spherical_two_parallel")}
    for name, ((M, S, lo, hi), family) in robots.items():
        n = S.shape[1]
        rng = np.random.default_rng(SEED)
        qs = lo + (hi - lo) * rng.random((args.n, n))
        guess = np.clip(np.zeros(n), lo, hi)
        path = os.path.join(args.out_dir, f"targets_{name}.txt")
        with open(path, "w") as f:
            f.write(f"{n} {args.n}\n{fmt(lo)}\n{fmt(hi)}\n{fmt(guess)}\n{fmt(M)}\n{fmt(S)}\n")
            for q in qs:
                f.write(f"{fmt(q)} {fmt(mr.FKinSpace(M, S, q))}\n")
        H, P = ikgeo_chain(M, S, family)
        RM = M[:3, :3]
        for q in qs[:50]:  # IK-Geo's chain is the same chain
            T = mr.FKinSpace(M, S, q)
            R, p = ikgeo_fk(H, P, q)
            if not (np.allclose(R, T[:3, :3] @ RM.T, atol=1e-12)
                    and np.allclose(p, T[:3, 3], atol=1e-12)):
                raise SystemExit(f"{name}: IK-Geo's H, P do not give FKinSpace")
        with open(os.path.join(args.out_dir, f"ikgeo_{name}.txt"), "w") as f:
            f.write(f"{family}\n{fmt(H)}\n{fmt(P)}\n{fmt(RM)}\n")
        print(f"{path}: {args.n} poses, n = {n}, seed {SEED}; IK-Geo family {family}")


if __name__ == "__main__":
    main()
