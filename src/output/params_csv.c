/* params_csv.c: the parameter table of a parameter set as CSV (shimmy/csv.h),
 * the file `shimmy params` writes. */
#include <math.h>
#include <stdio.h>

#include "shimmy/csv.h"
#include "shimmy/plausible.h"

/* Bounded on both sides: interval notation; on one side: a comparison
 * ("> 0"); unbounded: "any" (no "inf" in a CSV). */
void shm_param_range_text(const shm_param_info *pi, char *buf, size_t n) {
  const int lo_open = (pi->flags & SHM_PARAM_LO_OPEN) != 0;
  const int hi_open = (pi->flags & SHM_PARAM_HI_OPEN) != 0;
  char a[32], b[32];
  shm_format_double(a, sizeof a, pi->lo);
  shm_format_double(b, sizeof b, pi->hi);
  if (isinf(pi->lo) && isinf(pi->hi))
    snprintf(buf, n, "any");
  else if (isinf(pi->hi))
    snprintf(buf, n, "%s %s", lo_open ? ">" : ">=", a);
  else if (isinf(pi->lo))
    snprintf(buf, n, "%s %s", hi_open ? "<" : "<=", b);
  else
    snprintf(buf, n, "%s%s; %s%s", lo_open ? "(" : "[", a, b, hi_open ? ")" : "]");
}

/* The model's sign convention, from its roles: which parameters hold a
 * physical quantity with the opposite sign (Somieski's paper writes a
 * restoring stiffness and a damping negative), as comment lines. */
static void convention_comments(shm_csv *csv, const shm_model *m) {
  static const shm_role signed_roles[] = {SHM_ROLE_TORSION_STIFFNESS, SHM_ROLE_TORSION_DAMPING,
                                          SHM_ROLE_TREAD_DAMPING};
  int any = 0;
  for (size_t k = 0; k < sizeof signed_roles / sizeof signed_roles[0]; k++) {
    const shm_role_binding *b = shm_model_role_binding(m, signed_roles[k]);
    if (!b)
      continue;
    if (!any++)
      shm_csv_comment(csv, "sign convention: a physical stiffness restores and a physical "
                           "damping damps when positive; this model writes them as follows");
    const long i = shm_model_role(m, signed_roles[k]);
    char def[32];
    shm_format_double(def, sizeof def, m->params[i].def);
    if (b->sign < 0)
      shm_csv_comment(csv, "  %s = -(%s), the sign of Somieski 1997: negative restores or "
                           "damps (the default %s = %s %s)",
                      b->name, shm_role_label(signed_roles[k]), b->name, def, m->params[i].unit);
    else
      shm_csv_comment(csv, "  %s = +(%s): positive restores or damps (Somieski 1997 writes "
                           "this quantity negative)",
                      b->name, shm_role_label(signed_roles[k]));
  }
}

shm_status shm_params_write_csv(const shm_params *ps, const char *path, shm_error *err) {
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  const shm_model *m = ps->model;
  shm_csv_comment(csv, "shimmy %s params, model %s", shm_version(), m->name);
  convention_comments(csv, m);
  shm_plausibility pl;
  shm_params_plausibility(ps, &pl);
  for (size_t i = 0; i < pl.n; i++)
    shm_csv_comment(csv, "warning: %s", pl.text[i]);
  const char *hdr[] = {"name", "value", "unit", "source", "range", "symbol", "description"};
  shm_csv_header(csv, 7, hdr);
  for (size_t i = 0; i < m->n_params; i++) {
    const shm_param_info *pi = &m->params[i];
    char range[96];
    shm_param_range_text(pi, range, sizeof range);
    shm_csv_str(csv, pi->name);
    shm_csv_num(csv, shm_params_display(ps, i));
    shm_csv_str(csv, pi->unit);
    shm_csv_str(csv, ps->source[i]);
    shm_csv_str(csv, range);
    shm_csv_str(csv, pi->symbol);
    shm_csv_str(csv, pi->description);
    shm_csv_end_row(csv);
  }
  return shm_csv_close(csv, err);
}
