/* The parameter studies of `flexzoo run` (DESIGN.md 6.4): every variant of
 * every swept case in one work queue of threads (and of MPI ranks), each
 * case's summary written in variant order as the rows come in. */
#ifndef FZ_CLI_SWEEP_RUN_H
#define FZ_CLI_SWEEP_RUN_H

#include <signal.h>
#include <stddef.h>

#include <flexzoo/flexzoo.h>
#include <flexzoo/outdir.h>

typedef struct sweep_opts {
  int threads;          /* worker threads (>= 1) */
  int shard_k, shard_n; /* this shard, 0 <= K < N (1 of 1: no sharding) */
  int resume;           /* keep the complete rows of an earlier summary */
  int progress;         /* a progress line on stderr */
  const char *sha256;   /* the scenario's digest (resume checks it) */
  volatile sig_atomic_t *stop; /* set by a signal: finish what runs, keep
                                  what is done, write the rest as pending */
} sweep_opts;

typedef struct sweep_totals {
  size_t variants, solved, failed, resumed, pending;
} sweep_totals;

/* The summary's file name of swept case @p c under these options. */
void sweep_summary_name(const fz_case *c, const sweep_opts *o, char *buf,
                        size_t size);

/* Run the swept cases of @p s into @p d. Returns 0, or -1 with the reason
 * printed (a bad earlier summary for --resume, an output error). */
int sweep_run(const fz_scenario *s, const fz_registry *reg, fz_outdir *d,
              const sweep_opts *o, sweep_totals *t);

/* Rank 0, leaving without (or after) a study: answer the other ranks'
 * requests with "no more" until each has said it is done, so that none
 * waits for ever. A no-op on one rank or once done. */
void sweep_release_ranks(void);

/* --resume, before anything is solved or written: every swept case's
 * earlier summary in @p d must be this study's. 0, or -1 (printed). */
int sweep_check_resume(const fz_scenario *s, fz_outdir *d,
                       const sweep_opts *o);

/* `flexzoo merge DIR`: join every case's summary.K-of-N.csv into its
 * summary.csv; 0, or 1 with the reason printed. */
int sweep_merge(const char *dir, int quiet);

#endif
