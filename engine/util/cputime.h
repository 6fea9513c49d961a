/* Clocks for the cost reports: CPU time of the process (totals of a run)
 * and a cheap monotonic clock (per-stage accumulators inside the solver,
 * which are read thousands of times: the process CPU clock is a system
 * call each time). Both in s. */
#ifndef FZ_CPUTIME_H
#define FZ_CPUTIME_H
double fz_cputime(void);
double fz_walltime(void);
#endif
