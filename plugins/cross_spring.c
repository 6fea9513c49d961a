/* Cross-spring pivot: two leaves crossing at a fraction of their length. */
#include <math.h>

#include <flexzoo/plugin.h>

#include "cross.h"

enum { P_GAP, P_T, P_CROSSING, P_ANGLE, P_JOINED, P_WP, P_WQ };

static const fz_param params[] = {
    {"gap", "mm", 100.0, 1e-3, 1e6, "distance between the bodies' edges"},
    {"thickness", "mm", 1.0, 1e-6, 1e5, "in-plane thickness of both leaves"},
    {"crossing", "-", 0.5, 0.0, 1.0,
     "where the leaves cross, as a fraction of their length from body 1"},
    {"angle", "deg", 90.0, 20.0, 160.0, "angle between the leaves"},
    {"joined", "-", 0.0, 0.0, 1.0,
     "1: the leaves welded where they cross (a monolithic cross), 0: free"},
    {"width_p", "-", 1.0, 1e-3, 1e3,
     "the rising leaf's width over the section depth"},
    {"width_q", "-", 1.0, 1e-3, 1e3,
     "the falling leaf's width over the section depth"},
};

static int build(fz_builder *b, const fz_builder_api *api, const double *p,
                 fz_error *err) {
  const double gap = p[P_GAP], lam = p[P_CROSSING];
  const double beta = 0.5 * p[P_ANGLE] * (M_PI / 180.0);
  const double x1 = FZ_HINGE_CENTRE_X - 0.5 * gap, x2 = x1 + gap;
  const double xc = x1 + lam * gap, tb = tan(beta), len = gap / cos(beta);
  const double origin[2] = {FZ_BODY2_ORIGIN_X, 0.0}, pivot[2] = {xc, 0.0};
  const double ref[2] = {x2, 0.0}; /* midpoint of the leaves' ends on body 2 */
  /* P rises from body 1 to body 2, Q falls; they cross at (xc, 0). */
  const fz_spline_spec P = {{x1, -lam * gap * tb},
                            {x2, (1.0 - lam) * gap * tb},
                            NULL,
                            p[P_T],
                            "P"};
  const fz_spline_spec Q = {{x1, lam * gap * tb},
                            {x2, -(1.0 - lam) * gap * tb},
                            NULL,
                            p[P_T],
                            "Q"};
  const double eP[2] = {-sin(beta), cos(beta)}, eQ[2] = {sin(beta), cos(beta)};
  const int joined = p[P_JOINED] >= 0.5;
  int ip, iq, rc;
  if (p[P_JOINED] != 0.0 && p[P_JOINED] != 1.0)
    return fz_error_set(err, -1, "joined must be 0 or 1, not %g",
                        p[P_JOINED]);
  if (p[P_T] >= 0.5 * len)
    return fz_error_set(err, -1,
                        "thickness %g mm must be less than half the leaves' "
                        "length %g mm",
                        p[P_T], len);
  if (joined && (lam <= 0.0 || lam >= 1.0))
    return fz_error_set(err, -1,
                        "joined leaves must cross inside the gap (crossing "
                        "strictly between 0 and 1, not %g)",
                        lam);
  if ((ip = fz_leaf_add(b, api, &P, eP, fz_vertical_face, err)) < 0)
    return ip;
  if ((iq = fz_leaf_add(b, api, &Q, eQ, fz_vertical_face, err)) < 0)
    return iq;
  if (p[P_WP] != 1.0 || p[P_WQ] != 1.0) {
    if (!FZ_API_HAS(api, set_depth_factor))
      return fz_error_set(err, -1,
                          "leaves of their own width need flexzoo with ABI "
                          "1.2 (set_depth_factor)");
    if ((rc = api->set_depth_factor(b, ip, p[P_WP], err)) < 0 ||
        (rc = api->set_depth_factor(b, iq, p[P_WQ], err)) < 0)
      return rc;
  }
  if (joined && (rc = api->join(b, ip, lam, iq, lam, 1, err)) < 0)
    return rc;
  if ((rc = api->set_reference_point(b, ref, origin, err)) < 0 ||
      (rc = api->set_pivot(b, pivot, err)) < 0)
    return rc;
  return 0;
}

FZ_PLUGIN_DEFINE = {
    FZ_PLUGIN_ABI_MAJOR,
    FZ_PLUGIN_ABI_MINOR,
    sizeof(fz_hinge_type),
    "cross-spring",
    "1.1",
    "cross-spring pivot: two leaves crossing at a chosen fraction and angle",
    "Two straight leaves spanning the gap between the bodies' edges "
    "(x = 100 -+ gap/2), symmetric about the x axis at +-angle/2, crossing "
    "on it at the fraction `crossing` of their length from body 1 (the "
    "ideal pivot), each clamped to both bodies with the tangent orthogonal "
    "to the leaf (paper eq. 9). With joined = 1 they are welded rigidly "
    "where they cross (paper eq. 10). The defaults (crossing 0.5, 90 deg, "
    "free) are the two-flexure cross; joined = 1 is the solid cross. "
    "Small-angle stiffness 8(1 - 3c + 3c^2) EI/L for free leaves crossing "
    "at c (Haringx; 2EI/L at c = 1/2), less what the leaves' stretching "
    "gives way; the shift of the crossing point is of third order at "
    "c = 1/2 - sqrt(5)/6 = 0.1273 (Wittrick). Each leaf's width is "
    "width_p or width_q times the scenario's section depth. Body-2 "
    "reference point: the "
    "midpoint of the leaves' ends on body 2, (100 + gap/2, 0); frame origin "
    "(200, 0).",
    params,
    sizeof params / sizeof params[0],
    build,
    0, /* not mirror-symmetric: the leaves' widths may differ */
    2,
};
