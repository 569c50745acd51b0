"""Seeds for the robot targets (fuzz_robot, fuzz_robot_diff; fuzz/README.md).

    python3 fuzz/make_robot_seeds.py FIXTURES_DIR OUT_DIR

URDF mode (byte 0 even): every URDF of FIXTURES_DIR/robots/urdf/ and its malformed/
corpus, once as it is (flags 0: default base and tip, strict inertia) and once with the
inertia option `as_is` (flag 4), and
once per leaf link with that leaf as the tip (flag 2). IK mode (byte 0 odd): the UR5 and Panda chains of
FIXTURES_DIR/robots/ with their home pose as the target and ordinary, default options, so
mutation starts from a chain that solves; every double is written as a raw bit pattern.
"""

import json
import pathlib
import struct
import sys
import xml.etree.ElementTree as ET


def raw(x):
    """One fuzzer value: 0xf0 then the IEEE-754 bits, little-endian."""
    return b"\xf0" + struct.pack("<d", float(x))


def leaves(text):
    """The leaf links of a well-formed URDF (none if it does not parse)."""
    try:
        robot = ET.fromstring(text)
    except ET.ParseError:
        return []
    parents = {j.find("parent").get("link") for j in robot.iter("joint") if j.find("parent") is not None}
    names = [link.get("name") for link in robot.iter("link")]
    return [n for n in names if n is not None and n not in parents]


def urdf_seeds(root):
    base = root / "robots" / "urdf"
    files = sorted(base.glob("*.urdf")) + sorted((base / "malformed").glob("*.urdf"))
    for path in files:
        text = path.read_bytes()
        yield f"urdf-{path.stem}", b"\x00\x00" + text
        yield f"urdf-{path.stem}-as-is", b"\x00\x04" + text
        # Each leaf as the tip (names of at most 23 bytes: the format's limit).
        for tip in leaves(text):
            name = tip.encode()
            if len(name) < 24:
                yield f"urdf-{path.stem}-tip-{tip}", b"\x00\x02" + bytes([len(name)]) + name + text


def col_major(rows):
    return [rows[r][c] for c in range(len(rows[0])) for r in range(len(rows))]


def ik_seed(robot, options=b"\x00"):
    n = robot["n"]
    m = col_major(robot["M"])
    slist = col_major(robot["Slist"])
    out = bytearray(b"\x01")
    out += bytes([0, n])  # form: space; n joints
    out += b"".join(raw(x) for x in m)
    out += b"\x00"  # M as given
    out += b"".join(raw(x) for x in slist)
    for _ in range(n):
        out += raw(-3.0) + raw(3.0)
        out += b"\x00"
    out += b"".join(raw(x) for x in m)  # target: the home pose
    out += b"\x00"
    out += b"".join(raw(0.1) for _ in range(n))  # guess
    out += options  # the options byte (0: the defaults)
    return bytes(out)


def main():
    root = pathlib.Path(sys.argv[1])
    out = pathlib.Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    count = 0
    for name, data in urdf_seeds(root):
        (out / name).write_bytes(data)
        count += 1
    for robot_file in sorted((root / "robots").glob("*.json")):
        robot = json.loads(robot_file.read_text())
        (out / f"ik-{robot_file.stem}").write_bytes(ik_seed(robot))
        # Options byte bit 7: analytic_seeds (UR5: a covered chain; Panda: 7 joints, refused).
        (out / f"ik-{robot_file.stem}-analytic-seeds").write_bytes(ik_seed(robot, b"\x80"))
        count += 2
    print(f"make_robot_seeds: {count} seeds in {out}")


if __name__ == "__main__":
    main()
