/* hinge2d: 2-D plane-stress finite elements of a monolithic hinge with
 * CalculiX, for the validation of the beam model (issue 19; recipes in
 * ../../../../shared/PEERS.md). Writes a ccx deck of a structured CPE8 mesh,
 * runs ccx, reads the reaction forces and prints the small-angle stiffness
 * against the beam model's exact one.
 *
 *   hinge2d leaf L t BODIES [refine] [nu]          a leaf, L long, t thick
 *   hinge2d circular R t BODIES [refine] [nu]      a circular notch, gap 2R,
 *                                                  neck t, blank t + 2R
 *   hinge2d elliptical a b t BODIES [refine] [nu]  semi-axes a (along), b
 *   hinge2d fillet L t r BODIES [refine] [nu]      a leaf with fillets r
 *   hinge2d parabolic L t H BODIES [refine] [nu]   parabolic cuts, neck t,
 *                                                  blank H (Lobontiu's)
 *   hinge2d hyperbolic L t H BODIES [refine] [nu]  hyperbolic cuts, alike
 *   hinge2d cross G t BODIES [refine] [nu]         two strips at +-beta
 *                                                  (HINGE2D_ANGLE, default
 *                                                  45 deg) in layers of
 *                                                  their own, a gap G
 *   hinge2d solid-cross G t BODIES [refine] [nu]   the same strips welded:
 *                                                  one piece where they
 *                                                  cross
 *   hinge2d trapezoid G t W1 W2 BODIES [refine] [nu]
 *   hinge2d three-leaf L t angle BODIES ...        the zoo plugins' layouts,
 *   hinge2d arc-leaf G t sweep BODIES ...          each end normal to its
 *   hinge2d butterfly hub l angle frame t BODIES ... leaf (local faces; one
 *                                                  piece: a block 20 t deep
 *                                                  and high, HINGE2D_BLOCK)
 *
 * bodies: rigid (the ends clamped in rigid bodies) or elastic (one piece:
 * blocks of the hinge's material, a gap wide, the notch's blank or the
 * gap high for the leaf, twice the gap high for the cross, their far faces
 * clamped or driven). refine
 * (default 1) divides every element size. Plane stress exactly: CPE8 with
 * E' = E (1 + 2 nu) / (1 + nu)^2 and nu' = nu / (1 + nu) (ccx's CPS8 are
 * a layer of bricks, too stiff). Body 1's far face is fixed, body 2's
 * tied to a reference node turned by 1e-4 rad, free to translate; the
 * torque is the moment of body 1's reactions about the hinge's centre.
 * E = 20000 MPa, depth 1 mm (the stiffness scales with both).
 *
 * Output, one line: the shape, bodies, refine, nu, elements, k_fe, k_beam
 * (N mm/rad: the beam model's exact stiffness, 1 / int 12 dx / (E t^3)),
 * and k_fe / k_beam - 1; for a notch or fillet in one piece C_blank, the
 * compliance (rad / (N mm)) of its two blocks' own bending, 2 x 12 W /
 * (E H^3) for blocks W long and the blank H high; for a notch or fillet also
 * Kt, the largest surface stress over the neck's nominal 6 M / (d t^2), and
 * where (x from the centre, mm). Environment: CCX (default ccx), HINGE2D_DIR
 * (where the deck goes; default .); HINGE2D_DEPTH (mm): the mesh extruded into
 * C3D20 bricks of that depth instead (HINGE2D_LAYERS through the
 * half-depth, default 8), k per unit depth; with it HINGE2D_THETA_DEG:
 * body 2 turned by so much with NLGEOM (finite strain, ccx's nonlinear
 * rigid body), T_fe the torque per unit depth there (N mm / mm);
 * HINGE2D_SECTION=strain: plane strain (CPE8 with E and nu as they are). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define E_MOD 20000.0
#define THETA 1e-4
/* ccx 2.20 rejects elements with a corner within ~1e-3 mm of an axis
 * (PEERS.md): the mesh is shifted. */
#define X0 1000.0
#define Y0 1000.0

typedef struct node {
  double x, y;
  int id;    /* after merging */
  int group; /* only nodes of one group merge: strips in layers of their own */
  int body;  /* strips: the body whose face the node is on, -1 none */
} node;

typedef struct mesh {
  node *n;
  int nn, cap;
  int (*el)[8];
  int ne, ecap;
} mesh;

static int add_node(mesh *m, double x, double y) {
  if (m->nn == m->cap) {
    m->cap = m->cap ? 2 * m->cap : 4096;
    m->n = realloc(m->n, (size_t)m->cap * sizeof *m->n);
    if (!m->n)
      exit(1);
  }
  m->n[m->nn].x = x;
  m->n[m->nn].y = y;
  m->n[m->nn].id = m->nn;
  m->n[m->nn].group = 0;
  m->n[m->nn].body = -1;
  return m->nn++;
}

/* A structured block of quad8 elements on the grid of half-steps
 * us[0..2nu] x ws[0..2nw] mapped by @p map to the plane, its nodes in
 * @p group; every element counter-clockwise whatever the map's sense.
 * @p first (or NULL): nodes of another block that the first column takes
 * instead of its own where >= 0 (a face shared between blocks of groups
 * that do not merge). Returns the nodes' indices, (2nu + 1) x (2nw + 1)
 * by columns (-1 at the elements' centres), for the caller to tag faces and
 * free. */
static int *block_map(mesh *m, int nu, int nw, const double *us,
                      const double *ws,
                      void (*map)(double u, double w, const void *ctx,
                                  double p[2]),
                      const void *ctx, int group, const int *first) {
  const int h = 2 * nw + 1;
  int *id = malloc((size_t)(2 * nu + 1) * h * sizeof *id);
  for (int i = 0; i <= 2 * nu; ++i)
    for (int j = 0; j <= 2 * nw; ++j) {
      double p[2];
      id[i * h + j] = -1;
      if (i % 2 && j % 2)
        continue;
      if (i == 0 && first && first[j] >= 0) { /* a face shared */
        id[j] = first[j];
        continue;
      }
      map(us[i], ws[j], ctx, p);
      id[i * h + j] = add_node(m, p[0], p[1]);
      m->n[id[i * h + j]].group = group;
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nw; ++j) {
      const int a = 2 * i, b = 2 * j;
      int q[8], *e;
      double area = 0.0;
      q[0] = id[a * h + b];
      q[1] = id[(a + 2) * h + b];
      q[2] = id[(a + 2) * h + b + 2];
      q[3] = id[a * h + b + 2];
      q[4] = id[(a + 1) * h + b];
      q[5] = id[(a + 2) * h + b + 1];
      q[6] = id[(a + 1) * h + b + 2];
      q[7] = id[a * h + b + 1];
      for (int k = 0; k < 4; ++k) {
        const node *p0 = &m->n[q[k]], *p1 = &m->n[q[(k + 1) % 4]];
        area += p0->x * p1->y - p1->x * p0->y;
      }
      if (m->ne == m->ecap) {
        m->ecap = m->ecap ? 2 * m->ecap : 4096;
        m->el = realloc(m->el, (size_t)m->ecap * sizeof *m->el);
        if (!m->el)
          exit(1);
      }
      e = m->el[m->ne++];
      if (area > 0.0)
        memcpy(e, q, sizeof q);
      else { /* clockwise: corners 0 3 2 1, mid-sides 41 34 23 12 */
        const int r[8] = {q[0], q[3], q[2], q[1], q[7], q[6], q[5], q[4]};
        memcpy(e, r, sizeof r);
      }
    }
  return id;
}

/* block's grid: column x, row eta at y(x, eta) */
typedef struct columns {
  double (*y)(double x, double eta, const void *ctx);
  const void *ctx;
} columns;
static void columns_map(double x, double eta, const void *ctx, double p[2]) {
  const columns *c = ctx;
  p[0] = x;
  p[1] = c->y(x, eta, c->ctx);
}

/* A structured block of quad8 elements on the grid of half-steps
 * xs[0..2nx] x (the y of column i, row j) from @p y, in group 0. */
static void block(mesh *m, int nx, int ny, const double *xs,
                  double (*y)(double x, double eta, const void *ctx),
                  const double *etas, const void *ctx) {
  const columns c = {y, ctx};
  free(block_map(m, nx, ny, xs, etas, columns_map, &c, 0, NULL));
}

/* The block on the stations xs[0..2nx] (x > 0) and its mirror image at -x:
 * a body on either side of the hinge. Leaves xs mirrored. */
static void block_and_mirror(mesh *m, int nx, int ny, double *xs,
                             double (*y)(double x, double eta, const void *ctx),
                             const double *etas, const void *ctx) {
  block(m, nx, ny, xs, y, etas, ctx);
  /* mirrored, the stations run right to left: reversed */
  for (int i = 0; i < nx; ++i) {
    const double tmp = xs[i];
    xs[i] = -xs[2 * nx - i];
    xs[2 * nx - i] = -tmp;
  }
  xs[nx] = -xs[nx]; /* the middle one, its own mirror */
  block(m, nx, ny, xs, y, etas, ctx);
}

/* The bilinear map of a quadrilateral: corners at (u, w) = (0,0), (1,0),
 * (1,1), (0,1). */
typedef struct quad {
  double c[4][2];
} quad;
static void quad_map(double u, double w, const void *ctx, double p[2]) {
  const quad *q = ctx;
  for (int k = 0; k < 2; ++k)
    p[k] = (1 - u) * (1 - w) * q->c[0][k] + u * (1 - w) * q->c[1][k] +
           u * w * q->c[2][k] + (1 - u) * w * q->c[3][k];
}

/* n equal steps of [0, 1] as half-steps (2n + 1 values). */
static void unit_steps(int n, double *us) {
  for (int i = 0; i <= 2 * n; ++i)
    us[i] = (double)i / (2 * n);
}

static int cmp_xy(const void *pa, const void *pb) {
  const node *a = *(node *const *)pa, *b = *(node *const *)pb;
  if (a->group != b->group)
    return a->group < b->group ? -1 : 1;
  if (a->x != b->x)
    return a->x < b->x ? -1 : 1;
  return (a->y > b->y) - (a->y < b->y);
}

/* Merge coinciding nodes (the blocks' shared faces). */
static void merge(mesh *m, double tol) {
  node **s = malloc((size_t)m->nn * sizeof *s);
  for (int i = 0; i < m->nn; ++i) {
    /* snap to the tolerance so that equal points sort together */
    m->n[i].x = tol * round(m->n[i].x / tol);
    m->n[i].y = tol * round(m->n[i].y / tol);
    s[i] = &m->n[i];
  }
  qsort(s, (size_t)m->nn, sizeof *s, cmp_xy);
  for (int i = 1; i < m->nn; ++i)
    if (s[i]->group == s[i - 1]->group && s[i]->x == s[i - 1]->x &&
        s[i]->y == s[i - 1]->y) {
      s[i]->id = s[i - 1]->id;
      if (s[i]->body >= 0) /* a face node's tag survives the merge */
        m->n[s[i]->id].body = s[i]->body;
    }
  free(s);
}

/* ---- geometry --------------------------------------------------------- */

enum {
  K_LEAF,
  K_CIRCULAR,
  K_ELLIPTICAL,
  K_FILLET,
  K_PARABOLIC,
  K_CROSS,
  K_HYPERBOLIC,
  K_TRAPEZOID,
  K_XWELD,
  K_STRIPS /* three-leaf, arc-leaf, butterfly: strips between bodies */
};

typedef struct geo {
  int kind;
  double R, t, L, H; /* half-length of the profile (R for the notches,
                        L/2 for a fillet), neck; leaf length; body height */
  double a, b;       /* elliptical semi-axes; fillet: b = its radius */
  double slope, off; /* the cross, the trapezoid: tan of its strips' angle
                        to the x axis, their centre lines' offset at x = 0 */
  double c[5];       /* strips: the command line's numbers */
} geo;

/* The kinds with a varying thickness: a neck, its surface's Kt. */
static int is_notch(int kind) {
  return kind == K_CIRCULAR || kind == K_ELLIPTICAL || kind == K_FILLET ||
         kind == K_PARABOLIC || kind == K_HYPERBOLIC;
}

/* Half-height of the profile at x (|x| <= R): circle, ellipse, or a flat
 * with quarter-circle fillets of radius b at both ends. */
static double notch_h(const geo *g, double x) {
  double d, u;
  switch (g->kind) {
  case K_ELLIPTICAL:
    u = x / g->a;
    d = 1.0 - u * u;
    return 0.5 * g->t + g->b * (1.0 - sqrt(d > 0.0 ? d : 0.0));
  case K_PARABOLIC: /* from t at the neck to the blank b at the bodies */
    u = x / g->R;
    return 0.5 * g->t + 0.5 * (g->b - g->t) * u * u;
  case K_HYPERBOLIC: /* t^2 = neck^2 + (blank^2 - neck^2) u^2 */
    u = x / g->R;
    return 0.5 * sqrt(g->t * g->t + (g->b * g->b - g->t * g->t) * u * u);
  case K_FILLET:
    u = g->R - fabs(x); /* distance from the body */
    if (u >= g->b)
      return 0.5 * g->t;
    d = g->b * g->b - (g->b - u) * (g->b - u);
    return 0.5 * g->t + g->b - sqrt(d > 0.0 ? d : 0.0);
  default:
    d = g->R * g->R - x * x;
    return 0.5 * g->t + g->R - sqrt(d > 0.0 ? d : 0.0);
  }
}

/* The beam model's compliance per unit E b, 12 int dx / (2h)^3, by
 * adaptive Simpson (the profile is smooth inside, its slope infinite at a
 * notch's ends, where 1/t^3 is bounded). */
static double inv_t3(const geo *g, double x) {
  const double t = 2.0 * notch_h(g, x);
  return 12.0 / (t * t * t);
}
static double simpson(const geo *g, double a, double b, double fa, double fm,
                      double fb, double whole, double tol, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = inv_t3(g, lm), frm = inv_t3(g, rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm),
               right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (depth > 30 || fabs(left + right - whole) <= 15 * tol)
    return left + right + (left + right - whole) / 15;
  return simpson(g, a, m, fa, flm, fm, left, tol / 2, depth + 1) +
         simpson(g, m, b, fm, frm, fb, right, tol / 2, depth + 1);
}
static double beam_compliance(const geo *g) {
  double sum = 0.0;
  const int pieces = 64; /* also splits at a fillet's ends */
  for (int i = 0; i < pieces; ++i) {
    double a = -g->R + 2 * g->R * i / pieces, b = a + 2 * g->R / pieces;
    const double fa = inv_t3(g, a), fb = inv_t3(g, b),
                 fm = inv_t3(g, 0.5 * (a + b));
    const double whole = (b - a) / 6 * (fa + 4 * fm + fb);
    sum += simpson(g, a, b, fa, fm, fb, whole, 1e-13 * fabs(whole), 0);
  }
  return sum;
}

/* A node on the profile's upper surface, strictly between its ends. */
static int on_surface(const geo *g, double x, double y, double tol) {
  return fabs(x) < g->R - tol && y > 0.0 && fabs(y - notch_h(g, x)) < tol;
}

/* The largest tangential surface stress E du_t/ds (plane stress on a
 * traction-free surface) over the surface nodes sorted by x: each from
 * the quadratic through it and its neighbours. */
static double surface_peak(int n, const double (*p)[2], const double (*u)[2],
                           double *at) {
  double best = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    const double a = -hypot(p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]),
                 b = hypot(p[i + 1][0] - p[i][0], p[i + 1][1] - p[i][1]);
    const double la = -b / (a * (a - b)), l0 = -(a + b) / (a * b),
                 lb = -a / (b * (b - a));
    double tx = la * p[i - 1][0] + l0 * p[i][0] + lb * p[i + 1][0],
           ty = la * p[i - 1][1] + l0 * p[i][1] + lb * p[i + 1][1];
    const double tn = hypot(tx, ty);
    const double dux = la * u[i - 1][0] + l0 * u[i][0] + lb * u[i + 1][0],
                 duy = la * u[i - 1][1] + l0 * u[i][1] + lb * u[i + 1][1];
    double sig;
    tx /= tn;
    ty /= tn;
    sig = E_MOD * fabs(tx * dux + ty * duy);
    if (sig > best) {
      best = sig;
      *at = p[i][0];
    }
  }
  return best;
}

static int cmp_x(const void *a, const void *b) {
  const double x = ((const double *)a)[0], y = ((const double *)b)[0];
  return (x > y) - (x < y);
}

/* The body whose face node i is on: 0 the fixed one, 1 the driven one,
 * -1 none; the strips' tags, or the faces x = xl and x = xr. */
static int face_of(const mesh *m, const geo *g, int i, double xl, double xr,
                   double tol) {
  if (g->kind == K_STRIPS)
    return m->n[i].body;
  return fabs(m->n[i].x - xl) < tol ? 0 : fabs(m->n[i].x - xr) < tol ? 1 : -1;
}

/* The 3-D deck (HINGE2D_DEPTH): the 2-D mesh extruded into C3D20 bricks
 * through half the depth, z from 0 (the mid-plane, symmetric: u_z = 0) to
 * b/2 (a free face), the layers finer towards the free face where the
 * anticlastic boundary layer is; the material's own E and nu. Node of 2-D
 * node i at level k (0 .. 2 nz, odd: mid-layer): k nn + i + 1. */
static void write_deck_3d(FILE *f, const mesh *m, const geo *g, double xl,
                          double xr, double nu, double depth, int nz,
                          double big) {
  const int nn = m->nn, levels = 2 * nz + 1;
  const double tol = 1e-7 * (g->R + g->L + g->t);
  double z[2 * 64 + 1];
  int c;
  /* 2-D mid-side nodes: at the mid-layers only the corners have nodes. */
  char *mid = calloc((size_t)nn, 1);
  for (int e = 0; e < m->ne; ++e)
    for (int k = 4; k < 8; ++k)
      mid[m->n[m->el[e][k]].id] = 1;
  for (int k = 0; k < levels; ++k) {
    const double s = 1.0 - (double)k / (levels - 1);
    z[k] = 0.5 * depth * (1.0 - s * s);
  }
  fprintf(f, "*NODE\n");
  for (int k = 0; k < levels; ++k)
    for (int i = 0; i < nn; ++i)
      if (m->n[i].id == i && (k % 2 == 0 || !mid[i]))
        fprintf(f, "%d, %.15g, %.15g, %.15g\n", k * nn + i + 1, X0 + m->n[i].x,
                Y0 + m->n[i].y, z[k]);
  fprintf(f, "%d, %.15g, %.15g, 0\n", levels * nn + 1, X0 + xr, Y0); /* REF */
  fprintf(f, "%d, %.15g, %.15g, 0\n", levels * nn + 2, X0 + xr, Y0); /* ROT */
  fprintf(f, "*ELEMENT, TYPE=C3D20, ELSET=EALL\n");
  for (int l = 0; l < nz; ++l)
    for (int e = 0; e < m->ne; ++e) {
      const int *q = m->el[e];
      const int b0 = 2 * l * nn, bm = (2 * l + 1) * nn, b1 = (2 * l + 2) * nn;
      int v[20];
      for (int k = 0; k < 4; ++k) {
        v[k] = b0 + m->n[q[k]].id + 1;          /* bottom corners */
        v[4 + k] = b1 + m->n[q[k]].id + 1;      /* top corners */
        v[8 + k] = b0 + m->n[q[4 + k]].id + 1;  /* bottom mid-sides */
        v[12 + k] = b1 + m->n[q[4 + k]].id + 1; /* top mid-sides */
        v[16 + k] = bm + m->n[q[k]].id + 1;     /* vertical mid-edges */
      }
      fprintf(f, "%d", l * m->ne + e + 1);
      for (int k = 0; k < 20; ++k)
        fprintf(f, ",%s%d", k == 15 ? "\n" : " ", v[k]);
      fputc('\n', f);
    }
  fprintf(f, "*NSET, NSET=FIX\n");
  c = 0;
  for (int k = 0; k < levels; ++k)
    for (int i = 0; i < nn; ++i)
      if (m->n[i].id == i && face_of(m, g, i, xl, xr, tol) == 0 &&
          (k % 2 == 0 || !mid[i]))
        fprintf(f, "%d,%s", k * nn + i + 1, ++c % 8 ? "" : "\n");
  fprintf(f, "\n*NSET, NSET=TIE\n");
  c = 0;
  for (int k = 0; k < levels; ++k)
    for (int i = 0; i < nn; ++i)
      if (m->n[i].id == i && face_of(m, g, i, xl, xr, tol) == 1 &&
          (k % 2 == 0 || !mid[i]))
        fprintf(f, "%d,%s", k * nn + i + 1, ++c % 8 ? "" : "\n");
  fprintf(f, "\n*NSET, NSET=ZSYM\n");
  c = 0;
  for (int i = 0; i < nn; ++i) /* (the tied and fixed faces are held) */
    if (m->n[i].id == i && face_of(m, g, i, xl, xr, tol) < 0)
      fprintf(f, "%d,%s", i + 1, ++c % 8 ? "" : "\n");
  fprintf(f,
          "\n*MATERIAL, NAME=M\n*ELASTIC\n%.15g, %.15g\n"
          "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n"
          "*RIGID BODY, NSET=TIE, REF NODE=%d, ROT NODE=%d\n"
          "*BOUNDARY\nFIX, 1, 3, 0.\nZSYM, 3, 3, 0.\n%d, 3, 3, 0.\n"
          "%d, 1, 2, 0.\n",
          E_MOD, nu, levels * nn + 1, levels * nn + 2, levels * nn + 1,
          levels * nn + 2);
  if (big > 0.0) /* finite strain, body 2 turned by big in ten increments */
    fprintf(f,
            "*STEP, NLGEOM, INC=200\n*STATIC\n0.1, 1., 1e-5, 0.1\n"
            "*BOUNDARY\n%d, 3, 3, %.17g\n",
            levels * nn + 2, big);
  else
    fprintf(f, "%d, 3, 3, %.17g\n*STEP\n*STATIC\n", levels * nn + 2, THETA);
  fprintf(f, "*NODE PRINT, NSET=FIX\nRF\n*END STEP\n");
  free(mid);
}

static double y_notch(double x, double eta, const void *ctx) {
  return eta * notch_h(ctx, x);
}
/* The two-flexure cross's strips, rising and falling at +-beta (45 deg
 * unless HINGE2D_ANGLE) between vertical end faces: thickness t across the
 * axis, H = t / cos beta upright. */
static double y_rising(double x, double eta, const void *ctx) {
  const geo *g = ctx;
  return -g->off + g->slope * x + eta * g->H * 0.5;
}
static double y_falling(double x, double eta, const void *ctx) {
  const geo *g = ctx;
  return g->off - g->slope * x + eta * g->H * 0.5;
}

static double y_flat(double x, double eta, const void *ctx) {
  (void)x;
  return eta * ((const geo *)ctx)->H * 0.5;
}

/* The solid cross: the two strips welded where they cross, one piece of
 * material: the crossing (a rhombus, a square at 45 deg) and four arms out
 * to the faces x = -+c, each a quadrilateral whose rows run along its
 * strip; columns about @p step apart, ny rows across. */
static void xweld(mesh *m, const geo *g, double c, int ny, double step) {
  const double s = g->slope, h2 = 0.5 * g->H, sc = s * c;
  /* the crossing's corners: bottom, right, top, left */
  const double B0[2] = {0.0, -h2}, Rv[2] = {h2 / s, 0.0}, Tv[2] = {0.0, h2},
               Lv[2] = {-h2 / s, 0.0};
  const quad q[5] = {
      {{{B0[0], B0[1]}, {Rv[0], Rv[1]}, {Tv[0], Tv[1]}, {Lv[0], Lv[1]}}},
      /* rising, right: from the crossing's side R-T out to x = c */
      {{{Rv[0], Rv[1]}, {c, sc - h2}, {c, sc + h2}, {Tv[0], Tv[1]}}},
      /* rising, left: from x = -c in to the side B-L */
      {{{-c, -sc - h2}, {B0[0], B0[1]}, {Lv[0], Lv[1]}, {-c, -sc + h2}}},
      /* falling, right: from the side B-R out to x = c */
      {{{B0[0], B0[1]}, {c, -sc - h2}, {c, -sc + h2}, {Rv[0], Rv[1]}}},
      /* falling, left: from x = -c in to the side L-T */
      {{{-c, sc - h2}, {Lv[0], Lv[1]}, {Tv[0], Tv[1]}, {-c, sc + h2}}}};
  const int na = (int)ceil(c / step);
  double *ua = malloc((size_t)(2 * na + 1) * sizeof *ua),
         *wr = malloc((size_t)(2 * ny + 1) * sizeof *wr);
  unit_steps(na, ua);
  unit_steps(ny, wr);
  free(block_map(m, ny, ny, wr, wr, quad_map, &q[0], 0, NULL));
  for (int k = 1; k < 5; ++k)
    free(block_map(m, na, ny, ua, wr, quad_map, &q[k], 0, NULL));
  free(ua);
  free(wr);
}

/* Stations from a to b, first step h0 growing by @p growth up to hmax,
 * as half-steps (2n + 1 values); returns n. */
static int stations(double a, double b, double h0, double growth, double hmax,
                    double *xs, int cap) {
  double x = a, h = h0;
  int n = 0;
  double pts[4096];
  pts[0] = a;
  while (x < b && n < 4000) {
    x += h;
    h = fmin(h * growth, hmax);
    pts[++n] = x;
  }
  /* stretch to end exactly at b */
  for (int i = 1; i <= n; ++i)
    pts[i] = a + (pts[i] - a) * (b - a) / (pts[n] - a);
  if (2 * n + 1 > cap)
    exit(2);
  for (int i = 0; i < n; ++i) {
    xs[2 * i] = pts[i];
    xs[2 * i + 1] = 0.5 * (pts[i] + pts[i + 1]);
  }
  xs[2 * n] = pts[n];
  return n;
}

/* ---- strips between bodies: three-leaf, arc-leaf, butterfly ---------- */

/* A strip of thickness t along a straight or circular centre line from a
 * to b, its ends on bodies (0 fixed, 1 driven, 2.. free rigid bodies). */
typedef struct strip {
  double a[2], b[2];
  double sweep; /* the tangent's turn from a to b, rad (> 0: bulging to the
                   right of a -> b, as arc-leaf's); 0 straight */
  double t;
  int body[2]; /* a's, b's */
} strip;

static double strip_length(const strip *st) {
  const double G = hypot(st->b[0] - st->a[0], st->b[1] - st->a[1]);
  return st->sweep == 0.0 ? G : G * 0.5 * st->sweep / sin(0.5 * st->sweep);
}

/* The centre line at u in [0, 1]: the point p and the unit tangent d. */
static void strip_at(const strip *st, double u, double p[2], double d[2]) {
  const double cx = st->b[0] - st->a[0], cy = st->b[1] - st->a[1];
  const double G = hypot(cx, cy), ex = cx / G, ey = cy / G;
  const double al = st->sweep;
  double x, y, dx, dy;
  if (al == 0.0) {
    x = (u - 0.5) * G;
    y = 0.0;
    dx = 1.0;
    dy = 0.0;
  } else { /* the arc's centre R cos(al/2) to the left of the chord */
    const double R = 0.5 * G / sin(0.5 * al), phi = al * (u - 0.5);
    x = R * sin(phi);
    y = R * (cos(0.5 * al) - cos(phi));
    dx = cos(phi);
    dy = sin(phi);
  }
  p[0] = 0.5 * (st->a[0] + st->b[0]) + ex * x - ey * y;
  p[1] = 0.5 * (st->a[1] + st->b[1]) + ey * x + ex * y;
  d[0] = ex * dx - ey * dy;
  d[1] = ey * dx + ex * dy;
}

/* (u along the centre line, w across from 0 to 1) to the plane */
static void strip_map(double u, double w, const void *ctx, double p[2]) {
  const strip *st = ctx;
  double c[2], d[2];
  strip_at(st, u, c, d);
  p[0] = c[0] - (w - 0.5) * st->t * d[1];
  p[1] = c[1] + (w - 0.5) * st->t * d[0];
}

/* A body's block at a strip's end: u outward along @p out from the end,
 * v along the strip's normal there. */
typedef struct end_block {
  double c[2], out[2], n[2];
} end_block;
static void end_block_map(double u, double v, const void *ctx, double p[2]) {
  const end_block *e = ctx;
  p[0] = e->c[0] + u * e->out[0] + v * e->n[0];
  p[1] = e->c[1] + u * e->out[1] + v * e->n[1];
}

/* Mesh strip @p k (groups 3k + 1 .. 3k + 3: not merged with the other
 * strips, which lie in layers of their own where they overlap, nor its end
 * blocks with each other): columns about t / (2 refine) along, ny rows
 * across. Rigid bodies: its end faces are the bodies'. Elastic: each end
 * goes into a block of the strip's material, W deep (normal to the end,
 * the face a local one of the body: the plugins model no outlines) and W
 * high about the strip, rows and columns graded from the strip, sharing
 * the strip's end nodes; the block's far face is the body's. */
static void mesh_strip(mesh *m, const strip *st, int k, int ny, int refine,
                       int elastic, double W) {
  const double len = strip_length(st), step = st->t / (2.0 * refine);
  const int n = (int)ceil(len / step), h = 2 * ny + 1;
  double *us = malloc((size_t)(2 * n + 1) * sizeof *us), ws[2001];
  int *id;
  unit_steps(n, us);
  unit_steps(ny, ws);
  id = block_map(m, n, ny, us, ws, strip_map, st, 3 * k + 1, NULL);
  if (!elastic)
    for (int j = 0; j < h; ++j) {
      m->n[id[j]].body = st->body[0];
      m->n[id[2 * n * h + j]].body = st->body[1];
    }
  free(us);
  if (elastic)
    for (int end = 0; end < 2; ++end) {
      end_block e;
      double d[2], us2[2000], up[2000], vs[8000];
      int first[8000], nb, nup, nv = 0, *bid;
      strip_at(st, end ? 1.0 : 0.0, e.c, d);
      e.out[0] = end ? d[0] : -d[0];
      e.out[1] = end ? d[1] : -d[1];
      e.n[0] = -d[1];
      e.n[1] = d[0];
      nb = stations(0.0, W, step, 1.2, W / 8, us2, 2000);
      nup = stations(0.5 * st->t, 0.5 * W, st->t / ny, 1.25, W / 8, up, 2000);
      for (int j = 2 * nup; j > 0; --j) {
        first[nv] = -1;
        vs[nv++] = -up[j];
      }
      for (int j = 0; j < 2 * ny; ++j) {
        first[nv] = id[(end ? 2 * n * h : 0) + j];
        vs[nv++] = (ws[j] - 0.5) * st->t;
      }
      first[nv] = id[(end ? 2 * n * h : 0) + 2 * ny];
      vs[nv++] = up[0];
      for (int j = 1; j <= 2 * nup; ++j) {
        first[nv] = -1;
        vs[nv++] = up[j];
      }
      bid = block_map(m, nb, (nv - 1) / 2, us2, vs, end_block_map, &e,
                      3 * k + 2 + end, first);
      for (int j = 0; j < nv; ++j)
        m->n[bid[2 * nb * nv + j]].body = st->body[end];
      free(bid);
    }
  free(id);
}

/* The deck of the strips' mesh (2-D): body 0's faces fixed, every other
 * body a rigid body (ccx's REF and ROT nodes after the mesh's), body 1's
 * turned by THETA and free to translate, the others free. */
static void write_deck_strips(FILE *f, const mesh *m, int bodies, double E,
                              double nu) {
  fprintf(f, "*NODE\n");
  for (int i = 0; i < m->nn; ++i)
    if (m->n[i].id == i)
      fprintf(f, "%d, %.15g, %.15g\n", i + 1, X0 + m->n[i].x, Y0 + m->n[i].y);
  for (int b = 1; b < bodies; ++b) { /* REF, ROT: at the centre */
    fprintf(f, "%d, %.15g, %.15g\n", m->nn + 2 * b - 1, X0, Y0);
    fprintf(f, "%d, %.15g, %.15g\n", m->nn + 2 * b, X0, Y0);
  }
  fprintf(f, "*ELEMENT, TYPE=CPE8, ELSET=EALL\n");
  for (int e = 0; e < m->ne; ++e) {
    fprintf(f, "%d", e + 1);
    for (int k = 0; k < 8; ++k)
      fprintf(f, ", %d", m->n[m->el[e][k]].id + 1);
    fputc('\n', f);
  }
  for (int b = 0; b < bodies; ++b) {
    int c = 0;
    if (b == 0)
      fprintf(f, "*NSET, NSET=FIX\n");
    else
      fprintf(f, "*NSET, NSET=B%d\n", b);
    for (int i = 0; i < m->nn; ++i)
      if (m->n[i].id == i && m->n[i].body == b)
        fprintf(f, "%d,%s", i + 1, ++c % 8 ? "" : "\n");
    fputc('\n', f);
  }
  fprintf(f,
          "*MATERIAL, NAME=M\n*ELASTIC\n%.15g, %.15g\n"
          "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n1.\n",
          E, nu);
  for (int b = 1; b < bodies; ++b)
    fprintf(f, "*RIGID BODY, NSET=B%d, REF NODE=%d, ROT NODE=%d\n", b,
            m->nn + 2 * b - 1, m->nn + 2 * b);
  fprintf(f, "*BOUNDARY\nFIX, 1, 2, 0.\n");
  for (int b = 1; b < bodies; ++b)
    fprintf(f, "%d, 3, 3, 0.\n%d, 1, 2, 0.\n", m->nn + 2 * b - 1,
            m->nn + 2 * b);
  fprintf(f,
          "%d, 3, 3, %.17g\n*STEP\n*STATIC\n*NODE PRINT, NSET=FIX\nRF\n"
          "*END STEP\n",
          m->nn + 2, THETA);
}

/* The notch's stations from -R to R: steps of c h(x), h the half-height,
 * finest at the neck. */
static int notch_stations(const geo *g, double c, double *xs, int cap) {
  double pts[8192];
  int n = 0, k;
  double x = 0.0;
  pts[0] = 0.0;
  while (x < g->R && n < 4000) {
    x = fmin(g->R, x + c * notch_h(g, x));
    pts[++n] = x;
    if (g->R - x < 0.3 * c * notch_h(g, x) && x < g->R)
      pts[n] = x = g->R;
  }
  /* mirrored: -R .. R */
  k = 0;
  if (4 * n + 1 > cap)
    exit(2);
  for (int i = n; i > 0; --i) {
    xs[k++] = -pts[i];
    xs[k++] = -0.5 * (pts[i] + pts[i - 1]);
  }
  for (int i = 0; i < n; ++i) {
    xs[k++] = pts[i];
    xs[k++] = 0.5 * (pts[i] + pts[i + 1]);
  }
  xs[k++] = pts[n];
  return 2 * n;
}

int main(int argc, char **argv) {
  const char *kind = argc > 1 ? argv[1] : "";
  const char *ccx = getenv("CCX") ? getenv("CCX") : "ccx";
  const char *dir = getenv("HINGE2D_DIR") ? getenv("HINGE2D_DIR") : ".";
  /* 3-D of this depth (mm) instead of plane stress; or plane strain */
  const double depth =
      getenv("HINGE2D_DEPTH") ? atof(getenv("HINGE2D_DEPTH")) : 0.0;
  const int strain = getenv("HINGE2D_SECTION") &&
                     strcmp(getenv("HINGE2D_SECTION"), "strain") == 0;
  /* HINGE2D_THETA_DEG (3-D only): turn body 2 by so much with NLGEOM and
   * print the torque there; HINGE2D_LAYERS: bricks through the half-depth */
  const double big = getenv("HINGE2D_THETA_DEG") && depth > 0.0
                         ? atof(getenv("HINGE2D_THETA_DEG")) * M_PI / 180.0
                         : 0.0;
  const int nz = getenv("HINGE2D_LAYERS") && atoi(getenv("HINGE2D_LAYERS")) > 0
                     ? atoi(getenv("HINGE2D_LAYERS"))
                     : 8,
            levels = depth > 0.0 ? 2 * nz + 1 : 1;
  geo g = {0};
  int elastic, refine, ny, np, at, nbodies = 2;
  double nu, k_beam, xl, xr;
  static double xs[20000], etas[2000];
  mesh m = {0};
  char path[512], cmd[1200], shape[160];
  FILE *f;
  g.kind = strcmp(kind, "leaf") == 0         ? K_LEAF
           : strcmp(kind, "circular") == 0   ? K_CIRCULAR
           : strcmp(kind, "elliptical") == 0 ? K_ELLIPTICAL
           : strcmp(kind, "fillet") == 0     ? K_FILLET
           : strcmp(kind, "parabolic") == 0  ? K_PARABOLIC
           : strcmp(kind, "hyperbolic") == 0 ? K_HYPERBOLIC
           : strcmp(kind, "trapezoid") == 0  ? K_TRAPEZOID
           : strcmp(kind, "cross") == 0      ? K_CROSS
           : strcmp(kind, "solid-cross") == 0 ? K_XWELD
           : strcmp(kind, "three-leaf") == 0  ? K_STRIPS
           : strcmp(kind, "arc-leaf") == 0    ? K_STRIPS
           : strcmp(kind, "butterfly") == 0   ? K_STRIPS
                                             : -1;
  np = strcmp(kind, "butterfly") == 0 ? 5
       : g.kind == K_TRAPEZOID       ? 4
       : g.kind == K_STRIPS          ? 3
       : g.kind == K_ELLIPTICAL || g.kind == K_FILLET ||
               g.kind == K_PARABOLIC || g.kind == K_HYPERBOLIC
           ? 3
           : 2;
  if (g.kind < 0 || argc < 3 + np) {
    fprintf(stderr,
            "usage: hinge2d leaf L t | circular R t | elliptical a b t | "
            "fillet L t r | parabolic L t H | hyperbolic L t H | cross G t | "
            "trapezoid G t W1 W2 | solid-cross G t | three-leaf L t angle | "
            "arc-leaf G t sweep | butterfly hub l angle frame_angle t,  then "
            "rigid|elastic [refine] [nu]\n");
    return 2;
  }
  at = 2 + np;
  elastic = strcmp(argv[at], "elastic") == 0;
  refine = argc > at + 1 ? atoi(argv[at + 1]) : 1;
  nu = argc > at + 2 ? atof(argv[at + 2]) : 0.3;
  if (refine < 1)
    refine = 1;
  switch (g.kind) {
  case K_LEAF:
    g.L = atof(argv[2]);
    g.t = atof(argv[3]);
    snprintf(shape, sizeof shape, "L %g t %g", g.L, g.t);
    break;
  case K_CROSS:
  case K_XWELD:
    g.L = atof(argv[2]); /* the gap between the bodies' faces */
    g.t = atof(argv[3]);
    snprintf(shape, sizeof shape, "G %g t %g", g.L, g.t);
    break;
  case K_TRAPEZOID: /* leaves W1 apart on body 1, W2 on body 2 */
    g.L = atof(argv[2]);
    g.t = atof(argv[3]);
    g.a = atof(argv[4]);
    g.b = atof(argv[5]);
    snprintf(shape, sizeof shape, "G %g t %g W1 %g W2 %g", g.L, g.t, g.a, g.b);
    break;
  case K_STRIPS:
    if (depth > 0.0 && np == 5) { /* (one rigid body in the 3-D deck) */
      fprintf(stderr, "hinge2d: %s: no 3-D mesh (its wings)\n", kind);
      return 2;
    }
    for (int i = 0; i < np; ++i)
      g.c[i] = atof(argv[2 + i]);
    g.t = np == 5 ? g.c[4] : g.c[1];
    if (np == 5)
      snprintf(shape, sizeof shape, "hub %g l %g angle %g frame %g t %g",
               g.c[0], g.c[1], g.c[2], g.c[3], g.c[4]);
    else
      snprintf(shape, sizeof shape, "%s %g t %g %s %g",
               kind[0] == 't' ? "L" : "G", g.c[0], g.c[1],
               kind[0] == 't' ? "angle" : "sweep", g.c[2]);
    g.L = g.c[0] + g.c[1] + g.t; /* a size: the merging's tolerance */
    break;
  case K_CIRCULAR:
    g.R = atof(argv[2]);
    g.t = atof(argv[3]);
    snprintf(shape, sizeof shape, "R %g t %g", g.R, g.t);
    break;
  case K_ELLIPTICAL:
    g.R = g.a = atof(argv[2]);
    g.b = atof(argv[3]);
    g.t = atof(argv[4]);
    snprintf(shape, sizeof shape, "a %g b %g t %g", g.a, g.b, g.t);
    break;
  case K_PARABOLIC:
  case K_HYPERBOLIC:
    g.R = 0.5 * atof(argv[2]);
    g.t = atof(argv[3]);
    g.b = atof(argv[4]);
    snprintf(shape, sizeof shape, "L %g t %g H %g", 2 * g.R, g.t, g.b);
    break;
  default:
    g.R = 0.5 * atof(argv[2]);
    g.t = atof(argv[3]);
    g.b = atof(argv[4]);
    snprintf(shape, sizeof shape, "L %g t %g r %g", 2 * g.R, g.t, g.b);
    break;
  }
  ny = 8 * refine; /* elements across the thickness */
  for (int j = 0; j <= 2 * ny; ++j)
    etas[j] = -1.0 + (double)j / ny;
  if (g.kind == K_STRIPS) {
    strip st[8];
    int ns = 0;
    if (strcmp(kind, "three-leaf") == 0) { /* the plugin's three leaves */
      for (int k = 0; k < 3; ++k) {
        const double phi = (k == 0 ? 0.0 : k == 1 ? 1.0 : -1.0) * g.c[2] *
                           M_PI / 180.0,
                     h = 0.5 * g.c[0];
        const strip s = {{-h * cos(phi), -h * sin(phi)},
                         {h * cos(phi), h * sin(phi)},
                         0.0,
                         g.t,
                         {0, 1}};
        st[ns++] = s;
      }
    } else if (strcmp(kind, "arc-leaf") == 0) {
      const strip s = {{-0.5 * g.c[0], 0.0},
                       {0.5 * g.c[0], 0.0},
                       g.c[2] * M_PI / 180.0,
                       g.t,
                       {0, 1}};
      st[ns++] = s;
    } else { /* butterfly: wings 2 (right) and 3 (left), as the plugin */
      const double r0 = g.c[0], l = g.c[1];
      for (int side = 0; side < 2; ++side)
        for (int stage = 0; stage < 2; ++stage)
          for (int k = 0; k < 2; ++k) {
            const double ang = (stage ? g.c[3] : g.c[2]) * M_PI / 180.0;
            const double psi = (side ? M_PI : 0.0) + (k ? -ang : ang);
            const double dx = cos(psi), dy = sin(psi);
            const strip s = {{r0 * dx, r0 * dy},
                             {(r0 + l) * dx, (r0 + l) * dy},
                             0.0,
                             g.t,
                             {stage ? 0 : 1, 2 + side}};
            st[ns++] = s;
          }
    }
    {
      /* the blocks' size: HINGE2D_BLOCK thicknesses (default 20), at
       * most the strip's length */
      const double nb = getenv("HINGE2D_BLOCK") ? atof(getenv("HINGE2D_BLOCK"))
                                                : 20.0;
      for (int k = 0; k < ns; ++k)
        mesh_strip(&m, &st[k], k, ny, refine, elastic,
                   fmin(strip_length(&st[k]), nb * st[k].t));
    }
    nbodies = strcmp(kind, "butterfly") == 0 ? 4 : 2;
    xl = xr = 0.0;
    k_beam = NAN; /* flexzoo's plugin is the reference */
  } else if (g.kind == K_CROSS || g.kind == K_XWELD ||
             g.kind == K_TRAPEZOID) {
    /* Two strips rising and falling between the bodies' vertical faces: a
     * cross's overlap without touching (its leaves lie in planes of their
     * own: the falling one's stations are shifted by a hair so that no node
     * of one meets a node of the other), a trapezoid's apart. */
    double beta;
    int nx;
    if (g.kind == K_CROSS || g.kind == K_XWELD) {
      beta = (getenv("HINGE2D_ANGLE") ? atof(getenv("HINGE2D_ANGLE")) : 45.0) *
             M_PI / 180.0;
      g.off = 0.0;
    } else {
      beta = atan((g.a - g.b) / (2.0 * g.L));
      g.off = 0.25 * (g.a + g.b);
    }
    {
      const double step = g.t * cos(beta) / (2.0 * refine);
      nx = stations(-0.5 * g.L, 0.5 * g.L, step, 1.0, step, xs, 20000);
      g.slope = tan(beta);
      g.H = g.t / cos(beta);
      if (g.kind == K_XWELD)
        xweld(&m, &g, 0.5 * g.L, ny, step);
      else {
        block(&m, nx, ny, xs, y_rising, etas, &g);
        for (int i = 1; i < 2 * nx; ++i)
          xs[i] += 1e-4 * step;
        block(&m, nx, ny, xs, y_falling, etas, &g);
      }
    }
    xl = -0.5 * g.L;
    xr = 0.5 * g.L;
    k_beam = NAN; /* flexzoo's plugin is the reference */
    if (elastic) {
      /* Blocks G wide whose faces take the strips' ends (centred at +-yc,
       * H upright): rows graded from the strips outward and towards the
       * middle, the strips' own rows where they meet; the faces' yc differ
       * for a trapezoid. */
      const double c = 0.5 * g.L, h2 = 0.5 * g.H, W = g.L;
      const double yc[2] = {g.off + c * g.slope, fabs(c * g.slope - g.off)};
      const double Hb = 2.0 * (fmax(yc[0], yc[1]) + c + h2);
      geo gb = g;
      int nb;
      gb.H = 2.0; /* y_flat(eta) = eta: the rows are the y themselves */
      nb = stations(c, c + W, g.t / (2.0 * refine), 1.2, W / 8, xs, 20000);
      for (int side = 1; side >= 0; --side) { /* right (body 2), then left */
        double up[2000], mid[2000], yb[8000];
        const double ye = yc[side];
        int nyb = 0, nu_, nm;
        nu_ = stations(ye + h2, 0.5 * Hb, g.H / ny, 1.25, Hb / 8, up, 2000);
        nm = stations(-ye + h2, 0.0, g.H / ny, 1.25, Hb / 8, mid, 2000);
        for (int j = 2 * nu_; j > 0; --j)
          yb[nyb++] = -up[j];
        for (int j = 0; j < 2 * ny; ++j)
          yb[nyb++] = -ye + h2 * etas[j];
        for (int j = 0; j < 2 * nm; ++j)
          yb[nyb++] = mid[j];
        for (int j = 2 * nm; j > 0; --j)
          yb[nyb++] = -mid[j];
        for (int j = 0; j <= 2 * ny; ++j)
          yb[nyb++] = ye + h2 * etas[j];
        for (int j = 1; j <= 2 * nu_; ++j)
          yb[nyb++] = up[j];
        if (side == 0) /* the left block: the stations mirrored */
          for (int i = 0; i <= nb; ++i) {
            const double tmp = xs[i];
            xs[i] = -xs[2 * nb - i];
            xs[2 * nb - i] = -tmp;
          }
        block(&m, nb, (nyb - 1) / 2, xs, y_flat, yb, &gb);
      }
      xl = -c - W;
      xr = c + W;
    }
  } else if (g.kind != K_LEAF) {
    int nx;
    nx = notch_stations(&g, 0.5 / refine, xs, 20000);
    block(&m, nx, ny, xs, y_notch, etas, &g);
    xl = -g.R;
    xr = g.R;
    g.H = 2.0 * notch_h(&g, g.R); /* the blank */
    k_beam = E_MOD / beam_compliance(&g);
    if (g.kind == K_CIRCULAR) {
      /* Paros and Weisbord's full formula, the same integral in closed
       * form: a check of the quadrature. */
      const double be = g.t / (2 * g.R), gg = 2 * be + be * be;
      const double c =
          1.5 / (g.R * g.R) / gg *
          ((3 + 4 * be + 2 * be * be) / ((1 + be) * gg) +
           6 * (1 + be) / pow(gg, 1.5) * atan(sqrt((2 + be) / be)));
      if (fabs(E_MOD / c / k_beam - 1) > 1e-9)
        fprintf(stderr, "hinge2d: quadrature %.12g, Paros-Weisbord %.12g\n",
                k_beam, E_MOD / c);
    }
    if (elastic) { /* blocks the blank's height, the profile long, each side */
      const double W = 2.0 * g.R;
      int nb = stations(g.R, g.R + W, xs[2 * nx] - xs[2 * nx - 2], 1.3,
                        g.H / (2.0 * ny) * 4, xs, 20000);
      block_and_mirror(&m, nb, ny, xs, y_flat, etas, &g);
      xl = -g.R - W;
      xr = g.R + W;
    }
  } else {
    int nx;
    g.H = g.t; /* the leaf's own half-heights first */
    nx = stations(-0.5 * g.L, 0.5 * g.L, g.t / (2.0 * refine), 1.0,
                  g.t / (2.0 * refine), xs, 20000);
    block(&m, nx, ny, xs, y_flat, etas, &g);
    xl = -0.5 * g.L;
    xr = 0.5 * g.L;
    k_beam = E_MOD * g.t * g.t * g.t / 12.0 / g.L;
    if (elastic) {
      /* Blocks L wide and L high: y rows through the leaf's, then graded
       * out to +-L/2; x graded from the leaf's end. */
      const double W = g.L, Hb = g.L;
      double yb[4000];
      int nyb = 0;
      {
        double up[2000];
        int nu_ =
            stations(0.5 * g.t, 0.5 * Hb, g.t / ny, 1.25, Hb / 8, up, 2000);
        /* rows: -Hb/2 .. -t/2 (mirrored), the leaf's, t/2 .. Hb/2 */
        for (int j = 2 * nu_; j > 0; --j)
          yb[nyb++] = -up[j];
        for (int j = 0; j < 2 * ny; ++j)
          yb[nyb++] = 0.5 * g.t * etas[j];
        for (int j = 0; j <= 2 * nu_; ++j)
          yb[nyb++] = up[j];
      }
      {
        const int nyr = (nyb - 1) / 2;
        geo gb = g;
        int nb;
        gb.H = 2.0; /* y_flat(eta) = eta: the rows are the y themselves */
        nb = stations(0.5 * g.L, 0.5 * g.L + W, g.t / (2.0 * refine), 1.2,
                      W / 8, xs, 20000);
        block_and_mirror(&m, nb, nyr, xs, y_flat, yb, &gb);
      }
      xl = -0.5 * g.L - W;
      xr = 0.5 * g.L + W;
    }
  }
  merge(&m, 1e-9 * (g.R + g.L + g.t));

  snprintf(path, sizeof path, "%s/hinge2d.inp", dir);
  f = fopen(path, "w");
  if (!f)
    return 1;
  fprintf(f, "** hinge2d %s %s %s refine %d nu %g\n", kind, shape,
          elastic ? "elastic" : "rigid", refine, nu);
  if (g.kind == K_STRIPS && depth <= 0.0)
    write_deck_strips(
        f, &m, nbodies,
        strain ? E_MOD : E_MOD * (1 + 2 * nu) / ((1 + nu) * (1 + nu)),
        strain ? nu : nu / (1 + nu));
  else if (depth > 0.0)
    write_deck_3d(f, &m, &g, xl, xr, nu, depth, nz > 64 ? 64 : nz, big);
  else {
    fprintf(f, "*NODE\n");
    {
      /* only the merged representatives, each once */
      for (int i = 0; i < m.nn; ++i)
        if (m.n[i].id == i)
          fprintf(f, "%d, %.15g, %.15g\n", i + 1, X0 + m.n[i].x, Y0 + m.n[i].y);
      fprintf(f, "%d, %.15g, %.15g\n", m.nn + 1, X0 + xr, Y0); /* REF */
      fprintf(f, "%d, %.15g, %.15g\n", m.nn + 2, X0 + xr, Y0); /* ROT */
    }
    fprintf(f, "*ELEMENT, TYPE=CPE8, ELSET=EALL\n");
    for (int e = 0; e < m.ne; ++e) {
      fprintf(f, "%d", e + 1);
      for (int k = 0; k < 8; ++k)
        fprintf(f, ", %d", m.n[m.el[e][k]].id + 1);
      fputc('\n', f);
    }
    {
      const double tol = 1e-7 * (g.R + g.L + g.t);
      int c = 0;
      fprintf(f, "*NSET, NSET=FIX\n");
      for (int i = 0; i < m.nn; ++i)
        if (m.n[i].id == i && fabs(m.n[i].x - xl) < tol)
          fprintf(f, "%d,%s", i + 1, ++c % 8 ? "" : "\n");
      fprintf(f, "\n*NSET, NSET=TIE\n");
      c = 0;
      for (int i = 0; i < m.nn; ++i)
        if (m.n[i].id == i && fabs(m.n[i].x - xr) < tol)
          fprintf(f, "%d,%s", i + 1, ++c % 8 ? "" : "\n");
      fputc('\n', f);
      if (is_notch(g.kind)) { /* the upper surface, Kt */
        fprintf(f, "*NSET, NSET=SURF\n");
        c = 0;
        for (int i = 0; i < m.nn; ++i)
          if (m.n[i].id == i && on_surface(&g, m.n[i].x, m.n[i].y, tol))
            fprintf(f, "%d,%s", i + 1, ++c % 8 ? "" : "\n");
        fputc('\n', f);
      }
    }
    fprintf(f,
            "*MATERIAL, NAME=M\n*ELASTIC\n%.15g, %.15g\n"
            "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n1.\n"
            "*RIGID BODY, NSET=TIE, REF NODE=%d, ROT NODE=%d\n"
            "*BOUNDARY\nFIX, 1, 2, 0.\n%d, 3, 3, 0.\n%d, 1, 2, 0.\n"
            "%d, 3, 3, %.17g\n"
            "*STEP\n*STATIC\n*NODE PRINT, NSET=FIX\nRF\n%s*END STEP\n",
            strain ? E_MOD : E_MOD * (1 + 2 * nu) / ((1 + nu) * (1 + nu)),
            strain ? nu : nu / (1 + nu), m.nn + 1, m.nn + 2, m.nn + 1, m.nn + 2,
            m.nn + 2, THETA,
            is_notch(g.kind) ? "*NODE PRINT, NSET=SURF\nU\n"
                : "");
  }
  fclose(f);

  snprintf(cmd, sizeof cmd, "cd '%s' && %s hinge2d >hinge2d.log 2>&1", dir,
           ccx);
  if (system(cmd) != 0) {
    fprintf(stderr, "hinge2d: ccx failed (see %s/hinge2d.log)\n", dir);
    return 1;
  }
  /* The moment of body 1's reactions about the centre (X0, Y0). */
  snprintf(path, sizeof path, "%s/hinge2d.dat", dir);
  f = fopen(path, "r");
  if (!f)
    return 1;
  {
    char line[512];
    double M = 0.0, Fx = 0.0, Fy = 0.0;
    static double surf[20000][4]; /* x, y, ux, uy */
    int in = 0, rows = 0, ns = 0;
    while (fgets(line, sizeof line, f)) {
      int id;
      double fx, fy, fz;
      if (strstr(line, "forces (fx,fy,fz)")) {
        in = 1; /* NLGEOM prints every increment: keep the last */
        M = Fx = Fy = 0.0;
        rows = 0;
        continue;
      }
      if (strstr(line, "displacements (vx,vy,vz)")) {
        in = 2;
        continue;
      }
      if (in == 2 && sscanf(line, "%d %lf %lf %lf", &id, &fx, &fy, &fz) == 4 &&
          id >= 1 && id <= m.nn && ns < 20000) {
        surf[ns][0] = m.n[id - 1].x;
        surf[ns][1] = m.n[id - 1].y;
        surf[ns][2] = fx;
        surf[ns][3] = fy;
        ++ns;
        continue;
      }
      if (in == 1 && sscanf(line, "%d %lf %lf %lf", &id, &fx, &fy, &fz) == 4 &&
          id >= 1 && id <= levels * m.nn) {
        const double x = m.n[(id - 1) % m.nn].x, y = m.n[(id - 1) % m.nn].y;
        M += x * fy - y * fx;
        Fx += fx;
        Fy += fy;
        ++rows;
      }
    }
    fclose(f);
    if (rows == 0) {
      fprintf(stderr, "hinge2d: no reactions in %s\n", path);
      return 1;
    }
    {
      /* per unit depth: the half-depth's moment twice, over the depth */
      const double k_fe =
          depth > 0.0 ? 2.0 * fabs(M) / THETA / depth : fabs(M) / THETA;
      if (big > 0.0) { /* the torque per unit depth at the angle */
        printf("%s %s %s refine %d nu %g elements %d depth %g theta_deg %g "
               "T_fe %.10g\n",
               kind, shape, elastic ? "elastic" : "rigid", refine, nu, m.ne,
               depth, big * 180.0 / M_PI, 2.0 * fabs(M) / depth);
        return 0;
      }
      printf("%s %s %s refine %d nu %g elements %d k_fe %.10g k_beam %.10g "
             "rel %+.6f",
             kind, shape, elastic ? "elastic" : "rigid", refine, nu, m.ne, k_fe,
             k_beam, k_fe / k_beam - 1.0);
      if (elastic && is_notch(g.kind))
        /* the blocks' own bending, a beam's under the pure moment: the
         * bodies', not the hinge's (run-fe.sh takes it out) */
        printf(" C_blank %.10g",
               2.0 * 12.0 * (2.0 * g.R) / (E_MOD * g.H * g.H * g.H));
      if (depth > 0.0)
        printf(" depth %g", depth);
      else if (strain)
        printf(" section strain");
      if (ns >= 3 && depth <= 0.0 && !strain) {
        static double p[20000][2], u[20000][2];
        double xpeak = 0.0, peak;
        qsort(surf, ns, sizeof surf[0], cmp_x);
        for (int i = 0; i < ns; ++i) {
          p[i][0] = surf[i][0];
          p[i][1] = surf[i][1];
          u[i][0] = surf[i][2];
          u[i][1] = surf[i][3];
        }
        peak = surface_peak(ns, (const double(*)[2])p, (const double(*)[2])u,
                            &xpeak);
        printf(" Kt %.6f at %.4g", peak / (6.0 * fabs(M) / (g.t * g.t)), xpeak);
      }
      putchar('\n');
      (void)Fx;
      (void)Fy;
    }
  }
  return 0;
}
