/* eig_csv.c: the CSV of the eigenvalue study (shimmy/study_eig.h), the file
 * `shimmy eig` writes. */
#include <stdio.h>

#include "shimmy/csv.h"
#include "shimmy/study_eig.h"

shm_status shm_eig_sweep_write_csv(const shm_eig_sweep_result *r, const shm_params *ps,
                                   const char *path, shm_error *err) {
  const shm_model *m = ps->model;
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  shm_csv_provenance(csv, "eig", ps,
                     "equilibrium Jacobian, LAPACK dgeev; eigenvalues in 1/s, sorted by "
                     "descending real part");
  for (size_t s = 0; s < r->n_sweeps; s++)
    shm_csv_comment(csv, "sweep: %s (%s)", r->sweep[s].spec, m->params[r->sweep[s].param].unit);
  for (size_t s = 0; s < r->n_sweeps; s++)
    shm_csv_str(csv, m->params[r->sweep[s].param].name);
  for (size_t i = 0; i < r->n_states; i++) {
    char re[32], im[32];
    snprintf(re, sizeof re, "re_%zu", i + 1);
    snprintf(im, sizeof im, "im_%zu", i + 1);
    shm_csv_str(csv, re);
    shm_csv_str(csv, im);
  }
  shm_csv_str(csv, "max_re");
  shm_csv_str(csv, "stable");
  shm_csv_str(csv, "n_unstable");
  shm_csv_end_row(csv);
  for (size_t k = 0; k < r->n_points; k++) {
    if (r->status[k] != SHM_OK) {
      shm_csv_comment(csv, "point %zu failed: %s", k + 1,
                      r->message[k] ? r->message[k] : shm_strerror(r->status[k]));
      continue;
    }
    for (size_t s = 0; s < r->n_sweeps; s++)
      shm_csv_num(csv, shm_param_to_display(m, r->sweep[s].param, r->value[k * r->n_sweeps + s]));
    const double *re = r->re + k * r->n_states, *im = r->im + k * r->n_states;
    for (size_t i = 0; i < r->n_states; i++) {
      shm_csv_num(csv, re[i]);
      shm_csv_num(csv, im[i]);
    }
    shm_csv_num(csv, r->max_re[k]);
    shm_csv_int(csv, r->stable[k]);
    shm_csv_int(csv, r->n_unstable[k]);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, err);
}
