/* The message transport of a study spread over MPI ranks (built with
 * --with-mpi; otherwise one rank, and these do nothing). Only the main
 * thread of a rank calls them (MPI_THREAD_FUNNELED). */
#ifndef FZ_CLI_SWEEP_MPI_H
#define FZ_CLI_SWEEP_MPI_H

#include <stddef.h>

enum { FZ_MSG_REQUEST = 1, FZ_MSG_JOBS = 2, FZ_MSG_ROW = 3, FZ_MSG_DONE = 4 };

/* Start MPI when the program runs under mpirun (a no-op otherwise). */
void sweep_mpi_init(int *argc, char ***argv);
void sweep_mpi_finalize(void);
int sweep_mpi_rank(void);
int sweep_mpi_ranks(void);
/* Send @p n bytes to rank @p to; 0 or -1. */
int sweep_mpi_send(int to, int tag, const void *buf, size_t n);
/* Send @p buf (malloc'd; freed when sent) without waiting for rank @p to
 * to take it: a blocking send of a row spins until the receiver polls. */
int sweep_mpi_isend(int to, int tag, void *buf, size_t n);
/* Free the buffers of the sends that have completed; with @p wait, wait
 * for all of them first. */
void sweep_mpi_sent(int wait);
/* A message waiting (1, its source, tag and size) or not (0). */
int sweep_mpi_probe(int *from, int *tag, size_t *n);
/* Receive the message sweep_mpi_probe announced; 0 or -1. */
int sweep_mpi_recv(int from, int tag, void *buf, size_t n);
/* End every rank (a rank that cannot go on). */
void sweep_mpi_abort(int code);

#endif
