/* Every IK solution analytically through the C ABI (docs/SPEC.md §11): the Paden–Kahan
 * subproblems mr_subproblem1..4 (answers checked by rotating with mr_matrix_exp3, not by the
 * library's own subproblem code), the analytic solver (mr_analytic_ik_solver_new / _clone /
 * _free / _family, mr_analytic_ik_solve, mr_robot_analytic_ik_solver; every solution
 * checked with mr_fkin_space), mr_ik_options.analytic_seeds, every status, outputs
 * untouched on every failure, one handle shared by two threads. The panic boundary of
 * mr_analytic_ik_solve is tested in Rust (capi/src/analytic_ik.rs: no input makes the
 * crate panic). MR_URDF_DIR names fixtures/robots/urdf (ctest sets it; without it the path
 * is relative to the repository root). C99. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>

#include "test_util.h"

static const double PI = 3.14159265358979323846;

/* ---------------------------------------------------------------------------------------
 * Helpers */

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void cross3(const double a[3], const double b[3], double out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Rot(omega, q, theta) p = q + R(omega, theta)(p - q), with the library's MatrixExp3. */
static void rot_about(const double omega[3], const double q[3], double theta, const double p[3],
                      double out[3]) {
    double w[3], so3[9], r[9], u[3];
    const double n = norm3(omega);
    int i, j;
    for (i = 0; i < 3; ++i) w[i] = omega[i] / n * theta;
    CHECK_OK(mr_vec_to_so3(w, so3));
    CHECK_OK(mr_matrix_exp3(so3, r));
    for (i = 0; i < 3; ++i) u[i] = p[i] - q[i];
    for (i = 0; i < 3; ++i) {
        out[i] = q[i];
        for (j = 0; j < 3; ++j) out[i] += r[j * 3 + i] * u[j]; /* column-major */
    }
}

static double dist3(const double a[3], const double b[3]) {
    const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return norm3(d);
}

static double max_abs_diff(const double *a, const double *b, size_t n) {
    double d = 0;
    size_t i;
    for (i = 0; i < n; ++i) d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

/* A revolute axis (omega, q) as a screw column S = (omega, q x omega). */
static void axis(double *col, const double w[3], const double q[3]) {
    double v[3];
    cross3(q, w, v);
    col[0] = w[0], col[1] = w[1], col[2] = w[2];
    col[3] = v[0], col[4] = v[1], col[5] = v[2];
}

/* The UR5 of Modern Robotics Example 4.5 (metres): M and Slist column-major. */
static const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;

static void ur5(double m[16], double s[36]) {
    const double m_rm[16] = {-1, 0, 0, L1 + L2, 0, 0, 1, W1 + W2, 0, 1, 0, H1 - H2, 0, 0, 0, 1};
    const double s_rm[36] = {0, 0, 0, 0, 0, 0,  0, 1, 1, 1, 0, 1,  1, 0, 0, 0, -1, 0,
                             0, -H1, -H1, -H1, -W1, H2 - H1,  0, 0, 0, 0, L1 + L2, 0,
                             0, 0, L1, L1 + L2, 0, L1 + L2};
    cm(4, 4, m_rm, m);
    cm(6, 6, s_rm, s);
}

/* A PUMA-type arm (2 parallel to 3, a spherical wrist): the family tested first,
 * spherical_wrist_two_parallel. */
static void puma(double m[16], double s[36], int twisted) {
    const double z[3] = {0, 0, 1}, y[3] = {0, 1, 0}, x[3] = {1, 0, 0};
    const double o[3] = {0, 0, 0}, q3[3] = {0.4318, 0, 0};
    const double pw[3] = {0.4318 + 0.4318, 0.15, -0.0203};
    const double h = sqrt(0.5), tilt[3] = {0, h, h};
    axis(s + 0, z, o);
    axis(s + 6, y, o);
    /* twisted: joint 3 not parallel to 2, so only 1–2 intersecting covers the arm */
    axis(s + 12, twisted ? tilt : y, q3);
    axis(s + 18, x, pw);
    axis(s + 24, y, pw);
    axis(s + 30, x, pw);
    memset(m, 0, 16 * sizeof(double));
    m[0] = m[5] = m[10] = m[15] = 1;
    m[12] = pw[0] + 0.0563;
    m[13] = pw[1];
    m[14] = pw[2];
}

static const double Q0[6] = {0.4, -1.1, 1.3, -0.9, 1.2, 0.3};

/* Index of the row of `theta` (count × 6) nearest `q`, and its distance (max-abs). */
static size_t nearest(const double *theta, size_t count, const double q[6], double *d_out) {
    size_t k, best = 0;
    double bd = INFINITY;
    for (k = 0; k < count; ++k) {
        const double d = max_abs_diff(theta + 6 * k, q, 6);
        if (d < bd) bd = d, best = k;
    }
    *d_out = bd;
    return best;
}

static const char *urdf_dir(void) {
    const char *d = getenv("MR_URDF_DIR");
    return d != NULL ? d : "fixtures/robots/urdf";
}

/* ---------------------------------------------------------------------------------------
 * The subproblems */

static void test_subproblem1(void) {
    const double z[3] = {0, 0, 2} /* not unit: normalised */, o[3] = {0, 0, 0};
    const double p[3] = {1, 0, 0.5}, t[3] = {0, 1, 0.5}, far[3] = {0, 3, 0.5};
    const double on_axis[3] = {0, 0, 7}, nan3[3] = {NAN, 0, 0}, zero[3] = {0, 0, 0};
    mr_subproblem_solutions s, before;
    double x[3];
    CHECK_OK(mr_subproblem1(z, o, p, t, &s));
    CHECK(s.count == 1 && s.exact && !s.continuum);
    CHECK(fabs(s.theta[0] - PI / 2) < 1e-12 && s.theta[1] == 0);
    rot_about(z, o, s.theta[0], p, x);
    CHECK(dist3(x, t) < 1e-12);
    /* Out of reach: the least-squares angle, not exact. */
    CHECK_OK(mr_subproblem1(z, o, p, far, &s));
    CHECK(s.count == 1 && !s.exact && !s.continuum && fabs(s.theta[0] - PI / 2) < 1e-12);
    /* p on the axis: every angle, 0 returned. */
    CHECK_OK(mr_subproblem1(z, o, on_axis, on_axis, &s));
    CHECK(s.count == 1 && s.continuum && s.theta[0] == 0);
    /* Failures write nothing. */
    memset(&before, 0x5a, sizeof before);
    s = before;
    CHECK_STATUS(mr_subproblem1(zero, o, p, t, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("Subproblem1: omega");
    CHECK_STATUS(mr_subproblem1(z, nan3, p, t, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("Subproblem1: q");
    CHECK_STATUS(mr_subproblem1(NULL, o, p, t, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem1(z, NULL, p, t, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem1(z, o, NULL, t, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem1(z, o, p, NULL, &s), MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("Subproblem1: target is NULL");
    CHECK_STATUS(mr_subproblem1(z, o, p, t, NULL), MR_STATUS_NULL_POINTER);
    CHECK(memcmp(&s, &before, sizeof s) == 0);
}

static void test_subproblem2(void) {
    const double w1[3] = {0, 0, 1}, w2[3] = {0, 1, 0}, q[3] = {0.1, -0.2, 0.3};
    const double p[3] = {0.1 + 0.3, -0.2 + 0.5, 0.3 + 0.6};
    double t[3], x[3], y[3];
    mr_subproblem2_solutions s, before;
    size_t k;
    /* A target made by rotating p: two pairs, both exact. */
    rot_about(w2, q, 0.7, p, y);
    rot_about(w1, q, -1.2, y, t);
    CHECK_OK(mr_subproblem2(w1, w2, q, p, t, &s));
    CHECK(s.count == 2 && s.exact && !s.continuum);
    for (k = 0; k < s.count; ++k) {
        rot_about(w2, q, s.theta2[k], p, y);
        rot_about(w1, q, s.theta1[k], y, x);
        CHECK(dist3(x, t) < 1e-9);
    }
    CHECK(fabs(s.theta1[0] + 1.2) < 1e-9 || fabs(s.theta1[1] + 1.2) < 1e-9);
    memset(&before, 0x5a, sizeof before);
    s = before;
    CHECK_STATUS(mr_subproblem2(w1, w1, q, p, t, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("Subproblem2: omega1 and omega2 are parallel");
    CHECK_STATUS(mr_subproblem2(NULL, w2, q, p, t, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem2(w1, NULL, q, p, t, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem2(w1, w2, NULL, p, t, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem2(w1, w2, q, NULL, t, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem2(w1, w2, q, p, NULL, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem2(w1, w2, q, p, t, NULL), MR_STATUS_NULL_POINTER);
    CHECK(memcmp(&s, &before, sizeof s) == 0);
}

static void test_subproblem3_and_4(void) {
    const double w[3] = {0, 0, 1}, q[3] = {0.2, 0.1, 0}, p[3] = {1.2, 0.1, 0.4};
    const double t[3] = {0.2, 1.1, 0.4}, h[3] = {0, 3, 0} /* not unit */;
    const double nan3[3] = {0, NAN, 0}, zero[3] = {0, 0, 0};
    mr_subproblem_solutions s, before;
    double x[3];
    size_t k;
    /* ‖Rot p − t‖ = 1: two angles, each at that distance. */
    CHECK_OK(mr_subproblem3(w, q, p, t, 1.0, &s));
    CHECK(s.count == 2 && s.exact && !s.continuum);
    for (k = 0; k < s.count; ++k) {
        rot_about(w, q, s.theta[k], p, x);
        CHECK(fabs(dist3(x, t) - 1.0) < 1e-9);
    }
    /* Too far: the least-squares angle. */
    CHECK_OK(mr_subproblem3(w, q, p, t, 10.0, &s));
    CHECK(s.count == 1 && !s.exact);
    /* hᵀ Rot p = 0.6 (h = y): two angles. */
    CHECK_OK(mr_subproblem4(w, q, h, p, 0.6, &s));
    CHECK(s.count == 2 && s.exact && !s.continuum);
    for (k = 0; k < s.count; ++k) {
        rot_about(w, q, s.theta[k], p, x);
        CHECK(fabs(x[1] - 0.6) < 1e-9);
    }
    /* h along the axis: the left side does not depend on θ. */
    CHECK_OK(mr_subproblem4(w, q, w, p, 0.4, &s));
    CHECK(s.continuum && s.theta[0] == 0);
    memset(&before, 0x5a, sizeof before);
    s = before;
    CHECK_STATUS(mr_subproblem3(w, q, p, t, -1.0, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("Subproblem3: delta");
    CHECK_STATUS(mr_subproblem3(w, q, p, t, NAN, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_subproblem3(w, q, nan3, t, 1.0, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_subproblem3(NULL, q, p, t, 1.0, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem3(w, q, p, t, 1.0, NULL), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem4(w, q, zero, p, 0.6, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("Subproblem4: h");
    CHECK_STATUS(mr_subproblem4(w, q, h, p, INFINITY, &s), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_subproblem4(w, q, NULL, p, 0.6, &s), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_subproblem4(w, q, h, p, 0.6, NULL), MR_STATUS_NULL_POINTER);
    CHECK(memcmp(&s, &before, sizeof s) == 0);
}

/* ---------------------------------------------------------------------------------------
 * The solver */

static mr_analytic_ik_solver *ur5_solver(const double *lo, const double *hi) {
    double m[16], s[36];
    const double inf = INFINITY;
    double lo0[6], hi0[6];
    mr_analytic_ik_solver *h = NULL;
    size_t i;
    ur5(m, s);
    for (i = 0; i < 6; ++i) lo0[i] = lo ? lo[i] : -inf, hi0[i] = hi ? hi[i] : inf;
    CHECK_OK(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo0, 6, hi0, 6, 0.0, &h));
    return h;
}

static void test_ur5_solutions(void) {
    double m[16], s[36], t[16], fk[16], theta[48], d;
    unsigned flags[8], fam = 99;
    size_t count = 0, k, best;
    mr_analytic_ik_solver *h = ur5_solver(NULL, NULL);
    ur5(m, s);
    CHECK_OK(mr_fkin_space(m, s, 6, 6, Q0, 6, t));
    CHECK_OK(mr_analytic_ik_solver_family(h, &fam));
    CHECK(fam == MR_IK_FAMILY_THREE_PARALLEL_TWO_INTERSECTING);
    CHECK_OK(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, flags, 8, &count));
    CHECK(count == 8);
    for (k = 0; k < count; ++k) {
        CHECK(flags[k] == (MR_AIK_EXACT | MR_AIK_WITHIN_LIMITS));
        CHECK_OK(mr_fkin_space(m, s, 6, 6, theta + 6 * k, 6, fk));
        CHECK(max_abs_diff(fk, t, 16) < 1e-9);
    }
    best = nearest(theta, count, Q0, &d);
    CHECK(d < 1e-9);
    /* With the reference: sorted by distance, the original first. */
    CHECK_OK(mr_analytic_ik_solve(h, t, Q0, 6, false, theta, flags, 8, &count));
    CHECK(count == 8 && max_abs_diff(theta, Q0, 6) < 1e-9);
    for (k = 1; k < count; ++k) {
        double d0 = 0, d1 = 0;
        size_t i;
        for (i = 0; i < 6; ++i) {
            d0 += (theta[6 * (k - 1) + i] - Q0[i]) * (theta[6 * (k - 1) + i] - Q0[i]);
            d1 += (theta[6 * k + i] - Q0[i]) * (theta[6 * k + i] - Q0[i]);
        }
        CHECK(d0 <= d1);
    }
    /* A size query: NULL outputs with capacity 0 store only the count. */
    count = 0;
    CHECK_OK(mr_analytic_ik_solve(h, t, NULL, 0, false, NULL, NULL, 0, &count));
    CHECK(count == 8);
    /* The home pose: θ5 = 0 is a wrist singularity on a UR; with the reference 0 the first
     * solution is θ = 0, exact, a representative of a continuum. Every solution flagged
     * exact meets the target. */
    {
        const double zero6[6] = {0, 0, 0, 0, 0, 0};
        CHECK_OK(mr_analytic_ik_solve(h, m, zero6, 6, false, theta, flags, 8, &count));
        CHECK(count >= 1 && max_abs_diff(theta, zero6, 6) < 1e-12);
        CHECK(flags[0] == (MR_AIK_EXACT | MR_AIK_CONTINUUM | MR_AIK_WITHIN_LIMITS));
        for (k = 0; k < count; ++k) {
            if (!(flags[k] & MR_AIK_EXACT)) continue;
            CHECK_OK(mr_fkin_space(m, s, 6, 6, theta + 6 * k, 6, fk));
            CHECK(max_abs_diff(fk, m, 16) < 1e-9);
        }
    }
    /* Out of reach: least-squares answers, not exact. */
    {
        double far[16];
        memcpy(far, t, sizeof far);
        far[12] = 3.0;
        CHECK_OK(mr_analytic_ik_solve(h, far, NULL, 0, false, theta, flags, 8, &count));
        CHECK(count >= 1);
        for (k = 0; k < count; ++k) CHECK((flags[k] & MR_AIK_EXACT) == 0);
    }
    (void)best;
    mr_analytic_ik_solver_free(h);
}

static void test_limits(void) {
    /* Limits that admit the original solution and not every other. */
    double lo[6], hi[6], m[16], s[36], t[16], theta[48], d;
    unsigned flags[8];
    size_t count = 0, all = 0, within = 0, k, i;
    mr_analytic_ik_solver *h;
    for (i = 0; i < 6; ++i) lo[i] = Q0[i] - 0.5, hi[i] = Q0[i] + 0.5;
    h = ur5_solver(lo, hi);
    ur5(m, s);
    CHECK_OK(mr_fkin_space(m, s, 6, 6, Q0, 6, t));
    CHECK_OK(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, flags, 8, &all));
    for (k = 0; k < all; ++k) within += (flags[k] & MR_AIK_WITHIN_LIMITS) != 0;
    CHECK(all == 8 && within >= 1 && within < all);
    CHECK_OK(mr_analytic_ik_solve(h, t, NULL, 0, true, theta, flags, 8, &count));
    CHECK(count == within);
    for (k = 0; k < count; ++k) {
        CHECK((flags[k] & MR_AIK_WITHIN_LIMITS) != 0);
        for (i = 0; i < 6; ++i) CHECK(theta[6 * k + i] >= lo[i] && theta[6 * k + i] <= hi[i]);
    }
    nearest(theta, count, Q0, &d);
    CHECK(d < 1e-9);
    /* Nothing within the limits: a success with no solution. */
    {
        double far_pose[6] = {2.5, 2.5, 2.5, 2.5, 2.5, 2.5}, t2[16];
        for (i = 0; i < 6; ++i) far_pose[i] = Q0[i] + PI;
        CHECK_OK(mr_fkin_space(m, s, 6, 6, far_pose, 6, t2));
        count = 99;
        fill(theta, 48, SENTINEL);
        CHECK_OK(mr_analytic_ik_solve(h, t2, NULL, 0, true, theta, flags, 8, &count));
        if (count == 0) CHECK_UNTOUCHED(theta, 48);
        for (k = 0; k < count; ++k) CHECK((flags[k] & MR_AIK_WITHIN_LIMITS) != 0);
    }
    mr_analytic_ik_solver_free(h);
}

static void test_solve_failures(void) {
    double m[16], s[36], t[16], theta[48], bad[16];
    unsigned flags[8];
    size_t count = 4321;
    const double ref5[5] = {0, 0, 0, 0, 0}, ref_nan[6] = {0, NAN, 0, 0, 0, 0};
    mr_analytic_ik_solver *h = ur5_solver(NULL, NULL);
    ur5(m, s);
    CHECK_OK(mr_fkin_space(m, s, 6, 6, Q0, 6, t));
    fill(theta, 48, SENTINEL);
    memset(flags, 0x77, sizeof flags);
    /* Capacity below the number of solutions: nothing written, count included; the message
     * gives the room needed. */
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, flags, 7, &count),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_MESSAGE_HAS("theta_out needs room for 48 doubles but its capacity is 42");
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, flags, 1, &count),
                 MR_STATUS_BUFFER_TOO_SMALL);
    /* Shapes and domains. */
    CHECK_STATUS(mr_analytic_ik_solve(h, t, ref5, 5, false, theta, flags, 8, &count),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("AnalyticIkSolver::solve: reference has 5 entries but the chain has 6 joints");
    CHECK_STATUS(mr_analytic_ik_solve(h, t, ref_nan, 6, false, theta, flags, 8, &count),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("reference");
    memcpy(bad, t, sizeof bad);
    bad[5] = NAN;
    CHECK_STATUS(mr_analytic_ik_solve(h, bad, NULL, 0, false, theta, flags, 8, &count),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("not finite");
    memcpy(bad, t, sizeof bad);
    bad[0] *= 1.01; /* not rigid */
    CHECK_STATUS(mr_analytic_ik_solve(h, bad, NULL, 0, false, theta, flags, 8, &count),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("rigid");
    /* NULL pointers. */
    CHECK_STATUS(mr_analytic_ik_solve(NULL, t, NULL, 0, false, theta, flags, 8, &count),
                 MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_analytic_ik_solve(h, NULL, NULL, 0, false, theta, flags, 8, &count),
                 MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("T is NULL");
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 6, false, theta, flags, 8, &count),
                 MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("reference is NULL");
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 0, false, NULL, flags, 8, &count),
                 MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, NULL, 8, &count),
                 MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, flags, 8, NULL),
                 MR_STATUS_NULL_POINTER);
    /* Outputs that overlap. */
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, (unsigned *)(void *)theta, 8,
                                      &count),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("overlap");
    CHECK_STATUS(mr_analytic_ik_solve(h, t, NULL, 0, false, theta, flags, 8,
                                      (size_t *)(void *)(theta + 47)),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_UNTOUCHED(theta, 48);
    CHECK(flags[0] == 0x77777777u && flags[7] == 0x77777777u);
    CHECK(count == 4321);
    /* An output may alias an input: the reference is read before θ is written. */
    {
        double buf[48];
        size_t n = 0;
        memcpy(buf, Q0, sizeof Q0);
        CHECK_OK(mr_analytic_ik_solve(h, t, buf, 6, false, buf, flags, 8, &n));
        CHECK(n == 8 && max_abs_diff(buf, Q0, 6) < 1e-9);
    }
    mr_analytic_ik_solver_free(h);
}

static void test_construction(void) {
    double m[16], s[36], p[36], bad_m[16], bad_s[36];
    const double lo[6] = {-1, -1, -1, -1, -1, -1}, hi[6] = {1, 1, 1, 1, 1, 1};
    double bad_lo[6];
    mr_analytic_ik_solver *const sentinel = (mr_analytic_ik_solver *)(void *)&m;
    mr_analytic_ik_solver *h = sentinel, *c = NULL;
    unsigned fam = 99;
    const double taus[] = {-1e-6, 0.02, NAN, INFINITY, 1.0};
    size_t k;
    ur5(m, s);
    /* Shapes. */
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 5, 7, lo, 6, hi, 6, 0, &h),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("rows but must have 6");
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 5, hi, 6, 0, &h),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("lower has 5 entries but Slist has 6 columns");
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, NULL, 0, NULL, 0, 0, &h),
                 MR_STATUS_DIMENSION_MISMATCH);
    /* Domains. */
    CHECK_STATUS(mr_analytic_ik_solver_new(7, m, s, 6, 6, lo, 6, hi, 6, 0, &h),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("AnalyticIkSolver: form = 7");
    for (k = 0; k < sizeof taus / sizeof taus[0]; ++k) {
        CHECK_STATUS(
            mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, taus[k], &h),
            MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("detection_tolerance");
    }
    memcpy(bad_m, m, sizeof bad_m);
    bad_m[3] = INFINITY;
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, bad_m, s, 6, 6, lo, 6, hi, 6, 0, &h),
                 MR_STATUS_INVALID_ARGUMENT);
    memcpy(bad_lo, lo, sizeof bad_lo);
    bad_lo[2] = 2.0;
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, bad_lo, 6, hi, 6, 0, &h),
                 MR_STATUS_INVALID_ARGUMENT);
    /* Five joints; a prismatic joint; a chain of no covered family. */
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 5, lo, 5, hi, 5, 0, &h),
                 MR_STATUS_INVALID_ARGUMENT);
    memcpy(bad_s, s, sizeof bad_s);
    bad_s[12] = bad_s[13] = bad_s[14] = 0; /* joint 3: ω = 0 */
    bad_s[15] = 1;
    bad_s[16] = bad_s[17] = 0;
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, bad_s, 6, 6, lo, 6, hi, 6, 0, &h),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("joint 3");
    memcpy(bad_s, s, sizeof bad_s);
    {
        /* Joint 3 tilted about x: 2–4 not parallel, no spherical wrist. */
        const double w[3] = {0, cos(0.3), sin(0.3)}, q[3] = {L1, 0, H1};
        axis(bad_s + 12, w, q);
    }
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, bad_s, 6, 6, lo, 6, hi, 6, 0, &h),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("AnalyticIkSolver::new");
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, NULL, s, 6, 6, lo, 6, hi, 6, 0, &h),
                 MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, 0, NULL),
                 MR_STATUS_NULL_POINTER);
    CHECK(h == sentinel);

    /* The families: PUMA-type (2 ∥ 3 first), twisted PUMA (1–2 intersecting). */
    puma(m, p, 0);
    CHECK_OK(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, p, 6, 6, lo, 6, hi, 6, 1e-6, &h));
    CHECK_OK(mr_analytic_ik_solver_family(h, &fam));
    CHECK(fam == MR_IK_FAMILY_SPHERICAL_WRIST_TWO_PARALLEL);
    CHECK_STATUS(mr_analytic_ik_solver_family(NULL, &fam), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_analytic_ik_solver_family(h, NULL), MR_STATUS_NULL_POINTER);
    /* The clone: same family, same answers, lives after the original. */
    CHECK_OK(mr_analytic_ik_solver_clone(h, &c));
    CHECK(c != NULL && c != h);
    {
        double t[16], a[48], b[48], fk[16];
        unsigned fa[8], fb[8];
        size_t na = 0, nb = 0, i;
        const double q[6] = {0.3, -0.4, 0.5, 0.6, -0.7, 0.8};
        CHECK_OK(mr_fkin_space(m, p, 6, 6, q, 6, t));
        CHECK_OK(mr_analytic_ik_solve(h, t, NULL, 0, false, a, fa, 8, &na));
        mr_analytic_ik_solver_free(h);
        h = NULL;
        CHECK_OK(mr_analytic_ik_solve(c, t, NULL, 0, false, b, fb, 8, &nb));
        CHECK(na == 8 && nb == na && memcmp(a, b, na * 6 * sizeof(double)) == 0 &&
              memcmp(fa, fb, na * sizeof(unsigned)) == 0);
        for (i = 0; i < nb; ++i) {
            CHECK_OK(mr_fkin_space(m, p, 6, 6, b + 6 * i, 6, fk));
            CHECK(max_abs_diff(fk, t, 16) < 1e-9);
        }
    }
    fam = 99;
    CHECK_OK(mr_analytic_ik_solver_family(c, &fam));
    CHECK(fam == MR_IK_FAMILY_SPHERICAL_WRIST_TWO_PARALLEL);
    {
        mr_analytic_ik_solver *none = sentinel;
        CHECK_STATUS(mr_analytic_ik_solver_clone(NULL, &none), MR_STATUS_NULL_POINTER);
        CHECK_STATUS(mr_analytic_ik_solver_clone(c, NULL), MR_STATUS_NULL_POINTER);
        CHECK(none == sentinel);
    }
    mr_analytic_ik_solver_free(c);
    mr_analytic_ik_solver_free(NULL);
    puma(m, p, 1);
    CHECK_OK(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, p, 6, 6, lo, 6, hi, 6, 0, &h));
    CHECK_OK(mr_analytic_ik_solver_family(h, &fam));
    CHECK(fam == MR_IK_FAMILY_SPHERICAL_WRIST_TWO_INTERSECTING);
    mr_analytic_ik_solver_free(h);
}

static void test_body_form(void) {
    /* The UR5 as Blist = [Ad_{M^-1}] Slist: the same solutions. */
    double m[16], s[36], minv[16], ad[36], b[36], t[16], a[48], c[48];
    unsigned fa[8], fc[8];
    size_t na = 0, nc = 0, i;
    const double inf = INFINITY;
    const double lo[6] = {-inf, -inf, -inf, -inf, -inf, -inf}, hi[6] = {inf, inf, inf, inf, inf, inf};
    mr_analytic_ik_solver *hs = NULL, *hb = NULL;
    ur5(m, s);
    CHECK_OK(mr_trans_inv(m, minv));
    CHECK_OK(mr_adjoint(minv, ad));
    for (i = 0; i < 36; ++i) {
        size_t r0 = i % 6, c0 = i / 6, k;
        b[i] = 0;
        for (k = 0; k < 6; ++k) b[i] += ad[k * 6 + r0] * s[c0 * 6 + k];
    }
    CHECK_OK(mr_fkin_space(m, s, 6, 6, Q0, 6, t));
    CHECK_OK(mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, 0, &hs));
    CHECK_OK(mr_analytic_ik_solver_new(MR_IK_FORM_BODY, m, b, 6, 6, lo, 6, hi, 6, 0, &hb));
    CHECK_OK(mr_analytic_ik_solve(hs, t, Q0, 6, false, a, fa, 8, &na));
    CHECK_OK(mr_analytic_ik_solve(hb, t, Q0, 6, false, c, fc, 8, &nc));
    CHECK(na == 8 && nc == 8);
    CHECK(max_abs_diff(a, c, 48) < 1e-9);
    mr_analytic_ik_solver_free(hs);
    mr_analytic_ik_solver_free(hb);
}

/* One handle, two threads solving at once: each gets the answer of a lone solve. */
struct job {
    const mr_analytic_ik_solver *h;
    const double *t;
    double theta[48];
    size_t count;
    int ok;
};

static void *solve_many(void *arg) {
    struct job *j = (struct job *)arg;
    unsigned flags[8];
    int i;
    j->ok = 1;
    for (i = 0; i < 200; ++i) {
        double theta[48];
        size_t n = 0;
        if (mr_analytic_ik_solve(j->h, j->t, NULL, 0, false, theta, flags, 8, &n) != MR_STATUS_OK ||
            n != j->count || memcmp(theta, j->theta, n * 6 * sizeof(double)) != 0)
            j->ok = 0;
    }
    return NULL;
}

static void test_threads(void) {
    double m[16], s[36], t[16];
    unsigned flags[8];
    struct job jobs[2];
    pthread_t th[2];
    int i;
    mr_analytic_ik_solver *h = ur5_solver(NULL, NULL);
    ur5(m, s);
    CHECK_OK(mr_fkin_space(m, s, 6, 6, Q0, 6, t));
    for (i = 0; i < 2; ++i) {
        jobs[i].h = h;
        jobs[i].t = t;
        CHECK_OK(mr_analytic_ik_solve(h, t, NULL, 0, false, jobs[i].theta, flags, 8,
                                      &jobs[i].count));
    }
    for (i = 0; i < 2; ++i) CHECK(pthread_create(&th[i], NULL, solve_many, &jobs[i]) == 0);
    for (i = 0; i < 2; ++i) CHECK(pthread_join(th[i], NULL) == 0);
    CHECK(jobs[0].ok && jobs[1].ok);
    mr_analytic_ik_solver_free(h);
}

static void test_robot(void) {
    char path[4096];
    mr_robot *robot = NULL;
    mr_analytic_ik_solver *h = NULL, *const sentinel = (mr_analytic_ik_solver *)(void *)path;
    mr_analytic_ik_solver *none = sentinel;
    double m[16], s[36], t[16], fk[16], theta[48], lo[6], hi[6], d;
    unsigned flags[8], fam = 99;
    size_t count = 0, k;
    snprintf(path, sizeof path, "%s/ur5_robot.urdf", urdf_dir());
    CHECK_OK(mr_robot_from_urdf_file(path, NULL, "tool0", &robot));
    if (robot == NULL) return;
    CHECK_OK(mr_robot_m(robot, m, 16));
    CHECK_OK(mr_robot_slist(robot, s, 36));
    CHECK_OK(mr_robot_limits(robot, lo, hi, NULL, NULL, 6));
    CHECK_OK(mr_robot_analytic_ik_solver(robot, 0.0, &h));
    CHECK_OK(mr_analytic_ik_solver_family(h, &fam));
    CHECK(fam == MR_IK_FAMILY_THREE_PARALLEL_TWO_INTERSECTING);
    CHECK_OK(mr_fkin_space(m, s, 6, 6, Q0, 6, t));
    CHECK_OK(mr_analytic_ik_solve(h, t, NULL, 0, true, theta, flags, 8, &count));
    CHECK(count >= 1);
    for (k = 0; k < count; ++k) {
        size_t i;
        CHECK((flags[k] & (MR_AIK_EXACT | MR_AIK_WITHIN_LIMITS)) ==
              (MR_AIK_EXACT | MR_AIK_WITHIN_LIMITS));
        for (i = 0; i < 6; ++i) CHECK(theta[6 * k + i] >= lo[i] && theta[6 * k + i] <= hi[i]);
        CHECK_OK(mr_fkin_space(m, s, 6, 6, theta + 6 * k, 6, fk));
        CHECK(max_abs_diff(fk, t, 16) < 1e-9);
    }
    nearest(theta, count, Q0, &d);
    CHECK(d < 1e-9);
    mr_analytic_ik_solver_free(h);
    CHECK_STATUS(mr_robot_analytic_ik_solver(robot, 0.5, &none), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_robot_analytic_ik_solver(NULL, 0.0, &none), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_analytic_ik_solver(robot, 0.0, NULL), MR_STATUS_NULL_POINTER);
    mr_robot_free(robot);
    /* The Panda (7 joints): not a covered chain. */
    robot = NULL;
    snprintf(path, sizeof path, "%s/panda.urdf", urdf_dir());
    CHECK_OK(mr_robot_from_urdf_file(path, NULL, "panda_hand", &robot));
    CHECK_STATUS(mr_robot_analytic_ik_solver(robot, 0.0, &none), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("7 joints");
    CHECK(none == sentinel);
    mr_robot_free(robot);
}

/* ---------------------------------------------------------------------------------------
 * mr_ik_options.analytic_seeds */

static void test_analytic_seeds(void) {
    double m[16], s[36], t[16], fk[16], theta[6], lo[6], hi[6];
    const double guess[6] = {-2.5, 2.0, -2.0, 2.5, -2.0, 2.0};
    mr_ik_options o;
    mr_ik_result r;
    mr_ik_solver *solver = NULL, *none = NULL;
    size_t i;
    ur5(m, s);
    for (i = 0; i < 6; ++i) lo[i] = -PI, hi[i] = PI;
    CHECK_OK(mr_fkin_space(m, s, 6, 6, Q0, 6, t));
    CHECK_OK(mr_ik_options_default(&o));
    CHECK(o.struct_size == sizeof(mr_ik_options) && !o.analytic_seeds);
    o.max_time_s = 0;
    o.max_iterations = 20000;
    o.analytic_seeds = true;
    CHECK_OK(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, &o, &solver));
    CHECK_OK(mr_ik_solve(solver, t, guess, 6, theta, 6, &r));
    /* An analytic solution within the limits is an attempt of its own: no random restart. */
    CHECK(r.success && r.restarts == 0);
    CHECK_OK(mr_fkin_space(m, s, 6, 6, theta, 6, fk));
    CHECK(max_abs_diff(fk, t, 16) < 1e-9);
    mr_ik_solver_free(solver);
    /* A chain no family covers (5 joints) is refused when analytic seeds are asked for. */
    CHECK_STATUS(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 5, lo, 5, hi, 5, &o, &none),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("analytic_seeds");
    CHECK(none == NULL);
    o.analytic_seeds = false;
    CHECK_OK(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 5, lo, 5, hi, 5, &o, &none));
    mr_ik_solver_free(none);
    none = NULL;
    /* A caller built against the header without analytic_seeds: its smaller struct_size is
     * accepted and the field after it is not read (analytic seeds off). */
    {
        unsigned char raw[sizeof(mr_ik_options) + 16];
        mr_ik_options *old = (mr_ik_options *)(void *)raw;
        memset(raw, 0xff, sizeof raw);
        memcpy(raw, &o, offsetof(mr_ik_options, analytic_seeds));
        old->struct_size = offsetof(mr_ik_options, analytic_seeds);
        CHECK_OK(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 5, lo, 5, hi, 5, old, &none));
        mr_ik_solver_free(none);
        none = NULL;
        old->struct_size = offsetof(mr_ik_options, analytic_seeds) + 1;
        CHECK_STATUS(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, old, &none),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("struct_size");
        CHECK(none == NULL);
    }
}

int main(void) {
    test_subproblem1();
    test_subproblem2();
    test_subproblem3_and_4();
    test_ur5_solutions();
    test_limits();
    test_solve_failures();
    test_construction();
    test_body_form();
    test_threads();
    test_robot();
    test_analytic_seeds();
    return finish("test_analytic_ik");
}
