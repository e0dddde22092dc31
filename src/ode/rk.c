/* rk.c: the embedded explicit Runge-Kutta core (rk.h): workspace, steps with
 * error control, dense output.
 *
 * Step: the stages of the method's tableau (rk.h), its error estimate err
 * (in units of the tolerance), accepted if err <= 1.
 * Step-size control (Hairer, Norsett & Wanner I, II.4, eq. (4.13), and the
 * PI stabilisation of II.4 as in their codes DOPRI5 and DOP853): with
 * fac11 = err^expo and facold = (last accepted err)^beta (at least 1e-4,
 * 1e-4 after a restart),
 *   accepted: h_new = h / max(1/fac_max, min(1/fac_min, fac11 / facold / safe)),
 *             and no larger than h right after a rejection;
 *   rejected: h_new = h / min(1/fac_min, fac11 / safe).
 * DOPRI5: expo = 1/5 - 0.75 beta, beta = 0.04; DOP853: expo = 1/8, beta = 0
 * (facold = 1). The powers come from one log when beta > 0, else from one pow.
 * The starting step: Hairer's heuristic (first_step.c) for the method's order.
 * Dense output (II.6): on [t_old, t_old + h], s = (t - t_old) / h, s1 = 1 - s,
 *   x(t) = r0 + s (r1 + s1 (r2 + s (r3 + s1 (r4 + s (r5 + ...))))),
 * r0 = x_old, r1 = x_new - x_old, r2 = h f_old - r1, r3 = r1 - h f_new - r2
 * (the cubic Hermite interpolant of the ends) and r_{4+m} = h d_m . k, the
 * method's continuous extension (DOPRI5: one row, order 4; DOP853: four rows
 * from three more stages, order 7). Made lazily on the first interpolation
 * within a step (steps the driver never samples cost nothing); if a dense
 * stage fails or is non-finite, the step keeps the cubic Hermite part
 * (exact at both ends, O(h^4) inside).
 * Special cases: a step that would end within 1% of t_limit lands on it
 * exactly; a clipped step does not shrink the next proposal; rhs > 0 halves
 * the step and retries; a non-finite error estimate cuts the step tenfold,
 * and after SHM_RK_MAX_NONFINITE such failures in a row, or a step-size
 * underflow right after one, the step fails with SHM_ENONFINITE; a failed or
 * non-finite derivative at an accepted step's end (evaluated on acceptance)
 * rejects it and halves it; a rejected step that crosses a switching surface
 * is retried just past the surface (kink_margin; the driver then retakes it
 * onto the surface), the crossing located on the trial's cubic Hermite
 * interpolant (rk_surface_fraction).
 * Reference: E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary
 * Differential Equations I, 2nd ed., Springer 1993, II.4-II.6 and the codes
 * DOPRI5 and DOP853 listed there. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/illinois.h"
#include "ode/rk.h"

#define SHM_RK_MAX_NONFINITE 8 /* consecutive non-finite trials before failing */

void *shm_rk_create(const shm_rk_tableau *m, const shm_system *sys, const shm_ode_options *opt) {
  shm_rk *w = calloc(1, sizeof *w);
  const size_t n = sys->n ? sys->n : 1;
  const size_t nk = (size_t)(m->fsal + 1 + m->dense_stages), nr = (size_t)(4 + m->dense_rows);
  if (!w)
    return NULL;
  w->mem = calloc((3 + nk + nr) * n + 3 * sys->n_switch, sizeof(double));
  if (!w->mem) {
    free(w);
    return NULL;
  }
  w->m = m;
  w->sys = sys;
  w->n = sys->n;
  w->rtol = opt->rtol;
  w->atol = opt->atol;
  w->h_init = opt->h_init;
  w->h_max = opt->h_max > 0 ? opt->h_max : HUGE_VAL;
  w->x = w->mem;
  w->y = w->mem + n;
  w->z = w->mem + 2 * n;
  for (size_t i = 0; i < nk; i++)
    w->k[i] = w->mem + (3 + i) * n;
  for (size_t i = 0; i < nr; i++)
    w->rc[i] = w->mem + (3 + nk + i) * n;
  w->g0 = w->mem + (3 + nk + nr) * n;
  w->g1 = w->g0 + sys->n_switch;
  w->gs = w->g1 + sys->n_switch;
  return w;
}

void shm_rk_destroy(void *ws) {
  shm_rk *w = ws;
  if (!w)
    return;
  free(w->mem);
  free(w);
}

shm_status shm_rk_reset(void *ws, double t, const double *x, int keep_h, char *msg, size_t len) {
  shm_rk *w = ws;
  for (size_t i = 0; i < w->n; i++)
    w->x[i] = x[i];
  w->t = w->t_prev = t;
  if (keep_h && w->h_last > w->h_prop) /* a retake: the step just accepted fits */
    w->h_prop = w->h_last;
  w->h_last = 0;
  w->facold_beta = pow(1e-4, w->m->beta);
  w->rejected_last = w->nonfinite_last = w->kink_last = 0;
  w->fsal_pending = 0;
  w->dense = 0;
  int rc = shm_rk_f(w, t, w->x, w->k[0]);
  if (rc != 0) {
    snprintf(msg, len, "right-hand side failed (status %d) at the start t = %.17g", rc, t);
    return SHM_ERHS;
  }
  if (!shm_ode_all_finite(w->k[0], w->n)) {
    snprintf(msg, len, "non-finite derivative at the start t = %.17g", t);
    return SHM_ENONFINITE;
  }
  if (!keep_h || !(w->h_prop > 0)) {
    double h = w->h_init;
    if (!(h > 0) && (rc = shm_rk_first_step(w->sys, w->t, w->x, w->k[0], w->rtol, w->atol, w->h_max,
                                            w->m->order, w->y, w->k[1], &w->nfev, &h)) < 0) {
      snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, t);
      return SHM_ERHS;
    }
    w->h_prop = fmin(h, w->h_max);
  }
  return SHM_OK;
}

/* g_k at fraction s of the trial, on the cubic Hermite interpolant
 * x(s) = (1-s)^2 (1+2s) x0 + s^2 (3-2s) x1 + s (1-s)^2 h f0 - s^2 (1-s) h f1. */
static double hermite_g(const shm_system *sys, double t, double h, const double *x0,
                        const double *f0, const double *x1, const double *f1, double s, double *xs,
                        double *gs, size_t k) {
  const double s1 = 1.0 - s;
  const double a0 = s1 * s1 * (1 + 2 * s), a1 = s * s * (3 - 2 * s);
  const double b0 = h * s * s1 * s1, b1 = -h * s * s * s1;
  for (size_t i = 0; i < sys->n; i++)
    xs[i] = a0 * x0[i] + a1 * x1[i] + b0 * f0[i] + b1 * f1[i];
  sys->switching(t + s * h, xs, gs, sys->user);
  return gs[k];
}

/* A rejected trial step [t, t + h] from x (derivative k[0]) to y (derivative
 * approximated by the hermite_stage) that crosses a switching surface (a
 * strict sign change of some g_i between the ends) most likely failed for
 * the kink there, not for its length. Returns the fraction of h at which to
 * retry: the first crossing (located to 1e-6 on the trial's cubic Hermite
 * interpolant, Illinois on each crossing g_i) plus kink_margin of it, within
 * [fac_min / 10, 0.999]; 1 if no surface is crossed. */
static double rk_surface_fraction(shm_rk *w, double h) {
  const shm_system *sys = w->sys;
  const double *x0 = w->x, *f0 = w->k[0], *x1 = w->y, *f1 = w->k[w->m->hermite_stage];
  double theta = 1.0;
  if (sys->n_switch == 0)
    return 1.0;
  sys->switching(w->t, x0, w->g0, sys->user);
  sys->switching(w->t + h, x1, w->g1, sys->user);
  for (size_t k = 0; k < sys->n_switch; k++) {
    const double ga = w->g0[k], gb = w->g1[k];
    if (!((ga < 0 && gb > 0) || (ga > 0 && gb < 0)))
      continue;
    /* Illinois on [0, 1] for g_k's root; theta keeps the earliest over k */
    shm_illinois il = {0.0, ga, 1.0, gb, 0};
    for (int it = 0; it < 30 && il.sb - il.sa > 1e-6; it++) {
      const double s = fmax(il.sa + 1e-6, fmin(il.sb - 1e-6, shm_illinois_secant(&il)));
      const double g = hermite_g(sys, w->t, h, x0, f0, x1, f1, s, w->z, w->gs, k);
      shm_illinois_update(&il, s, g, g == 0.0 || (g > 0) == (il.fb > 0));
      if (g == 0.0)
        break;
    }
    theta = fmin(theta, il.sb);
  }
  if (theta >= 1.0)
    return 1.0;
  return fmin(0.999, fmax(w->m->fac_min * 0.1, theta * (1 + w->m->kink_margin)));
}

shm_status shm_rk_step(void *ws, double t_limit, char *msg, size_t len) {
  shm_rk *w = ws;
  const shm_rk_tableau *m = w->m;
  int nonfinite = 0;
  if (!(t_limit > w->t)) {
    snprintf(msg, len, "step limit %.17g is not past t = %.17g", t_limit, w->t);
    return SHM_EINVAL;
  }
  if (w->fsal_pending) { /* the last step's end derivative becomes the first stage */
    double *tmp = w->k[0];
    w->k[0] = w->k[m->fsal];
    w->k[m->fsal] = tmp;
    w->fsal_pending = 0;
  }
  w->dense = 0;
  for (;;) {
    double h = fmin(w->h_prop, w->h_max);
    const int clipped = w->t + 1.01 * h >= t_limit;
    if (clipped)
      h = t_limit - w->t;
    if (!(h > 16 * DBL_EPSILON * fabs(w->t)) || h < DBL_MIN) {
      snprintf(msg, len, "%sstep size %.3g underflow at t = %.17g",
               w->nonfinite_last ? "non-finite derivative: " : "", h, w->t);
      return w->nonfinite_last ? SHM_ENONFINITE : SHM_ESTEPSIZE;
    }
    int rc = m->trial(w, h);
    if (rc < 0) {
      snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, w->t);
      return SHM_ERHS;
    }
    const double err = rc > 0 ? HUGE_VAL : m->error(w, h);
    if (rc > 0 || !isfinite(err)) { /* retry with a much smaller step */
      w->rejected++;
      w->rejected_last = 1;
      w->nonfinite_last = rc == 0;
      if (rc == 0 && ++nonfinite > SHM_RK_MAX_NONFINITE) {
        snprintf(msg, len, "non-finite state or derivative at t = %.17g (step %.3g)", w->t, h);
        return SHM_ENONFINITE;
      }
      w->h_prop = h * (rc > 0 ? 0.5 : 0.1);
      continue;
    }
    /* with the PI term, err^expo and the accepted err^beta from one log */
    const double lerr = m->beta > 0 ? log(fmax(err, 1e-300)) : 0.0;
    const double fac11 = m->beta > 0 ? exp(m->expo * lerr) : pow(fmax(err, 1e-300), m->expo);
    if (err <= 1.0) {
      double fac = fac11 / w->facold_beta;
      fac = fmax(1.0 / m->fac_max, fmin(1.0 / m->fac_min, fac / m->safe));
      double h_new = h / fac;
      if (w->rejected_last)
        h_new = fmin(h_new, h);
      const double t_new = clipped ? t_limit : w->t + h;
      if (m->fsal == m->stages) { /* the end derivative, for the next step */
        rc = shm_rk_f(w, t_new, w->y, w->k[m->fsal]);
        if (rc < 0) {
          snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, t_new);
          return SHM_ERHS;
        }
        if (rc > 0 || !shm_ode_all_finite(w->k[m->fsal], w->n)) { /* retry shorter */
          w->rejected++;
          w->rejected_last = 1;
          w->h_prop = h * 0.5;
          continue;
        }
      }
      if (m->beta > 0)
        w->facold_beta = exp(m->beta * fmax(lerr, log(1e-4)));
      w->rejected_last = 0;
      w->kink_last = 0;
      w->nonfinite_last = 0; /* a later underflow is not blamed on it */
      w->h_prop = clipped ? fmax(h_new, w->h_prop) : h_new;
      double *tmp = w->x; /* x_new in x, x_old in y */
      w->x = w->y;
      w->y = tmp;
      w->t_prev = w->t;
      w->t = t_new;
      w->h_last = h;
      w->fsal_pending = 1;
      w->dense = 1;
      w->steps++;
      return SHM_OK;
    }
    const double theta = w->kink_last ? 1.0 : rk_surface_fraction(w, h);
    w->kink_last = theta < 1.0;
    w->h_prop = w->kink_last ? theta * h : h / fmin(1.0 / m->fac_min, fac11 / m->safe);
    w->nonfinite_last = 0;
    w->rejected++;
    w->rejected_last = 1;
  }
}

const double *shm_rk_state(const void *ws, double *t) {
  const shm_rk *w = ws;
  *t = w->t;
  return w->x;
}

/* The interpolant of the accepted step [t_prev, t] (see the top): x_old in y,
 * x_new in x, f_old in k[0], f_new in k[fsal]: the cubic Hermite part, then
 * the method's dense stages and rows (shm_rk_dense; on failure they stay
 * zero). */
static void rk_dense(shm_rk *w) {
  const shm_rk_tableau *m = w->m;
  const double h = w->h_last, *restrict x = w->y, *restrict xn = w->x;
  const double *restrict f0 = w->k[0], *restrict f1 = w->k[m->fsal];
  double *const *c = w->rc;
  for (size_t i = 0; i < w->n; i++) {
    const double dy = xn[i] - x[i], bspl = h * f0[i] - dy;
    c[0][i] = x[i];
    c[1][i] = dy;
    c[2][i] = bspl;
    c[3][i] = dy - h * f1[i] - bspl;
    for (int r = 0; r < m->dense_rows; r++)
      c[4 + r][i] = 0.0;
  }
  w->dense = 2;
  (void)m->dense(w);
}

void shm_rk_interpolate(void *ws, double t, double *x) {
  shm_rk *w = ws;
  if (w->dense == 0 || !(w->h_last > 0)) { /* at a restart: x itself */
    for (size_t i = 0; i < w->n; i++)
      x[i] = w->x[i];
    return;
  }
  if (w->dense == 1)
    rk_dense(w);
  w->m->eval(w, (t - w->t_prev) / w->h_last, x);
}

void shm_rk_stats(const void *ws, shm_ode_stats *st) {
  const shm_rk *w = ws;
  st->steps = w->steps;
  st->rejected = w->rejected;
  st->rhs_evals = w->nfev;
}
