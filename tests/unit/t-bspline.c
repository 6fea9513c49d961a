/* B-spline basis: partition of unity, derivatives against finite
 * differences, one-sided evaluation at C0 breaks, and agreement with GSL's
 * own B-splines on simple knots. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_bspline.h>
#include <gsl/gsl_version.h>

#include "../../engine/numerics/bspline.h"
#include "../tap.h"

#define MAXN 64

/* Clamped knots with n control points of degree p; interior knots at
 * given positions (with repeats for multiplicity). */
static int make_knots(double *k, int p, const double *interior, int ni) {
  int m = 0;
  for (int i = 0; i <= p; ++i)
    k[m++] = 0.0;
  for (int i = 0; i < ni; ++i)
    k[m++] = interior[i];
  for (int i = 0; i <= p; ++i)
    k[m++] = 1.0;
  return m - p - 1; /* n */
}

/* Value of basis function i (global index) and derivative order d at u. */
static double basis_global(const double *k, int n, int p, int i, double u,
                           int d, int left) {
  double ders[3 * (FZ_BSPLINE_MAX_DEGREE + 1)];
  int span = fz_bspline_span(k, n, p, u, left);
  fz_bspline_basis(k, p, span, u, 2, ders);
  if (i < span - p || i > span)
    return 0.0;
  return ders[d * (p + 1) + i - (span - p)];
}

int main(void) {
  const double graded[] = {0.05, 0.12, 0.3, 0.5, 0.5, 0.5, 0.71, 0.9};
  const double uniform[] = {0.2, 0.4, 0.6, 0.8};
  double k[MAXN];
  int worst_ok = 1;

  srand(2385);
  /* Partition of unity and its derivatives vanish, for degrees 2..7. */
  for (int p = 2; p <= 7; ++p) {
    const int n = make_knots(k, p, graded, 8);
    double worst = 0.0, worstd = 0.0;
    for (int t = 0; t < 200; ++t) {
      const double u = (double)rand() / RAND_MAX;
      double ders[3 * (FZ_BSPLINE_MAX_DEGREE + 1)], s0 = 0, s1 = 0, s2 = 0;
      const int span = fz_bspline_span(k, n, p, u, 0);
      fz_bspline_basis(k, p, span, u, 2, ders);
      for (int j = 0; j <= p; ++j) {
        s0 += ders[j];
        s1 += ders[p + 1 + j];
        s2 += ders[2 * (p + 1) + j];
      }
      worst = fmax(worst, fabs(s0 - 1.0));
      worstd = fmax(worstd, fmax(fabs(s1), fabs(s2)) * 1e-3);
    }
    tap_ok(worst < 1e-14 && worstd < 1e-12,
           "degree %d: sum N = 1 (err %.2g), sum N' = sum N'' = 0 (%.2g)", p,
           worst, worstd);
  }

  /* Derivatives against central differences away from the knots. */
  for (int p = 2; p <= 6; ++p) {
    const int n = make_knots(k, p, uniform, 4);
    double worst = 0.0;
    for (int t = 0; t < 100; ++t) {
      const double u = 0.01 + 0.98 * rand() / (double)RAND_MAX, h = 1e-6;
      int near = 0;
      for (int q = 0; q < 4; ++q)
        near |= fabs(u - uniform[q]) < 1e-4;
      if (near)
        continue;
      for (int i = 0; i < n; ++i) {
        const double d1 = basis_global(k, n, p, i, u, 1, 0);
        const double d2 = basis_global(k, n, p, i, u, 2, 0);
        const double f1 = (basis_global(k, n, p, i, u + h, 0, 0) -
                           basis_global(k, n, p, i, u - h, 0, 0)) /
                          (2 * h);
        const double f2 = (basis_global(k, n, p, i, u + h, 1, 0) -
                           basis_global(k, n, p, i, u - h, 1, 0)) /
                          (2 * h);
        worst = fmax(worst, fmax(fabs(d1 - f1), fabs(d2 - f2) * 1e-2));
      }
    }
    tap_ok(worst < 1e-5, "degree %d: N', N'' match central differences (%.2g)",
           p, worst);
  }

  /* At a C0 break (multiplicity p) the curve interpolates the middle
   * control point, and left and right derivatives differ. */
  {
    const double brk[] = {0.3, 0.5, 0.5, 0.5, 0.7};
    const int p = 3, n = make_knots(k, p, brk, 5);
    int imid = -1;
    double r1, l1;
    for (int i = 0; i < n; ++i)
      if (fabs(basis_global(k, n, p, i, 0.5, 0, 0) - 1.0) < 1e-15)
        imid = i;
    tap_ok(imid >= 0,
           "C0 break: one basis function equals 1 at the break "
           "(index %d)",
           imid);
    r1 = basis_global(k, n, p, imid, 0.5, 1, 0);
    l1 = basis_global(k, n, p, imid, 0.5, 1, 1);
    tap_ok(fabs(r1 - l1) > 1.0 &&
               fabs(basis_global(k, n, p, imid, 0.5 - 1e-9, 1, 0) - l1) < 1e-4,
           "C0 break: left (%g) and right (%g) derivatives differ, left one is "
           "the limit from below",
           l1, r1);
  }

  /* Greville abscissae of uniform knots. */
  {
    const int p = 3, n = make_knots(k, p, uniform, 4);
    double g = 0.0;
    for (int i = 0; i < n; ++i)
      g += fz_bspline_greville(k, p, i);
    tap_abs(g, 0.5 * n, 1e-14, "Greville abscissae are symmetric");
  }

#if GSL_MAJOR_VERSION == 2 && GSL_MINOR_VERSION < 8
  /* Against GSL (2.7 API) on uniform knots. */
  for (int p = 2; p <= 5; ++p) {
    const int nbreak = 6, n = nbreak + p - 1;
    gsl_bspline_workspace *w = gsl_bspline_alloc(p + 1, nbreak);
    gsl_matrix *dB = gsl_matrix_alloc(p + 1, 3);
    double brk[4];
    size_t istart, iend;
    double worst = 0.0;
    for (int i = 0; i < 4; ++i)
      brk[i] = (i + 1) / 5.0;
    make_knots(k, p, brk, 4);
    gsl_bspline_knots_uniform(0.0, 1.0, w);
    for (int t = 0; t < 50; ++t) {
      const double u = (double)rand() / RAND_MAX;
      gsl_bspline_deriv_eval_nonzero(u, 2, dB, &istart, &iend, w);
      for (size_t i = istart; i <= iend; ++i)
        for (int d = 0; d < 3; ++d)
          worst = fmax(worst, fabs(gsl_matrix_get(dB, i - istart, d) -
                                   basis_global(k, n, p, (int)i, u, d, 0)) /
                                  (d ? 100.0 : 1.0));
    }
    tap_ok(worst < 1e-12, "degree %d agrees with gsl_bspline (%.2g)", p, worst);
    gsl_matrix_free(dB);
    gsl_bspline_free(w);
  }
#else
  tap_diag("GSL >= 2.8: the comparison with gsl_bspline is skipped");
#endif
  (void)worst_ok;
  tap_plan(tap_count_);
  return tap_done();
}
