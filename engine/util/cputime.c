#include <config.h>

#include <time.h>

#include "cputime.h"

static double read_clock(clockid_t id) {
  struct timespec ts;
  if (clock_gettime(id, &ts) != 0)
    return 0.0;
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double fz_cputime(void) {
  return read_clock(CLOCK_PROCESS_CPUTIME_ID);
}
double fz_threadtime(void) {
  return read_clock(CLOCK_THREAD_CPUTIME_ID);
}
double fz_walltime(void) {
  return read_clock(CLOCK_MONOTONIC);
}
