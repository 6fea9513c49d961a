/* Will it yield (issue 13): the quantity stress, the allowable rotation and
 * the deformed shape against exact solutions.
 *
 * A single beam under a pure moment has a uniform bending moment T, so
 * kappa(s0) = T / EI(s0), no axial strain, and the largest surface stress
 * is 6 T / (depth t^2) at the thinnest section (DESIGN.md 1); the leaf's
 * centre line is a circular arc of radius L / theta. The cross hinges have
 * no closed form: their stress is compared with a run with twice the
 * control points. Everything goes through the scenario and fz_case_run, as
 * `flexzoo run` does. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>
#include <flexzoo/solver.h>

#include "../caserun.h"
#include "../exact.h"
#include "../tap.h"

#define DEG (M_PI / 180.0)
#define E_MPA 20000.0

static fz_registry *reg;

/* Shape rows, kept. */
typedef struct shapes {
  fz_shape_row *rows;
  size_t n, cap;
} shapes;

static int keep_shape(const fz_shape_row *row, void *ctx) {
  shapes *s = ctx;
  if (s->n == s->cap) {
    size_t cap = s->cap ? 2 * s->cap : 256;
    fz_shape_row *r = realloc(s->rows, cap * sizeof *r);
    if (!r)
      return -1;
    s->rows = r;
    s->cap = cap;
  }
  s->rows[s->n++] = *row;
  return 0;
}

typedef struct run {
  fz_scenario *sc;
  fz_run_result res;
  shapes sh;
  int ok;
} run;

/* One case from YAML text, run through the library as the CLI does. */
static void run_yaml(run *r, const char *yaml) {
  fz_error err = {0};
  memset(r, 0, sizeof *r);
  r->sc = fz_scenario_parse("t-strength.yaml", yaml, strlen(yaml), &err);
  if (!r->sc || r->sc->ncases != 1) {
    tap_diag("scenario: %s", err.msg);
    return;
  }
  {
    /* As the CLI does: build, attach the shape writer, solve. */
    const fz_case *c = &r->sc->cases[0];
    fz_model *m = fz_case_build(c, reg, "t-strength.yaml", &r->res, &err);
    if (m) {
      r->res.shape_fn = keep_shape;
      r->res.shape_ctx = &r->sh;
      r->ok = fz_case_solve(c, m, "t-strength.yaml", &r->res, &err) == 0;
      fz_model_free(m);
    }
  }
  if (!r->ok)
    tap_diag("run: %s", err.msg);
}

static void run_free(run *r) {
  fz_run_result_clear(&r->res);
  fz_scenario_free(r->sc);
  free(r->sh.rows);
}

static const double *stress_of(const run *r, size_t i) {
  return r->res.samples[i].v +
         fz_quantity_slot(fz_quantity_by_bit(FZ_Q_STRESS));
}

static int has_warning(const run *r, const char *kind) {
  for (int k = 0; k < r->res.nwarnings; ++k)
    if (strcmp(r->res.warning_kind[k], kind) == 0)
      return 1;
  return 0;
}

static void list_warnings(const run *r) {
  for (int k = 0; k < r->res.nwarnings; ++k)
    tap_diag("warning %s: %s", r->res.warning_kind[k], r->res.warnings[k]);
}

/* The settings documented as converged (share/scenarios/converged.yaml). */
#define LEAF_CONVERGED                                                         \
  "  discretization: {control_points: 16, degree: 5, quadrature: 4, "          \
  "knots: graded}\n"

/* ---------------------------------------------------------------- leaf --- */

static void leaf_stress(void) {
  run r;
  double worst = 0.0, worst_strain = 0.0, s90 = NAN, e90 = NAN;
  int labels = 1;
  run_yaml(&r, "flexzoo: 1\n"
               "defaults:\n" PAPER_MODEL_KEY "" LEAF_CONVERGED "  solver: {tolerance: 1e-12}\n"
               "  output: {every: 15, quantities: [torque, stress]}\n"
               "cases:\n"
               "  - name: leaf\n"
               "    hinge: {plugin: leaf}\n");
  tap_ok(r.ok && r.res.nsamples == 7, "leaf [torque, stress]: 7 rows");
  tap_ok(r.ok && r.res.order == 0,
         "stress needs no path derivatives: path_derivative_order 0 (got %d)",
         r.res.order);
  for (size_t i = 0; r.ok && i < r.res.nsamples; ++i) {
    const double th = r.res.samples[i].theta_deg * DEG;
    const double *v = stress_of(&r, i);
    const double want = E_MPA * 2.0 * th / (2.0 * 100.0);
    /* Relative to the largest stress of the path, so that 0 deg counts. */
    worst = fmax(worst, fabs(v[0] - want) / (E_MPA * M_PI / 200.0));
    worst_strain =
        fmax(worst_strain, fabs(v[1] - want / E_MPA) / (M_PI / 200.0));
    labels &= (int)v[2] == 0;
    if (fabs(r.res.samples[i].theta_deg - 90.0) < 1e-9) {
      s90 = v[0];
      e90 = v[1];
    }
  }
  tap_ok(r.ok && worst <= 1e-8,
         "leaf: stress_max = E t theta / (2 L) at every row, worst %.2e "
         "(1e-8) of the largest",
         worst);
  tap_rel(s90, 100.0 * M_PI, 1e-8, "leaf: stress_max at 90 deg = 100 pi MPa");
  tap_rel(e90, M_PI / 200.0, 1e-8, "leaf: strain_max at 90 deg = 1.5708 %");
  tap_ok(r.ok && worst_strain <= 1e-8,
         "leaf: strain_max = stress_max / E, worst %.2e", worst_strain);
  tap_ok(r.ok && labels, "leaf: stress_beam is the leaf's one spline");
  tap_ok(r.ok && r.res.nwarnings == 0,
         "leaf at its converged settings to 90 deg: no warning (1.57 %% "
         "strain, t/L = 0.02)");
  list_warnings(&r);
  run_free(&r);
}

/* ----------------------------------------------------- notch hinges --- */

static void notch_stress(const char *plugin, const char *disc) {
  char yaml[1024];
  run r;
  fz_exact ex;
  fz_error err = {0};
  const fz_plugin_entry *pe = fz_registry_find(reg, plugin);
  const fz_hinge_type *t = pe ? pe->type : NULL;
  const double A[2] = {50.0, 0.0};
  double worst = 0.0, worst_s0 = 0.0;
  fz_model *m = NULL;
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n"
           "defaults:\n" PAPER_MODEL_KEY ""
           "  discretization: %s\n"
           "  solver: {tolerance: 1e-12}\n"
           "  output: {every: 15, quantities: [torque, stress]}\n"
           "cases:\n"
           "  - name: %s\n"
           "    hinge: {plugin: %s}\n",
           disc, plugin, plugin);
  run_yaml(&r, yaml);
  if (t) {
    fz_discretization d = {0};
    sscanf(disc, "{control_points: %d, degree: %d, quadrature: %d",
           &d.control_points, &d.degree, &d.quadrature);
    d.knots = FZ_KNOTS_GRADED;
    m = fz_model_new(t, NULL, &(fz_material){E_MPA, 0.45, 1.2e-9, 0, 1}, 1.0,
                     &d, &err);
  }
  if (m)
    fz_exact_init(&ex, m, 0, A);
  for (size_t i = 0; r.ok && m && i < r.res.nsamples; ++i) {
    const double th = r.res.samples[i].theta_deg * DEG;
    const double *v = stress_of(&r, i);
    /* 6 T / (depth tmin^2), T exact; tmin = 2 mm at s0 = 50 mm. */
    const double want = 6.0 * fz_exact_torque(&ex, th) / 4.0;
    const double top = 6.0 * fz_exact_torque(&ex, M_PI / 2) / 4.0;
    worst = fmax(worst, fabs(v[0] - want) / top);
    if (th > 0.0)
      worst_s0 = fmax(worst_s0, fabs(v[3] - 50.0));
  }
  tap_ok(r.ok && m && worst <= 1e-8,
         "%s: stress_max = 6 T / (depth tmin^2) with the exact T, worst %.2e "
         "(1e-8) of the largest",
         plugin, worst);
  tap_ok(r.ok && m && worst_s0 <= 1e-6,
         "%s: stress_s0_mm at the neck, 50 mm, within %.2e mm (1e-6)", plugin,
         worst_s0);
  tap_ok(r.ok && has_warning(&r, "strain"),
         "%s: the strain beyond 2 %% is warned about", plugin);
  tap_ok(r.ok && !has_warning(&r, "slender"),
         "%s: t/R = 0.04, no slenderness warning (t/L at the thick ends is "
         "not the measure)",
         plugin);
  list_warnings(&r);
  fz_model_free(m);
  run_free(&r);
}

/* --------------------------------------------------- allowable rotation --- */

static void allowable(void) {
  run r;
  const double exact = 2.0 * 100.0 * 100.0 / (E_MPA * 2.0) / DEG;
  const char *head =
      "flexzoo: 1\n"
      "defaults:\n" PAPER_MODEL_KEY "" LEAF_CONVERGED "  solver: {tolerance: 1e-12}\n";
  char yaml[1024];

  snprintf(yaml, sizeof yaml,
           "%s  material: {yield_strength: 100}\n"
           "  output: {every: 15, quantities: [torque]}\n"
           "cases:\n  - name: leaf\n    hinge: {plugin: leaf}\n",
           head);
  run_yaml(&r, yaml);
  tap_rel(r.res.allowable_deg, exact, 1e-9,
          "leaf, yield 100 MPa: allowable rotation 2 L sy / (E t) = 0.5 rad "
          "(torque alone asked for)");
  tap_rel(r.res.stress_ratio_max, M_PI, 1e-8,
          "leaf, yield 100 MPa: largest stress ratio pi at 90 deg");
  tap_ok(r.ok && has_warning(&r, "yield"), "leaf: beyond yield is warned");
  run_free(&r);

  snprintf(yaml, sizeof yaml,
           "%s  material: {yield_strength: 100, safety_factor: 2}\n"
           "  output: {every: 15, quantities: [torque, stress, shape],"
           " stop_at_yield: true}\n"
           "cases:\n  - name: leaf\n    hinge: {plugin: leaf}\n",
           head);
  run_yaml(&r, yaml);
  tap_rel(r.res.allowable_deg, exact / 2.0, 1e-9,
          "leaf, safety factor 2: half the allowable rotation");
  {
    const size_t n = r.res.nsamples;
    const double last = n ? r.res.samples[n - 1].theta_deg : NAN;
    tap_rel(last, exact / 2.0, 1e-9,
            "stop_at_yield: the last row is at the allowable rotation");
    tap_ok(n == 2, "stop_at_yield: rows 0 deg and the end, %zu rows", n);
    tap_rel(n ? stress_of(&r, n - 1)[0] : NAN, 50.0, 1e-8,
            "stop_at_yield: its stress is the allowable 50 MPa");
    tap_rel(r.sh.n ? r.sh.rows[r.sh.n - 1].theta_deg : NAN, exact / 2.0, 1e-9,
            "stop_at_yield: the last shape is at the allowable rotation");
  }
  run_free(&r);

  snprintf(yaml, sizeof yaml,
           "%s  material: {yield_strength: 1000}\n"
           "  output: {every: 15, quantities: [torque]}\n"
           "cases:\n  - name: leaf\n    hinge: {plugin: leaf}\n",
           head);
  run_yaml(&r, yaml);
  tap_ok(r.ok && isnan(r.res.allowable_deg),
         "leaf, yield 1000 MPa: not reached (allowable NaN: null in JSON)");
  tap_rel(r.res.stress_ratio_max, M_PI / 10.0, 1e-8,
          "leaf, yield 1000 MPa: largest ratio 0.1 pi");
  tap_ok(r.ok && !has_warning(&r, "yield"), "leaf below yield: no warning");
  run_free(&r);
}

/* ---------------------------------------------------------------- shape --- */

static void leaf_shape(void) {
  run r;
  double worst = 0.0, worst_t = 0.0, worst_surface = 0.0, worst_sigma = 0.0;
  size_t beams = 0, bodies = 0;
  run_yaml(&r, "flexzoo: 1\n"
               "defaults:\n" PAPER_MODEL_KEY "" LEAF_CONVERGED "  solver: {tolerance: 1e-12}\n"
               "  output: {every: 5, quantities: [torque, shape],"
               " shape_every: 30, shape_points: 21}\n"
               "cases:\n"
               "  - name: leaf\n"
               "    hinge: {plugin: leaf}\n");
  for (size_t i = 0; r.ok && i < r.sh.n; ++i) {
    const fz_shape_row *w = &r.sh.rows[i];
    const double th = w->theta_deg * DEG, s = w->s0;
    double x, y, n[2], sig;
    if (w->beam < 0) {
      ++bodies;
      continue;
    }
    ++beams;
    /* The arc from (50, 0) along +x, radius L / theta, turning left. */
    if (th == 0.0) {
      x = 50.0 + s;
      y = 0.0;
    } else {
      const double rho = 100.0 / th;
      x = 50.0 + rho * sin(s / rho);
      y = rho * (1.0 - cos(s / rho));
    }
    worst = fmax(worst, hypot(w->x - x, w->y - y));
    worst_t = fmax(worst_t, fabs(w->thickness - 2.0));
    /* The left normal at s: (-sin, cos) of the tangent angle s theta / L. */
    n[0] = -sin(s * th / 100.0);
    n[1] = cos(s * th / 100.0);
    worst_surface =
        fmax(worst_surface,
             fmax(hypot(w->top[0] - (x + n[0]), w->top[1] - (y + n[1])),
                  hypot(w->bottom[0] - (x - n[0]), w->bottom[1] - (y - n[1]))));
    /* Bent to the left, the left surface is the inside: compression. */
    sig = E_MPA * 2.0 * th / 200.0;
    worst_sigma = fmax(worst_sigma, fmax(fabs(w->stress_top + sig),
                                         fabs(w->stress_bottom - sig)));
  }
  tap_ok(r.ok && beams == 4 * 21 && bodies == 4 * 4,
         "leaf shape every 30 deg: 4 angles x 21 points, and 2 x 2 body "
         "outline points each (%zu, %zu)",
         beams, bodies);
  tap_ok(r.ok && worst <= 1e-7,
         "leaf shape: the centre line is the exact arc, within %.2e mm "
         "(1e-7)",
         worst);
  tap_ok(r.ok && worst_t <= 1e-12, "leaf shape: thickness 2 mm");
  tap_ok(r.ok && worst_surface <= 1e-7,
         "leaf shape: the surfaces at +- t/2 along the exact normal, within "
         "%.2e mm",
         worst_surface);
  tap_ok(r.ok && worst_sigma <= 1e-8 * 100.0 * M_PI,
         "leaf shape: stress_top = -E t theta/(2L) (the inside of the bend), "
         "stress_bottom = +, within %.2e MPa",
         worst_sigma);
  run_free(&r);
}

/* Every beam's last shape point is its clamp on body 2: the clamp's place
 * in the reference moved with body 2 (its reference point and angle). */
static void clamps(const char *plugin, const char *disc) {
  char yaml[1024];
  run r;
  fz_error err = {0};
  fz_run_result tmp;
  fz_model *m = NULL;
  double worst = 0.0, *q = NULL, z0[2] = {0, 0};
  double ends[16][2];
  int nbeams = 0, checked = 0;
  snprintf(yaml, sizeof yaml,
           "flexzoo: 1\n"
           "defaults:\n" PAPER_MODEL_KEY ""
           "  discretization: %s\n"
           "  output: {every: 15, quantities: [torque, reference_point, "
           "shape]}\n"
           "cases:\n"
           "  - name: %s\n"
           "    hinge: {plugin: %s}\n",
           disc, plugin, plugin);
  run_yaml(&r, yaml);
  memset(&tmp, 0, sizeof tmp);
  if (r.ok)
    m = fz_case_build(&r.sc->cases[0], reg, "t-strength.yaml", &tmp, &err);
  if (m) {
    q = calloc(fz_model_ndof(m), sizeof *q);
    fz_model_reference_state(m, q);
    fz_model_reference_point(m, q, z0);
    nbeams = fz_model_spline_count(m);
    for (int i = 0; i < nbeams && i < 16; ++i)
      fz_model_spline_point(m, q, i, 1.0, ends[i]);
  }
  for (size_t k = 0; m && k < r.sh.n; ++k) {
    const fz_shape_row *w = &r.sh.rows[k];
    const double *z = NULL;
    double c, s, d[2], p[2];
    int last = k + 1 == r.sh.n || r.sh.rows[k + 1].beam != w->beam;
    if (w->beam < 0 || !last)
      continue;
    for (size_t i = 0; i < r.res.nsamples; ++i)
      if (fabs(r.res.samples[i].theta_deg - w->theta_deg) < 1e-9)
        z = r.res.samples[i].v +
            fz_quantity_slot(fz_quantity_by_bit(FZ_Q_REFERENCE_POINT));
    if (!z)
      continue;
    c = cos(w->theta_deg * DEG);
    s = sin(w->theta_deg * DEG);
    d[0] = ends[w->beam][0] - z0[0];
    d[1] = ends[w->beam][1] - z0[1];
    p[0] = z[0] + c * d[0] - s * d[1];
    p[1] = z[1] + s * d[0] + c * d[1];
    worst = fmax(worst, hypot(w->x - p[0], w->y - p[1]));
    ++checked;
  }
  tap_ok(m && checked == 7 * nbeams && worst <= 1e-7,
         "%s shape: the last point of each of its %d beams is its clamp on "
         "body 2 at all 7 angles, within %.2e mm",
         plugin, nbeams, worst);
  free(q);
  fz_model_free(m);
  fz_run_result_clear(&tmp);
  run_free(&r);
}

/* ------------------------------------------------------- cross hinges --- */

static void cross_stress(const char *plugin, int n, int deg, int quad) {
  char yaml[1024];
  run a, b;
  double worst = 0.0, top = 0.0, worst_s0 = 0.0;
  int same_beam = 1, ties = 0;
  for (int pass = 0; pass < 2; ++pass) {
    snprintf(yaml, sizeof yaml,
             "flexzoo: 1\n"
             "defaults:\n" PAPER_MODEL_KEY ""
             "  discretization: {control_points: %d, degree: %d, quadrature: "
             "%d, knots: graded}\n"
             "  solver: {tolerance: 1e-12}\n"
             "  output: {every: 15, quantities: [torque, stress]}\n"
             "cases:\n"
             "  - name: %s\n"
             "    hinge: {plugin: %s}\n",
             pass ? 2 * n - 1 + (n % 2 == 0) : n, deg, quad, plugin, plugin);
    run_yaml(pass ? &b : &a, yaml);
  }
  for (size_t i = 0; a.ok && b.ok && i < a.res.nsamples; ++i)
    top = fmax(top, stress_of(&b, i)[0]);
  for (size_t i = 0;
       a.ok && b.ok && a.res.nsamples == b.res.nsamples && i < a.res.nsamples;
       ++i) {
    const double *va = stress_of(&a, i), *vb = stress_of(&b, i);
    worst = fmax(worst, fabs(va[0] - vb[0]) / top);
    if (i > 0 && va[2] != vb[2]) {
      /* Two beams with the same peak (the solid cross's are equal to the
       * last digits): either may be named. */
      const int tie = fabs(va[0] - vb[0]) <= 1e-8 * top;
      if (!tie)
        tap_diag("%s at %g deg: peak on beam %g (%.15g MPa) and beam %g "
                 "(%.15g MPa)",
                 plugin, a.res.samples[i].theta_deg, va[2], va[0], vb[2],
                 vb[0]);
      same_beam &= tie;
      ++ties;
    } else if (i > 0) {
      worst_s0 = fmax(worst_s0, fabs(va[3] - vb[3]));
    }
  }
  tap_ok(a.ok && b.ok && worst <= 1e-6,
         "%s: stress_max against twice the control points, worst %.2e (1e-6) "
         "of the largest %.6g MPa",
         plugin, worst, top);
  tap_ok(a.ok && b.ok && same_beam,
         "%s: the same beam carries the peak in both runs, at the same s0 "
         "within %.2e mm (%d rows with equal peaks on two beams)",
         plugin, worst_s0, ties);
  run_free(&a);
  run_free(&b);
}

/* ------------------------------------------ section-force recovery --- */

/* On a static path the strains come from the section forces (the
 * constraint forces beyond the section), exact in equilibrium; the spline's
 * own strains converge to them. Signs and sizes must agree. */
typedef struct recov {
  const fz_model *m;
  double worst_k, worst_e, kmax, emax;
} recov;

static int recov_point(const fz_path_point *pt, void *ctx) {
  recov *r = ctx;
  if (fabs(pt->theta / DEG - 90.0) > 1e-9)
    return 0;
  for (int i = 0; i < fz_model_spline_count(r->m); ++i)
    for (int k = 1; k < 20; ++k) {
      fz_spline_state a, b;
      fz_model_spline_strain(r->m, pt->q, NULL, i, k / 20.0, &a);
      fz_model_spline_strain(r->m, pt->q, pt->lambda, i, k / 20.0, &b);
      r->worst_k = fmax(r->worst_k, fabs(a.kappa - b.kappa));
      r->worst_e = fmax(r->worst_e, fabs(a.eps - b.eps));
      r->kmax = fmax(r->kmax, fabs(b.kappa));
      r->emax = fmax(r->emax, fabs(b.eps));
    }
  return 0;
}

static void recovery(const char *plugin, int n) {
  fz_error err = {0};
  const fz_plugin_entry *pe = fz_registry_find(reg, plugin);
  const fz_material mat = {E_MPA, 0.45, 1.2e-9, 0.0, 1.0};
  const fz_discretization d = {n, 5, 4, FZ_KNOTS_GRADED};
  const fz_solver_options opt = {FZ_SOLVER_STATIC, 1e-12, 25, 5.0, 0.0, 0.8};
  const fz_drive drive = {0.0, 90.0, 10.0, FZ_PROFILE_RAMP};
  fz_model *m = pe ? fz_model_new(pe->type, NULL, &mat, 1.0, &d, &err) : NULL;
  recov r = {m, 0.0, 0.0, 0.0, 0.0};
  int rc =
      m ? fz_static_run(m, &opt, &drive, 15.0, 0, recov_point, &r, NULL, &err)
        : -1;
  tap_ok(rc == 0 && r.worst_k <= 1e-4 * r.kmax &&
             r.worst_e <= 0.2 * r.emax + 1e-6 * r.kmax,
         "%s at 90 deg: the spline's own curvature and axial strain agree with "
         "those from the section forces, in sign and size (kappa within "
         "%.2e of %.3g 1/mm, eps within %.2e of %.3g)",
         plugin, r.worst_k, r.kmax, r.worst_e, r.emax);
  fz_model_free(m);
}

/* ------------------------------------------- the design example --- */

/* share/scenarios/design-notch.yaml with the paper's beam model: every
 * hinge stops at its allowable rotation, which for a pure moment is exact:
 * sigma_a depth tmin^2 / 6 times the compliance F(L) (DESIGN.md 1). */
static void design_example(void) {
  char path[4096];
  fz_error err = {0};
  const char *top = getenv("FZ_TOP_SRCDIR");
  fz_scenario *sc;
  snprintf(path, sizeof path, "%s/share/scenarios/design-notch.yaml",
           top && *top ? top : ".");
  sc = fz_scenario_load(path, &err);
  tap_ok(sc && sc->ncases == 3, "design-notch.yaml: 3 cases (%s)", err.msg);
  for (int k = 0; sc && k < sc->ncases; ++k) {
    /* The example takes the real part's model (the default); the exact
     * solution is the beam model's: the same case with the paper's. */
    fz_case paper = sc->cases[k];
    const fz_case *c = &paper;
    fz_run_result res;
    fz_exact ex;
    const double A[2] = {95.0, 0.0};
    double tmin = 0.0, want;
    fz_model *m;
    paper.model = (fz_model_options){.junctions = FZ_JUNCTIONS_RIGID,
                                     .section = FZ_SECTION_PLANE_STRESS,
                                     .notch = FZ_NOTCH_BEAM};
    memset(&res, 0, sizeof res);
    m = fz_case_build(c, reg, path, &res, &err);
    if (!m || fz_case_solve(c, m, path, &res, &err) < 0) {
      tap_ok(0, "design-notch.yaml, %s: %s", c->name, err.msg);
      fz_model_free(m);
      fz_run_result_clear(&res);
      continue;
    }
    fz_exact_init(&ex, m, 0, A);
    tmin = fz_model_spline_thickness(m, 0, 5.0); /* the neck, mid-gap */
    want = c->material.yield_strength / c->material.safety_factor * c->depth *
           tmin * tmin / 6.0 * ex.FL / DEG;
    tap_rel(res.allowable_deg, want, 1e-7,
            c->name); /* the example's own settings: converged to 1e-7 */
    tap_ok(res.nsamples > 0 &&
               fabs(res.samples[res.nsamples - 1].theta_deg -
                    res.allowable_deg) < 1e-12 &&
               res.nwarnings == 0,
           "design-notch.yaml, %s: the path stops at %.6g deg, without "
           "warnings (%d)",
           c->name, res.allowable_deg, res.nwarnings);
    list_warnings(&(run){.res = res});
    fz_model_free(m);
    fz_run_result_clear(&res);
  }
  fz_scenario_free(sc);
}

/* ------------------------------------------------------------ warnings --- */

static void warnings(void) {
  run r;
  run_yaml(&r, "flexzoo: 1\n" PAPER_DEFAULTS "cases:\n  - name: fat\n"
               "    hinge: {plugin: circular, params: {gap: 10, tmin: 1}}\n"
               "    drive: {to: 1}\n"
               "    output: {quantities: [torque]}\n");
  tap_ok(r.ok && has_warning(&r, "slender") && r.res.nwarnings == 1,
         "circular, 1 mm neck in a 10 mm gap (t/R = 0.2): the notch's "
         "slenderness is warned about, once, and nothing else");
  list_warnings(&r);
  run_free(&r);
  run_yaml(&r, "flexzoo: 1\n" PAPER_DEFAULTS "cases:\n  - name: thick\n"
               "    hinge: {plugin: leaf, params: {thickness: 15}}\n"
               "    drive: {to: 1}\n"
               "    output: {quantities: [torque]}\n");
  tap_ok(r.ok && has_warning(&r, "slender"),
         "leaf 15 mm thick over 100 mm (t/L = 0.15): warned");
  list_warnings(&r);
  run_free(&r);
  run_yaml(&r, "flexzoo: 1\n" PAPER_DEFAULTS "cases:\n  - name: paper\n"
               "    hinge: {plugin: circular}\n"
               "    output: {quantities: [torque]}\n");
  tap_ok(r.ok && has_warning(&r, "strain") && r.res.nwarnings == 1,
         "the paper's circular hinge to 90 deg: its strain beyond 2 %% is "
         "warned about, once");
  list_warnings(&r);
  run_free(&r);
}

int main(void) {
  if (!(reg = case_run_registry())) {
    tap_plan(tap_count_);
    return tap_done();
  }
  leaf_stress();
  notch_stress("circular",
               "{control_points: 56, degree: 5, quadrature: 6, knots: graded}");
  notch_stress("elliptical",
               "{control_points: 48, degree: 6, quadrature: 7, knots: graded}");
  allowable();
  leaf_shape();
  clamps("leaf", "{control_points: 16, degree: 5, quadrature: 4}");
  clamps("solid-cross", "{control_points: 21}");
  clamps("two-flexure-cross", "{control_points: 12}");
  cross_stress("solid-cross", 41, 5, 4);
  cross_stress("two-flexure-cross", 20, 5, 4);
  recovery("leaf", 16);
  recovery("two-flexure-cross", 20);
  recovery("solid-cross", 41);
  warnings();
  design_example();
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
