/* test_boundary.c: stability boundaries (parameter-space method) against the
 * closed forms of docs/model.md s. 3, against sign changes of max Re lambda on an
 * eigenvalue grid, on a test model with closed curves and several branches,
 * the paper's statements, and the critical values. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "shimmy/boundary.h"
#include "shimmy/shimmy.h"

static const shm_model *M;

/* ---- a test model with known boundaries (registered here only) ----------
 * x' = J x with J block-diagonal:
 *   [[mu1, -w1], [w1, mu1]]   mu1 = (dA^2 - rA^2)(dB^2 - rB^2), w1 = 3 + x/2:
 *                             two closed circles (A: centre (-1.5, -0.5),
 *                             r 0.8; B: centre (1.2, 0), r 0.5)
 *   [[mu2, -7], [7, mu2]]     mu2 = y - 1.8 - 0.4 sin(2x) + s: an open wave
 *   [mu3]                     mu3 = x - 2.2: a real-root line
 * in the box x in [-3, 3], y in [-2, 3]: 4 branches, 2 of them closed. */
enum { TP_X, TP_Y, TP_S, TP_N };
static const shm_param_info tp_params[] = {
    {"px", "x", "-", 1, 0, -HUGE_VAL, HUGE_VAL, 0, "first coordinate"},
    {"py", "y", "-", 1, 0, -HUGE_VAL, HUGE_VAL, 0, "second coordinate"},
    {"s", "s", "-", 1, 0, -HUGE_VAL, HUGE_VAL, 0, "shift of the wave"},
};
static const shm_var_info tp_states[] = {{"z1", "-", ""}, {"z2", "-", ""}, {"z3", "-", ""},
                                         {"z4", "-", ""}, {"z5", "-", ""}};
static double tp_mu1(double x, double y) {
  const double dA = (x + 1.5) * (x + 1.5) + (y + 0.5) * (y + 0.5);
  const double dB = (x - 1.2) * (x - 1.2) + y * y;
  return (dA - 0.64) * (dB - 0.25);
}
static double tp_mu2(const double *p) {
  return p[TP_Y] - 1.8 - 0.4 * sin(2 * p[TP_X]) + p[TP_S];
}
static int tp_rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
                  void *user) {
  (void)user;
  (void)t;
  (void)mode;
  const double m1 = tp_mu1(p[TP_X], p[TP_Y]), w1 = 3 + 0.5 * p[TP_X];
  const double m2 = tp_mu2(p), m3 = p[TP_X] - 2.2;
  dx[0] = m1 * x[0] - w1 * x[1];
  dx[1] = w1 * x[0] + m1 * x[1];
  dx[2] = m2 * x[2] - 7 * x[3];
  dx[3] = 7 * x[2] + m2 * x[3];
  dx[4] = m3 * x[4];
  return 0;
}
static const shm_model tp_model = {
    .name = "test-closed",
    .description = "TEST MODEL (tests only): linear, two closed Hopf circles, a Hopf wave, "
                   "a real-root line",
    .n_states = 5,
    .states = tp_states,
    .n_params = TP_N,
    .params = tp_params,
    .rhs = tp_rhs,
};

/* ---- helpers ------------------------------------------------------------ */

static shm_params *som_params(void) {
  shm_params *ps = shm_params_create(M, NULL);
  shm_params_finish(ps, NULL);
  return ps;
}

static void run(const shm_params *ps, size_t x, double xl, double xh, size_t y, double yl,
                double yh, size_t fam, double fv, shm_boundary_result *res) {
  shm_boundary_problem pb;
  memset(&pb, 0, sizeof pb);
  pb.ps = ps;
  pb.x = x;
  pb.y = y;
  pb.x_lo = xl;
  pb.x_hi = xh;
  pb.y_lo = yl;
  pb.y_hi = yh;
  if (fam != (size_t)-1) {
    pb.n_fixed = 1;
    pb.fixed[0] = fam;
    pb.fixed_si[0] = fv;
  }
  shm_error err;
  const shm_status st = shm_boundary_compute(&pb, NULL, res, &err);
  CHECK_STATUS(st, SHM_OK);
  if (st)
    fprintf(stderr, "  %s\n", err.msg);
}

/* Parameters of somieski with V and one family parameter replaced. */
static void som_eval(const shm_params *ps, double V, size_t fam, double fv, size_t extra,
                     double ev, double *p) {
  size_t idx[3] = {SHM_SOM_V, fam, extra};
  double val[3] = {V, fv, ev};
  shm_params_eval(ps, extra == (size_t)-1 ? 2 : 3, idx, val, p);
}

static double max_re_at(const double *p) {
  double re[3], im[3];
  shm_linear_eig(M, p, re, im, NULL);
  return re[0];
}

/* ---- closed forms against the characteristic polynomial ----------------- */

static void test_closed_forms(void) {
  shm_params *ps = som_params();
  double p[SHM_MAX_PARAMS], a[3];
  const double Vs[] = {3.7, 16.385, 47.2, 88.1, 150.3};
  const double sig[] = {0.05, 0.1, 0.2385, 0.4};
  size_t n_checked = 0, n_spurious = 0;
  for (size_t i = 0; i < 5; i++)
    for (size_t j = 0; j < 4; j++) {
      som_eval(ps, Vs[i], SHM_SOM_SIGMA, sig[j], (size_t)-1, 0, p);
      shm_somieski_root r[2];
      const int n = shm_somieski_boundary_k(p, r);
      CHECK(n == 2);
      for (int q = 0; q < n; q++) {
        /* Independent: a2 a1 - a0 = 0 at the root, relative to the terms. */
        double pk[SHM_MAX_PARAMS];
        som_eval(ps, Vs[i], SHM_SOM_SIGMA, sig[j], SHM_SOM_K, r[q].value, pk);
        shm_somieski_charpoly(pk, a);
        const double scale = fabs(a[2] * a[1]) + fabs(a[0]);
        CHECK_CLOSE(a[2] * a[1] - a[0], 0.0, 0, 1e-12 * scale);
        double re[3], im[3];
        shm_linear_eig(M, pk, re, im, NULL);
        if (r[q].valid) {
          /* lambda = i omega: a pair on the axis at omega = sqrt(a1). */
          CHECK(a[1] > 0);
          int found = 0;
          for (int e = 0; e < 3; e++)
            if (fabs(re[e]) < 1e-9 * r[q].omega && fabs(im[e] - r[q].omega) < 1e-9 * r[q].omega)
              found = 1;
          CHECK(found);
          n_checked++;
        } else {
          /* Spurious: a1 < 0, roots -a2 and +-sqrt(-a1): a real unstable one. */
          CHECK(a[1] < 0);
          CHECK(r[q].value > 0);
          int found = 0;
          for (int e = 0; e < 3; e++)
            found |= im[e] == 0.0 && fabs(re[e] - sqrt(-a[1])) < 1e-9 * sqrt(-a[1]);
          CHECK(found);
          n_spurious++;
        }
      }
      /* e quadratic. */
      const int ne = shm_somieski_boundary_e(p, r);
      for (int q = 0; q < ne; q++) {
        double pe[SHM_MAX_PARAMS];
        som_eval(ps, Vs[i], SHM_SOM_SIGMA, sig[j], SHM_SOM_E, r[q].value, pe);
        shm_somieski_charpoly(pe, a);
        const double scale = fabs(a[2] * a[1]) + fabs(a[0]);
        CHECK_CLOSE(a[2] * a[1] - a[0], 0.0, 0, 1e-12 * scale);
        CHECK((a[1] > 0) == r[q].valid);
      }
      /* Real-root boundary: a0 = 0 and a zero eigenvalue there. */
      double pr[SHM_MAX_PARAMS];
      som_eval(ps, Vs[i], SHM_SOM_SIGMA, sig[j], SHM_SOM_E, shm_somieski_real_boundary_e(p),
               pr);
      shm_somieski_charpoly(pr, a);
      CHECK_CLOSE(a[0], 0.0, 0, 1e-9 * fabs(pr[SHM_SOM_C]));
    }
  printf("closed forms: %zu valid roots checked, %zu spurious (large positive k, a1 < 0)\n",
         n_checked, n_spurious);
  CHECK(n_spurious == 20); /* exactly one spurious k root at each point */
  shm_params_destroy(ps);
}

/* ---- numerical boundary against the closed forms ------------------------ */

/* Relative distance of (V, y) to the nearest valid closed-form root. */
static double cf_err(const shm_params *ps, int plane_e, size_t fam, double fv,
                     const shm_boundary_point *pt, shm_boundary_kind kind) {
  double p[SHM_MAX_PARAMS];
  som_eval(ps, pt->x, fam, fv, (size_t)-1, 0, p);
  if (kind == SHM_BOUNDARY_REAL)
    return fabs(pt->y - shm_somieski_real_boundary_e(p)) / fabs(shm_somieski_real_boundary_e(p));
  shm_somieski_root r[2];
  const int n = plane_e ? shm_somieski_boundary_e(p, r) : shm_somieski_boundary_k(p, r);
  double best = HUGE_VAL;
  for (int q = 0; q < n; q++)
    if (r[q].valid) {
      const double d = fabs(pt->y - r[q].value) / fmax(fabs(r[q].value), 1e-6);
      const double dw = fabs(pt->omega - r[q].omega) / r[q].omega;
      best = fmin(best, fmax(d, dw));
    }
  return best;
}

/* The numerical curves pass through every closed-form root in the box. */
static void coverage(const shm_params *ps, int plane_e, size_t fam, double fv,
                     const shm_boundary_result *res, double xl, double xh, double yl,
                     double yh) {
  for (int s = 1; s < 40; s++) {
    const double V = xl + (xh - xl) * s / 40.0;
    double p[SHM_MAX_PARAMS];
    som_eval(ps, V, fam, fv, (size_t)-1, 0, p);
    shm_somieski_root r[2];
    const int n = plane_e ? shm_somieski_boundary_e(p, r) : shm_somieski_boundary_k(p, r);
    for (int q = 0; q < n; q++) {
      if (!r[q].valid || r[q].value < yl || r[q].value > yh)
        continue;
      double best = HUGE_VAL;
      for (size_t b = 0; b < res->n_branches; b++) {
        const shm_boundary_branch *br = &res->branch[b];
        if (br->kind != SHM_BOUNDARY_COMPLEX)
          continue;
        for (size_t i = 0; i + 1 < br->n; i++) {
          const shm_boundary_point *a = &br->pt[i], *c = &br->pt[i + 1];
          if ((a->x - V) * (c->x - V) > 0 || a->x == c->x)
            continue;
          const double y = a->y + (c->y - a->y) * (V - a->x) / (c->x - a->x);
          best = fmin(best, fabs(y - r[q].value));
        }
      }
      CHECK(best < 1e-3 * (yh - yl));
      if (!(best < 1e-3 * (yh - yl)))
        fprintf(stderr, "  no curve through V = %g, y = %g (nearest %g)\n", V, r[q].value, best);
    }
  }
}

static void check_plane(const char *what, int plane_e, size_t fam, const double *fv, size_t nf,
                        double xl, double xh, double yl, double yh) {
  shm_params *ps = som_params();
  for (size_t f = 0; f < nf; f++) {
    shm_boundary_result res;
    run(ps, SHM_SOM_V, xl, xh, plane_e ? SHM_SOM_E : SHM_SOM_K, yl, yh, fam, fv[f], &res);
    double worst = 0.0;
    size_t npts = 0, nreal = 0;
    for (size_t b = 0; b < res.n_branches; b++) {
      const shm_boundary_branch *br = &res.branch[b];
      nreal += br->kind == SHM_BOUNDARY_REAL;
      CHECK(br->end[0] == SHM_END_EDGE && br->end[1] == SHM_END_EDGE);
      for (size_t i = 0; i < br->n; i++) {
        worst = fmax(worst, cf_err(ps, plane_e, fam, fv[f], &br->pt[i], br->kind));
        npts++;
        /* One pair (complex) or one real eigenvalue changes side. */
        CHECK(br->pt[i].n_unstable_hi - br->pt[i].n_unstable_lo ==
              (br->kind == SHM_BOUNDARY_COMPLEX ? 2 : 1));
      }
    }
    printf("%s %s=%g: %zu branches (%zu real), %zu points, max rel. deviation from closed "
           "form %.3g\n",
           what, M->params[fam].name, fv[f], res.n_branches, nreal, npts, worst);
    CHECK(res.n_branches >= 1);
    CHECK(worst <= 1e-8);
    CHECK(res.n_failures == 0);
    coverage(ps, plane_e, fam, fv[f], &res, xl, xh, yl, yh);
    if (plane_e) {
      /* Real-root boundary present exactly when e_real lies in the box. */
      double p[SHM_MAX_PARAMS];
      som_eval(ps, 50, fam, fv[f], (size_t)-1, 0, p);
      const double er = shm_somieski_real_boundary_e(p);
      CHECK((size_t)(er > yl && er < yh) == nreal);
    }
    shm_boundary_result_free(&res);
  }
  shm_params_destroy(ps);
}

static void test_against_closed_forms(void) {
  const double sig[] = {0.05, 0.1, 0.2, 0.3, 0.4};
  check_plane("(V, k)", 0, SHM_SOM_SIGMA, sig, 5, 0.09, 90, -60, 10);
  const double fz[] = {4500, 9000, 13500, 18000};
  check_plane("(V, k)", 0, SHM_SOM_FZ, fz, 4, 0.09, 90, -60, 10);
  const double c[] = {-50000, -100000, -150000};
  check_plane("(V, e)", 1, SHM_SOM_C, c, 3, 0.18, 180, -0.5, 0.5);
  const double cr[] = {-30000, -60000};
  check_plane("(V, e)", 1, SHM_SOM_C, cr, 2, 0.18, 180, -0.5, 0.5);
}

/* ---- against the sign change of max Re lambda on a grid ----------------- */

static int orient(double ax, double ay, double bx, double by, double cx, double cy) {
  const double d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

static int crosses(const shm_boundary_result *res, double ax, double ay, double bx, double by) {
  for (size_t b = 0; b < res->n_branches; b++)
    for (size_t i = 0; i + 1 < res->branch[b].n; i++) {
      const shm_boundary_point *p = &res->branch[b].pt[i], *q = p + 1;
      if (orient(p->x, p->y, q->x, q->y, ax, ay) * orient(p->x, p->y, q->x, q->y, bx, by) <= 0 &&
          orient(ax, ay, bx, by, p->x, p->y) * orient(ax, ay, bx, by, q->x, q->y) <= 0)
        return 1;
    }
  return 0;
}

static void grid_check(const char *what, size_t yp, double yl, double yh, double xl, double xh,
                       size_t fam, double fv) {
  shm_params *ps = som_params();
  shm_boundary_result res;
  run(ps, SHM_SOM_V, xl, xh, yp, yl, yh, fam, fv, &res);
  enum { NX = 61, NY = 53 };
  static double mr[NY][NX];
  double xs[NX], ys[NY], p[SHM_MAX_PARAMS];
  for (int i = 0; i < NX; i++)
    xs[i] = xl + (xh - xl) * (i + 0.37) / NX;
  for (int j = 0; j < NY; j++)
    ys[j] = yl + (yh - yl) * (j + 0.41) / NY;
  for (int j = 0; j < NY; j++)
    for (int i = 0; i < NX; i++) {
      som_eval(ps, xs[i], fam, fv, yp, ys[j], p);
      mr[j][i] = max_re_at(p);
    }
  size_t changes = 0, found = 0;
  for (int j = 0; j < NY; j++)
    for (int i = 0; i < NX; i++) {
      if (i + 1 < NX && (mr[j][i] > 0) != (mr[j][i + 1] > 0)) {
        changes++;
        found += (size_t)crosses(&res, xs[i], ys[j], xs[i + 1], ys[j]);
      }
      if (j + 1 < NY && (mr[j][i] > 0) != (mr[j + 1][i] > 0)) {
        changes++;
        found += (size_t)crosses(&res, xs[i], ys[j], xs[i], ys[j + 1]);
      }
    }
  printf("%s: %zu grid edges with a sign change of max Re, %zu crossed by a curve\n", what,
         changes, found);
  CHECK(changes > 20);
  CHECK(found == changes);
  shm_boundary_result_free(&res);
  shm_params_destroy(ps);
}

static void test_grid_sign_change(void) {
  grid_check("grid (V, k), sigma = 0.1", SHM_SOM_K, -60, 10, 0.09, 90, SHM_SOM_SIGMA, 0.1);
  grid_check("grid (V, e), c = -50000", SHM_SOM_E, -0.5, 0.5, 0.18, 180, SHM_SOM_C, -50000);
  grid_check("grid (V, k), Fz = 18000", SHM_SOM_K, -60, 10, 0.09, 90, SHM_SOM_FZ, 18000);
}

/* ---- the test model: closed curves and several branches ----------------- */

static void test_closed_curves(void) {
  shm_params *ps = shm_params_create(&tp_model, NULL);
  shm_params_finish(ps, NULL);
  for (int f = 0; f < 2; f++) {
    const double s = f ? 0.3 : 0.0;
    shm_boundary_result res;
    run(ps, TP_X, -3, 3, TP_Y, -2, 3, TP_S, s, &res);
    size_t n_closed = 0, n_complex = 0, n_real = 0;
    double worst = 0.0;
    for (size_t b = 0; b < res.n_branches; b++) {
      const shm_boundary_branch *br = &res.branch[b];
      n_closed += (size_t)br->closed;
      n_complex += br->kind == SHM_BOUNDARY_COMPLEX;
      n_real += br->kind == SHM_BOUNDARY_REAL;
      if (br->closed) {
        CHECK(br->pt[0].x == br->pt[br->n - 1].x && br->pt[0].y == br->pt[br->n - 1].y);
        CHECK(br->end[0] == SHM_END_CLOSED && br->end[1] == SHM_END_CLOSED);
      } else {
        CHECK(br->end[0] == SHM_END_EDGE && br->end[1] == SHM_END_EDGE);
      }
      /* Which curve, and on it to 1e-8; the angle covered for circles. */
      double ang_min = HUGE_VAL, ang_max = -HUGE_VAL;
      for (size_t i = 0; i < br->n; i++) {
        const shm_boundary_point *pt = &br->pt[i];
        double d;
        if (br->kind == SHM_BOUNDARY_REAL) {
          d = fabs(pt->x - 2.2);
        } else if (fabs(pt->omega - 7.0) < 1e-6) {
          d = fabs(pt->y - (1.8 + 0.4 * sin(2 * pt->x) - s));
        } else {
          const double rA = hypot(pt->x + 1.5, pt->y + 0.5), rB = hypot(pt->x - 1.2, pt->y);
          d = fmin(fabs(rA - 0.8), fabs(rB - 0.5));
          d = fmax(d, fabs(pt->omega - (3 + 0.5 * pt->x)));
          const double ang = fabs(rA - 0.8) < fabs(rB - 0.5) ? atan2(pt->y + 0.5, pt->x + 1.5)
                                                               : atan2(pt->y, pt->x - 1.2);
          ang_min = fmin(ang_min, ang);
          ang_max = fmax(ang_max, ang);
        }
        worst = fmax(worst, d);
        CHECK(pt->n_unstable_hi - pt->n_unstable_lo == (br->kind == SHM_BOUNDARY_REAL ? 1 : 2));
      }
      if (br->closed) /* all the way round */
        CHECK(ang_min < -3.1 && ang_max > 3.1);
    }
    printf("test model, s = %g: %zu branches (%zu complex, %zu real, %zu closed), max "
           "deviation %.3g, %zu seeds (%zu duplicates)\n",
           s, res.n_branches, n_complex, n_real, n_closed, worst, res.seeds,
           res.seeds_duplicate);
    CHECK(res.n_branches == 4);
    CHECK(n_closed == 2);
    CHECK(n_real == 1);
    CHECK(worst < 1e-8);
    CHECK(res.n_failures == 0);
    /* Regions: inside circle A the pair is stable: 0 unstable of block 1,
     * below the wave block 2 stable, left of x = 2.2 the real one stable. */
    int found_zero = 0;
    for (size_t r = 0; r < res.n_regions; r++)
      if (res.region[r].n_unstable == 0) {
        found_zero = 1;
        CHECK(hypot(res.region[r].x + 1.5, res.region[r].y + 0.5) < 0.8 ||
              hypot(res.region[r].x - 1.2, res.region[r].y) < 0.5);
      }
    CHECK(found_zero);
    shm_boundary_result_free(&res);
  }
  shm_params_destroy(ps);
}

/* ---- the paper's statements (docs/model.md s. 3) ----------------------------- */

/* k_crit at V: the crossing of k in [-200, 600] (stable below). */
static double k_crit(const shm_params *ps, double V, size_t fam, double fv) {
  const size_t fixed[2] = {SHM_SOM_V, fam};
  const double fsi[2] = {V, fv};
  shm_crossing *c = NULL;
  size_t n = 0;
  shm_error err;
  CHECK_STATUS(shm_crossings_find(ps, SHM_SOM_K, -200, 600, 2, fixed, fsi, 0, &c, &n, &err),
               SHM_OK);
  double k = NAN;
  for (size_t i = 0; i < n; i++)
    if (c[i].n_unstable_below == 0 && c[i].n_unstable_above > 0) {
      k = c[i].value;
      break;
    }
  shm_free(c);
  /* Independent: the closed form. */
  double p[SHM_MAX_PARAMS];
  som_eval(ps, V, fam, fv, (size_t)-1, 0, p);
  shm_somieski_root r[2];
  shm_somieski_boundary_k(p, r);
  CHECK(r[0].valid);
  CHECK_CLOSE(k, r[0].value, 1e-9, 1e-9);
  return k;
}

static void test_paper_statements(void) {
  shm_params *ps = som_params();
  /* Below about 16 m/s stable for every k <= 0 (sigma = 0.3). */
  for (double V = 1; V <= 15; V += 1)
    CHECK(k_crit(ps, V, SHM_SOM_SIGMA, 0.3) > 0);
  shm_params_set(ps, "k", 0, "test", NULL);
  shm_params_finish(ps, NULL);
  shm_crossing *c = NULL;
  size_t n = 0;
  CHECK_STATUS(shm_crossings_find(ps, SHM_SOM_V, 0.1, 90, 0, NULL, NULL, 0, &c, &n, NULL),
               SHM_OK);
  CHECK(n == 1);
  printf("k = 0: critical speed %.6f m/s (omega %.4f rad/s)\n", n ? c[0].value : NAN,
         n ? c[0].omega : NAN);
  CHECK(n && c[0].value > 14 && c[0].value < 17);
  shm_free(c);
  shm_params_destroy(ps);
  ps = som_params();
  /* Small sigma: more unstable at low speed, more stable at high speed. */
  const double kl_small = k_crit(ps, 10, SHM_SOM_SIGMA, 0.05);
  const double kl_big = k_crit(ps, 10, SHM_SOM_SIGMA, 0.3);
  const double kh_small = k_crit(ps, 85, SHM_SOM_SIGMA, 0.05);
  const double kh_big = k_crit(ps, 85, SHM_SOM_SIGMA, 0.3);
  printf("k_crit sigma 0.05 / 0.3: V = 10: %.4f / %.4f, V = 85: %.4f / %.4f\n", kl_small,
         kl_big, kh_small, kh_big);
  CHECK(kl_small < kl_big);
  CHECK(kh_small > kh_big);
  /* Larger Fz needs more negative k (kappa follows Fz). */
  for (double V = 30; V <= 90; V += 20) {
    double prev = HUGE_VAL;
    for (double Fz = 4500; Fz <= 18000; Fz += 4500) {
      const double k = k_crit(ps, V, SHM_SOM_FZ, Fz);
      CHECK(k < prev);
      prev = k;
    }
  }
  /* kappa follows Fz unless set: at Fz = 18000, kappa = -540. */
  {
    double p[SHM_MAX_PARAMS];
    som_eval(ps, 50, SHM_SOM_FZ, 18000, (size_t)-1, 0, p);
    CHECK_CLOSE(p[SHM_SOM_KAPPA], -0.15 * 0.01 * 20 * 18000, 1e-14, 0);
  }
  shm_params_destroy(ps);
}

/* ---- critical values ---------------------------------------------------- */

static void test_critical(void) {
  shm_params *ps = som_params(); /* k = -10 */
  shm_crossing *c = NULL;
  size_t n = 0;
  CHECK_STATUS(shm_crossings_find(ps, SHM_SOM_V, 0.1, 180, 0, NULL, NULL, 0, &c, &n, NULL),
               SHM_OK);
  CHECK(n == 1);
  if (n) {
    const double Vc = c[0].value;
    /* Independent: bisection on max Re. */
    double lo = 5, hi = 85, p[SHM_MAX_PARAMS];
    for (int i = 0; i < 200; i++) {
      const double mid = 0.5 * (lo + hi);
      const size_t idx = SHM_SOM_V;
      shm_params_eval(ps, 1, &idx, &mid, p);
      if (max_re_at(p) < 0)
        lo = mid;
      else
        hi = mid;
    }
    printf("critical speed k = -10: %.12f (bisection %.12f), omega %.6f\n", Vc, lo, c[0].omega);
    CHECK_CLOSE(Vc, lo, 1e-10, 0);
    CHECK(c[0].kind == SHM_BOUNDARY_COMPLEX);
    CHECK(c[0].n_unstable_below == 0 && c[0].n_unstable_above == 2);
    /* Eigenvalues at Vc -+ eps. */
    const size_t idx = SHM_SOM_V;
    double v = Vc * (1 - 1e-6), re[3], im[3];
    shm_params_eval(ps, 1, &idx, &v, p);
    CHECK(max_re_at(p) < 0);
    v = Vc * (1 + 1e-6);
    shm_params_eval(ps, 1, &idx, &v, p);
    CHECK(max_re_at(p) > 0);
    shm_params_eval(ps, 1, &idx, &Vc, p);
    shm_linear_eig(M, p, re, im, NULL);
    CHECK_CLOSE(im[0], c[0].omega, 1e-8, 0);
    /* Against the boundary curve of the (V, k) plane: k = -10 at Vc. */
    shm_boundary_result res;
    run(ps, SHM_SOM_V, 0.09, 90, SHM_SOM_K, -60, 10, (size_t)-1, 0, &res);
    double Vcurve = NAN;
    for (size_t i = 0; res.n_branches && i + 1 < res.branch[0].n; i++) {
      const shm_boundary_point *a = &res.branch[0].pt[i], *b = a + 1;
      if ((a->y + 10) * (b->y + 10) <= 0)
        Vcurve = a->x + (b->x - a->x) * (-10 - a->y) / (b->y - a->y);
    }
    CHECK_CLOSE(Vcurve, Vc, 1e-4, 0);
    shm_boundary_result_free(&res);
  }
  shm_free(c);

  /* Along e at V = 50, c = -50000: the real crossing at (cMa Fz + c)/(cFa Fz)
   * and the two complex ones of the e quadratic. */
  {
    const size_t fx[2] = {SHM_SOM_V, SHM_SOM_C};
    const double fv[2] = {50, -50000};
    shm_crossing *ce = NULL;
    size_t nce = 0;
    CHECK_STATUS(shm_crossings_find(ps, SHM_SOM_E, -0.5, 0.5, 2, fx, fv, 0, &ce, &nce, NULL),
                 SHM_OK);
    CHECK(nce == 3);
    double p[SHM_MAX_PARAMS];
    som_eval(ps, 50, SHM_SOM_C, -50000, (size_t)-1, 0, p);
    shm_somieski_root r[2];
    CHECK(shm_somieski_boundary_e(p, r) == 2);
    if (nce == 3) {
      CHECK(ce[0].kind == SHM_BOUNDARY_REAL);
      CHECK_CLOSE(ce[0].value, (-2 * 9000 - 50000) / (20.0 * 9000), 1e-12, 0);
      CHECK(ce[0].n_unstable_below == 1 && ce[0].n_unstable_above == 0);
      CHECK(ce[1].kind == SHM_BOUNDARY_COMPLEX && ce[2].kind == SHM_BOUNDARY_COMPLEX);
      CHECK_CLOSE(ce[1].value, r[0].value, 1e-10, 0);
      CHECK_CLOSE(ce[2].value, r[1].value, 1e-10, 0);
      CHECK_CLOSE(ce[1].omega, r[0].omega, 1e-10, 0);
    }
    shm_free(ce);
  }

  /* Damping needed to be stable up to V_max, against the closed form's
   * minimum of k_crit(V) on a fine V grid. */
  const double sig[] = {0.3, 0.1};
  for (int s = 0; s < 2; s++) {
    shm_stable_interval *iv = NULL;
    size_t niv = 0;
    const size_t fixed = SHM_SOM_SIGMA;
    shm_error err;
    CHECK_STATUS(shm_require_stable(ps, SHM_SOM_V, 0.09, 90, SHM_SOM_K, -200, 50, 1, &fixed,
                                    &sig[s], NULL, &iv, &niv, &err),
                 SHM_OK);
    CHECK(niv == 1);
    double kmin = HUGE_VAL, Vmin = NAN, p[SHM_MAX_PARAMS];
    for (double V = 0.09; V <= 90 + 1e-9; V += 0.0005) {
      som_eval(ps, fmin(V, 90), SHM_SOM_SIGMA, sig[s], (size_t)-1, 0, p);
      shm_somieski_root r[2];
      shm_somieski_boundary_k(p, r);
      if (r[0].value < kmin) {
        kmin = r[0].value;
        Vmin = fmin(V, 90);
      }
    }
    if (niv == 1) {
      printf("sigma = %g: stable for k in [%g, %.10g], critical at V = %.6f (closed form: "
             "%.10g at V = %.4f)\n",
             sig[s], iv[0].lo.q, iv[0].hi.q, iv[0].hi.p, kmin, Vmin);
      CHECK(iv[0].lo.q == -200 && !iv[0].lo.critical);
      CHECK(iv[0].hi.critical);
      CHECK_CLOSE(iv[0].hi.q, kmin, 1e-8, 0);
      CHECK_CLOSE(iv[0].hi.p, Vmin, 0, 2e-3);
      /* Eigenvalues at the answer +- eps: stable at every V below, unstable at V*. */
      const double ks = iv[0].hi.q;
      int all_stable = 1;
      for (double V = 0.09; V <= 90; V += 0.25) {
        som_eval(ps, V, SHM_SOM_SIGMA, sig[s], SHM_SOM_K, ks - 1e-6 * fabs(ks), p);
        all_stable &= max_re_at(p) < 0;
      }
      CHECK(all_stable);
      som_eval(ps, iv[0].hi.p, SHM_SOM_SIGMA, sig[s], SHM_SOM_K, ks + 1e-6 * fabs(ks), p);
      CHECK(max_re_at(p) > 0);
    }
    shm_free(iv);
  }
  shm_params_destroy(ps);
}

/* ---- bad input ---------------------------------------------------------- */

static void test_bad_input(void) {
  shm_params *ps = som_params();
  shm_boundary_problem pb;
  memset(&pb, 0, sizeof pb);
  pb.ps = ps;
  pb.x = SHM_SOM_V;
  pb.y = SHM_SOM_V;
  pb.x_lo = pb.y_lo = 1;
  pb.x_hi = pb.y_hi = 2;
  shm_error err;
  shm_boundary_result res;
  CHECK_STATUS(shm_boundary_compute(&pb, NULL, &res, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "same parameter 'V'");
  pb.y = SHM_SOM_K;
  pb.y_lo = 3;
  CHECK_STATUS(shm_boundary_compute(&pb, NULL, &res, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "empty or inverted");
  pb.y_lo = -1;
  pb.x_lo = 0; /* V must be > 0 */
  CHECK_STATUS(shm_boundary_compute(&pb, NULL, &res, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "V must be > 0");
  pb.x_lo = 1;
  pb.n_fixed = 1;
  pb.fixed[0] = SHM_SOM_K;
  pb.fixed_si[0] = -5;
  CHECK_STATUS(shm_boundary_compute(&pb, NULL, &res, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "family parameter 'k' is also an axis");
  shm_boundary_result_free(&res);
  shm_crossing *c;
  size_t n;
  CHECK_STATUS(shm_crossings_find(ps, SHM_SOM_V, 5, 5, 0, NULL, NULL, 0, &c, &n, &err),
               SHM_ERANGE);
  shm_params_destroy(ps);
}

int main(void) {
  M = shm_model_find("somieski");
  test_closed_forms();
  test_against_closed_forms();
  test_grid_sign_change();
  test_closed_curves();
  test_paper_statements();
  test_critical();
  test_bad_input();
  return check_summary("test_boundary");
}
