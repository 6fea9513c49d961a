/* The solver does not care about units (issue 12): the solution scales
 * exactly with E * depth, so E and depth anywhere from 1e-300 to 1e300 give
 * the same kinematics, bit for bit, and a torque proportional to E * depth;
 * a product outside double precision, and a beam too slender for it, are
 * clear errors naming the cause. Leaf and two-flexure cross, 0-60 deg. */
#include <math.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../tap.h"

#define NPT 7

typedef struct run {
  int n;
  double z[NPT][2], dz[NPT][2], T[NPT], k[NPT];
} run;

static int on_point(const fz_path_point *pt, void *ctx) {
  run *r = ctx;
  if (r->n >= NPT)
    return -1;
  memcpy(r->z[r->n], pt->z, sizeof pt->z);
  memcpy(r->dz[r->n], pt->dz, sizeof pt->dz);
  r->T[r->n] = pt->torque;
  r->k[r->n++] = pt->dtorque;
  return 0;
}

static int solve(const fz_hinge_type *t, double E, double depth, run *r,
                 fz_error *err) {
  const fz_material mat = {E, 0.3, 1e-9};
  const fz_discretization d = {16, 5, 4, FZ_KNOTS_GRADED, 0};
  const fz_solver_options opt = {FZ_SOLVER_STATIC, 1e-10, 25, 5.0, 0.0, 0.8};
  const fz_drive drive = {0.0, 60.0, 10.0, FZ_PROFILE_RAMP};
  fz_model *m = fz_model_new(t, NULL, &mat, depth, &d, err);
  int rc = -1;
  memset(r, 0, sizeof *r);
  if (m)
    rc = fz_static_run(m, &opt, &drive, 10.0, 1, on_point, r, NULL, err);
  fz_model_free(m);
  return rc;
}

int main(void) {
  static const double cases[][2] = {
      {1e-300, 1.0}, {1e300, 1.0},    {1.0, 1e-300},     {1.0, 1e300},
      {1e-10, 2.385}, {1e30, 0.5},    {1e-150, 1e-150},  {1e150, 1e150},
      {3e-150, 2e-140}, {7e200, 1e-250}};
  static const char *const hinges[] = {"leaf", "two-flexure-cross"};
  const size_t ncase = sizeof cases / sizeof cases[0];
  fz_error err = {0};
  fz_registry *reg = fz_registry_new(&err);
  if (!reg || fz_registry_scan(reg, &err) < 0) {
    tap_plan(1);
    tap_ok(0, "registry: %s", err.msg);
    return tap_done();
  }
  tap_plan((int)(2 * (ncase + 1)) + 4);
  for (size_t h = 0; h < 2; ++h) {
    const fz_plugin_entry *e = fz_registry_find(reg, hinges[h]);
    run ref, r;
    const double Eref = 20000.0, dref = 1.0;
    if (!tap_ok(e && solve(e->type, Eref, dref, &ref, &err) == 0 &&
                    ref.n == NPT,
                "%s at E = 20000 MPa, depth 1 mm (%s)", hinges[h], err.msg)) {
      for (size_t c = 0; c < ncase; ++c)
        tap_ok(0, "skipped");
      continue;
    }
    for (size_t c = 0; c < ncase; ++c) {
      const double E = cases[c][0], depth = cases[c][1];
      const double s = (E * depth) / (Eref * dref);
      int same = 0, prop = 0;
      double worst = 0.0;
      if (solve(e->type, E, depth, &r, &err) == 0 && r.n == NPT) {
        same = memcmp(r.z, ref.z, sizeof r.z) == 0 &&
               memcmp(r.dz, ref.dz, sizeof r.dz) == 0;
        prop = 1;
        for (int i = 1; i < NPT; ++i) {
          const double eT = fabs(r.T[i] / (s * ref.T[i]) - 1.0);
          const double ek = fabs(r.k[i] / (s * ref.k[i]) - 1.0);
          worst = fmax(worst, fmax(eT, ek));
        }
        prop = worst <= 1e-14;
      }
      tap_ok(same && prop,
             "%s, E = %g MPa, depth = %g mm: kinematics bit-identical, "
             "torque and stiffness / (E depth) within %.1e of the reference "
             "(%s)",
             hinges[h], E, depth, worst, r.n == NPT ? "" : err.msg);
    }
  }
  /* Outside double precision: a clear error. */
  {
    const fz_plugin_entry *e = fz_registry_find(reg, "leaf");
    run r;
    err.msg[0] = '\0';
    tap_ok(e && solve(e->type, 1e-300, 1e-300, &r, &err) < 0,
           "E = depth = 1e-300: refused");
    tap_contains(err.msg, "E * depth", "the message names E * depth");
    err.msg[0] = '\0';
    tap_ok(e && solve(e->type, 1e300, 1e300, &r, &err) < 0 &&
               strstr(err.msg, "above"),
           "E = depth = 1e300: refused, above double precision (%s)",
           err.msg);
  }
  /* A 1e-6 mm leaf over 100 mm: slenderness beyond double precision. */
  {
    const fz_plugin_entry *e = fz_registry_find(reg, "leaf");
    const double p[2] = {100.0, 1e-6};
    const fz_material mat = {20000.0, 0.3, 1e-9};
    const fz_discretization d = {16, 5, 4, FZ_KNOTS_GRADED, 0};
    fz_model *m = e ? fz_model_new(e->type, p, &mat, 1.0, &d, &err) : NULL;
    tap_ok(!m && strstr(err.msg, "length over thickness 1e+08") &&
               strstr(err.msg, "double precision"),
           "a 1e-6 mm leaf over 100 mm: refused, naming its slenderness (%s)",
           err.msg);
    fz_model_free(m);
  }
  fz_registry_free(reg);
  return tap_done();
}
