/* tolerance_csv.c: the summary CSV of a tolerance study
 * (shimmy/study_batch.h). */
#include <math.h>

#include "shimmy/study_batch.h"

static void num_or_empty(shm_csv *csv, double v) {
  if (isnan(v))
    shm_csv_str(csv, "");
  else
    shm_csv_num(csv, v);
}

shm_status shm_tolerance_write_csv(const shm_tolerance_summary *s, const shm_batch_result *r,
                                   const shm_params *ps, const char *const *notes,
                                   size_t n_notes, const char *path, shm_error *err) {
  const shm_model *m = ps->model;
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err->status;
  shm_csv_provenance(csv, "batch (tolerance summary)", ps, NULL);
  for (size_t i = 0; i < n_notes; i++)
    shm_csv_comment(csv, "note: %s", notes[i]);
  shm_csv_comment(csv, "p_shimmy: %zu of %zu gears unstable somewhere in %s = %g:%g %s (%zu "
                       "failed, left out); Wilson score interval at z = %g",
                  s->n_unstable, s->n, m->params[r->speed_param].name,
                  shm_param_to_display(m, r->speed_param, r->lo),
                  shm_param_to_display(m, r->speed_param, r->hi), m->params[r->speed_param].unit,
                  s->n_failed, s->z);
  const char *cols[] = {"item", "parameter", "value", "ci_lo", "ci_hi", "spearman_max_re",
                        "spearman_crit", "rank"};
  shm_csv_header(csv, 8, cols);
  shm_csv_str(csv, "p_shimmy");
  shm_csv_str(csv, "");
  shm_csv_num(csv, s->p);
  shm_csv_num(csv, s->p_lo);
  shm_csv_num(csv, s->p_hi);
  for (int k = 0; k < 3; k++)
    shm_csv_str(csv, "");
  shm_csv_end_row(csv);
  for (size_t k = 0; k < s->n_params; k++) {
    const size_t j = s->order[k];
    shm_csv_str(csv, "sensitivity");
    shm_csv_str(csv, m->params[s->param[j]].name);
    for (int e = 0; e < 3; e++)
      shm_csv_str(csv, "");
    num_or_empty(csv, s->rho_max_re[j]);
    num_or_empty(csv, s->rho_v_crit[j]);
    shm_csv_int(csv, (long)k + 1);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, err);
}
