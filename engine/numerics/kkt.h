/* Factorisation and solution of the KKT matrix of the equilibrium system.
 *
 * The matrix is assembled straight into a band: its structural non-zeros
 * (given once, as a sparse pattern) are ordered by reverse Cuthill-McKee
 * into a narrow band, the assembly code adds entries through a
 * fz_mat_ref (matref.h) that maps indices into that band, and a banded LU
 * with partial pivoting factors it. Memory and time grow linearly with the
 * number of control points: no N x N array anywhere. Allocated once per
 * run; factor and solve never allocate. */
#ifndef FZ_KKT_H
#define FZ_KKT_H

#include <stddef.h>

#include "matref.h"

typedef struct fz_kkt fz_kkt;

/* Workspace for N x N symmetric systems whose structural non-zeros are the
 * CSR pattern (rowptr[N + 1], col[]) of both triangles; the diagonal is
 * always stored. The pattern is copied. NULL when out of memory. */
fz_kkt *fz_kkt_new(size_t N, const size_t *rowptr, const size_t *col);
void fz_kkt_free(fz_kkt *k);

/* The matrix to add entries into before fz_kkt_factor (original
 * numbering). It is all zero on return from fz_kkt_new and fz_kkt_factor;
 * entries outside the pattern must never be written. */
const fz_mat_ref *fz_kkt_matrix(fz_kkt *k);

/* Half bandwidth after the ordering. */
size_t fz_kkt_bandwidth(const fz_kkt *k);

/* Factor (consumes and re-zeroes the assembled matrix). Returns 0, or 1 when it
 * is singular to working precision (then *pivot_ratio says how nearly). */
int fz_kkt_factor(fz_kkt *k, double *pivot_ratio);

/* Solve K x = b in place (b becomes x). */
void fz_kkt_solve(fz_kkt *k, double *b);

/* y = A x with the matrix A assembled (not the factored one), which is
 * left as it is: the residual of iterative refinement against a matrix
 * that is not factored. */
void fz_kkt_apply(const fz_kkt *k, const double *x, double *y);

/* Zero the assembled matrix after an assembly that is not factored. */
void fz_kkt_clear(fz_kkt *k);

#endif
