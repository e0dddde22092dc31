/* dense.c: the LAPACK calls behind dense.h (LU, complex LU, least squares,
 * SVD, eigenvectors); LAPACKE's row-major interface (Anderson et al., LAPACK
 * Users' Guide, 3rd ed., SIAM 1999). */
#include "linear/dense.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>

_Static_assert(sizeof(lapack_int) == sizeof(int), "LAPACK with 32-bit integers (LP64)");

int shm_linear_solve(size_t n, double *A, double *b, int *ipiv) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_dgesv(LAPACK_ROW_MAJOR, ln, 1, A, ln, (lapack_int *)ipiv, b, 1);
}

/* The LU functions keep the factors in LAPACK's own (column-major) layout:
 * the row-major A is transposed in place once, and LAPACK is called with no
 * copies (LAPACKE's row-major interface would allocate and transpose the
 * matrix at every factorisation and every solve, which costs more than the
 * arithmetic at the sizes used here). The numbers are those of LAPACKE's
 * row-major calls: the same matrix reaches the same LAPACK routine. NaN
 * entries are refused, as LAPACKE does (-1). */
static void transpose_in_place(size_t n, double *A) {
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      const double t = A[i * n + j];
      A[i * n + j] = A[j * n + i];
      A[j * n + i] = t;
    }
}

static void ztranspose_in_place(size_t n, double complex *A) {
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      const double complex t = A[i * n + j];
      A[i * n + j] = A[j * n + i];
      A[j * n + i] = t;
    }
}

static int has_nan(size_t n, const double *x) {
  for (size_t i = 0; i < n; i++)
    if (isnan(x[i]))
      return 1;
  return 0;
}

int shm_lu_factor(size_t n, double *A, int *ipiv) {
  if (has_nan(n * n, A))
    return -1;
  transpose_in_place(n, A);
  const lapack_int ln = (lapack_int)n;
  /* dgetf2: the unblocked LU (rank-one updates). At the sizes used here
   * (up to a few dozen) it is cheaper than dgetrf's recursive dgetrf2 and
   * its block-size query, and with the reference BLAS does the same
   * operations in the same order: each entry receives its updates column
   * by column either way (the continuation's CSVs are unchanged by it). */
  return (int)LAPACKE_dgetf2_work(LAPACK_COL_MAJOR, ln, ln, A, ln, (lapack_int *)ipiv);
}

int shm_lu_solve(size_t n, const double *LU, const int *ipiv, int transpose, double *b) {
  if (has_nan(n, b))
    return -1;
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, transpose ? 'T' : 'N', ln, 1, LU, ln,
                                  (const lapack_int *)ipiv, b, ln);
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
  for (size_t i = 0; i < n * n; i++)
    if (isnan(creal(A[i])) || isnan(cimag(A[i])))
      return -1;
  ztranspose_in_place(n, A);
  const lapack_int ln = (lapack_int)n;
  /* zgetf2: the unblocked LU (rank-one updates), the cheapest of LAPACK's
   * for the 4 x 4 to 6 x 6 matrices that the boundary tracer factors at
   * every evaluation (the recursive zgetrf2 spends more on its calls than
   * on the arithmetic at these sizes) */
  return (int)LAPACKE_zgetf2_work(LAPACK_COL_MAJOR, ln, ln, A, ln, (lapack_int *)ipiv);
}

int shm_zlu_solve(size_t n, const double complex *LU, const int *ipiv, int conj_transpose,
                  double complex *b) {
  const lapack_int ln = (lapack_int)n;
  return (int)LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, conj_transpose ? 'C' : 'N', ln, 1, LU, ln,
                                  (const lapack_int *)ipiv, b, ln);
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

/* Small matrices (the gear models' Jacobians, n <= EIG_SMALL) go to dgeev
 * directly, in its column-major order, with the workspace LAPACKE_dgeev
 * would allocate after asking dgeev for its size: 130 n when vectors are
 * wanted (dtrevc3 then back-transforms them in blocks, as it does there; a
 * smaller workspace takes its column-by-column path, which rounds the
 * vectors differently), 4 n without. The query (a second pass through
 * dgeev's parameter lookups) and the allocation were a tenth of a
 * describing-function scan, which solves thousands of 3 x 3 problems
 * (docs/benchmarks.md). Same arithmetic, same results. */
#define EIG_SMALL 32

int shm_linear_eig_vectors(size_t n, double *A, double *wr, double *wi, double *VL,
                           double *VR) {
  const lapack_int ln = (lapack_int)n;
  if (n == 0 || n > EIG_SMALL)
    return (int)LAPACKE_dgeev(LAPACK_ROW_MAJOR, VL ? 'V' : 'N', VR ? 'V' : 'N', ln, A, ln, wr,
                              wi, VL, VL ? ln : 1, VR, VR ? ln : 1);
  const size_t lwork = (VL || VR ? 130 : 4) * n;
  double a[n * n], vl[VL ? n * n : 1], vr[VR ? n * n : 1], work[lwork];
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      a[j * n + i] = A[i * n + j];
  const lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, VL ? 'V' : 'N', VR ? 'V' : 'N', ln,
                                             a, ln, wr, wi, vl, VL ? ln : 1, vr, VR ? ln : 1,
                                             work, (lapack_int)lwork);
  for (size_t i = 0; info == 0 && i < n; i++)
    for (size_t k = 0; k < n; k++) {
      if (VL)
        VL[i * n + k] = vl[k * n + i];
      if (VR)
        VR[i * n + k] = vr[k * n + i];
    }
  return (int)info;
}
