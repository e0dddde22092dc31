/* params_csv.c: the parameter table of a parameter set as CSV (shimmy/csv.h),
 * the file `shimmy params` writes. */
#include <math.h>
#include <stdio.h>

#include "shimmy/csv.h"

void shm_param_range_text(const shm_param_info *pi, char *buf, size_t n) {
  const char *lo = (pi->flags & SHM_PARAM_LO_OPEN) ? "(" : "[";
  const char *hi = (pi->flags & SHM_PARAM_HI_OPEN) ? ")" : "]";
  char a[32], b[32];
  if (isinf(pi->lo))
    snprintf(a, sizeof a, "-inf");
  else
    shm_format_double(a, sizeof a, pi->lo);
  if (isinf(pi->hi))
    snprintf(b, sizeof b, "inf");
  else
    shm_format_double(b, sizeof b, pi->hi);
  snprintf(buf, n, "%s%s; %s%s", isinf(pi->lo) ? "(" : lo, a, b, isinf(pi->hi) ? ")" : hi);
}

shm_status shm_params_write_csv(const shm_params *ps, const char *path, shm_error *err) {
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  const shm_model *m = ps->model;
  shm_csv_comment(csv, "shimmy %s params, model %s", shm_version(), m->name);
  const char *hdr[] = {"name", "value", "unit", "source", "range", "symbol", "description"};
  shm_csv_header(csv, 7, hdr);
  for (size_t i = 0; i < m->n_params; i++) {
    const shm_param_info *pi = &m->params[i];
    char range[96];
    shm_param_range_text(pi, range, sizeof range);
    shm_csv_str(csv, pi->name);
    shm_csv_num(csv, shm_param_to_display(m, i, ps->value[i]));
    shm_csv_str(csv, pi->unit);
    shm_csv_str(csv, ps->source[i]);
    shm_csv_str(csv, range);
    shm_csv_str(csv, pi->symbol);
    shm_csv_str(csv, pi->description);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, err);
}
