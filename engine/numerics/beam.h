/* A planar beam as a "dynamic spline": a B-spline curve whose control
 * points are the degrees of freedom, with the extensible-elastica energy of
 * DESIGN.md §1. Everything that does not change during a run (knots, basis
 * values at the Gauss points, reference metric, EA and EI) is computed once
 * in fz_beam_init. */
#ifndef FZ_BEAM_H
#define FZ_BEAM_H

#include <flexzoo/plugin.h>
#include <flexzoo/settings.h>

#include "matref.h"

/** Tabulated data of one quadrature point. */
typedef struct fz_gauss_point {
  int first;         /* index of the first non-zero basis function */
  double J0;         /* |p0'(u)|, mm per unit u */
  double W;          /* quadrature weight for ds0 (includes J0), mm */
  double s0;         /* reference arc length, mm */
  double u;          /* parameter */
  int membrane_only; /* a point of the separate membrane rule */
  double EA, EI;     /* N, N mm^2 */
  double kappa0;     /* reference curvature, 1/mm (0: straight) */
} fz_gauss_point;

/* Most welded cores on one beam, and how much stiffer in bending they are
 * than the beam there: rigid to 1e-4 of a core's share of the compliance,
 * far from what double precision or the KKT system would notice. */
#define FZ_BEAM_MAX_CORES 8
#define FZ_BEAM_CORE_STIFFEN 1e4

typedef struct fz_beam {
  int n, p;             /* control points, degree */
  double *knots;        /* n + p + 1 */
  double *xi;           /* reference fractions: sigma(u) = sum N_i xi_i */
  double a[2], b[2], L; /* reference end points (mm) and length (mm) */
  /* Reference control points (2n): a + xi_i (b - a) for a straight beam;
   * for a pre-curved one (sweep != 0) the spline that interpolates the
   * circular arc from a to b at the Greville points, its tangent turning
   * by sweep (rad) from a to b, and L the arc's length. Its own metric
   * |p0'| and curvature are the reference, so it is stress-free. */
  double *P0;
  double sweep;
  /* Elastic junctions: the law is evaluated at s0 - law_off, kept within
   * [0, law_len], its own length (0: no extension, s0 and L as they are). */
  double law_off, law_len;
  int notch;          /* EI = E d t^3 / (12 F), F = fz_beam_notch_factor */
  double notch_nu;    /* the in-plane Poisson's ratio F takes */
  double notch_scale; /* F's factor where the law varies: the 2-D strip's
                         compliance over the local factor's (1: none) */
  double *cuts;       /* s0 (mm) of the law's breaks, ends included, sorted:
                         F's differences stay within one piece */
  int ncuts;
  /* Welded crossings (junctions: elastic): s0 ranges (mm) where the
   * section runs along another beam, EI times FZ_BEAM_CORE_STIFFEN. */
  double core[FZ_BEAM_MAX_CORES][2];
  int ncore;
  char label[16];
  fz_thickness_fn thickness; /* NULL: constant */
  double thickness_const;
  const double *params;
  fz_thickness_data_fn thickness_data; /* with user data: before the rest */
  const void *user;
  double E, depth; /* depth: the beam's width over the section depth */
  int graded;
  int ngauss;
  fz_gauss_point *gp;
  double *gN; /* per Gauss point: 2 x (p + 1) values of N', N'' */
  /* Fixed sample points for the search of the largest strain (stress.c):
   * the start and middle of every span, both sides of a C0 break, the end;
   * in increasing u, with their basis N, N', N'' (3 x (p + 1) each). */
  int nsamples;
  struct fz_beam_sample *samples;
  double *sN;
} fz_beam;

/** A sample point of the strain search. */
typedef struct fz_beam_sample {
  double u, s0, J0, t; /* parameter, reference arc length, |p0'|, thickness */
  double F, kt;        /* the notch factors there (fz_beam_notch_at) */
  int first;           /* first control point of the span */
  int left;            /* 1: the left-sided value at a break (or the end) */
} fz_beam_sample;

/** A knot the model requires: a fraction of the reference length in (0, 1)
 * and its multiplicity (the degree p at a junction, a C0 break; less at a
 * declared jump of the thickness law). */
typedef struct fz_beam_break {
  double at;
  int mult;
} fz_beam_break;

/**
 * Build beam data. In graded mode @p breaks (sorted, distinct) become knots
 * of their multiplicity and the knots are graded towards the @p nsingular
 * fractions in @p singular (where t' is infinite); uniform knots ignore
 * both. Returns 0 or < 0 with @p err.
 */
/** What a beam is built from besides its spec: its width over the section
 * depth, a thickness law with data (or NULL), the angle its arc turns by
 * (rad, 0: straight), and the lengths (mm) it is extended by at its start
 * and its end, into the bodies, at its end thicknesses (elastic
 * junctions). */
typedef struct fz_beam_shape {
  double depth;
  fz_thickness_data_fn law;
  const void *user;
  double sweep;
  double ext[2];
  int notch; /* 1: EI corrected to 2-D elasticity (fz_notch_factor) */
  double nu; /* Poisson's ratio of the section's in-plane law */
  int ncore; /* welded cores (fz_beam.core), as fractions of the length */
  double core[FZ_BEAM_MAX_CORES][2];
} fz_beam_shape;

int fz_beam_init(fz_beam *bm, const fz_spline_spec *spec, const double *params,
                 double E, const fz_beam_shape *sh,
                 const fz_discretization *disc, const fz_beam_break *breaks,
                 int nbreaks, const double *singular, int nsingular,
                 fz_error *err);
void fz_beam_clear(fz_beam *bm);

/** Thickness (mm) at reference arc length s0 (mm). */
double fz_beam_thickness(const fz_beam *bm, double s0);

/** The section's bending stiffness at s0 (mm), E d t^3 / (12 F) in the
 * beam's units, times FZ_BEAM_CORE_STIFFEN inside a welded core. */
double fz_beam_bending_stiffness(const fz_beam *bm, double s0);

/**
 * The factor F (> 0.499) by which 2-D elasticity makes a beam of varying
 * thickness more compliant in bending than its thickness law says
 * (model.notch: elasticity; 1 otherwise): EI = E d t^3 / (12 F) at s0 (mm).
 * The local factor (fz_notch_factor) of the law's slope and curvature
 * there, times the beam's calibration to its plane-stress strip
 * (fz_beam_calibrate_notch) where the law varies.
 */
double fz_beam_notch_factor(const fz_beam *bm, double s0);

/**
 * The local notch factor of a symmetric profile of half-thickness h with
 * slope h' and curvature h'' (per unit length; mm, -, 1/mm) in a material
 * of in-plane Poisson's ratio nu:
 *   F = 1 + (6/5 + 4 nu/5) S - (2 nu/5) K,
 *   S = h'^2 / (1 + FZ_NOTCH_SLOPE_SAT h'^2),  K = K0 / (1 + |K0| / 4),
 *   K0 = h h'' / (1 + h'^2),
 * bounded below by 1/2 smoothly. For small slopes it is the compliance of
 * the statically admissible 2-D field that carries the beam's stress
 * sigma_xx = M y / I with the shear and transverse stresses the sloping,
 * traction-free surfaces require (exact to first order in h'^2 and h h'':
 * the error of that field's energy is of second order); over a circular
 * notch it gives the 0.4 t/R of DESIGN.md 6.5 for any nu. The saturations
 * keep it finite and smooth where the slope is infinite (a notch meeting
 * its body); the beam's calibration sets how much compliance there is.
 */
double fz_notch_factor(double h, double dh, double d2h, double nu);

/**
 * The stress concentration of a surface's curvature term K = h h'' /
 * (1 + h'^2), h its half-thickness (model.notch: elasticity): the
 * surface's bending stress over the beam's 6 M / (d t^2),
 *   Kt = 1 + 0.4 K / (1 + FZ_NOTCH_KT_SAT |K|),
 * at a neck 1 + t / (5 rho) to first order. The beam's own Kt
 * (fz_beam_notch_at) takes K averaged over +- FZ_NOTCH_KT_WINDOW h about
 * the point, so that a fillet's jump of curvature onto its flat raises the
 * stress gradually, as in 2-D elasticity; both fitted to our plane-stress
 * FE of necks (t/rho 0.025 to 1, b/a 0.25 to 4: the FE's Kt depends on
 * t/rho alone, to 1e-3) and fillets (t/r 0.1 to 1). */
double fz_notch_kt(double K);

/** Calibrate the notch correction (model.notch: elasticity; no-op when
 * off) with the in-plane Poisson's ratio @p nu: F on the law's varying
 * pieces is scaled so that the beam's compliance over the law's extent,
 * between rigid bodies, is that of the plane-stress strip of its profile
 * (fz_strip2d_compliance); then the bending stiffness of the Gauss points
 * and the samples' factors are rebuilt. A finite @p scale (a previous
 * call's, for the same law and nu) is taken as it is, without the strip.
 * Returns the scale (1 when off). The model calls it once per beam; until
 * then the scale is 1 (the local factor alone). */
double fz_beam_calibrate_notch(fz_beam *bm, double nu, double scale);

/** Both notch factors of the law at s0 (mm): @p F (fz_notch_factor) and
 * @p kt (fz_notch_kt of the law's K averaged over the window); 1 and 1
 * when the notch model is off. */
void fz_beam_notch_at(const fz_beam *bm, double s0, double *F, double *kt);

/** The reference arc-length fraction sigma(u) in [0, 1] of parameter u. */
double fz_beam_fraction(const fz_beam *bm, double u);

/** The exact reference centre line (the chord, or the arc of a pre-curved
 * beam; not its spline) at fraction @p f: point and unit tangent. */
void fz_beam_exact_point(const fz_beam *bm, double f, double x[2], double t[2]);

/** Parameter u of a reference arc-length fraction in [0, 1]. */
double fz_beam_u_of_fraction(const fz_beam *bm, double at);

/** The beam's state at a parameter: DESIGN.md §1's strain measures. */
typedef struct fz_beam_strain {
  double s0;    /* reference arc length, mm */
  double eps;   /* axial strain |p'| / |p0'| - 1 */
  double kappa; /* change of curvature from the reference, 1/mm */
  double t;     /* thickness there, mm */
  double x[2];  /* centre-line point, mm */
  double n[2];  /* unit normal, the tangent turned by +90 deg (the "top") */
} fz_beam_strain;

/** The strains of the beam with control points P at parameter u (@p left:
 * the left-sided value at a break). The fibre at distance y along n has
 * strain eps - kappa y. Without @p curvature, kappa is NaN (the section
 * forces give it) and the second derivatives are not evaluated. */
void fz_beam_strain_at(const fz_beam *bm, const double *P, double u, int left,
                       int curvature, fz_beam_strain *out);

/** The strains at sample point @p k of the beam's table, from its stored
 * basis: position and normal, eps, and kappa when @p curvature (else NaN;
 * the section forces give it). */
void fz_beam_strain_sample(const fz_beam *bm, const double *P, int k,
                           int curvature, fz_beam_strain *out);

/** Reference control points, 2n values (x0, y0, x1, ...). */
void fz_beam_reference(const fz_beam *bm, double *P);

/**
 * Basis at u up to derivative order nd (≤ 2): first index and
 * ders[k*(p+1)+j]. @p left selects left-sided values at a break.
 */
int fz_beam_basis(const fz_beam *bm, double u, int left, int nd, double *ders);

/**
 * Consistent mass matrix M_ij = int rhoA N_i N_j ds0 (times the 2x2
 * identity), rhoA = density * depth * t(s0), t/mm. Calls @p add(ctx, i, j, v)
 * for every entry of the upper triangle and the diagonal (local indices of
 * the beam's 2n coordinates).
 */
void fz_beam_mass(const fz_beam *bm, double density,
                  void (*add)(void *ctx, size_t i, size_t j, double v),
                  void *ctx);

/** Elastic energy of the beam with control points P (2n values), N mm. */
double fz_beam_energy(const fz_beam *bm, const double *P);
/** Add the gradient of the energy to g (2n values). */
void fz_beam_gradient_add(const fz_beam *bm, const double *P, double *g);
/**
 * Along the direction V (2n values): add H V, the Hessian times V, to d1
 * and D^3 U[V, V], the gradient's second derivative along V, to d2 (either
 * may be NULL). Computed at the Gauss points in strain space, without
 * forming a matrix.
 */
void fz_beam_directional_add(const fz_beam *bm, const double *P,
                             const double *V, double *d1, double *d2);
/**
 * Add the Hessian to H, the beam's coordinates at row/column offset off;
 * the gradient too when g is not NULL.
 */
void fz_beam_hessian_add(const fz_beam *bm, const double *P,
                         const fz_mat_ref *H, size_t off, double *g);

#endif
