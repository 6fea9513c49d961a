/* Plugins that misbehave (tests/plugin/hostile): a failing build callback,
 * constraints that leave a degree of freedom free or say the same thing
 * twice (named before the first solve, also by the CLI), thickness laws
 * that are NaN or not positive somewhere, and builds that misuse the
 * builder API. Every one must end in a clear error, never a crash or a
 * generic solver failure. The plan is printed at the end. */
#include <config.h>

/* setenv, mkdtemp. */
#if !defined(_GNU_SOURCE) && !defined(_XOPEN_SOURCE)
#define _XOPEN_SOURCE 700
#endif

#include <flexzoo/flexzoo.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../caserun.h"
#include "../tap.h"

#define PATH_LEN 4096

static char top[PATH_LEN];     /* $FZ_TOP_BUILDDIR */
static char hostile[PATH_LEN]; /* the misbehaving modules */
static fz_registry *reg;

static const fz_material mat = {20000.0, 0.45, 1.2e-9};
static const fz_discretization paper = {6, 3, 4, FZ_KNOTS_UNIFORM};

static const fz_hinge_type *hinge(const char *name) {
  const fz_plugin_entry *e = fz_registry_find(reg, name);
  return e ? e->type : NULL;
}

/* Build hinge @p name in @p mode; returns the model (or NULL, err set). */
static fz_model *build(const char *name, int mode,
                       const fz_discretization *disc, fz_error *err) {
  const fz_hinge_type *t = hinge(name);
  const double p[1] = {mode};
  err->status = 0;
  err->msg[0] = '\0';
  if (!t) {
    fz_error_set(err, -1, "module %s not loaded", name);
    return NULL;
  }
  return fz_model_new(t, p, &mat, 1.0, disc, err);
}

/* The build fails with a message that contains every one of the
 * NULL-terminated strings that follow @p what. */
static void refused(const char *name, int mode, const fz_discretization *disc,
                    const char *what, ...) {
  fz_error err;
  fz_model *m = build(name, mode, disc, &err);
  int pass = m == NULL && err.status < 0;
  va_list ap;
  const char *part;
  va_start(ap, what);
  while ((part = va_arg(ap, const char *)) != NULL)
    pass &= strstr(err.msg, part) != NULL;
  va_end(ap);
  tap_ok(pass, "%s mode %d, %s: \"%s\"", name, mode, what, err.msg);
  fz_model_free(m);
}

static void accepted(const char *name, int mode, const fz_discretization *disc,
                     const char *what) {
  fz_error err;
  fz_model *m = build(name, mode, disc, &err);
  tap_ok(m != NULL, "%s mode %d, %s (%s)", name, mode, what,
         m ? "built" : err.msg);
  fz_model_free(m);
}

static void load_modules(void) {
  static const char *const files[] = {"build_error", "free_dof", "redundant",
                                      "bad_thickness", "bad_builder"};
  fz_error err;
  reg = fz_registry_new(&err);
  for (size_t i = 0; i < sizeof files / sizeof files[0]; ++i) {
    char path[PATH_LEN];
    int rc;
    tap_sfmt(path, sizeof path, "%s/%s.la", hostile, files[i]);
    rc = reg ? fz_registry_load_file(reg, path, &err) : -1;
    tap_ok(rc == 0, "load %s (%s)", files[i], rc == 0 ? "ok" : err.msg);
  }
}

/* (a) The build callback fails. */
static void test_build_error(void) {
  fz_error err;
  fz_model *m = build("build-error", 0, &paper, &err);
  tap_ok(m == NULL && err.status < 0 &&
             strcmp(err.msg, "hinge 'build-error': the flux capacitor is not "
                             "charged") == 0,
         "plugin's message passed through, prefixed by the hinge: \"%s\"",
         err.msg);
  fz_model_free(m);
  refused("build-error", 1, &paper, "no message: a generic one",
          "hinge 'build-error': ", "build callback failed without a message",
          NULL);
  m = build("build-error", 2, &paper, &err);
  tap_ok(m == NULL && strncmp(err.msg, "hinge 'build-error': xxx", 24) == 0 &&
             strlen(err.msg) == sizeof err.msg - 1,
         "a message that fills the buffer keeps the prefix and is cut "
         "(%zu bytes)",
         strlen(err.msg));
  fz_model_free(m);
}

/* (b) Free degrees of freedom and redundant constraints, named. */
static void test_structure(void) {
  const fz_discretization fine = {40, 5, 6, FZ_KNOTS_GRADED};
  fz_error err;
  fz_model *m;
  const char *p;
  int joins = 0;

  refused("free-dof", 0, &paper, "a spline clamped at one end only",
          "hinge 'free-dof': ",
          "body 2 can move freely (it is not attached to enough "
          "splines/constraints)",
          NULL);
  refused("free-dof", 1, &paper, "a second spline attached to nothing",
          "hinge 'free-dof': ",
          "spline Q: control points can move freely (the spline is not "
          "attached to enough bodies/constraints)",
          NULL);
  refused("free-dof", 2, &paper, "a spline held by a point join only",
          "spline Q: control points can move freely", NULL);
  refused("free-dof", 1, &fine, "the same at graded 40/5/6",
          "spline Q: control points can move freely", NULL);
  refused("bad-builder", 13, &paper,
          "a clamp that failed, ignored by the plugin",
          "body 2 can move freely", NULL);

  refused("redundant", 0, &paper, "the same clamp through join + clamp",
          "hinge 'redundant': constraints redundant: ",
          "clamp point of spline Q end 0 on body 2",
          "join point of spline P at 1 and spline Q at 0", NULL);
  refused("redundant", 0, &fine, "the same at graded 40/5/6",
          "constraints redundant: ", "clamp point of spline Q end 0", NULL);
  m = build("redundant", 1, &paper, &err);
  for (p = err.msg; (p = strstr(p, "join point of spline P at 1")); ++p)
    ++joins;
  tap_ok(m == NULL && strstr(err.msg, "constraints redundant: ") && joins == 2,
         "the same rigid join twice: both named (\"%s\")", err.msg);
  fz_model_free(m);

  /* Regular models stay accepted, and too few Gauss points are named. */
  accepted("bad-builder", 4, &paper, "a well-formed leaf at 6/3/4");
  accepted("bad-builder", 4, &fine, "a well-formed leaf at graded 40/5/6");
  {
    const fz_discretization big = {1000, 3, 4, FZ_KNOTS_UNIFORM};
    accepted("bad-builder", 4, &big, "a well-formed leaf at 1000/3/4");
  }
  {
    const fz_discretization q1 = {6, 3, 1, FZ_KNOTS_UNIFORM};
    refused("bad-builder", 4, &q1, "one Gauss point per span",
            "spline P: 3 Gauss points cannot stiffen 6 control points",
            "discretization.quadrature must be at least 2", NULL);
  }
}

/* The value of s0 in "t(S0 mm) = ..." of a thickness message. */
static double message_s0(const char *msg) {
  const char *p = strstr(msg, "t(");
  double s0 = NAN;
  if (p && sscanf(p + 2, "%lf", &s0) != 1)
    s0 = NAN;
  return s0;
}

/* (c) Thickness laws that are NaN or not positive somewhere. */
static void test_thickness(void) {
  const fz_discretization fine = {200, 3, 20, FZ_KNOTS_UNIFORM};
  const fz_discretization graded = {200, 3, 20, FZ_KNOTS_GRADED};
  fz_error err;
  fz_model *m;
  double s0;

  refused("bad-thickness", 1, &paper, "zero at the end",
          "spline P: thickness law gives t(100 mm) = 0 mm", NULL);
  refused("bad-thickness", 2, &paper, "negative on [0.4 L, 0.6 L]",
          "spline P: thickness law gives t(40 mm) = -0.5 mm",
          "positive and finite", NULL);
  refused("bad-thickness", 3, &paper, "infinite near the start",
          "thickness law gives t(0 mm) = inf mm", NULL);

  /* NaN between the 1001 samples: invisible to them, and harmless while no
   * Gauss point falls there (the paper's 12 do not)... */
  accepted("bad-thickness", 0, &paper,
           "NaN on (33.31, 33.39) mm, no Gauss point there");
  /* ... but 200 control points with 20 Gauss points per span put some
   * there: the Gauss-point check names one. */
  m = build("bad-thickness", 0, &fine, &err);
  s0 = message_s0(err.msg);
  tap_ok(m == NULL && strstr(err.msg, "spline P: thickness law gives t(") &&
             strstr(err.msg, "= nan mm") && s0 > 33.31 && s0 < 33.39,
         "NaN between the samples caught at a Gauss point, s0 = %g mm (\"%s\")",
         s0, err.msg);
  fz_model_free(m);
  m = build("bad-thickness", 0, &graded, &err);
  s0 = message_s0(err.msg);
  tap_ok(m == NULL && strstr(err.msg, "spline P: thickness law gives t(") &&
             s0 > 33.31 && s0 < 33.39,
         "the same with graded knots, s0 = %g mm (\"%s\")", s0, err.msg);
  fz_model_free(m);

  /* A NaN nobody evaluates changes nothing. */
  m = build("bad-thickness", 4, &fine, &err);
  tap_ok(m != NULL && isfinite(fz_model_spline_EI(m, 0, 50.0)),
         "NaN at exactly L/3 only: built (%s)", m ? "ok" : err.msg);
  fz_model_free(m);
  accepted("bad-thickness", 5, &graded, "NaN outside [0, L] only");
}

/* (d) Bad arguments to the builder. */
static void test_builder(void) {
  refused("bad-builder", 0, &paper, "NULL spec",
          "hinge 'bad-builder': ", "add_spline: no spline given", NULL);
  refused("bad-builder", 1, &paper, "clamp of a spline that does not exist",
          "clamp: no spline 7", NULL);
  refused("bad-builder", 2, &paper, "join at at = 1.5",
          "join: positions must be fractions in [0, 1]", NULL);
  refused("bad-builder", 3, &paper, "edge not orthogonal to the beam",
          "clamp of spline P: the edge vector (1, 1) is not orthogonal", NULL);
  accepted("bad-builder", 4, &paper, "reference point set twice");
  refused("bad-builder", 5, &paper, "clamp with a NULL edge",
          "clamp: edge vector must be non-zero", NULL);
  refused("bad-builder", 6, &paper, "clamp of end 2",
          "clamp: end must be FZ_START or FZ_END", NULL);
  refused("bad-builder", 7, &paper, "a spline joined to itself",
          "join: needs two different existing splines", NULL);
  refused("bad-builder", 8, &paper, "100 splines",
          "add_spline: more than 16 splines", NULL);
  refused("bad-builder", 9, &paper, "NaN end point",
          "add_spline: non-finite end point", NULL);
  refused("bad-builder", 10, &paper, "zero-length spline",
          "spline P: zero or non-finite length", NULL);
  refused("bad-builder", 11, &paper, "no reference point",
          "set no body-2 reference point", NULL);
  refused("bad-builder", 12, &paper, "join points that do not meet",
          "join of splines P and Q: the points (100, 0) and (150, 0) do not "
          "coincide",
          NULL);
  refused("bad-builder", 14, &paper, "clamp to body 7",
          "clamp: body must be FZ_BODY_FIXED, FZ_BODY_DRIVEN or an id from "
          "add_body, not 7",
          NULL);
  refused("bad-builder", 15, &paper, "the same end clamped twice",
          "clamp: spline P end 1 clamped twice", NULL);
}

/* The same through the real CLI: `check` and `run` fail with exit 1 and a
 * FILE:LINE:COL error naming the culprit, and `run` writes nothing. */
static int run_cli(const char *dir, const char *args, const char *errfile) {
  char cmd[3 * PATH_LEN];
  int st;
  tap_sfmt(cmd, sizeof cmd,
           "FLEXZOO_PLUGIN_PATH='%s' '%s/flexzoo' %s >/dev/null 2>'%s' "
           "</dev/null",
           hostile, top, args, errfile);
  (void)dir;
  st = system(cmd);
  return st != -1 && WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int file_contains(const char *path, const char *part) {
  char buf[8192];
  size_t n;
  FILE *f = fopen(path, "r");
  if (!f)
    return 0;
  n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  return strstr(buf, part) != NULL;
}

static void test_cli(void) {
  char dir[PATH_LEN], scene[PATH_LEN], errf[PATH_LEN], args[3 * PATH_LEN],
      csv[PATH_LEN];
  FILE *f;
  int rc;

  tap_sfmt(dir, sizeof dir, "%s/tests/plugin/t-hostile.tmp.XXXXXX", top);
  if (!mkdtemp(dir)) {
    tap_ok(0, "CLI: cannot create %s", dir);
    return;
  }
  tap_sfmt(scene, sizeof scene, "%s/scene.yaml", dir);
  tap_sfmt(errf, sizeof errf, "%s/err", dir);
  tap_sfmt(csv, sizeof csv, "%s/out/free.csv", dir);
  f = fopen(scene, "w");
  if (f) {
    fputs("flexzoo: 1\n" PAPER_DEFAULTS ""
          "cases:\n"
          "  - name: free\n"
          "    hinge: {plugin: free-dof, params: {mode: 1}}\n"
          "    output: {quantities: [torque], plots: false}\n",
          f);
    fclose(f);
  }

  tap_sfmt(args, sizeof args, "check '%s'", scene);
  rc = run_cli(dir, args, errf);
  tap_ok(rc == 1 && file_contains(errf, "scene.yaml:6:39: case 'free': "
                                        "hinge 'free-dof': spline Q: control "
                                        "points can move freely"),
         "flexzoo check: exit %d and the culprit at FILE:LINE:COL", rc);
  tap_sfmt(args, sizeof args, "run '%s' -o '%s/out'", scene, dir);
  rc = run_cli(dir, args, errf);
  tap_ok(rc == 1 &&
             file_contains(errf, "spline Q: control points can move "
                                 "freely") &&
             access(csv, F_OK) != 0,
         "flexzoo run: exit %d, the culprit named, no CSV written", rc);

  /* A dangling cantilever (a clamp forgotten): the model is well-posed,
   * so only a warning can say it, in check, in run and in CASE.json. */
  f = fopen(scene, "w");
  if (f) {
    fputs("flexzoo: 1\n" PAPER_DEFAULTS ""
          "cases:\n"
          "  - name: free\n"
          "    hinge: {plugin: free-dof, params: {mode: 3}}\n"
          "    output: {quantities: [torque], plots: false}\n",
          f);
    fclose(f);
  }
  tap_sfmt(args, sizeof args, "check '%s'", scene);
  rc = run_cli(dir, args, errf);
  tap_ok(rc == 0 && file_contains(errf, "flexzoo: warning: case 'free': "
                                        "spline C: its end (s0 = 100 mm) is "
                                        "attached to nothing") &&
             !file_contains(errf, "spline P"),
         "a dangling cantilever: check exits %d and names the free end "
         "(spline C, s0 = 100 mm), nothing else",
         rc);
  tap_sfmt(args, sizeof args, "run '%s' -o '%s/out'", scene, dir);
  rc = run_cli(dir, args, errf);
  {
    char json[PATH_LEN];
    tap_sfmt(json, sizeof json, "%s/out/free.json", dir);
    tap_ok(rc == 0 && file_contains(errf, "spline C: its end") &&
               file_contains(json, "spline C: its end (s0 = 100 mm) is "
                                   "attached to nothing"),
           "run: exit %d, the warning on stderr and in CASE.json", rc);
    remove(json);
    remove(csv);
    tap_sfmt(json, sizeof json, "%s/out/flexzoo-run.json", dir);
    remove(json);
    tap_sfmt(json, sizeof json, "%s/out/.flexzoo.lock", dir);
    remove(json);
  }
  {
    fz_error err;
    fz_model *m = build("free-dof", 3, &paper, &err);
    tap_ok(m && fz_model_spline_end_held(m, 0, FZ_START) &&
               fz_model_spline_end_held(m, 0, FZ_END) &&
               fz_model_spline_end_held(m, 1, FZ_START) &&
               !fz_model_spline_end_held(m, 1, FZ_END),
           "fz_model_spline_end_held: the leaf's two ends held, C's start "
           "held, C's end free");
    fz_model_free(m);
  }

  remove(csv);
  tap_sfmt(csv, sizeof csv, "%s/out", dir);
  rmdir(csv);
  remove(errf);
  remove(scene);
  rmdir(dir);
}

int main(void) {
  const char *t = getenv("FZ_TOP_BUILDDIR");
  tap_sfmt(top, sizeof top, "%s", t && *t ? t : ".");
  tap_sfmt(hostile, sizeof hostile, "%s/tests/plugin/hostile", top);

  load_modules();
  test_build_error();
  test_structure();
  test_thickness();
  test_builder();
  test_cli();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
