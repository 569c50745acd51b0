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
# The code of the boundary functions (after the 47 reference functions, the five
# derivatives and the five analytic IK codes).
BOUNDARY = 57
# The analytic IK codes (docs/SPEC.md §11; fuzz/README.md "The analytic IK").
SUBPROBLEM = {"Subproblem1": 52, "Subproblem2": 53, "Subproblem3": 54, "Subproblem4": 55}
IKIN_ANALYTIC = 56
SUBPROBLEM_ARGS = {"Subproblem1": ["omega", "q", "p", "target"],
                   "Subproblem2": ["omega1", "omega2", "q", "p", "target"],
                   "Subproblem3": ["omega", "q", "p", "target", "delta"],
                   "Subproblem4": ["omega", "q", "h", "p", "d"]}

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


def encode_subproblem(case):
    name = case["function"]
    out = bytes([SUBPROBLEM[name]])
    for arg in SUBPROBLEM_ARGS[name]:
        x = case["input"][arg]
        out += buf(x) if isinstance(x, list) else value(x)
    if any(len(case["input"][a]) != 3 for a in SUBPROBLEM_ARGS[name] if isinstance(case["input"][a], list)):
        raise Skip
    return out


def encode_ikin_analytic(inp):
    """Code 56 in raw mode (mode byte 0): form, n, the screws, M, limits, tolerance, T,
    reference and within_limits_only as the harness reads them."""
    body = inp["form"] == "body"
    screws = inp["Blist"] if body else inp["Slist"]
    r, c, d = shape(screws)
    if r != 6:
        raise Skip
    out = bytes([IKIN_ANALYTIC, 0, 1 if body else 0]) + count(c) + buf(d)
    out += buf(shape(inp["M"])[2])
    if "lower" in inp:
        lo = [float("-inf") if x is None else x for x in inp["lower"]]
        up = [float("inf") if x is None else x for x in inp["upper"]]
        if len(lo) != c or len(up) != c:
            raise Skip
        out += b"\x01" + buf(lo) + buf(up)
    else:
        out += b"\x00"
    out += (b"\x07" + value(inp["tolerance"])) if "tolerance" in inp else b"\x00"
    out += b"\x00" + buf(shape(inp["T"])[2])  # the target from the bytes (mode 0: as given)
    q = (1 if "reference" in inp else 0) | (2 if inp.get("within_limits_only") else 0)
    out += bytes([q])
    if "reference" in inp:
        if len(inp["reference"]) != c:
            raise Skip
        out += buf(inp["reference"])
    return out


# Family chains built from the bytes (mode byte 1 UR-like, 2 spherical wrist with 2 ∥ 3,
# 3 spherical wrist with 1–2 meeting and axis 3 tilted): six lengths (and the tilt), the
# base rotation, base translation and M's rotation (3 values each), the modifier byte.
FAMILIES = {
    "ur5": (1, [0.089159, 0.425, 0.39225, 0.10915, 0.09465, 0.0823], None),
    "ur10": (1, [0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922], None),
    "kuka": (2, [0.025, 0.4, 0.56, 0.035, 0.515, 0.08], None),
    "puma": (3, [0.0, 0.6604, 0.4318, 0.0203, 0.4331, 0.056], 0.0),
    "puma-tilted": (3, [0.0, 0.6604, 0.4318, 0.0203, 0.4331, 0.056], 0.3),
}
ANGLES = {
    "generic": [0.3, -0.7, 1.1, 0.4, -1.2, 0.6],
    "wrist-singular": [0.3, -0.7, 1.1, 0.4, 0.0, 0.6],
    "elbow-singular": [0.3, -0.7, 0.0, 0.4, -1.2, 0.6],
    "home": [0.0] * 6,
}


def encode_family(kind, lengths, tilt, form, angles=None, target=None, base=True,
                  limits=None, reference=None, within=False, mods=0):
    out = bytes([IKIN_ANALYTIC, kind, form])
    out += b"".join(value(x) for x in lengths)
    if kind == 3:
        out += value(tilt)
    r0, b0, rm = ([0.1, -0.2, 0.3], [0.05, 0.0, 0.2], [0.0, 1.5707963267948966, 0.0]) if base \
        else ([0.0] * 3, [0.0] * 3, [0.0] * 3)
    out += b"".join(value(x) for x in r0 + b0 + rm) + bytes([mods])
    if (mods >> 4) & 7:
        out += b"\x07"  # the perturbed screw entry
    out += (b"\x01" + buf(limits[0]) + buf(limits[1])) if limits else b"\x00"
    out += b"\x00"  # the default tolerance
    if angles is not None:
        out += b"\x01" + b"".join(value(x) for x in angles)
    else:
        out += b"\x00" + buf(target)  # the target from the bytes
    out += bytes([(1 if reference else 0) | (2 if within else 0)])
    if reference:
        out += buf(reference)
    return out


def analytic_seeds(fixtures, dest):
    written = 0
    ik = fixtures / "ik"
    for case in json.loads((ik / "Subproblems.json").read_text())["cases"]:
        try:
            data = encode_subproblem(case)
        except (Skip, KeyError, TypeError, ValueError):
            continue
        (dest / f"{case['function']}-{case['id']}").write_bytes(data)
        written += 1
    for case in json.loads((ik / "IKinAnalytic.json").read_text())["cases"]:
        try:
            data = encode_ikin_analytic(case["input"])
        except (Skip, KeyError, TypeError, ValueError, IndexError):
            continue
        (dest / f"IKinAnalytic-{case['id']}").write_bytes(data)
        written += 1
    far = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10.0, 0, 0, 1]  # unreachable: 10 m away
    lim = ([-3.0] * 6, [3.0] * 6)
    for fam, (kind, lengths, tilt) in FAMILIES.items():
        for aname, angles in ANGLES.items():
            for form in (0, 1):
                data = encode_family(kind, lengths, tilt, form, angles=angles)
                (dest / f"IKinAnalytic-{fam}-{aname}-{'body' if form else 'space'}").write_bytes(data)
                written += 1
        (dest / f"IKinAnalytic-{fam}-unreachable").write_bytes(
            encode_family(kind, lengths, tilt, 0, target=far))
        (dest / f"IKinAnalytic-{fam}-limits-reference").write_bytes(
            encode_family(kind, lengths, tilt, 0, angles=ANGLES["generic"], limits=lim,
                          reference=[0.2, -0.5, 1.0, 0.3, -1.0, 0.5], within=True))
        (dest / f"IKinAnalytic-{fam}-near-fit").write_bytes(
            encode_family(kind, lengths, tilt, 0, angles=ANGLES["generic"], mods=0x40))
        (dest / f"IKinAnalytic-{fam}-unrotated").write_bytes(
            encode_family(kind, lengths, tilt, 0, angles=ANGLES["wrist-singular"], base=False))
        written += 4
    return written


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
    written += analytic_seeds(fixtures, dest)
    # One seed for the boundary functions (status 7, message capacity 3).
    (dest / "boundary-1").write_bytes(bytes([BOUNDARY]) + struct.pack("<Q", 7) + b"\x03")
    print(f"make_seeds: {written} seeds in {dest} ({skipped} fixture cases not expressible)")


if __name__ == "__main__":
    main()
