/* first_step.c: the starting step size of the explicit Runge-Kutta methods.
 *
 * Hairer, Norsett & Wanner, Solving ODEs I, II.4 ("starting step size"):
 * d0 = |x|, d1 = |f(t0, x)| in the error norm (weights atol + rtol |x_i|);
 * h0 = 0.01 d0/d1 (1e-6 if either is tiny); one explicit Euler step to
 * t0 + h0 estimates the second derivative d2 = |f(t0 + h0, x + h0 f) - f|/h0;
 * h1 = (0.01 / max(d1, d2))^(1/order); the step is min(100 h0, h1, h_max). */
#include <math.h>

#include "ode/rk.h"

int shm_rk_first_step(const shm_system *sys, double t, const double *x, const double *f0,
                      double rtol, double atol, double h_max, int order, double *y,
                      double *f1, long *nfev, double *h_out) {
  const size_t n = sys->n;
  double dnf = 0, dny = 0, der2 = 0;
  for (size_t i = 0; i < n; i++) {
    const double sk = atol + rtol * fabs(x[i]);
    dnf += (f0[i] / sk) * (f0[i] / sk);
    dny += (x[i] / sk) * (x[i] / sk);
  }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : 0.01 * sqrt(dny / dnf);
  h = fmin(h, h_max);
  for (size_t i = 0; i < n; i++)
    y[i] = x[i] + h * f0[i];
  (*nfev)++;
  const int rc = sys->rhs(t + h, y, f1, sys->user);
  if (rc != 0) {
    *h_out = h;
    return rc < 0 ? rc : 0;
  }
  for (size_t i = 0; i < n; i++) {
    const double sk = atol + rtol * fabs(x[i]);
    der2 += ((f1[i] - f0[i]) / sk) * ((f1[i] - f0[i]) / sk);
  }
  der2 = sqrt(der2) / h;
  const double der12 = fmax(der2, sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? fmax(1e-6, h * 1e-3) : pow(0.01 / der12, 1.0 / order);
  *h_out = fmin(fmin(100 * h, h1), h_max);
  return 0;
}
