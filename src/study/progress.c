/* progress.c: progress counting and cancellation for the studies (progress.h). */
#include "progress.h"

#include <omp.h>

shm_study_control shm_study_control_default(void) {
  shm_study_control c = {0, NULL, NULL};
  return c;
}

void shm_progress_begin(shm_progress *pr, const shm_study_control *control, size_t total) {
  pr->control = control ? *control : shm_study_control_default();
  pr->total = total;
  pr->done = 0;
  pr->cancelled = 0;
}

int shm_progress_threads(const shm_progress *pr) {
  return pr->control.threads > 0 ? pr->control.threads : omp_get_max_threads();
}

void shm_progress_step(shm_progress *pr, size_t n) {
  size_t done;
#pragma omp atomic capture
  done = pr->done += n;
  if (!pr->control.progress || omp_get_thread_num() != 0)
    return;
  if (pr->control.progress(pr->control.user, done, pr->total) != 0) {
#pragma omp atomic write
    pr->cancelled = 1;
  }
}

int shm_progress_cancelled(const shm_progress *pr) {
  int c;
#pragma omp atomic read
  c = pr->cancelled;
  return c;
}

shm_status shm_progress_end(shm_progress *pr, shm_error *err) {
  if (shm_progress_cancelled(pr))
    return shm_error_set(err, SHM_ECANCELED, "cancelled after %zu of %zu points", pr->done,
                         pr->total);
  if (pr->control.progress) /* the work is done: its answer no longer matters */
    (void)pr->control.progress(pr->control.user, pr->total, pr->total);
  return SHM_OK;
}
