/* study.h: what every study of the library shares.
 *
 * A study answers one whole question about a gear over many points (an
 * eigenvalue sweep, a limit-cycle map, a family of stability boundaries, a
 * continuation run, ...). Each study has the same shape:
 *
 *   shm_X_options o = shm_X_options_default();   // every field has a default
 *   ... set the fields the question needs ...
 *   shm_X_result *r = NULL;
 *   shm_status st = shm_X_run(params, &o, &r, &err);
 *   ... read r (typed arrays, documented in the study's header) ...
 *   shm_X_free(r);                               // NULL-safe
 *
 * A study never prints and never exits. It fails with an shm_status and, in
 * err, a message naming the input at fault (bad options: SHM_EINVAL or
 * SHM_ERANGE; a numerical failure: its own status and reason). Failures of
 * single points that do not stop the study are recorded per point in the
 * result, with their message.
 *
 * Every study carries an shm_study_control in its options:
 *   - threads: the OpenMP threads it runs on (0: OpenMP's default, i.e.
 *     OMP_NUM_THREADS or all cores). The numbers are identical whatever the
 *     count: points are independent or computed in a fixed order.
 *   - progress: called with (user, done, total) as points complete, from the
 *     thread that called the study only, never concurrently, with `done`
 *     non-decreasing. A non-zero return cancels the study: points not yet
 *     started are skipped, the ones running finish, and the study returns
 *     SHM_ECANCELED with no result (*result stays NULL). NULL: no calls.
 *
 * Thread safety: different studies may run concurrently on different (or
 * the same, read-only) parameter sets; a study does not modify its params. */
#ifndef SHIMMY_STUDY_H
#define SHIMMY_STUDY_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Progress and cancellation: return 0 to go on, non-zero to cancel. */
typedef int (*shm_progress_fn)(void *user, size_t done, size_t total);

typedef struct {
  int threads;             /* OpenMP threads; 0: the default */
  shm_progress_fn progress; /* NULL: none */
  void *user;              /* passed to progress */
} shm_study_control;

/* Threads 0, no callback. */
shm_study_control shm_study_control_default(void);

#ifdef __cplusplus
}
#endif
#endif
