/* C tests of what a careless or hostile caller of the C ABI may pass (docs/SPEC.md §6,
 * rules 7 and 9): stated sizes that disagree or are absurd are compared before anything
 * is read, allocated or computed; intRes is bounded; mr_status_str is total; inputs may
 * alias outputs; two outputs that overlap are rejected. Every failing call leaves its
 * outputs untouched. */
#include <limits.h>
#include <stdint.h>

#include "robot3.h"

#define BIG ((size_t)1 << 40)
/* A count of doubles whose byte size exceeds any address space (2^48 bytes): a copy of
 * it can never be allocated, whatever the machine. */
#define UNALLOCATABLE ((size_t)1 << 45)

static const double IDENTITY4[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

/* Capacities are compared before the result is computed: a trajectory whose result cannot
 * fit is rejected at once, whatever N is (the category never depends on the memory of the
 * machine: it used to take 22 s and 7.8 GB before BUFFER_TOO_SMALL, or fail to allocate). */
static void test_capacity_before_work(void) {
    const double a[1] = {0}, b[1] = {1};
    double out[16];
    fill(out, 16, SENTINEL);
    CHECK_STATUS(mr_joint_trajectory(a, 1, b, 1, 1.0, 1000000000, 3, out, 16),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_MESSAGE_HAS("traj_out needs room for 1000000000 doubles but its capacity is 16");
    CHECK_STATUS(mr_joint_trajectory(a, 1, b, 1, 1.0, BIG, 3, out, 16),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_screw_trajectory(IDENTITY4, IDENTITY4, 1.0, 100000000, 5, out, 16),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_MESSAGE_HAS("ScrewTrajectory: traj_out needs room for 1600000000 doubles");
    CHECK_STATUS(mr_screw_trajectory(IDENTITY4, IDENTITY4, 1.0, BIG, 5, out, 16),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_cartesian_trajectory(IDENTITY4, IDENTITY4, 1.0, BIG, 3, out, 16),
                 MR_STATUS_BUFFER_TOO_SMALL);
    /* N * n overflows: an error, not a wrapped (small) size that would then "fit". */
    {
        const double a2[2] = {0, 0}, b2[2] = {1, 1};
        CHECK_STATUS(mr_joint_trajectory(a2, 2, b2, 2, 1.0, SIZE_MAX / 2 + 2, 3, out, 16),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("the size of traj_out overflows");
    }
    CHECK_UNTOUCHED(out, 16);
    /* Sizes before values: the capacity wins over a bad Tf. */
    CHECK_STATUS(mr_joint_trajectory(a, 1, b, 1, -1.0, 1000, 3, out, 16),
                 MR_STATUS_BUFFER_TOO_SMALL);
    /* The dynamics: the output capacity is checked before the robot is read. */
    robot3_init();
    {
        const double th[3] = {0.1, 0.1, 0.1};
        CHECK_STATUS(mr_mass_matrix(th, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, out, 8),
                     MR_STATUS_BUFFER_TOO_SMALL);
        CHECK_MESSAGE_HAS("m_out needs room for 9 doubles but its capacity is 8");
        CHECK_UNTOUCHED(out, 16);
    }
}

/* Stated lengths are compared before any input is copied: a thetalist said to hold
 * 100000 entries (it holds 3) is a dimension mismatch, never a read past its end. */
static void test_lengths_before_reads(void) {
    const double th[3] = {0.1, 0.2, 0.3};
    double t[16], out[64];
    bool ok = true;
    robot3_init();
    fill(t, 16, SENTINEL);
    fill(out, 64, SENTINEL);
    CHECK_STATUS(mr_fkin_space(IDENTITY4, R3_SLIST, 6, 3, th, 100000, t),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("FKinSpace: thetalist has 100000 entries but Slist has 3 columns");
    CHECK_STATUS(mr_fkin_body(IDENTITY4, R3_SLIST, 6, 3, th, BIG, t),
                 MR_STATUS_DIMENSION_MISMATCH);
    /* An Slist said to have 100000 columns with a 3-entry thetalist. */
    CHECK_STATUS(mr_fkin_space(IDENTITY4, R3_SLIST, 6, 100000, th, 3, t),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_fkin_space(IDENTITY4, R3_SLIST, 100000, 3, th, 3, t),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_jacobian_space(R3_SLIST, 6, 3, th, 100000, out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_jacobian_body(R3_SLIST, 6, BIG, th, 3, out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_ikin_space(R3_SLIST, 6, 3, IDENTITY4, IDENTITY4, th, 100000, 0.01, 0.01,
                               out, 64, &ok),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_inverse_dynamics(th, 3, th, 3, th, 100000, R3_G, R3_FTIP, R3_MLIST, 4,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("InverseDynamics: ddthetalist has 100000 entries");
    CHECK_STATUS(mr_mass_matrix(th, 3, R3_MLIST, 100000, R3_GLIST, 3, R3_SLIST, 6, 3, out,
                                64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("MassMatrix: Mlist has 100000 frames");
    CHECK_STATUS(mr_gravity_forces(th, 3, R3_G, R3_MLIST, 4, R3_GLIST, BIG, R3_SLIST, 6, 3,
                                   out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_mass_matrix(th, 3, R3_MLIST, 0, R3_GLIST, 3, R3_SLIST, 6, 3, out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_euler_step(th, 3, th, 100000, th, 3, 0.1, out, 3, out + 3, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_inverse_dynamics_trajectory(th, 1, 3, th, 100000, 3, th, 1, 3, R3_G,
                                                R3_FTIP, 1, 6, R3_MLIST, 4, R3_GLIST, 3,
                                                R3_SLIST, 6, 3, out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("dthetamat is 100000×3 but thetamat is 1×3");
    CHECK_STATUS(mr_forward_dynamics_trajectory(th, 3, th, 3, th, 1, 3, R3_G, R3_FTIP,
                                                100000, 6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST,
                                                6, 3, 0.1, 1, out, 3, out + 3, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_computed_torque(th, 3, th, 3, th, 3, R3_G, R3_MLIST, 4, R3_GLIST, 3,
                                    R3_SLIST, 6, 3, th, 3, th, 3, th, BIG, 1, 1, 1, out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_simulate_control(th, 3, th, 3, R3_G, R3_FTIP, 1, 6, R3_MLIST, 4, R3_GLIST,
                                     3, R3_SLIST, 6, 3, th, 1, 3, th, 1, 3, th, 1, 3, R3_G,
                                     R3_MLIST, 4, R3_GLIST, 100000, 1, 1, 1, 0.1, 1, out, 3,
                                     out + 3, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("Gtildelist has 100000 inertia matrices");
    CHECK_STATUS(mr_joint_trajectory(th, 3, th, 100000, 1.0, 2, 3, out, 64),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_UNTOUCHED(t, 16);
    CHECK_UNTOUCHED(out, 64);
    CHECK(ok == true);
}

/* Sizes that agree but whose copy cannot be allocated: MR_STATUS_INVALID_ARGUMENT, never an
 * abort. The memory is reserved before the caller's buffer is read, so nothing is read. */
static void test_too_large_to_allocate(void) {
    const double v[3] = {1, 2, 3};
    double t[16], out[16];
    fill(t, 16, SENTINEL);
    fill(out, 16, SENTINEL);
    CHECK_STATUS(mr_fkin_space(IDENTITY4, v, 6, UNALLOCATABLE, v, UNALLOCATABLE, t),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("too large to allocate");
    CHECK_STATUS(mr_normalize(v, UNALLOCATABLE, out, UNALLOCATABLE),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("Normalize: V (35184372088832 doubles) is too large to allocate");
    CHECK_UNTOUCHED(t, 16);
    CHECK_UNTOUCHED(out, 16);
    /* The library keeps working. */
    CHECK_OK(mr_normalize(v, 3, out, 3));
}

/* intRes is bounded (1 <= intRes <= 1000000): SIZE_MAX or 2^40 used to run for ever. */
static void test_int_res_bounded(void) {
    const double th[3] = {0.1, 0.2, 0.3}, taumat[6] = {0};
    double ftip[12] = {0};
    double out1[6], out2[6];
    const size_t bad[4] = {0, 1000001, BIG, SIZE_MAX};
    size_t i;
    robot3_init();
    fill(out1, 6, SENTINEL);
    fill(out2, 6, SENTINEL);
    for (i = 0; i < 4; ++i) {
        CHECK_STATUS(mr_forward_dynamics_trajectory(th, 3, th, 3, taumat, 2, 3, R3_G, ftip, 2,
                                                    6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6,
                                                    3, 0.1, bad[i], out1, 6, out2, 6),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("intRes must be");
        CHECK_STATUS(mr_simulate_control(th, 3, th, 3, R3_G, ftip, 2, 6, R3_MLIST, 4,
                                         R3_GLIST, 3, R3_SLIST, 6, 3, taumat, 2, 3, taumat, 2,
                                         3, taumat, 2, 3, R3_G, R3_MLIST, 4, R3_GLIST, 3, 1, 1,
                                         1, 0.1, bad[i], out1, 6, out2, 6),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("intRes must be");
    }
    CHECK_UNTOUCHED(out1, 6);
    CHECK_UNTOUCHED(out2, 6);
    CHECK_OK(mr_forward_dynamics_trajectory(th, 3, th, 3, taumat, 2, 3, R3_G, ftip, 2, 6,
                                            R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, 0.1, 8,
                                            out1, 6, out2, 6));
}

/* mr_status_str of a value outside the enum is the fixed "unknown status" (it used to
 * return unterminated bytes or crash); the message functions have no such hole. */
static void test_status_str_total(void) {
    const int bad[7] = {7, 8, 9, 100, -1, INT_MAX, INT_MIN};
    char buf[4] = {'x', 'x', 'x', 'x'};
    size_t i, full;
    for (i = 0; i < 7; ++i) {
        const char *s = mr_status_str(bad[i]);
        CHECK(s != NULL && strcmp(s, "unknown status") == 0);
    }
    CHECK(strncmp(mr_status_str(MR_STATUS_PANIC), "MR_STATUS_PANIC:", 16) == 0);
    CHECK_STATUS(mr_rot_inv(NULL, NULL), MR_STATUS_NULL_POINTER);
    full = strlen(mr_last_error());
    CHECK(full > 0);
    /* cap 1: only the terminator; NULL with a positive cap: nothing written. */
    CHECK(mr_last_error_message(buf, 1) == full);
    CHECK(buf[0] == '\0' && buf[1] == 'x');
    CHECK(mr_last_error_message(NULL, 100) == full);
    CHECK(strlen(mr_last_error()) == full);
}

/* Inputs may alias outputs: every input is read before any output is written, so an
 * in-place call gives what a call with separate buffers gives. */
static void test_inputs_alias_outputs(void) {
    double t[16], inv[16], r[9], log_r[9], buf[64], ref[64];
    double th[3] = {0.1, -0.4, 0.7};
    double e[3] = {0.3, -0.4, 1.2}, axis[3], theta;
    size_t i;
    robot3_init();
    /* T = (Rz(0.7), p = (1, 2, 3)), column-major. */
    fill(t, 16, 0.0);
    t[0] = cos(0.7), t[1] = sin(0.7), t[4] = -sin(0.7), t[5] = cos(0.7), t[10] = 1, t[15] = 1;
    t[12] = 1, t[13] = 2, t[14] = 3;
    CHECK_OK(mr_trans_inv(t, inv));
    memcpy(buf, t, sizeof t);
    CHECK_OK(mr_trans_inv(buf, buf));
    CHECK_CLOSE(buf, inv, 16, 0.0);
    for (i = 0; i < 9; ++i) r[i] = t[(i / 3) * 4 + i % 3];
    CHECK_OK(mr_matrix_log3(r, log_r));
    memcpy(buf, r, sizeof r);
    CHECK_OK(mr_matrix_log3(buf, buf));
    CHECK_CLOSE(buf, log_r, 9, 0.0);
    /* TransToRp writing R and p over its input T. */
    CHECK_OK(mr_trans_to_rp(t, ref, ref + 9));
    memcpy(buf, t, sizeof t);
    CHECK_OK(mr_trans_to_rp(buf, buf, buf + 9));
    CHECK_CLOSE(buf, ref, 12, 0.0);
    /* AxisAng3 writing the axis over its input. */
    CHECK_OK(mr_axis_ang3(e, axis, &theta));
    memcpy(buf, e, sizeof e);
    CHECK_OK(mr_axis_ang3(buf, buf, &buf[3]));
    CHECK_CLOSE(buf, axis, 3, 0.0);
    CHECK(buf[3] == theta);
    /* FKinSpace writing T over M. */
    CHECK_OK(mr_fkin_space(t, R3_SLIST, 6, 3, th, 3, ref));
    memcpy(buf, t, sizeof t);
    CHECK_OK(mr_fkin_space(buf, R3_SLIST, 6, 3, th, 3, buf));
    CHECK_CLOSE(buf, ref, 16, 0.0);
    /* JacobianSpace writing the 6x3 Jacobian over the 6x3 Slist. */
    CHECK_OK(mr_jacobian_space(R3_SLIST, 6, 3, th, 3, ref, 18));
    memcpy(buf, R3_SLIST, sizeof R3_SLIST);
    CHECK_OK(mr_jacobian_space(buf, 6, 3, th, 3, buf, 18));
    CHECK_CLOSE(buf, ref, 18, 0.0);
    /* MassMatrix writing M(theta) over Glist's first doubles (the inertias are borrowed in
     * place, not copied: they must still be read before the result is written). */
    {
        static double glist[3 * 36];
        memcpy(glist, R3_GLIST, sizeof glist);
        CHECK_OK(mr_mass_matrix(th, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, ref, 9));
        CHECK_OK(mr_mass_matrix(th, 3, R3_MLIST, 4, glist, 3, R3_SLIST, 6, 3, glist, 9));
        CHECK_CLOSE(glist, ref, 9, 0.0);
    }
    /* EulerStep in place: theta <- theta + dt*dtheta, dtheta <- dtheta + dt*ddtheta. */
    {
        double s[3] = {1, 2, 3}, ds[3] = {0.5, -1, 2}, dds[3] = {4, 5, 6};
        double s1[3], ds1[3];
        CHECK_OK(mr_euler_step(s, 3, ds, 3, dds, 3, 0.1, s1, 3, ds1, 3));
        CHECK_OK(mr_euler_step(s, 3, ds, 3, dds, 3, 0.1, s, 3, ds, 3));
        CHECK_CLOSE(s, s1, 3, 0.0);
        CHECK_CLOSE(ds, ds1, 3, 0.0);
    }
    /* JointTrajectory writing over thetastart and thetaend. */
    {
        double a[2] = {0, 1}, b[2] = {2, 3};
        CHECK_OK(mr_joint_trajectory(a, 2, b, 2, 2.0, 4, 5, ref, 8));
        buf[0] = 0, buf[1] = 1, buf[2] = 2, buf[3] = 3;
        CHECK_OK(mr_joint_trajectory(buf, 2, buf + 2, 2, 2.0, 4, 5, buf, 8));
        CHECK_CLOSE(buf, ref, 8, 0.0);
    }
}

/* Two outputs of one call that overlap are MR_STATUS_INVALID_ARGUMENT and nothing is
 * written; outputs next to each other in one buffer are fine. */
static void test_overlapping_outputs(void) {
    double t[16], buf[64];
    const double e[6] = {0.3, -0.4, 1.2, 1, 2, 3};
    const double th[3] = {0.1, 0.2, 0.3}, taumat[6] = {0};
    const double ftip[12] = {0};
    bool *flag;
    memcpy(t, IDENTITY4, sizeof t);
    robot3_init();
    fill(buf, 64, SENTINEL);
    CHECK_STATUS(mr_trans_to_rp(t, buf, buf + 8), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("TransToRp: the outputs r_out and p_out overlap");
    CHECK_STATUS(mr_trans_to_rp(t, buf + 2, buf), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_axis_ang3(e, buf, buf + 2), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_axis_ang6(e, buf, buf + 5), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_axis_ang6(e, buf + 1, buf + 6), MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_euler_step(th, 3, th, 3, th, 3, 0.1, buf, 3, buf, 3),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_euler_step(th, 3, th, 3, th, 3, 0.1, buf, 3, buf + 2, 3),
                 MR_STATUS_INVALID_ARGUMENT);
    /* success_out inside thetalist_out. */
    flag = (bool *)(void *)&buf[1];
    CHECK_STATUS(mr_ikin_space(R3_SLIST, 6, 3, IDENTITY4, IDENTITY4, th, 3, 0.01, 0.01, buf,
                               3, flag),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_ikin_body(R3_SLIST, 6, 3, IDENTITY4, IDENTITY4, th, 3, 0.01, 0.01, buf, 3,
                              flag),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_forward_dynamics_trajectory(th, 3, th, 3, taumat, 2, 3, R3_G, ftip, 2, 6,
                                                R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, 0.1,
                                                1, buf, 6, buf + 5, 6),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_simulate_control(th, 3, th, 3, R3_G, ftip, 2, 6, R3_MLIST, 4, R3_GLIST, 3,
                                     R3_SLIST, 6, 3, taumat, 2, 3, taumat, 2, 3, taumat, 2, 3,
                                     R3_G, R3_MLIST, 4, R3_GLIST, 3, 1, 1, 1, 0.1, 1, buf, 6,
                                     buf, 6),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_UNTOUCHED(buf, 64);
    /* Adjacent is not overlapping; only the result's doubles count (a larger capacity that
     * runs into the other output is fine). */
    CHECK_OK(mr_trans_to_rp(t, buf, buf + 9));
    CHECK_OK(mr_axis_ang3(e, buf, buf + 3));
    CHECK_OK(mr_euler_step(th, 3, th, 3, th, 3, 0.1, buf, 64, buf + 3, 61));
    CHECK_OK(mr_forward_dynamics_trajectory(th, 3, th, 3, taumat, 2, 3, R3_G, ftip, 2, 6,
                                            R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, 0.1, 1,
                                            buf, 12, buf + 6, 6));
}

int main(void) {
    test_capacity_before_work();
    test_lengths_before_reads();
    test_too_large_to_allocate();
    test_int_res_bounded();
    test_status_str_total();
    test_inputs_alias_outputs();
    test_overlapping_outputs();
    return finish("test_hardening");
}
