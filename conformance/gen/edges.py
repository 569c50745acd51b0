"""Cases of docs/SPEC.md §6, "Inputs at the edges": the inputs on which the surfaces used to
disagree. They are appended after every chapter's cases (the chapters' ids do not move) and
draw their random values from generators of their own (edges_rng), so that no other case
changes either.

Where the expected values come from:

* near-singular inertias (rule 1): the SPEC's category, ``singular``, checked against the
  threshold arithmetic of the articulated-body pass (float64.aba_pivots) for every case;
* non-symmetric Glist (rule 2): the reference evaluated on the symmetric parts ½(G + Gᵀ),
  checked against the independent float64 implementation where it has the function;
* scale-safe norms (rule 3): mpmath (exact.exact), the reference overflowing or underflowing;
* large finite angles (rule 4): Rodrigues' formula on the unit axis with Python's math.sin
  and math.cos of the double angle (glibc reduces the argument exactly), cross-checked
  against mpmath at 1000 bits;
* screw axes whose ω is so small next to v that v/‖ω‖ overflows (rule 4): the reference,
  which is right there (checked against exact.exact / the independent float64 code where
  they have the function);
* MatrixLog3/MatrixLog6 at π and on inputs that are not rotations (rule 5): SPEC §3.4–3.5
  evaluated in mpmath (exact.mp_log3, exact.mp_log6);
* non-finite input (rule 6): the NaN pattern the rule prescribes;
* bounded work (rule 7): intRes above 1 000 000 is ``invalid_argument``.
"""

import math
import zlib

import mpmath
import numpy as np

from .common import FILE_TOL, GenerationError
from .exact import exact
from .float64 import aba_singular, fdt_stable, independent
from .inputs import DOC3, UR5, body_screws, canonical_ref, hat, mm, norm, pi_rot, rot
from .jsonio import input_json, scaled, violation
from .reference import SIGNATURES, call_ref


def edges_rng(fn, what):
    """The random generator of one group of edge cases of one function."""
    return np.random.default_rng(zlib.crc32(f"edges:{what}:{fn}".encode()))


def _inputs(fn, vals):
    return {p: vals[p] for p in SIGNATURES[fn]}


# --------------------------------------------------------------------------------------
# Rule 1: near-singular spatial inertias
# --------------------------------------------------------------------------------------

Z_AXIS = np.array([[0.0], [0.0], [1.0], [0.0], [0.0], [0.0]])


def one_joint(izz):
    """One revolute joint about z through the link's centre of mass, Mlist = {I, I},
    Glist = {diag(1, 1, Izz, 1, 1, 1)}: the pivot D = Izz, the threshold 64ε·1·1²."""
    return {"Mlist": [np.eye(4), np.eye(4)], "Glist": [np.diag([1.0, 1.0, izz, 1.0, 1.0, 1.0])],
            "Slist": Z_AXIS}


def two_joint(izz):
    """Two joints about parallel z axes; the second passes through link 2's centre of mass,
    whose inertia about it is Izz: the leaf's pivot is D₂ = Izz against 64ε·1·1²."""
    def tr(x, z):
        T = np.eye(4)
        T[0, 3], T[2, 3] = x, z
        return T
    S = np.array([[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -0.5, 0]], float).T
    return {"Mlist": [tr(0.25, 0.1), tr(0.25, 0.1), tr(0.3, 0.0)],
            "Glist": [np.diag([0.1, 0.1, 0.2, 2.0, 2.0, 2.0]),
                      np.diag([1.0, 1.0, izz, 1.0, 1.0, 1.0])],
            "Slist": S}


def _chain_state(n):
    th = [0.3, -0.4][:n]
    return {"thetalist": th, "dthetalist": [0.2, 0.1][:n], "taulist": [0.5, -0.2][:n],
            "g": [0.0, 0.0, -9.8], "Ftip": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}


def singular_inputs(fn, chain, n):
    """Valid inputs of ForwardDynamics / ForwardDynamicsTrajectory / SimulateControl on
    chain, so that only the singularity can reject them."""
    st = _chain_state(n)
    N = 3
    vals = dict(chain, **st)
    vals.update(taumat=np.tile(st["taulist"], (N, 1)), Ftipmat=np.full((N, 6), 0.1), dt=0.01,
                intRes=2, thetamatd=np.array([[0.3, -0.4][:n], [0.32, -0.38][:n],
                                              [0.34, -0.36][:n]]),
                dthetamatd=np.full((N, n), 2.0), ddthetamatd=np.zeros((N, n)),
                gtilde=[0.0, 0.0, -9.8], Mtildelist=chain["Mlist"],
                Gtildelist=[np.eye(6)] * n, Kp=10.0, Ki=1.0, Kd=2.0)
    return _inputs(fn, vals)


def gen_singular(S):
    cases = [("one joint about z", one_joint, 1,
              [1e-14, 1e-20, 1e-100, 1e-300, 5e-324, 0.0]),
             ("two joints, link 2 spinning about its own axis", two_joint, 2,
              [1e-15, 1e-300, 0.0])]
    for fn in ("ForwardDynamics", "ForwardDynamicsTrajectory", "SimulateControl"):
        for name, chain_of, n, values in cases:
            for izz in values:
                chain = chain_of(izz)
                if not aba_singular(_chain_state(n)["thetalist"], chain["Mlist"],
                                    chain["Glist"], chain["Slist"]):
                    raise GenerationError(f"{fn}: Izz = {izz!r} is not below the threshold")
                S.error(fn, f"{name}, Izz = {izz!r}: at or below 64 eps max|I^A| |A|_1^2, "
                            "singular (SPEC §6 rule 1)", "singular",
                        singular_inputs(fn, chain, n), flags=["edge", "singular"], beyond=True)
    # Just above the threshold: an ordinary (huge) answer, the reference's.
    for name, chain_of, n in (("one joint about z", one_joint, 1),
                              ("two joints, link 2 spinning about its own axis", two_joint, 2)):
        chain = chain_of(1e-13)
        if aba_singular(_chain_state(n)["thetalist"], chain["Mlist"], chain["Glist"],
                        chain["Slist"]):
            raise GenerationError("Izz = 1e-13 must be above the threshold")
        S.add("ForwardDynamics", f"{name}, Izz = 1e-13: just above the singularity threshold "
                                 "(an answer of order 1e13)", ["edge"],
              singular_inputs("ForwardDynamics", chain, n))


# --------------------------------------------------------------------------------------
# Rule 2: non-symmetric Glist
# --------------------------------------------------------------------------------------

def skew_part(rng, G):
    """An antisymmetric 6x6 matrix of entries up to a fifth of G's largest entry."""
    X = rng.uniform(-1.0, 1.0, (6, 6)) * 0.4 * np.abs(G).max()
    return (X - X.T) / 2


def nonsym(rng, Glist):
    return [np.asarray(G, float) + skew_part(rng, G) for G in Glist]


def sym(Glist):
    return [(np.asarray(G, float) + np.asarray(G, float).T) / 2 for G in Glist]


def _with_sym(inputs):
    out = dict(inputs)
    for k in ("Glist", "Gtildelist"):
        if k in out:
            out[k] = input_json(k, sym(out[k]))
    return out


def gen_nonsymmetric(S):
    single = ["InverseDynamics", "MassMatrix", "VelQuadraticForces", "GravityForces",
              "EndEffectorForces", "ForwardDynamics"]
    for fn in single:
        for robot in (DOC3, UR5):
            rng = edges_rng(fn, "nonsym-" + robot["name"])
            n = robot["n"]
            vals = {"thetalist": rng.uniform(-2, 2, n), "dthetalist": rng.uniform(-1, 1, n),
                    "ddthetalist": rng.uniform(-2, 2, n), "taulist": rng.uniform(-5, 5, n),
                    "g": robot["g"], "Ftip": rng.uniform(-1, 1, 6), "Mlist": robot["Mlist"],
                    "Glist": nonsym(rng, robot["Glist"]), "Slist": robot["Slist"]}
            _add_nonsym(S, fn, f"{robot['name']}, non-symmetric Glist", _inputs(fn, vals))
    fn = "InverseDynamicsTrajectory"
    rng = edges_rng(fn, "nonsym")
    N, n = 3, 3
    _add_nonsym(S, fn, "docstring 3-link arm, non-symmetric Glist, N = 3",
                {"thetamat": rng.uniform(-2, 2, (N, n)), "dthetamat": rng.uniform(-1, 1, (N, n)),
                 "ddthetamat": rng.uniform(-2, 2, (N, n)), "g": DOC3["g"],
                 "Ftipmat": rng.uniform(-1, 1, (N, 6)), "Mlist": DOC3["Mlist"],
                 "Glist": nonsym(rng, DOC3["Glist"]), "Slist": DOC3["Slist"]})
    fn = "ComputedTorque"
    for robot in (DOC3, UR5):
        rng = edges_rng(fn, "nonsym-" + robot["name"])
        n = robot["n"]
        th = rng.uniform(-2, 2, n)
        _add_nonsym(S, fn, f"{robot['name']}, non-symmetric Glist",
                    {"thetalist": th, "dthetalist": rng.uniform(-1, 1, n),
                     "eint": rng.uniform(-0.3, 0.3, n), "g": robot["g"],
                     "Mlist": robot["Mlist"], "Glist": nonsym(rng, robot["Glist"]),
                     "Slist": robot["Slist"], "thetalistd": th + rng.uniform(-0.3, 0.3, n),
                     "dthetalistd": rng.uniform(-1, 1, n),
                     "ddthetalistd": rng.uniform(-1, 1, n), "Kp": 20.0, "Ki": 5.0, "Kd": 8.0})
    fn = "ForwardDynamicsTrajectory"
    rng = edges_rng(fn, "nonsym")
    N = 5
    th = rng.uniform(-1.5, 1.5, 3)
    _add_nonsym(S, fn, "docstring 3-link arm, non-symmetric Glist, N = 5, intRes = 2",
                {"thetalist": th, "dthetalist": rng.uniform(-0.5, 0.5, 3),
                 "taumat": rng.uniform(-2, 2, (N, 3)), "g": DOC3["g"],
                 "Ftipmat": rng.uniform(-0.5, 0.5, (N, 6)), "Mlist": DOC3["Mlist"],
                 "Glist": nonsym(rng, DOC3["Glist"]), "Slist": DOC3["Slist"], "dt": 0.01,
                 "intRes": 2}, iterative=True)
    fn = "SimulateControl"
    rng = edges_rng(fn, "nonsym")
    N = 5
    th0 = rng.uniform(-1, 1, 3)
    traj = th0 + np.outer(np.linspace(0, 1, N), rng.uniform(-0.3, 0.3, 3))
    _add_nonsym(S, fn, "docstring 3-link arm, non-symmetric Glist and Gtildelist, N = 5",
                {"thetalist": th0, "dthetalist": rng.uniform(-0.1, 0.1, 3), "g": DOC3["g"],
                 "Ftipmat": rng.uniform(-0.5, 0.5, (N, 6)), "Mlist": DOC3["Mlist"],
                 "Glist": nonsym(rng, DOC3["Glist"]), "Slist": DOC3["Slist"],
                 "thetamatd": traj, "dthetamatd": np.zeros((N, 3)),
                 "ddthetamatd": np.zeros((N, 3)), "gtilde": [0.0, 0.0, -9.6],
                 "Mtildelist": DOC3["Mlist"], "Gtildelist": nonsym(rng, DOC3["Glist"]),
                 "Kp": 20.0, "Ki": 2.0, "Kd": 10.0, "dt": 0.01, "intRes": 2}, iterative=True)


def _add_nonsym(S, fn, comment, inputs, iterative=False):
    """Expected: the reference on the symmetric parts (SPEC §6 rule 2), checked against the
    independent float64 implementation; the reference on the raw Glist must differ, except
    for EndEffectorForces, where the inertias do not enter (an ordinary case then)."""
    inputs = {k: input_json(k, v) for k, v in inputs.items()}
    symmetric = _with_sym(inputs)
    expected = call_ref(fn, symmetric)
    if iterative:
        if not fdt_stable(fn, symmetric, expected, edges_rng(fn, "stable")):
            raise GenerationError(f"{fn}: the non-symmetric case is not stable ({comment})")
    else:
        alt = independent(fn, symmetric)
        if alt is not None and violation(expected, alt, scaled(FILE_TOL, 0.01)) > 0:
            raise GenerationError(f"{fn}: the independent implementation disagrees on the "
                                  f"symmetric part ({comment})")
    differs = fn != "EndEffectorForces"
    S.add(fn, comment + (": the symmetric part is used (SPEC §6 rule 2)" if differs else
                         ": the inertias do not enter, the reference's answer"),
          ["edge"], inputs, mode="beyond", expected=expected, must_differ=differs)


# --------------------------------------------------------------------------------------
# Rules 3 and 4: scale-safe norms, large finite angles
# --------------------------------------------------------------------------------------

def gen_norms(S):
    for v in ([1e308, 1e308], [3e-320, 4e-320], [1e200, -1e200, 1e200], [1e-170, 0.0, 0.0]):
        S.add("Normalize", f"V = {v!r}: the norm must not overflow or underflow (SPEC §6 "
                           "rule 3)", ["edge"], {"V": v}, mode="defect")
    for v in ([1e-170, 0.0, 0.0], [1e200, 0.0, 0.0], [1e308, 1e308, 0.0], [0.0, 3e-320, 4e-320]):
        S.add("AxisAng3", f"expc3 = {v!r}: the norm must not overflow or underflow (SPEC §6 "
                          "rule 3)", ["edge"], {"expc3": v}, mode="defect")
    for v in ([1e200, 0.0, 0.0, 1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1e-170, 0.0, 0.0],
              [0.0, 0.0, 0.0, 1e308, 1e308, 0.0], [0.0, 0.0, 0.0, 0.0, 3e-320, 4e-320],
              [1e-170, 0.0, 0.0, 0.0, 0.0, 0.0]):
        S.add("AxisAng6", f"expc6 = {v!r}: the norm must not overflow or underflow (SPEC §6 "
                          "rule 3)", ["edge"], {"expc6": v}, mode="defect")


def _sin_cos_checked(theta):
    """math.sin/math.cos of the double theta, checked against mpmath at 1000 bits."""
    s, c = math.sin(theta), math.cos(theta)
    with mpmath.workprec(1000):
        ms, mc = mpmath.sin(mpmath.mpf(theta)), mpmath.cos(mpmath.mpf(theta))
        if abs(ms - s) > 1e-15 or abs(mc - c) > 1e-15:
            raise GenerationError(f"sin/cos of {theta!r}: libm and mpmath disagree")
    return s, c


def large_angle_exp(omega_theta, v_theta=None):
    """exp of [ωθ] (and the translation of exp [ωθ, vθ; 0, 0], Eq. 3.88) for an ωθ along a
    coordinate axis, θ = |ωθ| exactly: Rodrigues on the unit axis with math.sin/math.cos."""
    k = [i for i in range(3) if omega_theta[i] != 0.0]
    if len(k) != 1:
        raise GenerationError("the large-angle cases use an axis-aligned rotation")
    theta = abs(omega_theta[k[0]])
    w = [x / theta for x in omega_theta]
    s, c = _sin_cos_checked(theta)
    W = hat(w)
    R = np.eye(3) + s * W + (1 - c) * mm(W, W)
    if v_theta is None:
        return R.tolist()
    with mpmath.workdps(50):
        th = mpmath.mpf(theta)
        Wm = mpmath.matrix(W.tolist())
        vt = mpmath.matrix([mpmath.mpf(x) for x in v_theta])
        # G(θ) v with v = vθ/θ: vθ + (1 − cos θ)/θ [ω] vθ + (1 − sin θ/θ) [ω]² vθ
        p = vt + ((1 - mpmath.mpf(c)) / th) * (Wm * vt) + (1 - mpmath.mpf(s) / th) * (Wm * Wm * vt)
        p = [float(p[i]) for i in range(3)]
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T.tolist()


def gen_large_angles(S):
    for w in ([1e160, 0.0, 0.0], [0.0, -1e160, 0.0], [0.0, 0.0, 1e300]):
        S.add("MatrixExp3", f"omega theta = {w!r}: a finite rotation by the double "
                            f"{max(map(abs, w)):g} rad (SPEC §6 rule 4)", ["edge"],
              {"so3mat": hat(w)}, mode="defect", expected={"result": large_angle_exp(w)})
    for w, v in (([1e160, 0.0, 0.0], [1.0, 2.0, 3.0]), ([0.0, 0.0, -1e200], [0.5, -1.0, 2.0])):
        m = np.zeros((4, 4))
        m[:3, :3] = hat(w)
        m[:3, 3] = v
        S.add("MatrixExp6", f"omega theta = {w!r}, v theta = {v!r}: a finite transform "
                            "(SPEC §6 rule 4)", ["edge"], {"se3mat": m}, mode="defect",
              expected={"result": large_angle_exp(w, v)})


# --------------------------------------------------------------------------------------
# Rule 5: MatrixLog3/MatrixLog6 at pi and on inputs that are not rotations
# --------------------------------------------------------------------------------------

NOT_ROTATIONS = [("the zero matrix", np.zeros((3, 3))),
                 ("diag(-1, -1, 0.5)", np.diag([-1.0, -1.0, 0.5])),
                 ("2 Rz(pi)", 2.0 * pi_rot([0, 0, 1])),
                 ("diag(0.5, -1, -1)", np.diag([0.5, -1.0, -1.0]))]
# (-I is left out: every column of R + I is zero there, and the formula divides 0 by 0.)

# Axes for rotations by pi computed by Rodrigues' formula (correctly rounded, so R carries
# rounding and is not exactly symmetric), in and near the coordinate planes.
ROUNDED_PI_AXES = [[1, 1e-4, 2e-4], [1e-4, 1, 0], [0.6, 0.8, 1e-9], [1, 1e-7, 0],
                   [3, 4, 0], [0, 1, 1], [1, 0, 1], [1, 1, 1], [-2, 1, 0.5], [1e-5, 1e-5, 1]]


def gen_log_edges(S):
    for name, R in NOT_ROTATIONS:
        inp = {"R": R}
        S.add("MatrixLog3", f"{name}, not a rotation: SPEC §3.4 as written (the column of R+I "
                            "divided by its own norm; SPEC §6 rule 5)", ["edge"], inp,
              mode="beyond", expected=exact("MatrixLog3", {"R": R.tolist()}),
              must_differ=False)
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = [1.0, 2.0, 3.0]
        S.add("MatrixLog6", f"R = {name}, not a rotation, p = (1, 2, 3): SPEC §3.4-3.5 as "
                            "written (SPEC §6 rule 5)", ["edge"], {"T": T},
              mode="beyond", expected=exact("MatrixLog6", {"T": T.tolist()}),
              must_differ=False)
    for w in ROUNDED_PI_AXES:
        R = rot(w, mpmath.mp.pi)
        axis = np.round(np.array(w, float) / norm(w), 6).tolist()
        S.add("MatrixLog3", f"rotation by pi about {axis}, correctly rounded (R carries "
                            "rounding)", ["edge", "exact_pi"], {"R": R}, mode="auto")
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = [0.5, -1.0, 0.25]
        S.add("MatrixLog6", f"rotation by pi about {axis}, correctly rounded, p = "
                            "(0.5, -1, 0.25)", ["edge", "exact_pi"], {"T": T}, mode="auto")


# --------------------------------------------------------------------------------------
# Rule 6: non-finite input
# --------------------------------------------------------------------------------------

NAN, INF = float("nan"), float("inf")


def rz90_variants():
    Rz = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    out = []
    for (i, j), x, name in (((0, 0), INF, "R00 = +inf"), ((0, 0), -INF, "R00 = -inf"),
                            ((0, 1), NAN, "R01 = NaN"), ((2, 2), NAN, "R22 = NaN")):
        R = [row[:] for row in Rz]
        R[i][j] = x
        out.append((name, R))
    return out


def gen_nonfinite(S):
    for name, R in rz90_variants():
        T = [row + [p] for row, p in zip(R, [1.0, 2.0, 3.0])] + [[0.0, 0.0, 0.0, 1.0]]
        S.add("MatrixLog3", f"Rz(90 deg) with {name}: all NaN (SPEC §6 rule 6)", ["edge"],
              {"R": R}, mode="beyond", expected={"result": [[NAN] * 3] * 3}, must_differ=False)
        S.add("MatrixLog6", f"Rz(90 deg) with {name}, p = (1, 2, 3): NaN in the top three "
                            "rows, bottom row zero (SPEC §6 rule 6)", ["edge"], {"T": T},
              mode="beyond", expected={"result": [[NAN] * 4] * 3 + [[0.0] * 4]},
              must_differ=False)
        for fn, mat in (("DistanceToSO3", R), ("DistanceToSE3", T)):
            S.add(fn, f"Rz(90 deg) with {name}: NaN (SPEC §6 rule 6)", ["edge"], {"mat": mat},
                  mode="beyond", expected={"result": NAN}, must_differ=False)
        for fn, mat in (("TestIfSO3", R), ("TestIfSE3", T)):
            S.add(fn, f"Rz(90 deg) with {name}: false (SPEC §6 rule 6)", ["edge"],
                  {"mat": mat}, mode="beyond", expected={"result": False}, must_differ=False)
        # (No ProjectToSO3 case: the reference's SVD of a matrix holding NaN does not
        # return, so there is no reference output to record.)
    for V in ([NAN, 1.0, 2.0], [1.0, INF, 2.0]):
        S.add("Normalize", f"V = {V!r}: all NaN (SPEC §6 rule 6)", ["edge"], {"V": V},
              mode="beyond", expected={"result": [NAN] * 3}, must_differ=False)
    for w in ([0.0, 0.0, NAN], [0.0, 0.0, INF]):
        S.add("MatrixExp3", f"omega theta = {w!r}: all NaN (SPEC §6 rule 6)", ["edge"],
              {"so3mat": hat(w)}, mode="beyond", expected={"result": [[NAN] * 3] * 3},
              must_differ=False)


# --------------------------------------------------------------------------------------
# Rule 7 and SPEC §6 rule 8: bounded work, counts reported as passed
# --------------------------------------------------------------------------------------

def gen_bounds(S):
    one = one_joint(1.0)
    for fn in ("ForwardDynamicsTrajectory", "SimulateControl"):
        base = singular_inputs(fn, one, 1)
        S.error(fn, "intRes = 1000001: above the bound of 1000000 (SPEC §6 rule 7)",
                "invalid_argument", {**base, "intRes": 1000001}, flags=["edge"])
        S.error(fn, "intRes = -5", "invalid_argument", {**base, "intRes": -5}, flags=["edge"])
    fn = "ForwardDynamicsTrajectory"
    base = singular_inputs(fn, one, 1)
    base.update(taumat=[[0.5]], Ftipmat=[[0.1] * 6], intRes=1000000)
    S.add(fn, "intRes = 1000000 (the bound itself) with N = 1: only the initial state",
          ["edge"], base)
    base = {"thetastart": [0.0, 0.0], "thetaend": [1.0, 2.0], "Tf": 2.0, "N": 5, "method": 3}
    S.error("JointTrajectory", "N = -1", "invalid_argument", {**base, "N": -1}, flags=["edge"])
    S.error("JointTrajectory", "method = -3", "invalid_argument", {**base, "method": -3},
            flags=["edge"])
    for fn in ("ScrewTrajectory", "CartesianTrajectory"):
        base = {"Xstart": np.eye(4), "Xend": np.eye(4), "Tf": 2.0, "N": 5, "method": 5}
        S.error(fn, "N = -1", "invalid_argument", {**base, "N": -1}, flags=["edge"])


# --------------------------------------------------------------------------------------
# Rule 4: screw axes whose v/|omega| overflows (omega tiny next to v)
# --------------------------------------------------------------------------------------

# A revolute axis about z with |omega| = 1e-310 (subnormal) and v = (1, 0, 0): in effect a
# prismatic joint along x; then an ordinary revolute joint about z through (0.5, 0, 0).
TINY_AXIS = [0.0, 0.0, 1e-310, 1.0, 0.0, 0.0]
TINY_CHAIN = np.array([TINY_AXIS, [0.0, 0.0, 1.0, 0.0, -0.5, 0.0]]).T
TINY_M = np.array([[1.0, 0, 0, 0.5], [0, 1.0, 0, 0], [0, 0, 1.0, 0.2], [0, 0, 0, 1.0]])


def _se3(w, v):
    m = np.zeros((4, 4))
    m[:3, :3] = hat(w)
    m[:3, 3] = v
    return m


def gen_near_prismatic(S):
    tag = "v/|omega| overflows, the answer is finite (SPEC §6 rule 4)"
    for w, v, what in (([0.0, 0.0, 1e-310], [1.0, 0.0, 0.0], "omega theta subnormal"),
                       ([0.0, 0.0, 0.1], [1e308, 2e307, -3e307], "v theta near the largest "
                        "double"),
                       ([6e-3, 0.0, 8e-3], [0.0, 1e307, 0.0], "v theta near the largest "
                        "double, an oblique axis")):
        S.add("MatrixExp6", f"{what}: omega theta = {w!r}, v theta = {v!r}: {tag}", ["edge"],
              {"se3mat": _se3(w, v)})
    one = np.array([TINY_AXIS]).T
    for fn, lst in (("FKinSpace", "Slist"), ("FKinBody", "Blist")):
        S.add(fn, f"one joint, axis {TINY_AXIS!r}, theta = 2: {tag}", ["edge"],
              {"M": TINY_M, lst: one, "thetalist": [2.0]})
        S.add(fn, f"axes {TINY_AXIS!r} and a revolute joint about z: {tag}", ["edge"],
              {"M": TINY_M, lst: TINY_CHAIN, "thetalist": [0.7, 1.1]})
    for fn, lst in (("JacobianSpace", "Slist"), ("JacobianBody", "Blist")):
        S.add(fn, f"axes {TINY_AXIS!r} and a revolute joint about z: {tag}", ["edge"],
              {lst: TINY_CHAIN, "thetalist": [0.7, 1.1]})
        S.add(fn, f"a revolute joint about z, then {TINY_AXIS!r}: {tag}", ["edge"],
              {lst: TINY_CHAIN[:, ::-1].copy(), "thetalist": [1.1, -0.7]})
    def tr(x, z):
        T = np.eye(4)
        T[0, 3], T[2, 3] = x, z
        return T
    S.add("InverseDynamics", f"axes {TINY_AXIS!r} and a revolute joint about z: {tag}",
          ["edge"],
          {"thetalist": [0.7, 1.1], "dthetalist": [0.3, -0.4], "ddthetalist": [1.0, 0.5],
           "g": [0.0, -9.8, 0.0], "Ftip": [0.1, 0.2, 0.3, 1.0, 2.0, 3.0],
           "Mlist": [tr(0.1, 0.0), tr(0.3, 0.1), tr(0.2, 0.0)],
           "Glist": [np.diag([0.1, 0.2, 0.3, 2.0, 2.0, 2.0]),
                     np.diag([0.05, 0.06, 0.07, 1.0, 1.0, 1.0])],
           "Slist": TINY_CHAIN})
    # Xend = Xstart · [Rz(1e-310), p]: the log's omega is 1e-310 next to v = p.
    rz = np.eye(4)
    rz[0, 1], rz[1, 0] = -1e-310, 1e-310
    for xs, p, tf, n, method in ((np.eye(4), [1.0, 2.0, 3.0], 2.0, 3, 3),
                                 (tr(1.0, 1.0), [-0.5, 0.25, 2.0], 1.0, 5, 5)):
        xe = rz.copy()
        xe[:3, 3] = p
        xe = mm(xs, xe)
        S.add("ScrewTrajectory", f"Xend = Xstart [Rz(1e-310), {p!r}], N = {n}, method = "
                                 f"{method}: {tag}", ["edge"],
              {"Xstart": xs, "Xend": xe, "Tf": tf, "N": n, "method": method})


def gen_ik_rank_deficient(S):
    """IKinBody/IKinSpace on chains whose Jacobian is rank-deficient everywhere: a duplicated
    axis, an axis parallel to another (same direction, another point: for a revolute pair the
    columns differ, but a duplicated prismatic direction does not), and a column of subnormal
    entries (numerically zero beside the others). The Newton step is numpy's minimum-norm
    pseudo-inverse step; a case is kept only where the stability filter (float64.ik_stable:
    another implementation, lstsq instead of pinv, starts 1e-12 away) finds the answer
    independent of rounding, and only if its reference answer converged."""
    from .float64 import ik_stable  # noqa: PLC0415
    base = UR5["Slist"]
    dup = np.column_stack([base[:, :3], base[:, 2], base[:, 3:]])
    prism = np.column_stack([base, np.r_[0, 0, 0, 0, 0, 1.0], np.r_[0, 0, 0, 0, 0, 1.0]])
    tiny = np.column_stack([base, np.r_[4.9e-324, 0, 0, 0, 0, -2.5e-310]])
    chains = [(dup, "UR5 with joint 3 duplicated (columns 3 and 4 equal)"),
              (prism, "UR5 plus two equal prismatic z axes"),
              (tiny, "UR5 plus a joint whose screw is subnormal")]
    for fn in ("IKinSpace", "IKinBody"):
        rng = edges_rng(fn, "rank deficient")
        check_rng = edges_rng(fn, "rank deficient check")
        space = fn == "IKinSpace"
        key = "Slist" if space else "Blist"
        for Sl, name in chains:
            screws = Sl if space else body_screws(UR5["M"], Sl)
            kept = 0
            for _ in range(6):
                th = rng.uniform(-1.5, 1.5, Sl.shape[1])
                T = canonical_ref("FKinSpace", M=UR5["M"], Slist=Sl, thetalist=th)
                vals = _inputs(fn, {key: screws, "M": UR5["M"], "T": T,
                                    "thetalist0": th + rng.uniform(-0.1, 0.1, len(th)),
                                    "eomg": 1e-3, "ev": 1e-4})
                inputs = {k: input_json(k, v) for k, v in vals.items()}
                ref = call_ref(fn, inputs)
                if not ref["success"] or not ik_stable(fn, inputs, ref, check_rng):
                    S.drop(fn)
                    continue
                S.add(fn, f"{name}: rank-deficient Jacobian, guess within 0.1 rad",
                      ["edge", "singular"], inputs)
                kept += 1
                if kept == 2:
                    break


def gen_edges(S):
    gen_singular(S)
    gen_nonsymmetric(S)
    gen_norms(S)
    gen_large_angles(S)
    gen_log_edges(S)
    gen_nonfinite(S)
    gen_bounds(S)
    gen_near_prismatic(S)
    gen_ik_rank_deficient(S)
