/* Load-controlled paths (drive.kind: load, issue 14) against independent
 * solutions.
 *
 * The leaf clamped to body 1, body 2 free, a force at its tip (body 2's
 * reference point) scaled by the load factor: an end-loaded cantilever.
 * The reference is a shooting solution of the same continuum (DESIGN.md 1:
 * axial strain N/EA, curvature per reference length M/EI), integrated with
 * RK4 in the reference arc length: theta' = M/EI, M' = -(r' x F), r' =
 * (1 + N/EA)(cos, sin) theta, N = F . t, with M(L) = 0 found by Newton on
 * M(0) (and, for a follower, on the tip angle the force turns with). The
 * classical elliptic-integral solution (Bisshopp & Drucker 1945,
 * Mattiasson 1981) is the same problem inextensible: the same shooting
 * with EA infinite; its difference from the model is printed and must be of
 * the size the axial strain P/EA explains.
 *
 * Buckling: an axial compressive dead force on the free-ended leaf
 * bifurcates where P (1 - P/EA) = pi^2 EI / (4 L^2) (the extensible
 * cantilever's Euler load); the path must stop there, located and named. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

#include "../caserun.h"
#include "../tap.h"

#define EI (20000.0 * 8.0 / 12.0)
#define EA (20000.0 * 2.0)
#define L 100.0
#define DEG (M_PI / 180.0)

static fz_registry *reg;

/* ------------------------------------------------------------ shooting --- */

typedef struct tip {
  double x, y, theta, M;
} tip;

/* Integrate from s0 = 0 (clamp at (50, 0), tangent +x, moment M0) under the
 * constant end force F; ea: EA, or HUGE_VAL inextensible. */
static tip integrate(double M0, const double F[2], double ea) {
  enum { STEPS = 20000 };
  const double h = L / STEPS;
  double y[4] = {50.0, 0.0, 0.0, M0}; /* x, y, theta, M */
  for (int k = 0; k < STEPS; ++k) {
    double k1[4], k2[4], k3[4], k4[4], t[4];
    double *ks[4] = {k1, k2, k3, k4};
    for (int stage = 0; stage < 4; ++stage) {
      const double *src = y;
      double c = stage == 0 ? 0.0 : stage == 3 ? 1.0 : 0.5;
      for (int i = 0; i < 4; ++i)
        t[i] = stage == 0 ? y[i] : y[i] + c * h * ks[stage - 1][i];
      src = t;
      {
        const double ct = cos(src[2]), st = sin(src[2]);
        const double N = F[0] * ct + F[1] * st;
        const double stretch = 1.0 + (isinf(ea) ? 0.0 : N / ea);
        ks[stage][0] = stretch * ct;
        ks[stage][1] = stretch * st;
        ks[stage][2] = src[3] / EI;
        ks[stage][3] = -(ks[stage][0] * F[1] - ks[stage][1] * F[0]);
      }
    }
    for (int i = 0; i < 4; ++i)
      y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return (tip){y[0], y[1], y[2], y[3]};
}

/* The cantilever under the tip force P F0 (dead), or P R(theta_tip) F0
 * (follower): Newton on M0 (and theta_tip) with difference Jacobians. */
static tip cantilever_at(double P, const double F0[2], int follower, double ea,
                         double *M0_io, double *thL_io) {
  double M0 = *M0_io, thL = *thL_io;
  tip t = {0, 0, 0, 0};
  for (int it = 0; it < 60; ++it) {
    const double c = cos(thL), s = sin(thL);
    double F[2], r[2], J[2][2];
    F[0] = P * (follower ? c * F0[0] - s * F0[1] : F0[0]);
    F[1] = P * (follower ? s * F0[0] + c * F0[1] : F0[1]);
    t = integrate(M0, F, ea);
    r[0] = t.M;
    r[1] = follower ? t.theta - thL : 0.0;
    if (fabs(r[0]) < 1e-13 * P * L && fabs(r[1]) < 1e-14)
      break;
    {
      const double dm = 1e-6 * (fabs(M0) + P * L + 1e-9), dt = 1e-7;
      tip a = integrate(M0 + dm, F, ea);
      J[0][0] = (a.M - t.M) / dm;
      J[1][0] = follower ? (a.theta - t.theta) / dm : 0.0;
      if (follower) {
        const double c2 = cos(thL + dt), s2 = sin(thL + dt);
        double F2[2];
        tip b;
        F2[0] = P * (c2 * F0[0] - s2 * F0[1]);
        F2[1] = P * (s2 * F0[0] + c2 * F0[1]);
        b = integrate(M0, F2, ea);
        J[0][1] = (b.M - t.M) / dt;
        J[1][1] = (b.theta - t.theta) / dt - 1.0;
      } else {
        J[0][1] = 0.0;
        J[1][1] = 1.0;
      }
    }
    {
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      M0 -= (J[1][1] * r[0] - J[0][1] * r[1]) / det;
      thL -= (-J[1][0] * r[0] + J[0][0] * r[1]) / det;
    }
  }
  *M0_io = M0;
  *thL_io = thL;
  return t;
}

/* Continuation in the load from 0, each Newton started from the last
 * solution (from M0 = 0 at PL^2/EI = 10 Newton finds another branch). */
static tip cantilever(double P, const double F0[2], int follower, double ea) {
  enum { STEPS = 40 };
  double M0 = 0.0, thL = 0.0;
  tip t = {0, 0, 0, 0};
  for (int k = 1; k <= STEPS; ++k)
    t = cantilever_at(P * k / STEPS, F0, follower, ea, &M0, &thL);
  return t;
}

/* The shooting itself against the classical values (inextensible
 * elastica, Bisshopp & Drucker; Mattiasson 1981, five decimals):
 * PL^2/EI = 1 and 10, tip deflection y/L and tip angle (rad); the
 * shortening 1 - x/L is printed. */
static void classical(void) {
  static const struct {
    double k, y, th;
  } tab[] = {{1.0, 0.30172, 0.46135}, {10.0, 0.81061, 1.43029}};
  const double F0[2] = {0.0, 1.0};
  for (size_t i = 0; i < sizeof tab / sizeof tab[0]; ++i) {
    const tip t = cantilever(tab[i].k * EI / (L * L), F0, 0, HUGE_VAL);
    const double y = t.y / L, dx = 1.0 - (t.x - 50.0) / L;
    tap_ok(fabs(y - tab[i].y) <= 6e-6 && fabs(t.theta - tab[i].th) <= 6e-6,
           "the reference's inextensible elastica at PL^2/EI = %g is the "
           "classical one: y/L %.6f (%.5f), angle %.6f (%.5f) rad; "
           "1 - x/L %.6f",
           tab[i].k, y, tab[i].y, t.theta, tab[i].th, dx);
  }
}

/* -------------------------------------------------------------- flexzoo --- */

typedef case_run run;

static void run_yaml(run *r, const char *yaml) {
  case_run_yaml(r, reg, "t-loadpath.yaml", yaml);
}

/* PL^2/EI of the rows checked, and the end of the path (10). */
static const double loads[] = {0.2, 1.0, 2.0, 5.0, 10.0};
#define NLOADS (sizeof loads / sizeof loads[0])

static void end_loaded(int follower) {
  const double Pmax = 10.0 * EI / (L * L), F0[2] = {0.0, 1.0};
  char yaml[1024];
  run r;
  double wz = 0.0, wt = 0.0, dz_inext = 0.0;
  int rows = 0;
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n" PAPER_DEFAULTS ""
           "cases:\n"
           "  - name: cantilever\n"
           "    hinge: {plugin: leaf}\n"
           "    discretization: {control_points: 48, degree: 5, quadrature: "
           "4, knots: graded}\n"
           "    drive: {kind: load, from: 0, to: 1}\n"
           "    solver: {tolerance: 1e-12}\n"
           "    output: {every: 0.02, quantities: [reference_point]}\n"
           "    loads: [{force: [0, %.17g], frame: %s}]\n",
           Pmax, follower ? "body" : "fixed");
  run_yaml(&r, yaml);
  for (size_t i = 0; r.ok && i < r.res.nsamples; ++i) {
    const double lf = r.res.samples[i].load_factor;
    for (size_t k = 0; k < NLOADS; ++k)
      if (fabs(lf * 10.0 - loads[k]) < 1e-9) {
        const double P = lf * Pmax;
        const tip ex = cantilever(P, F0, follower, EA);
        const tip in = cantilever(P, F0, follower, HUGE_VAL);
        const double *z = case_run_slot(&r, i, FZ_Q_REFERENCE_POINT);
        const double th = r.res.samples[i].theta_deg * DEG;
        wz = fmax(wz, hypot(z[0] - ex.x, z[1] - ex.y));
        wt = fmax(wt, fabs(th - ex.theta));
        dz_inext = fmax(dz_inext, hypot(z[0] - in.x, z[1] - in.y));
        tap_diag("%s PL^2/EI = %4.1f: tip (%.10f, %.10f) mm, %.9f deg; "
                 "extensible shooting (%.10f, %.10f), %.9f deg; "
                 "inextensible elastica (%.7f, %.7f), %.6f deg",
                 follower ? "follower" : "dead", loads[k], z[0], z[1], th / DEG,
                 ex.x, ex.y, ex.theta / DEG, in.x, in.y, in.theta / DEG);
        ++rows;
      }
  }
  tap_ok(r.ok && rows == (int)NLOADS && wz <= 1e-7 && wt <= 1e-9,
         "%s tip force, PL^2/EI 0.2 .. 10: the tip within %.2e mm and its "
         "angle within %.2e rad of the shooting solution of the same model",
         follower ? "follower" : "dead", wz, wt);
  /* The axial strain P/EA (3.3e-4 at the end) stretches the beam: the
   * inextensible elastica differs by about that times the length. */
  tap_ok(r.ok && dz_inext > 1e-4 && dz_inext <= 2.0 * Pmax / EA * L,
         "%s: the inextensible elastica (the classical solution) differs by "
         "%.3g mm, within the 2 P L / EA = %.3g mm the axial strain explains",
         follower ? "follower" : "dead", dz_inext, 2.0 * Pmax / EA * L);
  tap_ok(r.ok && r.res.stats.ncritical == 0, "%s: no critical point on the way",
         follower ? "follower" : "dead");
  case_run_free(&r);
}

static void buckling(void) {
  const double Pe = M_PI * M_PI * EI / (4.0 * L * L);
  const double Pc = 0.5 * EA * (1.0 - sqrt(1.0 - 4.0 * Pe / EA));
  run r;
  run_yaml(&r, "flexzoo: 1\n" PAPER_DEFAULTS ""
               "cases:\n"
               "  - name: column\n"
               "    hinge: {plugin: leaf}\n"
               "    discretization: {control_points: 16, degree: 5, "
               "quadrature: 4, knots: graded}\n"
               "    drive: {kind: load, from: 0, to: 1}\n"
               "    solver: {tolerance: 1e-12}\n"
               "    output: {every: 0.05, quantities: [reference_point]}\n"
               "    loads: [{force: [-5, 0]}]\n");
  tap_ok(r.ok && r.res.stats.ncritical == 1 &&
             r.res.stats.critical[0].kind == FZ_CRITICAL_BIFURCATION,
         "5 N of axial compression on the free leaf: a bifurcation on the "
         "path");
  tap_rel(r.ok ? 5.0 * r.res.stats.critical[0].parameter : NAN, Pc, 1e-8,
          "located at the cantilever's Euler load pi^2 EI/(4 L^2) "
          "(extensible)");
  tap_ok(r.ok && r.res.nsamples == 14 &&
             r.res.samples[r.res.nsamples - 1].load_factor < Pc / 5.0 &&
             fabs(r.res.samples[r.res.nsamples - 1].theta_deg) < 1e-9,
         "the path stops before it, straight, never on a buckled branch (%zu "
         "rows, 0 to 0.65)",
         r.ok ? r.res.nsamples : 0);
  case_run_free(&r);
}

/* An axial tension: N = P everywhere, so the allowable load factor is
 * sigma_a t depth / P exactly. */
static void allowable(void) {
  run r;
  run_yaml(&r, "flexzoo: 1\n" PAPER_DEFAULTS ""
               "cases:\n"
               "  - name: tension\n"
               "    hinge: {plugin: leaf}\n"
               "    discretization: {control_points: 16, degree: 5, "
               "quadrature: 4, knots: graded}\n"
               "    material: {yield_strength: 100}\n"
               "    drive: {kind: load, from: 0, to: 1}\n"
               "    solver: {tolerance: 1e-12}\n"
               "    output: {every: 0.25, quantities: [stress]}\n"
               "    loads: [{force: [400, 0]}]\n");
  tap_rel(r.ok ? r.res.allowable_load_factor : NAN, 100.0 * 2.0 / 400.0, 1e-9,
          "400 N of tension, yield 100 MPa: allowable load factor 0.5 "
          "(N / A = 200 MPa at 1)");
  tap_rel(r.ok ? case_run_slot(&r, r.res.nsamples - 1, FZ_Q_STRESS)[0] : NAN,
          200.0, 1e-9, "and stress_max 200 MPa at load factor 1");
  case_run_free(&r);
}

/* A limit point: the two-flexure cross under a compressive force and a
 * moment, both growing with the load factor, softens until the path folds
 * (snap-through under load control). The path stops there, says it is a
 * limit point, and the place is sharp: a path that ends just short of it
 * meets nothing, one that goes just beyond stops at the same factor. */
#define SNAP_YAML                                                              \
  "flexzoo: 1\n" PAPER_DEFAULTS ""                                                               \
  "cases:\n"                                                                   \
  "  - name: snap\n"                                                           \
  "    hinge: {plugin: two-flexure-cross}\n"                                   \
  "    discretization: {control_points: 20, degree: 5, quadrature: 4, "        \
  "knots: graded}\n"                                                           \
  "    drive: {kind: load, from: 0, to: %.17g}\n"                              \
  "    solver: {tolerance: 1e-10}\n"                                           \
  "    output: {every: %.17g, quantities: [reference_point]}\n"                \
  "    loads: [{force: [-3, 0]}, {moment: 5}]\n"

static void limit_point(void) {
  char yaml[1024];
  run a, b, c;
  double lc = NAN;
  snprintf(yaml, sizeof yaml, SNAP_YAML, 1.0, 0.01);
  run_yaml(&a, yaml);
  tap_ok(a.ok && a.res.stats.ncritical == 1 &&
             a.res.stats.critical[0].kind == FZ_CRITICAL_LIMIT,
         "the cross under growing compression and moment: a limit point "
         "(load factor %.10g, theta %.6g deg)",
         a.res.stats.critical[0].parameter,
         a.res.stats.critical[0].theta * (180.0 / M_PI));
  if (a.ok && a.res.stats.ncritical)
    lc = a.res.stats.critical[0].parameter;
  snprintf(yaml, sizeof yaml, SNAP_YAML, lc * (1.0 - 1e-6), lc * (1.0 - 1e-6));
  run_yaml(&b, yaml);
  tap_ok(b.ok && b.res.stats.ncritical == 0 && b.res.nsamples == 2,
         "a path ending 1e-6 short of it meets nothing");
  snprintf(yaml, sizeof yaml, SNAP_YAML, lc * (1.0 + 1e-6), lc * (1.0 + 1e-6));
  run_yaml(&c, yaml);
  tap_ok(c.ok && c.res.stats.ncritical == 1 &&
             fabs(c.res.stats.critical[0].parameter - lc) <= 1e-9 * lc,
         "one ending 1e-6 beyond it stops at the same load factor (%.12g)",
         c.ok ? c.res.stats.critical[0].parameter : NAN);
  case_run_free(&a);
  case_run_free(&b);
  case_run_free(&c);
}

/* solver.continuation: arclength carries the snapping cross past both folds
 * of its S-shaped path to load factor 1; the equilibrium it ends on is the
 * one a rotation-driven path under the same (full) loads finds where its
 * torque vanishes. The buckling column goes on straight past its
 * bifurcation, reported, on its own branch. */
#define SNAP_ARC_YAML                                                          \
  "flexzoo: 1\n" PAPER_DEFAULTS ""                                                               \
  "cases:\n"                                                                   \
  "  - name: snap\n"                                                           \
  "    hinge: {plugin: two-flexure-cross}\n"                                   \
  "    discretization: {control_points: 20, degree: 5, quadrature: 4, "        \
  "knots: graded}\n"                                                           \
  "    drive: {kind: load, from: 0, to: 1}\n"                                  \
  "    solver: {tolerance: 1e-10, continuation: arclength}\n"                  \
  "    output: {every: %.17g, quantities: [reference_point]}\n"                \
  "    loads: [{force: [-3, 0]}, {moment: 5}]\n"

static void arclength(void) {
  char yaml[1024];
  run a, b, r, col;
  double th1 = NAN;
  snprintf(yaml, sizeof yaml, SNAP_ARC_YAML, 0.02);
  run_yaml(&a, yaml);
  snprintf(yaml, sizeof yaml, SNAP_ARC_YAML, 0.005);
  run_yaml(&b, yaml);
  tap_ok(a.ok && a.res.stats.ncritical == 2 &&
             a.res.stats.critical[0].kind == FZ_CRITICAL_LIMIT &&
             a.res.stats.critical[1].kind == FZ_CRITICAL_LIMIT &&
             a.res.stats.critical[1].parameter <
                 a.res.stats.critical[0].parameter &&
             a.res.nsamples > 0 &&
             a.res.samples[a.res.nsamples - 1].load_factor == 1.0,
         "arc length: the snapping cross passes two folds (load factor %.10g "
         "up, %.10g down) and reaches 1",
         a.ok ? a.res.stats.critical[0].parameter : NAN,
         a.ok && a.res.stats.ncritical > 1 ? a.res.stats.critical[1].parameter
                                           : NAN);
  tap_ok(a.ok && b.ok && b.res.stats.ncritical == 2 &&
             fabs(a.res.stats.critical[1].parameter -
                  b.res.stats.critical[1].parameter) <= 1e-9,
         "the fold passed by arc length is located independently of the "
         "output spacing (%.12g, %.12g)",
         a.ok ? a.res.stats.critical[1].parameter : NAN,
         b.ok && b.res.stats.ncritical > 1 ? b.res.stats.critical[1].parameter
                                           : NAN);
  if (a.ok && a.res.nsamples)
    th1 = a.res.samples[a.res.nsamples - 1].theta_deg;
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n" PAPER_DEFAULTS ""
           "cases:\n"
           "  - name: rot\n"
           "    hinge: {plugin: two-flexure-cross}\n"
           "    discretization: {control_points: 20, degree: 5, quadrature: "
           "4, knots: graded}\n"
           "    drive: {from: 0, to: %.17g}\n"
           "    solver: {tolerance: 1e-10}\n"
           "    output: {every: %.17g, quantities: [torque, stiffness]}\n"
           "    loads: [{force: [-3, 0]}, {moment: 5}]\n",
           th1, th1);
  run_yaml(&r, yaml);
  tap_ok(r.ok && r.res.nsamples == 2 &&
             fabs(r.res.samples[1].v[0]) <=
                 1e-6 * fabs(r.res.samples[1].v[1]) * (M_PI / 180.0),
         "the rotation-driven path under the full loads needs no torque at "
         "the %.9g deg the arc length ends at (T = %.3g N mm)",
         th1, r.ok && r.res.nsamples == 2 ? r.res.samples[1].v[0] : NAN);
  run_yaml(&col, "flexzoo: 1\n" PAPER_DEFAULTS ""
                 "cases:\n"
                 "  - name: column\n"
                 "    hinge: {plugin: leaf}\n"
                 "    discretization: {control_points: 16, degree: 5, "
                 "quadrature: 4, knots: graded}\n"
                 "    drive: {kind: load, from: 0, to: 1}\n"
                 "    solver: {tolerance: 1e-12, continuation: arclength}\n"
                 "    output: {every: 0.05, quantities: [reference_point]}\n"
                 "    loads: [{force: [-5, 0]}]\n");
  tap_ok(col.ok && col.res.stats.ncritical == 1 &&
             col.res.stats.critical[0].kind == FZ_CRITICAL_BIFURCATION &&
             col.res.nsamples == 21 &&
             fabs(col.res.samples[20].theta_deg) < 1e-9,
         "arc length: the column's bifurcation is reported and the path stays "
         "on its straight branch to load factor 1 (%zu rows)",
         col.ok ? col.res.nsamples : 0);
  case_run_free(&a);
  case_run_free(&b);
  case_run_free(&r);
  case_run_free(&col);
}

static void refusals(void) {
  static const struct {
    const char *extra, *want;
  } bad[] = {
      {"    drive: {kind: load, to: 1}\n", "has no loads"},
      {"    drive: {kind: load, to: 1}\n    loads: [{moment: 1}]\n"
       "    output: {quantities: [torque]}\n",
       "torque does not exist when drive.kind is load"},
      {"    drive: {kind: load, to: 1}\n    loads: [{moment: 1}]\n"
       "    solver: {kind: dynamic}\n",
       "quasi-static"},
      {"    drive: {kind: spin, to: 1}\n", "unknown drive kind 'spin'"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    char yaml[512];
    fz_error err = {0};
    fz_scenario *s;
    snprintf(yaml, sizeof yaml,
             "flexzoo: 1\n" PAPER_DEFAULTS "cases:\n  - name: c\n    hinge: {plugin: leaf}\n%s",
             bad[i].extra);
    s = fz_scenario_parse("r.yaml", yaml, strlen(yaml), &err);
    tap_ok(!s && strstr(err.msg, bad[i].want) &&
               strncmp(err.msg, "r.yaml:", 7) == 0,
           "refused with FILE:LINE:COL: %s", err.msg);
    fz_scenario_free(s);
  }
  {
    /* Asked for by default, torque and stiffness are left out. */
    fz_error err = {0};
    const char *y =
        "flexzoo: 1\n" PAPER_DEFAULTS "cases:\n  - name: c\n    hinge: {plugin: leaf}\n"
        "    drive: {kind: load, to: 1}\n"
        "    loads: [{moment: 1}]\n";
    fz_scenario *s = fz_scenario_parse("r.yaml", y, strlen(y), &err);
    tap_ok(
        s &&
            !(s->cases[0].output.quantities & (FZ_Q_TORQUE | FZ_Q_STIFFNESS)) &&
            (s->cases[0].output.quantities & FZ_Q_FIXED_CENTRODE),
        "the default quantities on a load path leave torque and stiffness "
        "out (%s)",
        err.msg);
    fz_scenario_free(s);
  }
}

int main(void) {
  if (!(reg = case_run_registry())) {
    tap_plan(tap_count_);
    return tap_done();
  }
  classical();
  end_loaded(0);
  end_loaded(1);
  buckling();
  allowable();
  limit_point();
  arclength();
  refusals();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
