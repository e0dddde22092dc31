/* test_study_eig.c: the eigenvalue study (shimmy/study_eig.h).
 *
 * (a) Against the CSV `shimmy eig` writes for the same arguments, bit for
 *     bit (argv[1] is the CLI).
 * (b) Against independent routes: somieski's eigenvalues as the roots of its
 *     closed-form characteristic polynomial (eq. 13, shm_somieski_charpoly);
 *     gear5d's as the roots of the characteristic polynomial of a Jacobian by
 *     central differences (Faddeev-LeVerrier, Durand-Kerner: no LAPACK, no
 *     analytic Jacobian); landing's (18 states) through the power sums
 *     tr(J^k) = sum lambda^k, k = -2 ... 4, with J^-1 by Gauss-Jordan.
 * (c) 1 and 2 threads give identical arrays.
 * (d) Progress counts and cancellation.
 * (e) Bad options, and a point whose equilibrium does not exist. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "charpoly.h"
#include "check.h"
#include "clicsv.h"
#include "shimmy/shimmy.h"

static const char *shimmy;

static shm_params *params_for(const char *model, size_t n_set, const char *const *set) {
  shm_params *ps = shm_params_create(shm_model_find(model), NULL);
  for (size_t i = 0; i < n_set; i++)
    CHECK_STATUS(shm_params_assign(ps, set[i], "--set", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  return ps;
}

static shm_eig_sweep_result *run_sweeps(const shm_params *ps, size_t n, const char *const *spec,
                                        int threads) {
  shm_eig_sweep_options o = shm_eig_sweep_options_default();
  o.control.threads = threads;
  for (size_t s = 0; s < n; s++)
    CHECK_STATUS(shm_sweep_parse(ps->model, spec[s], "--sweep", &o.sweep[s], NULL), SHM_OK);
  o.n_sweeps = n;
  shm_eig_sweep_result *r = NULL;
  shm_error err;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_OK);
  for (size_t s = 0; s < n; s++)
    shm_sweep_free(&o.sweep[s]);
  return r;
}

/* (a) the study against the CLI's CSV for the same arguments. */
static void against_cli(const char *model, size_t n_set, const char *const *set, size_t n_sw,
                        const char *const *spec) {
  char args[1024] = "";
  size_t len = 0;
  for (size_t i = 0; i < n_set; i++)
    len += (size_t)snprintf(args + len, sizeof args - len, " --set %s", set[i]);
  for (size_t s = 0; s < n_sw; s++)
    len += (size_t)snprintf(args + len, sizeof args - len, " --sweep %s", spec[s]);
  clicsv *t = clicsv_run("%s eig --model %s%s", shimmy, model, args);
  CHECK(t != NULL);
  shm_params *ps = params_for(model, n_set, set);
  shm_eig_sweep_result *r = run_sweeps(ps, n_sw, spec, 0);
  if (!t || !r) {
    clicsv_free(t);
    shm_eig_sweep_free(r);
    shm_params_destroy(ps);
    return;
  }
  const shm_model *m = ps->model;
  CHECK(t->n_rows == r->n_points);
  size_t bad = 0;
  for (size_t k = 0; k < r->n_points && k < t->n_rows; k++) {
    for (size_t s = 0; s < n_sw; s++) {
      const size_t p = r->sweep[s].param;
      bad += clicsv_num(t, k, clicsv_col(t, m->params[p].name)) !=
             shm_param_to_display(m, p, r->value[k * n_sw + s]);
    }
    for (size_t i = 0; i < r->n_states; i++) {
      char re[32], im[32];
      snprintf(re, sizeof re, "re_%zu", i + 1);
      snprintf(im, sizeof im, "im_%zu", i + 1);
      bad += clicsv_num(t, k, clicsv_col(t, re)) != r->re[k * r->n_states + i];
      bad += clicsv_num(t, k, clicsv_col(t, im)) != r->im[k * r->n_states + i];
    }
    bad += clicsv_num(t, k, clicsv_col(t, "max_re")) != r->max_re[k];
    bad += clicsv_num(t, k, clicsv_col(t, "stable")) != r->stable[k];
    bad += clicsv_num(t, k, clicsv_col(t, "n_unstable")) != r->n_unstable[k];
  }
  printf("%s eig%s: %zu points, %zu fields differ from the CLI\n", model, args, r->n_points, bad);
  CHECK(bad == 0);
  clicsv_free(t);
  shm_eig_sweep_free(r);
  shm_params_destroy(ps);
}

/* The SI parameters of point k of r. */
static void point_params(const shm_params *ps, const shm_eig_sweep_result *r, size_t k,
                         double *p) {
  size_t idx[SHM_EIG_MAX_SWEEPS];
  double si[SHM_EIG_MAX_SWEEPS];
  for (size_t s = 0; s < r->n_sweeps; s++) {
    idx[s] = r->sweep[s].param;
    si[s] = r->value[k * r->n_sweeps + s];
  }
  shm_params_eval(ps, r->n_sweeps, idx, si, p);
}

/* (b) somieski: the roots of a^3 + a2 l^2 + a1 l + a0 (eq. 13). */
static void somieski_charpoly(void) {
  const char *set[] = {"k=-10"};
  shm_params *ps = params_for("somieski", 1, set);
  const char *spec[] = {"V=5:85:17", "e=-0.5:0.5:11"};
  shm_eig_sweep_result *r = run_sweeps(ps, 2, spec, 0);
  double worst = 0.0;
  size_t sign_ok = 0;
  for (size_t k = 0; r && k < r->n_points; k++) {
    double p[SHM_MAX_PARAMS], a[3], re[3], im[3];
    point_params(ps, r, k, p);
    shm_somieski_charpoly(p, a);
    const long double c[4] = {a[0], a[1], a[2], 1.0L};
    cp_roots(3, c, re, im);
    double scale = 0.0;
    for (int i = 0; i < 3; i++)
      scale = fmax(scale, hypot(re[i], im[i]));
    worst = fmax(worst, cp_match(3, r->re + 3 * k, r->im + 3 * k, re, im, scale));
    /* Hurwitz: all roots stable iff a2 > 0, a0 > 0 and a2 a1 > a0. */
    const int hurwitz = a[2] > 0 && a[0] > 0 && a[2] * a[1] > a[0];
    sign_ok += hurwitz == r->stable[k];
  }
  printf("somieski: eigenvalues vs the roots of eq. 13 at %zu points: worst %.3g relative; "
         "stable = Hurwitz at %zu\n",
         r ? r->n_points : 0, worst, sign_ok);
  CHECK(r && worst < 1e-12);
  CHECK(r && sign_ok == r->n_points);
  shm_eig_sweep_free(r);
  shm_params_destroy(ps);
}

/* (b) gear5d: the characteristic polynomial of a finite-difference Jacobian. */
static void gear5d_fd(void) {
  shm_params *ps = params_for("gear5d", 0, NULL);
  const shm_model *m = ps->model;
  const char *spec[] = {"V=1:300:13"};
  shm_eig_sweep_result *r = run_sweeps(ps, 1, spec, 0);
  const size_t n = m->n_states;
  double worst = 0.0;
  for (size_t k = 0; r && k < r->n_points; k++) {
    double p[SHM_MAX_PARAMS], x[CP_MAX], J[CP_MAX * CP_MAX], re[CP_MAX], im[CP_MAX];
    point_params(ps, r, k, p);
    CHECK(shm_model_equilibrium(m, p, x) == 0);
    CHECK_STATUS(shm_jacobian_fd(m, p, 0.0, x, 0, J, NULL), SHM_OK);
    long double c[CP_MAX + 1];
    cp_charpoly(n, J, c);
    cp_roots(n, c, re, im);
    double scale = 0.0;
    for (size_t i = 0; i < n; i++)
      scale = fmax(scale, hypot(re[i], im[i]));
    worst = fmax(worst, cp_match(n, r->re + n * k, r->im + n * k, re, im, scale));
  }
  printf("gear5d: eigenvalues vs the roots of det(lambda I - J_fd): worst %.3g relative\n",
         worst);
  CHECK(r && worst < 1e-7);
  shm_eig_sweep_free(r);
  shm_params_destroy(ps);
}

/* Gauss-Jordan inverse with partial pivoting (n <= 32); 0 if singular. */
static int invert(size_t n, const double *A, double *B) {
  double W[32 * 64];
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < 2 * n; j++)
      W[i * 2 * n + j] = j < n ? A[i * n + j] : (j - n == i);
  for (size_t c = 0; c < n; c++) {
    size_t piv = c;
    for (size_t i = c + 1; i < n; i++)
      if (fabs(W[i * 2 * n + c]) > fabs(W[piv * 2 * n + c]))
        piv = i;
    if (W[piv * 2 * n + c] == 0.0)
      return 0;
    for (size_t j = 0; j < 2 * n; j++) {
      const double t = W[c * 2 * n + j];
      W[c * 2 * n + j] = W[piv * 2 * n + j];
      W[piv * 2 * n + j] = t;
    }
    const double d = W[c * 2 * n + c];
    for (size_t j = 0; j < 2 * n; j++)
      W[c * 2 * n + j] /= d;
    for (size_t i = 0; i < n; i++)
      if (i != c) {
        const double f = W[i * 2 * n + c];
        for (size_t j = 0; j < 2 * n; j++)
          W[i * 2 * n + j] -= f * W[c * 2 * n + j];
      }
  }
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      B[i * n + j] = W[i * 2 * n + n + j];
  return 1;
}

static void matmul(size_t n, const double *A, const double *B, double *C) {
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      double s = 0.0;
      for (size_t l = 0; l < n; l++)
        s += A[i * n + l] * B[l * n + j];
      C[i * n + j] = s;
    }
}

/* (b) landing: tr(J^k) = sum lambda^k for k = 1..4 and, through J^-1, k = -1, -2
 * (the negative powers weigh the slow modes, the positive ones the fast). */
static void landing_power_sums(void) {
  const char *set[] = {"k=-10", "kappa=0"};
  shm_params *ps = params_for("landing", 2, set);
  const shm_model *m = ps->model;
  const char *spec[] = {"V=20:80:4"};
  shm_eig_sweep_result *r = run_sweeps(ps, 1, spec, 0);
  const size_t n = m->n_states;
  CHECK(n <= 32);
  double worst = 0.0;
  for (size_t k = 0; r && n <= 32 && k < r->n_points; k++) {
    double p[SHM_MAX_PARAMS], x[32], J[32 * 32], Ji[32 * 32], P[32 * 32], T[32 * 32];
    point_params(ps, r, k, p);
    CHECK(shm_model_equilibrium(m, p, x) == 0);
    CHECK_STATUS(shm_jacobian_fd(m, p, 0.0, x, 0, J, NULL), SHM_OK);
    CHECK(invert(n, J, Ji));
    for (int inv = 0; inv < 2; inv++) {
      const double *A = inv ? Ji : J;
      memcpy(P, A, n * n * sizeof *P);
      for (int pw = 1; pw <= (inv ? 2 : 4); pw++) {
        if (pw > 1) {
          matmul(n, P, A, T);
          memcpy(P, T, n * n * sizeof *P);
        }
        double tr = 0.0;
        for (size_t i = 0; i < n; i++)
          tr += P[i * n + i];
        double complex sum = 0.0;
        double mag = 0.0;
        for (size_t i = 0; i < n; i++) {
          const double complex l = r->re[k * n + i] + I * r->im[k * n + i];
          const double complex lk = cpow(inv ? 1.0 / l : l, pw);
          sum += lk;
          mag += cabs(lk);
        }
        worst = fmax(worst, cabs(sum - tr) / mag);
      }
    }
  }
  printf("landing (%zu states): sum lambda^k vs tr(J_fd^k), k = -2..4: worst %.3g relative\n",
         n, worst);
  CHECK(r && worst < 1e-7);
  shm_eig_sweep_free(r);
  shm_params_destroy(ps);
}

/* (c) threads. */
static void threads_identical(void) {
  shm_params *ps = params_for("somieski", 0, NULL);
  const char *spec[] = {"V=5:85:33", "e=-0.5:0.5:41"};
  shm_eig_sweep_result *a = run_sweeps(ps, 2, spec, 1), *b = run_sweeps(ps, 2, spec, 2);
  CHECK(a && b && a->n_points == b->n_points);
  if (a && b) {
    const size_t n = a->n_points * a->n_states;
    CHECK(memcmp(a->re, b->re, n * sizeof *a->re) == 0);
    CHECK(memcmp(a->im, b->im, n * sizeof *a->im) == 0);
    CHECK(memcmp(a->n_unstable, b->n_unstable, a->n_points * sizeof *a->n_unstable) == 0);
    CHECK(memcmp(a->value, b->value, a->n_points * 2 * sizeof *a->value) == 0);
  }
  shm_eig_sweep_free(a);
  shm_eig_sweep_free(b);
  shm_params_destroy(ps);
}

/* (d) progress. */
typedef struct {
  size_t calls, last, total, cancel_after;
  int decreasing;
} prog;

static int on_progress(void *user, size_t done, size_t total) {
  prog *g = user;
  if (g->calls && done < g->last)
    g->decreasing = 1;
  g->calls++;
  g->last = done;
  g->total = total;
  return g->cancel_after && g->calls >= g->cancel_after;
}

static void progress(void) {
  shm_params *ps = params_for("somieski", 0, NULL);
  for (int threads = 1; threads <= 2; threads++) {
    for (int cancel = 0; cancel < 2; cancel++) {
      shm_eig_sweep_options o = shm_eig_sweep_options_default();
      CHECK_STATUS(shm_sweep_parse(ps->model, "V=5:85:400", "--sweep", &o.sweep[0], NULL),
                   SHM_OK);
      o.n_sweeps = 1;
      prog g = {0, 0, 0, cancel ? 3 : 0, 0};
      o.control.threads = threads;
      o.control.progress = on_progress;
      o.control.user = &g;
      shm_eig_sweep_result *r = (shm_eig_sweep_result *)&g; /* must be reset to NULL */
      shm_error err;
      const shm_status st = shm_eig_sweep_run(ps, &o, &r, &err);
      if (cancel) {
        CHECK_STATUS(st, SHM_ECANCELED);
        CHECK(r == NULL);
        CHECK(g.calls == 3 && g.last < 400);
        CHECK_CONTAINS(err.msg, "cancelled");
      } else {
        CHECK_STATUS(st, SHM_OK);
        CHECK(g.calls >= 2 && g.last == 400 && g.total == 400 && !g.decreasing);
      }
      shm_eig_sweep_free(st == SHM_OK ? r : NULL);
      shm_sweep_free(&o.sweep[0]);
    }
  }
  shm_params_destroy(ps);
}

/* (e) bad options and a failing point. */
static void bad_options(void) {
  shm_params *ps = params_for("somieski", 0, NULL);
  const shm_model *m = ps->model;
  shm_eig_sweep_options o = shm_eig_sweep_options_default();
  shm_eig_sweep_result *r = NULL;
  shm_error err;
  /* The default: the single point; V = 50, k = -10 is unstable. */
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_OK);
  CHECK(r && r->n_points == 1 && r->n_sweeps == 0 && r->stable[0] == 0 &&
        r->n_unstable[0] == 2);
  shm_eig_sweep_free(r);
  o.n_sweeps = 3;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "n_sweeps");
  CHECK(r == NULL);
  double v[3] = {10, 20, 30};
  o.n_sweeps = 2;
  o.sweep[0] = (shm_sweep){SHM_SOM_V, 3, v, "V=10,20,30"};
  o.sweep[1] = (shm_sweep){SHM_SOM_V, 3, v, "V=10,20,30"};
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "same parameter 'V'");
  o.n_sweeps = 1;
  o.sweep[0].param = m->n_params;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "sweep[0]: parameter index");
  o.sweep[0].param = SHM_SOM_V;
  o.sweep[0].n = 0;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "sweep[0] (V) has no values");
  o.sweep[0].n = 3;
  v[1] = -1;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "sweep[0] value 2: V must be > 0");
  v[1] = NAN;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "finite");
  v[1] = 20;
  /* Too many points. */
  double *big = malloc(2001 * sizeof *big);
  for (size_t i = 0; i < 2001; i++)
    big[i] = 1.0 + (double)i;
  o.n_sweeps = 2;
  o.sweep[0] = (shm_sweep){SHM_SOM_V, 2001, big, "V"};
  o.sweep[1] = (shm_sweep){SHM_SOM_FZ, 2001, big, "Fz"};
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "4004001 points is too many");
  free(big);
  CHECK_STATUS(shm_eig_sweep_run(ps, NULL, &r, &err), SHM_EINVAL);
  shm_params_destroy(ps);

  /* landing at a tyre stiffness without equilibrium: that point fails, the
   * study goes on. */
  ps = params_for("landing", 0, NULL);
  o = shm_eig_sweep_options_default();
  CHECK_STATUS(shm_sweep_parse(ps->model, "kt=1e4,1e6", "--sweep", &o.sweep[0], NULL), SHM_OK);
  o.n_sweeps = 1;
  CHECK_STATUS(shm_eig_sweep_run(ps, &o, &r, &err), SHM_OK);
  CHECK(r && r->n_failed == 1 && r->status[0] != SHM_OK && r->status[1] == SHM_OK);
  if (r) {
    CHECK_CONTAINS(r->message[0], "no equilibrium");
    CHECK(r->message[1] == NULL && isnan(r->max_re[0]) && !isnan(r->max_re[1]));
  }
  shm_eig_sweep_free(r);
  shm_sweep_free(&o.sweep[0]);
  shm_params_destroy(ps);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s SHIMMY\n", argv[0]);
    return 2;
  }
  shimmy = argv[1];
  {
    const char *sw[] = {"V=5:85:33", "e=-0.5:0.5:41"};
    against_cli("somieski", 0, NULL, 2, sw);
    const char *set[] = {"V=85"};
    const char *sw1[] = {"e=-0.5:0.5:1001"};
    against_cli("somieski", 1, set, 1, sw1);
    against_cli("somieski", 0, NULL, 0, NULL);
    const char *sw2[] = {"V=1:300:50"};
    against_cli("gear5d", 0, NULL, 1, sw2);
    const char *set3[] = {"k=-10", "kappa=0"};
    against_cli("landing", 2, set3, 0, NULL);
    const char *sw4[] = {"delta=1:10:10"};
    against_cli("somieski", 0, NULL, 1, sw4);
  }
  somieski_charpoly();
  gear5d_fd();
  landing_power_sums();
  threads_identical();
  progress();
  bad_options();
  return check_summary("test_study_eig");
}
