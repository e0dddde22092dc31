/* batch.c: many gears in one run (shimmy/study_batch.h): per gear the
 * critical speeds and max Re lambda over a speed range, the damping needed,
 * limit cycles at chosen speeds and the fold speed of dry friction; the
 * gears spread over threads or MPI ranks by distribute.h.
 *
 * The fold speed V_f is found by bisection on the predicate "the large
 * disturbance settles on a limit cycle at V" between a speed without (the
 * range's low end) and one with a cycle, halving until the bracket is
 * narrower than fold_tol; the reported V_f is the bracket's upper end (a
 * speed where a cycle was seen). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "distribute.h"
#include "progress.h"
#include "shimmy/boundary.h"
#include "shimmy/study_batch.h"
#include "shimmy/study_boundary.h"
#include "shimmy/study_critical.h"

shm_batch_options shm_batch_options_default(void) {
  shm_batch_options o;
  memset(&o, 0, sizeof o);
  o.speed_param = SHM_BATCH_BY_ROLE;
  o.damping_param = SHM_BATCH_BY_ROLE;
  o.lo = o.hi = NAN;
  o.require_lo = o.require_hi = NAN;
  o.damping_lo = o.damping_hi = NAN;
  o.n_scan = 401;
  o.grid_nodes = 41;
  o.cycles = shm_cycles_options_default();
  o.fold = 1;
  o.fold_tol = NAN;
  o.chunk = 1;
  o.control = shm_study_control_default();
  return o;
}

void shm_batch_free(shm_batch_result *r) {
  if (!r)
    return;
  free(r->gear);
  free(r);
}

static shm_status role_param(const shm_model *m, size_t given, shm_role role,
                             const char *what, size_t *out, shm_error *err) {
  if (given == SHM_BATCH_BY_ROLE) {
    const long i = shm_model_role(m, role);
    if (i < 0)
      return shm_error_set(err, SHM_EINVAL, "batch: %s: model %s has no %s parameter", what,
                           m->name, shm_role_label(role));
    *out = (size_t)i;
  } else if (given >= m->n_params) {
    return shm_error_set(err, SHM_EINVAL, "batch: %s: parameter index %zu out of range", what,
                         given);
  } else {
    *out = given;
  }
  return SHM_OK;
}

static shm_status check_range(const shm_model *m, size_t param, double lo, double hi,
                              const char *what, shm_error *err) {
  if (!(isfinite(lo) && isfinite(hi) && lo < hi))
    return shm_error_set(err, SHM_ERANGE, "batch: %s: the range %g ... %g is empty or not finite",
                         what, lo, hi);
  for (int k = 0; k < 2; k++)
    if (shm_param_check_value(m, param, shm_param_to_display(m, param, k ? hi : lo), err) !=
        SHM_OK) {
      char msg[sizeof err->msg];
      snprintf(msg, sizeof msg, "%s", err->msg);
      return shm_error_set(err, SHM_ERANGE, "batch: %s: %s", what, msg);
    }
  return SHM_OK;
}

/* The options checked and resolved into r. */
static shm_status resolve(const shm_params *ps, const shm_batch_options *o, shm_batch_result *r,
                          shm_error *err) {
  const shm_model *m = ps->model;
  if (o->n_gears == 0)
    return shm_error_set(err, SHM_EINVAL, "batch: n_gears: no gears");
  if (o->n_columns && (!o->column || !o->value))
    return shm_error_set(err, SHM_EINVAL, "batch: column, value: missing");
  for (size_t j = 0; j < o->n_columns; j++)
    if (o->column[j] >= m->n_params)
      return shm_error_set(err, SHM_EINVAL, "batch: column[%zu]: parameter index %zu out of "
                                            "range", j, o->column[j]);
  if (o->n_scan < 2 || o->n_scan > 10000000)
    return shm_error_set(err, SHM_EINVAL, "batch: n_scan: %zu is outside 2 ... 10000000",
                         o->n_scan);
  if (o->n_speeds > SHM_BATCH_MAX_SPEEDS)
    return shm_error_set(err, SHM_EINVAL, "batch: n_speeds: at most %d speeds",
                         SHM_BATCH_MAX_SPEEDS);
  if (o->chunk == 0)
    return shm_error_set(err, SHM_EINVAL, "batch: chunk: must be >= 1");
  if (o->first > o->n_gears)
    return shm_error_set(err, SHM_EINVAL, "batch: first: %zu is beyond the %zu gears", o->first,
                         o->n_gears);
  shm_status st = role_param(m, o->speed_param, SHM_ROLE_SPEED, "speed_param", &r->speed_param,
                             err);
  if (st != SHM_OK)
    return st;
  r->lo = o->lo;
  r->hi = o->hi;
  if (isnan(r->lo) && isnan(r->hi)) {
    r->lo = shm_param_to_si(m, r->speed_param, 0);
    r->hi = shm_param_to_si(m, r->speed_param, 200);
    shm_boundary_clip_axis(m, r->speed_param, &r->lo, &r->hi);
  }
  if ((st = check_range(m, r->speed_param, r->lo, r->hi, "lo, hi", err)) != SHM_OK)
    return st;
  r->n_scan = o->n_scan;
  r->require_stable = o->require_stable != 0;
  if (r->require_stable) {
    if ((st = role_param(m, o->damping_param, SHM_ROLE_TORSION_DAMPING, "damping_param",
                         &r->damping_param, err)) != SHM_OK)
      return st;
    if (r->damping_param == r->speed_param)
      return shm_error_set(err, SHM_EINVAL, "batch: damping_param: the speed parameter");
    if (o->grid_nodes < 3 || o->grid_nodes > 2000)
      return shm_error_set(err, SHM_EINVAL, "batch: grid_nodes: %zu is outside 3 ... 2000",
                           o->grid_nodes);
    r->grid_nodes = o->grid_nodes;
    r->require_lo = isnan(o->require_lo) ? r->lo : o->require_lo;
    r->require_hi = isnan(o->require_hi) ? r->hi : o->require_hi;
    if ((st = check_range(m, r->speed_param, r->require_lo, r->require_hi,
                          "require_lo, require_hi", err)) != SHM_OK)
      return st;
    r->damping_lo = o->damping_lo;
    r->damping_hi = o->damping_hi;
    if (isnan(r->damping_lo) && isnan(r->damping_hi))
      shm_critical_default_range(ps, r->damping_param, &r->damping_lo, &r->damping_hi);
    if ((st = check_range(m, r->damping_param, r->damping_lo, r->damping_hi,
                          "damping_lo, damping_hi", err)) != SHM_OK)
      return st;
  }
  r->n_speeds = o->n_speeds;
  for (size_t j = 0; j < o->n_speeds; j++) {
    r->speed[j] = o->speed[j];
    if (shm_param_check_value(m, r->speed_param,
                              shm_param_to_display(m, r->speed_param, o->speed[j]), err) !=
        SHM_OK) {
      char msg[sizeof err->msg];
      snprintf(msg, sizeof msg, "%s", err->msg);
      return shm_error_set(err, SHM_ERANGE, "batch: speed[%zu]: %s", j, msg);
    }
  }
  const long fr = shm_model_role(m, SHM_ROLE_FRICTION_MOMENT);
  r->has_friction = fr >= 0 && o->fold;
  r->friction_param = fr >= 0 ? (size_t)fr : 0;
  r->fold_tol = isnan(o->fold_tol) ? 1e-3 * (r->hi - r->lo) : o->fold_tol;
  if (!(r->fold_tol > 0))
    return shm_error_set(err, SHM_ERANGE, "batch: fold_tol: must be > 0");
  const long sec = o->cycles.section_state >= 0 ? o->cycles.section_state
                                                : shm_model_role(m, SHM_ROLE_TORSION_ANGLE);
  r->section_state = sec >= 0 ? (size_t)sec : 0;
  return SHM_OK;
}

typedef struct {
  const shm_params *ps;
  const shm_batch_options *o;
  shm_batch_result *r;
} batch_job;

/* Copy an error into the gear (status, message with a prefix). */
static void gear_fail(shm_batch_gear *g, shm_status st, const char *prefix, const char *msg) {
  g->status = st;
  snprintf(g->message, sizeof g->message, "%s%s", prefix, msg);
}

/* Cycles at the speeds v[n] from the starts asked; NULL on failure (err). */
static shm_cycles_result *cycles_at(const shm_params *q, const shm_batch_options *o, size_t speed,
                                    const double *v, size_t n, int starts, shm_error *err) {
  shm_cycles_options c = o->cycles;
  c.n_sweeps = 1;
  memset(&c.sweep[0], 0, sizeof c.sweep[0]);
  c.sweep[0].param = speed;
  c.sweep[0].n = n;
  c.sweep[0].value = (double *)v;
  c.starts = starts;
  c.on_point = NULL;
  c.control = shm_study_control_default();
  c.control.threads = 1;
  shm_cycles_result *cr = NULL;
  if (shm_cycles_run(q, &c, &cr, err) != SHM_OK)
    return NULL;
  return cr;
}

/* 1: the large start settles on a cycle at v; 0: not; -1: failed (err). */
static int cycle_at(const shm_params *q, const shm_batch_options *o, size_t speed, double v,
                    shm_error *err) {
  shm_cycles_result *cr = cycles_at(q, o, speed, &v, 1, SHM_CYCLES_START_LARGE, err);
  if (!cr)
    return -1;
  int res = cr->status[0] != SHM_OK ? -1 : cr->outcome[0] == SHM_SETTLE_CYCLE;
  if (res < 0)
    shm_error_set(err, cr->status[0], "%s", cr->message[0] ? cr->message[0] : "failed");
  shm_cycles_free(cr);
  return res;
}

static void fold_speed(const shm_params *q, const shm_batch_options *o, const shm_batch_result *r,
                       shm_batch_gear *g) {
  shm_error e;
  double cand[SHM_BATCH_MAX_SPEEDS + 2];
  size_t nc = 0;
  double best = INFINITY; /* the lowest chosen speed with a cycle from the large start */
  for (size_t j = 0; j < r->n_speeds; j++)
    if (g->outcome[j][1] == SHM_SETTLE_CYCLE && g->cycle_status[j][1] == SHM_OK &&
        r->speed[j] < best)
      best = r->speed[j];
  if (isfinite(best))
    cand[nc++] = best;
  if (!isnan(g->v_crit))
    cand[nc++] = fmin(g->v_crit + 0.01 * (r->hi - r->lo), r->hi);
  cand[nc++] = r->hi;
  double hi = NAN;
  for (size_t k = 0; k < nc && isnan(hi); k++) {
    const int c = k == 0 && isfinite(best) ? 1 : cycle_at(q, o, r->speed_param, cand[k], &e);
    if (c < 0) {
      snprintf(g->fold_note, sizeof g->fold_note, "failed: %s", e.msg);
      return;
    }
    if (c)
      hi = cand[k];
  }
  if (isnan(hi)) {
    snprintf(g->fold_note, sizeof g->fold_note, "no cycle found up to the range's end");
    return;
  }
  double lo = r->lo;
  const int c0 = cycle_at(q, o, r->speed_param, lo, &e);
  if (c0 < 0) {
    snprintf(g->fold_note, sizeof g->fold_note, "failed: %s", e.msg);
    return;
  }
  if (c0) {
    g->fold_speed = lo;
    snprintf(g->fold_note, sizeof g->fold_note, "a cycle at the range's low end");
    return;
  }
  while (hi - lo > r->fold_tol) {
    const double mid = 0.5 * (lo + hi);
    const int c = cycle_at(q, o, r->speed_param, mid, &e);
    if (c < 0) {
      snprintf(g->fold_note, sizeof g->fold_note, "failed: %s", e.msg);
      return;
    }
    if (c)
      hi = mid;
    else
      lo = mid;
  }
  g->fold_speed = hi;
}

static void run_gear(void *user, size_t i, void *slot) {
  const batch_job *job = user;
  const shm_batch_options *o = job->o;
  const shm_batch_result *r = job->r;
  const shm_model *m = job->ps->model;
  shm_batch_gear *g = slot;
  memset(g, 0, sizeof *g);
  g->computed = 1;
  g->v_crit = g->omega_crit = g->max_re = g->max_re_speed = NAN;
  g->damping_min = g->damping_max = g->damping_min_speed = g->damping_max_speed = NAN;
  g->fold_speed = NAN;
  for (size_t j = 0; j < SHM_BATCH_MAX_SPEEDS; j++)
    for (int s = 0; s < 2; s++)
      g->amp[j][s] = g->omega[j][s] = NAN;
  if (o->reject && o->reject[i]) {
    gear_fail(g, SHM_EPARSE, "", o->reject[i]);
    return;
  }
  shm_error e;
  shm_params *q = shm_params_clone(job->ps, &e);
  if (!q) {
    gear_fail(g, e.status, "", e.msg);
    return;
  }
  for (size_t j = 0; j < o->n_columns; j++) {
    const double v = o->value[i * o->n_columns + j];
    if (isnan(v))
      continue;
    if (shm_params_set(q, m->params[o->column[j]].name, v, "gears", &e) != SHM_OK) {
      char prefix[120];
      snprintf(prefix, sizeof prefix, "column %s: ", m->params[o->column[j]].name);
      gear_fail(g, e.status, prefix, e.msg);
      goto done;
    }
  }
  if (shm_params_finish(q, &e) != SHM_OK) {
    gear_fail(g, e.status, "", e.msg);
    goto done;
  }
  /* critical speeds */
  shm_crossing *cr = NULL;
  size_t ncr = 0;
  if (shm_crossings_find(q, r->speed_param, r->lo, r->hi, 0, NULL, NULL, r->n_scan, &cr, &ncr,
                         &e) != SHM_OK) {
    gear_fail(g, e.status, "critical speeds: ", e.msg);
    goto done;
  }
  g->n_crossings = ncr;
  for (size_t k = 0; k < ncr; k++) {
    if (k < SHM_BATCH_MAX_CROSSINGS) {
      g->crossing[k] = cr[k].value;
      g->crossing_omega[k] = cr[k].omega;
      g->crossing_below[k] = cr[k].n_unstable_below;
      g->crossing_above[k] = cr[k].n_unstable_above;
    }
    if (isnan(g->v_crit) && cr[k].n_unstable_above > cr[k].n_unstable_below) {
      g->v_crit = cr[k].value;
      g->omega_crit = cr[k].omega;
    }
    if (cr[k].n_unstable_below > 0 || cr[k].n_unstable_above > 0)
      g->unstable = 1;
  }
  free(cr);
  /* the largest Re lambda on the scan */
  double p[SHM_MAX_PARAMS];
  for (size_t k = 0; k < r->n_scan; k++) {
    const double v = r->lo + (r->hi - r->lo) * (double)k / (double)(r->n_scan - 1);
    shm_params_eval(q, 1, &r->speed_param, &v, p);
    int nu = 0;
    double mre = NAN;
    if (shm_unstable_count(m, p, &nu, &mre, &e) != SHM_OK) {
      gear_fail(g, e.status, "eigenvalues: ", e.msg);
      goto done;
    }
    if (isnan(g->max_re) || mre > g->max_re) {
      g->max_re = mre;
      g->max_re_speed = v;
    }
  }
  if (g->max_re > 0)
    g->unstable = 1;
  /* damping needed */
  if (r->require_stable) {
    shm_boundary_options bo;
    shm_boundary_options_default(&bo);
    bo.scan_nx = bo.scan_ny = r->grid_nodes;
    shm_stable_interval *iv = NULL;
    size_t niv = 0;
    if (shm_require_stable(q, r->speed_param, r->require_lo, r->require_hi, r->damping_param,
                           r->damping_lo, r->damping_hi, 0, NULL, NULL, &bo, &iv, &niv,
                           &e) != SHM_OK) {
      gear_fail(g, e.status, "damping needed: ", e.msg);
      goto done;
    }
    g->n_intervals = niv;
    if (niv) {
      g->damping_min = iv[0].lo.q;
      g->damping_max = iv[0].hi.q;
      g->damping_min_critical = iv[0].lo.critical;
      g->damping_max_critical = iv[0].hi.critical;
      if (iv[0].lo.critical)
        g->damping_min_speed = iv[0].lo.p;
      if (iv[0].hi.critical)
        g->damping_max_speed = iv[0].hi.p;
    }
    free(iv);
  }
  /* cycles at the chosen speeds */
  if (r->n_speeds) {
    shm_cycles_result *cy =
        cycles_at(q, o, r->speed_param, r->speed, r->n_speeds, SHM_CYCLES_START_BOTH, &e);
    if (!cy) {
      gear_fail(g, e.status, "cycles: ", e.msg);
      goto done;
    }
    for (size_t j = 0; j < r->n_speeds; j++) {
      for (int s = 0; s < 2; s++) {
        const size_t row = j * 2 + (size_t)s;
        g->cycle_status[j][s] = cy->status[row];
        g->outcome[j][s] = cy->outcome[row];
        if (cy->status[row] == SHM_OK) {
          g->amp[j][s] = cy->section_amp[row];
          g->omega[j][s] = cy->omega[row];
        }
      }
      g->bistable[j] = cy->bistable[j * 2];
    }
    shm_cycles_free(cy);
  }
  /* fold */
  g->fold_applies = r->has_friction && q->value[r->friction_param] > 0;
  if (g->fold_applies)
    fold_speed(q, o, r, g);
done:
  shm_params_destroy(q);
}

static int emit_gear(void *user, size_t i) {
  const batch_job *job = user;
  return job->o->on_gear ? job->o->on_gear(job->o->point_user, job->r, i) : 0;
}

shm_status shm_batch_run(const shm_params *ps, const shm_batch_options *o,
                         shm_batch_result **out, shm_error *err) {
  *out = NULL;
  shm_batch_result *r = calloc(1, sizeof *r);
  if (!r)
    return shm_error_set(err, SHM_ENOMEM, "batch: out of memory");
  shm_status st = resolve(ps, o, r, err);
  if (st == SHM_OK && !(r->gear = calloc(o->n_gears, sizeof *r->gear)))
    st = shm_error_set(err, SHM_ENOMEM, "batch: out of memory (%zu gears)", o->n_gears);
  if (st != SHM_OK) {
    shm_batch_free(r);
    return st;
  }
  r->n_gears = o->n_gears;
  batch_job job = {ps, o, r};
  const shm_dist_job dj = {.n = o->n_gears, .first = o->first, .chunk = o->chunk,
                           .base = r->gear, .slot_size = sizeof *r->gear, .work = run_gear,
                           .done = emit_gear, .user = &job};
  shm_progress pr;
  shm_progress_begin(&pr, &o->control, o->n_gears - o->first);
  st = shm_distribute(&dj, &pr, err);
  if (st != SHM_OK) {
    shm_batch_free(r);
    return st;
  }
  for (size_t i = 0; i < r->n_gears; i++)
    if (r->gear[i].computed && r->gear[i].status != SHM_OK)
      r->n_failed++;
  *out = r;
  return SHM_OK;
}
