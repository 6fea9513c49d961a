/**
 * @file model.h
 * @brief A hinge model: B-spline beams, two rigid bodies, constraints.
 *
 * The generalised coordinates q are the control points of every spline
 * (x, y pairs, spline after spline) followed by body 2's (X, Y, θ), at
 * fz_model_body_offset(m, 1), and then each intermediate body's (ABI
 * 1.2's add_body) at fz_model_body_offset(m, k); body 1 is fixed and has
 * none. The constraints Φ(q, θ_drive) = 0 are the
 * plugin's attachments followed by the rotation drive θ_2 − θ_drive = 0,
 * always the last row. The elastic energy is the extensible elastica of
 * DESIGN.md §1 with the thickness evaluated at the reference arc length.
 */
#ifndef FLEXZOO_MODEL_H
#define FLEXZOO_MODEL_H

#include <flexzoo/plugin.h>
#include <flexzoo/settings.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fz_model fz_model;

/**
 * Build the model of hinge @p type with parameter values @p params (one per
 * row of its table), material, section depth (mm) and discretisation.
 * Returns NULL with @p err set when the plugin fails, a parameter or the
 * thickness law is invalid, or the constraint set is malformed.
 */
fz_model *fz_model_new(const fz_hinge_type *type, const double *params,
                       const fz_material *mat, double depth,
                       const fz_discretization *disc, fz_error *err);
/**
 * The same with the model options @p opt (NULL, and fz_model_new: the
 * paper's beam model, notch beam, rigid junctions, plane stress; a
 * scenario's default is the real part's, fz_case_defaults). With elastic
 * junctions every beam end clamped to a body is lengthened into the body
 * by FZ_ROOT_LENGTH times its thickness there (constant thickness, along
 * its reference line): the root compliance of a strip built into a body of
 * its material. The beam's reference arc length s0 then starts inside body
 * 1's side. Notch elasticity divides EI by fz_notch_factor and gives the
 * stress its concentration (fz_notch_kt). Plane strain takes E / (1 -
 * nu^2) for E; auto E / (1 - nu^2 phi), phi from the depth over the
 * compliant length (model.c, section_phi).
 */
fz_model *fz_model_new_opts(const fz_hinge_type *type, const double *params,
                            const fz_material *mat, double depth,
                            const fz_discretization *disc,
                            const fz_model_options *opt, fz_error *err);
/** Free a model (NULL is fine). */
void fz_model_free(fz_model *m);

/** Number of generalised coordinates. */
size_t fz_model_ndof(const fz_model *m);
/** Number of constraint rows, the drive included. */
size_t fz_model_nconstraints(const fz_model *m);
/** Number of splines. */
int fz_model_spline_count(const fz_model *m);
/** Offset of spline @p i's first coordinate in q, and its control points. */
size_t fz_model_spline_offset(const fz_model *m, int i);
int fz_model_spline_ncontrol(const fz_model *m, int i);
/** Reference length of spline @p i, mm. */
double fz_model_spline_length(const fz_model *m, int i);
/** Thickness law of spline @p i at reference arc length s0, mm. */
double fz_model_spline_thickness(const fz_model *m, int i, double s0);
/** The model's bending stiffness at s0, N·mm²: E·depth·t³/12, over the
 * notch correction F with model.notch: elasticity (fz_notch_factor), and
 * 1e4 times that in a welded crossing's core (junctions: elastic). */
double fz_model_spline_EI(const fz_model *m, int i, double s0);

/** Where spline @p i's thickness law is thinnest and thickest, over the
 * law's own extent (fz_model_spline_law_range), sampled at 401 points. */
typedef struct fz_spline_neck {
  double tmin, s_min; /**< the thinnest section, mm, and its s0, mm */
  double tmax, s_max; /**< the thickest, mm, and its s0, mm */
  double length;      /**< the law's length, mm */
  /** The profile's root radius 2 / t'' at a neck inside the law (t varies
   * by more than 5 %; the second difference, exact for a parabola), mm;
   * HUGE_VAL without one. */
  double rho;
  double flex; /**< int ds / t^3 over the law, mm^-2 (trapezoids) */
} fz_spline_neck;
void fz_model_spline_neck(const fz_model *m, int i, fz_spline_neck *out);

/** The reference (stress-free) configuration, q of length ndof. */
void fz_model_reference_state(const fz_model *m, double *q);

/** Elastic energy U(q), N·mm. */
double fz_model_energy(const fz_model *m, const double *q);
/** ∇U(q), length ndof. */
void fz_model_gradient(const fz_model *m, const double *q, double *g);
/** ∇²U(q), dense row-major ndof × ndof (overwritten). */
void fz_model_hessian(const fz_model *m, const double *q, double *H);

/** Φ(q, θ_drive), length nconstraints; θ in rad. */
void fz_model_constraints(const fz_model *m, const double *q, double theta,
                          double *phi);
/** Φ_q, dense row-major nconstraints × ndof (overwritten). */
void fz_model_constraint_jacobian(const fz_model *m, const double *q,
                                  double *J);
/** Σ_k λ_k ∇²Φ_k, dense ndof × ndof, added to @p H. */
void fz_model_constraint_hessian_add(const fz_model *m, const double *q,
                                     const double *lambda, double *H);

/** Position of spline @p i at reference arc-length fraction @p at ∈ [0,1]. */
void fz_model_spline_point(const fz_model *m, const double *q, int i, double at,
                           double p[2]);
/** Body-2 reference point z(q) and body-2 frame origin O(q), mm. */
void fz_model_reference_point(const fz_model *m, const double *q, double z[2]);
void fz_model_frame_origin(const fz_model *m, const double *q, double o[2]);
/**
 * Prepare the mass matrix: beams of the given density (t/mm^3) from the
 * kinetic energy of DESIGN.md §1, body 2 as described by @p body2 (mass and
 * inertia about its frame origin). Needed by the dynamic solver and the
 * natural frequencies only. Returns 0 or < 0 with @p err.
 */
int fz_model_set_mass(fz_model *m, double density, const fz_body2 *body2,
                      fz_error *err);
/** Body 2's mass (t) and inertia about its frame origin (t mm^2) as
 * fz_model_set_mass() took them; -1 before it was called. */
int fz_model_body2_mass(const fz_model *m, double *mass, double *inertia);
/** Kinetic energy 1/2 v^T M v of velocities v (length ndof), N mm. */
double fz_model_kinetic_energy(const fz_model *m, const double *v);

/** Young's modulus the model was built with, MPa. */
double fz_model_E(const fz_model *m);
/** The label a plugin gave spline @p i ("P", "Q", "beam"). */
const char *fz_model_spline_label(const fz_model *m, int i);
/** Whether end @p end (FZ_START or FZ_END) of spline @p i is held by a
 * constraint there (a clamp, or a join at that end): 0 is a free end, a
 * cantilever's. */
int fz_model_spline_end_held(const fz_model *m, int i, int end);

/** The largest surface strain over all beams (DESIGN.md §6.2). */
typedef struct fz_strain_peak {
  double strain; /**< max over beams and s0 of |eps| + |kappa| t / 2 */
  int beam;      /**< the spline where it is */
  double s0;     /**< and the reference arc length there, mm */
} fz_strain_peak;

/**
 * The largest surface strain at state @p q: |eps ± kappa t/2| maximised over
 * the reference arc length of every beam inside the knot spans (samples
 * find the best spans, Brent's method the maximum in them). The stress is
 * E times it. With the multipliers @p lambda of an equilibrium (as in
 * fz_path_point), eps and kappa come from the section forces (the
 * constraint forces beyond the section), as accurate as the solution;
 * with NULL, from the spline itself. Returns 0, or -1 when not finite.
 */
int fz_model_strain_peak(const fz_model *m, const double *q,
                         const double *lambda, fz_strain_peak *peak);

/** A beam's section at one point of its reference length. */
typedef struct fz_spline_state {
  double s0;        /**< reference arc length, mm */
  double x[2];      /**< centre-line point, mm */
  double top[2];    /**< the surface on the left of the direction of the
                         beam (its normal turned +90 deg from the tangent) */
  double bottom[2]; /**< the surface on its right */
  double thickness; /**< mm */
  double eps, kappa; /**< axial strain, curvature (1/mm) */
  double stress_top, stress_bottom; /**< E (eps -/+ kappa t/2), MPa */
} fz_spline_state;

/**
 * External loads on body 2 (DESIGN.md 6.1), replacing any before; each is
 * scaled by the model's load factor (0 after fz_model_new). Returns 0, or
 * < 0 with @p err (too many, not finite).
 */
int fz_model_set_loads(fz_model *m, const fz_load *loads, int n,
                       fz_error *err);
/** The factor the loads are multiplied by. */
void fz_model_set_load_factor(fz_model *m, double lf);
double fz_model_load_factor(const fz_model *m);
/** Number of loads set. */
int fz_model_load_count(const fz_model *m);
/**
 * drive.kind: load: remove the drive, so that body 2 is free in x, y and
 * theta and only the loads (scaled by the load factor) move it. Before a
 * solver runs on the model. Returns 0, or -1 when it is already free.
 */
int fz_model_release_rotation(fz_model *m);
/** 1 after fz_model_release_rotation. */
int fz_model_rotation_free(const fz_model *m);

/** The section of spline @p i at reference arc-length fraction @p at
 * (@p lambda: as for fz_model_strain_peak). */
void fz_model_spline_strain(const fz_model *m, const double *q,
                            const double *lambda, int i, double at,
                            fz_spline_state *out);

/** The fractions of spline @p i between which its thickness law lies: 0
 * and 1, or within them when elastic junctions extend it into the bodies
 * (model.junctions: elastic), for pictures of the part itself. */
void fz_model_spline_law_range(const fz_model *m, int i, double *f0,
                               double *f1);

/** The same at @p n fractions @p at[k] into @p out[k], the constraint
 * forces computed once (a shape's points). */
void fz_model_spline_sections(const fz_model *m, const double *q,
                              const double *lambda, int i, int n,
                              const double *at, fz_spline_state *out);

/**
 * The outline of body @p body (0 fixed, 1 driven) at state @p q, for
 * pictures: the segment through the points where beams are clamped to it
 * (along the clamp's edge when there is one point), a quarter of the
 * hinge's length beyond them. Returns 0, or -1 when nothing is clamped
 * to the body.
 */
int fz_model_body_outline(const fz_model *m, const double *q, int body,
                          double seg[2][2]);

/** Ideal pivot, mm. */
void fz_model_pivot(const fz_model *m, double p[2]);
/** Characteristic length (longest beam), mm, for scaled tolerances. */
double fz_model_length_scale(const fz_model *m);
/** Moving bodies: body 2 and the intermediate ones (1 for most hinges). */
int fz_model_body_count(const fz_model *m);
/** Offset in q of moving body @p k's (X, Y, θ): 1 is body 2, 2... the
 * intermediate bodies in the order the plugin added them. */
size_t fz_model_body_offset(const fz_model *m, int k);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_MODEL_H */
