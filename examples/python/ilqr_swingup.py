"""iLQR swing-up of a double pendulum loaded from URDF, on modern_robotics_rs.

The robot is examples/python/double_pendulum.urdf (two rods, two revolute joints about
parallel y axes, gravity -z). It starts hanging straight down at rest, x0 = (theta,
dtheta) = (0, 0, 0, 0), and must stand upright at rest, x_goal = (pi, 0, 0, 0), after T
seconds.

The discrete dynamics are one explicit Euler step of the forward dynamics,

    x+ = f(x, tau) = (theta + dt dtheta, dtheta + dt ForwardDynamics(theta, dtheta, tau)),

(Model.forward_dynamics and EulerStep), and its linearisation (A, B) = (df/dx, df/dtau) is
the package's analytic EulerStepDerivatives (here Model.euler_step_derivatives_batch over
the whole trajectory at once): no finite differences anywhere.

iLQR (Li & Todorov 2004, with the regularisation and line search of Tassa, Erez & Todorov
2012) minimises

    J = sum_k 1/2 (x_k - x_goal)' Q (x_k - x_goal) + 1/2 tau_k' R tau_k
        + 1/2 (x_N - x_goal)' Q_f (x_N - x_goal)

by a backward pass (a time-varying LQR on (A_k, B_k) and the cost's quadratic expansion,
with Levenberg-Marquardt regularisation mu on Q_uu) and a forward pass that rolls the
nonlinear dynamics out under u_k + alpha k_k + K_k (x_k' - x_k), halving alpha until the
cost decreases by enough (Armijo). It prints the cost per iteration, checks convergence
(every accepted iteration lowers the cost; the final state within TOLERANCE of the goal) and
plots theta(t) and tau(t) to build/examples/ilqr_swingup.png (matplotlib, Agg).

Run from the repository root: python examples/python/ilqr_swingup.py [--out PATH]
Exit status 0 if it converged, 1 otherwise.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

import modern_robotics_rs as mr

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
URDF = os.path.join(HERE, "double_pendulum.urdf")
DEFAULT_OUT = os.path.join(ROOT, "build", "examples", "ilqr_swingup.png")

DT = 0.01            # s, the Euler step
HORIZON = 2.5        # s
STEPS = int(round(HORIZON / DT))
X_GOAL = np.array([np.pi, 0.0, 0.0, 0.0])
Q = DT * np.diag([1.0, 1.0, 0.1, 0.1])
R = DT * np.diag([0.3, 0.3])
QF = np.diag([2000.0, 2000.0, 200.0, 200.0])
TOLERANCE = 0.02     # max |x_N - x_goal| (rad, rad/s) to count as converged
MAX_ITERATIONS = 200
NO_WRENCH = np.zeros(6)


class Pendulum:
    """The double pendulum: the URDF's chain as a Model, and the Euler-step dynamics."""

    def __init__(self, urdf: str = URDF):
        self.robot = mr.Robot.from_urdf_file(urdf)
        self.model = self.robot.model()
        self.g = self.robot.g
        self.n = self.robot.dof

    def step(self, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """x+ = EulerStep of ForwardDynamics (one step of ForwardDynamicsTrajectory)."""
        n = self.n
        ddtheta = self.model.forward_dynamics(x[:n], x[n:], tau, self.g, NO_WRENCH)
        theta, dtheta = mr.EulerStep(x[:n], x[n:], ddtheta, DT)
        return np.concatenate([theta, dtheta])

    def rollout(self, x0, U):
        X = np.empty((len(U) + 1, 2 * self.n))
        X[0] = x0
        for k, u in enumerate(U):
            X[k + 1] = self.step(X[k], u)
        return X

    def linearise(self, X, U):
        """(A_k, B_k) = EulerStepDerivatives at every (x_k, u_k), in one batched call."""
        n = self.n
        return self.model.euler_step_derivatives_batch(X[:-1, :n], X[:-1, n:], U, self.g,
                                                       NO_WRENCH, DT)


def cost(X, U):
    e = X - X_GOAL
    running = 0.5 * np.einsum("ki,ij,kj->", e[:-1], Q, e[:-1]) + \
        0.5 * np.einsum("ki,ij,kj->", U, R, U)
    return float(running + 0.5 * e[-1] @ QF @ e[-1])


def backward_pass(X, U, A, B, mu):
    """The feedforward k_k and gains K_k, and the expected reduction (d1, d2) of the cost
    for a step alpha: -(alpha d1 + alpha^2 d2). None if a Q_uu is not positive definite."""
    N, m = U.shape
    kff = np.empty((N, m))
    K = np.empty((N, m, X.shape[1]))
    Vx = QF @ (X[-1] - X_GOAL)
    Vxx = QF.copy()
    d1 = d2 = 0.0
    for k in range(N - 1, -1, -1):
        a, b = A[k], B[k]
        qx = Q @ (X[k] - X_GOAL) + a.T @ Vx
        qu = R @ U[k] + b.T @ Vx
        qxx = Q + a.T @ Vxx @ a
        vb = Vxx @ b
        quu = R + b.T @ vb
        qux = vb.T @ a
        try:
            chol = np.linalg.cholesky(quu + mu * np.eye(m))
        except np.linalg.LinAlgError:
            return None
        solve = lambda rhs: np.linalg.solve(chol.T, np.linalg.solve(chol, rhs))  # noqa: E731
        kff[k] = -solve(qu)
        K[k] = -solve(qux)
        Vx = qx + K[k].T @ quu @ kff[k] + K[k].T @ qu + qux.T @ kff[k]
        Vxx = qxx + K[k].T @ quu @ K[k] + K[k].T @ qux + qux.T @ K[k]
        Vxx = 0.5 * (Vxx + Vxx.T)
        d1 += kff[k] @ qu
        d2 += 0.5 * kff[k] @ quu @ kff[k]
    return kff, K, d1, d2


def ilqr(p: Pendulum, x0, U, verbose=True):
    X = p.rollout(x0, U)
    J = cost(X, U)
    costs = [J]
    mu, mu_min, mu_max = 1e-6, 1e-8, 1e10
    if verbose:
        print(f"iteration   0: cost {J:14.6f}")
    for it in range(1, MAX_ITERATIONS + 1):
        A, B = p.linearise(X, U)
        while True:
            bp = backward_pass(X, U, A, B, mu)
            if bp is not None:
                break
            mu = max(mu * 10, 1e-4)
            if mu > mu_max:
                return X, U, costs, False
        kff, K, d1, d2 = bp
        accepted = False
        alpha = 1.0
        while alpha > 1e-4:
            Xn = np.empty_like(X)
            Un = np.empty_like(U)
            Xn[0] = x0
            for k in range(len(U)):
                Un[k] = U[k] + alpha * kff[k] + K[k] @ (Xn[k] - X[k])
                Xn[k + 1] = p.step(Xn[k], Un[k])
            Jn = cost(Xn, Un)
            expected = -(alpha * d1 + alpha * alpha * d2)
            if np.isfinite(Jn) and Jn < J and (expected <= 0 or (J - Jn) >= 1e-4 * expected):
                accepted = True
                break
            alpha *= 0.5
        if accepted:
            improvement = (J - Jn) / J
            X, U, J = Xn, Un, Jn
            costs.append(J)
            mu = max(mu / 4, mu_min)
            if verbose:
                print(f"iteration {it:3d}: cost {J:14.6f}  (alpha {alpha:.4g}, mu {mu:.1e})")
            if improvement < 1e-7:
                return X, U, costs, True
        else:
            mu = max(mu * 10, 1e-4)
            if verbose:
                print(f"iteration {it:3d}: no decrease, mu -> {mu:.1e}")
            if mu > mu_max:
                # No descent left at any regularisation: a (local) minimum.
                return X, U, costs, True
    return X, U, costs, False


def plot(X, U, n, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = DT * np.arange(len(X))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for i in range(n):
        ax1.plot(t, X[:, i], label=f"theta{i + 1}")
        ax1.axhline(X_GOAL[i], ls="--", lw=0.8, color=f"C{i}")
        ax2.step(t[:-1], U[:, i], where="post", label=f"tau{i + 1}")
    ax1.set_ylabel("joint angle [rad]")
    ax1.set_title("iLQR swing-up of the URDF double pendulum (modern_robotics_rs)")
    ax1.legend()
    ax2.set_ylabel("joint torque [N m]")
    ax2.set_xlabel("time [s]")
    ax2.legend()
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=DEFAULT_OUT, help="the plot (PNG)")
    args = ap.parse_args(argv)
    p = Pendulum()
    x0 = np.zeros(2 * p.n)
    start = time.perf_counter()
    X, U, costs, ok = ilqr(p, x0, np.zeros((STEPS, p.n)))
    elapsed = time.perf_counter() - start
    error = float(np.abs(X[-1] - X_GOAL).max())
    decreasing = all(b < a for a, b in zip(costs, costs[1:]))
    converged = ok and decreasing and error <= TOLERANCE
    print(f"cost: first {costs[0]:.6f}, last {costs[-1]:.6f} after {len(costs) - 1} "
          f"iterations ({elapsed:.2f} s)")
    print(f"final state {np.array2string(X[-1], precision=5)}, goal "
          f"{np.array2string(X_GOAL, precision=5)}")
    print(f"final state error max|x_N - x_goal| = {error:.3e} (tolerance {TOLERANCE})")
    print(f"max |tau| = {np.abs(U).max():.3f} N m")
    plot(X, U, p.n, args.out)
    print(f"wrote {args.out}")
    print("converged" if converged else "NOT converged")
    return {"costs": costs, "error": error, "converged": converged, "plot": args.out,
            "X": X, "U": U}


if __name__ == "__main__":
    sys.exit(0 if main()["converged"] else 1)
