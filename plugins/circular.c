/* Circular-profile notch hinge: two circular notches of radius gap/2. */
#include <math.h>

#include <flexzoo/plugin.h>

#include "single_beam.h"

enum { P_GAP, P_TMIN };

static const fz_param params[] = {
    {"gap", "mm", 100.0, 1e-3, 1e6,
     "distance between the bodies' edges (beam length)"},
    {"tmin", "mm", 2.0, 1e-6, 1e5, "thickness at the neck (mid-length)"},
};

/* t(s0) = (d + tmin) - 2 sqrt(s0 d - s0^2): the material left between two
 * circular cuts of radius d/2 centred on the bodies' mid-line. */
static double thickness(double s0, double length, const double *p) {
  const double d = p[P_GAP], r = s0 * d - s0 * s0;
  (void)length;
  return d + p[P_TMIN] - 2.0 * sqrt(r > 0.0 ? r : 0.0);
}

static int build(fz_builder *b, const fz_builder_api *api, const double *p,
                 fz_error *err) {
  return fz_single_beam_build(b, api, p[P_GAP], thickness, 0.0, 1, err);
}

FZ_PLUGIN_DEFINE = {
    FZ_PLUGIN_ABI_MAJOR,
    FZ_PLUGIN_ABI_MINOR,
    sizeof(fz_hinge_type),
    "circular",
    "1.0",
    "circular-profile notch hinge: thickness set by two circular cuts",
    "One B-spline beam across the gap d with thickness "
    "t(s0) = (d + tmin) - 2 sqrt(s0 d - s0^2) (paper section 3.1), evaluated "
    "at the reference arc length s0; clamped to both bodies as the leaf. The "
    "thickness ranges from d + tmin at the bodies to tmin at the neck, so EI "
    "varies by (1 + d/tmin)^3: use graded knots for converged answers.",
    params,
    sizeof params / sizeof params[0],
    build,
};
