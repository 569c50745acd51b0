/* C tests of the boundary machinery of the C ABI: the stable status numbers,
 * mr_status_str, the per-thread last-error message (mr_last_error /
 * mr_last_error_message), and huge sizes. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>

#include "test_util.h"

static void test_status_numbers(void) {
    /* Part of the ABI: docs/SPEC.md section 1. */
    CHECK(MR_STATUS_OK == 0);
    CHECK(MR_STATUS_DIMENSION_MISMATCH == 1);
    CHECK(MR_STATUS_INVALID_ARGUMENT == 2);
    CHECK(MR_STATUS_SINGULAR == 3);
    CHECK(MR_STATUS_NULL_POINTER == 4);
    CHECK(MR_STATUS_BUFFER_TOO_SMALL == 5);
    CHECK(MR_STATUS_PANIC == 6);
}

static void test_status_str(void) {
    static const char *const names[7] = {
        "MR_STATUS_OK",       "MR_STATUS_DIMENSION_MISMATCH", "MR_STATUS_INVALID_ARGUMENT",
        "MR_STATUS_SINGULAR", "MR_STATUS_NULL_POINTER",       "MR_STATUS_BUFFER_TOO_SMALL",
        "MR_STATUS_PANIC"};
    int s;
    for (s = 0; s <= 6; ++s) {
        const char *str = mr_status_str((mr_status)s);
        CHECK(str != NULL);
        CHECK(strncmp(str, names[s], strlen(names[s])) == 0);
        CHECK(str[strlen(names[s])] == ':');
    }
}

static void test_last_error(void) {
    const double v[3] = {1, 2, 3};
    double out[3];
    char buf[16];
    size_t len, full;
    /* A failure sets the message; mr_last_error/mr_status_str do not change it. */
    CHECK_STATUS(mr_normalize(v, 3, out, 1), MR_STATUS_BUFFER_TOO_SMALL);
    full = strlen(mr_last_error());
    CHECK(strcmp(mr_last_error(),
                 "Normalize: out needs room for 3 doubles but its capacity is 1") == 0);
    (void)mr_status_str(MR_STATUS_OK);
    CHECK(strlen(mr_last_error()) == full);
    /* snprintf-like copy: the full length is returned, the copy is truncated and
     * NUL-terminated. */
    CHECK(mr_last_error_message(NULL, 0) == full);
    len = mr_last_error_message(buf, sizeof buf);
    CHECK(len == full);
    CHECK(buf[sizeof buf - 1] == '\0');
    CHECK(strncmp(buf, "Normalize: out ", sizeof buf - 1) == 0);
    {
        char big[128];
        CHECK(mr_last_error_message(big, sizeof big) == full);
        CHECK(strcmp(big, mr_last_error()) == 0);
    }
    /* A success clears it. */
    CHECK_OK(mr_normalize(v, 3, out, 3));
    CHECK(strcmp(mr_last_error(), "") == 0);
    CHECK(mr_last_error_message(buf, sizeof buf) == 0);
    CHECK(buf[0] == '\0');
}

/* Each thread has its own message. */
static void *other_thread(void *arg) {
    double out[9];
    (void)arg;
    /* This thread starts with an empty message, fails with its own, ... */
    if (strcmp(mr_last_error(), "") != 0) return (void *)1;
    if (mr_rot_inv(NULL, out) != MR_STATUS_NULL_POINTER) return (void *)2;
    if (strstr(mr_last_error(), "RotInv") == NULL) return (void *)3;
    return NULL;
}

static void test_thread_local(void) {
    pthread_t t;
    void *ret = (void *)99;
    double m[16] = {0};
    CHECK_STATUS(mr_trans_inv(m, NULL), MR_STATUS_NULL_POINTER);
    CHECK_MESSAGE_HAS("TransInv");
    CHECK(pthread_create(&t, NULL, other_thread, NULL) == 0);
    CHECK(pthread_join(t, &ret) == 0);
    CHECK(ret == NULL);
    /* ... and this thread's message is unchanged. */
    CHECK_MESSAGE_HAS("TransInv: out is NULL");
}

/* Sizes far beyond memory are errors, never a crash, an abort or a panic crossing the
 * boundary: a result or an input whose byte count overflows (a trajectory of 2^61 steps)
 * is MR_STATUS_INVALID_ARGUMENT, found before anything is allocated. Nothing is written. The panic path of the boundary itself
 * (MR_STATUS_PANIC) is tested in Rust (capi/src/boundary.rs): no input of the 47 functions
 * is known to make the crate panic. */
static void test_huge_sizes(void) {
    const double a[1] = {0}, b[1] = {1};
    double out[16];
    const size_t huge = ((size_t)1) << (sizeof(size_t) * 8 - 3);
    fill(out, 16, SENTINEL);
    CHECK_STATUS(mr_joint_trajectory(a, 1, b, 1, 1.0, huge, 3, out, 16),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("JointTrajectory: the size of traj_out overflows");
    CHECK_STATUS(mr_screw_trajectory(out, out, 1.0, huge, 3, out, 16),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("ScrewTrajectory: the size of traj_out overflows");
    CHECK_UNTOUCHED(out, 16);
    CHECK_STATUS(mr_jacobian_space(a, 6, huge, a, huge, out, 16), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("JacobianSpace: the size of js_out overflows");
    CHECK_UNTOUCHED(out, 16);
    /* The library keeps working. */
    CHECK_OK(mr_joint_trajectory(a, 1, b, 1, 1.0, 2, 3, out, 2));
    CHECK(out[0] == 0.0 && out[1] == 1.0);
}

int main(void) {
    test_status_numbers();
    test_status_str();
    test_last_error();
    test_thread_local();
    test_huge_sizes();
    return finish("test_boundary");
}
