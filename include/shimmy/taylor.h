/* taylor.h: Taylor-coefficient recurrences (automatic differentiation of
 * power series), for models that give the taylor integrator their
 * solution's Taylor coefficients (model.h: shm_model.taylor).
 *
 * A series is an array a[0..] of normalised coefficients,
 * a(t0 + s) = sum_k a[k] s^k, a[k] = a^(k)(t0) / k!. The solution's
 * coefficients come one order at a time from x' = f(x): with x[0..k] known,
 * the k-th coefficient of every intermediate of f follows from its operands'
 * coefficients 0..k (the functions below), and x[k+1] = f[k] / (k+1).
 * Products cost k + 1 multiplications at order k, so a series of order N
 * costs O(N^2) per nonlinear operation.
 *
 * Reference: A. Jorba, M. Zou, A software package for the numerical
 * integration of ODEs by means of high-order Taylor methods, Experimental
 * Mathematics 14 (2005) 99-117, section 2 (the recurrences); R. E. Moore,
 * Interval Analysis, Prentice-Hall 1966, ch. 11. */
#ifndef SHIMMY_TAYLOR_H
#define SHIMMY_TAYLOR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The highest series order a model's taylor callback must support. */
#define SHM_TAYLOR_MAX_ORDER 40

/* shm_tay_recip[k] = 1/k (rounded to nearest) for k = 1..SHM_TAYLOR_MAX_ORDER + 1
 * ([0] = 0): the recurrences multiply by it rather than divide (on this
 * machine the ~100 divisions of a step of order 17 cost ~10 % of the
 * benchmark's integration time, measured). */
extern const double shm_tay_recip[SHM_TAYLOR_MAX_ORDER + 2];

/* sum_{j=lo..hi-1} a[j] b[m-j] in four partial sums: one running sum is a
 * chain of dependent additions, and the recurrences of a step were bound by
 * its latency (four sums: ~25 % less integration time in the benchmark,
 * measured; the rounding differs from one sum in order, not its size). */
static inline double shm_tay_dot(const double *a, const double *b, size_t lo, size_t hi,
                                 size_t m) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  size_t j = lo;
  for (; j + 4 <= hi; j += 4) {
    s0 += a[j] * b[m - j];
    s1 += a[j + 1] * b[m - j - 1];
    s2 += a[j + 2] * b[m - j - 2];
    s3 += a[j + 3] * b[m - j - 3];
  }
  for (; j < hi; j++)
    s0 += a[j] * b[m - j];
  return (s0 + s1) + (s2 + s3);
}

/* (a b)[k] = sum_{j=0..k} a[j] b[k-j]. */
static inline double shm_tay_mul(const double *a, const double *b, size_t k) {
  return shm_tay_dot(a, b, 0, k + 1, k);
}

/* (a a)[k], with the symmetric terms once. */
static inline double shm_tay_sqr(const double *a, size_t k) {
  double s = 2.0 * shm_tay_dot(a, a, 0, (k + 1) / 2, k);
  if (k % 2 == 0)
    s += a[k / 2] * a[k / 2];
  return s;
}

/* q = a / b: q[k] = (a[k] - sum_{j=0..k-1} q[j] b[k-j]) / b[0], q[0..k-1]
 * known, b[0] != 0. */
static inline double shm_tay_div(const double *a, const double *b, const double *q, size_t k) {
  return (a[k] - shm_tay_dot(q, b, 0, k, k)) / b[0];
}

/* The functions below take the derivative's series of their argument in
 * the form da[j] = j a[j] (the coefficients of s a'(t0 + s)), which the
 * caller keeps alongside a: it saves a multiplication in every term. */

/* f = atan(r), k >= 1, with u = 1 + r^2 known to order k - 1,
 * df[j] = j f[j] for j < k (f' u = r') and inv_u0 = 1 / u[0]:
 * f[k] = (k r[k] - sum_{j=1..k-1} df[j] u[k-j]) / (k u[0]). */
static inline double shm_tay_atan(const double *r, const double *u, const double *df, size_t k,
                                  double inv_u0) {
  return ((double)k * r[k] - shm_tay_dot(df, u, 1, k, k)) * shm_tay_recip[k] * inv_u0;
}

/* sn = sin(th), cs = cos(th), k >= 1, both known to order k - 1, with
 * dth[j] = j th[j] for j <= k (sn' = cs th', cs' = -sn th'):
 * k sn[k] = sum_{j=1..k} dth[j] cs[k-j], k cs[k] = -sum_{j=1..k} dth[j] sn[k-j]. */
static inline void shm_tay_sincos(const double *dth, double *sn, double *cs, size_t k) {
  const double s = shm_tay_dot(dth, cs, 1, k + 1, k), c = shm_tay_dot(dth, sn, 1, k + 1, k);
  sn[k] = s * shm_tay_recip[k];
  cs[k] = -c * shm_tay_recip[k];
}

/* e = exp(a), k >= 1, e known to order k - 1, da[j] = j a[j] for j <= k
 * (e' = e a'): k e[k] = sum_{j=1..k} da[j] e[k-j]. */
static inline double shm_tay_exp(const double *da, const double *e, size_t k) {
  return shm_tay_dot(da, e, 1, k + 1, k) * shm_tay_recip[k];
}

#ifdef __cplusplus
}
#endif
#endif
