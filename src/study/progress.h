/* progress.h: the studies' shared progress counter and cancellation flag
 * (shimmy/study.h: the callback runs on the calling thread only, which under
 * OpenMP is the team's master thread, thread 0).
 *
 *   shm_progress pr;
 *   shm_progress_begin(&pr, &opt->control, n_points);
 *   #pragma omp parallel for num_threads(shm_progress_threads(&pr))
 *   for (k ...) {
 *     if (shm_progress_cancelled(&pr)) continue;
 *     ... point k ...
 *     shm_progress_step(&pr, 1);
 *   }
 *   if (shm_progress_end(&pr, err) != SHM_OK) ... free, return SHM_ECANCELED
 */
#ifndef SHIMMY_STUDY_PROGRESS_H
#define SHIMMY_STUDY_PROGRESS_H

#include <stddef.h>

#include "shimmy/status.h"
#include "shimmy/study.h"

typedef struct {
  shm_study_control control;
  size_t total;
  size_t done;   /* updated atomically */
  int cancelled; /* set once, read atomically */
} shm_progress;

void shm_progress_begin(shm_progress *pr, const shm_study_control *control, size_t total);
/* The thread count to pass to num_threads(): control.threads, or OpenMP's
 * default when 0. */
int shm_progress_threads(const shm_progress *pr);
/* Count n more points done; on the master thread, call the callback. */
void shm_progress_step(shm_progress *pr, size_t n);
int shm_progress_cancelled(const shm_progress *pr);
/* A final callback with done == total (unless cancelled; its return value
 * is then ignored: the work is done); SHM_ECANCELED with
 * the message "cancelled after D of T points" if the study was cancelled. */
shm_status shm_progress_end(shm_progress *pr, shm_error *err);

#endif
