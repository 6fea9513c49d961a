/* External loads on body 2 (DESIGN.md 6.1): forces at body-2 points, dead
 * (constant direction) or followers (turning with body 2), and moments,
 * all scaled by the model's load factor.
 *
 * Body 2's coordinates are (X, Y, phi): its frame origin and angle. A load
 * at the body point r (body frame) acts at X + R(phi) r; with v = R(phi) r
 * its generalised forces Q = (Qx, Qy, Qphi) are
 *   dead force F:      (Fx, Fy, v x F),
 *   follower force Fb: (w, r x Fb) with w = R(phi) Fb (v x w = r x Fb),
 *   moment M:          (0, 0, M).
 * The residual carries -lf Q and the KKT matrix -lf dQ/dq, which is the
 * loads' geometric stiffness: d(v x F)/dphi = -v . F for a dead force (a
 * symmetric term), dw/dphi = (-w_y, w_x) for a follower (in the force rows
 * only: not symmetric, the load is not conservative). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model_internal.h"

static void rotate(double c, double s, const double a[2], double out[2]) {
  out[0] = c * a[0] - s * a[1];
  out[1] = s * a[0] + c * a[1];
}

int fz_model_set_loads(fz_model *m, const fz_load *loads, int n,
                       fz_error *err) {
  fz_model_load *l = NULL;
  if (n < 0 || n > FZ_MAX_LOADS)
    return fz_error_set(err, -1, "%d loads: at most %d", n, FZ_MAX_LOADS);
  if (n > 0 && !(l = calloc((size_t)n, sizeof *l)))
    return fz_error_set(err, -1, "out of memory");
  for (int k = 0; k < n; ++k) {
    const fz_load *in = &loads[k];
    const double sc = 1.0 / m->stiff; /* solver units */
    if (!isfinite(in->force[0]) || !isfinite(in->force[1]) ||
        !isfinite(in->moment) ||
        (in->at_given && (!isfinite(in->at[0]) || !isfinite(in->at[1])))) {
      free(l);
      return fz_error_set(err, -1, "load %d: not a finite number", k + 1);
    }
    l[k].kind = in->kind;
    l[k].f[0] = in->force[0] * sc;
    l[k].f[1] = in->force[1] * sc;
    l[k].mom = in->moment * sc;
    l[k].follower = in->follower;
    /* The reference configuration has body 2 unrotated at its origin. */
    if (in->at_given) {
      l[k].r[0] = in->at[0] - m->origin[0];
      l[k].r[1] = in->at[1] - m->origin[1];
    } else {
      l[k].r[0] = m->ref_body[0];
      l[k].r[1] = m->ref_body[1];
    }
  }
  free(m->loads);
  m->loads = l;
  m->nloads = n;
  return 0;
}

void fz_model_set_load_factor(fz_model *m, double lf) {
  m->load_factor = lf;
}

double fz_model_load_factor(const fz_model *m) {
  return m->load_factor;
}

int fz_model_load_count(const fz_model *m) {
  return m->nloads;
}

int fz_model_release_rotation(fz_model *m) {
  /* The drive is the last constraint and the last row (model.c). */
  if (m->free_rotation || m->ncons == 0 ||
      m->cons[m->ncons - 1].type != FZ_C_DRIVE)
    return -1;
  --m->ncons;
  --m->nc;
  m->free_rotation = 1;
  return 0;
}

int fz_model_rotation_free(const fz_model *m) {
  return m->free_rotation;
}

/* Q and its derivatives in phi at q for load l: Q, dQ/dphi, d2Q/dphi2
 * (each (x, y, phi)); Q depends on body 2's angle only. */
static void load_q(const fz_model_load *l, double phi, double Q[3],
                   double dQ[3], double d2Q[3]) {
  const double c = cos(phi), s = sin(phi);
  memset(Q, 0, 3 * sizeof *Q);
  memset(dQ, 0, 3 * sizeof *dQ);
  memset(d2Q, 0, 3 * sizeof *d2Q);
  if (l->kind == FZ_LOAD_MOMENT) {
    Q[2] = l->mom;
    return;
  }
  if (l->follower) {
    double w[2];
    rotate(c, s, l->f, w);
    Q[0] = w[0];
    Q[1] = w[1];
    Q[2] = l->r[0] * l->f[1] - l->r[1] * l->f[0];
    dQ[0] = -w[1];
    dQ[1] = w[0];
    d2Q[0] = -w[0];
    d2Q[1] = -w[1];
  } else {
    double v[2];
    rotate(c, s, l->r, v);
    Q[0] = l->f[0];
    Q[1] = l->f[1];
    Q[2] = v[0] * l->f[1] - v[1] * l->f[0];
    dQ[2] = -(v[0] * l->f[0] + v[1] * l->f[1]);
    d2Q[2] = -Q[2];
  }
}

void fz_loads_kkt(const fz_model *m, const double *q, double *F,
                  const fz_mat_ref *K) {
  const double lf = m->load_factor, phi = q[m->body_off + 2];
  const size_t b = m->body_off;
  if (m->nloads == 0 || lf == 0.0)
    return;
  for (int k = 0; k < m->nloads; ++k) {
    double Q[3], dQ[3], d2Q[3];
    load_q(&m->loads[k], phi, Q, dQ, d2Q);
    for (int i = 0; i < 3; ++i) {
      if (F)
        F[b + i] -= lf * Q[i];
      if (K && dQ[i] != 0.0)
        fz_mat_add(K, b + i, b + 2, -lf * dQ[i]);
    }
  }
}

void fz_loads_dir(const fz_model *m, const double *q, double lf,
                  const double *v, double *d1, double *d2) {
  const double phi = q[m->body_off + 2];
  const size_t b = m->body_off;
  const double dphi = v[b + 2];
  if (m->nloads == 0 || lf == 0.0)
    return;
  for (int k = 0; k < m->nloads; ++k) {
    double Q[3], dQ[3], d2Q[3];
    load_q(&m->loads[k], phi, Q, dQ, d2Q);
    for (int i = 0; i < 3; ++i) {
      if (d1)
        d1[b + i] -= lf * dQ[i] * dphi;
      if (d2)
        d2[b + i] -= lf * d2Q[i] * dphi * dphi;
    }
  }
}

void fz_loads_param(const fz_model *m, const double *q, double *F) {
  const double phi = q[m->body_off + 2];
  const size_t b = m->body_off;
  memset(F, 0, (m->ndof + m->nc) * sizeof *F);
  for (int k = 0; k < m->nloads; ++k) {
    double Q[3], dQ[3], d2Q[3];
    load_q(&m->loads[k], phi, Q, dQ, d2Q);
    for (int i = 0; i < 3; ++i)
      F[b + i] -= Q[i];
  }
}
