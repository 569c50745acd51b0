"""modern_robotics_rs as a drop-in for the reference: names, parameters, accepted inputs and
returned types and shapes, for all 47 functions.

Inputs are the fixture suite's (fixtures/<Function>.json, generated from the reference).
"""

from __future__ import annotations

import inspect

import matplotlib

matplotlib.use("Agg")

import modern_robotics as ref  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import modern_robotics_rs as mr  # noqa: E402
from common import as_arrays, cases  # noqa: E402


def structure(x):
    """What a result is made of: tuple/list nesting, array shapes, bool, number."""
    if isinstance(x, (bool, np.bool_)):
        return "bool"
    if isinstance(x, tuple):
        return ("tuple", tuple(structure(e) for e in x))
    if isinstance(x, list):
        return ("list", tuple(structure(e) for e in x))
    if isinstance(x, np.ndarray):
        return ("array", x.shape)
    if isinstance(x, (int, float, np.integer, np.floating)):
        return "number"
    return type(x).__name__


def arrays_of(x):
    if isinstance(x, (tuple, list)):
        return [a for e in x for a in arrays_of(e)]
    return [x] if isinstance(x, np.ndarray) else []


def same(a, b) -> bool:
    """Bit-identical results (NaN equal to NaN)."""
    if isinstance(a, (tuple, list)):
        return type(a) is type(b) and len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return isinstance(b, np.ndarray) and a.shape == b.shape and np.array_equal(a, b, equal_nan=True)
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (a != a and b != b)
    return a == b and type(a) is type(b)


def first_case(name):
    found = cases(name, "docstring") or cases(name)
    return found[0]


def test_the_47_functions_with_the_reference_parameters():
    assert len(mr.FUNCTIONS) == 47 == len(set(mr.FUNCTIONS))
    for name in mr.FUNCTIONS:
        ours = list(inspect.signature(getattr(mr, name)).parameters)
        theirs = list(inspect.signature(getattr(ref, name)).parameters)
        assert ours == theirs, name
        assert getattr(mr, name).__doc__, name


@pytest.mark.parametrize("name", mr.FUNCTIONS)
def test_returns_what_the_reference_returns(name):
    kw = as_arrays(first_case(name)["input"])
    ours = getattr(mr, name)(**kw)
    theirs = getattr(ref, name)(**as_arrays(first_case(name)["input"]))
    assert structure(ours) == structure(theirs)
    for a in arrays_of(ours):
        assert a.dtype == np.float64 and a.flags.c_contiguous
    if isinstance(theirs, (bool, np.bool_)):
        assert type(ours) is bool
    elif isinstance(theirs, (float, np.floating)):
        assert type(ours) is float
    if isinstance(theirs, tuple) and isinstance(theirs[-1], (bool, np.bool_)):
        assert type(ours[-1]) is bool


def integral(v) -> bool:
    return isinstance(v, np.ndarray) and v.size > 0 and np.all(np.isfinite(v)) and np.all(v == np.round(v))


@pytest.mark.parametrize("name", mr.FUNCTIONS)
def test_accepts_what_the_reference_accepts(name):
    """Keywords, positions, lists, int dtypes, Fortran order and strided views give the same
    bits as C-ordered float64 arrays."""
    case = first_case(name)
    params = list(inspect.signature(getattr(mr, name)).parameters)
    kw = as_arrays(case["input"])
    f = getattr(mr, name)
    base = f(**kw)
    assert same(f(*[kw[p] for p in params]), base)
    assert same(f(**case["input"]), base)  # nested lists
    fortran = {k: (np.asfortranarray(v) if isinstance(v, np.ndarray) else v) for k, v in kw.items()}
    assert same(f(**fortran), base)
    strided = {}
    for k, v in kw.items():
        if isinstance(v, np.ndarray):
            wide = np.repeat(v, 2, axis=-1) if v.ndim else v
            strided[k] = wide[..., ::2] if v.ndim else v
            assert v.ndim == 0 or not strided[k].flags.c_contiguous or v.shape[-1] <= 1
        else:
            strided[k] = v
    assert same(f(**strided), base)
    ints = {k: (v.astype(np.int64) if integral(v) else v) for k, v in kw.items()}
    ints = {k: (int(v) if isinstance(v, float) and v.is_integer() else v) for k, v in ints.items()}
    assert same(f(**ints), base)
    f32 = {k: (v.astype(np.float32) if isinstance(v, np.ndarray) and integral(v) else v)
           for k, v in kw.items()}
    assert same(f(**f32), base)  # integral values are exact in float32
    np_scalars = {k: (np.float64(v) if isinstance(v, float) else v) for k, v in kw.items()}
    assert same(f(**np_scalars), base)


def test_keyword_order_and_mixed_calls():
    case = first_case("FKinSpace")["input"]
    T = mr.FKinSpace(case["M"], case["Slist"], case["thetalist"])
    assert same(mr.FKinSpace(thetalist=case["thetalist"], Slist=case["Slist"], M=case["M"]), T)
    assert same(mr.FKinSpace(case["M"], thetalist=case["thetalist"], Slist=case["Slist"]), T)
    with pytest.raises(TypeError):
        mr.FKinSpace(case["M"], case["Slist"])
    with pytest.raises(TypeError):
        mr.FKinSpace(case["M"], case["Slist"], case["thetalist"], theta=1)


def test_exception_hierarchy():
    for cls in (mr.DimensionMismatch, mr.InvalidArgument, mr.Singular):
        assert issubclass(cls, mr.ModernRoboticsError)
        assert issubclass(cls, ValueError)
    assert issubclass(mr.ModernRoboticsError, ValueError)
    with pytest.raises(mr.DimensionMismatch, match="thetalist"):
        mr.FKinSpace(np.eye(4), np.zeros((6, 3)), [1.0, 2.0])
    with pytest.raises(mr.InvalidArgument, match="Tf"):
        mr.CubicTimeScaling(0, 0.5)
    with pytest.raises(mr.InvalidArgument, match="N = -1"):
        mr.JointTrajectory([0, 0], [1, 1], 1.0, -1, 3)
    with pytest.raises(mr.InvalidArgument, match="method"):
        mr.JointTrajectory([0, 0], [1, 1], 1.0, 5, 4)
    with pytest.raises(mr.InvalidArgument, match="N"):
        mr.ScrewTrajectory(np.eye(4), np.eye(4), 1.0, 4.5, 3)
    # An integral float N is what the reference's int(N) accepts.
    assert len(mr.ScrewTrajectory(np.eye(4), np.eye(4), 1.0, 4.0, 3)) == 4
    with pytest.raises(mr.Singular):
        mr.ForwardDynamics([0.0], [0.0], [1.0], [0, 0, -9.8], np.zeros(6),
                           [np.eye(4), np.eye(4)], [np.zeros((6, 6))],
                           np.array([[0, 0, 1, 0, 0, 0]]).T)


def test_fixture_error_cases_raise_their_category():
    """Every expected_error case of the suite raises the matching exception class."""
    classes = {"dimension_mismatch": mr.DimensionMismatch, "invalid_argument": mr.InvalidArgument,
               "singular": mr.Singular}
    count = 0
    for name in mr.FUNCTIONS:
        for case in cases(name, errors=True):
            kw = case["input"]
            for k in ("thetamat", "dthetamat", "ddthetamat", "taumat", "thetamatd",
                      "dthetamatd", "ddthetamatd", "Ftipmat"):
                if kw.get(k) == []:
                    cols = 6 if k == "Ftipmat" else np.array(kw.get("Slist", [[]] * 6)).shape[-1]
                    kw = {**kw, k: np.zeros((0, cols))}
            with pytest.raises(classes[case["expected_error"]]):
                getattr(mr, name)(**kw)
            count += 1
    assert count > 200


def test_nan_infinity_and_empty_chains():
    # NaN propagates (its exact pattern is the crate's, checked by the fixtures).
    log = mr.MatrixLog3(np.full((3, 3), np.nan))
    assert log.shape == (3, 3) and np.isnan(log).any()
    assert mr.TestIfSO3(np.full((3, 3), np.nan)) is False
    assert np.array_equal(mr.Normalize(np.zeros(3)), np.zeros(3))
    T = mr.FKinSpace(np.eye(4), np.zeros((6, 0)), [])
    assert T.shape == (4, 4) and np.array_equal(T, np.eye(4))
    assert mr.JacobianSpace(np.zeros((6, 0)), []).shape == (6, 0)
