"""Shared helpers of the package tests: fixture inputs as keyword arguments."""

from __future__ import annotations

import json
import math
import os

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FIXTURES = os.path.join(ROOT, "fixtures")

NON_FINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


def _leaves(v):
    if isinstance(v, list):
        return [_leaves(x) for x in v]
    return NON_FINITE.get(v, v) if isinstance(v, str) else v


def fixture(function: str) -> dict:
    with open(os.path.join(FIXTURES, f"{function}.json"), encoding="utf-8") as f:
        return json.load(f)


def cases(function: str, flag: str | None = None, errors: bool = False) -> list[dict]:
    """The fixture cases of a function (inputs with NaN/Infinity spelled as floats)."""
    out = []
    for c in fixture(function)["cases"]:
        if ("expected_error" in c) != errors:
            continue
        if flag is not None and flag not in c.get("flags", []):
            continue
        out.append({**c, "input": {k: _leaves(v) for k, v in c["input"].items()}})
    return out


def as_arrays(inputs: dict) -> dict:
    """Nested lists as float64 arrays; numbers as they are."""
    return {k: (np.array(v, dtype=float) if isinstance(v, list) else v) for k, v in inputs.items()}


def robot(name: str) -> dict:
    with open(os.path.join(FIXTURES, "robots", f"{name}.json"), encoding="utf-8") as f:
        d = json.load(f)
    return {k: np.array(d[k], dtype=float) for k in ("M", "Slist", "Mlist", "Glist", "g")}
