/* Exact pure-moment solution of a single clamped beam (DESIGN.md §1):
 * T = theta / F(L), phi(s) = theta F(s)/F(L), z_B = A + int_0^L e^{i phi} ds,
 * with F(s) = int_0^s ds / EI(s), evaluated by adaptive quadrature to
 * near machine precision. Derivatives in theta by differentiating under
 * the integral. */
#ifndef FZ_TESTS_EXACT_H
#define FZ_TESTS_EXACT_H

#include <flexzoo/model.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

typedef struct fz_exact {
  const fz_model *m;
  int spline;
  double L, FL; /* length, total compliance F(L) (1 / (N mm)) */
  double A[2];  /* clamped start point */
} fz_exact;

/* Set up for spline i of model m (straight reference from A along +x). */
int fz_exact_init(fz_exact *e, const fz_model *m, int spline,
                  const double A[2]);
/* F(s), 1/(N mm^2) * mm. */
double fz_exact_F(const fz_exact *e, double s);
/* Torque at theta (rad): theta / F(L), N mm. */
double fz_exact_torque(const fz_exact *e, double theta);
/* End point z_B and its first and second theta-derivatives (mm, mm/rad,
 * mm/rad^2); any output may be NULL. */
void fz_exact_tip(const fz_exact *e, double theta, double z[2], double dz[2],
                  double d2z[2]);

/* The largest errors over the rows of @p res (a run of case @p c of the
 * single-beam hinge @p type, with the torque and reference_point
 * quantities, its beam from A along +x) against the exact solution of the
 * case's own model (c->model: the notch correction's EI too): the
 * torque relative to the exact torque's largest magnitude on the path, the
 * body-2 point relative to @p length (mm). NaN when a row is not finite;
 * -1 when there are no rows. */
int fz_exact_run_errors(const fz_run_result *res, const fz_case *c,
                        const fz_hinge_type *type, const double A[2],
                        double length, double *et, double *ez);

#endif
