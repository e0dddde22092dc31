/* distribute.c: independent items on OpenMP threads, or across MPI ranks
 * with dynamic load balancing (distribute.h, shimmy/distribute.h).
 *
 * The MPI protocol (built with SHIMMY_HAVE_MPI, more than one rank):
 *   worker -> 0, tag REQ: [start, count] (two uint64), then for each of the
 *     count items of its last chunk its result as [length (uint64), bytes]
 *     (the slot, or what pack wrote); count 0 on the first request;
 *   0 -> worker, tag WORK: [start, count], the next chunk (guided: see
 *     chunk_size); count 0: stop.
 * On rank 0, OpenMP thread 0 serves the requests (polling, with a short
 * sleep so that it leaves the core to the computing threads) while the
 * `threads` others take single items from the same counter: an extra
 * thread, so that a request is answered within a poll, not after an item
 * (which would leave the asking rank idle for up to an item's time). Every rank leaves a job through
 * a barrier, so that the messages of two jobs never mix. Items finish in
 * any order; the
 * done callback sees them in index order. The results are bytes as the
 * computing rank holds them, so every rank must run the same binary (as
 * mpirun does). */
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
/* A job is being spread over the ranks: a study inside one of its items
 * (the cycles of a batch gear) runs on this process's threads. */
static int g_spreading = 0;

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

void shm_dist_put(shm_dist_buf *b, const void *bytes, size_t n) {
  if (b->failed)
    return;
  if (b->len + n > b->cap) {
    const size_t cap = 2 * (b->len + n) + 256;
    unsigned char *d = realloc(b->data, cap);
    if (!d) {
      b->failed = 1;
      return;
    }
    b->data = d;
    b->cap = cap;
  }
  if (n)
    memcpy(b->data + b->len, bytes, n);
  b->len += n;
}

void shm_dist_get(shm_dist_reader *in, void *bytes, size_t n) {
  const size_t k = n < in->left ? n : in->left;
  if (k)
    memcpy(bytes, in->p, k);
  if (k < n)
    memset((unsigned char *)bytes + k, 0, n - k);
  in->p += k;
  in->left -= k;
}

void shm_dist_put_str(shm_dist_buf *b, const char *s) {
  const uint64_t n = s ? (uint64_t)strlen(s) + 1 : 0;
  shm_dist_put(b, &n, sizeof n);
  if (s)
    shm_dist_put(b, s, (size_t)n);
}

char *shm_dist_get_str(shm_dist_reader *in) {
  uint64_t n = 0;
  shm_dist_get(in, &n, sizeof n);
  if (n == 0 || n > in->left)
    return NULL;
  char *s = malloc((size_t)n);
  if (s) {
    memcpy(s, in->p, (size_t)n);
    s[n - 1] = '\0';
  }
  in->p += n;
  in->left -= (size_t)n;
  return s;
}

static void *slot_of(const shm_dist_job *job, size_t i) {
  return job->base ? (unsigned char *)job->base + i * job->slot_size : NULL;
}

static size_t weight_of(const shm_dist_job *job) { return job->weight ? job->weight : 1; }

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
  shm_progress_step(pr, weight_of(job));
}

static void run_local_item(const shm_dist_job *job, unsigned char *ready, size_t i,
                           size_t *next_emit, shm_progress *pr) {
  if (shm_progress_cancelled(pr))
    return;
  run_item(job, ready, i, pr);
  if (omp_get_thread_num() == 0)
    emit(job, ready, next_emit, pr);
}

static void run_local(const shm_dist_job *job, unsigned char *ready, shm_progress *pr) {
  size_t next_emit = job->first;
  const int threads = shm_progress_threads(pr);
  if (job->even) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (size_t i = job->first; i < job->n; i++)
      run_local_item(job, ready, i, &next_emit, pr);
  } else {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (size_t i = job->first; i < job->n; i++)
      run_local_item(job, ready, i, &next_emit, pr);
  }
  emit(job, ready, &next_emit, pr);
}

#ifdef SHIMMY_HAVE_MPI
enum { TAG_REQ = 7301, TAG_WORK = 7302 };

static void pause_briefly(void) {
  const struct timespec ts = {0, 1000000}; /* 1 ms: with guided chunks requests are few */
  nanosleep(&ts, NULL);
}

/* Guided self-scheduling (Polychronopoulos and Kuck, IEEE Trans. Computers
 * C-36, 1987): a request gets a quarter of the remaining items' fair share
 * per rank, at least job->chunk: few messages while much is left, small
 * chunks at the end, where they even out the ranks' finishing times. */
static size_t chunk_size(const shm_dist_job *job, size_t handed, int size) {
  const size_t left = handed < job->n ? job->n - handed : 0;
  const size_t share = left / (4 * (size_t)size);
  return share > job->chunk ? share : job->chunk;
}

/* Rank 0: serve the other ranks' requests and compute items itself. */
static void run_root(const shm_dist_job *job, unsigned char *ready, shm_progress *pr,
                     int size) {
  size_t next = job->first, next_emit = job->first;
  int active = size - 1;
  const int threads = shm_progress_threads(pr) + 1; /* the server and the computing ones */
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
          shm_dist_reader in = {buf, (size_t)bytes};
          shm_dist_get(&in, head, sizeof head);
          for (uint64_t k = 0; k < head[1]; k++) {
            const size_t i = (size_t)(head[0] + k);
            uint64_t len = 0;
            shm_dist_get(&in, &len, sizeof len);
            const size_t take = len < in.left ? (size_t)len : in.left;
            shm_dist_reader item = {in.p, take};
            if (job->base)
              shm_dist_get(&item, slot_of(job, i), job->slot_size);
            else
              job->unpack(job->user, i, &item);
            in.p += take;
            in.left -= take;
            mark_ready(ready, i);
          }
          if (head[1])
            shm_progress_step(pr, (size_t)head[1] * weight_of(job));
          uint64_t work[2] = {0, 0};
          if (!shm_progress_cancelled(pr)) {
            const size_t want = chunk_size(job, handed, size);
            size_t start;
#pragma omp atomic capture
            { start = next; next += want; }
            if (start < job->n) {
              work[0] = start;
              work[1] = job->n - start < want ? job->n - start : want;
            }
          }
          MPI_Send(work, 2, MPI_UINT64_T, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD);
          if (work[1] == 0)
            active--;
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

/* Another rank: ask for chunks, run them, send the results back. */
static void run_worker(const shm_dist_job *job, unsigned char *ready, shm_progress *pr) {
  uint64_t head[2] = {0, 0};
  shm_dist_buf buf = {NULL, 0, 0, 0};
  shm_dist_put(&buf, head, sizeof head);
  for (;;) {
    if (buf.failed)
      abort(); /* no way to go on with the job: rank 0 waits for the results */
    MPI_Send(buf.data, (int)buf.len, MPI_BYTE, 0, TAG_REQ, MPI_COMM_WORLD);
    uint64_t work[2];
    MPI_Recv(work, 2, MPI_UINT64_T, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (work[1] == 0)
      break;
    const size_t start = (size_t)work[0], count = (size_t)work[1];
#pragma omp parallel for schedule(dynamic, 1) num_threads(shm_progress_threads(pr))
    for (size_t k = 0; k < count; k++)
      run_item(job, ready, start + k, pr);
    buf.len = 0;
    shm_dist_put(&buf, work, sizeof work);
    for (size_t k = 0; k < count; k++) {
      const size_t at = buf.len;
      uint64_t len = 0;
      shm_dist_put(&buf, &len, sizeof len);
      if (job->base)
        shm_dist_put(&buf, slot_of(job, start + k), job->slot_size);
      else
        job->pack(job->user, start + k, &buf);
      if (!buf.failed) {
        len = (uint64_t)(buf.len - at - sizeof len);
        memcpy(buf.data + at, &len, sizeof len);
      }
    }
  }
  free(buf.data);
}
#endif

shm_status shm_distribute(const shm_dist_job *job, shm_progress *pr, shm_error *err) {
  unsigned char *ready = calloc(job->n ? job->n : 1, 1);
  if (!ready)
    return shm_error_set(err, SHM_ENOMEM, "out of memory (%zu items)", job->n);
#ifdef SHIMMY_HAVE_MPI
  const int size = shm_mpi_size();
  int nested;
#pragma omp atomic capture
  nested = g_spreading++;
  if (size > 1 && !nested && shm_mpi_rank() == 0)
    run_root(job, ready, pr, size);
  else if (size > 1 && !nested)
    run_worker(job, ready, pr);
  else
    run_local(job, ready, pr);
  /* No rank's first request of the next job may reach rank 0 while it
   * still serves this one. */
  if (size > 1 && !nested)
    MPI_Barrier(MPI_COMM_WORLD);
#pragma omp atomic
  g_spreading--;
#else
  run_local(job, ready, pr);
#endif
  free(ready);
  return shm_progress_end(pr, err);
}
