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

#endif
