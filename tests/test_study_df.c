/* test_study_df.c: the describing-function study (shimmy/study_df.h).
 *  (a) its values against the CSV `shimmy df` writes for the same arguments,
 *      bit for bit (argv[1]: the CLI);
 *  (b) against independent values: Somieski's single loop
 *      (shm_somieski_loop_cycles: w from Im[1/(L1 L2)(iw)] = 0, A from the
 *      loop gain) and eq. (39) as printed, eq. (40) for the study's own
 *      quadratic fits, the tables of the describing functions against the
 *      textbook closed forms of the sine arch (J1), saturation, the relay and
 *      the dead zone (Gelb & Vander Velde 1968, typed in here), the
 *      simulated amplitudes against the harmonic balance within the
 *      tolerance of docs/df.md;
 *  (c) one thread against two; (d) the progress callback and cancellation;
 *  (e) bad options. */
/* j1: POSIX, declared by <math.h> under the build's _DEFAULT_SOURCE */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "clicsv.h"
#include "shimmy/shimmy.h"

static const char *shimmy;
static const shm_model *M;

static shm_params *nominal(void) {
  shm_params *ps = shm_params_create(M, NULL);
  shm_params_finish(ps, NULL);
  return ps;
}

static void parse(const char *spec, shm_sweep *sw) {
  shm_error err;
  CHECK_STATUS(shm_sweep_parse(M, spec, "--sweep", sw, &err), SHM_OK);
}

/* (a) Every cell of the CLI's CSV t against the study's result, in the
 * writer's row order; exact equality of the doubles. */
static void check_against_csv(const shm_df_result *r, const clicsv *t) {
  CHECK(t != NULL);
  if (!t)
    return;
  size_t row = 0, n_cmp = 0;
  const long cc = clicsv_col(t, "cycle"), ca = clicsv_col(t, "amplitude"),
             cw = clicsv_col(t, "omega"), cs = clicsv_col(t, "stable");
  for (size_t k = 0; k < r->n_points; k++) {
    const size_t nc = r->n_cycles[k], rows = nc ? nc : (r->compare_sim ? 1 : 0);
    for (size_t c = 0; c < rows; c++, row++) {
      for (size_t s = 0; s < r->n_dims; s++) {
        const long col = clicsv_col(t, M->params[r->dim_param[s]].name);
        CHECK(clicsv_num(t, row, col) ==
              shm_param_to_display(M, r->dim_param[s], r->point_value[k * r->n_dims + s]));
      }
      const shm_hb_cycle *cy = nc ? &r->cycles[r->first_cycle[k] + c] : NULL;
      CHECK(clicsv_num(t, row, cc) == (double)(nc ? c + 1 : 0));
      CHECK(clicsv_num(t, row, ca) == (cy ? cy->amplitude : 0.0));
      CHECK(clicsv_num(t, row, cw) == (cy ? cy->omega : 0.0));
      CHECK(clicsv_num(t, row, cs) == (cy ? cy->stable : 1));
      for (size_t i = 0; i < M->n_states; i++) {
        char name[96];
        snprintf(name, sizeof name, "%s_amp", M->states[i].name);
        CHECK(clicsv_num(t, row, clicsv_col(t, name)) == (cy ? cy->state_amp[i] : 0.0));
      }
      if (r->compare_sim)
        for (size_t s = 0; s < 2; s++) {
          const shm_settle_result *sr = &r->sim[2 * k + s];
          const char *w = s ? "sim_large" : "sim_small";
          char col[64];
          snprintf(col, sizeof col, "%s_amplitude", w);
          CHECK(clicsv_num(t, row, clicsv_col(t, col)) == sr->alpha_amp);
          snprintf(col, sizeof col, "%s_omega", w);
          const double wo = clicsv_num(t, row, clicsv_col(t, col));
          CHECK(sr->outcome == SHM_SETTLE_CYCLE ? wo == sr->omega : isnan(wo));
          snprintf(col, sizeof col, "%s_outcome", w);
          CHECK(strcmp(clicsv_str(t, row, clicsv_col(t, col)),
                       shm_settle_outcome_name(sr->outcome)) == 0);
        }
      n_cmp++;
    }
  }
  CHECK(row == t->n_rows);
  CHECK(n_cmp > 0);
}

/* (a) and (b): a sweep over V and a family in k, exact describing
 * functions, against the CLI and against the single loop and (39). */
static void test_exact_grid(void) {
  shm_params *ps = nominal();
  shm_sweep sv, sk;
  parse("V=5:100:20", &sv);
  parse("k=0,-20,-40", &sk);
  shm_df_options o = shm_df_options_default();
  o.n_sweeps = 1;
  o.sweeps = &sv;
  o.family = &sk;
  shm_df_result *r = NULL;
  shm_error err;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_OK);
  if (!r)
    return;
  CHECK(r->n_points == 60 && r->n_dims == 2 && r->has_family);
  clicsv *t = clicsv_run("%s df --sweep V=5:100:20 --family k=0,-20,-40", shimmy);
  check_against_csv(r, t);
  clicsv_free(t);
  /* The single loop, an independent route, and (39) as printed (e = a). */
  size_t n_loop = 0;
  for (size_t k = 0; k < r->n_points; k++) {
    CHECK_STATUS(r->point_error[k].status, SHM_OK);
    double p[SHM_MAX_PARAMS];
    size_t idx[2] = {r->dim_param[0], r->dim_param[1]};
    shm_params_eval(ps, 2, idx, &r->point_value[2 * k], p);
    double A[8], w[8];
    int st[8];
    size_t nl = 0;
    const shm_status sl =
        shm_somieski_loop_cycles(p, NULL, 1.5e-6, 1.5, 1000, A, w, st, 8, &nl, NULL);
    CHECK(sl == SHM_OK || sl == SHM_ENOTFOUND);
    CHECK(nl == r->n_cycles[k]);
    const double V = p[SHM_SOM_V], kk = p[SHM_SOM_K];
    for (size_t c = 0; c < nl && c < r->n_cycles[k]; c++) {
      const shm_hb_cycle *cy = &r->cycles[r->first_cycle[k] + c];
      CHECK_CLOSE(cy->amplitude, A[c], 1e-9, 0);
      CHECK_CLOSE(cy->omega, w[c], 1e-9, 0);
      CHECK(cy->stable == st[c]);
      CHECK_CLOSE(cy->omega, sqrt(30 * (30270 - kk * V)) / 3, 1e-9, 0);
      n_loop++;
    }
  }
  CHECK(n_loop > 30);
  shm_df_free(r);
  shm_sweep_free(&sv);
  shm_sweep_free(&sk);
  shm_params_destroy(ps);
}

/* (a) and (b): the polynomial fits over 0:0.2 against the CLI, and the
 * cycles against eq. (40) with the fits' A^2 coefficients, and the single
 * loop given the same fits. */
static void test_poly_grid(void) {
  shm_params *ps = nominal();
  shm_sweep sv, sk;
  parse("V=50:100:6", &sv);
  parse("k=-20,-30,-40", &sk);
  shm_df_options o = shm_df_options_default();
  o.n_sweeps = 1;
  o.sweeps = &sv;
  o.family = &sk;
  o.approx = SHM_DF_APPROX_POLY;
  o.fit.degree = 2;
  o.fit.a_lo = 0.0;
  o.fit.a_hi = 0.2;
  o.fit_range_given = 1;
  shm_df_result *r = NULL;
  CHECK_STATUS(shm_df_run(ps, &o, &r, NULL), SHM_OK);
  if (!r)
    return;
  clicsv *t = clicsv_run("%s df --approx poly --poly-order 2 --fit-range 0:0.2 --sweep "
                         "V=50:100:6 --family k=-20,-30,-40",
                         shimmy);
  check_against_csv(r, t);
  clicsv_free(t);
  /* N1 - e N2 = (cMa - e cFa) + q A^2 per unit Fz, with the fits' c[1]. */
  const shm_df_poly *f1 = &r->law_fit[0], *f2 = &r->law_fit[1];
  CHECK(r->law_fit_error[0].status == SHM_OK && r->law_fit_error[1].status == SHM_OK);
  CHECK(f1->degree == 2 && f1->a_hi == 0.2);
  const double e = ps->value[SHM_SOM_E];
  const double q = f1->c[1] - e * f2->c[1];
  const shm_df_override ov[3] = {{shm_df_poly_override, f1}, {shm_df_poly_override, f2},
                                 {NULL, NULL}};
  size_t n40 = 0;
  for (size_t k = 0; k < r->n_points; k++) {
    double p[SHM_MAX_PARAMS];
    size_t idx[2] = {r->dim_param[0], r->dim_param[1]};
    shm_params_eval(ps, 2, idx, &r->point_value[2 * k], p);
    const double a40 = shm_somieski_alpha40(p, q);
    CHECK(r->n_cycles[k] == (isnan(a40) ? 0u : 1u));
    if (r->n_cycles[k] == 1 && !isnan(a40)) {
      CHECK_CLOSE(r->cycles[r->first_cycle[k]].amplitude, a40, 1e-9, 0);
      n40++;
    }
    double A[8], w[8];
    int st[8];
    size_t nl = 0;
    shm_somieski_loop_cycles(p, ov, 1.5e-6, 1.5, 1000, A, w, st, 8, &nl, NULL);
    CHECK(nl == r->n_cycles[k]);
    if (nl == 1 && r->n_cycles[k] == 1)
      CHECK_CLOSE(r->cycles[r->first_cycle[k]].amplitude, A[0], 1e-9, 0);
  }
  CHECK(n40 >= 15);
  shm_df_free(r);
  shm_sweep_free(&sv);
  shm_sweep_free(&sk);
  shm_params_destroy(ps);
}

/* (b) The tables of somieski's laws against the textbook closed forms: the
 * sine arch up to its cut-off, 2 cMa alpha_g J1(pi A/alpha_g)/(pi A); the
 * saturation cFa [(2/pi)(asin r + r sqrt(1 - r^2))], r = delta/A beyond
 * delta, cFa below; with dry friction Md, the relay -4 Md/(pi A). */
static void test_tables_somieski(void) {
  shm_params *ps = nominal();
  shm_error err;
  CHECK_STATUS(shm_params_assign(ps, "Md=10", "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_OK);
  const double *p = ps->value;
  shm_df_options o = shm_df_options_default();
  o.table_samples = 61;
  shm_df_result *r = NULL;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_OK);
  if (!r)
    return;
  CHECK(r->n_laws == 3 && r->n_table == 61);
  CHECK_CLOSE(r->table_amp[60], 1.5 * 0.2, 1e-15, 0); /* 1.5 amp_fit of the alpha laws */
  CHECK(r->law_finite_at_zero[0] && r->law_finite_at_zero[1] && !r->law_finite_at_zero[2]);
  CHECK_STATUS(r->law_fit_error[2].status, SHM_EINVAL);
  const double cMa = p[SHM_SOM_CMA], ag = p[SHM_SOM_ALPHA_G], cFa = p[SHM_SOM_CFA],
               delta = p[SHM_SOM_DELTA], Md = p[SHM_SOM_MD];
  size_t n_arch = 0, n_sat = 0;
  for (size_t i = 0; i < r->n_table; i++) {
    const double A = r->table_amp[i];
    const double *N1 = &r->table_exact[0], *N2 = &r->table_exact[r->n_table],
                 *N3 = &r->table_exact[2 * r->n_table];
    if (A == 0) {
      CHECK_CLOSE(N1[i], cMa, 1e-14, 0);
      CHECK_CLOSE(N2[i], cFa, 1e-14, 0);
      CHECK(isnan(N3[i]) && isnan(r->table_fit[2 * r->n_table + i]));
      continue;
    }
    if (A <= ag) {
      CHECK_CLOSE(N1[i], 2 * cMa * ag * j1(M_PI * A / ag) / (M_PI * A), 1e-12, 1e-14);
      n_arch++;
    }
    const double rr = delta / A;
    const double sat = A <= delta ? cFa : cFa * (2 / M_PI) * (asin(rr) + rr * sqrt(1 - rr * rr));
    CHECK_CLOSE(N2[i], sat, 1e-12, 1e-14);
    n_sat += A > delta;
    CHECK_CLOSE(N3[i], -4 * Md / (M_PI * A), 1e-14, 0);
    /* The fit column is the fit polynomial, pinned at N(0). */
    CHECK_CLOSE(r->table_fit[i], r->law_fit[0].c[0] + r->law_fit[0].c[1] * A * A, 1e-13, 1e-15);
  }
  CHECK(n_arch > 5 && n_sat > 5);
  CHECK(r->law_fit[0].c[0] == cMa && r->law_fit[1].c[0] == cFa);
  shm_df_free(r);
  shm_params_destroy(ps);
}

/* A toy oscillator (as in test_df.c) whose laws give no closed form, so the
 * study's tables come from the numerical projection: a dead zone of slope
 * -0.5 and gap 0.3 on v, a saturation of slope 1 and limit 0.5 on x. */
enum { TOY_X, TOY_V };
static const shm_var_info toy_states[] = {{"x", "m", "position"}, {"v", "m/s", "velocity"}};
static const shm_param_info toy_params[] = {
    {"zeta", "zeta", "-", 1, 0.1, 0, HUGE_VAL, 0, "damping ratio"}};
static double toy_v(const double *x, const double *p, void *user) {
  (void)user;
  (void)p;
  return x[TOY_V];
}
static double toy_x(const double *x, const double *p, void *user) {
  (void)user;
  (void)p;
  return x[TOY_X];
}
static double toy_dz(double u, const double *p, void *user) {
  (void)user;
  (void)p;
  return fabs(u) <= 0.3 ? 0.0 : -0.5 * (u - copysign(0.3, u));
}
static double toy_sat(double u, const double *p, void *user) {
  (void)user;
  (void)p;
  return fmin(fmax(u, -0.5), 0.5);
}
static size_t toy_k1(const double *p, double *u, void *user) {
  (void)user;
  (void)p;
  u[0] = 0.3;
  return 1;
}
static size_t toy_k2(const double *p, double *u, void *user) {
  (void)user;
  (void)p;
  u[0] = 0.5;
  return 1;
}
static int toy_rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
                   void *user) {
  (void)t;
  (void)mode;
  dx[TOY_X] = x[TOY_V];
  dx[TOY_V] = -toy_sat(x[TOY_X], p, user) - 2 * p[0] * x[TOY_V] - toy_dz(x[TOY_V], p, user);
  return 0;
}
static int toy_quasi(double t, const double *x, double *dx, const double *p, const double *g,
                     void *user) {
  (void)user;
  (void)t;
  dx[TOY_X] = x[TOY_V];
  dx[TOY_V] = -g[1] * x[TOY_X] - 2 * p[0] * x[TOY_V] - g[0] * x[TOY_V];
  return 0;
}
static const shm_nonlinearity toy_nl[] = {
    {"f1", "v", "m/s", "negative damping beyond a gap", toy_v, toy_dz, toy_k1, NULL, 5.0, 1.0},
    {"f2", "x", "m", "saturating spring", toy_x, toy_sat, toy_k2, NULL, 5.0, 1.0}};
static const shm_model toy = {.name = "toy",
                              .description = "test oscillator",
                              .n_states = 2,
                              .states = toy_states,
                              .n_params = 1,
                              .params = toy_params,
                              .rhs = toy_rhs,
                              .n_nonlin = 2,
                              .nonlin = toy_nl,
                              .rhs_quasi = toy_quasi};

static void test_tables_toy(void) {
  shm_params *ps = shm_params_create(&toy, NULL);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  shm_df_options o = shm_df_options_default();
  o.table_samples = 41;
  o.table_a_max = 2.0;
  o.hb.n_scan = 500;
  shm_df_result *r = NULL;
  CHECK_STATUS(shm_df_run(ps, &o, &r, NULL), SHM_OK);
  if (!r)
    return;
  /* The cycle of test_df.c's toy (df_reference.py): A = 0.6099 of v. */
  CHECK(r->n_cycles[0] == 1);
  if (r->n_cycles[0] == 1)
    CHECK_CLOSE(r->cycles[0].amplitude, 0.609927382074632, 1e-9, 0);
  for (size_t i = 1; i < r->n_table; i++) {
    const double A = r->table_amp[i];
    CHECK_CLOSE(A, 2.0 * (double)i / 40, 1e-15, 0);
    const double g = 0.3 / A, l = 0.5 / A;
    const double dz = A <= 0.3 ? 0 : -0.5 * (1 - (2 / M_PI) * (asin(g) + g * sqrt(1 - g * g)));
    const double sat = A <= 0.5 ? 1 : (2 / M_PI) * (asin(l) + l * sqrt(1 - l * l));
    CHECK_CLOSE(r->table_exact[i], dz, 1e-12, 1e-14);
    CHECK_CLOSE(r->table_exact[r->n_table + i], sat, 1e-12, 1e-14);
  }
  shm_df_free(r);
  shm_params_destroy(ps);
}

/* (a) and (b): simulation against the harmonic balance. docs/df.md: for
 * k = -20..-40, V = 50..100 the exact describing functions lie above the
 * settled simulation by less than 0.65 %, the frequency within 0.02 %, both
 * starts reach the same cycle; where no cycle is predicted, the motion
 * decays. */
static void test_compare_sim(void) {
  shm_params *ps = nominal();
  shm_sweep sv, sk;
  parse("V=50:100:3", &sv);
  parse("k=-20,-40", &sk);
  shm_df_options o = shm_df_options_default();
  o.n_sweeps = 1;
  o.sweeps = &sv;
  o.family = &sk;
  o.compare_sim = 1;
  shm_df_result *r = NULL;
  CHECK_STATUS(shm_df_run(ps, &o, &r, NULL), SHM_OK);
  if (!r)
    return;
  CHECK(r->sim_section_state == SHM_SOM_PSI);
  CHECK(r->sim_amp_output == shm_model_output_index(M, "alpha"));
  size_t n_cycle = 0, n_decay = 0;
  for (size_t k = 0; k < r->n_points; k++) {
    const shm_settle_result *s0 = &r->sim[2 * k], *s1 = &r->sim[2 * k + 1];
    if (r->n_cycles[k] == 0) {
      CHECK(s0->outcome == SHM_SETTLE_DECAYED && s1->outcome == SHM_SETTLE_DECAYED);
      n_decay++;
      continue;
    }
    const shm_hb_cycle *cy = &r->cycles[r->first_cycle[k] + r->n_cycles[k] - 1];
    CHECK(s0->outcome == SHM_SETTLE_CYCLE && s1->outcome == SHM_SETTLE_CYCLE);
    CHECK(cy->amplitude > s0->alpha_amp);
    CHECK(cy->amplitude / s0->alpha_amp - 1 < 0.0065);
    CHECK_CLOSE(s1->alpha_amp, s0->alpha_amp, 1e-5, 0);
    CHECK_CLOSE(cy->omega, s0->omega, 2e-4, 0);
    n_cycle++;
  }
  CHECK(n_cycle == 5 && n_decay == 1); /* k = -40, V = 50: none */
  clicsv *t = clicsv_run("%s df --sweep V=50:100:3 --family k=-20,-40 --compare-sim", shimmy);
  check_against_csv(r, t);
  clicsv_free(t);
  shm_df_free(r);
  shm_sweep_free(&sv);
  shm_sweep_free(&sk);
  shm_params_destroy(ps);
}

/* (c) one thread against two, (d) progress and cancellation. */
typedef struct {
  size_t calls, last, total;
  int monotone;
  size_t cancel_at;
} progress_log;

static int on_progress(void *user, size_t done, size_t total) {
  progress_log *l = user;
  l->monotone &= done >= l->last;
  l->last = done;
  l->total = total;
  l->calls++;
  return l->cancel_at && done >= l->cancel_at;
}

static void test_threads_progress(void) {
  shm_params *ps = nominal();
  shm_sweep sv, sk;
  parse("V=10:100:10", &sv);
  parse("k=0,-30", &sk);
  shm_df_options o = shm_df_options_default();
  o.n_sweeps = 1;
  o.sweeps = &sv;
  o.family = &sk;
  o.hb.n_scan = 300;
  shm_df_result *r1 = NULL, *r2 = NULL;
  o.control.threads = 1;
  progress_log log = {0, 0, 0, 1, 0};
  o.control.progress = on_progress;
  o.control.user = &log;
  CHECK_STATUS(shm_df_run(ps, &o, &r1, NULL), SHM_OK);
  CHECK(log.monotone && log.last == 20 && log.total == 20 && log.calls >= 2);
  o.control.threads = 2;
  o.control.progress = NULL;
  CHECK_STATUS(shm_df_run(ps, &o, &r2, NULL), SHM_OK);
  if (r1 && r2) {
    CHECK(r1->n_cycles_total == r2->n_cycles_total && r1->n_cycles_total > 0);
    CHECK(memcmp(r1->n_cycles, r2->n_cycles, r1->n_points * sizeof *r1->n_cycles) == 0);
    CHECK(memcmp(r1->cycles, r2->cycles, r1->n_cycles_total * sizeof *r1->cycles) == 0);
  }
  shm_df_free(r1);
  shm_df_free(r2);
  /* Cancel after 3 points. */
  progress_log stop = {0, 0, 0, 1, 3};
  o.control.threads = 1;
  o.control.progress = on_progress;
  o.control.user = &stop;
  shm_df_result *rc = (shm_df_result *)&stop; /* must come back NULL */
  shm_error err;
  CHECK_STATUS(shm_df_run(ps, &o, &rc, &err), SHM_ECANCELED);
  CHECK(rc == NULL);
  CHECK_CONTAINS(err.msg, "cancelled");
  CHECK(stop.last < 20);
  shm_sweep_free(&sv);
  shm_sweep_free(&sk);
  shm_params_destroy(ps);
}

/* (e) Bad options: status and a message naming the option. */
static void test_bad_options(void) {
  shm_params *ps = nominal();
  shm_df_result *r = NULL;
  shm_error err;
  shm_df_options o = shm_df_options_default();
  o.hb.a_min = 0.3;
  o.hb.a_max = 0.1;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "amplitude range");
  CHECK(r == NULL);
  o = shm_df_options_default();
  o.hb.n_scan = 1;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "n_scan");
  o = shm_df_options_default();
  o.approx = SHM_DF_APPROX_POLY;
  o.fit.degree = 3;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "approx poly, Mz");
  CHECK_CONTAINS(err.msg, "must be even");
  o = shm_df_options_default();
  o.approx = 7;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "approx");
  o = shm_df_options_default();
  o.table_samples = 1;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "table_samples");
  shm_sweep a, b;
  parse("k=0:-10:3", &a);
  parse("k=1,2", &b);
  o = shm_df_options_default();
  o.n_sweeps = 1;
  o.sweeps = &a;
  o.family = &b;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "same parameter 'k'");
  o = shm_df_options_default();
  o.n_sweeps = 3;
  o.sweeps = &a;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "n_sweeps");
  o = shm_df_options_default();
  o.compare_sim = 1;
  o.sim_section_state = 7;
  CHECK_STATUS(shm_df_run(ps, &o, &r, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "sim_section_state");
  CHECK_STATUS(shm_df_run(ps, NULL, &r, &err), SHM_EINVAL);
  CHECK(r == NULL);
  shm_df_free(NULL);
  shm_sweep_free(&a);
  shm_sweep_free(&b);
  shm_params_destroy(ps);
  /* A model without static nonlinearities. */
  shm_model bare = toy;
  bare.n_nonlin = 0;
  shm_params *pb = shm_params_create(&bare, NULL);
  shm_params_finish(pb, NULL);
  CHECK_STATUS(shm_df_run(pb, &o, &r, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "no static nonlinearities");
  shm_params_destroy(pb);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s SHIMMY\n", argv[0]);
    return 2;
  }
  shimmy = argv[1];
  M = shm_model_find("somieski");
  test_exact_grid();
  test_poly_grid();
  test_tables_somieski();
  test_tables_toy();
  test_compare_sim();
  test_threads_progress();
  test_bad_options();
  return check_summary("test_study_df");
}
