/* Run time against error (issue 6): the quasi-static solver on the five seed
 * hinges over a sweep of discretisations, each timed and compared with a
 * reference over 0-90 deg at 1 deg output.
 *
 *   bench sweep DIR [--quick] [--hinge NAME]
 *       the flexzoo sweep: DIR/bench-flexzoo.csv, DIR/levels.csv (cost of
 *       each quantity level) and DIR/ref-HINGE.csv (the reference curves)
 *   bench peer HINGE DIR SAMPLES
 *       errors of a peer's samples (rows "theta_rad torque_Nmm zx_mm zy_mm")
 *       against DIR/ref-HINGE.csv; prints "err_T err_k err_icr err_infl
 *       theta_max_deg"
 *   bench process N CMD [ARGS...]
 *       whole-process cost of CMD: wall and CPU time of N runs (after two
 *       warm-up runs), prints "wall_median_ms wall_min_ms cpu_median_ms
 *       max_rss_mb"
 *   bench solve N SCENARIO
 *       in-process CPU time of solving every static case of SCENARIO
 *       (fz_case_run), median and fastest of N, in ms
 *   bench time FILE CMD [ARGS...]
 *       runs CMD (its output untouched) and writes the CPU time it used
 *       (user + system, s) into FILE
 *   bench report DIR [MACHINE_FILE]
 *       DIR/bench.csv and DIR/levels.csv to DIR/bench.md and one gnuplot
 *       script per hinge, DIR/work-precision-HINGE.gp
 *
 * Time is CPU time of the solve, clock_gettime(CLOCK_PROCESS_CPUTIME_ID)
 * around fz_model_new + fz_static_run, the callback included (it computes the
 * invariants into preallocated arrays; no I/O), the median of repeats. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>

#include <flexzoo/flexzoo.h>

#include "../exact.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define NANG 91 /* 0..90 deg every 1 deg */

/* Tolerance of the sweep (the scenario default) and of the references. */
#define TOL_SWEEP 1e-10
#define TOL_REF 1e-12

/* ------------------------------------------------------------ helpers --- */

static double cpu_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* A message safe inside one CSV field. */
static void csv_clean(char *s) {
  for (; *s; ++s)
    if (*s == ',' || *s == '\n' || *s == '\r' || *s == '"')
      *s = ';';
}

/* One curve over the output angles: what the errors are taken of. */
typedef struct curve {
  double T[NANG], k[NANG], icr[NANG], infl[NANG];
  double z[NANG][2]; /* body-2 reference point (for the peer's fit floor) */
  int have[NANG];
} curve;

typedef struct errors {
  double T, k, icr, infl; /* rel, rel, mm, mm */
} errors;

/* Largest torque and stiffness errors relative to the largest reference
 * magnitude over the path (the torque passes through zero at 0 deg), and
 * absolute errors of Delta and delta in mm. A missing or non-finite value
 * makes the error NaN: a result that cannot be checked is not accurate. */
static errors curve_errors(const curve *c, const curve *ref, int order) {
  errors e = {0, 0, 0, 0};
  double Tmax = 0, kmax = 0;
  for (int i = 0; i < NANG; ++i) {
    Tmax = fmax(Tmax, fabs(ref->T[i]));
    kmax = fmax(kmax, fabs(ref->k[i]));
  }
  for (int i = 0; i < NANG; ++i) {
    if (!c->have[i]) {
      e.T = e.k = e.icr = e.infl = NAN;
      return e;
    }
    e.T = fmax(e.T, fabs(c->T[i] - ref->T[i]) / Tmax);
    if (!isfinite(c->T[i]))
      e.T = NAN;
    if (order >= 1) {
      e.k = fmax(e.k, fabs(c->k[i] - ref->k[i]) / kmax);
      e.icr = fmax(e.icr, fabs(c->icr[i] - ref->icr[i]));
      if (!isfinite(c->k[i]) || !isfinite(c->icr[i]))
        e.k = e.icr = NAN;
    }
    if (order >= 2) {
      e.infl = fmax(e.infl, fabs(c->infl[i] - ref->infl[i]));
      if (!isfinite(c->infl[i]))
        e.infl = NAN;
    }
  }
  if (order < 1)
    e.k = e.icr = NAN;
  if (order < 2)
    e.infl = NAN;
  return e;
}

/* ------------------------------------------------------------- solving --- */

typedef struct collect {
  curve *c;
  double pivot[2];
} collect;

static int on_point(const fz_path_point *pt, void *ctx) {
  collect *cl = ctx;
  fz_invariants inv;
  const long i = lround(pt->theta / DEG);
  if (i < 0 || i >= NANG)
    return 0;
  fz_invariants_compute(pt, cl->pivot, &inv);
  cl->c->T[i] = pt->torque;
  cl->c->k[i] = pt->order >= 1 ? pt->dtorque : NAN;
  cl->c->icr[i] = inv.icr_distance;
  cl->c->infl[i] = inv.inflection_diameter;
  cl->c->z[i][0] = pt->z[0];
  cl->c->z[i][1] = pt->z[1];
  cl->c->have[i] = 1;
  return 0;
}

typedef struct solve_info {
  size_t ndof;
  fz_solver_stats st;
  double cpu; /* s */
} solve_info;

/* One timed run 0-90 deg with output every degree: the model build and
 * the walk, quasi-static (h <= 0) or dynamic with time step h (s) and the
 * drive profile given (the mass matrix is built for it). */
static int run(const fz_hinge_type *t, const fz_discretization *d, int order,
               double tol, int profile, double h, curve *c, solve_info *info,
               fz_error *err) {
  static const fz_material mat = {20000.0, 0.45, 1.2e-9};
  const fz_body2 b2 = {100.0, 100.0, -1.0, -1.0};
  const fz_drive drive = {0.0, 90.0, 10.0, profile};
  fz_solver_options opt;
  collect cl;
  fz_model *m;
  double t0;
  int rc;
  /* Members by name: the struct grows at its end. */
  memset(&opt, 0, sizeof opt);
  opt.kind = h > 0.0 ? FZ_SOLVER_DYNAMIC : FZ_SOLVER_STATIC;
  opt.tolerance = tol;
  opt.max_iterations = 25;
  opt.max_step_deg = 5.0;
  opt.time_step = h > 0.0 ? h : 0.0;
  opt.rho_inf = 0.8;
  memset(c, 0, sizeof *c);
  cl.c = c;
  t0 = cpu_now();
  m = fz_model_new(t, NULL, &mat, 1.0, d, err);
  if (!m || (h > 0.0 && fz_model_set_mass(m, mat.density, &b2, err) < 0)) {
    fz_model_free(m);
    info->cpu = cpu_now() - t0;
    return -1;
  }
  fz_model_pivot(m, cl.pivot);
  rc = h > 0.0 ? fz_dynamic_run(m, &opt, &drive, 1.0, order, on_point, &cl,
                                &info->st, NULL, err)
               : fz_static_run(m, &opt, &drive, 1.0, order, on_point, &cl,
                               &info->st, err);
  info->cpu = cpu_now() - t0;
  info->ndof = fz_model_ndof(m);
  fz_model_free(m);
  return rc;
}

/* The quasi-static timed solve of the sweep. */
static int solve(const fz_hinge_type *t, const fz_discretization *d, int order,
                 double tol, curve *c, solve_info *info, fz_error *err) {
  return run(t, d, order, tol, FZ_PROFILE_RAMP, 0.0, c, info, err);
}

/* Median CPU time over repeats chosen so that each setting costs about
 * @p budget seconds (at least 3 repeats, at most 15; quick mode 1). */
static double timed(const fz_hinge_type *t, const fz_discretization *d,
                    int order, double first, double budget, int quick,
                    int *nrep) {
  double v[15];
  int n = quick ? 1 : (int)ceil(budget / fmax(first, 1e-6));
  curve scratch;
  solve_info info;
  fz_error err;
  n = quick ? 1 : (n < 3 ? 3 : n > 15 ? 15 : n);
  for (int r = 0; r < n; ++r) {
    if (solve(t, d, order, TOL_SWEEP, &scratch, &info, &err) < 0) {
      n = r;
      break;
    }
    v[r] = info.cpu;
  }
  *nrep = n;
  return n ? median(v, n) : first;
}

/* ---------------------------------------------------------- references --- */

typedef struct hinge {
  const char *name;
  int constant_t; /* constant thickness: 4 Gauss points are tried too */
  int cross;      /* no closed form: reference is flexzoo's finest run */
  int odd;        /* rigid junction at mid-length: odd counts, equal halves */
  fz_discretization converged; /* README / converged.yaml */
} hinge_def;

static const hinge_def hinges[] = {
    {"circular", 0, 0, 0, {56, 5, 6, FZ_KNOTS_GRADED}},
    {"elliptical", 0, 0, 0, {48, 6, 7, FZ_KNOTS_GRADED}},
    {"leaf", 1, 0, 0, {16, 5, 4, FZ_KNOTS_GRADED}},
    {"solid-cross", 1, 1, 1, {41, 5, 4, FZ_KNOTS_GRADED}},
    {"two-flexure-cross", 1, 1, 0, {20, 5, 4, FZ_KNOTS_GRADED}},
};
#define NHINGES (int)(sizeof hinges / sizeof hinges[0])
static const fz_discretization paper = {6, 3, 4, FZ_KNOTS_UNIFORM};

/* The exact pure-moment solution of a single clamped beam (DESIGN.md §1). */
static int exact_reference(const fz_hinge_type *t, curve *ref, char *desc,
                           size_t ndesc, fz_error *err) {
  static const fz_material mat = {20000.0, 0.45, 1.2e-9};
  const fz_discretization d = {16, 5, 6, FZ_KNOTS_GRADED};
  fz_model *m = fz_model_new(t, NULL, &mat, 1.0, &d, err);
  double A[2], pivot[2];
  fz_exact ex;
  if (!m)
    return -1;
  fz_model_spline_point(m, NULL, 0, 0.0, A);
  fz_model_pivot(m, pivot);
  if (fz_exact_init(&ex, m, 0, A) < 0) {
    fz_model_free(m);
    return fz_error_set(err, -1, "F(L) is not positive");
  }
  for (int i = 0; i < NANG; ++i) {
    const double th = i * DEG;
    double z[2], dz[2], d2z[2], c1[2], w[2];
    fz_exact_tip(&ex, th, z, dz, d2z);
    c1[0] = z[0] - dz[1]; /* c1 = z + i z' */
    c1[1] = z[1] + dz[0];
    w[0] = d2z[0] + dz[1]; /* w = z'' - i z' */
    w[1] = d2z[1] - dz[0];
    ref->T[i] = fz_exact_torque(&ex, th);
    ref->k[i] = 1.0 / ex.FL;
    ref->icr[i] = hypot(c1[0] - pivot[0], c1[1] - pivot[1]);
    ref->infl[i] = hypot(w[0], w[1]);
    ref->z[i][0] = z[0];
    ref->z[i][1] = z[1];
    ref->have[i] = 1;
  }
  snprintf(desc, ndesc,
           "exact pure-moment solution: T = theta/F(L), F(L) = %.12g "
           "1/(N mm), z_B = A + int_0^L exp(i theta F(s)/F(L)) ds",
           ex.FL);
  fz_model_free(m);
  return 0;
}

/* Cross hinges: flexzoo's finest graded run, checked against a coarser one. */
static int cross_reference(const hinge_def *h, const fz_hinge_type *t,
                           curve *ref, char *desc, size_t ndesc, int quick,
                           fz_error *err) {
  const int n = quick ? 64 : 128, nc = quick ? 48 : 96;
  const fz_discretization fine = {n + h->odd, 6, 7, FZ_KNOTS_GRADED};
  const fz_discretization check = {nc + h->odd, 5, 6, FZ_KNOTS_GRADED};
  curve c;
  solve_info info;
  errors e;
  if (solve(t, &fine, 2, TOL_REF, ref, &info, err) < 0)
    return -1;
  if (solve(t, &check, 2, TOL_REF, &c, &info, err) < 0)
    return -1;
  e = curve_errors(&c, ref, 2);
  snprintf(desc, ndesc,
           "flexzoo, graded knots, %d control points per beam, degree 6, 7 "
           "Gauss points, tolerance %g; its distance from the run with %d "
           "control points, degree 5, 6 Gauss points: torque %.1e, stiffness "
           "%.1e, Delta %.1e mm, delta %.1e mm",
           fine.control_points, TOL_REF, check.control_points, e.T, e.k, e.icr,
           e.infl);
  return 0;
}

static int write_ref(const char *dir, const char *name, const curve *ref,
                     const char *desc) {
  char path[4096];
  FILE *f;
  snprintf(path, sizeof path, "%s/ref-%s.csv", dir, name);
  if (!(f = fopen(path, "w"))) {
    fprintf(stderr, "bench: %s: %s\n", path, strerror(errno));
    return -1;
  }
  fprintf(f, "# %s\n", desc);
  fprintf(f, "theta_deg,torque_Nmm,stiffness_Nmm_per_rad,icr_distance_mm,"
             "inflection_diameter_mm,refx_mm,refy_mm\n");
  for (int i = 0; i < NANG; ++i)
    fprintf(f, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", i, ref->T[i],
            ref->k[i], ref->icr[i], ref->infl[i], ref->z[i][0], ref->z[i][1]);
  return fclose(f);
}

static int read_ref(const char *dir, const char *name, curve *ref) {
  char path[4096], line[1024];
  FILE *f;
  memset(ref, 0, sizeof *ref);
  snprintf(path, sizeof path, "%s/ref-%s.csv", dir, name);
  if (!(f = fopen(path, "r"))) {
    fprintf(stderr, "bench: %s: %s (run 'bench sweep' first)\n", path,
            strerror(errno));
    return -1;
  }
  while (fgets(line, sizeof line, f)) {
    int i;
    double T, k, icr, infl, zx, zy;
    if (sscanf(line, "%d,%lf,%lf,%lf,%lf,%lf,%lf", &i, &T, &k, &icr, &infl, &zx,
               &zy) == 7 &&
        i >= 0 && i < NANG) {
      ref->z[i][0] = zx;
      ref->z[i][1] = zy;
      ref->T[i] = T;
      ref->k[i] = k;
      ref->icr[i] = icr;
      ref->infl[i] = infl;
      ref->have[i] = 1;
    }
  }
  fclose(f);
  for (int i = 0; i < NANG; ++i)
    if (!ref->have[i]) {
      fprintf(stderr, "bench: %s: no row for %d deg\n", path, i);
      return -1;
    }
  return 0;
}

/* --------------------------------------------------------------- sweep --- */

#define CSV_HEADER                                                             \
  "hinge,solver,control_points,degree,quadrature,knots,ndof,cpu_ms,"           \
  "err_torque_rel,err_stiffness_rel,err_icr_mm,err_inflection_mm,repeats,"     \
  "steps,newton_iterations,status\n"

static const char *knots_name(int k) {
  return k == FZ_KNOTS_GRADED ? "graded" : "uniform";
}

static int same_disc(const fz_discretization *a, const fz_discretization *b) {
  return a->control_points == b->control_points && a->degree == b->degree &&
         a->quadrature == b->quadrature && a->knots == b->knots;
}

/* Run, time and check one setting; one CSV row. */
static void sweep_one(FILE *f, const hinge_def *h, const fz_hinge_type *t,
                      const fz_discretization *d, const curve *ref,
                      double budget, int quick) {
  curve c;
  solve_info info;
  fz_error err = {0, ""};
  errors e = {NAN, NAN, NAN, NAN};
  char status[FZ_ERROR_MAX + 16] = "ok";
  double cpu;
  int nrep = 0, rc;
  memset(&info, 0, sizeof info);
  rc = solve(t, d, 2, TOL_SWEEP, &c, &info, &err);
  cpu = info.cpu;
  if (rc < 0) {
    snprintf(status, sizeof status, "failed: %s", err.msg);
    csv_clean(status);
  } else {
    e = curve_errors(&c, ref, 2);
    if (!(isfinite(e.T) && isfinite(e.k) && isfinite(e.icr) &&
          isfinite(e.infl)))
      snprintf(status, sizeof status, "nan");
    cpu = timed(t, d, 2, info.cpu, budget, quick, &nrep);
  }
  fprintf(f,
          "%s,flexzoo,%d,%d,%d,%s,%zu,%.4g,%.3e,%.3e,%.3e,%.3e,%d,%ld,%ld,%s\n",
          h->name, d->control_points, d->degree, d->quadrature,
          knots_name(d->knots), info.ndof, 1e3 * cpu, e.T, e.k, e.icr, e.infl,
          nrep, info.st.steps, info.st.iterations, status);
  fflush(f);
  fprintf(stderr,
          "  %-18s n=%3d p=%d q=%d %-7s %9.3f ms  T %.1e  D %.1e  "
          "d %.1e  %s\n",
          h->name, d->control_points, d->degree, d->quadrature,
          knots_name(d->knots), 1e3 * cpu, e.T, e.icr, e.infl, status);
}

static int sweep_hinge(FILE *f, FILE *lv, const char *dir, const hinge_def *h,
                       const fz_hinge_type *t, int quick) {
  static const int nfull[] = {6, 8, 12, 16, 24, 32, 48, 64, 96, 128};
  static const int nquick[] = {6, 12, 24, 48};
  const int *nl = quick ? nquick : nfull;
  const int nn = quick ? 4 : (int)(sizeof nfull / sizeof nfull[0]);
  /* Variable thickness converges slowly on uniform knots: one more level. */
  const int nmax = quick ? 48 : h->constant_t ? 96 : 128;
  const double budget = quick ? 0.0 : 0.25;
  fz_discretization done[512];
  int ndone = 0;
  curve ref;
  char desc[1024];
  fz_error err = {0, ""};
  double t0 = cpu_now();

  if ((h->cross ? cross_reference(h, t, &ref, desc, sizeof desc, quick, &err)
                : exact_reference(t, &ref, desc, sizeof desc, &err)) < 0) {
    fprintf(stderr, "bench: %s: reference failed: %s\n", h->name, err.msg);
    return -1;
  }
  if (write_ref(dir, h->name, &ref, desc) < 0)
    return -1;
  fprintf(stderr, "%s: reference: %s (%.1f s)\n", h->name, desc,
          cpu_now() - t0);

  for (int knots = 0; knots < 2; ++knots)
    for (int p = 3; p <= 6; ++p)
      for (int qi = 0; qi < 2; ++qi) {
        const int q = qi == 0 ? p + 1 : 4;
        if (qi == 1 && (!h->constant_t || q == p + 1))
          continue;
        for (int i = 0; i < nn; ++i) {
          const fz_discretization d = {nl[i] + h->odd, p, q, knots};
          if (nl[i] > nmax || d.control_points <= p)
            continue;
          /* Graded knots with a junction need p + 1 + p control points. */
          if (h->odd && knots == FZ_KNOTS_GRADED &&
              d.control_points < 2 * p + 1)
            continue;
          sweep_one(f, h, t, &d, &ref, budget, quick);
          done[ndone++] = d;
        }
      }
  /* The paper's and the documented converged settings, if not swept. */
  {
    const fz_discretization *extra[2] = {&paper, &h->converged};
    for (int k = 0; k < 2; ++k) {
      int seen = 0;
      for (int j = 0; j < ndone; ++j)
        seen |= same_disc(&done[j], extra[k]);
      if (!seen)
        sweep_one(f, h, t, extra[k], &ref, budget, quick);
    }
  }
  /* Cost of each quantity level: 0 torque, 1 first-order, 2 inflection. */
  {
    const fz_discretization *set[2] = {&paper, &h->converged};
    static const char *setname[2] = {"paper", "converged"};
    for (int s = 0; s < 2; ++s)
      for (int order = 0; order <= 2; ++order) {
        curve c;
        solve_info info;
        errors e;
        double cpu;
        int nrep = 0;
        if (solve(t, set[s], order, TOL_SWEEP, &c, &info, &err) < 0) {
          csv_clean(err.msg);
          fprintf(lv, "%s,%s,%d,%d,%d,%s,%d,NaN,NaN,0,failed: %s\n", h->name,
                  setname[s], set[s]->control_points, set[s]->degree,
                  set[s]->quadrature, knots_name(set[s]->knots), order,
                  err.msg);
          continue;
        }
        e = curve_errors(&c, &ref, order);
        cpu =
            timed(t, set[s], order, info.cpu, quick ? 0.0 : 0.5, quick, &nrep);
        fprintf(lv, "%s,%s,%d,%d,%d,%s,%d,%.4g,%.3e,%d,ok\n", h->name,
                setname[s], set[s]->control_points, set[s]->degree,
                set[s]->quadrature, knots_name(set[s]->knots), order, 1e3 * cpu,
                e.T, nrep);
        fflush(lv);
      }
  }
  fprintf(stderr, "%s: done in %.1f s CPU\n", h->name, cpu_now() - t0);
  return 0;
}

static int cmd_sweep(int argc, char **argv) {
  const char *dir = NULL, *only = NULL;
  int quick = 0, rc = 0;
  char path[4096];
  FILE *f, *lv;
  fz_error err = {0, ""};
  fz_registry *r;
  for (int i = 0; i < argc; ++i) {
    if (!strcmp(argv[i], "--quick"))
      quick = 1;
    else if (!strcmp(argv[i], "--hinge") && i + 1 < argc)
      only = argv[++i];
    else if (!dir)
      dir = argv[i];
    else {
      fprintf(stderr, "bench sweep: unexpected argument '%s'\n", argv[i]);
      return 2;
    }
  }
  if (!dir) {
    fprintf(stderr, "usage: bench sweep DIR [--quick] [--hinge NAME]\n");
    return 2;
  }
  if (!(r = fz_registry_new(&err)) || fz_registry_scan(r, &err) < 0) {
    fprintf(stderr, "bench: plugin registry: %s\n", err.msg);
    fz_registry_free(r);
    return 1;
  }
  snprintf(path, sizeof path, "%s/bench-flexzoo.csv", dir);
  f = fopen(path, "w");
  snprintf(path, sizeof path, "%s/levels.csv", dir);
  lv = fopen(path, "w");
  if (!f || !lv) {
    fprintf(stderr, "bench: cannot write into %s: %s\n", dir, strerror(errno));
    fz_registry_free(r);
    return 1;
  }
  fputs(CSV_HEADER, f);
  fputs("hinge,settings,control_points,degree,quadrature,knots,order,cpu_ms,"
        "err_torque_rel,repeats,status\n",
        lv);
  for (int h = 0; h < NHINGES; ++h) {
    const fz_plugin_entry *pe = fz_registry_find(r, hinges[h].name);
    if (only && strcmp(only, hinges[h].name))
      continue;
    if (!pe) {
      fprintf(stderr, "bench: no plugin '%s' (FLEXZOO_PLUGIN_PATH?)\n",
              hinges[h].name);
      rc = 1;
      continue;
    }
    if (sweep_hinge(f, lv, dir, &hinges[h], pe->type, quick) < 0)
      rc = 1;
  }
  if (fclose(f) || fclose(lv))
    rc = 1;
  fz_registry_free(r);
  return rc;
}

/* ---------------------------------------------------------------- peer --- */

/* Chebyshev polynomials T_k(s) and their first two s-derivatives. */
static void cheb(int deg, double s, double *T, double *dT, double *d2T) {
  T[0] = 1.0, dT[0] = 0.0, d2T[0] = 0.0;
  if (deg >= 1)
    T[1] = s, dT[1] = 1.0, d2T[1] = 0.0;
  for (int k = 2; k <= deg; ++k) {
    T[k] = 2.0 * s * T[k - 1] - T[k - 2];
    dT[k] = 2.0 * T[k - 1] + 2.0 * s * dT[k - 1] - dT[k - 2];
    d2T[k] = 4.0 * dT[k - 1] + 2.0 * s * d2T[k - 1] - d2T[k - 2];
  }
}

#define FIT_MAXDEG 24

/* A least-squares Chebyshev series of degree @p deg in theta over
 * [0, x[n-1]]: the peer reports only sampled, rounded values, and its
 * derivatives (stiffness, Delta, delta) must come from those. A global fit
 * of a smooth curve averages the rounding out where a local one amplifies
 * it (measured in `bench peer`'s fit-floor output). */
typedef struct fit {
  int deg;
  double scale, c[FIT_MAXDEG + 1];
} fit;

static int fit_global(const double *x, const double *y, int n, int deg,
                      fit *ft) {
  double T[FIT_MAXDEG + 1], dT[FIT_MAXDEG + 1], d2T[FIT_MAXDEG + 1], chisq;
  gsl_matrix *X, *cov;
  gsl_vector *Y, *c;
  gsl_multifit_linear_workspace *w;
  int rc;
  if (deg > FIT_MAXDEG)
    deg = FIT_MAXDEG;
  if (deg > n - 1)
    deg = n - 1;
  ft->deg = deg;
  ft->scale = 2.0 / x[n - 1];
  X = gsl_matrix_alloc((size_t)n, (size_t)deg + 1);
  cov = gsl_matrix_alloc((size_t)deg + 1, (size_t)deg + 1);
  Y = gsl_vector_alloc((size_t)n);
  c = gsl_vector_alloc((size_t)deg + 1);
  w = gsl_multifit_linear_alloc((size_t)n, (size_t)deg + 1);
  for (int i = 0; i < n; ++i) {
    cheb(deg, ft->scale * x[i] - 1.0, T, dT, d2T);
    for (int k = 0; k <= deg; ++k)
      gsl_matrix_set(X, (size_t)i, (size_t)k, T[k]);
    gsl_vector_set(Y, (size_t)i, y[i]);
  }
  rc = gsl_multifit_linear(X, Y, c, cov, &chisq, w);
  for (int k = 0; k <= deg; ++k)
    ft->c[k] = gsl_vector_get(c, (size_t)k);
  gsl_multifit_linear_free(w);
  gsl_vector_free(c);
  gsl_vector_free(Y);
  gsl_matrix_free(cov);
  gsl_matrix_free(X);
  return rc;
}

/* Value, first and second theta-derivative of the fit at x0. */
static void fit_eval(const fit *ft, double x0, double out[3]) {
  double T[FIT_MAXDEG + 1], dT[FIT_MAXDEG + 1], d2T[FIT_MAXDEG + 1];
  cheb(ft->deg, ft->scale * x0 - 1.0, T, dT, d2T);
  out[0] = out[1] = out[2] = 0.0;
  for (int k = 0; k <= ft->deg; ++k) {
    out[0] += ft->c[k] * T[k];
    out[1] += ft->c[k] * dT[k] * ft->scale;
    out[2] += ft->c[k] * d2T[k] * ft->scale * ft->scale;
  }
}

/* The peer's curve from samples "theta T zx zy": fits, then the same
 * invariants as flexzoo's (c1 = z + i z', w = z'' - i z'). */
static int peer_curve(const double *th, const double *T, const double *zx,
                      const double *zy, int n, int deg, curve *c, int *top) {
  const double pivot[2] = {100.0, 0.0};
  fit fT, fx, fy;
  memset(c, 0, sizeof *c);
  if (fit_global(th, T, n, deg, &fT) || fit_global(th, zx, n, deg, &fx) ||
      fit_global(th, zy, n, deg, &fy))
    return -1;
  *top = (int)floor(th[n - 1] / DEG + 1e-9);
  for (int i = 0; i < NANG && i <= *top; ++i) {
    double vT[3], vx[3], vy[3], c1[2], w[2];
    fit_eval(&fT, i * DEG, vT);
    fit_eval(&fx, i * DEG, vx);
    fit_eval(&fy, i * DEG, vy);
    c1[0] = vx[0] - vy[1];
    c1[1] = vy[0] + vx[1];
    w[0] = vx[2] + vy[1];
    w[1] = vy[2] - vx[1];
    c->T[i] = vT[0];
    c->k[i] = vT[1];
    c->icr[i] = hypot(c1[0] - pivot[0], c1[1] - pivot[1]);
    c->infl[i] = hypot(w[0], w[1]);
    c->have[i] = 1;
  }
  return 0;
}

static int cmd_peer(int argc, char **argv) {
  enum { MAXS = 100000 };
  static double th[MAXS], T[MAXS], zx[MAXS], zy[MAXS];
  const char *dg = getenv("FZ_PEER_DEGREE");
  const int deg = dg ? atoi(dg) : 10; /* measured best for 7-digit output */
  curve ref, c;
  errors e, fitfloor = {NAN, NAN, NAN, NAN};
  char line[1024];
  int n = 0, top, top2;
  FILE *f;
  if (argc != 3) {
    fprintf(stderr, "usage: bench peer HINGE DIR SAMPLES\n");
    return 2;
  }
  if (read_ref(argv[1], argv[0], &ref) < 0)
    return 1;
  if (!(f = fopen(argv[2], "r"))) {
    fprintf(stderr, "bench: %s: %s\n", argv[2], strerror(errno));
    return 1;
  }
  while (n < MAXS && fgets(line, sizeof line, f))
    if (sscanf(line, "%lf %lf %lf %lf", &th[n], &T[n], &zx[n], &zy[n]) == 4)
      ++n;
  fclose(f);
  if (n < 7) {
    fprintf(stderr, "bench: %s: %d samples, need at least 7\n", argv[2], n);
    return 1;
  }
  if (peer_curve(th, T, zx, zy, n, deg, &c, &top) < 0) {
    fprintf(stderr, "bench: %s: the fit failed\n", argv[2]);
    return 1;
  }
  for (int i = top + 1; i < NANG; ++i) { /* not reached: compare the rest */
    c.T[i] = ref.T[i];
    c.k[i] = ref.k[i];
    c.icr[i] = ref.icr[i];
    c.infl[i] = ref.infl[i];
    c.have[i] = 1;
  }
  e = curve_errors(&c, &ref, 2);
  /* Fit floor: the same fit of the reference itself, sampled as coarsely
   * as the peer's increments and rounded as the peer prints (7 digits). */
  {
    static double fth[NANG], fT[NANG], fzx[NANG], fzy[NANG];
    const int step = (int)fmax(1.0, round(th[n - 1] / DEG / (n - 1)));
    int m = 0;
    curve fc;
    for (int i = 0; i < NANG; i += step, ++m) {
      char buf[64];
      fth[m] = i * DEG;
      snprintf(buf, sizeof buf, "%.6e", ref.T[i]);
      fT[m] = strtod(buf, NULL);
      snprintf(buf, sizeof buf, "%.6e", ref.z[i][0] - ref.z[0][0]);
      fzx[m] = ref.z[0][0] + strtod(buf, NULL);
      snprintf(buf, sizeof buf, "%.6e", ref.z[i][1] - ref.z[0][1]);
      fzy[m] = ref.z[0][1] + strtod(buf, NULL);
    }
    if (peer_curve(fth, fT, fzx, fzy, m, deg, &fc, &top2) == 0) {
      for (int i = top2 + 1; i < NANG; ++i)
        fc.T[i] = ref.T[i], fc.k[i] = ref.k[i], fc.icr[i] = ref.icr[i],
        fc.infl[i] = ref.infl[i], fc.have[i] = 1;
      fitfloor = curve_errors(&fc, &ref, 2);
    }
  }
  printf("%.3e %.3e %.3e %.3e %d %.1e %.1e %.1e\n", e.T, e.k, e.icr, e.infl,
         top < 90 ? top : 90, fitfloor.k, fitfloor.icr, fitfloor.infl);
  return 0;
}

/* ---------------------------------------------------------------- time --- */

static double wall_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Run CMD (argv) as a child, its output discarded when quiet; its wall
 * time from fork to exit and its own CPU time (user + system), s. Returns
 * its exit status, 127 when it could not be run, or -1 (with a message)
 * when fork or wait failed. */
static double children_cpu(void) {
  struct rusage ru;
  if (getrusage(RUSAGE_CHILDREN, &ru) < 0)
    return 0.0;
  return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
         (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

static int run_child(char **argv, int quiet, double *wall, double *cpu) {
  int status;
  /* The children's usage is cumulative over the waited-for ones: the
   * difference is this child's. */
  const double c0 = children_cpu(), t0 = wall_now();
  const pid_t pid = fork();
  if (pid < 0) {
    perror("bench: fork");
    return -1;
  }
  if (pid == 0) {
    if (quiet && (!freopen("/dev/null", "w", stdout) ||
                  !freopen("/dev/null", "w", stderr)))
      _exit(127);
    execvp(argv[0], argv);
    perror(argv[0]);
    _exit(127);
  }
  if (waitpid(pid, &status, 0) < 0) {
    perror("bench: waitpid");
    return -1;
  }
  *wall = wall_now() - t0;
  *cpu = children_cpu() - c0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

static int cmd_time(int argc, char **argv) {
  double wall, cpu;
  int rc;
  FILE *f;
  if (argc < 2) {
    fprintf(stderr, "usage: bench time FILE CMD [ARGS...]\n");
    return 2;
  }
  if ((rc = run_child(argv + 1, 0, &wall, &cpu)) < 0)
    return 1;
  if (!(f = fopen(argv[0], "w"))) {
    fprintf(stderr, "bench: %s: %s\n", argv[0], strerror(errno));
    return 1;
  }
  fprintf(f, "%.6f\n", cpu);
  if (fclose(f))
    return 1;
  return rc;
}

/* Whole-process cost: CMD run N times (after two warm-up runs, output
 * discarded), each timed from fork to exit (wall, CLOCK_MONOTONIC) and by
 * its own rusage (CPU, user + system). Prints "wall_median_ms wall_min_ms
 * cpu_median_ms max_rss_mb" (the largest resident set of the runs). */
static int cmd_process(int argc, char **argv) {
  const int n = argc >= 2 ? atoi(argv[0]) : 0;
  double *wall, *cpu, w, c;
  if (n < 1 || n > 100000) {
    fprintf(stderr, "usage: bench process N CMD [ARGS...]\n");
    return 2;
  }
  wall = malloc((size_t)n * sizeof *wall);
  cpu = malloc((size_t)n * sizeof *cpu);
  if (!wall || !cpu)
    return 1;
  for (int i = -2; i < n; ++i) {
    if (run_child(argv + 1, 1, &w, &c) != 0) {
      fprintf(stderr, "bench: %s failed\n", argv[1]);
      return 1;
    }
    if (i >= 0) {
      wall[i] = w;
      cpu[i] = c;
    }
  }
  qsort(wall, (size_t)n, sizeof *wall, cmp_double);
  qsort(cpu, (size_t)n, sizeof *cpu, cmp_double);
  {
    struct rusage ru;
    const double rss = getrusage(RUSAGE_CHILDREN, &ru) == 0
                           ? (double)ru.ru_maxrss / 1024.0
                           : 0.0;
    printf("%.2f %.2f %.2f %.1f\n", 1e3 * wall[n / 2], 1e3 * wall[0],
           1e3 * cpu[n / 2], rss);
  }
  free(wall);
  free(cpu);
  return 0;
}

/* In-process solve of a scenario: every static case built and solved
 * (fz_case_run: the model, its check, the walk with the quantities), N
 * times after one untimed run, CPU time of the whole set. Prints
 * "median_ms min_ms". The same source builds against any flexzoo since
 * the case API of its first version, so two builds can be timed side by
 * side in one session. */
/* A case as `flexzoo run` solves it; since issue 13 the deformed shape
 * (quantity shape) is formatted as CASE-shape.csv would be, into
 * /dev/null, so that its cost counts. */
#ifdef FZ_MAX_WARNINGS
static int shape_sink(const fz_shape_row *row, void *ctx) {
  void **c = ctx;
  return fz_shape_row_write(c[0], c[1], row);
}
#endif

static int solve_case(const fz_case *c, const fz_registry *reg,
                      const char *file, fz_run_result *res, fz_error *err) {
#ifdef FZ_MAX_WARNINGS
  static FILE *null;
  void *ctx[2];
  fz_model *m = fz_case_build(c, reg, file, res, err);
  int rc;
  if (!m)
    return -1;
  if (!null && !(null = fopen("/dev/null", "w")))
    return fz_error_set(err, -1, "/dev/null: cannot open");
  ctx[0] = null;
  ctx[1] = res;
  res->shape_fn = shape_sink;
  res->shape_ctx = ctx;
  rc = fz_case_solve(c, m, file, res, err);
  fz_model_free(m);
  return rc;
#else
  return fz_case_run(c, reg, file, res, err);
#endif
}

static int cmd_solve(int argc, char **argv) {
  const int n = argc >= 2 ? atoi(argv[0]) : 0;
  fz_error err = {0};
  fz_registry *reg;
  fz_scenario *sc;
  double *t;
  if (n < 1 || n > 100000) {
    fprintf(stderr, "usage: bench solve N SCENARIO\n");
    return 2;
  }
  reg = fz_registry_new(&err);
  if (!reg || fz_registry_scan(reg, &err) < 0 ||
      !(sc = fz_scenario_load(argv[1], &err))) {
    fprintf(stderr, "bench solve: %s\n", err.msg);
    fz_registry_free(reg);
    return 1;
  }
  t = malloc((size_t)n * sizeof *t);
  for (int k = -1; t && k < n; ++k) {
    const double t0 = cpu_now();
    for (int i = 0; i < sc->ncases; ++i) {
      fz_run_result res;
      if (sc->cases[i].solver.kind != FZ_SOLVER_STATIC)
        continue;
      if (solve_case(&sc->cases[i], reg, argv[1], &res, &err) < 0) {
        fprintf(stderr, "bench solve: %s\n", err.msg);
        free(t);
        return 1;
      }
      fz_run_result_clear(&res);
    }
    if (k >= 0)
      t[k] = cpu_now() - t0;
  }
  if (t) {
    qsort(t, (size_t)n, sizeof *t, cmp_double);
    printf("%.2f %.2f\n", 1e3 * t[n / 2], 1e3 * t[0]);
  }
  free(t);
  fz_scenario_free(sc);
  fz_registry_free(reg);
  return t ? 0 : 1;
}

/* -------------------------------------------------------------- report --- */

typedef struct row {
  char hinge[32], solver[16], knots[16], status[256];
  int n, p, q, repeats;
  long steps, iterations;
  size_t ndof;
  double cpu_ms;
  errors e;
} row;

typedef struct table {
  row *r;
  int n, cap;
} table;

static double num(const char *s) {
  char *end;
  double v = strtod(s, &end);
  return end == s ? NAN : v;
}

/* Split a CSV line in place (no quoting: the writers never quote). */
static int split(char *line, char **field, int max) {
  int n = 0;
  line[strcspn(line, "\r\n")] = '\0';
  field[n++] = line;
  for (char *s = line; *s && n < max; ++s)
    if (*s == ',') {
      *s = '\0';
      field[n++] = s + 1;
    }
  return n;
}

static int read_table(const char *path, table *t) {
  char line[4096], *fl[20];
  FILE *f = fopen(path, "r");
  if (!f) {
    fprintf(stderr, "bench: %s: %s\n", path, strerror(errno));
    return -1;
  }
  memset(t, 0, sizeof *t);
  while (fgets(line, sizeof line, f)) {
    row *r;
    if (strncmp(line, "hinge,", 6) == 0 || split(line, fl, 20) < 16)
      continue;
    if (t->n == t->cap) {
      row *nr = realloc(t->r, (size_t)(t->cap = t->cap ? 2 * t->cap : 256) *
                                  sizeof *nr);
      if (!nr) {
        fclose(f);
        return -1;
      }
      t->r = nr;
    }
    r = &t->r[t->n++];
    snprintf(r->hinge, sizeof r->hinge, "%s", fl[0]);
    snprintf(r->solver, sizeof r->solver, "%s", fl[1]);
    r->n = atoi(fl[2]);
    r->p = atoi(fl[3]);
    r->q = atoi(fl[4]);
    snprintf(r->knots, sizeof r->knots, "%s", fl[5]);
    r->ndof = (size_t)atol(fl[6]);
    r->cpu_ms = num(fl[7]);
    r->e.T = num(fl[8]);
    r->e.k = num(fl[9]);
    r->e.icr = num(fl[10]);
    r->e.infl = num(fl[11]);
    r->repeats = atoi(fl[12]);
    r->steps = atol(fl[13]);
    r->iterations = atol(fl[14]);
    snprintf(r->status, sizeof r->status, "%s", fl[15]);
  }
  fclose(f);
  return 0;
}

/* "ok", or "ok (note)" for the peer. */
static int is_ok(const row *r) {
  return !strncmp(r->status, "ok", 2);
}
static int is_fz(const row *r) {
  return !strcmp(r->solver, "flexzoo");
}

/* The fastest flexzoo row of @p name within the given errors (a negative
 * bound is not checked). */
static const row *cheapest(const table *t, const char *name, double eT,
                           double eicr, double einfl) {
  const row *best = NULL;
  for (int i = 0; i < t->n; ++i) {
    const row *r = &t->r[i];
    if (!is_fz(r) || strcmp(r->hinge, name) || !is_ok(r) || !(r->e.T <= eT))
      continue;
    if ((eicr >= 0 && !(r->e.icr <= eicr)) ||
        (einfl >= 0 && !(r->e.infl <= einfl)))
      continue;
    if (!best || r->cpu_ms < best->cpu_ms)
      best = r;
  }
  return best;
}

static void settings(const row *r, char *s, size_t n) {
  if (is_fz(r))
    snprintf(s, n, "%d / %d / %d %s", r->n, r->p, r->q, r->knots);
  else
    snprintf(s, n, "%d B32R per beam", r->n);
}

static void md_row(FILE *f, const row *r, int with_hinge) {
  char s[128];
  settings(r, s, sizeof s);
  if (with_hinge)
    fprintf(f, "| %s ", r->hinge);
  fprintf(f, "| %s | %s | %zu | %.4g | %.2e | %.2e | %.2e | %.2e | %s |\n",
          r->solver, s, r->ndof, r->cpu_ms, r->e.T, r->e.k, r->e.icr, r->e.infl,
          r->status);
}

#define MD_COLS                                                                \
  "| solver | settings (n / p / q knots) | ndof | cpu ms | torque rel | "      \
  "stiffness rel | Delta mm | delta mm | status |\n"
#define MD_RULE "|---|---|---:|---:|---:|---:|---:|---:|---|\n"
#define MD_HEAD MD_COLS MD_RULE
#define MD_HEAD_HINGE MD_COLS "|---" MD_RULE

/* Index of the first row of r's family (hinge, solver, knots, p, q). */
static int family_first(const table *t, int i) {
  const row *r = &t->r[i];
  for (int j = 0; j < i; ++j) {
    const row *s = &t->r[j];
    if (!strcmp(s->hinge, r->hinge) && !strcmp(s->solver, r->solver) &&
        !strcmp(s->knots, r->knots) && s->p == r->p && s->q == r->q)
      return j;
  }
  return i;
}

/* A gnuplot script (run from DIR) drawing work-precision-HINGE.png: one
 * curve per family, colour by degree, filled points for graded knots,
 * squares for 4 Gauss points; the peer in black. */
static void write_plot(const char *dir, const char *name, const table *t,
                       const hinge_def *h) {
  static const char *color[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd"};
  char path[4096];
  FILE *f;
  int curves = 0;
  snprintf(path, sizeof path, "%s/work-precision-%s.gp", dir, name);
  if (!(f = fopen(path, "w"))) {
    fprintf(stderr, "bench: %s: %s\n", path, strerror(errno));
    return;
  }
  for (int i = 0; i < t->n; ++i) {
    if (strcmp(t->r[i].hinge, name) || family_first(t, i) != i)
      continue;
    fprintf(f, "$f%d << EOD\n", curves++);
    /* In order of n (the paper's setting is appended to the sweep). */
    for (int last = -1;;) {
      const row *next = NULL;
      for (int j = i; j < t->n; ++j) {
        const row *s = &t->r[j];
        if (family_first(t, j) == i && is_ok(s) && s->n > last &&
            (!next || s->n < next->n))
          next = s;
      }
      if (!next)
        break;
      last = next->n;
      /* Exact zeros would vanish from a log axis: floor at 1e-16. */
      fprintf(f, "%d %.6g %.6g %.6g\n", next->n, next->cpu_ms,
              fmax(next->e.T, 1e-16),
              fmax(fmax(next->e.icr, next->e.infl), 1e-16));
    }
    fprintf(f, "EOD\n");
  }
  fprintf(f,
          "set terminal png size 1700,750\n"
          "set output 'work-precision-%s.png'\n"
          "set multiplot layout 1,2 title 'work-precision, %s: 0-90 deg at "
          "1 deg output; CPU time of the solve (median)'\n"
          "set logscale xy\nset format x '%%g'\nset format y '%%.0e'\n"
          "set grid\nset xlabel 'CPU time (ms)'\n",
          name, name);
  for (int panel = 0; panel < 2; ++panel) {
    int k = 0;
    fprintf(f, "set ylabel '%s'\n",
            panel == 0 ? "largest relative torque error"
                       : "largest error of Delta and delta (mm)");
    fprintf(f, panel == 1 ? "set key outside right top font ',9'\n"
                          : "unset key\n");
    /* Mark the paper's and the documented converged settings. */
    fprintf(f, "unset label\n");
    for (int i = 0; i < t->n; ++i) {
      const row *r = &t->r[i];
      const fz_discretization d = {
          r->n, r->p, r->q,
          strcmp(r->knots, "graded") ? FZ_KNOTS_UNIFORM : FZ_KNOTS_GRADED};
      const double y = panel ? fmax(r->e.icr, r->e.infl) : r->e.T;
      if (strcmp(r->hinge, name) || !is_fz(r) || !is_ok(r))
        continue;
      if (same_disc(&d, &paper) || same_disc(&d, &h->converged))
        fprintf(f, "set label '%s' at %.6g,%.6g offset 1,0.6 front\n",
                same_disc(&d, &paper) ? "paper" : "converged", r->cpu_ms,
                fmax(y, 1e-16));
    }
    fprintf(f, "plot ");
    for (int i = 0; i < t->n; ++i) {
      const row *r = &t->r[i];
      if (strcmp(r->hinge, name) || family_first(t, i) != i)
        continue;
      if (is_fz(r)) {
        const int graded = !strcmp(r->knots, "graded");
        const int four = r->q != r->p + 1;
        fprintf(f,
                "%s$f%d using 2:%d with linespoints lc rgb '%s' lw %d pt %d "
                "ps 1.2 title '%s p=%d q=%d'",
                k ? ", \\\n     " : "", k, panel ? 4 : 3,
                color[r->p >= 3 && r->p <= 6 ? r->p - 3 : 0], graded ? 2 : 1,
                graded ? (four ? 5 : 7) : (four ? 4 : 6), r->knots, r->p, r->q);
      } else {
        fprintf(f,
                "%s$f%d using 2:%d with linespoints lc rgb 'black' lw 2 pt 9 "
                "ps 1.5 title 'CalculiX B32R'",
                k ? ", \\\n     " : "", k, panel ? 4 : 3);
      }
      ++k;
    }
    fprintf(f, "\n");
  }
  fprintf(f, "unset multiplot\n");
  fclose(f);
}

static int cmd_report(int argc, char **argv) {
  static const double taus[] = {1e-2, 1e-4, 1e-6, 1e-7};
  const char *dir;
  char path[4096], line[4096];
  table t;
  FILE *f, *lv, *mf;
  if (argc < 1) {
    fprintf(stderr, "usage: bench report DIR [MACHINE_FILE]\n");
    return 2;
  }
  dir = argv[0];
  snprintf(path, sizeof path, "%s/bench.csv", dir);
  if (read_table(path, &t) < 0)
    return 1;
  snprintf(path, sizeof path, "%s/bench.md", dir);
  if (!(f = fopen(path, "w"))) {
    fprintf(stderr, "bench: %s: %s\n", path, strerror(errno));
    return 1;
  }
  fprintf(f, "# flexzoo benchmark: run time against error\n\n");
  if (argc > 1 && (mf = fopen(argv[1], "r"))) {
    while (fgets(line, sizeof line, mf))
      fputs(line, f);
    fclose(mf);
    fputc('\n', f);
  }
  fprintf(f, "Quasi-static solver, drive 0-90 deg, output every 1 deg; errors "
             "are the largest over the 91 output angles: torque and stiffness "
             "relative to the largest reference value on the path, Delta "
             "(icr_distance) and delta (inflection diameter) absolute in mm. "
             "`cpu ms` is CPU time of the solve (model build + path walk, no "
             "I/O), the median of `repeats`; for ccx it is the CPU time of the "
             "whole `ccx` process (1 thread), median of 3. Settings: control "
             "points per beam / degree / Gauss points per span, knots.\n\n");

  fprintf(f, "## References\n\n");
  for (int h = 0; h < NHINGES; ++h) {
    FILE *rf;
    snprintf(path, sizeof path, "%s/ref-%s.csv", dir, hinges[h].name);
    if ((rf = fopen(path, "r"))) {
      if (fgets(line, sizeof line, rf) && line[0] == '#')
        fprintf(f, "- **%s**: %s", hinges[h].name, line + 2);
      fclose(rf);
    }
  }

  fprintf(f, "\n## Cheapest setting reaching a tolerance\n\n"
             "Torque error (relative) and both Delta and delta errors (mm) "
             "no larger than the tolerance.\n\n"
             "| hinge | tolerance | settings (n / p / q knots) | ndof | cpu "
             "ms | torque rel | stiffness rel | Delta mm | delta mm |\n"
             "|---|---:|---|---:|---:|---:|---:|---:|---:|\n");
  for (int h = 0; h < NHINGES; ++h)
    for (size_t k = 0; k < sizeof taus / sizeof taus[0]; ++k) {
      const row *b = cheapest(&t, hinges[h].name, taus[k], taus[k], taus[k]);
      char s[128];
      if (!b) {
        fprintf(f, "| %s | %.0e | not reached | | | | | | |\n", hinges[h].name,
                taus[k]);
        continue;
      }
      settings(b, s, sizeof s);
      fprintf(f,
              "| %s | %.0e | %s | %zu | %.4g | %.2e | %.2e | %.2e | %.2e "
              "|\n",
              hinges[h].name, taus[k], s, b->ndof, b->cpu_ms, b->e.T, b->e.k,
              b->e.icr, b->e.infl);
    }
  fprintf(f, "\nOne line per hinge, 1e-6:\n\n");
  for (int h = 0; h < NHINGES; ++h) {
    const row *b = cheapest(&t, hinges[h].name, 1e-6, 1e-6, 1e-6);
    char s[128];
    if (!b) {
      fprintf(f, "- %s: 1e-6 not reached by any swept setting\n",
              hinges[h].name);
      continue;
    }
    settings(b, s, sizeof s);
    fprintf(f,
            "- %s: cheapest setting reaching 1e-6 relative torque error "
            "and 1e-6 mm in Delta and delta: %s, %.3g ms\n",
            hinges[h].name, s, b->cpu_ms);
  }

  fprintf(f, "\n## The paper's and the converged settings\n\n"
             "| hinge " MD_HEAD_HINGE);
  for (int h = 0; h < NHINGES; ++h)
    for (int i = 0; i < t.n; ++i) {
      const row *r = &t.r[i];
      const fz_discretization d = {
          r->n, r->p, r->q,
          strcmp(r->knots, "graded") ? FZ_KNOTS_UNIFORM : FZ_KNOTS_GRADED};
      if (is_fz(r) && !strcmp(r->hinge, hinges[h].name) &&
          (same_disc(&d, &paper) || same_disc(&d, &hinges[h].converged))) {
        md_row(f, r, 1);
      }
    }

  fprintf(f, "\n## Cost of each quantity level\n\n"
             "order 0: torque only; 1: + stiffness, centrodes, Delta; 2: + "
             "inflection circle (delta).\n\n"
             "| hinge | settings | n / p / q knots | order | cpu ms | "
             "relative to order 0 | torque rel |\n"
             "|---|---|---|---:|---:|---:|---:|\n");
  snprintf(path, sizeof path, "%s/levels.csv", dir);
  if ((lv = fopen(path, "r"))) {
    double base = NAN;
    char *fl[12];
    while (fgets(line, sizeof line, lv)) {
      if (strncmp(line, "hinge,", 6) == 0 || split(line, fl, 12) < 11)
        continue;
      if (atoi(fl[6]) == 0)
        base = num(fl[7]);
      fprintf(f, "| %s | %s | %s / %s / %s %s | %s | %.4g | %.2f | %s |\n",
              fl[0], fl[1], fl[2], fl[3], fl[4], fl[5], fl[6], num(fl[7]),
              num(fl[7]) / base, fl[8]);
    }
    fclose(lv);
  }

  fprintf(f, "\n## flexzoo against CalculiX at equal or better accuracy\n\n"
             "For each ccx run, the cheapest flexzoo setting whose torque "
             "error is no larger (and, second, whose torque, Delta and delta "
             "errors are all no larger); ratio = ccx time / flexzoo time.\n\n"
             "| hinge | ccx elements/beam | ccx cpu ms | ccx torque rel | ccx "
             "Delta mm | ccx delta mm | flexzoo (torque) | ms | ratio | "
             "flexzoo (all three) | ms | ratio |\n"
             "|---|---:|---:|---:|---:|---:|---|---:|---:|---|---:|---:|\n");
  for (int i = 0; i < t.n; ++i) {
    const row *r = &t.r[i], *b1, *b2;
    char s1[128] = "-", s2[128] = "-";
    if (is_fz(r))
      continue;
    b1 = cheapest(&t, r->hinge, r->e.T, -1, -1);
    b2 = cheapest(&t, r->hinge, r->e.T, r->e.icr, r->e.infl);
    if (b1)
      settings(b1, s1, sizeof s1);
    if (b2)
      settings(b2, s2, sizeof s2);
    fprintf(f,
            "| %s | %d | %.4g | %.2e | %.2e | %.2e | %s | %.3g | %.0f | %s "
            "| %.3g | %.0f |\n",
            r->hinge, r->n, r->cpu_ms, r->e.T, r->e.icr, r->e.infl, s1,
            b1 ? b1->cpu_ms : NAN, b1 ? r->cpu_ms / b1->cpu_ms : NAN, s2,
            b2 ? b2->cpu_ms : NAN, b2 ? r->cpu_ms / b2->cpu_ms : NAN);
  }

  {
    int peers = 0;
    for (int i = 0; i < t.n; ++i)
      peers += !is_fz(&t.r[i]);
    if (!peers)
      fprintf(f, "\nNo peer rows: ccx was not run (see the note above).\n");
  }

  fprintf(f, "\n## Work-precision tables\n");
  for (int h = 0; h < NHINGES; ++h) {
    int any = 0;
    for (int i = 0; i < t.n; ++i)
      any |= !strcmp(t.r[i].hinge, hinges[h].name);
    if (!any)
      continue;
    fprintf(f,
            "\n### %s\n\n![work-precision](work-precision-%s.png)\n\n" MD_HEAD,
            hinges[h].name, hinges[h].name);
    for (int i = 0; i < t.n; ++i)
      if (!strcmp(t.r[i].hinge, hinges[h].name))
        md_row(f, &t.r[i], 0);
    write_plot(dir, hinges[h].name, &t, &hinges[h]);
  }
  free(t.r);
  return fclose(f) ? 1 : 0;
}

/* ------------------------------------------------------------- dynamic --- */

/* A dynamic (or, with h < 0, quasi-static) run for the time-step study:
 * first-order quantities, Delta from velocities in dynamic mode. */
static int dyn_solve(const fz_hinge_type *t, const fz_discretization *d,
                     int profile, double h, curve *c, double *cpu,
                     fz_error *err) {
  solve_info info;
  const int rc = run(t, d, 1, 1e-10, profile, h, c, &info, err);
  *cpu = info.cpu;
  return rc;
}

/* Largest torque (relative to the largest reference torque), body-2 point
 * and Delta differences of c from ref, over angles >= from_deg. */
static void dyn_diff(const curve *c, const curve *ref, int from_deg,
                     double e[3]) {
  double Tmax = 0.0;
  e[0] = e[1] = e[2] = 0.0;
  for (int i = 0; i < NANG; ++i)
    if (ref->have[i])
      Tmax = fmax(Tmax, fabs(ref->T[i]));
  for (int i = from_deg; i < NANG; ++i) {
    if (!c->have[i] || !ref->have[i])
      continue;
    e[0] = fmax(e[0], fabs(c->T[i] - ref->T[i]) / Tmax);
    e[1] =
        fmax(e[1], hypot(c->z[i][0] - ref->z[i][0], c->z[i][1] - ref->z[i][1]));
    if (isfinite(c->icr[i]) && isfinite(ref->icr[i]))
      e[2] = fmax(e[2], fabs(c->icr[i] - ref->icr[i]));
  }
}

/* bench dynamic DIR: the generalized-alpha solver at the paper's settings,
 * time steps halved from 40 ms, errors against a run with h = 0.625 ms,
 * and the dynamic-minus-quasi-static differences (how much is dynamics). */
static int cmd_dynamic(int argc, char **argv) {
  static const double steps[] = {0.04, 0.02, 0.01, 0.005, 0.0025};
  static const char *pname[] = {"ramp", "smooth"};
  static curve ref, c, qs;
  char path[4096];
  fz_error err = {0};
  fz_registry *reg = fz_registry_new(&err);
  FILE *md, *csv;
  if (argc < 1) {
    fprintf(stderr, "usage: bench dynamic DIR\n");
    return 2;
  }
  if (!reg || fz_registry_scan(reg, &err) < 0) {
    fprintf(stderr, "bench: %s\n", err.msg);
    return 1;
  }
  snprintf(path, sizeof path, "%s/dynamic.md", argv[0]);
  md = fopen(path, "w");
  snprintf(path, sizeof path, "%s/dynamic.csv", argv[0]);
  csv = fopen(path, "w");
  if (!md || !csv) {
    fprintf(stderr, "bench: cannot write in %s\n", argv[0]);
    return 1;
  }
  fprintf(csv, "hinge,profile,time_step_s,cpu_ms,err_torque_rel,err_point_mm,"
               "err_icr_mm\n");
  fprintf(md,
          "## Dynamic solver: time step against error\n\n"
          "Paper's settings (6/3/4 uniform), 0-90 deg in 10 s, rho_inf 0.8, "
          "body 2 the default block; errors over 0-90 deg against the same "
          "run with h = 0.625 ms (torque relative to its largest value, "
          "body-2 point and Delta in mm; Delta from velocities). CPU of the "
          "solve, median of 3.\n\n"
          "| hinge | profile | h s | CPU ms | torque | point mm | Delta mm |\n"
          "|---|---|---:|---:|---:|---:|---:|\n");
  for (int h = 0; h < NHINGES; ++h) {
    const fz_plugin_entry *pe = fz_registry_find(reg, hinges[h].name);
    if (!pe)
      continue;
    for (int prof = 0; prof < 2; ++prof) {
      double cpu, e[3], dq[3], dq10[3];
      if (dyn_solve(pe->type, &paper, prof, 0.000625, &ref, &cpu, &err) < 0) {
        fprintf(md, "| %s | %s | reference failed: %s |||||\n", hinges[h].name,
                pname[prof], err.msg);
        continue;
      }
      for (size_t k = 0; k < sizeof steps / sizeof steps[0]; ++k) {
        double v[3];
        int rc = 0;
        for (int r = 0; r < 3 && !rc; ++r) {
          rc = dyn_solve(pe->type, &paper, prof, steps[k], &c, &v[r], &err);
        }
        if (rc) {
          fprintf(md, "| %s | %s | %g | failed: %s ||||\n", hinges[h].name,
                  pname[prof], steps[k], err.msg);
          continue;
        }
        cpu = median(v, 3);
        dyn_diff(&c, &ref, 0, e);
        fprintf(md, "| %s | %s | %g | %.3g | %.2e | %.2e | %.2e |\n",
                hinges[h].name, pname[prof], steps[k], cpu * 1e3, e[0], e[1],
                e[2]);
        fprintf(csv, "%s,%s,%g,%.6g,%.6g,%.6g,%.6g\n", hinges[h].name,
                pname[prof], steps[k], cpu * 1e3, e[0], e[1], e[2]);
      }
      /* How much of the curves is dynamics: reference minus quasi-static. */
      if (dyn_solve(pe->type, &paper, prof, -1.0, &qs, &cpu, &err) == 0) {
        dyn_diff(&ref, &qs, 0, dq);
        dyn_diff(&ref, &qs, 10, dq10);
        fprintf(md,
                "| %s | %s | dynamic - static | | %.2e (%.2e from 10 deg) "
                "| %.2e (%.2e) | %.2e (%.2e) |\n",
                hinges[h].name, pname[prof], dq[0], dq10[0], dq[1], dq10[1],
                dq[2], dq10[2]);
      }
    }
  }
  fz_registry_free(reg);
  fclose(csv);
  return fclose(md) ? 1 : 0;
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  if (argc >= 2 && !strcmp(argv[1], "sweep"))
    return cmd_sweep(argc - 2, argv + 2);
  if (argc >= 2 && !strcmp(argv[1], "peer"))
    return cmd_peer(argc - 2, argv + 2);
  if (argc >= 2 && !strcmp(argv[1], "process"))
    return cmd_process(argc - 2, argv + 2);
  if (argc >= 2 && !strcmp(argv[1], "solve"))
    return cmd_solve(argc - 2, argv + 2);
  if (argc >= 2 && !strcmp(argv[1], "time"))
    return cmd_time(argc - 2, argv + 2);
  if (argc >= 2 && !strcmp(argv[1], "report"))
    return cmd_report(argc - 2, argv + 2);
  if (argc >= 2 && !strcmp(argv[1], "dynamic"))
    return cmd_dynamic(argc - 2, argv + 2);
  fprintf(stderr, "usage: bench sweep DIR [--quick] [--hinge NAME]\n"
                  "       bench peer HINGE DIR SAMPLES\n"
                  "       bench process N CMD [ARGS...]\n"
                  "       bench time FILE CMD [ARGS...]\n"
                  "       bench report DIR [MACHINE_FILE]\n"
                  "       bench dynamic DIR\n");
  return 2;
}
