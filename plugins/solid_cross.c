/* Solid cross hinge: two crossing beams welded at their midpoints. */
#include <flexzoo/plugin.h>

#include "cross.h"

enum { P_GAP, P_T };

static const fz_param params[] = {
    {"gap", "mm", 100.0, 1e-3, 1e6, "distance between the bodies' edges"},
    {"thickness", "mm", 1.0, 1e-6, 1e5, "in-plane thickness of both beams"},
};

static int build(fz_builder *b, const fz_builder_api *api, const double *p,
                 fz_error *err) {
  if (p[P_T] >= p[P_GAP])
    return fz_error_set(err, -1,
                        "thickness %g mm must be smaller than the "
                        "gap %g mm",
                        p[P_T], p[P_GAP]);
  return fz_cross_build(b, api, p[P_GAP], p[P_T], 1, err);
}

FZ_PLUGIN_DEFINE = {
    FZ_PLUGIN_ABI_MAJOR,
    FZ_PLUGIN_ABI_MINOR,
    sizeof(fz_hinge_type),
    "solid-cross",
    "1.0",
    "solid cross hinge: two crossing beams joined rigidly at the middle",
    "Two B-spline beams at +-45 deg, P from (50,-50) to (150,50) and Q from "
    "(50,50) to (150,-50) (scaled with the gap), clamped to both bodies with "
    "the tangent orthogonal to an edge vector at right angles to each beam "
    "(paper eq. 9, dot product). At mid-length the beams are welded: "
    "p(1/2) = q(1/2) and the angle between the tangents keeps its reference "
    "value of 90 deg (eq. 10). With graded knots each beam gets a C0 break "
    "at the junction plus a row that keeps its own tangent continuous, so "
    "the jumps in force and moment there are represented exactly. With "
    "model.junctions: elastic (the default) the crossing is one piece of "
    "material: each beam is stiff over a core 0.18 t either side of the "
    "weld, from plane-stress FE. Body-2 reference point: midpoint of B1 "
    "and B2 (eq. 16).",
    params,
    sizeof params / sizeof params[0],
    build,
    FZ_HINGE_MIRROR, /* mirror-symmetric about the x axis */
    2,
};
