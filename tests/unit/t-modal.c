/* Natural frequencies through the public API (fz_modal_frequencies): at the
 * reference state of a leaf with a heavy body 2 against the small-rotation
 * beam formulas, and at a compressed state, where the reduced stiffness is
 * not positive definite, a clear error instead of GSL's abort (the library
 * keeps GSL's error handler off: exit 134 before). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../tap.h"

int main(void) {
  fz_error err = {0};
  fz_registry *r = fz_registry_new(&err);
  const fz_plugin_entry *leaf;
  const fz_material mat = {20000.0, 0.45, 1.2e-9};
  const fz_discretization d = {24, 5, 6, FZ_KNOTS_GRADED, 0};
  /* Body 2: 1 t (heavy), negligible inertia about its frame origin at the
   * leaf's tip, so the lowest mode is the tip's lateral one. */
  const fz_body2 b2 = {100.0, 100.0, 1.0, 0.0};
  fz_model *m;
  double *x, hz[3];
  size_t n, N;
  int rc;

  tap_plan(6);
  if (!r || fz_registry_scan(r, &err) < 0 ||
      !(leaf = fz_registry_find(r, "leaf"))) {
    tap_ok(0, "leaf plugin: %s", err.msg);
    return tap_done();
  }
  m = fz_model_new(leaf->type, NULL, &mat, 1.0, &d, &err);
  tap_ok(m && fz_model_set_mass(m, mat.density, &b2, &err) == 0,
         "leaf model with mass (%s)", err.msg);
  if (!m)
    return tap_done();
  n = fz_model_ndof(m);
  N = n + fz_model_nconstraints(m);
  x = calloc(N, sizeof *x);
  fz_model_reference_state(m, x);

  /* The tip mass m on a clamped-guided strip (rotation held by the drive):
   * lateral stiffness 12 EI / L^3 = 0.16 N/mm, axial EA / L = 400 N/mm. */
  rc = fz_modal_frequencies(m, x, 3, hz, &err);
  tap_ok(rc == 0, "frequencies at the reference state (%s)", err.msg);
  {
    const double EI = 20000.0 * 8.0 / 12.0, L = 100.0, EA = 20000.0 * 2.0;
    const double f_lat = sqrt(12.0 * EI / (L * L * L) / 1.0) / (2.0 * M_PI);
    const double f_ax = sqrt(EA / L / 1.0) / (2.0 * M_PI);
    tap_rel(hz[0], f_lat, 1e-6, "lowest: lateral mode of the tip mass, Hz");
    tap_rel(hz[1], f_ax, 1e-6, "second: axial mode of the tip mass, Hz");
  }

  /* Compressed by 3 %: every control point and body 2 drawn towards the
   * fixed end, multipliers zero. */
  for (size_t i = 0; i + 3 < n; i += 2)
    x[i] = 50.0 + 0.97 * (x[i] - 50.0);
  x[n - 3] = 50.0 + 0.97 * (x[n - 3] - 50.0);
  rc = fz_modal_frequencies(m, x, 3, hz, &err);
  tap_ok(rc == 1,
         "a compressed state is reported unstable (1), not an "
         "error or an abort (%d: %s)",
         rc, err.msg);
  tap_ok(hz[0] == 0.0 && isfinite(hz[1]) && hz[1] >= 0.0,
         "its diverging mode is reported at 0 Hz (%g, %g, %g)", hz[0], hz[1],
         hz[2]);

  free(x);
  fz_model_free(m);
  fz_registry_free(r);
  return tap_done();
}
