/* dense.h (internal): the small dense linear algebra of the library, every
 * call to LAPACK in one place (src/linear/dense.c).
 *
 * Matrices are row-major; pivots are LAPACK's (1-based: row i was swapped
 * with row ipiv[i] - 1). Functions return LAPACK's info: 0 on success, k > 0
 * for a zero pivot U(k,k) or a failed iteration (the callers name the input
 * in their errors), < 0 for a bad argument. */
#ifndef SHIMMY_LINEAR_DENSE_H
#define SHIMMY_LINEAR_DENSE_H

#include <complex.h>
#include <stddef.h>

/* A x = b for one right-hand side (dgesv): A (n x n) is overwritten by its LU
 * factors, b by x. */
int shm_linear_solve(size_t n, double *A, double *b, int *ipiv);

/* PA = LU of the row-major A (dgetrf), the factors in place in LAPACK's
 * column-major layout (for shm_lu_solve, shm_lu_det, shm_lu_min_pivot; the
 * diagonal is U's). A k > 0 return is a zero pivot U(k,k); the factors are
 * still complete (LAPACK finishes the factorisation). */
int shm_lu_factor(size_t n, double *A, int *ipiv);
/* With the factors: A x = b (transpose 0) or A^T x = b (transpose 1),
 * b overwritten by x (dgetrs). */
int shm_lu_solve(size_t n, const double *LU, const int *ipiv, int transpose, double *b);
/* det A from the factors: the product of U's diagonal, one sign per swap. */
double shm_lu_det(size_t n, const double *LU, const int *ipiv);
/* min |U(k,k)|: the test of near-singularity relative to a matrix scale. */
double shm_lu_min_pivot(size_t n, const double *LU);

/* The complex counterparts (zgetrf, zgetrs), the same layout; conj_transpose
 * 1 solves A^H x = b. */
int shm_zlu_factor(size_t n, double complex *A, int *ipiv);
int shm_zlu_solve(size_t n, const double complex *LU, const int *ipiv, int conj_transpose,
                  double complex *b);
/* A z = b (zgesv), A overwritten by its factors. */
int shm_linear_zsolve(size_t n, double complex *A, double complex *b, int *ipiv);

/* Least squares: x minimising |A x - b| for the m x n A of full rank n <= m
 * (dgels, QR); A overwritten, x in b[0..n) (b has m entries). */
int shm_linear_lstsq(size_t m, size_t n, double *A, double *b);

/* Singular value decomposition of the square n x n A = U diag(S) VT
 * (dgesvd, all vectors; S descending); A destroyed. */
int shm_linear_svd(size_t n, double *A, double *S, double *U, double *VT);

/* Eigenvalues wr + i wi of the real A and, where VL / VR are non-NULL, the
 * left / right eigenvectors in LAPACK's layout (dgeev: a complex pair j,
 * j+1 has vector columns j (real part) and j+1 (imaginary part)); A
 * destroyed; unsorted. shm_eigenvalues (linear.h) gives sorted values. */
int shm_linear_eig_vectors(size_t n, double *A, double *wr, double *wi, double *VL,
                           double *VR);

#endif
