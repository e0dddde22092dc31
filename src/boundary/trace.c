/* trace.c: one half-branch of a boundary, by pseudo-arclength continuation.
 *
 * Unknowns u = (X, Y[, Omega]) in box-scaled units; the steps are the
 * pseudo-arclength engine's (src/arclength: Keller's predictor-corrector
 * with the bordered corrector and tangent, Allgower & Georg, Numerical
 * Continuation Methods, ch. 2), on the defining system of bordered.c.
 * Step control: from step_init; halve when Newton fails or the tangent
 * turns by more than max_angle; grow by 1.5 (up to step_max) after at most
 * 3 Newton iterations and a turn below max_angle / 2, shrink by 0.7 after 6
 * or more. Turning points need nothing special in this parametrisation. The
 * branch ends exactly on the box (a Newton solve with the edge coordinate
 * fixed), at Omega = 0 (the complex-root curve meets a real-root curve),
 * when it returns to its start (closed curve), or on failure at the
 * smallest step. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

static int push(bnd_half *h, const double *u, size_t m) {
  if (h->n == h->cap) {
    const size_t cap = h->cap ? 2 * h->cap : 256;
    double *nu = realloc(h->u, cap * 3 * sizeof *nu);
    if (!nu)
      return -1;
    h->u = nu;
    h->cap = cap;
  }
  double *d = h->u + 3 * h->n;
  d[0] = u[0];
  d[1] = u[1];
  d[2] = m > 2 ? u[2] : 0.0;
  h->n++;
  return 0;
}

void bnd_half_free(bnd_half *h) {
  if (!h)
    return;
  free(h->u);
  memset(h, 0, sizeof *h);
}

static double dist(const double *a, const double *b, size_t m) {
  double s = 0.0;
  for (size_t j = 0; j < m; j++)
    s += (a[j] - b[j]) * (a[j] - b[j]);
  return sqrt(s);
}

/* Distance from point q to the segment [a, b]. */
static double seg_dist(const double *q, const double *a, const double *b, size_t m) {
  double ab2 = 0.0, t = 0.0;
  for (size_t j = 0; j < m; j++) {
    ab2 += (b[j] - a[j]) * (b[j] - a[j]);
    t += (q[j] - a[j]) * (b[j] - a[j]);
  }
  t = ab2 > 0 ? fmin(1.0, fmax(0.0, t / ab2)) : 0.0;
  double s = 0.0;
  for (size_t j = 0; j < m; j++) {
    const double d = q[j] - (a[j] + t * (b[j] - a[j]));
    s += d * d;
  }
  return sqrt(s);
}

static void end_with(bnd_half *h, shm_boundary_end end, const bnd_sys *s, const double *u,
                     const char *detail) {
  h->end = end;
  const bnd_ctx *ctx = s->ctx;
  const double x = ctx->lo[0] + u[0] * (ctx->hi[0] - ctx->lo[0]);
  const double y = ctx->lo[1] + u[1] * (ctx->hi[1] - ctx->lo[1]);
  snprintf(h->msg, sizeof h->msg, "%s at %s = %.10g, %s = %.10g%s%s",
           shm_boundary_end_message(end), ctx->m->params[ctx->idx[0]].name, x,
           ctx->m->params[ctx->idx[1]].name, y, detail ? ": " : "", detail ? detail : "");
}

/* The accepted step u -> u1 left the box: locate the exit exactly. Returns
 * 0 with the edge point in e and *which the coordinate (2: Omega). */
static int locate_exit(bnd_sys *s, const double *u, const double *u1,
                       const shm_boundary_options *opt, double *e, size_t *which) {
  const size_t m = s->m;
  double fbest = 2.0, bval = 0.0;
  size_t kbest = 0;
  for (size_t k = 0; k < m; k++) {
    double bound;
    if (k < 2 && u1[k] < 0.0)
      bound = 0.0;
    else if (k < 2 && u1[k] > 1.0)
      bound = 1.0;
    else if (k == 2 && u1[k] <= 0.0)
      bound = 0.0;
    else
      continue;
    const double den = u1[k] - u[k];
    const double f = den != 0.0 ? (bound - u[k]) / den : 0.0;
    if (f < fbest) {
      fbest = fmax(0.0, f);
      kbest = k;
      bval = bound;
    }
  }
  for (size_t j = 0; j < m; j++)
    e[j] = u[j] + fbest * (u1[j] - u[j]);
  double a[3] = {0, 0, 0};
  a[kbest] = 1.0;
  int it;
  *which = kbest;
  if (bnd_newton(s, e, a, bval, opt->newton_tol, opt->newton_max_iter, &it) != 0)
    return 1;
  e[kbest] = bval; /* exact */
  return 0;
}

static int inside(const double *u, size_t m) {
  if (u[0] < 0.0 || u[0] > 1.0 || u[1] < 0.0 || u[1] > 1.0)
    return 0;
  return m < 3 || u[2] > 0.0;
}

void bnd_trace(bnd_sys *s, const double *u0, int dir, const shm_boundary_options *opt,
               bnd_half *h) {
  const size_t m = s->m;
  /* all three entries defined also for m = 2: the compiler may test u1[2]
   * ahead of locate_exit's loop (which never uses it then) */
  double u[3] = {0, 0, 0}, t[3] = {0, 0, 0}, t0[3], u1[3] = {0, 0, 0}, t1[3] = {0, 0, 0},
         up[3] = {0, 0, 0};
  memset(h, 0, sizeof *h);
  h->end = SHM_END_EVAL;
  memcpy(u, u0, m * sizeof *u);
  if (push(h, u, m)) {
    end_with(h, SHM_END_EVAL, s, u, "out of memory");
    return;
  }
  int r = bnd_tangent(s, u, NULL, t);
  if (r != 0) {
    end_with(h, r < 0 ? SHM_END_EVAL : SHM_END_SINGULAR, s, u,
             r < 0 ? s->ctx->err.msg : "no tangent at the seed");
    return;
  }
  bnd_border_update(s->ctx);
  for (size_t j = 0; j < m; j++)
    t[j] *= dir;
  memcpy(t0, t, sizeof t);
  bnd_arc e;
  bnd_arc_init(&e, s, opt->newton_tol);
  const arc_control ctl = {opt->step_min, opt->step_max, 1.5, 0.7, 3, cos(0.5 * opt->max_angle),
                           6, cos(opt->max_angle), 0.0};
  double step = opt->step_init, arc = 0.0;
  const long max_tries = (long)(opt->max_points * 20 + 1000);
  for (long tries = 0; tries < max_tries; tries++) {
    if (h->n >= opt->max_points) {
      end_with(h, SHM_END_MAX_POINTS, s, u, NULL);
      return;
    }
    int iters = 0;
    double cosang = 1.0;
    r = arc_step(&e.sys, &e.w, &ctl, u, t, step, opt->newton_max_iter, up, u1, t1, &iters, NULL,
                 &cosang);
    if (r == ARC_FAIL) {
      end_with(h, SHM_END_EVAL, s, u, s->ctx->err.msg);
      return;
    }
    if (r == ARC_REJECTED) {
      step *= 0.5;
      continue;
    }
    if (r != ARC_OK) {
      if (arc_halve(&ctl, &step)) {
        const int singular = r == ARC_SINGULAR || r == ARC_SINGULAR_TANGENT;
        end_with(h, singular ? SHM_END_SINGULAR : SHM_END_NEWTON, s, u,
                 singular ? "the defining system is singular" : "no convergence");
        return;
      }
      continue;
    }
    const double seg = dist(u, u1, m);
    if (!inside(u1, m)) {
      double ex[3];
      size_t which;
      if (locate_exit(s, u, u1, opt, ex, &which) != 0) {
        end_with(h, SHM_END_NEWTON, s, u, "could not locate the exit from the box");
        return;
      }
      if (dist(ex, u, m) > 1e-12 && push(h, ex, m)) {
        end_with(h, SHM_END_EVAL, s, u, "out of memory");
        return;
      }
      h->end = which == 2 ? SHM_END_OMEGA_ZERO : SHM_END_EDGE;
      h->msg[0] = '\0';
      return;
    }
    /* Closure: the new segment passes the start, heading as at the start. */
    arc += seg;
    if (arc > 4.0 * seg && h->n > 3) {
      double dot = 0.0;
      for (size_t j = 0; j < m; j++)
        dot += t0[j] * t1[j];
      if (dot > 0.5 && seg_dist(u0, u, u1, m) < 0.3 * seg + 1e-12) {
        if (push(h, u0, m)) {
          end_with(h, SHM_END_EVAL, s, u, "out of memory");
          return;
        }
        h->closed = 1;
        h->end = SHM_END_CLOSED;
        h->msg[0] = '\0';
        return;
      }
    }
    if (push(h, u1, m)) {
      end_with(h, SHM_END_EVAL, s, u, "out of memory");
      return;
    }
    bnd_border_update(s->ctx);
    memcpy(u, u1, m * sizeof *u);
    memcpy(t, t1, m * sizeof *t);
    step = arc_next_ds(&ctl, step, iters, cosang);
  }
  end_with(h, SHM_END_NEWTON, s, u, "too many rejected steps");
}
