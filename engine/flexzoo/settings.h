/**
 * @file settings.h
 * @brief The settings the numerics take: material, discretisation, drive,
 * solver, body 2. Plain C structs, filled by the scenario parser or by a
 * program that calls the engine directly; nothing here knows YAML.
 *
 * Units: mm, N, MPa, t/mm^3, s, deg (the angles of a drive).
 */
#ifndef FLEXZOO_SETTINGS_H
#define FLEXZOO_SETTINGS_H

#ifdef __cplusplus
extern "C" {
#endif

/** Material (MPa, -, t/mm^3). */
typedef struct fz_material {
  double E;  /**< Young's modulus, MPa, > 0 */
  double nu; /**< Poisson's ratio, -, in (-1, 0.5) (recorded; the beam model
                does not use it) */
  double density; /**< t/mm^3, > 0 (dynamic mode only) */
  double yield_strength; /**< MPa, > 0; 0: not given (no allowable
                              rotation, no yield warning) */
  double safety_factor;  /**< >= 1 (default 1): the allowable stress is
                              yield_strength / safety_factor */
} fz_material;

/** Knot placement. */
enum fz_knots {
  FZ_KNOTS_UNIFORM =
      0, /**< clamped uniform knots, control points equally spaced (paper) */
  FZ_KNOTS_GRADED =
      1 /**< knots graded by the compliance, C1 breaks at junctions */
};

/** How the beams stand for the real, one-piece hinge (DESIGN.md 6.5;
 * scenario key `model:`). The zero value is the paper's model. */
enum fz_junctions {
  FZ_JUNCTIONS_RIGID = 0,  /**< beams clamped in rigid bodies (the paper) */
  FZ_JUNCTIONS_ELASTIC = 1 /**< the bodies are of the beams' material: every
                                clamped end gets a strip's root compliance */
};
enum fz_section_model {
  FZ_SECTION_PLANE_STRESS = 0, /**< E (a thin part: the paper) */
  FZ_SECTION_PLANE_STRAIN = 1, /**< E / (1 - nu^2) (a deep part) */
  FZ_SECTION_AUTO = 2          /**< E / (1 - nu^2 phi), phi from the depth
                                    over the compliant length */
};
enum fz_notch_model {
  FZ_NOTCH_BEAM = 0,      /**< the thickness law alone (the paper) */
  FZ_NOTCH_ELASTICITY = 1 /**< where the thickness varies, EI corrected to
                               2-D elasticity (fz_notch_factor) */
};
typedef struct fz_model_options {
  int junctions; /**< enum fz_junctions */
  int section;   /**< enum fz_section_model */
  int notch;     /**< enum fz_notch_model */
} fz_model_options;

/**
 * The root compliance of a strip of thickness t built into a body of its
 * own material, as the extra free length per clamped end over t: the strip
 * turns at its root as if it were FZ_ROOT_LENGTH t longer. Our 2-D
 * plane-stress FE of leaves built into blocks of their material
 * (tests/bench/fe, RESULTS.md "Issue 19"), extrapolated in the mesh: 0.421,
 * 0.422, 0.423 at t/L = 0.025, 0.05, 0.1 (0.44 at 0.25); O'Donnell (J.
 * Appl. Mech., 1960) has about 0.42.
 */
#define FZ_ROOT_LENGTH 0.42

/**
 * Elastic junctions at a welded crossing (the solid cross, a joined
 * cross-spring): the half-length of the crossing's rigid core along each
 * beam, over t, where the beams cross at 60, 90 and 120 deg (the angle
 * between their directions from body 1 to body 2). Calibrated on our
 * plane-stress FE one piece (RESULTS.md "Issue 19"); the half-overlap
 * on the centre line, t / (2 sin gamma), is 0.577, 0.5 and 0.577 t.
 */
#define FZ_WELD_CORE_60 0.113
#define FZ_WELD_CORE_90 0.180
#define FZ_WELD_CORE_120 0.380

/**
 * The saturation of the slope term of the notch correction
 * (fz_notch_factor, model.notch: elasticity): S = h'^2 / (1 + c h'^2).
 * The leading order (S = h'^2) is derived, not fitted; c is the one
 * constant calibrated, on our plane-stress FE of circular and elliptical
 * notches and filleted leaves (tests/bench/fe, RESULTS.md "Issue 19").
 */
#define FZ_NOTCH_SLOPE_SAT 0.5
/**
 * The neck's t/rho up to which model.notch: elasticity was validated
 * against our plane-stress FE (circular, elliptical and parabolic notches,
 * nu 0.3 and 0.45: within 0.1 %, its calibration being a 2-D solution of
 * the same strip); beyond it a run warns.
 */
#define FZ_NOTCH_VALIDATED 1.0
/** The saturation of the stress concentration (fz_notch_kt), fitted to our
 * FE's Kt of necks: 1.0080, 1.0198, 1.0392, 1.0952, 1.1836 at t/rho =
 * 0.04, 0.1, 0.2, 0.5, 1 (DESIGN.md 6.5: 1.008, 1.020, 1.039, 1.18), with
 * the window below. */
#define FZ_NOTCH_KT_SAT 0.20
/** The stress concentration takes the law's curvature term averaged over
 * +- this many half-thicknesses: where a fillet's arc meets its flat the
 * curvature jumps, the surface stress does not (our FE: a fillet's Kt - 1
 * is 0.79 of a neck's of the same t/r, for t/r 0.1 to 1). Fitted with the
 * saturation on necks and fillets together (RESULTS.md "Issue 19"). */
#define FZ_NOTCH_KT_WINDOW 0.28
/** section: auto: phi = x^3 / (x^3 + A x^2 + B), x the depth over the
 * compliant length (model.c, section_phi); fitted to our 3-D FE. */
#define FZ_SECTION_A 1.4
#define FZ_SECTION_B 11.0

/** Discretisation of every beam of a case. */
typedef struct fz_discretization {
  int control_points;      /**< per spline, > degree */
  int degree;              /**< B-spline degree p, 2..10 */
  int quadrature;          /**< Gauss points per knot span, 1..20 */
  int knots;               /**< enum fz_knots */
  int membrane_quadrature; /**< Gauss points per span for the axial strain
                                term, 0: the same as quadrature (reduced
                                integration against membrane locking) */
  double accuracy; /**< > 0: the control points are chosen until the error
                        estimate is below this (DESIGN.md 6.3); then
                        control_points is where the search starts */
  int estimate;    /**< with fixed control points: estimate the error */
} fz_discretization;

/** The accuracy of a case whose scenario gives no control points. */
#define FZ_DEFAULT_ACCURACY 1e-6

/** Drive profiles. */
enum fz_profile { FZ_PROFILE_RAMP = 0, FZ_PROFILE_SMOOTH = 1 };

/** What the path walks (DESIGN.md 6.1). */
enum fz_drive_kind {
  FZ_DRIVE_ROTATION = 0, /**< body-2 angle prescribed, translation free (the
                              paper); loads applied first, then held */
  FZ_DRIVE_LOAD = 1      /**< body 2 free in x, y, theta; the loads scaled by a
                              load factor walking from .. to */
};

/** Prescribed rotation of body 2, or the load factor's walk. */
typedef struct fz_drive {
  double from_deg, to_deg; /**< deg, from != to (kind load: load factors) */
  double duration;         /**< s, > 0 (dynamic mode) */
  int profile;             /**< enum fz_profile */
  int kind;                /**< enum fz_drive_kind */
} fz_drive;

/** Kinds of loads on body 2. */
enum fz_load_kind { FZ_LOAD_FORCE = 0, FZ_LOAD_MOMENT = 1 };

/** Most loads on body 2. */
#define FZ_MAX_LOADS 16

/** A constant external load on body 2 (DESIGN.md 6.1). */
typedef struct fz_load {
  int kind;        /**< enum fz_load_kind */
  double force[2]; /**< N, (Fx, Fy): in the fixed frame, or for a follower
                        the body-2 frame (= the fixed one in the reference) */
  double moment;   /**< N mm, counter-clockwise positive */
  int at_given;    /**< 0: at the body-2 reference point */
  double at[2];    /**< mm, the body-2 point, in the reference configuration */
  int follower;    /**< 1: turns with body 2 (frame: body); 0: dead (fixed) */
} fz_load;

/** Solver kinds. */
enum fz_solver_kind { FZ_SOLVER_STATIC = 0, FZ_SOLVER_DYNAMIC = 1 };

/** Solver settings. */
typedef struct fz_solver_options {
  int kind;            /**< enum fz_solver_kind */
  double tolerance;    /**< relative Newton tolerance, in (0, 1e-2] */
  int max_iterations;  /**< Newton iterations per step, >= 1 (default 25) */
  double max_step_deg; /**< largest path step, deg, > 0 (default 5) */
  double time_step;    /**< dynamic: time step, s (0: duration / 1000) */
  double rho_inf;      /**< dynamic: generalized-alpha spectral radius at
                            infinite frequency, [0, 1] (default 0.8) */
  int continuation;    /**< enum fz_continuation (static solver) */
} fz_solver_options;

/** How a quasi-static path meets a limit point. */
enum fz_continuation {
  FZ_CONTINUATION_PARAMETER = 0, /**< steps in the drive angle or load
                                      factor: the path stops at a critical
                                      point */
  FZ_CONTINUATION_ARCLENGTH = 1  /**< past a limit point by pseudo-arclength
                                      steps; bifurcations are reported and
                                      the path stays on its branch */
};

/** Rigid body 2 for the dynamic mode and the natural frequencies: a block
 * of the material's density, width x height x section depth, centred on the
 * body-2 frame origin (the paper's body 2: x from 150 to 250 mm). */
typedef struct fz_body2 {
  double width, height; /**< mm, >= 0 (default 100 x 100) */
  double mass;          /**< t; < 0 (default): from density and size */
  double inertia;       /**< t mm^2 about the frame origin; < 0: from size */
} fz_body2;

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_SETTINGS_H */
