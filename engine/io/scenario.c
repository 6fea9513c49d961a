/* Scenario files (YAML schema version 1): parse, validate, merge defaults.
 *
 * libyaml's event API builds a small tree first, so that hostile input is
 * refused before anything expands: aliases are rejected outright (no alias
 * bombs), nesting depth, scalar length, node and case counts are bounded.
 * The tree is then walked once to validate and to merge `defaults:` into
 * every case, key by key. Every error names FILE:LINE:COL (1-based). */
#ifdef HAVE_CONFIG_H
#include <config.h>
#endif

#include <flexzoo/scenario.h>

#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <yaml.h>

#include "numfmt.h"

/* Limits against hostile input. A real scenario has a depth of 5, a few
 * hundred nodes per case and scalars of a few dozen bytes. */
#define FZ_SC_MAX_DEPTH 32
#define FZ_SC_MAX_SCALAR 4096
#define FZ_SC_MAX_NODES (1u << 20)
#define FZ_SC_MAX_CASES 4096
#define FZ_SC_MAX_FILE (16u << 20)

/* ------------------------------------------------------------- tree --- */

enum node_type { N_SCALAR, N_SEQ, N_MAP };

typedef struct node {
  int type;
  int plain; /* scalar written without quotes (may be a number/bool) */
  fz_mark mark;
  char *s;           /* scalar text, NUL-terminated (may also contain NULs) */
  size_t len;        /* scalar length in bytes */
  struct node **kid; /* sequence items, or mapping key, value, key, ... */
  size_t nkid, cap;
} node;

typedef struct ctx {
  const char *file;
  fz_error *err;
  const char *text;
  size_t len;
  size_t nnodes;
  fz_mark dmarks[8][8]; /* where defaults: set each key (line 0: not) */
  fz_error *list;        /* every error, for check (NULL: the first only) */
  int nlist, maxlist;
} ctx;

static void node_free(node *n) {
  if (!n)
    return;
  for (size_t i = 0; i < n->nkid; ++i)
    node_free(n->kid[i]);
  free(n->kid);
  free(n->s);
  free(n);
}

static fz_mark offset_mark(const ctx *c, size_t off);

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static int
fail(ctx *c, fz_mark m, const char *fmt, ...) {
  char msg[FZ_ERROR_MAX];
  fz_mark end;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (m.line == 0)
    m.line = 1;
  if (m.col == 0)
    m.col = 1;
  /* libyaml puts the end of a stream that lacks a final newline on a line
   * of its own, past the end of the file: point at the end instead (a
   * variant's context has no text: its marks are the file's). */
  if (c->text) {
    end = offset_mark(c, c->len);
    if (m.line > end.line || (m.line == end.line && m.col > end.col))
      m = end;
  }
  fz_error_set(c->err, -1, "%s:%u:%u: %s", c->file, m.line, m.col, msg);
  if (c->list && c->nlist < c->maxlist)
    c->list[c->nlist++] = *c->err;
  return -1;
}

/* After an error: go on with the next key or case (collecting every error
 * for check) while there is room for more. */
static int go_on(const ctx *c) {
  return c->list && c->nlist < c->maxlist;
}

/* Length of the UTF-8 sequence that starts with byte @p ch (1 for a stray
 * continuation byte, so that a walk always advances). */
static size_t utf8_len(unsigned char ch) {
  return ch >= 0xF0 ? 4 : ch >= 0xE0 ? 3 : ch >= 0xC0 ? 2 : 1;
}

/* Copy user text into @p buf for a message: control characters escaped
 * (C0, DEL, C1 and the Unicode line and paragraph separators, which a
 * quoted scalar can hold as escapes; libyaml has already checked the
 * UTF-8), long text cut at a character boundary: one readable line. */
static const char *quote(char *buf, size_t size, const char *s, size_t len) {
  size_t o = 0;
  const size_t keep = size > 12 ? size - 12 : 0; /* room for "\uNNNN..." */
  for (size_t i = 0; i < len;) {
    const unsigned char *u = (const unsigned char *)s + i;
    size_t cl = utf8_len(u[0]);
    unsigned cp = 0;
    if (cl > len - i)
      cl = len - i;
    if (o + cl > keep) {
      memcpy(buf + o, "...", 4);
      return buf;
    }
    if (cl == 2 && u[0] == 0xC2 && u[1] < 0xA0)
      cp = u[1]; /* U+0080..U+009F */
    else if (cl == 3 && u[0] == 0xE2 && u[1] == 0x80 &&
             (u[2] == 0xA8 || u[2] == 0xA9))
      cp = 0x2000u + (u[2] - 0x80u); /* U+2028, U+2029 */
    if (u[0] < 0x20 || u[0] == 0x7f)
      o += (size_t)snprintf(buf + o, size - o, "\\x%02x", u[0]);
    else if (cp)
      o += (size_t)snprintf(buf + o, size - o, "\\u%04x", cp);
    else
      for (size_t k = 0; k < cl; ++k)
        buf[o++] = (char)u[k];
    i += cl;
  }
  buf[o] = '\0';
  return buf;
}

#define QBUF 48
#define Q(buf, n) quote(buf, sizeof buf, (n)->s, (n)->len)

/* Does scalar @p n hold a character quote() would escape? */
static int has_control(const node *n) {
  const unsigned char *u = (const unsigned char *)n->s;
  for (size_t i = 0; i < n->len; ++i)
    if (u[i] < 0x20 || u[i] == 0x7f ||
        (u[i] == 0xC2 && i + 1 < n->len && u[i + 1] < 0xA0) ||
        (u[i] == 0xE2 && i + 2 < n->len && u[i + 1] == 0x80 &&
         (u[i + 2] == 0xA8 || u[i + 2] == 0xA9)))
      return 1;
  return 0;
}

static fz_mark ymark(yaml_mark_t m) {
  fz_mark r = {(unsigned)m.line + 1, (unsigned)m.column + 1};
  return r;
}

/* Length of the line break at byte @p i, 0 if none. libyaml breaks lines
 * at LF, CR LF, a lone CR, NEL, LS and PS. */
static size_t break_len(const ctx *c, size_t i) {
  const unsigned char *t = (const unsigned char *)c->text;
  const size_t left = c->len - i;
  if (t[i] == '\n')
    return 1;
  if (t[i] == '\r')
    return left > 1 && t[i + 1] == '\n' ? 2 : 1;
  if (left > 1 && t[i] == 0xC2 && t[i + 1] == 0x85)
    return 2;
  if (left > 2 && t[i] == 0xE2 && t[i + 1] == 0x80 &&
      (t[i + 2] == 0xA8 || t[i + 2] == 0xA9))
    return 3;
  return 0;
}

/* 1-based position of byte @p off, counting characters as libyaml does. */
static fz_mark offset_mark(const ctx *c, size_t off) {
  fz_mark m = {1, 1};
  size_t i = 0;
  if (off > c->len)
    off = c->len;
  while (i < off) {
    size_t b = break_len(c, i);
    if (b) {
      ++m.line;
      m.col = 1;
      i += b;
      continue;
    }
    if (((unsigned char)c->text[i] & 0xC0) != 0x80)
      ++m.col;
    ++i;
  }
  return m;
}

/* The byte at a 0-based libyaml line/column, or -1. */
static int char_at(const ctx *c, size_t line, size_t col) {
  size_t i = 0;
  while (line > 0 && i < c->len) {
    size_t b = break_len(c, i);
    if (b)
      --line;
    i += b ? b : 1;
  }
  while (col > 0 && i < c->len) {
    ++i;
    while (i < c->len && ((unsigned char)c->text[i] & 0xC0) == 0x80)
      ++i;
    --col;
  }
  return i < c->len ? (unsigned char)c->text[i] : -1;
}

static int parser_error(ctx *c, const yaml_parser_t *p) {
  const char *problem = p->problem ? p->problem : "syntax error";
  fz_mark m = {1, 1};
  char extra[160] = "";
  switch (p->error) {
  case YAML_MEMORY_ERROR:
    return fail(c, m, "out of memory while parsing");
  case YAML_READER_ERROR:
    m = offset_mark(c, p->problem_offset);
    /* libyaml gives the offending byte for malformed UTF-8, the decoded
     * character otherwise (a surrogate, a control character). */
    if (p->problem_value != -1 && strstr(problem, "UTF-8"))
      snprintf(extra, sizeof extra, " (byte 0x%02x)",
               (unsigned)p->problem_value & 0xffu);
    else if (p->problem_value != -1)
      snprintf(extra, sizeof extra, " (U+%04X)",
               (unsigned)p->problem_value & 0x1fffffu);
    return fail(c, m, "%s%s", problem, extra);
  default:
    m = ymark(p->problem_mark);
    if (char_at(c, p->problem_mark.line, p->problem_mark.column) == '\t')
      snprintf(extra, sizeof extra, " (tabs cannot be used for indentation)");
    else if (p->context && (p->context_mark.line != p->problem_mark.line ||
                            p->context_mark.column != p->problem_mark.column))
      snprintf(extra, sizeof extra, " (%s at %u:%u)", p->context,
               (unsigned)p->context_mark.line + 1,
               (unsigned)p->context_mark.column + 1);
    else if (p->context)
      snprintf(extra, sizeof extra, " (%s)", p->context);
    return fail(c, m, "%s%s", problem, extra);
  }
}

static node *node_new(ctx *c, int type, fz_mark m) {
  node *n;
  if (++c->nnodes > FZ_SC_MAX_NODES) {
    fail(c, m, "scenario too large (more than %u YAML nodes)", FZ_SC_MAX_NODES);
    return NULL;
  }
  n = calloc(1, sizeof *n);
  if (!n) {
    fail(c, m, "out of memory");
    return NULL;
  }
  n->type = type;
  n->mark = m;
  return n;
}

static int node_add(ctx *c, node *parent, node *kid) {
  if (parent->nkid == parent->cap) {
    size_t cap = parent->cap ? 2 * parent->cap : 4;
    node **k = realloc(parent->kid, cap * sizeof *k);
    if (!k)
      return fail(c, kid->mark, "out of memory");
    parent->kid = k;
    parent->cap = cap;
  }
  parent->kid[parent->nkid++] = kid;
  return 0;
}

/* Attach a new node to the open collection (or make it the root). */
static int attach(ctx *c, node **root, node **stack, int depth, node *n) {
  if (depth == 0) {
    *root = n;
    return 0;
  }
  if (node_add(c, stack[depth - 1], n) < 0) {
    node_free(n);
    return -1;
  }
  return 0;
}

static int event_to_tree(ctx *c, yaml_event_t *ev, node **root, node **stack,
                         int *depth, int *ndocs) {
  fz_mark m = ymark(ev->start_mark);
  const yaml_char_t *tag = NULL;
  node *n;

  switch (ev->type) {
  case YAML_DOCUMENT_START_EVENT:
    if ((*ndocs)++ > 0)
      return fail(c, m, "only one YAML document is allowed per scenario");
    return 0;
  case YAML_ALIAS_EVENT:
    return fail(c, m, "aliases are not supported");
  case YAML_SCALAR_EVENT:
    tag = ev->data.scalar.tag;
    break;
  case YAML_SEQUENCE_START_EVENT:
    tag = ev->data.sequence_start.tag;
    break;
  case YAML_MAPPING_START_EVENT:
    tag = ev->data.mapping_start.tag;
    break;
  case YAML_SEQUENCE_END_EVENT:
  case YAML_MAPPING_END_EVENT:
    if (*depth > 0)
      --*depth;
    return 0;
  default:
    return 0;
  }
  if (tag)
    return fail(c, m, "YAML tags are not supported");

  if (ev->type == YAML_SCALAR_EVENT) {
    size_t len = ev->data.scalar.length;
    if (len > FZ_SC_MAX_SCALAR)
      return fail(c, m, "scalar too long (%zu bytes, at most %u)", len,
                  FZ_SC_MAX_SCALAR);
    if (!(n = node_new(c, N_SCALAR, m)))
      return -1;
    n->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
    n->len = len;
    n->s = malloc(len + 1);
    if (!n->s) {
      node_free(n);
      return fail(c, m, "out of memory");
    }
    memcpy(n->s, ev->data.scalar.value, len);
    n->s[len] = '\0';
    return attach(c, root, stack, *depth, n);
  }

  if (*depth >= FZ_SC_MAX_DEPTH)
    return fail(c, m, "nesting too deep (more than %d levels)",
                FZ_SC_MAX_DEPTH);
  if (!(n = node_new(c, ev->type == YAML_MAPPING_START_EVENT ? N_MAP : N_SEQ,
                     m)))
    return -1;
  if (attach(c, root, stack, *depth, n) < 0)
    return -1;
  stack[(*depth)++] = n;
  return 0;
}

/* Parse the whole text into a tree; *root stays NULL for an empty stream. */
static int build_tree(ctx *c, node **root) {
  yaml_parser_t p;
  node *stack[FZ_SC_MAX_DEPTH];
  int depth = 0, ndocs = 0, rc = 0, done = 0;

  *root = NULL;
  if (!yaml_parser_initialize(&p)) {
    fz_mark m = {1, 1};
    return fail(c, m, "out of memory");
  }
  yaml_parser_set_input_string(&p, (const unsigned char *)c->text, c->len);
  while (!done && rc == 0) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&p, &ev)) {
      rc = parser_error(c, &p);
      break;
    }
    if (ev.type == YAML_STREAM_END_EVENT)
      done = 1;
    else
      rc = event_to_tree(c, &ev, root, stack, &depth, &ndocs);
    yaml_event_delete(&ev);
  }
  yaml_parser_delete(&p);
  return rc;
}

/* ------------------------------------------------------ value helpers --- */

static const char *type_name(const node *n) {
  switch (n->type) {
  case N_MAP:
    return "a mapping";
  case N_SEQ:
    return "a sequence";
  default:
    return n->plain ? "a plain scalar" : "a quoted string";
  }
}

/* A plain empty scalar, `~` or `null`: YAML's null. */
static int is_null(const node *n) {
  if (n->type != N_SCALAR || !n->plain)
    return 0;
  return n->len == 0 || strcmp(n->s, "~") == 0 || strcmp(n->s, "null") == 0 ||
         strcmp(n->s, "Null") == 0 || strcmp(n->s, "NULL") == 0;
}

static int scalar_is(const node *n, const char *word) {
  size_t wl = strlen(word);
  return n->type == N_SCALAR && n->len == wl && memcmp(n->s, word, wl) == 0;
}

/* Optimal string alignment distance (a transposition costs 1), used only
 * to suggest a spelling; long inputs are not worth comparing. */
static int edit_distance(const char *a, size_t la, const char *b) {
  size_t lb = strlen(b);
  int d[3][66];
  if (la > 64 || lb > 64)
    return INT_MAX;
  for (size_t j = 0; j <= lb; ++j)
    d[0][j] = (int)j;
  for (size_t i = 1; i <= la; ++i) {
    int *cur = d[i % 3], *prev = d[(i - 1) % 3], *pp = d[(i + 1) % 3];
    cur[0] = (int)i;
    for (size_t j = 1; j <= lb; ++j) {
      int cost = a[i - 1] != b[j - 1];
      int v = prev[j] + 1;
      if (cur[j - 1] + 1 < v)
        v = cur[j - 1] + 1;
      if (prev[j - 1] + cost < v)
        v = prev[j - 1] + cost;
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
          pp[j - 2] + 1 < v)
        v = pp[j - 2] + 1;
      cur[j] = v;
    }
  }
  return d[la % 3][lb];
}

/* The closest word of a NULL-terminated list within distance 2, or NULL. */
static const char *suggest(const node *n, const char *const *words) {
  const char *best = NULL;
  int bestd = 3;
  for (; *words; ++words) {
    int d = edit_distance(n->s, n->len, *words);
    if (d < bestd) {
      bestd = d;
      best = *words;
    }
  }
  return best;
}

static int find_word(const node *n, const char *const *words) {
  for (int i = 0; words[i]; ++i)
    if (scalar_is(n, words[i]))
      return i;
  return -1;
}

/* Grammar of a YAML 1.2 core-schema decimal number (no hex, no `_`). */
static int number_syntax(const char *s, int *is_int) {
  const char *p = s;
  int digits = 0;
  *is_int = 1;
  if (*p == '+' || *p == '-')
    ++p;
  while (*p >= '0' && *p <= '9')
    ++p, ++digits;
  if (*p == '.') {
    *is_int = 0;
    ++p;
    while (*p >= '0' && *p <= '9')
      ++p, ++digits;
  }
  if (!digits)
    return 0;
  if (*p == 'e' || *p == 'E') {
    *is_int = 0;
    ++p;
    if (*p == '+' || *p == '-')
      ++p;
    if (!(*p >= '0' && *p <= '9'))
      return 0;
    while (*p >= '0' && *p <= '9')
      ++p;
  }
  return *p == '\0';
}

static int is_special_float(const node *n) {
  static const char *const w[] = {
      ".inf",  ".Inf",  ".INF", "+.inf",    "+.Inf",    "+.INF", "-.inf",
      "-.Inf", "-.INF", ".nan", ".NaN",     ".NAN",     "inf",   "nan",
      "NaN",   "-inf",  "+inf", "infinity", "Infinity", NULL};
  return find_word(n, w) >= 0;
}

/* strtod in the "C" locale whatever the application set: the decimal
 * point of the scenario file is always '.'. */
static double c_strtod(const char *s, int *range) {
  char buf[FZ_SC_MAX_SCALAR + 16];
  const char *dp = localeconv()->decimal_point;
  size_t dl = dp ? strlen(dp) : 0, o = 0;
  char *end;
  double v;
  for (const char *p = s; *p && o + dl + 1 < sizeof buf; ++p) {
    if (*p == '.' && dl > 0) {
      memcpy(buf + o, dp, dl);
      o += dl;
    } else {
      buf[o++] = *p;
    }
  }
  buf[o] = '\0';
  errno = 0;
  v = strtod(buf, &end);
  *range = errno == ERANGE && fabs(v) > 1.0;
  return v;
}

static int get_number(ctx *c, const node *n, const char *what, double *out,
                      int want_int) {
  char qb[QBUF];
  int is_int, range = 0;
  double v;
  if (n->type != N_SCALAR)
    return fail(c, n->mark, "%s must be a number, not %s", what, type_name(n));
  if (!n->plain)
    return fail(c, n->mark,
                "%s must be a number, not a quoted string (remove the quotes)",
                what);
  if (is_special_float(n))
    return fail(c, n->mark, "%s must be a finite number (got '%s')", what,
                Q(qb, n));
  if (n->len == 0 || memchr(n->s, '\0', n->len) ||
      !number_syntax(n->s, &is_int))
    return fail(c, n->mark, "%s must be a number (got '%s')", what, Q(qb, n));
  if (want_int && !is_int)
    return fail(c, n->mark, "%s must be an integer (got '%s')", what, Q(qb, n));
  v = c_strtod(n->s, &range);
  if (range || !isfinite(v))
    return fail(c, n->mark, "%s: number '%s' is out of range", what, Q(qb, n));
  *out = v;
  return 0;
}

static int get_int(ctx *c, const node *n, const char *what, int *out) {
  double v;
  char qb[QBUF];
  if (get_number(c, n, what, &v, 1) < 0)
    return -1;
  if (v < INT_MIN || v > INT_MAX)
    return fail(c, n->mark, "%s: number '%s' is out of range", what, Q(qb, n));
  *out = (int)v;
  return 0;
}

/* A non-empty string scalar (quoted or plain) without NUL bytes. */
static int get_string(ctx *c, const node *n, const char *what) {
  if (n->type != N_SCALAR)
    return fail(c, n->mark, "%s must be a string, not %s", what, type_name(n));
  if (is_null(n) || n->len == 0)
    return fail(c, n->mark, "%s must not be empty", what);
  if (memchr(n->s, '\0', n->len))
    return fail(c, n->mark, "%s must not contain NUL characters", what);
  return 0;
}

static int safe_char(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
         (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
}

/* ---------------------------------------------------- schema tables --- */

enum kind { K_REAL, K_INT, K_ENUM, K_BOOL, K_LIST, K_PLOTS };
enum range { R_NONE, R_POS, R_OPEN, R_LOPEN, R_CLOSED };

typedef struct keydef {
  const char *name;
  int kind;
  size_t off; /* into fz_case */
  int range;
  double lo, hi;
  const char *label;        /* for enum/list messages: "solver kind" */
  const char *const *words; /* enum/list values, index = value or bit */
} keydef;

typedef struct sectdef {
  const char *name;
  const keydef *keys;
  const char *const *names; /* key names, NULL-terminated, for suggestions */
} sectdef;

static const char *const knots_words[] = {"uniform", "graded", NULL};
static const char *const profile_words[] = {"ramp", "smooth", NULL};
static const char *const drive_kind_words[] = {"rotation", "load", NULL};
static const char *const continuation_words[] = {"parameter", "arclength",
                                                 NULL};
static const char *const kind_words[] = {"static", "dynamic", NULL};
static const char *const format_words[] = {"csv", "json", NULL};
static const char *const picture_words[] = {"svg", "png", NULL};
static const char *const junction_words[] = {"rigid", "elastic", NULL};
static const char *const section_model_words[] = {
    "plane_stress", "plane_strain", "auto", NULL};
static const char *const notch_words[] = {"beam", "elasticity", NULL};

#define OFF(m) offsetof(fz_case, m)

static const keydef material_keys[] = {
    {"E", K_REAL, OFF(material.E), R_POS, 0, 0, NULL, NULL},
    {"nu", K_REAL, OFF(material.nu), R_OPEN, -1, 0.5, NULL, NULL},
    {"density", K_REAL, OFF(material.density), R_POS, 0, 0, NULL, NULL},
    {"yield_strength", K_REAL, OFF(material.yield_strength), R_POS, 0, 0, NULL,
     NULL},
    {"safety_factor", K_REAL, OFF(material.safety_factor), R_CLOSED, 1, 1e6,
     NULL, NULL},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const material_names[] = {
    "E", "nu", "density", "yield_strength", "safety_factor", NULL};

static const keydef section_keys[] = {
    {"depth", K_REAL, OFF(depth), R_POS, 0, 0, NULL, NULL},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const section_names[] = {"depth", NULL};

static const keydef disc_keys[] = {
    {"control_points", K_INT, OFF(disc.control_points), R_CLOSED, 3, 10000,
     NULL, NULL},
    {"degree", K_INT, OFF(disc.degree), R_CLOSED, 2, 10, NULL, NULL},
    {"quadrature", K_INT, OFF(disc.quadrature), R_CLOSED, 1, 20, NULL, NULL},
    {"knots", K_ENUM, OFF(disc.knots), R_NONE, 0, 0, "knots value",
     knots_words},
    {"membrane_quadrature", K_INT, OFF(disc.membrane_quadrature), R_CLOSED, 0,
     20, NULL, NULL},
    {"accuracy", K_REAL, OFF(disc.accuracy), R_CLOSED, 1e-12, 1e-2, NULL, NULL},
    {"estimate", K_BOOL, OFF(disc.estimate), R_NONE, 0, 0, NULL, NULL},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const disc_names[] = {
    "control_points",      "degree",   "quadrature", "knots",
    "membrane_quadrature", "accuracy", "estimate",   NULL};

static const keydef drive_keys[] = {
    {"from", K_REAL, OFF(drive.from_deg), R_CLOSED, -3600, 3600, NULL, NULL},
    {"to", K_REAL, OFF(drive.to_deg), R_CLOSED, -3600, 3600, NULL, NULL},
    {"duration", K_REAL, OFF(drive.duration), R_POS, 0, 0, NULL, NULL},
    {"profile", K_ENUM, OFF(drive.profile), R_NONE, 0, 0, "drive profile",
     profile_words},
    {"kind", K_ENUM, OFF(drive.kind), R_NONE, 0, 0, "drive kind",
     drive_kind_words},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const drive_names[] = {"from",    "to",   "duration",
                                          "profile", "kind", NULL};

static const keydef solver_keys[] = {
    {"kind", K_ENUM, OFF(solver.kind), R_NONE, 0, 0, "solver kind", kind_words},
    {"tolerance", K_REAL, OFF(solver.tolerance), R_LOPEN, 0, 1e-2, NULL, NULL},
    {"max_iterations", K_INT, OFF(solver.max_iterations), R_CLOSED, 1, 1000,
     NULL, NULL},
    {"max_step", K_REAL, OFF(solver.max_step_deg), R_POS, 0, 0, NULL, NULL},
    {"time_step", K_REAL, OFF(solver.time_step), R_POS, 0, 0, NULL, NULL},
    {"rho_inf", K_REAL, OFF(solver.rho_inf), R_CLOSED, 0, 1, NULL, NULL},
    {"continuation", K_ENUM, OFF(solver.continuation), R_NONE, 0, 0,
     "continuation", continuation_words},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const solver_names[] = {
    "kind",      "tolerance", "max_iterations", "max_step",
    "time_step", "rho_inf",   "continuation",   NULL};

static const keydef body2_keys[] = {
    {"width", K_REAL, OFF(body2.width), R_CLOSED, 0, 1e9, NULL, NULL},
    {"height", K_REAL, OFF(body2.height), R_CLOSED, 0, 1e9, NULL, NULL},
    {"mass", K_REAL, OFF(body2.mass), R_CLOSED, 0, 1e9, NULL, NULL},
    {"inertia", K_REAL, OFF(body2.inertia), R_CLOSED, 0, 1e12, NULL, NULL},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const body2_names[] = {"width", "height", "mass", "inertia",
                                          NULL};

static const keydef output_keys[] = {
    {"every", K_REAL, OFF(output.every_deg), R_POS, 0, 0, NULL, NULL},
    {"quantities", K_LIST, OFF(output.quantities), R_NONE, 0, 0, "quantity",
     NULL}, /* the words of the quantity table */
    {"formats", K_LIST, OFF(output.formats), R_NONE, 0, 0, "format",
     format_words},
    {"plots", K_PLOTS, OFF(output.plots), R_NONE, 0, 0, "picture format",
     picture_words},
    {"stop_at_yield", K_BOOL, OFF(output.stop_at_yield), R_NONE, 0, 0, NULL,
     NULL},
    {"shape_points", K_INT, OFF(output.shape_points), R_CLOSED, 2, 10000, NULL,
     NULL},
    {"shape_every", K_REAL, OFF(output.shape_every_deg), R_POS, 0, 0, NULL,
     NULL},
    {"variants", K_BOOL, OFF(output.variants), R_NONE, 0, 0, NULL, NULL},
    {"report", K_BOOL, OFF(output.report), R_NONE, 0, 0, NULL, NULL},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const output_names[] = {
    "every",       "quantities", "formats", "plots",  "stop_at_yield",
    "shape_points", "shape_every", "variants", "report", NULL};

static const keydef model_keys[] = {
    {"notch", K_ENUM, OFF(model.notch), R_NONE, 0, 0, "notch model",
     notch_words},
    {"junctions", K_ENUM, OFF(model.junctions), R_NONE, 0, 0, "junctions",
     junction_words},
    {"section", K_ENUM, OFF(model.section), R_NONE, 0, 0, "section model",
     section_model_words},
    {NULL, 0, 0, 0, 0, 0, NULL, NULL}};
static const char *const model_names[] = {"notch", "junctions", "section",
                                          NULL};

enum {
  S_MATERIAL,
  S_SECTION,
  S_DISC,
  S_DRIVE,
  S_SOLVER,
  S_OUTPUT,
  S_BODY2,
  S_MODEL,
  NSECT
};
enum { NKEYMAX = 8 };
enum { K_CP = 0, K_DEGREE = 1, K_FROM = 0, K_TO = 1, K_DURATION = 2 };
enum { K_QUADRATURE = 2, K_KNOTS = 3, K_ACCURACY = 5, K_ESTIMATE = 6 };
enum { K_DRIVE_KIND = 4, K_QUANTITIES = 1 };
enum { K_KIND = 0, K_MAX_STEP = 3, K_TIME_STEP = 4, K_EVERY = 0 };
enum { K_STOP_AT_YIELD = 4, K_SHAPE_POINTS = 5, K_SHAPE_EVERY = 6 };

static const sectdef sections[NSECT] = {
    {"material", material_keys, material_names},
    {"section", section_keys, section_names},
    {"discretization", disc_keys, disc_names},
    {"drive", drive_keys, drive_names},
    {"solver", solver_keys, solver_names},
    {"output", output_keys, output_names},
    {"body2", body2_keys, body2_names},
    {"model", model_keys, model_names}};

static const char *const top_names[] = {"flexzoo", "defaults", "cases", NULL};
static const char *const defaults_names[] = {
    "material", "section", "discretization", "drive", "solver",
    "output",   "body2",   "loads",          "model", NULL};
static const char *const case_names[] = {
    "name",  "description", "hinge",  "material", "section", "discretization",
    "drive", "solver",      "output", "body2",    "loads",   "sweep",
    "model", NULL};
/* Index of "loads" and "sweep" in case_names. */
enum { CASE_LOADS = 10, CASE_SWEEP = 11 };
static const char *const load_names[] = {"force", "moment", "at", "frame",
                                         NULL};
static const char *const frame_words[] = {"fixed", "body", NULL};
static const char *const hinge_names[] = {"plugin", "params", NULL};

/* Mapping walker state: duplicate detection for a fixed key set. */
typedef struct seen {
  fz_mark at[16];
} seen;

/* Check that mapping key @p k is a known, not yet seen key of @p names;
 * returns its index or -1 with the error set. */
static int map_key(ctx *c, const node *k, const char *const *names,
                   const char *where, seen *sn) {
  char qb[QBUF];
  const char *hint;
  int i;
  if (k->type != N_SCALAR)
    return fail(c, k->mark, "mapping keys must be strings, not %s",
                type_name(k));
  i = find_word(k, names);
  if (i < 0) {
    hint = suggest(k, names);
    if (hint)
      return fail(c, k->mark, "unknown key '%s' %s (did you mean '%s'?)",
                  Q(qb, k), where, hint);
    return fail(c, k->mark, "unknown key '%s' %s", Q(qb, k), where);
  }
  if (sn->at[i].line)
    return fail(c, k->mark, "duplicate key '%s' %s (first at %u:%u)", names[i],
                where, sn->at[i].line, sn->at[i].col);
  sn->at[i] = k->mark;
  return i;
}

static int range_check(ctx *c, const keydef *kd, const node *v, double x,
                       const char *what) {
  char qb[QBUF];
  switch (kd->range) {
  case R_POS:
    if (!(x > 0))
      return fail(c, v->mark, "%s must be > 0 (got %s)", what, Q(qb, v));
    break;
  case R_OPEN:
    if (!(x > kd->lo && x < kd->hi))
      return fail(c, v->mark, "%s must be in (%g, %g) (got %s)", what, kd->lo,
                  kd->hi, Q(qb, v));
    break;
  case R_LOPEN:
    if (!(x > kd->lo && x <= kd->hi))
      return fail(c, v->mark, "%s must be in (%g, %g] (got %s)", what, kd->lo,
                  kd->hi, Q(qb, v));
    break;
  case R_CLOSED:
    if (!(x >= kd->lo && x <= kd->hi)) {
      if (kd->kind == K_INT)
        return fail(c, v->mark, "%s must be between %g and %g (got %s)", what,
                    kd->lo, kd->hi, Q(qb, v));
      return fail(c, v->mark, "%s must be in [%g, %g] (got %s)", what, kd->lo,
                  kd->hi, Q(qb, v));
    }
    break;
  default:
    break;
  }
  return 0;
}

static int unknown_word(ctx *c, const node *v, const keydef *kd) {
  char qb[QBUF], list[256] = "";
  const char *hint = suggest(v, kd->words);
  size_t o = 0;
  if (hint)
    return fail(c, v->mark, "unknown %s '%s' (did you mean '%s'?)", kd->label,
                Q(qb, v), hint);
  for (int i = 0; kd->words[i] && o < sizeof list; ++i)
    o += (size_t)snprintf(list + o, sizeof list - o, "%s%s", i ? ", " : "",
                          kd->words[i]);
  return fail(c, v->mark, "unknown %s '%s' (expected one of: %s)", kd->label,
              Q(qb, v), list);
}

static int apply_list(ctx *c, const keydef *kd, const node *v, const char *what,
                      unsigned *out) {
  unsigned mask = 0;
  char qb[QBUF];
  if (is_null(v) || (v->type == N_SEQ && v->nkid == 0))
    return fail(c, v->mark, "%s must not be empty", what);
  if (v->type != N_SEQ)
    return fail(c, v->mark, "%s must be a sequence such as [%s], not %s", what,
                kd->words[0], type_name(v));
  for (size_t i = 0; i < v->nkid; ++i) {
    const node *it = v->kid[i];
    int w;
    if (it->type != N_SCALAR)
      return fail(c, it->mark, "%s: each %s must be a name, not %s", what,
                  kd->label, type_name(it));
    w = find_word(it, kd->words);
    if (w < 0)
      return unknown_word(c, it, kd);
    if (mask & (1u << w))
      return fail(c, it->mark, "%s: duplicate %s '%s'", what, kd->label,
                  Q(qb, it));
    mask |= 1u << w;
  }
  *out = mask;
  return 0;
}

static int apply_value(ctx *c, const keydef *kd, const node *v,
                       const char *what, fz_case *cs) {
  char *base = (char *)cs + kd->off;
  char qb[QBUF];
  double x;
  int i = 0, w;

  switch (kd->kind) {
  case K_REAL:
    if (get_number(c, v, what, &x, 0) < 0 || range_check(c, kd, v, x, what) < 0)
      return -1;
    memcpy(base, &x, sizeof x);
    return 0;
  case K_INT:
    if (get_int(c, v, what, &i) < 0 || range_check(c, kd, v, i, what) < 0)
      return -1;
    memcpy(base, &i, sizeof i);
    return 0;
  case K_ENUM:
    if (v->type != N_SCALAR)
      return fail(c, v->mark, "%s must be a name, not %s", what, type_name(v));
    w = find_word(v, kd->words);
    if (w < 0)
      return unknown_word(c, v, kd);
    memcpy(base, &w, sizeof w);
    if (kd->off == offsetof(fz_case, solver.kind))
      cs->solver_kind_mark = v->mark; /* for "not available" at check time */
    return 0;
  case K_BOOL: {
    static const char *const t[] = {"true", "True", "TRUE", NULL};
    static const char *const f[] = {"false", "False", "FALSE", NULL};
    if (v->type != N_SCALAR)
      return fail(c, v->mark, "%s must be true or false, not %s", what,
                  type_name(v));
    if (!v->plain)
      return fail(c, v->mark, "%s must be true or false, not a quoted string",
                  what);
    if (find_word(v, t) >= 0)
      i = 1;
    else if (find_word(v, f) >= 0)
      i = 0;
    else
      return fail(c, v->mark, "%s must be true or false (got '%s')", what,
                  Q(qb, v));
    memcpy(base, &i, sizeof i);
    return 0;
  }
  case K_PLOTS: { /* true (SVG and PNG), false, or [svg] / [svg, png] */
    unsigned m = 0;
    if (v->type == N_SEQ) {
      if (apply_list(c, kd, v, what, &m) < 0)
        return -1;
      if (!(m & 1u))
        return fail(c, v->mark,
                    "%s: the SVG is always drawn: [svg] or [svg, png]", what);
      i = (int)m;
    } else {
      keydef b = *kd;
      b.kind = K_BOOL;
      if (apply_value(c, &b, v, what, cs) < 0)
        return -1;
      memcpy(&i, base, sizeof i);
      i = i ? 3 : 0;
    }
    memcpy(base, &i, sizeof i);
    return 0;
  }
  case K_LIST: {
    unsigned m = 0;
    keydef list = *kd;
    const char *qwords[FZ_SAMPLE_MAX + 1];
    if (!kd->words) { /* output.quantities: the table's words, in order */
      size_t k = 0;
      for (; k < fz_quantity_count() && k < FZ_SAMPLE_MAX; ++k)
        qwords[k] = fz_quantity_get(k)->word;
      qwords[k] = NULL;
      list.words = qwords;
    }
    if (apply_list(c, &list, v, what, &m) < 0)
      return -1;
    memcpy(base, &m, sizeof m);
    return 0;
  }
  default:
    return fail(c, v->mark, "internal error: bad key kind");
  }
}

/* Apply one section mapping (material, drive, ...) over @p cs, key by key.
 * @p marks (may be NULL) records where each key was set, for the
 * cross-field checks. */
static int apply_section(ctx *c, int si, const node *v, fz_case *cs,
                         fz_mark *marks) {
  const sectdef *sd = &sections[si];
  char where[64], what[96];
  seen sn;
  int errors = 0;
  if (is_null(v))
    return 0;
  if (v->type != N_MAP)
    return fail(c, v->mark, "%s must be a mapping, not %s", sd->name,
                type_name(v));
  memset(&sn, 0, sizeof sn);
  snprintf(where, sizeof where, "in %s", sd->name);
  for (size_t i = 0; i + 1 < v->nkid; i += 2) {
    int k = map_key(c, v->kid[i], sd->names, where, &sn);
    if (k >= 0) {
      snprintf(what, sizeof what, "%s.%s", sd->name, sd->keys[k].name);
      if (apply_value(c, &sd->keys[k], v->kid[i + 1], what, cs) < 0)
        k = -1;
      else if (marks)
        marks[k] = v->kid[i]->mark;
    }
    if (k < 0) {
      if (!go_on(c))
        return -1;
      ++errors;
    }
  }
  return errors ? -1 : 0;
}

static int section_index(const node *k) {
  for (int i = 0; i < NSECT; ++i)
    if (scalar_is(k, sections[i].name))
      return i;
  return -1;
}

/* ------------------------------------------------------------ loads --- */

/* A pair of numbers [a, b] (what: "loads[2].force"). */
static int get_pair(ctx *c, const node *v, const char *what, const char *unit,
                    double out[2]) {
  char w2[128];
  if (v->type != N_SEQ || v->nkid != 2)
    return fail(
        c, v->mark, "%s must be a pair of numbers [x, y] (%s), not %s", what,
        unit, v->type == N_SEQ ? "a sequence of another length" : type_name(v));
  for (int k = 0; k < 2; ++k) {
    snprintf(w2, sizeof w2, "%s[%d]", what, k);
    if (get_number(c, v->kid[k], w2, &out[k], 0) < 0)
      return -1;
  }
  return 0;
}

/* loads: a sequence of {force: [Fx, Fy], at: [x, y], frame: fixed|body} or
 * {moment: M} (DESIGN.md 6.1); it replaces the defaults' list whole. */
static int load_loads(ctx *c, const node *v, fz_case *cs) {
  char what[64];
  cs->nloads = 0;
  cs->loads_mark = v->mark;
  if (is_null(v))
    return 0;
  if (v->type != N_SEQ)
    return fail(c, v->mark,
                "loads must be a sequence such as [{force: [0, -10]}], not %s",
                type_name(v));
  if (v->nkid > FZ_MAX_LOADS)
    return fail(c, v->kid[FZ_MAX_LOADS]->mark, "too many loads (at most %d)",
                FZ_MAX_LOADS);
  for (size_t i = 0; i < v->nkid; ++i) {
    const node *it = v->kid[i];
    const node *force = NULL, *moment = NULL, *at = NULL, *frame = NULL;
    fz_load *l = &cs->loads[i];
    seen sn;
    snprintf(what, sizeof what, "loads[%zu]", i + 1);
    if (it->type != N_MAP)
      return fail(c, it->mark,
                  "%s must be a mapping such as {force: [0, -10], at: [150, "
                  "0]} or {moment: 50}, not %s",
                  what, type_name(it));
    memset(&sn, 0, sizeof sn);
    for (size_t j = 0; j + 1 < it->nkid; j += 2) {
      char where[80];
      int k;
      snprintf(where, sizeof where, "in %s", what);
      if ((k = map_key(c, it->kid[j], load_names, where, &sn)) < 0)
        return -1;
      *(k == 0   ? &force
        : k == 1 ? &moment
        : k == 2 ? &at
                 : &frame) = it->kid[j + 1];
    }
    memset(l, 0, sizeof *l);
    if (!force == !moment)
      return fail(c, it->mark,
                  "%s needs exactly one of force (N, [Fx, Fy]) and moment "
                  "(N mm)",
                  what);
    if (moment) {
      char w2[96];
      if (at || frame)
        return fail(c, (at ? at : frame)->mark,
                    "%s: a moment has no point or frame (it is the same on "
                    "all of body 2)",
                    what);
      snprintf(w2, sizeof w2, "%s.moment", what);
      l->kind = FZ_LOAD_MOMENT;
      if (get_number(c, moment, w2, &l->moment, 0) < 0)
        return -1;
    } else {
      char w2[96];
      l->kind = FZ_LOAD_FORCE;
      snprintf(w2, sizeof w2, "%s.force", what);
      if (get_pair(c, force, w2, "N", l->force) < 0)
        return -1;
      if (at) {
        snprintf(w2, sizeof w2, "%s.at", what);
        if (get_pair(c, at, w2, "mm, in the reference configuration", l->at) <
            0)
          return -1;
        l->at_given = 1;
      }
      if (frame) {
        const keydef fk = {"frame", K_ENUM,       0,          R_NONE, 0,
                           0,       "load frame", frame_words};
        int w;
        if (frame->type != N_SCALAR)
          return fail(c, frame->mark, "%s.frame must be fixed or body, not %s",
                      what, type_name(frame));
        if ((w = find_word(frame, frame_words)) < 0)
          return unknown_word(c, frame, &fk);
        l->follower = w == 1;
      }
    }
    ++cs->nloads;
  }
  return 0;
}

/* ------------------------------------------------------------ cases --- */

static int check_case_name(ctx *c, const node *v, fz_case *cs) {
  char qb[QBUF];
  if (get_string(c, v, "case name") < 0)
    return -1;
  for (size_t i = 0; i < v->len; ++i)
    if (!safe_char(v->s[i]))
      return fail(c, v->mark,
                  "case name '%s' is not a safe file name: use only letters, "
                  "digits, '.', '_' and '-'",
                  Q(qb, v));
  if (v->s[0] == '.')
    return fail(c, v->mark,
                "case name '%s' is not a safe file name: it must not start "
                "with '.'",
                Q(qb, v));
  if (v->len >= FZ_NAME_MAX)
    return fail(c, v->mark,
                "case name '%s' is not a safe file name: longer than %d "
                "characters",
                Q(qb, v), FZ_NAME_MAX - 1);
  memcpy(cs->name, v->s, v->len + 1);
  return 0;
}

static int load_params(ctx *c, const node *v, fz_case *cs) {
  char qb[QBUF], what[FZ_NAME_MAX + 32];
  if (is_null(v))
    return 0;
  if (v->type != N_MAP)
    return fail(c, v->mark, "hinge.params must be a mapping, not %s",
                type_name(v));
  for (size_t i = 0; i + 1 < v->nkid; i += 2) {
    const node *k = v->kid[i];
    fz_param_value *pv;
    if (get_string(c, k, "hinge parameter name") < 0)
      return -1;
    if (k->len >= FZ_NAME_MAX)
      return fail(c, k->mark,
                  "hinge parameter name '%s' is too long (at "
                  "most %d characters)",
                  Q(qb, k), FZ_NAME_MAX - 1);
    /* The name reaches messages outside this file (fz_case_params). */
    if (has_control(k))
      return fail(c, k->mark,
                  "hinge parameter name '%s' must not contain control "
                  "characters",
                  Q(qb, k));
    for (int j = 0; j < cs->nparams; ++j)
      if (strcmp(cs->params[j].name, k->s) == 0)
        return fail(c, k->mark,
                    "duplicate key '%s' in hinge.params (first at %u:%u)",
                    Q(qb, k), cs->params[j].mark.line, cs->params[j].mark.col);
    if (cs->nparams >= FZ_MAX_PARAMS)
      return fail(c, k->mark, "too many hinge parameters (at most %d)",
                  FZ_MAX_PARAMS);
    pv = &cs->params[cs->nparams];
    snprintf(what, sizeof what, "hinge parameter '%s'", Q(qb, k));
    if (get_number(c, v->kid[i + 1], what, &pv->value, 0) < 0)
      return -1;
    memcpy(pv->name, k->s, k->len + 1);
    pv->mark = k->mark;
    ++cs->nparams;
  }
  return 0;
}

static int load_hinge(ctx *c, const node *v, fz_case *cs) {
  char qb[QBUF];
  const node *plugin = NULL, *params = NULL;
  seen sn;
  if (v->type != N_MAP)
    return fail(c, v->mark,
                "hinge must be a mapping such as {plugin: leaf}, not %s",
                type_name(v));
  memset(&sn, 0, sizeof sn);
  for (size_t i = 0; i + 1 < v->nkid; i += 2) {
    int k = map_key(c, v->kid[i], hinge_names, "in hinge", &sn);
    if (k < 0)
      return -1;
    if (k == 0)
      plugin = v->kid[i + 1];
    else
      params = v->kid[i + 1];
  }
  if (!plugin)
    return fail(c, v->mark, "hinge is missing required key 'plugin'");
  if (get_string(c, plugin, "hinge.plugin") < 0)
    return -1;
  if (plugin->len >= FZ_NAME_MAX)
    return fail(c, plugin->mark,
                "plugin name '%s' is too long (at most %d characters)",
                Q(qb, plugin), FZ_NAME_MAX - 1);
  for (size_t i = 0; i < plugin->len; ++i)
    if (!safe_char(plugin->s[i]))
      return fail(c, plugin->mark,
                  "plugin name '%s' is not valid: use only letters, digits, "
                  "'.', '_' and '-'",
                  Q(qb, plugin));
  memcpy(cs->plugin, plugin->s, plugin->len + 1);
  cs->plugin_mark = plugin->mark;
  cs->hinge_mark = params ? params->mark : v->mark;
  cs->nparams = 0;
  return params ? load_params(c, params, cs) : 0;
}

static fz_mark first_set(fz_mark a, fz_mark b, fz_mark fallback) {
  return a.line ? a : b.line ? b : fallback;
}

/* Where a key was set: in the case, else in defaults, else the case. */
static fz_mark key_mark(const ctx *c, fz_mark (*marks)[NKEYMAX], int si, int ki,
                        const fz_case *cs) {
  return first_set(marks[si][ki], c->dmarks[si][ki], cs->mark);
}

/* Nothing accepted runs unbounded: the rows a case writes, the steps of
 * the path and the time steps of a dynamic run are bounded, and the
 * message says what was asked and what would do. */
static int check_limits(ctx *c, const fz_case *cs, fz_mark (*marks)[NKEYMAX]) {
  const double span = fabs(cs->drive.to_deg - cs->drive.from_deg);
  const double rows = floor(span / cs->output.every_deg) + 2.0;
  if (!(rows <= FZ_MAX_ROWS))
    return fail(c, key_mark(c, marks, S_OUTPUT, K_EVERY, cs),
                "case '%s': output.every = %g deg asks for %.3g rows over "
                "the %g deg of the drive; the limit is %d rows a case "
                "(every >= %.3g deg)",
                cs->name, cs->output.every_deg, rows, span, FZ_MAX_ROWS,
                span / (FZ_MAX_ROWS - 2));
  if (cs->solver.kind == FZ_SOLVER_STATIC) {
    /* The walk goes from the reference (0 deg) to from, then to to. */
    const double path = fabs(cs->drive.from_deg) + span;
    const double steps = path / cs->solver.max_step_deg;
    if (!(steps <= FZ_MAX_STEPS))
      return fail(c, key_mark(c, marks, S_SOLVER, K_MAX_STEP, cs),
                  "case '%s': solver.max_step = %g deg needs at least "
                  "%.3g steps for the %g deg of the path; the limit is %d "
                  "(max_step >= %.3g deg)",
                  cs->name, cs->solver.max_step_deg, steps, path, FZ_MAX_STEPS,
                  path / FZ_MAX_STEPS);
  } else if (cs->solver.time_step > 0.0) {
    const double steps = cs->drive.duration / cs->solver.time_step;
    if (!(steps <= FZ_MAX_STEPS))
      return fail(c, key_mark(c, marks, S_SOLVER, K_TIME_STEP, cs),
                  "case '%s': solver.time_step = %g s needs %.3g time "
                  "steps for the %g s of the drive; the limit is %d "
                  "(time_step >= %.3g s; the default, duration / 1000, "
                  "resolves the paper's drive)",
                  cs->name, cs->solver.time_step, steps, cs->drive.duration,
                  FZ_MAX_STEPS, cs->drive.duration / FZ_MAX_STEPS);
  }
  return 0;
}

static const node *map_find(const node *map, const char *key);

static int load_case(ctx *c, const node *v, const fz_case *tmpl, fz_case *cs) {
  fz_mark marks[NSECT][NKEYMAX];
  const node *name = NULL, *hinge = NULL;
  seen sn;
  int errors = 0;

  if (v->type != N_MAP)
    return fail(c, v->mark, "each case must be a mapping, not %s",
                type_name(v));
  *cs = *tmpl;
  cs->mark = v->mark;
  cs->sweep = NULL;
  cs->variant = -1;
  memset(marks, 0, sizeof marks);
  memset(&sn, 0, sizeof sn);
  for (size_t i = 0; i + 1 < v->nkid; i += 2) {
    const node *k = v->kid[i], *val = v->kid[i + 1];
    int ki = map_key(c, k, case_names, "in case", &sn), si, bad = 0;
    if (ki < 0) {
      bad = 1;
    } else if (ki == 0) {
      name = val;
      bad = check_case_name(c, val, cs) < 0;
    } else if (ki == 1) {
      if (val->type != N_SCALAR)
        bad = fail(c, val->mark, "description must be a string, not %s",
                   type_name(val)) < 0;
    } else if (ki == 2) {
      hinge = val;
      bad = load_hinge(c, val, cs) < 0;
    } else if (ki == CASE_LOADS) {
      bad = load_loads(c, val, cs) < 0;
    } else if (ki == CASE_SWEEP) {
      continue; /* read by load_sweep, once the case itself is valid */
    } else {
      si = section_index(k);
      bad = apply_section(c, si, val, cs, marks[si]) < 0;
    }
    if (bad) { /* (check: the other keys too, each on its own) */
      if (!go_on(c))
        return -1;
      ++errors;
    }
  }
  if (errors) /* the checks across keys would only repeat them */
    return -1;
  if (!name)
    return fail(c, v->mark, "case is missing required key 'name'");
  if (!hinge)
    return fail(c, v->mark, "case '%s' is missing required key 'hinge'",
                cs->name);

  /* Accuracy by request (DESIGN.md 6.3): a discretisation that gives no
   * control points is chosen to the accuracy asked for (1e-6 when none
   * is); what it leaves
   * out takes the settings the search works best with (degree 5, graded
   * knots, degree + 1 Gauss points), and the search starts at 2 degree +
   * 1 control points a beam. */
  {
    const int given_cp =
        marks[S_DISC][K_CP].line || c->dmarks[S_DISC][K_CP].line;
    const int given_acc =
        marks[S_DISC][K_ACCURACY].line || c->dmarks[S_DISC][K_ACCURACY].line;
    if (given_cp && given_acc)
      return fail(c, key_mark(c, marks, S_DISC, K_ACCURACY, cs),
                  "case '%s': give discretization.accuracy or "
                  "discretization.control_points, not both (fixed control "
                  "points with an estimate of their error: estimate: true)",
                  cs->name);
    /* No control points at all: converged by default, to 1e-6. */
    if (!given_cp && !given_acc)
      cs->disc.accuracy = FZ_DEFAULT_ACCURACY;
    if (!given_cp) {
      if (!marks[S_DISC][K_DEGREE].line && !c->dmarks[S_DISC][K_DEGREE].line)
        cs->disc.degree = 5;
      if (!marks[S_DISC][K_QUADRATURE].line &&
          !c->dmarks[S_DISC][K_QUADRATURE].line)
        cs->disc.quadrature = cs->disc.degree + 1;
      if (!marks[S_DISC][K_KNOTS].line && !c->dmarks[S_DISC][K_KNOTS].line)
        cs->disc.knots = FZ_KNOTS_GRADED;
      /* Odd, so that a beam split at its middle (the solid cross) gets
       * equal halves at every level (2n - 1). */
      cs->disc.control_points = 2 * cs->disc.degree + 1;
      cs->disc.estimate = 0;
    }
  }
  /* Cross-field checks on the merged case. */
  if (cs->disc.control_points <= cs->disc.degree)
    return fail(
        c, first_set(marks[S_DISC][K_CP], marks[S_DISC][K_DEGREE], cs->mark),
        "case '%s': discretization.control_points (%d) must be "
        "greater than discretization.degree (%d)",
        cs->name, cs->disc.control_points, cs->disc.degree);
  if (cs->drive.from_deg == cs->drive.to_deg)
    return fail(
        c, first_set(marks[S_DRIVE][K_TO], marks[S_DRIVE][K_FROM], cs->mark),
        "case '%s': drive.from and drive.to are both %g deg (the "
        "drive must move)",
        cs->name, cs->drive.from_deg);
  /* The report animates the deformed hinge: a case in it computes its
   * shapes (every 2 deg or the nearest multiple of every, 21 points a
   * beam, unless set), without the figure fig-shape it did not ask for.
   * A study's variants are summary rows, not animated. */
  if (cs->output.report && !(cs->output.quantities & FZ_Q_SHAPE) &&
      !map_find(v, "sweep")) {
    cs->output.quantities |= FZ_Q_SHAPE;
    cs->output.shape_for_report = 1;
    if (!(marks[S_OUTPUT][K_SHAPE_EVERY].line ||
          c->dmarks[S_OUTPUT][K_SHAPE_EVERY].line))
      cs->output.shape_every_deg =
          cs->output.every_deg * fmax(1.0, nearbyint(2.0 / cs->output.every_deg));
    if (!(marks[S_OUTPUT][K_SHAPE_POINTS].line ||
          c->dmarks[S_OUTPUT][K_SHAPE_POINTS].line))
      cs->output.shape_points = 21;
  }
  if (cs->output.quantities & FZ_Q_SHAPE) {
    const double k = cs->output.shape_every_deg / cs->output.every_deg;
    if (!(fabs(k - nearbyint(k)) <= 1e-9 * k && k >= 1.0 - 1e-9))
      return fail(c, key_mark(c, marks, S_OUTPUT, K_SHAPE_EVERY, cs),
                  "case '%s': output.shape_every = %g deg must be a multiple "
                  "of output.every = %g deg (the shapes are drawn at output "
                  "rows)",
                  cs->name, cs->output.shape_every_deg, cs->output.every_deg);
  }
  if (cs->drive.kind == FZ_DRIVE_LOAD) {
    const fz_mark at = key_mark(c, marks, S_DRIVE, K_DRIVE_KIND, cs);
    const unsigned drive_only = FZ_Q_TORQUE | FZ_Q_STIFFNESS;
    if (cs->nloads == 0)
      return fail(c, at,
                  "case '%s': drive.kind: load walks the loads' factor, but "
                  "the case has no loads",
                  cs->name);
    if (cs->solver.kind == FZ_SOLVER_DYNAMIC)
      return fail(c, at,
                  "case '%s': drive.kind: load is a quasi-static path; the "
                  "dynamic solver drives body 2's rotation",
                  cs->name);
    /* The default quantities without the drive's; asked for, refused. */
    if (!marks[S_OUTPUT][K_QUANTITIES].line &&
        !c->dmarks[S_OUTPUT][K_QUANTITIES].line)
      cs->output.quantities &= ~drive_only;
    if (cs->output.quantities & drive_only)
      return fail(c, key_mark(c, marks, S_OUTPUT, K_QUANTITIES, cs),
                  "case '%s': %s does not exist when drive.kind is load "
                  "(body 2 is free and nothing drives it; its rotation "
                  "theta_deg is a result)",
                  cs->name,
                  (cs->output.quantities & FZ_Q_TORQUE) ? "torque"
                                                        : "stiffness");
  }
  if (cs->output.quantities & FZ_Q_FREQUENCIES)
    for (int i = 0; i < cs->nloads; ++i)
      if (cs->loads[i].kind == FZ_LOAD_FORCE && cs->loads[i].follower)
        return fail(c, key_mark(c, marks, S_OUTPUT, K_QUANTITIES, cs),
                    "case '%s': frequencies under a follower load (frame: "
                    "body) would need a non-symmetric eigenproblem (the load "
                    "is not conservative); use a dead load (frame: fixed)",
                    cs->name);
  if (cs->nloads > 0 && cs->solver.kind == FZ_SOLVER_DYNAMIC)
    return fail(c, cs->loads_mark,
                "case '%s': loads are applied by the quasi-static solver; "
                "the dynamic one (solver.kind: dynamic) does not take them",
                cs->name);
  if (cs->output.stop_at_yield && !(cs->material.yield_strength > 0.0))
    return fail(c, key_mark(c, marks, S_OUTPUT, K_STOP_AT_YIELD, cs),
                "case '%s': output.stop_at_yield needs "
                "material.yield_strength (MPa)",
                cs->name);
  return check_limits(c, cs, marks);
}

/* ----------------------------------------------------------- sweeps --- */

/* A sweep (DESIGN.md 6.4) varies scalar keys of its case by dotted path.
 * A variant is made the way a case is: the varied values are written
 * into a copy of the case's tree (the key nodes marked at the sweep, so
 * that a bad combination is reported there) and the copy is merged and
 * validated by load_case, the same code as for the case as written. */

/* The key a path names. */
enum { T_SECTION, T_PARAM, T_LOAD };
typedef struct target {
  int what;
  int si;               /* T_SECTION: the section, and its key */
  const keydef *kd;
  char name[FZ_NAME_MAX]; /* T_PARAM: the hinge parameter */
  int load, lkey, comp; /* T_LOAD: 0-based index, load_names key, [k] or -1 */
} target;

/* What the parser keeps for the variants. */
typedef struct scenario_priv {
  node *root; /* the whole tree, when a case has a sweep */
  fz_case tmpl;
  fz_mark dmarks[8][8];
  const node **case_node;
  fz_sweep *sweeps;
  target (*targets)[FZ_SWEEP_MAX_AXES];
  int ncases;
} scenario_priv;

static const char *const sweep_names[] = {"mode", "samples", "seed", "vary",
                                          NULL};
static const char *const mode_words[] = {"grid", "zip", "random", NULL};
static const char *const axis_names[] = {"from",  "to",     "steps",
                                         "scale", "values", NULL};
static const char *const scale_words[] = {"linear", "log", NULL};
/* Longest value text a sweep substitutes. */
#define VALUE_MAX 40

/* Every "section.key" path, for suggestions (into the caller's arrays). */
static const char *const *path_words(char (*buf)[48], const char **words) {
  int n = 0;
  for (int si = 0; si < NSECT; ++si)
    for (int k = 0; sections[si].keys[k].name; ++k) {
      snprintf(buf[n], sizeof buf[n], "%s.%s", sections[si].name,
               sections[si].keys[k].name);
      words[n] = buf[n];
      ++n;
    }
  words[n++] = "hinge.params";
  words[n] = NULL;
  return words;
}

static const node *map_find(const node *map, const char *key) {
  if (!map || map->type != N_MAP)
    return NULL;
  for (size_t i = 0; i + 1 < map->nkid; i += 2)
    if (scalar_is(map->kid[i], key))
      return map->kid[i + 1];
  return NULL;
}

/* Resolve the path written as key @p k of vary: into @p t. */
static int sweep_target(ctx *c, const node *k, const node *casenode,
                        target *t) {
  char qb[QBUF];
  const char *p = k->s;
  memset(t, 0, sizeof *t);
  t->comp = -1;
  if (get_string(c, k, "a sweep's path") < 0)
    return -1;
  if (strncmp(p, "hinge.params.", 13) == 0) {
    const char *name = p + 13;
    if (!*name || strchr(name, '.') || strlen(name) >= FZ_NAME_MAX ||
        has_control(k))
      return fail(c, k->mark,
                  "'%s' is not a hinge parameter's path "
                  "(hinge.params.NAME, NAME as in 'flexzoo describe')",
                  Q(qb, k));
    t->what = T_PARAM;
    strcpy(t->name, name);
    return 0;
  }
  if (strcmp(p, "hinge.plugin") == 0 || strcmp(p, "name") == 0 ||
      strcmp(p, "description") == 0 || strncmp(p, "sweep", 5) == 0)
    return fail(c, k->mark,
                "'%s' cannot be varied (a sweep varies one hinge's keys; "
                "other hinges are other cases)",
                Q(qb, k));
  if (strncmp(p, "loads[", 6) == 0) {
    char *end;
    const node *loads = map_find(casenode, "loads"), *item, *val;
    const long n = strtol(p + 6, &end, 10);
    const char *key;
    int lk = -1;
    if (end == p + 6 || strncmp(end, "].", 2) != 0 || n < 1)
      return fail(c, k->mark,
                  "'%s' is not a load's path (loads[N].moment, "
                  "loads[N].force[0] or [1], loads[N].at[0] or [1], "
                  "loads[N].frame; N from 1)",
                  Q(qb, k));
    key = end + 2;
    for (int i = 0; load_names[i]; ++i) {
      const size_t l = strlen(load_names[i]);
      if (strncmp(key, load_names[i], l) == 0 &&
          (key[l] == '\0' || key[l] == '['))
        lk = i;
    }
    if (lk < 0)
      return fail(c, k->mark,
                  "'%s': a load has no key '%s' (force, moment, at, frame)",
                  Q(qb, k), key);
    if (!loads || loads->type != N_SEQ)
      return fail(c, k->mark,
                  "'%s': the case has no loads list of its own (give the "
                  "loads in the case to vary them)",
                  Q(qb, k));
    if ((size_t)n > loads->nkid)
      return fail(c, k->mark, "'%s': the case has %zu load%s", Q(qb, k),
                  loads->nkid, loads->nkid == 1 ? "" : "s");
    item = loads->kid[n - 1];
    val = map_find(item, load_names[lk]);
    if (!val)
      return fail(c, k->mark,
                  "'%s': loads[%ld] has no %s (a sweep varies what the case "
                  "writes)",
                  Q(qb, k), n, load_names[lk]);
    {
      const char *rest = key + strlen(load_names[lk]);
      const int pair = lk == 0 || lk == 2;
      if (pair && (strcmp(rest, "[0]") == 0 || strcmp(rest, "[1]") == 0))
        t->comp = rest[1] - '0';
      else if (pair || *rest)
        return fail(c, k->mark,
                    "'%s': %s %s", Q(qb, k), load_names[lk],
                    pair ? "is a pair: vary [0] or [1]" : "takes no index");
    }
    t->what = T_LOAD;
    t->load = (int)n - 1;
    t->lkey = lk;
    return 0;
  }
  for (int si = 0; si < NSECT; ++si) {
    const size_t l = strlen(sections[si].name);
    if (strncmp(p, sections[si].name, l) != 0 || p[l] != '.')
      continue;
    for (int ki = 0; sections[si].keys[ki].name; ++ki)
      if (strcmp(p + l + 1, sections[si].keys[ki].name) == 0) {
        const keydef *kd = &sections[si].keys[ki];
        if (kd->kind == K_LIST)
          return fail(c, k->mark,
                      "'%s' is a list, not a scalar key (a sweep varies "
                      "numbers and words)",
                      Q(qb, k));
        if (kd->off == offsetof(fz_case, drive.kind))
          return fail(c, k->mark,
                      "'%s' cannot be varied: it changes what the summary's "
                      "columns are (make a case of each kind)",
                      Q(qb, k));
        t->what = T_SECTION;
        t->si = si;
        t->kd = kd;
        return 0;
      }
  }
  {
    char buf[NSECT * NKEYMAX][48];
    const char *words[NSECT * NKEYMAX + 2];
    const char *hint = suggest(k, path_words(buf, words));
    if (hint)
      return fail(c, k->mark,
                  "unknown key '%s' to vary (did you mean '%s'?)", Q(qb, k),
                  hint);
  }
  return fail(c, k->mark,
              "unknown key '%s' to vary (a dotted path such as material.E, "
              "hinge.params.tmin, section.depth or loads[1].moment)",
              Q(qb, k));
}

/* Check one value of an axis as its key would take it, on a scratch copy
 * of the case. */
static int check_value(ctx *c, const target *t, const fz_sweep_axis *ax,
                       const char *text, int plain, fz_mark m,
                       const fz_case *base) {
  node tmp;
  char what[128];
  fz_case scratch;
  double x;
  memset(&tmp, 0, sizeof tmp);
  tmp.type = N_SCALAR;
  tmp.plain = plain;
  tmp.mark = m;
  tmp.s = (char *)text;
  tmp.len = strlen(text);
  snprintf(what, sizeof what, "%s (varied)", ax->path);
  switch (t->what) {
  case T_SECTION:
    scratch = *base;
    return apply_value(c, t->kd, &tmp, what, &scratch);
  case T_LOAD:
    if (t->lkey == 3) {
      if (find_word(&tmp, frame_words) < 0)
        return fail(c, m, "%s must be fixed or body (got '%s')", what, text);
      return 0;
    }
    return get_number(c, &tmp, what, &x, 0);
  default:
    return get_number(c, &tmp, what, &x, 0);
  }
}

static uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/* A number as the sweep writes it: %.15g, or an integer for an integer
 * key; the variant then uses exactly the number the summary shows. */
static size_t number_text(double x, int integer, char *text) {
  if (integer)
    return (size_t)snprintf(text, 48, "%lld", (long long)llround(x));
  return fz_format_g15(x, text);
}

/* The index of axis @p k's value in variant @p v (grid, zip, values), or
 * the uniform sample in [0, 1) (random, through *u; index SIZE_MAX). */
static size_t axis_index(const fz_sweep *sw, size_t v, int k, double *u) {
  const fz_sweep_axis *ax = &sw->axis[k];
  *u = 0.0;
  if (sw->mode == FZ_SWEEP_ZIP)
    return v;
  if (sw->mode == FZ_SWEEP_GRID) {
    size_t stride = 1;
    for (int j = sw->naxes - 1; j > k; --j)
      stride *= sw->axis[j].count;
    return (v / stride) % ax->count;
  }
  /* Random: a counter-based generator, so that any variant is made alone
   * (threads, shards, resume) and the same on every machine. */
  *u = (double)(mix64(mix64(sw->seed) ^ mix64((uint64_t)v * FZ_SWEEP_MAX_AXES +
                                              (uint64_t)k + 1)) >>
                11) *
       0x1p-53;
  if (ax->kind == FZ_AXIS_VALUES) {
    size_t i = (size_t)(*u * (double)ax->count);
    return i < ax->count ? i : ax->count - 1;
  }
  return SIZE_MAX;
}

/* The point of a range at fraction @p f of the way (geometric for a log
 * range); @p last: the end itself, exactly. */
static double range_at(const fz_sweep_axis *ax, double f, int last) {
  if (last)
    return ax->to;
  return ax->kind == FZ_AXIS_LOG ? ax->from * pow(ax->to / ax->from, f)
                                 : ax->from + (ax->to - ax->from) * f;
}

static size_t axis_value(const fz_sweep *sw, size_t v, int k, char text[48],
                         double *num, int *plain) {
  const fz_sweep_axis *ax = &sw->axis[k];
  double u, x;
  const size_t i = axis_index(sw, v, k, &u);
  *plain = 1;
  if (ax->kind == FZ_AXIS_VALUES) {
    int r;
    snprintf(text, 48, "%s", ax->values[i]);
    *plain = ax->plain[i];
    x = ax->numeric ? c_strtod(ax->values[i], &r) : NAN;
    if (num)
      *num = x;
    return strlen(text);
  }
  x = i == SIZE_MAX ? range_at(ax, u, 0) /* random in the range */
                    : range_at(ax, (double)i / (double)(ax->count - 1),
                               i + 1 == ax->count);
  {
    const size_t n = number_text(x, ax->integer, text);
    int r;
    if (num)
      *num = c_strtod(text, &r);
    return n;
  }
}

size_t fz_sweep_value(const fz_sweep *sw, size_t v, int k, char text[48],
                      double *num) {
  int plain;
  if (!sw || k < 0 || k >= sw->naxes || v >= sw->nvariants) {
    text[0] = '\0';
    if (num)
      *num = NAN;
    return 0;
  }
  return axis_value(sw, v, k, text, num, &plain);
}

/* One axis: {from, to, steps, scale} or {values: [...]}. */
static int load_axis(ctx *c, const node *k, const node *v, int mode,
                     const fz_case *base, const target *t, fz_sweep_axis *ax) {
  const node *from = NULL, *to = NULL, *steps = NULL, *scale = NULL,
             *values = NULL;
  char what[160], qb[QBUF];
  seen sn;
  memset(&sn, 0, sizeof sn);
  snprintf(ax->path, sizeof ax->path, "%s", k->s);
  ax->mark = k->mark;
  ax->integer = t->what == T_SECTION && t->kd->kind == K_INT;
  if (strlen(k->s) >= sizeof ax->path)
    return fail(c, k->mark, "path '%s' is too long", Q(qb, k));
  if (v->type != N_MAP)
    return fail(c, v->mark,
                "vary.%s must be a mapping such as {from: 1, to: 3, steps: "
                "11} or {values: [1, 2, 5]}, not %s",
                ax->path, type_name(v));
  snprintf(what, sizeof what, "in vary.%s", ax->path);
  for (size_t i = 0; i + 1 < v->nkid; i += 2) {
    const int j = map_key(c, v->kid[i], axis_names, what, &sn);
    if (j < 0)
      return -1;
    *(j == 0   ? &from
      : j == 1 ? &to
      : j == 2 ? &steps
      : j == 3 ? &scale
               : &values) = v->kid[i + 1];
  }
  if (values) {
    if (from || to || steps || scale)
      return fail(c, (from ? from : to ? to : steps ? steps : scale)->mark,
                  "vary.%s: give values or a range (from, to, steps), not "
                  "both",
                  ax->path);
    if (values->type != N_SEQ || values->nkid == 0)
      return fail(c, values->mark,
                  "vary.%s.values must be a non-empty sequence such as [1, "
                  "2, 5]",
                  ax->path);
    if (values->nkid > FZ_SWEEP_MAX_STEPS)
      return fail(c, values->mark, "vary.%s.values: more than %d values",
                  ax->path, FZ_SWEEP_MAX_STEPS);
    ax->kind = FZ_AXIS_VALUES;
    ax->count = values->nkid;
    ax->values = calloc(ax->count, sizeof *ax->values);
    ax->plain = calloc(ax->count, 1);
    if (!ax->values || !ax->plain)
      return fail(c, values->mark, "out of memory");
    ax->numeric = 1;
    for (size_t i = 0; i < ax->count; ++i) {
      const node *it = values->kid[i];
      int is_int;
      if (it->type != N_SCALAR || it->len == 0 || it->len > VALUE_MAX ||
          memchr(it->s, '\0', it->len) || has_control(it))
        return fail(c, it->mark,
                    "vary.%s.values: each value must be a number or a word "
                    "of at most %d characters",
                    ax->path, VALUE_MAX);
      if (!(ax->values[i] = strdup(it->s)))
        return fail(c, it->mark, "out of memory");
      ax->plain[i] = (unsigned char)it->plain;
      if (check_value(c, t, ax, it->s, it->plain, it->mark, base) < 0)
        return -1;
      if (!it->plain || !number_syntax(it->s, &is_int))
        ax->numeric = 0;
      /* (zip lists may repeat a value; a grid's would solve it twice) */
      for (size_t j = 0; mode == FZ_SWEEP_GRID && j < i; ++j)
        if (strcmp(ax->values[j], ax->values[i]) == 0)
          return fail(c, it->mark, "vary.%s.values: '%s' is listed twice",
                      ax->path, Q(qb, it));
    }
    return 0;
  }
  if (!from || !to)
    return fail(c, v->mark,
                "vary.%s needs from and to (and steps), or values", ax->path);
  snprintf(what, sizeof what, "vary.%s.from", ax->path);
  if (get_number(c, from, what, &ax->from, 0) < 0)
    return -1;
  snprintf(what, sizeof what, "vary.%s.to", ax->path);
  if (get_number(c, to, what, &ax->to, 0) < 0)
    return -1;
  ax->numeric = 1;
  ax->kind = FZ_AXIS_LINEAR;
  if (scale) {
    const keydef sk = {"scale", K_ENUM, 0, R_NONE, 0, 0, "scale", scale_words};
    int w;
    if (scale->type != N_SCALAR)
      return fail(c, scale->mark, "vary.%s.scale must be linear or log",
                  ax->path);
    if ((w = find_word(scale, scale_words)) < 0)
      return unknown_word(c, scale, &sk);
    ax->kind = w == 1 ? FZ_AXIS_LOG : FZ_AXIS_LINEAR;
  }
  if (ax->kind == FZ_AXIS_LOG && !(ax->from * ax->to > 0.0))
    return fail(c, (scale ? scale : from)->mark,
                "vary.%s: a log range must not reach or cross 0 (from %g to "
                "%g)",
                ax->path, ax->from, ax->to);
  if (mode == FZ_SWEEP_RANDOM) {
    if (steps)
      return fail(c, steps->mark,
                  "vary.%s.steps has no meaning in random mode (samples: "
                  "gives the number of variants)",
                  ax->path);
  } else {
    int n = 0;
    if (!steps)
      return fail(c, v->mark, "vary.%s needs steps (the values from..to)",
                  ax->path);
    snprintf(what, sizeof what, "vary.%s.steps", ax->path);
    if (get_int(c, steps, what, &n) < 0)
      return -1;
    if (n < 2 || n > FZ_SWEEP_MAX_STEPS)
      return fail(c, steps->mark,
                  "%s must be between 2 and %d (got %d; one value needs no "
                  "sweep)",
                  what, FZ_SWEEP_MAX_STEPS, n);
    ax->count = (size_t)n;
  }
  /* Each value the axis will take (random: its two bounds), checked as
   * its key would check it; integer keys get integers. */
  {
    const size_t nv = ax->count ? ax->count : 2;
    for (size_t i = 0; i < nv; ++i) {
      const double raw =
          range_at(ax, (double)i / (double)(nv - 1), i + 1 == nv);
      char text[48];
      if (ax->integer && mode != FZ_SWEEP_RANDOM &&
          fabs(raw - nearbyint(raw)) > 1e-9 * fmax(1.0, fabs(raw)))
        return fail(c, (steps ? steps : k)->mark,
                    "vary.%s: %s takes integers, but from %g to %g in %zu "
                    "steps gives %.6g",
                    ax->path, ax->path, ax->from, ax->to, nv, raw);
      number_text(raw, ax->integer, text);
      /* (an end's error at that end; a value between them at the key) */
      if (check_value(c, t, ax, text, 1,
                      i == 0        ? from->mark
                      : i + 1 == nv ? to->mark
                                    : k->mark,
                      base) < 0)
        return -1;
    }
  }
  return 0;
}

/* A case's sweep: {mode, samples, seed, vary}. */
static int load_sweep(ctx *c, const node *v, const node *casenode,
                      const fz_case *base, fz_sweep *sw,
                      target targets[FZ_SWEEP_MAX_AXES]) {
  const node *mode = NULL, *samples = NULL, *seed = NULL, *vary = NULL;
  seen sn;
  memset(&sn, 0, sizeof sn);
  sw->mark = v->mark;
  sw->seed = 1;
  if (v->type != N_MAP)
    return fail(c, v->mark,
                "sweep must be a mapping such as {vary: {hinge.params.tmin: "
                "{from: 0.5, to: 3, steps: 11}}}, not %s",
                type_name(v));
  for (size_t i = 0; i + 1 < v->nkid; i += 2) {
    const int j = map_key(c, v->kid[i], sweep_names, "in sweep", &sn);
    if (j < 0)
      return -1;
    *(j == 0 ? &mode : j == 1 ? &samples : j == 2 ? &seed : &vary) =
        v->kid[i + 1];
  }
  if (mode) {
    const keydef mk = {"mode", K_ENUM, 0, R_NONE, 0, 0, "sweep mode",
                       mode_words};
    if (mode->type != N_SCALAR)
      return fail(c, mode->mark, "sweep.mode must be grid, zip or random");
    if ((sw->mode = find_word(mode, mode_words)) < 0)
      return unknown_word(c, mode, &mk);
  }
  if (sw->mode != FZ_SWEEP_RANDOM && (samples || seed))
    return fail(c, (samples ? samples : seed)->mark,
                "sweep.%s is for mode: random only", samples ? "samples"
                                                             : "seed");
  if (sw->mode == FZ_SWEEP_RANDOM) {
    double x;
    if (!samples)
      return fail(c, v->mark, "sweep in random mode needs samples (the "
                              "number of variants)");
    if (get_number(c, samples, "sweep.samples", &x, 1) < 0)
      return -1;
    if (!(x >= 1 && x <= (double)FZ_SWEEP_MAX_VARIANTS))
      return fail(c, samples->mark,
                  "sweep.samples must be between 1 and %lu (got %g)",
                  FZ_SWEEP_MAX_VARIANTS, x);
    sw->samples = (size_t)x;
    if (seed) {
      if (get_number(c, seed, "sweep.seed", &x, 1) < 0)
        return -1;
      if (!(x >= 0 && x <= 9007199254740992.0))
        return fail(c, seed->mark, "sweep.seed must be between 0 and 2^53");
      sw->seed = (unsigned long long)x;
    }
  }
  if (!vary)
    return fail(c, v->mark, "sweep is missing required key 'vary'");
  if (vary->type != N_MAP || vary->nkid == 0)
    return fail(c, vary->mark,
                "sweep.vary must be a non-empty mapping of dotted paths, "
                "such as {material.E: {values: [70000, 200000]}}");
  if (vary->nkid / 2 > FZ_SWEEP_MAX_AXES)
    return fail(c, vary->kid[2 * FZ_SWEEP_MAX_AXES]->mark,
                "sweep.vary: at most %d keys", FZ_SWEEP_MAX_AXES);
  for (size_t i = 0; i + 1 < vary->nkid; i += 2) {
    const node *k = vary->kid[i];
    fz_sweep_axis *ax = &sw->axis[sw->naxes];
    if (sweep_target(c, k, casenode, &targets[sw->naxes]) < 0)
      return -1;
    for (int j = 0; j < sw->naxes; ++j)
      if (strcmp(sw->axis[j].path, k->s) == 0)
        return fail(c, k->mark, "duplicate key '%s' in sweep.vary (first at "
                                "%u:%u)",
                    sw->axis[j].path, sw->axis[j].mark.line,
                    sw->axis[j].mark.col);
    ++sw->naxes; /* (freed with the scenario from here on) */
    if (load_axis(c, k, vary->kid[i + 1], sw->mode, base,
                  &targets[sw->naxes - 1], ax) < 0)
      return -1;
  }
  if (sw->mode == FZ_SWEEP_ZIP) {
    for (int j = 1; j < sw->naxes; ++j)
      if (sw->axis[j].count != sw->axis[0].count)
        return fail(c, sw->axis[j].mark,
                    "sweep in zip mode: vary.%s has %zu values but vary.%s "
                    "has %zu (zip takes lists of one length in lockstep; "
                    "grid combines them)",
                    sw->axis[j].path, sw->axis[j].count, sw->axis[0].path,
                    sw->axis[0].count);
    sw->nvariants = sw->axis[0].count;
  } else if (sw->mode == FZ_SWEEP_GRID) {
    double n = 1.0;
    for (int j = 0; j < sw->naxes; ++j)
      n *= (double)sw->axis[j].count;
    if (n > (double)FZ_SWEEP_MAX_VARIANTS)
      return fail(c, vary->mark,
                  "sweep: the grid has %.3g variants; at most %lu", n,
                  FZ_SWEEP_MAX_VARIANTS);
    sw->nvariants = (size_t)n;
  } else {
    sw->nvariants = sw->samples;
  }
  return 0;
}

/* A deep copy of a case's mapping, without its sweep (which may be long). */
static node *tree_clone(const node *n, int top) {
  node *k = calloc(1, sizeof *k);
  if (!k)
    return NULL;
  k->type = n->type;
  k->plain = n->plain;
  k->mark = n->mark;
  k->len = n->len;
  if (n->s && !(k->s = malloc(n->len + 1))) {
    free(k);
    return NULL;
  }
  if (n->s)
    memcpy(k->s, n->s, n->len + 1);
  if (n->nkid) {
    if (!(k->kid = calloc(n->nkid, sizeof *k->kid))) {
      node_free(k);
      return NULL;
    }
    k->cap = n->nkid;
  }
  for (size_t i = 0; i < n->nkid; ++i) {
    if (top && n->type == N_MAP && i % 2 == 0 &&
        scalar_is(n->kid[i], "sweep")) {
      ++i;
      continue;
    }
    if (!(k->kid[k->nkid] = tree_clone(n->kid[i], 0))) {
      node_free(k);
      return NULL;
    }
    ++k->nkid;
  }
  return k;
}

static node *scalar_new(const char *text, int plain, fz_mark m) {
  node *n = calloc(1, sizeof *n);
  if (!n || !(n->s = strdup(text))) {
    free(n);
    return NULL;
  }
  n->type = N_SCALAR;
  n->plain = plain;
  n->mark = m;
  n->len = strlen(text);
  return n;
}

static int kid_push(node *p, node *k) {
  if (p->nkid == p->cap) {
    const size_t cap = p->cap ? 2 * p->cap : 4;
    node **kk = realloc(p->kid, cap * sizeof *kk);
    if (!kk)
      return -1;
    p->kid = kk;
    p->cap = cap;
  }
  p->kid[p->nkid++] = k;
  return 0;
}

/* Set @p key of mapping @p map to @p val (taking it), the key marked at
 * @p m; returns the value in place, NULL when out of memory. */
static node *map_put(node *map, const char *key, node *val, fz_mark m) {
  node *kn;
  if (!val)
    return NULL;
  for (size_t i = 0; i + 1 < map->nkid; i += 2)
    if (scalar_is(map->kid[i], key)) {
      node_free(map->kid[i + 1]);
      map->kid[i + 1] = val;
      map->kid[i]->mark = m;
      return val;
    }
  if (!(kn = scalar_new(key, 1, m)) || kid_push(map, kn) < 0) {
    node_free(kn);
    node_free(val);
    return NULL;
  }
  if (kid_push(map, val) < 0) {
    node_free(val);
    return NULL;
  }
  return val;
}

/* A mapping under @p key of @p map, made when missing or null. */
static node *map_child(node *map, const char *key, fz_mark m) {
  node *v = (node *)map_find(map, key);
  if (v && v->type == N_MAP)
    return v;
  if (v && !is_null(v))
    return v; /* not a mapping: load_case says so */
  if (!(v = calloc(1, sizeof *v)))
    return NULL;
  v->type = N_MAP;
  v->mark = m;
  return map_put(map, key, v, m);
}

/* Write one axis's value into the case's tree. */
static int set_axis(node *casemap, const target *t, const fz_sweep_axis *ax,
                    const char *text, int plain) {
  node *sect, *val = scalar_new(text, plain, ax->mark);
  if (!val)
    return -1;
  switch (t->what) {
  case T_SECTION:
    sect = map_child(casemap, sections[t->si].name, ax->mark);
    if (!sect || sect->type != N_MAP) {
      node_free(val);
      return sect ? 0 : -1;
    }
    return map_put(sect, t->kd->name, val, ax->mark) ? 0 : -1;
  case T_PARAM: {
    node *hinge = (node *)map_find(casemap, "hinge"), *params;
    if (!hinge || hinge->type != N_MAP ||
        !(params = map_child(hinge, "params", ax->mark)) ||
        params->type != N_MAP) {
      node_free(val);
      return hinge ? -1 : 0;
    }
    return map_put(params, t->name, val, ax->mark) ? 0 : -1;
  }
  default: {
    node *loads = (node *)map_find(casemap, "loads"), *item, *pair;
    item = loads->kid[t->load];
    if (t->comp < 0)
      return map_put(item, load_names[t->lkey], val, ax->mark) ? 0 : -1;
    pair = (node *)map_find(item, load_names[t->lkey]);
    node_free(pair->kid[t->comp]);
    pair->kid[t->comp] = val;
    return 0;
  }
  }
}

int fz_scenario_variant(const fz_scenario *s, int ci, size_t v, fz_case *out,
                        fz_error *err) {
  const scenario_priv *p = s ? s->priv : NULL;
  const fz_sweep *sw;
  node *tree;
  ctx c;
  int rc = 0;
  if (!p || ci < 0 || ci >= s->ncases || !p->sweeps[ci].naxes ||
      v >= p->sweeps[ci].nvariants) {
    fz_error_set(err, -1, "%s: no such variant", s ? s->file : "(null)");
    return -1;
  }
  sw = &p->sweeps[ci];
  memset(&c, 0, sizeof c);
  c.file = s->file;
  c.err = err;
  memcpy(c.dmarks, p->dmarks, sizeof c.dmarks);
  if (!(tree = tree_clone(p->case_node[ci], 1))) {
    fz_error_set(err, -1, "%s: out of memory", s->file);
    return -1;
  }
  for (int k = 0; k < sw->naxes && rc == 0; ++k) {
    char text[48];
    int plain;
    axis_value(sw, v, k, text, NULL, &plain);
    rc = set_axis(tree, &p->targets[ci][k], &sw->axis[k], text, plain);
  }
  if (rc < 0)
    fz_error_set(err, -1, "%s: out of memory", s->file);
  else
    rc = load_case(&c, tree, &p->tmpl, out);
  /* (the report shows a study's summary, not its variants' shapes) */
  if (rc == 0 && out->output.shape_for_report) {
    out->output.quantities &= ~(unsigned)FZ_Q_SHAPE;
    out->output.shape_for_report = 0;
  }
  node_free(tree);
  if (rc == 0) {
    out->sweep = sw;
    out->variant = (long)v;
  }
  return rc;
}

static void priv_free(scenario_priv *p) {
  if (!p)
    return;
  for (int i = 0; p->sweeps && i < p->ncases; ++i)
    for (int k = 0; k < p->sweeps[i].naxes; ++k) {
      fz_sweep_axis *ax = &p->sweeps[i].axis[k];
      for (size_t j = 0; ax->values && j < ax->count; ++j)
        free(ax->values[j]);
      free(ax->values);
      free(ax->plain);
    }
  free(p->sweeps);
  free(p->targets);
  free(p->case_node);
  node_free(p->root);
  free(p);
}

static int ascii_casecmp(const char *a, const char *b) {
  for (;; ++a, ++b) {
    int x = (unsigned char)*a, y = (unsigned char)*b;
    if (x >= 'A' && x <= 'Z')
      x += 'a' - 'A';
    if (y >= 'A' && y <= 'Z')
      y += 'a' - 'A';
    if (x != y || !x)
      return x - y;
  }
}

static int load_defaults(ctx *c, const node *v, fz_case *tmpl) {
  char qb[QBUF];
  seen sn;
  int errors = 0;
  if (is_null(v))
    return 0;
  if (v->type != N_MAP)
    return fail(c, v->mark, "defaults must be a mapping, not %s", type_name(v));
  memset(&sn, 0, sizeof sn);
  for (size_t i = 0; i + 1 < v->nkid; i += 2) {
    const node *k = v->kid[i];
    if ((k->type == N_SCALAR &&
         (scalar_is(k, "name") || scalar_is(k, "hinge") ||
          scalar_is(k, "description")) &&
         fail(c, k->mark, "'%s' is only allowed in a case, not in defaults",
              Q(qb, k)) < 0) ||
        map_key(c, k, defaults_names, "in defaults", &sn) < 0 ||
        (scalar_is(k, "loads") ? load_loads(c, v->kid[i + 1], tmpl)
                               : apply_section(c, section_index(k),
                                               v->kid[i + 1], tmpl,
                                               c->dmarks[section_index(k)])) <
            0) {
      if (!go_on(c))
        return -1;
      ++errors;
    }
  }
  return errors ? -1 : 0;
}

static int load_scenario(ctx *c, const node *root, fz_scenario *s) {
  const node *ver = NULL, *defs = NULL, *cases = NULL;
  fz_case tmpl;
  seen sn;
  int version = 0, bad = 0;

  /* The version first: a file for another schema gets that message, not
   * a complaint about keys this version does not know. */
  for (size_t i = 0; i + 1 < root->nkid; i += 2)
    if (scalar_is(root->kid[i], "flexzoo")) {
      ver = root->kid[i + 1];
      break;
    }
  if (!ver)
    return fail(c, root->mark,
                "missing required key 'flexzoo' (the schema version: "
                "flexzoo: 1)");
  if (get_int(c, ver, "schema version 'flexzoo'", &version) < 0)
    return -1;
  if (version != 1)
    return fail(c, ver->mark,
                "unsupported schema version %d (this flexzoo reads version 1)",
                version);

  memset(&sn, 0, sizeof sn);
  for (size_t i = 0; i + 1 < root->nkid; i += 2) {
    int k = map_key(c, root->kid[i], top_names, "at top level", &sn);
    if (k < 0)
      return -1;
    if (k == 1)
      defs = root->kid[i + 1];
    else if (k == 2)
      cases = root->kid[i + 1];
  }
  if (!cases)
    return fail(c, root->mark, "missing required key 'cases'");

  fz_case_defaults(&tmpl);
  if (defs && load_defaults(c, defs, &tmpl) < 0) {
    if (!go_on(c))
      return -1;
    ++bad; /* (check: the cases too) */
  }

  if (cases->type != N_SEQ && !is_null(cases))
    return fail(c, cases->mark, "cases must be a sequence, not %s",
                type_name(cases));
  if (is_null(cases) || cases->nkid == 0)
    return fail(c, cases->mark, "cases must be a non-empty sequence");
  if (cases->nkid > FZ_SC_MAX_CASES)
    return fail(c, cases->kid[FZ_SC_MAX_CASES]->mark,
                "too many cases (at most %d)", FZ_SC_MAX_CASES);
  s->cases = calloc(cases->nkid, sizeof *s->cases);
  if (!s->cases)
    return fail(c, cases->mark, "out of memory");
  {
    scenario_priv *p = calloc(1, sizeof *p);
    if (!p)
      return fail(c, cases->mark, "out of memory");
    s->priv = p;
    p->tmpl = tmpl;
    memcpy(p->dmarks, c->dmarks, sizeof p->dmarks);
    p->ncases = (int)cases->nkid;
    p->case_node = calloc(cases->nkid, sizeof *p->case_node);
    p->sweeps = calloc(cases->nkid, sizeof *p->sweeps);
    p->targets = calloc(cases->nkid, sizeof *p->targets);
    if (!p->case_node || !p->sweeps || !p->targets)
      return fail(c, cases->mark, "out of memory");
  }
  for (size_t i = 0; i < cases->nkid; ++i) {
    fz_case *cs = &s->cases[i];
    scenario_priv *p = s->priv;
    const node *sweep;
    if (load_case(c, cases->kid[i], &tmpl, cs) < 0) {
      if (!go_on(c))
        return -1;
      ++bad; /* (check: the next case too) */
      s->ncases = (int)i + 1;
      continue;
    }
    p->case_node[i] = cases->kid[i];
    if ((sweep = map_find(cases->kid[i], "sweep"))) {
      if (load_sweep(c, sweep, cases->kid[i], cs, &p->sweeps[i],
                     p->targets[i]) < 0) {
        if (!go_on(c))
          return -1;
        ++bad;
        s->ncases = (int)i + 1;
        continue;
      }
      cs->sweep = &p->sweeps[i];
    }
    for (size_t j = 0; j < i; ++j) {
      const fz_case *o = &s->cases[j];
      int dup = 0;
      if (!o->name[0]) /* (a case that failed before its name) */
        continue;
      if (strcmp(o->name, cs->name) == 0)
        dup = fail(c, cs->mark, "duplicate case name '%s' (first at %u:%u)",
                   cs->name, o->mark.line, o->mark.col);
      else if (ascii_casecmp(o->name, cs->name) == 0)
        dup = fail(c, cs->mark,
                   "case name '%s' differs from '%s' (at %u:%u) only in "
                   "letter case: their output files would collide",
                   cs->name, o->name, o->mark.line, o->mark.col);
      if (dup < 0) {
        if (!go_on(c))
          return -1;
        ++bad;
        break;
      }
    }
    s->ncases = (int)i + 1;
  }
  return bad ? -1 : 0;
}

/* ------------------------------------------------------------ public --- */

void fz_case_defaults(fz_case *c) {
  if (!c)
    return;
  memset(c, 0, sizeof *c);
  c->material.E = 20000.0;
  c->material.nu = 0.45;
  c->material.density = 1.2e-9;
  c->depth = 1.0;
  /* The real, one-piece part (DESIGN.md 6.5); the paper's beam model is
   * model: {notch: beam, junctions: rigid, section: plane_stress}. */
  c->model.notch = FZ_NOTCH_ELASTICITY;
  c->model.junctions = FZ_JUNCTIONS_ELASTIC;
  c->model.section = FZ_SECTION_AUTO;
  c->disc.control_points = 6;
  c->disc.degree = 3;
  c->disc.quadrature = 4;
  c->disc.knots = FZ_KNOTS_UNIFORM;
  c->drive.from_deg = 0.0;
  c->drive.to_deg = 90.0;
  c->drive.duration = 10.0;
  c->drive.profile = FZ_PROFILE_RAMP;
  c->solver.kind = FZ_SOLVER_STATIC;
  c->solver.tolerance = 1e-10;
  c->solver.max_iterations = 25;
  c->solver.max_step_deg = 5.0;
  c->solver.time_step = 0.0;
  c->solver.rho_inf = 0.8;
  c->body2.width = 100.0;
  c->body2.height = 100.0;
  c->body2.mass = -1.0;
  c->body2.inertia = -1.0;
  c->output.every_deg = 1.0;
  c->output.quantities = fz_quantities_default();
  c->output.formats = FZ_FMT_CSV;
  c->output.plots = 3; /* SVG and PNG (enum fz_plot_format) */
  c->output.shape_points = 41;
  c->output.shape_every_deg = 15.0;
  c->material.safety_factor = 1.0;
  c->variant = -1;
}

void fz_scenario_free(fz_scenario *s) {
  if (!s)
    return;
  free(s->file);
  free(s->cases);
  priv_free(s->priv);
  free(s);
}

/* Parse @p text; with @p list, every error goes there too (at most @p max,
 * their number in *@p nlist) and the parser goes on after each. */
static fz_scenario *parse_list(const char *name, const char *text, size_t len,
                               fz_error *err, fz_error *list, int max,
                               int *nlist) {
  ctx c;
  node *root = NULL;
  fz_scenario *s = NULL;
  fz_mark start = {1, 1};
  fz_error local = {0};

  /* All of it: dmarks (where defaults set a key) is read for every case. */
  memset(&c, 0, sizeof c);
  c.file = name ? name : "<input>";
  c.err = err ? err : &local;
  c.list = list;
  c.maxlist = list ? max : 0;
  c.text = text ? text : "";
  c.len = text ? len : 0;
  c.nnodes = 0;
  if (err) {
    err->status = 0;
    err->msg[0] = '\0';
  }
  if (build_tree(&c, &root) < 0)
    goto fail;
  if (!root || is_null(root)) {
    fail(&c, start, "empty scenario");
    goto fail;
  }
  if (root->type != N_MAP) {
    fail(&c, root->mark,
         "a scenario must be a mapping with keys 'flexzoo' and 'cases', not "
         "%s",
         type_name(root));
    goto fail;
  }
  s = calloc(1, sizeof *s);
  if (!s || !(s->file = malloc(strlen(c.file) + 1))) {
    fail(&c, start, "out of memory");
    goto fail;
  }
  strcpy(s->file, c.file);
  if (load_scenario(&c, root, s) < 0)
    goto fail;
  /* The tree stays for the variants when a case has a sweep. */
  for (int i = 0; i < s->ncases; ++i)
    if (s->cases[i].sweep) {
      ((scenario_priv *)s->priv)->root = root;
      return s;
    }
  node_free(root);
  return s;

fail:
  node_free(root);
  fz_scenario_free(s);
  if (nlist)
    *nlist = c.nlist;
  if (list && c.nlist > 0 && err)
    *err = list[0]; /* the first, as without a list */
  return NULL;
}

fz_scenario *fz_scenario_parse(const char *name, const char *text, size_t len,
                               fz_error *err) {
  return parse_list(name, text, len, err, NULL, 0, NULL);
}

static fz_scenario *load_list(const char *path, fz_error *err,
                              fz_error *list, int max, int *nlist) {
  FILE *f;
  char *buf = NULL;
  size_t len = 0, cap = 0;
  fz_scenario *s;

  if (!path) {
    fz_error_set(err, -1, "(null): cannot open: no file name");
    return NULL;
  }
  f = fopen(path, "rb");
  if (!f) {
    fz_error_set(err, -1, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  /* Read at most one byte past the limit: enough to know it is exceeded,
   * also for pipes and files whose size changes while we read. */
  for (;;) {
    size_t got;
    if (len == cap) {
      size_t ncap = cap ? 2 * cap : 65536;
      char *nb;
      if (ncap > (size_t)FZ_SC_MAX_FILE + 1)
        ncap = (size_t)FZ_SC_MAX_FILE + 1;
      nb = realloc(buf, ncap);
      if (!nb) {
        fz_error_set(err, -1, "%s: out of memory", path);
        goto fail;
      }
      buf = nb;
      cap = ncap;
    }
    got = fread(buf + len, 1, cap - len, f);
    len += got;
    if (len > FZ_SC_MAX_FILE) {
      fz_error_set(err, -1, "%s: file is larger than %u MiB", path,
                   FZ_SC_MAX_FILE >> 20);
      goto fail;
    }
    if (got == 0) {
      if (ferror(f)) {
        fz_error_set(err, -1, "%s: cannot read: %s", path, strerror(errno));
        goto fail;
      }
      break;
    }
  }
  fclose(f);
  s = parse_list(path, buf ? buf : "", len, err, list, max, nlist);
  free(buf);
  return s;

fail:
  fclose(f);
  free(buf);
  return NULL;
}

fz_scenario *fz_scenario_load(const char *path, fz_error *err) {
  return load_list(path, err, NULL, 0, NULL);
}

int fz_scenario_errors(const char *path, fz_error *errs, int max) {
  fz_error err = {0};
  int n = 0;
  fz_scenario *s;
  if (max < 1)
    return -1;
  s = load_list(path, &err, errs, max, &n);
  if (s) {
    fz_scenario_free(s);
    return 0;
  }
  if (n == 0) { /* not the text: the file itself (cannot open, too large) */
    errs[0] = err;
    n = 1;
  }
  return n;
}

int fz_scenario_parse_errors(const char *name, const char *text, size_t len,
                             fz_error *errs, int max) {
  fz_error err = {0};
  int n = 0;
  fz_scenario *s;
  if (max < 1)
    return -1;
  s = parse_list(name, text, len, &err, errs, max, &n);
  if (s) {
    fz_scenario_free(s);
    return 0;
  }
  if (n == 0) {
    errs[0] = err;
    n = 1;
  }
  return n;
}
