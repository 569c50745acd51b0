"""IkSolver, IKinSpaceLimited, IKinBodyLimited: answers within the limits and within the
tolerance (judged by the reference's FKinSpace/FKinBody, not the solver's own FK) for targets
that are FK of random in-limit joint vectors; unreachable targets give success False; bad
inputs raise the package's exceptions or TypeError; solve_batch is bit-identical to solve."""

from __future__ import annotations

import os
import threading

import modern_robotics as ref
import numpy as np
import pytest

import modern_robotics_rs as mr
from common import FIXTURES

URDF_DIR = os.path.join(FIXTURES, "robots", "urdf")
# Deterministic budgets: an iteration cap and no clock.
CAP = {"max_time": None, "max_iterations": 20000}


def seeded():
    return np.random.default_rng(31415)


@pytest.fixture(scope="module", params=[("ur5_robot.urdf", "tool0"), ("panda.urdf", "panda_hand_tcp"),
                                        ("continuous.urdf", None)])
def robot(request):
    name, tip = request.param
    return mr.Robot.from_urdf_file(os.path.join(URDF_DIR, name), tip=tip)


def in_limits(rng, lower, upper, count):
    lo = np.where(np.isfinite(lower), lower, -np.pi)
    hi = np.where(np.isfinite(upper), upper, np.pi)
    return rng.uniform(lo, hi, (count, len(lower)))


def target_error(T, current):
    """KDL's diffRelative of current against T, from the reference's MatrixLog3."""
    rd = T[:3, :3]
    w = ref.so3ToVec(ref.MatrixLog3(rd.T @ current[:3, :3]))
    v = rd.T @ (current[:3, 3] - T[:3, 3])
    return np.concatenate([w, v])


def within_limits(theta, lower, upper):
    return bool(np.all(theta >= lower) and np.all(theta <= upper))


@pytest.mark.parametrize("form", ["space", "body"])
def test_reachable_targets_are_solved_within_limits(robot, form):
    rng = seeded()
    ik = robot.ik_solver(form, **CAP, seed=7)
    assert ik.dof == robot.dof and ik.form == form
    np.testing.assert_array_equal(ik.lower, robot.lower)
    np.testing.assert_array_equal(ik.upper, robot.upper)
    fk = ref.FKinSpace if form == "space" else ref.FKinBody
    screws = robot.Slist if form == "space" else robot.Blist
    for q in in_limits(rng, robot.lower, robot.upper, 8):
        T = fk(robot.M, screws, q)
        guess = in_limits(rng, robot.lower, robot.upper, 1)[0]
        theta, success, report = ik.solve(T, guess, report=True)
        assert success and report.success
        assert theta.shape == (robot.dof,) and theta.dtype == np.float64
        assert within_limits(theta, robot.lower, robot.upper)
        e = target_error(T, fk(robot.M, screws, theta))
        assert np.max(np.abs(e)) <= 1e-5
        np.testing.assert_allclose(report.error, e, atol=1e-9)
        assert report.max_error == np.max(np.abs(report.error))
        assert isinstance(report.iterations, int) and report.iterations >= 0
        assert isinstance(report.restarts, int) and report.restarts >= 0


def test_default_guess_and_norm_tolerance():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    q = np.array([0.3, -1.1, 1.4, -0.6, 1.2, 0.4])
    T = ref.FKinSpace(r.M, r.Slist, q)
    ik = mr.IkSolver(r.Slist, r.M, r.lower, r.upper, eomg=1e-7, ev=1e-7, **CAP)
    assert ik.options["eomg"] == 1e-7 and ik.options["tolerance"] is None
    theta, success = ik.solve(T)  # default guess: 0, inside the UR5's limits
    assert success is True
    e = target_error(T, ref.FKinSpace(r.M, r.Slist, theta))
    assert np.linalg.norm(e[:3]) <= 1e-7 and np.linalg.norm(e[3:]) <= 1e-7


def test_unbounded_solver_and_unreachable_targets():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    far = np.eye(4)
    far[:3, 3] = [4.0, 1.0, 2.0]  # 4.6 m from the base; the UR5 reaches under 1 m
    ik = r.ik_solver(max_time=None, max_iterations=2000)
    theta, success, report = ik.solve(far, report=True)
    assert success is False and not report.success
    assert within_limits(theta, r.lower, r.upper)
    assert report.max_error > 1.0 and report.restarts > 0
    # The same target for a solver without limits: still unreachable.
    free = mr.IkSolver(r.Slist, r.M, **CAP)
    assert np.all(np.isinf(free.lower)) and np.all(np.isinf(free.upper))
    assert free.solve(far)[1] is False


def test_limits_are_respected_where_the_unlimited_solution_is_outside():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    q = np.array([0.3, -1.1, 1.4, -0.6, 1.2, 0.4])
    T = ref.FKinSpace(r.M, r.Slist, q)
    lower, upper = r.lower.copy(), r.upper.copy()
    lower[1], upper[1] = -0.2, 0.2  # the shoulder cannot reach -1.1
    theta, success = mr.IkSolver(r.Slist, r.M, lower, upper, **CAP).solve(T)
    assert within_limits(theta, lower, upper)
    if success:  # another branch of the arm within the limits
        assert np.max(np.abs(target_error(T, ref.FKinSpace(r.M, r.Slist, theta)))) <= 1e-5


def test_same_inputs_same_answer_and_seed_override():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "panda.urdf"), tip="panda_hand_tcp")
    rng = seeded()
    q = in_limits(rng, r.lower, r.upper, 1)[0]
    T = ref.FKinSpace(r.M, r.Slist, q)
    guess = in_limits(rng, r.lower, r.upper, 1)[0]
    ik = r.ik_solver(**CAP, seed=11)
    a = ik.solve(T, guess)
    b = ik.solve(T, guess)
    np.testing.assert_array_equal(a[0], b[0])
    other = r.ik_solver(**CAP, seed=12)
    np.testing.assert_array_equal(ik.solve(T, guess, seed=12)[0], other.solve(T, guess)[0])
    np.testing.assert_array_equal(ik.solve(T, guess)[0], a[0])  # the override was one call
    assert ik.options["seed"] == 11


def test_options_round_trip_and_set_options():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    ik = mr.IkSolver(r.Slist, r.M, r.lower, r.upper)
    assert ik.options == {"tolerance": 1e-5, "eomg": None, "ev": None, "max_time": 0.005,
                          "max_iterations": None, "seed": 0x5EED, "analytic_seeds": False}
    again = mr.IkSolver(r.Slist, r.M, r.lower, r.upper, **ik.options)
    assert again.options == ik.options
    ik.set_options(max_iterations=50, max_time=None)
    assert ik.options["max_iterations"] == 50 and ik.options["max_time"] is None
    assert ik.options["tolerance"] == 1e-5 and ik.options["seed"] == 0x5EED
    ik.set_options(eomg=1e-4, ev=1e-3)
    ik.set_options(ev=2e-3)
    assert (ik.options["eomg"], ik.options["ev"], ik.options["tolerance"]) == (1e-4, 2e-3, None)
    with pytest.raises(mr.InvalidArgument):
        ik.set_options(max_iterations=None)  # no cap and no clock: the search would not end
    assert ik.options["max_iterations"] == 50
    assert repr(ik) == 'IkSolver(dof=6, form="space")'


def test_limited_functions_equal_the_solver():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    q = np.array([0.3, -1.1, 1.4, -0.6, 1.2, 0.4])
    guess = q + 0.05
    for form, fn, screws, fk in (("space", mr.IKinSpaceLimited, r.Slist, ref.FKinSpace),
                                 ("body", mr.IKinBodyLimited, r.Blist, ref.FKinBody)):
        T = fk(r.M, screws, q)
        theta, success = fn(screws, r.M, T, guess, r.lower, r.upper, **CAP)
        want = mr.IkSolver(screws, r.M, r.lower, r.upper, form, **CAP).solve(T, guess)
        np.testing.assert_array_equal(theta, want[0])
        assert success is want[1] is True
        # From a guess this close, the nearby exact solution.
        np.testing.assert_allclose(theta, q, atol=1e-9)
        theta, success, report = fn(screws, r.M, T, list(guess), report=True, **CAP)
        assert success and isinstance(report, mr.IkReport)


def test_bad_inputs_raise():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    S, M, lo, hi = r.Slist, r.M, r.lower, r.upper
    T = ref.FKinSpace(M, S, np.zeros(6))
    ctor = [
        (mr.DimensionMismatch, (S[:5], M, lo, hi), {}),
        (mr.DimensionMismatch, (S, np.eye(3), lo, hi), {}),
        (mr.DimensionMismatch, (S, M, lo[:5], hi), {}),
        (mr.InvalidArgument, (S, M, hi, lo), {}),  # lower > upper
        (mr.InvalidArgument, (S, M, np.where(np.arange(6) == 2, np.nan, lo), hi), {}),
        (mr.InvalidArgument, (np.where(S == 1, np.inf, S), M, lo, hi), {}),
        (mr.InvalidArgument, (S, M, lo, hi, "world"), {}),
        (TypeError, (S, M, lo, hi, 1), {}),
        (TypeError, (S, M, lo, hi), {"no_such_option": 1}),
        (mr.InvalidArgument, (S, M, lo, hi), {"tolerance": 0.0}),
        (mr.InvalidArgument, (S, M, lo, hi), {"tolerance": np.nan}),
        (mr.InvalidArgument, (S, M, lo, hi), {"eomg": 1e-3}),
        (mr.InvalidArgument, (S, M, lo, hi), {"tolerance": 1e-3, "eomg": 1e-3, "ev": 1e-3}),
        (mr.InvalidArgument, (S, M, lo, hi), {"eomg": -1e-3, "ev": 1e-3}),
        (mr.InvalidArgument, (S, M, lo, hi), {"max_time": -1.0}),
        (mr.InvalidArgument, (S, M, lo, hi), {"max_time": 1e300}),
        (mr.InvalidArgument, (S, M, lo, hi), {"max_time": np.inf}),
        (mr.InvalidArgument, (S, M, lo, hi), {"max_time": None, "max_iterations": None}),
        (mr.InvalidArgument, (S, M, lo, hi), {"max_iterations": -1}),
        (mr.InvalidArgument, (S, M, lo, hi), {"seed": -1}),
        (TypeError, (S, M, lo, hi), {"seed": "x"}),
        (TypeError, (None, M, lo, hi), {}),
        (TypeError, (S, "M", lo, hi), {}),
    ]
    for exc, args, kw in ctor:
        with pytest.raises(exc):
            mr.IkSolver(*args, **kw)
    ik = mr.IkSolver(S, M, lo, hi, **CAP)
    bad_t = T.copy()
    bad_t[0, 3] = np.nan
    scaled = T.copy()
    scaled[:3, :3] *= 1.01
    reflected = T.copy()
    reflected[:3, 0] *= -1
    guess_out = np.zeros(6)
    guess_out[2] = 3.5  # the elbow's limit is pi
    solve = [
        (mr.DimensionMismatch, (np.eye(3),)),
        (mr.DimensionMismatch, (T, np.zeros(5))),
        (mr.DimensionMismatch, (T, np.zeros((2, 6)))),
        (mr.InvalidArgument, (bad_t,)),
        (mr.InvalidArgument, (scaled,)),
        (mr.InvalidArgument, (reflected,)),
        (mr.InvalidArgument, (T, np.full(6, np.nan))),
        (mr.InvalidArgument, (T, guess_out)),
        (TypeError, (None,)),
        (TypeError, ("T",)),
        (TypeError, (T, ["a"] * 6)),
    ]
    for exc, args in solve:
        with pytest.raises(exc):
            ik.solve(*args)
    with pytest.raises(mr.InvalidArgument):
        ik.solve(T, seed=-3)
    with pytest.raises(mr.InvalidArgument):
        r.ik_solver("sideways")
    with pytest.raises(TypeError):
        mr.IkSolver.from_robot("not a robot")
    # A failed call leaves the solver usable.
    assert ik.solve(T)[1] is True


def batch_inputs(r, count, rng):
    qs = in_limits(rng, r.lower, r.upper, count)
    Ts = np.array([ref.FKinSpace(r.M, r.Slist, q) for q in qs])
    guesses = in_limits(rng, r.lower, r.upper, count)
    return Ts, guesses


def test_solve_batch_is_bit_identical_to_solve(robot):
    rng = seeded()
    Ts, guesses = batch_inputs(robot, 12, rng)
    far = np.eye(4)
    far[:3, 3] = [5.0, 5.0, 5.0]
    Ts[3] = far  # one unreachable target among them
    ik = robot.ik_solver(max_time=None, max_iterations=3000, seed=5)
    one = []
    for T, g in zip(Ts, guesses):
        one.append(ik.solve(T, g, report=True))
    for threads in (1, 2, None):
        theta, success, rep = ik.solve_batch(Ts, guesses, threads=threads, report=True)
        assert theta.shape == (12, robot.dof) and success.dtype == np.bool_
        np.testing.assert_array_equal(theta, np.array([o[0] for o in one]))
        np.testing.assert_array_equal(success, [o[1] for o in one])
        np.testing.assert_array_equal(rep["iterations"], [o[2].iterations for o in one])
        np.testing.assert_array_equal(rep["restarts"], [o[2].restarts for o in one])
        np.testing.assert_array_equal(rep["error"], np.array([o[2].error for o in one]))
    assert not success[3] and success.sum() >= 10
    # One guess for every target, the default guess, a seed override, out=.
    theta, _ = ik.solve_batch(Ts, guesses[0])
    np.testing.assert_array_equal(theta[5], ik.solve(Ts[5], guesses[0])[0])
    theta, _ = ik.solve_batch(Ts)
    np.testing.assert_array_equal(theta[6], ik.solve(Ts[6])[0])
    theta, _ = ik.solve_batch(Ts, guesses, seed=99)
    np.testing.assert_array_equal(theta[3], ik.solve(Ts[3], guesses[3], seed=99)[0])
    out = np.full((12, robot.dof), np.nan)
    theta, _ = ik.solve_batch(list(Ts), guesses.tolist(), out=out)
    assert theta is out
    np.testing.assert_array_equal(out, np.array([o[0] for o in one]))
    empty, ok = ik.solve_batch(np.zeros((0, 4, 4)))
    assert empty.shape == (0, robot.dof) and ok.shape == (0,)


def test_solve_batch_bad_inputs():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    Ts, guesses = batch_inputs(r, 4, seeded())
    ik = r.ik_solver(**CAP)
    bad = Ts.copy()
    bad[2, 0, 0] = np.nan
    with pytest.raises(mr.InvalidArgument, match="target 2"):
        ik.solve_batch(bad, guesses)
    for args, kw in (((Ts[0],), {}), ((Ts[:, :3],), {}), ((Ts, guesses[:3]), {}),
                     ((Ts, guesses[:, :5]), {}), ((Ts,), {"out": np.zeros((4, 5))})):
        with pytest.raises(mr.DimensionMismatch):
            ik.solve_batch(*args, **kw)
    with pytest.raises(mr.InvalidArgument):
        ik.solve_batch(Ts, out=np.zeros((6, 4)).T)
    with pytest.raises(TypeError):
        ik.solve_batch(Ts, out=np.zeros((4, 6), dtype=np.float32))
    with pytest.raises(mr.InvalidArgument):
        ik.solve_batch(Ts, threads=0)
    with pytest.raises(TypeError):
        ik.solve_batch(None)


def test_solvers_in_threads_match_serial_solves():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "panda.urdf"), tip="panda_hand_tcp")
    Ts, guesses = batch_inputs(r, 6, seeded())
    serial = r.ik_solver(**CAP).solve_batch(Ts, guesses, threads=1)[0]
    results = {}

    def work(k):
        ik = r.ik_solver(**CAP)  # one solver per thread
        results[k] = np.array([ik.solve(T, g)[0] for T, g in zip(Ts, guesses)])

    threads = [threading.Thread(target=work, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(3):
        np.testing.assert_array_equal(results[k], serial)


BAD_TIMES = [np.nan, np.inf, -np.inf, -1.0, -1e-300, 0, 0.0, -0.0, 86400.000001, 9.3e9, 1e10,
             1e19, 1e300, 2**70, np.float32(1e30)]


def test_a_time_budget_is_none_or_seconds_in_zero_to_one_day():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "ur5_robot.urdf"), tip="tool0")
    S, M, lo, hi = r.Slist, r.M, r.lower, r.upper
    T = ref.FKinSpace(M, S, np.array([0.3, -1.1, 1.4, -0.6, 1.2, 0.4]))
    ik = mr.IkSolver(S, M, lo, hi, **CAP)
    for t in BAD_TIMES:
        for call in (lambda: mr.IkSolver(S, M, lo, hi, max_time=t, max_iterations=100),
                     lambda: ik.set_options(max_time=t),
                     lambda: r.ik_solver(max_time=t),
                     lambda: mr.IKinSpaceLimited(S, M, T, np.zeros(6), lo, hi, max_time=t)):
            with pytest.raises(mr.InvalidArgument, match=r"max_time = .* must be a number of seconds "
                               r"in \(0, 86400\] \(use None for no limit\)"):
                call()
    assert ik.options["max_time"] is None and ik.options["max_iterations"] == 20000
    with pytest.raises(mr.InvalidArgument, match=r"max_iterations = 0 \(use None for no cap\)"):
        mr.IkSolver(S, M, lo, hi, max_iterations=0)
    with pytest.raises(mr.InvalidArgument, match=r"max_iterations = 0 \(use None for no cap\)"):
        ik.set_options(max_iterations=0)
    # One day exactly is a budget: with an iteration cap the solve iterates and succeeds.
    day = mr.IkSolver(S, M, lo, hi, max_time=86400, max_iterations=20000)
    assert day.options["max_time"] == 86400.0
    theta, success, report = day.solve(T, report=True)
    assert success and report.iterations > 0
    theta, success = day.solve_batch(np.array([T, T]), threads=1)
    assert success.all()
