/* test_study_critical.c: the critical-values study (shimmy/study_critical.h).
 *
 * (a) Against the CSV `shimmy critical` writes for the same arguments, bit for
 *     bit (argv[1] is the CLI): critical speeds, k_crit over a speed sweep,
 *     the damping needed over a speed range, gear5d's critical speeds.
 * (b) Against closed forms: for somieski, lambda^3 + a2 lambda^2 + a1 lambda
 *     + a0 (shm_somieski_charpoly) has a pair on the imaginary axis where
 *     the Hurwitz determinant h = a2 a1 - a0 vanishes with a1 > 0, omega^2 =
 *     a1. h is quadratic in k (a2, a1, a0 are affine in k): k_crit(V) are
 *     its roots, from h at k = -1, 0, 1; the critical speeds are the sign
 *     changes of h(V), bisected; the damping needed up to V_max is the
 *     minimum of k_crit(V) over the range (golden section). gear5d's
 *     crossings against the characteristic polynomial of a finite-difference
 *     Jacobian (tests/charpoly.h): a root i omega there, the unstable counts
 *     either side.
 * (c) 1 and 2 threads identical. (d) Progress and cancellation. (e) Bad
 *     options; the defaults give an answer. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "charpoly.h"
#include "check.h"
#include "clicsv.h"
#include "shimmy/shimmy.h"

static const char *shimmy;

static shm_params *params_for(const char *model, const char *set) {
  shm_params *ps = shm_params_create(shm_model_find(model), NULL);
  if (set)
    CHECK_STATUS(shm_params_assign(ps, set, "--set", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  return ps;
}

static size_t role(const shm_params *ps, shm_role r) {
  return (size_t)shm_model_role(ps->model, r);
}

static shm_critical_result *run(const shm_params *ps, const shm_critical_options *o) {
  shm_critical_result *r = NULL;
  shm_error err;
  CHECK_STATUS(shm_critical_run(ps, o, &r, &err), SHM_OK);
  if (!r)
    fprintf(stderr, "critical: %s\n", err.msg);
  return r;
}

/* Crossings of the speed in [lo, hi], optionally of `param` at each value of
 * a speed sweep. */
static shm_critical_result *crossings(const shm_params *ps, size_t param, double lo, double hi,
                                      const char *sweep, int threads) {
  shm_critical_options o = shm_critical_options_default();
  o.param = param;
  o.lo = lo;
  o.hi = hi;
  o.control.threads = threads;
  if (sweep)
    CHECK_STATUS(shm_sweep_parse(ps->model, sweep, "--sweep", &o.sweep, NULL), SHM_OK);
  shm_critical_result *r = run(ps, &o);
  shm_sweep_free(&o.sweep);
  return r;
}

/* (a) crossings against the CLI's rows. */
static void crossings_vs_cli(const char *model, const char *set, const char *cli_args,
                             const shm_critical_result *r, const shm_params *ps) {
  clicsv *t = clicsv_run("%s critical --model %s %s%s %s", shimmy, model, set ? "--set " : "",
                         set ? set : "", cli_args);
  CHECK(t && r);
  if (!t || !r) {
    clicsv_free(t);
    return;
  }
  const shm_model *m = ps->model;
  const long cv = clicsv_col(t, m->params[r->param].name);
  const long cs = r->has_sweep ? clicsv_col(t, m->params[r->sweep.param].name) : -1;
  CHECK(t->n_rows == r->n_crossings);
  size_t bad = 0, row = 0;
  for (size_t i = 0; i < r->n_values; i++)
    for (size_t j = r->first[i]; j < r->first[i + 1] && row < t->n_rows; j++, row++) {
      const shm_crossing *c = &r->crossing[j];
      if (r->has_sweep)
        bad += clicsv_num(t, row, cs) != shm_param_to_display(m, r->sweep.param,
                                                                r->sweep.value[i]);
      bad += clicsv_num(t, row, cv) != shm_param_to_display(m, r->param, c->value);
      bad += clicsv_num(t, row, clicsv_col(t, "omega")) != c->omega;
      bad += strcmp(clicsv_str(t, row, clicsv_col(t, "kind")), shm_boundary_kind_name(c->kind));
      bad += clicsv_num(t, row, clicsv_col(t, "n_unstable_below")) != c->n_unstable_below;
      bad += clicsv_num(t, row, clicsv_col(t, "n_unstable_above")) != c->n_unstable_above;
      bad += strcmp(clicsv_str(t, row, clicsv_col(t, "change")), shm_crossing_change(c)) != 0;
    }
  printf("%s critical %s: %zu crossings, %zu fields differ from the CLI\n", model, cli_args,
         r->n_crossings, bad);
  CHECK(bad == 0);
  clicsv_free(t);
}

/* somieski's SI parameters with speed V and damping k. */
static void som_p(const shm_params *ps, double V, double k, double *p) {
  const size_t idx[2] = {SHM_SOM_V, SHM_SOM_K};
  const double si[2] = {V, k};
  shm_params_eval(ps, isnan(k) ? 1 : 2, idx, si, p);
}

static double hurwitz(const double *p, double *a1) {
  double a[3];
  shm_somieski_charpoly(p, a);
  if (a1)
    *a1 = a[1];
  return a[2] * a[1] - a[0];
}

/* The roots k of h(k) = 0 at speed V with a1 > 0, ascending, into k[2]. */
static int k_crit_closed(const shm_params *ps, double V, double *k, double *omega) {
  double p[SHM_MAX_PARAMS], h[3];
  for (int i = 0; i < 3; i++) {
    som_p(ps, V, (double)(i - 1), p);
    h[i] = hurwitz(p, NULL);
  }
  const double A = 0.5 * (h[2] + h[0]) - h[1], B = 0.5 * (h[2] - h[0]), C = h[1];
  const double D = B * B - 4 * A * C;
  if (D < 0)
    return 0;
  const double q = -0.5 * (B + copysign(sqrt(D), B));
  double r[2] = {q / A, C / q};
  if (r[0] > r[1]) {
    const double t = r[0];
    r[0] = r[1];
    r[1] = t;
  }
  int n = 0;
  for (int i = 0; i < 2; i++) {
    double a1;
    som_p(ps, V, r[i], p);
    (void)hurwitz(p, &a1);
    if (a1 > 0) {
      k[n] = r[i];
      omega[n++] = sqrt(a1);
    }
  }
  return n;
}

static void somieski_closed_forms(void) {
  /* Critical speeds at k = -10 and k = 0: sign changes of h(V). */
  const char *sets[] = {NULL, "k=0", "sigma=0.1"};
  for (int s = 0; s < 3; s++) {
    shm_params *ps = params_for("somieski", sets[s]);
    shm_critical_result *r = crossings(ps, SHM_SOM_V, 5, 100, NULL, 0);
    crossings_vs_cli("somieski", sets[s], "--range V=5:100", r, ps);
    double Vc[8], om[8], p[SHM_MAX_PARAMS];
    size_t n = 0;
    const int N = 4000;
    som_p(ps, 5, NAN, p);
    double hprev = hurwitz(p, NULL);
    for (int i = 1; i <= N && n < 8; i++) {
      double b = 5 + 95.0 * i / N, a = 5 + 95.0 * (i - 1) / N;
      som_p(ps, b, NAN, p);
      const double hb = hurwitz(p, NULL);
      if ((hprev < 0) != (hb < 0)) {
        for (int it = 0; it < 200; it++) {
          const double mid = 0.5 * (a + b);
          som_p(ps, mid, NAN, p);
          if ((hurwitz(p, NULL) < 0) == (hprev < 0))
            a = mid;
          else
            b = mid;
        }
        double a1;
        som_p(ps, a, NAN, p);
        (void)hurwitz(p, &a1);
        Vc[n] = a;
        om[n++] = sqrt(a1);
      }
      hprev = hb;
    }
    CHECK(r && r->n_crossings == n);
    for (size_t i = 0; r && i < n && i < r->n_crossings; i++) {
      printf("  %s: critical speed %.12f m/s (Hurwitz %.12f), omega %.9f (sqrt(a1) %.9f)\n",
             sets[s] ? sets[s] : "k=-10", r->crossing[i].value, Vc[i], r->crossing[i].omega,
             om[i]);
      CHECK_CLOSE(r->crossing[i].value, Vc[i], 1e-10, 0);
      CHECK_CLOSE(r->crossing[i].omega, om[i], 1e-9, 0);
      CHECK(r->crossing[i].kind == SHM_BOUNDARY_COMPLEX);
    }
    shm_critical_free(r);
    shm_params_destroy(ps);
  }

  /* k_crit(V) over a speed sweep: the roots of h(k). */
  shm_params *ps = params_for("somieski", NULL);
  const size_t kp = role(ps, SHM_ROLE_TORSION_DAMPING), vp = role(ps, SHM_ROLE_SPEED);
  CHECK(kp == SHM_SOM_K && vp == SHM_SOM_V);
  shm_critical_result *r = crossings(ps, kp, -200, 50, "V=5:90:18", 0);
  crossings_vs_cli("somieski", NULL, "--solve k=-200:50 --sweep V=5:90:18", r, ps);
  double worst = 0;
  size_t compared = 0;
  for (size_t i = 0; r && i < r->n_values; i++) {
    double k[2], om[2];
    const int n = k_crit_closed(ps, r->sweep.value[i], k, om);
    int in = 0;
    for (int j = 0; j < n; j++)
      in += k[j] >= -200 && k[j] <= 50;
    CHECK((size_t)in == r->first[i + 1] - r->first[i]);
    for (size_t j = r->first[i], l = 0; j < r->first[i + 1]; j++) {
      while (l < (size_t)n && !(k[l] >= -200 && k[l] <= 50))
        l++;
      if (l < (size_t)n) {
        worst = fmax(worst, fabs(r->crossing[j].value - k[l]) / fmax(1, fabs(k[l])));
        CHECK_CLOSE(r->crossing[j].omega, om[l], 1e-9, 0);
        compared++;
        l++;
      }
    }
  }
  printf("k_crit(V) at %zu speeds: %zu crossings vs the roots of h(k): worst %.3g relative\n",
         r ? r->n_values : 0, compared, worst);
  CHECK(compared >= 10 && worst < 1e-10);
  shm_critical_free(r);

  /* The damping needed up to V_max: min over V of the lower k_crit(V). */
  for (int s = 0; s < 2; s++) {
    shm_params *pq = params_for("somieski", s ? "sigma=0.1" : NULL);
    shm_critical_options o = shm_critical_options_default();
    o.question = SHM_CRITICAL_REQUIRE_STABLE; /* param: torsion damping; require: speed */
    o.lo = -200;
    o.hi = 50;
    o.require_lo = 5;
    o.require_hi = 100;
    shm_critical_result *q = run(pq, &o);
    clicsv *t = clicsv_run("%s critical %s --require-stable V=5:100 --solve k=-200:50", shimmy,
                           s ? "--set sigma=0.1" : "");
    CHECK(q && t && t->n_rows == 2 * q->n_intervals);
    size_t bad = 0;
    for (size_t i = 0; q && t && i < t->n_rows; i++) {
      const shm_stable_end *e = i % 2 ? &q->interval[i / 2].hi : &q->interval[i / 2].lo;
      bad += clicsv_num(t, i, clicsv_col(t, "interval")) != (double)(i / 2 + 1);
      bad += strcmp(clicsv_str(t, i, clicsv_col(t, "end")), i % 2 ? "max" : "min") != 0;
      bad += clicsv_num(t, i, clicsv_col(t, "k")) != e->q;
      bad += clicsv_num(t, i, clicsv_col(t, "critical")) != e->critical;
      if (e->critical) {
        bad += clicsv_num(t, i, clicsv_col(t, "critical_V")) != e->p;
        bad += clicsv_num(t, i, clicsv_col(t, "omega")) != e->omega;
      } else {
        bad += clicsv_str(t, i, clicsv_col(t, "critical_V"))[0] != '\0';
      }
    }
    printf("require-stable V=5:100 --solve k=-200:50%s: %zu intervals, %zu fields differ from "
           "the CLI\n",
           s ? " (sigma = 0.1)" : "", q ? q->n_intervals : 0, bad);
    CHECK(bad == 0);
    clicsv_free(t);
    /* Closed form: a scan of k_crit(V), then golden section around its minimum. */
    double best = HUGE_VAL, Vb = NAN;
    for (int i = 0; i <= 950; i++) {
      const double V = 5 + 0.1 * i;
      double k[2], om[2];
      if (k_crit_closed(pq, V, k, om) > 0 && k[0] < best) {
        best = k[0];
        Vb = V;
      }
    }
    double a = fmax(5, Vb - 0.1), b = fmin(100, Vb + 0.1);
    const double gr = 0.5 * (sqrt(5.0) - 1);
    for (int it = 0; it < 100; it++) {
      const double c = b - gr * (b - a), d = a + gr * (b - a);
      double kc[2], kd[2], om[2];
      k_crit_closed(pq, c, kc, om);
      k_crit_closed(pq, d, kd, om);
      if (kc[0] < kd[0])
        b = d;
      else
        a = c;
    }
    double kmin[2], om[2];
    const double Vmin = 0.5 * (a + b);
    k_crit_closed(pq, Vmin, kmin, om);
    CHECK(q && q->n_intervals == 1);
    if (q && q->n_intervals == 1) {
      const shm_stable_interval *iv = &q->interval[0];
      printf("  stable for k in [%g, %.10g], critical at V = %.6f (closed form %.10g at V = "
             "%.6f)\n",
             iv->lo.q, iv->hi.q, iv->hi.p, kmin[0], Vmin);
      CHECK(iv->lo.q == -200 && !iv->lo.critical);
      CHECK(iv->hi.critical);
      CHECK_CLOSE(iv->hi.q, kmin[0], 1e-8, 0);
      CHECK_CLOSE(iv->hi.p, Vmin, 0, 1e-3);
      CHECK_CLOSE(iv->hi.omega, om[0], 1e-6, 0);
    }
    shm_critical_free(q);
    shm_params_destroy(pq);
  }
  shm_params_destroy(ps);
}

/* The number of roots with Re > 0 of gear5d's FD characteristic polynomial at
 * speed V, and the distance of the nearest root to i omega. */
static int g5_roots(const shm_params *ps, double V, double omega, double *dist) {
  const shm_model *m = ps->model;
  const size_t vp = role(ps, SHM_ROLE_SPEED), n = m->n_states;
  double p[SHM_MAX_PARAMS], x[CP_MAX], J[CP_MAX * CP_MAX], re[CP_MAX], im[CP_MAX];
  shm_params_eval(ps, 1, &vp, &V, p);
  CHECK(shm_model_equilibrium(m, p, x) == 0);
  CHECK_STATUS(shm_jacobian_fd(m, p, 0.0, x, 0, J, NULL), SHM_OK);
  long double c[CP_MAX + 1];
  cp_charpoly(n, J, c);
  cp_roots(n, c, re, im);
  int unstable = 0;
  *dist = HUGE_VAL;
  for (size_t i = 0; i < n; i++) {
    unstable += re[i] > 0;
    *dist = fmin(*dist, hypot(re[i], fabs(im[i]) - omega));
  }
  return unstable;
}

static void gear5d_crossings(void) {
  shm_params *ps = params_for("gear5d", NULL);
  shm_critical_result *r = crossings(ps, role(ps, SHM_ROLE_SPEED), 1, 300, NULL, 0);
  crossings_vs_cli("gear5d", NULL, "--range V=1:300", r, ps);
  CHECK(r && r->n_crossings >= 1);
  for (size_t j = 0; r && j < r->n_crossings; j++) {
    const shm_crossing *c = &r->crossing[j];
    double d0, d1, d2;
    const double dv = 1e-5 * 299;
    const int below = g5_roots(ps, c->value - dv, c->omega, &d1);
    const int above = g5_roots(ps, c->value + dv, c->omega, &d2);
    (void)g5_roots(ps, c->value, c->omega, &d0);
    printf("  gear5d: crossing at V = %.9f, omega = %.6f: nearest FD root %.3g away; "
           "unstable %d -> %d (study %d -> %d)\n",
           c->value, c->omega, d0, below, above, c->n_unstable_below, c->n_unstable_above);
    CHECK(d0 < 1e-6 * c->omega);
    CHECK(below == c->n_unstable_below && above == c->n_unstable_above);
  }
  shm_critical_free(r);
  shm_params_destroy(ps);
}

static void threads_identical(void) {
  shm_params *ps = params_for("somieski", NULL);
  shm_critical_result *a = crossings(ps, SHM_SOM_K, -200, 50, "V=5:90:18", 1);
  shm_critical_result *b = crossings(ps, SHM_SOM_K, -200, 50, "V=5:90:18", 2);
  CHECK(a && b && a->n_crossings == b->n_crossings && a->n_crossings > 0);
  if (a && b && a->n_crossings == b->n_crossings) {
    CHECK(memcmp(a->first, b->first, (a->n_values + 1) * sizeof *a->first) == 0);
    int same = 1;
    for (size_t j = 0; j < a->n_crossings; j++)
      same &= a->crossing[j].value == b->crossing[j].value &&
              a->crossing[j].omega == b->crossing[j].omega &&
              a->crossing[j].n_unstable_above == b->crossing[j].n_unstable_above;
    CHECK(same);
  }
  shm_critical_free(a);
  shm_critical_free(b);
  shm_params_destroy(ps);
}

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
  shm_params *ps = params_for("somieski", NULL);
  for (int cancel = 0; cancel < 2; cancel++) {
    shm_critical_options o = shm_critical_options_default();
    o.param = SHM_SOM_K;
    o.lo = -200;
    o.hi = 50;
    o.n_scan = 101;
    CHECK_STATUS(shm_sweep_parse(ps->model, "V=5:90:40", "--sweep", &o.sweep, NULL), SHM_OK);
    prog g = {0, 0, 0, cancel ? 2 : 0, 0};
    o.control.threads = 2;
    o.control.progress = on_progress;
    o.control.user = &g;
    shm_critical_result *r = NULL;
    shm_error err;
    const shm_status st = shm_critical_run(ps, &o, &r, &err);
    if (cancel) {
      CHECK_STATUS(st, SHM_ECANCELED);
      CHECK(r == NULL && g.calls == 2 && g.last < 40);
    } else {
      CHECK_STATUS(st, SHM_OK);
      CHECK(g.calls >= 2 && g.last == 40 && g.total == 40 && !g.decreasing);
    }
    shm_critical_free(r);
    shm_sweep_free(&o.sweep);
  }
  shm_params_destroy(ps);
}

static void bad_options_and_defaults(void) {
  shm_params *ps = params_for("somieski", NULL);
  shm_critical_result *r = NULL;
  shm_error err;
  /* The defaults: the speed over V +- 10 V = 0.55 ... 550 m/s (V = 50). */
  shm_critical_options o = shm_critical_options_default();
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_OK);
  CHECK(r && r->param == SHM_SOM_V && r->n_values == 1);
  if (r) {
    CHECK_CLOSE(r->lo, 0.55, 1e-15, 0);
    CHECK_CLOSE(r->hi, 550, 1e-15, 0);
    CHECK(r->n_crossings >= 1 && r->crossing[0].value > 20 && r->crossing[0].value < 21);
  }
  shm_critical_free(r);
  o.question = SHM_CRITICAL_REQUIRE_STABLE; /* k = -10: -110 ... 90; speeds 0.55 ... 550 */
  o.require_hi = 90;
  o.require_lo = 5;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_OK);
  CHECK(r && r->param == SHM_SOM_K && r->require_param == SHM_SOM_V);
  if (r) {
    CHECK_CLOSE(r->lo, -110, 1e-15, 0);
    CHECK_CLOSE(r->hi, 90, 1e-15, 0);
    CHECK(r->n_intervals == 1 && r->interval[0].lo.q == -110);
  }
  shm_critical_free(r);

  o = shm_critical_options_default();
  o.question = (shm_critical_question)7;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "question");
  CHECK(r == NULL);
  o = shm_critical_options_default();
  o.param = 999;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "param = 999");
  o = shm_critical_options_default();
  o.lo = 50;
  o.hi = 10;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "empty, inverted");
  o.lo = 0;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "V must be > 0");
  o = shm_critical_options_default();
  o.n_scan = 1;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "n_scan = 1");
  o = shm_critical_options_default();
  CHECK_STATUS(shm_sweep_parse(ps->model, "V=5,6", "--sweep", &o.sweep, NULL), SHM_OK);
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_EINVAL); /* V swept and searched */
  CHECK_CONTAINS(err.msg, "both 'V'");
  o.question = SHM_CRITICAL_REQUIRE_STABLE;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "sweep does not combine");
  shm_sweep_free(&o.sweep);
  o = shm_critical_options_default();
  o.question = SHM_CRITICAL_REQUIRE_STABLE;
  o.require_param = SHM_SOM_K;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "same parameter 'k'");
  o.require_param = SHM_CRITICAL_BY_ROLE;
  o.grid_nodes = 2;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "grid_nodes = 2");
  o.grid_nodes = 41;
  o.require_lo = 1;
  o.require_hi = NAN;
  CHECK_STATUS(shm_critical_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "require_lo, require_hi");
  CHECK(r == NULL);
  shm_params_destroy(ps);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s SHIMMY\n", argv[0]);
    return 2;
  }
  shimmy = argv[1];
  somieski_closed_forms();
  gear5d_crossings();
  threads_identical();
  progress();
  bad_options_and_defaults();
  return check_summary("test_study_critical");
}
