/* Parameter studies in the scenario (DESIGN.md 6.4): the variants' values
 * and order for grid, zip and random sweeps, the variant made like a case
 * (its key written in, merged, validated), and one test per error class
 * with its FILE:LINE:COL. */
#define _POSIX_C_SOURCE 200809L

#ifdef HAVE_CONFIG_H
#include <config.h>
#endif

#include <flexzoo/scenario.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../tap.h"

/* A scenario of one case (leaf) whose sweep is @p sweep (lines from 7 on:
 * "    sweep:" is line 6, its keys at column 7). */
static fz_scenario *with_sweep(const char *sweep, const char *extra,
                               fz_error *err) {
  char text[4096];
  snprintf(text, sizeof text,
           "flexzoo: 1\n"
           "cases:\n"
           "  - name: a\n"
           "    hinge: {plugin: leaf}\n"
           "    %s\n"
           "    sweep:\n"
           "%s",
           extra ? extra : "description: x", sweep);
  return fz_scenario_parse("t.yaml", text, strlen(text), err);
}

static void expect_err(const char *sweep, const char *extra,
                       const char *prefix, const char *part,
                       const char *what) {
  fz_error err = {0, ""};
  fz_scenario *s = with_sweep(sweep, extra, &err);
  tap_ok(!s && strncmp(err.msg, prefix, strlen(prefix)) == 0 &&
             strstr(err.msg, part) != NULL,
         "%s: \"%s\" (want \"%s...%s\")", what, err.msg, prefix, part);
  fz_scenario_free(s);
}

/* (buffers in turn: a check and its message call it ten times, in an
 * order C leaves open) */
static const char *value(const fz_scenario *s, size_t v, int k) {
  static char text[16][48];
  static int turn;
  char *t = text[turn++ % 16];
  fz_sweep_value(s->cases[0].sweep, v, k, t, NULL);
  return t;
}

static void test_grid(void) {
  fz_error err = {0, ""};
  fz_scenario *s = with_sweep("      vary:\n"
                              "        hinge.params.thickness: {from: 0.5, "
                              "to: 1.5, steps: 3}\n"
                              "        material.E: {values: [70000, 200000]}\n",
                              NULL, &err);
  fz_case c;
  if (!tap_ok(s && s->cases[0].sweep, "grid sweep parses (%s)", err.msg))
    return;
  tap_ok(s->cases[0].sweep->nvariants == 6 && s->cases[0].sweep->naxes == 2,
         "grid of 3 x 2 values: %zu variants", s->cases[0].sweep->nvariants);
  /* The first key slowest, the last fastest. */
  tap_ok(strcmp(value(s, 0, 0), "0.5") == 0 &&
             strcmp(value(s, 0, 1), "70000") == 0 &&
             strcmp(value(s, 1, 0), "0.5") == 0 &&
             strcmp(value(s, 1, 1), "200000") == 0 &&
             strcmp(value(s, 2, 0), "1") == 0 &&
             strcmp(value(s, 5, 0), "1.5") == 0 &&
             strcmp(value(s, 5, 1), "200000") == 0,
         "grid order: first key slowest (variant 2: %s, variant 5: %s, %s)",
         value(s, 2, 0), value(s, 5, 0), value(s, 5, 1));
  tap_ok(fz_scenario_variant(s, 0, 3, &c, &err) == 0 &&
             c.material.E == 200000.0 && c.nparams == 1 &&
             strcmp(c.params[0].name, "thickness") == 0 &&
             c.params[0].value == 1.0 && c.variant == 3 &&
             c.sweep == s->cases[0].sweep,
         "variant 3 is the case with E = 200000 and thickness = 1 written in "
         "(%s)",
         err.msg);
  /* The case as written is unchanged. */
  tap_ok(s->cases[0].material.E == 20000.0 && s->cases[0].nparams == 0 &&
             s->cases[0].variant == -1,
         "the case itself keeps its own values");
  tap_ok(fz_scenario_variant(s, 0, 6, &c, &err) < 0,
         "variant 6 of 6 does not exist (%s)", err.msg);
  fz_scenario_free(s);
}

static void test_log_zip_int(void) {
  fz_error err = {0, ""};
  fz_case c;
  double x;
  fz_scenario *s = with_sweep(
      "      mode: zip\n"
      "      vary:\n"
      "        section.depth: {from: 1, to: 100, steps: 3, scale: log}\n"
      "        discretization.control_points: {from: 6, to: 10, steps: 3}\n"
      "        discretization.knots: {values: [uniform, graded, uniform]}\n",
      "discretization: {control_points: 6}", &err);
  if (!tap_ok(s != NULL, "zip sweep parses (%s)", err.msg))
    return;
  tap_ok(s->cases[0].sweep->nvariants == 3, "zip of three lists of 3: 3");
  fz_sweep_value(s->cases[0].sweep, 1, 0, (char[48]){0}, &x);
  tap_ok(strcmp(value(s, 1, 0), "10") == 0 && x == 10.0 &&
             strcmp(value(s, 2, 0), "100") == 0,
         "log range 1..100 in 3 steps: 1, %s, %s", value(s, 1, 0),
         value(s, 2, 0));
  tap_ok(strcmp(value(s, 1, 1), "8") == 0, "integer key: 6, %s, 10",
         value(s, 1, 1));
  fz_sweep_value(s->cases[0].sweep, 1, 2, (char[48]){0}, &x);
  tap_ok(isnan(x) && strcmp(value(s, 1, 2), "graded") == 0,
         "a word's value: graded, no number");
  tap_ok(fz_scenario_variant(s, 0, 1, &c, &err) == 0 && c.depth == 10.0 &&
             c.disc.control_points == 8 && c.disc.knots == FZ_KNOTS_GRADED,
         "variant 1: depth 10, 8 control points, graded (%s)", err.msg);
  fz_scenario_free(s);
}

static void test_random(void) {
  fz_error err = {0, ""};
  const char *head = "      mode: random\n"
                     "      samples: 1000\n";
  const char *tail = "      vary:\n"
                     "        material.E: {from: 1000, to: 100000, scale: "
                     "log}\n"
                     "        hinge.params.thickness: {from: 0.5, to: 2}\n";
  char text[512];
  fz_scenario *s, *t, *u;
  int inside = 1, same = 1, differ = 0;
  double lo = 1e300, hi = 0, mean = 0;
  snprintf(text, sizeof text, "%s      seed: 1\n%s", head, tail);
  s = with_sweep(text, NULL, &err);
  t = with_sweep(text, NULL, &err);
  snprintf(text, sizeof text, "%s      seed: 2\n%s", head, tail);
  u = with_sweep(text, NULL, &err);
  if (!tap_ok(s && t && u, "random sweeps parse (%s)", err.msg)) {
    fz_scenario_free(s);
    fz_scenario_free(t);
    fz_scenario_free(u);
    return;
  }
  for (size_t v = 0; v < 1000; ++v) {
    double e, th;
    char a[48], b[48];
    fz_sweep_value(s->cases[0].sweep, v, 0, a, &e);
    fz_sweep_value(s->cases[0].sweep, v, 1, b, &th);
    inside &= e >= 1000 && e <= 100000 && th >= 0.5 && th <= 2;
    lo = fmin(lo, th);
    hi = fmax(hi, th);
    mean += log10(e) / 1000.0;
    fz_sweep_value(t->cases[0].sweep, v, 0, b, NULL);
    same &= strcmp(a, b) == 0;
    fz_sweep_value(u->cases[0].sweep, v, 0, b, NULL);
    differ += strcmp(a, b) != 0;
  }
  tap_ok(inside && lo < 0.51 && hi > 1.99,
         "1000 random samples inside their ranges, filling them "
         "(thickness %.4f .. %.4f)",
         lo, hi);
  tap_ok(fabs(mean - 4.0) < 0.05,
         "log range sampled uniformly in log: mean log10(E) %.4f (4)", mean);
  tap_ok(same && differ > 990,
         "the same seed gives the same samples, another seed others (%d "
         "of 1000 differ)",
         differ);
  fz_scenario_free(s);
  fz_scenario_free(t);
  fz_scenario_free(u);
}

/* A combination the case rejects fails that variant only, at the sweep. */
static void test_bad_variant(void) {
  fz_error err = {0, ""};
  fz_case c;
  fz_scenario *s = with_sweep(
      "      vary:\n"
      "        discretization.control_points: {values: [6, 3, 8]}\n",
      "discretization: {control_points: 6}", &err);
  if (!tap_ok(s != NULL, "sweep of control points parses (%s)", err.msg))
    return;
  tap_ok(fz_scenario_variant(s, 0, 0, &c, &err) == 0 &&
             fz_scenario_variant(s, 0, 2, &c, &err) == 0,
         "variants 0 and 2 are valid");
  tap_ok(fz_scenario_variant(s, 0, 1, &c, &err) < 0 &&
             strstr(err.msg, "t.yaml:8:9: case 'a': "
                             "discretization.control_points (3) must be "
                             "greater than discretization.degree (3)"),
         "variant 1 (3 control points of degree 3) fails at the sweep's "
         "key: %s",
         err.msg);
  fz_scenario_free(s);
}

static void test_errors(void) {
  expect_err("      vary:\n        material.EE: {values: [1]}\n", NULL,
             "t.yaml:8:9: ", "unknown key 'material.EE' to vary (did you "
                             "mean 'material.E'?)",
             "unknown path");
  expect_err("      vary:\n        hinge.params.thickness: {from: 1, to: "
             "2, steps: 1}\n",
             NULL, "t.yaml:8:57: ", "steps must be between 2",
             "steps < 2");
  expect_err("      vary:\n        section.depth: {from: -1, to: 10, "
             "steps: 3, scale: log}\n",
             NULL, "t.yaml:8:60: ", "a log range must not reach or cross 0",
             "log range through 0");
  expect_err("      mode: zip\n      vary:\n"
             "        material.E: {values: [1, 2, 3]}\n"
             "        section.depth: {values: [1, 2]}\n",
             NULL, "t.yaml:10:9: ", "vary.section.depth has 2 values but "
                                    "vary.material.E has 3",
             "zip lists of other lengths");
  expect_err("      vary:\n        material.E: {values: [1, -2]}\n", NULL,
             "t.yaml:8:34: ", "material.E (varied) must be > 0 (got -2)",
             "a value out of its key's range");
  expect_err("      vary:\n        discretization.control_points: {from: 4, "
             "to: 9, steps: 3}\n",
             "discretization: {control_points: 6}", "t.yaml:8:",
             "takes integers, but from 4 to 9 in 3 steps gives 6.5",
             "an integer key with a non-integer step");
  expect_err("      samples: 10\n      vary:\n        material.E: {values: "
             "[1]}\n",
             NULL, "t.yaml:7:16: ", "sweep.samples is for mode: random only",
             "samples in grid mode");
  expect_err("      mode: random\n      vary:\n        material.E: {values: "
             "[1]}\n",
             NULL, "t.yaml:7:7: ", "needs samples", "random without samples");
  expect_err("      vary:\n        drive.kind: {values: [rotation]}\n", NULL,
             "t.yaml:8:9: ", "'drive.kind' cannot be varied",
             "drive.kind (the summary's columns)");
  expect_err("      vary:\n        output.quantities: {values: [torque]}\n",
             NULL, "t.yaml:8:9: ", "is a list, not a scalar key",
             "a list key");
  expect_err("      vary:\n        hinge.plugin: {values: [leaf]}\n", NULL,
             "t.yaml:8:9: ", "cannot be varied", "hinge.plugin");
  expect_err("      vary:\n        loads[1].moment: {values: [1]}\n", NULL,
             "t.yaml:8:9: ", "the case has no loads list of its own",
             "a load the case does not have");
  expect_err("      vary:\n        material.E: {from: 1, to: 2, steps: 3, "
             "values: [1]}\n",
             NULL, "t.yaml:8:", "give values or a range", "range and values");
  expect_err("      vary:\n        material.E: {values: [1]}\n"
             "        material.E: {values: [2]}\n",
             NULL, "t.yaml:9:9: ", "duplicate key 'material.E' in sweep.vary",
             "the same key twice");
  expect_err("      mode: grid\n", NULL, "t.yaml:7:7: ",
             "sweep is missing required key 'vary'", "no vary");
  expect_err("      mode: lattice\n      vary: {material.E: {values: [1]}}\n",
             NULL, "t.yaml:7:13: ", "unknown sweep mode 'lattice'",
             "unknown mode");
}

/* Loads by index, forces by component. */
static void test_loads(void) {
  fz_error err = {0, ""};
  fz_case c;
  fz_scenario *s = with_sweep(
      "      vary:\n"
      "        loads[2].force[1]: {from: -10, to: 10, steps: 3}\n"
      "        loads[1].moment: {values: [5]}\n",
      "loads: [{moment: 1}, {force: [0, 0], at: [150, 0]}]", &err);
  tap_ok(s && fz_scenario_variant(s, 0, 0, &c, &err) == 0 && c.nloads == 2 &&
             c.loads[1].force[1] == -10.0 && c.loads[1].force[0] == 0.0 &&
             c.loads[0].moment == 5.0,
         "loads[2].force[1] and loads[1].moment varied (%s)", err.msg);
  fz_scenario_free(s);
}

int main(void) {
  test_grid();
  test_log_zip_int();
  test_random();
  test_bad_variant();
  test_errors();
  test_loads();
  tap_plan(tap_count_);
  return tap_done();
}
