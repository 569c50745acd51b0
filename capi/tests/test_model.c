/* The reusable model handle (mr_model_*): every call agrees with the reference-shaped
 * function it replaces (those are checked against the Python reference in the other
 * tests and in the conformance suite), every status, outputs untouched on failure, and
 * the handle's lifetime (valgrind checks the free). C99. */
#include "robot3.h"

/* M of the FKinSpace docstring is not this robot's; any rigid M will do for FK. */
static const double M_CM[16] = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 6, 2, 1};
static const double TH[3] = {0.1, 0.1, 0.1};
static const double DTH[3] = {0.1, 0.2, 0.3};
static const double DDTH[3] = {2, 1.5, 1};
static const double TAU[3] = {0.5, 0.6, 0.7};

static mr_model *make_model(void) {
    mr_model *model = NULL;
    CHECK_OK(mr_model_new(M_CM, R3_SLIST, 6, 3, R3_MLIST, 4, R3_GLIST, 3, &model));
    CHECK(model != NULL);
    return model;
}

static void test_agrees_with_reference_shaped_calls(void) {
    mr_model *model = make_model();
    size_t n = 0;
    double t_a[16], t_b[16], j_a[18], j_b[18], tau_a[3], tau_b[3];
    double m_a[9], m_b[9], dd_a[3], dd_b[3];
    int round;
    if (model == NULL) return;
    CHECK_OK(mr_model_dof(model, &n));
    CHECK(n == 3);
    /* Twice: the workspace must not carry state from one call to the next. */
    for (round = 0; round < 2; ++round) {
        CHECK_OK(mr_model_fkin_space(model, TH, 3, t_a));
        CHECK_OK(mr_fkin_space(M_CM, R3_SLIST, 6, 3, TH, 3, t_b));
        CHECK_CLOSE(t_a, t_b, 16, 1e-12);

        CHECK_OK(mr_model_jacobian_space(model, TH, 3, j_a, 18));
        CHECK_OK(mr_jacobian_space(R3_SLIST, 6, 3, TH, 3, j_b, 18));
        CHECK_CLOSE(j_a, j_b, 18, 1e-12);

        CHECK_OK(mr_model_inverse_dynamics(model, TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP,
                                           tau_a, 3));
        CHECK_OK(mr_inverse_dynamics(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, tau_b, 3));
        CHECK_CLOSE(tau_a, tau_b, 3, 1e-10);

        CHECK_OK(mr_model_mass_matrix(model, TH, 3, m_a, 9));
        CHECK_OK(mr_mass_matrix(TH, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, m_b, 9));
        CHECK_CLOSE(m_a, m_b, 9, 1e-12);

        CHECK_OK(mr_model_forward_dynamics(model, TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP,
                                           dd_a, 3));
        CHECK_OK(mr_forward_dynamics(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, dd_b, 3));
        CHECK_CLOSE(dd_a, dd_b, 3, 1e-10);
    }
    mr_model_free(model);
}

static void test_statuses(void) {
    mr_model *model = NULL;
    mr_model *keep = (mr_model *)&model; /* any non-NULL value: must not be overwritten */
    double out[18];
    size_t n = 77;
    static double zero_glist[3 * 36];

    /* Construction: shapes, nulls; the out-handle is untouched on failure. */
    model = keep;
    CHECK_STATUS(mr_model_new(M_CM, R3_SLIST, 5, 3, R3_MLIST, 4, R3_GLIST, 3, &model),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK(model == keep);
    CHECK_STATUS(mr_model_new(M_CM, R3_SLIST, 6, 3, R3_MLIST, 3, R3_GLIST, 3, &model),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("Mlist");
    CHECK(model == keep);
    CHECK_STATUS(mr_model_new(NULL, R3_SLIST, 6, 3, R3_MLIST, 4, R3_GLIST, 3, &model),
                 MR_STATUS_NULL_POINTER);
    CHECK(model == keep);
    CHECK_STATUS(mr_model_new(M_CM, R3_SLIST, 6, 3, R3_MLIST, 4, R3_GLIST, 3, NULL),
                 MR_STATUS_NULL_POINTER);

    /* Calls on a null handle. */
    CHECK_STATUS(mr_model_dof(NULL, &n), MR_STATUS_NULL_POINTER);
    CHECK(n == 77);
    fill(out, 18, SENTINEL);
    CHECK_STATUS(mr_model_fkin_space(NULL, TH, 3, out), MR_STATUS_NULL_POINTER);
    CHECK_UNTOUCHED(out, 16);
    mr_model_free(NULL); /* accepted and ignored */

    model = make_model();
    if (model == NULL) return;
    /* Wrong joint-vector length, small buffer: nothing written. */
    fill(out, 18, SENTINEL);
    CHECK_STATUS(mr_model_fkin_space(model, TH, 2, out), MR_STATUS_DIMENSION_MISMATCH);
    CHECK_UNTOUCHED(out, 16);
    CHECK_STATUS(mr_model_jacobian_space(model, TH, 3, out, 17), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_UNTOUCHED(out, 18);
    CHECK_STATUS(mr_model_mass_matrix(model, TH, 3, out, 8), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_UNTOUCHED(out, 9);
    CHECK_STATUS(mr_model_inverse_dynamics(model, TH, 3, DTH, 2, DDTH, 3, R3_G, R3_FTIP,
                                           out, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_UNTOUCHED(out, 3);
    CHECK_STATUS(mr_model_forward_dynamics(model, TH, 3, DTH, 3, TAU, 3, NULL, R3_FTIP,
                                           out, 3),
                 MR_STATUS_NULL_POINTER);
    CHECK_UNTOUCHED(out, 3);
    /* The handle still works after failures. */
    CHECK_OK(mr_model_fkin_space(model, TH, 3, out));
    mr_model_free(model);

    /* A robot without inertia: the mass matrix is singular. */
    model = NULL;
    CHECK_OK(mr_model_new(M_CM, R3_SLIST, 6, 3, R3_MLIST, 4, zero_glist, 3, &model));
    if (model == NULL) return;
    fill(out, 18, SENTINEL);
    CHECK_STATUS(mr_model_forward_dynamics(model, TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP,
                                           out, 3),
                 MR_STATUS_SINGULAR);
    CHECK_UNTOUCHED(out, 3);
    mr_model_free(model);
}

static void test_derivatives(void) {
    mr_model *model = make_model();
    double a1[9], a2[9], a3[9], b1[9], b2[9], b3[9], ea[36], eb[18], fa[36], fb[18];
    int round;
    if (model == NULL) return;
    for (round = 0; round < 2; ++round) {
        CHECK_OK(mr_model_inverse_dynamics_derivatives(model, TH, 3, DTH, 3, DDTH, 3, R3_G,
                                                       R3_FTIP, a1, 9, a2, 9));
        CHECK_OK(mr_inverse_dynamics_derivatives(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP,
                                                 R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, b1,
                                                 9, b2, 9));
        CHECK_CLOSE(a1, b1, 9, 1e-12);
        CHECK_CLOSE(a2, b2, 9, 1e-12);
        CHECK_OK(mr_model_forward_dynamics_derivatives(model, TH, 3, DTH, 3, TAU, 3, R3_G,
                                                       R3_FTIP, a1, 9, a2, 9, a3, 9));
        CHECK_OK(mr_forward_dynamics_derivatives(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP,
                                                 R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, b1,
                                                 9, b2, 9, b3, 9));
        CHECK_CLOSE(a1, b1, 9, 1e-12);
        CHECK_CLOSE(a2, b2, 9, 1e-12);
        CHECK_CLOSE(a3, b3, 9, 1e-12);
        CHECK_OK(mr_model_euler_step_derivatives(model, TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP,
                                                 0.02, ea, 36, eb, 18));
        CHECK_OK(mr_euler_step_derivatives(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                           R3_GLIST, 3, R3_SLIST, 6, 3, 0.02, fa, 36, fb, 18));
        CHECK_CLOSE(ea, fa, 36, 1e-12);
        CHECK_CLOSE(eb, fb, 18, 1e-12);
    }
    fill(a1, 9, SENTINEL);
    CHECK_STATUS(mr_model_inverse_dynamics_derivatives(model, TH, 3, DTH, 2, DDTH, 3, R3_G,
                                                       R3_FTIP, a1, 9, a2, 9),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_STATUS(mr_model_inverse_dynamics_derivatives(model, TH, 3, DTH, 3, DDTH, 3, R3_G,
                                                       R3_FTIP, a1, 9, a1 + 8, 9),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_model_forward_dynamics_derivatives(model, TH, 3, DTH, 3, TAU, 3, R3_G,
                                                       R3_FTIP, a1, 8, a2, 9, a3, 9),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_model_euler_step_derivatives(model, TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP,
                                                 -1.0, ea, 36, eb, 18),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_UNTOUCHED(a1, 9);
    mr_model_free(model);
}

int main(void) {
    robot3_init();
    test_agrees_with_reference_shaped_calls();
    test_statuses();
    test_derivatives();
    return finish("test_model");
}
