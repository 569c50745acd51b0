"""Constants shared by the whole generator: paths, tolerances, the flag list, the 47
functions and their output names, the notes written into each file, and the generator's
own error type."""

from pathlib import Path

import mpmath

mpmath.mp.dps = 50
mp = mpmath.mp


# The package directory (every .py in it is hashed into each file's generator_sha256) and
# the repository root.
PACKAGE_DIR = Path(__file__).resolve().parent
ROOT = PACKAGE_DIR.parent.parent
DEFAULT_OUT = ROOT / "fixtures"
# What each file's source.generator names.
GENERATOR = "conformance/gen"

FILE_TOL = {"abs": 1e-6, "rel": 1e-6}
TINY_TOL = {"abs": 1e-14, "rel": 1e-9}
STABILITY = 1e-9  # an iterative case is kept only if perturbed runs stay this close
N_RANDOM = 32  # random cases per fixed-size function

FLAGS = ["docstring", "random", "edge", "robot", "reference_defect", "error", "near_pi",
         "exact_pi", "tiny_angle", "zero_vector", "singular", "unreachable",
         "beyond_reference", "non_finite"]
ERROR_CATEGORIES = ["dimension_mismatch", "invalid_argument", "singular"]

FUNCTIONS = [
    "NearZero", "Normalize",
    "RotInv", "VecToso3", "so3ToVec", "AxisAng3", "MatrixExp3", "MatrixLog3", "RpToTrans",
    "TransToRp", "TransInv", "VecTose3", "se3ToVec", "Adjoint", "ScrewToAxis", "AxisAng6",
    "MatrixExp6", "MatrixLog6", "ProjectToSO3", "ProjectToSE3", "DistanceToSO3",
    "DistanceToSE3", "TestIfSO3", "TestIfSE3",
    "FKinBody", "FKinSpace",
    "JacobianBody", "JacobianSpace",
    "IKinBody", "IKinSpace",
    "ad", "InverseDynamics", "MassMatrix", "VelQuadraticForces", "GravityForces",
    "EndEffectorForces", "ForwardDynamics", "EulerStep", "InverseDynamicsTrajectory",
    "ForwardDynamicsTrajectory",
    "CubicTimeScaling", "QuinticTimeScaling", "JointTrajectory", "ScrewTrajectory",
    "CartesianTrajectory",
    "ComputedTorque", "SimulateControl",
]

# Output names (SPEC §4); every other function has the single key "result".
OUTPUT_KEYS = {
    "TransToRp": ("R", "p"),
    "AxisAng3": ("omghat", "theta"),
    "AxisAng6": ("S", "theta"),
    "IKinBody": ("thetalist", "success"),
    "IKinSpace": ("thetalist", "success"),
    "EulerStep": ("thetalist", "dthetalist"),
    "ForwardDynamicsTrajectory": ("thetamat", "dthetamat"),
    "SimulateControl": ("taumat", "thetamat"),
}

INT_PARAMS = {"N", "method", "intRes"}
SCALAR_PARAMS = {"z", "h", "Tf", "t", "eomg", "ev", "dt", "Kp", "Ki", "Kd"}
# N×n trajectory matrices: "[]" means 0 rows (SPEC §4), so the reference gets a (0, n) array.
TRAJ_PARAMS = {"thetamat", "dthetamat", "ddthetamat", "taumat", "thetamatd", "dthetamatd",
               "ddthetamatd"}

NOTES = {
    "reference_defect": "the reference's own output is wrong here (see reference_output); "
                        "expected is the exact value (mpmath, 50 digits, docs/SPEC.md §3)",
    "tiny_angle": "rotations or joint values of 1e-7 rad and below (the reference's "
                  "MatrixExp3/6 treat them as 0, its MatrixLog3 below about 1.5e-8); the "
                  "MatrixLog3/MatrixLog6 reference_defect cases among them carry their own "
                  "tolerance (abs 1e-14, rel 1e-9), since the defect is smaller than 1e-6",
    "exact_pi": "rotation by exactly pi: the logarithm keeps the reference's branch order "
                "(column 3 of R+I, else column 2, else column 1)",
    "near_pi": "rotation angles pi-1e-6 ... pi-1e-9",
    "zero_vector": "a zero vector, which the reference divides by its zero norm",
    "singular": "a singular Jacobian or mass matrix",
    "unreachable": "an IK target the Newton iteration cannot reach (success false)",
    "error": "bad input: the case names the error category instead of an expected value",
    "beyond_reference": "expected follows a decision of docs/SPEC.md §6 that deliberately "
                        "departs from the reference (see reference_output for what the "
                        "reference does): a non-symmetric Glist uses its symmetric part, a "
                        "near-singular inertia is singular, an input that is not a rotation "
                        "or holds NaN/infinity gets the answer of §6",
    "non_finite": "the input holds NaN or an infinity, spelled \"NaN\", \"Infinity\", "
                  "\"-Infinity\"; an expected \"NaN\" is matched only by NaN",
}


class GenerationError(Exception):
    """A case failed one of the generator's own consistency checks."""
