/* Kinematic invariants (DESIGN.md §3) against the exact single-beam
 * solution, at several angles including theta = 0: fixed centrode
 * c1 = z + i z', inflection circle w = z'' - i z' (diameter |w|, centre
 * c1 + w/2). Then the properties any correct implementation has: the same
 * c1 and delta for another body-2 reference point, the stiffness equal to
 * the derivative of the torque, a quantity subset giving bit-identical
 * values, and the moving centrode of a symmetric hinge mirroring the fixed
 * one. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../exact.h"
#include "../tap.h"

#define DEG (M_PI / 180.0)
#define NMAX 2048

static const fz_material mat = {20000.0, 0.45, 1.2e-9};

typedef struct run_data {
  int n;
  fz_path_point pt[NMAX];
  fz_invariants inv[NMAX];
  double pivot[2];
} run_data;

static int on_point(const fz_path_point *pt, void *ctx) {
  run_data *r = ctx;
  if (r->n >= NMAX)
    return -1;
  r->pt[r->n] = *pt;
  r->pt[r->n].q = r->pt[r->n].lambda = NULL;
  fz_invariants_compute(pt, r->pivot, &r->inv[r->n]);
  r->n++;
  return 0;
}

/* Newton's tolerance of the runs (the scenario default unless a check asks
 * for another). */
#define NEWTON_TOL 1e-10

static int run_tol(const fz_hinge_type *t, const fz_discretization *d,
                   double from, double to, double every, int order,
                   double newton_tol, run_data *r, fz_error *err) {
  const fz_solver_options opt = {
      FZ_SOLVER_STATIC, newton_tol, 25, 5.0, 0.0, 0.8};
  const fz_drive drive = {from, to, 10.0, FZ_PROFILE_RAMP};
  fz_model *m = fz_model_new(t, NULL, &mat, 1.0, d, err);
  int rc;
  memset(r, 0, sizeof *r);
  if (!m)
    return -1;
  fz_model_pivot(m, r->pivot);
  rc = fz_static_run(m, &opt, &drive, every, order, on_point, r, NULL, err);
  fz_model_free(m);
  return rc;
}

static int run(const fz_hinge_type *t, const fz_discretization *d, double from,
               double to, double every, int order, run_data *r, fz_error *err) {
  return run_tol(t, d, from, to, every, order, NEWTON_TOL, r, err);
}

/* A leaf whose body-2 reference point is not on the beam (and whose frame
 * origin differs): the invariants must not notice. */
static int leaf_offset_build(fz_builder *b, const fz_builder_api *api,
                             const double *p, fz_error *err) {
  const double edge[2] = {0.0, 1.0}, ref[2] = {183.7, 24.5},
               origin[2] = {161.2, -13.9}, pivot[2] = {100.0, 0.0};
  fz_spline_spec s = {{50.0, 0.0}, {150.0, 0.0}, NULL, p[0], "beam"};
  int id = api->add_spline(b, &s, err), rc;
  if (id < 0)
    return id;
  if ((rc = api->clamp(b, id, FZ_START, FZ_BODY_FIXED, edge, err)) < 0 ||
      (rc = api->clamp(b, id, FZ_END, FZ_BODY_DRIVEN, edge, err)) < 0 ||
      (rc = api->set_reference_point(b, ref, origin, err)) < 0 ||
      (rc = api->set_pivot(b, pivot, err)) < 0)
    return rc;
  return 0;
}
static const fz_param leaf_offset_params[] = {
    {"thickness", "mm", 2.0, 0.01, 10.0, "leaf thickness"}};
static const fz_hinge_type leaf_offset = {
    FZ_PLUGIN_ABI_MAJOR,
    FZ_PLUGIN_ABI_MINOR,
    sizeof(fz_hinge_type),
    "leaf-offset-ref",
    "1",
    "leaf with an off-beam reference point",
    "test",
    leaf_offset_params,
    1,
    leaf_offset_build};

static void exact_checks(const fz_plugin_entry *pe, const fz_discretization *d,
                         double tol, double newton_tol) {
  fz_error err = {0};
  static run_data r;
  fz_exact ex;
  const double A[2] = {50.0, 0.0};
  double ec1 = 0, ed = 0, ecc = 0, ec2 = 0;
  fz_model *m = fz_model_new(pe->type, NULL, &mat, 1.0, d, &err);
  if (!tap_ok(m != NULL, "%s model (%s)", pe->type->name, err.msg))
    return;
  fz_exact_init(&ex, m, 0, A); /* keeps m for the thickness law */
  if (!tap_ok(run_tol(pe->type, d, 0.0, 90.0, 15.0, 2, newton_tol, &r, &err) ==
                  0,
              "%s runs with second-order derivatives, tolerance %.0e (%s)",
              pe->type->name, newton_tol, err.msg)) {
    fz_model_free(m);
    return;
  }
  for (int i = 0; i < r.n; ++i) {
    double z[2], dz[2], d2z[2], c1[2], w[2], c2[2];
    const double th = r.pt[i].theta;
    fz_exact_tip(&ex, th, z, dz, d2z);
    c1[0] = z[0] - dz[1];
    c1[1] = z[1] + dz[0];
    w[0] = d2z[0] + dz[1];
    w[1] = d2z[1] - dz[0];
    /* moving centrode: O(theta) = z - R(theta)(B - O_ref), B - O_ref = (-50, 0)
     */
    {
      const double ox = z[0] + 50.0 * cos(th), oy = z[1] + 50.0 * sin(th);
      c2[0] = cos(th) * (c1[0] - ox) + sin(th) * (c1[1] - oy);
      c2[1] = -sin(th) * (c1[0] - ox) + cos(th) * (c1[1] - oy);
    }
    ec1 = fmax(ec1, hypot(r.inv[i].c1[0] - c1[0], r.inv[i].c1[1] - c1[1]));
    ec2 = fmax(ec2, hypot(r.inv[i].c2[0] - c2[0], r.inv[i].c2[1] - c2[1]));
    ed = fmax(ed, fabs(r.inv[i].inflection_diameter - hypot(w[0], w[1])));
    ecc =
        fmax(ecc, hypot(r.inv[i].inflection_centre[0] - (c1[0] + 0.5 * w[0]),
                        r.inv[i].inflection_centre[1] - (c1[1] + 0.5 * w[1])));
    if (i == 0)
      tap_diag("%s at 0 deg: c1 = (%.10f, %.10f) mm, delta = %.10f mm "
               "(exact %.10f)",
               pe->type->name, r.inv[0].c1[0], r.inv[0].c1[1],
               r.inv[0].inflection_diameter, hypot(w[0], w[1]));
  }
  fz_model_free(m);
  tap_ok(r.n == 7, "%s: 7 output angles 0..90 deg", pe->type->name);
  tap_ok(ec1 <= tol, "%s: fixed centrode within %.0e mm of exact (worst %.2e)",
         pe->type->name, tol, ec1);
  tap_ok(ec2 <= tol, "%s: moving centrode within %.0e mm of exact (worst %.2e)",
         pe->type->name, tol, ec2);
  tap_ok(ed <= tol,
         "%s: inflection diameter within %.0e mm of exact (worst "
         "%.2e)",
         pe->type->name, tol, ed);
  tap_ok(ecc <= tol,
         "%s: inflection-circle centre within %.0e mm of exact "
         "(worst %.2e)",
         pe->type->name, tol, ecc);
}

int main(void) {
  static const struct {
    const char *name;
    fz_discretization d;
    double tol; /* mm */
  } single[] = {
      {"leaf", {16, 5, 6, FZ_KNOTS_GRADED}, 1e-7},
      {"circular", {56, 5, 6, FZ_KNOTS_GRADED}, 5e-7},
      {"elliptical", {48, 6, 7, FZ_KNOTS_GRADED}, 5e-7},
  };
  fz_error err = {0};
  fz_registry *reg = fz_registry_new(&err);
  static run_data a, b;
  const fz_plugin_entry *leaf, *cross;
  if (!reg || fz_registry_scan(reg, &err) < 0) {
    tap_ok(0, "registry: %s", err.msg);
    tap_plan(tap_count_);
    return 1;
  }
  for (size_t h = 0; h < sizeof single / sizeof single[0]; ++h) {
    const fz_plugin_entry *pe = fz_registry_find(reg, single[h].name);
    if (tap_ok(pe != NULL, "plugin %s found", single[h].name))
      exact_checks(pe, &single[h].d, single[h].tol, NEWTON_TOL);
  }
  /* A tighter Newton tolerance must not cost accuracy (it did once: an
   * elimination order whose LU rounded worse put the circular hinge's
   * centrodes 6.4e-7 mm off at 1e-13). */
  for (size_t h = 1; h < sizeof single / sizeof single[0]; ++h) {
    const fz_plugin_entry *pe = fz_registry_find(reg, single[h].name);
    if (pe)
      exact_checks(pe, &single[h].d, single[h].tol, 1e-13);
  }

  /* Invariance under the choice of the body-2 reference point. */
  leaf = fz_registry_find(reg, "leaf");
  if (leaf) {
    const fz_discretization d = {16, 5, 6, FZ_KNOTS_GRADED};
    double e1 = 0.0, ed = 0.0, ez = 0.0;
    int ok = run(leaf->type, &d, 0.0, 90.0, 10.0, 2, &a, &err) == 0 &&
             run(&leaf_offset, &d, 0.0, 90.0, 10.0, 2, &b, &err) == 0;
    tap_ok(ok && a.n == b.n,
           "leaf and leaf with an off-beam reference point "
           "run (%s)",
           err.msg);
    for (int i = 0; ok && i < a.n; ++i) {
      e1 = fmax(e1, hypot(a.inv[i].c1[0] - b.inv[i].c1[0],
                          a.inv[i].c1[1] - b.inv[i].c1[1]));
      ed = fmax(ed, fabs(a.inv[i].inflection_diameter -
                         b.inv[i].inflection_diameter));
      ez = fmax(
          ez, hypot(a.pt[i].z[0] - b.pt[i].z[0], a.pt[i].z[1] - b.pt[i].z[1]));
    }
    tap_ok(ok && ez > 10.0, "the reference points differ (by up to %.1f mm)",
           ez);
    tap_ok(ok && e1 <= 1e-8,
           "c1 does not depend on the reference point "
           "(%.2e mm)",
           e1);
    tap_ok(ok && ed <= 1e-7,
           "delta does not depend on the reference point "
           "(%.2e mm)",
           ed);
  }

  /* Stiffness from the sensitivities against a central difference of the
   * torque (the two-flexure cross, whose stiffness varies by 150 %). */
  cross = fz_registry_find(reg, "two-flexure-cross");
  if (cross) {
    const fz_discretization d = {20, 5, 6, FZ_KNOTS_GRADED};
    const double h = 0.05; /* deg */
    double worst = 0.0;
    int ok = run(cross->type, &d, 0.0, 90.0, h, 1, &a, &err) == 0;
    tap_ok(ok, "two-flexure cross at 0.05 deg steps (%s)", err.msg);
    for (int i = 1; ok && i + 1 < a.n; i += 100) {
      const double fd =
          (a.pt[i + 1].torque - a.pt[i - 1].torque) / (2 * h * DEG);
      worst = fmax(worst, fabs(a.pt[i].dtorque - fd) / fabs(a.pt[i].dtorque));
    }
    /* central difference error h^2 T'''/6 ~ 1e-7 at this step */
    tap_ok(ok && worst <= 1e-6,
           "stiffness = dT/dtheta of the torque "
           "(worst rel. difference %.2e)",
           worst);
  }

  /* Asking for less computes less, but the same numbers: torque alone
   * versus all quantities. */
  if (cross) {
    const fz_discretization d = {20, 5, 6, FZ_KNOTS_GRADED};
    int ok = run(cross->type, &d, 0.0, 90.0, 1.0, 0, &a, &err) == 0 &&
             run(cross->type, &d, 0.0, 90.0, 1.0, 2, &b, &err) == 0;
    int same = ok && a.n == b.n;
    for (int i = 0; same && i < a.n; ++i)
      same = memcmp(&a.pt[i].torque, &b.pt[i].torque, sizeof(double)) == 0 &&
             memcmp(a.pt[i].z, b.pt[i].z, sizeof a.pt[i].z) == 0;
    tap_ok(same,
           "torque and reference point bit-identical with and without "
           "the derivatives (%d rows)",
           a.n);
    tap_ok(ok && a.pt[1].order == 0 && b.pt[1].order == 2,
           "orders computed: %d for torque alone, %d for the inflection circle",
           a.pt[1].order, b.pt[1].order);
  }

  /* Symmetric hinges: the relative motion of body 1 seen from body 2 is the
   * mirror image (about the mid-plane x = 100 mm) of body 2 seen from body
   * 1, so c2 + O_ref = mirror(c1): c2x = -c1x, c2y = c1y (O_ref = (200, 0)). */
  {
    /* 25 control points: with the C0 break of the solid cross, the 14
     * simple knots split evenly between its halves (an odd count cannot). */
    static const char *sym[] = {"leaf", "two-flexure-cross", "solid-cross"};
    for (int k = 0; k < 3; ++k) {
      const fz_plugin_entry *pe = fz_registry_find(reg, sym[k]);
      const fz_discretization d = {25, 5, 6, FZ_KNOTS_GRADED};
      double worst = 0.0;
      int ok = pe && run(pe->type, &d, 0.0, 90.0, 5.0, 1, &a, &err) == 0;
      for (int i = 0; ok && i < a.n; ++i) {
        const double e = hypot(a.inv[i].c2[0] + a.inv[i].c1[0],
                               a.inv[i].c2[1] - a.inv[i].c1[1]);
        worst = fmax(worst, e);
      }
      tap_ok(ok && worst <= 1e-8,
             "%s: moving centrode mirrors the fixed one "
             "(%.2e mm)",
             sym[k], worst);
    }
  }
  fz_registry_free(reg);
  tap_plan(tap_count_);
  return tap_done();
}
