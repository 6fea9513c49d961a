/* flexzoo: the command-line front end (list, describe, check, run). */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/outdir.h>

#include "sweep_mpi.h"
#include "sweep_run.h"

enum { EXIT_OK = 0, EXIT_FAIL = 1, EXIT_USAGE = 2 };

static const char usage_text[] =
    "usage: flexzoo [OPTIONS] COMMAND [ARGS]\n"
    "\n"
    "Elasto-kinematic analysis of flexure hinges under large rotation.\n"
    "\n"
    "commands:\n"
    "  list                 the hinge plugins found, where, and what they are\n"
    "  describe HINGE       parameters (defaults, units, ranges) and modelling "
    "choices\n"
    "  check SCENE.yaml     validate a scenario without solving it\n"
    "  run SCENE.yaml       solve every case; writes DIR/CASE.csv and "
    "DIR/CASE.json,\n"
    "                       and DIR/CASE/summary.csv for a case with a sweep\n"
    "  merge DIR            join the shards' DIR/CASE/summary.K-of-N.csv into\n"
    "                       DIR/CASE/summary.csv\n"
    "  verify HINGE [NAME=VALUE ...]  check a hinge plugin (at these\n"
    "                       parameter values): structure, the exact solution,\n"
    "                       convergence, symmetry, a linear frame model\n"
    "\n"
    "options:\n"
    "  -o, --output DIR     output directory for run (default: out); never\n"
    "                       a symbolic link, locked while a run uses it\n"
    "  --clean              remove files of an earlier run in DIR that this\n"
    "                       run did not write again (the manifest's stale)\n"
    "  --plugin-dir DIR     search DIR for plugins first (repeatable)\n"
    "  --allow-insecure-plugins  load plugins from files or directories\n"
    "                       anyone may write (refused by default)\n"
    "  -j, --jobs N         solve the cases and a study's variants in N\n"
    "                       threads (default: the online CPUs; under mpirun,\n"
    "                       per rank)\n"
    "  --shard K/N          solve only variants K, K+N, K+2N, ... (0 <= K < "
    "N),\n"
    "                       into DIR/CASE/summary.K-of-N.csv (job arrays)\n"
    "  --resume             keep the complete rows of an interrupted study's\n"
    "                       summary and solve the rest\n"
    "  -q, --quiet          no progress messages\n"
    "  -h, --help           this text\n"
    "  -V, --version        version\n"
    "\n"
    "environment: FLEXZOO_PLUGIN_PATH (colon-separated plugin directories),\n"
    "  FLEXZOO_GNUPLOT (the gnuplot to draw with), FLEXZOO_CHECKPOINT_S\n"
    "  (s between a study's checkpoints of its summary; default 60)\n"
    "exit status: 0 ok, 1 scenario or solver error, 2 usage error\n";

/* When main() started (CLOCK_MONOTONIC, s), for the fixed costs in
 * CASE.json; set once, before anything else runs. */
static double program_start;
static time_t program_start_utc; /* the same, in UTC, for CASE.json */

/* CLOCK_MONOTONIC and the process's CPU clock, s. */
static double clock_s(clockid_t id) {
  struct timespec ts;
  return clock_gettime(id, &ts) == 0
             ? (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec
             : 0.0;
}

typedef struct options {
  const char *outdir;
  const char *dirs[32];
  int ndirs, quiet, clean, insecure;
  int jobs, shard_k, shard_n, resume;
  const char *command;
  const char *args[40];
  int nargs;
} options;

static int usage_error(const char *msg, const char *arg) {
  fprintf(stderr, "flexzoo: %s%s%s\n", msg, arg ? ": " : "", arg ? arg : "");
  fprintf(stderr, "Try 'flexzoo --help'.\n");
  return EXIT_USAGE;
}

static int parse_args(int argc, char **argv, options *o) {
  memset(o, 0, sizeof *o);
  o->outdir = "out";
  o->shard_n = 1;
  for (int i = 1; i < argc; ++i) {
    const char *a = argv[i];
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      fputs(usage_text, stdout);
      return -1;
    }
    if (strcmp(a, "-V") == 0 || strcmp(a, "--version") == 0) {
      printf("flexzoo %s (plugin ABI %d.%d%s)\n", fz_version(),
             FZ_PLUGIN_ABI_MAJOR, FZ_PLUGIN_ABI_MINOR,
#ifdef FZ_HAVE_MPI
             ", MPI"
#else
             ""
#endif
      );
      return -1;
    }
    if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0) {
      o->quiet = 1;
    } else if (strcmp(a, "--clean") == 0) {
      o->clean = 1;
    } else if (strcmp(a, "--resume") == 0) {
      o->resume = 1;
    } else if (strcmp(a, "-j") == 0 || strcmp(a, "--jobs") == 0 ||
               strncmp(a, "--jobs=", 7) == 0 ||
               (strncmp(a, "-j", 2) == 0 && a[2] >= '0' && a[2] <= '9')) {
      const char *v = a[1] == 'j'   ? (a[2] ? a + 2 : NULL)
                      : a[6] == '=' ? a + 7
                                    : NULL;
      char *end;
      long n;
      if (!v && i + 1 >= argc)
        return usage_error("option needs an argument", a);
      if (!v)
        v = argv[++i];
      n = strtol(v, &end, 10);
      if (end == v || *end || n < 1 || n > 1024)
        return usage_error("-j takes a number of threads from 1 to 1024", v);
      o->jobs = (int)n;
    } else if (strcmp(a, "--shard") == 0 || strncmp(a, "--shard=", 8) == 0) {
      const char *v = a[7] == '=' ? a + 8 : NULL;
      int k, n, len = 0;
      if (!v && i + 1 >= argc)
        return usage_error("option needs an argument", a);
      if (!v)
        v = argv[++i];
      if (sscanf(v, "%d/%d%n", &k, &n, &len) != 2 || v[len] || n < 1 ||
          n > 100000 || k < 0 || k >= n)
        return usage_error("--shard takes K/N with 0 <= K < N <= 100000 "
                           "(e.g. $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT "
                           "with --array=0-(N-1))",
                           v);
      o->shard_k = k;
      o->shard_n = n;
    } else if (strcmp(a, "--allow-insecure-plugins") == 0) {
      o->insecure = 1;
    } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0 ||
               strcmp(a, "--plugin-dir") == 0) {
      if (i + 1 >= argc)
        return usage_error("option needs an argument", a);
      if (a[1] == 'o' || a[2] == 'o')
        o->outdir = argv[++i];
      else if (o->ndirs < 32)
        o->dirs[o->ndirs++] = argv[++i];
      else
        return usage_error("too many --plugin-dir options", NULL);
    } else if (strncmp(a, "--output=", 9) == 0) {
      o->outdir = a + 9;
    } else if (strncmp(a, "--plugin-dir=", 13) == 0) {
      if (o->ndirs >= 32)
        return usage_error("too many --plugin-dir options", NULL);
      o->dirs[o->ndirs++] = a + 13;
    } else if (a[0] == '-' && a[1] != '\0') {
      return usage_error("unknown option", a);
    } else if (!o->command) {
      o->command = a;
    } else if (o->nargs < 40) {
      o->args[o->nargs++] = a;
    } else {
      return usage_error("too many arguments", NULL);
    }
  }
  if (!o->command)
    return usage_error("no command given", NULL);
  if (!*o->outdir)
    return usage_error("the output directory (-o) must not be empty", NULL);
  return 0;
}

static fz_registry *open_registry(const options *o, int warn) {
  fz_error err = {0};
  fz_registry *r = fz_registry_new(&err);
  if (!r) {
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    return NULL;
  }
  fz_registry_allow_insecure(r, o->insecure);
  for (int i = 0; i < o->ndirs; ++i)
    if (fz_registry_add_dir(r, o->dirs[i], &err) < 0) {
      fprintf(stderr, "flexzoo: %s\n", err.msg);
      fz_registry_free(r);
      return NULL;
    }
  if (fz_registry_scan(r, &err) < 0) {
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    fz_registry_free(r);
    return NULL;
  }
  /* A module shadowed by another of its name is always worth a word (a
   * plugin on the path can replace a shipped one); the other refusals are
   * listed by `list`, and by every command that asks for the plugin. */
  for (size_t i = 0; i < fz_registry_problem_count(r); ++i) {
    const fz_plugin_problem *p = fz_registry_problem(r, i);
    if (p->kind == FZ_PLUGIN_SHADOWED)
      fprintf(stderr, "flexzoo: warning: plugin %s: %s\n", p->file, p->reason);
    else if (warn)
      fprintf(stderr, "flexzoo: warning: refused plugin %s: %s\n", p->file,
              p->reason);
  }
  return r;
}

static int cmd_list(const options *o) {
  fz_registry *r = open_registry(o, 1);
  size_t n;
  if (!r)
    return EXIT_FAIL;
  n = fz_registry_count(r);
  for (size_t i = 0; i < n; ++i) {
    const fz_plugin_entry *e = fz_registry_get(r, i);
    printf("%-18s %-5s %s  [%s]\n", e->type->name, e->type->version,
           e->type->description, e->file);
  }
  if (n == 0)
    fprintf(stderr,
            "flexzoo: no hinge plugins found (searched --plugin-dir, "
            "FLEXZOO_PLUGIN_PATH and %s)\n",
            fz_registry_default_dir());
  fz_registry_free(r);
  return n ? EXIT_OK : EXIT_FAIL;
}

/* Print text wrapped at 76 columns with an indent. */
static void print_wrapped(const char *text, int indent) {
  int col = indent;
  printf("%*s", indent, "");
  while (*text) {
    const char *sp = strchr(text, ' ');
    int len = sp ? (int)(sp - text) : (int)strlen(text);
    if (col > indent && col + 1 + len > 76) {
      printf("\n%*s", indent, "");
      col = indent;
    } else if (col > indent) {
      putchar(' ');
      ++col;
    }
    printf("%.*s", len, text);
    col += len;
    text += len;
    while (*text == ' ')
      ++text;
  }
  putchar('\n');
}

static int cmd_describe(const options *o) {
  fz_registry *r;
  const fz_plugin_entry *e;
  if (o->nargs != 1)
    return usage_error("describe needs one hinge name", NULL);
  if (!(r = open_registry(o, 0)))
    return EXIT_FAIL;
  e = fz_registry_find(r, o->args[0]);
  if (!e) {
    const fz_plugin_problem *p = fz_registry_refused(r, o->args[0]);
    if (p)
      fprintf(stderr,
              "flexzoo: no hinge plugin named '%s': the module %s was "
              "refused: %s\n",
              o->args[0], p->file, p->reason);
    else
      fprintf(stderr,
              "flexzoo: no hinge plugin named '%s' (see 'flexzoo list')\n",
              o->args[0]);
    fz_registry_free(r);
    return EXIT_FAIL;
  }
  printf("%s %s\n", e->type->name, e->type->version);
  print_wrapped(e->type->description, 2);
  printf("file: %s\n\nparameters (hinge: {plugin: %s, params: {...}}):\n",
         e->file, e->type->name);
  if (e->type->nparams == 0)
    printf("  (none)\n");
  for (size_t i = 0; i < e->type->nparams; ++i) {
    const fz_param *p = &e->type->params[i];
    printf("  %-12s default %-8g %-4s range [%g, %g]\n", p->name, p->def,
           p->unit, p->min, p->max);
    if (p->doc)
      print_wrapped(p->doc, 16);
  }
  printf("\nmodelling choices:\n");
  print_wrapped(e->type->notes ? e->type->notes : "(none stated)", 2);
  if (FZ_TYPE_HAS(e->type, flags) && FZ_TYPE_HAS(e->type, body2_clamps) &&
      (e->type->flags || e->type->body2_clamps)) {
    printf("\ndeclared (checked by flexzoo verify):");
    if (e->type->flags & FZ_HINGE_MIRROR)
      printf(" mirror-symmetric (the torque is odd in theta);");
    if (e->type->body2_clamps)
      printf(" %u clamp(s) on body 2", e->type->body2_clamps);
    printf("\n");
  }
  {
    /* What the model keys do to any hinge, and where they were validated
     * (RESULTS.md "Issue 19"). */
    char text[2048];
    snprintf(text, sizeof text,
             "notch: elasticity (the paper: beam) corrects the bending "
             "stiffness where the thickness varies: the thickness law's "
             "slope and curvature spread the correction along the beam, a "
             "plane-stress 2-D solution of the law's strip between rigid "
             "bodies sets its total; validated against 2-D plane-stress FE "
             "within 0.1 %% for necks with t/rho <= %g (rho the profile's "
             "root radius) and fillets with t/r <= 1; a run warns beyond "
             "t/rho = %g. junctions: elastic (the paper: "
             "rigid) gives every clamped end a root length: %g t for a leaf "
             "built into its body at right angles (within 0.4 %% of FE up "
             "to t/L = 0.25), less where the plugin declares a face the "
             "leaf meets obliquely (0.10 t at 45 deg; crosses within 0.3 "
             "%%), a notch's or fillet's end its blank's, from 2-D strips "
             "(one piece within 0.6 %% to t/rho = 1); where two beams are "
             "welded across each other the overlap is a stiff core (0.18 t "
             "each side where they cross at 90 deg; one piece within 0.5 %% "
             "for 60 to 120 deg between them and t up to 0.07 times an arm, "
             "crossing to body; +1.3 %% at 0.14). section: plane_strain "
             "(the paper: plane_stress) takes E / (1 - nu^2); auto the "
             "modulus between, from the depth over the compliant length "
             "and, for a pre-curved beam, at most sqrt(R t) (within 1 %% of "
             "3-D FE from 0.03 to 40 times it; 1.5 %% for a welded cross "
             "and a hyperbolic notch).",
             FZ_NOTCH_VALIDATED, FZ_NOTCH_VALIDATED, FZ_ROOT_LENGTH);
    printf("\nmodel (scenario key model:):\n");
    print_wrapped(text, 2);
  }
  fz_registry_free(r);
  return EXIT_OK;
}

/* flexzoo verify HINGE [NAME=VALUE ...]: exit 1 when a check fails. */
static int cmd_verify(const options *o) {
  fz_registry *r;
  const fz_plugin_entry *e;
  double values[FZ_MAX_PARAMS];
  fz_error err = {0, ""};
  int rc;
  if (o->nargs < 1)
    return usage_error("verify needs a hinge name", NULL);
  if (!(r = open_registry(o, 0)))
    return EXIT_FAIL;
  if (!(e = fz_registry_find(r, o->args[0]))) {
    fprintf(stderr,
            "flexzoo: no hinge plugin named '%s' (see 'flexzoo list')\n",
            o->args[0]);
    fz_registry_free(r);
    return EXIT_FAIL;
  }
  if (e->type->nparams > FZ_MAX_PARAMS) { /* as a scenario would say */
    fprintf(stderr,
            "flexzoo: verify %s: %zu parameters, a case takes at most %d\n",
            e->type->name, e->type->nparams, FZ_MAX_PARAMS);
    fz_registry_free(r);
    return EXIT_FAIL;
  }
  for (size_t i = 0; i < e->type->nparams && i < FZ_MAX_PARAMS; ++i)
    values[i] = e->type->params[i].def;
  for (int a = 1; a < o->nargs; ++a) {
    const char *eq = strchr(o->args[a], '=');
    size_t i, n = eq ? (size_t)(eq - o->args[a]) : 0;
    char *end;
    double val;
    for (i = 0; eq && i < e->type->nparams; ++i)
      if (strlen(e->type->params[i].name) == n &&
          strncmp(e->type->params[i].name, o->args[a], n) == 0)
        break;
    if (!eq || i == e->type->nparams) {
      fprintf(stderr,
              "flexzoo: verify %s: '%s' is not NAME=VALUE with one "
              "of its parameters (",
              e->type->name, o->args[a]);
      for (size_t k = 0; k < e->type->nparams; ++k)
        fprintf(stderr, "%s%s", k ? ", " : "", e->type->params[k].name);
      fprintf(stderr, "; see 'flexzoo describe %s')\n", e->type->name);
      fz_registry_free(r);
      return EXIT_USAGE;
    }
    val = strtod(eq + 1, &end);
    if (end == eq + 1 || *end || !isfinite(val) ||
        !(val >= e->type->params[i].min && val <= e->type->params[i].max)) {
      fprintf(stderr,
              "flexzoo: verify %s: %s = '%s' %s is not a number in [%g, "
              "%g]\n",
              e->type->name, e->type->params[i].name, eq + 1,
              e->type->params[i].unit, e->type->params[i].min,
              e->type->params[i].max);
      fz_registry_free(r);
      return EXIT_USAGE;
    }
    values[i] = val;
  }
  rc = fz_verify(r, e, values, stdout, &err);
  fz_registry_free(r);
  if (rc < 0) {
    fprintf(stderr, "flexzoo: verify %s: %s\n", o->args[0], err.msg);
    return EXIT_FAIL;
  }
  return rc > 0 ? EXIT_FAIL : EXIT_OK;
}

/* The built cases of a scenario: models and their results. */
typedef struct built_cases {
  fz_model **models;
  fz_run_result *res;
  int n;
} built_cases;

static void built_free(built_cases *b) {
  for (int i = 0; i < b->n; ++i) {
    fz_model_free(b->models[i]);
    fz_run_result_clear(&b->res[i]);
  }
  free(b->models);
  free(b->res);
  memset(b, 0, sizeof *b);
}

/* Models kept from the check to the solve, at most this many unknowns in
 * all (a few tens of MB); the others are built again when their turn
 * comes (building is cheap next to solving such models). */
#define KEEP_UNKNOWNS 20000

/* Validate everything but the solve: scenario, plugins, parameters, and the
 * model build (thickness laws, constraints). The models are kept in @p b
 * for `run`, so that nothing small is built twice (up to KEEP_UNKNOWNS;
 * NULL entries are to be rebuilt); with @p b NULL each is freed at once. */
/* Discretisations finer than this are checked at this many control points
 * per beam: everything a check can find (plugin, parameters, thickness
 * laws, constraints, quadrature) does not depend on the number, and
 * building 4 096 large models only to throw them away took minutes. */
#define CHECK_CONTROL_POINTS 256

/* What a check learned beyond "ok". */
typedef struct check_stats {
  int reduced;     /* cases checked at CHECK_CONTROL_POINTS */
  double unknowns; /* in all, at full size (estimated for reduced) */
} check_stats;

/* Validate everything but the solve: scenario, plugins, parameters, and the
 * model build (thickness laws, constraints). The models are kept in @p b
 * for `run`, so that nothing small is built twice (up to KEEP_UNKNOWNS;
 * NULL entries are built when their turn comes); with @p b NULL each is
 * freed at once. A case with more than CHECK_CONTROL_POINTS per beam is
 * built at that size: its full model only when it will be kept. */
static int check_scenario(const char *file, fz_registry *r, fz_scenario **out,
                          built_cases *b, check_stats *cs) {
  fz_error err = {0};
  fz_scenario *s = fz_scenario_load(file, &err);
  built_cases local = {0};
  check_stats st = {0, 0.0};
  size_t kept = 0;
  int nbad = 0;
  if (!s) {
    /* Every error of the file, not only the first (up to a limit). */
    fz_error all[FZ_CHECK_MAX_ERRORS];
    const int n = fz_scenario_errors(file, all, FZ_CHECK_MAX_ERRORS);
    if (n <= 0)
      fprintf(stderr, "%s\n", err.msg);
    for (int i = 0; i < n; ++i)
      fprintf(stderr, "%s\n", all[i].msg);
    if (n >= FZ_CHECK_MAX_ERRORS)
      fprintf(stderr, "flexzoo: %s: stopped after %d errors\n", file, n);
    return EXIT_FAIL;
  }
  local.models = calloc((size_t)s->ncases, sizeof *local.models);
  local.res = calloc((size_t)s->ncases, sizeof *local.res);
  if (!local.models || !local.res) {
    fprintf(stderr, "flexzoo: out of memory\n");
    built_free(&local);
    fz_scenario_free(s);
    return EXIT_FAIL;
  }
  for (int i = 0; i < s->ncases; ++i) {
    fz_case small = s->cases[i];
    const int full_cp = small.disc.control_points;
    const int reduce = full_cp > CHECK_CONTROL_POINTS;
    fz_model *m;
    double unknowns;
    if (reduce)
      small.disc.control_points = CHECK_CONTROL_POINTS;
    m = fz_case_build(&small, r, file, &local.res[i], &err);
    if (!m) { /* (the other cases are checked too) */
      fprintf(stderr, "%s\n", err.msg);
      local.n = i + 1;
      if (++nbad < FZ_CHECK_MAX_ERRORS)
        continue;
      built_free(&local);
      fz_scenario_free(s);
      return EXIT_FAIL;
    }
    local.n = i + 1;
    /* What the build found wrong with the hinge (a run prints it with the
     * rest of the case's warnings). */
    for (int k = 0; !b && k < local.res[i].nwarnings; ++k)
      if (strcmp(local.res[i].warning_kind[k], "free-end") == 0)
        fprintf(stderr, "flexzoo: warning: case '%s': %s\n", s->cases[i].name,
                local.res[i].warnings[k]);
    /* Two coordinates per control point and beam, the bodies' three each,
     * the constraint rows: scaled from the small model when reduced. */
    unknowns = (double)local.res[i].ndof + (double)local.res[i].nconstraints;
    if (reduce && m) {
      const double bodies = 3.0 * fz_model_body_count(m);
      unknowns = ((double)local.res[i].ndof - bodies) * full_cp /
                     CHECK_CONTROL_POINTS +
                 bodies + (double)local.res[i].nconstraints;
      ++st.reduced;
      fz_model_free(m);
      m = NULL;
      if (b && kept + unknowns <= KEEP_UNKNOWNS &&
          !(m = fz_case_build(&s->cases[i], r, file, &local.res[i], &err))) {
        fprintf(stderr, "%s\n", err.msg);
        built_free(&local);
        fz_scenario_free(s);
        return EXIT_FAIL;
      }
    }
    st.unknowns += unknowns;
    if (b && m && kept + unknowns <= KEEP_UNKNOWNS) {
      local.models[i] = m;
      kept += (size_t)unknowns;
    } else {
      fz_model_free(m);
    }
  }
  if (nbad) {
    built_free(&local);
    fz_scenario_free(s);
    return EXIT_FAIL;
  }
  if (b)
    *b = local;
  else
    built_free(&local);
  if (cs)
    *cs = st;
  *out = s;
  return EXIT_OK;
}

static int cmd_check(const options *o) {
  fz_registry *r;
  fz_scenario *s = NULL;
  check_stats st;
  int rc;
  if (o->nargs != 1)
    return usage_error("check needs one scenario file", NULL);
  if (!(r = open_registry(o, 0)))
    return EXIT_FAIL;
  rc = check_scenario(o->args[0], r, &s, NULL, &st);
  if (rc == EXIT_OK && !o->quiet) {
    size_t variants = 0;
    int swept = 0;
    for (int i = 0; i < s->ncases; ++i)
      if (s->cases[i].sweep) {
        ++swept;
        variants += s->cases[i].sweep->nvariants;
      }
    printf("%s: ok, %d case%s", o->args[0], s->ncases,
           s->ncases == 1 ? "" : "s");
    if (swept)
      printf(" (%d with a sweep: %zu variant%s)", swept, variants,
             variants == 1 ? "" : "s");
    if (st.reduced)
      printf(" (%d checked with %d control points per beam: a run builds "
             "them at full size, %.3g unknowns in all)",
             st.reduced, CHECK_CONTROL_POINTS, st.unknowns);
    printf("\n");
  }
  fz_scenario_free(s);
  fz_registry_free(r);
  return rc;
}

/* ------------------------------------------------------------- run --- */

/* The output directory and gnuplot's PID (minus the process group of the
 * gnuplots drawing a run's figures), for the interrupt handler: the only
 * state it touches, through async-signal-safe calls. */
static fz_outdir *volatile signal_dir;
static volatile sig_atomic_t signal_child;

/* SIGINT, SIGTERM, SIGHUP while running: temporaries removed, gnuplot
 * stopped, then the process dies of the signal (exit status 128 + signal
 * to the shell: 130, 143). The manifest stays as last written, without
 * "complete". */
static void on_signal(int sig) {
  if (signal_child != 0) /* (minus a process group: every gnuplot) */
    kill((pid_t)signal_child, SIGTERM);
  fz_outdir_abort_temporaries(signal_dir);
  signal(sig, SIG_DFL);
  raise(sig);
}

/* While a study runs, the first interrupt only asks it to stop: the
 * variants being solved finish, the summary is written with the rest
 * pending (--resume completes it), then the process dies of the signal.
 * A second one stops at once. */
static volatile sig_atomic_t sweep_stop;

static void on_signal_sweep(int sig) {
  if (sweep_stop) {
    on_signal(sig);
    return;
  }
  sweep_stop = sig;
}

static void catch_sweep_signals(int on) {
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on ? on_signal_sweep : on_signal;
  sigemptyset(&sa.sa_mask);
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; ++i)
    sigaction(sigs[i], &sa, NULL);
}

/* Hold the interrupts (they are delivered when released) while a case's
 * files are renamed into place and the manifest records them: a file is
 * never in place without the manifest listing it. */
static void hold_signals(int hold) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  sigprocmask(hold ? SIG_BLOCK : SIG_UNBLOCK, &set, NULL);
}

static void catch_signals(fz_outdir *d) {
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction sa;
  signal_dir = d;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = d ? on_signal : SIG_DFL;
  sigemptyset(&sa.sa_mask);
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; ++i)
    sigaddset(&sa.sa_mask, sigs[i]);
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; ++i)
    sigaction(sigs[i], &sa, NULL);
}

/* A case's output files while it runs: the rows go into them as they are
 * computed (none is kept in memory), and they are renamed into place only
 * when the case has finished. */
typedef struct case_out {
  fz_outdir *d;
  const fz_case *c;
  fz_run_result *res;
  fz_outfile *csv, *json, *shape;
  long shape_rows;
  fz_report_data *data; /* the rows and shapes again, for the report */
  int status;           /* FZ_WRITE_* of the first failure, 0 */
  int err_no;           /* its errno */
  const char *failed;   /* the file that failed */
} case_out;

static int stream_row(const fz_sample *row, void *ctx) {
  case_out *o = ctx;
  int rc = 0;
  errno = 0;
  if (o->csv &&
      (rc = fz_csv_row(fz_outfile_stream(o->csv), o->c, o->res, row)) != 0)
    o->failed = "csv";
  else if ((rc = fz_json_row(fz_outfile_stream(o->json), o->c, o->res, row,
                             o->res->nsamples)) != 0)
    o->failed = "json";
  else if (o->data && fz_report_data_row(o->data, row) < 0) {
    o->failed = "json";
    errno = ENOMEM;
    rc = FZ_WRITE_IO;
  }
  if (rc) {
    o->status = rc;
    o->err_no = errno;
  }
  return rc;
}

static int stream_shape(const fz_shape_row *row, void *ctx) {
  case_out *o = ctx;
  int rc;
  errno = 0;
  if ((rc = fz_shape_row_write(fz_outfile_stream(o->shape), o->res, row))) {
    o->failed = "shape.csv";
    o->status = rc;
    o->err_no = errno;
  } else if (o->data && fz_report_data_shape(o->data, row) < 0) {
    o->failed = "shape.csv";
    o->status = rc = FZ_WRITE_IO;
    o->err_no = ENOMEM;
  }
  ++o->shape_rows;
  return rc;
}

/* Open the case's files and write their headers; 0 or -1 (printed to
 * @p msg). */
static int case_begin(case_out *o, FILE *msg) {
  fz_error err = {0};
  char file[FZ_NAME_MAX + 16];
  if (o->c->output.formats & FZ_FMT_CSV) {
    snprintf(file, sizeof file, "%s.csv", o->c->name);
    if (!(o->csv = fz_outfile_create(o->d, file, &err)))
      goto fail;
    if (fz_csv_begin(fz_outfile_stream(o->csv), o->c, o->res) != 0)
      goto io;
  }
  if (o->c->output.report && !(o->data = fz_report_data_new())) {
    snprintf(file, sizeof file, "%s (report)", o->c->name);
    errno = ENOMEM;
    goto io;
  }
  if (o->c->output.quantities & FZ_Q_SHAPE) {
    snprintf(file, sizeof file, "%s-shape.csv", o->c->name);
    if (!(o->shape = fz_outfile_create(o->d, file, &err)))
      goto fail;
    if (fz_shape_begin(fz_outfile_stream(o->shape)) != 0)
      goto io;
    o->res->shape_fn = stream_shape;
    o->res->shape_ctx = o;
  }
  snprintf(file, sizeof file, "%s.json", o->c->name);
  if (!(o->json = fz_outfile_create(o->d, file, &err)))
    goto fail;
  if (fz_json_begin(fz_outfile_stream(o->json), o->c, o->res) != 0)
    goto io;
  o->res->row_fn = stream_row;
  o->res->row_ctx = o;
  return 0;
io:
  fprintf(msg, "flexzoo: writing %s/%s: %s\n", fz_outdir_path(o->d), file,
          strerror(errno));
  goto drop;
fail:
  fprintf(msg, "flexzoo: %s\n", err.msg);
drop:
  fz_outfile_abort(o->csv);
  fz_outfile_abort(o->json);
  fz_outfile_abort(o->shape);
  o->csv = o->json = o->shape = NULL;
  return -1;
}

/* Finish the case's files (@p ok) or drop them; 0 or -1 (printed). */
static int case_end(case_out *o, int ok) {
  fz_error err = {0};
  const long rows = (long)o->res->nsamples;
  int rc = 0;
  if (ok && fz_json_end(fz_outfile_stream(o->json), o->c, o->res) != 0) {
    fprintf(stderr, "flexzoo: writing %s/%s.json: %s\n", fz_outdir_path(o->d),
            o->c->name, strerror(errno));
    ok = 0;
  }
  if (!ok) {
    fz_outfile_abort(o->csv);
    fz_outfile_abort(o->json);
    fz_outfile_abort(o->shape);
    return -1;
  }
  if (o->shape) {
    fz_outfile_set_rows(o->shape, o->shape_rows);
    if (fz_outfile_commit(o->shape, &err) < 0) {
      fprintf(stderr, "flexzoo: %s\n", err.msg);
      fz_outfile_abort(o->csv);
      fz_outfile_abort(o->json);
      return -1;
    }
  }
  if (o->csv) {
    fz_outfile_set_rows(o->csv, rows);
    if (fz_outfile_commit(o->csv, &err) < 0) {
      fprintf(stderr, "flexzoo: %s\n", err.msg);
      fz_outfile_abort(o->json);
      return -1;
    }
  }
  /* CASE.json holds the rows only when the formats list json. */
  fz_outfile_set_rows(o->json,
                      (o->c->output.formats & FZ_FMT_JSON) ? rows : -1);
  if (fz_outfile_commit(o->json, &err) < 0) {
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    rc = -1;
  }
  return rc;
}

/* A case that failed leaves no earlier file of its name. */
static void remove_case_files(fz_outdir *d, const fz_case *c) {
  static const char *const ext[] = {".csv", ".json", "-shape.csv"};
  for (size_t k = 0; k < sizeof ext / sizeof ext[0]; ++k) {
    char file[FZ_NAME_MAX + 16];
    fz_error err = {0};
    snprintf(file, sizeof file, "%s%s", c->name, ext[k]);
    if (fz_outdir_remove(d, file, &err) < 0)
      fprintf(stderr, "flexzoo: %s\n", err.msg);
  }
}

static int write_manifest(fz_outdir *d, const fz_manifest_info *info,
                          int complete) {
  fz_error err = {0};
  if (fz_outdir_manifest(d, info, complete, &err) < 0) {
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    return -1;
  }
  return 0;
}

/* Where case's model puts the bodies and the pivot, for the figures. */
static void model_geometry(const fz_model *m, fz_plot_geometry *g) {
  double *q = malloc(fz_model_ndof(m) * sizeof *q);
  g->known = 0;
  if (!q)
    return;
  fz_model_reference_state(m, q);
  if (fz_model_body_outline(m, q, 0, g->edge[0]) == 0 &&
      fz_model_body_outline(m, q, 1, g->edge[1]) == 0) {
    fz_model_pivot(m, g->pivot);
    fz_model_frame_origin(m, q, g->origin);
    g->known = 1;
  }
  free(q);
}

/* Rank 0 of several: the others are in the study and wait for its word. */
static int ranks_wait;

static int online_cpus(void) {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n >= 1 ? (int)(n < 1024 ? n : 1024) : 1;
}

/* ------------------------------------------------- the single cases --- */

/* One single case, solved by a worker thread and committed by the main
 * thread in case order. */
typedef struct plain_job {
  case_out co;
  int skip;  /* a swept case, or a shard other than the first */
  int ok;    /* built, begun and solved */
  int begun; /* its files are open */
  int done;  /* the worker is through with it */
  char *msg; /* what it has to say (stderr), printed when committed */
  size_t msglen;
} plain_job;

typedef struct plain_run {
  const fz_scenario *s;
  fz_registry *r;
  fz_outdir *d;
  const options *o;
  built_cases *b;
  fz_plot_geometry *geo;
  fz_process_times proc;
  int progress, threads; /* -j */
  plain_job *jobs;
  fz_report_case *report; /* what DIR/index.html says of each case */
  pthread_mutex_t mu, io;
  pthread_cond_t cv;
  int next, committed, stop, window;
} plain_run;

/* Build, open the files of and solve case @p i; everything it would print
 * goes into the job's message. */
static void plain_solve(plain_run *pr, int i) {
  const fz_case *c = &pr->s->cases[i];
  fz_run_result *res = &pr->b->res[i];
  plain_job *j = &pr->jobs[i];
  const options *o = pr->o;
  FILE *m = open_memstream(&j->msg, &j->msglen);
  fz_error err = {0};
  int solved = 0;
  if (!m)
    m = stderr;
  j->co.d = pr->d;
  j->co.c = c;
  j->co.res = res;
  if (pr->progress)
    fprintf(m, "flexzoo: %s (%s) ...", c->name, c->plugin);
  if (!pr->b->models[i])
    pr->b->models[i] = fz_case_build(c, pr->r, o->args[0], res, &err);
  if (pr->b->models[i])
    res->process = pr->proc;
  if (!pr->b->models[i]) {
    fprintf(m, "%s%s\n", pr->progress ? "\n" : "", err.msg);
  } else {
    int begun;
    pthread_mutex_lock(&pr->io);
    begun = case_begin(&j->co, m) == 0;
    pthread_mutex_unlock(&pr->io);
    j->begun = begun;
    if (begun)
      solved = fz_case_solve(c, pr->b->models[i], o->args[0], res, &err) == 0;
    if (begun && !solved) {
      if (pr->progress)
        fputc('\n', m);
      if (j->co.status == FZ_WRITE_NOT_COMPUTED)
        fprintf(m,
                "flexzoo: writing %s/%s.%s: a requested quantity was not "
                "computed\n",
                o->outdir, c->name, j->co.failed);
      else if (j->co.status)
        fprintf(m, "flexzoo: writing %s/%s.%s: %s\n", o->outdir, c->name,
                j->co.failed, strerror(j->co.err_no));
      else
        fprintf(m, "%s\n", err.msg);
    } else if (solved && pr->progress) {
      fprintf(m, " %zu rows, %.3g s CPU", res->nsamples,
              res->time_build + res->time_solve);
      if (c->material.yield_strength > 0.0 && res->load_path &&
          isfinite(res->allowable_load_factor))
        fprintf(m, ", allowable load factor %.6g (%.4g MPa)",
                res->allowable_load_factor,
                c->material.yield_strength / c->material.safety_factor);
      else if (c->material.yield_strength > 0.0 && isfinite(res->allowable_deg))
        fprintf(m, ", allowable rotation %.6g deg (%.4g MPa)",
                res->allowable_deg,
                c->material.yield_strength / c->material.safety_factor);
      else if (c->material.yield_strength > 0.0)
        fprintf(m, ", below the allowable %.4g MPa (at most %.3g of it)",
                c->material.yield_strength / c->material.safety_factor,
                res->stress_ratio_max);
      fputc('\n', m);
    }
    /* The critical points met: where the path stopped, or those an
     * arc-length walk passed. */
    for (int k = 0; solved && k < res->stats.ncritical; ++k) {
      const double at = res->stats.critical[k].parameter;
      const char *kind = res->stats.critical[k].kind == FZ_CRITICAL_LIMIT
                             ? "limit point"
                             : "bifurcation (buckling)";
      const char *then = res->stats.passed_critical
                             ? (res->stats.critical[k].kind == FZ_CRITICAL_LIMIT
                                    ? "passed by arc length"
                                    : "the path stays on its branch")
                             : "the path stops there";
      if (res->load_path)
        fprintf(m,
                "flexzoo: case '%s': %s at load factor %.10g (theta = "
                "%.6g deg): %s\n",
                c->name, kind, at,
                res->stats.critical[k].theta * (180.0 / M_PI), then);
      else
        fprintf(m, "flexzoo: case '%s': %s at theta = %.10g deg: %s\n", c->name,
                kind, at * (180.0 / M_PI), then);
    }
    if (solved && !o->quiet)
      for (int k = 0; k < res->nwarnings; ++k)
        fprintf(m, "flexzoo: warning: case '%s': %s\n", c->name,
                res->warnings[k]);
    /* Done with the model: its memory goes before the commit. */
    if (pr->geo)
      model_geometry(pr->b->models[i], &pr->geo[i]);
    /* The report's data of the case, made here, in parallel. */
    if (solved && j->co.data &&
        fz_report_data_finish(j->co.data, c, res,
                              pr->geo ? &pr->geo[i] : NULL) < 0) {
      fprintf(m, "flexzoo: case '%s': report: out of memory\n", c->name);
      solved = 0;
    }
  }
  fz_model_free(pr->b->models[i]);
  pr->b->models[i] = NULL;
  j->ok = solved;
  if (m != stderr)
    fclose(m);
}

static void *plain_worker(void *arg) {
  plain_run *pr = arg;
  sigset_t all;
  sigfillset(&all); /* the main thread takes the signals */
  pthread_sigmask(SIG_BLOCK, &all, NULL);
  for (;;) {
    int i;
    pthread_mutex_lock(&pr->mu);
    /* Not too far ahead of the commits: open files and memory bounded. */
    while (!pr->stop && pr->next < pr->s->ncases &&
           pr->next >= pr->committed + pr->window)
      pthread_cond_wait(&pr->cv, &pr->mu);
    if (pr->stop || pr->next >= pr->s->ncases) {
      pthread_mutex_unlock(&pr->mu);
      return NULL;
    }
    i = pr->next++;
    pthread_mutex_unlock(&pr->mu);
    if (!pr->jobs[i].skip)
      plain_solve(pr, i);
    pthread_mutex_lock(&pr->mu);
    pr->jobs[i].done = 1;
    pthread_cond_broadcast(&pr->cv);
    pthread_mutex_unlock(&pr->mu);
  }
}

/* Solve the single cases of the scenario (a shard other than the first has
 * none); stops at the first that fails, as a serial run would. */
static int plain_cases(plain_run *pr, fz_manifest_info *info, int *any_plots) {
  const int n = pr->s->ncases;
  const int nt = pr->threads;
  pthread_t *tids;
  int started = 0, rc = EXIT_OK, todo = 0;
  pr->jobs = calloc((size_t)n, sizeof *pr->jobs);
  tids = calloc((size_t)nt, sizeof *tids);
  if (!pr->jobs || !tids) {
    fprintf(stderr, "flexzoo: out of memory\n");
    free(pr->jobs);
    free(tids);
    return EXIT_FAIL;
  }
  for (int i = 0; i < n; ++i) {
    /* A study's variants run after the single cases, all in one queue; a
     * shard other than the first solves only variants. */
    pr->jobs[i].skip = pr->s->cases[i].sweep || pr->o->shard_k > 0;
    if (pr->jobs[i].skip) {
      fz_model_free(pr->b->models[i]);
      pr->b->models[i] = NULL;
    } else {
      ++todo;
    }
  }
  pthread_mutex_init(&pr->mu, NULL);
  pthread_mutex_init(&pr->io, NULL);
  pthread_cond_init(&pr->cv, NULL);
  pr->window = 2 * nt;
  for (int t = 0; todo && t < nt && t < todo; ++t)
    if (pthread_create(&tids[t], NULL, plain_worker, pr) == 0)
      ++started;
  if (todo && !started) {
    fprintf(stderr, "flexzoo: cannot start a thread\n");
    rc = EXIT_FAIL;
  }
  for (int i = 0; i < n && rc == EXIT_OK && started; ++i) {
    plain_job *j = &pr->jobs[i];
    const fz_case *c = &pr->s->cases[i];
    int ok;
    pthread_mutex_lock(&pr->mu);
    while (!j->done)
      pthread_cond_wait(&pr->cv, &pr->mu);
    pthread_mutex_unlock(&pr->mu);
    if (j->skip)
      goto next;
    if (j->msg)
      fwrite(j->msg, 1, j->msglen, stderr);
    ok = j->ok;
    hold_signals(1);
    pthread_mutex_lock(&pr->io);
    if (j->begun && case_end(&j->co, ok) < 0)
      ok = 0;
    j->begun = 0;
    if (!ok) {
      rc = EXIT_FAIL;
      remove_case_files(pr->d, c);
      if (info->nfailed < (int)(sizeof info->failed / sizeof info->failed[0]))
        info->failed[info->nfailed++] = c->name;
    }
    *any_plots |= ok && c->output.plots;
    if (pr->report) {
      fz_report_case_keep(&pr->report[i], c, &pr->b->res[i], ok,
                          ok ? j->co.data : NULL);
      if (ok)
        j->co.data = NULL; /* the report's now */
    }
    write_manifest(pr->d, info, 0);
    pthread_mutex_unlock(&pr->io);
    hold_signals(0);
  next:
    fz_run_result_clear(&pr->b->res[i]);
    pthread_mutex_lock(&pr->mu);
    pr->committed = i + 1;
    pthread_cond_broadcast(&pr->cv);
    pthread_mutex_unlock(&pr->mu);
  }
  /* A failure stops the run: what the workers have in hand is dropped. */
  pthread_mutex_lock(&pr->mu);
  pr->stop = 1;
  pthread_cond_broadcast(&pr->cv);
  pthread_mutex_unlock(&pr->mu);
  for (int t = 0; t < started; ++t)
    pthread_join(tids[t], NULL);
  for (int i = 0; i < n; ++i) {
    if (pr->jobs[i].begun)
      case_end(&pr->jobs[i].co, 0);
    fz_report_data_free(pr->jobs[i].co.data);
    fz_model_free(pr->b->models[i]);
    pr->b->models[i] = NULL;
    free(pr->jobs[i].msg);
  }
  pthread_mutex_destroy(&pr->mu);
  pthread_mutex_destroy(&pr->io);
  pthread_cond_destroy(&pr->cv);
  free(pr->jobs);
  free(tids);
  return rc;
}

static int cmd_run(const options *o) {
  fz_registry *r;
  fz_scenario *s = NULL;
  fz_outdir *d;
  built_cases b = {0};
  fz_plot_geometry *geo = NULL;
  fz_report_case *report = NULL;
  fz_plot_renderer *renderer = NULL;
  fz_process_times proc;
  fz_manifest_info info;
  fz_error derr = {0};
  char sha[65], tag[48];
  int rc, progress = !o->quiet && isatty(STDERR_FILENO), any_plots = 0;
  int nswept = 0;
  sweep_opts so;
  sweep_totals st;
  memset(&so, 0, sizeof so);
  memset(&st, 0, sizeof st);
  if (o->nargs != 1)
    return usage_error("run needs one scenario file", NULL);
  if (!(r = open_registry(o, 0)))
    return EXIT_FAIL;
  rc = check_scenario(o->args[0], r, &s, &b, NULL);
  if (rc != EXIT_OK) {
    fz_registry_free(r);
    return rc;
  }
  for (int i = 0; i < s->ncases; ++i)
    nswept += s->cases[i].sweep != NULL;
  so.threads = o->jobs > 0 ? o->jobs : online_cpus();
  so.shard_k = o->shard_k;
  so.shard_n = o->shard_n;
  so.resume = o->resume;
  so.progress = progress;
  so.stop = &sweep_stop;
  if (sweep_mpi_ranks() > 1) {
    for (int i = 0; i < s->ncases; ++i)
      if (s->cases[i].sweep && s->cases[i].output.variants) {
        if (sweep_mpi_rank() == 0)
          fprintf(stderr,
                  "flexzoo: case '%s': output.variants is written by one "
                  "process: use threads (-j) or shards (--shard), not MPI "
                  "ranks\n",
                  s->cases[i].name);
        built_free(&b);
        fz_scenario_free(s);
        fz_registry_free(r);
        return EXIT_FAIL;
      }
    if (sweep_mpi_rank() > 0) {
      /* Another rank: solve what rank 0 hands out, write nothing. */
      sweep_totals t;
      built_free(&b);
      so.progress = 0;
      rc = nswept && sweep_run(s, r, NULL, &so, &t) < 0 ? EXIT_FAIL : EXIT_OK;
      fz_scenario_free(s);
      fz_registry_free(r);
      return rc;
    }
    /* The other ranks now wait for work from this one. */
    ranks_wait = nswept > 0;
  }
  if (o->shard_n > 1 && !nswept) {
    fprintf(stderr, "flexzoo: --shard: %s has no case with a sweep\n",
            o->args[0]);
    built_free(&b);
    fz_scenario_free(s);
    fz_registry_free(r);
    return EXIT_USAGE;
  }
  /* The output directory before anything is solved: a link, a file in
   * its place or another run holding it stop the run here. */
  if (o->shard_n > 1)
    snprintf(tag, sizeof tag, "%d-of-%d", o->shard_k, o->shard_n);
  if (!(d = fz_outdir_open_shard(o->outdir, o->shard_n > 1 ? tag : NULL,
                                 &derr))) {
    fprintf(stderr, "flexzoo: %s\n", derr.msg);
    built_free(&b);
    fz_scenario_free(s);
    fz_registry_free(r);
    return EXIT_FAIL;
  }
  /* The plots directory too, when there will be plots (a link there is
   * refused now, not after the cases have been solved). */
  for (int i = 0; i < s->ncases; ++i)
    if (s->cases[i].output.plots && (s->cases[i].output.formats & FZ_FMT_CSV)) {
      if (fz_outdir_fd(d, FZ_PLOT_SUBDIR, &derr) < 0) {
        fprintf(stderr, "flexzoo: %s\n", derr.msg);
        fz_outdir_close(d);
        built_free(&b);
        fz_scenario_free(s);
        fz_registry_free(r);
        return EXIT_FAIL;
      }
      break;
    }
  catch_signals(d);
  /* The figures' geometry, from each model (NULL: the paper's). */
  geo = calloc((size_t)s->ncases, sizeof *geo);
  for (int i = 0; i < s->ncases && !report; ++i)
    if (s->cases[i].output.report)
      report = calloc((size_t)s->ncases, sizeof *report);
  memset(&info, 0, sizeof info);
  info.scenario = o->args[0];
  info.scenario_sha256 =
      fz_sha256_file(o->args[0], sha, &derr) == 0 ? sha : NULL;
  so.sha256 = info.scenario_sha256;
  if (o->resume) {
    /* Only a summary of this very scenario is resumed. */
    const char *prev = fz_outdir_previous_sha256(d);
    if (prev && (!info.scenario_sha256 || strcmp(prev, sha) != 0)) {
      fprintf(stderr,
              "flexzoo: cannot resume: the last run into %s (%s) was of "
              "another scenario, or %s has changed since (SHA-256 %.12s..., "
              "now %.12s...); run without --resume\n",
              o->outdir, fz_outdir_manifest_name(d), o->args[0], prev,
              info.scenario_sha256 ? sha : "unknown");
      rc = EXIT_FAIL;
    } else if (sweep_check_resume(s, d, &so) < 0) {
      rc = EXIT_FAIL;
    }
    if (rc != EXIT_OK) {
      /* Refused before anything was written. */
      catch_signals(NULL);
      fz_outdir_close(d);
      built_free(&b);
      free(geo);
      free(report);
      fz_scenario_free(s);
      fz_registry_free(r);
      return rc;
    }
  }
  if (write_manifest(d, &info, 0) < 0)
    rc = EXIT_FAIL;
  /* The fixed costs: everything before the first solve. */
  memset(&proc, 0, sizeof proc);
  proc.start_wall = program_start;
  proc.scenario_path = o->args[0];
  proc.scenario_sha256 = info.scenario_sha256;
  proc.start_utc = (long long)program_start_utc;
  proc.startup_wall = clock_s(CLOCK_MONOTONIC) - program_start;
  proc.startup_cpu = clock_s(CLOCK_PROCESS_CPUTIME_ID);
  /* The single cases: solved in -j threads, committed here in case order
   * (messages printed, files renamed into place, manifest written), so
   * that the files and the messages do not depend on the threads. */
  if (rc == EXIT_OK) {
    plain_run pr;
    memset(&pr, 0, sizeof pr);
    pr.s = s;
    pr.r = r;
    pr.d = d;
    pr.o = o;
    pr.b = &b;
    pr.geo = geo;
    pr.proc = proc;
    pr.progress = progress;
    pr.threads = so.threads;
    pr.report = report;
    /* The gnuplots start now, while the cases are solved: their start
     * costs more than most figures. (Without one, the figures are drawn
     * as before, below.) */
    {
      const char *env = getenv("FLEXZOO_GNUPLOT");
      const char *gnuplot = env && *env ? env : FZ_GNUPLOT;
      unsigned formats = 0; /* what the plotted cases ask for, together */
      for (int i = 0; i < s->ncases; ++i)
        if (!s->cases[i].sweep && (s->cases[i].output.formats & FZ_FMT_CSV))
          formats |= (unsigned)s->cases[i].output.plots;
      if (formats && gnuplot[0]) {
        fz_error err = {0};
        renderer =
            fz_plot_renderer_start(d, gnuplot, formats, &signal_child, &err);
      }
    }
    rc = plain_cases(&pr, &info, &any_plots);
  }
  built_free(&b);
  if (rc == EXIT_OK && nswept) {
    catch_sweep_signals(1);
    if (sweep_run(s, r, d, &so, &st) < 0)
      rc = EXIT_FAIL;
    catch_sweep_signals(0);
    if (sweep_stop) {
      /* Interrupted: the summaries hold what is done, the rest pending. */
      write_manifest(d, &info, 0);
      fprintf(stderr,
              "flexzoo: interrupted: %zu variant%s pending; run again with "
              "--resume to complete the study\n",
              st.pending, st.pending == 1 ? "" : "s");
      fz_outdir_close(d);
      signal((int)sweep_stop, SIG_DFL);
      raise((int)sweep_stop);
    }
    if (rc == EXIT_OK && st.failed) /* (after the figures: exit 1 below) */
      fprintf(stderr,
              "flexzoo: %zu of %zu variant%s failed (status failed in the "
              "summary, with the reason)\n",
              st.failed, st.variants, st.variants == 1 ? "" : "s");
    /* A whole study's figure (a shard's is drawn by merge). */
    for (int i = 0; o->shard_n == 1 && i < s->ncases; ++i) {
      const fz_case *c = &s->cases[i];
      const char *env = getenv("FLEXZOO_GNUPLOT");
      const char *gnuplot = env && *env ? env : FZ_GNUPLOT;
      char summary[FZ_NAME_MAX + 32], stem[FZ_NAME_MAX + 8];
      fz_error err = {0};
      int w;
      if (!c->sweep || !c->output.plots)
        continue;
      sweep_summary_name(c, &so, summary, sizeof summary);
      {
        const fz_plugin_entry *pe = fz_registry_find(r, c->plugin);
        w = fz_plot_sweep_script(d, c->name, summary, pe ? pe->type : NULL,
                                 &err);
      }
      snprintf(stem, sizeof stem, "%s-sweep", c->name);
      if (w < 0 ||
          (w > 0 && gnuplot[0] &&
           fz_plot_render_script(d, gnuplot, stem, (unsigned)c->output.plots,
                                 &signal_child, &err) < 0)) {
        fprintf(stderr, "flexzoo: plots failed: %s\n", err.msg);
        rc = EXIT_FAIL;
      }
    }
  }
  if (rc != EXIT_FAIL && any_plots) {
    /* Scripts first (they need only the CSVs), then the pictures. */
    fz_error err = {0};
    /* FLEXZOO_GNUPLOT overrides the gnuplot found at configure time (one
     * installed since, or another version). */
    const char *env = getenv("FLEXZOO_GNUPLOT");
    const char *gnuplot = env && *env ? env : FZ_GNUPLOT;
    const int n = fz_plot_write_scripts(s, geo, d, &err);
    unsigned formats = 0; /* what the plotted cases ask for, together */
    for (int i = 0; i < s->ncases; ++i)
      if (!s->cases[i].sweep)
        formats |= (unsigned)s->cases[i].output.plots;
    if (n <= 0 || !gnuplot[0]) {
      fz_plot_renderer_cancel(renderer);
      renderer = NULL;
    }
    const int failed =
        n < 0 || (n > 0 && gnuplot[0] &&
                  (renderer ? fz_plot_renderer_draw(renderer, &err)
                            : fz_plot_render_formats(d, gnuplot, formats,
                                                     &signal_child, &err)) < 0);
    renderer = NULL; /* (drawn or cancelled: freed) */
    if (failed) {
      fprintf(stderr, "flexzoo: plots failed: %s\n", err.msg);
      rc = EXIT_FAIL;
    } else if (n == 0 && !o->quiet) {
      fprintf(stderr, "flexzoo: no plots: no case with plots has CSV output "
                      "of a quantity the figures show\n");
    } else if (!gnuplot[0] && !o->quiet) {
      fprintf(stderr,
              "flexzoo: plots skipped: gnuplot not found at "
              "configure time; the scripts are in %s/" FZ_PLOT_SUBDIR
              "/ (run them with gnuplot)\n",
              o->outdir);
    }
  }
  fz_plot_renderer_cancel(renderer); /* (a run that failed: not drawn) */
  renderer = NULL;
  /* The report, last: it shows the CSVs and the figures as written. */
  if (rc != EXIT_FAIL && report) {
    fz_error err = {0};
    if (fz_report_write(s, report, geo, &proc, d, &err) < 0) {
      fprintf(stderr, "flexzoo: report failed: %s\n", err.msg);
      rc = EXIT_FAIL;
    }
  }
  /* Files of an earlier run that this one did not write again. */
  {
    const size_t nstale = fz_outdir_stale_count(d);
    if (nstale && o->clean) {
      size_t removed = 0;
      for (size_t k = 0; k < nstale; ++k) {
        fz_error err = {0};
        if (fz_outdir_remove(d, fz_outdir_stale(d, k), &err) == 0)
          ++removed;
        else
          fprintf(stderr, "flexzoo: %s\n", err.msg);
      }
      fz_outdir_forget_stale(d);
      if (!o->quiet)
        fprintf(stderr, "flexzoo: removed %zu file%s of an earlier run\n",
                removed, removed == 1 ? "" : "s");
    } else if (nstale) {
      fprintf(stderr,
              "flexzoo: warning: %zu file%s of an earlier run in %s %s not "
              "written by this one (listed as stale in " FZ_MANIFEST_NAME
              "; --clean removes them):",
              nstale, nstale == 1 ? "" : "s", o->outdir,
              nstale == 1 ? "was" : "were");
      for (size_t k = 0; k < nstale && k < 8; ++k)
        fprintf(stderr, " %s", fz_outdir_stale(d, k));
      fprintf(stderr, "%s\n", nstale > 8 ? " ..." : "");
    }
  }
  if (write_manifest(d, &info, 1) < 0)
    rc = EXIT_FAIL;
  /* A failed variant is a row, and the study's end: exit 1 says so. */
  if (rc == EXIT_OK && st.failed)
    rc = EXIT_FAIL;
  catch_signals(NULL);
  free(geo);
  for (int i = 0; report && i < s->ncases; ++i)
    fz_report_data_free(report[i].data);
  free(report);
  fz_outdir_close(d);
  fz_scenario_free(s);
  fz_registry_free(r);
  return rc;
}

/* What was printed must have been written: a full disk or a closed pipe
 * on standard output is a failure, not exit 0. */
static int finish_stdout(int rc) {
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "flexzoo: writing standard output: %s\n",
            strerror(errno ? errno : EIO));
    return rc ? rc : EXIT_FAIL;
  }
  return rc;
}

int main(int argc, char **argv) {
  options o;
  int rc;
  program_start = clock_s(CLOCK_MONOTONIC);
  program_start_utc = time(NULL);
  sweep_mpi_init(&argc, &argv);
  rc = parse_args(argc, argv, &o);
  if (rc != 0) {
    sweep_mpi_finalize();
    return rc < 0 ? finish_stdout(EXIT_OK) : rc;
  }
  if (strcmp(o.command, "list") == 0)
    rc = o.nargs ? usage_error("list takes no argument", NULL) : cmd_list(&o);
  else if (strcmp(o.command, "describe") == 0)
    rc = cmd_describe(&o);
  else if (strcmp(o.command, "check") == 0)
    rc = cmd_check(&o);
  else if (strcmp(o.command, "run") == 0)
    rc = cmd_run(&o);
  else if (strcmp(o.command, "verify") == 0)
    rc = cmd_verify(&o);
  else if (strcmp(o.command, "merge") == 0)
    rc = o.nargs != 1 ? usage_error("merge needs one output directory", NULL)
                      : sweep_merge(o.args[0], o.quiet);
  else
    rc = usage_error("unknown command", o.command);
  if (ranks_wait) /* (whatever ended the run on rank 0) */
    sweep_release_ranks();
  if (rc != EXIT_OK && sweep_mpi_rank() > 0)
    sweep_mpi_abort(rc); /* rank 0 would wait for this one for ever */
  sweep_mpi_finalize();
  return finish_stdout(rc);
}
