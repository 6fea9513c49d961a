/* flexzoo: the command-line front end (list, describe, check, run). */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <flexzoo/flexzoo.h>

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
    "DIR/CASE.json\n"
    "\n"
    "options:\n"
    "  -o, --output DIR     output directory for run (default: out)\n"
    "  --plugin-dir DIR     search DIR for plugins first (repeatable)\n"
    "  -q, --quiet          no progress messages\n"
    "  -h, --help           this text\n"
    "  -V, --version        version\n"
    "\n"
    "environment: FLEXZOO_PLUGIN_PATH (colon-separated plugin directories)\n"
    "exit status: 0 ok, 1 scenario or solver error, 2 usage error\n";

/* When main() started (CLOCK_MONOTONIC, s), for the fixed costs in
 * CASE.json; set once, before anything else runs. */
static double program_start;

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
  int ndirs, quiet;
  const char *command;
  const char *args[8];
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
  for (int i = 1; i < argc; ++i) {
    const char *a = argv[i];
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      fputs(usage_text, stdout);
      return -1;
    }
    if (strcmp(a, "-V") == 0 || strcmp(a, "--version") == 0) {
      printf("flexzoo %s (plugin ABI %d.%d)\n", fz_version(),
             FZ_PLUGIN_ABI_MAJOR, FZ_PLUGIN_ABI_MINOR);
      return -1;
    }
    if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0) {
      o->quiet = 1;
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
    } else if (o->nargs < 8) {
      o->args[o->nargs++] = a;
    } else {
      return usage_error("too many arguments", NULL);
    }
  }
  if (!o->command)
    return usage_error("no command given", NULL);
  return 0;
}

static fz_registry *open_registry(const options *o, int warn) {
  fz_error err = {0};
  fz_registry *r = fz_registry_new(&err);
  if (!r) {
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    return NULL;
  }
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
  if (warn)
    for (size_t i = 0; i < fz_registry_problem_count(r); ++i) {
      const fz_plugin_problem *p = fz_registry_problem(r, i);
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
  fz_registry_free(r);
  return EXIT_OK;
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
static int check_scenario(const char *file, fz_registry *r, fz_scenario **out,
                          built_cases *b) {
  fz_error err = {0};
  fz_scenario *s = fz_scenario_load(file, &err);
  built_cases local = {0};
  if (!s) {
    fprintf(stderr, "%s\n", err.msg);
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
  size_t kept = 0;
  for (int i = 0; i < s->ncases; ++i) {
    fz_model *m = fz_case_build(&s->cases[i], r, file, &local.res[i], &err);
    if (!m) {
      fprintf(stderr, "%s\n", err.msg);
      built_free(&local);
      fz_scenario_free(s);
      return EXIT_FAIL;
    }
    local.n = i + 1;
    kept += local.res[i].ndof + local.res[i].nconstraints;
    if (b && kept <= KEEP_UNKNOWNS)
      local.models[i] = m;
    else
      fz_model_free(m);
  }
  if (b)
    *b = local;
  else
    built_free(&local);
  *out = s;
  return EXIT_OK;
}

static int cmd_check(const options *o) {
  fz_registry *r;
  fz_scenario *s = NULL;
  int rc;
  if (o->nargs != 1)
    return usage_error("check needs one scenario file", NULL);
  if (!(r = open_registry(o, 0)))
    return EXIT_FAIL;
  rc = check_scenario(o->args[0], r, &s, NULL);
  if (rc == EXIT_OK && !o->quiet)
    printf("%s: ok, %d case%s\n", o->args[0], s->ncases,
           s->ncases == 1 ? "" : "s");
  fz_scenario_free(s);
  fz_registry_free(r);
  return rc;
}

/* mkdir -p */
static int make_dirs(const char *path) {
  char buf[4096];
  size_t n = strlen(path);
  if (n == 0 || n >= sizeof buf)
    return -1;
  memcpy(buf, path, n + 1);
  for (size_t i = 1; i <= n; ++i)
    if (buf[i] == '/' || buf[i] == '\0') {
      const char saved = buf[i];
      buf[i] = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST)
        return -1;
      buf[i] = saved;
    }
  return 0;
}

static int write_file(const char *dir, const char *name, const char *ext,
                      const fz_case *c, const fz_run_result *res,
                      int (*writer)(FILE *, const fz_case *,
                                    const fz_run_result *)) {
  char path[4096];
  FILE *f;
  int rc, saved = 0;
  snprintf(path, sizeof path, "%s/%s.%s", dir, name, ext);
  if (!(f = fz_output_open(path))) {
    fprintf(stderr, "flexzoo: cannot write %s: %s\n", path, strerror(errno));
    return -1;
  }
  /* errno of the first failure: the write, the flush or the close. */
  rc = writer(f, c, res);
  if (rc == FZ_WRITE_IO || fflush(f) != 0) {
    rc = FZ_WRITE_IO;
    saved = errno;
  }
  if (fclose(f) != 0 && rc == 0) {
    rc = FZ_WRITE_IO;
    saved = errno;
  }
  if (rc == FZ_WRITE_IO)
    fprintf(stderr, "flexzoo: writing %s: %s\n", path, strerror(saved));
  else if (rc < 0)
    fprintf(stderr,
            "flexzoo: writing %s: a requested quantity was not computed\n",
            path);
  if (rc < 0)
    remove(path);
  return rc;
}

static int cmd_run(const options *o) {
  fz_registry *r;
  fz_scenario *s = NULL;
  built_cases b = {0};
  fz_process_times proc;
  int rc, progress = !o->quiet && isatty(STDERR_FILENO), any_plots = 0;
  if (o->nargs != 1)
    return usage_error("run needs one scenario file", NULL);
  if (!(r = open_registry(o, 0)))
    return EXIT_FAIL;
  rc = check_scenario(o->args[0], r, &s, &b);
  if (rc != EXIT_OK) {
    fz_registry_free(r);
    return rc;
  }
  if (make_dirs(o->outdir) < 0) {
    fprintf(stderr, "flexzoo: cannot create output directory %s: %s\n",
            o->outdir, strerror(errno));
    built_free(&b);
    fz_scenario_free(s);
    fz_registry_free(r);
    return EXIT_FAIL;
  }
  /* The fixed costs: everything before the first solve. */
  proc.start_wall = program_start;
  proc.startup_wall = clock_s(CLOCK_MONOTONIC) - program_start;
  proc.startup_cpu = clock_s(CLOCK_PROCESS_CPUTIME_ID);
  for (int i = 0; i < s->ncases && rc == EXIT_OK; ++i) {
    const fz_case *c = &s->cases[i];
    fz_run_result *res = &b.res[i];
    fz_error err = {0};
    if (progress)
      fprintf(stderr, "flexzoo: %s (%s) ...", c->name, c->plugin);
    if (!b.models[i])
      b.models[i] = fz_case_build(c, r, o->args[0], res, &err);
    if (b.models[i])
      res->process = proc;
    if (!b.models[i] ||
        fz_case_solve(c, b.models[i], o->args[0], res, &err) < 0) {
      if (progress)
        fputc('\n', stderr);
      fprintf(stderr, "%s\n", err.msg);
      rc = EXIT_FAIL;
    } else {
      if (progress)
        fprintf(stderr, " %zu rows, %.3g s CPU\n", res->nsamples,
                res->time_build + res->time_solve);
      if (((c->output.formats & FZ_FMT_CSV) &&
           write_file(o->outdir, c->name, "csv", c, res, fz_write_csv) < 0) ||
          write_file(o->outdir, c->name, "json", c, res, fz_write_json) < 0)
        rc = EXIT_FAIL;
      any_plots |= c->output.plots;
    }
    /* Done with this case: its memory goes before the next one runs. */
    fz_model_free(b.models[i]);
    b.models[i] = NULL;
    fz_run_result_clear(res);
  }
  built_free(&b);
  if (rc == EXIT_OK && any_plots) {
    /* Scripts first (they need only the CSVs), then the pictures. */
    fz_error err = {0};
    const int n = fz_plot_write_scripts(s, o->outdir, &err);
    if (n < 0 || (n > 0 && FZ_GNUPLOT[0] &&
                  fz_plot_render(o->outdir, FZ_GNUPLOT, &err) < 0)) {
      fprintf(stderr, "flexzoo: plots failed: %s\n", err.msg);
      rc = EXIT_FAIL;
    } else if (n == 0 && !o->quiet) {
      fprintf(stderr, "flexzoo: no plots: no case with plots has CSV output "
                      "of a quantity the figures show\n");
    } else if (!FZ_GNUPLOT[0] && !o->quiet) {
      fprintf(stderr,
              "flexzoo: plots skipped: gnuplot not found at "
              "configure time; the scripts are in %s/" FZ_PLOT_SUBDIR
              "/ (run them with gnuplot)\n",
              o->outdir);
    }
  }
  fz_scenario_free(s);
  fz_registry_free(r);
  return rc;
}

int main(int argc, char **argv) {
  options o;
  int rc;
  program_start = clock_s(CLOCK_MONOTONIC);
  rc = parse_args(argc, argv, &o);
  if (rc != 0)
    return rc < 0 ? EXIT_OK : rc;
  if (strcmp(o.command, "list") == 0)
    return o.nargs ? usage_error("list takes no argument", NULL) : cmd_list(&o);
  if (strcmp(o.command, "describe") == 0)
    return cmd_describe(&o);
  if (strcmp(o.command, "check") == 0)
    return cmd_check(&o);
  if (strcmp(o.command, "run") == 0)
    return cmd_run(&o);
  return usage_error("unknown command", o.command);
}
