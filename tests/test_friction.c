/* test_friction.c: dry (Coulomb) friction in the torsional bearing of the
 * somieski gear (docs/model.md s. 6, docs/friction.md).
 *
 * Independent references:
 *  - the 1-DOF oscillator with Coulomb friction (Fz = 0 decouples the tyre,
 *    k = kappa = 0): each half cycle is a harmonic swing of period
 *    pi sqrt(Iz/|c|) about the shifted centre -M5/c, so the turning points
 *    fall by 2 Md/|c| per half cycle, and the gear sticks at the first
 *    turning point with |c psi| <= Md (computed here by that recursion);
 *  - sticking of the full gear: in stick psi' = psi'' = 0 and
 *    y1' = V psi - (V/sigma) y1, so y1 = sigma psi0 (1 - exp(-V t/sigma)) in
 *    closed form, and the gear slips when c psi0 + Mz - e Fy (tyre laws of
 *    docs/model.md s. 1 written out here) reaches -Md;
 *  - the inner (unstable) describing-function cycle against the Hurwitz
 *    condition of docs/model.md s. 2: the relay adds -4 Md/(pi A) to the damping
 *    k per unit psi_dot, so at the cycle k - 4 Md/(pi A) = k*, the damping at
 *    which the frictionless linearisation has its Hopf pair (a2 a1 = a0,
 *    solved here as a quadratic in c2), and psi_amp = A/omega*, omega*^2 = a1;
 *  - the three methods against each other: describing function, shooting
 *    (with Floquet multipliers), continuation and simulation;
 *  - Md = 0 against the same model without the friction switching functions
 *    and modes (bit for bit). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "shimmy/continuation.h"
#include "shimmy/settle.h"
#include "shimmy/shimmy.h"
#include "shimmy/somieski.h"

static const shm_model *M = &shm_model_somieski;

static shm_params *params_with(const char *const *set, size_t n) {
  shm_params *ps = shm_params_create(M, NULL);
  for (size_t i = 0; i < n; i++)
    CHECK_STATUS(shm_params_assign(ps, set[i], "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  return ps;
}

/* ---- samples of a simulation ------------------------------------------- */
#define MAX_SAMPLES 20000
typedef struct {
  size_t n;
  double t[MAX_SAMPLES], x[MAX_SAMPLES][3];
} samples;

static int keep(double t, const double *x, const double *y, void *user) {
  (void)y;
  samples *s = user;
  if (s->n < MAX_SAMPLES) {
    s->t[s->n] = t;
    memcpy(s->x[s->n], x, 3 * sizeof *x);
    s->n++;
  }
  return 0;
}

static shm_ode_options tight(void) {
  shm_ode_options o;
  shm_ode_options_default(&o);
  o.rtol = 1e-11;
  o.atol = 1e-14;
  return o;
}

/* ---- 1. the 1-DOF stick-slip oscillator: closed-form decrement --------- */
static void test_one_dof(void) {
  const double Md = 83.7, c = -1.23e5, Iz = 1.37, psi0 = 0.0117;
  const char *set[] = {"Md=83.7", "c=-1.23e5", "Iz=1.37", "Fz=0", "kappa=0", "k=0"};
  shm_params *ps = params_with(set, 6);
  const double half = M_PI * sqrt(Iz / fabs(c));
  /* The turning points by the recursion psi_{k+1} = 2 psi_c - psi_k, psi_c =
   * Md/|c| sign(psi_k), until |c psi_k| <= Md. */
  double turn[64];
  size_t nturn = 0;
  turn[nturn++] = psi0;
  while (fabs(c * turn[nturn - 1]) > Md && nturn < 64) {
    const double pk = turn[nturn - 1];
    turn[nturn] = 2.0 * copysign(Md / fabs(c), pk) - pk;
    nturn++;
  }
  CHECK(nturn == 10); /* nine half swings, then it sticks */
  /* Sample exactly at the half periods (dense output) and in between. */
  static samples s;
  s.n = 0;
  const double x0[3] = {psi0, 0.0, 0.0};
  const shm_ode_options o = tight();
  const double dt = half / 8.0, t_end = half * (double)(nturn + 3);
  CHECK_STATUS(shm_simulate(M, ps->value, NULL, &o, x0, t_end, dt, keep, &s, NULL, NULL), SHM_OK);
  size_t checked = 0, stuck = 0;
  for (size_t i = 0; i < s.n; i++) {
    const double k = s.t[i] / half;
    const size_t kr = (size_t)floor(k + 0.5);
    if (fabs(k - (double)kr) < 1e-9 && kr < nturn) { /* a turning point */
      CHECK_CLOSE(s.x[i][0], turn[kr], 0, 1e-9);
      CHECK_CLOSE(s.x[i][1], 0.0, 0, 1e-6); /* rad/s, vs peaks of ~37 */
      checked++;
    }
    if (s.t[i] > half * ((double)nturn - 1) + 1e-9) { /* stuck: exactly at rest */
      CHECK(s.x[i][1] == 0.0);
      CHECK_CLOSE(s.x[i][0], turn[nturn - 1], 0, 1e-9);
      stuck++;
    }
  }
  CHECK(checked == nturn);
  CHECK(stuck >= 20);
  printf("1-DOF Coulomb oscillator: %zu turning points psi_k = psi_{k-1} -+ 2 Md/|c| to 1e-9 rad, "
         "stuck at %.6g rad (|c psi| = %.4g <= Md = %g)\n",
         checked, turn[nturn - 1], fabs(c * turn[nturn - 1]), Md);
  shm_params_destroy(ps);
}

/* ---- 2. sticking of the full gear, and leaving stick --------------------- */
/* M_other in stick, closed form: c psi0 + Fz [cMa (ag/pi) sin(pi a/ag) - e cFa a],
 * a = atan(y1/sigma), y1 = sigma psi0 (1 - exp(-V t/sigma)) (|a| < delta here). */
static double m_other_stick(const double *p, double psi0, double t) {
  const double sg = p[SHM_SOM_SIGMA], V = p[SHM_SOM_V], ag = p[SHM_SOM_ALPHA_G];
  const double y1 = sg * psi0 * (1.0 - exp(-V * t / sg)), a = atan(y1 / sg);
  return p[SHM_SOM_C] * psi0 +
         p[SHM_SOM_FZ] * (p[SHM_SOM_CMA] * (ag / M_PI) * sin(M_PI * a / ag) -
                          p[SHM_SOM_E] * p[SHM_SOM_CFA] * a);
}

static void test_stick(void) {
  const char *set[] = {"Md=50"};
  shm_params *ps = params_with(set, 1);
  const double *p = ps->value;
  const shm_ode_options o = tight();
  static samples s;
  /* (a) |M_other| stays below Md: the gear never moves. */
  {
    const double psi0 = 2.385e-4;
    CHECK(fabs(m_other_stick(p, psi0, 1e3)) < 50.0);
    const double x0[3] = {psi0, 0.0, 0.0};
    s.n = 0;
    CHECK_STATUS(shm_simulate(M, p, NULL, &o, x0, 0.2, 1e-3, keep, &s, NULL, NULL), SHM_OK);
    int still = 1;
    double y1_err = 0.0;
    for (size_t i = 0; i < s.n; i++) {
      still &= s.x[i][0] == psi0 && s.x[i][1] == 0.0;
      const double y1 = p[SHM_SOM_SIGMA] * psi0 * (1 - exp(-p[SHM_SOM_V] * s.t[i] / p[SHM_SOM_SIGMA]));
      y1_err = fmax(y1_err, fabs(s.x[i][2] - y1));
      CHECK(fabs(shm_somieski_moment_other(p, s.x[i])) < 50.0);
    }
    CHECK(still);
    CHECK(y1_err < 1e-12);
    /* settle: it comes to rest (decayed), at the stick point */
    shm_settle_options so;
    shm_settle_options_default(M, &so);
    so.t_max = 2.0;
    shm_settle_result r;
    CHECK_STATUS(shm_settle(M, p, NULL, NULL, &so, x0, &r, NULL), SHM_OK);
    CHECK(r.outcome == SHM_SETTLE_DECAYED && r.t_end < 1.0);
    CHECK(r.x_final[0] == psi0 && r.x_final[1] == 0.0);
  }
  /* (b) M_other grows through -Md as the tyre deflects: slip at the closed-form time. */
  {
    const double psi0 = 4.5e-4;
    CHECK(fabs(m_other_stick(p, psi0, 0.0)) < 50.0 && fabs(m_other_stick(p, psi0, 1e3)) > 50.0);
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 200; it++) {
      const double mid = 0.5 * (lo + hi);
      if (fabs(m_other_stick(p, psi0, mid)) < 50.0)
        lo = mid;
      else
        hi = mid;
    }
    const double t_slip = 0.5 * (lo + hi);
    const double x0[3] = {psi0, 0.0, 0.0};
    const double dt = 1e-6;
    s.n = 0;
    CHECK_STATUS(shm_simulate(M, p, NULL, &o, x0, t_slip + 200 * dt, dt, keep, &s, NULL, NULL),
                 SHM_OK);
    size_t first = s.n;
    for (size_t i = 0; i < s.n && first == s.n; i++)
      if (s.x[i][1] != 0.0)
        first = i;
    CHECK(first < s.n);
    if (first < s.n) {
      CHECK(s.t[first - 1] <= t_slip + 1e-9 && s.t[first] >= t_slip - 1e-9);
      CHECK(s.x[first][1] < 0.0); /* in the direction of M_other < 0 */
      for (size_t i = 0; i < first; i++)
        CHECK(s.x[i][0] == psi0 && s.x[i][1] == 0.0);
      printf("stick of the full gear: psi = %g held exactly (psi_dot = 0) until M_other = -Md at "
             "t = %.9f s (closed form %.9f s)\n",
             psi0, s.t[first - 1], t_slip);
    }
  }
  shm_params_destroy(ps);
}

/* ---- 3. Md = 0: the model without friction, bit for bit ----------------- */
static void plain_switching(double t, const double *x, const double *p, unsigned mode, double *g,
                            void *user) {
  double g6[6];
  shm_model_somieski.switching(t, x, p, mode, g6, user);
  memcpy(g, g6, 4 * sizeof *g);
}

static void test_md_zero(void) {
  shm_params *ps = params_with(NULL, 0);
  const double *p = ps->value;
  CHECK(p[SHM_SOM_MD] == 0.0);
  double x[3] = {0.2, -31.4, 0.01}, g[6];
  CHECK(M->mode_at(0.0, x, p, 0u, (size_t)-1, M->user) == SHM_SOM_FREE);
  CHECK(M->mode_at(0.0, x, p, 0u, 4, M->user) == SHM_SOM_FREE);
  M->switching(0.0, x, p, 0u, g, M->user);
  CHECK(g[4] == 1.0 && g[5] == 1.0);
  shm_model plain = *M; /* the model as before: four kinks, no modes */
  plain.n_switch = 4;
  plain.switching = plain_switching;
  plain.mode_at = NULL;
  static samples a, b;
  a.n = b.n = 0;
  const double x0[3] = {0.01, 0.0, 0.0};
  CHECK_STATUS(shm_simulate(M, p, NULL, NULL, x0, 0.5, 1e-3, keep, &a, NULL, NULL), SHM_OK);
  CHECK_STATUS(shm_simulate(&plain, p, NULL, NULL, x0, 0.5, 1e-3, keep, &b, NULL, NULL), SHM_OK);
  int same = a.n == b.n;
  for (size_t i = 0; same && i < a.n; i++)
    same = memcmp(a.x[i], b.x[i], sizeof a.x[i]) == 0;
  CHECK(same);
  shm_params_destroy(ps);
}

/* ---- 4. the saltation matrix at slip reversals --------------------------- */
static void test_monodromy(void) {
  const char *set[] = {"Md=10"};
  shm_params *ps = params_with(set, 1);
  const shm_ode_options o = tight();
  shm_flow *fl = shm_flow_create(M, NULL, &o, NULL);
  const double x0[3] = {9.5e-4, 0.31, -5.5e-5}, T = 0.0192;
  double xT[3], Mv[9];
  shm_flow_want w = {0};
  w.M = Mv;
  CHECK_STATUS(shm_flow_run(fl, ps->value, x0, T, xT, &w, NULL), SHM_OK);
  shm_ode_stats st;
  shm_flow_stats(fl, &st);
  CHECK(st.switches >= 2); /* two reversals psi_dot = 0 */
  double worst = 0.0;
  for (int j = 0; j < 3; j++) {
    const double h = 1e-7 * fmax(1e-3, fabs(x0[j]));
    double xp[3], xm[3], a[3], b[3];
    memcpy(xp, x0, sizeof xp);
    memcpy(xm, x0, sizeof xm);
    xp[j] += h;
    xm[j] -= h;
    CHECK_STATUS(shm_flow_run(fl, ps->value, xp, T, a, NULL, NULL), SHM_OK);
    CHECK_STATUS(shm_flow_run(fl, ps->value, xm, T, b, NULL, NULL), SHM_OK);
    for (int i = 0; i < 3; i++) {
      const double fd = (a[i] - b[i]) / (2 * h);
      worst = fmax(worst, fabs(Mv[i * 3 + j] - fd) / (1.0 + fabs(fd)));
    }
  }
  CHECK(worst < 1e-4);
  printf("monodromy with saltation at two slip reversals vs finite differences: %.2g\n", worst);
  shm_flow_destroy(fl);
  shm_params_destroy(ps);
}

/* ---- 5. the two cycles by every method ----------------------------------- */
/* k* where the frictionless linearisation at V has its Hopf pair: the
 * Hurwitz condition a2 a1 = a0 of docs/model.md s. 2 as a quadratic in c2. */
static void hopf_damping(const double *p, double *k_star, double *omega_star) {
  const double V = p[SHM_SOM_V], Iz = p[SHM_SOM_IZ], sg = p[SHM_SOM_SIGMA];
  const double c1 = p[SHM_SOM_C] / Iz;
  const double c3 = (p[SHM_SOM_CMA] - p[SHM_SOM_E] * p[SHM_SOM_CFA]) * p[SHM_SOM_FZ] / (Iz * sg);
  const double c4 = p[SHM_SOM_E] - p[SHM_SOM_A], c5 = -V / sg;
  /* -(c2 + c5)(c2 c5 - c1 - c3 c4) - (c1 c5 - V c3) = 0:
   * -c5 c2^2 + (c1 + c3 c4 - c5^2) c2 + (c5 (c1 + c3 c4) - c1 c5 + V c3) = 0 */
  const double qa = -c5, qb = c1 + c3 * c4 - c5 * c5, qc = c5 * c3 * c4 + V * c3;
  const double disc = sqrt(qb * qb - 4 * qa * qc);
  const double r1 = (-qb + disc) / (2 * qa), r2 = (-qb - disc) / (2 * qa);
  const double c2 = fabs(r1) < fabs(r2) ? r1 : r2; /* the small-damping root */
  *k_star = (c2 - p[SHM_SOM_KAPPA] / (Iz * V)) * Iz;
  *omega_star = sqrt(c2 * c5 - c1 - c3 * c4);
}

static void test_cycles(double Md) {
  char md[32];
  snprintf(md, sizeof md, "Md=%g", Md);
  const char *set[] = {md};
  shm_params *ps = params_with(set, 1);
  const double *p = ps->value;
  /* Describing function: an inner unstable and an outer stable cycle. */
  shm_hb_cycle cyc[8];
  size_t nc = 0;
  CHECK_STATUS(shm_hb_solve(M, p, NULL, cyc, 8, &nc, NULL), SHM_OK);
  CHECK(nc == 2);
  if (nc != 2) {
    shm_params_destroy(ps);
    return;
  }
  CHECK(cyc[0].stable == 0 && cyc[1].stable == 1);
  double ks, ws;
  hopf_damping(p, &ks, &ws);
  const double A_closed = 4 * Md / (M_PI * (p[SHM_SOM_K] - ks)); /* psi_dot amplitude */
  CHECK_CLOSE(cyc[0].input_amp[1], A_closed, 2e-3, 0);
  CHECK_CLOSE(cyc[0].state_amp[SHM_SOM_PSI], A_closed / ws, 2e-3, 0);
  CHECK_CLOSE(cyc[0].omega, ws, 1e-3, 0);
  /* Shooting from the predicted motions. */
  shm_orbit_options oo;
  shm_orbit_options_default(&oo);
  static shm_orbit in, out;
  double x[3];
  shm_hb_cycle_state(&cyc[0], M_PI / 4 - cyc[0].state_phase[0], x);
  CHECK_STATUS(shm_orbit_shoot(M, p, x, 2 * M_PI / cyc[0].omega, &oo, &in, NULL), SHM_OK);
  shm_hb_cycle_state(&cyc[1], M_PI / 4 - cyc[1].state_phase[0], x);
  CHECK_STATUS(shm_orbit_shoot(M, p, x, 2 * M_PI / cyc[1].omega, &oo, &out, NULL), SHM_OK);
  const double a_in = shm_orbit_amplitude(&in, SHM_SOM_PSI);
  const double a_out = shm_orbit_amplitude(&out, SHM_SOM_PSI);
  /* the inner one: one multiplier outside the unit circle */
  size_t outside = 0;
  for (size_t i = 0; i < in.floquet.n; i++)
    outside += i != in.floquet.trivial && hypot(in.floquet.re[i], in.floquet.im[i]) > 1.0;
  CHECK(outside == 1 && !in.floquet.stable && in.floquet.trivial_dev < 1e-6);
  CHECK(out.floquet.stable && out.floquet.trivial_dev < 1e-6);
  CHECK_CLOSE(cyc[0].state_amp[SHM_SOM_PSI], a_in, 1e-2, 0);
  CHECK_CLOSE(cyc[1].state_amp[SHM_SOM_PSI], a_out, 2e-2, 0);
  /* Simulation: inside the inner cycle it dies out (sticks), outside it grows
   * to the outer cycle, which matches shooting. */
  shm_settle_options so;
  shm_settle_options_default(M, &so);
  so.t_max = 10.0;
  shm_settle_result r_in, r_out;
  double xs[3];
  for (int i = 0; i < 3; i++)
    xs[i] = 0.95 * in.x0[i];
  CHECK_STATUS(shm_settle(M, p, NULL, NULL, &so, xs, &r_in, NULL), SHM_OK);
  CHECK(r_in.outcome == SHM_SETTLE_DECAYED);
  CHECK(r_in.x_final[1] == 0.0 && fabs(shm_somieski_moment_other(p, r_in.x_final)) <= Md);
  for (int i = 0; i < 3; i++)
    xs[i] = 1.05 * in.x0[i];
  CHECK_STATUS(shm_settle(M, p, NULL, NULL, &so, xs, &r_out, NULL), SHM_OK);
  CHECK(r_out.outcome == SHM_SETTLE_CYCLE);
  CHECK_CLOSE(r_out.psi_amp, a_out, 1e-5, 0);
  CHECK_CLOSE(2 * M_PI / r_out.omega, out.T, 1e-6, 0);
  printf("Md = %g N m, V = 50 m/s, k = -10: inner psi_amp DF %.6g, closed form %.6g, shooting "
         "%.6g (multiplier %.5g); outer DF %.6g, shooting %.6g, simulation %.6g; from 0.95 x "
         "inner: stuck at psi = %.3g rad, from 1.05 x: outer cycle\n",
         Md, cyc[0].state_amp[0], A_closed / ws, a_in, in.floquet.max_abs, cyc[1].state_amp[0],
         a_out, r_out.psi_amp, r_in.x_final[0]);
  /* Continuation through the inner cycle: a fold (LP) joins it to the outer
   * one; the outer branch at V = 50 (UZ) is the shot outer cycle. */
  shm_cont_options co;
  shm_cont_options_default(&co);
  co.ds = 1.0;
  co.ds_max = 5.0;
  const double uz[1] = {50.0};
  co.uz = uz;
  co.n_uz = 1;
  shm_branch br;
  shm_branch_init(&br);
  CHECK_STATUS(shm_cont_cycles_from_orbit(ps, SHM_SOM_V, 15.0, 60.0, in.x0, in.T, 50.0, &co, &br,
                                          NULL),
               SHM_OK);
  size_t n_lp = 0, n_uz_out = 0;
  double v_lp = NAN;
  for (size_t k = 0; k < br.n; k++) {
    if (br.pt[k].type == SHM_PT_LP) {
      n_lp++;
      v_lp = br.pt[k].param;
      CHECK(fabs(br.pt[k].max_mult - 1.0) < 1e-3);
    }
    if (br.pt[k].type == SHM_PT_UZ && br.pt[k].stable) {
      n_uz_out++;
      CHECK_CLOSE(shm_branch_amplitude(&br, k, SHM_SOM_PSI), a_out, 1e-6, 0);
    }
    if (fabs(br.pt[k].param - 50.0) < 1e-12 && !br.pt[k].stable)
      CHECK_CLOSE(shm_branch_amplitude(&br, k, SHM_SOM_PSI), a_in, 1e-6, 0);
  }
  CHECK(n_lp == 1 && n_uz_out == 1);
  /* the fold lies above the frictionless Hopf speed */
  double re[3], im[3];
  double pl[SHM_MAX_PARAMS];
  size_t iv = SHM_SOM_V;
  shm_params_eval(ps, 1, &iv, &v_lp, pl);
  CHECK_STATUS(shm_linear_eig(M, pl, re, im, NULL), SHM_OK);
  CHECK(fmax(re[0], fmax(re[1], re[2])) > 0.0);
  printf("  continuation: fold of cycles (LP) at V = %.6g m/s, multiplier 1 there; outer cycle "
         "at V = 50 on the same branch\n",
         v_lp);
  shm_branch_free(&br);
  shm_params_destroy(ps);
}

/* ---- 6. eig: the linearisation without friction ------------------------- */
static void test_eig(void) {
  const char *set[] = {"Md=20"};
  shm_params *pf = params_with(set, 1), *p0 = params_with(NULL, 0);
  double r1[3], i1[3], r0[3], i0[3];
  CHECK_STATUS(shm_linear_eig(M, pf->value, r1, i1, NULL), SHM_OK);
  CHECK_STATUS(shm_linear_eig(M, p0->value, r0, i0, NULL), SHM_OK);
  for (int i = 0; i < 3; i++)
    CHECK(r1[i] == r0[i] && i1[i] == i0[i]);
  shm_params_destroy(pf);
  shm_params_destroy(p0);
}

/* ---- 7. bad input -------------------------------------------------------- */
static void test_bad(void) {
  shm_params *ps = shm_params_create(M, NULL);
  shm_error err;
  CHECK_STATUS(shm_params_set(ps, "Md", -1.0, "test", &err), SHM_ERANGE);
  CHECK_CONTAINS(err.msg, "Md must be >= 0");
  shm_params_destroy(ps);
}

int main(void) {
  test_one_dof();
  test_stick();
  test_md_zero();
  test_monodromy();
  test_cycles(10.0);
  test_cycles(20.0);
  test_eig();
  test_bad();
  return check_summary("test_friction");
}
