/* Shared by the cross hinges: two beams at +-45 deg spanning the gap,
 * P from (50,-50) to (150,50) and Q from (50,50) to (150,-50) for the
 * paper's 100 mm gap, each clamped to both bodies with the tangent kept
 * orthogonal to an edge vector at right angles to the beam (paper eq. 9).
 * @p junction != 0 welds the beams rigidly at their midpoints (eq. 10). */
#ifndef FZ_PLUGINS_CROSS_H
#define FZ_PLUGINS_CROSS_H

#include <flexzoo/plugin.h>

#define FZ_HINGE_CENTRE_X 100.0
#define FZ_BODY2_ORIGIN_X 200.0

/* A straight leaf @p s from body 1 (its start) to body 2 (its end), both
 * ends clamped with the tangent orthogonal to @p edge, into bodies whose
 * faces run along @p face (NULL: along edge, a normal root); its index. */
static inline int fz_leaf_add(fz_builder *b, const fz_builder_api *api,
                              const fz_spline_spec *s, const double edge[2],
                              const double *face, fz_error *err) {
  int i, rc;
  if ((i = api->add_spline(b, s, err)) < 0)
    return i;
  if ((rc = api->clamp(b, i, FZ_START, FZ_BODY_FIXED, edge, err)) < 0 ||
      (rc = api->clamp(b, i, FZ_END, FZ_BODY_DRIVEN, edge, err)) < 0)
    return rc;
  if (face && FZ_API_HAS(api, set_clamp_face) &&
      ((rc = api->set_clamp_face(b, i, FZ_START, face, err)) < 0 ||
       (rc = api->set_clamp_face(b, i, FZ_END, face, err)) < 0))
    return rc;
  return i;
}

/* The bodies' faces of the hinges that span a gap between two bodies'
 * vertical edges (x = const): the leaves meet them obliquely. */
static const double fz_vertical_face[2] = {0.0, 1.0};

static inline int fz_cross_build(fz_builder *b, const fz_builder_api *api,
                                 double gap, double thickness, int junction,
                                 fz_error *err) {
  const double h = 0.5 * gap, c = FZ_HINGE_CENTRE_X;
  const double origin[2] = {FZ_BODY2_ORIGIN_X, 0.0}, pivot[2] = {c, 0.0};
  const double ref[2] = {c + h, 0.0}; /* midpoint of B1 and B2 (eq. 16) */
  const double eP[2] = {-1.0, 1.0}, eQ[2] = {1.0, 1.0}; /* orthogonal to P, Q */
  fz_spline_spec P = {{c - h, -h}, {c + h, h}, NULL, thickness, "P"};
  fz_spline_spec Q = {{c - h, h}, {c + h, -h}, NULL, thickness, "Q"};
  int rc, p, q;
  if ((p = fz_leaf_add(b, api, &P, eP, fz_vertical_face, err)) < 0)
    return p;
  if ((q = fz_leaf_add(b, api, &Q, eQ, fz_vertical_face, err)) < 0)
    return q;
  if (junction && (rc = api->join(b, p, 0.5, q, 0.5, 1, err)) < 0)
    return rc;
  if ((rc = api->set_reference_point(b, ref, origin, err)) < 0 ||
      (rc = api->set_pivot(b, pivot, err)) < 0)
    return rc;
  return 0;
}

#endif
