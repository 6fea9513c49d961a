/* flexzoo verify (flexzoo/verify.h): a hinge plugin against the exact
 * pure-moment solution, its own convergence, its declared symmetry and a
 * linear frame model of its beams. */
#include <config.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include <flexzoo/run.h>
#include <flexzoo/verify.h>

#include "numerics/frame.h"
#include "numerics/model_internal.h"

/* What the checks demand. The exact solution and the frame model are
 * computed to near round-off; the runs they are compared with are
 * converged to VERIFY_ACCURACY, which the comparisons allow for. */
#define VERIFY_ACCURACY 1e-10
#define EXACT_TORQUE_TOL 1e-8  /* relative to the largest torque */
#define EXACT_POINT_TOL 1e-8   /* mm per mm of beam length */
#define EXACT_STRESS_TOL 1e-6  /* relative: the stress search's */
#define CONVERGED_TOL 1e-7     /* the second-finest level's error */
#define SYMMETRY_TOL 1e-8      /* relative to the largest torque */
#define LINEAR_TOL 1e-7        /* stiffness, relative */
#define LINEAR_CENTRE_TOL 1e-6 /* mm per mm of the longest beam */
#define EXACT_TO_DEG 30.0
#define CONVERGENCE_DEG 20.0
#define CONVERGENCE_LEVELS 6 /* the last the reference */

typedef struct verify {
  const fz_registry *reg;
  const fz_plugin_entry *e;
  const double *params;
  FILE *out;
  fz_case base;
  int failed, passed, skipped;
} verify;

static void line(verify *v, int status, const char *what, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* status: 1 ok, 0 failed, -1 does not apply. */
static void line(verify *v, int status, const char *what, const char *fmt,
                 ...) {
  va_list ap;
  fprintf(v->out, "%-4s %s: ",
          status > 0    ? "ok"
          : status == 0 ? "FAIL"
                        : "--",
          what);
  va_start(ap, fmt);
  vfprintf(v->out, fmt, ap);
  va_end(ap);
  fputc('\n', v->out);
  if (status > 0)
    ++v->passed;
  else if (status == 0)
    ++v->failed;
  else
    ++v->skipped;
}

/* A run of the base case over [from, to] deg every @p every with the
 * quantities @p q; the control points @p cp (0: converged to
 * VERIFY_ACCURACY). Returns the model (the caller frees it) or NULL with
 * @p err. */
static fz_model *run(const verify *v, int cp, double from, double to,
                     double every, unsigned q, fz_run_result *res,
                     fz_error *err) {
  fz_case c = v->base;
  fz_model *m;
  c.drive.from_deg = from;
  c.drive.to_deg = to;
  c.output.every_deg = every;
  c.output.quantities = q;
  if (cp > 0) {
    c.disc.control_points = cp;
    c.disc.accuracy = 0.0;
  }
  memset(res, 0, sizeof *res);
  if (!(m = fz_case_build(&c, v->reg, "verify", res, err)))
    return NULL;
  if (fz_case_solve(&c, m, "verify", res, err) < 0) {
    fz_model_free(m);
    fz_run_result_clear(res);
    return NULL;
  }
  return m;
}

static const double *slot(const fz_run_result *r, size_t i, unsigned q) {
  return r->samples[i].v + fz_quantity_slot(fz_quantity_by_bit(q));
}

/* ---- structure ---------------------------------------------------------- */

static void structure(verify *v, const fz_model *m) {
  const fz_hinge_type *t = v->e->type;
  char loose[256] = "";
  int nloose = 0, held = 0;
  const unsigned declared = FZ_TYPE_HAS(t, body2_clamps) ? t->body2_clamps : 0;
  for (int i = 0; i < m->nsplines; ++i)
    for (int end = FZ_START; end <= FZ_END; ++end)
      if (!fz_model_spline_end_held(m, i, end)) {
        size_t o = strlen(loose);
        snprintf(loose + o, sizeof loose - o, "%s%s's %s", nloose ? ", " : "",
                 m->beams[i].label, end == FZ_START ? "start" : "end");
        ++nloose;
      }
  for (int k = 0; k < m->ncons; ++k)
    held += m->cons[k].type == FZ_C_BODY_POINT && m->cons[k].body == 1;
  if (nloose)
    line(v, 0, "structure",
         "%d spline end(s) attached to nothing: %s (a cantilever the plugin "
         "forgot to clamp?)",
         nloose, loose);
  else if (declared && (unsigned)held < declared)
    line(v, 0, "structure",
         "body 2 is held by %d clamp(s), the plugin declares %u (a forgotten "
         "clamp)",
         held, declared);
  else
    line(v, 1, "structure",
         "%d spline(s), %d moving bod%s, %zu constraint rows pass the "
         "structural check; every spline end attached; body 2 held by %d "
         "clamp(s)%s",
         m->nsplines, m->nbodies, m->nbodies == 1 ? "y" : "ies", m->nc, held,
         declared ? " as declared" : " (none declared)");
}

/* ---- the exact pure-moment solution ------------------------------------- */

/* One beam clamped at its start to body 1 and at its end to body 2, and
 * nothing else. */
static int single_beam(const fz_model *m) {
  int start = 0, end = 0;
  if (m->nsplines != 1 || m->nbodies != 1)
    return 0;
  for (int k = 0; k < m->ncons; ++k) {
    const fz_constraint *c = &m->cons[k];
    if (c->type == FZ_C_BODY_POINT) {
      if (c->s1.u == 0.0 && c->body == 0)
        ++start;
      else if (c->s1.u == 1.0 && c->body == 1)
        ++end;
      else
        return 0;
    } else if (c->type == FZ_C_POINT ||
               (c->type == FZ_C_ANGLE && c->s1.spline != c->s2.spline)) {
      return 0;
    }
  }
  return start == 1 && end == 1;
}

typedef struct exact_ctx {
  const fz_model *m;
  double theta, FL, psi0;
  int part; /* 0: 1/EI, 1: cos phi, 2: sin phi */
  gsl_integration_workspace *inner;
} exact_ctx;

static double inv_EI(double s, void *p) {
  const exact_ctx *x = p;
  return 1.0 / fz_model_spline_EI(x->m, 0, s);
}

static double F_of(exact_ctx *x, double s) {
  double v = 0.0, e;
  gsl_function f = {inv_EI, x};
  if (s > 0.0)
    gsl_integration_qag(&f, 0.0, s, 0.0, 1e-13, 1000, GSL_INTEG_GAUSS41,
                        x->inner, &v, &e);
  return v;
}

/* phi(s) = phi0(s) + theta F(s) / F(L), the tangent's angle. */
static double tangent_part(double s, void *p) {
  exact_ctx *x = p;
  const fz_beam *bm = &x->m->beams[0];
  const double phi =
      x->psi0 + bm->sweep * s / bm->L + x->theta * F_of(x, s) / x->FL;
  return x->part == 1 ? cos(phi) : sin(phi);
}

/* The thinnest section's thickness: a scan, then golden sections. */
static double thinnest(const fz_model *m) {
  const double L = m->beams[0].L;
  const int n = 4000;
  int best = 0;
  double lo, hi, tb = HUGE_VAL;
  for (int i = 0; i <= n; ++i) {
    const double t = fz_model_spline_thickness(m, 0, L * i / n);
    if (t < tb) {
      tb = t;
      best = i;
    }
  }
  lo = L * (best > 0 ? best - 1 : 0) / n;
  hi = L * (best < n ? best + 1 : n) / n;
  for (int it = 0; it < 100; ++it) {
    const double g = 0.381966011250105, a = lo + g * (hi - lo),
                 b = hi - g * (hi - lo);
    if (fz_model_spline_thickness(m, 0, a) < fz_model_spline_thickness(m, 0, b))
      hi = b;
    else
      lo = a;
  }
  return fmin(tb, fz_model_spline_thickness(m, 0, 0.5 * (lo + hi)));
}

static void exact(verify *v, const fz_model *m0) {
  fz_run_result res;
  fz_error err = {0, ""};
  fz_model *m;
  double et = 0.0, ez = 0.0, es = 0.0, tmax = 0.0, tmin;
  exact_ctx x;
  gsl_integration_workspace *outer;
  if (!single_beam(m0)) {
    line(v, -1, "exact",
         "not a single-beam hinge (one beam from body 1 to "
         "body 2): no closed form");
    return;
  }
  m = run(v, 0, 0.0, EXACT_TO_DEG, 10.0,
          FZ_Q_TORQUE | FZ_Q_REFERENCE_POINT | FZ_Q_STRESS, &res, &err);
  if (!m) {
    line(v, 0, "exact", "the run to %g deg failed: %s", EXACT_TO_DEG, err.msg);
    return;
  }
  outer = gsl_integration_workspace_alloc(1000);
  x.inner = gsl_integration_workspace_alloc(1000);
  x.m = m;
  x.FL = F_of(&x, m->beams[0].L);
  x.psi0 = atan2(m->beams[0].b[1] - m->beams[0].a[1],
                 m->beams[0].b[0] - m->beams[0].a[0]) -
           0.5 * m->beams[0].sweep;
  tmin = thinnest(m);
  for (size_t j = 0; j < res.nsamples; ++j)
    tmax = fmax(tmax, fabs(res.samples[j].theta_deg * M_PI / 180.0 / x.FL));
  for (size_t j = 0; j < res.nsamples; ++j) {
    const double th = res.samples[j].theta_deg * M_PI / 180.0;
    const double T = th / x.FL, c = cos(th), s = sin(th);
    const double *z = slot(&res, j, FZ_Q_REFERENCE_POINT);
    const double sigma =
        6.0 * fabs(T) / (m->depth * m->beams[0].depth * tmin * tmin);
    double B[2] = {m->beams[0].a[0], m->beams[0].a[1]}, zr[2], val, e;
    gsl_function f = {tangent_part, &x};
    const double rb[2] = {m->origin[0] + m->ref_body[0] - m->beams[0].b[0],
                          m->origin[1] + m->ref_body[1] - m->beams[0].b[1]};
    x.theta = th;
    for (x.part = 1; x.part <= 2; ++x.part) {
      gsl_integration_qag(&f, 0.0, m->beams[0].L, 0.0, 1e-13, 1000,
                          GSL_INTEG_GAUSS41, outer, &val, &e);
      B[x.part - 1] += val;
    }
    /* Body 2's point: its reference offset from the beam's end, turned. */
    zr[0] = B[0] + c * rb[0] - s * rb[1];
    zr[1] = B[1] + s * rb[0] + c * rb[1];
    et = fmax(et, fabs(slot(&res, j, FZ_Q_TORQUE)[0] - T) / fmax(tmax, 1e-300));
    ez = fmax(ez, hypot(z[0] - zr[0], z[1] - zr[1]));
    if (th != 0.0)
      es = fmax(es, fabs(slot(&res, j, FZ_Q_STRESS)[0] / sigma - 1.0));
  }
  gsl_integration_workspace_free(outer);
  gsl_integration_workspace_free(x.inner);
  line(v,
       res.nsamples >= 2 && et <= EXACT_TORQUE_TOL &&
           ez <= EXACT_POINT_TOL * m->beams[0].L && es <= EXACT_STRESS_TOL,
       "exact",
       "pure moment, 0-%g deg: torque theta/F(L) to %.1e (of the largest), "
       "body 2's point to %.1e mm, largest stress 6M/(d t_min^2) to %.1e "
       "(allowed %.0e, %.0e mm per mm of L, %.0e)",
       EXACT_TO_DEG, et, ez, es, EXACT_TORQUE_TOL, EXACT_POINT_TOL,
       EXACT_STRESS_TOL);
  fz_run_result_clear(&res);
  fz_model_free(m);
}

/* ---- convergence ----------------------------------------------------------
 */

static void convergence(verify *v) {
  double tq[CONVERGENCE_LEVELS], zp[CONVERGENCE_LEVELS][2];
  int cp[CONVERGENCE_LEVELS], n0 = 2 * v->base.disc.degree + 1, ok = 1;
  double lscale = 1.0;
  fz_error err = {0, ""};
  char table[1024] = "";
  /* The coarsest level that builds (junctions and breakpoints need
   * enough control points for their knots). */
  for (int k = 0; k < CONVERGENCE_LEVELS; ++k) {
    fz_run_result res;
    fz_model *m;
    cp[k] = (n0 - 1) * (1 << k) + 1; /* odd: a middle junction splits evenly */
    m = run(v, cp[k], 0.0, CONVERGENCE_DEG, CONVERGENCE_DEG,
            FZ_Q_TORQUE | FZ_Q_REFERENCE_POINT, &res, &err);
    if (!m && k == 0 && n0 < 64) {
      n0 += 4;
      --k;
      continue;
    }
    if (!m) {
      line(v, 0, "convergence", "the run at %d control points failed: %s",
           cp[k], err.msg);
      return;
    }
    tq[k] = slot(&res, res.nsamples - 1, FZ_Q_TORQUE)[0];
    zp[k][0] = slot(&res, res.nsamples - 1, FZ_Q_REFERENCE_POINT)[0];
    zp[k][1] = slot(&res, res.nsamples - 1, FZ_Q_REFERENCE_POINT)[1];
    lscale = m->lscale;
    fz_run_result_clear(&res);
    fz_model_free(m);
  }
  {
    const int K = CONVERGENCE_LEVELS - 1;
    double e[CONVERGENCE_LEVELS];
    for (int k = 0; k < K; ++k) {
      e[k] = fmax(fabs(tq[k] / tq[K] - 1.0),
                  hypot(zp[k][0] - zp[K][0], zp[k][1] - zp[K][1]) / lscale);
      size_t o = strlen(table);
      if (k == 0)
        snprintf(table + o, sizeof table - o, "%d cp %.1e", cp[k], e[k]);
      else
        snprintf(table + o, sizeof table - o, ", %d cp %.1e (order %.1f)",
                 cp[k], e[k],
                 e[k] > 0.0 && e[k - 1] > 0.0 ? log2(e[k - 1] / e[k]) : 0.0);
    }
    /* Converged at the second-finest level, and the errors fall (or sit
     * at round-off from the start: a model exact at any resolution). */
    ok = e[K - 1] <= CONVERGED_TOL && (e[0] < 1e-12 || e[K - 1] < 0.1 * e[0]);
    line(v, ok, "convergence",
         "torque and body 2's point at %g deg against %d control points "
         "(errors, of the torque and of the longest beam): %s",
         CONVERGENCE_DEG, cp[K], table);
  }
}

/* ---- symmetry ---------------------------------------------------------------
 */

static void symmetry(verify *v) {
  const fz_hinge_type *t = v->e->type;
  fz_run_result rp, rn;
  fz_error err = {0, ""};
  fz_model *mp, *mn;
  double worst = 0.0, big = 0.0;
  const int cp = 8 * v->base.disc.degree + 1;
  if (!(FZ_TYPE_HAS(t, flags) && (t->flags & FZ_HINGE_MIRROR))) {
    line(v, -1, "symmetry", "the plugin declares none (FZ_HINGE_MIRROR)");
    return;
  }
  mp = run(v, cp, 0.0, CONVERGENCE_DEG, 5.0, FZ_Q_TORQUE, &rp, &err);
  if (!mp) {
    line(v, 0, "symmetry", "the run to +%g deg failed: %s", CONVERGENCE_DEG,
         err.msg);
    return;
  }
  mn = run(v, cp, 0.0, -CONVERGENCE_DEG, 5.0, FZ_Q_TORQUE, &rn, &err);
  if (!mn) {
    line(v, 0, "symmetry", "the run to -%g deg failed: %s", CONVERGENCE_DEG,
         err.msg);
  } else {
    for (size_t j = 0; j < rp.nsamples && j < rn.nsamples; ++j) {
      const double a = slot(&rp, j, FZ_Q_TORQUE)[0],
                   b = slot(&rn, j, FZ_Q_TORQUE)[0];
      worst = fmax(worst, fabs(a + b));
      big = fmax(big, fabs(a));
    }
    line(v, rp.nsamples == rn.nsamples && worst <= SYMMETRY_TOL * big,
         "symmetry",
         "declared mirror-symmetric: |torque(theta) + torque(-theta)| at "
         "0-%g deg is %.1e of the largest (allowed %.0e)",
         CONVERGENCE_DEG, big > 0.0 ? worst / big : worst, SYMMETRY_TOL);
    fz_run_result_clear(&rn);
    fz_model_free(mn);
  }
  fz_run_result_clear(&rp);
  fz_model_free(mp);
}

/* ---- the linear frame model ------------------------------------------------
 */

static void linear(verify *v) {
  fz_run_result res;
  fz_error err = {0, ""};
  fz_model *m = run(v, 0, 0.0, 1.0, 1.0, FZ_Q_STIFFNESS | FZ_Q_FIXED_CENTRODE,
                    &res, &err);
  double kf, cf[2];
  if (!m) {
    line(v, 0, "linear", "the run to 1 deg failed: %s", err.msg);
    return;
  }
  if (fz_frame_stiffness(m, &kf, cf, &err) < 0) {
    line(v, 0, "linear", "%s", err.msg);
  } else {
    const double k = slot(&res, 0, FZ_Q_STIFFNESS)[0];
    const double *c = slot(&res, 0, FZ_Q_FIXED_CENTRODE);
    const double dk = fabs(k / kf - 1.0),
                 dc = hypot(c[0] - cf[0], c[1] - cf[1]);
    line(v, dk <= LINEAR_TOL && dc <= LINEAR_CENTRE_TOL * m->lscale, "linear",
         "stiffness at 0 deg %.10g N mm/rad, the linear frame model's %.10g "
         "(%.1e off, allowed %.0e); instantaneous centre (%.6g, %.6g) mm, "
         "the frame model's %.1e mm away",
         k, kf, dk, LINEAR_TOL, c[0], c[1], dc);
  }
  fz_run_result_clear(&res);
  fz_model_free(m);
}

int fz_verify(const fz_registry *reg, const fz_plugin_entry *e,
              const double *params, FILE *out, fz_error *err) {
  verify v;
  const fz_hinge_type *t = e->type;
  fz_model *m;
  if (t->nparams > FZ_MAX_PARAMS)
    return fz_error_set(err, -1, "%zu parameters, a case takes at most %d",
                        t->nparams, FZ_MAX_PARAMS);
  memset(&v, 0, sizeof v);
  v.reg = reg;
  v.e = e;
  v.params = params;
  v.out = out;
  fz_case_defaults(&v.base);
  /* The plugin's beams against beam theory: the paper's model, whatever
   * the scenario default. */
  v.base.model = (fz_model_options){.junctions = FZ_JUNCTIONS_RIGID,
                                    .section = FZ_SECTION_PLANE_STRESS,
                                    .notch = FZ_NOTCH_BEAM};
  snprintf(v.base.name, sizeof v.base.name, "verify");
  snprintf(v.base.plugin, sizeof v.base.plugin, "%s", t->name);
  for (size_t i = 0; i < t->nparams && i < FZ_MAX_PARAMS; ++i) {
    snprintf(v.base.params[i].name, sizeof v.base.params[i].name, "%s",
             t->params[i].name);
    v.base.params[i].value = params ? params[i] : t->params[i].def;
    v.base.nparams = (int)i + 1;
  }
  /* Converged runs, as a scenario without control points asks for. */
  v.base.disc.accuracy = VERIFY_ACCURACY;
  v.base.disc.degree = 5;
  v.base.disc.quadrature = 6;
  v.base.disc.knots = FZ_KNOTS_GRADED;
  v.base.disc.control_points = 2 * v.base.disc.degree + 1;
  v.base.solver.tolerance = 1e-12;
  v.base.output.plots = 0;

  fprintf(out, "flexzoo verify: %s %s (", t->name, t->version);
  for (size_t i = 0; i < t->nparams; ++i)
    fprintf(out, "%s%s %.10g %s", i ? ", " : "", t->params[i].name,
            params ? params[i] : t->params[i].def, t->params[i].unit);
  fprintf(out, "%sE %g MPa, depth %g mm)\n", t->nparams ? "; " : "",
          v.base.material.E, v.base.depth);
  {
    fz_discretization d = v.base.disc;
    double vals[FZ_MAX_PARAMS];
    for (size_t i = 0; i < t->nparams && i < FZ_MAX_PARAMS; ++i)
      vals[i] = v.base.params[i].value;
    m = fz_model_new(t, vals, &v.base.material, v.base.depth, &d, err);
  }
  if (!m) {
    line(&v, 0, "structure", "the model does not build: %s", err->msg);
  } else {
    structure(&v, m);
    if (v.failed == 0) {
      exact(&v, m);
      convergence(&v);
      symmetry(&v);
      linear(&v);
    }
    fz_model_free(m);
  }
  fprintf(out, "%d check(s): %d passed, %d failed, %d not applicable\n",
          v.passed + v.failed, v.passed, v.failed, v.skipped);
  return v.failed;
}
