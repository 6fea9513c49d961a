/* What run.c and accuracy.c share; not installed. */
#ifndef FZ_RUN_INTERNAL_H
#define FZ_RUN_INTERNAL_H

#include <flexzoo/model.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>

/* The model of case @p c at discretisation @p d: its loads, body 2 freed on
 * a load path, the mass matrix when @p with_mass. NULL with @p err. */
fz_model *fz_case_model(const fz_case *c, const fz_hinge_type *type,
                        const double *params, const fz_discretization *d,
                        int with_mass, fz_error *err);

/* The discretisation error of case @p c at @p d (adapt 0: estimated at its
 * control points from runs at 2x and 4x) or, adapt 1, the control points
 * chosen from d->control_points upwards by doubling until the estimate is
 * below d->accuracy (then d->control_points is set to them). Returns 0 or
 * < 0 with @p err (a trial run failed). */
int fz_case_accuracy(const fz_case *c, const fz_hinge_type *type,
                     const double *params, fz_discretization *d, int adapt,
                     fz_accuracy *acc, fz_error *err);

#endif
