"""Type stubs of modern_robotics_rs: the reference modern_robotics API on the Rust crate.

Shapes use the textbook's names: n joints, N states or time steps. Every array argument
accepts anything numpy.asarray turns into a real array (lists, any real dtype, any order).
"""

import os
from typing import Final, Literal, Mapping, Optional, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

F64 = NDArray[np.float64]
Real = float | int | np.floating | np.integer
Count = int | np.integer | float

__version__: Final[str]
FUNCTIONS: Final[tuple[str, ...]]
BEYOND_REFERENCE: Final[tuple[str, ...]]

class ModernRoboticsError(ValueError):
    """Base class of the errors the Modern Robotics functions raise."""

class DimensionMismatch(ModernRoboticsError):
    """Shapes disagree (Slist not 6xn, thetalist not n entries, Mlist not n+1 frames, ...)."""

class InvalidArgument(ModernRoboticsError):
    """A value outside its domain (N < 2, Tf <= 0, method not 3 or 5, dt <= 0, ...)."""

class Singular(ModernRoboticsError):
    """A matrix that must be inverted is singular (the mass matrix in ForwardDynamics)."""

# --- basic helpers and Chapter 3: rigid-body motions
def NearZero(z: Real) -> bool:
    """True if |z| < 1e-6."""
def Normalize(V: ArrayLike) -> F64:
    """V / ||V|| (same shape as V); the zero vector unchanged."""
def RotInv(R: ArrayLike) -> F64:
    """R^T, 3x3 (Prop. 3.1)."""
def VecToso3(omg: ArrayLike) -> F64:
    """[omega], 3x3, of a 3-vector (Eq. 3.30)."""
def so3ToVec(so3mat: ArrayLike) -> F64:
    """omega, (3,), of [omega] in so(3)."""
def AxisAng3(expc3: ArrayLike) -> tuple[F64, float]:
    """(omghat (3,), theta) of exponential coordinates omghat*theta."""
def MatrixExp3(so3mat: ArrayLike) -> F64:
    """e^[omghat]theta in SO(3), 3x3 (Rodrigues, Eq. 3.51)."""
def MatrixLog3(R: ArrayLike) -> F64:
    """[omghat]theta in so(3), 3x3, of R in SO(3)."""
def RpToTrans(R: ArrayLike, p: ArrayLike) -> F64:
    """T = [[R, p], [0, 1]], 4x4 (Eq. 3.62)."""
def TransToRp(T: ArrayLike) -> tuple[F64, F64]:
    """(R 3x3, p (3,)) of T in SE(3)."""
def TransInv(T: ArrayLike) -> F64:
    """T^-1, 4x4 (Prop. 3.15)."""
def VecTose3(V: ArrayLike) -> F64:
    """[V] in se(3), 4x4, of a twist V = (omega, v) (Eq. 3.70)."""
def se3ToVec(se3mat: ArrayLike) -> F64:
    """The twist V, (6,), of [V] in se(3)."""
def Adjoint(T: ArrayLike) -> F64:
    """[Ad_T], 6x6 (Def. 3.20)."""
def ScrewToAxis(q: ArrayLike, s: ArrayLike, h: Real) -> F64:
    """The screw axis S, (6,), through q along unit s with pitch h."""
def AxisAng6(expc6: ArrayLike) -> tuple[F64, float]:
    """(S (6,), theta) of exponential coordinates S*theta."""
def MatrixExp6(se3mat: ArrayLike) -> F64:
    """e^[S]theta in SE(3), 4x4 (Eq. 3.88)."""
def MatrixLog6(T: ArrayLike) -> F64:
    """[S]theta in se(3), 4x4, of T in SE(3)."""
def ProjectToSO3(mat: ArrayLike) -> F64:
    """The nearest rotation to a 3x3 matrix."""
def ProjectToSE3(mat: ArrayLike) -> F64:
    """The nearest rigid transform to a 4x4 matrix."""
def DistanceToSO3(mat: ArrayLike) -> float:
    """||mat^T mat - I||_F (1e9 if det(mat) <= 0)."""
def DistanceToSE3(mat: ArrayLike) -> float:
    """The distance of a 4x4 matrix from SE(3) (1e9 if det(R) <= 0)."""
def TestIfSO3(mat: ArrayLike) -> bool:
    """DistanceToSO3(mat) < 1e-3."""
def TestIfSE3(mat: ArrayLike) -> bool:
    """DistanceToSE3(mat) < 1e-3."""

# --- Chapters 4, 5, 6: forward kinematics, Jacobians, inverse kinematics
def FKinBody(M: ArrayLike, Blist: ArrayLike, thetalist: ArrayLike) -> F64:
    """T = M e^[B1]theta1 ... e^[Bn]thetan, 4x4 (Eq. 4.16); Blist 6xn."""
def FKinSpace(M: ArrayLike, Slist: ArrayLike, thetalist: ArrayLike) -> F64:
    """T = e^[S1]theta1 ... e^[Sn]thetan M, 4x4 (Eq. 4.14); Slist 6xn."""
def JacobianBody(Blist: ArrayLike, thetalist: ArrayLike) -> F64:
    """The body Jacobian J_b, 6xn (Eq. 5.18)."""
def JacobianSpace(Slist: ArrayLike, thetalist: ArrayLike) -> F64:
    """The space Jacobian J_s, 6xn (Eq. 5.11)."""
def IKinBody(Blist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
             eomg: Real, ev: Real) -> tuple[F64, bool]:
    """(thetalist (n,), success): Newton-Raphson in the body frame (Section 6.2)."""
def IKinSpace(Slist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
              eomg: Real, ev: Real) -> tuple[F64, bool]:
    """(thetalist (n,), success): Newton-Raphson in the space frame (Section 6.2)."""

# --- Chapter 8: dynamics of open chains
def ad(V: ArrayLike) -> F64:
    """[ad_V], 6x6 (Eq. 8.38)."""
def InverseDynamics(thetalist: ArrayLike, dthetalist: ArrayLike, ddthetalist: ArrayLike,
                    g: ArrayLike, Ftip: ArrayLike, Mlist: ArrayLike, Glist: ArrayLike,
                    Slist: ArrayLike) -> F64:
    """tau (n,) by the RNEA (Eqs. 8.50-8.56); Mlist n+1 4x4, Glist n 6x6, Slist 6xn."""
def MassMatrix(thetalist: ArrayLike, Mlist: ArrayLike, Glist: ArrayLike,
               Slist: ArrayLike) -> F64:
    """M(theta), nxn (Eq. 8.1)."""
def VelQuadraticForces(thetalist: ArrayLike, dthetalist: ArrayLike, Mlist: ArrayLike,
                       Glist: ArrayLike, Slist: ArrayLike) -> F64:
    """c(theta, dtheta), (n,)."""
def GravityForces(thetalist: ArrayLike, g: ArrayLike, Mlist: ArrayLike, Glist: ArrayLike,
                  Slist: ArrayLike) -> F64:
    """g(theta), (n,)."""
def EndEffectorForces(thetalist: ArrayLike, Ftip: ArrayLike, Mlist: ArrayLike,
                      Glist: ArrayLike, Slist: ArrayLike) -> F64:
    """J^T(theta) Ftip, (n,)."""
def ForwardDynamics(thetalist: ArrayLike, dthetalist: ArrayLike, taulist: ArrayLike,
                    g: ArrayLike, Ftip: ArrayLike, Mlist: ArrayLike, Glist: ArrayLike,
                    Slist: ArrayLike) -> F64:
    """ddtheta (n,) from Eq. 8.1 (articulated-body algorithm); raises Singular."""
def EulerStep(thetalist: ArrayLike, dthetalist: ArrayLike, ddthetalist: ArrayLike,
              dt: Real) -> tuple[F64, F64]:
    """(thetalist + dt*dthetalist, dthetalist + dt*ddthetalist)."""
def InverseDynamicsTrajectory(thetamat: ArrayLike, dthetamat: ArrayLike,
                              ddthetamat: ArrayLike, g: ArrayLike, Ftipmat: ArrayLike,
                              Mlist: ArrayLike, Glist: ArrayLike, Slist: ArrayLike) -> F64:
    """taumat, Nxn: InverseDynamics at each row (Ftipmat Nx6)."""
def ForwardDynamicsTrajectory(thetalist: ArrayLike, dthetalist: ArrayLike, taumat: ArrayLike,
                              g: ArrayLike, Ftipmat: ArrayLike, Mlist: ArrayLike,
                              Glist: ArrayLike, Slist: ArrayLike, dt: Real,
                              intRes: Count) -> tuple[F64, F64]:
    """(thetamat Nxn, dthetamat Nxn): Euler integration of ForwardDynamics."""

# --- Chapter 9: trajectory generation
def CubicTimeScaling(Tf: Real, t: Real) -> float:
    """s(t) = 3(t/Tf)^2 - 2(t/Tf)^3."""
def QuinticTimeScaling(Tf: Real, t: Real) -> float:
    """s(t) = 10(t/Tf)^3 - 15(t/Tf)^4 + 6(t/Tf)^5."""
def JointTrajectory(thetastart: ArrayLike, thetaend: ArrayLike, Tf: Real, N: Count,
                    method: Count) -> F64:
    """Nxn straight-line joint trajectory; method 3 (cubic) or 5 (quintic)."""
def ScrewTrajectory(Xstart: ArrayLike, Xend: ArrayLike, Tf: Real, N: Count,
                    method: Count) -> list[F64]:
    """N 4x4 frames along a constant screw motion (Eq. 9.2)."""
def CartesianTrajectory(Xstart: ArrayLike, Xend: ArrayLike, Tf: Real, N: Count,
                        method: Count) -> list[F64]:
    """N 4x4 frames, origin on a straight line (Eqs. 9.3, 9.4)."""

# --- Chapter 11: robot control
def ComputedTorque(thetalist: ArrayLike, dthetalist: ArrayLike, eint: ArrayLike, g: ArrayLike,
                   Mlist: ArrayLike, Glist: ArrayLike, Slist: ArrayLike, thetalistd: ArrayLike,
                   dthetalistd: ArrayLike, ddthetalistd: ArrayLike, Kp: Real, Ki: Real,
                   Kd: Real) -> F64:
    """tau (n,) of the computed-torque controller (Eq. 11.35)."""
def SimulateControl(thetalist: ArrayLike, dthetalist: ArrayLike, g: ArrayLike,
                    Ftipmat: ArrayLike, Mlist: ArrayLike, Glist: ArrayLike, Slist: ArrayLike,
                    thetamatd: ArrayLike, dthetamatd: ArrayLike, ddthetamatd: ArrayLike,
                    gtilde: ArrayLike, Mtildelist: ArrayLike, Gtildelist: ArrayLike,
                    Kp: Real, Ki: Real, Kd: Real, dt: Real,
                    intRes: Count) -> tuple[F64, F64]:
    """(taumat Nxn, thetamat Nxn) of computed-torque control (no plot, unlike the reference)."""

# --- beyond the reference: derivatives of the Jacobians and of the dynamics
def JacobianSpaceDot(Slist: ArrayLike, thetalist: ArrayLike, dthetalist: ArrayLike) -> F64:
    """dJ_s/dt, 6xn: the time derivative of the space Jacobian (Eq. 5.11) at theta moving
    at dtheta, for dV_s/dt = J_s ddtheta + dJ_s/dt dtheta. Column i is [ad_V] J_si
    (Eq. 8.38) with V = J_s1 dtheta_1 + ... + J_s,i-1 dtheta_i-1 (column 1 zero)."""
def JacobianBodyDot(Blist: ArrayLike, thetalist: ArrayLike, dthetalist: ArrayLike) -> F64:
    """dJ_b/dt, 6xn: the time derivative of the body Jacobian (Eq. 5.18) at theta moving
    at dtheta, for dV_b/dt = J_b ddtheta + dJ_b/dt dtheta. Column i is -[ad_U] J_bi
    (Eq. 8.38) with U = J_b,i+1 dtheta_i+1 + ... + J_bn dtheta_n (column n zero)."""
def InverseDynamicsDerivatives(thetalist: ArrayLike, dthetalist: ArrayLike,
                               ddthetalist: ArrayLike, g: ArrayLike, Ftip: ArrayLike,
                               Mlist: ArrayLike, Glist: ArrayLike,
                               Slist: ArrayLike) -> tuple[F64, F64]:
    """(dtau_dtheta nxn, dtau_ddtheta nxn): the partial derivatives of InverseDynamics
    (tau of Eq. 8.1 by the RNEA, Eqs. 8.50-8.56), entry (i, k) = dtau_i/dtheta_k and
    dtau_i/d(dtheta_k); dtau/d(ddtheta) is MassMatrix. Analytic, O(n^2)."""
def ForwardDynamicsDerivatives(thetalist: ArrayLike, dthetalist: ArrayLike,
                               taulist: ArrayLike, g: ArrayLike, Ftip: ArrayLike,
                               Mlist: ArrayLike, Glist: ArrayLike,
                               Slist: ArrayLike) -> tuple[F64, F64, F64]:
    """(dddtheta_dtheta nxn, dddtheta_ddtheta nxn, dddtheta_dtau nxn): the partial
    derivatives of ForwardDynamics (ddtheta from Eq. 8.1), entry (i, k) =
    d(ddtheta_i)/dtheta_k, d(ddtheta_i)/d(dtheta_k), d(ddtheta_i)/dtau_k. Differentiating
    Eq. 8.1 at ddtheta = ForwardDynamics: the first two are -M^-1 times
    InverseDynamicsDerivatives there, the third is M(theta)^-1 (symmetric). Raises
    Singular where ForwardDynamics does."""
def EulerStepDerivatives(thetalist: ArrayLike, dthetalist: ArrayLike, taulist: ArrayLike,
                         g: ArrayLike, Ftip: ArrayLike, Mlist: ArrayLike, Glist: ArrayLike,
                         Slist: ArrayLike, dt: Real) -> tuple[F64, F64]:
    """(A 2nx2n, B 2nxn): the linearisation of one Euler step of the forward dynamics,
    x+ = (theta + dt dtheta, dtheta + dt ddtheta), x = (theta, dtheta), ddtheta =
    ForwardDynamics (Eq. 8.1): A = dx+/dx = [[I, dt I], [dt dddtheta_dtheta,
    I + dt dddtheta_ddtheta]], B = dx+/dtau = [[0], [dt M^-1]] (the (A, B) of iLQR/DDP and
    linear MPC). Raises Singular as ForwardDynamics, then InvalidArgument unless dt > 0."""

# --- beyond the reference
class Model:
    """An open chain prepared once: Model(M, Slist, Mlist, Glist).

    Per-state methods (what FKinSpace, JacobianSpace, InverseDynamics, MassMatrix,
    ForwardDynamics and the three dynamics derivatives compute) and *_batch forms over N states (rows), which release the
    GIL, run on every core (threads=k for k threads, 1 <= k <= 256) and are bit-identical
    to the per-state methods; out= takes a C-contiguous float64 array of the result's
    shape. Ctrl-C raises KeyboardInterrupt within ~100 ms. Inputs are shape-checked before
    they are copied; a result or copy too large to allocate is InvalidArgument.
    """

    def __init__(self, M: ArrayLike, Slist: ArrayLike, Mlist: ArrayLike,
                 Glist: ArrayLike) -> None: ...
    @property
    def dof(self) -> int:
        """Number of joints n."""
    def fkin_space(self, thetalist: ArrayLike) -> F64:
        """T(theta), 4x4 (Eq. 4.14)."""
    def jacobian_space(self, thetalist: ArrayLike) -> F64:
        """J_s(theta), 6xn (Eq. 5.11)."""
    def inverse_dynamics(self, thetalist: ArrayLike, dthetalist: ArrayLike,
                         ddthetalist: ArrayLike, g: ArrayLike, Ftip: ArrayLike) -> F64:
        """tau, (n,) (RNEA)."""
    def mass_matrix(self, thetalist: ArrayLike) -> F64:
        """M(theta), nxn (CRBA)."""
    def forward_dynamics(self, thetalist: ArrayLike, dthetalist: ArrayLike,
                         taulist: ArrayLike, g: ArrayLike, Ftip: ArrayLike) -> F64:
        """ddtheta, (n,) (ABA); raises Singular."""
    def inverse_dynamics_derivatives(self, thetalist: ArrayLike, dthetalist: ArrayLike,
                                     ddthetalist: ArrayLike, g: ArrayLike,
                                     Ftip: ArrayLike) -> tuple[F64, F64]:
        """(dtau_dtheta nxn, dtau_ddtheta nxn), as InverseDynamicsDerivatives (partial
        derivatives of the RNEA's tau, Eqs. 8.50-8.56)."""
    def forward_dynamics_derivatives(self, thetalist: ArrayLike, dthetalist: ArrayLike,
                                     taulist: ArrayLike, g: ArrayLike,
                                     Ftip: ArrayLike) -> tuple[F64, F64, F64]:
        """(dddtheta_dtheta, dddtheta_ddtheta, dddtheta_dtau = M^-1), nxn each, as
        ForwardDynamicsDerivatives (ddtheta of Eq. 8.1); raises Singular."""
    def euler_step_derivatives(self, thetalist: ArrayLike, dthetalist: ArrayLike,
                               taulist: ArrayLike, g: ArrayLike, Ftip: ArrayLike,
                               dt: Real) -> tuple[F64, F64]:
        """(A 2nx2n, B 2nxn) of one Euler step x+ = (theta + dt dtheta, dtheta + dt ddtheta),
        as EulerStepDerivatives; raises Singular, InvalidArgument unless dt > 0."""
    def fkin_space_batch(self, thetamat: ArrayLike, out: Optional[F64] = None,
                         threads: Optional[int] = None) -> F64:
        """Nx4x4 from thetamat Nxn."""
    def jacobian_space_batch(self, thetamat: ArrayLike, out: Optional[F64] = None,
                             threads: Optional[int] = None) -> F64:
        """Nx6xn from thetamat Nxn."""
    def mass_matrix_batch(self, thetamat: ArrayLike, out: Optional[F64] = None,
                          threads: Optional[int] = None) -> F64:
        """Nxnxn from thetamat Nxn."""
    def inverse_dynamics_batch(self, thetamat: ArrayLike, dthetamat: ArrayLike,
                               ddthetamat: ArrayLike, g: ArrayLike, Ftip: ArrayLike,
                               out: Optional[F64] = None,
                               threads: Optional[int] = None) -> F64:
        """Nxn; Ftip a 6-vector for every state or Nx6."""
    def forward_dynamics_batch(self, thetamat: ArrayLike, dthetamat: ArrayLike,
                               taumat: ArrayLike, g: ArrayLike, Ftip: ArrayLike,
                               out: Optional[F64] = None,
                               threads: Optional[int] = None) -> F64:
        """Nxn; Ftip a 6-vector for every state or Nx6; raises Singular naming the state."""
    def inverse_dynamics_derivatives_batch(
            self, thetamat: ArrayLike, dthetamat: ArrayLike, ddthetamat: ArrayLike,
            g: ArrayLike, Ftip: ArrayLike, out: Optional[tuple[F64, F64]] = None,
            threads: Optional[int] = None) -> tuple[F64, F64]:
        """(dtau_dtheta Nxnxn, dtau_ddtheta Nxnxn), one state per row of the Nxn inputs;
        Ftip a 6-vector for every state or Nx6; out a tuple of two arrays."""
    def forward_dynamics_derivatives_batch(
            self, thetamat: ArrayLike, dthetamat: ArrayLike, taumat: ArrayLike,
            g: ArrayLike, Ftip: ArrayLike, out: Optional[tuple[F64, F64, F64]] = None,
            threads: Optional[int] = None) -> tuple[F64, F64, F64]:
        """(dddtheta_dtheta, dddtheta_ddtheta, dddtheta_dtau), Nxnxn each; out a tuple of
        three arrays; raises Singular naming the state."""
    def euler_step_derivatives_batch(
            self, thetamat: ArrayLike, dthetamat: ArrayLike, taumat: ArrayLike,
            g: ArrayLike, Ftip: ArrayLike, dt: Real,
            out: Optional[tuple[F64, F64]] = None,
            threads: Optional[int] = None) -> tuple[F64, F64]:
        """(A Nx2nx2n, B Nx2nxn), one dt for every state; out a tuple of two arrays;
        InvalidArgument unless dt > 0, Singular naming the state."""

class Robot:
    """An open chain imported from URDF, in Modern Robotics form (docs/SPEC.md §8).

    Every matrix is in the base link's frame {0}; n joints. The properties feed the
    reference-shaped functions directly, e.g.
    InverseDynamics(theta, dtheta, ddtheta, robot.g, Ftip, robot.Mlist, robot.Glist,
    robot.Slist). Limits a joint does not have are -inf/+inf (never NaN or None).
    """

    @staticmethod
    def from_urdf(text: str, base: Optional[str] = None, tip: Optional[str] = None,
                  lock: Optional[Mapping[str, Real]] = None,
                  inertia: Literal["strict", "as_is"] = "strict") -> "Robot":
        """The chain base -> tip (defaults: the root link, the single leaf below it) of a
        URDF document; lock holds joints off the chain at the given values (default 0;
        finite, within the joint's limits). inertia="strict" rejects a non-physical inertia
        on a link that carries dynamics, "as_is" loads it as written (SPEC §8 rule 5).
        Raises InvalidArgument (naming element and line) for a malformed document
        (including elements nested more than 64 deep) or another inertia value, TypeError
        if text is not a str."""
    @staticmethod
    def from_urdf_file(path: str | os.PathLike[str], base: Optional[str] = None,
                       tip: Optional[str] = None,
                       lock: Optional[Mapping[str, Real]] = None,
                       inertia: Literal["strict", "as_is"] = "strict") -> "Robot":
        """from_urdf of the file at path; OSError (FileNotFoundError, ...) if it cannot be
        opened; InvalidArgument if it is not a regular file (a directory, a FIFO, a device:
        never blocks), is larger than 64 MiB or is not UTF-8."""
    @staticmethod
    def from_json(text: str) -> "Robot":
        """The robot JSON of to_json() / mr-urdf (InvalidArgument, DimensionMismatch)."""
    def to_json(self) -> str:
        """The robot JSON (SPEC §8.9); from_json(to_json()) == self."""
    @property
    def name(self) -> str:
        """The name attribute of <robot>."""
    @property
    def base(self) -> str:
        """The base link, frame {0}."""
    @property
    def tip(self) -> str:
        """The tip link, the end-effector frame of M."""
    @property
    def dof(self) -> int:
        """Number of joints n."""
    @property
    def joints(self) -> list[str]:
        """The n joint names, base to tip."""
    @property
    def types(self) -> list[str]:
        """The n joint types: "revolute", "continuous" or "prismatic"."""
    @property
    def M(self) -> F64:
        """Home configuration of the tip frame, 4x4 (Eq. 4.13)."""
    @property
    def Slist(self) -> F64:
        """Space-frame screw axes, 6xn (Eq. 4.14)."""
    @property
    def Blist(self) -> F64:
        """Body-frame screw axes [Ad_{M^-1}] Slist, 6xn (Eq. 4.16)."""
    @property
    def Mlist(self) -> F64:
        """Link frames M_{i-1,i} at the centres of mass, (n+1)x4x4."""
    @property
    def Glist(self) -> F64:
        """Spatial inertias diag(I_com, m I3), nx6x6 (Eq. 8.32)."""
    @property
    def g(self) -> F64:
        """Gravity in {0}, (3,): [0, 0, -9.81]."""
    @property
    def lower(self) -> F64:
        """Lower position limits, (n,); -inf where unbounded (continuous joints)."""
    @property
    def upper(self) -> F64:
        """Upper position limits, (n,); +inf where unbounded (continuous joints)."""
    @property
    def velocity(self) -> F64:
        """Velocity limits, (n,); +inf where the URDF gives none."""
    @property
    def effort(self) -> F64:
        """Effort limits, (n,); +inf where the URDF gives none."""
    def model(self) -> Model:
        """Model(M, Slist, Mlist, Glist) of this chain."""
    def ik_solver(self, form: str = "space", *, tolerance: Optional[Real] = 1e-05,
                  eomg: Optional[Real] = None, ev: Optional[Real] = None,
                  max_time: Optional[Real] = 0.005, max_iterations: Optional[int] = None,
                  seed: Optional[int] = 0x5EED, analytic_seeds: bool = False) -> "IkSolver":
        """IkSolver.from_robot(self, form, **options): the URDF limits, continuous joints
        unbounded."""
    def analytic_ik_solver(self, tolerance: Optional[Real] = 1e-06) -> "AnalyticIkSolver":
        """AnalyticIkSolver.from_robot(self, tolerance): M, Slist, the URDF limits."""
    def __eq__(self, other: object) -> bool: ...

class IkReport:
    """What one IkSolver.solve found."""

    @property
    def success(self) -> bool:
        """The returned thetalist meets the tolerance."""
    @property
    def iterations(self) -> int:
        """Steps over all attempts (rejected and polishing steps included)."""
    @property
    def restarts(self) -> int:
        """Random restarts (0: the answer comes from the caller's guess)."""
    @property
    def error(self) -> F64:
        """Error twist (6,) in the target frame: rotvec(R_d^T R), R_d^T (p - p_d)."""
    @property
    def max_error(self) -> float:
        """max |error_i|."""

class IkSolver:
    """Inverse kinematics within joint limits (docs/SPEC.md §9): damped least squares
    with error-dependent damping, limits by projection, seeded restarts, a time budget.

    IkSolver(screws, M, lower=None, upper=None, form="space", **options): screws Slist
    (form="space") or Blist (form="body"), 6xn; M 4x4; lower/upper (n,) (None or -inf/+inf:
    unbounded). Options: tolerance=1e-5 (every error component) or eomg and ev (norms);
    max_time=0.005 s (None: no limit; otherwise seconds in (0, 86400]);
    max_iterations=None (no cap; 0 is refused); seed=0x5EED; analytic_seeds=False (True:
    attempts from every analytic solution within the limits, before any random restart;
    the chain must be a covered 6R arm, docs/SPEC.md §11). One thread at a time per
    solver; solve_batch spreads targets across cores (threads=None or 1..256). solve and
    solve_batch release the GIL and raise KeyboardInterrupt within ~100 ms of Ctrl-C.
    """

    def __init__(self, screws: ArrayLike, M: ArrayLike, lower: Optional[ArrayLike] = None,
                 upper: Optional[ArrayLike] = None, form: str = "space", *,
                 tolerance: Optional[Real] = 1e-05, eomg: Optional[Real] = None,
                 ev: Optional[Real] = None, max_time: Optional[Real] = 0.005,
                 max_iterations: Optional[int] = None, seed: Optional[int] = 0x5EED,
                 analytic_seeds: bool = False) -> None: ...
    @staticmethod
    def from_robot(robot: Robot, form: str = "space", *, tolerance: Optional[Real] = 1e-05,
                   eomg: Optional[Real] = None, ev: Optional[Real] = None,
                   max_time: Optional[Real] = 0.005, max_iterations: Optional[int] = None,
                   seed: Optional[int] = 0x5EED, analytic_seeds: bool = False) -> "IkSolver":
        """The solver of robot's chain with its URDF limits (continuous joints unbounded)."""
    @property
    def dof(self) -> int:
        """Number of joints n."""
    @property
    def form(self) -> str:
        """"space" or "body"."""
    @property
    def lower(self) -> F64:
        """Lower limits (n,)."""
    @property
    def upper(self) -> F64:
        """Upper limits (n,)."""
    @property
    def options(self) -> dict[str, object]:
        """The options as keywords: IkSolver(..., **solver.options)."""
    def set_options(self, *, tolerance: Optional[Real] = None, eomg: Optional[Real] = None,
                    ev: Optional[Real] = None, max_time: Optional[Real] = None,
                    max_iterations: Optional[int] = None, seed: Optional[int] = None,
                    analytic_seeds: Optional[bool] = None) -> None:
        """Changes the options given; the others stay."""
    @overload
    def solve(self, T: ArrayLike, thetalist0: Optional[ArrayLike] = None, *,
              seed: Optional[int] = None, report: Literal[False] = False) -> tuple[F64, bool]: ...
    @overload
    def solve(self, T: ArrayLike, thetalist0: Optional[ArrayLike] = None, *,
              seed: Optional[int] = None,
              report: Literal[True]) -> tuple[F64, bool, IkReport]: ...
    def solve(self, T: ArrayLike, thetalist0: Optional[ArrayLike] = None, *,
              seed: Optional[int] = None, report: bool = False):
        """(thetalist (n,), success[, IkReport]) with T(thetalist) = T, thetalist within the
        limits, from thetalist0 (default: 0 clamped into the limits); the GIL released."""
    def solve_batch(self, Ts: ArrayLike, thetalist0s: Optional[ArrayLike] = None, *,
                    seed: Optional[int] = None, out: Optional[F64] = None,
                    threads: Optional[int] = None, report: bool = False) -> tuple:
        """(thetamat Nxn, success (N,) bool[, {"iterations", "restarts", "error" Nx6}]) for
        Ts Nx4x4 on every core (threads=None or 1..256); row k bit-identical to
        solve(Ts[k], ...) under an iteration cap without a time budget. Ctrl-C raises
        KeyboardInterrupt within ~100 ms and leaves out= untouched."""

@overload
def IKinSpaceLimited(Slist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
                     lower: Optional[ArrayLike] = None, upper: Optional[ArrayLike] = None, *,
                     report: Literal[False] = False, **options: object) -> tuple[F64, bool]: ...
@overload
def IKinSpaceLimited(Slist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
                     lower: Optional[ArrayLike] = None, upper: Optional[ArrayLike] = None, *,
                     report: Literal[True], **options: object) -> tuple[F64, bool, IkReport]: ...
def IKinSpaceLimited(Slist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
                     lower: Optional[ArrayLike] = None, upper: Optional[ArrayLike] = None, *,
                     report: bool = False, **options: object):
    """One-shot IkSolver(Slist, M, lower, upper, "space", **options).solve(T, thetalist0)."""
@overload
def IKinBodyLimited(Blist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
                    lower: Optional[ArrayLike] = None, upper: Optional[ArrayLike] = None, *,
                    report: Literal[False] = False, **options: object) -> tuple[F64, bool]: ...
@overload
def IKinBodyLimited(Blist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
                    lower: Optional[ArrayLike] = None, upper: Optional[ArrayLike] = None, *,
                    report: Literal[True], **options: object) -> tuple[F64, bool, IkReport]: ...
def IKinBodyLimited(Blist: ArrayLike, M: ArrayLike, T: ArrayLike, thetalist0: ArrayLike,
                    lower: Optional[ArrayLike] = None, upper: Optional[ArrayLike] = None, *,
                    report: bool = False, **options: object):
    """One-shot IkSolver(Blist, M, lower, upper, "body", **options).solve(T, thetalist0)."""

def Subproblem1(omega: ArrayLike, q: ArrayLike, p: ArrayLike,
                target: ArrayLike) -> tuple[list[float], bool, bool]:
    """Paden-Kahan 1 (SPEC §11.2): ([theta], exact, continuum) with
    Rot(omega, q, theta) p = target (least squares when unreachable)."""
def Subproblem2(omega1: ArrayLike, omega2: ArrayLike, q: ArrayLike, p: ArrayLike,
                target: ArrayLike) -> tuple[list[tuple[float, float]], bool, bool]:
    """Paden-Kahan 2: ([(theta1, theta2), ...] (0-2 pairs), exact, continuum) with
    Rot(omega1, q, theta1) Rot(omega2, q, theta2) p = target."""
def Subproblem3(omega: ArrayLike, q: ArrayLike, p: ArrayLike, target: ArrayLike,
                delta: Real) -> tuple[list[float], bool, bool]:
    """Paden-Kahan 3: (0-2 angles, exact, continuum) with
    ||Rot(omega, q, theta) p - target|| = delta."""
def Subproblem4(omega: ArrayLike, q: ArrayLike, h: ArrayLike, p: ArrayLike,
                d: Real) -> tuple[list[float], bool, bool]:
    """Paden-Kahan 4: (0-2 angles, exact, continuum) with h^T Rot(omega, q, theta) p = d."""

class AnalyticIkSolver:
    """Every IK solution of a covered 6R arm (docs/SPEC.md §11, Modern Robotics §6.1).

    AnalyticIkSolver(screws, M, lower=None, upper=None, form="space", tolerance=1e-6):
    screws Slist (form="space") or Blist (form="body"), 6x6, every joint revolute of zero
    pitch; M 4x4; lower/upper (6,) (None or -inf/+inf: unbounded); tolerance the family
    detection tolerance in (0, 1e-2]. Immutable; solve releases the GIL and may run on
    several threads at once.
    """

    def __init__(self, screws: ArrayLike, M: ArrayLike, lower: Optional[ArrayLike] = None,
                 upper: Optional[ArrayLike] = None, form: str = "space",
                 tolerance: Optional[Real] = 1e-06) -> None: ...
    @staticmethod
    def from_robot(robot: Robot, tolerance: Optional[Real] = 1e-06) -> "AnalyticIkSolver":
        """The solver of robot's chain (M, Slist, the URDF limits)."""
    @property
    def family(self) -> str:
        """"spherical_wrist_two_parallel", "spherical_wrist_two_intersecting" or
        "three_parallel_two_intersecting"."""
    @property
    def dof(self) -> int:
        """Number of joints, 6."""
    @property
    def form(self) -> str:
        """"space" or "body"."""
    @property
    def tolerance(self) -> float:
        """The detection tolerance."""
    @property
    def lower(self) -> F64:
        """Lower limits (6,)."""
    @property
    def upper(self) -> F64:
        """Upper limits (6,)."""
    def solve(self, T: ArrayLike, *, reference: Optional[ArrayLike] = None,
              within_limits: bool = False) -> tuple[F64, NDArray[np.bool_], NDArray[np.bool_]]:
        """(theta (k, 6), exact (k,), continuum (k,)), k <= 8: every solution of
        T(theta) = T, sorted by distance to reference when given, only those within the
        limits when within_limits; the GIL released."""

def IKinAnalytic(Slist: ArrayLike, M: ArrayLike,
                 T: ArrayLike) -> tuple[F64, NDArray[np.bool_], NDArray[np.bool_]]:
    """One-shot AnalyticIkSolver(Slist, M).solve(T): (theta (k, 6), exact, continuum)."""

__all__: list[str]
