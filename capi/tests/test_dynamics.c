/* C tests of the Chapter 8 functions of the C ABI. Expected values: the reference's
 * docstring examples; for the two trajectory functions, whose docstrings print no numbers,
 * values computed by the reference (reference_values.h, from gen_reference.py). */
#include <string.h>

#include "reference_values.h"
#include "robot3.h"

static const double TH[3] = {0.1, 0.1, 0.1};
static const double DTH[3] = {0.1, 0.2, 0.3};
static const double DDTH[3] = {2, 1.5, 1};

static void test_inverse_dynamics(void) {
    const double want[3] = {74.69616155, -33.06766016, -3.23057314};
    double out[3];
    CHECK_OK(mr_inverse_dynamics(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 4, R3_GLIST,
                                 3, R3_SLIST, 6, 3, out, 3));
    CHECK_CLOSE(out, want, 3, 1e-6);
    fill(out, 3, SENTINEL);
    /* Mlist must hold n+1 frames. */
    CHECK_STATUS(mr_inverse_dynamics(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 3,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, out, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("InverseDynamics");
    CHECK_MESSAGE_HAS("Mlist");
    CHECK_STATUS(mr_inverse_dynamics(TH, 3, DTH, 2, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, out, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("dthetalist");
    CHECK_STATUS(mr_inverse_dynamics(TH, 3, DTH, 3, DDTH, 3, NULL, R3_FTIP, R3_MLIST, 4,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, out, 3),
                 MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("InverseDynamics: g is NULL");
    CHECK_STATUS(mr_inverse_dynamics(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, out, 2),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_UNTOUCHED(out, 3);
}

static void test_mass_matrix(void) {
    const double want_rm[9] = {2.25433380e+01,  -3.07146754e-01, -7.18426391e-03,
                               -3.07146754e-01, 1.96850717e+00,  4.32157368e-01,
                               -7.18426391e-03, 4.32157368e-01,  1.91630858e-01};
    double want[9], out[9];
    cm(3, 3, want_rm, want);
    CHECK_OK(mr_mass_matrix(TH, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, out, 9));
    CHECK_CLOSE(out, want, 9, 1e-6);
    fill(out, 9, SENTINEL);
    CHECK_STATUS(mr_mass_matrix(TH, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, out, 8),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_mass_matrix(TH, 3, R3_MLIST, 4, R3_GLIST, 2, R3_SLIST, 6, 3, out, 9),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("Glist");
    CHECK_STATUS(mr_mass_matrix(TH, 3, R3_MLIST, 4, NULL, 3, R3_SLIST, 6, 3, out, 9),
                 MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("MassMatrix: Glist is NULL but refers to 108 values");
    CHECK_UNTOUCHED(out, 9);
}

static void test_force_terms(void) {
    const double want_c[3] = {0.26453118, -0.05505157, -0.00689132};
    const double want_g[3] = {28.40331262, -37.64094817, -5.4415892};
    const double want_f[3] = {1.40954608, 1.85771497, 1.392409};
    double out[3];
    CHECK_OK(mr_vel_quadratic_forces(TH, 3, DTH, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3,
                                     out, 3));
    CHECK_CLOSE(out, want_c, 3, 1e-6);
    CHECK_OK(mr_gravity_forces(TH, 3, R3_G, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, out, 3));
    CHECK_CLOSE(out, want_g, 3, 1e-6);
    CHECK_OK(mr_end_effector_forces(TH, 3, R3_FTIP, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3,
                                    out, 3));
    CHECK_CLOSE(out, want_f, 3, 1e-6);
    fill(out, 3, SENTINEL);
    CHECK_STATUS(mr_vel_quadratic_forces(TH, 3, DTH, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 5,
                                         3, out, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("VelQuadraticForces");
    CHECK_STATUS(mr_gravity_forces(TH, 3, R3_G, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, NULL,
                                   3),
                 MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_end_effector_forces(TH, 3, NULL, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3,
                                        out, 3),
                 MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("EndEffectorForces: Ftip is NULL");
    CHECK_UNTOUCHED(out, 3);
}

static void test_forward_dynamics(void) {
    const double tau[3] = {0.5, 0.6, 0.7};
    const double want[3] = {-0.97392907, 25.58466784, -32.91499212};
    double zero_glist[3 * 36];
    double out[3];
    CHECK_OK(mr_forward_dynamics(TH, 3, DTH, 3, tau, 3, R3_G, R3_FTIP, R3_MLIST, 4, R3_GLIST, 3,
                                 R3_SLIST, 6, 3, out, 3));
    CHECK_CLOSE(out, want, 3, 1e-6);
    /* A zero Glist: the mass matrix is singular. */
    memset(zero_glist, 0, sizeof zero_glist);
    fill(out, 3, SENTINEL);
    CHECK_STATUS(mr_forward_dynamics(TH, 3, DTH, 3, tau, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                     zero_glist, 3, R3_SLIST, 6, 3, out, 3),
                 MR_STATUS_SINGULAR);
    CHECK_UNTOUCHED(out, 3);
    CHECK_MESSAGE_HAS("ForwardDynamics");
    CHECK_STATUS(mr_forward_dynamics(TH, 3, DTH, 3, tau, 1, R3_G, R3_FTIP, R3_MLIST, 4, R3_GLIST,
                                     3, R3_SLIST, 6, 3, out, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("taulist");
    CHECK_UNTOUCHED(out, 3);
    /* NaN propagates, no error. */
    {
        const double nan_tau[3] = {NAN, 0.6, 0.7};
        CHECK_OK(mr_forward_dynamics(TH, 3, DTH, 3, nan_tau, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                     R3_GLIST, 3, R3_SLIST, 6, 3, out, 3));
        CHECK(isnan(out[0]));
    }
}

static void test_euler_step(void) {
    const double want1[3] = {0.11, 0.12, 0.13};
    const double want2[3] = {0.3, 0.35, 0.4};
    double a[3], b[3];
    CHECK_OK(mr_euler_step(TH, 3, DTH, 3, DDTH, 3, 0.1, a, 3, b, 3));
    CHECK_CLOSE(a, want1, 3, 1e-12);
    CHECK_CLOSE(b, want2, 3, 1e-12);
    fill(a, 3, SENTINEL);
    fill(b, 3, SENTINEL);
    CHECK_STATUS(mr_euler_step(TH, 3, DTH, 3, DDTH, 3, 0.0, a, 3, b, 3),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("EulerStep");
    CHECK_MESSAGE_HAS("dt");
    CHECK_STATUS(mr_euler_step(TH, 3, DTH, 3, DDTH, 3, NAN, a, 3, b, 3),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_euler_step(TH, 3, DTH, 3, DDTH, 2, 0.1, a, 3, b, 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    /* The second output too small: the first is not written either. */
    CHECK_STATUS(mr_euler_step(TH, 3, DTH, 3, DDTH, 3, 0.1, a, 3, b, 2),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_MESSAGE_HAS("dthetalist_out");
    CHECK_STATUS(mr_euler_step(TH, 3, DTH, 3, DDTH, 3, 0.1, a, 3, NULL, 3),
                 MR_STATUS_NULL_POINTER);
    CHECK_UNTOUCHED(a, 3);
    CHECK_UNTOUCHED(b, 3);
}

static void test_inverse_dynamics_trajectory(void) {
    double ftip[IDT_N * 6];
    double out[IDT_N * 3];
    fill(ftip, IDT_N * 6, 1.0);
    CHECK_OK(mr_inverse_dynamics_trajectory(idt_thetamat, IDT_N, 3, idt_dthetamat, IDT_N, 3,
                                            idt_ddthetamat, IDT_N, 3, R3_G, ftip, IDT_N, 6,
                                            R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, out,
                                            IDT_N * 3));
    CHECK_CLOSE(out, idt_taumat, IDT_N * 3, 1e-6);
    /* N = 0 rows is allowed: nothing to write. */
    CHECK_OK(mr_inverse_dynamics_trajectory(NULL, 0, 3, NULL, 0, 3, NULL, 0, 3, R3_G, NULL, 0,
                                            6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, NULL,
                                            0));
    fill(out, IDT_N * 3, SENTINEL);
    CHECK_STATUS(mr_inverse_dynamics_trajectory(idt_thetamat, IDT_N, 3, idt_dthetamat,
                                                IDT_N - 1, 3, idt_ddthetamat, IDT_N, 3, R3_G,
                                                ftip, IDT_N, 6, R3_MLIST, 4, R3_GLIST, 3,
                                                R3_SLIST, 6, 3, out, IDT_N * 3),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("InverseDynamicsTrajectory");
    CHECK_STATUS(mr_inverse_dynamics_trajectory(idt_thetamat, IDT_N, 3, idt_dthetamat, IDT_N,
                                                3, idt_ddthetamat, IDT_N, 3, R3_G, ftip, IDT_N,
                                                6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3,
                                                out, IDT_N * 3 - 1),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_UNTOUCHED(out, IDT_N * 3);
}

static void test_forward_dynamics_trajectory(void) {
    double ftip[FDT_N * 6];
    double th[FDT_N * 3], dth[FDT_N * 3];
    double zero_glist[3 * 36];
    fill(ftip, FDT_N * 6, 1.0);
    CHECK_OK(mr_forward_dynamics_trajectory(TH, 3, DTH, 3, fdt_taumat, FDT_N, 3, R3_G, ftip,
                                            FDT_N, 6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3,
                                            0.1, 8, th, FDT_N * 3, dth, FDT_N * 3));
    CHECK_CLOSE(th, fdt_thetamat, FDT_N * 3, 1e-6);
    CHECK_CLOSE(dth, fdt_dthetamat, FDT_N * 3, 1e-6);
    fill(th, FDT_N * 3, SENTINEL);
    fill(dth, FDT_N * 3, SENTINEL);
    CHECK_STATUS(mr_forward_dynamics_trajectory(TH, 3, DTH, 3, fdt_taumat, FDT_N, 3, R3_G, ftip,
                                                FDT_N, 6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6,
                                                3, 0.1, 0, th, FDT_N * 3, dth, FDT_N * 3),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("ForwardDynamicsTrajectory");
    CHECK_MESSAGE_HAS("intRes");
    CHECK_STATUS(mr_forward_dynamics_trajectory(TH, 3, DTH, 3, fdt_taumat, FDT_N, 3, R3_G, ftip,
                                                FDT_N, 6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6,
                                                3, -0.1, 8, th, FDT_N * 3, dth, FDT_N * 3),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(mr_forward_dynamics_trajectory(TH, 3, DTH, 3, NULL, 0, 3, R3_G, NULL, 0, 6,
                                                R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, 0.1,
                                                8, th, FDT_N * 3, dth, FDT_N * 3),
                 MR_STATUS_INVALID_ARGUMENT);
    memset(zero_glist, 0, sizeof zero_glist);
    CHECK_STATUS(mr_forward_dynamics_trajectory(TH, 3, DTH, 3, fdt_taumat, FDT_N, 3, R3_G, ftip,
                                                FDT_N, 6, R3_MLIST, 4, zero_glist, 3, R3_SLIST,
                                                6, 3, 0.1, 8, th, FDT_N * 3, dth, FDT_N * 3),
                 MR_STATUS_SINGULAR);
    CHECK_STATUS(mr_forward_dynamics_trajectory(TH, 3, DTH, 3, fdt_taumat, FDT_N, 3, R3_G, ftip,
                                                FDT_N, 6, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6,
                                                3, 0.1, 8, th, FDT_N * 3, dth, FDT_N * 3 - 1),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_UNTOUCHED(th, FDT_N * 3);
    CHECK_UNTOUCHED(dth, FDT_N * 3);
}

/* Central difference of mr_inverse_dynamics (which = 0: in theta, 1: in dtheta) column k. */
static void id_central(int which, size_t k, double *col) {
    double th[3], dth[3], tp[3], tm[3];
    const double h = 1e-6;
    memcpy(th, TH, sizeof th);
    memcpy(dth, DTH, sizeof dth);
    double *x = which == 0 ? th : dth;
    const double x0 = x[k];
    x[k] = x0 + h;
    CHECK_OK(mr_inverse_dynamics(th, 3, dth, 3, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 4, R3_GLIST,
                                 3, R3_SLIST, 6, 3, tp, 3));
    x[k] = x0 - h;
    CHECK_OK(mr_inverse_dynamics(th, 3, dth, 3, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 4, R3_GLIST,
                                 3, R3_SLIST, 6, 3, tm, 3));
    for (size_t i = 0; i < 3; ++i) col[i] = (tp[i] - tm[i]) / (2 * h);
}

static void test_dynamics_derivatives(void) {
    double dq[9], dqd[9], want[9];
    CHECK_OK(mr_inverse_dynamics_derivatives(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                             R3_GLIST, 3, R3_SLIST, 6, 3, dq, 9, dqd, 9));
    for (size_t k = 0; k < 3; ++k) id_central(0, k, want + 3 * k);
    CHECK_CLOSE(dq, want, 9, 1e-6);
    for (size_t k = 0; k < 3; ++k) id_central(1, k, want + 3 * k);
    CHECK_CLOSE(dqd, want, 9, 1e-6);
    /* Errors: shapes, capacities, overlapping outputs; nothing written. */
    fill(dq, 9, SENTINEL);
    fill(dqd, 9, SENTINEL);
    CHECK_STATUS(mr_inverse_dynamics_derivatives(TH, 3, DTH, 2, DDTH, 3, R3_G, R3_FTIP,
                                                 R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, dq,
                                                 9, dqd, 9),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("InverseDynamicsDerivatives: dthetalist has 2 entries but Slist has 3");
    CHECK_STATUS(mr_inverse_dynamics_derivatives(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP,
                                                 R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, dq,
                                                 9, dqd, 8),
                 MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_inverse_dynamics_derivatives(TH, 3, DTH, 3, DDTH, 3, R3_G, R3_FTIP,
                                                 R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, dq,
                                                 9, dq + 4, 9),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_UNTOUCHED(dq, 9);
    CHECK_UNTOUCHED(dqd, 9);

    /* ForwardDynamicsDerivatives: dtau of FD is M^-1, and the theta derivative is
     * -M^-1 times the ID derivative at the accelerations FD gives. */
    const double TAU[3] = {0.5, 0.6, 0.7};
    double fq[9], fqd[9], minv[9], m[9], qdd[3], iq[9], iqd[9];
    CHECK_OK(mr_forward_dynamics_derivatives(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                             R3_GLIST, 3, R3_SLIST, 6, 3, fq, 9, fqd, 9, minv,
                                             9));
    CHECK_OK(mr_mass_matrix(TH, 3, R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, m, 9));
    CHECK_OK(mr_forward_dynamics(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP, R3_MLIST, 4, R3_GLIST,
                                 3, R3_SLIST, 6, 3, qdd, 3));
    CHECK_OK(mr_inverse_dynamics_derivatives(TH, 3, DTH, 3, qdd, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                             R3_GLIST, 3, R3_SLIST, 6, 3, iq, 9, iqd, 9));
    double eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, prod[9], nq[9];
    for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < 3; ++j) {
            double s = 0, t = 0;
            for (size_t k = 0; k < 3; ++k) {
                s += minv[i + 3 * k] * m[k + 3 * j];
                t -= minv[i + 3 * k] * iq[k + 3 * j];
            }
            prod[i + 3 * j] = s;
            nq[i + 3 * j] = t;
        }
    CHECK_CLOSE(prod, eye, 9, 1e-10);
    CHECK_CLOSE(fq, nq, 9, 1e-9);
    CHECK_STATUS(mr_forward_dynamics_derivatives(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP,
                                                 R3_MLIST, 4, R3_GLIST, 3, R3_SLIST, 6, 3, fq,
                                                 9, fqd, 9, fq, 9),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("overlap");

    /* EulerStepDerivatives: the blocks, and dt <= 0. */
    double a[36], b[18];
    CHECK_OK(mr_euler_step_derivatives(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                       R3_GLIST, 3, R3_SLIST, 6, 3, 0.01, a, 36, b, 18));
    CHECK(a[0] == 1.0 && a[6 * 3] == 0.01 && a[3 + 6 * 0] == 0.01 * fq[0]);
    CHECK(b[0] == 0.0 && b[3] == 0.01 * minv[0]);
    CHECK_STATUS(mr_euler_step_derivatives(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP, R3_MLIST, 4,
                                           R3_GLIST, 3, R3_SLIST, 6, 3, 0.0, a, 36, b, 18),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("EulerStepDerivatives: dt");
    /* A singular inertia is ForwardDynamics's error. */
    double gl[108];
    memcpy(gl, R3_GLIST, sizeof gl);
    memset(gl + 72, 0, 36 * sizeof(double));
    CHECK_STATUS(mr_forward_dynamics_derivatives(TH, 3, DTH, 3, TAU, 3, R3_G, R3_FTIP,
                                                 R3_MLIST, 4, gl, 3, R3_SLIST, 6, 3, fq, 9,
                                                 fqd, 9, minv, 9),
                 MR_STATUS_SINGULAR);

    /* JacobianSpaceDot against a central difference of JacobianSpace along dtheta. */
    double jd[18], jp[18], jm[18], tp[3], tm[3], jwant[18];
    const double h = 1e-6;
    for (size_t i = 0; i < 3; ++i) {
        tp[i] = TH[i] + h * DTH[i];
        tm[i] = TH[i] - h * DTH[i];
    }
    CHECK_OK(mr_jacobian_space_dot(R3_SLIST, 6, 3, TH, 3, DTH, 3, jd, 18));
    CHECK_OK(mr_jacobian_space(R3_SLIST, 6, 3, tp, 3, jp, 18));
    CHECK_OK(mr_jacobian_space(R3_SLIST, 6, 3, tm, 3, jm, 18));
    for (size_t i = 0; i < 18; ++i) jwant[i] = (jp[i] - jm[i]) / (2 * h);
    CHECK_CLOSE(jd, jwant, 18, 1e-7);
    CHECK_OK(mr_jacobian_body_dot(R3_SLIST, 6, 3, TH, 3, DTH, 3, jd, 18));
    CHECK_OK(mr_jacobian_body(R3_SLIST, 6, 3, tp, 3, jp, 18));
    CHECK_OK(mr_jacobian_body(R3_SLIST, 6, 3, tm, 3, jm, 18));
    for (size_t i = 0; i < 18; ++i) jwant[i] = (jp[i] - jm[i]) / (2 * h);
    CHECK_CLOSE(jd, jwant, 18, 1e-7);
    CHECK_STATUS(mr_jacobian_space_dot(R3_SLIST, 6, 3, TH, 3, DTH, 2, jd, 18),
                 MR_STATUS_DIMENSION_MISMATCH);
    CHECK_MESSAGE_HAS("JacobianSpaceDot: dthetalist has 2 entries but Slist has 3 columns");
    CHECK_STATUS(mr_jacobian_body_dot(R3_SLIST, 6, 3, TH, 3, DTH, 3, jd, 17),
                 MR_STATUS_BUFFER_TOO_SMALL);
}

int main(void) {
    robot3_init();
    test_inverse_dynamics();
    test_mass_matrix();
    test_force_terms();
    test_forward_dynamics();
    test_euler_step();
    test_inverse_dynamics_trajectory();
    test_forward_dynamics_trajectory();
    test_dynamics_derivatives();
    return finish("test_dynamics");
}
