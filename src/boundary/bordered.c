/* bordered.c: the defining function of a stability boundary, by bordering.
 *
 * With M = J(p) - i omega I (n x n) and bordering vectors b, c, the
 * (n+1) x (n+1) system
 *     [ M   b ] [v]   [0]
 *     [ c^H 0 ] [g] = [1]
 * gives a scalar g(p, omega) that vanishes exactly where M is singular, i.e.
 * where lambda = i omega is an eigenvalue of J (omega = 0: det J = 0). The
 * bordered matrix stays well conditioned near the curve as long as b and c
 * approximate the left and right null vectors of M (they are refreshed after
 * every accepted continuation step). With the adjoint solution
 * [w; h]^H B = [0, 1], dg/dtheta = -w^H (dM/dtheta) v (Govaerts 2000, s. 3.3),
 * so dg/domega = i w^H v and dg/dp_j = -w^H (dJ/dp_j) v, dJ/dp_j by central
 * differences (step eps^(1/3) max(|p_j|, box width); the error only slows
 * Newton, it does not move the solution, whose residual is exact).
 * Linear algebra: complex LU with partial pivoting (LAPACK, src/linear);
 * Newton and the tangent of the defining system are the pseudo-arclength
 * engine's (src/arclength), rows equilibrated. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "linear/dense.h"
#include "shimmy/linear.h"

/* --- complex LU (LAPACK, src/linear) ------------------------------------ */

/* PA = LU in place. Returns 1 on a zero pivot, replaced by a tiny one so
 * that inverse iteration still works. */
static int clu_factor(size_t N, double complex *A, int *piv) {
  if (shm_zlu_factor(N, A, piv) == 0)
    return 0;
  double amax = 0.0;
  for (size_t i = 0; i < N * N; i++)
    amax = fmax(amax, cabs(A[i]));
  const double tiny = (amax > 0 ? amax : 1.0) * DBL_EPSILON * DBL_EPSILON;
  for (size_t k = 0; k < N; k++)
    if (A[k * N + k] == 0.0)
      A[k * N + k] = tiny;
  return 1;
}

static double cnorm(size_t n, const double complex *v) {
  double s = 0.0;
  for (size_t i = 0; i < n; i++)
    s += creal(v[i]) * creal(v[i]) + cimag(v[i]) * cimag(v[i]);
  return sqrt(s);
}

/* --- context ------------------------------------------------------------- */

shm_status bnd_ctx_init(bnd_ctx *ctx, const shm_params *ps, size_t dim, const size_t *free_idx,
                        const double *lo, const double *hi, size_t n_fixed, const size_t *fixed,
                        const double *fixed_si, shm_error *err) {
  memset(ctx, 0, sizeof *ctx);
  ctx->ps = ps;
  ctx->m = ps->model;
  ctx->n = ps->model->n_states;
  ctx->dim = dim;
  if (n_fixed > SHM_BOUNDARY_MAX_FIXED)
    return shm_error_set(err, SHM_EINVAL, "boundary: at most %d fixed parameters",
                         SHM_BOUNDARY_MAX_FIXED);
  for (size_t j = 0; j < dim; j++) {
    ctx->idx[j] = free_idx[j];
    ctx->lo[j] = lo[j];
    ctx->hi[j] = hi[j];
    ctx->val[j] = lo[j];
  }
  for (size_t j = 0; j < n_fixed; j++) {
    ctx->idx[dim + j] = fixed[j];
    ctx->val[dim + j] = fixed_si[j];
  }
  ctx->nidx = dim + n_fixed;
  const size_t n = ctx->n, N = n + 1;
  ctx->p = malloc((ps->model->n_params + 1) * sizeof *ctx->p);
  ctx->x = malloc((n + 1) * sizeof *ctx->x);
  ctx->J = malloc(n * n * sizeof *ctx->J);
  ctx->Jp = malloc(n * n * sizeof *ctx->Jp);
  ctx->Jm = malloc(n * n * sizeof *ctx->Jm);
  ctx->re = malloc(n * sizeof *ctx->re);
  ctx->im = malloc(n * sizeof *ctx->im);
  ctx->B = malloc(N * N * sizeof *ctx->B);
  ctx->v = malloc(N * sizeof *ctx->v);
  ctx->w = malloc(N * sizeof *ctx->w);
  ctx->b = malloc(n * sizeof *ctx->b);
  ctx->c = malloc(n * sizeof *ctx->c);
  ctx->t1 = malloc(n * sizeof *ctx->t1);
  ctx->piv = malloc(N * sizeof *ctx->piv);
  if (!ctx->p || !ctx->x || !ctx->J || !ctx->Jp || !ctx->Jm || !ctx->re || !ctx->im || !ctx->B ||
      !ctx->v || !ctx->w || !ctx->b || !ctx->c || !ctx->t1 || !ctx->piv) {
    bnd_ctx_free(ctx);
    return shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
  }
  for (size_t i = 0; i < n; i++)
    ctx->b[i] = ctx->c[i] = 1.0 / sqrt((double)n);
  return SHM_OK;
}

void bnd_ctx_free(bnd_ctx *ctx) {
  if (!ctx)
    return;
  free(ctx->p);
  free(ctx->x);
  free(ctx->J);
  free(ctx->Jp);
  free(ctx->Jm);
  free(ctx->re);
  free(ctx->im);
  free(ctx->B);
  free(ctx->v);
  free(ctx->w);
  free(ctx->b);
  free(ctx->c);
  free(ctx->t1);
  free(ctx->piv);
  memset(ctx, 0, sizeof *ctx);
}

void bnd_params(bnd_ctx *ctx, const double *X) {
  for (size_t j = 0; j < ctx->dim; j++)
    ctx->val[j] = ctx->lo[j] + X[j] * (ctx->hi[j] - ctx->lo[j]);
  shm_params_eval(ctx->ps, ctx->nidx, ctx->idx, ctx->val, ctx->p);
}

/* Jacobian at the current ctx->p. */
static int jacobian_at_p(bnd_ctx *ctx, double *J) {
  ctx->n_eval++;
  if (shm_model_equilibrium(ctx->m, ctx->p, ctx->x) != 0) {
    shm_error_set(&ctx->err, SHM_ENOCONV, "model '%s': no equilibrium found", ctx->m->name);
    return -1;
  }
  /* the reference mode 0, as every linear analysis (model.h) */
  if (shm_jacobian(ctx->m, ctx->p, 0.0, ctx->x, 0u, J, &ctx->err) != SHM_OK)
    return -1;
  for (size_t i = 0; i < ctx->n * ctx->n; i++)
    if (!isfinite(J[i])) {
      shm_error_set(&ctx->err, SHM_ENONFINITE, "model '%s': Jacobian not finite",
                    ctx->m->name);
      return -1;
    }
  return 0;
}

int bnd_jacobian(bnd_ctx *ctx, const double *X, double *J) {
  bnd_params(ctx, X);
  return jacobian_at_p(ctx, J);
}

int bnd_eig(bnd_ctx *ctx, const double *X) {
  if (bnd_jacobian(ctx, X, ctx->J) != 0)
    return -1;
  return shm_eigenvalues(ctx->n, ctx->J, ctx->re, ctx->im, &ctx->err) == SHM_OK ? 0 : -1;
}

int bnd_unstable(bnd_ctx *ctx, const double *X) {
  if (bnd_eig(ctx, X) != 0)
    return -1;
  int k = 0;
  for (size_t i = 0; i < ctx->n; i++)
    k += ctx->re[i] > 0.0;
  return k;
}

int bnd_sign_det(const bnd_ctx *ctx) {
  int s = 1;
  for (size_t i = 0; i < ctx->n; i++)
    if (ctx->im[i] == 0.0)
      s *= ctx->re[i] > 0 ? 1 : (ctx->re[i] < 0 ? -1 : 0);
  return s;
}

/* Pairs of a conjugate pair contribute sign(2 Re); pairs with a complex
 * member otherwise |.|^2 > 0; pairs of two real eigenvalues sign(sum). */
int bnd_sign_hopf(const bnd_ctx *ctx) {
  int s = 1;
  for (size_t i = 0; i < ctx->n; i++) {
    if (ctx->im[i] > 0.0)
      s *= ctx->re[i] > 0 ? 1 : (ctx->re[i] < 0 ? -1 : 0);
    if (ctx->im[i] != 0.0)
      continue;
    for (size_t j = i + 1; j < ctx->n; j++)
      if (ctx->im[j] == 0.0) {
        const double sum = ctx->re[i] + ctx->re[j];
        s *= sum > 0 ? 1 : (sum < 0 ? -1 : 0);
      }
  }
  return s;
}

/* Fill B = [[J - i omega I, b], [c^H, 0]] from ctx->J and factor it. */
static int factor_bordered(bnd_ctx *ctx, double omega) {
  const size_t n = ctx->n, N = n + 1;
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < n; j++)
      ctx->B[i * N + j] = ctx->J[i * n + j];
    ctx->B[i * N + i] -= I * omega;
    ctx->B[i * N + n] = ctx->b[i];
    ctx->B[n * N + i] = conj(ctx->c[i]);
  }
  ctx->B[n * N + n] = 0.0;
  return clu_factor(N, ctx->B, ctx->piv);
}

/* w^H A v for a real n x n matrix A. */
static double complex whav(size_t n, const double complex *w, const double *A,
                           const double complex *v) {
  double complex s = 0.0;
  for (size_t i = 0; i < n; i++) {
    double complex r = 0.0;
    for (size_t j = 0; j < n; j++)
      r += A[i * n + j] * v[j];
    s += conj(w[i]) * r;
  }
  return s;
}

int bnd_g(bnd_ctx *ctx, const double *X, double omega, double complex *g, double complex *dg) {
  const size_t n = ctx->n, N = n + 1;
  if (bnd_jacobian(ctx, X, ctx->J) != 0)
    return -1;
  if (factor_bordered(ctx, omega) != 0)
    return 1;
  for (size_t i = 0; i < N; i++)
    ctx->v[i] = 0.0;
  ctx->v[n] = 1.0;
  shm_zlu_solve(N, ctx->B, ctx->piv, 0, ctx->v);
  *g = ctx->v[n];
  for (size_t i = 0; i < N; i++)
    ctx->w[i] = 0.0;
  ctx->w[n] = 1.0;
  shm_zlu_solve(N, ctx->B, ctx->piv, 1, ctx->w);
  for (size_t i = 0; i < N; i++)
    if (!isfinite(creal(ctx->v[i])) || !isfinite(cimag(ctx->v[i])) ||
        !isfinite(creal(ctx->w[i])) || !isfinite(cimag(ctx->w[i])))
      return 1;
  if (!dg)
    return 0;
  const double h_rel = cbrt(DBL_EPSILON);
  for (size_t j = 0; j < ctx->dim; j++) {
    const double width = ctx->hi[j] - ctx->lo[j];
    const double pj = ctx->lo[j] + X[j] * width;
    const double h = h_rel * fmax(fabs(pj), fabs(width));
    const double save = ctx->val[j];
    bnd_params(ctx, X);
    ctx->val[j] = pj + h;
    shm_params_eval(ctx->ps, ctx->nidx, ctx->idx, ctx->val, ctx->p);
    if (jacobian_at_p(ctx, ctx->Jp) != 0)
      return -1;
    ctx->val[j] = pj - h;
    shm_params_eval(ctx->ps, ctx->nidx, ctx->idx, ctx->val, ctx->p);
    if (jacobian_at_p(ctx, ctx->Jm) != 0)
      return -1;
    ctx->val[j] = save;
    const double dp = (pj + h) - (pj - h);
    for (size_t i = 0; i < n * n; i++)
      ctx->Jp[i] = (ctx->Jp[i] - ctx->Jm[i]) / dp * width;
    dg[j] = -whav(n, ctx->w, ctx->Jp, ctx->v);
  }
  double complex wv = 0.0;
  for (size_t i = 0; i < n; i++)
    wv += conj(ctx->w[i]) * ctx->v[i];
  dg[ctx->dim] = I * wv;
  bnd_params(ctx, X);
  return 0;
}

int bnd_border_init(bnd_ctx *ctx, const double *X, double omega) {
  const size_t n = ctx->n;
  if (bnd_jacobian(ctx, X, ctx->J) != 0)
    return -1;
  /* Factor M = J - i omega I alone (n x n, in the top-left of B's storage). */
  double complex *M = ctx->B;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      M[i * n + j] = ctx->J[i * n + j] - (i == j ? I * omega : 0.0);
  clu_factor(n, M, ctx->piv);
  double complex *v = ctx->v, *w = ctx->w;
  for (size_t i = 0; i < n; i++)
    v[i] = w[i] = 1.0 + 0.1 * (double)i; /* not orthogonal to a null vector, generically */
  for (int it = 0; it < 3; it++) {
    shm_zlu_solve(n, M, ctx->piv, 0, v);
    shm_zlu_solve(n, M, ctx->piv, 1, w);
    const double nv = cnorm(n, v), nw = cnorm(n, w);
    if (!(nv > 0 && isfinite(nv) && nw > 0 && isfinite(nw)))
      return 1;
    for (size_t i = 0; i < n; i++) {
      v[i] /= nv;
      w[i] /= nw;
    }
  }
  for (size_t i = 0; i < n; i++) {
    ctx->c[i] = v[i];
    ctx->b[i] = w[i];
  }
  return 0;
}

void bnd_border_update(bnd_ctx *ctx) {
  const size_t n = ctx->n;
  const double nv = cnorm(n, ctx->v), nw = cnorm(n, ctx->w);
  if (!(nv > 0 && isfinite(nv) && nw > 0 && isfinite(nw)))
    return;
  for (size_t i = 0; i < n; i++) {
    ctx->c[i] = ctx->v[i] / nv;
    ctx->b[i] = ctx->w[i] / nw;
  }
}

/* --- the defining system and Newton -------------------------------------- */

int bnd_sys_eval(bnd_sys *s, const double *u, double *F, double *DF) {
  bnd_ctx *ctx = s->ctx;
  const double omega = s->complex_kind ? u[ctx->dim] * s->omega_scale : 0.0;
  double complex g, dg[3];
  const int r = bnd_g(ctx, u, omega, &g, DF ? dg : NULL);
  if (r != 0)
    return r;
  F[0] = creal(g);
  if (s->complex_kind)
    F[1] = cimag(g);
  if (!DF)
    return 0;
  for (size_t j = 0; j < s->m; j++) {
    const double complex d = j < ctx->dim ? dg[j] : dg[ctx->dim] * s->omega_scale;
    DF[j] = creal(d);
    if (s->complex_kind)
      DF[s->m + j] = cimag(d);
  }
  return 0;
}

/* The engine's view of the defining system: eval is bnd_sys_eval, and
 * Newton has converged when no unknown moved by more than tol (diverging
 * when one moved by more than half the box). */
static int arc_eval(void *ctx, const double *u, double *F, double *DF, int full) {
  (void)full;
  return bnd_sys_eval(((bnd_arc *)ctx)->s, u, F, DF);
}

static int arc_converged(void *ctx, const double *u, const double *d) {
  (void)u;
  const bnd_arc *a = ctx;
  double dmax = 0.0;
  for (size_t j = 0; j < a->s->m; j++)
    dmax = fmax(dmax, fabs(d[j]));
  return dmax > 0.5 ? -1 : dmax <= a->tol;
}

void bnd_arc_init(bnd_arc *a, bnd_sys *s, double tol) {
  a->s = s;
  a->tol = tol;
  a->sys = (arc_system){s->m, s->neq, a, arc_eval, arc_converged, 1, 1e-13};
  a->w = (arc_work){a->F, a->DF, a->A, a->b, a->ipiv};
}

int bnd_newton(bnd_sys *s, double *u, const double *a, double a0, double tol, int max_iter,
               int *iters) {
  bnd_arc e;
  bnd_arc_init(&e, s, tol);
  double ref[3] = {0, 0, 0};
  for (size_t j = 0; a && j < s->m; j++)
    ref[j] = a0 * a[j];
  const int r = arc_newton(&e.sys, &e.w, u, a, ref, max_iter, iters);
  return r == ARC_OK ? 0 : r == ARC_FAIL ? -1 : r == ARC_SINGULAR ? 2 : 1;
}

int bnd_tangent(bnd_sys *s, const double *u, const double *prev, double *t) {
  bnd_arc e;
  bnd_arc_init(&e, s, 0.0);
  const int r = arc_tangent(&e.sys, &e.w, u, prev, t, NULL);
  return r == ARC_OK ? 0 : r == ARC_FAIL ? -1 : 2;
}
