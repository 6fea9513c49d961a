/* Kinematic invariants from the path point and its exact derivatives. */
#include <config.h>

#include <math.h>

#include <flexzoo/invariants.h>

void fz_invariants_compute(const fz_path_point *pt, const double pivot[2],
                           fz_invariants *inv) {
  const double *z = pt->z, *dz = pt->dz, *d2z = pt->d2z;
  inv->c1[0] = inv->c1[1] = inv->c2[0] = inv->c2[1] = NAN;
  inv->icr_distance = inv->inflection_diameter = NAN;
  inv->inflection_centre[0] = inv->inflection_centre[1] = NAN;
  if (pt->order < 1)
    return;
  /* c1 = z + i z' */
  inv->c1[0] = z[0] - dz[1];
  inv->c1[1] = z[1] + dz[0];
  {
    /* c2 = e^{-i theta} (c1 - O) */
    const double c = cos(pt->theta), s = sin(pt->theta);
    const double rx = inv->c1[0] - pt->origin[0],
                 ry = inv->c1[1] - pt->origin[1];
    inv->c2[0] = c * rx + s * ry;
    inv->c2[1] = -s * rx + c * ry;
  }
  inv->icr_distance = hypot(inv->c1[0] - pivot[0], inv->c1[1] - pivot[1]);
  if (pt->order < 2)
    return;
  {
    /* w = z'' - i z' = (z''_x + z'_y) + i (z''_y - z'_x) */
    const double wx = d2z[0] + dz[1], wy = d2z[1] - dz[0];
    inv->inflection_diameter = hypot(wx, wy);
    inv->inflection_centre[0] = inv->c1[0] + 0.5 * wx;
    inv->inflection_centre[1] = inv->c1[1] + 0.5 * wy;
  }
}
