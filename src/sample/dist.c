/* dist.c: parameter distributions by their inverse CDFs, and plain or
 * Latin-hypercube samples of them (shimmy/sample.h).
 *
 * Inverse CDFs (u in (0, 1)):
 *   normal      mean + sd Phi^-1(u); Phi^-1 by P. J. Acklam's rational
 *               approximation (relative error < 1.2e-9), then one Halley
 *               step on e = Phi(x) - u with Phi(x) = erfc(-x/sqrt 2)/2:
 *               x -= t / (1 + x t / 2), t = e sqrt(2 pi) exp(x^2/2), which
 *               brings it to rounding level.
 *   uniform     lo + u (hi - lo)
 *   lognormal   exp(mu + sigma Phi^-1(u))
 *   triangular  F_c = (mode - lo)/(hi - lo); u < F_c: lo + sqrt(u (hi - lo)
 *               (mode - lo)), else hi - sqrt((1 - u)(hi - lo)(hi - mode)).
 * Latin hypercube: McKay, Beckman & Conover, Technometrics 21 (1979). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/params.h"
#include "shimmy/sample.h"

double shm_normal_quantile(double u) {
  static const double a[6] = {-3.969683028665376e+01, 2.209460984245205e+02,
                              -2.759285104469687e+02, 1.383577518672690e+02,
                              -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[5] = {-5.447609879822406e+01, 1.615858368580409e+02,
                              -1.556989798598866e+02, 6.680131188771972e+01,
                              -1.328068155288572e+01};
  static const double c[6] = {-7.784894002430293e-03, -3.223964580411365e-01,
                              -2.400758277161838e+00, -2.549732539343734e+00,
                              4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[4] = {7.784695709041462e-03, 3.224671290700398e-01,
                              2.445134137142996e+00, 3.754408661907416e+00};
  const double p_low = 0.02425;
  if (!(u > 0 && u < 1))
    return u == 0 ? -INFINITY : (u == 1 ? INFINITY : NAN);
  double x;
  if (u < p_low || u > 1 - p_low) {
    const double q = sqrt(-2 * log(u < p_low ? u : 1 - u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    if (u > 1 - p_low)
      x = -x;
  } else {
    const double q = u - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const double e = 0.5 * erfc(-x / sqrt(2.0)) - u;
  const double t = e * sqrt(2 * M_PI) * exp(x * x / 2);
  return x - t / (1 + x * t / 2);
}

double shm_dist_quantile(const shm_dist *d, double u) {
  switch (d->kind) {
  case SHM_DIST_NORMAL: return d->a + d->b * shm_normal_quantile(u);
  case SHM_DIST_UNIFORM: return d->a + u * (d->b - d->a);
  case SHM_DIST_LOGNORMAL: return exp(d->a + d->b * shm_normal_quantile(u));
  case SHM_DIST_TRIANGULAR: {
    const double lo = d->a, mode = d->b, hi = d->c, fc = (mode - lo) / (hi - lo);
    return u < fc ? lo + sqrt(u * (hi - lo) * (mode - lo))
                  : hi - sqrt((1 - u) * (hi - lo) * (hi - mode));
  }
  }
  return NAN;
}

shm_status shm_dist_parse(const shm_model *model, const char *spec, const char *what,
                          shm_dist *d, shm_error *err) {
  memset(d, 0, sizeof *d);
  snprintf(d->spec, sizeof d->spec, "%s", spec);
  const char *eq = strchr(spec, '=');
  if (!eq || eq == spec)
    return shm_error_set(err, SHM_EPARSE, "%s %s: expected NAME=KIND:A:B (e.g. k=normal:-10:1)",
                         what, spec);
  char name[96];
  snprintf(name, sizeof name, "%.*s", (int)(eq - spec), spec);
  shm_status st = shm_params_lookup(model, name, what, &d->param, err);
  if (st != SHM_OK)
    return st;
  char rest[160];
  snprintf(rest, sizeof rest, "%s", eq + 1);
  char *field[5];
  size_t nf = 0;
  for (char *p = rest, *tok; nf < 5 && (tok = strsep(&p, ":")) != NULL;)
    field[nf++] = tok;
  static const struct {
    const char *name;
    shm_dist_kind kind;
    size_t n_args;
  } kinds[] = {{"normal", SHM_DIST_NORMAL, 2},
               {"uniform", SHM_DIST_UNIFORM, 2},
               {"lognormal", SHM_DIST_LOGNORMAL, 2},
               {"triangular", SHM_DIST_TRIANGULAR, 3}};
  size_t k = 0;
  while (k < 4 && strcmp(field[0], kinds[k].name) != 0)
    k++;
  if (k == 4)
    return shm_error_set(err, SHM_EUNKNOWN, "%s %s: unknown distribution '%s' (normal, uniform, "
                         "lognormal, triangular)", what, spec, field[0]);
  d->kind = kinds[k].kind;
  if (nf != kinds[k].n_args + 1)
    return shm_error_set(err, SHM_EPARSE, "%s %s: %s takes %zu numbers", what, spec,
                         kinds[k].name, kinds[k].n_args);
  double v[3] = {0, 0, 0};
  for (size_t i = 0; i < kinds[k].n_args; i++)
    if (shm_parse_double(field[i + 1], &v[i]) != 0)
      return shm_error_set(err, SHM_EPARSE, "%s %s: '%s' is not a number", what, spec,
                           field[i + 1]);
  d->a = v[0];
  d->b = v[1];
  d->c = v[2];
  int ok = 1;
  switch (d->kind) {
  case SHM_DIST_NORMAL:
  case SHM_DIST_LOGNORMAL: ok = d->b > 0; break;
  case SHM_DIST_UNIFORM: ok = d->a < d->b; break;
  case SHM_DIST_TRIANGULAR: ok = d->a <= d->b && d->b <= d->c && d->a < d->c; break;
  }
  if (!ok)
    return shm_error_set(err, SHM_ERANGE, "%s %s: %s", what, spec,
                         d->kind == SHM_DIST_UNIFORM      ? "needs LO < HI"
                         : d->kind == SHM_DIST_TRIANGULAR ? "needs LO <= MODE <= HI, LO < HI"
                                                          : "needs a standard deviation > 0");
  return SHM_OK;
}

shm_status shm_sample_draw(const shm_dist *dist, size_t d, size_t n, uint64_t seed, int lhs,
                           double *value, shm_error *err) {
  if (n == 0 || d == 0)
    return shm_error_set(err, SHM_EINVAL, "sample: needs at least one point and one "
                                          "distribution");
  shm_rng g;
  shm_rng_seed(&g, seed);
  if (!lhs) {
    for (size_t i = 0; i < n; i++)
      for (size_t j = 0; j < d; j++)
        value[i * d + j] = shm_dist_quantile(&dist[j], shm_rng_uniform(&g));
    return SHM_OK;
  }
  size_t *perm = malloc(n * sizeof *perm);
  if (!perm)
    return shm_error_set(err, SHM_ENOMEM, "sample: out of memory (%zu points)", n);
  for (size_t j = 0; j < d; j++) {
    for (size_t i = 0; i < n; i++)
      perm[i] = i;
    for (size_t i = n - 1; i > 0; i--) { /* Fisher-Yates */
      const size_t r = (size_t)shm_rng_below(&g, (uint64_t)i + 1);
      const size_t t = perm[i];
      perm[i] = perm[r];
      perm[r] = t;
    }
    for (size_t i = 0; i < n; i++)
      value[i * d + j] =
          shm_dist_quantile(&dist[j], ((double)perm[i] + shm_rng_uniform(&g)) / (double)n);
  }
  free(perm);
  return SHM_OK;
}
