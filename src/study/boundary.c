/* boundary.c: the boundary study (shimmy/study_boundary.h): stability
 * boundaries in a parameter plane for each value of a family parameter.
 *
 * Numerical method: one shm_boundary_compute (boundary.h, the
 * parameter-space method) per family value, the family parameter held fixed;
 * the families run in parallel (threads or MPI ranks, distribute.h), each
 * sequential inside, so the numbers do not depend on the thread or rank
 * count. Closed form: the model's closed form in the
 * plane (model_ext.h) at evenly spaced x values, the points in parallel, each
 * stored in its slot and then compacted in x order. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "distribute.h"
#include "progress.h"
#include "shimmy/model_ext.h"
#include "shimmy/study_boundary.h"

shm_boundary_study_options shm_boundary_study_options_default(void) {
  shm_boundary_study_options o;
  memset(&o, 0, sizeof o);
  o.x = o.y = SHM_BOUNDARY_STUDY_UNSET;
  o.x_lo = o.x_hi = o.y_lo = o.y_hi = NAN;
  o.clip_open_ends = 1;
  o.family_param = SHM_BOUNDARY_STUDY_UNSET;
  o.closed_points = 401;
  shm_boundary_options_default(&o.trace);
  o.control = shm_study_control_default();
  return o;
}

int shm_boundary_clip_axis(const shm_model *m, size_t param, double *lo, double *hi) {
  const shm_param_info *pi = &m->params[param];
  const double dlo = shm_param_to_display(m, param, *lo);
  const double dhi = shm_param_to_display(m, param, *hi);
  const double shift = 1e-3 * (dhi - dlo);
  double nlo = dlo, nhi = dhi;
  if ((pi->flags & SHM_PARAM_LO_OPEN) && dlo == pi->lo)
    nlo = dlo + shift;
  if ((pi->flags & SHM_PARAM_HI_OPEN) && dhi == pi->hi)
    nhi = dhi - shift;
  *lo = shm_param_to_si(m, param, nlo);
  *hi = shm_param_to_si(m, param, nhi);
  return (nlo != dlo ? 1 : 0) | (nhi != dhi ? 2 : 0);
}

void shm_boundary_study_free(shm_boundary_study_result *r) {
  if (!r)
    return;
  for (size_t f = 0; r->family && f < r->n_family; f++) {
    shm_boundary_result_free(&r->family[f].trace);
    free(r->family[f].closed);
  }
  free(r->family);
  free(r);
}

/* The parameter playing `role`, for an unset axis. */
static shm_status axis_param(const shm_model *m, size_t given, shm_role role, const char *what,
                             size_t *out, shm_error *err) {
  if (given != SHM_BOUNDARY_STUDY_UNSET) {
    if (given >= m->n_params)
      return shm_error_set(err, SHM_EINVAL, "boundary: %s: parameter index %zu out of range "
                                            "(model %s has %zu)",
                           what, given, m->name, m->n_params);
    *out = given;
    return SHM_OK;
  }
  const long i = shm_model_role(m, role);
  if (i < 0)
    return shm_error_set(err, SHM_EINVAL,
                         "boundary: %s: model %s has no %s parameter to default to; name one",
                         what, m->name, shm_role_label(role));
  *out = (size_t)i;
  return SHM_OK;
}

/* The box end, or the default v -+ |v| (-1, 1 where v = 0). */
static double box_end(double given, double v, int upper) {
  if (!isnan(given))
    return given;
  if (v == 0.0)
    return upper ? 1.0 : -1.0;
  return upper ? v + fabs(v) : v - fabs(v);
}

static void clip_note(const shm_model *m, size_t i, int moved, double lo, double hi, char *note,
                      size_t len) {
  const shm_param_info *pi = &m->params[i];
  const int low = moved & 1;
  snprintf(note, len, "%s must be %s %g (%s); the box is clipped to %s = %.10g:%.10g", pi->name,
           low ? ">" : "<", low ? pi->lo : pi->hi, pi->unit, pi->name,
           shm_param_to_display(m, i, lo), shm_param_to_display(m, i, hi));
}

/* "NAME = VALUE" of family f, for messages ("" without a family). */
static void family_label(const shm_model *m, const shm_boundary_study_result *r, size_t f,
                         char *buf, size_t len) {
  if (r->family_param == SHM_BOUNDARY_STUDY_UNSET)
    buf[0] = '\0';
  else
    snprintf(buf, len, "%s = %.10g", m->params[r->family_param].name,
             shm_param_to_display(m, r->family_param, r->family[f].value));
}

/* Everything about the options that can be checked before any work; fills
 * the plane, box, notes and family values of r. */
static shm_status setup(const shm_params *ps, const shm_boundary_study_options *o,
                        shm_boundary_study_result *r, shm_error *err) {
  const shm_model *m = ps->model;
  shm_status st = axis_param(m, o->x, SHM_ROLE_SPEED, "x", &r->x, err);
  if (st == SHM_OK)
    st = axis_param(m, o->y, SHM_ROLE_TORSION_DAMPING, "y", &r->y, err);
  if (st != SHM_OK)
    return st;
  r->closed_form = o->closed_form != 0;
  const double vx = ps->value[r->x], vy = ps->value[r->y];
  double box[4] = {box_end(o->x_lo, vx, 0), box_end(o->x_hi, vx, 1), box_end(o->y_lo, vy, 0),
                   box_end(o->y_hi, vy, 1)};
  for (int k = 0; o->clip_open_ends && k < 2; k++) {
    const size_t i = k ? r->y : r->x;
    if (!(isfinite(box[2 * k]) && isfinite(box[2 * k + 1]) && box[2 * k] < box[2 * k + 1]))
      continue;
    const int moved = shm_boundary_clip_axis(m, i, &box[2 * k], &box[2 * k + 1]);
    if (moved)
      clip_note(m, i, moved, box[2 * k], box[2 * k + 1], r->note[k], sizeof r->note[k]);
  }
  r->x_lo = box[0];
  r->x_hi = box[1];
  r->y_lo = box[2];
  r->y_hi = box[3];
  shm_boundary_problem pb;
  memset(&pb, 0, sizeof pb);
  pb.ps = ps;
  pb.x = r->x;
  pb.y = r->y;
  pb.x_lo = box[0];
  pb.x_hi = box[1];
  pb.y_lo = box[2];
  pb.y_hi = box[3];
  st = shm_boundary_check(&pb, err);
  if (st != SHM_OK)
    return st;
  r->family_param = o->family_param;
  r->n_family = 1;
  if (o->family_param != SHM_BOUNDARY_STUDY_UNSET) {
    if (o->family_param >= m->n_params)
      return shm_error_set(err, SHM_EINVAL, "boundary: family: parameter index %zu out of range",
                           o->family_param);
    const char *name = m->params[o->family_param].name;
    if (o->family_param == r->x || o->family_param == r->y)
      return shm_error_set(err, SHM_EINVAL, "boundary: family: '%s' is already the %s axis", name,
                           o->family_param == r->x ? "x" : "y");
    if (o->n_family == 0 || !o->family)
      return shm_error_set(err, SHM_EINVAL, "boundary: family: no values of '%s'", name);
    if (o->n_family > SHM_BOUNDARY_STUDY_MAX_FAMILY)
      return shm_error_set(err, SHM_EINVAL, "boundary: family: at most %d values (%zu given)",
                           SHM_BOUNDARY_STUDY_MAX_FAMILY, o->n_family);
    for (size_t f = 0; f < o->n_family; f++) {
      shm_error e2;
      if (shm_param_check_value(m, o->family_param,
                                shm_param_to_display(m, o->family_param, o->family[f]),
                                &e2) != SHM_OK)
        return shm_error_set(err, SHM_ERANGE, "boundary: family value %zu: %s", f + 1, e2.msg);
    }
    r->n_family = o->n_family;
  }
  if (r->closed_form) {
    const shm_closed_boundary_plane *pl = shm_model_closed_boundary(m, r->x, r->y);
    if (!pl) {
      if (!m->ext || m->ext->n_closed_boundaries == 0)
        return shm_error_set(err, SHM_EINVAL,
                             "boundary: closed_form: model %s has no closed-form boundaries",
                             m->name);
      char planes[400] = "";
      for (size_t i = 0; i < m->ext->n_closed_boundaries; i++) {
        const shm_closed_boundary_plane *q = &m->ext->closed_boundaries[i];
        const long xi = shm_model_role(m, q->x), yi = shm_model_role(m, q->y);
        if (xi < 0 || yi < 0)
          continue;
        const size_t used = strlen(planes);
        snprintf(planes + used, sizeof planes - used, "%s(%s, %s)", used ? ", " : "",
                 m->params[xi].name, m->params[yi].name);
      }
      return shm_error_set(err, SHM_EINVAL,
                           "boundary: closed_form: model %s has closed forms only in the "
                           "(x, y) planes %s",
                           m->name, planes);
    }
    if (o->closed_points < 2)
      return shm_error_set(err, SHM_ERANGE, "boundary: closed_points: %zu, need at least 2",
                           o->closed_points);
    r->closed_formula = pl->formula;
  }
  r->family = calloc(r->n_family, sizeof *r->family);
  if (!r->family)
    return shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
  for (size_t f = 0; f < r->n_family; f++)
    r->family[f].value = r->family_param == SHM_BOUNDARY_STUDY_UNSET ? NAN : o->family[f];
  return SHM_OK;
}

typedef struct {
  const shm_params *ps;
  const shm_boundary_study_options *o;
  shm_boundary_study_result *r;
  shm_status *sts;
  shm_error *errs;
} family_job;

static void family_work(void *user, size_t f, void *slot) {
  (void)slot;
  const family_job *j = user;
  const shm_boundary_study_result *r = j->r;
  shm_boundary_problem pb;
  memset(&pb, 0, sizeof pb);
  pb.ps = j->ps;
  pb.x = r->x;
  pb.y = r->y;
  pb.x_lo = r->x_lo;
  pb.x_hi = r->x_hi;
  pb.y_lo = r->y_lo;
  pb.y_hi = r->y_hi;
  if (r->family_param != SHM_BOUNDARY_STUDY_UNSET) {
    pb.n_fixed = 1;
    pb.fixed[0] = r->family_param;
    pb.fixed_si[0] = r->family[f].value;
  }
  j->sts[f] = shm_boundary_compute(&pb, &j->o->trace, &r->family[f].trace, &j->errs[f]);
}

/* Family f's curves between MPI ranks: the counts, then each array. */
static void family_pack(void *user, size_t f, shm_dist_buf *b) {
  const family_job *j = user;
  const shm_boundary_result *t = &j->r->family[f].trace;
  shm_dist_put(b, &j->sts[f], sizeof j->sts[f]);
  shm_dist_put(b, &j->errs[f], sizeof j->errs[f]);
  shm_dist_put(b, t, sizeof *t); /* the counts and statistics; its pointers are not used */
  for (size_t i = 0; i < t->n_branches; i++) {
    shm_dist_put(b, &t->branch[i], sizeof t->branch[i]);
    shm_dist_put(b, t->branch[i].pt, t->branch[i].n * sizeof *t->branch[i].pt);
  }
  shm_dist_put(b, t->region, t->n_regions * sizeof *t->region);
  shm_dist_put(b, t->failure, t->n_failures * sizeof *t->failure);
  const size_t nodes = t->scan_nx * t->scan_ny;
  shm_dist_put(b, t->scan_x, t->scan_nx * sizeof *t->scan_x);
  shm_dist_put(b, t->scan_y, t->scan_ny * sizeof *t->scan_y);
  shm_dist_put(b, t->scan_n_unstable, nodes * sizeof *t->scan_n_unstable);
  shm_dist_put(b, t->scan_max_re, nodes * sizeof *t->scan_max_re);
}

/* An array of n elements of `size` read back (NULL if n is 0 or memory ran
 * out: then n is set to 0). */
static void *get_array(shm_dist_reader *in, size_t *n, size_t size) {
  void *a = *n && *n <= in->left / size ? malloc(*n * size) : NULL;
  if (!a)
    *n = 0;
  else
    shm_dist_get(in, a, *n * size);
  return a;
}

static void family_unpack(void *user, size_t f, shm_dist_reader *in) {
  const family_job *j = user;
  shm_boundary_result *t = &j->r->family[f].trace;
  shm_dist_get(in, &j->sts[f], sizeof j->sts[f]);
  shm_dist_get(in, &j->errs[f], sizeof j->errs[f]);
  shm_dist_get(in, t, sizeof *t);
  size_t nb = t->n_branches;
  t->branch = calloc(nb ? nb : 1, sizeof *t->branch);
  t->n_branches = 0;
  for (size_t i = 0; t->branch && i < nb; i++) {
    shm_boundary_branch *br = &t->branch[t->n_branches++];
    shm_dist_get(in, br, sizeof *br);
    br->pt = get_array(in, &br->n, sizeof *br->pt);
  }
  t->region = get_array(in, &t->n_regions, sizeof *t->region);
  t->failure = get_array(in, &t->n_failures, sizeof *t->failure);
  size_t nodes = t->scan_nx * t->scan_ny, nodes2 = nodes;
  t->scan_x = get_array(in, &t->scan_nx, sizeof *t->scan_x);
  t->scan_y = get_array(in, &t->scan_ny, sizeof *t->scan_y);
  t->scan_n_unstable = get_array(in, &nodes, sizeof *t->scan_n_unstable);
  t->scan_max_re = get_array(in, &nodes2, sizeof *t->scan_max_re);
  if (!t->branch || t->n_branches < nb || nodes < t->scan_nx * t->scan_ny ||
      nodes2 < t->scan_nx * t->scan_ny) {
    j->sts[f] = shm_error_set(&j->errs[f], SHM_ENOMEM, "out of memory for the curves");
    t->scan_nx = t->scan_ny = 0;
  }
}

static shm_status run_numerical(const shm_params *ps, const shm_boundary_study_options *o,
                                shm_boundary_study_result *r, shm_error *err) {
  const size_t nf = r->n_family;
  shm_error *errs = calloc(nf, sizeof *errs);
  shm_status *sts = calloc(nf, sizeof *sts);
  if (!errs || !sts) {
    free(errs);
    free(sts);
    return shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
  }
  shm_progress pr;
  shm_progress_begin(&pr, &o->control, nf);
  family_job job = {ps, o, r, sts, errs};
  const shm_dist_job dj = {.n = nf, .chunk = 1, .work = family_work, .user = &job,
                           .pack = family_pack, .unpack = family_unpack};
  shm_status st = shm_distribute(&dj, &pr, err);
  for (size_t f = 0; st == SHM_OK && f < nf; f++)
    if (sts[f] != SHM_OK) {
      char lab[128];
      family_label(ps->model, r, f, lab, sizeof lab);
      st = shm_error_set(err, sts[f], "boundary%s%s: %s", lab[0] ? " at " : "", lab,
                         errs[f].msg);
    }
  free(errs);
  free(sts);
  return st;
}

static shm_status run_closed(const shm_params *ps, const shm_boundary_study_options *o,
                             shm_boundary_study_result *r, shm_error *err) {
  const shm_model *m = ps->model;
  const shm_closed_boundary_plane *pl = shm_model_closed_boundary(m, r->x, r->y);
  const size_t np = o->closed_points, maxp = pl->max_points, nf = r->n_family;
  shm_closed_boundary_point *slot = malloc(np * maxp * sizeof *slot);
  size_t *count = malloc(np * sizeof *count);
  if (!slot || !count) {
    free(slot);
    free(count);
    return shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
  }
  shm_progress pr;
  shm_progress_begin(&pr, &o->control, nf * np);
  const int has_family = r->family_param != SHM_BOUNDARY_STUDY_UNSET;
  shm_status st = SHM_OK;
  for (size_t f = 0; f < nf && st == SHM_OK; f++) {
    const long lnp = (long)np;
#pragma omp parallel for schedule(static) num_threads(shm_progress_threads(&pr))
    for (long li = 0; li < lnp; li++) {
      count[li] = 0;
      if (shm_progress_cancelled(&pr))
        continue;
      const size_t i = (size_t)li;
      const double x = i + 1 == np ? r->x_hi
                                   : r->x_lo + (r->x_hi - r->x_lo) * (double)i / (double)(np - 1);
      const size_t idx[2] = {r->x, has_family ? r->family_param : r->x};
      const double val[2] = {x, has_family ? r->family[f].value : x};
      double p[SHM_MAX_PARAMS];
      shm_params_eval(ps, 2, idx, val, p);
      count[i] = pl->points(p, &slot[i * maxp]);
      shm_progress_step(&pr, 1);
    }
    if (shm_progress_cancelled(&pr))
      break;
    size_t n = 0;
    for (size_t i = 0; i < np; i++)
      n += count[i];
    shm_boundary_study_family *fam = &r->family[f];
    fam->closed = malloc((n ? n : 1) * sizeof *fam->closed);
    if (!fam->closed) {
      st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
      break;
    }
    for (size_t i = 0; i < np; i++) {
      const double x = i + 1 == np ? r->x_hi
                                   : r->x_lo + (r->x_hi - r->x_lo) * (double)i / (double)(np - 1);
      for (size_t q = 0; q < count[i]; q++) {
        const shm_closed_boundary_point *s = &slot[i * maxp + q];
        shm_boundary_closed_point *d = &fam->closed[fam->n_closed++];
        d->x = x;
        d->y = s->y;
        d->omega = s->omega;
        d->kind = s->real_root ? SHM_BOUNDARY_REAL : SHM_BOUNDARY_COMPLEX;
        d->branch = s->branch;
        d->valid = s->valid;
        d->in_box = s->y >= r->y_lo && s->y <= r->y_hi;
        d->note = s->note;
      }
    }
  }
  free(slot);
  free(count);
  const shm_status end = shm_progress_end(&pr, err);
  return st != SHM_OK ? st : end;
}

shm_status shm_boundary_study_run(const shm_params *ps, const shm_boundary_study_options *o,
                                  shm_boundary_study_result **out, shm_error *err) {
  if (!out)
    return shm_error_set(err, SHM_EINVAL, "boundary: no result pointer");
  *out = NULL;
  if (!ps || !ps->model || !o)
    return shm_error_set(err, SHM_EINVAL, "boundary: no parameter set or options");
  shm_boundary_study_result *r = calloc(1, sizeof *r);
  if (!r)
    return shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
  shm_status st = setup(ps, o, r, err);
  if (st == SHM_OK)
    st = r->closed_form ? run_closed(ps, o, r, err) : run_numerical(ps, o, r, err);
  if (st != SHM_OK) {
    shm_boundary_study_free(r);
    return st;
  }
  *out = r;
  return SHM_OK;
}
