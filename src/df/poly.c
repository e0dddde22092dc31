/* poly.c: even-polynomial approximations of a describing function,
 *   N(A) ~ sum_{j=0}^{m} c_j A^(2j),   m = degree/2,
 * fitted by linear least squares on equally spaced samples of [a_lo, a_hi]
 * (LAPACK dgels, QR). The basis is scaled, s = (A/a_hi)^2, so that the
 * columns are O(1); the coefficients are unscaled afterwards,
 * c_j = b_j / a_hi^(2j). With pin_zero the constant is N(0) and only
 * c_1..c_m are fitted, to N(A) - N(0). Reference: Somieski 1997, s. VI (the
 * polynomial describing functions behind eqs. 39-40). */
#include <math.h>
#include <stdlib.h>

#include "linear/dense.h"
#include "shimmy/df.h"

void shm_df_fit_options_default(shm_df_fit_options *opt) {
  opt->degree = 2;
  opt->a_lo = 0.0;
  opt->a_hi = 0.0;
  opt->n_samples = 200;
  opt->pin_zero = 1;
}

double shm_df_poly_eval(const shm_df_poly *poly, double A) {
  const double a2 = A * A;
  double s = 0.0;
  for (size_t j = poly->degree / 2 + 1; j-- > 0;)
    s = s * a2 + poly->c[j];
  return s;
}

double shm_df_poly_override(double A, const double *p, const void *user) {
  (void)p;
  return shm_df_poly_eval(user, A);
}

/* Number of distinct values of A^2 among the samples (A >= 0 so distinct A). */
static size_t distinct_samples(const shm_df_fit_options *o) {
  return o->n_samples == 1 || o->a_hi == o->a_lo ? 1 : o->n_samples;
}

shm_status shm_df_poly_fit(shm_scalar_fn n, const void *user, const shm_df_fit_options *opt,
                           shm_df_poly *poly, shm_error *err) {
  const double lo = opt->a_lo, hi = opt->a_hi;
  if (!isfinite(lo) || !isfinite(hi))
    return shm_error_set(err, SHM_ERANGE, "polynomial fit: fit range %g:%g is not finite", lo, hi);
  if (lo < 0.0)
    return shm_error_set(err, SHM_ERANGE,
                         "polynomial fit: fit range %g:%g starts below 0 (amplitudes are >= 0)",
                         lo, hi);
  if (!(hi > lo))
    return shm_error_set(err, SHM_ERANGE,
                         "polynomial fit: fit range %g:%g is empty (need A0 < A1)", lo, hi);
  if (opt->degree % 2 != 0 || opt->degree > SHM_DF_POLY_MAX_DEGREE)
    return shm_error_set(err, SHM_ERANGE,
                         "polynomial fit: degree %zu must be even, from 0 to %d (the describing "
                         "function of an odd law is even in A)",
                         opt->degree, SHM_DF_POLY_MAX_DEGREE);
  const size_t m = opt->degree / 2;
  const size_t first = opt->pin_zero ? 1 : 0;
  const size_t nfree = m + 1 - first;
  double N0 = 0.0;
  if (opt->pin_zero) {
    N0 = n(0.0, user);
    if (!isfinite(N0))
      return shm_error_set(err, SHM_ERANGE,
                           "polynomial fit: N(0) is not finite, so the constant cannot be pinned "
                           "to it (fit it instead, over a range away from 0)");
  }
  const size_t ns = opt->n_samples;
  if (ns < nfree || distinct_samples(opt) < nfree)
    return shm_error_set(err, SHM_ERANGE,
                         "polynomial fit: degree %zu needs at least %zu samples, got %zu",
                         opt->degree, nfree, ns);
  /* With the constant pinned, a range starting at 0 gives one sample (A = 0)
   * that carries no information: it must not count. */
  const size_t useful = distinct_samples(opt) - (opt->pin_zero && lo == 0.0 ? 1 : 0);
  if (useful < nfree)
    return shm_error_set(err, SHM_ERANGE,
                         "polynomial fit: degree %zu has %zu free coefficients but the fit range "
                         "%g:%g with %zu samples supports only %zu",
                         opt->degree, nfree, lo, hi, ns, useful);
  *poly = (shm_df_poly){0};
  poly->degree = opt->degree;
  poly->a_lo = lo;
  poly->a_hi = hi;
  if (nfree == 0) {
    poly->c[0] = N0;
    goto residual;
  }
  {
    double *M = malloc(ns * nfree * sizeof *M), *b = malloc(ns * sizeof *b);
    if (!M || !b) {
      free(M);
      free(b);
      return shm_error_set(err, SHM_ENOMEM, "polynomial fit: out of memory");
    }
    for (size_t i = 0; i < ns; i++) {
      const double A = ns == 1 ? lo : lo + (hi - lo) * (double)i / (double)(ns - 1);
      const double v = n(A, user);
      if (!isfinite(v)) {
        free(M);
        free(b);
        return shm_error_set(err, SHM_ERANGE,
                             "polynomial fit: the describing function is not finite at A = %g",
                             A);
      }
      const double s = (A / hi) * (A / hi);
      double pw = 1.0;
      for (size_t j = 0; j < first; j++)
        pw *= s;
      for (size_t j = 0; j < nfree; j++, pw *= s)
        M[i * nfree + j] = pw;
      b[i] = v - N0;
    }
    const int info = shm_linear_lstsq(ns, nfree, M, b);
    free(M);
    if (info != 0) {
      free(b);
      return shm_error_set(err, SHM_ELAPACK,
                           "polynomial fit: LAPACK dgels failed (info = %d): the degree is too "
                           "high for the range",
                           (int)info);
    }
    poly->c[0] = N0;
    for (size_t j = 0; j < nfree; j++)
      poly->c[first + j] = b[j] / pow(hi, 2.0 * (double)(first + j));
    free(b);
  }
residual:
  for (size_t i = 0; i < ns; i++) {
    const double A = ns == 1 ? lo : lo + (hi - lo) * (double)i / (double)(ns - 1);
    const double d = fabs(shm_df_poly_eval(poly, A) - n(A, user));
    if (d > poly->max_err)
      poly->max_err = d;
  }
  return SHM_OK;
}
