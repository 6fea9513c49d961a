/* A tiny TAP producer for automake's tap-driver.sh: plan, ok, relative and
 * absolute comparisons of doubles, diagnostics. Header-only on purpose. */
#ifndef FZ_TESTS_TAP_H
#define FZ_TESTS_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int tap_count_ = 0;
static int tap_failed_ = 0;

static inline void tap_plan(int n) {
  printf("1..%d\n", n);
  fflush(stdout);
}

/* Diagnostic line (a TAP comment). */
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static inline void
tap_diag(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("# ", stdout);
  vprintf(fmt, ap);
  fputc('\n', stdout);
  va_end(ap);
  fflush(stdout);
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static inline int
tap_ok(int cond, const char *fmt, ...) {
  va_list ap;
  ++tap_count_;
  if (!cond)
    ++tap_failed_;
  printf("%s %d - ", cond ? "ok" : "not ok", tap_count_);
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  fputc('\n', stdout);
  fflush(stdout);
  return cond;
}

/* A check known not to hold yet: "not ok ... # TODO why" (an expected
 * failure, XFAIL); once it holds it is reported as an unexpected pass
 * (XPASS), which fails the suite, so that the TODO goes. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static inline int
tap_todo(int cond, const char *why, const char *fmt, ...) {
  va_list ap;
  ++tap_count_;
  printf("%s %d - ", cond ? "ok" : "not ok", tap_count_);
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  printf(" # TODO %s\n", why);
  fflush(stdout);
  return cond;
}

/* |got - want| <= rtol * |want| (and finite). */
static inline int tap_rel(double got, double want, double rtol,
                          const char *what) {
  double err = fabs(got - want) / (want != 0 ? fabs(want) : 1.0);
  int pass = isfinite(got) && err <= rtol;
  tap_ok(pass, "%s: got %.15g want %.15g (rel err %.3g <= %.3g)", what, got,
         want, err, rtol);
  return pass;
}

/* |got - want| <= atol (and finite). */
static inline int tap_abs(double got, double want, double atol,
                          const char *what) {
  double err = fabs(got - want);
  int pass = isfinite(got) && err <= atol;
  tap_ok(pass, "%s: got %.15g want %.15g (abs err %.3g <= %.3g)", what, got,
         want, err, atol);
  return pass;
}

/* String contains a substring. */
static inline int tap_contains(const char *hay, const char *needle,
                               const char *what) {
  int pass = hay && needle && strstr(hay, needle) != NULL;
  tap_ok(pass, "%s: \"%s\" contains \"%s\"", what, hay ? hay : "(null)",
         needle);
  return pass;
}

/* snprintf that says so (as a diagnostic) when the text did not fit. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static inline void
tap_sfmt(char *buf, size_t size, const char *fmt, ...) {
  va_list ap;
  int n;
  va_start(ap, fmt);
  n = vsnprintf(buf, size, fmt, ap);
  va_end(ap);
  if (n < 0 || (size_t)n >= size)
    tap_diag("truncated: %s", buf);
}

/* Exit status for main: non-zero when anything failed. */
static inline int tap_done(void) {
  return tap_failed_ ? 1 : 0;
}

#endif
