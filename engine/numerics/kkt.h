/* Factorisation and solution of the KKT matrix of the equilibrium system.
 *
 * The matrix is assembled dense (the model's assembly code stays simple)
 * but only its structural non-zeros are touched: they are found once,
 * ordered by reverse Cuthill-McKee into a narrow band, and factored by a
 * banded LU with partial pivoting, so cost grows linearly with the number
 * of control points. Allocated once per run; factor and solve never
 * allocate. */
#ifndef FZ_KKT_H
#define FZ_KKT_H

#include <stddef.h>

typedef struct fz_kkt fz_kkt;

/* Workspace for N x N systems whose structural non-zeros are the non-zero
 * entries of @p pattern (dense, row-major; not kept). */
fz_kkt *fz_kkt_new(size_t N, const double *pattern);
void fz_kkt_free(fz_kkt *k);

/* The dense row-major matrix to add entries into before fz_kkt_factor. It
 * is all zero on return from fz_kkt_new and fz_kkt_factor; entries outside
 * the pattern must never be written. */
double *fz_kkt_matrix(fz_kkt *k);

/* Factor (consumes and re-zeroes the dense matrix). Returns 0, or 1 when it
 * is singular to working precision (then *pivot_ratio says how nearly). */
int fz_kkt_factor(fz_kkt *k, double *pivot_ratio);

/* Solve K x = b in place (b becomes x). */
void fz_kkt_solve(fz_kkt *k, double *b);

/* y = A x with the matrix A assembled in the dense buffer (not the factored
 * one), which is left as it is: the residual of iterative refinement
 * against a matrix that is not factored. */
void fz_kkt_apply(const fz_kkt *k, const double *x, double *y);

/* Zero the dense buffer after an assembly that is not factored. */
void fz_kkt_clear(fz_kkt *k);

#endif
