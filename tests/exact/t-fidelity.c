/* The model against the one-piece hinge (issue 19, DESIGN.md 6.5):
 * `model: {notch, junctions, section}`.
 *
 * - The default is `{notch: elasticity, junctions: elastic, section:
 *   auto}`, row for row, and softer than the paper's model (stiffer for
 *   the solid cross: its welded core).
 * - Elastic junctions: every clamped end lengthened by FZ_ROOT_LENGTH t,
 *   so a leaf's stiffness is EI / (L + 2 FZ_ROOT_LENGTH t) exactly (the
 *   pure-moment solution of the longer beam), tending to EI/L as t/L -> 0,
 *   continuous and monotonic in t/L; a notch's ends are thick, so it
 *   hardly changes. A welded crossing's core is continuous in the angle
 *   between the leaves and grows with it.
 * - Against 2-D plane-stress finite elements of leaves built into blocks
 *   of their own material (a stored table: our bench,
 *   tests/bench/fe/hinge2d, CalculiX CPE8, `hinge2d leaf L 1 elastic 6`,
 *   RESULTS.md "Issue 19"): within 1 % for t/L = 0.025 to 0.25, where the
 *   beam model with rigid clamps is 2 % to 18 % too stiff.
 * - Plane strain: E / (1 - nu^2) for E, exactly.
 * - Notch elasticity (fz_notch_factor): over a circular notch its leading
 *   order is the 0.4 t/R of 2-D elasticity, whatever nu; the correction is
 *   continuous and monotonic in t/R; in plane strain it takes
 *   nu / (1 - nu), exactly; a stored table of our plane-stress FE of
 *   notches and a filleted leaf with rigid bodies (`hinge2d ... rigid 4
 *   0.3`, RESULTS.md "Issue 19") is met within 1 % where the beam model
 *   is 1.5 % to 7 % too stiff.
 * - The stress concentration (fz_notch_kt) against the same FE's Kt, the
 *   largest surface stress over 6 M / (d t^2): necks within 0.05 %,
 *   fillets (t/r 0.2 and 1) within 0.1 % and 0.3 %.
 * - section: auto: plane stress at a small depth, plane strain at a large
 *   one, monotonic between, and a stored table of our 3-D FE (`HINGE2D_DEPTH
 *   = b hinge2d ... rigid 1 0.3`, C3D20, the stiffness per unit depth over
 *   the same mesh's plane stress) met within 1 %. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../caserun.h"
#include "../exact.h"
#include "../tap.h"

#define E 20000.0

static fz_registry *reg;
static double nu = 0.3; /* the material's, for run() */
static int quick;       /* run(): to 1 deg at accuracy 1e-9 (k(0) tests) */

/* Solve one case of @p hinge, @p model ("" for none) and section depth
 * @p depth (mm): to 30 deg at accuracy 1e-10, or with `quick` to 1 deg at
 * 1e-9; rows at 0 and at the end. 0 when it solved (free @p r after). */
static int solve(case_run *r, const char *hinge, const char *model,
                 double depth) {
  char yaml[1024];
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n"
           "cases:\n"
           "  - name: f\n"
           "    hinge: %s\n"
           "    material: {E: 20000, nu: %.17g}\n"
           "    section: {depth: %.17g}\n"
           "    discretization: {accuracy: %s}\n"
           "    drive: {from: 0, to: %s}\n"
           "    solver: {tolerance: 1e-12}\n"
           "    output: {every: %s, quantities: [torque, stiffness, "
           "reference_point, stress]}\n"
           "%s%s%s",
           hinge, nu, depth, quick ? "1e-9" : "1e-10", quick ? "1" : "30",
           quick ? "1" : "30", *model ? "    model: " : "", model,
           *model ? "\n" : "");
  case_run_yaml(r, reg, "t-fidelity.yaml", yaml);
  return r->ok && r->res.nsamples == 2 ? 0 : -1;
}

/* k(0) and T(30 deg) (T(1 deg) with `quick`) of @p hinge with the model
 * mapping @p model ("" for none), and body 2's point there. */
static int run(const char *hinge, const char *model, double *k0, double *t30,
               double *z30) {
  case_run r;
  const int rc = solve(&r, hinge, model, 1.0);
  if (rc == 0) {
    *k0 = case_run_slot(&r, 0, FZ_Q_STIFFNESS)[0];
    *t30 = case_run_slot(&r, 1, FZ_Q_TORQUE)[0];
    if (z30)
      memcpy(z30, case_run_slot(&r, 1, FZ_Q_REFERENCE_POINT), 2 * sizeof *z30);
  }
  case_run_free(&r);
  return rc;
}

static void paper_model(void) {
  static const char *hinges[] = {"{plugin: circular}", "{plugin: solid-cross}",
                                 "{plugin: butterfly}"};
  /* The real part is softer (roots, notches) but for the solid cross,
   * whose welded crossing is a stiff core the paper's beams bend through. */
  static const int paper_stiffer[] = {1, 0, 1};
  for (size_t i = 0; i < sizeof hinges / sizeof hinges[0]; ++i) {
    double k1, t1, z1[2], k2, t2, z2[2];
    double kp, tp;
    const int rc =
        run(hinges[i], "", &k1, &t1, z1) |
        run(hinges[i], "{notch: elasticity, junctions: elastic, section: auto}",
            &k2, &t2, z2) |
        run(hinges[i], PAPER_MODEL, &kp, &tp, NULL);
    tap_ok(rc == 0 && k1 == k2 && t1 == t2 && z1[0] == z2[0] &&
               z1[1] == z2[1] && (paper_stiffer[i] ? kp > k1 : kp < k1),
           "%s: the default is the real part's model stated explicitly, to "
           "the bit (k(0) %.10g N mm/rad; the paper's %.10g)",
           hinges[i], k1, kp);
  }
}

static void leaf_junctions(void) {
  static const double tl[] = {0.25, 0.1, 0.05, 0.02, 0.01, 0.001};
  const double L = 20;
  double prev = 0, worst = 0;
  int mono = 1, ok = 1;
  for (size_t i = 0; i < sizeof tl / sizeof tl[0]; ++i) {
    const double t = tl[i] * L, EI = E * t * t * t / 12;
    const double want = EI / (L + 2 * FZ_ROOT_LENGTH * t);
    double k0, t30;
    char hinge[128];
    snprintf(hinge, sizeof hinge,
             "{plugin: leaf, params: {gap: %g, thickness: %.17g}}", L, t);
    if (run(hinge, "{notch: beam, junctions: elastic, section: plane_stress}",
            &k0, &t30, NULL) < 0) {
      ok = 0;
      continue;
    }
    /* Under a pure moment the lengthened beam is exact: k and T/theta. */
    worst = fmax(worst,
                 fmax(fabs(k0 / want - 1), fabs(t30 / (M_PI / 6) / want - 1)));
    if (i > 0 && !(k0 * L / EI > prev))
      mono = 0;
    prev = k0 * L / EI;
  }
  /* (1e-8: at t/L = 0.001 the axial stiffness is 1.2e7 times the
   * bending one) */
  tap_ok(ok && worst < 1e-8,
         "leaf, elastic junctions: k = EI / (L + 2 x %.2f t) at t/L = 0.25 "
         "to 0.001 (k(0) and T/theta at 30 deg) to %.1g",
         FZ_ROOT_LENGTH, worst);
  tap_ok(ok && mono && fabs(prev - 1) < 2.5 * FZ_ROOT_LENGTH * 1e-3,
         "leaf, elastic junctions: k L / EI rises monotonically as t/L falls "
         "and tends to 1 (%.6f at t/L = 0.001)",
         prev);
}

/* The welded core (junctions: elastic) against the angle between the
 * leaves of a joined cross-spring: continuous through weld_core's table
 * points (60, 90, 120 deg) and across its ends; its share of k grows with
 * the angle, as the table's core does; the free cross-spring has none. */
static void weld_core_continuous(void) {
  static const double ang[] = {60, 90, 120};
  double worst = 0, share[3] = {0};
  int ok = 1;
  for (int i = 0; i < 3; ++i) {
    double k[3], kp, kfree, tq;
    for (int j = 0; j < 3; ++j) {
      char hinge[160];
      snprintf(hinge, sizeof hinge,
               "{plugin: cross-spring, params: {gap: 20, thickness: 1, "
               "angle: %.17g, joined: 1}}",
               ang[i] + 0.01 * (j - 1));
      ok &= run(hinge, "{notch: beam, junctions: elastic, section: "
                       "plane_stress}",
                &k[j], &tq, NULL) == 0;
      if (j == 1) {
        char free_[160];
        ok &= run(hinge, PAPER_MODEL, &kp, &tq, NULL) == 0;
        snprintf(free_, sizeof free_,
                 "{plugin: cross-spring, params: {gap: 20, thickness: 1, "
                 "angle: %.17g, joined: 0}}",
                 ang[i]);
        {
          double ke, kr;
          ok &= run(free_, "{notch: beam, junctions: elastic, section: "
                           "plane_stress}",
                    &ke, &tq, NULL) == 0 &&
                run(free_, "{notch: beam, junctions: rigid, section: "
                           "plane_stress}",
                    &kr, &tq, NULL) == 0;
          kfree = ke / kr; /* the roots alone */
        }
        share[i] = k[1] / kp / kfree - 1; /* the core's, roughly */
      }
    }
    /* a step in k at the point: the mean of the neighbours against it
     * (the table's kinks give 1e-5 over 0.01 deg; a step of 2e-4 would
     * show) */
    worst = fmax(worst, fabs(0.5 * (k[0] + k[2]) / k[1] - 1));
  }
  tap_ok(ok && worst < 1e-4 && share[0] > 0 && share[1] > share[0] &&
             share[2] > share[1],
         "joined cross-spring, elastic junctions: k continuous at 60, 90, "
         "120 deg (%.1g); the core stiffens it by about %.1f, %.1f, %.1f %%",
         worst, 100 * share[0], 100 * share[1], 100 * share[2]);
}

/* 2-D plane-stress FE of a leaf (t = 1 mm, depth 1 mm, E = 20000 MPa,
 * nu = 0.3) built into blocks L wide and L high of its material, far faces
 * clamped and driven: `hinge2d leaf L 1 elastic 6` (ccx 2.20, CPE8 with
 * the plane-stress constants), N mm/rad. Extrapolated in the mesh the
 * values are 0.05 % (t/L = 0.025) to 0.4 % (0.25) lower: the corner's
 * singularity converges slowly. */
static void leaf_fe(void) {
  static const struct {
    double L, k_fe;
  } fe[] = {{40, 40.82603588},
            {20, 80.03328971},
            {10, 153.9027344},
            {4, 342.7024464}};
  for (size_t i = 0; i < sizeof fe / sizeof fe[0]; ++i) {
    const double EI = E / 12;
    double k0, t30, kr, tr;
    char hinge[128];
    int rc;
    snprintf(hinge, sizeof hinge,
             "{plugin: leaf, params: {gap: %g, thickness: 1}}", fe[i].L);
    rc = run(hinge, "{notch: beam, junctions: elastic, section: plane_stress}",
             &k0, &t30, NULL) |
         run(hinge, PAPER_MODEL, &kr, &tr, NULL);
    tap_ok(rc == 0 && fabs(k0 / fe[i].k_fe - 1) < 0.01,
           "leaf t/L = %g one piece with its bodies: elastic junctions %.6g "
           "N mm/rad, plane-stress FE %.6g (%+.2f %%); rigid clamps %+.1f %% "
           "(EI/L = %.6g)",
           1 / fe[i].L, k0, fe[i].k_fe, 100 * (k0 / fe[i].k_fe - 1),
           100 * (kr / fe[i].k_fe - 1), EI / fe[i].L);
  }
}

static void notch_junctions(void) {
  double kr, tr, ke, te;
  const int rc = run("{plugin: circular}", PAPER_MODEL, &kr, &tr, NULL) |
                 run("{plugin: circular}",
                     "{notch: beam, junctions: elastic, section: plane_stress}",
                     &ke, &te, NULL);
  /* Its ends are the 102 mm blank, continued by the blank's root (about
   * 1.2 blank heights at t/R = 0.04, blank_root in model.c): little next
   * to the 2 mm neck (compliance 2 x 1.2 x 102 x 12 / 102^3 against the
   * neck's integral, 1.5e-4). */
  tap_ok(rc == 0 && ke < kr && kr / ke - 1 < 3e-4,
         "circular (the paper's): elastic junctions change k(0) by %.1e "
         "(its thick ends)",
         ke / kr - 1);
}

static void plane_strain(void) {
  double k1, t1, k2, t2;
  const int rc = run("{plugin: solid-cross}", PAPER_MODEL, &k1, &t1, NULL) |
                 run("{plugin: solid-cross}",
                     "{notch: beam, junctions: rigid, section: plane_strain}",
                     &k2, &t2, NULL);
  tap_ok(rc == 0 && fabs(k2 / k1 * (1 - 0.3 * 0.3) - 1) < 1e-12 &&
             fabs(t2 / t1 * (1 - 0.3 * 0.3) - 1) < 1e-12,
         "solid-cross: plane strain is E / (1 - nu^2) for E (k(0) %.10g "
         "against %.10g N mm/rad)",
         k2, k1);
}

/* k(0) of a circular notch R = 10 mm with neck t, notch model elasticity
 * (rigid junctions) over the beam model's. */
static double circular_ratio(double t, const char *section) {
  char hinge[128], model[128];
  double kb, ke, tq;
  snprintf(hinge, sizeof hinge,
           "{plugin: circular, params: {gap: 20, tmin: %g}}", t);
  snprintf(model, sizeof model, "{notch: beam, junctions: rigid, section: %s}",
           section);
  if (run(hinge, model, &kb, &tq, NULL) < 0)
    return NAN;
  snprintf(model, sizeof model,
           "{notch: elasticity, junctions: rigid, section: %s}", section);
  if (run(hinge, model, &ke, &tq, NULL) < 0)
    return NAN;
  return ke / kb;
}

static void notch_asymptote(void) {
  /* The leading order: compliance (1 + 0.4 t/R) for any nu (DESIGN.md
   * 6.5; fz_notch_factor's S and K terms over the parabolic neck), the
   * saturation's share of second order in t/R. */
  static const double tr[] = {0.01, 0.004, 0.002};
  double dev[3];
  for (int i = 0; i < 3; ++i) {
    const double r = circular_ratio(10 * tr[i], "plane_stress");
    dev[i] = (1 / r - 1) / (0.4 * tr[i]) - 1;
    tap_ok(isfinite(r) && fabs(dev[i]) < 0.05 &&
               (i == 0 || fabs(dev[i]) < fabs(dev[i - 1])),
           "circular t/R = %g: notch elasticity adds %.5g of compliance, "
           "0.4 t/R to %+.2f %% (tending to it)",
           tr[i], 1 / r - 1, 100 * dev[i]);
  }
  {
    double r3, r45;
    nu = 0.45;
    r45 = circular_ratio(0.04, "plane_stress");
    nu = 0.3;
    r3 = circular_ratio(0.04, "plane_stress");
    tap_ok(fabs((1 / r45 - 1) / (1 / r3 - 1) - 1) < 0.01,
           "circular t/R = 0.004: the correction hardly depends on nu "
           "(%.5g at 0.3, %.5g at 0.45)",
           1 / r3 - 1, 1 / r45 - 1);
  }
}

static void notch_monotonic(void) {
  /* k_elasticity / k_beam falls steadily with t/R: no step larger than the
   * slope predicts, never up (FE: -1.6 % at 0.04 to -13.6 % at 1). */
  double prev = 1, prev_step = 0;
  int ok = 1;
  for (int i = 1; i <= 20; ++i) {
    const double t = 0.5 * i, r = circular_ratio(t, "plane_stress");
    const double step = prev - r;
    if (!(isfinite(r) && step > 0 && (i < 3 || step < 1.5 * prev_step)))
      ok = 0;
    prev_step = step;
    prev = r;
  }
  tap_ok(ok,
         "circular t/R = 0.04 .. 1: the corrected stiffness falls "
         "steadily with t/R (%.4f of the beam model's at 1)",
         prev);
}

static void notch_exact(void) {
  /* The corrected EI is the model's own: under a pure moment its exact
   * solution (the compliance integral of fz_model_spline_EI) holds to the
   * same digits as the beam model's (tests/exact/t-single-beam). */
  const double A[2] = {90.0, 0.0};
  const fz_plugin_entry *pe = fz_registry_find(reg, "circular");
  case_run r;
  double et = NAN, ez = NAN;
  const int saved = quick;
  quick = 0; /* to 30 deg at 1e-10 */
  if (solve(&r, "{plugin: circular, params: {gap: 20, tmin: 2}}",
            "{notch: elasticity, junctions: rigid, section: plane_stress}",
            1.0) == 0 &&
      pe)
    fz_exact_run_errors(&r.res, &r.sc->cases[0], pe->type, A, 20.0, &et, &ez);
  quick = saved;
  tap_ok(et < 1e-9 && ez < 1e-9,
         "circular t/R = 0.2, notch elasticity: torque and body 2's point "
         "at 0 and 30 deg are the exact solution of its own EI (%.1g, %.1g)",
         et, ez);
  case_run_free(&r);
}

static void notch_plane_strain(void) {
  /* Plane strain: E' = E / (1 - nu^2) and nu' = nu / (1 - nu) in the
   * correction, so k equals plane stress at nu' times 1 / (1 - nu^2). */
  double k1, k2, tq;
  const char *hinge = "{plugin: circular, params: {gap: 20, tmin: 4}}";
  int rc =
      run(hinge, "{notch: elasticity, junctions: rigid, section: plane_strain}",
          &k1, &tq, NULL);
  nu = 0.3 / 0.7;
  rc |=
      run(hinge, "{notch: elasticity, junctions: rigid, section: plane_stress}",
          &k2, &tq, NULL);
  nu = 0.3;
  tap_ok(rc == 0 && fabs(k1 * (1 - 0.09) / k2 - 1) < 1e-11,
         "circular t/R = 0.4, plane strain: the correction takes nu / (1 - "
         "nu) (%.3g)",
         k1 * (1 - 0.09) / k2 - 1);
}

/* A stored FE stiffness (N mm/rad) of a hinge. */
typedef struct {
  const char *hinge;
  double k_fe;
} fe_case;

/* Each case in @p model against its FE value within @p tol, the paper's
 * model beside it; @p what names the model in the message. */
static void fe_check(const fe_case *fe, size_t n, const char *model, double tol,
                     const char *what) {
  for (size_t i = 0; i < n; ++i) {
    double kb, ke, tq;
    const int rc = run(fe[i].hinge, PAPER_MODEL, &kb, &tq, NULL) |
                   run(fe[i].hinge, model, &ke, &tq, NULL);
    tap_ok(rc == 0 && fabs(ke / fe[i].k_fe - 1) < tol,
           "%s: %s %.6g N mm/rad, plane-stress FE %.6g (%+.2f %%, within "
           "%g %%); the paper's model %+.2f %%",
           fe[i].hinge, what, ke, fe[i].k_fe, 100 * (ke / fe[i].k_fe - 1),
           100 * tol, 100 * (kb / fe[i].k_fe - 1));
  }
}

/* Plane-stress FE with rigid bodies (`hinge2d KIND ... rigid 4 0.3`:
 * CalculiX CPE8, E = 20000 MPa, nu = 0.3, depth 1 mm; mesh error under
 * 1e-3, 1e-4 below t/rho = 0.4), N mm/rad, and the same geometry in
 * flexzoo. */
static void notch_fe(void) {
  static const fe_case fe[] = {
      {"{plugin: circular, params: {gap: 20, tmin: 0.4}}", 44.79228595},
      {"{plugin: circular, params: {gap: 20, tmin: 2}}", 2427.015614},
      {"{plugin: elliptical, params: {gap: 20, tmin: 0.5, ratio: 2}}",
       108.115541},
      {"{plugin: elliptical, params: {gap: 20, tmin: 2, ratio: 0.5}}",
       1820.591733},
      {"{plugin: filleted-leaf, params: {gap: 20, thickness: 1, fillet: 5}}",
       130.7512938},
      /* (its calibration's quadrature once chased a jump at a cut) */
      {"{plugin: filleted-leaf, params: {gap: 20, thickness: 1, fillet: 2}}",
       93.82571994},
      {"{plugin: parabolic, params: {gap: 10, neck: 1, blank: 11}}",
       796.1353426},
      /* t/rho = 1 (the circle, and an ellipse twice as deep as long) */
      {"{plugin: circular, params: {gap: 20, tmin: 10}}", 139177.0003},
      {"{plugin: elliptical, params: {gap: 20, tmin: 5, ratio: 2}}",
       29182.29831},
      /* a zoo plugin's law, t/rho 0.48 */
      {"{plugin: hyperbolic, params: {gap: 10, neck: 1, blank: 5}}",
       768.1034045},
  };
  fe_check(fe, sizeof fe / sizeof fe[0],
           "{notch: elasticity, junctions: rigid, section: plane_stress}",
           0.003, "notch elasticity");
}

/* One piece with the bodies (`hinge2d KIND ... elastic 4 0.3`, as notch_fe):
 * the notches' bodies blocks of the blank's height a gap long, their own
 * beam bending 2 x 12 W / (E H^3) taken out of the FE's compliance (it is
 * the bodies'); the crosses' bodies blocks a gap wide and twice as high,
 * the strips at +-beta meeting their vertical faces (HINGE2D_ANGLE). None
 * of these is a calibration point: the blank's root comes from 2-D strips
 * (model.c, blank_root), the oblique root was measured at 15, 30, 45 and
 * 60 deg at gap 20, the welded core at 30, 45 and 60 deg at gap 20. */
static void one_piece_fe(void) {
  static const fe_case fe[] = {
      {"{plugin: circular, params: {gap: 20, tmin: 2}}", 2411.311955},
      {"{plugin: circular, params: {gap: 20, tmin: 10}}", 124782.9434},
      {"{plugin: elliptical, params: {gap: 20, tmin: 5, ratio: 2}}",
       28029.48122},
      {"{plugin: filleted-leaf, params: {gap: 20, thickness: 5, fillet: 5}}",
       12491.14317},
      {"{plugin: hyperbolic, params: {gap: 20, neck: 1, blank: 5}}",
       407.4713971},
      {"{plugin: cross-spring, params: {gap: 30, thickness: 1, crossing: "
       "0.5, angle: 75}}",
       87.19916104},
      {"{plugin: cross-spring, params: {gap: 30, thickness: 1, crossing: "
       "0.5, angle: 105}}",
       67.76353121},
      /* Welded crossings (`hinge2d solid-cross G t elastic 2|4|8 0.3`,
       * extrapolated in the mesh: tests/bench/fe/run-fe-zoo.sh); the
       * crossing's core was calibrated at gap 20 (model.c, weld_core). */
      {"{plugin: solid-cross, params: {gap: 50, thickness: 1}}", 192.0250},
      {"{plugin: cross-spring, params: {gap: 30, thickness: 1, crossing: "
       "0.5, angle: 75, joined: 1}}",
       358.9184},
      {"{plugin: cross-spring, params: {gap: 30, thickness: 1, crossing: "
       "0.5, angle: 105, joined: 1}}",
       282.2224},
  };
  fe_check(fe, sizeof fe / sizeof fe[0],
           "{notch: elasticity, junctions: elastic, section: plane_stress}",
           0.01, "one piece, elastic junctions");
}

/* The largest stress over the neck's nominal 6 T / (d t^2) at 1 deg. */
/* The largest stress over the neck's nominal 6 T / (d t^2) at the end. */
static double kt_of(const char *hinge, const char *model, double t) {
  case_run r;
  double kt = NAN;
  if (solve(&r, hinge, model, 1.0) == 0)
    kt = case_run_slot(&r, 1, FZ_Q_STRESS)[0] /
         (6 * fabs(case_run_slot(&r, 1, FZ_Q_TORQUE)[0]) / (t * t));
  case_run_free(&r);
  return kt;
}

static void notch_kt(void) {
  /* hinge2d ... rigid 4 0.3: E du_t/ds at the surface nodes (the same at
   * nu = 0.45 to 1e-4; ellipses of one t/rho agree to 2e-3). */
  static const struct {
    const char *hinge;
    double t, kt_fe, tol_lo, tol_hi;
  } fe[] = {
      {"{plugin: circular, params: {gap: 20, tmin: 0.4}}", 0.4, 1.007973, 5e-4,
       5e-4},
      {"{plugin: circular, params: {gap: 20, tmin: 2}}", 2, 1.039182, 5e-4,
       5e-4},
      {"{plugin: circular, params: {gap: 20, tmin: 10}}", 10, 1.183584, 5e-4,
       5e-4},
      {"{plugin: elliptical, params: {gap: 20, tmin: 1.5, ratio: 2}}", 1.5,
       1.058182, 5e-4, 5e-4},
      /* fillets: their curvature jumps onto the flat (the window) */
      {"{plugin: filleted-leaf, params: {gap: 20, thickness: 1, fillet: 5}}", 1,
       1.031063, 1e-3, 1e-3},
      {"{plugin: filleted-leaf, params: {gap: 20, thickness: 5, fillet: 5}}", 5,
       1.144045, 3e-3, 3e-3},
  };
  for (size_t i = 0; i < sizeof fe / sizeof fe[0]; ++i) {
    const double
        kb = kt_of(fe[i].hinge, PAPER_MODEL, fe[i].t),
        ke = kt_of(
            fe[i].hinge,
            "{notch: elasticity, junctions: rigid, section: plane_stress}",
            fe[i].t),
        rel = ke / fe[i].kt_fe - 1;
    tap_ok(fabs(kb - 1) < 1e-8 && rel >= -fe[i].tol_lo && rel <= fe[i].tol_hi,
           "%s: stress over 6M/(d t^2) %.6f, FE's Kt %.6f (%+.2f %%); the beam "
           "model's %.9f",
           fe[i].hinge, ke, fe[i].kt_fe, 100 * rel, kb);
  }
}

/* k(0) (N mm/rad) of @p hinge at depth @p b (mm) with section @p sec. */
static double k_depth(const char *hinge, double b, const char *sec) {
  char model[128];
  case_run r;
  double k = NAN;
  snprintf(model, sizeof model, "{notch: beam, junctions: rigid, section: %s}",
           sec);
  if (solve(&r, hinge, model, b) == 0)
    k = case_run_slot(&r, 0, FZ_Q_STIFFNESS)[0];
  case_run_free(&r);
  return k;
}

static void section_auto(void) {
  const char *notch = "{plugin: circular, params: {gap: 20, tmin: 1}}";
  static const struct {
    const char *hinge;
    double b, ratio; /* 3-D FE: k(b) / k(plane stress) */
    double tol;
  } fe[] = {
      {"{plugin: circular, params: {gap: 20, tmin: 1}}", 3, 1.0104356, 0.01},
      {"{plugin: circular, params: {gap: 20, tmin: 1}}", 10, 1.0607953, 0.01},
      {"{plugin: circular, params: {gap: 20, tmin: 1}}", 30, 1.0865708, 0.01},
      {"{plugin: circular, params: {gap: 20, tmin: 4}}", 10, 1.0217072, 0.01},
      {"{plugin: elliptical, params: {gap: 20, tmin: 1, ratio: 2}}", 10,
       1.0675425, 0.01},
      {"{plugin: leaf, params: {gap: 20, thickness: 1}}", 10, 1.0333498, 0.01},
      {"{plugin: leaf, params: {gap: 20, thickness: 1}}", 30, 1.0751416, 0.01},
      {"{plugin: two-flexure-cross, params: {gap: 20, thickness: 1}}", 10,
       1.02444, 0.01},
      /* a welded cross: a quarter of an arm, body to crossing (1.5 %) */
      {"{plugin: solid-cross, params: {gap: 20, thickness: 1}}", 10, 1.0635,
       0.02},
      /* curved leaves: sqrt(R t), the wall's bending length (180 deg is
       * a hold-out) */
      {"{plugin: arc-leaf, params: {gap: 20, thickness: 1, sweep: 90}}", 10,
       1.04775, 0.01},
      {"{plugin: arc-leaf, params: {gap: 20, thickness: 1, sweep: 180}}", 10,
       1.05265, 0.01},
  };
  {
    const double r0 = k_depth(notch, 0.01, "auto") /
                      k_depth(notch, 0.01, "plane_stress"),
                 r1 = k_depth(notch, 1e4, "auto") /
                      k_depth(notch, 1e4, "plane_strain");
    tap_ok(fabs(r0 - 1) < 1e-8 && fabs(r1 - 1) < 1e-4,
           "section auto: plane stress at 0.01 mm deep (%.2g), plane strain "
           "at 10 m (%.2g)",
           r0 - 1, r1 - 1);
  }
  {
    double prev = 0;
    int ok = 1;
    for (double b = 0.1; b < 2000; b *= 2) {
      const double r = k_depth(notch, b, "auto") / b;
      if (!(r > prev))
        ok = 0;
      prev = r;
    }
    tap_ok(ok,
           "section auto: k / depth rises monotonically with the depth "
           "(%.6g N mm/rad per mm at 1.6 m)",
           prev);
  }
  for (size_t i = 0; i < sizeof fe / sizeof fe[0]; ++i) {
    const double r = k_depth(fe[i].hinge, fe[i].b, "auto") /
                     k_depth(fe[i].hinge, fe[i].b, "plane_stress");
    tap_ok(fabs(r / fe[i].ratio - 1) < fe[i].tol,
           "%s %g mm deep: auto raises k by %+.2f %%, 3-D FE by %+.2f %% "
           "(within %g %%)",
           fe[i].hinge, fe[i].b, 100 * (r - 1), 100 * (fe[i].ratio - 1),
           100 * fe[i].tol);
  }
}

int main(void) {
  if (!(reg = case_run_registry()))
    return tap_done();
  paper_model();
  leaf_junctions();
  weld_core_continuous();
  leaf_fe();
  notch_junctions();
  plane_strain();
  quick = 1;
  notch_asymptote();
  notch_monotonic();
  notch_plane_strain();
  notch_exact();
  notch_fe();
  one_piece_fe();
  notch_kt();
  section_auto();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
