/* test_orbit.c: periodic orbits by shooting, monodromy and Floquet
 * multipliers, against closed forms (Hopf normal form), a published period
 * (van der Pol), finite differences of the flow, and a settled long
 * simulation of the somieski gear. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "shimmy/shimmy.h"
#include "shimmy/orbit.h"

/* The integrator's last failure, for the messages of failed checks. */
static shm_error ode_err;

/* ---- test-hopf: r' = mu r - r^3, theta' = omega + b r^2, z' = -c z -------- */
enum { HN_MU, HN_OMEGA, HN_B, HN_C };
static const shm_var_info hn_states[] = {{"x", "-", ""}, {"y", "-", ""}, {"z", "-", ""}};
static const shm_var_info hn_outputs[] = {{"r2", "-", "x^2 + y^2"}};
static const shm_param_info hn_params[] = {
    {"mu", "mu", "-", 1, 0.7385, -HUGE_VAL, HUGE_VAL, 0, ""},
    {"omega", "omega", "rad/s", 1, 2.385, -HUGE_VAL, HUGE_VAL, 0, ""},
    {"b", "b", "-", 1, 0.5, -HUGE_VAL, HUGE_VAL, 0, ""},
    {"c", "c", "1/s", 1, 1.3, -HUGE_VAL, HUGE_VAL, 0, ""},
};
static int hn_rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
                  void *user) {
  (void)user;
  (void)t;
  (void)mode;
  const double r2 = x[0] * x[0] + x[1] * x[1];
  const double g = p[HN_MU] - r2, w = p[HN_OMEGA] + p[HN_B] * r2;
  dx[0] = g * x[0] - w * x[1];
  dx[1] = g * x[1] + w * x[0];
  dx[2] = -p[HN_C] * x[2];
  return 0;
}
static void hn_output(double t, const double *x, const double *p, unsigned mode, double *y,
                      void *user) {
  (void)user;
  (void)t;
  (void)p;
  (void)mode;
  y[0] = x[0] * x[0] + x[1] * x[1];
}
static const shm_model test_hopf = {
    .name = "test-hopf", .description = "Hopf normal form with a decoupled stable state",
    .n_states = 3, .states = hn_states, .n_params = 4, .params = hn_params,
    .n_outputs = 1, .outputs = hn_outputs, .rhs = hn_rhs, .output = hn_output};

/* ---- test-vdp: x'' - mu (1 - x^2) x' + x = 0 ----------------------------- */
static const shm_var_info vdp_states[] = {{"x", "-", ""}, {"v", "-", ""}};
static const shm_param_info vdp_params[] = {{"mu", "mu", "-", 1, 1, -HUGE_VAL, HUGE_VAL, 0, ""}};
static int vdp_rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
                   void *user) {
  (void)user;
  (void)t;
  (void)mode;
  dx[0] = x[1];
  dx[1] = p[0] * (1 - x[0] * x[0]) * x[1] - x[0];
  return 0;
}
static int vdp_jac(double t, const double *x, double *J, const double *p, unsigned mode,
                   void *user) {
  (void)user;
  (void)t;
  (void)mode;
  J[0] = 0;
  J[1] = 1;
  J[2] = -2 * p[0] * x[0] * x[1] - 1;
  J[3] = p[0] * (1 - x[0] * x[0]);
  return 0;
}
static const shm_model test_vdp = {.name = "test-vdp", .description = "van der Pol",
                                   .n_states = 2, .states = vdp_states, .n_params = 1,
                                   .params = vdp_params, .rhs = vdp_rhs, .jacobian = vdp_jac};

static void test_hopf_normal_form(void) {
  const double p[] = {0.7385, 2.385, 0.5, 1.3};
  const double mu = p[0], w = p[1] + p[2] * mu, T = 2 * M_PI / w;
  /* A poor guess: radius 0.6 (vs 0.859), period 20% off, z off the cycle. */
  const double xg[] = {0.6, 0.05, 0.2};
  shm_orbit orb;
  shm_error err;
  shm_orbit_options opt;
  shm_orbit_options_default(&opt);
  if (shm_orbit_shoot(&test_hopf, p, xg, 1.2 * T, &opt, &orb, &err) != SHM_OK)
    printf("%s\n", err.msg);
  CHECK_CLOSE(orb.T, T, 1e-9, 0);
  CHECK_CLOSE(hypot(orb.x0[0], orb.x0[1]), sqrt(mu), 1e-9, 0);
  CHECK_CLOSE(orb.x0[2], 0.0, 0, 1e-10);
  CHECK_CLOSE(shm_orbit_amplitude(&orb, 0), sqrt(mu), 1e-9, 0); /* x in [-r, r] */
  CHECK_CLOSE(orb.xmax[3], mu, 1e-9, 0);                       /* output r^2 */
  CHECK(orb.residual < 1e-9);
  /* Multipliers: 1, exp(-c T) and exp(-2 mu T). */
  const shm_floquet *fq = &orb.floquet;
  CHECK_CLOSE(fq->re[0], 1.0, 0, 1e-8);
  CHECK_CLOSE(fq->re[1], exp(-p[3] * T), 1e-7, 0);
  CHECK_CLOSE(fq->re[2], exp(-2 * mu * T), 1e-7, 0);
  CHECK(fq->trivial == 0);
  CHECK(fq->trivial_dev < 1e-8);
  CHECK_CLOSE(fq->max_abs, exp(-p[3] * T), 1e-7, 0);
  CHECK(fq->stable);
  printf("hopf normal form: T = %.15g (exact %.15g), trivial multiplier off by %.2g, %d "
         "iterations\n",
         orb.T, T, fq->trivial_dev, orb.iterations);

  /* Section phase condition: start where x' = 0. */
  opt.phase = SHM_PHASE_SECTION;
  opt.phase_state = 1;
  CHECK_STATUS(shm_orbit_shoot(&test_hopf, p, xg, 1.2 * T, &opt, &orb, &err), SHM_OK);
  CHECK_CLOSE(orb.T, T, 1e-9, 0);
  double f0[3];
  hn_rhs(0, orb.x0, f0, p, 0, NULL);
  CHECK_CLOSE(f0[1], 0.0, 0, 1e-9);

  /* mu < 0: only the equilibrium; Newton must say so. */
  const double q[] = {-0.3, 2.385, 0.5, 1.3};
  shm_orbit_options_default(&opt);
  const shm_status st = shm_orbit_shoot(&test_hopf, q, xg, T, &opt, &orb, &err);
  CHECK(st == SHM_ENOCONV || st == SHM_ESOLVER);
  CHECK(strlen(err.msg) > 20);
  printf("mu < 0: %s\n", err.msg);
}

static void test_van_der_pol(void) {
  const double p[] = {1.0};
  const double xg[] = {2.0, 0.0};
  shm_orbit orb;
  shm_error err;
  CHECK_STATUS(shm_orbit_shoot(&test_vdp, p, xg, 6.5, NULL, &orb, &err), SHM_OK);
  /* Published: T = 6.6632868593231301 (mu = 1), amplitude 2.0086198608748431. */
  CHECK_CLOSE(orb.T, 6.6632868593231301, 1e-10, 0);
  CHECK_CLOSE(orb.xmax[0], 2.0086198608748431, 1e-8, 0);
  CHECK_CLOSE(shm_orbit_amplitude(&orb, 0), 2.0086198608748431, 1e-8, 0);
  CHECK(orb.floquet.trivial_dev < 1e-8);
  /* The product of the multipliers is det M (and, by Liouville, the
   * non-trivial one alone since the trivial one is 1). */
  const double *M = orb.M;
  const double det = M[0] * M[3] - M[1] * M[2];
  CHECK_CLOSE(orb.floquet.re[0] * orb.floquet.re[1], det, 1e-10, 1e-14);
  CHECK(orb.floquet.stable);
  printf("van der Pol: T = %.16g, amplitude %.16g, multipliers %.6g, %.6g\n", orb.T,
         orb.xmax[0], orb.floquet.re[0], orb.floquet.re[1]);

  /* Too few iterations from a poor guess: SHM_ENOCONV with the numbers. */
  shm_orbit_options opt;
  shm_orbit_options_default(&opt);
  opt.max_iter = 2;
  const double bad[] = {0.5, 0.3};
  CHECK_STATUS(shm_orbit_shoot(&test_vdp, p, bad, 9.0, &opt, &orb, &err), SHM_ENOCONV);
  CHECK_CONTAINS(err.msg, "did not converge in 2 iterations");
  CHECK_CONTAINS(err.msg, "residual");
  CHECK_STATUS(shm_orbit_shoot(&test_vdp, p, bad, -1.0, &opt, &orb, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "must be > 0");
}

/* Monodromy against central differences of the flow map (no variational
 * equations), for somieski on a large cycle that crosses every kink. */
/* A flow the workspace cannot hold fails with the model's name and its sizes. */
static void test_flow_errors(void) {
  shm_model big = test_vdp;
  big.n_states = SHM_ORBIT_MAX_STATES + 1;
  shm_error err;
  CHECK(shm_flow_create(&big, NULL, NULL, &err) == NULL);
  CHECK(err.status == SHM_EINVAL && strstr(err.msg, "test-vdp") && strstr(err.msg, "33 states"));
  CHECK(shm_flow_create(NULL, NULL, NULL, &err) == NULL && err.status == SHM_EINVAL);
  shm_flow *fl = shm_flow_create(&test_vdp, NULL, NULL, &err);
  CHECK(fl != NULL);
  shm_flow_destroy(fl);
}

static void test_monodromy_fd(const double *p, const shm_orbit *orb) {
  const shm_model *m = &shm_model_somieski;
  shm_ode_options o;
  shm_ode_options_default(&o);
  o.rtol = 1e-12;
  o.atol = 1e-14;
  shm_flow *fl = shm_flow_create(m, NULL, &o, NULL);
  CHECK(fl != NULL);
  if (!fl)
    return;
  double M[9], xT[3], xp[3], xm[3], x[3];
  shm_flow_want w = {0};
  w.M = M;
  shm_error err;
  CHECK_STATUS(shm_flow_run(fl, p, orb->x0, orb->T, xT, &w, &err), SHM_OK);
  shm_ode_stats st;
  shm_flow_stats(fl, &st);
  CHECK(st.switches >= 8); /* four surfaces, crossed twice each */
  double worst = 0.0;
  for (size_t j = 0; j < 3; j++) {
    const double h = 1e-4 * (fabs(orb->x0[j]) + 1e-3);
    memcpy(x, orb->x0, sizeof x);
    x[j] += h;
    shm_flow_run(fl, p, x, orb->T, xp, NULL, &err);
    x[j] -= 2 * h;
    shm_flow_run(fl, p, x, orb->T, xm, NULL, &err);
    for (size_t i = 0; i < 3; i++) {
      const double fd = (xp[i] - xm[i]) / (2 * h);
      worst = fmax(worst, fabs(fd - M[i * 3 + j]) / (fabs(M[i * 3 + j]) + 1.0));
    }
  }
  CHECK(worst < 1e-5);
  printf("somieski monodromy vs finite differences of the flow: worst relative diff %.2g "
         "(%ld switches)\n",
         worst, st.switches);
  shm_flow_destroy(fl);
}

/* Settled simulation with plain ode.h and psi-extremum events: amplitude
 * (half peak-to-peak of psi and of alpha) and frequency over the last cycle. */
typedef struct {
  const double *p;
} ev_ctx;
static void psi_events(double t, const double *x, double *g, void *user) {
  ev_ctx *c = user;
  double dx[3];
  (void)t;
  shm_model_somieski.rhs(0, x, dx, c->p, 0, shm_model_somieski.user);
  g[0] = x[1];  /* psi extremum */
  g[1] = dx[2]; /* y1 (so alpha) extremum */
}

static void settle(const double *p, double t_end, double *psi_amp, double *alpha_amp,
                   double *omega) {
  shm_model_ctx mc = {&shm_model_somieski, p, 0u, 0};
  shm_system sys;
  shm_model_system(&mc, &sys);
  shm_ode_options o;
  shm_ode_options_default(&o);
  o.rtol = 1e-11;
  o.atol = 1e-13;
  shm_ode *ode = shm_ode_create(NULL, &sys, &o, NULL);
  ev_ctx ec = {p};
  shm_ode_set_events(ode, 2, psi_events, NULL, &ec, &ode_err);
  double x[3] = {0.01, 0, 0};
  shm_ode_init(ode, 0, x, t_end, &ode_err);
  double t_max[2] = {0, 0}, psi_max = 0, psi_min = 0, y_max = 0, y_min = 0;
  for (;;) {
    shm_ode_event ev;
    const shm_status st = shm_ode_advance(ode, t_end, x, &ev, &ode_err);
    if (st != SHM_EEVENT)
      break;
    if (ev.which == 0 && ev.direction < 0) { /* psi_dot falls through 0: psi max */
      t_max[0] = t_max[1];
      t_max[1] = ev.t;
      psi_max = x[0];
    } else if (ev.which == 0) {
      psi_min = x[0];
    } else if (ev.direction < 0) {
      y_max = x[2];
    } else {
      y_min = x[2];
    }
  }
  shm_ode_destroy(ode);
  const double s = p[SHM_SOM_SIGMA];
  *psi_amp = 0.5 * (psi_max - psi_min);
  *alpha_amp = 0.5 * (atan(y_max / s) - atan(y_min / s));
  *omega = 2 * M_PI / (t_max[1] - t_max[0]);
}

static void test_somieski(void) {
  const shm_model *m = &shm_model_somieski;
  shm_params *ps = shm_params_create(m, NULL);
  shm_error err;
  shm_params_set(ps, "V", 50, "test", &err);
  shm_params_set(ps, "k", -10, "test", &err);
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_OK);
  const double *p = ps->value;
  double psi_amp, alpha_amp, omega;
  settle(p, 6.0, &psi_amp, &alpha_amp, &omega);
  /* Shoot from a rough guess: a linear-cycle-like point. */
  const double xg[] = {psi_amp, 0.0, 0.0};
  shm_orbit orb;
  CHECK_STATUS(shm_orbit_shoot(m, p, xg, 2 * M_PI / 300.0, NULL, &orb, &err), SHM_OK);
  const double a_psi = shm_orbit_amplitude(&orb, SHM_SOM_PSI);
  const double a_alpha = shm_orbit_amplitude(&orb, 3 + 0); /* output alpha */
  CHECK_CLOSE(a_psi, psi_amp, 1e-5, 0);
  CHECK_CLOSE(a_alpha, alpha_amp, 1e-5, 0);
  CHECK_CLOSE(2 * M_PI / orb.T, omega, 1e-6, 0);
  CHECK(orb.floquet.trivial_dev < 1e-7);
  CHECK(orb.floquet.stable);
  /* The cycle is symmetric: max |psi| equals the half peak-to-peak. */
  CHECK_CLOSE(orb.xmax[0], -orb.xmin[0], 1e-8, 0);
  printf("somieski V=50 k=-10: shooting psi_amp %.10g alpha_amp %.10g omega %.10g; "
         "simulation %.10g %.10g %.10g; multipliers |%.4g|, |%.4g|, trivial off %.2g\n",
         a_psi, a_alpha, 2 * M_PI / orb.T, psi_amp, alpha_amp, omega,
         hypot(orb.floquet.re[1], orb.floquet.im[1]), hypot(orb.floquet.re[2], orb.floquet.im[2]),
         orb.floquet.trivial_dev);
  test_monodromy_fd(p, &orb);
  shm_params_destroy(ps);
}

int main(void) {
  test_flow_errors();
  test_hopf_normal_form();
  test_van_der_pol();
  test_somieski();
  return check_summary("test_orbit");
}
