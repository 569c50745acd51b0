"""The argument conversion's fast path (a native float64 array read through its strides; a
list or tuple of such frames; a flat list of floats) gives the same numbers, bit for bit, as
its general path (numpy.asarray and a cast) for every layout, and leaves the errors and
their messages to the general path.

A big-endian float64 array ('>f8') holds the same values but never takes the fast path, so
it is the general path's witness throughout.
"""

from __future__ import annotations

import modern_robotics as ref
import numpy as np
import pytest

import modern_robotics_rs as mr
from common import robot

RNG = np.random.default_rng(7)


def general(a):
    """The same values, on the general path."""
    return np.asarray(a, dtype=float).astype(">f8")


def unaligned(a):
    """A native float64 array with the values of `a` whose data is not 8-byte aligned."""
    a = np.ascontiguousarray(a, dtype=float)
    buf = bytearray(a.nbytes + 1)
    u = np.frombuffer(buf, dtype=float, count=a.size, offset=1).reshape(a.shape)
    u[...] = a
    assert not u.flags.aligned
    return u


def layouts(a):
    """`a` (float64) in every layout the fast path reads: C order, Fortran order, a strided
    view, a view with negative strides, read-only, unaligned."""
    a = np.ascontiguousarray(a, dtype=float)
    big = np.zeros(tuple(2 * d for d in a.shape))
    view = big[tuple(slice(None, None, 2) for _ in a.shape)]
    view[...] = a
    flipped = np.flip(np.ascontiguousarray(np.flip(a)))
    ro = a.copy()
    ro.flags.writeable = False
    out = {"C": a, "F": np.asfortranarray(a), "strided": view, "negative": flipped,
           "readonly": ro, "unaligned": unaligned(a)}
    for k, v in out.items():
        assert np.array_equal(v, a), k
    return out


@pytest.mark.filterwarnings("ignore::PendingDeprecationWarning")  # np.matrix
def test_fixed_size_matrix_arguments():
    T = mr.MatrixExp6(mr.VecTose3(RNG.uniform(-2, 2, 6)))
    want = mr.MatrixLog6(general(T))
    np.testing.assert_allclose(want, ref.MatrixLog6(T), atol=1e-9)
    for name, t in layouts(T).items():
        assert np.array_equal(mr.MatrixLog6(t), want), name
    assert np.array_equal(mr.MatrixLog6(T.tolist()), want)
    assert np.array_equal(mr.MatrixLog6(tuple(tuple(r) for r in T.tolist())), want)
    assert np.array_equal(mr.MatrixLog6([list(r) for r in T]), want)  # rows of np.float64
    # Ints among the floats, or rows that are arrays, take the general path and are cast.
    E = np.eye(4)
    E[0, 3] = 2.0
    ints = [[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    assert np.array_equal(mr.MatrixLog6(ints), mr.MatrixLog6(general(E)))
    assert np.array_equal(mr.MatrixLog6(list(T)), want)
    # An ndarray subclass (np.matrix is 2-D) takes the fast path too.
    assert np.array_equal(mr.MatrixLog6(np.asmatrix(T)), want)


def test_vector_arguments():
    w = RNG.uniform(-1, 1, 3)
    want = mr.VecToso3(general(w))
    np.testing.assert_allclose(want, ref.VecToso3(w), atol=0)
    for name, v in layouts(w).items():
        assert np.array_equal(mr.VecToso3(v), want), name
    for shaped in (w.reshape(3, 1), w.reshape(1, 3), np.asfortranarray(w.reshape(3, 1))):
        assert np.array_equal(mr.VecToso3(shaped), want)
    for seq in (w.tolist(), tuple(w.tolist()), [np.float64(x) for x in w]):
        assert np.array_equal(mr.VecToso3(seq), want)
    # Ints among the floats take the general path and are cast.
    assert np.array_equal(mr.VecToso3([1, 2.0, 3]), mr.VecToso3(general([1.0, 2.0, 3.0])))


def test_chain_arguments():
    r = robot("ur5")
    th = RNG.uniform(-np.pi, np.pi, 6)
    want = mr.FKinSpace(general(r["M"]), general(r["Slist"]), general(th))
    np.testing.assert_allclose(want, ref.FKinSpace(r["M"], r["Slist"], th), atol=1e-9)
    for name, s in layouts(r["Slist"]).items():
        for tname, t in layouts(th).items():
            assert np.array_equal(mr.FKinSpace(r["M"], s, t), want), (name, tname)
    assert np.array_equal(mr.FKinSpace(r["M"].tolist(), r["Slist"].tolist(), th.tolist()), want)
    # A joint vector longer than the flat-list fast path reads takes the general path.
    n = 80
    S = np.tile(np.array([[0.0, 0, 1, 0, 0, 0]]).T, (1, n))
    th = RNG.uniform(-0.1, 0.1, n)
    assert np.array_equal(mr.FKinSpace(np.eye(4), S, th.tolist()),
                          mr.FKinSpace(np.eye(4), general(S), general(th)))


def test_frame_lists():
    r = robot("ur5")
    th, dth, ddth = (RNG.uniform(-1, 1, 6) for _ in range(3))
    Ml, Gl = r["Mlist"], r["Glist"]

    def tau(ml, gl):
        return mr.InverseDynamics(th, dth, ddth, r["g"], np.zeros(6), ml, gl, r["Slist"])

    want = tau(general(Ml), general(Gl))
    np.testing.assert_allclose(want, ref.InverseDynamics(th, dth, ddth, r["g"], np.zeros(6),
                                                         Ml, Gl, r["Slist"]), atol=1e-9)
    forms = {
        "3-D array": (Ml, Gl),
        "3-D Fortran": (np.asfortranarray(Ml), np.asfortranarray(Gl)),
        "list of arrays": (list(Ml), list(Gl)),
        "tuple of arrays": (tuple(Ml), tuple(Gl)),
        "list of views": ([layouts(m)["strided"] for m in Ml], [layouts(g)["negative"] for g in Gl]),
        "nested lists": (Ml.tolist(), Gl.tolist()),
        "mixed dtypes": ([Ml[0].astype(">f8"), *Ml[1:]], list(Gl)),
    }
    for name, (ml, gl) in forms.items():
        assert np.array_equal(tau(ml, gl), want), name


def test_values_are_read_at_each_call():
    T = np.eye(4)
    first = mr.TransInv(T)
    T[0, 3] = 2.0
    assert not np.array_equal(mr.TransInv(T), first)
    assert mr.TransInv(T)[0, 3] == -2.0


def test_wrong_inputs_still_raise_the_general_paths_errors():
    r = robot("ur5")
    with pytest.raises(mr.DimensionMismatch, match=r"MatrixLog6: T must be 4x4 \(got shape \(3, 3\)\)"):
        mr.MatrixLog6(np.eye(3))
    with pytest.raises(mr.DimensionMismatch, match=r"VecToso3: omg must be a 3-vector \(got shape \(4,\)\)"):
        mr.VecToso3([1.0, 2.0, 3.0, 4.0])
    with pytest.raises(mr.DimensionMismatch, match="VecToso3: omg"):
        mr.VecToso3(np.zeros((3, 3)))
    with pytest.raises(mr.DimensionMismatch, match="Mlist"):
        mr.MassMatrix(np.zeros(6), [*r["Mlist"][:-1], np.eye(3)], r["Glist"], r["Slist"])
    with pytest.raises(mr.DimensionMismatch, match="Mlist"):
        mr.MassMatrix(np.zeros(6), list(r["Mlist"][:-1]), r["Glist"], r["Slist"])
    with pytest.raises(TypeError):
        mr.VecToso3([1.0, None, 3.0])
    with pytest.raises(mr.DimensionMismatch, match="MatrixLog6: T"):
        mr.MatrixLog6([[1.0, 0.0, 0.0, 0.0]] * 3 + [[0.0, 0.0, 1.0]])
    with pytest.raises(mr.DimensionMismatch, match=r"MatrixLog6: T must be 4x4 \(got shape \(4, 3\)\)"):
        mr.MatrixLog6([[1.0, 0.0, 0.0]] * 4)
    with pytest.raises(mr.DimensionMismatch):
        mr.FKinSpace(r["M"], r["Slist"], np.zeros(5))
