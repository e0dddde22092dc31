/* modes.c: the modes of a real matrix (shimmy/linear.h, shm_eigen_modes):
 * eigenvalues with their right eigenvectors (mode shapes) and participation
 * factors.
 *
 * LAPACK dgeev gives the right eigenvectors r (A r = lambda r) and the left
 * ones u (u^H A = lambda u^H); a complex pair j, j+1 shares the columns j
 * (real part) and j+1 (imaginary part), the second member being the
 * conjugate. With l = conj(u) (l^T A = lambda l^T) the participation factor
 * of state s in mode i is p_si = r_s l_s / (l^T r) (Perez-Arriaga, Verghese
 * & Schweppe 1982; Kundur 1994, s. 12.8); its magnitudes, normalised to sum
 * 1, are what is returned: a diagonal change of the states' units scales r_s
 * by d_s and l_s by 1/d_s, so they do not depend on the units. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dense.h"
#include "shimmy/linear.h"

typedef struct {
  double re, im;
  size_t col; /* dgeev's column of the eigenvalue */
} indexed_eig;

/* As shm_eigenvalues: descending real part, of a pair the positive
 * imaginary part first. */
static int cmp_indexed(const void *a, const void *b) {
  const indexed_eig *x = a, *y = b;
  if (x->re != y->re)
    return x->re > y->re ? -1 : 1;
  if (x->im != y->im)
    return x->im > y->im ? -1 : 1;
  return x->col < y->col ? -1 : x->col > y->col;
}

/* Component s of the eigenvector of column `col` (V row-major, n x n). */
static double complex vec_at(const double *V, const double *wi, size_t n, size_t col, size_t s) {
  if (wi[col] == 0.0)
    return V[s * n + col];
  if (wi[col] > 0.0)
    return V[s * n + col] + I * V[s * n + col + 1];
  return V[s * n + col - 1] - I * V[s * n + col];
}

shm_status shm_eigen_modes(size_t n, const double *A, double *re, double *im, double *part,
                           double *vec_re, double *vec_im, shm_error *err) {
  if (n == 0)
    return SHM_OK;
  for (size_t i = 0; i < n * n; i++)
    if (!isfinite(A[i]))
      return shm_error_set(err, SHM_ENONFINITE, "modes: matrix entry %zu is not finite", i);
  double *a = malloc(n * n * sizeof *a), *VL = malloc(n * n * sizeof *VL),
         *VR = malloc(n * n * sizeof *VR), *wr = malloc(n * sizeof *wr),
         *wi = malloc(n * sizeof *wi), *p = malloc(n * sizeof *p);
  indexed_eig *ev = malloc(n * sizeof *ev);
  shm_status st = SHM_OK;
  if (!a || !VL || !VR || !wr || !wi || !p || !ev) {
    st = shm_error_set(err, SHM_ENOMEM, "modes: out of memory (n = %zu)", n);
    goto done;
  }
  memcpy(a, A, n * n * sizeof *a);
  const int info = shm_linear_eig_vectors(n, a, wr, wi, VL, VR);
  if (info != 0) {
    st = shm_error_set(err, SHM_ELAPACK, "modes: LAPACK dgeev failed (info = %d)", info);
    goto done;
  }
  for (size_t i = 0; i < n; i++)
    ev[i] = (indexed_eig){wr[i], wi[i], i};
  qsort(ev, n, sizeof *ev, cmp_indexed);
  for (size_t i = 0; i < n; i++) {
    const size_t col = ev[i].col;
    re[i] = ev[i].re;
    im[i] = ev[i].im;
    double sum = 0.0;
    size_t dom = 0;
    for (size_t s = 0; s < n; s++) {
      p[s] = cabs(vec_at(VR, wi, n, col, s)) * cabs(vec_at(VL, wi, n, col, s));
      sum += p[s];
      if (p[s] > p[dom])
        dom = s;
    }
    if (!(sum > 0.0)) {
      st = shm_error_set(err, SHM_ELAPACK,
                         "modes: eigenvalue %zu (%g%+gi) has orthogonal left and right "
                         "eigenvectors (a defective eigenvalue)",
                         i + 1, re[i], im[i]);
      goto done;
    }
    if (part)
      for (size_t s = 0; s < n; s++)
        part[i * n + s] = p[s] / sum;
    if (vec_re && vec_im) {
      const double complex ref = vec_at(VR, wi, n, col, dom);
      for (size_t s = 0; s < n; s++) {
        const double complex v = s == dom ? 1.0 : vec_at(VR, wi, n, col, s) / ref;
        vec_re[i * n + s] = creal(v);
        vec_im[i * n + s] = cimag(v);
      }
    }
  }
done:
  free(a);
  free(VL);
  free(VR);
  free(wr);
  free(wi);
  free(p);
  free(ev);
  return st;
}
