/* arclength.c: Keller's pseudo-arclength continuation, one step at a time.
 *
 * A solution curve of F(u) = 0, F: R^n -> R^(n-1), is followed through its
 * turning points by parametrising it with its arclength s (Keller 1977,
 * Numerical solution of bifurcation and nonlinear eigenvalue problems;
 * Allgower & Georg, Numerical Continuation Methods, Springer 1990, ch. 2
 * and 6; Doedel, Lecture notes on numerical analysis of nonlinear
 * equations, AUTO-07p documentation, ch. 2). From a point u with unit
 * tangent t, a step of length ds is
 *   predictor  up = u + ds t,
 *   corrector  Newton on [F(v); t . (v - up)] = 0, whose matrix is the
 *              bordered [DF(v); t^T], regular at a simple turning point
 *              (where DF's parameter column alone is not enough);
 *   tangent    [DF(v); t^T] tn = e_n, tn normalised: DF tn = 0 and t . tn
 *              > 0, so that the curve is followed on in the same sense;
 *              the determinant of that matrix changes sign at a simple
 *              branch point (Allgower & Georg 8.1; Kuznetsov, Elements of
 *              Applied Bifurcation Theory, 10.2).
 * The linear solves are LU with partial pivoting (src/linear, LAPACK).
 * Step control (arc_control, the values are each caller's): a step is
 * accepted when the corrector converged and the tangent turned by less
 * than acos(min_cos) and the corrector moved v at most max_correction |ds|
 * from the predictor (so that a step cannot jump to a distant part of the
 * curve), unless halving would take |ds| below ds_min; then |ds| grows by
 * `grow` (up to ds_max) after at most fast_iter Newton iterations and a turn
 * with cosine above grow_min_cos, and shrinks by `shrink` after slow_iter or
 * more; a failed or rejected step is retried with ds halved, and below
 * ds_min the curve cannot be followed on. */
#include "arclength/arclength.h"

#include <math.h>
#include <string.h>

#include "linear/dense.h"

/* Rows [0, neq) of A (and F, when non-NULL) divided by their largest
 * entry. Nonzero if a row is zero. */
static int equilibrate(size_t n, size_t neq, double *A, double *F) {
  for (size_t i = 0; i < neq; i++) {
    double rmax = 0.0;
    for (size_t j = 0; j < n; j++)
      rmax = fmax(rmax, fabs(A[i * n + j]));
    if (!(rmax > 0.0))
      return 1;
    for (size_t j = 0; j < n; j++)
      A[i * n + j] /= rmax;
    if (F)
      F[i] /= rmax;
  }
  return 0;
}

/* LU of w->A (n x n) with the singularity test of s. Nonzero if singular. */
static int factor(const arc_system *s, arc_work *w) {
  const size_t n = s->n;
  double amax = 0.0;
  if (s->pivot_rel > 0.0) {
    for (size_t i = 0; i < n * n; i++)
      amax = fmax(amax, fabs(w->A[i]));
    if (!(amax > 0.0) || !isfinite(amax))
      return 1;
  }
  if (shm_lu_factor(n, w->A, w->ipiv) != 0)
    return 1;
  return s->pivot_rel > 0.0 && shm_lu_min_pivot(n, w->A) <= s->pivot_rel * amax;
}

int arc_newton(const arc_system *s, arc_work *w, double *v, const double *a, const double *ref,
               int max_iter, int *iters) {
  const size_t n = s->n, neq = s->neq;
  if (iters)
    *iters = 0;
  for (int it = 1; it <= max_iter; it++) {
    const int r = s->eval(s->ctx, v, w->F, w->DF, 0);
    if (r != 0)
      return r < 0 ? ARC_FAIL : ARC_SINGULAR;
    memcpy(w->A, w->DF, neq * n * sizeof *w->A);
    if (a) {
      double c = 0.0;
      for (size_t i = 0; i < n; i++)
        c += a[i] * (v[i] - ref[i]);
      memcpy(w->A + neq * n, a, n * sizeof *w->A);
      w->F[neq] = c;
    }
    if (s->equilibrate && equilibrate(n, neq, w->A, w->F) != 0)
      return ARC_SINGULAR;
    for (size_t i = 0; i < n; i++)
      w->b[i] = -w->F[i];
    if (factor(s, w) != 0 || shm_lu_solve(n, w->A, w->ipiv, 0, w->b) != 0)
      return ARC_SINGULAR;
    for (size_t i = 0; i < n; i++) {
      v[i] += w->b[i];
      if (!isfinite(v[i]))
        return ARC_DIVERGED;
    }
    if (iters)
      *iters = it;
    const int c = s->converged(s->ctx, v, w->b);
    if (c != 0)
      return c > 0 ? ARC_OK : ARC_NOCONV;
  }
  return ARC_NOCONV;
}

/* The solution x of [DF; row^T] x = e_n (DF in w->DF), normalised, into t;
 * the determinant into *det; *nrm the norm before normalising. */
static int bordered_null(const arc_system *s, arc_work *w, const double *row, double *t,
                         double *det, double *nrm) {
  const size_t n = s->n, neq = n - 1;
  memcpy(w->A, w->DF, neq * n * sizeof *w->A);
  memcpy(w->A + neq * n, row, n * sizeof *w->A);
  if (s->equilibrate && equilibrate(n, neq, w->A, NULL) != 0)
    return ARC_SINGULAR;
  for (size_t i = 0; i < n; i++)
    w->b[i] = i == n - 1 ? 1.0 : 0.0;
  if (factor(s, w) != 0)
    return ARC_SINGULAR;
  if (det)
    *det = shm_lu_det(n, w->A, w->ipiv);
  if (shm_lu_solve(n, w->A, w->ipiv, 0, w->b) != 0)
    return ARC_SINGULAR;
  double q = 0.0;
  for (size_t i = 0; i < n; i++)
    q += w->b[i] * w->b[i];
  q = sqrt(q);
  if (!(q > 0.0) || !isfinite(q))
    return ARC_SINGULAR;
  for (size_t i = 0; i < n; i++)
    t[i] = w->b[i] / q;
  *nrm = q;
  return ARC_OK;
}

int arc_tangent(const arc_system *s, arc_work *w, const double *v, const double *row, double *t,
                double *det) {
  const size_t n = s->n;
  const int r = s->eval(s->ctx, v, w->F, w->DF, 1);
  if (r != 0)
    return r < 0 ? ARC_FAIL : ARC_SINGULAR;
  double nrm;
  if (row)
    return bordered_null(s, w, row, t, det, &nrm);
  /* No direction yet: border with the unit vector e_k along which the null
   * vector is largest (x_k = 1: the smallest |x|), then orient by the sign
   * of det [DF; e_k^T], which is that of det [DF; t^T]. */
  double e[n], x[n], best = INFINITY, sign = 1.0;
  int found = 0;
  for (size_t k = 0; k < n; k++) {
    for (size_t j = 0; j < n; j++)
      e[j] = j == k ? 1.0 : 0.0;
    double dk;
    if (bordered_null(s, w, e, x, &dk, &nrm) != ARC_OK || !(nrm < best))
      continue;
    best = nrm;
    sign = dk > 0 ? 1.0 : -1.0;
    memcpy(t, x, n * sizeof *t);
    found = 1;
  }
  if (!found)
    return ARC_SINGULAR;
  for (size_t j = 0; j < n; j++)
    t[j] *= sign;
  if (det)
    *det = sign;
  return ARC_OK;
}

int arc_step(const arc_system *s, arc_work *w, const arc_control *c, const double *u,
             const double *t, double ds, int max_iter, double *up, double *v, double *tn,
             int *iters, double *det, double *cos_turn) {
  const size_t n = s->n;
  for (size_t i = 0; i < n; i++)
    up[i] = v[i] = u[i] + ds * t[i];
  int r = arc_newton(s, w, v, t, up, max_iter, iters);
  if (r != ARC_OK)
    return r;
  r = arc_tangent(s, w, v, t, tn, det);
  if (r != ARC_OK)
    return r == ARC_SINGULAR ? ARC_SINGULAR_TANGENT : r;
  double dist = 0.0, cosang = 0.0;
  for (size_t i = 0; i < n; i++) {
    dist += (v[i] - up[i]) * (v[i] - up[i]);
    cosang += t[i] * tn[i];
  }
  *cos_turn = cosang;
  const int far = c->max_correction > 0.0 && sqrt(dist) > c->max_correction * fabs(ds);
  if ((far || cosang < c->min_cos) && fabs(ds) * 0.5 >= c->ds_min)
    return ARC_REJECTED;
  return ARC_OK;
}

double arc_next_ds(const arc_control *c, double ds, int iters, double cos_turn) {
  if (iters <= c->fast_iter && (c->grow_min_cos == -INFINITY || cos_turn > c->grow_min_cos))
    return copysign(fmin(fabs(ds) * c->grow, c->ds_max), ds);
  if (iters >= c->slow_iter)
    return ds * c->shrink;
  return ds;
}

int arc_halve(const arc_control *c, double *ds) {
  *ds *= 0.5;
  return fabs(*ds) < c->ds_min;
}
