/* Where assembled matrix entries go. Entry (i, j) of the matrix is
 * a[row[i] + col[j]]: a dense row-major matrix has row[i] = i * ld and
 * col[j] = j, the KKT workspace's band (kkt.h) maps both indices through
 * its ordering. The assembly code (beam Hessians, constraint Jacobians, the
 * mass matrix) writes through this and never knows the storage. */
#ifndef FZ_MATREF_H
#define FZ_MATREF_H

#include <stddef.h>

typedef struct fz_mat_ref {
  double *a;
  const size_t *row, *col;
} fz_mat_ref;

static inline void fz_mat_add(const fz_mat_ref *M, size_t i, size_t j,
                              double v) {
  M->a[M->row[i] + M->col[j]] += v;
}

/* A dense row-major n x n matrix @p a with row stride @p ld: allocates the
 * index maps (free them with fz_mat_ref_dense_clear). Returns 0, or -1 out
 * of memory. */
int fz_mat_ref_dense_init(fz_mat_ref *M, double *a, size_t n, size_t ld);
void fz_mat_ref_dense_clear(fz_mat_ref *M);

#endif
