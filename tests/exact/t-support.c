/* The support stiffness (issue 14, DESIGN.md 6.2) against exact and
 * independent answers.
 *
 * - The leaf at 0 deg with its reference point at the tip is a cantilever:
 *   kxx = EA/L, kyy = 12 EI/L^3, kyt = kty = -6 EI/L^2 (a tip lifted with
 *   its rotation held needs a clockwise moment), ktt = 4 EI/L.
 * - With translation free the drive's stiffness is what is left of ktt
 *   once the translation relaxes: dT/dtheta = ktt - k_tx K_xx^-1 k_xt, at
 *   every angle of every seed hinge.
 * - At 45 deg, small dead forces at the reference point (loads, applied and
 *   held while the drive turns) move it by K_xx^-1 dF and change the
 *   drive's torque by k_tx K_xx^-1 dF: central differences of solved
 *   equilibria, every seed hinge. */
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

static fz_registry *reg;

typedef case_run run;

static void run_yaml(run *r, const char *yaml) {
  case_run_yaml(r, reg, "t-support.yaml", yaml);
}

/* The converged settings of share/scenarios/converged.yaml. */
static const struct {
  const char *plugin, *disc;
} hinges[] = {
    {"leaf", "{control_points: 16, degree: 5, quadrature: 4, knots: graded}"},
    {"circular",
     "{control_points: 56, degree: 5, quadrature: 6, knots: graded}"},
    {"elliptical",
     "{control_points: 48, degree: 6, quadrature: 7, knots: graded}"},
    {"solid-cross",
     "{control_points: 41, degree: 5, quadrature: 4, knots: graded}"},
    {"two-flexure-cross",
     "{control_points: 20, degree: 5, quadrature: 4, knots: graded}"},
};
#define NHINGES (sizeof hinges / sizeof hinges[0])

static void hinge_run(run *r, int h, double to, double every,
                      const char *quantities, const char *loads) {
  char yaml[1024];
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n" PAPER_DEFAULTS ""
           "cases:\n"
           "  - name: h\n"
           "    hinge: {plugin: %s}\n"
           "    discretization: %s\n"
           "    drive: {from: 0, to: %.17g}\n"
           "    solver: {tolerance: 1e-12}\n"
           "    output: {every: %.17g, quantities: [%s]}\n"
           "    loads: %s\n",
           hinges[h].plugin, hinges[h].disc, to, every, quantities, loads);
  run_yaml(r, yaml);
}

static void leaf_exact(void) {
  static const double want[9] = {EA / L,
                                 0,
                                 0,
                                 0,
                                 12 * EI / (L * L * L),
                                 -6 * EI / (L * L),
                                 0,
                                 -6 * EI / (L * L),
                                 4 * EI / L};
  static const char *const name[9] = {"kxx", "kxy", "kxt", "kyx", "kyy",
                                      "kyt", "ktx", "kty", "ktt"};
  run r;
  hinge_run(&r, 0, 30, 15, "torque, support_stiffness", "[]");
  for (int k = 0; k < 9; ++k) {
    const double got = r.ok ? case_run_slot(&r, 0, FZ_Q_SUPPORT)[k] : NAN;
    /* Zero entries against the matrix's size. */
    const double err =
        fabs(got - want[k]) / (want[k] != 0 ? fabs(want[k]) : EA / L);
    tap_ok(r.ok && err <= 1e-9,
           "leaf at 0 deg: %s = %.12g (exact %.12g, error %.2e)", name[k], got,
           want[k], err);
  }
  tap_rel(r.ok ? case_run_slot(&r, 0, FZ_Q_SUPPORT)[9] : NAN,
          12 * EI / (L * L * L), 1e-9,
          "leaf at 0 deg: support_min is kyy, the transverse direction");
  tap_ok(r.ok && case_run_slot(&r, 1, FZ_Q_SUPPORT)[0] < 0.3 * EA / L,
         "leaf at 15 deg: its axial support has collapsed (kxx %.4g N/mm from "
         "%.4g)",
         r.ok ? case_run_slot(&r, 1, FZ_Q_SUPPORT)[0] : NAN, EA / L);
  tap_ok(r.ok && r.res.order == 1,
         "support_stiffness with torque alone needs first-order path "
         "derivatives only (order %d)",
         r.res.order);
  case_run_free(&r);
}

/* dT/dtheta = ktt - k_tx K_xx^-1 k_xt at every 15 deg. */
static void consistency(void) {
  for (size_t h = 0; h < NHINGES; ++h) {
    run r;
    double worst = 0.0, top = 0.0;
    hinge_run(&r, (int)h, 90, 15, "stiffness, support_stiffness", "[]");
    for (size_t i = 0; r.ok && i < r.res.nsamples; ++i)
      top = fmax(top, fabs(case_run_slot(&r, i, FZ_Q_STIFFNESS)[0]));
    for (size_t i = 0; r.ok && i < r.res.nsamples; ++i) {
      const double *k = case_run_slot(&r, i, FZ_Q_SUPPORT);
      const double det = k[0] * k[4] - k[1] * k[3];
      /* K_xx^-1 k_xt */
      const double a = (k[4] * k[2] - k[1] * k[5]) / det,
                   b = (-k[3] * k[2] + k[0] * k[5]) / det;
      const double red = k[8] - (k[6] * a + k[7] * b);
      worst = fmax(worst,
                   fabs(red - case_run_slot(&r, i, FZ_Q_STIFFNESS)[0]) / top);
    }
    tap_ok(r.ok && r.res.nsamples == 7 && worst <= 1e-8,
           "%s: ktt - k_tx K_xx^-1 k_xt = dT/dtheta at 0, 15, ..., 90 deg, "
           "worst %.2e (1e-8) of the largest",
           hinges[h].plugin, worst);
    case_run_free(&r);
  }
}

/* Central differences under small forces at the reference point, 45 deg. */
static void differences(void) {
  for (size_t h = 0; h < NHINGES; ++h) {
    run base;
    double dF, worst_z = 0.0, worst_t = 0.0, scale = 0.0, tscale = 0.0;
    const double *K;
    int ok = 1;
    hinge_run(&base, (int)h, 45, 45,
              "torque, reference_point, support_stiffness", "[]");
    if (!base.ok || base.res.nsamples != 2) {
      tap_ok(0, "%s: base run", hinges[h].plugin);
      case_run_free(&base);
      continue;
    }
    K = case_run_slot(&base, 1, FZ_Q_SUPPORT);
    /* A force that moves the point by ~1e-4 mm along the softer axis. */
    dF = 1e-4 * fmin(fabs(K[0]), fabs(K[4]));
    {
      const double det = K[0] * K[4] - K[1] * K[3];
      const double C[2][2] = {{K[4] / det, -K[1] / det},
                              {-K[3] / det, K[0] / det}};
      for (int j = 0; j < 2; ++j) {
        run p, m;
        char lp[96], lm[96];
        double dz[2], dT, want[2], wantT;
        snprintf(lp, sizeof lp, "[{force: [%.17g, %.17g]}]", j ? 0.0 : dF,
                 j ? dF : 0.0);
        snprintf(lm, sizeof lm, "[{force: [%.17g, %.17g]}]", j ? 0.0 : -dF,
                 j ? -dF : 0.0);
        hinge_run(&p, (int)h, 45, 45, "torque, reference_point", lp);
        hinge_run(&m, (int)h, 45, 45, "torque, reference_point", lm);
        if (!p.ok || !m.ok) {
          ok = 0;
          case_run_free(&p);
          case_run_free(&m);
          continue;
        }
        for (int c = 0; c < 2; ++c) {
          dz[c] = (case_run_slot(&p, 1, FZ_Q_REFERENCE_POINT)[c] -
                   case_run_slot(&m, 1, FZ_Q_REFERENCE_POINT)[c]) /
                  (2.0 * dF);
          want[c] = C[c][j];
          scale = fmax(scale, fabs(C[c][j]));
        }
        dT = (case_run_slot(&p, 1, FZ_Q_TORQUE)[0] -
              case_run_slot(&m, 1, FZ_Q_TORQUE)[0]) /
             (2.0 * dF);
        /* The moment the drive adds to hold the rotation. */
        wantT = K[6] * want[0] + K[7] * want[1];
        tscale = fmax(tscale, fabs(wantT));
        for (int c = 0; c < 2; ++c)
          worst_z = fmax(worst_z, fabs(dz[c] - want[c]));
        worst_t = fmax(worst_t, fabs(dT - wantT));
        case_run_free(&p);
        case_run_free(&m);
      }
    }
    tap_ok(ok && worst_z <= 1e-6 * scale,
           "%s at 45 deg: small forces move the reference point by K_xx^-1 dF "
           "(central differences, worst %.2e of %.3g mm/N)",
           hinges[h].plugin, worst_z / scale, scale);
    tap_ok(ok && worst_t <= 1e-6 * fmax(tscale, 1e-12),
           "%s at 45 deg: and change the drive's torque by k_tx K_xx^-1 dF "
           "(worst %.2e of %.3g mm)",
           hinges[h].plugin, worst_t / fmax(tscale, 1e-300), tscale);
    case_run_free(&base);
  }
}

/* A follower makes the support stiffness non-symmetric, and CASE.json
 * says so. */
static void follower(void) {
  run r;
  char *buf = NULL;
  size_t len = 0;
  FILE *f;
  double asym = 0.0;
  hinge_run(&r, 0, 30, 15, "torque, support_stiffness",
            "[{force: [-3, 2], frame: body}]");
  if (r.ok) {
    const double *k = case_run_slot(&r, 2, FZ_Q_SUPPORT);
    asym = fabs(k[2] - k[6]) / fmax(fabs(k[2]), fabs(k[6]));
  }
  tap_ok(r.ok && asym > 1e-3,
         "a follower force: kxt and ktx differ at 30 deg (relative %.3g)",
         asym);
  f = open_memstream(&buf, &len);
  if (f && r.ok) {
    fz_write_json(f, &r.sc->cases[0], &r.res);
    fclose(f);
  }
  tap_ok(buf && strstr(buf, "\"support_stiffness\": {\"symmetric\": false"),
         "CASE.json reports the support stiffness as not symmetric");
  free(buf);
  case_run_free(&r);
}

/* share/scenarios/loaded-cross.yaml runs clean and says what its comments
 * say. */
static void loaded_example(void) {
  char path[4096];
  fz_error err = {0};
  const char *top = getenv("FZ_TOP_SRCDIR");
  fz_scenario *sc;
  fz_run_result res[3];
  int ok = 1;
  snprintf(path, sizeof path, "%s/share/scenarios/loaded-cross.yaml",
           top && *top ? top : ".");
  sc = fz_scenario_load(path, &err);
  memset(res, 0, sizeof res);
  ok = sc && sc->ncases == 3;
  for (int k = 0; ok && k < 3; ++k)
    ok = fz_case_run(&sc->cases[k], reg, path, &res[k], &err) == 0 &&
         res[k].stats.ncritical == 0 && res[k].nsamples == 31;
  tap_ok(ok,
         "loaded-cross.yaml: three cases, 0 to 30 deg, no critical point "
         "(%s)",
         err.msg);
  if (ok) {
    const fz_quantity_info *kq = fz_quantity_by_bit(FZ_Q_STIFFNESS),
                           *sq = fz_quantity_by_bit(FZ_Q_SUPPORT);
    const double k_edge = res[1].samples[30].v[fz_quantity_slot(kq)],
                 k_pivot = res[2].samples[30].v[fz_quantity_slot(kq)],
                 k_free = res[0].samples[30].v[fz_quantity_slot(kq)];
    const double s_edge = res[1].samples[30].v[fz_quantity_slot(sq) + 9],
                 s_pivot = res[2].samples[30].v[fz_quantity_slot(sq) + 9];
    tap_ok(k_edge < 0.0 && k_pivot > k_free,
           "at 30 deg the payload at the edge makes the drive's stiffness "
           "negative (%.4g), at the pivot larger than unloaded (%.4g > %.4g)",
           k_edge, k_pivot, k_free);
    tap_ok(fabs(s_edge - s_pivot) <= 1e-9 * s_edge,
           "with the rotation held the support stiffness does not depend on "
           "where the payload hangs (%.12g, %.12g N/mm)",
           s_edge, s_pivot);
  }
  for (int k = 0; k < 3; ++k)
    fz_run_result_clear(&res[k]);
  fz_scenario_free(sc);
}

int main(void) {
  if (!(reg = case_run_registry())) {
    tap_plan(tap_count_);
    return tap_done();
  }
  leaf_exact();
  consistency();
  differences();
  follower();
  loaded_example();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
