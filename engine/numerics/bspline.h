/* B-spline basis functions on an arbitrary clamped knot vector: the one
 * module that knows how B-splines are evaluated (a port to another basis
 * library is this file). */
#ifndef FZ_BSPLINE_H
#define FZ_BSPLINE_H

#include <stddef.h>

/** Highest degree supported (the scenario limit). */
#define FZ_BSPLINE_MAX_DEGREE 10

/**
 * Knot span index i with knots[i] <= u < knots[i+1], in [p, n-1], for a
 * clamped knot vector of n + p + 1 knots. @p left != 0 picks the span that
 * ends at u when u is a knot (left-sided derivatives at a break).
 */
int fz_bspline_span(const double *knots, int n, int p, double u, int left);

/**
 * Values and derivatives up to order @p nd (≤ p) of the p + 1 basis
 * functions that are non-zero on span @p span, at u:
 * ders[k * (p + 1) + j] = d^k N_{span-p+j} / du^k.
 */
void fz_bspline_basis(const double *knots, int p, int span, double u, int nd,
                      double *ders);

/** Greville abscissa of control point i: mean of knots i+1 .. i+p. */
double fz_bspline_greville(const double *knots, int p, int i);

#endif
