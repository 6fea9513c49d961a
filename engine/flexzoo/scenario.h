/**
 * @file scenario.h
 * @brief Scenario files (YAML, schema version 1): parse, validate, merge.
 *
 * A scenario holds one or more cases. `defaults:` are merged into every case
 * (a case's own keys win, key by key inside each mapping). Every error names
 * FILE:LINE:COL (1-based). The key names are a public contract: see
 * share/scenarios/reference.yaml for every key with its unit.
 */
#ifndef FLEXZOO_SCENARIO_H
#define FLEXZOO_SCENARIO_H

#include <flexzoo/plugin.h>
#include <flexzoo/quantity.h>
#include <flexzoo/settings.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Longest case name (a file stem) and plugin name, including NUL. */
#define FZ_NAME_MAX 64
/** Most hinge parameters one case may set. */
#define FZ_MAX_PARAMS 32
/** Most output rows of one case (output.every against the drive). */
#define FZ_MAX_ROWS 1000000
/** Most steps of one path: the static walk at solver.max_step, or the
 * dynamic run's time steps at solver.time_step. */
#define FZ_MAX_STEPS 1000000

/** Position of a node in the scenario file, 1-based. */
typedef struct fz_mark {
  unsigned line, col;
} fz_mark;

/** Output formats (bit mask). */
enum fz_format { FZ_FMT_CSV = 1u << 0, FZ_FMT_JSON = 1u << 1 };

/** What to write. */
typedef struct fz_output {
  double every_deg; /**< deg between output rows, > 0 */
  unsigned
      quantities; /**< enum fz_quantity mask (flexzoo/quantity.h), non-empty */
  unsigned formats; /**< enum fz_format mask, non-empty */
  int plots;        /**< 0: none, else enum fz_plot_format bits (SVG 1 always,
                         PNG 2): true is both, [svg] the SVG only */
  int stop_at_yield; /**< 0/1: the path ends where the stress reaches the
                          allowable one (material.yield_strength) */
  int shape_points;  /**< points per beam in CASE-shape.csv, >= 2 (41) */
  double shape_every_deg; /**< deg between its shapes, a multiple of
                               every (15) */
  int variants; /**< 0/1: a swept case writes each variant's rows to
                     NAME/00042.csv too (default 0: summary.csv only) */
  int report;   /**< 0/1: the case is in DIR/index.html, the run's report */
  int shape_for_report; /**< 1: the quantity shape was added for the
                             report's animation (not asked for: no
                             fig-shape) */
} fz_output;

/** A hinge parameter set in the scenario (validated against the plugin later).
 */
typedef struct fz_param_value {
  char name[FZ_NAME_MAX];
  double value;
  fz_mark mark; /**< where the key stands, for "unknown parameter" errors */
} fz_param_value;

/** Parameter studies (DESIGN.md 6.4): how the variants are formed. */
enum fz_sweep_mode {
  FZ_SWEEP_GRID = 0,  /**< every combination, the first axis slowest */
  FZ_SWEEP_ZIP = 1,   /**< the axes in lockstep (lists of one length) */
  FZ_SWEEP_RANDOM = 2 /**< uniform samples in the ranges (seeded) */
};
/** How one varied key takes its values. */
enum fz_axis_kind {
  FZ_AXIS_LINEAR = 0, /**< from, to, steps: equally spaced */
  FZ_AXIS_LOG = 1,    /**< from, to, steps: geometric (same sign, not 0) */
  FZ_AXIS_VALUES = 2  /**< values: [a, b, ...] as written */
};
/** Most keys one sweep varies. */
#define FZ_SWEEP_MAX_AXES 8
/** Most variants of one sweep. */
#define FZ_SWEEP_MAX_VARIANTS 1000000000UL
/** Most values of one axis (steps or a values list). */
#define FZ_SWEEP_MAX_STEPS 1000000

/** One varied key. */
typedef struct fz_sweep_axis {
  char path[96]; /**< the dotted path as written: "hinge.params.tmin" */
  fz_mark mark;  /**< where it stands under vary: */
  int kind;      /**< enum fz_axis_kind */
  double from, to; /**< linear and log ranges (random: its bounds) */
  size_t count;    /**< values of the axis (steps, or the list's length;
                        random ranges: 0) */
  char **values;   /**< FZ_AXIS_VALUES: each value's text as written */
  unsigned char *plain; /**< ... and whether it was a plain scalar */
  int integer;     /**< the key takes integers (range values are rounded) */
  int numeric;     /**< every value is a number (it can be plotted) */
} fz_sweep_axis;

/** A case's sweep: its axes and how they combine. */
typedef struct fz_sweep {
  int mode;                 /**< enum fz_sweep_mode */
  size_t samples;           /**< random: the variants */
  unsigned long long seed;  /**< random: the generator's seed (default 1) */
  int naxes;
  fz_sweep_axis axis[FZ_SWEEP_MAX_AXES];
  size_t nvariants;         /**< variants in all */
  fz_mark mark;             /**< the sweep mapping */
} fz_sweep;

/** One fully merged and validated case. */
typedef struct fz_case {
  char name[FZ_NAME_MAX]; /**< safe file stem: [A-Za-z0-9._-], not starting with
                             '.' */
  fz_mark mark;           /**< the case's mapping */
  char plugin[FZ_NAME_MAX]; /**< hinge plugin name */
  fz_mark plugin_mark;
  fz_param_value params[FZ_MAX_PARAMS];
  int nparams;
  fz_material material;
  double depth; /**< section depth (out of plane), mm, > 0 */
  fz_discretization disc;
  fz_drive drive;
  fz_solver_options solver;
  fz_output output;
  fz_mark hinge_mark;       /**< hinge.params (or hinge), for build errors */
  fz_body2 body2;           /**< body 2 (dynamic mode, frequencies) */
  fz_model_options model;   /**< how the beams stand for the real hinge
                                 (`model:`; zero: the paper's) */
  fz_mark solver_kind_mark; /**< where solver.kind was set (line 0: default) */
  fz_load loads[FZ_MAX_LOADS]; /**< constant loads on body 2 (DESIGN.md 6.1) */
  int nloads;
  fz_mark loads_mark; /**< the loads list (line 0: none given) */
  const fz_sweep *sweep; /**< its parameter study (NULL: a single case);
                              owned by the scenario */
  long variant;          /**< the variant this case is (-1: the case as
                              written) */
} fz_case;

/** A parsed scenario file. */
typedef struct fz_scenario {
  char *file; /**< path as given */
  fz_case *cases;
  int ncases;
  void *priv; /**< what the variants are made from (the parser's) */
} fz_scenario;

/** The built-in defaults (the paper's settings) every case starts from. */
void fz_case_defaults(fz_case *c);

/**
 * Parse and validate @p path. Returns NULL with @p err set to
 * "FILE:LINE:COL: message" on any error.
 */
fz_scenario *fz_scenario_load(const char *path, fz_error *err);

/** Same, from a memory buffer; @p name is used in messages. */
fz_scenario *fz_scenario_parse(const char *name, const char *text, size_t len,
                               fz_error *err);

/** Most errors fz_scenario_errors() reports by default (flexzoo check). */
#define FZ_CHECK_MAX_ERRORS 20

/**
 * Every error of scenario file @p path, not only the first: the parser goes
 * on after an error in a key, a section or a case (the checks across the
 * keys of a case with an error are left out: they would repeat it). At most
 * @p max go into @p errs; returns how many (0: the file is valid).
 */
int fz_scenario_errors(const char *path, fz_error *errs, int max);
/** The same for a memory buffer (@p name in the messages). */
int fz_scenario_parse_errors(const char *name, const char *text, size_t len,
                             fz_error *errs, int max);


/**
 * Variant @p v (0 .. sweep->nvariants - 1) of swept case @p ci: the case as
 * if the varied keys had been written into it with the variant's values,
 * merged and validated like any case (a bad combination is an error at the
 * sweep's FILE:LINE:COL). Safe to call from several threads at once.
 */
int fz_scenario_variant(const fz_scenario *s, int ci, size_t v, fz_case *out,
                        fz_error *err);

/**
 * The value axis @p k of sweep @p sw takes in variant @p v: its text as
 * substituted (what summary.csv shows) into @p text, and its number into
 * @p num (NaN for a word such as "graded"). Returns the text's length.
 */
size_t fz_sweep_value(const fz_sweep *sw, size_t v, int k, char text[48],
                      double *num);

/** Free a scenario (NULL is fine). */
void fz_scenario_free(fz_scenario *s);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_SCENARIO_H */
