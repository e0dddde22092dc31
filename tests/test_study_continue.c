/* test_study_continue.c: the continuation study (shimmy/study_continue.h)
 * against the CSV `shimmy continue` writes for the same arguments (bit for
 * bit), against the closed-form Hopf condition of somieski's characteristic
 * cubic, the Hopf frequency and the first Lyapunov coefficient (the period
 * and the Floquet stability of the cycles next to each Hopf point), for one
 * and two threads, its progress and cancellation, and bad options.
 * argv[1]: the shimmy executable. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "clicsv.h"
#include "shimmy/shimmy.h"

static const char *shimmy;

static shm_params *gear(const char *model, const char *set1, const char *set2) {
  shm_params *ps = shm_params_create(shm_model_find(model), NULL);
  shm_error err;
  if (set1)
    CHECK_STATUS(shm_params_assign(ps, set1, "test", &err), SHM_OK);
  if (set2)
    CHECK_STATUS(shm_params_assign(ps, set2, "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_OK);
  return ps;
}

static size_t pidx(const shm_params *ps, const char *name) {
  return (size_t)shm_model_param_index(ps->model, name);
}

/* Every row of the CLI's CSV against the result, exactly. */
static void check_rows(const shm_continue_result *r, const shm_params *ps, const clicsv *t) {
  const shm_model *m = ps->model;
  CHECK(t != NULL);
  if (!t)
    return;
  size_t row = 0, n_rows = 0;
  for (size_t b = 0; b < r->n_branches; b++)
    n_rows += r->branch[b].n;
  CHECK(t->n_rows == n_rows);
  const long cb = clicsv_col(t, "branch"), ck = clicsv_col(t, "kind"),
             cp = clicsv_col(t, m->params[r->param].name),
             cp2 = r->has_param2 ? clicsv_col(t, m->params[r->param2].name) : -1,
             ct = clicsv_col(t, "type"), cs = clicsv_col(t, "stable"),
             ca = clicsv_col(t, "psi_amp"), cal = clicsv_col(t, "alpha_amp"),
             co = clicsv_col(t, "omega"), cT = clicsv_col(t, "period"),
             cm = clicsv_col(t, "max_mult"), cr = clicsv_col(t, "max_re"),
             cd = clicsv_col(t, "trivial_dev"), cl = clicsv_col(t, "l1");
  CHECK(r->n_amps == 2 && ca >= 0 && cal >= 0);
  size_t bad = 0;
  for (size_t b = 0; b < r->n_branches && row < t->n_rows; b++)
    for (size_t k = 0; k < r->branch[b].n && row < t->n_rows; k++, row++) {
      const shm_cont_point *pt = &r->branch[b].pt[k];
      int ok = clicsv_num(t, row, cb) == (double)(b + 1) &&
               strcmp(clicsv_str(t, row, ck), shm_continue_kind_name(r->branch[b].kind)) == 0 &&
               clicsv_num(t, row, cp) == shm_param_to_display(m, r->param, pt->param) &&
               strcmp(clicsv_str(t, row, ct), shm_point_type_label(pt->type)) == 0 &&
               clicsv_num(t, row, cs) == pt->stable &&
               clicsv_num(t, row, ca) == r->amp[b][k * r->n_amps] &&
               clicsv_num(t, row, cal) == r->amp[b][k * r->n_amps + 1] &&
               clicsv_num(t, row, co) == pt->omega && clicsv_num(t, row, cT) == pt->period &&
               clicsv_num(t, row, cm) == pt->max_mult && clicsv_num(t, row, cr) == pt->max_re &&
               clicsv_num(t, row, cd) == pt->trivial_dev &&
               clicsv_num(t, row, cl) == (isnan(pt->l1) ? 0.0 : pt->l1);
      if (r->has_param2)
        ok = ok && clicsv_num(t, row, cp2) == shm_param_to_display(m, r->param2, pt->param2);
      bad += !ok;
    }
  CHECK(bad == 0);
}

/* (a) the study and the CLI, one and two parameters. */
static void test_against_cli(void) {
  shm_params *ps = gear("somieski", "k=-10", NULL);
  shm_continue_options o = shm_continue_options_default(); /* the speed, 5 to 150 m/s */
  const double uz[] = {30, 50, 80};
  o.cont.uz = uz;
  o.cont.n_uz = 3;
  shm_continue_result *r = NULL;
  shm_error err;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_OK);
  clicsv *t = clicsv_run("%s continue --param V=5:150 --set k=-10 --uz 30,50,80", shimmy);
  if (r) {
    CHECK(r->param == pidx(ps, "V") && !r->has_param2);
    check_rows(r, ps, t);
    /* The special points are those of the rows with a type. */
    size_t n = 0;
    for (size_t i = 0; t && i < t->n_rows; i++)
      n += clicsv_str(t, i, clicsv_col(t, "type"))[0] != '\0';
    CHECK(r->n_special == n);
  }
  clicsv_free(t);
  shm_continue_free(r);

  o = shm_continue_options_default();
  o.has_param2 = 1;
  o.param2 = pidx(ps, "k");
  o.lo2 = -60;
  o.hi2 = 0;
  r = NULL;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_OK);
  t = clicsv_run("%s continue --param V=5:150 --param2 k=-60:0 --set k=-10", shimmy);
  if (r) {
    check_rows(r, ps, t);
    CHECK(r->n_branches == 2 && r->branch[1].kind == SHM_BRANCH_HOPF_CURVE);
    CHECK(r->origin_branch[1] == 0 && r->branch[0].pt[r->origin_point[1]].type == SHM_PT_HB);
  }
  clicsv_free(t);
  shm_continue_free(r);
  shm_params_destroy(ps);
}

/* The Hurwitz determinant a2 a1 - a0 of lambda^3 + a2 lambda^2 + a1 lambda
 * + a0 at speed V: zero where a pair crosses the imaginary axis (at
 * +-i sqrt(a1)). */
static double hurwitz(const shm_params *ps, double V, double *a1) {
  const size_t iv = pidx(ps, "V");
  double p[SHM_MAX_PARAMS], a[3];
  shm_params_eval(ps, 1, &iv, &V, p);
  shm_somieski_charpoly(p, a);
  *a1 = a[1];
  return a[2] * a[1] - a[0];
}

static const shm_branch *cycles_from(const shm_continue_result *r, size_t hb) {
  for (size_t b = 0; b < r->n_branches; b++)
    if (r->branch[b].kind == SHM_BRANCH_CYCLES && r->origin_branch[b] == 0 &&
        r->origin_point[b] == hb)
      return &r->branch[b];
  return NULL;
}

/* Next to a Hopf point the cycle's period is 2 pi / omega of the critical
 * pair, and it is born where the critical pair (LAPACK: the eigenvalue
 * nearest i omega) is unstable for l1 < 0 (supercritical), stable for l1 > 0
 * (subcritical); it is then stable (Floquet) for l1 < 0 if no other mode is
 * unstable, and unstable for l1 > 0. */
static void check_births(const shm_continue_result *r, const shm_params *ps, size_t *n_super,
                         size_t *n_sub) {
  const shm_branch *eq = &r->branch[0];
  for (size_t s = 0; s < r->n_special; s++) {
    const shm_continue_special *h = &r->special[s];
    if (h->branch != 0 || h->type != SHM_PT_HB)
      continue;
    const shm_branch *cy = cycles_from(r, h->point);
    /* No branch from it: a branch from another Hopf point must end at it
     * (the family between two Hopf points is one branch); its last points
     * are then the cycles next to this one, read backwards. */
    int from_end = 0;
    if (!cy)
      for (size_t b = 0; b < r->n_branches && !cy; b++) {
        const shm_branch *c = &r->branch[b];
        from_end = c->kind == SHM_BRANCH_CYCLES && c->n > 3 &&
                   fabs(c->pt[c->n - 1].param - h->param) < 1e-2 * h->param;
        if (from_end)
          cy = c;
      }
    CHECK(cy != NULL && cy->n > 3);
    if (!cy || cy->n <= 3)
      continue;
    const shm_cont_point *pt1 = &cy->pt[from_end ? cy->n - 1 : 1];
    const shm_cont_point *pt2 = &cy->pt[from_end ? cy->n - 2 : 2];
    const shm_cont_point *pt3 = &cy->pt[from_end ? cy->n - 3 : 3];
    const double T_hopf = 2 * M_PI / eq->pt[h->point].omega;
    /* The first cycle after the Hopf point: amplitude ~ 1 % of the
     * Hopf eigenvector's, the period within 1e-3 (it moves with the
     * square of the amplitude); the second further from it. */
    CHECK_CLOSE(pt1->period, T_hopf, 1e-3, 0);
    CHECK(fabs(pt1->period - T_hopf) <= fabs(pt3->period - T_hopf));
    double p[SHM_MAX_PARAMS], re[64], im[64];
    const double mu = pt1->param;
    shm_params_eval(ps, 1, &r->param, &mu, p);
    shm_error err;
    CHECK_STATUS(shm_linear_eig(ps->model, p, re, im, &err), SHM_OK);
    size_t crit = 0;
    int others_stable = 1;
    for (size_t i = 0; i < ps->model->n_states; i++)
      if (fabs(im[i] - h->omega) < fabs(im[crit] - h->omega))
        crit = i;
    for (size_t i = 0; i < ps->model->n_states; i++)
      others_stable &= fabs(fabs(im[i]) - h->omega) < 0.01 * h->omega || re[i] < 0;
    if (h->l1 < 0) {
      CHECK(re[crit] > 0);
      if (others_stable)
        CHECK(pt1->stable == 1 && pt2->stable == 1);
      ++*n_super;
    } else {
      CHECK(re[crit] < 0);
      CHECK(pt1->stable == 0 && pt2->stable == 0);
      ++*n_sub;
    }
  }
}

/* (b) somieski's Hopf points against the Hurwitz condition; the births. */
static void test_somieski_hopf(void) {
  const char *ks[] = {NULL, "k=-10", "k=-40"};
  for (size_t c = 0; c < 3; c++) {
    shm_params *ps = gear("somieski", ks[c], NULL);
    shm_continue_options o = shm_continue_options_default();
    shm_continue_result *r = NULL;
    shm_error err;
    CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_OK);
    if (!r) {
      shm_params_destroy(ps);
      continue;
    }
    /* Every sign change of the determinant on a fine grid, bisected. */
    double roots[8], a1;
    size_t n_roots = 0;
    double v0 = o.lo, h0 = hurwitz(ps, v0, &a1);
    for (int i = 1; i <= 1450 && n_roots < 8; i++) {
      const double v1 = o.lo + (o.hi - o.lo) * i / 1450, h1 = hurwitz(ps, v1, &a1);
      if ((h0 < 0) != (h1 < 0)) {
        double a = v0, b = v1, ha = h0;
        for (int it = 0; it < 200 && b - a > 1e-13 * b; it++) {
          const double mid = 0.5 * (a + b), hm = hurwitz(ps, mid, &a1);
          if ((hm < 0) == (ha < 0)) {
            a = mid;
            ha = hm;
          } else {
            b = mid;
          }
        }
        roots[n_roots++] = 0.5 * (a + b);
      }
      v0 = v1;
      h0 = h1;
    }
    size_t n_hb = 0;
    for (size_t s = 0; s < r->n_special; s++) {
      const shm_continue_special *h = &r->special[s];
      if (h->branch != 0 || h->type != SHM_PT_HB)
        continue;
      CHECK(n_hb < n_roots);
      if (n_hb < n_roots) {
        CHECK_CLOSE(h->param, roots[n_hb], 1e-8, 0);
        hurwitz(ps, roots[n_hb], &a1);
        CHECK_CLOSE(h->omega, sqrt(a1), 1e-7, 0);
      }
      n_hb++;
    }
    CHECK(n_hb == n_roots && n_hb > 0);
    size_t n_super = 0, n_sub = 0;
    check_births(r, ps, &n_super, &n_sub);
    CHECK(n_super + n_sub == n_hb);
    if (c == 1) /* k = -10: one supercritical point (20.51 m/s), its cycles stable */
      CHECK(n_super == 1 && n_sub == 0 && cycles_from(r, r->special[1].point) &&
            cycles_from(r, r->special[1].point)->pt[1].stable == 1);
    shm_continue_free(r);
    shm_params_destroy(ps);
  }
}

static int same_branches(const shm_continue_result *a, const shm_continue_result *b) {
  if (a->n_branches != b->n_branches || a->n_failures != b->n_failures ||
      a->n_special != b->n_special)
    return 0;
  for (size_t i = 0; i < a->n_branches; i++) {
    const shm_branch *x = &a->branch[i], *y = &b->branch[i];
    if (x->kind != y->kind || x->n != y->n || strcmp(x->stop_reason, y->stop_reason) != 0 ||
        memcmp(x->x, y->x, x->n * x->n_states * sizeof *x->x) != 0 ||
        memcmp(x->xmin, y->xmin, x->n * x->n_vars * sizeof *x->xmin) != 0 ||
        memcmp(a->amp[i], b->amp[i], x->n * a->n_amps * sizeof *a->amp[i]) != 0)
      return 0;
    for (size_t k = 0; k < x->n; k++) {
      const shm_cont_point *p = &x->pt[k], *q = &y->pt[k];
      if (p->type != q->type || p->stable != q->stable || p->param != q->param ||
          p->omega != q->omega || p->period != q->period || p->max_mult != q->max_mult ||
          p->max_re != q->max_re || p->trivial_dev != q->trivial_dev ||
          memcmp(&p->l1, &q->l1, sizeof p->l1) != 0)
        return 0;
    }
  }
  return 1;
}

/* (b) gear5d: two subcritical Hopf points, their cycles: one family from
 * one to the other, one branch, and the lateral family that no Hopf point
 * in the range gives (from the automatic starts); (c) the same result on
 * one and two threads (the two cycle branches from the Hopf points run in
 * parallel). */
static void test_gear5d_threads(void) {
  shm_params *ps = gear("gear5d", "Fz=180000", NULL);
  shm_continue_options o = shm_continue_options_default();
  o.lo = 1;
  o.hi = 300;
  shm_continue_result *r1 = NULL, *r2 = NULL;
  shm_error err;
  o.control.threads = 1;
  CHECK_STATUS(shm_continue_run(ps, &o, &r1, &err), SHM_OK);
  o.control.threads = 2;
  CHECK_STATUS(shm_continue_run(ps, &o, &r2, &err), SHM_OK);
  if (r1 && r2) {
    CHECK(r1->n_branches == 3);
    CHECK(same_branches(r1, r2));
    /* branch 1 from the first Hopf point, branch 2 from a start of no
     * Hopf point (a cycle at an end of the range, stable there) */
    CHECK(r1->origin_branch[1] == 0 && r1->origin_branch[2] == (size_t)-1);
    const shm_branch *lat = &r1->branch[2];
    CHECK(lat->n > 2 && lat->pt[0].type == SHM_PT_EP && lat->pt[lat->n - 1].type == SHM_PT_EP);
    size_t n_super = 0, n_sub = 0;
    check_births(r1, ps, &n_super, &n_sub);
    CHECK(n_sub == 2 && n_super == 0);
  }
  shm_continue_free(r1);
  shm_continue_free(r2);
  shm_params_destroy(ps);
}

typedef struct {
  size_t calls, last_done, total, cancel_at;
  int monotone;
} progress_log;

static int on_progress(void *user, size_t done, size_t total) {
  progress_log *l = user;
  if (l->calls && done < l->last_done)
    l->monotone = 0;
  l->calls++;
  l->last_done = done;
  l->total = total;
  return l->cancel_at && l->calls >= l->cancel_at;
}

/* (d) progress counts the stages and a non-zero return cancels. */
static void test_progress(void) {
  shm_params *ps = gear("somieski", "k=-10", NULL);
  shm_continue_options o = shm_continue_options_default();
  o.hi = 60;
  progress_log l = {0, 0, 0, 0, 1};
  o.control.progress = on_progress;
  o.control.user = &l;
  shm_continue_result *r = NULL;
  shm_error err;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_OK);
  CHECK(r != NULL && l.monotone && l.total == 2 && l.last_done == 2);
  shm_continue_free(r);
  progress_log c = {0, 0, 0, 1, 1};
  o.control.user = &c;
  r = NULL;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_ECANCELED);
  CHECK(r == NULL);
  shm_params_destroy(ps);
}

/* (e) bad options, each named; no Hopf point. */
static void test_bad_options(void) {
  shm_params *ps = gear("somieski", "k=-10", NULL);
  shm_continue_result *r = NULL;
  shm_error err;
  shm_continue_options o = shm_continue_options_default();
  o.lo = 150;
  o.hi = 5;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "lo, hi");
  CHECK(r == NULL);
  o = shm_continue_options_default();
  o.lo = -5;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "lo: ");
  o = shm_continue_options_default();
  o.has_param2 = 1;
  o.param2 = pidx(ps, "V");
  o.lo2 = 5;
  o.hi2 = 10;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "param2: the same parameter 'V'");
  o.param2 = pidx(ps, "k");
  o.lo2 = -60;
  o.hi2 = -20;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "must lie in the range");
  o.hi2 = 0;
  o.curves = 0;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "curves: 0");
  o = shm_continue_options_default();
  o.cycles = 0;
  o.start_df = 1;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "start_df");
  o = shm_continue_options_default();
  o.cont.ds_min = 2;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "cont.ds");
  o = shm_continue_options_default();
  o.param = 999;
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "param: index 999");
  o = shm_continue_options_default();
  o.hi = 15; /* stable throughout (Hopf at 20.51 m/s) */
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_ENOTFOUND);
  CHECK_CONTAINS(err.msg, "no Hopf point for V in [5, 15]");
  CHECK(r == NULL);
  o.cycles = 0; /* the equilibria alone: no failure */
  CHECK_STATUS(shm_continue_run(ps, &o, &r, &err), SHM_OK);
  CHECK(r && r->n_branches == 1 && r->n_special == 2 && r->special[0].type == SHM_PT_EP &&
        r->special[0].param == 5 && r->special[1].param == 15);
  shm_continue_free(r);
  shm_continue_free(NULL);
  shm_params_destroy(ps);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_study_continue SHIMMY\n");
    return 2;
  }
  shimmy = argv[1];
  test_against_cli();
  test_somieski_hopf();
  test_gear5d_threads();
  test_progress();
  test_bad_options();
  return check_summary("study_continue");
}
