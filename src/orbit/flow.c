/* flow.c: the flow of a model with its variational equations (orbit.h).
 *
 * Augmented state u = [x (n) | Phi (n x n, row-major) | z (n)]:
 *   x' = f(x; p),  Phi' = J(x) Phi,  z' = J(x) z + (f(x; p + h dp) - f(x; p - h dp)) / 2h
 * integrated by one of the ode.h methods with the model's switching surfaces
 * (functions of x only), so that no step straddles a kink. At a surface
 * where a hybrid model changes mode the saltation matrix is applied to Phi
 * and z (see orbit.h). Extrema of states and outputs over the run are
 * located as user events on the rates (f_i for states; a central difference
 * along f for outputs). Workspaces (one integrator per configuration) are
 * made on first use and kept; nothing is allocated per run after that. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/linear.h"
#include "shimmy/orbit.h"
#include "shimmy/params.h"

#define NMAX SHM_ORBIT_MAX_STATES

/* Configurations: x only; x and Phi; x, Phi and z. Each with or without the
 * extremum events. */
enum { CFG_X, CFG_PHI, CFG_SENS, N_CFG };

typedef struct {
  const shm_model *model;
  const double *p;
  double p_plus[SHM_MAX_PARAMS], p_minus[SHM_MAX_PARAMS];
  double dp_h;
  unsigned mode;
  size_t n, n_out;
  int cfg;
  int rhs_failed;
  double T;
  double J[NMAX * NMAX], f1[NMAX], f2[NMAX]; /* rhs scratch */
  double ef[NMAX], ex[NMAX], ey1[NMAX], ey2[NMAX]; /* event scratch */
  double *g;  /* [n_switch] scratch for gradients */
  double *xmin, *xmax;
} flow_ctx;

struct shm_flow {
  const shm_model *model;
  const shm_ode_method *method;
  shm_ode_options opt;
  flow_ctx c;
  shm_ode *ode[N_CFG][2];
  double *u;  /* [n + n^2 + n] */
  double *gbuf;
  shm_ode_stats last;
};

static size_t cfg_size(size_t n, int cfg) {
  return cfg == CFG_X ? n : cfg == CFG_PHI ? n + n * n : n + n * n + n;
}

/* u' for the current configuration. */
static int flow_rhs(double t, const double *u, double *du, void *user) {
  flow_ctx *c = user;
  const shm_model *m = c->model;
  const size_t n = c->n;
  int rc = m->rhs(t, u, du, c->p, c->mode, m->user);
  if (rc != 0 || c->cfg == CFG_X)
    return rc;
  if (m->jacobian)
    rc = m->jacobian(t, u, c->J, c->p, c->mode, m->user);
  else if (shm_jacobian_fd(m, c->p, t, u, c->mode, c->J, NULL) != SHM_OK)
    rc = -1;
  if (rc != 0)
    return rc;
  const double *Phi = u + n;
  double *dPhi = du + n;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      double s = 0.0;
      for (size_t k = 0; k < n; k++)
        s += c->J[i * n + k] * Phi[k * n + j];
      dPhi[i * n + j] = s;
    }
  if (c->cfg != CFG_SENS)
    return 0;
  if ((rc = m->rhs(t, u, c->f1, c->p_plus, c->mode, m->user)) != 0 ||
      (rc = m->rhs(t, u, c->f2, c->p_minus, c->mode, m->user)) != 0)
    return rc;
  const double *z = u + n + n * n;
  double *dz = du + n + n * n;
  for (size_t i = 0; i < n; i++) {
    double s = (c->f1[i] - c->f2[i]) / (2.0 * c->dp_h);
    for (size_t k = 0; k < n; k++)
      s += c->J[i * n + k] * z[k];
    dz[i] = s;
  }
  return 0;
}

static void flow_switching(double t, const double *u, double *g, void *user) {
  flow_ctx *c = user;
  c->model->switching(t, u, c->p, c->mode, g, c->model->user);
}

/* Mode change at surface `which`; saltation of Phi and z when f jumps. */
static int flow_on_switch(double t, double *u, size_t which, void *user) {
  flow_ctx *c = user;
  const shm_model *m = c->model;
  const size_t n = c->n;
  if (!m->mode_at)
    return 0;
  double xm[NMAX], fm[NMAX], fp[NMAX], grad[NMAX];
  memcpy(xm, u, n * sizeof *xm);
  const unsigned old = c->mode;
  const unsigned mode = m->mode_at(t, u, c->p, old, which, m->user);
  if (mode == old)
    return 0;
  c->mode = mode;
  if (c->cfg == CFG_X)
    return 1;
  if (m->rhs(t, xm, fm, c->p, old, m->user) != 0 || m->rhs(t, u, fp, c->p, mode, m->user) != 0)
    return 1;
  /* grad g_which at the switching point, by central differences. */
  for (size_t j = 0; j < n; j++) {
    const double h = cbrt(DBL_EPSILON) * fmax(1.0, fabs(xm[j]));
    const double keep = xm[j];
    xm[j] = keep + h;
    m->switching(t, xm, c->p, old, c->g, m->user);
    const double gp = c->g[which];
    xm[j] = keep - h;
    m->switching(t, xm, c->p, old, c->g, m->user);
    grad[j] = (gp - c->g[which]) / (2.0 * h);
    xm[j] = keep;
  }
  double denom = 0.0;
  for (size_t j = 0; j < n; j++)
    denom += grad[j] * fm[j];
  if (fabs(denom) <= DBL_MIN)
    return 1; /* grazing: the saltation matrix is unbounded; leave Phi as is */
  /* Phi <- S Phi, z <- S z with S = I + (fp - fm) grad^T / denom. */
  const size_t cols = c->cfg == CFG_SENS ? n + 1 : n;
  for (size_t j = 0; j < cols; j++) {
    double *col0 = j < n ? u + n + j : u + n + n * n; /* column j of Phi, or z */
    const size_t stride = j < n ? n : 1;
    double gv = 0.0;
    for (size_t k = 0; k < n; k++)
      gv += grad[k] * col0[k * stride];
    for (size_t i = 0; i < n; i++)
      col0[i * stride] += (fp[i] - fm[i]) * gv / denom;
  }
  return 1;
}

/* Extremum events: f_i(x) for the states, d y_k / dt for the outputs. */
static void flow_events(double t, const double *u, double *g, void *user) {
  flow_ctx *c = user;
  const shm_model *m = c->model;
  const size_t n = c->n;
  if (m->rhs(t, u, c->ef, c->p, c->mode, m->user) != 0) {
    c->rhs_failed = 1;
    for (size_t i = 0; i < n + c->n_out; i++)
      g[i] = 1.0;
    return;
  }
  for (size_t i = 0; i < n; i++)
    g[i] = c->ef[i];
  if (c->n_out == 0)
    return;
  const double h = 1e-7 * c->T;
  for (size_t i = 0; i < n; i++)
    c->ex[i] = u[i] + h * c->ef[i];
  m->output(t, c->ex, c->p, c->mode, c->ey1, m->user);
  for (size_t i = 0; i < n; i++)
    c->ex[i] = u[i] - h * c->ef[i];
  m->output(t, c->ex, c->p, c->mode, c->ey2, m->user);
  for (size_t k = 0; k < c->n_out; k++)
    g[n + k] = (c->ey1[k] - c->ey2[k]) / (2.0 * h);
}

/* Fold the state u (and its outputs) into the running extrema. */
static void note_extrema(flow_ctx *c, double t, const double *u) {
  const size_t n = c->n;
  for (size_t i = 0; i < n; i++) {
    c->xmin[i] = fmin(c->xmin[i], u[i]);
    c->xmax[i] = fmax(c->xmax[i], u[i]);
  }
  if (c->n_out == 0)
    return;
  c->model->output(t, u, c->p, c->mode, c->ey1, c->model->user);
  for (size_t k = 0; k < c->n_out; k++) {
    c->xmin[n + k] = fmin(c->xmin[n + k], c->ey1[k]);
    c->xmax[n + k] = fmax(c->xmax[n + k], c->ey1[k]);
  }
}

void shm_flow_destroy(shm_flow *fl) {
  if (!fl)
    return;
  for (int i = 0; i < N_CFG; i++)
    for (int e = 0; e < 2; e++)
      shm_ode_destroy(fl->ode[i][e]);
  free(fl->u);
  free(fl->gbuf);
  free(fl);
}

shm_flow *shm_flow_create(const shm_model *model, const shm_ode_method *method,
                          const shm_ode_options *opt, shm_error *err) {
  if (!model || !model->rhs) {
    shm_error_set(err, SHM_EINVAL, "flow: no model, or a model without a right-hand side");
    return NULL;
  }
  if (model->n_states == 0 || model->n_states > NMAX || model->n_outputs > NMAX ||
      model->n_params > SHM_MAX_PARAMS || (model->n_outputs && !model->output)) {
    shm_error_set(err, SHM_EINVAL,
                  "flow: model '%s' has %zu states, %zu outputs%s and %zu parameters; the "
                  "flow takes 1 to %d states, at most %d outputs and %d parameters",
                  model->name, model->n_states, model->n_outputs,
                  (model->n_outputs && !model->output) ? " (without an output function)" : "",
                  model->n_params, NMAX, NMAX, SHM_MAX_PARAMS);
    return NULL;
  }
  shm_flow *fl = calloc(1, sizeof *fl);
  if (!fl) {
    shm_error_set(err, SHM_ENOMEM, "flow: out of memory");
    return NULL;
  }
  const size_t n = model->n_states;
  fl->model = model;
  fl->method = method ? method : shm_ode_method_default();
  if (opt)
    fl->opt = *opt;
  else
    shm_ode_options_default(&fl->opt);
  fl->u = calloc(cfg_size(n, CFG_SENS), sizeof(double));
  fl->gbuf = calloc(model->n_switch ? model->n_switch : 1, sizeof(double));
  if (!fl->u || !fl->gbuf) {
    shm_flow_destroy(fl);
    shm_error_set(err, SHM_ENOMEM, "flow: out of memory for model '%s'", model->name);
    return NULL;
  }
  fl->c.model = model;
  fl->c.n = n;
  fl->c.n_out = model->n_outputs;
  fl->c.g = fl->gbuf;
  return fl;
}

/* The integrator of configuration cfg (with events or not), made on first use. */
static shm_ode *get_ode(shm_flow *fl, int cfg, int events, shm_error *err) {
  if (fl->ode[cfg][events])
    return fl->ode[cfg][events];
  const shm_model *m = fl->model;
  shm_system sys = {0};
  sys.n = cfg_size(m->n_states, cfg);
  sys.rhs = flow_rhs;
  sys.n_switch = m->switching ? m->n_switch : 0;
  sys.switching = m->switching ? flow_switching : NULL;
  sys.on_switch = flow_on_switch;
  sys.user = &fl->c;
  shm_ode *ode = shm_ode_create(fl->method, &sys, &fl->opt, err);
  shm_error ee;
  if (ode && events &&
      shm_ode_set_events(ode, m->n_states + m->n_outputs, flow_events, NULL, &fl->c, &ee) !=
          SHM_OK) {
    shm_ode_destroy(ode);
    shm_error_set(err, ee.status, "flow: the events of model '%s': %s", m->name, ee.msg);
    ode = NULL;
  }
  fl->ode[cfg][events] = ode;
  return ode;
}

shm_status shm_flow_run(shm_flow *fl, const double *p, const double *x0, double T, double *xT,
                        const shm_flow_want *want, shm_error *err) {
  if (!fl || !p || !x0 || !xT)
    return shm_error_set(err, SHM_EINVAL, "flow: NULL argument");
  if (!(T > 0) || !isfinite(T))
    return shm_error_set(err, SHM_EINVAL, "flow: period T = %g must be > 0 (s)", T);
  const shm_model *m = fl->model;
  const size_t n = m->n_states;
  flow_ctx *c = &fl->c;
  const int sens = want && want->xmu && want->dp;
  const int cfg = sens ? CFG_SENS : (want && want->M) ? CFG_PHI : CFG_X;
  const int events = want && want->xmin && want->xmax;
  if (sens && !(want->dp_h > 0))
    return shm_error_set(err, SHM_EINVAL, "flow: parameter step dp_h = %g must be > 0",
                         want->dp_h);
  shm_error oe;
  shm_ode *ode = get_ode(fl, cfg, events, &oe);
  if (!ode)
    return shm_error_set(err, oe.status, "flow (model '%s'): %s", m->name, oe.msg);
  c->p = p;
  c->cfg = cfg;
  c->T = T;
  c->rhs_failed = 0;
  if (sens) {
    for (size_t i = 0; i < m->n_params; i++) {
      c->p_plus[i] = p[i] + want->dp_h * want->dp[i];
      c->p_minus[i] = p[i] - want->dp_h * want->dp[i];
    }
    c->dp_h = want->dp_h;
  }
  double *u = fl->u;
  const size_t nu = cfg_size(n, cfg);
  memset(u, 0, nu * sizeof *u);
  memcpy(u, x0, n * sizeof *u);
  c->mode = shm_model_initial_mode(m, 0.0, u, p);
  if (cfg != CFG_X)
    for (size_t i = 0; i < n; i++)
      u[n + i * n + i] = 1.0;
  if (events) {
    c->xmin = want->xmin;
    c->xmax = want->xmax;
    for (size_t i = 0; i < n + m->n_outputs; i++) {
      c->xmin[i] = HUGE_VAL;
      c->xmax[i] = -HUGE_VAL;
    }
    note_extrema(c, 0.0, u);
  }
  shm_status st = shm_ode_init(ode, 0.0, u, T, &oe);
  while (st == SHM_OK) {
    shm_ode_event ev;
    st = shm_ode_advance(ode, T, u, &ev, &oe);
    if (st == SHM_EEVENT) {
      note_extrema(c, ev.t, u);
      st = SHM_OK;
      continue;
    }
    if (st == SHM_OK)
      break;
  }
  shm_ode_get_stats(ode, &fl->last);
  if (st != SHM_OK)
    return shm_error_set(err, st, "flow of model '%s' over T = %.17g s: %s", m->name, T,
                         oe.msg);
  if (c->rhs_failed)
    return shm_error_set(err, SHM_ERHS, "flow of model '%s': right-hand side failed", m->name);
  if (events)
    note_extrema(c, T, u);
  memcpy(xT, u, n * sizeof *xT);
  if (want && want->M)
    memcpy(want->M, u + n, n * n * sizeof *u);
  if (sens)
    memcpy(want->xmu, u + n + n * n, n * sizeof *u);
  return SHM_OK;
}

void shm_flow_stats(const shm_flow *fl, shm_ode_stats *stats) {
  if (fl && stats)
    *stats = fl->last;
}
