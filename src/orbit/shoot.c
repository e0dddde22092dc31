/* shoot.c: periodic orbits by single shooting and Newton's method (orbit.h).
 *
 * Unknowns u = (x0, T). Newton step from the (n+1) x (n+1) bordered system
 *     [ M - I   f(x(T)) ] [dx0]     [ x(T) - x0 ]
 *     [ c^T     0       ] [dT ] = - [ phase     ]
 * where M = dx(T)/dx0 is the monodromy from the variational equations and
 * c the gradient of the phase condition (orthogonality: c = f(x_guess);
 * section through an extremum of state j: c = row j of J(x0)). The matrix
 * is regular at a hyperbolic orbit (trivial multiplier simple). The step is
 * damped (halved until the residual max-norm decreases, Armijo-like; and
 * at most half of T) for guesses far off. Convergence: quadratic near the
 * solution, where the full step is taken; the test is on the step (orbit.h). LAPACK
 * dgesv solves the system. Reference: Seydel, Practical Bifurcation and
 * Stability Analysis, 3rd ed., s. 7.3; Keller, Lectures on Numerical Methods
 * in Bifurcation Problems, Tata Institute 1987. */
#include <math.h>
#include <string.h>

#include "linear/dense.h"
#include "shimmy/linear.h"
#include "shimmy/orbit.h"

#define NMAX SHM_ORBIT_MAX_STATES
/* Step halvings of the damped Newton method before a step is taken anyway. */
#define SHM_SHOOT_MAX_HALVINGS 12

void shm_orbit_options_default(shm_orbit_options *o) {
  o->method = NULL;
  shm_ode_options_default(&o->ode);
  o->ode.rtol = 1e-10;
  o->ode.atol = 1e-12;
  o->tol = 1e-9;
  o->tol_floor = 1e-12;
  o->max_iter = 30;
  o->phase = SHM_PHASE_ORTHOGONAL;
  o->phase_state = 0;
  o->min_amplitude = 1e-9;
}

double shm_orbit_amplitude(const shm_orbit *orb, size_t i) {
  return 0.5 * (orb->xmax[i] - orb->xmin[i]);
}

static double norm_inf(size_t n, const double *x) {
  double s = 0.0;
  for (size_t i = 0; i < n; i++)
    s = fmax(s, fabs(x[i]));
  return s;
}

/* Fill orb with the orbit from x0 of period T (n, n_out, x0, T, residual)
 * and its Floquet multipliers from the monodromy already in orb->M. */
static shm_status store(const shm_model *m, const double *x0, double T, double residual,
                        shm_orbit *orb, shm_error *err) {
  const size_t n = m->n_states;
  orb->n = n;
  orb->n_out = m->n_outputs;
  memcpy(orb->x0, x0, n * sizeof *x0);
  orb->T = T;
  orb->residual = residual;
  return shm_floquet_compute(n, orb->M, &orb->floquet, err);
}

/* Evaluate with a flow workspace the caller owns. */
static shm_status evaluate(shm_flow *fl, const shm_model *m, const double *p, const double *x0,
                           double T, shm_orbit *orb, shm_error *err) {
  const size_t n = m->n_states;
  double xT[NMAX];
  shm_flow_want w = {0};
  w.M = orb->M;
  w.xmin = orb->xmin;
  w.xmax = orb->xmax;
  shm_status st = shm_flow_run(fl, p, x0, T, xT, &w, err);
  if (st != SHM_OK)
    return st;
  double r = 0.0;
  for (size_t i = 0; i < n; i++)
    r = fmax(r, fabs(xT[i] - x0[i]));
  return store(m, x0, T, r, orb, err);
}

/* The orbit at the converged (x0, T) whose monodromy M and residual r the
 * last Newton evaluation computed: one run of the states alone (no
 * variational equations, a quarter of the work for 3 states) gives the
 * extrema. */
static shm_status finish(shm_flow *fl, const shm_model *m, const double *p, const double *x0,
                         double T, const double *M, const double *r, shm_orbit *orb,
                         shm_error *err) {
  const size_t n = m->n_states;
  double xT[NMAX];
  shm_flow_want w = {0};
  w.xmin = orb->xmin;
  w.xmax = orb->xmax;
  shm_status st = shm_flow_run(fl, p, x0, T, xT, &w, err);
  if (st != SHM_OK)
    return st;
  memcpy(orb->M, M, n * n * sizeof *M);
  return store(m, x0, T, norm_inf(n, r), orb, err);
}

shm_status shm_orbit_evaluate(const shm_model *m, const double *p, const double *x0, double T,
                              const shm_orbit_options *opt, shm_orbit *orb, shm_error *err) {
  shm_orbit_options def;
  if (!opt) {
    shm_orbit_options_default(&def);
    opt = &def;
  }
  if (!m || !p || !x0 || !orb)
    return shm_error_set(err, SHM_EINVAL, "orbit: NULL argument");
  shm_error fe;
  shm_flow *fl = shm_flow_create(m, opt->method, &opt->ode, &fe);
  if (!fl)
    return shm_error_set(err, fe.status, "orbit: %s", fe.msg);
  const shm_status st = evaluate(fl, m, p, x0, T, orb, err);
  shm_flow_destroy(fl);
  if (st == SHM_OK)
    orb->iterations = 0;
  return st;
}

/* What the residual of one shooting problem needs: the flow, the model and
 * its parameters, the options, and the guess xg with fg = f(xg) (the
 * orthogonal phase condition). */
typedef struct {
  shm_flow *fl;
  const shm_model *m;
  const double *p;
  const shm_orbit_options *opt;
  const double *xg, *fg;
  size_t n;
} shoot_ctx;

/* The residual at (x, T): r[0..n) = x(T) - x, r[n] = phase / |c|_inf (state
 * units); also M, fT = f(x(T)) and the phase gradient c (the caller scales
 * it into the last row of the Newton matrix). */
static shm_status residual(const shoot_ctx *s, const double *x, double T, double *r, double *M,
                           double *fT, double *c, shm_error *err) {
  const size_t n = s->n;
  double xT[NMAX];
  shm_flow_want w = {0};
  w.M = M;
  shm_status st = shm_flow_run(s->fl, s->p, x, T, xT, &w, err);
  if (st != SHM_OK)
    return st;
  if (shm_model_rhs_at(s->m, T, xT, s->p, fT) != 0)
    return shm_error_set(err, SHM_ERHS, "shooting: right-hand side failed");
  for (size_t i = 0; i < n; i++)
    r[i] = xT[i] - x[i];
  double phase = 0.0;
  if (s->opt->phase == SHM_PHASE_SECTION) {
    double f0[NMAX], J[NMAX * NMAX];
    double xc[NMAX];
    memcpy(xc, x, n * sizeof *xc);
    const unsigned mode = shm_model_initial_mode(s->m, 0.0, xc, s->p);
    if (s->m->rhs(0.0, xc, f0, s->p, mode, s->m->user) != 0 ||
        shm_jacobian(s->m, s->p, 0.0, xc, mode, J, NULL) != SHM_OK)
      return shm_error_set(err, SHM_ERHS, "shooting: right-hand side failed");
    phase = f0[s->opt->phase_state];
    for (size_t j = 0; j < n; j++)
      c[j] = J[s->opt->phase_state * n + j];
  } else {
    for (size_t j = 0; j < n; j++) {
      phase += (x[j] - s->xg[j]) * s->fg[j];
      c[j] = s->fg[j];
    }
  }
  double cn = norm_inf(n, c);
  r[n] = cn > 0 ? phase / cn : phase;
  return SHM_OK;
}

shm_status shm_orbit_shoot(const shm_model *m, const double *p, const double *x_guess,
                           double T_guess, const shm_orbit_options *opt, shm_orbit *orb,
                           shm_error *err) {
  shm_orbit_options def;
  if (!opt) {
    shm_orbit_options_default(&def);
    opt = &def;
  }
  if (!m || !p || !x_guess || !orb)
    return shm_error_set(err, SHM_EINVAL, "shooting: NULL argument");
  if (!(T_guess > 0) || !isfinite(T_guess))
    return shm_error_set(err, SHM_EINVAL, "shooting: period guess T = %g must be > 0 (s)",
                         T_guess);
  if (!(opt->tol > 0) || opt->max_iter < 1)
    return shm_error_set(err, SHM_EINVAL, "shooting: tol = %g must be > 0 and max_iter = %d >= 1",
                         opt->tol, opt->max_iter);
  const size_t n = m->n_states;
  if (opt->phase == SHM_PHASE_SECTION && opt->phase_state >= n)
    return shm_error_set(err, SHM_EINVAL, "shooting: phase state %zu out of range (%zu states)",
                         opt->phase_state, n);
  shm_error fe;
  shm_flow *fl = shm_flow_create(m, opt->method, &opt->ode, &fe);
  if (!fl)
    return shm_error_set(err, fe.status, "shooting: %s", fe.msg);
  double x[NMAX], xt[NMAX], fg[NMAX], fT[NMAX], M[NMAX * NMAX], c[NMAX];
  double r[NMAX + 1], rt[NMAX + 1], fTt[NMAX], Mt[NMAX * NMAX], ct[NMAX];
  double A[(NMAX + 1) * (NMAX + 1)], d[NMAX + 1];
  int ipiv[NMAX + 1];
  const size_t nn = n + 1;
  double T = T_guess, step = HUGE_VAL;
  shm_status st = SHM_OK;
  int it = 0, converged = 0;
  memcpy(x, x_guess, n * sizeof *x);
  if (shm_model_rhs_at(m, 0.0, x_guess, p, fg) != 0) {
    st = shm_error_set(err, SHM_ERHS, "shooting: right-hand side failed at the guess");
    goto done;
  }
  const shoot_ctx s = {fl, m, p, opt, x_guess, fg, n};
  if ((st = residual(&s, x, T, r, M, fT, c, err)) != SHM_OK)
    goto done;
  while (!converged && it < opt->max_iter) {
    it++;
    for (size_t i = 0; i < n; i++) {
      for (size_t j = 0; j < n; j++)
        A[i * nn + j] = M[i * n + j] - (i == j);
      A[i * nn + n] = fT[i];
      d[i] = -r[i];
    }
    const double cn = norm_inf(n, c);
    for (size_t j = 0; j < n; j++)
      A[n * nn + j] = cn > 0 ? c[j] / cn : c[j];
    A[n * nn + n] = 0.0;
    d[n] = -r[n];
    const int info = shm_linear_solve(nn, A, d, ipiv);
    if (info != 0) {
      st = shm_error_set(err, SHM_ESOLVER,
                         "shooting: singular Newton matrix at iteration %d (dgesv info %d): the "
                         "orbit is not hyperbolic or the guess is an equilibrium",
                         it, (int)info);
      goto done;
    }
    /* Damped step: halve until the residual decreases (T stays > 0). */
    const double r0 = norm_inf(nn, r);
    double lam = 1.0;
    if (fabs(d[n]) > 0.5 * T)
      lam = 0.5 * T / fabs(d[n]);
    int accepted = 0;
    for (int half = 0; half < SHM_SHOOT_MAX_HALVINGS && !accepted; half++, lam *= 0.5) {
      for (size_t i = 0; i < n; i++)
        xt[i] = x[i] + lam * d[i];
      const double Tt = T + lam * d[n];
      shm_error e2;
      if (residual(&s, xt, Tt, rt, Mt, fTt, ct, &e2) != SHM_OK)
        continue;
      if (norm_inf(nn, rt) <= (1.0 - 1e-4 * lam) * r0 || r0 == 0.0 ||
          half == SHM_SHOOT_MAX_HALVINGS - 1) {
        accepted = 1;
        memcpy(x, xt, n * sizeof *x);
        T = Tt;
        memcpy(r, rt, nn * sizeof *r);
        memcpy(M, Mt, n * n * sizeof *M);
        memcpy(fT, fTt, n * sizeof *fT);
        memcpy(c, ct, n * sizeof *c);
        break;
      }
    }
    if (!accepted) {
      st = shm_error_set(err, SHM_ENOCONV,
                         "shooting: the flow failed at every damped Newton step (iteration %d)",
                         it);
      goto done;
    }
    const double scale = fmax(norm_inf(n, x), opt->tol_floor);
    step = lam * norm_inf(n, d) / scale;
    /* Converged when the Newton correction itself is below the tolerance,
     * whatever the damping did: at the noise floor of the residual a full
     * step need not decrease it, and the damping would then halve forever. */
    converged = norm_inf(n, d) <= opt->tol * scale && fabs(d[n]) <= opt->tol * T;
  }
  if (!converged) {
    st = shm_error_set(err, SHM_ENOCONV,
                       "shooting: Newton did not converge in %d iterations (residual "
                       "|x(T) - x0| = %.3g, last relative step %.3g, T = %.6g s)",
                       it, norm_inf(n, r), step, T);
    goto done;
  }
  if ((st = finish(fl, m, p, x, T, M, r, orb, err)) != SHM_OK)
    goto done;
  orb->iterations = it;
  double amp = 0.0;
  for (size_t i = 0; i < n; i++)
    amp = fmax(amp, shm_orbit_amplitude(orb, i));
  if (amp < opt->min_amplitude)
    st = shm_error_set(err, SHM_ENOCONV,
                       "shooting: Newton converged to the equilibrium (largest half-range %.3g "
                       "< %.3g), not to a periodic orbit",
                       amp, opt->min_amplitude);
done:
  shm_flow_destroy(fl);
  return st;
}
