"""A script written for the reference runs unchanged against modern_robotics_rs after only
its import line is changed, and computes what the reference computes.

tests/scripts/ur5_session.py (FK, IK, dynamics, SimulateControl, a matplotlib plot saved
with the Agg backend) is run twice in subprocesses: as written (the reference), and with
``import modern_robotics as mr`` replaced by ``import modern_robotics_rs as mr``.
"""

import os
import subprocess
import sys

import numpy as np

SCRIPT = os.path.join(os.path.dirname(__file__), "scripts", "ur5_session.py")
IMPORT = "import modern_robotics as mr\n"


def run(source: str, out: str) -> str:
    path = os.path.join(out, "session.py")
    with open(path, "w") as f:
        f.write(source)
    done = subprocess.run([sys.executable, path, out], capture_output=True, text=True,
                          timeout=600, env={**os.environ, "MPLBACKEND": "Agg"})
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_script_runs_with_only_the_import_changed(tmp_path):
    source = open(SCRIPT).read()
    assert source.count(IMPORT) == 1
    ours = source.replace(IMPORT, "import modern_robotics_rs as mr\n")
    assert [a for a, b in zip(source.splitlines(), ours.splitlines()) if a != b] == [IMPORT.strip()]
    (tmp_path / "ref").mkdir()
    (tmp_path / "rs").mkdir()
    out_ref = run(source, str(tmp_path / "ref"))
    out_rs = run(ours, str(tmp_path / "rs"))
    assert "IK success: True" in out_rs
    assert out_rs == out_ref  # the printed, rounded results agree line by line
    png = tmp_path / "rs" / "simulation.png"
    assert png.stat().st_size > 10_000
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    ref = np.load(tmp_path / "ref" / "results.npz")
    rs = np.load(tmp_path / "rs" / "results.npz")
    for key in ref.files:
        assert rs[key].shape == ref[key].shape, key
        np.testing.assert_allclose(rs[key], ref[key], rtol=1e-6, atol=1e-7, err_msg=key)
