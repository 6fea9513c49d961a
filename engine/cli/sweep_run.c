/* Parameter studies: a work queue of variants over threads, and each swept
 * case's summary.csv written in variant order as the rows come in. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "sweep_run.h"
#include "sweep_mpi.h"

/* One swept case's summary: its variants of this shard in order (local
 * index li: variant K + li N), the rows computed and not yet written, and
 * for --resume the earlier summary's complete rows. */
typedef struct sink {
  int ci;
  const fz_case *c;
  size_t count;         /* variants of this shard */
  size_t next;          /* the next local index to write */
  char **ring;          /* computed rows, at li % cap, for li >= next */
  size_t cap;
  unsigned char *old;   /* resume: 1 where the earlier summary is complete */
  FILE *oldf;           /* ... read again, in step, to copy those rows */
  char *oldline;
  size_t oldcap;
  fz_outfile *out;
  char *header;
  char name[FZ_NAME_MAX + 32]; /* the summary's file name */
} sink;

typedef struct done_row {
  int si;
  size_t li;
  char *row;
  int status;
} done_row;

typedef struct pool {
  const fz_scenario *s;
  const fz_registry *reg;
  fz_outdir *d;
  const sweep_opts *o;
  sink *sinks;
  int nsinks;
  pthread_mutex_t mu, io;
  pthread_cond_t cv;
  int cur;        /* the next job: sink, and local index in it */
  size_t cur_li;
  size_t inflight;
  done_row *done;
  size_t ndone, capdone;
  int quit;       /* no more jobs are handed out */
  int nomem;
  /* MPI, rank 0: jobs out at the other ranks, ranks still working. */
  size_t remote_out;
  int ranks_active;
  double last_serve; /* when serve() last polled */
  /* MPI, the other ranks: the jobs rank 0 sent, and whether it has more. */
  int remote;
  struct job { int si; size_t li; } *queue;
  size_t qhead, qtail, qcap;
  int exhausted;
} pool;

/* A job or a row's head as it travels between ranks. */
typedef struct wire_job {
  int32_t si, status;
  uint64_t li;
} wire_job;

void sweep_summary_name(const fz_case *c, const sweep_opts *o, char *buf,
                        size_t size) {
  if (o->shard_n > 1)
    snprintf(buf, size, "%s/summary.%d-of-%d.csv", c->name, o->shard_k,
             o->shard_n);
  else
    snprintf(buf, size, "%s/summary.csv", c->name);
}

/* The variants of swept case @p c in this shard: K, K + N, ... below its
 * count. */
static size_t shard_count(const fz_case *c, const sweep_opts *o) {
  const size_t nv = c->sweep->nvariants, k = (size_t)o->shard_k,
               n = (size_t)o->shard_n;
  return nv > k ? (nv - k + n - 1) / n : 0;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ------------------------------------------------------------ jobs --- */

/* The next variant to solve, under p->mu: 0 and its sink and local index,
 * or -1 when there is none (or the study stops). */
static int take_job(pool *p, int *si, size_t *li) {
  if (p->remote) /* a rank other than 0: the jobs it was sent */
    for (;;) {
      if (p->qhead < p->qtail) {
        *si = p->queue[p->qhead].si;
        *li = p->queue[p->qhead++].li;
        return 0;
      }
      if (p->exhausted || p->quit)
        return -1;
      pthread_cond_wait(&p->cv, &p->mu);
    }
  while (!p->quit && p->cur < p->nsinks) {
    sink *k = &p->sinks[p->cur];
    if (p->cur_li >= k->count) {
      ++p->cur;
      p->cur_li = 0;
      continue;
    }
    if (k->old && k->old[p->cur_li]) {
      ++p->cur_li;
      continue;
    }
    *si = p->cur;
    *li = p->cur_li++;
    return 0;
  }
  return -1;
}

static int sweep_take_job(pool *p, int *si, size_t *li) {
  int rc;
  pthread_mutex_lock(&p->mu);
  rc = take_job(p, si, li);
  if (rc == 0)
    ++p->inflight;
  pthread_mutex_unlock(&p->mu);
  return rc;
}

static size_t sweep_variant_of(const pool *p, size_t li) {
  return (size_t)p->o->shard_k + li * (size_t)p->o->shard_n;
}

/* A row done: by a thread of this rank (@p local), or sent by another. */
static void sweep_put_row(pool *p, int si, size_t li, char *row, int status,
                          int local) {
  pthread_mutex_lock(&p->mu);
  if (p->ndone == p->capdone) {
    const size_t cap = p->capdone ? 2 * p->capdone : 64;
    done_row *n = realloc(p->done, cap * sizeof *n);
    if (n) {
      p->done = n;
      p->capdone = cap;
    }
  }
  if (p->ndone < p->capdone) {
    p->done[p->ndone].si = si;
    p->done[p->ndone].li = li;
    p->done[p->ndone].row = row;
    p->done[p->ndone].status = status;
    ++p->ndone;
  } else { /* no room for it: the study ends (out of memory) */
    p->nomem = 1;
    p->quit = 1;
    free(row);
  }
  if (local)
    --p->inflight;
  else
    --p->remote_out;
  pthread_cond_broadcast(&p->cv);
  pthread_mutex_unlock(&p->mu);
}

/* Solve one variant, with its own CSV when output.variants asks. */
static char *sweep_solve(pool *p, int si, size_t li, int *status) {
  const sink *k = &p->sinks[si];
  const size_t v = sweep_variant_of(p, li);
  fz_outfile *csv = NULL;
  char *row = NULL;
  if (k->c->output.variants && p->d) {
    char name[FZ_NAME_MAX + 32];
    fz_error err = {0};
    snprintf(name, sizeof name, "%s/%05zu.csv", k->c->name, v);
    pthread_mutex_lock(&p->io);
    csv = fz_outfile_create(p->d, name, &err);
    pthread_mutex_unlock(&p->io);
    if (!csv) { /* the variant is not done without its file */
      *status = FZ_VARIANT_FAILED;
      return fz_summary_row(k->c, v, NULL, NULL, err.msg);
    }
  }
  *status = fz_variant_run(p->s, k->ci, v, p->reg,
                           csv ? fz_outfile_stream(csv) : NULL, &row);
  if (csv) {
    fz_error err = {0};
    pthread_mutex_lock(&p->io);
    if (*status == FZ_VARIANT_OK) {
      if (fz_outfile_commit(csv, &err) < 0) {
        free(row);
        *status = FZ_VARIANT_FAILED;
        row = fz_summary_row(k->c, v, NULL, NULL, err.msg);
      }
    } else {
      fz_outfile_abort(csv);
    }
    pthread_mutex_unlock(&p->io);
  }
  return row;
}

static void *worker(void *pv) {
  pool *p = pv;
  sigset_t all;
  int si;
  size_t li;
  /* The signals go to the main thread, which ends the study in order. */
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, NULL);
  while (sweep_take_job(p, &si, &li) == 0) {
    int status;
    char *row = sweep_solve(p, si, li, &status);
    if (status == FZ_VARIANT_NOMEM)
      row = NULL;
    sweep_put_row(p, si, li, row, status, 1);
  }
  return NULL;
}

/* ------------------------------------------------------ MPI ranks --- */

/* Rank 0, between the rows: answer the other ranks' requests for work and
 * take their rows. */
static void serve(pool *p) {
  int from, tag;
  size_t n;
  /* Every 0.2 ms at most: a probe polls MPI's transports (tens of
   * microseconds). */
  if (sweep_mpi_ranks() < 2 || p->ranks_active <= 0 ||
      now_s() - p->last_serve < 2e-4)
    return;
  p->last_serve = now_s();
  sweep_mpi_sent(0); /* (the buffers of the jobs sent that have gone) */
  while (sweep_mpi_probe(&from, &tag, &n)) {
    char *buf = malloc(n + 1);
    if (!buf || sweep_mpi_recv(from, tag, buf, n) < 0) {
      fprintf(stderr, "flexzoo: MPI: lost a message from rank %d\n", from);
      sweep_mpi_abort(1);
      exit(1);
    }
    buf[n] = '\0';
    if (tag == FZ_MSG_REQUEST) {
      int32_t want = 0;
      wire_job *jobs;
      size_t k = 0;
      memcpy(&want, buf, n >= sizeof want ? sizeof want : 0);
      jobs = malloc((size_t)(want > 0 ? want : 1) * sizeof *jobs);
      pthread_mutex_lock(&p->mu);
      while (jobs && k < (size_t)want) {
        int si;
        size_t li;
        if (take_job(p, &si, &li) < 0)
          break;
        jobs[k].si = si;
        jobs[k].status = 0;
        jobs[k++].li = li;
      }
      p->remote_out += k;
      pthread_mutex_unlock(&p->mu);
      if (jobs)
        sweep_mpi_isend(from, FZ_MSG_JOBS, jobs, k * sizeof *jobs);
      else
        sweep_mpi_send(from, FZ_MSG_JOBS, "", 0);
    } else if (tag == FZ_MSG_ROW && n > sizeof(wire_job)) {
      wire_job h;
      memcpy(&h, buf, sizeof h);
      sweep_put_row(p, h.si, (size_t)h.li, strdup(buf + sizeof h), h.status,
                    0);
    } else if (tag == FZ_MSG_DONE) {
      --p->ranks_active;
    }
    free(buf);
  }
}

/* Rank 0 waits for the other ranks as long as they work. */
static int remote_busy(const pool *p) {
  return p->remote_out > 0 || p->ranks_active > 0;
}

/* A rank other than 0: ask rank 0 for jobs, solve them in this rank's
 * threads, send the rows back, until rank 0 has no more. */
static int remote_loop(pool *p) {
  const int32_t want = 64 * p->o->threads;
  int requested = 0;
  for (;;) {
    done_row *batch;
    size_t nb, queued;
    int finished, from, tag, quiet = 1;
    size_t n;
    pthread_mutex_lock(&p->mu);
    batch = p->done;
    nb = p->ndone;
    p->done = NULL;
    p->ndone = p->capdone = 0;
    queued = p->qtail - p->qhead;
    pthread_mutex_unlock(&p->mu);
    for (size_t j = 0; j < nb; ++j) {
      const size_t len = batch[j].row ? strlen(batch[j].row) : 0;
      char *msg = malloc(sizeof(wire_job) + len + 1);
      wire_job h = {batch[j].si, batch[j].status, batch[j].li};
      if (!msg || !batch[j].row) {
        fprintf(stderr, "flexzoo: rank %d: out of memory\n", sweep_mpi_rank());
        sweep_mpi_abort(1);
        exit(1);
      }
      memcpy(msg, &h, sizeof h);
      memcpy(msg + sizeof h, batch[j].row, len + 1);
      sweep_mpi_isend(0, FZ_MSG_ROW, msg, sizeof h + len + 1);
      free(batch[j].row);
      quiet = 0;
    }
    free(batch);
    sweep_mpi_sent(0);
    if (!requested && !p->exhausted && queued < (size_t)want / 2) {
      sweep_mpi_send(0, FZ_MSG_REQUEST, &want, sizeof want);
      requested = 1;
    }
    while (sweep_mpi_probe(&from, &tag, &n)) {
      char *buf = malloc(n ? n : 1);
      const size_t k = n / sizeof(wire_job);
      if (!buf || sweep_mpi_recv(from, tag, buf, n) < 0) {
        sweep_mpi_abort(1);
        exit(1);
      }
      pthread_mutex_lock(&p->mu);
      if (tag == FZ_MSG_JOBS) {
        requested = 0;
        if (k == 0)
          p->exhausted = 1;
        if (p->qhead == p->qtail)
          p->qhead = p->qtail = 0;
        if (p->qtail + k > p->qcap) {
          size_t cap = p->qcap ? p->qcap : 64;
          struct job *q;
          while (cap < p->qtail + k)
            cap *= 2;
          if (!(q = realloc(p->queue, cap * sizeof *q))) {
            sweep_mpi_abort(1);
            exit(1);
          }
          p->queue = q;
          p->qcap = cap;
        }
        for (size_t j = 0; j < k; ++j) {
          wire_job h;
          memcpy(&h, buf + j * sizeof h, sizeof h);
          p->queue[p->qtail].si = h.si;
          p->queue[p->qtail++].li = (size_t)h.li;
        }
        pthread_cond_broadcast(&p->cv);
      }
      pthread_mutex_unlock(&p->mu);
      free(buf);
      quiet = 0;
    }
    pthread_mutex_lock(&p->mu);
    finished = p->exhausted && p->qhead == p->qtail && p->inflight == 0 &&
               p->ndone == 0;
    pthread_mutex_unlock(&p->mu);
    if (finished) {
      sweep_mpi_sent(1); /* every row there before the last word */
      sweep_mpi_send(0, FZ_MSG_DONE, "", 0);
      return 0;
    }
    if (quiet)
      usleep(500);
  }
}

/* -------------------------------------------------------- the sinks --- */

/* The earlier summary's row of local index @p li (resume). */
static const char *old_row(sink *k, size_t li, const sweep_opts *o) {
  const size_t v = (size_t)o->shard_k + li * (size_t)o->shard_n;
  ssize_t n;
  if (!k->oldf)
    return NULL;
  while ((n = getline(&k->oldline, &k->oldcap, k->oldf)) > 0)
    if (strtoull(k->oldline, NULL, 10) == v)
      return k->oldline;
  return NULL;
}

static int write_row(sink *k, const char *row) {
  if (!k->out) /* (a checkpoint that failed: the study is ending) */
    return -1;
  return fputs(row, fz_outfile_stream(k->out)) < 0 ? -1 : 0;
}

/* Write what can be written: the rows from k->next on that are there. */
static int flush_sink(pool *p, sink *k) {
  while (k->next < k->count) {
    const size_t li = k->next;
    if (k->old && k->old[li]) {
      const char *r = old_row(k, li, p->o);
      if (!r || write_row(k, r) < 0)
        return -1;
    } else if (k->ring[li % k->cap]) {
      const int rc = write_row(k, k->ring[li % k->cap]);
      free(k->ring[li % k->cap]);
      k->ring[li % k->cap] = NULL;
      if (rc < 0)
        return -1;
    } else {
      break;
    }
    ++k->next;
  }
  return 0;
}

/* Place a computed row; the ring grows when the rows run far ahead of the
 * oldest one still being solved. */
static int place(sink *k, size_t li, char *row) {
  if (li - k->next >= k->cap) {
    size_t cap = k->cap;
    char **ring;
    while (li - k->next >= cap)
      cap *= 2;
    if (!(ring = calloc(cap, sizeof *ring)))
      return -1;
    for (size_t j = k->next; j < k->next + k->cap; ++j)
      ring[j % cap] = k->ring[j % k->cap];
    free(k->ring);
    k->ring = ring;
    k->cap = cap;
  }
  k->ring[li % k->cap] = row;
  return 0;
}

/* Split the first @p n fields of CSV line @p s (quotes respected) into
 * @p f; returns how many there were. */
static size_t fields(const char *s, const char **f, size_t *len, size_t n) {
  size_t i = 0;
  while (i < n && *s && *s != '\n') {
    int quoted = 0;
    f[i] = s;
    while (*s && (quoted || (*s != ',' && *s != '\n'))) {
      if (*s == '"')
        quoted = !quoted;
      ++s;
    }
    len[i] = (size_t)(s - f[i]);
    ++i;
    if (*s == ',')
      ++s;
  }
  return i;
}

/* --resume: read the earlier summary of sink @p k; every complete row
 * must be this study's (same variant, same values). */
static int load_old(pool *p, sink *k, const char *name, size_t *resumed,
                    size_t *failed, int keep) {
  fz_error err = {0};
  int missing;
  char *line = NULL;
  size_t cap = 0, lineno = 1, last = (size_t)-1;
  ssize_t n;
  FILE *f = fz_outdir_read(p->d, name, &missing, &err);
  if (!f) {
    if (missing)
      return 0;
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    return -1;
  }
  n = getline(&line, &cap, f);
  if (n <= 0 || strcmp(line, k->header) != 0) {
    fprintf(stderr,
            "flexzoo: cannot resume %s/%s: its columns are not this "
            "study's (remove it, or run without --resume)\n",
            fz_outdir_path(p->d), name);
    goto fail;
  }
  if (!(k->old = calloc(k->count ? k->count : 1, 1)))
    goto fail;
  while ((n = getline(&line, &cap, f)) > 0) {
    const char *fv[2 + FZ_SWEEP_MAX_AXES];
    size_t fl[2 + FZ_SWEEP_MAX_AXES], v, li;
    const int naxes = k->c->sweep->naxes;
    char *end;
    ++lineno;
    v = strtoull(line, &end, 10);
    if (fields(line, fv, fl, 2 + (size_t)naxes) != 2 + (size_t)naxes ||
        end == line || *end != ',' ||
        v % (size_t)p->o->shard_n != (size_t)p->o->shard_k ||
        (li = v / (size_t)p->o->shard_n) >= k->count ||
        (last != (size_t)-1 && li <= last)) {
      fprintf(stderr,
              "flexzoo: cannot resume %s/%s:%zu: not a row of this study "
              "(variant out of order or not of this shard)\n",
              fz_outdir_path(p->d), name, lineno);
      goto fail;
    }
    last = li;
    for (int a = 0; a < naxes; ++a) {
      char text[48];
      fz_sweep_value(k->c->sweep, v, a, text, NULL);
      const int quoted = fl[2 + a] >= 2 && fv[2 + a][0] == '"';
      const char *fvv = quoted ? fv[2 + a] + 1 : fv[2 + a];
      const size_t fll = quoted ? fl[2 + a] - 2 : fl[2 + a];
      /* (a value with a comma is quoted in the file; none has a quote) */
      if (!(fll == strlen(text) && memcmp(fvv, text, fll) == 0)) {
        fprintf(stderr,
                "flexzoo: cannot resume %s/%s:%zu: variant %zu has %s = "
                "%.*s there and %s in the scenario\n",
                fz_outdir_path(p->d), name, lineno, v,
                k->c->sweep->axis[a].path, (int)fl[2 + a], fv[2 + a], text);
        goto fail;
      }
    }
    if ((fl[1] == 2 && memcmp(fv[1], "ok", 2) == 0) ||
        (fl[1] == 6 && memcmp(fv[1], "failed", 6) == 0)) {
      k->old[li] = 1;
      /* An ok variant's own file is kept too; without it, solved again. */
      if (keep && fl[1] == 2 && k->c->output.variants) {
        char file[FZ_NAME_MAX + 32];
        fz_error kerr = {0};
        snprintf(file, sizeof file, "%s/%05zu.csv", k->c->name, v);
        if (fz_outdir_keep(p->d, file, -1, &kerr) < 0)
          k->old[li] = 0;
      }
      *resumed += k->old[li];
      *failed += k->old[li] && fl[1] == 6;
    }
  }
  free(line);
  /* Read again from the first row, in step with the writing. */
  rewind(f);
  if (getline(&k->oldline, &k->oldcap, f) <= 0)
    goto fail2;
  k->oldf = f;
  return 0;
fail:
  free(line);
fail2:
  fclose(f);
  return -1;
}

int sweep_check_resume(const fz_scenario *s, fz_outdir *d,
                       const sweep_opts *o) {
  pool p;
  int rc = 0;
  memset(&p, 0, sizeof p);
  p.s = s;
  p.d = d;
  p.o = o;
  for (int i = 0; i < s->ncases && rc == 0; ++i) {
    const fz_case *c = &s->cases[i];
    char name[FZ_NAME_MAX + 32];
    size_t resumed = 0, failed = 0;
    sink k;
    if (!c->sweep)
      continue;
    memset(&k, 0, sizeof k);
    k.ci = i;
    k.c = c;
    k.count = shard_count(c, o);
    if (!(k.header = fz_summary_header(c))) {
      fprintf(stderr, "flexzoo: out of memory\n");
      return -1;
    }
    sweep_summary_name(c, o, name, sizeof name);
    rc = load_old(&p, &k, name, &resumed, &failed, 0);
    free(k.header);
    free(k.old);
    free(k.oldline);
    if (k.oldf)
      fclose(k.oldf);
  }
  return rc;
}

/* "variants done/all (failed), rate, ETA"; the rate counts only what this
 * run solved (not the @p resumed rows of an earlier one). */
/* A checkpoint: the summary as it stands (the rows done, the rest pending)
 * put in place, then written anew from it, as --resume would: a study
 * killed outright (SIGKILL, a lost node) resumes from its last one. */
static int checkpoint(pool *p, sink *k) {
  fz_error err = {0};
  int missing;
  FILE *f;
  if (flush_sink(p, k) < 0)
    return -1;
  /* (the workers read old in take_job, under the lock) */
  pthread_mutex_lock(&p->mu);
  if (!k->old)
    k->old = calloc(k->count ? k->count : 1, 1);
  for (size_t li = 0; k->old && li < k->next; ++li)
    k->old[li] = 1;
  pthread_mutex_unlock(&p->mu);
  if (!k->old)
    return -1;
  for (size_t li = k->next; li < k->count; ++li) {
    char *r = li - k->next < k->cap ? k->ring[li % k->cap] : NULL;
    int rc;
    if (r) { /* done, waiting for an earlier one: kept as old */
      rc = write_row(k, r);
      free(r);
      k->ring[li % k->cap] = NULL;
      pthread_mutex_lock(&p->mu);
      k->old[li] = 1;
      pthread_mutex_unlock(&p->mu);
    } else if (k->old[li]) {
      const char *o = old_row(k, li, p->o);
      rc = o ? write_row(k, o) : -1;
    } else {
      char *pr = fz_summary_pending_row(k->c, sweep_variant_of(p, li));
      rc = pr ? write_row(k, pr) : -1;
      free(pr);
    }
    if (rc < 0)
      return -1;
  }
  fz_outfile_set_rows(k->out, (long)k->count);
  pthread_mutex_lock(&p->io);
  if (fz_outfile_commit(k->out, &err) < 0) {
    pthread_mutex_unlock(&p->io);
    k->out = NULL;
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    return -1;
  }
  k->out = fz_outfile_create(p->d, k->name, &err);
  pthread_mutex_unlock(&p->io);
  if (k->oldf)
    fclose(k->oldf);
  k->oldf = NULL;
  f = k->out ? fz_outdir_read(p->d, k->name, &missing, &err) : NULL;
  if (!f || getline(&k->oldline, &k->oldcap, f) <= 0) {
    fprintf(stderr, "flexzoo: checkpoint of %s: %s\n", k->name,
            err.msg[0] ? err.msg : "cannot read it back");
    if (f)
      fclose(f);
    return -1; /* (the study ends; the checkpoint stays in place) */
  }
  k->oldf = f;
  fputs(k->header, fz_outfile_stream(k->out));
  k->next = 0;
  return flush_sink(p, k);
}

static void progress_line(size_t done, size_t total, size_t failed,
                          size_t resumed, double t0, int final) {
  const double dt = now_s() - t0,
               rate = dt > 0 ? (double)(done - resumed) / dt : 0.0;
  const double eta = rate > 0 ? (double)(total - done) / rate : 0.0;
  fprintf(stderr, "\rflexzoo: %zu/%zu variants", done, total);
  if (failed)
    fprintf(stderr, " (%zu failed)", failed);
  fprintf(stderr, ", %.4g/s", rate);
  if (!final && rate > 0)
    fprintf(stderr, ", ETA %d:%02d:%02d", (int)(eta / 3600),
            (int)fmod(eta / 60, 60), (int)fmod(eta, 60));
  fputs(final ? "\n" : "   ", stderr);
}

/* The worker threads of this rank (o->threads); how many started (0:
 * none, said on stderr). */
static int start_workers(pool *p, pthread_t **tids) {
  int nt = 0;
  *tids = calloc((size_t)p->o->threads, sizeof **tids);
  for (int i = 0; *tids && i < p->o->threads; ++i)
    if (pthread_create(&(*tids)[i], NULL, worker, p) == 0)
      ++nt;
  if (nt == 0)
    fprintf(stderr, "flexzoo: cannot start a worker thread\n");
  return nt;
}

/* Rank 0 has told every other rank that there is nothing (more) to do. */
static int ranks_released;

void sweep_release_ranks(void) {
  pool p;
  if (sweep_mpi_rank() != 0 || sweep_mpi_ranks() < 2 || ranks_released)
    return;
  memset(&p, 0, sizeof p);
  pthread_mutex_init(&p.mu, NULL);
  pthread_cond_init(&p.cv, NULL);
  p.quit = 1; /* every request answered with no jobs */
  p.ranks_active = sweep_mpi_ranks() - 1;
  while (p.ranks_active > 0) {
    serve(&p);
    usleep(500);
  }
  sweep_mpi_sent(1);
  pthread_mutex_destroy(&p.mu);
  pthread_cond_destroy(&p.cv);
  ranks_released = 1;
}

int sweep_run(const fz_scenario *s, const fz_registry *reg, fz_outdir *d,
              const sweep_opts *o, sweep_totals *t) {
  pool p;
  pthread_t *tids = NULL;
  int nt = 0, rc = 0;
  size_t total = 0, finished = 0, failed = 0, resumed = 0;
  double t0 = now_s(), last_progress = 0;
  /* Checkpoints: every minute, and never more than a twentieth of the
   * time (FLEXZOO_CHECKPOINT_S sets the minute). */
  const char *cps = getenv("FLEXZOO_CHECKPOINT_S");
  double every = cps && *cps ? strtod(cps, NULL) : 60.0, last_cp = now_s();

  memset(&p, 0, sizeof p);
  memset(t, 0, sizeof *t);
  p.s = s;
  p.reg = reg;
  p.d = d;
  p.o = o;
  pthread_mutex_init(&p.mu, NULL);
  pthread_mutex_init(&p.io, NULL);
  pthread_cond_init(&p.cv, NULL);
  p.sinks = calloc((size_t)s->ncases, sizeof *p.sinks);
  if (!p.sinks) {
    fprintf(stderr, "flexzoo: out of memory\n");
    return -1;
  }
  for (int i = 0; i < s->ncases; ++i) {
    const fz_case *c = &s->cases[i];
    sink *k;
    char name[FZ_NAME_MAX + 32];
    fz_error err = {0};
    if (!c->sweep)
      continue;
    k = &p.sinks[p.nsinks++];
    k->ci = i;
    k->c = c;
    k->count = shard_count(c, o);
    if (sweep_mpi_rank() > 0) { /* rows go to rank 0, which writes */
      p.remote = 1;
      continue;
    }
    k->cap = 64;
    k->ring = calloc(k->cap, sizeof *k->ring);
    k->header = fz_summary_header(c);
    if (!k->ring || !k->header) {
      fprintf(stderr, "flexzoo: out of memory\n");
      rc = -1;
      goto done;
    }
    sweep_summary_name(c, o, name, sizeof name);
    snprintf(k->name, sizeof k->name, "%s", name);
    if (o->resume && load_old(&p, k, name, &resumed, &failed, 1) < 0) {
      rc = -1;
      goto done;
    }
    if (!(k->out = fz_outfile_create(d, name, &err))) {
      fprintf(stderr, "flexzoo: %s\n", err.msg);
      rc = -1;
      goto done;
    }
    fputs(k->header, fz_outfile_stream(k->out));
    total += k->count;
  }
  if (p.remote) {
    if ((nt = start_workers(&p, &tids)) == 0) {
      sweep_mpi_abort(1);
      exit(1);
    }
    rc = remote_loop(&p);
    for (int i = 0; i < nt; ++i)
      pthread_join(tids[i], NULL);
    free(p.queue);
    goto done;
  }
  if (o->resume && resumed && o->progress)
    fprintf(stderr, "flexzoo: resuming: %zu variant%s already complete\n",
            resumed, resumed == 1 ? "" : "s");

  /* Rank 0 hands variants out to the other ranks and takes their rows;
   * its threads solve too. */
  p.ranks_active = sweep_mpi_ranks() - 1;
  if ((nt = start_workers(&p, &tids)) == 0) {
    rc = -1;
    goto done;
  }

  /* The writer: rows into place as they come, in variant order. */
  finished = resumed;
  for (;;) {
    done_row *batch;
    size_t nb;
    int all_done;
    pthread_mutex_lock(&p.mu);
    for (;;) {
      struct timespec ts;
      if (o->stop && *o->stop && !p.quit)
        p.quit = 1; /* finish what runs, hand out nothing more */
      all_done = (p.quit || p.cur >= p.nsinks) && p.inflight == 0 &&
                 !remote_busy(&p);
      if (p.ndone || all_done)
        break;
      clock_gettime(CLOCK_REALTIME, &ts);
      ts.tv_nsec += (p.ranks_active > 0 ? 500 : 20000) * 1000;
      if (ts.tv_nsec >= 1000000000L) {
        ts.tv_nsec -= 1000000000L;
        ++ts.tv_sec;
      }
      pthread_mutex_unlock(&p.mu);
      serve(&p); /* (rank 0: the other ranks' requests and rows) */
      pthread_mutex_lock(&p.mu);
      if (!p.ndone)
        pthread_cond_timedwait(&p.cv, &p.mu, &ts);
    }
    batch = p.done;
    nb = p.ndone;
    p.done = NULL;
    p.ndone = p.capdone = 0;
    pthread_mutex_unlock(&p.mu);
    serve(&p); /* (also while rows keep coming in) */
    for (size_t j = 0; j < nb; ++j) {
      sink *k = &p.sinks[batch[j].si];
      if (!batch[j].row) {
        p.nomem = 1;
        continue;
      }
      ++finished;
      if (batch[j].status != FZ_VARIANT_OK)
        ++failed;
      if (place(k, batch[j].li, batch[j].row) < 0) {
        free(batch[j].row);
        p.nomem = 1;
      } else if (rc == 0 && flush_sink(&p, k) < 0) {
        rc = -1;
      }
    }
    free(batch);
    if ((p.nomem || rc < 0) && !p.quit) { /* no point in going on */
      pthread_mutex_lock(&p.mu);
      p.quit = 1;
      pthread_mutex_unlock(&p.mu);
    }
    if (!all_done && rc == 0 && every > 0 && now_s() - last_cp > every) {
      const double tc = now_s();
      for (int i = 0; i < p.nsinks && rc == 0; ++i)
        if (checkpoint(&p, &p.sinks[i]) < 0)
          rc = -1;
      last_cp = now_s();
      if (20.0 * (last_cp - tc) > every)
        every = 20.0 * (last_cp - tc);
      if (rc < 0) {
        pthread_mutex_lock(&p.mu);
        p.quit = 1;
        pthread_mutex_unlock(&p.mu);
      }
    }
    if (o->progress && !all_done && now_s() - last_progress > 0.25) {
      progress_line(finished, total, failed, resumed, t0, 0);
      last_progress = now_s();
    }
    if (all_done && nb == 0)
      break;
  }
  if (o->progress)
    progress_line(finished, total, failed, resumed, t0, 1);
  for (int i = 0; i < nt; ++i)
    pthread_join(tids[i], NULL);
  if (p.ranks_active == 0)
    ranks_released = 1;
  if (p.nomem) {
    fprintf(stderr, "flexzoo: out of memory in the study\n");
    rc = -1;
  }

  /* What is not done (an interrupt) is written as pending: --resume
   * solves those. */
  for (int i = 0; i < p.nsinks && rc == 0; ++i) {
    sink *k = &p.sinks[i];
    fz_error err = {0};
    if (flush_sink(&p, k) < 0)
      rc = -1;
    while (rc == 0 && k->next < k->count) {
      char *r = k->ring[k->next % k->cap];
      if (!r) {
        r = fz_summary_pending_row(k->c, sweep_variant_of(&p, k->next));
        ++t->pending;
      } else {
        k->ring[k->next % k->cap] = NULL;
      }
      if (!r || write_row(k, r) < 0)
        rc = -1;
      free(r);
      ++k->next;
      if (rc == 0 && flush_sink(&p, k) < 0)
        rc = -1;
    }
    fz_outfile_set_rows(k->out, (long)k->count);
    if (rc == 0 && fz_outfile_commit(k->out, &err) < 0) {
      fprintf(stderr, "flexzoo: %s\n", err.msg);
      rc = -1;
    } else if (rc != 0) {
      fz_outfile_abort(k->out);
      fprintf(stderr, "flexzoo: writing %s/%s's summary failed: %s\n",
              fz_outdir_path(d), k->c->name, strerror(errno ? errno : EIO));
    }
    k->out = NULL;
  }
  t->variants = total;
  t->solved = finished - resumed;
  t->failed = failed;
  t->resumed = resumed;
done:
  for (int i = 0; i < p.nsinks; ++i) {
    sink *k = &p.sinks[i];
    for (size_t j = 0; k->ring && j < k->cap; ++j)
      free(k->ring[j]);
    free(k->ring);
    free(k->old);
    free(k->oldline);
    free(k->header);
    if (k->oldf)
      fclose(k->oldf);
    fz_outfile_abort(k->out);
  }
  for (size_t j = 0; j < p.ndone; ++j)
    free(p.done[j].row);
  free(p.done);
  free(p.sinks);
  free(tids);
  pthread_mutex_destroy(&p.mu);
  pthread_mutex_destroy(&p.io);
  pthread_cond_destroy(&p.cv);
  return rc;
}
