/* The plugin loader against hostile modules: every refusal rule of
 * fz_hinge_type_check on in-memory descriptors, each broken module loaded
 * from the build tree, directory scans, search order, duplicates and
 * FLEXZOO_PLUGIN_PATH parsing. The plan is printed at the end. */
#include <config.h>

/* setenv, unsetenv, symlink, mkdtemp. */
#if !defined(_GNU_SOURCE) && !defined(_XOPEN_SOURCE)
#define _XOPEN_SOURCE 700
#endif

#include <flexzoo/registry.h>

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../tap.h"

#define PATH_LEN 4096

/* snprintf that says so when a path did not fit (and keeps GCC's
 * truncation analysis out of test code built from fixed buffers). */

static char top[PATH_LEN];     /* $FZ_TOP_BUILDDIR */
static char broken[PATH_LEN];  /* the hostile modules */
static char plugins[PATH_LEN]; /* the real plugins */

/* ------------------------------------------------ descriptor unit tests --- */

static int dummy_build(fz_builder *b, const fz_builder_api *api,
                       const double *params, fz_error *err) {
  (void)b;
  (void)api;
  (void)params;
  (void)err;
  return 0;
}

static fz_param good_params[3];

static fz_hinge_type good_type(void) {
  static const fz_param p[3] = {
      {"tmin", "mm", 2.385, 0.5, 5.0, "thinnest section"},
      {"ratio", "-", 1.75, 0.1, 4.0, "semi-axis ratio"},
      {"angle", "deg", 0.0, -45.0, 45.0, "edge angle"},
  };
  fz_hinge_type t = {
      .abi_major = FZ_PLUGIN_ABI_MAJOR,
      .abi_minor = FZ_PLUGIN_ABI_MINOR,
      .size = sizeof(fz_hinge_type),
      .name = "test-hinge",
      .version = "1.2.3",
      .description = "an in-memory hinge",
      .notes = "none",
      .params = good_params,
      .nparams = 3,
      .build = dummy_build,
  };
  memcpy(good_params, p, sizeof p);
  return t;
}

/* Expect refusal with a message containing @p want. */
static void refused(const fz_hinge_type *t, const char *want,
                    const char *what) {
  fz_error err = {0, ""};
  int rc = fz_hinge_type_check(t, &err);
  tap_ok(rc < 0, "check refuses %s", what);
  tap_contains(err.msg, want, what);
}

static void accepted(const fz_hinge_type *t, const char *what) {
  fz_error err = {0, ""};
  int rc = fz_hinge_type_check(t, &err);
  tap_ok(rc == 0, "check accepts %s%s%s", what, rc ? ": " : "",
         rc ? err.msg : "");
}

static void test_check(void) {
  const size_t need = offsetof(fz_hinge_type, build) + sizeof(void (*)(void));
  char want[256];
  fz_hinge_type t;
  fz_error err = {0, ""};

  t = good_type();
  accepted(&t, "a valid descriptor");
  t.notes = NULL;
  accepted(&t, "a descriptor without notes (optional)");
  t = good_type();
  t.params = NULL;
  t.nparams = 0;
  accepted(&t, "a descriptor without parameters");

  tap_ok(fz_hinge_type_check(NULL, &err) < 0, "check refuses NULL");
  t = good_type();
  t.build = NULL;
  tap_ok(fz_hinge_type_check(&t, NULL) < 0, "check refuses with err NULL");

  t = good_type();
  t.abi_major = 2;
  refused(&t, "ABI major 2, this flexzoo supports 1", "ABI major 2");
  t.abi_major = 0;
  refused(&t, "ABI major 0, this flexzoo supports 1", "ABI major 0");
  t = good_type();
  t.abi_minor = 7;
  refused(&t, "needs ABI 1.7, this flexzoo provides 1.3", "ABI minor 7");
  t.abi_minor = 4;
  refused(&t, "needs ABI 1.4, this flexzoo provides 1.3", "ABI minor 4");
  t.abi_minor = 0;
  accepted(&t, "a module of ABI 1.0 (built before breakpoints)");
  t.abi_minor = 1;
  accepted(&t, "a module of ABI 1.1 (built before depth factors and user "
               "data)");
  t.abi_minor = 2;
  accepted(&t, "a module of ABI 1.2 (built before clamp faces)");

  t = good_type();
  t.size = 8;
  tap_sfmt(want, sizeof want,
           "descriptor too small (8 bytes, need at least %zu)", need);
  refused(&t, want, "size 8");
  t.size = need - 1;
  tap_sfmt(want, sizeof want,
           "descriptor too small (%zu bytes, need at least %zu)", need - 1,
           need);
  refused(&t, want, "size one byte short");
  t.size = need;
  accepted(&t, "size exactly ABI 1.0");
  t.size = sizeof(fz_hinge_type) + 64;
  accepted(&t, "a larger descriptor (same major, not newer minor)");

  t = good_type();
  t.name = NULL;
  refused(&t, "missing required field 'name'", "name NULL");
  t = good_type();
  t.version = NULL;
  refused(&t, "missing required field 'version'", "version NULL");
  t = good_type();
  t.description = NULL;
  refused(&t, "missing required field 'description'", "description NULL");
  t = good_type();
  t.build = NULL;
  refused(&t, "missing required field 'build'", "build NULL");

  {
    static const char *bad[] = {"",       "Leaf",        "-leaf", "leaf_2",
                                "leaf 2", "caf\xc3\xa9", "leaf.", "solid/cross",
                                "LEAF",   "leaf\n"};
    static const char *good[] = {"a", "2-flexure", "two-flexure-cross",
                                 "leaf-"};
    char n63[64], n64[65];
    memset(n63, 'k', 63);
    n63[63] = '\0';
    memset(n64, 'k', 64);
    n64[64] = '\0';
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
      char what[64];
      t = good_type();
      t.name = bad[i];
      tap_sfmt(what, sizeof what, "name #%zu", i);
      refused(&t, "invalid hinge name", what);
    }
    for (size_t i = 0; i < sizeof good / sizeof good[0]; ++i) {
      char what[64];
      t = good_type();
      t.name = good[i];
      tap_sfmt(what, sizeof what, "name '%s'", good[i]);
      accepted(&t, what);
    }
    t = good_type();
    t.name = n63;
    accepted(&t, "a 63-character name");
    t.name = n64;
    refused(&t, "invalid hinge name", "a 64-character name");
  }

  t = good_type();
  t.params = NULL;
  refused(&t, "parameter table is NULL but nparams is 3", "params NULL");
  t = good_type();
  t.nparams = 100000;
  refused(&t, "too many parameters", "an absurd nparams");

  t = good_type();
  good_params[1].name = NULL;
  refused(&t, "parameter 2 has no name", "parameter without name");
  t = good_type();
  good_params[2].name = "";
  refused(&t, "parameter 3 has no name", "parameter with empty name");
  t = good_type();
  good_params[1].unit = NULL;
  refused(&t, "parameter 'ratio' has no unit", "parameter without unit");
  t = good_type();
  good_params[1].unit = "";
  accepted(&t, "an empty unit (dimensionless written as \"\")");

  t = good_type();
  good_params[1].min = 4.0;
  good_params[1].max = 1.0;
  refused(&t, "parameter 'ratio': min 4 > max 1", "min > max");
  t = good_type();
  good_params[1].def = 7.25;
  refused(&t, "parameter 'ratio': default 7.25 outside [0.1, 4]",
          "default above max");
  t = good_type();
  good_params[0].def = 0.125;
  refused(&t, "parameter 'tmin': default 0.125 outside [0.5, 5]",
          "default below min");
  t = good_type();
  good_params[0].def = good_params[0].min;
  good_params[1].def = good_params[1].max;
  accepted(&t, "defaults on the range bounds");
  t = good_type();
  good_params[0].def = NAN;
  refused(&t, "parameter 'tmin': default nan is not finite", "NaN default");
  t = good_type();
  good_params[0].def = INFINITY;
  good_params[0].max = INFINITY;
  refused(&t, "is not finite", "infinite default");
  t = good_type();
  good_params[2].min = NAN;
  refused(&t, "parameter 'angle': range bound is NaN", "NaN bound");
  t = good_type();
  good_params[2].min = -INFINITY;
  good_params[2].max = INFINITY;
  accepted(&t, "an unbounded range with a finite default");
  t = good_type();
  good_params[2].name = "tmin";
  refused(&t, "duplicate parameter name 'tmin'", "duplicate parameter");
}

/* ------------------------------------------------------ module loading --- */

typedef struct broken_case {
  const char *stem;
  const char *reason;
} broken_case;

static const broken_case cases[] = {
    {"bad_params", "parameter 'ratio': default 7.25 outside [0.1, 4]"},
    {"newer_minor", "needs ABI 1.7, this flexzoo provides 1.3"},
    {"no_symbol", "no symbol fz_hinge_plugin_v1 (not a flexzoo hinge plugin?)"},
    {"null_build", "missing required field 'build'"},
    {"tiny", "descriptor too small (8 bytes, need at least"},
    {"wrong_abi", "ABI major 2, this flexzoo supports 1"},
};
#define NCASES (sizeof cases / sizeof cases[0])

static fz_registry *new_registry(void) {
  fz_error err = {0, ""};
  fz_registry *r = fz_registry_new(&err);
  if (!r)
    tap_diag("fz_registry_new: %s", err.msg);
  return r;
}

static void test_load_file(void) {
  char path[PATH_LEN + 64], want[3 * PATH_LEN];
  fz_error err;
  fz_registry *r = new_registry();
  const fz_plugin_entry *e;
  int rc;

  tap_ok(r != NULL, "fz_registry_new");
  if (!r)
    return;
  for (size_t i = 0; i < NCASES; ++i) {
    const fz_plugin_problem *p;
    tap_sfmt(path, sizeof path, "%s/%s.la", broken, cases[i].stem);
    err.msg[0] = '\0';
    rc = fz_registry_load_file(r, path, &err);
    tap_ok(rc < 0, "%s.la refused", cases[i].stem);
    tap_sfmt(want, sizeof want, "%s: ", path);
    tap_contains(err.msg, want, "message starts with the file");
    tap_contains(err.msg, cases[i].reason, "message gives the reason");
    tap_ok(fz_registry_problem_count(r) == i + 1, "%s.la recorded (%zu)",
           cases[i].stem, fz_registry_problem_count(r));
    p = fz_registry_problem(r, i);
    tap_ok(p && strcmp(p->file, path) == 0, "problem names %s.la",
           cases[i].stem);
    tap_contains(p ? p->reason : NULL, cases[i].reason, "problem reason");
  }
  tap_ok(fz_registry_count(r) == 0, "nothing loaded from the broken ones");

  tap_sfmt(path, sizeof path, "%s/does_not_exist.la", broken);
  err.msg[0] = '\0';
  rc = fz_registry_load_file(r, path, &err);
  tap_ok(rc < 0, "missing file refused");
  tap_contains(err.msg, "does_not_exist.la: ", "missing file named");
  rc = fz_registry_load_file(r, "", &err);
  tap_ok(rc < 0 && err.msg[0], "empty file name refused (%s)", err.msg);

  tap_sfmt(path, sizeof path, "%s/dup_leaf.la", broken);
  rc = fz_registry_load_file(r, path, &err);
  tap_ok(rc == 0, "dup_leaf.la loads alone%s%s", rc ? ": " : "",
         rc ? err.msg : "");
  e = fz_registry_find(r, "leaf");
  tap_ok(e && strcmp(e->file, path) == 0, "find leaf -> dup_leaf.la");
  tap_ok(e && strcmp(e->type->version, "0.0-dup") == 0,
         "its descriptor is readable");
  tap_ok(fz_registry_count(r) == 1 && fz_registry_get(r, 0) == e,
         "count 1, get(0) is it");
  tap_ok(fz_registry_get(r, 1) == NULL, "get out of range is NULL");
  tap_ok(fz_registry_find(r, "circular") == NULL, "find unknown is NULL");

  err.msg[0] = '\0';
  rc = fz_registry_load_file(r, path, &err);
  tap_sfmt(want, sizeof want,
           "%s: duplicate hinge name 'leaf' (already loaded from %s)", path,
           path);
  tap_ok(rc < 0, "the same module twice is a duplicate");
  tap_contains(err.msg, want, "duplicate message");
  tap_ok(fz_registry_count(r) == 1, "still one loaded");
  fz_registry_free(r);

  /* A bare .so and a suffix-less name (lt_dladvise_ext) both load. */
  r = new_registry();
  tap_sfmt(path, sizeof path, "%s/.libs/dup_leaf.so", broken);
  rc = fz_registry_load_file(r, path, &err);
  tap_ok(rc == 0, "the .so loads directly%s%s", rc ? ": " : "",
         rc ? err.msg : "");
  fz_registry_free(r);
  r = new_registry();
  tap_sfmt(path, sizeof path, "%s/dup_leaf", broken);
  rc = fz_registry_load_file(r, path, &err);
  tap_ok(rc == 0, "a name without suffix loads%s%s", rc ? ": " : "",
         rc ? err.msg : "");
  fz_registry_free(r);
}

/* ------------------------------------------------------------- scanning --- */

static int starts_with(const char *s, const char *prefix) {
  return s && strncmp(s, prefix, strlen(prefix)) == 0;
}

/* Problems, and entries, whose file lies in directory @p dir: a system
 * with flexzoo installed has plugins in the default directory too, and
 * those must not disturb the counts. */
static size_t problems_in(const fz_registry *r, const char *dir) {
  size_t n = 0;
  for (size_t i = 0; i < fz_registry_problem_count(r); ++i)
    if (starts_with(fz_registry_problem(r, i)->file, dir))
      ++n;
  return n;
}

static size_t entries_in(const fz_registry *r, const char *dir) {
  size_t n = 0;
  for (size_t i = 0; i < fz_registry_count(r); ++i)
    if (starts_with(fz_registry_get(r, i)->file, dir))
      ++n;
  return n;
}

static const fz_plugin_problem *problem_for(const fz_registry *r,
                                            const char *file) {
  for (size_t i = 0; i < fz_registry_problem_count(r); ++i)
    if (strcmp(fz_registry_problem(r, i)->file, file) == 0)
      return fz_registry_problem(r, i);
  return NULL;
}

static void diag_registry(const fz_registry *r) {
  for (size_t i = 0; i < fz_registry_count(r); ++i)
    tap_diag("loaded %s from %s", fz_registry_get(r, i)->type->name,
             fz_registry_get(r, i)->file);
  for (size_t i = 0; i < fz_registry_problem_count(r); ++i)
    tap_diag("refused %s: %s", fz_registry_problem(r, i)->file,
             fz_registry_problem(r, i)->reason);
}

static int scan(fz_registry *r, const char *what) {
  fz_error err = {0, ""};
  int rc = fz_registry_scan(r, &err);
  tap_ok(rc == 0, "scan %s%s%s", what, rc ? ": " : "", rc ? err.msg : "");
  return rc;
}

static void test_scan_broken_dir(void) {
  char path[PATH_LEN + 64], dirslash[PATH_LEN + 2];
  fz_registry *r = new_registry();
  const fz_plugin_entry *e;
  size_t k = 0;

  unsetenv("FLEXZOO_PLUGIN_PATH");
  fz_registry_add_dir(r, broken, NULL);
  scan(r, "the broken directory");
  tap_sfmt(dirslash, sizeof dirslash, "%s/", broken);
  tap_ok(entries_in(r, dirslash) == 1, "one good module kept (%zu)",
         entries_in(r, dirslash));
  e = fz_registry_find(r, "leaf");
  tap_sfmt(path, sizeof path, "%s/dup_leaf.la", broken);
  tap_ok(e && strcmp(e->file, path) == 0, "it is dup_leaf.la");
  tap_ok(problems_in(r, dirslash) == NCASES, "%zu problems recorded (%zu)",
         NCASES, problems_in(r, dirslash));
  /* In name order, each with its own reason. */
  for (size_t i = 0; i < fz_registry_problem_count(r); ++i) {
    const fz_plugin_problem *p = fz_registry_problem(r, i);
    if (!starts_with(p->file, dirslash) || k >= NCASES)
      continue;
    tap_sfmt(path, sizeof path, "%s/%s.la", broken, cases[k].stem);
    tap_ok(strcmp(p->file, path) == 0, "problem %zu is %s.la", k,
           cases[k].stem);
    tap_contains(p->reason, cases[k].reason, "scanned reason");
    ++k;
  }
  if (k != NCASES)
    diag_registry(r);
  fz_registry_free(r);
}

/* The shipped plugins, in file-name order. */
static const char *real_names[] = {
    "arc-leaf",         "butterfly",     "circular",   "cross-spring",
    "elliptical",       "filleted-leaf", "hyperbolic", "leaf",
    "parabolic",        "solid-cross",   "three-leaf", "trapezoid",
    "two-flexure-cross"};
static const char *real_files[] = {
    "arc_leaf.la",         "butterfly.la",  "circular.la",
    "cross_spring.la",     "elliptical.la", "filleted_leaf.la",
    "hyperbolic.la",       "leaf.la",       "parabolic.la",
    "solid_cross.la",      "three_leaf.la", "trapezoid.la",
    "two_flexure_cross.la"};
#define NREAL (sizeof real_names / sizeof real_names[0])

/* The real plugins are all there, from @p dir, in name order. */
static void check_real(const fz_registry *r, const char *dir) {
  char path[PATH_LEN + 64];
  size_t first = (size_t)-1;
  for (size_t i = 0; i < NREAL; ++i) {
    const fz_plugin_entry *e = fz_registry_find(r, real_names[i]);
    tap_sfmt(path, sizeof path, "%s/%s", dir, real_files[i]);
    tap_ok(e && strcmp(e->file, path) == 0, "%s from %s", real_names[i], path);
  }
  for (size_t i = 0; i < fz_registry_count(r); ++i)
    if (strcmp(fz_registry_get(r, i)->type->name, real_names[0]) == 0)
      first = i;
  if (first != (size_t)-1 && first + NREAL <= fz_registry_count(r)) {
    int ordered = 1;
    for (size_t i = 0; i < NREAL; ++i)
      ordered &=
          strcmp(fz_registry_get(r, first + i)->type->name, real_names[i]) == 0;
    tap_ok(ordered, "the real plugins come in file-name order");
  } else {
    tap_ok(0, "the real plugins come in file-name order");
  }
}

static void test_search_order(void) {
  char path[PATH_LEN + 64], want[3 * PATH_LEN];
  char dirslash[PATH_LEN + 2];
  const fz_plugin_problem *p;
  const fz_plugin_entry *e;
  fz_registry *r;

  /* Real plugins first: dup_leaf is the one refused. */
  unsetenv("FLEXZOO_PLUGIN_PATH");
  r = new_registry();
  fz_registry_add_dir(r, plugins, NULL);
  fz_registry_add_dir(r, broken, NULL);
  scan(r, "plugins then broken");
  check_real(r, plugins);
  tap_sfmt(path, sizeof path, "%s/dup_leaf.la", broken);
  p = problem_for(r, path);
  tap_ok(p != NULL, "dup_leaf.la is refused");
  tap_sfmt(want, sizeof want,
           "duplicate hinge name 'leaf' (already loaded from %s/leaf.la)",
           plugins);
  tap_contains(p ? p->reason : NULL, want, "dup_leaf.la reason");
  tap_sfmt(dirslash, sizeof dirslash, "%s/", plugins);
  tap_ok(problems_in(r, dirslash) == 0, "no real plugin refused");
  if (problems_in(r, dirslash))
    diag_registry(r);
  fz_registry_free(r);

  /* --plugin-dir before FLEXZOO_PLUGIN_PATH: now the real leaf loses. */
  setenv("FLEXZOO_PLUGIN_PATH", plugins, 1);
  r = new_registry();
  fz_registry_add_dir(r, broken, NULL);
  scan(r, "broken (dir) then plugins (env)");
  e = fz_registry_find(r, "leaf");
  tap_sfmt(path, sizeof path, "%s/dup_leaf.la", broken);
  tap_ok(e && strcmp(e->file, path) == 0, "leaf comes from dup_leaf.la");
  tap_sfmt(path, sizeof path, "%s/leaf.la", plugins);
  p = problem_for(r, path);
  tap_sfmt(want, sizeof want,
           "duplicate hinge name 'leaf' (already loaded from %s/dup_leaf.la)",
           broken);
  tap_contains(p ? p->reason : NULL, want, "the real leaf.la is refused");
  e = fz_registry_find(r, "circular");
  tap_ok(e && starts_with(e->file, dirslash),
         "the other real plugins still load");
  fz_registry_free(r);

  /* The same, the other way round through the environment. */
  setenv("FLEXZOO_PLUGIN_PATH", broken, 1);
  r = new_registry();
  fz_registry_add_dir(r, plugins, NULL);
  scan(r, "plugins (dir) then broken (env)");
  e = fz_registry_find(r, "leaf");
  tap_sfmt(path, sizeof path, "%s/leaf.la", plugins);
  tap_ok(e && strcmp(e->file, path) == 0, "add_dir beats the environment");
  fz_registry_free(r);

  /* One directory named twice is scanned once: no self-collisions. */
  setenv("FLEXZOO_PLUGIN_PATH", plugins, 1);
  r = new_registry();
  fz_registry_add_dir(r, plugins, NULL);
  tap_sfmt(path, sizeof path, "%s/", plugins);
  fz_registry_add_dir(r, path, NULL);
  scan(r, "plugins three times");
  tap_ok(problems_in(r, dirslash) == 0, "no duplicates of itself");
  tap_ok(entries_in(r, dirslash) == NREAL, "%zu entries (%zu)", NREAL,
         entries_in(r, dirslash));
  scan(r, "again (a second scan)");
  tap_ok(problems_in(r, dirslash) == 0 && entries_in(r, dirslash) == NREAL,
         "a second scan changes nothing");
  fz_registry_free(r);
}

static void test_plugin_path(void) {
  char env[3 * PATH_LEN], dirslash[PATH_LEN + 2], file[PATH_LEN + 64];
  fz_registry *r;

  tap_sfmt(env, sizeof env, ":%s/no/such/dir::%s/config.h:%s:", top, top,
           plugins);
  setenv("FLEXZOO_PLUGIN_PATH", env, 1);
  tap_diag("FLEXZOO_PLUGIN_PATH=%s", env);
  r = new_registry();
  scan(r, "a path with empty entries, a missing directory and a file");
  check_real(r, plugins);
  tap_sfmt(dirslash, sizeof dirslash, "%s/", top);
  tap_ok(problems_in(r, dirslash) == 0, "nothing in the build tree refused");
  if (problems_in(r, dirslash))
    diag_registry(r);
  fz_registry_free(r);

  setenv("FLEXZOO_PLUGIN_PATH", "", 1);
  r = new_registry();
  scan(r, "an empty FLEXZOO_PLUGIN_PATH");
  tap_ok(entries_in(r, dirslash) == 0 && problems_in(r, dirslash) == 0,
         "the empty path names nothing (not \".\")");
  fz_registry_free(r);

  setenv("FLEXZOO_PLUGIN_PATH", ":::", 1);
  r = new_registry();
  scan(r, "FLEXZOO_PLUGIN_PATH=:::");
  tap_ok(entries_in(r, dirslash) == 0 && problems_in(r, dirslash) == 0,
         "only separators name nothing");
  fz_registry_free(r);

  /* The .la is preferred to its .so, a lone .so is taken, the rest is
   * ignored. Built from symlinks in a scratch directory of the build tree. */
  {
    char tmp[PATH_LEN + 64], a[PATH_LEN + 128], b[PATH_LEN + 128];
    const char *links[][2] = {
        {".libs", "/.libs"},
        {"dup_leaf.la", "/dup_leaf.la"},
        {"dup_leaf.so", "/.libs/dup_leaf.so"},
        {"wrong.so", "/.libs/wrong_abi.so"},
        {"notes.txt", "/dup_leaf.la"},
        {"dir.la", "/.libs"},
    };
    size_t nlinks = sizeof links / sizeof links[0], made = 0;
    const fz_plugin_entry *e;
    const fz_plugin_problem *p;

    tap_sfmt(tmp, sizeof tmp, "%s/tests/plugin/t-loader.XXXXXX", top);
    if (!mkdtemp(tmp)) {
      tap_ok(0, "mkdtemp %s", tmp);
      return;
    }
    for (size_t i = 0; i < nlinks; ++i) {
      tap_sfmt(a, sizeof a, "%s%s", broken, links[i][1]);
      tap_sfmt(b, sizeof b, "%s/%s", tmp, links[i][0]);
      made += symlink(a, b) == 0;
    }
    tap_ok(made == nlinks, "scratch directory %s set up", tmp);
    unsetenv("FLEXZOO_PLUGIN_PATH");
    r = new_registry();
    fz_registry_add_dir(r, tmp, NULL);
    scan(r, "the scratch directory");
    tap_sfmt(dirslash, sizeof dirslash, "%s/", tmp);
    e = fz_registry_find(r, "leaf");
    tap_sfmt(file, sizeof file, "%s/dup_leaf.la", tmp);
    tap_ok(e && strcmp(e->file, file) == 0, "leaf from the .la");
    tap_sfmt(file, sizeof file, "%s/wrong.so", tmp);
    p = problem_for(r, file);
    tap_contains(p ? p->reason : NULL, "ABI major 2", "the lone .so is tried");
    tap_ok(entries_in(r, dirslash) == 1 && problems_in(r, dirslash) == 1,
           "the .so beside the .la is skipped, other files ignored");
    if (problems_in(r, dirslash) != 1)
      diag_registry(r);
    fz_registry_free(r);
    for (size_t i = 0; i < nlinks; ++i) {
      tap_sfmt(b, sizeof b, "%s/%s", tmp, links[i][0]);
      unlink(b);
    }
    tap_ok(rmdir(tmp) == 0, "scratch directory removed");
  }
}

static void test_misc(void) {
  fz_error err = {0, ""};
  const char *d = fz_registry_default_dir();
  fz_registry *r1, *r2;
  char path[PATH_LEN + 64];

  tap_ok(d && d[0] == '/', "default dir is absolute: %s", d ? d : "(null)");
  tap_contains(d, "flexzoo", "default dir");

  r1 = new_registry();
  tap_ok(fz_registry_add_dir(r1, "", &err) < 0 && err.msg[0],
         "empty directory refused (%s)", err.msg);
  tap_ok(fz_registry_add_dir(r1, NULL, &err) < 0, "NULL directory refused");
  tap_ok(fz_registry_count(NULL) == 0 && fz_registry_get(NULL, 0) == NULL &&
             fz_registry_problem_count(NULL) == 0 &&
             fz_registry_problem(NULL, 0) == NULL &&
             fz_registry_find(NULL, "leaf") == NULL,
         "NULL registry accessors are safe");
  fz_registry_free(NULL);

  /* libltdl is reference counted: freeing one registry must not unload the
   * modules of another. */
  r2 = new_registry();
  tap_sfmt(path, sizeof path, "%s/dup_leaf.la", broken);
  fz_registry_load_file(r1, path, NULL);
  fz_registry_load_file(r2, path, NULL);
  fz_registry_free(r1);
  {
    const fz_plugin_entry *e = fz_registry_find(r2, "leaf");
    tap_ok(e && strcmp(e->type->description,
                       "test module colliding with the leaf plugin") == 0,
           "a second registry survives the first's free");
  }
  fz_registry_free(r2);
}

int main(void) {
  const char *t = getenv("FZ_TOP_BUILDDIR");
  tap_sfmt(top, sizeof top, "%s", t && t[0] ? t : ".");
  tap_sfmt(broken, sizeof broken, "%s/tests/plugin/broken", top);
  tap_sfmt(plugins, sizeof plugins, "%s/plugins", top);
  tap_diag("broken modules: %s", broken);
  tap_diag("real plugins: %s", plugins);

  test_check();
  test_load_file();
  test_scan_broken_dir();
  test_search_order();
  test_plugin_path();
  test_misc();

  tap_plan(tap_count_);
  return tap_done();
}
