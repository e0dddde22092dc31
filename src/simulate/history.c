/* history.c: a simulation's samples kept in memory (shimmy/simulate.h), for
 * figures and for callers that read the time history back. */
#include <stdlib.h>
#include <string.h>

#include "shimmy/simulate.h"

typedef struct {
  shm_history *h;
  size_t cap;      /* rows allocated */
  int out_of_mem;  /* set when a sample could not be kept (the run stops) */
} recorder;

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
  return 0;
}

shm_status shm_simulate_history(const shm_model *model, const double *p,
                                const shm_ode_method *method, const shm_ode_options *opt,
                                const double *x0, double t_end, double dt, shm_history **out,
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
  recorder rec = {h, 0, 0};
  shm_status st = shm_simulate(model, p, method, opt, x0, t_end, dt, keep_sample, &rec,
                               &h->stats, err);
  if (st == SHM_OK && rec.out_of_mem)
    st = shm_error_set(err, SHM_ENOMEM, "simulate: out of memory after %zu samples", h->n);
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
