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

/* Start an assembly: the matrix is zeroed (the factors of the last
 * fz_kkt_factor are gone) and entries are added through the returned
 * reference (original numbering) before fz_kkt_factor; entries outside the
 * pattern must never be written. */
const fz_mat_ref *fz_kkt_matrix(fz_kkt *k);

/* Half bandwidth after the ordering. */
size_t fz_kkt_bandwidth(const fz_kkt *k);

/* Factor the assembled matrix in place. Returns 0, or 1 when it
 * is singular to working precision (then *pivot_ratio says how nearly). */
int fz_kkt_factor(fz_kkt *k, double *pivot_ratio);

/* Sign of the determinant of the last factored matrix (+1 or -1). For a
 * KKT matrix with nc independent constraint rows it is (-1)^(nc + m), m the
 * number of negative eigenvalues of the stiffness reduced to the
 * constraints' null space: a change along the path is a critical point. */
int fz_kkt_det_sign(const fz_kkt *k);

/* Solve K x = b in place (b becomes x). */
void fz_kkt_solve(fz_kkt *k, double *b);

#endif
