/* history.c: a simulation's samples kept in memory (shimmy/simulate.h), for
 * figures and for callers that read the time history back. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "shimmy/simulate.h"

/* The progress callback's spacing in wall-clock time [s]: often enough to
 * cancel promptly, rarely enough to cost nothing beside the integration. */
#define PROGRESS_INTERVAL 0.05

typedef struct {
  shm_history *h;
  size_t cap;      /* rows allocated */
  int out_of_mem;  /* set when a sample could not be kept (the run stops) */
  const shm_study_control *control; /* NULL: no progress calls */
  size_t total;    /* samples the run will give */
  double next;     /* monotonic time of the next progress call [s] */
  int cancelled;   /* the callback asked to stop (the run stops) */
} recorder;

/* A coarse clock where there is one (a few ns a call, resolution ~4 ms:
 * plenty for PROGRESS_INTERVAL; it is read at every sample). */
#ifdef CLOCK_MONOTONIC_COARSE
#define PROGRESS_CLOCK CLOCK_MONOTONIC_COARSE
#else
#define PROGRESS_CLOCK CLOCK_MONOTONIC
#endif

static double now(void) {
  struct timespec ts;
  clock_gettime(PROGRESS_CLOCK, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The progress callback, at most every PROGRESS_INTERVAL; 1 if it cancels. */
static int report_progress(recorder *rec) {
  const shm_study_control *c = rec->control;
  if (!c || !c->progress)
    return 0;
  const double t = now();
  if (t < rec->next)
    return 0;
  rec->next = t + PROGRESS_INTERVAL;
  rec->cancelled = c->progress(c->user, rec->h->n, rec->total) != 0;
  return rec->cancelled;
}

static int keep_sample(double t, const double *x, const double *y, void *user) {
  recorder *rec = user;
  shm_history *h = rec->h;
  if (h->n == rec->cap) {
    const size_t cap = rec->cap ? 2 * rec->cap : 1024;
    double *r = realloc(h->rows, cap * h->width * sizeof *r);
    if (!r) {
      rec->out_of_mem = 1;
      return 1;
    }
    h->rows = r;
    rec->cap = cap;
  }
  double *row = h->rows + h->n * h->width;
  row[0] = t;
  memcpy(row + 1, x, h->n_states * sizeof *x);
  memcpy(row + 1 + h->n_states, y, h->n_outputs * sizeof *y);
  h->n++;
  return report_progress(rec);
}

shm_status shm_simulate_history(const shm_model *model, const double *p,
                                const shm_ode_method *method, const shm_ode_options *opt,
                                const double *x0, double t_end, double dt, shm_history **out,
                                shm_error *err) {
  return shm_simulate_history_ctl(model, p, method, opt, x0, t_end, dt, NULL, out, err);
}

shm_status shm_simulate_history_ctl(const shm_model *model, const double *p,
                                    const shm_ode_method *method, const shm_ode_options *opt,
                                    const double *x0, double t_end, double dt,
                                    const shm_study_control *control, shm_history **out,
                                    shm_error *err) {
  shm_error_clear(err);
  if (!out)
    return shm_error_set(err, SHM_EINVAL, "simulate: out is NULL");
  *out = NULL;
  if (!model)
    return shm_error_set(err, SHM_EINVAL, "simulate: model, parameters and x0 are required");
  shm_history *h = calloc(1, sizeof *h);
  if (!h)
    return shm_error_set(err, SHM_ENOMEM, "simulate: out of memory");
  h->n_states = model->n_states;
  h->n_outputs = model->n_outputs;
  h->width = 1 + h->n_states + h->n_outputs;
  const double below = dt > 0 && t_end >= 0 ? ceil(t_end / dt - 1e-9) : 0;
  recorder rec = {h, 0, 0, control, (size_t)below + 1, 0.0, 0};
  if (control && control->progress)
    rec.next = now() + PROGRESS_INTERVAL;
  shm_status st = shm_simulate(model, p, method, opt, x0, t_end, dt, keep_sample, &rec,
                               &h->stats, err);
  if (st == SHM_OK && rec.out_of_mem)
    st = shm_error_set(err, SHM_ENOMEM, "simulate: out of memory after %zu samples", h->n);
  if (st == SHM_OK && rec.cancelled)
    st = shm_error_set(err, SHM_ECANCELED, "simulate: cancelled after %zu of %zu samples", h->n,
                       rec.total);
  if (st != SHM_OK) {
    shm_history_free(h);
    return st;
  }
  *out = h;
  return SHM_OK;
}

void shm_history_free(shm_history *h) {
  if (!h)
    return;
  free(h->rows);
  free(h);
}
