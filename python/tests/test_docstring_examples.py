"""The reference's own docstring examples, run unchanged against modern_robotics_rs.

Every function of the installed reference ``modern_robotics`` (core.py) documents an
"Example Input" block of Python and, for most, the "Output" it prints. The blocks are
extracted from the installed reference at test time (not copied here), run with ``mr`` bound
to ``modern_robotics_rs`` (``import modern_robotics`` lines are pointed at it: that is the
only change), and

* where the block ends by defining the inputs, the function is called with them (by the
  reference's parameter names) and every number and boolean of the printed "Output" must
  match, to the digits printed;
* where the block makes the call itself and plots (the three trajectory simulators), its
  results must match what the same block gives with the reference (abs 1e-4 + rel 1e-6: the
  InverseDynamicsTrajectory example starts at joint values near 1e-7, where the reference
  drops the rotation and is off by up to 7e-5 N·m, docs/SPEC.md §5). The plotting tail of
  the ForwardDynamicsTrajectory example is mis-indented in the reference itself (it does not
  compile, whatever the module): that example runs up to its "# Output using matplotlib"
  comment, and the test checks that the full block indeed fails to compile.
"""

from __future__ import annotations

import inspect
import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import modern_robotics as ref  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import modern_robotics_rs as mr  # noqa: E402

HEADER = re.compile(r"^\s*Example Inputs?\b.*:\s*$", re.IGNORECASE)
OUTPUT = re.compile(r"^\s*Output:\s*$")
TOKEN = re.compile(r"True|False|[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")

# The outputs the self-calling examples bind, by function.
BOUND = {
    "InverseDynamicsTrajectory": ("taumat",),
    "ForwardDynamicsTrajectory": ("thetamat", "dthetamat"),
    "SimulateControl": ("taumat", "thetamat"),
}


def example(name: str) -> tuple[str, str | None]:
    """(the example's code, dedented; the printed output or None)."""
    doc = getattr(ref, name).__doc__
    lines = doc.splitlines()
    start = next(i for i, line in enumerate(lines) if HEADER.match(line))
    end = next((i for i in range(start + 1, len(lines)) if OUTPUT.match(lines[i])), len(lines))
    body = [line for line in lines[start + 1:end]]
    first = next(line for line in body if line.strip())
    k = len(first) - len(first.lstrip())
    code = "\n".join(line[k:] if not line[:k].strip() else line.lstrip() for line in body)
    output = "\n".join(lines[end + 1:]) if end < len(lines) else None
    return code, output


def swap_module(code: str) -> str:
    code = re.sub(r"\bimport modern_robotics as mr\b", "import modern_robotics_rs as mr", code)
    return re.sub(r"\bfrom modern_robotics import\b", "from modern_robotics_rs import", code)


def flatten(x) -> list:
    if isinstance(x, (bool, np.bool_)):
        return [bool(x)]
    if isinstance(x, (tuple, list)):
        return [y for e in x for y in flatten(e)]
    if isinstance(x, np.ndarray):
        return [float(v) for v in x.ravel()]
    return [float(x)]


def printed(output: str) -> list[tuple[object, float]]:
    """The printed values with the resolution they were printed at."""
    out = []
    for tok in TOKEN.findall(output):
        if tok in ("True", "False"):
            out.append((tok == "True", 0.0))
            continue
        mant = re.split("[eE]", tok)[0]
        decimals = len(mant.split(".")[1]) if "." in mant else 0
        scale = 10.0 ** int(re.split("[eE]", tok)[1]) if re.search("[eE]", tok) else 1.0
        out.append((float(tok), 10.0 ** -decimals * scale))
    return out


def runnable(code: str) -> str:
    """The block, or its part before the plotting tail if the block does not compile."""
    try:
        compile(code, "<docstring example>", "exec")
        return code
    except SyntaxError:
        head = code.split("# Output using matplotlib")[0]
        assert head != code, "the block does not compile and has no plotting tail to drop"
        return head


def run_block(code: str, module) -> dict:
    ns = {"np": np, "mr": module, "__name__": "__docstring_example__"}
    exec(compile(code, "<docstring example>", "exec"), ns)  # noqa: S102
    plt.close("all")
    return ns


@pytest.mark.parametrize("name", mr.FUNCTIONS)
def test_docstring_example(name):
    code, output = example(name)
    code = runnable(code)
    ours = swap_module(code)
    assert "modern_robotics_rs" in ours or "modern_robotics" not in code
    ns = run_block(ours, mr)
    if name in BOUND:
        theirs = run_block(code.replace("import modern_robotics as mr", ""), ref)
        for var in BOUND[name]:
            a, e = ns[var], theirs[var]
            assert isinstance(a, np.ndarray) and a.dtype == np.float64
            assert a.shape == e.shape, var
            np.testing.assert_allclose(a, e, rtol=1e-6, atol=1e-4, err_msg=var)
        return
    params = list(inspect.signature(getattr(ref, name)).parameters)
    result = getattr(mr, name)(*[ns[p] for p in params])
    assert output is not None, f"{name}: the reference prints no output"
    want = printed(output)
    got = flatten(result)
    assert len(got) == len(want), f"{name}: {len(got)} values, the docstring prints {len(want)}"
    for i, (g, (w, res)) in enumerate(zip(got, want)):
        if isinstance(w, bool):
            assert g is w, f"{name}[{i}]: {g} != {w}"
        else:
            assert abs(g - w) <= res + 1e-6 * max(1.0, abs(w)), f"{name}[{i}]: {g} vs printed {w}"
