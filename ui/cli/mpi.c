/* mpi.c: the sweep's MPI calls: Open MPI's with configure --with-mpi,
 * otherwise ones that say MPI is missing. */
#include "mpi.h"

#include <stdlib.h>

#include "config.h"

#ifdef HAVE_MPI
#include <mpi.h>

bool rwy_mpi_available(void)
{
    return true;
}

int rwy_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
    int provided;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        return -1;
    /* A failed call returns an error instead of aborting the job. */
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    if (provided < MPI_THREAD_FUNNELED ||
        MPI_Comm_rank(MPI_COMM_WORLD, rank) != MPI_SUCCESS ||
        MPI_Comm_size(MPI_COMM_WORLD, size) != MPI_SUCCESS)
        return -1;
    return 0;
}

void rwy_mpi_finalize(void)
{
    MPI_Finalize();
}

void rwy_mpi_abort(int code)
{
    MPI_Abort(MPI_COMM_WORLD, code);
    exit(code);
}

int rwy_mpi_bcast_u64(uint64_t *v, size_t n)
{
    return MPI_Bcast(v, (int)n, MPI_UINT64_T, 0, MPI_COMM_WORLD) == MPI_SUCCESS
               ? 0 : -1;
}

int rwy_mpi_send(const void *buf, size_t len, int to)
{
    return MPI_Send(buf, (int)len, MPI_BYTE, to, 0, MPI_COMM_WORLD) == MPI_SUCCESS
               ? 0 : -1;
}

int rwy_mpi_recv(void *buf, size_t len, int from)
{
    return MPI_Recv(buf, (int)len, MPI_BYTE, from, 0, MPI_COMM_WORLD,
                    MPI_STATUS_IGNORE) == MPI_SUCCESS ? 0 : -1;
}

#else /* no MPI: every call fails */

bool rwy_mpi_available(void) { return false; }
int rwy_mpi_init(int *argc, char ***argv, int *rank, int *size) { return -1; }
void rwy_mpi_finalize(void) {}
void rwy_mpi_abort(int code) { exit(code); }
int rwy_mpi_bcast_u64(uint64_t *v, size_t n) { return -1; }
int rwy_mpi_send(const void *buf, size_t len, int to) { return -1; }
int rwy_mpi_recv(void *buf, size_t len, int from) { return -1; }

#endif
