/* methods.c: the registry of integration methods. Add a method here. */
#include <math.h>
#include <string.h>

#include "core/illinois.h"
#include "ode/method.h"

static const shm_ode_method *const methods[] = {
    &shm_ode_dopri5, /* first = default */
    &shm_ode_dop853,
    &shm_ode_taylor,
    &shm_ode_cvode_bdf,
    &shm_ode_cvode_adams,
};

size_t shm_ode_method_count(void) { return sizeof methods / sizeof methods[0]; }

const shm_ode_method *shm_ode_method_at(size_t i) {
  return i < shm_ode_method_count() ? methods[i] : NULL;
}

const shm_ode_method *shm_ode_method_find(const char *name) {
  for (size_t i = 0; name && i < shm_ode_method_count(); i++)
    if (strcmp(methods[i]->name, name) == 0)
      return methods[i];
  return NULL;
}

const shm_ode_method *shm_ode_method_default(void) { return methods[0]; }

const char *shm_ode_method_name(const shm_ode_method *m) { return m ? m->name : NULL; }

const char *shm_ode_method_description(const shm_ode_method *m) {
  return m ? m->description : NULL;
}

int shm_ode_method_needs_series(const shm_ode_method *m) { return m ? m->needs_series : 0; }

int shm_ode_all_finite(const double *x, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i]))
      return 0;
  return 1;
}

/* g_k at fraction s of the trial, on the cubic Hermite interpolant
 * x(s) = (1-s)^2 (1+2s) x0 + s^2 (3-2s) x1 + s (1-s)^2 h f0 - s^2 (1-s) h f1. */
static double hermite_g(const shm_system *sys, double t, double h, const double *x0,
                        const double *f0, const double *x1, const double *f1, double s,
                        double *xs, double *gs, size_t k) {
  const double s1 = 1.0 - s;
  const double a0 = s1 * s1 * (1 + 2 * s), a1 = s * s * (3 - 2 * s);
  const double b0 = h * s * s1 * s1, b1 = -h * s * s * s1;
  for (size_t i = 0; i < sys->n; i++)
    xs[i] = a0 * x0[i] + a1 * x1[i] + b0 * f0[i] + b1 * f1[i];
  sys->switching(t + s * h, xs, gs, sys->user);
  return gs[k];
}

double shm_ode_surface_fraction(const shm_system *sys, double t, double h, const double *x0,
                                const double *f0, const double *x1, const double *f1,
                                double *xs, double *g0, double *g1, double *gs) {
  double theta = 1.0;
  if (sys->n_switch == 0)
    return 1.0;
  sys->switching(t, x0, g0, sys->user);
  sys->switching(t + h, x1, g1, sys->user);
  for (size_t k = 0; k < sys->n_switch; k++) {
    if (!((g0[k] < 0 && g1[k] > 0) || (g0[k] > 0 && g1[k] < 0)))
      continue;
    /* Illinois on [0, 1] for g_k's root; theta keeps the earliest over k */
    shm_illinois il = {0.0, g0[k], 1.0, g1[k], 0};
    for (int it = 0; it < 30 && il.sb - il.sa > 1e-6; it++) {
      const double s = fmax(il.sa + 1e-6, fmin(il.sb - 1e-6, shm_illinois_secant(&il)));
      const double g = hermite_g(sys, t, h, x0, f0, x1, f1, s, xs, gs, k);
      shm_illinois_update(&il, s, g, g == 0.0 || (g > 0) == (il.fb > 0));
      if (g == 0.0)
        break;
    }
    theta = fmin(theta, il.sb);
  }
  return theta;
}
