"""Checks of the analytic IK fixtures (fixtures/ik/Subproblems.json, IKinAnalytic.json;
conformance/ik/README.md, "Analytic IK"): the strict schema, every expected IK solution
verified by forward kinematics in mpmath (30 digits) to 1e-12, the counts and flags, and
every subproblem answer's residual against its exact/least-squares flag."""

import json
import math
from pathlib import Path

import jsonschema
import mpmath as mp
import pytest

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = json.loads((ROOT / "conformance/ik/analytic-case.schema.json").read_text())
SP = json.loads((ROOT / "fixtures/ik/Subproblems.json").read_text())
IK = json.loads((ROOT / "fixtures/ik/IKinAnalytic.json").read_text())


@pytest.mark.parametrize("doc", [SP, IK], ids=["Subproblems", "IKinAnalytic"])
def test_schema(doc):
    jsonschema.validate(doc, SCHEMA)
    ids = [c["id"] for c in doc["cases"]]
    assert ids == list(range(1, len(ids) + 1))


def test_counts():
    fns = {}
    for c in SP["cases"]:
        fns[c["function"]] = fns.get(c["function"], 0) + 1
    assert all(fns.get(f"Subproblem{k}", 0) >= 25 for k in range(1, 5)), fns
    assert len(IK["cases"]) >= 150
    # a generic UR5 pose has 8 solutions when every branch reaches (most random poses), else
    # 4 or 6 exact ones (the others are least-squares answers, not listed)
    ur5 = [len(c["expected"]["solutions"]) for c in IK["cases"]
           if c["comment"].startswith("UR5:") and "random θ*" in c["comment"]]
    assert ur5 and sum(n == 8 for n in ur5) >= len(ur5) // 2 and set(ur5) <= {4, 6, 8}


# --- mpmath forward kinematics of the fixture's own chain


def _v(x):
    return [mp.mpf(float(t)) for t in x]


def _exp6(S, th):
    w, v = _v(S[:3]), _v(S[3:])
    n = mp.sqrt(sum(t * t for t in w))
    w, v, t = [x / n for x in w], [x / n for x in v], th * n
    K = mp.matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    K2 = K * K
    I = mp.eye(3)
    R = I + mp.sin(t) * K + (1 - mp.cos(t)) * K2
    G = I * t + (1 - mp.cos(t)) * K + (t - mp.sin(t)) * K2
    p = G * mp.matrix(v)
    T = mp.eye(4)
    for a in range(3):
        for b in range(3):
            T[a, b] = R[a, b]
        T[a, 3] = p[a]
    return T


def _fk(inp, theta):
    M = mp.matrix([_v(r) for r in inp["M"]])
    key = "Slist" if inp["form"] == "space" else "Blist"
    cols = [[row[j] for row in inp[key]] for j in range(6)]
    T = mp.eye(4)
    for j in range(6):
        T = T * _exp6(cols[j], mp.mpf(theta[j]))
    return T * M if inp["form"] == "space" else M * T


@pytest.fixture(autouse=True)
def _thirty_digits():
    """30 digits for this module's checks, restored after each test: the other modules'
    oracles rely on the 50 digits conformance/gen sets for the whole session."""
    with mp.workdps(30):
        yield


def _ik_cases():
    return [c for c in IK["cases"] if "solutions" in c.get("expected", {})]


@pytest.mark.parametrize("case", _ik_cases(), ids=lambda c: f"case{c['id']}")
def test_ik_solutions(case):
    inp, exp = case["input"], case["expected"]
    sols = exp["solutions"]
    assert len(sols) <= 8
    T = mp.matrix([_v(r) for r in inp["T"]])
    lo = inp.get("lower")
    hi = inp.get("upper")
    for s in sols:
        assert s["exact"] is True
        F = _fk(inp, s["theta"])
        err = max(abs(F[a, b] - T[a, b]) for a in range(4) for b in range(4))
        # a continuum representative of a chain that fits its family only within τ (the
        # Kinova's URDF) is a root of the nearby exact chain: 1e-10
        assert err <= (1e-10 if s["continuum"] else 1e-12), (s, float(err))
        if lo is not None:
            inside = all((lo[i] is None or s["theta"][i] >= lo[i]) and
                         (hi[i] is None or s["theta"][i] <= hi[i]) for i in range(6))
            assert inside == s["within_limits"]
            if inp.get("within_limits_only"):
                assert inside
        else:
            assert s["within_limits"] is True
    # distinct modulo 2π
    for i in range(len(sols)):
        for j in range(i):
            d = max(abs(math.remainder(a - b, 2 * math.pi))
                    for a, b in zip(sols[i]["theta"], sols[j]["theta"]))
            assert d > 1e-6
    if "reference" in inp:
        r = inp["reference"]
        d = [math.dist(s["theta"], r) for s in sols]
        assert d == sorted(d)
    if "singular" not in case["flags"]:
        assert not any(s["continuum"] for s in sols)


def test_unreachable_and_errors():
    un = [c for c in IK["cases"] if "unreachable" in c["flags"]]
    assert un and all(c["expected"] == {"family": c["expected"]["family"], "unreachable": True}
                      for c in un)
    errs = [c for c in IK["cases"] if "error" in c["flags"]]
    assert errs and all("expected_error" in c for c in errs)


# --- subproblems: each answer against its equation


def _rot(w, q, th, p):
    n = mp.sqrt(sum(t * t for t in w))
    w = [t / n for t in w]
    x = [p[i] - q[i] for i in range(3)]
    c, s = mp.cos(th), mp.sin(th)
    wx = [w[1] * x[2] - w[2] * x[1], w[2] * x[0] - w[0] * x[2], w[0] * x[1] - w[1] * x[0]]
    wd = sum(w[i] * x[i] for i in range(3))
    return [q[i] + x[i] * c + wx[i] * s + w[i] * wd * (1 - c) for i in range(3)]


def _norm(a):
    return mp.sqrt(sum(t * t for t in a))


def _residual(fn, inp, ang):
    g = {k: (_v(v) if isinstance(v, list) else mp.mpf(float(v))) for k, v in inp.items()}
    if fn == "Subproblem1":
        x = _rot(g["omega"], g["q"], ang[0], g["p"])
        return _norm([x[i] - g["target"][i] for i in range(3)]), \
            max(1, _norm([g["p"][i] - g["q"][i] for i in range(3)]),
                _norm([g["target"][i] - g["q"][i] for i in range(3)]))
    if fn == "Subproblem3":
        x = _rot(g["omega"], g["q"], ang[0], g["p"])
        return abs(_norm([x[i] - g["target"][i] for i in range(3)]) - g["delta"]), \
            max(1, _norm([g["p"][i] - g["q"][i] for i in range(3)]),
                _norm([g["target"][i] - g["q"][i] for i in range(3)]), g["delta"])
    if fn == "Subproblem4":
        h = g["h"]
        nh = _norm(h)
        x = _rot(g["omega"], g["q"], ang[0], g["p"])
        return abs(sum(h[i] * x[i] for i in range(3)) / nh - g["d"]), \
            max(1, _norm([g["p"][i] - g["q"][i] for i in range(3)]), abs(g["d"]))
    q = g["q"]
    x = _rot(g["omega2"], q, ang[1], g["p"])
    x = _rot(g["omega1"], q, ang[0], x)
    return _norm([x[i] - g["target"][i] for i in range(3)]), \
        max(1, _norm([g["p"][i] - q[i] for i in range(3)]),
            _norm([g["target"][i] - q[i] for i in range(3)]))


@pytest.mark.parametrize("case", [c for c in SP["cases"] if "expected" in c],
                         ids=lambda c: f"case{c['id']}")
def test_subproblem_residuals(case):
    exp = case["expected"]
    entries = exp["pairs"] if "pairs" in exp else [[a] for a in exp["angles"]]
    worst = mp.mpf(0)
    for e in entries:
        assert all(-math.pi - 1e-15 <= a <= math.pi + 1e-15 for a in e)
        r, s = _residual(case["function"], case["input"], [mp.mpf(a) for a in e])
        worst = max(worst, r / s)
    if exp["exact"]:
        assert worst <= 1e-9
    else:
        assert worst > 1e-9
    if exp["continuum"]:
        assert len(entries) == 1 and all(a == 0.0 for a in entries[0]) or \
            case["function"] == "Subproblem2"
