"""The driver: builds the suite chapter by chapter, stamps each file with its provenance
and writes the 47 files."""

import argparse
import hashlib
import importlib.metadata
from pathlib import Path

import numpy as np

import mpmath

from . import ch3, ch4_5, ch6, ch8, ch9, ch11, derivs, edges
from .common import DEFAULT_OUT, FUNCTIONS, GENERATOR, PACKAGE_DIR, GenerationError
from .jsonio import render
from .oracle import kernel_names
from .suite import Suite


def build():
    S = Suite()
    ch3.gen_near_zero(S)
    ch3.gen_normalize(S)
    ch3.gen_rotinv(S)
    ch3.gen_vectoso3(S)
    ch3.gen_so3tovec(S)
    ch3.gen_axisang3(S)
    ch3.gen_matrixexp3(S)
    ch3.gen_matrixlog3(S)
    ch3.gen_rptotrans(S)
    ch3.gen_transtorp(S)
    ch3.gen_transinv(S)
    ch3.gen_vectose3(S)
    ch3.gen_se3tovec(S)
    ch3.gen_adjoint(S)
    ch3.gen_screwtoaxis(S)
    ch3.gen_axisang6(S)
    ch3.gen_matrixexp6(S)
    ch3.gen_matrixlog6(S)
    ch3.gen_projecttoso3(S)
    ch3.gen_projecttose3(S)
    ch3.gen_distance(S, "DistanceToSO3", 3)
    ch3.gen_distance(S, "DistanceToSE3", 4)
    ch3.gen_distance(S, "TestIfSO3", 3)
    ch3.gen_distance(S, "TestIfSE3", 4)
    ch4_5.gen_fk(S, "FKinBody")
    ch4_5.gen_fk(S, "FKinSpace")
    ch4_5.gen_jacobian(S, "JacobianBody")
    ch4_5.gen_jacobian(S, "JacobianSpace")
    ch6.gen_ik(S, "IKinBody")
    ch6.gen_ik(S, "IKinSpace")
    ch3.gen_ad(S)
    for fn in ("InverseDynamics", "MassMatrix", "VelQuadraticForces", "GravityForces",
               "EndEffectorForces", "ForwardDynamics"):
        ch8.gen_dynamics(S, fn)
    ch8.gen_eulerstep(S)
    ch8.gen_idtraj(S)
    ch8.gen_fdtraj(S)
    ch9.gen_timescaling(S, "CubicTimeScaling")
    ch9.gen_timescaling(S, "QuinticTimeScaling")
    ch9.gen_jointtraj(S)
    ch9.gen_se3traj(S, "ScrewTrajectory")
    ch9.gen_se3traj(S, "CartesianTrajectory")
    ch11.gen_computedtorque(S)
    ch11.gen_simulatecontrol(S)
    edges.gen_edges(S)
    return S


def package_sha256():
    """The generator's provenance hash: SHA-256 over every .py file of this package, taken
    in the order of their file names; for each file its name, a NUL byte, its length in
    bytes as decimal digits, a NUL byte, then its bytes. Any edit to any module changes it."""
    h = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.glob("*.py"), key=lambda p: p.name):
        data = path.read_bytes()
        h.update(path.name.encode() + b"\0" + str(len(data)).encode() + b"\0")
        h.update(data)
    return h.hexdigest()


def source_block():
    return {"name": "modern_robotics",
            "version": importlib.metadata.version("modern_robotics"),
            "numpy": np.__version__,
            "generator": GENERATOR,
            "generator_sha256": package_sha256()}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m conformance.gen",
                                 description="Generate the conformance fixtures.")
    ap.add_argument("--out", default=str(DEFAULT_OUT), help="output directory (default fixtures/)")
    ap.add_argument("--quiet", action="store_true", help="print only the total")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    S = build()
    source = source_block()
    total = 0
    for fn in FUNCTIONS:
        cases = S.cases[fn]
        if not cases:
            raise GenerationError(f"{fn}: no cases")
        (out / f"{fn}.json").write_text(render(fn, cases, source))
        total += len(cases)
        if not args.quiet:
            kinds = {}
            for c in cases:
                key = "error" if "expected_error" in c else (
                    "defect" if "reference_defect" in c["flags"] else
                    "beyond" if "beyond_reference" in c["flags"] else "ok")
                kinds[key] = kinds.get(key, 0) + 1
            print(f"{fn:28s} {len(cases):4d} cases {kinds} dropped {S.dropped[fn]}"
                  f" (unstable across kernels {S.unstable_count[fn]})")
    unstable = sum(S.unstable_count.values())
    # The functions the reference does not have: the mpmath oracle (derivs.py).
    D = derivs.build()
    dsource = {**source, "mpmath": mpmath.__version__}
    for fn in derivs.FUNCTIONS:
        cases = D.cases[fn]
        (out / f"{fn}.json").write_text(render(fn, cases, dsource, derivs.TOL, derivs.NOTES,
                                               derivs.ORACLE))
        total += len(cases)
        if not args.quiet:
            errors = sum("expected_error" in c for c in cases)
            print(f"{fn:28s} {len(cases):4d} cases (oracle {derivs.ORACLE}, {errors} errors)")
    print(f"wrote {len(FUNCTIONS) + len(derivs.FUNCTIONS)} files, {total} cases to {out}; "
          f"the reference under "
          f"{len(kernel_names())} kernels ({', '.join(kernel_names())}), "
          f"{unstable} cases dropped as unstable across them")
    return 0

