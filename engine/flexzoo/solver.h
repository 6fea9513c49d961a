/**
 * @file solver.h
 * @brief The quasi-static path-following solver.
 *
 * At every drive angle the KKT system ∇U − Φ_qᵀλ = 0, Φ(q, θ) = 0 is solved
 * by Newton's method. The reaction torque is the drive's multiplier
 * (positive when it turns body 2 counter-clockwise). Steps are adaptive;
 * the solver lands exactly on every output angle and hands each converged
 * point to a callback. Path derivatives (z', T', z'') come from
 * differentiating the equilibrium along the path with the factored KKT
 * matrix, never from differences of sampled output.
 */
#ifndef FLEXZOO_SOLVER_H
#define FLEXZOO_SOLVER_H

#include <flexzoo/model.h>
#include <flexzoo/settings.h>

#ifdef __cplusplus
extern "C" {
#endif

/** A converged point of the equilibrium path. */
typedef struct fz_path_point {
  double theta;     /**< drive angle, rad (drive.kind load: body 2's
                         rotation, a result) */
  double load_factor; /**< drive.kind load: the path parameter; else the
                           loads' factor (1 once applied) */
  double torque;    /**< reaction torque T, N·mm */
  double dtorque;   /**< dT/dθ, N·mm/rad (order ≥ 1) */
  double z[2];      /**< body-2 reference point, mm */
  double dz[2];     /**< dz/dθ, mm/rad (order ≥ 1) */
  double d2z[2];    /**< d²z/dθ², mm/rad² (order 2) */
  double origin[2]; /**< body-2 frame origin, mm */
  int order;        /**< path derivatives available: 0, 1 or 2 */
  int iterations;   /**< Newton iterations of the step that reached it */
  double residual;  /**< scaled residual norm at convergence */
  const double *q;  /**< generalised coordinates, valid during the callback */
  const double *lambda; /**< multipliers divided by E * depth (the solver
                             works in units of the section's stiffness),
                             valid during the callback; torque is in N mm */
  double time;          /**< s (dynamic mode; the static solver leaves 0) */
  int nfreq;            /**< natural frequencies computed (0 or FZ_NFREQ) */
  double freq[3];       /**< lowest natural frequencies, Hz */
  int unstable;         /**< the modal analysis found a mode of negative
                             stiffness (reported at 0 Hz) */
  int has_support;      /**< support[] computed (FZ_PATH_SUPPORT) */
  /** Tangent stiffness of body 2 at its reference point, fixed frame, the
   * beams in equilibrium (condensed), the loads' geometric stiffness
   * included: rows force x, force y, moment; columns x, y, theta (N/mm,
   * N/rad, N, N mm/rad), row-major (DESIGN.md 6.2). */
  double support[9];
} fz_path_point;

/** Number of natural frequencies reported. */
#define FZ_NFREQ 3
/** Add to the @p order argument of the solvers to get natural frequencies
 * at every output point (needs fz_model_set_mass). */
#define FZ_PATH_FREQUENCIES 16
/** Add to @p order to get the support stiffness at every output point
 * (static solver; needs order >= 1: the path tangent is one of its
 * solves). */
#define FZ_PATH_SUPPORT 32

/** Called at every output angle; a non-zero return stops the run. */
typedef int (*fz_path_fn)(const fz_path_point *pt, void *ctx);

/** What the run did and what it cost. */
typedef struct fz_solver_stats {
  long steps;           /**< accepted path steps */
  long rejected;        /**< steps cut back */
  long iterations;      /**< Newton iterations in all */
  long factorizations;  /**< KKT factorisations */
  double max_residual;  /**< largest scaled residual at convergence */
  double max_update;   /**< dynamic: the largest last Newton update of a
                            converged time step (its residual is not
                            evaluated) */
  double time_assembly; /**< s (wall clock) in assembly */
  double time_linear;   /**< s (wall clock) in factorisation and solves */
  double time_derivs;   /**< s (wall clock) in path derivatives */
  size_t bandwidth;     /**< half bandwidth of the ordered KKT matrix */
  /** Critical points met, in path order: the path stops at the first
   * unless it continues by arc length (then limit points are passed and
   * bifurcations reported while it stays on its branch). */
  int ncritical;
  struct {
    int kind;         /**< enum fz_critical_kind */
    double parameter; /**< drive angle (rad) or load factor there */
    double theta;     /**< body 2's rotation there, rad */
  } critical[8];
  int passed_critical; /**< 1: an arc-length walk went on through them */
} fz_solver_stats;

/** Most critical points recorded along one path. */
#define FZ_MAX_CRITICAL 8

/** Kinds of critical points of an equilibrium path. */
enum fz_critical_kind {
  FZ_CRITICAL_BIFURCATION = 1, /**< another branch crosses (buckling) */
  FZ_CRITICAL_LIMIT = 2        /**< the path turns back (snap-through) */
};

/**
 * Walk the equilibrium path of @p m from the reference configuration
 * (θ = 0) to drive->from_deg silently, then to drive->to_deg, calling @p fn
 * at from_deg, every @p every_deg, and to_deg. @p order (0, 1, 2) is the
 * order of path derivatives to compute at output points. Returns 0, or < 0
 * with @p err naming the angle, the residual and the likely cause.
 *
 * Loads on body 2 (fz_model_set_loads) are applied at from_deg first. With
 * drive->kind FZ_DRIVE_LOAD (and fz_model_release_rotation) the path
 * parameter is the loads' factor instead: from, to and every are load
 * factors, and the points' theta is body 2's rotation, their path
 * derivatives with respect to it by the chain rule (order 0 where it does
 * not turn). Where the path meets a critical point (the KKT determinant
 * changes sign) it stops there, the point located by bisection to the
 * tolerance and classified in stats->critical; the points before it have
 * been handed to @p fn and the run returns 0.
 */
int fz_static_run(fz_model *m, const fz_solver_options *opt,
                  const fz_drive *drive, double every_deg, int order,
                  fz_path_fn fn, void *ctx, fz_solver_stats *stats,
                  fz_error *err);

/** A function of the state whose first zero along the path the solver
 * locates (g < 0 before it): the stress reaching the allowable one. */
typedef double (*fz_path_event_fn)(const fz_model *m, const double *x,
                                   void *ctx);

/** An event watched along the output part of the path. */
typedef struct fz_path_event {
  fz_path_event_fn g; /**< NULL: none */
  void *ctx;
  int stop;     /**< 1: the path ends at the event (its point is the last
                     handed to the callback) */
  int found;    /**< out: 1 when g reached 0 */
  double theta; /**< out: where, rad (located to 1e-12 by Newton solves at
                     trial angles between accepted steps, not interpolated) */
  double gmax;  /**< out: the largest g at any accepted step */
} fz_path_event;

/** fz_static_run watching an event (@p ev may be NULL). */
int fz_static_run_events(fz_model *m, const fz_solver_options *opt,
                         const fz_drive *drive, double every_deg, int order,
                         fz_path_fn fn, void *ctx, fz_path_event *ev,
                         fz_solver_stats *stats, fz_error *err);

/** The dynamic solver's time step, s: opt->time_step, or duration / 1000
 * when that is 0. */
double fz_dynamic_time_step(const fz_solver_options *opt,
                            const fz_drive *drive);

/**
 * Dynamic run: the drive profile over drive->duration (ramp: the paper's
 * linear ramp, started from rest, so the drive velocity jumps at t = 0;
 * smooth: zero velocity and acceleration at both ends), integrated with the
 * generalized-alpha method of Arnold & Brüls for the index-3 DAE, time step
 * opt->time_step (0: duration / 1000), landing on every output angle. The
 * model needs fz_model_set_mass. At output points the torque is the drive
 * multiplier and the path derivatives come from velocities and
 * accelerations (z' = ż/θ̇, z'' = (z̈ − z'θ̈)/θ̇², DESIGN.md §3); points
 * where body 2 does not turn (θ̇ below 1e-6 of the mean drive rate: the
 * start from rest and the ends of a smooth profile) are passed with
 * order 0. @p order: as fz_static_run (at most 2, no
 * stiffness). @p energy (may be NULL) receives, at the end, the drive work,
 * elastic and kinetic energy (N mm).
 */
int fz_dynamic_run(fz_model *m, const fz_solver_options *opt,
                   const fz_drive *drive, double every_deg, int order,
                   fz_path_fn fn, void *ctx, fz_solver_stats *stats,
                   double energy[3], fz_error *err);

/**
 * Lowest @p nwant natural frequencies (Hz) of the model linearised about
 * the equilibrium x = (q, lambda), with the drive holding body 2's rotation
 * (if it has one), the loads' geometric stiffness included; needs
 * fz_model_set_mass. Returns 0; 1 for an unstable equilibrium (a mode of
 * negative stiffness, reported at 0 Hz, the others as they are); < 0 with
 * @p err when there is nothing to compute.
 */
int fz_modal_frequencies(const fz_model *m, const double *x, int nwant,
                         double *hz, fz_error *err);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_SOLVER_H */
