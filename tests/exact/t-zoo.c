/* The zoo's hinges against published and independent answers (issue 17).
 *
 * - The small-angle stiffness of every multi-leaf pivot against a linear
 *   frame model of the same leaves, solved here and nowhere else: each
 *   leaf an Euler-Bernoulli beam with its axial stiffness, clamped to the
 *   ground and to body 2, body 2 free to translate (its 3x3 stiffness
 *   condensed to the rotation). The engine's linearisation at 0 deg is the
 *   same model, so they agree to round-off.
 * - three-leaf: 3EI/L exactly (each leaf turns about its midpoint, which
 *   needs no force).
 * - cross-spring: Haringx's 8(1 - 3c + 3c^2) EI/L for free leaves crossing
 *   at the fraction c, to within what the leaves' stretching explains (a
 *   few (t/L)^2); its defaults are the two-flexure cross, joined the solid
 *   cross, row for row.
 * - cross-spring: Wittrick's crossing at c = 1/2 - sqrt(5)/6 = 0.1273, where
 *   the crossing point's shift is of third order: over c, the shift of the
 *   body-2 point that starts at the crossing, at 10 deg, is least there.
 * - trapezoid: the instantaneous centre at 0 deg where the leaves' lines
 *   meet (the four-bar's), to within what their stretching gives way: the
 *   frame model with inextensible leaves puts it there.
 * Each published value is met by the frame model with leaves 1e4 times
 * stiffer along their length: the rest of the difference is stretching.
 * - parabolic and hyperbolic notches: the stiffness against the closed-form
 *   compliance integrals of Lobontiu's parabolic and hyperbolic flexure
 *   hinges (Compliant Mechanisms, 2003), which are exact for the beam
 *   model: 12 int dx/(E w t^3); and the exact pure-moment solution at large
 *   angles (tests/exact.h): torque and body 2's point.
 * - circular: Paros and Weisbord's full closed-form formula, and their
 *   simplified one within its first-order error 0.125 t/R.
 * - filleted-leaf: the compliance of the flat plus Paros and Weisbord's
 *   integral of the two quarter-circle fillets (their full circular notch,
 *   cut in half at the neck and moved to the ends), evaluated in the
 *   fillet's angle, where it is smooth; and the exact pure-moment
 *   solution.
 * - arc-leaf: the exact pure-moment solution of a circular arc, in closed
 *   form; butterfly: its stages' closed-form stiffness as the leaves'
 *   stretching vanishes, and a centre that does not move. */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

#include "../caserun.h"
#include "../exact.h"
#include "../tap.h"

#define E 20000.0
#define T 1.0 /* leaf thickness, mm (depth 1 mm) */
#define EI (E * T * T * T / 12.0)
#define EA (E * T)

static fz_registry *reg;

static void run_hinge(case_run *r, const char *hinge, double to, double every,
                      const char *quantities);

/* Linear frame model: leaves from a[k] (ground) to b[k] (body 2), body 2's
 * reference point r; the rotational stiffness with translation free, and
 * (@p ic not NULL) the instantaneous centre of the motion it takes. With
 * ea_scale = 1e4 the leaves are all but inextensible, what the published
 * formulas assume: what is left of the difference is 1e4 times smaller. */
static double ea_scale = 1.0; /* > 1: leaves stiffer along their length */

static double width[8] = {1, 1, 1, 1, 1, 1, 1, 1}; /* leaf k's, over depth */

static double frame_model(int n, const double (*a)[2], const double (*b)[2],
                          const double r[2], double ic[2]) {
  double K[3][3] = {{0}};
  for (int k = 0; k < n; ++k) {
    const double dx = b[k][0] - a[k][0], dy = b[k][1] - a[k][1];
    const double L = hypot(dx, dy), ex = dx / L, ey = dy / L;
    const double nx = -ey, ny = ex, rx = b[k][0] - r[0], ry = b[k][1] - r[1];
    /* The end's axial, transverse and rotational motion from body 2's
     * (X, Y, theta) about r. */
    const double Tm[3][3] = {{ex, ey, -ex * ry + ey * rx},
                             {nx, ny, -nx * ry + ny * rx},
                             {0, 0, 1}};
    const double w = width[k];
    const double Kl[3][3] = {
        {w * ea_scale * EA / L, 0, 0},
        {0, w * 12 * EI / (L * L * L), -w * 6 * EI / (L * L)},
        {0, -w * 6 * EI / (L * L), w * 4 * EI / L}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q)
            K[i][j] += Tm[p][i] * Kl[p][q] * Tm[q][j];
  }
  {
    const double det = K[0][0] * K[1][1] - K[0][1] * K[1][0];
    const double x0 = (K[1][1] * K[0][2] - K[0][1] * K[1][2]) / det,
                 x1 = (-K[1][0] * K[0][2] + K[0][0] * K[1][2]) / det;
    /* Turning by 1 rad moves r by (-x0, -x1): the point at rest is r +
     * (x1, -x0). */
    if (ic) {
      ic[0] = r[0] + x1;
      ic[1] = r[1] - x0;
    }
    return K[2][2] - K[2][0] * x0 - K[2][1] * x1;
  }
}

static double frame_stiffness(int n, const double (*a)[2],
                              const double (*b)[2], const double r[2]) {
  return frame_model(n, a, b, r, NULL);
}

/* The instantaneous centre at 0 deg, c1 of the first row. */
static void centre0(const char *hinge, double c1[2]) {
  case_run r;
  c1[0] = c1[1] = NAN;
  run_hinge(&r, hinge, 1, 1, "fixed_centrode");
  if (r.ok && r.res.nsamples) {
    c1[0] = case_run_slot(&r, 0, FZ_Q_FIXED_CENTRODE)[0];
    c1[1] = case_run_slot(&r, 0, FZ_Q_FIXED_CENTRODE)[1];
  }
  case_run_free(&r);
}

/* A case of @p hinge (YAML flow mapping) from 0 to @p to deg every @p every. */
static void run_hinge(case_run *r, const char *hinge, double to, double every,
                      const char *quantities) {
  char yaml[1024];
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n" PAPER_DEFAULTS ""
           "cases:\n"
           "  - name: z\n"
           "    hinge: %s\n"
           "    material: {E: 20000, nu: 0.45}\n"
           "    discretization: {control_points: 16, degree: 5, "
           "quadrature: 6, knots: graded}\n"
           "    drive: {from: 0, to: %.17g}\n"
           "    solver: {tolerance: 1e-12}\n"
           "    output: {every: %.17g, quantities: [%s]}\n",
           hinge, to, every, quantities);
  case_run_yaml(r, reg, "t-zoo.yaml", yaml);
}

static double stiffness0(const char *hinge) {
  case_run r;
  double k = NAN;
  run_hinge(&r, hinge, 1, 1, "torque, stiffness");
  if (r.ok && r.res.nsamples)
    k = case_run_slot(&r, 0, FZ_Q_STIFFNESS)[0];
  case_run_free(&r);
  return k;
}

static void three_leaf(void) {
  static const double angles[] = {60, 45, 30};
  for (size_t i = 0; i < sizeof angles / sizeof angles[0]; ++i) {
    const double al = angles[i] * M_PI / 180, phi[3] = {0, al, -al};
    double a[3][2], b[3][2], kf, k;
    const double r[2] = {150, 0};
    char hinge[128];
    for (int j = 0; j < 3; ++j) {
      a[j][0] = 100 - 50 * cos(phi[j]);
      a[j][1] = -50 * sin(phi[j]);
      b[j][0] = 100 + 50 * cos(phi[j]);
      b[j][1] = 50 * sin(phi[j]);
    }
    kf = frame_stiffness(3, a, b, r);
    snprintf(hinge, sizeof hinge, "{plugin: three-leaf, params: {angle: %g}}",
             angles[i]);
    k = stiffness0(hinge);
    tap_ok(fabs(kf / (3 * EI / 100) - 1) < 1e-10 &&
               fabs(k / kf - 1) < 1e-9,
           "three-leaf at +-%g deg: k(0) = %.12g N mm/rad, the frame model's "
           "%.12g = 3EI/L (rel. %.2g)",
           angles[i], k, kf, k / kf - 1);
  }
}

/* The cross-spring's leaves for crossing @p c and angle @p ang, gap 100. */
static double cross_frame(double c, double ang, double *len) {
  const double tb = tan(0.5 * ang * M_PI / 180);
  const double a[2][2] = {{50, -c * 100 * tb}, {50, c * 100 * tb}};
  const double b[2][2] = {{150, (1 - c) * 100 * tb}, {150, -(1 - c) * 100 * tb}};
  const double r[2] = {150, 0};
  *len = 100 / cos(0.5 * ang * M_PI / 180);
  return frame_stiffness(2, a, b, r);
}

static void cross_spring(void) {
  static const double cs[] = {0.5, 0.3, 0.12732200375, 0.05};
  static const double angs[] = {90, 60, 120};
  for (size_t i = 0; i < sizeof cs / sizeof cs[0]; ++i)
    for (size_t j = 0; j < sizeof angs / sizeof angs[0]; ++j) {
      double L, kf = cross_frame(cs[i], angs[j], &L), k, kh;
      char hinge[160];
      snprintf(hinge, sizeof hinge,
               "{plugin: cross-spring, params: {crossing: %.17g, angle: %g}}",
               cs[i], angs[j]);
      double kr;
      k = stiffness0(hinge);
      kh = 8 * (1 - 3 * cs[i] + 3 * cs[i] * cs[i]) * EI / L;
      ea_scale = 1e4;
      kr = cross_frame(cs[i], angs[j], &L);
      ea_scale = 1;
      tap_ok(fabs(k / kf - 1) < 1e-9 &&
                 fabs(kf / kh - 1) <= 5 * (T / L) * (T / L) &&
                 fabs(kr / kh - 1) <= fmax(1e-3 * fabs(kf / kh - 1), 1e-7),
             "cross-spring c = %.4g at %g deg: k(0) = %.10g, the frame "
             "model's %.10g (rel. %.2g); Haringx %.10g, %.2f (t/L)^2 above, "
             "and met to %.1g by inextensible leaves",
             cs[i], angs[j], k, kf, k / kf - 1, kh,
             (kf / kh - 1) / ((T / L) * (T / L)), fabs(kr / kh - 1));
    }
}

/* Every row's torque of two hinges, relative to the largest. */
static void same_rows(const char *h1, const char *h2, const char *what) {
  case_run a, b;
  double worst = 0, big = 0;
  run_hinge(&a, h1, 90, 5, "torque, icr_distance");
  run_hinge(&b, h2, 90, 5, "torque, icr_distance");
  if (a.ok && b.ok && a.res.nsamples == b.res.nsamples) {
    for (size_t i = 0; i < a.res.nsamples; ++i) {
      const double ta = case_run_slot(&a, i, FZ_Q_TORQUE)[0],
                   tb = case_run_slot(&b, i, FZ_Q_TORQUE)[0];
      big = fmax(big, fabs(tb));
      worst = fmax(worst, fabs(ta - tb));
    }
    worst /= big;
  } else {
    worst = INFINITY;
  }
  tap_ok(worst < 1e-12, "%s: the same torque at all 19 rows to 1e-12 (%.2g)",
         what, worst);
  case_run_free(&a);
  case_run_free(&b);
}

/* The shift at 10 deg of the body-2 point that starts at the crossing of a
 * cross-spring crossing at @p c (90 deg, gap 100): from body 2's reference
 * point and angle. */
static double crossing_shift(double c) {
  case_run r;
  double s = NAN;
  char hinge[128];
  snprintf(hinge, sizeof hinge,
           "{plugin: cross-spring, params: {crossing: %.17g}}", c);
  run_hinge(&r, hinge, 10, 10, "reference_point");
  if (r.ok && r.res.nsamples == 2) {
    const double *r0 = case_run_slot(&r, 0, FZ_Q_REFERENCE_POINT),
                 *r1 = case_run_slot(&r, 1, FZ_Q_REFERENCE_POINT);
    const double th = 10 * M_PI / 180, cx = 50 + 100 * c;
    const double dx = cx - r0[0], dy = -r0[1];
    const double px = r1[0] + cos(th) * dx - sin(th) * dy,
                 py = r1[1] + sin(th) * dx + cos(th) * dy;
    s = hypot(px - cx, py);
  }
  case_run_free(&r);
  return s;
}

static void wittrick(void) {
  const double want = 0.5 - sqrt(5.0) / 6.0;
  double best = INFINITY, at = NAN, sh[41];
  int kb = -1;
  for (int k = 0; k <= 40; ++k) {
    sh[k] = crossing_shift(0.105 + 0.001 * k);
    if (sh[k] < best) {
      best = sh[k];
      kb = k;
    }
  }
  /* The least shift between the grid points: the vertex of the parabola
   * through the three around the smallest. */
  if (kb > 0 && kb < 40) {
    const double y0 = sh[kb - 1], y1 = sh[kb], y2 = sh[kb + 1];
    at = 0.105 + 0.001 * (kb + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2));
  }
  tap_diag("crossing-point shift at 10 deg: %.4g mm at c = 0.105, %.4g at "
           "0.125, %.4g at 0.145",
           sh[0], sh[20], sh[40]);
  tap_ok(fabs(at - want) < 0.003 && sh[0] > 5 * best && sh[40] > 5 * best,
         "cross-spring: the crossing point's shift at 10 deg is least at c = "
         "%.4f (Wittrick: 1/2 - sqrt(5)/6 = %.4f), %.3g mm there, five times "
         "less 0.02 away",
         at, want, best);
}

/* The trapezoid: its instantaneous centre at 0 deg is where the leaves'
 * lines meet (the four-bar's), to within what their stretching gives way;
 * the frame model's to round-off; its stiffness the frame model's. */
static void trapezoid(void) {
  static const double tops[][2] = {{100, 40}, {100, 70}, {60, 100}};
  for (size_t i = 0; i < sizeof tops / sizeof tops[0]; ++i) {
    const double w1 = tops[i][0], w2 = tops[i][1];
    const double a[2][2] = {{50, -0.5 * w1}, {50, 0.5 * w1}};
    const double b[2][2] = {{150, -0.5 * w2}, {150, 0.5 * w2}};
    const double r[2] = {150, 0}, x4 = 50 + 100 * w1 / (w1 - w2);
    const double L = hypot(100, 0.5 * (w1 - w2));
    double icf[2], icr[2], c1[2], kf, k;
    char hinge[128];
    kf = frame_model(2, a, b, r, icf);
    ea_scale = 1e4;
    frame_model(2, a, b, r, icr);
    ea_scale = 1;
    snprintf(hinge, sizeof hinge,
             "{plugin: trapezoid, params: {base: %g, top: %g}}", w1, w2);
    centre0(hinge, c1);
    k = stiffness0(hinge);
    (void)L;
    tap_ok(hypot(c1[0] - icf[0], c1[1] - icf[1]) < 1e-9 * 100 &&
               fabs(k / kf - 1) < 1e-9 &&
               fabs(icr[0] - x4) <= 1e-3 * fabs(icf[0] - x4) + 1e-9 &&
               fabs(icf[1]) < 1e-9,
           "trapezoid %g/%g: centre at 0 deg (%.9g, %.2g), the frame model's "
           "(%.9g, %.2g); the four-bar's (where the leaves' lines meet) x = "
           "%.6g, %.3g mm away, met to %.1g mm by inextensible leaves; k(0) "
           "= %.8g, the frame's %.8g",
           w1, w2, c1[0], c1[1], icf[0], icf[1], x4, icf[0] - x4,
           fabs(icr[0] - x4), k, kf);
  }
}

/* The cross-spring's and the three-leaf's centre at 0 deg: at the crossing
 * (the leaves' lines meet there), as the frame model says. */
static void crossing_centres(void) {
  static const double cs[] = {0.5, 0.3, 0.1};
  double c1[2];
  for (size_t i = 0; i < sizeof cs / sizeof cs[0]; ++i) {
    const double tb = 1.0, L = 100 * sqrt(2.0);
    const double a[2][2] = {{50, -cs[i] * 100 * tb}, {50, cs[i] * 100 * tb}};
    const double b[2][2] = {{150, (1 - cs[i]) * 100 * tb},
                            {150, -(1 - cs[i]) * 100 * tb}};
    const double r[2] = {150, 0}, xc = 50 + 100 * cs[i];
    double icf[2];
    char hinge[128];
    double icr[2];
    frame_model(2, a, b, r, icf);
    ea_scale = 1e4;
    frame_model(2, a, b, r, icr);
    ea_scale = 1;
    (void)L;
    snprintf(hinge, sizeof hinge,
             "{plugin: cross-spring, params: {crossing: %g}}", cs[i]);
    centre0(hinge, c1);
    tap_ok(hypot(c1[0] - icf[0], c1[1] - icf[1]) < 1e-9 * 100 &&
               fabs(icr[0] - xc) <= 1e-3 * fabs(icf[0] - xc) + 1e-9,
           "cross-spring c = %g: centre at 0 deg x = %.9g, the frame model's "
           "%.9g; the crossing's %g, met to %.1g mm by inextensible leaves",
           cs[i], c1[0], icf[0], xc, fabs(icr[0] - xc));
  }
  centre0("{plugin: three-leaf}", c1);
  tap_ok(hypot(c1[0] - 100, c1[1]) < 1e-9 * 100,
         "three-leaf: centre at 0 deg (%.12g, %.2g), the leaves' crossing "
         "(100, 0)",
         c1[0], c1[1]);
}

/* Lobontiu's closed forms of int_0^L dx / t(x)^3 (mm^-2). */
static double parabolic_integral(double L, double t, double h) {
  const double c = h - t;
  return L * (1 / (4 * t * h * h) + 3 / (8 * t * t * h) +
              3 / (8 * pow(t, 2.5) * sqrt(c)) * atan(sqrt(c / t)));
}

static double hyperbolic_integral(double L, double t, double h) {
  return L / (t * t * h);
}

/* A single-beam hinge of span @p L from 0 to 60 deg at accuracy 1e-10: its
 * stiffness column's largest deviation from @p k (kdev), T/theta at 60 deg
 * (kt), and its torque's and body 2's point's errors against the exact
 * pure-moment solution (et, ez); 0, or -1 if it did not run. */
typedef struct beam_check {
  double kdev, kt, et, ez;
} beam_check;

static int single_beam(const char *plugin, const char *params, double L,
                       double k, beam_check *bc) {
  const fz_plugin_entry *pe = fz_registry_find(reg, plugin);
  const double A[2] = {100 - 0.5 * L, 0};
  char yaml[1024];
  case_run r;
  bc->kdev = 0;
  bc->kt = bc->et = bc->ez = NAN;
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n" PAPER_DEFAULTS ""
           "cases:\n"
           "  - name: n\n"
           "    hinge: {plugin: %s, params: {%s}}\n"
           "    material: {E: 20000, nu: 0.45}\n"
           "    discretization: {accuracy: 1e-10}\n"
           "    drive: {from: 0, to: 60}\n"
           "    solver: {tolerance: 1e-12}\n"
           "    output: {every: 15, quantities: [torque, stiffness, "
           "reference_point]}\n",
           plugin, params);
  case_run_yaml(&r, reg, "t-zoo.yaml", yaml);
  if (!(r.ok && pe && r.res.nsamples == 5)) {
    case_run_free(&r);
    return -1;
  }
  for (size_t j = 0; j < r.res.nsamples; ++j)
    bc->kdev =
        fmax(bc->kdev, fabs(case_run_slot(&r, j, FZ_Q_STIFFNESS)[0] / k - 1));
  bc->kt = case_run_slot(&r, 4, FZ_Q_TORQUE)[0] / (60 * M_PI / 180);
  fz_exact_run_errors(&r.res, &r.sc->cases[0], pe->type, A, L, &bc->et,
                      &bc->ez);
  case_run_free(&r);
  return 0;
}

static void notches(void) {
  static const struct {
    const char *plugin;
    double L, t, h;
  } n[] = {{"parabolic", 100, 2, 20},  {"parabolic", 10, 0.5, 6},
           {"parabolic", 10, 0.3, 10}, {"hyperbolic", 100, 2, 20},
           {"hyperbolic", 10, 0.5, 6}, {"hyperbolic", 10, 0.3, 10}};
  for (size_t i = 0; i < sizeof n / sizeof n[0]; ++i) {
    const int par = strcmp(n[i].plugin, "parabolic") == 0;
    const double k = E /
                     (12 * (par ? parabolic_integral(n[i].L, n[i].t, n[i].h)
                                : hyperbolic_integral(n[i].L, n[i].t, n[i].h)));
    char params[96];
    beam_check bc;
    int rc;
    snprintf(params, sizeof params, "gap: %g, neck: %g, blank: %g", n[i].L,
             n[i].t, n[i].h);
    rc = single_beam(n[i].plugin, params, n[i].L, k, &bc);
    /* (The stiffness of the short notch with 6 mm thick ends is 6e-8 off
     * at 0 deg, its path derivative at the start; the torque is exact.) */
    tap_ok(rc == 0 && bc.kdev < 1e-7 && bc.et < 1e-8 && bc.ez < 1e-8,
           "%s L %g, neck %g, blank %g: stiffness %.10g N mm/rad, Lobontiu's "
           "closed form to %.1g at 0-60 deg; torque and body 2's point the "
           "exact pure-moment solution's to %.1g and %.1g (of L)",
           n[i].plugin, n[i].L, n[i].t, n[i].h, k, bc.kdev, bc.et, bc.ez);
  }
}

/* Paros and Weisbord's int_{-r}^{r} dx / (t + 2r - 2 sqrt(r^2 - x^2))^3,
 * as x = r sin(phi): r cos(phi) / (t + 2r - 2r cos(phi))^3 over
 * [-pi/2, pi/2]. */
static double pw_f(double phi, void *p) {
  const double *rt = p;
  const double d = rt[1] + 2 * rt[0] * (1 - cos(phi));
  return rt[0] * cos(phi) / (d * d * d);
}

static double paros_weisbord(double r, double t) {
  double rt[2] = {r, t}, v = NAN, e;
  gsl_function F = {pw_f, rt};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  if (w)
    gsl_integration_qag(&F, -M_PI / 2, M_PI / 2, 0, 1e-12, 200,
                        GSL_INTEG_GAUSS61, w, &v, &e);
  gsl_integration_workspace_free(w);
  return v;
}

/* An elliptical (a circular: a = b) notch's int_0^L dx / t^3: the cut in
 * its angle, x = a sin(phi), t = tmin + 2b (1 - cos(phi)), up to where it
 * meets the blank H, and the blank's flats beyond. */
static double en_f(double phi, void *p) {
  const double *c = p; /* a, b, tmin */
  const double d = c[2] + 2 * c[1] * (1 - cos(phi));
  return c[0] * cos(phi) / (d * d * d);
}

static double notch_integral(double a, double b, double t, double H,
                             double L) {
  const double cc = 1 - (H - t) / (2 * b);
  const double pe = cc <= 0 ? M_PI / 2 : acos(cc), xe = a * sin(pe);
  double c[3] = {a, b, t}, v = NAN, e;
  gsl_function F = {en_f, c};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  if (w)
    gsl_integration_qag(&F, -pe, pe, 0, 1e-12, 200, GSL_INTEG_GAUSS61, w, &v,
                        &e);
  gsl_integration_workspace_free(w);
  return v + (L - 2 * xe) / (H * H * H);
}

/* circular and elliptical with a notch of their own size in a blank of
 * their own thickness (the defaults are the paper's: tested elsewhere). */
/* Paros and Weisbord's full formula (1965) for a right circular notch of
 * radius R and neck t cut through a blank t + 2R: with beta = t / (2R) and
 * g = 2 beta + beta^2, the angular compliance alpha / M = 3 / (2 E b R^2)
 * (1/g) [(3 + 4 beta + 2 beta^2) / ((1 + beta) g) + 6 (1 + beta) / g^1.5
 * atan(sqrt((2 + beta) / beta))], per unit E b: exact for the beam model
 * (it is the compliance integral in closed form). */
static double pw_full(double R, double t) {
  const double be = t / (2 * R), g = 2 * be + be * be;
  return 1.5 / (R * R) / g *
         ((3 + 4 * be + 2 * be * be) / ((1 + be) * g) +
          6 * (1 + be) / pow(g, 1.5) * atan(sqrt((2 + be) / be)));
}

/* The circular notch against Paros and Weisbord's full formula (with the
 * flats of a blank t + 2R beyond a cut narrower than the gap), to 1e-8:
 * the formula is exact for the beam model. Their simplified stiffness
 * 2 E b t^(5/2) / (9 pi R^(1/2)), for t << R, is low by 0.125 t/R to first
 * order: within 0.13 t/R here. */
static void paros_weisbord_closed(void) {
  static const struct {
    const char *params;
    double L, R, t;
  } n[] = {{"tmin: 2", 100, 50, 2},
           {"tmin: 0.5", 100, 50, 0.5},
           {"radius: 30, blank: 62", 100, 30, 2},
           {"gap: 10, tmin: 0.5", 10, 5, 0.5}};
  for (size_t i = 0; i < sizeof n / sizeof n[0]; ++i) {
    const double R = n[i].R, t = n[i].t, H = t + 2 * R;
    const double k = E / (pw_full(R, t) + 12 * (n[i].L - 2 * R) / (H * H * H));
    const double ks = 2 * E * pow(t, 2.5) / (9 * M_PI * sqrt(R));
    beam_check bc;
    const int rc = single_beam("circular", n[i].params, n[i].L, k, &bc);
    tap_ok(rc == 0 && fabs(bc.kt / k - 1) < 1e-8 && bc.kdev < 1e-7 &&
               (n[i].L > 2 * R || fabs(ks / bc.kt - 1) < 0.13 * t / R),
           "circular {%s}: T/theta at 60 deg %.10g N mm/rad, Paros and "
           "Weisbord's full formula %.10g (rel. %.1g); their simplified "
           "t << R one %.1f %% off (t/R %.3g)",
           n[i].params, bc.kt, k, bc.kt / k - 1, 100 * (ks / bc.kt - 1),
           t / R);
  }
}

static void general_notches(void) {
  static const struct {
    const char *plugin, *params;
    double a, b, t, H;
  } n[] = {{"circular", "radius: 30", 30, 30, 2, 62},
           {"circular", "radius: 30, blank: 20", 30, 30, 2, 20},
           {"circular", "gap: 10, tmin: 0.5, radius: 2, blank: 3", 2, 2, 0.5, 3},
           {"elliptical", "a: 30, ratio: 0.5", 30, 15, 2, 32},
           {"elliptical", "a: 30, ratio: 0.5, blank: 20", 30, 15, 2, 20},
           {"elliptical", "ratio: 0.25, blank: 10", 50, 12.5, 2, 10}};
  for (size_t i = 0; i < sizeof n / sizeof n[0]; ++i) {
    const int small = strstr(n[i].params, "gap: 10") != NULL;
    const double L = small ? 10 : 100;
    const double k = E / (12 * notch_integral(n[i].a, n[i].b, n[i].t, n[i].H, L));
    beam_check bc;
    const int rc = single_beam(n[i].plugin, n[i].params, L, k, &bc);
    tap_ok(rc == 0 && fabs(bc.kt / k - 1) < 1e-8 && bc.et < 1e-8 &&
               bc.ez < 1e-8,
           "%s {%s}: T/theta at 60 deg %.10g N mm/rad, the notch's "
           "compliance integral %.10g (rel. %.1g); torque and body 2's point "
           "the exact solution's to %.1g and %.1g",
           n[i].plugin, n[i].params, bc.kt, k, bc.kt / k - 1, bc.et, bc.ez);
  }
}

static void filleted(void) {
  static const double f[][3] = {{100, 2, 20}, {10, 0.3, 3}, {100, 2, 0}};
  for (size_t i = 0; i < sizeof f / sizeof f[0]; ++i) {
    const double L = f[i][0], t = f[i][1], r = f[i][2];
    const double I =
        (L - 2 * r) / (t * t * t) + (r > 0 ? paros_weisbord(r, t) : 0);
    const double k = E / (12 * I);
    char params[96];
    beam_check bc;
    int rc;
    snprintf(params, sizeof params, "gap: %g, thickness: %g, fillet: %g", L,
             t, r);
    rc = single_beam("filleted-leaf", params, L, k, &bc);
    tap_ok(rc == 0 && fabs(bc.kt / k - 1) < 1e-8 && bc.et < 1e-8 &&
               bc.ez < 1e-8,
           "filleted-leaf L %g, t %g, fillet %g: T/theta at 60 deg %.10g N mm/"
           "rad, the flat's and Paros-Weisbord's %.10g (rel. %.1g); torque "
           "and body 2's point the exact solution's to %.1g and %.1g",
           L, t, r, bc.kt, k, bc.kt / k - 1, bc.et, bc.ez);
  }
}

/* cross-spring with leaves of their own width (ABI 1.2 set_depth_factor):
 * the frame model with the same widths; the stiffness linear in a common
 * width. */
static void widths(void) {
  static const double w[][2] = {{2, 1}, {0.5, 3}, {2, 2}};
  for (size_t i = 0; i < sizeof w / sizeof w[0]; ++i) {
    double L, kf, k;
    char hinge[160];
    width[0] = w[i][0];
    width[1] = w[i][1];
    kf = cross_frame(0.3, 90, &L);
    width[0] = width[1] = 1;
    snprintf(hinge, sizeof hinge,
             "{plugin: cross-spring, params: {crossing: 0.3, width_p: %g, "
             "width_q: %g}}",
             w[i][0], w[i][1]);
    k = stiffness0(hinge);
    tap_ok(fabs(k / kf - 1) < 1e-9,
           "cross-spring c = 0.3, leaves %g and %g times as wide: k(0) = "
           "%.10g, the frame model's %.10g (rel. %.1g)",
           w[i][0], w[i][1], k, kf, k / kf - 1);
  }
}

/* arc-leaf: a circular arc of sweep al under a pure moment keeps a
 * constant curvature, raised by theta / L: phi(s) = psi0 + (al + theta) s/L
 * with psi0 = -al/2 (the chord along +x), so body 2's point, the arc's end,
 * is A + L (e^{i(psi0 + al + theta)} - e^{i psi0}) / (i (al + theta)), and
 * the torque EI theta / L. */
static void arc_leaf(void) {
  static const double sweeps[] = {90, -90, 180, 30};
  for (size_t i = 0; i < sizeof sweeps / sizeof sweeps[0]; ++i) {
    const double al = sweeps[i] * M_PI / 180, gap = 100;
    const double L = gap * 0.5 * al / sin(0.5 * al), psi0 = -0.5 * al;
    char yaml[1024];
    case_run r;
    double ez = NAN, et = NAN;
    snprintf(yaml, sizeof yaml,
             "flexzoo: 1\n" PAPER_DEFAULTS ""
             "cases:\n"
             "  - name: a\n"
             "    hinge: {plugin: arc-leaf, params: {gap: %g, thickness: 1, "
             "sweep: %g}}\n"
             "    material: {E: 20000, nu: 0.45}\n"
             "    discretization: {accuracy: 1e-10}\n"
             "    drive: {from: 0, to: 60}\n"
             "    solver: {tolerance: 1e-12}\n"
             "    output: {every: 15, quantities: [torque, "
             "reference_point]}\n",
             gap, sweeps[i]);
    case_run_yaml(&r, reg, "t-zoo.yaml", yaml);
    if (r.ok && r.res.nsamples == 5) {
      ez = et = 0;
      for (size_t j = 0; j < r.res.nsamples; ++j) {
        const double th = r.res.samples[j].theta_deg * M_PI / 180, k = al + th;
        const double *z = case_run_slot(&r, j, FZ_Q_REFERENCE_POINT);
        const double x = 50 + L * (sin(psi0 + k) - sin(psi0)) / k;
        const double y = -L * (cos(psi0 + k) - cos(psi0)) / k;
        const double tq = EI * th / L;
        ez = fmax(ez, hypot(z[0] - x, z[1] - y));
        et = fmax(et, fabs(case_run_slot(&r, j, FZ_Q_TORQUE)[0] - tq) /
                          (EI * (M_PI / 3) / L));
      }
    }
    tap_ok(r.ok && ez < 1e-8 && et < 1e-9,
           "arc-leaf, sweep %g deg (L %.6g mm): the end point the exact "
           "arc's, phi = phi0 + theta s/L, to %.1g mm and the torque EI "
           "theta/L to %.1g at 0-60 deg",
           sweeps[i], L, ez, et);
    case_run_free(&r);
  }
}

/* butterfly: each stage two leaves on lines through O, inner ends at r
 * from O, k = 2 (4EI/l)(1 + 3r/l + 3(r/l)^2) with inextensible leaves; a
 * wing two stages in series, the pivot two wings in parallel: k. The
 * leaves' stretching is what separates the model from it, O(t/l)^2: the
 * gap must shrink fourfold as t halves. By symmetry about both axes O
 * does not move. */
static void butterfly(void) {
  double dev[2] = {NAN, NAN};
  const double r0 = 10, l = 20, ts[2] = {0.4, 0.2};
  for (int i = 0; i < 2; ++i) {
    const double t = ts[i], ei = E * t * t * t / 12;
    const double rho = r0 / l,
                 k = 2 * (4 * ei / l) * (1 + 3 * rho + 3 * rho * rho);
    char hinge[160];
    case_run r;
    double shift = NAN;
    snprintf(hinge, sizeof hinge,
             "{plugin: butterfly, params: {hub: %g, length: %g, "
             "thickness: %g}}",
             r0, l, t);
    run_hinge(&r, hinge, 20, 5, "torque, stiffness, reference_point");
    if (r.ok && r.res.nsamples == 5) {
      dev[i] = case_run_slot(&r, 0, FZ_Q_STIFFNESS)[0] / k - 1;
      shift = 0;
      for (size_t j = 0; j < r.res.nsamples; ++j) {
        const double *z = case_run_slot(&r, j, FZ_Q_REFERENCE_POINT);
        shift = fmax(shift, hypot(z[0] - 100, z[1]));
      }
    }
    tap_ok(r.ok && fabs(dev[i]) < 10 * (t / l) * (t / l) && shift < 1e-9,
           "butterfly, leaves %g mm thick: k(0) %.1e off the stages' closed "
           "form %.10g N mm/rad (within 10 (t/l)^2); O moves %.1g mm at "
           "0-20 deg",
           t, dev[i], k, shift);
    case_run_free(&r);
  }
  tap_ok(dev[1] != 0 && dev[0] / dev[1] > 3.5 && dev[0] / dev[1] < 4.5,
         "butterfly: the gap to the closed form is the leaves' stretching, "
         "(t/l)^2: it shrinks %.3g-fold as t halves",
         dev[0] / dev[1]);
}

int main(void) {
  if (!(reg = case_run_registry()))
    return tap_done();
  three_leaf();
  cross_spring();
  same_rows("{plugin: cross-spring}", "{plugin: two-flexure-cross}",
            "cross-spring's defaults are the two-flexure cross");
  same_rows("{plugin: cross-spring, params: {joined: 1}}",
            "{plugin: solid-cross}", "cross-spring joined is the solid cross");
  wittrick();
  trapezoid();
  crossing_centres();
  notches();
  filleted();
  general_notches();
  paros_weisbord_closed();
  widths();
  arc_leaf();
  butterfly();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
