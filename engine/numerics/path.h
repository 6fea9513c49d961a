/* A point of the equilibrium path from the state of the model: the one
 * place where the body-2 kinematics (z, z', z'' from body 2's coordinates
 * and their derivatives along the path), the refusal of non-finite values
 * and the hand-over to the caller's callback are written, for the static
 * and the dynamic solver alike. */
#ifndef FZ_PATH_H
#define FZ_PATH_H

#include <flexzoo/solver.h>

/* Fill @p pt at drive angle @p theta from the state x = (q, lambda):
 * torque (the drive's multiplier), body-2 reference point and frame
 * origin, and, for @p order >= 1, z' from @p d1 (d/dtheta of body 2's
 * X, Y, th) and the torque's derivative @p dtorque, for @p order >= 2 z''
 * from @p d2 (d2/dtheta2 of X, Y, th). Everything else is zeroed. */
void fz_path_point_set(const fz_model *m, const double *x, double theta,
                       int order, const double d1[3], double dtorque,
                       const double d2[3], fz_path_point *pt);

/* Hand @p pt to @p fn (may be NULL): < 0 with @p err when a value is not
 * finite (the model degenerated) or when the callback stops the run. */
int fz_path_point_emit(const fz_path_point *pt, fz_path_fn fn, void *ctx,
                       fz_error *err);

#endif
