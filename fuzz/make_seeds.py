#!/usr/bin/env python3
"""Turns the inputs of the fixture suite (fixtures/*.json) into seed files for the fuzz
targets of fuzz/mr_fuzz.cpp, in the byte format its decoder reads (fuzz/README.md).

Usage: make_seeds.py FIXTURES_DIR OUT_DIR

Each fixture case becomes one file: the function's number (its line in
capi/tests/functions.txt, 0-based), then its inputs in the reference's argument order, every
value and count as a raw 8-byte pattern (tag 0xff) and every buffer in "exact" mode (0x00).
Cases whose shapes the format cannot state (a vector whose length is not the joint count,
a fixed-size argument of the wrong size) are skipped; the fuzzer reaches those by mutation.
Standard library only.
"""
import json
import pathlib
import struct
import sys

# kind codes: v value, c count, f<k> fixed k doubles, n joints (a count), r rows (a count),
# V vector of n, M<r> matrix r x n (6 for screw lists), L4 / L6 frame / inertia lists
# (n+1 / n), T trajectory matrix rows x n, W rows x 6, R the vector with its own length.
# The code of the boundary functions (after the 47 reference functions and the five
# derivatives).
BOUNDARY = 52

TABLE = {
    "NearZero": (0, [("z", "v")]),
    "Normalize": (1, [("V", "R")]),
    "RotInv": (2, [("R", "f9")]),
    "VecToso3": (3, [("omg", "f3")]),
    "so3ToVec": (4, [("so3mat", "f9")]),
    "AxisAng3": (5, [("expc3", "f3")]),
    "MatrixExp3": (6, [("so3mat", "f9")]),
    "MatrixLog3": (7, [("R", "f9")]),
    "RpToTrans": (8, [("R", "f9"), ("p", "f3")]),
    "TransToRp": (9, [("T", "f16")]),
    "TransInv": (10, [("T", "f16")]),
    "VecTose3": (11, [("V", "f6")]),
    "se3ToVec": (12, [("se3mat", "f16")]),
    "Adjoint": (13, [("T", "f16")]),
    "ScrewToAxis": (14, [("q", "f3"), ("s", "f3"), ("h", "v")]),
    "AxisAng6": (15, [("expc6", "f6")]),
    "MatrixExp6": (16, [("se3mat", "f16")]),
    "MatrixLog6": (17, [("T", "f16")]),
    "ProjectToSO3": (18, [("mat", "f9")]),
    "ProjectToSE3": (19, [("mat", "f16")]),
    "DistanceToSO3": (20, [("mat", "f9")]),
    "DistanceToSE3": (21, [("mat", "f16")]),
    "TestIfSO3": (22, [("mat", "f9")]),
    "TestIfSE3": (23, [("mat", "f16")]),
    "FKinBody": (24, [("M", "f16"), ("Blist", "S"), ("thetalist", "V")]),
    "FKinSpace": (25, [("M", "f16"), ("Slist", "S"), ("thetalist", "V")]),
    "JacobianBody": (26, [("Blist", "S"), ("thetalist", "V")]),
    "JacobianSpace": (27, [("Slist", "S"), ("thetalist", "V")]),
    "IKinBody": (28, [("Blist", "S"), ("M", "f16"), ("T", "f16"), ("thetalist0", "V"),
                      ("eomg", "v"), ("ev", "v")]),
    "IKinSpace": (29, [("Slist", "S"), ("M", "f16"), ("T", "f16"), ("thetalist0", "V"),
                       ("eomg", "v"), ("ev", "v")]),
    "ad": (30, [("V", "f6")]),
    "InverseDynamics": (31, [("thetalist", "V"), ("dthetalist", "V"), ("ddthetalist", "V"),
                             ("g", "f3"), ("Ftip", "f6"), ("Mlist", "L4"), ("Glist", "L6"),
                             ("Slist", "S")]),
    "MassMatrix": (32, [("thetalist", "V"), ("Mlist", "L4"), ("Glist", "L6"), ("Slist", "S")]),
    "VelQuadraticForces": (33, [("thetalist", "V"), ("dthetalist", "V"), ("Mlist", "L4"),
                                ("Glist", "L6"), ("Slist", "S")]),
    "GravityForces": (34, [("thetalist", "V"), ("g", "f3"), ("Mlist", "L4"), ("Glist", "L6"),
                           ("Slist", "S")]),
    "EndEffectorForces": (35, [("thetalist", "V"), ("Ftip", "f6"), ("Mlist", "L4"),
                               ("Glist", "L6"), ("Slist", "S")]),
    "ForwardDynamics": (36, [("thetalist", "V"), ("dthetalist", "V"), ("taulist", "V"),
                             ("g", "f3"), ("Ftip", "f6"), ("Mlist", "L4"), ("Glist", "L6"),
                             ("Slist", "S")]),
    "EulerStep": (37, [("thetalist", "V"), ("dthetalist", "V"), ("ddthetalist", "V"),
                       ("dt", "v")]),
    "InverseDynamicsTrajectory": (38, [("thetamat", "T"), ("dthetamat", "T"),
                                       ("ddthetamat", "T"), ("g", "f3"), ("Ftipmat", "W"),
                                       ("Mlist", "L4"), ("Glist", "L6"), ("Slist", "S")]),
    "ForwardDynamicsTrajectory": (39, [("thetalist", "V"), ("dthetalist", "V"),
                                       ("taumat", "T"), ("g", "f3"), ("Ftipmat", "W"),
                                       ("Mlist", "L4"), ("Glist", "L6"), ("Slist", "S"),
                                       ("dt", "v"), ("intRes", "c")]),
    "CubicTimeScaling": (40, [("Tf", "v"), ("t", "v")]),
    "QuinticTimeScaling": (41, [("Tf", "v"), ("t", "v")]),
    "JointTrajectory": (42, [("thetastart", "V"), ("thetaend", "V"), ("Tf", "v"), ("N", "c"),
                             ("method", "c")]),
    "ScrewTrajectory": (43, [("Xstart", "f16"), ("Xend", "f16"), ("Tf", "v"), ("N", "c"),
                             ("method", "c")]),
    "CartesianTrajectory": (44, [("Xstart", "f16"), ("Xend", "f16"), ("Tf", "v"), ("N", "c"),
                                 ("method", "c")]),
    "ComputedTorque": (45, [("thetalist", "V"), ("dthetalist", "V"), ("eint", "V"),
                            ("g", "f3"), ("Mlist", "L4"), ("Glist", "L6"), ("Slist", "S"),
                            ("thetalistd", "V"), ("dthetalistd", "V"), ("ddthetalistd", "V"),
                            ("Kp", "v"), ("Ki", "v"), ("Kd", "v")]),
    "SimulateControl": (46, [("thetalist", "V"), ("dthetalist", "V"), ("g", "f3"),
                             ("Ftipmat", "W"), ("Mlist", "L4"), ("Glist", "L6"),
                             ("Slist", "S"), ("thetamatd", "T"), ("dthetamatd", "T"),
                             ("ddthetamatd", "T"), ("gtilde", "f3"), ("Mtildelist", "L4"),
                             ("Gtildelist", "L6"), ("Kp", "v"), ("Ki", "v"), ("Kd", "v"),
                             ("dt", "v"), ("intRes", "c")]),
    # Beyond the reference: the five derivatives (docs/SPEC.md §10).
    "InverseDynamicsDerivatives": (47, [("thetalist", "V"), ("dthetalist", "V"),
                                        ("ddthetalist", "V"), ("g", "f3"), ("Ftip", "f6"),
                                        ("Mlist", "L4"), ("Glist", "L6"), ("Slist", "S")]),
    "ForwardDynamicsDerivatives": (48, [("thetalist", "V"), ("dthetalist", "V"),
                                        ("taulist", "V"), ("g", "f3"), ("Ftip", "f6"),
                                        ("Mlist", "L4"), ("Glist", "L6"), ("Slist", "S")]),
    "EulerStepDerivatives": (49, [("thetalist", "V"), ("dthetalist", "V"), ("taulist", "V"),
                                  ("g", "f3"), ("Ftip", "f6"), ("Mlist", "L4"),
                                  ("Glist", "L6"), ("Slist", "S"), ("dt", "v")]),
    "JacobianSpaceDot": (50, [("Slist", "S"), ("thetalist", "V"), ("dthetalist", "V")]),
    "JacobianBodyDot": (51, [("Blist", "S"), ("thetalist", "V"), ("dthetalist", "V")]),
}

# The harness reads the joint count n (and the row count N) right after the function byte.
HAS_N = {"FKinBody", "FKinSpace", "JacobianBody", "JacobianSpace", "IKinBody", "IKinSpace",
         "InverseDynamics", "MassMatrix", "VelQuadraticForces", "GravityForces",
         "EndEffectorForces", "ForwardDynamics", "EulerStep", "InverseDynamicsTrajectory",
         "ForwardDynamicsTrajectory", "JointTrajectory", "ComputedTorque", "SimulateControl"}
HAS_ROWS = {"InverseDynamicsTrajectory", "ForwardDynamicsTrajectory", "SimulateControl"}


class Skip(Exception):
    pass


def value(x):
    if isinstance(x, str):  # "NaN", "Infinity", "-Infinity" if a fixture spells them so
        x = float(x.replace("Infinity", "inf"))
    return b"\xff" + struct.pack("<d", float(x))


def count(x):
    if not isinstance(x, int) or x < 0 or x >= 2**64:
        raise Skip
    return b"\xff" + struct.pack("<Q", x)


def shape(m):
    """(rows, cols, column-major data) of a nested list (a flat list is a column)."""
    if not isinstance(m, list):
        raise Skip
    if m and isinstance(m[0], list):
        rows, cols = len(m), len(m[0])
        if any(len(r) != cols for r in m):
            raise Skip
        return rows, cols, [m[r][c] for c in range(cols) for r in range(rows)]
    return len(m), 1, list(m)


def buf(data):
    return b"\x00" + b"".join(value(x) for x in data)


def encode(name, inp):
    fid, args = TABLE[name]
    out = bytes([fid])
    # Joint count: Slist/Blist columns, else the first vector's length.
    n = rows = None
    for arg, kind in args:
        if kind == "S":
            n = shape(inp[arg])[1] if inp[arg] and isinstance(inp[arg][0], list) else 0
            break
    if n is None:
        for arg, kind in args:
            if kind == "V":
                n = len(inp[arg])
                break
    for arg, kind in args:
        if kind in ("T", "W"):
            rows = len(inp[arg])
            break
    if name in HAS_N:
        out += count(n)
    if name in HAS_ROWS:
        out += count(rows)
    for arg, kind in args:
        x = inp[arg]
        if kind == "v":
            out += value(x)
        elif kind == "c":
            out += count(x)
        elif kind.startswith("f"):
            r, c, d = shape(x)
            if r * c != int(kind[1:]):
                raise Skip
            out += buf(d)
        elif kind == "R":
            out += count(len(x)) + buf(x)
        elif kind == "V":
            if len(x) != n:
                raise Skip
            out += buf(x)
        elif kind == "S":
            r, c, d = shape(x) if x and isinstance(x[0], list) else (6, 0, [])
            if r != 6 or c != n:
                raise Skip
            out += buf(d)
        elif kind in ("L4", "L6"):
            k = 4 if kind == "L4" else 6
            want = n + 1 if kind == "L4" else n
            if len(x) != want:
                raise Skip
            data = []
            for m in x:
                r, c, d = shape(m)
                if (r, c) != (k, k):
                    raise Skip
                data += d
            out += buf(data)
        elif kind in ("T", "W"):
            cols = n if kind == "T" else 6
            if len(x) == 0:
                r, c, d = 0, cols, []
            else:
                r, c, d = shape(x)
            if r != rows or c != cols:
                raise Skip
            out += buf(d)
    return out


def main():
    fixtures, dest = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    dest.mkdir(parents=True, exist_ok=True)
    written = skipped = 0
    for name in sorted(TABLE):
        path = fixtures / f"{name}.json"
        cases = json.loads(path.read_text())["cases"]
        for case in cases:
            try:
                data = encode(name, case["input"])
            except (Skip, KeyError, TypeError, ValueError, IndexError):
                skipped += 1
                continue
            (dest / f"{name}-{case['id']}").write_bytes(data)
            written += 1
    # One seed for the boundary functions (status 7, message capacity 3).
    (dest / "boundary-1").write_bytes(bytes([BOUNDARY]) + struct.pack("<Q", 7) + b"\x03")
    print(f"make_seeds: {written} seeds in {dest} ({skipped} fixture cases not expressible)")


if __name__ == "__main__":
    main()
