/* Three-leaf pivot: three leaves crossing at their midpoints. */
#include <math.h>

#include <flexzoo/plugin.h>

#include "cross.h"

enum { P_LENGTH, P_T, P_ANGLE };

static const fz_param params[] = {
    {"length", "mm", 100.0, 1e-3, 1e6, "length of each leaf"},
    {"thickness", "mm", 1.0, 1e-6, 1e5, "in-plane thickness of the leaves"},
    {"angle", "deg", 60.0, 10.0, 80.0,
     "angle of the outer leaves to the middle one (on both sides)"},
};

static int build(fz_builder *b, const fz_builder_api *api, const double *p,
                 fz_error *err) {
  const double c = FZ_HINGE_CENTRE_X, h = 0.5 * p[P_LENGTH];
  const double a = p[P_ANGLE] * (M_PI / 180.0);
  const double phi[3] = {0.0, a, -a};
  static const char *const labels[3] = {"M", "U", "D"};
  const double origin[2] = {FZ_BODY2_ORIGIN_X, 0.0}, pivot[2] = {c, 0.0};
  const double ref[2] = {c + h, 0.0}; /* the middle leaf's end on body 2 */
  if (p[P_T] >= 0.5 * p[P_LENGTH])
    return fz_error_set(err, -1,
                        "thickness %g mm must be less than half the length "
                        "%g mm",
                        p[P_T], p[P_LENGTH]);
  for (int k = 0; k < 3; ++k) {
    const double ex = cos(phi[k]), ey = sin(phi[k]);
    const double edge[2] = {-ey, ex}; /* orthogonal to the leaf */
    const fz_spline_spec s = {{c - h * ex, -h * ey}, {c + h * ex, h * ey},
                              NULL, p[P_T], labels[k]};
    const int i = fz_leaf_add(b, api, &s, edge, NULL, err);
    if (i < 0)
      return i;
  }
  if (api->set_reference_point(b, ref, origin, err) < 0 ||
      api->set_pivot(b, pivot, err) < 0)
    return -1;
  return 0;
}

FZ_PLUGIN_DEFINE = {
    FZ_PLUGIN_ABI_MAJOR,
    FZ_PLUGIN_ABI_MINOR,
    sizeof(fz_hinge_type),
    "three-leaf",
    "1.0",
    "three-leaf pivot: three leaves crossing at their midpoints",
    "Three straight leaves of one length and thickness through the hinge "
    "centre (100, 0), the middle one horizontal and the others at +-angle "
    "to it, each clamped to body 1 at its left end and to body 2 at its "
    "right end with the tangent held orthogonal to the leaf (a local face "
    "of each body; the bodies' outlines are not modelled). The leaves "
    "overlap without touching (they lie in different layers), as in the "
    "two-flexure cross. Each leaf turning about its midpoint needs no "
    "force, so at 0 deg the stiffness is exactly 3EI/L. Body-2 reference "
    "point: the middle leaf's end (c + L/2, 0); frame origin (200, 0).",
    params,
    sizeof params / sizeof params[0],
    build,
    FZ_HINGE_MIRROR, /* mirror-symmetric about the x axis */
    3,
};
