/* Every inverse-kinematics solution of the UR5, loaded from its URDF (docs/SPEC.md §11),
 * through the C ABI. The target is the pose at θ* = (0.3, −1, 1.2, −0.5, 0.6, 0.3); the
 * solutions are sorted by their distance to θ*, so θ* itself comes first. Prints the text of
 * expected.txt, as the Rust, C++ and Python versions do.
 *
 *   cc all_ik_ur5.c $(pkg-config --cflags --libs modern_robotics_capi) -o all_ik_ur5
 *   ./all_ik_ur5 path/to/ur5_robot.urdf */
#include <modern_robotics.h>

#include <stdio.h>

static const char *const FAMILIES[] = {"spherical_wrist_two_parallel",
                                       "spherical_wrist_two_intersecting",
                                       "three_parallel_two_intersecting"};

static int fail(const char *what, mr_status s) {
    fprintf(stderr, "%s: %s: %s\n", what, mr_status_str(s), mr_last_error());
    return 1;
}

int main(int argc, char **argv) {
    const double goal[6] = {0.3, -1.0, 1.2, -0.5, 0.6, 0.3};
    double M[16], Slist[36], T[16], theta[MR_AIK_MAX_SOLUTIONS * 6];
    unsigned flags[MR_AIK_MAX_SOLUTIONS], family;
    size_t count, k, i;
    mr_robot *robot = NULL;
    mr_analytic_ik_solver *solver = NULL;
    mr_status s;

    if (argc < 2) {
        fprintf(stderr, "usage: %s path/to/ur5_robot.urdf\n", argv[0]);
        return 2;
    }
    if ((s = mr_robot_from_urdf_file(argv[1], NULL, "tool0", &robot)) != MR_STATUS_OK)
        return fail("mr_robot_from_urdf_file", s);
    if ((s = mr_robot_analytic_ik_solver(robot, 0.0, &solver)) != MR_STATUS_OK)
        return fail("mr_robot_analytic_ik_solver", s);
    mr_robot_m(robot, M, 16);
    mr_robot_slist(robot, Slist, 36);
    if ((s = mr_fkin_space(M, Slist, 6, 6, goal, 6, T)) != MR_STATUS_OK)
        return fail("mr_fkin_space", s);
    s = mr_analytic_ik_solve(solver, T, goal, 6, false, theta, flags, MR_AIK_MAX_SOLUTIONS, &count);
    if (s != MR_STATUS_OK) return fail("mr_analytic_ik_solve", s);
    mr_analytic_ik_solver_family(solver, &family);
    printf("%s: %zu solutions\n", FAMILIES[family], count);
    for (k = 0; k < count; ++k) {
        for (i = 0; i < 6; ++i) printf("%s%.6f", i ? " " : "", theta[6 * k + i]);
        printf(" %s\n", (flags[k] & MR_AIK_EXACT) ? "exact" : "least-squares");
    }
    mr_analytic_ik_solver_free(solver);
    mr_robot_free(robot);
    return 0;
}
