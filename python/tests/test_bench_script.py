"""python/bench/batched.py runs end to end on a few states and writes its JSON (the figures
themselves are timings and are not asserted)."""

import json
import os
import subprocess
import sys

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "bench", "batched.py")


def test_batched_benchmark_runs(tmp_path):
    out = tmp_path / "b.json"
    done = subprocess.run([sys.executable, SCRIPT, "--states", "3000", "--loop-states", "200",
                           "--reference-states", "5", "--repeat", "1", "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    res = json.loads(out.read_text())
    assert res["states"] == 3000 and res["n"] == 6
    assert set(res["batched"]) == {"1 thread", "2 threads", "all cores"}
    for r in res["batched"].values():
        assert r["states_per_s"] > 0
    assert "modern_robotics_rs.FKinSpace" in res["per_call"]
    assert "FKinSpace(float64 arrays)" in res["overhead_us"]
    assert "installed" in res["pytorch_mr"]
