/* Shared by the single-beam hinges (circular, elliptical, leaf): one beam
 * across the gap between the bodies, clamped to both, centred on (100, 0).
 * Header-only so that each module stays a self-contained shared object
 * that knows nothing but <flexzoo/plugin.h>. */
#ifndef FZ_PLUGINS_SINGLE_BEAM_H
#define FZ_PLUGINS_SINGLE_BEAM_H

#include <flexzoo/plugin.h>

/* Hinge centre and body-2 frame origin of the paper's set-up (mm). */
#define FZ_HINGE_CENTRE_X 100.0
#define FZ_BODY2_ORIGIN_X 200.0

/* @p singular_ends: the law's slope is infinite at both ends (a notch cut
 * that meets the bodies' edges at right angles), declared as breakpoints
 * for knot placement where the engine has them (ABI 1.1). */
static inline int fz_single_beam_build(fz_builder *b, const fz_builder_api *api,
                                       double gap, fz_thickness_fn law,
                                       double tconst, int singular_ends,
                                       fz_error *err) {
  const double edge[2] = {0.0, 1.0}; /* the bodies' edges are vertical */
  const double origin[2] = {FZ_BODY2_ORIGIN_X, 0.0};
  const double pivot[2] = {FZ_HINGE_CENTRE_X, 0.0};
  fz_spline_spec s = {{FZ_HINGE_CENTRE_X - 0.5 * gap, 0.0},
                      {FZ_HINGE_CENTRE_X + 0.5 * gap, 0.0},
                      law,
                      tconst,
                      "beam"};
  int rc, id = api->add_spline(b, &s, err);
  if (id < 0)
    return id;
  if ((rc = api->clamp(b, id, FZ_START, FZ_BODY_FIXED, edge, err)) < 0 ||
      (rc = api->clamp(b, id, FZ_END, FZ_BODY_DRIVEN, edge, err)) < 0 ||
      (rc = api->set_reference_point(b, s.b, origin, err)) < 0 ||
      (rc = api->set_pivot(b, pivot, err)) < 0)
    return rc;
  if (singular_ends && FZ_API_HAS(api, add_breakpoint) &&
      ((rc = api->add_breakpoint(b, id, 0.0, FZ_BREAK_SINGULAR, err)) < 0 ||
       (rc = api->add_breakpoint(b, id, 1.0, FZ_BREAK_SINGULAR, err)) < 0))
    return rc;
  return 0;
}

#endif
