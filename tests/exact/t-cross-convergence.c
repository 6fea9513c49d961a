/* Cross hinges have no closed form: self-convergence. The torque, the
 * stiffness and the body-2 point at 30, 60 and 90 deg must settle under
 * refinement, with differences between successive levels falling at a
 * rate that shows real convergence, and the finest two levels within the
 * tolerances documented as converged. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../tap.h"

#define DEG (M_PI / 180.0)
#define NOUT 3

typedef struct sample {
  double T[NOUT], k[NOUT], z[NOUT][2];
} sample;

static int on_point(const fz_path_point *pt, void *ctx) {
  sample *s = ctx;
  const double deg = pt->theta / DEG;
  for (int i = 0; i < NOUT; ++i)
    if (fabs(deg - 30.0 * (i + 1)) < 1e-9) {
      s->T[i] = pt->torque;
      s->k[i] = pt->dtorque;
      s->z[i][0] = pt->z[0];
      s->z[i][1] = pt->z[1];
    }
  return 0;
}

static int run(const fz_hinge_type *t, int n, int p, sample *s, fz_error *err) {
  const fz_material mat = {20000.0, 0.45, 1.2e-9};
  const fz_discretization d = {n, p, p + 1, FZ_KNOTS_GRADED};
  const fz_solver_options opt = {FZ_SOLVER_STATIC, 1e-12, 25, 5.0, 0.0, 0.8};
  const fz_drive drive = {0.0, 90.0, 10.0, FZ_PROFILE_RAMP};
  fz_model *m = fz_model_new(t, NULL, &mat, 1.0, &d, err);
  int rc;
  memset(s, 0, sizeof *s);
  if (!m)
    return -1;
  rc = fz_static_run(m, &opt, &drive, 5.0, 1, on_point, s, NULL, err);
  fz_model_free(m);
  return rc;
}

/* Largest relative torque/stiffness and absolute position difference. */
static void diff(const sample *a, const sample *b, double *dT, double *dk,
                 double *dz) {
  *dT = *dk = *dz = 0.0;
  for (int i = 0; i < NOUT; ++i) {
    *dT = fmax(*dT, fabs(a->T[i] - b->T[i]) / fabs(b->T[NOUT - 1]));
    *dk = fmax(*dk, fabs(a->k[i] - b->k[i]) / fabs(b->k[i]));
    *dz = fmax(*dz, hypot(a->z[i][0] - b->z[i][0], a->z[i][1] - b->z[i][1]));
  }
}

int main(void) {
  static const char *names[] = {"solid-cross", "two-flexure-cross"};
  /* Levels: control points per beam at degree 5. */
  static const int levels[] = {24, 48, 96};
  fz_error err = {0};
  fz_registry *r = fz_registry_new(&err);
  if (!r || fz_registry_scan(r, &err) < 0) {
    tap_ok(0, "registry: %s", err.msg);
    tap_plan(tap_count_);
    return 1;
  }
  for (size_t h = 0; h < 2; ++h) {
    const fz_plugin_entry *pe = fz_registry_find(r, names[h]);
    sample s[3];
    double dT[2], dk[2], dz[2];
    int ok = 1;
    if (!tap_ok(pe != NULL, "plugin %s found", names[h]))
      continue;
    for (int l = 0; l < 3 && ok; ++l)
      ok = tap_ok(run(pe->type, levels[l], 5, &s[l], &err) == 0,
                  "%s n=%d p=5 runs 0-90 deg (%s)", names[h], levels[l],
                  err.msg);
    if (!ok)
      continue;
    diff(&s[0], &s[2], &dT[0], &dk[0], &dz[0]);
    diff(&s[1], &s[2], &dT[1], &dk[1], &dz[1]);
    tap_diag("%s: T(90) = %.12g N mm, k(90) = %.12g N mm/rad", names[h],
             s[2].T[2], s[2].k[2]);
    tap_diag("%s: n=%d vs %d: torque %.2e, stiffness %.2e, point %.2e mm",
             names[h], levels[0], levels[2], dT[0], dk[0], dz[0]);
    tap_diag("%s: n=%d vs %d: torque %.2e, stiffness %.2e, point %.2e mm",
             names[h], levels[1], levels[2], dT[1], dk[1], dz[1]);
    /* Below ROUNDOFF (1e-10 of the torque, 1e-10 mm on a 100 mm hinge)
     * the differences are the solver's round-off, which does not fall. */
    tap_ok((dT[1] < 0.1 * dT[0] || dT[1] < 1e-10) &&
               (dz[1] < 0.1 * dz[0] || dz[1] < 1e-10),
           "%s: differences fall by more than 10x per doubling of n, or are "
           "round-off (torque %.2e -> %.2e, point %.2e -> %.2e mm)",
           names[h], dT[0], dT[1], dz[0], dz[1]);
    tap_ok(dT[1] <= 1e-8, "%s: torque settled to 1e-8 (%.2e)", names[h], dT[1]);
    tap_ok(dk[1] <= 1e-7, "%s: stiffness settled to 1e-7 (%.2e)", names[h],
           dk[1]);
    tap_ok(dz[1] <= 1e-7, "%s: body-2 point settled to 1e-7 mm (%.2e)",
           names[h], dz[1]);
  }
  fz_registry_free(r);
  tap_plan(tap_count_);
  return tap_done();
}
