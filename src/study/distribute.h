/* distribute.h (private): run n independent items on the OpenMP threads of
 * this process, or across the ranks of an MPI job (shimmy/distribute.h),
 * through one interface, so that a study is written once for both.
 *
 * Each item i fills a fixed-size slot, slot_size bytes at base + i *
 * slot_size, by work(user, i, slot): plain data, no pointers (under MPI the
 * slot's bytes are sent to rank 0 as they are). On the calling thread of
 * rank 0, done(user, i) is called for every item in index order as soon as
 * it and every item before it are complete (for streaming output); a
 * non-zero return cancels, like the progress callback. Items below `first`
 * are not run (a resumed study).
 *
 * Without MPI (or one rank): an OpenMP loop, dynamic schedule, one item at
 * a time. With ranks: rank 0 hands out chunks of `chunk` items on request
 * and, between requests, computes single items itself; the other ranks run
 * each chunk on their OpenMP threads and send the slots back with their
 * next request. On ranks other than 0 the slots of items they did not run
 * are left as they were, and done is never called.
 *
 * Returns SHM_OK, or SHM_ECANCELED (through shm_progress_end) when a
 * callback cancelled; the other ranks then stop at their next request. */
#ifndef SHIMMY_STUDY_DISTRIBUTE_H
#define SHIMMY_STUDY_DISTRIBUTE_H

#include <stddef.h>

#include "progress.h"

typedef void (*shm_dist_work_fn)(void *user, size_t item, void *slot);
typedef int (*shm_dist_done_fn)(void *user, size_t item);

typedef struct {
  size_t n, first;  /* items first ... n-1 run */
  size_t chunk;     /* items per MPI request, >= 1 */
  void *base;       /* n slots */
  size_t slot_size;
  shm_dist_work_fn work;
  shm_dist_done_fn done; /* NULL: none */
  void *user;
} shm_dist_job;

shm_status shm_distribute(const shm_dist_job *job, shm_progress *pr, shm_error *err);

#endif
