/* eig.c: the eigenvalue study (shimmy/study_eig.h): the eigenvalues of the
 * Jacobian at the equilibrium (shm_linear_eig, or with the modes
 * shm_linear_modes) at every point of a grid of up to two parameter sweeps,
 * the points in parallel on threads or MPI ranks (distribute.h); their
 * damping ratios zeta = -Re lambda / |lambda| and frequencies
 * f = Im lambda / (2 pi); then the modes tracked across the grid
 * (eig_track.c). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "distribute.h"
#include "eig_track.h"
#include "progress.h"
#include "si_value.h"
#include "shimmy/linear.h"
#include "shimmy/study_eig.h"

shm_eig_sweep_options shm_eig_sweep_options_default(void) {
  shm_eig_sweep_options o;
  memset(&o, 0, sizeof o);
  o.control = shm_study_control_default();
  return o;
}

void shm_eig_sweep_free(shm_eig_sweep_result *r) {
  if (!r)
    return;
  for (size_t s = 0; s < r->n_sweeps; s++)
    shm_sweep_free(&r->sweep[s]);
  if (r->message)
    for (size_t k = 0; k < r->n_points; k++)
      free(r->message[k]);
  free(r->message);
  free(r->value);
  free(r->re);
  free(r->im);
  free(r->max_re);
  free(r->stable);
  free(r->n_unstable);
  free(r->status);
  free(r->zeta);
  free(r->freq);
  free(r->part);
  free(r->shape_re);
  free(r->shape_im);
  free(r->track);
  free(r->mac);
  free(r);
}

static shm_status check_options(const shm_model *m, const shm_eig_sweep_options *o,
                                size_t *n_points, shm_error *err) {
  if (o->n_sweeps > SHM_EIG_MAX_SWEEPS)
    return shm_error_set(err, SHM_EINVAL, "eig: n_sweeps = %zu: at most %d sweeps", o->n_sweeps,
                         SHM_EIG_MAX_SWEEPS);
  size_t n = 1;
  int overflow = 0;
  for (size_t s = 0; s < o->n_sweeps; s++) {
    const shm_sweep *sw = &o->sweep[s];
    if (sw->param >= m->n_params)
      return shm_error_set(err, SHM_EINVAL, "eig: sweep[%zu]: parameter index %zu out of range "
                                            "(model %s has %zu)",
                           s, sw->param, m->name, m->n_params);
    if (sw->n == 0 || !sw->value)
      return shm_error_set(err, SHM_EINVAL, "eig: sweep[%zu] (%s) has no values", s,
                           m->params[sw->param].name);
    for (size_t i = 0; i < sw->n; i++) {
      shm_error e;
      if (shm_study_check_si(m, sw->param, sw->value[i], &e) != SHM_OK)
        return shm_error_set(err, SHM_ERANGE, "eig: sweep[%zu] value %zu: %s", s, i + 1, e.msg);
    }
    if (n > SIZE_MAX / sw->n)
      overflow = 1;
    else
      n *= sw->n;
  }
  if (o->n_sweeps == 2 && o->sweep[0].param == o->sweep[1].param)
    return shm_error_set(err, SHM_EINVAL, "eig: the two sweeps name the same parameter '%s'",
                         m->params[o->sweep[0].param].name);
  if (overflow || n > SHM_EIG_SWEEP_MAX_POINTS) {
    if (overflow)
      return shm_error_set(err, SHM_ERANGE, "eig: too many points (at most %d)",
                           SHM_EIG_SWEEP_MAX_POINTS);
    return shm_error_set(err, SHM_ERANGE, "eig: %zu points is too many (at most %d)", n,
                         SHM_EIG_SWEEP_MAX_POINTS);
  }
  if (o->modes && n > SHM_EIG_MODES_MAX_ENTRIES / (m->n_states * m->n_states))
    return shm_error_set(err, SHM_ERANGE, "eig: modes at %zu points of %zu states is too many "
                                          "(at most %d values points x states^2)",
                         n, m->n_states, SHM_EIG_MODES_MAX_ENTRIES);
  *n_points = n;
  return SHM_OK;
}

static shm_status copy_sweep(const shm_sweep *from, shm_sweep *to) {
  *to = *from;
  to->value = malloc(from->n * sizeof *to->value);
  if (!to->value) {
    to->n = 0;
    return SHM_ENOMEM;
  }
  memcpy(to->value, from->value, from->n * sizeof *to->value);
  return SHM_OK;
}

static shm_eig_sweep_result *result_alloc(const shm_eig_sweep_options *o, size_t np,
                                          size_t ns) {
  shm_eig_sweep_result *r = calloc(1, sizeof *r);
  if (!r)
    return NULL;
  r->n_points = np;
  r->n_states = ns;
  int ok = 1;
  for (size_t s = 0; s < o->n_sweeps && ok; s++) {
    ok = copy_sweep(&o->sweep[s], &r->sweep[s]) == SHM_OK;
    r->n_sweeps = s + 1;
  }
  /* zeros: the points another rank computed (distribute.h) */
  r->value = calloc(o->n_sweeps ? np * o->n_sweeps : 1, sizeof *r->value);
  r->re = calloc(np * ns, sizeof *r->re);
  r->im = calloc(np * ns, sizeof *r->im);
  r->max_re = calloc(np, sizeof *r->max_re);
  r->stable = calloc(np, sizeof *r->stable);
  r->n_unstable = calloc(np, sizeof *r->n_unstable);
  r->status = calloc(np, sizeof *r->status);
  r->message = calloc(np, sizeof *r->message);
  r->zeta = calloc(np * ns, sizeof *r->zeta);
  r->freq = calloc(np * ns, sizeof *r->freq);
  if (o->modes) {
    r->has_modes = 1;
    r->part = calloc(np * ns * ns, sizeof *r->part);
    r->shape_re = calloc(np * ns * ns, sizeof *r->shape_re);
    r->shape_im = calloc(np * ns * ns, sizeof *r->shape_im);
    r->track = malloc(np * ns * sizeof *r->track);
    r->mac = malloc(np * ns * sizeof *r->mac);
    ok = ok && r->part && r->shape_re && r->shape_im && r->track && r->mac;
  }
  if (!ok || !r->value || !r->re || !r->im || !r->max_re || !r->stable || !r->n_unstable ||
      !r->status || !r->message || !r->zeta || !r->freq) {
    shm_eig_sweep_free(r);
    return NULL;
  }
  return r;
}

/* Point k: its parameter values, eigenvalues and summary. */
static void eig_point(const shm_params *ps, shm_eig_sweep_result *r, size_t k) {
  const size_t ns = r->n_states, nsw = r->n_sweeps;
  size_t idx[SHM_EIG_MAX_SWEEPS];
  double si[SHM_EIG_MAX_SWEEPS], p[SHM_MAX_PARAMS];
  shm_sweep_grid_point(r->sweep, nsw, k, idx, si);
  for (size_t s = 0; s < nsw; s++)
    r->value[k * nsw + s] = si[s];
  shm_params_eval(ps, nsw, idx, si, p);
  double *re = r->re + k * ns, *im = r->im + k * ns;
  shm_error e;
  if (r->has_modes)
    r->status[k] = shm_linear_modes(ps->model, p, re, im, r->part + k * ns * ns,
                                    r->shape_re + k * ns * ns, r->shape_im + k * ns * ns, &e);
  else
    r->status[k] = shm_linear_eig(ps->model, p, re, im, &e);
  if (r->status[k] != SHM_OK) {
    for (size_t i = 0; i < ns; i++)
      re[i] = im[i] = r->zeta[k * ns + i] = r->freq[k * ns + i] = NAN;
    if (r->has_modes)
      for (size_t i = 0; i < ns * ns; i++)
        r->part[k * ns * ns + i] = r->shape_re[k * ns * ns + i] =
            r->shape_im[k * ns * ns + i] = NAN;
    r->max_re[k] = NAN;
    r->stable[k] = r->n_unstable[k] = 0;
    const size_t len = strlen(e.msg) + 1;
    r->message[k] = malloc(len);
    if (r->message[k])
      memcpy(r->message[k], e.msg, len);
    return;
  }
  int unstable = 0;
  for (size_t i = 0; i < ns; i++) {
    unstable += re[i] > 0.0;
    const double mag = hypot(re[i], im[i]);
    r->zeta[k * ns + i] = mag > 0.0 ? -re[i] / mag : NAN;
    r->freq[k * ns + i] = im[i] / (2.0 * M_PI);
  }
  r->max_re[k] = re[0];
  r->stable[k] = re[0] < 0.0;
  r->n_unstable[k] = unstable;
}

typedef struct {
  const shm_params *ps;
  shm_eig_sweep_result *r;
} eig_job;

static void eig_work(void *user, size_t k, void *slot) {
  (void)slot;
  const eig_job *j = user;
  eig_point(j->ps, j->r, k);
}

/* Point k's results between MPI ranks, in the order of the fields. */
static void eig_pack(void *user, size_t k, shm_dist_buf *b) {
  const shm_eig_sweep_result *r = ((const eig_job *)user)->r;
  const size_t ns = r->n_states, nsw = r->n_sweeps;
  shm_dist_put(b, &r->value[k * nsw], nsw * sizeof *r->value);
  shm_dist_put(b, &r->re[k * ns], ns * sizeof *r->re);
  shm_dist_put(b, &r->im[k * ns], ns * sizeof *r->im);
  shm_dist_put(b, &r->max_re[k], sizeof *r->max_re);
  shm_dist_put(b, &r->stable[k], sizeof *r->stable);
  shm_dist_put(b, &r->n_unstable[k], sizeof *r->n_unstable);
  shm_dist_put(b, &r->status[k], sizeof *r->status);
  shm_dist_put(b, &r->zeta[k * ns], ns * sizeof *r->zeta);
  shm_dist_put(b, &r->freq[k * ns], ns * sizeof *r->freq);
  if (r->has_modes) {
    shm_dist_put(b, &r->part[k * ns * ns], ns * ns * sizeof *r->part);
    shm_dist_put(b, &r->shape_re[k * ns * ns], ns * ns * sizeof *r->shape_re);
    shm_dist_put(b, &r->shape_im[k * ns * ns], ns * ns * sizeof *r->shape_im);
  }
  shm_dist_put_str(b, r->message[k]);
}

static void eig_unpack(void *user, size_t k, shm_dist_reader *in) {
  shm_eig_sweep_result *r = ((eig_job *)user)->r;
  const size_t ns = r->n_states, nsw = r->n_sweeps;
  shm_dist_get(in, &r->value[k * nsw], nsw * sizeof *r->value);
  shm_dist_get(in, &r->re[k * ns], ns * sizeof *r->re);
  shm_dist_get(in, &r->im[k * ns], ns * sizeof *r->im);
  shm_dist_get(in, &r->max_re[k], sizeof *r->max_re);
  shm_dist_get(in, &r->stable[k], sizeof *r->stable);
  shm_dist_get(in, &r->n_unstable[k], sizeof *r->n_unstable);
  shm_dist_get(in, &r->status[k], sizeof *r->status);
  shm_dist_get(in, &r->zeta[k * ns], ns * sizeof *r->zeta);
  shm_dist_get(in, &r->freq[k * ns], ns * sizeof *r->freq);
  if (r->has_modes) {
    shm_dist_get(in, &r->part[k * ns * ns], ns * ns * sizeof *r->part);
    shm_dist_get(in, &r->shape_re[k * ns * ns], ns * ns * sizeof *r->shape_re);
    shm_dist_get(in, &r->shape_im[k * ns * ns], ns * ns * sizeof *r->shape_im);
  }
  r->message[k] = shm_dist_get_str(in);
}

/* Points per MPI request: a point costs microseconds. */
#define EIG_CHUNK 256

shm_status shm_eig_sweep_run(const shm_params *ps, const shm_eig_sweep_options *o,
                             shm_eig_sweep_result **out, shm_error *err) {
  *out = NULL;
  if (!ps || !o)
    return shm_error_set(err, SHM_EINVAL, "eig: %s is NULL", ps ? "the options" : "ps");
  const shm_model *m = ps->model;
  size_t np = 0;
  shm_status st = check_options(m, o, &np, err);
  if (st != SHM_OK)
    return st;
  shm_eig_sweep_result *r = result_alloc(o, np, m->n_states);
  if (!r)
    return shm_error_set(err, SHM_ENOMEM, "eig: out of memory for %zu points", np);
  shm_progress pr;
  shm_progress_begin(&pr, &o->control, np);
  eig_job job = {ps, r};
  const shm_dist_job dj = {.n = np, .chunk = EIG_CHUNK, .work = eig_work, .user = &job,
                           .pack = eig_pack, .unpack = eig_unpack, .even = 1};
  st = shm_distribute(&dj, &pr, err);
  if (st != SHM_OK) {
    shm_eig_sweep_free(r);
    return st;
  }
  for (size_t k = 0; k < np; k++)
    r->n_failed += r->status[k] != SHM_OK;
  if (r->has_modes)
    shm_eig_track_modes(r);
  *out = r;
  return SHM_OK;
}
