/* settle.c: limit cycles from simulation (see settle.h).
 *
 * Two user events drive the measurement: g0 = d(x_s)/dt (x_s the section
 * state; falling zero = maximum = the Poincare section, rising = minimum)
 * and g1 = dy/dt of the measured output y, by a central difference along
 * the flow, y(x + h f) - y(x - h f) over 2h (smooth, so its zeros are found
 * by the event locator like any other). A cycle runs from one section
 * crossing to the next; its amplitudes are half the spread between the
 * extremes seen in it. */
#include "shimmy/settle.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "shimmy/simulate.h"

const char *shm_settle_outcome_name(shm_settle_outcome o) {
  switch (o) {
  case SHM_SETTLE_CYCLE:
    return "cycle";
  case SHM_SETTLE_DECAYED:
    return "decayed";
  case SHM_SETTLE_NOT_SETTLED:
    return "not-settled";
  }
  return "unknown";
}

void shm_settle_options_default(const shm_model *model, shm_settle_options *opt) {
  opt->t_max = 20.0;
  opt->settle_tol = 1e-7;
  opt->n_agree = 3;
  opt->decay_tol = 1e-4;
  /* the torsion angle's maxima and the slip angle's amplitude, where the
   * model has them */
  const long sec = model ? shm_model_role(model, SHM_ROLE_TORSION_ANGLE) : -1;
  opt->section_state = sec >= 0 ? (size_t)sec : 0;
  opt->amp_output = model ? shm_model_role(model, SHM_ROLE_SLIP_ANGLE) : -1;
}

typedef struct {
  shm_model_ctx *ctx;
  size_t sec;
  long out;
  double f[SHM_SETTLE_MAX_STATES], xa[SHM_SETTLE_MAX_STATES], xb[SHM_SETTLE_MAX_STATES];
  double y[SHM_SETTLE_MAX_STATES];
} event_ctx;

static double output_value(event_ctx *c, double t, const double *x) {
  const shm_model *m = c->ctx->model;
  m->output(t, x, c->ctx->p, c->ctx->mode, c->y, m->user);
  return c->y[c->out];
}

static void settle_events(double t, const double *x, double *g, void *user) {
  event_ctx *c = user;
  const shm_model *m = c->ctx->model;
  m->rhs(t, x, c->f, c->ctx->p, c->ctx->mode, m->user);
  g[0] = c->f[c->sec];
  if (c->out < 0)
    return;
  double fn = 0.0, xn = 1.0;
  for (size_t i = 0; i < m->n_states; i++) {
    fn = fmax(fn, fabs(c->f[i]));
    xn = fmax(xn, fabs(x[i]));
  }
  if (fn == 0.0) {
    g[1] = 0.0;
    return;
  }
  const double h = 1e-7 * xn / fn;
  for (size_t i = 0; i < m->n_states; i++) {
    c->xa[i] = x[i] + h * c->f[i];
    c->xb[i] = x[i] - h * c->f[i];
  }
  g[1] = (output_value(c, t, c->xa) - output_value(c, t, c->xb)) / (2 * h);
}

/* The extremes seen in the current cycle. */
typedef struct {
  double smax, smin, ymax, ymin;
} extremes;

static void extremes_reset(extremes *e) {
  e->smax = e->ymax = -HUGE_VAL;
  e->smin = e->ymin = HUGE_VAL;
}

/* One measure (period or an amplitude) over successive cycles. */
typedef struct {
  double value, diff; /* last value, last change */
  int n;              /* values seen */
} series;

/* Add a cycle's value; return the estimated distance of the value to its
 * limit, relative: with successive changes d_k shrinking by rho per cycle the
 * remaining error is |d_k| rho / (1 - rho) (the tail of the geometric series),
 * so a slowly converging measure is not taken for settled. */
static double series_add(series *s, double v, double tol) {
  double est = HUGE_VAL;
  if (s->n >= 1) {
    const double d = v - s->value;
    if (fabs(d) <= 0.1 * tol * fabs(v)) {
      est = fabs(d); /* below a tenth of the tolerance: integration noise */
    } else if (s->n >= 2 && s->diff != 0.0) {
      const double rho = fabs(d / s->diff);
      est = rho < 0.99 ? fabs(d) * fmax(rho, 1e-3) / (1 - rho) : HUGE_VAL;
    } else if (d == 0.0) {
      est = 0.0;
    }
    s->diff = d;
  }
  s->value = v;
  s->n++;
  const double scale = fabs(v);
  return scale > 0 ? est / scale : (est == 0.0 ? 0.0 : HUGE_VAL);
}

/* At rest away from the equilibrium (a hybrid model stuck by dry friction,
 * say): over the last output chunk of length dt no state moved by more than
 * decay_tol of its peak excursion, and none moves faster than that per dt. */
static int at_rest(const double *x, const double *x_prev, const double *f, const double *peak,
                   size_t n, double tol, double dt) {
  for (size_t i = 0; i < n; i++)
    if (fabs(x[i] - x_prev[i]) > tol * peak[i] || fabs(f[i]) * dt > tol * peak[i])
      return 0;
  return 1;
}

/* A state whose peak excursion stayed below this many roundings of its
 * equilibrium value was never excited (e.g. decoupled by symmetry): it
 * cannot decay relative to its peak, and does not count. */
#define NEVER_MOVED_ULPS 1e3

/* Every state within decay_tol of its peak excursion from the equilibrium. */
static int decayed(const double *x, const double *xeq, const double *peak, size_t n,
                   double tol) {
  for (size_t i = 0; i < n; i++) {
    if (peak[i] <= NEVER_MOVED_ULPS * DBL_EPSILON * fmax(1.0, fabs(xeq[i])))
      continue;
    if (fabs(x[i] - xeq[i]) > tol * peak[i])
      return 0;
  }
  return 1;
}

shm_status shm_settle(const shm_model *model, const double *p, const shm_ode_method *method,
                      const shm_ode_options *ode_opt, const shm_settle_options *opt,
                      const double *x0, shm_settle_result *res, shm_error *err) {
  const size_t n = model->n_states;
  memset(res, 0, sizeof *res);
  if (n > SHM_SETTLE_MAX_STATES || opt->section_state >= n ||
      opt->amp_output >= (long)model->n_outputs)
    return shm_error_set(err, SHM_EINVAL, "settle: bad section state or output for model '%s'",
                         model->name);
  if (!(opt->t_max > 0) || !(opt->settle_tol > 0) || opt->n_agree < 1 || !(opt->decay_tol > 0))
    return shm_error_set(err, SHM_EINVAL, "settle: t_max, settle_tol, decay_tol must be > 0");

  double x[SHM_SETTLE_MAX_STATES], xeq[SHM_SETTLE_MAX_STATES], peak[SHM_SETTLE_MAX_STATES];
  double x_prev[SHM_SETTLE_MAX_STATES], f[SHM_SETTLE_MAX_STATES];
  memcpy(x, x0, n * sizeof *x);
  memcpy(x_prev, x0, n * sizeof *x);
  if (shm_model_equilibrium(model, p, xeq) != 0)
    return shm_error_set(err, SHM_ENOCONV, "settle: model '%s' has no equilibrium here",
                         model->name);
  for (size_t i = 0; i < n; i++)
    peak[i] = fabs(x[i] - xeq[i]);

  shm_model_ctx ctx = {model, p, 0u, 0};
  ctx.mode = shm_model_initial_mode(model, 0.0, x, p);
  shm_system sys;
  shm_model_system(&ctx, &sys);
  shm_error oe;
  shm_ode *ode = shm_ode_create(method, &sys, ode_opt, &oe);
  if (!ode)
    return shm_error_set(err, oe.status, "settle: %s", oe.msg);
  event_ctx ec = {.ctx = &ctx, .sec = opt->section_state, .out = opt->amp_output};
  const int dirs[2] = {0, 0};
  shm_status st =
      shm_ode_set_events(ode, opt->amp_output >= 0 ? 2 : 1, settle_events, dirs, &ec, &oe);
  if (st == SHM_OK)
    st = shm_ode_init(ode, 0.0, x, opt->t_max, &oe);
  if (st != SHM_OK) {
    shm_error_set(err, st, "settle: %s", oe.msg);
    shm_ode_destroy(ode);
    return st;
  }

  extremes cur;
  extremes_reset(&cur);
  double t_sec = -1.0, prev_ratio = 0.0;
  series sT = {0, 0, 0}, sS = {0, 0, 0}, sY = {0, 0, 0};
  size_t agree = 0, low_checks = 0, rest_checks = 0, geometric = 0;
  long switches_at_section = 0;
  const double chunk = fmin(opt->t_max, 0.01);
  double t_next = chunk;
  res->outcome = SHM_SETTLE_NOT_SETTLED;
  for (;;) {
    shm_ode_event ev;
    st = shm_ode_advance(ode, t_next, x, &ev, &oe);
    if (st == SHM_OK) {
      for (size_t i = 0; i < n; i++)
        peak[i] = fmax(peak[i], fabs(x[i] - xeq[i]));
      low_checks = decayed(x, xeq, peak, n, opt->decay_tol) ? low_checks + 1 : 0;
      rest_checks = model->rhs(t_next, x, f, p, ctx.mode, model->user) == 0 &&
                            at_rest(x, x_prev, f, peak, n, opt->decay_tol, chunk)
                        ? rest_checks + 1
                        : 0;
      memcpy(x_prev, x, n * sizeof *x);
      if (low_checks >= 2 || rest_checks >= 2) {
        res->outcome = SHM_SETTLE_DECAYED;
        res->psi_amp = res->alpha_amp = 0.0;
        break;
      }
      if (t_next >= opt->t_max)
        break;
      t_next = fmin(opt->t_max, t_next + chunk);
      continue;
    }
    if (st != SHM_EEVENT) {
      shm_error_set(err, st, "settle: %s", oe.msg);
      break;
    }
    st = SHM_OK;
    const double t = ev.t;
    if (ev.which == 1) {
      const double y = output_value(&ec, t, x);
      cur.ymax = fmax(cur.ymax, y);
      cur.ymin = fmin(cur.ymin, y);
      continue;
    }
    const double s = x[opt->section_state];
    if (ev.direction > 0) {
      cur.smin = fmin(cur.smin, s);
      continue;
    }
    /* A maximum of the section state: the end of a cycle. */
    cur.smax = fmax(cur.smax, s);
    if (t_sec >= 0 && cur.smin < HUGE_VAL) {
      const double T = t - t_sec;
      const double s_amp = 0.5 * (cur.smax - cur.smin);
      const double y_amp = opt->amp_output >= 0 ? 0.5 * (cur.ymax - cur.ymin) : 0.0;
      res->cycles++;
      res->period = T;
      res->omega = 2 * M_PI / T;
      res->psi_amp = s_amp;
      res->alpha_amp = opt->amp_output >= 0 && cur.ymax > -HUGE_VAL ? y_amp : 0.0;
      double r = fmax(series_add(&sT, T, opt->settle_tol), series_add(&sS, s_amp, opt->settle_tol));
      if (opt->amp_output >= 0)
        r = fmax(r, series_add(&sY, y_amp, opt->settle_tol));
      res->rel_change = r;
      agree = r <= opt->settle_tol ? agree + 1 : 0;
      /* Geometric decay in the smooth region (no switching surface crossed
       * in the cycle): the amplitude ratio per cycle is constant, so the
       * motion is linear and tends to the equilibrium. */
      shm_ode_stats stats;
      shm_ode_get_stats(ode, &stats);
      /* the ratio needs two amplitudes, its constancy two ratios: before
       * that nothing is known of the trend (an undefined ratio taken as 0
       * made a growing motion "decayed" after its first cycle) */
      const int have_ratio = sS.n >= 2, have_prev = sS.n >= 3;
      const double ratio = have_ratio ? s_amp / (s_amp - sS.diff) : 0.0;
      const int smooth = stats.switches == switches_at_section;
      switches_at_section = stats.switches;
      /* the decrement 1 - ratio is constant (approaching a cycle it shrinks) */
      geometric = smooth && have_prev && ratio < 1.0 &&
                          fabs(ratio - prev_ratio) <= 1e-3 * (1.0 - ratio)
                      ? geometric + 1 : 0;
      prev_ratio = ratio;
      res->growth_rate = ratio > 0 ? log(ratio) / T : 0.0;
      if (agree >= opt->n_agree) {
        res->outcome = SHM_SETTLE_CYCLE;
        break;
      }
      if (geometric >= opt->n_agree) {
        res->outcome = SHM_SETTLE_DECAYED;
        res->psi_amp = res->alpha_amp = 0.0;
        break;
      }
    } else {
      res->cycles++;
    }
    t_sec = t;
    extremes_reset(&cur);
    cur.smax = s;
    if (opt->amp_output >= 0) {
      const double y = output_value(&ec, t, x);
      cur.ymax = cur.ymin = y;
    }
  }
  res->t_end = shm_ode_time(ode);
  memcpy(res->x_final, x, n * sizeof *x);
  shm_ode_destroy(ode);
  return st;
}
