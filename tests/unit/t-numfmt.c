/* t-numfmt.c - TAP test: fz_format_g15 must match snprintf ("%.15g").
   Each group is one test; random groups use a fixed-seed splitmix64.  */

#include "../../engine/io/numfmt.h"

#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct group {
  const char *name;
  long count, bad;
  double first;
  char want[32], got[32];
};

static uint64_t rng = 0x0123456789abcdefULL;

static uint64_t splitmix64(void) {
  uint64_t z = (rng += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/* Uniform in [0, 1).  */
static double unit(void) {
  return (double)(splitmix64() >> 11) * 0x1p-53;
}

static void check(struct group *g, double v) {
  char want[32], got[32];
  memset(got, 'X', sizeof got);
  int wlen = snprintf(want, sizeof want, "%.15g", v);
  size_t glen = fz_format_g15(v, got);
  g->count++;
  if (wlen >= 0 && (size_t)wlen == glen && memchr(got, 0, 32) &&
      strlen(got) == glen && strcmp(want, got) == 0)
    return;
  if (g->bad++ == 0) {
    g->first = v;
    memcpy(g->want, want, sizeof want);
    memcpy(g->got, got, sizeof got);
    g->got[31] = '\0';
  }
}

/* v and its 2*span nearest neighbours, both signs.  */
static void check_near(struct group *g, double v, int span) {
  double lo = v, hi = v;
  check(g, v);
  check(g, -v);
  for (int i = 0; i < span; i++) {
    lo = nextafter(lo, -INFINITY);
    hi = nextafter(hi, INFINITY);
    check(g, lo);
    check(g, -lo);
    check(g, hi);
    check(g, -hi);
  }
}

static double dec(const char *s) {
  return strtod(s, NULL);
}

static int ntest;

/* -std=c11 hides M_PI and M_LN10.  */
#define PI 3.14159265358979323846
#define LN10 2.30258509299404568402

static int report(struct group *g) {
  ntest++;
  if (g->bad == 0) {
    printf("ok %d - %s: %ld values, 0 mismatches\n", ntest, g->name, g->count);
    return 0;
  }
  printf("not ok %d - %s: %ld values, %ld mismatches; first %a "
         "expected \"%s\" got \"%s\"\n",
         ntest, g->name, g->count, g->bad, g->first, g->want, g->got);
  return 1;
}

int main(void) {
  int fails = 0;
  char buf[64];
  printf("1..11\n");

  {
    struct group g = {.name = "special values"};
    static const char *const lits[] = {
        "0.5",
        "1.25",
        "2.5e-5",
        "123456789012345.5",
        "999999999999999.5",
        "9.999999999999995",
        "0.0001",
        "0.00009999999999999995",
        "1e15",
        "1e-5",
        "0.1",
        "0.2",
        "0.3",
        "1.5e-07",
        "1e+100",
        "1e-100",
        "123456789012345",
        "1234567890123456",
        "0.000123456789012345",
        "3.14159265358979323846",
        "2.718281828459045",
        "1e21",
        "1e22",
        "1e23",
        "5e-324",
        "9007199254740993",
        "4.35",
        "0.15",
        "0.25",
        "0.35",
        "1.0000000000000005",
        "1.0000000000000015",
        "100000000000000.05",
        "99999999999999.95",
        "0.000099999999999999995",
        "9.99999999999999e-5",
    };
    check(&g, 0.0);
    check(&g, -0.0);
    check(&g, INFINITY);
    check(&g, -INFINITY);
    check(&g, NAN);
    check(&g, -NAN);
    check_near(&g, DBL_MIN, 4);
    check_near(&g, DBL_MAX, 4);
    check_near(&g, DBL_TRUE_MIN, 4);
    check_near(&g, 0x1p-1030, 4);
    check_near(&g, 0x0.fffffffffffffp-1022, 4);
    for (size_t i = 0; i < sizeof lits / sizeof *lits; i++)
      check_near(&g, dec(lits[i]), 4);
    for (int i = 0; i < 50000; i++) /* random subnormals */
    {
      uint64_t u = splitmix64() >> 12;
      double v;
      memcpy(&v, &u, sizeof v);
      check(&g, v);
    }
    fails += report(&g);
  }

  {
    struct group g = {.name = "powers of ten 1e-323..1e308 +-4 ulps"};
    for (int e = -323; e <= 308; e++) {
      snprintf(buf, sizeof buf, "1e%d", e);
      check_near(&g, dec(buf), 4);
    }
    fails += report(&g);
  }

  {
    struct group g = {.name = "decade edges 9.99..95eX, 9.99..9eX +-4 ulps"};
    for (int e = -60; e <= 90; e++) {
      snprintf(buf, sizeof buf, "9.999999999999995e%d", e);
      check_near(&g, dec(buf), 4);
      snprintf(buf, sizeof buf, "9.99999999999999e%d", e);
      check_near(&g, dec(buf), 4);
      snprintf(buf, sizeof buf, "1.000000000000005e%d", e);
      check_near(&g, dec(buf), 4);
    }
    fails += report(&g);
  }

  {
    struct group g = {.name = "random 15-digit ties d.dd..d5eX +-2 ulps"};
    for (int i = 0; i < 40000; i++) {
      uint64_t m = 100000000000000ULL + splitmix64() % 900000000000000ULL;
      int e = (int)(splitmix64() % 151) - 60;
      snprintf(buf, sizeof buf, "%llu5e%d", (unsigned long long)m, e - 15);
      check_near(&g, dec(buf), 2);
    }
    fails += report(&g);
  }

  {
    /* Values whose 15-digit scaling s = |v| * 10^(14-X) lies within 2^-13
       of a .5 tie, where only the fallback is safe.  Mostly |14-X| > 27,
       where the fast path rounds twice and errors can cross the tie.  The
       long double filter need only be roughly right; snprintf is the
       oracle.  */
    struct group g = {.name = "near-ties |frac(s) - 0.5| < 2^-13 (filtered)"};
    for (int x = -42; x <= 70; x++) {
      long double p = powl(10, 14 - x);
      int tries = abs(14 - x) > 27 ? 600000 : 20000;
      for (int i = 0; i < tries; i++) {
        double v = (double)((1 + 9 * unit()) * 1e14L / p);
        long double s = v * p, r = (s + 0x1.8p63L) - 0x1.8p63L;
        if (fabsl(fabsl(s - r) - 0.5L) < 0x1p-13L)
          check(&g, i & 1 ? -v : v);
      }
    }
    fails += report(&g);
  }

  {
    struct group g = {.name = "integers, 1e15 +-2000, powers of two"};
    for (int i = 0; i <= 100000; i++)
      check_near(&g, i, 0);
    for (int i = -2000; i <= 2000; i++)
      check_near(&g, 1e15 + i, 0);
    for (int i = 0; i < 100000; i++)
      check_near(&g, (double)(splitmix64() >> (11 + i % 40)), 0);
    for (int e = -1074; e <= 1023; e++)
      check_near(&g, ldexp(1, e), 1);
    fails += report(&g);
  }

  {
    struct group g = {.name = "uniform random bit patterns"};
    for (int i = 0; i < 600000; i++) {
      uint64_t u = splitmix64();
      double v;
      memcpy(&v, &u, sizeof v);
      check(&g, v);
    }
    fails += report(&g);
  }

  {
    struct group g = {.name = "k/10^n and k*1e-n, k < 10^6, n <= 22"};
    double p10[23];
    p10[0] = 1;
    for (int n = 1; n <= 22; n++)
      p10[n] = p10[n - 1] * 10;
    for (int i = 0; i < 300000; i++) {
      uint64_t r = splitmix64();
      double k = (double)(r % (i & 1 ? 1000000 : 1000));
      int n = (int)((r >> 32) % 23);
      check(&g, k / p10[n]);
      check(&g, -k * (1 / p10[n]));
      check(&g, k * p10[n]);
    }
    fails += report(&g);
  }

  {
    struct group g = {.name = "log-uniform |v| in 1e-12..1e12"};
    for (int i = 0; i < 2000000; i++) {
      double v = exp((unit() * 2 - 1) * 12 * LN10);
      check(&g, i & 1 ? -v : v);
    }
    fails += report(&g);
  }

  {
    struct group g = {.name = "arithmetic noise: trig in degrees, sums"};
    double acc = 0;
    for (int i = 0; i < 100000; i++) {
      double deg = (double)(splitmix64() % 3600000) / 1000;
      check(&g, sin(deg * PI / 180));
      check(&g, cos(deg * PI / 180) * 25.4);
      check(&g, atan2(unit() - 0.5, unit() - 0.5) * 180 / PI);
      acc += 0.1;
      check(&g, acc);
      check(&g, acc - (double)i * 0.1); /* tiny rounding residues */
    }
    fails += report(&g);
  }

  {
    /* Fallback values too, so the radix fix-up is exercised.  */
    static const double vals[] = {
        1.5,    -0.001234, 123456789012345.5, 1e-300,    5e-324, 1.5e300,
        2.5e-5, 1e100,     0x1p-1060,         -7.25e-200};
    static const char *const locs[] = {"de_DE.UTF-8", "de_DE.utf8",
                                       "fr_FR.UTF-8", "ru_RU.UTF-8",
                                       "ps_AF.UTF-8"};
    char want[sizeof vals / sizeof *vals][32];
    const char *loc = NULL;
    for (size_t i = 0; i < sizeof vals / sizeof *vals; i++)
      snprintf(want[i], 32, "%.15g", vals[i]);
    for (size_t i = 0; i < sizeof locs / sizeof *locs && !loc; i++)
      loc = setlocale(LC_NUMERIC, locs[i]);
    ntest++;
    if (!loc)
      printf("ok %d - locale independence # SKIP no comma locale\n", ntest);
    else {
      int bad = 0;
      char got[32];
      for (size_t i = 0; i < sizeof vals / sizeof *vals && !bad; i++) {
        fz_format_g15(vals[i], got);
        if (strcmp(got, want[i]) != 0) {
          bad = 1;
          printf("not ok %d - locale independence in %s: %a expected "
                 "\"%s\" got \"%s\"\n",
                 ntest, loc, vals[i], want[i], got);
        }
      }
      if (!bad)
        printf("ok %d - locale independence in %s\n", ntest, loc);
      fails += bad;
      setlocale(LC_NUMERIC, "C");
    }
  }

  return fails != 0;
}
