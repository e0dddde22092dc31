/* test_distribute.c: the distribution layer of the studies (src/study/
 * distribute.h) on the threads of one process and across MPI ranks.
 *
 * Each item i computes values known in closed form (i^2 + 1, and a string
 * of i mod 7 + 1 letters 'a' + i mod 26), so that rank 0's results can be
 * checked item by item whoever computed them. Checked: every item's result
 * arrives, in the fixed-slot and the pack/unpack forms; done sees the
 * items in index order, each once, and only from `first` on; a job inside
 * an item (a nested study) runs on its own process and gives its closed
 * form; the byte buffer reads back what was written and zeros past its
 * end; cancellation from done.
 *
 * Under MPI the test runs itself as `mpirun -n 3 test_distribute --mpi`
 * (when the library is built with MPI and mpirun is on PATH; as root with
 * OMPI_ALLOW_RUN_AS_ROOT set, which is harmless otherwise), and there also
 * checks that items were computed on more than one rank: each item takes
 * 4 ms of sleep, so the workers, which ask for work at once, get some. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "shimmy/shimmy.h"
#include "study/distribute.h"

#define N_ITEMS 40

typedef struct {
  double value;
  int rank;
  int nested_ok;
} slot;

typedef struct {
  slot s[N_ITEMS];
  char *text[N_ITEMS];
  size_t order[N_ITEMS], n_done;
  int sleep_us, nested, cancel_at;
} state;

static double closed_value(size_t i) { return (double)(i * i) + 1.0; }

static void closed_text(size_t i, char *buf) {
  const size_t n = i % 7 + 1;
  for (size_t k = 0; k < n; k++)
    buf[k] = (char)('a' + i % 26);
  buf[n] = '\0';
}

/* The nested job: items j = 0..9 into an array, summed: sum (j + i) = 45 + 10 i. */
typedef struct {
  double v[10];
  size_t base;
} inner;

static void inner_work(void *user, size_t j, void *s) {
  (void)s;
  inner *in = user;
  in->v[j] = (double)(j + in->base);
}

static void work(void *user, size_t i, void *slot_ptr) {
  state *st = user;
  slot *sl = slot_ptr ? slot_ptr : &st->s[i];
  if (st->sleep_us) {
    const struct timespec ts = {0, (long)st->sleep_us * 1000};
    nanosleep(&ts, NULL);
  }
  sl->value = closed_value(i);
  sl->rank = shm_mpi_rank();
  sl->nested_ok = 1;
  if (st->nested) {
    inner in = {{0}, i};
    shm_study_control c = shm_study_control_default();
    c.threads = 1;
    shm_progress pr;
    shm_progress_begin(&pr, &c, 10);
    const shm_dist_job job = {.n = 10, .chunk = 1, .work = inner_work, .user = &in,
                              .pack = NULL, .unpack = NULL};
    /* base NULL and no pack: fine on one process, which is what a nested job is */
    double sum = 0;
    if (shm_distribute(&job, &pr, NULL) == SHM_OK)
      for (size_t j = 0; j < 10; j++)
        sum += in.v[j];
    sl->nested_ok = sum == 45.0 + 10.0 * (double)i;
  }
  if (!slot_ptr) {
    char buf[16];
    closed_text(i, buf);
    st->text[i] = strdup(buf);
  }
}

static int done(void *user, size_t i) {
  state *st = user;
  st->order[st->n_done++] = i;
  return st->cancel_at >= 0 && (size_t)st->cancel_at == i;
}

static void pack(void *user, size_t i, shm_dist_buf *b) {
  const state *st = user;
  shm_dist_put(b, &st->s[i], sizeof st->s[i]);
  shm_dist_put_str(b, st->text[i]);
}

static void unpack(void *user, size_t i, shm_dist_reader *in) {
  state *st = user;
  shm_dist_get(in, &st->s[i], sizeof st->s[i]);
  free(st->text[i]);
  st->text[i] = shm_dist_get_str(in);
}

/* One job; on rank 0 every result from `first` on checked. Returns the
 * number of ranks that computed items (rank 0 only). */
static int run(int slots, size_t first, int threads, int sleep_us, int nested, int cancel_at) {
  state *st = calloc(1, sizeof *st);
  slot *base = slots ? calloc(N_ITEMS, sizeof *base) : NULL;
  st->sleep_us = sleep_us;
  st->nested = nested;
  st->cancel_at = cancel_at;
  shm_study_control c = shm_study_control_default();
  c.threads = threads;
  shm_progress pr;
  shm_progress_begin(&pr, &c, N_ITEMS - first);
  const shm_dist_job job = {.n = N_ITEMS, .first = first, .chunk = 2, .base = base,
                            .slot_size = sizeof(slot), .work = work, .done = done, .user = st,
                            .pack = slots ? NULL : pack, .unpack = slots ? NULL : unpack};
  shm_error err;
  const shm_status s = shm_distribute(&job, &pr, &err);
  int ranks_seen = 0;
  if (shm_mpi_rank() == 0) {
    if (cancel_at >= 0) {
      CHECK_STATUS(s, SHM_ECANCELED);
      CHECK(st->n_done == (size_t)cancel_at + 1 - first);
    } else {
      CHECK_STATUS(s, SHM_OK);
      CHECK(st->n_done == N_ITEMS - first);
    }
    int saw[64] = {0};
    for (size_t k = 0; k < st->n_done; k++) {
      const size_t i = first + k;
      CHECK(st->order[k] == i);
      const slot *sl = slots ? &base[i] : &st->s[i];
      CHECK(sl->value == closed_value(i));
      CHECK(sl->nested_ok);
      if (sl->rank >= 0 && sl->rank < 64)
        saw[sl->rank] = 1;
      if (!slots) {
        char want[16];
        closed_text(i, want);
        CHECK(st->text[i] && strcmp(st->text[i], want) == 0);
      }
    }
    for (size_t i = 0; i < first; i++)
      CHECK(slots ? base[i].value == 0.0 : st->s[i].value == 0.0);
    for (int r = 0; r < 64; r++)
      ranks_seen += saw[r];
  }
  for (size_t i = 0; i < N_ITEMS; i++)
    free(st->text[i]);
  free(st);
  free(base);
  return ranks_seen;
}

static void buffers(void) {
  shm_dist_buf b = {NULL, 0, 0, 0};
  const double x = 2.5;
  shm_dist_put(&b, &x, sizeof x);
  shm_dist_put_str(&b, "hello");
  shm_dist_put_str(&b, NULL);
  for (int k = 0; k < 1000; k++) /* growth */
    shm_dist_put(&b, &k, sizeof k);
  CHECK(!b.failed && b.len == sizeof x + 8 + 6 + 8 + 1000 * sizeof(int));
  shm_dist_reader in = {b.data, b.len};
  double y = 0;
  shm_dist_get(&in, &y, sizeof y);
  CHECK(y == 2.5);
  char *s = shm_dist_get_str(&in);
  CHECK(s && strcmp(s, "hello") == 0);
  free(s);
  CHECK(shm_dist_get_str(&in) == NULL);
  int k999 = -1;
  for (int k = 0; k < 1000; k++)
    shm_dist_get(&in, &k999, sizeof k999);
  CHECK(k999 == 999 && in.left == 0);
  int past = 7;
  shm_dist_get(&in, &past, sizeof past);
  CHECK(past == 0); /* past the end: zeros */
  free(b.data);
}

/* This program again under mpirun -n 3; 0 if it passed there. In the
 * sanitizer build the ranks run without leak checks: Open MPI's own
 * allocations (MPI_Init, its dlopen'ed components) are never freed, and
 * the ones from components already closed cannot be told apart by name. */
static int run_under_mpirun(const char *self) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd,
           "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
           "OMPI_MCA_rmaps_base_oversubscribe=1 ASAN_OPTIONS=detect_leaks=0 "
           "mpirun --oversubscribe -n 3 '%s' --mpi",
           self);
  return system(cmd);
}

int main(int argc, char **argv) {
  if (argc > 1 && strcmp(argv[1], "--mpi") == 0) {
    const int size = shm_mpi_init(&argc, &argv);
    if (shm_mpi_rank() == 0) {
      CHECK(size == 3);
      printf("under mpirun: %d ranks\n", size);
    }
    for (int slots = 0; slots < 2; slots++) {
      const int seen = run(slots, 0, 1, 4000, 0, -1);
      if (shm_mpi_rank() == 0) {
        printf("  %s: items computed on %d ranks\n", slots ? "slots" : "pack/unpack", seen);
        CHECK(seen >= 2);
      }
      run(slots, 13, 2, 1000, 1, -1);
      run(slots, 0, 1, 1000, 0, 17);
    }
    const int rank = shm_mpi_rank();
    shm_mpi_finalize();
    return rank == 0 ? check_summary("test_distribute --mpi") : 0;
  }
  buffers();
  for (int slots = 0; slots < 2; slots++)
    for (int threads = 1; threads <= 2; threads++) {
      run(slots, 0, threads, 0, 0, -1);
      run(slots, 13, threads, 0, 1, -1);
      run(slots, 0, threads, 0, 0, 17);
    }
  if (shm_mpi_available() && system("command -v mpirun >/dev/null 2>&1") == 0)
    CHECK(run_under_mpirun(argv[0]) == 0);
  else
    printf("note: no MPI build or no mpirun: the test across ranks is skipped\n");
  return check_summary("test_distribute");
}
