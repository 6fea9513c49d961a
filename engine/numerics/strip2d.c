/* Plane-stress compliance of a strip between rigid bodies; see strip2d.h.
 *
 * The mesh: columns of 8-node quadrilaterals whose stations x_i follow the
 * thickness (steps c T / (1 + |T'|), fine at a neck and where the surface is
 * steep, as where a notch meets its body), each column split into NY rows
 * of equal height, the nodes at y = eta T(x) / 2 on the true profile. The
 * start's nodes are fixed; the end's are slaved to a rigid body (a, b,
 * theta), so the moment on theta turns it by theta = C M. Numbered column
 * by column with the body's three unknowns last, the stiffness is banded
 * (bandwidth 6 NY + 9) and positive definite: a banded Cholesky by rows
 * (band_cholesky; GSL's, on the reference CBLAS's rank-1 updates, took 4
 * times as long, a fifth of a notch hinge's whole run). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "strip2d.h"

/* Most stations (2 per element column, plus one). */
#define MAX_STATIONS 40001

typedef struct {
  fz_strip_law T;
  const void *ctx;
} law;

/* The step from x within [a, b]: c T / (1 + |T'|), T' by differences kept
 * inside the piece. */
static double step_at(const law *L, double x, double a, double b, double c) {
  const double d = 1e-7 * (b - a), lo = fmax(a, x - d), hi = fmin(b, x + d);
  const double slope = (L->T(hi, L->ctx) - L->T(lo, L->ctx)) / (hi - lo);
  return c * L->T(x, L->ctx) / (1.0 + fabs(slope));
}

/* Corner stations of [a, b] appended to xs (a excluded, b included). */
static int piece_stations(const law *L, double a, double b, double c,
                          double *xs, int n, int cap) {
  const double floor_step = 1e-6 * (b - a);
  const int first = n;
  double x = a;
  while (x < b) {
    double h = step_at(L, x, a, b, c);
    /* do not step past where the slope grows (towards a steep end) */
    if (x + h < b)
      h = fmin(h, step_at(L, x + h, a, b, c));
    h = fmax(h, floor_step);
    if (!(h > 0.0) || n >= cap)
      return -1;
    x = x + h >= b - 0.3 * h ? b : x + h;
    xs[n++] = x;
  }
  (void)first;
  return n;
}

/* 8-node serendipity shape functions and their derivatives at (r, s):
 * corners (-1,-1) (1,-1) (1,1) (-1,1), then the mid-sides bottom, right,
 * top, left. */
static void q8_shape(double r, double s, double N[8], double dr[8],
                     double ds[8]) {
  static const double cr[4] = {-1, 1, 1, -1}, cs[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) {
    const double a = 1.0 + cr[i] * r, b = 1.0 + cs[i] * s,
                 e = cr[i] * r + cs[i] * s - 1.0;
    N[i] = 0.25 * a * b * e;
    dr[i] = 0.25 * cr[i] * b * (e + a);
    ds[i] = 0.25 * cs[i] * a * (e + b);
  }
  N[4] = 0.5 * (1 - r * r) * (1 - s);
  dr[4] = -r * (1 - s);
  ds[4] = -0.5 * (1 - r * r);
  N[5] = 0.5 * (1 + r) * (1 - s * s);
  dr[5] = 0.5 * (1 - s * s);
  ds[5] = -(1 + r) * s;
  N[6] = 0.5 * (1 - r * r) * (1 + s);
  dr[6] = -r * (1 + s);
  ds[6] = 0.5 * (1 - r * r);
  N[7] = 0.5 * (1 - r) * (1 - s * s);
  dr[7] = -0.5 * (1 - s * s);
  ds[7] = -(1 - r) * s;
}

/* The element stiffness (16 x 16, unit modulus and depth) of nodes (x, y). */
static void q8_stiffness(const double x[8], const double y[8], double nu,
                         double K[16][16]) {
  static const double g[3] = {-0.774596669241483377, 0.0, 0.774596669241483377},
                      w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double f = 1.0 / (1.0 - nu * nu), D11 = f, D12 = f * nu,
               D33 = 0.5 * f * (1.0 - nu);
  memset(K, 0, 16 * 16 * sizeof(double));
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double N[8], dr[8], ds[8], dx[8], dy[8];
      double J11 = 0, J12 = 0, J21 = 0, J22 = 0, det, wt;
      q8_shape(g[a], g[b], N, dr, ds);
      for (int i = 0; i < 8; ++i) {
        J11 += dr[i] * x[i];
        J12 += dr[i] * y[i];
        J21 += ds[i] * x[i];
        J22 += ds[i] * y[i];
      }
      det = J11 * J22 - J12 * J21;
      wt = w[a] * w[b] * det;
      for (int i = 0; i < 8; ++i) {
        dx[i] = (J22 * dr[i] - J12 * ds[i]) / det;
        dy[i] = (-J21 * dr[i] + J11 * ds[i]) / det;
      }
      for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
          /* B_i^T D B_j for B = [dx 0; 0 dy; dy dx] */
          K[2 * i][2 * j] += wt * (D11 * dx[i] * dx[j] + D33 * dy[i] * dy[j]);
          K[2 * i][2 * j + 1] +=
              wt * (D12 * dx[i] * dy[j] + D33 * dy[i] * dx[j]);
          K[2 * i + 1][2 * j] +=
              wt * (D12 * dy[i] * dx[j] + D33 * dx[i] * dy[j]);
          K[2 * i + 1][2 * j + 1] +=
              wt * (D11 * dy[i] * dy[j] + D33 * dx[i] * dx[j]);
        }
    }
}

/* The lower band of a symmetric matrix of order n and bandwidth bw, by
 * rows: entry (i, j), i - bw <= j <= i, at a[i w + j - i + bw], w = bw + 1. */
#define BAND(a, w, i, j) ((a)[(size_t)(i) * (w) + (j) - (i) + (w)-1])

/* In place: L L^T, L in the band; -1 when not positive definite. */
static int band_cholesky(double *a, int n, int bw) {
  const int w = bw + 1;
  for (int i = 0; i < n; ++i) {
    const int j0 = i - bw > 0 ? i - bw : 0;
    for (int j = j0; j <= i; ++j) {
      const int k0 = j0 > j - bw ? j0 : j - bw;
      const double *li = &BAND(a, w, i, k0), *lj = &BAND(a, w, j, k0);
      double sum = BAND(a, w, i, j);
      for (int k = 0; k < j - k0; ++k)
        sum -= li[k] * lj[k];
      if (j < i) {
        BAND(a, w, i, j) = sum / BAND(a, w, j, j);
      } else {
        if (!(sum > 0.0))
          return -1;
        BAND(a, w, i, i) = sqrt(sum);
      }
    }
  }
  return 0;
}

/* Solve L L^T x = b in place. */
static void band_solve(const double *a, int n, int bw, double *b) {
  const int w = bw + 1;
  for (int i = 0; i < n; ++i) {
    const int j0 = i - bw > 0 ? i - bw : 0;
    double sum = b[i];
    for (int j = j0; j < i; ++j)
      sum -= BAND(a, w, i, j) * b[j];
    b[i] = sum / BAND(a, w, i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    b[i] /= BAND(a, w, i, i);
    for (int j = (i - bw > 0 ? i - bw : 0); j < i; ++j)
      b[j] -= BAND(a, w, i, j) * b[i];
  }
}

/* A local degree of freedom's global unknowns: up to two (index, weight);
 * none for a fixed one. */
typedef struct {
  int n, idx[2];
  double c[2];
} dofmap;

int fz_strip2d_compliance(fz_strip_law T, const void *ctx, const double *cuts,
                          int ncuts, double nu, int refine, double *C) {
  /* rows and the column step over the local thickness (measured in
   * tests/bench/RESULTS.md, "Issue 19": 1e-3 at t/rho = 1, 1e-4 below 0.4) */
  const int ny = 6 * (refine < 1 ? 1 : refine);
  const double c = 0.3 / (refine < 1 ? 1 : refine);
  const law L = {T, ctx};
  double *xs = NULL;
  int *base = NULL, ns = 0, nel, nfree, N, bw = 0, rc = -1;
  double *A = NULL, *rhs = NULL;

  if (ncuts < 2 || !(cuts[ncuts - 1] > cuts[0]))
    return -1;
  xs = malloc(MAX_STATIONS * sizeof *xs);
  if (!xs)
    return -1;
  /* corner stations, then the mid-stations between them */
  {
    double *cx = malloc(MAX_STATIONS * sizeof *cx);
    int n = 0;
    if (!cx)
      goto done;
    cx[n++] = cuts[0];
    for (int i = 0; i + 1 < ncuts && n >= 0; ++i)
      if (cuts[i + 1] > cuts[i])
        n = piece_stations(&L, cuts[i], cuts[i + 1], c, cx, n,
                           MAX_STATIONS / 2);
    if (n < 2) {
      free(cx);
      goto done;
    }
    for (int i = 0; i + 1 < n; ++i) {
      xs[2 * i] = cx[i];
      xs[2 * i + 1] = 0.5 * (cx[i] + cx[i + 1]);
    }
    xs[2 * (n - 1)] = cx[n - 1];
    ns = 2 * n - 1;
    free(cx);
  }
  for (int i = 0; i < ns; ++i) {
    const double t = T(xs[i], ctx);
    if (!(t > 0.0) || !isfinite(t))
      goto done;
  }
  nel = (ns - 1) / 2;
  /* unknowns: the nodes of stations 1 .. ns - 2 (2 each), then the end
   * body's a, b, theta; station 0 is fixed, station ns - 1 slaved */
  base = malloc((size_t)ns * sizeof *base);
  if (!base)
    goto done;
  nfree = 0;
  for (int i = 0; i < ns; ++i) {
    base[i] = nfree;
    if (i > 0 && i < ns - 1)
      nfree += 2 * (i % 2 ? ny + 1 : 2 * ny + 1);
  }
  N = nfree + 3;

  /* the bandwidth: the largest index span of one element's unknowns (its
   * rows' nodes of three stations, the end body's three last) */
  for (int e = 0; e < nel; ++e)
    for (int j = 0; j < ny; ++j) {
      const int s0 = 2 * e, s2 = 2 * e + 2;
      const int lo = s0 == 0 ? base[1] + 2 * j : base[s0] + 4 * j;
      const int hi = s2 == ns - 1 ? N - 1 : base[s2] + 4 * j + 5;
      if (hi - lo > bw)
        bw = hi - lo;
    }
  A = calloc((size_t)N * (size_t)(bw + 1), sizeof *A);
  rhs = calloc((size_t)N, sizeof *rhs);
  if (!A || !rhs)
    goto done;

  for (int e = 0; e < nel; ++e)
    for (int j = 0; j < ny; ++j) {
      static const int ds_[8] = {0, 2, 2, 0, 1, 2, 1, 0},
                       dr_[8] = {0, 0, 2, 2, 0, 1, 2, 1};
      double x[8], y[8], K[16][16];
      dofmap m[16];
      for (int k = 0; k < 8; ++k) {
        const int s = 2 * e + ds_[k], r = 2 * j + dr_[k];
        const double eta = -1.0 + (double)r / ny;
        const int node = s % 2 ? r / 2 : r;
        x[k] = xs[s];
        y[k] = 0.5 * eta * T(xs[s], ctx);
        if (s == 0) {
          m[2 * k].n = m[2 * k + 1].n = 0;
        } else if (s == ns - 1) {
          /* u = a - theta y, v = b (+ theta (x - x_end) = 0) */
          m[2 * k] = (dofmap){2, {nfree, nfree + 2}, {1.0, -y[k]}};
          m[2 * k + 1] = (dofmap){1, {nfree + 1, 0}, {1.0, 0.0}};
        } else {
          m[2 * k] = (dofmap){1, {base[s] + 2 * node, 0}, {1.0, 0.0}};
          m[2 * k + 1] = (dofmap){1, {base[s] + 2 * node + 1, 0}, {1.0, 0.0}};
        }
      }
      q8_stiffness(x, y, nu, K);
      for (int p = 0; p < 16; ++p)
        for (int q = 0; q < 16; ++q)
          for (int a = 0; a < m[p].n; ++a)
            for (int b = 0; b < m[q].n; ++b) {
              const int I = m[p].idx[a], J = m[q].idx[b];
              if (I >= J && I - J <= bw) /* the lower band */
                BAND(A, bw + 1, I, J) += m[p].c[a] * K[p][q] * m[q].c[b];
              else if (I >= J)
                goto done; /* (the bandwidth above covers every element) */
            }
    }
  rhs[N - 1] = 1.0;
  if (band_cholesky(A, N, bw) == 0) {
    band_solve(A, N, bw, rhs);
    *C = rhs[N - 1];
    rc = isfinite(*C) && *C > 0.0 ? 0 : -1;
  }
done:
  free(A);
  free(rhs);
  free(base);
  free(xs);
  return rc;
}
