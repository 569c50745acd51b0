#!/usr/bin/env python3
"""Every chain of every robot of example-robot-data, as URDF fixtures (Pinocchio the oracle).

    build/urdf-venv/bin/python conformance/urdf/walk.py --out build/urdf-walk

The package (pinned in conformance/urdf/requirements.txt) ships the URDFs people load:
arms, humanoids, quadrupeds, mobile manipulators, hands, many exported from CAD. For each
of its URDF files that Pinocchio parses (with one root), and each leaf link of the tree,
the chain root → leaf is **takeable** when every joint on it is fixed, or revolute,
continuous or prismatic without a mimic (SPEC §8 rule 2); the others must be refused, naming the
joint (conformance/urdf/test_example_robot_data.py checks both through mr-urdf).

For every takeable chain this writes the cases `generate.chain_cases` writes for the shipped
robots — RobotFromURDF (M, Slist, Blist, n, limits) and RobotFromURDFStates (FKinSpace,
JacobianSpace, InverseDynamics, MassMatrix, ForwardDynamics at random states against
Pinocchio's placement, Jacobian, rnea, crba and aba, 1e-9) — into OUT/, which `make
test-urdf` runs through every runner (Rust, C++, the C++ layer over the C ABI, Python).
The cases load with the inertia option `as_is` (SPEC §8 rule 5), as Pinocchio does: many of
the package's CAD inertias break the triangle inequality, and the point here is the
numbers; that the default `strict` loads what it should is the test's job. Joint values
are drawn within ±π as well as the limits: some of the package's limits are ±1e16, where
Eq. 3.88's θv − (θ − sin θ)v cancels 16 digits and no two formulas agree. The files are not
committed (they hold the package's documents); they come out the same on every run.
"""

import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate  # noqa: E402

CHAIN_JOINTS = {"revolute", "continuous", "prismatic", "fixed"}


def robots_dir():
    """example-robot-data's robots/ folder inside this Python environment."""
    for base in sorted({Path(sys.prefix), Path(sys.base_prefix)}):
        for hit in sorted(base.rglob("example-robot-data/robots")):
            if hit.is_dir():
                return hit
    raise SystemExit(f"example-robot-data's robots/ not found under {sys.prefix}")


def tree(text):
    """(root links, leaf links, the joint above each child link) of a URDF document."""
    robot = ET.fromstring(text)
    links = [link.get("name") for link in robot.findall("link")]
    up = {j.find("child").get("link"): j for j in robot.findall("joint")}
    parents = {j.find("parent").get("link") for j in robot.findall("joint")}
    roots = [name for name in links if name not in up]
    leaves = [name for name in links if name not in parents]
    return roots, leaves, up


def path_joints(up, tip):
    """The joints from the root down to `tip`."""
    out = []
    link = tip
    while link in up:
        out.append(up[link])
        link = up[link].find("parent").get("link")
    return out[::-1]


def chains():
    """Every (path, label, tip, takeable) of the package, in a fixed order."""
    root = robots_dir()
    cases = []
    for path in sorted(root.rglob("*.urdf")):
        text = path.read_text(errors="replace")
        try:
            pin.buildModelFromXML(text)
            roots, leaves, up = tree(text)
        except Exception:  # not a URDF Pinocchio builds: not a chain of the package
            continue
        if len(roots) != 1:
            continue
        label = str(path.relative_to(root))
        for leaf in leaves:
            if leaf == roots[0]:  # a robot of one link: no chain below its root
                continue
            # A mimic on a fixed joint means nothing (the joint does not move).
            takeable = all(j.get("type") == "fixed"
                           or (j.get("type") in CHAIN_JOINTS and j.find("mimic") is None)
                           for j in path_joints(up, leaf))
            cases.append((path, label, leaf, takeable))
    return cases


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    imports, states, unbuilt = [], [], []
    for path, label, tip, takeable in chains():
        if not takeable:
            continue
        try:
            a, b = generate.chain_cases(path.read_text(errors="replace"), label, None, tip,
                                        f"example-robot-data {label}, root -> {tip}",
                                        {"inertia": "as_is"}, span=np.pi)
        except ValueError as e:  # Pinocchio cannot reduce its model to this chain
            unbuilt.append(f"{label} -> {tip}: {e}")
            continue
        imports.append(a)
        if b is not None:
            states.append(b)
    generate.write(args.out, "RobotFromURDF", imports, generate.TOL)
    generate.write(args.out, "RobotFromURDFStates", states, generate.TOL)
    print(f"{len(unbuilt)} takeable chains Pinocchio cannot build:")
    for line in unbuilt:
        print(f"  {line}")


if __name__ == "__main__":
    main()
