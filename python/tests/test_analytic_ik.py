"""Every IK solution analytically (docs/SPEC.md §11) through the package: the Paden-Kahan
subproblems (answers checked by rotating with the package's MatrixExp3), AnalyticIkSolver
on the UR5 of Modern Robotics Example 4.5 (all 8 solutions satisfy FKinSpace = T to 1e-9,
the original among them), sorting by a reference, filtering by the limits, the flags, the
body form, a PUMA-type and a twisted PUMA-type arm, the UR5 URDF through from_robot and
Robot.analytic_ik_solver, every error, IKinAnalytic, IkSolver(analytic_seeds=...), threads
on one solver, and the docstring examples."""

from __future__ import annotations

import doctest
import os
import threading

import numpy as np
import pytest

import modern_robotics_rs as mr
from common import FIXTURES

UR5_URDF = os.path.join(FIXTURES, "robots", "urdf", "ur5_robot.urdf")
PANDA_URDF = os.path.join(FIXTURES, "robots", "urdf", "panda.urdf")

W1, W2, L1, L2, H1, H2 = 0.109, 0.082, 0.425, 0.392, 0.089, 0.095
M = np.array([[-1, 0, 0, L1 + L2], [0, 0, 1, W1 + W2], [0, 1, 0, H1 - H2], [0, 0, 0, 1]],
             dtype=float)
SLIST = np.array([[0, 0, 1, 0, 0, 0], [0, 1, 0, -H1, 0, 0], [0, 1, 0, -H1, 0, L1],
                  [0, 1, 0, -H1, 0, L1 + L2], [0, 0, -1, -W1, L1 + L2, 0],
                  [0, 1, 0, H2 - H1, 0, L1 + L2]], dtype=float).T
Q0 = np.array([0.4, -1.1, 1.3, -0.9, 1.2, 0.3])
T0 = mr.FKinSpace(M, SLIST, Q0)


def rot_about(omega, q, theta, p):
    """Rot(omega, q, theta) p with the package's MatrixExp3."""
    w = np.asarray(omega, float) / np.linalg.norm(omega)
    R = mr.MatrixExp3(mr.VecToso3(w * theta))
    return np.asarray(q, float) + R @ (np.asarray(p, float) - np.asarray(q, float))


def axis(w, q):
    w, q = np.asarray(w, float), np.asarray(q, float)
    return np.concatenate([w, np.cross(q, w)])


def puma(twisted=False):
    pw = np.array([0.4318 + 0.4318, 0.15, -0.0203])
    h = np.sqrt(0.5)
    cols = [axis([0, 0, 1], [0, 0, 0]), axis([0, 1, 0], [0, 0, 0]),
            axis([0, h, h] if twisted else [0, 1, 0], [0.4318, 0, 0]),
            axis([1, 0, 0], pw), axis([0, 1, 0], pw), axis([1, 0, 0], pw)]
    Mp = np.eye(4)
    Mp[:3, 3] = pw + [0.0563, 0, 0]
    return Mp, np.array(cols).T


def fk_error(Mh, S, theta, T):
    return np.abs(mr.FKinSpace(Mh, S, theta) - T).max()


# --- the subproblems -------------------------------------------------------------------

def test_subproblem1_exact_least_squares_continuum():
    angles, exact, continuum = mr.Subproblem1([0, 0, 2], [0, 0, 0], [1, 0, 0.5], [0, 1, 0.5])
    assert isinstance(angles, list) and len(angles) == 1 and isinstance(angles[0], float)
    assert exact is True and continuum is False
    np.testing.assert_allclose(rot_about([0, 0, 1], [0, 0, 0], angles[0], [1, 0, 0.5]),
                               [0, 1, 0.5], atol=1e-12)
    angles, exact, continuum = mr.Subproblem1([0, 0, 1], [0, 0, 0], [1, 0, 0], [0, 3, 0])
    assert not exact and not continuum and abs(angles[0] - np.pi / 2) < 1e-12
    angles, exact, continuum = mr.Subproblem1([0, 0, 1], [0, 0, 0], [0, 0, 5], [0, 0, 5])
    assert continuum and angles == [0.0]


def test_subproblem2_pairs():
    w1, w2, q = [0, 0, 1], [0, 1, 0], [0.1, -0.2, 0.3]
    p = np.array(q) + [0.3, 0.5, 0.6]
    target = rot_about(w1, q, -1.2, rot_about(w2, q, 0.7, p))
    pairs, exact, continuum = mr.Subproblem2(w1, w2, q, p, target)
    assert len(pairs) == 2 and exact and not continuum
    for t1, t2 in pairs:
        assert isinstance(t1, float) and isinstance(t2, float)
        np.testing.assert_allclose(rot_about(w1, q, t1, rot_about(w2, q, t2, p)), target,
                                   atol=1e-9)
    assert any(abs(t1 + 1.2) < 1e-9 and abs(t2 - 0.7) < 1e-9 for t1, t2 in pairs)


def test_subproblem3_and_4():
    w, q, p, t = [0, 0, 1], [0.2, 0.1, 0], [1.2, 0.1, 0.4], [0.2, 1.1, 0.4]
    angles, exact, _ = mr.Subproblem3(w, q, p, t, 1.0)
    assert len(angles) == 2 and exact
    for a in angles:
        assert abs(np.linalg.norm(rot_about(w, q, a, p) - t) - 1.0) < 1e-9
    angles, exact, _ = mr.Subproblem3(w, q, p, t, 10.0)
    assert len(angles) == 1 and not exact
    angles, exact, continuum = mr.Subproblem4(w, q, [0, 3, 0], p, 0.6)
    assert len(angles) == 2 and exact and not continuum
    for a in angles:
        assert abs(rot_about(w, q, a, p)[1] - 0.6) < 1e-9
    _, _, continuum = mr.Subproblem4(w, q, w, p, 0.4)
    assert continuum


@pytest.mark.parametrize("call,exc,needle", [
    (lambda: mr.Subproblem1([0, 1], [0, 0, 0], [1, 0, 0], [0, 1, 0]), mr.DimensionMismatch,
     "Subproblem1: omega must be a 3-vector"),
    (lambda: mr.Subproblem1([0, 0, 0], [0, 0, 0], [1, 0, 0], [0, 1, 0]), mr.InvalidArgument,
     "Subproblem1: omega"),
    (lambda: mr.Subproblem1([0, 0, 1], [np.nan, 0, 0], [1, 0, 0], [0, 1, 0]),
     mr.InvalidArgument, "Subproblem1: q"),
    (lambda: mr.Subproblem2([0, 0, 1], [0, 0, -2], [0, 0, 0], [1, 0, 0], [0, 1, 0]),
     mr.InvalidArgument, "Subproblem2: omega1 and omega2 are parallel"),
    (lambda: mr.Subproblem2([0, 0, 1], [0, 1, 0], [0, 0, 0, 0], [1, 0, 0], [0, 1, 0]),
     mr.DimensionMismatch, "Subproblem2: q must be a 3-vector"),
    (lambda: mr.Subproblem3([0, 0, 1], [0, 0, 0], [1, 0, 0], [0, 1, 0], -1.0),
     mr.InvalidArgument, "Subproblem3: delta"),
    (lambda: mr.Subproblem4([0, 0, 1], [0, 0, 0], [0, 0, 0], [1, 0, 0], 0.5),
     mr.InvalidArgument, "Subproblem4: h"),
    (lambda: mr.Subproblem4([0, 0, 1], [0, 0, 0], [0, 1, 0], [1, 0, 0], np.inf),
     mr.InvalidArgument, "Subproblem4: d"),
    (lambda: mr.Subproblem4([0, 0, 1], [0, 0, 0], [0, 1, 0], [1, 0, 0], "x"), TypeError,
     "Subproblem4: d"),
])
def test_subproblem_errors(call, exc, needle):
    with pytest.raises(exc, match=needle.replace("(", r"\(")):
        call()


# --- the solver ------------------------------------------------------------------------

def test_ur5_all_eight_solutions():
    solver = mr.AnalyticIkSolver(SLIST, M)
    assert solver.family == "three_parallel_two_intersecting"
    assert solver.dof == 6 and solver.form == "space" and solver.tolerance == 1e-6
    assert np.all(solver.lower == -np.inf) and np.all(solver.upper == np.inf)
    theta, exact, continuum = solver.solve(T0)
    assert theta.shape == (8, 6) and theta.dtype == np.float64
    assert exact.shape == (8,) and exact.dtype == np.bool_ and continuum.dtype == np.bool_
    assert exact.all() and not continuum.any()
    for th in theta:
        assert fk_error(M, SLIST, th, T0) < 1e-9
    assert np.abs(theta - Q0).max(axis=1).min() < 1e-9
    # Eight distinct solutions.
    assert len({tuple(np.round(th, 6)) for th in theta}) == 8


def test_reference_sorts_and_within_limits_filters():
    solver = mr.AnalyticIkSolver(SLIST, M)
    theta, _, _ = solver.solve(T0, reference=Q0)
    np.testing.assert_allclose(theta[0], Q0, atol=1e-9)
    d = np.linalg.norm(theta - Q0, axis=1)
    assert np.all(np.diff(d) >= 0)
    far = -Q0
    theta_far, _, _ = solver.solve(T0, reference=far)
    assert np.all(np.diff(np.linalg.norm(theta_far - far, axis=1)) >= 0)
    # Limits around the original: it and maybe others are kept, not all eight.
    lo, hi = Q0 - 0.5, Q0 + 0.5
    limited = mr.AnalyticIkSolver(SLIST, M, lo, hi)
    all_theta, _, _ = limited.solve(T0)
    kept, exact, _ = limited.solve(T0, within_limits=True)
    assert len(all_theta) == 8 and 1 <= len(kept) < 8
    assert np.all((kept >= lo) & (kept <= hi)) and exact.all()
    assert np.abs(kept - Q0).max(axis=1).min() < 1e-9
    np.testing.assert_array_equal(limited.lower, lo)
    np.testing.assert_array_equal(limited.upper, hi)
    # None within the limits: empty arrays of the right shapes.
    tight = mr.AnalyticIkSolver(SLIST, M, Q0 + 1.0, Q0 + 1.1)
    none, ex, co = tight.solve(T0, within_limits=True)
    assert none.shape == (0, 6) and ex.shape == (0,) and co.shape == (0,)


def test_singular_and_unreachable_flags():
    solver = mr.AnalyticIkSolver(SLIST, M)
    theta, exact, continuum = solver.solve(M, reference=np.zeros(6))
    np.testing.assert_allclose(theta[0], 0, atol=1e-12)
    assert exact[0] and continuum[0]
    for th, ex in zip(theta, exact):
        if ex:
            assert fk_error(M, SLIST, th, M) < 1e-9
    far = T0.copy()
    far[0, 3] = 3.0
    theta, exact, _ = solver.solve(far)
    assert len(theta) >= 1 and not exact.any()


def test_body_form_gives_the_same_solutions():
    blist = mr.Adjoint(mr.TransInv(M)) @ SLIST
    space = mr.AnalyticIkSolver(SLIST, M).solve(T0, reference=Q0)[0]
    body = mr.AnalyticIkSolver(blist, M, form="body")
    assert body.form == "body"
    np.testing.assert_allclose(body.solve(T0, reference=Q0)[0], space, atol=1e-9)


@pytest.mark.parametrize("twisted,family", [(False, "spherical_wrist_two_parallel"),
                                            (True, "spherical_wrist_two_intersecting")])
def test_puma_type_arms(twisted, family):
    Mp, Sp = puma(twisted)
    solver = mr.AnalyticIkSolver(Sp, Mp)
    assert solver.family == family
    q = np.array([0.3, -0.4, 0.5, 0.6, -0.7, 0.8])
    T = mr.FKinSpace(Mp, Sp, q)
    theta, exact, _ = solver.solve(T)
    assert len(theta) >= 1
    for th, ex in zip(theta, exact):
        if ex:
            assert fk_error(Mp, Sp, th, T) < 1e-9
    assert np.abs(theta - q).max(axis=1).min() < 1e-9


def test_from_robot_on_the_ur5_urdf():
    robot = mr.Robot.from_urdf_file(UR5_URDF, tip="tool0")
    for solver in (mr.AnalyticIkSolver.from_robot(robot), robot.analytic_ik_solver(),
                   robot.analytic_ik_solver(tolerance=1e-5)):
        assert solver.family == "three_parallel_two_intersecting"
        np.testing.assert_array_equal(solver.lower, robot.lower)
        np.testing.assert_array_equal(solver.upper, robot.upper)
        T = mr.FKinSpace(robot.M, robot.Slist, Q0)
        theta, exact, _ = solver.solve(T, within_limits=True)
        assert len(theta) >= 1 and exact.all()
        assert np.all((theta >= robot.lower) & (theta <= robot.upper))
        for th in theta:
            assert fk_error(robot.M, robot.Slist, th, T) < 1e-9
        assert np.abs(theta - Q0).max(axis=1).min() < 1e-9
    assert robot.analytic_ik_solver(tolerance=1e-5).tolerance == 1e-5
    panda = mr.Robot.from_urdf_file(PANDA_URDF, tip="panda_hand")
    with pytest.raises(mr.InvalidArgument, match="7 joints"):
        panda.analytic_ik_solver()
    with pytest.raises(mr.InvalidArgument, match="detection_tolerance"):
        robot.analytic_ik_solver(tolerance=0.5)


def test_ikin_analytic():
    theta, exact, continuum = mr.IKinAnalytic(SLIST, M, T0)
    assert theta.shape == (8, 6) and exact.all() and not continuum.any()
    np.testing.assert_allclose(theta, mr.AnalyticIkSolver(SLIST, M).solve(T0)[0], atol=0)
    with pytest.raises(mr.DimensionMismatch, match="IKinAnalytic"):
        mr.IKinAnalytic(SLIST[:5], M, T0)
    with pytest.raises(mr.InvalidArgument, match="IKinAnalytic"):
        mr.IKinAnalytic(SLIST[:, :5], M, T0)
    with pytest.raises(mr.DimensionMismatch, match="IKinAnalytic: T must be 4x4"):
        mr.IKinAnalytic(SLIST, M, np.eye(3))


@pytest.mark.parametrize("kwargs,exc,needle", [
    (dict(screws=SLIST[:5]), mr.DimensionMismatch, "Slist has 5 rows but must have 6"),
    (dict(lower=np.zeros(5)), mr.DimensionMismatch, "lower has 5 entries but Slist has 6"),
    (dict(upper=np.zeros(7)), mr.DimensionMismatch, "upper has 7 entries but Slist has 6"),
    (dict(M=np.eye(3)), mr.DimensionMismatch, "M must be 4x4"),
    (dict(screws=SLIST[:, :5], lower=None), mr.InvalidArgument, "joints"),
    (dict(tolerance=0.0), mr.InvalidArgument, "detection_tolerance"),
    (dict(tolerance=0.02), mr.InvalidArgument, "detection_tolerance"),
    (dict(tolerance=np.nan), mr.InvalidArgument, "detection_tolerance"),
    (dict(tolerance="big"), TypeError, "tolerance"),
    (dict(form="sideways"), mr.InvalidArgument, "form"),
    (dict(form=1), TypeError, "form"),
    (dict(lower=np.full(6, 2.0), upper=np.full(6, 1.0)), mr.InvalidArgument, "lower"),
    (dict(lower=np.full(6, np.nan)), mr.InvalidArgument, "NaN"),
    (dict(M=np.full((4, 4), np.inf)), mr.InvalidArgument, "not finite"),
])
def test_solver_construction_errors(kwargs, exc, needle):
    args = dict(screws=SLIST, M=M, lower=None, upper=None)
    args.update(kwargs)
    with pytest.raises(exc, match=needle):
        mr.AnalyticIkSolver(**args)


def test_uncovered_and_non_revolute_chains():
    tilted = SLIST.copy()
    w = np.array([0, np.cos(0.3), np.sin(0.3)])
    tilted[:, 2] = axis(w, [L1, 0, H1])
    with pytest.raises(mr.InvalidArgument, match="AnalyticIkSolver::new"):
        mr.AnalyticIkSolver(tilted, M)
    prismatic = SLIST.copy()
    prismatic[:, 2] = [0, 0, 0, 1, 0, 0]
    with pytest.raises(mr.InvalidArgument, match="joint 3"):
        mr.AnalyticIkSolver(prismatic, M)


def test_solve_errors():
    solver = mr.AnalyticIkSolver(SLIST, M)
    with pytest.raises(mr.DimensionMismatch, match="T must be 4x4"):
        solver.solve(np.eye(3))
    with pytest.raises(mr.DimensionMismatch,
                       match="reference has 5 entries but the chain has 6 joints"):
        solver.solve(T0, reference=np.zeros(5))
    # A huge broadcast reference is refused from its shape, before any copy.
    with pytest.raises(mr.DimensionMismatch, match="reference has 1000000000000 entries"):
        solver.solve(T0, reference=np.broadcast_to(0.0, (10**12,)))
    with pytest.raises(mr.InvalidArgument, match="reference"):
        solver.solve(T0, reference=[0, np.nan, 0, 0, 0, 0])
    bad = T0.copy()
    bad[0, 0] = np.nan
    with pytest.raises(mr.InvalidArgument, match="not finite"):
        solver.solve(bad)
    bad = T0.copy()
    bad[0, 0] *= 1.01
    with pytest.raises(mr.InvalidArgument, match="rigid"):
        solver.solve(bad)
    with pytest.raises(TypeError):
        solver.solve(T0, Q0)  # reference is keyword-only
    with pytest.raises(TypeError):
        solver.solve(None)


def test_huge_broadcast_screws_are_refused_before_a_copy():
    huge = np.broadcast_to(0.0, (6, 10**11))
    with pytest.raises(mr.DimensionMismatch, match="lower has 6 entries but Slist has"):
        mr.AnalyticIkSolver(huge, M, lower=np.zeros(6))


def test_threads_share_one_solver():
    solver = mr.AnalyticIkSolver(SLIST, M)
    expected = solver.solve(T0)[0]
    failures = []

    def work():
        for _ in range(200):
            if not np.array_equal(solver.solve(T0)[0], expected):
                failures.append(1)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures


def test_repr():
    assert repr(mr.AnalyticIkSolver(SLIST, M)) == \
        'AnalyticIkSolver(family="three_parallel_two_intersecting", form="space")'


# --- the numerical solver seeded by the analytic solutions ------------------------------

def test_ik_solver_analytic_seeds():
    lo, hi = np.full(6, -np.pi), np.full(6, np.pi)
    guess = np.array([-2.5, 2.0, -2.0, 2.5, -2.0, 2.0])
    opts = dict(max_time=None, max_iterations=20000)
    seeded = mr.IkSolver(SLIST, M, lo, hi, analytic_seeds=True, **opts)
    assert seeded.options["analytic_seeds"] is True
    theta, success, report = seeded.solve(T0, guess, report=True)
    assert success and report.restarts == 0
    assert fk_error(M, SLIST, theta, T0) < 1e-9
    plain = mr.IkSolver(SLIST, M, lo, hi, **opts)
    assert plain.options["analytic_seeds"] is False
    # The options dict rebuilds the solver, analytic seeds included.
    assert mr.IkSolver(SLIST, M, lo, hi, **seeded.options).options == seeded.options
    # One-shot forms and the robot's solver take the option too.
    theta, success = mr.IKinSpaceLimited(SLIST, M, T0, guess, lo, hi, analytic_seeds=True,
                                         **opts)
    assert success and fk_error(M, SLIST, theta, T0) < 1e-9
    robot = mr.Robot.from_urdf_file(UR5_URDF, tip="tool0")
    assert robot.ik_solver(analytic_seeds=True).options["analytic_seeds"] is True
    assert mr.IkSolver.from_robot(robot, analytic_seeds=True).options["analytic_seeds"]
    # An uncovered chain is refused when the seeds are asked for, and only then.
    with pytest.raises(mr.InvalidArgument, match="analytic_seeds"):
        mr.IkSolver(SLIST[:, :5], M, lo[:5], hi[:5], analytic_seeds=True)
    mr.IkSolver(SLIST[:, :5], M, lo[:5], hi[:5], analytic_seeds=False)
    with pytest.raises(TypeError, match="analytic_seeds must be a bool"):
        mr.IkSolver(SLIST, M, lo, hi, analytic_seeds=1)
    assert mr.IkSolver(SLIST, M, lo, hi, analytic_seeds=np.bool_(True)).options["analytic_seeds"]
    # Switched on and off later; an uncovered chain refuses it and keeps its options.
    plain.set_options(analytic_seeds=True, seed=7)
    assert plain.options["analytic_seeds"] is True and plain.options["seed"] == 7
    theta, success, report = plain.solve(T0, guess, report=True)
    assert success and report.restarts == 0
    plain.set_options(analytic_seeds=False)
    assert plain.options["analytic_seeds"] is False
    five = mr.IkSolver(SLIST[:, :5], M, lo[:5], hi[:5])
    with pytest.raises(mr.InvalidArgument, match="analytic_seeds"):
        five.set_options(analytic_seeds=True)
    assert five.options["analytic_seeds"] is False


# --- the docstring examples --------------------------------------------------------------

@pytest.mark.parametrize("obj", [mr.Subproblem1, mr.Subproblem2, mr.Subproblem3,
                                 mr.Subproblem4, mr.AnalyticIkSolver, mr.IKinAnalytic])
def test_docstring_examples(obj):
    finder = doctest.DocTestFinder(recurse=False)
    tests = finder.find(obj, obj.__name__, globs={"np": np, "mr": mr, **vars(mr)})
    assert tests and tests[0].examples, obj.__name__
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    for t in tests:
        runner.run(t)
    assert runner.failures == 0
