/* numfmt.c - fast, exact replacement for snprintf ("%.15g") on doubles.

   Method.  For finite nonzero v, guess the decimal exponent X from the binary
   exponent, then scale |v| by 10^(14-X) in x87 long double (64-bit mantissa)
   so that 10^14 <= s < 10^15 (X is corrected by +-1 and s recomputed if not).
   10^k is exact in long double for k <= 27, so s costs one rounding (|k| <=
   27) or two (27 < |k| <= 54, two exact factors): relative error ~2^-63,
   i.e. absolute error < 2^-13 since s < 2^50.  Rounding s to the nearest
   integer N then yields the same 15 digits as glibc's exact conversion
   unless s is within MARGIN of a .5 tie, where the error could pick the
   wrong side.  N == 10^15 (carry, e.g. 9.9999999999999995) bumps X.

   Fallback.  Near-ties (~0.1% of random inputs) and exponents outside
   [-40, 68] (incl. subnormals) go to snprintf; its radix character is
   forced back to '.' so the result stays locale independent.  Zero, inf
   and nan are spelled out directly.  A non-default rounding or x87
   precision mode, or no x87-style long double, makes everything fall
   back.  Do not build with -ffast-math (it would reassociate the
   rounding trick).  */

#include <config.h>

#include "numfmt.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#if LDBL_MANT_DIG == 64 && (defined __x86_64__ || defined __i386__)
#define FZ_FAST 1
#else
#define FZ_FAST 0
#endif

#define P14 100000000000000ULL
#define P15 1000000000000000ULL

/* Error bound is 2^-13 (two roundings); keep a 4x safety factor.  */
#define MARGIN 0x1p-11L

#if FZ_FAST
static const long double p10[28] = {
    1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
    1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
    1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};

/* The error bound needs 64-bit precision and round-to-nearest; glibc
   printf honours fesetround (), so any other mode defers to it.  */
static int fenv_ok(void) {
  volatile long double h = 0x1p-64L;
  return 1 + h == 1 && 1 + 1.5L * h > 1;
}

/* a * 10^k for |k| <= 54 with at most two roundings.  */
static long double scale(long double a, int k) {
  if (k > 27)
    return a * p10[27] * p10[k - 27];
  if (k >= 0)
    return a * p10[k];
  if (k >= -27)
    return a / p10[-k];
  return a / p10[27] / p10[-k - 27];
}
#endif

/* 15-digit significand *pn in [10^14, 10^15) and exponent *px of a > 0,
   or 0 if the result cannot be trusted.  */
static int digits15(double a, uint64_t *pn, int *px) {
#if FZ_FAST
  uint64_t bits;
  memcpy(&bits, &a, sizeof bits);
  int b = (int)(bits >> 52) - 1023; /* a in [2^b, 2^(b+1)) */
  if (b < -140 || b > 230 || !fenv_ok())
    return 0;
  /* X ~ floor (log10 (2) * (b + f)) with f the mantissa fraction: since
     f <= log2 (1 + f) it is never too high, and too low only ~3% of the
     time.  78913 / 2^18 < log10 (2); the bias keeps the shift
     non-negative.  */
  int64_t y = (int64_t)b * 1048576 + (int64_t)((bits >> 32) & 0xfffff);
  int x = (int)((y * 78913 + ((int64_t)64 << 38)) >> 38) - 64;
  for (int tries = 0; tries < 3; tries++) {
    int k = 14 - x;
    if (k < -54 || k > 54)
      return 0;
    long double s = scale(a, k);
    if (s < 1e14L) {
      x--;
      continue;
    }
    /* Adding 1.5*2^63 rounds s to an integer (ulp 1); the 64-bit mantissa
       of t then holds that integer plus 3*2^62, no float->int needed.  */
    long double t = s + 0x1.8p63L;
    uint64_t n;
    memcpy(&n, &t, sizeof n);
    n -= 3ULL << 62;
    if (n > P15) {
      x++;
      continue;
    }
    long double d = s - (t - 0x1.8p63L); /* exact, in [-0.5, 0.5] */
    if (fabsl(d) > 0.5L - MARGIN)
      return 0;
    if (n == P15) /* rounding carried into a new decade */
    {
      n = P14;
      x++;
    }
    *pn = n;
    *px = x;
    return 1;
  }
#else
  (void)a, (void)pn, (void)px;
#endif
  return 0;
}

static size_t put(char *out, const char *s) {
  size_t len = strlen(s);
  memcpy(out, s, len + 1);
  return len;
}

/* Lay out N * 10^(X-14) the way %g does: strip trailing zeros, exponential
   form iff X < -4 or X >= 15.  */
static size_t emit(char *out, int neg, uint64_t n, int x) {
  static const char pairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233"
      "34353637383940414243444546474849505152535455565758596061626364656667"
      "6869707172737475767778798081828384858687888990919293949596979899";
  char buf[16], *d = buf + 1; /* buf[0] is a leading zero */
  uint32_t hi = (uint32_t)(n / 100000000), lo = (uint32_t)(n % 100000000);
  for (int i = 0; i < 4; i++, hi /= 100, lo /= 100) {
    /* Two independent 8-digit chains, two digits per step.  */
    memcpy(buf + 14 - 2 * i, pairs + 2 * (lo % 100), 2);
    memcpy(buf + 6 - 2 * i, pairs + 2 * (hi % 100), 2);
  }
  int nd = 15;
  while (d[nd - 1] == '0') /* d[0] != '0' since n >= 10^14 */
    nd--;

  char *p = out;
  if (neg)
    *p++ = '-';
  if (x < -4 || x >= 15) {
    *p++ = d[0];
    if (nd > 1) {
      *p++ = '.';
      memcpy(p, d + 1, (size_t)(nd - 1));
      p += nd - 1;
    }
    *p++ = 'e';
    *p++ = x < 0 ? '-' : '+';
    int ax = x < 0 ? -x : x; /* < 100: the fast path needs |X| <= 68 */
    *p++ = (char)('0' + ax / 10);
    *p++ = (char)('0' + ax % 10);
  } else if (x >= 0) {
    int ni = x + 1; /* integer digits, <= 15 */
    memcpy(p, d, (size_t)ni);
    p += ni;
    if (nd > ni) {
      *p++ = '.';
      memcpy(p, d + ni, (size_t)(nd - ni));
      p += nd - ni;
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int i = -1; i > x; i--)
      *p++ = '0';
    memcpy(p, d, (size_t)nd);
    p += nd;
  }
  *p = '\0';
  return (size_t)(p - out);
}

/* snprintf for finite nonzero v; a locale's radix (possibly multibyte) is
   collapsed back to '.', as finite output is only [-]d[.d*][e+-dd].  */
static size_t fallback(double v, char out[32]) {
  int len = snprintf(out, 32, "%.15g", v);
  size_t j = 0;
  for (int i = 0; i < len && i < 31; i++) {
    char c = out[i];
    if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == 'e')
      out[j++] = c;
    else if (j == 0 || out[j - 1] != '.')
      out[j++] = '.';
  }
  out[j] = '\0';
  return j;
}

size_t fz_format_g15(double v, char out[32]) {
  int neg = signbit(v) != 0;
  if (isnan(v))
    return put(out, neg ? "-nan" : "nan");
  if (isinf(v))
    return put(out, neg ? "-inf" : "inf");
  if (v == 0)
    return put(out, neg ? "-0" : "0");

  uint64_t n;
  int x;
  if (digits15(fabs(v), &n, &x))
    return emit(out, neg, n, x);
  return fallback(v, out);
}
