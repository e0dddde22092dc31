/* eig_csv.c: the CSVs of the eigenvalue study (shimmy/study_eig.h), the
 * files `shimmy eig` writes: the eigenvalues of every point, or with
 * --modes a row per point and tracked mode. */
#include <stdio.h>

#include "shimmy/csv.h"
#include "shimmy/study_eig.h"

/* Provenance and the sweeps' comments. */
static shm_csv *open_with_sweeps(const shm_eig_sweep_result *r, const shm_params *ps,
                                 const char *path, const char *method, shm_error *err) {
  const shm_model *m = ps->model;
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return NULL;
  shm_csv_provenance(csv, "eig", ps, method);
  for (size_t s = 0; s < r->n_sweeps; s++)
    shm_csv_comment(csv, "sweep: %s (%s)", r->sweep[s].spec, m->params[r->sweep[s].param].unit);
  return csv;
}

/* The swept parameters' column headers. */
static void sweep_headers(shm_csv *csv, const shm_eig_sweep_result *r, const shm_model *m) {
  for (size_t s = 0; s < r->n_sweeps; s++)
    shm_csv_str(csv, m->params[r->sweep[s].param].name);
}

static void str_indexed(shm_csv *csv, const char *stem, size_t i) {
  char name[48];
  snprintf(name, sizeof name, "%s_%zu", stem, i + 1);
  shm_csv_str(csv, name);
}

/* Point k failed: the comment that replaces its rows; else 0. */
static int failed_point(shm_csv *csv, const shm_eig_sweep_result *r, size_t k) {
  if (r->status[k] == SHM_OK)
    return 0;
  shm_csv_comment(csv, "point %zu failed: %s", k + 1,
                  r->message[k] ? r->message[k] : shm_strerror(r->status[k]));
  return 1;
}

static void sweep_values(shm_csv *csv, const shm_eig_sweep_result *r, const shm_model *m,
                         size_t k) {
  for (size_t s = 0; s < r->n_sweeps; s++)
    shm_csv_num(csv, shm_param_to_display(m, r->sweep[s].param, r->value[k * r->n_sweeps + s]));
}

shm_status shm_eig_sweep_write_csv(const shm_eig_sweep_result *r, const shm_params *ps,
                                   const char *path, shm_error *err) {
  const shm_model *m = ps->model;
  shm_csv *csv = open_with_sweeps(r, ps, path,
                                  "equilibrium Jacobian, LAPACK dgeev; eigenvalues in 1/s, "
                                  "sorted by descending real part",
                                  err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  sweep_headers(csv, r, m);
  for (size_t i = 0; i < r->n_states; i++) {
    str_indexed(csv, "re", i);
    str_indexed(csv, "im", i);
  }
  shm_csv_str(csv, "max_re");
  shm_csv_str(csv, "stable");
  shm_csv_str(csv, "n_unstable");
  for (size_t i = 0; i < r->n_states; i++) {
    str_indexed(csv, "zeta", i);
    str_indexed(csv, "f", i);
  }
  shm_csv_end_row(csv);
  const size_t ns = r->n_states;
  for (size_t k = 0; k < r->n_points; k++) {
    if (failed_point(csv, r, k))
      continue;
    sweep_values(csv, r, m, k);
    for (size_t i = 0; i < ns; i++) {
      shm_csv_num(csv, r->re[k * ns + i]);
      shm_csv_num(csv, r->im[k * ns + i]);
    }
    shm_csv_num(csv, r->max_re[k]);
    shm_csv_int(csv, r->stable[k]);
    shm_csv_int(csv, r->n_unstable[k]);
    for (size_t i = 0; i < ns; i++) {
      shm_csv_num(csv, r->zeta[k * ns + i]);
      shm_csv_num(csv, r->freq[k * ns + i]);
    }
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, err);
}

shm_status shm_eig_modes_write_csv(const shm_eig_sweep_result *r, const shm_params *ps,
                                   int shapes, const char *path, shm_error *err) {
  const shm_model *m = ps->model;
  if (!r->has_modes)
    return shm_error_set(err, SHM_EINVAL, "eig: the result has no modes (run with modes = 1)");
  shm_csv *csv = open_with_sweeps(r, ps, path,
                                  "equilibrium Jacobian, LAPACK dgeev with eigenvectors; modes "
                                  "tracked by the MAC of their shapes",
                                  err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  shm_csv_comment(csv, "modes: eigenvalues in 1/s, zeta = -re/|lambda|, f = im/(2 pi) in Hz; "
                       "p_STATE: participation factors (sum 1)%s",
                  shapes ? "; STATE_re, STATE_im: the mode shape, 1 in the state of largest "
                           "participation"
                         : "");
  sweep_headers(csv, r, m);
  shm_csv_str(csv, "mode");
  shm_csv_str(csv, "name");
  const char *cols[] = {"re", "im", "zeta", "f", "mac"};
  for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++)
    shm_csv_str(csv, cols[c]);
  const size_t ns = r->n_states;
  char name[160];
  for (size_t s = 0; s < ns; s++) {
    snprintf(name, sizeof name, "p_%s", m->states[s].name);
    shm_csv_str(csv, name);
  }
  for (size_t s = 0; shapes && s < ns; s++) {
    snprintf(name, sizeof name, "%s_re", m->states[s].name);
    shm_csv_str(csv, name);
    snprintf(name, sizeof name, "%s_im", m->states[s].name);
    shm_csv_str(csv, name);
  }
  shm_csv_end_row(csv);
  for (size_t k = 0; k < r->n_points; k++) {
    if (failed_point(csv, r, k))
      continue;
    for (size_t j = 0; j < ns; j++) {
      const size_t i = r->track[k * ns + j], e = k * ns + i;
      if (r->im[e] < 0)
        continue;
      const double *part = r->part + e * ns;
      sweep_values(csv, r, m, k);
      shm_csv_int(csv, (long)(j + 1));
      shm_eig_mode_name(m, part, name, sizeof name);
      shm_csv_str(csv, name);
      shm_csv_num(csv, r->re[e]);
      shm_csv_num(csv, r->im[e]);
      shm_csv_num(csv, r->zeta[e]);
      shm_csv_num(csv, r->freq[e]);
      shm_csv_num(csv, r->mac[k * ns + j]);
      shm_csv_nums(csv, part, ns);
      for (size_t s = 0; shapes && s < ns; s++) {
        shm_csv_num(csv, r->shape_re[e * ns + s]);
        shm_csv_num(csv, r->shape_im[e * ns + s]);
      }
      shm_csv_end_row(csv);
    }
  }
  return shm_csv_close(csv, err);
}
