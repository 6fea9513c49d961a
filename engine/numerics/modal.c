/* Natural frequencies of the linearised system about an equilibrium: the
 * generalised symmetric eigenproblem K_t z = omega^2 M z restricted to the
 * tangent space of the constraints (the drive included, so body 2's
 * rotation is held). K_t is the Hessian of the Lagrangian (the KKT matrix's
 * upper-left block, with the constraint curvature terms). Body 2 may be
 * massless, so the problem is solved as M z = mu K z (K positive definite
 * at a stable equilibrium), omega^2 = 1 / mu for mu > 0. Dense: called at
 * output points only. */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include <flexzoo/solver.h>

#include "model_internal.h"

/* Dense: n^2 doubles and n^3 operations. 3000 coordinates are 72 MB per
 * matrix and seconds per output point. */
#define FZ_MODAL_MAX_DOFS 3000

static int cmp_desc(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x < y) - (x > y);
}

int fz_modal_frequencies(const fz_model *m, const double *x, int nwant,
                         double *hz, fz_error *err) {
  const size_t n = m->ndof, nc = m->nc;
  size_t r = n - nc, k;
  double *J = NULL, *mu = NULL, *nlam = NULL;
  fz_mat_ref mref = {NULL, NULL, NULL};
  gsl_matrix *JT = NULL, *Q = NULL, *R = NULL, *Kr = NULL, *Mr = NULL,
             *T = NULL, *Mf = NULL, *Kf = NULL;
  gsl_vector *tau = NULL, *eval = NULL;
  gsl_eigen_gensymm_workspace *ws = NULL;
  int rc = 0, status;

  if (m->mass_nnz == 0)
    return fz_error_set(err, -1, "frequencies need the mass matrix");
  if (nc >= n)
    return fz_error_set(err, -1, "no free degree of freedom to vibrate");
  if (n > FZ_MODAL_MAX_DOFS)
    return fz_error_set(err, -1,
                        "natural frequencies use a dense eigensolver, for at "
                        "most %d coordinates; this model has %zu (use fewer "
                        "control points)",
                        FZ_MODAL_MAX_DOFS, n);
  J = calloc(nc * n, sizeof *J);
  nlam = malloc(nc * sizeof *nlam);
  mu = malloc(r * sizeof *mu);
  JT = gsl_matrix_alloc(n, nc);
  Q = gsl_matrix_alloc(n, n);
  R = gsl_matrix_alloc(n, nc);
  tau = gsl_vector_alloc(nc);
  Kf = gsl_matrix_calloc(n, n);
  Mf = gsl_matrix_calloc(n, n);
  T = gsl_matrix_alloc(r, n);
  Kr = gsl_matrix_alloc(r, r);
  Mr = gsl_matrix_alloc(r, r);
  eval = gsl_vector_alloc(r);
  ws = gsl_eigen_gensymm_alloc(r);
  if (!J || !nlam || !mu || !JT || !Q || !R || !tau || !Kf || !Mf || !T ||
      !Kr || !Mr || !eval || !ws) {
    rc = fz_error_set(err, -1, "out of memory for the modal analysis");
    goto done;
  }
  /* The Hessian of the Lagrangian U - lambda . Phi (the KKT matrix's upper
   * left block), and the mass matrix. */
  /* In physical units: the public Hessian is, the multipliers and the
   * stored mass matrix are in units of E * depth. */
  fz_model_hessian(m, x, Kf->data);
  for (size_t i = 0; i < nc; ++i)
    nlam[i] = -m->stiff * x[n + i];
  fz_model_constraint_hessian_add(m, x, nlam, Kf->data);
  if (fz_mat_ref_dense_init(&mref, Mf->data, n, Mf->tda) < 0) {
    rc = fz_error_set(err, -1, "out of memory for the modal analysis");
    goto done;
  }
  /* The loads' geometric stiffness (dead loads: symmetric; a follower's is
   * not, and the scenario refuses frequencies with one), in N/mm. */
  if (m->nloads > 0) {
    fz_mat_ref kref = {NULL, NULL, NULL};
    if (fz_mat_ref_dense_init(&kref, Kf->data, n, Kf->tda) < 0) {
      rc = fz_error_set(err, -1, "out of memory for the modal analysis");
      goto done;
    }
    {
      /* fz_loads_kkt adds in solver units; scale the block after. */
      double before[9];
      const size_t b = m->body_off;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          before[3 * i + j] = gsl_matrix_get(Kf, b + (size_t)i, b + (size_t)j);
      fz_loads_kkt(m, x, NULL, &kref);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double v = gsl_matrix_get(Kf, b + (size_t)i, b + (size_t)j);
          gsl_matrix_set(Kf, b + (size_t)i, b + (size_t)j,
                         before[3 * i + j] +
                             m->stiff * (v - before[3 * i + j]));
        }
    }
    fz_mat_ref_dense_clear(&kref);
  }
  fz_model_mass_add(m, m->stiff, &mref);
  fz_model_constraint_jacobian(m, x, J);
  for (size_t i = 0; i < nc; ++i)
    for (size_t j = 0; j < n; ++j)
      gsl_matrix_set(JT, j, i, J[i * n + j]);
  /* Null space of the constraint Jacobian: the last n - nc columns of Q in
   * J^T = Q R. */
  if (gsl_linalg_QR_decomp(JT, tau) != GSL_SUCCESS ||
      gsl_linalg_QR_unpack(JT, tau, Q, R) != GSL_SUCCESS) {
    rc = fz_error_set(err, -1,
                      "modal analysis: the constraint Jacobian has no QR "
                      "factorisation (non-finite state?)");
    goto done;
  }
  {
    gsl_matrix_view Z = gsl_matrix_submatrix(Q, 0, nc, n, r);
    if (gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, &Z.matrix, Kf, 0.0, T) ||
        gsl_blas_dgemm(CblasNoTrans, CblasNoTrans, 1.0, T, &Z.matrix, 0.0,
                       Kr) ||
        gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, &Z.matrix, Mf, 0.0, T) ||
        gsl_blas_dgemm(CblasNoTrans, CblasNoTrans, 1.0, T, &Z.matrix, 0.0,
                       Mr)) {
      rc = fz_error_set(err, -1, "modal analysis: reduction failed");
      goto done;
    }
  }
  /* M z = mu K z: needs K positive definite (a stable equilibrium). Kept
   * copies: gensymm overwrites its matrices. */
  {
    gsl_matrix *K2 = gsl_matrix_alloc(r, r), *M2 = gsl_matrix_alloc(r, r);
    if (!K2 || !M2) {
      gsl_matrix_free(K2);
      gsl_matrix_free(M2);
      rc = fz_error_set(err, -1, "out of memory for the modal analysis");
      goto done;
    }
    gsl_matrix_memcpy(K2, Kr);
    gsl_matrix_memcpy(M2, Mr);
    status = gsl_eigen_gensymm(Mr, Kr, eval, ws);
    if (status == GSL_SUCCESS) {
      for (k = 0; k < r; ++k)
        mu[k] = gsl_vector_get(eval, k);
      qsort(mu, r, sizeof *mu, cmp_desc);
      for (int i = 0; i < nwant; ++i)
        hz[i] = (size_t)i < r && mu[i] > 0.0 ? 1.0 / (2.0 * M_PI * sqrt(mu[i]))
                                             : NAN;
    } else {
      /* K is not positive definite: an unstable equilibrium. With the mass
       * positive definite, K z = w^2 M z still has real roots; a mode of
       * negative w^2 diverges instead of vibrating: 0 Hz, and the caller
       * is told (return 1). */
      status = gsl_eigen_gensymm(K2, M2, eval, ws);
      if (status != GSL_SUCCESS) {
        gsl_matrix_free(K2);
        gsl_matrix_free(M2);
        rc = fz_error_set(err, -1,
                          "the reduced stiffness is not positive definite (an "
                          "unstable equilibrium) and the mass matrix is "
                          "singular: no frequencies");
        goto done;
      }
      for (k = 0; k < r; ++k)
        mu[k] = -gsl_vector_get(eval, k); /* descending w^2 -> ascending */
      qsort(mu, r, sizeof *mu, cmp_desc);
      for (int i = 0; i < nwant; ++i) {
        const double w2 = (size_t)i < r ? -mu[i] : NAN;
        hz[i] = w2 > 0.0 ? sqrt(w2) / (2.0 * M_PI) : 0.0;
      }
      rc = 1;
    }
    gsl_matrix_free(K2);
    gsl_matrix_free(M2);
  }
done:
  fz_mat_ref_dense_clear(&mref);
  free(nlam);
  free(J);
  free(mu);
  gsl_matrix_free(JT);
  gsl_matrix_free(Q);
  gsl_matrix_free(R);
  gsl_vector_free(tau);
  gsl_matrix_free(Kf);
  gsl_matrix_free(Mf);
  gsl_matrix_free(T);
  gsl_matrix_free(Kr);
  gsl_matrix_free(Mr);
  gsl_vector_free(eval);
  if (ws)
    gsl_eigen_gensymm_free(ws);
  return rc;
}
