/* test_continuation.c: continuation of equilibria, Hopf points, cycles and
 * Hopf curves against closed forms (Hopf normal form), eigenvalue bisection
 * and shooting / long simulation of the somieski gear. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "shimmy/continuation.h"
#include "shimmy/shimmy.h"

/* The integrator's last failure, for the messages of failed checks. */
static shm_error ode_err;

/* ---- test-hopf: r' = mu r - r^3, theta' = omega + b r^2, z' = -c z -------- */
enum { HN_MU, HN_OMEGA, HN_B, HN_C };
static const shm_var_info hn_states[] = {{"x", "-", ""}, {"y", "-", ""}, {"z", "-", ""}};
static const shm_param_info hn_params[] = {
    {"mu", "mu", "-", 1, -0.5, -HUGE_VAL, HUGE_VAL, 0, ""},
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
static const shm_model test_hopf = {.name = "test-hopf",
                                    .description = "Hopf normal form (supercritical)",
                                    .n_states = 3, .states = hn_states, .n_params = 4,
                                    .params = hn_params, .rhs = hn_rhs};

static size_t find_type(const shm_branch *br, shm_point_type t, size_t from) {
  for (size_t k = from; k < br->n; k++)
    if (br->pt[k].type == t)
      return k;
  return (size_t)-1;
}

static void test_normal_form(void) {
  shm_params *ps = shm_params_create(&test_hopf, NULL);
  shm_error err;
  shm_params_finish(ps, &err);
  shm_cont_options opt;
  shm_cont_options_default(&opt);
  opt.ds = 1; /* scaled: 1 % of the mu range, 0.013 */
  opt.ds_max = 5;
  shm_branch eq, cy;
  shm_branch_init(&eq);
  shm_branch_init(&cy);
  CHECK_STATUS(shm_cont_equilibria(ps, HN_MU, -0.5, 0.8, NULL, &opt, &eq, &err), SHM_OK);
  const size_t h = find_type(&eq, SHM_PT_HB, 0);
  CHECK(h != (size_t)-1);
  if (h == (size_t)-1)
    goto done;
  CHECK_CLOSE(eq.pt[h].param, 0.0, 0, 1e-9);
  CHECK_CLOSE(eq.pt[h].omega, 2.385, 1e-9, 0);
  /* l1 = Re c1 / omega in Kuznetsov's normalisation x = z q + conj(z q), <q, q> = 1: with
   * q = (1, -i, 0)/sqrt(2) his z is ours over sqrt(2), so c1 = 2 (-1 + i b). */
  CHECK_CLOSE(eq.pt[h].l1, -2.0 / 2.385, 1e-6, 0);
  CHECK(eq.pt[0].stable && !eq.pt[eq.n - 1].stable);
  CHECK(eq.pt[0].type == SHM_PT_EP && eq.pt[eq.n - 1].type == SHM_PT_EP);
  CHECK_CLOSE(eq.pt[eq.n - 1].param, 0.8, 1e-12, 0);
  printf("normal form: HB at mu = %.3g, omega = %.12g, l1 = %.12g (exact %.12g)\n",
         eq.pt[h].param, eq.pt[h].omega, eq.pt[h].l1, -2 / 2.385);

  const double uz[] = {0.05, 0.3, 0.6};
  opt.uz = uz;
  opt.n_uz = 3;
  CHECK_STATUS(shm_cont_cycles_from_hopf(ps, HN_MU, -0.5, 0.8, eq.x + h * 3, eq.pt[h].param,
                                         &opt, &cy, &err),
               SHM_OK);
  CHECK(cy.pt[0].type == SHM_PT_HB);
  size_t found = 0;
  double worst_amp = 0, worst_T = 0, worst_mult = 0;
  for (size_t k = 0; k < cy.n; k++) {
    const double mu = cy.pt[k].param, T = 2 * M_PI / (2.385 + 0.5 * mu);
    if (k > 0) {
      /* r^2 = mu: compared as r^2 - mu in absolute terms, since near mu = 0 the
       * relative error of sqrt(mu) is dominated by the Hopf point's own error */
      const double r = shm_branch_amplitude(&cy, k, 0);
      worst_amp = fmax(worst_amp, fabs(r * r - mu));
      worst_T = fmax(worst_T, fabs(cy.pt[k].period - T) / T);
      /* non-trivial multipliers exp(-2 mu T) and exp(-c T): the larger */
      const double want = fmax(exp(-2 * mu * T), exp(-1.3 * T));
      worst_mult = fmax(worst_mult, fabs(cy.pt[k].max_mult - want));
      CHECK(cy.pt[k].stable);
      CHECK(cy.pt[k].trivial_dev < 1e-7);
    }
    if (cy.pt[k].type == SHM_PT_UZ) {
      CHECK_CLOSE(mu, uz[found < 3 ? found : 2], 1e-12, 1e-14);
      found++;
    }
  }
  CHECK(found == 3);
  CHECK(worst_amp < 1e-8);
  CHECK(worst_T < 1e-9);
  CHECK(worst_mult < 1e-7);
  CHECK(cy.pt[cy.n - 1].type == SHM_PT_EP);
  CHECK_CLOSE(cy.pt[cy.n - 1].param, 0.8, 1e-12, 0);
  printf("normal form cycles: %zu points, worst |r^2 - mu| %.2g, period %.2g, "
         "multiplier %.2g\n",
         cy.n, worst_amp, worst_T, worst_mult);
  /* Bad input. */
  CHECK_STATUS(shm_cont_equilibria(ps, HN_MU, 0.3, 0.3, NULL, &opt, &eq, &err), SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "empty parameter range");
  CHECK_STATUS(shm_cont_cycles_from_hopf(ps, HN_MU, 0.1, 0.8, eq.x, 0.0, &opt, &cy, &err),
               SHM_EINVAL);
done:
  shm_branch_free(&eq);
  shm_branch_free(&cy);
  shm_params_destroy(ps);
}


/* ---- test-bautin: r' = mu r + a r^3 - r^5, theta' = omega, z' = -c z ------
 * Cycles: mu + a r^2 - r^4 = 0; for a > 0 the Hopf point mu = 0 is
 * subcritical (l1 = 2 a / omega in the normalisation of test_normal_form)
 * and the branch folds at r^2 = a/2, mu = -a^2/4: the LP curve in (mu, a)
 * is mu = -a^2/4 exactly. Radial multiplier exp(2 r^2 (a - 2 r^2) T),
 * T = 2 pi / omega; the z multiplier exp(-c T). */
enum { BA_MU, BA_A, BA_OMEGA, BA_C };
static const shm_param_info ba_params[] = {
    {"mu", "mu", "-", 1, -0.5, -HUGE_VAL, HUGE_VAL, 0, ""},
    {"a", "a", "-", 1, 1.3, -HUGE_VAL, HUGE_VAL, 0, ""},
    {"omega", "omega", "rad/s", 1, 2.385, -HUGE_VAL, HUGE_VAL, 0, ""},
    {"c", "c", "1/s", 1, 0.7, -HUGE_VAL, HUGE_VAL, 0, ""},
};
static int ba_rhs(double t, const double *x, double *dx, const double *p, unsigned mode,
                  void *user) {
  (void)user;
  (void)t;
  (void)mode;
  const double r2 = x[0] * x[0] + x[1] * x[1];
  const double g = p[BA_MU] + p[BA_A] * r2 - r2 * r2, w = p[BA_OMEGA];
  dx[0] = g * x[0] - w * x[1];
  dx[1] = g * x[1] + w * x[0];
  dx[2] = -p[BA_C] * x[2];
  return 0;
}
static const shm_model test_bautin = {.name = "test-bautin",
                                      .description = "Bautin normal form (subcritical Hopf "
                                                     "with saturation)",
                                      .n_states = 3, .states = hn_states, .n_params = 4,
                                      .params = ba_params, .rhs = ba_rhs};

/* The one-parameter branch folds at mu = -a^2/4 (LP detected and located);
 * the LP curve in (mu, a) is mu = -a^2/4, r^2 = a/2. */
static void test_bautin_fold(void) {
  shm_params *ps = shm_params_create(&test_bautin, NULL);
  shm_error err;
  shm_params_finish(ps, &err);
  const double a = 1.3, om = 2.385, T = 2 * M_PI / om;
  shm_cont_options opt;
  shm_cont_options_default(&opt);
  opt.ds = 1;
  opt.ds_max = 5;
  shm_branch eq, cy, lp;
  shm_branch_init(&eq);
  shm_branch_init(&cy);
  shm_branch_init(&lp);
  CHECK_STATUS(shm_cont_equilibria(ps, BA_MU, -1, 1, NULL, &opt, &eq, &err), SHM_OK);
  const size_t h = find_type(&eq, SHM_PT_HB, 0);
  CHECK(h != (size_t)-1);
  if (h == (size_t)-1)
    goto done;
  CHECK_CLOSE(eq.pt[h].param, 0.0, 0, 1e-9);
  CHECK_CLOSE(eq.pt[h].l1, 2 * a / om, 1e-6, 0); /* subcritical */
  CHECK_STATUS(shm_cont_cycles_from_hopf(ps, BA_MU, -1, 1, eq.x + 3 * h, eq.pt[h].param, &opt,
                                         &cy, &err),
               SHM_OK);
  const size_t k = find_type(&cy, SHM_PT_LP, 0);
  CHECK(k != (size_t)-1);
  CHECK(find_type(&cy, SHM_PT_LP, k == (size_t)-1 ? 0 : k + 1) == (size_t)-1);
  CHECK(cy.pt[cy.n - 1].type == SHM_PT_EP);
  CHECK_CLOSE(cy.pt[cy.n - 1].param, 1.0, 1e-12, 0);
  if (k == (size_t)-1)
    goto done;
  const double r_lp = shm_branch_amplitude(&cy, k, 0);
  CHECK_CLOSE(cy.pt[k].param, -a * a / 4, 0, 1e-8);
  CHECK_CLOSE(r_lp * r_lp, a / 2, 1e-7, 0);
  CHECK_CLOSE(cy.pt[k].period, T, 1e-9, 0);
  printf("Bautin LP on the cycle branch: mu = %.12g (exact %.12g), r^2 = %.12g (exact %.12g), "
         "%zu points\n", cy.pt[k].param, -a * a / 4, r_lp * r_lp, a / 2, cy.n);
  /* Stability: unstable cycles between HB and LP, stable beyond, multipliers exact. */
  double worst_mult = 0.0, worst_r = 0.0;
  for (size_t i = 1; i < cy.n; i++) {
    const double r = shm_branch_amplitude(&cy, i, 0), r2 = r * r, mu = cy.pt[i].param;
    worst_r = fmax(worst_r, fabs(mu + a * r2 - r2 * r2));
    if (i == k || fabs(r2 - a / 2) < 1e-3)
      continue;
    const double radial = exp(2 * r2 * (a - 2 * r2) * T), want = fmax(radial, exp(-0.7 * T));
    worst_mult = fmax(worst_mult, fabs(cy.pt[i].max_mult - want) / want);
    CHECK(cy.pt[i].stable == (i > k));
  }
  CHECK(worst_r < 1e-9);
  CHECK(worst_mult < 1e-6);
  printf("Bautin cycles: worst |mu + a r^2 - r^4| %.2g, worst multiplier (rel) %.2g\n", worst_r,
         worst_mult);

  /* The LP curve in (mu, a), a in [0.4, 1.8]. */
  CHECK_STATUS(shm_cont_lp_curve(ps, BA_MU, -1, 1, BA_A, 0.4, 1.8, cy.x + 3 * k, cy.pt[k].period,
                                 cy.pt[k].param, &opt, &lp, &err),
               SHM_OK);
  printf("Bautin LP curve: %zu points, %s; %ld flow steps\n", lp.n, lp.stop_reason,
         lp.flow_steps);
  CHECK(lp.n > 5);
  CHECK(lp.kind == SHM_BRANCH_LP_CURVE);
  double worst_mu = 0.0, worst_r2 = 0.0, worst_T = 0.0, amin = HUGE_VAL, amax = -HUGE_VAL;
  for (size_t i = 0; i < lp.n; i++) {
    const double mu = lp.pt[i].param, aa = lp.pt[i].param2;
    const double r = shm_branch_amplitude(&lp, i, 0);
    worst_mu = fmax(worst_mu, fabs(mu + aa * aa / 4));
    worst_r2 = fmax(worst_r2, fabs(r * r - aa / 2));
    worst_T = fmax(worst_T, fabs(lp.pt[i].period - T) / T);
    amin = fmin(amin, aa);
    amax = fmax(amax, aa);
  }
  CHECK(worst_mu < 1e-7);
  CHECK(worst_r2 < 1e-6);
  CHECK(worst_T < 1e-9);
  CHECK(lp.pt[0].type == SHM_PT_EP && lp.pt[lp.n - 1].type == SHM_PT_EP);
  CHECK_CLOSE(amin, 0.4, 1e-9, 0);
  CHECK_CLOSE(amax, 1.8, 1e-9, 0);
  printf("Bautin LP curve vs mu = -a^2/4 over a in [%g, %g]: worst |mu + a^2/4| %.2g, "
         "|r^2 - a/2| %.2g, period (rel) %.2g\n",
         amin, amax, worst_mu, worst_r2, worst_T);
  /* Bad input: the start outside the box. */
  CHECK_STATUS(shm_cont_lp_curve(ps, BA_MU, -1, 1, BA_A, 1.5, 1.8, cy.x + 3 * k,
                                 cy.pt[k].period, cy.pt[k].param, &opt, &lp, &err),
               SHM_EINVAL);
  CHECK_CONTAINS(err.msg, "outside the box");
done:
  shm_branch_free(&eq);
  shm_branch_free(&cy);
  shm_branch_free(&lp);
  shm_params_destroy(ps);
}

/* The Hopf speed by bisection on max Re lambda (an independent route). */
static double hopf_speed_bisect(const shm_params *ps, double lo, double hi) {
  const shm_model *m = ps->model;
  double p[SHM_MAX_PARAMS], re[3], im[3];
  const size_t iv = SHM_SOM_V;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    shm_params_eval(ps, 1, &iv, &mid, p);
    shm_linear_eig(m, p, re, im, NULL);
    if (re[0] < 0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void settle(const double *p, double t_end, double *psi_amp, double *omega);

static void test_somieski(void) {
  const shm_model *m = &shm_model_somieski;
  shm_params *ps = shm_params_create(m, NULL);
  shm_error err;
  shm_params_set(ps, "k", -10, "test", &err);
  shm_params_finish(ps, &err);
  shm_cont_options opt;
  shm_cont_options_default(&opt);
  opt.ds = 1;
  opt.ds_max = 5;
  shm_branch eq, cy;
  shm_branch_init(&eq);
  shm_branch_init(&cy);
  CHECK_STATUS(shm_cont_equilibria(ps, SHM_SOM_V, 5, 150, NULL, &opt, &eq, &err), SHM_OK);
  const size_t h = find_type(&eq, SHM_PT_HB, 0);
  CHECK(h != (size_t)-1);
  CHECK(find_type(&eq, SHM_PT_HB, h + 1) == (size_t)-1);
  if (h == (size_t)-1)
    goto done;
  const double Vb = hopf_speed_bisect(ps, 5, 150);
  CHECK_CLOSE(eq.pt[h].param, Vb, 1e-9, 0);
  CHECK(eq.pt[h].l1 < 0); /* supercritical */
  printf("somieski k=-10: HB at V = %.12g (bisection %.12g), omega = %.10g, l1 = %.6g\n",
         eq.pt[h].param, Vb, eq.pt[h].omega, eq.pt[h].l1);

  const double uz[] = {20.6, 30, 50, 80};
  opt.uz = uz;
  opt.n_uz = 4;
  CHECK_STATUS(shm_cont_cycles_from_hopf(ps, SHM_SOM_V, 5, 100, eq.x + h * 3, eq.pt[h].param,
                                         &opt, &cy, &err),
               SHM_OK);
  if (cy.n < 2 || cy.pt[cy.n - 1].type != SHM_PT_EP)
    printf("%s\n", err.msg);
  printf("somieski cycles: %zu points, %s, %ld flow steps\n", cy.n, cy.stop_reason,
         cy.flow_steps);
  CHECK(cy.pt[cy.n - 1].type == SHM_PT_EP);
  CHECK_CLOSE(cy.pt[cy.n - 1].param, 100, 1e-12, 0);
  /* Supercritical: the cycles lie on the unstable side V > V_H and are stable. */
  CHECK(cy.pt[1].param > eq.pt[h].param);
  CHECK(cy.pt[1].stable);
  /* Amplitude law near the Hopf point from l1 and the transversality
   * d Re(lambda)/dV: psi amplitude 2 |q_psi| sqrt(-beta' (V - V_H) / (omega l1)). */
  {
    double p[SHM_MAX_PARAMS], re[3], im[3];
    const size_t iv = SHM_SOM_V;
    const double dv = 1e-4, v1 = eq.pt[h].param + dv, v0 = eq.pt[h].param - dv;
    shm_params_eval(ps, 1, &iv, &v1, p);
    shm_linear_eig(m, p, re, im, NULL);
    const double r1 = re[0];
    shm_params_eval(ps, 1, &iv, &v0, p);
    shm_linear_eig(m, p, re, im, NULL);
    const double beta = (r1 - re[0]) / (2 * dv);
    shm_params_eval(ps, 1, &iv, &eq.pt[h].param, p);
    shm_hopf_info hi;
    shm_hopf_analyse(m, p, eq.x + h * 3, 1, &hi, &err);
    const size_t k = find_type(&cy, SHM_PT_UZ, 0); /* V = 20.6 */
    CHECK(k != (size_t)-1 && fabs(cy.pt[k].param - 20.6) < 1e-9);
    if (k != (size_t)-1) {
      const double qpsi = hypot(hi.q_re[0], hi.q_im[0]);
      const double want = 2 * qpsi * sqrt(-beta * (20.6 - eq.pt[h].param) / (hi.omega * hi.l1));
      const double got = shm_branch_amplitude(&cy, k, 0);
      CHECK_CLOSE(got, want, 2e-2, 0);
      printf("near the Hopf point (V = 20.6): psi_amp %.6g, from l1 %.6g\n", got, want);
    }
  }
  /* The branch against shooting and a settled simulation at the UZ points. */
  for (size_t k = 0; k < cy.n; k++) {
    if (cy.pt[k].type != SHM_PT_UZ || cy.pt[k].param < 25)
      continue;
    const double V = cy.pt[k].param;
    double p[SHM_MAX_PARAMS];
    const size_t iv = SHM_SOM_V;
    shm_params_eval(ps, 1, &iv, &V, p);
    shm_orbit orb;
    const double xg[3] = {cy.x[k * 3] * 1.01, cy.x[k * 3 + 1], cy.x[k * 3 + 2]};
    CHECK_STATUS(shm_orbit_shoot(m, p, xg, cy.pt[k].period * 1.01, NULL, &orb, &err), SHM_OK);
    const double a_c = shm_branch_amplitude(&cy, k, 0), a_s = shm_orbit_amplitude(&orb, 0);
    const double al_c = shm_branch_amplitude(&cy, k, 3), al_s = shm_orbit_amplitude(&orb, 3);
    CHECK_CLOSE(a_c, a_s, 1e-7, 0);
    CHECK_CLOSE(al_c, al_s, 1e-7, 0);
    CHECK_CLOSE(cy.pt[k].omega, 2 * M_PI / orb.T, 1e-9, 0);
    CHECK(cy.pt[k].stable == orb.floquet.stable);
    printf("V = %g: continuation psi_amp %.12g alpha_amp %.12g omega %.12g | shooting %.12g "
           "%.12g %.12g\n",
           V, a_c, al_c, cy.pt[k].omega, a_s, al_s, 2 * M_PI / orb.T);
    if (V == 50) {
      double psi_amp, omega;
      settle(p, 6.0, &psi_amp, &omega);
      CHECK_CLOSE(a_c, psi_amp, 1e-5, 0);
      CHECK_CLOSE(cy.pt[k].omega, omega, 1e-6, 0);
      printf("V = 50: simulation psi_amp %.12g omega %.12g\n", psi_amp, omega);
    }
  }
done:
  shm_branch_free(&eq);
  shm_branch_free(&cy);
  shm_params_destroy(ps);
}

static void psi_events(double t, const double *x, double *g, void *user) {
  (void)t;
  (void)user;
  g[0] = x[1];
}

/* Long simulation with plain ode.h; psi extrema and period from events. */
static void settle(const double *p, double t_end, double *psi_amp, double *omega) {
  shm_model_ctx mc = {&shm_model_somieski, p, 0u, 0};
  shm_system sys;
  shm_model_system(&mc, &sys);
  shm_ode_options o;
  shm_ode_options_default(&o);
  o.rtol = 1e-11;
  o.atol = 1e-13;
  shm_ode *ode = shm_ode_create(NULL, &sys, &o, NULL);
  shm_ode_set_events(ode, 1, psi_events, NULL, NULL, &ode_err);
  double x[3] = {0.01, 0, 0}, t_max[2] = {0, 0}, psi_max = 0, psi_min = 0;
  shm_ode_init(ode, 0, x, t_end, &ode_err);
  shm_ode_event ev;
  while (shm_ode_advance(ode, t_end, x, &ev, &ode_err) == SHM_EEVENT) {
    if (ev.direction < 0) {
      t_max[0] = t_max[1];
      t_max[1] = ev.t;
      psi_max = x[0];
    } else {
      psi_min = x[0];
    }
  }
  shm_ode_destroy(ode);
  *psi_amp = 0.5 * (psi_max - psi_min);
  *omega = 2 * M_PI / (t_max[1] - t_max[0]);
}

/* max Re lambda of somieski at (V, k). */
static double max_re_at(const shm_params *ps, double V, double k) {
  double p[SHM_MAX_PARAMS], re[3], im[3];
  const size_t idx[2] = {SHM_SOM_V, SHM_SOM_K};
  const double val[2] = {V, k};
  shm_params_eval(ps, 2, idx, val, p);
  shm_linear_eig(ps->model, p, re, im, NULL);
  return re[0];
}

/* The Hopf curve in (V, k) against the sign change of max Re lambda in k at
 * each of its V values (bisection on eigenvalues only; in k because the
 * boundary turns in V: at k near -49.8 two critical speeds merge). */
static void test_hopf_curve(void) {
  const shm_model *m = &shm_model_somieski;
  shm_params *ps = shm_params_create(m, NULL);
  shm_error err;
  shm_params_set(ps, "k", -10, "test", &err);
  shm_params_finish(ps, &err);
  shm_cont_options opt;
  shm_cont_options_default(&opt);
  opt.ds = 1;
  opt.ds_max = 5;
  shm_branch eq, hc;
  shm_branch_init(&eq);
  shm_branch_init(&hc);
  shm_cont_equilibria(ps, SHM_SOM_V, 5, 150, NULL, &opt, &eq, &err);
  const size_t h = find_type(&eq, SHM_PT_HB, 0);
  CHECK(h != (size_t)-1);
  if (h == (size_t)-1)
    return;
  CHECK_STATUS(shm_cont_hopf_curve(ps, SHM_SOM_V, 5, 150, SHM_SOM_K, -60, 0, eq.x + 3 * h,
                                   eq.pt[h].param, &opt, &hc, &err),
               SHM_OK);
  printf("Hopf curve: %zu points, %s\n", hc.n, hc.stop_reason);
  CHECK(hc.n > 10);
  CHECK(hc.pt[0].type == SHM_PT_EP && hc.pt[hc.n - 1].type == SHM_PT_EP);
  double worst = 0.0, kmin = 0.0, vkmin = 0.0;
  size_t checked = 0;
  for (size_t i = 0; i < hc.n; i++) {
    const double V = hc.pt[i].param, k = hc.pt[i].param2;
    double a = k - 1, b = k + 1;
    const double ra = max_re_at(ps, V, a), rb = max_re_at(ps, V, b);
    if ((ra < 0) == (rb < 0))
      continue;
    for (int it = 0; it < 200 && b - a > 1e-14 * fabs(k) + 1e-15; it++) {
      const double mid = 0.5 * (a + b);
      if ((max_re_at(ps, V, mid) < 0) == (ra < 0))
        a = mid;
      else
        b = mid;
    }
    worst = fmax(worst, fabs(0.5 * (a + b) - k) / fmax(fabs(k), 1.0));
    checked++;
    if (k < kmin) {
      kmin = k;
      vkmin = V;
    }
  }
  CHECK(checked == hc.n);
  CHECK(worst < 1e-8);
  /* The start, the Hopf point of the one-parameter run at k = -10, is a
   * point of the curve. */
  size_t at_start = 0;
  for (size_t i = 0; i < hc.n; i++)
    if (fabs(hc.pt[i].param2 + 10) <= 1e-12 && fabs(hc.pt[i].param - eq.pt[h].param) <= 1e-9)
      at_start++;
  CHECK(at_start == 1);
  printf("Hopf curve vs eigenvalue bisection in k at %zu points: worst difference %.2g; ends "
         "(V, k) = (%g, %g) and (%g, %g); most damping needed k = %.6g at V = %.6g\n",
         checked, worst, hc.pt[0].param, hc.pt[0].param2, hc.pt[hc.n - 1].param,
         hc.pt[hc.n - 1].param2, kmin, vkmin);
  shm_branch_free(&eq);
  shm_branch_free(&hc);
  shm_params_destroy(ps);
}

int main(void) {
  test_normal_form();
  test_bautin_fold();
  test_somieski();
  test_hopf_curve();
  return check_summary("test_continuation");
}
