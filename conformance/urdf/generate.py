#!/usr/bin/env python3
"""Generate the URDF-import fixtures (format 1) with Pinocchio as the oracle.

    build/urdf-venv/bin/python conformance/urdf/generate.py [--out DIR]

Writes DIR/RobotFromURDF.json and DIR/RobotFromURDFStates.json (default DIR = fixtures/urdf/)
from the URDF files under fixtures/robots/urdf/ (see ROBOTS below and the malformed/ folder).

Pinocchio (PyPI ``pin``, pinned in conformance/urdf/requirements.txt) loads every URDF
itself: the root link fixed to the world, fixed joints merged into their parent bodies, and
every joint off the base→tip chain locked at its neutral value with
``pinocchio.buildReducedModel`` (so the side branches' masses are lumped into the chain).
Nothing here uses the project's importer. The cases are

* RobotFromURDF, one per robot: the importer's ``M`` (Pinocchio's tip frame at q = 0),
  ``Slist`` (Pinocchio's frame Jacobian at q = 0 in the WORLD frame — the space Jacobian —
  reordered from Pinocchio's [v; ω] to the textbook's [ω; v]), ``Blist`` (the LOCAL frame
  Jacobian at q = 0, the body Jacobian, reordered likewise), ``n`` and the limits read from
  the URDF's <limit> elements (an unbounded limit is written as "Infinity"/"-Infinity"; the
  robot JSON spells it null);
* RobotFromURDF, one per file of malformed/: ``expected_error: invalid_argument``;
* RobotFromURDFStates, one per robot: STATES random states (θ inside the limits, θ̇, θ̈, τ)
  as rows of ``thetamat``, ``dthetamat``, ``ddthetamat``, ``taumat`` and Pinocchio's answers:
  FKinSpace (oMf of the tip frame), JacobianSpace (WORLD frame Jacobian, [ω; v]),
  InverseDynamics (rnea, gravity [0, 0, −9.81]), MassMatrix (crba, symmetrised) and
  ForwardDynamics (aba), all with no tip wrench.

Deterministic: one numpy Generator per robot seeded from the robot's name.
"""

import argparse
import hashlib
import importlib.metadata
import json
import re
import sys
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np
import pinocchio as pin

ROOT = Path(__file__).resolve().parents[2]
URDF_DIR = ROOT / "fixtures" / "robots" / "urdf"
STATES = 20
TOL = {"abs": 1e-9, "rel": 1e-9}

# (file, base, tip, comment[, options]): base/tip None = the importer's default; options are
# extra inputs of the case (the inertia option).
ROBOTS = [
    ("ur5_robot.urdf", None, "tool0", "UR5 (example-robot-data), world -> tool0"),
    ("ur5_robot.urdf", "base_link", "ee_link", "UR5 (example-robot-data), base_link -> ee_link"),
    ("panda.urdf", None, "panda_hand_tcp",
     "Panda (example-robot-data), hand and fingers locked and lumped"),
    ("panda.urdf", None, "panda_link8", "Panda (example-robot-data), arm only to the flange"),
    ("prismatic.urdf", None, None, "prismatic joint along an oblique axis, rotated origins"),
    ("fixed_mid.urdf", None, None, "fixed joints mid-chain and at the tip"),
    ("oblique.urdf", None, None, "non-unit, non-axis-aligned axes, full inertia tensors"),
    ("continuous.urdf", None, None, "continuous joints with and without <limit>"),
    ("massless.urdf", None, None, "massless links (no <inertial>, zero mass)"),
    ("branched.urdf", None, "right_tcp",
     "branched tree: left arm, camera (floating), mimic finger locked and lumped"),
    ("branched.urdf", None, "left_lower", "branched tree, the other arm"),
    ("one_dof.urdf", None, None, "one degree of freedom"),
    ("xml_features.urdf", None, None,
     "XML declaration, processing instruction, comments, CDATA, a character reference, "
     "namespaced elements and attributes (ignored)"),
    ("base_fixed_bad_inertia.urdf", None, "tool",
     "a non-physical inertia on a link fixed to the base: never weighed, loads strict"),
    ("cad_inertia.urdf", None, None,
     "chain inertias breaking the triangle inequality, loaded as_is", {"inertia": "as_is"}),
]


def seed(name):
    return zlib.crc32(name.encode())


def tolist(a):
    return np.asarray(a, dtype=float).tolist()


def limits_from_xml(text, joint_names):
    """Per-joint lower, upper, velocity, effort straight from the URDF's <limit> elements
    (continuous joints have no position limits; a missing attribute is unbounded)."""
    root = ET.fromstring(text)
    by_name = {j.get("name"): j for j in root.findall("joint")}
    out = {"lower": [], "upper": [], "velocity": [], "effort": []}
    for name in joint_names:
        j = by_name[name]
        lim = j.find("limit")
        get = (lambda k, d: float(lim.get(k)) if lim is not None and lim.get(k) is not None
               else d)
        if j.get("type") == "continuous":
            out["lower"].append("-Infinity")
            out["upper"].append("Infinity")
        else:
            out["lower"].append(get("lower", 0.0))
            out["upper"].append(get("upper", 0.0))
        out["velocity"].append(get("velocity", "Infinity"))
        out["effort"].append(get("effort", "Infinity"))
    return out


def reduced(text, base, tip):
    """Pinocchio's model of the chain to `tip`, side branches locked at neutral.

    Processing instructions (other than the XML declaration) are taken out of the copy
    Pinocchio reads: its tinyxml2 refuses them, though they are well-formed XML and carry
    no meaning for a URDF."""
    model = pin.buildModelFromXML(re.sub(r"<\?(?!xml[\s?])[^?]*\?>", "", text))
    fid = model.getFrameId(tip)
    if fid >= len(model.frames):
        raise SystemExit(f"Pinocchio has no frame {tip}")
    chain = set()
    j = model.frames[fid].parentJoint
    while j != 0:
        chain.add(j)
        j = model.parents[j]
    if base is not None:
        # The base must be fixed to the world in Pinocchio's model too: only robots whose
        # base link sits before the first movable joint are listed.
        bj = model.frames[model.getFrameId(base)].parentJoint
        if bj != 0:
            raise SystemExit(f"base {base} is not fixed to the world in Pinocchio's model")
    lock = [j for j in range(1, model.njoints) if j not in chain]
    rm = pin.buildReducedModel(model, lock, pin.neutral(model))
    return rm, rm.getFrameId(tip)


def base_pose(rm, base):
    """Pose of the base frame in Pinocchio's world (the root link)."""
    if base is None:
        return np.eye(4)
    d = rm.createData()
    pin.framesForwardKinematics(rm, d, pin.neutral(rm))
    return d.oMf[rm.getFrameId(base)].homogeneous


def q_of(rm, theta):
    """Pinocchio's configuration vector for joint angles theta (continuous joints are
    (cos θ, sin θ))."""
    q = np.zeros(rm.nq)
    for i in range(1, rm.njoints):
        jm = rm.joints[i]
        k = jm.idx_v
        if jm.nq == 2:
            q[jm.idx_q] = np.cos(theta[k])
            q[jm.idx_q + 1] = np.sin(theta[k])
        else:
            q[jm.idx_q] = theta[k]
    return q


def swap(j6):
    """Pinocchio's [v; ω] rows → the textbook's [ω; v]."""
    j6 = np.asarray(j6).reshape(6, -1)
    return np.vstack([j6[3:6], j6[0:3]])


def adjoint(t):
    r, p = t[:3, :3], t[:3, 3]
    ph = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    a = np.zeros((6, 6))
    a[:3, :3] = r
    a[3:, 3:] = r
    a[3:, :3] = ph @ r
    return a


def robot_cases(fname, base, tip, comment, options=None):
    return chain_cases((URDF_DIR / fname).read_text(), fname, base, tip, comment, options)


def chain_cases(text, fname, base, tip, comment, options=None, span=None):
    """The import case and the states case of the chain base → tip of the document `text`
    (`fname` labels the comments and seeds the states; `options`: extra inputs, such as
    the inertia option; `span`: draw each θ within ±span as well as the limits). The
    states case is None when the chain's mass matrix is
    numerically singular at a state (massless bodies): ForwardDynamics is then the
    importer's `singular` error, and Pinocchio's aba no answer to compare; and for a chain
    without joints."""
    if tip is None:
        # The single leaf (the synthetic robots are written so that it exists).
        root = ET.fromstring(text)
        parents = {j.find("parent").get("link") for j in root.findall("joint")}
        leaves = [lk.get("name") for lk in root.findall("link") if lk.get("name") not in parents]
        assert len(leaves) == 1, (fname, leaves)
        tip_name = leaves[0]
    else:
        tip_name = tip
    rm, fid = reduced(text, base, tip_name)
    t_base = base_pose(rm, base)
    t_base_inv = np.linalg.inv(t_base)
    ad_base_inv = adjoint(t_base_inv)
    g_world = t_base[:3, :3] @ np.array([0.0, 0.0, -9.81])
    rm.gravity.linear = g_world
    names = [rm.names[i] for i in range(1, rm.njoints)]
    n = rm.nv
    data = rm.createData()

    q0 = pin.neutral(rm)
    pin.framesForwardKinematics(rm, data, q0)
    m_home = t_base_inv @ data.oMf[fid].homogeneous
    if n == 0:  # a tip fixed to the base: no screws (Pinocchio has no Jacobian to give)
        s_list = b_list = np.zeros((6, 0))
    else:
        pin.computeJointJacobians(rm, data, q0)
        s_list = ad_base_inv @ swap(pin.getFrameJacobian(rm, data, fid, pin.WORLD))
        b_list = swap(pin.getFrameJacobian(rm, data, fid, pin.LOCAL))
    lim = limits_from_xml(text, names)
    inp = {"urdf": text, "base": base, "tip": tip, **(options or {})}
    import_case = {"comment": f"{fname}: {comment}", "flags": ["robot"], "input": inp,
                   "expected": {"n": n, "M": tolist(m_home), "Slist": tolist(s_list),
                                "Blist": tolist(b_list), **lim}}
    if n == 0:
        return import_case, None

    rng = np.random.default_rng(seed(fname + str(base) + str(tip)))
    lo = np.array([-np.pi if isinstance(x, str) else x for x in lim["lower"]])
    hi = np.array([np.pi if isinstance(x, str) else x for x in lim["upper"]])
    if span is not None:
        lo, hi = np.maximum(lo, -span), np.minimum(hi, span)
    rows = {k: [] for k in ("thetamat", "dthetamat", "ddthetamat", "taumat")}
    outs = {k: [] for k in ("FKinSpace", "JacobianSpace", "InverseDynamics", "MassMatrix",
                            "ForwardDynamics")}
    for _ in range(STATES):
        theta = lo + (hi - lo) * rng.random(n)
        dtheta = rng.uniform(-1.0, 1.0, n)
        ddtheta = rng.uniform(-1.0, 1.0, n)
        tau = rng.uniform(-5.0, 5.0, n)
        q = q_of(rm, theta)
        pin.computeJointJacobians(rm, data, q)
        pin.framesForwardKinematics(rm, data, q)
        outs["FKinSpace"].append(tolist(t_base_inv @ data.oMf[fid].homogeneous))
        outs["JacobianSpace"].append(
            tolist(ad_base_inv @ swap(pin.getFrameJacobian(rm, data, fid, pin.WORLD))))
        outs["InverseDynamics"].append(tolist(pin.rnea(rm, data, q, dtheta, ddtheta)))
        mass = np.array(pin.crba(rm, data, q))
        mass = np.triu(mass) + np.triu(mass, 1).T
        if np.linalg.cond(mass) > 1e8:
            return import_case, None
        outs["MassMatrix"].append(tolist(mass))
        outs["ForwardDynamics"].append(tolist(pin.aba(rm, data, q, dtheta, tau)))
        for k, v in zip(rows, (theta, dtheta, ddtheta, tau)):
            rows[k].append(tolist(v))
    states_case = {"comment": f"{fname}: {comment}, {STATES} random states",
                   "flags": ["robot", "random"], "input": {**inp, **rows}, "expected": outs}
    return import_case, states_case


def malformed_cases():
    cases = []
    for path in sorted((URDF_DIR / "malformed").glob("*.urdf")):
        text = path.read_text()
        first = text.splitlines()[0] if text else ""
        why = first.removeprefix("<!--").removesuffix("-->").strip() if first.startswith(
            "<!--") else path.stem.replace("_", " ")
        # A file may name the base and tip it is loaded with in its first-line comment:
        # "(loaded with mr-urdf: base="…" tip="…")".
        pi = re.search(r"\(loaded with mr-urdf:([^)]*)\)", first)
        opts = dict(re.findall(r'(base|tip)="([^"]*)"', pi.group(1))) if pi else {}
        base, tip = opts.get("base"), opts.get("tip")
        cases.append({"comment": f"malformed/{path.name}: {why}", "flags": ["error"],
                      "input": {"urdf": text, "base": base, "tip": tip},
                      "expected_error": "invalid_argument"})
    return cases


def source_block():
    return {"name": "pinocchio", "version": pin.__version__, "numpy": np.__version__,
            "example-robot-data": importlib.metadata.version("example-robot-data"),
            "generator": "conformance/urdf/generate.py",
            "generator_sha256": hashlib.sha256(Path(__file__).read_bytes()).hexdigest()}


def write(out, function, cases, tol):
    for k, c in enumerate(cases, start=1):
        c["id"] = k
    cases = [{"id": c.pop("id"), **c} for c in cases]
    doc = {"format": 1, "function": function, "source": source_block(), "tolerance": tol,
           "cases": cases}
    path = out / f"{function}.json"
    path.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n")
    print(f"wrote {path} ({len(cases)} cases)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "fixtures" / "urdf")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    imports, states = [], []
    for spec in ROBOTS:
        a, b = robot_cases(*spec)
        imports.append(a)
        states.append(b)
    bad = malformed_cases()
    if len(bad) < 30:
        sys.exit(f"only {len(bad)} malformed URDFs (need at least 30)")
    write(args.out, "RobotFromURDF", imports + bad, TOL)
    write(args.out, "RobotFromURDFStates", states, TOL)


if __name__ == "__main__":
    main()
