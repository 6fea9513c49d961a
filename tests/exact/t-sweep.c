/* A parameter study against the exact solution: an 11-variant grid of the
 * circular hinge's neck tmin (DESIGN.md 6.4), each summary row's
 * torque@end against the exact pure-moment torque of that neck (DESIGN.md
 * §1) to 1e-8; the rows the same whichever thread makes them. */
#define _GNU_SOURCE

#include <config.h>

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../caserun.h"
#include "../exact.h"
#include "../tap.h"

#define NV 11

static const char yaml[] =
    "flexzoo: 1\n" PAPER_DEFAULTS ""
    "cases:\n"
    "  - name: notch\n"
    "    hinge: {plugin: circular}\n"
    "    discretization: {accuracy: 1e-9}\n"
    "    output: {every: 15, quantities: [torque, stiffness]}\n"
    "    sweep:\n"
    "      vary:\n"
    "        hinge.params.tmin: {from: 0.5, to: 3, steps: 11}\n";

static fz_registry *reg;
static fz_scenario *sc;
static char *rows[NV], *rows2[NV];

/* Field @p k of CSV line @p s (no quoted fields before it). */
static double field(const char *s, int k) {
  for (int i = 0; i < k && s; ++i)
    if ((s = strchr(s, ',')))
      ++s;
  return s && *s != ',' ? strtod(s, NULL) : NAN;
}

static int column(const char *header, const char *name) {
  int k = 0;
  for (const char *p = header; p; p = strchr(p, ','), p = p ? p + 1 : p, ++k)
    if (strncmp(p, name, strlen(name)) == 0 && p[strlen(name)] == ',')
      return k;
  return -1;
}

static void *odd_variants(void *arg) {
  (void)arg;
  for (size_t v = 1; v < NV; v += 2)
    fz_variant_run(sc, 0, v, reg, NULL, &rows2[v]);
  return NULL;
}

int main(void) {
  fz_error err = {0};
  char *header;
  int tcol, xcol;
  pthread_t t;
  if (!(reg = case_run_registry()))
    return tap_done();
  sc = fz_scenario_parse("sweep.yaml", yaml, strlen(yaml), &err);
  if (!tap_ok(sc && sc->cases[0].sweep &&
                  sc->cases[0].sweep->nvariants == NV,
              "an 11-variant grid of tmin (%s)", err.msg))
    return tap_done();
  header = fz_summary_header(&sc->cases[0]);
  tcol = column(header, "torque_Nmm@end");
  xcol = column(header, "hinge.params.tmin");
  tap_ok(header && strncmp(header, "variant,status,hinge.params.tmin,", 33) ==
                       0 &&
             tcol > 0 && xcol == 2 &&
             strstr(header, ",control_points,error_estimate,message\n"),
         "the summary's columns: %s", header ? header : "(none)");
  for (size_t v = 0; v < NV; ++v) {
    fz_case c;
    fz_run_result res;
    fz_model *m;
    fz_exact e;
    const double A[2] = {50.0, 0.0}, tmin = 0.5 + 0.25 * (double)v;
    double want = NAN, got;
    const int st = fz_variant_run(sc, 0, v, reg, NULL, &rows[v]);
    if (fz_scenario_variant(sc, 0, v, &c, &err) == 0 &&
        (m = fz_case_build(&c, reg, sc->file, &res, &err))) {
      /* The exact solution of this variant's beam, from its own model. */
      if (fz_exact_init(&e, m, 0, A) == 0)
        want = fz_exact_torque(&e, 0.5 * M_PI);
      fz_model_free(m);
      fz_run_result_clear(&res);
    }
    got = rows[v] ? field(rows[v], tcol) : NAN;
    tap_ok(st == FZ_VARIANT_OK && rows[v] &&
               fabs(field(rows[v], xcol) - tmin) < 1e-15 &&
               fabs(got - want) <= 1e-8 * fabs(want),
           "variant %zu, tmin %.4g mm: torque@end %.12g N mm, exact %.12g "
           "(rel. error %.2e <= 1e-8)",
           v, tmin, got, want, fabs(got - want) / fabs(want));
  }
  /* The odd variants again in another thread, the even ones here. */
  if (pthread_create(&t, NULL, odd_variants, NULL) == 0) {
    int same = 1;
    for (size_t v = 0; v < NV; v += 2)
      fz_variant_run(sc, 0, v, reg, NULL, &rows2[v]);
    pthread_join(t, NULL);
    for (size_t v = 0; v < NV; ++v)
      same &= rows[v] && rows2[v] && strcmp(rows[v], rows2[v]) == 0;
    tap_ok(same, "the rows made in two threads at once are byte for byte "
                 "the serial ones");
  }
  for (size_t v = 0; v < NV; ++v) {
    free(rows[v]);
    free(rows2[v]);
  }
  free(header);
  fz_scenario_free(sc);
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
