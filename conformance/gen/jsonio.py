"""JSON writing: conversion of numpy values to plain JSON, the encoding of NaN/±inf as the
strings "NaN", "Infinity", "-Infinity", the pass rule used by the generator's own checks,
and the one-case-per-line rendering of a fixture file."""

import json
import math

import numpy as np

from .common import FILE_TOL, INT_PARAMS, NOTES


def jsonable(x):
    """numpy/python value → plain JSON value (floats kept at full precision)."""
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x)
    if isinstance(x, np.ndarray):
        if x.dtype == bool:
            return x.tolist()
        return np.asarray(x, dtype=float).tolist()
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    raise TypeError(f"cannot convert {type(x)} to JSON")


def input_json(name, value):
    """An input value as written to the file: integers only for N, method and intRes,
    every other number a float, NaN/±inf as the strings "NaN", "Infinity", "-Infinity"
    (already encoded strings are read back with float())."""
    v = jsonable(value)
    if name in INT_PARAMS:
        return v

    def fl(x):
        if isinstance(x, list):
            return [fl(y) for y in x]
        if isinstance(x, bool):
            return x
        return float(x)
    return encode_nonfinite(fl(v))


def encode_nonfinite(x):
    """Like jsonable, but NaN/±inf become the strings "NaN", "Infinity", "-Infinity"."""
    if isinstance(x, float):
        if math.isnan(x):
            return "NaN"
        if math.isinf(x):
            return "Infinity" if x > 0 else "-Infinity"
        return x
    if isinstance(x, list):
        return [encode_nonfinite(v) for v in x]
    if isinstance(x, dict):
        return {k: encode_nonfinite(v) for k, v in x.items()}
    return x


def decode_nonfinite(x):
    """The inverse of encode_nonfinite: "NaN", "Infinity", "-Infinity" become floats."""
    if isinstance(x, str) and x in ("NaN", "Infinity", "-Infinity"):
        return float(x)
    if isinstance(x, list):
        return [decode_nonfinite(v) for v in x]
    if isinstance(x, dict):
        return {k: decode_nonfinite(v) for k, v in x.items()}
    return x


def all_finite(x):
    if isinstance(x, bool):
        return True
    if isinstance(x, float):
        return math.isfinite(x)
    if isinstance(x, list):
        return all(all_finite(v) for v in x)
    if isinstance(x, dict):
        return all(all_finite(v) for v in x.values())
    return True


def violation(actual, expected, tol):
    """Largest excess of |a − e| over abs + rel·|e| (≤ 0 means pass); inf on any mismatch
    of shape or type, or a non-finite actual value where expected is finite. A NaN expected
    is matched only by NaN, an infinite one only by the same infinity."""
    if isinstance(expected, dict):
        if not isinstance(actual, dict) or set(actual) != set(expected):
            return math.inf
        return max([violation(actual[k], expected[k], tol) for k in expected] or [-1.0])
    if isinstance(expected, bool):
        return -1.0 if actual is expected else math.inf
    if isinstance(expected, list):
        if not isinstance(actual, list) or len(actual) != len(expected):
            return math.inf
        return max([violation(a, e, tol) for a, e in zip(actual, expected)] or [-1.0])
    if isinstance(actual, bool) or not isinstance(actual, (int, float)):
        return math.inf
    if isinstance(expected, float) and math.isnan(expected):
        return -1.0 if math.isnan(actual) else math.inf
    if isinstance(expected, float) and math.isinf(expected):
        return -1.0 if actual == expected else math.inf
    if not math.isfinite(actual):
        return math.inf
    return abs(actual - expected) - (tol["abs"] + tol["rel"] * abs(expected))


def scaled(tol, k):
    return {"abs": tol["abs"] * k, "rel": tol["rel"] * k}


def max_diff(a, b):
    """Largest elementwise |a − b| (inf on shape or boolean mismatch)."""
    if isinstance(a, dict):
        return max(max_diff(a[k], b[k]) for k in a) if set(a) == set(b) else math.inf
    if isinstance(a, bool) or isinstance(b, bool):
        return 0.0 if a is b else math.inf
    if isinstance(a, list):
        if not isinstance(b, list) or len(a) != len(b):
            return math.inf
        return max([max_diff(x, y) for x, y in zip(a, b)] or [0.0])
    d = abs(a - b)
    return d if d == d else math.inf


def render(fn, cases, source, tolerance=FILE_TOL, all_notes=NOTES, oracle=None):
    """The file's text; ``oracle`` (a function the reference does not have) names where
    its expected values come from, and its notes start with the "oracle" entry."""
    used = {f for c in cases for f in c["flags"]}
    if oracle is not None:
        used.add("oracle")
    notes = {k: v for k, v in all_notes.items() if k in used}
    head = {"format": 1, "function": fn}
    if oracle is not None:
        head["oracle"] = oracle
    head.update({"source": source, "tolerance": tolerance})
    if notes:
        head["notes"] = notes
    lines = ["{"]
    for k, v in head.items():
        lines.append(f" {json.dumps(k)}: {json.dumps(v, allow_nan=False)},")
    lines.append(' "cases": [')
    body = [json.dumps(c, allow_nan=False, separators=(",", ":")) for c in cases]
    lines.append(",\n".join("  " + b for b in body))
    lines.append(" ]")
    lines.append("}")
    return "\n".join(lines) + "\n"
