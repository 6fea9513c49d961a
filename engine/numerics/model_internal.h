/* The model's internals, shared by the model, the solvers and the tests
 * that need them; not installed. */
#ifndef FZ_MODEL_INTERNAL_H
#define FZ_MODEL_INTERNAL_H

#include <flexzoo/model.h>

#include "beam.h"
#include "constraint.h"
#include "matref.h"

/* An intermediate rigid body (fz_builder_api::add_body). */
typedef struct fz_model_body {
  double origin[2];     /* frame origin in the reference configuration, mm */
  double mass, inertia; /* t, t mm^2 about the origin (0: massless) */
} fz_model_body;

struct fz_model {
  const fz_hinge_type *type;
  double *params; /* copy, alive as long as the model (thickness laws) */
  int nsplines;
  fz_beam *beams;
  size_t *off;          /* offset of each spline's coordinates in q */
  size_t ndof;          /* splines' coordinates + body 2's (X, Y, th) */
  size_t body_off;      /* offset of body 2's coordinates; the intermediate
                           bodies' (X, Y, th) follow (fz_model_body_offset) */
  int nbodies;          /* moving bodies: body 2 and the intermediate ones */
  fz_model_body *extra; /* the intermediate ones, body ids 2, 3, ... */
  void **user_data;     /* per spline: its thickness law's data (owned) */
  size_t nc;            /* constraint rows, drive last */
  int ncons;
  fz_constraint *cons;
  double ref_body[2]; /* body-2 reference point in the body-2 frame */
  double origin[2];   /* body-2 frame origin in the reference configuration */
  double pivot[2];
  double lscale;
  /* E * depth (N/mm): the beams are built with E = depth = 1, so the
   * solver works in units of the section's stiffness, where its numbers do
   * not depend on E or depth (the solution scales exactly with them);
   * energies, forces, multipliers and the mass matrix are divided by it,
   * and what leaves the model (torque, public energies) is multiplied. */
  double stiff;
  double depth;                     /* mm */
  double body2_mass, body2_inertia; /* t, t mm^2: set with the mass matrix
                                       (NaN before) */
  /* Mass matrix (dynamic mode and frequencies only): upper triangle and
   * diagonal as triplets; body 2 is a block centred on its frame origin. */
  size_t mass_nnz;
  size_t *mass_i, *mass_j;
  double *mass_v;
  /* Loads on body 2 (loads.c), in solver units (divided by E * depth),
   * scaled by the load factor. */
  int nloads;
  struct fz_model_load *loads;
  double load_factor;
  /* drive.kind: load: the drive constraint is gone, body 2 is free in x,
   * y and theta (loads.c). */
  int free_rotation;
};


/* A load as the model holds it: force or moment over E * depth, its point
 * in the body-2 frame. */
typedef struct fz_model_load {
  int kind; /* enum fz_load_kind */
  double f[2], mom;
  double r[2];
  int follower;
} fz_model_load;

/* The loads' part of the equilibrium system at q (loads.c): F[0..ndof) +=
 * -lf Q(q) (Q the generalised external forces), K += -lf dQ/dq (the
 * geometric stiffness of the loads; not symmetric for followers), d1 +=
 * that times v, d2 += -lf D2Q[v, v]; any output may be NULL. */
void fz_loads_kkt(const fz_model *m, const double *q, double *F,
                  const fz_mat_ref *K);
void fz_loads_dir(const fz_model *m, const double *q, double lf,
                  const double *v, double *d1, double *d2);
/* dF/d(load factor) = -Q(q) into F[0..ndof) (overwritten; the rest 0). */
void fz_loads_param(const fz_model *m, const double *q, double *F);

/*
 * Residual and Jacobian of the equilibrium system in x = (q, lambda):
 *   F = [ grad U - Phi_q^T lambda ; -Phi(q, theta) ],
 *   K = [ H - sum lambda_k d2Phi_k , -Phi_q^T ; -Phi_q , 0 ]   (symmetric).
 * K's entries are *added* through the reference (the KKT workspace's band,
 * kkt.h, or a dense matrix); F is overwritten. Either may be NULL.
 */
void fz_model_kkt(const fz_model *m, const double *x, double theta, double *F,
                  const fz_mat_ref *K);

/* Along v (length ndof + nc) at x, without forming a matrix: d1 = K(x) v,
 * the KKT matrix times v, and d2 = D2F(x)[v, v], the residual's second
 * directional derivative (the drive angle enters F linearly, so a path
 * direction (v, dtheta) has the same). Either may be NULL; both are
 * overwritten. Exact to round-off: strain-space jets at the Gauss points,
 * the constraints' closed forms. */
void fz_model_kkt_dir(const fz_model *m, const double *x, const double *v,
                      double *d1, double *d2);

/* Add scale * M into K, both triangles. */
void fz_model_mass_add(const fz_model *m, double scale, const fz_mat_ref *K);
/* out += M v (v and out of length ndof). */
void fz_model_mass_apply(const fz_model *m, const double *v, double *out);

/* The KKT workspace of a model (kkt.h), its pattern from the model's
 * structure (the mass matrix's included). NULL when out of memory. */
struct fz_kkt *fz_model_kkt_workspace(const fz_model *m);

/* Structural check before the first solve (model_check.c): the KKT matrix
 * at the reference configuration must be regular; if not, the spline or
 * body that can move freely, the redundant constraints, or a beam with
 * too few Gauss points are named in @p err. Returns 0 or < 0. */
int fz_model_check(const fz_model *m, fz_error *err);

#endif
