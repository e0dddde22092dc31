/* rk.h (private): the embedded explicit Runge-Kutta core behind dopri5.c and
 * dop853.c (after GSL odeiv2: a method is its tableau, its error estimate and
 * its dense-output coefficients; the core owns the workspace, the step-size
 * control and the dense output, and the driver, driver.c, owns the rest).
 *
 * A step of size h from (t, x) with k_0 = f(t, x) evaluates the stages
 *   k_s = f(t + c_s h, x + h sum_j a_sj k_j),  s = 1 .. stages - 1,
 * the solution x_new = x + h sum_j b_j k_j, and an estimate err of the local
 * error in the norm of the weights atol + rtol max(|x_i|, |x_new,i|)
 * (shm_rk_weight; the estimate itself is the method's). The derivative
 * f(t + h, x_new) is the next step's k_0 (FSAL): either the last stage of the
 * step (b is the last row of a, as in DOPRI5) or evaluated when the step is
 * accepted (DOP853). The core's control, its dense output and its special
 * cases are described in rk.c. */
#ifndef SHIMMY_ODE_RK_H
#define SHIMMY_ODE_RK_H

#include <math.h>
#include <stddef.h>

#include "ode/method.h"

#define SHM_RK_MAX_TERMS 12  /* nonzero coefficients in one row */
#define SHM_RK_MAX_STAGES 16 /* stages, FSAL derivative and dense stages */
#define SHM_RK_MAX_DENSE 8   /* coefficients of the interpolant */

/* A linear combination sum_m a[m] k_{j[m]} of the stages (its nonzero
 * terms, summed in this order). */
typedef struct {
  int n;                             /* terms */
  unsigned char j[SHM_RK_MAX_TERMS]; /* stage indices */
  double a[SHM_RK_MAX_TERMS];        /* coefficients */
  /* 1 (a single term only): the stage state as x + (h a_0) k_j, the product
   * rounded as Hairer's DOPRI5 writes its first stage (H*A21*K1); 0: as
   * x + h (a_0 k_j + ...). */
  int h_first;
} shm_rk_row;

typedef struct shm_rk shm_rk;

/* An embedded explicit Runge-Kutta method. */
typedef struct {
  int order;  /* of the solution: the starting step (first_step.c) */
  int stages; /* s: k_0 and the stages 1 .. s-1 of a trial step */
  /* fsal: where f(t + h, x_new) goes. s - 1: it is the last stage (a[s-1]
   * holds the weights b, the last stage state is x_new); s: a[s] holds b, and
   * it is evaluated on acceptance (a failure there rejects the step). */
  int fsal;
  const double *c;     /* nodes c[s] of the rows a[s] */
  const shm_rk_row *a; /* a[1 .. s-1], b in a[s] if fsal == s, the dense stages' a[fsal + 1 ..] */
  /* The stage whose derivative stands in for f(t + h, x_new) in the cubic
   * Hermite interpolant of a rejected trial (switching-surface search). */
  int hermite_stage;
  /* The error estimate of the trial step of size h (x, y = x_new, z and the
   * stages in w), in units of the tolerance: accepted if <= 1. */
  double (*error)(const shm_rk *w, double h);
  /* Dense output: the cubic Hermite interpolant of the step's ends plus
   * dense_rows terms h d[m] . k (rk.c), the dense_stages stages a[fsal + 1 ..]
   * (from x_old at t_old + c h) made first. */
  int dense_stages, dense_rows;
  const shm_rk_row *d;
  /* Step control (rk.c): safety factor, bounds of h_new / h, the PI term
   * beta (0: none), the exponent on err, and how far past a switching
   * surface a rejected trial is retried (fraction of the distance to it). */
  double safe, fac_min, fac_max, beta, expo, kink_margin;
  /* The kernels below instantiated with this tableau by the method (so that
   * its coefficients are constants in them): shm_rk_trial, shm_rk_dense,
   * shm_rk_dense_eval. */
  int (*trial)(shm_rk *w, double h);
  int (*dense)(shm_rk *w);
  void (*eval)(const shm_rk *w, double s, double *x);
} shm_rk_tableau;

/* The workspace (read by the methods' error estimates). */
struct shm_rk {
  const shm_rk_tableau *m;
  const shm_system *sys;
  size_t n;
  double rtol, atol, h_init, h_max;
  double t, t_prev, h_last; /* last step [t_prev, t] of size h_last */
  double h_prop;            /* proposal for the next step */
  double facold_beta;       /* (previous accepted error)^beta, for the PI term */
  int rejected_last;
  int nonfinite_last;   /* the last rejection was for a non-finite value */
  int kink_last;        /* the last rejection was aimed past a switching surface */
  int fsal_pending;     /* k[fsal] = f(t, x) of the accepted step, not yet in k[0] */
  int dense;            /* 0: interpolant is x itself (after reset), 1: to be built
                           from the stages, 2: rc[] built */
  double *g0, *g1, *gs; /* switching functions: step start, trial end, scratch */
  double *x, *y, *z;    /* state, trial state (x_old after a step), scratch */
  double *k[SHM_RK_MAX_STAGES], *rc[SHM_RK_MAX_DENSE]; /* stages, dense coefficients */
  double *mem;
  long steps, rejected, nfev;
};

/* The error norm's weight of component i: atol + rtol max(|x_i|, |y_i|). */
static inline double shm_rk_weight(const shm_rk *w, size_t i) {
  return w->atol + w->rtol * fmax(fabs(w->x[i]), fabs(w->y[i]));
}

/* Component i of the combination r of the stages k. */
static inline double shm_rk_dot(const shm_rk_row *r, double *const *k, size_t i) {
  double s = r->a[0] * k[r->j[0]][i];
#pragma GCC unroll 16
  for (int m = 1; m < r->n; m++)
    s += r->a[m] * k[r->j[m]][i];
  return s;
}

/* The counted right-hand side. */
static inline int shm_rk_f(shm_rk *w, double t, const double *x, double *dx) {
  w->nfev++;
  return w->sys->rhs(t, x, dx, w->sys->user);
}

/* The kernels of a step, inline for the methods to instantiate with their
 * constant tableau m (the loops then unroll into the written-out
 * combinations, the coefficients constants). */

/* y = x + h r . k, and (if sum) sum = r . k. */
static inline void shm_rk_combine(const shm_rk *w, const shm_rk_row *r, const double *restrict x,
                                  double h, double *restrict y, double *restrict sum) {
  if (r->h_first) {
    const double ha = h * r->a[0], *restrict k = w->k[r->j[0]];
    for (size_t i = 0; i < w->n; i++)
      y[i] = x[i] + ha * k[i];
    return;
  }
  for (size_t i = 0; i < w->n; i++) {
    const double s = shm_rk_dot(r, w->k, i);
    if (sum)
      sum[i] = s;
    y[i] = x[i] + h * s;
  }
}

/* The stages 1 .. s-1 of a trial step of size h from (t, x) with k[0] =
 * f(t, x), leaving x_new in y (and b . k in z when b is not a stage).
 * Returns the rhs status. */
static inline int shm_rk_trial(shm_rk *w, const shm_rk_tableau *m, double h) {
#pragma GCC unroll 16
  for (int s = 1; s < m->stages; s++) {
    shm_rk_combine(w, &m->a[s], w->x, h, w->y, NULL);
    const int rc = shm_rk_f(w, w->t + m->c[s] * h, w->y, w->k[s]);
    if (rc != 0)
      return rc;
  }
  if (m->fsal == m->stages)
    shm_rk_combine(w, &m->a[m->stages], w->x, h, w->y, w->z);
  return 0;
}

/* The dense stages of the accepted step [t_prev, t_prev + h_last] (from
 * x_old, in y) and the rows rc[4 ..] = h d . k. Returns 0, or the rhs
 * status / -1 for a non-finite dense stage (rc[4 ..] then untouched). */
static inline int shm_rk_dense(shm_rk *w, const shm_rk_tableau *m) {
  const double h = w->h_last;
#pragma GCC unroll 4
  for (int e = 1; e <= m->dense_stages; e++) {
    const int s = m->fsal + e;
    shm_rk_combine(w, &m->a[s], w->y, h, w->z, NULL);
    const int rc = shm_rk_f(w, w->t_prev + m->c[s] * h, w->z, w->k[s]);
    if (rc != 0)
      return rc;
  }
  for (int e = 1; e <= m->dense_stages; e++)
    if (!shm_ode_all_finite(w->k[m->fsal + e], w->n))
      return -1;
  for (size_t i = 0; i < w->n; i++) {
#pragma GCC unroll 8
    for (int r = 0; r < m->dense_rows; r++)
      w->rc[4 + r][i] = h * shm_rk_dot(&m->d[r], w->k, i);
  }
  return 0;
}

/* x = r0 + s (r1 + s1 (r2 + s (r3 + s1 (r4 + ...)))), s1 = 1 - s: the
 * interpolant at the fraction s of the step (rk.c). */
static inline void shm_rk_dense_eval(const shm_rk *w, const shm_rk_tableau *m, double s,
                                     double *restrict x) {
  const int top = 3 + m->dense_rows;
  const double s1 = 1.0 - s;
  for (size_t i = 0; i < w->n; i++) {
    double v = w->rc[top][i];
#pragma GCC unroll 8
    for (int j = top; j >= 1; j--)
      v = w->rc[j - 1][i] + ((j & 1) ? s : s1) * v;
    x[i] = v;
  }
}

/* The method interface over the core (method.h); create with the tableau. */
void *shm_rk_create(const shm_rk_tableau *m, const shm_system *sys, const shm_ode_options *opt);
void shm_rk_destroy(void *ws);
shm_status shm_rk_reset(void *ws, double t, const double *x, int keep_h, char *msg, size_t len);
shm_status shm_rk_step(void *ws, double t_limit, char *msg, size_t len);
const double *shm_rk_state(const void *ws, double *t);
void shm_rk_interpolate(void *ws, double t, double *x);
void shm_rk_stats(const void *ws, shm_ode_stats *st);

/* The starting step size of an explicit Runge-Kutta method of the given
 * order (first_step.c); f0 = f(t, x); y and f1 are n-vectors of scratch;
 * nfev counts the evaluation. Returns the rhs status (< 0 fatal; > 0: h_out
 * is the trial step, to be shrunk by the caller). */
int shm_rk_first_step(const shm_system *sys, double t, const double *x, const double *f0,
                      double rtol, double atol, double h_max, int order, double *y, double *f1,
                      long *nfev, double *h_out);

#endif
