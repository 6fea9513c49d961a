/* MPI transport for studies (DESIGN.md 6.4): rank 0 hands out variants and
 * writes; the others ask for work and send their rows back. */
#include <config.h>

#include <stdlib.h>

#include "sweep_mpi.h"

#ifdef FZ_HAVE_MPI
#include <mpi.h>

static int started, rank, ranks = 1;
/* The sends under way and their buffers. */
static MPI_Request *reqs;
static void **bufs;
static int nreq, capreq;

/* Started by a launcher (mpirun, mpiexec, srun)? Each says so in the
 * environment; a flexzoo run by hand stays one process without MPI (a
 * singleton MPI_Init costs tens of milliseconds and writes session files). */
static int launched(void) {
  static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE",
                                     "PMI_RANK", "PMIX_RANK",
                                     "MPI_LOCALNRANKS", NULL};
  for (int i = 0; vars[i]; ++i)
    if (getenv(vars[i]))
      return 1;
  return 0;
}

void sweep_mpi_init(int *argc, char ***argv) {
  int provided;
  if (!launched() ||
      MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) !=
          MPI_SUCCESS)
    return;
  started = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
}

void sweep_mpi_finalize(void) {
  sweep_mpi_sent(1);
  free(reqs);
  free(bufs);
  reqs = NULL;
  bufs = NULL;
  nreq = capreq = 0;
  if (started)
    MPI_Finalize();
  started = 0;
}

int sweep_mpi_rank(void) { return rank; }
int sweep_mpi_ranks(void) { return ranks; }

int sweep_mpi_send(int to, int tag, const void *buf, size_t n) {
  return MPI_Send(buf, (int)n, MPI_BYTE, to, tag, MPI_COMM_WORLD) ==
                 MPI_SUCCESS
             ? 0
             : -1;
}

void sweep_mpi_sent(int wait) {
  int i = 0;
  while (i < nreq) {
    int done = 0;
    if (wait)
      MPI_Wait(&reqs[i], MPI_STATUS_IGNORE), done = 1;
    else
      MPI_Test(&reqs[i], &done, MPI_STATUS_IGNORE);
    if (done) {
      free(bufs[i]);
      reqs[i] = reqs[--nreq];
      bufs[i] = bufs[nreq];
    } else {
      ++i;
    }
  }
}

int sweep_mpi_isend(int to, int tag, void *buf, size_t n) {
  if (nreq == capreq) {
    const int cap = capreq ? 2 * capreq : 64;
    MPI_Request *r = realloc(reqs, (size_t)cap * sizeof *r);
    void **b;
    if (r)
      reqs = r;
    b = r ? realloc(bufs, (size_t)cap * sizeof *b) : NULL;
    if (!b) { /* no room to track it: send it the slow way */
      const int rc = sweep_mpi_send(to, tag, buf, n);
      free(buf);
      return rc;
    }
    bufs = b;
    capreq = cap;
  }
  if (MPI_Isend(buf, (int)n, MPI_BYTE, to, tag, MPI_COMM_WORLD,
                &reqs[nreq]) != MPI_SUCCESS) {
    free(buf);
    return -1;
  }
  bufs[nreq++] = buf;
  return 0;
}

int sweep_mpi_probe(int *from, int *tag, size_t *n) {
  MPI_Status st;
  int flag = 0, count = 0;
  if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st) !=
          MPI_SUCCESS ||
      !flag)
    return 0;
  MPI_Get_count(&st, MPI_BYTE, &count);
  *from = st.MPI_SOURCE;
  *tag = st.MPI_TAG;
  *n = (size_t)count;
  return 1;
}

int sweep_mpi_recv(int from, int tag, void *buf, size_t n) {
  return MPI_Recv(buf, (int)n, MPI_BYTE, from, tag, MPI_COMM_WORLD,
                  MPI_STATUS_IGNORE) == MPI_SUCCESS
             ? 0
             : -1;
}

void sweep_mpi_abort(int code) {
  if (started && ranks > 1)
    MPI_Abort(MPI_COMM_WORLD, code);
}

#else /* one rank */

void sweep_mpi_init(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
}
void sweep_mpi_finalize(void) {}
int sweep_mpi_rank(void) { return 0; }
int sweep_mpi_ranks(void) { return 1; }
int sweep_mpi_send(int to, int tag, const void *buf, size_t n) {
  (void)to, (void)tag, (void)buf, (void)n;
  return -1;
}
int sweep_mpi_isend(int to, int tag, void *buf, size_t n) {
  (void)to, (void)tag, (void)n;
  free(buf);
  return -1;
}
void sweep_mpi_sent(int wait) { (void)wait; }
int sweep_mpi_probe(int *from, int *tag, size_t *n) {
  (void)from, (void)tag, (void)n;
  return 0;
}
int sweep_mpi_recv(int from, int tag, void *buf, size_t n) {
  (void)from, (void)tag, (void)buf, (void)n;
  return -1;
}
void sweep_mpi_abort(int code) { (void)code; }

#endif
