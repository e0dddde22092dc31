/* simulate_csv.c: the CSV of a time history (shimmy/simulate.h):
 * provenance, units, the header t, states, outputs, a row per sample. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/simulate.h"

void shm_simulation_settings(char *buf, size_t len, const shm_model *model,
                             const shm_ode_method *method, const shm_ode_options *opt,
                             const double *x0, double t_end, double dt) {
  if (!method)
    method = shm_ode_method_default();
  snprintf(buf, len, "method=%s rtol=%g atol=%g t_end=%g dt=%g init=",
           shm_ode_method_name(method), opt->rtol, opt->atol, t_end, dt);
  for (size_t i = 0; i < model->n_states; i++) {
    const size_t at = strlen(buf);
    snprintf(buf + at, len - at, "%s%s=%.17g", i ? "," : "", model->states[i].name, x0[i]);
  }
}

/* Provenance, units, column names. */
static void write_head(shm_csv *csv, const shm_params *ps, const char *settings) {
  const shm_model *m = ps->model;
  shm_csv_provenance(csv, "simulate", ps, settings);
  char units[2048] = "units: t s";
  for (size_t i = 0; i < m->n_states; i++)
    snprintf(units + strlen(units), sizeof units - strlen(units), ", %s %s", m->states[i].name,
             m->states[i].unit);
  for (size_t i = 0; i < m->n_outputs; i++)
    snprintf(units + strlen(units), sizeof units - strlen(units), ", %s %s", m->outputs[i].name,
             m->outputs[i].unit);
  shm_csv_comment(csv, "%s", units);
  shm_csv_str(csv, "t");
  for (size_t i = 0; i < m->n_states; i++)
    shm_csv_str(csv, m->states[i].name);
  for (size_t i = 0; i < m->n_outputs; i++)
    shm_csv_str(csv, m->outputs[i].name);
  shm_csv_end_row(csv);
}

shm_status shm_simulation_write_csv(const shm_history *h, const shm_params *ps,
                                    const char *settings, const char *path, shm_error *err) {
  if (!h || !ps)
    return shm_error_set(err, SHM_EINVAL, "simulate csv: history and parameters are required");
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  write_head(csv, ps, settings ? settings : "");
  for (size_t r = 0; r < h->n; r++) {
    shm_csv_nums(csv, h->rows + r * h->width, h->width);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, err);
}

struct shm_simulation_csv {
  shm_csv *csv;
  size_t n_states, n_outputs;
};

shm_simulation_csv *shm_simulation_csv_open(const char *path, const shm_params *ps,
                                            const char *settings, shm_error *err) {
  shm_simulation_csv *w = malloc(sizeof *w);
  if (!w) {
    shm_error_set(err, SHM_ENOMEM, "simulate csv: out of memory");
    return NULL;
  }
  if (!(w->csv = shm_csv_open(path, err))) {
    free(w);
    return NULL;
  }
  w->n_states = ps->model->n_states;
  w->n_outputs = ps->model->n_outputs;
  write_head(w->csv, ps, settings ? settings : "");
  return w;
}

int shm_simulation_csv_sample(double t, const double *x, const double *y, void *writer) {
  shm_simulation_csv *w = writer;
  shm_csv_num(w->csv, t);
  shm_csv_nums(w->csv, x, w->n_states);
  shm_csv_nums(w->csv, y, w->n_outputs);
  shm_csv_end_row(w->csv);
  return 0;
}

shm_status shm_simulation_csv_close(shm_simulation_csv *w, shm_error *err) {
  const shm_status st = shm_csv_close(w->csv, err);
  free(w);
  return st;
}

void shm_simulation_csv_abort(shm_simulation_csv *w) {
  if (!w)
    return;
  shm_csv_abort(w->csv);
  free(w);
}
