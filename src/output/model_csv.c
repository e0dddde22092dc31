/* model_csv.c: the description of a model as CSV (shimmy/csv.h), the file
 * `shimmy models --model NAME` writes: what a plugin's author (or a user of
 * a built-in model) needs to see of the descriptor. */
#include <stdio.h>
#include <string.h>

#include "shimmy/csv.h"

/* The role the variable `name` of `kind` plays in m, as text, or "". */
static void role_text(const shm_model *m, shm_role_kind kind, const char *name, char *buf,
                      size_t n) {
  buf[0] = '\0';
  for (size_t i = 0; i < m->n_roles; i++) {
    const shm_role_binding *b = &m->roles[i];
    if (shm_role_kind_of(b->role) == kind && b->name && strcmp(b->name, name) == 0) {
      snprintf(buf, n, "%s%s", shm_role_label(b->role), b->sign < 0 ? " (sign -1)" : "");
      return;
    }
  }
}

static void var_rows(shm_csv *csv, const shm_model *m, const char *kind, shm_role_kind rk,
                     const shm_var_info *v, size_t n) {
  for (size_t i = 0; i < n; i++) {
    char role[96];
    role_text(m, rk, v[i].name, role, sizeof role);
    shm_csv_str(csv, kind);
    shm_csv_str(csv, v[i].name);
    shm_csv_str(csv, v[i].unit);
    shm_csv_str(csv, "");
    shm_csv_str(csv, "");
    shm_csv_str(csv, role);
    shm_csv_str(csv, v[i].description ? v[i].description : "");
    shm_csv_end_row(csv);
  }
}

shm_status shm_model_write_csv(const shm_model *m, const char *path, shm_error *err) {
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  shm_csv_comment(csv, "shimmy %s models, model %s: %s", shm_version(), m->name,
                  m->description ? m->description : "");
  const char *hdr[] = {"kind", "name", "unit", "default", "range", "role", "description"};
  shm_csv_header(csv, 7, hdr);
  var_rows(csv, m, "state", SHM_ROLE_KIND_STATE, m->states, m->n_states);
  for (size_t i = 0; i < m->n_params; i++) {
    const shm_param_info *pi = &m->params[i];
    char range[96], role[96];
    shm_param_range_text(pi, range, sizeof range);
    role_text(m, SHM_ROLE_KIND_PARAM, pi->name, role, sizeof role);
    shm_csv_str(csv, "parameter");
    shm_csv_str(csv, pi->name);
    shm_csv_str(csv, pi->unit);
    shm_csv_num(csv, pi->def);
    shm_csv_str(csv, range);
    shm_csv_str(csv, role);
    shm_csv_str(csv, pi->description ? pi->description : "");
    shm_csv_end_row(csv);
  }
  var_rows(csv, m, "output", SHM_ROLE_KIND_OUTPUT, m->outputs, m->n_outputs);
  for (size_t i = 0; i < m->n_switch; i++) {
    const char *row[] = {"switching", m->switch_names[i], "", "", "", "", ""};
    for (size_t j = 0; j < 7; j++)
      shm_csv_str(csv, row[j]);
    shm_csv_end_row(csv);
  }
  for (size_t i = 0; i < m->n_nonlin; i++) {
    const shm_nonlinearity *nl = &m->nonlin[i];
    char what[600];
    snprintf(what, sizeof what, "of %s; %s%s", nl->input, nl->description ? nl->description : "",
             nl->describing ? " (closed-form describing function)" : "");
    const char *row[] = {"nonlinearity", nl->name, nl->input_unit ? nl->input_unit : "", "", "",
                         "", what};
    for (size_t j = 0; j < 7; j++)
      shm_csv_str(csv, row[j]);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, err);
}
