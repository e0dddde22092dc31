/* describing.c: the landing model's static nonlinearities for the
 * describing-function analyses (df.h): each tyre's aligning moment Mz/Fz
 * (sine arch, cMa, alpha_g) and side force Fy/Fz (saturation, cFa, delta) of
 * its own slip angle alpha_i = atan(y1_i/sigma), as in `somieski`, and its
 * longitudinal force Fx/Fz (saturation, C_kappa, mu/C_kappa) of its slip
 * u1_i/sigma_x, whose saturation makes the dual wheels' yaw damping fall
 * with the amplitude. The
 * quasi-linear rhs keeps every other term of the model (each tyre's Fz from
 * the state, which is its static value at the equilibrium). */
#include "internal.h"
#include "shimmy/df.h"

static double alpha_l(const double *x, const double *p, void *user) {
  (void)user;
  return atan(x[SHM_LND_Y1_L] / p[SHM_LND_SIGMA]);
}
static double alpha_r(const double *x, const double *p, void *user) {
  (void)user;
  return atan(x[SHM_LND_Y1_R] / p[SHM_LND_SIGMA]);
}
static double mz_law(double u, const double *p, void *user) {
  (void)user;
  return lnd_aligning_moment(p, u);
}
static double fy_law(double u, const double *p, void *user) {
  (void)user;
  return lnd_side_force(p, u);
}
static size_t mz_kinks(const double *p, double *u, void *user) {
  (void)user;
  u[0] = p[SHM_LND_ALPHA_G];
  return 1;
}
static size_t fy_kinks(const double *p, double *u, void *user) {
  (void)user;
  u[0] = p[SHM_LND_DELTA];
  return 1;
}
static double mz_df(double A, const double *p, void *user) {
  (void)user;
  return shm_df_sine_arch(A, p[SHM_LND_CMA], p[SHM_LND_ALPHA_G]);
}
static double fy_df(double A, const double *p, void *user) {
  (void)user;
  return shm_df_saturation(A, p[SHM_LND_CFA], p[SHM_LND_DELTA]);
}

static double slip_l(const double *x, const double *p, void *user) {
  (void)user;
  return x[SHM_LND_U1_L] / p[SHM_LND_SIGMA_X];
}
static double slip_r(const double *x, const double *p, void *user) {
  (void)user;
  return x[SHM_LND_U1_R] / p[SHM_LND_SIGMA_X];
}
/* Fx/Fz = mu sat(C_kappa slip/mu): a saturation of slope C_kappa at slip
 * mu/C_kappa (zero when mu = 0). */
static double fx_law(double u, const double *p, void *user) {
  (void)user;
  const double mu = p[SHM_LND_MU_X];
  return mu > 0.0 ? shm_df_saturation_f(u, p[SHM_LND_CKAPPA], mu / p[SHM_LND_CKAPPA]) : 0.0;
}
static size_t fx_kinks(const double *p, double *u, void *user) {
  (void)user;
  u[0] = p[SHM_LND_MU_X] / p[SHM_LND_CKAPPA];
  return p[SHM_LND_MU_X] > 0.0 ? 1 : 0;
}
static double fx_df(double A, const double *p, void *user) {
  (void)user;
  const double mu = p[SHM_LND_MU_X];
  return mu > 0.0 ? shm_df_saturation(A, p[SHM_LND_CKAPPA], mu / p[SHM_LND_CKAPPA]) : 0.0;
}

const shm_nonlinearity lnd_nonlin[LND_NNONLIN] = {
    {"Mz_L", "alpha_L", "rad", "left tyre's aligning moment per unit Fz [m]", alpha_l, mz_law,
     mz_kinks, mz_df, 0.8, 0.2},
    {"Fy_L", "alpha_L", "rad", "left tyre's side force per unit Fz [-]", alpha_l, fy_law,
     fy_kinks, fy_df, 0.8, 0.2},
    {"Mz_R", "alpha_R", "rad", "right tyre's aligning moment per unit Fz [m]", alpha_r, mz_law,
     mz_kinks, mz_df, 0.8, 0.2},
    {"Fy_R", "alpha_R", "rad", "right tyre's side force per unit Fz [-]", alpha_r, fy_law,
     fy_kinks, fy_df, 0.8, 0.2},
    {"Fx_L", "slip_L", "1", "left tyre's longitudinal force per unit Fz [-]", slip_l, fx_law,
     fx_kinks, fx_df, 1.0, 0.2},
    {"Fx_R", "slip_R", "1", "right tyre's longitudinal force per unit Fz [-]", slip_r, fx_law,
     fx_kinks, fx_df, 1.0, 0.2},
};
