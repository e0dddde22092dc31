/* internal.h: shared between the files of the boundary module (not public). */
#ifndef SHIMMY_BOUNDARY_INTERNAL_H
#define SHIMMY_BOUNDARY_INTERNAL_H

#include <complex.h>
#include <stddef.h>

#include "arclength/arclength.h"
#include "shimmy/boundary.h"

/* A model restricted to a line or a plane of parameters. Free parameters are
 * box-scaled: X = (p_x - lo_x) / (hi_x - lo_x). The unknown vector u of the
 * defining system is (X[, Y][, Omega]) with Omega = omega / omega_scale. */
typedef struct {
  const shm_params *ps;
  const shm_model *m;
  size_t n;   /* states */
  size_t dim; /* free parameters: 1 (line) or 2 (plane) */
  size_t nidx;
  size_t idx[2 + SHM_BOUNDARY_MAX_FIXED];
  double val[2 + SHM_BOUNDARY_MAX_FIXED]; /* SI, [0..dim) free */
  double lo[2], hi[2];
  /* workspaces */
  double *p, *x, *J, *Jp, *Jm, *re, *im;
  double complex *B, *v, *w, *b, *c, *t1;
  int *piv;
  long n_eval;
  shm_error err; /* last evaluation failure */
} bnd_ctx;

shm_status bnd_ctx_init(bnd_ctx *ctx, const shm_params *ps, size_t dim, const size_t *free_idx,
                        const double *lo, const double *hi, size_t n_fixed, const size_t *fixed,
                        const double *fixed_si, shm_error *err);
void bnd_ctx_free(bnd_ctx *ctx);

/* Parameter vector at box-scaled free coordinates X[dim] into ctx->p. */
void bnd_params(bnd_ctx *ctx, const double *X);
/* Jacobian at X into J (n x n). 0 on success. */
int bnd_jacobian(bnd_ctx *ctx, const double *X, double *J);
/* Eigenvalues at X into ctx->re, ctx->im. 0 on success. */
int bnd_eig(bnd_ctx *ctx, const double *X);
/* Number of eigenvalues with Re > 0 at X (-1 on failure). */
int bnd_unstable(bnd_ctx *ctx, const double *X);

/* The bordered function g at (X, omega) [rad/s], with derivatives dg[j] =
 * dg/dX_j (j < dim) and dg[dim] = dg/domega when dg is non-NULL.
 * Returns 0, 1 if the bordered matrix is singular, -1 if the model failed. */
int bnd_g(bnd_ctx *ctx, const double *X, double omega, double complex *g, double complex *dg);
/* New bordering vectors from the null vectors of J - i omega I at X (inverse
 * iteration): before a solve from a fresh point. 0 on success. */
int bnd_border_init(bnd_ctx *ctx, const double *X, double omega);
/* Bordering vectors from the last bnd_g solution (after an accepted step). */
void bnd_border_update(bnd_ctx *ctx);

/* Test functions from the eigenvalues in ctx->re/im: sign of det J and of
 * prod_{i<j} (lambda_i + lambda_j). */
int bnd_sign_det(const bnd_ctx *ctx);
int bnd_sign_hopf(const bnd_ctx *ctx);

/* The defining system F(u) = 0 in the unknowns u (length m = dim + complex),
 * solved by Newton with an optional linear constraint a . u = a0 (a NULL: no
 * constraint; then m must equal the number of equations). */
typedef struct {
  bnd_ctx *ctx;
  int complex_kind;   /* 1: lambda = i omega, 0: lambda = 0 */
  double omega_scale; /* omega = Omega * omega_scale */
  size_t m;           /* unknowns */
  size_t neq;         /* equations: 2 (complex) or 1 */
} bnd_sys;

/* F and its Jacobian DF (neq x m, row-major) at u; 0, 1 singular border, -1 model. */
int bnd_sys_eval(bnd_sys *s, const double *u, double *F, double *DF);

/* The defining system for the pseudo-arclength engine (src/arclength), with
 * its work space: Newton converged when no unknown moves by more than tol,
 * rows equilibrated, singular below a relative pivot of 1e-13. */
typedef struct {
  bnd_sys *s;
  double tol;
  arc_system sys;
  arc_work w;
  double F[3], DF[9], A[9], b[3];
  int ipiv[3];
} bnd_arc;
void bnd_arc_init(bnd_arc *a, bnd_sys *s, double tol);

/* Newton from u (overwritten) with the engine; a: a unit vector or NULL.
 * Returns 0 converged, 1 not converged, 2 singular, -1 model failure;
 * *iters the iterations used. */
int bnd_newton(bnd_sys *s, double *u, const double *a, double a0, double tol, int max_iter,
               int *iters);
/* Unit tangent of the solution curve at u (null vector of DF, m = neq + 1),
 * oriented along `prev` when given, else so that det [DF; t^T] > 0. 0, or 2
 * singular, -1 model failure. */
int bnd_tangent(bnd_sys *s, const double *u, const double *prev, double *t);

/* A traced branch in box-scaled unknowns (u per point: X, Y, Omega). */
typedef struct {
  size_t n, cap;
  double *u; /* [n * 3] */
  shm_boundary_end end;
  char msg[200];
  int closed;
} bnd_half;

/* Trace from u0 (a solution) in direction `dir` (+1/-1 along the initial
 * tangent). Fills h (h->u[0] = u0). stop_at_start: detect closure. */
void bnd_trace(bnd_sys *s, const double *u0, int dir, const shm_boundary_options *opt,
               bnd_half *h);
void bnd_half_free(bnd_half *h);

#endif
