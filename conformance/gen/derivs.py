"""Fixtures of five functions the reference does not have: the analytic derivatives of the
dynamics and the time derivatives of the Jacobians (docs/SPEC.md §4, "Oracle fixtures").

* ``InverseDynamicsDerivatives(thetalist, dthetalist, ddthetalist, g, Ftip, Mlist, Glist,
  Slist)`` → ``dtau_dtheta``, ``dtau_ddtheta``;
* ``ForwardDynamicsDerivatives(thetalist, dthetalist, taulist, g, Ftip, Mlist, Glist,
  Slist)`` → ``dddtheta_dtheta``, ``dddtheta_ddtheta``, ``dddtheta_dtau`` (= M(θ)⁻¹);
* ``EulerStepDerivatives(..., dt)`` → ``A`` (2n×2n), ``B`` (2n×n), the Jacobians of
  x⁺ = (θ + dt·θ̇, θ̇ + dt·ForwardDynamics(θ, θ̇, τ, …)) w.r.t. x = (θ, θ̇) and τ;
* ``JacobianSpaceDot(Slist, thetalist, dthetalist)``, ``JacobianBodyDot(Blist, thetalist,
  dthetalist)`` → ``result``: d/dt J(θ + t·θ̇) at t = 0.

The oracle (the files' ``"oracle": "mpmath_central_difference"``): the reference's own
formulas transcribed into mpmath at 50 significant digits — InverseDynamics (the RNEA,
Eqs. 8.50–8.56), ForwardDynamics as the solve M(θ) θ̈ = τ − c − g − JᵀF with M(θ) from
unit accelerations, JacobianSpace/JacobianBody, MatrixExp6 without the reference's 1e-6
cut-off (SPEC §3.3) — and central differences with the step 1e-20 (truncation error
≈ 1e-40, rounding ≈ 1e-30), each value rounded to double. dddtheta_dtau is M(θ)⁻¹ itself
and A, B are assembled exactly from the forward-dynamics derivatives. The symmetric part
of each Glist matrix is used (SPEC §6 rule 2; every Glist written here is symmetric).

Everything here is deterministic and free of BLAS and libm: mpmath for the values, inputs
from numpy Generators seeded by name and products through ``inputs.mm`` (math.fsum).
"""

import json
import math
import zlib

import mpmath
import numpy as np

from .common import GenerationError
from .exact import _ad_T, _ad_V, _ad_V_transpose, _ad_T_transpose, _compose, _exp6_list, _inv
from .edges import one_joint, two_joint
from .float64 import aba_singular
from .inputs import DOC3, DOCJ, mm, rot, unit
from .jsonio import encode_nonfinite

ORACLE = "mpmath_central_difference"
TOL = {"abs": 1e-9, "rel": 1e-9}
EPS = 2.0 ** -52
STEP = mpmath.mpf("1e-20")

FUNCTIONS = ["InverseDynamicsDerivatives", "ForwardDynamicsDerivatives",
             "EulerStepDerivatives", "JacobianSpaceDot", "JacobianBodyDot"]
SIGNATURES = {
    "InverseDynamicsDerivatives": ["thetalist", "dthetalist", "ddthetalist", "g", "Ftip",
                                   "Mlist", "Glist", "Slist"],
    "ForwardDynamicsDerivatives": ["thetalist", "dthetalist", "taulist", "g", "Ftip",
                                   "Mlist", "Glist", "Slist"],
    "EulerStepDerivatives": ["thetalist", "dthetalist", "taulist", "g", "Ftip", "Mlist",
                             "Glist", "Slist", "dt"],
    "JacobianSpaceDot": ["Slist", "thetalist", "dthetalist"],
    "JacobianBodyDot": ["Blist", "thetalist", "dthetalist"],
}
OUTPUT_KEYS = {
    "InverseDynamicsDerivatives": ("dtau_dtheta", "dtau_ddtheta"),
    "ForwardDynamicsDerivatives": ("dddtheta_dtheta", "dddtheta_ddtheta", "dddtheta_dtau"),
    "EulerStepDerivatives": ("A", "B"),
    "JacobianSpaceDot": ("result",),
    "JacobianBodyDot": ("result",),
}
NOTES = {
    "oracle": "a function the reference does not have: expected is the mpmath oracle "
              "(50 digits) of conformance/gen/derivs.py, central differences (step 1e-20) "
              "of the reference's own formulas transcribed into mpmath, without the "
              "reference's 1e-6 cut-off in MatrixExp6",
    "singular": "a mass matrix that is not positive definite (docs/SPEC.md §2)",
    "error": "bad input: the case names the error category instead of an expected value",
    "tiny_angle": "joint values of 1e-9 (the exponentials' series, SPEC §3.3)",
}

f = mpmath.mpf


# --------------------------------------------------------------------------------------
# The oracle
# --------------------------------------------------------------------------------------

def _mpv(v):
    return [f(float(x)) for x in v]


class Chain:
    """One chain (Mlist, Glist, Slist) in 50-digit arithmetic: the reference's
    InverseDynamics and ForwardDynamics, and their central differences."""

    def __init__(self, Mlist, Glist, Slist):
        self.n = n = len(Glist)
        Ml = [([[f(float(M[i][j])) for j in range(3)] for i in range(3)],
               [f(float(M[i][3])) for i in range(3)]) for M in Mlist]
        self.G = [[[(f(float(G[r][k])) + f(float(G[k][r]))) / 2 for k in range(6)]
                   for r in range(6)] for G in Glist]
        self.Minv = [_inv(M) for M in Ml]
        self.A = []
        Mi = ([[f(i == j) for j in range(3)] for i in range(3)], [f(0)] * 3)
        for i in range(n):
            Mi = _compose(Mi, Ml[i])
            self.A.append(_ad_T(_inv(Mi), [f(float(Slist[r][i])) for r in range(6)]))

    def rnea(self, th, dth, ddth, g, F):
        """τ (mpf) of the RNEA, Eqs. 8.50–8.56, exact exponentials."""
        n, A, G = self.n, self.A, self.G
        T = [None] * n + [self.Minv[n]]
        V = [[f(0)] * 6]
        Vd = [[f(0)] * 3 + [-g[0], -g[1], -g[2]]]
        for i in range(n):
            Ai = A[i]
            T[i] = _compose(_exp6_list([-x * th[i] for x in Ai]), self.Minv[i])
            Vi = _ad_T(T[i], V[i])
            Vi = [Vi[k] + Ai[k] * dth[i] for k in range(6)]
            V.append(Vi)
            a = _ad_T(T[i], Vd[i])
            b = _ad_V(Vi, Ai)
            Vd.append([a[k] + Ai[k] * ddth[i] + b[k] * dth[i] for k in range(6)])
        out = [f(0)] * n
        Fi = list(F)
        for i in range(n - 1, -1, -1):
            a = _ad_T_transpose(T[i + 1], Fi)
            GVd = [sum(G[i][r][k] * Vd[i + 1][k] for k in range(6)) for r in range(6)]
            GV = [sum(G[i][r][k] * V[i + 1][k] for k in range(6)) for r in range(6)]
            c = _ad_V_transpose(V[i + 1], GV)
            Fi = [a[k] + GVd[k] - c[k] for k in range(6)]
            out[i] = sum(Fi[k] * A[i][k] for k in range(6))
        return out

    def mass(self, th):
        n = self.n
        zero, z3, z6 = [f(0)] * n, [f(0)] * 3, [f(0)] * 6
        M = mpmath.zeros(n, n)
        for k in range(n):
            col = self.rnea(th, zero, [f(int(i == k)) for i in range(n)], z3, z6)
            for i in range(n):
                M[i, k] = col[i]
        return (M + M.T) / 2

    def forward(self, th, dth, tau, g, F, M=None):
        n = self.n
        M = self.mass(th) if M is None else M
        b = self.rnea(th, dth, [f(0)] * n, g, F)
        rhs = mpmath.matrix([tau[i] - b[i] for i in range(n)])
        x = mpmath.lu_solve(M, rhs)
        return [x[i] for i in range(n)]

    def id_derivs(self, th, dth, ddth, g, F):
        n = self.n
        dq = [[None] * n for _ in range(n)]
        dv = [[None] * n for _ in range(n)]
        for k in range(n):
            p = _shift(th, k, STEP)
            m = _shift(th, k, -STEP)
            tp, tm = self.rnea(p, dth, ddth, g, F), self.rnea(m, dth, ddth, g, F)
            for i in range(n):
                dq[i][k] = (tp[i] - tm[i]) / (2 * STEP)
            tp = self.rnea(th, _shift(dth, k, STEP), ddth, g, F)
            tm = self.rnea(th, _shift(dth, k, -STEP), ddth, g, F)
            for i in range(n):
                dv[i][k] = (tp[i] - tm[i]) / (2 * STEP)
        return dq, dv

    def fd_derivs(self, th, dth, tau, g, F):
        """(∂θ̈/∂θ, ∂θ̈/∂θ̇, M⁻¹, M) in mpf."""
        n = self.n
        M = self.mass(th)
        dq = [[None] * n for _ in range(n)]
        dv = [[None] * n for _ in range(n)]
        for k in range(n):
            ap = self.forward(_shift(th, k, STEP), dth, tau, g, F)
            am = self.forward(_shift(th, k, -STEP), dth, tau, g, F)
            for i in range(n):
                dq[i][k] = (ap[i] - am[i]) / (2 * STEP)
            ap = self.forward(th, _shift(dth, k, STEP), tau, g, F, M)
            am = self.forward(th, _shift(dth, k, -STEP), tau, g, F, M)
            for i in range(n):
                dv[i][k] = (ap[i] - am[i]) / (2 * STEP)
        Minv = M ** -1 if n else mpmath.zeros(0, 0)
        return dq, dv, [[Minv[i, j] for j in range(n)] for i in range(n)], M


def _shift(v, k, h):
    out = list(v)
    out[k] = out[k] + h
    return out


def _fl(m):
    return [[float(x) for x in row] for row in m]


def jacobian_space(S, th):
    """JacobianSpace: column i = Ad_{e^[S1]θ1 ⋯ e^[S(i-1)]θ(i-1)} S_i (mpf)."""
    n = len(th)
    cols = []
    T = ([[f(i == j) for j in range(3)] for i in range(3)], [f(0)] * 3)
    for i in range(n):
        Si = [S[r][i] for r in range(6)]
        cols.append(_ad_T(T, Si))
        T = _compose(T, _exp6_list([x * th[i] for x in Si]))
    return cols


def jacobian_body(B, th):
    """JacobianBody: column i = Ad_{e^-[Bn]θn ⋯ e^-[B(i+1)]θ(i+1)} B_i (mpf)."""
    n = len(th)
    cols = [None] * n
    T = ([[f(i == j) for j in range(3)] for i in range(3)], [f(0)] * 3)
    for i in range(n - 1, -1, -1):
        Bi = [B[r][i] for r in range(6)]
        cols[i] = _ad_T(T, Bi)
        T = _compose(T, _exp6_list([-x * th[i] for x in Bi]))
    return cols


def jacobian_dot(fn, screws, th, dth):
    """d/dt J(θ + t·θ̇) at t = 0, one central difference along θ̇ (6×n floats)."""
    S = [_mpv(row) for row in screws]
    th, dth = _mpv(th), _mpv(dth)
    jac = jacobian_space if fn == "JacobianSpaceDot" else jacobian_body
    p = jac(S, [t + STEP * d for t, d in zip(th, dth)])
    m = jac(S, [t - STEP * d for t, d in zip(th, dth)])
    n = len(th)
    return [[float((p[i][r] - m[i][r]) / (2 * STEP)) for i in range(n)] for r in range(6)]


def oracle(fn, inputs):
    """The expected outputs (floats, as nested lists) and, for the dynamics, the 1-norm
    condition number of M(θ) (None for the Jacobians and for n = 0)."""
    if fn in ("JacobianSpaceDot", "JacobianBodyDot"):
        key = "Slist" if fn == "JacobianSpaceDot" else "Blist"
        return {"result": jacobian_dot(fn, inputs[key], inputs["thetalist"],
                                       inputs["dthetalist"])}, None
    ch = Chain(inputs["Mlist"], inputs["Glist"], inputs["Slist"])
    th, dth, g, F = (_mpv(inputs[k]) for k in ("thetalist", "dthetalist", "g", "Ftip"))
    n = ch.n
    if fn == "InverseDynamicsDerivatives":
        dq, dv = ch.id_derivs(th, dth, _mpv(inputs["ddthetalist"]), g, F)
        return {"dtau_dtheta": _fl(dq), "dtau_ddtheta": _fl(dv)}, None
    key = json.dumps([inputs[k] for k in ("thetalist", "dthetalist", "taulist", "g", "Ftip",
                                           "Mlist", "Glist", "Slist")])
    if key not in _FD_CACHE:
        _FD_CACHE[key] = ch.fd_derivs(th, dth, _mpv(inputs["taulist"]), g, F)
    dq, dv, Minv, M = _FD_CACHE[key]
    cond = None if n == 0 else float(_norm1(M) * _norm1(mpmath.matrix(Minv)))
    if fn == "ForwardDynamicsDerivatives":
        return {"dddtheta_dtheta": _fl(dq), "dddtheta_ddtheta": _fl(dv),
                "dddtheta_dtau": _fl(Minv)}, cond
    dt = f(float(inputs["dt"]))
    A = [[f(0)] * (2 * n) for _ in range(2 * n)]
    B = [[f(0)] * n for _ in range(2 * n)]
    for i in range(n):
        A[i][i] = f(1)
        A[i][n + i] = dt
        for k in range(n):
            A[n + i][k] = dt * dq[i][k]
            A[n + i][n + k] = dt * dv[i][k] + (1 if i == k else 0)
            B[n + i][k] = dt * Minv[i][k]
    return {"A": _fl(A), "B": _fl(B)}, cond


# ForwardDynamicsDerivatives and EulerStepDerivatives share their states (the same random
# draws), so each forward-dynamics derivative is computed once.
_FD_CACHE = {}


def _norm1(M):
    return max(sum(abs(M[i, j]) for i in range(M.rows)) for j in range(M.cols))


# --------------------------------------------------------------------------------------
# Inputs
# --------------------------------------------------------------------------------------

def rng_of(fn, what):
    return np.random.default_rng(zlib.crc32(f"derivs:{what}:{fn}".encode()))


def _adjoint(T):
    R, p = np.asarray(T, float)[:3, :3], np.asarray(T, float)[:3, 3]
    P = np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])
    out = np.zeros((6, 6))
    out[:3, :3] = R
    out[3:, 3:] = R
    out[3:, :3] = mm(P, R)
    return out


def _symmetric(G):
    G = np.asarray(G, float)
    return (G + G.T) / 2.0


def rigid_inertia(rng, near_singular=None):
    """A rigid body's spatial inertia about a frame off its centre of mass (Eq. 8.32 moved
    by Ad_{T_cb}ᵀ G_c Ad_{T_cb}): symmetric positive definite, not block diagonal."""
    Rb = rot(unit(rng), rng.uniform(0.0, math.pi))
    d = rng.uniform(0.01, 0.3, 3)
    if near_singular is not None:
        d[2] = near_singular
    Ic = _symmetric(mm(Rb, np.diag(d), Rb.T))
    m = rng.uniform(0.5, 6.0)
    Gc = np.zeros((6, 6))
    Gc[:3, :3] = Ic
    Gc[3:, 3:] = m * np.eye(3)
    T = np.eye(4)
    T[:3, :3] = rot(unit(rng), rng.uniform(0.0, math.pi))
    T[:3, 3] = rng.uniform(-0.3, 0.3, 3)
    Ad = _adjoint(T)
    return _symmetric(mm(Ad.T, Gc, Ad))


def general_inertia(rng):
    """A general symmetric positive-definite 6×6 (L Lᵀ + δI): no rigid-body structure."""
    L = rng.uniform(-1.0, 1.0, (6, 6))
    return _symmetric(mm(L, L.T) + np.diag(rng.uniform(0.05, 0.5, 6)))


def rand_chain(rng, n, prismatic=0.25, general=0.3):
    """A random MR chain: unit-axis revolute and prismatic screws through random points,
    random link frames, rigid-body or general SPD inertias, a tilted gravity."""
    Mlist = []
    for _ in range(n + 1):
        T = np.eye(4)
        T[:3, :3] = rot(unit(rng), rng.uniform(0.0, 2.5))
        T[:3, 3] = rng.uniform(-0.4, 0.4, 3)
        Mlist.append(T)
    S = np.zeros((6, n))
    for i in range(n):
        if rng.uniform() < prismatic:
            S[3:, i] = unit(rng)
        else:
            w = unit(rng)
            q = rng.uniform(-0.6, 0.6, 3)
            S[:3, i] = w
            S[3:, i] = -np.array([w[1] * q[2] - w[2] * q[1], w[2] * q[0] - w[0] * q[2],
                                  w[0] * q[1] - w[1] * q[0]])
    G = [general_inertia(rng) if rng.uniform() < general else rigid_inertia(rng)
         for _ in range(n)]
    M = np.eye(4)
    for F in Mlist:
        M = mm(M, F)
    return {"n": n, "Mlist": Mlist, "Glist": G, "Slist": S, "M": M,
            "g": np.array([0.0, 0.0, -9.81]) + rng.uniform(-0.5, 0.5, 3)}


def body_list(M, S):
    """Blist = [Ad_{M⁻¹}] Slist, through fsum products."""
    R, p = np.asarray(M)[:3, :3], np.asarray(M)[:3, 3]
    Tinv = np.eye(4)
    Tinv[:3, :3] = R.T
    Tinv[:3, 3] = -mm(R.T, p)
    return mm(_adjoint(Tinv), S)


# --------------------------------------------------------------------------------------
# The case collector
# --------------------------------------------------------------------------------------

def _plain(x):
    if isinstance(x, np.ndarray):
        return _plain(x.tolist())
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    return float(x)


class Collector:
    def __init__(self):
        self.cases = {fn: [] for fn in FUNCTIONS}

    def _inputs(self, fn, vals):
        inp = {}
        for p in SIGNATURES[fn]:
            v = vals[p]
            if p in ("Slist", "Blist") and np.asarray(v).size == 0:
                inp[p] = [[] for _ in range(6)]
            else:
                inp[p] = encode_nonfinite(_plain(v))
        return inp

    def add(self, fn, comment, flags, vals, tol=None):
        inp = self._inputs(fn, vals)
        if fn in DYN[1:] and inp["thetalist"] and aba_singular(
                inp["thetalist"], inp["Mlist"], inp["Glist"], inp["Slist"]):
            raise GenerationError(f"{fn}: singular by SPEC §2 ({comment})")
        expected, cond = oracle(fn, inp)
        for k, v in expected.items():
            if not all(math.isfinite(x) for x in np.ravel(v)):
                raise GenerationError(f"{fn}: non-finite expected ({comment})")
        if list(expected) != list(OUTPUT_KEYS[fn]):
            raise GenerationError(f"{fn}: outputs {list(expected)}")
        if cond is not None and cond > 1e4 and tol is None:
            raise GenerationError(f"{fn}: ill-conditioned M ({cond:.3g}) needs its own "
                                  f"tolerance ({comment})")
        case = {"comment": comment, "flags": list(flags), "input": inp, "expected": expected}
        if tol is not None:
            case["tolerance"] = tol
        self._append(fn, case)

    def error(self, fn, comment, category, vals, flags=()):
        if category == "singular":
            inp = self._inputs(fn, vals)
            if not aba_singular(inp["thetalist"], inp["Mlist"], inp["Glist"], inp["Slist"]):
                raise GenerationError(f"{fn}: not singular by SPEC §2 ({comment})")
        case = {"comment": comment, "flags": ["error"] + list(flags),
                "input": self._inputs(fn, vals), "expected_error": category}
        self._append(fn, case)

    def _append(self, fn, case):
        case = {"id": len(self.cases[fn]) + 1, **case}
        self.cases[fn].append(case)


def _state(rng, n, th=None, zero_vel=False, zero_acc=False, scale=math.pi):
    return {"thetalist": rng.uniform(-scale, scale, n) if th is None else np.asarray(th, float),
            "dthetalist": np.zeros(n) if zero_vel else rng.uniform(-2, 2, n),
            "ddthetalist": np.zeros(n) if zero_acc else rng.uniform(-3, 3, n),
            "taulist": rng.uniform(-10, 10, n), "Ftip": rng.uniform(-2, 2, 6),
            "dt": float(rng.uniform(1e-3, 0.1))}


def _cond_tol(cond, expected_max):
    """Per-case tolerance of an ill-conditioned mass matrix: a backward-stable solve moves
    the answer by about n·κ(M)·ε relative to its largest entry; 64·κ·ε covers n ≤ 7 with
    margin (and is never below the file's 1e-9)."""
    r = max(1e-9, 64.0 * cond * EPS)
    r = float(f"{r:.1e}")
    return {"abs": float(f"{r * max(1.0, expected_max):.1e}"), "rel": r}


DYN = ("InverseDynamicsDerivatives", "ForwardDynamicsDerivatives", "EulerStepDerivatives")
N_RANDOM = {"InverseDynamicsDerivatives": 60, "ForwardDynamicsDerivatives": 48,
            "EulerStepDerivatives": 48, "JacobianSpaceDot": 80, "JacobianBodyDot": 80}


def gen_dynamics(C, fn):
    # EulerStepDerivatives draws the states of ForwardDynamicsDerivatives (plus dt).
    seed_fn = "ForwardDynamicsDerivatives" if fn == "EulerStepDerivatives" else fn
    rng = rng_of(seed_fn, "main")
    doc = {"thetalist": [0.1, 0.1, 0.1], "dthetalist": [0.1, 0.2, 0.3],
           "ddthetalist": [2, 1.5, 1], "taulist": [0.5, 0.6, 0.7], "g": [0, 0, -9.8],
           "Ftip": [1, 1, 1, 1, 1, 1], "dt": 0.1, **{k: DOC3[k] for k in
                                                   ("Mlist", "Glist", "Slist")}}
    C.add(fn, "the docstring 3-link arm at the docstring state (InverseDynamics / "
              "ForwardDynamics / EulerStep examples)", ["docstring", "robot"], doc)
    for _ in range(4):
        C.add(fn, "docstring 3-link arm, random state", ["robot"],
              {**_state(rng, 3), "g": DOC3["g"], **{k: DOC3[k] for k in
                                                     ("Mlist", "Glist", "Slist")}})
    for k in range(N_RANDOM[fn]):
        n = 1 + k % 7
        ch = rand_chain(rng, n, general=0.0 if k % 3 == 0 else 0.5)
        C.add(fn, f"random {n}-joint chain, random state", ["random"], {**_state(rng, n), **ch})
    # Edges.
    rng = rng_of(seed_fn, "edges")
    for n in (2, 5, 7):
        ch = rand_chain(rng, n)
        C.add(fn, f"random {n}-joint chain at rest (dthetalist = 0)", ["edge"],
              {**_state(rng, n, zero_vel=True), **ch})
        C.add(fn, f"random {n}-joint chain, ddthetalist = 0", ["edge"],
              {**_state(rng, n, zero_acc=True), **ch})
        C.add(fn, f"random {n}-joint chain, g = 0 and Ftip = 0", ["edge"],
              {**_state(rng, n), **ch, "g": np.zeros(3), "Ftip": np.zeros(6)})
        C.add(fn, f"random {n}-joint chain, a large tip wrench", ["edge"],
              {**_state(rng, n), **ch, "Ftip": rng.uniform(-50, 50, 6)})
        C.add(fn, f"random {n}-joint chain at theta = 0", ["edge"],
              {**_state(rng, n, th=np.zeros(n)), **ch})
        C.add(fn, f"random {n}-joint chain, all joint values 1e-9", ["edge", "tiny_angle"],
              {**_state(rng, n, th=np.full(n, 1e-9)), **ch})
        C.add(fn, f"random {n}-joint chain, prismatic only", ["edge"],
              {**_state(rng, n), **rand_chain(rng, n, prismatic=1.0)})
    for mag in (1e3, 1e4, 1e5, 1e6):
        n = 4
        ch = rand_chain(rng, n, prismatic=0.0)
        th = rng.uniform(0.5, 1.0, n) * mag * rng.choice([-1.0, 1.0], n)
        C.add(fn, f"revolute 4-joint chain, joint values of order {mag:g} rad", ["edge"],
              {**_state(rng, n, th=th), **ch})
    # Near-singular but regular inertias (SPEC §6 rule 1's chains, above its threshold):
    # link 2 spinning about its own axis, Izz down to 1e-12, cond(M) of order 1/Izz.
    for izz in (1e-4, 1e-8, 1e-12):
        chain = two_joint(izz)
        vals = {**_state(rng, 2), "g": [0.0, 0.0, -9.8], **chain}
        exp, cond = oracle(fn, C._inputs(fn, vals))
        big = max(abs(x) for v in exp.values() for x in np.ravel(v))
        tol = _cond_tol(cond, big) if cond is not None and cond > 1e4 else None
        what = f", cond(M) = {cond:.2g}" if cond is not None else ""
        C.add(fn, f"two joints, link 2 spinning about its own axis with Izz = {izz:g}{what}",
              ["edge"], vals, tol=tol)
    chain = one_joint(1e-12)
    vals = {**_state(rng, 1), "g": [0.0, 0.0, -9.8], **chain}
    exp, cond = oracle(fn, C._inputs(fn, vals))
    C.add(fn, "one joint about z with Izz = 1e-12 (M = 1e-12, well conditioned, answers of "
              "order 1e12)", ["edge"], vals,
          tol={"abs": float(f"{1e-9 * max(abs(x) for v in exp.values() for x in np.ravel(v)):.1e}"),
               "rel": 1e-9} if fn != "InverseDynamicsDerivatives" else None)
    C.add(fn, "no joints (n = 0)", ["edge"],
          {"thetalist": [], "dthetalist": [], "ddthetalist": [], "taulist": [],
           "g": [0, 0, -9.8], "Ftip": [1, 2, 3, 4, 5, 6], "dt": 0.01,
           "Mlist": [np.eye(4)], "Glist": [], "Slist": np.zeros((6, 0))})
    # Errors: shapes (SPEC §2), then the domain of dt, then singular mass matrices.
    base = {**_state(rng, 3), "g": [0, 0, -9.8], **{k: DOC3[k] for k in
                                                    ("Mlist", "Glist", "Slist")}}
    base = {k: _plain(v) for k, v in base.items()}
    for p in SIGNATURES[fn]:
        v = base[p]
        if p in ("thetalist", "dthetalist", "ddthetalist", "taulist"):
            C.error(fn, f"{p} has 2 entries for 3 joints", "dimension_mismatch",
                    {**base, p: v[:-1]})
            C.error(fn, f"{p} has 4 entries for 3 joints", "dimension_mismatch",
                    {**base, p: v + [0.1]})
        elif p == "g":
            C.error(fn, "g has 2 entries", "dimension_mismatch", {**base, p: v[:2]})
        elif p == "Ftip":
            C.error(fn, "Ftip has 5 entries", "dimension_mismatch", {**base, p: v[:5]})
        elif p == "Mlist":
            C.error(fn, "Mlist has 3 frames for 3 joints (needs 4)", "dimension_mismatch",
                    {**base, p: v[:-1]})
            bad = [list(F) for F in v]
            bad[1] = bad[1][:3]
            C.error(fn, "Mlist[1] is 3x4", "dimension_mismatch", {**base, p: bad})
        elif p == "Glist":
            C.error(fn, "Glist has 2 matrices for 3 joints", "dimension_mismatch",
                    {**base, p: v[:-1]})
            bad = [list(G) for G in v]
            bad[0] = [row[:5] for row in bad[0][:5]]
            C.error(fn, "Glist[0] is 5x5", "dimension_mismatch", {**base, p: bad})
        elif p == "Slist":
            C.error(fn, "Slist has 5 rows", "dimension_mismatch", {**base, p: v[:5]})
            C.error(fn, "Slist has 2 columns for 3-entry joint vectors", "dimension_mismatch",
                    {**base, p: [row[:2] for row in v]})
    if fn == "EulerStepDerivatives":
        for dt, what in ((0.0, "dt = 0"), (-0.01, "dt < 0"), (math.nan, "dt = NaN")):
            C.error(fn, what, "invalid_argument", {**base, "dt": dt},
                    flags=["non_finite"] if math.isnan(dt) else [])
        C.error(fn, "thetalist has 2 entries and dt = 0: the shape is reported first",
                "dimension_mismatch", {**base, "thetalist": base["thetalist"][:2], "dt": 0.0})
    if fn != "InverseDynamicsDerivatives":
        C.error(fn, "all-zero Glist: the mass matrix is singular", "singular",
                {**base, "Glist": np.zeros((3, 6, 6))}, flags=["singular"])
        one = {"Mlist": [np.eye(4), np.eye(4)], "Slist": [[0.0], [0.0], [1.0], [0.0], [0.0],
                                                          [0.0]],
               "thetalist": [0.3], "dthetalist": [0.2], "taulist": [0.5], "ddthetalist": [0.0],
               "g": [0.0, 0.0, -9.8], "Ftip": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], "dt": 0.01}
        for izz in (1e-14, 0.0):
            C.error(fn, f"one joint about z, Glist = diag(1, 1, {izz:g}, 1, 1, 1): singular "
                        "(SPEC §6 rule 1)", "singular",
                    {**one, "Glist": [np.diag([1.0, 1.0, izz, 1.0, 1.0, 1.0])]},
                    flags=["edge", "singular"])
    else:
        C.add(fn, "all-zero Glist: only the tip wrench's J(theta)^T Ftip remains", ["edge"],
              {**base, "Glist": np.zeros((3, 6, 6))})


def gen_jacobian(C, fn):
    space = fn == "JacobianSpaceDot"
    key = "Slist" if space else "Blist"
    rng = rng_of(fn, "main")
    docS = DOCJ
    C.add(fn, "the JacobianSpace/JacobianBody docstring screws at the docstring "
              "thetalist [0.2, 1.1, 0.1, 1.2], dthetalist [0.3, -0.5, 1.0, 0.7]",
          ["docstring"], {key: docS, "thetalist": [0.2, 1.1, 0.1, 1.2],
                          "dthetalist": [0.3, -0.5, 1.0, 0.7]})
    for k in range(N_RANDOM[fn]):
        n = 1 + k % 7
        ch = rand_chain(rng, n)
        screws = ch["Slist"] if space else body_list(ch["M"], ch["Slist"])
        C.add(fn, f"random {n}-joint chain, random state", ["random"],
              {key: screws, "thetalist": rng.uniform(-math.pi, math.pi, n),
               "dthetalist": rng.uniform(-2, 2, n)})
    rng = rng_of(fn, "edges")
    for n in (3, 6):
        ch = rand_chain(rng, n)
        screws = ch["Slist"] if space else body_list(ch["M"], ch["Slist"])
        C.add(fn, f"random {n}-joint chain, dthetalist = 0 (J-dot = 0)", ["edge"],
              {key: screws, "thetalist": rng.uniform(-3, 3, n), "dthetalist": np.zeros(n)})
        C.add(fn, f"random {n}-joint chain at theta = 0", ["edge"],
              {key: screws, "thetalist": np.zeros(n), "dthetalist": rng.uniform(-2, 2, n)})
        C.add(fn, f"random {n}-joint chain, joint values 1e-9", ["edge", "tiny_angle"],
              {key: screws, "thetalist": np.full(n, 1e-9), "dthetalist": rng.uniform(-2, 2, n)})
        C.add(fn, f"random {n}-joint chain, large joint rates (1e3)", ["edge"],
              {key: screws, "thetalist": rng.uniform(-3, 3, n),
               "dthetalist": rng.uniform(-1e3, 1e3, n)})
    for mag in (1e3, 1e6):
        n = 5
        ch = rand_chain(rng, n, prismatic=0.0)
        screws = ch["Slist"] if space else body_list(ch["M"], ch["Slist"])
        C.add(fn, f"revolute 5-joint chain, joint values of order {mag:g} rad", ["edge"],
              {key: screws, "thetalist": rng.uniform(0.5, 1.0, n) * mag,
               "dthetalist": rng.uniform(-2, 2, n)})
    prism = np.zeros((6, 3))
    prism[3:, :] = np.eye(3)
    C.add(fn, "three prismatic joints (J constant, J-dot = 0)", ["edge"],
          {key: prism, "thetalist": [0.5, -1.0, 2.0], "dthetalist": [1.0, 2.0, 3.0]})
    C.add(fn, "one joint (J-dot = 0: the first column never moves)", ["edge"],
          {key: DOCJ[:, :1], "thetalist": [0.7], "dthetalist": [1.5]})
    C.add(fn, "no joints (6x0)", ["edge"], {key: np.zeros((6, 0)), "thetalist": [],
                                             "dthetalist": []})
    base = {key: DOCJ.tolist(), "thetalist": [0.2, 1.1, 0.1, 1.2],
            "dthetalist": [0.3, -0.5, 1.0, 0.7]}
    C.error(fn, f"{key} has 5 rows", "dimension_mismatch", {**base, key: base[key][:5]})
    for p in ("thetalist", "dthetalist"):
        C.error(fn, f"{p} has 3 entries for 4 joints", "dimension_mismatch",
                {**base, p: base[p][:3]})
        C.error(fn, f"{p} has 5 entries for 4 joints", "dimension_mismatch",
                {**base, p: base[p] + [0.1]})


def build():
    C = Collector()
    for fn in DYN:
        gen_dynamics(C, fn)
    for fn in ("JacobianSpaceDot", "JacobianBodyDot"):
        gen_jacobian(C, fn)
    return C
