/* JSON strings and numbers (json.h). */
#include <config.h>

#include <math.h>

#include "json.h"
#include "numfmt.h"

/* Length of the valid UTF-8 sequence at s (1-4), or 0 if it is not one:
 * no overlong forms, no surrogates, nothing above U+10FFFF. */
static int utf8_valid(const unsigned char *s) {
  const unsigned c = s[0];
  if (c < 0x80)
    return 1;
  if (c >= 0xc2 && c <= 0xdf)
    return (s[1] & 0xc0) == 0x80 ? 2 : 0;
  if (c >= 0xe0 && c <= 0xef) {
    const unsigned lo = c == 0xe0 ? 0xa0 : 0x80, hi = c == 0xed ? 0x9f : 0xbf;
    return s[1] >= lo && s[1] <= hi && (s[2] & 0xc0) == 0x80 ? 3 : 0;
  }
  if (c >= 0xf0 && c <= 0xf4) {
    const unsigned lo = c == 0xf0 ? 0x90 : 0x80, hi = c == 0xf4 ? 0x8f : 0xbf;
    return s[1] >= lo && s[1] <= hi && (s[2] & 0xc0) == 0x80 &&
                   (s[3] & 0xc0) == 0x80
               ? 4
               : 0;
  }
  return 0;
}

void fz_json_string(FILE *f, const char *str) {
  const unsigned char *s = (const unsigned char *)str;
  fputc('"', f);
  while (*s) {
    const int n = utf8_valid(s);
    if (n == 0) {
      fputs("\xef\xbf\xbd", f); /* U+FFFD for a stray byte */
      ++s;
    } else if (n > 1) {
      fwrite(s, 1, (size_t)n, f);
      s += n;
    } else {
      const unsigned char ch = *s++;
      if (ch == '"' || ch == '\\')
        fprintf(f, "\\%c", ch);
      else if (ch < 0x20 || ch == 0x7f)
        fprintf(f, "\\u%04x", ch);
      else
        fputc(ch, f);
    }
  }
  fputc('"', f);
}

void fz_json_number(FILE *f, double v) {
  char buf[32];
  if (isfinite(v))
    fwrite(buf, 1, fz_format_g15(v, buf), f);
  else
    fputs("null", f);
}
