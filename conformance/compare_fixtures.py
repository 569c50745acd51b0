#!/usr/bin/env python3
"""Compare two fixture directories value by value.

    python conformance/compare_fixtures.py COMMITTED_DIR REGENERATED_DIR [--tol 1e-12]
                                           [--loose-records] [--glob PATTERN]
                                           [--exclude PATTERN]

Both directories must hold the same set of *.json fixture files (subdirectories such as
robots/ are ignored); ``--glob`` narrows the set to the names matching a pattern and
``--exclude`` (repeatable) leaves names out: the files of one generator only (the
``*.pinocchio.json`` files come from conformance/urdf/derivatives.py, not conformance/gen). Within each file the structure must be identical (same keys, same list
lengths, equal strings, booleans and integers) and every pair of floats must satisfy
|a − b| ≤ tol·(1 + |a|). Exits 0 when everything matches, 1 otherwise, listing every
difference (the first 50 per file).

``reference_output`` is a record of what the reference did, not an expected value: the
generator records it under its canonical kernel (conformance/gen/kernels.py), so on x86-64
it is compared like everything else. ``--loose-records`` (for a machine without that kernel)
compares only its shape there: the same keys and lengths, raised or not, the same exception
type; a reference that blows up chaotically records different numbers on other arithmetic.
"""

import argparse
import fnmatch
import json
import math
import sys
from pathlib import Path


def diffs(a, b, tol, path="$", loose=False, loose_records=False):
    """Yield a description of every difference between a and b; with loose, numbers and
    messages are not compared (only the structure and the exception type), and with
    loose_records every reference_output is compared loosely."""
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                yield f"{path}.{k}: present in only one file"
            else:
                yield from diffs(a[k], b[k], tol, f"{path}.{k}",
                                 loose or (loose_records and k == "reference_output"),
                                 loose_records)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            yield f"{path}: length {len(a)} != {len(b)}"
            return
        for i, (x, y) in enumerate(zip(a, b)):
            yield from diffs(x, y, tol, f"{path}[{i}]", loose, loose_records)
    elif loose:
        if path.endswith(".raised") and (a.split(":")[0] != b.split(":")[0]):
            yield f"{path}: {a!r} != {b!r}"
        elif type(a) is not type(b) and not (isinstance(a, (int, float, str))
                                              and isinstance(b, (int, float, str))):
            yield f"{path}: {a!r} != {b!r}"
    elif isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str):
        if type(a) is not type(b) or a != b:
            yield f"{path}: {a!r} != {b!r}"
    elif isinstance(a, int) and isinstance(b, int):
        if a != b:
            yield f"{path}: {a} != {b}"
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if not (math.isfinite(a) and math.isfinite(b)) or abs(a - b) > tol * (1 + abs(a)):
            yield f"{path}: {a!r} != {b!r} (|diff| = {abs(a - b):.3g})"
    elif a != b:
        yield f"{path}: {a!r} != {b!r}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("committed")
    ap.add_argument("regenerated")
    ap.add_argument("--tol", type=float, default=1e-12)
    ap.add_argument("--loose-records", action="store_true",
                    help="compare reference_output by shape only")
    ap.add_argument("--glob", default="*.json", help="file names to compare (default *.json)")
    ap.add_argument("--exclude", action="append", default=[],
                    help="file names to leave out (a glob pattern; repeatable)")
    args = ap.parse_args(argv)
    left, right = Path(args.committed), Path(args.regenerated)

    def names(d):
        return {p.name for p in d.glob(args.glob)
                if p.name.endswith(".json") and not any(fnmatch.fnmatch(p.name, x)
                                                        for x in args.exclude)}
    lf, rf = names(left), names(right)
    bad = 0
    for name in sorted(lf ^ rf):
        print(f"{name}: only in {left if name in lf else right}")
        bad += 1
    values = 0
    for name in sorted(lf & rf):
        a = json.loads((left / name).read_text())
        b = json.loads((right / name).read_text())
        found = list(diffs(a, b, args.tol, loose_records=args.loose_records))
        for d in found[:50]:
            print(f"{name}: {d}")
        if len(found) > 50:
            print(f"{name}: ... {len(found) - 50} more differences")
        bad += len(found)
        values += sum(1 for _ in walk(a))
    if bad:
        print(f"compare_fixtures: {bad} differences between {left} and {right}")
        return 1
    print(f"compare_fixtures: {len(lf)} files, {values} values, all within {args.tol:g}")
    return 0


def walk(x):
    if isinstance(x, dict):
        for v in x.values():
            yield from walk(v)
    elif isinstance(x, list):
        for v in x:
            yield from walk(v)
    else:
        yield x


if __name__ == "__main__":
    sys.exit(main())
