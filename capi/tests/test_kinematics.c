/* C tests of the Chapter 4-6 functions of the C ABI (forward kinematics, Jacobians,
 * inverse kinematics). Expected values are the reference's docstring examples. */
#include "test_util.h"

static const double M_RM[16] = {-1, 0, 0, 0, 0, 1, 0, 6, 0, 0, -1, 2, 0, 0, 0, 1};
static const double T_RM[16] = {0, 1, 0, -5, 1, 0, 0, 4, 0, 0, -1, 1.68584073, 0, 0, 0, 1};
/* One screw axis per row = the 6x3 column-major Blist/Slist. */
static const double BLIST[18] = {0, 0, -1, 2, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0.1};
static const double SLIST[18] = {0, 0, 1, 4, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -1, -6, 0, -0.1};
static const double THETA[3] = {1.5707963267948966, 3, 3.141592653589793};

static void test_fkin(void) {
    double m[16], t[16], out[16];
    cm(4, 4, M_RM, m);
    cm(4, 4, T_RM, t);
    CHECK_OK(mr_fkin_body(m, BLIST, 6, 3, THETA, 3, out));
    CHECK_CLOSE(out, t, 16, 1e-8);
    CHECK_OK(mr_fkin_space(m, SLIST, 6, 3, THETA, 3, out));
    CHECK_CLOSE(out, t, 16, 1e-8);

    /* An empty chain (n = 0): NULL is allowed for zero-length Slist and thetalist; T = M. */
    CHECK_OK(mr_fkin_space(m, NULL, 6, 0, NULL, 0, out));
    CHECK_CLOSE(out, m, 16, 0.0);

    /* Wrong sizes: dimension mismatch, output untouched, message names function/argument. */
    fill(out, 16, SENTINEL);
    CHECK_STATUS(mr_fkin_space(m, SLIST, 6, 3, THETA, 2, out), MR_STATUS_DIMENSION_MISMATCH);
    CHECK_UNTOUCHED(out, 16);
    CHECK_MESSAGE_HAS("FKinSpace");
    CHECK_MESSAGE_HAS("thetalist");
    CHECK_STATUS(mr_fkin_body(m, BLIST, 3, 6, THETA, 3, out), MR_STATUS_DIMENSION_MISMATCH);
    CHECK_UNTOUCHED(out, 16);
    CHECK_MESSAGE_HAS("FKinBody");
    CHECK_MESSAGE_HAS("Blist");
    /* NULL pointers. */
    CHECK_STATUS(mr_fkin_space(NULL, SLIST, 6, 3, THETA, 3, out), MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("FKinSpace: M is NULL");
    CHECK_STATUS(mr_fkin_space(m, NULL, 6, 3, THETA, 3, out), MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("FKinSpace: Slist is NULL but refers to 18 values");
    CHECK_STATUS(mr_fkin_body(m, BLIST, 6, 3, NULL, 3, out), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_fkin_body(m, BLIST, 6, 3, THETA, 3, NULL), MR_STATUS_NULL_POINTER);
    CHECK_UNTOUCHED(out, 16);
    /* A size whose byte count overflows is rejected before anything is read (sizes that
     * disagree are a dimension mismatch first). */
    CHECK_STATUS(mr_fkin_space(m, SLIST, (size_t)-1, 3, THETA, 3, out),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_fkin_space(m, SLIST, 6, (size_t)-1, THETA, (size_t)-1, out),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("the size of Slist overflows");
    CHECK_UNTOUCHED(out, 16);
}

static const double JLIST[24] = {0, 0, 1, 0, 0.2, 0.2, 1, 0, 0, 2,   0,   3,
                                 0, 1, 0, 0, 2,   1,   1, 0, 0, 0.2, 0.3, 0.4};
static const double JTHETA[4] = {0.2, 1.1, 0.1, 1.2};

static void test_jacobians(void) {
    const double jb_rm[24] = {-0.04528405, 0.99500417, 0,           1,
                              0.74359313,  0.09304865, 0.36235775,  0,
                              -0.66709716, 0.03617541, -0.93203909, 0,
                              2.32586047,  1.66809,    0.56410831,  0.2,
                              -1.44321167, 2.94561275, 1.43306521,  0.3,
                              -2.06639565, 1.82881722, -1.58868628, 0.4};
    const double js_rm[24] = {0,   0.98006658, -0.09011564, 0.95749426,
                              0,   0.19866933, 0.4445544,   0.28487557,
                              1,   0,          0.89120736,  -0.04528405,
                              0,   1.95218638, -2.21635216, -0.51161537,
                              0.2, 0.43654132, -2.43712573, 2.77535713,
                              0.2, 2.96026613, 3.23573065,  2.22512443};
    double jb[24], js[24], out[25];
    cm(6, 4, jb_rm, jb);
    cm(6, 4, js_rm, js);
    CHECK_OK(mr_jacobian_body(JLIST, 6, 4, JTHETA, 4, out, 24));
    CHECK_CLOSE(out, jb, 24, 1e-8);
    /* A larger buffer is fine; only 6n doubles are written. */
    out[24] = SENTINEL;
    CHECK_OK(mr_jacobian_space(JLIST, 6, 4, JTHETA, 4, out, 25));
    CHECK_CLOSE(out, js, 24, 1e-8);
    CHECK(out[24] == SENTINEL);
    /* Buffer too small. */
    fill(out, 25, SENTINEL);
    CHECK_STATUS(mr_jacobian_space(JLIST, 6, 4, JTHETA, 4, out, 23), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_UNTOUCHED(out, 25);
    CHECK_MESSAGE_HAS("JacobianSpace: js_out needs room for 24 doubles but its capacity is 23");
    CHECK_STATUS(mr_jacobian_body(JLIST, 6, 4, JTHETA, 4, NULL, 0), MR_STATUS_BUFFER_TOO_SMALL);
    /* NULL output with a positive capacity. */
    CHECK_STATUS(mr_jacobian_body(JLIST, 6, 4, JTHETA, 4, NULL, 24), MR_STATUS_NULL_POINTER);
    /* Wrong sizes. */
    CHECK_STATUS(mr_jacobian_body(JLIST, 6, 4, JTHETA, 3, out, 24), MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_jacobian_space(JLIST, 4, 6, JTHETA, 4, out, 24), MR_STATUS_DIMENSION_MISMATCH);
    CHECK_UNTOUCHED(out, 25);
    /* Empty chain: a 6x0 Jacobian needs no buffer. */
    CHECK_OK(mr_jacobian_space(NULL, 6, 0, NULL, 0, NULL, 0));
}

static void test_ik(void) {
    const double t_rm[16] = {0, 1, 0, -5, 1, 0, 0, 4, 0, 0, -1, 1.6858, 0, 0, 0, 1};
    const double th0[3] = {1.5, 2.5, 3};
    const double want_b[3] = {1.57073819, 2.999667, 3.14153913};
    const double want_s[3] = {1.57073783, 2.99966384, 3.1415342};
    double m[16], t[16], out[3];
    bool ok = false;
    cm(4, 4, M_RM, m);
    cm(4, 4, t_rm, t);
    CHECK_OK(mr_ikin_body(BLIST, 6, 3, m, t, th0, 3, 0.01, 0.001, out, 3, &ok));
    CHECK(ok);
    CHECK_CLOSE(out, want_b, 3, 1e-6);
    ok = false;
    CHECK_OK(mr_ikin_space(SLIST, 6, 3, m, t, th0, 3, 0.01, 0.001, out, 3, &ok));
    CHECK(ok);
    CHECK_CLOSE(out, want_s, 3, 1e-6);

    /* Not converging is not an error: an unreachable target, success == false. */
    {
        double far[16];
        memcpy(far, t, sizeof far);
        far[12] = 100.0; /* x = 100, out of reach */
        ok = true;
        CHECK_OK(mr_ikin_space(SLIST, 6, 3, m, far, th0, 3, 0.01, 0.001, out, 3, &ok));
        CHECK(ok == false);
    }

    /* Invalid tolerances; dimension mismatch; buffer too small; NULLs. Nothing written. */
    fill(out, 3, SENTINEL);
    ok = true;
    CHECK_STATUS(mr_ikin_body(BLIST, 6, 3, m, t, th0, 3, -0.01, 0.001, out, 3, &ok),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("IKinBody");
    CHECK_MESSAGE_HAS("eomg");
    CHECK_STATUS(mr_ikin_space(SLIST, 6, 3, m, t, th0, 3, 0.01, NAN, out, 3, &ok),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_ikin_space(SLIST, 6, 3, m, t, th0, 2, 0.01, 0.001, out, 3, &ok),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("thetalist0");
    CHECK_STATUS(mr_ikin_space(SLIST, 6, 3, m, t, th0, 3, 0.01, 0.001, out, 2, &ok),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_ikin_body(BLIST, 6, 3, m, t, th0, 3, 0.01, 0.001, out, 3, NULL),
                 MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_ikin_body(BLIST, 6, 3, m, NULL, th0, 3, 0.01, 0.001, out, 3, &ok),
                 MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("IKinBody: T is NULL");
    CHECK_UNTOUCHED(out, 3);
    CHECK(ok == true);
}

int main(void) {
    test_fkin();
    test_jacobians();
    test_ik();
    return finish("test_kinematics");
}
