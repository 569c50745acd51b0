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


def wandering_ur5_target():
    """IKinSpace inputs: a target twice beyond the UR5's reach, started at the joint values
    of the unscaled pose; the Newton iterates wander, so they depend on the last bits."""
    rng = np.random.default_rng(5)
    robot = gi.UR5
    th = gi.rand_theta(rng, 6, 2.0)
    T = mr.FKinSpace(robot["M"], robot["Slist"], th)
    T[:3, 3] *= 2.0
    return {k: jsonio.input_json(k, v) for k, v in
            {"Slist": robot["Slist"], "M": robot["M"], "T": T, "thetalist0": th,
             "eomg": 1e-3, "ev": 1e-4}.items()}


def test_ik_stability_filter_rejects_a_wandering_case():
    """A far unreachable target for the full UR5: the Newton iterates depend on the last
    bits, so the case must not be kept."""
    inputs = wandering_ur5_target()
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


def test_beyond_case_where_the_reference_agrees_is_refused(suite):
    r = gi.DOC3
    inputs = {"thetalist": [0.1, 0.2, 0.3], "Mlist": r["Mlist"], "Glist": r["Glist"],
              "Slist": r["Slist"]}
    ref = reference.call_ref("MassMatrix", jsonio_inputs("MassMatrix", inputs))
    with pytest.raises(common.GenerationError, match="agrees on a beyond case"):
        suite.add("MassMatrix", "symmetric", ["edge"], inputs, mode="beyond", expected=ref)
    suite.add("MassMatrix", "symmetric, allowed", ["edge"], inputs, mode="beyond",
              expected=ref, must_differ=False)
    (case,) = suite.cases["MassMatrix"]
    assert case["flags"] == ["edge"] and "reference_output" not in case


def jsonio_inputs(fn, inputs):
    return {k: jsonio.input_json(k, v) for k, v in inputs.items()}


def test_singular_error_is_beyond_only_where_the_reference_answers(suite):
    """Izz = 1e-14 is singular by SPEC §6 rule 1 but the reference inverts it (flag
    beyond_reference, reference_output recorded); Izz = 0 makes the reference raise too (an
    ordinary error case)."""
    from gen import edges
    for izz in (1e-14, 0.0):
        suite.error("ForwardDynamics", f"Izz = {izz}", "singular",
                    edges.singular_inputs("ForwardDynamics", edges.one_joint(izz), 1),
                    flags=["edge", "singular"], beyond=True)
    tiny, zero = suite.cases["ForwardDynamics"]
    assert tiny["flags"][0] == "beyond_reference"
    assert abs(tiny["reference_output"]["result"][0]) > 1e13
    assert "beyond_reference" not in zero["flags"] and "reference_output" not in zero


def test_non_finite_inputs_are_encoded_and_flagged(suite):
    nan = float("nan")
    suite.add("Normalize", "NaN", ["edge"], {"V": [nan, 1.0, 2.0]}, mode="beyond",
              expected={"result": [nan] * 3}, must_differ=False)
    (case,) = suite.cases["Normalize"]
    assert case["input"]["V"] == ["NaN", 1.0, 2.0]
    assert case["expected"]["result"] == ["NaN"] * 3 and "non_finite" in case["flags"]
    with pytest.raises(common.GenerationError, match="non_finite flag on a finite input"):
        suite.add("Normalize", "finite", ["edge", "non_finite"], {"V": [1.0, 2.0]})
    with pytest.raises(common.GenerationError, match="non-finite expected for a finite"):
        suite.add("Normalize", "finite in, NaN out", ["edge"], {"V": [1.0, 2.0]},
                  mode="beyond", expected={"result": [nan, nan]})


def test_threshold_arithmetic_of_the_singular_cases():
    """float64.aba_pivots on the one-joint chain: D = Izz against 64ε (max|Iᴬ| = 1,
    ‖A‖₁ = 1), so 1e-14 is singular and 1e-13 is not."""
    from gen import edges
    for izz, singular in ((1e-14, True), (1.4e-14, True), (1e-13, False), (0.0, True)):
        ch = edges.one_joint(izz)
        ((i, D, thr),) = float64.aba_pivots([0.3], ch["Mlist"], ch["Glist"], ch["Slist"])
        assert D == izz and thr == 64 * np.finfo(float).eps
        assert float64.aba_singular([0.3], ch["Mlist"], ch["Glist"], ch["Slist"]) is singular


def test_a_case_classified_otherwise_under_another_kernel_is_dropped(suite, monkeypatch):
    """If one kernel's reference is clearly wrong and another's clearly right, the case
    is not kept in either class: on another processor the generator would decide
    otherwise."""
    R = gi.rot([0, 0, 1], 1.0)
    inputs = {"R": jsonio.input_json("R", R)}
    right = reference.call_ref("MatrixLog3", inputs)
    wrong = {"result": [[0.0] * 3] * 3}
    monkeypatch.setattr(suite_mod, "call_ref_all", lambda fn, inp: [right, wrong])
    suite.add("MatrixLog3", "flips", ["edge"], {"R": R}, mode="auto")
    monkeypatch.setattr(suite_mod, "call_ref_all", lambda fn, inp: [wrong, right])
    suite.add("MatrixLog3", "flips the other way", ["edge"], {"R": R}, mode="auto")
    assert suite.cases["MatrixLog3"] == []
    assert suite.unstable_count["MatrixLog3"] == 2 and suite.dropped["MatrixLog3"] == 2


def test_an_ordinary_value_that_moves_under_another_kernel_is_dropped(suite, monkeypatch):
    r = gi.DOC3
    inputs = {"thetalist": [0.1, 0.2, 0.3], "Mlist": r["Mlist"], "Glist": r["Glist"],
              "Slist": r["Slist"]}
    ref = reference.call_ref("MassMatrix", jsonio_inputs("MassMatrix", inputs))
    moved = {"result": [[x + 1e-7 for x in row] for row in ref["result"]]}
    monkeypatch.setattr(suite_mod, "call_ref_all", lambda fn, inp: [ref, ref, moved])
    suite.add("MassMatrix", "moves", ["robot"], inputs)
    assert suite.cases["MassMatrix"] == [] and suite.unstable_count["MassMatrix"] == 1
    monkeypatch.setattr(suite_mod, "call_ref_all", lambda fn, inp: [ref, ref, ref])
    suite.add("MassMatrix", "stays", ["robot"], inputs)
    assert len(suite.cases["MassMatrix"]) == 1


def test_the_kernels_really_differ():
    """The workers run different arithmetic: a far unreachable UR5 target, whose Newton
    iterates depend on the last bits, ends elsewhere under at least two of them, while the
    canonical answer is the same on every call."""
    from gen import oracle  # noqa: PLC0415
    inputs = wandering_ur5_target()
    answers = [v["thetalist"] for _, v in oracle.evaluate("IKinSpace", inputs)]
    assert len(oracle.kernel_names()) >= 2
    assert len({tuple(a) for a in answers}) >= 2
    assert reference.call_ref("IKinSpace", inputs)["thetalist"] == answers[0]
