"""Input generators shared by the chapters: per-function random generators, rotations
(correctly rounded through mpmath), the docstring robots, the robot files, random chains."""

import json
import math
import zlib

import mpmath
import numpy as np

import modern_robotics as mr

from .common import ROOT, mp
from .exact import mp_exp3, mp_hat, mp_tolist


def rng_for(fn):
    return np.random.default_rng(zlib.crc32(fn.encode()) + 20240601)


def hat(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def norm(v):
    """The Euclidean norm, the same to the last bit on every processor (numpy's goes through
    the BLAS dot kernel, whose summation order depends on the CPU)."""
    return math.sqrt(math.fsum(float(x) * float(x) for x in np.ravel(v)))


def mm(*mats):
    """The matrix product A·B·…, each entry a math.fsum of rounded products: the same to
    the last bit on every processor (numpy's @ goes through the BLAS kernel of the CPU)."""
    out = np.asarray(mats[0], float)
    for B in mats[1:]:
        B = np.asarray(B, float)
        vec = B.ndim == 1
        B2 = B.reshape(-1, 1) if vec else B
        A2 = out.reshape(1, -1) if out.ndim == 1 else out
        res = np.array([[math.fsum(float(a) * float(b) for a, b in zip(row, col))
                         for col in B2.T] for row in A2])
        out = res.ravel() if (vec or out.ndim == 1) else res
    return out


def canonical_ref(fn, **inputs):
    """The reference's single output on inputs under the canonical kernel (oracle.py), as an
    array: inputs computed by the reference, the same on every processor."""
    from .jsonio import input_json  # noqa: PLC0415
    from .reference import call_ref  # noqa: PLC0415
    return np.array(call_ref(fn, {k: input_json(k, v) for k, v in inputs.items()})["result"])


def body_screws(M, S):
    """Blist = [Ad_{M⁻¹}] Slist (Eq. 4.15), through the canonical reference."""
    return mm(canonical_ref("Adjoint", T=canonical_ref("TransInv", T=M)), S)


def unit(rng, k=3):
    v = rng.normal(size=k)
    return v / norm(v)


def rot(axis, angle):
    """The correctly rounded rotation by angle about the unit axis (Rodrigues in mpmath;
    the reference's MatrixExp3 would return I for angles below 1e-6). angle may be an mpf."""
    w = [mpmath.mpf(float(x)) for x in axis]
    n = mpmath.sqrt(sum(x * x for x in w))
    W = mp_hat([x / n * angle for x in w])
    return np.array(mp_tolist(mp_exp3(W)))


def pi_minus(d):
    """pi − d in 50 digits (float(pi) − d would be off by 1.2e-16)."""
    return mp.pi - mpmath.mpf(d)


def rand_rot(rng, lo=0.1, hi=3.0):
    return rot(unit(rng), rng.uniform(lo, hi))


def joint_trajectory(start, end, Tf, N):
    """The quintic joint trajectory of JointTrajectory(start, end, Tf, N, 5), correctly
    rounded (mpmath), as an N×n array. The reference's own float evaluation goes through
    libm's pow, whose last bit differs between processors; derivatives taken by finite
    differences of it would differ by 1e-10."""
    start = [mpmath.mpf(float(x)) for x in start]
    end = [mpmath.mpf(float(x)) for x in end]
    rows = []
    for i in range(N):
        tau = mpmath.mpf(i) / (N - 1)
        s = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5
        rows.append([float(s * e + (1 - s) * a) for a, e in zip(start, end)])
    return np.array(rows)


def rand_T(rng, scale=2.0, lo=0.1, hi=3.0):
    return mr.RpToTrans(rand_rot(rng, lo, hi), rng.uniform(-scale, scale, 3))


def pi_rot(w):
    """Exactly symmetric rotation by pi about w: 2 w wᵀ − I."""
    w = np.asarray(w, float)
    w = w / norm(w)
    return 2.0 * np.outer(w, w) - np.eye(3)


def trace3(R):
    """tr R summed in the reference's order (numpy's trace of a 3×3), in plain floats."""
    return (float(R[0][0]) + float(R[1][1])) + float(R[2][2])


def load_robot(name):
    d = json.loads((ROOT / "fixtures" / "robots" / f"{name}.json").read_text())
    M = np.array(d["M"], float)
    S = np.array(d["Slist"], float)
    B = body_screws(M, S)
    return {"name": d["name"], "n": int(d["n"]), "g": np.array(d["g"], float), "M": M,
            "Slist": S, "Blist": B, "Mlist": np.array(d["Mlist"], float),
            "Glist": np.array(d["Glist"], float)}


# The docstring 3-link robot (chapters 8 and 11).
DOC_M01 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.089159], [0, 0, 0, 1]]
DOC_M12 = [[0, 0, 1, 0.28], [0, 1, 0, 0.13585], [-1, 0, 0, 0], [0, 0, 0, 1]]
DOC_M23 = [[1, 0, 0, 0], [0, 1, 0, -0.1197], [0, 0, 1, 0.395], [0, 0, 0, 1]]
DOC_M34 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.14225], [0, 0, 0, 1]]
DOC_G = [np.diag([0.010267, 0.010267, 0.00666, 3.7, 3.7, 3.7]),
         np.diag([0.22689, 0.22689, 0.0151074, 8.393, 8.393, 8.393]),
         np.diag([0.0494433, 0.0494433, 0.004095, 2.275, 2.275, 2.275])]
DOC3 = {"name": "docstring 3-link arm", "n": 3, "g": np.array([0, 0, -9.8], float),
        "Mlist": np.array([DOC_M01, DOC_M12, DOC_M23, DOC_M34], float),
        "Glist": np.array(DOC_G, float),
        "Slist": np.array([[1, 0, 1, 0, 1, 0], [0, 1, 0, -0.089, 0, 0],
                           [0, 1, 0, -0.089, 0, 0.425]], float).T}
# The docstring RRP-like chain of chapters 4 and 6 (textbook Example 4.2 style).
DOCK_M = np.array([[-1, 0, 0, 0], [0, 1, 0, 6], [0, 0, -1, 2], [0, 0, 0, 1]], float)
DOCK_B = np.array([[0, 0, -1, 2, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 1, 0, 0, 0.1]], float).T
DOCK_S = np.array([[0, 0, 1, 4, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, -1, -6, 0, -0.1]], float).T
DOCK = {"name": "docstring 3-joint chain", "n": 3, "M": DOCK_M, "Slist": DOCK_S,
        "Blist": DOCK_B}
# The docstring 4-joint Jacobian example.
DOCJ = np.array([[0, 0, 1, 0, 0.2, 0.2], [1, 0, 0, 2, 0, 3], [0, 1, 0, 0, 2, 1],
                 [1, 0, 0, 0.2, 0.3, 0.4]], float).T

UR5 = load_robot("ur5")
PANDA = load_robot("panda")
UR5["name"], PANDA["name"] = "UR5", "Panda"


def rand_inertia(rng):
    R = rand_rot(rng, 0.0, math.pi)
    Ib = mm(R, np.diag(rng.uniform(0.01, 0.3, 3)), R.T)
    m = rng.uniform(0.5, 6.0)
    G = np.zeros((6, 6))
    G[:3, :3] = Ib
    G[3:, 3:] = m * np.eye(3)
    return G


def rand_robot(rng, n, prismatic=0.15):
    """A random open chain in Modern Robotics form (M, Slist, Blist, Mlist, Glist, g)."""
    Mlist = []
    for _ in range(n + 1):
        Mlist.append(mr.RpToTrans(rand_rot(rng, 0.0, 2.5), rng.uniform(-0.4, 0.4, 3)))
    S = np.zeros((6, n))
    for i in range(n):
        if rng.uniform() < prismatic:
            S[3:, i] = unit(rng)
        else:
            w = unit(rng)
            q = rng.uniform(-0.6, 0.6, 3)
            S[:3, i] = w
            S[3:, i] = -np.cross(w, q)
    M = np.eye(4)
    for F in Mlist:
        M = mm(M, F)
    B = body_screws(M, S)
    return {"name": f"random {n}-joint chain", "n": n, "M": M, "Slist": S, "Blist": B,
            "Mlist": np.array(Mlist), "Glist": np.array([rand_inertia(rng) for _ in range(n)]),
            "g": np.array([0.0, 0.0, -9.81]) + rng.uniform(-0.5, 0.5, 3)}


def mass_cond(robot, th):
    Mm = canonical_ref("MassMatrix", thetalist=th, Mlist=robot["Mlist"], Glist=robot["Glist"],
                       Slist=robot["Slist"])
    return np.linalg.cond(Mm)


def rand_theta(rng, n, scale=math.pi):
    return rng.uniform(-scale, scale, n)
