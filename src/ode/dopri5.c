/* dopri5.c: the Dormand-Prince 5(4) explicit Runge-Kutta method.
 *
 * Method: the 7-stage, FSAL pair of Dormand & Prince (1980), advancing with
 * the 5th-order solution (local extrapolation) and estimating the error from
 * the embedded 4th-order one; step-size control as in Hairer's DOPRI5 code
 * (the PI controller with beta = 0.04, safety 0.9, step ratio in
 * [0.2, 10], no increase right after a rejection) and its initial-step
 * heuristic. Dense output: Hairer's 4th-order continuous extension
 * (one extra linear combination of the stages, no extra rhs evaluation).
 * Accuracy: local error O(h^5) per step controlled in the RMS norm with
 * weights atol + rtol max(|x_old|, |x_new|); global error roughly
 * proportional to rtol for a smooth rhs.
 * Special cases: a step that would end within 1% of t_limit lands on it
 * exactly; a clipped step does not shrink the next proposal; rhs > 0 halves
 * the step and retries; a non-finite error estimate cuts the step tenfold,
 * and after SHM_DP5_MAX_NONFINITE such failures in a row, or a step-size
 * underflow right after one, the step fails with SHM_ENONFINITE; a rejected
 * step that crosses a switching surface is retried just past the surface
 * (SHM_DP5_KINK_MARGIN; the driver then retakes it onto the surface).
 * Reference: E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary
 * Differential Equations I, 2nd ed., Springer 1993, II.4-II.6 (Table 5.2,
 * eq. (4.13), (6.12)-(6.13)) and the code DOPRI5 listed there. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ode/method.h"

#define SHM_DP5_SAFE 0.9          /* safety factor on the optimal step */
#define SHM_DP5_FAC_MIN 0.2       /* smallest step ratio h_new / h */
#define SHM_DP5_FAC_MAX 10.0      /* largest step ratio h_new / h */
#define SHM_DP5_BETA 0.04         /* PI-control (Lund) stabilisation */
#define SHM_DP5_MAX_NONFINITE 8   /* consecutive non-finite trials before failing */
#define SHM_DP5_KINK_MARGIN 1e-3  /* aim a retry this fraction past a surface */

typedef struct {
  const shm_system *sys;
  size_t n;
  double rtol, atol, h_init, h_max;
  double t, t_prev, h_last; /* last step [t_prev, t] of size h_last */
  double h_prop;            /* proposal for the next step */
  double facold_beta;       /* (previous error)^beta, for the PI controller */
  int rejected_last;
  int nonfinite_last; /* the last rejection was for a non-finite value */
  int kink_last;      /* the last rejection was aimed past a switching surface */
  double *g0, *g1, *gs; /* switching functions at the step start, trial end, scratch */
  double *x, *y, *xs, *k[7], *rc[5]; /* state, trial state, scratch, stages, dense */
  double *mem;
  long steps, rejected, nfev;
} dp5_ws;

/* Butcher tableau (Hairer et al. I, Table 5.2). */
static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
static const double a21 = 1.0 / 5;
static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                    a54 = -212.0 / 729;
static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                    a64 = 49.0 / 176, a65 = -5103.0 / 18656;
static const double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
                    a75 = -2187.0 / 6784, a76 = 11.0 / 84;
/* Error coefficients: 5th minus 4th order weights. */
static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                    e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
/* Dense output (Hairer's DOPRI5, CONTD5). */
static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                    d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                    d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

static void *dp5_create(const shm_system *sys, const shm_ode_options *opt) {
  dp5_ws *w = calloc(1, sizeof *w);
  const size_t n = sys->n;
  if (!w)
    return NULL;
  w->mem = calloc(15 * (n ? n : 1) + 3 * sys->n_switch, sizeof(double));
  if (!w->mem) {
    free(w);
    return NULL;
  }
  w->sys = sys;
  w->n = n;
  w->rtol = opt->rtol;
  w->atol = opt->atol;
  w->h_init = opt->h_init;
  w->h_max = opt->h_max > 0 ? opt->h_max : HUGE_VAL;
  w->x = w->mem;
  w->y = w->mem + n;
  for (size_t i = 0; i < 7; i++)
    w->k[i] = w->mem + (2 + i) * n;
  for (size_t i = 0; i < 5; i++)
    w->rc[i] = w->mem + (9 + i) * n;
  w->xs = w->mem + 14 * n;
  w->g0 = w->mem + 15 * n;
  w->g1 = w->g0 + sys->n_switch;
  w->gs = w->g1 + sys->n_switch;
  return w;
}

static void dp5_destroy(void *ws) {
  dp5_ws *w = ws;
  if (!w)
    return;
  free(w->mem);
  free(w);
}

static int dp5_f(dp5_ws *w, double t, const double *x, double *dx) {
  w->nfev++;
  return w->sys->rhs(t, x, dx, w->sys->user);
}

/* Initial step: shm_rk_first_step (first_step.c) for order 5. Uses k[0] =
 * f(t, x) and k[1], y as scratch. */
static int dp5_first_step(dp5_ws *w, double *h_out) {
  return shm_rk_first_step(w->sys, w->t, w->x, w->k[0], w->rtol, w->atol, w->h_max, 5, w->y,
                           w->k[1], &w->nfev, h_out);
}

static shm_status dp5_reset(void *ws, double t, const double *x, int keep_h, char *msg,
                            size_t len) {
  dp5_ws *w = ws;
  const size_t n = w->n;
  for (size_t i = 0; i < n; i++)
    w->x[i] = x[i];
  w->t = w->t_prev = t;
  if (keep_h && w->h_last > w->h_prop) /* a retake: the step just accepted fits */
    w->h_prop = w->h_last;
  w->h_last = 0;
  w->facold_beta = pow(1e-4, SHM_DP5_BETA);
  w->rejected_last = w->nonfinite_last = w->kink_last = 0;
  int rc = dp5_f(w, t, w->x, w->k[0]);
  if (rc != 0) {
    snprintf(msg, len, "right-hand side failed (status %d) at the start t = %.17g", rc, t);
    return SHM_ERHS;
  }
  if (!shm_ode_all_finite(w->k[0], n)) {
    snprintf(msg, len, "non-finite derivative at the start t = %.17g", t);
    return SHM_ENONFINITE;
  }
  if (!keep_h || !(w->h_prop > 0)) {
    double h = w->h_init;
    if (!(h > 0) && (rc = dp5_first_step(w, &h)) < 0) {
      snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, t);
      return SHM_ERHS;
    }
    w->h_prop = fmin(h, w->h_max);
  }
  for (size_t i = 0; i < n; i++) { /* degenerate interpolant: x itself */
    w->rc[0][i] = w->x[i];
    w->rc[1][i] = w->rc[2][i] = w->rc[3][i] = w->rc[4][i] = 0;
  }
  return SHM_OK;
}

/* The six new stages of a step of size h from (t, x) with k[0] = f(t, x):
 * y = the 5th-order solution, k[6] = f(t + h, y). Returns the rhs status. */
static int dp5_stages(dp5_ws *w, double h) {
  const size_t n = w->n;
  const double t = w->t, *restrict x = w->x;
  double *restrict y = w->y;
  const double *restrict k1 = w->k[0];
  double *restrict k2 = w->k[1], *restrict k3 = w->k[2], *restrict k4 = w->k[3];
  double *restrict k5 = w->k[4], *restrict k6 = w->k[5], *restrict k7 = w->k[6];
  int rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * a21 * k1[i];
  if ((rc = dp5_f(w, t + c2 * h, y, k2)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a31 * k1[i] + a32 * k2[i]);
  if ((rc = dp5_f(w, t + c3 * h, y, k3)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
  if ((rc = dp5_f(w, t + c4 * h, y, k4)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
  if ((rc = dp5_f(w, t + c5 * h, y, k5)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
  if ((rc = dp5_f(w, t + h, y, k6)) != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
  return dp5_f(w, t + h, y, k7);
}

/* RMS norm of the local error estimate h * sum(e_i k_i), weighted. */
static double dp5_error(const dp5_ws *w, double h) {
  const double *restrict x = w->x, *restrict y = w->y;
  const double *restrict k1 = w->k[0], *restrict k3 = w->k[2], *restrict k4 = w->k[3];
  const double *restrict k5 = w->k[4], *restrict k6 = w->k[5], *restrict k7 = w->k[6];
  double s = 0;
  for (size_t i = 0; i < w->n; i++) {
    const double d =
        h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
    const double sk = w->atol + w->rtol * fmax(fabs(x[i]), fabs(y[i]));
    s += (d / sk) * (d / sk);
  }
  return sqrt(s / (double)(w->n ? w->n : 1));
}

/* Accept the trial step: dense-output coefficients, then x <- y, k1 <- k7. */
static void dp5_accept(dp5_ws *w, double h, double t_new) {
  double **k = w->k, **rc = w->rc;
  for (size_t i = 0; i < w->n; i++) {
    const double dy = w->y[i] - w->x[i], bspl = h * k[0][i] - dy;
    rc[0][i] = w->x[i];
    rc[1][i] = dy;
    rc[2][i] = bspl;
    rc[3][i] = dy - h * k[6][i] - bspl;
    rc[4][i] = h * (d1 * k[0][i] + d3 * k[2][i] + d4 * k[3][i] + d5 * k[4][i] +
                    d6 * k[5][i] + d7 * k[6][i]);
  }
  double *tmp = w->x;
  w->x = w->y;
  w->y = tmp;
  tmp = k[0];
  k[0] = k[6];
  k[6] = tmp;
  w->t_prev = w->t;
  w->t = t_new;
  w->h_last = h;
  w->steps++;
}

/* The fraction of h at which to retry a rejected trial that crosses a
 * switching surface: just past the first crossing (method.h), located on the
 * trial's cubic Hermite interpolant (k[6] = f(t + h, y)), plus
 * SHM_DP5_KINK_MARGIN of it (the driver then retakes the step onto the
 * surface); 1 if no surface was crossed. */
static double dp5_surface_fraction(dp5_ws *w, double h) {
  const double theta = shm_ode_surface_fraction(w->sys, w->t, h, w->x, w->k[0], w->y, w->k[6],
                                                w->xs, w->g0, w->g1, w->gs);
  if (theta >= 1.0)
    return 1.0;
  return fmin(0.999, fmax(SHM_DP5_FAC_MIN * 0.1, theta * (1 + SHM_DP5_KINK_MARGIN)));
}

static shm_status dp5_step(void *ws, double t_limit, char *msg, size_t len) {
  dp5_ws *w = ws;
  const double expo1 = 0.2 - SHM_DP5_BETA * 0.75;
  int nonfinite = 0;
  if (!(t_limit > w->t)) {
    snprintf(msg, len, "step limit %.17g is not past t = %.17g", t_limit, w->t);
    return SHM_EINVAL;
  }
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
    const int rc = dp5_stages(w, h);
    if (rc < 0) {
      snprintf(msg, len, "right-hand side failed (status %d) at t = %.17g", rc, w->t);
      return SHM_ERHS;
    }
    const double err = rc > 0 ? HUGE_VAL : dp5_error(w, h);
    if (rc > 0 || !isfinite(err)) { /* retry with a much smaller step */
      w->rejected++;
      w->rejected_last = 1;
      w->nonfinite_last = rc == 0;
      if (rc == 0 && ++nonfinite > SHM_DP5_MAX_NONFINITE) {
        snprintf(msg, len, "non-finite state or derivative at t = %.17g (step %.3g)", w->t, h);
        return SHM_ENONFINITE;
      }
      w->h_prop = h * (rc > 0 ? 0.5 : 0.1);
      continue;
    }
    /* err^expo1 and the accepted err^beta of the PI controller from one log */
    const double lerr = log(fmax(err, 1e-300));
    const double fac11 = exp(expo1 * lerr);
    if (err <= 1.0) {
      double fac = fac11 / w->facold_beta;
      fac = fmax(1.0 / SHM_DP5_FAC_MAX, fmin(1.0 / SHM_DP5_FAC_MIN, fac / SHM_DP5_SAFE));
      double h_new = h / fac;
      w->facold_beta = exp(SHM_DP5_BETA * fmax(lerr, log(1e-4)));
      if (w->rejected_last)
        h_new = fmin(h_new, h);
      w->rejected_last = 0;
      w->kink_last = 0;
      w->nonfinite_last = 0; /* as dop853: a later underflow is not blamed on it */
      w->h_prop = clipped ? fmax(h_new, w->h_prop) : h_new;
      dp5_accept(w, h, clipped ? t_limit : w->t + h);
      return SHM_OK;
    }
    const double theta = w->kink_last ? 1.0 : dp5_surface_fraction(w, h);
    w->kink_last = theta < 1.0;
    w->h_prop = w->kink_last ? theta * h
                             : h / fmin(1.0 / SHM_DP5_FAC_MIN, fac11 / SHM_DP5_SAFE);
    w->nonfinite_last = 0;
    w->rejected++;
    w->rejected_last = 1;
  }
}

static const double *dp5_state(const void *ws, double *t) {
  const dp5_ws *w = ws;
  *t = w->t;
  return w->x;
}

/* x(t) = rc0 + s (rc1 + (1-s) (rc2 + s (rc3 + (1-s) rc4))), s = (t - t_prev)/h. */
static void dp5_interpolate(void *ws, double t, double *x) {
  const dp5_ws *w = ws;
  double *const *rc = w->rc;
  const double s = w->h_last > 0 ? (t - w->t_prev) / w->h_last : 0.0, s1 = 1.0 - s;
  for (size_t i = 0; i < w->n; i++)
    x[i] = rc[0][i] + s * (rc[1][i] + s1 * (rc[2][i] + s * (rc[3][i] + s1 * rc[4][i])));
}

static void dp5_stats(const void *ws, shm_ode_stats *st) {
  const dp5_ws *w = ws;
  st->steps = w->steps;
  st->rejected = w->rejected;
  st->rhs_evals = w->nfev;
}

const shm_ode_method shm_ode_dopri5 = {
    .name = "dopri5",
    .description = "Dormand-Prince 5(4), FSAL, PI step control, 4th-order dense output "
                   "(Hairer's DOPRI5); small non-stiff systems (default)",
    .create = dp5_create,
    .destroy = dp5_destroy,
    .reset = dp5_reset,
    .step = dp5_step,
    .state = dp5_state,
    .interpolate = dp5_interpolate,
    .stats = dp5_stats,
};
