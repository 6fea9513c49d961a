/* One case from YAML text, run through the library as `flexzoo run` does,
 * for the tests that check a run's numbers (tests/exact). Header-only, like
 * tap.h, whose diagnostics it uses. */
#ifndef FZ_TESTS_CASERUN_H
#define FZ_TESTS_CASERUN_H

#include <string.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

#include "tap.h"

/* The paper's beam model, stated: tests/exact checks the beam model's
 * exact solutions, and a scenario's default is the real part's model
 * (DESIGN.md 6.5). Goes right after "flexzoo: 1\n" in a scenario without
 * a defaults mapping of its own. */
#define PAPER_MODEL "{notch: beam, junctions: rigid, section: plane_stress}"
#define PAPER_MODEL_KEY "  model: " PAPER_MODEL "\n"
#define PAPER_DEFAULTS "defaults:\n" PAPER_MODEL_KEY

typedef struct case_run {
  fz_scenario *sc;
  fz_run_result res;
  fz_error err;
  int ok; /* 1: parsed (one case) and solved */
} case_run;

/* Parse @p yaml as file @p file (one case) and run it with @p reg's
 * plugins; a failure leaves ok 0, the reason in err and a TAP comment. */
static inline void case_run_yaml(case_run *r, const fz_registry *reg,
                                 const char *file, const char *yaml) {
  memset(r, 0, sizeof *r);
  r->sc = fz_scenario_parse(file, yaml, strlen(yaml), &r->err);
  if (!r->sc || r->sc->ncases != 1) {
    tap_diag("scenario: %s", r->err.msg);
    return;
  }
  r->ok = fz_case_run(&r->sc->cases[0], reg, file, &r->res, &r->err) == 0;
  if (!r->ok)
    tap_diag("run: %s", r->err.msg);
}

static inline void case_run_free(case_run *r) {
  fz_run_result_clear(&r->res);
  fz_scenario_free(r->sc);
}

/* The values of quantity @p q (an FZ_Q_ bit) in row @p i. */
static inline const double *case_run_slot(const case_run *r, size_t i,
                                          unsigned q) {
  return r->res.samples[i].v + fz_quantity_slot(fz_quantity_by_bit(q));
}

/* The registry of the plugins on the search path, scanned; NULL after a
 * failed TAP line saying why. */
static inline fz_registry *case_run_registry(void) {
  fz_error err = {0};
  fz_registry *reg = fz_registry_new(&err);
  if (!reg || fz_registry_scan(reg, &err) < 0) {
    tap_ok(0, "registry: %s", err.msg);
    fz_registry_free(reg);
    return NULL;
  }
  return reg;
}

#endif
