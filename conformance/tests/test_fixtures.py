"""The fixture suite's own tests (conformance/README.md):

* every file validates against conformance/schema/fixture.schema.json, names its function,
  the pinned reference and the generator's current sha256;
* all 47 functions have a file; ids are unique; input names and output keys follow
  docs/SPEC.md §4; flags and the error/defect fields are consistent;
* the totals the suite promises (≥ 2000 cases, ≥ 15 reference defects, ≥ 100 error cases,
  every docstring example, ≥ 25 cases per function);
* every docstring case reproduces the output printed in the reference's docstring;
* every case that is neither a defect, beyond the reference, nor an error recomputes from
  the pinned reference: a case whose expected value is not the reference's must say so
  (reference_defect or beyond_reference, with reference_output);
* every reference_defect and beyond_reference case: the reference still does what
  reference_output says, it really differs from expected, and expected passes an
  independent check;
* the singularity threshold of docs/SPEC.md §2 (recomputed here) agrees with every
  singular case and every ordinary ForwardDynamics case.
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

from conftest import FIXTURE_DIR, ROOT, fixture_files, load
import refcheck as rc

sys.path.insert(0, str(ROOT / "conformance"))
from gen import reference as gen_reference  # noqa: E402

SCHEMA = json.loads((ROOT / "conformance" / "schema" / "fixture.schema.json").read_text())
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
FILES = fixture_files()
IDS = [p.stem for p in FILES]
TOL = {"abs": 1e-6, "rel": 1e-6}


def _package_sha256():
    """SHA-256 over every .py file of conformance/gen in file-name order, each as its name,
    NUL, its length in decimal, NUL, its bytes (conformance/README.md, "Provenance");
    written here again so that a change of the generator's own hashing is noticed."""
    h = hashlib.sha256()
    for path in sorted((ROOT / "conformance" / "gen").glob("*.py"), key=lambda p: p.name):
        data = path.read_bytes()
        h.update(path.name.encode() + b"\0" + str(len(data)).encode() + b"\0" + data)
    return h.hexdigest()


GENERATOR_SHA = _package_sha256()


def cases_where(pred):
    out = []
    for p in FILES:
        for c in load(p)["cases"]:
            if pred(c):
                out.append(pytest.param(p.stem, c, id=f"{p.stem}-{c['id']}"))
    return out


def tol_of(fix, case):
    return case.get("tolerance", fix["tolerance"])


def is_error(c):
    return "expected_error" in c


def is_defect(c):
    return "reference_defect" in c["flags"]


def is_beyond(c):
    return "beyond_reference" in c["flags"]


# ---- files ----------------------------------------------------------------------------

def test_schema_is_valid_2020_12():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    assert SCHEMA["$schema"].endswith("2020-12/schema")


def test_all_47_functions_have_a_file():
    assert len(rc.FUNCTIONS) == 47
    assert sorted(IDS) == sorted(rc.FUNCTIONS)


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_file_validates_against_schema(path):
    errors = sorted(VALIDATOR.iter_errors(load(path)), key=lambda e: list(e.path))
    assert not errors, "\n".join(f"{list(e.path)}: {e.message[:300]}" for e in errors[:10])


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_file_header(path):
    fix = load(path)
    assert fix["format"] == 1
    assert fix["function"] == path.stem
    src = fix["source"]
    assert src["name"] == "modern_robotics"
    assert src["version"] == importlib.metadata.version("modern_robotics") == "1.1.1"
    assert src["numpy"] == np.__version__
    assert src["generator"] == "conformance/gen"
    assert src["generator_sha256"] == GENERATOR_SHA, "fixtures are stale: run `make fixtures`"
    assert fix["tolerance"] == TOL


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_ids_unique(path):
    ids = [c["id"] for c in load(path)["cases"]]
    assert len(ids) == len(set(ids))


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_names_follow_spec(path):
    """Inputs: the reference's parameter names in its order; outputs: SPEC §4's keys."""
    fn = path.stem
    for c in load(path)["cases"]:
        assert list(c["input"]) == rc.params(fn), c["id"]
        if "expected" in c:
            assert list(c["expected"]) == rc.output_keys(fn), c["id"]
        if "reference_output" in c and "raised" not in c["reference_output"]:
            assert list(c["reference_output"]) == rc.output_keys(fn), c["id"]
        for k in ("N", "method", "intRes"):
            if k in c["input"]:
                assert isinstance(c["input"][k], int), (c["id"], k)


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_flags_consistent(path):
    for c in load(path)["cases"]:
        flags = c["flags"]
        assert ("error" in flags) == is_error(c), c["id"]
        assert ("reference_output" in c) == (is_defect(c) or is_beyond(c)), c["id"]
        assert not (is_defect(c) and is_beyond(c)), c["id"]
        assert ("non_finite" in flags) == rc.holds_nonfinite(c["input"]), c["id"]
        if rc.holds_nonfinite(c.get("expected", {})):
            assert "non_finite" in flags, f"case {c['id']}: NaN out of a finite input"
        if "tolerance" in c:
            assert is_defect(c) and "tiny_angle" in flags, c["id"]
            assert c["tolerance"] == {"abs": 1e-14, "rel": 1e-9}
        kinds = {"docstring", "random", "edge", "robot", "error"} & set(flags)
        assert kinds, f"case {c['id']} has no kind flag"


# ---- totals ---------------------------------------------------------------------------

def test_totals(all_fixtures):
    cases = [c for f in all_fixtures.values() for c in f["cases"]]
    assert len(cases) >= 2000
    assert sum(is_defect(c) for c in cases) >= 15
    assert sum(is_error(c) for c in cases) >= 100
    for fn, f in all_fixtures.items():
        assert len(f["cases"]) >= 25, fn
        assert any("docstring" in c["flags"] for c in f["cases"]), fn


def test_defect_kinds_present(all_fixtures):
    """The defects docs/SPEC.md §3 names are all covered."""
    def count(fn, *flags):
        return sum(1 for c in all_fixtures[fn]["cases"]
                   if is_defect(c) and all(f in c["flags"] for f in flags))
    assert count("MatrixLog3", "exact_pi") >= 3
    assert count("MatrixLog3", "near_pi") >= 3
    assert count("MatrixLog3", "tiny_angle") >= 3
    assert count("MatrixLog6", "exact_pi") >= 3
    assert count("MatrixLog6", "tiny_angle") >= 3
    assert any("NaN" in json.dumps(c["reference_output"])
               for c in all_fixtures["MatrixLog6"]["cases"] if is_defect(c) and
               "exact_pi" in c["flags"]), "MatrixLog6's NaN at exact pi"
    assert count("InverseDynamicsTrajectory", "docstring", "tiny_angle") == 1
    for fn in ("Normalize", "AxisAng3", "AxisAng6"):
        assert count(fn, "zero_vector") >= 1
    for fn in ("JointTrajectory", "ScrewTrajectory", "CartesianTrajectory"):
        assert count(fn, "error") >= 1
    assert count("ProjectToSO3") >= 2 and count("ProjectToSE3") >= 2
    assert count("ScrewTrajectory", "exact_pi") >= 1
    assert count("CartesianTrajectory", "exact_pi") >= 1


def test_error_cases_per_sized_function(all_fixtures):
    sized = ["FKinBody", "FKinSpace", "JacobianBody", "JacobianSpace", "IKinBody", "IKinSpace",
             "InverseDynamics", "MassMatrix", "VelQuadraticForces", "GravityForces",
             "EndEffectorForces", "ForwardDynamics", "EulerStep", "InverseDynamicsTrajectory",
             "ForwardDynamicsTrajectory", "CubicTimeScaling", "QuinticTimeScaling",
             "JointTrajectory", "ScrewTrajectory", "CartesianTrajectory", "ComputedTorque",
             "SimulateControl"]
    for fn in sized:
        cats = {c["expected_error"] for c in all_fixtures[fn]["cases"] if is_error(c)}
        assert cats, fn
    assert any(c.get("expected_error") == "singular"
               for c in all_fixtures["ForwardDynamics"]["cases"])


# ---- docstring outputs ----------------------------------------------------------------

DOC_T = [[0, 1, 0, -5], [1, 0, 0, 4], [0, 0, -1, 1.68584073], [0, 0, 0, 1]]
PROJ = [[0.67901136, 0.14894516, 0.71885945], [0.37320708, 0.77319584, -0.51272279],
        [-0.63218672, 0.61642804, 0.46942137]]
# (expected as printed in core.py's docstrings, absolute tolerance of the printed digits)
DOCSTRING_OUTPUTS = {
    "NearZero": ({"result": True}, 0),
    "Normalize": ({"result": [0.26726124, 0.53452248, 0.80178373]}, 1e-8),
    "RotInv": ({"result": [[0, 1, 0], [0, 0, 1], [1, 0, 0]]}, 0),
    "VecToso3": ({"result": [[0, -3, 2], [3, 0, -1], [-2, 1, 0]]}, 0),
    "so3ToVec": ({"result": [1, 2, 3]}, 0),
    "AxisAng3": ({"omghat": [0.26726124, 0.53452248, 0.80178373],
                  "theta": 3.7416573867739413}, 1e-8),
    "MatrixExp3": ({"result": [[-0.69492056, 0.71352099, 0.08929286],
                               [-0.19200697, -0.30378504, 0.93319235],
                               [0.69297817, 0.6313497, 0.34810748]]}, 1e-8),
    "MatrixLog3": ({"result": [[0, -1.20919958, 1.20919958], [1.20919958, 0, -1.20919958],
                               [-1.20919958, 1.20919958, 0]]}, 1e-8),
    "RpToTrans": ({"result": [[1, 0, 0, 1], [0, 0, -1, 2], [0, 1, 0, 5], [0, 0, 0, 1]]}, 0),
    "TransToRp": ({"R": [[1, 0, 0], [0, 0, -1], [0, 1, 0]], "p": [0, 0, 3]}, 0),
    "TransInv": ({"result": [[1, 0, 0, 0], [0, 0, 1, -3], [0, -1, 0, 0], [0, 0, 0, 1]]}, 0),
    "VecTose3": ({"result": [[0, -3, 2, 4], [3, 0, -1, 5], [-2, 1, 0, 6], [0, 0, 0, 0]]}, 0),
    "se3ToVec": ({"result": [1, 2, 3, 4, 5, 6]}, 0),
    "Adjoint": ({"result": [[1, 0, 0, 0, 0, 0], [0, 0, -1, 0, 0, 0], [0, 1, 0, 0, 0, 0],
                            [0, 0, 3, 1, 0, 0], [3, 0, 0, 0, 0, -1], [0, 0, 0, 0, 1, 0]]}, 0),
    "ScrewToAxis": ({"result": [0, 0, 1, 0, -3, 2]}, 0),
    "AxisAng6": ({"S": [1, 0, 0, 1, 2, 3], "theta": 1}, 0),
    "MatrixExp6": ({"result": [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]}, 5e-8),
    "MatrixLog6": ({"result": [[0, 0, 0, 0], [0, 0, -1.57079633, 2.35619449],
                               [0, 1.57079633, 0, 2.35619449], [0, 0, 0, 0]]}, 1e-8),
    "ProjectToSO3": ({"result": PROJ}, 1e-8),
    "ProjectToSE3": ({"result": [PROJ[0] + [1.2], PROJ[1] + [5.4], PROJ[2] + [3.6],
                                 [0, 0, 0, 1]]}, 1e-8),
    "DistanceToSO3": ({"result": 0.08835}, 1e-5),
    "DistanceToSE3": ({"result": 0.134931}, 1e-6),
    "TestIfSO3": ({"result": False}, 0),
    "TestIfSE3": ({"result": False}, 0),
    "FKinBody": ({"result": DOC_T}, 1e-8),
    "FKinSpace": ({"result": DOC_T}, 1e-8),
    "JacobianBody": ({"result": [[-0.04528405, 0.99500417, 0, 1],
                                 [0.74359313, 0.09304865, 0.36235775, 0],
                                 [-0.66709716, 0.03617541, -0.93203909, 0],
                                 [2.32586047, 1.66809, 0.56410831, 0.2],
                                 [-1.44321167, 2.94561275, 1.43306521, 0.3],
                                 [-2.06639565, 1.82881722, -1.58868628, 0.4]]}, 1e-8),
    "JacobianSpace": ({"result": [[0, 0.98006658, -0.09011564, 0.95749426],
                                  [0, 0.19866933, 0.4445544, 0.28487557],
                                  [1, 0, 0.89120736, -0.04528405],
                                  [0, 1.95218638, -2.21635216, -0.51161537],
                                  [0.2, 0.43654132, -2.43712573, 2.77535713],
                                  [0.2, 2.96026613, 3.23573065, 2.22512443]]}, 1e-8),
    "IKinBody": ({"thetalist": [1.57073819, 2.999667, 3.14153913], "success": True}, 1e-8),
    "IKinSpace": ({"thetalist": [1.57073783, 2.99966384, 3.1415342], "success": True}, 1e-8),
    "ad": ({"result": [[0, -3, 2, 0, 0, 0], [3, 0, -1, 0, 0, 0], [-2, 1, 0, 0, 0, 0],
                       [0, -6, 5, 0, -3, 2], [6, 0, -4, 3, 0, -1], [-5, 4, 0, -2, 1, 0]]}, 0),
    "InverseDynamics": ({"result": [74.69616155, -33.06766016, -3.23057314]}, 1e-8),
    "MassMatrix": ({"result": [[2.25433380e+01, -3.07146754e-01, -7.18426391e-03],
                               [-3.07146754e-01, 1.96850717e+00, 4.32157368e-01],
                               [-7.18426391e-03, 4.32157368e-01, 1.91630858e-01]]}, 1e-7),
    "VelQuadraticForces": ({"result": [0.26453118, -0.05505157, -0.00689132]}, 1e-8),
    "GravityForces": ({"result": [28.40331262, -37.64094817, -5.4415892]}, 1e-8),
    "EndEffectorForces": ({"result": [1.40954608, 1.85771497, 1.392409]}, 1e-8),
    "ForwardDynamics": ({"result": [-0.97392907, 25.58466784, -32.91499212]}, 1e-8),
    "EulerStep": ({"thetalist": [0.11, 0.12, 0.13], "dthetalist": [0.3, 0.35, 0.4]}, 1e-12),
    "CubicTimeScaling": ({"result": 0.216}, 1e-12),
    "QuinticTimeScaling": ({"result": 0.16308}, 1e-12),
    "JointTrajectory": ({"result": [[1, 0, 0, 1, 1, 0.2, 0, 1],
                                    [1.0208, 0.052, 0.0624, 1.0104, 1.104, 0.3872, 0.0936, 1],
                                    [1.0704, 0.176, 0.2112, 1.0352, 1.352, 0.8336, 0.3168, 1],
                                    [1.1296, 0.324, 0.3888, 1.0648, 1.648, 1.3664, 0.5832, 1],
                                    [1.1792, 0.448, 0.5376, 1.0896, 1.896, 1.8128, 0.8064, 1],
                                    [1.2, 0.5, 0.6, 1.1, 2, 2, 0.9, 1]]}, 1e-12),
    "ScrewTrajectory": ({"result": [
        [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]],
        [[0.904, -0.25, 0.346, 0.441], [0.346, 0.904, -0.25, 0.529],
         [-0.25, 0.346, 0.904, 1.601], [0, 0, 0, 1]],
        [[0.346, -0.25, 0.904, -0.117], [0.904, 0.346, -0.25, 0.473],
         [-0.25, 0.904, 0.346, 3.274], [0, 0, 0, 1]],
        [[0, 0, 1, 0.1], [1, 0, 0, 0], [0, 1, 0, 4.1], [0, 0, 0, 1]]]}, 5e-4),
    "CartesianTrajectory": ({"result": [
        [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]],
        [[0.937, -0.214, 0.277, 0.811], [0.277, 0.937, -0.214, 0],
         [-0.214, 0.277, 0.937, 1.651], [0, 0, 0, 1]],
        [[0.277, -0.214, 0.937, 0.289], [0.937, 0.277, -0.214, 0],
         [-0.214, 0.937, 0.277, 3.449], [0, 0, 0, 1]],
        [[0, 0, 1, 0.1], [1, 0, 0, 0], [0, 1, 0, 4.1], [0, 0, 0, 1]]]}, 5e-4),
    "ComputedTorque": ({"result": [133.00525246, -29.94223324, -3.03276856]}, 1e-8),
}


@pytest.mark.parametrize("fn", sorted(DOCSTRING_OUTPUTS))
def test_docstring_case_matches_printed_output(fn, all_fixtures):
    expected, tol = DOCSTRING_OUTPUTS[fn]
    docs = [c for c in all_fixtures[fn]["cases"] if "docstring" in c["flags"]]
    assert len(docs) == 1
    got = docs[0]["expected"]
    bad = rc.failures(got, expected, {"abs": tol + 1e-15, "rel": 0.0})
    assert not bad, bad[:5]


def test_docstring_cases_without_printed_output(all_fixtures):
    """The three docstrings without printed output: their example sizes."""
    sim = [c for c in all_fixtures["SimulateControl"]["cases"] if "docstring" in c["flags"]][0]
    assert len(sim["input"]["thetamatd"]) == 100 and sim["input"]["intRes"] == 8
    idt = [c for c in all_fixtures["InverseDynamicsTrajectory"]["cases"]
           if "docstring" in c["flags"]][0]
    assert len(idt["input"]["thetamat"]) == 1000
    fdt = [c for c in all_fixtures["ForwardDynamicsTrajectory"]["cases"]
           if "docstring" in c["flags"]][0]
    assert fdt["input"]["taumat"][0] == [3.63, -6.58, -5.57] and fdt["input"]["dt"] == 0.1


# ---- every ordinary case recomputes from the reference --------------------------------

@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_ordinary_cases_recompute(path):
    """Every case not flagged reference_defect or beyond_reference (and not an error case)
    is the reference's answer: a case whose expected value is not must carry one of the
    two flags and record reference_output."""
    fix = load(path)
    fn = path.stem
    problems = []
    for c in fix["cases"]:
        if is_error(c) or is_defect(c) or is_beyond(c):
            continue
        got = rc.run_reference(fn, c["input"])
        bad = rc.failures(got, c["expected"], tol_of(fix, c))
        if bad:
            problems.append(f"case {c['id']} ({c['comment']}): {bad[:3]}")
    assert not problems, "\n".join(problems[:10])


# ---- reference defects ----------------------------------------------------------------

DEFECTS = cases_where(is_defect)


def _same_recorded(a, b):
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(
            _same_recorded(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(
            _same_recorded(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return a == b or abs(a - b) <= 1e-12 * (1 + abs(a))
    return a == b


BEYOND = cases_where(is_beyond)


@pytest.mark.parametrize("fn,case", DEFECTS + BEYOND)
def test_defect_reference_output_is_current(fn, case):
    """reference_output is what the reference returns under the generator's canonical
    kernel (conformance/gen/kernels.py), the same on every x86-64 processor; a chaotic
    record (a reference that blows up) differs under this process's own arithmetic, so it
    is recomputed there, not here."""
    assert _same_recorded(gen_reference.call_ref_recorded(fn, case["input"]),
                          case["reference_output"])


@pytest.mark.parametrize("fn,case", DEFECTS)
def test_defect_reference_really_differs(fn, case):
    fix = load(FIXTURE_DIR / f"{fn}.json")
    ref = case["reference_output"]
    if is_error(case):
        assert "raised" in ref
        return
    if "raised" in ref:
        return
    try:
        got = rc.run_reference(fn, case["input"])
    except Exception:  # noqa: BLE001
        return
    assert rc.failures(got, case["expected"], tol_of(fix, case)), \
        "the reference is within tolerance: not a defect"


def _vee(m):
    return [m[2][1], m[0][2], m[1][0]]


def _check_log3(R, W, tol, flags):
    """exp(W) = R (mpmath's own expm), |θ| ≤ π, and at exact π the SPEC's branch."""
    Rm, Wm = rc.mpm(R), rc.mpm(W)
    err = rc.mp_max_abs(rc.mp_expm(Wm), Rm)
    assert err < 1e-13, f"exp(expected) differs from R by {mpmath.nstr(err, 3)}"
    w = _vee(W)
    theta = math.sqrt(sum(x * x for x in w))
    assert theta <= math.pi + 1e-12
    for i in range(3):
        assert abs(W[i][i]) == 0.0 and abs(W[i][(i + 1) % 3] + W[(i + 1) % 3][i]) < 1e-15
    if "exact_pi" in flags:
        assert abs(theta - math.pi) < 1e-12
        # branch: the first k in (3, 2, 1) with 1 + r_kk not near zero has ω_k > 0
        k = next(k for k in (2, 1, 0) if abs(1 + R[k][k]) >= 1e-6 or k == 0)
        assert w[k] > 0, f"branch: ω[{k}] = {w[k]} should be positive"


@pytest.mark.parametrize("fn,case", DEFECTS)
def test_defect_expected_independently_correct(fn, case):
    inp, exp, flags = case["input"], case.get("expected"), case["flags"]
    if fn == "MatrixLog3":
        _check_log3(inp["R"], exp["result"], case.get("tolerance"), flags)
    elif fn == "MatrixLog6":
        T, L = inp["T"], exp["result"]
        _check_log3([r[:3] for r in T[:3]], [r[:3] for r in L[:3]], None, flags)
        err = rc.mp_max_abs(rc.mp_expm(rc.mpm(L)), rc.mpm(T))
        assert err < 1e-13, f"exp(expected) differs from T by {mpmath.nstr(err, 3)}"
    elif fn == "Normalize":
        if all(v == 0 for v in inp["V"]):
            assert exp["result"] == [0.0] * len(inp["V"])
        else:  # a norm that overflows or underflows in the reference (SPEC §6 rule 3)
            assert not rc.failures(exp["result"], _scaled_unit(inp["V"])[0], TIGHT)
    elif fn == "AxisAng3":
        if all(v == 0 for v in inp["expc3"]):
            assert exp == {"omghat": [0.0, 0.0, 0.0], "theta": 0.0}
        else:
            u, n = _scaled_unit(inp["expc3"])
            assert not rc.failures(exp, {"omghat": u, "theta": n}, TIGHT)
    elif fn == "AxisAng6":
        v = inp["expc6"]
        _, nw = _scaled_unit(v[:3])
        theta = nw if nw >= 1e-6 else _scaled_unit(v[3:])[1]
        if theta == 0:
            assert exp == {"S": [0.0] * 6, "theta": 0.0}
        else:
            assert not rc.failures(exp, {"S": [x / theta for x in v], "theta": theta}, TIGHT)
    elif fn in ("MatrixExp3", "MatrixExp6"):
        # A finite rotation by a huge angle (SPEC §6 rule 4): mpmath's sin/cos at 1000 bits
        # of the double angle, on the axis-aligned unit axis.
        _check_large_angle_exp(fn, inp, exp)
    elif fn in ("ProjectToSO3", "ProjectToSE3"):
        mat = inp["mat"]
        A = [r[:3] for r in mat[:3]]
        got = [r[:3] for r in exp["result"][:3]]
        assert np.linalg.det(A) < 0  # the det(U Vᵀ) < 0 case
        horn = rc.horn_nearest_rotation(A)
        assert rc.mp_max_abs(horn, rc.mpm(got)) < 1e-12
        G = np.array(got)
        assert np.allclose(G.T @ G, np.eye(3), atol=1e-14) and np.linalg.det(G) > 0
        ref = np.array(case["reference_output"]["result"])[:3, :3]
        assert np.linalg.norm(np.array(A) - G) < np.linalg.norm(np.array(A) - ref) - 1e-6
        if fn == "ProjectToSE3":
            assert [r[3] for r in exp["result"][:3]] == [r[3] for r in mat[:3]]
            assert exp["result"][3] == [0.0, 0.0, 0.0, 1.0]
    elif fn in ("InverseDynamics", "InverseDynamicsTrajectory"):
        # The defect is the reference's MatrixExp6 cut-off at joint values below 1e-6: the
        # reference itself, with an exponential that has no cut-off, gives expected.
        assert "tiny_angle" in flags
        with rc.reference_without_exp_cutoff():
            got = rc.run_reference(fn, inp)
        bad = rc.failures(got, exp, {"abs": 1e-9, "rel": 1e-9})
        assert not bad, bad[:5]
    elif fn in ("ScrewTrajectory", "CartesianTrajectory") and not is_error(case):
        # The reference with SPEC §3's logarithm (and exact exponentials) gives expected;
        # the first and last frames are Xstart and Xend.
        assert "exact_pi" in flags
        with rc.reference_with_spec_logarithms():
            got = rc.run_reference(fn, inp)
        bad = rc.failures(got, exp, {"abs": 1e-9, "rel": 1e-9})
        assert not bad, bad[:5]
        frames = exp["result"]
        tol = {"abs": 1e-12, "rel": 1e-12}
        assert not rc.failures(frames[0], inp["Xstart"], tol)
        assert not rc.failures(frames[-1], inp["Xend"], tol)
    elif fn in ("JointTrajectory", "ScrewTrajectory", "CartesianTrajectory"):
        assert case["expected_error"] == "invalid_argument" and inp["N"] == 1
        assert case["reference_output"]["raised"].startswith("ZeroDivisionError")
    else:
        pytest.fail(f"no independent check for a {fn} defect")


TIGHT = {"abs": 1e-15, "rel": 1e-14}


def _scaled_unit(v):
    """v/|v| and |v| in float64, scaled by the largest magnitude so nothing overflows or
    underflows (a different route from the generator's mpmath)."""
    m = max(abs(x) for x in v)
    if m == 0:
        return [0.0] * len(v), 0.0
    w = [x / m for x in v]
    s = math.sqrt(sum(x * x for x in w))
    return [x / s for x in w], m * s


def _check_large_angle_exp(fn, inp, exp):
    m = inp["so3mat"] if fn == "MatrixExp3" else inp["se3mat"]
    w = [m[2][1], m[0][2], m[1][0]]
    k = [i for i in range(3) if w[i] != 0]
    assert len(k) == 1
    theta = abs(w[k[0]])
    assert theta > 1e100
    axis = [x / theta for x in w]
    with mpmath.workprec(1000):
        s = float(mpmath.sin(mpmath.mpf(theta)))
        c = float(mpmath.cos(mpmath.mpf(theta)))
    W = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    R = np.eye(3) + s * W + (1 - c) * W @ W
    got = np.array(exp["result"], dtype=float)
    assert np.allclose(got[:3, :3], R, rtol=0, atol=1e-15)
    if fn == "MatrixExp6":
        vt = np.array([r[3] for r in m[:3]])
        # |vθ/θ| ≈ 1e-160: the translation is vθ along the axis, the rest vanishes
        p = axis[k[0]] * vt[k[0]] * np.eye(3)[k[0]] * axis[k[0]]
        assert np.allclose(got[:3, 3], p, rtol=0, atol=1e-12)
        assert got[3].tolist() == [0.0, 0.0, 0.0, 1.0]


def _nonsymmetric(G):
    G = np.array(G, dtype=float)
    return np.abs(G - G.T).max() > 1e-3


def _symmetrised(inputs):
    out = dict(inputs)
    for k in ("Glist", "Gtildelist"):
        if k in out:
            out[k] = [(0.5 * (np.array(G) + np.array(G).T)).tolist() for G in out[k]]
    return out


@pytest.mark.parametrize("fn,case", BEYOND)
def test_beyond_reference_really_differs(fn, case):
    fix = load(FIXTURE_DIR / f"{fn}.json")
    ref = case["reference_output"]
    if is_error(case):
        assert "raised" not in ref, "the reference rejects it too: an ordinary error case"
        return
    if "raised" in ref:
        return
    got = rc.run_reference(fn, case["input"])
    assert rc.failures(got, case["expected"], tol_of(fix, case)), \
        "the reference gives expected: not beyond the reference"


@pytest.mark.parametrize("fn,case", BEYOND)
def test_beyond_expected_independently_correct(fn, case):
    inp, flags = case["input"], case["flags"]
    exp = case.get("expected")
    if any(_nonsymmetric(G) for k in ("Glist", "Gtildelist") for G in inp.get(k, [])):
        # SPEC §6 rule 2: the reference on the symmetric parts.
        assert not is_error(case)
        got = rc.run_reference(fn, _symmetrised(inp))
        bad = rc.failures(got, exp, {"abs": 1e-9, "rel": 1e-9})
        assert not bad, bad[:5]
    elif is_error(case):
        # SPEC §6 rule 1: a near-singular inertia the reference inverts anyway.
        assert case["expected_error"] == "singular" and "singular" in flags
        assert rc.aba_singular(inp["thetalist"], inp["Mlist"], inp["Glist"], inp["Slist"])
    elif "non_finite" in flags:
        # SPEC §6 rule 6: the NaN pattern the rule prescribes.
        result = rc.decode(exp["result"])
        if fn in ("MatrixLog3", "Normalize", "MatrixExp3"):
            assert all(math.isnan(x) for x in np.ravel(result))
        elif fn == "MatrixLog6":
            assert all(math.isnan(x) for x in np.ravel(result[:3]))
            assert result[3] == [0.0, 0.0, 0.0, 0.0]
        elif fn in ("DistanceToSO3", "DistanceToSE3"):
            assert math.isnan(result)
        else:
            pytest.fail(f"no rule for a non-finite {fn} case")
    elif fn in ("MatrixLog3", "MatrixLog6"):
        # SPEC §6 rule 5: an input that is not a rotation gets SPEC §3.4-3.5 as written.
        M = np.array(inp["R"] if fn == "MatrixLog3" else inp["T"], dtype=float)
        R = M[:3, :3]
        assert np.abs(R.T @ R - np.eye(3)).max() > 1e-3, "a rotation: not a rule-5 case"
        want = rc.spec_log3(R) if fn == "MatrixLog3" else rc.spec_log6(M)
        assert np.allclose(np.array(exp["result"]), want, rtol=0, atol=1e-12)
    else:
        pytest.fail(f"no independent check for a {fn} beyond_reference case")


def test_beyond_kinds_present(all_fixtures):
    """The decisions of docs/SPEC.md §6 that depart from the reference are all covered."""
    def count(fn, pred=lambda c: True):
        return sum(1 for c in all_fixtures[fn]["cases"] if is_beyond(c) and pred(c))
    for fn in ("ForwardDynamics", "ForwardDynamicsTrajectory", "SimulateControl"):
        assert count(fn, is_error) >= 5, fn  # near-singular inertias
    for fn in ("InverseDynamics", "MassMatrix", "VelQuadraticForces", "GravityForces",
               "ForwardDynamics", "InverseDynamicsTrajectory", "ForwardDynamicsTrajectory",
               "ComputedTorque", "SimulateControl"):
        assert count(fn, lambda c: not is_error(c)) >= 1, fn  # non-symmetric Glist
    for fn in ("MatrixLog3", "MatrixLog6", "DistanceToSO3", "DistanceToSE3"):
        assert count(fn, lambda c: "non_finite" in c["flags"]) >= 3, fn
    for fn in ("MatrixLog3", "MatrixLog6"):
        assert count(fn, lambda c: "non_finite" not in c["flags"]) >= 3, fn  # not rotations


@pytest.mark.parametrize("fn", ["ForwardDynamics", "ForwardDynamicsTrajectory",
                                "SimulateControl"])
def test_singularity_threshold(fn, all_fixtures):
    """docs/SPEC.md §2's threshold, recomputed independently: every singular case is at or
    below it, every ordinary case (the 1e-13 inertias just above it included) above."""
    checked = 0
    for c in all_fixtures[fn]["cases"]:
        inp = c["input"]
        th = inp["thetalist"]
        if c.get("expected_error") == "singular":
            assert rc.aba_singular(th, inp["Mlist"], inp["Glist"], inp["Slist"]), c["id"]
            checked += 1
        elif not is_error(c) and fn == "ForwardDynamics":
            assert not rc.aba_singular(th, inp["Mlist"], inp["Glist"], inp["Slist"]), c["id"]
            checked += 1
    assert checked >= 5


# ---- error cases ----------------------------------------------------------------------

@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_error_cases_well_formed(path):
    for c in load(path)["cases"]:
        if is_error(c):
            assert "expected" not in c and c["flags"][0] in ("error", "reference_defect",
                                                             "beyond_reference")
            if c["expected_error"] == "singular":
                assert "singular" in c["flags"]
