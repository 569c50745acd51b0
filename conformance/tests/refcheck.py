"""Helpers for the tests: calling the pinned reference on a fixture's inputs, the pass rule,
and independent high-precision checks. Deliberately separate from generate.py, so a bug in
the generator is not repeated here."""

import contextlib
import inspect
import io
import math

import mpmath
import numpy as np

import modern_robotics as mr
import modern_robotics.core as mrcore

mpmath.mp.dps = 50

OUTPUT_KEYS = {
    "TransToRp": ["R", "p"],
    "AxisAng3": ["omghat", "theta"],
    "AxisAng6": ["S", "theta"],
    "IKinBody": ["thetalist", "success"],
    "IKinSpace": ["thetalist", "success"],
    "EulerStep": ["thetalist", "dthetalist"],
    "ForwardDynamicsTrajectory": ["thetamat", "dthetamat"],
    "SimulateControl": ["taumat", "thetamat"],
}

FUNCTIONS = sorted(name for name, f in inspect.getmembers(mrcore, inspect.isfunction)
                   if f.__module__ == mrcore.__name__)


def params(fn):
    return list(inspect.signature(getattr(mrcore, fn)).parameters)


def output_keys(fn):
    return OUTPUT_KEYS.get(fn, ["result"])


def _arg(name, value, inputs):
    if name in ("N", "method", "intRes"):
        return int(value)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if value == [] and name in ("thetamat", "dthetamat", "ddthetamat", "taumat", "thetamatd",
                                "dthetamatd", "ddthetamatd", "Ftipmat"):
        cols = 6 if name == "Ftipmat" else len(inputs["Slist"][0])
        return np.zeros((0, cols))
    return np.array(value, dtype=float)


def _plain(x):
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, np.ndarray):
        return x.astype(float).tolist()
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    return float(x)


def run_reference(fn, inputs):
    """The pinned reference's output on the fixture inputs, as an expected-style dict."""
    args = [_arg(p, inputs[p], inputs) for p in params(fn)]
    with contextlib.redirect_stdout(io.StringIO()), np.errstate(all="ignore"):
        out = getattr(mr, fn)(*args)
    keys = output_keys(fn)
    if len(keys) == 1:
        return {"result": _plain(out)}
    return {k: _plain(v) for k, v in zip(keys, out)}


def recorded(fn, inputs):
    """What the reference returns or raises, in reference_output's encoding."""
    try:
        out = run_reference(fn, inputs)
    except Exception as e:  # noqa: BLE001
        return {"raised": f"{type(e).__name__}: {e}"}

    def enc(x):
        if isinstance(x, list):
            return [enc(v) for v in x]
        if isinstance(x, float) and not math.isfinite(x):
            return "NaN" if x != x else ("Infinity" if x > 0 else "-Infinity")
        return x
    return {k: enc(v) for k, v in out.items()}


NONFINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


def decode(x):
    """A fixture value with "NaN", "Infinity", "-Infinity" read back as floats."""
    if isinstance(x, str) and x in NONFINITE:
        return NONFINITE[x]
    if isinstance(x, list):
        return [decode(v) for v in x]
    if isinstance(x, dict):
        return {k: decode(v) for k, v in x.items()}
    return x


def holds_nonfinite(x):
    """True if a fixture value holds NaN or an infinity (spelled as strings)."""
    if isinstance(x, str):
        return x in NONFINITE
    if isinstance(x, float):
        return not math.isfinite(x)
    if isinstance(x, list):
        return any(holds_nonfinite(v) for v in x)
    if isinstance(x, dict):
        return any(holds_nonfinite(v) for v in x.values())
    return False


def failures(actual, expected, tol, path=""):
    """Every element violating |a − e| ≤ abs + rel·|e| (or a shape/boolean mismatch). An
    expected NaN ("NaN" in a fixture) is matched only by NaN, an infinite one only by the
    same infinity."""
    out = []
    if isinstance(expected, str) and expected in NONFINITE:
        e = NONFINITE[expected]
        ok = isinstance(actual, float) and (math.isnan(actual) if e != e else actual == e)
        return [] if ok else [f"{path}: {actual!r} vs {expected}"]
    if isinstance(expected, dict):
        if not isinstance(actual, dict) or sorted(actual) != sorted(expected):
            return [f"{path}: keys {actual!r} vs {sorted(expected)}"]
        for k in expected:
            out += failures(actual[k], expected[k], tol, f"{path}.{k}")
        return out
    if isinstance(expected, bool):
        return [] if actual is expected else [f"{path}: {actual!r} != {expected!r}"]
    if isinstance(expected, list):
        if not isinstance(actual, list) or len(actual) != len(expected):
            return [f"{path}: shape mismatch"]
        for i, (a, e) in enumerate(zip(actual, expected)):
            out += failures(a, e, tol, f"{path}[{i}]")
        return out
    if isinstance(actual, bool) or not isinstance(actual, (int, float)):
        return [f"{path}: {actual!r} is not a number"]
    if not (math.isfinite(actual) and abs(actual - expected)
            <= tol["abs"] + tol["rel"] * abs(expected)):
        return [f"{path}: {actual!r} vs {expected!r}"]
    return []


# ---- independent high-precision checks -------------------------------------------------

def mpm(a):
    return mpmath.matrix([[mpmath.mpf(float(v)) for v in row] for row in a])


def mp_max_abs(A, B):
    return max(abs(A[i, j] - B[i, j]) for i in range(A.rows) for j in range(A.cols))


def mp_expm(A):
    """Matrix exponential by mpmath's own expm (Padé / Taylor), not Rodrigues."""
    return mpmath.expm(A)


def horn_nearest_rotation(M):
    """The rotation maximising tr(Rᵀ M) (= the nearest rotation in the Frobenius norm), by
    Horn's quaternion method: the eigenvector of the largest eigenvalue of a symmetric 4×4
    matrix. Independent of any SVD."""
    m = mpm(M)
    K = mpmath.matrix([
        [m[0, 0] + m[1, 1] + m[2, 2], m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]],
        [m[2, 1] - m[1, 2], m[0, 0] - m[1, 1] - m[2, 2], m[0, 1] + m[1, 0], m[0, 2] + m[2, 0]],
        [m[0, 2] - m[2, 0], m[0, 1] + m[1, 0], -m[0, 0] + m[1, 1] - m[2, 2], m[1, 2] + m[2, 1]],
        [m[1, 0] - m[0, 1], m[0, 2] + m[2, 0], m[1, 2] + m[2, 1], -m[0, 0] - m[1, 1] + m[2, 2]],
    ])
    E, Q = mpmath.eigsy(K)
    k = max(range(4), key=lambda i: E[i])
    w, x, y, z = (Q[i, k] for i in range(4))
    return mpmath.matrix([
        [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
    ])


def matrix_exp6_without_cutoff(se3mat):
    """MatrixExp6 without the reference's NearZero cut-off (Eq. 3.88, with Taylor series for
    the coefficients below 1e-3 rad)."""
    se3mat = np.array(se3mat, dtype=float)
    W, v = se3mat[:3, :3], se3mat[:3, 3]
    th = math.sqrt(W[2, 1] ** 2 + W[0, 2] ** 2 + W[1, 0] ** 2)
    if th < 1e-3:
        a = 1 - th ** 2 / 6 + th ** 4 / 120
        b = 0.5 - th ** 2 / 24 + th ** 4 / 720
        c = 1 / 6 - th ** 2 / 120 + th ** 4 / 5040
    else:
        a, b, c = math.sin(th) / th, (1 - math.cos(th)) / th ** 2, (th - math.sin(th)) / th ** 3
    W2 = W @ W
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + a * W + b * W2
    T[:3, 3] = (np.eye(3) + b * W + c * W2) @ v
    return T


@contextlib.contextmanager
def reference_without_exp_cutoff():
    """Run the reference with MatrixExp6 replaced by matrix_exp6_without_cutoff."""
    saved = mrcore.MatrixExp6
    mrcore.MatrixExp6 = matrix_exp6_without_cutoff
    try:
        yield
    finally:
        mrcore.MatrixExp6 = saved


def spec_log3(R):
    """docs/SPEC.md §3.4 in float64 (written independently of the generator)."""
    R = np.array(R, dtype=float)
    c = min(1.0, max(-1.0, (R[0, 0] + R[1, 1] + R[2, 2] - 1) / 2))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    s = float(np.linalg.norm(w))

    def hat(v):
        return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    if s <= 1e-12 and c < 0:
        k = 2 if abs(1 + R[2, 2]) >= 1e-6 else (1 if abs(1 + R[1, 1]) >= 1e-6 else 0)
        omg = R[:, k] + np.eye(3)[k]
        return hat(math.pi * omg / float(np.linalg.norm(omg)))  # the column's own norm
    if s <= 1e-12:
        return (R - R.T) / 2
    theta = math.atan2(s, c)
    if c < 0:
        B = (R + R.T) / 2 - c * np.eye(3)
        k = int(np.argmax(np.diag(B)))
        omg = B[:, k] / math.sqrt(B[k, k] * (1 - c))
        return hat(theta * (omg if omg @ w >= 0 else -omg))
    return hat(theta / s * w)


def spec_log6(T):
    """docs/SPEC.md §3.5 in float64."""
    T = np.array(T, dtype=float)
    W = spec_log3(T[:3, :3])
    theta = math.sqrt(W[2, 1] ** 2 + W[0, 2] ** 2 + W[1, 0] ** 2)
    out = np.zeros((4, 4))
    out[:3, :3] = W
    if theta == 0:
        out[:3, 3] = T[:3, 3]
        return out
    coef = (1 / 12 + theta ** 2 / 720 + theta ** 4 / 30240 if theta < 1e-3
            else 1 / theta ** 2 - 1 / math.tan(theta / 2) / (2 * theta))
    out[:3, 3] = (np.eye(3) - W / 2 + coef * W @ W) @ T[:3, 3]
    return out


@contextlib.contextmanager
def reference_with_spec_logarithms():
    """Run the reference with SPEC §3's logarithms and cut-off-free exponentials."""
    saved = {k: getattr(mrcore, k) for k in ("MatrixLog3", "MatrixLog6", "MatrixExp6",
                                             "MatrixExp3")}
    mrcore.MatrixLog3 = spec_log3
    mrcore.MatrixLog6 = spec_log6
    mrcore.MatrixExp6 = matrix_exp6_without_cutoff

    def exp3(so3mat):
        T = np.zeros((4, 4))
        T[:3, :3] = so3mat
        return matrix_exp6_without_cutoff(T)[:3, :3]
    mrcore.MatrixExp3 = exp3
    try:
        yield
    finally:
        for k, v in saved.items():
            setattr(mrcore, k, v)


# ---- the singularity test of the articulated-body pass (docs/SPEC.md §2) --------------

def aba_singular(thetalist, Mlist, Glist, Slist):
    """True if some pivot Dᵢ = Aᵢᵀ Iᴬᵢ Aᵢ of the articulated-body pass (leaf to root, on the
    symmetric parts of the inertias) is at or below 64ε·max|Iᴬᵢ|·‖Aᵢ‖₁², the threshold of
    docs/SPEC.md §2. Built on the reference's own Adjoint/MatrixExp6/TransInv, written
    separately from the generator's float64.aba_pivots."""
    th = np.array(thetalist, dtype=float)
    S = np.array(Slist, dtype=float).reshape(6, -1)
    Ms = [np.array(M, dtype=float) for M in Mlist]
    n = len(th)
    eps64 = 64 * np.finfo(float).eps
    frame = np.eye(4)
    axes, to_child = [], []
    for i in range(n):
        frame = frame @ Ms[i]
        A = mr.Adjoint(mr.TransInv(frame)) @ S[:, i]
        axes.append(A)
        to_child.append(mr.Adjoint(matrix_exp6_without_cutoff(mr.VecTose3(-A * th[i]))
                                   @ mr.TransInv(Ms[i])))
    passed = None
    for i in reversed(range(n)):
        G = np.array(Glist[i], dtype=float)
        I_art = 0.5 * (G + G.T)
        if passed is not None:
            I_art = I_art + to_child[i + 1].T @ passed @ to_child[i + 1]
        A = axes[i]
        u = I_art @ A
        d = float(A @ u)
        if d <= eps64 * np.max(np.abs(I_art)) * np.sum(np.abs(A)) ** 2:
            return True
        passed = I_art - np.outer(u, u) / d
    return False
