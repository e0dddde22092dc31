/* boundary_csv.c: the CSV of the boundary study (shimmy/study_boundary.h),
 * the file `shimmy boundary` writes: one row per point of every curve of
 * every family, display units, with the branches, regions, failures and
 * statistics as comment lines. */
#include <stdio.h>

#include "shimmy/csv.h"
#include "shimmy/study_boundary.h"

typedef struct {
  const shm_model *m;
  const shm_boundary_study_result *r;
} writer;

static int has_family(const writer *w) {
  return w->r->family_param != SHM_BOUNDARY_STUDY_UNSET;
}

static void family_label(const writer *w, size_t f, char *buf, size_t len) {
  if (!has_family(w)) {
    buf[0] = '\0';
    return;
  }
  snprintf(buf, len, "%s = %.10g", w->m->params[w->r->family_param].name,
           shm_param_to_display(w->m, w->r->family_param, w->r->family[f].value));
}

static void family_field(shm_csv *csv, const writer *w, size_t f) {
  if (has_family(w))
    shm_csv_num(csv, shm_param_to_display(w->m, w->r->family_param, w->r->family[f].value));
  else
    shm_csv_str(csv, "");
}

static void header(shm_csv *csv, const writer *w) {
  const char *cols[11];
  size_t n = 0;
  cols[n++] = "family";
  cols[n++] = "kind";
  cols[n++] = "branch";
  cols[n++] = "point";
  cols[n++] = w->m->params[w->r->x].name;
  cols[n++] = w->m->params[w->r->y].name;
  cols[n++] = "omega";
  if (w->r->closed_form) {
    cols[n++] = "valid";
    cols[n++] = "in_box";
    cols[n++] = "note";
  } else {
    cols[n++] = "normal_x";
    cols[n++] = "normal_y";
    cols[n++] = "n_unstable_lo";
    cols[n++] = "n_unstable_hi";
  }
  shm_csv_header(csv, n, cols);
}

static void box_comments(shm_csv *csv, const writer *w) {
  const shm_model *m = w->m;
  const shm_boundary_study_result *r = w->r;
  shm_csv_comment(csv, "box: %s in [%.10g, %.10g] %s, %s in [%.10g, %.10g] %s",
                  m->params[r->x].name, shm_param_to_display(m, r->x, r->x_lo),
                  shm_param_to_display(m, r->x, r->x_hi), m->params[r->x].unit,
                  m->params[r->y].name, shm_param_to_display(m, r->y, r->y_lo),
                  shm_param_to_display(m, r->y, r->y_hi), m->params[r->y].unit);
  for (int k = 0; k < 2; k++)
    if (r->note[k][0])
      shm_csv_comment(csv, "note: %s", r->note[k]);
  if (has_family(w)) {
    char list[600];
    size_t used = 0;
    list[0] = '\0';
    for (size_t f = 0; f < r->n_family && used + 40 < sizeof list; f++)
      used += (size_t)snprintf(list + used, sizeof list - used, "%s%.10g", f ? ", " : "",
                               shm_param_to_display(m, r->family_param, r->family[f].value));
    shm_csv_comment(csv, "family: %s = %s%s (%s)", m->params[r->family_param].name, list,
                    used + 40 >= sizeof list ? ", ..." : "", m->params[r->family_param].unit);
  }
}

/* "KIND curve at X = x, Y = y: REASON" of a curve that could not be followed. */
static void failure_text(const writer *w, const shm_boundary_failure *fl, char *buf,
                         size_t len) {
  const shm_model *m = w->m;
  const size_t xp = w->r->x, yp = w->r->y;
  snprintf(buf, len, "%s curve at %s = %.10g, %s = %.10g: %s", shm_boundary_kind_name(fl->kind),
           m->params[xp].name, shm_param_to_display(m, xp, fl->x), m->params[yp].name,
           shm_param_to_display(m, yp, fl->y), fl->reason);
}

static void numerical_comments(shm_csv *csv, const writer *w, size_t f) {
  const shm_model *m = w->m;
  const size_t xp = w->r->x, yp = w->r->y;
  const shm_boundary_result *res = &w->r->family[f].trace;
  char lab[128];
  family_label(w, f, lab, sizeof lab);
  const char *sep = lab[0] ? ", " : "";
  for (size_t b = 0; b < res->n_branches; b++) {
    const shm_boundary_branch *br = &res->branch[b];
    shm_csv_comment(csv, "%s%sbranch %zu (%s): %zu points, %s, ends: %s / %s", lab, sep, b + 1,
                    shm_boundary_kind_name(br->kind), br->n, br->closed ? "closed" : "open",
                    shm_boundary_end_name(br->end[0]), shm_boundary_end_name(br->end[1]));
  }
  for (size_t q = 0; q < res->n_regions; q++)
    shm_csv_comment(csv, "%s%sregion: %d unstable eigenvalue(s) around %s = %.6g, %s = %.6g "
                         "(%zu scan nodes)",
                    lab, sep, res->region[q].n_unstable, m->params[xp].name,
                    shm_param_to_display(m, xp, res->region[q].x), m->params[yp].name,
                    shm_param_to_display(m, yp, res->region[q].y), res->region[q].nodes);
  for (size_t q = 0; q < res->n_failures; q++) {
    char what[900];
    failure_text(w, &res->failure[q], what, sizeof what);
    shm_csv_comment(csv, "%s%scould not follow a %s", lab, sep, what);
  }
  shm_csv_comment(csv, "%s%sseeds %zu (duplicates %zu, neutral saddles %zu), %ld Jacobian "
                       "evaluations",
                  lab, sep, res->seeds, res->seeds_duplicate, res->seeds_neutral_saddle,
                  res->evaluations);
}

static void numerical(shm_csv *csv, const writer *w, const shm_params *ps,
                      const shm_boundary_study_options *o) {
  char settings[256];
  snprintf(settings, sizeof settings,
           "parameter-space method: bordered lambda = i*omega / lambda = 0, scan %zux%zu, "
           "pseudo-arclength step <= %g (box-scaled), newton_tol %g",
           o->trace.scan_nx, o->trace.scan_ny, o->trace.step_max, o->trace.newton_tol);
  shm_csv_provenance(csv, "boundary", ps, settings);
  box_comments(csv, w);
  shm_csv_comment(csv, "omega in rad/s (0 on real-root curves); normal_x, normal_y: unit "
                       "normal in box-scaled coordinates toward the side with more unstable "
                       "eigenvalues; n_unstable_lo/hi: eigenvalues with Re > 0 on the two "
                       "sides");
  for (size_t f = 0; f < w->r->n_family; f++)
    numerical_comments(csv, w, f);
  header(csv, w);
  for (size_t f = 0; f < w->r->n_family; f++) {
    const shm_boundary_result *res = &w->r->family[f].trace;
    for (size_t b = 0; b < res->n_branches; b++) {
      const shm_boundary_branch *br = &res->branch[b];
      for (size_t i = 0; i < br->n; i++) {
        const shm_boundary_point *pt = &br->pt[i];
        family_field(csv, w, f);
        shm_csv_str(csv, shm_boundary_kind_name(br->kind));
        shm_csv_int(csv, (long)(b + 1));
        shm_csv_int(csv, (long)(i + 1));
        shm_csv_num(csv, shm_param_to_display(w->m, w->r->x, pt->x));
        shm_csv_num(csv, shm_param_to_display(w->m, w->r->y, pt->y));
        shm_csv_num(csv, pt->omega);
        shm_csv_num(csv, pt->nx);
        shm_csv_num(csv, pt->ny);
        shm_csv_int(csv, pt->n_unstable_lo);
        shm_csv_int(csv, pt->n_unstable_hi);
        shm_csv_end_row(csv);
      }
    }
  }
}

/* The closed form's rows, numbered across the families. */
static void closed(shm_csv *csv, const writer *w, const shm_params *ps) {
  shm_csv_provenance(csv, "boundary", ps, w->r->closed_formula);
  box_comments(csv, w);
  shm_csv_comment(csv, "valid = 1 where a1 > 0 (omega = sqrt(a1)); valid = 0 marks the "
                       "spurious root (a2 a1 = a0 with a1 < 0: not a boundary)");
  header(csv, w);
  long row = 0;
  for (size_t f = 0; f < w->r->n_family; f++) {
    const shm_boundary_study_family *fam = &w->r->family[f];
    for (size_t i = 0; i < fam->n_closed; i++) {
      const shm_boundary_closed_point *pt = &fam->closed[i];
      family_field(csv, w, f);
      shm_csv_str(csv, shm_boundary_kind_name(pt->kind));
      shm_csv_int(csv, pt->branch);
      shm_csv_int(csv, ++row);
      shm_csv_num(csv, shm_param_to_display(w->m, w->r->x, pt->x));
      shm_csv_num(csv, shm_param_to_display(w->m, w->r->y, pt->y));
      shm_csv_num(csv, pt->omega);
      shm_csv_int(csv, pt->valid);
      shm_csv_int(csv, pt->in_box);
      shm_csv_str(csv, pt->note);
      shm_csv_end_row(csv);
    }
  }
}

shm_status shm_boundary_study_write_csv(const shm_boundary_study_result *r, const shm_params *ps,
                                        const shm_boundary_study_options *o, const char *path,
                                        shm_error *err) {
  if (!r || !ps || !ps->model || !o)
    return shm_error_set(err, SHM_EINVAL, "boundary CSV: no result, parameter set or options");
  shm_error local;
  shm_error *e = err ? err : &local;
  shm_csv *csv = shm_csv_open(path, e);
  if (!csv)
    return e->status;
  const writer w = {ps->model, r};
  if (r->closed_form)
    closed(csv, &w, ps);
  else
    numerical(csv, &w, ps, o);
  return shm_csv_close(csv, e);
}
