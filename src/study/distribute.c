/* distribute.c: independent items on OpenMP threads, or across MPI ranks
 * with dynamic load balancing (distribute.h, shimmy/distribute.h).
 *
 * The MPI protocol (built with SHIMMY_HAVE_MPI, more than one rank):
 *   worker -> 0, tag REQ: [start, count] (two uint64) and count slots, the
 *     results of its last chunk (count 0 on the first request);
 *   0 -> worker, tag WORK: [start, count], the next chunk; count 0: stop.
 * On rank 0, OpenMP thread 0 serves the requests (polling, with a short
 * sleep so that it leaves the core to the computing threads) while its
 * other threads take single items from the same counter; with one thread,
 * thread 0 computes an item between polls. Items finish in any order; the
 * done callback sees them in index order. The results are the slots'
 * bytes, so every rank must run the same binary (as mpirun does). */
#include "distribute.h"

#include <omp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "shimmy/distribute.h"

#ifdef SHIMMY_HAVE_MPI
#include <mpi.h>
#endif

static int g_joined = 0; /* shm_mpi_init joined a job */

int shm_mpi_available(void) {
#ifdef SHIMMY_HAVE_MPI
  return 1;
#else
  return 0;
#endif
}

int shm_mpi_init(int *argc, char ***argv) {
#ifdef SHIMMY_HAVE_MPI
  /* Open MPI, MPICH and Slurm's PMI set these in the processes they start. */
  if (!g_joined && (getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") ||
                    getenv("PMIX_RANK"))) {
    int provided = 0;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) == MPI_SUCCESS)
      g_joined = 1;
  }
#else
  (void)argc;
  (void)argv;
#endif
  return shm_mpi_size();
}

int shm_mpi_rank(void) {
  int r = 0;
#ifdef SHIMMY_HAVE_MPI
  if (g_joined)
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
#endif
  return r;
}

int shm_mpi_size(void) {
  int s = 1;
#ifdef SHIMMY_HAVE_MPI
  if (g_joined)
    MPI_Comm_size(MPI_COMM_WORLD, &s);
#endif
  return s;
}

void shm_mpi_bcast_size(size_t *v) {
#ifdef SHIMMY_HAVE_MPI
  if (g_joined) {
    uint64_t x = (uint64_t)*v;
    MPI_Bcast(&x, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    *v = (size_t)x;
  }
#else
  (void)v;
#endif
}

void shm_mpi_finalize(void) {
#ifdef SHIMMY_HAVE_MPI
  if (g_joined)
    MPI_Finalize();
#endif
  g_joined = 0;
}

static void *slot_of(const shm_dist_job *job, size_t i) {
  return (unsigned char *)job->base + i * job->slot_size;
}

static void mark_ready(unsigned char *ready, size_t i) {
#pragma omp atomic write seq_cst
  ready[i] = 1;
}

static int is_ready(const unsigned char *ready, size_t i) {
  unsigned char r;
#pragma omp atomic read seq_cst
  r = ready[i];
  return r;
}

static void cancel(shm_progress *pr) {
#pragma omp atomic write
  pr->cancelled = 1;
}

/* The done callback for every item ready in order from *next_emit on. */
static void emit(const shm_dist_job *job, const unsigned char *ready, size_t *next_emit,
                 shm_progress *pr) {
  while (*next_emit < job->n && is_ready(ready, *next_emit) && !shm_progress_cancelled(pr)) {
    if (job->done && job->done(job->user, *next_emit) != 0)
      cancel(pr);
    ++*next_emit;
  }
}

static void run_item(const shm_dist_job *job, unsigned char *ready, size_t i, shm_progress *pr) {
  job->work(job->user, i, slot_of(job, i));
  mark_ready(ready, i);
  shm_progress_step(pr, 1);
}

static void run_local(const shm_dist_job *job, unsigned char *ready, shm_progress *pr) {
  size_t next_emit = job->first;
#pragma omp parallel for schedule(dynamic, 1) num_threads(shm_progress_threads(pr))
  for (size_t i = job->first; i < job->n; i++) {
    if (shm_progress_cancelled(pr))
      continue;
    run_item(job, ready, i, pr);
    if (omp_get_thread_num() == 0)
      emit(job, ready, &next_emit, pr);
  }
  emit(job, ready, &next_emit, pr);
}

#ifdef SHIMMY_HAVE_MPI
enum { TAG_REQ = 7301, TAG_WORK = 7302 };

static void pause_briefly(void) {
  const struct timespec ts = {0, 200000}; /* 0.2 ms */
  nanosleep(&ts, NULL);
}

/* Rank 0: serve the other ranks' requests and compute items itself. */
static void run_root(const shm_dist_job *job, unsigned char *ready, shm_progress *pr,
                     int size) {
  size_t next = job->first, next_emit = job->first;
  int active = size - 1;
  const int threads = shm_progress_threads(pr);
#pragma omp parallel num_threads(threads)
  {
    if (omp_get_thread_num() == 0) {
      unsigned char *buf = NULL;
      size_t cap = 0;
      for (;;) {
        size_t handed;
#pragma omp atomic read
        handed = next;
        if (active == 0 && (handed >= job->n || shm_progress_cancelled(pr)))
          break;
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_REQ, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
          int bytes = 0;
          MPI_Get_count(&st, MPI_BYTE, &bytes);
          if ((size_t)bytes > cap) {
            unsigned char *nb = realloc(buf, (size_t)bytes);
            if (!nb)
              abort(); /* no way to go on with the job: the ranks wait for the answer */
            buf = nb;
            cap = (size_t)bytes;
          }
          MPI_Recv(buf, bytes, MPI_BYTE, st.MPI_SOURCE, TAG_REQ, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE);
          uint64_t head[2];
          memcpy(head, buf, sizeof head);
          for (uint64_t k = 0; k < head[1]; k++) {
            memcpy(slot_of(job, (size_t)(head[0] + k)),
                   buf + sizeof head + k * job->slot_size, job->slot_size);
            mark_ready(ready, (size_t)(head[0] + k));
          }
          if (head[1])
            shm_progress_step(pr, (size_t)head[1]);
          uint64_t work[2] = {0, 0};
          if (!shm_progress_cancelled(pr)) {
            size_t start;
#pragma omp atomic capture
            { start = next; next += job->chunk; }
            if (start < job->n) {
              work[0] = start;
              work[1] = job->n - start < job->chunk ? job->n - start : job->chunk;
            }
          }
          MPI_Send(work, 2, MPI_UINT64_T, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD);
          if (work[1] == 0)
            active--;
        } else if (threads == 1 && handed < job->n && !shm_progress_cancelled(pr)) {
          size_t i;
#pragma omp atomic capture
          i = next++;
          if (i < job->n)
            run_item(job, ready, i, pr);
        } else {
          pause_briefly();
        }
        emit(job, ready, &next_emit, pr);
      }
      free(buf);
    } else {
      for (;;) {
        size_t i;
#pragma omp atomic capture
        i = next++;
        if (i >= job->n || shm_progress_cancelled(pr))
          break;
        run_item(job, ready, i, pr);
      }
    }
  }
  emit(job, ready, &next_emit, pr);
}

/* Another rank: ask for chunks, run them, send the slots back. */
static void run_worker(const shm_dist_job *job, unsigned char *ready, shm_progress *pr) {
  uint64_t head[2] = {0, 0};
  unsigned char *buf = malloc(sizeof head);
  if (!buf)
    abort();
  memcpy(buf, head, sizeof head);
  size_t len = sizeof head;
  for (;;) {
    MPI_Send(buf, (int)len, MPI_BYTE, 0, TAG_REQ, MPI_COMM_WORLD);
    uint64_t work[2];
    MPI_Recv(work, 2, MPI_UINT64_T, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (work[1] == 0)
      break;
    const size_t start = (size_t)work[0], count = (size_t)work[1];
#pragma omp parallel for schedule(dynamic, 1) num_threads(shm_progress_threads(pr))
    for (size_t k = 0; k < count; k++)
      run_item(job, ready, start + k, pr);
    len = sizeof head + count * job->slot_size;
    unsigned char *nb = realloc(buf, len);
    if (!nb)
      abort();
    buf = nb;
    head[0] = work[0];
    head[1] = work[1];
    memcpy(buf, head, sizeof head);
    memcpy(buf + sizeof head, slot_of(job, start), count * job->slot_size);
  }
  free(buf);
}
#endif

shm_status shm_distribute(const shm_dist_job *job, shm_progress *pr, shm_error *err) {
  unsigned char *ready = calloc(job->n ? job->n : 1, 1);
  if (!ready)
    return shm_error_set(err, SHM_ENOMEM, "out of memory (%zu items)", job->n);
#ifdef SHIMMY_HAVE_MPI
  const int size = shm_mpi_size();
  if (size > 1 && shm_mpi_rank() == 0)
    run_root(job, ready, pr, size);
  else if (size > 1)
    run_worker(job, ready, pr);
  else
    run_local(job, ready, pr);
#else
  run_local(job, ready, pr);
#endif
  free(ready);
  return shm_progress_end(pr, err);
}
