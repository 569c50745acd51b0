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
