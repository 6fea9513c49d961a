/* MPI transport for studies (DESIGN.md 6.4): rank 0 hands out variants and
 * writes; the others ask for work and send their rows back. */
#include <config.h>

#include <stdlib.h>

#include "sweep_mpi.h"

#ifdef FZ_HAVE_MPI
#include <mpi.h>

static int started, rank, ranks = 1;

void sweep_mpi_init(int *argc, char ***argv) {
  int provided;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) !=
      MPI_SUCCESS)
    return;
  started = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
}

void sweep_mpi_finalize(void) {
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
