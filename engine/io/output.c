/* Writers: CSV (the public column contract of DESIGN.md §4) and JSON
 * (settings, what was computed, cost, and optionally the rows). */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/run.h>

#include "json.h"
#include "numfmt.h"

/* The columns of a case's rows, in order: load_factor on a load path,
 * theta_deg, the requested quantities' columns in table order, and time_s
 * in dynamic mode. */
typedef struct columns {
  size_t n;
  const char *name[FZ_SAMPLE_MAX + 3];
  int slot[FZ_SAMPLE_MAX + 3];   /* into fz_sample.v; -1 theta, -2 time, -3
                                    load factor */
  char label[FZ_SAMPLE_MAX + 3]; /* the value is a spline's index */
} columns;

static void columns_of(const fz_case *c, const fz_run_result *res,
                       columns *cols) {
  cols->n = 0;
  memset(cols->label, 0, sizeof cols->label);
  if (c->drive.kind == FZ_DRIVE_LOAD) {
    cols->name[cols->n] = "load_factor";
    cols->slot[cols->n++] = -3;
  }
  cols->name[cols->n] = "theta_deg";
  cols->slot[cols->n++] = -1;
  for (size_t i = 0; i < fz_quantity_count(); ++i) {
    const fz_quantity_info *q = fz_quantity_get(i);
    if (!(c->output.quantities & q->bit))
      continue;
    for (int k = 0; k < q->ncolumns; ++k) {
      cols->name[cols->n] = q->columns[k];
      cols->label[cols->n] = (q->labels >> k) & 1u;
      cols->slot[cols->n++] = (int)(fz_quantity_slot(q) + (size_t)k);
    }
  }
  if (res->dynamic) {
    cols->name[cols->n] = "time_s";
    cols->slot[cols->n++] = -2;
  }
}

static double value(const fz_sample *s, int slot) {
  return slot == -1   ? s->theta_deg
         : slot == -2 ? s->time
         : slot == -3 ? s->load_factor
                      : s->v[slot];
}

/* The label a label column's value stands for, NULL if none. */
static const char *label_of(const fz_run_result *res, double v) {
  return v >= 0.0 && v < res->nsplines && v == (int)v
             ? res->spline_label[(int)v]
             : NULL;
}

int fz_csv_begin(FILE *f, const fz_case *c, const fz_run_result *res) {
  columns cols;
  columns_of(c, res, &cols);
  for (size_t k = 0; k < cols.n; ++k)
    fprintf(f, "%s%s", k ? "," : "", cols.name[k]);
  fputc('\n', f);
  return ferror(f) ? FZ_WRITE_IO : 0;
}

const char *fz_csv_column_name(const fz_case *c, size_t k) {
  fz_run_result r;
  columns cols;
  memset(&r, 0, sizeof r);
  r.dynamic = c->solver.kind == FZ_SOLVER_DYNAMIC;
  columns_of(c, &r, &cols);
  return k < cols.n ? cols.name[k] : NULL;
}

int fz_csv_row(FILE *f, const fz_case *c, const fz_run_result *res,
               const fz_sample *s) {
  /* A row is formatted into a buffer and written at once; the numbers by
   * fz_format_g15, %.15g exactly but ten times faster than printf
   * (formatting was a tenth of a whole paper-settings run). */
  columns cols;
  char row[(FZ_SAMPLE_MAX + 2) * 32 + 1], *p = row;
  columns_of(c, res, &cols);
  for (size_t k = 0; k < cols.n; ++k) {
    const double v = value(s, cols.slot[k]);
    if (!isfinite(v))
      return FZ_WRITE_NOT_COMPUTED; /* never write a number not computed */
    if (p != row)
      *p++ = ',';
    if (cols.label[k]) {
      const char *l = label_of(res, v);
      const size_t n = l ? strlen(l) : 0;
      if (!l)
        return FZ_WRITE_NOT_COMPUTED;
      memcpy(p, l, n);
      p += n;
    } else {
      p += fz_format_g15(v, p);
    }
  }
  *p++ = '\n';
  if (fwrite(row, 1, (size_t)(p - row), f) != (size_t)(p - row))
    return FZ_WRITE_IO;
  return 0;
}

int fz_write_csv(FILE *f, const fz_case *c, const fz_run_result *res) {
  int rc = fz_csv_begin(f, c, res);
  for (size_t i = 0; rc == 0 && i < res->nsamples; ++i)
    rc = fz_csv_row(f, c, res, &res->samples[i]);
  return rc ? rc : ferror(f) ? FZ_WRITE_IO : 0;
}

int fz_json_begin(FILE *f, const fz_case *c, const fz_run_result *res) {
  columns cols;
  size_t k;
  int first;

  fputs("{\n  \"case\": ", f);
  fz_json_string(f, c->name);
  /* Where it comes from: the program, the scenario and when. */
  fputs(",\n  \"program\": ", f);
  {
    char prog[64];
    snprintf(prog, sizeof prog, "flexzoo %s", fz_version());
    fz_json_string(f, prog);
  }
  fputs(", \"scenario\": {\"path\": ", f);
  if (res->process.scenario_path)
    fz_json_string(f, res->process.scenario_path);
  else
    fputs("null", f);
  fputs(", \"sha256\": ", f);
  if (res->process.scenario_sha256)
    fz_json_string(f, res->process.scenario_sha256);
  else
    fputs("null", f);
  fputs("}, \"started_utc\": ", f);
  {
    const time_t t0 = (time_t)res->process.start_utc;
    struct tm tm;
    char buf[32];
    if (res->process.start_utc > 0 && gmtime_r(&t0, &tm) &&
        strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm))
      fz_json_string(f, buf);
    else
      fputs("null", f);
  }
  if (c->variant >= 0)
    fprintf(f, ", \"variant\": %ld", c->variant);
  fputs(",\n  \"hinge\": {\"plugin\": ", f);
  fz_json_string(f, c->plugin);
  fputs(", \"file\": ", f);
  fz_json_string(f, res->plugin_file ? res->plugin_file : "");
  fputs(", \"params\": {", f);
  if (res->type)
    for (k = 0; k < res->type->nparams; ++k) {
      fprintf(f, "%s", k ? ", " : "");
      fz_json_string(f, res->type->params[k].name);
      fputs(": ", f);
      fz_json_number(f, res->params[k]);
    }
  fputs("}},\n", f);
  {
    /* What applies is written, what does not is null: a static run has no
     * time step, a dynamic one no step length, a case without the mass
     * matrix no body-2 mass (never -1 or 0 standing for "none"). */
    const int dyn = c->solver.kind == FZ_SOLVER_DYNAMIC;
    double mass = NAN, inertia = NAN;
    if (res->body2_mass >= 0.0) {
      mass = res->body2_mass;
      inertia = res->body2_inertia;
    }
    fputs("  \"settings\": {\"material\": {\"E_MPa\": ", f);
    fz_json_number(f, c->material.E);
    fputs(", \"nu\": ", f);
    fz_json_number(f, c->material.nu);
    fputs(", \"density_t_per_mm3\": ", f);
    fz_json_number(f, c->material.density);
    fputs(", \"yield_strength_MPa\": ", f);
    fz_json_number(f, c->material.yield_strength > 0.0
                          ? c->material.yield_strength
                          : NAN);
    fputs(", \"safety_factor\": ", f);
    fz_json_number(f, c->material.safety_factor);
    fputs("}, \"depth_mm\": ", f);
    fz_json_number(f, c->depth);
    fprintf(f, ", \"model\": {\"notch\": \"%s\", \"junctions\": \"%s\", "
               "\"section\": \"%s\"}",
            c->model.notch == FZ_NOTCH_ELASTICITY ? "elasticity" : "beam",
            c->model.junctions == FZ_JUNCTIONS_ELASTIC ? "elastic" : "rigid",
            c->model.section == FZ_SECTION_AUTO           ? "auto"
            : c->model.section == FZ_SECTION_PLANE_STRAIN ? "plane_strain"
                                                          : "plane_stress");
    fprintf(f,
            ",\n    \"discretization\": {\"control_points\": %d, \"degree\": "
            "%d, \"quadrature\": %d, \"knots\": \"%s\", "
            "\"membrane_quadrature\": %d},\n",
            c->disc.control_points, c->disc.degree, c->disc.quadrature,
            c->disc.knots == FZ_KNOTS_GRADED ? "graded" : "uniform",
            c->disc.membrane_quadrature);
    fputs("    \"drive\": {\"from_deg\": ", f);
    fz_json_number(f, c->drive.from_deg);
    fputs(", \"to_deg\": ", f);
    fz_json_number(f, c->drive.to_deg);
    fputs(", \"duration_s\": ", f);
    fz_json_number(f, dyn ? c->drive.duration : NAN);
    fputs(", \"profile\": ", f);
    if (dyn)
      fz_json_string(f,
                     c->drive.profile == FZ_PROFILE_SMOOTH ? "smooth" : "ramp");
    else
      fputs("null", f);
    fprintf(f, "},\n    \"solver\": {\"kind\": \"%s\", \"tolerance\": ",
            dyn ? "dynamic" : "static");
    fz_json_number(f, c->solver.tolerance);
    fprintf(f, ", \"max_iterations\": %d, \"max_step_deg\": ",
            c->solver.max_iterations);
    fz_json_number(f, dyn ? NAN : c->solver.max_step_deg);
    fputs(", \"time_step_s\": ", f);
    fz_json_number(f, dyn ? fz_dynamic_time_step(&c->solver, &c->drive) : NAN);
    fputs(", \"rho_inf\": ", f);
    fz_json_number(f, dyn ? c->solver.rho_inf : NAN);
    fputs("},\n    \"body2\": {\"width_mm\": ", f);
    fz_json_number(f, c->body2.width);
    fputs(", \"height_mm\": ", f);
    fz_json_number(f, c->body2.height);
    fputs(", \"mass_t\": ", f);
    fz_json_number(f, mass);
    fputs(", \"inertia_t_mm2\": ", f);
    fz_json_number(f, inertia);
    fputs("},\n    \"output\": {\"every_deg\": ", f);
    fz_json_number(f, c->output.every_deg);
    fputs("},\n", f);
  }
  /* The loads on body 2, as given (the reference point when no point). */
  fputs("    \"loads\": [", f);
  for (int i = 0; i < c->nloads; ++i) {
    const fz_load *l = &c->loads[i];
    fputs(i ? ", " : "", f);
    if (l->kind == FZ_LOAD_MOMENT) {
      fputs("{\"moment_Nmm\": ", f);
      fz_json_number(f, l->moment);
      fputc('}', f);
      continue;
    }
    fputs("{\"force_N\": [", f);
    fz_json_number(f, l->force[0]);
    fputs(", ", f);
    fz_json_number(f, l->force[1]);
    fputs("], \"at_mm\": ", f);
    if (l->at_given) {
      fputc('[', f);
      fz_json_number(f, l->at[0]);
      fputs(", ", f);
      fz_json_number(f, l->at[1]);
      fputc(']', f);
    } else {
      fputs("\"reference point\"", f);
    }
    fprintf(f, ", \"frame\": \"%s\"}", l->follower ? "body" : "fixed");
  }
  fputs("]},\n", f);
  fputs("  \"computed\": {\"quantities\": [", f);
  first = 1;
  for (k = 0; k < fz_quantity_count(); ++k)
    if (c->output.quantities & fz_quantity_get(k)->bit) {
      fprintf(f, "%s\"%s\"", first ? "" : ", ", fz_quantity_get(k)->word);
      first = 0;
    }
  fprintf(f, "], \"path_derivative_order\": %d},\n", res->order);
  fprintf(f,
          "  \"model\": {\"dofs\": %zu, \"constraints\": %zu, "
          "\"kkt_half_bandwidth\": %zu},\n",
          res->ndof, res->nconstraints, res->stats.bandwidth);
  /* The rows come next (streamed as they are computed), the cost of the
   * run after them. */
  if (c->output.formats & FZ_FMT_JSON) {
    columns_of(c, res, &cols);
    fputs("  \"columns\": [", f);
    for (k = 0; k < cols.n; ++k)
      fprintf(f, "%s\"%s\"", k ? ", " : "", cols.name[k]);
    fputs("],\n  \"rows\": [", f);
  }
  return ferror(f) ? FZ_WRITE_IO : 0;
}

int fz_json_row(FILE *f, const fz_case *c, const fz_run_result *res,
                const fz_sample *s, size_t index) {
  columns cols;
  if (!(c->output.formats & FZ_FMT_JSON))
    return 0;
  columns_of(c, res, &cols);
  fputs(index ? ",\n    [" : "\n    [", f);
  for (size_t k = 0; k < cols.n; ++k) {
    const double v = value(s, cols.slot[k]);
    const char *l = cols.label[k] ? label_of(res, v) : NULL;
    fputs(k ? ", " : "", f);
    if (l)
      fz_json_string(f, l);
    else
      fz_json_number(f, v);
  }
  fputc(']', f);
  return ferror(f) ? FZ_WRITE_IO : 0;
}

int fz_json_end(FILE *f, const fz_case *c, const fz_run_result *res) {
  if (c->output.formats & FZ_FMT_JSON)
    fputs(res->nsamples ? "\n  ],\n" : "],\n", f);
  if (c->material.yield_strength > 0.0) {
    /* null when not reached (or a dynamic run), with the largest ratio. */
    if (res->load_path) {
      fputs("  \"allowable_load_factor\": ", f);
      fz_json_number(f, res->allowable_load_factor);
    } else {
      fputs("  \"allowable_rotation_deg\": ", f);
      fz_json_number(f, res->allowable_deg);
    }
    fputs(", \"stress_ratio_max\": ", f);
    fz_json_number(f, res->stress_ratio_max);
    fputs(",\n", f);
  }
  if (c->output.quantities & FZ_Q_SUPPORT) {
    /* Follower loads are not conservative: their stiffness is not
     * symmetric, and neither is the support's. */
    int follower = 0;
    for (int i = 0; i < c->nloads; ++i)
      follower |= c->loads[i].kind == FZ_LOAD_FORCE && c->loads[i].follower;
    fprintf(f,
            "  \"support_stiffness\": {\"symmetric\": %s, \"rows\": "
            "\"force x, force y, moment on body 2 at its reference point\", "
            "\"columns\": \"its x, y, rotation\"},\n",
            follower ? "false" : "true");
  }
  if (res->accuracy.done) {
    /* The discretisation's error (DESIGN.md 6.3) and how it was found. */
    const fz_accuracy *a = &res->accuracy;
    fputs("  \"error_estimate\": {\"torque_rel\": ", f);
    fz_json_number(f, a->torque_rel);
    fputs(", \"position_rel\": ", f);
    fz_json_number(f, a->position_rel);
    fputs(", \"method\": ", f);
    fz_json_string(f, a->method ? a->method : "");
    fprintf(f, ", \"control_points\": %d, ", a->control_points);
    if (a->target > 0.0) {
      fputs("\"accuracy\": ", f);
      fz_json_number(f, a->target);
      fprintf(f, ", \"reached\": %s, ", a->reached ? "true" : "false");
    }
    fputs("\"rate\": ", f);
    fz_json_number(f, a->rate);
    fputs(", \"trials\": [", f);
    for (int i = 0; i < a->levels; ++i) {
      fprintf(f, "%s{\"control_points\": %d", i ? ", " : "", a->level_cp[i]);
      if (i + 1 < a->levels) {
        fputs(", \"torque_diff_to_next\": ", f);
        fz_json_number(f, a->level_torque[i]);
        fputs(", \"position_diff_to_next\": ", f);
        fz_json_number(f, a->level_position[i]);
      }
      fputc('}', f);
    }
    fputs("], \"cpu_s\": ", f);
    fz_json_number(f, a->cost_s);
    fputs("},\n", f);
  }
  /* The critical points met (DESIGN.md 6.1): where the path stopped, or,
   * continued by arc length, those it passed. */
  fputs("  \"critical_points\": [", f);
  for (int i = 0; i < res->stats.ncritical; ++i) {
    const int load = res->load_path;
    fprintf(f, "%s{\"kind\": \"%s\", \"load_factor\": ", i ? ", " : "",
            res->stats.critical[i].kind == FZ_CRITICAL_LIMIT ? "limit point"
                                                             : "bifurcation");
    fz_json_number(f, load ? res->stats.critical[i].parameter
                           : (c->nloads > 0 ? 1.0 : 0.0));
    fputs(", \"theta_deg\": ", f);
    fz_json_number(f, (load ? res->stats.critical[i].theta
                            : res->stats.critical[i].parameter) *
                          (180.0 / M_PI));
    fputc('}', f);
  }
  fputs("],\n", f);
  if (res->load_path)
    fprintf(f,
            "  \"load_path\": {\"rows_omitted_where_body2_does_not_turn\": "
            "%zu},\n",
            res->omitted);
  fputs("  \"warnings\": [", f);
  for (int i = 0; i < res->nwarnings; ++i) {
    fputs(i ? ",\n    " : "\n    ", f);
    fz_json_string(f, res->warnings[i]);
  }
  fputs(res->nwarnings ? "\n  ],\n" : "],\n", f);
  fprintf(f,
          "  \"solver\": {\"steps\": %ld, \"rejected_steps\": %ld, "
          "\"newton_iterations\": %ld, \"factorizations\": %ld, "
          "\"max_residual\": ",
          res->stats.steps, res->stats.rejected, res->stats.iterations,
          res->stats.factorizations);
  /* The dynamic solver measures its Newton updates, not residuals. */
  fz_json_number(f, res->dynamic ? NAN : res->stats.max_residual);
  if (res->dynamic) {
    fputs(", \"max_newton_update\": ", f);
    fz_json_number(f, res->stats.max_update);
  }
  /* Times say what they measure: CPU time of the thread that ran the case,
   * wall-clock time of the solver's stages (exclusive: a factorisation the
   * path derivatives need counts as assembly and linear algebra), and the
   * program's fixed costs, shared by all its cases. */
  {
    const fz_solver_stats *st = &res->stats;
    const double staged = st->time_assembly + st->time_linear + st->time_derivs;
    const fz_process_times *pr = &res->process;
    fputs("},\n  \"cpu_time_s\": {\"build\": ", f);
    fz_json_number(f, res->time_build);
    fputs(", \"solve\": ", f);
    fz_json_number(f, res->time_solve);
    fputs("},\n  \"wall_time_s\": {\"build\": ", f);
    fz_json_number(f, res->wall_build);
    fputs(", \"solve\": ", f);
    fz_json_number(f, res->wall_solve);
    fputs(", \"solve_assembly\": ", f);
    fz_json_number(f, st->time_assembly);
    fputs(", \"solve_linear_algebra\": ", f);
    fz_json_number(f, st->time_linear);
    fputs(", \"solve_path_derivatives\": ", f);
    fz_json_number(f, st->time_derivs);
    fputs(", \"solve_other\": ", f);
    fz_json_number(f,
                   res->wall_solve > staged ? res->wall_solve - staged : 0.0);
    fputs("}", f);
    if (pr->start_wall > 0.0) {
      struct timespec ts;
      double now = 0.0;
      if (clock_gettime(CLOCK_MONOTONIC, &ts) == 0)
        now = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
      fputs(",\n  \"process\": {\"startup_wall_s\": ", f);
      fz_json_number(f, pr->startup_wall);
      fputs(", \"startup_cpu_s\": ", f);
      fz_json_number(f, pr->startup_cpu);
      fputs(", \"wall_s_at_this_file\": ", f);
      fz_json_number(f, now - pr->start_wall);
      fputs(", \"cpu_s_at_this_file\": ", f);
      fz_json_number(f, clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) == 0
                            ? (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec
                            : NAN);
      fputs("}", f);
    }
  }
  if (res->dynamic) {
    fprintf(f,
            ",\n  \"dynamic\": {\"rows_omitted_at_zero_drive_rate\": %zu, "
            "\"drive_work_Nmm\": ",
            res->omitted);
    fz_json_number(f, res->energy[0]);
    fputs(", \"elastic_energy_Nmm\": ", f);
    fz_json_number(f, res->energy[1]);
    fputs(", \"kinetic_energy_Nmm\": ", f);
    fz_json_number(f, res->energy[2]);
    fputs("}", f);
  }
  fputs("\n}\n", f);
  return ferror(f) ? FZ_WRITE_IO : 0;
}

int fz_write_json(FILE *f, const fz_case *c, const fz_run_result *res) {
  int rc = fz_json_begin(f, c, res);
  for (size_t i = 0; rc == 0 && i < res->nsamples; ++i)
    rc = fz_json_row(f, c, res, &res->samples[i], i);
  return rc ? rc : fz_json_end(f, c, res);
}

int fz_shape_begin(FILE *f) {
  fputs("theta_deg,beam,s0_mm,x_mm,y_mm,thickness_mm,stress_top_MPa,"
        "stress_bottom_MPa,xtop_mm,ytop_mm,xbottom_mm,ybottom_mm\n",
        f);
  return ferror(f) ? FZ_WRITE_IO : 0;
}

int fz_shape_row_write(FILE *f, const fz_run_result *res,
                       const fz_shape_row *row) {
  /* A body's outline has no section: its fields stay empty. */
  const double v[11] = {row->theta_deg,
                        row->s0,
                        row->x,
                        row->y,
                        row->thickness,
                        row->stress_top,
                        row->stress_bottom,
                        row->top[0],
                        row->top[1],
                        row->bottom[0],
                        row->bottom[1]};
  char line[16 * 32], *p = line;
  const char *name = row->beam == -1   ? "body1"
                     : row->beam == -2 ? "body2"
                                       : label_of(res, row->beam);
  if (!name)
    return FZ_WRITE_NOT_COMPUTED;
  for (int k = 0; k < 11; ++k) {
    if (k)
      *p++ = ',';
    if (k == 1) {
      const size_t n = strlen(name);
      memcpy(p, name, n);
      p += n;
      *p++ = ',';
    }
    if (isfinite(v[k]))
      p += fz_format_g15(v[k], p);
    else if (row->beam >= 0)
      return FZ_WRITE_NOT_COMPUTED;
  }
  *p++ = '\n';
  return fwrite(line, 1, (size_t)(p - line), f) == (size_t)(p - line)
             ? 0
             : FZ_WRITE_IO;
}

/* ------------------------------------------------------- summary.csv --- */

/* The columns a summary reports: the case's columns without the path's
 * coordinate (theta_deg on a rotation drive, load_factor on a load path)
 * and without time_s. */
static void summary_columns(const fz_case *c, columns *cols) {
  fz_run_result none;
  columns all;
  memset(&none, 0, sizeof none);
  columns_of(c, &none, &all);
  cols->n = 0;
  for (size_t k = 0; k < all.n; ++k) {
    if (all.slot[k] == -3 || all.slot[k] == -2 ||
        (all.slot[k] == -1 && c->drive.kind != FZ_DRIVE_LOAD))
      continue;
    cols->name[cols->n] = all.name[k];
    cols->slot[cols->n] = all.slot[k];
    cols->label[cols->n++] = all.label[k];
  }
}

void fz_summary_stats_init(fz_summary_stats *st) {
  memset(st, 0, sizeof *st);
}

void fz_summary_stats_add(fz_summary_stats *st, const fz_case *c,
                          const fz_sample *row) {
  if (st->rows == 0) { /* the columns once, not at every row */
    columns cols;
    summary_columns(c, &cols);
    st->ncols = cols.n < FZ_SUMMARY_MAX ? cols.n : FZ_SUMMARY_MAX;
    for (size_t k = 0; k < st->ncols; ++k)
      st->slot[k] = cols.slot[k];
  }
  for (size_t k = 0; k < st->ncols; ++k) {
    const double x = value(row, st->slot[k]);
    if (st->rows == 0) {
      st->first[k] = x;
      st->min[k] = INFINITY;
      st->max[k] = -INFINITY;
    }
    st->last[k] = x;
    if (x < st->min[k]) /* (NaN, not computed at a row, is left out) */
      st->min[k] = x;
    if (x > st->max[k])
      st->max[k] = x;
  }
  ++st->rows;
}

/* A growing line. */
typedef struct line {
  char *s;
  size_t n, cap;
  int oom;
} line;

static void put(line *l, const char *s, size_t n) {
  if (l->oom)
    return;
  if (l->n + n + 1 > l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 512;
    char *p;
    while (cap < l->n + n + 1)
      cap *= 2;
    if (!(p = realloc(l->s, cap))) {
      l->oom = 1;
      return;
    }
    l->s = p;
    l->cap = cap;
  }
  memcpy(l->s + l->n, s, n);
  l->n += n;
  l->s[l->n] = '\0';
}

static void puts_(line *l, const char *s) { put(l, s, strlen(s)); }

static void put_num(line *l, double x) {
  char b[32];
  if (isfinite(x))
    put(l, b, fz_format_g15(x, b));
}

/* A CSV field: quoted when it holds a comma, a quote or a line break. */
static void put_field(line *l, const char *s) {
  if (!strpbrk(s, ",\"\r\n")) {
    puts_(l, s);
    return;
  }
  put(l, "\"", 1);
  for (; *s; ++s) {
    put(l, s, 1);
    if (*s == '"')
      put(l, "\"", 1); /* doubled, as RFC 4180 has it */
  }
  put(l, "\"", 1);
}

static int summary_has_allowable(const fz_case *c) {
  if (c->material.yield_strength > 0.0)
    return 1;
  for (int k = 0; c->sweep && k < c->sweep->naxes; ++k)
    if (strcmp(c->sweep->axis[k].path, "material.yield_strength") == 0)
      return 1;
  return 0;
}

char *fz_summary_header(const fz_case *c) {
  static const char *const suffix[] = {"@start", "@end", "@min", "@max"};
  columns cols;
  line l = {0};
  summary_columns(c, &cols);
  puts_(&l, "variant,status");
  for (int k = 0; c->sweep && k < c->sweep->naxes; ++k) {
    put(&l, ",", 1);
    put_field(&l, c->sweep->axis[k].path);
  }
  for (size_t k = 0; k < cols.n; ++k)
    for (int j = 0; j < 4; ++j) {
      put(&l, ",", 1);
      puts_(&l, cols.name[k]);
      puts_(&l, suffix[j]);
    }
  if (summary_has_allowable(c))
    puts_(&l, c->drive.kind == FZ_DRIVE_LOAD ? ",allowable_load_factor"
                                             : ",allowable_rotation_deg");
  puts_(&l, ",control_points,error_estimate,message\n");
  if (l.oom) {
    free(l.s);
    return NULL;
  }
  return l.s;
}

/* A row: @p status, the values, and with @p res (an ok variant) its
 * statistics; the fields of what was not computed are empty. */
static char *summary_row(const fz_case *c, size_t v, const char *status,
                         const fz_run_result *res, const fz_summary_stats *st,
                         const char *message) {
  columns cols;
  line l = {0};
  char b[48];
  summary_columns(c, &cols);
  snprintf(b, sizeof b, "%zu,%s", v, status);
  puts_(&l, b);
  for (int k = 0; c->sweep && k < c->sweep->naxes; ++k) {
    put(&l, ",", 1);
    fz_sweep_value(c->sweep, v, k, b, NULL);
    put_field(&l, b);
  }
  for (size_t k = 0; k < cols.n; ++k) {
    const int have = res && st && st->rows > 0 && k < FZ_SUMMARY_MAX;
    const double x[4] = {have ? st->first[k] : NAN, have ? st->last[k] : NAN,
                         have ? st->min[k] : NAN, have ? st->max[k] : NAN};
    for (int j = 0; j < 4; ++j) {
      put(&l, ",", 1);
      if (cols.label[k]) { /* a beam's label: at the ends only */
        const char *lab = j < 2 && res ? label_of(res, x[j]) : NULL;
        if (lab)
          puts_(&l, lab);
      } else {
        put_num(&l, x[j]);
      }
    }
  }
  if (summary_has_allowable(c)) {
    put(&l, ",", 1);
    if (res)
      put_num(&l, res->load_path ? res->allowable_load_factor
                                 : res->allowable_deg);
  }
  put(&l, ",", 1);
  if (res) {
    snprintf(b, sizeof b, "%d",
             res->accuracy.done && res->accuracy.target > 0.0
                 ? res->accuracy.control_points
                 : c->disc.control_points);
    puts_(&l, b);
  }
  put(&l, ",", 1);
  if (res && res->accuracy.done)
    put_num(&l, fmax(res->accuracy.torque_rel, res->accuracy.position_rel));
  put(&l, ",", 1);
  if (message) { /* one line a row, whatever the message holds */
    char *m = strdup(message);
    for (char *q = m; q && *q; ++q)
      if (*q == '\n' || *q == '\r')
        *q = ' ';
    put_field(&l, m ? m : "");
    free(m);
  }
  put(&l, "\n", 1);
  if (l.oom) {
    free(l.s);
    return NULL;
  }
  return l.s;
}

char *fz_summary_row(const fz_case *c, size_t v, const fz_run_result *res,
                     const fz_summary_stats *st, const char *message) {
  return summary_row(c, v, res ? "ok" : "failed", res, st, message);
}

char *fz_summary_pending_row(const fz_case *c, size_t v) {
  return summary_row(c, v, "pending", NULL, NULL, NULL);
}
