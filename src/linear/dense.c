/* dense.c: the LAPACK calls behind dense.h (LU, complex LU, least squares,
 * SVD, eigenvectors); LAPACKE's row-major interface (Anderson et al., LAPACK
 * Users' Guide, 3rd ed., SIAM 1999). */
#include "linear/dense.h"

#include <lapacke.h>
#include <math.h>

_Static_assert(sizeof(lapack_int) == sizeof(int), "LAPACK with 32-bit integers (LP64)");

int shm_linear_solve(size_t n, double *A, double *b, int *ipiv) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_dgesv(LAPACK_ROW_MAJOR, ln, 1, A, ln, (lapack_int *)ipiv, b, 1);
}

int shm_lu_factor(size_t n, double *A, int *ipiv) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_dgetrf(LAPACK_ROW_MAJOR, ln, ln, A, ln, (lapack_int *)ipiv);
}

int shm_lu_solve(size_t n, const double *LU, const int *ipiv, int transpose, double *b) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_dgetrs(LAPACK_ROW_MAJOR, transpose ? 'T' : 'N', ln, 1, LU, ln,
                             (const lapack_int *)ipiv, b, 1);
}

double shm_lu_det(size_t n, const double *LU, const int *ipiv) {
  double d = 1.0;
  for (size_t i = 0; i < n; i++) {
    d *= LU[i * n + i];
    if (ipiv[i] != (int)i + 1)
      d = -d;
  }
  return d;
}

double shm_lu_min_pivot(size_t n, const double *LU) {
  double m = INFINITY;
  for (size_t i = 0; i < n; i++)
    m = fmin(m, fabs(LU[i * n + i]));
  return m;
}

int shm_zlu_factor(size_t n, double complex *A, int *ipiv) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_zgetrf(LAPACK_ROW_MAJOR, ln, ln, A, ln, (lapack_int *)ipiv);
}

int shm_zlu_solve(size_t n, const double complex *LU, const int *ipiv, int conj_transpose,
                  double complex *b) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_zgetrs(LAPACK_ROW_MAJOR, conj_transpose ? 'C' : 'N', ln, 1, LU, ln,
                             (const lapack_int *)ipiv, b, 1);
}

int shm_linear_zsolve(size_t n, double complex *A, double complex *b, int *ipiv) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_zgesv(LAPACK_ROW_MAJOR, ln, 1, A, ln, (lapack_int *)ipiv, b, 1);
}

int shm_linear_lstsq(size_t m, size_t n, double *A, double *b) {
  return (int)LAPACKE_dgels(LAPACK_ROW_MAJOR, 'N', (lapack_int)m, (lapack_int)n, 1, A,
                            (lapack_int)n, b, 1);
}

int shm_linear_svd(size_t n, double *A, double *S, double *U, double *VT) {
  const lapack_int ln = (lapack_int)n;
  double superb[n > 1 ? n - 1 : 1];
  return (int)LAPACKE_dgesvd(LAPACK_ROW_MAJOR, 'A', 'A', ln, ln, A, ln, S, U, ln, VT, ln,
                             superb);
}

int shm_linear_eig_vectors(size_t n, double *A, double *wr, double *wi, double *VL,
                           double *VR) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_dgeev(LAPACK_ROW_MAJOR, VL ? 'V' : 'N', VR ? 'V' : 'N', ln, A, ln, wr, wi,
                            VL, VL ? ln : 1, VR, VR ? ln : 1);
}
