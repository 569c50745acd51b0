"""Every chain of every robot of example-robot-data loads with mr-urdf's defaults.

    MR_URDF=target/release/mr-urdf build/urdf-venv/bin/python -m pytest \
        conformance/urdf/test_example_robot_data.py

The chains are `walk.chains()`: for each URDF of the package that Pinocchio parses, the
root → every leaf. A takeable chain (fixed joints, and revolute, continuous and prismatic
joints without a mimic, on the path) must load with the default `--inertia strict`, unless that is refused
for a non-physical inertia of a link that carries dynamics (SPEC §8 rule 5): then it must
load with `--inertia as_is`, and the refusal must name a link below the first joint. The
printed robot must be finite. A chain with a floating, planar or mimic joint on its path is
refused, naming a joint. The numbers of every takeable chain are checked against Pinocchio
by the fixtures `walk.py` writes (run by every runner in `make test-urdf`).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate  # noqa: E402
import walk  # noqa: E402

TOOL = os.environ.get("MR_URDF", str(generate.ROOT / "target" / "release" / "mr-urdf"))
CHAINS = walk.chains()
NON_PHYSICAL = ("not positive semi-definite", "triangle inequality")


def run(path, tip, inertia):
    cmd = [TOOL, "--tip", tip, "--inertia", inertia, "--", str(path)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def test_the_package_is_walked():
    """The walk covers the package (a broken glob would make every case vanish)."""
    assert len({c[0] for c in CHAINS}) == 67, "not the 67 URDF files of example-robot-data 6.0.0"
    assert sum(1 for c in CHAINS if c[3]) == 670, "not the 670 takeable chains of 6.0.0"


@pytest.mark.parametrize("case", CHAINS, ids=lambda c: f"{c[1]}:{c[2]}")
def test_chain_loads(case):
    path, _, tip, takeable = case
    res = run(path, tip, "strict")
    if not takeable:
        assert res.returncode == 1 and "<joint name=" in res.stderr, res.stderr
        return
    if res.returncode != 0 and any(k in res.stderr for k in NON_PHYSICAL):
        assert "<link name=" in res.stderr, res.stderr
        res = run(path, tip, "as_is")
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    for key in ("M", "Slist", "Blist", "Mlist", "Glist"):
        assert np.all(np.isfinite(np.asarray(doc[key], dtype=float))), key


def test_tiago_loads_strict():
    """TIAGo's antenna links (principal moments -3.5e-8, 3.5e-8, 9.1e-8) move with the base,
    so they are never weighed: the arm loads with the default inertia check."""
    path = next(c[0] for c in CHAINS if c[1].endswith("tiago_no_hand.urdf"))
    res = run(path, "arm_tool_link", "strict")
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout)["n"] == 8
