/* Banded KKT solver; see kkt.h. The matrix is indefinite (the multiplier
 * rows have a zero diagonal block), so LU with partial pivoting rather than
 * Cholesky. The matrix is equilibrated first: rows and columns carry different
 * units (N, N mm, mm), and the singularity test on the pivots needs a common
 * scale. */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "kkt.h"

struct fz_kkt {
  size_t N, b, W; /* order, bandwidth, band row length 3b + 1 */
  size_t *brow;   /* brow[i] + inv[j]: entry (i, j) in the band */
  fz_mat_ref ref; /* the band as the assembly code sees it */
  size_t *inv;    /* new index of each original row */
  double *band;   /* N x W: row i holds columns i - b .. i + 2b */
  double *scale;  /* symmetric equilibration D, by new index */
  size_t *perm;   /* perm[new] = old */
  size_t *piv;
  double *rpiv; /* reciprocal pivots, for the back-substitution */
  double *work;
  size_t *last0; /* last structural column of each (new) row */
  size_t *last;  /* the same during elimination (fill from pivoting) */
  int sign;      /* of the determinant, from the last factorisation */
};

static inline double dmax(double a, double b) {
  return a > b ? a : b;
}

/* Band index of (row, col), both in the new ordering. */
#define BAND(k, i, j) ((i) * (k)->W + (j) + (k)->b - (i))

/* Cuthill-McKee from @p start over the component of @p start: appends to
 * perm[*tail ...], marking seen. */
static void cm_from(size_t start, const size_t *ptr, const size_t *adj,
                    const size_t *deg, char *seen, size_t *perm, size_t *tail) {
  size_t head = *tail;
  perm[(*tail)++] = start;
  seen[start] = 1;
  while (head < *tail) {
    size_t v = perm[head++], first = *tail;
    for (size_t e = ptr[v]; e < ptr[v + 1]; ++e)
      if (!seen[adj[e]]) {
        seen[adj[e]] = 1;
        perm[(*tail)++] = adj[e];
      }
    /* Neighbours in order of increasing degree (insertion sort). */
    for (size_t a = first + 1; a < *tail; ++a)
      for (size_t c = a; c > first && deg[perm[c]] < deg[perm[c - 1]]; --c) {
        size_t tmp = perm[c];
        perm[c] = perm[c - 1];
        perm[c - 1] = tmp;
      }
  }
}

/* Bandwidth of the ordering perm[0 .. n) of one component; inv is
 * scratch. */
static size_t band_of(const size_t *perm, size_t n, const size_t *ptr,
                      const size_t *adj, size_t *inv) {
  size_t bw = 0;
  for (size_t i = 0; i < n; ++i)
    inv[perm[i]] = i;
  for (size_t i = 0; i < n; ++i)
    for (size_t e = ptr[perm[i]]; e < ptr[perm[i] + 1]; ++e) {
      const size_t j = inv[adj[e]], d = j > i ? j - i : i - j;
      bw = d > bw ? d : bw;
    }
  return bw;
}

/* Most starting nodes tried per component: the pseudo-peripheral node and
 * nodes of least degree spread over the component (the cost of the
 * banded LU grows with the square of the bandwidth; one start is not
 * always the best: the solid cross's junction and its loop through body 2
 * make the choice matter). */
#define RCM_STARTS 8

/* Reverse Cuthill-McKee ordering of the graph given as CSR (ptr, adj). */
static void rcm(size_t N, const size_t *ptr, const size_t *adj, size_t *perm) {
  size_t *deg = malloc(N * sizeof *deg), *level = malloc(N * sizeof *level);
  size_t *trial = malloc(N * sizeof *trial), *inv = malloc(N * sizeof *inv);
  char *seen = calloc(N, 1), *mark = malloc(N);
  size_t tail = 0;
  for (size_t i = 0; i < N; ++i)
    deg[i] = ptr[i + 1] - ptr[i];
  while (tail < N) {
    /* The component of an unvisited node of least degree (by BFS), and in
     * it a pseudo-peripheral node: the end of a longest BFS path. */
    size_t start = N, ncomp = 0, cands[RCM_STARTS], nc = 0, mindeg;
    size_t best_bw = (size_t)-1;
    for (size_t i = 0; i < N; ++i)
      if (!seen[i] && (start == N || deg[i] < deg[start]))
        start = i;
    for (int sweep = 0; sweep < 2; ++sweep) {
      size_t h = 0, t = 0, last = start;
      memset(mark, 0, N);
      level[t++] = start;
      mark[start] = 1;
      while (h < t) {
        size_t v = level[h++];
        last = v;
        for (size_t e = ptr[v]; e < ptr[v + 1]; ++e)
          if (!mark[adj[e]] && !seen[adj[e]]) {
            mark[adj[e]] = 1;
            level[t++] = adj[e];
          }
      }
      ncomp = t;
      start = last;
    }
    /* Candidates: the peripheral node, then least-degree nodes of the
     * component, evenly spread over it. */
    cands[nc++] = start;
    mindeg = deg[start];
    for (size_t i = 0; i < ncomp; ++i)
      mindeg = deg[level[i]] < mindeg ? deg[level[i]] : mindeg;
    {
      size_t nmin = 0, k = 0;
      for (size_t i = 0; i < ncomp; ++i)
        nmin += deg[level[i]] == mindeg;
      for (size_t i = 0; i < ncomp && nc < RCM_STARTS; ++i)
        if (deg[level[i]] == mindeg && level[i] != start &&
            (k++ * (RCM_STARTS - 1)) % (nmin > 0 ? nmin : 1) < RCM_STARTS - 1)
          cands[nc++] = level[i];
    }
    for (size_t c = 0; c < nc; ++c) {
      size_t t = 0, bw;
      for (size_t i = 0; i < ncomp; ++i)
        seen[level[i]] = 0;
      cm_from(cands[c], ptr, adj, deg, seen, trial, &t);
      bw = band_of(trial, t, ptr, adj, inv);
      /* Another start must narrow the band by a fifth to replace the
       * peripheral one: the elimination order also decides the LU's
       * accuracy (measured: the circular hinge's centrodes at a 1e-13
       * tolerance, 1.1e-7 mm from the peripheral start, 6.4e-7 mm from
       * one that narrows its band from 14 to 12). */
      if (c == 0 || 5 * bw <= 4 * best_bw) {
        best_bw = bw;
        memcpy(perm + tail, trial, t * sizeof *trial);
      }
    }
    for (size_t i = 0; i < ncomp; ++i)
      seen[level[i]] = 1;
    tail += ncomp;
  }
  for (size_t i = 0; i < N / 2; ++i) { /* reverse */
    size_t tmp = perm[i];
    perm[i] = perm[N - 1 - i];
    perm[N - 1 - i] = tmp;
  }
  free(deg);
  free(level);
  free(trial);
  free(inv);
  free(seen);
  free(mark);
}

fz_kkt *fz_kkt_new(size_t N, const size_t *rowptr, const size_t *col) {
  fz_kkt *k = calloc(1, sizeof *k);
  size_t *ptr = NULL, *adj = NULL, *inv = NULL, nnz = rowptr[N], e;
  if (!k)
    return NULL;
  k->N = N;
  ptr = malloc((N + 1) * sizeof *ptr);
  adj = malloc((nnz + 1) * sizeof *adj);
  inv = k->inv = malloc(N * sizeof *inv);
  k->perm = malloc(N * sizeof *k->perm);
  k->brow = malloc(N * sizeof *k->brow);
  k->scale = malloc(N * sizeof *k->scale);
  k->piv = malloc(N * sizeof *k->piv);
  k->rpiv = malloc(N * sizeof *k->rpiv);
  k->work = malloc(N * sizeof *k->work);
  if (!ptr || !adj || !inv || !k->perm || !k->brow || !k->scale || !k->piv ||
      !k->rpiv || !k->work) {
    free(ptr);
    free(adj);
    fz_kkt_free(k);
    return NULL;
  }
  /* Adjacency without the diagonal (the pattern is symmetric). */
  e = 0;
  for (size_t i = 0; i < N; ++i) {
    ptr[i] = e;
    for (size_t q = rowptr[i]; q < rowptr[i + 1]; ++q)
      if (col[q] != i)
        adj[e++] = col[q];
  }
  ptr[N] = e;
  rcm(N, ptr, adj, k->perm);
  for (size_t i = 0; i < N; ++i)
    inv[k->perm[i]] = i;
  k->b = 0;
  for (size_t i = 0; i < N; ++i)
    for (size_t q = ptr[i]; q < ptr[i + 1]; ++q) {
      size_t a = inv[i], c = inv[adj[q]];
      size_t d = a > c ? a - c : c - a;
      if (d > k->b)
        k->b = d;
    }
  k->W = 3 * k->b + 1;
  k->band = calloc(N * k->W, sizeof *k->band);
  k->last0 = calloc(N, sizeof *k->last0);
  k->last = calloc(N, sizeof *k->last);
  free(ptr);
  free(adj);
  if (!k->band || !k->last0 || !k->last) {
    fz_kkt_free(k);
    return NULL;
  }
  /* Entry (i, j) in the band: row inv[i], column inv[j], i.e.
   * BAND(inv[i], inv[j]) = inv[i] * (W - 1) + b + inv[j]. */
  for (size_t i = 0; i < N; ++i)
    k->brow[i] = inv[i] * (k->W - 1) + k->b;
  k->ref.a = k->band;
  k->ref.row = k->brow;
  k->ref.col = k->inv;
  /* The structural extent of each (new) row: its last column, at least
   * the diagonal (a zero diagonal is still a stored entry). */
  for (size_t i = 0; i < N; ++i) {
    k->last0[inv[i]] = inv[i] > k->last0[inv[i]] ? inv[i] : k->last0[inv[i]];
    for (size_t q = rowptr[i]; q < rowptr[i + 1]; ++q)
      if (inv[col[q]] > k->last0[inv[i]])
        k->last0[inv[i]] = inv[col[q]];
  }
  return k;
}

void fz_kkt_free(fz_kkt *k) {
  if (!k)
    return;
  free(k->brow);
  free(k->inv);
  free(k->band);
  free(k->last0);
  free(k->last);
  free(k->scale);
  free(k->perm);
  free(k->piv);
  free(k->rpiv);
  free(k->work);
  free(k);
}

const fz_mat_ref *fz_kkt_matrix(fz_kkt *k) {
  /* Zero what the last factorisation wrote: row r from column r - b to
   * its extent after pivoting (at least the pattern's), not the whole
   * band. */
  const size_t N = k->N, b = k->b, W = k->W;
  for (size_t r = 0; r < N; ++r) {
    const size_t end = k->last[r] > k->last0[r] ? k->last[r] : k->last0[r];
    memset(k->band + r * W, 0, (end + b - r + 1) * sizeof *k->band);
    k->last[r] = k->last0[r];
  }
  return &k->ref;
}

size_t fz_kkt_bandwidth(const fz_kkt *k) {
  return k->b;
}

int fz_kkt_det_sign(const fz_kkt *k) {
  return k->sign;
}
int fz_kkt_factor(fz_kkt *k, double *pivot_ratio) {
  const size_t N = k->N, b = k->b, W = k->W;
  double *B = k->band, umin = HUGE_VAL, umax = 0.0;

  double *w1 = k->scale, *w2 = k->work;
  /* Row maxima of the assembled matrix (columns r - b .. r + b of row r;
   * the fill columns beyond are still zero). */
  for (size_t r = 0; r < N; ++r) {
    const double *row = B + r * W;
    double mx = 0.0;
    for (size_t j = 0; j <= 2 * b; ++j)
      mx = dmax(mx, fabs(row[j]));
    w1[r] = mx;
  }
  /* Symmetric equilibration D K D, two Ruiz sweeps: every row and column
   * scaled by the inverse square root of its largest entry, twice. K is
   * symmetric, so row and column maxima agree. The second sweep's maxima
   * are taken from the first's scaling without applying it, so the band
   * is rescaled once, by the product. */
  for (size_t i = 0; i < N; ++i)
    w1[i] = w1[i] > 0.0 ? 1.0 / sqrt(w1[i]) : 1.0;
  for (size_t i = 0; i < N; ++i) {
    const size_t j0 = i > b ? i - b : 0, j1 = i + b < N ? i + b : N - 1;
    const double *row = B + BAND(k, i, 0);
    double mx = 0.0, m2 = 0.0; /* two chains: maxima do not round */
    size_t j = j0;
    for (; j + 1 <= j1; j += 2) {
      mx = dmax(mx, fabs(row[j]) * w1[j]);
      m2 = dmax(m2, fabs(row[j + 1]) * w1[j + 1]);
    }
    if (j <= j1)
      mx = dmax(mx, fabs(row[j]) * w1[j]);
    mx = dmax(mx, m2) * w1[i];
    w2[i] = w1[i] * (mx > 0.0 ? 1.0 / sqrt(mx) : 1.0);
  }
  memcpy(k->scale, w2, N * sizeof *w2);
  for (size_t i = 0; i < N; ++i) {
    const size_t j0 = i > b ? i - b : 0, j1 = i + b < N ? i + b : N - 1;
    const double di = k->scale[i];
    double *row = B + BAND(k, i, 0);
    for (size_t j = j0; j <= j1; ++j)
      row[j] *= di * k->scale[j];
  }
  memcpy(k->last, k->last0, N * sizeof *k->last);
  k->sign = 1;
  for (size_t c = 0; c < N; ++c) {
    const size_t rlast = c + b < N ? c + b : N - 1;
    const size_t clast = c + 2 * b < N ? c + 2 * b : N - 1;
    size_t p = c;
    double best = fabs(B[BAND(k, c, c)]), pv;
    for (size_t r = c + 1; r <= rlast; ++r)
      if (fabs(B[BAND(k, r, c)]) > best) {
        best = fabs(B[BAND(k, r, c)]);
        p = r;
      }
    k->piv[c] = p;
    if (p != c) {
      const size_t end = k->last[c] > k->last[p] ? k->last[c] : k->last[p];
      size_t tl;
      for (size_t j = c; j <= end; ++j) {
        double t = B[BAND(k, c, j)];
        B[BAND(k, c, j)] = B[BAND(k, p, j)];
        B[BAND(k, p, j)] = t;
      }
      tl = k->last[c];
      k->last[c] = k->last[p];
      k->last[p] = tl;
    }
    pv = B[BAND(k, c, c)];
    /* det(P K Q) = det K for the symmetric ordering and the positive
     * scaling; each row exchange and negative pivot flips the sign. */
    if ((p != c) != (pv < 0.0))
      k->sign = -k->sign;
    umin = fabs(pv) < umin ? fabs(pv) : umin;
    umax = dmax(umax, fabs(pv));
    if (pv == 0.0) {
      k->rpiv[c] = 0.0;
      continue; /* singular; reported below, the solve is not used */
    }
    k->rpiv[c] = 1.0 / pv;
    {
      /* Only the structural extent of the pivot row (tracked through
       * pivoting) is swept, not the whole 2b of the fill bound. */
      /* Rows r and c are distinct: restrict lets the update vectorise. */
      const double *restrict Bc = B + BAND(k, c, 0), rp = k->rpiv[c];
      const size_t end = k->last[c] < clast ? k->last[c] : clast;
      for (size_t r = c + 1; r <= rlast; ++r) {
        double *restrict Br = B + BAND(k, r, 0), l = Br[c] * rp;
        if (l == 0.0)
          continue;
        Br[c] = l;
        for (size_t j = c + 1; j <= end; ++j)
          Br[j] -= l * Bc[j];
        if (end > k->last[r])
          k->last[r] = end;
      }
    }
  }
  if (pivot_ratio)
    *pivot_ratio = umax > 0.0 ? umin / umax : 0.0;
  return !(umin > 1e-14 * umax) || !isfinite(umax);
}

/* Solve with the factors in the permuted, equilibrated space (y in place). */
static void lu_solve(const fz_kkt *k, double *y) {
  const size_t N = k->N, b = k->b;
  const double *B = k->band;
  for (size_t c = 0; c < N; ++c) { /* P and L */
    const size_t rlast = c + b < N ? c + b : N - 1;
    if (k->piv[c] != c) {
      double t = y[c];
      y[c] = y[k->piv[c]];
      y[k->piv[c]] = t;
    }
    for (size_t r = c + 1; r <= rlast; ++r)
      y[r] -= B[BAND(k, r, c)] * y[c];
  }
  for (size_t c = N; c-- > 0;) { /* U, row c spans c .. last[c] */
    const size_t clast = k->last[c];
    const double *Bc = B + BAND(k, c, 0);
    double s = 0.0;
    /* Farthest first: only the last term waits for y[c + 1], so the rows'
     * sums overlap instead of forming one long dependency chain. */
    for (size_t j = clast; j > c; --j)
      s += Bc[j] * y[j];
    y[c] = (y[c] - s) * k->rpiv[c];
  }
}

void fz_kkt_solve(fz_kkt *k, double *x) {
  const size_t N = k->N;
  double *y = k->work;
  for (size_t i = 0; i < N; ++i)
    y[i] = x[k->perm[i]] * k->scale[i];
  lu_solve(k, y);
  for (size_t i = 0; i < N; ++i)
    x[k->perm[i]] = y[i] * k->scale[i];
}
