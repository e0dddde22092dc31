/* cparams.c: parameter vectors for continuation, through shm_params_eval so
 * that derived parameters follow the continued ones. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "continuation/branch.h"

void cont_params(const shm_params *ps, size_t np, const size_t *idx, const double *val,
                 double *p) {
  shm_params_eval(ps, np, idx, val, p);
}

/* Central difference with step h = eps^(1/3) max(|mu_j|, 1): dp/dmu_j with
 * error O(h^2) for the (smooth) derived-parameter relations. */
void cont_param_direction(const shm_params *ps, size_t np, const size_t *idx, const double *val,
                          size_t j, double *dp, double *h) {
  double vp[2], vm[2], pp[SHM_MAX_PARAMS], pm[SHM_MAX_PARAMS];
  const double hh = cbrt(DBL_EPSILON) * fmax(fabs(val[j]), 1.0);
  for (size_t i = 0; i < np; i++)
    vp[i] = vm[i] = val[i];
  vp[j] += hh;
  vm[j] -= hh;
  shm_params_eval(ps, np, idx, vp, pp);
  shm_params_eval(ps, np, idx, vm, pm);
  const size_t n = ps->model->n_params;
  for (size_t i = 0; i < n; i++)
    dp[i] = (pp[i] - pm[i]) / (vp[j] - vm[j]);
  *h = 0.5 * (vp[j] - vm[j]);
}

void cont_state_scales(size_t n, const double *amp, double *s) {
  double mx = 0.0;
  for (size_t i = 0; i < n; i++)
    mx = fmax(mx, fabs(amp[i]));
  for (size_t i = 0; i < n; i++)
    s[i] = mx > 0 && isfinite(mx) ? fmax(fabs(amp[i]), SHM_CONT_STATE_FLOOR * mx) / mx : 1.0;
}

double cont_max_half_range(size_t n, const double *xmin, const double *xmax) {
  double a = 0.0;
  for (size_t i = 0; i < n; i++)
    a = fmax(a, 0.5 * (xmax[i] - xmin[i]));
  return a;
}

void cont_scales_from_range(size_t n, const double *xmin, const double *xmax, double *s) {
  double amp[SHM_ORBIT_MAX_STATES];
  for (size_t i = 0; i < n; i++)
    amp[i] = 0.5 * (xmax[i] - xmin[i]);
  cont_state_scales(n, amp, s);
}

int cont_phase_reference(const shm_model *m, const double *p, size_t n, const double *u,
                         const double *s, double *ref_x, double *ref_g, double *t) {
  double f[SHM_ORBIT_MAX_STATES];
  memcpy(ref_x, u, n * sizeof *ref_x);
  const int rc = shm_model_rhs_at(m, 0.0, u, p, f);
  if (rc != 0)
    return rc;
  for (size_t i = 0; i < n; i++)
    ref_g[i] = f[i] / (s[i] * s[i]);
  if (t)
    cont_phase_project(n, f, ref_g, t);
  return 0;
}

void cont_phase_project(size_t n, const double *f, const double *g, double *t) {
  double gf = 0.0, gt = 0.0;
  for (size_t i = 0; i < n; i++) {
    gf += g[i] * f[i];
    gt += g[i] * t[i];
  }
  if (gf != 0.0 && isfinite(gt / gf))
    for (size_t i = 0; i < n; i++)
      t[i] -= gt / gf * f[i];
}
