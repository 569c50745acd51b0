/* The C ABI's side of make bench-aik: mr_analytic_ik_solve (every IK solution of a 6R arm,
 * the Rust solver through the C interface), contestant "capi_aik", one thread.
 *
 * Built as a downstream user builds against the installed package: only the installed
 * header and static library (pkg-config modern_robotics_capi, libmodern_robotics_capi.a),
 * a plain C compiler, no LTO across the boundary (mk/ik.mk, bench-aik's build rule).
 *
 *   bench_aik_capi --worker QUERIES     bench/ik/driver.py's protocol:
 *     info                              -> info key=value ...
 *     list                              -> contestants capi_aik
 *     run CONTESTANT FIRST COUNT OUT    -> ok CPU_NS WALL_NS SOLUTIONS
 *     quit
 *
 * The clock (CLOCK_THREAD_CPUTIME_ID; CLOCK_MONOTONIC for the wall time) runs around the loop
 * of calls alone; each pose's solutions go into its own preallocated 8×6 block, then one
 * "time_us count θ(1) … θ(count)" line per pose is appended to OUT ("-": discarded), time_us
 * the chunk's mean. The poses are bench/aik/make_poses.py's (bench/ik/make_targets.py's
 * format); matrices are passed column-major, as the C ABI takes them.
 */
#define _POSIX_C_SOURCE 200809L
#include <modern_robotics.h>

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_SOLUTIONS 8
#ifdef __VERSION__
#define CC_VERSION __VERSION__
#else
#define CC_VERSION "unknown"
#endif

typedef struct {
  size_t n, count;
  double lower[6], upper[6], guess[6];
  double m[16];      /* column-major */
  double screws[36]; /* column-major 6×n */
  double *targets;   /* count × 16, each column-major */
} queries;

static int read_doubles(FILE *f, double *out, size_t k) {
  for (size_t i = 0; i < k; ++i)
    if (fscanf(f, "%lf", &out[i]) != 1) return 0;
  return 1;
}

static const char *read_queries(const char *path, queries *q) {
  static char why[512];
  FILE *f = fopen(path, "r");
  if (!f) {
    snprintf(why, sizeof why, "%s: cannot open", path);
    return why;
  }
  double row[16], s[36], th[6];
  if (fscanf(f, "%zu %zu", &q->n, &q->count) != 2 || q->n != 6) {
    fclose(f);
    snprintf(why, sizeof why, "%s: not a 6-joint query file", path);
    return why;
  }
  if (!read_doubles(f, q->lower, 6) || !read_doubles(f, q->upper, 6) ||
      !read_doubles(f, q->guess, 6) || !read_doubles(f, row, 16) || !read_doubles(f, s, 36)) {
    fclose(f);
    snprintf(why, sizeof why, "%s: truncated header", path);
    return why;
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) q->m[j * 4 + i] = row[i * 4 + j];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) q->screws[j * 6 + i] = s[i * 6 + j];
  q->targets = malloc(q->count * 16 * sizeof(double));
  if (!q->targets) {
    fclose(f);
    return "out of memory";
  }
  for (size_t k = 0; k < q->count; ++k) {
    if (!read_doubles(f, th, 6) || !read_doubles(f, row, 16)) {
      fclose(f);
      snprintf(why, sizeof why, "%s: truncated at pose %zu", path, k);
      return why;
    }
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) q->targets[k * 16 + j * 4 + i] = row[i * 4 + j];
  }
  fclose(f);
  return NULL;
}

static uint64_t clock_ns(clockid_t c) {
  struct timespec ts;
  clock_gettime(c, &ts);
  return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

int main(int argc, char **argv) {
  if (argc != 3 || strcmp(argv[1], "--worker") != 0) {
    fprintf(stderr, "usage: bench_aik_capi --worker QUERIES\n");
    return 2;
  }
  queries q;
  const char *why = read_queries(argv[2], &q);
  if (why) {
    printf("fail %s\n", why);
    return 1;
  }
  mr_analytic_ik_solver *solver = NULL;
  if (mr_analytic_ik_solver_new(MR_IK_FORM_SPACE, q.m, q.screws, 6, 6, q.lower, 6, q.upper, 6,
                                0.0, &solver) != MR_STATUS_OK) {
    printf("fail mr_analytic_ik_solver_new: %s\n", mr_last_error());
    return 1;
  }
  double *theta = malloc(q.count * MAX_SOLUTIONS * 6 * sizeof(double));
  unsigned int *flags = malloc(q.count * MAX_SOLUTIONS * sizeof(unsigned int));
  size_t *counts = malloc(q.count * sizeof(size_t));
  if (!theta || !flags || !counts) {
    printf("fail out of memory\n");
    return 1;
  }
  printf("ready\n");
  fflush(stdout);
  char line[4096], contestant[64], out[3500];
  while (fgets(line, sizeof line, stdin)) {
    size_t first, count;
    if (strncmp(line, "quit", 4) == 0) break;
    if (strncmp(line, "info", 4) == 0) {
      printf("info family=c contestants=capi_aik clock=CLOCK_THREAD_CPUTIME_ID queries=%zu "
             "cc=%s\n", q.count, CC_VERSION);
    } else if (strncmp(line, "list", 4) == 0) {
      printf("contestants capi_aik\n");
    } else if (sscanf(line, "run %63s %zu %zu %3499s", contestant, &first, &count, out) == 4) {
      if (strcmp(contestant, "capi_aik") != 0) {
        printf("err unknown contestant '%s'\n", contestant);
      } else if (first > q.count || count > q.count - first) {
        printf("err poses %zu..%zu+%zu outside the %zu poses\n", first, first, count, q.count);
      } else {
        int failed = 0;
        const uint64_t w0 = clock_ns(CLOCK_MONOTONIC), c0 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
        for (size_t k = first; k < first + count; ++k) {
          if (mr_analytic_ik_solve(solver, &q.targets[k * 16], NULL, 0, false,
                                   &theta[k * MAX_SOLUTIONS * 6], &flags[k * MAX_SOLUTIONS],
                                   MAX_SOLUTIONS, &counts[k]) != MR_STATUS_OK)
            failed = 1;
        }
        const uint64_t c1 = clock_ns(CLOCK_THREAD_CPUTIME_ID), w1 = clock_ns(CLOCK_MONOTONIC);
        if (failed) {
          printf("err mr_analytic_ik_solve: %s\n", mr_last_error());
        } else {
          size_t total = 0;
          FILE *f = strcmp(out, "-") == 0 ? NULL : fopen(out, "a");
          for (size_t k = first; k < first + count; ++k) {
            total += counts[k];
            if (!f) continue;
            fprintf(f, "%.4f %zu", (double)(w1 - w0) / 1e3 / (double)(count ? count : 1), counts[k]);
            for (size_t s = 0; s < counts[k] * 6; ++s)
              fprintf(f, " %.17g", theta[k * MAX_SOLUTIONS * 6 + s]);
            fputc('\n', f);
          }
          if (f) fclose(f);
          printf("ok %llu %llu %zu\n", (unsigned long long)(c1 - c0),
                 (unsigned long long)(w1 - w0), total);
        }
      }
    } else {
      printf("err unknown command\n");
    }
    fflush(stdout);
  }
  mr_analytic_ik_solver_free(solver);
  free(theta);
  free(flags);
  free(counts);
  free(q.targets);
  return 0;
}
