"""Every inverse-kinematics solution of the UR5, loaded from its URDF (docs/SPEC.md §11).

The target is the pose at θ* = (0.3, −1, 1.2, −0.5, 0.6, 0.3); the solutions are sorted by
their distance to θ*, so θ* itself comes first. Prints the text of expected.txt, as the Rust,
C and C++ versions do.

    python examples/all-ik/all_ik_ur5.py [path/to/ur5_robot.urdf]
"""

import os
import sys

import numpy as np

import modern_robotics_rs as mr

HERE = os.path.dirname(os.path.abspath(__file__))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    HERE, "..", "..", "fixtures", "robots", "urdf", "ur5_robot.urdf")
robot = mr.Robot.from_urdf_file(path, tip="tool0")
solver = robot.analytic_ik_solver()
goal = np.array([0.3, -1.0, 1.2, -0.5, 0.6, 0.3])
T = mr.FKinSpace(robot.M, robot.Slist, goal)
theta, exact, continuum = solver.solve(T, reference=goal)
print(f"{solver.family}: {len(theta)} solutions")
for q, ok in zip(theta, exact):
    print(" ".join(f"{x:.6f}" for x in q), "exact" if ok else "least-squares")
