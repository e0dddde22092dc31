/* charpoly.h: eigenvalues by a route independent of LAPACK, for the study
 * tests: the characteristic polynomial of a matrix by the Faddeev-LeVerrier
 * recursion (M_1 = I, c_{n-k} = -tr(A M_k)/k, M_{k+1} = A M_k + c_{n-k} I;
 * Gantmacher, The Theory of Matrices, vol. 1, ch. IV s. 5), in long double,
 * and its roots by the Durand-Kerner (Weierstrass) simultaneous iteration
 * z_i <- z_i - p(z_i) / prod_{j != i} (z_i - z_j), then Newton-polished.
 * Good for the few states of somieski and gear5d, where the coefficients
 * stay well inside long double's range. */
#ifndef SHIMMY_TEST_CHARPOLY_H
#define SHIMMY_TEST_CHARPOLY_H

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CP_MAX 16

/* c[0..n]: det(lambda I - A) = sum c[i] lambda^i, c[n] = 1. A row-major. */
static inline void cp_charpoly(size_t n, const double *A, long double *c) {
  long double M[CP_MAX * CP_MAX], AM[CP_MAX * CP_MAX];
  memset(M, 0, sizeof M);
  for (size_t i = 0; i < n; i++)
    M[i * n + i] = 1.0L;
  c[n] = 1.0L;
  for (size_t k = 1; k <= n; k++) {
    long double tr = 0.0L;
    for (size_t i = 0; i < n; i++)
      for (size_t j = 0; j < n; j++) {
        long double s = 0.0L;
        for (size_t l = 0; l < n; l++)
          s += (long double)A[i * n + l] * M[l * n + j];
        AM[i * n + j] = s;
      }
    for (size_t i = 0; i < n; i++)
      tr += AM[i * n + i];
    c[n - k] = -tr / (long double)k;
    for (size_t i = 0; i < n * n; i++)
      M[i] = AM[i];
    for (size_t i = 0; i < n; i++)
      M[i * n + i] += c[n - k];
  }
}

static inline long double complex cp_eval(size_t n, const long double *c, long double complex z,
                                   long double complex *dp) {
  long double complex p = c[n], d = 0.0L;
  for (size_t i = n; i-- > 0;) {
    d = d * z + p;
    p = p * z + c[i];
  }
  if (dp)
    *dp = d;
  return p;
}

/* The n roots of the monic polynomial c into re[], im[] (unsorted). */
static inline void cp_roots(size_t n, const long double *c, double *re, double *im) {
  long double complex z[CP_MAX];
  long double R = 0.0L; /* Fujiwara's bound on the roots' moduli */
  for (size_t k = 1; k <= n; k++) {
    const long double b = powl(fabsl(c[n - k]), 1.0L / (long double)k);
    if (2.0L * b > R)
      R = 2.0L * b;
  }
  const long double complex w = 0.4L + 0.9L * I;
  long double complex wk = 1.0L;
  for (size_t i = 0; i < n; i++) {
    wk *= w;
    z[i] = R * wk / cabsl(wk) * (0.5L + 0.5L * (long double)(i + 1) / (long double)n);
  }
  for (int it = 0; it < 5000; it++) {
    long double change = 0.0L;
    for (size_t i = 0; i < n; i++) {
      long double complex q = 1.0L;
      for (size_t j = 0; j < n; j++)
        if (j != i)
          q *= z[i] - z[j];
      const long double complex dz = cp_eval(n, c, z[i], NULL) / q;
      z[i] -= dz;
      if (cabsl(dz) > change * (1.0L + cabsl(z[i])))
        change = cabsl(dz) / (1.0L + cabsl(z[i]));
    }
    if (change < 1e-19L)
      break;
  }
  for (size_t i = 0; i < n; i++) {
    for (int it = 0; it < 5; it++) {
      long double complex d;
      const long double complex p = cp_eval(n, c, z[i], &d);
      if (d != 0.0L)
        z[i] -= p / d;
    }
    re[i] = (double)creall(z[i]);
    im[i] = (double)cimagl(z[i]);
  }
}

/* The largest distance from each of (re, im)[n] to the nearest unused of
 * (re2, im2)[n] (a greedy one-to-one matching), relative to scale. */
static inline double cp_match(size_t n, const double *re, const double *im, const double *re2,
                       const double *im2, double scale) {
  int used[CP_MAX] = {0};
  double worst = 0.0;
  for (size_t i = 0; i < n; i++) {
    size_t best = n;
    double bd = HUGE_VAL;
    for (size_t j = 0; j < n; j++) {
      const double d = hypot(re[i] - re2[j], im[i] - im2[j]);
      if (!used[j] && d < bd) {
        bd = d;
        best = j;
      }
    }
    if (best < n)
      used[best] = 1;
    if (bd / scale > worst)
      worst = bd / scale;
  }
  return worst;
}

#endif
