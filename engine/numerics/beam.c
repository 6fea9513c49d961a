/* Dynamic-spline beam: knots, reference geometry, tabulated quadrature and
 * the elastic energy with its analytic gradient and Hessian. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "beam.h"
#include "bspline.h"
#include "strain_density.h"
#include "strip2d.h"

/* Knot grading: spans are sized so that each carries an equal share of
 * the weight w(s) = (t_min / t(s))^GRADE_EXPONENT + GRADE_FLOOR. With
 * t ~ 1/(local length scale) near a notch this puts elements where the
 * curvature changes fastest; the floor keeps the thick ends resolved.
 * Measured on the circular and elliptical hinges (tests/bench): exponent
 * 1 with floor 0.2 beat 0.5-2 and 0.01-0.5; a term in |t'|/t that
 * clusters knots at the thick ends made things worse. */
#define GRADE_EXPONENT 1.0
#define GRADE_FLOOR 0.2
#define GRADE_SAMPLES 4096
/* Towards a declared slope singularity (t - t* ~ d^1/2 at distance d, as
 * where a circular cut meets a body) the curvature has the same d^1/2 term
 * and the spans of the thickness grading converge at about h^1.5 whatever
 * the degree (measured: the circular hinge with a 10 mm gap and 0.3 mm
 * neck stalled at 1e-9, the ellipse of ratio 0.1 needed 2561 control
 * points). Knots graded by a power law, the j-th of m at d = SING_ZONE
 * (j/m)^SING_POWER, restore the rate; each side of such a point gets
 * SING_SHARE of the grading weight, less where the end is so thick (t* >
 * 10 t_min) that its curvature hardly counts, and a floor SING_FLOOR keeps
 * the first span from shrinking without bound (below it the KKT matrix's
 * conditioning, not the grading, set the error: 1e-9 noise and spurious
 * bifurcations from the determinant's sign). Chosen on the five notches of
 * t-accuracy (tests/bench/RESULTS.md, "Issue 15"). */
#define SING_POWER 3.0
#define SING_SHARE 0.25
#define SING_ZONE 0.5
#define SING_FLOOR 1e-3
/* Most C0 breaks (junctions) one beam may have. */
#define MAX_BREAKS 32
/* The step of the notch factor's differences, over its piece's length. */
#define NOTCH_STEP 1e-4
/* The width of the notch factor's smooth floor (fz_notch_factor): F =
 * 1 + X within 7e-4 for X >= 0, exactly 1 at X = 0. */
#define NOTCH_FLOOR_WIDTH 0.1
/* The cap of the curvature term K (fz_notch_factor): K0 / (1 + |K0| / cap).
 * Where a notch meets its body K0 = h h'' / (1 + h'^2) grows like h / d at
 * distance d from the end: uncapped, F falls to its floor within 1e-3 of the
 * gap from the body and the splines need 4-8 times the control points to
 * resolve it (measured: 641 against 81 at accuracy 1e-8, circular t/R 0.4);
 * the calibration (notch_calibrate) makes the total compliance the 2-D
 * strip's whatever the cap. At a neck of t/rho <= 1 it changes F by < 1 %. */
#define NOTCH_K_CAP 4.0

double fz_beam_thickness(const fz_beam *bm, double s0) {
  if (bm->law_len > 0.0) { /* extended: constant beyond the law's ends */
    const double s = fmin(bm->law_len, fmax(0.0, s0 - bm->law_off));
    return bm->thickness_data
               ? bm->thickness_data(s, bm->law_len, bm->params, bm->user)
           : bm->thickness ? bm->thickness(s, bm->law_len, bm->params)
                           : bm->thickness_const;
  }
  return bm->thickness_data
             ? bm->thickness_data(s0, bm->L, bm->params, bm->user)
         : bm->thickness ? bm->thickness(s0, bm->L, bm->params)
                         : bm->thickness_const;
}

double fz_notch_factor(double h, double dh, double d2h, double nu) {
  const double s2 = dh * dh, S = s2 / (1.0 + FZ_NOTCH_SLOPE_SAT * s2),
               K0 = h * d2h / (1.0 + s2),
               K = K0 / (1.0 + fabs(K0) / NOTCH_K_CAP);
  const double X = (1.2 + 0.8 * nu) * S - 0.4 * nu * K,
               z = (X + 0.5) / NOTCH_FLOOR_WIDTH, z0 = 0.5 / NOTCH_FLOOR_WIDTH;
  if (dh == 0.0 && d2h == 0.0)
    return 1.0; /* a flat section: the beam's own EI */
  /* 1 + X, bounded below by 1/2 smoothly (a softplus, shifted to be 1 at X
   * = 0): only a surface curved far more tightly than the section is thick
   * (h h'' > 2.5 / nu, within a hair of where a notch meets its body) comes
   * near the bound. A hard floor is a kink of EI the splines converge on at
   * rate 1. */
  return 0.5 +
         NOTCH_FLOOR_WIDTH *
             (fmax(z, 0.0) + log1p(exp(-fabs(z))) - z0 - log1p(exp(-z0))) +
         0.5;
}

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The pieces the law is smooth on: its ends, the ends of the law within an
 * extended beam, and the declared breaks and singular points. */
static int notch_cuts(fz_beam *bm, const fz_beam_break *breaks, int nbreaks,
                      const double *singular, int nsingular) {
  int n = 0;
  bm->cuts = malloc((size_t)(nbreaks + nsingular + 4) * sizeof *bm->cuts);
  if (!bm->cuts)
    return -1;
  bm->cuts[n++] = 0.0;
  bm->cuts[n++] = bm->L;
  if (bm->law_len > 0.0) {
    bm->cuts[n++] = bm->law_off;
    bm->cuts[n++] = bm->law_off + bm->law_len;
  }
  for (int i = 0; i < nbreaks; ++i)
    bm->cuts[n++] = breaks[i].at * bm->L;
  for (int i = 0; i < nsingular; ++i)
    bm->cuts[n++] = singular[i] * bm->L;
  qsort(bm->cuts, n, sizeof *bm->cuts, cmp_double);
  bm->ncuts = n;
  return 0;
}

/* The law's half-thickness h at s0 and its slope and curvature there
 * (mm, -, 1/mm), of a profile symmetric about the centre line; 0 when the
 * notch model is off. */
static int notch_geometry(const fz_beam *bm, double s0, double g[3]) {
  double lo = 0.0, hi = bm->L, d, c, tm, t0, tp;
  if (!bm->notch)
    return 0;
  for (int i = 0; i + 1 < bm->ncuts; ++i)
    if (s0 >= bm->cuts[i] && s0 <= bm->cuts[i + 1]) {
      lo = bm->cuts[i];
      hi = bm->cuts[i + 1];
      break;
    }
  if (!(hi > lo))
    return 0;
  /* Central differences of the law, kept within the piece (a point closer
   * to its end than the step takes the derivatives one step in): a fixed
   * function of s0, so the discretisation converges to it. The step
   * balances truncation (step^2 t'''') against round-off (eps t / step^2). */
  d = NOTCH_STEP * (hi - lo);
  c = fmin(fmax(s0, lo + d), hi - d);
  tm = fz_beam_thickness(bm, c - d);
  t0 = fz_beam_thickness(bm, c);
  tp = fz_beam_thickness(bm, c + d);
  g[0] = 0.5 * fz_beam_thickness(bm, s0);
  g[1] = 0.5 * (tp - tm) / (2.0 * d);
  g[2] = 0.5 * (tp - 2.0 * t0 + tm) / (d * d);
  return 1;
}

/* F where the law varies is the local factor times the beam's
 * calibration to 2-D elasticity (notch_calibrate); 1 where it is constant. */
static double scaled_factor(const fz_beam *bm, const double g[3]) {
  const double F = fz_notch_factor(g[0], g[1], g[2], bm->notch_nu);
  return g[1] != 0.0 || g[2] != 0.0 ? bm->notch_scale * F : F;
}

double fz_beam_notch_factor(const fz_beam *bm, double s0) {
  double g[3];
  return notch_geometry(bm, s0, g) ? scaled_factor(bm, g) : 1.0;
}

double fz_notch_kt(double K) {
  return 1.0 + 0.4 * K / (1.0 + FZ_NOTCH_KT_SAT * fabs(K));
}

/* The law's K = h h'' / (1 + h'^2) at s (0 where the notch model is off). */
static double law_k(const fz_beam *bm, double s) {
  double g[3];
  return notch_geometry(bm, s, g) ? g[0] * g[2] / (1.0 + g[1] * g[1]) : 0.0;
}

/* K averaged over s0 +- FZ_NOTCH_KT_WINDOW h (h the half-thickness at s0),
 * within the beam: Gauss-Legendre on each stretch between the law's cuts,
 * so that it is continuous in s0 where K jumps. */
static double window_k(const fz_beam *bm, double s0, double h) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290,
                              0.7966664774136267, 0.9602898564975363},
                      w[4] = {0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  const double a = fmax(0.0, s0 - FZ_NOTCH_KT_WINDOW * h),
               b = fmin(bm->L, s0 + FZ_NOTCH_KT_WINDOW * h);
  double sum = 0.0, lo = a;
  int i = 0;
  if (!(b > a))
    return law_k(bm, s0);
  while (lo < b) {
    double hi = b, c, r;
    for (; i < bm->ncuts; ++i)
      if (bm->cuts[i] > lo) {
        hi = fmin(b, bm->cuts[i]);
        break;
      }
    c = 0.5 * (lo + hi);
    r = 0.5 * (hi - lo);
    for (int k = 0; k < 4; ++k)
      sum += r * w[k] * (law_k(bm, c - r * x[k]) + law_k(bm, c + r * x[k]));
    lo = hi;
  }
  return sum / (b - a);
}

void fz_beam_notch_at(const fz_beam *bm, double s0, double *F, double *kt) {
  double g[3];
  if (notch_geometry(bm, s0, g)) {
    *F = scaled_factor(bm, g);
    *kt = fz_notch_kt(window_k(bm, s0, g[0]));
  } else {
    *F = *kt = 1.0;
  }
}

/* E d t^3 / (12 F) at s0: the section's bending stiffness (in the beam's
 * units). */
double fz_beam_bending_stiffness(const fz_beam *bm, double s0) {
  const double t = fz_beam_thickness(bm, s0);
  double EI =
      bm->E * bm->depth * t * t * t / (12.0 * fz_beam_notch_factor(bm, s0));
  for (int k = 0; k < bm->ncore; ++k) /* (knots at the cores' ends) */
    if (s0 > bm->core[k][0] && s0 < bm->core[k][1]) {
      EI *= FZ_BEAM_CORE_STIFFEN; /* once, where two cores overlap */
      break;
    }
  return EI;
}

/* The calibration's strip: the law with every long flat piece shortened to
 * FLAT_KEEP thicknesses (a flat piece in pure bending adds exactly 12 l /
 * T^3 away from its ends, added back; a long one only costs columns and
 * round-off: 2 % at L/t = 1000). */
#define FLAT_KEEP 4.0
/* Subintervals the calibration's quadrature may use per piece. */
#define QUAD_LIMIT 400
typedef struct {
  const fz_beam *bm;
  int n;
  const double *orig, *comp; /* the cuts, and where they sit in the strip */
  const int *flat;           /* piece i is flat (and maybe shortened) */
} strip_ctx;

static double strip_law(double x, const void *ctx) {
  const strip_ctx *c = ctx;
  int i = 0;
  while (i + 2 < c->n && x > c->comp[i + 1])
    ++i;
  if (c->flat[i])
    return fz_beam_thickness(c->bm, 0.5 * (c->orig[i] + c->orig[i + 1]));
  return fz_beam_thickness(c->bm, c->orig[i] + (x - c->comp[i]));
}

/* The compliance density 12 F / t^3 where the notch factor applies (the
 * law's slope or curvature non-zero: scaled_factor's test), or 12 / t^3
 * where it does not, and 0 elsewhere. */
typedef struct {
  const fz_beam *bm;
  int scaled;
  double a, b; /* the piece integrated over */
} density_ctx;

static double density(double s, void *p) {
  const density_ctx *c = p;
  /* a hair inside the piece: at a cut the law's geometry is the next
   * piece's, a jump at the quadrature's end point it would chase */
  const double d = 1e-9 * (c->b - c->a), s0 = fmin(fmax(s, c->a + d), c->b - d);
  double g[3];
  const double t = fz_beam_thickness(c->bm, s0);
  const int varies =
      notch_geometry(c->bm, s0, g) && (g[1] != 0.0 || g[2] != 0.0);
  if (varies != c->scaled)
    return 0.0;
  return 12.0 *
         (varies ? fz_notch_factor(g[0], g[1], g[2], c->bm->notch_nu) : 1.0) /
         (t * t * t);
}

/* Whether the law is the same at 257 points of [a, b]. */
static int law_flat(const fz_beam *bm, double a, double b) {
  const double t0 = fz_beam_thickness(bm, a);
  for (int k = 1; k <= 256; ++k)
    if (fz_beam_thickness(bm, a + (b - a) * k / 256.0) != t0)
      return 0;
  return 1;
}

/* The scale of F where the law varies that makes the beam's small-rotation
 * compliance over the law's extent, between rigid bodies, that of the
 * plane-stress strip of the same profile (strip2d.h): the local factor
 * carries how the compliance is spread along the beam, the 2-D solution
 * how much there is (it departs from the local factor's by up to 4 % at
 * t/rho = 1, where the field is no longer a beam's). The two parts of the
 * beam's compliance use the very test scaled_factor applies, point by
 * point, so a law whose varying part no breakpoint bounds is calibrated
 * alike. Left at 1 when nothing varies or the strip cannot be solved. */
static void notch_calibrate(fz_beam *bm) {
  const double lo = bm->law_len > 0.0 ? bm->law_off : 0.0,
               hi = lo + (bm->law_len > 0.0 ? bm->law_len : bm->L);
  double *cuts, *comp, c_scaled = 0.0, c_flat = 0.0, added = 0.0, c2d, mu;
  int n = 0, *flat;
  gsl_integration_workspace *w;
  bm->notch_scale = 1.0;
  cuts = malloc((size_t)bm->ncuts * sizeof *cuts);
  comp = malloc((size_t)bm->ncuts * sizeof *comp);
  flat = malloc((size_t)bm->ncuts * sizeof *flat);
  w = gsl_integration_workspace_alloc(QUAD_LIMIT);
  if (!cuts || !comp || !flat || !w)
    goto done;
  for (int i = 0; i < bm->ncuts; ++i)
    if (bm->cuts[i] >= lo && bm->cuts[i] <= hi &&
        (n == 0 || bm->cuts[i] > cuts[n - 1]))
      cuts[n++] = bm->cuts[i];
  if (n < 2)
    goto done;
  comp[0] = cuts[0];
  for (int i = 0; i + 1 < n; ++i) {
    for (int sc = 0; sc < 2; ++sc) {
      density_ctx dc = {bm, sc, cuts[i], cuts[i + 1]};
      gsl_function f = {density, &dc};
      double v, e;
      /* adaptive Gauss-Kronrod, bounded in its work: where round-off
       * stops it short of 1e-11 its estimate stands (cquad, asked for
       * what round-off forbids, would bisect without end) */
      const int st =
          gsl_integration_qag(&f, cuts[i], cuts[i + 1], 0.0, 1e-11, QUAD_LIMIT,
                              GSL_INTEG_GAUSS21, w, &v, &e);
      if (!isfinite(v) || (st != GSL_SUCCESS && st != GSL_EROUND &&
                           st != GSL_EMAXITER && st != GSL_ESING))
        goto done;
      *(sc ? &c_scaled : &c_flat) += v;
    }
    flat[i] = law_flat(bm, cuts[i], cuts[i + 1]);
    {
      const double len = cuts[i + 1] - cuts[i],
                   t = fz_beam_thickness(bm, 0.5 * (cuts[i] + cuts[i + 1])),
                   keep = flat[i] && len > FLAT_KEEP * t ? FLAT_KEEP * t : len;
      comp[i + 1] = comp[i] + keep;
      added += 12.0 * (len - keep) / (t * t * t);
    }
  }
  {
    const strip_ctx sc = {bm, n, cuts, comp, flat};
    if (c_scaled > 0.0 && fz_strip2d_compliance(strip_law, &sc, comp, n,
                                                bm->notch_nu, 1, &c2d) == 0) {
      mu = (c2d + added - c_flat) / c_scaled;
      if (mu > 0.2 && mu < 5.0)
        bm->notch_scale = mu;
    }
  }
done:
  gsl_integration_workspace_free(w);
  free(cuts);
  free(comp);
  free(flat);
}

double fz_beam_calibrate_notch(fz_beam *bm, double nu, double scale) {
  if (!bm->notch)
    return 1.0;
  bm->notch_nu = nu;
  if (isnan(scale))
    notch_calibrate(bm);
  else
    bm->notch_scale = scale;
  for (int k = 0; k < bm->ngauss; ++k)
    if (!bm->gp[k].membrane_only)
      bm->gp[k].EI = fz_beam_bending_stiffness(bm, bm->gp[k].s0);
  for (int k = 0; k < bm->nsamples; ++k)
    fz_beam_notch_at(bm, bm->samples[k].s0, &bm->samples[k].F,
                     &bm->samples[k].kt);
  return bm->notch_scale;
}

/* Reference fraction sigma(u) = sum N_i(u) xi_i and its derivative. */
static void sigma_eval(const fz_beam *bm, double u, int left, double *sig,
                       double *dsig) {
  double d[2 * (FZ_BSPLINE_MAX_DEGREE + 1)];
  int p = bm->p, first = fz_beam_basis(bm, u, left, 1, d);
  *sig = *dsig = 0.0;
  for (int j = 0; j <= p; ++j) {
    *sig += d[j] * bm->xi[first + j];
    *dsig += d[p + 1 + j] * bm->xi[first + j];
  }
}

int fz_beam_basis(const fz_beam *bm, double u, int left, int nd, double *ders) {
  int span = fz_bspline_span(bm->knots, bm->n, bm->p, u, left);
  fz_bspline_basis(bm->knots, bm->p, span, u, nd, ders);
  return span - bm->p;
}

double fz_beam_u_of_fraction(const fz_beam *bm, double at) {
  double lo = 0.0, hi = 1.0, u = at;
  if (at <= 0.0)
    return 0.0;
  if (at >= 1.0)
    return 1.0;
  if (bm->graded || bm->sweep != 0.0) /* Greville fractions: sigma(u) = u */
    return at;
  /* Newton on the increasing sigma(u) = at, kept inside the bracket that
   * every evaluation narrows (bisection where a step would leave it): a
   * few evaluations instead of the 57 of bisection, which a shape's every
   * point at every angle paid. */
  for (int it = 0; it < 200; ++it) {
    double s, ds, next;
    sigma_eval(bm, u, 0, &s, &ds);
    if (s == at)
      return u;
    if (s < at)
      lo = u;
    else
      hi = u;
    next = ds > 0.0 ? u - (s - at) / ds : 0.5 * (lo + hi);
    if (!(next > lo && next < hi))
      next = 0.5 * (lo + hi);
    if (fabs(next - u) <= 1e-17 || hi - lo <= 1e-17)
      return next;
    u = next;
  }
  return u;
}

/* |p0'| and the reference curvature per reference length of a pre-curved
 * beam at the basis d (N, N', N'' of the span at @p first; the curvature
 * only when @p curvature, else 0). */
static void reference_metric(const fz_beam *bm, int first, const double *d,
                             int curvature, double *J0, double *kappa0) {
  const int p = bm->p;
  const double *Q = bm->P0 + 2 * first;
  double dx = 0, dy = 0, ex = 0, ey = 0;
  for (int j = 0; j <= p; ++j) {
    dx += d[p + 1 + j] * Q[2 * j];
    dy += d[p + 1 + j] * Q[2 * j + 1];
  }
  if (curvature)
    for (int j = 0; j <= p; ++j) {
      ex += d[2 * (p + 1) + j] * Q[2 * j];
      ey += d[2 * (p + 1) + j] * Q[2 * j + 1];
    }
  *J0 = hypot(dx, dy);
  *kappa0 = curvature ? (dx * ey - dy * ex) / (*J0 * *J0 * *J0) : 0.0;
}

/* The strains from the basis d (N, N', N'' of the span at @p first) with
 * the reference s0, |p0'| and thickness known. */
static void strain_from_basis(const fz_beam *bm, const double *P, int first,
                              const double *d, double s0, double J0, double t,
                              int curvature, fz_beam_strain *out) {
  const int p = bm->p;
  const double *Q = P + 2 * first;
  double x = 0, y = 0, dx = 0, dy = 0, ex = 0, ey = 0, kappa0 = 0.0;
  if (bm->sweep != 0.0)
    reference_metric(bm, first, d, curvature, &J0, &kappa0);
  for (int j = 0; j <= p; ++j) {
    x += d[j] * Q[2 * j];
    y += d[j] * Q[2 * j + 1];
    dx += d[p + 1 + j] * Q[2 * j];
    dy += d[p + 1 + j] * Q[2 * j + 1];
  }
  if (curvature)
    for (int j = 0; j <= p; ++j) {
      ex += d[2 * (p + 1) + j] * Q[2 * j];
      ey += d[2 * (p + 1) + j] * Q[2 * j + 1];
    }
  {
    const double a2 = dx * dx + dy * dy, a = sqrt(a2);
    out->s0 = s0;
    out->eps = a / J0 - 1.0;
    out->kappa = curvature ? (dx * ey - dy * ex) / (a2 * J0) - kappa0 : NAN;
    out->t = t;
    out->x[0] = x;
    out->x[1] = y;
    out->n[0] = -dy / a; /* the tangent turned by +90 deg */
    out->n[1] = dx / a;
  }
}

void fz_beam_strain_at(const fz_beam *bm, const double *P, double u, int left,
                       int curvature, fz_beam_strain *out) {
  double d[3 * (FZ_BSPLINE_MAX_DEGREE + 1)], sig = 0, dsig = 0;
  const int p = bm->p, first = fz_beam_basis(bm, u, left, curvature ? 2 : 1, d);
  for (int j = 0; j <= p; ++j) {
    sig += d[j] * bm->xi[first + j];
    dsig += d[p + 1 + j] * bm->xi[first + j];
  }
  strain_from_basis(bm, P, first, d, bm->L * sig, bm->L * dsig,
                    fz_beam_thickness(bm, bm->L * sig), curvature, out);
}

void fz_beam_strain_sample(const fz_beam *bm, const double *P, int k,
                           int curvature, fz_beam_strain *out) {
  const fz_beam_sample *sm = &bm->samples[k];
  strain_from_basis(bm, P, sm->first, bm->sN + (size_t)k * 3 * (bm->p + 1),
                    sm->s0, sm->J0, sm->t, curvature, out);
}

/* The sample table (see fz_beam): SAMPLES_PER_SPAN points from the start of
 * every non-empty span, the left side of a C0 break (a knot of
 * multiplicity p or more) and of the end. */
#define SAMPLES_PER_SPAN 2
static int build_samples(fz_beam *bm) {
  const int n = bm->n, p = bm->p;
  int count = 0;
  for (int pass = 0; pass < 2; ++pass) {
    count = 0;
    for (int k = p; k < n; ++k) {
      const double u0 = bm->knots[k], u1 = bm->knots[k + 1];
      int mult = 1;
      if (!(u1 > u0))
        continue;
      while (k + 1 + mult < n + p + 1 && bm->knots[k + 1 + mult] == u1)
        ++mult;
      for (int j = 0; j <= SAMPLES_PER_SPAN; ++j) {
        const int end = j == SAMPLES_PER_SPAN;
        double d[3 * (FZ_BSPLINE_MAX_DEGREE + 1)], u, sig = 0, dsig = 0;
        fz_beam_sample *sm;
        /* The span's end only at a break or the beam's end: elsewhere the
         * next span's start is the same point. */
        if (end && !(u1 >= 1.0 || mult >= p))
          continue;
        if (pass == 0) {
          ++count;
          continue;
        }
        u = end ? u1 : u0 + (u1 - u0) * j / SAMPLES_PER_SPAN;
        sm = &bm->samples[count];
        fz_bspline_basis(bm->knots, p, k, u, 2, d);
        for (int i = 0; i <= p; ++i) {
          sig += d[i] * bm->xi[k - p + i];
          dsig += d[p + 1 + i] * bm->xi[k - p + i];
        }
        memcpy(bm->sN + (size_t)count * 3 * (p + 1), d,
               3 * (size_t)(p + 1) * sizeof *d);
        sm->u = u;
        sm->s0 = bm->L * sig;
        sm->J0 = bm->L * dsig;
        if (bm->sweep != 0.0) {
          double k0;
          reference_metric(bm, k - p, d, 0, &sm->J0, &k0);
        }
        sm->t = fz_beam_thickness(bm, sm->s0);
        fz_beam_notch_at(bm, sm->s0, &sm->F, &sm->kt);
        sm->first = k - p;
        sm->left = end;
        ++count;
      }
    }
    if (pass == 0) {
      bm->samples = malloc((size_t)count * sizeof *bm->samples);
      bm->sN = malloc((size_t)count * 3 * (p + 1) * sizeof *bm->sN);
      if (!bm->samples || !bm->sN)
        return -1;
    }
  }
  bm->nsamples = count;
  return 0;
}

void fz_beam_reference(const fz_beam *bm, double *P) {
  memcpy(P, bm->P0, 2 * (size_t)bm->n * sizeof *P);
}

/* The arc from a to b whose tangent turns by sweep over its length L, at
 * reference fraction f: a + (L / (i sweep)) e^{i psi0} (e^{i sweep f} - 1),
 * psi0 the chord's direction minus sweep / 2. */
static void arc_point(const fz_beam *bm, double f, double z[2]) {
  const double al = bm->sweep, L = bm->L;
  const double psi0 =
      atan2(bm->b[1] - bm->a[1], bm->b[0] - bm->a[0]) - 0.5 * al;
  /* (e^{i al f} - 1) / (i al) = (sin(al f) - i (cos(al f) - 1)) / al */
  const double re = sin(al * f) / al, im = (1.0 - cos(al * f)) / al;
  z[0] = bm->a[0] + L * (cos(psi0) * re - sin(psi0) * im);
  z[1] = bm->a[1] + L * (sin(psi0) * re + cos(psi0) * im);
}

double fz_beam_fraction(const fz_beam *bm, double u) {
  double sig, dsig;
  sigma_eval(bm, u, 0, &sig, &dsig);
  return fmin(1.0, fmax(0.0, sig));
}

void fz_beam_exact_point(const fz_beam *bm, double f, double x[2],
                         double t[2]) {
  const double psi = atan2(bm->b[1] - bm->a[1], bm->b[0] - bm->a[0]) -
                     0.5 * bm->sweep + bm->sweep * f;
  if (bm->sweep != 0.0) {
    arc_point(bm, f, x);
  } else {
    x[0] = bm->a[0] + f * (bm->b[0] - bm->a[0]);
    x[1] = bm->a[1] + f * (bm->b[1] - bm->a[1]);
  }
  t[0] = cos(psi);
  t[1] = sin(psi);
}

/* Reference control points: the chord's, or those of the spline that
 * interpolates the arc at the Greville points, where the reference
 * fraction is sigma (the collocation matrix is banded and totally
 * positive: elimination without pivoting is stable, de Boor). */
static int reference_points(fz_beam *bm) {
  const int n = bm->n, p = bm->p, w = 2 * p + 1;
  double *A, *R;
  if (bm->sweep != 0.0 && n < 4)
    return -3;
  if (bm->sweep == 0.0) {
    for (int i = 0; i < n; ++i) {
      bm->P0[2 * i] = bm->a[0] + bm->xi[i] * (bm->b[0] - bm->a[0]);
      bm->P0[2 * i + 1] = bm->a[1] + bm->xi[i] * (bm->b[1] - bm->a[1]);
    }
    return 0;
  }
  A = calloc((size_t)n * w,
             sizeof *A); /* row i, column j at i * w + j - i + p */
  R = malloc(2 * (size_t)n * sizeof *R);
  if (!A || !R) {
    free(A);
    free(R);
    return -1;
  }
  for (int i = 0; i < n; ++i) {
    double d[FZ_BSPLINE_MAX_DEGREE + 1], sig = 0.0;
    const double u = fz_bspline_greville(bm->knots, p, i);
    const int span = fz_bspline_span(bm->knots, n, p, u, 0);
    fz_bspline_basis(bm->knots, p, span, u, 0, d);
    for (int j = 0; j <= p; ++j) {
      const int col = span - p + j;
      if (col - i + p >= 0 && col - i + p < w)
        A[(size_t)i * w + col - i + p] = d[j];
      sig += d[j] * bm->xi[col];
    }
    arc_point(bm, i == 0 ? 0.0 : i == n - 1 ? 1.0 : sig, R + 2 * i);
  }
  /* The end tangents exactly (the clamps hold them orthogonal to the body
   * edges): p0'(0) = sigma'(0) dz/df(0) with the clamped knots' p0'(0) =
   * p / u_{p+1} (P1 - P0) and sigma'(0) = p / u_{p+1} (xi_1 - xi_0), so
   * P1 - P0 = (xi_1 - xi_0) dz/df(0); the same at the end. */
  if (n >= 4)
    for (int e = 0; e < 2; ++e) {
      const int i = e ? n - 2 : 1, lo = e ? n - 2 : 0;
      const double f = e ? 1.0 : 0.0, dxi = bm->xi[lo + 1] - bm->xi[lo];
      const double psi = atan2(bm->b[1] - bm->a[1], bm->b[0] - bm->a[0]) -
                         0.5 * bm->sweep + bm->sweep * f;
      for (int j = 0; j < w; ++j)
        A[(size_t)i * w + j] = 0.0;
      A[(size_t)i * w + lo - i + p] = -1.0;
      A[(size_t)i * w + lo + 1 - i + p] = 1.0;
      R[2 * i] = dxi * bm->L * cos(psi);
      R[2 * i + 1] = dxi * bm->L * sin(psi);
    }
  for (int k = 0; k < n; ++k) { /* forward elimination */
    const double piv = A[(size_t)k * w + p];
    for (int i = k + 1; i <= k + p && i < n; ++i) {
      const double f = A[(size_t)i * w + k - i + p] / piv;
      if (f == 0.0)
        continue;
      for (int j = k; j <= k + p && j < n; ++j)
        A[(size_t)i * w + j - i + p] -= f * A[(size_t)k * w + j - k + p];
      R[2 * i] -= f * R[2 * k];
      R[2 * i + 1] -= f * R[2 * k + 1];
    }
  }
  for (int k = n - 1; k >= 0; --k) { /* back substitution */
    double x = R[2 * k], y = R[2 * k + 1];
    for (int j = k + 1; j <= k + p && j < n; ++j) {
      x -= A[(size_t)k * w + j - k + p] * bm->P0[2 * j];
      y -= A[(size_t)k * w + j - k + p] * bm->P0[2 * j + 1];
    }
    bm->P0[2 * k] = x / A[(size_t)k * w + p];
    bm->P0[2 * k + 1] = y / A[(size_t)k * w + p];
  }
  free(A);
  free(R);
  for (int i = 0; i < 2 * n; ++i)
    if (!isfinite(bm->P0[i]))
      return -2;
  return 0;
}

/* Uniform clamped knots (the paper's model). */
static void knots_uniform(fz_beam *bm) {
  int n = bm->n, p = bm->p, spans = n - p;
  for (int i = 0; i <= p; ++i) {
    bm->knots[i] = 0.0;
    bm->knots[n + i] = 1.0;
  }
  for (int i = 1; i < spans; ++i)
    bm->knots[p + i] = (double)i / spans;
}

/* Cumulative grading weight at fraction f, linear between grid samples. */
static double measure_at(const double *M, double f) {
  double x = f * GRADE_SAMPLES;
  int i = (int)fmin(floor(x), GRADE_SAMPLES - 1);
  return M[i] + (x - i) * (M[i + 1] - M[i]);
}

/* The weight graded towards the singular points, cumulative at f: on each
 * side of a point f* a share a grows like (d / zone)^(1 / power). */
typedef struct grading {
  const double *M;
  const double *singular;
  int nsingular;
  double share[MAX_BREAKS]; /* weight of one side of each singular point */
} grading;

/* The singular grading's cumulative share at distance d / zone in [0, 1],
 * from 0 to 1: a power law with a floor eps, so the first span stays a
 * finite fraction of the next (the KKT matrix's conditioning). */
static double sing_share(double x) {
  const double e = SING_FLOOR, b = 1.0 / SING_POWER;
  return (pow(x + e, b) - pow(e, b)) / (pow(1.0 + e, b) - pow(e, b));
}

static double grading_at(const grading *g, double f) {
  double m = measure_at(g->M, f);
  for (int k = 0; k < g->nsingular; ++k) {
    const double fs = g->singular[k], d = fabs(f - fs) / SING_ZONE;
    const double w = g->share[k] * sing_share(fmin(d, 1.0));
    m += f < fs ? g->share[k] - w : g->share[k] + w; /* continuous at fs */
  }
  return m;
}

/* The fraction in [f0, f1] where the cumulative weight is @p target. */
static double grading_invert(const grading *g, double f0, double f1,
                             double target) {
  for (int it = 0; it < 200 && f1 - f0 > 1e-16; ++it) {
    const double mid = 0.5 * (f0 + f1);
    if (grading_at(g, mid) < target)
      f0 = mid;
    else
      f1 = mid;
  }
  return 0.5 * (f0 + f1);
}

static int check_thickness(const fz_beam *bm, double s0, fz_error *err);

/* Graded knots: the required breaks with their multiplicities, simple
 * knots in between placed to equidistribute the grading weight. */
static int knots_graded(fz_beam *bm, const fz_beam_break *breaks, int nbreaks,
                        const double *singular, int nsingular, fz_error *err) {
  int n = bm->n, p = bm->p, nseg = nbreaks + 1, need = p + 1;
  int simple, spans;
  double *M = NULL, tmin = HUGE_VAL, mu[MAX_BREAKS + 1];
  int *cnt = NULL, k, i, pos;
  grading g;

  if (nbreaks > MAX_BREAKS || nsingular > MAX_BREAKS)
    return fz_error_set(err, -1,
                        "spline %s: more than %d junctions and breakpoints, "
                        "or singular points",
                        bm->label, MAX_BREAKS);
  for (k = 0; k < nbreaks; ++k)
    need += breaks[k].mult;
  simple = n - need;
  spans = simple + nseg;
  if (simple < 0)
    return fz_error_set(err, -1,
                        "spline %s: graded knots with %d junction(s) or "
                        "breakpoint(s) need at least %d control points at "
                        "degree %d (have %d)",
                        bm->label, nbreaks, need, p, n);
  M = malloc((GRADE_SAMPLES + 1) * sizeof *M);
  cnt = calloc(nseg, sizeof *cnt);
  if (!M || !cnt) {
    free(M);
    free(cnt);
    return fz_error_set(err, -1, "out of memory");
  }
  /* This grid is finer than fz_beam_init's samples: a thickness that is
   * not positive and finite between those must stop here, not become NaN
   * knots. */
  for (i = 0; i <= GRADE_SAMPLES; ++i) {
    double t = fz_beam_thickness(bm, bm->L * i / GRADE_SAMPLES);
    if (!(isfinite(t) && t > 0.0)) {
      free(M);
      free(cnt);
      return check_thickness(bm, bm->L * i / GRADE_SAMPLES, err);
    }
    if (t < tmin)
      tmin = t;
  }
  /* Cumulative weight, midpoint rule on a fine grid (it only places knots,
   * so its accuracy is not critical). */
  M[0] = 0.0;
  {
    const double ds = bm->L / GRADE_SAMPLES;
    for (i = 1; i <= GRADE_SAMPLES; ++i) {
      const double sm = (i - 0.5) * ds, t = fz_beam_thickness(bm, sm);
      const double w = pow(tmin / t, GRADE_EXPONENT) + GRADE_FLOOR;
      if (!(isfinite(t) && t > 0.0)) {
        free(M);
        free(cnt);
        return check_thickness(bm, sm, err);
      }
      M[i] = M[i - 1] + w / GRADE_SAMPLES;
    }
  }
  g.M = M;
  g.singular = singular;
  g.nsingular = nsingular;
  for (k = 0; k < nsingular; ++k) {
    const double r = tmin / fz_beam_thickness(bm, bm->L * singular[k]);
    g.share[k] = SING_SHARE * fmin(1.0, 10.0 * r) * M[GRADE_SAMPLES];
  }
  /* Spans per segment: at least one each, the rest by largest remainder. */
  {
    double total = grading_at(&g, 1.0) - grading_at(&g, 0.0), prev;
    int left = spans - nseg;
    prev = grading_at(&g, 0.0);
    for (k = 0; k < nseg; ++k) {
      double f1 = k < nbreaks ? breaks[k].at : 1.0, m1 = grading_at(&g, f1);
      mu[k] = m1 - prev;
      prev = m1;
      cnt[k] = 1 + (int)floor(left * mu[k] / total);
    }
    for (k = 0; k < nseg; ++k)
      left -= cnt[k] - 1;
    while (left > 0) {
      int best = 0;
      double bestr = -1.0;
      for (k = 0; k < nseg; ++k) {
        double r = (spans - nseg) * mu[k] / total - (cnt[k] - 1);
        if (r > bestr) {
          bestr = r;
          best = k;
        }
      }
      ++cnt[best];
      --left;
    }
  }
  pos = 0;
  for (i = 0; i <= p; ++i)
    bm->knots[pos++] = 0.0;
  {
    double f0 = 0.0;
    for (k = 0; k < nseg; ++k) {
      double f1 = k < nbreaks ? breaks[k].at : 1.0;
      double m0 = grading_at(&g, f0), m1 = grading_at(&g, f1);
      for (int j = 1; j < cnt[k]; ++j)
        bm->knots[pos++] =
            grading_invert(&g, f0, f1, m0 + (m1 - m0) * j / cnt[k]);
      if (k < nbreaks)
        for (i = 0; i < breaks[k].mult; ++i)
          bm->knots[pos++] = f1;
      f0 = f1;
    }
  }
  for (i = 0; i <= p; ++i)
    bm->knots[pos++] = 1.0;
  free(M);
  free(cnt);
  if (pos != n + p + 1)
    return fz_error_set(err, -1, "internal error: %d knots for %d", pos,
                        n + p + 1);
  return 0;
}

void fz_beam_clear(fz_beam *bm) {
  free(bm->knots);
  free(bm->xi);
  free(bm->P0);
  free(bm->gp);
  free(bm->gN);
  free(bm->samples);
  free(bm->sN);
  free(bm->cuts);
  memset(bm, 0, sizeof *bm);
}

static int check_thickness(const fz_beam *bm, double s0, fz_error *err) {
  double t = fz_beam_thickness(bm, s0);
  if (!(isfinite(t) && t > 0.0))
    return fz_error_set(err, -1,
                        "spline %s: thickness law gives t(%.6g mm) = %g mm "
                        "(it must be positive and finite over the whole beam)",
                        bm->label, s0, t);
  return 0;
}

int fz_beam_init(fz_beam *bm, const fz_spline_spec *spec, const double *params,
                 double E, const fz_beam_shape *sh,
                 const fz_discretization *disc, const fz_beam_break *breaks,
                 int nbreaks, const double *singular, int nsingular,
                 fz_error *err) {
  int n = disc->control_points, p = disc->degree, q = disc->quadrature;
  const double depth = sh->depth, sweep = sh->sweep;
  gsl_integration_glfixed_table *tab = NULL;
  int i, k, ng, rc = 0;

  memset(bm, 0, sizeof *bm);
  snprintf(bm->label, sizeof bm->label, "%s", spec->label ? spec->label : "?");
  bm->n = n;
  bm->p = p;
  bm->a[0] = spec->a[0];
  bm->a[1] = spec->a[1];
  bm->b[0] = spec->b[0];
  bm->b[1] = spec->b[1];
  bm->L = hypot(spec->b[0] - spec->a[0], spec->b[1] - spec->a[1]);
  bm->sweep = sweep;
  if (sweep != 0.0) /* the arc over the chord: L = chord (sweep/2) / sin */
    bm->L *= 0.5 * fabs(sweep) / sin(0.5 * fabs(sweep));
  if ((sh->ext[0] != 0.0 || sh->ext[1] != 0.0) && bm->L > 0.0 &&
      isfinite(bm->L)) {
    /* Extended along its own line or arc: the new ends at fractions
     * -ext0/L and 1 + ext1/L of the old, the arc turning by as much more
     * (shortened where an extension is negative: an oblique root). */
    const double L0 = bm->L;
    double a[2], b[2], t[2];
    fz_beam_exact_point(bm, -sh->ext[0] / L0, a, t);
    fz_beam_exact_point(bm, 1.0 + sh->ext[1] / L0, b, t);
    memcpy(bm->a, a, sizeof a);
    memcpy(bm->b, b, sizeof b);
    bm->law_off = sh->ext[0];
    bm->law_len = L0;
    bm->L = L0 + sh->ext[0] + sh->ext[1];
    bm->sweep = sweep * bm->L / L0;
  }
  bm->thickness = spec->thickness;
  bm->thickness_const = spec->thickness_const;
  bm->params = params;
  bm->thickness_data = sh->law;
  bm->user = sh->user;
  bm->E = E;
  bm->depth = depth;
  bm->graded = disc->knots == FZ_KNOTS_GRADED;
  bm->notch = sh->notch;
  bm->notch_nu = sh->nu;
  bm->notch_scale = 1.0;
  bm->ncore = sh->ncore < FZ_BEAM_MAX_CORES ? sh->ncore : FZ_BEAM_MAX_CORES;
  for (int c = 0; c < bm->ncore; ++c) {
    bm->core[c][0] = sh->core[c][0] * bm->L;
    bm->core[c][1] = sh->core[c][1] * bm->L;
  }
  if (bm->notch && notch_cuts(bm, breaks, nbreaks, singular, nsingular) < 0) {
    fz_beam_clear(bm);
    return fz_error_set(err, -1, "out of memory");
  }

  if (p < 2 || p > FZ_BSPLINE_MAX_DEGREE || n <= p)
    return fz_error_set(err, -1,
                        "spline %s: degree %d with %d control points (need 2 "
                        "<= degree <= %d < control points)",
                        bm->label, p, n, FZ_BSPLINE_MAX_DEGREE);
  if (!(bm->L > 0.0) || !isfinite(bm->L))
    return fz_error_set(err, -1, "spline %s: zero or non-finite length",
                        bm->label);
  for (i = 0; i <= 1000; ++i)
    if ((rc = check_thickness(bm, bm->L * i / 1000.0, err)) < 0)
      return rc;

  if (!(fabs(bm->sweep) < 2.0 * M_PI - 1e-6))
    return fz_error_set(err, -1,
                        "spline %s: an arc turning by %g deg (it must turn "
                        "by less than 360 deg)",
                        bm->label, bm->sweep * 180.0 / M_PI);
  bm->knots = malloc((n + p + 1) * sizeof *bm->knots);
  bm->xi = malloc(n * sizeof *bm->xi);
  bm->P0 = malloc(2 * (size_t)n * sizeof *bm->P0);
  if (!bm->knots || !bm->xi || !bm->P0) {
    fz_beam_clear(bm);
    return fz_error_set(err, -1, "out of memory");
  }
  if (bm->graded) {
    if ((rc = knots_graded(bm, breaks, nbreaks, singular, nsingular, err)) <
        0) {
      fz_beam_clear(bm);
      return rc;
    }
    for (i = 0; i < n; ++i)
      bm->xi[i] = fz_bspline_greville(bm->knots, p, i);
  } else {
    knots_uniform(bm);
    for (i = 0; i < n; ++i) /* the paper's equally spaced control points;
                               an arc (no paper model) takes Greville's,
                               which keep its metric even: with these,
                               arc-leaf's k(0) was 2.5 times too high at
                               the paper's 6 control points */
      bm->xi[i] = bm->sweep != 0.0 ? fz_bspline_greville(bm->knots, p, i)
                                   : (double)i / (n - 1);
  }
  if ((rc = reference_points(bm)) < 0) {
    fz_beam_clear(bm);
    return rc == -1 ? fz_error_set(err, -1, "out of memory")
           : rc == -3
               ? fz_error_set(err, -1,
                              "spline %s: a pre-curved beam needs at least 4 "
                              "control points (its end tangents and one "
                              "point between)",
                              bm->label)
               : fz_error_set(err, -1,
                              "spline %s: the arc's interpolation failed",
                              bm->label);
  }

  /* Tabulate the quadrature points of every non-empty span: q points for
   * the whole energy, or, with a separate membrane rule (qm != q), q points
   * for bending and qm for stretching (selective reduced integration, the
   * remedy for membrane locking of coarse thin beams). */
  {
    const int qm =
        disc->membrane_quadrature > 0 && disc->membrane_quadrature != q
            ? disc->membrane_quadrature
            : 0;
    const int nrule = qm ? 2 : 1;
    gsl_integration_glfixed_table *tabm = NULL;
    ng = 0;
    for (k = p; k < n; ++k)
      if (bm->knots[k + 1] > bm->knots[k])
        ng += q + qm;
    bm->ngauss = ng;
    bm->gp = malloc(ng * sizeof *bm->gp);
    bm->gN = malloc((size_t)ng * 2 * (p + 1) * sizeof *bm->gN);
    tab = gsl_integration_glfixed_table_alloc(q);
    if (qm)
      tabm = gsl_integration_glfixed_table_alloc(qm);
    if (!bm->gp || !bm->gN || !tab || (qm && !tabm)) {
      gsl_integration_glfixed_table_free(tab);
      if (tabm)
        gsl_integration_glfixed_table_free(tabm);
      fz_beam_clear(bm);
      return fz_error_set(err, -1, "out of memory");
    }
    ng = 0;
    for (k = p; k < n; ++k) {
      double u0 = bm->knots[k], u1 = bm->knots[k + 1];
      if (!(u1 > u0))
        continue;
      for (int rule = 0; rule < nrule; ++rule) {
        const int nq = rule ? qm : q;
        for (i = 0; i < nq; ++i, ++ng) {
          double u, w, d[3 * (FZ_BSPLINE_MAX_DEGREE + 1)], sig = 0, dsig = 0, t;
          fz_gauss_point *g = &bm->gp[ng];
          gsl_integration_glfixed_point(u0, u1, i, &u, &w, rule ? tabm : tab);
          fz_bspline_basis(bm->knots, p, k, u, 2, d);
          g->first = k - p;
          for (int j = 0; j <= p; ++j) {
            sig += d[j] * bm->xi[k - p + j];
            dsig += d[p + 1 + j] * bm->xi[k - p + j];
            bm->gN[(size_t)ng * 2 * (p + 1) + j] = d[p + 1 + j];
            bm->gN[(size_t)ng * 2 * (p + 1) + p + 1 + j] = d[2 * (p + 1) + j];
          }
          g->J0 = bm->L * dsig;
          g->kappa0 = 0.0;
          if (bm->sweep != 0.0)
            reference_metric(bm, k - p, d, 1, &g->J0, &g->kappa0);
          g->s0 = bm->L * sig;
          g->u = u;
          g->W = w * g->J0;
          g->membrane_only = rule == 1;
          if ((rc = check_thickness(bm, g->s0, err)) < 0 || !(g->J0 > 0.0)) {
            gsl_integration_glfixed_table_free(tab);
            if (tabm)
              gsl_integration_glfixed_table_free(tabm);
            fz_beam_clear(bm);
            return rc < 0 ? rc
                          : fz_error_set(err, -1,
                                         "spline %s: degenerate reference "
                                         "parametrisation",
                                         bm->label);
          }
          t = fz_beam_thickness(bm, g->s0);
          /* With a membrane rule, each point carries one of the terms. */
          g->EA = (qm && rule == 0) ? 0.0 : E * depth * t;
          g->EI = rule == 1 ? 0.0 : fz_beam_bending_stiffness(bm, g->s0);
        }
      }
    }
    if (tabm)
      gsl_integration_glfixed_table_free(tabm);
  }
  gsl_integration_glfixed_table_free(tab);
  if (build_samples(bm) < 0) {
    fz_beam_clear(bm);
    return fz_error_set(err, -1, "out of memory");
  }
  return 0;
}

/* Strain-space variables y = (p', p'') at Gauss point g (sums in
 * registers: this is the start of every residual and Hessian). */
static inline void strain_vars(const fz_beam *bm, int g, const double *P,
                               double y[4]) {
  const int p = bm->p, f = bm->gp[g].first;
  const double *N1 = bm->gN + (size_t)g * 2 * (p + 1), *N2 = N1 + p + 1;
  const double *Q = P + 2 * f;
  double y0 = 0.0, y1 = 0.0, y2 = 0.0, y3 = 0.0;
  for (int j = 0; j <= p; ++j) {
    y0 += N1[j] * Q[2 * j];
    y1 += N1[j] * Q[2 * j + 1];
    y2 += N2[j] * Q[2 * j];
    y3 += N2[j] * Q[2 * j + 1];
  }
  y[0] = y0;
  y[1] = y1;
  y[2] = y2;
  y[3] = y3;
}

/* The strain-space variables of P and of a direction V at once (the basis
 * values are loaded once). */
static inline void strain_vars2(const fz_beam *bm, int g, const double *P,
                                const double *V, double y[4], double yd[4]) {
  const int p = bm->p, f = bm->gp[g].first;
  const double *N1 = bm->gN + (size_t)g * 2 * (p + 1), *N2 = N1 + p + 1;
  const double *Q = P + 2 * f, *D = V + 2 * f;
  double y0 = 0.0, y1 = 0.0, y2 = 0.0, y3 = 0.0;
  double z0 = 0.0, z1 = 0.0, z2 = 0.0, z3 = 0.0;
  for (int j = 0; j <= p; ++j) {
    const double n1 = N1[j], n2 = N2[j];
    y0 += n1 * Q[2 * j];
    y1 += n1 * Q[2 * j + 1];
    y2 += n2 * Q[2 * j];
    y3 += n2 * Q[2 * j + 1];
    z0 += n1 * D[2 * j];
    z1 += n1 * D[2 * j + 1];
    z2 += n2 * D[2 * j];
    z3 += n2 * D[2 * j + 1];
  }
  y[0] = y0;
  y[1] = y1;
  y[2] = y2;
  y[3] = y3;
  yd[0] = z0;
  yd[1] = z1;
  yd[2] = z2;
  yd[3] = z3;
}

/* Gauss points are taken a span at a time (at most SPAN_CHUNK together):
 * the points of a span touch the same control points, so their
 * contributions are summed in registers and added to the gradient and the
 * Hessian once per span, not once per point (the read-modify-write chains
 * through memory were the cost). */
#define SPAN_CHUNK 8

/* The points g0 .. g1-1 of one span: g1. */
static int span_end(const fz_beam *bm, int g0) {
  int g1 = g0 + 1;
  while (g1 < bm->ngauss && g1 - g0 < SPAN_CHUNK &&
         bm->gp[g1].first == bm->gp[g0].first)
    ++g1;
  return g1;
}

/* Add sum_t B_t^T G_t (G_t = W gr at point t of the span) to gout: point by
 * point, the basis values in order (contiguous: the inner loop
 * vectorises). */
static void gradient_flush(const fz_beam *bm, int g0, int n,
                           const double (*G)[4], double *gout) {
  const int p = bm->p;
  double *out = gout + 2 * bm->gp[g0].first;
  double sx[FZ_BSPLINE_MAX_DEGREE + 1] = {0},
                                    sy[FZ_BSPLINE_MAX_DEGREE + 1] = {0};
  for (int t = 0; t < n; ++t) {
    const double *N1 = bm->gN + (size_t)(g0 + t) * 2 * (p + 1),
                 *N2 = N1 + p + 1;
    const double a = G[t][0], b = G[t][1], c = G[t][2], d = G[t][3];
    for (int j = 0; j <= p; ++j) {
      sx[j] += N1[j] * a + N2[j] * c;
      sy[j] += N1[j] * b + N2[j] * d;
    }
  }
  for (int j = 0; j <= p; ++j) {
    out[2 * j] += sx[j];
    out[2 * j + 1] += sy[j];
  }
}

double fz_beam_energy(const fz_beam *bm, const double *P) {
  double U = 0.0;
  for (int g = 0; g < bm->ngauss; ++g) {
    double y[4];
    const fz_gauss_point *gp = &bm->gp[g];
    strain_vars(bm, g, P, y);
    U += gp->W *
         fz_strain_density(y, gp->J0, gp->EA, gp->EI, gp->kappa0, NULL, NULL);
  }
  return U;
}

void fz_beam_gradient_add(const fz_beam *bm, const double *P, double *gout) {
  for (int g0 = 0; g0 < bm->ngauss;) {
    const int g1 = span_end(bm, g0);
    double G[SPAN_CHUNK][4];
    for (int g = g0; g < g1; ++g) {
      const fz_gauss_point *gp = &bm->gp[g];
      double y[4], gr[4];
      strain_vars(bm, g, P, y);
      fz_strain_density(y, gp->J0, gp->EA, gp->EI, gp->kappa0, gr, NULL);
      for (int r = 0; r < 4; ++r)
        G[g - g0][r] = gp->W * gr[r];
    }
    gradient_flush(bm, g0, g1 - g0, (const double(*)[4])G, gout);
    g0 = g1;
  }
}

void fz_beam_directional_add(const fz_beam *bm, const double *P,
                             const double *V, double *d1, double *d2) {
  for (int g0 = 0; g0 < bm->ngauss;) {
    const int g1 = span_end(bm, g0);
    double G1[SPAN_CHUNK][4], G2[SPAN_CHUNK][4];
    for (int g = g0; g < g1; ++g) {
      const fz_gauss_point *gp = &bm->gp[g];
      double y[4], yd[4], a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
      strain_vars2(bm, g, P, V, y, yd);
      if (d2) {
        fz_strain_density_dir(y, yd, gp->J0, gp->EA, gp->EI, gp->kappa0,
                              d1 ? a : NULL, b);
      } else {
        fz_strain_density_hvp(y, yd, gp->J0, gp->EA, gp->EI, gp->kappa0, a);
      }
      for (int r = 0; r < 4; ++r)
        G1[g - g0][r] = gp->W * a[r];
      if (d2)
        for (int r = 0; r < 4; ++r)
          G2[g - g0][r] = gp->W * b[r];
    }
    if (d1)
      gradient_flush(bm, g0, g1 - g0, (const double(*)[4])G1, d1);
    if (d2)
      gradient_flush(bm, g0, g1 - g0, (const double(*)[4])G2, d2);
    g0 = g1;
  }
}

void fz_beam_hessian_add(const fz_beam *bm, const double *P,
                         const fz_mat_ref *H, size_t off, double *gout) {
  const int p = bm->p;
  for (int g0 = 0; g0 < bm->ngauss;) {
    const int g1 = span_end(bm, g0), n = g1 - g0;
    /* Block (k, l) of B^T H B: coordinate a of point k enters y through
     * y_a = p'_a (N1) and y_{2+a} = p''_a (N2) only, so entry (a, c) is
     * u_k^T H_ac u_l with u = (N1, N2) and H_ac the 2 x 2 part of H on
     * rows (a, 2+a) and columns (c, 2+c). H_ac u_l first, once per l and
     * point; symmetric: the upper blocks are computed and mirrored. */
    double G[SPAN_CHUNK][4], v[SPAN_CHUNK][FZ_BSPLINE_MAX_DEGREE + 1][8];
    /* Where the span's rows and columns go (the matrix's index maps, once
     * per span). */
    size_t ri[2 * (FZ_BSPLINE_MAX_DEGREE + 1)],
        ci[2 * (FZ_BSPLINE_MAX_DEGREE + 1)];
    double *const A = H->a;
    for (int r = 0; r < 2 * (p + 1); ++r) {
      const size_t dof = off + 2 * (size_t)bm->gp[g0].first + (size_t)r;
      ri[r] = H->row[dof];
      ci[r] = H->col[dof];
    }
    for (int t = 0; t < n; ++t) {
      const fz_gauss_point *gp = &bm->gp[g0 + t];
      const double *N1 = bm->gN + (size_t)(g0 + t) * 2 * (p + 1),
                   *N2 = N1 + p + 1;
      double y[4], gr[4], h[16];
      strain_vars(bm, g0 + t, P, y);
      fz_strain_density(y, gp->J0, gp->EA, gp->EI, gp->kappa0, gr, h);
      for (int r = 0; r < 16; ++r)
        h[r] *= gp->W;
      for (int r = 0; r < 4; ++r)
        G[t][r] = gp->W * gr[r];
      for (int l = 0; l <= p; ++l)
        for (int a = 0; a < 2; ++a)
          for (int c = 0; c < 2; ++c) {
            v[t][l][4 * a + 2 * c] =
                h[4 * a + c] * N1[l] + h[4 * a + 2 + c] * N2[l];
            v[t][l][4 * a + 2 * c + 1] =
                h[4 * (2 + a) + c] * N1[l] + h[4 * (2 + a) + 2 + c] * N2[l];
          }
    }
    if (gout)
      gradient_flush(bm, g0, n, (const double(*)[4])G, gout);
    for (int k = 0; k <= p; ++k)
      for (int l = k; l <= p; ++l) {
        double b00 = 0.0, b01 = 0.0, b10 = 0.0, b11 = 0.0;
        for (int t = 0; t < n; ++t) {
          const double *N1 = bm->gN + (size_t)(g0 + t) * 2 * (p + 1);
          const double u1 = N1[k], u2 = N1[p + 1 + k], *vl = v[t][l];
          b00 += u1 * vl[0] + u2 * vl[1];
          b01 += u1 * vl[2] + u2 * vl[3];
          b10 += u1 * vl[4] + u2 * vl[5];
          b11 += u1 * vl[6] + u2 * vl[7];
        }
        A[ri[2 * k] + ci[2 * l]] += b00;
        A[ri[2 * k] + ci[2 * l + 1]] += b01;
        A[ri[2 * k + 1] + ci[2 * l]] += b10;
        A[ri[2 * k + 1] + ci[2 * l + 1]] += b11;
        if (l != k) {
          A[ri[2 * l] + ci[2 * k]] += b00;
          A[ri[2 * l] + ci[2 * k + 1]] += b10;
          A[ri[2 * l + 1] + ci[2 * k]] += b01;
          A[ri[2 * l + 1] + ci[2 * k + 1]] += b11;
        }
      }
    g0 = g1;
  }
}

void fz_beam_mass(const fz_beam *bm, double density,
                  void (*add)(void *ctx, size_t i, size_t j, double v),
                  void *ctx) {
  const int p = bm->p;
  for (int g = 0; g < bm->ngauss; ++g) {
    const fz_gauss_point *gp = &bm->gp[g];
    const double rhoA = density * bm->depth * fz_beam_thickness(bm, gp->s0);
    if (gp->membrane_only)
      continue; /* the mass is integrated with the full rule */
    double d[FZ_BSPLINE_MAX_DEGREE + 1];
    const int span = gp->first + p;
    fz_bspline_basis(bm->knots, p, span, gp->u, 0, d);
    for (int j = 0; j <= p; ++j)
      for (int k = j; k <= p; ++k) {
        const double v = gp->W * rhoA * d[j] * d[k];
        for (int a = 0; a < 2; ++a)
          add(ctx, 2 * (gp->first + j) + a, 2 * (gp->first + k) + a, v);
      }
  }
}
