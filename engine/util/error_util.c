#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_util.h"

void fz_error_prefix(fz_error *err, const char *fmt, ...) {
  char tmp[FZ_ERROR_MAX];
  va_list ap;
  int n;
  if (!err)
    return;
  va_start(ap, fmt);
  n = vsnprintf(tmp, sizeof tmp, fmt, ap);
  va_end(ap);
  if (n >= 0 && (size_t)n < sizeof tmp) {
    size_t room = sizeof tmp - (size_t)n - 1, len = strlen(err->msg);
    memcpy(tmp + n, err->msg, len < room ? len : room);
    tmp[n + (len < room ? len : room)] = '\0';
  }
  memcpy(err->msg, tmp, sizeof tmp);
  if (err->status >= 0)
    err->status = -1;
}

const char *fz_exact(double v, char buf[32]) {
  /* The shortest of %.15g, %.16g, %.17g that reads back as v. */
  for (int prec = 15; prec <= 17; ++prec) {
    snprintf(buf, 32, "%.*g", prec, v);
    if (strtod(buf, NULL) == v)
      break;
  }
  return buf;
}
