/* Energy density of the extensible elastica at one point, as a function
 * of the four "strain-space" variables y = (p'_x, p'_y, p''_x, p''_y):
 *   eps   = |p'| / J0 - 1,     kappa = (p' x p'') / (|p'|^2 J0),
 *   f     = EA eps^2 / 2 + EI (kappa - kappa0)^2 / 2   (per unit s0),
 * with its gradient g (4) and Hessian H (4x4, row-major). All spline
 * coordinates enter only through y, so the beam's gradient and Hessian are
 * B^T g and B^T H B with the constant basis matrix B. */
#ifndef FZ_STRAIN_DENSITY_H
#define FZ_STRAIN_DENSITY_H

#include <math.h>

static inline double fz_strain_density(const double y[4], double J0, double EA,
                                       double EI, double kappa0, double g[4],
                                       double H[16]) {
  /* Two divisions and a square root; the rest are products (this is the
   * innermost loop of every residual and Hessian). */
  const double dx = y[0], dy = y[1], ex = y[2], ey = y[3];
  const double a2 = dx * dx + dy * dy, a = sqrt(a2);
  const double q = 1.0 / a2, iJ = 1.0 / J0, ie = a * q * iJ; /* 1/(a J0) */
  const double eps = a * iJ - 1.0;
  const double c = dx * ey - dy * ex;
  const double s = iJ * q; /* 1 / (J0 a^2) */
  const double kap = c * s, dk = kap - kappa0;
  const double f = 0.5 * (EA * eps * eps + EI * dk * dk);
  double ge[2], gc[4], gs[2], gk[4];
  int i;

  if (!g)
    return f;
  ge[0] = dx * ie;
  ge[1] = dy * ie;
  gc[0] = ey;
  gc[1] = -ex;
  gc[2] = -dy;
  gc[3] = dx;
  gs[0] = -2.0 * dx * s * q;
  gs[1] = -2.0 * dy * s * q;
  for (i = 0; i < 4; ++i)
    gk[i] = s * gc[i] + (i < 2 ? c * gs[i] : 0.0);
  for (i = 0; i < 4; ++i)
    g[i] = EI * dk * gk[i] + (i < 2 ? EA * eps * ge[i] : 0.0);
  if (!H)
    return f;

  {
    /* The ten distinct entries, written out: eps depends on p' only (its
     * Hessian he = (I - d d^T / a^2) / (a J0) on the d-d block), and the
     * curvature's Hessian hk = gc gs^T + gs gc^T + c Hs + s Hc has no e-e
     * block (Hs = (-2 I / a^2 + 8 d d^T / a^4) s on d-d; Hc the constant
     * Hessian of the cross product, +1 at (dx, ey), -1 at (dy, ex)). */
    const double cs = c * s;
    const double EIdk = EI * dk, EAeps = EA * eps * ie;
    const double hs = -2.0 * q * cs;
    H[0] = EA * ge[0] * ge[0] + EAeps * (1.0 - dx * dx * q) +
           EI * gk[0] * gk[0] +
           EIdk * (2.0 * gc[0] * gs[0] + hs + 8.0 * cs * dx * dx * q * q);
    H[1] = EA * ge[0] * ge[1] - EAeps * dx * dy * q + EI * gk[0] * gk[1] +
           EIdk * (gc[0] * gs[1] + gs[0] * gc[1] + 8.0 * cs * dx * dy * q * q);
    H[5] = EA * ge[1] * ge[1] + EAeps * (1.0 - dy * dy * q) +
           EI * gk[1] * gk[1] +
           EIdk * (2.0 * gc[1] * gs[1] + hs + 8.0 * cs * dy * dy * q * q);
    H[2] = EI * gk[0] * gk[2] + EIdk * gs[0] * gc[2];
    H[3] = EI * gk[0] * gk[3] + EIdk * (gs[0] * gc[3] + s);
    H[6] = EI * gk[1] * gk[2] + EIdk * (gs[1] * gc[2] - s);
    H[7] = EI * gk[1] * gk[3] + EIdk * gs[1] * gc[3];
    H[10] = EI * gk[2] * gk[2];
    H[11] = EI * gk[2] * gk[3];
    H[15] = EI * gk[3] * gk[3];
    H[4] = H[1];
    H[8] = H[2];
    H[9] = H[6];
    H[12] = H[3];
    H[13] = H[7];
    H[14] = H[11];
  }
  return f;
}

/* Taylor coefficients of a function along a line, f(s) = v + d s + dd s^2
 * + O(s^3): exact first and second directional derivatives (f' = d,
 * f'' = 2 dd) by propagating them through the same formulas as the value,
 * with no step size and no cancellation of differences. */
typedef struct fz_jet {
  double v, d, dd;
} fz_jet;

static inline fz_jet fz_jet_mul(fz_jet a, fz_jet b) {
  const fz_jet r = {a.v * b.v, a.v * b.d + a.d * b.v,
                    a.v * b.dd + a.d * b.d + a.dd * b.v};
  return r;
}
static inline fz_jet fz_jet_add(fz_jet a, fz_jet b) {
  const fz_jet r = {a.v + b.v, a.d + b.d, a.dd + b.dd};
  return r;
}
static inline fz_jet fz_jet_sub(fz_jet a, fz_jet b) {
  const fz_jet r = {a.v - b.v, a.d - b.d, a.dd - b.dd};
  return r;
}
static inline fz_jet fz_jet_scale(double c, fz_jet a) {
  const fz_jet r = {c * a.v, c * a.d, c * a.dd};
  return r;
}
static inline fz_jet fz_jet_recip(fz_jet a) {
  const double v = 1.0 / a.v, d = -a.d * v * v;
  const fz_jet r = {v, d, -(d * a.d + v * a.dd) * v};
  return r;
}
static inline fz_jet fz_jet_sqrt(fz_jet a) {
  const double v = sqrt(a.v), d = 0.5 * a.d / v;
  const fz_jet r = {v, d, 0.5 * (a.dd - d * d) / v};
  return r;
}

/* The strain-space gradient g of fz_strain_density along the line
 * y + s yd: d1 = dg/ds = H yd and d2 = d^2 g / ds^2 = T[yd, yd] (the third
 * derivative of the energy density, contracted twice) at s = 0, either may
 * be NULL. The same formulas as the gradient above, in jets. */
static inline void fz_strain_density_dir(const double y[4], const double yd[4],
                                         double J0, double EA, double EI,
                                         double kappa0, double d1[4],
                                         double d2[4]) {
  const fz_jet dx = {y[0], yd[0], 0.0}, dy = {y[1], yd[1], 0.0};
  const fz_jet ex = {y[2], yd[2], 0.0}, ey = {y[3], yd[3], 0.0};
  const double iJ = 1.0 / J0;
  const fz_jet a2 = fz_jet_add(fz_jet_mul(dx, dx), fz_jet_mul(dy, dy));
  const fz_jet a = fz_jet_sqrt(a2), q = fz_jet_recip(a2);
  const fz_jet ie = fz_jet_scale(iJ, fz_jet_mul(a, q)); /* 1 / (a J0) */
  const fz_jet one = {1.0, 0.0, 0.0};
  const fz_jet eps = fz_jet_sub(fz_jet_scale(iJ, a), one);
  const fz_jet c = fz_jet_sub(fz_jet_mul(dx, ey), fz_jet_mul(dy, ex));
  const fz_jet s = fz_jet_scale(iJ, q); /* 1 / (J0 a^2) */
  const fz_jet kap0 = {kappa0, 0.0, 0.0};
  const fz_jet dk = fz_jet_sub(fz_jet_mul(c, s), kap0);
  const fz_jet sq = fz_jet_scale(-2.0, fz_jet_mul(s, q));
  const fz_jet gc[4] = {ey, fz_jet_scale(-1.0, ex), fz_jet_scale(-1.0, dy), dx};
  const fz_jet gs[2] = {fz_jet_mul(dx, sq), fz_jet_mul(dy, sq)};
  const fz_jet ge[2] = {fz_jet_mul(dx, ie), fz_jet_mul(dy, ie)};
  const fz_jet EIdk = fz_jet_scale(EI, dk), EAeps = fz_jet_scale(EA, eps);
  for (int i = 0; i < 4; ++i) {
    fz_jet gk = fz_jet_mul(s, gc[i]), g;
    if (i < 2)
      gk = fz_jet_add(gk, fz_jet_mul(c, gs[i]));
    g = fz_jet_mul(EIdk, gk);
    if (i < 2)
      g = fz_jet_add(g, fz_jet_mul(EAeps, ge[i]));
    if (d1)
      d1[i] = g.d;
    if (d2)
      d2[i] = 2.0 * g.dd;
  }
}

/* H yd alone (the first coefficient of the same expansion), with the
 * second-order terms left out: about half the work of the jets. */
typedef struct fz_dual {
  double v, d;
} fz_dual;

static inline fz_dual fz_dual_mul(fz_dual a, fz_dual b) {
  const fz_dual r = {a.v * b.v, a.v * b.d + a.d * b.v};
  return r;
}

static inline void fz_strain_density_hvp(const double y[4], const double yd[4],
                                         double J0, double EA, double EI,
                                         double kappa0, double d1[4]) {
  const double dx = y[0], dy = y[1], ex = y[2], ey = y[3];
  const double iJ = 1.0 / J0;
  const double a2 = dx * dx + dy * dy, a2d = 2.0 * (dx * yd[0] + dy * yd[1]);
  const double a = sqrt(a2), ad = 0.5 * a2d / a;
  const double q = 1.0 / a2, qd = -a2d * q * q;
  const fz_dual A = {a, ad}, Q = {q, qd};
  const fz_dual ie = fz_dual_mul(A, Q); /* times iJ: 1 / (a J0) */
  const double eps = a * iJ - 1.0, epsd = ad * iJ;
  const double c = dx * ey - dy * ex,
               cd = yd[0] * ey + dx * yd[3] - yd[1] * ex - dy * yd[2];
  const double s = iJ * q, sd = iJ * qd;
  const double dk = c * s - kappa0, dkd = cd * s + c * sd;
  const fz_dual S = {s, sd}, C = {c, cd}, DK = {dk, dkd}, E = {eps, epsd};
  const fz_dual sq = fz_dual_mul(S, Q); /* gs = -2 (dx, dy) s q */
  const fz_dual gc[4] = {
      {ey, yd[3]}, {-ex, -yd[2]}, {-dy, -yd[1]}, {dx, yd[0]}};
  const fz_dual dd[2] = {{dx, yd[0]}, {dy, yd[1]}};
  for (int i = 0; i < 4; ++i) {
    fz_dual gk = fz_dual_mul(S, gc[i]), t;
    double g;
    if (i < 2) {
      const fz_dual gs = fz_dual_mul(dd[i], sq);
      t = fz_dual_mul(C, gs);
      gk.v += -2.0 * t.v;
      gk.d += -2.0 * t.d;
    }
    t = fz_dual_mul(DK, gk);
    g = EI * t.d;
    if (i < 2) {
      const fz_dual ge = fz_dual_mul(dd[i], ie);
      const fz_dual u = fz_dual_mul(E, ge);
      g += EA * iJ * u.d;
    }
    d1[i] = g;
  }
}

#endif
