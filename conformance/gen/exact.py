"""Exact values in mpmath (50 significant digits; 30 for the dynamics) from the
definitions of docs/SPEC.md §3, the float inputs taken as exact."""

import mpmath

from .common import mp
from .reference import SIGNATURES


def mpmat(a):
    return mpmath.matrix([[mpmath.mpf(float(v)) for v in row] for row in a])


def mp_tolist(m):
    return [[float(m[i, j]) for j in range(m.cols)] for i in range(m.rows)]


def mp_hat(w):
    return mpmath.matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def mp_near_zero(x):
    return abs(x) < mpmath.mpf("1e-6")


def mp_log3(R):
    """SPEC §3.4, in 50-digit arithmetic."""
    c = (R[0, 0] + R[1, 1] + R[2, 2] - 1) / 2
    c = min(max(c, mpmath.mpf(-1)), mpmath.mpf(1))
    w = [(R[2, 1] - R[1, 2]) / 2, (R[0, 2] - R[2, 0]) / 2, (R[1, 0] - R[0, 1]) / 2]
    s = mpmath.sqrt(sum(x * x for x in w))
    tiny = mpmath.mpf("1e-12")
    if s <= tiny and c < 0:
        # The chosen column of R + I divided by its own norm (SPEC §3.4): for an exact pi
        # rotation its norm is sqrt(2(1 + r_kk)); for R carrying rounding, or not a
        # rotation at all (SPEC §6 rule 5), only the column's own norm gives a unit axis.
        if not mp_near_zero(1 + R[2, 2]):
            omg = [R[0, 2], R[1, 2], 1 + R[2, 2]]
        elif not mp_near_zero(1 + R[1, 1]):
            omg = [R[0, 1], 1 + R[1, 1], R[2, 1]]
        else:
            omg = [1 + R[0, 0], R[1, 0], R[2, 0]]
        scale = 1 / mpmath.sqrt(sum(x * x for x in omg))
        return mp_hat([mp.pi * scale * x for x in omg])
    if s <= tiny:
        return (R - R.T) / 2
    theta = mpmath.atan2(s, c)
    if c < 0:
        B = (R + R.T) / 2 - c * mpmath.eye(3)
        k = max(range(3), key=lambda i: B[i, i])
        omg = [B[i, k] / mpmath.sqrt(B[k, k] * (1 - c)) for i in range(3)]
        if sum(o * x for o, x in zip(omg, w)) < 0:
            omg = [-o for o in omg]
        return mp_hat([theta * o for o in omg])
    return mp_hat([theta / s * x for x in w])


def mp_log6(T):
    """SPEC §3.5, in 50-digit arithmetic."""
    R = T[0:3, 0:3]
    p = T[0:3, 3]
    W = mp_log3(R)
    theta = mpmath.sqrt(W[2, 1] ** 2 + W[0, 2] ** 2 + W[1, 0] ** 2)
    out = mpmath.zeros(4, 4)
    if theta == 0:
        for i in range(3):
            out[i, 3] = p[i]
        return out
    coef = 1 / theta ** 2 - mpmath.cot(theta / 2) / (2 * theta)
    v = (mpmath.eye(3) - W / 2 + coef * W * W) * p
    for i in range(3):
        for j in range(3):
            out[i, j] = W[i, j]
        out[i, 3] = v[i]
    return out


def mp_exp3(W):
    theta = mpmath.sqrt(W[2, 1] ** 2 + W[0, 2] ** 2 + W[1, 0] ** 2)
    if theta == 0:
        return mpmath.eye(3) + W
    return mpmath.eye(3) + (mpmath.sin(theta) / theta) * W \
        + ((1 - mpmath.cos(theta)) / theta ** 2) * W * W


def mp_project_so3(A):
    """Nearest rotation (SPEC §3.6): U diag(1, 1, sign det(U Vᵀ)) Vᵀ."""
    U, S, V = mp.svd_r(A)
    order = sorted(range(3), key=lambda i: -S[i])
    U = mpmath.matrix([[U[r, i] for i in order] for r in range(3)])
    V = mpmath.matrix([[V[i, c] for c in range(3)] for i in order])
    d = mpmath.det(U * V)
    D = mpmath.diag([1, 1, 1 if d > 0 else -1])
    return U * D * V


# Transforms as (R, p) with R a list of rows; vectors lists of mpf. Plain lists: mpmath's
# matrix class is an order of magnitude slower for these tiny products.

def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _mv(R, x):
    return [R[0][0] * x[0] + R[0][1] * x[1] + R[0][2] * x[2],
            R[1][0] * x[0] + R[1][1] * x[1] + R[1][2] * x[2],
            R[2][0] * x[0] + R[2][1] * x[1] + R[2][2] * x[2]]


def _mtv(R, x):
    return [R[0][0] * x[0] + R[1][0] * x[1] + R[2][0] * x[2],
            R[0][1] * x[0] + R[1][1] * x[1] + R[2][1] * x[2],
            R[0][2] * x[0] + R[1][2] * x[1] + R[2][2] * x[2]]


def _mm(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _compose(T1, T2):
    (R1, p1), (R2, p2) = T1, T2
    q = _mv(R1, p2)
    return _mm(R1, R2), [q[0] + p1[0], q[1] + p1[1], q[2] + p1[2]]


def _inv(T):
    R, p = T
    Rt = [[R[j][i] for j in range(3)] for i in range(3)]
    q = _mv(Rt, p)
    return Rt, [-q[0], -q[1], -q[2]]


def _ad_T(T, V):
    """[Ad_T] V for V = [w; v]: [R w; p × R w + R v]."""
    R, p = T
    w = _mv(R, V[:3])
    v = _mv(R, V[3:])
    c = _cross(p, w)
    return w + [c[0] + v[0], c[1] + v[1], c[2] + v[2]]


def _ad_T_transpose(T, F):
    """[Ad_T]ᵀ F for F = [m; f]: [Rᵀ(m − p × f); Rᵀ f]."""
    R, p = T
    m, f = F[:3], F[3:]
    c = _cross(p, f)
    return _mtv(R, [m[0] - c[0], m[1] - c[1], m[2] - c[2]]) + _mtv(R, f)


def _ad_V(V, X):
    """[ad_V] X = [w × xw; v × xw + w × xv]."""
    a = _cross(V[:3], X[:3])
    b = _cross(V[3:], X[:3])
    c = _cross(V[:3], X[3:])
    return a + [b[0] + c[0], b[1] + c[1], b[2] + c[2]]


def _ad_V_transpose(V, P):
    """[ad_V]ᵀ P = [−w × m − v × f; −w × f] (P = [m; f])."""
    a = _cross(V[:3], P[:3])
    b = _cross(V[3:], P[3:])
    c = _cross(V[:3], P[3:])
    return [-a[0] - b[0], -a[1] - b[1], -a[2] - b[2], -c[0], -c[1], -c[2]]


def _exp6_list(S):
    """exp of the twist S (already times the joint value) as (R, p): Eq. 3.88, no cut-off."""
    w, v = S[:3], S[3:]
    th = mpmath.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
    if th == 0:
        return [[mpmath.mpf(i == j) for j in range(3)] for i in range(3)], list(v)
    W = [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]
    W2 = _mm(W, W)
    a = mpmath.sin(th) / th
    b = (1 - mpmath.cos(th)) / th ** 2
    c = (th - mpmath.sin(th)) / th ** 3
    R = [[(i == j) + a * W[i][j] + b * W2[i][j] for j in range(3)] for i in range(3)]
    G = [[(i == j) + b * W[i][j] + c * W2[i][j] for j in range(3)] for i in range(3)]
    return R, _mv(G, v)


def mp_rnea_chain(Mlist, Glist, Slist):
    """InverseDynamics (Eqs. 8.50-8.56) of one chain in 30-digit arithmetic with exact
    exponentials (the reference's MatrixExp6 returns I for joint values below 1e-6).
    Returns tau(thetalist, dthetalist, ddthetalist, g, Ftip)."""
    f = mpmath.mpf
    with mpmath.workdps(30):
        n = len(Glist)
        Ml = [([[f(M[i][j]) for j in range(3)] for i in range(3)], [f(M[i][3]) for i in range(3)])
              for M in Mlist]
        Gl = [[[f(x) for x in row] for row in G] for G in Glist]
        Minv = [_inv(M) for M in Ml]
        A = []
        Mi = ([[f(i == j) for j in range(3)] for i in range(3)], [f(0)] * 3)
        for i in range(n):
            Mi = _compose(Mi, Ml[i])
            A.append(_ad_T(_inv(Mi), [f(Slist[r][i]) for r in range(6)]))

    def tau(th, dth, ddth, g, Ftip):
        with mpmath.workdps(30):
            T = [None] * n + [Minv[n]]
            V = [[f(0)] * 6]
            Vd = [[f(0)] * 3 + [-f(g[0]), -f(g[1]), -f(g[2])]]
            for i in range(n):
                Ai = A[i]
                t, dt_, ddt = f(th[i]), f(dth[i]), f(ddth[i])
                T[i] = _compose(_exp6_list([-x * t for x in Ai]), Minv[i])
                Vi = _ad_T(T[i], V[i])
                Vi = [Vi[k] + Ai[k] * dt_ for k in range(6)]
                V.append(Vi)
                a = _ad_T(T[i], Vd[i])
                b = _ad_V(Vi, Ai)
                Vd.append([a[k] + Ai[k] * ddt + b[k] * dt_ for k in range(6)])
            F = [f(x) for x in Ftip]
            out = [0.0] * n
            for i in range(n - 1, -1, -1):
                a = _ad_T_transpose(T[i + 1], F)
                GVd = [sum(Gl[i][r][k] * Vd[i + 1][k] for k in range(6)) for r in range(6)]
                GV = [sum(Gl[i][r][k] * V[i + 1][k] for k in range(6)) for r in range(6)]
                c = _ad_V_transpose(V[i + 1], GV)
                F = [a[k] + GVd[k] - c[k] for k in range(6)]
                out[i] = float(sum(F[k] * A[i][k] for k in range(6)))
            return out
    return tau


def _mp_rt(m):
    """A 4×4 nested list → (R, p) of mpf."""
    f = mpmath.mpf
    return [[f(m[i][j]) for j in range(3)] for i in range(3)], [f(m[i][3]) for i in range(3)]


def _rt_list(T):
    R, p = T
    return [[float(R[i][j]) for j in range(3)] + [float(p[i])] for i in range(3)] \
        + [[0.0, 0.0, 0.0, 1.0]]


def _mp_time_scaling(Tf, N, method, i):
    tau = mpmath.mpf(Tf) / (N - 1) * i / mpmath.mpf(Tf)
    if method == 3:
        return 3 * tau ** 2 - 2 * tau ** 3
    return 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5


def mp_se3_trajectory(fn, Xstart, Xend, Tf, N, method):
    """ScrewTrajectory / CartesianTrajectory with the SPEC §3.4-3.5 logarithms and exact
    exponentials, in 50-digit arithmetic."""
    Xs, Xe = _mp_rt(Xstart), _mp_rt(Xend)
    frames = []
    if fn == "ScrewTrajectory":
        rel = _compose(_inv(Xs), Xe)
        T = mpmath.eye(4)
        for i in range(3):
            for j in range(3):
                T[i, j] = rel[0][i][j]
            T[i, 3] = rel[1][i]
        L = mp_log6(T)
        twist = [L[2, 1], L[0, 2], L[1, 0], L[0, 3], L[1, 3], L[2, 3]]
        for i in range(N):
            s = _mp_time_scaling(Tf, N, method, i)
            frames.append(_rt_list(_compose(Xs, _exp6_list([x * s for x in twist]))))
    else:
        (Rs, ps), (Re, pe) = Xs, Xe
        Rrel = mpmath.matrix(_mm([[Rs[j][i] for j in range(3)] for i in range(3)], Re))
        W = mp_log3(Rrel)
        w = [W[2, 1], W[0, 2], W[1, 0]]
        for i in range(N):
            s = _mp_time_scaling(Tf, N, method, i)
            E, _ = _exp6_list([x * s for x in w] + [0, 0, 0])
            frames.append(_rt_list((_mm(Rs, E), [s * pe[k] + (1 - s) * ps[k] for k in range(3)])))
    return frames


def exact(fn, inputs):
    """The exact value per SPEC §3 for the functions that have one, else None."""
    if fn == "MatrixLog3":
        return {"result": mp_tolist(mp_log3(mpmat(inputs["R"])))}
    if fn == "MatrixLog6":
        return {"result": mp_tolist(mp_log6(mpmat(inputs["T"])))}
    if fn == "Normalize":
        v = [mpmath.mpf(x) for x in inputs["V"]]
        n = mpmath.sqrt(sum(x * x for x in v))
        return {"result": [float(x) if n == 0 else float(x / n) for x in v]}
    if fn == "AxisAng3":
        v = [mpmath.mpf(x) for x in inputs["expc3"]]
        n = mpmath.sqrt(sum(x * x for x in v))
        return {"omghat": [float(x) if n == 0 else float(x / n) for x in v],
                "theta": float(n)}
    if fn == "AxisAng6":
        v = [mpmath.mpf(x) for x in inputs["expc6"]]
        th = mpmath.sqrt(sum(x * x for x in v[:3]))
        if mp_near_zero(th):
            th = mpmath.sqrt(sum(x * x for x in v[3:]))
        return {"S": [0.0 if th == 0 else float(x / th) for x in v], "theta": float(th)}
    if fn == "InverseDynamics":
        tau = mp_rnea_chain(inputs["Mlist"], inputs["Glist"], inputs["Slist"])
        return {"result": tau(inputs["thetalist"], inputs["dthetalist"], inputs["ddthetalist"],
                              inputs["g"], inputs["Ftip"])}
    if fn == "InverseDynamicsTrajectory":
        tau = mp_rnea_chain(inputs["Mlist"], inputs["Glist"], inputs["Slist"])
        rows = zip(inputs["thetamat"], inputs["dthetamat"], inputs["ddthetamat"],
                   inputs["Ftipmat"])
        return {"result": [tau(t, d, dd, inputs["g"], F) for t, d, dd, F in rows]}
    if fn in ("ScrewTrajectory", "CartesianTrajectory"):
        return {"result": mp_se3_trajectory(fn, *(inputs[k] for k in SIGNATURES[fn]))}
    if fn == "ProjectToSO3":
        return {"result": mp_tolist(mp_project_so3(mpmat(inputs["mat"])))}
    if fn == "ProjectToSE3":
        m = inputs["mat"]
        R = mp_tolist(mp_project_so3(mpmat([row[:3] for row in m[:3]])))
        return {"result": [R[i] + [float(m[i][3])] for i in range(3)] + [[0.0, 0.0, 0.0, 1.0]]}
    return None
