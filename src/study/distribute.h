/* distribute.h (private): run n independent items on the OpenMP threads of
 * this process, or across the ranks of an MPI job (shimmy/distribute.h),
 * through one interface, so that every study is written once for both.
 *
 * An item is whatever a study computes independently: a gear, a grid
 * point, a row of a map, a family value. work(user, i, slot) computes item
 * i and stores its result where the study keeps it: either in a fixed-size
 * slot (slot_size bytes at base + i * slot_size, plain data, no pointers;
 * the slot's bytes travel as they are), or, with base NULL (slot NULL), in
 * the study's own result, with pack and unpack to carry it between ranks:
 * pack(user, i, buf) appends item i's result to buf (shm_dist_put) on the
 * rank that computed it; unpack(user, i, in) reads the same bytes back
 * (shm_dist_get) into rank 0's result. On the calling thread of rank 0,
 * done(user, i) is called for every item in index order as soon as it and
 * every item before it are complete (for streaming output); a non-zero
 * return cancels, like the progress callback. Items below `first` are not
 * run (a resumed study). Each item counts `weight` steps of progress (0:
 * 1), e.g. the points of a row.
 *
 * Without MPI (or one rank): an OpenMP loop, dynamic schedule, one item at
 * a time, or, with `even` (items that cost alike), equal shares in order.
 * With ranks: rank 0 hands out chunks on request (guided: a quarter of the
 * remaining items' share per rank, at least `chunk` items) from one thread
 * and computes single items on its others; the other ranks run each chunk
 * on their OpenMP threads and send the packed results back with their next
 * request. On ranks other than 0 the results of items they did
 * not run are left as they were, and done is never called. A job started
 * while another runs (a study inside an item, e.g. a batch gear's cycles)
 * runs on the threads of its process only.
 *
 * Returns SHM_OK, or SHM_ECANCELED (through shm_progress_end) when a
 * callback cancelled; the other ranks then stop at their next request. */
#ifndef SHIMMY_STUDY_DISTRIBUTE_H
#define SHIMMY_STUDY_DISTRIBUTE_H

#include <stddef.h>

#include "progress.h"

/* A growing byte buffer (pack); failed is set if memory ran out. */
typedef struct {
  unsigned char *data;
  size_t len, cap;
  int failed;
} shm_dist_buf;

/* Bytes being read back (unpack); reading past the end gives zeros. */
typedef struct {
  const unsigned char *p;
  size_t left;
} shm_dist_reader;

void shm_dist_put(shm_dist_buf *b, const void *bytes, size_t n);
void shm_dist_get(shm_dist_reader *in, void *bytes, size_t n);
/* A string (NULL: none) as its length and bytes; read back into malloc'd
 * memory (NULL for none or when memory runs out). */
void shm_dist_put_str(shm_dist_buf *b, const char *s);
char *shm_dist_get_str(shm_dist_reader *in);

typedef void (*shm_dist_work_fn)(void *user, size_t item, void *slot);
typedef int (*shm_dist_done_fn)(void *user, size_t item);
typedef void (*shm_dist_pack_fn)(void *user, size_t item, shm_dist_buf *out);
typedef void (*shm_dist_unpack_fn)(void *user, size_t item, shm_dist_reader *in);

typedef struct {
  size_t n, first;  /* items first ... n-1 run */
  size_t chunk;     /* items per MPI request, >= 1 */
  void *base;       /* n slots, or NULL: pack and unpack */
  size_t slot_size;
  shm_dist_work_fn work;
  shm_dist_done_fn done; /* NULL: none */
  void *user;
  shm_dist_pack_fn pack;     /* with base NULL */
  shm_dist_unpack_fn unpack;
  size_t weight;             /* progress steps per item; 0: 1 */
  int even;                  /* 1: the items cost alike (threads: static shares) */
} shm_dist_job;

shm_status shm_distribute(const shm_dist_job *job, shm_progress *pr, shm_error *err);

#endif
