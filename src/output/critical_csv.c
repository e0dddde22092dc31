/* critical_csv.c: the CSV of the critical-values study
 * (shimmy/study_critical.h), the file `shimmy critical` writes. */
#include <math.h>
#include <stdio.h>

#include "shimmy/csv.h"
#include "shimmy/study_critical.h"

static double disp(const shm_model *m, size_t i, double si) {
  return shm_param_to_display(m, i, si);
}

/* What a range without crossings means at value i: stable throughout, or
 * unstable throughout, and by which kind of root. */
static void no_crossing_text(const shm_critical_result *r, size_t i, char *buf, size_t n) {
  const size_t nu = r->n_unstable_throughout[i], nr = r->n_real_unstable_throughout[i];
  if (nu == 0)
    snprintf(buf, n, "no crossing in the range: stable throughout the range");
  else
    snprintf(buf, n, "no crossing in the range: unstable throughout the range (%s%s)",
             nr ? (nr == 1 ? "a real root" : "real roots") : (nu == 2 ? "a complex pair" : "complex pairs"),
             nr && nu > nr ? " and a complex pair" : "");
}

static void write_crossings(shm_csv *csv, const shm_critical_result *r, const shm_params *ps,
                            const char *const *notes, size_t n_notes) {
  const shm_model *m = ps->model;
  const size_t ap = r->param, sp = r->sweep.param;
  const int sw = r->has_sweep;
  char settings[200];
  snprintf(settings, sizeof settings,
           "crossings of %s in [%.10g, %.10g] %s: scan %zu points, bordered Newton",
           m->params[ap].name, disp(m, ap, r->lo), disp(m, ap, r->hi), m->params[ap].unit,
           r->n_scan);
  shm_csv_provenance(csv, "critical", ps, settings);
  for (size_t i = 0; i < n_notes; i++)
    shm_csv_comment(csv, "note: %s", notes[i]);
  if (sw)
    shm_csv_comment(csv, "sweep: %s (%s)", r->sweep.spec, m->params[sp].unit);
  shm_csv_comment(csv, "every value of %s where an eigenvalue crosses the imaginary axis; "
                       "omega in rad/s; n_unstable below/above: eigenvalues with Re > 0 "
                       "just below and above",
                  m->params[ap].name);
  const char *cols[7];
  size_t nc = 0;
  if (sw)
    cols[nc++] = m->params[sp].name;
  cols[nc++] = m->params[ap].name;
  cols[nc++] = "omega";
  cols[nc++] = "kind";
  cols[nc++] = "n_unstable_below";
  cols[nc++] = "n_unstable_above";
  cols[nc++] = "change";
  shm_csv_header(csv, nc, cols);
  for (size_t i = 0; i < r->n_values; i++) {
    if (r->status[i] != SHM_OK) {
      const char *msg = r->message[i] ? r->message[i] : shm_strerror(r->status[i]);
      if (sw)
        shm_csv_comment(csv, "%s = %.10g: failed: %s", m->params[sp].name,
                        disp(m, sp, r->sweep.value[i]), msg);
      else
        shm_csv_comment(csv, "failed: %s", msg);
      continue;
    }
    if (sw && r->first[i] == r->first[i + 1]) {
      char why[200];
      no_crossing_text(r, i, why, sizeof why);
      shm_csv_comment(csv, "%s = %.10g: %s", m->params[sp].name, disp(m, sp, r->sweep.value[i]),
                      why);
    }
    for (size_t j = r->first[i]; j < r->first[i + 1]; j++) {
      const shm_crossing *c = &r->crossing[j];
      if (sw)
        shm_csv_num(csv, disp(m, sp, r->sweep.value[i]));
      shm_csv_num(csv, disp(m, ap, c->value));
      shm_csv_num(csv, c->omega);
      shm_csv_str(csv, shm_boundary_kind_name(c->kind));
      shm_csv_int(csv, c->n_unstable_below);
      shm_csv_int(csv, c->n_unstable_above);
      shm_csv_str(csv, shm_crossing_change(c));
      shm_csv_end_row(csv);
    }
  }
  if (!sw && r->status[0] == SHM_OK && r->n_crossings == 0) {
    char why[200];
    no_crossing_text(r, 0, why, sizeof why);
    shm_csv_comment(csv, "%s", why);
  }
}

static void end_fields(shm_csv *csv, const shm_model *m, size_t pp, size_t qp, int iv,
                       const char *which, const shm_stable_end *e) {
  shm_csv_int(csv, iv);
  shm_csv_str(csv, which);
  shm_csv_num(csv, disp(m, qp, e->q));
  shm_csv_int(csv, e->critical);
  if (e->critical) {
    shm_csv_num(csv, disp(m, pp, e->p));
    shm_csv_num(csv, e->omega);
    shm_csv_str(csv, shm_boundary_kind_name(e->kind));
  } else {
    shm_csv_str(csv, "");
    shm_csv_str(csv, "");
    shm_csv_str(csv, "");
  }
  shm_csv_end_row(csv);
}

static void write_require(shm_csv *csv, const shm_critical_result *r, const shm_params *ps,
                          const char *const *notes, size_t n_notes) {
  const shm_model *m = ps->model;
  const size_t pp = r->require_param, qp = r->param;
  const char *pn = m->params[pp].name, *qn = m->params[qp].name;
  char settings[256];
  snprintf(settings, sizeof settings,
           "stable for every %s in [%.10g, %.10g] %s; %s searched in [%.10g, %.10g] %s; "
           "boundary scan %zux%zu",
           pn, disp(m, pp, r->require_lo), disp(m, pp, r->require_hi), m->params[pp].unit, qn,
           disp(m, qp, r->lo), disp(m, qp, r->hi), m->params[qp].unit, r->grid_nodes,
           r->grid_nodes);
  shm_csv_provenance(csv, "critical", ps, settings);
  for (size_t i = 0; i < n_notes; i++)
    shm_csv_comment(csv, "note: %s", notes[i]);
  for (size_t i = 0; i < r->n_intervals; i++) {
    const shm_stable_end *a = &r->interval[i].lo, *b = &r->interval[i].hi;
    char ta[160] = "the end of the search range", tb[160] = "the end of the search range";
    if (a->critical)
      snprintf(ta, sizeof ta, "critical at %s = %.10g", pn, disp(m, pp, a->p));
    if (b->critical)
      snprintf(tb, sizeof tb, "critical at %s = %.10g", pn, disp(m, pp, b->p));
    shm_csv_comment(csv, "stable for every %s in range when %.10g <= %s <= %.10g %s (lower end: "
                         "%s; upper end: %s)",
                    pn, disp(m, qp, a->q), qn, disp(m, qp, b->q), m->params[qp].unit, ta, tb);
  }
  if (r->n_intervals == 0)
    shm_csv_comment(csv, "no value of %s in the search range keeps the gear stable over the "
                         "whole range of %s",
                    qn, pn);
  if (r->friction_applies) {
    shm_csv_comment(csv, "dry friction: the intervals above are the linear answer, which ignores "
                         "the friction moment");
    if (isnan(r->friction_q))
      shm_csv_comment(csv, "friction-aware damping needed: not found (%s)", r->friction_note);
    else
      shm_csv_comment(csv, "friction-aware damping needed: %s %s %.10g %s: %s (row "
                           "'friction': critical_%s is where the cycles fold, kind 'fold')",
                      qn, m->roles && shm_model_role_binding(m, SHM_ROLE_TORSION_DAMPING)->sign < 0
                              ? "<=" : ">=",
                      disp(m, qp, r->friction_q), m->params[qp].unit, r->friction_note, pn);
  }
  char crit_p[80];
  snprintf(crit_p, sizeof crit_p, "critical_%s", pn);
  const char *cols[] = {"interval", "end", qn, "critical", crit_p, "omega", "kind"};
  shm_csv_header(csv, 7, cols);
  for (size_t i = 0; i < r->n_intervals; i++) {
    end_fields(csv, m, pp, qp, (int)(i + 1), "min", &r->interval[i].lo);
    end_fields(csv, m, pp, qp, (int)(i + 1), "max", &r->interval[i].hi);
  }
  if (r->friction_applies && !isnan(r->friction_q)) {
    const int up = shm_model_role_binding(m, SHM_ROLE_TORSION_DAMPING)->sign < 0;
    shm_csv_str(csv, "friction");
    shm_csv_str(csv, up ? "max" : "min");
    shm_csv_num(csv, disp(m, qp, r->friction_q));
    shm_csv_int(csv, 1);
    shm_csv_num(csv, disp(m, pp, r->require_hi));
    shm_csv_num(csv, r->friction_omega);
    shm_csv_str(csv, "fold");
    shm_csv_end_row(csv);
  }
}

shm_status shm_critical_write_csv(const shm_critical_result *r, const shm_params *ps,
                                  const char *const *notes, size_t n_notes, const char *path,
                                  shm_error *err) {
  shm_csv *csv = shm_csv_open(path, err);
  if (!csv)
    return err ? err->status : SHM_EIO;
  if (r->question == SHM_CRITICAL_REQUIRE_STABLE)
    write_require(csv, r, ps, notes, n_notes);
  else
    write_crossings(csv, r, ps, notes, n_notes);
  return shm_csv_close(csv, err);
}
