/* The plane-stress strip (engine/numerics/strip2d.c) against what is exact:
 * pure bending of a uniform strip is a quadratic displacement field, which
 * its 8-node elements hold exactly, so away from the clamps a longer strip
 * adds exactly 12 dL / T^3 of compliance; the clamps' Poisson restraint is
 * the same at every length and converges with the mesh; a notch converges
 * at the mesh's rate to our CalculiX value; bad thickness laws fail
 * cleanly. */
#include <math.h>
#include <stdlib.h>

#include "../../engine/numerics/strip2d.h"
#include "../tap.h"

static double uniform(double x, const void *ctx) {
  (void)x;
  return *(const double *)ctx;
}

/* A circular notch of radius R = 10 mm, neck ctx mm, over [-10, 10]. */
static double circle(double x, const void *ctx) {
  const double t = *(const double *)ctx, d = 100.0 - x * x;
  return t + 2.0 * (10.0 - sqrt(d > 0.0 ? d : 0.0));
}

static double bad(double x, const void *ctx) {
  (void)ctx;
  return x < 0.5 ? 1.0 : NAN;
}

int main(void) {
  tap_plan(7);
  {
    /* lengths of whole column steps (0.3 T at refine 1): the same end
     * elements, the rest rectangles in pure bending */
    const double T = 1.7;
    const double a[2] = {0.0, 5.1}, b[2] = {0.0, 10.2};
    double c1, c2;
    const int rc = fz_strip2d_compliance(uniform, &T, a, 2, 0.3, 1, &c1) |
                   fz_strip2d_compliance(uniform, &T, b, 2, 0.3, 1, &c2);
    tap_ok(rc == 0 && fabs((c2 - c1) / (12.0 * 5.1 / (T * T * T)) - 1) < 1e-8,
           "uniform strip: 5.1 mm more adds 12 dL / T^3 exactly (%.12g "
           "against %.12g)",
           c2 - c1, 12.0 * 5.1 / (T * T * T));
  }
  {
    /* The two rigid clamps stiffen by a fixed amount, in T^2 units: the
     * same at T = 1 and T = 2.5, converging with the mesh. */
    double r[3], s = NAN;
    int rc = 0;
    for (int k = 0; k < 3; ++k) {
      const double T = 1.0, x[2] = {0.0, 12.0};
      double c;
      rc |= fz_strip2d_compliance(uniform, &T, x, 2, 0.3, 1 << k, &c);
      r[k] = (c - 144.0) * T * T;
    }
    {
      const double T = 2.5, x[2] = {0.0, 30.0};
      double c;
      rc |= fz_strip2d_compliance(uniform, &T, x, 2, 0.3, 4, &c);
      s = (c - 12.0 * 30.0 / (T * T * T)) * T * T;
    }
    tap_ok(rc == 0 && r[0] < 0 && r[1] < 0 && r[2] < 0 &&
               fabs(r[2] - r[1]) < 0.6 * fabs(r[1] - r[0]),
           "uniform strip: the rigid clamps' restraint (%.4f, %.4f, %.4f "
           "T^-2 at refine 1, 2, 4) converges",
           r[0], r[1], r[2]);
    tap_ok(rc == 0 &&
               fabs(s / r[2] - 1) < 1e-5, /* round-off of c - 12 L / T^3 */
           "uniform strip: the restraint scales as 1 / T^2 (%.9f at T = 2.5, "
           "%.9f at T = 1)",
           s, r[2]);
  }
  {
    /* Circular notch t/R = 0.1: CalculiX on our CPE8 mesh (tests/bench/fe,
     * refinement 4) has k_fe / k_beam - 1 = -0.036690; the beam's
     * compliance is Paros and Weisbord's integral. */
    const double t = 1.0, x[2] = {-10.0, 10.0};
    double c[3];
    int rc = 0;
    for (int k = 0; k < 3; ++k)
      rc |= fz_strip2d_compliance(circle, &t, x, 2, 0.3, 1 << k, &c[k]);
    tap_ok(rc == 0 && fabs(c[2] - c[1]) < 0.2 * fabs(c[1] - c[0]),
           "circular t/R = 0.1: converges with the mesh (%.8g, %.8g, %.8g)",
           c[0], c[1], c[2]);
    {
      /* 1 / int 12 dx / t^3 by Paros-Weisbord, E = 1 */
      const double be = t / 20.0, gg = 2 * be + be * be;
      const double cb =
          1.5 / 100.0 / gg *
          ((3 + 4 * be + 2 * be * be) / ((1 + be) * gg) +
           6 * (1 + be) / pow(gg, 1.5) * atan(sqrt((2 + be) / be)));
      const double rel = cb / c[2] - 1;
      tap_ok(fabs(rel / -0.036690 - 1) < 2e-3,
             "circular t/R = 0.1: k_2d / k_beam - 1 = %.6f, CalculiX %.6f", rel,
             -0.036690);
    }
  }
  {
    const double t = 1.0, x[2] = {0.0, 1.0}, y[1] = {0.0};
    double c = 42.0;
    tap_ok(fz_strip2d_compliance(bad, &t, x, 2, 0.3, 1, &c) < 0 && c == 42.0,
           "a law that is not finite: refused, nothing written");
    tap_ok(fz_strip2d_compliance(uniform, &t, y, 1, 0.3, 1, &c) < 0,
           "fewer than two cuts: refused");
  }
  return tap_done();
}
