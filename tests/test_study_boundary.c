/* test_study_boundary.c: the boundary study (shimmy/study_boundary.h)
 *   (a) against the CSV `shimmy boundary` writes for the same arguments, bit
 *       for bit (numerical and closed form);
 *   (b) against independent values: the numerical trace against the closed
 *       forms of docs/model.md s. 3 in the (V, k) and (V, e) planes (the paper's
 *       point: the parameter-space method agrees with the Hurwitz criterion
 *       of the cubic), the closed forms against the Hurwitz margin of the
 *       cubic written out here, and on gear5d every boundary point against
 *       LAPACK's eigenvalues there (max Re lambda = 0, Im = omega);
 *   (c) one thread and two give identical numbers;
 *   (d) progress counts and cancellation;
 *   (e) bad options: the status and a message naming the option.
 * argv[1]: the shimmy executable. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "clicsv.h"
#include "shimmy/shimmy.h"
#include "shimmy/study_boundary.h"

static const char *shimmy;

/* The cubic lambda^3 + a2 lambda^2 + a1 lambda + a0 of the somieski model
 * (docs/model.md eqs. 12-13), written here independently of the library. */
static void cubic(const double *p, double *a2, double *a1, double *a0) {
  const double V = p[SHM_SOM_V], Iz = p[SHM_SOM_IZ], s = p[SHM_SOM_SIGMA];
  const double c1 = p[SHM_SOM_C] / Iz, c2 = p[SHM_SOM_K] / Iz + p[SHM_SOM_KAPPA] / (Iz * V);
  const double c3 = (p[SHM_SOM_CMA] - p[SHM_SOM_E] * p[SHM_SOM_CFA]) * p[SHM_SOM_FZ] / (Iz * s);
  const double c4 = p[SHM_SOM_E] - p[SHM_SOM_A], c5 = -V / s;
  *a2 = -(c2 + c5);
  *a1 = c2 * c5 - c1 - c3 * c4;
  *a0 = c1 * c5 - V * c3;
}

/* The Hurwitz margin a2 a1 - a0, relative to its terms. */
static double hurwitz(const double *p, double *a1) {
  double a2, a0;
  cubic(p, &a2, a1, &a0);
  return (a2 * *a1 - a0) / (fabs(a2 * *a1) + fabs(a0));
}

static shm_params *params_of(const char *model) {
  shm_params *ps = shm_params_create(shm_model_find(model), NULL);
  shm_error err;
  if (!ps || shm_params_finish(ps, &err) != SHM_OK) {
    fprintf(stderr, "cannot make the parameters of %s\n", model);
    exit(1);
  }
  return ps;
}

static shm_boundary_study_result *run(const shm_params *ps, const shm_boundary_study_options *o) {
  shm_boundary_study_result *r = NULL;
  shm_error err;
  const shm_status st = shm_boundary_study_run(ps, o, &r, &err);
  if (st != SHM_OK)
    fprintf(stderr, "study: %s\n", err.msg);
  CHECK_STATUS(st, SHM_OK);
  return r;
}

static shm_boundary_study_options vk_options(const double *sigma, size_t n) {
  shm_boundary_study_options o = shm_boundary_study_options_default();
  o.x = SHM_SOM_V;
  o.x_lo = 1;
  o.x_hi = 90;
  o.y = SHM_SOM_K;
  o.y_lo = -60;
  o.y_hi = 10;
  o.family_param = SHM_SOM_SIGMA;
  o.family = sigma;
  o.n_family = n;
  o.trace.scan_nx = o.trace.scan_ny = 21;
  return o;
}

/* (a) numerical: every row of the CLI's CSV is the study's point. */
static void test_against_cli_numerical(void) {
  shm_params *ps = params_of("somieski");
  static const double sigma[] = {0.1, 0.3};
  const shm_boundary_study_options o = vk_options(sigma, 2);
  shm_boundary_study_result *r = run(ps, &o);
  clicsv *t = clicsv_run("%s boundary --x V=1:90 --y k=-60:10 --family sigma=0.1,0.3 --scan 21",
                         shimmy);
  CHECK(t != NULL);
  if (r && t) {
    const long cf = clicsv_col(t, "family"), cb = clicsv_col(t, "branch"),
               cp = clicsv_col(t, "point"), cv = clicsv_col(t, "V"), ck = clicsv_col(t, "k"),
               cw = clicsv_col(t, "omega"), cnx = clicsv_col(t, "normal_x"),
               cny = clicsv_col(t, "normal_y"), clo = clicsv_col(t, "n_unstable_lo"),
               chi = clicsv_col(t, "n_unstable_hi"), ckind = clicsv_col(t, "kind");
    size_t row = 0, mismatches = 0;
    for (size_t f = 0; f < r->n_family; f++)
      for (size_t b = 0; b < r->family[f].trace.n_branches; b++) {
        const shm_boundary_branch *br = &r->family[f].trace.branch[b];
        for (size_t i = 0; i < br->n; i++, row++) {
          const shm_boundary_point *pt = &br->pt[i];
          if (row >= t->n_rows || clicsv_num(t, row, cf) != r->family[f].value ||
              strcmp(clicsv_str(t, row, ckind), shm_boundary_kind_name(br->kind)) ||
              clicsv_num(t, row, cb) != (double)(b + 1) ||
              clicsv_num(t, row, cp) != (double)(i + 1) || clicsv_num(t, row, cv) != pt->x ||
              clicsv_num(t, row, ck) != pt->y || clicsv_num(t, row, cw) != pt->omega ||
              clicsv_num(t, row, cnx) != pt->nx || clicsv_num(t, row, cny) != pt->ny ||
              clicsv_num(t, row, clo) != pt->n_unstable_lo ||
              clicsv_num(t, row, chi) != pt->n_unstable_hi)
            mismatches++;
        }
      }
    CHECK(row > 100);
    CHECK(row == t->n_rows);
    CHECK(mismatches == 0);
  }
  clicsv_free(t);
  shm_boundary_study_free(r);
  shm_params_destroy(ps);
}

/* (a) closed form in the (V, e) plane with a family of c, V from 0 (clipped). */
static void test_against_cli_closed(void) {
  shm_params *ps = params_of("somieski");
  static const double c[] = {-50000, -100000};
  shm_boundary_study_options o = shm_boundary_study_options_default();
  o.x = SHM_SOM_V;
  o.x_lo = 0;
  o.x_hi = 180;
  o.y = SHM_SOM_E;
  o.y_lo = -0.5;
  o.y_hi = 0.5;
  o.family_param = SHM_SOM_C;
  o.family = c;
  o.n_family = 2;
  o.closed_form = 1;
  o.closed_points = 50;
  shm_boundary_study_result *r = run(ps, &o);
  clicsv *t = clicsv_run("%s boundary --x V=0:180 --y e=-0.5:0.5 --closed-form "
                         "--family c=-50000,-100000 --points 50",
                         shimmy);
  CHECK(t != NULL);
  if (r && t) {
    CHECK_CONTAINS(r->note[0], "V must be > 0");
    CHECK(r->x_lo == 0.18);
    const long cf = clicsv_col(t, "family"), ckind = clicsv_col(t, "kind"),
               cb = clicsv_col(t, "branch"), cp = clicsv_col(t, "point"),
               cv = clicsv_col(t, "V"), ce = clicsv_col(t, "e"), cw = clicsv_col(t, "omega"),
               cva = clicsv_col(t, "valid"), cin = clicsv_col(t, "in_box"),
               cn = clicsv_col(t, "note");
    size_t row = 0, mismatches = 0;
    for (size_t f = 0; f < r->n_family; f++)
      for (size_t i = 0; i < r->family[f].n_closed; i++, row++) {
        const shm_boundary_closed_point *pt = &r->family[f].closed[i];
        if (row >= t->n_rows || clicsv_num(t, row, cf) != r->family[f].value ||
            strcmp(clicsv_str(t, row, ckind), shm_boundary_kind_name(pt->kind)) ||
            clicsv_num(t, row, cb) != pt->branch ||
            clicsv_num(t, row, cp) != (double)(row + 1) || clicsv_num(t, row, cv) != pt->x ||
            clicsv_num(t, row, ce) != pt->y || clicsv_num(t, row, cw) != pt->omega ||
            clicsv_num(t, row, cva) != pt->valid || clicsv_num(t, row, cin) != pt->in_box ||
            strcmp(clicsv_str(t, row, cn), pt->note))
          mismatches++;
      }
    CHECK(row > 100);
    CHECK(row == t->n_rows);
    CHECK(mismatches == 0);
  }
  clicsv_free(t);
  shm_boundary_study_free(r);
  shm_params_destroy(ps);
}

/* The closed form's valid root nearest y at the parameters p, NAN if none. */
static double closed_nearest(const shm_closed_boundary_plane *pl, const double *p, double y,
                             int real_root) {
  shm_closed_boundary_point pts[8];
  const size_t n = pl->points(p, pts);
  double best = NAN;
  for (size_t i = 0; i < n; i++)
    if (pts[i].valid && pts[i].real_root == real_root &&
        !(fabs(best - y) <= fabs(pts[i].y - y)))
      best = pts[i].y;
  return best;
}

/* (b) the (V, k) plane: the numerical curves lie on the closed form, the
 * closed form's valid roots have Hurwitz margin 0 with a1 > 0 (the spurious
 * root a1 < 0), and omega^2 = a1. */
static void test_vk_closed_vs_numerical(void) {
  shm_params *ps = params_of("somieski");
  const shm_model *m = ps->model;
  static const double sigma[] = {0.05, 0.3};
  shm_boundary_study_options o = vk_options(sigma, 2);
  shm_boundary_study_result *r = run(ps, &o);
  const shm_closed_boundary_plane *pl = shm_model_closed_boundary(m, SHM_SOM_V, SHM_SOM_K);
  CHECK(pl != NULL);
  CHECK(shm_model_closed_boundary(m, SHM_SOM_K, SHM_SOM_V) == NULL);
  double worst = 0, worst_h = 0, worst_w = 0;
  size_t n = 0;
  for (size_t f = 0; r && pl && f < r->n_family; f++)
    for (size_t b = 0; b < r->family[f].trace.n_branches; b++) {
      const shm_boundary_branch *br = &r->family[f].trace.branch[b];
      CHECK(br->kind == SHM_BOUNDARY_COMPLEX);
      for (size_t i = 0; i < br->n; i++) {
        const shm_boundary_point *pt = &br->pt[i];
        const size_t idx[3] = {SHM_SOM_V, SHM_SOM_K, SHM_SOM_SIGMA};
        const double si[3] = {pt->x, pt->y, r->family[f].value};
        double p[SHM_MAX_PARAMS], a1;
        shm_params_eval(ps, 3, idx, si, p);
        const double kc = closed_nearest(pl, p, pt->y, 0);
        worst = fmax(worst, isfinite(kc) ? fabs(kc - pt->y) : INFINITY);
        worst_h = fmax(worst_h, fabs(hurwitz(p, &a1)));
        worst_w = fmax(worst_w, fabs(pt->omega - sqrt(a1)) / sqrt(a1));
        n++;
      }
    }
  CHECK(n > 200);
  CHECK_CLOSE(worst, 0, 0, 1e-7);  /* N m s/rad */
  CHECK_CLOSE(worst_h, 0, 0, 1e-9);
  CHECK_CLOSE(worst_w, 0, 0, 1e-8);
  shm_boundary_study_free(r);

  /* The closed form itself against the cubic, every root. */
  o.closed_form = 1;
  o.closed_points = 91;
  r = run(ps, &o);
  size_t n_valid = 0, n_spurious = 0, bad = 0;
  worst_h = 0;
  for (size_t f = 0; r && f < r->n_family; f++)
    for (size_t i = 0; i < r->family[f].n_closed; i++) {
      const shm_boundary_closed_point *pt = &r->family[f].closed[i];
      const size_t idx[3] = {SHM_SOM_V, SHM_SOM_K, SHM_SOM_SIGMA};
      const double si[3] = {pt->x, pt->y, r->family[f].value};
      double p[SHM_MAX_PARAMS], a1;
      shm_params_eval(ps, 3, idx, si, p);
      worst_h = fmax(worst_h, fabs(hurwitz(p, &a1)));
      bad += (a1 > 0) != (pt->valid == 1);
      bad += pt->valid && fabs(pt->omega - sqrt(a1)) > 1e-9 * sqrt(a1);
      bad += pt->kind != SHM_BOUNDARY_COMPLEX;
      if (pt->valid)
        n_valid++;
      else
        n_spurious += pt->y > 0 && strstr(pt->note, "spurious") != NULL;
    }
  CHECK(n_valid > 0);
  CHECK(n_spurious == 2 * 91); /* the large positive root, at every speed */
  CHECK(bad == 0);
  CHECK_CLOSE(worst_h, 0, 0, 1e-9);
  shm_boundary_study_free(r);
  shm_params_destroy(ps);
}

/* (b) the (V, e) plane, family c: complex curves on the quadratic's roots,
 * the real-root curve at e = (cMa Fz + c)/(cFa Fz) (by hand here). */
static void test_ve_closed_vs_numerical(void) {
  shm_params *ps = params_of("somieski");
  static const double c[] = {-50000, -100000};
  shm_boundary_study_options o = shm_boundary_study_options_default();
  o.x = SHM_SOM_V;
  o.x_lo = 1;
  o.x_hi = 180;
  o.y = SHM_SOM_E;
  o.y_lo = -0.5;
  o.y_hi = 0.5;
  o.family_param = SHM_SOM_C;
  o.family = c;
  o.n_family = 2;
  o.trace.scan_nx = o.trace.scan_ny = 21;
  shm_boundary_study_result *r = run(ps, &o);
  const shm_closed_boundary_plane *pl =
      shm_model_closed_boundary(ps->model, SHM_SOM_V, SHM_SOM_E);
  CHECK(pl != NULL);
  double worst_c = 0, worst_r = 0, worst_hand = 0;
  size_t n_c = 0, n_r = 0;
  for (size_t f = 0; r && pl && f < r->n_family; f++)
    for (size_t b = 0; b < r->family[f].trace.n_branches; b++) {
      const shm_boundary_branch *br = &r->family[f].trace.branch[b];
      const int real = br->kind == SHM_BOUNDARY_REAL;
      for (size_t i = 0; i < br->n; i++) {
        const shm_boundary_point *pt = &br->pt[i];
        const size_t idx[3] = {SHM_SOM_V, SHM_SOM_E, SHM_SOM_C};
        const double si[3] = {pt->x, pt->y, r->family[f].value};
        double p[SHM_MAX_PARAMS];
        shm_params_eval(ps, 3, idx, si, p);
        const double ec = closed_nearest(pl, p, pt->y, real);
        const double d = isfinite(ec) ? fabs(ec - pt->y) : INFINITY;
        if (real) {
          worst_r = fmax(worst_r, d);
          const double hand = (-2.0 * 9000 + r->family[f].value) / (20.0 * 9000);
          worst_hand = fmax(worst_hand, fabs(pt->y - hand));
          n_r++;
        } else {
          worst_c = fmax(worst_c, d);
          n_c++;
        }
      }
    }
  CHECK(n_c > 100);
  CHECK(n_r > 10); /* c = -50000: e = -0.3889 inside the box */
  CHECK_CLOSE(worst_c, 0, 0, 1e-9); /* m */
  CHECK_CLOSE(worst_r, 0, 0, 1e-12);
  CHECK_CLOSE(worst_hand, 0, 0, 1e-12);
  shm_boundary_study_free(r);
  shm_params_destroy(ps);
}

/* (b) gear5d (5 states, no closed form): at every boundary point LAPACK's
 * eigenvalues have max Re lambda = 0 and a pair at +-i omega. */
static void test_gear5d_eigenvalues(void) {
  shm_params *ps = params_of("gear5d");
  const shm_model *m = ps->model;
  shm_boundary_study_options o = shm_boundary_study_options_default();
  o.x = (size_t)shm_model_role(m, SHM_ROLE_SPEED);
  o.x_lo = 1;
  o.x_hi = 100;
  o.y = (size_t)shm_model_role(m, SHM_ROLE_TORSION_DAMPING);
  o.y_lo = 0;
  o.y_hi = 400;
  o.trace.scan_nx = o.trace.scan_ny = 21;
  shm_boundary_study_result *r = run(ps, &o);
  double worst_re = 0, worst_w = 0;
  size_t n = 0, failed = 0;
  for (size_t b = 0; r && b < r->family[0].trace.n_branches; b++) {
    const shm_boundary_branch *br = &r->family[0].trace.branch[b];
    for (size_t i = 0; i < br->n; i++) {
      const shm_boundary_point *pt = &br->pt[i];
      const size_t idx[2] = {o.x, o.y};
      const double si[2] = {pt->x, pt->y};
      double p[SHM_MAX_PARAMS], re[16], im[16];
      shm_params_eval(ps, 2, idx, si, p);
      shm_error err;
      if (shm_linear_eig(m, p, re, im, &err) != SHM_OK) {
        failed++;
        continue;
      }
      double max_re = -INFINITY, dw = INFINITY;
      for (size_t j = 0; j < m->n_states; j++) {
        max_re = fmax(max_re, re[j]);
        if (fabs(re[j]) < 1e-6)
          dw = fmin(dw, fabs(fabs(im[j]) - pt->omega));
      }
      worst_re = fmax(worst_re, fabs(max_re));
      worst_w = fmax(worst_w, dw / fmax(1.0, pt->omega));
      n++;
    }
  }
  CHECK(n > 50);
  CHECK(failed == 0);
  CHECK_CLOSE(worst_re, 0, 0, 1e-6); /* 1/s */
  CHECK_CLOSE(worst_w, 0, 0, 1e-6);
  shm_boundary_study_free(r);
  shm_params_destroy(ps);
}

/* (c) one thread and two: the same curves, bit for bit. */
static void test_threads(void) {
  shm_params *ps = params_of("somieski");
  static const double sigma[] = {0.05, 0.2, 0.4};
  shm_boundary_study_options o = vk_options(sigma, 3);
  o.control.threads = 1;
  shm_boundary_study_result *r1 = run(ps, &o);
  o.control.threads = 2;
  shm_boundary_study_result *r2 = run(ps, &o);
  int same = r1 && r2;
  for (size_t f = 0; same && f < 3; f++) {
    const shm_boundary_result *a = &r1->family[f].trace, *b = &r2->family[f].trace;
    same = a->n_branches == b->n_branches && a->evaluations == b->evaluations;
    for (size_t k = 0; same && k < a->n_branches; k++)
      same = a->branch[k].n == b->branch[k].n &&
             memcmp(a->branch[k].pt, b->branch[k].pt, a->branch[k].n * sizeof *a->branch[k].pt) ==
                 0;
  }
  CHECK(same);
  shm_boundary_study_free(r1);
  shm_boundary_study_free(r2);
  shm_params_destroy(ps);
}

typedef struct {
  size_t calls, last, total, decreasing;
  size_t cancel_at; /* 0: never */
} progress_log;

static int on_progress(void *user, size_t done, size_t total) {
  progress_log *l = user;
  l->decreasing += done < l->last;
  l->last = done;
  l->total = total;
  l->calls++;
  return l->cancel_at && done >= l->cancel_at;
}

/* (d) progress and cancellation, numerical (per family) and closed form
 * (per point). */
static void test_progress(void) {
  shm_params *ps = params_of("somieski");
  static const double sigma[] = {0.05, 0.2, 0.4};
  for (int closed = 0; closed < 2; closed++) {
    shm_boundary_study_options o = vk_options(sigma, 3);
    o.closed_form = closed;
    o.closed_points = 101;
    const size_t total = closed ? 3 * 101 : 3;
    progress_log log = {0, 0, 0, 0, 0};
    o.control.progress = on_progress;
    o.control.user = &log;
    shm_boundary_study_result *r = run(ps, &o);
    CHECK(log.calls > 0);
    CHECK(log.decreasing == 0);
    CHECK(log.last == total);
    CHECK(log.total == total);
    shm_boundary_study_free(r);

    progress_log cancel = {0, 0, 0, 0, 1};
    o.control.user = &cancel;
    o.control.threads = 1;
    r = NULL;
    shm_error err;
    CHECK_STATUS(shm_boundary_study_run(ps, &o, &r, &err), SHM_ECANCELED);
    CHECK(r == NULL);
    CHECK_CONTAINS(err.msg, "cancelled");
    CHECK(cancel.last < total);
  }
  shm_params_destroy(ps);
}

/* (e) bad options, and the defaults giving an answer. */
static void expect_error(const shm_params *ps, const shm_boundary_study_options *o,
                         shm_status want, const char *text) {
  shm_boundary_study_result *r = NULL;
  shm_error err;
  CHECK_STATUS(shm_boundary_study_run(ps, o, &r, &err), want);
  CHECK(r == NULL);
  CHECK_CONTAINS(err.msg, text);
}

static void test_options(void) {
  shm_params *ps = params_of("somieski");
  static const double sigma[] = {0.1};
  shm_boundary_study_options o = vk_options(sigma, 1);
  o.family_param = SHM_SOM_V;
  expect_error(ps, &o, SHM_EINVAL, "'V' is already the x axis");
  o = vk_options(sigma, 1);
  o.x = 99;
  expect_error(ps, &o, SHM_EINVAL, "x: parameter index 99");
  o = vk_options(sigma, 1);
  o.x_lo = -5;
  expect_error(ps, &o, SHM_ERANGE, "V must be > 0");
  o = vk_options(sigma, 1);
  o.y_lo = 20;
  expect_error(ps, &o, SHM_ERANGE, "empty or inverted");
  o = vk_options(sigma, 1);
  o.n_family = SHM_BOUNDARY_STUDY_MAX_FAMILY + 1;
  expect_error(ps, &o, SHM_EINVAL, "at most 1000 values");
  o = vk_options(sigma, 1);
  o.clip_open_ends = 0;
  o.x_lo = 0;
  expect_error(ps, &o, SHM_ERANGE, "V must be > 0");
  o = vk_options(sigma, 1);
  o.closed_form = 1;
  o.closed_points = 1;
  expect_error(ps, &o, SHM_ERANGE, "closed_points");
  o = vk_options(sigma, 1);
  o.closed_form = 1;
  o.y = SHM_SOM_C;
  o.y_lo = -2e5;
  o.y_hi = -1e4;
  expect_error(ps, &o, SHM_EINVAL, "(V, k), (V, e)");

  /* The defaults: V and k by role, the gear's value -+ 100 % (V from 0,
   * clipped), a curve found. */
  o = shm_boundary_study_options_default();
  shm_boundary_study_result *r = run(ps, &o);
  if (r) {
    CHECK(r->x == SHM_SOM_V && r->y == SHM_SOM_K);
    CHECK(r->x_hi == 100 && r->y_lo == -20 && r->y_hi == 0);
    CHECK_CONTAINS(r->note[0], "V must be > 0");
    CHECK(r->n_family == 1 && r->family[0].trace.n_branches > 0);
  }
  shm_boundary_study_free(r);
  shm_boundary_study_free(NULL);
  shm_params_destroy(ps);

  /* No closed form in gear5d. */
  ps = params_of("gear5d");
  o = shm_boundary_study_options_default();
  o.closed_form = 1;
  expect_error(ps, &o, SHM_EINVAL, "no closed-form boundaries");
  shm_params_destroy(ps);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s SHIMMY\n", argv[0]);
    return 2;
  }
  shimmy = argv[1];
  test_against_cli_numerical();
  test_against_cli_closed();
  test_vk_closed_vs_numerical();
  test_ve_closed_vs_numerical();
  test_gear5d_eigenvalues();
  test_threads();
  test_progress();
  test_options();
  return check_summary("study_boundary");
}
