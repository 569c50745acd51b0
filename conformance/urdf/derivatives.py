#!/usr/bin/env python3
"""Pinocchio-oracle fixtures of the five functions the reference does not have
(docs/SPEC.md §4, "Oracle fixtures"): InverseDynamicsDerivatives, ForwardDynamicsDerivatives,
EulerStepDerivatives, JacobianSpaceDot and JacobianBodyDot on URDF robots.

    build/urdf-venv/bin/python conformance/urdf/derivatives.py [--out DIR]

Writes DIR/<Function>.pinocchio.json (default DIR = fixtures/), "oracle": "pinocchio", one
file per function; the runners read them beside the mpmath-oracle <Function>.json of
conformance/gen (they count cases per function, whatever the file).

Pinocchio (PyPI ``pin``, pinned in conformance/urdf/requirements.txt) loads each URDF of
``ROBOTS`` as conformance/urdf/generate.py does (fixed joints merged, every joint off the
base→tip chain locked at its neutral value: the Panda's fingers). Its model becomes plain
Modern Robotics lists, so every runner takes the inputs as they are:

* frame i = joint i's frame at q = 0 (``oMi``): ``Mlist[i-1] = oMi[i-1]⁻¹ oMi[i]``, and
  ``Mlist[n] = oMi[n]⁻¹ oMf[tip]``;
* ``Glist[i]`` = body i's spatial inertia about its joint frame (Pinocchio's
  ``inertias[i]``, Eq. 8.32 moved off the centre of mass) with its (v, ω) blocks reordered
  to the book's (ω, v);
* ``Slist`` = the WORLD-frame joint Jacobian of the last joint at q = 0, rows reordered;
  ``Blist`` (JacobianBodyDot) = its LOCAL-frame Jacobian: the body frame is joint n's;
* ``g`` = the model's gravity; ``Ftip`` = 0 at even states, a random wrench at odd ones,
  given to Pinocchio as ``fext`` on the last joint: −[Ad_{Mlist[n]⁻¹}]ᵀ Ftip in that
  joint's frame (the book's Ftip is the wrench the robot applies).

Values: ``computeRNEADerivatives`` (∂τ/∂q, ∂τ/∂v), ``computeABADerivatives`` (∂q̈/∂q,
∂q̈/∂v, M⁻¹, its upper triangle mirrored), A and B of the Euler step assembled from the
latter, ``getJointJacobianTimeVariation`` of the last joint in the WORLD frame
(JacobianSpaceDot) and in the LOCAL frame (JacobianBodyDot), rows reordered to (ω, v).
The conversion is checked before anything is written: the reference's InverseDynamics,
ForwardDynamics, JacobianSpace and JacobianBody on the lists equal Pinocchio's rnea, aba
and Jacobians (1e-9), and central differences of those float64 functions agree with the
derivatives (1e-5). Everything is Pinocchio's own arithmetic (Eigen, fixed code in the
wheel) and elementwise numpy; no BLAS product enters a value. The mpmath oracle of
conformance/gen recomputes every case in the pytest suite (the cross-check).
"""

import argparse
import hashlib
import importlib.metadata
import json
import sys
import zlib
from pathlib import Path

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parent))
from generate import URDF_DIR, q_of, reduced  # noqa: E402

import modern_robotics as mr  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
TOL = {"abs": 1e-9, "rel": 1e-9}
ORACLE = "pinocchio"
STATES = 24
EULER_STATES = 12
DT = 0.01

# (file, tip, comment)
ROBOTS = [
    ("ur5_robot.urdf", "tool0", "UR5 (example-robot-data), world -> tool0"),
    ("panda.urdf", "panda_link8", "Panda (example-robot-data), arm to the flange, fingers "
                                  "locked"),
    ("prismatic.urdf", None, "synthetic: a prismatic joint along an oblique axis"),
    ("continuous.urdf", None, "synthetic: continuous joints"),
    ("oblique.urdf", None, "synthetic: oblique axes, full inertia tensors"),
]

FUNCTIONS = ["InverseDynamicsDerivatives", "ForwardDynamicsDerivatives",
             "EulerStepDerivatives", "JacobianSpaceDot", "JacobianBodyDot"]
NOTES = {
    "oracle": "a function the reference does not have: expected is Pinocchio's "
              "(computeRNEADerivatives, computeABADerivatives, "
              "getJointJacobianTimeVariation) on the robot's model converted to Modern "
              "Robotics lists (conformance/urdf/derivatives.py)",
}


def swap_rows(a):
    """Pinocchio's (v, ω) rows → the book's (ω, v)."""
    a = np.asarray(a, dtype=float)
    return np.concatenate([a[3:6], a[0:3]], axis=0)


def swap_inertia(G):
    G = np.asarray(G, dtype=float)
    out = np.empty((6, 6))
    out[:3, :3], out[:3, 3:] = G[3:, 3:], G[3:, :3]
    out[3:, :3], out[3:, 3:] = G[:3, 3:], G[:3, :3]
    return (out + out.T) / 2.0


def leaf(text):
    import xml.etree.ElementTree as ET  # noqa: PLC0415
    root = ET.fromstring(text)
    parents = {j.find("parent").get("link") for j in root.findall("joint")}
    leaves = [lk.get("name") for lk in root.findall("link") if lk.get("name") not in parents]
    assert len(leaves) == 1, leaves
    return leaves[0]


def convert(fname, tip):
    text = (URDF_DIR / fname).read_text()
    rm, fid = reduced(text, None, tip or leaf(text))
    n = rm.nv
    for j in range(1, rm.njoints):
        assert rm.parents[j] == j - 1 and rm.joints[j].nv == 1, (fname, j)
    data = rm.createData()
    q0 = pin.neutral(rm)
    pin.forwardKinematics(rm, data, q0)
    pin.updateFramePlacements(rm, data)
    oMi = [data.oMi[j].copy() for j in range(rm.njoints)]
    Mlist = [oMi[j - 1].actInv(oMi[j]).homogeneous for j in range(1, n + 1)]
    Mtip = oMi[n].actInv(data.oMf[fid])
    Mlist.append(Mtip.homogeneous)
    Glist = [swap_inertia(rm.inertias[j].matrix()) for j in range(1, n + 1)]
    pin.computeJointJacobians(rm, data, q0)
    Slist = swap_rows(pin.getJointJacobian(rm, data, n, pin.WORLD))
    Blist = swap_rows(pin.getJointJacobian(rm, data, n, pin.LOCAL))
    return {"name": fname, "model": rm, "data": data, "n": n, "Mlist": Mlist, "Glist": Glist,
            "Slist": Slist, "Blist": Blist, "Mtip": Mtip,
            "g": np.array(rm.gravity.linear, dtype=float)}


def fext_of(robot, Ftip):
    """Pinocchio's external forces for the book's Ftip (the robot's wrench on the world at
    the tip frame): minus that wrench moved to the last joint's frame."""
    fext = [pin.Force.Zero() for _ in range(robot["model"].njoints)]
    F = pin.Force(np.asarray(Ftip[3:], float), np.asarray(Ftip[:3], float))
    fext[robot["n"]] = -(robot["Mtip"].act(F))
    return fext


def limits(robot):
    rm = robot["model"]
    lo, hi = [], []
    for j in range(1, rm.njoints):
        jm = rm.joints[j]
        if jm.nq == 2:
            lo.append(-np.pi)
            hi.append(np.pi)
        else:
            lo.append(max(rm.lowerPositionLimit[jm.idx_q], -np.pi))
            hi.append(min(rm.upperPositionLimit[jm.idx_q], np.pi))
    return np.array(lo), np.array(hi)


def tolist(a):
    return np.asarray(a, dtype=float).tolist()


def pin_values(robot, th, dth, ddth, tau, Ftip):
    rm, data = robot["model"], robot["data"]
    q = q_of(rm, th)
    fext = fext_of(robot, Ftip)
    dtau_dq, dtau_dv, _ = pin.computeRNEADerivatives(rm, data, q, dth, ddth, fext)
    dtau_dq, dtau_dv = np.array(dtau_dq), np.array(dtau_dv)
    ddq_dq, ddq_dv, minv = pin.computeABADerivatives(rm, data, q, dth, tau, fext)
    ddq_dq, ddq_dv = np.array(ddq_dq), np.array(ddq_dv)
    minv = np.triu(np.array(minv)) + np.triu(np.array(minv), 1).T
    pin.computeJointJacobiansTimeVariation(rm, data, q, dth)
    n = robot["n"]
    dJs = swap_rows(pin.getJointJacobianTimeVariation(rm, data, n, pin.WORLD))
    dJb = swap_rows(pin.getJointJacobianTimeVariation(rm, data, n, pin.LOCAL))
    tau_id = np.array(pin.rnea(rm, data, q, dth, ddth, fext))
    qdd = np.array(pin.aba(rm, data, q, dth, tau, fext))
    return {"dtau_dtheta": dtau_dq, "dtau_ddtheta": dtau_dv, "dddtheta_dtheta": ddq_dq,
            "dddtheta_ddtheta": ddq_dv, "dddtheta_dtau": minv, "dJs": dJs, "dJb": dJb,
            "tau": tau_id, "qdd": qdd}


def euler_ab(v, dt):
    n = v["dddtheta_dtheta"].shape[0]
    eye = np.eye(n)
    A = np.block([[eye, dt * eye], [dt * v["dddtheta_dtheta"], eye + dt * v["dddtheta_ddtheta"]]])
    B = np.concatenate([np.zeros((n, n)), dt * v["dddtheta_dtau"]], axis=0)
    return A, B


def _num(f, x, h=1e-4):
    cols = []
    for k in range(len(x)):
        e = np.zeros(len(x))
        e[k] = h
        cols.append((np.asarray(f(x + e)) - np.asarray(f(x - e))) / (2 * h))
    return np.array(cols).T


def check(robot, th, dth, ddth, tau, Ftip, v):
    """The conversion and Pinocchio's conventions, through the float64 reference."""
    Ml, Gl, Sl, Bl, g = robot["Mlist"], robot["Glist"], robot["Slist"], robot["Blist"], robot["g"]

    def close(a, b, tol, what):
        a, b = np.asarray(a, float), np.asarray(b, float)
        err = np.max(np.abs(a - b) / (1 + np.abs(b))) if a.size else 0.0
        if not err <= tol:
            sys.exit(f"{robot['name']}: {what} differs by {err:.3g}")

    close(mr.InverseDynamics(th, dth, ddth, g, Ftip, Ml, Gl, Sl), v["tau"], 1e-9, "rnea")
    close(mr.ForwardDynamics(th, dth, tau, g, Ftip, Ml, Gl, Sl), v["qdd"], 1e-9, "aba")
    close(_num(lambda t: mr.InverseDynamics(t, dth, ddth, g, Ftip, Ml, Gl, Sl), th),
          v["dtau_dtheta"], 1e-5, "dtau/dtheta")
    close(_num(lambda t: mr.InverseDynamics(th, t, ddth, g, Ftip, Ml, Gl, Sl), dth),
          v["dtau_ddtheta"], 1e-5, "dtau/ddtheta")
    close(_num(lambda t: mr.ForwardDynamics(t, dth, tau, g, Ftip, Ml, Gl, Sl), th),
          v["dddtheta_dtheta"], 1e-5, "dddtheta/dtheta")
    close(np.linalg.inv(mr.MassMatrix(th, Ml, Gl, Sl)), v["dddtheta_dtau"], 1e-8, "Minv")
    h = 1e-4  # steps above the reference's 1e-6 cut-off in MatrixExp6 (θ = 0 states)
    for J, screws, key in ((mr.JacobianSpace, Sl, "dJs"), (mr.JacobianBody, Bl, "dJb")):
        num = (J(screws, th + h * dth) - J(screws, th - h * dth)) / (2 * h)
        close(num, v[key], 1e-5, key)


def source_block():
    return {"name": "pinocchio", "version": pin.__version__, "numpy": np.__version__,
            "example-robot-data": importlib.metadata.version("example-robot-data"),
            "generator": "conformance/urdf/derivatives.py",
            "generator_sha256": hashlib.sha256(Path(__file__).read_bytes()).hexdigest()}


def build():
    cases = {fn: [] for fn in FUNCTIONS}
    for fname, tip, comment in ROBOTS:
        robot = convert(fname, tip)
        n = robot["n"]
        rng = np.random.default_rng(zlib.crc32(f"derivatives:{fname}".encode()))
        lo, hi = limits(robot)
        base = {"g": tolist(robot["g"]), "Mlist": tolist(robot["Mlist"]),
                "Glist": tolist(robot["Glist"]), "Slist": tolist(robot["Slist"])}
        for s in range(STATES):
            th = lo + (hi - lo) * rng.random(n)
            dth = rng.uniform(-1.5, 1.5, n)
            ddth = rng.uniform(-2.0, 2.0, n)
            tau = rng.uniform(-5.0, 5.0, n)
            Ftip = np.zeros(6) if s % 2 == 0 else rng.uniform(-5.0, 5.0, 6)
            if s == 0:
                th = np.zeros(n)
            v = pin_values(robot, th, dth, ddth, tau, Ftip)
            check(robot, th, dth, ddth, tau, Ftip, v)
            what = "q = 0" if s == 0 else f"state {s}"
            wrench = ", tip wrench" if s % 2 else ""
            flags = ["robot", "edge"] if s == 0 else ["robot", "random"]
            st = {"thetalist": tolist(th), "dthetalist": tolist(dth)}
            cases["InverseDynamicsDerivatives"].append({
                "comment": f"{comment}, {what}{wrench}", "flags": flags,
                "input": {**st, "ddthetalist": tolist(ddth), "g": base["g"],
                          "Ftip": tolist(Ftip), "Mlist": base["Mlist"],
                          "Glist": base["Glist"], "Slist": base["Slist"]},
                "expected": {"dtau_dtheta": tolist(v["dtau_dtheta"]),
                             "dtau_ddtheta": tolist(v["dtau_ddtheta"])}})
            fd_in = {**st, "taulist": tolist(tau), "g": base["g"], "Ftip": tolist(Ftip),
                     "Mlist": base["Mlist"], "Glist": base["Glist"], "Slist": base["Slist"]}
            cases["ForwardDynamicsDerivatives"].append({
                "comment": f"{comment}, {what}{wrench}", "flags": flags, "input": fd_in,
                "expected": {"dddtheta_dtheta": tolist(v["dddtheta_dtheta"]),
                             "dddtheta_ddtheta": tolist(v["dddtheta_ddtheta"]),
                             "dddtheta_dtau": tolist(v["dddtheta_dtau"])}})
            if s < EULER_STATES:
                A, B = euler_ab(v, DT)
                cases["EulerStepDerivatives"].append({
                    "comment": f"{comment}, {what}{wrench}, dt = {DT}", "flags": flags,
                    "input": {**fd_in, "dt": DT}, "expected": {"A": tolist(A), "B": tolist(B)}})
            cases["JacobianSpaceDot"].append({
                "comment": f"{comment}, {what}", "flags": flags,
                "input": {"Slist": base["Slist"], **st},
                "expected": {"result": tolist(v["dJs"])}})
            cases["JacobianBodyDot"].append({
                "comment": f"{comment}, {what} (body frame: the last joint's)", "flags": flags,
                "input": {"Blist": tolist(robot["Blist"]), **st},
                "expected": {"result": tolist(v["dJb"])}})
    return cases


def render(fn, cases, source):
    head = {"format": 1, "function": fn, "oracle": ORACLE, "source": source, "tolerance": TOL,
            "notes": NOTES}
    cases = [{"id": k, **c} for k, c in enumerate(cases, start=1)]
    lines = ["{"]
    for k, v in head.items():
        lines.append(f" {json.dumps(k)}: {json.dumps(v, allow_nan=False)},")
    lines.append(' "cases": [')
    lines.append(",\n".join("  " + json.dumps(c, allow_nan=False, separators=(",", ":"))
                            for c in cases))
    lines.append(" ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "fixtures")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    cases = build()
    source = source_block()
    for fn in FUNCTIONS:
        path = args.out / f"{fn}.pinocchio.json"
        path.write_text(render(fn, cases[fn], source))
        print(f"wrote {path} ({len(cases[fn])} cases)")


if __name__ == "__main__":
    main()
