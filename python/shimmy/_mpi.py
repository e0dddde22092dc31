"""_mpi.py: the studies across the ranks of an MPI job (shimmy/distribute.h).

    # mpirun -n 4 python3 map.py
    import shimmy
    shimmy.mpi_init()                      # joins the job; outside mpirun: nothing
    lc = shimmy.limit_cycles(gear, sweep=["V=20:80:61", "k=-30:-5:26"])  # on every rank
    if shimmy.mpi_rank() == 0:
        ...                                # lc is complete on rank 0 only
    shimmy.mpi_finalize()

Every rank must make the same study calls with the same arguments, in the
same order; the numbers are those of one process. On the other ranks a
result holds only the points that rank computed (the rest zero). The package
needs no MPI module of its own: the library joins the job started by mpirun
(Open MPI, MPICH or Slurm's PMI), when it was built with MPI."""
from ._lib import ffi, lib


def mpi_available():
    """True if the library was built with MPI."""
    return bool(lib.shm_mpi_available())


def mpi_init():
    """Join the MPI job if this process was started by mpirun; return the
    number of ranks (1 outside mpirun or without MPI). Call once, before
    the studies."""
    return int(lib.shm_mpi_init(ffi.NULL, ffi.NULL))


def mpi_rank():
    """This process's rank (0 outside an MPI job)."""
    return int(lib.shm_mpi_rank())


def mpi_size():
    """The number of ranks (1 outside an MPI job)."""
    return int(lib.shm_mpi_size())


def mpi_finalize():
    """Leave the MPI job (once, after the last study); harmless otherwise."""
    lib.shm_mpi_finalize()
