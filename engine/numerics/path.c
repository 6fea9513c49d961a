/* Path points from the model's state (path.h). */
#include <config.h>

#include <math.h>
#include <string.h>

#include "model_internal.h"
#include "path.h"

#define DEG (M_PI / 180.0)

void fz_path_point_set(const fz_model *m, const double *x, double theta,
                       int order, const double d1[3], double dtorque,
                       const double d2[3], fz_path_point *pt) {
  memset(pt, 0, sizeof *pt);
  pt->theta = theta;
  /* The drive's multiplier; a free body 2 has no drive. */
  pt->torque = m->free_rotation ? 0.0 : m->stiff * x[m->ndof + m->nc - 1];
  fz_model_reference_point(m, x, pt->z);
  fz_model_frame_origin(m, x, pt->origin);
  pt->q = x;
  pt->lambda = x + m->ndof;
  pt->order = order > 2 ? 2 : order < 0 ? 0 : order;
  if (pt->order >= 1) {
    /* z = X + R(th) r: z' = X' + th' R' r, z'' = X'' + th'' R' r
     * + th'^2 R'' r with R' r = (-s rx - c ry, c rx - s ry), R'' = -R. */
    const double th = x[m->body_off + 2], c = cos(th), s = sin(th);
    const double rx = m->ref_body[0], ry = m->ref_body[1];
    const double R1[2] = {-s * rx - c * ry, c * rx - s * ry};
    const double R0[2] = {c * rx - s * ry, s * rx + c * ry};
    pt->dtorque = m->stiff * dtorque;
    pt->dz[0] = d1[0] + d1[2] * R1[0];
    pt->dz[1] = d1[1] + d1[2] * R1[1];
    if (pt->order >= 2) {
      const double w2 = d1[2] * d1[2];
      pt->d2z[0] = d2[0] + d2[2] * R1[0] - w2 * R0[0];
      pt->d2z[1] = d2[1] + d2[2] * R1[1] - w2 * R0[1];
    }
  }
}

int fz_path_point_emit(const fz_path_point *pt, fz_path_fn fn, void *ctx,
                       fz_error *err) {
  char at[96];
  if (pt->time > 0.0)
    snprintf(at, sizeof at, "theta = %.6g deg (t = %.6g s)", pt->theta / DEG,
             pt->time);
  else
    snprintf(at, sizeof at, "theta = %.6g deg", pt->theta / DEG);
  if (!isfinite(pt->torque) || !isfinite(pt->z[0]) || !isfinite(pt->z[1]) ||
      !isfinite(pt->dtorque) || !isfinite(pt->dz[0]) || !isfinite(pt->dz[1]) ||
      !isfinite(pt->d2z[0]) || !isfinite(pt->d2z[1]))
    return fz_error_set(err, -1, "non-finite result at %s (residual %.3g)", at,
                        pt->residual);
  if (fn && fn(pt, ctx) != 0)
    return fz_error_set(err, -1, "stopped by the output at %s", at);
  return 0;
}
