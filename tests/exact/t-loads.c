/* Loads on body 2 (issue 14) against exact solutions.
 *
 * The leaf (L = 100 mm, t = 2 mm, E = 20000 MPa, EI = 13333.3 N mm^2,
 * EA = 40000 N) with its rotation prescribed and translation free, under an
 * axial preload P at its tip: a beam-column, whose rotational stiffness at
 * theta = 0 is EI k coth(kL) in tension and EI k cot(kL) in compression,
 * with k^2 = P (1 + P/EA) / EI (the model's curvature is per reference
 * length and its axial strain P/EA stretches the moment arms): exact for
 * this model, not an approximation. In compression with the rotation held
 * it buckles (a sliding clamp) where kL = pi. A moment M on body 2 adds to
 * the drive's torque: T = EI theta / L - M. A small transverse force F with
 * the rotation held at 0 (a guided beam) needs T = -F L / 2 and lifts the
 * tip by F L^3 / (12 EI). Everything goes through the scenario and
 * fz_case_run, as `flexzoo run` does. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

#include "../caserun.h"
#include "../tap.h"

#define DEG (M_PI / 180.0)
#define EI (20000.0 * 8.0 / 12.0)
#define EA (20000.0 * 2.0)
#define L 100.0

static fz_registry *reg;

typedef case_run run;

static void run_yaml(run *r, const char *yaml) {
  case_run_yaml(r, reg, "t-loads.yaml", yaml);
}

static double col(const run *r, size_t i, unsigned q, int k) {
  return case_run_slot(r, i, q)[k];
}

/* The leaf, converged, 0 to 2 deg, with loads (YAML flow sequence). */
static void leaf(run *r, const char *loads, const char *quantities) {
  char yaml[1024];
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n"
           "defaults:\n" PAPER_MODEL_KEY ""
           "  discretization: {control_points: 16, degree: 5, quadrature: 4, "
           "knots: graded}\n"
           "  drive: {from: 0, to: 2}\n"
           "  solver: {tolerance: 1e-12}\n"
           "  output: {every: 1, quantities: [%s]}\n"
           "cases:\n"
           "  - name: leaf\n"
           "    hinge: {plugin: leaf}\n"
           "    loads: %s\n",
           quantities, loads);
  run_yaml(r, yaml);
}

/* Rotational stiffness of the extensible beam-column, P > 0 tension. */
static double beam_column(double P) {
  const double k = sqrt(fabs(P) * (1.0 + P / EA) / EI);
  return P > 0 ? EI * k / tanh(k * L) : EI * k / tan(k * L);
}

static void preload(void) {
  static const double P[] = {1.0, 5.0, -1.0, -5.0, -10.0};
  for (size_t i = 0; i < sizeof P / sizeof P[0]; ++i) {
    char loads[128], what[160];
    run r;
    snprintf(loads, sizeof loads, "[{force: [%g, 0]}]", P[i]);
    leaf(&r, loads, "torque, stiffness");
    snprintf(what, sizeof what,
             "leaf under an axial %s of %g N: stiffness at 0 deg is the "
             "beam-column's EI k %s(kL)",
             P[i] > 0 ? "tension" : "compression", fabs(P[i]),
             P[i] > 0 ? "coth" : "cot");
    tap_rel(r.ok ? col(&r, 0, FZ_Q_STIFFNESS, 0) : NAN, beam_column(P[i]), 1e-9,
            what);
    if (!r.ok)
      tap_diag("%s", r.err.msg);
    case_run_free(&r);
  }
  {
    run a, b;
    leaf(&a, "[{force: [2, 0]}]", "torque, stiffness");
    leaf(&b, "[{force: [-2, 0]}]", "torque, stiffness");
    tap_ok(a.ok && b.ok && col(&a, 0, FZ_Q_STIFFNESS, 0) > EI / L &&
               col(&b, 0, FZ_Q_STIFFNESS, 0) < EI / L,
           "tension stiffens the leaf's rotation, compression softens it "
           "(%.9g, %.9g against %.9g N mm/rad)",
           a.ok ? col(&a, 0, FZ_Q_STIFFNESS, 0) : NAN,
           b.ok ? col(&b, 0, FZ_Q_STIFFNESS, 0) : NAN, EI / L);
    case_run_free(&a);
    case_run_free(&b);
  }
}

static void buckling(void) {
  /* Sliding clamp: P (1 - P/EA) = pi^2 EI / L^2 in compression. */
  const double Pe = M_PI * M_PI * EI / (L * L);
  const double Pc = 0.5 * EA * (1.0 - sqrt(1.0 - 4.0 * Pe / EA));
  const char *at;
  double lf = NAN;
  run r;
  leaf(&r, "[{force: [-20, 0]}]", "torque");
  at = strstr(r.err.msg, "load factor ");
  if (at)
    lf = strtod(at + strlen("load factor "), NULL);
  tap_ok(!r.ok && strstr(r.err.msg, "buckle") != NULL,
         "a 20 N axial compression buckles the leaf before the drive "
         "starts: an error");
  tap_diag("%s", r.err.msg);
  tap_rel(lf * 20.0, Pc, 1e-8,
          "the critical load it names is the sliding clamp's pi^2 EI/L^2 "
          "(extensible)");
  case_run_free(&r);
}

static void moment(void) {
  run r;
  double worst = 0.0;
  leaf(&r, "[{moment: 50}]", "torque");
  for (size_t i = 0; r.ok && i < r.res.nsamples; ++i) {
    const double th = r.res.samples[i].theta_deg * DEG;
    worst =
        fmax(worst, fabs(col(&r, i, FZ_Q_TORQUE, 0) - (EI * th / L - 50.0)));
  }
  tap_ok(r.ok && r.res.nsamples == 3 && worst <= 1e-9 * 50.0,
         "a moment of 50 N mm on body 2: T = EI theta / L - 50 at 0, 1, 2 deg "
         "(worst %.2e N mm)",
         worst);
  case_run_free(&r);
}

static void guided(void) {
  const double F = 1e-3;
  run r;
  leaf(&r, "[{force: [0, 0.001]}]", "torque, reference_point");
  tap_rel(r.ok ? col(&r, 0, FZ_Q_TORQUE, 0) : NAN, -F * L / 2.0, 1e-6,
          "a small transverse force with the rotation held: T = -F L / 2 "
          "(a guided beam; nonlinear terms below 1e-6)");
  tap_rel(r.ok ? col(&r, 0, FZ_Q_REFERENCE_POINT, 1) : NAN,
          F * L * L * L / (12.0 * EI), 1e-6,
          "and the tip rises by F L^3 / (12 EI)");
  case_run_free(&r);
  {
    /* The same force 10 mm beyond the tip is the force at the tip and a
     * moment F * 10 at 0 deg. */
    run a, b;
    leaf(&a, "[{force: [0, 0.5], at: [160, 0]}]", "torque");
    leaf(&b, "[{force: [0, 0.5]}, {moment: 5}]", "torque");
    tap_rel(a.ok ? col(&a, 0, FZ_Q_TORQUE, 0) : NAN,
            b.ok ? col(&b, 0, FZ_Q_TORQUE, 0) : NAN, 1e-12,
            "a force at [160, 0] acts as the force at the tip (150, 0) plus "
            "its moment, at 0 deg");
    case_run_free(&a);
    case_run_free(&b);
  }
}

#define FOLLOWER_YAML                                                          \
  "flexzoo: 1\n"                                                               \
  "defaults:\n" PAPER_MODEL_KEY ""                                                                \
  "  discretization: {control_points: 16, degree: 5, "                         \
  "quadrature: 4, knots: graded}\n"                                            \
  "  drive: {from: %.17g, to: %.17g}\n"                                        \
  "  solver: {tolerance: 1e-13}\n"                                             \
  "  output: {every: %.17g, quantities: [torque, "                             \
  "stiffness]}\n"                                                              \
  "cases:\n"                                                                   \
  "  - name: leaf\n"                                                           \
  "    hinge: {plugin: leaf}\n"                                                \
  "    loads: [{force: [3, 1], frame: body}]\n"

/* A follower's tangent is not symmetric: the path derivative of the torque
 * (from the factored KKT matrix) must still be the torque's derivative. */
static void follower(void) {
  run a, p, m;
  const double h = 1e-4;
  char yaml[1024];
  snprintf(yaml, sizeof yaml, FOLLOWER_YAML, 0.0, 20.0, 20.0);
  run_yaml(&a, yaml);
  snprintf(yaml, sizeof yaml, FOLLOWER_YAML, 0.0, 20.0 + h, 20.0 + h);
  run_yaml(&p, yaml);
  snprintf(yaml, sizeof yaml, FOLLOWER_YAML, 0.0, 20.0 - h, 20.0 - h);
  run_yaml(&m, yaml);
  if (a.ok && p.ok && m.ok) {
    const double k = col(&a, 1, FZ_Q_STIFFNESS, 0);
    const double fd =
        (col(&p, 1, FZ_Q_TORQUE, 0) - col(&m, 1, FZ_Q_TORQUE, 0)) /
        (2.0 * h * DEG);
    tap_rel(k, fd, 1e-6,
            "a follower force [3, 1] N: dT/dtheta at 20 deg from the tangent "
            "equals the central difference of the torque");
  } else {
    tap_ok(0, "follower runs: %s %s %s", a.err.msg, p.err.msg, m.err.msg);
  }
  case_run_free(&a);
  case_run_free(&p);
  case_run_free(&m);
  {
    /* Dead and follower loads differ once body 2 turns. */
    run d, f;
    leaf(&d, "[{force: [3, 1]}]", "torque");
    leaf(&f, "[{force: [3, 1], frame: body}]", "torque");
    tap_ok(d.ok && f.ok &&
               fabs(col(&d, 0, FZ_Q_TORQUE, 0) - col(&f, 0, FZ_Q_TORQUE, 0)) <=
                   1e-12 * fabs(col(&d, 0, FZ_Q_TORQUE, 0)) &&
               fabs(col(&d, 2, FZ_Q_TORQUE, 0) - col(&f, 2, FZ_Q_TORQUE, 0)) >
                   1e-6 * fabs(col(&d, 2, FZ_Q_TORQUE, 0)),
           "dead and follower forces agree at 0 deg and differ at 2 deg");
    case_run_free(&d);
    case_run_free(&f);
  }
}

/* The guided beam-column: with the rotation held, the tip's lateral
 * stiffness under an axial force P (tension > 0) is (P/L) u / (u - tanh u),
 * or (|P|/L) u / (tan u - u) in compression, u = kL/2 with k as above, over
 * 1 + P/EA: the support stiffness's kyy; and the lateral natural frequency of a
 * heavy body 2 moves with its square root. */
static double guided_lateral(double P) {
  /* The stretch 1 + P/EA lengthens the moment arms (k) and the deflection
   * (w' = (1 + eps) theta): the classical value over 1 + P/EA. */
  const double u = 0.5 * L * sqrt(fabs(P) * (1.0 + P / EA) / EI);
  return (P > 0 ? P / L * u / (u - tanh(u)) : -P / L * u / (tan(u) - u)) /
         (1.0 + P / EA);
}

#define PRELOAD_YAML                                                           \
  "flexzoo: 1\n" PAPER_DEFAULTS ""                                                               \
  "cases:\n"                                                                   \
  "  - name: leaf\n"                                                           \
  "    hinge: {plugin: leaf}\n"                                                \
  "    discretization: {control_points: 16, degree: 5, "                       \
  "quadrature: 4, knots: graded}\n"                                            \
  "    drive: {from: 0, to: 1}\n"                                              \
  "    solver: {tolerance: 1e-12}\n"                                           \
  "    body2: {mass: 1, inertia: 1}\n"                                         \
  "    output: {every: 1, quantities: [torque, "                               \
  "support_stiffness, frequencies]}\n"                                         \
  "    loads: [%s]\n"

static void preloaded_support(void) {
  static const double P[] = {4.0, -4.0, -10.0};
  run r0;
  double f0 = NAN;
  char yaml[1024];
  snprintf(yaml, sizeof yaml, PRELOAD_YAML, "");
  r0.ok = 0;
  {
    fz_scenario *sc = fz_scenario_parse("p.yaml", yaml, strlen(yaml), NULL);
    memset(&r0, 0, sizeof r0);
    r0.sc = sc;
    r0.ok =
        sc && fz_case_run(&sc->cases[0], reg, "p.yaml", &r0.res, &r0.err) == 0;
    if (r0.ok)
      f0 = col(&r0, 0, FZ_Q_FREQUENCIES, 0);
  }
  for (size_t i = 0; i < sizeof P / sizeof P[0]; ++i) {
    char l[64], what[160];
    run r;
    fz_scenario *sc;
    snprintf(l, sizeof l, "{force: [%g, 0]}", P[i]);
    snprintf(yaml, sizeof yaml, PRELOAD_YAML, l);
    memset(&r, 0, sizeof r);
    sc = fz_scenario_parse("p.yaml", yaml, strlen(yaml), &r.err);
    r.sc = sc;
    r.ok = sc && fz_case_run(&sc->cases[0], reg, "p.yaml", &r.res, &r.err) == 0;
    snprintf(what, sizeof what,
             "axial %g N, rotation held: kyy is the guided beam-column's "
             "lateral stiffness",
             P[i]);
    tap_rel(r.ok ? col(&r, 0, FZ_Q_SUPPORT, 4) : NAN, guided_lateral(P[i]),
            1e-9, what);
    snprintf(what, sizeof what,
             "axial %g N: the lateral frequency of a 1 t body 2 moves as the "
             "square root of kyy",
             P[i]);
    tap_rel(r.ok && r0.ok ? col(&r, 0, FZ_Q_FREQUENCIES, 0) / f0 : NAN,
            sqrt(guided_lateral(P[i]) / (12.0 * EI / (L * L * L))), 1e-6, what);
    if (!r.ok)
      tap_diag("%s", r.err.msg);
    case_run_free(&r);
  }
  case_run_free(&r0);
}

static void errors(void) {
  static const struct {
    const char *loads, *want;
  } bad[] = {
      {"[{force: [1, 0], moment: 2}]", "exactly one of force"},
      {"[{at: [1, 0]}]", "exactly one of force"},
      {"[{force: [1]}]", "pair of numbers"},
      {"[{force: [1, 0], frame: wall}]", "unknown load frame 'wall'"},
      {"[{moment: 1, at: [0, 0]}]", "a moment has no point"},
      {"[{force: [1, 0], torque: 3}]", "unknown key 'torque'"},
      {"{force: [1, 0]}", "loads must be a sequence"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    run r;
    leaf(&r, bad[i].loads, "torque");
    tap_ok(!r.ok && strstr(r.err.msg, bad[i].want) &&
               strncmp(r.err.msg, "t-loads.yaml:11:", 16) == 0,
           "loads: %s is refused at its line: %s", bad[i].loads, r.err.msg);
    case_run_free(&r);
  }
  {
    fz_error err = {0};
    const char *y =
        "flexzoo: 1\ncases:\n  - name: d\n    hinge: {plugin: leaf}\n"
        "    solver: {kind: dynamic}\n"
        "    loads: [{moment: 1}]\n";
    fz_scenario *s = fz_scenario_parse("d.yaml", y, strlen(y), &err);
    tap_ok(!s && strstr(err.msg, "d.yaml:6:12:") &&
               strstr(err.msg, "quasi-static solver"),
           "loads with the dynamic solver are refused: %s", err.msg);
    fz_scenario_free(s);
  }
}

int main(void) {
  if (!(reg = case_run_registry())) {
    tap_plan(tap_count_);
    return tap_done();
  }
  preload();
  buckling();
  moment();
  guided();
  follower();
  preloaded_support();
  errors();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
