/* mpi.h: the few MPI calls a sweep needs, behind a small interface so the
 * rest of the program compiles without MPI (without configure --with-mpi
 * every call fails and rwy_mpi_available() says so).  Whether mpirun
 * started the process is the runner's to tell (command.c).
 *
 * Only the main thread calls these (MPI_THREAD_FUNNELED). */
#ifndef RWY_MPI_H
#define RWY_MPI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Whether this program was built with MPI. */
bool rwy_mpi_available(void);

/* 0 with rank and size, or -1 (not available or MPI_Init failed). */
int rwy_mpi_init(int *argc, char ***argv, int *rank, int *size);
void rwy_mpi_finalize(void);
/* Ends every rank with code. */
void rwy_mpi_abort(int code);

/* Broadcasts from rank 0. 0 or -1. */
int rwy_mpi_bcast_u64(uint64_t *v, size_t n);
/* Point-to-point bytes, tag 0, in order per pair of ranks. 0 or -1. */
int rwy_mpi_send(const void *buf, size_t len, int to);
int rwy_mpi_recv(void *buf, size_t len, int from);

#endif
