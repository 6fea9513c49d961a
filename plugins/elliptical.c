/* Elliptical-profile notch hinge. */
#include <math.h>

#include <flexzoo/plugin.h>

#include "single_beam.h"

enum { P_GAP, P_TMIN, P_RATIO };

static const fz_param params[] = {
    {"gap", "mm", 100.0, 1e-3, 1e6,
     "distance between the bodies' edges (beam length)"},
    {"tmin", "mm", 2.0, 1e-6, 1e5, "thickness at the neck (mid-length)"},
    {"ratio", "-", 2.0, 1e-3, 1e3,
     "semi-axis across the beam over semi-axis along it (b/a, a = gap/2)"},
};

/* Two elliptical notches, semi-axis a = d/2 along the beam and b = ratio a
 * across it: t = tmin + 2 b (1 - sqrt(1 - ((s0 - a)/a)^2)). */
static double thickness(double s0, double length, const double *p) {
  const double a = 0.5 * p[P_GAP], bb = p[P_RATIO] * a, x = (s0 - a) / a;
  const double r = 1.0 - x * x;
  (void)length;
  return p[P_TMIN] + 2.0 * bb * (1.0 - sqrt(r > 0.0 ? r : 0.0));
}

static int build(fz_builder *b, const fz_builder_api *api, const double *p,
                 fz_error *err) {
  return fz_single_beam_build(b, api, p[P_GAP], thickness, 0.0, 1, err);
}

FZ_PLUGIN_DEFINE = {
    FZ_PLUGIN_ABI_MAJOR,
    FZ_PLUGIN_ABI_MINOR,
    sizeof(fz_hinge_type),
    "elliptical",
    "1.0",
    "elliptical-profile notch hinge: thickness set by two elliptical cuts",
    "The paper's eq. 8 is garbled and, read literally, is not an ellipse over "
    "the gap; flexzoo defines the notch geometrically: two elliptical cuts "
    "with semi-axis a = d/2 along the beam and b = ratio * a across it, so "
    "t(s0) = tmin + 2b (1 - sqrt(1 - ((s0 - a)/a)^2)), from tmin + 2b at the "
    "bodies to tmin at the neck. One B-spline beam clamped to both bodies as "
    "the leaf; thickness evaluated at the reference arc length.",
    params,
    sizeof params / sizeof params[0],
    build,
};
