#!/usr/bin/env python3
"""mr_conformance_python: runs every fixture (format 1, docs/SPEC.md §4) through the Python
package ``modern_robotics_rs`` and reports every failing element.

    run.py [FIXTURE_DIR_OR_FILE] [--json OUT.json] [--quiet]

The rules are those of every runner (conformance/RUNNERS.md): every ``*.json`` file directly
inside the directory, in name order; ``format`` 1 and one of the 47 functions, else a run
error; unknown flags fail the case; per-case tolerance overriding the file's; element by
element ``|actual - expected| <= abs + rel*|expected|``, NaN matched only by NaN, an infinity
only by the same infinity; exact shapes (an N x n result with N = 0 matches ``[]``); booleans
equal; ``expected_error`` matched by the exception's category. Exit status 0 when at least
one case ran and every case passed, 1 otherwise, 2 for a usage error or an unwritable
``--json`` path.

The call is what a user writes: ``mr.<Function>(**inputs)`` with the fixture's inputs as
keyword arguments (the reference's parameter names), nested lists passed as they are (the
package converts them), the strings "NaN", "Infinity", "-Infinity" turned into floats, and
``[]`` for an N x n matrix turned into a 0 x n array (n from Slist, 6 for Ftipmat).

The five functions the reference does not have (``DERIVATIVE_FUNCTIONS``: the derivatives
of the dynamics, the Jacobians' time derivatives) are called the same way; their files name
an ``oracle`` and may be several per function (``<Function>.json``,
``<Function>.pinocchio.json``), all counted under the function.

Beyond the 47 reference files, as the Rust runner does: the files of the ``urdf/``
subdirectory (``RobotFromURDF``: the imported robot's n, M, Slist, Blist and limits, or the
rejection of a malformed document; ``RobotFromURDFStates``: FKinSpace, JacobianSpace,
InverseDynamics, MassMatrix and ForwardDynamics of the package on the imported robot at
every row of the state matrices) through ``mr.Robot.from_urdf``, then the property cases of
``ik/`` (``IKSolver``, format in conformance/ik/README.md) through ``mr.IkSolver``: the error
category, or success as expected, θ within the limits, the package's FKinSpace/FKinBody of θ
within the tolerance, and the nearby solution when one is given.
"""

from __future__ import annotations

import inspect
import json
import math
import os
import sys
from decimal import Decimal

import numpy as np

import modern_robotics_rs as mr

BACKEND = "python"

FLAGS = (
    "docstring", "random", "edge", "robot", "reference_defect", "error", "near_pi",
    "exact_pi", "tiny_angle", "zero_vector", "singular", "unreachable", "beyond_reference",
    "non_finite",
)
CATEGORIES = ("dimension_mismatch", "invalid_argument", "singular")
REL_FLOOR = 1e-3
MAX_ELEMENT_FAILURES = 10

# Output names of the functions that return several values (SPEC §4); the others: "result".
OUTPUTS = {
    "TransToRp": ("R", "p"),
    "AxisAng3": ("omghat", "theta"),
    "AxisAng6": ("S", "theta"),
    "IKinBody": ("thetalist", "success"),
    "IKinSpace": ("thetalist", "success"),
    "EulerStep": ("thetalist", "dthetalist"),
    "ForwardDynamicsTrajectory": ("thetamat", "dthetamat"),
    "SimulateControl": ("taumat", "thetamat"),
    "InverseDynamicsDerivatives": ("dtau_dtheta", "dtau_ddtheta"),
    "ForwardDynamicsDerivatives": ("dddtheta_dtheta", "dddtheta_ddtheta", "dddtheta_dtau"),
    "EulerStepDerivatives": ("A", "B"),
}

# Beyond the reference, called like the 47 (the package exports them under these names,
# returning tuples in the order of OUTPUTS, "result" as one array): the analytic derivatives
# of the dynamics and the Jacobians' time derivatives, whose fixtures name an "oracle"
# (<Function>.json from mpmath, <Function>.pinocchio.json from Pinocchio; SPEC §4).
DERIVATIVE_FUNCTIONS = ("InverseDynamicsDerivatives", "ForwardDynamicsDerivatives",
                        "EulerStepDerivatives", "JacobianSpaceDot", "JacobianBodyDot")

# N x n matrix inputs, whose "[]" means 0 rows: the column count (None: n, from Slist).
ROW_MATRICES = {
    "thetamat": None, "dthetamat": None, "ddthetamat": None, "taumat": None,
    "thetamatd": None, "dthetamatd": None, "ddthetamatd": None, "Ftipmat": 6,
}

NON_FINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}

# Beyond the reference: the URDF import (fixtures/urdf/) and the robust IK (fixtures/ik/).
URDF_FUNCTIONS = ("RobotFromURDF", "RobotFromURDFStates")
IK_FUNCTION = "IKSolver"
IK_FLAGS = ("robot", "random", "near", "body", "redundant", "continuous", "norms", "edge",
            "unreachable", "error")
# Slack on the tolerance check of the independent FK: the solver's FK and the package's
# FKinSpace/FKinBody may differ by rounding.
FK_SLACK = 1e-12

EXCEPTIONS = (
    (mr.DimensionMismatch, "dimension_mismatch"),
    (mr.InvalidArgument, "invalid_argument"),
    (mr.Singular, "singular"),
)


def rust_e(x: float) -> str:
    """A float as Rust's ``{:e}`` prints it (shortest round-trip digits: 1e-6, 1.5e-7)."""
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x == 0:
        return "-0e0" if math.copysign(1, x) < 0 else "0e0"
    sign, digits, exp = Decimal(repr(x)).normalize().as_tuple()
    d = "".join(map(str, digits))
    e = exp + len(d) - 1
    mant = d[0] + ("." + d[1:] if len(d) > 1 else "")
    return ("-" if sign else "") + f"{mant}e{e}"


def num_json(x: float):
    if math.isfinite(x):
        return x
    return "NaN" if math.isnan(x) else ("Infinity" if x > 0 else "-Infinity")


def number(v):
    """A JSON leaf as a float (the non-finite spellings included), or None."""
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str) and v in NON_FINITE:
        return NON_FINITE[v]
    return None


def shape_of(v) -> str:
    if isinstance(v, bool):
        return "boolean"
    if number(v) is not None:
        return "number"
    if isinstance(v, list):
        if not v:
            return "[]"
        inner = {shape_of(x) for x in v}
        if len(inner) == 1:
            return f"[{len(v)} x {inner.pop()}]"
        return f"[{len(v)} x mixed]"
    return type(v).__name__


class Fixture(Exception):
    """A problem with the fixture itself (missing input, non-numeric leaf)."""


def leaves(v, name):
    """The input with the non-finite spellings as floats; other strings are fixture errors."""
    if isinstance(v, list):
        return [leaves(x, name) for x in v]
    if isinstance(v, str):
        if v in NON_FINITE:
            return NON_FINITE[v]
        raise Fixture(f"input {name}: non-numeric leaf {json.dumps(v)}")
    if v is None or isinstance(v, dict):
        raise Fixture(f"input {name}: non-numeric leaf {json.dumps(v)}")
    return v


def parameters(function: str) -> list[str]:
    return list(inspect.signature(getattr(mr, function)).parameters)


def _opt_str(raw: dict, name: str):
    v = raw.get(name)
    if v is None or isinstance(v, str):
        return v
    raise Fixture(f"input {name} is not a string")


def convert_urdf_inputs(function: str, raw: dict) -> dict:
    """urdf (the document), base, tip and inertia (str or null); the state matrices as
    they are."""
    kwargs = {"urdf": _opt_str(raw, "urdf"), "base": _opt_str(raw, "base"),
              "tip": _opt_str(raw, "tip"), "inertia": _opt_str(raw, "inertia") or "strict"}
    if kwargs["urdf"] is None:
        raise Fixture("input 'urdf' is missing")
    if function == "RobotFromURDFStates":
        for name in ("thetamat", "dthetamat", "ddthetamat", "taumat"):
            if name not in raw:
                raise Fixture(f"input {name} missing")
            kwargs[name] = leaves(raw[name], name)
    return kwargs


def robot_from_urdf(urdf, base, tip, inertia):
    """The importer's outputs, as the fixtures name them (limits ±inf where unbounded)."""
    r = mr.Robot.from_urdf(urdf, base=base, tip=tip, inertia=inertia)
    return {"n": r.dof, "M": r.M, "Slist": r.Slist, "Blist": r.Blist, "lower": r.lower,
            "upper": r.upper, "velocity": r.velocity, "effort": r.effort}


def robot_from_urdf_states(urdf, base, tip, inertia, thetamat, dthetamat, ddthetamat, taumat):
    """The package's functions on the imported robot at every row of the state matrices."""
    r = mr.Robot.from_urdf(urdf, base=base, tip=tip, inertia=inertia)
    n = r.dof
    mats = []
    for name, v in (("thetamat", thetamat), ("dthetamat", dthetamat),
                    ("ddthetamat", ddthetamat), ("taumat", taumat)):
        try:
            a = np.zeros((0, n)) if v == [] else np.asarray(v, dtype=float)
        except (ValueError, TypeError) as e:
            raise Fixture(f"input {name}: not a matrix ({e})") from None
        if a.ndim != 2 or a.shape[1] != n:
            raise Fixture(f"input {name} has shape {a.shape} but the robot has {n} joints")
        mats.append(a)
    if len({a.shape[0] for a in mats}) != 1:
        raise Fixture("the state matrices have different numbers of rows")
    M, S, Ml, Gl, g = r.M, r.Slist, r.Mlist, r.Glist, r.g
    ftip = np.zeros(6)
    out = {"FKinSpace": [], "JacobianSpace": [], "InverseDynamics": [], "MassMatrix": [],
           "ForwardDynamics": []}
    for q, dq, ddq, tau in zip(*mats):
        out["FKinSpace"].append(mr.FKinSpace(M, S, q))
        out["JacobianSpace"].append(mr.JacobianSpace(S, q))
        out["InverseDynamics"].append(mr.InverseDynamics(q, dq, ddq, g, ftip, Ml, Gl, S))
        out["MassMatrix"].append(mr.MassMatrix(q, Ml, Gl, S))
        out["ForwardDynamics"].append(mr.ForwardDynamics(q, dq, tau, g, ftip, Ml, Gl, S))
    return out


URDF_CALLS = {"RobotFromURDF": robot_from_urdf, "RobotFromURDFStates": robot_from_urdf_states}


def convert_inputs(function: str, raw: dict) -> dict:
    if function in URDF_FUNCTIONS:
        return convert_urdf_inputs(function, raw)
    kwargs = {}
    for p in parameters(function):
        if p not in raw:
            raise Fixture(f"input {p} missing")
        kwargs[p] = leaves(raw[p], p)
    for name, cols in ROW_MATRICES.items():
        if name in kwargs and kwargs[name] == []:
            if cols is None:
                s = np.asarray(kwargs.get("Slist", []), dtype=float)
                cols = s.shape[1] if s.ndim == 2 else 0
            kwargs[name] = np.zeros((0, cols))
    return kwargs


def to_plain(x):
    """An output as JSON-like data: arrays as nested lists, lists of arrays as lists."""
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (list, tuple)):
        return [to_plain(y) for y in x]
    if isinstance(x, (int, float, np.floating, np.integer)):
        return float(x)
    return x


class CaseCheck:
    def __init__(self):
        self.failures: list[dict] = []
        self.suppressed = 0
        self.max_abs = 0.0
        self.max_rel = 0.0
        self.element_failures = 0

    def fail(self, kind, output, message):
        self.failures.append({"kind": kind, "output": output, "index": [], "actual": None,
                              "expected": None, "message": message})

    def passed(self):
        return not self.failures and self.suppressed == 0

    def element(self, output, index, a, e, tol):
        diff = abs(a - e)
        if math.isfinite(diff):
            self.max_abs = max(self.max_abs, diff)
            if abs(e) >= REL_FLOOR:
                self.max_rel = max(self.max_rel, diff / abs(e))
        if math.isnan(e):
            ok = math.isnan(a)
        elif math.isinf(e):
            ok = a == e
        else:
            ok = diff <= tol[0] + tol[1] * abs(e)
        if not ok:
            self.element_failures += 1
            if self.element_failures > MAX_ELEMENT_FAILURES:
                self.suppressed += 1
                return
            bound = tol[0] + tol[1] * abs(e)
            self.failures.append({
                "kind": "value", "output": output, "index": list(index),
                "actual": num_json(a), "expected": num_json(e),
                "message": f"|diff| = {rust_e(diff)} > {rust_e(bound)} "
                           f"(abs {rust_e(tol[0])} + rel {rust_e(tol[1])} * |expected|)"})

    def shape(self, output, index, actual, expected):
        self.failures.append({
            "kind": "shape", "output": output, "index": list(index), "actual": actual,
            "expected": shape_of(expected),
            "message": f"shape mismatch: actual {actual}, expected {shape_of(expected)}"})

    def compare(self, output, actual, expected, tol, at=()):
        if isinstance(actual, bool):
            if isinstance(expected, bool):
                if actual != expected:
                    self.failures.append({
                        "kind": "value", "output": output, "index": list(at), "actual": actual,
                        "expected": expected, "message": "booleans differ"})
            else:
                self.shape(output, at, "boolean", expected)
            return
        if isinstance(actual, float):
            e = number(expected)
            if e is None:
                self.shape(output, at, "number", expected)
            else:
                self.element(output, at, actual, e, tol)
            return
        # a list (vector, matrix, list of frames)
        if not isinstance(expected, list):
            self.shape(output, at, shape_of(actual), expected)
            return
        if len(actual) != len(expected):
            self.shape(output, at, shape_of(actual), expected)
            return
        # A shape mismatch anywhere inside is reported once, for the whole output.
        if shape_of(actual) != shape_of(expected) and not _numeric_same(actual, expected):
            self.shape(output, at, shape_of(actual), expected)
            return
        for i, (a, e) in enumerate(zip(actual, expected)):
            self.compare(output, a, e, tol, at + (i,))


def _numeric_same(a, e) -> bool:
    """Same nesting and lengths, treating every number (and non-finite spelling) alike."""
    if isinstance(a, list) and isinstance(e, list):
        return len(a) == len(e) and all(_numeric_same(x, y) for x, y in zip(a, e))
    if isinstance(a, bool) or isinstance(e, bool):
        return isinstance(a, bool) and isinstance(e, bool)
    return isinstance(a, float) and number(e) is not None


def parse_tol(v, base):
    if not isinstance(v, dict):
        raise Fixture("tolerance is not an object")
    out = list(base)
    for i, k in enumerate(("abs", "rel")):
        if k in v:
            x = v[k]
            if isinstance(x, bool) or not isinstance(x, (int, float)) or x < 0:
                raise Fixture(f"tolerance.{k} is not a non-negative number")
            out[i] = float(x)
    return tuple(out)


class Run:
    def __init__(self):
        self.files = 0
        self.stats: dict[str, dict] = {}
        self.failures: list[dict] = []
        self.errors: list[dict] = []

    def error(self, file, message):
        print(f"ERROR {file}: {message}", file=sys.stderr)
        self.errors.append({"file": file, "message": message})


def call(function, kwargs):
    """(outputs as [(name, value)], None) or (None, (category, message)) for a package error
    (category "fixture" for a problem of the fixture found during the call)."""
    if function in URDF_CALLS:
        try:
            named = URDF_CALLS[function](**kwargs)
        except Fixture as exc:
            return None, ("fixture", str(exc))
        except Exception as exc:  # noqa: BLE001 -- every exception is reported
            for cls, cat in EXCEPTIONS:
                if isinstance(exc, cls):
                    return None, (cat, str(exc))
            return None, (None, f"{type(exc).__name__}: {exc}")
        return [(k, to_plain(v)) for k, v in named.items()], None
    try:
        result = getattr(mr, function)(**kwargs)
    except Exception as exc:  # noqa: BLE001 -- every exception is reported
        for cls, cat in EXCEPTIONS:
            if isinstance(exc, cls):
                return None, (cat, str(exc))
        return None, (None, f"{type(exc).__name__}: {exc}")
    names = OUTPUTS.get(function)
    if names is None:
        return [("result", to_plain(result))], None
    if not isinstance(result, tuple) or len(result) != len(names):
        return [("result", to_plain(result))], None
    return [(n, to_plain(v)) for n, v in zip(names, result)], None


def run_case(run, file, function, case, file_tol):
    obj = case if isinstance(case, dict) else {}
    cid = obj.get("id")
    comment = obj.get("comment", "") if isinstance(obj.get("comment"), str) else ""
    check = CaseCheck()
    tol = file_tol
    flags_ok = True
    flags = obj.get("flags")
    if flags is not None:
        if isinstance(flags, list):
            for f in flags:
                if not (isinstance(f, str) and f in FLAGS):
                    flags_ok = False
                    check.fail("flag", None, f"unknown flag {json.dumps(f)}")
        else:
            flags_ok = False
            check.fail("fixture", None, '"flags" is not a list')
    if "tolerance" in obj:
        try:
            tol = parse_tol(obj["tolerance"], file_tol)
        except Fixture as e:
            check.fail("fixture", None, str(e))
    inp = obj.get("input")
    expected = obj.get("expected")
    expected_error = obj.get("expected_error")
    if not flags_ok:
        pass
    elif not isinstance(inp, dict):
        check.fail("fixture", None, '"input" missing or not an object')
    elif expected is not None and expected_error is not None:
        check.fail("fixture", None, 'both "expected" and "expected_error"')
    elif expected is None and expected_error is None:
        check.fail("fixture", None, 'neither "expected" nor "expected_error"')
    else:
        try:
            kwargs = convert_inputs(function, inp)
        except Fixture as e:
            check.fail("fixture", None, str(e))
        else:
            outs, err = call(function, kwargs)
            if err is not None and err[0] == "fixture":
                check.fail("fixture", None, err[1])
            elif err is not None and err[0] is None:
                check.fail("exception", None, f"the call raised {err[1]}")
            elif expected_error is not None:
                if expected_error not in CATEGORIES:
                    check.fail("fixture", None, f"unknown error category {json.dumps(expected_error)}")
                elif err is None:
                    check.fail("error", None,
                               f"expected error {json.dumps(expected_error)} but the call succeeded")
                elif err[0] != expected_error:
                    check.fail("error", None, f"expected error {expected_error}, got {err[0]}: {err[1]}")
            elif err is not None:
                check.fail("error", None, f"unexpected error {err[0]}: {err[1]}")
            elif not isinstance(expected, dict) or not expected:
                check.fail("fixture", None, '"expected" is not a non-empty object')
            else:
                got = dict(outs)
                for key, ev in expected.items():
                    if key in got:
                        check.compare(key, got[key], ev, tol)
                    else:
                        check.fail("fixture", key, f"{function} has no output '{key}' "
                                                   f"(outputs: {', '.join(n for n, _ in outs)})")

    st = run.stats.setdefault(function, {"cases": 0, "passed": 0, "failed": 0,
                                         "max_abs_err": 0.0, "max_rel_err": 0.0})
    st["cases"] += 1
    st["max_abs_err"] = max(st["max_abs_err"], check.max_abs)
    st["max_rel_err"] = max(st["max_rel_err"], check.max_rel)
    if check.passed():
        st["passed"] += 1
        return
    st["failed"] += 1
    for f in check.failures:
        idx = ", ".join(str(i) for i in f["index"])
        if f["output"] is None:
            what = ""
        elif not f["index"]:
            what = f" {f['output']}"
        else:
            what = f" {f['output']}[{idx}]"
        values = (f" actual {f['actual']} expected {f['expected']}"
                  if f["kind"] == "value" else "")
        print(f"FAIL {file} {function} case {json.dumps(cid)} ({json.dumps(comment)}){what}:{values} "
              f"tol(abs {rust_e(tol[0])}, rel {rust_e(tol[1])}) {f['kind']}: {f['message']}")
        run.failures.append({"file": file, "function": function, "id": cid, "comment": comment,
                             **f, "tolerance": {"abs": tol[0], "rel": tol[1]}})
    if check.suppressed:
        print(f"FAIL {file} {function} case {json.dumps(cid)} ({json.dumps(comment)}): "
              f"… and {check.suppressed} more failing elements")


def run_file(run, path):
    run.files += 1
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except OSError as e:
        return run.error(path, f"cannot read: {e}")
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        return run.error(path, f"not valid JSON: {e}")
    if not isinstance(doc, dict) or doc.get("format") != 1 or isinstance(doc.get("format"), bool):
        return run.error(path, 'not a format-1 fixture ("format": 1 missing)')
    function = doc.get("function")
    if not isinstance(function, str):
        return run.error(path, '"function" missing')
    if function in (IK_FUNCTION, "Subproblems", ANALYTIC_IK_FUNCTION):
        return run_ik_doc(run, path, doc)
    if function not in mr.FUNCTIONS and function not in URDF_FUNCTIONS \
            and function not in DERIVATIVE_FUNCTIONS:
        return run.error(path, f"unknown function '{function}'")
    if function in DERIVATIVE_FUNCTIONS and not callable(getattr(mr, function, None)):
        return run.error(path, f"modern_robotics_rs has no function '{function}'")
    base = (1e-6, 1e-6)
    try:
        file_tol = parse_tol(doc["tolerance"], base) if "tolerance" in doc else base
    except Fixture as e:
        return run.error(path, str(e))
    cases = doc.get("cases")
    if not isinstance(cases, list):
        return run.error(path, '"cases" missing or not a list')
    for case in cases:
        run_case(run, path, function, case, file_tol)


# --- the IK property cases (fixtures/ik/, conformance/ik/README.md) -----------------------

def ik_number(v):
    """A JSON leaf as a float: numbers and the non-finite spellings (any case), else None."""
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str):
        return {"nan": math.nan, "+nan": math.nan, "-nan": math.nan, "infinity": math.inf,
                "+infinity": math.inf, "inf": math.inf, "+inf": math.inf,
                "-infinity": -math.inf, "-inf": -math.inf}.get(v.lower())
    return None


def ik_nums(v, what):
    if not isinstance(v, list):
        raise Fixture(f"{what} missing or not a list")
    out = []
    for x in v:
        f = ik_number(x)
        if f is None:
            raise Fixture(f"{what}: {json.dumps(x)} is not a number")
        out.append(f)
    return out


def ik_limits(v, what, inf):
    """A limit list: null is ±inf (the sign of inf)."""
    if not isinstance(v, list):
        raise Fixture(f"{what} missing or not a list")
    return [inf if x is None else ik_nums([x], what)[0] for x in v]


def ik_matrix(v, what):
    if not isinstance(v, list):
        raise Fixture(f"{what} missing or not a list")
    rows = [ik_nums(r, what) for r in v]
    ncols = len(rows[0]) if rows else 0
    if any(len(r) != ncols for r in rows):
        raise Fixture(f"{what}: ragged rows")
    return np.array(rows, dtype=float).reshape(len(rows), ncols)


def ik_mat4(v, what):
    m = ik_matrix(v, what)
    if m.shape != (4, 4):
        raise Fixture(f"{what} is not 4x4")
    return m


def ik_options(v):
    """The case's options as IkSolver keywords, and the tolerance as ("components", t) or
    ("norms", eomg, ev)."""
    if not isinstance(v, dict):
        raise Fixture("options missing or not an object")
    tol = v.get("tolerance")
    if not isinstance(tol, dict):
        raise Fixture("options.tolerance missing")
    t, eomg, ev = (ik_number(tol[k]) if k in tol else None
                   for k in ("components", "eomg", "ev"))
    if t is not None and eomg is None and ev is None:
        kwargs, kind = {"tolerance": t}, ("components", t)
    elif t is None and eomg is not None and ev is not None:
        kwargs, kind = {"eomg": eomg, "ev": ev}, ("norms", eomg, ev)
    else:
        raise Fixture("options.tolerance: give components, or eomg and ev")
    mi = v.get("max_iterations")
    if mi is not None and (isinstance(mi, bool) or not isinstance(mi, int) or mi < 0):
        raise Fixture("options.max_iterations is not an integer")
    mt = v.get("max_time_s")
    if mt is not None:
        mt = ik_number(mt)
        if mt is None:
            raise Fixture("options.max_time_s is not a number")
    seed = v.get("seed")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        seed = 0
    kwargs.update(max_iterations=mi, max_time=mt, seed=seed)
    return kwargs, kind


def diff_relative(target, current):
    """The error of current against target in the target frame (KDL's diffRelative), from
    the package's MatrixLog3."""
    rd, r = target[:3, :3], current[:3, :3]
    w = mr.so3ToVec(mr.MatrixLog3(rd.T @ r))
    v = rd.T @ (current[:3, 3] - target[:3, 3])
    return [float(x) for x in (*w, *v)]


def ik_check_properties(check, exp, kind, form, M, screws, lower, upper, T, theta, report):
    want = exp.get("success") if isinstance(exp, dict) else None
    if not isinstance(want, bool):
        return check.fail("fixture", None, "expected.success missing")
    if report.success != want:
        check.fail("success", "success",
                   f"success {str(report.success).lower()} expected {str(want).lower()} "
                   f"(max error {rust_e(report.max_error)} after {report.iterations} "
                   f"iterations, {report.restarts} restarts)")
    for i, (t, lo, hi) in enumerate(zip(theta, lower, upper)):
        if not (lo <= t <= hi):
            check.fail("limits", "thetalist", f"theta[{i}] = {t} outside [{lo}, {hi}]")
    if not (want and report.success):
        return
    try:
        fk = (mr.FKinSpace if form == "space" else mr.FKinBody)(M, screws, theta)
    except Exception as exc:  # noqa: BLE001 -- every exception is reported
        check.fail("fk", None, f"FK of the answer failed: {exc}")
    else:
        e = diff_relative(T, fk)
        if kind[0] == "components":
            ok = all(abs(x) <= kind[1] + FK_SLACK for x in e)
        else:
            w, v = math.hypot(*e[:3]), math.hypot(*e[3:])
            ok = w <= kind[1] + FK_SLACK and v <= kind[2] + FK_SLACK
        check.max_abs = max(check.max_abs, max((abs(x) for x in e), default=0.0))
        if not ok:
            check.fail("fk", "thetalist", f"FK of the answer misses the target by {e}")
    if "thetalist_near" in exp:
        tol = ik_number(exp.get("near_tol"))
        tol = 1e-6 if tol is None else tol
        try:
            near = ik_nums(exp["thetalist_near"], "thetalist_near")
        except Fixture as err:
            return check.fail("fixture", None, str(err))
        if len(near) != len(theta):
            return check.fail("fixture", None, "thetalist_near has the wrong length")
        for i, (a, b) in enumerate(zip(theta, near)):
            if math.isnan(b):
                ok = math.isnan(a)
            elif math.isinf(b):
                ok = a == b
            else:
                ok = abs(a - b) <= tol
            if not ok:
                check.fail("near", "thetalist",
                           f"theta[{i}] = {a} is not the nearby solution {b} (tol {rust_e(tol)})")


def ik_case(case, check):
    flags = case.get("flags")
    if isinstance(flags, list):
        for f in flags:
            if not (isinstance(f, str) and f in IK_FLAGS):
                return check.fail("flag", None, f"unknown flag {json.dumps(f)}")
    inp = case.get("input")
    if not isinstance(inp, dict):
        return check.fail("fixture", None, '"input" missing')
    expected, expected_error = case.get("expected"), case.get("expected_error")
    try:
        form = inp.get("form")
        if form not in ("space", "body"):
            raise Fixture('form must be "space" or "body"')
        key = "Slist" if form == "space" else "Blist"
        screws = ik_matrix(inp.get(key), key)
        if screws.shape[0] == 0:
            screws = np.zeros((6, 0))
        M = ik_mat4(inp.get("M"), "M")
        lower = ik_limits(inp.get("lower"), "lower", -math.inf)
        upper = ik_limits(inp.get("upper"), "upper", math.inf)
        T = ik_mat4(inp.get("T"), "T")
        guess = ik_nums(inp.get("thetalist0"), "thetalist0")
        options, kind = ik_options(inp.get("options"))
    except Fixture as err:
        return check.fail("fixture", None, str(err))
    err = None
    try:
        solver = mr.IkSolver(screws, M, lower, upper, form=form, **options)
        theta, _, report = solver.solve(T, guess, report=True)
    except Exception as exc:  # noqa: BLE001 -- every exception is reported
        for cls, cat in EXCEPTIONS:
            if isinstance(exc, cls):
                err = (cat, str(exc))
                break
        else:
            return check.fail("exception", None, f"the call raised {type(exc).__name__}: {exc}")
    if err is not None and expected is None and expected_error is not None:
        if expected_error not in CATEGORIES:
            check.fail("fixture", None, f"unknown error category {json.dumps(expected_error)}")
        elif err[0] != expected_error:
            check.fail("error", None, f"expected error {expected_error}, got {err[0]}: {err[1]}")
    elif err is None and expected is None and expected_error is not None:
        check.fail("error", None,
                   f"expected error {json.dumps(expected_error)} but the call succeeded")
    elif err is not None and expected is not None and expected_error is None:
        check.fail("error", None, f"unexpected error {err[0]}: {err[1]}")
    elif err is None and expected is not None and expected_error is None:
        ik_check_properties(check, expected, kind, form, M, screws, lower, upper, T,
                            [float(x) for x in theta], report)
    else:
        check.fail("fixture", None, 'give exactly one of "expected" and "expected_error"')


# ---------------------------------------------------------------------------------------
# The analytic IK fixtures (fixtures/ik/Subproblems.json, kind "subproblem_solutions", and
# fixtures/ik/IKinAnalytic.json, kind "ik_all_solutions"; conformance/ik/README.md,
# "Analytic IK"). Subproblems: the error category, or the same number of angles (pairs),
# each expected one matched by a distinct returned one modulo 2π within 1e-9, equal flags.
# IKinAnalytic: the error category, or the family; the exact solutions one-to-one with the
# expected set (modulo 2π within 1e-6, equal flags; within_limits is computed from the
# returned angles, Python's solve does not return it); every exact one meets T within 1e-9
# by FKinSpace/FKinBody; with a reference, non-decreasing distance; unreachable: at least
# one solution, none exact.

ANALYTIC_FLAGS = ("random", "edge", "error", "non_finite", "robot", "body", "limits",
                  "singular", "unreachable")
SUBPROBLEMS = ("Subproblem1", "Subproblem2", "Subproblem3", "Subproblem4")
ANALYTIC_IK_FUNCTION = "IKinAnalytic"


def _adiff(a, b):
    d = (a - b) % (2 * math.pi)
    return min(d, 2 * math.pi - d)


def _close_mod(a, b, tol):
    return len(a) == len(b) and all(_adiff(x, y) <= tol for x, y in zip(a, b))


def _matching(n, m, ok):
    used = [False] * m

    def go(i):
        if i == n:
            return True
        for j in range(m):
            if not used[j] and ok(i, j):
                used[j] = True
                if go(i + 1):
                    return True
                used[j] = False
        return False
    return go(0)


def _category(exc):
    for cls, cat in EXCEPTIONS:
        if isinstance(exc, cls):
            return cat
    return None


def _flags_ok(case, check):
    for f in case.get("flags") or []:
        if not (isinstance(f, str) and f in ANALYTIC_FLAGS):
            check.fail("flag", None, f"unknown flag {json.dumps(f)}")
            return False
    return True


def _arg(v):
    """a fixture value: a number, a NaN/∞ string, or a list of them"""
    if isinstance(v, list):
        return [_arg(x) for x in v]
    x = ik_number(v)
    if x is None:
        raise Fixture(f"{v!r} is not a number")
    return x


def _error_result(check, case, err):
    want = case.get("expected_error")
    if want is not None:
        if err is None:
            check.fail("error", None, f"expected error {json.dumps(want)} but the call succeeded")
        elif err[0] != want:
            check.fail("error", None, f"expected error {want}, got {err[0]}: {err[1]}")
        return True
    if err is not None:
        check.fail("error", None, f"unexpected error {err[0]}: {err[1]}")
        return True
    return False


def sp_case(case, fn, check):
    if not _flags_ok(case, check):
        return
    inp = case.get("input")
    if not isinstance(inp, dict):
        return check.fail("fixture", None, '"input" missing')
    keys = {"Subproblem1": ("omega", "q", "p", "target"),
            "Subproblem2": ("omega1", "omega2", "q", "p", "target"),
            "Subproblem3": ("omega", "q", "p", "target", "delta"),
            "Subproblem4": ("omega", "q", "h", "p", "d")}[fn]
    try:
        args = [_arg(inp[k]) for k in keys]
    except (KeyError, Fixture) as e:
        return check.fail("fixture", None, f"bad input: {e}")
    err, out = None, None
    try:
        out = getattr(mr, fn)(*args)
    except Exception as exc:  # noqa: BLE001 -- every exception is reported
        cat = _category(exc)
        if cat is None:
            return check.fail("exception", None, f"the call raised {type(exc).__name__}: {exc}")
        err = (cat, str(exc))
    if _error_result(check, case, err):
        return
    exp = case.get("expected") or {}
    angles, exact, cont = out
    a = np.asarray(angles, dtype=float)
    got = [list(map(float, r)) for r in a.reshape(-1, 2)] if fn == "Subproblem2" else \
        [[float(x)] for x in a.ravel()]
    want = [list(map(float, p)) for p in exp["pairs"]] if "pairs" in exp else \
        [[float(x)] for x in exp.get("angles", [])]
    if len(got) != len(want):
        check.fail("count", "angles", f"{len(got)} solutions, expected {len(want)}: got {got}, "
                                      f"expected {want}")
    elif not _matching(len(want), len(got), lambda i, j: _close_mod(want[i], got[j], 1e-9)):
        check.fail("value", "angles", f"got {got}, expected {want} (modulo 2π, 1e-9)")
    for k, v in (("exact", bool(exact)), ("continuum", bool(cont))):
        if exp.get(k) is not v:
            check.fail("flag", k, f"{k} = {v}, expected {exp.get(k)}")


def aik_case(case, check):
    if not _flags_ok(case, check):
        return
    inp = case.get("input")
    if not isinstance(inp, dict):
        return check.fail("fixture", None, '"input" missing')
    try:
        form = inp.get("form")
        if form not in ("space", "body"):
            raise Fixture('form must be "space" or "body"')
        key = "Slist" if form == "space" else "Blist"
        screws = np.array(_arg(inp[key]), dtype=float)
        M = np.array(_arg(inp["M"]), dtype=float)
        T = np.array(_arg(inp["T"]), dtype=float)
        n = screws.shape[1] if screws.ndim == 2 else 0
        lower = None if "lower" not in inp else ik_limits(inp.get("lower"), "lower", -math.inf)
        upper = None if "upper" not in inp else ik_limits(inp.get("upper"), "upper", math.inf)
        ref = None if "reference" not in inp else np.array(_arg(inp["reference"]), dtype=float)
        wlo = bool(inp.get("within_limits_only", False))
        kw = {} if "tolerance" not in inp else {"tolerance": float(_arg(inp["tolerance"]))}
    except (KeyError, Fixture, ValueError) as e:
        return check.fail("fixture", None, f"bad input: {e}")
    err = None
    try:
        solver = mr.AnalyticIkSolver(screws, M, lower, upper, form=form, **kw)
        theta, exact, cont = solver.solve(T, reference=ref, within_limits=wlo)
        family = solver.family
    except Exception as exc:  # noqa: BLE001 -- every exception is reported
        cat = _category(exc)
        if cat is None:
            return check.fail("exception", None, f"the call raised {type(exc).__name__}: {exc}")
        err = (cat, str(exc))
    if _error_result(check, case, err):
        return
    exp = case.get("expected") or {}
    if "family" in exp and exp["family"] != family:
        check.fail("family", "family", f"family {family}, expected {exp['family']}")
    theta = np.asarray(theta, dtype=float).reshape(-1, 6)
    lo = np.full(n, -math.inf) if lower is None else np.asarray(lower, float)
    hi = np.full(n, math.inf) if upper is None else np.asarray(upper, float)
    sols = []
    for k in range(theta.shape[0]):
        th = theta[k]
        wl = bool(np.all((th >= lo) & (th <= hi)))
        sols.append((list(map(float, th)), bool(exact[k]), bool(cont[k]), wl))
        if exact[k]:
            F = mr.FKinSpace(M, screws, th) if form == "space" else mr.FKinBody(M, screws, th)
            e = float(np.max(np.abs(np.asarray(F) - T)))
            check.max_abs = max(check.max_abs, e)
            if not e <= 1e-9:
                check.fail("fk", "theta", f"solution {k} is flagged exact but FK misses T by {e}")
        if wlo and not wl:
            check.fail("limits", "theta", f"solution {k} outside the limits in a within_limits query")
    if ref is not None:
        d = [float(np.linalg.norm(np.asarray(s[0]) - ref)) for s in sols]
        if any(b < a - 1e-12 for a, b in zip(d, d[1:])):
            check.fail("order", None, f"not sorted by distance to the reference: {d}")
    if exp.get("unreachable") is True:
        if not sols:
            check.fail("count", None, "an unreachable target gave no solution")
        if any(s[1] for s in sols):
            check.fail("flag", "exact", "an unreachable target gave an exact solution")
        return
    if len(sols) > 8:
        check.fail("count", "solutions", f"{len(sols)} solutions (at most 8)")
    want = exp.get("solutions", [])
    got = [s for s in sols if s[1]]
    if len(got) != len(want):
        return check.fail("count", "solutions", f"{len(got)} exact solutions, expected "
                                                f"{len(want)}: got {[g[0] for g in got]}")

    def ok(i, j):
        w, g = want[i], got[j]
        return _close_mod(w["theta"], g[0], 1e-6) and \
            (w["exact"], w["continuum"], w["within_limits"]) == g[1:]
    if not _matching(len(want), len(got), ok):
        for i, w in enumerate(want):
            if not any(ok(i, j) for j in range(len(got))):
                near = [j for j in range(len(got)) if _close_mod(w["theta"], got[j][0], 1e-6)]
                why = (f"matched by angle to {near[0]} but the flags (exact, continuum, "
                       f"within_limits) are {got[near[0]][1:]}") if near else \
                    f"no returned exact solution within 1e-6 (mod 2π): got {[g[0] for g in got]}"
                check.fail("value", "solutions", f"expected solution {i} {w['theta']}: {why}")
        if check.passed():
            check.fail("value", "solutions", "no one-to-one matching of the solutions")


def run_analytic_doc(run, file, doc):
    cases = doc.get("cases")
    if not isinstance(cases, list):
        return run.error(file, '"cases" missing or not a list')
    sub = doc.get("kind") == "subproblem_solutions"
    for case in cases:
        obj = case if isinstance(case, dict) else {}
        cid = obj.get("id")
        comment = obj.get("comment") if isinstance(obj.get("comment"), str) else ""
        check = CaseCheck()
        if sub:
            fn = obj.get("function")
            if fn not in SUBPROBLEMS:
                check.fail("fixture", None, f"unknown function {json.dumps(fn)}")
                fn = "Subproblems"
            else:
                sp_case(obj, fn, check)
        else:
            fn = ANALYTIC_IK_FUNCTION
            aik_case(obj, check)
        st = run.stats.setdefault(fn, {"cases": 0, "passed": 0, "failed": 0,
                                       "max_abs_err": 0.0, "max_rel_err": 0.0})
        st["cases"] += 1
        st["max_abs_err"] = max(st["max_abs_err"], check.max_abs)
        if check.passed():
            st["passed"] += 1
            continue
        st["failed"] += 1
        for f in check.failures:
            print(f"FAIL {file} {fn} case {json.dumps(cid)} ({json.dumps(comment)}) "
                  f"{f['kind']}: {f['message']}")
            run.failures.append({"file": file, "function": fn, "id": cid,
                                 "comment": comment, **f,
                                 "tolerance": {"abs": 0.0, "rel": 0.0}})


def run_ik_doc(run, file, doc):
    """The cases of one IK property document, reported as the function IKSolver (the
    analytic IK documents by their kind, as Subproblem1..4 and IKinAnalytic)."""
    if doc.get("kind") in ("subproblem_solutions", "ik_all_solutions"):
        return run_analytic_doc(run, file, doc)
    if doc.get("kind") != "ik_properties":
        return run.error(file, 'an IKSolver fixture needs "kind": "ik_properties"')
    cases = doc.get("cases")
    if not isinstance(cases, list):
        return run.error(file, '"cases" missing or not a list')
    for case in cases:
        obj = case if isinstance(case, dict) else {}
        cid = obj.get("id")
        comment = obj.get("comment") if isinstance(obj.get("comment"), str) else ""
        check = CaseCheck()
        ik_case(obj, check)
        st = run.stats.setdefault(IK_FUNCTION, {"cases": 0, "passed": 0, "failed": 0,
                                                "max_abs_err": 0.0, "max_rel_err": 0.0})
        st["cases"] += 1
        st["max_abs_err"] = max(st["max_abs_err"], check.max_abs)
        if check.passed():
            st["passed"] += 1
            continue
        st["failed"] += 1
        for f in check.failures:
            print(f"FAIL {file} {IK_FUNCTION} case {json.dumps(cid)} ({json.dumps(comment)}) "
                  f"{f['kind']}: {f['message']}")
            run.failures.append({"file": file, "function": IK_FUNCTION, "id": cid,
                                 "comment": comment, **f,
                                 "tolerance": {"abs": 0.0, "rel": 0.0}})


def run_ik_dir(run, fixtures):
    """Every *.json of fixtures/ik/ (when it exists) as an IK property document."""
    sub = os.path.join(fixtures, "ik")
    if not os.path.isdir(sub):
        return
    for f in sorted(os.path.join(sub, x) for x in os.listdir(sub)
                    if x.endswith(".json") and os.path.isfile(os.path.join(sub, x))):
        run.files += 1
        try:
            with open(f, encoding="utf-8") as fh:
                doc = json.load(fh)
        except (OSError, json.JSONDecodeError) as e:
            run.error(f, f"cannot read: {e}")
            continue
        if not isinstance(doc, dict):
            run.error(f, "cannot read: not a JSON object")
            continue
        run_ik_doc(run, f, doc)


def usage():
    print("usage: run.py [FIXTURE_DIR_OR_FILE] [--json OUT.json] [--quiet]", file=sys.stderr)
    sys.exit(2)


def main(argv):
    fixtures, out, quiet, positional = "fixtures", None, False, 0
    it = iter(argv)
    for a in it:
        if a == "--json":
            out = next(it, None)
            if out is None:
                usage()
        elif a in ("--quiet", "-q"):
            quiet = True
        elif a.startswith("-"):
            usage()
        else:
            positional += 1
            if positional > 1:
                usage()
            fixtures = a
    run = Run()
    if os.path.isfile(fixtures):
        files = [fixtures]
    elif os.path.isdir(fixtures):
        files = sorted(os.path.join(fixtures, f) for f in os.listdir(fixtures)
                       if f.endswith(".json") and os.path.isfile(os.path.join(fixtures, f)))
        if not files:
            run.error(fixtures, "no *.json fixture files")
    else:
        files = []
        run.error(fixtures, f"cannot read {fixtures}")
    for f in files:
        run_file(run, f)
    if files and os.path.isdir(fixtures):
        # Beyond the reference: robots imported from URDF (urdf/), then the IK property
        # cases (ik/), each run when its directory exists.
        urdf_dir = os.path.join(fixtures, "urdf")
        if os.path.isdir(urdf_dir):
            for f in sorted(os.path.join(urdf_dir, x) for x in os.listdir(urdf_dir)
                            if x.endswith(".json") and os.path.isfile(os.path.join(urdf_dir, x))):
                run_file(run, f)
        run_ik_dir(run, fixtures)
    cases = sum(s["cases"] for s in run.stats.values())
    passed = sum(s["passed"] for s in run.stats.values())
    failed = cases - passed
    if cases == 0 and not run.errors:
        run.error(fixtures, "no cases")
    if not quiet:
        for name in sorted(run.stats):
            s = run.stats[name]
            print(f"{name:<28} {s['cases']:>5} cases {s['passed']:>5} passed {s['failed']:>5} failed"
                  f"  max abs {s['max_abs_err']:.2e}  max rel {s['max_rel_err']:.2e}")
    print(f"{BACKEND}: {run.files} files, {cases} cases, {passed} passed, {failed} failed, "
          f"{len(run.errors)} errors")
    if out:
        doc = {"backend": BACKEND, "fixtures": fixtures,
               "summary": {"files": run.files, "cases": cases, "passed": passed,
                           "failed": failed, "errors": len(run.errors)},
               "functions": run.stats, "failures": run.failures, "errors": run.errors}
        try:
            d = os.path.dirname(out)
            if d:
                os.makedirs(d, exist_ok=True)
            with open(out, "w", encoding="utf-8") as fh:
                json.dump(doc, fh, indent=2, allow_nan=False, default=str)
                fh.write("\n")
        except (OSError, ValueError) as e:
            print(f"ERROR cannot write {out}: {e}", file=sys.stderr)
            sys.exit(2)
    sys.exit(0 if failed == 0 and not run.errors else 1)


if __name__ == "__main__":
    main(sys.argv[1:])
