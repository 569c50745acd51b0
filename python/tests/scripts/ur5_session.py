"""A short session written for the reference package modern_robotics: the UR5 of the
textbook (Example 4.5) and a 3-link arm — forward and inverse kinematics, dynamics, and a
computed-torque simulation plotted with matplotlib.

    python ur5_session.py OUT_DIR

writes OUT_DIR/results.npz and OUT_DIR/simulation.png. The test suite runs it as written
and once more with only the import line changed to modern_robotics_rs.
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import modern_robotics as mr

out = sys.argv[1]
os.makedirs(out, exist_ok=True)

# UR5 (Example 4.5), lengths in metres.
W1, W2, L1, L2, H1, H2 = 0.109, 0.082, 0.425, 0.392, 0.089, 0.095
M = np.array([[-1, 0, 0, L1 + L2], [0, 0, 1, W1 + W2], [0, 1, 0, H1 - H2], [0, 0, 0, 1]])
Slist = np.array([[0, 0, 1, 0, 0, 0],
                  [0, 1, 0, -H1, 0, 0],
                  [0, 1, 0, -H1, 0, L1],
                  [0, 1, 0, -H1, 0, L1 + L2],
                  [0, 0, -1, -W1, L1 + L2, 0],
                  [0, 1, 0, H2 - H1, 0, L1 + L2]]).T
Blist = np.dot(mr.Adjoint(mr.TransInv(M)), Slist)

theta = np.array([0, -np.pi / 2, 0, 0, np.pi / 2, 0])
T = mr.FKinSpace(M, Slist, theta)
Tb = mr.FKinBody(M, Blist, theta)
Js = mr.JacobianSpace(Slist, theta)
print("T =\n", np.round(T, 4))
print("FKinBody agrees:", np.allclose(T, Tb))

guess = theta + np.array([0.1, -0.1, 0.1, -0.1, 0.1, -0.1])
thetalist, success = mr.IKinSpace(Slist, M, T, guess, 1e-4, 1e-4)
print("IK success:", success, "theta =", np.round(thetalist, 4))

# A 3-link arm (the reference's dynamics examples).
M01 = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.089159], [0, 0, 0, 1]])
M12 = np.array([[0, 0, 1, 0.28], [0, 1, 0, 0.13585], [-1, 0, 0, 0], [0, 0, 0, 1]])
M23 = np.array([[1, 0, 0, 0], [0, 1, 0, -0.1197], [0, 0, 1, 0.395], [0, 0, 0, 1]])
M34 = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.14225], [0, 0, 0, 1]])
G1 = np.diag([0.010267, 0.010267, 0.00666, 3.7, 3.7, 3.7])
G2 = np.diag([0.22689, 0.22689, 0.0151074, 8.393, 8.393, 8.393])
G3 = np.diag([0.0494433, 0.0494433, 0.004095, 2.275, 2.275, 2.275])
Glist = [G1, G2, G3]
Mlist = [M01, M12, M23, M34]
S3 = np.array([[1, 0, 1, 0, 1, 0], [0, 1, 0, -0.089, 0, 0], [0, 1, 0, -0.089, 0, 0.425]]).T
g = np.array([0, 0, -9.8])
q, dq = np.array([0.1, 0.1, 0.1]), np.array([0.1, 0.2, 0.3])
tau = mr.InverseDynamics(q, dq, np.array([2, 1.5, 1]), g, np.ones(6), Mlist, Glist, S3)
Mq = mr.MassMatrix(q, Mlist, Glist, S3)
ddq = mr.ForwardDynamics(q, dq, tau, g, np.ones(6), Mlist, Glist, S3)
print("tau =", np.round(tau, 4), " ForwardDynamics recovers ddq:", np.round(ddq, 6))

# Computed-torque control along a quintic joint trajectory, with a wrong model.
Tf, N = 1.0, 100
thetaend = np.array([np.pi / 2, np.pi, 1.5 * np.pi])
traj = mr.JointTrajectory(q, thetaend, Tf, N, 5)
dt = Tf / (N - 1.0)
dtraj = np.vstack([np.zeros(3), np.diff(traj, axis=0) / dt])
ddtraj = np.vstack([np.zeros(3), np.diff(dtraj, axis=0) / dt])
Mtilde = [M01, M12, M23, np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.2], [0, 0, 0, 1]])]
Gtilde = [1.1 * G for G in Glist]
taumat, thetamat = mr.SimulateControl(q, dq, g, np.zeros((N, 6)), Mlist, Glist, S3,
                                      traj, dtraj, ddtraj, np.array([0, 0, -9.0]),
                                      Mtilde, Gtilde, 20, 10, 18, dt, 8)
print("final tracking error:", np.round(thetamat[-1] - traj[-1], 4))

t = np.linspace(0, Tf, N)
for i in range(3):
    plt.plot(t, thetamat[:, i], "-", label="actual theta%d" % (i + 1))
    plt.plot(t, traj[:, i], ".", label="desired theta%d" % (i + 1))
plt.xlabel("Time (s)")
plt.ylabel("Joint angle (rad)")
plt.legend(loc="upper left")
plt.title("Computed-torque control")
plt.savefig(os.path.join(out, "simulation.png"))

np.savez(os.path.join(out, "results.npz"), T=T, Tb=Tb, Js=Js, thetalist=thetalist,
         success=success, tau=tau, Mq=Mq, ddq=ddq, taumat=taumat, thetamat=thetamat)
