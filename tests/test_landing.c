/* test_landing.c: the landing model (docs/landing.md) against values worked
 * out here by hand: the static stroke from the gas law, the equilibrium's
 * tyre deflection and wheel spin, Jacobian entries at the equilibrium, the
 * conservation of the conservative parts' energy (computed here from the
 * formulas, not by the model's E_mech), the lift-off time of a bounce in
 * closed form, the reduction to `somieski` with frozen vertical dynamics
 * and bending, the speed law, the describing-function cycles against
 * simulation, and the physical checks. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "shimmy/df.h"
#include "shimmy/landing.h"
#include "shimmy/linear.h"
#include "shimmy/params.h"
#include "shimmy/settle.h"
#include "shimmy/shimmy.h"
#include "shimmy/simulate.h"

/* The integrator's last failure, for the messages of failed checks. */
static shm_error ode_err;

#define N SHM_LND_NSTATES
static const shm_model *M = &shm_model_landing;

/* A finished parameter set with NAME=VALUE overrides (display units). The
 * hand values below were worked out for twin wheels spinning freely at
 * b = 0.18 m, which make() sets unless a case names wheels or b itself (the
 * arrangements' damping has its own test, test_wheel_damping). */
static int names(const char *const *set, const char *prefix) {
  for (size_t i = 0; set && set[i]; i++)
    if (!strncmp(set[i], prefix, strlen(prefix)))
      return 1;
  return 0;
}

static shm_params *make(const char *const *set) {
  shm_params *ps = shm_params_create(M, NULL);
  shm_error err;
  if (!names(set, "wheels=") && shm_params_assign(ps, "wheels=1", "test", &err) != SHM_OK)
    check_failed++;
  if (!names(set, "b=") && shm_params_assign(ps, "b=0.18", "test", &err) != SHM_OK)
    check_failed++;
  for (size_t i = 0; set && set[i]; i++)
    if (shm_params_assign(ps, set[i], "test", &err) != SHM_OK) {
      fprintf(stderr, "assign %s: %s\n", set[i], err.msg);
      check_failed++;
    }
  if (shm_params_finish(ps, &err) != SHM_OK) {
    fprintf(stderr, "finish: %s\n", err.msg);
    check_failed++;
  }
  return ps;
}

/* ---- statics: the static stroke by hand from the gas law. */
static void test_static(void) {
  const char *const cases[][4] = {{NULL}, {"lift=0.3", "n=1", NULL}, {"V=0.5", "a_brake=0", NULL}};
  for (size_t c = 0; c < 3; c++) {
    shm_params *ps = make(cases[c]);
    const double *p = ps->value;
    /* Default numbers typed in, not read back from the model: */
    const double A = 1.5e-3, V0 = 4.1e-4, p0 = 2.0e6, patm = 101325, g = 9.80665;
    const double mb = 867.74, mu = 50, kt = 6e5, R = 0.25;
    const double n = c == 1 ? 1.0 : 1.1, lift = c == 1 ? 0.3 : 0.0, V = c == 2 ? 0.5 : 50;
    const double W = mb * g * (1 - lift);
    /* p0 (V0/(V0 - A s))^n A - p_atm A = W  =>  s = V0/A (1 - (p0/(p_atm + W/A))^(1/n)) */
    const double s_hand = V0 / A * (1 - pow(p0 / (patm + W / A), 1 / n));
    const double delta = (W + mu * g) / (2 * kt);
    double x[N];
    CHECK(shm_model_equilibrium(M, p, x) == 0);
    CHECK_CLOSE(x[SHM_LND_S], s_hand, 1e-12, 0);
    CHECK_CLOSE(shm_landing_static_stroke(p, W), s_hand, 1e-12, 0);
    CHECK_CLOSE(x[SHM_LND_ZB] + x[SHM_LND_S], -delta, 1e-12, 0);
    CHECK_CLOSE(x[SHM_LND_OMEGA_L], V / (R - delta / 3), 1e-12, 0);
    CHECK_CLOSE(x[SHM_LND_OMEGA_R], V / (R - delta / 3), 1e-12, 0);
    if (c == 0) {
      CHECK_CLOSE(s_hand, 0.169083, 0, 1e-6); /* 68 % of the 0.25 m stroke */
      CHECK_CLOSE(2 * kt * delta, 9000.0, 1e-5, 0);
    }
    /* It is an equilibrium of f(0, x): every derivative vanishes. */
    double dx[N];
    CHECK(M->rhs(0.0, x, dx, p, 0, M->user) == 0);
    double worst = 0;
    for (size_t i = 0; i < N; i++)
      worst = fmax(worst, fabs(dx[i]));
    CHECK_CLOSE(worst, 0.0, 0, 1e-9);
    /* The tyres carry the weight: outputs Fz_L + Fz_R. */
    double y[SHM_LND_NOUTPUTS];
    M->output(0.0, x, p, 0, y, M->user);
    CHECK_CLOSE(y[SHM_LND_OUT_FZ_L] + y[SHM_LND_OUT_FZ_R], W + mu * g, 1e-12, 0);
    CHECK_CLOSE(y[SHM_LND_OUT_F_STRUT], W, 1e-10, 0);
    shm_params_destroy(ps);
  }
}

/* ---- At rest (V = 0.5 m/s, no sink, no braking): from touchdown the gear
 * settles onto the hand-computed static stroke. */
typedef struct {
  double s_end, zb_end;
} last_state;
static int keep_last(double t, const double *x, const double *y, void *user) {
  (void)t;
  (void)y;
  last_state *l = user;
  l->s_end = x[SHM_LND_S];
  l->zb_end = x[SHM_LND_ZB];
  return 0;
}
static void test_settles_at_rest(void) {
  const char *const set[] = {"V=0.5", "a_brake=0", "v_sink=0", "psi0=0", NULL};
  shm_params *ps = make(set);
  double x0[N];
  CHECK(shm_model_initial_state(M, ps->value, x0) == 0);
  CHECK_CLOSE(x0[SHM_LND_ZB] + x0[SHM_LND_S], 0.0, 0, 1e-15); /* tyres just touching */
  const double s_hand =
      4.1e-4 / 1.5e-3 * (1 - pow(2.0e6 / (101325 + 867.74 * 9.80665 / 1.5e-3), 1 / 1.1));
  last_state l = {0, 0};
  shm_error err;
  CHECK_STATUS(shm_simulate(M, ps->value, NULL, NULL, x0, 10.0, 0.5, keep_last, &l, NULL, &err),
               SHM_OK);
  CHECK_CLOSE(l.s_end, s_hand, 0, 2e-6);
  shm_params_destroy(ps);
}

/* ---- Energy of the conservative parts, from the formulas here. */
static double energy(const double *x) {
  const double g = 9.80665, mb = 867.74, mu = 50, A = 1.5e-3, V0 = 4.1e-4, p0 = 2.0e6;
  const double patm = 101325, n = 1.1, kt = 6e5, b = 0.18, ks = 1e8;
  const double s = x[SHM_LND_S], za = x[SHM_LND_ZB] + s, va = x[SHM_LND_VB] + x[SHM_LND_S_DOT];
  double T = 0.5 * mb * x[SHM_LND_VB] * x[SHM_LND_VB] + 0.5 * mu * va * va;
  T += 0.5 * 1.0 * pow(x[SHM_LND_PSI_DOT], 2) + 0.5 * 100 * pow(x[SHM_LND_PHI_DOT], 2) +
       0.5 * 1.5 * pow(x[SHM_LND_GAM_DOT], 2) + 0.5 * 100 * pow(x[SHM_LND_THETA_DOT], 2) +
       0.5 * 0.5 * (pow(x[SHM_LND_OMEGA_L], 2) + pow(x[SHM_LND_OMEGA_R], 2));
  /* gas: int_0^s A (p0 (V0/(V0 - A u))^n - patm) du */
  double U = p0 * pow(V0, n) * (pow(V0 - A * s, 1 - n) - pow(V0, 1 - n)) / (n - 1) - patm * A * s;
  U += g * (mb * x[SHM_LND_ZB] + mu * za);
  if (s < 0)
    U += 0.5 * ks * s * s;
  for (int i = 0; i < 2; i++) {
    const double d = -za - (i ? -b : b) * x[SHM_LND_GAM];
    if (d > 0)
      U += 0.5 * kt * d * d;
  }
  const double phi = x[SHM_LND_PHI], gam = x[SHM_LND_GAM];
  U += 0.5 * 2.5e6 * phi * phi + 0.5 * 3.6e6 * (gam - phi) * (gam - phi) +
       0.5 * 4e6 * pow(x[SHM_LND_THETA], 2) + 0.5 * 1e5 * pow(x[SHM_LND_PSI], 2);
  return T + U;
}
typedef struct {
  double e0, worst, s_max, fz_zero_seen;
} energy_track;
static int track_energy(double t, const double *x, const double *y, void *user) {
  energy_track *e = user;
  const double E = energy(x);
  if (t == 0.0)
    e->e0 = E;
  e->worst = fmax(e->worst, fabs(E - e->e0));
  e->s_max = fmax(e->s_max, x[SHM_LND_S]);
  if (t > 0.01 && y[SHM_LND_OUT_FZ_L] == 0.0)
    e->fz_zero_seen = 1; /* the undamped gear bounces off the ground */
  return 0;
}
static void test_energy(void) {
  const char *const set[] = {"k=0",     "kappa=0", "cFa=0",   "cMa=0",   "mu=0",     "ct=0",
                             "c_comp=0", "c_reb=0", "c_lin=0", "k_phi=0", "k_gam=0",  "k_theta=0",
                             "a_brake=0", NULL};
  shm_params *ps = make(set);
  /* From the equilibrium: the sprung mass sinking, the unsprung mass hitting
   * harder (the tyres hop off the ground), yawed, spinning, bending. */
  double x0[N];
  CHECK(shm_model_equilibrium(M, ps->value, x0) == 0);
  x0[SHM_LND_VB] = -0.6;
  x0[SHM_LND_S_DOT] = -1.2;
  x0[SHM_LND_PSI] = 0.05;
  x0[SHM_LND_OMEGA_L] = 150.0;
  x0[SHM_LND_PSI_DOT] = 3.0;   /* yaw and roll rates: gyroscopic coupling at work */
  x0[SHM_LND_PHI_DOT] = 0.05;
  x0[SHM_LND_GAM_DOT] = -0.2;
  x0[SHM_LND_THETA_DOT] = 0.02;
  x0[SHM_LND_OMEGA_R] = 120.0;
  shm_ode_options oo;
  shm_ode_options_default(&oo);
  oo.rtol = 1e-11;
  oo.atol = 1e-12;
  energy_track e = {0, 0, 0, 0};
  shm_error err;
  CHECK_STATUS(shm_simulate(M, ps->value, NULL, &oo, x0, 1.0, 1e-3, track_energy, &e, NULL, &err),
               SHM_OK);
  CHECK(e.s_max > 0.17 && e.s_max < 0.25); /* the strut worked, below its stroke limit */
  CHECK(e.fz_zero_seen);
  printf("energy: E0 = %.6g J, largest drift %.3g J over 1 s, stroke up to %.4g m\n", e.e0,
         e.worst, e.s_max);
  /* E0 ~ 1e3 J scale: kinetic 0.5 m v^2 ~ 1 kJ, spins ~ 9 kJ */
  CHECK_CLOSE(e.worst, 0.0, 0, 1e-6 * fabs(e.e0));
  /* The model's own E_mech output agrees with the formula here. */
  double y[SHM_LND_NOUTPUTS];
  M->output(0.0, x0, ps->value, 0, y, M->user);
  CHECK_CLOSE(y[SHM_LND_OUT_ENERGY], energy(x0), 1e-12, 0);
  shm_params_destroy(ps);
}

/* ---- Jacobian (central differences) at the equilibrium against entries
 * derived by hand. */
static void test_jacobian(void) {
  shm_params *ps = make(NULL);
  const double *p = ps->value;
  double x[N], J[N * N];
  CHECK(shm_model_equilibrium(M, p, x) == 0);
  shm_error err;
  CHECK_STATUS(shm_jacobian(M, p, 0.0, x, 0, J, &err), SHM_OK);
#define JJ(i, j) J[(i)*N + (j)]
  const double Iz = 1, c = -1e5, sigma = 0.3, e = 0.1, a = 0.1, cFa = 20, cMa = -2, V = 50;
  const double Fz = 0.5 * 9000.0 * (917.74 * 9.80665 / 9000.0); /* per tyre */
  const double A = 1.5e-3, V0 = 4.1e-4, mb = 867.74, mu = 50, kt = 6e5, b = 0.18;
  const double s = x[SHM_LND_S], pg = 2.0e6 * pow(V0 / (V0 - A * s), 1.1);
  const double Kgas = 1.1 * A * A * pg / (V0 - A * s); /* d/ds of A p(s) */
  const double delta = 2 * Fz / (2 * kt), Re = 0.25 - delta / 3, H = 2 * 0.5 * V / Re;
  const double Ck = 20, sx = 0.2, Iw = 0.5, L = 1.2, Ix = 100, Ig = 1.5;
  const double kappa = -0.15 * a * a * cFa * 2 * Fz; /* derived, eq. 7 */
  CHECK_CLOSE(JJ(SHM_LND_PSI, SHM_LND_PSI_DOT), 1.0, 1e-9, 0);
  CHECK_CLOSE(JJ(SHM_LND_PSI_DOT, SHM_LND_PSI), c / Iz, 1e-7, 0);
  CHECK_CLOSE(JJ(SHM_LND_PSI_DOT, SHM_LND_PSI_DOT), (-10 + kappa / V) / Iz, 1e-6, 1e-6);
  CHECK_CLOSE(JJ(SHM_LND_PSI_DOT, SHM_LND_Y1_L), (cMa - e * cFa) * Fz / (Iz * sigma), 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_PSI_DOT, SHM_LND_U1_L), -b * Fz * Ck / (sx * Iz), 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_PSI_DOT, SHM_LND_U1_R), b * Fz * Ck / (sx * Iz), 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_PSI_DOT, SHM_LND_GAM_DOT), -H / Iz, 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_GAM_DOT, SHM_LND_PSI_DOT), H / Ig, 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_PHI_DOT, SHM_LND_Y1_L), L * cFa * Fz / (sigma * Ix), 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_GAM_DOT, SHM_LND_ZB), 0.0, 0, 1e-3);
  CHECK_CLOSE(JJ(SHM_LND_GAM_DOT, SHM_LND_GAM), (-3.6e6 - 2 * b * b * kt) / Ig, 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_Y1_L, SHM_LND_PSI), V, 1e-7, 0);
  CHECK_CLOSE(JJ(SHM_LND_Y1_L, SHM_LND_PSI_DOT), e - a, 0, 1e-6);
  CHECK_CLOSE(JJ(SHM_LND_Y1_L, SHM_LND_Y1_L), -V / sigma, 1e-7, 0);
  CHECK_CLOSE(JJ(SHM_LND_Y1_L, SHM_LND_PHI_DOT), -L, 1e-7, 0);
  CHECK_CLOSE(JJ(SHM_LND_Y1_L, SHM_LND_GAM_DOT), -0.25, 1e-7, 0);
  CHECK_CLOSE(JJ(SHM_LND_VB, SHM_LND_S), Kgas / mb, 1e-6, 0);
  /* c_lin only: the orifice's s'|s'| has zero slope at rest (the central
   * difference sees (c_comp + c_reb) h/2, h ~ 6e-6: 6e-5 relative) */
  CHECK_CLOSE(JJ(SHM_LND_VB, SHM_LND_S_DOT), 2000 / mb, 1e-4, 0);
  CHECK_CLOSE(JJ(SHM_LND_S_DOT, SHM_LND_S), -Kgas / mb - Kgas / mu - 2 * kt / mu, 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_S_DOT, SHM_LND_ZB), -2 * kt / mu, 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_U1_L, SHM_LND_OMEGA_L), Re, 1e-7, 0);
  CHECK_CLOSE(JJ(SHM_LND_U1_L, SHM_LND_U1_L), -V / sx, 1e-7, 0);
  CHECK_CLOSE(JJ(SHM_LND_OMEGA_L, SHM_LND_U1_L), -Re * Fz * Ck / (sx * Iw), 1e-6, 0);
  CHECK_CLOSE(JJ(SHM_LND_THETA_DOT, SHM_LND_U1_L), -L * Fz * Ck / (sx * 100), 1e-6, 0);
#undef JJ
  shm_params_destroy(ps);
}

/* ---- Lift-off: a locked strut (preload far above the loads, stiff stops)
 * and undamped tyres make the gear one mass M on 2 kt; touching down at v,
 * delta = ds (1 - cos wt) + (v/w) sin wt returns to 0 at
 * t_off = 2 (pi - atan(v/(w ds)))/w, w = sqrt(2 kt/M), ds = M g/(2 kt). */
static void lift_g(double t, const double *x, double *g, void *user) {
  (void)t;
  (void)user;
  g[0] = -(x[SHM_LND_ZB] + x[SHM_LND_S]); /* tyre deflection at gam = 0 */
}
static void test_lift_off(void) {
  const char *const set[] = {"p0=1e8", "k_stop=1e12", "ct=0", "psi0=0", "v_sink=1.3",
                             "a_brake=0", NULL};
  shm_params *ps = make(set);
  const double M_ = 867.74 + 50, kt = 6e5, v = 1.3, g = 9.80665;
  const double w = sqrt(2 * kt / M_), ds = M_ * g / (2 * kt);
  const double t_off = 2 * (M_PI - atan(v / (w * ds))) / w;
  double x[N];
  CHECK(shm_model_initial_state(M, ps->value, x) == 0);
  shm_model_ctx ctx = {M, ps->value, 0u, 0};
  shm_system sys;
  shm_model_system(&ctx, &sys);
  shm_ode_options oo;
  shm_ode_options_default(&oo);
  oo.rtol = 1e-10;
  oo.atol = 1e-12;
  shm_ode *ode = shm_ode_create(NULL, &sys, &oo, NULL);
  const int dir[1] = {-1};
  CHECK_STATUS(shm_ode_set_events(ode, 1, lift_g, dir, NULL, &ode_err), SHM_OK);
  CHECK_STATUS(shm_ode_init(ode, 0.0, x, 1.0, &ode_err), SHM_OK);
  shm_ode_event ev;
  /* Skip the touchdown instant itself (delta = 0 rising). */
  const shm_status st = shm_ode_advance(ode, 0.5, x, &ev, &ode_err);
  CHECK_STATUS(st, SHM_EEVENT);
  CHECK_CLOSE(ev.t, t_off, 1e-6, 0);
  double y[SHM_LND_NOUTPUTS];
  M->output(ev.t, x, ps->value, 0, y, M->user);
  CHECK_CLOSE(y[SHM_LND_OUT_FZ_L], 0.0, 0, 1e-3); /* no force left at lift-off */
  /* The switching surfaces contact_L/R stopped the integrator there. */
  shm_ode_stats stats;
  shm_ode_get_stats(ode, &stats);
  CHECK(stats.switches >= 2);
  /* In the air the tyres carry nothing. */
  CHECK_STATUS(shm_ode_advance(ode, t_off + 0.01, x, &ev, &ode_err), SHM_OK);
  M->output(t_off + 0.01, x, ps->value, 0, y, M->user);
  CHECK(y[SHM_LND_OUT_FZ_L] == 0.0 && y[SHM_LND_OUT_FZ_R] == 0.0);
  CHECK(y[SHM_LND_OUT_DELTA_L] < 0.0);
  shm_ode_destroy(ode);
  shm_params_destroy(ps);
}

/* ---- Frozen vertical dynamics and bending, no longitudinal friction: the
 * torsion-tyre subsystem is Somieski's model with Fz shared by two tyres. */
static void test_reduces_to_somieski(void) {
  const char *const set[] = {"vertical=0", "bending=0", "mu=0", NULL};
  shm_params *ps = make(set);
  shm_params *ss = shm_params_create(&shm_model_somieski, NULL);
  shm_error err;
  CHECK_STATUS(shm_params_set(ss, "Fz", 917.74 * 9.80665, "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ss, &err), SHM_OK);
  CHECK_CLOSE(ss->value[SHM_SOM_KAPPA], ps->value[SHM_LND_KAPPA], 1e-12, 0);
  double a[3], rr[3], ri[3], re[N], im[N];
  shm_somieski_charpoly(ss->value, a);
  const double c4[4] = {a[0], a[1], a[2], 1.0};
  CHECK_STATUS(shm_poly_roots(3, c4, rr, ri, &err), SHM_OK);
  CHECK_STATUS(shm_linear_eig(M, ps->value, re, im, &err), SHM_OK);
  for (int k = 0; k < 3; k++) {
    double best = HUGE_VAL;
    for (size_t j = 0; j < N; j++)
      best = fmin(best, hypot(re[j] - rr[k], im[j] - ri[k]));
    CHECK_CLOSE(best, 0.0, 0, 1e-6 * hypot(rr[k], ri[k]));
  }
  /* The other eigenvalues: the antisymmetric string mode -V/sigma, the
   * longitudinal strings -V/sigma_x (twice), zeros of the frozen states. */
  size_t n_zero = 0, n_sig = 0, n_sx = 0;
  for (size_t j = 0; j < N; j++) {
    if (hypot(re[j], im[j]) < 1e-6)
      n_zero++;
    else if (fabs(re[j] + 50 / 0.3) < 1e-6 && im[j] == 0)
      n_sig++;
    else if (fabs(re[j] + 50 / 0.2) < 1e-6 && im[j] == 0)
      n_sx++;
  }
  CHECK(n_zero == 12 && n_sig == 1 && n_sx == 2);

  /* Nonlinear: with b = 0 (the wheels' yaw moves them sideways only) the
   * limit cycle is Somieski's to the settling tolerance. */
  const char *const set0[] = {"vertical=0", "bending=0", "mu=0", "b=0", "a_brake=0",
                              "k=-10",      "kappa=0",   NULL};
  shm_params *p0 = make(set0);
  CHECK_STATUS(shm_params_set(ss, "k", -10, "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_set(ss, "kappa", 0, "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ss, &err), SHM_OK);
  shm_settle_options so, sos;
  shm_settle_options_default(M, &so);
  shm_settle_options_default(&shm_model_somieski, &sos);
  shm_settle_result rl, rs;
  double xl[N], xs[3] = {0.01, 0, 0};
  CHECK(shm_model_equilibrium(M, p0->value, xl) == 0);
  xl[SHM_LND_PSI] += 0.01;
  CHECK_STATUS(shm_settle(M, p0->value, NULL, NULL, &so, xl, &rl, &err), SHM_OK);
  CHECK_STATUS(shm_settle(&shm_model_somieski, ss->value, NULL, NULL, &sos, xs, &rs, &err),
               SHM_OK);
  CHECK(rl.outcome == SHM_SETTLE_CYCLE && rs.outcome == SHM_SETTLE_CYCLE);
  CHECK_CLOSE(rl.psi_amp, rs.psi_amp, 1e-6, 0);
  CHECK_CLOSE(rl.omega, rs.omega, 1e-6, 0);
  CHECK_CLOSE(rl.alpha_amp, rs.alpha_amp, 1e-6, 0);
  printf("reduction: psi_amp landing(b=0) %.9g somieski %.9g; omega %.9g %.9g\n", rl.psi_amp,
         rs.psi_amp, rl.omega, rs.omega);
  shm_params_destroy(p0);
  shm_params_destroy(ss);
  shm_params_destroy(ps);
}

/* ---- V(t) = max(V - a_brake t, V_min), reported as the output V. */
static void test_speed(void) {
  shm_params *ps = make(NULL);
  double x[N], y[SHM_LND_NOUTPUTS];
  CHECK(shm_model_equilibrium(M, ps->value, x) == 0);
  const double t[3] = {0.0, 1.0, 30.0}, want[3] = {50.0, 48.0, 5.0};
  for (int i = 0; i < 3; i++) {
    M->output(t[i], x, ps->value, 0, y, M->user);
    CHECK_CLOSE(y[SHM_LND_OUT_V], want[i], 1e-15, 0);
  }
  shm_params_destroy(ps);
}

/* ---- Describing functions (tyre side force, aligning moment and the
 * longitudinal force's saturation) against simulation at V = 50, k = -10,
 * kappa = 0, constant speed: an inner unstable and an outer stable cycle. */
static void test_df_vs_simulation(void) {
  const char *const set[] = {"k=-10", "kappa=0", "a_brake=0", NULL};
  shm_params *ps = make(set);
  shm_hb_options ho;
  shm_hb_options_default(&ho);
  ho.n_scan = 300;
  shm_hb_cycle cyc[4];
  size_t nc = 0;
  shm_error err;
  CHECK_STATUS(shm_hb_solve(M, ps->value, &ho, cyc, 4, &nc, &err), SHM_OK);
  CHECK(nc == 2);
  if (nc == 2) {
    CHECK(!cyc[0].stable && cyc[1].stable);
    shm_settle_options so;
    shm_settle_options_default(M, &so);
    shm_settle_result r;
    double x[N];
    CHECK(shm_model_equilibrium(M, ps->value, x) == 0);
    x[SHM_LND_PSI] += 0.3;
    CHECK_STATUS(shm_settle(M, ps->value, NULL, NULL, &so, x, &r, &err), SHM_OK);
    CHECK(r.outcome == SHM_SETTLE_CYCLE);
    CHECK_CLOSE(cyc[1].state_amp[SHM_LND_PSI], r.psi_amp, 0.02, 0);
    CHECK_CLOSE(cyc[1].omega, r.omega, 0.02, 0);
    printf("df: inner psi %.4g, outer psi %.4g omega %.4g; simulation psi %.4g omega %.4g\n",
           cyc[0].state_amp[SHM_LND_PSI], cyc[1].state_amp[SHM_LND_PSI], cyc[1].omega,
           r.psi_amp, r.omega);
  }
  shm_params_destroy(ps);
}

/* ---- Physical checks. */
static void test_bad_input(void) {
  shm_params *ps = shm_params_create(M, NULL);
  shm_error err;
  CHECK_STATUS(shm_params_set(ps, "m_b", -1, "test", &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "m_b");
  CHECK_STATUS(shm_params_set(ps, "Iw", 0, "test", &err), SHM_ERANGE);
  CHECK_STATUS(shm_params_set(ps, "p0", 3e5, "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "strut fully compressed at rest");
  shm_params_destroy(ps);
  ps = shm_params_create(M, NULL);
  CHECK_STATUS(shm_params_set(ps, "V0", 3e-4, "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "V0");
  shm_params_destroy(ps);
  ps = shm_params_create(M, NULL);
  CHECK_STATUS(shm_params_set(ps, "kt", 1e4, "test", &err), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "tyres flat at rest");
  shm_params_destroy(ps);
}

/* ---- the yaw damping of each wheel arrangement, by hand against eig.
 * With the vertical dynamics and bending frozen, a yaw rate psi' changes the
 * wheels' speeds by -+b psi' and so their longitudinal slips; linearised,
 * the drag difference is a moment -K G(s) psi' on the gear, K = 2 b^2 Fz_i
 * C_kappa/sigma_x, with G(s) = s/(s^2 + (V/sigma_x) s + beta), beta = Re^2
 * Fz_i C_kappa/(Iw sigma_x), for wheels spinning freely (each spin follows its
 * slip), G(s) = 1/(s + V/sigma_x) for co-rotating wheels (no differential
 * spin), and no moment for a single wheel. The shimmy eigenvalue lambda of
 * the landing model must then satisfy Somieski's characteristic equation
 *   (Iz s^2 - k_eff s - c)(s + V/sigma) - Fz (cMa - e cFa)(V + (e - a) s)/sigma = 0
 * with k_eff = k - K G(lambda): solved here for k_eff from eig's lambda and
 * compared with the hand value. Re(K G(i omega)) is the damping the
 * arrangement adds (N m s/rad), printed for docs/landing.md. */
static void test_wheel_damping(void) {
  const char *const arrangements[] = {"wheels=0", "wheels=1", "wheels=2"};
  /* Defaults typed in (docs/landing.md's table), not read from the model: */
  const double V = 50, Iz = 1, c = -1e5, k = -10, e = 0.1, a = 0.1, sigma = 0.3;
  const double cFa = 20, cMa = -2, b = 0.15, R = 0.25, Iw = 0.5, kt = 6e5, Ck = 20, sx = 0.2;
  const double Fz = 917.74 * 9.80665, Fzi = Fz / 2, Re = R - Fzi / kt / 3;
  const double K = 2 * b * b * Fzi * Ck / sx, beta = Re * Re * Fzi * Ck / (Iw * sx);
  for (int w = 0; w < 3; w++) {
    const char *const set[] = {arrangements[w], "vertical=0", "bending=0", "kappa=0",
                               "k=-10",         "b=0.15",     NULL};
    shm_params *ps = make(set);
    double re[N], im[N];
    shm_error err;
    CHECK_STATUS(shm_linear_eig(M, ps->value, re, im, &err), SHM_OK);
    /* The shimmy mode: the pair nearest Somieski's 16.2 + 328.9i. */
    size_t j = 0;
    for (size_t i = 1; i < N; i++)
      if (hypot(re[i] - 16.2, im[i] - 328.9) < hypot(re[j] - 16.2, im[j] - 328.9))
        j = i;
    const double complex s = re[j] + I * im[j];
    const double complex G = w == 0 ? 0 : w == 1 ? s / (s * s + (V / sx) * s + beta)
                                                 : 1 / (s + V / sx);
    const double complex k_eff =
        ((Iz * s * s - c) * (s + V / sigma) - Fz * (cMa - e * cFa) * (V + (e - a) * s) / sigma) /
        (s * (s + V / sigma));
    const double complex want = k - K * G;
    CHECK_CLOSE(creal(k_eff), creal(want), 0, 1e-7 * cabs(want));
    CHECK_CLOSE(cimag(k_eff), cimag(want), 0, 1e-7 * cabs(want));
    const double complex iw = I * im[j];
    const double complex Gi = w == 0 ? 0 : w == 1 ? iw / (iw * iw + (V / sx) * iw + beta)
                                                  : 1 / (iw + V / sx);
    printf("wheels=%d: shimmy mode %.4g %+.4gi 1/s, added yaw damping Re(K G(i omega)) = %.4g "
           "N m s/rad (quasi-static 2 b^2 Fz_i C_kappa/V = %.4g)\n",
           w, re[j], im[j], creal(K * Gi), K * sx / V);
    shm_params_destroy(ps);
  }
}

int main(void) {
  test_static();
  test_settles_at_rest();
  test_energy();
  test_jacobian();
  test_lift_off();
  test_reduces_to_somieski();
  test_wheel_damping();
  test_speed();
  test_df_vs_simulation();
  test_bad_input();
  return check_summary("test_landing");
}
