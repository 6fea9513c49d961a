/* JSON text for the writers: strings valid for any bytes, numbers exact. */
#ifndef FZ_JSON_H
#define FZ_JSON_H

#include <stdio.h>

/* A JSON string for the NUL-terminated bytes @p s: quotes, backslashes and
 * control characters escaped, valid UTF-8 passed through, and every byte
 * that is not part of valid UTF-8 written as U+FFFD (a path may hold any
 * bytes; JSON text must be UTF-8). */
void fz_json_string(FILE *f, const char *s);

/* A number as %.15g exactly (fz_format_g15), null when not finite. */
void fz_json_number(FILE *f, double v);

#endif
