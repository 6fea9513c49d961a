/* The builder a plugin drives, and the assembled model. The plugin only
 * records what it wants (splines, clamps, joins, reference points); the
 * engine turns that into beams, DOF offsets and constraint rows once the
 * build callback has returned, because knots depend on where the joins are. */
#include <config.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "kkt.h"
#include "model_internal.h"
#include "strip2d.h"
#include "util/error_util.h"

#define MAX_SPLINES 16
/* Largest axial-over-bending stiffness ratio 12 (L/t)^2 accepted. */
#define SLENDER_MAX 5e10
#define MAX_ITEMS 64
/* Most intermediate bodies a plugin may add. */
#define MAX_BODIES 16

typedef struct clamp_rec {
  int spline, end, body;
  double edge[2];
  int has_face;   /* set_clamp_face: the body's surface there, */
  double face[2]; /* not along edge (an oblique root) */
} clamp_rec;

/* A declared feature of a spline's thickness law (add_breakpoint). */
typedef struct feature_rec {
  int spline, kind;
  double at;
} feature_rec;

typedef struct join_rec {
  int s1, s2, rigid;
  double at1, at2;
} join_rec;

struct fz_builder {
  int nsplines;
  fz_spline_spec specs[MAX_SPLINES];
  char labels[MAX_SPLINES][16];
  int nclamps;
  clamp_rec clamps[MAX_ITEMS];
  int njoins;
  join_rec joins[MAX_ITEMS];
  int have_ref, have_pivot;
  double ref[2], origin[2], pivot[2];
  int nfeatures;
  feature_rec features[MAX_ITEMS];
  double depth_factor[MAX_SPLINES]; /* 0: not set (1) */
  fz_thickness_data_fn law[MAX_SPLINES];
  void *user[MAX_SPLINES]; /* the copies of set_thickness_law (owned until
                              the model takes them) */
  const void *user_raw[MAX_SPLINES]; /* size 0: the plugin's own pointer */
  double sweep[MAX_SPLINES];         /* rad, 0: straight */
  int nbodies;                       /* intermediate bodies */
  fz_model_body bodies[MAX_BODIES];
};

/* GSL's default error handler aborts the process. The library checks the
 * status of every GSL call instead, so the handler is off from the moment
 * the library is loaded, for the whole process (it is a process-wide
 * setting: turning it off and back on around each call would race between
 * threads). This file is part of every program that builds a model, so
 * the constructor is always linked in. */
#if defined(__GNUC__)
__attribute__((constructor))
#endif
static void
gsl_handler_off(void) {
  gsl_set_error_handler_off();
}

/* ---- builder functions handed to plugins ------------------------------ */

static int b_add_spline(fz_builder *b, const fz_spline_spec *spec,
                        fz_error *err) {
  if (!spec)
    return fz_error_set(err, -1, "add_spline: no spline given");
  if (b->nsplines >= MAX_SPLINES)
    return fz_error_set(err, -1, "add_spline: more than %d splines",
                        MAX_SPLINES);
  for (int k = 0; k < 2; ++k)
    if (!isfinite(spec->a[k]) || !isfinite(spec->b[k]))
      return fz_error_set(err, -1, "add_spline: non-finite end point");
  if (!spec->thickness &&
      !(isfinite(spec->thickness_const) && spec->thickness_const > 0.0))
    return fz_error_set(err, -1,
                        "add_spline: constant thickness %g mm must be positive",
                        spec->thickness_const);
  b->specs[b->nsplines] = *spec;
  snprintf(b->labels[b->nsplines], sizeof b->labels[0], "%s",
           spec->label ? spec->label : "");
  if (!spec->label)
    snprintf(b->labels[b->nsplines], sizeof b->labels[0], "#%d", b->nsplines);
  b->specs[b->nsplines].label = b->labels[b->nsplines];
  return b->nsplines++;
}

static int b_clamp(fz_builder *b, int spline, int end, int body,
                   const double edge[2], fz_error *err) {
  if (spline < 0 || spline >= b->nsplines)
    return fz_error_set(err, -1, "clamp: no spline %d", spline);
  if (end != FZ_START && end != FZ_END)
    return fz_error_set(err, -1, "clamp: end must be FZ_START or FZ_END");
  if (body < FZ_BODY_FIXED || body > FZ_BODY_DRIVEN + b->nbodies)
    return fz_error_set(err, -1,
                        "clamp: body must be FZ_BODY_FIXED, FZ_BODY_DRIVEN "
                        "or an id from add_body, not %d",
                        body);
  if (!edge || !(hypot(edge[0], edge[1]) > 0.0) || !isfinite(edge[0]) ||
      !isfinite(edge[1]))
    return fz_error_set(err, -1, "clamp: edge vector must be non-zero");
  if (b->nclamps >= MAX_ITEMS)
    return fz_error_set(err, -1, "clamp: too many clamps");
  for (int i = 0; i < b->nclamps; ++i)
    if (b->clamps[i].spline == spline && b->clamps[i].end == end)
      return fz_error_set(err, -1, "clamp: spline %s end %d clamped twice",
                          b->labels[spline], end);
  b->clamps[b->nclamps++] =
      (clamp_rec){spline, end, body, {edge[0], edge[1]}, 0, {0.0, 0.0}};
  return 0;
}

static int b_join(fz_builder *b, int s1, double at1, int s2, double at2,
                  int rigid, fz_error *err) {
  if (s1 < 0 || s1 >= b->nsplines || s2 < 0 || s2 >= b->nsplines || s1 == s2)
    return fz_error_set(err, -1, "join: needs two different existing splines");
  if (!(at1 >= 0.0 && at1 <= 1.0 && at2 >= 0.0 && at2 <= 1.0))
    return fz_error_set(err, -1, "join: positions must be fractions in [0, 1]");
  if (b->njoins >= MAX_ITEMS)
    return fz_error_set(err, -1, "join: too many joins");
  b->joins[b->njoins++] = (join_rec){s1, s2, rigid != 0, at1, at2};
  return 0;
}

static int b_set_reference_point(fz_builder *b, const double point[2],
                                 const double origin[2], fz_error *err) {
  if (!point || !origin || !isfinite(point[0]) || !isfinite(point[1]) ||
      !isfinite(origin[0]) || !isfinite(origin[1]))
    return fz_error_set(err, -1, "set_reference_point: non-finite point");
  memcpy(b->ref, point, sizeof b->ref);
  memcpy(b->origin, origin, sizeof b->origin);
  b->have_ref = 1;
  return 0;
}

static int b_set_pivot(fz_builder *b, const double point[2], fz_error *err) {
  if (!point || !isfinite(point[0]) || !isfinite(point[1]))
    return fz_error_set(err, -1, "set_pivot: non-finite point");
  memcpy(b->pivot, point, sizeof b->pivot);
  b->have_pivot = 1;
  return 0;
}

static int b_add_breakpoint(fz_builder *b, int spline, double at, int kind,
                            fz_error *err) {
  if (spline < 0 || spline >= b->nsplines)
    return fz_error_set(err, -1, "add_breakpoint: no spline %d", spline);
  if (!(at >= 0.0 && at <= 1.0))
    return fz_error_set(err, -1,
                        "add_breakpoint: spline %s: position %g is not a "
                        "fraction in [0, 1]",
                        b->labels[spline], at);
  if (kind < FZ_BREAK_THICKNESS || kind > FZ_BREAK_SINGULAR)
    return fz_error_set(err, -1,
                        "add_breakpoint: spline %s: unknown kind %d (one of "
                        "FZ_BREAK_THICKNESS, _SLOPE, _CURVATURE, _SINGULAR)",
                        b->labels[spline], kind);
  if (b->nfeatures >= MAX_ITEMS)
    return fz_error_set(err, -1, "add_breakpoint: more than %d breakpoints",
                        MAX_ITEMS);
  b->features[b->nfeatures++] = (feature_rec){spline, kind, at};
  return 0;
}

static int b_set_depth_factor(fz_builder *b, int spline, double factor,
                              fz_error *err) {
  if (spline < 0 || spline >= b->nsplines)
    return fz_error_set(err, -1, "set_depth_factor: no spline %d", spline);
  if (!(factor > 0.0 && isfinite(factor)))
    return fz_error_set(err, -1,
                        "set_depth_factor: spline %s: the factor must be "
                        "positive, not %g",
                        b->labels[spline], factor);
  b->depth_factor[spline] = factor;
  return 0;
}

static int b_set_thickness_law(fz_builder *b, int spline,
                               fz_thickness_data_fn law, const void *user,
                               size_t size, fz_error *err) {
  void *copy = NULL;
  if (spline < 0 || spline >= b->nsplines)
    return fz_error_set(err, -1, "set_thickness_law: no spline %d", spline);
  if (!law)
    return fz_error_set(err, -1, "set_thickness_law: spline %s: no law",
                        b->labels[spline]);
  if (size > (1u << 20) || (size && !user))
    return fz_error_set(err, -1,
                        "set_thickness_law: spline %s: %zu bytes of user "
                        "data at %p (at most 1 MiB, and not NULL)",
                        b->labels[spline], size, user);
  if (size && !(copy = malloc(size)))
    return fz_error_set(err, -1, "set_thickness_law: out of memory");
  if (size)
    memcpy(copy, user, size);
  free(b->user[spline]);
  b->law[spline] = law;
  b->user[spline] = copy;
  b->user_raw[spline] = size ? NULL : user;
  return 0;
}

/* Free a builder and what it still owns. */
static void builder_free(fz_builder *b) {
  if (!b)
    return;
  for (int i = 0; i < MAX_SPLINES; ++i)
    free(b->user[i]);
  free(b);
}

static int b_add_body(fz_builder *b, const double origin[2], double mass,
                      double inertia, fz_error *err) {
  if (!origin || !isfinite(origin[0]) || !isfinite(origin[1]))
    return fz_error_set(err, -1, "add_body: non-finite origin");
  if (!(mass >= 0.0 && isfinite(mass) && inertia >= 0.0 && isfinite(inertia)))
    return fz_error_set(err, -1,
                        "add_body: mass %g t and inertia %g t mm^2 must be "
                        "finite and >= 0",
                        mass, inertia);
  if (b->nbodies >= MAX_BODIES)
    return fz_error_set(err, -1, "add_body: more than %d intermediate bodies",
                        MAX_BODIES);
  b->bodies[b->nbodies] =
      (fz_model_body){{origin[0], origin[1]}, mass, inertia};
  return FZ_BODY_DRIVEN + 1 + b->nbodies++;
}

static int b_set_arc(fz_builder *b, int spline, double sweep, fz_error *err) {
  if (spline < 0 || spline >= b->nsplines)
    return fz_error_set(err, -1, "set_arc: no spline %d", spline);
  if (!(isfinite(sweep) && fabs(sweep) < 2.0 * M_PI - 1e-6))
    return fz_error_set(err, -1,
                        "set_arc: spline %s: the arc must turn by less than "
                        "360 deg, not %g deg",
                        b->labels[spline], sweep * 180.0 / M_PI);
  if (!(hypot(b->specs[spline].b[0] - b->specs[spline].a[0],
              b->specs[spline].b[1] - b->specs[spline].a[1]) > 0.0))
    return fz_error_set(err, -1, "set_arc: spline %s: its ends coincide",
                        b->labels[spline]);
  b->sweep[spline] = sweep;
  return 0;
}

static int b_set_clamp_face(fz_builder *b, int spline, int end,
                            const double face[2], fz_error *err) {
  if (!face || !(hypot(face[0], face[1]) > 0.0) || !isfinite(face[0]) ||
      !isfinite(face[1]))
    return fz_error_set(err, -1,
                        "set_clamp_face: face vector must be non-zero");
  for (int i = 0; i < b->nclamps; ++i)
    if (b->clamps[i].spline == spline && b->clamps[i].end == end) {
      b->clamps[i].has_face = 1;
      b->clamps[i].face[0] = face[0];
      b->clamps[i].face[1] = face[1];
      return 0;
    }
  return fz_error_set(err, -1,
                      "set_clamp_face: spline %d end %d is not clamped (clamp "
                      "it first)",
                      spline, end);
}

static const fz_builder_api builder_api = {
    sizeof(fz_builder_api),
    FZ_PLUGIN_ABI_MINOR,
    b_add_spline,
    b_clamp,
    b_join,
    b_set_reference_point,
    b_set_pivot,
    b_add_breakpoint,
    b_set_depth_factor,
    b_set_thickness_law,
    b_add_body,
    b_set_arc,
    b_set_clamp_face,
};

/* ---- assembly ---------------------------------------------------------- */

static int cmp_break(const void *a, const void *b) {
  double x = ((const fz_beam_break *)a)->at, y = ((const fz_beam_break *)b)->at;
  return (x > y) - (x < y);
}

/* Fill a constraint site: spline i at parameter u. */
static void site_init(const fz_model *m, fz_spline_site *s, int i, double u,
                      int left) {
  const fz_beam *bm = &m->beams[i];
  double d1x, d1y;
  memset(s, 0, sizeof *s);
  s->spline = i;
  s->u = u;
  s->left = left;
  s->off = m->off[i];
  s->p = bm->p;
  s->first = fz_beam_basis(bm, u, left, 2, s->N);
  /* |p0'(u)| of the reference. */
  d1x = d1y = 0.0;
  for (int j = 0; j <= bm->p; ++j) {
    const double *P0 = bm->P0 + 2 * (s->first + j), dN = s->N[bm->p + 1 + j];
    d1x += dN * P0[0];
    d1y += dN * P0[1];
  }
  s->J0 = hypot(d1x, d1y);
}

/* Reference tangent of spline i at site s. */
static void site_ref_tangent(const fz_model *m, const fz_spline_site *s,
                             double t[2]) {
  const fz_beam *bm = &m->beams[s->spline];
  t[0] = t[1] = 0.0;
  for (int j = 0; j <= bm->p; ++j) {
    const double *P0 = bm->P0 + 2 * (s->first + j), dN = s->N[bm->p + 1 + j];
    t[0] += dN * P0[0];
    t[1] += dN * P0[1];
  }
}

static int is_break(const fz_beam *bm, double u) {
  int mult = 0;
  if (u <= 0.0 || u >= 1.0)
    return 0;
  for (int k = 0; k < bm->n + bm->p + 1; ++k)
    mult += bm->knots[k] == u;
  return mult >= bm->p;
}

static fz_constraint *add_con(fz_model *m, int type, const char *what) {
  fz_constraint *c = &m->cons[m->ncons++];
  memset(c, 0, sizeof *c);
  c->type = type;
  c->row = m->nc;
  c->what = what;
  m->nc += fz_constraint_rows(c);
  return c;
}

/* The thickness law of spline @p i as the plugin gave it, at s0 of its
 * reference length L0. */
static double law_at(const fz_builder *b, const fz_model *m, int i, double s0,
                     double L0) {
  const fz_spline_spec *s = &b->specs[i];
  if (b->law[i])
    return b->law[i](s0, L0, m->params,
                     b->user[i] ? b->user[i] : b->user_raw[i]);
  return s->thickness ? s->thickness(s0, L0, m->params) : s->thickness_const;
}

static int cmp_double(const void *pa, const void *pb) {
  const double x = *(const double *)pa, y = *(const double *)pb;
  return (x > y) - (x < y);
}

/* The law of spline i for the 2-D strip, continued at its end thicknesses
 * beyond [0, L0] (the blank). */
typedef struct {
  const fz_builder *b;
  const fz_model *m;
  int i;
  double L0, t0, t1;
} blank_law;

static double blank_law_at(double x, const void *ctx) {
  const blank_law *r = ctx;
  return x <= 0.0     ? r->t0
         : x >= r->L0 ? r->t1
                      : law_at(r->b, r->m, r->i, x, r->L0);
}

/* The 2-D strips' results for a hinge's laws (the blanks' roots, the notch
 * scales) are functions of its type, its parameter values, the spline and
 * the in-plane nu, not of the discretisation; the accuracy search builds
 * the same hinge at several, a sweep the same variant in one thread. So
 * each thread keeps the last STRIP_MEMO of them. */
#define STRIP_MEMO 64
#define STRIP_MEMO_PARAMS 16
enum { MEMO_ROOTS, MEMO_NOTCH_SCALE };
typedef struct {
  const fz_hinge_type *type;
  int spline, what, nparams, opts;
  double nu, params[STRIP_MEMO_PARAMS], value[2];
} strip_memo;
static _Thread_local strip_memo memo[STRIP_MEMO];
static _Thread_local int memo_count, memo_next;

/* The key; @p opts: what else the value was found with (the ends that
 * need a root; the model options, which move the strips' cuts by 1e-12). */
static int memo_key(const fz_model *m, int spline, int what, int opts,
                    double nu, strip_memo *k) {
  const size_t np = m->type ? m->type->nparams : 0;
  if (!m->type || np > STRIP_MEMO_PARAMS)
    return 0;
  memset(k, 0, sizeof *k);
  k->type = m->type;
  k->spline = spline;
  k->what = what;
  k->opts = opts;
  k->nparams = (int)np;
  k->nu = nu;
  memcpy(k->params, m->params, np * sizeof *k->params);
  return 1;
}

static strip_memo *memo_find(const strip_memo *k) {
  for (int i = 0; i < memo_count; ++i)
    if (memo[i].type == k->type && memo[i].spline == k->spline &&
        memo[i].what == k->what && memo[i].opts == k->opts &&
        memo[i].nparams == k->nparams && memo[i].nu == k->nu &&
        memcmp(memo[i].params, k->params,
               (size_t)k->nparams * sizeof *k->params) == 0)
      return &memo[i];
  return NULL;
}

/* The memo's values for the key into v[2]; 0 when there are none. */
static int memo_get(const fz_model *m, int spline, int what, int opts,
                    double nu, double v[2]) {
  strip_memo k;
  const strip_memo *hit;
  if (!memo_key(m, spline, what, opts, nu, &k) || !(hit = memo_find(&k)))
    return 0;
  v[0] = hit->value[0];
  v[1] = hit->value[1];
  return 1;
}

/* Keep v[2] for the key (in place when it is there: the ring holds each
 * key once). */
static void memo_put(const fz_model *m, int spline, int what, int opts,
                     double nu, const double v[2]) {
  strip_memo k, *slot;
  if (!memo_key(m, spline, what, opts, nu, &k))
    return;
  k.value[0] = v[0];
  k.value[1] = v[1];
  if (!(slot = memo_find(&k))) {
    slot = &memo[memo_next];
    memo_next = (memo_next + 1) % STRIP_MEMO;
    if (memo_count < STRIP_MEMO)
      ++memo_count;
  }
  *slot = k;
}

/* The root length of the ends @p ends (1: the start, 2: the end, 3: both,
 * of one thickness) of spline i where its law is not flat (a notch or a
 * fillet meeting its body), in units of the end's thickness T, their mean:
 * the body taken as the blank continuing at T, its own bending (a beam's,
 * 12 l / T^3 over a length l) the body's business. From three plane-stress
 * strips (strip2d.h) over the last 2 T of the law at one end (all of it if
 * shorter, and for both ends): the law between rigid bodies, the law with
 * the blank 3 T long beyond the ends, and a uniform strip 3 T long for the
 * rigid clamp's own restraint, which the real blank does not have. NAN
 * when a strip cannot be solved. */
static double blank_root(const fz_builder *b, const fz_model *m, int i,
                         int ends, double L0, double nu) {
  const blank_law r = {
      b, m, i, L0, law_at(b, m, i, 0.0, L0), law_at(b, m, i, L0, L0)};
  const int k = ends == 3 ? 2 : 1; /* the ends continued */
  const double T = ends == 2 ? r.t1 : r.t0, ell = 3.0 * T,
               w = ends == 3 ? L0 : fmin(L0, 2.0 * T);
  const double lo = ends == 2 ? L0 - w : 0.0, hi = ends == 1 ? w : L0;
  const blank_law u = {b, m, i, 0.0, T, T}; /* the blank alone */
  const double uni[2] = {hi, hi + ell};
  double cuts[MAX_ITEMS + 2], ext[MAX_ITEMS + 4], c_law, c_ext, c_uni;
  int n = 0, ne = 0;
  cuts[n++] = lo;
  for (int f = 0; f < b->nfeatures; ++f) {
    const double x = b->features[f].at * L0;
    if (b->features[f].spline == i && x > lo && x < hi)
      cuts[n++] = x;
  }
  cuts[n++] = hi;
  qsort(cuts + 1, (size_t)n - 2, sizeof *cuts, cmp_double);
  if (ends & 1)
    ext[ne++] = lo - ell;
  memcpy(ext + ne, cuts, (size_t)n * sizeof *ext);
  ne += n;
  if (ends & 2)
    ext[ne++] = hi + ell;
  if (fz_strip2d_compliance(blank_law_at, &r, cuts, n, nu, 1, &c_law) < 0 ||
      fz_strip2d_compliance(blank_law_at, &r, ext, ne, nu, 1, &c_ext) < 0 ||
      fz_strip2d_compliance(blank_law_at, &u, uni, 2, nu, 1, &c_uni) < 0)
    return NAN;
  /* c_ext = c_law + 12 k (ell + root) / T^3 + k (c_uni - 12 ell / T^3) / 2 */
  return ((c_ext - c_law - 0.5 * k * (c_uni - 12.0 * ell / (T * T * T))) * T *
              T * T / 12.0 -
          k * ell) /
         (k * T);
}

/* The root length, in thicknesses, of a strip of constant thickness built
 * into a body whose face it meets obliquely: tan g = |t . f| / |t x f|, g
 * the angle between the beam and the face's normal (0: a normal root, the
 * leaf's FZ_ROOT_LENGTH). From our plane-stress FE of a two-flexure cross
 * in one piece with its bodies (tests/bench/fe/hinge2d cross, HINGE2D_ANGLE
 * 15 to 60 deg; the root is the extension per end that gives the FE's
 * 2 EI / (L + 2 root)), linear in tan g between the measured points and
 * held beyond them. Negative: the strip's free length ends before its centre
 * line meets the face (the acute corner's wedge holds it). */
static double oblique_root(double tan_g) {
  static const double tg[] = {0.0, 0.2679, 0.5774, 1.0, 1.7321},
                      root[] = {FZ_ROOT_LENGTH, 0.377, 0.284, 0.101, -0.258};
  const int n = (int)(sizeof tg / sizeof tg[0]);
  if (!(tan_g < tg[n - 1]))
    return root[n - 1];
  for (int k = 1; k < n; ++k)
    if (tan_g <= tg[k])
      return root[k - 1] + (root[k] - root[k - 1]) * (tan_g - tg[k - 1]) /
                               (tg[k] - tg[k - 1]);
  return root[n - 1];
}

/* tan of the angle between end e of spline i (its tangent there) and the
 * normal of clamp cl's face; 0 without a declared face. */
static double clamp_obliquity(const fz_builder *b, int i, int e,
                              const clamp_rec *cl) {
  const fz_spline_spec *s = &b->specs[i];
  const double dx = s->b[0] - s->a[0], dy = s->b[1] - s->a[1],
               turn = (e ? 0.5 : -0.5) * b->sweep[i];
  const double tx = dx * cos(turn) - dy * sin(turn),
               ty = dx * sin(turn) + dy * cos(turn);
  double along, across;
  if (!cl->has_face)
    return 0.0;
  along = fabs(tx * cl->face[0] + ty * cl->face[1]);
  across = fabs(tx * cl->face[1] - ty * cl->face[0]);
  return across > 0.0 ? along / across : HUGE_VAL;
}

/* Whether spline i's law is the same read from either end. */
static int law_symmetric(const fz_builder *b, const fz_model *m, int i,
                         double L0) {
  for (int k = 0; k <= 16; ++k) {
    const double x = L0 * k / 32.0, t = law_at(b, m, i, x, L0);
    if (!(fabs(law_at(b, m, i, L0 - x, L0) - t) <= 1e-12 * t))
      return 0;
  }
  return 1;
}

/* blank_root for the ends of spline i with need[e]: a law the same from
 * either end whose windows cover it takes one strip with the blank at both
 * ends, each root half of what it adds (two strips instead of four). */
static void blank_roots(const fz_builder *b, const fz_model *m, int i,
                        double L0, double nu, const int need[2],
                        double root[2]) {
  root[0] = root[1] = NAN;
  if (need[0] && need[1] && 4.0 * law_at(b, m, i, 0.0, L0) >= L0 &&
      law_symmetric(b, m, i, L0)) {
    root[0] = root[1] = blank_root(b, m, i, 3, L0, nu);
    return;
  }
  for (int e = 0; e < 2; ++e)
    if (need[e])
      root[e] = blank_root(b, m, i, e ? 2 : 1, L0, nu);
}

/* Elastic junctions: each end of spline i clamped to a body is extended
 * into it by FZ_ROOT_LENGTH times its thickness there (ext[i][0], [1]),
 * by the oblique root (oblique_root) where it meets a declared face
 * obliquely (shortened where that is negative), by the blank's root
 * length (blank_root) where the law is not flat;
 * the joins' and breakpoints' fractions are remapped to the longer beam,
 * a law that is not flat at a lengthened end gets a slope break there,
 * and an arc's clamp edges turn with its end tangents (rot). */
static int extend_at_junctions(fz_builder *b, const fz_model *m, double nu,
                               double (*ext)[2], double (*rot)[2]) {
  for (int i = 0; i < b->nsplines; ++i) {
    const fz_spline_spec *s = &b->specs[i];
    double L0 = hypot(s->b[0] - s->a[0], s->b[1] - s->a[1]), L1;
    if (b->sweep[i] != 0.0)
      L0 *= 0.5 * fabs(b->sweep[i]) / sin(0.5 * fabs(b->sweep[i]));
    int need[2] = {0, 0};
    double blank[2] = {NAN, NAN};
    ext[i][0] = ext[i][1] = rot[i][0] = rot[i][1] = 0.0;
    /* the ends where a clamped law is not flat: the blank's roots, both
     * found (and kept) together */
    for (int k = 0; k < b->nclamps; ++k)
      if (b->clamps[k].spline == i) {
        const int e = b->clamps[k].end == FZ_END;
        const double t = law_at(b, m, i, e ? L0 : 0.0, L0),
                     tn = law_at(b, m, i, e ? L0 * (1 - 1e-6) : 1e-6 * L0, L0);
        if (!(isfinite(t) && t > 0.0))
          return -1; /* (the beam's own check names it) */
        if (fabs(tn - t) > 1e-12 * t)
          need[e] = 1;
      }
    if ((need[0] || need[1]) &&
        !memo_get(m, i, MEMO_ROOTS, need[0] + 2 * need[1], nu, blank)) {
      blank_roots(b, m, i, L0, nu, need, blank);
      memo_put(m, i, MEMO_ROOTS, need[0] + 2 * need[1], nu, blank);
    }
    for (int k = 0; k < b->nclamps; ++k)
      if (b->clamps[k].spline == i) {
        const int e = b->clamps[k].end == FZ_END;
        const double t = law_at(b, m, i, e ? L0 : 0.0, L0);
        double root = oblique_root(clamp_obliquity(b, i, e, &b->clamps[k]));
        if (isfinite(blank[e]) && blank[e] > 0.0)
          root = blank[e];
        ext[i][e] = root * t;
      }
    if (ext[i][0] + ext[i][1] < -0.5 * L0) /* a stub at grazing faces */
      ext[i][0] = ext[i][1] = 0.0;
    if (ext[i][0] == 0.0 && ext[i][1] == 0.0)
      continue;
    L1 = L0 + ext[i][0] + ext[i][1];
    rot[i][0] = -ext[i][0] * b->sweep[i] / L0;
    rot[i][1] = ext[i][1] * b->sweep[i] / L0;
    for (int k = 0; k < b->njoins; ++k) {
      join_rec *j = &b->joins[k];
      if (j->s1 == i)
        j->at1 = fmin(1.0, fmax(0.0, (ext[i][0] + j->at1 * L0) / L1));
      if (j->s2 == i)
        j->at2 = fmin(1.0, fmax(0.0, (ext[i][0] + j->at2 * L0) / L1));
    }
    for (int k = 0; k < b->nfeatures; ++k)
      if (b->features[k].spline == i)
        b->features[k].at =
            fmin(1.0, fmax(0.0, (ext[i][0] + b->features[k].at * L0) / L1));
    for (int e = 0; e < 2; ++e) {
      const double s0 = e ? L0 : 0.0, h = 1e-6 * L0 * (e ? -1.0 : 1.0);
      const double t0 = law_at(b, m, i, s0, L0),
                   t1 = law_at(b, m, i, s0 + h, L0);
      if (ext[i][e] > 0.0 && fabs(t1 - t0) > 1e-12 * t0 &&
          b->nfeatures < MAX_ITEMS)
        b->features[b->nfeatures++] =
            (feature_rec){i, FZ_BREAK_SLOPE, (ext[i][0] + (e ? L0 : 0.0)) / L1};
    }
  }
  return 0;
}

/* Near-parallel beams joined rigidly have no crossing to give a core. */
#define FZ_WELD_MIN_SIN 0.25

/* The rigid core of a welded crossing of two beams of thickness t, as
 * its half-length along each centre line over t, at the angle gamma
 * between the beams' directions (each from its start to its end; for the
 * crosses, from body 1 to body 2). The overlap on the centre line is
 * t / (2 sin gamma); the core is the part of it that bends next to
 * nothing. From our plane-stress FE of welded crosses in one piece with
 * their bodies (tests/bench/fe/hinge2d solid-cross, HINGE2D_ANGLE 30, 45
 * and 60 deg: gamma = 60, 90, 120 deg; gap 20, t 1, the mesh extrapolated
 * from three), each value the one that gives the FE's stiffness; linear in
 * gamma between them and held beyond. It takes in the shear the beams do
 * not model (RESULTS.md "Issue 19"). */
static double weld_core(double gamma_deg) {
  static const double gm[] = {60.0, 90.0, 120.0},
                      core[] = {FZ_WELD_CORE_60, FZ_WELD_CORE_90,
                                FZ_WELD_CORE_120};
  const int n = (int)(sizeof gm / sizeof gm[0]);
  if (!(gamma_deg > gm[0]))
    return core[0];
  for (int k = 1; k < n; ++k)
    if (gamma_deg <= gm[k])
      return core[k - 1] + (core[k] - core[k - 1]) * (gamma_deg - gm[k - 1]) /
                               (gm[k] - gm[k - 1]);
  return core[n - 1];
}

/* Elastic junctions at a rigid join where two straight beams cross (a
 * welded cross, joins inside both): across the overlap the section of one
 * beam runs along the other, so it bends next to nothing there. Each beam
 * gets a core about the join, weld_core's half-length on each side
 * (fractions of its extended length, ext as extend_at_junctions left
 * them); cores[i] for spline i, ncores[i] of them. The angle is taken
 * between the directions from each beam's end on body 1 (its clamps say
 * which). With knots: uniform the core's ends are no knots (as a join is
 * not), and the jump of EI inside a span slows the convergence. */
static void weld_cores(const fz_builder *b, const fz_model *m,
                       const double (*ext)[2],
                       double (*cores)[FZ_BEAM_MAX_CORES][2], int *ncores) {
  for (int i = 0; i < b->nsplines; ++i)
    ncores[i] = 0;
  for (int k = 0; k < b->njoins; ++k) {
    const join_rec *j = &b->joins[k];
    const int sp[2] = {j->s1, j->s2};
    const double at[2] = {j->at1, j->at2};
    double d[2][2], L0[2], L1[2], t[2], sin_g, gamma;
    if (!j->rigid || b->sweep[j->s1] != 0.0 || b->sweep[j->s2] != 0.0 ||
        !(at[0] > 0.0 && at[0] < 1.0 && at[1] > 0.0 && at[1] < 1.0))
      continue; /* (a T-join, one beam ending on the other: no crossing) */
    for (int e = 0; e < 2; ++e) {
      const fz_spline_spec *s = &b->specs[sp[e]];
      double dir = 1.0; /* from its end on body 1 towards body 2 */
      for (int c = 0; c < b->nclamps; ++c)
        if (b->clamps[c].spline == sp[e] &&
            ((b->clamps[c].end == FZ_START &&
              b->clamps[c].body == FZ_BODY_DRIVEN) ||
             (b->clamps[c].end == FZ_END && b->clamps[c].body == FZ_BODY_FIXED)))
          dir = -1.0;
      L0[e] = hypot(s->b[0] - s->a[0], s->b[1] - s->a[1]);
      d[e][0] = dir * (s->b[0] - s->a[0]) / L0[e];
      d[e][1] = dir * (s->b[1] - s->a[1]) / L0[e];
      L1[e] = L0[e] + ext[sp[e]][0] + ext[sp[e]][1];
      t[e] = law_at(b, m, sp[e],
                    fmin(L0[e], fmax(0.0, at[e] * L1[e] - ext[sp[e]][0])),
                    L0[e]);
    }
    sin_g = fabs(d[0][0] * d[1][1] - d[0][1] * d[1][0]);
    if (sin_g < FZ_WELD_MIN_SIN)
      continue; /* nearly parallel: no crossing to speak of */
    gamma = acos(fmax(-1.0, fmin(1.0, d[0][0] * d[1][0] + d[0][1] * d[1][1]))) *
            (180.0 / M_PI);
    for (int e = 0; e < 2; ++e) {
      /* the overlap scales with the other beam's thickness, what of it
       * bends with the beam's own */
      const double over = 0.5 / sin_g,
                   half = (over * t[1 - e] - (over - weld_core(gamma)) * t[e]) /
                          L1[e];
      if (!(half > 0.0) || ncores[sp[e]] >= FZ_BEAM_MAX_CORES)
        continue;
      cores[sp[e]][ncores[sp[e]]][0] = fmax(0.5 * at[e], at[e] - half);
      cores[sp[e]][ncores[sp[e]]][1] = fmin(0.5 * (1.0 + at[e]), at[e] + half);
      ++ncores[sp[e]];
    }
  }
}

static int model_finalize(fz_model *m, fz_builder *b, const fz_material *mat,
                          double depth, const fz_discretization *disc,
                          const fz_model_options *opt, fz_error *err) {
  int i, rc, maxcons;
  double ext[MAX_SPLINES][2] = {{0}}, rot[MAX_SPLINES][2] = {{0}};
  double cores[MAX_SPLINES][FZ_BEAM_MAX_CORES][2] = {{{0}}};
  int ncores[MAX_SPLINES] = {0};

  if (b->nsplines == 0)
    return fz_error_set(err, -1, "the plugin built no spline");
  if (!b->have_ref)
    return fz_error_set(err, -1, "the plugin set no body-2 reference point");
  m->nsplines = b->nsplines;
  m->beams = calloc(b->nsplines, sizeof *m->beams);
  m->off = calloc(b->nsplines, sizeof *m->off);
  maxcons = 2 * b->nclamps + 2 * b->njoins + b->nsplines * MAX_ITEMS + 1;
  m->cons = calloc(maxcons, sizeof *m->cons);
  m->user_data = calloc(b->nsplines, sizeof *m->user_data);
  if (!m->beams || !m->off || !m->cons || !m->user_data)
    return fz_error_set(err, -1, "out of memory");
  if (opt && opt->junctions == FZ_JUNCTIONS_ELASTIC)
    (void)extend_at_junctions(b, m,
                              opt->section == FZ_SECTION_PLANE_STRAIN
                                  ? mat->nu / (1.0 - mat->nu)
                                  : mat->nu,
                              ext, rot);
  if (opt && opt->junctions == FZ_JUNCTIONS_ELASTIC)
    weld_cores(b, m, (const double(*)[2])ext, cores, ncores);
  for (i = 0; i < b->nsplines; ++i) { /* the laws' data live with the model */
    m->user_data[i] = b->user[i];
    b->user[i] = NULL;
  }

  m->ndof = 0;
  m->lscale = 0.0;
  for (i = 0; i < b->nsplines; ++i) {
    fz_beam_break breaks[2 * MAX_ITEMS + 2 * FZ_BEAM_MAX_CORES];
    double singular[MAX_ITEMS];
    int nb = 0, ns = 0;
    for (int k = 0; k < b->njoins; ++k) {
      const join_rec *j = &b->joins[k];
      if (!j->rigid)
        continue;
      if (j->s1 == i && j->at1 > 0.0 && j->at1 < 1.0)
        breaks[nb++] = (fz_beam_break){j->at1, disc->degree};
      if (j->s2 == i && j->at2 > 0.0 && j->at2 < 1.0)
        breaks[nb++] = (fz_beam_break){j->at2, disc->degree};
    }
    /* A welded core's EI jumps at its ends: the curvature does too. */
    for (int k = 0; k < ncores[i]; ++k)
      for (int e = 0; e < 2; ++e)
        breaks[nb++] = (fz_beam_break){
            cores[i][k][e], disc->degree > 1 ? disc->degree - 1 : 1};
    /* A jump in t^(k) makes the curvature M / EI lose k + 1 derivatives
     * less: the spline keeps C^(k+1) there (multiplicity p - 1 - k). */
    for (int k = 0; k < b->nfeatures; ++k) {
      const feature_rec *f = &b->features[k];
      if (f->spline != i)
        continue;
      if (f->kind == FZ_BREAK_SINGULAR)
        singular[ns++] = f->at;
      else if (f->at > 0.0 && f->at < 1.0) {
        /* The notch correction takes t' and t'': EI itself jumps at any
         * feature of the law, as at a jump of t. */
        const int kind = opt && opt->notch == FZ_NOTCH_ELASTICITY
                             ? FZ_BREAK_THICKNESS
                             : f->kind;
        const int mult = disc->degree - 1 - (kind - FZ_BREAK_THICKNESS);
        breaks[nb++] = (fz_beam_break){f->at, mult < 1 ? 1 : mult};
      }
    }
    qsort(breaks, nb, sizeof *breaks, cmp_break);
    {
      int w = 0; /* merge coinciding breaks, keeping the higher multiplicity */
      for (int k = 0; k < nb; ++k)
        if (w == 0 || breaks[k].at != breaks[w - 1].at)
          breaks[w++] = breaks[k];
        else if (breaks[k].mult > breaks[w - 1].mult)
          breaks[w - 1].mult = breaks[k].mult;
      nb = w;
    }
    {
      fz_beam_shape sh = {
          b->depth_factor[i] > 0.0 ? b->depth_factor[i] : 1.0,
          b->law[i],
          m->user_data[i] ? m->user_data[i] : b->user_raw[i],
          b->sweep[i],
          {ext[i][0], ext[i][1]},
          opt && opt->notch == FZ_NOTCH_ELASTICITY,
          /* plane strain: the in-plane law's nu / (1 - nu) */
          opt && opt->section == FZ_SECTION_PLANE_STRAIN
              ? mat->nu / (1.0 - mat->nu)
              : mat->nu};
      sh.ncore = ncores[i];
      memcpy(sh.core, cores[i], sizeof sh.core);
      rc = fz_beam_init(&m->beams[i], &b->specs[i], m->params, 1.0, &sh, disc,
                        breaks, nb, singular, ns, err);
    }
    if (rc < 0)
      return rc;
    {
      /* Axial over bending stiffness is 12 (L/t)^2: beyond ~5e10 double
       * precision cannot resolve the bending (measured on the leaf: the
       * stiffness is 2.6e-5 off at 1.3e10, 1.4e-4 at 3e10, and the KKT
       * matrix singular at 1.2e11), whatever the units. */
      const fz_beam *bm = &m->beams[i];
      double tmin = HUGE_VAL;
      for (int k = 0; k <= 1000; ++k)
        tmin = fmin(tmin, fz_beam_thickness(bm, bm->L * k / 1000.0));
      if (12.0 * (bm->L / tmin) * (bm->L / tmin) > SLENDER_MAX)
        return fz_error_set(
            err, -1,
            "spline %s: length over thickness %.3g (%.3g mm / %.3g mm) is "
            "beyond what double precision resolves: the axial stiffness is "
            "12 (L/t)^2 = %.2g times the bending one, at most %.0e can be "
            "solved (L/t up to about %.0f)",
            bm->label, bm->L / tmin, bm->L, tmin,
            12.0 * (bm->L / tmin) * (bm->L / tmin), SLENDER_MAX,
            sqrt(SLENDER_MAX / 12.0));
    }
    m->off[i] = m->ndof;
    m->ndof += 2 * (size_t)m->beams[i].n;
    if (m->beams[i].L > m->lscale)
      m->lscale = m->beams[i].L;
  }
  m->body_off = m->ndof;
  m->nbodies = 1 + b->nbodies;
  m->ndof += 3 * (size_t)m->nbodies;
  if (b->nbodies > 0) {
    m->extra = malloc((size_t)b->nbodies * sizeof *m->extra);
    if (!m->extra)
      return fz_error_set(err, -1, "out of memory");
    memcpy(m->extra, b->bodies, (size_t)b->nbodies * sizeof *m->extra);
  }
  memcpy(m->origin, b->origin, sizeof m->origin);
  m->ref_body[0] = b->ref[0] - b->origin[0];
  m->ref_body[1] = b->ref[1] - b->origin[1];
  if (b->have_pivot)
    memcpy(m->pivot, b->pivot, sizeof m->pivot);
  else
    memcpy(m->pivot, b->ref, sizeof m->pivot);

  /* Clamps: the end point welded to the body point it touches, and the
   * tangent kept orthogonal to the body edge. */
  for (i = 0; i < b->nclamps; ++i) {
    const clamp_rec *cl = &b->clamps[i];
    const fz_beam *bm = &m->beams[cl->spline];
    const double *pt = cl->end == FZ_START ? bm->a : bm->b;
    const double u = cl->end == FZ_START ? 0.0 : 1.0;
    const double el = hypot(cl->edge[0], cl->edge[1]);
    double t[2];
    fz_constraint *c = add_con(m, FZ_C_BODY_POINT, "clamp point");
    site_init(m, &c->s1, cl->spline, u, 0);
    c->body = cl->body;
    {
      const double *o = cl->body == FZ_BODY_FIXED ? NULL
                        : cl->body == FZ_BODY_DRIVEN
                            ? m->origin
                            : m->extra[cl->body - 2].origin;
      c->r[0] = pt[0] - (o ? o[0] : 0.0);
      c->r[1] = pt[1] - (o ? o[1] : 0.0);
    }
    c = add_con(m, FZ_C_BODY_ORTHO, "clamp edge");
    site_init(m, &c->s1, cl->spline, u, 0);
    c->body = cl->body;
    {
      /* (an arc extended into the body: its end tangent has turned) */
      const double ph = rot[cl->spline][cl->end == FZ_END];
      c->r[0] = (cos(ph) * cl->edge[0] - sin(ph) * cl->edge[1]) / el;
      c->r[1] = (sin(ph) * cl->edge[0] + cos(ph) * cl->edge[1]) / el;
    }
    site_ref_tangent(m, &c->s1, t);
    if (fabs(t[0] * c->r[0] + t[1] * c->r[1]) > 1e-9 * hypot(t[0], t[1]))
      return fz_error_set(err, -1,
                          "clamp of spline %s: the edge vector (%g, %g) is not "
                          "orthogonal to the beam in the reference "
                          "configuration",
                          bm->label, cl->edge[0], cl->edge[1]);
  }

  /* Joins: coincident points and, for rigid joins, the reference angle. At a
   * C0 break the left-sided tangent stands for the spline, and a separate
   * row keeps its left and right tangents aligned. */
  for (i = 0; i < b->njoins; ++i) {
    const join_rec *j = &b->joins[i];
    const double u1 = fz_beam_u_of_fraction(&m->beams[j->s1], j->at1);
    const double u2 = fz_beam_u_of_fraction(&m->beams[j->s2], j->at2);
    double pa[2], pb[2], t1[2], t2[2];
    fz_constraint *c = add_con(m, FZ_C_POINT, "join point");
    site_init(m, &c->s1, j->s1, u1, 0);
    site_init(m, &c->s2, j->s2, u2, 0);
    fz_model_spline_point(m, NULL, j->s1, j->at1, pa);
    fz_model_spline_point(m, NULL, j->s2, j->at2, pb);
    if (hypot(pa[0] - pb[0], pa[1] - pb[1]) > 1e-9 * m->lscale)
      return fz_error_set(err, -1,
                          "join of splines %s and %s: the points (%g, %g) and "
                          "(%g, %g) do not coincide in the reference "
                          "configuration",
                          m->beams[j->s1].label, m->beams[j->s2].label, pa[0],
                          pa[1], pb[0], pb[1]);
    if (!j->rigid)
      continue;
    c = add_con(m, FZ_C_ANGLE, "join angle");
    site_init(m, &c->s1, j->s1, u1, is_break(&m->beams[j->s1], u1));
    site_init(m, &c->s2, j->s2, u2, is_break(&m->beams[j->s2], u2));
    site_ref_tangent(m, &c->s1, t1);
    site_ref_tangent(m, &c->s2, t2);
    {
      const double l = hypot(t1[0], t1[1]) * hypot(t2[0], t2[1]);
      c->ca = (t1[0] * t2[0] + t1[1] * t2[1]) / l;
      c->sa = (t1[0] * t2[1] - t1[1] * t2[0]) / l;
    }
  }
  /* G1 rows at every C0 break (the beam itself stays smooth): interior
   * knots repeated p times or more, found in one pass over the sorted
   * knots. */
  for (i = 0; i < m->nsplines; ++i) {
    const fz_beam *bm = &m->beams[i];
    for (int k = bm->p + 1; k < bm->n;) {
      const double u = bm->knots[k];
      int run = 1;
      fz_constraint *c;
      while (k + run < bm->n && bm->knots[k + run] == u)
        ++run;
      k += run;
      if (run < bm->p || !(u > 0.0 && u < 1.0))
        continue;
      c = add_con(m, FZ_C_ANGLE, "beam continuity");
      site_init(m, &c->s1, i, u, 1);
      site_init(m, &c->s2, i, u, 0);
      c->ca = 1.0;
      c->sa = 0.0;
    }
  }
  {
    fz_constraint *c = add_con(m, FZ_C_DRIVE, "drive");
    c->body = 1;
  }
  return 0;
}

fz_model *fz_model_new(const fz_hinge_type *type, const double *params,
                       const fz_material *mat, double depth,
                       const fz_discretization *disc, fz_error *err) {
  return fz_model_new_opts(type, params, mat, depth, disc, NULL, err);
}

/* The longest stretch of spline i between the sites where it is joined
 * to other splines (its ends included), as a fraction: a welded cross's
 * arm bends between the body and the crossing, as a leaf between its
 * clamps. */
static double free_stretch(const fz_model *m, int i) {
  double f[2 * MAX_ITEMS + 2], best = 0.0;
  int n = 0;
  f[n++] = 0.0;
  f[n++] = 1.0;
  for (int c = 0; c < m->ncons && n < 2 * MAX_ITEMS + 2; ++c) {
    const fz_constraint *cn = &m->cons[c];
    if (cn->type != FZ_C_POINT || cn->s1.spline == cn->s2.spline)
      continue;
    if (cn->s1.spline == i)
      f[n++] = fz_beam_fraction(&m->beams[i], cn->s1.u);
    else if (cn->s2.spline == i)
      f[n++] = fz_beam_fraction(&m->beams[i], cn->s2.u);
  }
  qsort(f, (size_t)n, sizeof f[0], cmp_double);
  for (int k = 1; k < n; ++k)
    best = fmax(best, f[k] - f[k - 1]);
  return best;
}

/* section: auto. The constraint of a deep section, between plane stress
 * (phi = 0) and plane strain (phi = 1), from the depth b over the length
 * of the hinge's compliant region: for a neck of thickness t and root
 * radius rho, l = rho^0.4 t^0.6 (near sqrt(rho t)); for a beam without a
 * neck (a leaf, a filleted leaf), a quarter of its length. Fitted to our
 * 3-D FE (C3D20, tests/bench/fe, RESULTS.md "Issue 19"): circular notches
 * t/R = 0.04 .. 0.4 within 0.2 % and a leaf within 0.6 %, depths 0.3 to
 * 100 mm; an elliptical notch, not fitted, within 0.4 %, the two-flexure
 * cross within 0.9 %. A beam welded to another takes a quarter of its
 * longest stretch between the welds and its ends (the solid cross within
 * 1.5 %). A pre-curved beam of radius R is a piece of a cylinder's wall,
 * whose bending across the depth its hoop stretching holds beyond about
 * sqrt(R t): at most that (an arc of 90 deg within 0.35 %). One factor for
 * the hinge, from its most compliant beam (the largest int ds / (f t^3)). */
static double section_phi(const fz_model *m, double depth) {
  double worst = -1.0, phi = 0.0;
  for (int i = 0; i < m->nsplines; ++i) {
    const fz_beam *bm = &m->beams[i];
    fz_spline_neck nk;
    double l, x;
    fz_model_spline_neck(m, i, &nk);
    if (!(nk.flex / bm->depth > worst))
      continue;
    worst = nk.flex / bm->depth;
    l = nk.rho < HUGE_VAL ? pow(nk.rho, 0.4) * pow(nk.tmin, 0.6)
                          : 0.25 * nk.length * free_stretch(m, i);
    if (bm->sweep != 0.0) /* a curved wall's bending length */
      l = fmin(l, sqrt(bm->L / fabs(bm->sweep) * nk.tmin));
    x = depth * bm->depth / l;
    phi = x * x * x / (x * x * x + FZ_SECTION_A * x * x + FZ_SECTION_B);
  }
  return phi;
}

fz_model *fz_model_new_opts(const fz_hinge_type *type, const double *params,
                            const fz_material *mat_given, double depth,
                            const fz_discretization *disc,
                            const fz_model_options *opt, fz_error *err) {
  fz_material plane_strain;
  const fz_material *mat = mat_given;
  fz_builder *b;
  fz_model *m;
  int rc;

#if !defined(__GNUC__)
  gsl_handler_off(); /* no constructor: at least before the first model */
#endif
  if (!type || !type->build || !mat || !disc) {
    fz_error_set(err, -1, "fz_model_new: missing argument");
    return NULL;
  }
  if (opt && opt->section == FZ_SECTION_PLANE_STRAIN) {
    /* A deep section: the in-plane modulus E / (1 - nu^2). */
    plane_strain = *mat;
    plane_strain.E = mat->E / (1.0 - mat->nu * mat->nu);
    mat = &plane_strain;
  }
  if (!(mat->E > 0.0 && isfinite(mat->E)) ||
      !(depth > 0.0 && isfinite(depth))) {
    fz_error_set(err, -1, "E (%g MPa) and depth (%g mm) must be positive",
                 mat->E, depth);
    return NULL;
  }
  /* The solution scales with E * depth, which must be a normal double. */
  if (!(mat->E * depth >= DBL_MIN && mat->E * depth <= DBL_MAX)) {
    fz_error_set(err, -1,
                 "E * depth = %g MPa * %g mm is %s the range of double "
                 "precision (%g to %g N/mm): torques in these units cannot "
                 "be represented; choose other units",
                 mat->E, depth, mat->E * depth < DBL_MIN ? "below" : "above",
                 DBL_MIN, DBL_MAX);
    return NULL;
  }
  b = calloc(1, sizeof *b);
  m = calloc(1, sizeof *m);
  if (!b || !m) {
    builder_free(b);
    free(m);
    fz_error_set(err, -1, "out of memory");
    return NULL;
  }
  m->body2_mass = m->body2_inertia = NAN; /* (no mass matrix yet) */
  m->type = type;
  m->stiff = mat->E * depth;
  m->depth = depth;
  m->params = calloc(type->nparams ? type->nparams : 1, sizeof *m->params);
  if (!m->params) {
    builder_free(b);
    fz_model_free(m);
    fz_error_set(err, -1, "out of memory");
    return NULL;
  }
  for (size_t i = 0; i < type->nparams; ++i) {
    const fz_param *pd = &type->params[i];
    const double v = params ? params[i] : pd->def;
    if (!(isfinite(v) && v >= pd->min && v <= pd->max)) {
      char sv[32], lo[32], hi[32];
      fz_error_set(err, -1,
                   "hinge '%s': parameter %s = %s %s is outside its range "
                   "[%s, %s]",
                   type->name, pd->name, fz_exact(v, sv), pd->unit,
                   fz_exact(pd->min, lo), fz_exact(pd->max, hi));
      builder_free(b);
      fz_model_free(m);
      return NULL;
    }
    m->params[i] = v;
  }
  if (err)
    err->msg[0] = '\0';
  rc = type->build(b, &builder_api, m->params, err);
  if (err) /* a plugin may have overrun the message: terminate it */
    err->msg[FZ_ERROR_MAX - 1] = '\0';
  if (rc < 0) {
    if (err && err->msg[0] == '\0')
      fz_error_set(err, rc, "build callback failed without a message");
    fz_error_prefix(err, "hinge '%.64s': ", type->name);
    builder_free(b);
    fz_model_free(m);
    return NULL;
  }
  rc = model_finalize(m, b, mat, depth, disc, opt, err);
  if (rc >= 0 && opt && opt->notch == FZ_NOTCH_ELASTICITY) {
    /* The in-plane nu of the notch correction: nu (plane stress), nu / (1 -
     * nu) (plane strain, set by model_finalize) or, section: auto, between
     * them as the modulus E / (1 - nu^2 phi) is; then each beam's law is
     * calibrated on its 2-D strip once. */
    double phi = 0.0;
    if (opt->section == FZ_SECTION_AUTO) {
      phi = section_phi(m, depth);
      m->stiff /= 1.0 - mat->nu * mat->nu * phi;
    }
    for (int i = 0; i < m->nsplines; ++i) {
      const double nu = opt->section == FZ_SECTION_AUTO
                            ? mat->nu / (1.0 - phi * mat->nu)
                            : m->beams[i].notch_nu;
      const int opts = (int)opt->junctions + 8 * (int)opt->section;
      double mu[2] = {NAN, NAN};
      if (!memo_get(m, i, MEMO_NOTCH_SCALE, opts, nu, mu)) {
        mu[0] = fz_beam_calibrate_notch(&m->beams[i], nu, NAN);
        memo_put(m, i, MEMO_NOTCH_SCALE, opts, nu, mu);
      } else {
        (void)fz_beam_calibrate_notch(&m->beams[i], nu, mu[0]);
      }
    }
  } else if (rc >= 0 && opt && opt->section == FZ_SECTION_AUTO) {
    m->stiff /= 1.0 - mat->nu * mat->nu * section_phi(m, depth);
  }
  rc = rc < 0 ? rc : fz_model_check(m, err);
  builder_free(b);
  if (rc < 0) {
    fz_error_prefix(err, "hinge '%.64s': ", type->name);
    fz_model_free(m);
    return NULL;
  }
  return m;
}

void fz_model_free(fz_model *m) {
  if (!m)
    return;
  if (m->beams)
    for (int i = 0; i < m->nsplines; ++i)
      fz_beam_clear(&m->beams[i]);
  free(m->beams);
  free(m->off);
  free(m->cons);
  free(m->extra);
  if (m->user_data)
    for (int i = 0; i < m->nsplines; ++i)
      free(m->user_data[i]);
  free(m->user_data);
  free(m->params);
  free(m->mass_i);
  free(m->mass_j);
  free(m->mass_v);
  free(m->loads);
  free(m);
}

size_t fz_model_ndof(const fz_model *m) {
  return m->ndof;
}
size_t fz_model_nconstraints(const fz_model *m) {
  return m->nc;
}
int fz_model_spline_count(const fz_model *m) {
  return m->nsplines;
}
size_t fz_model_spline_offset(const fz_model *m, int i) {
  return m->off[i];
}
int fz_model_spline_ncontrol(const fz_model *m, int i) {
  return m->beams[i].n;
}
double fz_model_spline_length(const fz_model *m, int i) {
  return m->beams[i].L;
}
double fz_model_spline_thickness(const fz_model *m, int i, double s0) {
  return fz_beam_thickness(&m->beams[i], s0);
}
double fz_model_spline_EI(const fz_model *m, int i, double s0) {
  return m->stiff * fz_beam_bending_stiffness(&m->beams[i], s0);
}

void fz_model_spline_law_range(const fz_model *m, int i, double *f0,
                               double *f1) {
  const fz_beam *bm = &m->beams[i];
  *f0 = 0.0;
  *f1 = 1.0;
  if (bm->law_len > 0.0 && bm->L > 0.0) {
    /* (within the beam: an oblique root shortens it inside the law) */
    *f0 = fmax(0.0, bm->law_off / bm->L);
    *f1 = fmin(1.0, (bm->law_off + bm->law_len) / bm->L);
  }
}

void fz_model_spline_neck(const fz_model *m, int i, fz_spline_neck *out) {
  enum { N = 400 };
  const fz_beam *bm = &m->beams[i];
  double f0, f1, lo, len;
  int kmin = 0;
  fz_model_spline_law_range(m, i, &f0, &f1);
  lo = f0 * bm->L;
  len = (f1 - f0) * bm->L;
  out->tmin = HUGE_VAL;
  out->tmax = out->flex = 0.0;
  out->s_min = out->s_max = lo;
  out->length = len;
  for (int k = 0; k <= N; ++k) {
    const double s0 = lo + len * k / N, t = fz_beam_thickness(bm, s0);
    out->flex += (k == 0 || k == N ? 0.5 : 1.0) * len / N / (t * t * t);
    if (t < out->tmin) {
      out->tmin = t;
      out->s_min = s0;
      kmin = k;
    }
    if (t > out->tmax) {
      out->tmax = t;
      out->s_max = s0;
    }
  }
  out->rho = HUGE_VAL;
  if (out->tmax > 1.05 * out->tmin && kmin > 0 && kmin < N) {
    const double h = 1e-3 * len,
                 d2 = (fz_beam_thickness(bm, out->s_min + h) - 2.0 * out->tmin +
                       fz_beam_thickness(bm, out->s_min - h)) /
                      (h * h);
    if (d2 > 0.0)
      out->rho = 2.0 / d2;
  }
}
double fz_model_length_scale(const fz_model *m) {
  return m->lscale;
}
int fz_model_body_count(const fz_model *m) {
  return m->nbodies;
}
size_t fz_model_body_offset(const fz_model *m, int k) {
  return m->body_off + 3 * (size_t)(k - 1);
}
void fz_model_pivot(const fz_model *m, double p[2]) {
  p[0] = m->pivot[0];
  p[1] = m->pivot[1];
}

void fz_model_reference_state(const fz_model *m, double *q) {
  for (int i = 0; i < m->nsplines; ++i)
    fz_beam_reference(&m->beams[i], q + m->off[i]);
  q[m->body_off] = m->origin[0];
  q[m->body_off + 1] = m->origin[1];
  q[m->body_off + 2] = 0.0;
  for (int k = 2; k <= m->nbodies; ++k) {
    const size_t o = fz_model_body_offset(m, k);
    q[o] = m->extra[k - 2].origin[0];
    q[o + 1] = m->extra[k - 2].origin[1];
    q[o + 2] = 0.0;
  }
}

double fz_model_energy(const fz_model *m, const double *q) {
  double U = 0.0;
  for (int i = 0; i < m->nsplines; ++i)
    U += fz_beam_energy(&m->beams[i], q + m->off[i]);
  return m->stiff * U;
}

void fz_model_gradient(const fz_model *m, const double *q, double *g) {
  memset(g, 0, m->ndof * sizeof *g);
  for (int i = 0; i < m->nsplines; ++i)
    fz_beam_gradient_add(&m->beams[i], q + m->off[i], g + m->off[i]);
  for (size_t k = 0; k < m->ndof; ++k)
    g[k] *= m->stiff;
}

int fz_mat_ref_dense_init(fz_mat_ref *M, double *a, size_t n, size_t ld) {
  size_t *row = malloc((n + 1) * sizeof *row),
         *col = malloc((n + 1) * sizeof *col);
  if (!row || !col) {
    free(row);
    free(col);
    return -1;
  }
  for (size_t i = 0; i < n; ++i) {
    row[i] = i * ld;
    col[i] = i;
  }
  M->a = a;
  M->row = row;
  M->col = col;
  return 0;
}

void fz_mat_ref_dense_clear(fz_mat_ref *M) {
  free((size_t *)M->row);
  free((size_t *)M->col);
  M->row = M->col = NULL;
}

void fz_model_hessian(const fz_model *m, const double *q, double *H) {
  fz_mat_ref ref;
  if (fz_mat_ref_dense_init(&ref, H, m->ndof, m->ndof) < 0) {
    for (size_t i = 0; i < m->ndof * m->ndof; ++i)
      H[i] = NAN; /* out of memory: never a plausible matrix */
    return;
  }
  memset(H, 0, m->ndof * m->ndof * sizeof *H);
  for (int i = 0; i < m->nsplines; ++i)
    fz_beam_hessian_add(&m->beams[i], q + m->off[i], &ref, m->off[i], NULL);
  for (size_t k = 0; k < m->ndof * m->ndof; ++k)
    H[k] *= m->stiff;
  fz_mat_ref_dense_clear(&ref);
}

void fz_model_constraints(const fz_model *m, const double *q, double theta,
                          double *phi) {
  for (int k = 0; k < m->ncons; ++k)
    fz_constraint_eval(&m->cons[k], q, m->body_off, theta, NULL, phi, NULL);
}

/* Dense sinks. */
typedef struct dense_ctx {
  double *A;
  size_t ld, roff, coff;
  double sign;
} dense_ctx;

static void dense_jac(void *ctx, size_t row, size_t col, double v) {
  dense_ctx *d = ctx;
  d->A[(d->roff + row) * d->ld + d->coff + col] += d->sign * v;
}

static void dense_hess(void *ctx, size_t i, size_t j, double v) {
  dense_ctx *d = ctx;
  d->A[(d->roff + i) * d->ld + d->coff + j] += d->sign * v;
}

void fz_model_constraint_jacobian(const fz_model *m, const double *q,
                                  double *J) {
  dense_ctx d = {J, m->ndof, 0, 0, 1.0};
  fz_sink sink = {dense_jac, NULL, &d};
  memset(J, 0, m->nc * m->ndof * sizeof *J);
  for (int k = 0; k < m->ncons; ++k)
    fz_constraint_eval(&m->cons[k], q, m->body_off, 0.0, NULL, NULL, &sink);
}

void fz_model_constraint_hessian_add(const fz_model *m, const double *q,
                                     const double *lambda, double *H) {
  dense_ctx d = {H, m->ndof, 0, 0, 1.0};
  fz_sink sink = {NULL, dense_hess, &d};
  for (int k = 0; k < m->ncons; ++k)
    fz_constraint_eval(&m->cons[k], q, m->body_off, 0.0, lambda, NULL, &sink);
}

/* Jacobian entries into both off-diagonal blocks of K, negated. */
typedef struct kkt_ctx {
  const fz_mat_ref *K;
  double *F;
  const double *lambda;
  size_t ndof;
} kkt_ctx;

static void kkt_jac(void *ctx, size_t row, size_t col, double v) {
  kkt_ctx *k = ctx;
  if (k->K) {
    fz_mat_add(k->K, k->ndof + row, col, -v);
    fz_mat_add(k->K, col, k->ndof + row, -v);
  }
  if (k->F)
    k->F[col] -= v * k->lambda[row];
}

static void kkt_hess(void *ctx, size_t i, size_t j, double v) {
  kkt_ctx *k = ctx;
  fz_mat_add(k->K, i, j, -v);
}

void fz_model_kkt(const fz_model *m, const double *x, double theta, double *F,
                  const fz_mat_ref *K) {
  const size_t N = m->ndof + m->nc;
  const double *lambda = x + m->ndof;
  kkt_ctx kc = {K, F, lambda, m->ndof};
  fz_sink sink = {kkt_jac, K ? kkt_hess : NULL, &kc};

  if (F)
    memset(F, 0, N * sizeof *F);
  for (int i = 0; i < m->nsplines; ++i) {
    if (K)
      fz_beam_hessian_add(&m->beams[i], x + m->off[i], K, m->off[i],
                          F ? F + m->off[i] : NULL);
    else
      fz_beam_gradient_add(&m->beams[i], x + m->off[i], F + m->off[i]);
  }
  for (int k = 0; k < m->ncons; ++k)
    fz_constraint_eval(&m->cons[k], x, m->body_off, theta, lambda,
                       F ? F + m->ndof : NULL, &sink);
  fz_loads_kkt(m, x, F, K);
  if (F) /* second block is -Phi */
    for (size_t r = 0; r < m->nc; ++r)
      F[m->ndof + r] = -F[m->ndof + r];
}

/* Constraint entries times a vector: the constraint part of K v. */
typedef struct apply_ctx {
  const double *v;
  double *out;
  size_t ndof;
} apply_ctx;

static void apply_jac(void *ctx, size_t row, size_t col, double val) {
  apply_ctx *a = ctx;
  a->out[col] -= val * a->v[a->ndof + row];
  a->out[a->ndof + row] -= val * a->v[col];
}

static void apply_hess(void *ctx, size_t i, size_t j, double val) {
  apply_ctx *a = ctx;
  a->out[i] -= val * a->v[j];
}

void fz_model_kkt_dir(const fz_model *m, const double *x, const double *v,
                      double *d1, double *d2) {
  const size_t N = m->ndof + m->nc;
  const double *lambda = x + m->ndof;
  if (d1)
    memset(d1, 0, N * sizeof *d1);
  if (d2)
    memset(d2, 0, N * sizeof *d2);
  for (int i = 0; i < m->nsplines; ++i)
    fz_beam_directional_add(&m->beams[i], x + m->off[i], v + m->off[i],
                            d1 ? d1 + m->off[i] : NULL,
                            d2 ? d2 + m->off[i] : NULL);
  if (d1) {
    apply_ctx ac = {v, d1, m->ndof};
    fz_sink sink = {apply_jac, apply_hess, &ac};
    for (int k = 0; k < m->ncons; ++k)
      fz_constraint_eval(&m->cons[k], x, m->body_off, 0.0, lambda, NULL, &sink);
  }
  if (d2)
    for (int k = 0; k < m->ncons; ++k)
      fz_constraint_d2(&m->cons[k], x, m->body_off, lambda, v, v + m->ndof, d2,
                       d2 + m->ndof);
  fz_loads_dir(m, x, m->load_factor, v, d1, d2);
}

void fz_model_spline_point(const fz_model *m, const double *q, int i, double at,
                           double p[2]) {
  const fz_beam *bm = &m->beams[i];
  double d[3 * (FZ_BSPLINE_MAX_DEGREE + 1)];
  const double u = fz_beam_u_of_fraction(bm, at);
  const int first = fz_beam_basis(bm, u, 0, 0, d);
  p[0] = p[1] = 0.0;
  for (int j = 0; j <= bm->p; ++j) {
    double x, y;
    if (q) {
      x = q[m->off[i] + 2 * (first + j)];
      y = q[m->off[i] + 2 * (first + j) + 1];
    } else {
      x = bm->P0[2 * (first + j)];
      y = bm->P0[2 * (first + j) + 1];
    }
    p[0] += d[j] * x;
    p[1] += d[j] * y;
  }
}

void fz_model_reference_point(const fz_model *m, const double *q, double z[2]) {
  const double X = q[m->body_off], Y = q[m->body_off + 1],
               th = q[m->body_off + 2];
  const double c = cos(th), s = sin(th);
  z[0] = X + c * m->ref_body[0] - s * m->ref_body[1];
  z[1] = Y + s * m->ref_body[0] + c * m->ref_body[1];
}

void fz_model_frame_origin(const fz_model *m, const double *q, double o[2]) {
  o[0] = q[m->body_off];
  o[1] = q[m->body_off + 1];
}

/* ---- mass ---------------------------------------------------------------- */

/* Upper-triangle entries of the mass matrix as they come, merged later. */
typedef struct triplets {
  size_t n, cap;
  size_t *i, *j;
  double *v;
  size_t off;
  int failed;
} triplets;

static void triplet_add(void *ctx, size_t i, size_t j, double v) {
  triplets *t = ctx;
  if (t->failed)
    return;
  if (t->n == t->cap) {
    const size_t cap = t->cap ? 2 * t->cap : 1024;
    size_t *ni = realloc(t->i, cap * sizeof *ni);
    size_t *nj = ni ? realloc(t->j, cap * sizeof *nj) : NULL;
    double *nv = nj ? realloc(t->v, cap * sizeof *nv) : NULL;
    if (ni)
      t->i = ni;
    if (nj)
      t->j = nj;
    if (!nv) {
      t->failed = 1;
      return;
    }
    t->v = nv;
    t->cap = cap;
  }
  t->i[t->n] = t->off + i;
  t->j[t->n] = t->off + j;
  t->v[t->n++] = v;
}

int fz_model_set_mass(fz_model *m, double density, const fz_body2 *b2,
                      fz_error *err) {
  const size_t n = m->ndof;
  double mass, inertia;
  triplets t = {0};
  size_t *rowcnt = NULL, *start = NULL;
  size_t *ci = NULL;
  double *cv = NULL;
  int rc = 0;
  if (!(density > 0.0 && isfinite(density)))
    return fz_error_set(err, -1, "density %g t/mm^3 must be positive", density);
  /* Body 2: a block of the material, width x height x depth, centred on
   * the frame origin, unless mass and inertia are given. */
  mass =
      b2->mass >= 0.0 ? b2->mass : density * b2->width * b2->height * m->depth;
  inertia =
      b2->inertia >= 0.0
          ? b2->inertia
          : mass * (b2->width * b2->width + b2->height * b2->height) / 12.0;
  if (!isfinite(mass) || !isfinite(inertia))
    return fz_error_set(err, -1, "body 2: non-finite mass or inertia");
  m->body2_mass = mass;
  m->body2_inertia = inertia;
  /* In the solver's units (divided by E * depth, like the stiffness); the
   * beams are built with depth 1. */
  for (int i = 0; i < m->nsplines; ++i) {
    t.off = m->off[i];
    fz_beam_mass(&m->beams[i], density * m->depth / m->stiff, triplet_add, &t);
  }
  t.off = 0;
  triplet_add(&t, m->body_off, m->body_off, mass / m->stiff);
  triplet_add(&t, m->body_off + 1, m->body_off + 1, mass / m->stiff);
  triplet_add(&t, m->body_off + 2, m->body_off + 2, inertia / m->stiff);
  for (int k = 2; k <= m->nbodies; ++k) { /* the intermediate bodies' own */
    const size_t o = fz_model_body_offset(m, k);
    const fz_model_body *bd = &m->extra[k - 2];
    triplet_add(&t, o, o, bd->mass / m->stiff);
    triplet_add(&t, o + 1, o + 1, bd->mass / m->stiff);
    triplet_add(&t, o + 2, o + 2, bd->inertia / m->stiff);
  }
  /* Merge duplicates row by row: bucket the entries by row, then sum each
   * row's entries by column (few per row: a dense scratch row indexed by
   * column, reset after each row). */
  rowcnt = calloc(n + 1, sizeof *rowcnt);
  start = calloc(n + 1, sizeof *start);
  ci = malloc((t.n + 1) * sizeof *ci);
  cv = malloc((t.n + 1) * sizeof *cv);
  if (t.failed || !rowcnt || !start || !ci || !cv) {
    rc = fz_error_set(err, -1, "out of memory for the mass matrix");
    goto done;
  }
  for (size_t e = 0; e < t.n; ++e)
    ++rowcnt[t.i[e]];
  for (size_t r = 0; r < n; ++r)
    start[r + 1] = start[r] + rowcnt[r];
  memset(rowcnt, 0, (n + 1) * sizeof *rowcnt);
  for (size_t e = 0; e < t.n; ++e) {
    const size_t r = t.i[e], at = start[r] + rowcnt[r]++;
    ci[at] = t.j[e];
    cv[at] = t.v[e];
  }
  free(m->mass_i);
  free(m->mass_j);
  free(m->mass_v);
  m->mass_i = malloc((t.n + 1) * sizeof *m->mass_i);
  m->mass_j = malloc((t.n + 1) * sizeof *m->mass_j);
  m->mass_v = malloc((t.n + 1) * sizeof *m->mass_v);
  m->mass_nnz = 0;
  if (!m->mass_i || !m->mass_j || !m->mass_v) {
    rc = fz_error_set(err, -1, "out of memory for the mass matrix");
    goto done;
  }
  for (size_t r = 0; r < n; ++r) {
    const size_t e0 = start[r], e1 = start[r + 1];
    /* Insertion sort by column (a row has a few dozen entries), then sum
     * runs of equal columns. */
    for (size_t a = e0 + 1; a < e1; ++a)
      for (size_t c = a; c > e0 && ci[c] < ci[c - 1]; --c) {
        const size_t tc = ci[c];
        const double tv = cv[c];
        ci[c] = ci[c - 1];
        cv[c] = cv[c - 1];
        ci[c - 1] = tc;
        cv[c - 1] = tv;
      }
    for (size_t a = e0; a < e1;) {
      double v = 0.0;
      size_t c = ci[a];
      for (; a < e1 && ci[a] == c; ++a)
        v += cv[a];
      if (v != 0.0) {
        m->mass_i[m->mass_nnz] = r;
        m->mass_j[m->mass_nnz] = c;
        m->mass_v[m->mass_nnz++] = v;
      }
    }
  }
done:
  free(t.i);
  free(t.j);
  free(t.v);
  free(rowcnt);
  free(start);
  free(ci);
  free(cv);
  return rc;
}

void fz_model_mass_add(const fz_model *m, double scale, const fz_mat_ref *K) {
  for (size_t e = 0; e < m->mass_nnz; ++e) {
    const size_t i = m->mass_i[e], j = m->mass_j[e];
    fz_mat_add(K, i, j, scale * m->mass_v[e]);
    if (i != j)
      fz_mat_add(K, j, i, scale * m->mass_v[e]);
  }
}

void fz_model_mass_apply(const fz_model *m, const double *v, double *out) {
  for (size_t e = 0; e < m->mass_nnz; ++e) {
    const size_t i = m->mass_i[e], j = m->mass_j[e];
    out[i] += m->mass_v[e] * v[j];
    if (i != j)
      out[j] += m->mass_v[e] * v[i];
  }
}

double fz_model_kinetic_energy(const fz_model *m, const double *v) {
  double T = 0.0;
  for (size_t e = 0; e < m->mass_nnz; ++e) {
    const size_t i = m->mass_i[e], j = m->mass_j[e];
    T += (i == j ? 0.5 : 1.0) * m->mass_v[e] * v[i] * v[j];
  }
  return m->stiff * T;
}

/* ---- the KKT pattern ------------------------------------------------------
 */

/* Pairs (i, j) of structural non-zeros found through the constraint sink. */
typedef struct pairs {
  size_t n, cap;
  size_t (*p)[2];
  size_t ndof;
  int failed;
} pairs;

static void pair_add(pairs *ps, size_t i, size_t j) {
  if (ps->failed)
    return;
  if (ps->n == ps->cap) {
    const size_t cap = ps->cap ? 2 * ps->cap : 256;
    size_t(*np)[2] = realloc(ps->p, cap * sizeof *np);
    if (!np) {
      ps->failed = 1;
      return;
    }
    ps->p = np;
    ps->cap = cap;
  }
  ps->p[ps->n][0] = i;
  ps->p[ps->n++][1] = j;
}

/* The sinks report every basis function of a site, also those that
 * vanish there (at a spline's end all but one or two do): only non-zero
 * values count, at states where no value vanishes by accident. */
static void pattern_jac(void *ctx, size_t row, size_t col, double v) {
  pairs *ps = ctx;
  if (v == 0.0)
    return;
  pair_add(ps, ps->ndof + row, col);
  pair_add(ps, col, ps->ndof + row);
}

static void pattern_hess(void *ctx, size_t i, size_t j, double v) {
  if (v == 0.0)
    return;
  pair_add(ctx, i, j);
  pair_add(ctx, j, i);
}

static int cmp_pair(const void *a, const void *b) {
  const size_t *x = a, *y = b;
  if (x[0] != y[0])
    return (x[0] > y[0]) - (x[0] < y[0]);
  return (x[1] > y[1]) - (x[1] < y[1]);
}

/* The structural non-zeros of the KKT matrix, both triangles and the
 * diagonal, as CSR, found from the structure alone (no matrix is formed):
 * a beam couples the control points that share a knot span (its stiffness
 * and its mass), the constraints couple the non-zero entries their sink
 * reports at two perturbed states with random multipliers (their zeros
 * are the basis functions that vanish at a site, whatever the state; a
 * value that vanishes at one state by accident does not at the other),
 * and body 2's mass is diagonal. */
static int kkt_pattern(const fz_model *m, size_t **rowptr_out,
                       size_t **col_out) {
  const size_t n = m->ndof, N = n + m->nc;
  size_t *lo = malloc(N * sizeof *lo), *hi = malloc(N * sizeof *hi);
  size_t *rowptr = calloc(N + 1, sizeof *rowptr), *col = NULL;
  double *x = calloc(N, sizeof *x);
  pairs ps = {0, 0, NULL, n, 0};
  int rc = -1;
  if (!lo || !hi || !rowptr || !x)
    goto done;
  /* Beam rows: the contiguous range of dofs of the control points that
   * share a span with the row's. */
  for (size_t r = 0; r < N; ++r) {
    lo[r] = r;
    hi[r] = r;
  }
  for (int i = 0; i < m->nsplines; ++i) {
    const fz_beam *bm = &m->beams[i];
    int prev = -1;
    for (int g = 0; g < bm->ngauss; ++g) {
      const int f = bm->gp[g].first;
      if (f == prev)
        continue;
      prev = f;
      for (int a = f; a <= f + bm->p; ++a)
        for (int c = 0; c < 2; ++c) {
          const size_t r = m->off[i] + 2 * (size_t)a + (size_t)c;
          const size_t l = m->off[i] + 2 * (size_t)f,
                       h = m->off[i] + 2 * (size_t)(f + bm->p) + 1;
          if (l < lo[r])
            lo[r] = l;
          if (h > hi[r])
            hi[r] = h;
        }
    }
  }
  /* Constraint entries, sorted and unique. */
  {
    fz_sink sink = {pattern_jac, pattern_hess, &ps};
    unsigned long seed = 2385;
    for (int trial = 0; trial < 2; ++trial) {
      fz_model_reference_state(m, x);
      for (size_t r = 0; r < N; ++r) {
        double u;
        seed = seed * 6364136223846793005UL + 1442695040888963407UL;
        u = (double)(seed >> 11) / 9007199254740992.0 - 0.5;
        x[r] = r < n ? x[r] + 1e-2 * m->lscale * u : 1.0 + u;
      }
      for (int k = 0; k < m->ncons; ++k)
        fz_constraint_eval(&m->cons[k], x, m->body_off, 0.3, x + n, NULL,
                           &sink);
    }
    /* Body 2's own block, whole, under loads: their geometric stiffness
     * couples its angle with its position (loads.c). (Only then: the
     * entries change the ordering, and with it the rounding.) */
    if (m->nloads > 0)
      for (size_t a = 0; a < 3; ++a)
        for (size_t c = 0; c < 3; ++c)
          pair_add(&ps, m->body_off + a, m->body_off + c);
  }
  if (ps.failed)
    goto done;
  qsort(ps.p, ps.n, sizeof *ps.p, cmp_pair);
  /* Two passes: count, then fill; a row is its range merged with its
   * constraint entries outside the range. */
  for (int pass = 0; pass < 2; ++pass) {
    size_t e = 0, w = 0;
    for (size_t r = 0; r < N; ++r) {
      size_t cnt = hi[r] - lo[r] + 1, c;
      if (pass)
        for (c = lo[r]; c <= hi[r]; ++c)
          col[w + c - lo[r]] = c;
      for (; e < ps.n && ps.p[e][0] == r; ++e) {
        const size_t j = ps.p[e][1];
        if ((j >= lo[r] && j <= hi[r]) ||
            (e > 0 && ps.p[e - 1][0] == r && ps.p[e - 1][1] == j))
          continue;
        if (pass)
          col[w + cnt] = j;
        ++cnt;
      }
      if (pass)
        w += cnt;
      else
        rowptr[r + 1] = rowptr[r] + cnt;
    }
    if (!pass && !(col = malloc((rowptr[N] + 1) * sizeof *col)))
      goto done;
  }
  rc = 0;
done:
  free(lo);
  free(hi);
  free(x);
  free(ps.p);
  if (rc < 0) {
    free(rowptr);
    free(col);
    rowptr = col = NULL;
  }
  *rowptr_out = rowptr;
  *col_out = col;
  return rc;
}

struct fz_kkt *fz_model_kkt_workspace(const fz_model *m) {
  size_t *rowptr, *col;
  fz_kkt *k;
  if (kkt_pattern(m, &rowptr, &col) < 0)
    return NULL;
  k = fz_kkt_new(m->ndof + m->nc, rowptr, col);
  free(rowptr);
  free(col);
  return k;
}

int fz_model_body2_mass(const fz_model *m, double *mass, double *inertia) {
  if (!m || !(m->body2_mass >= 0.0))
    return -1;
  *mass = m->body2_mass;
  *inertia = m->body2_inertia;
  return 0;
}
