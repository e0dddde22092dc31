/* df.c: the describing-function study (shimmy/study_df.h).
 *
 * At each grid point: the harmonic balance of df.h (shm_hb_solve) with the
 * exact describing functions or with even polynomial fits of them
 * (shm_df_model_poly_fit, the paper's route: Somieski 1997 s. VI), and
 * optionally the cycle reached by simulation from two starts (shm_settle of
 * settle.h). Points are independent, so they run in parallel (threads or
 * MPI ranks, distribute.h) and give the same numbers whatever the count. The tables of the describing
 * functions are the exact N_j(A) and their fits at the base parameters. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "distribute.h"
#include "hold_speed.h"
#include "progress.h"
#include "shimmy/study_df.h"

/* The most nonlinearities a model may list here. */
#define DF_MAX_LAWS 64

shm_df_options shm_df_options_default(void) {
  shm_df_options o;
  memset(&o, 0, sizeof o);
  o.approx = SHM_DF_APPROX_EXACT;
  shm_df_fit_options_default(&o.fit);
  shm_hb_options_default(&o.hb);
  o.hb.n_scan = 1000;
  o.sim_start[0] = 0.01;
  o.sim_start[1] = 1.0;
  shm_settle_options_default(NULL, &o.settle);
  o.sim_section_state = -1;
  o.sim_amp_output = -1;
  o.method = NULL;
  shm_ode_options_default(&o.ode);
  o.table_samples = 301;
  o.table_a_max = 0.0;
  o.control = shm_study_control_default();
  return o;
}

/* The run's settings, checked and completed. */
typedef struct {
  const shm_params *ps;
  const shm_model *m;
  const shm_df_options *o;
  shm_sweep dim[SHM_DF_MAX_DIMS]; /* shallow copies: the caller's values */
  size_t n_dims;
  shm_settle_options settle;       /* with the section state and output */
  const shm_ode_method *method;
  long held;                       /* compare_sim: parameter held at 0 (hold_speed.h), or -1 */
} df_ctx;

/* Fit law j at parameters p with the run's options; the message names the law. */
static shm_status fit_law(const df_ctx *c, const double *p, size_t j, shm_df_poly *poly,
                          shm_error *err) {
  shm_df_fit_options f = c->o->fit;
  if (!c->o->fit_range_given) {
    f.a_lo = 0.0;
    f.a_hi = c->m->nonlin[j].amp_fit;
  }
  shm_error inner;
  shm_error_clear(&inner);
  const shm_status st = shm_df_model_poly_fit(c->m, j, p, &f, poly, &inner);
  if (st != SHM_OK)
    shm_error_set(err, st, "approx poly, %s: %s", c->m->nonlin[j].name, inner.msg);
  return st;
}

/* Point k into r (its cycles into cyc[SHM_DF_MAX_CYCLES], sims into sim[2]). */
static void compute_point(const df_ctx *c, size_t k, shm_error *perr, size_t *n_cyc,
                          shm_hb_cycle *cyc, shm_settle_result *sim) {
  const shm_model *m = c->m;
  double p[SHM_MAX_PARAMS];
  size_t idx[SHM_DF_MAX_DIMS];
  double si[SHM_DF_MAX_DIMS];
  shm_sweep_grid_point(c->dim, c->n_dims, k, idx, si);
  shm_params_eval(c->ps, c->n_dims, idx, si, p);
  shm_error_clear(perr);
  *n_cyc = 0;
  shm_df_poly poly[DF_MAX_LAWS];
  shm_df_override ov[DF_MAX_LAWS];
  shm_hb_options hb = c->o->hb;
  hb.df = NULL;
  if (c->o->approx == SHM_DF_APPROX_POLY) {
    for (size_t j = 0; j < m->n_nonlin; j++) {
      ov[j] = (shm_df_override){NULL, NULL};
      if (!shm_df_model_finite_at_zero(m, j, p))
        continue;
      if (fit_law(c, p, j, &poly[j], perr) != SHM_OK)
        return;
      ov[j] = (shm_df_override){shm_df_poly_override, &poly[j]};
    }
    hb.df = ov;
  }
  if (shm_hb_solve(m, p, &hb, cyc, SHM_DF_MAX_CYCLES, n_cyc, perr) != SHM_OK) {
    *n_cyc = 0;
    return;
  }
  if (!c->o->compare_sim)
    return;
  if (c->held >= 0)
    p[c->held] = 0.0;
  for (int s = 0; s < 2; s++) {
    double x0[SHM_SETTLE_MAX_STATES];
    shm_model_equilibrium(m, p, x0);
    x0[c->settle.section_state] += c->o->sim_start[s];
    if (shm_settle(m, p, c->method, &c->o->ode, &c->settle, x0, &sim[s], perr) != SHM_OK) {
      *n_cyc = 0;
      return;
    }
  }
}

/* Check the options and fill c; SHM_OK or the error naming the option. */
static shm_status prepare(const shm_params *ps, const shm_df_options *o, df_ctx *c,
                          size_t *n_points, shm_error *err) {
  memset(c, 0, sizeof *c);
  c->ps = ps;
  c->m = ps->model;
  c->o = o;
  const shm_model *m = c->m;
  if (m->n_nonlin == 0 || !m->rhs_quasi)
    return shm_error_set(err, SHM_EINVAL, "model '%s' lists no static nonlinearities", m->name);
  if (m->n_nonlin > DF_MAX_LAWS)
    return shm_error_set(err, SHM_EINVAL, "model '%s': %zu nonlinearities (at most %d)", m->name,
                         m->n_nonlin, DF_MAX_LAWS);
  if (o->n_sweeps > SHM_DF_MAX_SWEEPS)
    return shm_error_set(err, SHM_EINVAL, "n_sweeps: %zu sweeps (at most %d)", o->n_sweeps,
                         SHM_DF_MAX_SWEEPS);
  if (o->n_sweeps && !o->sweeps)
    return shm_error_set(err, SHM_EINVAL, "sweeps: NULL with n_sweeps = %zu", o->n_sweeps);
  for (size_t s = 0; s < o->n_sweeps; s++)
    c->dim[c->n_dims++] = o->sweeps[s];
  if (o->family)
    c->dim[c->n_dims++] = *o->family;
  *n_points = 1;
  for (size_t s = 0; s < c->n_dims; s++) {
    const char *what = o->family && s + 1 == c->n_dims ? "family" : "sweeps";
    if (c->dim[s].param >= m->n_params)
      return shm_error_set(err, SHM_EINVAL, "%s: parameter index %zu out of range", what,
                           c->dim[s].param);
    if (c->dim[s].n == 0 || !c->dim[s].value)
      return shm_error_set(err, SHM_EINVAL, "%s: '%s' has no values", what,
                           m->params[c->dim[s].param].name);
    *n_points *= c->dim[s].n;
    for (size_t b = 0; b < s; b++)
      if (c->dim[b].param == c->dim[s].param)
        return shm_error_set(err, SHM_EINVAL,
                             "sweeps/family name the same parameter '%s' twice",
                             m->params[c->dim[s].param].name);
  }
  if (o->approx != SHM_DF_APPROX_EXACT && o->approx != SHM_DF_APPROX_POLY)
    return shm_error_set(err, SHM_EINVAL, "approx: %d is neither exact (0) nor poly (1)",
                         o->approx);
  const double a_max = o->hb.a_max > 0.0 ? o->hb.a_max : m->nonlin[0].amp_max;
  if (!isfinite(o->hb.a_min) || !isfinite(a_max) || o->hb.a_min < 0.0)
    return shm_error_set(err, SHM_ERANGE,
                         "hb: amplitude range %g:%g starts below 0 or is not finite",
                         o->hb.a_min, a_max);
  if (o->hb.a_max > 0.0 && !(o->hb.a_max > o->hb.a_min))
    return shm_error_set(err, SHM_ERANGE, "hb: amplitude range %g:%g is empty (need a_min < a_max)",
                         o->hb.a_min, o->hb.a_max);
  if (o->hb.n_scan < 2)
    return shm_error_set(err, SHM_ERANGE, "hb.n_scan: %zu scan points (need at least 2)",
                         o->hb.n_scan);
  if (o->table_samples < 2)
    return shm_error_set(err, SHM_ERANGE, "table_samples: %zu (need at least 2)",
                         o->table_samples);
  if (o->compare_sim) {
    c->settle = o->settle;
    const long sec = o->sim_section_state >= 0 ? o->sim_section_state
                                               : shm_model_role(m, SHM_ROLE_TORSION_ANGLE);
    if (sec >= (long)m->n_states || m->n_states > SHM_SETTLE_MAX_STATES)
      return shm_error_set(err, SHM_ERANGE, "sim_section_state: %ld is not a state of '%s'",
                           sec, m->name);
    c->settle.section_state = sec >= 0 ? (size_t)sec : 0;
    c->settle.amp_output = o->sim_amp_output >= 0
                               ? o->sim_amp_output
                               : shm_model_output_index(m, m->nonlin[0].input);
    if (c->settle.amp_output < 0 || c->settle.amp_output >= (long)m->n_outputs)
      return shm_error_set(err, SHM_EINVAL, "compare_sim: model '%s' has no output '%s' to measure",
                           m->name, o->sim_amp_output >= 0 ? "sim_amp_output" : m->nonlin[0].input);
    c->method = o->method ? o->method : shm_ode_method_find(m->taylor ? "taylor" : "dopri5");
    if (shm_ode_method_needs_series(c->method) && !m->taylor)
      return shm_error_set(err, SHM_EINVAL,
                           "method: %s needs Taylor coefficients, which model '%s' does not give",
                           shm_ode_method_name(c->method), m->name);
  }
  /* The fits once at the base parameters, before any work. */
  if (o->approx == SHM_DF_APPROX_POLY)
    for (size_t j = 0; j < m->n_nonlin; j++) {
      shm_df_poly poly;
      if (shm_df_model_finite_at_zero(m, j, ps->value) &&
          fit_law(c, ps->value, j, &poly, err) != SHM_OK)
        return err ? err->status : SHM_ERANGE;
    }
  return SHM_OK;
}

/* The tables of the describing functions at the base parameters. */
static void tabulate(const df_ctx *c, shm_df_result *r) {
  const shm_model *m = c->m;
  const double *p = c->ps->value;
  double amax = c->o->table_a_max;
  if (!(amax > 0.0)) {
    amax = 0.0;
    for (size_t j = 0; j < m->n_nonlin; j++)
      if (strcmp(m->nonlin[j].input, m->nonlin[0].input) == 0 &&
          shm_df_model_finite_at_zero(m, j, p))
        amax = fmax(amax, c->o->fit_range_given ? c->o->fit.a_hi : m->nonlin[j].amp_fit);
    amax *= 1.5;
  }
  for (size_t i = 0; i < r->n_table; i++)
    r->table_amp[i] = amax * (double)i / (double)(r->n_table - 1);
  for (size_t j = 0; j < r->n_laws; j++) {
    r->law_finite_at_zero[j] = shm_df_model_finite_at_zero(m, j, p);
    shm_error_clear(&r->law_fit_error[j]);
    if (r->law_finite_at_zero[j])
      fit_law(c, p, j, &r->law_fit[j], &r->law_fit_error[j]);
    else
      shm_error_set(&r->law_fit_error[j], SHM_EINVAL,
                    "%s: no polynomial fit (its describing function is infinite at A = 0)",
                    m->nonlin[j].name);
    const int fitted = r->law_fit_error[j].status == SHM_OK;
    for (size_t i = 0; i < r->n_table; i++) {
      double N = NAN;
      if (shm_df_model_exact(m, j, p, r->table_amp[i], &N, NULL) != SHM_OK)
        N = NAN;
      r->table_exact[j * r->n_table + i] = N;
      r->table_fit[j * r->n_table + i] =
          fitted ? shm_df_poly_eval(&r->law_fit[j], r->table_amp[i]) : NAN;
    }
  }
}

void shm_df_free(shm_df_result *r) {
  if (!r)
    return;
  free(r->note);
  free(r->point_value);
  free(r->point_error);
  free(r->n_cycles);
  free(r->first_cycle);
  free(r->cycles);
  free(r->sim);
  free(r->table_amp);
  free(r->table_exact);
  free(r->table_fit);
  free(r->law_finite_at_zero);
  free(r->law_fit);
  free(r->law_fit_error);
  free(r);
}

typedef struct {
  const df_ctx *c;
  shm_df_result *r;
  shm_hb_cycle *cyc; /* [n_points * SHM_DF_MAX_CYCLES] */
} df_job;

static void df_work(void *user, size_t k, void *slot) {
  (void)slot;
  const df_job *j = user;
  shm_settle_result sim[2];
  memset(sim, 0, sizeof sim);
  compute_point(j->c, k, &j->r->point_error[k], &j->r->n_cycles[k],
                &j->cyc[k * SHM_DF_MAX_CYCLES], sim);
  if (j->r->sim)
    memcpy(&j->r->sim[2 * k], sim, sizeof sim);
}

/* Point k's results between MPI ranks: its error, cycles and simulations. */
static void df_pack(void *user, size_t k, shm_dist_buf *b) {
  const df_job *j = user;
  shm_dist_put(b, &j->r->point_error[k], sizeof *j->r->point_error);
  shm_dist_put(b, &j->r->n_cycles[k], sizeof *j->r->n_cycles);
  shm_dist_put(b, &j->cyc[k * SHM_DF_MAX_CYCLES], j->r->n_cycles[k] * sizeof *j->cyc);
  if (j->r->sim)
    shm_dist_put(b, &j->r->sim[2 * k], 2 * sizeof *j->r->sim);
}

static void df_unpack(void *user, size_t k, shm_dist_reader *in) {
  const df_job *j = user;
  shm_dist_get(in, &j->r->point_error[k], sizeof *j->r->point_error);
  shm_dist_get(in, &j->r->n_cycles[k], sizeof *j->r->n_cycles);
  if (j->r->n_cycles[k] > SHM_DF_MAX_CYCLES)
    j->r->n_cycles[k] = SHM_DF_MAX_CYCLES;
  shm_dist_get(in, &j->cyc[k * SHM_DF_MAX_CYCLES], j->r->n_cycles[k] * sizeof *j->cyc);
  if (j->r->sim)
    shm_dist_get(in, &j->r->sim[2 * k], 2 * sizeof *j->r->sim);
}

shm_status shm_df_run(const shm_params *ps, const shm_df_options *o, shm_df_result **out,
                      shm_error *err) {
  shm_error_clear(err);
  if (out)
    *out = NULL;
  if (!ps || !o || !out)
    return shm_error_set(err, SHM_EINVAL, "shm_df_run: ps, o and out must not be NULL");
  df_ctx c;
  size_t np = 0;
  shm_status st = prepare(ps, o, &c, &np, err);
  if (st != SHM_OK)
    return st;
  const shm_model *m = c.m;
  shm_df_result *r = calloc(1, sizeof *r);
  shm_hb_cycle *cyc = r ? malloc(np * SHM_DF_MAX_CYCLES * sizeof *cyc) : NULL;
  if (r) {
    r->n_dims = c.n_dims;
    r->has_family = o->family != NULL;
    r->n_points = np;
    r->n_states = m->n_states;
    r->n_laws = m->n_nonlin;
    r->n_table = o->table_samples;
    r->point_value = malloc((c.n_dims ? np * c.n_dims : 1) * sizeof *r->point_value);
    /* zeros: the points another rank computed (distribute.h) */
    r->point_error = calloc(np, sizeof *r->point_error);
    r->n_cycles = calloc(np, sizeof *r->n_cycles);
    r->first_cycle = malloc(np * sizeof *r->first_cycle);
    r->compare_sim = o->compare_sim;
    c.held = -1;
    if (o->compare_sim) {
      c.held = shm_hold_speed(ps, c.dim, c.n_dims, &r->note);
      r->sim = calloc(2 * np, sizeof *r->sim);
      r->sim_section_state = c.settle.section_state;
      r->sim_amp_output = c.settle.amp_output;
      r->sim_start[0] = o->sim_start[0];
      r->sim_start[1] = o->sim_start[1];
    }
    r->table_amp = malloc(r->n_table * sizeof *r->table_amp);
    r->table_exact = malloc(r->n_laws * r->n_table * sizeof *r->table_exact);
    r->table_fit = malloc(r->n_laws * r->n_table * sizeof *r->table_fit);
    r->law_finite_at_zero = calloc(r->n_laws, sizeof *r->law_finite_at_zero);
    r->law_fit = calloc(r->n_laws, sizeof *r->law_fit);
    r->law_fit_error = calloc(r->n_laws, sizeof *r->law_fit_error);
  }
  if (!r || !cyc || !r->point_value || !r->point_error || !r->n_cycles || !r->first_cycle ||
      (o->compare_sim && !r->sim) || !r->table_amp || !r->table_exact || !r->table_fit ||
      !r->law_finite_at_zero || !r->law_fit || !r->law_fit_error) {
    free(cyc);
    shm_df_free(r);
    return shm_error_set(err, SHM_ENOMEM, "df study: out of memory for %zu points", np);
  }
  for (size_t s = 0; s < c.n_dims; s++) {
    r->dim_param[s] = c.dim[s].param;
    r->dim_n[s] = c.dim[s].n;
  }
  for (size_t k = 0; k < np; k++) {
    size_t idx[SHM_DF_MAX_DIMS];
    shm_sweep_grid_point(c.dim, c.n_dims, k, idx, &r->point_value[k * c.n_dims]);
  }

  shm_progress pr;
  shm_progress_begin(&pr, &o->control, np);
  df_job job = {&c, r, cyc};
  const shm_dist_job dj = {.n = np, .chunk = 1, .work = df_work, .user = &job,
                           .pack = df_pack, .unpack = df_unpack};
  st = shm_distribute(&dj, &pr, err);
  if (st != SHM_OK) {
    free(cyc);
    shm_df_free(r);
    return st;
  }
  /* Pack the cycles. */
  size_t total = 0;
  for (size_t k = 0; k < np; k++) {
    r->first_cycle[k] = total;
    total += r->n_cycles[k];
  }
  r->n_cycles_total = total;
  r->cycles = malloc((total ? total : 1) * sizeof *r->cycles);
  if (!r->cycles) {
    free(cyc);
    shm_df_free(r);
    return shm_error_set(err, SHM_ENOMEM, "df study: out of memory for %zu cycles", total);
  }
  for (size_t k = 0; k < np; k++)
    memcpy(&r->cycles[r->first_cycle[k]], &cyc[k * SHM_DF_MAX_CYCLES],
           r->n_cycles[k] * sizeof *r->cycles);
  free(cyc);
  tabulate(&c, r);
  *out = r;
  return SHM_OK;
}
