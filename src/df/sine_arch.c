/* sine_arch.c: Somieski's aligning moment, one sine arch cut off at `limit`,
 *   f(u) = slope (limit/pi) sin(pi u/limit) for |u| <= limit, 0 beyond,
 * and its describing function (docs/model.md s. 4). With x = pi A/limit,
 *   N = (4 slope limit/(pi^2 A)) int_0^{t_g} sin(x sin t) sin t dt,
 *   t_g = pi/2 (A <= limit) or asin(limit/A) (A > limit).
 * Up to the limit the integral is (pi/2) J1(x) (Bessel's integral), so
 * N = 2 slope limit J1(x)/(pi A), J1 from libm (j1); beyond it the integral
 * over the truncated arch is taken by Gauss-Legendre (smooth integrand,
 * 4 x 20 nodes: rounding-level error). A -> 0: N -> slope. */
#include <math.h>

#include "quadrature.h"
#include "shimmy/df.h"

double shm_df_sine_arch_f(double u, double slope, double limit) {
  return fabs(u) > limit ? 0.0 : slope * (limit / M_PI) * sin(M_PI * u / limit);
}

static double arch_integrand(double t, void *user) {
  const double x = *(const double *)user;
  const double s = sin(t);
  return sin(x * s) * s;
}

double shm_df_sine_arch(double A, double slope, double limit) {
  const double x = M_PI * A / limit;
  if (x < 1e-4) /* J1(x)/x = 1/2 - x^2/16 + O(x^4), relative error < 1e-17 */
    return slope * (1.0 - x * x / 8.0);
  if (A <= limit)
    return 2.0 * slope * limit * j1(x) / (M_PI * A);
  double xx = x;
  const double I = shm_df_gauss(arch_integrand, &xx, 0.0, asin(limit / A), 4);
  return 4.0 * slope * limit * I / (M_PI * M_PI * A);
}
