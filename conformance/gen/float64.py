"""A second, independent float64 implementation of the kinematics and dynamics (SPEC §3
formulas: atan2 logarithm, series near zero, Rodrigues without the NearZero cut-off, RNEA
with a linear solve). It guards ordinary cases against the reference's cut-offs and decides
whether an iterative case (IK, the two simulators) is stable enough to keep."""

import math

import numpy as np

from .common import STABILITY
from .inputs import hat
from .jsonio import jsonable, max_diff


def independent(fn, inputs):
    """The float64 re-implementation's value for the kinematics/dynamics functions (None
    for the others): a guard against cases where the reference's cut-offs are amplified."""
    if fn not in INDEPENDENT:
        return None
    a = {k: (np.array(v, float) if isinstance(v, list) else v) for k, v in inputs.items()}
    if any(isinstance(v, np.ndarray) and v.size == 0 for v in a.values()):
        return None
    z3, z6 = np.zeros(3), np.zeros(6)
    if fn in ("FKinSpace", "FKinBody"):
        key = "Slist" if fn == "FKinSpace" else "Blist"
        out = _fk(fn == "FKinSpace", a["M"], a[key].reshape(6, -1), a["thetalist"])
    elif fn in ("JacobianSpace", "JacobianBody"):
        key = "Slist" if fn == "JacobianSpace" else "Blist"
        out = _jac(fn == "JacobianSpace", a[key].reshape(6, -1), a["thetalist"])
    else:
        th, Ml, Gl, Sl = a["thetalist"], a["Mlist"], a["Glist"], a["Slist"]
        z = np.zeros(len(th))
        if fn == "MassMatrix":
            out = np.column_stack([_rnea(th, z, np.eye(len(th))[i], z3, z6, Ml, Gl, Sl)
                                   for i in range(len(th))])
        elif fn == "VelQuadraticForces":
            out = _rnea(th, a["dthetalist"], z, z3, z6, Ml, Gl, Sl)
        elif fn == "GravityForces":
            out = _rnea(th, z, z, a["g"], z6, Ml, Gl, Sl)
        elif fn == "EndEffectorForces":
            out = _rnea(th, z, z, z3, a["Ftip"], Ml, Gl, Sl)
        elif fn == "ForwardDynamics":
            out = _fd(th, a["dthetalist"], a["taulist"], a["g"], a["Ftip"], Ml, Gl, Sl)
        else:  # ComputedTorque
            n = len(th)
            Mm = np.column_stack([_rnea(th, z, np.eye(n)[i], z3, z6, Ml, Gl, Sl)
                                  for i in range(n)])
            e = a["thetalistd"] - th
            out = Mm @ (a["Kp"] * e + a["Ki"] * (a["eint"] + e)
                        + a["Kd"] * (a["dthetalistd"] - a["dthetalist"])) \
                + _rnea(th, a["dthetalist"], a["ddthetalistd"], a["g"], z6, Ml, Gl, Sl)
    return {"result": jsonable(out)}


INDEPENDENT = {"FKinSpace", "FKinBody", "JacobianSpace", "JacobianBody", "MassMatrix",
               "VelQuadraticForces", "GravityForces", "EndEffectorForces", "ForwardDynamics",
               "ComputedTorque"}


# A second, independent float64 implementation (SPEC §3 formulas: atan2 logarithm, series
# near zero, Rodrigues without the NearZero cut-off, RNEA with a linear solve) used only to
# test that iterative cases do not hinge on the reference's rounding.

def _vee(W):
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


def _exp3(w):
    th = math.sqrt(w @ w)
    W = hat(w)
    if th < 1e-4:
        a = 1 - th * th / 6 + th ** 4 / 120
        b = 0.5 - th * th / 24 + th ** 4 / 720
    else:
        a = math.sin(th) / th
        b = (1 - math.cos(th)) / (th * th)
    return np.eye(3) + a * W + b * (W @ W)


def _exp6(S):
    """exp of the twist S = [w; v] (already multiplied by the joint value)."""
    w, v = S[:3], S[3:]
    th = math.sqrt(w @ w)
    W = hat(w)
    if th < 1e-4:
        b = 0.5 - th * th / 24 + th ** 4 / 720
        c = 1.0 / 6 - th * th / 120 + th ** 4 / 5040
    else:
        b = (1 - math.cos(th)) / (th * th)
        c = (th - math.sin(th)) / th ** 3
    T = np.eye(4)
    T[:3, :3] = _exp3(w)
    T[:3, 3] = (np.eye(3) + b * W + c * (W @ W)) @ v
    return T


def _tinv(T):
    R, p = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ p
    return out


def _adj(T):
    R, p = T[:3, :3], T[:3, 3]
    A = np.zeros((6, 6))
    A[:3, :3] = R
    A[3:, 3:] = R
    A[3:, :3] = hat(p) @ R
    return A


def _ad(V):
    A = np.zeros((6, 6))
    W = hat(V[:3])
    A[:3, :3] = W
    A[3:, 3:] = W
    A[3:, :3] = hat(V[3:])
    return A


def _log3(R):
    c = min(max((np.trace(R) - 1) / 2, -1.0), 1.0)
    w = _vee(R - R.T) / 2
    s = math.sqrt(w @ w)
    if s <= 1e-12 and c < 0:
        for k in (2, 1, 0):
            if abs(1 + R[k, k]) >= 1e-6 or k == 0:
                col = R[:, k].copy()
                col[k] += 1
                return hat(math.pi * col / math.sqrt(col @ col))
    if s <= 1e-12:
        return (R - R.T) / 2
    th = math.atan2(s, c)
    if c < 0:
        B = (R + R.T) / 2 - c * np.eye(3)
        k = int(np.argmax(np.diag(B)))
        om = B[:, k] / math.sqrt(B[k, k] * (1 - c))
        if om @ w < 0:
            om = -om
        return hat(th * om)
    return hat(th / s * w)


def _log6(T):
    W = _log3(T[:3, :3])
    th = math.sqrt(_vee(W) @ _vee(W))
    out = np.zeros((4, 4))
    out[:3, :3] = W
    if th == 0:
        out[:3, 3] = T[:3, 3]
        return out
    if th < 1e-3:
        coef = 1.0 / 12 + th * th / 720 + th ** 4 / 30240
    else:
        coef = 1 / (th * th) - 1 / math.tan(th / 2) / (2 * th)
    out[:3, 3] = (np.eye(3) - W / 2 + coef * (W @ W)) @ T[:3, 3]
    return out


def _fk(space, M, screws, th):
    T = np.eye(4)
    for i in range(len(th)):
        T = T @ _exp6(screws[:, i] * th[i])
    return T @ M if space else M @ T


def _jac(space, screws, th):
    n = len(th)
    J = screws.astype(float).copy()
    T = np.eye(4)
    if space:
        for i in range(1, n):
            T = T @ _exp6(screws[:, i - 1] * th[i - 1])
            J[:, i] = _adj(T) @ screws[:, i]
    else:
        for i in range(n - 2, -1, -1):
            T = T @ _exp6(-screws[:, i + 1] * th[i + 1])
            J[:, i] = _adj(T) @ screws[:, i]
    return J


def ik_run(space, screws, M, T, th0, eomg, ev, variant=None):
    """The Newton iteration of IKinBody/IKinSpace in the independent implementation, with
    numpy's pinv or (variant "lstsq") LAPACK's gelsd least-squares solver."""
    def step(J, V):
        if variant == "lstsq":
            return np.linalg.lstsq(J, V, rcond=1e-15)[0]
        return np.linalg.pinv(J) @ V

    def twist(th):
        Tsb = _fk(space, M, screws, th)
        Vb = _log6(_tinv(Tsb) @ T)
        Vb = np.r_[_vee(Vb[:3, :3]), Vb[:3, 3]]
        return _adj(Tsb) @ Vb if space else Vb

    th = np.array(th0, float).copy()
    V = twist(th)
    err = np.linalg.norm(V[:3]) > eomg or np.linalg.norm(V[3:]) > ev
    i = 0
    while err and i < 20:
        th = th + step(_jac(space, screws, th), V)
        i += 1
        V = twist(th)
        err = np.linalg.norm(V[:3]) > eomg or np.linalg.norm(V[3:]) > ev
    return th, not err


def ik_stable(fn, inputs, expected, rng):
    space = fn == "IKinSpace"
    key = "Slist" if space else "Blist"
    args = [np.array(inputs[key], float).reshape(6, -1), np.array(inputs["M"]),
            np.array(inputs["T"]), np.array(inputs["thetalist0"], float), inputs["eomg"],
            inputs["ev"]]
    runs = [ik_run(space, *args), ik_run(space, *args, variant="lstsq")]
    for _ in range(2):
        a = list(args)
        a[3] = args[3] + rng.uniform(-1e-12, 1e-12, len(args[3]))
        runs.append(ik_run(space, *a))
    for th2, ok2 in runs:
        if ok2 != expected["success"] or max_diff(th2.tolist(), expected["thetalist"]) >= STABILITY:
            return False
    return True


def _rnea(th, dth, ddth, g, Ftip, Mlist, Glist, Slist):
    n = len(th)
    Mi = np.eye(4)
    A = np.zeros((6, n))
    AdT = [None] * (n + 1)
    V = np.zeros((6, n + 1))
    Vd = np.zeros((6, n + 1))
    Vd[3:, 0] = -np.asarray(g)
    AdT[n] = _adj(_tinv(Mlist[n]))
    for i in range(n):
        Mi = Mi @ Mlist[i]
        A[:, i] = _adj(_tinv(Mi)) @ Slist[:, i]
        AdT[i] = _adj(_exp6(-A[:, i] * th[i]) @ _tinv(Mlist[i]))
        V[:, i + 1] = AdT[i] @ V[:, i] + A[:, i] * dth[i]
        Vd[:, i + 1] = AdT[i] @ Vd[:, i] + A[:, i] * ddth[i] + _ad(V[:, i + 1]) @ A[:, i] * dth[i]
    F = np.asarray(Ftip, float)
    tau = np.zeros(n)
    for i in range(n - 1, -1, -1):
        F = AdT[i + 1].T @ F + Glist[i] @ Vd[:, i + 1] \
            - _ad(V[:, i + 1]).T @ (Glist[i] @ V[:, i + 1])
        tau[i] = F @ A[:, i]
    return tau


def _fd(th, dth, tau, g, Ftip, Mlist, Glist, Slist):
    n = len(th)
    z = np.zeros(n)
    Mm = np.column_stack([_rnea(th, z, np.eye(n)[i], np.zeros(3), np.zeros(6), Mlist, Glist,
                                Slist) for i in range(n)])
    bias = _rnea(th, dth, z, g, Ftip, Mlist, Glist, Slist)
    return np.linalg.solve(Mm, tau - bias)


def fast_fdtraj(thetalist, dthetalist, taumat, g, Ftipmat, Mlist, Glist, Slist, dt, intRes):
    th, dth = np.array(thetalist, float), np.array(dthetalist, float)
    N = len(taumat)
    thetamat, dthetamat = [th.copy()], [dth.copy()]
    for i in range(N - 1):
        for _ in range(intRes):
            dd = _fd(th, dth, taumat[i], g, Ftipmat[i], Mlist, Glist, Slist)
            th, dth = th + dt / intRes * dth, dth + dt / intRes * dd
        thetamat.append(th.copy())
        dthetamat.append(dth.copy())
    return {"thetamat": np.array(thetamat).tolist(), "dthetamat": np.array(dthetamat).tolist()}


def fast_simulate(thetalist, dthetalist, g, Ftipmat, Mlist, Glist, Slist, thetamatd,
                  dthetamatd, ddthetamatd, gtilde, Mtildelist, Gtildelist, Kp, Ki, Kd, dt,
                  intRes):
    th, dth = np.array(thetalist, float), np.array(dthetalist, float)
    n = len(th)
    eint = np.zeros(n)
    taus, thetas = [], []
    z = np.zeros(n)
    for i in range(len(thetamatd)):
        e = thetamatd[i] - th
        Mm = np.column_stack([_rnea(th, z, np.eye(n)[k], np.zeros(3), np.zeros(6), Mtildelist,
                                    Gtildelist, Slist) for k in range(n)])
        tau = Mm @ (Kp * e + Ki * (eint + e) + Kd * (dthetamatd[i] - dth)) \
            + _rnea(th, dth, ddthetamatd[i], gtilde, np.zeros(6), Mtildelist, Gtildelist, Slist)
        for _ in range(intRes):
            dd = _fd(th, dth, tau, g, Ftipmat[i], Mlist, Glist, Slist)
            th, dth = th + dt / intRes * dth, dth + dt / intRes * dd
        taus.append(tau)
        thetas.append(th.copy())
        eint = eint + dt * (thetamatd[i] - th)
    return {"taumat": np.array(taus).tolist(), "thetamat": np.array(thetas).tolist()}


def fdt_stable(fn, inputs, expected, rng):
    """The independent implementation, started 1e-12 away: outputs must move < 1e-9."""
    args = {k: (np.array(v, float) if isinstance(v, list) else v) for k, v in inputs.items()}
    args["thetalist"] = args["thetalist"] + rng.uniform(-1e-12, 1e-12, len(args["thetalist"]))
    fast = fast_fdtraj if fn == "ForwardDynamicsTrajectory" else fast_simulate
    return max_diff(fast(**args), expected) < STABILITY


SINGULAR_RTOL = 64 * np.finfo(float).eps


def aba_pivots(th, Mlist, Glist, Slist):
    """The articulated-body pass's pivots, leaf first: a list of (i, Dᵢ, 64ε·max|Iᴬᵢ|·‖Aᵢ‖₁²)
    for the joints down to the first singular one (docs/SPEC.md §2: the mass matrix is
    singular when some Dᵢ = Aᵢᵀ Iᴬᵢ Aᵢ is at or below its threshold). Uses the symmetric part
    of each spatial inertia (SPEC §6 rule 2)."""
    th = np.asarray(th, float)
    Mlist = [np.asarray(M, float) for M in Mlist]
    Slist = np.asarray(Slist, float).reshape(6, -1)
    n = len(th)
    Mi = np.eye(4)
    A, X = [], []  # X[i] = [Ad_{T_{i,i-1}}]: twists of frame i-1 into frame i
    for i in range(n):
        Mi = Mi @ Mlist[i]
        A.append(_adj(_tinv(Mi)) @ Slist[:, i])
        X.append(_adj(_exp6(-A[i] * th[i]) @ _tinv(Mlist[i])))
    out = []
    child = None  # the child's articulated inertia with its joint's direction removed
    for i in range(n - 1, -1, -1):
        G = np.asarray(Glist[i], float)
        IA = (G + G.T) / 2
        if child is not None:
            IA = IA + X[i + 1].T @ child @ X[i + 1]
        U = IA @ A[i]
        D = float(A[i] @ U)
        thr = SINGULAR_RTOL * float(np.abs(IA).max()) * float(np.abs(A[i]).sum()) ** 2
        out.append((i, D, thr))
        if not D > thr:
            break
        child = IA - np.outer(U, U) / D
    return out


def aba_singular(th, Mlist, Glist, Slist):
    """True if the articulated-body pass meets a pivot at or below its threshold."""
    return any(not D > thr for _, D, thr in aba_pivots(th, Mlist, Glist, Slist))
