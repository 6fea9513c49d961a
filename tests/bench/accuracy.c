/* Accuracy by request, measured (issue 15): does the error estimate track
 * the true error, and what does choosing the discretisation automatically
 * cost against the best hand-picked fixed settings?
 *
 *   bench-accuracy [--quick]
 *
 * Writes Markdown to stdout: (1) for the single-beam hinges, whose
 * pure-moment solution is exact (tests/exact.c), the estimate of fixed
 * discretisations (`estimate: true`) and of `accuracy: 1e-3 ... 1e-9` runs
 * against the true error; (2) for every hinge, the CPU time of `accuracy:
 * 1e-6` against the cheapest fixed settings (degree 3-6, uniform or graded
 * knots, control points from a ladder) that reach 1e-6, and those that
 * reach the error the automatic run reached. The crosses' true error is
 * taken against a fixed run at 321 control points, degree 5. Rows: 0-90 deg
 * every 1 deg, torque and body-2 point; times are the median of 5
 * fz_case_run calls (model, search and answer), CPU of the process. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

#include "../exact.h"

static fz_registry *reg;

typedef struct hinge {
  const char *label, *plugin, *params;
  double gap; /* mm; 0: a cross (no exact solution) */
} hinge;

static const hinge hinges[] = {
    {"leaf", "leaf", "", 100.0},
    {"leaf t/L = 0.005", "leaf", "thickness: 0.5", 100.0},
    {"circular", "circular", "", 100.0},
    {"circular, 10 mm gap, 0.3 mm neck", "circular", "gap: 10, tmin: 0.3",
     10.0},
    {"elliptical", "elliptical", "", 100.0},
    {"elliptical, ratio 0.1", "elliptical", "ratio: 0.1", 100.0},
    {"elliptical, ratio 10", "elliptical", "ratio: 10", 100.0},
    {"solid cross", "solid-cross", "", 0.0},
    {"two-flexure cross", "two-flexure-cross", "", 0.0},
};
#define NH (sizeof hinges / sizeof hinges[0])

typedef struct run {
  fz_scenario *sc;
  fz_run_result res;
  int ok;
  double cpu_ms;
} run;

static double cpu_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Run hinge h at discretisation @p disc (YAML flow content), timed over
 * @p reps runs (the last one's result kept). */
static void run_case(run *r, const hinge *h, const char *disc, int reps) {
  char yaml[1024];
  fz_error err = {0};
  double t[16];
  memset(r, 0, sizeof *r);
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\ncases:\n  - name: c\n"
           "    hinge: {plugin: %s, params: {%s}}\n"
           "    discretization: {%s}\n"
           "    output: {every: 1, quantities: [torque, reference_point]}\n",
           h->plugin, h->params, disc);
  r->sc = fz_scenario_parse("bench.yaml", yaml, strlen(yaml), &err);
  if (!r->sc) {
    fprintf(stderr, "bench-accuracy: %s\n", err.msg);
    return;
  }
  for (int k = 0; k < reps; ++k) {
    fz_run_result_clear(&r->res);
    memset(&r->res, 0, sizeof r->res);
    t[k] = cpu_now();
    r->ok =
        fz_case_run(&r->sc->cases[0], reg, "bench.yaml", &r->res, &err) == 0;
    t[k] = 1e3 * (cpu_now() - t[k]);
    if (!r->ok) {
      fprintf(stderr, "bench-accuracy: %s {%s}: %s\n", h->label, disc, err.msg);
      return;
    }
  }
  qsort(t, reps, sizeof *t, cmp_double);
  r->cpu_ms = t[reps / 2];
}

static void run_free(run *r) {
  fz_run_result_clear(&r->res);
  fz_scenario_free(r->sc);
}

static const double *slot(const run *r, size_t i, unsigned q) {
  return r->res.samples[i].v + fz_quantity_slot(fz_quantity_by_bit(q));
}

/* The crosses' references, built once. */
static run refs[NH];

/* True error of r (the larger of torque and point) for hinge h. */
static double true_error(const run *r, size_t h) {
  double et = NAN, ez = NAN;
  if (!r->ok)
    return NAN;
  if (hinges[h].gap > 0.0) {
    const double A[2] = {100.0 - 0.5 * hinges[h].gap, 0.0};
    fz_exact_run_errors(&r->res, &r->sc->cases[0],
                        fz_registry_find(reg, hinges[h].plugin)->type, A,
                        hinges[h].gap, &et, &ez);
  } else {
    const run *f = &refs[h];
    double tmax = 0.0;
    et = ez = 0.0;
    for (size_t i = 0; i < f->res.nsamples; ++i)
      tmax = fmax(tmax, fabs(slot(f, i, FZ_Q_TORQUE)[0]));
    for (size_t i = 0; i < f->res.nsamples && i < r->res.nsamples; ++i) {
      et = fmax(et,
                fabs(slot(r, i, FZ_Q_TORQUE)[0] - slot(f, i, FZ_Q_TORQUE)[0]) /
                    tmax);
      ez = fmax(ez, hypot(slot(r, i, FZ_Q_REFERENCE_POINT)[0] -
                              slot(f, i, FZ_Q_REFERENCE_POINT)[0],
                          slot(r, i, FZ_Q_REFERENCE_POINT)[1] -
                              slot(f, i, FZ_Q_REFERENCE_POINT)[1]) /
                        100.0);
    }
    if (r->res.nsamples != f->res.nsamples)
      et = ez = NAN;
  }
  return isnan(et) || isnan(ez) ? NAN : fmax(et, ez);
}

static double estimate(const run *r) {
  return fmax(r->res.accuracy.torque_rel, r->res.accuracy.position_rel);
}

/* (1) The estimate against the true error. */
static void tracking(int quick) {
  static const int ladder[] = {11, 16, 21, 31, 41, 61, 81, 121, 161, 241};
  static const double tols[] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};
  const size_t nl = quick ? 5 : sizeof ladder / sizeof ladder[0];
  double lo = HUGE_VAL, hi = 0.0;
  printf("## The estimate against the true error (single beams, exact "
         "solution)\n\n"
         "Ratio = estimate / true error (> 1: pessimistic, < 1: optimistic). "
         "Fixed settings are degree 5, graded knots, 6 Gauss points, with "
         "`estimate: true`; the paper's model is degree 3, 6 uniform control "
         "points. Only true errors in 1e-11 ... 1e-2 count towards the "
         "range (below, the solver's round-off).\n\n"
         "| hinge | discretisation | control points | estimate | true error "
         "| ratio |\n|---|---|---:|---:|---:|---:|\n");
  for (size_t h = 0; h < NH; ++h) {
    if (hinges[h].gap <= 0.0)
      continue;
    for (size_t k = 0; k <= nl + sizeof tols / sizeof tols[0]; ++k) {
      char disc[160], what[64];
      run r;
      double e, tr;
      if (k == 0) {
        snprintf(disc, sizeof disc,
                 "control_points: 6, degree: 3, quadrature: 4, knots: "
                 "uniform, estimate: true");
        snprintf(what, sizeof what, "paper, estimate");
      } else if (k <= nl) {
        snprintf(disc, sizeof disc,
                 "control_points: %d, degree: 5, quadrature: 6, knots: "
                 "graded, estimate: true",
                 ladder[k - 1]);
        snprintf(what, sizeof what, "fixed, estimate");
      } else {
        snprintf(disc, sizeof disc, "accuracy: %g", tols[k - nl - 1]);
        snprintf(what, sizeof what, "accuracy %g", tols[k - nl - 1]);
      }
      run_case(&r, &hinges[h], disc, 1);
      e = r.ok ? estimate(&r) : NAN;
      tr = true_error(&r, h);
      if (tr >= 1e-11 && tr <= 1e-2) {
        lo = fmin(lo, e / tr);
        hi = fmax(hi, e / tr);
      }
      printf("| %s | %s | %d | %.2e | %.2e | %.3g |\n", hinges[h].label, what,
             r.ok ? r.res.accuracy.control_points : 0, e, tr, e / tr);
      run_free(&r);
    }
  }
  printf("\nOver true errors 1e-11 ... 1e-2: the estimate is between %.3g "
         "and %.3g times the true error.\n\n",
         lo, hi);
}

/* (2) The cost of accuracy: 1e-6 against the best fixed settings. */
typedef struct best {
  double ms, err;
  char what[96];
} best;

static void cheapest(size_t h, double target, int quick, best *b) {
  static const int ladder[] = {6,  8,   11,  16,  21,  31,  41, 61,
                               81, 121, 161, 241, 321, 481, 641};
  const size_t nl = sizeof ladder / sizeof ladder[0];
  b->ms = HUGE_VAL;
  b->err = NAN;
  snprintf(b->what, sizeof b->what, "none in the ladder");
  for (int p = 3; p <= 6; ++p)
    for (int graded = 0; graded < 2; ++graded) {
      if (quick && p != 5)
        continue;
      for (size_t k = 0; k < nl; ++k) {
        char disc[128];
        run r;
        double e;
        if (ladder[k] <= p)
          continue;
        snprintf(disc, sizeof disc,
                 "control_points: %d, degree: %d, quadrature: %d, knots: %s",
                 ladder[k], p, p + 1, graded ? "graded" : "uniform");
        run_case(&r, &hinges[h], disc, 1);
        e = true_error(&r, h);
        if (r.ok && e <= target) {
          run_free(&r);
          run_case(&r, &hinges[h], disc, 5);
          if (r.ok && r.cpu_ms < b->ms) {
            b->ms = r.cpu_ms;
            b->err = e;
            snprintf(b->what, sizeof b->what, "%d cp, degree %d, %s", ladder[k],
                     p, graded ? "graded" : "uniform");
          }
          run_free(&r);
          break;
        }
        run_free(&r);
      }
    }
}

static void cost(int quick) {
  printf("## The cost of `accuracy: 1e-6` against the best fixed "
         "settings\n\n"
         "CPU ms per case (median of 5; model, search and answer; 0-90 deg "
         "at 1 deg, torque and body-2 point). Best fixed: the cheapest of "
         "degree 3-6 with uniform or graded knots over a ladder of control "
         "points (6 ... 641), (a) reaching 1e-6, (b) reaching the error the "
         "automatic run reached.\n\n"
         "| hinge | auto: cp | ms | true error | estimate | (a) best fixed "
         "for 1e-6 | ms | error | auto / (a) | (b) best fixed for auto's "
         "error | ms | auto / (b) |\n"
         "|---|---:|---:|---:|---:|---|---:|---:|---:|---|---:|---:|\n");
  for (size_t h = 0; h < NH; ++h) {
    run a;
    best fa, fb;
    double ea;
    run_case(&a, &hinges[h], "accuracy: 1e-6", 5);
    ea = true_error(&a, h);
    cheapest(h, 1e-6, quick, &fa);
    cheapest(h, fmax(ea, 1e-11), quick, &fb);
    printf("| %s | %d | %.2f | %.1e | %.1e | %s | %.2f | %.1e | %.2f | %s | "
           "%.2f | %.2f |\n",
           hinges[h].label, a.ok ? a.res.accuracy.control_points : 0, a.cpu_ms,
           ea, a.ok ? estimate(&a) : NAN, fa.what, fa.ms, fa.err,
           a.cpu_ms / fa.ms, fb.what, fb.ms, a.cpu_ms / fb.ms);
    fflush(stdout);
    run_free(&a);
  }
  printf("\n");
}

int main(int argc, char **argv) {
  fz_error err = {0};
  const int quick = argc > 1 && !strcmp(argv[1], "--quick");
  reg = fz_registry_new(&err);
  if (!reg || fz_registry_scan(reg, &err) < 0) {
    fprintf(stderr, "bench-accuracy: %s\n", err.msg);
    return 1;
  }
  for (size_t h = 0; h < NH; ++h)
    if (hinges[h].gap <= 0.0)
      run_case(&refs[h], &hinges[h],
               "control_points: 321, degree: 5, quadrature: 6, knots: graded",
               1);
  printf("# Accuracy by request: estimate and cost (bench-accuracy)\n\n");
  tracking(quick);
  cost(quick);
  for (size_t h = 0; h < NH; ++h)
    if (hinges[h].gap <= 0.0)
      run_free(&refs[h]);
  fz_registry_free(reg);
  return 0;
}
