/* Clocks for the cost reports, in s: CPU time of the process and of the
 * calling thread (a case's own cost when cases run in threads), and the
 * monotonic wall clock (CLOCK_MONOTONIC: per-stage accumulators inside the
 * solver, read thousands of times, and elapsed times). */
#ifndef FZ_CPUTIME_H
#define FZ_CPUTIME_H
double fz_cputime(void);
double fz_threadtime(void);
double fz_walltime(void);
#endif
