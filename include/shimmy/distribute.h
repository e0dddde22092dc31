/* distribute.h: running the studies across the processes of an MPI job.
 *
 * When the library is built with MPI (CMake found it; shm_mpi_available()
 * returns 1) and the program is started by mpirun, shm_mpi_init joins the
 * job. The studies that distribute their points then spread them over the
 * ranks: the batch's gears (shimmy/study_batch.h), the limit-cycle map's
 * points or warm chains (study_cycles.h), the eigenvalue sweep's points
 * (study_eig.h), the describing-function grid's points (study_df.h) and the
 * boundary study's family values (study_boundary.h). Rank 0 hands out
 * chunks on request from one extra thread (dynamic load balancing, guided:
 * large chunks first, single points at the end; points cost very different
 * amounts near a Hopf curve) and works on points on its other threads;
 * every rank runs its chunk on its own OpenMP threads; the results come
 * back to rank 0, which alone holds the complete result (the other ranks'
 * results hold only their own points). The numbers do not depend on the
 * number of ranks or threads.
 *
 *   int main(int argc, char **argv) {          // mpirun -n 4 ./map
 *     shm_mpi_init(&argc, &argv);              // on every rank
 *     ... the same study calls, with the same options, on every rank ...
 *     if (shm_mpi_rank() == 0) ... use or write the result ...
 *     shm_mpi_finalize();
 *   }
 *
 * A study called inside another's point (a batch gear's cycles) runs on the
 * threads of its own process. From Python: shimmy.mpi_init(),
 * shimmy.mpi_rank(), shimmy.mpi_finalize().
 *
 * Without MPI, or not under mpirun, these calls do nothing: one rank (0) of
 * one process, and the studies run threaded as usual.
 *
 * Thread safety: call shm_mpi_init and shm_mpi_finalize from the main
 * thread, once each, before and after every study. */
#ifndef SHIMMY_DISTRIBUTE_H
#define SHIMMY_DISTRIBUTE_H

#ifdef __cplusplus
extern "C" {
#endif

/* 1 if the library was built with MPI. */
int shm_mpi_available(void);

/* Join the MPI job if the process was started by mpirun (its environment
 * says so); otherwise nothing. argc, argv as main's (may be NULL). Returns
 * the number of ranks (1 when not under MPI). */
int shm_mpi_init(int *argc, char ***argv);

/* This process's rank (0 when not under MPI) and the number of ranks (1). */
int shm_mpi_rank(void);
int shm_mpi_size(void);

/* Rank 0's *v to every rank (nothing when not under MPI). */
void shm_mpi_bcast_size(size_t *v);

/* Leave the job (after shm_mpi_init joined one); NULL-safe to call always. */
void shm_mpi_finalize(void);

#ifdef __cplusplus
}
#endif
#endif
