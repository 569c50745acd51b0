#!/usr/bin/env python3
"""The conformance report: one table, function x backend.

Reads the JSON files written by the runners (``mr_conformance --json``,
``mr_conformance_cpp --json``, ``mr_conformance_capi --json``,
``mr_conformance_python --json``; format in
conformance/RUNNERS.md), prints the table (cases, passed, max abs err, max rel err per
backend), and writes

* ``<out>/report.json``: ``{"backends": {"rust": {"FKinSpace": {"cases", "passed",
  "failed", "max_abs_err", "max_rel_err"}, ...}, "cpp": {...}, "capi": {...}},
  "summary": {"rust": {"cases", "passed", "failed", "errors"}, ...}, "ok": bool}``
* ``<out>/report.md``: the same table in Markdown (CI logs, the README).

Exit status 1 if any case failed, a runner reported an error (unknown flag, unknown
function, unreadable file), a backend named in ``--expect`` has no results, or a function
was run by one backend and not by another (every backend runs every function, the URDF
import and the robust IK included). Standard library only.

    python3 conformance/report.py --expect rust,cpp,capi --out build/conformance \\
        build/conformance/rust.json build/conformance/cpp.json build/conformance/capi.json
"""

from __future__ import annotations

import argparse
import json
import os
import sys

# The reference's functions in core.py order (chapters 3, 4, 5, 6, 8, 9, 11).
ORDER = [
    "NearZero", "Normalize", "RotInv", "VecToso3", "so3ToVec", "AxisAng3", "MatrixExp3",
    "MatrixLog3", "RpToTrans", "TransToRp", "TransInv", "VecTose3", "se3ToVec", "Adjoint",
    "ScrewToAxis", "AxisAng6", "MatrixExp6", "MatrixLog6", "ProjectToSO3", "ProjectToSE3",
    "DistanceToSO3", "DistanceToSE3", "TestIfSO3", "TestIfSE3", "FKinBody", "FKinSpace",
    "JacobianBody", "JacobianSpace", "IKinBody", "IKinSpace", "ad", "InverseDynamics",
    "MassMatrix", "VelQuadraticForces", "GravityForces", "EndEffectorForces",
    "ForwardDynamics", "EulerStep", "InverseDynamicsTrajectory", "ForwardDynamicsTrajectory",
    "CubicTimeScaling", "QuinticTimeScaling", "JointTrajectory", "ScrewTrajectory",
    "CartesianTrajectory", "ComputedTorque", "SimulateControl",
    # Beyond the reference: the derivatives of the dynamics and the Jacobians' time
    # derivatives (their files name an "oracle"; a function's cases from several files,
    # <Function>.json and <Function>.pinocchio.json, are counted together by the runners).
    "InverseDynamicsDerivatives", "ForwardDynamicsDerivatives", "EulerStepDerivatives",
    "JacobianSpaceDot", "JacobianBodyDot",
    # Beyond the reference: the robust IK's property cases and the analytic IK (the
    # Paden–Kahan subproblems and every IK solution; fixtures/ik/, dispatched by "kind").
    "IKSolver", "Subproblem1", "Subproblem2", "Subproblem3", "Subproblem4", "IKinAnalytic",
]
BACKEND_ORDER = ["rust", "cpp", "capi", "python"]
MAX_MD_FAILURES = 20
KEYS = ("cases", "passed", "failed", "max_abs_err", "max_rel_err")


def load(path: str) -> tuple[str | None, dict | None, str | None]:
    """Returns (backend name, document, problem)."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except FileNotFoundError:
        return None, None, f"{path}: missing (the runner produced no results)"
    except (OSError, json.JSONDecodeError) as e:
        return None, None, f"{path}: unreadable ({e})"
    if not isinstance(doc, dict) or not isinstance(doc.get("functions"), dict):
        return None, None, f"{path}: not a runner result (no 'functions' object)"
    name = doc.get("backend") or os.path.splitext(os.path.basename(path))[0]
    return str(name), doc, None


def fmt_err(x) -> str:
    return "—" if x is None else f"{x:.1e}"


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="*", help="runner JSON files")
    ap.add_argument("--expect", default="", help="comma-separated backends that must have results")
    ap.add_argument("--out", default="build/conformance", help="directory for report.json/.md")
    ap.add_argument("--fixtures", default=None, help="fixture directory (for the report header)")
    args = ap.parse_args(argv)

    problems: list[str] = []
    docs: dict[str, dict] = {}
    for path in args.results:
        name, doc, problem = load(path)
        if problem:
            problems.append(problem)
            continue
        if name in docs:
            problems.append(f"{path}: a second result for backend '{name}'")
            continue
        docs[name] = doc

    expected = [b for b in args.expect.split(",") if b]
    for b in expected:
        if b not in docs:
            problems.append(f"backend '{b}' should exist but produced no results")
    backends = sorted(docs, key=lambda b: (BACKEND_ORDER.index(b) if b in BACKEND_ORDER else 99, b))

    functions = sorted({f for d in docs.values() for f in d["functions"]},
                       key=lambda f: (ORDER.index(f) if f in ORDER else len(ORDER), f))
    report = {"backends": {}, "summary": {}}
    for b in backends:
        d = docs[b]
        report["backends"][b] = {f: {k: d["functions"][f].get(k) for k in KEYS}
                                 for f in functions if f in d["functions"]}
        stats = report["backends"][b].values()
        cases = sum(s["cases"] or 0 for s in stats)
        passed = sum(s["passed"] or 0 for s in stats)
        errors = d.get("errors") or []
        report["summary"][b] = {"cases": cases, "passed": passed, "failed": cases - passed,
                                "errors": len(errors)}
        if cases == 0:
            problems.append(f"backend '{b}' ran no cases")
        if cases - passed:
            problems.append(f"backend '{b}': {cases - passed} of {cases} cases failed")
        for e in errors:
            problems.append(f"backend '{b}': {e.get('file')}: {e.get('message')}")
        for f in functions:
            if f not in d["functions"]:
                others = [o for o in backends if f in docs[o]["functions"]]
                problems.append(f"backend '{b}' has no results for {f} (run by {', '.join(others)})")

    # --- the table ---
    header = ["function"]
    for b in backends:
        header += [f"{b} cases", f"{b} passed", f"{b} max abs err", f"{b} max rel err"]
    rows = []
    for f in functions:
        row = [f]
        for b in backends:
            s = report["backends"][b].get(f)
            if s is None:
                row += ["—", "—", "—", "—"]
            else:
                row += [str(s["cases"]), str(s["passed"]), fmt_err(s["max_abs_err"]),
                        fmt_err(s["max_rel_err"])]
        rows.append(row)
    total = ["**total**"]
    for b in backends:
        s = report["summary"][b]
        total += [str(s["cases"]), str(s["passed"]),
                  fmt_err(max((x["max_abs_err"] or 0 for x in report["backends"][b].values()), default=None)),
                  fmt_err(max((x["max_rel_err"] or 0 for x in report["backends"][b].values()), default=None))]
    ok = not problems
    report["ok"] = ok

    widths = [max(len(r[i].replace("**", "")) for r in [header, total] + rows) for i in range(len(header))]
    def line(r):
        cells = [r[0].replace("**", "").ljust(widths[0])]
        cells += [c.replace("**", "").rjust(w) for c, w in zip(r[1:], widths[1:])]
        return "  ".join(cells)
    print(line(header))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print(line(r))
    print("  ".join("-" * w for w in widths))
    print(line(total))

    fixtures = args.fixtures or next((d.get("fixtures") for d in docs.values() if d.get("fixtures")), "?")
    md = [f"# Conformance report", "",
          f"Fixtures: `{fixtures}`. Pass rule per element: |actual − expected| ≤ abs + rel·|expected| "
          f"(1e-6 + 1e-6·|e| unless a file or case says otherwise); max rel err over elements with |e| ≥ 1e-3.",
          "",
          "| " + " | ".join(header) + " |",
          "|" + "|".join(["---"] + ["---:"] * (len(header) - 1)) + "|"]
    md += ["| " + " | ".join(r) + " |" for r in rows + [total]]
    md += ["", "**Result: " + ("every case passed" if ok else "FAILED") + "**"]
    if problems:
        md += [""] + [f"- {p}" for p in problems]
    for b in backends:
        fails = docs[b].get("failures") or []
        if not fails:
            continue
        md += ["", f"### Failures: {b} (first {min(len(fails), MAX_MD_FAILURES)} of {len(fails)})", "",
               "| file | function | case | comment | where | actual | expected | message |",
               "|---|---|---|---|---|---|---|---|"]
        for f in fails[:MAX_MD_FAILURES]:
            where = f.get("output") or ""
            if f.get("index"):
                where += "[" + ", ".join(map(str, f["index"])) + "]"
            cells = [f.get("file"), f.get("function"), json.dumps(f.get("id")), f.get("comment"), where,
                     json.dumps(f.get("actual")), json.dumps(f.get("expected")), f.get("message")]
            md.append("| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |")

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "report.json"), "w", encoding="utf-8") as f:
        json.dump(report, f, indent=1)
        f.write("\n")
    with open(os.path.join(args.out, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(md) + "\n")

    print()
    for b in backends:
        s = report["summary"][b]
        print(f"{b}: {s['passed']}/{s['cases']} cases passed, {s['errors']} errors")
    for p in problems:
        print(f"PROBLEM: {p}")
    print(f"conformance: {'PASSED' if ok else 'FAILED'} "
          f"(wrote {os.path.join(args.out, 'report.json')} and report.md)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
