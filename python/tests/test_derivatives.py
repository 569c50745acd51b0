"""The derivatives beyond the reference: JacobianSpaceDot, JacobianBodyDot,
InverseDynamicsDerivatives, ForwardDynamicsDerivatives, EulerStepDerivatives, their Model
methods and batched forms.

Checked against central differences of the package's own JacobianSpace, JacobianBody,
InverseDynamics and ForwardDynamics, on the reference's 3-link docstring robot and on the
UR5 loaded from URDF; against the identities (dddtheta/dtau · MassMatrix = I,
ForwardDynamicsDerivatives = −M⁻¹ InverseDynamicsDerivatives at θ̈ = ForwardDynamics, the
blocks of A and B); batched == per-state bit for bit; the errors (category and message).
"""

from __future__ import annotations

import inspect
import os

import numpy as np
import pytest

import modern_robotics_rs as mr
from common import FIXTURES, as_arrays, cases, robot

RNG = np.random.default_rng(20261225)
UR5_URDF = os.path.join(FIXTURES, "robots", "urdf", "ur5_robot.urdf")
H = 1e-6


def docstring_robot():
    """The 3-link robot of the reference's InverseDynamics docstring."""
    kw = as_arrays(cases("InverseDynamics", "docstring")[0]["input"])
    M = np.linalg.multi_dot(list(kw["Mlist"]))
    Blist = mr.Adjoint(mr.TransInv(M)) @ kw["Slist"]
    return {"Slist": kw["Slist"], "Blist": Blist, "Mlist": kw["Mlist"], "Glist": kw["Glist"],
            "M": M, "g": kw["g"], "Ftip": kw["Ftip"], "theta": kw["thetalist"],
            "dtheta": kw["dthetalist"], "ddtheta": kw["ddthetalist"]}


def ur5_robot():
    """The UR5 (example-robot-data's URDF, base_link -> tool0), or its committed JSON."""
    if os.path.isfile(UR5_URDF):
        r = mr.Robot.from_urdf_file(UR5_URDF, tip="tool0")
        d = {k: np.asarray(getattr(r, k)) for k in ("Slist", "Blist", "Mlist", "Glist", "M", "g")}
    else:
        d = robot("ur5")
        d["Blist"] = mr.Adjoint(mr.TransInv(d["M"])) @ d["Slist"]
    n = d["Slist"].shape[1]
    d.update(Ftip=np.array([0.3, -0.2, 0.1, 2.0, -1.0, 4.0]),
             theta=RNG.uniform(-np.pi, np.pi, n), dtheta=RNG.uniform(-2, 2, n),
             ddtheta=RNG.uniform(-3, 3, n))
    return d


@pytest.fixture(scope="module", params=["docstring", "ur5_urdf"])
def arm(request):
    r = docstring_robot() if request.param == "docstring" else ur5_robot()
    r["n"] = r["Slist"].shape[1]
    r["tau"] = mr.InverseDynamics(r["theta"], r["dtheta"], r["ddtheta"], *dyn(r)) + 0.5
    r["model"] = mr.Model(r["M"], r["Slist"], r["Mlist"], r["Glist"])
    return r


def dyn(r):
    """The trailing arguments (g, Ftip, Mlist, Glist, Slist) of the dynamics functions."""
    return (r["g"], r["Ftip"], r["Mlist"], r["Glist"], r["Slist"])


def central(f, x, h=H):
    """Central differences of f (array-valued) in each entry of x: the last axis is x's."""
    cols = []
    for k in range(len(x)):
        e = np.zeros_like(x)
        e[k] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.stack(cols, axis=-1)


def assert_close_fd(got, fd, rtol=1e-6):
    scale = max(1.0, np.abs(fd).max())
    err = np.abs(got - fd).max()
    assert err <= rtol * scale, (err, scale)


# ------------------------------------------------------------------ central differences

def test_inverse_dynamics_derivatives_against_central_differences(arm):
    th, dth, ddth = arm["theta"], arm["dtheta"], arm["ddtheta"]
    dq, dqd = mr.InverseDynamicsDerivatives(th, dth, ddth, *dyn(arm))
    assert dq.shape == dqd.shape == (arm["n"], arm["n"]) and dq.dtype == np.float64
    assert_close_fd(dq, central(lambda t: mr.InverseDynamics(t, dth, ddth, *dyn(arm)), th))
    assert_close_fd(dqd, central(lambda d: mr.InverseDynamics(th, d, ddth, *dyn(arm)), dth))


def test_forward_dynamics_derivatives_against_central_differences(arm):
    th, dth, tau = arm["theta"], arm["dtheta"], arm["tau"]
    dq, dqd, minv = mr.ForwardDynamicsDerivatives(th, dth, tau, *dyn(arm))
    assert_close_fd(dq, central(lambda t: mr.ForwardDynamics(t, dth, tau, *dyn(arm)), th))
    assert_close_fd(dqd, central(lambda d: mr.ForwardDynamics(th, d, tau, *dyn(arm)), dth))
    assert_close_fd(minv, central(lambda u: mr.ForwardDynamics(th, dth, u, *dyn(arm)), tau))


def test_euler_step_derivatives_against_central_differences(arm):
    th, dth, tau, n, dt = arm["theta"], arm["dtheta"], arm["tau"], arm["n"], 0.01

    def step(x, u):
        dd = mr.ForwardDynamics(x[:n], x[n:], u, *dyn(arm))
        return np.concatenate(mr.EulerStep(x[:n], x[n:], dd, dt))

    x = np.concatenate([th, dth])
    A, B = mr.EulerStepDerivatives(th, dth, tau, *dyn(arm), dt)
    assert A.shape == (2 * n, 2 * n) and B.shape == (2 * n, n)
    assert_close_fd(A, central(lambda y: step(y, tau), x))
    assert_close_fd(B, central(lambda u: step(x, u), tau))


def test_jacobian_dots_against_central_differences(arm):
    th, dth = arm["theta"], arm["dtheta"]
    js_dot = mr.JacobianSpaceDot(arm["Slist"], th, dth)
    jb_dot = mr.JacobianBodyDot(arm["Blist"], th, dth)
    assert js_dot.shape == jb_dot.shape == (6, arm["n"])
    along = lambda J: (J(th + H * dth) - J(th - H * dth)) / (2 * H)  # noqa: E731
    assert_close_fd(js_dot, along(lambda t: mr.JacobianSpace(arm["Slist"], t)))
    assert_close_fd(jb_dot, along(lambda t: mr.JacobianBody(arm["Blist"], t)))
    # J_b = [Ad_{T⁻¹}] J_s, so dJ_b/dt = [Ad_{T⁻¹}](dJ_s/dt − [ad_{V_s}] J_s), V_s = J_s θ̇.
    T = mr.FKinSpace(arm["M"], arm["Slist"], th)
    js = mr.JacobianSpace(arm["Slist"], th)
    want = mr.Adjoint(mr.TransInv(T)) @ (js_dot - mr.ad(js @ dth) @ js)
    np.testing.assert_allclose(jb_dot, want, atol=1e-9)
    # Column 1 of dJ_s/dt and column n of dJ_b/dt are zero.
    assert not js_dot[:, 0].any() and not jb_dot[:, -1].any()


# ------------------------------------------------------------------ identities

def test_dddtheta_dtau_is_the_inverse_mass_matrix(arm):
    th, dth, tau = arm["theta"], arm["dtheta"], arm["tau"]
    _, _, minv = mr.ForwardDynamicsDerivatives(th, dth, tau, *dyn(arm))
    mass = mr.MassMatrix(th, arm["Mlist"], arm["Glist"], arm["Slist"])
    np.testing.assert_allclose(minv @ mass, np.eye(arm["n"]), atol=1e-10)
    assert np.array_equal(minv, minv.T)


def test_forward_derivatives_are_minus_minv_inverse_derivatives(arm):
    th, dth, tau = arm["theta"], arm["dtheta"], arm["tau"]
    fq, fqd, minv = mr.ForwardDynamicsDerivatives(th, dth, tau, *dyn(arm))
    ddth = mr.ForwardDynamics(th, dth, tau, *dyn(arm))
    iq, iqd = mr.InverseDynamicsDerivatives(th, dth, ddth, *dyn(arm))
    scale = max(1.0, np.abs(fq).max(), np.abs(fqd).max())
    np.testing.assert_allclose(fq, -minv @ iq, atol=1e-10 * scale)
    np.testing.assert_allclose(fqd, -minv @ iqd, atol=1e-10 * scale)


def test_euler_step_blocks(arm):
    th, dth, tau, n = arm["theta"], arm["dtheta"], arm["tau"], arm["n"]
    for dt in (0.01, 0.25):
        A, B = mr.EulerStepDerivatives(th, dth, tau, *dyn(arm), dt)
        fq, fqd, minv = mr.ForwardDynamicsDerivatives(th, dth, tau, *dyn(arm))
        I, Z = np.eye(n), np.zeros((n, n))
        assert np.array_equal(A, np.block([[I, dt * I], [dt * fq, I + dt * fqd]]))
        assert np.array_equal(B, np.block([[Z], [dt * minv]]))


def test_inverse_dynamics_derivatives_of_a_pendulum_by_hand():
    # One revolute joint about y, a point mass m at distance l along x: τ = m l² θ̈ +
    # m g l cos θ (gravity −z), so ∂τ/∂θ = −m g l sin θ and ∂τ/∂θ̇ = 0.
    m, l, gz, th = 2.0, 0.7, 9.81, 0.4
    S = np.array([[0, 1, 0, 0, 0, 0]], dtype=float).T
    M01 = np.eye(4)
    M01[0, 3] = l
    G = np.diag([0, 0, 0, m, m, m]).astype(float)
    args = ([0, 0, -gz], np.zeros(6), [M01, np.eye(4)], [G], S)
    dq, dqd = mr.InverseDynamicsDerivatives([th], [0.3], [1.0], *args)
    tau = mr.InverseDynamics([th], [0.3], [1.0], *args)
    # This joint's sign convention: τ = m l² θ̈ − m g l cos θ (rotation about +y lowers +x).
    np.testing.assert_allclose(tau, [m * l * l * 1.0 - m * gz * l * np.cos(th)], rtol=1e-12)
    np.testing.assert_allclose(dq, [[m * gz * l * np.sin(th)]], rtol=1e-12)
    assert abs(dqd[0, 0]) < 1e-15


# ------------------------------------------------------------------ Model and batches

def test_model_methods_match_the_functions(arm):
    m = arm["model"]
    th, dth, ddth, tau = arm["theta"], arm["dtheta"], arm["ddtheta"], arm["tau"]
    g, ftip = arm["g"], arm["Ftip"]
    pairs = [
        (m.inverse_dynamics_derivatives(th, dth, ddth, g, ftip),
         mr.InverseDynamicsDerivatives(th, dth, ddth, *dyn(arm))),
        (m.forward_dynamics_derivatives(th, dth, tau, g, ftip),
         mr.ForwardDynamicsDerivatives(th, dth, tau, *dyn(arm))),
        (m.euler_step_derivatives(th, dth, tau, g, ftip, 0.02),
         mr.EulerStepDerivatives(th, dth, tau, *dyn(arm), 0.02)),
    ]
    for got, want in pairs:
        assert isinstance(got, tuple) and len(got) == len(want)
        for a, b in zip(got, want):
            assert a.shape == b.shape and a.dtype == np.float64
            np.testing.assert_allclose(a, b, rtol=1e-10, atol=1e-10 * max(1.0, np.abs(b).max()))


def batch_states(arm, count):
    n = arm["n"]
    return (RNG.uniform(-np.pi, np.pi, (count, n)), RNG.uniform(-2, 2, (count, n)),
            RNG.uniform(-5, 5, (count, n)), RNG.uniform(-1, 1, (count, 6)))


@pytest.mark.parametrize("threads", [1, 2, None])
def test_batches_are_bit_identical_to_per_state(arm, threads):
    m, g, count = arm["model"], arm["g"], 203
    th, dth, x, ftips = batch_states(arm, count)
    n = arm["n"]
    calls = [
        ("inverse_dynamics_derivatives", (), [(n, n)] * 2),
        ("forward_dynamics_derivatives", (), [(n, n)] * 3),
        ("euler_step_derivatives", (0.01,), [(2 * n, 2 * n), (2 * n, n)]),
    ]
    for name, extra, shapes in calls:
        per = [getattr(m, name)(a, b, c, g, f, *extra) for a, b, c, f in zip(th, dth, x, ftips)]
        got = getattr(m, name + "_batch")(th, dth, x, g, ftips, *extra, threads=threads)
        assert isinstance(got, tuple) and len(got) == len(shapes), name
        for i, shape in enumerate(shapes):
            assert got[i].shape == (count, *shape) and got[i].dtype == np.float64, name
            assert got[i].flags.c_contiguous
            assert np.array_equal(got[i], np.array([p[i] for p in per])), (name, i)
        # One Ftip for every state is that row repeated.
        one = getattr(m, name + "_batch")(th, dth, x, g, ftips[0], *extra, threads=threads)
        rep = getattr(m, name + "_batch")(th, dth, x, g, np.tile(ftips[0], (count, 1)), *extra,
                                          threads=threads)
        assert all(np.array_equal(a, b) for a, b in zip(one, rep)), name


def test_batches_in_any_layout_and_empty(arm):
    m, g, n = arm["model"], arm["g"], arm["n"]
    th, dth, x, _ = batch_states(arm, 40)
    base = m.euler_step_derivatives_batch(th, dth, x, g, np.zeros(6), 0.01)
    for t in (np.asfortranarray(th), th.tolist(), np.repeat(th, 2, axis=0)[::2]):
        got = m.euler_step_derivatives_batch(t, dth, x, g, np.zeros(6), 0.01)
        assert all(np.array_equal(a, b) for a, b in zip(got, base))
    e = np.zeros((0, n))
    A, B = m.euler_step_derivatives_batch(e, e, e, g, np.zeros(6), 0.01)
    assert A.shape == (0, 2 * n, 2 * n) and B.shape == (0, 2 * n, n)
    assert [a.shape for a in m.forward_dynamics_derivatives_batch(e, e, e, g, np.zeros(6))] \
        == [(0, n, n)] * 3


def test_batch_out_tuples(arm):
    m, g, n = arm["model"], arm["g"], arm["n"]
    th, dth, x, ftips = batch_states(arm, 30)
    outs = (np.full((30, n, n), np.nan), np.full((30, n, n), np.nan))
    got = m.inverse_dynamics_derivatives_batch(th, dth, x, g, ftips, out=outs)
    assert got[0] is outs[0] and got[1] is outs[1]
    want = m.inverse_dynamics_derivatives_batch(th, dth, x, g, ftips)
    assert all(np.array_equal(a, b) for a, b in zip(outs, want))
    outs = [np.empty((30, 2 * n, 2 * n)), np.empty((30, 2 * n, n))]
    got = m.euler_step_derivatives_batch(th, dth, x, g, ftips, 0.05, out=outs)
    assert got[0] is outs[0] and got[1] is outs[1]
    f = m.forward_dynamics_derivatives_batch
    with pytest.raises(TypeError, match="out must be a tuple of 3"):
        f(th, dth, x, g, ftips, out=(np.empty((30, n, n)),) * 2)
    with pytest.raises(TypeError, match="out must be a tuple of 3"):
        f(th, dth, x, g, ftips, out=np.empty((30, n, n)))
    with pytest.raises(mr.DimensionMismatch, match="out has shape"):
        f(th, dth, x, g, ftips, out=(np.empty((30, n, n)),) * 2 + (np.empty((29, n, n)),))
    with pytest.raises(TypeError, match="float64"):
        f(th, dth, x, g, ftips, out=tuple(np.empty((30, n, n), dtype=np.float32) for _ in "abc"))
    with pytest.raises(mr.InvalidArgument, match="C-contiguous"):
        f(th, dth, x, g, ftips, out=tuple(np.empty((30, n, 2 * n))[:, :, ::2] for _ in "abc"))
    same = np.empty((30, n, n))
    with pytest.raises(mr.InvalidArgument, match="out"):
        f(th, dth, x, g, ftips, out=(same, same, np.empty((30, n, n))))


# ------------------------------------------------------------------ errors

def test_shape_errors_name_the_function_and_the_argument():
    r = docstring_robot()
    th, dth = r["theta"], r["dtheta"]
    with pytest.raises(mr.DimensionMismatch) as e:
        mr.InverseDynamicsDerivatives(th, dth[:2], r["ddtheta"], *dyn(r))
    assert str(e.value) == "InverseDynamicsDerivatives: dthetalist has 2 entries but Slist has 3 columns"
    with pytest.raises(mr.DimensionMismatch) as e:
        mr.ForwardDynamicsDerivatives(th, dth, [1.0, 2.0], *dyn(r))
    assert str(e.value) == "ForwardDynamicsDerivatives: taulist has 2 entries but Slist has 3 columns"
    with pytest.raises(mr.DimensionMismatch) as e:
        mr.JacobianSpaceDot(r["Slist"], th, dth[:2])
    assert str(e.value) == "JacobianSpaceDot: dthetalist has 2 entries but Slist has 3 columns"
    with pytest.raises(mr.DimensionMismatch) as e:
        mr.JacobianBodyDot(r["Blist"], th[:2], dth)
    assert str(e.value) == "JacobianBodyDot: thetalist has 2 entries but Blist has 3 columns"
    with pytest.raises(mr.DimensionMismatch, match="^EulerStepDerivatives: .*Mlist"):
        mr.EulerStepDerivatives(th, dth, th, r["g"], r["Ftip"], r["Mlist"][:3], r["Glist"],
                                r["Slist"], 0.01)
    with pytest.raises(mr.DimensionMismatch, match="^EulerStepDerivatives: .*Slist"):
        mr.EulerStepDerivatives(th, dth, th, r["g"], r["Ftip"], r["Mlist"], r["Glist"],
                                r["Slist"][:5], 0.01)
    with pytest.raises(mr.DimensionMismatch, match="^InverseDynamicsDerivatives: .*g"):
        mr.InverseDynamicsDerivatives(th, dth, th, [0, 0], r["Ftip"], r["Mlist"], r["Glist"],
                                      r["Slist"])
    with pytest.raises(mr.DimensionMismatch, match="^ForwardDynamicsDerivatives: .*Ftip"):
        mr.ForwardDynamicsDerivatives(th, dth, th, r["g"], np.zeros(5), r["Mlist"], r["Glist"],
                                      r["Slist"])
    with pytest.raises(mr.DimensionMismatch, match="ragged|rectangular"):
        mr.JacobianSpaceDot([[1.0, 2.0], [3.0]], th, dth)
    for bad in (None, "1", object()):
        with pytest.raises(TypeError):
            mr.JacobianBodyDot(r["Blist"], th, bad)
    with pytest.raises(TypeError):
        mr.EulerStepDerivatives(th, dth, th, *dyn(r), None)
    # Keywords in the reference's order and names.
    a = mr.EulerStepDerivatives(thetalist=th, dthetalist=dth, taulist=th, g=r["g"], Ftip=r["Ftip"],
                                Mlist=r["Mlist"], Glist=r["Glist"], Slist=r["Slist"], dt=0.1)
    assert np.array_equal(a[0], mr.EulerStepDerivatives(th, dth, th, *dyn(r), 0.1)[0])


@pytest.mark.parametrize("dt", [0.0, -0.01, float("nan"), -np.inf])
def test_dt_must_be_positive(dt):
    r = docstring_robot()
    th, dth = r["theta"], r["dtheta"]
    with pytest.raises(mr.InvalidArgument) as e:
        mr.EulerStepDerivatives(th, dth, th, *dyn(r), dt)
    assert str(e.value).startswith("EulerStepDerivatives: dt"), str(e.value)
    model = mr.Model(r["M"], r["Slist"], r["Mlist"], r["Glist"])
    with pytest.raises(mr.InvalidArgument, match="dt"):
        model.euler_step_derivatives(th, dth, th, r["g"], r["Ftip"], dt)
    with pytest.raises(mr.InvalidArgument) as e:
        model.euler_step_derivatives_batch(np.tile(th, (4, 1)), np.tile(dth, (4, 1)),
                                           np.tile(th, (4, 1)), r["g"], r["Ftip"], dt)
    assert str(e.value).startswith("Model.euler_step_derivatives_batch: dt must be > 0, got dt = ")
    # Shapes before domains: a shape error wins over dt.
    with pytest.raises(mr.DimensionMismatch):
        mr.EulerStepDerivatives(th, dth[:2], th, *dyn(r), dt)
    with pytest.raises(mr.DimensionMismatch):
        model.euler_step_derivatives_batch(np.zeros((4, 3)), np.zeros((3, 3)), np.zeros((4, 3)),
                                           r["g"], r["Ftip"], dt)


def test_dt_message_prints_the_value():
    r = docstring_robot()
    with pytest.raises(mr.InvalidArgument) as e:
        mr.EulerStepDerivatives(r["theta"], r["dtheta"], r["theta"], *dyn(r), -1e-300)
    assert str(e.value) == "EulerStepDerivatives: dt must be > 0, got dt = -1e-300"


def test_singular_glist_raises_singular():
    # One joint about z whose link has no inertia about z: the mass matrix is singular.
    S = np.array([[0, 0, 1, 0, 0, 0]], dtype=float).T
    G = np.diag([1.0, 1.0, 0.0, 1.0, 1.0, 1.0])
    Ml, g = [np.eye(4), np.eye(4)], [0, 0, -9.8]
    args = (np.zeros(1), np.zeros(1), np.ones(1), g, np.zeros(6), Ml, [G], S)
    with pytest.raises(mr.Singular) as fd:
        mr.ForwardDynamics(*args)
    with pytest.raises(mr.Singular) as fdd:
        mr.ForwardDynamicsDerivatives(*args)
    assert str(fdd.value).replace("ForwardDynamicsDerivatives", "ForwardDynamics") == str(fd.value)
    with pytest.raises(mr.Singular, match="^EulerStepDerivatives: "):
        mr.EulerStepDerivatives(*args, 0.01)
    # An all-zero Glist too.
    with pytest.raises(mr.Singular):
        mr.EulerStepDerivatives(*args[:6], [np.zeros((6, 6))], S, 0.01)
    # The inverse dynamics derivatives do not invert anything.
    dq, dqd = mr.InverseDynamicsDerivatives(*args)
    assert dq.shape == dqd.shape == (1, 1)
    m = mr.Model(np.eye(4), S, Ml, [G])
    with pytest.raises(mr.Singular):
        m.forward_dynamics_derivatives(np.zeros(1), np.zeros(1), np.ones(1), g, np.zeros(6))
    with pytest.raises(mr.Singular):
        m.euler_step_derivatives(np.zeros(1), np.zeros(1), np.ones(1), g, np.zeros(6), 0.01)
    z = np.zeros((3, 1))
    with pytest.raises(mr.Singular, match="state 0"):
        m.forward_dynamics_derivatives_batch(z, z, np.ones((3, 1)), g, np.zeros(6))
    with pytest.raises(mr.Singular, match="state 0"):
        m.euler_step_derivatives_batch(z, z, np.ones((3, 1)), g, np.zeros(6), 0.01)


def test_batch_errors_name_the_state_and_the_argument():
    r = docstring_robot()
    m = mr.Model(r["M"], r["Slist"], r["Mlist"], r["Glist"])
    th = RNG.uniform(-1, 1, (10, 3))
    g, f = r["g"], np.zeros(6)
    with pytest.raises(mr.DimensionMismatch, match="dthetamat"):
        m.inverse_dynamics_derivatives_batch(th, th[:-1], th, g, f)
    with pytest.raises(mr.DimensionMismatch, match="taumat"):
        m.forward_dynamics_derivatives_batch(th, th, th[:, :2], g, f)
    with pytest.raises(mr.DimensionMismatch, match="Ftip"):
        m.euler_step_derivatives_batch(th, th, th, g, np.zeros((9, 6)), 0.01)
    with pytest.raises(mr.DimensionMismatch, match="thetamat"):
        m.euler_step_derivatives_batch(th[0], th, th, g, f, 0.01)
    with pytest.raises(mr.InvalidArgument, match="threads"):
        m.inverse_dynamics_derivatives_batch(th, th, th, g, f, threads=0)
    # A singular model: the error names the first state, whatever the threads.
    S = np.array([[0, 0, 1, 0, 0, 0]], dtype=float).T
    ms = mr.Model(np.eye(4), S, [np.eye(4), np.eye(4)], [np.diag([1.0, 1.0, 0.0, 1.0, 1.0, 1.0])])
    with pytest.raises(mr.Singular) as e:
        ms.forward_dynamics_derivatives_batch(np.zeros((600, 1)), np.zeros((600, 1)),
                                              np.ones((600, 1)), g, f, threads=2)
    assert str(e.value).startswith("Model.forward_dynamics_derivatives_batch: state 0: ")


TERA = 10**12


def test_broadcast_views_of_huge_batches_are_invalid_argument_not_an_abort():
    r = ur5_robot()
    m = mr.Model(r["M"], r["Slist"], r["Mlist"], r["Glist"])
    n = r["Slist"].shape[1]
    big = np.broadcast_to(np.zeros(n), (TERA, n))
    for call in (
        lambda: m.inverse_dynamics_derivatives_batch(big, big, big, r["g"], np.zeros(6)),
        lambda: m.forward_dynamics_derivatives_batch(big, big, big, r["g"], np.zeros(6)),
        lambda: m.euler_step_derivatives_batch(big, big, big, r["g"], np.zeros(6), 0.01),
        lambda: m.euler_step_derivatives_batch(big, big, big, r["g"],
                                               np.broadcast_to(np.zeros(6), (TERA, 6)), 0.01),
    ):
        with pytest.raises(mr.InvalidArgument, match="too large"):
            call()
    # With out= arrays of the right (small) shape for a small batch, a huge input whose
    # rows disagree is a DimensionMismatch before anything is copied.
    with pytest.raises(mr.DimensionMismatch):
        m.euler_step_derivatives_batch(big, np.zeros((3, n)), np.zeros((3, n)), r["g"],
                                       np.zeros(6), 0.01)


def test_broadcast_views_of_huge_chains_are_invalid_argument_not_an_abort():
    v = np.broadcast_to(np.zeros(1), (TERA,))
    S = np.broadcast_to(np.array([[0.0], [0], [1], [0], [0], [0]]), (6, TERA))
    Ml = np.broadcast_to(np.eye(4), (TERA + 1, 4, 4))
    Gl = np.broadcast_to(np.eye(6), (TERA, 6, 6))
    g, f = [0, 0, -9.81], np.zeros(6)
    for call in (
        lambda: mr.JacobianSpaceDot(S, v, v),
        lambda: mr.JacobianBodyDot(S, v, v),
        lambda: mr.InverseDynamicsDerivatives(v, v, v, g, f, Ml, Gl, S),
        lambda: mr.ForwardDynamicsDerivatives(v, v, v, g, f, Ml, Gl, S),
        lambda: mr.EulerStepDerivatives(v, v, v, g, f, Ml, Gl, S, 0.01),
    ):
        with pytest.raises(mr.InvalidArgument, match="too large"):
            call()
    # A huge chain whose sizes disagree is a DimensionMismatch, from the shapes alone.
    with pytest.raises(mr.DimensionMismatch):
        mr.EulerStepDerivatives(v[:-1], v, v, g, f, Ml, Gl, S, 0.01)
    with pytest.raises(mr.DimensionMismatch):
        mr.JacobianSpaceDot(S, v, np.zeros(3))


def test_non_finite_inputs_propagate():
    r = docstring_robot()
    th = r["theta"].copy()
    th[1] = np.nan
    dq, _ = mr.InverseDynamicsDerivatives(th, r["dtheta"], r["ddtheta"], *dyn(r))
    assert np.isnan(dq).any()
    jd = mr.JacobianSpaceDot(r["Slist"], r["theta"], [np.inf, 0, 0])
    assert not np.isfinite(jd).all()


# ------------------------------------------------------------------ bad values, every argument

BAD = {
    "None": None, "string": "1.0", "object": object(), "ragged": [[1.0, 2.0], [3.0]],
    "complex": np.array([1 + 2j, 3.0]), "strings": np.array(["a", "b"]),
    "objects": np.array([1.0, None], dtype=object), "wrong_shape": np.zeros((7, 7)),
    "empty": np.zeros((0, 0, 0)), "deep": np.zeros((2, 2, 2, 2)),
}


def valid_calls():
    r = docstring_robot()
    th, dth, ddth = r["theta"], r["dtheta"], r["ddtheta"]
    chain = dict(g=r["g"], Ftip=r["Ftip"], Mlist=r["Mlist"], Glist=r["Glist"], Slist=r["Slist"])
    return {
        "JacobianSpaceDot": dict(Slist=r["Slist"], thetalist=th, dthetalist=dth),
        "JacobianBodyDot": dict(Blist=r["Blist"], thetalist=th, dthetalist=dth),
        "InverseDynamicsDerivatives": dict(thetalist=th, dthetalist=dth, ddthetalist=ddth,
                                           **chain),
        "ForwardDynamicsDerivatives": dict(thetalist=th, dthetalist=dth, taulist=ddth, **chain),
        "EulerStepDerivatives": dict(thetalist=th, dthetalist=dth, taulist=ddth, **chain,
                                     dt=0.01),
    }


BAD_CALLS = [(name, p) for name, kw in valid_calls().items() for p in kw]


@pytest.mark.parametrize("name,param", BAD_CALLS)
def test_each_bad_value_raises(name, param):
    kw = valid_calls()[name]
    f = getattr(mr, name)
    assert list(kw) == list(inspect.signature(f).parameters)
    for what, bad in BAD.items():
        with pytest.raises((mr.ModernRoboticsError, TypeError)) as info:
            f(**{**kw, param: bad})
        if what in ("ragged", "wrong_shape", "empty", "deep") and param != "dt":
            assert isinstance(info.value, mr.DimensionMismatch), (what, info.value)
        if isinstance(info.value, mr.ModernRoboticsError):
            assert str(info.value).startswith(name + ": "), str(info.value)
    for x in (np.nan, np.inf, -np.inf):
        v = kw[param]
        bad = np.full(np.shape(v), x) if isinstance(v, np.ndarray) else x
        try:
            out = f(**{**kw, param: bad})
        except mr.ModernRoboticsError as e:
            assert str(e).startswith(name + ": ")
            continue
        assert type(out) is type(f(**kw))
