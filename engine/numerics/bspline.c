/* B-spline basis evaluation (Piegl & Tiller, The NURBS Book, A2.1 and A2.3).
 *
 * Written out rather than taken from GSL because the beams need knots of
 * arbitrary multiplicity (C0 breaks at junctions) and one-sided derivatives
 * there; tests/unit/t-bspline.c checks this against gsl_bspline on simple
 * knots. Used only while a model is built, so speed does not matter. */
#include <config.h>

#include "bspline.h"

int fz_bspline_span(const double *knots, int n, int p, double u, int left) {
  int lo = p, hi = n; /* invariant: knots[lo] <= u < knots[hi] */
  if (u >= knots[n])
    return n - 1;
  if (u <= knots[p])
    return p;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (u < knots[mid])
      hi = mid;
    else
      lo = mid;
  }
  if (left) /* step back over knots equal to u so the span ends at u */
    while (lo > p && knots[lo] == u)
      --lo;
  return lo;
}

void fz_bspline_basis(const double *knots, int p, int span, double u, int nd,
                      double *ders) {
  enum { M = FZ_BSPLINE_MAX_DEGREE + 1 };
  double ndu[M][M], a[2][M], left[M], right[M];
  int j, r, k;

  ndu[0][0] = 1.0;
  for (j = 1; j <= p; ++j) {
    double saved = 0.0;
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    for (r = 0; r < j; ++r) {
      double tmp;
      ndu[j][r] =
          right[r + 1] + left[j - r]; /* lower triangle: knot differences */
      tmp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    ndu[j][j] = saved;
  }
  for (j = 0; j <= p; ++j)
    ders[j] = ndu[j][p];

  for (r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (k = 1; k <= nd; ++k) {
      double d = 0.0;
      int rk = r - k, pk = p - k, j1, j2, jj;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      j1 = rk >= -1 ? 1 : -rk;
      j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (jj = j1; jj <= j2; ++jj) {
        a[s2][jj] = (a[s1][jj] - a[s1][jj - 1]) / ndu[pk + 1][rk + jj];
        d += a[s2][jj] * ndu[rk + jj][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k * (p + 1) + r] = d;
      jj = s1;
      s1 = s2;
      s2 = jj;
    }
  }
  r = p;
  for (k = 1; k <= nd; ++k) {
    for (j = 0; j <= p; ++j)
      ders[k * (p + 1) + j] *= r;
    r *= p - k;
  }
}

double fz_bspline_greville(const double *knots, int p, int i) {
  double s = 0.0;
  for (int k = 1; k <= p; ++k)
    s += knots[i + k];
  return s / p;
}
