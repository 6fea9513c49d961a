/* Error helpers shared inside the library. */
#ifndef FZ_ERROR_UTIL_H
#define FZ_ERROR_UTIL_H

#include <flexzoo/plugin.h>

/* Put a printf-style prefix in front of err->msg (truncating the tail) and
 * make the status fatal. */
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void fz_error_prefix(fz_error *err, const char *fmt, ...);

/* @p v with as many digits as it takes to read back exactly (so a value
 * just outside a range never prints as the range's end); returns @p buf. */
const char *fz_exact(double v, char buf[32]);

#endif
