/* batch_csv.c: the CSV of a batch study (shimmy/study_batch.h): provenance
 * and settings, the header, one row per gear in input order. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shimmy/study_batch.h"

static double disp(const shm_model *m, size_t param, double si) {
  return shm_param_to_display(m, param, si);
}

/* A number, or an empty field for NAN. */
static void num_or_empty(shm_csv *csv, double v) {
  if (isnan(v))
    shm_csv_str(csv, "");
  else
    shm_csv_num(csv, v);
}

static void speed_label(char *buf, size_t len, const shm_model *m, size_t param, double si) {
  shm_format_double(buf, len, disp(m, param, si));
}

void shm_batch_csv_head(shm_csv *csv, const shm_batch_result *r, const shm_params *ps,
                        const shm_batch_options *o) {
  const shm_model *m = ps->model;
  const shm_param_info *V = &m->params[r->speed_param];
  char settings[1600], a[32], b[32];
  speed_label(a, sizeof a, m, r->speed_param, r->lo);
  speed_label(b, sizeof b, m, r->speed_param, r->hi);
  int at = snprintf(settings, sizeof settings, "range=%s:%s:%s scan=%zu", V->name, a, b,
                    r->n_scan);
  if (r->require_stable) {
    char c[32], d[32], e[32], f[32];
    speed_label(c, sizeof c, m, r->speed_param, r->require_lo);
    speed_label(d, sizeof d, m, r->speed_param, r->require_hi);
    shm_format_double(e, sizeof e, disp(m, r->damping_param, r->damping_lo));
    shm_format_double(f, sizeof f, disp(m, r->damping_param, r->damping_hi));
    at += snprintf(settings + at, sizeof settings - (size_t)at,
                   " require-stable=%s:%s:%s solve=%s:%s:%s nodes=%zu", V->name, c, d,
                   m->params[r->damping_param].name, e, f, r->grid_nodes);
  }
  if (r->n_speeds) {
    const shm_cycles_options *c = &o->cycles;
    at += snprintf(settings + at, sizeof settings - (size_t)at,
                   " speeds=%zu method=%s rtol=%g atol=%g t_max=%g settle_tol=%g agree=%zu "
                   "decay_tol=%g",
                   r->n_speeds, c->method ? shm_ode_method_name(c->method) : "auto",
                   c->ode.rtol, c->ode.atol, c->t_max, c->settle_tol, c->n_agree, c->decay_tol);
  }
  if (r->has_friction) {
    snprintf(settings + at, sizeof settings - (size_t)at, " fold_tol=%g",
             disp(m, r->speed_param, r->lo + r->fold_tol) - disp(m, r->speed_param, r->lo));
  }
  shm_csv_provenance(csv, "batch", ps, settings);
  shm_csv_comment(csv, "gears: %zu; columns:%s", r->n_gears, o->n_columns ? "" : " none");
  for (size_t j = 0; j < o->n_columns; j++)
    shm_csv_comment(csv, "column %s [%s]", m->params[o->column[j]].name,
                    m->params[o->column[j]].unit);
  shm_csv_comment(csv, "units: %s %s, omega rad/s, max_re 1/s; %s_amp in %s (half peak-to-peak "
                       "of the last cycle); fold: bisection on settled cycles from the large "
                       "disturbance",
                  V->name, V->unit, m->states[r->section_state].name,
                  m->states[r->section_state].unit);

  shm_csv_str(csv, "id");
  for (size_t j = 0; j < o->n_columns; j++)
    shm_csv_str(csv, m->params[o->column[j]].name);
  char name[160];
  const char *fixed[] = {"status", "reason", "n_crossings", "crossings"};
  for (size_t i = 0; i < 4; i++)
    shm_csv_str(csv, fixed[i]);
  snprintf(name, sizeof name, "%s_crit", V->name);
  shm_csv_str(csv, name);
  shm_csv_str(csv, "omega_crit");
  shm_csv_str(csv, "max_re");
  snprintf(name, sizeof name, "max_re_%s", V->name);
  shm_csv_str(csv, name);
  shm_csv_str(csv, "unstable");
  if (r->require_stable) {
    const char *k = m->params[r->damping_param].name;
    shm_csv_str(csv, "n_intervals");
    const char *suffix[] = {"min", "max", "min_critical", "max_critical"};
    for (size_t i = 0; i < 4; i++) {
      snprintf(name, sizeof name, "%s_%s", k, suffix[i]);
      shm_csv_str(csv, name);
    }
    for (size_t i = 0; i < 2; i++) {
      snprintf(name, sizeof name, "%s_%s_%s", k, suffix[i], V->name);
      shm_csv_str(csv, name);
    }
  }
  const char *sec = m->states[r->section_state].name;
  for (size_t j = 0; j < r->n_speeds; j++) {
    char v[32];
    speed_label(v, sizeof v, m, r->speed_param, r->speed[j]);
    for (int s = 0; s < 2; s++) {
      const char *st = s ? "large" : "small";
      snprintf(name, sizeof name, "outcome_%s@%s", st, v);
      shm_csv_str(csv, name);
      snprintf(name, sizeof name, "%s_amp_%s@%s", sec, st, v);
      shm_csv_str(csv, name);
      snprintf(name, sizeof name, "omega_%s@%s", st, v);
      shm_csv_str(csv, name);
    }
    snprintf(name, sizeof name, "bistable@%s", v);
    shm_csv_str(csv, name);
  }
  if (r->has_friction) {
    snprintf(name, sizeof name, "%s_fold", V->name);
    shm_csv_str(csv, name);
    shm_csv_str(csv, "fold_note");
  }
  shm_csv_end_row(csv);
}

void shm_batch_csv_gear(shm_csv *csv, const shm_batch_result *r, const shm_params *ps,
                        const shm_batch_options *o, const char *const *ids, size_t i) {
  const shm_model *m = ps->model;
  const shm_batch_gear *g = &r->gear[i];
  const size_t vp = r->speed_param;
  if (ids)
    shm_csv_str(csv, ids[i]);
  else
    shm_csv_int(csv, (long)i + 1);
  for (size_t j = 0; j < o->n_columns; j++)
    num_or_empty(csv, o->value[i * o->n_columns + j]);
  const int ok = g->status == SHM_OK;
  shm_csv_str(csv, ok ? "ok" : "failed");
  shm_csv_str(csv, ok ? "" : g->message);
  /* the fields of a failed row stay empty */
  size_t n_fields = 7 + (r->require_stable ? 7 : 0) + 7 * r->n_speeds + (r->has_friction ? 2 : 0);
  if (!ok) {
    for (size_t k = 0; k < n_fields; k++)
      shm_csv_str(csv, "");
    shm_csv_end_row(csv);
    return;
  }
  shm_csv_int(csv, (long)g->n_crossings);
  char list[SHM_BATCH_MAX_CROSSINGS * 26 + 8] = "";
  for (size_t k = 0; k < g->n_crossings && k < SHM_BATCH_MAX_CROSSINGS; k++) {
    char v[32];
    shm_format_double(v, sizeof v, disp(m, vp, g->crossing[k]));
    const size_t at = strlen(list);
    snprintf(list + at, sizeof list - at, "%s%s", k ? " " : "", v);
  }
  if (g->n_crossings > SHM_BATCH_MAX_CROSSINGS) {
    const size_t at = strlen(list);
    snprintf(list + at, sizeof list - at, " ...");
  }
  shm_csv_str(csv, list);
  num_or_empty(csv, isnan(g->v_crit) ? NAN : disp(m, vp, g->v_crit));
  num_or_empty(csv, g->omega_crit);
  num_or_empty(csv, g->max_re);
  num_or_empty(csv, isnan(g->max_re_speed) ? NAN : disp(m, vp, g->max_re_speed));
  shm_csv_int(csv, g->unstable);
  if (r->require_stable) {
    const size_t kp = r->damping_param;
    shm_csv_int(csv, (long)g->n_intervals);
    if (g->n_intervals) {
      shm_csv_num(csv, disp(m, kp, g->damping_min));
      shm_csv_num(csv, disp(m, kp, g->damping_max));
      shm_csv_int(csv, g->damping_min_critical);
      shm_csv_int(csv, g->damping_max_critical);
      num_or_empty(csv, isnan(g->damping_min_speed) ? NAN : disp(m, vp, g->damping_min_speed));
      num_or_empty(csv, isnan(g->damping_max_speed) ? NAN : disp(m, vp, g->damping_max_speed));
    } else {
      for (int k = 0; k < 6; k++)
        shm_csv_str(csv, "");
    }
  }
  for (size_t j = 0; j < r->n_speeds; j++) {
    for (int s = 0; s < 2; s++) {
      if (g->cycle_status[j][s] != SHM_OK) {
        shm_csv_str(csv, "failed");
        shm_csv_str(csv, "");
        shm_csv_str(csv, "");
        continue;
      }
      shm_csv_str(csv, shm_settle_outcome_name(g->outcome[j][s]));
      num_or_empty(csv, g->amp[j][s]);
      num_or_empty(csv, g->omega[j][s]);
    }
    shm_csv_int(csv, g->bistable[j]);
  }
  if (r->has_friction) {
    if (g->fold_applies) {
      num_or_empty(csv, isnan(g->fold_speed) ? NAN : disp(m, vp, g->fold_speed));
      shm_csv_str(csv, g->fold_note);
    } else {
      shm_csv_str(csv, "");
      shm_csv_str(csv, "no dry friction");
    }
  }
  shm_csv_end_row(csv);
}

shm_status shm_batch_write_csv(const shm_batch_result *r, const shm_params *ps,
                               const shm_batch_options *o, const char *const *ids,
                               const char *path, shm_error *err) {
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err->status;
  shm_batch_csv_head(csv, r, ps, o);
  for (size_t i = 0; i < r->n_gears; i++)
    shm_batch_csv_gear(csv, r, ps, o, ids, i);
  return shm_csv_close(csv, err);
}
