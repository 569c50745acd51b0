"""Model and its batched methods: agreement with the free functions, batched results
bit-identical to the per-state methods (on 1, 2 and all threads), out= arrays, errors."""

from __future__ import annotations

import threading

import numpy as np
import pytest

import modern_robotics_rs as mr
from common import robot

RNG = np.random.default_rng(20240611)


@pytest.fixture(scope="module", params=["ur5", "panda"])
def arm(request):
    r = robot(request.param)
    r["model"] = mr.Model(r["M"], r["Slist"], r["Mlist"], r["Glist"])
    r["n"] = r["Slist"].shape[1]
    return r


def states(n, count):
    return (RNG.uniform(-np.pi, np.pi, (count, n)), RNG.uniform(-2, 2, (count, n)),
            RNG.uniform(-5, 5, (count, n)))


def test_model_matches_the_free_functions(arm):
    m, n = arm["model"], arm["n"]
    assert m.dof == n and repr(m) == f"Model(dof={n})"
    ftip = np.array([0.1, -0.2, 0.3, 1.0, -2.0, 3.0])
    for th, dth, x in zip(*states(n, 5)):
        np.testing.assert_allclose(m.fkin_space(th), mr.FKinSpace(arm["M"], arm["Slist"], th),
                                   atol=1e-12)
        np.testing.assert_allclose(m.jacobian_space(th), mr.JacobianSpace(arm["Slist"], th),
                                   atol=1e-12)
        args = (arm["g"], ftip, arm["Mlist"], arm["Glist"], arm["Slist"])
        np.testing.assert_allclose(m.inverse_dynamics(th, dth, x, arm["g"], ftip),
                                   mr.InverseDynamics(th, dth, x, *args), atol=1e-9, rtol=1e-9)
        np.testing.assert_allclose(m.mass_matrix(th),
                                   mr.MassMatrix(th, arm["Mlist"], arm["Glist"], arm["Slist"]),
                                   atol=1e-9, rtol=1e-9)
        np.testing.assert_allclose(m.forward_dynamics(th, dth, x, arm["g"], ftip),
                                   mr.ForwardDynamics(th, dth, x, *args), atol=1e-8, rtol=1e-8)


def per_state(arm, th, dth, x, ftips):
    m = arm["model"]
    return {
        "fk": np.array([m.fkin_space(t) for t in th]),
        "jac": np.array([m.jacobian_space(t) for t in th]),
        "mm": np.array([m.mass_matrix(t) for t in th]),
        "id": np.array([m.inverse_dynamics(a, b, c, arm["g"], f) for a, b, c, f in zip(th, dth, x, ftips)]),
        "fd": np.array([m.forward_dynamics(a, b, c, arm["g"], f) for a, b, c, f in zip(th, dth, x, ftips)]),
    }


def batched(arm, th, dth, x, ftip, threads):
    m = arm["model"]
    return {
        "fk": m.fkin_space_batch(th, threads=threads),
        "jac": m.jacobian_space_batch(th, threads=threads),
        "mm": m.mass_matrix_batch(th, threads=threads),
        "id": m.inverse_dynamics_batch(th, dth, x, arm["g"], ftip, threads=threads),
        "fd": m.forward_dynamics_batch(th, dth, x, arm["g"], ftip, threads=threads),
    }


@pytest.mark.parametrize("threads", [1, 2, 3, None])
def test_batched_is_bit_identical_to_per_state(arm, threads):
    n, count = arm["n"], 1001
    th, dth, x = states(n, count)
    ftips = RNG.uniform(-1, 1, (count, 6))
    want = per_state(arm, th, dth, x, ftips)
    got = batched(arm, th, dth, x, ftips, threads)
    shapes = {"fk": (count, 4, 4), "jac": (count, 6, n), "mm": (count, n, n), "id": (count, n),
              "fd": (count, n)}
    for k in want:
        assert got[k].shape == shapes[k] and got[k].dtype == np.float64, k
        assert np.array_equal(got[k], want[k]), k
    # One Ftip for every state is the same as that row repeated.
    one = arm["model"].inverse_dynamics_batch(th, dth, x, arm["g"], ftips[0], threads=threads)
    assert np.array_equal(one, arm["model"].inverse_dynamics_batch(
        th, dth, x, arm["g"], np.tile(ftips[0], (count, 1)), threads=threads))


def test_batched_inputs_in_any_layout(arm):
    m, n = arm["model"], arm["n"]
    th = states(n, 64)[0]
    base = m.fkin_space_batch(th)
    assert np.array_equal(m.fkin_space_batch(np.asfortranarray(th)), base)
    assert np.array_equal(m.fkin_space_batch(th.tolist()), base)
    assert np.array_equal(m.fkin_space_batch(np.repeat(th, 2, axis=0)[::2]), base)
    assert np.array_equal(m.fkin_space_batch(th.astype(np.float32)),
                          m.fkin_space_batch(th.astype(np.float32).astype(np.float64)))
    assert m.fkin_space_batch(np.zeros((0, n))).shape == (0, 4, 4)
    assert m.jacobian_space_batch(np.zeros((0, n))).shape == (0, 6, n)


def test_out_arrays(arm):
    m, n = arm["model"], arm["n"]
    th, dth, x = states(n, 50)
    out = np.full((50, 4, 4), np.nan)
    r = m.fkin_space_batch(th, out=out)
    assert r is out and np.array_equal(out, m.fkin_space_batch(th))
    for method, shape in (("jacobian_space_batch", (50, 6, n)), ("mass_matrix_batch", (50, n, n))):
        out = np.full(shape, np.nan)
        assert getattr(m, method)(th, out=out) is out
        assert np.array_equal(out, getattr(m, method)(th))
    out = np.full((50, n), np.nan)
    assert m.forward_dynamics_batch(th, dth, x, arm["g"], np.zeros(6), out=out) is out
    assert np.array_equal(out, m.forward_dynamics_batch(th, dth, x, arm["g"], np.zeros(6)))
    with pytest.raises(mr.DimensionMismatch, match="out"):
        m.fkin_space_batch(th, out=np.zeros((50, 4, 3)))
    with pytest.raises(TypeError, match="out"):
        m.fkin_space_batch(th, out=np.zeros((50, 4, 4), dtype=np.float32))
    with pytest.raises(mr.InvalidArgument, match="C-contiguous"):
        m.fkin_space_batch(th, out=np.zeros((50, 4, 8))[:, :, ::2])
    with pytest.raises(TypeError):
        m.fkin_space_batch(th, out=[[0.0]])
    ro = np.zeros((50, 4, 4))
    ro.flags.writeable = False
    with pytest.raises(mr.InvalidArgument):
        m.fkin_space_batch(th, out=ro)


def test_batched_errors(arm):
    m, n = arm["model"], arm["n"]
    th, dth, x = states(n, 10)
    with pytest.raises(mr.DimensionMismatch, match="thetamat"):
        m.fkin_space_batch(th[:, :-1])
    with pytest.raises(mr.DimensionMismatch, match="thetamat"):
        m.fkin_space_batch(th[0])
    with pytest.raises(mr.DimensionMismatch, match="dthetamat"):
        m.inverse_dynamics_batch(th, dth[:-1], x, arm["g"], np.zeros(6))
    with pytest.raises(mr.DimensionMismatch, match="Ftip"):
        m.inverse_dynamics_batch(th, dth, x, arm["g"], np.zeros((9, 6)))
    with pytest.raises(mr.DimensionMismatch, match="g"):
        m.forward_dynamics_batch(th, dth, x, [0, 0], np.zeros(6))
    with pytest.raises(mr.InvalidArgument, match="threads"):
        m.fkin_space_batch(th, threads=0)
    for t in (-1, 257, 2**40):
        with pytest.raises(mr.InvalidArgument, match="threads"):
            m.fkin_space_batch(th, threads=t)
    with pytest.raises(TypeError):
        m.fkin_space_batch(th, threads="2")
    with pytest.raises(TypeError):
        m.fkin_space_batch(None)


def test_singular_state_is_named():
    # One joint about z whose link has no inertia about z: singular in every state.
    S = np.array([[0, 0, 1, 0, 0, 0]], dtype=float).T
    G = np.diag([1.0, 1.0, 0.0, 1.0, 1.0, 1.0])
    m = mr.Model(np.eye(4), S, [np.eye(4), np.eye(4)], [G])
    with pytest.raises(mr.Singular, match="state 0"):
        m.forward_dynamics_batch(np.zeros((3, 1)), np.zeros((3, 1)), np.ones((3, 1)), [0, 0, -9.8],
                                 np.zeros(6))
    with pytest.raises(mr.Singular):
        m.forward_dynamics(np.zeros(1), np.zeros(1), np.ones(1), [0, 0, -9.8], np.zeros(6))


def test_model_construction_errors():
    r = robot("ur5")
    with pytest.raises(mr.DimensionMismatch, match="Mlist"):
        mr.Model(r["M"], r["Slist"], r["Mlist"][:-1], r["Glist"])
    with pytest.raises(mr.DimensionMismatch, match="Glist"):
        mr.Model(r["M"], r["Slist"], r["Mlist"], r["Glist"][:-1])
    with pytest.raises(mr.DimensionMismatch, match="Slist"):
        mr.Model(r["M"], r["Slist"][:5], r["Mlist"], r["Glist"])
    with pytest.raises(TypeError):
        mr.Model(None, r["Slist"], r["Mlist"], r["Glist"])


def test_concurrent_python_threads_share_a_model(arm):
    """Batched calls from several Python threads at once (the GIL is released inside) give
    the same results as one call."""
    m, n = arm["model"], arm["n"]
    th = states(n, 20000)[0]
    want = m.fkin_space_batch(th, threads=1)
    results = [None] * 4

    def work(i):
        results[i] = m.fkin_space_batch(th, threads=2)

    ts = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    for r in results:
        assert np.array_equal(r, want)
