/* test_gear5d.c: the 5-state torsion/lateral-bending gear (docs/model.md s. 7)
 * against values computed independently: a pure-Python transcription of the
 * equations of docs/model.md s. 7 (recorded below), central differences for the
 * Jacobian, and the reduction to the somieski model at zero rake angle with
 * the lateral bending frozen. */
#include <math.h>

#include "check.h"
#include "shimmy/df.h"
#include "shimmy/shimmy.h"

/* Defaults (demo 5d.f) with V = 62.5 m/s and side-force scale s = 0.8. */
static shm_params *make_params(void) {
  shm_params *ps = shm_params_create(shm_model_find("gear5d"), NULL);
  CHECK_STATUS(shm_params_set(ps, "V", 62.5, "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_set(ps, "Fy_s", 0.8, "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  return ps;
}

/* The hand values (python3, /tmp/g5/hand.py: docs/model.md s. 7 transcribed
 * term by term): e_eff, f(x) and (alpha, Fy, Mz) at two states, inside and
 * beyond alpha_g. */
static void test_rhs(const shm_model *m, const double *p) {
  CHECK_CLOSE(shm_gear5d_e_eff(p), 0.2606142675367068, 1e-15, 0);
  static const double x[2][5] = {{0.02385, -1.5, 0.0031, 0.27, 0.004},
                                 {-0.1, 3.7, -0.0042, -0.41, 0.071}};
  static const double fx[2][5] = {
      {-1.5, -88.3699335022832, 0.27, -34.065178266781565, 1.0504468976632937},
      {3.7, 219.76104017386493, -0.41, -90.64863697817029, -21.210634034633443}};
  static const double yx[2][3] = {{0.013332543294145679, 4449.61213406476, -792.2960443064577},
                                  {0.23239081505172346, 27628.26452660058, 0.0}};
  for (int c = 0; c < 2; c++) {
    double f[5], y[3];
    CHECK_STATUS(m->rhs(0.0, x[c], f, p, 0, m->user), 0);
    m->output(0.0, x[c], p, 0, y, m->user);
    for (int i = 0; i < 5; i++)
      CHECK_CLOSE(f[i], fx[c][i], 1e-12, 1e-12);
    for (int i = 0; i < 3; i++)
      CHECK_CLOSE(y[i], yx[c][i], 1e-12, 1e-12);
  }
  /* The origin is an equilibrium for every rake angle. */
  double x0[5], f0[5];
  CHECK_STATUS(shm_model_equilibrium(m, p, x0), 0);
  m->rhs(0.0, x0, f0, p, 0, m->user);
  for (int i = 0; i < 5; i++)
    CHECK_CLOSE(f0[i], 0.0, 0, 0);
}

static void test_jacobian(const shm_model *m, const double *p) {
  /* Analytic against central differences, away from the kink |alpha| = alpha_g. */
  static const double states[4][5] = {{0.02385, -1.5, 0.0031, 0.27, 0.004},
                                      {-0.1, 3.7, -0.0042, -0.41, 0.071},
                                      {0.31, 12.0, 0.02, -1.3, -0.02},
                                      {0, 0, 0, 0, 0}};
  for (int c = 0; c < 4; c++) {
    double Ja[25], Jf[25];
    CHECK_STATUS(shm_jacobian(m, p, 0.0, states[c], 0, Ja, NULL), SHM_OK);
    CHECK_STATUS(shm_jacobian_fd(m, p, 0.0, states[c], 0, Jf, NULL), SHM_OK);
    for (int i = 0; i < 25; i++)
      CHECK_CLOSE(Ja[i], Jf[i], 1e-7, 1e-7 * 5e3);
  }
}

/* Somieski's parameters that correspond to gear5d's p at phi = 0. Mapping
 * (somieski writes every moment with "+" and negative coefficients; gear5d
 * with "-" and positive magnitudes):
 *   c = -c_psi, k = -k_psi, kappa_som = -kappa (cos(phi) = 1),
 *   cMa_som = -cMa (both restore), cFa = s B (the slope of s atan(B tan a)
 *   cos(C atan(B tan a)) at a = 0), e = e_eff = e at phi = 0, and V, a, Iz,
 *   Fz, sigma, alpha_g as they are. delta (Somieski's side-force limit) does
 *   not enter the linearisation at the origin. kappa is set explicitly so
 *   that it is not derived from a, cFa and Fz. */
static shm_params *somieski_of(const double *p) {
  shm_params *ps = shm_params_create(shm_model_find("somieski"), NULL);
  const struct {
    const char *name;
    double value;
  } map[] = {{"V", p[SHM_G5_V]},
             {"a", p[SHM_G5_A]},
             {"e", p[SHM_G5_E]},
             {"Iz", p[SHM_G5_IZ]},
             {"Fz", p[SHM_G5_FZ]},
             {"c", -p[SHM_G5_CPSI]},
             {"cFa", p[SHM_G5_FYS] * p[SHM_G5_FYB]},
             {"cMa", -p[SHM_G5_CMA]},
             {"k", -p[SHM_G5_KPSI]},
             {"kappa", -p[SHM_G5_KAPPA]},
             {"sigma", p[SHM_G5_SIGMA]},
             {"alpha_g", p[SHM_G5_ALPHA_G] * 180.0 / M_PI}};
  for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
    CHECK_STATUS(shm_params_set(ps, map[i].name, map[i].value, "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  return ps;
}

static void test_reduces_to_somieski(const shm_model *m, shm_params *ps) {
  const shm_model *ms = shm_model_find("somieski");
  CHECK_STATUS(shm_params_set(ps, "phi", 0.0, "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_set(ps, "e", 0.1385, "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  const double *p = ps->value;
  CHECK_CLOSE(shm_gear5d_e_eff(p), 0.1385, 1e-15, 0);
  shm_params *pss = somieski_of(p);
  /* (1) The (psi, psi_dot, lambda) block of the Jacobian at the origin is
   * somieski's matrix A of eq. 12, and with phi = 0 the torsion and tyre rows
   * depend on the bending only through delta_dot in lambda' (L delta_dot):
   * with delta frozen the block is the whole linearisation. */
  double J[25], A[9];
  const double x0[5] = {0, 0, 0, 0, 0}, y0[3] = {0, 0, 0};
  CHECK_STATUS(shm_jacobian(m, p, 0.0, x0, 0, J, NULL), SHM_OK);
  CHECK_STATUS(shm_jacobian(ms, pss->value, 0.0, y0, 0, A, NULL), SHM_OK);
  const int sub[3] = {SHM_G5_PSI, SHM_G5_PSI_DOT, SHM_G5_LAMBDA};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      CHECK_CLOSE(J[sub[i] * 5 + sub[j]], A[i * 3 + j], 1e-14, 1e-12);
  CHECK_CLOSE(J[SHM_G5_PSI_DOT * 5 + SHM_G5_DELTA], 0.0, 0, 0);
  CHECK_CLOSE(J[SHM_G5_PSI_DOT * 5 + SHM_G5_DELTA_DOT], 0.0, 0, 0);
  CHECK_CLOSE(J[SHM_G5_LAMBDA * 5 + SHM_G5_DELTA], 0.0, 0, 0);
  CHECK_CLOSE(J[SHM_G5_LAMBDA * 5 + SHM_G5_DELTA_DOT], p[SHM_G5_L], 1e-15, 0);
  /* And A itself by hand (eq. 12): c1 = -3e5/100, c2 = -(110 + 570/62.5)/100,
   * c3 = (-1 - 0.1385*5.6) 6e4/(100*0.3), c4 = 0.1385 - 0.1, c5 = -62.5/0.3. */
  CHECK_CLOSE(A[3], -3000.0, 1e-15, 0);
  CHECK_CLOSE(A[4], -1.1912, 1e-14, 0);
  CHECK_CLOSE(A[5], -3551.2, 1e-13, 0);
  CHECK_CLOSE(A[7], 0.0385, 1e-13, 0);
  CHECK_CLOSE(A[8], -62.5 / 0.3, 1e-15, 0);
  /* (2) Frozen by stiffness: with c_delta = 1e13 N m/rad the bending mode is
   * at sqrt(1e13/600) = 1.3e5 rad/s and the three slow eigenvalues tend to
   * somieski's. The bending follows the tyre quasi-statically,
   * delta ~ -Fz cFa L alpha/c_delta, and feeds back through L delta_dot in
   * lambda': a relative shift ~ L^2 Fz cFa |lambda_i|/(sigma c_delta), 7e-7 for
   * the real root at -212/s (7e-6 was seen at c_delta = 1e12: O(1/c_delta)). */
  CHECK_STATUS(shm_params_set(ps, "c_delta", 1e13, "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_set(ps, "k_delta", 1e6, "test", NULL), SHM_OK);
  CHECK_STATUS(shm_params_finish(ps, NULL), SHM_OK);
  double re5[5], im5[5], re3[3], im3[3];
  CHECK_STATUS(shm_linear_eig(m, ps->value, re5, im5, NULL), SHM_OK);
  CHECK_STATUS(shm_linear_eig(ms, pss->value, re3, im3, NULL), SHM_OK);
  /* the bending pair is the one at |im| > 3e4; the others in order */
  double rs[3], is[3];
  int n_slow = 0, n_fast = 0;
  for (int i = 0; i < 5; i++) {
    if (fabs(im5[i]) > 3e4)
      n_fast++;
    else if (n_slow < 3) {
      rs[n_slow] = re5[i];
      is[n_slow] = im5[i];
      n_slow++;
    }
  }
  CHECK(n_fast == 2 && n_slow == 3);
  for (int i = 0; i < 3; i++) {
    const double scale = hypot(re3[i], im3[i]);
    CHECK_CLOSE(rs[i], re3[i], 0, 2e-6 * scale);
    CHECK_CLOSE(is[i], im3[i], 0, 2e-6 * scale);
  }
  /* Somieski's characteristic polynomial vanishes at the slow eigenvalues. */
  double a[3];
  shm_somieski_charpoly(pss->value, a);
  for (int i = 0; i < 3; i++) {
    const double x = rs[i], y = is[i];
    double pr = 1.0, pi = 0.0;
    for (int j = 2; j >= 0; j--) {
      const double nr = pr * x - pi * y + a[j], ni = pr * y + pi * x;
      pr = nr;
      pi = ni;
    }
    const double r = hypot(x, y);
    const double scale = fabs(a[0]) + fabs(a[1]) * r + fabs(a[2]) * r * r + r * r * r;
    CHECK(hypot(pr, pi) < 2e-6 * scale);
  }
  shm_params_destroy(pss);
}

static void test_tyre_and_switching(const shm_model *m, const double *p) {
  const double ag = p[SHM_G5_ALPHA_G];
  /* The switching surfaces are |alpha| = alpha_g. */
  for (int s = 0; s < 2; s++) {
    const double x[5] = {0, 0, 0, 0, (s ? -1 : 1) * 0.3 * tan(ag)};
    double g[2], y[3];
    m->switching(0, x, p, 0, g, m->user);
    CHECK_CLOSE(g[s], 0.0, 0, 1e-15);
    m->output(0, x, p, 0, y, m->user);
    CHECK_CLOSE(fabs(y[0]), ag, 1e-14, 0);
  }
  /* The sine arch: peak -cMa alpha_g/pi at alpha_g/2, continuous at alpha_g. */
  CHECK_CLOSE(shm_gear5d_aligning_moment(p, ag / 2), -ag / M_PI, 1e-15, 0);
  CHECK_CLOSE(shm_gear5d_aligning_moment(p, ag * (1 - 1e-12)), 0.0, 0, 1e-12);
  CHECK_CLOSE(shm_gear5d_aligning_moment(p, ag * 1.5), 0.0, 0, 0);
  /* The side force: slope s B at 0; odd; its peak s u* cos(C u*) where
   * cos(C u) = C u sin(C u), i.e. C u* = 0.86033358901938 (root of
   * t tan t = 1), at tan(alpha*) = tan(u*)/B. */
  CHECK_CLOSE(shm_gear5d_side_force(p, 1e-7) / 1e-7, 0.8 * 7, 1e-9, 0);
  CHECK_CLOSE(shm_gear5d_side_force(p, -0.123), -shm_gear5d_side_force(p, 0.123), 1e-15, 0);
  const double us = 0.86033358901938 / 0.95, as = atan(tan(us) / 7);
  const double peak = 0.8 * us * cos(0.95 * us);
  CHECK_CLOSE(shm_gear5d_side_force(p, as), peak, 1e-13, 0);
  CHECK(shm_gear5d_side_force(p, as * 1.01) < peak && shm_gear5d_side_force(p, as * 0.99) < peak);
}

static void test_describing_functions(const shm_model *m, const double *p) {
  CHECK(m->n_nonlin == 2 && m->rhs_quasi != NULL);
  /* Mz: the closed form (sine arch, slope -cMa) against the projection. */
  const double As[4] = {0.03, 0.1, 0.2385, 0.9};
  for (int i = 0; i < 4; i++) {
    double N1, N2;
    CHECK_STATUS(shm_df_model_exact(m, 0, p, As[i], &N1, NULL), SHM_OK);
    CHECK_STATUS(shm_df_model_project(m, 0, p, As[i], &N2, NULL), SHM_OK);
    CHECK_CLOSE(N1, N2, 1e-12, 1e-14);
  }
  /* Fy: projection against composite Simpson (python3, 2e5 panels). */
  const double Af[3] = {0.05, 0.2, 0.6};
  const double Nf[3] = {5.231918979444584, 2.830736602215033, 0.7311758661220037};
  for (int i = 0; i < 3; i++) {
    double N;
    CHECK_STATUS(shm_df_model_exact(m, 1, p, Af[i], &N, NULL), SHM_OK);
    CHECK_CLOSE(N, Nf[i], 1e-11, 0);
  }
  /* The quasi-linear rhs with the slopes at 0 as gains is the rhs's
   * linearisation: equal Jacobians at the origin. */
  const double gain[2] = {-p[SHM_G5_CMA], p[SHM_G5_FYS] * p[SHM_G5_FYB]};
  const double x0[5] = {0, 0, 0, 0, 0};
  double J[25];
  shm_jacobian(m, p, 0.0, x0, 0, J, NULL);
  for (int j = 0; j < 5; j++) {
    double xp[5] = {0, 0, 0, 0, 0}, xm[5] = {0, 0, 0, 0, 0}, fp[5], fm[5];
    const double h = 1e-6;
    xp[j] = h;
    xm[j] = -h;
    m->rhs_quasi(0, xp, fp, p, gain, m->user);
    m->rhs_quasi(0, xm, fm, p, gain, m->user);
    for (int i = 0; i < 5; i++)
      CHECK_CLOSE((fp[i] - fm[i]) / (2 * h), J[i * 5 + j], 1e-7, 1e-6);
  }
}

int main(void) {
  const shm_model *m = shm_model_find("gear5d");
  CHECK(m == &shm_model_gear5d);
  CHECK(m->n_states == 5 && m->n_params == SHM_G5_NPARAMS);
  for (size_t i = 0; i < m->n_params; i++) {
    /* every parameter documented with its source or its reasoning */
    CHECK(m->params[i].description && strlen(m->params[i].description) > 20);
    CHECK(shm_param_check_value(m, i, m->params[i].def, NULL) == SHM_OK);
  }
  shm_params *ps = make_params();
  test_rhs(m, ps->value);
  test_jacobian(m, ps->value);
  test_tyre_and_switching(m, ps->value);
  test_describing_functions(m, ps->value);
  test_reduces_to_somieski(m, ps);
  /* Bad input: a rake angle of 90 deg (e_eff infinite), negative inertia. */
  CHECK(shm_params_set(ps, "phi", M_PI / 2, "test", NULL) != SHM_OK);
  CHECK(shm_params_set(ps, "Ix", -600, "test", NULL) != SHM_OK);
  shm_params_destroy(ps);
  return check_summary("test_gear5d");
}
