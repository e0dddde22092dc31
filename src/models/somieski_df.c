/* somieski_df.c: SOMIESKI-SPECIFIC closed forms of the describing-function
 * analysis (docs/model.md s. 4, eqs. 20-40): the single loop of Fig. 12 and the
 * paper's closed forms (39)-(40). They are an independent route against
 * which the general harmonic balance (src/df/harmonic.c) is tested; no
 * general analysis calls them.
 *
 * With b = e - a, k' = k + kappa/V and s = i w,
 *   1/(L1 L2) = (Iz s^2 - k' s - c)(sigma s + V)/(V + b s),
 * and multiplying by the conjugate of V + b s, its imaginary part vanishes
 * where  (-Iz w^2 - c) V (sigma - b) - k' (V^2 + sigma b w^2) = 0,  i.e.
 *   w^2 = (c V (sigma - b) + k' V^2) / (-Iz V (sigma - b) - k' sigma b),
 * which for b = 0 is (39). */
#include <math.h>

#include "shimmy/somieski.h"

shm_status shm_somieski_loop_balance(const double *p, double *omega, double *gain,
                                     shm_error *err) {
  const double V = p[SHM_SOM_V], Iz = p[SHM_SOM_IZ], c = p[SHM_SOM_C];
  const double sg = p[SHM_SOM_SIGMA], b = p[SHM_SOM_E] - p[SHM_SOM_A];
  const double kp = p[SHM_SOM_K] + p[SHM_SOM_KAPPA] / V;
  const double num = c * V * (sg - b) + kp * V * V;
  const double den = -Iz * V * (sg - b) - kp * sg * b;
  const double w2 = num / den;
  if (!(w2 > 0.0) || !isfinite(w2))
    return shm_error_set(err, SHM_ENOTFOUND,
                         "single loop: no frequency makes L1 L2 real (w^2 = %g)", w2);
  const double w = sqrt(w2);
  /* 1/(L1 L2)(i w) = (R + i Q)(X + i Y)/(V^2 + b^2 w^2), imaginary part 0. */
  const double R = -Iz * w2 - c, Q = -kp * w;
  const double X = V * V + sg * b * w2, Y = V * w * (sg - b);
  *omega = w;
  *gain = (R * X - Q * Y) / (V * V + b * b * w2);
  return SHM_OK;
}

/* Loop gain Fz [N1(A) - e N2(A)]. */
static double loop_gain(const double *p, const shm_df_override *df, double A) {
  const double N1 = df && df[0].fn ? df[0].fn(A, p, df[0].user)
                                   : shm_df_sine_arch(A, p[SHM_SOM_CMA], p[SHM_SOM_ALPHA_G]);
  const double N2 = df && df[1].fn ? df[1].fn(A, p, df[1].user)
                                   : shm_df_saturation(A, p[SHM_SOM_CFA], p[SHM_SOM_DELTA]);
  return p[SHM_SOM_FZ] * (N1 - p[SHM_SOM_E] * N2);
}

shm_status shm_somieski_loop_cycles(const double *p, const shm_df_override *df, double a_min,
                                    double a_max, size_t n_scan, double *A, double *omega,
                                    int *stable, size_t max, size_t *n, shm_error *err) {
  *n = 0;
  if (!(a_min >= 0.0) || !(a_max > a_min) || !isfinite(a_max) || n_scan < 2)
    return shm_error_set(err, SHM_ERANGE, "single loop: bad amplitude range %g:%g", a_min,
                         a_max);
  double w, Gs;
  shm_status st = shm_somieski_loop_balance(p, &w, &Gs, err);
  if (st != SHM_OK)
    return st;
  /* Hurwitz margin H(G) = a2 a1 - a0 of the quasi-linear cubic
   * Iz sigma s^3 + (Iz V - k' sigma) s^2 + (-k' V - c sigma - G b) s - V (c + G):
   * dH/dG = (V - a2 b)/(Iz sigma). */
  const double V = p[SHM_SOM_V], Iz = p[SHM_SOM_IZ], sg = p[SHM_SOM_SIGMA];
  const double kp = p[SHM_SOM_K] + p[SHM_SOM_KAPPA] / V, b = p[SHM_SOM_E] - p[SHM_SOM_A];
  const double a2 = (Iz * V - kp * sg) / (Iz * sg);
  const double dH_dG = (V - a2 * b) / (Iz * sg);
  double A0 = a_min, f0 = loop_gain(p, df, A0) - Gs;
  for (size_t i = 1; i < n_scan; i++) {
    const double A1 = i + 1 == n_scan ? a_max : a_min + (a_max - a_min) * (double)i / (double)(n_scan - 1);
    const double f1 = loop_gain(p, df, A1) - Gs;
    if ((f1 > 0.0) != (f0 > 0.0)) {
      double lo = A0, hi = A1, flo = f0;
      for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; it++) {
        const double mid = 0.5 * (lo + hi), fm = loop_gain(p, df, mid) - Gs;
        if ((fm > 0.0) == (flo > 0.0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      if (*n == max)
        return shm_error_set(err, SHM_ERANGE, "single loop: more than %zu limit cycles", max);
      A[*n] = 0.5 * (lo + hi);
      omega[*n] = w;
      stable[*n] = dH_dG * (f1 - f0) > 0.0;
      (*n)++;
    }
    A0 = A1;
    f0 = f1;
  }
  return SHM_OK;
}

double shm_somieski_omega39(const double *p) {
  const double V = p[SHM_SOM_V];
  return sqrt((-p[SHM_SOM_C] * p[SHM_SOM_SIGMA] - p[SHM_SOM_KAPPA] - p[SHM_SOM_K] * V) /
              (p[SHM_SOM_IZ] * p[SHM_SOM_SIGMA]));
}

double shm_somieski_alpha40(const double *p, double q) {
  const double V = p[SHM_SOM_V], sg = p[SHM_SOM_SIGMA], Fz = p[SHM_SOM_FZ];
  const double kp = p[SHM_SOM_K] + p[SHM_SOM_KAPPA] / V;
  const double w = shm_somieski_omega39(p);
  const double Gs = kp * (V * V + sg * sg * w * w) / (sg * V);
  const double A2 = (Gs - Fz * (p[SHM_SOM_CMA] - p[SHM_SOM_E] * p[SHM_SOM_CFA])) / (Fz * q);
  return A2 >= 0.0 ? sqrt(A2) : NAN;
}
