/* arclength.h (internal): the pseudo-arclength predictor-corrector that
 * follows a solution curve of F(u) = 0, F: R^n -> R^(n-1), for the
 * continuation (src/continuation/pal.c) and the stability boundaries
 * (src/boundary/trace.c). The method and its step control are in
 * arclength.c. A caller supplies F and its Jacobian and runs its own loop
 * (events, ends of the curve) around arc_step. */
#ifndef SHIMMY_ARCLENGTH_H
#define SHIMMY_ARCLENGTH_H

#include <stddef.h>

enum {
  ARC_OK = 0,       /* converged / step accepted */
  ARC_NOCONV = 1,   /* Newton did not converge (or its convergence test said diverging) */
  ARC_SINGULAR = 2, /* the problem or the bordered matrix is singular */
  ARC_DIVERGED = 3, /* an iterate is not finite */
  ARC_REJECTED = 4, /* arc_step: converged, but the corrector went far or the tangent turned too
                       much; halve the step and try again */
  ARC_SINGULAR_TANGENT = 5, /* arc_step: converged, but the tangent system is singular */
  ARC_FAIL = -1     /* the problem's evaluation failed (its own error says why) */
};

typedef struct {
  size_t n;   /* unknowns */
  size_t neq; /* equations of F: n - 1 (a curve, one constraint row added), or n (a plain
                 Newton solve, arc_newton with a == NULL) */
  void *ctx;
  /* F[neq] and its Jacobian DF (neq x n, row-major) at v. full: v is a point the caller
   * keeps (the end of a step: the problem may compute extras there). 0, > 0 singular,
   * < 0 failure. */
  int (*eval)(void *ctx, const double *v, double *F, double *DF, int full);
  /* After the Newton update d moved the iterate to v: 1 converged, 0 go on, -1 diverging. */
  int (*converged)(void *ctx, const double *v, const double *d);
  /* Divide each equation of F by its largest Jacobian entry before a solve (a singularity
   * test independent of the scale of F). */
  int equilibrate;
  /* Singular when the smallest LU pivot is <= pivot_rel times the largest entry of the
   * (equilibrated) matrix; 0: only an exact zero pivot. */
  double pivot_rel;
} arc_system;

/* Work space of n entries (F, b, ipiv) and n * n (DF, A), the caller's memory. After
 * arc_tangent, DF holds the Jacobian at the point. */
typedef struct {
  double *F, *DF, *A, *b;
  int *ipiv;
} arc_work;

/* Newton from v (in place) on [F(v); a . (v - ref)] = 0 (a == NULL: on F(v) = 0, neq = n).
 * *iters: the updates made. ARC_OK, ARC_NOCONV (max_iter reached or diverging), ARC_SINGULAR,
 * ARC_DIVERGED, ARC_FAIL. */
int arc_newton(const arc_system *s, arc_work *w, double *v, const double *a, const double *ref,
               int max_iter, int *iters);

/* Unit tangent t at v (DF evaluated there with full = 1): the solution of
 * [DF; row^T] x = e_n normalised, so that row . t > 0; row == NULL: oriented
 * so that det [DF; t^T] > 0 (the orientation of Allgower & Georg, 2.1).
 * *det (non-NULL): det [DF; row^T] (of the equilibrated matrix with s->equilibrate), the
 * branch-point test; with row == NULL its sign. ARC_OK, ARC_SINGULAR, ARC_FAIL. */
int arc_tangent(const arc_system *s, arc_work *w, const double *v, const double *row, double *t,
                double *det);

/* Step control (arclength.c). */
typedef struct {
  double ds_min, ds_max;
  double grow, shrink; /* factors of |ds| after a fast / a slow corrector */
  int fast_iter;       /* grow after at most fast_iter iterations ... */
  double grow_min_cos; /* ... and a tangent turn with cosine above this (-INFINITY: any) */
  int slow_iter;       /* shrink after at least slow_iter iterations */
  double min_cos;      /* reject a step whose tangent turns with a cosine below this ... */
  double max_correction; /* ... or whose corrector moves more than this times |ds| (0: no test) */
} arc_control;

/* One step from the point u with unit tangent t: the predictor up = u + ds t,
 * the corrector (arc_newton with the arclength condition t . (v - up) = 0)
 * to v, the tangent tn at v (arc_tangent with row t) and the acceptance test.
 * *iters, *det (may be NULL) and *cos_turn = t . tn for arc_next_ds. Returns
 * ARC_OK, ARC_REJECTED, the failure of the corrector, or of the tangent (ARC_FAIL, or
 * ARC_SINGULAR_TANGENT). */
int arc_step(const arc_system *s, arc_work *w, const arc_control *c, const double *u,
             const double *t, double ds, int max_iter, double *up, double *v, double *tn,
             int *iters, double *det, double *cos_turn);

/* The step after an accepted one (sign kept). */
double arc_next_ds(const arc_control *c, double ds, int iters, double cos_turn);

/* After a failed step: ds halved; 0 if it is still >= ds_min in size, 1 if
 * the curve cannot go on. */
int arc_halve(const arc_control *c, double *ds);

#endif
