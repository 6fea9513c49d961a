/* One variant of a parameter study: made, built, solved, summed up. */
#include <config.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/run.h>
#include <flexzoo/study.h>

/* Where a variant's rows go: the summary's statistics, and its CSV. */
typedef struct variant_rows {
  const fz_case *c;
  fz_run_result *res;
  fz_summary_stats *st;
  FILE *csv;
  int csv_status;
} variant_rows;

static int take_row(const fz_sample *row, void *ctx) {
  variant_rows *vr = ctx;
  fz_summary_stats_add(vr->st, vr->c, row);
  if (vr->csv) {
    const int rc = fz_csv_row(vr->csv, vr->c, vr->res, row);
    if (rc)
      return vr->csv_status = rc;
  }
  return 0;
}

/* The message without the scenario's directory: the bytes of a summary
 * do not depend on where the scenario was read from (shards on other
 * machines). */
static void strip_dir(char *msg, const char *file) {
  const char *base = strrchr(file, '/');
  const size_t n = strlen(file);
  if (base && strncmp(msg, file, n) == 0 && msg[n] == ':')
    memmove(msg, msg + (base + 1 - file), strlen(msg) - (size_t)(base - file));
}

int fz_variant_run(const fz_scenario *s, int ci, size_t v,
                   const fz_registry *reg, FILE *csv, char **row) {
  const fz_case *base = &s->cases[ci];
  fz_case c;
  fz_run_result res;
  fz_summary_stats st;
  fz_error err = {0};
  fz_model *m = NULL;
  char msg[FZ_ERROR_MAX + 64] = "";
  int ok = 0;

  memset(&res, 0, sizeof res);
  fz_summary_stats_init(&st);
  if (fz_scenario_variant(s, ci, v, &c, &err) == 0)
    m = fz_case_build(&c, reg, s->file, &res, &err);
  if (m) {
    variant_rows vr = {&c, &res, &st, csv, 0};
    if (csv && fz_csv_begin(csv, &c, &res) != 0) {
      snprintf(err.msg, sizeof err.msg, "writing the variant's CSV: %s",
               strerror(errno));
    } else {
      res.row_fn = take_row;
      res.row_ctx = &vr;
      ok = fz_case_solve(&c, m, s->file, &res, &err) == 0;
      if (!ok && vr.csv_status == FZ_WRITE_NOT_COMPUTED)
        snprintf(err.msg, sizeof err.msg,
                 "a requested quantity was not computed");
      else if (!ok && vr.csv_status)
        snprintf(err.msg, sizeof err.msg, "writing the variant's CSV: %s",
                 strerror(errno));
    }
    fz_model_free(m);
  }
  if (ok && res.stats.ncritical > 0 && !res.stats.passed_critical) {
    /* The path ends at a critical point before the drive's end. */
    snprintf(msg, sizeof msg, "%s at theta = %.10g deg: the path stops there",
             res.stats.critical[0].kind == FZ_CRITICAL_LIMIT
                 ? "limit point"
                 : "bifurcation (buckling)",
             res.stats.critical[0].theta * (180.0 / 3.14159265358979323846));
    ok = 0;
  } else if (ok) {
    size_t o = 0;
    for (int k = 0; k < res.nwarnings && o < sizeof msg; ++k)
      o += (size_t)snprintf(msg + o, sizeof msg - o, "%s%s", k ? "; " : "",
                            res.warnings[k]);
  } else {
    strip_dir(err.msg, s->file);
    snprintf(msg, sizeof msg, "%s", err.msg);
  }
  *row = fz_summary_row(ok ? &c : base, v, ok ? &res : NULL,
                        ok ? &st : NULL, msg[0] ? msg : NULL);
  fz_run_result_clear(&res);
  if (!*row)
    return FZ_VARIANT_NOMEM;
  return ok ? FZ_VARIANT_OK : FZ_VARIANT_FAILED;
}
