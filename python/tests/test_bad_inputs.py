"""Bad inputs raise the package's exceptions or TypeError, never crash, for every argument of
every function: None, strings, arbitrary objects, ragged lists, complex numbers, wrong
shapes, and NaN / infinity in place of the values (which must either propagate or raise the
package's error for a domain argument).

Each function starts from a valid call (its first fixture case); one argument at a time is
replaced.
"""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import modern_robotics_rs as mr
from common import as_arrays, cases

ERRORS = (mr.ModernRoboticsError, TypeError)

BAD = {
    "None": None,
    "string": "1.0",
    "object": object(),
    "dict": {"a": 1},
    "ragged": [[1.0, 2.0], [3.0]],
    "ragged3": [[[1.0, 2.0]], [[3.0, 4.0], [5.0, 6.0]]],
    "complex": np.array([1 + 2j, 3.0]),
    "strings": np.array(["a", "b"]),
    "objects": np.array([1.0, None], dtype=object),
    "wrong_shape": np.zeros((7, 7)),
    "empty": np.zeros((0, 0, 0)),
    "deep": np.zeros((2, 2, 2, 2)),
}


def valid(name):
    found = cases(name, "docstring") or cases(name)
    return as_arrays(found[0]["input"])


CALLS = [(name, p) for name in mr.FUNCTIONS for p in inspect.signature(getattr(mr, name)).parameters]


@pytest.mark.parametrize("name,param", CALLS)
def test_each_bad_value_raises(name, param):
    kw = valid(name)
    f = getattr(mr, name)
    for what, bad in BAD.items():
        with pytest.raises(ERRORS) as info:
            f(**{**kw, param: bad})
        if what.startswith("ragged") or what in ("wrong_shape", "empty", "deep"):
            # a shape problem: DimensionMismatch (or InvalidArgument for an integer count)
            assert isinstance(info.value, (mr.DimensionMismatch, mr.InvalidArgument)), (what, info.value)
        if what in ("None", "string", "object", "dict", "complex", "strings", "objects"):
            assert isinstance(info.value, TypeError) or isinstance(info.value, mr.ModernRoboticsError), what
        assert name in str(info.value) or what == "dict" or isinstance(info.value, TypeError), str(info.value)


@pytest.mark.parametrize("name,param", CALLS)
def test_non_finite_values_propagate_or_raise(name, param):
    kw = valid(name)
    f = getattr(mr, name)
    v = kw[param]
    for x in (np.nan, np.inf, -np.inf):
        bad = np.full(np.shape(v), x) if isinstance(v, np.ndarray) else x
        try:
            out = f(**{**kw, param: bad})
        except mr.ModernRoboticsError as e:
            assert name in str(e)
            continue
        # a result: of the same structure as the valid call's
        ok = f(**kw)
        assert type(out) is type(ok)


def test_too_many_and_unknown_arguments():
    kw = valid("RotInv")
    with pytest.raises(TypeError):
        mr.RotInv(kw["R"], kw["R"])
    with pytest.raises(TypeError):
        mr.RotInv(Rotation=kw["R"])
    with pytest.raises(TypeError):
        mr.RotInv()


def test_huge_and_negative_counts_are_invalid_arguments():
    for N in (-1, 2 ** 70, -(2 ** 70), 1e300, float("nan"), 2.5):
        with pytest.raises(mr.InvalidArgument):
            mr.JointTrajectory([0.0], [1.0], 1.0, N, 3)
    with pytest.raises(mr.InvalidArgument):
        mr.JointTrajectory([0.0], [1.0], 1.0, 10 ** 18, 3)  # too large to allocate
    with pytest.raises(TypeError):
        mr.JointTrajectory([0.0], [1.0], 1.0, True, 3)
