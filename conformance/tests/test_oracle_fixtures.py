"""The oracle fixtures: the five functions the reference does not have (docs/SPEC.md §4,
"Oracle fixtures"): InverseDynamicsDerivatives, ForwardDynamicsDerivatives,
EulerStepDerivatives, JacobianSpaceDot, JacobianBodyDot.

* every file validates against the schema, names its oracle and its generator's current
  sha256; the mpmath files come from conformance/gen (<Function>.json), the Pinocchio files
  from conformance/urdf/derivatives.py (<Function>.pinocchio.json);
* input names, output keys and shapes, flags, errors and per-case tolerances are
  consistent; the counts the suite promises;
* the mpmath cases are recomputed by their oracle (conformance/gen/derivs.py; every 8th
  here, every one by the regeneration of `make test-fixtures`) and every 3rd checked
  independently in float64: the reference's own functions, with an exponential that has no
  cut-off, differentiated by Richardson-extrapolated central differences;
* every 3rd Pinocchio case is recomputed by the mpmath oracle (the cross-check of the two
  oracles, 1e-9); the Pinocchio values themselves are regenerated and compared by
  `make test-urdf` (urdf-derivatives-check), where Pinocchio is installed.
"""

import hashlib
import importlib.metadata
import json
import math
import sys

import jsonschema
import mpmath
import numpy as np
import pytest

from conftest import ROOT, load, oracle_files
import refcheck as rc

sys.path.insert(0, str(ROOT / "conformance"))
from gen import derivs  # noqa: E402

SCHEMA = json.loads((ROOT / "conformance" / "schema" / "fixture.schema.json").read_text())
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
FILES = oracle_files()
IDS = [p.name for p in FILES]
MP_FILES = [p for p in FILES if load(p)["oracle"] == derivs.ORACLE]
PIN_FILES = [p for p in FILES if load(p)["oracle"] == "pinocchio"]
TOL = {"abs": 1e-9, "rel": 1e-9}
FLAGS_ALLOWED = {"docstring", "random", "edge", "robot", "error", "singular", "tiny_angle",
                 "non_finite"}
PIN_GENERATOR = ROOT / "conformance" / "urdf" / "derivatives.py"


def _package_sha256():
    h = hashlib.sha256()
    for path in sorted((ROOT / "conformance" / "gen").glob("*.py"), key=lambda p: p.name):
        data = path.read_bytes()
        h.update(path.name.encode() + b"\0" + str(len(data)).encode() + b"\0" + data)
    return h.hexdigest()


def cases_of(files, pred=lambda c: True):
    return [pytest.param(p, c, id=f"{p.name}-{c['id']}") for p in files
            for c in load(p)["cases"] if pred(c)]


def tol_of(fix, case):
    return case.get("tolerance", fix["tolerance"])


def _n(case):
    inp = case["input"]
    return len(inp["thetalist"])


# ---- files ----------------------------------------------------------------------------

def test_every_file_is_a_reference_or_an_oracle_file():
    names = {p.name for p in FILES}
    for fn in derivs.FUNCTIONS:
        assert f"{fn}.json" in names, fn
        assert f"{fn}.pinocchio.json" in names, fn
    assert len(FILES) == 2 * len(derivs.FUNCTIONS)


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_file_validates_against_schema(path):
    errors = sorted(VALIDATOR.iter_errors(load(path)), key=lambda e: list(e.path))
    assert not errors, "\n".join(f"{list(e.path)}: {e.message[:300]}" for e in errors[:10])


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_file_header(path):
    fix = load(path)
    assert fix["format"] == 1 and fix["function"] in derivs.FUNCTIONS
    src = fix["source"]
    assert fix["tolerance"] == TOL
    assert fix["notes"]["oracle"]
    if fix["oracle"] == derivs.ORACLE:
        assert path.name == f"{fix['function']}.json"
        assert src["name"] == "modern_robotics" and src["version"] == "1.1.1"
        assert src["generator"] == "conformance/gen"
        assert src["generator_sha256"] == _package_sha256(), "stale: run `make fixtures`"
        assert src["mpmath"] == mpmath.__version__
    else:
        assert fix["oracle"] == "pinocchio"
        assert path.name == f"{fix['function']}.pinocchio.json"
        assert src["name"] == "pinocchio" and src["version"] == "4.1.0"
        assert src["example-robot-data"] == "6.0.0"
        assert src["generator"] == "conformance/urdf/derivatives.py"
        assert src["generator_sha256"] == hashlib.sha256(PIN_GENERATOR.read_bytes()).hexdigest(), \
            "stale: run `make urdf-derivatives`"


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_cases_well_formed(path):
    fix = load(path)
    fn = fix["function"]
    ids = [c["id"] for c in fix["cases"]]
    assert ids == list(range(1, len(ids) + 1))
    for c in fix["cases"]:
        flags = set(c["flags"])
        assert flags <= FLAGS_ALLOWED, (c["id"], flags)
        assert list(c["input"]) == derivs.SIGNATURES[fn], c["id"]
        assert "reference_output" not in c
        assert ("error" in flags) == ("expected_error" in c), c["id"]
        assert ("non_finite" in flags) == rc.holds_nonfinite(c["input"]), c["id"]
        if c.get("expected_error") == "singular":
            assert "singular" in flags
        if "tolerance" in c:
            # only the conditioning or the size of an edge case loosens it
            assert "edge" in flags and fix["oracle"] == derivs.ORACLE, c["id"]
            assert c["tolerance"]["rel"] >= 1e-9 and c["tolerance"]["abs"] >= 1e-9
        if "expected" not in c:
            continue
        assert list(c["expected"]) == list(derivs.OUTPUT_KEYS[fn]), c["id"]
        n = _n(c)
        shapes = {"InverseDynamicsDerivatives": [(n, n)] * 2,
                  "ForwardDynamicsDerivatives": [(n, n)] * 3,
                  "EulerStepDerivatives": [(2 * n, 2 * n), (2 * n, n)],
                  "JacobianSpaceDot": [(6, n)], "JacobianBodyDot": [(6, n)]}[fn]
        for (k, v), (r, cols) in zip(c["expected"].items(), shapes):
            assert len(v) == r and all(len(row) == cols for row in v), (c["id"], k)
            assert all(isinstance(x, float) and math.isfinite(x) for row in v for x in row)


def test_counts():
    for fn in derivs.FUNCTIONS:
        mp_cases = load(ROOT / "fixtures" / f"{fn}.json")["cases"]
        pin_cases = load(ROOT / "fixtures" / f"{fn}.pinocchio.json")["cases"]
        ok = [c for c in mp_cases if "expected" in c]
        assert len(ok) >= 80, fn
        assert sum("docstring" in c["flags"] for c in mp_cases) == 1, fn
        assert {len(c["input"]["thetalist"]) for c in ok} >= set(range(8)), fn
        cats = {c["expected_error"] for c in mp_cases if "expected_error" in c}
        assert "dimension_mismatch" in cats, fn
        if fn in ("ForwardDynamicsDerivatives", "EulerStepDerivatives"):
            assert "singular" in cats, fn
        if fn == "EulerStepDerivatives":
            dts = [c["input"]["dt"] for c in mp_cases
                   if c.get("expected_error") == "invalid_argument"]
            assert 0.0 in dts and "NaN" in dts and any(isinstance(d, float) and d < 0
                                                      for d in dts)
        for robot in ("UR5", "Panda", "prismatic", "continuous"):
            k = sum(robot in c["comment"] for c in pin_cases)
            assert k >= (12 if fn == "EulerStepDerivatives" else 24), (fn, robot)


# ---- the mpmath oracle ----------------------------------------------------------------

MP_CASES = cases_of(MP_FILES, lambda c: "expected" in c)


# Every mpmath case is recomputed by `make test-fixtures`'s regeneration (the whole suite,
# compared at 1e-12); here every 8th, so that a bare pytest run checks the oracle too.
@pytest.mark.parametrize("path,case", MP_CASES[::8])
def test_mpmath_case_recomputes(path, case):
    """The oracle itself (deterministic: the same digits on every processor)."""
    got, _ = derivs.oracle(load(path)["function"], case["input"])
    assert not rc.failures(got, case["expected"], {"abs": 1e-13, "rel": 1e-12})


def _richardson(f, x, k, h):
    """∂f/∂x_k by central differences at h and h/2, Richardson-extrapolated (error h⁴)."""
    def cd(s):
        e = np.zeros(len(x))
        e[k] = s
        return (np.asarray(f(x + e)) - np.asarray(f(x - e))) / (2 * s)
    return (4 * cd(h / 2) - cd(h)) / 3


def _jac(f, x, h):
    if len(x) == 0:
        return np.zeros((np.asarray(f(x)).size, 0))
    return np.array([_richardson(f, x, k, h) for k in range(len(x))]).T


def float64_derivatives(fn, inp):
    """The reference's functions (exponential without the 1e-6 cut-off) differentiated in
    float64: a route independent of the mpmath oracle."""
    import modern_robotics as mr  # noqa: PLC0415
    a = {k: (np.array(rc.decode(v), dtype=float) if k != "dt" else float(v))
         for k, v in inp.items()}
    if fn in ("JacobianSpaceDot", "JacobianBodyDot"):
        screws = a["Slist" if fn == "JacobianSpaceDot" else "Blist"].reshape(6, -1)
        J = mr.JacobianSpace if fn == "JacobianSpaceDot" else mr.JacobianBody
        th, dth = a["thetalist"], a["dthetalist"]
        h = 1e-3 / max([1.0] + [abs(x) for x in dth])
        return {"result": _richardson(lambda t: J(screws, th + t[0] * dth), np.zeros(1), 0, h)}
    S = a["Slist"].reshape(6, -1)
    Ml, Gl, g, F = a["Mlist"], a["Glist"].reshape(-1, 6, 6), a["g"], a["Ftip"]
    th, dth = a["thetalist"], a["dthetalist"]
    h = 1e-3
    if fn == "InverseDynamicsDerivatives":
        dd = a["ddthetalist"]
        return {"dtau_dtheta": _jac(lambda t: mr.InverseDynamics(t, dth, dd, g, F, Ml, Gl, S),
                                    th, h),
                "dtau_ddtheta": _jac(lambda t: mr.InverseDynamics(th, t, dd, g, F, Ml, Gl, S),
                                     dth, h)}
    tau = a["taulist"]
    fq = _jac(lambda t: mr.ForwardDynamics(t, dth, tau, g, F, Ml, Gl, S), th, h)
    fv = _jac(lambda t: mr.ForwardDynamics(th, t, tau, g, F, Ml, Gl, S), dth, h)
    minv = np.linalg.inv(mr.MassMatrix(th, Ml, Gl, S)) if len(th) else np.zeros((0, 0))
    if fn == "ForwardDynamicsDerivatives":
        return {"dddtheta_dtheta": fq, "dddtheta_ddtheta": fv, "dddtheta_dtau": minv}
    n, dt = len(th), a["dt"]
    eye = np.eye(n)
    return {"A": np.block([[eye, dt * eye], [dt * fq, eye + dt * fv]]),
            "B": np.vstack([np.zeros((n, n)), dt * minv])}


# Every 3rd case (each function's random, edge and robot cases alike): the float64
# route costs n extra reference evaluations per entry.
@pytest.mark.parametrize("path,case", MP_CASES[::3])
def test_mpmath_case_independently(path, case):
    """Richardson-extrapolated differences in float64 agree to 1e-6 of the result's scale
    (their own error: about h⁴·f⁽⁵⁾ plus ε/h)."""
    fn = load(path)["function"]
    exp = case["expected"]
    scale = max([1.0] + [abs(x) for v in exp.values() for row in v for x in row])
    if "order" in case["comment"] or "cond(M)" in case["comment"] or "1e-12" in case["comment"]:
        pytest.skip("huge joint values or an ill-conditioned M: float64 differences of "
                    "the reference are not accurate enough to judge it")
    with rc.reference_without_exp_cutoff():
        got = float64_derivatives(fn, case["input"])
    got = {k: np.asarray(v).tolist() for k, v in got.items()}
    bad = rc.failures(got, exp, {"abs": 1e-6 * scale, "rel": 0.0})
    assert not bad, bad[:3]


# ---- the Pinocchio cases, recomputed by the mpmath oracle -----------------------------

PIN_CASES = cases_of(PIN_FILES)
_PIN_MAX = {}


# Every 3rd case (each robot and function keeps states of both kinds: Ftip zero and not),
# the rest of the suite's time budget going to the independent float64 route above.
@pytest.mark.parametrize("path,case", PIN_CASES[::3])
def test_pinocchio_case_agrees_with_mpmath(path, case):
    """The cross-check of the two oracles: Pinocchio's derivatives on the converted robot
    and the mpmath central differences of the reference's formulas agree to 1e-9."""
    fn = load(path)["function"]
    got, _ = derivs.oracle(fn, case["input"])
    bad = rc.failures(got, case["expected"], TOL)
    diff = max(abs(a - b) for k in got for ra, rb in zip(got[k], case["expected"][k])
               for a, b in zip(ra, rb))
    _PIN_MAX[fn] = max(_PIN_MAX.get(fn, 0.0), diff)
    assert not bad, bad[:3]


def test_pinocchio_cross_check_figure():
    """Prints the largest |mpmath − Pinocchio| per function (run after the cases above)."""
    if _PIN_MAX:
        print("max |mpmath - Pinocchio|: " + ", ".join(f"{k} {v:.2e}"
                                                       for k, v in sorted(_PIN_MAX.items())))
        assert max(_PIN_MAX.values()) < 1e-7
