/* A probe, not a hinge of the zoo (built by make check, never installed):
 * two parallel leaves 20 mm apart between the bodies. Turning body 2 with
 * its translation free stretches one leaf and compresses the other, which
 * buckles after about 0.2 deg (strain pi^2 t^2 / (3 L^2) at most): the
 * straight path goes on, an unstable equilibrium, and its reduced stiffness
 * is not positive definite. The CLI tests ask for natural frequencies
 * there and expect a clear error. */
#include <flexzoo/plugin.h>

static const fz_param params[] = {
    {"thickness", "mm", 1.0, 0.1, 5.0, "in-plane thickness of each leaf"},
};

static int build(fz_builder *b, const fz_builder_api *api, const double *p,
                 fz_error *err) {
  const double edge[2] = {0.0, 1.0}, ref[2] = {150.0, 0.0},
               origin[2] = {200.0, 0.0}, pivot[2] = {100.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    const double y = k ? -10.0 : 10.0;
    const fz_spline_spec s = {
        {50.0, y}, {150.0, y}, NULL, p[0], k ? "lower" : "upper"};
    const int id = api->add_spline(b, &s, err);
    int rc;
    if (id < 0)
      return id;
    if ((rc = api->clamp(b, id, FZ_START, FZ_BODY_FIXED, edge, err)) < 0 ||
        (rc = api->clamp(b, id, FZ_END, FZ_BODY_DRIVEN, edge, err)) < 0)
      return rc;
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
    "parallel-leaves",
    "0.0",
    "probe: two parallel leaves (buckles when body 2 turns)",
    "test module (tests/plugin/probe)",
    params,
    sizeof params / sizeof params[0],
    build,
};
