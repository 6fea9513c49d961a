/* One scenario case from plugin to samples. Only the path derivatives the
 * requested quantities need are computed (torque alone: none). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/model.h>
#include <flexzoo/run.h>

#include "util/cputime.h"
#include "util/error_util.h"

int fz_case_params(const fz_case *c, const fz_hinge_type *t, const char *file,
                   double *values, fz_error *err) {
  size_t i;
  for (i = 0; i < t->nparams; ++i)
    values[i] = t->params[i].def;
  for (int k = 0; k < c->nparams; ++k) {
    const fz_param_value *pv = &c->params[k];
    for (i = 0; i < t->nparams; ++i)
      if (strcmp(pv->name, t->params[i].name) == 0)
        break;
    if (i == t->nparams) {
      char list[512] = "";
      for (size_t j = 0; j < t->nparams; ++j) {
        strncat(list, j ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, t->params[j].name, sizeof list - strlen(list) - 1);
      }
      return fz_error_set(err, -1,
                          "%s:%u:%u: hinge '%s' has no parameter '%s' "
                          "(its parameters: %s)",
                          file, pv->mark.line, pv->mark.col, t->name, pv->name,
                          t->nparams ? list : "none");
    }
    if (!(pv->value >= t->params[i].min && pv->value <= t->params[i].max)) {
      char v[32], lo[32], hi[32];
      return fz_error_set(err, -1,
                          "%s:%u:%u: %s = %s %s is outside the valid range "
                          "[%s, %s] of hinge '%s'",
                          file, pv->mark.line, pv->mark.col, pv->name,
                          fz_exact(pv->value, v), t->params[i].unit,
                          fz_exact(t->params[i].min, lo),
                          fz_exact(t->params[i].max, hi), t->name);
    }
    values[i] = pv->value;
  }
  return 0;
}

typedef struct collect {
  fz_run_result *res;
  unsigned quantities;
  double pivot[2];
  fz_sample row; /* the row in flight when rows are streamed */
} collect;

static int on_point(const fz_path_point *pt, void *ctx) {
  collect *c = ctx;
  fz_run_result *r = c->res;
  fz_sample *s;
  if (r->dynamic && pt->order < r->order) {
    ++r->omitted; /* body 2 at rest: the invariants need a drive rate */
    return 0;
  }
  if (r->row_fn) {
    s = &c->row; /* streamed: one row in flight */
  } else {
    if (r->nsamples == r->capacity) {
      size_t cap = r->capacity ? 2 * r->capacity : 128;
      fz_sample *n = realloc(r->samples, cap * sizeof *n);
      if (!n)
        return -1;
      r->samples = n;
      r->capacity = cap;
    }
    s = &r->samples[r->nsamples];
  }
  s->theta_deg = pt->theta * (180.0 / M_PI);
  s->time = pt->time;
  s->iterations = pt->iterations;
  s->residual = pt->residual;
  for (size_t i = 0; i < FZ_SAMPLE_MAX; ++i)
    s->v[i] = NAN;
  for (size_t i = 0; i < fz_quantity_count(); ++i) {
    const fz_quantity_info *q = fz_quantity_get(i);
    if (c->quantities & q->bit)
      q->fill(pt, c->pivot, s->v + fz_quantity_slot(q));
  }
  if (r->row_fn && r->row_fn(s, r->row_ctx) != 0)
    return -1;
  ++r->nsamples;
  return 0;
}

int fz_case_check_solver(const fz_case *c, const char *file, fz_error *err) {
  const fz_mark at = c->solver_kind_mark.line ? c->solver_kind_mark : c->mark;
  for (size_t i = 0; i < fz_quantity_count(); ++i) {
    const fz_quantity_info *q = fz_quantity_get(i);
    if ((c->output.quantities & q->bit) &&
        !(q->solvers & (1u << c->solver.kind)))
      return fz_error_set(err, -1, "%s:%u:%u: case '%s': %s", file, at.line,
                          at.col, c->name, q->why_not);
  }
  if (c->solver.kind == FZ_SOLVER_DYNAMIC && c->drive.from_deg != 0.0)
    return fz_error_set(err, -1,
                        "%s:%u:%u: case '%s': the dynamic solver starts at "
                        "rest from the reference configuration, so drive.from "
                        "must be 0 deg (got %g)",
                        file, at.line, at.col, c->name, c->drive.from_deg);
  return 0;
}

fz_model *fz_case_build(const fz_case *c, const fz_registry *reg,
                        const char *file, fz_run_result *res, fz_error *err) {
  const fz_plugin_entry *pe = fz_registry_find(reg, c->plugin);
  fz_model *m;
  double t0, w0;

  memset(res, 0, sizeof *res);
  if (!pe) {
    char list[512] = "";
    for (size_t j = 0; j < fz_registry_count(reg); ++j) {
      strncat(list, j ? ", " : "", sizeof list - strlen(list) - 1);
      strncat(list, fz_registry_get(reg, j)->type->name,
              sizeof list - strlen(list) - 1);
    }
    {
      /* A module that declared the name (or is named after it) but was
       * refused: say why, not only that it is missing. */
      const fz_plugin_problem *p = fz_registry_refused(reg, c->plugin);
      if (p)
        fz_error_set(err, -1,
                     "%s:%u:%u: no hinge plugin named '%s': the module %s was "
                     "refused: %s",
                     file, c->plugin_mark.line, c->plugin_mark.col, c->plugin,
                     p->file, p->reason);
      else
        fz_error_set(err, -1,
                     "%s:%u:%u: no hinge plugin named '%s' (found: %s)", file,
                     c->plugin_mark.line, c->plugin_mark.col, c->plugin,
                     list[0] ? list : "none");
    }
    return NULL;
  }
  res->plugin_file = pe->file;
  res->type = pe->type;
  if (pe->type->nparams > sizeof res->params / sizeof res->params[0]) {
    fz_error_set(err, -1, "%s: too many parameters", pe->file);
    return NULL;
  }
  if (fz_case_params(c, pe->type, file, res->params, err) < 0 ||
      fz_case_check_solver(c, file, err) < 0)
    return NULL;

  t0 = fz_threadtime();
  w0 = fz_walltime();
  m = fz_model_new(pe->type, res->params, &c->material, c->depth, &c->disc,
                   err);
  /* Mass matrices exist only where they are needed. */
  if (m &&
      (c->solver.kind == FZ_SOLVER_DYNAMIC ||
       fz_quantities_need_modes(c->output.quantities)) &&
      fz_model_set_mass(m, c->material.density, &c->body2, err) < 0) {
    fz_model_free(m);
    m = NULL;
  }
  res->time_build = fz_threadtime() - t0;
  res->wall_build = fz_walltime() - w0;
  if (!m) {
    fz_error_prefix(err, "%.512s:%u:%u: case '%s': ", file, c->hinge_mark.line,
                    c->hinge_mark.col, c->name);
    return NULL;
  }
  res->ndof = fz_model_ndof(m);
  res->nconstraints = fz_model_nconstraints(m);
  res->order = fz_quantities_order(c->output.quantities);
  res->dynamic = c->solver.kind == FZ_SOLVER_DYNAMIC;
  return m;
}

int fz_case_solve(const fz_case *c, fz_model *m, const char *file,
                  fz_run_result *res, fz_error *err) {
  const int flags = res->order | (fz_quantities_need_modes(c->output.quantities)
                                      ? FZ_PATH_FREQUENCIES
                                      : 0);
  double t0, w0;
  collect col;
  int rc;

  fz_model_pivot(m, col.pivot);
  col.res = res;
  col.quantities = c->output.quantities;
  t0 = fz_threadtime();
  w0 = fz_walltime();
  if (res->dynamic)
    rc = fz_dynamic_run(m, &c->solver, &c->drive, c->output.every_deg, flags,
                        on_point, &col, &res->stats, res->energy, err);
  else
    rc = fz_static_run(m, &c->solver, &c->drive, c->output.every_deg, flags,
                       on_point, &col, &res->stats, err);
  res->time_solve = fz_threadtime() - t0;
  res->wall_solve = fz_walltime() - w0;
  if (rc < 0) {
    fz_error_prefix(err, "%.512s: case '%s': ", file, c->name);
    return -1;
  }
  return 0;
}

int fz_case_run(const fz_case *c, const fz_registry *reg, const char *file,
                fz_run_result *res, fz_error *err) {
  fz_model *m = fz_case_build(c, reg, file, res, err);
  int rc;
  if (!m)
    return -1;
  rc = fz_case_solve(c, m, file, res, err);
  fz_model_free(m);
  return rc;
}

void fz_run_result_clear(fz_run_result *res) {
  free(res->samples);
  res->samples = NULL;
  res->nsamples = res->capacity = 0;
}
