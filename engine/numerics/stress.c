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
 * E = depth = 1: EA = t, EI = t^3 / 12). */
static void recover(const fz_beam *bm, const loads *L, fz_beam_strain *s,
                    double u, int left) {
  double F[2], M;
  const double tx = s->n[1], ty = -s->n[0]; /* the unit tangent */
  section_forces(L, u, left, s->x, F, &M);
  /* The loads on the part beyond the section pull it along the tangent
   * (N > 0: tension) and turn it counter-clockwise (M > 0: bent to the left,
   * the sign of the spline's own curvature). */
  s->eps = (F[0] * tx + F[1] * ty) / s->t;
  s->kappa = M / (s->t * s->t * s->t / 12.0);
}

/* Samples per knot span to bracket the maximum, and the spans refined. */
#define SAMPLES 6
#define REFINE 3
/* Brent's tolerance on the parameter (relative to the span); the maximum
 * of a smooth peak is flat, so its place is known to about the square
 * root of the rounding of the strain anyway. */
#define BRENT_TOL 1e-12
#define BRENT_MAXIT 100

/* The largest strain of either surface at u: from the section forces when
 * @p L is given (an equilibrium), else from the spline. */
static double surface(const fz_beam *bm, const double *P, const loads *L,
                      double u, int left, fz_beam_strain *st) {
  fz_beam_strain s;
  fz_beam_strain_at(bm, P, u, left, &s);
  if (L)
    recover(bm, L, &s, u, left);
  if (st)
    *st = s;
  return fabs(s.eps) + 0.5 * fabs(s.kappa) * s.t;
}

/* Brent's maximisation of surface() on [a, b] from the bracket point x. */
static double brent_max(const fz_beam *bm, const double *P, const loads *L,
                        double a, double b, double x, double *fx_out) {
  const double cg = 0.3819660112501051; /* (3 - sqrt 5) / 2 */
  const double tol = BRENT_TOL * (b - a);
  double w = x, v = x, fx = -surface(bm, P, L, x, 0, NULL), fw = fx, fv = fx;
  double d = 0.0, e = 0.0;
  for (int it = 0; it < BRENT_MAXIT; ++it) {
    const double xm = 0.5 * (a + b), tol1 = tol + 1e-16 * fabs(x),
                 tol2 = 2.0 * tol1;
    double u, fu;
    if (fabs(x - xm) <= tol2 - 0.5 * (b - a))
      break;
    if (fabs(e) > tol1) { /* parabolic step through x, w, v */
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw),
             p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0)
        p = -p;
      q = fabs(q);
      if (fabs(p) < fabs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        u = x + d;
        if (u - a < tol2 || b - u < tol2)
          d = x < xm ? tol1 : -tol1;
      } else {
        e = (x < xm ? b : a) - x;
        d = cg * e;
      }
    } else {
      e = (x < xm ? b : a) - x;
      d = cg * e;
    }
    u = fabs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    fu = -surface(bm, P, L, u, 0, NULL);
    if (fu <= fx) {
      if (u < x)
        b = x;
      else
        a = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      if (u < x)
        a = u;
      else
        b = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  *fx_out = -fx;
  return x;
}

int fz_model_strain_peak(const fz_model *m, const double *q,
                         const double *lambda, fz_strain_peak *peak) {
  peak->strain = -1.0;
  peak->beam = -1;
  peak->s0 = NAN;
  for (int i = 0; i < m->nsplines; ++i) {
    const fz_beam *bm = &m->beams[i];
    const double *P = q + m->off[i];
    loads Lb, *L = NULL;
    if (lambda) {
      spline_loads(m, q, lambda, i, &Lb);
      L = &Lb;
    }
    /* The best sample of every span, and the REFINE best spans. */
    double best[REFINE][3]; /* value, u of the sample, span index */
    int nbest = 0;
    for (int k = bm->p; k < bm->n; ++k) {
      const double u0 = bm->knots[k], u1 = bm->knots[k + 1];
      double fmax = -1.0, umax = u0;
      if (!(u1 > u0))
        continue;
      for (int j = 0; j <= SAMPLES; ++j) {
        const double u = u0 + (u1 - u0) * j / SAMPLES;
        /* The span's own side of a break at its ends. */
        const double f = surface(bm, P, L, u, j == SAMPLES, NULL);
        if (f > fmax) {
          fmax = f;
          umax = u;
        }
      }
      /* Keep the REFINE largest, sorted. */
      if (nbest < REFINE || fmax > best[nbest - 1][0]) {
        int at = nbest < REFINE ? nbest++ : REFINE - 1;
        while (at > 0 && best[at - 1][0] < fmax) {
          best[at][0] = best[at - 1][0];
          best[at][1] = best[at - 1][1];
          best[at][2] = best[at - 1][2];
          --at;
        }
        best[at][0] = fmax;
        best[at][1] = umax;
        best[at][2] = k;
      }
    }
    for (int r = 0; r < nbest; ++r) {
      const int k = (int)best[r][2];
      const double u0 = bm->knots[k], u1 = bm->knots[k + 1];
      const double h = (u1 - u0) / SAMPLES;
      /* The bracket around the best sample, inside the span. */
      const double a = fmax(u0, best[r][1] - h), b = fmin(u1, best[r][1] + h);
      double f = best[r][0], u = best[r][1];
      if (b > a) {
        double fb;
        const double ub = brent_max(bm, P, L, a, b, u, &fb);
        if (fb > f) {
          f = fb;
          u = ub;
        }
      }
      if (f > peak->strain) {
        fz_beam_strain st;
        surface(bm, P, L, u, u >= u1, &st);
        peak->strain = f;
        peak->beam = i;
        peak->s0 = st.s0;
      }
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

void fz_model_spline_strain(const fz_model *m, const double *q,
                            const double *lambda, int i, double at,
                            fz_spline_state *out) {
  const fz_beam *bm = &m->beams[i];
  const double u = fz_beam_u_of_fraction(bm, at);
  fz_beam_strain s;
  fz_beam_strain_at(bm, q + m->off[i], u, at >= 1.0, &s);
  if (lambda) {
    loads L;
    spline_loads(m, q, lambda, i, &L);
    recover(bm, &L, &s, u, at >= 1.0);
  }
  out->s0 = s.s0;
  out->eps = s.eps;
  out->kappa = s.kappa;
  out->thickness = s.t;
  for (int k = 0; k < 2; ++k) {
    out->x[k] = s.x[k];
    out->top[k] = s.x[k] + 0.5 * s.t * s.n[k];
    out->bottom[k] = s.x[k] - 0.5 * s.t * s.n[k];
  }
  out->stress_top = fz_model_E(m) * (s.eps - 0.5 * s.kappa * s.t);
  out->stress_bottom = fz_model_E(m) * (s.eps + 0.5 * s.kappa * s.t);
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
    v[0] = body ? c * cn->r[0] - s * cn->r[1] : cn->r[0];
    v[1] = body ? s * cn->r[0] + c * cn->r[1] : cn->r[1];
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
