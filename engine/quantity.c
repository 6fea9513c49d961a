/* The table of output quantities (flexzoo/quantity.h) and the functions
 * that compute them at a point of the path. */
#include <config.h>

#include <math.h>
#include <string.h>

#include <flexzoo/invariants.h>
#include <flexzoo/model.h>
#include <flexzoo/quantity.h>

#define STATIC_ONLY (1u << FZ_SOLVER_STATIC)
#define ANY_SOLVER ((1u << FZ_SOLVER_STATIC) | (1u << FZ_SOLVER_DYNAMIC))

static void fill_torque(const fz_path_point *pt, const fz_quantity_env *env,
                        double *out) {
  (void)env;
  out[0] = pt->torque;
}

static void fill_stiffness(const fz_path_point *pt, const fz_quantity_env *env,
                           double *out) {
  (void)env;
  out[0] = pt->order >= 1 ? pt->dtorque : NAN;
}

static void fill_fixed_centrode(const fz_path_point *pt,
                                const fz_quantity_env *env, double *out) {
  fz_invariants inv;
  fz_invariants_compute(pt, env->pivot, &inv);
  out[0] = inv.c1[0];
  out[1] = inv.c1[1];
}

static void fill_moving_centrode(const fz_path_point *pt,
                                 const fz_quantity_env *env, double *out) {
  fz_invariants inv;
  fz_invariants_compute(pt, env->pivot, &inv);
  out[0] = inv.c2[0];
  out[1] = inv.c2[1];
}

static void fill_icr_distance(const fz_path_point *pt,
                              const fz_quantity_env *env, double *out) {
  fz_invariants inv;
  fz_invariants_compute(pt, env->pivot, &inv);
  out[0] = inv.icr_distance;
}

static void fill_inflection(const fz_path_point *pt, const fz_quantity_env *env,
                            double *out) {
  fz_invariants inv;
  fz_invariants_compute(pt, env->pivot, &inv);
  out[0] = inv.inflection_diameter;
  out[1] = inv.inflection_centre[0];
  out[2] = inv.inflection_centre[1];
}

/* The nine entries, and the smallest eigenvalue of the symmetric part of
 * the translational block (the weakest bearing direction, rotation held). */
static void fill_support(const fz_path_point *pt, const fz_quantity_env *env,
                         double *out) {
  (void)env;
  if (!pt->has_support) {
    for (int k = 0; k < 10; ++k)
      out[k] = NAN;
    return;
  }
  for (int k = 0; k < 9; ++k)
    out[k] = pt->support[k];
  {
    const double a = pt->support[0], d = pt->support[4],
                 b = 0.5 * (pt->support[1] + pt->support[3]);
    out[9] = 0.5 * (a + d) - hypot(0.5 * (a - d), b);
  }
}

static void fill_reference_point(const fz_path_point *pt,
                                 const fz_quantity_env *env, double *out) {
  (void)env;
  out[0] = pt->z[0];
  out[1] = pt->z[1];
}

static void fill_frequencies(const fz_path_point *pt,
                             const fz_quantity_env *env, double *out) {
  (void)env;
  for (int k = 0; k < FZ_NFREQ; ++k)
    out[k] = k < pt->nfreq ? pt->freq[k] : NAN;
}

static void fill_stress(const fz_path_point *pt, const fz_quantity_env *env,
                        double *out) {
  fz_strain_peak pk;
  /* Section forces at an equilibrium; the spline's own strains in a
   * dynamic run (inertia loads the beams everywhere). */
  if (!pt->q ||
      fz_model_strain_peak(env->model, pt->q, env->dynamic ? NULL : pt->lambda,
                           &pk) < 0) {
    out[0] = out[1] = out[2] = out[3] = NAN;
    return;
  }
  out[0] = fz_model_E(env->model) * pk.strain;
  out[1] = pk.strain;
  out[2] = pk.beam;
  out[3] = pk.s0;
}

static const fz_quantity_info table[] = {
    {"torque",
     FZ_Q_TORQUE,
     "reaction torque of the drive, N mm",
     FZ_NEED_STATE,
     ANY_SOLVER,
     NULL,
     1,
     1,
     {"torque_Nmm"},
     "fig7-torque-normalised",
     fill_torque},
    {"stiffness",
     FZ_Q_STIFFNESS,
     "equivalent stiffness dT/dtheta, N mm/rad",
     FZ_NEED_FIRST,
     STATIC_ONLY,
     "stiffness is a quasi-static quantity (dT/dtheta along the equilibrium "
     "path); drop it from output.quantities or use solver: {kind: static}",
     1,
     1,
     {"stiffness_Nmm_per_rad"},
     "fig8-stiffness",
     fill_stiffness},
    {"fixed_centrode",
     FZ_Q_FIXED_CENTRODE,
     "instantaneous centre of rotation in the fixed frame, mm",
     FZ_NEED_FIRST,
     ANY_SOLVER,
     NULL,
     1,
     2,
     {"c1x_mm", "c1y_mm"},
     "fig3-centrodes fig3-centrodes-detail",
     fill_fixed_centrode},
    {"moving_centrode",
     FZ_Q_MOVING_CENTRODE,
     "instantaneous centre of rotation in the body-2 frame, mm",
     FZ_NEED_FIRST,
     ANY_SOLVER,
     NULL,
     1,
     2,
     {"c2x_mm", "c2y_mm"},
     "fig3-centrodes fig3-centrodes-detail",
     fill_moving_centrode},
    {"icr_distance",
     FZ_Q_ICR_DISTANCE,
     "distance of the instantaneous centre from the ideal pivot, mm",
     FZ_NEED_FIRST,
     ANY_SOLVER,
     NULL,
     1,
     1,
     {"icr_distance_mm"},
     "fig4-icr-distance",
     fill_icr_distance},
    {"inflection",
     FZ_Q_INFLECTION,
     "inflection circle: diameter and centre, mm",
     FZ_NEED_SECOND,
     ANY_SOLVER,
     NULL,
     1,
     3,
     {"inflection_diameter_mm", "inflection_cx_mm", "inflection_cy_mm"},
     "fig5-inflection-diameter fig6-inflection-circles",
     fill_inflection},
    {"reference_point",
     FZ_Q_REFERENCE_POINT,
     "body-2 reference point, mm",
     FZ_NEED_STATE,
     ANY_SOLVER,
     NULL,
     0,
     2,
     {"refx_mm", "refy_mm"},
     "",
     fill_reference_point},
    {"frequencies",
     FZ_Q_FREQUENCIES,
     "three lowest natural frequencies with the drive held, Hz",
     FZ_NEED_MODES,
     STATIC_ONLY,
     "natural frequencies are those of the system linearised about "
     "quasi-static equilibria; ask for them with solver: {kind: static}",
     0,
     FZ_NFREQ,
     {"f1_Hz", "f2_Hz", "f3_Hz"},
     "",
     fill_frequencies,
     0,
     NULL},
    {"stress",
     FZ_Q_STRESS,
     "largest surface stress and strain over the beams, and where: MPa, -, "
     "the beam, mm",
     FZ_NEED_STATE,
     ANY_SOLVER,
     NULL,
     0,
     4,
     {"stress_max_MPa", "strain_max", "stress_beam", "stress_s0_mm"},
     "",
     fill_stress,
     1u << 2,
     NULL},
    {"shape",
     FZ_Q_SHAPE,
     "the deformed hinge: centre line, surfaces, thickness and surface "
     "stresses of every beam, in CASE-shape.csv",
     FZ_NEED_STATE,
     ANY_SOLVER,
     NULL,
     0,
     0,
     {NULL},
     "fig-shape",
     NULL,
     0,
     "-shape.csv"},
    {"support_stiffness",
     FZ_Q_SUPPORT,
     "tangent stiffness of body 2 at its reference point, fixed frame (rows "
     "force x, force y, moment; columns x, y, theta): N/mm, N/rad, N, "
     "N mm/rad; and the weakest bearing direction's, N/mm",
     FZ_NEED_SUPPORT,
     STATIC_ONLY,
     "the support stiffness belongs to quasi-static equilibria; ask for it "
     "with solver: {kind: static}",
     0,
     10,
     {"kxx_N_per_mm", "kxy_N_per_mm", "kxt_N_per_rad", "kyx_N_per_mm",
      "kyy_N_per_mm", "kyt_N_per_rad", "ktx_N", "kty_N", "ktt_Nmm_per_rad",
      "support_min_N_per_mm"},
     "fig-support",
     fill_support,
     0,
     NULL},
};
#define NROWS (sizeof table / sizeof table[0])

size_t fz_quantity_count(void) {
  return NROWS;
}

const fz_quantity_info *fz_quantity_get(size_t i) {
  return i < NROWS ? &table[i] : NULL;
}

const fz_quantity_info *fz_quantity_find(const char *word, size_t len) {
  for (size_t i = 0; i < NROWS; ++i)
    if (strlen(table[i].word) == len && memcmp(table[i].word, word, len) == 0)
      return &table[i];
  return NULL;
}

const fz_quantity_info *fz_quantity_by_bit(unsigned bit) {
  for (size_t i = 0; i < NROWS; ++i)
    if (table[i].bit == bit)
      return &table[i];
  return NULL;
}

const char *fz_quantity_name(unsigned bit) {
  const fz_quantity_info *q = fz_quantity_by_bit(bit);
  return q ? q->word : NULL;
}

size_t fz_quantity_slot(const fz_quantity_info *q) {
  size_t slot = 0;
  for (const fz_quantity_info *r = table; r < q; ++r)
    slot += (size_t)r->ncolumns;
  return slot;
}

unsigned fz_quantities_default(void) {
  unsigned mask = 0;
  for (size_t i = 0; i < NROWS; ++i)
    if (table[i].is_default)
      mask |= table[i].bit;
  return mask;
}

int fz_quantities_order(unsigned mask) {
  int order = 0;
  for (size_t i = 0; i < NROWS; ++i) {
    /* The support stiffness solves with the path tangent: first order. */
    const int need =
        table[i].need == FZ_NEED_SUPPORT ? FZ_NEED_FIRST : table[i].need;
    if ((mask & table[i].bit) && need <= FZ_NEED_SECOND && need > order)
      order = need;
  }
  return order;
}

int fz_quantities_need_support(unsigned mask) {
  for (size_t i = 0; i < NROWS; ++i)
    if ((mask & table[i].bit) && table[i].need == FZ_NEED_SUPPORT)
      return 1;
  return 0;
}

int fz_quantities_need_modes(unsigned mask) {
  for (size_t i = 0; i < NROWS; ++i)
    if ((mask & table[i].bit) && table[i].need == FZ_NEED_MODES)
      return 1;
  return 0;
}

/* Is @p word one of the space-separated words of @p list? */
static int listed(const char *list, const char *word) {
  const size_t n = strlen(word);
  for (const char *p = list; *p;) {
    const char *e = strchr(p, ' ');
    const size_t len = e ? (size_t)(e - p) : strlen(p);
    if (len == n && memcmp(p, word, n) == 0)
      return 1;
    p += len;
    while (*p == ' ')
      ++p;
  }
  return 0;
}

int fz_quantities_drawn_in(unsigned mask, const char *figure) {
  for (size_t i = 0; i < NROWS; ++i)
    if ((mask & table[i].bit) && listed(table[i].figures, figure))
      return 1;
  return 0;
}
