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
}

# N x n matrix inputs, whose "[]" means 0 rows: the column count (None: n, from Slist).
ROW_MATRICES = {
    "thetamat": None, "dthetamat": None, "ddthetamat": None, "taumat": None,
    "thetamatd": None, "dthetamatd": None, "ddthetamatd": None, "Ftipmat": 6,
}

NON_FINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}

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


def convert_inputs(function: str, raw: dict) -> dict:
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
    """(outputs as [(name, value)], None) or (None, (category, message)) for a package error."""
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
            if err is not None and err[0] is None:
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
    if function not in mr.FUNCTIONS:
        return run.error(path, f"unknown function '{function}'")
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
