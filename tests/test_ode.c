/* test_ode.c: every registered integration method through the same battery:
 * closed-form solutions at several tolerances, dense output between steps,
 * switching surfaces (a kink and a jump of the rhs) located and restarted,
 * user events, the methods against each other on the Somieski model, and
 * every error path. Prints both values on failure; exits nonzero if any
 * check fails. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shimmy/ode.h"
#include "shimmy/simulate.h"
#include "shimmy/somieski.h"

/* The integrator's last failure, for the messages of failed checks. */
static shm_error ode_err;

static int failures = 0, checks = 0;

#define CHECK(cond, ...)                                                                  \
  do {                                                                                    \
    checks++;                                                                             \
    if (!(cond)) {                                                                        \
      failures++;                                                                         \
      printf("FAIL %s:%d: ", __FILE__, __LINE__);                                         \
      printf(__VA_ARGS__);                                                                \
      printf("\n");                                                                       \
    }                                                                                     \
  } while (0)

/* |got - want| <= tol, printing both values and the method on failure. */
#define CHECK_NEAR(got, want, tol, what)                                                  \
  do {                                                                                    \
    const double g_ = (got), w_ = (want), t_ = (tol);                                     \
    CHECK(fabs(g_ - w_) <= t_, "%s [%s]: got %.17g, want %.17g, |diff| %.3g > %.3g", what, \
          mname, g_, w_, fabs(g_ - w_), t_);                                              \
  } while (0)

static const char *mname = "";

/* ---- test systems ---------------------------------------------------- */

static const double LAMBDA = 2.385, OMEGA = 1.7;

static int decay_rhs(double t, const double *x, double *dx, void *u) {
  (void)t;
  (void)u;
  dx[0] = -LAMBDA * x[0];
  return 0;
}

static int oscillator_rhs(double t, const double *x, double *dx, void *u) {
  const double w = u ? *(const double *)u : OMEGA;
  (void)t;
  dx[0] = w * x[1];
  dx[1] = -w * x[0];
  return 0;
}

/* Taylor coefficients (ode.h, shm_system.taylor) of the test systems, from
 * x' = f(x) order by order: for a linear f, c[k+1] = f(c[k]) / (k + 1). */
static int decay_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  (void)gc;
  (void)t;
  (void)u;
  c[0] = x[0];
  for (size_t k = 0; k < order; k++)
    c[k + 1] = -LAMBDA * c[k] / (double)(k + 1);
  return 0;
}

static int oscillator_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  (void)gc;
  const double w = u ? *(const double *)u : OMEGA;
  (void)t;
  c[0] = x[0];
  c[1] = x[1];
  for (size_t k = 0; k < order; k++) {
    c[2 * k + 2] = w * c[2 * k + 1] / (double)(k + 1);
    c[2 * k + 3] = -w * c[2 * k] / (double)(k + 1);
  }
  return 0;
}

static shm_ode *make(const shm_ode_method *m, const shm_system *sys, double rtol) {
  shm_ode_options opt;
  shm_ode_options_default(&opt);
  opt.rtol = rtol;
  opt.atol = rtol * 1e-2;
  return shm_ode_create(m, sys, &opt, NULL);
}

/* x' = -lambda x and the oscillator against exp / sin, cos at three tolerances. */
static void test_closed_forms(const shm_ode_method *m) {
  const double rtols[] = {1e-6, 1e-8, 1e-10}, times[] = {0.5, 1.0, 2.7, 6.3};
  for (size_t r = 0; r < 3; r++) {
    const double rtol = rtols[r];
    shm_system dec = {1, decay_rhs, NULL, 0, NULL, NULL, NULL, decay_taylor, 0};
    shm_system osc = {2, oscillator_rhs, NULL, 0, NULL, NULL, NULL, oscillator_taylor, 0};
    shm_ode *a = make(m, &dec, rtol), *b = make(m, &osc, rtol);
    const double xa0 = 1.3, xb0[2] = {0.0, 2.385};
    double x[2];
    CHECK(a && b, "create");
    if (!a || !b)
      return;
    CHECK(shm_ode_init(a, 0.0, &xa0, HUGE_VAL, &ode_err) == SHM_OK, "init decay");
    CHECK(shm_ode_init(b, 0.0, xb0, HUGE_VAL, &ode_err) == SHM_OK, "init oscillator");
    for (size_t i = 0; i < 4; i++) {
      const double t = times[i];
      CHECK(shm_ode_advance(a, t, x, NULL, &ode_err) == SHM_OK, "advance decay: %s", ode_err.msg);
      CHECK_NEAR(x[0], xa0 * exp(-LAMBDA * t), 300 * rtol * xa0, "decay");
      CHECK(shm_ode_advance(b, t, x, NULL, &ode_err) == SHM_OK, "advance osc: %s", ode_err.msg);
      CHECK_NEAR(x[0], 2.385 * sin(OMEGA * t), 300 * rtol * 2.385, "oscillator x");
      CHECK_NEAR(x[1], 2.385 * cos(OMEGA * t), 300 * rtol * 2.385, "oscillator v");
      CHECK_NEAR(shm_ode_time(b), t, 0.0, "current time");
    }
    shm_ode_stats st;
    shm_ode_get_stats(b, &st);
    CHECK(st.steps > 0 && st.rhs_evals >= st.steps, "stats: steps %ld, rhs %ld", st.steps,
          st.rhs_evals);
    shm_ode_destroy(a);
    shm_ode_destroy(b);
  }
}

/* The first step after every shm_ode_init is h_init: with one step
 * allowed, t0 + 0.9 h_init is reached and t0 + 2.5 h_init is not (the
 * natural first step here is far longer), after each of several inits. */
static void test_first_step(const shm_ode_method *m) {
  shm_system dec = {1, decay_rhs, NULL, 0, NULL, NULL, NULL, decay_taylor, 0};
  shm_ode_options opt;
  shm_ode_options_default(&opt);
  opt.rtol = 1e-4; /* loose enough that every method accepts a first step of h_init */
  opt.atol = 1e-6;
  opt.h_init = 1e-4;
  opt.max_steps = 1;
  shm_ode *o = shm_ode_create(m, &dec, &opt, NULL);
  CHECK(o != NULL, "create");
  if (!o)
    return;
  const double x0 = 1.0, t0s[3] = {0.0, 5.0, 0.0};
  double x[1];
  for (int i = 0; i < 3; i++) {
    const double t0 = t0s[i];
    CHECK(shm_ode_init(o, t0, &x0, HUGE_VAL, &ode_err) == SHM_OK, "init %d", i);
    shm_status st = shm_ode_advance(o, t0 + 0.9e-4, x, NULL, &ode_err);
    CHECK(st == SHM_OK, "init %d: t0 + 0.9 h_init in one step: status %d (%s)", i, (int)st,
          ode_err.msg);
    CHECK(shm_ode_init(o, t0, &x0, HUGE_VAL, &ode_err) == SHM_OK, "init %d again", i);
    st = shm_ode_advance(o, t0 + 2.5e-4, x, NULL, &ode_err);
    CHECK(st == SHM_EMAXSTEPS, "init %d: t0 + 2.5 h_init not in one step: status %d", i, (int)st);
  }
  shm_ode_destroy(o);
}

/* Output between steps: 2001 samples on [0, 10] from dense output, far
 * more samples than steps, each matching the closed form. */
static void test_dense_output(const shm_ode_method *m) {
  shm_system osc = {2, oscillator_rhs, NULL, 0, NULL, NULL, NULL, oscillator_taylor, 0};
  const double rtol = 1e-10, x0[2] = {0.0, 1.0};
  shm_ode *o = make(m, &osc, rtol);
  double x[2], worst = 0;
  shm_ode_init(o, 0.0, x0, 10.0, &ode_err);
  for (int i = 0; i <= 2000; i++) {
    const double t = 10.0 * i / 2000;
    if (shm_ode_advance(o, t, x, NULL, &ode_err) != SHM_OK)
      break;
    worst = fmax(worst, fmax(fabs(x[0] - sin(OMEGA * t)), fabs(x[1] - cos(OMEGA * t))));
  }
  shm_ode_stats st;
  shm_ode_get_stats(o, &st);
  CHECK_NEAR(worst, 0.0, 300 * rtol, "dense output: worst error over 2001 samples");
  CHECK(st.steps < 2000, "[%s] dense output: %ld steps for 2001 samples", mname, st.steps);
  shm_ode_destroy(o);
}

/* The closed forms of the test systems from x(0) = (0, 1) (oscillator) and
 * x(0) = 1 (decay), and the error of x against them. */
static double oscillator_error(double t, const double *x) {
  return hypot(x[0] - sin(OMEGA * t), x[1] - cos(OMEGA * t));
}
static double decay_error(double t, const double *x) { return fabs(x[0] - exp(-LAMBDA * t)); }

/* Fixed steps (h_init = h_max = T/N, tolerances so loose that no step is
 * rejected) on the oscillator, or (decay) on x' = -lambda x: the global
 * error at T falls as h^order, and the worst dense-output error over 7
 * points inside each step as h^dense_order (that of the interpolant's local
 * error, or the global one if smaller). N = n0, 2 n0, ... (levels of them,
 * at most 4, all above round-off). series_order: the taylor method's order
 * (others ignore it). */
static void test_order_on(const char *name, int decay, int series_order, int n0, int levels,
                          double order, double dense_order) {
  const shm_ode_method *m = shm_ode_method_find(name);
  shm_system osc = {2, oscillator_rhs, NULL, 0, NULL, NULL, NULL, oscillator_taylor, 0};
  shm_system dec = {1, decay_rhs, NULL, 0, NULL, NULL, NULL, decay_taylor, 0};
  double (*error)(double, const double *) = decay ? decay_error : oscillator_error;
  const double T = 2.0, x0[2] = {decay ? 1.0 : 0.0, 1.0};
  double err[4], derr[4];
  mname = name;
  for (int k = 0; k < levels; k++) {
    const int n = n0 << k;
    shm_ode_options opt;
    shm_ode_options_default(&opt);
    opt.rtol = opt.atol = 1e3;
    opt.h_init = opt.h_max = T / n;
    opt.order = series_order;
    shm_ode *o = shm_ode_create(m, decay ? &dec : &osc, &opt, NULL);
    double x[2];
    derr[k] = 0;
    shm_ode_init(o, 0.0, x0, T, &ode_err);
    for (int s = 0; s < 8 * n; s++) { /* 7 points inside each step, then its end */
      const double t = T * (s + 1) / (8.0 * n);
      shm_ode_advance(o, t, x, NULL, &ode_err);
      if ((s + 1) % 8 != 0)
        derr[k] = fmax(derr[k], error(t, x));
    }
    shm_ode_stats st;
    shm_ode_get_stats(o, &st);
    CHECK(st.steps == n && st.rejected == 0, "[%s] fixed steps: %ld steps, %ld rejected", name,
          st.steps, st.rejected);
    err[k] = error(T, x);
    shm_ode_destroy(o);
  }
  for (int k = 0; k + 1 < levels; k++) {
    CHECK_NEAR(log2(err[k] / err[k + 1]), order, 0.3,
               decay ? "observed order (decay)" : "observed order");
    CHECK(log2(derr[k] / derr[k + 1]) > dense_order - 0.3,
          "[%s%s] observed dense-output order %.3g, want >= %.3g (errors %.3g, %.3g)", name,
          decay ? ", decay" : "", log2(derr[k] / derr[k + 1]), dense_order - 0.3, derr[k],
          derr[k + 1]);
  }
}

static void test_order(const char *name, int series_order, int n0, int levels, double order,
                       double dense_order) {
  test_order_on(name, 0, series_order, n0, levels, order, dense_order);
}

/* ---- switching surfaces ---------------------------------------------- */

/* x' = 1 below x = 1; above it x' = x (kink) or x' = 2.385 (jump). From
 * x0 = 0.3 the surface is reached at t* = 0.7 exactly. */
typedef struct {
  int jump;
  long n_switch;
  double t_switch, x_switch;
} kink_ctx;

static int kink_rhs(double t, const double *x, double *dx, void *u) {
  const kink_ctx *c = u;
  (void)t;
  dx[0] = x[0] < 1.0 ? 1.0 : (c->jump ? 2.385 : x[0]);
  return 0;
}

/* The law at x continued: x + s below the surface, x e^s or x + 2.385 s above. */
static int kink_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  const kink_ctx *kc = u;
  (void)t;
  c[0] = x[0];
  for (size_t k = 0; k < order; k++)
    c[k + 1] = x[0] >= 1.0 && !kc->jump ? c[k] / (double)(k + 1)
               : k > 0                  ? 0.0
               : x[0] < 1.0             ? 1.0
                                        : 2.385;
  for (size_t k = 0; gc && k <= order; k++) /* g = x - 1 along the series */
    gc[k] = c[k] - (k == 0 ? 1.0 : 0.0);
  return 0;
}

static void kink_g(double t, const double *x, double *g, void *u) {
  (void)t;
  (void)u;
  g[0] = x[0] - 1.0;
}

static int kink_on_switch(double t, double *x, size_t which, void *u) {
  kink_ctx *c = u;
  (void)which;
  c->n_switch++;
  c->t_switch = t;
  c->x_switch = x[0];
  return 0;
}

/* The jump with the switching function's series (taylor finds the crossing
 * on it: taylor_switching = jump), the kink without (on samples of the state). */
static void test_switch(const shm_ode_method *m, int jump) {
  kink_ctx c = {jump, 0, 0, 0};
  shm_system sys = {1, kink_rhs, NULL, 1, kink_g, kink_on_switch, &c, kink_taylor, jump};
  const double rtol = 1e-9, x0 = 0.3, ts = 0.7;
  shm_ode *o = make(m, &sys, rtol);
  double x;
  shm_ode_init(o, 0.0, &x0, HUGE_VAL, &ode_err);
  for (int i = 1; i <= 22; i++) {
    const double t = 0.1 * i;
    if (shm_ode_advance(o, t, &x, NULL, &ode_err) != SHM_OK) {
      CHECK(0, "[%s] advance: %s", mname, ode_err.msg);
      break;
    }
    const double want = t < ts ? x0 + t : (jump ? 1 + 2.385 * (t - ts) : exp(t - ts));
    CHECK_NEAR(x, want, 300 * rtol * fabs(want), jump ? "after the jump" : "after the kink");
  }
  shm_ode_stats st;
  shm_ode_get_stats(o, &st);
  CHECK(c.n_switch == 1 && st.switches == 1, "[%s] switches: hook %ld, stats %ld", mname,
        c.n_switch, st.switches);
  CHECK_NEAR(c.t_switch, ts, 1e-11, "switch time");
  CHECK(c.x_switch >= 1.0 && c.x_switch - 1.0 <= 1e-11, "[%s] state at the switch %.17g",
        mname, c.x_switch);
  shm_ode_destroy(o);
}

/* ---- user events ------------------------------------------------------ */

/* g0 = sin t (both directions), g1 = cos t (rising only). */
static void osc_events(double t, const double *x, double *g, void *u) {
  (void)t;
  (void)u;
  g[0] = x[0];
  g[1] = x[1];
}

static void test_events(const shm_ode_method *m) {
  double w = 1.0;
  shm_system osc = {2, oscillator_rhs, NULL, 0, NULL, NULL, &w, oscillator_taylor, 0};
  const double x0[2] = {0.0, 1.0};
  const int dir[2] = {0, +1};
  /* expected: pi (falling), 3pi/2 (cos rising), 2pi (rising), 3pi (falling) */
  const double want_t[4] = {M_PI, 1.5 * M_PI, 2 * M_PI, 3 * M_PI};
  const size_t want_k[4] = {0, 1, 0, 0};
  const int want_d[4] = {-1, +1, +1, -1};
  shm_ode *o = make(m, &osc, 1e-12);
  double x[2];
  int n = 0;
  shm_ode_set_events(o, 2, osc_events, dir, NULL, &ode_err);
  shm_ode_init(o, 0.0, x0, HUGE_VAL, &ode_err);
  for (;;) {
    shm_ode_event ev;
    const shm_status st = shm_ode_advance(o, 10.0, x, &ev, &ode_err);
    if (st == SHM_OK)
      break;
    CHECK(st == SHM_EEVENT && n < 4, "[%s] advance: status %d, %d events: %s", mname, st, n,
          ode_err.msg);
    if (st != SHM_EEVENT || n >= 4)
      break;
    CHECK_NEAR(ev.t, want_t[n], 1e-10, "event time");
    CHECK(ev.which == want_k[n] && ev.direction == want_d[n],
          "[%s] event %d: which %zu dir %d, want %zu %d", mname, n, ev.which, ev.direction,
          want_k[n], want_d[n]);
    CHECK_NEAR(x[ev.which], 0.0, 1e-10, "state at the event");
    CHECK_NEAR(shm_ode_time(o), ev.t, 0.0, "time at the event");
    n++;
  }
  CHECK(n == 4, "[%s] %d events, want 4", mname, n);
  CHECK_NEAR(x[0], sin(10.0), 1e-9, "state after the events");
  shm_ode_stats st;
  shm_ode_get_stats(o, &st);
  CHECK(st.events == 4, "[%s] stats.events %ld", mname, st.events);
  shm_ode_destroy(o);
}

/* ---- the Somieski model ----------------------------------------------- */

static void somieski_params(double *p) {
  const shm_model *m = &shm_model_somieski;
  unsigned char given[SHM_SOM_NPARAMS] = {0};
  for (size_t i = 0; i < m->n_params; i++)
    p[i] = m->params[i].def * m->params[i].to_si;
  m->derive(p, given, m->user);
}

typedef struct {
  double x[SHM_SOM_NSTATES];
  double scale[SHM_SOM_NSTATES];
  long n;
} final_ctx;

static int keep_final(double t, const double *x, const double *y, void *u) {
  final_ctx *f = u;
  (void)t;
  (void)y;
  for (int i = 0; i < SHM_SOM_NSTATES; i++) {
    f->x[i] = x[i];
    f->scale[i] = fmax(f->scale[i], fabs(x[i]));
  }
  f->n++;
  return 0;
}

/* Each method against dopri5, V = 50, k = -10, psi0 = 0.01, 1 s, rtol 1e-10. */
static void test_somieski_agreement(void) {
  double p[SHM_SOM_NPARAMS];
  const double x0[3] = {0.01, 0, 0};
  shm_ode_options opt;
  final_ctx ref = {{0}, {0}, 0};
  somieski_params(p);
  shm_ode_options_default(&opt);
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  shm_error err;
  shm_status st = shm_simulate(&shm_model_somieski, p, shm_ode_method_find("dopri5"), &opt, x0,
                               1.0, 1e-3, keep_final, &ref, NULL, &err);
  CHECK(st == SHM_OK && ref.n == 1001, "dopri5 simulate: %s, %ld samples", err.msg, ref.n);
  for (size_t i = 1; i < shm_ode_method_count(); i++) {
    final_ctx f = {{0}, {0}, 0};
    shm_ode_stats stats;
    mname = shm_ode_method_name(shm_ode_method_at(i));
    st = shm_simulate(&shm_model_somieski, p, shm_ode_method_at(i), &opt, x0, 1.0, 1e-3,
                      keep_final, &f, &stats, &err);
    CHECK(st == SHM_OK, "[%s] simulate: %s", mname, err.msg);
    for (int k = 0; k < SHM_SOM_NSTATES; k++)
      CHECK_NEAR(f.x[k], ref.x[k], 1e-6 * ref.scale[k], "Somieski final state vs dopri5");
  }
}

/* Saturated limit cycle: at every restart |alpha| equals delta or alpha_g
 * to 1e-9 (checked in a wrapper of the model's on_switch hook). */
typedef struct {
  shm_system inner;
  const double *p;
  long n;
  double worst;
} sw_probe;

static int probe_rhs(double t, const double *x, double *dx, void *u) {
  sw_probe *s = u;
  return s->inner.rhs(t, x, dx, s->inner.user);
}

static int probe_jac(double t, const double *x, double *J, void *u) {
  sw_probe *s = u;
  return s->inner.jacobian(t, x, J, s->inner.user);
}

static int probe_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  (void)gc;
  sw_probe *s = u;
  return s->inner.taylor(t, x, order, c, gc, s->inner.user);
}

static void probe_g(double t, const double *x, double *g, void *u) {
  sw_probe *s = u;
  s->inner.switching(t, x, g, s->inner.user);
}

static int probe_switch(double t, double *x, size_t which, void *u) {
  sw_probe *s = u;
  const double limit = which < 2 ? s->p[SHM_SOM_DELTA] : s->p[SHM_SOM_ALPHA_G];
  const double alpha = atan(x[SHM_SOM_Y1] / s->p[SHM_SOM_SIGMA]);
  s->n++;
  s->worst = fmax(s->worst, fabs(fabs(alpha) - limit));
  return s->inner.on_switch(t, x, which, s->inner.user);
}

static void test_somieski_switches(const shm_ode_method *m) {
  double p[SHM_SOM_NPARAMS], x[3] = {0.01, 0, 0};
  shm_model_ctx ctx = {&shm_model_somieski, p, 0, 0};
  sw_probe probe = {{0}, p, 0, 0};
  somieski_params(p);
  shm_model_system(&ctx, &probe.inner);
  shm_system sys = probe.inner;
  sys.rhs = probe_rhs;
  sys.jacobian = probe_jac;
  sys.switching = probe_g;
  sys.on_switch = probe_switch;
  sys.taylor = probe_taylor;
  sys.user = &probe;
  shm_ode *o = make(m, &sys, 1e-8);
  shm_ode_init(o, 0.0, x, 4.0, &ode_err);
  const shm_status st = shm_ode_advance(o, 4.0, x, NULL, &ode_err);
  CHECK(st == SHM_OK, "[%s] Somieski 4 s: %s", mname, ode_err.msg);
  shm_ode_stats stats;
  shm_ode_get_stats(o, &stats);
  CHECK(stats.switches > 100 && stats.switches == probe.n,
        "[%s] switches: stats %ld, hook %ld (want > 100)", mname, stats.switches, probe.n);
  CHECK_NEAR(probe.worst, 0.0, 1e-9, "| |alpha| - limit | at the restarts");
  shm_ode_destroy(o);
}

/* Separate integrators in separate OpenMP threads: each of 4 parallel runs
 * of every method reproduces the serial result bit for bit. */
static void test_threads(void) {
  double p[SHM_SOM_NPARAMS], want[8][3], got[8][3];
  const double x0[3] = {0.01, 0, 0};
  const size_t nm = shm_ode_method_count();
  int bad = 0;
  somieski_params(p);
  for (size_t i = 0; i < nm && i < 8; i++) {
    final_ctx f = {{0}, {0}, 0};
    shm_simulate(&shm_model_somieski, p, shm_ode_method_at(i), NULL, x0, 0.3, 1e-2, keep_final,
                 &f, NULL, NULL);
    memcpy(want[i], f.x, sizeof want[i]);
  }
#pragma omp parallel for num_threads(4) reduction(+ : bad)
  for (int r = 0; r < 4 * (int)nm; r++) {
    const size_t i = (size_t)r % nm;
    final_ctx f = {{0}, {0}, 0};
    if (i >= 8 || shm_simulate(&shm_model_somieski, p, shm_ode_method_at(i), NULL, x0, 0.3,
                               1e-2, keep_final, &f, NULL, NULL) != SHM_OK)
      bad++;
    else if (memcmp(f.x, want[i], sizeof f.x) != 0)
      bad++;
    if (i < 8 && r < (int)nm)
      memcpy(got[i], f.x, sizeof got[i]);
  }
  mname = "threads";
  CHECK(bad == 0, "%d of %zu parallel runs differ from the serial ones (psi %.17g vs %.17g)",
        bad, 4 * nm, got[0][0], want[0][0]);
}

/* ---- error paths ------------------------------------------------------ */

static int nan_rhs(double t, const double *x, double *dx, void *u) {
  (void)u;
  dx[0] = t > 0.5 ? NAN : -x[0];
  return 0;
}

/* The series of x' = -x (or NaN after t = 0.5, like nan_rhs). */
static int nan_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  (void)gc;
  (void)u;
  c[0] = x[0];
  for (size_t k = 0; k < order; k++)
    c[k + 1] = t > 0.5 ? NAN : -c[k] / (double)(k + 1);
  return 0;
}

static int fatal_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  (void)gc;
  decay_taylor(t, x, order, c, NULL, u);
  return t > 0.5 ? -1 : 0;
}

static int fatal_rhs(double t, const double *x, double *dx, void *u) {
  (void)u;
  dx[0] = -x[0];
  return t > 0.5 ? -1 : 0;
}

/* Recoverable failures: every 50th call (after the first ten) returns +1. */
static int flaky_rhs(double t, const double *x, double *dx, void *u) {
  long *calls = u;
  (void)t;
  dx[0] = -LAMBDA * x[0];
  return ++*calls > 10 && *calls % 50 == 0 ? 1 : 0;
}

/* Every 5th series (after the first two) fails recoverably. */
static int flaky_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  (void)gc;
  long *calls = u;
  decay_taylor(t, x, order, c, NULL, NULL);
  return ++*calls > 2 && *calls % 5 == 0 ? 1 : 0;
}

/* Defined only up to t = 1: the integrator must not step past t_stop. */
static int bounded_rhs(double t, const double *x, double *dx, void *u) {
  (void)u;
  dx[0] = -LAMBDA * x[0];
  return t > 1.0 ? -7 : 0;
}

static int bounded_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  (void)gc;
  decay_taylor(t, x, order, c, NULL, u);
  return t > 1.0 ? -7 : 0;
}

static void test_errors(const shm_ode_method *m) {
  const double x0 = 1.0;
  double x;
  shm_ode_options opt;
  shm_ode_options_default(&opt);
  opt.max_steps = 5;
  shm_system dec = {1, decay_rhs, NULL, 0, NULL, NULL, NULL, decay_taylor, 0};
  shm_ode *o = shm_ode_create(m, &dec, &opt, NULL);
  shm_ode_init(o, 0.0, &x0, HUGE_VAL, &ode_err);
  shm_status st = shm_ode_advance(o, 100.0, &x, NULL, &ode_err);
  CHECK(st == SHM_EMAXSTEPS && ode_err.status == st && strstr(ode_err.msg, "t = "),
        "[%s] max_steps: status %d, message '%s'", mname, st, ode_err.msg);
  /* Every call's failure reaches the caller's report, with its reason. */
  shm_error e = {SHM_OK, ""};
  CHECK(shm_ode_advance(o, -1.0, &x, NULL, &e) == SHM_EINVAL && e.status == SHM_EINVAL &&
            strstr(e.msg, "output time"),
        "[%s] t_out before now: status %d, message '%s'", mname, e.status, e.msg);
  const double x_nan = NAN;
  CHECK(shm_ode_init(o, 0.0, &x_nan, HUGE_VAL, &e) == SHM_ENONFINITE &&
            e.status == SHM_ENONFINITE && strstr(e.msg, "non-finite initial state"),
        "[%s] NaN start: status %d, message '%s'", mname, e.status, e.msg);
  CHECK(shm_ode_advance(o, 1.0, &x, NULL, &e) == SHM_EINVAL && strstr(e.msg, "not initialised"),
        "[%s] advance before init: message '%s'", mname, e.msg);
  CHECK(shm_ode_set_events(o, 1, NULL, NULL, NULL, &e) == SHM_EINVAL &&
            strstr(e.msg, "without an event function"),
        "[%s] events without a function: message '%s'", mname, e.msg);
  CHECK(shm_ode_advance(NULL, 1.0, &x, NULL, &e) == SHM_EINVAL && strstr(e.msg, "no integrator"),
        "[%s] NULL integrator: message '%s'", mname, e.msg);
  shm_ode_destroy(o);

  shm_system nan_sys = {1, nan_rhs, NULL, 0, NULL, NULL, NULL, nan_taylor, 0};
  o = make(m, &nan_sys, 1e-8);
  shm_ode_init(o, 0.0, &x0, HUGE_VAL, &ode_err);
  st = shm_ode_advance(o, 2.0, &x, NULL, &ode_err);
  CHECK(st == SHM_ENONFINITE && strstr(ode_err.msg, "t = "),
        "[%s] NaN rhs: status %d (%s), message '%s'", mname, st, shm_strerror(st),
        ode_err.msg);
  shm_ode_destroy(o);

  shm_system fatal = {1, fatal_rhs, NULL, 0, NULL, NULL, NULL, fatal_taylor, 0};
  o = make(m, &fatal, 1e-8);
  shm_ode_init(o, 0.0, &x0, HUGE_VAL, &ode_err);
  st = shm_ode_advance(o, 2.0, &x, NULL, &ode_err);
  CHECK(st == SHM_ERHS && strstr(ode_err.msg, "t = "),
        "[%s] rhs -1: status %d (%s), message '%s'", mname, st, shm_strerror(st),
        ode_err.msg);
  shm_ode_destroy(o);

  long calls = 0;
  shm_system flaky = {1, flaky_rhs, NULL, 0, NULL, NULL, &calls, flaky_taylor, 0};
  o = make(m, &flaky, 1e-8);
  shm_ode_init(o, 0.0, &x0, HUGE_VAL, &ode_err);
  st = shm_ode_advance(o, 2.0, &x, NULL, &ode_err);
  CHECK(st == SHM_OK, "[%s] recoverable rhs failures: %s", mname, ode_err.msg);
  CHECK_NEAR(x, exp(-2 * LAMBDA), 300 * 1e-8, "after recoverable failures");
  shm_ode_destroy(o);

  shm_system bounded = {1, bounded_rhs, NULL, 0, NULL, NULL, NULL, bounded_taylor, 0};
  o = make(m, &bounded, 1e-8);
  shm_ode_init(o, 0.0, &x0, 1.0, &ode_err);
  st = shm_ode_advance(o, 0.37, &x, NULL, &ode_err);
  if (st == SHM_OK)
    st = shm_ode_advance(o, 1.0, &x, NULL, &ode_err);
  CHECK(st == SHM_OK, "[%s] t_stop respected: %s", mname, ode_err.msg);
  CHECK_NEAR(x, exp(-LAMBDA), 300 * 1e-8, "at t_stop");
  CHECK(shm_ode_advance(o, 1.5, &x, NULL, &ode_err) == SHM_EINVAL, "[%s] t_out past t_stop accepted",
        mname);
  shm_ode_destroy(o);
}

/* A surface the solution crosses and crosses back within one long step:
 * sin t = 0.999 around t = pi/2 and 5 pi/2 (each excursion 0.089 s of a
 * step of ~1 s at rtol 1e-6), found on the switching function's series. */
static int graze_taylor(double t, const double *x, size_t order, double *c, double *gc,
                        void *u) {
  const double w = 1.0;
  oscillator_taylor(t, x, order, c, NULL, (void *)&w);
  for (size_t k = 0; gc && k <= order; k++)
    gc[k] = c[2 * k] - (k == 0 ? 0.999 : 0.0);
  (void)u;
  return 0;
}

static void graze_g(double t, const double *x, double *g, void *u) {
  (void)t;
  (void)u;
  g[0] = x[0] - 0.999;
}

static int graze_rhs(double t, const double *x, double *dx, void *u) {
  const double w = 1.0;
  (void)u;
  return oscillator_rhs(t, x, dx, (void *)&w);
}

static int graze_switch(double t, double *x, size_t which, void *u) {
  double *times = u;
  (void)x;
  (void)which;
  const int i = (int)times[0]++;
  if (i < 4)
    times[1 + i] = t;
  return 0;
}

static void test_taylor_grazing(void) {
  double times[5] = {0};
  shm_system sys = {2, graze_rhs, NULL, 1, graze_g, graze_switch, times, graze_taylor, 1};
  const double x0[2] = {0.0, 1.0}, d = acos(0.999);
  const double want[4] = {M_PI / 2 - d, M_PI / 2 + d, 2.5 * M_PI - d, 2.5 * M_PI + d};
  mname = "taylor";
  shm_ode *o = make(shm_ode_method_find("taylor"), &sys, 1e-6);
  double x[2];
  shm_ode_init(o, 0.0, x0, HUGE_VAL, &ode_err);
  CHECK(shm_ode_advance(o, 10.0, x, NULL, &ode_err) == SHM_OK, "grazing: %s", ode_err.msg);
  shm_ode_stats st;
  shm_ode_get_stats(o, &st);
  CHECK(times[0] == 4, "grazing: %g crossings of sin t = 0.999 in [0, 10], want 4", times[0]);
  for (int i = 0; i < 4 && i < (int)times[0]; i++)
    CHECK_NEAR(times[1 + i], want[i], 1e-6, "grazing crossing time"); /* x error 1e-9, x' 0.045 */
  CHECK(st.steps < 40, "[taylor] grazing: %ld steps (the excursions lie inside long steps)",
        st.steps);
  shm_ode_destroy(o);
}

/* The taylor method on a system without Taylor coefficients: refused at
 * create, not at the first step. */
static void test_taylor_needs_series(void) {
  shm_system dec = {1, decay_rhs, NULL, 0, NULL, NULL, NULL, NULL, 0};
  mname = "taylor";
  shm_error err;
  shm_ode *o = shm_ode_create(shm_ode_method_find("taylor"), &dec, NULL, &err);
  CHECK(o == NULL, "taylor created for a system without Taylor coefficients");
  CHECK(err.status == SHM_EINVAL && strstr(err.msg, "taylor") && strstr(err.msg, "Taylor"),
        "taylor without series: status %d, message '%s'", err.status, err.msg);
  shm_ode_destroy(o);

  /* The other reasons a creation fails, each with its message. */
  shm_system no_rhs = {1, NULL, NULL, 0, NULL, NULL, NULL, NULL, 0};
  o = shm_ode_create(NULL, &no_rhs, NULL, &err);
  CHECK(o == NULL && err.status == SHM_EINVAL && strstr(err.msg, "right-hand side"),
        "no rhs: status %d, message '%s'", err.status, err.msg);
  shm_system no_switching = {1, decay_rhs, NULL, 2, NULL, NULL, NULL, NULL, 0};
  o = shm_ode_create(NULL, &no_switching, NULL, &err);
  CHECK(o == NULL && err.status == SHM_EINVAL && strstr(err.msg, "2 switching surfaces"),
        "switching surfaces without a function: status %d, message '%s'", err.status, err.msg);
  CHECK(shm_ode_create(NULL, NULL, NULL, NULL) == NULL, "NULL system without an error report");
}

int main(void) {
  CHECK(shm_ode_method_count() >= 4, "method count %zu", shm_ode_method_count());
  CHECK(shm_ode_method_find("nope") == NULL, "unknown method found");
  CHECK(shm_ode_method_default() == shm_ode_method_find("dopri5"), "default is not dopri5");
  for (size_t i = 0; i < shm_ode_method_count(); i++) {
    const shm_ode_method *m = shm_ode_method_at(i);
    mname = shm_ode_method_name(m);
    CHECK(shm_ode_method_find(mname) == m && shm_ode_method_description(m),
          "[%s] lookup by name", mname);
    test_closed_forms(m);
    test_first_step(m);
    test_dense_output(m);
    test_switch(m, 0);
    test_switch(m, 1);
    test_events(m);
    test_somieski_switches(m);
    test_errors(m);
  }
  test_order("dopri5", 0, 10, 4, 5.0, 5.0);
  test_order("dop853", 0, 5, 3, 8.0, 8.0); /* 20 steps: 4e-13, near round-off */
  test_order("taylor", 4, 10, 4, 4.0, 4.0); /* series of order 4: local error h^5 */
  test_order("taylor", 7, 5, 3, 7.0, 7.0);
  test_order_on("dopri5", 1, 0, 20, 3, 5.0, 5.0); /* x' = -lambda x against exp */
  test_order_on("dop853", 1, 0, 10, 2, 8.0, 8.0); /* 20 steps: 1e-11, near round-off next */
  test_taylor_needs_series();
  test_taylor_grazing();
  test_somieski_agreement();
  test_threads();
  printf("%d checks, %d failures\n", checks, failures);
  return failures ? 1 : 0;
}
