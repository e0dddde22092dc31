/* test_taylor.c: the Taylor-coefficient recurrences of taylor.h against the
 * functions they expand (series summed inside the radius of convergence vs
 * libm), and the somieski model's Taylor coefficients against its own
 * right-hand side (c1 = f), its analytic Jacobian (c2 = J f / 2) and a
 * dop853 integration at rtol 1e-13 over a short step, and the series of its
 * switching functions against the functions of the summed state, in every
 * region of the tyre laws and every friction mode. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "shimmy/ode.h"
#include "shimmy/simulate.h"
#include "shimmy/somieski.h"
#include "shimmy/taylor.h"

#define N 30

/* sum_k a[k] s^k */
static double sum(const double *a, size_t n, double s) {
  double acc = a[n];
  for (size_t k = n; k-- > 0;)
    acc = acc * s + a[k];
  return acc;
}

/* The series of atan, sin, cos, exp, a quotient, a square and a product of
 * linear arguments, summed at points inside their radius of convergence. */
static void test_recurrences(void) {
  /* the reciprocals the recurrences multiply by: 1/k, rounded as division rounds */
  for (size_t k = 1; k <= SHM_TAYLOR_MAX_ORDER + 1; k++)
    CHECK(shm_tay_recip[k] == 1.0 / (double)k);
  /* atan(r), r = 1 + 0.5 s: singular where r = +-i, |s| = 2 sqrt(2) */
  double r[N + 1] = {1.0, 0.5}, u[N + 1], f[N + 1], df[N + 1];
  u[0] = 1 + r[0] * r[0];
  f[0] = atan(r[0]);
  df[0] = 0;
  for (size_t k = 1; k <= N; k++) {
    f[k] = shm_tay_atan(r, u, df, k, 1.0 / u[0]);
    df[k] = (double)k * f[k];
    u[k] = shm_tay_sqr(r, k);
  }
  for (double s = -0.8; s <= 0.8; s += 0.2)
    CHECK_CLOSE(sum(f, N, s), atan(1 + 0.5 * s), 1e-14, 1e-15);
  CHECK_CLOSE(f[1], 0.5 / 2.0, 1e-15, 0); /* r'/(1 + r^2) */

  /* sin and cos of th = 0.7 + 2 s (entire) */
  double dth[N + 1] = {0, 2.0}, sn[N + 1], cs[N + 1];
  sn[0] = sin(0.7);
  cs[0] = cos(0.7);
  for (size_t k = 1; k <= N; k++)
    shm_tay_sincos(dth, sn, cs, k);
  for (double s = -0.9; s <= 0.9; s += 0.3) {
    CHECK_CLOSE(sum(sn, N, s), sin(0.7 + 2 * s), 1e-13, 1e-14);
    CHECK_CLOSE(sum(cs, N, s), cos(0.7 + 2 * s), 1e-13, 1e-14);
  }

  /* exp(-0.4 + 1.5 s) */
  double da[N + 1] = {0, 1.5}, e[N + 1];
  e[0] = exp(-0.4);
  for (size_t k = 1; k <= N; k++)
    e[k] = shm_tay_exp(da, e, k);
  for (double s = -1; s <= 1; s += 0.25)
    CHECK_CLOSE(sum(e, N, s), exp(-0.4 + 1.5 * s), 1e-13, 0);

  /* (1 + s) / (2 - s): singular at s = 2; (3 - s)^2 and (3 - s)(1 + s) exact */
  double a[N + 1] = {1, 1}, b[N + 1] = {2, -1}, q[N + 1], c[N + 1] = {3, -1};
  for (size_t k = 0; k <= N; k++)
    q[k] = shm_tay_div(a, b, q, k);
  for (double s = -0.6; s <= 0.6; s += 0.2)
    CHECK_CLOSE(sum(q, N, s), (1 + s) / (2 - s), 1e-12, 0);
  CHECK_CLOSE(shm_tay_sqr(c, 0), 9.0, 0, 0);
  CHECK_CLOSE(shm_tay_sqr(c, 1), -6.0, 0, 0);
  CHECK_CLOSE(shm_tay_sqr(c, 2), 1.0, 0, 0);
  CHECK_CLOSE(shm_tay_sqr(c, 3), 0.0, 0, 0);
  CHECK_CLOSE(shm_tay_mul(c, a, 1), 2.0, 0, 0); /* 3 + 2 s - s^2 */
  CHECK_CLOSE(shm_tay_mul(c, a, 2), -1.0, 0, 0);
}

static void somieski_defaults(double *p) {
  const shm_model *m = &shm_model_somieski;
  unsigned char given[SHM_SOM_NPARAMS] = {0};
  for (size_t i = 0; i < m->n_params; i++)
    p[i] = m->params[i].def * m->params[i].to_si;
  m->derive(p, given, m->user);
}

static int keep_last(double t, const double *x, const double *y, void *u) {
  (void)t;
  (void)y;
  memcpy(u, x, 3 * sizeof(double));
  return 0;
}

/* One state in one mode: the series against f, J f / 2 and integration. */
static void check_state(const double *p, const double *x, unsigned mode, const char *what) {
  const shm_model *m = &shm_model_somieski;
  const size_t order = 20;
  double c[(order + 1) * 3], f[3], J[9];
  CHECK(m->taylor(0, x, p, mode, order, c, NULL, m->user) == 0);
  m->rhs(0, x, f, p, mode, m->user);
  m->jacobian(0, x, J, p, mode, m->user);
  for (int i = 0; i < 3; i++) {
    CHECK_CLOSE(c[i], x[i], 0, 0);
    CHECK_CLOSE(c[3 + i], f[i], 1e-14, 1e-12);
    const double Jf = J[3 * i] * f[0] + J[3 * i + 1] * f[1] + J[3 * i + 2] * f[2];
    CHECK_CLOSE(c[6 + i], 0.5 * Jf, 1e-12, 1e-9);
  }
  /* the series summed at h = 0.2 ms against dop853 at rtol 1e-13 (the run
   * stays in the region: no surface is crossed, checked) */
  const double h = 2e-4;
  double xs[3], xe[3];
  for (int i = 0; i < 3; i++) {
    double acc = c[order * 3 + i];
    for (size_t k = order; k-- > 0;)
      acc = acc * h + c[k * 3 + i];
    xs[i] = acc;
  }
  shm_ode_options opt;
  shm_ode_options_default(&opt);
  opt.rtol = 1e-13;
  opt.atol = 1e-15;
  shm_ode_stats st;
  CHECK(shm_simulate(m, p, shm_ode_method_find("dop853"), &opt, x, h, h, keep_last, xe, &st,
                     NULL) == SHM_OK);
  CHECK(st.switches == 0);
  for (int i = 0; i < 3; i++)
    CHECK_CLOSE(xs[i], xe[i], 1e-11, 1e-13);
  /* the switching functions' series (the same c with gc) summed at h: the
   * functions of the same zeros, y1 -+ sigma tan(limit), then the friction
   * functions themselves, at the summed state; the same signs as the
   * switching functions */
  double c2[(order + 1) * 3], gc[6 * (order + 1)], g[6], want[6];
  CHECK(m->taylor(0, x, p, mode, order, c2, gc, m->user) == 0);
  CHECK(memcmp(c, c2, sizeof c) == 0);
  m->switching(h, xs, p, mode, g, m->user);
  const double sg = p[SHM_SOM_SIGMA];
  want[0] = xs[2] - sg * tan(p[SHM_SOM_DELTA]);
  want[1] = xs[2] + sg * tan(p[SHM_SOM_DELTA]);
  want[2] = xs[2] - sg * tan(p[SHM_SOM_ALPHA_G]);
  want[3] = xs[2] + sg * tan(p[SHM_SOM_ALPHA_G]);
  want[4] = g[4];
  want[5] = g[5];
  for (int k = 0; k < 6; k++) {
    double acc = gc[k * (order + 1) + order];
    for (size_t j = order; j-- > 0;)
      acc = acc * h + gc[k * (order + 1) + j];
    CHECK_CLOSE(acc, want[k], 1e-11, 1e-12);
    CHECK((acc > 0) == (g[k] > 0));
  }
  if (check_failed)
    fprintf(stderr, "  (state %s)\n", what);
}

/* States in each region of Fy and Mz (|alpha| < delta, delta < |alpha| <
 * alpha_g, |alpha| > alpha_g, both signs), without friction, and with
 * Md = 30 N m in the slip modes and in stick. */
static void test_somieski_series(void) {
  double p[SHM_SOM_NPARAMS];
  somieski_defaults(p);
  const double sigma = p[SHM_SOM_SIGMA];
  const double alphas[] = {0.03, -0.06, 0.12, -0.15, 0.25, -0.3};
  for (size_t i = 0; i < sizeof alphas / sizeof alphas[0]; i++) {
    const double x[3] = {0.2 * alphas[i], -40.0, sigma * tan(alphas[i])};
    check_state(p, x, SHM_SOM_FREE, "free");
  }
  p[SHM_SOM_MD] = 30.0;
  const double xs[3] = {0.05, 12.0, sigma * tan(0.1)};
  check_state(p, xs, SHM_SOM_SLIP_POS, "slip+");
  const double xn[3] = {-0.05, -12.0, sigma * tan(-0.02)};
  check_state(p, xn, SHM_SOM_SLIP_NEG, "slip-");
  const double xk[3] = {1e-4, 0.0, sigma * tan(1e-4)}; /* |M_other| < Md: sticks */
  double xk2[3] = {xk[0], xk[1], xk[2]};
  CHECK(shm_model_initial_mode(&shm_model_somieski, 0, xk2, p) == SHM_SOM_STICK);
  check_state(p, xk, SHM_SOM_STICK, "stick");
}

int main(void) {
  test_recurrences();
  test_somieski_series();
  return check_summary("test_taylor");
}
