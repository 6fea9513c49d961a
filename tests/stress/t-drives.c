/* Drives that start away from the reference, run backwards, or cross
 * theta = 0, on the shipped hinges: each must run with at most a couple of
 * rejected steps, and its torque must match, angle by angle, a run that
 * walks from 0 in one direction (the equilibrium path does not depend on
 * how it is walked). Found by review of the polynomial predictor: a
 * reversed drive gave the extrapolation the same angle twice (division by
 * zero), and the cross hinges could not converge where the drive crossed 0
 * (multipliers vanish there, their round-off stood above the tolerance). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../tap.h"

#define REF_EVERY 0.05 /* deg: every angle of the cases is a multiple */
#define NMAX 4096

static const fz_material mat = {20000.0, 0.45, 1.2e-9};

typedef struct curve {
  int n;
  double theta[NMAX], torque[NMAX]; /* deg, N mm */
} curve;

static int on_point(const fz_path_point *pt, void *ctx) {
  curve *c = ctx;
  if (c->n >= NMAX)
    return -1;
  c->theta[c->n] = pt->theta * (180.0 / M_PI);
  c->torque[c->n] = pt->torque;
  c->n++;
  return 0;
}

static int walk(const fz_hinge_type *t, const fz_discretization *d, double from,
                double to, double every, double max_step, curve *c,
                fz_solver_stats *st, fz_error *err) {
  const fz_solver_options opt = {FZ_SOLVER_STATIC, 1e-10, 25,
                                 max_step,         0.0,   0.8};
  const fz_drive drive = {from, to, 10.0, FZ_PROFILE_RAMP};
  fz_model *m = fz_model_new(t, NULL, &mat, 1.0, d, err);
  int rc;
  c->n = 0;
  if (!m)
    return -1;
  rc = fz_static_run(m, &opt, &drive, every, 0, on_point, c, st, err);
  fz_model_free(m);
  return rc;
}

typedef struct drive_case {
  const char *plugin;
  fz_discretization disc;
  double from, to, every, max_step; /* deg */
} drive_case;

int main(void) {
  static curve ref_pos, ref_neg, run;
  const fz_discretization paper = {6, 3, 4, FZ_KNOTS_UNIFORM};
  const fz_discretization circ = {56, 5, 6, FZ_KNOTS_GRADED};
  const fz_discretization solid = {41, 5, 4, FZ_KNOTS_GRADED};
  const fz_discretization twofl = {20, 5, 4, FZ_KNOTS_GRADED};
  const drive_case cases[] = {
      {"circular", paper, 45.0, 0.0, 5.0, 5.0},
      {"circular", paper, 4.0, 0.0, 1.0, 1.0},
      {"circular", circ, 30.0, 0.0, 1.0, 1.0},
      {"solid-cross", solid, -45.0, 45.0, 1.0, 5.0},
      {"solid-cross", solid, 90.0, 0.0, 1.0, 5.0},
      {"solid-cross", solid, 10.0, 0.0, 0.1, 5.0},
      {"solid-cross", solid, 5.0, -5.0, 0.5, 5.0},
      {"two-flexure-cross", twofl, -20.0, 20.0, 0.5, 5.0},
      {"two-flexure-cross", twofl, 30.0, 0.0, 0.05, 0.5},
  };
  const size_t ncases = sizeof cases / sizeof cases[0];
  fz_error err = {0};
  fz_registry *reg = fz_registry_new(&err);

  if (!reg || fz_registry_scan(reg, &err) < 0) {
    tap_ok(0, "plugin registry: %s", err.msg);
    tap_plan(tap_count_);
    return 1;
  }
  for (size_t k = 0; k < ncases; ++k) {
    const drive_case *dc = &cases[k];
    const fz_plugin_entry *pe = fz_registry_find(reg, dc->plugin);
    fz_solver_stats st;
    double worst = 0.0, tmax = 0.0;
    int rc, matched = 0;
    if (!pe) {
      tap_ok(0, "plugin %s found", dc->plugin);
      continue;
    }
    /* References from 0, both ways as far as the case goes. */
    ref_pos.n = ref_neg.n = 0;
    rc = (fmax(dc->from, dc->to) > 0.0 &&
          walk(pe->type, &dc->disc, 0.0, fmax(dc->from, dc->to), REF_EVERY, 5.0,
               &ref_pos, NULL, &err) < 0) ||
         (fmin(dc->from, dc->to) < 0.0 &&
          walk(pe->type, &dc->disc, 0.0, fmin(dc->from, dc->to), REF_EVERY, 5.0,
               &ref_neg, NULL, &err) < 0);
    rc = rc || walk(pe->type, &dc->disc, dc->from, dc->to, dc->every,
                    dc->max_step, &run, &st, &err) < 0;
    if (rc) {
      tap_ok(0, "%s %g -> %g deg every %g: %s", dc->plugin, dc->from, dc->to,
             dc->every, err.msg);
      continue;
    }
    for (int i = 0; i < run.n; ++i) {
      const curve *r = run.theta[i] >= 0.0 ? &ref_pos : &ref_neg;
      const long j = lround(fabs(run.theta[i]) / REF_EVERY);
      if (j < r->n && fabs(fabs(r->theta[j]) - fabs(run.theta[i])) < 1e-9) {
        worst = fmax(worst, fabs(run.torque[i] - r->torque[j]));
        ++matched;
      }
      tmax = fmax(tmax, fabs(run.torque[i]));
    }
    tap_ok(matched == run.n &&
               run.n == 1 + (int)lround(fabs(dc->to - dc->from) / dc->every) &&
               worst <= 1e-8 * tmax && st.rejected <= 2,
           "%s %g -> %g deg every %g (max step %g): %d rows, %ld rejected "
           "steps, %ld factorisations, torque within %.2e of the walk from 0",
           dc->plugin, dc->from, dc->to, dc->every, dc->max_step, run.n,
           st.rejected, st.factorizations, tmax > 0.0 ? worst / tmax : worst);
  }
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_failed_ ? 1 : 0;
}
