"""The worked examples under examples/python run and do what they say.

ilqr_swingup.py: iLQR on the URDF double pendulum with the package's EulerStepDerivatives,
run as a user runs it (a subprocess from the repository root, writing its plot to
build/examples/ilqr_swingup.png): exit status 0, the cost decreasing at every iteration,
the final state within the stated tolerance of the goal, a PNG written.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys

from common import ROOT

EXAMPLES = os.path.join(ROOT, "examples", "python")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_ilqr_swingup_converges_and_writes_its_plot():
    script = os.path.join(EXAMPLES, "ilqr_swingup.py")
    png = os.path.join(ROOT, "build", "examples", "ilqr_swingup.png")
    if os.path.exists(png):
        os.remove(png)
    env = {**os.environ, "MPLBACKEND": "Agg"}
    run = subprocess.run([sys.executable, script], cwd=ROOT, env=env, capture_output=True,
                         text=True, timeout=120)
    out = run.stdout
    assert run.returncode == 0, out + run.stderr
    costs = [float(c) for c in re.findall(r"^iteration +\d+: cost +([0-9.eE+-]+)", out, re.M)]
    assert len(costs) >= 3, out
    assert all(b < a for a, b in zip(costs, costs[1:])), costs
    assert costs[-1] < 1e-2 * costs[0], costs
    error = float(re.search(r"final state error .* = ([0-9.eE+-]+) \(tolerance ([0-9.]+)\)",
                            out).group(1))
    tolerance = float(re.search(r"\(tolerance ([0-9.]+)\)", out).group(1))
    assert error <= tolerance <= 0.05, out
    assert re.search(r"^converged$", out, re.M), out
    assert f"wrote {png}" in out
    with open(png, "rb") as f:
        assert f.read(8) == PNG_MAGIC
    assert os.path.getsize(png) > 10_000


def test_ilqr_swingup_uses_only_the_analytic_derivatives():
    """No finite differences in the example: its (A, B) come from the package."""
    with open(os.path.join(EXAMPLES, "ilqr_swingup.py"), encoding="utf-8") as f:
        src = f.read()
    assert "euler_step_derivatives_batch" in src
    code = "\n".join(line for line in src.splitlines() if not line.lstrip().startswith("#"))
    assert not re.search(r"\beps\b|\+ *h\b|/ *\(2 *\* *h\)", code)


def _solutions(text):
    """(family, count, [(θ, kind)]) of the all_ik_ur5 examples' output."""
    lines = text.strip().splitlines()
    head = re.fullmatch(r"(\w+): (\d+) solutions", lines[0])
    assert head, text
    rows = []
    for line in lines[1:]:
        *nums, kind = line.split()
        rows.append(([float(x) for x in nums], kind))
    return head.group(1), int(head.group(2)), rows


def test_all_ik_ur5_prints_every_solution_of_the_expected_text():
    """examples/all-ik/all_ik_ur5.py prints examples/all-ik/expected.txt (the Rust, C and C++
    versions are compared with the same file by make test-rust and test-capi), and that file
    holds 8 exact, distinct solutions of the target, checked with the reference's own
    FKinSpace, θ* first."""
    import numpy as np
    import modern_robotics as ref
    import modern_robotics_rs as mr

    folder = os.path.join(ROOT, "examples", "all-ik")
    run = subprocess.run([sys.executable, os.path.join(folder, "all_ik_ur5.py")], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stdout + run.stderr
    with open(os.path.join(folder, "expected.txt")) as f:
        expected = f.read()
    family, count, rows = _solutions(run.stdout)
    e_family, e_count, e_rows = _solutions(expected)
    assert (family, count) == (e_family, e_count) == ("three_parallel_two_intersecting", 8)
    for (q, kind), (eq, ekind) in zip(rows, e_rows):
        assert kind == ekind == "exact"
        assert np.allclose(q, eq, atol=1e-6, rtol=0)

    robot = mr.Robot.from_urdf_file(
        os.path.join(ROOT, "fixtures", "robots", "urdf", "ur5_robot.urdf"), tip="tool0")
    M, Slist = np.array(robot.M), np.array(robot.Slist)
    goal = np.array([0.3, -1.0, 1.2, -0.5, 0.6, 0.3])
    T = ref.FKinSpace(M, Slist, goal)
    assert np.allclose(e_rows[0][0], goal, atol=1e-6)
    for q, _ in e_rows:
        # Printed to 6 decimals: the pose agrees to what 5e-7 rad per joint allows.
        assert np.allclose(ref.FKinSpace(M, Slist, np.array(q)), T, atol=1e-5)
    wrapped = [np.mod(np.array(q) + np.pi, 2 * np.pi) for q, _ in e_rows]
    for i in range(len(wrapped)):
        for j in range(i):
            assert np.max(np.abs(wrapped[i] - wrapped[j])) > 1e-3
