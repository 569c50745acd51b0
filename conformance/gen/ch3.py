"""Cases of the chapter 3 functions (rigid-body motions) and the helpers NearZero,
Normalize and ad."""

import math

import numpy as np

import modern_robotics as mr

from .common import N_RANDOM, TINY_TOL
from .inputs import (PANDA, UR5, hat, mm, norm, pi_minus, pi_rot, rand_rot, rand_T, rng_for, rot,
                     trace3, unit)


def gen_near_zero(S):
    fn = "NearZero"
    S.add(fn, "docstring example", ["docstring"], {"z": -1e-7})
    for z in [0.0, -0.0, 1e-6, -1e-6, 9.99999e-7, -9.99999e-7, 1.000001e-6, 1e-300, 5e-324,
              -5e-324, 1.0, -1.0, 1e300]:
        S.add(fn, f"threshold and extremes: z = {z!r}", ["edge"], {"z": z})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        z = float(rng.choice([-1, 1]) * 10.0 ** rng.uniform(-10, 2))
        if abs(abs(z) - 1e-6) < 1e-8:
            continue
        S.add(fn, "random magnitude", ["random"], {"z": z})


def gen_normalize(S):
    fn = "Normalize"
    S.add(fn, "docstring example", ["docstring"], {"V": [1, 2, 3]})
    rng = rng_for(fn)
    for k in [3, 3, 3, 3, 6, 6, 6, 6, 1, 2, 4, 7, 9]:
        S.add(fn, f"random {k}-vector", ["random"], {"V": rng.normal(size=k) * 3})
    for k in [3, 6]:
        for i in range(k):
            v = np.zeros(k)
            v[i] = -2.5 if i % 2 else 4.0
            S.add(fn, f"axis-aligned {k}-vector", ["edge"], {"V": v})
    S.add(fn, "tiny vector (norm 1e-10)", ["edge"], {"V": unit(rng) * 1e-10})
    S.add(fn, "large vector (norm 1e10)", ["edge"], {"V": unit(rng) * 1e10})
    S.add(fn, "already unit", ["edge"], {"V": [0.6, 0.0, 0.8]})
    S.add(fn, "one entry", ["edge"], {"V": [-3.0]})
    for k in [3, 6, 1, 7]:
        S.add(fn, f"zero {k}-vector: the reference returns NaN, SPEC §3.1 the zero vector",
              ["edge", "zero_vector"], {"V": np.zeros(k)}, mode="defect")


def gen_rotinv(S):
    fn = "RotInv"
    S.add(fn, "docstring example", ["docstring"], {"R": [[0, 0, 1], [1, 0, 0], [0, 1, 0]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random rotation", ["random"], {"R": rand_rot(rng)})
    S.add(fn, "identity", ["edge"], {"R": np.eye(3)})
    for ax in np.eye(3):
        for ang in [math.pi / 2, math.pi]:
            S.add(fn, f"axis-aligned rotation by {ang:.4f}", ["edge"], {"R": rot(ax, ang)})
    S.add(fn, "not a rotation (the transpose is returned)", ["edge"],
          {"R": rng.normal(size=(3, 3))})
    S.error(fn, "2x2 matrix", "dimension_mismatch", {"R": [[1, 0], [0, 1]]})
    S.error(fn, "4x4 matrix", "dimension_mismatch", {"R": np.eye(4)})


def gen_vectoso3(S):
    fn = "VecToso3"
    S.add(fn, "docstring example", ["docstring"], {"omg": [1, 2, 3]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random 3-vector", ["random"], {"omg": rng.normal(size=3) * 2})
    S.add(fn, "zero vector", ["edge", "zero_vector"], {"omg": [0.0, 0.0, 0.0]})
    for ax in np.eye(3):
        S.add(fn, "axis-aligned", ["edge"], {"omg": ax})
    S.add(fn, "tiny vector", ["edge"], {"omg": unit(rng) * 1e-10})
    S.error(fn, "2-vector", "dimension_mismatch", {"omg": [1.0, 2.0]})
    S.error(fn, "4-vector", "dimension_mismatch", {"omg": [1.0, 2.0, 3.0, 4.0]})


def gen_so3tovec(S):
    fn = "so3ToVec"
    S.add(fn, "docstring example", ["docstring"],
          {"so3mat": [[0, -3, 2], [3, 0, -1], [-2, 1, 0]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random so(3) matrix", ["random"], {"so3mat": hat(rng.normal(size=3))})
    S.add(fn, "zero matrix", ["edge"], {"so3mat": np.zeros((3, 3))})
    for ax in np.eye(3):
        S.add(fn, "axis-aligned", ["edge"], {"so3mat": hat(ax * 1.5)})
    S.add(fn, "tiny", ["edge"], {"so3mat": hat(unit(rng) * 1e-9)})
    S.error(fn, "2x2 matrix", "dimension_mismatch", {"so3mat": [[0, -1], [1, 0]]})


def gen_axisang3(S):
    fn = "AxisAng3"
    S.add(fn, "docstring example", ["docstring"], {"expc3": [1, 2, 3]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random exponential coordinates", ["random"],
              {"expc3": unit(rng) * rng.uniform(0.1, 6.0)})
    for ax in np.eye(3):
        S.add(fn, "axis-aligned, angle pi", ["edge", "exact_pi"], {"expc3": ax * math.pi})
    for th in [1e-7, 1e-10]:
        S.add(fn, f"tiny angle {th:g}", ["edge", "tiny_angle"], {"expc3": unit(rng) * th})
    S.add(fn, "angle 2 pi", ["edge"], {"expc3": unit(rng) * 2 * math.pi})
    S.add(fn, "zero vector: the reference returns NaN, SPEC §3.2 gives (0, 0)",
          ["edge", "zero_vector"], {"expc3": [0.0, 0.0, 0.0]}, mode="defect")
    S.add(fn, "negative zero vector", ["edge", "zero_vector"], {"expc3": [-0.0, 0.0, -0.0]},
          mode="defect")
    S.error(fn, "2-vector", "dimension_mismatch", {"expc3": [1.0, 2.0]})


def gen_matrixexp3(S):
    fn = "MatrixExp3"
    S.add(fn, "docstring example", ["docstring"],
          {"so3mat": [[0, -3, 2], [3, 0, -1], [-2, 1, 0]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random so(3) matrix", ["random"],
              {"so3mat": hat(unit(rng) * rng.uniform(0.05, 6.0))})
    S.add(fn, "zero matrix (theta = 0)", ["edge"], {"so3mat": np.zeros((3, 3))})
    for ax in np.eye(3):
        S.add(fn, "axis-aligned, pi/2", ["edge"], {"so3mat": hat(ax * math.pi / 2)})
        S.add(fn, "axis-aligned, exactly pi", ["edge", "exact_pi"], {"so3mat": hat(ax * math.pi)})
    for th in [1e-7, 1e-8, 1e-9, 1e-10]:
        S.add(fn, f"tiny angle {th:g} (within tolerance of I)", ["edge", "tiny_angle"],
              {"so3mat": hat(unit(rng) * th)})
    S.add(fn, "angle 1.001e-6, just above the reference's NearZero threshold", ["edge"],
          {"so3mat": hat(unit(rng) * 1.001e-6)})
    for d in [1e-6, 1e-9]:
        S.add(fn, f"angle pi - {d:g}", ["edge", "near_pi"],
              {"so3mat": hat(unit(rng) * (math.pi - d))})
    S.add(fn, "angle 2 pi", ["edge"], {"so3mat": hat(unit(rng) * 2 * math.pi)})
    S.add(fn, "angle 10 rad", ["edge"], {"so3mat": hat(unit(rng) * 10.0)})
    S.error(fn, "4x4 matrix", "dimension_mismatch", {"so3mat": np.zeros((4, 4))})


# Axes for the exact-pi rotations: axis-aligned, in coordinate planes (so 1 + r33 or
# 1 + r22 vanish and the branch order matters), and general ones.
def pi_axes(rng):
    axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -1, 0], [3, 4, 0], [0, 1, 1],
            [0, 2, -1], [1, 0, 1], [-1, 0, 2], [1, 1, 1], [1, -2, 3], [-2, 1, 0.5],
            [1, 1e-4, 2e-4], [1e-4, 1, 0]]
    axes = [np.array(a, float) / norm(a) for a in axes]
    axes += [unit(rng) for _ in range(9)]
    return axes


def gen_matrixlog3(S):
    fn = "MatrixLog3"
    S.add(fn, "docstring example", ["docstring"], {"R": [[0, 0, 1], [1, 0, 0], [0, 1, 0]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random rotation (angle 0.1..3)", ["random"], {"R": rand_rot(rng)})
    S.add(fn, "identity", ["edge"], {"R": np.eye(3)})
    for ax in np.eye(3):
        for ang in [math.pi / 2, -math.pi / 3, 3.0]:
            S.add(fn, f"axis-aligned rotation by {ang:.4f}", ["edge"], {"R": rot(ax, ang)})
    for w in pi_axes(rng):
        S.add(fn, f"rotation by exactly pi (2wwT - I) about {np.round(w, 4).tolist()}",
              ["edge", "exact_pi"], {"R": pi_rot(w)}, mode="auto")
    for d in [1e-6, 1e-7, 1e-8, 1e-9]:
        for _ in range(4):
            S.add(fn, f"rotation by pi - {d:g}", ["edge", "near_pi"],
                  {"R": rot(unit(rng), pi_minus(d))}, mode="auto")
    for th in [1e-7, 3e-8]:
        S.add(fn, f"rotation by {th:g} rad", ["edge", "tiny_angle"],
              {"R": rot(unit(rng), th)}, mode="auto")
    for th in [1e-8, 1e-9, 1e-10]:
        for _ in range(2):
            S.add(fn, f"rotation by {th:g} rad: the reference returns 0",
                  ["edge", "tiny_angle"], {"R": rot(unit(rng), th)}, tol=TINY_TOL,
                  mode="defect")
    S.error(fn, "2x2 matrix", "dimension_mismatch", {"R": np.eye(2)})
    S.error(fn, "4x4 matrix", "dimension_mismatch", {"R": np.eye(4)})


def gen_rptotrans(S):
    fn = "RpToTrans"
    S.add(fn, "docstring example", ["docstring"],
          {"R": [[1, 0, 0], [0, 0, -1], [0, 1, 0]], "p": [1, 2, 5]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random rotation and position", ["random"],
              {"R": rand_rot(rng), "p": rng.uniform(-3, 3, 3)})
    S.add(fn, "identity and zero", ["edge"], {"R": np.eye(3), "p": np.zeros(3)})
    S.add(fn, "pure translation", ["edge"], {"R": np.eye(3), "p": [1.5, -2.0, 0.25]})
    S.add(fn, "rotation by pi, zero position", ["edge", "exact_pi"],
          {"R": pi_rot([0, 0, 1]), "p": np.zeros(3)})
    S.error(fn, "p has 2 entries", "dimension_mismatch", {"R": np.eye(3), "p": [1.0, 2.0]})
    S.error(fn, "R is 2x2", "dimension_mismatch", {"R": np.eye(2), "p": [1.0, 2.0, 3.0]})


def gen_transtorp(S):
    fn = "TransToRp"
    S.add(fn, "docstring example", ["docstring"],
          {"T": [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random transform", ["random"], {"T": rand_T(rng)})
    S.add(fn, "identity", ["edge"], {"T": np.eye(4)})
    S.add(fn, "pure translation", ["edge"], {"T": mr.RpToTrans(np.eye(3), [0.5, -1, 2])})
    S.add(fn, "UR5 home pose", ["robot"], {"T": UR5["M"]})
    S.error(fn, "3x3 matrix", "dimension_mismatch", {"T": np.eye(3)})


def gen_transinv(S):
    fn = "TransInv"
    S.add(fn, "docstring example", ["docstring"],
          {"T": [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random transform", ["random"], {"T": rand_T(rng)})
    S.add(fn, "identity", ["edge"], {"T": np.eye(4)})
    S.add(fn, "pure translation", ["edge"], {"T": mr.RpToTrans(np.eye(3), [0.5, -1, 2])})
    S.add(fn, "pure rotation by pi", ["edge", "exact_pi"],
          {"T": mr.RpToTrans(pi_rot([1, 1, 0]), np.zeros(3))})
    S.add(fn, "Panda home pose", ["robot"], {"T": PANDA["M"]})
    S.error(fn, "3x3 matrix", "dimension_mismatch", {"T": np.eye(3)})


def gen_vectose3(S):
    fn = "VecTose3"
    S.add(fn, "docstring example", ["docstring"], {"V": [1, 2, 3, 4, 5, 6]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random twist", ["random"], {"V": rng.normal(size=6) * 2})
    S.add(fn, "zero twist", ["edge", "zero_vector"], {"V": np.zeros(6)})
    S.add(fn, "pure translation", ["edge"], {"V": [0, 0, 0, 1, -2, 3]})
    S.add(fn, "pure rotation", ["edge"], {"V": [0, 0, 1, 0, 0, 0]})
    S.error(fn, "5-vector", "dimension_mismatch", {"V": [1.0, 2.0, 3.0, 4.0, 5.0]})


def gen_se3tovec(S):
    fn = "se3ToVec"
    S.add(fn, "docstring example", ["docstring"],
          {"se3mat": [[0, -3, 2, 4], [3, 0, -1, 5], [-2, 1, 0, 6], [0, 0, 0, 0]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random se(3) matrix", ["random"],
              {"se3mat": mr.VecTose3(rng.normal(size=6) * 2)})
    S.add(fn, "zero matrix", ["edge"], {"se3mat": np.zeros((4, 4))})
    S.add(fn, "pure translation", ["edge"], {"se3mat": mr.VecTose3([0, 0, 0, 1, 2, 3])})
    S.error(fn, "3x3 matrix", "dimension_mismatch", {"se3mat": np.zeros((3, 3))})


def gen_adjoint(S):
    fn = "Adjoint"
    S.add(fn, "docstring example", ["docstring"],
          {"T": [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random transform", ["random"], {"T": rand_T(rng)})
    S.add(fn, "identity", ["edge"], {"T": np.eye(4)})
    S.add(fn, "pure translation", ["edge"], {"T": mr.RpToTrans(np.eye(3), [1, 2, 3])})
    S.add(fn, "pure rotation", ["edge"], {"T": mr.RpToTrans(rot([0, 1, 0], 0.7), np.zeros(3))})
    S.add(fn, "UR5 home pose", ["robot"], {"T": UR5["M"]})
    S.error(fn, "3x3 matrix", "dimension_mismatch", {"T": np.eye(3)})


def gen_screwtoaxis(S):
    fn = "ScrewToAxis"
    S.add(fn, "docstring example", ["docstring"], {"q": [3, 0, 0], "s": [0, 0, 1], "h": 2})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random point, unit direction, pitch", ["random"],
              {"q": rng.uniform(-3, 3, 3), "s": unit(rng), "h": float(rng.uniform(-1, 1))})
    S.add(fn, "zero pitch (revolute)", ["edge"], {"q": [1, 2, 3], "s": [0, 1, 0], "h": 0.0})
    S.add(fn, "point at the origin", ["edge"], {"q": [0, 0, 0], "s": unit(rng), "h": 0.5})
    S.add(fn, "non-unit direction", ["edge"], {"q": [1, -1, 0.5], "s": [0, 0, 2.5], "h": 0.3})
    S.add(fn, "point on the axis direction", ["edge"], {"q": [0, 0, 4], "s": [0, 0, 1], "h": 1.0})
    S.error(fn, "q has 2 entries", "dimension_mismatch",
            {"q": [1.0, 2.0], "s": [0, 0, 1], "h": 0.0})


def gen_axisang6(S):
    fn = "AxisAng6"
    S.add(fn, "docstring example", ["docstring"], {"expc6": [1, 0, 0, 1, 2, 3]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random exponential coordinates", ["random"],
              {"expc6": np.r_[unit(rng) * rng.uniform(0.1, 5), rng.normal(size=3)]})
    for _ in range(3):
        S.add(fn, "pure translation (theta = |v|)", ["edge"],
              {"expc6": np.r_[np.zeros(3), rng.normal(size=3)]})
    S.add(fn, "rotation 1e-7 (below NearZero: theta = |v|)", ["edge", "tiny_angle"],
          {"expc6": np.r_[unit(rng) * 1e-7, [1.0, 2.0, 2.0]]})
    S.add(fn, "rotation by exactly pi", ["edge", "exact_pi"],
          {"expc6": np.r_[np.array([0, 0, 1.0]) * math.pi, [0.5, 0, 0]]})
    S.add(fn, "zero vector: the reference returns NaN, SPEC §3.2 gives (0, 0)",
          ["edge", "zero_vector"], {"expc6": np.zeros(6)}, mode="defect")
    S.add(fn, "negative zero vector", ["edge", "zero_vector"],
          {"expc6": [-0.0, 0.0, 0.0, -0.0, 0.0, 0.0]}, mode="defect")
    S.error(fn, "5-vector", "dimension_mismatch", {"expc6": [1.0, 0, 0, 1, 2]})


def gen_matrixexp6(S):
    fn = "MatrixExp6"
    S.add(fn, "docstring example", ["docstring"],
          {"se3mat": [[0, 0, 0, 0], [0, 0, -1.57079632, 2.35619449],
                      [0, 1.57079632, 0, 2.35619449], [0, 0, 0, 0]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random twist times angle", ["random"],
              {"se3mat": mr.VecTose3(np.r_[unit(rng) * rng.uniform(0.05, 5), rng.normal(size=3)])})
    S.add(fn, "zero", ["edge"], {"se3mat": np.zeros((4, 4))})
    for _ in range(2):
        S.add(fn, "pure translation", ["edge"],
              {"se3mat": mr.VecTose3(np.r_[np.zeros(3), rng.normal(size=3)])})
    for th in [1e-7, 1e-9]:
        S.add(fn, f"tiny rotation {th:g}", ["edge", "tiny_angle"],
              {"se3mat": mr.VecTose3(np.r_[unit(rng) * th, rng.normal(size=3) * 0.5])})
    for ax in np.eye(3):
        S.add(fn, "axis-aligned rotation by exactly pi", ["edge", "exact_pi"],
              {"se3mat": mr.VecTose3(np.r_[ax * math.pi, [0.3, -0.2, 1.0]])})
    S.add(fn, "rotation by pi - 1e-9", ["edge", "near_pi"],
          {"se3mat": mr.VecTose3(np.r_[unit(rng) * (math.pi - 1e-9), [1.0, 0, 0]])})
    S.add(fn, "angle 10 rad", ["edge"],
          {"se3mat": mr.VecTose3(np.r_[unit(rng) * 10.0, [1.0, 1.0, 0]])})
    S.error(fn, "3x3 matrix", "dimension_mismatch", {"se3mat": np.zeros((3, 3))})


def gen_matrixlog6(S):
    fn = "MatrixLog6"
    S.add(fn, "docstring example", ["docstring"],
          {"T": [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random transform (angle 0.1..3)", ["random"], {"T": rand_T(rng)})
    S.add(fn, "identity", ["edge"], {"T": np.eye(4)})
    for _ in range(2):
        S.add(fn, "pure translation", ["edge"],
              {"T": mr.RpToTrans(np.eye(3), rng.uniform(-2, 2, 3))})
    for ax in np.eye(3):
        S.add(fn, "axis-aligned rotation by pi/2", ["edge"],
              {"T": mr.RpToTrans(rot(ax, math.pi / 2), [1.0, 0.5, -0.25])})
    for w in pi_axes(rng)[:16]:
        S.add(fn, f"rotation by exactly pi (2wwT - I) about {np.round(w, 4).tolist()}",
              ["edge", "exact_pi"], {"T": mr.RpToTrans(pi_rot(w), rng.uniform(-1, 1, 3))},
              mode="auto")
    # Axes whose 2wwT - I has a trace that rounds below -1: the reference's MatrixLog3 takes
    # its pi branch, then MatrixLog6's arccos of (tr R - 1)/2 < -1 is NaN.
    nan_axes = []
    while len(nan_axes) < 5:
        w = unit(rng)
        if (trace3(pi_rot(w)) - 1) / 2.0 < -1:
            nan_axes.append(w)
    for w in nan_axes:
        S.add(fn, f"rotation by exactly pi about {np.round(w, 4).tolist()}: the reference "
                  "returns NaN", ["edge", "exact_pi"],
              {"T": mr.RpToTrans(pi_rot(w), rng.uniform(-1, 1, 3))}, mode="defect")
    for d in [1e-6, 1e-7, 1e-8, 1e-9]:
        for _ in range(2):
            S.add(fn, f"rotation by pi - {d:g}", ["edge", "near_pi"],
                  {"T": mr.RpToTrans(rot(unit(rng), pi_minus(d)), rng.uniform(-1, 1, 3))},
                  mode="auto")
    S.add(fn, "rotation by 1e-7 rad", ["edge", "tiny_angle"],
          {"T": mr.RpToTrans(rot(unit(rng), 1e-7), rng.uniform(-1, 1, 3))}, mode="auto")
    for th in [1e-8, 1e-9, 1e-10]:
        S.add(fn, f"rotation by {th:g} rad: the reference drops it", ["edge", "tiny_angle"],
              {"T": mr.RpToTrans(rot(unit(rng), th), rng.uniform(-1, 1, 3))}, tol=TINY_TOL,
              mode="defect")
    S.error(fn, "3x3 matrix", "dimension_mismatch", {"T": np.eye(3)})


def negdet_matrix(rng, sv):
    """U0 diag(sv) V0ᵀ with det < 0 and distinct singular values."""
    U0, V0 = rand_rot(rng), rand_rot(rng)
    return mm(U0, np.diag([sv[0], sv[1], -sv[2]]), V0.T)


def gen_projecttoso3(S):
    fn = "ProjectToSO3"
    S.add(fn, "docstring example", ["docstring"],
          {"mat": [[0.675, 0.150, 0.720], [0.370, 0.771, -0.511], [-0.630, 0.619, 0.472]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "rotation plus noise", ["random"],
              {"mat": rand_rot(rng) + rng.normal(size=(3, 3)) * rng.uniform(0.005, 0.1)})
    S.add(fn, "identity", ["edge"], {"mat": np.eye(3)})
    S.add(fn, "exact rotation", ["edge"], {"mat": rand_rot(rng)})
    S.add(fn, "scaled rotation", ["edge"], {"mat": 2.5 * rand_rot(rng)})
    for sv in [(1.2, 1.0, 0.8), (1.0, 0.9, 0.5), (3.0, 2.0, 1.0), (1.05, 1.0, 0.95)]:
        S.add(fn, f"det(U V^T) < 0, singular values {sv}: the reference flips column 3, "
                  "SPEC §3.6 returns U diag(1,1,-1) V^T", ["edge"],
              {"mat": negdet_matrix(rng, sv)}, mode="defect")
    S.error(fn, "4x4 matrix", "dimension_mismatch", {"mat": np.eye(4)})


def gen_projecttose3(S):
    fn = "ProjectToSE3"
    S.add(fn, "docstring example", ["docstring"],
          {"mat": [[0.675, 0.150, 0.720, 1.2], [0.370, 0.771, -0.511, 5.4],
                   [-0.630, 0.619, 0.472, 3.6], [0.003, 0.002, 0.010, 0.9]]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        m = rand_T(rng) + rng.normal(size=(4, 4)) * rng.uniform(0.005, 0.1)
        S.add(fn, "transform plus noise", ["random"], {"mat": m})
    S.add(fn, "identity", ["edge"], {"mat": np.eye(4)})
    S.add(fn, "pure translation", ["edge"], {"mat": mr.RpToTrans(np.eye(3), [1, 2, 3])})
    for sv in [(1.2, 1.0, 0.8), (2.0, 1.5, 0.5), (1.1, 1.0, 0.9)]:
        m = np.eye(4)
        m[:3, :3] = negdet_matrix(rng, sv)
        m[:3, 3] = rng.uniform(-2, 2, 3)
        m[3, :] = [0.01, -0.02, 0.0, 1.1]
        S.add(fn, f"det(U V^T) < 0, singular values {sv}: the reference flips column 3",
              ["edge"], {"mat": m}, mode="defect")
    S.error(fn, "3x3 matrix", "dimension_mismatch", {"mat": np.eye(3)})


def distance_inputs(rng, k):
    """Matrices near SO(3) (k = 3) or SE(3) (k = 4) with distances away from 1e-3."""
    out = []
    for noise in [1e-6, 1e-5, 1e-4, 2e-5, 5e-3, 1e-2, 0.05, 0.2, 0.5, 1.0, 3e-6, 2e-2,
                  0.1, 0.3, 1e-7, 4e-3, 8e-3, 0.02, 0.07, 0.15] * 2:
        m = (rand_T(rng) if k == 4 else rand_rot(rng)) + rng.normal(size=(k, k)) * noise
        out.append((f"near the manifold, noise {noise:g}", m))
    return out


def gen_distance(S, fn, k):
    rng = rng_for(fn)
    doc = {"DistanceToSO3": [[1.0, 0.0, 0.0], [0.0, 0.1, -0.95], [0.0, 1.0, 0.1]],
           "TestIfSO3": [[1.0, 0.0, 0.0], [0.0, 0.1, -0.95], [0.0, 1.0, 0.1]],
           "DistanceToSE3": [[1.0, 0.0, 0.0, 1.2], [0.0, 0.1, -0.95, 1.5],
                             [0.0, 1.0, 0.1, -0.9], [0.0, 0.0, 0.1, 0.98]],
           "TestIfSE3": [[1.0, 0.0, 0.0, 1.2], [0.0, 0.1, -0.95, 1.5],
                         [0.0, 1.0, 0.1, -0.9], [0.0, 0.0, 0.1, 0.98]]}[fn]
    S.add(fn, "docstring example", ["docstring"], {"mat": doc})
    for comment, m in distance_inputs(rng, k):
        d = (mr.DistanceToSE3 if k == 4 else mr.DistanceToSO3)(m)
        if 0.5e-3 < d < 2e-3:  # keep clear of TestIf*'s 1e-3 threshold
            S.drop(fn)
            continue
        S.add(fn, comment, ["random"], {"mat": m})
    S.add(fn, "identity", ["edge"], {"mat": np.eye(k)})
    S.add(fn, "exact rotation by pi", ["edge", "exact_pi"],
          {"mat": pi_rot([1, 2, 2]) if k == 3 else mr.RpToTrans(pi_rot([1, 2, 2]), [1, 0, 0])})
    R = rand_rot(rng)
    neg = mm(R, np.diag([1.0, 1.0, -1.0]))
    S.add(fn, "det < 0 (a reflection): the reference's large number 1e9", ["edge"],
          {"mat": neg if k == 3 else mr.RpToTrans(neg, [0.5, 0.5, 0.5])})
    sing = np.diag([1.0, 1.0, 0.0])
    S.add(fn, "det = 0: the reference's large number 1e9", ["edge", "singular"],
          {"mat": sing if k == 3 else mr.RpToTrans(sing, [0, 0, 1])})
    S.add(fn, "zero matrix", ["edge"], {"mat": np.zeros((k, k))})
    if k == 4:
        m = mr.RpToTrans(rand_rot(rng), [1, 2, 3])
        m[3, :] = [0.0, 0.0, 0.0, 2.0]
        S.add(fn, "bottom row not [0 0 0 1]", ["edge"], {"mat": m})
    S.error(fn, f"{k - 1}x{k - 1} matrix", "dimension_mismatch", {"mat": np.eye(k - 1)})


def gen_ad(S):
    fn = "ad"
    S.add(fn, "docstring example", ["docstring"], {"V": [1, 2, 3, 4, 5, 6]})
    rng = rng_for(fn)
    for _ in range(N_RANDOM):
        S.add(fn, "random twist", ["random"], {"V": rng.normal(size=6) * 2})
    S.add(fn, "zero twist", ["edge", "zero_vector"], {"V": np.zeros(6)})
    S.add(fn, "pure rotation", ["edge"], {"V": [0, 0, 1, 0, 0, 0]})
    S.add(fn, "pure translation", ["edge"], {"V": [0, 0, 0, 1, 0, 0]})
    S.error(fn, "5-vector", "dimension_mismatch", {"V": [1.0, 2, 3, 4, 5]})
    S.error(fn, "7-vector", "dimension_mismatch", {"V": [1.0, 2, 3, 4, 5, 6, 7]})
