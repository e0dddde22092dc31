/* forces.c: kinematics and force laws of the landing model at (t, x).
 *
 * Geometry (small angles, lever arms at their nominal values):
 *   axle height     za = zb + s               (both from the touchdown position)
 *   tyre i          delta_i = -za - s_i b gam (s_0 = +1 left, s_1 = -1 right)
 *   wheel centre    Vx_i = V - L theta' - s_i b psi'
 *   contact points  lateral position L phi + R gam (leg bending, axle roll)
 * Forces:
 *   strut      F = A (p0 (V0/(V0 - A s~))^n - p_atm) + c(s') s'|s'| + c_lin s'
 *                  + F_fric sat(s'/v_fric) + k_stop (min(s, 0) + max(s - s_max, 0)),
 *              s~ = min(s, s_max), c = c_comp (s' > 0) or c_reb
 *   tyre Fz    max(0, kt delta + ct delta') while delta > 0, else 0 (lift-off)
 *   tyre Fx    Fz mu sat(C_kappa (u1/sigma_x)/mu), u1 the longitudinal string
 *   tyre Fy    Fz cFa sat_delta(alpha), Mz = Fz cMa (alpha_g/pi) sin(pi alpha/alpha_g)
 *              (zero beyond alpha_g), alpha = atan(y1/sigma)  (Somieski eqs. 4-6)
 *   kappa_i    kappa Fz_i/Fz_static, moment kappa_i psi'/V   (Somieski eq. 7)
 *   gyroscope  H = Iw (omega_L + omega_R) along the axle. */
#include "internal.h"

double lnd_half_track(const double *p) {
  return p[SHM_LND_WHEELS] == SHM_LND_SINGLE ? 0.0 : p[SHM_LND_B];
}

double lnd_speed(double t, const double *p) {
  const double V = p[SHM_LND_V], vmin = p[SHM_LND_V_MIN];
  if (V <= vmin)
    return V;
  return fmax(V - p[SHM_LND_A_BRAKE] * t, vmin);
}

double lnd_side_force(const double *p, double alpha) {
  const double d = p[SHM_LND_DELTA];
  return p[SHM_LND_CFA] * (fabs(alpha) <= d ? alpha : copysign(d, alpha));
}

double lnd_aligning_moment(const double *p, double alpha) {
  const double ag = p[SHM_LND_ALPHA_G];
  if (fabs(alpha) > ag)
    return 0.0;
  return p[SHM_LND_CMA] * (ag / M_PI) * sin(M_PI * alpha / ag);
}

double shm_landing_gas_force(const double *p, double s) {
  const double A = p[SHM_LND_AREA], V0 = p[SHM_LND_VOL0];
  const double se = fmin(s, p[SHM_LND_S_MAX]);
  const double pg = p[SHM_LND_P0] * pow(V0 / (V0 - A * se), p[SHM_LND_N]);
  return A * (pg - p[SHM_LND_PATM]);
}

static double sat1(double u) { return u > 1.0 ? 1.0 : (u < -1.0 ? -1.0 : u); }

void lnd_eval(double t, const double *x, const double *p, const double *gain, lnd_forces *f) {
  const double b = lnd_half_track(p), R = p[SHM_LND_R], kt = p[SHM_LND_KT], ct = p[SHM_LND_CT];
  f->V = lnd_speed(t, p);
  const double vr = f->V / p[SHM_LND_V];
  f->lift = p[SHM_LND_LIFT] * p[SHM_LND_MB] * p[SHM_LND_G] * vr * vr;
  f->za = x[SHM_LND_ZB] + x[SHM_LND_S];
  f->va = x[SHM_LND_VB] + x[SHM_LND_S_DOT];
  const double gam = x[SHM_LND_GAM], gam_dot = x[SHM_LND_GAM_DOT];
  const double Fz_static = lnd_tyre_load(p);
  f->H = p[SHM_LND_IW] * (x[SHM_LND_OMEGA_L] + x[SHM_LND_OMEGA_R]);
  f->yc_dot = p[SHM_LND_L] * x[SHM_LND_PHI_DOT] + R * gam_dot;
  for (int i = 0; i < 2; i++) {
    const double si = i == 0 ? 1.0 : -1.0;
    f->delta[i] = -f->za - si * b * gam;
    f->ddelta[i] = -f->va - si * b * gam_dot;
    f->Fz[i] = f->delta[i] > 0.0 ? fmax(0.0, kt * f->delta[i] + ct * f->ddelta[i]) : 0.0;
    f->Re[i] = R - fmax(f->delta[i], 0.0) / 3.0;
    f->Vx[i] = f->V - p[SHM_LND_L] * x[SHM_LND_THETA_DOT] - si * b * x[SHM_LND_PSI_DOT];
    f->vs[i] = f->Re[i] * x[SHM_LND_OMEGA_L + i] - f->Vx[i];
    f->slip[i] = x[SHM_LND_U1_L + i] / p[SHM_LND_SIGMA_X];
    const double mu = p[SHM_LND_MU_X];
    if (gain)
      f->Fx[i] = f->Fz[i] * gain[4 + i] * f->slip[i];
    else
      f->Fx[i] = mu > 0.0 ? f->Fz[i] * mu * sat1(p[SHM_LND_CKAPPA] * f->slip[i] / mu) : 0.0;
    f->alpha[i] = atan(x[SHM_LND_Y1_L + i] / p[SHM_LND_SIGMA]);
    if (gain) {
      f->Mz[i] = f->Fz[i] * gain[2 * i] * f->alpha[i];
      f->Fy[i] = f->Fz[i] * gain[2 * i + 1] * f->alpha[i];
    } else {
      f->Mz[i] = f->Fz[i] * lnd_aligning_moment(p, f->alpha[i]);
      f->Fy[i] = f->Fz[i] * lnd_side_force(p, f->alpha[i]);
    }
    f->kap[i] = p[SHM_LND_KAPPA] * (f->Fz[i] / Fz_static) / f->V;
  }
  /* Shock absorber. */
  const double s = x[SHM_LND_S], sd = x[SHM_LND_S_DOT], smax = p[SHM_LND_S_MAX];
  const double A = p[SHM_LND_AREA], V0 = p[SHM_LND_VOL0];
  f->p_gas = p[SHM_LND_P0] * pow(V0 / (V0 - A * fmin(s, smax)), p[SHM_LND_N]);
  const double c_or = sd > 0.0 ? p[SHM_LND_C_COMP] : p[SHM_LND_C_REB];
  f->F_strut = A * (f->p_gas - p[SHM_LND_PATM]) + c_or * sd * fabs(sd) +
               p[SHM_LND_C_LIN] * sd + p[SHM_LND_F_FRIC] * sat1(sd / p[SHM_LND_V_FRIC]) +
               p[SHM_LND_K_STOP] * (fmin(s, 0.0) + fmax(s - smax, 0.0));
}
