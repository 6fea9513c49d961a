/* Fuzz target for the scenario parser and validator (issue 7).
 *
 * Built two ways from this one file:
 * - with -DFZ_LIBFUZZER and clang -fsanitize=fuzzer,address,undefined
 *   (`make fuzz`): libFuzzer supplies main() and calls
 *   LLVMFuzzerTestOneInput() with mutated inputs;
 * - with the normal compiler (`make check`): the main() below replays the
 *   files and directories named on its command line (default: the
 *   regression corpus $FZ_TOP_SRCDIR/tests/fuzz/corpus) and prints TAP,
 *   one test per file.
 *
 * Besides "no crash, no leak, no undefined behaviour", every input must
 * honour the parser's contract: either a scenario whose cases are safe to
 * write (a file stem of safe characters, not starting with '.'), or an
 * error "fuzz.yaml:LINE:COL: message" whose position lies inside the input
 * and whose message is one line of valid UTF-8 without control characters
 * (C0, DEL, C1, and the line and paragraph separators). */
#define _POSIX_C_SOURCE 200809L

#ifdef HAVE_CONFIG_H
#include <config.h>
#endif

#include <flexzoo/scenario.h>

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FUZZ_NAME "fuzz.yaml"

/* Decode one UTF-8 character at s[0..n); returns its length, 0 if invalid
 * (overlong forms, surrogates and values above U+10FFFF are invalid). */
static size_t utf8_char(const unsigned char *s, size_t n, unsigned long *cp) {
  size_t len, i;
  unsigned long v, min;
  if (s[0] < 0x80) {
    *cp = s[0];
    return 1;
  }
  if ((s[0] & 0xE0) == 0xC0)
    len = 2, v = s[0] & 0x1Fu, min = 0x80;
  else if ((s[0] & 0xF0) == 0xE0)
    len = 3, v = s[0] & 0x0Fu, min = 0x800;
  else if ((s[0] & 0xF8) == 0xF0)
    len = 4, v = s[0] & 0x07u, min = 0x10000;
  else
    return 0;
  if (len > n)
    return 0;
  for (i = 1; i < len; ++i) {
    if ((s[i] & 0xC0) != 0x80)
      return 0;
    v = (v << 6) | (s[i] & 0x3Fu);
  }
  if (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF))
    return 0;
  *cp = v;
  return len;
}

/* Line breaks as libyaml counts them: LF, CR LF, lone CR, NEL, LS, PS.
 * Returns the number of lines and the longest line in characters; 0 when
 * the input is not UTF-8 (libyaml may have decoded UTF-16 instead). */
static int input_shape(const unsigned char *s, size_t n, size_t *lines,
                       size_t *longest) {
  size_t i = 0, col = 0;
  *lines = 1;
  *longest = 0;
  if (n >= 2 &&
      ((s[0] == 0xFE && s[1] == 0xFF) || (s[0] == 0xFF && s[1] == 0xFE)))
    return 0;
  while (i < n) {
    unsigned long cp = s[i];
    size_t len = utf8_char(s + i, n - i, &cp);
    if (len == 0)
      len = 1; /* the parser stops at invalid UTF-8; count bytes on */
    if (cp == '\n' || cp == '\r' || cp == 0x85 || cp == 0x2028 ||
        cp == 0x2029) {
      if (cp == '\r' && i + 1 < n && s[i + 1] == '\n')
        ++len;
      ++*lines;
      col = 0;
    } else {
      ++col;
    }
    if (col > *longest)
      *longest = col;
    i += len;
  }
  return 1;
}

/* Why the parser's answer to @p data breaks its contract, or NULL. */
static const char *contract(const unsigned char *data, size_t size, char *why,
                            size_t whysize, fz_error *err) {
  fz_scenario *s;
  const char *msg;
  unsigned line = 0, col = 0;
  int used = 0;
  size_t lines, longest, n;

  err->status = 0;
  err->msg[0] = '\0';
  s = fz_scenario_parse(FUZZ_NAME, (const char *)data, size, err);
  if (s) {
    const char *bad = NULL;
    if (s->ncases < 1 || !s->cases)
      bad = "parsed with no case";
    for (int i = 0; !bad && i < s->ncases; ++i) {
      const char *nm = s->cases[i].name;
      if (!nm[0] || nm[0] == '.' || strlen(nm) >= FZ_NAME_MAX)
        bad = "case name is not a safe file stem";
      for (const char *p = nm; !bad && *p; ++p)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
              (*p >= '0' && *p <= '9') || *p == '.' || *p == '_' || *p == '-'))
          bad = "case name has an unsafe character";
      if (!bad && !s->cases[i].plugin[0])
        bad = "case without a plugin name";
    }
    fz_scenario_free(s);
    if (bad)
      snprintf(why, whysize, "%s", bad);
    return bad ? why : NULL;
  }

  msg = err->msg;
  if (err->status >= 0) {
    snprintf(why, whysize, "NULL without an error status");
    return why;
  }
  {
    /* Every error (flexzoo check): at least one, the first the same. */
    static fz_error all[FZ_CHECK_MAX_ERRORS];
    const int k = fz_scenario_parse_errors(FUZZ_NAME, (const char *)data,
                                           size, all, FZ_CHECK_MAX_ERRORS);
    if (k < 1 || strcmp(all[0].msg, msg) != 0) {
      snprintf(why, whysize,
               "every-error mode: %d errors, the first not the parser's", k);
      return why;
    }
    for (int e = 0; e < k; ++e)
      if (strncmp(all[e].msg, FUZZ_NAME ":", strlen(FUZZ_NAME) + 1) != 0) {
        snprintf(why, whysize, "every-error mode: error %d without the file",
                 e);
        return why;
      }
  }
  n = strlen(FUZZ_NAME);
  if (strncmp(msg, FUZZ_NAME ":", n + 1) != 0 ||
      sscanf(msg + n + 1, "%u:%u: %n", &line, &col, &used) != 2 || !used ||
      line == 0 || col == 0 || msg[n + 1 + used] == '\0') {
    snprintf(why, whysize, "error not in FILE:LINE:COL: form");
    return why;
  }
  for (size_t i = 0, len = strlen(msg); i < len;) {
    unsigned long cp;
    size_t k = utf8_char((const unsigned char *)msg + i, len - i, &cp);
    if (k == 0 || cp < 0x20 || cp == 0x7f || (cp >= 0x80 && cp < 0xA0) ||
        cp == 0x2028 || cp == 0x2029) {
      snprintf(why, whysize, "message has a control byte or bad UTF-8 at %zu",
               i);
      return why;
    }
    i += k;
  }
  if (input_shape(data, size, &lines, &longest) &&
      (line > lines || col > longest + 1)) {
    snprintf(why, whysize,
             "position %u:%u outside the input (%zu lines, "
             "longest %zu)",
             line, col, lines, longest);
    return why;
  }
  return NULL;
}

#ifdef FZ_LIBFUZZER

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static fz_error err;
  char why[160];
  if (contract(data, size, why, sizeof why, &err)) {
    /* A finding: libFuzzer saves the input when the target aborts. */
    fprintf(stderr, "contract violated: %s\nmessage: %s\n", why, err.msg);
    abort();
  }
  return 0;
}

#else /* replay driver */

#include <dirent.h>
#include <sys/stat.h>
#include <time.h>

/* CPU seconds one corpus file may take (a real scenario parses in well
 * under a millisecond; the margin is for valgrind). */
#define REPLAY_SECONDS 10.0

static int ntests, nfailed;

static int read_file(const char *path, unsigned char **buf, size_t *len) {
  FILE *f = fopen(path, "rb");
  size_t cap = 0;
  *buf = NULL;
  *len = 0;
  if (!f)
    return -1;
  for (;;) {
    size_t got;
    if (*len == cap) {
      unsigned char *nb;
      cap = cap ? 2 * cap : 4096;
      if (cap > (64u << 20) || !(nb = realloc(*buf, cap))) {
        fclose(f);
        return -1;
      }
      *buf = nb;
    }
    got = fread(*buf + *len, 1, cap - *len, f);
    *len += got;
    if (got == 0)
      break;
  }
  if (ferror(f)) {
    fclose(f);
    return -1;
  }
  fclose(f);
  return 0;
}

static void replay_file(const char *path, const char *shown) {
  unsigned char *buf;
  size_t len;
  fz_error err;
  char why[160], first[120];
  const char *bad;
  clock_t t0;
  double cpu;

  ++ntests;
  if (read_file(path, &buf, &len) < 0) {
    free(buf);
    ++nfailed;
    printf("not ok %d - %s: cannot read\n", ntests, shown);
    return;
  }
  t0 = clock();
  bad = contract(buf, len, why, sizeof why, &err);
  cpu = (double)(clock() - t0) / CLOCKS_PER_SEC;
  free(buf);
  if (!bad && cpu > REPLAY_SECONDS) {
    snprintf(why, sizeof why, "took %.1f s of CPU", cpu);
    bad = why;
  }
  /* The message may be long; the TAP line keeps its start. */
  snprintf(first, sizeof first, "%s", err.msg[0] ? err.msg : "parsed");
  if (bad) {
    ++nfailed;
    printf("not ok %d - %s: %s (%s)\n", ntests, shown, bad, first);
  } else {
    printf("ok %d - %s: %s\n", ntests, shown, first);
  }
}

static int by_name(const struct dirent **a, const struct dirent **b) {
  return strcmp((*a)->d_name, (*b)->d_name);
}

static int skip_entry(const struct dirent *e) {
  return e->d_name[0] != '.';
}

static void replay_path(const char *path) {
  struct stat st;
  struct dirent **ents;
  int n;
  if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
    replay_file(path, path);
    return;
  }
  n = scandir(path, &ents, skip_entry, by_name);
  if (n < 0) {
    ++ntests;
    ++nfailed;
    printf("not ok %d - %s: cannot read the directory\n", ntests, path);
    return;
  }
  for (int i = 0; i < n; ++i) {
    size_t need = strlen(path) + strlen(ents[i]->d_name) + 2;
    char *full = malloc(need);
    if (full) {
      snprintf(full, need, "%s/%s", path, ents[i]->d_name);
      if (stat(full, &st) == 0 && S_ISREG(st.st_mode))
        replay_file(full, ents[i]->d_name);
      free(full);
    }
    free(ents[i]);
  }
  free(ents);
}

int main(int argc, char **argv) {
  char def[4096];
  /* Line by line: a sanitizer that ends the process at exit must not take
   * buffered TAP lines with it. */
  setvbuf(stdout, NULL, _IOLBF, 0);
  if (argc < 2) {
    const char *top = getenv("FZ_TOP_SRCDIR");
    snprintf(def, sizeof def, "%s/tests/fuzz/corpus", top && *top ? top : ".");
    replay_path(def);
  } else {
    for (int i = 1; i < argc; ++i)
      replay_path(argv[i]);
  }
  if (ntests == 0) {
    printf("Bail out! no corpus files\n");
    return 1;
  }
  printf("1..%d\n", ntests);
  return nfailed ? 1 : 0;
}

#endif
