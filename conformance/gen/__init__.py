"""Generator of the conformance fixtures (format 1, docs/SPEC.md §4) from the pinned reference.

    .venv/bin/python -m conformance.gen [--out DIR] [--quiet]      (from the repository root)
    .venv/bin/python conformance/generate.py [--out DIR] [--quiet] (the same, from anywhere)

Writes DIR/<TextbookName>.json (default DIR = fixtures/) for all 47 public functions of the
official Python reference ``modern_robotics`` 1.1.1. Deterministic: every function draws its
random inputs from its own numpy Generator seeded from the function's name, so the same pins
reproduce the same files bit for bit.

Modules, by concern:

* ``common``: paths, tolerances, flags, the 47 functions, their output names, the notes;
* ``jsonio``: JSON conversion, the NaN/±inf string encoding, the pass rule, file rendering;
* ``reference``: calling the pinned reference on a case's JSON inputs;
* ``exact``: exact values in mpmath from the definitions of docs/SPEC.md §3;
* ``float64``: the independent float64 implementation (guards and stability filters);
* ``inputs``: shared input generators (rotations, robots, random chains);
* ``suite``: the case collector and its classification rules;
* ``ch3``, ``ch4_5``, ``ch6``, ``ch8``, ``ch9``, ``ch11``: the cases, one module per chapter;
* ``edges``: the cases of docs/SPEC.md §6 (inputs at the edges), appended after the
  chapters' cases so that the ids of those do not move;
* ``driver``: builds the suite, stamps the provenance, writes the files.

Where the values come from:

* ordinary cases (flags docstring / random / edge / robot): ``expected`` is what the pinned
  reference returns for exactly the inputs written to the file;
* ``reference_defect`` cases: ``expected`` is computed with mpmath (50 significant digits;
  30 for the dynamics) from the definitions of docs/SPEC.md §3, the float inputs taken as
  exact, and ``reference_output`` records what the reference returned (NaN/±inf as the
  strings "NaN", "Infinity", "-Infinity") or raised ({"raised": "ZeroDivisionError: ..."}).
  For the functions with an exact value (MatrixLog3, MatrixLog6, Normalize, AxisAng3,
  AxisAng6, ProjectToSO3, ProjectToSE3, InverseDynamics, InverseDynamicsTrajectory,
  ScrewTrajectory, CartesianTrajectory) every case is compared with it: a case meant as a
  defect must be off by more than twice its tolerance, an ordinary case must agree within
  1% of it (generation stops otherwise), and a case left to the generator (mode "auto") is
  classified accordingly or, in between, dropped;
* ``beyond_reference`` cases: ``expected`` follows a decision of docs/SPEC.md that
  deliberately departs from the reference (a non-symmetric Glist uses its symmetric part,
  near-singular inertias are singular, inputs that are not rotations or hold NaN/±inf get
  the answers of §6); ``reference_output`` records what the reference does instead;
* ``expected_error`` cases: the category docs/SPEC.md §2 prescribes for the bad input.

Iterative cases (IKinBody/IKinSpace, ForwardDynamicsTrajectory, SimulateControl) are kept
only if an independent float64 implementation (SPEC §3 logarithm, exponentials without the
reference's cut-off, RNEA with a linear solve), started 1e-12 away and, for IK, also with
LAPACK's least-squares solver instead of numpy's pinv, moves no output by 1e-9 or more and
leaves the success flag unchanged: another correct implementation must not be failed by the
reference's rounding luck.

Provenance: each file's ``source.generator_sha256`` is the SHA-256 of every ``.py`` file of
this package in file-name order (``driver.package_sha256``).
"""

import os

# Single-threaded BLAS: identical results on every run (set before numpy is imported).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
