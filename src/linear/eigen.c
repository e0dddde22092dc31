/* eigen.c: eigenvalues by LAPACK dgeev; polynomial roots by companion matrix
 * (the eigenvalues of the companion matrix, Golub & Van Loan 7.4.6). */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shimmy/linear.h"

typedef struct {
  double re, im;
} cplx;

/* Descending real part; ties (a conjugate pair) positive imaginary first. */
static int cmp_eig(const void *a, const void *b) {
  const cplx *x = a, *y = b;
  if (x->re != y->re)
    return x->re > y->re ? -1 : 1;
  if (x->im != y->im)
    return x->im > y->im ? -1 : 1;
  return 0;
}

shm_status shm_eigenvalues(size_t n, const double *A, double *re, double *im, shm_error *err) {
  if (n == 0)
    return SHM_OK;
  /* The matrix in LAPACK's column-major order and dgeev's workspace, given
   * (LAPACKE_dgeev would copy the matrix and ask dgeev for the workspace
   * size first, more work than the eigenvalues of a 3 x 3). 4n is above
   * dgeev's minimum 3n; more would only let dgehrd block its reduction,
   * which it does not below n = 128. */
  const size_t lwork = 4 * n;
  double *a = malloc((n * n + lwork) * sizeof *a);
  cplx *ev = malloc(n * sizeof *ev);
  if (!a || !ev) {
    free(a);
    free(ev);
    return shm_error_set(err, SHM_ENOMEM, "eigenvalues: out of memory (n = %zu)", n);
  }
  for (size_t i = 0; i < n * n; i++) {
    if (!isfinite(A[i])) {
      free(a);
      free(ev);
      return shm_error_set(err, SHM_ENONFINITE, "eigenvalues: matrix entry %zu is not finite", i);
    }
  }
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      a[j * n + i] = A[i * n + j];
  const lapack_int ln = (lapack_int)n;
  const lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', ln, a, ln, re, im, NULL,
                                             1, NULL, 1, a + n * n, (lapack_int)lwork);
  free(a);
  if (info != 0) {
    free(ev);
    return shm_error_set(err, SHM_ELAPACK, "eigenvalues: LAPACK dgeev failed (info = %d)",
                         (int)info);
  }
  /* A conjugate pair from dgeev has equal real parts exactly; keep it so. */
  for (size_t i = 0; i < n; i++)
    ev[i] = (cplx){re[i], im[i]};
  qsort(ev, n, sizeof *ev, cmp_eig);
  for (size_t i = 0; i < n; i++) {
    re[i] = ev[i].re;
    im[i] = ev[i].im;
  }
  free(ev);
  return SHM_OK;
}

/* The Jacobian at the model's equilibrium into J[n*n], in the reference mode
 * 0 (model.h): for dry friction the Jacobian without the Coulomb term, which
 * has no derivative there. */
static shm_status equilibrium_jacobian(const shm_model *model, const double *p, double *J,
                                       shm_error *err) {
  double *x = malloc(model->n_states * sizeof *x);
  if (!x)
    return shm_error_set(err, SHM_ENOMEM, "eigenvalues: out of memory");
  shm_status st;
  if (shm_model_equilibrium(model, p, x) != 0)
    st = shm_error_set(err, SHM_ENOCONV, "model '%s': no equilibrium found", model->name);
  else
    st = shm_jacobian(model, p, 0.0, x, 0u, J, err);
  free(x);
  return st;
}

shm_status shm_linear_eig(const shm_model *model, const double *p, double *re, double *im,
                          shm_error *err) {
  const size_t n = model->n_states;
  double *J = malloc(n * n * sizeof *J);
  if (!J)
    return shm_error_set(err, SHM_ENOMEM, "eigenvalues: out of memory");
  shm_status st = equilibrium_jacobian(model, p, J, err);
  if (st == SHM_OK)
    st = shm_eigenvalues(n, J, re, im, err);
  free(J);
  return st;
}

shm_status shm_linear_modes(const shm_model *model, const double *p, double *re, double *im,
                            double *part, double *vec_re, double *vec_im, shm_error *err) {
  const size_t n = model->n_states;
  double *J = malloc(n * n * sizeof *J);
  if (!J)
    return shm_error_set(err, SHM_ENOMEM, "modes: out of memory");
  shm_status st = equilibrium_jacobian(model, p, J, err);
  if (st == SHM_OK)
    st = shm_eigen_modes(n, J, re, im, part, vec_re, vec_im, err);
  free(J);
  return st;
}

shm_status shm_poly_roots(size_t n, const double *c, double *re, double *im, shm_error *err) {
  if (n == 0 || c[n] == 0.0)
    return shm_error_set(err, SHM_EINVAL, "polynomial roots: leading coefficient is zero");
  double *C = calloc(n * n, sizeof *C);
  if (!C)
    return shm_error_set(err, SHM_ENOMEM, "polynomial roots: out of memory");
  /* Companion matrix: first row -c[n-1..0]/c[n], ones on the subdiagonal. */
  for (size_t j = 0; j < n; j++)
    C[j] = -c[n - 1 - j] / c[n];
  for (size_t i = 1; i < n; i++)
    C[i * n + i - 1] = 1.0;
  shm_status st = shm_eigenvalues(n, C, re, im, err);
  free(C);
  return st;
}
