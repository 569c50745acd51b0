"""The generator's own guards: it refuses a mislabelled case instead of writing it."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from gen import common, float64, jsonio, reference, suite as suite_mod
from gen import inputs as gi  # noqa: E402
import modern_robotics as mr  # noqa: E402


@pytest.fixture
def suite():
    return suite_mod.Suite()


def test_defect_case_where_the_reference_is_right_is_refused(suite):
    with pytest.raises(common.GenerationError, match="not clearly off"):
        suite.add("MatrixLog3", "an ordinary rotation", ["edge"],
                  {"R": gi.rot([0, 0, 1], 1.0)}, mode="defect")


def test_ordinary_case_where_the_reference_is_wrong_is_refused(suite):
    # exact pi about (1,1,1)/√3: the reference's trace test misses −1
    with pytest.raises(common.GenerationError, match="differs from the exact value"):
        suite.add("MatrixLog3", "exact pi", ["edge"], {"R": gi.pi_rot([1, 1, 1])})
    with pytest.raises(common.GenerationError, match="differs from the exact value"):
        suite.add("Normalize", "zero", ["edge"], {"V": [0.0, 0.0, 0.0]})


def test_auto_mode_classifies(suite):
    suite.add("MatrixLog3", "exact pi", ["edge", "exact_pi"], {"R": gi.pi_rot([1, 1, 1])},
              mode="auto")
    suite.add("MatrixLog3", "ordinary", ["edge"], {"R": gi.rot([1, 0, 0], 0.5)}, mode="auto")
    first, second = suite.cases["MatrixLog3"]
    assert first["flags"][0] == "reference_defect" and "reference_output" in first
    assert "reference_defect" not in second["flags"] and "reference_output" not in second


def test_unknown_flag_and_wrong_input_names_are_refused(suite):
    with pytest.raises(common.GenerationError, match="unknown flag"):
        suite.add("RotInv", "x", ["weird"], {"R": np.eye(3)})
    with pytest.raises(common.GenerationError, match="inputs"):
        suite.add("RotInv", "x", ["edge"], {"Q": np.eye(3)})
    with pytest.raises(common.GenerationError, match="inputs"):
        suite.add("RpToTrans", "x", ["edge"], {"p": [0.0, 0, 0], "R": np.eye(3)})


def test_error_defect_must_make_the_reference_fail(suite):
    with pytest.raises(common.GenerationError, match="did not fail"):
        suite.error("JointTrajectory", "N = 3 is fine", "invalid_argument",
                    {"thetastart": [0.0], "thetaend": [1.0], "Tf": 1.0, "N": 3, "method": 3},
                    defect=True)


def test_ik_stability_filter_rejects_a_wandering_case():
    """A far unreachable target for the full UR5: the Newton iterates depend on the last
    bits, so the case must not be kept."""
    rng = np.random.default_rng(5)
    robot = gi.UR5
    th = gi.rand_theta(rng, 6, 2.0)
    T = mr.FKinSpace(robot["M"], robot["Slist"], th)
    T[:3, 3] *= 2.0
    inputs = {k: jsonio.input_json(k, v) for k, v in
              {"Slist": robot["Slist"], "M": robot["M"], "T": T, "thetalist0": th,
               "eomg": 1e-3, "ev": 1e-4}.items()}
    ref = reference.call_ref("IKinSpace", inputs)
    assert ref["success"] is False
    assert not float64.ik_stable("IKinSpace", inputs, ref, np.random.default_rng(1))


def test_independent_implementation_matches_the_reference():
    """The float64 re-implementation used by the stability filter agrees with the reference
    on an ordinary case (so the filter tests rounding, not a bug)."""
    rng = np.random.default_rng(3)
    r = gi.PANDA
    th = gi.rand_theta(rng, 7)
    dth, ddth = rng.uniform(-1, 1, 7), rng.uniform(-1, 1, 7)
    F = rng.uniform(-1, 1, 6)
    ref = mr.InverseDynamics(th, dth, ddth, r["g"], F, r["Mlist"], r["Glist"], r["Slist"])
    ours = float64._rnea(th, dth, ddth, r["g"], F, r["Mlist"], r["Glist"], r["Slist"])
    assert np.allclose(ours, ref, rtol=1e-12, atol=1e-10)
    T = mr.FKinSpace(r["M"], r["Slist"], th)
    assert np.allclose(float64._fk(True, r["M"], r["Slist"], th), T, atol=1e-13)
    assert np.allclose(float64._fk(False, r["M"], r["Blist"], th), T, atol=1e-13)
    assert np.allclose(float64._jac(True, r["Slist"], th), mr.JacobianSpace(r["Slist"], th),
                       atol=1e-13)
    L = float64._log6(T)
    assert np.allclose(L, mr.MatrixLog6(T), atol=1e-12)


def test_independent_guard_stops_an_ordinary_case(suite, monkeypatch):
    """If the reference and the independent implementation disagree on an ordinary case
    (as the reference's MatrixExp6 cut-off makes them at tiny joint values), generation
    stops."""
    r = gi.DOC3
    inputs = {"thetalist": [0.1, 0.2, 0.3], "g": [0.0, 0.0, -9.8], "Mlist": r["Mlist"],
              "Glist": r["Glist"], "Slist": r["Slist"]}
    suite.add("GravityForces", "agrees", ["robot"], inputs)
    real = float64._rnea
    monkeypatch.setattr(float64, "_rnea", lambda *a: real(*a) + 1e-6)
    with pytest.raises(common.GenerationError, match="independent implementation"):
        suite.add("GravityForces", "disagrees", ["robot"], inputs)
