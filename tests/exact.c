/* Exact pure-moment solution of a single beam; see exact.h. The beam is
 * taken along +x from A (the seed hinges), so the tangent angle is phi. */
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "exact.h"

#define WS 4000

typedef struct ctx {
  const fz_exact *e;
  double theta;
  int what; /* 0..5: cos, sin, and their first and second theta-derivatives */
} ctx;

static double inv_EI(double s, void *p) {
  const fz_exact *e = p;
  return 1.0 / fz_model_spline_EI(e->m, e->spline, s);
}

double fz_exact_F(const fz_exact *e, double s) {
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(WS);
  gsl_function f = {inv_EI, (void *)e};
  double r = 0.0, abserr;
  if (s > 0.0)
    gsl_integration_qags(&f, 0.0, s, 0.0, 1e-13, WS, w, &r, &abserr);
  gsl_integration_workspace_free(w);
  return r;
}

int fz_exact_init(fz_exact *e, const fz_model *m, int spline,
                  const double A[2]) {
  gsl_set_error_handler_off();
  e->m = m;
  e->spline = spline;
  e->L = fz_model_spline_length(m, spline);
  e->A[0] = A[0];
  e->A[1] = A[1];
  e->FL = fz_exact_F(e, e->L);
  return e->FL > 0.0 ? 0 : -1;
}

double fz_exact_torque(const fz_exact *e, double theta) {
  return theta / e->FL;
}

static double integrand(double s, void *p) {
  const ctx *c = p;
  const double g = fz_exact_F(c->e, s) / c->e->FL, phi = c->theta * g;
  switch (c->what) {
  case 0:
    return cos(phi);
  case 1:
    return sin(phi);
  case 2:
    return -g * sin(phi);
  case 3:
    return g * cos(phi);
  case 4:
    return -g * g * cos(phi);
  default:
    return -g * g * sin(phi);
  }
}

void fz_exact_tip(const fz_exact *e, double theta, double z[2], double dz[2],
                  double d2z[2]) {
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(WS);
  double out[6] = {0};
  for (int k = 0; k < 6; ++k) {
    ctx c = {e, theta, k};
    gsl_function f = {integrand, &c};
    double abserr;
    if ((k >= 2 && !dz && k < 4) || (k >= 4 && !d2z))
      continue;
    gsl_integration_qag(&f, 0.0, e->L, 0.0, 1e-13, WS, GSL_INTEG_GAUSS61, w,
                        &out[k], &abserr);
  }
  gsl_integration_workspace_free(w);
  if (z) {
    z[0] = e->A[0] + out[0];
    z[1] = e->A[1] + out[1];
  }
  if (dz) {
    dz[0] = out[2];
    dz[1] = out[3];
  }
  if (d2z) {
    d2z[0] = out[4];
    d2z[1] = out[5];
  }
}

/* Errors of a run's rows against the exact solution; see exact.h. */
int fz_exact_run_errors(const fz_run_result *res, const fz_case *c,
                        const fz_hinge_type *type, const double A[2],
                        double length, double *et, double *ez) {
  fz_error err = {0};
  const fz_discretization d = {8, 3, 4, FZ_KNOTS_UNIFORM, 0, 0.0, 0};
  const double deg = 3.14159265358979323846 / 180.0;
  const int st = fz_quantity_slot(fz_quantity_by_bit(FZ_Q_TORQUE));
  const int sz = fz_quantity_slot(fz_quantity_by_bit(FZ_Q_REFERENCE_POINT));
  fz_model *m;
  fz_exact ex;
  double tmax = 0.0;
  *et = *ez = NAN;
  if (!res->nsamples ||
      !(m = fz_model_new_opts(type, res->params, &c->material, c->depth, &d,
                              &c->model, &err)))
    return -1;
  fz_exact_init(&ex, m, 0, A);
  *et = *ez = 0.0;
  for (size_t i = 0; i < res->nsamples; ++i)
    tmax =
        fmax(tmax, fabs(fz_exact_torque(&ex, res->samples[i].theta_deg * deg)));
  for (size_t i = 0; i < res->nsamples; ++i) {
    const double th = res->samples[i].theta_deg * deg, *v = res->samples[i].v;
    double z[2];
    fz_exact_tip(&ex, th, z, NULL, NULL);
    /* NaN must not vanish in fmax: it is an error, not zero. */
    const double dt = fabs(v[st] - fz_exact_torque(&ex, th)) / tmax;
    const double dz = hypot(v[sz] - z[0], v[sz + 1] - z[1]) / length;
    *et = isnan(dt) || isnan(*et) ? NAN : fmax(*et, dt);
    *ez = isnan(dz) || isnan(*ez) ? NAN : fmax(*ez, dz);
  }
  fz_model_free(m);
  return 0;
}
