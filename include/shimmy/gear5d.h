/* gear5d.h: the 5-state nose gear with torsion and lateral bending of
 * Thota, Krauskopf & Lowenberg 2009 (docs/model.md s. 7; src/models/gear5d.c,
 * docs/gear5d.md). Indices for programs and tests that address its
 * parameters and states directly. */
#ifndef SHIMMY_GEAR5D_H
#define SHIMMY_GEAR5D_H

#include "shimmy/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The model descriptor (also reachable as shm_model_find("gear5d")). */
extern const shm_model shm_model_gear5d;

/* Parameter indices into the SI array p[] of shm_model_gear5d. All
 * stiffnesses, dampings and cMa are positive magnitudes (restoring). */
enum {
  SHM_G5_V,       /* forward velocity [m/s] */
  SHM_G5_FZ,      /* vertical force [N] */
  SHM_G5_E,       /* caster length [m] */
  SHM_G5_A,       /* half contact length [m] */
  SHM_G5_R,       /* tyre radius [m] */
  SHM_G5_L,       /* strut length [m] */
  SHM_G5_PHI,     /* rake angle [rad] */
  SHM_G5_IZ,      /* torsional moment of inertia [kg m^2] */
  SHM_G5_IX,      /* lateral-bending moment of inertia [kg m^2] */
  SHM_G5_CPSI,    /* torsional stiffness [N m/rad] */
  SHM_G5_KPSI,    /* torsional damping [N m s/rad] */
  SHM_G5_CDELTA,  /* lateral-bending stiffness [N m/rad] */
  SHM_G5_KDELTA,  /* lateral-bending damping [N m s/rad] */
  SHM_G5_KAPPA,   /* tread-width moment constant [N m^2/rad] */
  SHM_G5_SIGMA,   /* relaxation length [m] */
  SHM_G5_CMA,     /* aligning-moment slope per unit Fz [m/rad] */
  SHM_G5_ALPHA_G, /* aligning-moment limit [rad in p[], deg on the command line] */
  SHM_G5_FYS,     /* side-force scale s [-] */
  SHM_G5_FYB,     /* side-force stiffness factor B [-] */
  SHM_G5_FYC,     /* side-force shape factor C [-] */
  SHM_G5_NPARAMS
};

/* State indices. */
enum { SHM_G5_PSI, SHM_G5_PSI_DOT, SHM_G5_DELTA, SHM_G5_DELTA_DOT, SHM_G5_LAMBDA, SHM_G5_NSTATES };

/* e_eff = e cos(phi) + (R + e sin(phi)) tan(phi) [m], the effective caster
 * length with the rake angle phi (docs/model.md s. 7). */
double shm_gear5d_e_eff(const double *p);

/* The tyre laws per unit Fz at slip angle alpha [rad], |alpha| < pi/2:
 *   Fy/Fz = s atan(B tan alpha) cos(C atan(B tan alpha))              [-]
 *   Mz/Fz = -cMa (alpha_g/pi) sin(pi alpha/alpha_g), 0 beyond alpha_g  [m]
 * (the aligning moment restores: it opposes alpha for cMa > 0). */
double shm_gear5d_side_force(const double *p, double alpha);
double shm_gear5d_aligning_moment(const double *p, double alpha);

#ifdef __cplusplus
}
#endif
#endif
