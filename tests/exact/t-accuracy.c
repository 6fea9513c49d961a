/* Accuracy by request (issue 15): a case that asks only for an accuracy
 * gets an answer whose true error is below it, and an estimate that says
 * so honestly.
 *
 * Single beams under a pure moment have exact solutions (tests/exact.c):
 * every single-beam seed hinge and others of other geometry (a circular
 * notch with a 10 mm gap and a 0.3 mm neck, elliptical notches of ratio
 * 0.1 and 10, a leaf of t/L = 0.005) run with only `accuracy: 1e-6` and
 * `1e-9`; the torque's error relative to its largest magnitude on the path
 * and the body-2 point's relative to the hinge's length must be below the
 * accuracy, and the estimate within a factor of 10 of the true error or
 * above it. The cross hinges are compared with runs at 4x the chosen
 * control points. `estimate: true` on the paper's coarse model says how
 * far it is. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

#include "../caserun.h"
#include "../exact.h"
#include "../tap.h"

#define DEG (M_PI / 180.0)

static fz_registry *reg;

typedef case_run run;

static void run_yaml(run *r, const char *yaml) {
  case_run_yaml(r, reg, "t-accuracy.yaml", yaml);
}

#define CASE_YAML                                                              \
  "flexzoo: 1\n" PAPER_DEFAULTS ""                                                               \
  "cases:\n"                                                                   \
  "  - name: c\n"                                                              \
  "    hinge: {plugin: %s, params: {%s}}\n"                                    \
  "    discretization: {%s}\n"                                                 \
  "    output: {every: 15, quantities: [torque, reference_point]}\n"

static const struct {
  const char *plugin, *params;
  double gap; /* mm: the beam from 100 - gap/2 */
} singles[] = {
    {"leaf", "", 100.0},
    {"leaf", "thickness: 0.5", 100.0},
    {"circular", "", 100.0},
    {"circular", "gap: 10, tmin: 0.3", 10.0},
    {"elliptical", "", 100.0},
    {"elliptical", "ratio: 0.1", 100.0},
    {"elliptical", "ratio: 10", 100.0},
};

/* True errors of run r against the exact solution of its geometry. */
static void true_errors(const run *r, int h, double *et, double *ez) {
  const fz_plugin_entry *pe = fz_registry_find(reg, singles[h].plugin);
  const double A[2] = {100.0 - 0.5 * singles[h].gap, 0.0};
  *et = *ez = NAN;
  if (pe)
    fz_exact_run_errors(&r->res, &r->sc->cases[0], pe->type, A, singles[h].gap,
                        et, ez);
}

static void single_beams(void) {
  static const double acc[] = {1e-6, 1e-9};
  for (size_t h = 0; h < sizeof singles / sizeof singles[0]; ++h)
    for (size_t a = 0; a < 2; ++a) {
      char yaml[1024], disc[64];
      run r;
      double et, ez;
      snprintf(disc, sizeof disc, "accuracy: %g", acc[a]);
      snprintf(yaml, sizeof yaml, CASE_YAML, singles[h].plugin,
               singles[h].params, disc);
      run_yaml(&r, yaml);
      if (!r.ok) {
        tap_ok(0, "%s {%s}, accuracy %g: ran", singles[h].plugin,
               singles[h].params, acc[a]);
        case_run_free(&r);
        continue;
      }
      true_errors(&r, (int)h, &et, &ez);
      {
        const fz_accuracy *e = &r.res.accuracy;
        const double est = fmax(e->torque_rel, e->position_rel),
                     tru = fmax(et, ez);
        tap_ok(e->reached && et <= acc[a] && ez <= acc[a],
               "%s {%s}, only accuracy %g: true error %.2e (torque), %.2e "
               "(point) at %d control points",
               singles[h].plugin, singles[h].params, acc[a], et, ez,
               e->control_points);
        tap_ok(est >= 0.1 * tru,
               "%s {%s}, accuracy %g: the estimate %.2e is not optimistic by "
               "more than 10x (true %.2e)",
               singles[h].plugin, singles[h].params, acc[a], est, tru);
      }
      case_run_free(&r);
    }
}

static void crosses(void) {
  static const char *const plugins[] = {"solid-cross", "two-flexure-cross"};
  static const double acc[] = {1e-6, 1e-9};
  for (size_t h = 0; h < 2; ++h)
    for (size_t a = 0; a < 2; ++a) {
      char yaml[1024], disc[128];
      run r, f;
      double et = 0.0, ez = 0.0, tmax = 0.0;
      int n;
      snprintf(disc, sizeof disc, "accuracy: %g", acc[a]);
      snprintf(yaml, sizeof yaml, CASE_YAML, plugins[h], "", disc);
      run_yaml(&r, yaml);
      n = r.ok ? r.res.accuracy.control_points : 0;
      snprintf(disc, sizeof disc,
               "control_points: %d, degree: 5, quadrature: 6, knots: graded",
               n % 2 ? 4 * n - 3 : 4 * n);
      snprintf(yaml, sizeof yaml, CASE_YAML, plugins[h], "", disc);
      run_yaml(&f, yaml);
      for (size_t i = 0; r.ok && f.ok && i < f.res.nsamples; ++i)
        tmax = fmax(tmax, fabs(case_run_slot(&f, i, FZ_Q_TORQUE)[0]));
      for (size_t i = 0;
           r.ok && f.ok && i < f.res.nsamples && i < r.res.nsamples; ++i) {
        et = fmax(et, fabs(case_run_slot(&r, i, FZ_Q_TORQUE)[0] -
                           case_run_slot(&f, i, FZ_Q_TORQUE)[0]) /
                          tmax);
        ez = fmax(ez, hypot(case_run_slot(&r, i, FZ_Q_REFERENCE_POINT)[0] -
                                case_run_slot(&f, i, FZ_Q_REFERENCE_POINT)[0],
                            case_run_slot(&r, i, FZ_Q_REFERENCE_POINT)[1] -
                                case_run_slot(&f, i, FZ_Q_REFERENCE_POINT)[1]) /
                          100.0);
      }
      tap_ok(r.ok && f.ok && r.res.accuracy.reached && et <= acc[a] &&
                 ez <= acc[a],
             "%s, only accuracy %g: against 4x its %d control points %.2e "
             "(torque), %.2e (point); estimated %.2e, %.2e",
             plugins[h], acc[a], n, et, ez, r.res.accuracy.torque_rel,
             r.res.accuracy.position_rel);
      case_run_free(&r);
      case_run_free(&f);
    }
}

/* estimate: true on the paper's model: how far it is, in numbers. */
static void paper_estimate(void) {
  char yaml[1024];
  run r;
  double et, ez;
  snprintf(yaml, sizeof yaml, CASE_YAML, "circular", "",
           "control_points: 6, degree: 3, quadrature: 4, knots: uniform, "
           "estimate: true");
  run_yaml(&r, yaml);
  if (!r.ok) {
    tap_ok(0, "the paper's circular hinge with estimate: true ran");
    case_run_free(&r);
    return;
  }
  true_errors(&r, 2, &et, &ez);
  tap_ok(r.res.accuracy.done && r.res.accuracy.control_points == 6 &&
             r.res.accuracy.torque_rel >= 0.1 * et &&
             r.res.accuracy.torque_rel <= 10.0 * et,
         "estimate: true on the paper's circular hinge: torque error "
         "estimated %.3g, true %.3g (point: %.3g, true %.3g)",
         r.res.accuracy.torque_rel, et, r.res.accuracy.position_rel, ez);
  case_run_free(&r);
}

/* A target below what double precision resolves: the search stops at its
 * best, says why, and the answer is as good as its estimate says. */
static void unreachable(void) {
  char yaml[1024];
  run r;
  double et, ez;
  int w;
  snprintf(yaml, sizeof yaml, CASE_YAML, "circular", "", "accuracy: 1e-12");
  run_yaml(&r, yaml);
  if (!tap_ok(r.ok, "accuracy 1e-12 on the circular hinge runs")) {
    case_run_free(&r);
    return;
  }
  true_errors(&r, 2, &et, &ez);
  for (w = 0; w < r.res.nwarnings; ++w)
    if (strstr(r.res.warnings[w], "1e-12 was not reached"))
      break;
  tap_ok(!r.res.accuracy.reached && w < r.res.nwarnings,
         "accuracy 1e-12 is not reached, and a warning says so: %s",
         w < r.res.nwarnings ? r.res.warnings[w] : "(none)");
  tap_ok(fmax(et, ez) <= 10.0 * fmax(r.res.accuracy.torque_rel,
                                     r.res.accuracy.position_rel),
         "its best answer (%d control points) is within 10x of its estimate: "
         "true %.2e, estimated %.2e",
         r.res.accuracy.control_points, fmax(et, ez),
         fmax(r.res.accuracy.torque_rel, r.res.accuracy.position_rel));
  case_run_free(&r);
}

/* estimate: true where 2n is beyond the search's limit: no estimate, said
 * so, and no number that looks like one. */
static void no_estimate(void) {
  char yaml[1024];
  run r;
  int w;
  snprintf(yaml, sizeof yaml, CASE_YAML, "leaf", "",
           "control_points: 3000, degree: 3, estimate: true");
  run_yaml(&r, yaml);
  for (w = 0; r.ok && w < r.res.nwarnings; ++w)
    if (strstr(r.res.warnings[w], "could not be made"))
      break;
  tap_ok(r.ok && !r.res.accuracy.reached && isnan(r.res.accuracy.torque_rel) &&
             isnan(r.res.accuracy.position_rel) && w < r.res.nwarnings,
         "estimate: true at 3000 control points (6000 beyond the search): no "
         "estimate, and a warning: %s",
         r.ok && w < r.res.nwarnings ? r.res.warnings[w] : "(none)");
  case_run_free(&r);
}

static void refusals(void) {
  fz_error err = {0};
  const char *y = "flexzoo: 1\ncases:\n  - name: c\n    hinge: {plugin: leaf}\n"
                  "    discretization: {control_points: 10, accuracy: 1e-6}\n";
  fz_scenario *s = fz_scenario_parse("a.yaml", y, strlen(y), &err);
  tap_ok(!s && strstr(err.msg, "a.yaml:5:42:") && strstr(err.msg, "not both"),
         "accuracy and control_points together are refused: %s", err.msg);
  fz_scenario_free(s);
}

int main(void) {
  if (!(reg = case_run_registry())) {
    tap_plan(tap_count_);
    return tap_done();
  }
  single_beams();
  crosses();
  paper_estimate();
  unreachable();
  no_estimate();
  refusals();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
