/* The largest surface strain of a model's beams: |eps| + |kappa| t / 2 over
 * the reference arc length, maximised inside the spans (not taken at the
 * Gauss points): a few samples per span find the best spans, and Brent's
 * method (golden sections with parabolic steps) the maximum in them.
 *
 * At an equilibrium the strains come from the section forces, not from
 * the spline's second derivative: a beam is loaded only at its constraint
 * sites, so the part beyond a section is in equilibrium under the
 * constraint forces acting on it (Phi_q^T lambda, whose resultant force
 * and moment the control points give exactly), and the section carries
 * N = F . t and M = sum (M0 - r x F). Then eps = N / EA and
 * kappa = M / EI are as accurate as the multipliers and the positions
 * (1e-10), where the spline's curvature is only as accurate as its
 * discretisation (7e-7 for the converged leaf, whose exact curvature is
 * constant). */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include "model_internal.h"

/* Most constraint sites on one spline. */
#define MAX_LOADS 32

/* The constraint forces on one spline: resultant and moment (about the
 * origin) of each constraint's generalised forces, and its site. */
typedef struct loads {
  int n;
  double u[MAX_LOADS];
  double F[MAX_LOADS][2], M0[MAX_LOADS];
} loads;

typedef struct load_ctx {
  const double *P, *lambda;
  size_t off, ndof; /* the spline's coordinates in q */
  double F[2], M0;
} load_ctx;

static void load_jac(void *ctx, size_t row, size_t col, double v) {
  load_ctx *c = ctx;
  if (col >= c->off && col < c->off + c->ndof) {
    const size_t j = (col - c->off) / 2, a = (col - c->off) % 2;
    const double f = v * c->lambda[row];
    c->F[a] += f;
    /* P x f = Px fy - Py fx */
    c->M0 += a ? c->P[2 * j] * f : -c->P[2 * j + 1] * f;
  }
}

static void spline_loads(const fz_model *m, const double *q,
                         const double *lambda, int i, loads *L) {
  const fz_beam *bm = &m->beams[i];
  L->n = 0;
  for (int k = 0; k < m->ncons && L->n < MAX_LOADS; ++k) {
    const fz_constraint *c = &m->cons[k];
    const int two = c->type == FZ_C_POINT || c->type == FZ_C_ANGLE;
    const int on1 = c->type != FZ_C_DRIVE && c->s1.spline == i;
    const int on2 = two && c->s2.spline == i;
    load_ctx lc = {q + m->off[i],     lambda,     m->off[i],
                   2 * (size_t)bm->n, {0.0, 0.0}, 0.0};
    fz_sink sink = {load_jac, NULL, &lc};
    if (on1 == on2)
      continue; /* not on this spline, or internal to it (continuity) */
    fz_constraint_eval(c, q, m->body_off, 0.0, lambda, NULL, &sink);
    L->u[L->n] = on1 ? c->s1.u : c->s2.u;
    L->F[L->n][0] = lc.F[0];
    L->F[L->n][1] = lc.F[1];
    L->M0[L->n] = lc.M0;
    ++L->n;
  }
}

/* Section forces at u (just before u when @p left, else just after) from
 * the loads beyond it: the sites after u, and those at u when the section
 * is just before it. */
static void section_forces(const loads *L, double u, int left,
                           const double r[2], double F[2], double *M) {
  F[0] = F[1] = *M = 0.0;
  for (int k = 0; k < L->n; ++k)
    if (L->u[k] > u || (L->u[k] == u && left)) {
      F[0] += L->F[k][0];
      F[1] += L->F[k][1];
      *M += L->M0[k] - (r[0] * L->F[k][1] - r[1] * L->F[k][0]);
    }
}

/* eps and kappa at u from the section forces (the beams are built with
 * E = 1 and their depth factor: EA = f t, EI = f t^3 / 12). */
static void recover(const fz_beam *bm, const loads *L, fz_beam_strain *s,
                    double u, int left) {
  double F[2], M;
  const double tx = s->n[1], ty = -s->n[0]; /* the unit tangent */
  section_forces(L, u, left, s->x, F, &M);
  /* The loads on the part beyond the section pull it along the tangent
   * (N > 0: tension) and turn it counter-clockwise (M > 0: bent to the left,
   * the sign of the spline's own curvature). */
  s->eps = (F[0] * tx + F[1] * ty) / (bm->depth * s->t);
  s->kappa = M / (bm->depth * s->t * s->t * s->t / 12.0);
}

/* Candidates refined, at most, and how close to the best a candidate's
 * estimate must come to be refined at all (the parabolic estimates are far
 * better than that). */
#define CANDIDATES 4
/* Beams whose constraint forces are kept between the search and the
 * refinement. */
#define MAX_BEAMS_LOADED 16
#define REFINE_MARGIN 1e-4
/* The refinement stops when a parabolic step moves less than this part of
 * the bracket (the value is then exact to its square) or after so many
 * evaluations. */
#define REFINE_TOL 1e-8
#define REFINE_MAXIT 40

/* The largest strain of either surface at u: from the section forces when
 * @p L is given (an equilibrium), else from the spline. */
static double surface_strain(const loads *L, fz_beam_strain *s, double F,
                             double kt) {
  if (!L) /* the moment is EI kappa, and the stress that of the section's M */
    s->kappa /= F;
  /* The surface's bending strain with its concentration (model.notch:
   * elasticity; F = kt = 1 otherwise). */
  return fabs(s->eps) + 0.5 * fabs(s->kappa) * s->t * kt;
}

static double surface(const fz_beam *bm, const double *P, const loads *L,
                      double u, int left, fz_beam_strain *st) {
  fz_beam_strain s;
  double f;
  fz_beam_strain_at(bm, P, u, left, L == NULL, &s);
  if (L)
    recover(bm, L, &s, u, left);
  {
    double F, kt;
    fz_beam_notch_at(bm, s.s0, &F, &kt);
    f = surface_strain(L, &s, F, kt);
  }
  if (st)
    *st = s;
  return f;
}

/* One point of the search along a beam: a table sample, or either side of
 * an interior constraint site (where the section forces jump). */
typedef struct point {
  double u, f;
  int left;
  int cut; /* a jump between the previous point and this one */
} point;

/* A local maximum of the points, with its neighbours in its segment
 * (ua = u or ub = u at a segment end). */
typedef struct candidate {
  int beam;
  double est; /* estimated maximum (the parabola through the three) */
  double ua, fa, u, f, ub, fb;
  int left;
} candidate;

/* Safeguarded successive parabolic interpolation for the maximum of
 * surface() in the bracket a < m < b with f(m) >= f(a), f(b): superlinear
 * on a smooth peak, golden sections when a step misbehaves. */
static double refine(const fz_beam *bm, const double *P, const loads *L,
                     double a, double fa, double m, double fm, double b,
                     double fb, double *u_out) {
  const double cg = 0.3819660112501051; /* (3 - sqrt 5) / 2 */
  const double tol = REFINE_TOL * (b - a);
  for (int it = 0; it < REFINE_MAXIT && b - a > 2.0 * tol; ++it) {
    const double da = m - a, db = m - b;
    const double num = da * da * (fm - fb) - db * db * (fm - fa);
    const double den = da * (fm - fb) - db * (fm - fa);
    double v = den != 0.0 ? m - 0.5 * num / den : NAN, fv;
    const int parabolic = isfinite(v) && v > a + tol && v < b - tol;
    if (parabolic && fabs(v - m) < tol)
      break; /* converged: the vertex is where we are */
    if (!parabolic || fabs(v - m) < tol)
      v = m - a > b - m ? m - cg * (m - a) : m + cg * (b - m);
    fv = surface(bm, P, L, v, 0, NULL);
    if (fv > fm) {
      if (v < m) {
        b = m;
        fb = fm;
      } else {
        a = m;
        fa = fm;
      }
      m = v;
      fm = fv;
    } else if (v < m) {
      a = v;
      fa = fv;
    } else {
      b = v;
      fb = fv;
    }
  }
  *u_out = m;
  return fm;
}

/* The points of beam @p bm in increasing u, with the sides of the interior
 * constraint sites of @p L; returns their number (at most the table's plus
 * two per site). */
static int beam_points(const fz_beam *bm, const double *P, const loads *L,
                       point *pt) {
  double site[MAX_LOADS];
  int nsite = 0, np = 0, next = 0;
  for (int k = 0; L && k < L->n; ++k)
    if (L->u[k] > 0.0 && L->u[k] < 1.0) {
      int at = nsite++;
      while (at > 0 && site[at - 1] > L->u[k]) { /* sorted, small */
        site[at] = site[at - 1];
        --at;
      }
      site[at] = L->u[k];
    }
  for (int k = 0; k < bm->nsamples; ++k) {
    const fz_beam_sample *sm = &bm->samples[k];
    fz_beam_strain st;
    int cut = k > 0 && bm->samples[k - 1].u == sm->u; /* a C0 break */
    /* Sites before this sample: both sides evaluated (where the table has
     * no point on a side already). */
    while (next < nsite && site[next] <= sm->u) {
      const double us = site[next++];
      const int on = us == sm->u;
      if (next > 1 && site[next - 2] == us)
        continue; /* two constraints at one site */
      if (!(on && sm->left)) {
        pt[np].u = us;
        pt[np].left = 1;
        pt[np].f = surface(bm, P, L, us, 1, NULL);
        pt[np].cut = 0;
        ++np;
      }
      if (!on) {
        pt[np].u = us;
        pt[np].left = 0;
        pt[np].f = surface(bm, P, L, us, 0, NULL);
        pt[np].cut = 1;
        ++np;
      } else {
        cut = !sm->left;
      }
    }
    fz_beam_strain_sample(bm, P, k, L == NULL, &st);
    if (L)
      recover(bm, L, &st, sm->u, sm->left);
    pt[np].u = sm->u;
    pt[np].left = sm->left;
    pt[np].f = surface_strain(L, &st, sm->F, sm->kt);
    pt[np].cut = cut;
    ++np;
  }
  return np;
}

/* Keep the CANDIDATES best estimates, sorted. */
static void keep(candidate *best, int *n, const candidate *c) {
  int at;
  if (*n == CANDIDATES && !(c->est > best[*n - 1].est))
    return;
  at = *n < CANDIDATES ? (*n)++ : CANDIDATES - 1;
  while (at > 0 && best[at - 1].est < c->est) {
    best[at] = best[at - 1];
    --at;
  }
  best[at] = *c;
}

int fz_model_strain_peak(const fz_model *m, const double *q,
                         const double *lambda, fz_strain_peak *peak) {
  candidate best[CANDIDATES];
  loads Lb[MAX_BEAMS_LOADED];
  int nbest = 0, maxpts = 0;
  point *pt;
  peak->strain = -1.0;
  peak->beam = -1;
  peak->s0 = NAN;
  for (int i = 0; i < m->nsplines; ++i)
    if (m->beams[i].nsamples + 2 * MAX_LOADS > maxpts)
      maxpts = m->beams[i].nsamples + 2 * MAX_LOADS;
  if (!(pt = malloc((size_t)maxpts * sizeof *pt)))
    return -1;
  /* Every beam's local maxima of the points, estimated by parabolas. */
  for (int i = 0; i < m->nsplines; ++i) {
    const fz_beam *bm = &m->beams[i];
    const double *P = q + m->off[i];
    const loads *L = NULL;
    int np;
    if (lambda) {
      L = &Lb[i < MAX_BEAMS_LOADED ? i : 0];
      spline_loads(m, q, lambda, i, (loads *)L);
    }
    np = beam_points(bm, P, L, pt);
    for (int k = 0; k < np; ++k) {
      const int has_a = k > 0 && !pt[k].cut,
                has_b = k + 1 < np && !pt[k + 1].cut;
      candidate c;
      if ((has_a && pt[k - 1].f > pt[k].f) ||
          (has_b && pt[k + 1].f > pt[k].f) || !isfinite(pt[k].f))
        continue;
      c.beam = i;
      c.u = pt[k].u;
      c.f = pt[k].f;
      c.left = pt[k].left;
      c.ua = has_a ? pt[k - 1].u : c.u;
      c.fa = has_a ? pt[k - 1].f : c.f;
      c.ub = has_b ? pt[k + 1].u : c.u;
      c.fb = has_b ? pt[k + 1].f : c.f;
      c.est = c.f;
      if (has_a && has_b) {
        const double da = c.u - c.ua, db = c.u - c.ub;
        const double num = da * da * (c.f - c.fb) - db * db * (c.f - c.fa);
        const double den = da * (c.f - c.fb) - db * (c.f - c.fa);
        if (den != 0.0) {
          /* The vertex's value: f - (num/den)^2 / 4 * curvature term. */
          const double v = c.u - 0.5 * num / den;
          const double fa = c.fa, fm = c.f, fb = c.fb;
          const double la = (v - c.u) * (v - c.ub) /
                            ((c.ua - c.u) * (c.ua - c.ub)),
                       lm = (v - c.ua) * (v - c.ub) /
                            ((c.u - c.ua) * (c.u - c.ub)),
                       lb = (v - c.ua) * (v - c.u) /
                            ((c.ub - c.ua) * (c.ub - c.u));
          const double e = la * fa + lm * fm + lb * fb;
          if (isfinite(e) && e > c.est)
            c.est = e;
        }
      }
      keep(best, &nbest, &c);
    }
  }
  free(pt);
  /* Refine the best, and any other whose estimate comes close to it. */
  for (int r = 0; r < nbest; ++r) {
    const candidate *c = &best[r];
    const fz_beam *bm = &m->beams[c->beam];
    const double *P = q + m->off[c->beam];
    const loads *L = NULL;
    double f = c->f, u = c->u;
    int left = c->left;
    if (r > 0 && c->est < peak->strain * (1.0 - REFINE_MARGIN))
      break;
    if (lambda) {
      /* The loads of the beam, kept when there were not too many beams. */
      L = &Lb[c->beam < MAX_BEAMS_LOADED ? c->beam : 0];
      if (c->beam >= MAX_BEAMS_LOADED || m->nsplines > MAX_BEAMS_LOADED)
        spline_loads(m, q, lambda, c->beam, (loads *)L);
    }
    if (c->ua < c->u && c->u < c->ub &&
        !(c->fa >= c->f * (1.0 - 1e-14) && c->fb >= c->f * (1.0 - 1e-14))) {
      /* (Flat to rounding, as a leaf under a pure moment: nothing to
       * refine.) */
      f = refine(bm, P, L, c->ua, c->fa, c->u, c->f, c->ub, c->fb, &u);
      left = 0;
    } else if (c->ua < c->u || c->u < c->ub) {
      /* At a segment end: the maximum is there, unless the strain rises
       * into the interval first (then it is bracketed). */
      const double o = c->ua < c->u ? c->ua : c->ub,
                   fo = c->ua < c->u ? c->fa : c->fb;
      const double mid = 0.5 * (c->u + o);
      const double fmid = surface(bm, P, L, mid, 0, NULL);
      if (fmid > c->f) {
        double uu;
        const double fr =
            o < c->u ? refine(bm, P, L, o, fo, mid, fmid, c->u, c->f, &uu)
                     : refine(bm, P, L, c->u, c->f, mid, fmid, o, fo, &uu);
        if (fr > f) {
          f = fr;
          u = uu;
          left = 0;
        }
      }
    }
    if (f > peak->strain) {
      fz_beam_strain st;
      surface(bm, P, L, u, left, &st);
      peak->strain = f;
      peak->beam = c->beam;
      peak->s0 = st.s0;
    }
  }
  return isfinite(peak->strain) && peak->beam >= 0 ? 0 : -1;
}

double fz_model_E(const fz_model *m) {
  return m->stiff / m->depth;
}

const char *fz_model_spline_label(const fz_model *m, int i) {
  return m->beams[i].label;
}

int fz_model_spline_end_held(const fz_model *m, int i, int end) {
  const double u = end == FZ_START ? 0.0 : 1.0;
  for (int k = 0; k < m->ncons; ++k) {
    const fz_constraint *c = &m->cons[k];
    const int two = c->type == FZ_C_POINT || c->type == FZ_C_ANGLE;
    if (c->type == FZ_C_DRIVE)
      continue;
    if ((c->s1.spline == i && c->s1.u == u) ||
        (two && c->s2.spline == i && c->s2.u == u))
      return 1;
  }
  return 0;
}

/* The section at fraction @p at, the constraint forces @p L given (or
 * NULL: the spline's own curvature). */
static void section(const fz_model *m, const double *q, const loads *L, int i,
                    double at, fz_spline_state *out) {
  const fz_beam *bm = &m->beams[i];
  const double u = fz_beam_u_of_fraction(bm, at);
  fz_beam_strain s;
  double F, kt;
  fz_beam_strain_at(bm, q + m->off[i], u, at >= 1.0, L == NULL, &s);
  if (L)
    recover(bm, L, &s, u, at >= 1.0);
  fz_beam_notch_at(bm, s.s0, &F, &kt);
  if (!L) /* as in surface_strain */
    s.kappa /= F;
  out->s0 = s.s0;
  out->eps = s.eps;
  out->kappa = s.kappa;
  out->thickness = s.t;
  for (int k = 0; k < 2; ++k) {
    out->x[k] = s.x[k];
    out->top[k] = s.x[k] + 0.5 * s.t * s.n[k];
    out->bottom[k] = s.x[k] - 0.5 * s.t * s.n[k];
  }
  /* the surfaces' bending stress with its concentration */
  out->stress_top = fz_model_E(m) * (s.eps - 0.5 * kt * s.kappa * s.t);
  out->stress_bottom = fz_model_E(m) * (s.eps + 0.5 * kt * s.kappa * s.t);
}

void fz_model_spline_strain(const fz_model *m, const double *q,
                            const double *lambda, int i, double at,
                            fz_spline_state *out) {
  fz_model_spline_sections(m, q, lambda, i, 1, &at, out);
}

void fz_model_spline_sections(const fz_model *m, const double *q,
                              const double *lambda, int i, int n,
                              const double *at, fz_spline_state *out) {
  loads L;
  if (lambda)
    spline_loads(m, q, lambda, i, &L); /* once for all the sections */
  for (int k = 0; k < n; ++k)
    section(m, q, lambda ? &L : NULL, i, at[k], &out[k]);
}

int fz_model_body_outline(const fz_model *m, const double *q, int body,
                          double seg[2][2]) {
  /* The clamp points on the body, where they are in @p q, and the edge
   * vector of a clamp (for a body held at one point). */
  double pts[32][2], edge[2] = {0.0, 0.0}, tend = 0.0;
  int n = 0, have_edge = 0;
  const double th = q[m->body_off + 2], c = cos(th), s = sin(th);
  for (int k = 0; k < m->ncons && n < 32; ++k) {
    const fz_constraint *cn = &m->cons[k];
    double v[2];
    if (cn->body != body ||
        (cn->type != FZ_C_BODY_POINT && cn->type != FZ_C_BODY_ORTHO))
      continue;
    double r[2] = {cn->r[0], cn->r[1]};
    if (cn->type == FZ_C_BODY_POINT && cn->s1.spline >= 0 &&
        cn->s1.spline < m->nsplines) {
      /* Elastic junctions weld the beam inside the body, its extension
       * beyond the body's edge: draw the edge where the law ends. */
      const fz_beam *bm = &m->beams[cn->s1.spline];
      if (bm->law_len > 0.0) {
        const int start = cn->s1.u < 0.5;
        const double e =
            start ? bm->law_off : bm->L - bm->law_off - bm->law_len;
        double x[2], tg[2];
        fz_beam_exact_point(bm, start ? 0.0 : 1.0, x, tg);
        r[0] += (start ? e : -e) * tg[0];
        r[1] += (start ? e : -e) * tg[1];
      }
    }
    v[0] = body ? c * r[0] - s * r[1] : r[0];
    v[1] = body ? s * r[0] + c * r[1] : r[1];
    if (cn->type == FZ_C_BODY_ORTHO) {
      if (!have_edge) {
        edge[0] = v[0];
        edge[1] = v[1];
        have_edge = 1;
      }
      continue;
    }
    if (cn->s1.spline >= 0 && cn->s1.spline < m->nsplines) {
      /* The beam's thickness where it meets the body: the edge must
       * reach beyond the beam's surfaces (a notch's ends are thick). */
      const int i = cn->s1.spline;
      tend = fmax(tend, fz_model_spline_thickness(
                            m, i, cn->s1.u * fz_model_spline_length(m, i)));
    }
    pts[n][0] = v[0] + (body ? q[m->body_off] : 0.0);
    pts[n][1] = v[1] + (body ? q[m->body_off + 1] : 0.0);
    ++n;
  }
  if (n == 0)
    return -1;
  {
    /* Along the line through the points (or the edge at one point), from
     * the first to the last projection, a quarter of the hinge beyond. */
    double d[2] = {edge[0], edge[1]}, lo = 0.0, hi = 0.0, len;
    const double ext = fmax(0.25 * m->lscale, 0.5 * tend + 0.1 * m->lscale);
    for (int i = 1; i < n; ++i) {
      const double dx = pts[i][0] - pts[0][0], dy = pts[i][1] - pts[0][1];
      if (hypot(dx, dy) > hypot(d[0], d[1]) * 1e-9 + 1e-12 * m->lscale &&
          hypot(dx, dy) > 1e-9 * m->lscale) {
        d[0] = dx;
        d[1] = dy;
      }
    }
    len = hypot(d[0], d[1]);
    if (!(len > 0.0))
      return -1;
    d[0] /= len;
    d[1] /= len;
    for (int i = 0; i < n; ++i) {
      const double t =
          (pts[i][0] - pts[0][0]) * d[0] + (pts[i][1] - pts[0][1]) * d[1];
      lo = fmin(lo, t);
      hi = fmax(hi, t);
    }
    seg[0][0] = pts[0][0] + (lo - ext) * d[0];
    seg[0][1] = pts[0][1] + (lo - ext) * d[1];
    seg[1][0] = pts[0][0] + (hi + ext) * d[0];
    seg[1][1] = pts[0][1] + (hi + ext) * d[1];
  }
  return 0;
}
