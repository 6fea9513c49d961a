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
  int plots;        /**< 0/1 */
  int stop_at_yield; /**< 0/1: the path ends where the stress reaches the
                          allowable one (material.yield_strength) */
  int shape_points;  /**< points per beam in CASE-shape.csv, >= 2 (41) */
  double shape_every_deg; /**< deg between its shapes, a multiple of
                               every (15) */
} fz_output;

/** A hinge parameter set in the scenario (validated against the plugin later).
 */
typedef struct fz_param_value {
  char name[FZ_NAME_MAX];
  double value;
  fz_mark mark; /**< where the key stands, for "unknown parameter" errors */
} fz_param_value;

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
  fz_mark solver_kind_mark; /**< where solver.kind was set (line 0: default) */
  fz_load loads[FZ_MAX_LOADS]; /**< constant loads on body 2 (DESIGN.md 6.1) */
  int nloads;
  fz_mark loads_mark; /**< the loads list (line 0: none given) */
} fz_case;

/** A parsed scenario file. */
typedef struct fz_scenario {
  char *file; /**< path as given */
  fz_case *cases;
  int ncases;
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

/** Free a scenario (NULL is fine). */
void fz_scenario_free(fz_scenario *s);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_SCENARIO_H */
