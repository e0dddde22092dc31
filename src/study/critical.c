/* critical.c: the critical-values study (shimmy/study_critical.h), built on
 * the kernels of src/boundary/: shm_crossings_find for the crossings along
 * one parameter (at each value of an optional sweep, in parallel) and
 * shm_require_stable for the values of one parameter that keep the
 * equilibrium stable over the whole range of another. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "friction_damping.h"
#include "progress.h"
#include "si_value.h"
#include "shimmy/linear.h"
#include "shimmy/study_critical.h"

shm_critical_options shm_critical_options_default(void) {
  shm_critical_options o;
  memset(&o, 0, sizeof o);
  o.question = SHM_CRITICAL_CROSSINGS;
  o.param = SHM_CRITICAL_BY_ROLE;
  o.lo = o.hi = NAN;
  o.n_scan = 401;
  o.require_param = SHM_CRITICAL_BY_ROLE;
  o.require_lo = o.require_hi = NAN;
  o.grid_nodes = 41;
  o.control = shm_study_control_default();
  return o;
}

void shm_critical_free(shm_critical_result *r) {
  if (!r)
    return;
  shm_sweep_free(&r->sweep);
  if (r->message)
    for (size_t i = 0; i < r->n_values; i++)
      free(r->message[i]);
  free(r->message);
  free(r->status);
  free(r->n_unstable_throughout);
  free(r->first);
  free(r->crossing);
  free(r->interval);
  free(r);
}

const char *shm_crossing_change(const shm_crossing *c) {
  if (c->n_unstable_below == 0 && c->n_unstable_above > 0)
    return "stable->unstable";
  if (c->n_unstable_below > 0 && c->n_unstable_above == 0)
    return "unstable->stable";
  return "unstable->unstable";
}

/* v +- width max(|v|, 1) in display units, inside the valid range. */
static void search_range(const shm_params *ps, size_t param, double width, double *lo,
                         double *hi) {
  const shm_model *m = ps->model;
  const shm_param_info *pi = &m->params[param];
  const double v = shm_param_to_display(m, param, ps->value[param]);
  const double w = width * fmax(fabs(v), 1.0);
  double a = v - w, b = v + w;
  if (a < pi->lo || (a == pi->lo && (pi->flags & SHM_PARAM_LO_OPEN)))
    a = pi->lo + 1e-3 * (b - pi->lo);
  if (b > pi->hi || (b == pi->hi && (pi->flags & SHM_PARAM_HI_OPEN)))
    b = pi->hi - 1e-3 * (pi->hi - a);
  *lo = shm_param_to_si(m, param, a);
  *hi = shm_param_to_si(m, param, b);
}

void shm_critical_default_range(const shm_params *ps, size_t param, double *lo, double *hi) {
  search_range(ps, param, 10.0, lo, hi);
}

/* A parameter option: an index, or the model's parameter of `role`. */
static shm_status resolve_param(const shm_model *m, const char *what, size_t given,
                                shm_role role, size_t *param, shm_error *err) {
  if (given == SHM_CRITICAL_BY_ROLE) {
    const long i = shm_model_role(m, role);
    if (i < 0)
      return shm_error_set(err, SHM_EINVAL, "critical: %s: model %s has no %s parameter; give "
                                            "its index",
                           what, m->name, shm_role_label(role));
    *param = (size_t)i;
    return SHM_OK;
  }
  if (given >= m->n_params)
    return shm_error_set(err, SHM_EINVAL, "critical: %s = %zu: out of range (model %s has %zu "
                                          "parameters)",
                         what, given, m->name, m->n_params);
  *param = given;
  return SHM_OK;
}

/* A range option: both NAN for the default, else finite, lo < hi, valid. */
static shm_status resolve_range(const shm_params *ps, const char *what, size_t param, double lo,
                                double hi, double *lo_out, double *hi_out, shm_error *err) {
  const shm_model *m = ps->model;
  if (isnan(lo) && isnan(hi)) {
    shm_critical_default_range(ps, param, lo_out, hi_out);
    return SHM_OK;
  }
  if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
    return shm_error_set(err, SHM_ERANGE, "critical: %s: the range of %s is empty, inverted or "
                                          "not finite",
                         what, m->params[param].name);
  for (int k = 0; k < 2; k++) {
    shm_error e;
    if (shm_study_check_si(m, param, k ? hi : lo, &e) != SHM_OK)
      return shm_error_set(err, SHM_ERANGE, "critical: %s: %s", what, e.msg);
  }
  *lo_out = lo;
  *hi_out = hi;
  return SHM_OK;
}

static shm_status check_options(const shm_params *ps, const shm_critical_options *o,
                                shm_critical_result *r, shm_error *err) {
  const shm_model *m = ps->model;
  const int req = o->question == SHM_CRITICAL_REQUIRE_STABLE;
  if (o->question != SHM_CRITICAL_CROSSINGS && !req)
    return shm_error_set(err, SHM_EINVAL, "critical: question = %d: not a question",
                         (int)o->question);
  r->question = o->question;
  shm_status st = resolve_param(m, "param", o->param,
                                req ? SHM_ROLE_TORSION_DAMPING : SHM_ROLE_SPEED, &r->param, err);
  if (st == SHM_OK)
    st = resolve_range(ps, "lo, hi", r->param, o->lo, o->hi, &r->lo, &r->hi, err);
  if (st != SHM_OK)
    return st;
  if (req) {
    if (o->sweep.n > 0)
      return shm_error_set(err, SHM_EINVAL, "critical: a sweep does not combine with "
                                            "require-stable");
    st = resolve_param(m, "require_param", o->require_param, SHM_ROLE_SPEED, &r->require_param,
                       err);
    if (st == SHM_OK && r->require_param == r->param)
      st = shm_error_set(err, SHM_EINVAL, "critical: the required-stable range and the solved "
                                          "parameter name the same parameter '%s'",
                         m->params[r->param].name);
    if (st == SHM_OK)
      st = resolve_range(ps, "require_lo, require_hi", r->require_param, o->require_lo,
                         o->require_hi, &r->require_lo, &r->require_hi, err);
    if (st == SHM_OK && (o->grid_nodes < 3 || o->grid_nodes > 2000))
      st = shm_error_set(err, SHM_EINVAL, "critical: grid_nodes = %zu: expected 3 to 2000",
                         o->grid_nodes);
    r->grid_nodes = o->grid_nodes;
    return st;
  }
  if (o->n_scan < 2 || o->n_scan > 10000000)
    return shm_error_set(err, SHM_EINVAL, "critical: n_scan = %zu: expected 2 to 10000000",
                         o->n_scan);
  r->n_scan = o->n_scan;
  if (o->sweep.n == 0)
    return SHM_OK;
  const shm_sweep *sw = &o->sweep;
  if (sw->param >= m->n_params || !sw->value)
    return shm_error_set(err, SHM_EINVAL, "critical: sweep: %s", sw->value ? "parameter index "
                                                                             "out of range"
                                                                           : "no values");
  if (sw->param == r->param)
    return shm_error_set(err, SHM_EINVAL, "critical: the sweep and the solved parameter are "
                                          "both '%s'",
                         m->params[r->param].name);
  for (size_t i = 0; i < sw->n; i++) {
    shm_error e;
    if (shm_study_check_si(m, sw->param, sw->value[i], &e) != SHM_OK)
      return shm_error_set(err, SHM_ERANGE, "critical: sweep value %zu: %s", i + 1, e.msg);
  }
  r->has_sweep = 1;
  r->sweep = *sw;
  r->sweep.value = malloc(sw->n * sizeof *r->sweep.value);
  if (!r->sweep.value) {
    r->sweep.n = 0;
    return shm_error_set(err, SHM_ENOMEM, "critical: out of memory");
  }
  memcpy(r->sweep.value, sw->value, sw->n * sizeof *r->sweep.value);
  return SHM_OK;
}

static char *copy_text(const char *s) {
  const size_t n = strlen(s) + 1;
  char *c = malloc(n);
  if (c)
    memcpy(c, s, n);
  return c;
}

/* The eigenvalues with Re > 0 (and the real ones of them) at the middle of
 * the range, with the swept parameter (if any) at fsi. */
static void count_unstable(const shm_params *ps, const shm_critical_result *r, size_t fixed,
                           double fsi, size_t *n_unstable, size_t *n_real) {
  const shm_model *m = ps->model;
  const size_t n = m->n_states;
  double *p = malloc((m->n_params + 2 * n) * sizeof *p);
  if (!p)
    return;
  double *re = p + m->n_params, *im = re + n;
  const size_t idx[2] = {r->param, fixed};
  const double si[2] = {0.5 * (r->lo + r->hi), fsi};
  shm_params_eval(ps, r->has_sweep ? 2 : 1, idx, si, p);
  shm_error e;
  if (shm_linear_eig(m, p, re, im, &e) == SHM_OK)
    for (size_t j = 0; j < n; j++)
      if (re[j] > 0.0) {
        ++*n_unstable;
        *n_real += im[j] == 0.0;
      }
  free(p);
}

static shm_status run_crossings(const shm_params *ps, const shm_critical_options *o,
                                shm_critical_result *r, shm_error *err) {
  const size_t nv = r->has_sweep ? r->sweep.n : 1;
  r->n_values = nv;
  shm_crossing **cr = calloc(nv, sizeof *cr);
  size_t *ncr = calloc(nv, sizeof *ncr);
  r->status = calloc(nv, sizeof *r->status);
  r->message = calloc(nv, sizeof *r->message);
  r->first = calloc(nv + 1, sizeof *r->first);
  r->n_unstable_throughout = calloc(2 * nv, sizeof *r->n_unstable_throughout);
  if (!cr || !ncr || !r->status || !r->message || !r->first || !r->n_unstable_throughout) {
    free(cr);
    free(ncr);
    return shm_error_set(err, SHM_ENOMEM, "critical: out of memory");
  }
  shm_progress pr;
  shm_progress_begin(&pr, &o->control, nv);
  const long lnv = (long)nv;
#pragma omp parallel for schedule(dynamic) num_threads(shm_progress_threads(&pr))
  for (long i = 0; i < lnv; i++) {
    if (shm_progress_cancelled(&pr))
      continue;
    const size_t fixed = r->sweep.param;
    const double fsi = r->has_sweep ? r->sweep.value[i] : 0.0;
    shm_error e;
    r->status[i] = shm_crossings_find(ps, r->param, r->lo, r->hi, r->has_sweep ? 1 : 0, &fixed,
                                      &fsi, r->n_scan, &cr[i], &ncr[i], &e);
    if (r->status[i] != SHM_OK)
      r->message[i] = copy_text(e.msg);
    else if (ncr[i] == 0)
      count_unstable(ps, r, fixed, fsi, &r->n_unstable_throughout[i],
                     &r->n_unstable_throughout[nv + (size_t)i]);
    shm_progress_step(&pr, 1);
  }
  r->n_real_unstable_throughout = r->n_unstable_throughout + nv;
  shm_status st = shm_progress_end(&pr, err);
  size_t total = 0;
  for (size_t i = 0; i < nv; i++) {
    r->first[i] = total;
    total += ncr[i];
    r->n_failed += r->status[i] != SHM_OK;
  }
  r->first[nv] = total;
  if (st == SHM_OK && total > 0) {
    r->crossing = malloc(total * sizeof *r->crossing);
    if (!r->crossing)
      st = shm_error_set(err, SHM_ENOMEM, "critical: out of memory");
  }
  for (size_t i = 0; i < nv; i++) {
    if (st == SHM_OK && ncr[i])
      memcpy(r->crossing + r->first[i], cr[i], ncr[i] * sizeof *cr[i]);
    free(cr[i]);
  }
  free(cr);
  free(ncr);
  if (st == SHM_OK)
    r->n_crossings = total;
  return st;
}

static shm_status run_require(const shm_params *ps, const shm_critical_options *o,
                              shm_critical_result *r, shm_error *err) {
  shm_progress pr;
  shm_progress_begin(&pr, &o->control, 1);
  shm_boundary_options bo;
  shm_boundary_options_default(&bo);
  bo.scan_nx = bo.scan_ny = r->grid_nodes;
  shm_status st = shm_require_stable(ps, r->require_param, r->require_lo, r->require_hi,
                                     r->param, r->lo, r->hi, 0, NULL, NULL, &bo, &r->interval,
                                     &r->n_intervals, err);
  if (st != SHM_OK)
    return st;
  shm_progress_step(&pr, 1);
  return shm_progress_end(&pr, err);
}

/* Nothing to report: no interval that works, or no crossing at any value. */
static int found_nothing(const shm_critical_result *r) {
  if (r->question == SHM_CRITICAL_REQUIRE_STABLE)
    return r->n_intervals == 0;
  return r->n_crossings == 0 && r->n_failed == 0;
}

shm_status shm_critical_run(const shm_params *ps, const shm_critical_options *o,
                            shm_critical_result **out, shm_error *err) {
  *out = NULL;
  if (!ps || !o)
    return shm_error_set(err, SHM_EINVAL, "critical: %s is NULL", ps ? "the options" : "ps");
  shm_critical_result *r = calloc(1, sizeof *r);
  if (!r)
    return shm_error_set(err, SHM_ENOMEM, "critical: out of memory");
  shm_status st = check_options(ps, o, r, err);
  if (st == SHM_OK)
    st = r->question == SHM_CRITICAL_REQUIRE_STABLE ? run_require(ps, o, r, err)
                                                    : run_crossings(ps, o, r, err);
  /* The default search range found nothing: widen it tenfold, up to three
   * times (v +- 1e4 max(|v|, 1)), before saying so. */
  const int by_default = isnan(o->lo) && isnan(o->hi);
  for (double width = 100.0; st == SHM_OK && by_default && width <= 1e4 && found_nothing(r);
       width *= 10.0) {
    shm_critical_result *w = calloc(1, sizeof *w);
    if (!w) {
      st = shm_error_set(err, SHM_ENOMEM, "critical: out of memory");
      break;
    }
    st = check_options(ps, o, w, err);
    if (st == SHM_OK)
      search_range(ps, w->param, width, &w->lo, &w->hi);
    if (st == SHM_OK)
      st = w->question == SHM_CRITICAL_REQUIRE_STABLE ? run_require(ps, o, w, err)
                                                      : run_crossings(ps, o, w, err);
    if (st != SHM_OK) {
      shm_critical_free(w);
      break;
    }
    shm_critical_free(r);
    r = w;
  }
  if (st == SHM_OK && r->question == SHM_CRITICAL_REQUIRE_STABLE)
    critical_friction_damping(ps, r);
  if (st != SHM_OK) {
    shm_critical_free(r);
    return st;
  }
  *out = r;
  return SHM_OK;
}
