"""modern_robotics_rs: the Modern Robotics (Lynch & Park) code library on a Rust core.

A drop-in for the reference package ``modern_robotics`` 1.1.1: the same 47 functions, with
the same names, argument names and order, accepting the same inputs (NumPy arrays of any
real dtype and order, nested lists, Python or NumPy scalars) and returning the same shapes
(float64 arrays; tuples, lists of frames, ``bool`` and ``float`` where the reference returns
them)::

    import modern_robotics_rs as mr      # instead of: import modern_robotics as mr

The numbers are those of the Rust crate ``modern_robotics``: the reference's wherever it is
right, the exact answer where it is not (NaN at θ = π, tiny rotations dropped, Normalize(0),
...; see docs/SPEC.md of the project). Errors raise ``DimensionMismatch``,
``InvalidArgument`` or ``Singular`` (all ``ModernRoboticsError``, a ``ValueError``), or
``TypeError`` for inputs that are not numbers.

Beyond the reference, :class:`Model` prepares a robot once and evaluates FK, the space
Jacobian, inverse and forward dynamics and the mass matrix per state or over N states at
once (``*_batch``: the GIL released, every core used, bit-identical to the per-state calls).
:class:`Robot` imports an open chain from URDF (``Robot.from_urdf_file("ur5.urdf")``) as
``M``, ``Slist``, ``Blist``, ``Mlist``, ``Glist``, ``g`` and joint limits, ready for the
functions above; :class:`IkSolver` (and ``IKinSpaceLimited`` / ``IKinBodyLimited``) solves
inverse kinematics within joint limits, with restarts and a time budget (``solve_batch``
over N targets on every core); :class:`AnalyticIkSolver` (and ``IKinAnalytic``, built on
the Paden-Kahan subproblems ``Subproblem1`` ... ``Subproblem4``) returns every solution of a
covered 6R arm (UR, PUMA-type, most industrial arms) at once. ``JacobianSpaceDot`` / ``JacobianBodyDot`` and the analytic
derivatives ``InverseDynamicsDerivatives``, ``ForwardDynamicsDerivatives`` and
``EulerStepDerivatives`` (the (A, B) of iLQR and linear MPC; also ``Model`` methods and
batches) are beyond the reference too.
"""

from ._core import (  # noqa: F401
    AnalyticIkSolver,
    DimensionMismatch,
    IkReport,
    IkSolver,
    InvalidArgument,
    Model,
    Robot,
    ModernRoboticsError,
    Singular,
    # Chapter 3 and helpers
    NearZero, Normalize, RotInv, VecToso3, so3ToVec, AxisAng3, MatrixExp3, MatrixLog3,
    RpToTrans, TransToRp, TransInv, VecTose3, se3ToVec, Adjoint, ScrewToAxis, AxisAng6,
    MatrixExp6, MatrixLog6, ProjectToSO3, ProjectToSE3, DistanceToSO3, DistanceToSE3,
    TestIfSO3, TestIfSE3,
    # Chapters 4, 5, 6
    FKinBody, FKinSpace, JacobianBody, JacobianSpace, IKinBody, IKinSpace,
    # Chapter 8
    ad, InverseDynamics, MassMatrix, VelQuadraticForces, GravityForces, EndEffectorForces,
    ForwardDynamics, EulerStep, InverseDynamicsTrajectory, ForwardDynamicsTrajectory,
    # Chapter 9
    CubicTimeScaling, QuinticTimeScaling, JointTrajectory, ScrewTrajectory,
    CartesianTrajectory,
    # Chapter 11
    ComputedTorque, SimulateControl,
    # Beyond the reference: IK within joint limits (one-shot forms of IkSolver)
    IKinSpaceLimited, IKinBodyLimited,
    # Beyond the reference: every IK solution analytically (the Paden-Kahan subproblems)
    Subproblem1, Subproblem2, Subproblem3, Subproblem4, IKinAnalytic,
    # Beyond the reference: derivatives of the Jacobians and of the dynamics
    JacobianSpaceDot, JacobianBodyDot, InverseDynamicsDerivatives,
    ForwardDynamicsDerivatives, EulerStepDerivatives,
)

__version__ = "0.1.0"

#: The 47 functions of the reference, in the order of its core.py.
FUNCTIONS = (
    "NearZero", "Normalize", "RotInv", "VecToso3", "so3ToVec", "AxisAng3", "MatrixExp3",
    "MatrixLog3", "RpToTrans", "TransToRp", "TransInv", "VecTose3", "se3ToVec", "Adjoint",
    "ScrewToAxis", "AxisAng6", "MatrixExp6", "MatrixLog6", "ProjectToSO3", "ProjectToSE3",
    "DistanceToSO3", "DistanceToSE3", "TestIfSO3", "TestIfSE3", "FKinBody", "FKinSpace",
    "JacobianBody", "JacobianSpace", "IKinBody", "IKinSpace", "ad", "InverseDynamics",
    "MassMatrix", "VelQuadraticForces", "GravityForces", "EndEffectorForces",
    "ForwardDynamics", "EulerStep", "InverseDynamicsTrajectory", "ForwardDynamicsTrajectory",
    "CubicTimeScaling", "QuinticTimeScaling", "JointTrajectory", "ScrewTrajectory",
    "CartesianTrajectory", "ComputedTorque", "SimulateControl",
)

#: Functions beyond the reference (not in FUNCTIONS): the one-shot robust IK, the time
#: derivatives of the Jacobians, the analytic derivatives of the dynamics, and the
#: analytic IK (the Paden-Kahan subproblems and the one-shot IKinAnalytic).
BEYOND_REFERENCE = (
    "IKinSpaceLimited", "IKinBodyLimited", "JacobianSpaceDot", "JacobianBodyDot",
    "InverseDynamicsDerivatives", "ForwardDynamicsDerivatives", "EulerStepDerivatives",
    "Subproblem1", "Subproblem2", "Subproblem3", "Subproblem4", "IKinAnalytic",
)

__all__ = [
    "DimensionMismatch", "InvalidArgument", "Model", "ModernRoboticsError", "Singular",
    "Robot", "IkSolver", "IkReport", "AnalyticIkSolver",
    "FUNCTIONS", *FUNCTIONS, "BEYOND_REFERENCE", *BEYOND_REFERENCE,
]
