/* landing.h: the whole nose gear in a landing (the multibody model of
 * Somieski 1997, Fig. 17; docs/model.md s. 7; docs/landing.md).
 *
 * Somieski's torsion/stretched-string model (docs/model.md s. 1) embedded in the
 * vertical, fore-aft and lateral dynamics of the gear: a sprung mass (the
 * aircraft's share on the nose gear) on an oleo-pneumatic shock absorber, an
 * unsprung mass on two tyres with vertical elasticity and lift-off, dual
 * wheels each with its own lateral and longitudinal stretched string and
 * spin, lateral and fore-aft bending of the leg, roll of the axle, and the
 * gyroscopic coupling of the spinning wheels with yaw and roll. The speed
 * falls with braking, V(t) = max(V - a_brake t, V_min); each tyre's laws use
 * its own Fz from the state.
 *
 * Sign conventions: x forward, y left, z up; psi (yaw) about z; phi (leg
 * lateral bending) and gam (absolute roll of the axle) about x; theta (leg
 * fore-aft bending) positive when the axle moves aft. The torsion and tyre
 * parameters keep Somieski's signs (negative c, k, kappa restore and damp),
 * so `--set k=-10` means the same in `somieski` and `landing`; every other
 * stiffness and damping is a positive magnitude. */
#ifndef SHIMMY_LANDING_H
#define SHIMMY_LANDING_H

#include "shimmy/model.h"

#ifdef __cplusplus
extern "C" {
#endif

extern const shm_model shm_model_landing;

/* State indices. Wheel 0 is the left one (y = +b), 1 the right one. */
enum {
  SHM_LND_PSI,       /* yaw (torsion) of the lower gear [rad] */
  SHM_LND_PSI_DOT,   /* [rad/s] */
  SHM_LND_PHI,       /* lateral bending of the leg about its root [rad] */
  SHM_LND_PHI_DOT,   /* [rad/s] */
  SHM_LND_GAM,       /* absolute roll of the axle (leg plus axle bending) [rad] */
  SHM_LND_GAM_DOT,   /* [rad/s] */
  SHM_LND_THETA,     /* fore-aft bending of the leg, axle aft positive [rad] */
  SHM_LND_THETA_DOT, /* [rad/s] */
  SHM_LND_ZB,        /* height of the sprung mass above its touchdown position [m] */
  SHM_LND_VB,        /* its vertical velocity [m/s] (-sink rate at touchdown) */
  SHM_LND_S,         /* shock-absorber stroke, compression positive [m] */
  SHM_LND_S_DOT,     /* [m/s] */
  SHM_LND_Y1_L,      /* lateral string deflection, left tyre [m] */
  SHM_LND_Y1_R,      /* right tyre [m] */
  SHM_LND_U1_L,      /* longitudinal string deflection, left tyre [m] */
  SHM_LND_U1_R,      /* right tyre [m] */
  SHM_LND_OMEGA_L,   /* spin of the left wheel [rad/s] */
  SHM_LND_OMEGA_R,   /* spin of the right wheel [rad/s] */
  SHM_LND_NSTATES
};

/* Parameter indices into the SI array p[]. */
enum {
  /* scenario */
  SHM_LND_V,
  SHM_LND_A_BRAKE,
  SHM_LND_V_MIN,
  SHM_LND_V_SINK,
  SHM_LND_PSI0,
  SHM_LND_OMEGA0,
  SHM_LND_LIFT,
  /* masses */
  SHM_LND_MB,
  SHM_LND_MU,
  SHM_LND_G,
  /* torsion and lateral tyre (Somieski, Table 1) */
  SHM_LND_IZ,
  SHM_LND_C,
  SHM_LND_K,
  SHM_LND_KAPPA,
  SHM_LND_E,
  SHM_LND_A,
  SHM_LND_SIGMA,
  SHM_LND_CFA,
  SHM_LND_CMA,
  SHM_LND_DELTA,   /* rad in p[], deg on the command line */
  SHM_LND_ALPHA_G, /* rad in p[], deg on the command line */
  /* wheels and tyres */
  SHM_LND_WHEELS, /* arrangement: SHM_LND_SINGLE, SHM_LND_TWIN_FREE, SHM_LND_TWIN_COROTATING */
  SHM_LND_B,
  SHM_LND_R,
  SHM_LND_IW,
  SHM_LND_KT,
  SHM_LND_CT,
  SHM_LND_MU_X,
  SHM_LND_CKAPPA,
  SHM_LND_SIGMA_X,
  /* shock absorber */
  SHM_LND_AREA,
  SHM_LND_P0,
  SHM_LND_VOL0,
  SHM_LND_N,
  SHM_LND_PATM,
  SHM_LND_S_MAX,
  SHM_LND_C_COMP,
  SHM_LND_C_REB,
  SHM_LND_C_LIN,
  SHM_LND_F_FRIC,
  SHM_LND_V_FRIC,
  SHM_LND_K_STOP,
  /* bending */
  SHM_LND_L,
  SHM_LND_IX,
  SHM_LND_C_PHI,
  SHM_LND_K_PHI,
  SHM_LND_IG,
  SHM_LND_C_GAM,
  SHM_LND_K_GAM,
  SHM_LND_IY,
  SHM_LND_C_THETA,
  SHM_LND_K_THETA,
  /* switches */
  SHM_LND_VERTICAL,
  SHM_LND_BENDING,
  SHM_LND_NPARAMS
};

/* Values of the wheel-arrangement parameter `wheels`. */
enum {
  SHM_LND_SINGLE = 0,        /* one wheel in the centre plane: b has no effect */
  SHM_LND_TWIN_FREE = 1,     /* two wheels at +-b, each spinning freely on the axle */
  SHM_LND_TWIN_COROTATING = 2 /* two wheels at +-b on a common, rotating axle */
};

/* Output indices. */
enum {
  SHM_LND_OUT_V,
  SHM_LND_OUT_FZ_L,
  SHM_LND_OUT_FZ_R,
  SHM_LND_OUT_FY_L,
  SHM_LND_OUT_FY_R,
  SHM_LND_OUT_MZ_L,
  SHM_LND_OUT_MZ_R,
  SHM_LND_OUT_FX_L,
  SHM_LND_OUT_FX_R,
  SHM_LND_OUT_ALPHA_L,
  SHM_LND_OUT_ALPHA_R,
  SHM_LND_OUT_ALPHA,
  SHM_LND_OUT_SLIP_L,
  SHM_LND_OUT_SLIP_R,
  SHM_LND_OUT_DELTA_L,
  SHM_LND_OUT_DELTA_R,
  SHM_LND_OUT_F_STRUT,
  SHM_LND_OUT_P_GAS,
  SHM_LND_OUT_Y_AXLE,
  SHM_LND_OUT_X_AXLE,
  SHM_LND_OUT_ENERGY,
  SHM_LND_NOUTPUTS
};

/* Gas-spring force A (p0 (V0/(V0 - A s))^n - p_atm) [N] at stroke s (the
 * gas law alone: no stops, clipped at s_max). */
double shm_landing_gas_force(const double *p, double s);

/* The static stroke carrying `load` [N] on the gas spring, s in [0, s_max)
 * in closed form (the inverse gas law), or a negative value if the load is
 * below the extended preload (the strut stays on its top-out stop), or
 * >= s_max if it bottoms. */
double shm_landing_static_stroke(const double *p, double load);

/* Mechanical energy of the conservative parts (kinetic, gravity, gas spring,
 * stops, tyres, bending and torsion springs) [J] at state x: constant along
 * a motion when damping, tyre slip forces, lift and braking are off. */
double shm_landing_energy(const double *p, const double *x);

#ifdef __cplusplus
}
#endif
#endif
