/* Distinct models may be solved in distinct threads (flexzoo.h): the five
 * seed hinges, all six quantities of the paper at 1 deg output over 0-90
 * deg, are solved once serially and then by 4 threads at once, each
 * building and solving every hinge in its own order; every torque, stiffness,
 * centrode and inflection value must be bit-identical to the serial run. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../tap.h"

#define NHINGE 5
#define NTHREAD 4
#define NPT 91

static const char *const hinges[NHINGE] = {"leaf", "circular", "elliptical",
                                           "solid-cross", "two-flexure-cross"};

typedef struct curve {
  int n;
  double v[NPT][10]; /* T, k, z, z', z'' */
} curve;

typedef struct job {
  const fz_registry *reg;
  int first; /* hinge to start with: threads interleave differently */
  curve out[NHINGE];
  int failed;
  char msg[FZ_ERROR_MAX];
} job;

static int on_point(const fz_path_point *pt, void *ctx) {
  curve *c = ctx;
  double *v;
  if (c->n >= NPT)
    return -1;
  v = c->v[c->n++];
  v[0] = pt->torque;
  v[1] = pt->dtorque;
  memcpy(v + 2, pt->z, sizeof pt->z);
  memcpy(v + 4, pt->dz, sizeof pt->dz);
  memcpy(v + 6, pt->d2z, sizeof pt->d2z);
  v[8] = pt->theta;
  v[9] = pt->residual;
  return 0;
}

static int solve(const fz_registry *reg, int h, curve *out, char *msg) {
  const fz_material mat = {20000.0, 0.45, 1.2e-9};
  const fz_discretization d = {h >= 3 ? 21 : 24, 5, 6, FZ_KNOTS_GRADED, 0};
  const fz_solver_options opt = {FZ_SOLVER_STATIC, 1e-10, 25, 5.0, 0.0, 0.8};
  const fz_drive drive = {0.0, 90.0, 10.0, FZ_PROFILE_RAMP};
  const fz_plugin_entry *e = fz_registry_find(reg, hinges[h]);
  fz_error err = {0};
  fz_model *m = e ? fz_model_new(e->type, NULL, &mat, 1.0, &d, &err) : NULL;
  int rc = -1;
  memset(out, 0, sizeof *out);
  if (m)
    rc = fz_static_run(m, &opt, &drive, 1.0, 2, on_point, out, NULL, &err);
  if (rc < 0)
    snprintf(msg, FZ_ERROR_MAX, "%.64s: %.900s", hinges[h],
             e ? err.msg : "no plugin");
  fz_model_free(m);
  return rc;
}

static void *worker(void *arg) {
  job *j = arg;
  for (int k = 0; k < NHINGE && !j->failed; ++k) {
    const int h = (j->first + k) % NHINGE;
    j->failed = solve(j->reg, h, &j->out[h], j->msg) < 0;
  }
  return NULL;
}

int main(void) {
  fz_error err = {0};
  fz_registry *reg = fz_registry_new(&err);
  static curve serial[NHINGE];
  static job jobs[NTHREAD];
  pthread_t tid[NTHREAD];
  int started = 0, ok_serial = 1;
  char msg[FZ_ERROR_MAX] = "";

  tap_plan(3 + NHINGE);
  if (!reg || fz_registry_scan(reg, &err) < 0) {
    tap_ok(0, "registry: %s", err.msg);
    return tap_done();
  }
  for (int h = 0; h < NHINGE; ++h)
    ok_serial &= solve(reg, h, &serial[h], msg) == 0 && serial[h].n == NPT;
  tap_ok(ok_serial, "the five hinges solved serially, 91 points each %s", msg);
  for (int t = 0; t < NTHREAD; ++t) {
    jobs[t].reg = reg;
    jobs[t].first = t;
    if (pthread_create(&tid[t], NULL, worker, &jobs[t]) != 0)
      break;
    ++started;
  }
  for (int t = 0; t < started; ++t)
    pthread_join(tid[t], NULL);
  tap_ok(started == NTHREAD, "%d threads started", started);
  {
    int all = 1;
    for (int t = 0; t < started; ++t)
      if (jobs[t].failed) {
        all = 0;
        tap_diag("thread %d: %s", t, jobs[t].msg);
      }
    tap_ok(all, "every thread solved all five hinges");
  }
  for (int h = 0; h < NHINGE; ++h) {
    int same = 1;
    for (int t = 0; t < started; ++t)
      same &= jobs[t].out[h].n == serial[h].n &&
              memcmp(jobs[t].out[h].v, serial[h].v, sizeof serial[h].v) == 0;
    tap_ok(same, "%s: every value of the %d threads bit-identical to serial",
           hinges[h], started);
  }
  fz_registry_free(reg);
  return tap_done();
}
