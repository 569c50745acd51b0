/* The robust IK solver through the C ABI: mr_ik_options_default, mr_ik_solver_new,
 * mr_ik_solve, mr_ik_solver_free — results checked with mr_fkin_space (not the solver's own
 * kinematics), and every failure leaves the outputs untouched. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test_util.h"

static const double PI = 3.14159265358979323846;

/* The UR5 of Modern Robotics Example 4.5 (metres), Slist row-major 6×6. */
static const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;

static void ur5(double m[16], double s[36]) {
    const double m_rm[16] = {-1, 0, 0, L1 + L2, 0, 0, 1, W1 + W2, 0, 1, 0, H1 - H2, 0, 0, 0, 1};
    const double s_rm[36] = {0, 0, 0, 0, 0, 0,  0, 1, 1, 1, 0, 1,  1, 0, 0, 0, -1, 0,
                             0, -H1, -H1, -H1, -W1, H2 - H1,  0, 0, 0, 0, L1 + L2, 0,
                             0, 0, L1, L1 + L2, 0, L1 + L2};
    cm(4, 4, m_rm, m);
    cm(6, 6, s_rm, s);
}

static double max_abs_diff(const double *a, const double *b, size_t n) {
    double d = 0;
    size_t i;
    for (i = 0; i < n; ++i) d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

int main(void) {
    double m[16], s[36], t[16], fk[16], theta[6], theta2[6];
    const double q[6] = {0.4, -1.1, 1.3, -0.9, 1.2, 0.3};
    double lo[6], hi[6], zero[6] = {0, 0, 0, 0, 0, 0};
    mr_ik_options o;
    mr_ik_result r, r2;
    mr_ik_solver *solver = NULL;
    size_t i, n = 0;
    ur5(m, s);
    for (i = 0; i < 6; ++i) {
        lo[i] = -2 * PI;
        hi[i] = 2 * PI;
    }
    lo[2] = -PI;
    hi[2] = PI;
    CHECK_OK(mr_fkin_space(m, s, 6, 6, q, 6, t));

    /* Defaults. */
    CHECK_OK(mr_ik_options_default(&o));
    CHECK(o.struct_size == sizeof(mr_ik_options));
    CHECK(o.tolerance_kind == MR_IK_TOLERANCE_COMPONENTS && o.tolerance == 1e-5);
    CHECK(o.max_time_s == 0.005 && o.max_iterations == 0 && o.seed == 0x5EED);
    CHECK_STATUS(mr_ik_options_default(NULL), MR_STATUS_NULL_POINTER);

    /* A reachable target, deterministic (iteration cap, no clock). */
    o.max_time_s = 0;
    o.max_iterations = 20000;
    CHECK_OK(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, &o, &solver));
    CHECK_OK(mr_ik_solver_dof(solver, &n));
    CHECK(n == 6);
    CHECK_OK(mr_ik_solve(solver, t, zero, 6, theta, 6, &r));
    CHECK(r.success);
    for (i = 0; i < 6; ++i) CHECK(theta[i] >= lo[i] && theta[i] <= hi[i]);
    CHECK_OK(mr_fkin_space(m, s, 6, 6, theta, 6, fk));
    CHECK(max_abs_diff(fk, t, 16) < 1e-5);
    CHECK_OK(mr_ik_solve(solver, t, zero, 6, theta2, 6, &r2));
    CHECK(memcmp(theta, theta2, sizeof theta) == 0 && r.iterations == r2.iterations);

    /* A clone answers exactly as the original, and outlives it. */
    {
        mr_ik_solver *copy = NULL, *const sentinel = (mr_ik_solver *)(void *)&o;
        mr_ik_solver *none = sentinel;
        size_t n2 = 0;
        CHECK_OK(mr_ik_solver_clone(solver, &copy));
        CHECK(copy != NULL && copy != solver);
        CHECK_OK(mr_ik_solver_dof(copy, &n2));
        CHECK(n2 == 6);
        CHECK_OK(mr_ik_solve(copy, t, zero, 6, theta2, 6, &r2));
        CHECK(memcmp(theta, theta2, sizeof theta) == 0 && r.iterations == r2.iterations &&
              r.restarts == r2.restarts);
        CHECK_STATUS(mr_ik_solver_clone(NULL, &none), MR_STATUS_NULL_POINTER);
        CHECK(none == sentinel);
        CHECK_STATUS(mr_ik_solver_clone(copy, NULL), MR_STATUS_NULL_POINTER);
        mr_ik_solver_free(copy);
    }

    /* Unreachable: not an error; success false, θ within the limits. */
    {
        double far[16];
        memcpy(far, t, sizeof far);
        far[12] = 3.0; /* x of the translation (column-major (0, 3)) */
        CHECK_OK(mr_ik_solve(solver, far, zero, 6, theta, 6, &r));
        CHECK(!r.success && r.restarts > 0);
        for (i = 0; i < 6; ++i) CHECK(theta[i] >= lo[i] && theta[i] <= hi[i]);
    }

    /* Failures write nothing. */
    {
        double out[6], bad_t[16], outside[6] = {0, 0, 3.5, 0, 0, 0};
        fill(out, 6, SENTINEL);
        memcpy(bad_t, t, sizeof bad_t);
        bad_t[0] = NAN;
        CHECK_STATUS(mr_ik_solve(solver, bad_t, zero, 6, out, 6, &r), MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("not finite");
        memcpy(bad_t, t, sizeof bad_t);
        bad_t[0] *= 1.01;
        CHECK_STATUS(mr_ik_solve(solver, bad_t, zero, 6, out, 6, &r), MR_STATUS_INVALID_ARGUMENT);
        CHECK_STATUS(mr_ik_solve(solver, t, outside, 6, out, 6, &r), MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("outside the limits");
        CHECK_STATUS(mr_ik_solve(solver, t, zero, 5, out, 6, &r), MR_STATUS_DIMENSION_MISMATCH);
        CHECK_STATUS(mr_ik_solve(solver, t, zero, 6, out, 5, &r), MR_STATUS_BUFFER_TOO_SMALL);
        CHECK_STATUS(mr_ik_solve(NULL, t, zero, 6, out, 6, &r), MR_STATUS_NULL_POINTER);
        CHECK_STATUS(mr_ik_solve(solver, t, zero, 6, out, 6, NULL), MR_STATUS_NULL_POINTER);
        CHECK_STATUS(mr_ik_solve(solver, t, zero, 6, (double *)(void *)&r, 6, &r),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_UNTOUCHED(out, 6);
    }
    mr_ik_solver_free(solver);
    mr_ik_solver_free(NULL);

    /* Bad chains and options: no handle is written. */
    {
        mr_ik_solver *none = NULL;
        double bad_lo[6];
        mr_ik_options bad = o;
        memcpy(bad_lo, lo, sizeof bad_lo);
        bad_lo[1] = 7.0;
        CHECK_STATUS(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, bad_lo, 6, hi, 6, &o, &none),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_STATUS(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 5, hi, 6, &o, &none),
                     MR_STATUS_DIMENSION_MISMATCH);
        CHECK_STATUS(mr_ik_solver_new(7, m, s, 6, 6, lo, 6, hi, 6, &o, &none),
                     MR_STATUS_INVALID_ARGUMENT);
        bad.struct_size = 8;
        CHECK_STATUS(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, &bad, &none),
                     MR_STATUS_INVALID_ARGUMENT);
        bad = o;
        bad.max_iterations = 0; /* and max_time_s = 0: the search would not end */
        CHECK_STATUS(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, &bad, &none),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK(none == NULL);
    }

    /* A time budget is 0 (the C spelling of "none") or seconds in (0, 86400]: anything
     * else is refused by mr_ik_solver_new, never a panic and never a solve that ends at
     * once. */
    {
        const double bad_times[] = {NAN, INFINITY, -INFINITY, -1.0, -0.0 - 1e-300,
                                    86400.000001, 1e10, 1e19, 1e300};
        mr_ik_solver *none = NULL;
        mr_ik_options bad = o;
        size_t k;
        for (k = 0; k < sizeof bad_times / sizeof bad_times[0]; ++k) {
            bad.max_time_s = bad_times[k];
            bad.max_iterations = 100;
            CHECK_STATUS(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, &bad, &none),
                         MR_STATUS_INVALID_ARGUMENT);
            CHECK_MESSAGE_HAS("IkSolver: options.max_time_s = ");
            CHECK_MESSAGE_HAS("0 for no limit");
            CHECK(none == NULL);
        }
        /* One day exactly, with an iteration cap: the search runs (and succeeds). */
        bad.max_time_s = 86400.0;
        bad.max_iterations = 20000;
        CHECK_OK(mr_ik_solver_new(MR_IK_FORM_SPACE, m, s, 6, 6, lo, 6, hi, 6, &bad, &none));
        CHECK_OK(mr_ik_solve(none, t, zero, 6, theta, 6, &r));
        CHECK(r.success && r.iterations > 0);
        mr_ik_solver_free(none);
        /* The other messages name the solver as the Rust crate does. */
        none = NULL;
        CHECK_STATUS(mr_ik_solver_new(7, m, s, 6, 6, lo, 6, hi, 6, &o, &none),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("IkSolver: form = 7");
    }

    /* The body form: the same chain as Blist. */
    {
        double minv[16], ad[36], b[36], tb[16];
        CHECK_OK(mr_trans_inv(m, minv));
        CHECK_OK(mr_adjoint(minv, ad));
        for (i = 0; i < 36; ++i) {
            size_t r0 = i % 6, c0 = i / 6, k;
            b[i] = 0;
            for (k = 0; k < 6; ++k) b[i] += ad[k * 6 + r0] * s[c0 * 6 + k];
        }
        CHECK_OK(mr_fkin_body(m, b, 6, 6, q, 6, tb));
        /* NULL options are the defaults (a 5 ms budget: too short to rely on under
         * valgrind, so the solve below uses the iteration cap of `o`). */
        CHECK_OK(mr_ik_solver_new(MR_IK_FORM_BODY, m, b, 6, 6, lo, 6, hi, 6, NULL, &solver));
        mr_ik_solver_free(solver);
        CHECK_OK(mr_ik_solver_new(MR_IK_FORM_BODY, m, b, 6, 6, lo, 6, hi, 6, &o, &solver));
        CHECK_OK(mr_ik_solve(solver, tb, zero, 6, theta, 6, &r));
        CHECK(r.success);
        CHECK_OK(mr_fkin_body(m, b, 6, 6, theta, 6, fk));
        CHECK(max_abs_diff(fk, tb, 16) < 1e-5);
        mr_ik_solver_free(solver);
    }
    return finish("test_ik");
}
