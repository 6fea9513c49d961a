/* numfmt.h - fast, exact, locale-independent "%.15g" for doubles.  */
#ifndef FZ_NUMFMT_H
#define FZ_NUMFMT_H

#include <stddef.h>

/* Writes exactly what snprintf (out, 32, "%.15g", v) writes in the C locale
   (at most 22 characters plus NUL) and returns the length.  Thread-safe, no
   global state, independent of the current locale.  */
size_t fz_format_g15(double v, char out[32]);

#endif /* FZ_NUMFMT_H */
