/* statics.c: the landing model's static equilibrium (linear analyses) and
 * touchdown state (simulation start).
 *
 * Equilibrium at t = 0 (speed frozen at V): the strut carries the sprung
 * weight less lift, A (p0 (V0/(V0 - A s))^n - p_atm) = m_b g (1 - lift), so
 *   s = (V0/A) (1 - (p0/(p_atm + m_b g (1 - lift)/A))^(1/n))
 * while 0 <= s < s_max (on a stop otherwise: bisection of the increasing
 * static force); the two tyres share the total load, delta = Fz/(2 kt); the
 * wheels roll without slip, omega = V/(R - delta/3); every lateral,
 * fore-aft and string state is 0. At touchdown the tyres just touch (delta
 * = 0), the strut hangs on its top-out stop under the unsprung weight, the
 * whole gear sinks at v_sink, the wheels spin at omega0 and the gear is
 * yawed by psi0. */
#include "internal.h"

static double static_force(const double *p, double s) {
  const double smax = p[SHM_LND_S_MAX];
  return shm_landing_gas_force(p, s) +
         p[SHM_LND_K_STOP] * (fmin(s, 0.0) + fmax(s - smax, 0.0));
}

double lnd_stroke_at(const double *p, double load) {
  const double smax = p[SHM_LND_S_MAX], ks = p[SHM_LND_K_STOP];
  /* Brackets: the stops are linear with slope >= k_stop beyond [0, s_max]. */
  double lo = fmin(0.0, (load - static_force(p, 0.0)) / ks) - 1e-9;
  double hi = fmax(smax, smax + (load - static_force(p, smax)) / ks) + 1e-9;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * fmax(1.0, fabs(hi)); it++) {
    const double mid = 0.5 * (lo + hi);
    if (static_force(p, mid) < load)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double shm_landing_static_stroke(const double *p, double load) {
  const double A = p[SHM_LND_AREA], V0 = p[SHM_LND_VOL0], p0 = p[SHM_LND_P0];
  const double pg = p[SHM_LND_PATM] + load / A;
  if (pg > p0) {
    const double s = (V0 / A) * (1.0 - pow(p0 / pg, 1.0 / p[SHM_LND_N]));
    if (s < p[SHM_LND_S_MAX])
      return s;
  }
  return lnd_stroke_at(p, load);
}

int lnd_equilibrium(const double *p, double *x, void *user) {
  (void)user;
  for (size_t i = 0; i < SHM_LND_NSTATES; i++)
    x[i] = 0.0;
  const double s = shm_landing_static_stroke(p, lnd_strut_load(p));
  const double delta = lnd_tyre_load(p) / (2.0 * p[SHM_LND_KT]);
  if (!isfinite(s) || !isfinite(delta) || delta >= p[SHM_LND_R])
    return 1;
  x[SHM_LND_S] = s;
  x[SHM_LND_ZB] = -delta - s;
  const double omega = p[SHM_LND_V] / (p[SHM_LND_R] - delta / 3.0);
  x[SHM_LND_OMEGA_L] = x[SHM_LND_OMEGA_R] = omega;
  return 0;
}

int lnd_initial(const double *p, double *x, void *user) {
  for (size_t i = 0; i < SHM_LND_NSTATES; i++)
    x[i] = 0.0;
  if (p[SHM_LND_VERTICAL] == 0.0) {
    /* Frozen vertical dynamics: the gear stands at its static equilibrium. */
    if (lnd_equilibrium(p, x, user) != 0)
      return 1;
  } else {
    const double s = lnd_stroke_at(p, -p[SHM_LND_MU] * p[SHM_LND_G]);
    x[SHM_LND_S] = s;
    x[SHM_LND_ZB] = -s;
    x[SHM_LND_VB] = -p[SHM_LND_V_SINK];
  }
  x[SHM_LND_OMEGA_L] = x[SHM_LND_OMEGA_R] = p[SHM_LND_OMEGA0];
  x[SHM_LND_PSI] = p[SHM_LND_PSI0];
  return 0;
}
