/**
 * @file quantity.h
 * @brief The table of output quantities: one row per quantity, read by
 * every layer.
 *
 * A row says everything flexzoo knows about a quantity: its word in a
 * scenario's `output.quantities`, what it needs from the solver (nothing
 * beyond the converged state, first or second path derivatives, or mass
 * matrices and a modal analysis), the solver kinds that have it, its CSV
 * columns with their units, the figures that draw it, and the function
 * that computes its values at a point of the path. The scenario parser,
 * the case runner, the CSV and JSON writers and the plots all read this
 * table; adding a quantity is one row and the code that computes it.
 *
 * The row order is the CSV column order (DESIGN.md §4); row i has the bit
 * 1 << i of the output.quantities mask.
 */
#ifndef FLEXZOO_QUANTITY_H
#define FLEXZOO_QUANTITY_H

#include <stddef.h>

#include <flexzoo/settings.h>
#include <flexzoo/solver.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Output quantities (bit mask): bit i is row i of the table. */
enum fz_quantity {
  FZ_Q_TORQUE = 1u << 0,          /**< torque_Nmm */
  FZ_Q_STIFFNESS = 1u << 1,       /**< stiffness_Nmm_per_rad */
  FZ_Q_FIXED_CENTRODE = 1u << 2,  /**< c1x_mm, c1y_mm */
  FZ_Q_MOVING_CENTRODE = 1u << 3, /**< c2x_mm, c2y_mm */
  FZ_Q_ICR_DISTANCE = 1u << 4,    /**< icr_distance_mm */
  FZ_Q_INFLECTION = 1u << 5,      /**< inflection_diameter_mm, _cx_, _cy_ */
  FZ_Q_REFERENCE_POINT = 1u << 6, /**< refx_mm, refy_mm */
  FZ_Q_FREQUENCIES = 1u << 7,     /**< f1_Hz, f2_Hz, f3_Hz */
  FZ_Q_STRESS = 1u << 8,          /**< stress_max_MPa, strain_max, ... */
  FZ_Q_SHAPE = 1u << 9,           /**< CASE-shape.csv: the deformed hinge */
  FZ_Q_SUPPORT = 1u << 10         /**< kxx_N_per_mm .. ktt, support_min */
};

/** What a quantity needs from the solver at an output point. */
enum fz_quantity_need {
  FZ_NEED_STATE = 0,  /**< the converged state only */
  FZ_NEED_FIRST = 1,  /**< first path derivatives (z', T') */
  FZ_NEED_SECOND = 2, /**< second path derivatives (z'') */
  FZ_NEED_MODES = 3,  /**< mass matrices and a modal analysis */
  FZ_NEED_SUPPORT = 4 /**< the support stiffness: extra solves with the
                           factored KKT matrix and the path tangent */
};

/** Most CSV columns of one quantity. */
#define FZ_QUANTITY_MAX_COLUMNS 10
/** Most values of one output row, all quantities together. */
#define FZ_SAMPLE_MAX 64

/** What a quantity's function may read besides the path point. */
typedef struct fz_quantity_env {
  const fz_model *model; /**< the model the point belongs to */
  double pivot[2];       /**< its ideal pivot, mm */
  int dynamic;           /**< the point comes from the dynamic solver */
} fz_quantity_env;

/** Computes a quantity's columns at a point of the path into @p out
 * (ncolumns values; NaN where the point lacks what it needs; a label
 * column holds the index of a spline, whose label the writers print). */
typedef void (*fz_quantity_fill)(const fz_path_point *pt,
                                 const fz_quantity_env *env, double *out);

/** One row of the table. */
typedef struct fz_quantity_info {
  const char *word; /**< in output.quantities, e.g. "torque" */
  unsigned bit;     /**< its fz_quantity bit */
  const char *doc;  /**< one line, with units */
  int need;         /**< enum fz_quantity_need */
  unsigned solvers; /**< solver kinds that have it: bits 1 << fz_solver_kind */
  const char *why_not; /**< why the other kinds do not, and what to do */
  int is_default;      /**< asked for when output.quantities is not given */
  int ncolumns;        /**< CSV columns (0: a file of its own) */
  const char *columns[FZ_QUANTITY_MAX_COLUMNS]; /**< names, unit suffixed */
  const char *figures; /**< figure stems that draw it, space-separated */
  fz_quantity_fill fill; /**< NULL for a file of its own */
  unsigned labels; /**< bit k: column k names a spline (its label) */
  const char *file; /**< the file of its own: "-shape.csv" after the case
                         name, or NULL */
} fz_quantity_info;

/** Number of rows of the table. */
size_t fz_quantity_count(void);
/** Row @p i (NULL when out of range). */
const fz_quantity_info *fz_quantity_get(size_t i);
/** Row of scenario word @p word (@p len bytes), NULL if unknown. */
const fz_quantity_info *fz_quantity_find(const char *word, size_t len);
/** Row of a single bit, NULL if it is not one. */
const fz_quantity_info *fz_quantity_by_bit(unsigned bit);
/** Canonical word of a quantity bit ("torque", ...), NULL if unknown. */
const char *fz_quantity_name(unsigned bit);
/** Index of row @p q's first value in an output row (fz_sample.v). */
size_t fz_quantity_slot(const fz_quantity_info *q);

/** The quantities asked for when a scenario does not say. */
unsigned fz_quantities_default(void);
/** Path-derivative order the quantities of @p mask need (0, 1 or 2). */
int fz_quantities_order(unsigned mask);
/** 1 when a quantity of @p mask needs mass matrices and a modal analysis. */
int fz_quantities_need_modes(unsigned mask);
/** 1 when a quantity of @p mask needs the support stiffness. */
int fz_quantities_need_support(unsigned mask);
/** 1 when figure @p name draws a quantity of @p mask. */
int fz_quantities_drawn_in(unsigned mask, const char *figure);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_QUANTITY_H */
