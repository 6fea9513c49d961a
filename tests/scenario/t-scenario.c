/* Scenario parser and validator: the shipped scenarios, defaults merging,
 * and one test per error class, with the exact FILE:LINE:COL of each. */
#define _POSIX_C_SOURCE 200809L

#ifdef HAVE_CONFIG_H
#include <config.h>
#endif

#include <flexzoo/scenario.h>

#include <locale.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../tap.h"

static const char *top_srcdir(void) {
  const char *d = getenv("FZ_TOP_SRCDIR");
  return d && *d ? d : ".";
}

static fz_scenario *load_share(const char *file, fz_error *err) {
  char path[4096];
  snprintf(path, sizeof path, "%s/share/scenarios/%s", top_srcdir(), file);
  return fz_scenario_load(path, err);
}

static fz_scenario *parse_n(const char *text, size_t len, fz_error *err) {
  return fz_scenario_parse("t.yaml", text, len, err);
}

static fz_scenario *parse(const char *text, fz_error *err) {
  return parse_n(text, strlen(text), err);
}

/* The parse fails, the message starts with @p prefix ("t.yaml:L:C: ") and
 * contains @p part. One TAP test. */
static void expect_err_n(const char *text, size_t len, const char *prefix,
                         const char *part, const char *what) {
  fz_error err = {0, ""};
  fz_scenario *s = parse_n(text, len, &err);
  int pass = s == NULL && err.status < 0 &&
             strncmp(err.msg, prefix, strlen(prefix)) == 0 &&
             strstr(err.msg, part) != NULL;
  tap_ok(pass, "%s: \"%s\" (want \"%s...%s\")", what, err.msg, prefix, part);
  fz_scenario_free(s);
}

static void expect_err(const char *text, const char *prefix, const char *part,
                       const char *what) {
  expect_err_n(text, strlen(text), prefix, part, what);
}

/* A valid scenario up to the end of its only case, plus @p tail (4 lines,
 * so tail's first line is line 5 and a case key stands at column 5). */
static char *with_case(const char *tail) {
  static const char head[] = "flexzoo: 1\n"
                             "cases:\n"
                             "  - name: a\n"
                             "    hinge: {plugin: leaf}\n";
  size_t n = strlen(head) + strlen(tail) + 1;
  char *s = malloc(n);
  if (s)
    snprintf(s, n, "%s%s", head, tail);
  return s;
}

static void expect_case_err(const char *tail, const char *prefix,
                            const char *part, const char *what) {
  char *s = with_case(tail);
  expect_err(s ? s : "", prefix, part, what);
  free(s);
}

static void test_share(void) {
  fz_error err = {0, ""};
  fz_scenario *s = load_share("paper.yaml", &err);
  static const char *const names[] = {"circular", "elliptical", "leaf",
                                      "solid-cross", "two-flexure-cross"};
  int names_ok = 1;

  tap_ok(s != NULL, "paper.yaml parses (%s)", err.msg);
  if (!s) {
    for (int i = 0; i < 18; ++i)
      tap_ok(0, "paper.yaml value %d (not parsed)", i);
  } else {
    const fz_case *c = &s->cases[1];
    tap_ok(s->ncases == 10, "paper.yaml has 10 cases: 5 static, 5 dynamic (%d)",
           s->ncases);
    for (int i = 5; i < s->ncases && i < 10; ++i)
      names_ok &= s->cases[i].solver.kind == FZ_SOLVER_DYNAMIC &&
                  strcmp(s->cases[i].plugin, names[i - 5]) == 0 &&
                  !(s->cases[i].output.quantities & FZ_Q_STIFFNESS);
    for (int i = 0; i < s->ncases && i < 5; ++i)
      names_ok &= strcmp(s->cases[i].name, names[i]) == 0 &&
                  strcmp(s->cases[i].plugin, names[i]) == 0 &&
                  s->cases[i].nparams == 0;
    tap_ok(names_ok, "paper.yaml case names and plugins in order");
    tap_ok(strcmp(c->name, "elliptical") == 0, "case 2 is '%s'", c->name);
    tap_rel(c->material.E, 20000, 0, "paper E");
    tap_rel(c->material.nu, 0.45, 0, "paper nu");
    tap_rel(c->material.density, 1.2e-9, 0, "paper density");
    tap_rel(c->depth, 1, 0, "paper depth");
    tap_ok(c->disc.control_points == 6 && c->disc.degree == 3 &&
               c->disc.quadrature == 4 && c->disc.knots == FZ_KNOTS_UNIFORM,
           "paper discretization 6/3/4/uniform");
    tap_rel(c->drive.from_deg, 0, 0, "paper drive from");
    tap_rel(c->drive.to_deg, 90, 0, "paper drive to");
    tap_rel(c->drive.duration, 10, 0, "paper drive duration");
    tap_ok(c->drive.profile == FZ_PROFILE_RAMP, "paper profile ramp");
    tap_ok(c->solver.kind == FZ_SOLVER_STATIC, "paper solver static");
    tap_rel(c->solver.tolerance, 1e-10, 0, "paper tolerance");
    tap_rel(c->output.every_deg, 1, 0, "paper every");
    tap_ok(c->output.quantities == (0x3fu | FZ_Q_SHAPE) &&
               c->output.shape_for_report && c->output.report &&
               c->output.shape_every_deg == 2.0 && c->output.shape_points == 21,
           "paper quantities: the six, and the shape for the report (every "
           "2 deg, 21 points; %#x)",
           c->output.quantities);
    tap_ok(c->output.formats == (FZ_FMT_CSV | FZ_FMT_JSON) &&
               c->output.plots == 1,
           "paper formats csv|json, plots [svg] (the SVG only)");
    tap_ok(c->mark.line == 35 && c->mark.col == 5 &&
               c->plugin_mark.line == 36 && c->plugin_mark.col == 21 &&
               c->model.notch == FZ_NOTCH_BEAM &&
               c->model.junctions == FZ_JUNCTIONS_RIGID &&
               c->model.section == FZ_SECTION_PLANE_STRESS,
           "paper case 2 marks %u:%u, plugin %u:%u, the paper's model",
           c->mark.line, c->mark.col, c->plugin_mark.line, c->plugin_mark.col);
  }
  fz_scenario_free(s);

  s = load_share("converged.yaml", &err);
  tap_ok(s != NULL, "converged.yaml parses (%s)", err.msg);
  if (s) {
    /* Accuracy by request: 1e-9, the search's settings. */
    names_ok = s->ncases == 5;
    for (int i = 0; names_ok && i < 5; ++i)
      names_ok &= strcmp(s->cases[i].name, names[i]) == 0 &&
                  s->cases[i].disc.accuracy == 1e-9 &&
                  s->cases[i].disc.degree == 5 &&
                  s->cases[i].disc.quadrature == 6 &&
                  s->cases[i].disc.knots == FZ_KNOTS_GRADED;
    tap_ok(names_ok, "converged.yaml: 5 cases asking for accuracy 1e-9 "
                     "(degree 5, 6 Gauss points, graded knots)");
  } else {
    tap_ok(0, "converged.yaml: 5 cases (not parsed)");
  }
  fz_scenario_free(s);

  s = load_share("converged-fixed.yaml", &err);
  tap_ok(s != NULL, "converged-fixed.yaml parses (%s)", err.msg);
  if (s) {
    /* The fixed settings documented as converged (README, tests/exact). */
    static const int conv[5][3] = {
        {56, 5, 6}, {48, 6, 7}, {16, 5, 4}, {41, 5, 4}, {20, 5, 4}};
    names_ok = s->ncases == 5;
    for (int i = 0; names_ok && i < 5; ++i)
      names_ok &= strcmp(s->cases[i].name, names[i]) == 0 &&
                  s->cases[i].disc.control_points == conv[i][0] &&
                  s->cases[i].disc.degree == conv[i][1] &&
                  s->cases[i].disc.quadrature == conv[i][2] &&
                  s->cases[i].disc.knots == FZ_KNOTS_GRADED &&
                  s->cases[i].disc.accuracy == 0.0;
    tap_ok(names_ok, "converged-fixed.yaml: 5 cases at the documented "
                     "converged settings, graded knots");
  } else {
    tap_ok(0, "converged-fixed.yaml: 5 cases (not parsed)");
  }
  fz_scenario_free(s);

  s = load_share("reference.yaml", &err);
  tap_ok(s != NULL, "reference.yaml parses (%s)", err.msg);
  if (s) {
    fz_case d;
    fz_case_defaults(&d);
    const fz_case *c = &s->cases[0];
    /* A case that says nothing of its discretisation: accuracy 1e-6. */
    {
      static const char plain[] =
          "flexzoo: 1\ncases:\n  - {name: leaf, hinge: {plugin: leaf}}\n";
      fz_scenario *p =
          fz_scenario_parse("plain.yaml", plain, sizeof plain - 1, &err);
      if (p) {
        d.disc = p->cases[0].disc;
        fz_scenario_free(p);
      }
    }
    tap_ok(d.disc.accuracy == 1e-6 && d.disc.degree == 5 &&
               d.disc.quadrature == 6 && d.disc.knots == FZ_KNOTS_GRADED,
           "no discretisation given: accuracy 1e-6, degree 5, 6 Gauss "
           "points, graded knots");
    tap_ok(
        s->ncases == 2 && strcmp(c->name, "leaf") == 0 &&
            strcmp(c->plugin, "leaf") == 0 && c->material.E == d.material.E &&
            c->material.nu == d.material.nu &&
            c->material.density == d.material.density && c->depth == d.depth &&
            memcmp(&c->disc, &d.disc, sizeof d.disc) == 0 &&
            memcmp(&c->drive, &d.drive, sizeof d.drive) == 0 &&
            memcmp(&c->solver, &d.solver, sizeof d.solver) == 0 &&
            memcmp(&c->output, &d.output, sizeof d.output) == 0,
        "reference.yaml documents exactly the built-in defaults");
    tap_ok(s->ncases == 2 && s->cases[1].sweep &&
               s->cases[1].sweep->naxes == 3 &&
               s->cases[1].sweep->nvariants == 66 &&
               s->cases[1].sweep->mode == FZ_SWEEP_GRID,
           "reference.yaml's study: a grid of 11 x 3 x 2 = 66 variants");
  } else {
    tap_ok(0, "reference.yaml values (not parsed)");
  }
  fz_scenario_free(s);
}

static void test_defaults(void) {
  fz_case d;
  fz_case_defaults(&d);
  tap_ok(d.material.E == 20000 && d.material.nu == 0.45 &&
             d.material.density == 1.2e-9 && d.depth == 1,
         "built-in material and depth");
  tap_ok(d.disc.control_points == 6 && d.disc.degree == 3 &&
             d.disc.quadrature == 4 && d.disc.knots == FZ_KNOTS_UNIFORM,
         "built-in discretization");
  tap_ok(d.drive.from_deg == 0 && d.drive.to_deg == 90 &&
             d.drive.duration == 10 && d.drive.profile == FZ_PROFILE_RAMP,
         "built-in drive");
  tap_ok(d.solver.kind == FZ_SOLVER_STATIC && d.solver.tolerance == 1e-10 &&
             d.solver.max_iterations == 25 && d.solver.max_step_deg == 5,
         "built-in solver");
  tap_ok(d.output.every_deg == 1 &&
             d.output.quantities ==
                 (FZ_Q_TORQUE | FZ_Q_STIFFNESS | FZ_Q_FIXED_CENTRODE |
                  FZ_Q_MOVING_CENTRODE | FZ_Q_ICR_DISTANCE | FZ_Q_INFLECTION) &&
             d.output.formats == FZ_FMT_CSV && d.output.plots == 3,
         "built-in output");
  tap_ok(strcmp(fz_quantity_name(FZ_Q_TORQUE), "torque") == 0 &&
             strcmp(fz_quantity_name(FZ_Q_ICR_DISTANCE), "icr_distance") == 0 &&
             strcmp(fz_quantity_name(FZ_Q_FREQUENCIES), "frequencies") == 0 &&
             fz_quantity_name(0) == NULL &&
             fz_quantity_name(FZ_Q_TORQUE | FZ_Q_STIFFNESS) == NULL &&
             strcmp(fz_quantity_name(FZ_Q_STRESS), "stress") == 0 &&
             fz_quantity_name(1u << 30) == NULL,
         "fz_quantity_name");
}

static void test_merge(void) {
  static const char text[] =
      "flexzoo: 1\n"
      "defaults:\n"
      "  material: {E: 2385.5, nu: 0.3125}\n"
      "  drive: {from: 2.385, to: 87.125, duration: 3.75, profile: smooth}\n"
      "  solver: {kind: dynamic, max_iterations: 37, max_step: 0.625}\n"
      "  output: {quantities: [inflection, torque], formats: [json]}\n"
      "cases:\n"
      "  - name: one\n"
      "    description: \"a case\"\n"
      "    hinge: {plugin: elliptical, params: {ratio: 0.4375, tmin: 1.5}}\n"
      "    drive: {from: 10.5}\n"
      "    material: {density: 7.85e-9}\n"
      "  - name: Two_2.b\n"
      "    hinge:\n"
      "      plugin: leaf\n"
      "    output: {every: 0.25, plots: false}\n"
      "    discretization: {control_points: 17, degree: 4, knots: graded}\n"
      "    solver: {tolerance: 3.5e-9}\n";
  fz_error err = {0, ""};
  fz_scenario *s = parse(text, &err);
  tap_ok(s != NULL && s->ncases == 2, "merge scenario parses (%s)", err.msg);
  if (!s || s->ncases != 2) {
    for (int i = 0; i < 10; ++i)
      tap_ok(0, "merge check %d (not parsed)", i);
    fz_scenario_free(s);
    return;
  }
  const fz_case *a = &s->cases[0], *b = &s->cases[1];
  tap_ok(strcmp(s->file, "t.yaml") == 0, "scenario file name kept");
  tap_rel(a->drive.from_deg, 10.5, 0, "case drive.from overrides");
  tap_rel(a->drive.to_deg, 87.125, 0, "defaults drive.to kept key by key");
  tap_ok(a->drive.duration == 3.75 && a->drive.profile == FZ_PROFILE_SMOOTH,
         "defaults duration/profile kept");
  tap_ok(a->material.E == 2385.5 && a->material.nu == 0.3125 &&
             a->material.density == 7.85e-9,
         "material merged key by key");
  tap_ok(a->nparams == 2 && strcmp(a->params[0].name, "ratio") == 0 &&
             a->params[0].value == 0.4375 && a->params[0].mark.line == 10 &&
             a->params[0].mark.col == 42 &&
             strcmp(a->params[1].name, "tmin") == 0 &&
             a->params[1].value == 1.5,
         "hinge params with marks (%d, %u:%u)", a->nparams,
         a->params[0].mark.line, a->params[0].mark.col);
  tap_ok(a->mark.line == 8 && a->mark.col == 5 &&
             strcmp(a->plugin, "elliptical") == 0,
         "case mark %u:%u", a->mark.line, a->mark.col);
  tap_ok(b->drive.from_deg == 2.385 && b->drive.to_deg == 87.125 &&
             b->material.E == 2385.5 && b->material.density == 1.2e-9,
         "second case takes the defaults, not the first case's keys");
  tap_ok(b->output.every_deg == 0.25 && b->output.plots == 0 &&
             b->output.quantities == (FZ_Q_INFLECTION | FZ_Q_TORQUE) &&
             b->output.formats == FZ_FMT_JSON,
         "output merged key by key");
  tap_ok(b->disc.control_points == 17 && b->disc.degree == 4 &&
             b->disc.quadrature == 4 && b->disc.knots == FZ_KNOTS_GRADED &&
             b->solver.kind == FZ_SOLVER_DYNAMIC &&
             b->solver.tolerance == 3.5e-9 && b->solver.max_iterations == 37 &&
             b->solver.max_step_deg == 0.625 && b->nparams == 0,
         "discretization and solver merged key by key");
  fz_scenario_free(s);
}

static void test_structure_errors(void) {
  expect_err("flexzoo: 1\n"
             "defaults:\n"
             "  discretization:\n"
             "    contol_points: 7\n"
             "cases:\n"
             "  - {name: a, hinge: {plugin: leaf}}\n",
             "t.yaml:4:5: ",
             "unknown key 'contol_points' in discretization (did you mean "
             "'control_points'?)",
             "misspelt key with a suggestion");
  expect_case_err("    section: {depth: 2.385}\n"
                  "    drive: {to: 45}\n"
                  "    matrial: {E: 2.385}\n",
                  "t.yaml:7:5: ",
                  "unknown key 'matrial' in case (did you mean 'material'?)",
                  "misspelt case key at line 7 col 5");
  expect_err("flexzoo: 1\ncases: [{name: a, hinge: {plugin: leaf}}]\n"
             "frobnicate: 3\n",
             "t.yaml:3:1: ", "unknown key 'frobnicate' at top level",
             "unknown key without a suggestion");
  expect_case_err("    output: {evry: 2}\n", "t.yaml:5:14: ",
                  "unknown key 'evry' in output (did you mean 'every'?)",
                  "unknown key in output");
  expect_case_err("    hinge2: {}\n", "t.yaml:5:5: ",
                  "unknown key 'hinge2' in case (did you mean 'hinge'?)",
                  "unknown case key");
  expect_err("flexzoo: 1\ndefaults:\n  hinge: {plugin: leaf}\ncases: []\n",
             "t.yaml:3:3: ", "only allowed in a case", "hinge in defaults");
  expect_case_err("    material: {E: 1, E: 2.385}\n", "t.yaml:5:22: ",
                  "duplicate key 'E' in material (first at 5:16)",
                  "duplicate key in a section");
  expect_case_err("    name: b\n",
                  "t.yaml:5:5: ", "duplicate key 'name' in case (first at 3:5)",
                  "duplicate key in a case");
  expect_err("flexzoo: 1\nflexzoo: 1\ncases: []\n",
             "t.yaml:2:1: ", "duplicate key 'flexzoo' at top level",
             "duplicate top key");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, params: {r: 1, r: 2.385}}\n",
             "t.yaml:4:42: ", "duplicate key 'r' in hinge.params",
             "duplicate hinge parameter");
  expect_err("flexzoo: 1\ncases:\n  - {name: leaf, hinge: {plugin: leaf}}\n"
             "  - {name: circ, hinge: {plugin: circular}}\n"
             "  - {name: leaf, hinge: {plugin: circular}}\n",
             "t.yaml:5:5: ", "duplicate case name 'leaf' (first at 3:5)",
             "duplicate case names");
  expect_err("flexzoo: 1\ncases:\n  - {name: Leaf, hinge: {plugin: leaf}}\n"
             "  - {name: lEAF, hinge: {plugin: leaf}}\n",
             "t.yaml:4:5: ", "only in letter case",
             "case names differing only in letter case");
  expect_err("flexzoo: 2\ncases: []\n",
             "t.yaml:1:10: ", "unsupported schema version 2",
             "schema version 2");
  expect_err("flexzoo: 1.0\ncases: []\n", "t.yaml:1:10: ", "must be an integer",
             "schema version 1.0");
  expect_err("cases:\n  - {name: a, hinge: {plugin: leaf}}\n",
             "t.yaml:1:1: ", "missing required key 'flexzoo'",
             "missing schema version");
  expect_err("flexzoo: 1\ndefaults: {}\n",
             "t.yaml:1:1: ", "missing required key 'cases'", "missing cases");
  expect_err("flexzoo: 1\ncases: []\n",
             "t.yaml:2:8: ", "cases must be a non-empty sequence",
             "empty cases");
  expect_err("flexzoo: 1\ncases: {name: a}\n",
             "t.yaml:2:8: ", "cases must be a sequence, not a mapping",
             "cases as a mapping");
  expect_err("flexzoo: 1\ncases:\n  - leaf\n",
             "t.yaml:3:5: ", "each case must be a mapping", "case as a scalar");
  expect_err("flexzoo: 1\ncases:\n  - hinge: {plugin: leaf}\n"
             "    drive: {to: 45.5}\n",
             "t.yaml:3:5: ", "missing required key 'name'",
             "case without name");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n    drive: {to: 45.5}\n",
             "t.yaml:3:5: ", "case 'a' is missing required key 'hinge'",
             "case without hinge");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n    hinge: {params: {r: 1}}\n",
             "t.yaml:4:12: ", "hinge is missing required key 'plugin'",
             "hinge without plugin");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n    hinge: leaf\n",
             "t.yaml:4:12: ", "hinge must be a mapping", "hinge as a scalar");
  expect_err("- 1\n- 2\n", "t.yaml:1:1: ", "must be a mapping",
             "top level a sequence");
  expect_err("flexzoo: 1\ndefaults: [material]\ncases: []\n",
             "t.yaml:2:11: ", "defaults must be a mapping, not a sequence",
             "defaults as a sequence");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf}\n    description: {x: 1}\n",
             "t.yaml:5:18: ", "description must be a string",
             "description as a mapping");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf}\n    [x]: 1\n",
             "t.yaml:5:5: ", "mapping keys must be strings",
             "sequence as a mapping key");
}

static void test_type_errors(void) {
  expect_case_err("    material: {E: abc}\n",
                  "t.yaml:5:19: ", "material.E must be a number (got 'abc')",
                  "string where a number is expected");
  expect_case_err("    material: {E: \"20000\"}\n", "t.yaml:5:19: ",
                  "material.E must be a number, not a quoted string",
                  "quoted number is a string");
  expect_case_err("    material:\n      E: {a: 1}\n",
                  "t.yaml:6:10: ", "material.E must be a number, not a mapping",
                  "mapping where a scalar is expected");
  expect_case_err("    material: [2.385]\n",
                  "t.yaml:5:15: ", "material must be a mapping, not a sequence",
                  "sequence where a mapping is expected");
  expect_case_err("    section: {depth: 2.385mm}\n", "t.yaml:5:22: ",
                  "section.depth must be a number (got '2.385mm')",
                  "number with trailing garbage");
  expect_case_err("    section: {depth: 0x1A}\n",
                  "t.yaml:5:22: ", "must be a number (got '0x1A')",
                  "hexadecimal number");
  expect_case_err("    material: {nu: .nan}\n", "t.yaml:5:20: ",
                  "material.nu must be a finite number (got '.nan')",
                  "NaN number");
  expect_case_err("    material: {E: .inf}\n", "t.yaml:5:19: ",
                  "material.E must be a finite number (got '.inf')",
                  "infinite number");
  expect_case_err("    material: {E: 1e999}\n",
                  "t.yaml:5:19: ", "number '1e999' is out of range",
                  "overflowing number");
  expect_case_err("    discretization: {degree: 3.5}\n", "t.yaml:5:30: ",
                  "discretization.degree must be an integer (got '3.5')",
                  "fraction where an integer is expected");
  expect_case_err("    solver: {max_iterations: 99999999999}\n",
                  "t.yaml:5:30: ", "is out of range", "integer overflow");
  expect_case_err("    output: {plots: yes}\n", "t.yaml:5:21: ",
                  "output.plots must be true or false (got 'yes')",
                  "boolean written yes");
  expect_case_err("    output: {plots: \"true\"}\n", "t.yaml:5:21: ",
                  "output.plots must be true or false, not a quoted string",
                  "quoted boolean");
  expect_case_err("    output: {formats: csv}\n",
                  "t.yaml:5:23: ", "output.formats must be a sequence",
                  "formats as a scalar");
  expect_case_err("    solver: {kind: [static]}\n",
                  "t.yaml:5:20: ", "solver.kind must be a name, not a sequence",
                  "sequence where a name is expected");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, params: {ratio: big}}\n",
             "t.yaml:4:43: ", "hinge parameter 'ratio' must be a number",
             "hinge parameter not a number");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, params: {ratio: \"2.385\"}}\n",
             "t.yaml:4:43: ", "not a quoted string", "hinge parameter quoted");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, params: [ratio]}\n",
             "t.yaml:4:35: ", "hinge.params must be a mapping",
             "hinge params as a sequence");
  expect_err("flexzoo: \"1\"\ncases: []\n",
             "t.yaml:1:10: ", "not a quoted string", "schema version quoted");
  expect_err("flexzoo: 1\ncases:\n  - name: !!str a\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "tags are not supported", "YAML tag");
}

static void test_range_errors(void) {
  expect_case_err("    material: {E: -2.385}\n",
                  "t.yaml:5:19: ", "material.E must be > 0 (got -2.385)",
                  "E <= 0");
  expect_case_err("    material: {E: 0}\n",
                  "t.yaml:5:19: ", "material.E must be > 0", "E == 0");
  expect_case_err("    material: {density: 0}\n",
                  "t.yaml:5:25: ", "material.density must be > 0",
                  "density <= 0");
  expect_case_err("    material: {nu: 0.5}\n",
                  "t.yaml:5:20: ", "material.nu must be in (-1, 0.5) (got 0.5)",
                  "nu = 0.5");
  expect_case_err("    material: {nu: -1.25}\n",
                  "t.yaml:5:20: ", "material.nu must be in (-1, 0.5)",
                  "nu < -1");
  expect_case_err("    section: {depth: -0.5}\n",
                  "t.yaml:5:22: ", "section.depth must be > 0", "depth <= 0");
  expect_case_err("    discretization: {degree: 1}\n", "t.yaml:5:30: ",
                  "discretization.degree must be between 2 and 10 (got 1)",
                  "degree < 2");
  expect_case_err("    discretization: {degree: 11, control_points: 40}\n",
                  "t.yaml:5:30: ", "between 2 and 10 (got 11)", "degree > 10");
  expect_case_err("    discretization: {control_points: 10001}\n",
                  "t.yaml:5:38: ",
                  "discretization.control_points must be between 3 and 10000",
                  "control_points > 10000");
  expect_case_err("    discretization: {quadrature: 0}\n", "t.yaml:5:34: ",
                  "discretization.quadrature must be between 1 and 20",
                  "quadrature < 1");
  expect_case_err("    discretization: {quadrature: 21}\n",
                  "t.yaml:5:34: ", "between 1 and 20 (got 21)",
                  "quadrature > 20");
  expect_case_err("    discretization: {control_points: 6, degree: 7}\n",
                  "t.yaml:5:22: ",
                  "control_points (6) must be greater than "
                  "discretization.degree (7)",
                  "control_points <= degree, degree set in the case");
  expect_case_err("    discretization: {degree: 4, control_points: 4}\n",
                  "t.yaml:5:33: ", "control_points (4) must be greater",
                  "control_points <= degree, both set in the case");
  expect_err("flexzoo: 1\ndefaults:\n  discretization: {degree: 6, "
             "control_points: 6}\n"
             "cases:\n  - name: b\n    hinge: {plugin: leaf}\n",
             "t.yaml:5:5: ", "case 'b': discretization.control_points (6)",
             "control_points <= degree from defaults, at the case");
  expect_case_err("    drive: {from: 90}\n",
                  "t.yaml:5:13: ", "drive.from and drive.to are both 90 deg",
                  "from == to, from set in the case");
  expect_err("flexzoo: 1\ndefaults:\n  drive: {from: 12.5, to: 12.5}\n"
             "cases:\n  - name: b\n    hinge: {plugin: leaf}\n",
             "t.yaml:5:5: ", "both 12.5 deg", "from == to from defaults");
  expect_case_err("    drive: {from: -3600.5}\n",
                  "t.yaml:5:19: ", "drive.from must be in [-3600, 3600]",
                  "|from| > 3600");
  expect_case_err("    drive: {to: 3601}\n", "t.yaml:5:17: ",
                  "drive.to must be in [-3600, 3600] (got 3601)",
                  "|to| > 3600");
  expect_case_err("    drive: {duration: 0}\n",
                  "t.yaml:5:23: ", "drive.duration must be > 0",
                  "duration <= 0");
  expect_case_err("    solver: {tolerance: 0}\n",
                  "t.yaml:5:25: ", "solver.tolerance must be in (0, 0.01]",
                  "tolerance = 0");
  expect_case_err("    solver: {tolerance: 0.0125}\n", "t.yaml:5:25: ",
                  "solver.tolerance must be in (0, 0.01] (got 0.0125)",
                  "tolerance > 1e-2");
  expect_case_err("    solver: {max_iterations: 0}\n", "t.yaml:5:30: ",
                  "solver.max_iterations must be between 1 and 1000",
                  "max_iterations < 1");
  expect_case_err("    solver: {max_iterations: 1001}\n",
                  "t.yaml:5:30: ", "between 1 and 1000 (got 1001)",
                  "max_iterations > 1000");
  expect_case_err("    solver: {max_step: -2.385}\n",
                  "t.yaml:5:24: ", "solver.max_step must be > 0",
                  "max_step <= 0");
  expect_case_err("    output: {every: 0}\n",
                  "t.yaml:5:21: ", "output.every must be > 0", "every <= 0");
  expect_case_err("    output: {quantities: []}\n",
                  "t.yaml:5:26: ", "output.quantities must not be empty",
                  "empty quantities");
  expect_case_err("    output: {formats: []}\n",
                  "t.yaml:5:23: ", "output.formats must not be empty",
                  "empty formats");
  expect_case_err(
      "    output: {quantities: [torque, torqe]}\n",
      "t.yaml:5:35: ", "unknown quantity 'torqe' (did you mean 'torque'?)",
      "unknown quantity");
  expect_case_err("    output: {quantities: [torque, torque]}\n",
                  "t.yaml:5:35: ", "duplicate quantity 'torque'",
                  "duplicate quantity");
  expect_case_err("    output: {formats: [csv, xml]}\n", "t.yaml:5:29: ",
                  "unknown format 'xml' (expected one of: csv, json)",
                  "unknown format");
  expect_case_err("    solver: {kind: dinamic}\n", "t.yaml:5:20: ",
                  "unknown solver kind 'dinamic' (did you mean 'dynamic'?)",
                  "unknown solver kind");
  expect_case_err("    drive: {profile: sine}\n",
                  "t.yaml:5:22: ", "unknown drive profile 'sine'",
                  "unknown profile");
  expect_case_err("    discretization: {knots: random}\n", "t.yaml:5:29: ",
                  "unknown knots value 'random' (expected one of: uniform, "
                  "graded)",
                  "unknown knots");
  expect_case_err("    model: {junctions: elastik}\n", "t.yaml:5:24: ",
                  "unknown junctions 'elastik' (did you mean 'elastic'?)",
                  "unknown junctions");
  expect_case_err("    model: {section: plane}\n", "t.yaml:5:22: ",
                  "unknown section model 'plane'", "unknown section model");
  expect_case_err("    model: {notch: elastic}\n", "t.yaml:5:20: ",
                  "unknown notch model 'elastic' (expected one of: beam, elasticity)",
                  "unknown notch model");
}

static void test_name_errors(void) {
  char big[256], buf[1024];
  expect_err("flexzoo: 1\ncases:\n  - name: ../evil\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "case name '../evil' is not a safe file name",
             "case name ../evil");
  expect_err("flexzoo: 1\ncases:\n  - name: a/b\n    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "case name 'a/b' is not a safe file name",
             "case name a/b");
  expect_err("flexzoo: 1\ncases:\n  - name: .hidden\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "must not start with '.'", "case name .hidden");
  expect_err("flexzoo: 1\ncases:\n  - name: \"\"\n    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "case name must not be empty", "empty case name");
  expect_err("flexzoo: 1\ncases:\n  - name: \"a\\0b\"\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "case name must not contain NUL",
             "case name with a NUL");
  memset(big, 'x', FZ_NAME_MAX);
  big[FZ_NAME_MAX] = '\0';
  snprintf(buf, sizeof buf,
           "flexzoo: 1\ncases:\n  - name: %s\n    hinge: {plugin: leaf}\n",
           big);
  expect_err(buf, "t.yaml:3:11: ", "longer than 63 characters",
             "case name too long");
  snprintf(buf, sizeof buf,
           "flexzoo: 1\ncases:\n  - name: a\n    hinge: {plugin: %s}\n", big);
  expect_err(buf, "t.yaml:4:21: ", "plugin name", "plugin name too long");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: ../lib/evil}\n",
             "t.yaml:4:21: ", "plugin name '../lib/evil' is not valid",
             "plugin name with a path");
  {
    char many[2048];
    size_t o = 0;
    o += (size_t)snprintf(many + o, sizeof many - o,
                          "flexzoo: 1\ncases:\n  - name: a\n"
                          "    hinge:\n      plugin: leaf\n      params:\n");
    for (int i = 0; i <= FZ_MAX_PARAMS; ++i)
      o += (size_t)snprintf(many + o, sizeof many - o, "        p%d: 2.385\n",
                            i);
    expect_err(many, "t.yaml:39:9: ", "too many hinge parameters (at most 32)",
               "more than FZ_MAX_PARAMS params");
  }
  snprintf(buf, sizeof buf,
           "flexzoo: 1\ncases:\n  - name: a\n"
           "    hinge: {plugin: leaf, params: {%s: 1}}\n",
           big);
  expect_err(buf, "t.yaml:4:36: ", "hinge parameter name",
             "param name too long");
}

/* Inputs written to break a parser. */
static void test_hostile(void) {
  char *s;
  size_t n;

  /* 200 nested flow sequences: the 32nd '[' is the 33rd level. */
  s = malloc(512);
  if (s) {
    n = (size_t)snprintf(s, 512, "flexzoo: 1\ncases: ");
    for (int i = 0; i < 200; ++i)
      s[n++] = '[';
    for (int i = 0; i < 200; ++i)
      s[n++] = ']';
    s[n] = '\0';
  }
  expect_err(s ? s : "", "t.yaml:2:39: ", "nesting too deep", "200 nested [");
  free(s);

  /* The same depth in block style. */
  s = malloc(20000);
  if (s) {
    n = (size_t)snprintf(s, 20000, "flexzoo: 1\n");
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < i; ++j)
        s[n++] = ' ';
      n += (size_t)snprintf(s + n, 20000 - n, "k%d:\n", i);
    }
    s[n] = '\0';
  }
  expect_err(s ? s : "", "t.yaml:34:33: ", "nesting too deep",
             "40 nested block mappings");
  free(s);

  expect_err("flexzoo: 1\ncases:\n  - &c {name: a, hinge: {plugin: leaf}}\n"
             "  - *c\n",
             "t.yaml:4:5: ", "aliases are not supported", "a plain alias");
  expect_err("a: &a [\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\"]\n"
             "b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\n"
             "c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]\n"
             "d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]\n"
             "e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]\n"
             "f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]\n"
             "g: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]\n"
             "h: &h [*g,*g,*g,*g,*g,*g,*g,*g,*g]\n"
             "i: &i [*h,*h,*h,*h,*h,*h,*h,*h,*h]\n",
             "t.yaml:2:8: ", "aliases are not supported",
             "billion laughs alias bomb");
  expect_err("flexzoo: 1\n<<: *base\ncases: []\n",
             "t.yaml:2:5: ", "aliases are not supported", "merge key alias");

  /* A 1 MB scalar, and one just over the limit. */
  n = 1u << 20;
  s = malloc(n + 64);
  if (s) {
    size_t o = (size_t)snprintf(s, 64, "flexzoo: 1\ncases:\n  - name: ");
    memset(s + o, 'x', n);
    s[o + n] = '\n';
    s[o + n + 1] = '\0';
  }
  expect_err(s ? s : "", "t.yaml:3:11: ", "scalar too long (1048576 bytes",
             "1 MB scalar");
  if (s) {
    size_t o = strlen("flexzoo: 1\ncases:\n  - name: ");
    memcpy(s + o + 4097, "\n", 2);
  }
  expect_err(s ? s : "", "t.yaml:3:11: ", "scalar too long (4097 bytes",
             "4097-byte scalar");
  free(s);

  expect_err("flexzoo: 1\ncases:\n\t- name: a\n",
             "t.yaml:3:1: ", "tabs cannot be used for indentation",
             "tab in indentation");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n    hinge:\n\t  plugin: leaf\n",
             "t.yaml:5:1: ", "tabs cannot be used",
             "tab in nested indentation");
  expect_err("flexzoo: 1\ncases:\n  - name: caf\xc3\xa9\xff\xfe\n",
             "t.yaml:3:15: ", "invalid leading UTF-8 octet (byte 0xff)",
             "invalid UTF-8 bytes");
  expect_err("flexzoo: 1\ncases:\n  - name: \xe2\x82\n",
             "t.yaml:3:12: ", "invalid trailing UTF-8 octet",
             "truncated UTF-8 sequence");
  expect_err("", "t.yaml:1:1: ", "empty scenario", "empty input");
  expect_err("# nothing here\n\n   \n# at all\n",
             "t.yaml:1:1: ", "empty scenario", "comments only");
  expect_err("---\n...\n", "t.yaml:1:1: ", "empty scenario", "empty document");
  {
    static const char garbage[] = "\x7f\x45\x4c\x46\x02\x01\x01\x00\x00\x00"
                                  "\x03\x00\x3e\x00\x01\x00\x00\x00\x60\x10";
    expect_err_n(garbage, sizeof garbage - 1,
                 "t.yaml:1:1: ", "control characters are not allowed",
                 "binary garbage (ELF)");
  }
  {
    static const char nul[] = "flexzoo: 1\ncases: [\0]\n";
    expect_err_n(nul, sizeof nul - 1,
                 "t.yaml:2:9: ", "control characters are not allowed",
                 "NUL byte");
  }
  expect_err("\xc3\x28\xa0\xa1 ]]]: {{{ \"\n", "t.yaml:1:", "UTF-8",
             "garbage: invalid UTF-8");
  expect_err("]]] ::: {{{\n", "t.yaml:1:1: ", "did not find expected node",
             "garbage: unbalanced flow");
  expect_err("flexzoo: 1\ncases:\n  - name: \"unterminated\n",
             "t.yaml:4:1: ", "found unexpected end of stream",
             "unterminated quoted string");
  expect_err("flexzoo: 1\ncases: [a]\n---\nflexzoo: 1\n",
             "t.yaml:3:1: ", "only one YAML document", "two documents");
  expect_err("just a scalar\n", "t.yaml:1:1: ", "a scenario must be a mapping",
             "top level a scalar");
  {
    /* Many cases in one file stay quick and are bounded. */
    size_t cap = 5000 * 48 + 64, o;
    s = malloc(cap);
    if (s) {
      o = (size_t)snprintf(s, cap, "flexzoo: 1\ncases:\n");
      for (int i = 0; i < 4097; ++i)
        o += (size_t)snprintf(s + o, cap - o,
                              "- {name: c%d, hinge: {plugin: leaf}}\n", i);
    }
    expect_err(s ? s : "", "t.yaml:4099:3: ", "too many cases (at most 4096)",
               "more than 4096 cases");
    free(s);
  }

  {
    fz_scenario *sc = fz_scenario_parse("t.yaml", "flexzoo: [", 10, NULL);
    tap_ok(sc == NULL, "a NULL error pointer is fine");
    sc = fz_scenario_parse(NULL, NULL, 0, NULL);
    tap_ok(sc == NULL, "NULL text is an empty scenario");
  }
}

static void test_load_errors(void) {
  fz_error err = {0, ""};
  fz_scenario *s = fz_scenario_load("/nonexistent/dir/x.yaml", &err);
  tap_ok(s == NULL &&
             strcmp(err.msg, "/nonexistent/dir/x.yaml: cannot open: No such "
                             "file or directory") == 0,
         "unreadable file: \"%s\"", err.msg);
  s = fz_scenario_load("/", &err);
  tap_ok(s == NULL && strstr(err.msg, "/: cannot") == err.msg,
         "directory: \"%s\"", err.msg);
  {
    /* A sparse file: 17 MiB on paper, nothing on disk. */
    const char *tmp = getenv("TMPDIR");
    char path[4096];
    int fd;
    snprintf(path, sizeof path, "%s/t-scenario-XXXXXX",
             tmp && *tmp ? tmp : "/tmp");
    fd = mkstemp(path);
    int made = fd >= 0 && ftruncate(fd, (off_t)(17 << 20)) == 0;
    if (fd >= 0)
      close(fd);
    err.msg[0] = '\0';
    s = made ? fz_scenario_load(path, &err) : NULL;
    tap_ok(made && s == NULL && strstr(err.msg, "larger than 16 MiB"),
           "17 MiB file: \"%s\"", err.msg);
    if (fd >= 0)
      unlink(path);
  }
}

/* The decimal point of a scenario is '.', whatever the locale. */
static void test_locale(void) {
  const char *loc = setlocale(LC_NUMERIC, "de_DE.UTF-8");
  if (!loc)
    loc = setlocale(LC_NUMERIC, "fr_FR.UTF-8");
  if (!loc) {
    tap_ok(1, "numbers in a comma locale # SKIP no de_DE/fr_FR locale");
  } else {
    fz_error err = {0, ""};
    fz_scenario *s = parse("flexzoo: 1\ncases:\n  - name: a\n"
                           "    hinge: {plugin: leaf}\n"
                           "    material: {E: 2385.125}\n",
                           &err);
    tap_ok(s && s->cases[0].material.E == 2385.125, "numbers in locale %s (%s)",
           loc, err.msg);
    fz_scenario_free(s);
  }
  setlocale(LC_NUMERIC, "C");
}

/* Hostile inputs beyond test_hostile (issue 7): multi-megabyte scalars and
 * keys, a million nodes, more number, duplicate, UTF-8 and file-name
 * cases, files on disk, and the findings of the fuzzer (tests/fuzz). Each
 * must fail at FILE:LINE:COL quickly; the slowest takes 0.7 s and 110 MB. */
static char *repeat(const char *head, const char *unit, size_t n,
                    const char *tail) {
  size_t hl = strlen(head), ul = strlen(unit), tl = strlen(tail);
  char *s = malloc(hl + ul * n + tl + 1), *p;
  if (!s)
    return NULL;
  memcpy(s, head, hl);
  p = s + hl;
  for (size_t i = 0; i < n; ++i, p += ul)
    memcpy(p, unit, ul);
  memcpy(p, tail, tl + 1);
  return s;
}

static void expect_big(char *s, const char *prefix, const char *part,
                       const char *what) {
  expect_err(s ? s : "", prefix, part, what);
  free(s);
}

static void write_file(const char *path, const char *data, size_t len) {
  FILE *f = fopen(path, "wb");
  if (f) {
    fwrite(data, 1, len, f);
    fclose(f);
  }
}

static void test_hostile_more(void) {
  /* Sizes. */
  expect_big(repeat("flexzoo: 1\ncases:\n  - name: \"", "x", 5000000, "\"\n"),
             "t.yaml:3:11: ", "scalar too long (5000000 bytes",
             "5 MB double-quoted scalar");
  expect_big(repeat("flexzoo: 1\ncases:\n  - name: |\n",
                    "      xxxxxxxxxxxxxxx\n", 200000, ""),
             "t.yaml:3:11: ", "scalar too long (3200000 bytes",
             "3 MB literal block scalar");
  expect_big(repeat("flexzoo: 1\n", "k", 2000000, ": 1\n"),
             "t.yaml:2:", "could not find expected ':'", "2 MB mapping key");
  expect_big(repeat("flexzoo: 1\ncases: [", "1,", 1100000, "]\n"),
             "t.yaml:2:", "scenario too large (more than 1048576 YAML nodes)",
             "1.1 million nodes");
  expect_big(repeat("flexzoo: 1\ncases: ", "[", 5000000, "\n"),
             "t.yaml:2:39: ", "nesting too deep", "5 million open brackets");
  expect_big(repeat("flexzoo: 1\ncases:\n  - name: a\n    hinge: {plugin: leaf}"
                    "\n    material: {",
                    "E: 2.385, ", 100000, "}\n"),
             "t.yaml:5:26: ", "duplicate key 'E' in material (first at 5:16)",
             "100000 copies of one key");

  /* Anchors without aliases are harmless; aliases anywhere are refused. */
  {
    fz_error err = {0, ""};
    fz_scenario *s = parse("flexzoo: 1\ncases:\n"
                           "  - &c {name: a, hinge: &h {plugin: leaf}}\n",
                           &err);
    tap_ok(s != NULL, "anchors without aliases parse (%s)", err.msg);
    fz_scenario_free(s);
  }
  expect_err("flexzoo: 1\ncases:\n  - {name: a, hinge: {plugin: leaf}}\n"
             "*k : 1\n",
             "t.yaml:4:1: ", "aliases are not supported", "alias as a key");
  expect_err("flexzoo: &v 1\ncases:\n  - {name: a, hinge: {plugin: leaf}}\n"
             "  - {name: b, hinge: {plugin: leaf}, drive: {to: *v}}\n",
             "t.yaml:4:50: ", "aliases are not supported", "alias of a scalar");

  /* Numbers. */
  expect_case_err("    drive: {from: -1e999}\n",
                  "t.yaml:5:19: ", "number '-1e999' is out of range",
                  "negative overflow");
  expect_case_err("    section: {depth: 1e-999}\n",
                  "t.yaml:5:22: ", "section.depth must be > 0 (got 1e-999)",
                  "underflow to zero");
  expect_case_err("    drive: {to: nan}\n", "t.yaml:5:17: ",
                  "drive.to must be a finite number (got 'nan')",
                  "NaN spelled nan");
  expect_case_err("    drive: {from: -.Inf}\n",
                  "t.yaml:5:19: ", "must be a finite number (got '-.Inf')",
                  "-.Inf");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, params: {thickness: .NaN}}\n",
             "t.yaml:4:47: ", "hinge parameter 'thickness' must be a finite",
             "hinge parameter NaN");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, params: {thickness: -2e400}}\n",
             "t.yaml:4:47: ", "is out of range", "hinge parameter overflow");
  expect_err("flexzoo: 1e999\ncases: []\n",
             "t.yaml:1:10: ", "must be an integer", "schema version 1e999");
  expect_case_err("    discretization: {degree: 4294967299}\n",
                  "t.yaml:5:30: ", "is out of range",
                  "integer that wraps to 3 in 32 bits");

  /* Duplicates. */
  expect_err("flexzoo: 1\ndefaults: {drive: {to: 1}, drive: {to: 2}}\n"
             "cases: [{name: a, hinge: {plugin: leaf}}]\n",
             "t.yaml:2:28: ",
             "duplicate key 'drive' in defaults (first at "
             "2:12)",
             "duplicate section in defaults");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, plugin: circular}\n",
             "t.yaml:4:27: ", "duplicate key 'plugin' in hinge",
             "duplicate key in hinge");

  /* Encodings. */
  expect_err("flexzoo: 1\ncases:\n  - name: \xc0\xaf\n",
             "t.yaml:3:11: ", "invalid length of a UTF-8 sequence",
             "overlong UTF-8 '/'");
  expect_err("flexzoo: 1\ncases:\n  - name: \xed\xa0\x80\n",
             "t.yaml:3:11: ", "invalid Unicode character (U+D800)",
             "UTF-8 surrogate");
  expect_err("flexzoo: 1\ncases:\n  - name: a\x01\n",
             "t.yaml:3:12: ", "control characters are not allowed (U+0001)",
             "raw ^A");
  expect_err("flexzoo: 1\ncases:\n  - name: \"a\\Nb\"\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "case name 'a\\u0085b' is not a safe file name",
             "a NEL escape, shown escaped");
  expect_err("flexzoo: 1\ncases:\n  - name: a\n"
             "    hinge: {plugin: leaf, params: {\"t\\e[2J\": 1}}\n",
             "t.yaml:4:36: ",
             "hinge parameter name 't\\x1b[2J' must not contain control",
             "terminal escape in a parameter name");

  /* Names that would leave the output directory. */
  expect_err("flexzoo: 1\ncases:\n  - name: /etc/passwd\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "'/etc/passwd' is not a safe file name",
             "absolute case name");
  expect_err("flexzoo: 1\ncases:\n  - name: ..\n    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "must not start with '.'", "case name ..");
  expect_err("flexzoo: 1\ncases:\n  - name: \"..\\\\evil\"\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "is not a safe file name", "case name ..\\evil");
  expect_err("flexzoo: 1\ncases:\n  - name: a\xe2\x88\x95"
             "b\n"
             "    hinge: {plugin: leaf}\n",
             "t.yaml:3:11: ", "is not a safe file name",
             "case name with a Unicode division slash");

  /* Fuzzer findings: positions stay inside the file. */
  expect_err("flexzoo: 1\nflexzoo: 1\ncases: []\nnull",
             "t.yaml:4:5: ", "could not find expected ':'",
             "end of a file without a final newline");
  expect_err("flexzoo: 1\ncases: [", "t.yaml:2:9: ", "did not find expected",
             "unclosed flow sequence at the end");

  /* Files on disk: empty and binary. */
  {
    const char *tmp = getenv("TMPDIR");
    char path[4096];
    unsigned char bin[4096];
    fz_error err = {0, ""};
    fz_scenario *s;
    int fd;
    snprintf(path, sizeof path, "%s/t-scenario-XXXXXX",
             tmp && *tmp ? tmp : "/tmp");
    fd = mkstemp(path);
    if (fd >= 0)
      close(fd);
    s = fd >= 0 ? fz_scenario_load(path, &err) : NULL;
    tap_ok(fd >= 0 && s == NULL && strncmp(err.msg, path, strlen(path)) == 0 &&
               strstr(err.msg, ":1:1: empty scenario"),
           "empty file: \"%s\"", err.msg);
    for (size_t i = 0; i < sizeof bin; ++i)
      bin[i] = (unsigned char)((i * 2654435761u) >> 13);
    if (fd >= 0)
      write_file(path, (const char *)bin, sizeof bin);
    err.msg[0] = '\0';
    s = fd >= 0 ? fz_scenario_load(path, &err) : NULL;
    tap_ok(fd >= 0 && s == NULL && strncmp(err.msg, path, strlen(path)) == 0 &&
               err.msg[strlen(path)] == ':' &&
               err.msg[strlen(path) + 1] >= '1' &&
               err.msg[strlen(path) + 1] <= '9',
           "binary file: \"%s\"", err.msg);
    if (fd >= 0)
      unlink(path);
  }
}

/* Every error of a file (flexzoo check), each at its place, the first one
 * also what fz_scenario_load says. */
static void test_all_errors(void) {
  static const char text[] = "flexzoo: 1\n"
                             "defaults:\n"
                             "  material: {E: -3}\n"
                             "cases:\n"
                             "  - name: a\n"
                             "    hinge: {plugin: leaf}\n"
                             "    drive: {to: abc, frm: 3}\n"
                             "  - name: b\n"
                             "    hinge: {plugin: leaf}\n"
                             "  - name: c\n"
                             "    hinge: {plugin: leaf}\n"
                             "    solver: {tolerance: 5}\n"
                             "  - name: b\n"
                             "    hinge: {plugin: leaf}\n";
  const char *tmp = getenv("TMPDIR");
  char path[4096];
  fz_error errs[FZ_CHECK_MAX_ERRORS], first = {0, ""}, two[2];
  int fd, n = -1, n2 = -1;
  snprintf(path, sizeof path, "%s/t-scenario-XXXXXX",
           tmp && *tmp ? tmp : "/tmp");
  fd = mkstemp(path);
  if (fd >= 0) {
    close(fd);
    write_file(path, text, sizeof text - 1);
    n = fz_scenario_errors(path, errs, FZ_CHECK_MAX_ERRORS);
    n2 = fz_scenario_errors(path, two, 2);
    fz_scenario_free(fz_scenario_load(path, &first));
  }
  tap_ok(n == 5 && strstr(errs[0].msg, ":3:17: material.E must be > 0") &&
             strstr(errs[1].msg, ":7:17: drive.to must be a number") &&
             strstr(errs[2].msg, ":7:22: unknown key 'frm' in drive") &&
             strstr(errs[3].msg, ":12:25: solver.tolerance must be in") &&
             strstr(errs[4].msg, ":13:5: duplicate case name 'b'"),
         "every error of a file, in order: %d (%s ... %s)", n,
         n > 0 ? errs[0].msg : "", n > 4 ? errs[4].msg : "");
  tap_ok(strcmp(first.msg, n > 0 ? errs[0].msg : "?") == 0 && n2 == 2,
         "the first is fz_scenario_load's; at most as many as asked for (%d)",
         n2);
  if (fd >= 0)
    unlink(path);
}

int main(void) {
  tap_plan(164 + 35);
  test_all_errors();
  test_share();
  test_defaults();
  test_merge();
  test_structure_errors();
  test_type_errors();
  test_range_errors();
  test_name_errors();
  test_hostile();
  test_load_errors();
  test_locale();
  test_hostile_more();
  return tap_done();
}
