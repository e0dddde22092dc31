/* linear.h: linearisation at the equilibrium, and eigenvalues (LAPACK). */
#ifndef SHIMMY_LINEAR_H
#define SHIMMY_LINEAR_H

#include <stddef.h>

#include "shimmy/model.h"
#include "shimmy/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Jacobian J = df/dx (row-major n x n) of `model` at state x, time t and
 * mode, analytic where the model gives one, else by central differences. */
shm_status shm_jacobian(const shm_model *model, const double *p, double t, const double *x,
                        unsigned mode, double *J, shm_error *err);

/* Jacobian by central differences, whatever the model gives. Step for state j:
 * h_j = eps^(1/3) max(1, |x_j|) (truncation and rounding balanced: error
 * O(eps^(2/3)) relative). */
shm_status shm_jacobian_fd(const shm_model *model, const double *p, double t, const double *x,
                           unsigned mode, double *J, shm_error *err);

/* Eigenvalues of the real n x n matrix A (row-major; not modified) by LAPACK
 * dgeev, into re[n], im[n], sorted by descending real part; of a complex pair
 * the one with positive imaginary part first. */
shm_status shm_eigenvalues(size_t n, const double *A, double *re, double *im, shm_error *err);

/* The modes of the real n x n matrix A (row-major; not modified): its
 * eigenvalues re[n], im[n], sorted as shm_eigenvalues, and of each
 * eigenvalue i
 *   part[i*n + s]   the participation factor of state s, |r_s l_s| /
 *                   sum_j |r_j l_j| with r, l the right and left eigenvectors
 *                   (A r = lambda r, l^T A = lambda l^T): the share of state
 *                   s in the mode, in [0, 1], summing to 1 over s, the same
 *                   whatever units the states are measured in (Perez-
 *                   Arriaga, Verghese & Schweppe 1982, "Selective modal
 *                   analysis", IEEE Trans. PAS 101(9); Kundur, "Power
 *                   System Stability and Control", 1994, s. 12.8);
 *   vec_re, vec_im  [i*n + s] the right eigenvector (the mode shape),
 *                   scaled so that its component in the state of largest
 *                   participation is 1 (phases relative to that state).
 * Either output array pair may be NULL (not wanted). LAPACK dgeev with both
 * eigenvector sets: its eigenvalues may differ from shm_eigenvalues' in the
 * last bits. */
shm_status shm_eigen_modes(size_t n, const double *A, double *re, double *im, double *part,
                           double *vec_re, double *vec_im, shm_error *err);

/* Eigenvalues of the Jacobian at the model's equilibrium. */
shm_status shm_linear_eig(const shm_model *model, const double *p, double *re, double *im,
                          shm_error *err);

/* The modes (shm_eigen_modes) of the Jacobian at the model's equilibrium. */
shm_status shm_linear_modes(const shm_model *model, const double *p, double *re, double *im,
                            double *part, double *vec_re, double *vec_im, shm_error *err);

/* Roots of the real polynomial sum_{i<=n} c[i] z^i (c[n] != 0), by the
 * eigenvalues of its companion matrix, sorted as shm_eigenvalues. */
shm_status shm_poly_roots(size_t n, const double *c, double *re, double *im, shm_error *err);

#ifdef __cplusplus
}
#endif
#endif
