/**
 * @file plugin.h
 * @brief The hinge plugin ABI: everything a hinge module needs, and nothing
 * else.
 *
 * A hinge plugin is a shared object that exports exactly one `const
 * fz_hinge_type` named by #FZ_PLUGIN_SYMBOL. The descriptor names the hinge,
 * documents its parameters and supplies a build callback. The engine calls
 * the callback with a builder and a table of builder functions
 * (#fz_builder_api, in the manner of SQLite's extension API table), so a
 * plugin links against nothing: it compiles with this header alone.
 *
 * Versioning (GStreamer's rule): the loader refuses a module whose
 * `abi_major` differs from #FZ_PLUGIN_ABI_MAJOR or whose `abi_minor` is newer
 * than #FZ_PLUGIN_ABI_MINOR, and one whose `size` is smaller than the
 * descriptor of ABI 1.0. New fields only ever go at the end of
 * #fz_hinge_type and #fz_builder_api and bump the minor; any other change
 * bumps the major and renames the exported symbol.
 *
 * Units everywhere: mm, N, MPa, N·mm, rad inside the engine (deg at the
 * user interface).
 */
#ifndef FLEXZOO_PLUGIN_H
#define FLEXZOO_PLUGIN_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/** ABI major version: a change here is incompatible. */
#define FZ_PLUGIN_ABI_MAJOR 1
/** ABI minor version: grows when fields are appended. */
#define FZ_PLUGIN_ABI_MINOR 3
/** Name of the one symbol every hinge module exports. */
#define FZ_PLUGIN_SYMBOL "fz_hinge_plugin_v1"

/** Define the exported descriptor of a module: `FZ_PLUGIN_DEFINE = {...};` */
#if defined(__GNUC__)
#define FZ_PLUGIN_DEFINE                                                       \
  __attribute__((visibility("default"))) const fz_hinge_type fz_hinge_plugin_v1
#else
#define FZ_PLUGIN_DEFINE const fz_hinge_type fz_hinge_plugin_v1
#endif

/** Maximum length of an error message, including the terminating NUL. */
#define FZ_ERROR_MAX 1024

/** Status plus message, filled by whoever fails (caller-owned). */
typedef struct fz_error {
  int status;             /**< 0 ok, <0 fatal, >0 recoverable */
  char msg[FZ_ERROR_MAX]; /**< human-readable reason, no trailing newline */
} fz_error;

/** Fill @p err (may be NULL) with a printf-style message; returns @p status. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 0)))
#endif
static inline int
fz_error_setv(fz_error *err, int status, const char *fmt, va_list ap) {
  if (err) {
    err->status = status;
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
  }
  return status;
}

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static inline int
fz_error_set(fz_error *err, int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fz_error_setv(err, status, fmt, ap);
  va_end(ap);
  return status;
}

/** The two rigid bodies: body 1 is fixed, body 2 is driven. */
enum fz_body_id { FZ_BODY_FIXED = 0, FZ_BODY_DRIVEN = 1 };

/** The two ends of a spline. */
enum fz_spline_end { FZ_START = 0, FZ_END = 1 };

/** One user-settable parameter of a hinge (a row of its parameter table). */
typedef struct fz_param {
  const char *name; /**< key in the scenario's `hinge.params` */
  /**
   * "mm", "-", "deg", ...: the unit the value is given in, in the scenario
   * and in the build callback's @p params alike (an angle in "deg" arrives
   * in degrees: convert it with M_PI / 180 before it meets the builder,
   * which works in rad).
   */
  const char *unit;
  double def;      /**< default: the paper's value */
  double min, max; /**< valid closed range */
  const char *doc; /**< one sentence */
} fz_param;

/**
 * In-plane thickness law t(s0) in mm, evaluated at the *reference* arc length
 * s0 ∈ [0, length] (mm). @p params are the hinge's parameter values, in the
 * order of its table. Called only while the model is built.
 */
typedef double (*fz_thickness_fn)(double s0, double length,
                                  const double *params);

/**
 * The same with user data (ABI 1.2, fz_builder_api::set_thickness_law):
 * one function can serve several beams, each with its own @p user, the
 * engine's copy of the plugin's data (alive as long as the model).
 */
typedef double (*fz_thickness_data_fn)(double s0, double length,
                                       const double *params, const void *user);

/** A beam, straight in its reference configuration, from a to b. */
typedef struct fz_spline_spec {
  double a[2];               /**< reference start point, mm */
  double b[2];               /**< reference end point, mm */
  fz_thickness_fn thickness; /**< NULL: constant thickness_const */
  double thickness_const;    /**< mm, used when thickness is NULL */
  const char *label;         /**< short name for messages ("P", "Q") */
} fz_spline_spec;

/**
 * Features of a thickness law, declared with fz_builder_api::add_breakpoint
 * (ABI 1.1) so that knot placement can follow them. With κ = M / EI(s) the
 * beam's curvature inherits the law's lack of smoothness; a spline only
 * converges at its degree's rate where its knots say so.
 */
enum fz_breakpoint_kind {
  /** t jumps (a step in the profile): a knot of multiplicity p − 1. */
  FZ_BREAK_THICKNESS = 1,
  /** t is continuous, t' jumps (a corner): multiplicity p − 2. */
  FZ_BREAK_SLOPE = 2,
  /** t and t' continuous, t'' jumps (a fillet meets a flat): p − 3. */
  FZ_BREAK_CURVATURE = 3,
  /**
   * t is continuous and |t'| infinite, t − t(s*) ~ |s − s*|^½ (a circular
   * or elliptical cut meets the edge of a body, usually at an end of the
   * beam): the knots are graded towards it by a power law.
   */
  FZ_BREAK_SINGULAR = 4
};

/** Opaque model under construction. */
typedef struct fz_builder fz_builder;

/**
 * The functions a plugin calls to build its model. Every function returns
 * a value ≥ 0 on success and < 0 with @p err filled on failure; a plugin
 * returns that status from its build callback.
 */
typedef struct fz_builder_api {
  size_t size;    /**< sizeof(fz_builder_api) of the engine */
  unsigned minor; /**< FZ_PLUGIN_ABI_MINOR of the engine */

  /** Add a beam; returns its index (0, 1, ...). */
  int (*add_spline)(fz_builder *b, const fz_spline_spec *spec, fz_error *err);

  /**
   * Clamp an end of a spline to a body: the end point is welded to the body
   * point it touches in the reference configuration, and the tangent stays
   * orthogonal to the body edge vector @p edge (given in the reference
   * configuration; paper eqs. 7 and 9).
   */
  int (*clamp)(fz_builder *b, int spline, int end, int body,
               const double edge[2], fz_error *err);

  /**
   * Weld two splines at reference arc-length fractions @p at1 and @p at2
   * ∈ [0, 1]: the points coincide and the angle between the tangents keeps
   * its reference value (paper eq. 10). @p rigid = 0 joins the points only.
   */
  int (*join)(fz_builder *b, int spline1, double at1, int spline2, double at2,
              int rigid, fz_error *err);

  /**
   * Body-2 reference point for the invariants and the output, and the origin
   * of the body-2 frame (for the moving centrode), both in reference global
   * coordinates, mm.
   */
  int (*set_reference_point)(fz_builder *b, const double point[2],
                             const double frame_origin[2], fz_error *err);

  /** Ideal pivot: the point an ideal revolute joint would sit at, mm. */
  int (*set_pivot)(fz_builder *b, const double point[2], fz_error *err);

  /* ---- ABI 1.1: check `api->minor >= 1` (or use FZ_API_HAS) first ---- */

  /**
   * Declare a feature of spline @p spline's thickness law at the reference
   * arc-length fraction @p at ∈ [0, 1] (0 and 1: its ends), of kind @p kind
   * (#fz_breakpoint_kind). Graded knots (`knots: graded`, and every case
   * that asks for an accuracy) place knots of the right multiplicity there
   * or grade towards it; uniform knots (the paper's model) ignore it.
   */
  int (*add_breakpoint)(fz_builder *b, int spline, double at, int kind,
                        fz_error *err);

  /* ---- ABI 1.2: check with FZ_API_HAS first ---- */

  /**
   * The out-of-plane width of spline @p spline as a multiple @p factor
   * (> 0) of the scenario's section depth (1: the same; the wide middle
   * strip of a three-strip cross-spring: 2). EA, EI and the mass scale
   * with it; the stresses are the section's own.
   */
  int (*set_depth_factor)(fz_builder *b, int spline, double factor,
                          fz_error *err);

  /**
   * Spline @p spline's thickness law with user data: @p law(s0, length,
   * params, data) replaces the spec's law and constant. The engine copies
   * the @p size bytes at @p user (a plain struct: no pointers into the
   * plugin's stack) and hands the law its copy, which lives as long as
   * the model: the build callback's locals are gone by the time the
   * thickness is evaluated, and models of other parameter values may be
   * built in other threads at the same time. @p size 0 hands the law
   * @p user itself, which must then outlive every model (static data).
   */
  int (*set_thickness_law)(fz_builder *b, int spline, fz_thickness_data_fn law,
                           const void *user, size_t size, fz_error *err);

  /**
   * An intermediate rigid body, free in the plane, for compound hinges:
   * returns its id (2, 3, ...; bodies 1 and 2 of the messages are
   * FZ_BODY_FIXED and FZ_BODY_DRIVEN, this one is body id + 1), which
   * clamp accepts like the others. Its frame origin is @p origin (mm, in
   * the reference configuration), its centre of mass; @p mass (t) and
   * @p inertia about it (t·mm²) count in dynamic runs and frequencies, 0
   * for a massless body. It must be held by the beams clamped to it.
   */
  int (*add_body)(fz_builder *b, const double origin[2], double mass,
                  double inertia, fz_error *err);

  /**
   * Make spline @p spline pre-curved: its reference centre line from a to
   * b is the circular arc whose tangent turns by @p sweep rad (positive:
   * counter-clockwise, |sweep| < 2π) instead of the chord; its length is
   * the arc's, and the thickness law's s0 runs along it. At a, the tangent
   * is the chord's direction turned by −sweep/2 (clamp edges must be
   * orthogonal to the end tangents). The reference shape is stress-free.
   */
  int (*set_arc)(fz_builder *b, int spline, double sweep, fz_error *err);

  /* ---- ABI 1.3: check with FZ_API_HAS first ---- */

  /**
   * The direction @p face (reference configuration, any length) of the
   * body's surface where end @p end of spline @p spline is clamped (clamp
   * first), when the beam does not meet it at right angles: a cross's
   * leaves meet the bodies' vertical faces at 45 deg. Only `junctions:
   * elastic` uses it: a strip meeting its body obliquely has a shorter root
   * (0.10 t at 45 deg against 0.42 t at right angles; model.c). Without it
   * the face is taken along the clamp's edge vector (a normal root).
   */
  int (*set_clamp_face)(fz_builder *b, int spline, int end,
                        const double face[2], fz_error *err);
} fz_builder_api;

/**
 * Whether the engine's builder table has member @p fn: true when the
 * engine is at least as new as the ABI minor that added it. A plugin built
 * against a newer header may run in an older engine; it checks before it
 * calls (`if (FZ_API_HAS(api, add_breakpoint)) ...`).
 */
#define FZ_API_HAS(api, fn)                                                    \
  ((api)->size >= offsetof(fz_builder_api, fn) + sizeof((api)->fn) &&          \
   (api)->fn != NULL)

/** A hinge type: the one exported object of a plugin (cf. gsl_interp_type). */
typedef struct fz_hinge_type {
  unsigned abi_major;      /**< FZ_PLUGIN_ABI_MAJOR */
  unsigned abi_minor;      /**< FZ_PLUGIN_ABI_MINOR */
  size_t size;             /**< sizeof(fz_hinge_type) */
  const char *name;        /**< unique, as in `hinge: {plugin: NAME}` */
  const char *version;     /**< the plugin's own version */
  const char *description; /**< one line for `flexzoo list` */
  const char *notes;       /**< modelling choices, for `flexzoo describe` */
  const fz_param *params;  /**< parameter table */
  size_t nparams;          /**< rows in params */
  /** Build the model; @p params holds a value for every table row. */
  int (*build)(fz_builder *b, const fz_builder_api *api, const double *params,
               fz_error *err);

  /* ---- ABI 1.2 (the engine reads them only when `size` covers them) ---- */

  /** #fz_hinge_flags the hinge declares, checked by `flexzoo verify`. */
  unsigned flags;
  /**
   * How many beam ends the hinge clamps to body 2 (0: not declared);
   * `flexzoo verify` fails a model that clamps fewer (a forgotten clamp
   * runs, at a fraction of the stiffness).
   */
  unsigned body2_clamps;
} fz_hinge_type;

/** Declarations of a hinge (fz_hinge_type::flags, ABI 1.2). */
enum fz_hinge_flags {
  /**
   * Mirror-symmetric about a line through the pivot (for every value of
   * its parameters): driven by −θ it is the mirror image of itself driven
   * by θ, so the torque is odd, τ(−θ) = −τ(θ), and the distance of the
   * reference point from the pivot is even.
   */
  FZ_HINGE_MIRROR = 1u << 0
};

/** Whether hinge descriptor @p t has member @p field (ABI 1.2 and later). */
#define FZ_TYPE_HAS(t, field)                                                  \
  ((t)->size >= offsetof(fz_hinge_type, field) + sizeof((t)->field))

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_PLUGIN_H */
