// Every inverse-kinematics solution of the UR5, loaded from its URDF (docs/SPEC.md §11),
// through the C++ API — the same program on either backend (link modern_robotics::cpp or
// modern_robotics::rust). The target is the pose at θ* = (0.3, −1, 1.2, −0.5, 0.6, 0.3); the
// solutions are sorted by their distance to θ*, so θ* itself comes first. Prints the text
// of expected.txt, as the Rust, C and Python versions do.
#include <modern_robotics/modern_robotics.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s path/to/ur5_robot.urdf\n", argv[0]);
    return 2;
  }
  try {
    const mr::Robot robot = mr::RobotFromURDF(argv[1], "", "tool0");
    const mr::AnalyticIkSolver solver(robot);
    const arma::vec goal = {0.3, -1.0, 1.2, -0.5, 0.6, 0.3};
    const arma::mat T = mr::FKinSpace(robot.M, robot.Slist, goal);
    mr::AnalyticIkQuery query;
    query.reference = goal;
    const std::vector<mr::AnalyticIkSolution> solutions = solver.solve(T, query);
    std::printf("%s: %zu solutions\n", mr::IkFamilyName(solver.family()), solutions.size());
    for (const mr::AnalyticIkSolution& s : solutions) {
      for (std::size_t i = 0; i < 6; ++i) std::printf("%s%.6f", i ? " " : "", s.theta[i]);
      std::printf(" %s\n", s.exact ? "exact" : "least-squares");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
