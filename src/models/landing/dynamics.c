/* dynamics.c: the landing model's equations of motion, outputs and
 * switching surfaces (kinematics and force laws in forces.c).
 *
 *   Iz psi''   = c psi + k psi' + sum_i [Mz_i - e Fy_i + (kappa_i/V) psi']
 *                + b (Fx_R - Fx_L) - H gam'                 (torsion, Somieski + wheels)
 *   Ix phi''   = -c_phi phi + c_gam (gam - phi) - k_phi phi' + k_gam (gam' - phi')
 *                + L sum Fy                                  (leg lateral bending)
 *   Ig gam''   = -c_gam (gam - phi) - k_gam (gam' - phi') + R sum Fy
 *                + b (Fz_L - Fz_R) + H psi'                  (axle roll)
 *   Iy theta'' = -c_theta theta - k_theta theta' - L sum Fx  (leg fore-aft bending)
 *   m_b zb''   = -m_b g + lift + F_strut                     (sprung mass)
 *   m_u za''   = -m_u g - F_strut + sum Fz,  s'' = za'' - zb'' (unsprung mass)
 *   y1_i'      = Vx_i psi + (e - a) psi' - (L phi' + R gam') - (Vx_i/sigma) y1_i
 *   u1_i'      = (Re_i omega_i - Vx_i) - (|Vx_i|/sigma_x) u1_i
 *   Iw omega_i' = -Re_i Fx_i         (twin wheels spinning freely)
 *   2 Iw omega' = -sum_i Re_i Fx_i    (co-rotating: omega_L = omega_R = omega,
 *                 the constraint stabilised: (omega_R - omega_L)' = -(V/sigma_x)
 *                 (omega_R - omega_L))
 * A single wheel has b = 0 in all of these (lnd_half_track).
 * The gyroscopic terms +-H come from the wheels' spin momentum H along the
 * axle turned by the yaw and roll rates: the moment on the gear is
 * -(gam', 0, psi') x (0, H, 0) = (H psi', 0, -H gam'); it does no work. With
 * the mass matrix diagonal in these coordinates, the conservative part has
 * the energy of shm_landing_energy. Frozen subsystems (vertical = 0,
 * bending = 0) have zero derivatives. */
#include "internal.h"

void lnd_accelerations(const double *x, const double *p, const lnd_forces *f, double *dx) {
  const double b = lnd_half_track(p), L = p[SHM_LND_L], R = p[SHM_LND_R];
  const double psi_dot = x[SHM_LND_PSI_DOT];
  const double phi = x[SHM_LND_PHI], phi_dot = x[SHM_LND_PHI_DOT];
  const double gam = x[SHM_LND_GAM], gam_dot = x[SHM_LND_GAM_DOT];
  const double sFy = f->Fy[0] + f->Fy[1], sFx = f->Fx[0] + f->Fx[1];
  double M = p[SHM_LND_C] * x[SHM_LND_PSI] + p[SHM_LND_K] * psi_dot;
  for (int i = 0; i < 2; i++)
    M += f->Mz[i] - p[SHM_LND_E] * f->Fy[i] + f->kap[i] * psi_dot;
  M += b * (f->Fx[1] - f->Fx[0]) - f->H * gam_dot;
  dx[SHM_LND_PSI] = psi_dot;
  dx[SHM_LND_PSI_DOT] = M / p[SHM_LND_IZ];

  if (p[SHM_LND_BENDING] != 0.0) {
    const double Mgam = p[SHM_LND_C_GAM] * (gam - phi) + p[SHM_LND_K_GAM] * (gam_dot - phi_dot);
    dx[SHM_LND_PHI] = phi_dot;
    dx[SHM_LND_PHI_DOT] =
        (-p[SHM_LND_C_PHI] * phi - p[SHM_LND_K_PHI] * phi_dot + Mgam + L * sFy) / p[SHM_LND_IX];
    dx[SHM_LND_GAM] = gam_dot;
    dx[SHM_LND_GAM_DOT] =
        (-Mgam + R * sFy + b * (f->Fz[0] - f->Fz[1]) + f->H * psi_dot) / p[SHM_LND_IG];
    dx[SHM_LND_THETA] = x[SHM_LND_THETA_DOT];
    dx[SHM_LND_THETA_DOT] = (-p[SHM_LND_C_THETA] * x[SHM_LND_THETA] -
                             p[SHM_LND_K_THETA] * x[SHM_LND_THETA_DOT] - L * sFx) /
                            p[SHM_LND_IY];
  } else {
    for (int i = SHM_LND_PHI; i <= SHM_LND_THETA_DOT; i++)
      dx[i] = 0.0;
  }

  if (p[SHM_LND_VERTICAL] != 0.0) {
    const double g = p[SHM_LND_G];
    const double ab = (-p[SHM_LND_MB] * g + f->lift + f->F_strut) / p[SHM_LND_MB];
    const double aa = (-p[SHM_LND_MU] * g - f->F_strut + f->Fz[0] + f->Fz[1]) / p[SHM_LND_MU];
    dx[SHM_LND_ZB] = x[SHM_LND_VB];
    dx[SHM_LND_VB] = ab;
    dx[SHM_LND_S] = x[SHM_LND_S_DOT];
    dx[SHM_LND_S_DOT] = aa - ab;
  } else {
    for (int i = SHM_LND_ZB; i <= SHM_LND_S_DOT; i++)
      dx[i] = 0.0;
  }

  const double sigma = p[SHM_LND_SIGMA], ea = p[SHM_LND_E] - p[SHM_LND_A];
  for (int i = 0; i < 2; i++) {
    dx[SHM_LND_Y1_L + i] = f->Vx[i] * x[SHM_LND_PSI] + ea * psi_dot - f->yc_dot -
                           (f->Vx[i] / sigma) * x[SHM_LND_Y1_L + i];
    dx[SHM_LND_U1_L + i] =
        f->vs[i] - (fabs(f->Vx[i]) / p[SHM_LND_SIGMA_X]) * x[SHM_LND_U1_L + i];
    dx[SHM_LND_OMEGA_L + i] = -f->Re[i] * f->Fx[i] / p[SHM_LND_IW];
  }
  if (p[SHM_LND_WHEELS] == SHM_LND_TWIN_COROTATING) {
    /* One spin for both wheels; omega_R is held on omega_L by a stabilised
     * constraint (the difference decays at V/sigma_x instead of staying a
     * zero eigenvalue; on omega_R = omega_L the motion is exact). */
    const double spin = -(f->Re[0] * f->Fx[0] + f->Re[1] * f->Fx[1]) / (2.0 * p[SHM_LND_IW]);
    dx[SHM_LND_OMEGA_L] = spin;
    dx[SHM_LND_OMEGA_R] = spin - (p[SHM_LND_V] / p[SHM_LND_SIGMA_X]) *
                                     (x[SHM_LND_OMEGA_R] - x[SHM_LND_OMEGA_L]);
  }
}

static int finite_all(const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return 0;
  return 1;
}

int lnd_rhs(double t, const double *x, double *dx, const double *p, unsigned mode, void *user) {
  (void)user;
  (void)mode;
  lnd_forces f;
  lnd_eval(t, x, p, NULL, &f);
  lnd_accelerations(x, p, &f, dx);
  return finite_all(dx, SHM_LND_NSTATES) ? 0 : 1;
}

int lnd_rhs_quasi(double t, const double *x, double *dx, const double *p, const double *gain,
                  void *user) {
  (void)user;
  lnd_forces f;
  lnd_eval(t, x, p, gain, &f);
  lnd_accelerations(x, p, &f, dx);
  return finite_all(dx, SHM_LND_NSTATES) ? 0 : 1;
}

double shm_landing_energy(const double *p, const double *x) {
  const double g = p[SHM_LND_G], A = p[SHM_LND_AREA], V0 = p[SHM_LND_VOL0];
  const double n = p[SHM_LND_N], smax = p[SHM_LND_S_MAX], ks = p[SHM_LND_K_STOP];
  const double s = x[SHM_LND_S], za = x[SHM_LND_ZB] + s, va = x[SHM_LND_VB] + x[SHM_LND_S_DOT];
  const double phi = x[SHM_LND_PHI], gam = x[SHM_LND_GAM], b = lnd_half_track(p);
  double E = 0.5 * p[SHM_LND_MB] * x[SHM_LND_VB] * x[SHM_LND_VB] + 0.5 * p[SHM_LND_MU] * va * va;
  E += 0.5 * p[SHM_LND_IZ] * x[SHM_LND_PSI_DOT] * x[SHM_LND_PSI_DOT];
  E += 0.5 * p[SHM_LND_IX] * x[SHM_LND_PHI_DOT] * x[SHM_LND_PHI_DOT];
  E += 0.5 * p[SHM_LND_IG] * x[SHM_LND_GAM_DOT] * x[SHM_LND_GAM_DOT];
  E += 0.5 * p[SHM_LND_IY] * x[SHM_LND_THETA_DOT] * x[SHM_LND_THETA_DOT];
  E += 0.5 * p[SHM_LND_IW] *
       (x[SHM_LND_OMEGA_L] * x[SHM_LND_OMEGA_L] + x[SHM_LND_OMEGA_R] * x[SHM_LND_OMEGA_R]);
  E += g * (p[SHM_LND_MB] * x[SHM_LND_ZB] + p[SHM_LND_MU] * za);
  /* gas: integral of A (p(s) - p_atm) from 0, linear beyond s_max (force clipped) */
  const double se = fmin(s, smax);
  const double Ugas = (n == 1.0 ? p[SHM_LND_P0] * V0 * log(V0 / (V0 - A * se))
                                : p[SHM_LND_P0] * pow(V0, n) *
                                      (pow(V0 - A * se, 1.0 - n) - pow(V0, 1.0 - n)) /
                                      (n - 1.0)) -
                      p[SHM_LND_PATM] * A * se;
  E += Ugas + (s > smax ? shm_landing_gas_force(p, smax) * (s - smax) : 0.0);
  const double lo = fmin(s, 0.0), hi = fmax(s - smax, 0.0);
  E += 0.5 * ks * (lo * lo + hi * hi);
  for (int i = 0; i < 2; i++) {
    const double d = -za - (i == 0 ? 1.0 : -1.0) * b * gam;
    if (d > 0.0)
      E += 0.5 * p[SHM_LND_KT] * d * d;
  }
  E += 0.5 * p[SHM_LND_C_PHI] * phi * phi + 0.5 * p[SHM_LND_C_GAM] * (gam - phi) * (gam - phi);
  E += 0.5 * p[SHM_LND_C_THETA] * x[SHM_LND_THETA] * x[SHM_LND_THETA];
  E += -0.5 * p[SHM_LND_C] * x[SHM_LND_PSI] * x[SHM_LND_PSI];
  return E;
}

void lnd_output(double t, const double *x, const double *p, unsigned mode, double *y, void *user) {
  (void)user;
  (void)mode;
  lnd_forces f;
  lnd_eval(t, x, p, NULL, &f);
  y[SHM_LND_OUT_V] = f.V;
  for (int i = 0; i < 2; i++) {
    y[SHM_LND_OUT_FZ_L + i] = f.Fz[i];
    y[SHM_LND_OUT_FY_L + i] = f.Fy[i];
    y[SHM_LND_OUT_MZ_L + i] = f.Mz[i];
    y[SHM_LND_OUT_FX_L + i] = f.Fx[i];
    y[SHM_LND_OUT_ALPHA_L + i] = f.alpha[i];
    y[SHM_LND_OUT_SLIP_L + i] = f.slip[i];
    y[SHM_LND_OUT_DELTA_L + i] = f.delta[i];
  }
  y[SHM_LND_OUT_ALPHA] = 0.5 * (f.alpha[0] + f.alpha[1]);
  y[SHM_LND_OUT_F_STRUT] = f.F_strut;
  y[SHM_LND_OUT_P_GAS] = f.p_gas;
  y[SHM_LND_OUT_Y_AXLE] = p[SHM_LND_L] * x[SHM_LND_PHI];
  y[SHM_LND_OUT_X_AXLE] = p[SHM_LND_L] * x[SHM_LND_THETA];
  y[SHM_LND_OUT_ENERGY] = shm_landing_energy(p, x);
}

const char *const lnd_switch_names[LND_NSWITCH] = {
    "V=V_min",         "s=0",             "s=s_max",         "contact_L",
    "contact_R",       "Fz_L=0",          "Fz_R=0",          "alpha_L=+delta",
    "alpha_L=-delta",  "alpha_L=+alpha_g", "alpha_L=-alpha_g", "alpha_R=+delta",
    "alpha_R=-delta",  "alpha_R=+alpha_g", "alpha_R=-alpha_g", "slip_L=+sat",
    "slip_L=-sat",     "slip_R=+sat",     "slip_R=-sat",     "s_dot=+v_fric",
    "s_dot=-v_fric"};

/* Surfaces that cannot be reached in this parameter set stay at 1. */
void lnd_switching(double t, const double *x, const double *p, unsigned mode, double *g,
                   void *user) {
  (void)user;
  (void)mode;
  lnd_forces f;
  lnd_eval(t, x, p, NULL, &f);
  const double V = p[SHM_LND_V], vmin = p[SHM_LND_V_MIN], ab = p[SHM_LND_A_BRAKE];
  g[0] = ab > 0.0 && V > vmin ? V - ab * t - vmin : 1.0;
  g[1] = x[SHM_LND_S];
  g[2] = x[SHM_LND_S] - p[SHM_LND_S_MAX];
  for (int i = 0; i < 2; i++) {
    g[3 + i] = f.delta[i];
    g[5 + i] = p[SHM_LND_KT] * f.delta[i] + p[SHM_LND_CT] * f.ddelta[i];
  }
  const double sg = p[SHM_LND_SIGMA];
  const double yd = sg * tan(p[SHM_LND_DELTA]), yg = sg * tan(p[SHM_LND_ALPHA_G]);
  for (int i = 0; i < 2; i++) {
    const double y1 = x[SHM_LND_Y1_L + i];
    g[7 + 4 * i] = y1 - yd;
    g[8 + 4 * i] = y1 + yd;
    g[9 + 4 * i] = y1 - yg;
    g[10 + 4 * i] = y1 + yg;
  }
  const double mu = p[SHM_LND_MU_X];
  const double us = p[SHM_LND_SIGMA_X] * mu / p[SHM_LND_CKAPPA];
  for (int i = 0; i < 2; i++) {
    const double u1 = x[SHM_LND_U1_L + i];
    g[15 + 2 * i] = mu > 0.0 ? u1 - us : 1.0;
    g[16 + 2 * i] = mu > 0.0 ? u1 + us : 1.0;
  }
  const double vf = p[SHM_LND_V_FRIC], ff = p[SHM_LND_F_FRIC];
  g[19] = ff > 0.0 ? x[SHM_LND_S_DOT] - vf : 1.0;
  g[20] = ff > 0.0 ? x[SHM_LND_S_DOT] + vf : 1.0;
}
