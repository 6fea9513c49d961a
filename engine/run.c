/* One scenario case from plugin to samples. Only the path derivatives the
 * requested quantities need are computed (torque alone: none). */
#include <config.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/model.h>
#include <flexzoo/run.h>

#include "run_internal.h"
#include "util/cputime.h"
#include "util/error_util.h"

/* "a, b, c": the names of hinge @p t's parameters, for messages. */
static const char *param_names(const fz_hinge_type *t, char *list,
                               size_t size) {
  list[0] = '\0';
  for (size_t j = 0; j < t->nparams; ++j) {
    strncat(list, j ? ", " : "", size - strlen(list) - 1);
    strncat(list, t->params[j].name, size - strlen(list) - 1);
  }
  return t->nparams ? list : "none";
}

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
      char list[512];
      return fz_error_set(err, -1,
                          "%s:%u:%u: hinge '%s' has no parameter '%s' "
                          "(its parameters: %s)",
                          file, pv->mark.line, pv->mark.col, t->name, pv->name,
                          param_names(t, list, sizeof list));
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

/* The hinge parameters a sweep varies must be the plugin's, and every value
 * the sweep gives them within its range (a range's ends bound its values). */
static int sweep_params(const fz_case *c, const fz_hinge_type *t,
                        const char *file, fz_error *err) {
  for (int k = 0; c->sweep && k < c->sweep->naxes; ++k) {
    const fz_sweep_axis *ax = &c->sweep->axis[k];
    const char *name = ax->path + 13;
    size_t i;
    if (strncmp(ax->path, "hinge.params.", 13) != 0)
      continue;
    for (i = 0; i < t->nparams; ++i)
      if (strcmp(name, t->params[i].name) == 0)
        break;
    if (i == t->nparams) {
      char list[512];
      return fz_error_set(err, -1,
                          "%s:%u:%u: hinge '%s' has no parameter '%s' to vary "
                          "(its parameters: %s)",
                          file, ax->mark.line, ax->mark.col, t->name, name,
                          param_names(t, list, sizeof list));
    }
    for (size_t j = 0; j < (ax->kind == FZ_AXIS_VALUES ? ax->count : 2); ++j) {
      const double x = ax->kind == FZ_AXIS_VALUES ? strtod(ax->values[j], NULL)
                       : j == 0                   ? ax->from
                                                  : ax->to;
      if (!(x >= t->params[i].min && x <= t->params[i].max)) {
        char v[32], lo[32], hi[32];
        return fz_error_set(err, -1,
                            "%s:%u:%u: the sweep takes %s to %s %s, outside "
                            "the valid range [%s, %s] of hinge '%s'",
                            file, ax->mark.line, ax->mark.col, name,
                            fz_exact(x, v), t->params[i].unit,
                            fz_exact(t->params[i].min, lo),
                            fz_exact(t->params[i].max, hi), t->name);
      }
    }
  }
  return 0;
}

typedef struct collect {
  fz_run_result *res;
  const fz_case *c;
  unsigned quantities;
  fz_quantity_env env;
  long nstrain;            /* output points whose strain was checked */
  const fz_path_event *ev; /* the allowable stress, watched (or NULL) */
  fz_sample row;           /* the row in flight when rows are streamed */
} collect;

/* A warning of a kind (a short word), once per case; the caller prints
 * them. */
static void warn(fz_run_result *r, const char *kind, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void warn(fz_run_result *r, const char *kind, const char *fmt, ...) {
  va_list ap;
  for (int i = 0; i < r->nwarnings; ++i)
    if (strcmp(r->warning_kind[i], kind) == 0)
      return; /* once per kind */
  if (r->nwarnings >= FZ_MAX_WARNINGS)
    return;
  snprintf(r->warning_kind[r->nwarnings], sizeof r->warning_kind[0], "%s",
           kind);
  va_start(ap, fmt);
  vsnprintf(r->warnings[r->nwarnings++], sizeof r->warnings[0], fmt, ap);
  va_end(ap);
}

/* Strain and stress beyond what the model means (DESIGN.md §6.3): checked
 * at output points, at most STRAIN_CHECKS of them spread over the path (the
 * largest strain of a hinge comes with its largest rotation, and the
 * check is not free), from the stress quantity when it was computed. */
#define STRAIN_CHECKS 10
#define STRAIN_MAX 0.02
static void check_strain(collect *c, const fz_path_point *pt,
                         const double *stress) {
  fz_run_result *r = c->res;
  const fz_case *cs = c->c;
  const double span = fabs(cs->drive.to_deg - cs->drive.from_deg);
  const long rows = (long)(span / cs->output.every_deg) + 1;
  const long stride = rows / STRAIN_CHECKS > 1 ? rows / STRAIN_CHECKS : 1;
  const double theta = pt->theta * (180.0 / M_PI);
  /* The path's parameter: the drive angle, or the load factor. */
  const double par = r->load_path ? pt->load_factor : theta;
  const int last = fabs(par - cs->drive.to_deg) < 1e-9 * (1.0 + span);
  double strain, s0;
  int beam;
  if (!stress && (c->nstrain++ % stride) != 0 && !last)
    return;
  if (stress) {
    strain = stress[1];
    beam = (int)stress[2];
    s0 = stress[3];
  } else {
    fz_strain_peak pk;
    if (!pt->q ||
        fz_model_strain_peak(c->env.model, pt->q,
                             c->env.dynamic ? NULL : pt->lambda, &pk) < 0)
      return;
    strain = pk.strain;
    beam = pk.beam;
    s0 = pk.s0;
  }
  if (strain > STRAIN_MAX)
    warn(r, "strain",
         "strain %.3g %% at theta = %.6g deg (spline %s, s0 = %.4g mm) is "
         "beyond the 2 %% of a linear material's small-strain range",
         100.0 * strain, theta, fz_model_spline_label(c->env.model, beam), s0);
  if (cs->material.yield_strength > 0.0 &&
      fz_model_E(c->env.model) * strain >
          cs->material.yield_strength * (1.0 + 1e-12))
    warn(r, "yield",
         "stress %.4g MPa at theta = %.6g deg (spline %s, s0 = %.4g mm) is "
         "beyond the yield strength %g MPa",
         fz_model_E(c->env.model) * strain, theta,
         fz_model_spline_label(c->env.model, beam), s0,
         cs->material.yield_strength);
}

/* The deformed hinge at @p pt for CASE-shape.csv: every beam at
 * output.shape_points points, and each body's outline. */
static int emit_shape(collect *c, const fz_path_point *pt) {
  fz_run_result *r = c->res;
  const fz_model *m = c->env.model;
  const int n = c->c->output.shape_points;
  fz_shape_row row;
  fz_spline_state *sec = malloc((size_t)n * sizeof *sec);
  double *at = malloc((size_t)n * sizeof *at);
  int rc = 0;
  memset(&row, 0, sizeof row);
  row.theta_deg = pt->theta * (180.0 / M_PI);
  if (!sec || !at) {
    free(sec);
    free(at);
    return -1;
  }
  for (int i = 0; rc == 0 && i < fz_model_spline_count(m); ++i) {
    double f0, f1; /* the part itself, not a junction's extension */
    fz_model_spline_law_range(m, i, &f0, &f1);
    for (int k = 0; k < n; ++k)
      at[k] = f0 + (f1 - f0) * k / (n - 1);
    fz_model_spline_sections(m, pt->q, c->env.dynamic ? NULL : pt->lambda, i, n,
                             at, sec);
    for (int k = 0; k < n; ++k) {
      const fz_spline_state st = sec[k];
      row.beam = i;
      row.s0 = st.s0;
      row.x = st.x[0];
      row.y = st.x[1];
      row.thickness = st.thickness;
      row.stress_top = st.stress_top;
      row.stress_bottom = st.stress_bottom;
      memcpy(row.top, st.top, sizeof row.top);
      memcpy(row.bottom, st.bottom, sizeof row.bottom);
      if (r->shape_fn(&row, r->shape_ctx) != 0) {
        rc = -1;
        break;
      }
    }
  }
  free(sec);
  free(at);
  if (rc < 0)
    return -1;
  for (int body = 0; body < 2; ++body) {
    double seg[2][2];
    if (fz_model_body_outline(m, pt->q, body, seg) < 0)
      continue;
    for (int e = 0; e < 2; ++e) {
      memset(&row, 0, sizeof row);
      row.theta_deg = pt->theta * (180.0 / M_PI);
      row.beam = -1 - body;
      row.s0 = e;
      row.x = seg[e][0];
      row.y = seg[e][1];
      row.thickness = row.stress_top = row.stress_bottom = NAN;
      row.top[0] = row.top[1] = row.bottom[0] = row.bottom[1] = NAN;
      if (r->shape_fn(&row, r->shape_ctx) != 0)
        return -1;
    }
  }
  return 0;
}

/* Is @p theta_deg an angle of the shapes: from + k shape_every, or the
 * end? (On a load path: the load factor.) */
static int shape_angle(const fz_case *cs, double theta_deg) {
  const double k =
      (theta_deg - cs->drive.from_deg) / cs->output.shape_every_deg;
  const double tol = 1e-9 * (1.0 + fabs(k));
  return fabs(k - nearbyint(k)) < tol ||
         fabs(theta_deg - cs->drive.to_deg) < 1e-9 * (1.0 + fabs(theta_deg));
}

static int on_point(const fz_path_point *pt, void *ctx) {
  collect *c = ctx;
  fz_run_result *r = c->res;
  fz_sample *s;
  if ((r->dynamic || r->load_path) && pt->order < r->order) {
    /* Body 2 at rest, or not turning on a load path: the invariants need
     * its rotation to move. */
    ++r->omitted;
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
  s->load_factor = pt->load_factor;
  s->time = pt->time;
  s->iterations = pt->iterations;
  s->residual = pt->residual;
  for (size_t i = 0; i < FZ_SAMPLE_MAX; ++i)
    s->v[i] = NAN;
  for (size_t i = 0; i < fz_quantity_count(); ++i) {
    const fz_quantity_info *q = fz_quantity_get(i);
    if ((c->quantities & q->bit) && q->fill)
      q->fill(pt, &c->env, s->v + fz_quantity_slot(q));
  }
  if (pt->unstable)
    warn(r, "unstable",
         "the equilibrium at theta = %.6g deg is unstable (a mode of "
         "negative stiffness; its frequency is reported as 0 Hz)",
         pt->theta * (180.0 / M_PI));
  check_strain(c, pt,
               (c->quantities & FZ_Q_STRESS)
                   ? s->v + fz_quantity_slot(fz_quantity_by_bit(FZ_Q_STRESS))
                   : NULL);
  if (r->row_fn && r->row_fn(s, r->row_ctx) != 0)
    return -1;
  ++r->nsamples;
  /* The shapes at their angles, and where a path stopped at yield ends
   * (the designer's real stroke). */
  if ((c->quantities & FZ_Q_SHAPE) && r->shape_fn && pt->q &&
      (shape_angle(c->c, r->load_path ? s->load_factor : s->theta_deg) ||
       (c->ev && c->ev->stop && c->ev->found &&
        c->ev->theta == (r->load_path ? pt->load_factor : pt->theta))) &&
      emit_shape(c, pt) < 0)
    return -1;
  return 0;
}

/* A beam outside slender-beam theory. For a section of (nearly) constant
 * thickness the measure is t/L, beyond 0.1; for a notch it is the neck's
 * thickness over the root radius of its profile, rho = 2 / t''(neck) (R for a
 * circle, a^2/b for an ellipse): t/L of a notch's thick ends means nothing.
 * The beam model's stiffness errs by about 0.4 t/rho (DESIGN.md 6.5), 5 %
 * from t/rho = 0.13, where its warning starts; model.notch: elasticity was
 * validated up to FZ_NOTCH_VALIDATED (RESULTS.md "Issue 19"). */
static void check_slender(fz_run_result *res, const fz_model *m,
                          const fz_model_options *opt) {
  const int corrected = opt->notch == FZ_NOTCH_ELASTICITY;
  const double limit = corrected ? FZ_NOTCH_VALIDATED : 0.13;
  for (int i = 0; i < fz_model_spline_count(m); ++i) {
    fz_spline_neck nk;
    fz_model_spline_neck(m, i, &nk);
    if (nk.rho < HUGE_VAL) {
      if (nk.tmin > limit * nk.rho)
        warn(res, "slender",
             "spline %s has a neck %.3g mm thick at s0 = %.4g mm with a "
             "profile root radius of %.4g mm: t/rho = %.3g is beyond the %g "
             "%s",
             fz_model_spline_label(m, i), nk.tmin, nk.s_min, nk.rho,
             nk.tmin / nk.rho, limit,
             corrected ? "up to which model.notch: elasticity was validated "
                         "against 2-D elasticity (within 0.1 %)"
                       : "where the beam model's stiffness errs by 5 % "
                         "(model.notch: elasticity corrects it)");
    } else if (nk.tmax > 0.1 * nk.length) {
      warn(res, "slender",
           "spline %s is %.3g mm thick at s0 = %.4g mm over %.4g mm of length: "
           "t/L = %.3g is beyond the 0.1 of slender-beam theory",
           fz_model_spline_label(m, i), nk.tmax, nk.s_max, nk.length,
           nk.tmax / nk.length);
    }
  }
}

/* Mass matrices exist only where they are needed. */
static int needs_mass(const fz_case *c) {
  return c->solver.kind == FZ_SOLVER_DYNAMIC ||
         fz_quantities_need_modes(c->output.quantities);
}

/* The allowable stress reached: g = strain / allowable strain - 1. */
typedef struct yield_ctx {
  double allow; /* allowable strain: yield / (safety factor E) */
} yield_ctx;

static double yield_event(const fz_model *m, const double *x, void *ctx) {
  const yield_ctx *y = ctx;
  fz_strain_peak pk;
  if (fz_model_strain_peak(m, x, x + fz_model_ndof(m), &pk) < 0)
    return NAN;
  return pk.strain / y->allow - 1.0;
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
  res->body2_mass = res->body2_inertia = NAN;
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
      (c->variant < 0 && sweep_params(c, pe->type, file, err) < 0) ||
      fz_case_check_solver(c, file, err) < 0)
    return NULL;

  t0 = fz_threadtime();
  w0 = fz_walltime();
  m = fz_case_model(c, pe->type, res->params, &c->disc, needs_mass(c), err);
  /* An accuracy asked for chooses the control points: a first model too
   * coarse to be built (graded knots with breakpoints need more than the
   * default) is built with twice as many, as its search will start. */
  if (!m && c->disc.accuracy > 0.0) {
    fz_discretization d = c->disc;
    for (int k = 0; k < 4 && !m; ++k) {
      d.control_points *= 2;
      m = fz_case_model(c, pe->type, res->params, &d, needs_mass(c), NULL);
    }
    if (!m) /* (the first message, not the last attempt's) */
      m = fz_case_model(c, pe->type, res->params, &c->disc, needs_mass(c),
                        err);
  }
  res->time_build = fz_threadtime() - t0;
  res->wall_build = fz_walltime() - w0;
  if (!m) {
    fz_error_prefix(err, "%.512s:%u:%u: case '%s': ", file, c->hinge_mark.line,
                    c->hinge_mark.col, c->name);
    return NULL;
  }
  res->ndof = fz_model_ndof(m);
  /* A spline end held by nothing hangs free: a plugin that forgot a clamp
   * would otherwise run at a fraction of the hinge's stiffness, silently. */
  for (int i = 0; i < fz_model_spline_count(m); ++i)
    for (int e = FZ_START; e <= FZ_END; ++e)
      if (!fz_model_spline_end_held(m, i, e))
        warn(res, "free-end",
             "spline %s: its %s (s0 = %.4g mm) is attached to nothing, a "
             "free cantilever end (no clamp or join there: a clamp "
             "forgotten?)",
             fz_model_spline_label(m, i), e == FZ_START ? "start" : "end",
             e == FZ_START ? 0.0 : fz_model_spline_length(m, i));
  if (fz_model_body2_mass(m, &res->body2_mass, &res->body2_inertia) < 0)
    res->body2_mass = res->body2_inertia = NAN; /* (no mass matrix) */
  res->nsplines = fz_model_spline_count(m) < 16 ? fz_model_spline_count(m) : 16;
  for (int i = 0; i < res->nsplines; ++i) {
    const char *l = fz_model_spline_label(m, i);
    size_t k = 0;
    for (; l[k] && k + 1 < sizeof res->spline_label[i]; ++k) {
      const char ch = l[k];
      res->spline_label[i][k] = (ch >= 'a' && ch <= 'z') ||
                                        (ch >= 'A' && ch <= 'Z') ||
                                        (ch >= '0' && ch <= '9') || ch == '.' ||
                                        ch == '_' || ch == '-'
                                    ? ch
                                    : '_';
    }
    res->spline_label[i][k] = '\0';
  }
  res->nconstraints = fz_model_nconstraints(m);
  res->order = fz_quantities_order(c->output.quantities);
  res->dynamic = c->solver.kind == FZ_SOLVER_DYNAMIC;
  res->load_path = c->drive.kind == FZ_DRIVE_LOAD;
  res->nconstraints = fz_model_nconstraints(m);
  return m;
}

fz_model *fz_case_model(const fz_case *c, const fz_hinge_type *type,
                        const double *params, const fz_discretization *d,
                        int with_mass, fz_error *err) {
  fz_model *m =
      fz_model_new_opts(type, params, &c->material, c->depth, d, &c->model, err);
  if (m && c->nloads > 0 &&
      fz_model_set_loads(m, c->loads, c->nloads, err) < 0) {
    fz_model_free(m);
    return NULL;
  }
  if (m && with_mass &&
      fz_model_set_mass(m, c->material.density, &c->body2, err) < 0) {
    fz_model_free(m);
    return NULL;
  }
  if (m && c->drive.kind == FZ_DRIVE_LOAD && fz_model_release_rotation(m) < 0) {
    fz_model_free(m);
    fz_error_set(err, -1, "body 2 cannot be freed");
    return NULL;
  }
  return m;
}

static int case_solve_at(const fz_case *c, fz_model *m, const char *file,
                         fz_run_result *res, fz_error *err);

int fz_case_solve(const fz_case *c, fz_model *m, const char *file,
                  fz_run_result *res, fz_error *err) {
  fz_discretization d = c->disc;
  fz_model *own = NULL;
  int rc;
  if (d.accuracy > 0.0 || d.estimate) {
    /* The discretisation's error from quasi-static trial paths (order 0),
     * before the answer's run, whose rows may be streamed: for an adaptive
     * case they choose the control points, and the answer is run there. */
    const double t0 = fz_threadtime();
    if (fz_case_accuracy(c, res->type, res->params, &d, d.accuracy > 0.0,
                         &res->accuracy, err) < 0) {
      fz_error_prefix(err, "%.512s: case '%s': error estimate: ", file,
                      c->name);
      return -1;
    }
    res->accuracy.done = 1;
    if (d.accuracy <= 0.0 && res->accuracy.limit[0])
      warn(res, "accuracy",
           "the error estimate of %d control points per beam %s: %s",
           d.control_points,
           res->accuracy.reached ? "rests on one comparison"
                                 : "could not be made",
           res->accuracy.limit);
    if (d.accuracy > 0.0) {
      if (!(own = fz_case_model(c, res->type, res->params, &d, needs_mass(c),
                                err))) {
        fz_error_prefix(err, "%.512s: case '%s': ", file, c->name);
        return -1;
      }
      m = own;
      res->ndof = fz_model_ndof(m);
      res->nconstraints = fz_model_nconstraints(m);
      if (!res->accuracy.reached)
        warn(res, "accuracy",
             "the accuracy %g was not reached: the estimate is %.2g (torque) "
             "and %.2g (position) at %d control points per beam, the best "
             "found: %s",
             d.accuracy, res->accuracy.torque_rel, res->accuracy.position_rel,
             res->accuracy.control_points, res->accuracy.limit);
    }
    res->time_build += fz_threadtime() - t0;
  }
  rc = case_solve_at(c, m, file, res, err);
  fz_model_free(own);
  return rc;
}

static int case_solve_at(const fz_case *c, fz_model *m, const char *file,
                         fz_run_result *res, fz_error *err) {
  const int flags =
      res->order |
      (fz_quantities_need_modes(c->output.quantities) ? FZ_PATH_FREQUENCIES
                                                      : 0) |
      (fz_quantities_need_support(c->output.quantities) ? FZ_PATH_SUPPORT : 0);
  double t0, w0;
  collect col;
  int rc;

  fz_path_event ev;
  yield_ctx yc;
  const int yield = c->material.yield_strength > 0.0;

  memset(&col, 0, sizeof col);
  fz_model_pivot(m, col.env.pivot);
  col.env.model = m;
  col.env.dynamic = res->dynamic;
  col.res = res;
  col.c = c;
  col.quantities = c->output.quantities;
  col.ev = NULL;
  res->allowable_deg = NAN;
  res->allowable_load_factor = NAN;
  res->stress_ratio_max = NAN;
  memset(&ev, 0, sizeof ev);
  if (yield && !res->dynamic) {
    /* The allowable rotation: the stress's first reaching of yield over
     * the safety factor, located on the path. */
    yc.allow = c->material.yield_strength /
               (c->material.safety_factor * fz_model_E(m));
    ev.g = yield_event;
    ev.ctx = &yc;
    ev.stop = c->output.stop_at_yield;
    col.ev = &ev;
  } else if (yield) {
    warn(res, "dynamic-yield",
         "the allowable rotation is located by the quasi-static "
         "solver only (this is a dynamic run)");
  }
  check_slender(res, m, &c->model);
  t0 = fz_threadtime();
  w0 = fz_walltime();
  if (res->dynamic)
    rc = fz_dynamic_run(m, &c->solver, &c->drive, c->output.every_deg, flags,
                        on_point, &col, &res->stats, res->energy, err);
  else
    rc = fz_static_run_events(m, &c->solver, &c->drive, c->output.every_deg,
                              flags, on_point, &col, ev.g ? &ev : NULL,
                              &res->stats, err);
  if (ev.g && res->load_path) {
    res->allowable_load_factor = ev.found ? ev.theta : NAN;
    res->stress_ratio_max = ev.found && ev.stop ? 1.0 : ev.gmax + 1.0;
  } else if (ev.g) {
    res->allowable_deg = ev.found ? ev.theta * (180.0 / M_PI) : NAN;
    /* A path stopped at the event ends where the ratio is 1 (a trial step
     * beyond it does not count). */
    res->stress_ratio_max = ev.found && ev.stop ? 1.0 : ev.gmax + 1.0;
  }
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
