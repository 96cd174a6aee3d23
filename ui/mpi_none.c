/* mpi_none.c: the sweep's MPI calls in a build without MPI. */
#include "mpi.h"

#include <stdlib.h>

/* mpirun (Open MPI, MPICH, Slurm's PMI) marks the processes it starts. */
bool rwy_mpi_launched(void)
{
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") ||
           getenv("PMIX_RANK");
}

bool rwy_mpi_available(void)
{
    return false;
}

int rwy_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
    return -1;
}

void rwy_mpi_finalize(void)
{
}

void rwy_mpi_abort(int code)
{
    exit(code);
}

int rwy_mpi_bcast_u64(uint64_t *v, size_t n)
{
    return -1;
}

int rwy_mpi_send(const void *buf, size_t len, int to)
{
    return -1;
}

int rwy_mpi_recv(void *buf, size_t len, int from)
{
    return -1;
}
