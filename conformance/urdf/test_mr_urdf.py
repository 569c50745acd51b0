"""`mr-urdf` on every shipped URDF, checked through the Python reference against Pinocchio.

    MR_URDF=target/release/mr-urdf build/urdf-venv/bin/python -m pytest conformance/urdf

For each robot chain of generate.ROBOTS: run the tool, check its JSON has exactly the
documented keys and shapes, then at 20 random states compare the reference's FKinSpace,
JacobianSpace, InverseDynamics, MassMatrix and ForwardDynamics on the printed M, Slist,
Mlist, Glist, g with Pinocchio's frame placement, WORLD Jacobian, rnea, crba and aba on the
same URDF (side branches locked at neutral) to 1e-9. Each malformed file must make the tool
exit with status 1 and a one-line message.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import modern_robotics as mr
import numpy as np
import pinocchio as pin
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate  # noqa: E402

ROOT = generate.ROOT
TOOL = os.environ.get("MR_URDF", str(ROOT / "target" / "release" / "mr-urdf"))
KEYS = {"name", "base", "tip", "n", "joints", "types", "M", "Slist", "Blist", "Mlist",
        "Glist", "lower", "upper", "velocity", "effort", "g"}
TOL = 1e-9


def run(path, base=None, tip=None, options=None):
    cmd = [TOOL, str(path)]
    if base is not None:
        cmd += ["--base", base]
    if tip is not None:
        cmd += ["--tip", tip]
    for key, value in (options or {}).items():
        cmd += [f"--{key}", value]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60)


def close(a, e, what):
    a, e = np.asarray(a, dtype=float), np.asarray(e, dtype=float)
    assert a.shape == e.shape, what
    err = np.abs(a - e) - (TOL + TOL * np.abs(e))
    assert np.all(err <= 0), f"{what}: max error {np.max(np.abs(a - e)):.3e}"


@pytest.mark.parametrize("spec", generate.ROBOTS, ids=lambda s: f"{s[0]}:{s[2]}")
def test_tool_matches_pinocchio(spec):
    fname, base, tip = spec[:3]
    res = run(generate.URDF_DIR / fname, base, tip, spec[4] if len(spec) > 4 else None)
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert set(doc) == KEYS
    n = doc["n"]
    assert len(doc["joints"]) == len(doc["types"]) == n
    assert doc["g"] == [0, 0, -9.81]
    m_home = np.array(doc["M"])
    s_list = np.array(doc["Slist"]).reshape(6, n)
    b_list = np.array(doc["Blist"]).reshape(6, n)
    mlist = np.array(doc["Mlist"])
    glist = np.array(doc["Glist"])
    assert m_home.shape == (4, 4) and mlist.shape == (n + 1, 4, 4) and glist.shape == (n, 6, 6)
    for key in ("lower", "upper", "velocity", "effort"):
        assert len(doc[key]) == n
    for k, t in enumerate(doc["types"]):
        assert (doc["lower"][k] is None) == (t == "continuous")
    close(mr.Adjoint(mr.TransInv(m_home)) @ s_list, b_list, "Blist = Ad(M^-1) Slist")

    text = (generate.URDF_DIR / fname).read_text()
    tip_name = doc["tip"]
    rm, fid = generate.reduced(text, base, tip_name)
    assert [rm.names[i] for i in range(1, rm.njoints)] == doc["joints"]
    data = rm.createData()
    g = np.array(doc["g"], dtype=float)
    rng = np.random.default_rng(generate.seed("mr-urdf " + fname + str(tip)))
    lo = np.array([-np.pi if x is None else x for x in doc["lower"]])
    hi = np.array([np.pi if x is None else x for x in doc["upper"]])
    ftip = np.zeros(6)
    for _ in range(20):
        theta = lo + (hi - lo) * rng.random(n)
        dtheta, ddtheta = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
        tau = rng.uniform(-5, 5, n)
        q = generate.q_of(rm, theta)
        pin.computeJointJacobians(rm, data, q)
        pin.framesForwardKinematics(rm, data, q)
        close(mr.FKinSpace(m_home, s_list, theta), data.oMf[fid].homogeneous, "FKinSpace")
        close(mr.JacobianSpace(s_list, theta),
              generate.swap(pin.getFrameJacobian(rm, data, fid, pin.WORLD)), "JacobianSpace")
        close(mr.InverseDynamics(theta, dtheta, ddtheta, g, ftip, mlist, glist, s_list),
              pin.rnea(rm, data, q, dtheta, ddtheta), "InverseDynamics")
        mass = np.array(pin.crba(rm, data, q))
        close(mr.MassMatrix(theta, mlist, glist, s_list), np.triu(mass) + np.triu(mass, 1).T,
              "MassMatrix")
        close(mr.ForwardDynamics(theta, dtheta, tau, g, ftip, mlist, glist, s_list),
              pin.aba(rm, data, q, dtheta, tau), "ForwardDynamics")


@pytest.mark.parametrize("path", sorted((generate.URDF_DIR / "malformed").glob("*.urdf")),
                         ids=lambda p: p.name)
def test_tool_rejects_malformed(path):
    case = next(c for c in generate.malformed_cases() if c["comment"].startswith(
        f"malformed/{path.name}:"))
    res = run(path, case["input"]["base"], case["input"]["tip"])
    assert res.returncode == 1
    assert res.stdout == ""
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "RobotFromURDF: " in lines[0], res.stderr
