/* boundary.c: every stability boundary in a box of two parameters.
 *
 * Seeds from the scan grid (scan.c), in grid order: a seed whose grid edge a
 * traced branch of its kind already crosses is a duplicate; otherwise it is
 * located by bisection, classified (a neutral saddle is dropped), refined by
 * Newton with the edge coordinate fixed, checked once more against the traced
 * branches (merge_tol), and traced both ways (trace.c); a closed curve is
 * traced once. Then each point gets the side with more unstable eigenvalues:
 * eigenvalues at the two points offset by side_offset along the normal
 * (box-scaled; the tangent from the neighbouring points). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "scan.h"
#include "shimmy/linear.h"

const char *shm_boundary_kind_name(shm_boundary_kind kind) {
  return kind == SHM_BOUNDARY_REAL ? "real" : "complex";
}

static const char *const end_names[] = {
#define SHM_END_NAME(name, word, msg) word,
    SHM_BOUNDARY_END_LIST(SHM_END_NAME)
#undef SHM_END_NAME
};
static const char *const end_msgs[] = {
#define SHM_END_MSG(name, word, msg) msg,
    SHM_BOUNDARY_END_LIST(SHM_END_MSG)
#undef SHM_END_MSG
};

const char *shm_boundary_end_name(shm_boundary_end end) {
  return (size_t)end < sizeof end_names / sizeof end_names[0] ? end_names[end] : "unknown";
}

const char *shm_boundary_end_message(shm_boundary_end end) {
  return (size_t)end < sizeof end_msgs / sizeof end_msgs[0] ? end_msgs[end] : "unknown";
}

void shm_boundary_options_default(shm_boundary_options *opt) {
  opt->scan_nx = 41;
  opt->scan_ny = 41;
  opt->step_init = 0.002;
  opt->step_max = 0.005;
  opt->step_min = 1e-7;
  opt->max_angle = 0.1;
  opt->newton_tol = 1e-12;
  opt->newton_max_iter = 8;
  opt->max_points = 200000;
  opt->side_offset = 1e-4;
  opt->merge_tol = 1e-3;
  opt->want_complex = 1;
  opt->want_real = 1;
}

void shm_boundary_result_free(shm_boundary_result *res) {
  if (!res)
    return;
  for (size_t i = 0; i < res->n_branches; i++)
    free(res->branch[i].pt);
  free(res->branch);
  free(res->region);
  free(res->failure);
  free(res->scan_x);
  free(res->scan_y);
  free(res->scan_n_unstable);
  free(res->scan_max_re);
  memset(res, 0, sizeof *res);
}

static shm_status check_range(const shm_model *m, size_t i, double lo, double hi,
                              const char *axis, shm_error *err) {
  const shm_param_info *pi = &m->params[i];
  if (!isfinite(lo) || !isfinite(hi))
    return shm_error_set(err, SHM_ERANGE, "%s %s: the range must be finite", axis, pi->name);
  if (!(lo < hi))
    return shm_error_set(err, SHM_ERANGE,
                         "%s %s: the range is empty or inverted (%g >= %g %s)", axis, pi->name,
                         shm_param_to_display(m, i, lo), shm_param_to_display(m, i, hi),
                         pi->unit);
  shm_error e2;
  for (int k = 0; k < 2; k++) {
    const double v = shm_param_to_display(m, i, k ? hi : lo);
    if (shm_param_check_value(m, i, v, &e2) != SHM_OK)
      return shm_error_set(err, SHM_ERANGE, "%s: %s", axis, e2.msg);
  }
  return SHM_OK;
}

shm_status shm_boundary_check(const shm_boundary_problem *pb, shm_error *err) {
  if (!pb || !pb->ps || !pb->ps->model)
    return shm_error_set(err, SHM_EINVAL, "boundary: no parameter set");
  const shm_model *m = pb->ps->model;
  if (pb->x >= m->n_params || pb->y >= m->n_params)
    return shm_error_set(err, SHM_EINVAL, "boundary: parameter index out of range");
  if (pb->x == pb->y)
    return shm_error_set(err, SHM_EINVAL,
                         "boundary: x and y are the same parameter '%s' (need two)",
                         m->params[pb->x].name);
  if (pb->n_fixed > SHM_BOUNDARY_MAX_FIXED)
    return shm_error_set(err, SHM_EINVAL, "boundary: at most %d fixed parameters",
                         SHM_BOUNDARY_MAX_FIXED);
  for (size_t j = 0; j < pb->n_fixed; j++) {
    if (pb->fixed[j] >= m->n_params)
      return shm_error_set(err, SHM_EINVAL, "boundary: parameter index out of range");
    if (pb->fixed[j] == pb->x || pb->fixed[j] == pb->y)
      return shm_error_set(err, SHM_EINVAL,
                           "boundary: the family parameter '%s' is also an axis",
                           m->params[pb->fixed[j]].name);
  }
  shm_status st = check_range(m, pb->x, pb->x_lo, pb->x_hi, "x", err);
  if (st == SHM_OK)
    st = check_range(m, pb->y, pb->y_lo, pb->y_hi, "y", err);
  return st;
}

shm_status shm_unstable_count(const shm_model *model, const double *p, int *n_unstable,
                              double *max_re, shm_error *err) {
  const size_t n = model->n_states;
  double *re = malloc((n + 1) * sizeof *re), *im = malloc((n + 1) * sizeof *im);
  if (!re || !im) {
    free(re);
    free(im);
    return shm_error_set(err, SHM_ENOMEM, "out of memory");
  }
  shm_status st = shm_linear_eig(model, p, re, im, err);
  if (st == SHM_OK) {
    int k = 0;
    for (size_t i = 0; i < n; i++)
      k += re[i] > 0.0;
    if (n_unstable)
      *n_unstable = k;
    if (max_re)
      *max_re = n ? re[0] : -HUGE_VAL;
  }
  free(re);
  free(im);
  return st;
}

/* --- seeds and branches -------------------------------------------------- */

typedef struct {
  int complex_kind;
  double A[2], B[2]; /* the grid edge */
  int sign_a;
  int fixed_coord;   /* coordinate constant along the edge */
} seed;

typedef struct {
  shm_boundary_kind kind;
  double omega_scale;
  size_t n;
  double *u; /* [3n] box-scaled */
  int closed;
  shm_boundary_end end[2];
  char msg[2][200];
} branch_u;

static int orient(const double *a, const double *b, const double *c) {
  const double d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

static int segments_cross(const double *p1, const double *p2, const double *q1,
                          const double *q2) {
  const int o1 = orient(p1, p2, q1), o2 = orient(p1, p2, q2);
  const int o3 = orient(q1, q2, p1), o4 = orient(q1, q2, p2);
  return o1 * o2 <= 0 && o3 * o4 <= 0 && !(o1 == 0 && o2 == 0);
}

static int edge_covered(const branch_u *br, size_t nb, const seed *sd) {
  const shm_boundary_kind kind = sd->complex_kind ? SHM_BOUNDARY_COMPLEX : SHM_BOUNDARY_REAL;
  for (size_t b = 0; b < nb; b++) {
    if (br[b].kind != kind)
      continue;
    for (size_t i = 0; i + 1 < br[b].n; i++)
      if (segments_cross(br[b].u + 3 * i, br[b].u + 3 * (i + 1), sd->A, sd->B))
        return 1;
    if (br[b].n == 1 && fabs(br[b].u[0] - sd->A[0]) + fabs(br[b].u[1] - sd->A[1]) < 1e-12)
      return 1;
  }
  return 0;
}

/* Distance (box-scaled plane, and relative omega) of u to branch polylines. */
static int near_branch(const branch_u *br, size_t nb, shm_boundary_kind kind, const double *u,
                       double omega, double tol) {
  for (size_t b = 0; b < nb; b++) {
    if (br[b].kind != kind)
      continue;
    for (size_t i = 0; i < br[b].n; i++) {
      const double *a = br[b].u + 3 * i;
      const double *c = i + 1 < br[b].n ? a + 3 : a;
      double t = 0.0, ab2 = (c[0] - a[0]) * (c[0] - a[0]) + (c[1] - a[1]) * (c[1] - a[1]);
      if (ab2 > 0)
        t = fmin(1.0, fmax(0.0, ((u[0] - a[0]) * (c[0] - a[0]) + (u[1] - a[1]) * (c[1] - a[1])) /
                                    ab2));
      const double dx = u[0] - (a[0] + t * (c[0] - a[0])), dy = u[1] - (a[1] + t * (c[1] - a[1]));
      const double om = (a[2] + t * (c[2] - a[2])) * br[b].omega_scale;
      const double dom = kind == SHM_BOUNDARY_COMPLEX
                             ? fabs(om - omega) / fmax(fabs(omega), 1e-300)
                             : 0.0;
      if (hypot(dx, dy) < tol && dom < tol * 10)
        return 1;
    }
  }
  return 0;
}

static int add_failure(shm_boundary_result *res, size_t *cap, shm_boundary_kind kind, double x,
                       double y, double omega, const char *reason) {
  if (res->n_failures == *cap) {
    *cap = *cap ? 2 * *cap : 4;
    shm_boundary_failure *nf = realloc(res->failure, *cap * sizeof *nf);
    if (!nf)
      return -1;
    res->failure = nf;
  }
  shm_boundary_failure *f = &res->failure[res->n_failures++];
  f->kind = kind;
  f->x = x;
  f->y = y;
  f->omega = omega;
  snprintf(f->reason, sizeof f->reason, "%s", reason);
  return 0;
}

/* Join the backward half (reversed) and the forward half. */
static int join(const bnd_half *bwd, const bnd_half *fwd, branch_u *b) {
  const size_t nb = bwd ? bwd->n : 0;
  b->n = (nb > 0 ? nb - 1 : 0) + fwd->n;
  b->u = malloc((b->n ? b->n : 1) * 3 * sizeof *b->u);
  if (!b->u)
    return -1;
  size_t k = 0;
  for (size_t i = nb; i-- > 1;)
    memcpy(b->u + 3 * k++, bwd->u + 3 * i, 3 * sizeof *b->u);
  memcpy(b->u + 3 * k, fwd->u, fwd->n * 3 * sizeof *b->u);
  return 0;
}

/* Sides of every point (see the file comment). */
static void sides(bnd_ctx *ctx, const branch_u *bu, shm_boundary_branch *b, double offset) {
  const size_t n = bu->n;
  for (size_t i = 0; i < n; i++) {
    shm_boundary_point *pt = &b->pt[i];
    size_t i0 = i > 0 ? i - 1 : (bu->closed && n > 2 ? n - 2 : i);
    size_t i1 = i + 1 < n ? i + 1 : (bu->closed && n > 2 ? 1 : i);
    const double *a = bu->u + 3 * i0, *c = bu->u + 3 * i1, *u = bu->u + 3 * i;
    double tx = c[0] - a[0], ty = c[1] - a[1];
    const double tn = hypot(tx, ty);
    pt->nx = pt->ny = 0.0;
    pt->n_unstable_lo = pt->n_unstable_hi = -1;
    if (!(tn > 0))
      continue;
    tx /= tn;
    ty /= tn;
    const double nx = -ty, ny = tx;
    const double Xp[2] = {u[0] + offset * nx, u[1] + offset * ny};
    const double Xm[2] = {u[0] - offset * nx, u[1] - offset * ny};
    const int kp = bnd_unstable(ctx, Xp), km = bnd_unstable(ctx, Xm);
    if (kp < 0 || km < 0)
      continue;
    if (kp > km) {
      pt->nx = nx;
      pt->ny = ny;
    } else if (km > kp) {
      pt->nx = -nx;
      pt->ny = -ny;
    }
    pt->n_unstable_lo = kp < km ? kp : km;
    pt->n_unstable_hi = kp < km ? km : kp;
  }
}

shm_status shm_boundary_compute(const shm_boundary_problem *pb, const shm_boundary_options *o,
                                shm_boundary_result *res, shm_error *err) {
  memset(res, 0, sizeof *res);
  shm_boundary_options opt;
  if (o)
    opt = *o;
  else
    shm_boundary_options_default(&opt);
  shm_status st = shm_boundary_check(pb, err);
  if (st != SHM_OK)
    return st;
  if (opt.scan_nx < 2 || opt.scan_ny < 2 || opt.scan_nx > 100000 || opt.scan_ny > 100000 ||
      opt.scan_nx * opt.scan_ny > 100000000 || !(opt.step_min > 0) ||
      !(opt.step_max >= opt.step_min) || !(opt.step_init > 0) || !(opt.newton_tol > 0) ||
      opt.newton_max_iter < 1 || opt.max_points < 2)
    return shm_error_set(err, SHM_EINVAL, "boundary: invalid options");
  opt.step_init = fmin(fmax(opt.step_init, opt.step_min), opt.step_max);

  bnd_ctx ctx;
  const size_t free_idx[2] = {pb->x, pb->y};
  const double lo[2] = {pb->x_lo, pb->y_lo}, hi[2] = {pb->x_hi, pb->y_hi};
  st = bnd_ctx_init(&ctx, pb->ps, 2, free_idx, lo, hi, pb->n_fixed, pb->fixed, pb->fixed_si,
                    err);
  if (st != SHM_OK)
    return st;
  const size_t nx = opt.scan_nx, ny = opt.scan_ny;
  bnd_grid g;
  seed *seeds = NULL;
  branch_u *br = NULL;
  size_t nbr = 0, fail_cap = 0;
  st = bnd_scan(&ctx, nx, ny, &g, err);
  if (st != SHM_OK) {
    bnd_ctx_free(&ctx);
    return st;
  }
  res->scan_nx = nx;
  res->scan_ny = ny;
  res->scan_x = malloc(nx * sizeof *res->scan_x);
  res->scan_y = malloc(ny * sizeof *res->scan_y);
  res->scan_n_unstable = malloc(nx * ny * sizeof *res->scan_n_unstable);
  res->scan_max_re = malloc(nx * ny * sizeof *res->scan_max_re);
  const size_t max_seeds = 2 * (2 * nx * ny);
  seeds = malloc(max_seeds * sizeof *seeds);
  br = calloc(1, sizeof *br);
  if (!res->scan_x || !res->scan_y || !res->scan_n_unstable || !res->scan_max_re || !seeds ||
      !br) {
    st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
    goto done;
  }
  for (size_t i = 0; i < nx; i++)
    res->scan_x[i] = pb->x_lo + (double)i / (double)(nx - 1) * (pb->x_hi - pb->x_lo);
  for (size_t j = 0; j < ny; j++)
    res->scan_y[j] = pb->y_lo + (double)j / (double)(ny - 1) * (pb->y_hi - pb->y_lo);
  res->scan_x[nx - 1] = pb->x_hi;
  res->scan_y[ny - 1] = pb->y_hi;
  memcpy(res->scan_n_unstable, g.nun, nx * ny * sizeof *g.nun);
  memcpy(res->scan_max_re, g.maxre, nx * ny * sizeof *g.maxre);
  if (bnd_regions(&g, &res->region, &res->n_regions, res->scan_x, res->scan_y) != SHM_OK) {
    st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
    goto done;
  }

  /* Seeds: real kind first, then complex; horizontal then vertical edges. */
  size_t ns = 0;
  for (int kind = 0; kind < 2; kind++) {
    const int cx = kind == 1;
    if ((cx && !opt.want_complex) || (!cx && !opt.want_real))
      continue;
    const signed char *sg = cx ? g.shopf : g.sdet;
    for (int dirn = 0; dirn < 2; dirn++)
      for (size_t j = 0; j < ny - (dirn ? 1u : 0u); j++)
        for (size_t i = 0; i < nx - (dirn ? 0u : 1u); i++) {
          const size_t ka = j * nx + i, kb = dirn ? ka + nx : ka + 1;
          if (sg[ka] == sg[kb])
            continue;
          seed *s = &seeds[ns++];
          s->complex_kind = cx;
          s->A[0] = (double)i / (double)(nx - 1);
          s->A[1] = (double)j / (double)(ny - 1);
          s->B[0] = (double)(i + (dirn ? 0 : 1)) / (double)(nx - 1);
          s->B[1] = (double)(j + (dirn ? 1 : 0)) / (double)(ny - 1);
          s->sign_a = sg[ka];
          s->fixed_coord = dirn ? 0 : 1;
        }
  }
  res->seeds = ns;

  for (size_t q = 0; q < ns; q++) {
    const seed *sd = &seeds[q];
    const shm_boundary_kind kind = sd->complex_kind ? SHM_BOUNDARY_COMPLEX : SHM_BOUNDARY_REAL;
    if (edge_covered(br, nbr, sd)) {
      res->seeds_duplicate++;
      continue;
    }
    double P[2];
    const double cell = 1.0 / (double)(nx > ny ? nx : ny);
    if (bnd_bisect(&ctx, sd->A, sd->B, sd->complex_kind, sd->sign_a, 1e-6 * cell, P) != 0) {
      st = shm_error_set(err, SHM_ERHS, "boundary: %s", ctx.err.msg);
      goto done;
    }
    double omega = 0.0;
    if (bnd_eig(&ctx, P) != 0) {
      st = shm_error_set(err, SHM_ERHS, "boundary: %s", ctx.err.msg);
      goto done;
    }
    if (!bnd_classify(&ctx, sd->complex_kind, &omega)) {
      res->seeds_neutral_saddle++;
      continue;
    }
    bnd_sys sys = {&ctx, sd->complex_kind, omega > 0 ? omega : 1.0, sd->complex_kind ? 3u : 2u,
                   sd->complex_kind ? 2u : 1u};
    double u0[3] = {P[0], P[1], 1.0};
    double a[3] = {0, 0, 0};
    a[sd->fixed_coord] = 1.0;
    int iters;
    const double xs = pb->x_lo + P[0] * (pb->x_hi - pb->x_lo);
    const double ys = pb->y_lo + P[1] * (pb->y_hi - pb->y_lo);
    int r = bnd_border_init(&ctx, u0, omega);
    if (r == 0)
      r = bnd_newton(&sys, u0, a, u0[sd->fixed_coord], opt.newton_tol, opt.newton_max_iter,
                     &iters);
    if (r != 0) {
      char why[600];
      snprintf(why, sizeof why, "seed could not be refined (%s)",
               r < 0 ? ctx.err.msg : (r == 2 ? "singular system" : "Newton did not converge"));
      if (add_failure(res, &fail_cap, kind, xs, ys, omega, why)) {
        st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
        goto done;
      }
      continue;
    }
    if (near_branch(br, nbr, kind, u0, u0[2] * sys.omega_scale, opt.merge_tol)) {
      res->seeds_duplicate++;
      continue;
    }
    /* Rescale omega to the refined value (Omega = 1 at the seed). */
    if (sd->complex_kind) {
      sys.omega_scale *= u0[2];
      u0[2] = 1.0;
    }
    bnd_border_init(&ctx, u0, u0[2] * (sd->complex_kind ? sys.omega_scale : 0.0));
    bnd_half fwd, bwd;
    memset(&bwd, 0, sizeof bwd);
    bnd_trace(&sys, u0, +1, &opt, &fwd);
    if (!fwd.closed) {
      bnd_border_init(&ctx, u0, sd->complex_kind ? sys.omega_scale : 0.0);
      bnd_trace(&sys, u0, -1, &opt, &bwd);
    }
    branch_u *nb = realloc(br, (nbr + 1) * sizeof *br);
    if (!nb) {
      bnd_half_free(&fwd);
      bnd_half_free(&bwd);
      st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
      goto done;
    }
    br = nb;
    branch_u *b = &br[nbr];
    memset(b, 0, sizeof *b);
    b->kind = kind;
    b->omega_scale = sys.omega_scale;
    b->closed = fwd.closed;
    b->end[0] = fwd.closed ? SHM_END_CLOSED : bwd.end;
    b->end[1] = fwd.end;
    snprintf(b->msg[0], sizeof b->msg[0], "%s", fwd.closed ? "" : bwd.msg);
    snprintf(b->msg[1], sizeof b->msg[1], "%s", fwd.msg);
    const int jr = join(fwd.closed ? NULL : &bwd, &fwd, b);
    bnd_half_free(&fwd);
    bnd_half_free(&bwd);
    if (jr) {
      st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
      goto done;
    }
    nbr++;
    for (int e = 0; e < 2; e++) {
      const shm_boundary_end en = b->end[e];
      if (en == SHM_END_EDGE || en == SHM_END_CLOSED || en == SHM_END_OMEGA_ZERO)
        continue;
      const double *u = b->u + 3 * (e ? b->n - 1 : 0);
      if (add_failure(res, &fail_cap, kind, pb->x_lo + u[0] * (pb->x_hi - pb->x_lo),
                      pb->y_lo + u[1] * (pb->y_hi - pb->y_lo), u[2] * b->omega_scale,
                      b->msg[e])) {
        st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
        goto done;
      }
    }
  }

  /* Convert to the result, with the sides. */
  res->branch = calloc(nbr ? nbr : 1, sizeof *res->branch);
  if (!res->branch) {
    st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
    goto done;
  }
  for (size_t b = 0; b < nbr; b++) {
    shm_boundary_branch *ob = &res->branch[b];
    ob->kind = br[b].kind;
    ob->closed = br[b].closed;
    ob->end[0] = br[b].end[0];
    ob->end[1] = br[b].end[1];
    memcpy(ob->end_msg, br[b].msg, sizeof ob->end_msg);
    ob->pt = calloc(br[b].n, sizeof *ob->pt);
    if (!ob->pt) {
      st = shm_error_set(err, SHM_ENOMEM, "boundary: out of memory");
      goto done;
    }
    ob->n = br[b].n;
    res->n_branches = b + 1;
    for (size_t i = 0; i < br[b].n; i++) {
      const double *u = br[b].u + 3 * i;
      ob->pt[i].x = pb->x_lo + u[0] * (pb->x_hi - pb->x_lo);
      ob->pt[i].y = pb->y_lo + u[1] * (pb->y_hi - pb->y_lo);
      if (u[0] == 1.0)
        ob->pt[i].x = pb->x_hi;
      if (u[1] == 1.0)
        ob->pt[i].y = pb->y_hi;
      ob->pt[i].omega = br[b].kind == SHM_BOUNDARY_COMPLEX ? u[2] * br[b].omega_scale : 0.0;
    }
    sides(&ctx, &br[b], ob, opt.side_offset);
  }
done:
  res->evaluations = ctx.n_eval;
  for (size_t b = 0; b < nbr; b++)
    free(br[b].u);
  free(br);
  free(seeds);
  bnd_grid_free(&g);
  bnd_ctx_free(&ctx);
  return st;
}
