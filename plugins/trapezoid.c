/* Isosceles trapezoidal pivot: two leaves forming a compliant four-bar. */
#include <math.h>

#include <flexzoo/plugin.h>

#include "cross.h"

enum { P_GAP, P_T, P_W1, P_W2 };

static const fz_param params[] = {
    {"gap", "mm", 100.0, 1e-3, 1e6, "distance between the bodies' edges"},
    {"thickness", "mm", 1.0, 1e-6, 1e5, "in-plane thickness of both leaves"},
    {"base", "mm", 100.0, 0.0, 1e6,
     "distance between the leaves' clamps on body 1"},
    {"top", "mm", 40.0, 0.0, 1e6,
     "distance between the leaves' clamps on body 2"},
};

static int build(fz_builder *b, const fz_builder_api *api, const double *p,
                 fz_error *err) {
  const double gap = p[P_GAP], w1 = p[P_W1], w2 = p[P_W2];
  const double x1 = FZ_HINGE_CENTRE_X - 0.5 * gap, x2 = x1 + gap;
  const double origin[2] = {FZ_BODY2_ORIGIN_X, 0.0}, ref[2] = {x2, 0.0};
  const fz_spline_spec P = {{x1, -0.5 * w1}, {x2, -0.5 * w2}, NULL, p[P_T],
                            "P"};
  const fz_spline_spec Q = {{x1, 0.5 * w1}, {x2, 0.5 * w2}, NULL, p[P_T], "Q"};
  const double len = hypot(gap, 0.5 * (w1 - w2));
  /* Orthogonal to P (direction (gap, (w1 - w2)/2)) and to Q. */
  const double eP[2] = {-0.5 * (w1 - w2) / len, gap / len},
               eQ[2] = {0.5 * (w1 - w2) / len, gap / len};
  double pivot[2];
  int ip, iq, rc;
  if (!(fabs(w1 - w2) > 1e-6 * gap))
    return fz_error_set(err, -1,
                        "base %g mm and top %g mm must differ: parallel leaves "
                        "guide body 2 along a line, they have no centre",
                        w1, w2);
  if (w1 < p[P_T] || w2 < p[P_T])
    return fz_error_set(err, -1,
                        "the leaves (%g mm thick) must not touch: base %g mm "
                        "and top %g mm at least the thickness",
                        p[P_T], w1, w2);
  if (p[P_T] >= 0.5 * len)
    return fz_error_set(err, -1,
                        "thickness %g mm must be less than half the leaves' "
                        "length %g mm",
                        p[P_T], len);
  /* The virtual centre: where the leaves' lines meet, on the axis. */
  pivot[0] = x1 + gap * w1 / (w1 - w2);
  pivot[1] = 0.0;
  if ((ip = fz_leaf_add(b, api, &P, eP, fz_vertical_face, err)) < 0)
    return ip;
  if ((iq = fz_leaf_add(b, api, &Q, eQ, fz_vertical_face, err)) < 0)
    return iq;
  if ((rc = api->set_reference_point(b, ref, origin, err)) < 0 ||
      (rc = api->set_pivot(b, pivot, err)) < 0)
    return rc;
  return 0;
}

FZ_PLUGIN_DEFINE = {
    FZ_PLUGIN_ABI_MAJOR,
    FZ_PLUGIN_ABI_MINOR,
    sizeof(fz_hinge_type),
    "trapezoid",
    "1.0",
    "isosceles trapezoidal pivot: two inclined leaves, a compliant four-bar",
    "Two straight leaves from body 1's edge (x = 100 - gap/2, at y = "
    "-+base/2) to body 2's (x = 100 + gap/2, at y = -+top/2), symmetric "
    "about the x axis, each clamped to both bodies with the tangent "
    "orthogonal to the leaf. Stiff along their length, the leaves let body "
    "2 turn about the virtual centre where their lines meet, (100 - gap/2 + "
    "gap base/(base - top), 0), the ideal pivot; it moves as the four-bar "
    "does (outside the hinge when top < base). base = top (parallel leaves) "
    "is refused: a parallel guide has no centre. Body-2 reference point: "
    "(100 + gap/2, 0); frame origin (200, 0).",
    params,
    sizeof params / sizeof params[0],
    build,
    FZ_HINGE_MIRROR, /* mirror-symmetric about the x axis */
    2,
};
