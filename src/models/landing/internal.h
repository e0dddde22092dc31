/* internal.h: shared between the files of the landing model (one idea per
 * file): params.c the parameter table and its checks, forces.c kinematics
 * and force laws, dynamics.c the equations of motion, outputs and switching
 * surfaces, statics.c the equilibrium and the touchdown state, describing.c
 * the tyre laws for the describing-function analyses, model.c the
 * descriptor. */
#ifndef SHIMMY_LANDING_INTERNAL_H
#define SHIMMY_LANDING_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include "shimmy/landing.h"

#define LND_DEG (M_PI / 180.0)
#define LND_NSWITCH 21

extern const shm_param_info lnd_params[SHM_LND_NPARAMS];
extern const shm_var_info lnd_states[SHM_LND_NSTATES];
extern const shm_var_info lnd_outputs[SHM_LND_NOUTPUTS];
extern const char *const lnd_switch_names[LND_NSWITCH];

void lnd_derive(double *p, const unsigned char *given, void *user);
int lnd_check(const double *p, char *msg, size_t msg_len, void *user);

/* Everything the equations of motion need at (t, x), wheel 0 left, 1 right. */
typedef struct {
  double V;       /* aircraft speed V(t) [m/s] */
  double lift;    /* wing lift on the sprung mass [N] */
  double za, va;  /* axle height above touchdown position, and its rate */
  double delta[2], ddelta[2]; /* tyre deflections and rates [m, m/s] */
  double Fz[2];   /* vertical tyre forces [N] (0 off the ground) */
  double Re[2];   /* rolling radii [m] */
  double Vx[2];   /* longitudinal speeds of the wheel centres [m/s] */
  double vs[2];   /* slip velocities Re omega - Vx [m/s] */
  double slip[2]; /* transient longitudinal slip u1/sigma_x [-] */
  double Fx[2];   /* longitudinal tyre forces, forward positive [N] */
  double alpha[2], Fy[2], Mz[2]; /* slip angles, side forces, aligning moments */
  double kap[2];  /* tread-width moment coefficients kappa_i / V [N m s/rad] */
  double yc_dot;  /* lateral velocity of the contact points from bending [m/s] */
  double p_gas;   /* gas pressure [Pa] */
  double F_strut; /* shock-absorber force, compression resisting [N] */
  double H;       /* spin angular momentum of both wheels [N m s] */
} lnd_forces;

/* Kinematics and forces at (t, x). gain: NULL for the tyre laws, else the
 * describing-function gains per unit Fz of [Mz_L, Fy_L, Mz_R, Fy_R, Fx_L, Fx_R]
 * (quasi-linear right-hand side). */
void lnd_eval(double t, const double *x, const double *p, const double *gain, lnd_forces *f);

/* The half track of the wheels in the equations: b for twin wheels, 0 for a
 * single wheel (both tyre strings then in the centre plane). */
double lnd_half_track(const double *p);

/* V(t) = max(V - a_brake t, V_min) (V itself if V <= V_min). */
double lnd_speed(double t, const double *p);

/* The tyre laws per unit Fz (Somieski eqs. 4-6). */
double lnd_side_force(const double *p, double alpha);
double lnd_aligning_moment(const double *p, double alpha);

/* Total static load on the tyres [N] and on the strut [N]. */
double lnd_tyre_load(const double *p);
double lnd_strut_load(const double *p);

/* Equations of motion given forces (shared by rhs and rhs_quasi). */
void lnd_accelerations(const double *x, const double *p, const lnd_forces *f, double *dx);

int lnd_rhs(double t, const double *x, double *dx, const double *p, unsigned mode, void *user);
void lnd_output(double t, const double *x, const double *p, unsigned mode, double *y, void *user);
void lnd_switching(double t, const double *x, const double *p, unsigned mode, double *g,
                   void *user);

/* The stroke where the static strut force (gas law and stops, no damping)
 * equals `load` [N], by bisection (the force is increasing in s). */
double lnd_stroke_at(const double *p, double load);

int lnd_equilibrium(const double *p, double *x, void *user);
int lnd_initial(const double *p, double *x, void *user);

#define LND_NNONLIN 6
extern const shm_nonlinearity lnd_nonlin[LND_NNONLIN];
int lnd_rhs_quasi(double t, const double *x, double *dx, const double *p, const double *gain,
                  void *user);

#endif
