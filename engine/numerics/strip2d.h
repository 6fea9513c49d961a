/* The plane-stress compliance of a straight strip of varying thickness
 * between two rigid bodies: the 2-D elasticity the notch model of a beam is
 * calibrated on (model.notch: elasticity; DESIGN.md §6.5). */
#ifndef FZ_STRIP2D_H
#define FZ_STRIP2D_H

/** Thickness (mm) of the strip at x (mm). */
typedef double (*fz_strip_law)(double x, const void *ctx);

/**
 * The strip |y| <= T(x) / 2 for x in [cuts[0], cuts[ncuts - 1]] (mm),
 * symmetric about its axis, bonded to a fixed rigid body at its start and
 * to a rigid body free to move at its end, loaded by a moment M on that
 * end: the end turns by theta = M C / (E d), E the modulus, d the depth.
 * Sets *C (1/mm^2). T is smooth between the sorted cuts (a cut where it is
 * not: a jump of its slope or an infinite slope).
 *
 * Plane stress with Poisson's ratio @p nu; quadratic 8-node elements on a
 * mesh that follows the profile, refined towards thin sections and steep
 * surfaces, a banded Cholesky. @p refine >= 1 scales the mesh density
 * (1: about 1e-4 on the compliance of a notch; it converges at the 4th
 * power of the element size). Returns 0, or -1 when out of memory or when
 * T is not positive and finite.
 */
int fz_strip2d_compliance(fz_strip_law T, const void *ctx, const double *cuts,
                          int ncuts, double nu, int refine, double *C);

#endif
